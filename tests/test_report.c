/* test_report.c - the run reports (swing_report.h): JSON fields and values, CSV column names and
 * row counts, SVG well-formedness, closed-loop run, atomic writing. */
#include <dirent.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "swing_header.h"
#include "swing_lqr.h"
#include "swing_opt.h"
#include "swing_report.h"
#include "swing_report_csv.h"
#include "swing_report_json.h"
#include "swing_report_svg.h"
#include "swing_status.h"
#include "swing_task.h"
#include "swing_test.h"

/* The nominal closed loop (same model in plant and controller) only sees the zero-order hold and
 * RK4 error: measured 1.1 mrad on shoulder; 10 mrad is far below the 0.5 rad watchdog and still
 * catches a broken reference or a wrong sign. */
#define TOL_SIL_NOMINAL_RAD 1e-2

static char tmpdir[64];
static swing_task task;
static swing_opt_opts opts;
static swing_opt_result res;
static swing_header_input hin;
static int have_solution;

/* ---- a small JSON reader: validates the whole text, records every number by its path --------- */

#define JMAX 512
typedef struct jnum_entry {
    char path[96];
    double v;
    int is_null;
} jnum_entry;
static jnum_entry jnums[JMAX];
static int njnums;

static void jskip(const char **p)
{
    while (**p == ' ' || **p == '\n' || **p == '\t' || **p == '\r')
        (*p)++;
}

static int jstring(const char **p, char *out, size_t cap)
{
    size_t n = 0;
    if (**p != '"')
        return -1;
    (*p)++;
    while (**p && **p != '"') {
        char c = **p;
        if ((unsigned char)c < 0x20)
            return -1;
        if (c == '\\') {
            (*p)++;
            if (!strchr("\"\\/bfnrtu", **p) || !**p)
                return -1;
            if (**p == 'u') {
                int i;
                for (i = 1; i <= 4; i++)
                    if (!strchr("0123456789abcdefABCDEF", (*p)[i]) || !(*p)[i])
                        return -1;
                *p += 4;
            }
            c = '?';
        }
        if (out && n + 1 < cap)
            out[n++] = c;
        (*p)++;
    }
    if (**p != '"')
        return -1;
    (*p)++;
    if (out)
        out[n] = '\0';
    return 0;
}

static void jrecord(const char *path, double v, int is_null)
{
    if (njnums < JMAX) {
        snprintf(jnums[njnums].path, sizeof(jnums[njnums].path), "%s", path);
        jnums[njnums].v = v;
        jnums[njnums].is_null = is_null;
        njnums++;
    }
}

static int jvalue(const char **p, const char *path, int depth)
{
    char sub[96], key[64];
    jskip(p);
    if (depth > 20)
        return -1;
    if (**p == '{') {
        (*p)++;
        jskip(p);
        if (**p == '}') {
            (*p)++;
            return 0;
        }
        for (;;) {
            jskip(p);
            if (jstring(p, key, sizeof(key)))
                return -1;
            jskip(p);
            if (**p != ':')
                return -1;
            (*p)++;
            snprintf(sub, sizeof(sub), "%s%s%s", path, path[0] ? "." : "", key);
            if (jvalue(p, sub, depth + 1))
                return -1;
            jskip(p);
            if (**p == ',') {
                (*p)++;
                continue;
            }
            if (**p != '}')
                return -1;
            (*p)++;
            return 0;
        }
    }
    if (**p == '[') {
        int i = 0;
        (*p)++;
        jskip(p);
        if (**p == ']') {
            (*p)++;
            return 0;
        }
        for (;; i++) {
            snprintf(sub, sizeof(sub), "%s[%d]", path, i);
            if (jvalue(p, sub, depth + 1))
                return -1;
            jskip(p);
            if (**p == ',') {
                (*p)++;
                continue;
            }
            if (**p != ']')
                return -1;
            (*p)++;
            return 0;
        }
    }
    if (**p == '"')
        return jstring(p, 0, 0);
    if (!strncmp(*p, "true", 4) || !strncmp(*p, "null", 4)) {
        if (**p == 'n')
            jrecord(path, 0, 1);
        *p += 4;
        return 0;
    }
    if (!strncmp(*p, "false", 5)) {
        *p += 5;
        return 0;
    }
    {
        /* JSON number grammar: -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)? */
        const char *s = *p;
        char *end;
        double v;
        if (*s == '-')
            s++;
        if (*s == '0')
            s++;
        else if (*s >= '1' && *s <= '9')
            while (*s >= '0' && *s <= '9')
                s++;
        else
            return -1;
        if (*s == '.') {
            s++;
            if (!(*s >= '0' && *s <= '9'))
                return -1;
            while (*s >= '0' && *s <= '9')
                s++;
        }
        if (*s == 'e' || *s == 'E') {
            s++;
            if (*s == '+' || *s == '-')
                s++;
            if (!(*s >= '0' && *s <= '9'))
                return -1;
            while (*s >= '0' && *s <= '9')
                s++;
        }
        v = strtod(*p, &end);
        if (end != s)
            return -1;
        jrecord(path, v, 0);
        *p = s;
        return 0;
    }
}

