/* swing_header.h - writes the generated C parameter header (one swing_params, swing_params.h)
 * that links the offline tool to the runtime: deterministic text, reals round-trip exact
 * ("%.17g"), checksums for double, float and Q16.16 storage, written atomically.
 * Format description: docs/taskfile.md, "Generated header". */
#ifndef SWING_HEADER_H
#define SWING_HEADER_H

#include <stddef.h>
#include <stdint.h>
#include "swing_params.h"
#include "swing_task.h"

#define SWING_HEADER_MAX_SUMMARY 2048  /* bytes of summary comment text */

/* The planned stop after t_f (format v2 section SWING_PARAMS_SEC_STOP, swing_params.h): its
 * control points, segment length and the model after t_f. Fill with swing_header_set_stop. */
typedef struct swing_header_stop {
    int n_ctrl;                 /* SWING_PARAMS_MIN_CTRL..MAX_CTRL */
    double ctrl[2][SWING_PARAMS_MAX_CTRL]; /* [joint][i] [rad]; the last three equal per joint */
    double tf_s;                /* = ticks_per_seg (n_ctrl - 3) / tick_hz (set_stop computes it) */
    uint32_t ticks_per_seg;     /* its segment length in ticks, 1..65535 */
    double model[7];            /* the model after t_f, as swing_header_input.model */
} swing_header_stop;

/* The encoder estimator (format v2 section SWING_PARAMS_SEC_EST): fields of swing_params_est. */
typedef struct swing_header_est {
    uint32_t counts_per_turn, counter_bits, glitch_counts;
    double L[2][3], L_hold[2][3];
} swing_header_est;

/* Everything a header holds, in double. Shapes and order as swing_params.h. */
typedef struct swing_header_input {
    char name[64];              /* C identifier stem: the header defines swing_gen_<name>;
                                   letters, digits and '_' (others are rejected) */
    char tool_version[32];      /* e.g. "swingopt 0.1" (banner only) */
    uint64_t input_hash;        /* FNV-1a 64 of the task-file bytes (swing_header_hash64) */
    int n_ctrl;                 /* control points per joint, SWING_PARAMS_MIN_CTRL..MAX_CTRL */
    double ctrl[2][SWING_PARAMS_MAX_CTRL]; /* ctrl[joint][i] [rad], first n_ctrl used */
    double tf_s;                /* must equal ticks_per_seg * (n_ctrl - 3) / tick_hz */
    uint32_t tick_hz;           /* control tick rate [Hz], >= 1 */
    uint32_t ticks_per_seg;     /* spline segment length in ticks, >= 1 */
    double model[7];            /* alpha, beta, delta [kg m^2], g1, g2 [N m], b1, b2 [N m s/rad] */
    double K[2][4];             /* LQR gain, nu x nx, row-major */
    double tau_max_Nm[2];       /* runtime actuator clip (task tau_sat) */
    double err_max_rad;         /* tracking-error watchdog (task watchdog) */
    double meas_q_max_rad;      /* sensor-fault bound on |q| */
    double meas_qd_max_rad_s;   /* sensor-fault bound on |qd| */
    char summary[SWING_HEADER_MAX_SUMMARY]; /* optional comment text, lines split at '\n'
                                   (J, baseline, solver...); "" for none */
    unsigned storages;          /* SWING_HEADER_STORAGE_* the header supports; 0 = all three.
                                   Fewer: the header #errors in the other builds, and values
                                   need fit only the storages given (issue 10) */
    /* format v2 sections (swing_params.h, docs/runtime.md). 0 (as swing_header_input_from_task
       leaves it): no stop, no estimator - the runtime behaves as with format v1 */
    unsigned sections;          /* SWING_PARAMS_SEC_*, set by the setters below */
    swing_header_stop stop;     /* valid with SWING_PARAMS_SEC_STOP */
    swing_header_est est;       /* valid with SWING_PARAMS_SEC_EST */
} swing_header_input;

#define SWING_HEADER_STORAGE_DOUBLE 0x1u
#define SWING_HEADER_STORAGE_FLOAT 0x2u
#define SWING_HEADER_STORAGE_Q16 0x4u

/* FNV-1a 64-bit over len bytes (offset basis 0xcbf29ce484222325, prime 0x100000001b3). */
uint64_t swing_header_hash64(const void *data, size_t len);

