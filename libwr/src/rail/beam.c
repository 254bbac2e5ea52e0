/* beam.c — the Timoshenko rail between attachments: wavenumbers and the
 * exact field (transfer) matrix over a length d.
 *
 * State y = (w, theta, T, M): deflection, rotation, shear force
 * T = kGS (w' - theta) and bending moment M = EI theta'.  Away from loads
 * y' = A y with
 *
 *     A = [   0      1   1/kGS    0   ]
 *         [   0      0     0    1/EI  ]
 *         [ -w^2 m   0     0      0   ]
 *         [   0  -w^2 rhoI -1     0   ]
 *
 * whose characteristic polynomial is k^4 + p k^2 + q with
 * p = w^2 (rhoI/EI + m/kGS), q = (w^2 m/EI)(w^2 rhoI/kGS - 1): the
 * dispersion relation of docs/model.md (section 3) divided by kGS*EI.  By
 * Cayley-Hamilton the field matrix
 * is F(d) = expm(A d) = a0 I + a1 A + a2 A^2 + a3 A^3, where the a_i make the
 * polynomial match exp(k d) at the four roots k = +-k1, +-k2.  Splitting
 * exp(kd) into cosh(kd) (a function of s = k^2) and sinh(kd)/k gives the
 * a_i as divided differences over s1, s2, which are computed below without
 * cancellation: by series for small |k d| (the omega -> 0 limit, where A is
 * nilpotent and eigenvector methods break down) and by a product formula
 * otherwise.
 */
#include <math.h>
#include <string.h>

#include "track/track_internal.h"
#include "rail/rail_internal.h"

void wr__beam_init(wr_beam *b, const wr_rail *r, double omega)
{
    double w2 = omega * omega;
    wr_cplx p, q, disc, root, sa;
    b->omega = omega;
    wr__rail_moduli(r, omega, &b->EI, &b->kGS);
    b->m = r->rho * r->area;
    b->rhoI = r->rho * r->second_moment;
    p = w2 * (b->rhoI / b->EI + b->m / b->kGS);
    q = (w2 * b->m / b->EI) * (w2 * b->rhoI / b->kGS - 1.0);
    /* Roots of s^2 + p s + q = 0 without cancellation. */
    disc = p * p - 4.0 * q;
    root = csqrt(disc);
    if (creal(conj(p) * root) >= 0)
        sa = -0.5 * (p + root);
    else
        sa = -0.5 * (p - root);
    b->s1 = sa;
    b->s2 = (sa != 0) ? q / sa : 0.0;
    b->k1 = csqrt(b->s1);
    b->k2 = csqrt(b->s2);
}

void wr__beam_scaled_system(const wr_beam *b, double L0, double B, wr_cplx A[16], wr_cplx A2[16],
                            wr_cplx A3[16])
{
    double w2 = b->omega * b->omega;
    memset(A, 0, 16 * sizeof *A);
    A[1] = 1.0 / L0;
    A[2] = B / (b->kGS * L0 * L0 * L0);
    A[7] = B / (b->EI * L0);
    A[8] = -w2 * b->m * L0 * L0 * L0 / B;
    A[13] = -w2 * b->rhoI * L0 / B;
    A[14] = -1.0 / L0;
    wr__mat4_mul(A, A, A2);
    wr__mat4_mul(A2, A, A3);
}

/* cabs(z) < c, as cabs decides it, mostly without its hypot: the squared
 * modulus (a few ulps off) decides when it lies clearly on one side of c^2
 * (1e-10 relative is ample room for both roundings), cabs only in the band
 * between.  NaN, inf, overflow and underflow of the square decide as cabs
 * does.  The field coefficients ask this six times per position and
 * frequency of the kernel build. */
static int abs_below(wr_cplx z, double c)
{
    double re = creal(z), im = cimag(z), n2 = re * re + im * im, c2 = c * c;
    if (n2 < c2 * (1 - 1e-10))
        return 1;
    if (n2 > c2 * (1 + 1e-10))
        return 0;
    return cabs(z) < c;
}

/* sinh(z)/z, accurate near z = 0. */
static wr_cplx sinhc(wr_cplx z)
{
    if (abs_below(z, 0.1)) {
        wr_cplx z2 = z * z;
        return 1.0 + z2 / 6.0 * (1.0 + z2 / 20.0 * (1.0 + z2 / 42.0 * (1.0 + z2 / 72.0)));
    }
    return csinh(z) / z;
}

