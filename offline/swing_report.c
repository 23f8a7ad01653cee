/* swing_report.c - the data of a run's reports (swing_report.h): the optimised trajectory
 * sampled with its inverse-dynamics torque, and the closed loop of the runtime controller (the
 * double build, linked into the tool) against the RK4 plant of the task's model. */
#include <math.h>
#include <string.h>
#include "swing_ctrl.h"
#include "swing_model.h"
#include "swing_plant.h"
#include "swing_stop.h"
#include "swing_pset.h"
#include "swing_report.h"
#include "swing_spline.h"
#include "swing_status.h"

int swing_report_traj(const swing_task *task, const swing_opt_result *res, int n,
                      swing_report_traj_pt *pts)
{
    int k, j;
    if (!task || !res || !pts || n < 2 || res->n_ctrl < SWING_SPLINE_MIN_CTRL || !(res->tf_s > 0))
        return SWING_STATUS_EINVAL;
    for (k = 0; k < n; k++) {
        swing_report_traj_pt *p = &pts[k];
        /* t exactly 0 and t_f at the ends; k / (n-1) keeps the interior evenly spaced */
        p->t_s = k == n - 1 ? res->tf_s : res->tf_s * (double)k / (double)(n - 1);
        for (j = 0; j < 2; j++)
            swing_spline_eval(res->n_ctrl, res->P[j], res->tf_s, p->t_s, &p->q_rad[j],
                              &p->qd_rad_s[j], &p->qdd_rad_s2[j]);
        swing_model_inverse(&task->model, p->q_rad, p->qd_rad_s, p->qdd_rad_s2, p->tau_Nm);
        {
            /* dtau/dt = dtau/dq qd + dtau/dqd qdd + M jerk, jerk = (-p_s + 3p_s+1 - 3p_s+2 +
             * p_s+3) / h^3 on segment s (eq. 1.20 differentiated three times) */
            double Jq[2][2], Jv[2][2], Ja[2][2], jk[2], u, h = res->tf_s / (res->n_ctrl - 3);
            int s, i;
            swing_spline_locate(res->n_ctrl, res->tf_s, p->t_s, &s, &u);
            for (j = 0; j < 2; j++) {
                const double *P = res->P[j];
                jk[j] = (-P[s] + 3.0 * P[s + 1] - 3.0 * P[s + 2] + P[s + 3]) / (h * h * h);
            }
            swing_model_inverse_jac(&task->model, p->q_rad, p->qd_rad_s, p->qdd_rad_s2, 0, Jq,
                                    Jv, Ja);
            for (i = 0; i < 2; i++)
                p->taud_Nm_s[i] = Jq[i][0] * p->qd_rad_s[0] + Jq[i][1] * p->qd_rad_s[1]
                                  + Jv[i][0] * p->qdd_rad_s2[0] + Jv[i][1] * p->qdd_rad_s2[1]
                                  + Ja[i][0] * jk[0] + Ja[i][1] * jk[1];
        }
    }
    return SWING_STATUS_OK;
}

int swing_report_sil_len(const swing_header_input *hin, int *n_out)
{
    static swing_ctrl ctl;   /* static: the runtime's state lives outside any stack frame */
    swing_pval traj[SWING_PARAMS_MAX_TRAJ];
    swing_params p;
    double ticks;
    int st;
    if (!hin || !n_out)
        return SWING_STATUS_EINVAL;
    /* a set the header writer would refuse cannot run either: ERANGE (as before the split) */
    st = swing_pset_build(hin, traj, &p) != SWING_STATUS_OK ? SWING_STATUS_ERANGE
                                                            : swing_ctrl_init(&ctl, &p);
    if (st != SWING_STATUS_OK)
        return st;
    ticks = (double)swing_ctrl_motion_ticks(&ctl) + ceil(SWING_REPORT_SIL_HOLD_S * hin->tick_hz)
            + 1.0;
    *n_out = (int)ticks;
    return SWING_STATUS_OK;
}

