/* swing_task.h - a task: model, boundary states, limits, spline size, LQR weights, tick rate.
 * Read from a line-oriented "key = value" text file with '#' comments (README "Task files").
 * Conventions as swing_model.h: theta1 from +x, theta2 relative to link 1, gravity along -y. */
#ifndef SWING_TASK_H
#define SWING_TASK_H

#include <stddef.h>
#include "swing_model.h"

typedef enum swing_tau_mode {
    SWING_TAU_NONE = 0,      /* no torque bound in the optimisation */
    SWING_TAU_HARD = 1,      /* |tau_i(t)| <= tau_max_i on a time grid, verified densely */
    SWING_TAU_SOFT = 2       /* report eq. 2.17-2.18 penalty with weight tau_weight */
} swing_tau_mode;

typedef enum swing_vel_mode {
    SWING_VEL_NONE = 0,
    SWING_VEL_HULL = 1,      /* convex hull of derivative control points, eq. 2.13-2.15 */
    SWING_VEL_POINTWISE = 2  /* |qd_i(t)| <= qd_max_i on the torque grid */
} swing_vel_mode;

typedef enum swing_objective {
    SWING_OBJ_EFFORT = 0,    /* J = 1/2 int |tau|^2 dt (eq. 2.1) */
    SWING_OBJ_TIME = 1,      /* t_f, under the hard bounds (the path is free too) */
    SWING_OBJ_EFFORT_TIME = 2 /* J + time_weight t_f */
} swing_objective;

#define SWING_TARGET_OBJ_MOTION 0       /* target_objective = motion (default) */
#define SWING_TARGET_OBJ_MOTION_STOP 1  /* target_objective = motion+stop */
#define SWING_SMOOTH_START 1 /* smooth_ends: qdd = 0 at t = 0 */
#define SWING_SMOOTH_END 2   /* qdd = 0 at t = t_f */
#define SWING_TASK_MAX_KEYS 64      /* room for the key table (swing_task.c checks it) */

