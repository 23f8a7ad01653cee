/* swingopt_main.c - the offline tool: task file -> optimised trajectory -> parameter header, and
 * on request a JSON summary, CSV time series, SVG figures, or a sweep over n_ctrl.
 * Exit status: 0 ok, 1 usage, 2 task-file error, 3 I/O error, 4 solver did not converge or the
 * limits cannot be met (no header written unless --force), 5 internal error.
 * Order of a run (issue 10): read the task once (the bytes hashed are the bytes parsed), check it
 * against everything the runtime will check (swing_gate.c), check every output location, solve,
 * check the result (limits, swing_ctrl_init of each storage, the closed loop), write the
 * reports, and write the header last: any exit other than 0 (or 4 with --force) leaves it as it
 * was. */
#define _XOPEN_SOURCE 700 /* realpath */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "swing_ctrl.h"
#include "swing_gate.h"
#include "swing_header.h"
#include "swing_lqr.h"
#include "swing_opt.h"
#include "swing_relstop.h"
#include "swing_stop.h"
#include "swing_report.h"
#include "swing_report_csv.h"
#include "swing_report_json.h"
#include "swing_report_svg.h"
#include "swing_status.h"
#include "swing_sweep.h"
#include "swing_task.h"

#define SWINGOPT_VERSION "swingopt 0.1"
#define MAX_TRAJ_SAMPLES 200001   /* trajectory CSV: one row per tick, at most this many */
#define TASK_MAX_BYTES (1024L * 1024L) /* as swing_task.c */
#define DEFAULT_MAX_SAT_SHARE 0.02     /* --max-saturation: share of the motion's ticks */
#define MAX_OUTPUTS 12

enum { EXIT_OK = 0, EXIT_USAGE = 1, EXIT_TASK = 2, EXIT_IO = 3, EXIT_SOLVER = 4, EXIT_INTERNAL = 5 };

static FILE *info; /* progress and summaries: stdout, or stderr when the header goes to stdout */

static void usage(FILE *f)
{
    fprintf(f,
            "usage: swingopt TASK_FILE -o HEADER [options]\n"
            "       swingopt TASK_FILE --json FILE|--csv DIR|--svg DIR [options] (no header)\n"
            "       swingopt TASK_FILE --sweep N1..N2 [options]\n"
            "       swingopt TASK_FILE --sweep KEY=A..B:N [options]\n"
            "  TASK_FILE          a task file, a FIFO, or - for standard input (read once)\n"
            "  -o HEADER          generated parameter header to write (atomically, last); - writes\n"
            "                     it to standard output (no atomic replace there)\n"
            "  --storage S        double, float, q16 or all (default): the builds the header must\n"
            "                     be accepted by (checked with their swing_ctrl_init); others #error\n"
            "  --name NAME        task name (C identifier; default: the file name's stem, 'stdin')\n"
            "  --solver NAME      builtin (default) or ipopt (if built with Ipopt)\n"
            "  --starts N         multi-start count (default: task 'starts', 96)\n"
            "  --seed S           multi-start seed 0..4294967295 (default: task 'seed', 1)\n"
            "  --threads T        worker threads (default 2; the result does not depend on it)\n"
            "  --n-ctrl N         override the task's control points per joint\n"
            "  --time-limit SEC   stop starting new multi-starts after SEC s (task 'time_limit');\n"
            "                     the best point so far is checked like any other\n"
            "  --max-saturation F the closed-loop run may clip the torque on at most this share\n"
            "                     of the motion's ticks, and with a planned stop of the ticks\n"
            "                     after t_f (default %g)\n"
            "  --no-continuation  do not seed from the optima of smaller splines\n"
            "  --force            write the header even if a check failed (exit status stays 4)\n"
            "  --json FILE        JSON summary of the run (or of the sweep)\n"
            "  --csv DIR          CSV time series: DIR/<task>_traj.csv (optimised trajectory),\n"
            "                     DIR/<task>_sil.csv (closed loop: runtime + plant); sweep:\n"
            "                     DIR/<task>_sweep.csv. DIR is created if missing.\n"
            "  --svg DIR          SVG figures: DIR/<task>_traj.svg, _baseline.svg, _arm.svg,\n"
            "                     _sil.svg; sweep: DIR/<task>_sweep.svg\n"
            "  --sweep N1..N2     solve for every n_ctrl in N1..N2 (%d..%d), print one table;\n"
            "  --sweep KEY=A..B:N N values of any numeric task key (KEY[i]: one of its numbers,\n"
            "                     e.g. qf[1]), each warm-started from its neighbour: one table,\n"
            "                     DIR/<task>_sweep_<KEY>.csv and .svg (J, t_f, peak torque);\n"
            "                     writes no header (-o is not accepted)\n"
            "  -q                 quiet: print errors only (progress is shown only on a terminal)\n"
            "  --help, --version\n"
            "exit status: 0 ok, 1 usage, 2 task-file error, 3 I/O error,\n"
            "             4 solver failed / limits or checks not met (header not written),\n"
            "             5 internal error\n",
            DEFAULT_MAX_SAT_SHARE, SWING_PARAMS_MIN_CTRL, SWING_PARAMS_MAX_CTRL);
}

static int parse_long(const char *s, long lo, long hi, long *out)
{
    char *end;
    long v;
    errno = 0;
    v = strtol(s, &end, 10);
    if (errno || end == s || *end || v < lo || v > hi)
        return -1;
    *out = v;
    return 0;
}

static int parse_real(const char *s, double lo, double hi, double *out)
{
    char *end;
    double v;
    errno = 0;
    v = strtod(s, &end);
    if (errno || end == s || *end || !(v > lo) || !(v <= hi))
        return -1;
    *out = v;
    return 0;
}

/* "N1..N2" with lo <= N1 <= N2 <= hi. */
static int parse_range(const char *s, long lo, long hi, long *a, long *b)
{
    char buf[64];
    const char *dots = strstr(s, "..");
    size_t n;
    if (!dots)
        return -1;
    n = (size_t)(dots - s);
    if (n == 0 || n >= sizeof(buf))
        return -1;
    memcpy(buf, s, n);
    buf[n] = '\0';
    if (parse_long(buf, lo, hi, a) || parse_long(dots + 2, lo, hi, b) || *a > *b)
        return -1;
    return 0;
}

/* ---- input: read once --------------------------------------------------------------------- */

/* The whole task (a file, a FIFO or standard input), at most TASK_MAX_BYTES + 1 bytes read so
 * "too large" is seen. The same bytes are parsed and hashed. Returns 0, or EXIT_IO / EXIT_TASK
 * with the message printed. */
static int read_task(const char *path, const char *shown, char *buf, size_t *n_out)
{
    FILE *fp = strcmp(path, "-") ? fopen(path, "rb") : stdin;
    size_t n = 0;
    int read_err, saved;
    if (!fp) {
        fprintf(stderr, "%s: cannot open: %s\n", shown, strerror(errno));
        return EXIT_IO;
    }
    while (n < (size_t)TASK_MAX_BYTES + 1) {
        size_t got = fread(buf + n, 1, (size_t)TASK_MAX_BYTES + 1 - n, fp);
        if (got == 0)
            break;
        n += got;
    }
    read_err = ferror(fp);
    saved = errno;
    if (fp != stdin)
        fclose(fp);
    if (read_err) {
        fprintf(stderr, "%s: cannot read: %s\n", shown, strerror(saved));
        return EXIT_IO;
    }
    if (n > (size_t)TASK_MAX_BYTES) {
        fprintf(stderr, "%s: file is larger than %ld bytes (1 MiB): not a task file?\n", shown,
                TASK_MAX_BYTES);
        return EXIT_TASK;
    }
    *n_out = n;
    return 0;
}

static void print_task_error(const swing_task_error *e)
{
    if (e->line > 0)
        fprintf(stderr, "%s:%d: %s%s%s\n", e->file, e->line, e->key, e->key[0] ? ": " : "",
                e->msg);
    else
        fprintf(stderr, "%s: %s%s%s\n", e->file, e->key, e->key[0] ? ": " : "", e->msg);
}

/* ---- outputs: checked before the solve -------------------------------------------------- */

/* The output folder must exist and be a writable directory before we spend time solving. */
static int check_out_dir(const char *path, char *msg, size_t cap)
{
    char dir[4096];
    const char *slash = strrchr(path, '/');
    struct stat st;
    size_t n = slash ? (size_t)(slash - path) : 1;
    if (strlen(path) == 0 || (slash && slash[1] == '\0')) {
        snprintf(msg, cap, "%s: output must be a file name, not a folder", path);
        return -1;
    }
    if (n >= sizeof(dir))
        n = sizeof(dir) - 1;
    if (slash) {
        memcpy(dir, path, n);
        dir[n] = '\0';
        if (n == 0)
            strcpy(dir, "/");
    } else
        strcpy(dir, ".");
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode)) {
        snprintf(msg, cap, "%s: output folder '%s' does not exist or is not a folder", path, dir);
        return -1;
    }
    if (access(dir, W_OK) != 0) {
        snprintf(msg, cap, "%s: output folder '%s' is not writable", path, dir);
        return -1;
    }
    return 0;
}

/* An output file: a regular file (replaced atomically) or a new name in a writable folder; never
 * the task file itself. */
