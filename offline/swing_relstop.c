/* swing_relstop.c - target_objective = motion+stop: the trust-region outer loop on the release
 * state with a quadratic model of the planned stop's effort (swing_relstop.h, issue 12). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "swing_linalg.h"
#include "swing_relstop.h"
#include "swing_sqp.h"
#include "swing_status.h"
#include "swing_stop.h"

/* One stop solve context: the stop problem of swing_stop_task at a release z, solved by the
 * SQP from a fixed start (so V is a smooth, deterministic function of z near the start). */
typedef struct vctx {
    swing_task tk;               /* the task with the stop's size and torque share fixed */
    swing_sqp_opts so;
    void *work;
    size_t cap;
    int solves;
} vctx;

static void vctx_init(vctx *v, const swing_task *task, int n_stop, double share)
{
    memset(v, 0, sizeof *v);
    v->tk = *task;
    v->tk.stop_n_ctrl = n_stop;
    v->tk.stop_tau_share = share;
    swing_sqp_defaults(&v->so);
    /* V feeds differences over 1e-3 steps: solve it well below their size */
    v->so.tol = 1e-11;
    v->so.kkt_tol = 1e-9;
    v->so.max_iter = 300;
}

/* V(z) from x (nx values; out: the solution). Returns OK, EINVAL, ENOMEM or ENUMERIC. */
static int vctx_value(vctx *v, const double z[6], double *x, int nx, double *V)
{
    swing_task st;
    static swing_problem pb;     /* ~100 KB: not on the stack (the tool is single-threaded here) */
    swing_sqp_result r;
    size_t need;
    swing_stop_task(&v->tk, z, &st);
    if (swing_problem_init(&pb, &st, 0) != SWING_STATUS_OK || pb.nx != nx)
        return SWING_STATUS_EINVAL;
    need = swing_sqp_memsize(&pb);
    if (need > v->cap) {
        void *w = realloc(v->work, need);
        if (!w)
            return SWING_STATUS_ENOMEM;
        v->work = w;
        v->cap = need;
    }
    swing_sqp_solve(&pb, x, &v->so, &r, v->work);
    v->solves++;
    /* the iteration limit with a Lagrangian gradient of 1e-7 and no violation is converged
     * for this purpose (the step test is the tight one) */
    if (!isfinite(r.f) || !(r.status == SWING_SQP_CONVERGED
                            || (r.status == SWING_SQP_ITERLIMIT && r.kkt <= 1e-7 * (1.0 + r.f)
                                && r.viol <= v->so.viol_tol)))
        return SWING_STATUS_ENUMERIC;
    *V = r.f;   /* the stop's objective is its effort (swing_stop_task: effort, hard bounds) */
    return SWING_STATUS_OK;
}

static double zscale(const double z0[6], int a)
{
    return fmax(1.0, fabs(z0[a]));
}

int swing_relstop_value(const swing_task *task, int n_stop, double share, const double z[6],
                        const double *x_start, int nx_start, double *V, int *solves)
{
    vctx v;
    double x[SWING_PROBLEM_MAX_NX];
    int rc;
    if (nx_start < 1 || nx_start > SWING_PROBLEM_MAX_NX)
        return SWING_STATUS_EINVAL;
    vctx_init(&v, task, n_stop, share);
    memcpy(x, x_start, sizeof(double) * (size_t)nx_start);
    rc = vctx_value(&v, z, x, nx_start, V);
    free(v.work);
    if (solves)
        *solves += v.solves;
    return rc;
}

