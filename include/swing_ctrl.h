/* swing_ctrl.h - the runtime controller: uniform cubic B-spline reference + computed torque + LQR,
 * one call per control tick (report eq. 1.8 / 2.10 with u = -K e, model eq. A.6).
 * Conventions: theta1 from the horizontal x axis, theta2 relative to link 1, gravity along -y,
 * SI units. No malloc, no stdio, no recursion; all memory is the caller's swing_ctrl. */
#ifndef SWING_CTRL_H
#define SWING_CTRL_H

#include <stdint.h>
#include "swing_params.h"
#include "swing_scalar.h"
#include "swing_status.h"

/* Largest n_ctrl this build accepts (default: all the parameter format allows). swing_ctrl
 * does not grow with it: the tick reads the control points from the parameter set. */
#ifndef SWING_CTRL_MAX_CTRL
#define SWING_CTRL_MAX_CTRL SWING_PARAMS_MAX_CTRL
#endif
#define SWING_CTRL_MAX_TICK_HZ 100000u   /* tick_hz accepted by init: 1..this */
#define SWING_CTRL_MAX_SEG_TICKS 65535u  /* ticks_per_seg accepted by init: 1..this */

/* Measurement in, one per tick. */
typedef struct swing_meas {
    swing_real q_rad[2];    /* joint angles */
    swing_real qd_rad_s[2]; /* joint velocities */
} swing_meas;

/* cmd.flags bits (several may be set) */
#define SWING_CTRL_FLAG_SATURATED 0x1u /* a torque was clipped to +-tau_max_Nm this tick */
#define SWING_CTRL_FLAG_DONE 0x2u      /* t >= t_f: planned stop (if any), then hold */
#define SWING_CTRL_FLAG_SAFE 0x4u      /* a latched fault: the safe command was issued */
#define SWING_CTRL_FLAG_FIXOV 0x8u     /* q16: a fixed-point value saturated this tick (never,
                                          by init's range proof; see diag.fixov_count) */
#define SWING_CTRL_FLAG_STO 0x10u      /* safe torque off: zero torque, the sensor is not trusted */

/* Command out, one per tick. */
typedef struct swing_cmd {
    swing_real tau_Nm[2]; /* joint torques, always within +-tau_max_Nm */
    int32_t status;       /* same as swing_ctrl_step's return value */
    uint32_t flags;       /* SWING_CTRL_FLAG_* */
} swing_cmd;

/* diag.faults bits (latched until reset / init) */
#define SWING_CTRL_FAULT_MEAS_Q 0x1u   /* a q measurement was NaN/inf or |q| > meas_q_max_rad */
#define SWING_CTRL_FAULT_MEAS_QD 0x2u  /* a qd measurement was NaN/inf or |qd| > meas_qd_max */
#define SWING_CTRL_FAULT_TRACKING 0x4u /* |q_d - q| > err_max_rad on some joint */
#define SWING_CTRL_FAULT_STALE 0x8u    /* a joint's q reading did not change for stale_ticks ticks
                                          while it had to move (see swing_ctrl_step) */

/* Diagnostics: counters and flags, read by the caller whenever it likes. */
typedef struct swing_ctrl_diag {
    uint32_t ticks;         /* steps since init/reset (saturates at UINT32_MAX) */
    uint32_t sat_ticks;     /* steps on which a torque was clipped */
    uint32_t fixov_count;   /* fixed-point saturation events: 0 in every build, because init's
                               range proof refuses a set whose tick could saturate; counted
                               only by the oracle test build (tests/rt_oracle.c) */
    uint32_t faults;        /* SWING_CTRL_FAULT_* bits */
    uint32_t fault_tick;    /* diag.ticks value of the step that latched the first fault */
    swing_real err_peak_rad; /* largest |q_d - q| seen on any joint while tracking */
} swing_ctrl_diag;

