/* test_validation.c — the input-validation audit: every public
 * function refuses NULL pointers, NaN/inf, negative or zero sizes, empty
 * arrays and sizes that would overflow with a status (and, where it has a
 * wr_error or a handle, a message naming the parameter and its value),
 * never a crash; absurd sizes are refused before allocating; every status
 * code has a description.  The gaps found by the audit and by fuzzing
 * (tests/fuzz) are pinned here; the modules' own suites cover their
 * ordinary error paths. */
#include <float.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "wr.h"
#include "wrtest.h"

static void status_codes(void)
{
    static const int codes[] = {WR_OK, WR_INFO_CONTACT_LOST, WR_EINVAL, WR_ENOMEM,
                                WR_ESINGULAR, WR_ENOTREADY, WR_EINTERNAL, WR_EIO};
    size_t i, j;
    int distinct = 1;
    for (i = 0; i < sizeof codes / sizeof codes[0]; i++)
        for (j = 0; j < i; j++)
            if (strcmp(wr_strerror(codes[i]), wr_strerror(codes[j])) == 0)
                distinct = 0;
    wrt_check(distinct && strcmp(wr_strerror(-99), "unknown status code") == 0 &&
                  strcmp(wr_strerror(INT_MIN), "unknown status code") == 0,
              "wr_strerror: a distinct text per status, 'unknown' otherwise");
    wrt_check(strcmp(wr_version(), WR_VERSION_STRING) == 0, "wr_version is %s", wr_version());
}

/* Config initialisers and getters accept NULL. */
static void null_tolerant(void)
{
    wr_track_config c;
    wr_kernel_config kc;
    wr_roughness_config rc;
    wr_finite_info info;
    wr_rng g;
    size_t nf = 7, nt = 7;
    double dt = 7, x[2];
    int ph = 7, lags = 7;
    wr_track_config_init(NULL);
    wr_grid_config_init(NULL);
    wr_kernel_config_init(NULL);
    wr_roughness_config_init(NULL);
    wr_roughness_sampler_config_init(NULL);
    wr_finite_config_init(NULL);
    wr_track_get_config(NULL, &c);
    wr_kernel_get_config(NULL, &kc);
    wr_roughness_get_config(NULL, &rc);
    wr_green_size(NULL, &nf, &nt, &dt);
    wr_kernel_size(NULL, &ph, &lags, &dt, NULL);
    memset(&info, 0x55, sizeof info);
    wr_finite_get_info(NULL, &info);
    wr_finite_get_info(NULL, NULL);
    wr_rng_seed(NULL, 1);
    wrt_check(nf == 0 && nt == 0 && ph == 0 && lags == 0 && dt == 0 && info.n_nodes == 0 &&
                  wr_kernel_table(NULL) == NULL && wr_finite_get_nodes(NULL, 2, x) == 0 &&
                  wr_rng_next(NULL) == 0 && wr_rng_uniform(NULL) == 0.0,
              "initialisers, getters and sizes accept NULL (zeros out)");
    wr_rng_seed(&g, 5);
    wrt_check(wr_rng_uniform(&g) < 1.0, "the generator still works after NULL calls");
    wrt_check(wr_track_config_add(NULL, NULL) == WR_EINVAL &&
                  wr_track_config_paper(NULL, WR_PAD_STIFF, 0.544, 0) == WR_EINVAL,
              "wr_track_config_add / _paper with NULL cfg: WR_EINVAL");
    wr_track_config_init(&c);
    wrt_check(wr_track_config_add(&c, NULL) == WR_EINVAL && c.n_attachments == 0,
              "wr_track_config_add with a NULL attachment: WR_EINVAL");
    {
        wr_error e;
        wrt_check(wr_track_config_check(NULL, &e) == WR_EINVAL && wrt_has(&e, "cfg is NULL") &&
                      wr_track_create(NULL, &e) == NULL && e.status == WR_EINVAL,
                  "NULL track config refused (%s)", e.message);
        wrt_check(!wr_periodic_create(NULL, &e) && wrt_has(&e, "track is NULL") &&
                      !wr_green_create(NULL, NULL, &e) && wrt_has(&e, "track") &&
                      !wr_kernel_create(NULL, NULL, &e) && wrt_has(&e, "track") &&
                      !wr_roughness_create(NULL, &e) && wrt_has(&e, "cfg") &&
                      !wr_roughness_sampler_create(NULL, NULL, &e) && !wr_finite_create(NULL, &e) &&
                      wrt_has(&e, "cfg"),
                  "constructors refuse NULL arguments with a message (%s)", e.message);
    }
    wr_track_destroy(NULL);
    wr_periodic_destroy(NULL);
    wr_green_destroy(NULL);
    wr_kernel_destroy(NULL);
    wr_roughness_destroy(NULL);
    wr_roughness_sampler_destroy(NULL);
    wr_spectrum_destroy(NULL);
    wr_finite_destroy(NULL);
    wrt_check(strcmp(wr_periodic_errmsg(NULL), "") == 0 && strcmp(wr_green_errmsg(NULL), "") == 0 &&
                  strcmp(wr_roughness_sampler_errmsg(NULL), "") == 0 &&
                  strcmp(wr_spectrum_errmsg(NULL), "") == 0 &&
                  strcmp(wr_finite_errmsg(NULL), "") == 0,
              "destroy(NULL) is a no-op; errmsg(NULL) is \"\"");
}

