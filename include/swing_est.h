/* swing_est.h - the optional encoder estimator: raw encoder counts in, q and qd out for
 * swing_ctrl_step. A per-joint steady-state Kalman filter (gains designed offline,
 * src/swing_estdesign.c) that predicts with the acceleration the controller commanded on the
 * previous tick (the computed-torque error dynamics: qdd = qdd_d + K e, report eq. 2.10), so
 * the estimate does not lag in fast motion. Counter wrap, count glitches and a frozen encoder
 * are caught here. No malloc, no stdio, bounded time; double, float and q16 (swing_scalar.h).
 * Conventions as swing_ctrl.h: theta1 from the horizontal x axis, theta2 relative to link 1. */
#ifndef SWING_EST_H
#define SWING_EST_H

#include <stdint.h>
#include "swing_ctrl.h"
#include "swing_params.h"
#include "swing_scalar.h"
#include "swing_status.h"

/* The gains, counter and glitch bound come from the parameter set's estimator section
 * (swing_params.h: p->est, SWING_PARAMS_SEC_EST, written by the offline tool when the task has
 * encoder_counts). */

/* est->faults bits (latched until swing_est_start / swing_est_init) */
#define SWING_EST_FAULT_GLITCH 0x1u /* a count more than glitch_counts away from the
                                       prediction (at rest: a jump beyond glitch_counts) */
#define SWING_EST_FAULT_STALE 0x2u  /* a joint's count did not change for stale_ticks ticks after
                                       the estimate moved at >= V (the stale rule on counts) */
#define SWING_EST_FAULT_RANGE 0x4u  /* q16: the estimate left its proven range (|q| beyond
                                       meas_q_max_rad, |qd| beyond meas_qd_max_rad_s); float
                                       and double leave that reading to swing_ctrl_step's
                                       own checks (swing_est.c, the float est_joint) */

/* A constant factor of the tick (swing_est.c est_kmul). float/double: k is the factor (n, rnd
 * are 0). q16: k is a 16-bit mantissa m (in [2^15, 2^16) unless the factor is that small) and
 * x k = (floor(x m / 2^16) + rnd) >> n, rnd = 2^(n-1): two 16x16 products on a Cortex-M0+,
 * relative error <= 2^-16 of the factor. */
typedef struct swing_est_k {
    swing_real k;
    uint32_t n;
    uint32_t rnd;
} swing_est_k;

/* Derived at init (count units: counts, counts/tick, counts/tick^2). The tick's first (small
 * load offsets on a Cortex-M0+). Keys (swing_rmag) *_m; q16's range compares use the bound b
 * as (uint32_t)(x + b) > 2 b, *_m2 = 2 b (float/double: unused). */
typedef struct swing_est_const {
    uint32_t shift;           /* 32 - min(counter_bits, 16), and that - 16 (q16) */
    uint32_t shift_q;
    swing_rmag r_max_m;       /* glitch_counts (the innovation bound) */
    swing_rmag r_max_m2;
    swing_rmag w_max_m;       /* the largest |velocity| [counts/tick]: meas_qd_max */
    swing_rmag w_max_m2;
    swing_rmag d_max_m;       /* the largest |acceleration bias| [counts/tick^2] */
    swing_rmag d_max_m2;
    swing_rmag stale_v_m;     /* V = meas_qd_max / 64 in counts/tick (q16: V - 1, and */
    swing_rmag stale_v_m2;    /* 2 (V - 1): swing_est.c EST_GE_V) */
    uint32_t pos_max;         /* |count position| bound: 2 meas_q_max_rad in counts */
    uint32_t pos_max2;        /* 2 pos_max */
    uint32_t stale_ticks;     /* W of the stale rule (as swing_ctrl's) */
    uint32_t vel_shift;       /* w and s are kept times 2^this (q16: 0..bias_shift; else 0) */
    uint32_t bias_n;          /* bias_shift - vel_shift */
    uint32_t half_rnd;        /* q16 rounding terms: 2^vel_shift, 2^(bias_n - 1) (0 for 0) */
    uint32_t bias_rnd;
    swing_est_k kacc;         /* dt^2 / rad per count 2^vel_shift: rad/s^2 -> counts/tick^2 */
    swing_est_k krpc;         /* rad per count (an innovation product: of dq) */
    swing_est_k kqd;          /* rad per count * tick_hz 2^-vel_shift: w -> qd [rad/s] */
    uint32_t qd_ln;           /* q16: kqd's left shift (a factor >= 1; else 0) */
    uint32_t r_pre;           /* q16: the innovation products' pre-shift p and 2^(p-1) */
    uint32_t r_prnd;
    uint32_t rpc_hi;          /* q16: rad per count's high and low 16 bits (float: unused) */
    uint32_t rpc_lo;
    swing_real rpc;           /* rad per count (q16: Q0.32 in the int32, see swing_est.c) */
} swing_est_const;

/* Derived at init, the rest: the gains (reached through one pointer per tick) and what init
 * and the clip correction use. */
typedef struct swing_est_cold {
    swing_est_k kL[2][4];     /* per joint: 1 - L1, L2 2^vel_shift, L3 2^bias_shift,
                                 rad per count (1 - L1) (float/double: L1 - 1 in both) */
    swing_est_k kLh[2][4];    /* the hold's, the same */
    uint32_t glitch;          /* glitch_counts */
    swing_rmag acc_max_m;     /* swing_est_step clips accelerations beyond this */
    swing_rmag acc_max_m2;
    const swing_params *p;    /* the controller's set (kept: its model for swing_est_tick) */
    swing_real L[2][3];       /* gains: L1 as stored, L2, L3 as est_mulk factors (scaled) */
    swing_real Lh[2][3];      /* hold gains, the same */
    swing_real rpc_hz;        /* rad per count * tick_hz: counts/tick -> rad/s */
    swing_real acc_k;         /* dt^2 / rad per count 2^vel_shift (q16: Q0.32) */
    swing_real acc_max;       /* commanded accelerations are clipped to +-this [rad/s^2] */
    swing_rmag q_lim_m;       /* key of meas_q_max_rad (|q0| at start) */
    uint16_t bias_shift;      /* the bias state is kept times 2^this (q16: 1..12; else 0) */
} swing_est_cold;

