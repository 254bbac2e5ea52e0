/* train_checksums.c — FNV-1a hashes of kernel tables and contact histories
 * for a fixed list of scenarios (single wheel stiff/soft with and without
 * dampers, rest start, loss of contact, fine steps, four wheels on two
 * bogies rigid and under a linear vehicle, causal and cut tables).  Used to
 * check that a refactoring keeps every output bit for bit:
 *     make build/tools/train_checksums && build/tools/train_checksums > a.txt
 * before and after, then diff.  Reduced memories keep it at a few seconds. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "wr.h"

static uint64_t fnv(uint64_t h, const void *p, size_t n)
{
    const unsigned char *c = p;
    size_t i;
    for (i = 0; i < n; i++) {
        h ^= c[i];
        h *= 1099511628211ULL;
    }
    return h;
}
#define FNV0 1469598103934665603ULL

static void print(const char *name, uint64_t h) { printf("%-28s %016llx\n", name, (unsigned long long)h); }

static wr_track *paper(int pad, int dampers)
{
    wr_track_config tc;
    wr_track *t;
    wr_track_config_paper(&tc, pad, 0.6, dampers);
    t = wr_track_create(&tc, NULL);
    wr_track_config_free(&tc);
    return t;
}

static void rough(double *r, int n, int nw, const double *off, double amp)
{
    int s, i;
    for (s = 0; s < n; s++)
        for (i = 0; i < nw; i++) {
            double x = s * 0.002 + (off ? off[i] : 0.0);
            r[s * nw + i] = amp * (2.0 * sin(2 * 3.14159265358979 * x / 0.04) +
                                   sin(2 * 3.14159265358979 * x / 0.27));
        }
}

static uint64_t kernel_hash(const wr_kernel *K)
{
    int P, L;
    wr_kernel_size(K, &P, &L, NULL, NULL);
    return fnv(FNV0, wr_kernel_table(K), sizeof(double) * (size_t)P * L);
}

static void single(const char *name, const wr_kernel *K, int start, double amp)
{
    enum { NS = 4000 };
    static double r[NS], Q[NS], w[NS], z[NS];
    wr_contact_config cc;
    wr_contact *c;
    uint64_t h = FNV0;
    int st;
    wr_contact_config_init(&cc);
    cc.start = start;
    c = wr_contact_create(K, &cc, NULL);
    rough(r, NS, 1, NULL, amp);
    st = wr_contact_run(c, NS, r, Q, w, z);
    h = fnv(h, &st, sizeof st);
    h = fnv(h, Q, sizeof Q);
    h = fnv(h, w, sizeof w);
    h = fnv(h, z, sizeof z);
    print(name, h);
    wr_contact_destroy(c);
}

static uint64_t set_hash(const wr_kernel_set *s)
{
    int N = wr_kernel_set_wheels(s), P, i;
    uint64_t h = FNV0;
    wr_kernel_set_size(s, &P, NULL, NULL, NULL);
    for (i = 0; i < N * N; i++) {
        int f, L;
        const double *T = wr_kernel_set_table(s, i / N, i % N, &f, &L);
        h = fnv(h, &f, sizeof f);
        h = fnv(h, &L, sizeof L);
        if (L)
            h = fnv(h, T, sizeof(double) * (size_t)P * L);
    }
    return h;
}

static void multi(const char *name, const wr_kernel_set *s, const wr_vehicle_config *v, int start,
                  const double *off, double amp)
{
    enum { NS = 3000 };
    int N = v->wheels;
    double *r = malloc(sizeof(double) * NS * N), *Q = malloc(sizeof(double) * NS * N * 3),
           hz[8], Q0[8], *x = malloc(sizeof(double) * v->dofs);
    wr_train_config tc;
    wr_error e;
    wr_train *t;
    uint64_t h = FNV0;
    int st, i;
    for (i = 0; i < N; i++)
        hz[i] = 118.6e9;
    tc.hertz = hz;
    tc.start = start;
    tc.phase0 = 0;
    t = wr_train_create(s, v, &tc, &e);
    if (!t) {
        printf("%s: %s\n", name, e.message);
        exit(1);
    }
    rough(r, NS, N, off, amp);
    st = wr_train_run(t, NS, r, Q, Q + NS * N, Q + 2 * NS * N);
    wr_train_static_loads(t, Q0);
    wr_train_vehicle_state(t, x, NULL);
    /* only the flags of the step itself: the stability diagnoses (not
     * passive, self-excited) say something about the tables, not the run */
    st &= WR_INFO_CONTACT_LOST | WR_INFO_NEAR_CRITICAL;
    h = fnv(h, &st, sizeof st);
    h = fnv(h, Q, sizeof(double) * NS * N * 3);
    h = fnv(h, Q0, sizeof(double) * N);
    h = fnv(h, x, sizeof(double) * v->dofs);
    print(name, h);
    wr_train_destroy(t);
    free(r);
    free(Q);
    free(x);
}

