/* test_kernel_waves.c — kernels built from shared waves (wr_kernel_waves):
 * bit-identical to wr_kernel_create at several speeds, thread counts and
 * memories of one grid, on the exact, interpolated and causal (creep) paths;
 * and the refusals of waves that do not fit the config. */
#include <stdlib.h>
#include <string.h>

#include "wrtest.h"

static void config(wr_kernel_config *kc, double speed, double step, double memory, double fmax)
{
    wr_kernel_config_init(kc);
    kc->speed = speed;
    kc->step = step;
    kc->adjust_step = 1;
    kc->memory = memory;
    kc->grid.f_max = fmax;
}

/* 1 if a and b have the same table (memcmp), size, config and critical speed. */
static int same_kernel(const wr_kernel *a, const wr_kernel *b)
{
    int Pa, La, Pb, Lb;
    double dta, dtb, sa, sb;
    wr_kernel_config ca, cb;
    if (!a || !b)
        return 0;
    wr_kernel_size(a, &Pa, &La, &dta, &sa);
    wr_kernel_size(b, &Pb, &Lb, &dtb, &sb);
    wr_kernel_get_config(a, &ca);
    wr_kernel_get_config(b, &cb);
    return Pa == Pb && La == Lb && dta == dtb && sa == sb &&
           memcmp(wr_kernel_table(a), wr_kernel_table(b), (size_t)Pa * La * sizeof(double)) == 0 &&
           wr_kernel_critical_speed(a) == wr_kernel_critical_speed(b) && ca.speed == cb.speed &&
           ca.step == cb.step && ca.memory == cb.memory && ca.grid.period == cb.grid.period &&
           ca.phase_spacing == cb.phase_spacing;
}

/* Kernels of `speeds` (each with `threads[i]` threads and memory
 * `memory[i]`) from one waves object against wr_kernel_create. */
static void identical_on(const char *what, const wr_track *t, double step, double spacing,
                         const double *speeds, const double *memory, const int *threads, int n,
                         double period, double fmax)
{
    wr_kernel_config kc;
    wr_kernel_waves *w;
    wr_error e;
    int i, same = 1;
    config(&kc, speeds[0], step, memory[0], fmax);
    kc.phase_spacing = spacing;
    kc.grid.period = period;
    kc.threads = 3; /* the waves' thread count is not the kernels' */
    w = wr_kernel_waves_create(t, &kc, &e);
    wrt_check(w != NULL, "%s: waves made (%s)", what, w ? "ok" : e.message);
    if (!w)
        return;
    for (i = 0; i < n; i++) {
        wr_kernel *a, *b;
        kc.speed = speeds[i];
        kc.memory = memory[i];
        kc.threads = threads[i];
        a = wr_kernel_create(t, &kc, &e);
        b = wr_kernel_create_with(t, w, &kc, &e);
        if (!same_kernel(a, b)) {
            same = 0;
            wrt_check(0, "%s at %g m/s, memory %g s: %s", what, speeds[i], memory[i],
                      b ? "tables differ" : e.message);
        }
        wr_kernel_destroy(a);
        wr_kernel_destroy(b);
    }
    wrt_check(same, "%s: %d kernels from one waves object bit-identical to wr_kernel_create "
              "(%zu bytes of waves)", what, n, wr_kernel_waves_bytes(w));
    wr_kernel_waves_destroy(w);
}

