/* swingopt_main.c - the offline tool: task file -> optimised trajectory -> parameter header, and
 * on request a JSON summary, CSV time series, SVG figures, or a sweep over n_ctrl.
 * Exit status: 0 ok, 1 usage, 2 task-file error, 3 I/O error, 4 solver did not converge or the
 * limits cannot be met (no header written unless --force), 5 internal error. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "swing_header.h"
#include "swing_lqr.h"
#include "swing_opt.h"
#include "swing_stop.h"
#include "swing_report.h"
#include "swing_report_csv.h"
#include "swing_report_json.h"
#include "swing_report_svg.h"
#include "swing_status.h"
#include "swing_task.h"

#define SWINGOPT_VERSION "swingopt 0.1"
#define MAX_TRAJ_SAMPLES 200001   /* trajectory CSV: one row per tick, at most this many */

enum { EXIT_OK = 0, EXIT_USAGE = 1, EXIT_TASK = 2, EXIT_IO = 3, EXIT_SOLVER = 4, EXIT_INTERNAL = 5 };

static void usage(FILE *f)
{
    fprintf(f,
            "usage: swingopt TASK_FILE -o HEADER [options]\n"
            "       swingopt TASK_FILE --sweep N1..N2 [options]\n"
            "  -o HEADER          generated parameter header to write (atomically)\n"
            "  --solver NAME      builtin (default) or ipopt (if built with Ipopt)\n"
            "  --starts N         multi-start count (default: task 'starts', 96)\n"
            "  --seed S           multi-start seed (default: task 'seed', 1)\n"
            "  --threads T        worker threads (default 2; the result does not depend on it)\n"
            "  --n-ctrl N         override the task's control points per joint\n"
            "  --no-continuation  do not seed from the optima of smaller splines\n"
            "  --force            write the header even if the solver failed (exit status stays 4)\n"
            "  --json FILE        JSON summary of the run (or of the sweep)\n"
            "  --csv DIR          CSV time series: DIR/<task>_traj.csv (optimised trajectory),\n"
            "                     DIR/<task>_sil.csv (closed loop: runtime + plant); sweep:\n"
            "                     DIR/<task>_sweep.csv. DIR is created if missing.\n"
            "  --svg DIR          SVG figures: DIR/<task>_traj.svg, _baseline.svg, _arm.svg,\n"
            "                     _sil.svg; sweep: DIR/<task>_sweep.svg\n"
            "  --sweep N1..N2     solve for every n_ctrl in N1..N2 (%d..%d), print one table;\n"
            "                     writes no header (-o is not accepted)\n"
            "  -q                 quiet: print errors only (progress is shown only on a terminal)\n"
            "  --help, --version\n"
            "exit status: 0 ok, 1 usage, 2 task-file error, 3 I/O error,\n"
            "             4 solver failed / limits not met (header not written), 5 internal error\n",
            SWING_PARAMS_MIN_CTRL, SWING_PARAMS_MAX_CTRL);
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

/* The output folder must exist and be a directory before we spend time solving. */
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

/* Progress on a terminal (stderr): "<prefix>multi-start done/total". */
typedef struct progress_ctx {
    char prefix[64];
    int clear_at_end;
} progress_ctx;

static void progress_cb(void *ctx, int done, int total)
{
    const progress_ctx *pc = (const progress_ctx *)ctx;
    fprintf(stderr, "\r%smulti-start %d/%d   ", pc ? pc->prefix : "  ", done, total);
    if (done == total && (!pc || pc->clear_at_end))
        fprintf(stderr, "\r%60s\r", "");
    fflush(stderr);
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
        fprintf(stderr, "%s: tick_hz: the tick rate %d Hz gives no whole tick per spline segment "
                        "within [tf_min, tf_max] (or bad options): %s\n",
                task_path, task->tick_hz, swing_status_str(st));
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
    printf("  release at t_f: q = (%.5f, %.5f) rad, qd = (%.5f, %.5f) rad/s; tip at (%.4f, %.4f) m, "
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
    swing_opt_opts so = *opts;
    void *work;
    int rc;
    so.continuation = 0;     /* a stop has few free points: no smaller splines to seed from */
    so.progress = 0;
    work = malloc(swing_stop_memsize(task, res, &so));
    if (!work) {
        fprintf(stderr, "swingopt: out of memory\n");
        return EXIT_INTERNAL;
    }
    rc = swing_stop_solve(task, res, &so, work, st, sres);
    free(work);
    if (rc != SWING_STATUS_OK) {
        fprintf(stderr, "%s: stop_tf_min/stop_tf_max: no whole tick per stop segment within the "
                        "stop's duration bounds: %s\n", task_path, swing_status_str(rc));
        return rc == SWING_STATUS_EINVAL ? EXIT_TASK : EXIT_INTERNAL;
    }
    *ok_out = swing_stop_ok(st, sres);
    if (!quiet || !*ok_out)
        fprintf(*ok_out ? stdout : stderr,
                "  planned stop (%s, n_ctrl %d, model %s): J = %.6g N^2 m^2 s over %.6g s "
                "(%u ticks/segment), at rest at (%.4f, %.4f) rad\n"
                "    stop limits (every tick + %d points/segment): torque margin %.3g N m "
                "(peaks %.3f, %.3f of %.3g, %.3g), velocity margin %.3g rad/s\n",
                swing_sqp_status_str(sres->status), sres->n_ctrl,
                task->release && task->payload_kg > 0 ? "without the payload" : "as the motion",
                sres->J, sres->tf_s, sres->ticks_per_seg, sres->P[0][sres->n_ctrl - 1],
                sres->P[1][sres->n_ctrl - 1], SWING_OPT_VERIFY_PER_SEG,
                sres->verify.tau_margin_Nm, sres->verify.tau_peak_Nm[0],
                sres->verify.tau_peak_Nm[1], st->tau_max_Nm[0], st->tau_max_Nm[1],
                sres->verify.qd_margin_rad_s);
    if (!*ok_out)
        fprintf(stderr, "swingopt: task %s: no planned stop within the limits (|tau| <= %g, %g "
                        "N m, duration %g..%g s%s)%s\n", task->name, st->tau_max_Nm[0],
                st->tau_max_Nm[1], st->tf_min_s, st->tf_max_s,
                task->stop_q_box ? ", end posture in stop_q_min..stop_q_max" : "",
                task->stop_optional ? "; stop_optional = yes: going on without it" : "");
    return 0;
}

static void fill_header(swing_header_input *hin, const swing_opt_result *res,
                        const swing_opt_opts *opts, uint64_t hash)
{
    int j, k;
    for (j = 0; j < 2; j++)
        for (k = 0; k < SWING_PARAMS_MAX_CTRL; k++)
            hin->ctrl[j][k] = k < res->n_ctrl ? res->P[j][k] : 0.0;
    hin->n_ctrl = res->n_ctrl;
    hin->tf_s = res->tf_s;
    hin->ticks_per_seg = res->ticks_per_seg;
    hin->input_hash = hash;
    snprintf(hin->tool_version, sizeof(hin->tool_version), "%s", SWINGOPT_VERSION);
    snprintf(hin->summary, sizeof(hin->summary),
             "effort J = %.10g N^2 m^2 s at t_f = %.10g s (solver %s, %d starts, seed %lu)\n"
             "free-t_f optimum %.10g s (%s); cubic baseline J = %.10g at t_f = %.10g s\n"
             "worst torque margin %.3g N m, worst velocity margin %.3g rad/s (every tick + %d/seg)",
             res->J, res->tf_s, res->solver_name, res->stats.starts, opts->seed, res->tf_free_s,
             bound_str(res->tf_at_bound), res->baseline_J, res->baseline_tf_s,
             res->verify.tau_margin_Nm, res->verify.qd_margin_rad_s, SWING_OPT_VERIFY_PER_SEG);
}

static uint64_t hash_file(const char *path)
{
    static char buf[1 << 20];
    FILE *tf = fopen(path, "rb");
    size_t n;
    if (!tf)
        return 0;
    n = fread(buf, 1, sizeof(buf), tf);
    fclose(tf);
    return swing_header_hash64(buf, n);
}

/* One written report file: note it, or report the failure. Returns 0 or EXIT_IO. */
static int wrote(int st, const char *path, const char *msg, int quiet)
{
    if (st != SWING_STATUS_OK) {
        fprintf(stderr, "swingopt: %s\n", msg[0] ? msg : path);
        return EXIT_IO;
    }
    if (!quiet)
        printf("  wrote %s\n", path);
    return 0;
}

typedef struct cli {
    const char *task_path, *header_path, *json_path, *csv_dir, *svg_dir;
    int quiet, force;
} cli;

/* JSON, CSV and SVG of one run. Returns 0 or EXIT_IO / EXIT_INTERNAL. */
static int write_reports(const cli *c, const swing_task *task, const swing_opt_opts *opts,
                         const swing_opt_result *res, const swing_header_input *hin, int ok,
                         uint64_t hash, const swing_task *stop_task,
                         const swing_opt_result *stop, int stop_ok)
{
    swing_report_release rel;
    swing_report_traj_pt *traj = 0;
    swing_report_sil_pt *sil = 0;
    swing_report_sil_sum sum;
    swing_report_run run;
    char path[4200], msg[600];
    int nt, ns = 0, st, rc = 0, have_sil = 0;

    nt = (int)floor(res->tf_s * task->tick_hz + 0.5) + 1;
    if (nt < 2)
        nt = 2;
    if (nt > MAX_TRAJ_SAMPLES)
        nt = MAX_TRAJ_SAMPLES;
    traj = malloc((size_t)nt * sizeof(*traj));
    st = swing_report_sil_len(hin, &ns);
    if (st == SWING_STATUS_OK) {
        sil = malloc((size_t)ns * sizeof(*sil));
        if (sil && swing_report_sil(hin, task, ns, sil, &sum) == SWING_STATUS_OK)
            have_sil = 1;
    } else {
        fprintf(stderr, "swingopt: no closed-loop run: the runtime rejects this parameter set "
                        "(%s)\n", swing_status_str(st));
    }
    if (!traj || (st == SWING_STATUS_OK && !sil)) {
        fprintf(stderr, "swingopt: out of memory\n");
        free(traj);
        free(sil);
        return EXIT_INTERNAL;
    }
    (void)swing_report_traj(task, res, nt, traj);

    msg[0] = '\0';
    if (c->json_path) {
        memset(&run, 0, sizeof(run));
        run.tool_version = SWINGOPT_VERSION;
        run.task_path = c->task_path;
        run.input_hash = hash;
        run.task = task;
        run.opts = opts;
        run.res = res;
        run.ok = ok;
        run.sil = have_sil ? &sum : 0;
        run.stop = stop;
        run.stop_task = stop_task;
        run.stop_ok = stop_ok;
        if (task->target_set) {
            fill_release(task, res, &rel);
            run.release = &rel;
        }
        st = swing_report_write_json(c->json_path, &run, msg, sizeof(msg));
        rc |= wrote(st, c->json_path, msg, c->quiet);
    }
    if (c->csv_dir) {
        out_path(path, sizeof(path), c->csv_dir, task->name, "_traj.csv");
        rc |= wrote(swing_report_write_traj_csv(path, traj, nt, msg, sizeof(msg)), path, msg,
                    c->quiet);
        if (have_sil) {
            out_path(path, sizeof(path), c->csv_dir, task->name, "_sil.csv");
            rc |= wrote(swing_report_write_sil_csv(path, sil, ns, msg, sizeof(msg)), path, msg,
                        c->quiet);
        }
    }
    if (c->svg_dir) {
        out_path(path, sizeof(path), c->svg_dir, task->name, "_traj.svg");
        rc |= wrote(swing_report_svg_traj(path, task, traj, nt, msg, sizeof(msg)), path, msg,
                    c->quiet);
        out_path(path, sizeof(path), c->svg_dir, task->name, "_baseline.svg");
        rc |= wrote(swing_report_svg_baseline(path, task, res, msg, sizeof(msg)), path, msg,
                    c->quiet);
        out_path(path, sizeof(path), c->svg_dir, task->name, "_arm.svg");
        rc |= wrote(swing_report_svg_arm(path, task, traj, nt, msg, sizeof(msg)), path, msg,
                    c->quiet);
        if (have_sil) {
            out_path(path, sizeof(path), c->svg_dir, task->name, "_sil.svg");
            rc |= wrote(swing_report_svg_sil(path, task, sil, ns, res->tf_s, msg, sizeof(msg)),
                        path, msg, c->quiet);
        }
    }
    if (have_sil && !c->quiet)
        printf("  closed loop (runtime + plant, %d ticks): peak tracking error %.3g rad, "
               "%d saturated ticks, final status %s\n", sum.ticks, sum.err_peak_rad,
               sum.sat_ticks, swing_status_str(sum.final_status));
    free(traj);
    free(sil);
    return rc ? EXIT_IO : 0;
}

static int run_sweep(const cli *c, const swing_task *task0, const swing_opt_opts *opts0, long n1,
                     long n2)
{
    swing_report_sweep_row rows[SWING_PARAMS_MAX_CTRL + 1];
    progress_ctx pc;
    swing_opt_opts opts = *opts0;
    swing_opt_result res;
    swing_task task;
    char path[4200], msg[600];
    double baseline_J = (double)NAN;
    int nrows = 0, all_ok = 1, rc = 0, tty = !c->quiet && isatty(2);
    long n;

    memset(rows, 0, sizeof(rows));
    if (!c->quiet)
        printf("swingopt: task %s, sweep n_ctrl %ld..%ld, solver %s, %d starts, seed %lu\n"
               "  %4s  %14s  %9s  %-10s  %9s  %5s  %s\n", task0->name, n1, n2,
               opts.solver == SWING_OPT_IPOPT ? "ipopt" : "builtin", opts.starts, opts.seed,
               "n", "J* [N^2m^2s]", "t_f [s]", "t_f bound", "solve [s]", "iters", "status");
    fflush(stdout);
    for (n = n1; n <= n2; n++) {
        swing_report_sweep_row *r = &rows[nrows];
        int st;
        task = *task0;
        task.n_ctrl = (int)n;
        if (tty) {
            snprintf(pc.prefix, sizeof(pc.prefix), "  sweep n_ctrl %d (%d of %d): ", (int)n,
                     (int)(n - n1 + 1), (int)(n2 - n1 + 1)); /* n1, n2 are in 5..32 */
            pc.clear_at_end = 1;
            opts.progress = progress_cb;
            opts.progress_ctx = &pc;
        } else {
            opts.progress = 0;
        }
        st = solve(c->task_path, &task, &opts, &res);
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
        if (!r->ok)
            all_ok = 0;
        if (!c->quiet) {
            printf("  %4d  %14.6g  %9.5g  %-10s  %9.3f  %5d  %s%s\n", r->n_ctrl, r->J, r->tf_s,
                   r->tf_at_bound < 0 ? "tf_min" : (r->tf_at_bound > 0 ? "tf_max" : "interior"),
                   r->time_s, r->iters, swing_sqp_status_str(r->status),
                   r->ok ? "" : " (limits not met)");
            fflush(stdout);
        }
        nrows++;
    }
    if (!c->quiet)
        printf("  baseline (cubic polynomial): J = %.6g\n", baseline_J);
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
    if (c->svg_dir) {
        out_path(path, sizeof(path), c->svg_dir, task0->name, "_sweep.svg");
        rc |= wrote(swing_report_svg_sweep(path, task0, rows, nrows, baseline_J, msg,
                                           sizeof(msg)), path, msg, c->quiet);
    }
    if (rc)
        return EXIT_IO;
    return all_ok ? EXIT_OK : EXIT_SOLVER;
}

int main(int argc, char **argv)
{
    const char *solver = "builtin";
    long starts = -1, seed = -1, threads = 2, n_ctrl = 0, sweep1 = 0, sweep2 = 0;
    int continuation = 1, i, st, ok, rc, sweep = 0, stop_failed = 0, have_stop = 0;
    int stop_ok_all = 0;
    cli c;
    swing_task task;
    swing_task_error terr;
    swing_opt_opts opts;
    swing_opt_result res;
    swing_task stop_task;          /* the planned stop after t_f (issue 12) */
    swing_opt_result stop_res;
    swing_header_input hin;
    progress_ctx pc;
    uint64_t hash;
    char msg[512];

    memset(&c, 0, sizeof(c));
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
            if (parse_long(v, 0, 2147483647L, &seed)) {
                fprintf(stderr, "swingopt: --seed expects an integer >= 0, got '%s'\n", v);
                return EXIT_USAGE;
            }
            i++;
        } else if (!strcmp(a, "--threads") && v) {
            if (parse_long(v, 1, 16, &threads)) {
                fprintf(stderr, "swingopt: --threads expects an integer 1..16, got '%s'\n", v);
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
    if (sweep && (c.header_path || n_ctrl)) {
        fprintf(stderr, "swingopt: --sweep writes no header and sets n_ctrl itself: drop %s "
                        "(to get a header, run again with --n-ctrl N -o HEADER)\n",
                c.header_path ? "-o" : "--n-ctrl");
        return EXIT_USAGE;
    }
    if (!c.task_path || (!c.header_path && !sweep)) {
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

    st = swing_task_load(c.task_path, &task, &terr);
    if (st != SWING_STATUS_OK) {
        if (terr.line > 0)
            fprintf(stderr, "%s:%d: %s%s%s\n", terr.file, terr.line, terr.key,
                    terr.key[0] ? ": " : "", terr.msg);
        else
            fprintf(stderr, "%s: %s%s%s\n", terr.file, terr.key, terr.key[0] ? ": " : "",
                    terr.msg);
        return st == SWING_STATUS_EIO ? EXIT_IO : EXIT_TASK;
    }
    if (n_ctrl)
        task.n_ctrl = (int)n_ctrl;
    /* every output location is checked before the solve: no time spent for nothing */
    if ((c.header_path && check_out_dir(c.header_path, msg, sizeof(msg)) != 0)
        || (c.json_path && check_out_dir(c.json_path, msg, sizeof(msg)) != 0)
        || (c.csv_dir && ensure_dir("--csv", c.csv_dir, msg, sizeof(msg)) != 0)
        || (c.svg_dir && ensure_dir("--svg", c.svg_dir, msg, sizeof(msg)) != 0)) {
        fprintf(stderr, "swingopt: %s\n", msg);
        return EXIT_IO;
    }

    swing_header_input_from_task(&task, &hin);
    if (swing_lqr_error_gain(task.lqr_q, task.lqr_r, hin.K) != SWING_STATUS_OK) {
        fprintf(stderr, "%s: lqr_q/lqr_r: the Riccati equation has no stabilising solution for "
                        "these weights\n", c.task_path);
        return EXIT_TASK;
    }

    swing_opt_defaults(&task, &opts);
    if (starts > 0)
        opts.starts = (int)starts;
    if (seed >= 0)
        opts.seed = (unsigned long)seed;
    opts.threads = (int)threads;
    opts.continuation = continuation;
    opts.solver = strcmp(solver, "ipopt") ? SWING_OPT_BUILTIN : SWING_OPT_IPOPT;
    if (sweep)
        return run_sweep(&c, &task, &opts, sweep1, sweep2);

    if (!c.quiet && isatty(2)) {
        snprintf(pc.prefix, sizeof(pc.prefix), "  ");
        pc.clear_at_end = 1;
        opts.progress = progress_cb;
        opts.progress_ctx = &pc;
    }
    rc = solve(c.task_path, &task, &opts, &res);
    if (rc)
        return rc;
    ok = result_ok(&task, &res);
    if (!c.quiet || !ok)
        print_summary(ok ? stdout : stderr, &task, &res);
    if (task.target_set && !c.quiet)
        print_release(&task, &res);
    if (ok && swing_task_needs_stop(&task)) {
        int stop_ok = 0;
        rc = plan_stop(c.task_path, &task, &opts, &res, &stop_task, &stop_res, &stop_ok,
                       c.quiet);
        if (rc)
            return rc;
        have_stop = 1;
        stop_ok_all = stop_ok;
        if (!stop_ok && !task.stop_optional)
            ok = 0, stop_failed = 1;
    }
    hash = hash_file(c.task_path);
    fill_header(&hin, &res, &opts, hash);
    if (!ok && !c.force) {
        if (stop_failed)
            fprintf(stderr, "swingopt: %s: no header written (no planned stop within the limits; "
                            "stop_optional = yes allows it); --force writes it anyway\n",
                    c.header_path);
        else
            fprintf(stderr, "swingopt: %s: no header written (%s, max violation %.3g); "
                            "--force writes the best point anyway\n",
                    c.header_path, swing_sqp_status_str(res.status), res.viol);
        rc = EXIT_SOLVER;
    } else if (swing_header_write(c.header_path, &hin, msg, sizeof(msg)) != SWING_STATUS_OK) {
        fprintf(stderr, "swingopt: %s\n", msg);
        return EXIT_IO;
    } else {
        if (!c.quiet)
            printf("  wrote %s\n", c.header_path);
        rc = ok ? EXIT_OK : EXIT_SOLVER;
    }
    /* reports describe the run whatever its outcome (the JSON says "ok": false) */
    if (c.json_path || c.csv_dir || c.svg_dir) {
        int rr = write_reports(&c, &task, &opts, &res, &hin, ok, hash,
                               have_stop ? &stop_task : 0, have_stop ? &stop_res : 0,
                               stop_ok_all);
        if (rr && rc == EXIT_OK)
            rc = rr;
    }
    return rc;
}
