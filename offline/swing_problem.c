/* swing_problem.c - effort objective, exact gradient, Gauss-Newton Hessian and constraints of
 * the trajectory problem (report section 2.5), in the boundary-eliminated decision vector. */
#include <math.h>
#include <string.h>
#include "swing_problem.h"
#include "swing_status.h"

#define MAXL 9   /* a point depends on <= 4 free points per joint plus t_f */

/* torque rate (issue 13), defined at the end of this file */
static void taud_grid_default(swing_problem *pb, int per_seg);
static void taud_rows(const swing_problem *pb, double P[2][SWING_SPLINE_MAX_CTRL], double tf,
                      double *c, double *Jc, int row0);
static void taud_hess(const swing_problem *pb, double P[2][SWING_SPLINE_MAX_CTRL], double tf,
                      const double *lam, double thresh, double *H, int row0);
static void verify_taud(const swing_problem *pb, const double *x, int tick_hz, int per_seg,
                        swing_verify *v);
/* target_objective = motion+stop (issue 12), defined at the end of this file: adds the stop's
 * effort model to grad / H (may be NULL; curv: with z's own curvature), returns its value */
static double relcost_add(const swing_problem *pb, double P[2][SWING_SPLINE_MAX_CTRL], double tf,
                          double *grad, double *H, int curv);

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

/* x layout, point dependencies and the box rows from pb->bcs (and the boxes already set). */
static int layout(swing_problem *pb)
{
    int j, i;
    pb->has_h2 = 0;
    for (j = 0; j < 2; j++) {
        if (swing_spline_bc_layout(pb->n_ctrl, &pb->bcs[j], &pb->lo[j], &pb->hi[j])
            != SWING_STATUS_OK)
            return SWING_STATUS_EINVAL;
        pb->nfree[j] = pb->hi[j] - pb->lo[j] + 1;
        swing_spline_bc_deps(pb->n_ctrl, &pb->bcs[j], pb->dep[j]);
        for (i = 0; i < pb->n_ctrl; i++) {
            pb->dpdh[j][i] = pb->dep[j][i].n >= 0 ? pb->dep[j][i].e1 : 0.0;
            pb->d2pdh2[j][i] = pb->dep[j][i].n >= 0 ? 2.0 * pb->dep[j][i].e2 : 0.0;
            if (pb->d2pdh2[j][i] != 0.0)
                pb->has_h2 = 1;
        }
    }
    pb->xoff[0] = 0;
    pb->xoff[1] = pb->nfree[0];
    pb->itf = pb->nfree[0] + pb->nfree[1];
    pb->nx = pb->itf + (pb->tf_free ? 1 : 0);
    return SWING_STATUS_OK;
}

int swing_problem_set_bc(swing_problem *pb, int j, int e, unsigned fixed, const double val[3],
                         const double lo[3], const double hi[3])
{
    int k, b, n;
    if (j < 0 || j > 1 || e < 0 || e > 1 || (fixed & ~7u))
        return SWING_STATUS_EINVAL;
    pb->bcs[j].fixed[e] = fixed;
    for (k = 0; k < 3; k++)
        pb->bcs[j].val[e][k] = val[k];
    pb->bc[j][2 * e] = val[0];
    pb->bc[j][2 * e + 1] = val[1];
    /* drop this end's old boxes, then add the new ones on free values */
    for (b = 0, n = 0; b < pb->nbox; b++)
        if (!(pb->box_j[b] == j && pb->box_e[b] == e)) {
            pb->box_j[n] = pb->box_j[b];
            pb->box_e[n] = pb->box_e[b];
            pb->box_k[n] = pb->box_k[b];
            pb->box_sign[n] = pb->box_sign[b];
            pb->box_bound[n] = pb->box_bound[b];
            n++;
        }
    pb->nbox = n;
    for (k = 0; k < 3; k++) {
        int side;
        if (fixed & (1u << k))
            continue;
        for (side = 0; side < 2; side++) {
            const double bnd = side ? (hi ? hi[k] : HUGE_VAL) : (lo ? lo[k] : -HUGE_VAL);
            if (!isfinite(bnd))
                continue;
            if (pb->nbox >= SWING_PROBLEM_MAX_BOX)
                return SWING_STATUS_EINVAL;
            pb->box_j[pb->nbox] = j;
            pb->box_e[pb->nbox] = e;
            pb->box_k[pb->nbox] = k;
            pb->box_sign[pb->nbox] = side ? 1.0 : -1.0;
            pb->box_bound[pb->nbox] = bnd;
            pb->nbox++;
        }
    }
    return layout(pb);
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
    pb->tf_free = 1;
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
    for (j = 0; j < 2; j++) {
        swing_spline_bc_from4(pb->bc[j], &pb->bcs[j]);
        if (task->bc_custom) {
            int e;
            for (e = 0; e < 2; e++) {
                const double val[3] = {pb->bc[j][2 * e], pb->bc[j][2 * e + 1], task->bc_qdd[j][e]};
                if (swing_problem_set_bc(pb, j, e, task->bc_fixed[j][e], val, task->bc_lo[j][e],
                                         task->bc_hi[j][e]) != SWING_STATUS_OK)
                    return SWING_STATUS_EINVAL;
            }
        }
    }
    if (task->smooth_ends) {
        /* smooth ends (issue 13): qdd = 0 at the end, so the torque there is the holding torque
         * of a rest end (continuous with it) - one more fixed quantity of the bc mechanism */
        int e;
        for (j = 0; j < 2; j++)
            for (e = 0; e < 2; e++)
                if (task->smooth_ends & (e ? SWING_SMOOTH_END : SWING_SMOOTH_START)) {
                    const double val[3] = {pb->bcs[j].val[e][0], pb->bcs[j].val[e][1], 0.0};
                    if (swing_problem_set_bc(pb, j, e, pb->bcs[j].fixed[e] | SWING_BC_QDD, val,
                                             task->bc_custom ? task->bc_lo[j][e] : 0,
                                             task->bc_custom ? task->bc_hi[j][e] : 0)
                        != SWING_STATUS_OK)
                        return SWING_STATUS_EINVAL;
                }
    }
    if (task->target_set) {
        /* throw to a target: the release state is free (qf starts it), boxed by qf_min/qf_max */
        pb->target_on = 1;
        pb->target_xy_m[0] = task->target_xy_m[0];
        pb->target_xy_m[1] = task->target_xy_m[1];
        pb->target_tol_m = SWING_PROBLEM_TARGET_TOL_M;
        if (task->relcost_on) {
            /* motion+stop's outer loop (swing_relstop.c): the stop's effort model */
            pb->relcost_on = 1;
            memcpy(pb->relcost_z0, task->relcost_z0, sizeof pb->relcost_z0);
            memcpy(pb->relcost_g, task->relcost_g, sizeof pb->relcost_g);
            memcpy(pb->relcost_H, task->relcost_H, sizeof pb->relcost_H);
        }
        for (j = 0; j < 2; j++) {
            const double val[3] = {task->qf[j], task->qf[2 + j], 0.0};
            double lo[3] = {task->qf_box ? task->qf_min[j] : -HUGE_VAL,
                            task->qf_box ? task->qf_min[2 + j] : -HUGE_VAL, -HUGE_VAL};
            double hi[3] = {task->qf_box ? task->qf_max[j] : HUGE_VAL,
                            task->qf_box ? task->qf_max[2 + j] : HUGE_VAL, HUGE_VAL};
            int k;
            if (task->relcost_on)
                for (k = 0; k < 3; k++) {   /* its trust box on z, within the task's box */
                    lo[k] = fmax(lo[k], task->relbox_lo[2 * k + j]);
                    hi[k] = fmin(hi[k], task->relbox_hi[2 * k + j]);
                }
            /* a smooth end (qdd = 0 fixed, above) stays fixed */
            if (swing_problem_set_bc(pb, j, 1, pb->bcs[j].fixed[1] & SWING_BC_QDD, val, lo, hi)
                != SWING_STATUS_OK)
                return SWING_STATUS_EINVAL;
        }
    }
    if (layout(pb) != SWING_STATUS_OK)
        return SWING_STATUS_EINVAL;
    pb->taud_on = task->taud_max_Nm_s[0] > 0.0 && task->taud_max_Nm_s[1] > 0.0;
    if (pb->taud_on) {
        pb->taud_max_Nm_s[0] = task->taud_max_Nm_s[0];
        pb->taud_max_Nm_s[1] = task->taud_max_Nm_s[1];
        taud_grid_default(pb, task->tau_points > 0 ? task->tau_points : 10);
        /* a hair inside, as the torque bound: the verified margin stays >= 0 */
        pb->taud_shrink_Nm_s = 1e-7 * (pb->taud_max_Nm_s[0] < pb->taud_max_Nm_s[1]
                                       ? pb->taud_max_Nm_s[0] : pb->taud_max_Nm_s[1]);
    }
    pb->objective = task->objective;
    pb->time_weight = task->time_weight;
    if (task->tf_min_s == task->tf_max_s) /* tf = value: a fixed duration */
        swing_problem_fix_tf(pb, task->tf_min_s);
    return SWING_STATUS_OK;
}

