/* swing_sweep.h - parameter studies (issue 13): --sweep KEY=A..B:N solves the task for N values
 * of any numeric task key (KEY[i] for one number of a multi-number key, e.g. qf[1]), each task
 * re-read from the file with that key's line replaced, so every value goes through the same
 * checks as a task file; the figures of each solve become one row of a table, a CSV and an SVG
 * figure of J, t_f and peak torque against the key. */
#ifndef SWING_SWEEP_H
#define SWING_SWEEP_H

#include <stddef.h>
#include "swing_task.h"

#define SWING_SWEEP_MAX 1000        /* values per sweep */

typedef struct swing_sweep_spec {
    char key[64];
    int index;                      /* 1-based number within the key; 0: all its numbers */
    double a, b;
    int n;                          /* values a + (b - a) k / (n - 1), k = 0..n-1 (n = 1: a) */
} swing_sweep_spec;

typedef struct swing_sweep_row {
    double value;                   /* the key's value */
    int status, ok, iters;
    int tf_at_bound;
    double J, f, tf_s, tf_free_s;
    double tau_peak_Nm, taud_peak_Nm_s, qd_peak_rad_s;   /* max over the two joints */
    double time_s;
} swing_sweep_row;

/* Parse "KEY=A..B:N" or "KEY[i]=A..B:N" (KEY a numeric task key, 1 <= N <= SWING_SWEEP_MAX).
 * Returns 0, or -1 with msg saying what was expected. */
int swing_sweep_parse(const char *arg, swing_sweep_spec *sp, char *msg, size_t msg_cap);

/* Value k of the sweep. */
double swing_sweep_value(const swing_sweep_spec *sp, int k);

/* Parse the task text (n bytes, read once by the caller: a FIFO or stdin cannot be re-read) with
 * the key set to value; fname for messages (err as swing_task_parse). */
int swing_sweep_parse_task(const char *text, size_t n, const char *fname,
                           const swing_sweep_spec *sp, double value, swing_task *task,
                           swing_task_error *err);

/* CSV (units in the column names) and SVG (J, t_f, peak |tau| against the key). Each returns
 * OK, EIO (msg filled, the file left as it was) or EINVAL. */
int swing_sweep_write_csv(const char *path, const swing_sweep_spec *sp,
                          const swing_sweep_row *rows, int n, char *msg, size_t msg_cap);
int swing_sweep_write_svg(const char *path, const char *task_name, const swing_sweep_spec *sp,
                          const swing_sweep_row *rows, int n, char *msg, size_t msg_cap);

/* JSON: {"tool", "task", "key", "values", "rows": [{value, J_N2m2s, objective, tf_s, tf_free_s,
 * tf_at_bound, tau_peak_Nm, taud_peak_Nm_s, qd_peak_rad_s, solve_time_s, iterations, status,
 * ok}]}; non-finite reals as null. */
int swing_sweep_write_json(const char *path, const char *tool, const char *task_name,
                           const swing_sweep_spec *sp, const swing_sweep_row *rows, int n,
                           char *msg, size_t msg_cap);

#endif