static void track_and_periodic(void)
{
    wr_track_config c;
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.544, 1);
    wr_periodic *p = wr_periodic_create(t, NULL);
    double out[2], lam[8], T[32], x = 0.1, w[2];
    wr_error e;
    int st;
    /* a subnormal bay puts the damper (0.5 bay rounds to 0) on the sleeper */
    st = wr_track_config_paper(&c, WR_PAD_STIFF, 4.9e-324, 1);
    wrt_check(st == WR_EINVAL, "wr_track_config_paper with a subnormal bay: WR_EINVAL (%d)", st);
    wrt_check(wr_track_config_paper(&c, WR_PAD_SOFT, NAN, 0) == WR_EINVAL &&
                  wr_track_config_paper(&c, WR_PAD_SOFT, -0.5, 0) == WR_EINVAL &&
                  wr_track_config_paper(&c, 7, 0.5, 0) == WR_EINVAL,
              "wr_track_config_paper: NaN, negative bay, unknown pad refused");
    wrt_check(wr_track_attachment_stiffness(t, 0, 100.0, NULL) == WR_EINVAL &&
                  wr_track_attachment_stiffness(t, 2, 100.0, out) == WR_EINVAL &&
                  wr_track_attachment_stiffness(t, -1, 100.0, out) == WR_EINVAL &&
                  wr_track_attachment_stiffness(t, 0, INFINITY, out) == WR_EINVAL &&
                  wr_track_attachment_stiffness(NULL, 0, 1.0, out) == WR_EINVAL,
              "wr_track_attachment_stiffness: NULL out, bad index, inf omega, NULL track");
    wrt_check(wr_periodic_bloch(p, lam) == WR_ENOTREADY && wr_periodic_transfer(p, T) == WR_ENOTREADY &&
                  wr_periodic_set_source(p, 0.1) == WR_ENOTREADY &&
                  wr_periodic_eval(p, 1, &x, w, NULL) == WR_ENOTREADY,
              "periodic calls before set_omega: WR_ENOTREADY");
    wr_periodic_set_omega(p, 1000.0);
    wrt_check(wr_periodic_bloch(p, NULL) == WR_EINVAL && wr_periodic_transfer(p, NULL) == WR_EINVAL &&
                  wr_periodic_bloch(NULL, lam) == WR_EINVAL && wr_periodic_set_omega(NULL, 1) == WR_EINVAL,
              "wr_periodic_bloch / _transfer with NULL: WR_EINVAL");
    st = wr_periodic_set_omega(p, NAN);
    wrt_check(st == WR_EINVAL && strstr(wr_periodic_errmsg(p), "omega = nan") != NULL,
              "set_omega(NaN): \"%s\"", wr_periodic_errmsg(p));
    wr_periodic_set_omega(p, 1000.0);
    st = wr_periodic_set_source(p, -INFINITY);
    wrt_check(st == WR_EINVAL && strstr(wr_periodic_errmsg(p), "xi = -inf") != NULL,
              "set_source(-inf): \"%s\"", wr_periodic_errmsg(p));
    wr_periodic_set_source(p, 0.1);
    x = NAN;
    st = wr_periodic_eval(p, 1, &x, w, NULL);
    wrt_check(st == WR_EINVAL && strstr(wr_periodic_errmsg(p), "x[0] = nan") != NULL,
              "eval(NaN): \"%s\"", wr_periodic_errmsg(p));
    wrt_check(wr_periodic_eval(p, 0, NULL, NULL, NULL) == WR_OK &&
                  wr_periodic_receptance(p, 0, NULL, 0, NULL, NULL, NULL, NULL) == WR_OK,
              "empty evaluations are fine (nothing written)");
    wrt_check(wr_periodic_eval(p, 1, NULL, w, NULL) == WR_EINVAL &&
                  wr_periodic_receptance(p, 1, NULL, 0, NULL, NULL, NULL, NULL) == WR_EINVAL,
              "NULL arrays with n > 0 refused");
    st = wr_row_receptance(t, -1, 100.0, 0.0, 0, NULL, NULL, &e);
    wrt_check(st == WR_EINVAL && wrt_has(&e, "n_cells = -1"), "row: n_cells < 0 (%s)", e.message);
    st = wr_row_receptance(t, 5000, 100.0, 0.0, 0, NULL, NULL, &e);
    wrt_check(st == WR_ENOMEM && wrt_has(&e, "supports"),
              "row: 20002 supports refused before the dense allocation (%s)", e.message);
    {
        wr_rail r;
        wr_track_config_init(&c);
        r = c.rail;
        r.kappa = -0.4;
        st = wr_rail_free_receptance(&r, 0, 0, 100.0, 1, &x, w, NULL, &e);
        wrt_check(st == WR_EINVAL && wrt_has(&e, "kappa = -0.4"), "free rail: negative kappa (%s)",
                  e.message);
        st = wr_rail_free_receptance(NULL, 0, 0, 100.0, 0, NULL, NULL, NULL, &e);
        wrt_check(st == WR_EINVAL && wrt_has(&e, "rail is NULL"), "free rail: NULL rail");
    }
    wr_periodic_destroy(p);
    wr_track_destroy(t);
}