static int check_out_file(const char *opt, const char *path, const struct stat *task_st,
                          char *msg, size_t cap)
{
    struct stat st;
    if (lstat(path, &st) == 0) {
        if (!S_ISREG(st.st_mode)) {
            snprintf(msg, cap, "%s %s: exists and is not a regular file (%s): give a file name "
                     "to create or replace", opt, path,
                     S_ISDIR(st.st_mode) ? "a folder" : S_ISLNK(st.st_mode) ? "a symbolic link"
                     : S_ISFIFO(st.st_mode) ? "a FIFO" : "a device or socket");
            return -1;
        }
        if (task_st && st.st_dev == task_st->st_dev && st.st_ino == task_st->st_ino) {
            snprintf(msg, cap, "%s %s: is the task file itself: refusing to replace the input",
                     opt, path);
            return -1;
        }
    }
    if (check_out_dir(path, msg, cap) != 0) {
        char inner[1200];
        snprintf(inner, sizeof inner, "%.1100s", msg);
        snprintf(msg, cap, "%s %s", opt, inner);
        return -1;
    }
    return 0;
}

/* A path's identity for "two outputs are one file": the resolved folder plus the last name. */
static void out_identity(const char *path, char *buf, size_t cap)
{
    char dir[PATH_MAX], res[PATH_MAX];
    const char *slash = strrchr(path, '/');
    if (slash) {
        size_t n = (size_t)(slash - path);
        if (n >= sizeof dir)
            n = sizeof dir - 1;
        memcpy(dir, path, n);
        dir[n] = '\0';
        if (n == 0)
            strcpy(dir, "/");
    } else
        strcpy(dir, ".");
    if (!realpath(dir, res))
        snprintf(res, sizeof res, "%s", dir);
    snprintf(buf, cap, "%s/%s", res, slash ? slash + 1 : path);
}

/* --csv / --svg folder: created (one level) if missing, must be a writable folder. */
static int ensure_dir(const char *opt, const char *dir, char *msg, size_t cap)
{
    struct stat st;
    if (stat(dir, &st) != 0) {
        if (mkdir(dir, 0755) != 0) {
            snprintf(msg, cap, "%s %s: cannot create the folder: %s", opt, dir, strerror(errno));
            return -1;
        }
    } else if (!S_ISDIR(st.st_mode)) {
        snprintf(msg, cap, "%s %s: exists and is not a folder", opt, dir);
        return -1;
    }
    if (access(dir, W_OK) != 0) {
        snprintf(msg, cap, "%s %s: folder is not writable", opt, dir);
        return -1;
    }
    return 0;
}

static void out_path(char *buf, size_t cap, const char *dir, const char *task, const char *suffix)
{
    size_t n = strlen(dir);
    snprintf(buf, cap, "%s%s%s%s", dir, (n && dir[n - 1] == '/') ? "" : "/", task, suffix);
}

/* ---- progress with an estimate ------------------------------------------------------------ */

typedef struct progress_ctx {
    char prefix[64];
    int clear_at_end;
    double t0;
} progress_ctx;

static void progress_cb(void *ctx, int done, int total)
{
    const progress_ctx *pc = (const progress_ctx *)ctx;
    double el = swing_opt_now_s() - (pc ? pc->t0 : 0.0);
    if (pc && done >= 2 && done < total)
        fprintf(stderr, "\r%smulti-start %d/%d, about %.0f s to go   ", pc->prefix, done, total,
                el / done * (total - done));
    else
        fprintf(stderr, "\r%smulti-start %d/%d   ", pc ? pc->prefix : "  ", done, total);
    if (done == total && (!pc || pc->clear_at_end))
        fprintf(stderr, "\r%70s\r", "");
    fflush(stderr);
}

/* On a terminal, before a long solve: time two starts of this n (no continuation) and
 * extrapolate (cost of a start ~ n^2: continuation levels k = 5..n-1 with max(8, starts/4)
 * starts each, then the starts, the kicked re-solves and the regularised half). Rough: said so. */
static void print_estimate(const swing_task *task, const swing_opt_opts *opts, double limit)
{
    swing_opt_opts po = *opts;
    swing_opt_result pr;
    void *work;
    double t1, est, n = task->n_ctrl;
    int k;
    po.starts = 2;
    po.continuation = 0;
    po.progress = 0;
    po.deadline_s = 0.0;
    work = malloc(swing_opt_memsize(task, &po));
    if (!work || swing_opt_solve(task, &po, work, &pr) != SWING_STATUS_OK) {
        free(work);
        return;
    }
    free(work);
    t1 = pr.stats.t_start_median_s / (opts->threads > 1 ? 2.0 : 1.0); /* wall per start */
    est = t1 * (opts->starts * 1.5 + 32);
    if (opts->continuation)
        for (k = 5; k < task->n_ctrl; k++)
            est += t1 * (opts->starts / 4 > 8 ? opts->starts / 4 : 8) * (k * k) / (n * n);
    if (est > 5.0)
        fprintf(stderr, "swingopt: estimated solve time ~%.0f s (rough: %.3g s per start, %d "
                "starts at n_ctrl %d%s)%s\n", est, t1, opts->starts, task->n_ctrl,
                opts->continuation ? " plus the continuation levels" : "",
                limit > 0.0 ? "; --time-limit cuts it" : "; --time-limit SEC bounds it");
}

static const char *bound_str(int b)
{
    return b < 0 ? "ACTIVE lower bound tf_min" : (b > 0 ? "ACTIVE upper bound tf_max" : "interior");
}

/* Converged and within the limits the task asks for (hard torque, velocity). */
static int result_ok(const swing_task *task, const swing_opt_result *res)
{
    int ok = res->status == SWING_SQP_CONVERGED;
    if (task->tau_mode == SWING_TAU_HARD && res->verify.tau_margin_Nm < -1e-9)
        ok = 0;
    if (task->vel_mode != SWING_VEL_NONE && res->verify.qd_margin_rad_s < -1e-6)
        ok = 0;
    if (task->taud_max_Nm_s[0] > 0 && res->verify.taud_margin_Nm_s < -1e-9)
        ok = 0;
    return ok;
}

/* Solve; on a call failure print why and return the exit status, else 0. */
static int solve(const char *task_path, const swing_task *task, const swing_opt_opts *opts,
                 swing_opt_result *res)
{
    void *work = malloc(swing_opt_memsize(task, opts));
    int st;
    if (!work) {
        fprintf(stderr, "swingopt: out of memory\n");
        return EXIT_INTERNAL;
    }
    st = swing_opt_solve(task, opts, work, res);
    free(work);
    if (st != SWING_STATUS_OK) {
        /* the gate (swing_gate_task) has checked the tick grid: this is a bad option set */
        fprintf(stderr, "%s: the solver refused the task and options (%s)\n", task_path,
                swing_status_str(st));
        return st == SWING_STATUS_EINVAL ? EXIT_TASK : EXIT_INTERNAL;
    }
    return 0;
}

static const char *objective_str(const swing_task *task)
{
    static char buf[160];
    if (task->objective == SWING_OBJ_TIME)
        return "time (minimum t_f under the hard bounds; at the snapped t_f, least effort)";
    if (task->objective == SWING_OBJ_EFFORT_TIME) {
        snprintf(buf, sizeof(buf), "effort+time, J + %g t_f", task->time_weight);
        return buf;
    }
    if (task->tf_min_s == task->tf_max_s)
        return "effort at the fixed duration tf";
    return "effort";
}

static void print_summary(FILE *o, const swing_task *task, const swing_opt_result *res)
{
    fprintf(o, "swingopt: task %s, n_ctrl %d, solver %s: %s\n", task->name, res->n_ctrl,
            res->solver_name, swing_sqp_status_str(res->status));
    fprintf(o, "  J* = %.6g N^2 m^2 s at t_f = %.6g s (%u ticks/segment at %d Hz)\n", res->J,
            res->tf_s, res->ticks_per_seg, task->tick_hz);
    fprintf(o, "  objective: %s\n", objective_str(task));
    fprintf(o, "  free-t_f optimum %.6g s: %s (bounds %g..%g s)\n", res->tf_free_s,
            bound_str(res->tf_at_bound), task->tf_min_s, task->tf_max_s);
    fprintf(o, "  best start: %d iterations, KKT %.2g; solve time %.3f s (median start "
               "%.2f ms)\n", res->iters, res->kkt, res->time_s,
            1e3 * res->stats.t_start_median_s);
    fprintf(o, "  multi-start: %d starts, %d converged, %d within 1%% of best; %s median %.4g, "
               "worst %.4g\n", res->stats.starts, res->stats.n_converged,
            res->stats.n_within_1pct, task->objective == SWING_OBJ_EFFORT ? "J" : "objective",
            res->stats.J_median, res->stats.J_worst);
    if (res->stats.n_cut > 0)
        fprintf(o, "  CUT at the time limit: %d of %d random starts not run\n",
                res->stats.n_cut, res->stats.n_cut + res->stats.starts);
    if (res->stats.n_kicks > 0)
        fprintf(o, "  then %d kicked re-solves around the best minima and %d torque-regularised "
                   "starts: %s %.6g -> %.6g\n", res->stats.n_kicks, res->stats.n_regularised,
                task->objective == SWING_OBJ_EFFORT ? "J" : "objective", res->stats.J_before_kicks, res->stats.J_best);
    fprintf(o, "  limits (every tick + %d points/segment): torque margin %.3g N m (peaks %.3f, "
               "%.3f), velocity margin %.3g rad/s\n", SWING_OPT_VERIFY_PER_SEG,
            res->verify.tau_margin_Nm, res->verify.tau_peak_Nm[0], res->verify.tau_peak_Nm[1],
            res->verify.qd_margin_rad_s);
    fprintf(o, "  torque rate (both sides of every knot, every tick + %d points/segment): peaks "
               "%.4g, %.4g N m/s", SWING_OPT_VERIFY_PER_SEG, res->verify.taud_peak_Nm_s[0],
            res->verify.taud_peak_Nm_s[1]);
    if (task->taud_max_Nm_s[0] > 0)
        fprintf(o, ", margin %.3g N m/s (bound %g, %g)", res->verify.taud_margin_Nm_s,
                task->taud_max_Nm_s[0], task->taud_max_Nm_s[1]);
    fprintf(o, "\n");
    if (res->taud_shrink_Nm_s > 0)
        fprintf(o, "  torque-rate bound tightened internally by %.3g N m/s to hold between grid "
                   "points\n", res->taud_shrink_Nm_s);
    if (res->tau_shrink_Nm > 0)
        fprintf(o, "  torque bound tightened internally by %.3g N m to hold between grid "
                   "points\n", res->tau_shrink_Nm);
    fprintf(o, "  baseline (cubic polynomial): J = %.6g at t_f = %.6g s -> saving %.1f %%\n",
            res->baseline_J, res->baseline_tf_s, 100.0 * (1.0 - res->J / res->baseline_J));
}