/* Parse a whole document; 0 if it is valid JSON with nothing after the value. */
static int jparse(const char *text)
{
    const char *p = text;
    njnums = 0;
    if (jvalue(&p, "", 0))
        return -1;
    jskip(&p);
    return *p ? -1 : 0;
}

static const jnum_entry *jget(const char *path)
{
    int i;
    for (i = 0; i < njnums; i++)
        if (!strcmp(jnums[i].path, path))
            return &jnums[i];
    return 0;
}

static double jval(const char *path)
{
    const jnum_entry *e = jget(path);
    if (!e)
        printf("  JSON number '%s' missing\n", path);
    return e && !e->is_null ? e->v : (double)NAN;
}

/* ---- files ---------------------------------------------------------------------------------------- */

static char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    char *buf;
    long n;
    if (!f)
        return 0;
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    fseek(f, 0, SEEK_SET);
    buf = malloc((size_t)n + 1);
    if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) {
        free(buf);
        buf = 0;
    }
    fclose(f);
    if (buf) {
        buf[n] = '\0';
        if (len)
            *len = (size_t)n;
    }
    return buf;
}

static void tpath(char *buf, size_t cap, const char *name)
{
    snprintf(buf, cap, "%s/%s", tmpdir, name);
}

/* Files in tmpdir whose name contains ".tmp" (a leftover of an atomic write). */
static int count_temps(const char *dir)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    int n = 0;
    if (!d)
        return -1;
    while ((e = readdir(d)) != 0)
        if (strstr(e->d_name, ".tmp"))
            n++;
    closedir(d);
    return n;
}

static int count_lines(const char *text)
{
    int n = 0;
    for (; *text; text++)
        if (*text == '\n')
            n++;
    return n;
}

static void solve_shoulder(void)
{
    swing_task_error e;
    void *work;
    have_solution = 0;
    if (swing_task_load("tasks/shoulder.task", &task, &e) != SWING_STATUS_OK) {
        printf("  cannot load tasks/shoulder.task (run from the repository root)\n");
        return;
    }
    swing_opt_defaults(&task, &opts);
    opts.starts = 4;      /* a few starts: the report needs a solution, not the best one */
    opts.threads = 1;
    work = malloc(swing_opt_memsize(&task, &opts));
    if (!work || swing_opt_solve(&task, &opts, work, &res) != SWING_STATUS_OK) {
        free(work);
        return;
    }
    free(work);
    swing_header_input_from_task(&task, &hin);
    swing_lqr_error_gain(task.lqr_q, task.lqr_r, hin.K);
    {
        int j, k;
        for (j = 0; j < 2; j++)
            for (k = 0; k < SWING_PARAMS_MAX_CTRL; k++)
                hin.ctrl[j][k] = k < res.n_ctrl ? res.P[j][k] : 0.0;
    }
    hin.n_ctrl = res.n_ctrl;
    hin.tf_s = res.tf_s;
    hin.ticks_per_seg = res.ticks_per_seg;
    have_solution = 1;
}

