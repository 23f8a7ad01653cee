/* swing_qp.c - dense primal-dual interior-point QP (Mehrotra predictor-corrector).
 * KKT: H x + g + G'lam = 0, G x + s = h, s.lam = 0, s, lam >= 0. Each Newton step eliminates
 * s and lam: (H + G' W G) dx = -rd - G'(W rp - rc/s), W = lam/s (one Cholesky of n x n). */
#include <math.h>
#include <string.h>
#include "swing_qp.h"
#include "swing_linalg.h"

#define QP_MAXIT 80
#define QP_TOL 1e-9

size_t swing_qp_memsize(int n, int m)
{
    const size_t ipm = (size_t)(n * n + 5 * n + 8 * m);
    /* + ints: active set (n), row nonzero counts (m) and column indices (m n) */
    const size_t gi = (size_t)(2 * n * n + 6 * n + 2 + 2 * m + m * n)
                      + ((size_t)(n + 3 * m + m * n) * sizeof(int) + sizeof(double) - 1) / sizeof(double);
    return sizeof(double) * (ipm > gi ? ipm : gi);
}

static double max_step(int m, const double *v, const double *dv)
{
    double a = 1.0;
    int i;
    for (i = 0; i < m; i++)
        if (dv[i] < 0.0 && -v[i] / dv[i] < a)
            a = -v[i] / dv[i];
    return a;
}

/* Newton direction for a given complementarity residual rc. */
static int direction(int n, int m, const double *K, const double *G, const double *rd,
                     const double *rp, const double *rc, const double *s, const double *lam,
                     double *dx, double *ds, double *dl)
{
    int i, j;
    for (j = 0; j < n; j++)
        dx[j] = -rd[j];
    for (i = 0; i < m; i++) {
        const double c = lam[i] / s[i] * rp[i] - rc[i] / s[i];
        const double *Gi = G + i * n;
        for (j = 0; j < n; j++)
            dx[j] -= Gi[j] * c;
    }
    swing_chol_solve(K, n, dx);
    for (i = 0; i < m; i++) {
        const double *Gi = G + i * n;
        double gd = 0.0;
        for (j = 0; j < n; j++)
            gd += Gi[j] * dx[j];
        ds[i] = -rp[i] - gd;
        dl[i] = -(rc[i] + lam[i] * ds[i]) / s[i];
    }
    return 0;
}

