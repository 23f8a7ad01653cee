/* swing_params.h - the parameter set that links offline and runtime: the only thing a
 * generated header defines. Conventions: theta1 from the horizontal x axis, theta2 relative to
 * link 1, gravity along -y; SI units (rad, rad/s, N m, kg m^2, s).
 *
 * Checksum: FNV-1a 32-bit over the fields in declaration order (checksum itself excluded),
 * each uint32_t field as 4 bytes little-endian, each swing_pval as its storage bits
 * little-endian (8 bytes for double, 4 for float, 4 for q16's int32_t), traj[] in index order.
 * The offline writer computes it for all three storages; SWING_PVAL_CHECKSUM picks one. */
#ifndef SWING_PARAMS_H
#define SWING_PARAMS_H

#include <stdint.h>
#include "swing_scalar.h"

#define SWING_PARAMS_FORMAT 0x53570001u   /* "SW", format version 1 */
#define SWING_PARAMS_MAX_CTRL 32          /* largest n_ctrl the runtime accepts */
#define SWING_PARAMS_MIN_CTRL 5

typedef struct swing_params {
    uint32_t format;          /* SWING_PARAMS_FORMAT */
    uint32_t n_ctrl;          /* control points per joint, n = m+1 */
    uint32_t tick_hz;         /* control tick rate [Hz] */
    uint32_t ticks_per_seg;   /* spline segment length h in ticks: h = ticks_per_seg / tick_hz;
                                 t_f = ticks_per_seg * (n_ctrl - 3) / tick_hz exactly */
    const swing_pval *traj;   /* 2 n_ctrl + 1 values: joint-1 points [rad], joint-2 points [rad],
                                 then t_f [s]; uniform cubic B-spline, report eq. 1.20 */
    swing_pval model[7];      /* alpha, beta, delta [kg m^2], g1, g2 [N m], b1, b2 [N m s/rad]:
                                 M = [a+2b c2, d+b c2; d+b c2, d], G = [g1 c1 + g2 c12; g2 c12]
                                 (report eq. A.6) */
    swing_pval K[2][4];       /* LQR gain, nu x nx, row-major, on e = [qd-q; qd_dot-q_dot]:
                                 tau = M(q)(qdd_d + K e) + C(q,qd)qd + G(q)  (eq. 1.8, u = -K e) */
    swing_pval tau_max_Nm[2]; /* actuator limit per joint: commands are clipped to +-tau_max */
    swing_pval err_max_rad;   /* tracking-error watchdog bound on |q_d - q| per joint */
    swing_pval meas_q_max_rad;    /* |q| beyond this is a sensor fault */
    swing_pval meas_qd_max_rad_s; /* |qd| beyond this is a sensor fault */
    uint32_t checksum;        /* see above */
} swing_params;

#endif