/* ---- tests -------------------------------------------------------------------------------------- */

static void json_should_hold_the_result_values(void)
{
    swing_report_run run;
    swing_report_sil_sum sum;
    char path[128], msg[256];
    char *text;
    CHECK(have_solution);
    if (!have_solution)
        return;
    memset(&run, 0, sizeof(run));
    memset(&sum, 0, sizeof(sum));
    sum.ticks = 1234;
    sum.err_peak_rad = 0.125;
    sum.fault_tick = -1;
    run.tool_version = "swingopt test";
    run.task_path = "tasks/\"odd\\name\".task";   /* must come out escaped */
    run.input_hash = 0x0123456789abcdefULL;
    run.task = &task;
    run.opts = &opts;
    run.res = &res;
    run.ok = 1;
    run.sil = &sum;
    tpath(path, sizeof(path), "run.json");
    CHECK_INT(swing_report_write_json(path, &run, msg, sizeof(msg)), SWING_STATUS_OK);
    text = slurp(path, 0);
    CHECK(text != 0);
    if (!text)
        return;
    CHECK_INT(jparse(text), 0);
    /* %.17g round-trips: the values read back are the struct's, bit for bit */
    CHECK(jval("J_N2m2s") == res.J);
    CHECK(jval("tf_s") == res.tf_s);
    CHECK(jval("tf_free_s") == res.tf_free_s);
    CHECK_INT(jval("n_ctrl"), res.n_ctrl);
    CHECK_INT(jval("ticks_per_seg"), res.ticks_per_seg);
    CHECK_INT(jval("tick_hz"), task.tick_hz);
    CHECK_INT(jval("task.tick_hz"), task.tick_hz);
    CHECK(jval("baseline.J_N2m2s") == res.baseline_J);
    CHECK(jval("baseline.tf_s") == res.baseline_tf_s);
    CHECK_NEAR(jval("baseline.saving_pct"), 100.0 * (1.0 - res.J / res.baseline_J), 1e-12);
    CHECK_INT(jval("solver.iterations"), res.iters);
    CHECK(jval("solver.kkt") == res.kkt);
    CHECK(jval("solver.solve_time_s") == res.time_s);
    CHECK_INT(jval("solver.seed"), opts.seed);
    CHECK_INT(jval("solver.starts"), opts.starts);
    CHECK(jval("margins.tau_margin_Nm") == res.verify.tau_margin_Nm);
    CHECK(jval("margins.qd_margin_rad_s") == res.verify.qd_margin_rad_s);
    CHECK(jval("margins.tau_peak_Nm[1]") == res.verify.tau_peak_Nm[1]);
    CHECK_INT(jval("multistart.starts"), res.stats.starts);
    CHECK_INT(jval("multistart.converged"), res.stats.n_converged);
    CHECK_INT(jval("multistart.within_1pct"), res.stats.n_within_1pct);
    CHECK(jval("multistart.J_median") == res.stats.J_median);
    CHECK(jval("multistart.J_worst") == res.stats.J_worst);
    CHECK_INT(jval("closed_loop.ticks"), 1234);
    CHECK(jval("closed_loop.err_peak_rad") == 0.125);
    CHECK(jval("control_points_rad[1][3]") == res.P[1][3]);
    CHECK(jget("control_points_rad[0][" "7]") != 0);
    CHECK(strstr(text, "\"tasks/\\\"odd\\\\name\\\".task\"") != 0);
    CHECK(strstr(text, "\"input_hash_fnv1a64\": \"0x0123456789abcdef\"") != 0);
    CHECK(strstr(text, "\"tf_bound\": \"") != 0);
    CHECK(strstr(text, "\"ok\": true") != 0);
    free(text);
}