/* Throw to a target: the release state, the flight and its landing error, by an independent
 * ballistic integration (1e-6 s steps) from the spline's state at t_f. */
static void fill_release(const swing_task *task, const swing_opt_result *res,
                         swing_report_release *rl)
{
    swing_stop_release_state(res, rl->z);
    rl->land_x_m = swing_throw_check(&task->model, rl->z, task->target_xy_m[1], 1e-6,
                                     &rl->flight_s, rl->tip);
    rl->speed_m_s = sqrt(rl->tip[2] * rl->tip[2] + rl->tip[3] * rl->tip[3]);
    rl->target_xy_m[0] = task->target_xy_m[0];
    rl->target_xy_m[1] = task->target_xy_m[1];
    rl->err_m = fabs(rl->land_x_m - task->target_xy_m[0]);
}

static void print_release(const swing_task *task, const swing_opt_result *res)
{
    double z[6], tip[4], tl, xl;
    swing_stop_release_state(res, z);
    xl = swing_throw_check(&task->model, z, task->target_xy_m[1], 1e-6, &tl, tip);
    fprintf(info, "  release at t_f: q = (%.5f, %.5f) rad, qd = (%.5f, %.5f) rad/s; "
            "tip at (%.4f, %.4f) m, "
           "%.4f m/s\n    flight %.4f s, lands at x = %.5f m on y = %g m: error %.3g mm "
           "(target x = %g m; ballistic integration)\n", z[0], z[1], z[2], z[3], tip[0], tip[1],
           sqrt(tip[2] * tip[2] + tip[3] * tip[3]), tl, xl, task->target_xy_m[1],
           1e3 * fabs(xl - task->target_xy_m[0]), task->target_xy_m[0]);
}

/* The planned stop after t_f (issue 12) for a task whose final state is not at rest. Prints its
 * summary; *ok_out = 1 when it is within the limits. Returns 0 or an exit status. */
static int plan_stop(const char *task_path, const swing_task *task, const swing_opt_opts *opts,
                     const swing_opt_result *res, swing_task *st, swing_opt_result *sres,
                     int *ok_out, int quiet)
{
    int rc, tried = 0;
    rc = swing_stop_plan(task, res, opts, st, sres, ok_out, &tried);
    if (rc == SWING_STATUS_ENOMEM) {
        fprintf(stderr, "swingopt: out of memory\n");
        return EXIT_INTERNAL;
    }
    if (rc != SWING_STATUS_OK && !tried) {
        fprintf(stderr, "%s: stop_tf_min/stop_tf_max: no whole tick per stop segment within the "
                        "stop's duration bounds: %s\n", task_path, swing_status_str(rc));
        return rc == SWING_STATUS_EINVAL ? EXIT_TASK : EXIT_INTERNAL;
    }
    if (!quiet || !*ok_out)
        fprintf(*ok_out ? info : stderr,
                "  planned stop (%s, n_ctrl %d, model %s): J = %.6g N^2 m^2 s over %.6g s "
                "(%u ticks/segment), at rest at (%.4f, %.4f) rad\n"
                "    stop limits (every tick + %d points/segment): torque margin %.3g N m "
                "(peaks %.3f, %.3f of %.3g, %.3g: stop_tau_share of the bound), velocity margin "
                "%.3g rad/s\n",
                swing_sqp_status_str(sres->status), sres->n_ctrl,
                task->release && task->payload_kg > 0 ? "without the payload" : "as the motion",
                sres->J, sres->tf_s, sres->ticks_per_seg, sres->P[0][sres->n_ctrl - 1],
                sres->P[1][sres->n_ctrl - 1], SWING_OPT_VERIFY_PER_SEG,
                sres->verify.tau_margin_Nm, sres->verify.tau_peak_Nm[0],
                sres->verify.tau_peak_Nm[1], st->tau_max_Nm[0], st->tau_max_Nm[1],
                sres->verify.qd_margin_rad_s);
    if (*ok_out && !quiet && task->stop_tau_share > 0.0 && task->stop_tau_share < 1.0
        && st->tau_max_Nm[0] >= fmin(task->tau_max_Nm[0], task->tau_sat_Nm[0])
        && st->tau_max_Nm[1] >= fmin(task->tau_max_Nm[1], task->tau_sat_Nm[1]))
        fprintf(info, "    note: no stop within stop_tau_share = %g of the torque bound: planned "
                "to the full bound (no headroom for the tracking corrections; the closed-loop "
                "check decides)\n", task->stop_tau_share);
    if (!*ok_out)
        fprintf(stderr, "swingopt: task %s: no planned stop within the limits (|tau| <= %g, %g "
                        "N m, duration %g..%g s%s)%s\n", task->name, st->tau_max_Nm[0],
                st->tau_max_Nm[1], st->tf_min_s, st->tf_max_s,
                task->stop_q_box ? ", end posture in stop_q_min..stop_q_max" : "",
                task->stop_optional ? "; stop_optional = yes: planning the stop without the limits" : "");
    return 0;
}

static void fill_header(swing_header_input *hin, const swing_opt_result *res,
                        const swing_opt_opts *opts, uint64_t hash, unsigned storages)
{
    char list[32];
    int j, k;
    for (j = 0; j < 2; j++)
        for (k = 0; k < SWING_PARAMS_MAX_CTRL; k++)
            hin->ctrl[j][k] = k < res->n_ctrl ? res->P[j][k] : 0.0;
    hin->n_ctrl = res->n_ctrl;
    hin->tf_s = res->tf_s;
    hin->ticks_per_seg = res->ticks_per_seg;
    hin->input_hash = hash;
    hin->storages = storages == SWING_RTGATE_ALL ? 0u : storages;
    snprintf(hin->tool_version, sizeof(hin->tool_version), "%s", SWINGOPT_VERSION);
    snprintf(hin->summary, sizeof(hin->summary),
             "effort J = %.10g N^2 m^2 s at t_f = %.10g s (solver %s, %d starts%s, seed %lu)\n"
             "free-t_f optimum %.10g s (%s); cubic baseline J = %.10g at t_f = %.10g s\n"
             "worst torque margin %.3g N m, worst velocity margin %.3g rad/s (every tick + %d/seg)\n"
             "accepted by swing_ctrl_init of: %s",
             res->J, res->tf_s, res->solver_name, res->stats.starts,
             res->stats.n_cut ? ", cut at the time limit" : "", opts->seed, res->tf_free_s,
             bound_str(res->tf_at_bound), res->baseline_J, res->baseline_tf_s,
             res->verify.tau_margin_Nm, res->verify.qd_margin_rad_s, SWING_OPT_VERIFY_PER_SEG,
             swing_gate_storage_list(storages, list, sizeof list));
}

/* The planned stop into the header (swing_stop_section -> swing_header_set_stop). 0 or -1
 * with the message printed. */
static int set_stop(swing_header_input *hin, const swing_task *stop_task,
                    const swing_opt_result *stop_res)
{
    static double pts[2 * SWING_PARAMS_MAX_CTRL + 1];
    double ctrl[2][SWING_PARAMS_MAX_CTRL], model[7];
    uint32_t n = 0, tps = 0;
    char msg[400];
    int j, i;
    if (swing_stop_section(stop_task, stop_res, &n, &tps, model, pts) != SWING_STATUS_OK) {
        fprintf(stderr, "swingopt: internal: the planned stop is not at rest at its end or not "
                "on the tick grid\n");
        return -1;
    }
    memset(ctrl, 0, sizeof ctrl);
    for (j = 0; j < 2; j++)
        for (i = 0; i < (int)n; i++)
            ctrl[j][i] = pts[(uint32_t)j * n + (uint32_t)i];
    if (swing_header_set_stop(hin, (int)n, (const double(*)[SWING_PARAMS_MAX_CTRL])ctrl, tps,
                              model, msg, sizeof msg) != SWING_STATUS_OK) {
        fprintf(stderr, "swingopt: the planned stop cannot go into the header: %s\n", msg);
        return -1;
    }
    if (swing_header_stop_continuity(hin, 0, msg, sizeof msg) != SWING_STATUS_OK) {
        fprintf(stderr, "swingopt: %s\n", msg);
        return -1;
    }
    {
        size_t len = strlen(hin->summary);
        snprintf(hin->summary + len, sizeof hin->summary - len,
                 "\nplanned stop after t_f: J = %.10g N^2 m^2 s over %.10g s, n_ctrl %u, torque "
                 "peaks %.4g %.4g N m (planned to %.4g %.4g)", stop_res->J, stop_res->tf_s,
                 (unsigned)n, stop_res->verify.tau_peak_Nm[0], stop_res->verify.tau_peak_Nm[1],
                 stop_task->tau_max_Nm[0], stop_task->tau_max_Nm[1]);
    }
    return 0;
}