int swing_report_sil(const swing_header_input *hin, const swing_task *task, int n,
                     swing_report_sil_pt *pts, swing_report_sil_sum *sum)
{
    static swing_ctrl ctl;
    swing_pval traj[SWING_PARAMS_MAX_TRAJ];
    swing_params p;
    swing_plant_opts po;
    swing_plant pl;
    swing_report_sil_sum s;
    double dt, hold_q[2];
    int st, k, j;

    if (!hin || !task || !pts || n < 1)
        return SWING_STATUS_EINVAL;
    /* a set the header writer would refuse cannot run either: ERANGE (as before the split) */
    st = swing_pset_build(hin, traj, &p) != SWING_STATUS_OK ? SWING_STATUS_ERANGE
                                                            : swing_ctrl_init(&ctl, &p);
    if (st != SWING_STATUS_OK)
        return st;
    memset(&s, 0, sizeof(s));
    /* t_f in ticks, as the parameter set defines it (swing_params.h) */
    s.tf_ticks = (int)(hin->ticks_per_seg * (uint32_t)(hin->n_ctrl - 3));
    dt = 1.0 / hin->tick_hz;
    swing_plant_opts_default(&po, &task->model);
    st = swing_plant_init(&pl, &po, task->q0);
    if (st != SWING_STATUS_OK)
        return st;
    s.fault_tick = -1;
    for (k = 0; k < n; k++) {
        swing_report_sil_pt *pt = &pts[k];
        swing_meas meas;
        swing_cmd cmd;
        double e;
        pt->t_s = k * dt;
        (void)swing_ctrl_reference(&ctl, (uint32_t)k, pt->qdes_rad, pt->qd_des_rad_s, 0);
        for (j = 0; j < 2; j++) {
            meas.q_rad[j] = pl.x[j];
            meas.qd_rad_s[j] = pl.x[2 + j];
        }
        pt->status = swing_ctrl_step(&ctl, &meas, &cmd);
        if (pt->status < 0 && s.fault_tick < 0)
            s.fault_tick = k;
        for (j = 0; j < 2; j++) {
            pt->q_rad[j] = pl.x[j];
            pt->qd_rad_s[j] = pl.x[2 + j];
            pt->tau_Nm[j] = cmd.tau_Nm[j];
            pt->err_rad[j] = pt->qdes_rad[j] - pl.x[j];
            e = fabs(pt->err_rad[j]);
            if (e > s.err_peak_rad)
                s.err_peak_rad = e;
            if (k <= s.tf_ticks && e > s.err_peak_tf_rad)
                s.err_peak_tf_rad = e;
            if (fabs(cmd.tau_Nm[j]) > s.tau_peak_Nm[j])
                s.tau_peak_Nm[j] = fabs(cmd.tau_Nm[j]);
        }
        if (k == s.tf_ticks) {
            /* release: the payload leaves the plant's arm at t_f (issue 12) */
            for (j = 0; j < 4; j++)
                s.release_x[j] = pl.x[j];
            swing_task_model_after(task, &pl.o.model);
            if (task->target_set) {
                s.land_x_m = swing_throw_check(&pl.o.model, pl.x, task->target_xy_m[1], 1e-6, 0, 0);
                s.land_err_m = fabs(s.land_x_m - task->target_xy_m[0]);
            }
        }
        /* a refused step leaves the state as it was; the controller's watchdog then acts */
        (void)swing_plant_step(&pl, cmd.tau_Nm, dt, SWING_REPORT_RK4_SUBSTEPS);
        s.final_status = pt->status;
    }
    s.ticks = n;
    if (hin->sections & SWING_PARAMS_SEC_STOP)
        s.stop_ticks = (int)(hin->stop.ticks_per_seg * (uint32_t)(hin->stop.n_ctrl - 3));
    s.rest_after_s = (double)(n - 1 - (int)swing_ctrl_motion_ticks(&ctl)) * dt;
    s.sat_ticks = (int)ctl.d.sat_ticks;
    s.faults = ctl.d.faults;
    /* the hold posture: the reference is constant from the end of the motion on */
    (void)swing_ctrl_reference(&ctl, swing_ctrl_motion_ticks(&ctl), hold_q, 0, 0);
    for (j = 0; j < 2; j++) {
        s.final_err_rad[j] = hold_q[j] - pts[n - 1].q_rad[j];
        s.final_qd_rad_s[j] = pts[n - 1].qd_rad_s[j];
    }
    if (sum)
        *sum = s;
    return SWING_STATUS_OK;
}
