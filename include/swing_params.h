/* swing_params.h - the parameter set that links offline and runtime: the only thing a
 * generated header defines. Conventions: theta1 from the horizontal x axis, theta2 relative to
 * link 1, gravity along -y; SI units (rad, rad/s, N m, kg m^2, s).
 *
 * Format v2 (docs/runtime.md, "Parameter format v2"): the report's 2(m+1)+1 numbers stay first
 * in traj[], unchanged;
 * everything new comes in sections after the v1 fields (sections, stop, est). An absent
 * section is all zero.
 *
 * Checksum: FNV-1a 32-bit over the fields in declaration order (checksum itself excluded),
 * each uint32_t field as 4 bytes little-endian, each swing_pval as its storage bits
 * little-endian (8 bytes for double, 4 for float, 4 for q16's int32_t), traj[] in index order
 * where the pointer is declared (2 n_ctrl + 1 values, then 2 stop.n_ctrl + 1 more when
 * stop.n_ctrl > 0). The offline writer computes it for all three storages;
 * SWING_PVAL_CHECKSUM picks one. */
#ifndef SWING_PARAMS_H
#define SWING_PARAMS_H

#include <stdint.h>
#include "swing_scalar.h"

#define SWING_PARAMS_FORMAT 0x53570002u   /* "SW", format version 2: sections */
#define SWING_PARAMS_MAX_CTRL 32          /* largest n_ctrl the runtime accepts */
#define SWING_PARAMS_MIN_CTRL 5
#define SWING_PARAMS_MAX_TRAJ (4 * SWING_PARAMS_MAX_CTRL + 2) /* longest traj[], stop included */
#define SWING_PARAMS_SEC_STOP 0x1u        /* planned stop after t_f + the model after t_f */
#define SWING_PARAMS_SEC_EST 0x2u         /* encoder velocity estimator (swing_est.h) */

/* The planned stop after t_f (SWING_PARAMS_SEC_STOP). Its control points follow the main
 * ones in traj[]: traj[2 n_ctrl + 1 + j]: joint-1 stop points (stop.n_ctrl), joint-2 stop
 * points, then the stop's duration [s]. The stop spline starts at the main spline's state at
 * t_f (q, qd, qdd continuous) and ends at rest (its last three points equal per joint); after
 * it the runtime holds its end. */
typedef struct swing_params_stop {
    uint32_t n_ctrl;        /* stop spline control points per joint (SWING_PARAMS_MIN_CTRL..
                               SWING_PARAMS_MAX_CTRL); 0 when the section is absent */
    uint32_t ticks_per_seg; /* its segment length in ticks; the stop lasts
                               ticks_per_seg (n_ctrl - 3) / tick_hz s */
    swing_pval model[7];    /* model after t_f (payload released, or the same as model[]):
                               alpha, beta, delta, g1, g2, b1, b2 as swing_params.model */
} swing_params_stop;

/* The encoder estimator (SWING_PARAMS_SEC_EST), fields as refined by swing_est.h. */
typedef struct swing_params_est {
    uint32_t counts_per_turn;   /* encoder counts per revolution (both joints), 16..2^24 */
    uint32_t counter_bits;      /* hardware counter width 8..32: readings wrap mod 2^bits */
    uint32_t glitch_counts;     /* a one-tick count jump, or a count that differs from the
                                   prediction, by more than this latches EFAULT; 1..4096 and
                                   < 2^(counter_bits - 2) */
    swing_pval L[2][3];         /* per joint: steady-state Kalman gains on the innovation [counts]
                                   for the position offset (L[j][0], 0 < L1 <= 1), the velocity
                                   [1/tick] and the acceleration bias [1/tick^2]; the last two
                                   stored times 65536 (in units of 2^-16: their q16 storage is
                                   then Q0.32), each 0..16383.99 (gain < 0.25) */
    swing_pval L_hold[2][3];    /* the same for the quiet hold, used after DONE */
} swing_params_est;

typedef struct swing_params {
    uint32_t format;          /* SWING_PARAMS_FORMAT */
    uint32_t n_ctrl;          /* control points per joint, n = m+1 */
    uint32_t tick_hz;         /* control tick rate [Hz] */
    uint32_t ticks_per_seg;   /* spline segment length h in ticks: h = ticks_per_seg / tick_hz;
                                 t_f = ticks_per_seg * (n_ctrl - 3) / tick_hz exactly */
    const swing_pval *traj;   /* 2 n_ctrl + 1 values: joint-1 points [rad], joint-2 points [rad],
                                 then t_f [s]; uniform cubic B-spline, report eq. 1.20; then the
                                 stop's 2 stop.n_ctrl + 1 values (SWING_PARAMS_SEC_STOP) */
    swing_pval model[7];      /* alpha, beta, delta [kg m^2], g1, g2 [N m], b1, b2 [N m s/rad]:
                                 M = [a+2b c2, d+b c2; d+b c2, d], G = [g1 c1 + g2 c12; g2 c12]
                                 (report eq. A.6); the model during the motion (to t_f) */
    swing_pval K[2][4];       /* LQR gain, nu x nx, row-major, on e = [qd-q; qd_dot-q_dot]:
                                 tau = M(q)(qdd_d + K e) + C(q,qd)qd + G(q)  (eq. 1.8, u = -K e) */
    swing_pval tau_max_Nm[2]; /* actuator limit per joint: commands are clipped to +-tau_max */
    swing_pval err_max_rad;   /* tracking-error watchdog bound on |q_d - q| per joint */
    swing_pval meas_q_max_rad;    /* |q| beyond this is a sensor fault */
    swing_pval meas_qd_max_rad_s; /* |qd| beyond this is a sensor fault */
    uint32_t sections;        /* SWING_PARAMS_SEC_* present; absent sections are all zero */
    swing_params_stop stop;
    swing_params_est est;
    uint32_t checksum;        /* over everything above (see above) */
} swing_params;

#endif
