/* test_header.c - the generated-header writer: deterministic text, exact round trip of every
 * real, range checks, and an atomic write that leaves an old header intact when writing fails.
 * "test_header --emit <path>" writes the sample header that tests/header_check.c compiles
 * under every scalar type (make header-compile-test, mk/input.mk). */
#include <dirent.h>
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include "swing_ctrl.h"
#include "swing_est.h"
#include "swing_estdesign.h"
#include "swing_header.h"
#include "swing_pset.h"
#include "swing_status.h"
#include "swing_test.h"

#define PI 3.14159265358979323846
#define N_VALS(n) (4 * (n) + 2 + 7 + 8 + 2 + 3 + 19) /* with a stop; + the v2 sections' reals */

/* Awkward but legal values: non-terminating binary fractions, -0, the Q16.16 extremes,
 * values at a Q16 rounding tie, tiny and large magnitudes. */
static void sample_input(swing_header_input *in)
{
    static const double j1[8] = {0.1, 1.0 / 3.0, PI, -PI / 8, 1e-7, -0.0, 32767.99998,
                                 -32768.0};
    static const double j2[8] = {2.5 / 65536.0, -2.5 / 65536.0, 0.30000000000000004, 123.456,
                                 -1e-300, 7.0, 2.0 / 3.0, -1.0 / 7.0};
    static const double K[2][4] = {{400.0, 0.0, 28.600699292150182, 0.0},
                                   {0.0, 400.0, 0.0, 28.600699292150182}};
    int i;
    memset(in, 0, sizeof *in);
    strcpy(in->name, "sample");
    strcpy(in->tool_version, "swingopt test */ /* ?\?/");
    in->input_hash = swing_header_hash64("q0 = 0 0 0 0\n", 13);
    in->n_ctrl = 8;
    for (i = 0; i < 8; i++) {
        in->ctrl[0][i] = j1[i];
        in->ctrl[1][i] = j2[i];
    }
    in->tick_hz = 1000;
    in->ticks_per_seg = 401;
    in->tf_s = 401.0 * 5.0 / 1000.0;
    in->model[0] = 0.1825;
    in->model[1] = 0.0625;
    in->model[2] = 0.04125;
    in->model[3] = 3.67875;
    in->model[4] = 1.22625;
    in->model[5] = 0.05;
    in->model[6] = 0.0;
    memcpy(in->K, K, sizeof K);
    in->tau_max_Nm[0] = 2.0;
    in->tau_max_Nm[1] = 3.5;
    in->err_max_rad = 0.5;
    in->meas_q_max_rad = 100.0;
    in->meas_qd_max_rad_s = 100.0;
    strcpy(in->summary, "J = 3.25 (baseline 11.468, saving 71.7 %)\n\nsolver: builtin, */ end");
}

/* The sample with a planned stop after t_f (format v2 section SWING_PARAMS_SEC_STOP): 6 points
 * per joint ending at rest (the last three equal to 1e-12: stored as one), the arm lighter
 * after t_f. */
static void sample_input_stop(swing_header_input *in)
{
    static double ctrl[2][SWING_PARAMS_MAX_CTRL] = {
        {1.0 / 3.0, 0.5, 0.7, 0.75, 0.75 + 1e-12, 0.75},
        {-0.1, -0.2, -0.25, -0.3, -0.3, -0.3 - 1e-12}};
    double after[7];
    int i;
    sample_input(in);
    for (i = 0; i < 7; i++)
        after[i] = in->model[i] * (i == 3 || i == 4 ? 0.7 : 1.0);
    CHECK_INT(swing_header_set_stop(in, 6, (const double(*)[SWING_PARAMS_MAX_CTRL])ctrl, 150u,
                                    after, 0, 0),
              SWING_STATUS_OK);
}

/* The estimator section (format v2 SWING_PARAMS_SEC_EST) as swingopt writes it for a task
 * with encoder_counts = 4096, encoder_bits = 16 (swing_estdesign_header). */
static void sample_add_est(swing_header_input *in)
{
    static swing_task t;
    swing_task_defaults(&t);
    t.encoder_counts = 4096;
    t.encoder_bits = 16;
    CHECK_INT(swing_estdesign_header(&t, in, 0, 0), SWING_STATUS_OK);
}

