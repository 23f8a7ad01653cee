/* swing_qp.c - dense primal-dual interior-point QP (Mehrotra predictor-corrector).
 * KKT: H x + g + G'lam = 0, G x + s = h, s.lam = 0, s, lam >= 0. Each Newton step eliminates
 * s and lam: (H + G' W G) dx = -rd - G'(W rp - rc/s), W = lam/s (one Cholesky of n x n). */
#include <math.h>
#include <string.h>
#include "swing_qp.h"
#include "swing_linalg.h"

#define QP_MAXIT 80
#define QP_TOL 1e-10

size_t swing_qp_memsize(int n, int m)
{
    return sizeof(double) * (size_t)(n * n + 5 * n + 8 * m);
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

int swing_qp_solve(int n, int m, const double *H, const double *g, const double *G,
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