void wr__beam_field_coeffs(const wr_beam *b, double d, wr_cplx a[4])
{
    wr_cplx ka = b->k1 * d, kb = b->k2 * d;
    double d2 = d * d;
    if (abs_below(ka, 1.0) && abs_below(kb, 1.0)) {
        /* Series in x = (k1 d)^2, y = (k2 d)^2 with h_m = sum x^j y^(m-j):
         *   a2 = d^2 sum_{n>=1} h_{n-1}/(2n)!,  a3 = d^3 sum_{n>=1} h_{n-1}/(2n+1)!
         *   a0 = 1 - x y sum_{n>=2} h_{n-2}/(2n)!,  a1 = d (1 - x y sum h_{n-2}/(2n+1)!)
         * |x|, |y| < 1, so 14 terms leave less than 1/28! relative. */
        wr_cplx x = ka * ka, y = kb * kb, h_prev = 0.0, h = 1.0, ypow = 1.0;
        wr_cplx s_even = 0, s_odd = 0, t_even = 0, t_odd = 0;
        double fe = 2.0, fo = 6.0; /* (2n)!, (2n+1)! for n = 1 */
        int n;
        for (n = 1; n <= 14; n++) {
            /* here h = h_{n-1}, h_prev = h_{n-2} */
            s_even += h / fe;
            s_odd += h / fo;
            t_even += h_prev / fe;
            t_odd += h_prev / fo;
            ypow *= y;
            h_prev = h;
            h = x * h + ypow;
            fe *= (2.0 * n + 1) * (2.0 * n + 2);
            fo *= (2.0 * n + 2) * (2.0 * n + 3);
        }
        a[0] = 1.0 - x * y * t_even;
        a[1] = d * (1.0 - x * y * t_odd);
        a[2] = d2 * s_even;
        a[3] = d2 * d * s_odd;
        return;
    }
    {
        /* cosh a - cosh b = 2 sinh((a+b)/2) sinh((a-b)/2), a^2-b^2 = (a+b)(a-b) */
        wr_cplx sa = sinhc(ka);
        a[2] = 0.5 * d2 * sinhc(0.5 * (ka + kb)) * sinhc(0.5 * (ka - kb));
        a[3] = d2 * d * (sa - sinhc(kb)) / (ka * ka - kb * kb);
        a[0] = ccosh(ka) - a[2] * b->s1;
        a[1] = d * sa - a[3] * b->s1;
    }
}

void wr__mat4_mul(const wr_cplx A[16], const wr_cplx B[16], wr_cplx C[16])
{
    int i, j, k;
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++) {
            wr_cplx s = 0;
            for (k = 0; k < 4; k++)
                s += A[4 * i + k] * B[4 * k + j];
            C[4 * i + j] = s;
        }
}

int wr__mat4_solve(wr_cplx A[16], wr_cplx b[4], double tol)
{
    int i, j, k;
    double amax = 0;
    for (i = 0; i < 16; i++)
        if (cabs(A[i]) > amax)
            amax = cabs(A[i]);
    if (!(amax > 0) || !isfinite(amax))
        return -1;
    for (k = 0; k < 4; k++) {
        int piv = k;
        for (i = k + 1; i < 4; i++)
            if (cabs(A[4 * i + k]) > cabs(A[4 * piv + k]))
                piv = i;
        if (!(cabs(A[4 * piv + k]) > tol * amax))
            return -1;
        if (piv != k) {
            wr_cplx t;
            for (j = 0; j < 4; j++) {
                t = A[4 * k + j];
                A[4 * k + j] = A[4 * piv + j];
                A[4 * piv + j] = t;
            }
            t = b[k];
            b[k] = b[piv];
            b[piv] = t;
        }
        for (i = k + 1; i < 4; i++) {
            wr_cplx f = A[4 * i + k] / A[4 * k + k];
            for (j = k; j < 4; j++)
                A[4 * i + j] -= f * A[4 * k + j];
            b[i] -= f * b[k];
        }
    }
    for (i = 3; i >= 0; i--) {
        wr_cplx s = b[i];
        for (j = i + 1; j < 4; j++)
            s -= A[4 * i + j] * b[j];
        b[i] = s / A[4 * i + i];
    }
    return 0;
}

int wr__mat4_null(wr_cplx A[16], wr_cplx v[4])
{
    int col[4] = {0, 1, 2, 3};
    int i, j, k;
    wr_cplx x[4];
    for (k = 0; k < 3; k++) {
        int pi = k, pj = k;
        for (i = k; i < 4; i++)
            for (j = k; j < 4; j++)
                if (cabs(A[4 * i + j]) > cabs(A[4 * pi + pj])) {
                    pi = i;
                    pj = j;
                }
        if (!(cabs(A[4 * pi + pj]) > 0))
            return -1;
        if (pi != k)
            for (j = 0; j < 4; j++) {
                wr_cplx t = A[4 * k + j];
                A[4 * k + j] = A[4 * pi + j];
                A[4 * pi + j] = t;
            }
        if (pj != k) {
            int t = col[k];
            col[k] = col[pj];
            col[pj] = t;
            for (i = 0; i < 4; i++) {
                wr_cplx s = A[4 * i + k];
                A[4 * i + k] = A[4 * i + pj];
                A[4 * i + pj] = s;
            }
        }
        for (i = k + 1; i < 4; i++) {
            wr_cplx f = A[4 * i + k] / A[4 * k + k];
            for (j = k; j < 4; j++)
                A[4 * i + j] -= f * A[4 * k + j];
        }
    }
    /* Upper triangular 3x4 system with the last (permuted) unknown = 1. */
    x[3] = 1.0;
    for (i = 2; i >= 0; i--) {
        wr_cplx s = -A[4 * i + 3];
        for (j = i + 1; j < 3; j++)
            s -= A[4 * i + j] * x[j];
        x[i] = s / A[4 * i + i];
    }
    for (i = 0; i < 4; i++)
        v[col[i]] = x[i];
    return 0;
}

void wr__beam_field_matrix(const wr_cplx A[16], const wr_cplx A2[16], const wr_cplx A3[16],
                           const wr_cplx a[4], wr_cplx F[16])
{
    int i;
    for (i = 0; i < 16; i++)
        F[i] = a[1] * A[i] + a[2] * A2[i] + a[3] * A3[i];
    for (i = 0; i < 4; i++)
        F[5 * i] += a[0];
}