/* Values in swing_params field order, as the header must hold them. */
static int sample_values(const swing_header_input *in, double *v)
{
    int n = 0, i, j;
    for (j = 0; j < 2; j++)
        for (i = 0; i < in->n_ctrl; i++)
            v[n++] = in->ctrl[j][i];
    v[n++] = in->tf_s;
    if (in->sections & SWING_PARAMS_SEC_STOP) {
        for (j = 0; j < 2; j++)
            for (i = 0; i < in->stop.n_ctrl; i++)
                v[n++] = in->stop.ctrl[j][i];
        v[n++] = in->stop.tf_s;
    }
    for (i = 0; i < 7; i++)
        v[n++] = in->model[i];
    for (j = 0; j < 2; j++)
        for (i = 0; i < 4; i++)
            v[n++] = in->K[j][i];
    v[n++] = in->tau_max_Nm[0];
    v[n++] = in->tau_max_Nm[1];
    v[n++] = in->err_max_rad;
    v[n++] = in->meas_q_max_rad;
    v[n++] = in->meas_qd_max_rad_s;
    for (i = 0; i < 7; i++) /* format v2: stop.model (zero when absent), est.L, est.L_hold */
        v[n++] = (in->sections & SWING_PARAMS_SEC_STOP) ? in->stop.model[i] : 0.0;
    for (j = 0; j < 2; j++)
        for (i = 0; i < 3; i++)
            v[n++] = (in->sections & SWING_PARAMS_SEC_EST) ? in->est.L[j][i] : 0.0;
    for (j = 0; j < 2; j++)
        for (i = 0; i < 3; i++)
            v[n++] = (in->sections & SWING_PARAMS_SEC_EST) ? in->est.L_hold[j][i] : 0.0;
    return n;
}

static char *read_all(const char *path, size_t *len)
{
    FILE *fp = fopen(path, "rb");
    char *buf;
    long n;
    if (!fp)
        return NULL;
    fseek(fp, 0, SEEK_END);
    n = ftell(fp);
    fseek(fp, 0, SEEK_SET);
    buf = malloc((size_t)n + 1);
    if (buf && fread(buf, 1, (size_t)n, fp) != (size_t)n) {
        free(buf);
        buf = NULL;
    }
    fclose(fp);
    if (buf) {
        buf[n] = '\0';
        *len = (size_t)n;
    }
    return buf;
}

static int write_all(const char *path, const char *text)
{
    FILE *fp = fopen(path, "wb");
    int ok;
    if (!fp)
        return -1;
    ok = fputs(text, fp) >= 0;
    return fclose(fp) == 0 && ok ? 0 : -1;
}

static int count_entries(const char *dir)
{
    DIR *d = opendir(dir);
    struct dirent *de;
    int n = 0;
    if (!d)
        return -1;
    while ((de = readdir(d)) != NULL)
        if (strcmp(de->d_name, ".") && strcmp(de->d_name, ".."))
            n++;
    closedir(d);
    return n;
}

static int under_valgrind(void)
{
    const char *p = getenv("LD_PRELOAD");
    return p != NULL && strstr(p, "vgpreload") != NULL;
}

static char tmpdir[256];
static char render_buf[65536];

static void fnv_hashes_should_match_reference_vectors(void)
{
    /* published FNV-1a 64 test vectors */
    CHECK(swing_header_hash64("", 0) == 0xcbf29ce484222325u);
    CHECK(swing_header_hash64("a", 1) == 0xaf63dc4c8601ec8cu);
    CHECK(swing_header_hash64("foobar", 6) == 0x85944171f73967e8u);
}