static void kernel_and_green(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.544, 0);
    wr_kernel_config kc;
    wr_grid_config g;
    wr_error e;
    wr_kernel *k;
    /* a step so small that bay / step does not fit an int: refused, not converted */
    wr_kernel_config_init(&kc);
    kc.step = 1e-300;
    kc.adjust_step = 1;
    k = wr_kernel_create(t, &kc, &e);
    wrt_check(!k && e.status == WR_ENOMEM, "kernel: step 1e-300 (5e299 phases) refused (%s)",
              e.message);
    /* phases^2 work arrays beyond 2 GiB although the table itself is small
     * (every row exact: the automatic fine-step scheme would need only
     * ~272 x 20000) */
    kc.step = 0.544 / 20000;
    kc.adjust_step = 0;
    kc.memory = 1e-6;
    kc.phase_spacing = kc.step;
    k = wr_kernel_create(t, &kc, &e);
    wrt_check(!k && e.status == WR_ENOMEM && wrt_has(&e, "work arrays"),
              "kernel: 20000 phases with a tiny memory refused before allocating (%s)", e.message);
    wr_kernel_config_init(&kc);
    kc.memory = WR_MEMORY_MAX; /* 10 s at dt = 0.2 us (10 km/s): 272 x 5e7 */
    kc.speed = WR_SPEED_MAX;
    k = wr_kernel_create(t, &kc, &e);
    wrt_check(!k && e.status == WR_ENOMEM && wrt_has(&e, "memory = 10"),
              "kernel: a 272 x 5e7 table refused before allocating (%s)", e.message);
    kc.speed = 60.0;
    kc.memory = 1e7;
    k = wr_kernel_create(t, &kc, &e);
    wrt_check(!k && e.status == WR_EINVAL && wrt_has(&e, "WR_MEMORY_MAX"),
              "kernel: memory 1e7 s refused (%s)", e.message);
    wr_kernel_config_init(&kc);
    kc.speed = 0.0;
    k = wr_kernel_create(t, &kc, &e);
    wrt_check(!k && e.status == WR_EINVAL && wrt_has(&e, "speed = 0"), "kernel: speed 0 (%s)",
              e.message);
    kc.speed = 1e-320; /* dt = step / speed overflows */
    k = wr_kernel_create(t, &kc, &e);
    wrt_check(!k && e.status == WR_EINVAL && wrt_has(&e, "dt = step / speed = inf"),
              "kernel: a subnormal speed (dt = inf) refused (%s)", e.message);
    kc.speed = 1e-3; /* 2 s per step */
    k = wr_kernel_create(t, &kc, &e);
    wrt_check(!k && e.status == WR_EINVAL && wrt_has(&e, "speed = 0.001"),
              "kernel: 2 s per step refused (%s)", e.message);
    kc.speed = 60.0;
    kc.threads = 0;
    k = wr_kernel_create(t, &kc, &e);
    wrt_check(!k && wrt_has(&e, "threads = 0"), "kernel: 0 threads (%s)", e.message);
    kc.threads = 2;
    kc.step = 0.0021;
    k = wr_kernel_create(t, &kc, &e);
    wrt_check(!k && wrt_has(&e, "does not divide"), "kernel: a step that does not divide the bay (%s)",
              e.message);
    wr_grid_config_init(&g);
    g.f_max = 1e9;
    wrt_check(!wr_green_create(t, &g, &e) && e.status == WR_ENOMEM && wrt_has(&e, "f_max * period"),
              "green: 5e8 frequencies refused (%s)", e.message);
    g.f_max = -1;
    wrt_check(!wr_green_create(t, &g, &e) && e.status == WR_EINVAL && wrt_has(&e, "f_max = -1"),
              "green: negative f_max (%s)", e.message);
    g.f_max = 2000;
    g.period = 0.01;
    {
        wr_green *gr = wr_green_create(t, &g, &e);
        double tt = NAN, out[2], om = INFINITY;
        wrt_check(gr && wr_green_eval(gr, 1, &tt, 1, out) == WR_ENOTREADY &&
                      wr_green_samples(gr, out) == WR_ENOTREADY,
                  "green: eval and samples before set_pair: WR_ENOTREADY");
        wrt_check(gr && wr_green_set_pair(gr, NAN, 0.0) == WR_EINVAL &&
                      strstr(wr_green_errmsg(gr), "x = nan") != NULL,
                  "green: set_pair(NaN): \"%s\"", gr ? wr_green_errmsg(gr) : "");
        wrt_check(gr && wr_green_set_pair(gr, 0.1, 0.1) == WR_OK &&
                      wr_green_eval(gr, 1, &tt, 1, out) == WR_EINVAL &&
                      strstr(wr_green_errmsg(gr), "t[0] = nan") != NULL &&
                      wr_green_retransform(gr, 1, &om, 1, out) == WR_EINVAL &&
                      wr_green_samples(gr, NULL) == WR_EINVAL,
                  "green: NaN time, inf frequency, NULL output refused");
        wr_green_destroy(gr);
    }
    wr_track_destroy(t);
}