/* One joint's reference on one piece of the motion, in the piece's parameter u in [0, 1]:
 *   q   = base + (b + u (3 cd + u (3 b + u a))) / 6
 *   qd  = ((a u + 2 b) u + cd) k1
 *   qdd = (a u + b) k2
 * Spline segment s (report eq. 1.20, 1.21) from its control points P0..P3 = P[s..s+3]:
 * base = P1, b = P0 - 2 P1 + P2, a = P3 - P0 + 3 (P1 - P2), cd = P2 - P0, k1 = 1 / (2 h),
 * k2 = 1 / h^2 (integer sums of the points: exact in q16). */
typedef struct swing_ctrl_form {
    swing_real base; /* rad */
    swing_real a;    /* rad */
    swing_real b;    /* rad */
    swing_real cd;   /* rad */
} swing_ctrl_form;

/* The piece the clock is in: a spline segment, a stop segment or the final hold. Formed when
 * the clock enters it (a few sums, no products), so a tick only evaluates it. */
typedef struct swing_ctrl_piece {
    uint32_t len;            /* ticks in the piece; 0: the final hold (the clock stops) */
    swing_uinv uinv;         /* u = r / len */
    swing_real k1;           /* 1 / (2 h) [1/s] */
    swing_real k2;           /* 1 / h^2 [1/s^2] */
    const swing_pval *model; /* the model of the piece: p->model to t_f, then the one after */
    swing_ctrl_form form[2]; /* per joint */
} swing_ctrl_piece;

/* Derived at init, constant until the next init. */
typedef struct swing_ctrl_const {
    const swing_params *p;   /* the parameter set (kept, not copied: must outlive ctl); the
                                control points are read from p->traj */
    uint16_t n_ctrl;         /* control points per joint */
    uint32_t n_seg;          /* spline segments = n_ctrl - 3; segments n_seg .. n_seg + n_after
                                - 1 come after t_f (the stop's), then the hold */
    uint16_t n_after;        /* pieces after t_f: stop.n_ctrl - 3 with SWING_PARAMS_SEC_STOP,
                                else 0 (the hold from t_f on) */
    uint32_t seg_ticks;      /* N = ticks_per_seg */
    uint32_t tail_ticks;     /* length T of each piece after t_f [ticks]: stop.ticks_per_seg,
                                1 without a stop (no such piece) */
    swing_uinv seg_uinv;     /* u = r / N */
    swing_uinv tail_uinv;    /* u = r / T */
    swing_real k1[2];        /* [spline, after t_f]: 1 / (2 h), 1 / (2 T) [1/s] */
    swing_real k2[2];        /* [spline, after t_f]: 1 / h^2, 1 / T^2 [1/s^2] */
    swing_rmag q_max_m;      /* swing_r_mag keys of meas_q_max_rad, meas_qd_max_rad_s, */
    swing_rmag qd_max_m;     /* err_max_rad and tau_max_Nm[] (cheap compares per tick) */
    swing_rmag err_max_m;    /* (this one: 6 err_max_rad, see swing_ctrl_step) */
    swing_rmag tau_max_m[2];
    swing_rmag stale_qd_m;   /* key of the stale rule's speed V = meas_qd_max_rad_s / 64 */
    uint16_t stale_ticks;    /* the stale rule's window W (2..65535), see swing_ctrl_step */
    uint16_t brake_ticks;    /* after ETRACKING: brake this long, then safe torque off (0.5 s) */
    swing_real kq6[2][2];    /* K[i][j] / 6 for the position gains j = 0, 1 (rounded): the tick
                                multiplies them by 6 (q_d - q) [1/s^2] */
    swing_real hold_q_rad[2]; /* where the motion ends: the stop's last point, or q(t_f) */
} swing_ctrl_const;