static void render_should_be_deterministic_and_measurable(void)
{
    swing_header_input in;
    static char b2[65536];
    char msg[256], small[100];
    size_t len = 0, len2 = 0, need = 0;
    sample_input(&in);
    CHECK_INT(swing_header_render(&in, render_buf, sizeof render_buf, &len, msg, sizeof msg),
              SWING_STATUS_OK);
    CHECK_INT(swing_header_render(&in, b2, sizeof b2, &len2, msg, sizeof msg), SWING_STATUS_OK);
    CHECK(len > 1000 && len == len2 && memcmp(render_buf, b2, len) == 0);
    CHECK_INT(strlen(render_buf), len);
    CHECK_INT(swing_header_render(&in, NULL, 0, &need, msg, sizeof msg), SWING_STATUS_ENOMEM);
    CHECK_INT(need, len);
    CHECK_INT(swing_header_render(&in, small, sizeof small, &need, msg, sizeof msg),
              SWING_STATUS_ENOMEM);
    CHECK(small[0] == '\0' && strstr(msg, "too small") != NULL);
    CHECK_INT(swing_header_render(&in, b2, len, &need, msg, sizeof msg), SWING_STATUS_ENOMEM);
    CHECK_INT(swing_header_render(&in, b2, len + 1, &need, msg, sizeof msg), SWING_STATUS_OK);
}

static void header_should_be_self_describing(void)
{
    const char *t = render_buf;
    CHECK(strstr(t, "/* swing_gen_sample.h - swingopt parameter header for task \"sample\"") == t);
    CHECK(strstr(t, "DO NOT EDIT") != NULL);
    CHECK(strstr(t, "FNV-1a 64 = 0x") != NULL);
    CHECK(strstr(t, "#ifndef SWING_GEN_SAMPLE_H\n#define SWING_GEN_SAMPLE_H\n") != NULL);
    CHECK(strstr(t, "#include \"swing_params.h\"") != NULL);
    CHECK(strstr(t, "#define SWING_GEN_SAMPLE_N_CTRL 8\n") != NULL);
    CHECK(strstr(t, "static const swing_pval swing_gen_sample_traj[2 * SWING_GEN_SAMPLE_N_CTRL "
                    "+ 1] = {") != NULL);
    CHECK(strstr(t, "/* joint 1 control points") != NULL);
    CHECK(strstr(t, "/* joint 2 control points") != NULL);
    CHECK(strstr(t, "/* t_f [s]") != NULL);
    CHECK(strstr(t, "static const swing_params swing_gen_sample = {") != NULL);
    CHECK(strstr(t, "SWING_PVAL_CHECKSUM(0x") != NULL);
    CHECK(strstr(t, "J = 3.25 (baseline 11.468, saving 71.7 %)") != NULL);
    /* comment text cannot close or nest the comment, nor form a trigraph */
    CHECK(strstr(t, "swingopt test * / / * ? ?/") != NULL);
    CHECK(strstr(t, "solver: builtin, * / end") != NULL);
}

static void every_real_should_round_trip_exactly(void)
{
    swing_header_input in;
    double want[N_VALS(SWING_PARAMS_MAX_CTRL)];
    const char *p = render_buf;
    int n, k = 0, bad = 0;
    sample_input(&in);
    n = sample_values(&in, want);
    while ((p = strstr(p, "SWING_PVAL(")) != NULL) {
        char *end;
        double x;
        p += 11;
        if (*p == ')')
            continue;   /* the banner's "SWING_PVAL()" */
        x = strtod(p, &end);
        if (*end != ')' || k >= n || memcmp(&x, &want[k], sizeof x) != 0) {
            printf("  value %d: '%.30s' does not read back as %.17g\n", k, p, k < n ? want[k] : 0);
            bad++;
        }
        k++;
    }
    CHECK_INT(k, n);
    CHECK_INT(bad, 0);
    CHECK(strstr(render_buf, "SWING_PVAL(-0.0)") != NULL);   /* sign of zero kept */
    CHECK(strstr(render_buf, "SWING_PVAL(7.0)") != NULL);    /* integers stay double literals */
}