static void json_should_write_null_for_an_unbounded_margin(void)
{
    swing_report_run run;
    swing_opt_result r2;
    char path[128], msg[256];
    char *text;
    if (!have_solution)
        return;
    r2 = res;
    r2.verify.qd_margin_rad_s = (double)INFINITY;   /* no velocity bound: swing_problem_verify's +inf */
    r2.kkt = (double)NAN;
    memset(&run, 0, sizeof(run));
    run.task = &task;
    run.opts = &opts;
    run.res = &r2;
    tpath(path, sizeof(path), "inf.json");
    CHECK_INT(swing_report_write_json(path, &run, msg, sizeof(msg)), SWING_STATUS_OK);
    text = slurp(path, 0);
    CHECK(text != 0);
    if (!text)
        return;
    CHECK_INT(jparse(text), 0);
    CHECK(jget("margins.qd_margin_rad_s") && jget("margins.qd_margin_rad_s")->is_null);
    CHECK(jget("solver.kkt") && jget("solver.kkt")->is_null);
    CHECK(strstr(text, "inf") == 0 && strstr(text, "nan") == 0);
    CHECK(jget("closed_loop.ticks") == 0);   /* no SIL section without a SIL run */
    free(text);
}

static void json_should_pass_python_json_tool_when_available(void)
{
    char cmd[512];
    if (system("command -v python3 >/dev/null 2>&1") != 0) {
        printf("  (python3 not found: skipped)\n");
        return;
    }
    snprintf(cmd, sizeof(cmd),
             "python3 -m json.tool %s/run.json >/dev/null && python3 -m json.tool %s/inf.json "
             ">/dev/null", tmpdir, tmpdir);
    CHECK_INT(system(cmd), 0);
}

static void json_parser_should_reject_broken_json(void)
{
    /* the test's own checker must be able to fail */
    CHECK(jparse("{\"a\": 1,}") != 0);
    CHECK(jparse("{\"a\": inf}") != 0);
    CHECK(jparse("{\"a\": 01}") != 0);
    CHECK(jparse("{\"a\": [1, 2]") != 0);
    CHECK(jparse("{\"a\": [1, 2]} x") != 0);
    CHECK(jparse("{\"a\": [1, -2.5e-3], \"b\": {\"c\": null}}") == 0);
}

static void traj_csv_should_name_units_and_have_one_row_per_sample(void)
{
    enum { N = 101 };
    static swing_report_traj_pt pts[N];
    char path[128], msg[256], *text, *line2;
    double v[9];
    if (!have_solution)
        return;
    CHECK_INT(swing_report_traj(&task, &res, N, pts), SWING_STATUS_OK);
    CHECK(pts[0].t_s == 0.0);
    CHECK(pts[N - 1].t_s == res.tf_s);
    /* the trajectory meets the task's boundary states (1e-9: spline elimination is exact) */
    CHECK_NEAR(pts[0].q_rad[0], task.q0[0], 1e-9);
    CHECK_NEAR(pts[N - 1].q_rad[0], task.qf[0], 1e-9);
    CHECK_NEAR(pts[N - 1].qd_rad_s[1], task.qf[3], 1e-9);
    tpath(path, sizeof(path), "traj.csv");
    CHECK_INT(swing_report_write_traj_csv(path, pts, N, msg, sizeof(msg)), SWING_STATUS_OK);
    text = slurp(path, 0);
    CHECK(text != 0);
    if (!text)
        return;
    {
        static const char head[] = "t_s,q1_rad,q2_rad,qd1_rad_s,qd2_rad_s,qdd1_rad_s2,qdd2_rad_s2,"
                                   "tau1_Nm,tau2_Nm\n";
        CHECK(!strncmp(text, head, sizeof(head) - 1));
    }
    CHECK_INT(count_lines(text), N + 1);
    line2 = strchr(text, '\n');
    CHECK(line2 != 0);
    if (line2) {
        line2 = strchr(line2 + 1, '\n') + 1;   /* row 2 = pts[1] */
        CHECK_INT(sscanf(line2, "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2],
                         &v[3], &v[4], &v[5], &v[6], &v[7], &v[8]), 9);
        CHECK(v[0] == pts[1].t_s);
        CHECK(v[1] == pts[1].q_rad[0]);
        CHECK(v[4] == pts[1].qd_rad_s[1]);
        CHECK(v[5] == pts[1].qdd_rad_s2[0]);
        CHECK(v[8] == pts[1].tau_Nm[1]);
    }
    free(text);
}