/* Persists across ticks. */
typedef struct swing_ctrl_state {
    uint32_t seg;     /* current piece: < n_seg spline, then n_after after t_f, then the hold */
    uint32_t r;       /* tick within the segment, 0 <= r < its length */
    int32_t latched;  /* 0, SWING_STATUS_EFAULT or SWING_STATUS_ETRACKING */
    uint32_t magic;   /* set by a successful init */
    swing_real q_last[2];  /* last tick's q reading (the stale rule) */
    uint16_t stale_n[2];   /* per joint: consecutive ticks the stale condition held */
    uint16_t sto;          /* 1: safe torque off (latched with the fault) */
    uint16_t brake_n;      /* latched ticks after the latching one (the ETRACKING brake's
                              clock: diag.ticks saturates) */
    swing_real qdd_cmd[2]; /* this tick's v = qdd_d + K e [rad/s^2] (the brake law's while
                              latched), and */
    swing_real tau_law[2]; /* the law's torque before the clip / zero torque [N m]: for
                              swing_est_tick (the model's acceleration of the applied torque) */
    swing_ctrl_piece cur; /* segment seg, formed when the clock entered it */
} swing_ctrl_state;

typedef struct swing_ctrl {
    swing_ctrl_const c;
    swing_ctrl_state s;
    swing_ctrl_diag d;
} swing_ctrl;

/* FNV-1a 32 checksum of a parameter set as defined in swing_params.h (for this build's
 * swing_pval storage). p->traj must hold 2 n_ctrl + 1 values, plus 2 stop.n_ctrl + 1 when
 * stop.n_ctrl > 0; both counts are not range-checked here beyond SWING_PARAMS_MAX_CTRL
 * (larger values hash only that many points). */
uint32_t swing_params_checksum(const swing_params *p);

/* Validate p and derive everything the tick needs (segment polynomials, the hold).
 * Returns SWING_STATUS_OK, or (ctl is then unusable: step returns SWING_STATUS_EINVAL)
 *   EINVAL    ctl, p or p->traj is NULL; or no SWING_PARAMS_SEC_STOP and the motion does
 *             not end at rest (qd(t_f) != 0: its last three points' first and last differ)
 *   EFORMAT   p->format != SWING_PARAMS_FORMAT, or a sections bit this runtime does not know
 *   ERANGE    n_ctrl outside [SWING_PARAMS_MIN_CTRL, SWING_CTRL_MAX_CTRL], tick_hz outside
 *             [1, SWING_CTRL_MAX_TICK_HZ], ticks_per_seg outside [1, SWING_CTRL_MAX_SEG_TICKS],
 *             t_f <= 0 or not ticks_per_seg (n_ctrl-3) / tick_hz, a limit <= 0, a mass matrix
 *             that is not positive definite, a derived coefficient beyond the q16 range,
 *             meas_q_max_rad beyond the angles this build's sin/cos is proven for (float:
 *             1000 rad; q16 and double: any); with SWING_PARAMS_SEC_STOP: stop.n_ctrl
 *             outside [SWING_PARAMS_MIN_CTRL, SWING_CTRL_MAX_CTRL], stop.ticks_per_seg
 *             outside [1, SWING_CTRL_MAX_SEG_TICKS], its duration not
 *             stop.ticks_per_seg (stop.n_ctrl - 3) / tick_hz, its last three points not
 *             equal per joint (not at rest), its start not the motion's end state (q, qd,
 *             qdd at t_f, per joint, within a tolerance from the storage's resolution:
 *             swing_ctrl.c, swing_ctrl_stop_continues), stop.model not positive definite, a stop point
 *             or a tick value under stop.model beyond the q16 range; without it: a stop
 *             field that is not zero
 *   ECHECKSUM p->checksum != swing_params_checksum(p)
 *   ENONFINITE a parameter is NaN or infinite (float/double builds) */
int swing_ctrl_init(swing_ctrl *ctl, const swing_params *p);

/* Back to the state right after init: clock at tick 0, faults cleared, diagnostics zeroed.
 * Returns OK, or EINVAL if ctl is NULL or not initialised. */
int swing_ctrl_reset(swing_ctrl *ctl);

