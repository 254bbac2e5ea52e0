/*
 * wheel_flat.c — discrete defects from C: a 50 mm wheel flat and a dipped
 * joint (wr_source.h) sampled into one input, and a contact run over them
 * at 30 m/s, each result checked against an independent expectation.
 *
 * Also valid C++17 (tests/packaging/cpp.sh builds every example as C++).
 *
 * Build against an installed libwr with pkg-config (see `make examples`):
 *     cc -std=c99 wheel_flat.c $(pkg-config --cflags --libs libwr) -lm -o wheel_flat
 *
 * Prints one line per check and exits 0 only if every check passes.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <wr.h>

static int n_pass, n_fail;

static void check(int ok, const char *what, double got, double want)
{
    printf("%s  %-62s got %.6g, expected %.6g\n", ok ? "ok  " : "FAIL", what, got, want);
    if (ok)
        n_pass++;
    else
        n_fail++;
}

static int die(const char *what, int status, const char *msg)
{
    fprintf(stderr, "wheel_flat: %s: %s (%s)\n", what, wr_strerror(status), msg);
    return 2;
}

int main(void)
{
    const double R = 0.46, L = 0.05, V = 30.0, Q0 = 70e3;
    wr_track_config tc;
    wr_kernel_config kc;
    wr_contact_config cc;
    wr_error err;
    wr_track *track;
    wr_kernel *k;
    wr_contact *c;
    wr_source *flat, *joint;
    double *r, *force, peak = 0.0, rmax = 0.0, dt, step, P, d;
    int st, phases, lags;
    size_t n, i, i_peak = 0;

    /* 1. the sources: a fresh flat meeting the rail first at 1 m (it recurs
       every period P of travel) and a 10 mrad joint over 0.6 m at 5 m, as
       the wheel centre rolls over them */
    flat = wr_source_flat_create(L, R, WR_FLAT_SHARP, 0.0, 1.0, &err);
    if (!flat)
        return die("wr_source_flat_create", err.status, err.message);
    joint = wr_source_joint_create(0.01, 0.6, 5.0, R, &err);
    if (!joint)
        return die("wr_source_joint_create", err.status, err.message);
    d = R - sqrt(R * R - 0.25 * L * L);
    P = wr_source_period(flat);
    check(fabs(wr_source_depth(flat) - d) < 1e-15, "flat depth = sagitta R - sqrt(R^2 - L^2/4), m",
          wr_source_depth(flat), d);
    check(fabs(P - (2 * 3.14159265358979323846 * R - 2 * R * asin(L / (2 * R)) + L)) < 1e-12,
          "flat period = 2 pi R - 2 R asin(L/2R) + L, m", P, 2.89024);

    /* 2. a kernel of the paper track at 30 m/s (short memory: an example) */
    if ((st = wr_track_config_paper(&tc, WR_PAD_STIFF, 0.6, 0)) != WR_OK)
        return die("wr_track_config_paper", st, "");
    track = wr_track_create(&tc, &err);
    wr_track_config_free(&tc);
    if (!track)
        return die("wr_track_create", err.status, err.message);
    wr_kernel_config_init(&kc);
    kc.speed = V;
    kc.memory = 0.05;
    k = wr_kernel_create(track, &kc, &err);
    if (!k)
        return die("wr_kernel_create", err.status, err.message);
    wr_kernel_size(k, &phases, &lags, &dt, &step);

    /* 3. the input: both sources added into one caller-owned array */
    n = (size_t)(6.0 / step);
    r = (double *)malloc(n * sizeof *r); /* the casts: also valid C++ */
    force = (double *)malloc(n * sizeof *force);
    if (!r || !force)
        return die("malloc", WR_ENOMEM, "out of memory");
    if ((st = wr_source_sample(flat, 0.0, n, step, 0, r, &err)) != WR_OK ||
        (st = wr_source_sample(joint, 0.0, n, step, 1, r, &err)) != WR_OK)
        return die("wr_source_sample", st, err.message);
    for (i = 0; (double)i * step < 4.0; i++) /* before the joint */
        rmax = fmax(rmax, r[i]);
    check(fabs(rmax - d) < 1e-4 * d, "largest input before the joint: the flat's depth, m", rmax, d);
    {
        /* at the joint the wheel bridges the V: its drop is the V's depth
           less R (sqrt(1 + m^2) - 1), m = tan(theta/2) the ramps' slope */
        double m = tan(0.005), want = m * 0.3 - R * (sqrt(1 + m * m) - 1);
        size_t j = (size_t)(5.0 / step + 0.5);
        check(fabs(r[j] - want) < 1e-12, "input at the joint's centre: the bridged V, m", r[j], want);
    }

    /* 4. the run */
    wr_contact_config_init(&cc);
    c = wr_contact_create(k, &cc, &err);
    if (!c)
        return die("wr_contact_create", err.status, err.message);
    st = wr_contact_run(c, n, r, force, NULL, NULL);
    if (st < 0)
        return die("wr_contact_run", st, wr_contact_errmsg(c));
    for (i = 0; i < n; i++)
        if (force[i] > peak)
            peak = force[i], i_peak = i;
    printf("      %zu steps of %.3g mm; peak %.1f kN at x = %.3f m; %zu steps without contact\n", n,
           step * 1e3, peak * 1e-3, (double)i_peak * step, wr_contact_lost_steps(c));
    check(peak > 2 * Q0, "a 50 mm flat at 30 m/s: peak force above twice the static load, N", peak,
          2 * Q0);
    check((st & WR_INFO_CONTACT_LOST) && wr_contact_lost_steps(c) > 0,
          "the wheel loses contact (WR_INFO_CONTACT_LOST)", (double)wr_contact_lost_steps(c), 1);
    check(fabs((double)i_peak * step - 1.0) < 0.2 || fabs((double)i_peak * step - 1.0 - P) < 0.2,
          "the peak is at a passage of the flat (1 m or 1 m + P), m", (double)i_peak * step, 1.0);

    free(r);
    free(force);
    wr_contact_destroy(c);
    wr_kernel_destroy(k);
    wr_track_destroy(track);
    wr_source_destroy(flat);
    wr_source_destroy(joint);
    printf("%d passed, %d failed\n", n_pass, n_fail);
    return n_fail ? 1 : 0;
}