static void unstorable_values_should_be_refused_with_their_name(void)
{
    swing_header_input in;
    char msg[256];
    size_t len;
    sample_input(&in);
    in.K[0][1] = 40000.0;
    CHECK_INT(swing_header_render(&in, render_buf, sizeof render_buf, &len, msg, sizeof msg),
              SWING_STATUS_ERANGE);
    CHECK(strstr(msg, "K[0][1] = 40000 does not fit Q16.16") != NULL);
    sample_input(&in);
    in.ctrl[1][3] = 32767.999995;   /* rounds to 2^31: one step past the Q16.16 range */
    CHECK_INT(swing_header_render(&in, render_buf, sizeof render_buf, &len, msg, sizeof msg),
              SWING_STATUS_ERANGE);
    CHECK(strstr(msg, "ctrl[1][3]") != NULL);
    sample_input(&in);
    in.model[2] = (double)NAN;
    CHECK_INT(swing_header_render(&in, render_buf, sizeof render_buf, &len, msg, sizeof msg),
              SWING_STATUS_ENONFINITE);
    CHECK(strstr(msg, "model delta is not finite") != NULL);
    sample_input(&in);
    strcpy(in.name, "my-task");
    CHECK_INT(swing_header_render(&in, render_buf, sizeof render_buf, &len, msg, sizeof msg),
              SWING_STATUS_EINVAL);
    CHECK(strstr(msg, "not a C identifier") != NULL);
    sample_input(&in);
    in.n_ctrl = 33;
    CHECK_INT(swing_header_render(&in, render_buf, sizeof render_buf, &len, msg, sizeof msg),
              SWING_STATUS_ERANGE);
    sample_input(&in);
    in.tf_s = 2.0;   /* not 401 * 5 / 1000 */
    CHECK_INT(swing_header_render(&in, render_buf, sizeof render_buf, &len, msg, sizeof msg),
              SWING_STATUS_EINVAL);
    CHECK(strstr(msg, "tf_s = 2 is not ticks_per_seg") != NULL);
    /* leave render_buf holding the good sample for later tests */
    sample_input(&in);
    CHECK_INT(swing_header_render(&in, render_buf, sizeof render_buf, &len, msg, sizeof msg),
              SWING_STATUS_OK);
}

static void input_from_task_should_take_runtime_fields(void)
{
    swing_task t;
    swing_header_input in;
    swing_task_defaults(&t);
    strcpy(t.name, "shoulder");
    t.n_ctrl = 8;
    t.tau_sat_Nm[0] = 2.0;
    t.tau_sat_Nm[1] = 2.5;
    t.model.b_Nms[1] = 0.05;
    swing_header_input_from_task(&t, &in);
    CHECK(strcmp(in.name, "shoulder") == 0);
    CHECK_INT(in.tick_hz, 1000);
    CHECK_INT(in.n_ctrl, 8);
    /* Table 3.1: alpha = 0.01 + 0.01 + 0.5 * 0.0625 + 0.5 * (0.25 + 0.0625) */
    CHECK_NEAR(in.model[0], 0.2075, 1e-15);
    CHECK_NEAR(in.model[1], 0.0625, 1e-15);
    CHECK_NEAR(in.model[2], 0.04125, 1e-15);
    CHECK_NEAR(in.model[3], (0.125 + 0.25) * 9.81, 1e-14);
    CHECK_NEAR(in.model[4], 0.125 * 9.81, 1e-14);
    CHECK_NEAR(in.model[6], 0.05, 0.0);
    CHECK_NEAR(in.tau_max_Nm[1], 2.5, 0.0);
    CHECK_NEAR(in.err_max_rad, 0.5, 0.0);
    CHECK_NEAR(in.meas_q_max_rad, 100.0, 0.0);
    CHECK_NEAR(in.meas_qd_max_rad_s, 100.0, 0.0);
}

static void write_should_match_render_and_replace_atomically(void)
{
    swing_header_input in;
    char path[512], msg[256], *text;
    size_t len = 0;
    sample_input(&in);
    snprintf(path, sizeof path, "%s/swing_gen_sample.h", tmpdir);
    CHECK_INT(write_all(path, "/* old header */\n"), 0);
    CHECK_INT(swing_header_write(path, &in, msg, sizeof msg), SWING_STATUS_OK);
    text = read_all(path, &len);
    CHECK(text != NULL && strcmp(text, render_buf) == 0);
    free(text);
    CHECK_INT(swing_header_write(path, &in, msg, sizeof msg), SWING_STATUS_OK);
    text = read_all(path, &len);
    CHECK(text != NULL && strcmp(text, render_buf) == 0);   /* byte-identical on rerun */
    free(text);
    CHECK_INT(count_entries(tmpdir), 1);                     /* no temp file left behind */
}

