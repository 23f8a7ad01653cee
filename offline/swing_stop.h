/* swing_stop.h - the planned stop after t_f (issue 12): for a task whose final state is not at
 * rest, the motion from the release state (q, qd, qdd of the main spline at t_f, continuous) to
 * rest, minimum effort (eq. 2.1), duration free within [stop_tf_min, stop_tf_max], end posture
 * free or within stop_q_min..stop_q_max, under stop_tau_share (default 0.8) of the task's
 * torque bound (tau_max, never above tau_sat; tau_sat alone without tau_max; never below the
 * release state's own torque) and the speed bound, verified at every tick, with the model
 * after release. It is one more spline problem of the same machinery: its start has q, qd, qdd
 * fixed, its end qd = qdd = 0 fixed and q free (swing_spline_bc), so its last three control
 * points are equal - the rest the runtime holds. */
#ifndef SWING_STOP_H
#define SWING_STOP_H

#include <stdint.h>
#include "swing_opt.h"
#include "swing_task.h"

/* Release state of a solved main motion: z = {q1, q2, qd1, qd2, qdd1, qdd2} at t_f. */
void swing_stop_release_state(const swing_opt_result *main_res, double z[6]);

/* The stop as a task of its own (model after release, general bcs, stop keys). */
void swing_stop_task(const swing_task *task, const double release[6], swing_task *stop);

/* Within the limits: converged, torque and speed margins >= 0 at every tick. */
int swing_stop_ok(const swing_task *stop, const swing_opt_result *res);

/* Solve the stop of task after main_res (opts as the main solve; the stop's own starts).
 * work: swing_opt_memsize(stop task) bytes - swing_stop_memsize. Returns swing_opt_solve's
 * status; stop_task receives the stop task. */
size_t swing_stop_memsize(const swing_task *task, const swing_opt_result *main_res,
                          const swing_opt_opts *opts);
int swing_stop_solve(const swing_task *task, const swing_opt_result *main_res,
                     const swing_opt_opts *opts, void *work, swing_task *stop_task,
                     swing_opt_result *res);

/* Plan the stop as swingopt does: stop_n_ctrl points, or with stop_n_ctrl = 0 (auto) 8, then
 * 11, 14, 20 while none is within the limits (and its segments stay >= 1 tick); when none is
 * within stop_tau_share of the torque bound, the same once more at the full bound (st's
 * tau_max_Nm says which bound the result was planned to). opts as the
 * main solve (continuation, progress and warm start are turned off). *ok_out = 1 when the last
 * stop tried is within the limits (swing_stop_ok); *tried_out (may be NULL) = stops solved.
 * Returns OK when at least one was solved (st, res: the last), else the failing status
 * (EINVAL: no whole tick per stop segment within the duration bounds; ENOMEM). */
int swing_stop_plan(const swing_task *task, const swing_opt_result *main_res,
                    const swing_opt_opts *opts, swing_task *st, swing_opt_result *res,
                    int *ok_out, int *tried_out);

/* The least-effort stop WITHOUT the torque, torque-rate and speed limits (none of them; the
 * duration bounds and stop_q_min..max kept): for stop_optional = yes when swing_stop_plan found
 * none within the limits, so the header still ends at rest (the runtime refuses a header whose
 * motion does not end at rest without a stop). A minimum-effort spline problem without
 * inequalities other than the duration and end-posture bounds: it always has a solution.
 * stop_n_ctrl points (0: 8). Returns swing_opt_solve's status (ENOMEM). */
int swing_stop_plan_free(const swing_task *task, const swing_opt_result *main_res,
                         const swing_opt_opts *opts, swing_task *st, swing_opt_result *res);

/* The stop as the format-v2 stop section wants it (swing_params_stop; docs/runtime.md,
 * "Parameter format v2"): n_ctrl,
 * ticks_per_seg, the model after t_f (alpha, beta, delta, g1, g2, b1, b2 of stop_task->model),
 * and traj_out[2 n_ctrl + 1]: joint-1 points, joint-2 points, duration [s] - what follows the
 * main 2(m+1)+1 numbers in traj[]. The last three points of each joint are equal (at rest).
 * Returns SWING_STATUS_OK, or EINVAL when the stop does not end at rest exactly or its duration
 * is not ticks_per_seg (n_ctrl - 3) / tick_hz. For the header writer of format v2. */
int swing_stop_section(const swing_task *stop_task, const swing_opt_result *stop,
                       uint32_t *n_ctrl, uint32_t *ticks_per_seg, double model[7],
                       double *traj_out);

/* An independent ballistic check of a release from z = {q1, q2, qd1, qd2} (tip of link 2 of
 * mdl): the flight is integrated in steps of dt_s (exact per step under constant gravity) to the
 * crossing of y = y_floor, interpolated. Returns the landing x [m]; t_out, tip_out (x, y, vx,
 * vy of the release) may be NULL. Independent of swing_problem_landing_x's closed form. */
double swing_throw_check(const swing_model *mdl, const double z[4], double y_floor, double dt_s,
                         double *t_out, double tip_out[4]);

#endif
