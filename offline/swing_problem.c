/* swing_problem.c - effort objective, exact gradient, Gauss-Newton Hessian and constraints of
 * the trajectory problem (report section 2.5), in the boundary-eliminated decision vector. */
#include <math.h>
#include <string.h>
#include "swing_problem.h"
#include "swing_status.h"

#define MAXL 9   /* a point depends on <= 4 free points per joint plus t_f */

void swing_gauss_legendre(int n, double *u, double *w)
{
    const double pi = 3.14159265358979323846;
    int i, it, k;
    for (i = 0; i < n; i++) {
        double x = cos(pi * (i + 0.75) / (n + 0.5)), dp = 1.0;
        for (it = 0; it < 100; it++) {
            double p0 = 1.0, p1 = x, dx;
            for (k = 2; k <= n; k++) {
                double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = n * (x * p1 - p0) / (x * x - 1.0);
            dx = p1 / dp;
            x -= dx;
            if (fabs(dx) < 1e-16)
                break;
        }
        u[n - 1 - i] = 0.5 * (x + 1.0);
        w[n - 1 - i] = 1.0 / ((1.0 - x * x) * dp * dp); /* 2/((1-x^2)P'^2), halved for [0,1] */
    }
}

/* Control point idx of a joint depends on exactly one free point: which one, with what factor
 * (swing_spline_expand: p_0 = p_2 - 2 h w0, p_1 = 1.5 th0 - p_2/2 + h w0/2, mirrored at t_f). */
static int point_dep(int n_ctrl, int idx, double *coef)
{
    const int m = n_ctrl - 1;
    if (idx == 0) { *coef = 1.0; return 0; }
    if (idx == 1) { *coef = -0.5; return 0; }
    if (idx == m) { *coef = 1.0; return m - 4; }
    if (idx == m - 1) { *coef = -0.5; return m - 4; }
    *coef = 1.0;
    return idx - 2;
}

static void grid_default(swing_problem *pb, int per_seg)
{
    int s, k;
    pb->npts = 0;
    for (s = 0; s < pb->nseg; s++)
        for (k = 0; k < per_seg && pb->npts < SWING_PROBLEM_MAX_PTS; k++) {
            pb->pt_seg[pb->npts] = s;
            pb->pt_u[pb->npts] = (double)k / per_seg;
            pb->npts++;
        }
    if (pb->npts < SWING_PROBLEM_MAX_PTS) { /* the final instant */
        pb->pt_seg[pb->npts] = pb->nseg - 1;
        pb->pt_u[pb->npts] = 1.0;
        pb->npts++;
    }
}

int swing_problem_init(swing_problem *pb, const swing_task *task, int n_ctrl)
{
    int j;
    if (n_ctrl == 0)
        n_ctrl = task->n_ctrl;
    if (n_ctrl < SWING_SPLINE_MIN_CTRL || n_ctrl > SWING_SPLINE_MAX_CTRL)
        return SWING_STATUS_EINVAL;
    memset(pb, 0, sizeof(*pb));
    pb->model = task->model;
    pb->n_ctrl = n_ctrl;
    pb->nseg = n_ctrl - 3;
    pb->nf = n_ctrl - 4;
    pb->tf_free = 1;
    pb->nx = 2 * pb->nf + 1;
    for (j = 0; j < 2; j++) {
        pb->bc[j][0] = task->q0[j];
        pb->bc[j][1] = task->q0[2 + j];
        pb->bc[j][2] = task->qf[j];
        pb->bc[j][3] = task->qf[2 + j];
        pb->tau_max_Nm[j] = task->tau_max_Nm[j];
        pb->qd_max_rad_s[j] = task->qd_max_rad_s[j];
    }
    pb->tf_min_s = task->tf_min_s;
    pb->tf_max_s = task->tf_max_s;
    pb->tf_fixed_s = task->tf_guess_s;
    pb->pt_bound_rad = 50.0;
    pb->nquad = SWING_PROBLEM_DEFAULT_QUAD;
    swing_gauss_legendre(pb->nquad, pb->quad_u, pb->quad_w);
    pb->tau_mode = task->tau_mode;
    /* impose the hard bound a hair inside (1e-7 relative): the solver meets constraints to
     * 1e-8 relative, so the verified margin against the true bound stays >= 0 */
    pb->tau_shrink_Nm = 1e-7 * (task->tau_max_Nm[0] < task->tau_max_Nm[1] ? task->tau_max_Nm[0]
                                                                          : task->tau_max_Nm[1]);
    pb->tau_shrink_base_Nm = pb->tau_shrink_Nm;
    pb->tau_weight = task->tau_weight;
    pb->vel_mode = task->vel_mode;
    grid_default(pb, task->tau_points > 0 ? task->tau_points : 10);
    for (j = 0; j < n_ctrl; j++)
        pb->dep_f[j] = point_dep(n_ctrl, j, &pb->dep_c[j]);
    for (j = 0; j < 2; j++)
        swing_spline_expand_dh(n_ctrl, pb->bc[j], pb->dpdh[j]);
    return SWING_STATUS_OK;
}

void swing_problem_fix_tf(swing_problem *pb, double tf_s)
{
    pb->tf_free = 0;
    pb->tf_fixed_s = tf_s;
    pb->nx = 2 * pb->nf;
}

void swing_problem_free_tf(swing_problem *pb)
{
    pb->tf_free = 1;
    pb->nx = 2 * pb->nf + 1;
}

double swing_problem_expand(const swing_problem *pb, const double *x,
                            double P[2][SWING_SPLINE_MAX_CTRL])
{
    const double tf = pb->tf_free ? x[2 * pb->nf] : pb->tf_fixed_s;
    int j;
    for (j = 0; j < 2; j++)
        swing_spline_expand(pb->n_ctrl, tf, pb->bc[j], x + j * pb->nf, P[j]);
    return tf;
}

void swing_problem_pack(const swing_problem *pb, double P[2][SWING_SPLINE_MAX_CTRL],
                        double tf_s, double *x)
{
    int j, f;
    for (j = 0; j < 2; j++)
        for (f = 0; f < pb->nf; f++)
            x[j * pb->nf + f] = P[j][f + 2];
    if (pb->tf_free)
        x[2 * pb->nf] = tf_s;
}

/* Local sparse derivative bookkeeping for one evaluation point. */
typedef struct local_map {
    int L;
    int gi[MAXL];
} local_map;

/* z = {q1,q2,qd1,qd2,qdd1,qdd2} at (segment s, u) and dz/dx in local coordinates dz[6][MAXL].
 * Local index 0 is t_f (if free); then each joint's distinct free points in order (the
 * dependence of p_{s+a} on free points is non-decreasing in a, see point_dep). */
static void point_eval(const swing_problem *pb, double P[2][SWING_SPLINE_MAX_CTRL], double tf,
                       int s, double u, double z[6], double dz[6][MAXL], local_map *lm)
{
    const double h = tf / pb->nseg, ih = 1.0 / h, dh_dtf = 1.0 / pb->nseg;
    double b[4], db[4], ddb[4];
    int j, a;
    swing_spline_basis(u, b, db, ddb);
    if (dz) {
        lm->L = 0;
        memset(dz, 0, sizeof(double) * 6 * MAXL);
        if (pb->tf_free)
            lm->gi[lm->L++] = 2 * pb->nf;
    }
    for (j = 0; j < 2; j++) {
        double q = 0, v = 0, acc = 0, qh = 0, vh = 0, ah = 0;
        int last = -1, l = -1;
        for (a = 0; a < 4; a++) {
            const double p = P[j][s + a];
            q += b[a] * p;
            v += db[a] * p;
            acc += ddb[a] * p;
            if (dz) {
                const int f = pb->dep_f[s + a];
                const double coef = pb->dep_c[s + a], dh = pb->dpdh[j][s + a];
                if (f != last) {
                    last = f;
                    l = lm->L++;
                    lm->gi[l] = j * pb->nf + f;
                }
                dz[j][l] += b[a] * coef;
                dz[2 + j][l] += db[a] * coef * ih;
                dz[4 + j][l] += ddb[a] * coef * ih * ih;
                qh += b[a] * dh;
                vh += db[a] * dh;
                ah += ddb[a] * dh;
            }
        }
        z[j] = q;
        z[2 + j] = v * ih;
        z[4 + j] = acc * ih * ih;
        if (dz && pb->tf_free) {
            /* chain rule through h = t_f / nseg, u held fixed (eq. 1.21: qd = q_u / h) */
            dz[j][0] += qh * dh_dtf;
            dz[2 + j][0] += (-z[2 + j] * ih + vh * ih) * dh_dtf;
            dz[4 + j][0] += (-2.0 * z[4 + j] * ih + ah * ih * ih) * dh_dtf;
        }
    }
}

/* tau and dtau/dx (local) at a point. */
static void point_tau(const swing_problem *pb, const double z[6], double dz[6][MAXL], int L,
                      double tau[2], double dtau[2][MAXL])
{
    double Jq[2][2], Jv[2][2], Ja[2][2];
    int i, l;
    swing_model_inverse_jac(&pb->model, z, z + 2, z + 4, tau, Jq, Jv, Ja);
    if (!dtau)
        return;
    for (i = 0; i < 2; i++)
        for (l = 0; l < L; l++)
            dtau[i][l] = Jq[i][0] * dz[0][l] + Jq[i][1] * dz[1][l] + Jv[i][0] * dz[2][l]
                         + Jv[i][1] * dz[3][l] + Ja[i][0] * dz[4][l] + Ja[i][1] * dz[5][l];
}

/* Accumulate residual r with local gradient dr into J, grad, H. */
static void add_residual(double r, const double *dr, const local_map *lm, int nx, double *J,
                         double *grad, double *H)
{
    int a, c;
    *J += 0.5 * r * r;
    if (grad)
        for (a = 0; a < lm->L; a++)
            grad[lm->gi[a]] += r * dr[a];
    if (H)
        for (a = 0; a < lm->L; a++)
            for (c = 0; c < lm->L; c++)
                H[lm->gi[a] * nx + lm->gi[c]] += dr[a] * dr[c];
}

double swing_problem_objective(const swing_problem *pb, const double *x, double *grad, double *H,
                               double *effort_out)
{
    double P[2][SWING_SPLINE_MAX_CTRL], J = 0.0, Jsoft = 0.0, tf, h;
    const int nx = pb->nx, want_d = (grad || H);
    int s, k, i, l;
    tf = swing_problem_expand(pb, x, P);
    h = tf / pb->nseg;
    if (grad)
        memset(grad, 0, sizeof(double) * (size_t)nx);
    if (H)
        memset(H, 0, sizeof(double) * (size_t)(nx * nx));
    for (s = 0; s < pb->nseg; s++)
        for (k = 0; k < pb->nquad; k++) {
            double z[6], dz[6][MAXL], tau[2], dtau[2][MAXL], dr[MAXL] = {0};
            local_map lm;
            const double W = pb->quad_w[k] * h, sw = sqrt(W);
            /* d sqrt(W)/d t_f = w_k / (2 sqrt(W) nseg) */
            const double dsw = pb->quad_w[k] / (2.0 * sw * pb->nseg);
            point_eval(pb, P, tf, s, pb->quad_u[k], z, want_d ? dz : 0, &lm);
            point_tau(pb, z, dz, want_d ? lm.L : 0, tau, want_d ? dtau : 0);
            for (i = 0; i < 2; i++) {
                if (want_d) {
                    for (l = 0; l < lm.L; l++)
                        dr[l] = sw * dtau[i][l];
                    if (pb->tf_free)
                        dr[0] += dsw * tau[i]; /* local index 0 is t_f */
                }
                add_residual(sw * tau[i], dr, &lm, nx, &J, grad, H);
                if (pb->tau_mode == SWING_TAU_SOFT) {
                    /* eq. 2.17: phi = max(tau - tau_max, 0) + max(-tau_max - tau, 0) */
                    const double sg = tau[i] > 0 ? 1.0 : -1.0;
                    const double phi = fabs(tau[i]) - pb->tau_max_Nm[i];
                    const double swp = sqrt(pb->tau_weight) * sw;
                    if (phi > 0.0) {
                        if (want_d) {
                            for (l = 0; l < lm.L; l++)
                                dr[l] = swp * sg * dtau[i][l];
                            if (pb->tf_free)
                                dr[0] += sqrt(pb->tau_weight) * dsw * phi;
                        }
                        add_residual(swp * phi, dr, &lm, nx, &Jsoft, grad, H);
                    }
                }
            }
        }
    if (effort_out)
        *effort_out = J;
    return J + Jsoft;
}

int swing_problem_ncon(const swing_problem *pb)
{
    int n = 0;
    if (pb->tau_mode == SWING_TAU_HARD)
        n += 4 * pb->npts;
    if (pb->vel_mode == SWING_VEL_HULL)
        n += 4 * (pb->n_ctrl - 1);
    else if (pb->vel_mode == SWING_VEL_POINTWISE)
        n += 4 * pb->npts;
    return n;
}

void swing_problem_constraints(const swing_problem *pb, const double *x, double *c, double *Jc)
{
    double P[2][SWING_SPLINE_MAX_CTRL], tf;
    const int nx = pb->nx, ncon = swing_problem_ncon(pb);
    int row = 0, k, i, l, j;
    tf = swing_problem_expand(pb, x, P);
    if (Jc)
        memset(Jc, 0, sizeof(double) * (size_t)(ncon * nx));
    if (pb->tau_mode == SWING_TAU_HARD || pb->vel_mode == SWING_VEL_POINTWISE) {
        for (k = 0; k < pb->npts; k++) {
            double z[6], dz[6][MAXL], tau[2], dtau[2][MAXL];
            local_map lm;
            point_eval(pb, P, tf, pb->pt_seg[k], pb->pt_u[k], z, Jc ? dz : 0, &lm);
            if (pb->tau_mode == SWING_TAU_HARD) {
                point_tau(pb, z, dz, Jc ? lm.L : 0, tau, Jc ? dtau : 0);
                for (i = 0; i < 2; i++) {
                    const double tm = pb->tau_max_Nm[i] - pb->tau_shrink_Nm;
                    c[row] = tau[i] / tm - 1.0;
                    c[row + 1] = -tau[i] / tm - 1.0;
                    if (Jc)
                        for (l = 0; l < lm.L; l++) {
                            Jc[row * nx + lm.gi[l]] = dtau[i][l] / tm;
                            Jc[(row + 1) * nx + lm.gi[l]] = -dtau[i][l] / tm;
                        }
                    row += 2;
                }
            }
            if (pb->vel_mode == SWING_VEL_POINTWISE)
                for (i = 0; i < 2; i++) {
                    const double vm = pb->qd_max_rad_s[i];
                    c[row] = z[2 + i] / vm - 1.0;
                    c[row + 1] = -z[2 + i] / vm - 1.0;
                    if (Jc)
                        for (l = 0; l < lm.L; l++) {
                            Jc[row * nx + lm.gi[l]] = dz[2 + i][l] / vm;
                            Jc[(row + 1) * nx + lm.gi[l]] = -dz[2 + i][l] / vm;
                        }
                    row += 2;
                }
        }
    }
    if (pb->vel_mode == SWING_VEL_HULL) {
        /* eq. 2.13-2.15 times h: |p_{i+1} - p_i| <= qd_max h, linear in (x, t_f); scaled by
         * the fixed constant qd_max * h_ref so rows read as relative violations near h_ref. */
        const double h = tf / pb->nseg, href = pb->tf_fixed_s / pb->nseg;
        for (j = 0; j < 2; j++) {
            const double vm = pb->qd_max_rad_s[j], sc = 1.0 / (vm * href);
            double dpdh[SWING_SPLINE_MAX_CTRL];
            swing_spline_expand_dh(pb->n_ctrl, pb->bc[j], dpdh);
            for (i = 0; i + 1 < pb->n_ctrl; i++) {
                const double d = P[j][i + 1] - P[j][i];
                c[row] = (d - vm * h) * sc;
                c[row + 1] = (-d - vm * h) * sc;
                if (Jc) {
                    double c1, c0;
                    int f1 = point_dep(pb->n_ctrl, i + 1, &c1), f0 = point_dep(pb->n_ctrl, i, &c0);
                    Jc[row * nx + j * pb->nf + f1] += c1 * sc;
                    Jc[row * nx + j * pb->nf + f0] -= c0 * sc;
                    Jc[(row + 1) * nx + j * pb->nf + f1] -= c1 * sc;
                    Jc[(row + 1) * nx + j * pb->nf + f0] += c0 * sc;
                    if (pb->tf_free) {
                        const double dd = (dpdh[i + 1] - dpdh[i]) / pb->nseg;
                        Jc[row * nx + 2 * pb->nf] = (dd - vm / pb->nseg) * sc;
                        Jc[(row + 1) * nx + 2 * pb->nf] = (-dd - vm / pb->nseg) * sc;
                    }
                }
                row += 2;
            }
        }
    }
}

void swing_problem_bounds(const swing_problem *pb, double *lb, double *ub)
{
    int i;
    for (i = 0; i < 2 * pb->nf; i++) {
        lb[i] = -pb->pt_bound_rad;
        ub[i] = pb->pt_bound_rad;
    }
    if (pb->tf_free) {
        lb[2 * pb->nf] = pb->tf_min_s;
        ub[2 * pb->nf] = pb->tf_max_s;
    }
}

void swing_problem_state(const swing_problem *pb, const double *x, double t_s, double z[6],
                         double tau_Nm[2])
{
    double P[2][SWING_SPLINE_MAX_CTRL], tf, u;
    int s;
    tf = swing_problem_expand(pb, x, P);
    swing_spline_locate(pb->n_ctrl, tf, t_s, &s, &u);
    point_eval(pb, P, tf, s, u, z, 0, 0);
    if (tau_Nm)
        swing_model_inverse(&pb->model, z, z + 2, z + 4, tau_Nm);
}

static void verify_point(const swing_problem *pb, double P[2][SWING_SPLINE_MAX_CTRL],
                         double tf, int s, double u, swing_verify *v)
{
    double z[6], tau[2];
    int i;
    point_eval(pb, P, tf, s, u, z, 0, 0);
    swing_model_inverse(&pb->model, z, z + 2, z + 4, tau);
    for (i = 0; i < 2; i++) {
        if (fabs(tau[i]) > v->tau_peak_Nm[i])
            v->tau_peak_Nm[i] = fabs(tau[i]);
        if (fabs(z[2 + i]) > v->qd_peak_rad_s[i])
            v->qd_peak_rad_s[i] = fabs(z[2 + i]);
        if (pb->tau_mode != SWING_TAU_NONE
            && pb->tau_max_Nm[i] - fabs(tau[i]) < v->tau_margin_Nm) {
            v->tau_margin_Nm = pb->tau_max_Nm[i] - fabs(tau[i]);
            v->worst_seg = s;
            v->worst_u = u;
        }
        if (pb->vel_mode != SWING_VEL_NONE && pb->qd_max_rad_s[i] - fabs(z[2 + i]) < v->qd_margin_rad_s)
            v->qd_margin_rad_s = pb->qd_max_rad_s[i] - fabs(z[2 + i]);
    }
}

void swing_problem_verify(const swing_problem *pb, const double *x, int tick_hz, int per_seg,
                          swing_verify *v)
{
    double P[2][SWING_SPLINE_MAX_CTRL], tf;
    int s, k;
    tf = swing_problem_expand(pb, x, P);
    memset(v, 0, sizeof(*v));
    v->tau_margin_Nm = HUGE_VAL;
    v->qd_margin_rad_s = HUGE_VAL;
    for (s = 0; s < pb->nseg; s++)
        for (k = 0; k <= per_seg; k++)
            verify_point(pb, P, tf, s, (double)k / per_seg, v);
    if (tick_hz > 0) {
        const long nt = (long)floor(tf * tick_hz + 1e-9);
        long t;
        for (t = 0; t <= nt; t++) {
            double u;
            swing_spline_locate(pb->n_ctrl, tf, (double)t / tick_hz, &s, &u);
            verify_point(pb, P, tf, s, u, v);
        }
    }
}

/* Second derivatives of z with respect to t_f (d2tt[6]) and to (t_f, free point l) (d2tx[6][l],
 * l >= 1 local), from q = affine(x, h), qd = A/h + B, qdd = A2/h^2 + B2/h with A, A2 linear in
 * x (point_eval's dz holds dA/dx / h and dA2/dx / h^2). Needs t_f free. */
static void point_eval_d2(const swing_problem *pb, double tf, int s, double u, const double z[6],
                          double dz[6][MAXL], int L, double d2tt[6], double d2tx[6][MAXL])
{
    const double h = tf / pb->nseg, ih = 1.0 / h, k1 = 1.0 / pb->nseg, k2 = k1 * k1;
    double b[4], db[4], ddb[4];
    int j, a, l;
    swing_spline_basis(u, b, db, ddb);
    for (j = 0; j < 6; j++) {
        d2tt[j] = 0.0;
        for (l = 0; l < L; l++)
            d2tx[j][l] = 0.0;
    }
    for (j = 0; j < 2; j++) {
        double vh = 0.0, ah = 0.0;
        for (a = 0; a < 4; a++) {
            vh += db[a] * pb->dpdh[j][s + a];
            ah += ddb[a] * pb->dpdh[j][s + a];
        }
        d2tt[2 + j] = 2.0 * (z[2 + j] - vh) * ih * ih * k2;
        d2tt[4 + j] = (6.0 * z[4 + j] * ih * ih - 4.0 * ah * ih * ih * ih) * k2;
        for (l = 1; l < L; l++) {
            d2tx[2 + j][l] = -dz[2 + j][l] * ih * k1;
            d2tx[4 + j][l] = -2.0 * dz[4 + j][l] * ih * k1;
        }
    }
}

/* Local Hessian of tau_i: dz' S_i dz + sum_k T_ik d2z_k. */
static void tau_hess(double S[6][6], const double T[6], double dz[6][MAXL], int L, int tff,
                     const double d2tt[6], double d2tx[6][MAXL], double Ht[MAXL][MAXL])
{
    double Sd[6][MAXL];
    int a, c, l, m;
    for (a = 0; a < 6; a++) {
        for (l = 0; l < L; l++)
            Sd[a][l] = 0.0;
        for (c = 0; c < 6; c++)
            if (S[a][c] != 0.0) /* S is sparse: about 15 of 36 entries */
                for (l = 0; l < L; l++)
                    Sd[a][l] += S[a][c] * dz[c][l];
    }
    for (l = 0; l < L; l++)
        for (m = 0; m <= l; m++) {
            double v = 0.0;
            for (a = 0; a < 6; a++)
                v += dz[a][l] * Sd[a][m];
            Ht[l][m] = v;
        }
    if (tff) {
        for (a = 2; a < 6; a++) {
            Ht[0][0] += T[a] * d2tt[a];
            for (l = 1; l < L; l++)
                Ht[l][0] += T[a] * d2tx[a][l];
        }
    }
    for (l = 0; l < L; l++)
        for (m = 0; m < l; m++)
            Ht[m][l] = Ht[l][m];
}

static void scatter(double *H, int nx, const local_map *lm, double Hl[MAXL][MAXL])
{
    int l, m;
    for (l = 0; l < lm->L; l++)
        for (m = 0; m < lm->L; m++)
            H[lm->gi[l] * nx + lm->gi[m]] += Hl[l][m];
}

void swing_problem_hessian(const swing_problem *pb, const double *x, const double *lam,
                           double thresh, double *H)
{
    double P[2][SWING_SPLINE_MAX_CTRL], tf, h;
    const int nx = pb->nx, tff = pb->tf_free;
    int s, k, i, l, m, row = 0;
    tf = swing_problem_expand(pb, x, P);
    h = tf / pb->nseg;
    memset(H, 0, sizeof(double) * (size_t)(nx * nx));
    for (s = 0; s < pb->nseg; s++)
        for (k = 0; k < pb->nquad; k++) {
            double z[6], dz[6][MAXL], tau[2], dtau[2][MAXL], Jq[2][2], Jv[2][2], Ja[2][2];
            double S[2][6][6], T[2][6], d2tt[6], d2tx[6][MAXL], Ht[MAXL][MAXL], Hl[MAXL][MAXL];
            const double W = pb->quad_w[k] * h, Wt = pb->quad_w[k] / pb->nseg;
            local_map lm;
            point_eval(pb, P, tf, s, pb->quad_u[k], z, dz, &lm);
            point_tau(pb, z, dz, lm.L, tau, dtau);
            swing_model_inverse_jac(&pb->model, z, z + 2, z + 4, 0, Jq, Jv, Ja);
            swing_model_inverse_hess(&pb->model, z, z + 2, z + 4, S);
            if (tff)
                point_eval_d2(pb, tf, s, pb->quad_u[k], z, dz, lm.L, d2tt, d2tx);
            memset(Hl, 0, sizeof(Hl));
            for (i = 0; i < 2; i++) {
                const double wsum = W, sg = tau[i] > 0 ? 1.0 : -1.0;
                double phi;
                T[i][0] = Jq[i][0]; T[i][1] = Jq[i][1];
                T[i][2] = Jv[i][0]; T[i][3] = Jv[i][1];
                T[i][4] = Ja[i][0]; T[i][5] = Ja[i][1];
                tau_hess(S[i], T[i], dz, lm.L, tff, d2tt, d2tx, Ht);
                /* 1/2 W tau^2: W (g g' + tau Ht) + tau (g Wt' + Wt g') */
                for (l = 0; l < lm.L; l++)
                    for (m = 0; m < lm.L; m++)
                        Hl[l][m] += W * (dtau[i][l] * dtau[i][m] + tau[i] * Ht[l][m]);
                if (tff)
                    for (l = 0; l < lm.L; l++) {
                        Hl[l][0] += tau[i] * dtau[i][l] * Wt;
                        Hl[0][l] += tau[i] * dtau[i][l] * Wt;
                    }
                if (pb->tau_mode == SWING_TAU_SOFT) {
                    phi = fabs(tau[i]) - pb->tau_max_Nm[i];
                    if (phi > 0.0) {
                        const double ws = pb->tau_weight;
                        for (l = 0; l < lm.L; l++)
                            for (m = 0; m < lm.L; m++)
                                Hl[l][m] += ws * wsum * (dtau[i][l] * dtau[i][m]
                                                         + phi * sg * Ht[l][m]);
                        if (tff)
                            for (l = 0; l < lm.L; l++) {
                                Hl[l][0] += ws * phi * sg * dtau[i][l] * Wt;
                                Hl[0][l] += ws * phi * sg * dtau[i][l] * Wt;
                            }
                    }
                }
            }
            scatter(H, nx, &lm, Hl);
        }
    if (!lam)
        return;
    {
        const int tau_rows = pb->tau_mode == SWING_TAU_HARD ? 4 : 0;
        const int vel_rows = pb->vel_mode == SWING_VEL_POINTWISE ? 4 : 0;
        if (tau_rows + vel_rows == 0)
            return;
        for (k = 0; k < pb->npts; k++, row += tau_rows + vel_rows) {
            double z[6], dz[6][MAXL], tau[2], dtau[2][MAXL], Jq[2][2], Jv[2][2], Ja[2][2];
            double S[2][6][6], T[6], d2tt[6], d2tx[6][MAXL], Ht[MAXL][MAXL], Hl[MAXL][MAXL];
            local_map lm;
            int any = 0;
            for (i = 0; i < tau_rows + vel_rows; i++)
                if (lam[row + i] > thresh)
                    any = 1;
            if (!any)
                continue;
            point_eval(pb, P, tf, pb->pt_seg[k], pb->pt_u[k], z, dz, &lm);
            if (tff)
                point_eval_d2(pb, tf, pb->pt_seg[k], pb->pt_u[k], z, dz, lm.L, d2tt, d2tx);
            memset(Hl, 0, sizeof(Hl));
            if (tau_rows) {
                point_tau(pb, z, dz, lm.L, tau, dtau);
                swing_model_inverse_jac(&pb->model, z, z + 2, z + 4, 0, Jq, Jv, Ja);
                swing_model_inverse_hess(&pb->model, z, z + 2, z + 4, S);
                for (i = 0; i < 2; i++) {
                    const double tm = pb->tau_max_Nm[i] - pb->tau_shrink_Nm;
                    const double w = (lam[row + 2 * i] - lam[row + 2 * i + 1]) / tm;
                    T[0] = Jq[i][0]; T[1] = Jq[i][1];
                    T[2] = Jv[i][0]; T[3] = Jv[i][1];
                    T[4] = Ja[i][0]; T[5] = Ja[i][1];
                    if (w == 0.0)
                        continue;
                    tau_hess(S[i], T, dz, lm.L, tff, d2tt, d2tx, Ht);
                    for (l = 0; l < lm.L; l++)
                        for (m = 0; m < lm.L; m++)
                            Hl[l][m] += w * Ht[l][m];
                }
            }
            if (vel_rows && tff)
                for (i = 0; i < 2; i++) {
                    const double w = (lam[row + tau_rows + 2 * i] - lam[row + tau_rows + 2 * i + 1])
                                     / pb->qd_max_rad_s[i];
                    Hl[0][0] += w * d2tt[2 + i];
                    for (l = 1; l < lm.L; l++) {
                        Hl[l][0] += w * d2tx[2 + i][l];
                        Hl[0][l] += w * d2tx[2 + i][l];
                    }
                }
            scatter(H, nx, &lm, Hl);
        }
    }
}