int swing_relstop_model(const swing_task *task, int n_stop, double share, const double z0[6],
                        const double *x_start, int nx_start, double *V0, double g[6],
                        double H[36], int *solves)
{
    vctx v;
    double xc[SWING_PROBLEM_MAX_NX], x[SWING_PROBLEM_MAX_NX], d[6], Vp[6], Vm[6];
    const size_t xs = sizeof(double) * (size_t)nx_start;
    int a, b, rc;
    if (nx_start < 1 || nx_start > SWING_PROBLEM_MAX_NX)
        return SWING_STATUS_EINVAL;
    vctx_init(&v, task, n_stop, share);
    memcpy(xc, x_start, xs);
    rc = vctx_value(&v, z0, xc, nx_start, V0);
    for (a = 0; a < 6 && rc == SWING_STATUS_OK; a++)
        d[a] = SWING_RELSTOP_FD_REL * zscale(z0, a);
    /* central differences, every solve from the solution at z0: g_a = (V+ - V-) / 2d,
     * H_aa = (V+ - 2 V0 + V-) / d^2, H_ab = (V++ - V+- - V-+ + V--) / 4 d_a d_b */
    for (a = 0; a < 6 && rc == SWING_STATUS_OK; a++) {
        double z[6];
        memcpy(z, z0, sizeof z);
        z[a] = z0[a] + d[a];
        memcpy(x, xc, xs);
        rc = vctx_value(&v, z, x, nx_start, &Vp[a]);
        if (rc != SWING_STATUS_OK)
            break;
        z[a] = z0[a] - d[a];
        memcpy(x, xc, xs);
        rc = vctx_value(&v, z, x, nx_start, &Vm[a]);
        g[a] = (Vp[a] - Vm[a]) / (2.0 * d[a]);
        H[6 * a + a] = (Vp[a] - 2.0 * *V0 + Vm[a]) / (d[a] * d[a]);
    }
    for (a = 0; a < 6 && rc == SWING_STATUS_OK; a++)
        for (b = a + 1; b < 6 && rc == SWING_STATUS_OK; b++) {
            double s[4];
            int k;
            for (k = 0; k < 4 && rc == SWING_STATUS_OK; k++) {
                double z[6];
                memcpy(z, z0, sizeof z);
                z[a] += (k & 1) ? -d[a] : d[a];
                z[b] += (k & 2) ? -d[b] : d[b];
                memcpy(x, xc, xs);
                rc = vctx_value(&v, z, x, nx_start, &s[k]);
            }
            if (rc == SWING_STATUS_OK)
                H[6 * a + b] = H[6 * b + a] = (s[0] - s[1] - s[2] + s[3]) / (4.0 * d[a] * d[b]);
        }
    free(v.work);
    if (solves)
        *solves += v.solves;
    return rc;
}

/* H onto the positive semi-definite cone (negative eigenvalues to 0): the model added to the
 * motion's objective stays convex, so its Gauss-Newton Hessian stays PSD. */
static int psd_project(const double H[36], double out[36])
{
    double A[36], ev[6], V[36];
    int i, j, k;
    memcpy(A, H, sizeof A);
    if (swing_sym_eig(A, 6, ev, V) != 0)
        return -1;
    for (i = 0; i < 6; i++)
        for (j = 0; j < 6; j++) {
            double s = 0.0;
            for (k = 0; k < 6; k++)
                if (ev[k] > 0.0)
                    s += V[6 * i + k] * ev[k] * V[6 * j + k];
            out[6 * i + j] = s;
        }
    return 0;
}

/* The motion's own objective (effort, plus w t_f with effort+time) of a result. */
static double motion_objective(const swing_task *task, const swing_opt_result *r)
{
    return r->J + (task->objective == SWING_OBJ_EFFORT_TIME ? task->time_weight * r->tf_s : 0.0);
}

/* Converged and within the task's limits at every tick (as swingopt's result_ok). */
static int motion_ok(const swing_task *task, const swing_opt_result *r)
{
    int ok = r->status == SWING_SQP_CONVERGED;
    if (task->tau_mode == SWING_TAU_HARD && r->verify.tau_margin_Nm < -1e-9)
        ok = 0;
    if (task->vel_mode != SWING_VEL_NONE && r->verify.qd_margin_rad_s < -1e-6)
        ok = 0;
    if (task->taud_max_Nm_s[0] > 0 && r->verify.taud_margin_Nm_s < -1e-9)
        ok = 0;
    return ok;
}

/* The stop swingopt plans after motion r (swing_stop_plan); *share_out: the torque share it was
 * planned to (the task's, or 1 after the full-bound fallback). Returns 1 when within the limits. */
static int plan(const swing_task *task, const swing_opt_opts *opts, const swing_opt_result *r,
                swing_task *st, swing_opt_result *sres, double *share_out)
{
    const double share = task->stop_tau_share > 0.0 && task->stop_tau_share <= 1.0
                             ? task->stop_tau_share : SWING_TASK_STOP_TAU_SHARE;
    swing_task ref;
    double z[6];
    int ok = 0, j;
    if (swing_stop_plan(task, r, opts, st, sres, &ok, 0) != SWING_STATUS_OK)
        return 0;
    swing_stop_release_state(r, z);
    swing_stop_task(task, z, &ref);
    *share_out = share;
    for (j = 0; j < 2; j++)
        if (st->tau_max_Nm[j] != ref.tau_max_Nm[j])
            *share_out = 1.0;
    return ok;
}

