/* swing_estdesign.h - offline design of the encoder estimator's gains (runtime swing_est.h):
 * a steady-state Kalman filter per joint on the constant-acceleration model in count units,
 * from the encoder (counts per turn, count noise), the tick rate and the acceleration the
 * controller's model cannot predict. Host, double precision. */
#ifndef SWING_ESTDESIGN_H
#define SWING_ESTDESIGN_H

#include <stdint.h>
#include "swing_header.h"
#include "swing_task.h"

typedef struct swing_estdesign_in {
    uint32_t counts_per_turn;   /* encoder counts per revolution, 32..2^20 */
    uint32_t counter_bits;      /* hardware counter width 8..32 */
    double noise_counts;        /* rms count noise on top of the quantisation (1/sqrt(12)) */
    uint32_t tick_hz;           /* control tick rate [Hz] */
    double meas_qd_max_rad_s;   /* the fastest reading the controller accepts (glitch bound) */
    double acc_white_rad_s2[2]; /* per joint: rms acceleration the model misses, white per tick */
    double acc_walk_rad_s2[2];  /* per joint: acceleration-bias random walk [rad/s^2 per sqrt(s)] */
    double hold_factor;         /* the hold gains: the same design with both accelerations
                                   times this (0 < f <= 1; a hold commands small accelerations) */
} swing_estdesign_in;

typedef struct swing_estdesign_out {
    uint32_t glitch_counts;     /* ceil(meas_qd_max / (rad per count tick_hz)) + 2, <= 4096 */
    double L[2][3];             /* gains on [position offset, velocity, bias] (swing_est.h) */
    double L_hold[2][3];        /* the hold's gains */
    double pole_abs[2];         /* largest |eigenvalue| of the error dynamics (I - L H) F */
    double pole_abs_hold[2];    /* the same with the hold gains */
    double sd_q_rad[2];         /* steady-state rms error of the q estimate (Kalman model) */
    double sd_qd_rad_s[2];      /* ... and of the qd estimate */
    int iterations;             /* Riccati iterations to convergence (largest joint) */
} swing_estdesign_out;

/* Steady-state Kalman gains (discrete Riccati recursion to convergence). Model per joint, in
 * counts: x = [q, w, d] (position, counts/tick, acceleration bias counts/tick^2),
 * x+ = F x + B a + G n, F = [1 1 1/2; 0 1 1; 0 0 1], B = G_a = [1/2 1 0]', the bias a random
 * walk; y = q + v, R = 1/12 + noise_counts^2. Returns OK, EINVAL (a value out of range) or
 * ENUMERIC (no convergence). */
int swing_estdesign(const swing_estdesign_in *in, swing_estdesign_out *out);

/* The stored form of a gain triple (swing_params_est.L: L2, L3 times 65536). */
void swing_estdesign_stored(const double L[3], double stored[3]);

/* The task's design input: encoder_counts, encoder_noise, encoder_bits and tick_hz from the
 * task, the acceleration the model cannot predict from the actuator authority
 * tau_sat_j / M_jj,max (see docs/runtime.md "Estimator"). Returns OK, or EINVAL when the task
 * has no encoder (encoder_counts = 0). */
int swing_estdesign_from_task(const swing_task *task, swing_estdesign_in *in);

/* The estimator section of the task's generated header (format v2, SWING_PARAMS_SEC_EST):
 * nothing when task->encoder_counts = 0 (returns OK, hin untouched); else the design of
 * swing_estdesign_from_task at hin's tick rate and sensor bound meas_qd_max_rad_s, stored by
 * swing_estdesign_stored, given to hin with swing_header_set_est. Returns OK, or the design's
 * EINVAL / ENUMERIC with msg (what was refused). */
int swing_estdesign_header(const swing_task *task, swing_header_input *hin, char *msg,
                           size_t msg_cap);

#endif