static void failed_write_should_leave_old_header_intact(void)
{
    static const char *old = "/* old header: must survive */\n";
    swing_header_input in;
    struct rlimit saved, lim;
    char path[512], bad[600], msg[256], *text;
    size_t len = 0;
    int rc;

    sample_input(&in);
    snprintf(path, sizeof path, "%s/swing_gen_sample.h", tmpdir);
    CHECK_INT(write_all(path, old), 0);

    /* the file system refuses the bytes: RLIMIT_FSIZE makes write() fail with EFBIG */
    signal(SIGXFSZ, SIG_IGN);
    getrlimit(RLIMIT_FSIZE, &saved);
    lim = saved;
    lim.rlim_cur = 512;
    CHECK_INT(setrlimit(RLIMIT_FSIZE, &lim), 0);
    rc = swing_header_write(path, &in, msg, sizeof msg);
    setrlimit(RLIMIT_FSIZE, &saved);
    CHECK_INT(rc, SWING_STATUS_EIO);
    CHECK(strstr(msg, "left unchanged") != NULL && strstr(msg, "too large") != NULL);
    text = read_all(path, &len);
    CHECK(text != NULL && strcmp(text, old) == 0);
    free(text);
    CHECK_INT(count_entries(tmpdir), 1);

    /* no temporary file can be created (root ignores permissions; EMFILE stands in). Valgrind
     * emulates the descriptor limit after the kernel has created the file, which would leave an
     * empty temp behind that no real EMFILE leaves: skip this case there. */
    if (under_valgrind()) {
        printf("  skipped the EMFILE case under valgrind\n");
        goto not_a_folder;
    }
    getrlimit(RLIMIT_NOFILE, &saved);
    lim = saved;
    lim.rlim_cur = 3;
    CHECK_INT(setrlimit(RLIMIT_NOFILE, &lim), 0);
    rc = swing_header_write(path, &in, msg, sizeof msg);
    setrlimit(RLIMIT_NOFILE, &saved);
    CHECK_INT(rc, SWING_STATUS_EIO);
    CHECK(strstr(msg, "cannot create a temporary file") != NULL);
    text = read_all(path, &len);
    CHECK(text != NULL && strcmp(text, old) == 0);
    free(text);

not_a_folder:
    /* the target's folder is not a folder, or does not exist */
    snprintf(bad, sizeof bad, "%s/x.h", path);
    CHECK_INT(swing_header_write(bad, &in, msg, sizeof msg), SWING_STATUS_EIO);
    CHECK(strstr(msg, "Not a directory") != NULL);
    CHECK_INT(swing_header_write("/nonexistent-dir/x.h", &in, msg, sizeof msg), SWING_STATUS_EIO);
    CHECK(strstr(msg, "No such file or directory") != NULL);

    /* rename fails after a complete write: the target is a directory */
    snprintf(bad, sizeof bad, "%s/adir", tmpdir);
    CHECK_INT(mkdir(bad, 0755), 0);
    CHECK_INT(swing_header_write(bad, &in, msg, sizeof msg), SWING_STATUS_EIO);
    CHECK(strstr(msg, "cannot replace") != NULL);
    CHECK_INT(count_entries(tmpdir), 2);   /* old header + adir, no temp */
    rmdir(bad);

    /* a value that cannot be stored: nothing is touched */
    in.K[1][1] = 1e6;
    CHECK_INT(swing_header_write(path, &in, msg, sizeof msg), SWING_STATUS_ERANGE);
    text = read_all(path, &len);
    CHECK(text != NULL && strcmp(text, old) == 0);
    free(text);
    CHECK_INT(count_entries(tmpdir), 1);
}

/* Format v2 with a planned stop: the stop's points after t_f in traj[], the stop section in
 * the struct, every literal reads back, and the runtime accepts what the writer wrote (its
 * checksum over the same fields). The setter refuses a stop that does not end at rest. */