/* One written report file: note it, or report the failure. Returns 0 or EXIT_IO. */
static int wrote(int st, const char *path, const char *msg, int quiet)
{
    if (st != SWING_STATUS_OK) {
        fprintf(stderr, "swingopt: %s\n", msg[0] ? msg : path);
        return EXIT_IO;
    }
    if (!quiet)
        fprintf(info, "  wrote %s\n", path);
    return 0;
}

typedef struct cli {
    const char *task_path, *header_path, *json_path, *csv_dir, *svg_dir, *name;
    const char *shown;        /* task path in messages ("<stdin>" for -) */
    int quiet, force, header_stdout;
    unsigned storages;
    double max_sat_share;
} cli;

/* The closed loop of one parameter set (double runtime + plant): run once, judged, reported. */
typedef struct loop_run {
    swing_report_sil_pt *pts;
    swing_report_sil_sum sum;
    int n, have;
    int st;                   /* swing_report_sil_len / swing_report_sil status */
} loop_run;

static int run_loop(const swing_header_input *hin, const swing_task *task, loop_run *lr)
{
    memset(lr, 0, sizeof *lr);
    lr->st = swing_report_sil_len(hin, &lr->n);
    if (lr->st != SWING_STATUS_OK)
        return 0;
    lr->pts = malloc((size_t)lr->n * sizeof(*lr->pts));
    if (!lr->pts)
        return -1;
    lr->st = swing_report_sil(hin, task, lr->n, lr->pts, &lr->sum);
    lr->have = lr->st == SWING_STATUS_OK;
    return 0;
}

/* Does the header carry a planned stop after t_f (format v2, SWING_PARAMS_SEC_STOP)? Then the
 * closed loop after t_f is judged like the motion; without one (a rest-to-rest task: the
 * runtime holds the final posture, or stop_optional without a stop) faults after t_f are
 * reported but not judged (README, "Failures"). */
static int header_has_stop(const swing_header_input *hin)
{
    return (hin->sections & SWING_PARAMS_SEC_STOP) != 0;
}

/* The tool's own closed-loop run as a check: no fault during the motion (or after it, when the
 * header plans the stop), saturation on at most max_share of the motion's ticks (and, with a
 * stop, of the ticks after t_f: the stop and the hold; then also DONE and at rest at the end,
 * 1 s after the stop). Returns 0 if it passes, else -1 with why filled; note gets what
 * is reported but not judged. */
static int judge_loop(const loop_run *lr, const swing_header_input *hin, double max_share,
                      char *why, size_t cap, char *note, size_t ncap)
{
    const swing_report_sil_sum *s = &lr->sum;
    const double dt = 1.0 / hin->tick_hz;
    int k, sat = 0, sat_stop = 0, motion = s->tf_ticks > 0 ? s->tf_ticks : 1;
    const int stop = header_has_stop(hin);
    const int stop_ticks = stop ? (int)(hin->stop.ticks_per_seg
                                        * (uint32_t)(hin->stop.n_ctrl - 3)) : 0;
    note[0] = '\0';
    for (k = 0; k < s->tf_ticks && k < lr->n; k++)
        if (lr->pts[k].status == SWING_STATUS_SATURATED)
            sat++;
    for (k = s->tf_ticks; stop && k < lr->n; k++)   /* the stop and the hold at its end */
        if (lr->pts[k].status == SWING_STATUS_SATURATED)
            sat_stop++;
    if (s->fault_tick >= 0 && s->fault_tick <= s->tf_ticks) {
        snprintf(why, cap, "the tool's closed-loop run (double runtime + plant) latched '%s' at "
                 "t = %.4g s, during the motion (t_f = %.4g s): peak tracking error %.3g rad, "
                 "torque clipped on %d of %d motion ticks", swing_status_str(
                     lr->pts[s->fault_tick].status), s->fault_tick * dt, s->tf_ticks * dt,
                 s->err_peak_tf_rad, sat, s->tf_ticks);
        return -1;
    }
    if ((double)sat > max_share * motion) {
        snprintf(why, cap, "the tool's closed-loop run clipped the torque (tau_sat) on %d of %d "
                 "motion ticks (%.1f %%; --max-saturation %g allows %.1f %%)", sat, s->tf_ticks,
                 100.0 * sat / motion, max_share, 100.0 * max_share);
        return -1;
    }
    if (s->fault_tick > s->tf_ticks) {
        if (stop) {
            snprintf(why, cap, "the tool's closed-loop run latched '%s' at t = %.4g s, after "
                     "t_f = %.4g s (the planned stop lasts %.4g s)", swing_status_str(
                         lr->pts[s->fault_tick].status), s->fault_tick * dt, s->tf_ticks * dt,
                     stop_ticks * dt);
            return -1;
        }
        snprintf(note, ncap, "note: the closed-loop run latched '%s' at t = %.4g s, after t_f = "
                 "%.4g s; the header has no planned stop (rest-to-rest: the runtime holds q(t_f)); "
                 "a fault there is not judged (README, \"Failures\")",
                 swing_status_str(lr->pts[s->fault_tick].status), s->fault_tick * dt,
                 s->tf_ticks * dt);
    }
    if (stop) {
        const int after = lr->n - s->tf_ticks > 0 ? lr->n - s->tf_ticks : 1;
        if ((double)sat_stop > max_share * after) {
            snprintf(why, cap, "the tool's closed-loop run clipped the torque (tau_sat) on %d of "
                     "%d ticks after t_f (the planned stop, %d ticks, and the hold at its end; "
                     "%.1f %%; --max-saturation %g allows %.1f %%; a lower stop_tau_share leaves "
                     "more headroom)", sat_stop, after, stop_ticks, 100.0 * sat_stop / after,
                     max_share, 100.0 * max_share);
            return -1;
        }
        if (s->final_status != SWING_STATUS_DONE
            || !(fabs(s->final_qd_rad_s[0]) < SWING_REPORT_REST_QD
                 && fabs(s->final_qd_rad_s[1]) < SWING_REPORT_REST_QD)) {
            snprintf(why, cap, "the tool's closed-loop run is not at rest %.3g s after the "
                     "planned stop: status %s, |qd| = %.3g, %.3g rad/s (at rest: below %g)",
                     s->rest_after_s, swing_status_str(s->final_status),
                     fabs(s->final_qd_rad_s[0]), fabs(s->final_qd_rad_s[1]),
                     SWING_REPORT_REST_QD);
            return -1;
        }
    }
    return 0;
}

/* JSON, CSV and SVG of one run. Returns 0 or EXIT_IO / EXIT_INTERNAL. */
static int write_reports(const cli *c, const swing_task *task, const swing_opt_opts *opts,
                         const swing_opt_result *res, const loop_run *lr, int ok, uint64_t hash,
                         const swing_task *stop_task, const swing_opt_result *stop, int stop_ok)
{
    swing_report_release rel;
    swing_report_traj_pt *traj = 0;
    swing_report_run run;
    char path[4200], msg[600];
    int nt, rc = 0, nst = 0;

    nt = (int)floor(res->tf_s * task->tick_hz + 0.5) + 1;
    if (nt < 2)
        nt = 2;
    if (nt > MAX_TRAJ_SAMPLES)
        nt = MAX_TRAJ_SAMPLES;
    if (stop) {
        nst = (int)floor(stop->tf_s * task->tick_hz + 0.5) + 1;
        nst = nst < 2 ? 2 : (nst > MAX_TRAJ_SAMPLES ? MAX_TRAJ_SAMPLES : nst);
    }
    traj = malloc((size_t)(nt + nst) * sizeof(*traj));
    if (!traj) {
        fprintf(stderr, "swingopt: out of memory\n");
        return EXIT_INTERNAL;
    }
    (void)swing_report_traj(task, res, nt, traj);
    if (stop && nt + nst <= MAX_TRAJ_SAMPLES + MAX_TRAJ_SAMPLES) {
        /* the planned stop after t_f, for the trajectory figure and CSV */
        int k;
        (void)swing_report_traj(stop_task, stop, nst, traj + nt);
        for (k = nt; k < nt + nst; k++)
            traj[k].t_s += res->tf_s;
    }

    msg[0] = '\0';
    if (c->json_path) {
        memset(&run, 0, sizeof(run));
        run.tool_version = SWINGOPT_VERSION;
        run.task_path = c->shown;
        run.input_hash = hash;
        run.task = task;
        run.opts = opts;
        run.res = res;
        run.ok = ok;
        run.sil = lr->have ? &lr->sum : 0;
        run.stop = stop;
        run.stop_task = stop_task;
        run.stop_ok = stop_ok;
        if (task->target_set) {
            fill_release(task, res, &rel);
            run.release = &rel;
        }
        rc |= wrote(swing_report_write_json(c->json_path, &run, msg, sizeof(msg)), c->json_path,
                    msg, c->quiet);
    }
    if (c->csv_dir) {
        out_path(path, sizeof(path), c->csv_dir, task->name, "_traj.csv");
        rc |= wrote(swing_report_write_traj_csv(path, traj, nt + nst, msg, sizeof(msg)), path,
                    msg, c->quiet);
        if (lr->have) {
            out_path(path, sizeof(path), c->csv_dir, task->name, "_sil.csv");
            rc |= wrote(swing_report_write_sil_csv(path, lr->pts, lr->n, msg, sizeof(msg)), path,
                        msg, c->quiet);
        }
    }
    if (c->svg_dir) {
        out_path(path, sizeof(path), c->svg_dir, task->name, "_traj.svg");
        rc |= wrote(swing_report_svg_traj_stop(path, task, traj, nt + nst, stop ? res->tf_s : -1.0,
                                               msg, sizeof(msg)), path, msg, c->quiet);
        out_path(path, sizeof(path), c->svg_dir, task->name, "_baseline.svg");
        rc |= wrote(swing_report_svg_baseline(path, task, res, msg, sizeof(msg)), path, msg,
                    c->quiet);
        out_path(path, sizeof(path), c->svg_dir, task->name, "_arm.svg");
        rc |= wrote(swing_report_svg_arm(path, task, traj, nt, msg, sizeof(msg)), path, msg,
                    c->quiet);
        if (lr->have) {
            out_path(path, sizeof(path), c->svg_dir, task->name, "_sil.svg");
            rc |= wrote(swing_report_svg_sil(path, task, lr->pts, lr->n, res->tf_s, msg,
                                             sizeof(msg)), path, msg, c->quiet);
        }
    }
    free(traj);
    return rc ? EXIT_IO : 0;
}