void swing_problem_fix_tf(swing_problem *pb, double tf_s)
{
    pb->tf_free = 0;
    pb->tf_fixed_s = tf_s;
    pb->nx = pb->itf;
}

void swing_problem_free_tf(swing_problem *pb)
{
    pb->tf_free = 1;
    pb->nx = pb->itf + 1;
}

double swing_problem_expand(const swing_problem *pb, const double *x,
                            double P[2][SWING_SPLINE_MAX_CTRL])
{
    const double tf = pb->tf_free ? x[pb->itf] : pb->tf_fixed_s;
    int j;
    for (j = 0; j < 2; j++)
        swing_spline_expand_bc(pb->n_ctrl, tf, &pb->bcs[j], x + pb->xoff[j], P[j]);
    return tf;
}

void swing_problem_pack(const swing_problem *pb, double P[2][SWING_SPLINE_MAX_CTRL],
                        double tf_s, double *x)
{
    int j, f;
    for (j = 0; j < 2; j++)
        for (f = 0; f < pb->nfree[j]; f++)
            x[pb->xoff[j] + f] = P[j][f + pb->lo[j]];
    if (pb->tf_free)
        x[pb->itf] = tf_s;
}

/* Local sparse derivative bookkeeping for one evaluation point. */
typedef struct local_map {
    int L;
    int j1;             /* point_eval: joint 2's entries are [j1, L), joint 1's before (after t_f) */
    int gi[MAXL];
} local_map;

/* Local index of free point (joint j, point idx), appended if new; j0 = first local entry of
 * joint j. For the default bcs the entries come in increasing point order, as before. */
static int local_index(const swing_problem *pb, local_map *lm, int j0, int j, int idx)
{
    const int g = pb->xoff[j] + idx - pb->lo[j];
    int l;
    for (l = lm->L - 1; l >= j0; l--)
        if (lm->gi[l] == g)
            return l;
    lm->gi[lm->L] = g;
    return lm->L++;
}

/* z = {q1,q2,qd1,qd2,qdd1,qdd2} at (segment s, u) and dz/dx in local coordinates dz[6][MAXL].
 * Local index 0 is t_f (if free); then each joint's distinct free points. A control point is
 * linear in the free points and e1 h + e2 h^2 in h (swing_spline_dep); hz (may be NULL)
 * receives d2q/dh2 (sum of basis times 2 e2) per value, for point_eval_d2. */