static void roughness_and_spectra(void)
{
    wr_roughness_config rc;
    wr_error e;
    wr_spectrum *s;
    double x[4] = {1, 2, 3, 4}, X[8];
    wr_roughness_config_init(&rc);
    rc.omega_min = 1.0;
    rc.omega_max = 1.0 + 134217728.0; /* 2^27 components */
    rc.d_omega = 1.0;
    wrt_check(!wr_roughness_create(&rc, &e) && e.status == WR_ENOMEM && wrt_has(&e, "components"),
              "roughness: 2^27 components refused before allocating (%s)", e.message);
    wr_roughness_config_init(&rc);
    rc.omega_min = -1;
    wrt_check(!wr_roughness_create(&rc, &e) && wrt_has(&e, "omega_min = -1"),
              "roughness: negative omega_min (%s)", e.message);
    wrt_check(!wr_spectrum_create(0, &e) && e.status == WR_EINVAL && wrt_has(&e, "n = 0"),
              "spectrum: n = 0 (%s)", e.message);
    wrt_check(!wr_spectrum_create((size_t)-1, &e) && e.status == WR_ENOMEM,
              "spectrum: n = SIZE_MAX refused (%s)", e.message);
    s = wr_spectrum_create(4, NULL);
    x[2] = NAN;
    wrt_check(s && wr_spectrum_dft(s, x, X) == WR_EINVAL &&
                  strstr(wr_spectrum_errmsg(s), "x[2] = nan") != NULL,
              "spectrum: NaN names its index (\"%s\")", s ? wr_spectrum_errmsg(s) : "");
    x[2] = 3;
    wrt_check(s && wr_spectrum_dft(s, NULL, X) == WR_EINVAL && wr_spectrum_dft(s, x, NULL) == WR_EINVAL &&
                  wr_spectrum_harmonics(s, x, 0, 1, X) == WR_EINVAL &&
                  wr_spectrum_harmonics(s, x, 1, 0, X) == WR_EINVAL &&
                  wr_spectrum_harmonics(s, x, (size_t)-1, 2, X) == WR_EINVAL &&
                  wr_spectrum_bands(s, x, 0.0, 15, 16, X) == WR_EINVAL &&
                  wr_spectrum_bands(s, x, 1e4, INT_MIN, INT_MAX, X) == WR_EINVAL,
              "spectrum: NULL, zero periods/count, huge periods, bad fs, huge band range");
    wr_spectrum_destroy(s);
    wrt_check(wr_band_level(0, x, 1e-6, X, &e) == WR_EINVAL && wrt_has(&e, "n = 0") &&
                  wr_band_level(1, x, -1, X, &e) == WR_EINVAL && wrt_has(&e, "ref = -1") &&
                  wr_band_attenuation(2, x, NULL, X, &e) == WR_EINVAL && wrt_has(&e, "ms_with is NULL"),
              "bands: empty, negative reference, NULL array (%s)", e.message);
    wrt_check(wr_band_edges(INT_MIN, NULL, NULL, NULL) == WR_EINVAL && wr_band_nominal(INT_MAX) == 0.0 &&
                  wr_band_index(-1.0, (int[1]){0}) == WR_EINVAL &&
                  wr_band_index(DBL_MAX, (int[1]){0}) == WR_EINVAL &&
                  wr_band_index(1e-299, (int[1]){0}) == WR_OK && wr_band_index(1.0, NULL) == WR_EINVAL,
              "bands: extreme band numbers and frequencies");
    wrt_check(wr_roughness_sample_stats(0, x, NULL, NULL, &e) == WR_EINVAL &&
                  wr_roughness_sample_stats(1, NULL, NULL, NULL, &e) == WR_EINVAL,
              "sample_stats: empty and NULL refused");
}