static void stop_section_should_render_and_init(void)
{
    static swing_header_input in;
    static swing_pval traj[SWING_PARAMS_MAX_TRAJ];
    static swing_params p;
    static swing_ctrl ctl;
    double want[N_VALS(SWING_PARAMS_MAX_CTRL)], bad_ctrl[2][SWING_PARAMS_MAX_CTRL] = {{0}};
    const char *t = render_buf;
    char msg[256];
    size_t len;
    int n, k = 0, bad = 0;
    sample_input_stop(&in);
    CHECK(in.sections == SWING_PARAMS_SEC_STOP);
    CHECK(in.stop.ctrl[0][4] == in.stop.ctrl[0][5] && in.stop.ctrl[1][3] == in.stop.ctrl[1][5]);
    CHECK_NEAR(in.stop.tf_s, 150.0 * 3.0 / 1000.0, 0.0);
    CHECK_INT(swing_header_render(&in, render_buf, sizeof render_buf, &len, msg, sizeof msg),
              SWING_STATUS_OK);
    CHECK(strstr(t, "#define SWING_GEN_SAMPLE_STOP_N_CTRL 6") != NULL);
    CHECK(strstr(t, "[2 * SWING_GEN_SAMPLE_N_CTRL + 1 + 2 * SWING_GEN_SAMPLE_STOP_N_CTRL + 1]"));
    CHECK(strstr(t, "1u, /* sections: SWING_PARAMS_SEC_STOP */") != NULL);
    CHECK(strstr(t, "{SWING_GEN_SAMPLE_STOP_N_CTRL, 150u, {") != NULL);
    n = sample_values(&in, want);
    while ((t = strstr(t, "SWING_PVAL(")) != NULL) {
        char *end;
        double x;
        t += 11;
        if (*t == ')')
            continue;
        x = strtod(t, &end);
        if (*end != ')' || k >= n || memcmp(&x, &want[k], sizeof x) != 0)
            bad++;
        k++;
    }
    CHECK_INT(k, n);
    CHECK_INT(bad, 0);
    CHECK_INT(swing_pset_build(&in, traj, &p), SWING_STATUS_OK);
    CHECK(p.sections == SWING_PARAMS_SEC_STOP && p.stop.n_ctrl == 6u && p.stop.ticks_per_seg == 150u);
    /* the sample's stop does not start at its motion's end state: the writer refuses it
     * (stop_continuity_should_be_checked), and so does the runtime's init; a continuous stop
     * inits there */
    CHECK_INT(swing_ctrl_init(&ctl, &p), SWING_STATUS_ERANGE);
    CHECK_INT(swing_ctrl_motion_ticks(&ctl), 0u);
    /* a stop that does not end at rest, or too short a spline: refused by the setter */
    bad_ctrl[0][5] = 0.1;
    CHECK_INT(swing_header_set_stop(&in, 6, (const double(*)[SWING_PARAMS_MAX_CTRL])bad_ctrl, 10u,
                                    in.model, msg, sizeof msg),
              SWING_STATUS_EINVAL);
    CHECK(strstr(msg, "must end at rest") != NULL);
    CHECK_INT(swing_header_set_stop(&in, 4, (const double(*)[SWING_PARAMS_MAX_CTRL])bad_ctrl, 10u,
                                    in.model, msg, sizeof msg),
              SWING_STATUS_ERANGE);
}

/* The writer's continuity check (issue 12): a stop built from the motion's end state (q, qd,
 * qdd at t_f, eq. 1.20-1.22 inverted: p1 = q - h^2 qdd / 6, p0,2 = p1 -+ h qd + h^2 qdd / 2)
 * passes; one point moved by 1e-6 rad, or the sample's unrelated stop, is refused by name. */
