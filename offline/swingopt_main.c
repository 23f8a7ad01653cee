/* swingopt_main.c - the offline tool: task file -> optimised trajectory -> parameter header.
 * Exit status: 0 ok, 1 usage, 2 task-file error, 3 I/O error, 4 solver did not converge or the
 * limits cannot be met (no header written unless --force), 5 internal error. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "swing_header.h"
#include "swing_lqr.h"
#include "swing_opt.h"
#include "swing_status.h"
#include "swing_task.h"

#define SWINGOPT_VERSION "swingopt 0.1"

enum { EXIT_OK = 0, EXIT_USAGE = 1, EXIT_TASK = 2, EXIT_IO = 3, EXIT_SOLVER = 4, EXIT_INTERNAL = 5 };

static void usage(FILE *f)
{
    fprintf(f,
            "usage: swingopt TASK_FILE -o HEADER [options]\n"
            "  -o HEADER          generated parameter header to write (atomically)\n"
            "  --solver NAME      builtin (default) or ipopt (if built with Ipopt)\n"
            "  --starts N         multi-start count (default: task 'starts', 64)\n"
            "  --seed S           multi-start seed (default: task 'seed', 1)\n"
            "  --threads T        worker threads (default 2; the result does not depend on it)\n"
            "  --n-ctrl N         override the task's control points per joint\n"
            "  --no-continuation  do not seed from nested smaller splines\n"
            "  --force            write the header even if the solver failed (exit status stays 4)\n"
            "  -q                 quiet: print errors only\n"
            "  --help, --version\n"
            "exit status: 0 ok, 1 usage, 2 task-file error, 3 I/O error,\n"
            "             4 solver failed / limits not met (header not written), 5 internal error\n");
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

static void progress_cb(void *ctx, int done, int total)
{
    (void)ctx;
    fprintf(stderr, "\r  multi-start %d/%d", done, total);
    if (done == total)
        fprintf(stderr, "\r%40s\r", "");
    fflush(stderr);
}

static const char *bound_str(int b)
{
    return b < 0 ? "ACTIVE lower bound tf_min" : (b > 0 ? "ACTIVE upper bound tf_max" : "interior");
}

int main(int argc, char **argv)
{
    const char *task_path = 0, *out_path = 0, *solver = "builtin";
    long starts = -1, seed = -1, threads = 2, n_ctrl = 0;
    int quiet = 0, force = 0, continuation = 1, i, st, ok, rc;
    swing_task task;
    swing_task_error terr;
    swing_opt_opts opts;
    swing_opt_result res;
    swing_header_input hin;
    char msg[512];
    void *work;
    FILE *tf;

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
            out_path = v;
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
            force = 1;
        } else if (!strcmp(a, "-q")) {
            quiet = 1;
        } else if (a[0] == '-' && a[1]) {
            fprintf(stderr, "swingopt: unknown or incomplete option '%s' (try --help)\n", a);
            return EXIT_USAGE;
        } else if (!task_path) {
            task_path = a;
        } else {
            fprintf(stderr, "swingopt: more than one task file given ('%s', '%s')\n", task_path, a);
            return EXIT_USAGE;
        }
    }
    if (!task_path || !out_path) {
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

    st = swing_task_load(task_path, &task, &terr);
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
    if (check_out_dir(out_path, msg, sizeof(msg)) != 0) {
        fprintf(stderr, "swingopt: %s\n", msg);
        return EXIT_IO;
    }

    swing_header_input_from_task(&task, &hin);
    if (swing_lqr_error_gain(task.lqr_q, task.lqr_r, hin.K) != SWING_STATUS_OK) {
        fprintf(stderr, "%s: lqr_q/lqr_r: the Riccati equation has no stabilising solution for "
                        "these weights\n", task_path);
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
    if (!quiet && isatty(2)) {
        opts.progress = progress_cb;
        opts.progress_ctx = 0;
    }
    work = malloc(swing_opt_memsize(&task, &opts));
    if (!work) {
        fprintf(stderr, "swingopt: out of memory\n");
        return EXIT_INTERNAL;
    }
    st = swing_opt_solve(&task, &opts, work, &res);
    free(work);
    if (st != SWING_STATUS_OK) {
        fprintf(stderr, "%s: tick_hz: the tick rate %d Hz gives no whole tick per spline segment "
                        "within [tf_min, tf_max] (or bad options): %s\n",
                task_path, task.tick_hz, swing_status_str(st));
        return st == SWING_STATUS_EINVAL ? EXIT_TASK : EXIT_INTERNAL;
    }

    ok = res.status == SWING_SQP_CONVERGED;
    if (task.tau_mode == SWING_TAU_HARD && res.verify.tau_margin_Nm < -1e-9)
        ok = 0;
    if (task.vel_mode != SWING_VEL_NONE && res.verify.qd_margin_rad_s < -1e-6)
        ok = 0;

    /* the header */
    memcpy(hin.ctrl, res.P, sizeof(hin.ctrl) < sizeof(res.P) ? sizeof(hin.ctrl) : sizeof(res.P));
    {
        int j, k;
        for (j = 0; j < 2; j++)
            for (k = 0; k < SWING_PARAMS_MAX_CTRL; k++)
                hin.ctrl[j][k] = k < res.n_ctrl ? res.P[j][k] : 0.0;
    }
    hin.n_ctrl = res.n_ctrl;
    hin.tf_s = res.tf_s;
    hin.ticks_per_seg = res.ticks_per_seg;
    snprintf(hin.tool_version, sizeof(hin.tool_version), "%s", SWINGOPT_VERSION);
    tf = fopen(task_path, "rb");
    if (tf) {
        static char buf[1 << 20];
        size_t n = fread(buf, 1, sizeof(buf), tf);
        fclose(tf);
        hin.input_hash = swing_header_hash64(buf, n);
    }
    snprintf(hin.summary, sizeof(hin.summary),
             "effort J = %.10g N^2 m^2 s at t_f = %.10g s (solver %s, %d starts, seed %lu)\n"
             "free-t_f optimum %.10g s (%s); cubic baseline J = %.10g at t_f = %.10g s\n"
             "worst torque margin %.3g N m, worst velocity margin %.3g rad/s (every tick + %d/seg)",
             res.J, res.tf_s, res.solver_name, res.stats.starts, opts.seed, res.tf_free_s,
             bound_str(res.tf_at_bound), res.baseline_J, res.baseline_tf_s,
             res.verify.tau_margin_Nm, res.verify.qd_margin_rad_s, SWING_OPT_VERIFY_PER_SEG);

    if (!quiet || !ok) {
        FILE *o = ok ? stdout : stderr;
        fprintf(o, "swingopt: task %s, n_ctrl %d, solver %s: %s\n", task.name, res.n_ctrl,
                res.solver_name, swing_sqp_status_str(res.status));
        fprintf(o, "  J* = %.6g N^2 m^2 s at t_f = %.6g s (%u ticks/segment at %d Hz)\n", res.J,
                res.tf_s, res.ticks_per_seg, task.tick_hz);
        fprintf(o, "  free-t_f optimum %.6g s: %s (bounds %g..%g s)\n", res.tf_free_s,
                bound_str(res.tf_at_bound), task.tf_min_s, task.tf_max_s);
        fprintf(o, "  best start: %d SQP iterations, KKT %.2g; solve time %.3f s (median start "
                   "%.2f ms)\n", res.iters, res.kkt, res.time_s,
                1e3 * res.stats.t_start_median_s);
        fprintf(o, "  multi-start: %d starts, %d converged, %d within 1%% of best; J median %.4g, "
                   "worst %.4g\n", res.stats.starts, res.stats.n_converged,
                res.stats.n_within_1pct, res.stats.J_median, res.stats.J_worst);
        fprintf(o, "  limits (every tick + %d points/segment): torque margin %.3g N m (peaks %.3f, "
                   "%.3f), velocity margin %.3g rad/s\n", SWING_OPT_VERIFY_PER_SEG,
                res.verify.tau_margin_Nm, res.verify.tau_peak_Nm[0], res.verify.tau_peak_Nm[1],
                res.verify.qd_margin_rad_s);
        if (res.tau_shrink_Nm > 0)
            fprintf(o, "  torque bound tightened internally by %.3g N m to hold between grid "
                       "points\n", res.tau_shrink_Nm);
        fprintf(o, "  baseline (cubic polynomial): J = %.6g at t_f = %.6g s -> saving %.1f %%\n",
                res.baseline_J, res.baseline_tf_s, 100.0 * (1.0 - res.J / res.baseline_J));
    }
    if (!ok && !force) {
        fprintf(stderr, "swingopt: %s: no header written (%s, max violation %.3g); "
                        "--force writes the best point anyway\n",
                out_path, swing_sqp_status_str(res.status), res.viol);
        return EXIT_SOLVER;
    }
    if (swing_header_write(out_path, &hin, msg, sizeof(msg)) != SWING_STATUS_OK) {
        fprintf(stderr, "swingopt: %s\n", msg);
        return EXIT_IO;
    }
    if (!quiet)
        printf("  wrote %s\n", out_path);
    rc = ok ? EXIT_OK : EXIT_SOLVER;
    return rc;
}