/* Fill the fields that come from the task: name (task->name), tick_hz, model constants
 * (swing_model_consts_get + b_Nms), tau_max_Nm = tau_sat, err_max_rad = watchdog,
 * meas_q_max_rad = meas_qd_max_rad_s = 100. Zeroes the rest; the caller sets ctrl, tf_s,
 * ticks_per_seg, K, input_hash, tool_version and summary. */
void swing_header_input_from_task(const swing_task *task, swing_header_input *in);

/* The model constants of a header (alpha, beta, delta, g1, g2, b1, b2; swing_params.h) of mdl:
 * what swing_header_input_from_task puts in model[], and what the stop's model after t_f is
 * made from (e.g. the arm without its released payload). */
void swing_header_model_consts(const swing_model *mdl, double model[7]);

/* Give the header a planned stop after t_f (SWING_PARAMS_SEC_STOP): n_ctrl control points per
 * joint ctrl[joint][i] [rad] starting at the main spline's state at t_f (q, qd, qdd
 * continuous; the caller's solve guarantees it) and ending at rest: the last three points of
 * each joint must be equal to 1e-9 (they are then stored as one value, the hold); its segment
 * length ticks_per_seg (the stop lasts ticks_per_seg (n_ctrl - 3) / tick_hz, computed here:
 * set tick_hz first); model_after[7] the model the runtime uses from t_f on. Returns OK, or
 * ERANGE / EINVAL with msg. The render and write functions then emit format v2 with the
 * stop's points after t_f in traj[] and the stop section in the struct. */
int swing_header_set_stop(swing_header_input *in, int n_ctrl,
                          const double ctrl[2][SWING_PARAMS_MAX_CTRL], uint32_t ticks_per_seg,
                          const double model_after[7], char *msg, size_t msg_cap);

/* Writer check (issue 12): the planned stop's first points continue the motion's end state.
 * The main spline's q, qd, qdd at t_f (its last three points, h = tf_s / (n_ctrl - 3)) against
 * the stop's at its start (its first three points, h = stop.tf_s / (stop.n_ctrl - 3)), in
 * double. dev_out[3] (may be NULL): |dq|, |dqd|, |dqdd| worst over the joints. Tolerance
 * SWING_HEADER_STOP_CONT_TOL relative to the points (1 + max |p| of the six), carried through
 * 1/h and 1/h^2: the solver eliminates the stop's first points exactly, so only rounding
 * (~1e-16) is left. Returns OK (also with no stop section), or EINVAL with msg naming the
 * quantity, the joint and both values. swingopt calls it before writing (exit 4 otherwise). */
#define SWING_HEADER_STOP_CONT_TOL 1e-9
int swing_header_stop_continuity(const swing_header_input *in, double dev_out[3], char *msg,
                                 size_t msg_cap);

/* Give the header the estimator section (SWING_PARAMS_SEC_EST): a copy of *est. */
void swing_header_set_est(swing_header_input *in, const swing_header_est *est);

/* The three checksums of swing_params.h: sums[0] double, sums[1] float, sums[2] q16 storage.
 * Returns OK, or ERANGE / ENONFINITE / EINVAL (msg filled) when a value cannot be stored. */
int swing_header_checksums(const swing_header_input *in, uint32_t sums[3], char *msg,
                           size_t msg_cap);

/* Render the header text into buf (cap bytes, NUL-terminated when it fits). *len_out gets the
 * length the text needs (excluding the NUL) even when cap is too small, so buf = NULL, cap = 0
 * measures. Returns OK, ENOMEM (buf too small), or EINVAL / ERANGE / ENONFINITE with msg
 * saying which value is wrong (e.g. a value outside the Q16.16 range +-32767.99998). */
int swing_header_render(const swing_header_input *in, char *buf, size_t cap, size_t *len_out,
                        char *msg, size_t msg_cap);

/* Write the header to path atomically: render, write a temp file in the same directory
 * (mkstemp), fflush + fsync, rename over path. On any failure the temp file is removed, path is
 * left as it was, and EIO (or the render error) is returned with msg saying what failed. */
int swing_header_write(const char *path, const swing_header_input *in, char *msg,
                       size_t msg_cap);

#endif