int swing_relstop_solve(const swing_task *task, const swing_opt_opts *opts,
                        swing_opt_result *res, swing_relstop_info *info)
{
    static swing_opt_result best, cand, sres, cres;   /* large: off the stack */
    swing_relstop_info inf;
    swing_task st;
    swing_opt_opts o2;
    double share, S_best, r = SWING_RELSTOP_R0, t0 = swing_opt_now_s();
    void *work = 0;
    size_t cap = 0;
    int it, rc = SWING_STATUS_OK, have_model = 0;
    swing_task tk;
    double z0[6], V0 = 0.0, g[6], H[36];
    memset(&inf, 0, sizeof inf);
    best = *res;
    if (!plan(task, opts, &best, &st, &sres, &share)) {
        if (info)
            *info = inf;
        return SWING_STATUS_EINVAL;
    }
    inf.J_motion0 = inf.J_motion = best.J;
    inf.J_stop0 = inf.J_stop = sres.J;
    S_best = motion_objective(task, &best) + sres.J;
    o2 = *opts;
    o2.progress = 0;
    o2.warm = &best;   /* the current motion joins every re-solve's starts */
    for (it = 0; it < SWING_RELSTOP_MAX_ITERS && r >= SWING_RELSTOP_R_MIN; it++) {
        double zc[6], pred, Sc, phi, share_c;
        int a, ok, at_edge = 0;
        size_t need;
        if (!have_model) {   /* a new centre: model the stop there (after a rejection: kept) */
            swing_stop_release_state(&best, z0);
            rc = swing_relstop_model(task, sres.n_ctrl, share, z0, sres.x_free, sres.nx_free,
                                     &V0, g, H, &inf.stop_solves);
            have_model = rc == SWING_STATUS_OK;
        }
        if (rc != SWING_STATUS_OK) {
            rc = rc == SWING_STATUS_ENOMEM ? rc : SWING_STATUS_OK;  /* no model: keep best */
            break;
        }
        tk = *task;
        tk.relcost_on = 1;
        memcpy(tk.relcost_z0, z0, sizeof z0);
        memcpy(tk.relcost_g, g, sizeof g);
        if (psd_project(H, tk.relcost_H) != 0)
            break;
        for (a = 0; a < 6; a++) {
            tk.relbox_lo[a] = z0[a] - r * zscale(z0, a);
            tk.relbox_hi[a] = z0[a] + r * zscale(z0, a);
        }
        for (a = 0; a < 4; a++)
            tk.qf[a] = z0[a];   /* the starts' release guess */
        need = swing_opt_memsize(&tk, &o2);
        if (need > cap) {
            void *w = realloc(work, need);
            if (!w) {
                rc = SWING_STATUS_ENOMEM;
                break;
            }
            work = w;
            cap = need;
        }
        inf.iters++;
        if (swing_opt_solve(&tk, &o2, work, &cand) != SWING_STATUS_OK || !motion_ok(task, &cand)) {
            r *= 0.25;
            continue;
        }
        swing_stop_release_state(&cand, zc);
        phi = 0.0;
        for (a = 0; a < 6; a++) {
            int b;
            const double da = zc[a] - z0[a];
            phi += g[a] * da;
            for (b = 0; b < 6; b++)
                phi += 0.5 * da * tk.relcost_H[6 * a + b] * (zc[b] - z0[b]);
            if (fabs(da) > 0.9 * r * zscale(z0, a))
                at_edge = 1;
        }
        pred = S_best - (motion_objective(task, &cand) + sres.J + phi);
        ok = plan(task, opts, &cand, &st, &cres, &share_c);
        Sc = ok ? motion_objective(task, &cand) + cres.J : HUGE_VAL;
        if (ok && Sc < S_best - 1e-12 * (1.0 + S_best)) {
            const double actual = S_best - Sc, rho = pred > 0.0 ? actual / pred : 0.0;
            best = cand;
            sres = cres;
            have_model = 0;
            share = share_c;
            S_best = Sc;
            inf.accepted++;
            inf.pred_last = pred;
            inf.actual_last = actual;
            if (rho > 0.75 && at_edge)
                r = fmin(2.0 * r, 1.0);
            else if (rho < 0.25)
                r *= 0.5;
            if (actual < 1e-7 * (1.0 + S_best))
                break;   /* converged: the sum no longer moves */
        } else {
            r *= 0.25;
        }
        if (pred <= SWING_RELSTOP_PRED_REL * (1.0 + S_best))
            break;       /* the model sees nothing more to gain */
    }
    free(work);
    inf.J_motion = best.J;
    inf.J_stop = sres.J;
    inf.r_last = r;
    inf.time_s = swing_opt_now_s() - t0;
    *res = best;
    if (info)
        *info = inf;
    return rc;
}