static void finite(void)
{
    wr_finite_config c;
    wr_track_config t;
    wr_attachment buf[8];
    wr_error e;
    wr_finite *f;
    double x = 0.5;
    int st;
    wr_finite_config_init(&c);
    wr_track_config_paper(&t, WR_PAD_STIFF, 0.544, 1);
    /* first_cell + i would overflow int: positions are formed in double */
    st = wr_finite_config_periodic(&c, &t, INT_MAX, 2, buf, 8, &e);
    wrt_check(st == WR_OK && buf[3].x > buf[2].x && c.x_end > c.x_start &&
                  c.x_end == ((double)INT_MAX + 2) * 0.544,
              "config_periodic at first_cell = INT_MAX: no int overflow (x_end = %.17g)", c.x_end);
    st = wr_finite_config_periodic(&c, &t, 0, 3, buf, 5, &e);
    wrt_check(st == WR_EINVAL && wrt_has(&e, "buf_len = 5"), "config_periodic: buf too small (%s)",
              e.message);
    wr_track_config_free(&t);
    wr_finite_config_init(&c);
    c.x_end = 3.0;
    c.max_sources = 4096;
    c.max_element = 1e-5; /* 3e5 nodes, 6e5 dof x 4096 sources = 39 GB */
    f = wr_finite_create(&c, &e);
    wrt_check(!f && e.status == WR_ENOMEM && wrt_has(&e, "max_sources = 4096"),
              "finite: a 39 GB solve workspace refused before allocating (%s)", e.message);
    c.max_element = 1e-9;
    f = wr_finite_create(&c, &e);
    wrt_check(!f && e.status == WR_ENOMEM && wrt_has(&e, "2e6 nodes"),
              "finite: 3e9 nodes refused (%s)", e.message);
    c.max_element = 0;
    c.max_sources = 0;
    c.x_end = NAN;
    f = wr_finite_create(&c, &e);
    wrt_check(!f && e.status == WR_EINVAL && wrt_has(&e, "x_end = nan"), "finite: NaN end (%s)",
              e.message);
    c.x_end = 3.0;
    c.n_attachments = 2;
    c.attachments = NULL;
    f = wr_finite_create(&c, &e);
    wrt_check(!f && wrt_has(&e, "attachments is NULL"), "finite: NULL attachments (%s)", e.message);
    c.n_attachments = 0;
    f = wr_finite_create(&c, &e);
    wrt_check(f && wr_finite_solve(f, 1, &x, 1, &x, (double *)buf, NULL) == WR_ENOTREADY,
              "finite: solve before set_omega: WR_ENOTREADY");
    if (f) {
        double w[2];
        wrt_check(wr_finite_set_omega(f, 100.0) == WR_OK && wr_finite_solve(f, 1, &x, 1, &x, NULL, NULL) == WR_EINVAL &&
                      wr_finite_get_nodes(f, 3, NULL) > 2 &&
                      wr_finite_get_attachment(f, 0, NULL) == WR_EINVAL,
                  "finite: NULL output, get_nodes(NULL) counts, get_attachment(NULL)");
        x = 3.5;
        wrt_check(wr_finite_solve(f, 1, &x, 1, &x, w, NULL) == WR_EINVAL &&
                      strstr(wr_finite_errmsg(f), "3.5") != NULL,
                  "finite: a source outside the stretch: \"%s\"", wr_finite_errmsg(f));
    }
    wr_finite_destroy(f);
}

void wrt_suite_validation(void)
{
    status_codes();
    null_tolerant();
    track_and_periodic();
    kernel_and_green();
    roughness_and_spectra();
    finite();
}