typedef struct swing_task {
    char name[64];            /* file stem, e.g. "shoulder" */
    swing_model model;
    double q0[4];             /* theta1, theta2 [rad], theta1_dot, theta2_dot [rad/s] at t = 0 */
    double qf[4];             /* the same at t = t_f */
    int n_ctrl;               /* control points per joint, SWING_SPLINE_MIN_CTRL..MAX */
    double tf_guess_s, tf_min_s, tf_max_s;
    swing_tau_mode tau_mode;
    double tau_max_Nm[2];     /* optimisation bound (tau_mode != NONE) */
    double tau_weight;        /* soft-penalty weight W (eq. 2.18 / constrained problem of 2.5) */
    int tau_points;           /* torque-constraint points per segment */
    swing_vel_mode vel_mode;
    double qd_max_rad_s[2];
    double lqr_q[4];          /* diagonal of Q on e = [e1 e2 e1_dot e2_dot] */
    double lqr_r[2];          /* diagonal of R */
    int tick_hz;              /* control tick rate [Hz] */
    double tau_sat_Nm[2];     /* runtime actuator clip (default: tau_max if bounded, else 100) */
    double watchdog_rad;      /* runtime tracking-error bound */
    /* General boundary conditions (swing_spline.h SWING_BC_*), used when bc_custom != 0: per
     * joint j and end e (0: t = 0, 1: t = t_f) the fixed quantities; fixed q, qd values come
     * from q0 / qf, fixed qdd values from bc_qdd [rad/s^2]; q0 / qf also start the free ones.
     * Free values may be boxed: bc_lo[j][e][k] <= value k (q, qd, qdd) <= bc_hi[j][e][k]
     * (-inf / +inf: no bound). bc_custom = 0: q and qd fixed at both ends (eq. 2.5-2.8). */
    int bc_custom;
    unsigned bc_fixed[2][2];
    double bc_qdd[2][2];
    double bc_lo[2][2][3], bc_hi[2][2][3];
    /* Payload and the planned stop (issue 12). model above is the arm during the motion, the
     * payload folded in (swing_model_add_tip_mass); model_arm is the arm as the file gives it. */
    double payload_kg;        /* point mass at the tip of link 2 (0: none) */
    int release;              /* 1: the payload leaves at t_f (the model after t_f is model_arm) */
    swing_model model_arm;
    int stop_n_ctrl;          /* planned-stop control points per joint (0: auto, 8 then 11, 14,
                                 20 until one is within the limits) */
    double stop_tf_min_s, stop_tf_max_s;   /* its duration bounds (0: defaults 0.1, 5 s) */
    int stop_q_box;           /* 1: stop_q_min..stop_q_max bound the stop's end posture */
    double stop_q_min[2], stop_q_max[2];
    int stop_optional;        /* 1: no stop within the limits is a warning, not exit 4 */
    double stop_tau_share;    /* the stop is planned to this share of min(tau_max, tau_sat),
                                 leaving the rest to the tracking corrections (0: default) */
    /* throw to a target: the payload lands at (target x, target y) on the line y = target y in
     * free flight from the tip at t_f; the release state is then free (qf only starts it),
     * within qf_min..qf_max when given (qf_box) */
    int target_set;
    double target_xy_m[2];
    int qf_box;
    double qf_min[4], qf_max[4];
    /* target_objective (issue 12): what the target throw's release state minimises -
     * SWING_TARGET_OBJ_MOTION: the motion's effort (the stop is planned afterwards);
     * SWING_TARGET_OBJ_MOTION_STOP: the motion's effort plus the planned stop's (swing_relstop.h) */
    int target_objective;
    /* Set by the offline outer loop of motion+stop (swing_relstop.c), never by the parser: a
     * quadratic model of the stop's effort over the release state z = {q1, q2, qd1, qd2, qdd1,
     * qdd2} at t_f, relcost_g' (z - z0) + 1/2 (z - z0)' relcost_H (z - z0) (relcost_H row-major,
     * positive semi-definite), added to the motion's objective; and a trust box
     * relbox_lo..relbox_hi on z (intersected with qf_min..qf_max). */
    int relcost_on;
    double relcost_z0[6], relcost_g[6], relcost_H[36];
    double relbox_lo[6], relbox_hi[6];
    int starts;               /* multi-start count */
    unsigned long seed;       /* multi-start seed */
    double taud_max_Nm_s[2];  /* torque-rate bound |dtau_i/dt| (0 0 = none) */
    int objective;            /* swing_objective */
    double time_weight;       /* w of J + w t_f [N^2 m^2 s per s] */
    int smooth_ends;          /* SWING_SMOOTH_START | SWING_SMOOTH_END */
    int encoder_counts;       /* encoder counts per turn; 0: no estimator section (swing_est.h) */
    double encoder_noise;     /* rms count noise on top of the quantisation [counts] */
    int encoder_bits;         /* hardware counter width [bits], 8..32 */
    double time_limit_s;      /* solve time limit [s]; 0 = none (default) */
    int key_line[SWING_TASK_MAX_KEYS]; /* line each key was set on, 0 = default (by the key
                                          table's order: use swing_task_key_line) */
} swing_task;

/* Where a parse error happened, for a message the user can act on. */
typedef struct swing_task_error {
    char file[256];
    int line;                 /* 1-based; 0 = whole file (e.g. missing key, cannot open) */
    char key[64];             /* "" if not key-specific */
    char msg[512];            /* what was expected */
} swing_task_error;

#define SWING_TASK_STOP_N_CTRL 8
#define SWING_TASK_STOP_TF_MIN 0.1
#define SWING_TASK_STOP_TF_MAX 5.0
#define SWING_TASK_STOP_TAU_SHARE 0.7

/* The model after t_f: the arm without the payload when it is released, else the model. */
void swing_task_model_after(const swing_task *task, swing_model *out);

/* 1 when the final state is not at rest (qf velocities non-zero, or a target): it needs a stop. */
int swing_task_needs_stop(const swing_task *task);

/* Defaults for every optional key (required keys are left NaN / 0 and must be set). */
void swing_task_defaults(swing_task *task);

/* Parse task text (len bytes, need not be NUL-terminated). fname is used in errors and for
 * task->name (its stem). Returns SWING_STATUS_OK or SWING_STATUS_EPARSE with *err filled. */
int swing_task_parse(const char *text, size_t len, const char *fname, swing_task *task,
                     swing_task_error *err);

/* The 1-based line of the task file that set key (e.g. "tick_hz"), 0 if the key took its
 * default or is unknown. For messages about checks made after parsing (issue 10). */
int swing_task_key_line(const swing_task *task, const char *key);

/* How many numbers a key takes (1..4), 0 for a key that takes a word, -1 for no such key. */
int swing_task_key_numbers(const char *key);

/* Read and parse a file. Returns OK, EPARSE or EIO (err filled). */
int swing_task_load(const char *path, swing_task *task, swing_task_error *err);

#endif
