/* swing_rtgate.h - the runtime's own init as a check of the offline tool's output: the parameter
 * set of a swing_header_input built in each storage (double, float, Q16.16) exactly as the
 * generated header defines it, then swing_ctrl_init of that build (issue 10). The three runtime
 * builds are linked into the tool under private names (Makefile: offline/rtgate/, one object per
 * storage with only its entry point global), so they coexist with the double runtime. */
#ifndef SWING_RTGATE_H
#define SWING_RTGATE_H

#include <stddef.h>
#include "swing_header.h"

enum swing_rtgate_storage { SWING_RTGATE_DOUBLE = 0, SWING_RTGATE_FLOAT = 1, SWING_RTGATE_Q16 = 2 };
#define SWING_RTGATE_ALL 0x7u  /* storage mask: bit (1 << storage) */

/* What the refusal is about (the field of swing_params, or the check init makes). */
typedef enum swing_rtgate_field {
    SWING_RTGATE_F_NONE = 0,
    SWING_RTGATE_F_STORE,     /* a value cannot be stored (q16 range, float overflow): idx */
    SWING_RTGATE_F_TICK_HZ,   /* tick_hz outside 1..SWING_CTRL_MAX_TICK_HZ */
    SWING_RTGATE_F_SEG_TICKS, /* ticks_per_seg outside 1..SWING_CTRL_MAX_SEG_TICKS */
    SWING_RTGATE_F_TF,        /* t_f not the clock's motion time in this storage */
    SWING_RTGATE_F_LIMIT,     /* a limit is <= 0 once stored: idx 0, 1 tau_max, 2 err_max,
                                 3 meas_q_max, 4 meas_qd_max */
    SWING_RTGATE_F_MASS,      /* the mass matrix is not positive definite in this storage, or
                                 alpha delta beyond the tick range */
    SWING_RTGATE_F_DERIVED,   /* a derived constant (1/h, 1/h^2, the stop's) overflows */
    SWING_RTGATE_F_TRAJ,      /* the reference (control points and their derivatives) is
                                 beyond the tick range: init accepts it with a flat reference */
    SWING_RTGATE_F_GAIN,      /* the tick-range proof fails because of K: accepted with K = 0 */
    SWING_RTGATE_F_RANGE,     /* the tick-range proof fails (model, limits, measurement bounds) */
    SWING_RTGATE_F_EST,       /* swing_est_init refuses the estimator section (SEC_EST) */
    SWING_RTGATE_F_BOUND,     /* float, double: a stored value beyond the init bound B
                                 (SWING_R_STORE_MAX: 2^20 float, 2^30 double): idx as STORE */
    SWING_RTGATE_F_OTHER
} swing_rtgate_field;

typedef struct swing_rtgate_why {
    int status;               /* swing_ctrl_init's return value */
    swing_rtgate_field field;
    int idx;                  /* STORE: index in the value list (swing_header.c order: ctrl[0][..],
                                 ctrl[1][..], tf, model[7], K[8], tau_max[2], err, meas_q,
                                 meas_qd); LIMIT: see above; -1 otherwise */
    char what[320];           /* one line naming the field and the runtime's limit */
} swing_rtgate_why;

/* Run swing_ctrl_init of storage s on in's parameter set (then swing_est_init when it has the
 * estimator section). Returns its status (OK or the init
 * error); why (may be NULL) says what was refused. */
int swing_rtgate_check(int storage, const swing_header_input *in, swing_rtgate_why *why);

/* One per storage (what swing_rtgate_check calls). */
int swing_rtgate_double(const swing_header_input *in, swing_rtgate_why *why);
int swing_rtgate_float(const swing_header_input *in, swing_rtgate_why *why);
int swing_rtgate_q16(const swing_header_input *in, swing_rtgate_why *why);

const char *swing_rtgate_name(int storage);

#endif