static void sil_should_track_and_write_one_row_per_tick(void)
{
    swing_report_sil_pt *pts;
    swing_report_sil_sum sum;
    char path[128], msg[256], *text;
    int n = 0;
    if (!have_solution)
        return;
    CHECK_INT(swing_report_sil_len(&hin, &n), SWING_STATUS_OK);
    /* t_f in ticks, a tail of >= 1 tick, the hold */
    CHECK(n > (int)(res.tf_s * task.tick_hz) + (int)(SWING_REPORT_SIL_HOLD_S * task.tick_hz));
    pts = malloc((size_t)n * sizeof(*pts));
    CHECK(pts != 0);
    if (!pts)
        return;
    CHECK_INT(swing_report_sil(&hin, &task, n, pts, &sum), SWING_STATUS_OK);
    CHECK_INT(sum.ticks, n);
    CHECK_INT(sum.tf_ticks, (int)(res.ticks_per_seg * (uint32_t)(res.n_ctrl - 3)));
    CHECK(sum.err_peak_tf_rad < TOL_SIL_NOMINAL_RAD);
    CHECK_INT(sum.faults, 0);
    CHECK_INT(sum.fault_tick, -1);
    CHECK_INT(sum.final_status, SWING_STATUS_DONE);
    CHECK(pts[0].t_s == 0.0);
    CHECK_NEAR(pts[0].q_rad[0], task.q0[0], 0.0);
    CHECK_NEAR(pts[n - 1].q_rad[0], task.qf[0], TOL_SIL_NOMINAL_RAD);
    tpath(path, sizeof(path), "sil.csv");
    CHECK_INT(swing_report_write_sil_csv(path, pts, n, msg, sizeof(msg)), SWING_STATUS_OK);
    text = slurp(path, 0);
    CHECK(text != 0);
    if (text) {
        static const char head[] = "t_s,q1_des_rad,q2_des_rad,qd1_des_rad_s,qd2_des_rad_s,"
                                   "q1_rad,q2_rad,qd1_rad_s,qd2_rad_s,tau1_cmd_Nm,tau2_cmd_Nm,"
                                   "err1_rad,err2_rad,status\n";
        CHECK(!strncmp(text, head, sizeof(head) - 1));
        CHECK_INT(count_lines(text), n + 1);
        free(text);
    }
    tpath(path, sizeof(path), "sil.svg");
    CHECK_INT(swing_report_svg_sil(path, &task, pts, n, res.tf_s, msg, sizeof(msg)),
              SWING_STATUS_OK);
    free(pts);
}

/* Tags balance (a stack of names), one root <svg>, nothing after it. */
static int svg_well_formed(const char *s)
{
    char stack[32][32];
    int depth = 0, roots = 0;
    const char *p = s;
    if (strncmp(p, "<?xml", 5))
        return -1;
    p = strstr(p, "?>");
    if (!p)
        return -2;
    p += 2;
    while ((p = strchr(p, '<')) != 0) {
        const char *end = strchr(p, '>');
        char name[32];
        size_t n = 0;
        int closing = p[1] == '/';
        const char *q = p + 1 + closing;
        if (!end)
            return -3;
        while ((*q >= 'a' && *q <= 'z') || (*q >= 'A' && *q <= 'Z') || *q == '_')
            if (n + 1 < sizeof(name))
                name[n++] = *q++;
            else
                q++;
        name[n] = '\0';
        if (!n)
            return -4;
        /* quotes balanced inside the tag */
        {
            int quotes = 0;
            const char *c;
            for (c = p; c < end; c++)
                quotes += *c == '"';
            if (quotes % 2)
                return -5;
        }
        if (closing) {
            if (depth == 0 || strcmp(stack[depth - 1], name))
                return -6;
            depth--;
        } else if (end[-1] != '/') {
            if (depth == 0) {
                if (strcmp(name, "svg"))
                    return -7;
                roots++;
            }
            if (depth >= 32)
                return -8;
            snprintf(stack[depth++], sizeof(stack[0]), "%s", name);
        }
        p = end + 1;
    }
    return depth == 0 && roots == 1 ? 0 : -9;
}