/* Every output location, before the solve: folders exist and are writable, files are regular
 * files or new names, none is the task file, no two are the same file. */
static int check_outputs(const cli *c, const char *name, int sweep, const struct stat *task_st)
{
    const char *paths[MAX_OUTPUTS], *opts[MAX_OUTPUTS];
    static char bufs[MAX_OUTPUTS][4200];
    char msg[4600], id_a[PATH_MAX + 256], id_b[PATH_MAX + 256];
    int n = 0, i, j;
    static const char *const csv_one[] = {"_traj.csv", "_sil.csv"};
    static const char *const svg_one[] = {"_traj.svg", "_baseline.svg", "_arm.svg", "_sil.svg"};
    static const char *const csv_sweep[] = {"_sweep.csv"};
    static const char *const svg_sweep[] = {"_sweep.svg"};

    if ((c->csv_dir && ensure_dir("--csv", c->csv_dir, msg, sizeof(msg)) != 0)
        || (c->svg_dir && ensure_dir("--svg", c->svg_dir, msg, sizeof(msg)) != 0)) {
        fprintf(stderr, "swingopt: %s\n", msg);
        return EXIT_IO;
    }
    if (c->header_path && !c->header_stdout) {
        opts[n] = "-o";
        paths[n++] = c->header_path;
    }
    if (c->json_path) {
        opts[n] = "--json";
        paths[n++] = c->json_path;
    }
    for (i = 0; c->csv_dir && i < (sweep ? 1 : 2); i++) {
        out_path(bufs[n], sizeof bufs[n], c->csv_dir, name, sweep ? csv_sweep[i] : csv_one[i]);
        opts[n] = "--csv";
        paths[n] = bufs[n];
        n++;
    }
    for (i = 0; c->svg_dir && i < (sweep ? 1 : 4); i++) {
        out_path(bufs[n], sizeof bufs[n], c->svg_dir, name, sweep ? svg_sweep[i] : svg_one[i]);
        opts[n] = "--svg";
        paths[n] = bufs[n];
        n++;
    }
    for (i = 0; i < n; i++) {
        if (check_out_file(opts[i], paths[i], task_st, msg, sizeof msg) != 0) {
            fprintf(stderr, "swingopt: %s\n", msg);
            return EXIT_IO;
        }
        if (strcmp(c->task_path, "-")) {
            out_identity(paths[i], id_a, sizeof id_a);
            out_identity(c->task_path, id_b, sizeof id_b);
            if (!strcmp(id_a, id_b)) {
                fprintf(stderr, "swingopt: %s %s: is the task file itself: refusing to replace "
                        "the input\n", opts[i], paths[i]);
                return EXIT_IO;
            }
        }
        for (j = 0; j < i; j++) {
            out_identity(paths[i], id_a, sizeof id_a);
            out_identity(paths[j], id_b, sizeof id_b);
            if (!strcmp(id_a, id_b)) {
                fprintf(stderr, "swingopt: %s %s and %s %s are the same file: give each output "
                        "its own name\n", opts[j], paths[j], opts[i], paths[i]);
                return EXIT_USAGE;
            }
        }
    }
    return 0;
}

static int run_sweep(const cli *c, const swing_task *task0, const swing_opt_opts *opts0, long n1,
                     long n2, double deadline)
{
    swing_report_sweep_row rows[SWING_PARAMS_MAX_CTRL + 1];
    progress_ctx pc;
    swing_opt_opts opts = *opts0;
    swing_opt_result res;
    swing_task task;
    char path[4200], msg[600];
    double baseline_J = (double)NAN;
    int nrows = 0, all_ok = 1, rc = 0, tty = !c->quiet && isatty(2), cut = 0;
    long n;

    memset(rows, 0, sizeof(rows));
    /* the gate for every n first: a task-file error before any time is spent */
    for (n = n1; n <= n2; n++) {
        swing_header_input hin;
        swing_task_error terr;
        char note[300];
        task = *task0;
        task.n_ctrl = (int)n;
        memset(&terr, 0, sizeof terr);
        snprintf(terr.file, sizeof terr.file, "%s", c->shown);
        if (swing_gate_task(&task, c->storages, &hin, &terr, note, sizeof note) != 0) {
            fprintf(stderr, "%s: with n_ctrl %ld of the sweep:\n", c->shown, n);
            print_task_error(&terr);
            return EXIT_TASK;
        }
    }
    if (!c->quiet)
        fprintf(info, "swingopt: task %s, sweep n_ctrl %ld..%ld, solver %s, %d starts, seed %lu\n"
               "  %4s  %14s  %9s  %-10s  %9s  %5s  %s\n", task0->name, n1, n2,
               opts.solver == SWING_OPT_IPOPT ? "ipopt" : "builtin", opts.starts, opts.seed,
               "n", "J* [N^2m^2s]", "t_f [s]", "t_f bound", "solve [s]", "iters", "status");
    fflush(info);
    for (n = n1; n <= n2; n++) {
        swing_report_sweep_row *r = &rows[nrows];
        swing_header_input hin;
        swing_task_error terr;
        char note[300];
        int st;
        if (deadline > 0.0 && swing_opt_now_s() >= deadline) {
            cut = 1;
            break;
        }
        task = *task0;
        task.n_ctrl = (int)n;
        memset(&terr, 0, sizeof terr);
        snprintf(terr.file, sizeof terr.file, "%s", c->shown);
        if (swing_gate_task(&task, c->storages, &hin, &terr, note, sizeof note) != 0) {
            print_task_error(&terr);
            return EXIT_TASK;
        }
        if (tty) {
            snprintf(pc.prefix, sizeof(pc.prefix), "  sweep n_ctrl %d (%d of %d): ", (int)n,
                     (int)(n - n1 + 1), (int)(n2 - n1 + 1)); /* n1, n2 are in 5..32 */
            pc.clear_at_end = 1;
            pc.t0 = swing_opt_now_s();
            opts.progress = progress_cb;
            opts.progress_ctx = &pc;
        } else {
            opts.progress = 0;
        }
        st = solve(c->shown, &task, &opts, &res);
        if (st)
            return st;
        r->n_ctrl = res.n_ctrl;
        r->status = res.status;
        r->ok = result_ok(&task, &res);
        r->iters = res.iters;
        r->n_converged = res.stats.n_converged;
        r->starts = res.stats.starts;
        r->tf_at_bound = res.tf_at_bound;
        r->J = res.J;
        r->tf_s = res.tf_s;
        r->tf_free_s = res.tf_free_s;
        r->time_s = res.time_s;
        r->kkt = res.kkt;
        r->tau_margin_Nm = res.verify.tau_margin_Nm;
        r->qd_margin_rad_s = res.verify.qd_margin_rad_s;
        baseline_J = res.baseline_J;
        if (res.stats.n_cut)
            cut = 1;
        if (!r->ok)
            all_ok = 0;
        if (!c->quiet) {
            fprintf(info, "  %4d  %14.6g  %9.5g  %-10s  %9.3f  %5d  %s%s%s\n", r->n_ctrl, r->J,
                    r->tf_s, r->tf_at_bound < 0 ? "tf_min" : (r->tf_at_bound > 0 ? "tf_max"
                                                                                 : "interior"),
                    r->time_s, r->iters, swing_sqp_status_str(r->status),
                    r->ok ? "" : " (limits not met)",
                    res.stats.n_cut ? " (cut at the time limit)" : "");
            fflush(info);
        }
        nrows++;
    }
    if (cut)
        fprintf(stderr, "swingopt: the sweep was cut at the time limit: %d of %ld rows%s\n",
                nrows, n2 - n1 + 1, nrows < n2 - n1 + 1 ? " (the rest not solved)" : "");
    if (!c->quiet)
        fprintf(info, "  baseline (cubic polynomial): J = %.6g\n", baseline_J);
    msg[0] = '\0';
    if (c->json_path)
        rc |= wrote(swing_report_write_sweep_json(c->json_path, SWINGOPT_VERSION, task0, &opts,
                                                  rows, nrows, msg, sizeof(msg)),
                    c->json_path, msg, c->quiet);
    if (c->csv_dir) {
        out_path(path, sizeof(path), c->csv_dir, task0->name, "_sweep.csv");
        rc |= wrote(swing_report_write_sweep_csv(path, rows, nrows, msg, sizeof(msg)), path, msg,
                    c->quiet);
    }
    if (c->svg_dir && nrows > 0) {
        out_path(path, sizeof(path), c->svg_dir, task0->name, "_sweep.svg");
        rc |= wrote(swing_report_svg_sweep(path, task0, rows, nrows, baseline_J, msg,
                                           sizeof(msg)), path, msg, c->quiet);
    }
    if (rc)
        return EXIT_IO;
    return all_ok && !cut ? EXIT_OK : EXIT_SOLVER;
}

