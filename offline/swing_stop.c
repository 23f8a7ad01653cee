/* swing_stop.c - the planned stop after t_f (swing_stop.h, issue 12). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "swing_model.h"
#include "swing_spline.h"
#include "swing_status.h"
#include "swing_stop.h"

void swing_stop_release_state(const swing_opt_result *main_res, double z[6])
{
    int j;
    for (j = 0; j < 2; j++)
        swing_spline_eval(main_res->n_ctrl, main_res->P[j], main_res->tf_s, main_res->tf_s, &z[j],
                          &z[2 + j], &z[4 + j]);
}

void swing_stop_task(const swing_task *task, const double rel[6], swing_task *st)
{
    const double inf = HUGE_VAL;
    double T;
    int j, k;
    *st = *task;
    swing_task_model_after(task, &st->model);
    st->model_arm = st->model;
    st->payload_kg = 0.0;
    st->release = 0;
    st->n_ctrl = task->stop_n_ctrl > 0 ? task->stop_n_ctrl : SWING_TASK_STOP_N_CTRL;
    st->tf_min_s = task->stop_tf_min_s > 0 ? task->stop_tf_min_s : SWING_TASK_STOP_TF_MIN;
    st->tf_max_s = task->stop_tf_max_s > 0 ? task->stop_tf_max_s : SWING_TASK_STOP_TF_MAX;
    /* guess: a braking time of 2 |qd| / (10 rad/s^2) per joint, within the bounds */
    T = 2.0 * fmax(fabs(rel[2]), fabs(rel[3])) / 10.0;
    T = fmin(fmax(T, st->tf_min_s), st->tf_max_s);
    st->tf_guess_s = T;
    st->bc_custom = 1;
    for (j = 0; j < 2; j++) {
        double qe = rel[j] + 0.5 * rel[2 + j] * T;   /* a uniform deceleration's end */
        st->q0[j] = rel[j];
        st->q0[2 + j] = rel[2 + j];
        st->bc_fixed[j][0] = SWING_BC_Q | SWING_BC_QD | SWING_BC_QDD;
        st->bc_qdd[j][0] = rel[4 + j];
        st->bc_fixed[j][1] = SWING_BC_QD | SWING_BC_QDD;   /* at rest, posture free */
        st->bc_qdd[j][1] = 0.0;
        for (k = 0; k < 3; k++) {
            st->bc_lo[j][0][k] = st->bc_lo[j][1][k] = -inf;
            st->bc_hi[j][0][k] = st->bc_hi[j][1][k] = inf;
        }
        if (task->stop_q_box) {
            st->bc_lo[j][1][0] = task->stop_q_min[j];
            st->bc_hi[j][1][0] = task->stop_q_max[j];
            qe = fmin(fmax(qe, task->stop_q_min[j]), task->stop_q_max[j]);
        }
        st->qf[j] = qe;
        st->qf[2 + j] = 0.0;
    }
    {
        /* the same torque bound, never above the actuator clip, planned to the share
         * stop_tau_share of it: the rest is headroom for the tracking corrections (a stop
         * planned to the clip itself saturates in closed loop as soon as the plant differs
         * from the model). Never below the torque the release state itself needs under the
         * model after t_f (eq. A.6 at t_f), which the stop cannot change. */
        const double share = task->stop_tau_share > 0.0 && task->stop_tau_share <= 1.0
                                 ? task->stop_tau_share : SWING_TASK_STOP_TAU_SHARE;
        double tau0[2];
        swing_model_inverse(&st->model, rel, rel + 2, rel + 4, tau0);
        for (j = 0; j < 2; j++) {
            const double lim = task->tau_mode != SWING_TAU_NONE
                                   ? fmin(task->tau_max_Nm[j], task->tau_sat_Nm[j])
                                   : task->tau_sat_Nm[j];
            st->tau_max_Nm[j] = fmin(lim, fmax(share * lim, fabs(tau0[j])));
        }
    }
    st->tau_mode = SWING_TAU_HARD;
    st->objective = SWING_OBJ_EFFORT;   /* the stop is minimum effort whatever the motion's */
    st->target_set = 0;                 /* its end is at rest: no landing, no release box */
    st->qf_box = 0;
    st->smooth_ends = 0;
}

