/* swing_relstop.h - target_objective = motion+stop (issue 12): the target throw's release state
 * chosen for the least effort of the motion AND its planned stop, J_motion + J_stop, instead of
 * the motion's alone (the stop then planned from it, swing_stop.h).
 *
 * Method: a trust-region outer loop on the release state z = {q1, q2, qd1, qd2, qdd1, qdd2} at
 * t_f. The stop's optimal effort V(z) (the stop problem of swing_stop_task solved from z, its
 * duration free) is modelled around the current release z0 by a quadratic
 *     V(z) ~ V(z0) + g' (z - z0) + 1/2 (z - z0)' H (z - z0),
 * g and H from central differences of V (each V a converged SQP solve of the stop, warm from
 * the one at z0; H projected onto the positive semi-definite cone); the motion is then re-solved
 * (swing_opt_solve, its multi-start warm from the current motion) with the model added to its
 * objective - exact first and second derivatives through the spline's end state
 * (swing_problem.c, relcost) - and z boxed to z0 +- r max(1, |z0|) within qf_min..qf_max. A
 * candidate is accepted only when its delivered sum, the motion's J plus the stop swingopt plans
 * for it (swing_stop_plan: snapped, verified at every tick), is lower; r grows or shrinks with
 * the ratio of actual to predicted decrease. So the sum delivered is never above the one of
 * target_objective = motion (the loop starts from that optimum), and everything is
 * deterministic (no clock, no thread-count dependence). A local method: it improves the
 * release around the motion-only optimum, it does not search other release basins. */
#ifndef SWING_RELSTOP_H
#define SWING_RELSTOP_H

#include "swing_opt.h"
#include "swing_task.h"

#define SWING_RELSTOP_MAX_ITERS 8     /* outer iterations (motion re-solves) */
#define SWING_RELSTOP_R0 0.1          /* initial trust radius, relative to max(1, |z0|) */
#define SWING_RELSTOP_R_MIN 1e-3      /* stop when it shrinks below this */
#define SWING_RELSTOP_FD_REL 1e-3     /* difference step of V, relative to max(1, |z0|) */
#define SWING_RELSTOP_PRED_REL 1e-4   /* stop when the model predicts less than this share of
                                         the sum (the delivered stop's J - snapped duration,
                                         refined grid - differs from the model's V by ~1e-6) */

typedef struct swing_relstop_info {
    int iters;                   /* motion re-solves */
    int accepted;                /* of them, accepted (lower delivered sum) */
    int stop_solves;             /* SQP solves of the stop for the models */
    double J_motion0, J_stop0;   /* the motion-only optimum and its planned stop (option off) */
    double J_motion, J_stop;     /* what is delivered */
    double pred_last, actual_last; /* predicted and actual decrease of the last accepted step */
    double r_last;               /* the trust radius at the end */
    double time_s;               /* wall time of the loop (report only) */
} swing_relstop_info;

/* The stop's optimal effort V(z) and its quadratic model at z0 (see above): n_stop control
 * points, the torque bound at share of the task's (swing_stop_task), solved from x_start
 * (nx_start values, a free-t_f stop decision vector of that size, e.g. a planned stop's
 * x_free). V0, g[6], H[36] (row-major, symmetric, not projected). Returns OK, or EINVAL /
 * ENOMEM / ENUMERIC (a stop solve did not converge). *solves (may be NULL) += SQP solves. */
int swing_relstop_model(const swing_task *task, int n_stop, double share, const double z0[6],
                        const double *x_start, int nx_start, double *V0, double g[6],
                        double H[36], int *solves);

/* The stop's optimal effort at z alone (as swing_relstop_model's V0). */
int swing_relstop_value(const swing_task *task, int n_stop, double share, const double z[6],
                        const double *x_start, int nx_start, double *V, int *solves);

/* The outer loop. res: in, the motion-only optimum of task (swing_opt_solve with opts, within
 * the limits); out, the motion whose release minimises J_motion + J_stop (res itself when no
 * candidate lowers the sum). info (may be NULL) receives the figures. Returns OK (also when
 * nothing was better), ENOMEM, or EINVAL when the motion-only optimum has no stop within the
 * limits (nothing to compare against: res unchanged). */
int swing_relstop_solve(const swing_task *task, const swing_opt_opts *opts,
                        swing_opt_result *res, swing_relstop_info *info);

#endif