int swing_qp_solve_ipm(int n, int m, const double *H, const double *g, const double *G,
                       const double *h, double *x, double *lam, void *work, int *iters)
{
    double *K = (double *)work, *rd = K + n * n, *dx = rd + n, *dxa = dx + n, *gnorm_tmp = dxa + n;
    double *s = gnorm_tmp + 2 * n, *rp = s + m, *rc = rp + m, *ds = rc + m, *dl = ds + m;
    double *dsa = dl + m, *dla = dsa + m, *w = dla + m;
    double gn = 0.0, hn = 0.0;
    int it, i, j, k, status = SWING_QP_MAXITER;

    /* Starting point as in CVXOPT's coneqp: [H G'; G -I][x; z] = [-g; h], i.e.
     * (H + G'G) x = -g + G'h, s = h - G x, z = -s (dual residual zero), then both shifted
     * into the positive orthant. */
    for (j = 0; j < n; j++) {
        x[j] = -g[j];
        if (fabs(g[j]) > gn)
            gn = fabs(g[j]);
    }
    memcpy(K, H, sizeof(double) * (size_t)(n * n));
    for (i = 0; i < m; i++) {
        const double *Gi = G + i * n;
        if (fabs(h[i]) > hn)
            hn = fabs(h[i]);
        for (j = 0; j < n; j++) {
            x[j] += Gi[j] * h[i];
            if (Gi[j] != 0.0)
                for (k = 0; k <= j; k++)
                    K[j * n + k] += Gi[j] * Gi[k];
        }
    }
    for (j = 0; j < n; j++) {
        for (k = 0; k < j; k++)
            K[k * n + j] = K[j * n + k];
        K[j * n + j] += 1e-12 * (1.0 + K[j * n + j]);
    }
    if (swing_chol_factor(K, n) != 0) {
        if (iters)
            *iters = 0;
        return SWING_QP_NUMERIC;
    }
    swing_chol_solve(K, n, x);
    {
        double smin = HUGE_VAL, zmin = HUGE_VAL;
        for (i = 0; i < m; i++) {
            const double *Gi = G + i * n;
            double v = h[i];
            for (j = 0; j < n; j++)
                v -= Gi[j] * x[j];
            s[i] = v;
            lam[i] = -v;
            if (s[i] < smin)
                smin = s[i];
            if (lam[i] < zmin)
                zmin = lam[i];
        }
        for (i = 0; i < m; i++) {
            if (smin <= 0.0)
                s[i] += 1.0 - smin;
            if (zmin <= 0.0)
                lam[i] += 1.0 - zmin;
        }
    }
    for (it = 0; it < QP_MAXIT; it++) {
        double mu = 0.0, rdn = 0.0, rpn = 0.0, a_aff, mu_aff, sigma, a;
        for (j = 0; j < n; j++) {
            double v = g[j];
            for (k = 0; k < n; k++)
                v += H[j * n + k] * x[k];
            rd[j] = v;
        }
        for (i = 0; i < m; i++) {
            const double *Gi = G + i * n;
            double v = s[i] - h[i];
            for (j = 0; j < n; j++) {
                v += Gi[j] * x[j];
                rd[j] += Gi[j] * lam[i];
            }
            rp[i] = v;
            mu += s[i] * lam[i];
            if (fabs(v) > rpn)
                rpn = fabs(v);
        }
        for (j = 0; j < n; j++)
            if (fabs(rd[j]) > rdn)
                rdn = fabs(rd[j]);
        mu = m > 0 ? mu / m : 0.0;
        if (rdn <= QP_TOL * (1.0 + gn) && rpn <= QP_TOL * (1.0 + hn) && mu <= QP_TOL * (1.0 + gn)) {
            status = SWING_QP_SOLVED;
            break;
        }
        /* K = H + G' W G */
        memcpy(K, H, sizeof(double) * (size_t)(n * n));
        for (i = 0; i < m; i++) {
            const double *Gi = G + i * n;
            w[i] = lam[i] / s[i];
            for (j = 0; j < n; j++) {
                const double wg = w[i] * Gi[j];
                if (wg != 0.0)
                    for (k = 0; k <= j; k++)
                        K[j * n + k] += wg * Gi[k];
            }
        }
        for (j = 0; j < n; j++) {
            for (k = 0; k < j; k++)
                K[k * n + j] = K[j * n + k];
            K[j * n + j] += 1e-12 * (1.0 + K[j * n + j]);
        }
        if (swing_chol_factor(K, n) != 0) {
            status = SWING_QP_NUMERIC;
            break;
        }
        /* predictor */
        for (i = 0; i < m; i++)
            rc[i] = s[i] * lam[i];
        direction(n, m, K, G, rd, rp, rc, s, lam, dxa, dsa, dla);
        a_aff = max_step(m, s, dsa);
        a = max_step(m, lam, dla);
        if (a < a_aff)
            a_aff = a;
        mu_aff = 0.0;
        for (i = 0; i < m; i++)
            mu_aff += (s[i] + a_aff * dsa[i]) * (lam[i] + a_aff * dla[i]);
        mu_aff = m > 0 ? mu_aff / m : 0.0;
        sigma = mu > 0.0 ? pow(mu_aff / mu, 3.0) : 0.0;
        if (sigma > 1.0)
            sigma = 1.0;
        /* corrector */
        for (i = 0; i < m; i++)
            rc[i] = s[i] * lam[i] + dsa[i] * dla[i] - sigma * mu;
        direction(n, m, K, G, rd, rp, rc, s, lam, dx, ds, dl);
        a = max_step(m, s, ds);
        {
            double al = max_step(m, lam, dl);
            if (al < a)
                a = al;
        }
        a = a < 1.0 ? 0.99 * a : 1.0;
        for (j = 0; j < n; j++)
            x[j] += a * dx[j];
        for (i = 0; i < m; i++) {
            s[i] += a * ds[i];
            lam[i] += a * dl[i];
            if (s[i] < 1e-300)
                s[i] = 1e-300;
            if (lam[i] < 1e-300)
                lam[i] = 1e-300;
        }
    }
    if (iters)
        *iters = it;
    return status;
}

/* ---- Goldfarb-Idnani dual active-set method ------------------------------------------------
 * Goldfarb & Idnani, Math. Programming 27 (1983): start at the unconstrained minimum, add the
 * most violated constraint, move along the primal/dual directions, drop constraints whose
 * multiplier would turn negative. J = L^-T Q and the upper-triangular R are kept by Givens
 * rotations, so each step costs O(n^2) plus O(m n) to find the most violated row. Exact, and
 * fast when few constraints are active - the SQP's case. Requires H positive definite. */

static void givens(double a, double b, double *c, double *s)
{
    const double r = hypot(a, b);
    if (r == 0.0) {
        *c = 1.0;
        *s = 0.0;
    } else {
        *c = a / r;
        *s = b / r;
    }
}

