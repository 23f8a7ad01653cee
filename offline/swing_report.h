/* swing_report.h - what a run leaves besides the header, as data: the optimised trajectory
 * sampled, the closed-loop run (the double runtime controller against the RK4 plant), the sweep
 * rows. Written out by swing_report_json.h, swing_report_csv.h and swing_report_svg.h. */
#ifndef SWING_REPORT_H
#define SWING_REPORT_H

#include <stddef.h>
#include <stdint.h>
#include "swing_header.h"
#include "swing_opt.h"
#include "swing_task.h"

#define SWING_REPORT_SIL_HOLD_S 1.0   /* closed loop keeps running this long after the planned
                                         stop (or t_f): the arm at rest */
#define SWING_REPORT_RK4_SUBSTEPS 4   /* plant RK4 steps per control tick */

/* One sample of the optimised trajectory. tau is the inverse-dynamics torque along it (eq. A.6):
 * what a perfect computed-torque controller commands. Angles: theta1 from the +x axis, theta2
 * relative to link 1 (swing_model.h). */
typedef struct swing_report_traj_pt {
    double t_s;
    double q_rad[2], qd_rad_s[2], qdd_rad_s2[2];  /* joint 1, joint 2 */
    double tau_Nm[2];
    double taud_Nm_s[2];         /* torque rate dtau/dt (the segment's jerk; right limit at a knot,
                                    left at t_f) */
} swing_report_traj_pt;

/* One control tick of the closed-loop simulation: runtime controller (double build) + RK4 plant
 * of the task's model, torque held over the tick (zero-order hold). */
typedef struct swing_report_sil_pt {
    double t_s;                       /* k / tick_hz */
    double qdes_rad[2], qd_des_rad_s[2]; /* the controller's reference at tick k */
    double q_rad[2], qd_rad_s[2];     /* plant state measured at tick k */
    double tau_Nm[2];                 /* command issued at tick k */
    double err_rad[2];                /* qdes - q */
    int status;                       /* swing_ctrl_step's return value at tick k */
} swing_report_sil_pt;

/* What the closed-loop run amounts to. */
typedef struct swing_report_sil_sum {
    int ticks;                  /* ticks simulated */
    int tf_ticks;               /* ticks up to t_f (the spline part) */
    int sat_ticks;              /* ticks with a clipped torque (diag.sat_ticks) */
    int final_status;           /* status of the last tick */
    uint32_t faults;            /* SWING_CTRL_FAULT_* latched at the end (0 = none) */
    int fault_tick;             /* first tick with an error status, -1 if none */
    double err_peak_rad;        /* largest |qdes - q| over joints, whole run */
    double err_peak_tf_rad;     /* the same up to t_f */
    double tau_peak_Nm[2];      /* largest |tau command| per joint */
    double final_err_rad[2];    /* hold posture - q at the last tick */
    double release_x[4];        /* plant state at the t_f tick (the payload leaves then: the
                                   plant switches to the arm without it when released) */
    double land_x_m, land_err_m; /* a target throw: the payload's landing x from the plant's
                                   tip state at release (ballistic integration) and its error */
    double final_qd_rad_s[2];   /* plant joint rates at the last tick */
    int stop_ticks;             /* ticks of the header's planned stop after t_f (0: none) */
    double rest_after_s;        /* the last tick is this long after the end of the planned
                                   motion (t_f, plus the stop) */
} swing_report_sil_sum;

/* "at rest" in the reports: |qd| below this on both joints at the last tick [rad/s] (the
 * figure issue 12 asks of the SIL 1 s after the stop ends) */
#define SWING_REPORT_REST_QD 0.01

/* A throw to a target (issue 12): the release state and the free flight after it. */
typedef struct swing_report_release {
    double z[6];                /* q1, q2 [rad], qd1, qd2 [rad/s], qdd1, qdd2 at t_f */
    double tip[4];              /* tip x, y [m], vx, vy [m/s] at release */
    double speed_m_s;           /* |tip velocity| */
    double flight_s;            /* to the line y = target y (ballistic integration) */
    double land_x_m, err_m;     /* landing x and |land_x - target x| */
    double target_xy_m[2];
} swing_report_release;

/* Everything the JSON summary of one run says. task_path may be NULL; sil may be NULL (no
 * closed-loop section). ok: the run met its limits and converged (the tool's exit status 0). */
typedef struct swing_report_run {
    const char *tool_version;
    const char *task_path;
    uint64_t input_hash;
    const swing_task *task;
    const swing_opt_opts *opts;
    const swing_opt_result *res;
    int ok;
    const swing_report_sil_sum *sil;
    const swing_opt_result *stop;       /* the planned stop after t_f (NULL: none needed) */
    const swing_task *stop_task;        /* its task (model after release, bounds) */
    int stop_ok;                        /* it is within the limits */
    const swing_report_release *release; /* a throw to a target (NULL: none) */
} swing_report_run;

/* One row of a control-point sweep. */
typedef struct swing_report_sweep_row {
    int n_ctrl;
    int status;                 /* swing_sqp_status of the final solve */
    int ok;                     /* converged and within limits */
    int iters, n_converged, starts;
    int tf_at_bound;            /* -1 tf_min, 0 interior, +1 tf_max */
    double J, tf_s, tf_free_s, time_s, kkt;
    double tau_margin_Nm, qd_margin_rad_s;
} swing_report_sweep_row;

/* Sample the trajectory of res at n >= 2 equally spaced times on [0, tf_s] (both ends
 * included) into pts[n]. Returns OK or EINVAL. */
int swing_report_traj(const swing_task *task, const swing_opt_result *res, int n,
                      swing_report_traj_pt *pts);

/* Number of ticks the closed-loop run of hin takes: t_f (then the planned stop, if
 * any), then SWING_REPORT_SIL_HOLD_S of hold. Returns OK, or the swing_ctrl_init status (the parameter
 * set is not accepted by the runtime). */
int swing_report_sil_len(const swing_header_input *hin, int *n_out);

/* Run the runtime controller on parameter set hin (exactly what the header holds) against the
 * task's model from task->q0 for n ticks (swing_report_sil_len) into pts[n]; sum may be NULL.
 * Returns OK, or the swing_ctrl_init status. */
int swing_report_sil(const swing_header_input *hin, const swing_task *task, int n,
                     swing_report_sil_pt *pts, swing_report_sil_sum *sum);

#endif