int main(void)
{
    const char *names[4] = {"stiff", "stiff+dampers", "soft", "soft+dampers"};
    double off[4] = {0.0, -2.5, -17.5, -20.0};
    wr_kernel_config kc;
    wr_kernel *K[4];
    wr_track *T[4];
    wr_error e;
    char nm[64];
    int i;
    wr_kernel_config_init(&kc);
    kc.memory = 0.02;
    for (i = 0; i < 4; i++) {
        T[i] = paper(i / 2 ? WR_PAD_SOFT : WR_PAD_STIFF, i % 2);
        K[i] = wr_kernel_create(T[i], &kc, &e);
        if (!K[i]) {
            printf("%s\n", e.message);
            return 1;
        }
        snprintf(nm, sizeof nm, "kernel %s", names[i]);
        print(nm, kernel_hash(K[i]));
        snprintf(nm, sizeof nm, "run %s", names[i]);
        single(nm, K[i], WR_START_STATIC, 1e-6);
    }
    single("run stiff rest", K[0], WR_START_REST, 1e-6);
    single("run stiff lost contact", K[0], WR_START_STATIC, 1e-4);
    single("run soft lost contact", K[2], WR_START_STATIC, 1e-4);
    {
        wr_kernel_config fc = kc;
        wr_kernel *Kf;
        fc.step = 0.0005;
        fc.memory = 0.004;
        fc.phase_spacing = 0.002;
        Kf = wr_kernel_create(T[0], &fc, &e);
        print("kernel fine steps", Kf ? kernel_hash(Kf) : 0);
        wr_kernel_destroy(Kf);
    }
    {
        /* four rigid wheels; a linear vehicle: two bogies (bounce, pitch) and a body (bounce) */
        enum { NW = 4, ND = 9 };
        double M[ND * ND] = {0}, C[ND * ND] = {0}, Kv[ND * ND] = {0}, f[ND] = {0}, Mr[NW * NW] = {0},
               fr[NW];
        int dof[NW] = {0, 1, 2, 3}, b, w;
        wr_vehicle_config rig = {NW, NW, Mr, NULL, NULL, fr, dof}, lin = {ND, NW, M, C, Kv, f, dof};
        wr_kernel_set *s = wr_kernel_set_create(T[0], &kc, NW, off, NULL, &e);
        wr_kernel_set_config scfg;
        wr_kernel_set *s2;
        double off2[2] = {0.0, -2.5};
        if (!s) {
            printf("%s\n", e.message);
            return 1;
        }
        print("set stiff 4 wheels", set_hash(s));
        for (i = 0; i < NW; i++) {
            Mr[i * NW + i] = 800;
            fr[i] = 70e3;
        }
        multi("train 4 rigid static", s, &rig, WR_START_STATIC, off, 1e-6);
        multi("train 4 rigid rest", s, &rig, WR_START_REST, off, 1e-6);
        multi("train 4 rigid lost contact", s, &rig, WR_START_STATIC, off, 1e-4);
        /* dofs: wheels 0-3, bogie bounce 4, 6, bogie pitch 5, 7, body 8 */
        for (w = 0; w < NW; w++) {
            M[w * ND + w] = 800;
            f[w] = 800 * 9.81;
        }
        for (b = 0; b < 2; b++) {
            int zb = 4 + 2 * b, pb = 5 + 2 * b;
            M[zb * ND + zb] = 2600;
            M[pb * ND + pb] = 1500;
            f[zb] = 2600 * 9.81;
            for (w = 2 * b; w < 2 * b + 2; w++) {
                double a = (w % 2 ? -1.25 : 1.25), k = 1.2e6, c = 1.5e4;
                int d[3] = {w, zb, pb};
                double e3[3] = {1, -1, -a};
                int p, q;
                for (p = 0; p < 3; p++)
                    for (q = 0; q < 3; q++) {
                        Kv[d[p] * ND + d[q]] += k * e3[p] * e3[q];
                        C[d[p] * ND + d[q]] += c * e3[p] * e3[q];
                    }
            }
            {
                double k = 0.6e6, c = 2e4;
                int d[2] = {zb, 8};
                double e2[2] = {1, -1};
                int p, q;
                for (p = 0; p < 2; p++)
                    for (q = 0; q < 2; q++) {
                        Kv[d[p] * ND + d[q]] += k * e2[p] * e2[q];
                        C[d[p] * ND + d[q]] += c * e2[p] * e2[q];
                    }
            }
        }
        M[8 * ND + 8] = 40000;
        f[8] = 40000 * 9.81;
        multi("train 4 linear static", s, &lin, WR_START_STATIC, off, 1e-6);
        multi("train 4 linear rest", s, &lin, WR_START_REST, off, 1e-6);
        wr_kernel_set_destroy(s);
        wr_kernel_set_config_init(&scfg);
        scfg.tolerance = 1e-3;
        scfg.causal = 1;
        s2 = wr_kernel_set_create(T[3], &kc, 2, off2, &scfg, &e);
        if (!s2) {
            printf("%s\n", e.message);
            return 1;
        }
        print("set soft causal cut 2", set_hash(s2));
        {
            double M2[4] = {800, 0, 0, 800}, f2[2] = {70e3, 70e3};
            wr_vehicle_config v2 = {2, 2, M2, NULL, NULL, f2, dof};
            multi("train 2 causal static", s2, &v2, WR_START_STATIC, off2, 1e-6);
        }
        wr_kernel_set_destroy(s2);
    }
    for (i = 0; i < 4; i++) {
        wr_kernel_destroy(K[i]);
        wr_track_destroy(T[i]);
    }
    return 0;
}