int swing_stop_ok(const swing_task *stop, const swing_opt_result *res)
{
    int ok = res->status == SWING_SQP_CONVERGED && res->verify.tau_margin_Nm >= -1e-9;
    if (stop->vel_mode != SWING_VEL_NONE && res->verify.qd_margin_rad_s < -1e-6)
        ok = 0;
    return ok;
}

size_t swing_stop_memsize(const swing_task *task, const swing_opt_result *main_res,
                          const swing_opt_opts *opts)
{
    swing_task st;
    double rel[6];
    swing_stop_release_state(main_res, rel);
    swing_stop_task(task, rel, &st);
    return swing_opt_memsize(&st, opts);
}

int swing_stop_solve(const swing_task *task, const swing_opt_result *main_res,
                     const swing_opt_opts *opts, void *work, swing_task *st,
                     swing_opt_result *res)
{
    double rel[6];
    swing_stop_release_state(main_res, rel);
    swing_stop_task(task, rel, st);
    return swing_opt_solve(st, opts, work, res);
}

int swing_stop_plan(const swing_task *task, const swing_opt_result *main_res,
                    const swing_opt_opts *opts, swing_task *st, swing_opt_result *res,
                    int *ok_out, int *tried_out)
{
    /* stop_n_ctrl = 0 (auto): 8 points, then more while no stop is within the limits (a speed
     * bound can need them: throw with qd_max 8 8 is 6e-3 rad/s over at 8, within at 11) */
    static const int sizes[] = {SWING_TASK_STOP_N_CTRL, 11, 14, 20};
    const int nsz = task->stop_n_ctrl ? 1 : (int)(sizeof(sizes) / sizeof(sizes[0]));
    swing_opt_opts so = *opts;
    const double share = task->stop_tau_share > 0.0 && task->stop_tau_share <= 1.0
                             ? task->stop_tau_share : SWING_TASK_STOP_TAU_SHARE;
    int rc = SWING_STATUS_OK, k, tried = 0, ok = 0;
    so.continuation = 0;     /* a stop has few free points: no smaller splines to seed from */
    so.progress = 0;
    so.warm = 0;
    /* first at stop_tau_share of the bound; when no size gives a stop within that, once more
     * at the full bound (no headroom left: the closed-loop check then decides) */
    for (k = 0; k < 2 * nsz && !ok; k++) {
        swing_task tk = *task;
        void *work;
        if (k == nsz && share >= 1.0)
            break;   /* already planned to the full bound */
        if (k >= nsz)
            tk.stop_tau_share = 1.0;
        if (!task->stop_n_ctrl) {
            const double tmin = task->stop_tf_min_s > 0 ? task->stop_tf_min_s
                                                        : SWING_TASK_STOP_TF_MIN;
            if (k % nsz > 0 && tmin * task->tick_hz / (sizes[k % nsz] - 3) < 1.0) {
                k = k < nsz ? nsz - 1 : 2 * nsz;   /* segments shorter than a tick: next pass */
                continue;
            }
            tk.stop_n_ctrl = sizes[k % nsz];
        }
        work = malloc(swing_stop_memsize(&tk, main_res, &so));
        if (!work) {
            rc = SWING_STATUS_ENOMEM;
            break;
        }
        rc = swing_stop_solve(&tk, main_res, &so, work, st, res);
        free(work);
        if (rc != SWING_STATUS_OK)
            break;
        tried++;
        ok = swing_stop_ok(st, res);
    }
    *ok_out = ok;
    if (tried_out)
        *tried_out = tried;
    return tried ? SWING_STATUS_OK : rc;
}