/* One joint's part of the state. */
typedef struct swing_est_joint {
    uint32_t last;            /* last tick's raw counter reading */
    int32_t pos;              /* count position since start (unwrapped) */
    swing_real q0;            /* the angle at count position 0 [rad] */
    swing_real dq;            /* estimate - count position [counts] */
    swing_real w;             /* velocity estimate [counts/tick] times 2^vel_shift */
    swing_real d;             /* acceleration-bias estimate [counts/tick^2] times 2^bias_shift */
    swing_real qa;            /* q0 + rad_per_count pos: the angle of the count [rad] */
    swing_real qa_hi;         /* q16: qa kept exactly, q0 + floor(pos rpc / 2^16) and */
    uint32_t qa_lo;           /* pos rpc mod 2^16 (rpc in Q0.32; float: unused) */
    uint32_t still_n;         /* the stale rule: ticks the count has not changed (<= W), */
    swing_real still_w;       /* a w with |w| >= V since then, else the w of the change */
} swing_est_joint;

typedef struct swing_est_state {
    uint32_t magic;           /* initialised / started */
    uint32_t faults;          /* SWING_EST_FAULT_* (latched) */
    swing_est_joint j[2];
} swing_est_state;

typedef struct swing_est {
    swing_est_const c;        /* the tick's constants, then its state: small offsets */
    swing_est_state s;
    swing_est_cold g;
} swing_est;

/* Check p's estimator section p->est against p (tick rate and measurement limits come from the
 * same set) and derive everything the tick needs. p must have passed swing_ctrl_init (it is not
 * re-checked: its checksum covers the section). Returns OK, EINVAL (NULL), EFORMAT (p has no
 * estimator section: SWING_PARAMS_SEC_EST not in p->sections), ERANGE (a field outside its
 * documented range, or a value a tick can compute beyond the q16 range: swing_est.c has the
 * proof), ENONFINITE. */
int swing_est_init(swing_est *est, const swing_params *p);

/* Take the current raw counter readings as the angles q_rad (homing: the caller knows where
 * the arm is, e.g. the task's q0), at rest. Clears the faults. Returns OK or EINVAL. */
int swing_est_start(swing_est *est, const uint32_t counts[2], const swing_real q_rad[2]);

/* One tick, before swing_ctrl_step: the raw counter readings (only the low counter_bits bits
 * are used), the acceleration the controller commanded on the previous tick (qdd_d + K e, the
 * value swing_ctrl keeps; zero on the first tick; clipped to +-16384 rad/s^2, NaN taken as 0)
 * and the previous command's flags (DONE selects the hold gains: pass it only in the final
 * hold; with a planned stop, SWING_PARAMS_SEC_STOP, swing_ctrl's DONE starts at t_f, the
 * stop's first tick, and the stop needs the motion's gains; swing_est_tick does this from
 * ctl). Per joint, in counts (c =
 * reading - last reading taken mod 2^min(bits, 16) as a signed number, s = acc_k * qdd_cmd +
 * d, the bias d kept times 2^bias_shift):
 *   r  = c - (dq + w + s / 2)            innovation: new count vs the prediction
 *   dq = L1 r - r ,  w += s + L2 r ,  d += L3 r
 *   q  = q0 + rad_per_count (pos + dq) ,  qd = rad_per_count * tick_hz * w
 * (the a-posteriori state of a constant-acceleration model, offset from the count position).
 * Quiet hold (flags & DONE, the final hold): the gains L_hold (a slower filter, designed for
 * the small accelerations of a hold: the count toggling at rest moves the estimate, and so the
 * torque, less; docs/runtime.md has the figures).
 * Writes meas; on a latched fault meas gets q = qd = a reading swing_ctrl_step refuses
 * (EFAULT, zero torque: the position is no longer known). Returns OK, EFAULT (latched:
 * est->s.faults says why) or EINVAL (NULL, not initialised / started). */
int swing_est_step(swing_est *est, const uint32_t counts[2], const swing_real qdd_cmd_rad_s2[2],
                   uint32_t ctrl_flags, swing_meas *meas);

/* The usual tick, from the controller's state: the acceleration the model gives last tick's
 * applied command, a = ctl->s.qdd_cmd (v = qdd_d + K e, within swing_ctrl's range proof: not
 * clipped again) plus, when last->flags has SATURATED or SAFE (swing_ctrl_step sets one of them
 * on every clipped or zeroed command; last must be its unmodified output) and last->tau_Nm
 * differs from ctl->s.tau_law, M(q)^-1 (last->tau_Nm - ctl->s.tau_law) (M at the q2 estimate;
 * out of line), and last's flags (DONE only once ctl's clock is in the final hold,
 * ctl->s.cur.len == 0: not during a planned stop), then the tick of swing_est_step. ctl or
 * last NULL (the first tick): a = 0, flags 0. Same returns. */
int swing_est_tick(swing_est *est, const uint32_t counts[2], const swing_ctrl *ctl,
                   const swing_cmd *last, swing_meas *meas);

#endif