static void svg_figures_should_be_well_formed(void)
{
    enum { N = 301 };
    static swing_report_traj_pt pts[N];
    static const char *names[] = {"traj.svg", "baseline.svg", "arm.svg", "sil.svg", "sweep.svg"};
    static const char *must[] = {"time t [s]", "motion time t_f [s]", "x [m]", "tracking", "n_ctrl"};
    swing_report_sweep_row rows[3];
    char path[128], msg[256], *text;
    int i;
    if (!have_solution)
        return;
    CHECK_INT(swing_report_traj(&task, &res, N, pts), SWING_STATUS_OK);
    tpath(path, sizeof(path), "traj.svg");
    CHECK_INT(swing_report_svg_traj(path, &task, pts, N, msg, sizeof(msg)), SWING_STATUS_OK);
    tpath(path, sizeof(path), "baseline.svg");
    CHECK_INT(swing_report_svg_baseline(path, &task, &res, msg, sizeof(msg)), SWING_STATUS_OK);
    tpath(path, sizeof(path), "arm.svg");
    CHECK_INT(swing_report_svg_arm(path, &task, pts, N, msg, sizeof(msg)), SWING_STATUS_OK);
    memset(rows, 0, sizeof(rows));
    for (i = 0; i < 3; i++) {
        rows[i].n_ctrl = 7 + i;
        rows[i].J = 3.0 / (i + 1);
        rows[i].time_s = 0.1 * (i + 1);
        rows[i].ok = i > 0;
        rows[i].tf_at_bound = i == 2;
    }
    tpath(path, sizeof(path), "sweep.svg");
    CHECK_INT(swing_report_svg_sweep(path, &task, rows, 3, 11.5, msg, sizeof(msg)),
              SWING_STATUS_OK);
    for (i = 0; i < 5; i++) {
        int wf;
        tpath(path, sizeof(path), names[i]);
        text = slurp(path, 0);
        CHECK(text != 0);
        if (!text)
            continue;
        wf = svg_well_formed(text);
        if (wf)
            printf("  %s: not well formed (%d)\n", names[i], wf);
        CHECK_INT(wf, 0);
        CHECK(strstr(text, "viewBox=") != 0);
        CHECK(strstr(text, must[i]) != 0 || strstr(text, "Tracking") != 0);
        CHECK(strstr(text, "nan") == 0 && strstr(text, "inf\"") == 0);
        free(text);
    }
    CHECK(svg_well_formed("<?xml version=\"1.0\"?><svg><g></svg></g>") != 0);
}

