/* swing_spline.c - uniform cubic B-spline evaluation, boundary elimination and fits
 * (report section 1.3.3 eq. 1.19-1.22, section 2.1 eq. 2.5-2.8). */
#include <math.h>
#include <string.h>
#include "swing_spline.h"
#include "swing_linalg.h"
#include "swing_status.h"

void swing_spline_basis(double u, double b[4], double db[4], double ddb[4])
{
    const double v = 1.0 - u, u2 = u * u, u3 = u2 * u;
    /* rows of (1/6)[u^3 u^2 u 1] M_B, eq. 1.20, and their u-derivatives (eq. 1.21) */
    if (b) {
        b[0] = v * v * v / 6.0;
        b[1] = (3.0 * u3 - 6.0 * u2 + 4.0) / 6.0;
        b[2] = (-3.0 * u3 + 3.0 * u2 + 3.0 * u + 1.0) / 6.0;
        b[3] = u3 / 6.0;
    }
    if (db) {
        db[0] = -0.5 * v * v;
        db[1] = 1.5 * u2 - 2.0 * u;
        db[2] = -1.5 * u2 + u + 0.5;
        db[3] = 0.5 * u2;
    }
    if (ddb) {
        ddb[0] = v;
        ddb[1] = 3.0 * u - 2.0;
        ddb[2] = 1.0 - 3.0 * u;
        ddb[3] = u;
    }
}

void swing_spline_locate(int n_ctrl, double tf_s, double t_s, int *seg, double *u)
{
    const int nseg = n_ctrl - 3;
    const double h = tf_s / nseg;
    double x = t_s / h;
    int s;
    if (!(x > 0.0))
        x = 0.0;
    if (x > nseg)
        x = nseg;
    s = (int)floor(x);
    if (s > nseg - 1)
        s = nseg - 1;
    *seg = s;
    *u = x - s;
}

void swing_spline_eval(int n_ctrl, const double *p, double tf_s, double t_s, double *q,
                       double *qd, double *qdd)
{
    double b[4], db[4], ddb[4], u, h = tf_s / (n_ctrl - 3);
    int s, a;
    swing_spline_locate(n_ctrl, tf_s, t_s, &s, &u);
    swing_spline_basis(u, b, db, ddb);
    if (q)
        *q = 0.0;
    if (qd)
        *qd = 0.0;
    if (qdd)
        *qdd = 0.0;
    for (a = 0; a < 4; a++) {
        if (q)
            *q += b[a] * p[s + a];
        if (qd)
            *qd += db[a] * p[s + a] / h;
        if (qdd)
            *qdd += ddb[a] * p[s + a] / (h * h);
    }
}

void swing_spline_expand(int n_ctrl, double tf_s, const double bc[4], const double *free_pts,
                         double *p)
{
    const int m = n_ctrl - 1;
    const double h = tf_s / (n_ctrl - 3);
    int j;
    for (j = 2; j <= m - 2; j++)
        p[j] = free_pts[j - 2];
    /* eq. 2.5/2.6 at u = 0 of segment 0, eq. 2.7/2.8 at u = 1 of the last segment */
    p[0] = p[2] - 2.0 * h * bc[1];
    p[1] = 1.5 * bc[0] - 0.5 * p[2] + 0.5 * h * bc[1];
    p[m] = p[m - 2] + 2.0 * h * bc[3];
    p[m - 1] = 1.5 * bc[2] - 0.5 * p[m - 2] - 0.5 * h * bc[3];
}

void swing_spline_expand_dh(int n_ctrl, const double bc[4], double *dp_dh)
{
    const int m = n_ctrl - 1;
    int j;
    for (j = 0; j <= m; j++)
        dp_dh[j] = 0.0;
    dp_dh[0] = -2.0 * bc[1];
    dp_dh[1] = 0.5 * bc[1];
    dp_dh[m] = 2.0 * bc[3];
    dp_dh[m - 1] = -0.5 * bc[3];
}

void swing_cubic_eval(double tf_s, const double bc[4], double t_s, double *q, double *qd,
                      double *qdd)
{
    const double T = tf_s, d = bc[2] - bc[0];
    const double a2 = (3.0 * d - (2.0 * bc[1] + bc[3]) * T) / (T * T);
    const double a3 = (-2.0 * d + (bc[1] + bc[3]) * T) / (T * T * T);
    const double t = t_s;
    if (q)
        *q = bc[0] + bc[1] * t + a2 * t * t + a3 * t * t * t;
    if (qd)
        *qd = bc[1] + 2.0 * a2 * t + 3.0 * a3 * t * t;
    if (qdd)
        *qdd = 2.0 * a2 + 6.0 * a3 * t;
}