static void stop_continuity_should_be_checked(void)
{
    static swing_header_input in;
    double ctrl[2][SWING_PARAMS_MAX_CTRL] = {{0}}, dev[3], hm, hs;
    char msg[400];
    int j, i;
    sample_input(&in);
    /* a motion that ends moving: 8 smooth points per joint over 5 segments */
    for (j = 0; j < 2; j++)
        for (i = 0; i < 8; i++)
            in.ctrl[j][i] = (j ? -0.3 : 0.2) * i + 0.01 * i * i;
    CHECK_INT(swing_header_stop_continuity(&in, dev, msg, sizeof msg), SWING_STATUS_OK);
    CHECK(dev[0] == 0.0);   /* no stop section: nothing to check */
    hm = in.tf_s / 5.0;
    hs = 150.0 * 4.0 / 1000.0 / 4.0;   /* 7 points, 150 ticks per segment at 1 kHz */
    for (j = 0; j < 2; j++) {
        const double *p = &in.ctrl[j][5];
        const double q = (p[0] + 4.0 * p[1] + p[2]) / 6.0, qd = (p[2] - p[0]) / (2.0 * hm);
        const double qdd = (p[0] - 2.0 * p[1] + p[2]) / (hm * hm);
        ctrl[j][1] = q - hs * hs * qdd / 6.0;
        ctrl[j][0] = ctrl[j][1] - hs * qd + hs * hs * qdd / 2.0;
        ctrl[j][2] = ctrl[j][1] + hs * qd + hs * hs * qdd / 2.0;
        ctrl[j][3] = ctrl[j][2] + 0.05;
        ctrl[j][4] = ctrl[j][5] = ctrl[j][6] = ctrl[j][3] + 0.02;
    }
    CHECK_INT(swing_header_set_stop(&in, 7, (const double(*)[SWING_PARAMS_MAX_CTRL])ctrl, 150u,
                                    in.model, msg, sizeof msg),
              SWING_STATUS_OK);
    CHECK_INT(swing_header_stop_continuity(&in, dev, msg, sizeof msg), SWING_STATUS_OK);
    CHECK(dev[0] < 1e-14 && dev[1] < 1e-13 && dev[2] < 1e-11);
    {
        /* the runtime's init checks the same continuity (within its storage's rounding) */
        static swing_pval traj[SWING_PARAMS_MAX_TRAJ];
        static swing_params p;
        static swing_ctrl ctl;
        CHECK_INT(swing_pset_build(&in, traj, &p), SWING_STATUS_OK);
        CHECK_INT(swing_ctrl_init(&ctl, &p), SWING_STATUS_OK);
        CHECK_INT(swing_ctrl_motion_ticks(&ctl), 401u * 5u + 150u * 4u);
    }
    /* p0 of joint 2 moved by 1e-6 rad: q by 1.7e-7, qd by 1e-6 / (2 h), qdd by 1e-6 / h^2 */
    in.stop.ctrl[1][0] += 1e-6;
    CHECK_INT(swing_header_stop_continuity(&in, dev, msg, sizeof msg), SWING_STATUS_EINVAL);
    CHECK(strstr(msg, "joint 2 q at t_f") != NULL && strstr(msg, "does not continue") != NULL);
    CHECK_NEAR(dev[0], 1e-6 / 6.0, 1e-12);
    CHECK_NEAR(dev[1], 1e-6 / (2.0 * hs), 1e-10);
    CHECK_NEAR(dev[2], 1e-6 / (hs * hs), 1e-8);
    /* moved by less than the tolerance: accepted (1e-9 relative to the points) */
    in.stop.ctrl[1][0] -= 1e-6 - 1e-11;
    CHECK_INT(swing_header_stop_continuity(&in, 0, msg, sizeof msg), SWING_STATUS_OK);
    /* the same q and qd, a different qdd: named qdd */
    in.stop.ctrl[1][0] -= 1e-11;
    in.stop.ctrl[0][0] += 1e-5;
    in.stop.ctrl[0][2] += 1e-5;
    in.stop.ctrl[0][1] -= 1e-5 / 2.0;
    CHECK_INT(swing_header_stop_continuity(&in, dev, msg, sizeof msg), SWING_STATUS_EINVAL);
    CHECK(strstr(msg, "joint 1 qdd at t_f") != NULL);
    /* the sample's stop starts nowhere near the sample motion's end */
    sample_input_stop(&in);
    CHECK_INT(swing_header_stop_continuity(&in, 0, msg, sizeof msg), SWING_STATUS_EINVAL);
}

static int emit(const char *path)
{
    swing_header_input in;
    char msg[256];
    int rc;
    sample_input_stop(&in); /* format v2 with a stop and an estimator section: */
    sample_add_est(&in);    /* header_check compiles it */
    rc = swing_header_write(path, &in, msg, sizeof msg);
    printf("%s\n", msg);
    return rc == SWING_STATUS_OK ? 0 : 1;
}