/* One control tick at t = k / tick_hz (k = number of earlier steps), then k advances.
 *   tau = M(q)(qdd_d + K e) + C(q, qd) qd + B qd + G(q),  e = [q_d - q; qd_d - qd]
 * (report eq. 2.10, u = -K e; eq. A.6), clipped to +-tau_max_Nm.
 * Returns (also in cmd->status):
 *   OK         tracking, no clipping
 *   SATURATED  tracking, a torque was clipped (diag.sat_ticks counts these ticks)
 *   DONE       t >= t_f: following the planned stop, then holding (see below)
 *   EFAULT     latched: a measurement was NaN/inf or beyond meas_q_max_rad / meas_qd_max_rad_s
 *   ETRACKING  latched: |q_d - q| > err_max_rad on some joint
 *   EINVAL     NULL argument or ctl not initialised (cmd, if given, gets zero torque)
 *   EFAULT     also: the stale-sensor rule fired (diag.faults has SWING_CTRL_FAULT_STALE)
 * Errors take precedence over SATURATED, SATURATED over DONE; cmd->flags has every condition.
 * Stale sensor: per joint, the q reading bit-identical to the previous tick's while
 * |qd reading| >= V or |qd_d| >= V, V = meas_qd_max_rad_s / 64, on W consecutive ticks,
 * W = round(8 err_max_rad tick_hz / meas_qd_max_rad_s) clipped to [2, 65535]: in W ticks at V
 * the joint moves err_max / 8, so any sensor that resolves err_max / 8 must have changed.
 * Safe command while latched ("brake"): if this tick's q is sane, computed torque with
 * q_d = q, qd_d = 0, qdd_d = 0 (gravity compensation plus LQR velocity damping; qd taken as 0 if
 * it is not sane); if q is not sane, zero torque. Always clipped. Safe torque off (zero torque,
 * SWING_CTRL_FLAG_STO) instead, from the tick it applies until reset: after a stale fault (the
 * sensor is dead: braking on it is open loop), and brake_ticks (0.5 s) after an ETRACKING
 * latch (a tracking fault may be a frozen sensor the stale rule could not decide: brake for a
 * bounded time, then release, IEC 60204-1 stop category 1), counted by the brake's own counter
 * so it ends on time whatever the uptime (diag.ticks saturates). Only reset/init unlatch.
 * After t_f with SWING_PARAMS_SEC_STOP (format v2): the planned stop, a spline of its own
 * (p->stop, its points after the main ones in p->traj) that starts at the main spline's state
 * at t_f and ends at rest, evaluated like the main spline on the integer clock; from t_f on the
 * law (tracking and brake) uses stop.model, the model after the payload's release; after the
 * stop, hold its end. Without SWING_PARAMS_SEC_STOP the motion ends at rest (init refuses it
 * otherwise) and from t_f on the reference holds q(t_f): qd_d = qdd_d = 0 ("hold the final
 * posture": qdd_d steps from qdd(t_f) to 0). Whether the hold posture is reachable within
 * tau_max is the task's business: the command is clipped, the watchdog guards the rest
 * (docs/runtime.md has the throw task's figures). */
int swing_ctrl_step(swing_ctrl *ctl, const swing_meas *meas, swing_cmd *cmd);

/* Length of the planned motion in ticks: from tick 0 to the first tick of the final hold (the
 * spline to t_f, then the planned stop if there is one). The reference is constant from
 * this tick on. 0 when ctl is NULL or not initialised. */
uint32_t swing_ctrl_motion_ticks(const swing_ctrl *ctl);

/* The desired state at tick k (t = k / tick_hz) without stepping, for tests and SIL.
 * Any output may be NULL. Returns OK (k before t_f), DONE (k at/after t_f), EINVAL. */
int swing_ctrl_reference(const swing_ctrl *ctl, uint32_t k, swing_real q_rad[2],
                         swing_real qd_rad_s[2], swing_real qdd_rad_s2[2]);

#endif