void swing_spline_fit_cubic(int n_ctrl, double tf_s, const double bc[4], double *p)
{
    const double h = tf_s / (n_ctrl - 3);
    int j;
    /* For a cubic c, (p_{j-1} + 4 p_j + p_{j+1})/6 = c(t_j) holds exactly when
     * p_j = c(t_j) - h^2/6 c''(t_j): polynomial reproduction of the uniform cubic B-spline. */
    for (j = 0; j < n_ctrl; j++) {
        double c, cdd, t = (j - 1) * h;
        swing_cubic_eval(tf_s, bc, t, &c, 0, &cdd);
        p[j] = c - h * h / 6.0 * cdd;
    }
}

int swing_spline_refit(int n_old, const double *p_old, int n_new, double tf_s, const double bc[4],
                       double *p_new)
{
    /* Least squares on the new free points (the boundary states stay exact): position,
     * velocity and acceleration, the latter two scaled by h and h^2 of the new spline so the
     * three weigh alike, on 16 points per new segment. Matching accelerations matters: the
     * effort is a function of them, and a position-only fit of a 9-segment optimum by 8 segments
     * had 7x its effort. Exact when the new knots refine the old ones. */
    enum { NF_MAX = SWING_SPLINE_MAX_CTRL - 4 };
    double A[NF_MAX * NF_MAX];
    double g[NF_MAX], basep[SWING_SPLINE_MAX_CTRL];
    double freev[NF_MAX];
    const int nf = n_new - 4, nseg = n_new - 3, per = 16;
    const double h = tf_s / nseg;
    int i, j, k, s, c;
    if (n_old < SWING_SPLINE_MIN_CTRL || n_new < SWING_SPLINE_MIN_CTRL
        || n_old > SWING_SPLINE_MAX_CTRL || n_new > SWING_SPLINE_MAX_CTRL || !(tf_s > 0.0))
        return SWING_STATUS_EINVAL;
    memset(A, 0, sizeof(A));
    memset(g, 0, sizeof(g));
    memset(freev, 0, sizeof(freev));
    swing_spline_expand(n_new, tf_s, bc, freev, basep);
    for (s = 0; s < nseg; s++)
        for (k = 0; k <= per; k++) {
            const double u = (double)k / per, t = (s + u) * h;
            double tg[3], bb[3][4];
            swing_spline_eval(n_old, p_old, tf_s, t, &tg[0], &tg[1], &tg[2]);
            tg[1] *= h; /* dq/du */
            tg[2] *= h * h;
            swing_spline_basis(u, bb[0], bb[1], bb[2]);
            for (c = 0; c < 3; c++) {
                double row[NF_MAX], q0 = 0.0;
                for (j = 0; j < nf; j++)
                    row[j] = 0.0;
                for (i = 0; i < 4; i++) {
                    /* d p_idx / d free_j: identity for free points, -1/2 for the eliminated
                     * neighbours p_1 and p_{m-1}, 1 for p_0 and p_m (swing_spline_expand) */
                    const int idx = s + i;
                    for (j = 0; j < nf; j++) {
                        double d = 0.0;
                        if (idx == j + 2)
                            d = 1.0;
                        if (j == 0 && idx == 0)
                            d = 1.0;
                        if (j == 0 && idx == 1)
                            d = -0.5;
                        if (j == nf - 1 && idx == n_new - 1)
                            d += 1.0;
                        if (j == nf - 1 && idx == n_new - 2)
                            d += -0.5;
                        row[j] += bb[c][i] * d;
                    }
                    q0 += bb[c][i] * basep[idx];
                }
                for (i = 0; i < nf; i++) {
                    g[i] += row[i] * (tg[c] - q0);
                    for (j = 0; j < nf; j++)
                        A[i * nf + j] += row[i] * row[j];
                }
            }
        }
    if (swing_chol_factor(A, nf) != 0)
        return SWING_STATUS_ENUMERIC;
    swing_chol_solve(A, nf, g);
    swing_spline_expand(n_new, tf_s, bc, g, p_new);
    return SWING_STATUS_OK;
}

/* ---- general boundary conditions (swing_spline.h) -------------------------------------------- */

static int popcount3(unsigned m)
{
    return (int)((m & 1u) + ((m >> 1) & 1u) + ((m >> 2) & 1u));
}

void swing_spline_bc_from4(const double bc4[4], swing_spline_bc *bc)
{
    memset(bc, 0, sizeof(*bc));
    bc->fixed[0] = bc->fixed[1] = SWING_BC_DEFAULT;
    bc->val[0][0] = bc4[0];
    bc->val[0][1] = bc4[1];
    bc->val[1][0] = bc4[2];
    bc->val[1][1] = bc4[3];
}

int swing_spline_bc_layout(int n_ctrl, const swing_spline_bc *bc, int *lo, int *hi)
{
    const int m = n_ctrl - 1;
    *lo = popcount3(bc->fixed[0] & 7u);
    *hi = m - popcount3(bc->fixed[1] & 7u);
    /* the start's eliminated points must not reach the end's three, and vice versa */
    if (n_ctrl < SWING_SPLINE_MIN_CTRL || n_ctrl > SWING_SPLINE_MAX_CTRL || *lo - 1 >= m - 2
        || *hi + 1 <= 2)
        return SWING_STATUS_EINVAL;
    return SWING_STATUS_OK;
}