/* Write the header: atomically to a file, or to standard output (-o -). Returns 0 or EXIT_IO. */
static int write_header(const cli *c, const swing_header_input *hin)
{
    char msg[600];
    if (c->header_stdout) {
        size_t len = 0;
        char *buf;
        int st = swing_header_render(hin, 0, 0, &len, msg, sizeof msg);
        if (st != SWING_STATUS_OK && st != SWING_STATUS_ENOMEM) {
            fprintf(stderr, "swingopt: -o -: %s\n", msg);
            return EXIT_SOLVER;
        }
        buf = malloc(len + 1);
        if (!buf) {
            fprintf(stderr, "swingopt: out of memory\n");
            return EXIT_INTERNAL;
        }
        st = swing_header_render(hin, buf, len + 1, &len, msg, sizeof msg);
        if (st == SWING_STATUS_OK && (fwrite(buf, 1, len, stdout) != len || fflush(stdout))) {
            snprintf(msg, sizeof msg, "-o -: cannot write to standard output: %s",
                     strerror(errno));
            st = SWING_STATUS_EIO;
        }
        free(buf);
        if (st != SWING_STATUS_OK) {
            fprintf(stderr, "swingopt: %s\n", msg);
            return EXIT_IO;
        }
        return 0;
    }
    if (swing_header_write(c->header_path, hin, msg, sizeof(msg)) != SWING_STATUS_OK) {
        fprintf(stderr, "swingopt: %s\n", msg);
        return EXIT_IO;
    }
    if (!c->quiet)
        fprintf(info, "  wrote %s\n", c->header_path);
    return 0;
}

/* --sweep KEY=A..B:N (issue 13): the task re-read for each value, solved warm from its
 * neighbour; one table, a CSV and an SVG figure. */
static int run_key_sweep(const cli *c, const swing_sweep_spec *sp, const char *text,
                         size_t text_len, const swing_opt_opts *opts0, int starts_cli,
                         int seed_cli, int n_ctrl)
{
    static swing_sweep_row rows[SWING_SWEEP_MAX];
    static swing_opt_result res[2];
    progress_ctx pc;
    swing_task task;
    swing_task_error terr;
    char path[4200], msg[600], kl[80], name[64] = "";
    int k, all_ok = 1, rc = 0, tty = !c->quiet && isatty(2);
    if (sp->index > 0)
        snprintf(kl, sizeof(kl), "%s[%d]", sp->key, sp->index);
    else
        snprintf(kl, sizeof(kl), "%s", sp->key);
    /* every value through the task-file checks and the gate first: an error before any solve */
    for (k = 0; k < sp->n; k++) {
        const double v = swing_sweep_value(sp, k);
        swing_header_input hin;
        char note[300];
        int st = swing_sweep_parse_task(text, text_len, c->shown, sp, v, &task, &terr);
        if (st == SWING_STATUS_OK) {
            if (n_ctrl)
                task.n_ctrl = n_ctrl;
            memset(&terr, 0, sizeof terr);
            snprintf(terr.file, sizeof terr.file, "%s", c->shown);
            st = swing_gate_task(&task, c->storages, &hin, &terr, note, sizeof note) != 0
                     ? SWING_STATUS_EPARSE : SWING_STATUS_OK;
        }
        if (st != SWING_STATUS_OK) {
            fprintf(stderr, "%s: with %s = %.17g of the sweep:\n", c->shown, kl, v);
            print_task_error(&terr);
            return st == SWING_STATUS_EIO ? EXIT_IO : EXIT_TASK;
        }
    }
    for (k = 0; k < sp->n; k++) {
        const double v = swing_sweep_value(sp, k);
        swing_opt_opts o = *opts0;
        swing_opt_result *r = &res[k & 1];
        swing_sweep_row *row = &rows[k];
        double K[2][4];
        int st = swing_sweep_parse_task(text, text_len, c->shown, sp, v, &task, &terr);
        if (st != SWING_STATUS_OK) {
            fprintf(stderr, "%s:%d: %s%s%s (--sweep %s = %.17g)\n", terr.file, terr.line,
                    terr.key, terr.key[0] ? ": " : "", terr.msg, kl, v);
            return st == SWING_STATUS_EIO ? EXIT_IO : EXIT_TASK;
        }
        if (n_ctrl)
            task.n_ctrl = n_ctrl;
        if (c->name)
            snprintf(task.name, sizeof task.name, "%s", c->name);
        else if (!strcmp(c->task_path, "-"))
            snprintf(task.name, sizeof task.name, "stdin");
        if (swing_lqr_error_gain(task.lqr_q, task.lqr_r, K) != SWING_STATUS_OK) {
            fprintf(stderr, "%s: lqr_q/lqr_r: no stabilising Riccati solution (--sweep %s = "
                            "%.17g)\n", c->shown, kl, v);
            return EXIT_TASK;
        }
        if (!starts_cli)
            o.starts = task.starts;
        if (!seed_cli)
            o.seed = task.seed;
        o.warm = k > 0 && rows[k - 1].ok ? &res[(k - 1) & 1] : 0;
        if (k == 0) {
            snprintf(name, sizeof(name), "%s", task.name);
            if (!c->quiet)
                printf("swingopt: task %s, sweep %s = %.6g..%.6g (%d values), solver %s, %d "
                       "starts, seed %lu\n  %12s  %12s  %9s  %9s  %10s  %9s  %s\n", task.name,
                       kl, sp->a, sp->b, sp->n,
                       o.solver == SWING_OPT_IPOPT ? "ipopt" : "builtin", o.starts, o.seed, kl,
                       "J [N^2m^2s]", "t_f [s]", "|tau| [Nm]", "|dtau| [Nm/s]", "solve [s]",
                       "status");
        }
        if (tty) {
            snprintf(pc.prefix, sizeof(pc.prefix), "  sweep %.20s %d of %d: ", kl, k + 1, sp->n);
            pc.clear_at_end = 1;
            o.progress = progress_cb;
            o.progress_ctx = &pc;
        } else {
            o.progress = 0;
        }
        st = solve(c->shown, &task, &o, r);
        if (st)
            return st;
        memset(row, 0, sizeof(*row));
        row->value = v;
        row->status = r->status;
        row->ok = result_ok(&task, r);
        row->iters = r->iters;
        row->tf_at_bound = r->tf_at_bound;
        row->J = r->J;
        row->f = r->f;
        row->tf_s = r->tf_s;
        row->tf_free_s = r->tf_free_s;
        row->tau_peak_Nm = fmax(r->verify.tau_peak_Nm[0], r->verify.tau_peak_Nm[1]);
        row->taud_peak_Nm_s = fmax(r->verify.taud_peak_Nm_s[0], r->verify.taud_peak_Nm_s[1]);
        row->qd_peak_rad_s = fmax(r->verify.qd_peak_rad_s[0], r->verify.qd_peak_rad_s[1]);
        row->time_s = r->time_s;
        if (!row->ok)
            all_ok = 0;
        if (!c->quiet) {
            printf("  %12.6g  %12.6g  %9.5g  %9.4g  %10.4g  %9.3f  %s%s\n", v, row->J, row->tf_s,
                   row->tau_peak_Nm, row->taud_peak_Nm_s, row->time_s,
                   swing_sqp_status_str(row->status), row->ok ? "" : " (limits not met)");
            fflush(stdout);
        }
    }
    msg[0] = '\0';
    if (c->csv_dir) {
        char suf[120];
        snprintf(suf, sizeof(suf), "_sweep_%s.csv", kl);
        out_path(path, sizeof(path), c->csv_dir, name, suf);
        rc |= wrote(swing_sweep_write_csv(path, sp, rows, sp->n, msg, sizeof(msg)), path, msg,
                    c->quiet);
    }
    if (c->svg_dir) {
        char suf[120];
        snprintf(suf, sizeof(suf), "_sweep_%s.svg", kl);
        out_path(path, sizeof(path), c->svg_dir, name, suf);
        rc |= wrote(swing_sweep_write_svg(path, name, sp, rows, sp->n, msg, sizeof(msg)), path,
                    msg, c->quiet);
    }
    if (c->json_path)
        rc |= wrote(swing_sweep_write_json(c->json_path, SWINGOPT_VERSION, name, sp, rows, sp->n,
                                           msg, sizeof(msg)), c->json_path, msg, c->quiet);
    if (rc)
        return EXIT_IO;
    return all_ok ? EXIT_OK : EXIT_SOLVER;
}