static void point_eval(const swing_problem *pb, double P[2][SWING_SPLINE_MAX_CTRL], double tf,
                       int s, double u, double z[6], double dz[6][MAXL], local_map *lm)
{
    const double h = tf / pb->nseg, ih = 1.0 / h, dh_dtf = 1.0 / pb->nseg;
    double b[4], db[4], ddb[4];
    int j, a, k;
    swing_spline_basis(u, b, db, ddb);
    if (dz) {
        lm->L = 0;
        memset(dz, 0, sizeof(double) * 6 * MAXL);
        if (pb->tf_free)
            lm->gi[lm->L++] = pb->itf;
    }
    for (j = 0; j < 2; j++) {
        double q = 0, v = 0, acc = 0, qh = 0, vh = 0, ah = 0;
        const int j0 = dz ? lm->L : 0;
        if (dz && j == 1)
            lm->j1 = j0;
        for (a = 0; a < 4; a++) {
            const double p = P[j][s + a];
            q += b[a] * p;
            v += db[a] * p;
            acc += ddb[a] * p;
            if (dz) {
                const swing_spline_dep *d = &pb->dep[j][s + a];
                double dh = pb->dpdh[j][s + a];
                if (pb->d2pdh2[j][s + a] != 0.0)
                    dh += pb->d2pdh2[j][s + a] * h;   /* d/dh (e1 h + e2 h^2) */
                if (d->n < 0) {
                    const int l = local_index(pb, lm, j0, j, s + a);
                    dz[j][l] += b[a];
                    dz[2 + j][l] += db[a] * ih;
                    dz[4 + j][l] += ddb[a] * ih * ih;
                }
                for (k = 0; k < d->n; k++) {
                    const int l = local_index(pb, lm, j0, j, d->f[k]);
                    const double coef = d->c[k];
                    dz[j][l] += b[a] * coef;
                    dz[2 + j][l] += db[a] * coef * ih;
                    dz[4 + j][l] += ddb[a] * coef * ih * ih;
                }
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
    if (pb->relcost_on && swing_problem_objective_kind(pb) != SWING_OBJ_TIME)
        Jsoft += relcost_add(pb, P, tf, grad, H, 0);   /* H: Gauss-Newton, dz' H dz (PSD) */
    switch (swing_problem_objective_kind(pb)) {
    case SWING_OBJ_TIME: /* f = t_f: the effort above is only reported */
        if (grad) {
            memset(grad, 0, sizeof(double) * (size_t)nx);
            grad[pb->itf] = 1.0;
        }
        if (H)
            memset(H, 0, sizeof(double) * (size_t)(nx * nx));
        return tf;
    case SWING_OBJ_EFFORT_TIME:
        if (grad)
            grad[pb->itf] += pb->time_weight;
        return J + Jsoft + pb->time_weight * tf;
    default:
        return J + Jsoft;
    }
}

/* Add w d p_idx / dx (joint j) into the row. */
static void point_jac(const swing_problem *pb, int j, int idx, double w, double *row)
{
    const swing_spline_dep *d = &pb->dep[j][idx];
    int k;
    if (d->n < 0)
        row[pb->xoff[j] + idx - pb->lo[j]] += 1.0 * w;
    for (k = 0; k < d->n; k++)
        row[pb->xoff[j] + d->f[k] - pb->lo[j]] += d->c[k] * w;
}

/* a second-order jet: value, gradient and Hessian over the local coordinates (see taud_jets) */
typedef struct jet {
    double v, g[MAXL], H[MAXL][MAXL];
} jet;
static void landing_jet(const swing_problem *pb, double P[2][SWING_SPLINE_MAX_CTRL], double tf,
                        int order, jet *xl, local_map *lm);

int swing_problem_ncon(const swing_problem *pb)
{
    int n = pb->nbox + (pb->target_on ? 2 : 0);
    if (pb->tau_mode == SWING_TAU_HARD)
        n += 4 * pb->npts;
    if (pb->vel_mode == SWING_VEL_HULL)
        n += 4 * (pb->n_ctrl - 1);
    else if (pb->vel_mode == SWING_VEL_POINTWISE)
        n += 4 * pb->npts;
    if (pb->taud_on)
        n += 4 * pb->nrpts;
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
            for (i = 0; i < pb->n_ctrl; i++) {
                dpdh[i] = pb->dpdh[j][i];
                if (pb->d2pdh2[j][i] != 0.0)
                    dpdh[i] += pb->d2pdh2[j][i] * h;
            }
            for (i = 0; i + 1 < pb->n_ctrl; i++) {
                const double d = P[j][i + 1] - P[j][i];
                c[row] = (d - vm * h) * sc;
                c[row + 1] = (-d - vm * h) * sc;
                if (Jc) {
                    point_jac(pb, j, i + 1, sc, Jc + row * nx);
                    point_jac(pb, j, i, -sc, Jc + row * nx);
                    point_jac(pb, j, i + 1, -sc, Jc + (row + 1) * nx);
                    point_jac(pb, j, i, sc, Jc + (row + 1) * nx);
                    if (pb->tf_free) {
                        const double dd = (dpdh[i + 1] - dpdh[i]) / pb->nseg;
                        Jc[row * nx + pb->itf] = (dd - vm / pb->nseg) * sc;
                        Jc[(row + 1) * nx + pb->itf] = (-dd - vm / pb->nseg) * sc;
                    }
                }
                row += 2;
            }
        }
    }
    for (k = 0; k < pb->nbox; k++, row++) {
        /* box on a free end value: sign (value - bound) <= 0 */
        double z[6], dz[6][MAXL];
        local_map lm;
        const int e = pb->box_e[k], iz = 2 * pb->box_k[k] + pb->box_j[k];
        point_eval(pb, P, tf, e ? pb->nseg - 1 : 0, e ? 1.0 : 0.0, z, Jc ? dz : 0, &lm);
        c[row] = pb->box_sign[k] * (z[iz] - pb->box_bound[k]);
        if (Jc)
            for (l = 0; l < lm.L; l++)
                Jc[row * nx + lm.gi[l]] = pb->box_sign[k] * dz[iz][l];
    }
    if (pb->target_on) {
        jet xl;
        local_map lm;
        landing_jet(pb, P, tf, Jc ? 1 : 0, &xl, &lm);
        c[row] = xl.v - pb->target_xy_m[0] - pb->target_tol_m;
        c[row + 1] = -(xl.v - pb->target_xy_m[0]) - pb->target_tol_m;
        if (Jc)
            for (l = 0; l < lm.L; l++) {
                Jc[row * nx + lm.gi[l]] = xl.g[l];
                Jc[(row + 1) * nx + lm.gi[l]] = -xl.g[l];
            }
        row += 2;
    }
    if (pb->taud_on)
        taud_rows(pb, P, tf, c, Jc, row);
}

void swing_problem_bounds(const swing_problem *pb, double *lb, double *ub)
{
    int i;
    for (i = 0; i < pb->itf; i++) {
        lb[i] = -pb->pt_bound_rad;
        ub[i] = pb->pt_bound_rad;
    }
    if (pb->tf_free) {
        lb[pb->itf] = pb->tf_min_s;
        ub[pb->itf] = pb->tf_max_s;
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
    verify_taud(pb, x, tick_hz, per_seg, v);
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
        if (pb->has_h2) {
            /* points e1 h + e2 h^2: slopes e1 + 2 e2 h, curvature 2 e2 (d2pdh2) */
            double qhh = 0.0, vhh = 0.0, ahh = 0.0;
            for (a = 0; a < 4; a++) {
                const double c2 = pb->d2pdh2[j][s + a];
                vh += db[a] * c2 * h;
                ah += ddb[a] * c2 * h;
                qhh += b[a] * c2;
                vhh += db[a] * c2;
                ahh += ddb[a] * c2;
            }
            d2tt[j] = qhh * k2;
            d2tt[2 + j] = (vhh * ih + 2.0 * (z[2 + j] - vh) * ih * ih) * k2;
            d2tt[4 + j] = (ahh * ih * ih + 6.0 * z[4 + j] * ih * ih - 4.0 * ah * ih * ih * ih) * k2;
        } else {
            d2tt[2 + j] = 2.0 * (z[2 + j] - vh) * ih * ih * k2;
            d2tt[4 + j] = (6.0 * z[4 + j] * ih * ih - 4.0 * ah * ih * ih * ih) * k2;
        }
        for (l = 1; l < L; l++) {
            d2tx[2 + j][l] = -dz[2 + j][l] * ih * k1;
            d2tx[4 + j][l] = -2.0 * dz[4 + j][l] * ih * k1;
        }
    }
}

/* Local Hessian of tau_i: dz' S_i dz + sum_k T_ik d2z_k. z_c of joint c % 2 depends on t_f
 * (local 0 if tff) and that joint's entries only ([tff, j1) or [j1, L)): the products with the
 * other joint's entries, exact zeros, are skipped (the sums are bit for bit the full ones). */
static void tau_hess(double S[6][6], const double T[6], double dz[6][MAXL], int L, int j1,
                     int tff, const double d2tt[6], double d2tx[6][MAXL], double Ht[MAXL][MAXL])
{
    double Sd[6][MAXL];
    int a, c, l, m;
    const int lo[2] = {tff, j1}, hi[2] = {j1, L};
    if (L < 1 || L > MAXL || j1 < tff || j1 > L)
        return; /* not a local layout (the callers' is always one): Sd covers [0, L) */
    for (a = 0; a < 6; a++) {
        for (l = 0; l < L; l++)
            Sd[a][l] = 0.0;
        for (c = 0; c < 6; c++)
            if (S[a][c] != 0.0) { /* S is sparse: about 15 of 36 entries */
                if (tff)
                    Sd[a][0] += S[a][c] * dz[c][0];
                for (l = lo[c & 1]; l < hi[c & 1]; l++)
                    Sd[a][l] += S[a][c] * dz[c][l];
            }
    }
    for (l = 0; l < L; l++) {
        /* row l: t_f sees all six z, a joint entry only its joint's three */
        const int a0 = (tff && l == 0) ? 0 : (l < j1 ? 0 : 1), da = (tff && l == 0) ? 1 : 2;
        for (m = 0; m <= l; m++) {
            double v = 0.0;
            for (a = a0; a < 6; a += da)
                v += dz[a][l] * Sd[a][m];
            Ht[l][m] = v;
        }
    }
    if (tff) {
        for (a = 0; a < 6; a++) {
            if (a < 2 && d2tt[a] == 0.0)
                continue;   /* q is affine in h unless a fixed qdd is non-zero */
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
    for (s = 0; s < pb->nseg && swing_problem_objective_kind(pb) != SWING_OBJ_TIME; s++)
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
            double Sc[6][6], Tc[6], ci[2];
            int a, c;
            memset(Hl, 0, sizeof(Hl));
            for (i = 0; i < 2; i++) {
                const double wsum = W, sg = tau[i] > 0 ? 1.0 : -1.0;
                double phi;
                T[i][0] = Jq[i][0]; T[i][1] = Jq[i][1];
                T[i][2] = Jv[i][0]; T[i][3] = Jv[i][1];
                T[i][4] = Ja[i][0]; T[i][5] = Ja[i][1];
                /* 1/2 W tau^2: W (g g' + tau Ht) + tau (g Wt' + Wt g'); the curvature terms
                 * c_i Ht_i of both joints are summed below as one Ht of sum c_i (S_i, T_i) */
                ci[i] = W * tau[i];
                for (l = 0; l < lm.L; l++)
                    for (m = 0; m < lm.L; m++)
                        Hl[l][m] += W * dtau[i][l] * dtau[i][m];
                if (tff)
                    for (l = 0; l < lm.L; l++) {
                        Hl[l][0] += tau[i] * dtau[i][l] * Wt;
                        Hl[0][l] += tau[i] * dtau[i][l] * Wt;
                    }
                if (pb->tau_mode == SWING_TAU_SOFT) {
                    phi = fabs(tau[i]) - pb->tau_max_Nm[i];
                    if (phi > 0.0) {
                        const double ws = pb->tau_weight;
                        ci[i] += ws * wsum * phi * sg;
                        for (l = 0; l < lm.L; l++)
                            for (m = 0; m < lm.L; m++)
                                Hl[l][m] += ws * wsum * dtau[i][l] * dtau[i][m];
                        if (tff)
                            for (l = 0; l < lm.L; l++) {
                                Hl[l][0] += ws * phi * sg * dtau[i][l] * Wt;
                                Hl[0][l] += ws * phi * sg * dtau[i][l] * Wt;
                            }
                    }
                }
            }
            /* Ht is linear in (S, T): one local Hessian for both joints */
            for (a = 0; a < 6; a++) {
                Tc[a] = ci[0] * T[0][a] + ci[1] * T[1][a];
                for (c = 0; c < 6; c++)
                    Sc[a][c] = ci[0] * S[0][a][c] + ci[1] * S[1][a][c];
            }
            tau_hess(Sc, Tc, dz, lm.L, lm.j1, tff, d2tt, d2tx, Ht);
            for (l = 0; l < lm.L; l++)
                for (m = 0; m < lm.L; m++)
                    Hl[l][m] += Ht[l][m];
            scatter(H, nx, &lm, Hl);
        }
    if (pb->relcost_on && swing_problem_objective_kind(pb) != SWING_OBJ_TIME)
        relcost_add(pb, P, tf, 0, H, 1);
    if (!lam)
        return;
    if (pb->taud_on)
        taud_hess(pb, P, tf, lam, thresh, H, swing_problem_ncon(pb) - 4 * pb->nrpts);
    {
        const int tau_rows = pb->tau_mode == SWING_TAU_HARD ? 4 : 0;
        const int vel_rows = pb->vel_mode == SWING_VEL_POINTWISE ? 4 : 0;
        for (k = 0; k < pb->npts && tau_rows + vel_rows > 0; k++, row += tau_rows + vel_rows) {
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
                double Sc[6][6], wi[2];
                int a, c;
                point_tau(pb, z, dz, lm.L, tau, dtau);
                swing_model_inverse_jac(&pb->model, z, z + 2, z + 4, 0, Jq, Jv, Ja);
                swing_model_inverse_hess(&pb->model, z, z + 2, z + 4, S);
                for (i = 0; i < 2; i++)
                    wi[i] = (lam[row + 2 * i] - lam[row + 2 * i + 1])
                            / (pb->tau_max_Nm[i] - pb->tau_shrink_Nm);
                /* sum_i w_i Ht_i = Ht of sum_i w_i (S_i, T_i): Ht is linear in them */
                for (a = 0; a < 6; a++)
                    for (c = 0; c < 6; c++)
                        Sc[a][c] = wi[0] * S[0][a][c] + wi[1] * S[1][a][c];
                T[0] = wi[0] * Jq[0][0] + wi[1] * Jq[1][0];
                T[1] = wi[0] * Jq[0][1] + wi[1] * Jq[1][1];
                T[2] = wi[0] * Jv[0][0] + wi[1] * Jv[1][0];
                T[3] = wi[0] * Jv[0][1] + wi[1] * Jv[1][1];
                T[4] = wi[0] * Ja[0][0] + wi[1] * Ja[1][0];
                T[5] = wi[0] * Ja[0][1] + wi[1] * Ja[1][1];
                if (wi[0] != 0.0 || wi[1] != 0.0) {
                    tau_hess(Sc, T, dz, lm.L, lm.j1, tff, d2tt, d2tx, Ht);
                    for (l = 0; l < lm.L; l++)
                        for (m = 0; m < lm.L; m++)
                            Hl[l][m] += Ht[l][m];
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
        row = pb->npts * (tau_rows + vel_rows);
        if (pb->vel_mode == SWING_VEL_HULL) {
            /* hull rows are linear in (x, t_f) unless a point has an h^2 term (fixed qdd) */
            const double href = pb->tf_fixed_s / pb->nseg, k2 = 1.0 / ((double)pb->nseg * pb->nseg);
            int j;
            for (j = 0; j < 2; j++) {
                const double sc = 1.0 / (pb->qd_max_rad_s[j] * href);
                for (i = 0; i + 1 < pb->n_ctrl; i++, row += 2)
                    if (tff && pb->has_h2) {
                        const double dd = (pb->d2pdh2[j][i + 1] - pb->d2pdh2[j][i]) * k2 * sc;
                        H[pb->itf * nx + pb->itf] += (lam[row] - lam[row + 1]) * dd;
                    }
            }
        }
        for (k = 0; k < pb->nbox; k++, row++) {
            double z[6], dz[6][MAXL], d2tt[6], d2tx[6][MAXL];
            local_map lm;
            const int e = pb->box_e[k], iz = 2 * pb->box_k[k] + pb->box_j[k];
            const double w = lam[row] * pb->box_sign[k];
            if (!tff || !(lam[row] > thresh))
                continue;   /* the box rows are linear in the points: curvature only via t_f */
            point_eval(pb, P, tf, e ? pb->nseg - 1 : 0, e ? 1.0 : 0.0, z, dz, &lm);
            point_eval_d2(pb, tf, e ? pb->nseg - 1 : 0, e ? 1.0 : 0.0, z, dz, lm.L, d2tt, d2tx);
            H[pb->itf * nx + pb->itf] += w * d2tt[iz];
            for (l = 1; l < lm.L; l++) {
                H[lm.gi[l] * nx + pb->itf] += w * d2tx[iz][l];
                H[pb->itf * nx + lm.gi[l]] += w * d2tx[iz][l];
            }
        }
        if (pb->target_on && (lam[row] > thresh || lam[row + 1] > thresh)) {
            jet xl;
            local_map lm;
            const double w = lam[row] - lam[row + 1];
            landing_jet(pb, P, tf, 2, &xl, &lm);
            for (l = 0; l < lm.L; l++)
                for (m = 0; m < lm.L; m++)
                    H[lm.gi[l] * nx + lm.gi[m]] += w * xl.H[l][m];
        }
    }
}

/* ---- torque rate (issue 13) ------------------------------------------------------------------
 * dtau/dt along the spline, with exact first and second derivatives in the local coordinates of
 * point_eval, by second-order forward differentiation ("jets": value, gradient, Hessian over the
 * L <= MAXL local variables). The inputs are w = (q, qd, qdd, jerk) per joint; their first
 * derivatives come from point_eval (plus the jerk's), their second derivatives are non-zero only
 * through h = t_f / nseg (point_eval_d2). Differentiating eq. A.6 in time:
 *   dtau1/dt = (al + 2 be c2) j1 + (de + be c2) j2 - be s2 q2' (2 a1 + a2)
 *              - be c2 q2' (2 q1' q2' + q2'^2) - 2 be s2 (a1 q2' + q1' a2 + q2' a2) + b1 a1
 *              - g1 s1 q1' - g2 s12 (q1' + q2')
 *   dtau2/dt = (de + be c2) j1 + de j2 - be s2 q2' a1 + be c2 q2' q1'^2 + 2 be s2 q1' a1 + b2 a2
 *              - g2 s12 (q1' + q2')
 * (tests/test_problem.c checks it against differences of swing_model_inverse in time). */


typedef struct jet_ctx {
    int L, order;            /* order 1: value and gradient only */
} jet_ctx;

static void jet_const(const jet_ctx *c, double v, jet *r)
{
    int l, m;
    r->v = v;
    for (l = 0; l < c->L; l++) {
        r->g[l] = 0.0;
        if (c->order > 1)
            for (m = 0; m < c->L; m++)
                r->H[l][m] = 0.0;
    }
}

/* r = a x + b y (r may alias x or y) */
static void jet_lin(const jet_ctx *c, double a, const jet *x, double b, const jet *y, jet *r)
{
    int l, m;
    r->v = a * x->v + b * y->v;
    for (l = 0; l < c->L; l++) {
        r->g[l] = a * x->g[l] + b * y->g[l];
        if (c->order > 1)
            for (m = 0; m < c->L; m++)
                r->H[l][m] = a * x->H[l][m] + b * y->H[l][m];
    }
}

/* r = x y (r must not alias) */
static void jet_mul(const jet_ctx *c, const jet *x, const jet *y, jet *r)
{
    int l, m;
    r->v = x->v * y->v;
    for (l = 0; l < c->L; l++) {
        r->g[l] = x->g[l] * y->v + x->v * y->g[l];
        if (c->order > 1)
            for (m = 0; m < c->L; m++)
                r->H[l][m] = x->H[l][m] * y->v + x->v * y->H[l][m] + x->g[l] * y->g[m]
                             + x->g[m] * y->g[l];
    }
}

/* r = f(x) with f(x.v) = f0, f' = f1, f'' = f2 */
static void jet_fun(const jet_ctx *c, const jet *x, double f0, double f1, double f2, jet *r)
{
    int l, m;
    r->v = f0;
    for (l = 0; l < c->L; l++) {
        r->g[l] = f1 * x->g[l];
        if (c->order > 1)
            for (m = 0; m < c->L; m++)
                r->H[l][m] = f1 * x->H[l][m] + f2 * x->g[l] * x->g[m];
    }
}

/* acc += k x y */
static void jet_addmul(const jet_ctx *c, double k, const jet *x, const jet *y, jet *acc)
{
    jet t;
    jet_mul(c, x, y, &t);
    jet_lin(c, 1.0, acc, k, &t, acc);
}

/* Jerk of both joints at (s, u) and its local derivatives, in point_eval's local numbering lm;
 * d2tt / d2tx (tf free): second derivatives through h as point_eval_d2. A point is
 * p = p0(x) + e1 h + e2 h^2 (dpdh = e1, d2pdh2 = 2 e2; e2 only for a fixed qdd). */
static void point_jerk(const swing_problem *pb, double P[2][SWING_SPLINE_MAX_CTRL], double tf,
                       int s, local_map *lm, double jk[2], double djk[2][MAXL],
                       double d2tt[2], double d2tx[2][MAXL])
{
    static const double d3[4] = {-1.0, 3.0, -3.0, 1.0}; /* d3 b_a / du3 (eq. 1.20) */
    const double h = tf / pb->nseg, ih = 1.0 / h, k1 = 1.0 / pb->nseg;
    const double ih3 = ih * ih * ih;
    int j, a, l, k;
    for (j = 0; j < 2; j++) {
        double S = 0.0, S1 = 0.0, S2 = 0.0;
        for (l = 0; l < MAXL; l++)
            djk[j][l] = d2tx[j][l] = 0.0;
        for (a = 0; a < 4; a++) {
            const swing_spline_dep *d = &pb->dep[j][s + a];
            S += d3[a] * P[j][s + a];
            S1 += d3[a] * pb->dpdh[j][s + a];
            S2 += d3[a] * 0.5 * pb->d2pdh2[j][s + a];
            if (d->n < 0)
                djk[j][local_index(pb, lm, 0, j, s + a)] += d3[a] * ih3;
            for (k = 0; k < d->n; k++)
                djk[j][local_index(pb, lm, 0, j, d->f[k])] += d3[a] * d->c[k] * ih3;
        }
        jk[j] = S * ih3;
        d2tt[j] = 0.0;
        if (pb->tf_free) {
            /* jerk = S0/h^3 + S1/h^2 + S2/h with S0 linear in x:
             * d/dh = -3 jerk/h + S1/h^3 + 2 S2/h^2, d2/dh2 = 12 jerk/h^2 - 6 S1/h^4 - 10 S2/h^3,
             * d2/dh dx = -3 (djerk/dx)/h */
            djk[j][0] = (-3.0 * jk[j] * ih + S1 * ih3 + 2.0 * S2 * ih * ih) * k1;
            d2tt[j] = (12.0 * jk[j] * ih * ih - 6.0 * S1 * ih3 * ih - 10.0 * S2 * ih3) * k1 * k1;
            for (l = 1; l < lm->L; l++)
                d2tx[j][l] = -3.0 * djk[j][l] * ih * k1;
        }
    }
}

/* dtau/dt at (s, u) as jets (order 1 or 2) in the local coordinates of lm (filled here). */
static void taud_jets(const swing_problem *pb, double P[2][SWING_SPLINE_MAX_CTRL], double tf,
                      int s, double u, int order, jet out[2], local_map *lm)
{
    swing_model_consts mc;
    double z[6], dz[6][MAXL], jk[2], djk[2][MAXL], jtt[2], jtx[2][MAXL];
    double d2tt[6], d2tx[6][MAXL];
    static const double zero6[6] = {0, 0, 0, 0, 0, 0};
    jet w[8], c2, s2, s1, s12, q12, v12, t, t2, A, B;
    jet_ctx c;
    int a, l;
    point_eval(pb, P, tf, s, u, z, dz, lm);
    point_jerk(pb, P, tf, s, lm, jk, djk, jtt, jtx);
    c.L = lm->L;
    c.order = order;
    if (order > 1 && pb->tf_free)
        point_eval_d2(pb, tf, s, u, z, dz, lm->L, d2tt, d2tx);
    else {
        memcpy(d2tt, zero6, sizeof(d2tt));
        memset(d2tx, 0, sizeof(d2tx));
    }
    for (a = 0; a < 8; a++) {
        const double *g = a < 6 ? dz[a] : djk[a - 6];
        jet_const(&c, a < 6 ? z[a] : jk[a - 6], &w[a]);
        for (l = 0; l < c.L; l++)
            w[a].g[l] = g[l];
        if (order > 1 && pb->tf_free) {
            const double tt = a < 6 ? d2tt[a] : jtt[a - 6];
            const double *tx = a < 6 ? d2tx[a] : jtx[a - 6];
            w[a].H[0][0] = tt;
            for (l = 1; l < c.L; l++)
                w[a].H[l][0] = w[a].H[0][l] = tx[l];
        }
    }
    swing_model_consts_get(&pb->model, &mc);
    /* w: 0 q1, 1 q2, 2 v1, 3 v2, 4 a1, 5 a2, 6 j1, 7 j2 */
    jet_fun(&c, &w[1], cos(w[1].v), -sin(w[1].v), -cos(w[1].v), &c2);
    jet_fun(&c, &w[1], sin(w[1].v), cos(w[1].v), -sin(w[1].v), &s2);
    jet_fun(&c, &w[0], sin(w[0].v), cos(w[0].v), -sin(w[0].v), &s1);
    jet_lin(&c, 1.0, &w[0], 1.0, &w[1], &q12);
    jet_fun(&c, &q12, sin(q12.v), cos(q12.v), -sin(q12.v), &s12);
    jet_lin(&c, 1.0, &w[2], 1.0, &w[3], &v12);
    /* joint 1 */
    jet_lin(&c, mc.alpha, &w[6], mc.delta, &w[7], &A);      /* al j1 + de j2 */
    jet_lin(&c, 2.0, &w[6], 1.0, &w[7], &t);                /* 2 j1 + j2 */
    jet_addmul(&c, mc.beta, &c2, &t, &A);                   /* + be c2 (2 j1 + j2) */
    jet_lin(&c, 2.0, &w[4], 1.0, &w[5], &t);                /* 2 a1 + a2 */
    jet_mul(&c, &w[3], &t, &t2);                            /* q2' (2 a1 + a2) */
    jet_addmul(&c, -mc.beta, &s2, &t2, &A);
    jet_lin(&c, 2.0, &w[2], 1.0, &w[3], &t);                /* 2 q1' + q2' */
    jet_mul(&c, &w[3], &t, &t2);                            /* 2 q1' q2' + q2'^2 */
    jet_mul(&c, &w[3], &t2, &t);                            /* q2' (...) */
    jet_addmul(&c, -mc.beta, &c2, &t, &A);
    jet_mul(&c, &w[4], &w[3], &t);                          /* a1 q2' */
    jet_addmul(&c, 1.0, &w[2], &w[5], &t);                  /* + q1' a2 */
    jet_addmul(&c, 1.0, &w[3], &w[5], &t);                  /* + q2' a2 */
    jet_addmul(&c, -2.0 * mc.beta, &s2, &t, &A);
    jet_lin(&c, 1.0, &A, pb->model.b_Nms[0], &w[4], &A);
    jet_addmul(&c, -mc.g1, &s1, &w[2], &A);
    jet_addmul(&c, -mc.g2, &s12, &v12, &A);
    /* joint 2 */
    jet_lin(&c, mc.delta, &w[6], mc.delta, &w[7], &B);      /* de j1 + de j2 */
    jet_addmul(&c, mc.beta, &c2, &w[6], &B);                /* + be c2 j1 */
    jet_mul(&c, &w[3], &w[4], &t);                          /* q2' a1 */
    jet_addmul(&c, -mc.beta, &s2, &t, &B);
    jet_mul(&c, &w[2], &w[2], &t);                          /* q1'^2 */
    jet_mul(&c, &w[3], &t, &t2);                            /* q2' q1'^2 */
    jet_addmul(&c, mc.beta, &c2, &t2, &B);
    jet_mul(&c, &w[2], &w[4], &t);                          /* q1' a1 */
    jet_addmul(&c, 2.0 * mc.beta, &s2, &t, &B);
    jet_lin(&c, 1.0, &B, pb->model.b_Nms[1], &w[5], &B);
    jet_addmul(&c, -mc.g2, &s12, &v12, &B);
    out[0] = A;
    out[1] = B;
}

void swing_problem_taud(const swing_problem *pb, const double *x, int s, double u,
                        double taud_Nm_s[2])
{
    double P[2][SWING_SPLINE_MAX_CTRL], tf;
    jet r[2];
    local_map lm;
    tf = swing_problem_expand(pb, x, P);
    taud_jets(pb, P, tf, s, u, 1, r, &lm);
    taud_Nm_s[0] = r[0].v;
    taud_Nm_s[1] = r[1].v;
}

/* Rate rows: for each rate-grid point, +-taud_i / tm - 1 <= 0 (4 rows), from row0. */
static void taud_rows(const swing_problem *pb, double P[2][SWING_SPLINE_MAX_CTRL], double tf,
                      double *c, double *Jc, int row0)
{
    const int nx = pb->nx;
    int k, i, l, row = row0;
    for (k = 0; k < pb->nrpts; k++) {
        jet r[2];
        local_map lm;
        taud_jets(pb, P, tf, pb->rpt_seg[k], pb->rpt_u[k], 1, r, &lm);
        for (i = 0; i < 2; i++) {
            const double tm = pb->taud_max_Nm_s[i] - pb->taud_shrink_Nm_s;
            c[row] = r[i].v / tm - 1.0;
            c[row + 1] = -r[i].v / tm - 1.0;
            if (Jc)
                for (l = 0; l < lm.L; l++) {
                    Jc[row * nx + lm.gi[l]] = r[i].g[l] / tm;
                    Jc[(row + 1) * nx + lm.gi[l]] = -r[i].g[l] / tm;
                }
            row += 2;
        }
    }
}

static void taud_hess(const swing_problem *pb, double P[2][SWING_SPLINE_MAX_CTRL], double tf,
                      const double *lam, double thresh, double *H, int row0)
{
    int k, i, l, m, row = row0;
    for (k = 0; k < pb->nrpts; k++, row += 4) {
        jet r[2];
        local_map lm;
        double wsum[2];
        if (!(lam[row] > thresh || lam[row + 1] > thresh || lam[row + 2] > thresh
              || lam[row + 3] > thresh))
            continue;
        taud_jets(pb, P, tf, pb->rpt_seg[k], pb->rpt_u[k], 2, r, &lm);
        for (i = 0; i < 2; i++) {
            const double tm = pb->taud_max_Nm_s[i] - pb->taud_shrink_Nm_s;
            wsum[i] = (lam[row + 2 * i] - lam[row + 2 * i + 1]) / tm;
        }
        for (i = 0; i < 2; i++)
            if (wsum[i] != 0.0)
                for (l = 0; l < lm.L; l++)
                    for (m = 0; m < lm.L; m++)
                        H[lm.gi[l] * pb->nx + lm.gi[m]] += wsum[i] * r[i].H[l][m];
    }
}

static void taud_grid_default(swing_problem *pb, int per_seg)
{
    int s, k;
    pb->nrpts = 0;
    for (s = 0; s < pb->nseg; s++)
        for (k = 0; k <= per_seg && pb->nrpts < SWING_PROBLEM_MAX_PTS; k++) {
            pb->rpt_seg[pb->nrpts] = s;
            pb->rpt_u[pb->nrpts] = (double)k / per_seg; /* u = 0 and u = 1: both knot sides */
            pb->nrpts++;
        }
}

/* Rate at (s, u) and, at a knot reached from the right (u = 0, s > 0), its left limit too. */
static void verify_taud_point(const swing_problem *pb, double P[2][SWING_SPLINE_MAX_CTRL],
                              double tf, int s, double u, swing_verify *v)
{
    int side, i;
    for (side = 0; side < 2; side++) {
        jet r[2];
        local_map lm;
        const int ss = side ? s - 1 : s;
        const double uu = side ? 1.0 : u;
        if (side && !(u == 0.0 && s > 0))
            break;
        taud_jets(pb, P, tf, ss, uu, 1, r, &lm);
        for (i = 0; i < 2; i++) {
            const double a = fabs(r[i].v);
            if (a > v->taud_peak_Nm_s[i])
                v->taud_peak_Nm_s[i] = a;
            if (pb->taud_on && pb->taud_max_Nm_s[i] - a < v->taud_margin_Nm_s) {
                v->taud_margin_Nm_s = pb->taud_max_Nm_s[i] - a;
                v->taud_worst_seg = ss;
                v->taud_worst_u = uu;
            }
        }
    }
}

static void verify_taud(const swing_problem *pb, const double *x, int tick_hz, int per_seg,
                        swing_verify *v)
{
    double P[2][SWING_SPLINE_MAX_CTRL], tf;
    int s, k;
    tf = swing_problem_expand(pb, x, P);
    v->taud_margin_Nm_s = HUGE_VAL;
    v->taud_peak_Nm_s[0] = v->taud_peak_Nm_s[1] = 0.0;
    for (s = 0; s < pb->nseg; s++)
        for (k = 0; k <= per_seg; k++)
            verify_taud_point(pb, P, tf, s, (double)k / per_seg, v);
    if (tick_hz > 0) {
        const long nt = (long)floor(tf * tick_hz + 1e-9);
        long t;
        for (t = 0; t <= nt; t++) {
            double u;
            swing_spline_locate(pb->n_ctrl, tf, (double)t / tick_hz, &s, &u);
            verify_taud_point(pb, P, tf, s, u, v);
        }
    }
}

int swing_problem_refine_taud(swing_problem *pb, const double *x, int tick_hz, int per_seg)
{
    double P[2][SWING_SPLINE_MAX_CTRL], tf, wv[SWING_SPLINE_MAX_CTRL], wu[SWING_SPLINE_MAX_CTRL];
    int s, k, i, added = 0;
    long t, nt;
    if (!pb->taud_on)
        return 0;
    tf = swing_problem_expand(pb, x, P);
    for (s = 0; s < SWING_SPLINE_MAX_CTRL; s++) { /* all: the analyser cannot see s < nseg */
        wv[s] = 1e-12;
        wu[s] = -1.0;
    }
    nt = tick_hz > 0 ? (long)floor(tf * tick_hz + 1e-9) : -1;
    for (k = 0; k <= pb->nseg * (per_seg + 1) + (int)(nt + 1); k++) {
        double u;
        jet r[2];
        local_map lm;
        if (k < pb->nseg * (per_seg + 1)) {
            s = k / (per_seg + 1);
            u = (double)(k % (per_seg + 1)) / per_seg;
        } else {
            t = k - pb->nseg * (per_seg + 1);
            swing_spline_locate(pb->n_ctrl, tf, (double)t / tick_hz, &s, &u);
        }
        taud_jets(pb, P, tf, s, u, 1, r, &lm);
        for (i = 0; i < 2; i++) {
            const double vi = fabs(r[i].v) - (pb->taud_max_Nm_s[i] - pb->taud_shrink_Nm_s);
            if (vi > wv[s]) {
                wv[s] = vi;
                wu[s] = u;
            }
        }
    }
    for (s = 0; s < pb->nseg; s++)
        if (wu[s] >= 0.0 && pb->nrpts < SWING_PROBLEM_MAX_PTS) {
            pb->rpt_seg[pb->nrpts] = s;
            pb->rpt_u[pb->nrpts++] = wu[s];
            added++;
        }
    return added;
}

int swing_problem_objective_kind(const swing_problem *pb)
{
    if (!pb->tf_free || pb->tau_mode == SWING_TAU_SOFT)
        return SWING_OBJ_EFFORT;
    return pb->objective;
}

/* ---- throw to a target (issue 12) ----------------------------------------------------------
 * Tip of link 2 (report Figure A.1): p = l1 (c1, s1) + l2 (c12, s12), v = dp/dt. Free flight
 * from (p, v) at t_f: y(t) = py + vy t - g t^2 / 2 reaches y_f at t = (vy + sqrt(D)) / g,
 * D = vy^2 + 2 g (py - y_f), and lands at x = px + vx t. As jets in point_eval's local
 * coordinates (order 0: value only, 1: + gradient, 2: + Hessian), so the rows are exact. */
static void landing_jet(const swing_problem *pb, double P[2][SWING_SPLINE_MAX_CTRL], double tf,
                        int order, jet *xl, local_map *lm)
{
    const double l1 = pb->model.l_m[0], l2 = pb->model.l_m[1], g = pb->model.g_m_s2;
    const int s = pb->nseg - 1;
    double z[6], dz[6][MAXL], d2tt[6], d2tx[6][MAXL];
    jet w[4], c1, s1, q12, c12, s12, v12, px, py, vx, vy, t1, t2, D, sq, tl;
    jet_ctx c;
    int a, l;
    point_eval(pb, P, tf, s, 1.0, z, dz, lm);
    c.L = order > 0 ? lm->L : 0;
    c.order = order > 1 ? 2 : 1;
    if (order > 1 && pb->tf_free)
        point_eval_d2(pb, tf, s, 1.0, z, dz, lm->L, d2tt, d2tx);
    for (a = 0; a < 4; a++) {
        jet_const(&c, z[a], &w[a]);
        for (l = 0; l < c.L; l++)
            w[a].g[l] = dz[a][l];
        if (order > 1 && pb->tf_free) {
            w[a].H[0][0] = d2tt[a];
            for (l = 1; l < c.L; l++)
                w[a].H[l][0] = w[a].H[0][l] = d2tx[a][l];
        }
    }
    jet_fun(&c, &w[0], cos(w[0].v), -sin(w[0].v), -cos(w[0].v), &c1);
    jet_fun(&c, &w[0], sin(w[0].v), cos(w[0].v), -sin(w[0].v), &s1);
    jet_lin(&c, 1.0, &w[0], 1.0, &w[1], &q12);
    jet_fun(&c, &q12, cos(q12.v), -sin(q12.v), -cos(q12.v), &c12);
    jet_fun(&c, &q12, sin(q12.v), cos(q12.v), -sin(q12.v), &s12);
    jet_lin(&c, 1.0, &w[2], 1.0, &w[3], &v12);
    jet_lin(&c, l1, &c1, l2, &c12, &px);
    jet_lin(&c, l1, &s1, l2, &s12, &py);
    jet_mul(&c, &s1, &w[2], &t1);
    jet_mul(&c, &s12, &v12, &t2);
    jet_lin(&c, -l1, &t1, -l2, &t2, &vx);
    jet_mul(&c, &c1, &w[2], &t1);
    jet_mul(&c, &c12, &v12, &t2);
    jet_lin(&c, l1, &t1, l2, &t2, &vy);
    jet_mul(&c, &vy, &vy, &D);
    jet_const(&c, -2.0 * g * pb->target_xy_m[1], &t1);
    jet_lin(&c, 1.0, &D, 2.0 * g, &py, &D);
    jet_lin(&c, 1.0, &D, 1.0, &t1, &D);
    if (D.v > 0.0) {
        const double r = sqrt(D.v);
        jet_fun(&c, &D, r, 0.5 / r, -0.25 / (r * D.v), &sq);
    } else {
        jet_const(&c, 0.0, &sq);   /* the floor is above the apex: land at the apex */
    }
    jet_lin(&c, 1.0 / g, &vy, 1.0 / g, &sq, &tl);
    jet_mul(&c, &vx, &tl, &t1);
    jet_lin(&c, 1.0, &px, 1.0, &t1, xl);
}

double swing_problem_landing_x(const swing_model *mdl, const double z[4], double y_floor,
                               double *t_out)
{
    const double l1 = mdl->l_m[0], l2 = mdl->l_m[1], g = mdl->g_m_s2;
    const double px = l1 * cos(z[0]) + l2 * cos(z[0] + z[1]);
    const double py = l1 * sin(z[0]) + l2 * sin(z[0] + z[1]);
    const double vx = -l1 * sin(z[0]) * z[2] - l2 * sin(z[0] + z[1]) * (z[2] + z[3]);
    const double vy = l1 * cos(z[0]) * z[2] + l2 * cos(z[0] + z[1]) * (z[2] + z[3]);
    const double D = vy * vy + 2.0 * g * (py - y_floor);
    const double t = (vy + (D > 0.0 ? sqrt(D) : 0.0)) / g;
    if (t_out)
        *t_out = t;
    return px + vx * t;
}

/* ---- target_objective = motion+stop (issue 12) ------------------------------------------------
 * phi(z) = g' d + 1/2 d' H d, d = z - z0, z = {q1, q2, qd1, qd2, qdd1, qdd2} at t_f (u = 1 of
 * the last segment), as a jet in point_eval's local coordinates: z is linear in the free points
 * for a fixed t_f, so its own curvature (curv) is only through t_f (point_eval_d2). Without
 * curv, the Hessian is dz' H dz: positive semi-definite, the Gauss-Newton part. */
static double relcost_add(const swing_problem *pb, double P[2][SWING_SPLINE_MAX_CTRL], double tf,
                          double *grad, double *H, int curv)
{
    const int s = pb->nseg - 1, nx = pb->nx;
    double z[6], dz[6][MAXL], d2tt[6], d2tx[6][MAXL];
    jet d[6], phi, t;
    jet_ctx c;
    local_map lm;
    int a, b, l, m;
    point_eval(pb, P, tf, s, 1.0, z, dz, &lm);
    c.L = (grad || H) ? lm.L : 0;
    c.order = H ? 2 : 1;
    if (H && curv && pb->tf_free)
        point_eval_d2(pb, tf, s, 1.0, z, dz, lm.L, d2tt, d2tx);
    for (a = 0; a < 6; a++) {
        jet_const(&c, z[a] - pb->relcost_z0[a], &d[a]);
        for (l = 0; l < c.L; l++)
            d[a].g[l] = dz[a][l];
        if (H && curv && pb->tf_free) {
            d[a].H[0][0] = d2tt[a];
            for (l = 1; l < c.L; l++)
                d[a].H[l][0] = d[a].H[0][l] = d2tx[a][l];
        }
    }
    jet_const(&c, 0.0, &phi);
    for (a = 0; a < 6; a++) {
        jet_lin(&c, 1.0, &phi, pb->relcost_g[a], &d[a], &phi);
        for (b = 0; b < 6; b++)
            if (pb->relcost_H[6 * a + b] != 0.0) {
                jet_mul(&c, &d[a], &d[b], &t);
                jet_lin(&c, 1.0, &phi, 0.5 * pb->relcost_H[6 * a + b], &t, &phi);
            }
    }
    if (grad)
        for (l = 0; l < c.L; l++)
            grad[lm.gi[l]] += phi.g[l];
    if (H)
        for (l = 0; l < c.L; l++)
            for (m = 0; m < c.L; m++)
                H[lm.gi[l] * nx + lm.gi[m]] += phi.H[l][m];
    return phi.v;
}