int swing_stop_plan_free(const swing_task *task, const swing_opt_result *main_res,
                         const swing_opt_opts *opts, swing_task *st, swing_opt_result *res)
{
    swing_opt_opts so = *opts;
    double rel[6];
    void *work;
    int rc;
    so.continuation = 0;
    so.progress = 0;
    so.warm = 0;
    swing_stop_release_state(main_res, rel);
    swing_stop_task(task, rel, st);
    st->tau_mode = SWING_TAU_NONE; /* no torque bound; tau_max_Nm kept for the report */
    st->vel_mode = SWING_VEL_NONE; /* no speed bound */
    st->taud_max_Nm_s[0] = st->taud_max_Nm_s[1] = 0.0; /* no torque-rate bound */
    work = malloc(swing_opt_memsize(st, &so));
    if (!work)
        return SWING_STATUS_ENOMEM;
    rc = swing_opt_solve(st, &so, work, res);
    free(work);
    return rc;
}

double swing_throw_check(const swing_model *mdl, const double z[4], double y_floor, double dt_s,
                         double *t_out, double tip_out[4])
{
    const double l1 = mdl->l_m[0], l2 = mdl->l_m[1], g = mdl->g_m_s2;
    const double a = z[0], b = z[0] + z[1], wa = z[2], wb = z[2] + z[3];
    double x = l1 * cos(a) + l2 * cos(b), y = l1 * sin(a) + l2 * sin(b);
    double vx = -l1 * sin(a) * wa - l2 * sin(b) * wb, vy = l1 * cos(a) * wa + l2 * cos(b) * wb;
    double t = 0.0;
    long k;
    if (tip_out) {
        tip_out[0] = x;
        tip_out[1] = y;
        tip_out[2] = vx;
        tip_out[3] = vy;
    }
    for (k = 0; k < 100000000L && (y > y_floor || vy > 0.0); k++) {
        const double x0 = x, y0 = y;
        x += vx * dt_s;
        y += vy * dt_s - 0.5 * g * dt_s * dt_s;
        vy -= g * dt_s;
        t += dt_s;
        if (y <= y_floor && y0 > y_floor) {
            const double f = (y0 - y_floor) / (y0 - y);
            x = x0 + f * (x - x0);
            t += (f - 1.0) * dt_s;
            break;
        }
    }
    if (t_out)
        *t_out = t;
    return x;
}

int swing_stop_section(const swing_task *st, const swing_opt_result *r, uint32_t *n_ctrl,
                       uint32_t *ticks_per_seg, double model[7], double *traj_out)
{
    swing_model_consts mc;
    const int n = r->n_ctrl, m = r->n_ctrl - 1;
    int j, i;
    if (n < SWING_SPLINE_MIN_CTRL || n > SWING_SPLINE_MAX_CTRL || r->ticks_per_seg < 1u
        || fabs(r->tf_s - (double)r->ticks_per_seg * (n - 3) / st->tick_hz) > 1e-12 * r->tf_s)
        return SWING_STATUS_EINVAL;
    for (j = 0; j < 2; j++)
        if (!(r->P[j][m] == r->P[j][m - 1] && r->P[j][m - 1] == r->P[j][m - 2]))
            return SWING_STATUS_EINVAL;
    swing_model_consts_get(&st->model, &mc);
    model[0] = mc.alpha;
    model[1] = mc.beta;
    model[2] = mc.delta;
    model[3] = mc.g1;
    model[4] = mc.g2;
    model[5] = st->model.b_Nms[0];
    model[6] = st->model.b_Nms[1];
    for (j = 0; j < 2; j++)
        for (i = 0; i < n; i++)
            traj_out[j * n + i] = r->P[j][i];
    traj_out[2 * n] = r->tf_s;
    *n_ctrl = (uint32_t)n;
    *ticks_per_seg = r->ticks_per_seg;
    return SWING_STATUS_OK;
}