int main(int argc, char **argv)
{
    const char *solver = "builtin";
    long starts = -1, threads = 2, n_ctrl = 0, sweep1 = 0, sweep2 = 0;
    unsigned long seed = 0;
    int have_seed = 0, continuation = 1, i, st, ok, rc, sweep = 0, j, fail = 0;
    double time_limit = -1.0, deadline = 0.0;
    int have_stop = 0, stop_ok_all = 0, refused = 0;
    swing_sweep_spec kspec;
    char *sweep_text = 0;
    cli c;
    swing_task task;
    swing_task_error terr;
    swing_opt_opts opts;
    swing_opt_result res;
    swing_task stop_task;          /* the planned stop after t_f (issue 12) */
    swing_opt_result stop_res;
    swing_header_input hin;
    progress_ctx pc;
    struct stat task_st;
    int have_task_st = 0;
    uint64_t hash;
    char *text;
    size_t text_len = 0;
    char note[400], why[600];
    loop_run lr;

    info = stdout;
    memset(&c, 0, sizeof(c));
    c.storages = SWING_RTGATE_ALL;
    c.max_sat_share = DEFAULT_MAX_SAT_SHARE;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *v = (i + 1 < argc) ? argv[i + 1] : 0;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            usage(stdout);
            return EXIT_OK;
        } else if (!strcmp(a, "--version")) {
            printf("%s\n", SWINGOPT_VERSION);
            return EXIT_OK;
        } else if (!strcmp(a, "-o") && v) {
            c.header_path = v;
            i++;
        } else if (!strcmp(a, "--json") && v) {
            c.json_path = v;
            i++;
        } else if (!strcmp(a, "--csv") && v) {
            c.csv_dir = v;
            i++;
        } else if (!strcmp(a, "--svg") && v) {
            c.svg_dir = v;
            i++;
        } else if (!strcmp(a, "--name") && v) {
            c.name = v;
            i++;
        } else if (!strcmp(a, "--storage") && v) {
            c.storages = swing_gate_storage_mask(v);
            if (!c.storages) {
                fprintf(stderr, "swingopt: --storage expects double, float, q16 or all, got "
                                "'%s'\n", v);
                return EXIT_USAGE;
            }
            i++;
        } else if (!strcmp(a, "--sweep") && v && strchr(v, '=')) {
            char smsg[256];
            if (swing_sweep_parse(v, &kspec, smsg, sizeof(smsg))) {
                fprintf(stderr, "swingopt: --sweep: %s\n", smsg);
                return EXIT_USAGE;
            }
            sweep = 2;
            i++;
        } else if (!strcmp(a, "--sweep") && v) {
            if (parse_range(v, SWING_PARAMS_MIN_CTRL, SWING_PARAMS_MAX_CTRL, &sweep1, &sweep2)) {
                fprintf(stderr, "swingopt: --sweep expects N1..N2 with %d <= N1 <= N2 <= %d, "
                                "got '%s'\n", SWING_PARAMS_MIN_CTRL, SWING_PARAMS_MAX_CTRL, v);
                return EXIT_USAGE;
            }
            sweep = 1;
            i++;
        } else if (!strcmp(a, "--solver") && v) {
            solver = v;
            i++;
        } else if (!strcmp(a, "--starts") && v) {
            if (parse_long(v, 1, 100000, &starts)) {
                fprintf(stderr, "swingopt: --starts expects an integer 1..100000, got '%s'\n", v);
                return EXIT_USAGE;
            }
            i++;
        } else if (!strcmp(a, "--seed") && v) {
            /* the task key's range: 0..4294967295 */
            char *end;
            unsigned long long x;
            errno = 0;
            x = strtoull(v, &end, 10);
            if (errno || end == v || *end || v[0] == '-' || x > 4294967295ull) {
                fprintf(stderr, "swingopt: --seed expects an integer 0..4294967295, got '%s'\n",
                        v);
                return EXIT_USAGE;
            }
            seed = (unsigned long)x;
            have_seed = 1;
            i++;
        } else if (!strcmp(a, "--threads") && v) {
            if (parse_long(v, 1, 16, &threads)) {
                fprintf(stderr, "swingopt: --threads expects an integer 1..16, got '%s'\n", v);
                return EXIT_USAGE;
            }
            i++;
        } else if (!strcmp(a, "--time-limit") && v) {
            if (parse_real(v, 0.0, 1e6, &time_limit)) {
                fprintf(stderr, "swingopt: --time-limit expects seconds > 0 and <= 1e6, got "
                                "'%s'\n", v);
                return EXIT_USAGE;
            }
            i++;
        } else if (!strcmp(a, "--max-saturation") && v) {
            if (parse_real(v, -1e-300, 1.0, &c.max_sat_share)) {
                fprintf(stderr, "swingopt: --max-saturation expects a share 0..1 of the motion's "
                                "ticks, got '%s'\n", v);
                return EXIT_USAGE;
            }
            i++;
        } else if (!strcmp(a, "--n-ctrl") && v) {
            if (parse_long(v, SWING_PARAMS_MIN_CTRL, SWING_PARAMS_MAX_CTRL, &n_ctrl)) {
                fprintf(stderr, "swingopt: --n-ctrl expects an integer %d..%d, got '%s'\n",
                        SWING_PARAMS_MIN_CTRL, SWING_PARAMS_MAX_CTRL, v);
                return EXIT_USAGE;
            }
            i++;
        } else if (!strcmp(a, "--no-continuation")) {
            continuation = 0;
        } else if (!strcmp(a, "--force")) {
            c.force = 1;
        } else if (!strcmp(a, "-q")) {
            c.quiet = 1;
        } else if (a[0] == '-' && a[1]) {
            fprintf(stderr, "swingopt: unknown or incomplete option '%s' (try --help)\n", a);
            return EXIT_USAGE;
        } else if (!c.task_path) {
            c.task_path = a;
        } else {
            fprintf(stderr, "swingopt: more than one task file given ('%s', '%s')\n", c.task_path,
                    a);
            return EXIT_USAGE;
        }
    }
    if (sweep == 2 && c.header_path) {
        fprintf(stderr, "swingopt: --sweep writes no header: drop -o\n");
        return EXIT_USAGE;
    }
    if (sweep == 2 && n_ctrl && !strcmp(kspec.key, "n_ctrl")) {
        fprintf(stderr, "swingopt: --sweep n_ctrl=... sets n_ctrl itself: drop --n-ctrl\n");
        return EXIT_USAGE;
    }
    if (sweep == 1 && (c.header_path || n_ctrl)) {
        fprintf(stderr, "swingopt: --sweep writes no header and sets n_ctrl itself: drop %s "
                        "(to get a header, run again with --n-ctrl N -o HEADER)\n",
                c.header_path ? "-o" : "--n-ctrl");
        return EXIT_USAGE;
    }
    /* without -o, a run that writes a report (--json, --csv, --svg) checks everything and writes
     * no header */
    if (!c.task_path || (!c.header_path && !sweep && !c.json_path && !c.csv_dir && !c.svg_dir)) {
        usage(stderr);
        return EXIT_USAGE;
    }
    if (strcmp(solver, "builtin") && strcmp(solver, "ipopt")) {
        fprintf(stderr, "swingopt: --solver expects builtin or ipopt, got '%s'\n", solver);
        return EXIT_USAGE;
    }
    if (!strcmp(solver, "ipopt") && !swing_opt_have_ipopt()) {
        fprintf(stderr, "swingopt: this build has no Ipopt backend (install coinor-libipopt-dev "
                        "and rebuild)\n");
        return EXIT_USAGE;
    }
    c.header_stdout = c.header_path && !strcmp(c.header_path, "-");
    if (c.header_stdout)
        info = stderr;
    if (c.header_stdout && c.json_path && !strcmp(c.json_path, "-")) {
        fprintf(stderr, "swingopt: --json - and -o - cannot both use standard output\n");
        return EXIT_USAGE;
    }
    c.shown = strcmp(c.task_path, "-") ? c.task_path : "<stdin>";

    /* read once: the bytes parsed are the bytes hashed (a FIFO or stdin cannot be re-read) */
    text = malloc((size_t)TASK_MAX_BYTES + 1);
    if (!text) {
        fprintf(stderr, "swingopt: out of memory\n");
        return EXIT_INTERNAL;
    }
    rc = read_task(c.task_path, c.shown, text, &text_len);
    if (rc) {
        free(text);
        return rc;
    }
    if (strcmp(c.task_path, "-") && stat(c.task_path, &task_st) == 0)
        have_task_st = 1;
    hash = swing_header_hash64(text, text_len);
    st = swing_task_parse(text, text_len, c.shown, &task, &terr);
    if (sweep == 2 && st == SWING_STATUS_OK)
        sweep_text = text; /* a key sweep parses it again for every value */
    else
        free(text);
    if (st != SWING_STATUS_OK) {
        print_task_error(&terr);
        return EXIT_TASK;
    }
    if (c.name)
        snprintf(task.name, sizeof task.name, "%s", c.name);
    else if (!strcmp(c.task_path, "-"))
        snprintf(task.name, sizeof task.name, "stdin");
    if (n_ctrl)
        task.n_ctrl = (int)n_ctrl;
    if (time_limit < 0.0 && task.time_limit_s > 0.0)
        time_limit = task.time_limit_s;

    /* the gate: everything the runtime checks that the task already decides (exit 2) */
    if (!sweep) {
        memset(&terr, 0, sizeof terr);
        snprintf(terr.file, sizeof terr.file, "%s", c.shown);
        if (swing_gate_task(&task, c.storages, &hin, &terr, note, sizeof note) != 0) {
            print_task_error(&terr);
            return EXIT_TASK;
        }
        if (note[0] && !c.quiet)
            fprintf(info, "swingopt: %s\n", note);
    }
    /* every output location is checked before the solve: no time spent for nothing */
    rc = check_outputs(&c, task.name, sweep, have_task_st ? &task_st : 0);
    if (rc)
        return rc;

    swing_opt_defaults(&task, &opts);
    if (starts > 0)
        opts.starts = (int)starts;
    if (have_seed)
        opts.seed = seed;
    opts.threads = (int)threads;
    opts.continuation = continuation;
    opts.solver = strcmp(solver, "ipopt") ? SWING_OPT_BUILTIN : SWING_OPT_IPOPT;
    if (time_limit > 0.0)
        deadline = opts.deadline_s = swing_opt_now_s() + time_limit;
    if (sweep && task.target_objective == SWING_TARGET_OBJ_MOTION_STOP && !c.quiet)
        fprintf(info, "swingopt: note: target_objective = motion+stop applies to single solves; "
                "the sweep's rows minimise the motion's effort alone (target_objective = "
                "motion)\n");
    if (sweep == 2) {
        rc = run_key_sweep(&c, &kspec, sweep_text, text_len, &opts, starts > 0, have_seed,
                           (int)n_ctrl);
        free(sweep_text);
        return rc;
    }
    if (sweep)
        return run_sweep(&c, &task, &opts, sweep1, sweep2, deadline);

    if (!c.quiet && isatty(2) && opts.starts >= 64)
        print_estimate(&task, &opts, time_limit);
    if (!c.quiet && isatty(2)) {
        snprintf(pc.prefix, sizeof(pc.prefix), "  ");
        pc.clear_at_end = 1;
        pc.t0 = swing_opt_now_s();
        opts.progress = progress_cb;
        opts.progress_ctx = &pc;
    }
    rc = solve(c.shown, &task, &opts, &res);
    if (rc)
        return rc;
    ok = result_ok(&task, &res);
    if (ok && task.target_set && task.target_objective == SWING_TARGET_OBJ_MOTION_STOP) {
        /* target_objective = motion+stop: the release that minimises J_motion + J_stop */
        swing_relstop_info ri;
        int rr = swing_relstop_solve(&task, &opts, &res, &ri);
        if (rr == SWING_STATUS_ENOMEM) {
            fprintf(stderr, "swingopt: out of memory\n");
            return EXIT_INTERNAL;
        }
        ok = result_ok(&task, &res);
        if (!c.quiet && rr == SWING_STATUS_OK) {
            const double s0 = ri.J_motion0 + ri.J_stop0, s1 = ri.J_motion + ri.J_stop;
            fprintf(info, "swingopt: target_objective = motion+stop: J_motion + J_stop = %.6g + "
                    "%.6g = %.6g N^2 m^2 s (the motion's optimum alone: %.6g + %.6g = %.6g; "
                    "%.2f %% lower), %d motion re-solves (%d accepted), %d stop solves for the "
                    "models, %.2f s\n", ri.J_motion, ri.J_stop, s1, ri.J_motion0, ri.J_stop0, s0,
                    s0 > 0.0 ? 100.0 * (s0 - s1) / s0 : 0.0, ri.iters, ri.accepted,
                    ri.stop_solves, ri.time_s);
        } else if (rr != SWING_STATUS_OK) {
            fprintf(info, "swingopt: target_objective = motion+stop: the motion's optimum has no "
                    "planned stop within the limits to start from: delivered as "
                    "target_objective = motion\n");
        }
    }
    fill_header(&hin, &res, &opts, hash, c.storages);
    if (!c.quiet || !ok)
        print_summary(ok ? info : stderr, &task, &res);
    if (task.target_set && !c.quiet)
        print_release(&task, &res);
    if (!ok) {
        fprintf(stderr, "swingopt: the solver did not meet the task (%s, max violation %.3g)\n",
                swing_sqp_status_str(res.status), res.viol);
        if (res.stats.n_converged == 0)
            /* a local method from finitely many starts: no proof (the random bench has tasks
             * that need 8x the default's starts to find their feasible point) */
            fprintf(stderr, "swingopt: none of its %d starts reached the limits; that does not "
                    "prove the task infeasible: more starts (--starts %d) may find a point, "
                    "looser limits or a longer t_f range make one likelier\n",
                    res.stats.starts, 4 * opts.starts);
        fail = 1;
    }
    if (ok && swing_task_needs_stop(&task)) {
        int stop_ok = 0;
        rc = plan_stop(c.shown, &task, &opts, &res, &stop_task, &stop_res, &stop_ok, c.quiet);
        if (rc)
            return rc;
        have_stop = 1;
        stop_ok_all = stop_ok;
        if (!stop_ok && !task.stop_optional) {
            fprintf(stderr, "swingopt: no planned stop within the limits (stop_optional = yes "
                    "allows it)\n");
            fail = 1;
        }
        /* a stop within the limits goes into the header (format v2, SWING_PARAMS_SEC_STOP);
         * with stop_optional and none, the least-effort stop without the torque, torque-rate
         * and speed limits (it always exists; also for --force, which writes the header whatever
         * fails): the header never ends in motion without a stop (the runtime refuses that);
         * the closed-loop check below still decides the exit */
        if (!stop_ok && (task.stop_optional || c.force)) {
            rc = swing_stop_plan_free(&task, &res, &opts, &stop_task, &stop_res);
            if (rc == SWING_STATUS_ENOMEM) {
                fprintf(stderr, "swingopt: out of memory\n");
                return EXIT_INTERNAL;
            }
            if (rc != SWING_STATUS_OK || stop_res.status != SWING_SQP_CONVERGED) {
                fprintf(stderr, "swingopt: %s: even the stop without the torque, "
                        "torque-rate and speed limits was not solved (%s): no header without a stop for a "
                        "motion that does not end at rest\n", task.stop_optional
                        ? "stop_optional = yes" : "--force", rc != SWING_STATUS_OK
                        ? swing_status_str(rc) : swing_sqp_status_str(stop_res.status));
                fail = 1;
            } else {
                fprintf(stderr, "swingopt: %s: the header carries the least-effort "
                        "stop WITHOUT the torque, torque-rate and speed limits (J = %.6g N^2 m^2 s over %.4g s, "
                        "torque peaks %.4g, %.4g N m against the bound %.4g, %.4g, speed peaks "
                        "%.4g, %.4g rad/s): the closed-loop check decides\n",
                        task.stop_optional ? "stop_optional = yes" : "--force", stop_res.J,
                        stop_res.tf_s, stop_res.verify.tau_peak_Nm[0],
                        stop_res.verify.tau_peak_Nm[1], task.tau_max_Nm[0], task.tau_max_Nm[1],
                        stop_res.verify.qd_peak_rad_s[0], stop_res.verify.qd_peak_rad_s[1]);
                stop_ok = 1; /* into the header below; the JSON's stop.ok stays false */
            }
        }
        if (stop_ok && set_stop(&hin, &stop_task, &stop_res) != 0)
            fail = 1;
    }
    if (res.stats.n_cut > 0)
        fprintf(stderr, "swingopt: the solve was cut at the time limit (%g s): the best point of "
                "%d starts is checked like any other\n", time_limit, res.stats.starts);

    /* the runtime's clip against the trajectory's own torque (eq. A.6 along the spline) */
    for (j = 0; j < 2; j++)
        if (res.verify.tau_peak_Nm[j] > task.tau_sat_Nm[j] * (1.0 + 1e-9)) {
            fprintf(stderr, "swingopt: joint %d: the trajectory needs |tau| = %.4g N m, beyond "
                    "the runtime's clip tau_sat = %g N m\n", j + 1, res.verify.tau_peak_Nm[j],
                    task.tau_sat_Nm[j]);
            fail = 1;
        }
    /* swing_ctrl_init of every storage the header is for, on its exact values */
    {
        swing_rtgate_why w;
        int s = 0;
        if (swing_gate_params(&hin, c.storages, &s, &w) != 0) {
            fprintf(stderr, "swingopt: the %s runtime (swing_ctrl_init: %s) refuses this "
                    "parameter set: %s\n", swing_rtgate_name(s), swing_status_str(w.status),
                    w.what);
            fail = 1;
            refused = 1;
        }
    }
    /* the tool's own closed loop (double runtime + plant) */
    if (run_loop(&hin, &task, &lr) != 0) {
        fprintf(stderr, "swingopt: out of memory\n");
        return EXIT_INTERNAL;
    }
    if (lr.have) {
        if (!c.quiet)
            fprintf(info, "  closed loop (runtime + plant, %d ticks): peak tracking error %.3g "
                    "rad, %d saturated ticks, final status %s\n", lr.sum.ticks,
                    lr.sum.err_peak_rad, lr.sum.sat_ticks, swing_status_str(lr.sum.final_status));
        if (judge_loop(&lr, &hin, c.max_sat_share, why, sizeof why, note, sizeof note) != 0) {
            fprintf(stderr, "swingopt: %s\n", why);
            fail = 1;
        } else if (note[0] && !c.quiet) {
            fprintf(info, "  %s\n", note);
        }
    } else if (!fail) {
        fprintf(stderr, "swingopt: no closed-loop run: the double runtime rejects this "
                "parameter set (%s)\n", swing_status_str(lr.st));
        fail = 1;
    }
    rc = fail ? EXIT_SOLVER : EXIT_OK;

    /* reports describe the run whatever its outcome (the JSON says "ok": false); they come
     * before the header, so a report that cannot be written leaves the header untouched */
    if (c.json_path || c.csv_dir || c.svg_dir) {
        int rr = write_reports(&c, &task, &opts, &res, &lr, !fail, hash,
                               have_stop ? &stop_task : 0, have_stop ? &stop_res : 0,
                               stop_ok_all);
        if (rr) {
            if (c.header_path)
                fprintf(stderr, "swingopt: %s: not written (a report failed)\n", c.header_path);
            free(lr.pts);
            return rr;
        }
    }
    free(lr.pts);
    if (!c.header_path)
        return rc;   /* no -o: the checks and the reports only */
    if (fail && !c.force) {
        fprintf(stderr, "swingopt: %s: no header written; --force writes the best point anyway\n",
                c.header_stdout ? "standard output" : c.header_path);
        return EXIT_SOLVER;
    }
    /* a set some runtime build refuses (issue 10) is never written, not even with --force */
    if (refused) {
        fprintf(stderr, "swingopt: %s: no header written: a runtime build refuses it (not even "
                "--force writes such a header)\n", c.header_stdout ? "standard output"
                : c.header_path);
        return EXIT_SOLVER;
    }
    /* the writer's last check (issue 12): a stop that does not continue the motion at t_f is
     * sure to fault, so not even --force writes it */
    if (swing_header_stop_continuity(&hin, 0, note, sizeof note) != SWING_STATUS_OK) {
        fprintf(stderr, "swingopt: %s: no header written: %s\n",
                c.header_stdout ? "standard output" : c.header_path, note);
        return EXIT_SOLVER;
    }
    st = write_header(&c, &hin);
    if (st)
        return st == EXIT_SOLVER && fail ? EXIT_SOLVER : st;
    return rc;
}