static void sweep_files_should_have_one_row_per_count(void)
{
    swing_report_sweep_row rows[4];
    char path[128], msg[256], *text;
    int i;
    memset(rows, 0, sizeof(rows));
    for (i = 0; i < 4; i++) {
        rows[i].n_ctrl = 5 + i;
        rows[i].J = 1.0 + i;
        rows[i].qd_margin_rad_s = (double)INFINITY;
    }
    if (!have_solution)
        return;
    tpath(path, sizeof(path), "sweep.json");
    CHECK_INT(swing_report_write_sweep_json(path, "t", &task, &opts, rows, 4, msg, sizeof(msg)),
              SWING_STATUS_OK);
    text = slurp(path, 0);
    CHECK(text && jparse(text) == 0);
    CHECK_INT(jval("sweep[3].n_ctrl"), 8);
    CHECK(jval("sweep[2].J_N2m2s") == 3.0);
    CHECK(jget("sweep[4].n_ctrl") == 0);
    free(text);
    tpath(path, sizeof(path), "sweep.csv");
    CHECK_INT(swing_report_write_sweep_csv(path, rows, 4, msg, sizeof(msg)), SWING_STATUS_OK);
    text = slurp(path, 0);
    CHECK(text != 0);
    if (text) {
        CHECK(!strncmp(text, "n_ctrl,J_N2m2s,tf_s,", 20));
        CHECK_INT(count_lines(text), 5);
        free(text);
    }
}

static void writers_should_replace_atomically_and_leave_no_temp(void)
{
    static swing_report_traj_pt pts[3];
    char path[128], bad[160], msg[256], *text;
    FILE *f;
    int i;
    memset(pts, 0, sizeof(pts));
    for (i = 0; i < 3; i++)
        pts[i].t_s = i;
    /* over an existing file: replaced whole */
    tpath(path, sizeof(path), "replace.csv");
    f = fopen(path, "w");
    CHECK(f != 0);
    if (f) {
        fputs("old content that is longer than nothing\n", f);
        fclose(f);
    }
    CHECK_INT(swing_report_write_traj_csv(path, pts, 3, msg, sizeof(msg)), SWING_STATUS_OK);
    text = slurp(path, 0);
    CHECK(text && !strncmp(text, "t_s,", 4) && !strstr(text, "old content"));
    CHECK(text && count_lines(text) == 4);
    free(text);
    CHECK_INT(count_temps(tmpdir), 0);
    /* folder missing: EIO, message names the file, nothing created */
    snprintf(bad, sizeof(bad), "%s/no/such/dir/x.csv", tmpdir);
    msg[0] = '\0';
    CHECK_INT(swing_report_write_traj_csv(bad, pts, 3, msg, sizeof(msg)), SWING_STATUS_EIO);
    CHECK(strstr(msg, "x.csv") != 0);
    /* the target is a folder: the final rename fails, the temp file is removed */
    tpath(bad, sizeof(bad), "afolder");
    CHECK_INT(mkdir(bad, 0755), 0);
    CHECK_INT(swing_report_write_traj_csv(bad, pts, 3, msg, sizeof(msg)), SWING_STATUS_EIO);
    CHECK_INT(count_temps(tmpdir), 0);
    CHECK_INT(rmdir(bad), 0);
    /* the original survives a failed write */
    CHECK_INT(swing_report_write_traj_csv(path, pts, 0, msg, sizeof(msg)), SWING_STATUS_EINVAL);
    text = slurp(path, 0);
    CHECK(text && count_lines(text) == 4);
    free(text);
}

int main(void)
{
    char cmd[128];
    snprintf(tmpdir, sizeof(tmpdir), "/tmp/swing_test_report.XXXXXX");
    if (!mkdtemp(tmpdir)) {
        printf("cannot create a temporary folder\n");
        return 1;
    }
    solve_shoulder();
    RUN(json_parser_should_reject_broken_json);
    RUN(json_should_hold_the_result_values);
    RUN(json_should_write_null_for_an_unbounded_margin);
    RUN(json_should_pass_python_json_tool_when_available);
    RUN(traj_csv_should_name_units_and_have_one_row_per_sample);
    RUN(sil_should_track_and_write_one_row_per_tick);
    RUN(svg_figures_should_be_well_formed);
    RUN(sweep_files_should_have_one_row_per_count);
    RUN(writers_should_replace_atomically_and_leave_no_temp);
    snprintf(cmd, sizeof(cmd), "rm -rf '%s'", tmpdir);
    if (system(cmd) != 0)
        printf("  could not remove %s\n", tmpdir);
    return TEST_SUMMARY();
}