int swing_qp_solve(int n, int m, const double *H, const double *g, const double *G,
                   const double *h, double *x, double *lam, void *work, int *iters)
{
    double *J = (double *)work, *R = J + n * n, *d = R + n * n, *z = d + n, *r = z + n;
    double *u = r + n + 1, *sl = u + n + 1, *rn = sl + m, *tmp = rn + m, *gv = tmp + n;
    /* the int arrays are carved from the same double-aligned caller buffer (alignment of int
     * divides that of double): a storage reuse, not a reinterpretation of values */
    /* cppcheck-suppress invalidPointerCast */
    int *act = (int *)(gv + m * n), *nnz = act + n, *col = nnz + m, *gs = col + m * n, *g2 = gs + m;
    int q = 0, it, i, j, k, status = SWING_QP_MAXITER, ng = 0;
    const int maxit = 10 * (n + m) + 50;
    double gnorm = 0.0;

    /* H = L L', J = L^-T (columns), x = -H^-1 g */
    memcpy(J, H, sizeof(double) * (size_t)(n * n));
    if (swing_chol_factor(J, n) != 0) {
        if (iters)
            *iters = 0;
        return SWING_QP_NUMERIC;
    }
    for (j = 0; j < n; j++) {
        x[j] = -g[j];
        if (fabs(g[j]) > gnorm)
            gnorm = fabs(g[j]);
    }
    swing_chol_solve(J, n, x);
    /* invert L^T column by column into R (scratch), then J = L^-T */
    for (j = 0; j < n; j++) {
        for (i = 0; i < n; i++)
            tmp[i] = (i == j) ? 1.0 : 0.0;
        /* solve L^T y = e_j (back substitution with the lower factor) */
        for (i = n - 1; i >= 0; i--) {
            double s = tmp[i];
            for (k = i + 1; k < n; k++)
                s -= J[k * n + i] * tmp[k];
            tmp[i] = s / J[i * n + i];
        }
        for (i = 0; i < n; i++)
            R[i * n + j] = tmp[i];
    }
    memcpy(J, R, sizeof(double) * (size_t)(n * n));
    memset(R, 0, sizeof(double) * (size_t)(n * n));
    for (i = 0; i < m; i++) {
        /* rows are sparse (a torque row touches <= 9 variables): keep their nonzero columns
         * and values packed (gv), so the scans below read them in sequence */
        const double *Gi = G + i * n;
        double nn = 0.0;
        nnz[i] = 0;
        for (j = 0; j < n; j++)
            if (Gi[j] != 0.0) {
                nn += Gi[j] * Gi[j];
                gv[i * n + nnz[i]] = Gi[j];
                col[i * n + nnz[i]++] = j;
            }
        rn[i] = nn > 0.0 ? 1.0 / sqrt(nn) : 0.0; /* violations are compared per unit normal */
        lam[i] = 0.0;
        /* rows in groups gs[g] (g2[g]: with row gs[g] + 1): row i + 1 pairs with row i when it
         * is row i negated except its last nonzero, which is equal (the two sides of a bound
         * |c| <= 1 beside the SQP's elastic slack column). With a = the negated part of G_i x
         * and e = the last term, G_i x = a + e and G_{i+1} x = e - a: half the scan below. */
        if (ng > 0 && !g2[ng - 1] && gs[ng - 1] == i - 1 && nnz[i] == nnz[i - 1] && nnz[i] > 0) {
            const int L = nnz[i], *c0 = col + (i - 1) * n, *c1 = col + i * n;
            const double *g0 = gv + (i - 1) * n, *g1 = gv + i * n;
            int same = c0[L - 1] == c1[L - 1] && g0[L - 1] == g1[L - 1];
            for (k = 0; k + 1 < L && same; k++)
                same = c0[k] == c1[k] && g0[k] == -g1[k];
            if (same) {
                g2[ng - 1] = 1;
                continue;
            }
        }
        gs[ng] = i;
        g2[ng++] = 0;
    }

    for (it = 0; it < maxit; it++) {
        /* most violated row: s_i = h_i - G_i x < 0, scaled by |G_i| */
        int p = -1, gg;
        double worst = 0.0, sp;
        for (gg = 0; gg < ng; gg++) {
            /* lam marks the active set while iterating */
            const int i0 = gs[gg], L = nnz[i0], *ci = col + i0 * n;
            const int on0 = lam[i0] == 0.0 && rn[i0] != 0.0;
            const int on1 = g2[gg] && lam[i0 + 1] == 0.0 && rn[i0 + 1] != 0.0;
            const double *gi = gv + i0 * n;
            double a = 0.0, e = 0.0, v;
            if (!on0 && !on1)
                continue;
            for (k = 0; k + 1 < L; k++)
                a += gi[k] * x[ci[k]];
            if (L > 0)
                e = gi[L - 1] * x[ci[L - 1]];
            if (on0) {
                v = h[i0] - (a + e);
                sl[i0] = v;
                v *= rn[i0];
                if (v < worst) {
                    worst = v;
                    p = i0;
                }
            }
            if (on1) {
                v = h[i0 + 1] - (e - a);
                sl[i0 + 1] = v;
                v *= rn[i0 + 1];
                if (v < worst) {
                    worst = v;
                    p = i0 + 1;
                }
            }
        }
        if (p < 0 || worst > -1e-11 * (1.0 + gnorm)) {
            status = SWING_QP_SOLVED;
            break;
        }
        u[q] = 0.0;
        sp = sl[p];
        for (;;) {
            /* d = J' n+ with n+ = -G_p (the row as a >= constraint) */
            double t1 = HUGE_VAL, t2 = HUGE_VAL, zn = 0.0, t;
            int kdrop = -1;
            const double *gp = gv + p * n;
            const int *cp = col + p * n;
            for (j = 0; j < n; j++)
                d[j] = 0.0;
            for (k = 0; k < nnz[p]; k++) {
                const double *Jr = J + cp[k] * n, gk = gp[k];
                for (j = 0; j < n; j++)
                    d[j] -= Jr[j] * gk;
            }
            for (i = 0; i < n; i++) { /* z = J2 d2 */
                double s = 0.0;
                for (j = q; j < n; j++)
                    s += J[i * n + j] * d[j];
                z[i] = s;
            }
            for (j = q - 1; j >= 0; j--) { /* r = R^-1 d1 */
                double s = d[j];
                for (k = j + 1; k < q; k++)
                    s -= R[j * n + k] * r[k];
                r[j] = s / R[j * n + j];
            }
            for (j = 0; j < q; j++)
                if (r[j] > 0.0 && u[j] / r[j] < t1) {
                    t1 = u[j] / r[j];
                    kdrop = j;
                }
            for (k = 0; k < nnz[p]; k++)
                zn -= z[cp[k]] * gp[k];
            if (fabs(zn) > 1e-14 * (1.0 + gnorm))
                t2 = -sp / zn;
            if (t1 == HUGE_VAL && t2 == HUGE_VAL) {
                status = SWING_QP_INFEASIBLE;
                goto done;
            }
            t = t1 < t2 ? t1 : t2;
            if (t2 < HUGE_VAL) {
                for (i = 0; i < n; i++)
                    x[i] += t * z[i];
                sp += t * zn;
            }
            for (j = 0; j < q; j++)
                u[j] -= t * r[j];
            u[q] += t;
            if (t2 <= t1) {
                /* full step: add p. Givens from the bottom zero d[q+1..n-1] into d[q] */
                for (j = n - 1; j > q; j--) {
                    double c, s;
                    givens(d[j - 1], d[j], &c, &s);
                    d[j - 1] = c * d[j - 1] + s * d[j];
                    d[j] = 0.0;
                    for (i = 0; i < n; i++) {
                        const double a = J[i * n + j - 1], b = J[i * n + j];
                        J[i * n + j - 1] = c * a + s * b;
                        J[i * n + j] = -s * a + c * b;
                    }
                }
                for (j = 0; j <= q; j++)
                    R[j * n + q] = d[j];
                act[q] = p;
                q++;
                break;
            }
            /* partial step: drop active constraint kdrop, re-triangularise R, rotate J */
            {
                const double uq = u[q];
                for (j = kdrop; j < q - 1; j++) {
                    act[j] = act[j + 1];
                    u[j] = u[j + 1];
                    for (i = 0; i < q; i++)
                        R[i * n + j] = R[i * n + j + 1];
                }
                for (j = kdrop; j < q - 1; j++) {
                    double c, s;
                    givens(R[j * n + j], R[(j + 1) * n + j], &c, &s);
                    for (k = j; k < q - 1; k++) {
                        const double a = R[j * n + k], b = R[(j + 1) * n + k];
                        R[j * n + k] = c * a + s * b;
                        R[(j + 1) * n + k] = -s * a + c * b;
                    }
                    for (i = 0; i < n; i++) {
                        const double a = J[i * n + j], b = J[i * n + j + 1];
                        J[i * n + j] = c * a + s * b;
                        J[i * n + j + 1] = -s * a + c * b;
                    }
                }
                q--;
                for (i = 0; i <= q; i++)
                    R[i * n + q] = 0.0;
                u[q] = uq;
            }
        }
        for (i = 0; i < m; i++)
            lam[i] = 0.0;
        for (k = 0; k < q; k++)
            lam[act[k]] = 1.0;
    }
done:
    for (i = 0; i < m; i++)
        lam[i] = 0.0;
    for (k = 0; k < q; k++)
        lam[act[k]] = u[k] > 0.0 ? u[k] : 0.0;
    if (iters)
        *iters = it;
    return status;
}