/* One end: outer point a, then b, c (indices ia, ib, ic); s = +1 at the start, -1 at the end
 * (c - a = 2 s h qd). Terms in q, V = s h qd, A = h^2 qdd go to e0, e1 (per h), e2 (per h^2). */
static void end_deps(unsigned fixed, const double val[3], double s, int ia, int ib, int ic,
                     swing_spline_dep *dep)
{
    const double q = val[0], V = s * val[1], A = val[2];
    swing_spline_dep *a = dep + ia, *b = dep + ib, *c = dep + ic;
#define SET0(d, E0, E1, E2) ((d)->n = 0, (d)->e0 = (E0), (d)->e1 = (E1), (d)->e2 = (E2))
    switch (fixed & 7u) {
    case SWING_BC_Q | SWING_BC_QD | SWING_BC_QDD:
        SET0(a, q, -V, A / 3.0);
        SET0(b, q, 0.0, -A / 6.0);
        SET0(c, q, V, A / 3.0);
        break;
    case SWING_BC_Q | SWING_BC_QD:      /* eq. 2.5/2.6 (2.7/2.8 mirrored), c free */
        SET0(a, 0.0, -2.0 * V, 0.0);
        a->n = 1, a->f[0] = ic, a->c[0] = 1.0;
        SET0(b, 1.5 * q, 0.5 * V, 0.0);
        b->n = 1, b->f[0] = ic, b->c[0] = -0.5;
        break;
    case SWING_BC_Q | SWING_BC_QDD:
        SET0(a, 2.0 * q, 0.0, 2.0 * A / 3.0);
        a->n = 1, a->f[0] = ic, a->c[0] = -1.0;
        SET0(b, q, 0.0, -A / 6.0);
        break;
    case SWING_BC_QD | SWING_BC_QDD:
        SET0(a, 0.0, -2.0 * V, 0.0);
        a->n = 1, a->f[0] = ic, a->c[0] = 1.0;
        SET0(b, 0.0, -V, -A / 2.0);
        b->n = 1, b->f[0] = ic, b->c[0] = 1.0;
        break;
    case SWING_BC_Q:
        SET0(a, 6.0 * q, 0.0, 0.0);
        a->n = 2, a->f[0] = ib, a->c[0] = -4.0, a->f[1] = ic, a->c[1] = -1.0;
        break;
    case SWING_BC_QD:
        SET0(a, 0.0, -2.0 * V, 0.0);
        a->n = 1, a->f[0] = ic, a->c[0] = 1.0;
        break;
    case SWING_BC_QDD:
        SET0(a, 0.0, 0.0, A);
        a->n = 2, a->f[0] = ib, a->c[0] = 2.0, a->f[1] = ic, a->c[1] = -1.0;
        break;
    default:
        break;
    }
#undef SET0
}

void swing_spline_bc_deps(int n_ctrl, const swing_spline_bc *bc, swing_spline_dep *dep)
{
    const int m = n_ctrl - 1;
    int j;
    for (j = 0; j < n_ctrl; j++) {
        memset(dep + j, 0, sizeof(*dep));
        dep[j].n = -1;
    }
    end_deps(bc->fixed[0], bc->val[0], 1.0, 0, 1, 2, dep);
    end_deps(bc->fixed[1], bc->val[1], -1.0, m, m - 1, m - 2, dep);
}

/* p = e0 + sum c_k p_{f_k} + e1 h + e2 h^2, in this order (for the default mask the same
 * rounding as swing_spline_expand: the scalings by 2 and 1/2 are exact). */
static double dep_value(const swing_spline_dep *d, const double *p, double h)
{
    double v = d->e0;
    int k;
    for (k = 0; k < d->n; k++)
        v += d->c[k] * p[d->f[k]];
    v += d->e1 * h;
    if (d->e2 != 0.0)
        v += d->e2 * h * h;
    return v;
}

void swing_spline_expand_bc(int n_ctrl, double tf_s, const swing_spline_bc *bc,
                            const double *free_pts, double *p)
{
    swing_spline_dep dep[SWING_SPLINE_MAX_CTRL];
    const double h = tf_s / (n_ctrl - 3);
    int lo, hi, j;
    if (bc->fixed[0] == SWING_BC_DEFAULT && bc->fixed[1] == SWING_BC_DEFAULT) {
        const double bc4[4] = {bc->val[0][0], bc->val[0][1], bc->val[1][0], bc->val[1][1]};
        swing_spline_expand(n_ctrl, tf_s, bc4, free_pts, p);
        return;
    }
    if (swing_spline_bc_layout(n_ctrl, bc, &lo, &hi) != SWING_STATUS_OK)
        return;
    swing_spline_bc_deps(n_ctrl, bc, dep);
    for (j = lo; j <= hi; j++)
        p[j] = free_pts[j - lo];
    for (j = 0; j < n_ctrl; j++)
        if (dep[j].n >= 0)
            p[j] = dep_value(dep + j, p, h);
}