static void bit_identical(void)
{
    static const double v[] = {40, 60, 90, 25};
    static const double mem[] = {0.02, 0.02, 0.02, 0.02}, mem2[] = {0.02, 0.03, 0.01, 0.05};
    static const int th[] = {1, 2, 4, 1};
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.544, 1);
    wr_track_config c;
    wr_track *causal;
    identical_on("paper track, exact rows", t, 0.004, 0, v, mem, th, 4, 0, 5000);
    /* an explicit period: memories that share one grid share its waves */
    identical_on("explicit period, memories 0.01-0.05 s", t, 0.004, 0, v, mem2, th, 4, 0.1, 5000);
    identical_on("fine steps, interpolated rows", t, 0.0016, 0.006, v, mem, th, 2, 0, 3000);
    wr_track_destroy(t);
    wr_track_config_paper(&c, WR_PAD_SOFT, 0.594, 0);
    if (wr_track_config_make_causal(&c, WR_CAUSAL_F_LO, WR_CAUSAL_F_HI, 0, NULL) == WR_OK) {
        causal = wr_track_create(&c, NULL);
        identical_on("causal track (creep correction)", causal, 0.0066, 0, v, mem, th, 3, 0, 4000);
        wr_track_destroy(causal);
    } else {
        wrt_check(0, "causal twin of the soft-pad track made");
    }
    wr_track_config_free(&c);
}

/* Waves that do not fit: each refusal names the parameter and both values. */
static void refusals(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.544, 0), *u = wrt_paper_track(WR_PAD_STIFF, 0.544, 0);
    wr_kernel_config kc, bad;
    wr_kernel_waves *w;
    wr_kernel *k;
    wr_error e;
    config(&kc, 60, 0.004, 0.02, 3000);
    w = wr_kernel_waves_create(t, &kc, &e);
    wrt_check(w != NULL && wr_kernel_waves_bytes(w) > 0, "waves made");
    k = wr_kernel_create_with(t, NULL, &kc, &e);
    wrt_check(!k && wrt_refused(e.status, WR_EINVAL, &e, "waves is NULL"), "NULL waves: \"%s\"",
              e.message);
    k = wr_kernel_create_with(u, w, &kc, &e);
    wrt_check(!k && wrt_refused(e.status, WR_EINVAL, &e, "track:"), "other track: \"%s\"", e.message);
    bad = kc;
    bad.step = 0.002;
    k = wr_kernel_create_with(t, w, &bad, &e);
    wrt_check(!k && wrt_refused(e.status, WR_EINVAL, &e, "step = 0.002"), "other step: \"%s\"",
              e.message);
    bad = kc;
    bad.memory = 0.03;
    k = wr_kernel_create_with(t, w, &bad, &e);
    wrt_check(!k && wrt_refused(e.status, WR_EINVAL, &e, "grid.period = 0.08 s (memory = 0.03 s"),
              "other memory (automatic period): \"%s\"", e.message);
    bad = kc;
    bad.grid.f_max = 4000;
    k = wr_kernel_create_with(t, w, &bad, &e);
    wrt_check(!k && wrt_refused(e.status, WR_EINVAL, &e, "grid.f_max = 4000 Hz"), "other f_max: \"%s\"",
              e.message);
    bad = kc;
    bad.grid.alpha *= 2;
    k = wr_kernel_create_with(t, w, &bad, &e);
    wrt_check(!k && wrt_refused(e.status, WR_EINVAL, &e, "grid.alpha ="), "other alpha: \"%s\"",
              e.message);
    bad = kc;
    bad.speed = -1;
    k = wr_kernel_create_with(t, w, &bad, &e);
    wrt_check(!k && wrt_refused(e.status, WR_EINVAL, &e, "speed = -1"), "bad speed: \"%s\"", e.message);
    wrt_check(!wr_kernel_waves_create(t, &bad, &e) && wrt_refused(e.status, WR_EINVAL, &e, "speed = -1"),
              "waves of a bad config: \"%s\"", e.message);
    wrt_check(!wr_kernel_waves_create(NULL, &kc, &e) && wrt_has(&e, "track is NULL"),
              "waves of no track: \"%s\"", e.message);
    wrt_check(wr_kernel_waves_bytes(NULL) == 0, "bytes of NULL waves: 0");
    wr_kernel_waves_destroy(NULL);
    wr_kernel_waves_destroy(w);
    wr_track_destroy(t);
    wr_track_destroy(u);
}

void wrt_suite_kernel_waves(void)
{
    bit_identical();
    refusals();
}