/* Format v2 with the estimator section: rendered after the stop section, every literal reads
 * back, the checksum covers it (the runtime accepts the set, and refuses it with one gain
 * changed), and swing_est_init takes it from the set. A task without an encoder gets none. */
static void est_section_should_render_and_init(void)
{
    static swing_header_input in;
    static swing_pval traj[SWING_PARAMS_MAX_TRAJ];
    static swing_params p;
    static swing_ctrl ctl;
    static swing_est est;
    static swing_task t;
    double want[N_VALS(SWING_PARAMS_MAX_CTRL)];
    const char *tx = render_buf;
    char msg[256];
    size_t len;
    int n, k = 0, bad = 0;
    sample_input(&in);
    swing_task_defaults(&t);
    CHECK_INT(swing_estdesign_header(&t, &in, msg, sizeof msg), SWING_STATUS_OK);
    CHECK_INT(in.sections, 0u); /* encoder_counts = 0: no section */
    sample_add_est(&in);
    CHECK_INT(in.sections, SWING_PARAMS_SEC_EST);
    CHECK_INT(in.est.counts_per_turn, 4096u);
    CHECK_INT(in.est.counter_bits, 16u);
    CHECK_INT(in.est.glitch_counts, 68u); /* ceil(100 rad/s / (2 pi / 4096 * 1000 Hz)) + 2 */
    CHECK_INT(swing_header_render(&in, render_buf, sizeof render_buf, &len, msg, sizeof msg),
              SWING_STATUS_OK);
    CHECK(strstr(tx, "2u, /* sections: SWING_PARAMS_SEC_EST */") != NULL);
    CHECK(strstr(tx, "{4096u, 16u, 68u,") != NULL);
    n = sample_values(&in, want);
    while ((tx = strstr(tx, "SWING_PVAL(")) != NULL) {
        char *end;
        double x;
        tx += 11;
        if (*tx == ')')
            continue;
        x = strtod(tx, &end);
        if (*end != ')' || k >= n || memcmp(&x, &want[k], sizeof x) != 0)
            bad++;
        k++;
    }
    CHECK_INT(k, n);
    CHECK_INT(bad, 0);
    /* the runtime takes a motion without a stop only if it ends at rest (qd(t_f) = 0) */
    in.ctrl[0][7] = in.ctrl[0][5];
    in.ctrl[1][7] = in.ctrl[1][5];
    CHECK_INT(swing_pset_build(&in, traj, &p), SWING_STATUS_OK);
    CHECK_INT(swing_ctrl_init(&ctl, &p), SWING_STATUS_OK);
    CHECK_INT(swing_est_init(&est, &p), SWING_STATUS_OK);
    p.est.L_hold[0][1] = p.est.L[0][1];
    CHECK_INT(swing_ctrl_init(&ctl, &p), SWING_STATUS_ECHECKSUM);
}

int main(int argc, char **argv)
{
    char path[512];
    if (argc == 3 && strcmp(argv[1], "--emit") == 0)
        return emit(argv[2]);
    strcpy(tmpdir, "/tmp/swing_test_header.XXXXXX");
    if (!mkdtemp(tmpdir)) {
        printf("cannot create a temporary directory: %s\n", strerror(errno));
        return 1;
    }
    RUN(fnv_hashes_should_match_reference_vectors);
    RUN(render_should_be_deterministic_and_measurable);
    RUN(header_should_be_self_describing);
    RUN(every_real_should_round_trip_exactly);
    RUN(stop_section_should_render_and_init);
    RUN(est_section_should_render_and_init);
    RUN(stop_continuity_should_be_checked);
    RUN(unstorable_values_should_be_refused_with_their_name);
    RUN(input_from_task_should_take_runtime_fields);
    RUN(write_should_match_render_and_replace_atomically);
    RUN(failed_write_should_leave_old_header_intact);
    snprintf(path, sizeof path, "%s/swing_gen_sample.h", tmpdir);
    remove(path);
    rmdir(tmpdir);
    return TEST_SUMMARY();
}
