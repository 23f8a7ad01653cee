/* test_task.c - the task-file parser: both shipped tasks, defaults, expressions, and every error
 * class with the line, key and message it must report. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "swing_status.h"
#include "swing_task.h"
#include "swing_test.h"

#define PI 3.14159265358979323846
/* Expressions are evaluated in double, in the order written: exact to the last bit here. */
#define TOL_EXACT 0.0

static const char *MIN_TASK = "q0 = 0 0 0 0\nqf = 1 0 0 0\nn_ctrl = 6\n";

static int parse_str(const char *text, swing_task *t, swing_task_error *e)
{
    return swing_task_parse(text, strlen(text), "dir/t.task", t, e);
}

/* Parse text that must fail; check line, key and a message substring. */
static void expect_error(const char *text, size_t len, int line, const char *key,
                         const char *substr, int src_line)
{
    swing_task t;
    swing_task_error e;
    int rc = swing_task_parse(text, len, "dir/bad.task", &t, &e);
    swing_test_checks++;
    if (rc != SWING_STATUS_EPARSE || e.line != line || strcmp(e.key, key) != 0 ||
        strstr(e.msg, substr) == NULL || strcmp(e.file, "dir/bad.task") != 0) {
        swing_test_failures++;
        printf("%s:%d: got rc %d, %s:%d: '%s': %s\n   expected line %d, key '%s', msg ~ '%s'\n",
               __FILE__, src_line, rc, e.file, e.line, e.key, e.msg, line, key, substr);
    }
}
#define EXPECT_ERR(text, line, key, substr) \
    expect_error(text, strlen(text), line, key, substr, __LINE__)

static void shoulder_task_should_parse_as_report_section_3_2(void)
{
    swing_task t;
    swing_task_error e;
    int rc = swing_task_load("tasks/shoulder.task", &t, &e);
    if (rc)
        printf("  %s:%d: %s: %s\n", e.file, e.line, e.key, e.msg);
    CHECK_INT(rc, SWING_STATUS_OK);
    CHECK(strcmp(t.name, "shoulder") == 0);
    CHECK_NEAR(t.q0[0], 0.0, TOL_EXACT);
    CHECK_NEAR(t.qf[0], PI / 2, TOL_EXACT);
    CHECK_NEAR(t.qf[1], 0.0, TOL_EXACT);
    CHECK_INT(t.n_ctrl, 8);
    CHECK_NEAR(t.tf_guess_s, 2.0, TOL_EXACT);
    CHECK_NEAR(t.tf_min_s, 0.1, TOL_EXACT);
    CHECK_NEAR(t.tf_max_s, 30.0, TOL_EXACT);
    CHECK_INT(t.tau_mode, SWING_TAU_HARD);
    CHECK_NEAR(t.tau_max_Nm[0], 2.0, TOL_EXACT);
    CHECK_NEAR(t.tau_max_Nm[1], 2.0, TOL_EXACT);
    CHECK_INT(t.vel_mode, SWING_VEL_HULL);
    CHECK_NEAR(t.qd_max_rad_s[1], 5.0, TOL_EXACT);
    CHECK_NEAR(t.tau_sat_Nm[0], 2.0, TOL_EXACT);   /* defaults to tau_max */
    CHECK_NEAR(t.model.I_kgm2[1], 0.01, TOL_EXACT);
    CHECK_NEAR(t.model.g_m_s2, 9.81, TOL_EXACT);
}

static void throw_task_should_parse_as_report_section_3_3(void)
{
    swing_task t;
    swing_task_error e;
    int rc = swing_task_load("tasks/throw.task", &t, &e);
    if (rc)
        printf("  %s:%d: %s: %s\n", e.file, e.line, e.key, e.msg);
    CHECK_INT(rc, SWING_STATUS_OK);
    CHECK(strcmp(t.name, "throw") == 0);
    CHECK_NEAR(t.q0[0], 3 * PI / 4, TOL_EXACT);
    CHECK_NEAR(t.q0[1], 0.0, TOL_EXACT);
    CHECK_NEAR(t.qf[0], 3 * PI / 8, TOL_EXACT);
    CHECK_NEAR(t.qf[1], -PI / 8, TOL_EXACT);
    CHECK_NEAR(t.qf[2], -3.0, TOL_EXACT);
    CHECK_NEAR(t.qf[3], -6.0, TOL_EXACT);
    CHECK_INT(t.n_ctrl, 8);
    CHECK_INT(t.tau_mode, SWING_TAU_HARD);
    CHECK_NEAR(t.tau_max_Nm[0], 3.5, TOL_EXACT);
    CHECK_INT(t.vel_mode, SWING_VEL_NONE);
    CHECK_NEAR(t.tau_sat_Nm[1], 3.5, TOL_EXACT);
}

static void omitted_keys_should_take_documented_defaults(void)
{
    swing_task t;
    swing_task_error e;
    CHECK_INT(parse_str(MIN_TASK, &t, &e), SWING_STATUS_OK);
    CHECK(strcmp(t.name, "t") == 0);
    CHECK_NEAR(t.model.m_kg[0], 0.5, TOL_EXACT);
    CHECK_NEAR(t.model.l_m[1], 0.5, TOL_EXACT);
    CHECK_NEAR(t.model.r_m[0], 0.25, TOL_EXACT);
    CHECK_NEAR(t.model.I_kgm2[0], 0.01, TOL_EXACT);
    CHECK_NEAR(t.model.b_Nms[0], 0.0, TOL_EXACT);
    CHECK_NEAR(t.model.g_m_s2, 9.81, TOL_EXACT);
    CHECK_NEAR(t.tf_guess_s, 2.0, TOL_EXACT);
    CHECK_NEAR(t.tf_min_s, 0.1, TOL_EXACT);
    CHECK_NEAR(t.tf_max_s, 30.0, TOL_EXACT);
    CHECK_INT(t.tau_mode, SWING_TAU_NONE);
    CHECK_NEAR(t.tau_weight, 100.0, TOL_EXACT);
    CHECK_INT(t.tau_points, 10);
    CHECK_INT(t.vel_mode, SWING_VEL_NONE);
    CHECK_NEAR(t.lqr_q[0], 810000.0, TOL_EXACT);
    CHECK_NEAR(t.lqr_q[3], 1800.0, TOL_EXACT);
    CHECK_NEAR(t.lqr_r[1], 1.0, TOL_EXACT);
    CHECK_INT(t.tick_hz, 1000);
    CHECK_NEAR(t.tau_sat_Nm[0], 100.0, TOL_EXACT);
    CHECK_NEAR(t.watchdog_rad, 0.5, TOL_EXACT);
    CHECK_INT(t.starts, 96);
    CHECK_INT(t.seed, 1);
}

static void every_key_should_be_settable(void)
{
    const char *text =
        "m1=1\nm2=2\nl1=3\nl2=4\nr1=0\nr2=0.5\nI1=0.1\nI2=0\nb1=0.05\nb2=0.06\ng=0\n"
        "q0 = 1 2 3 4\nqf = 5 6 7 8\nn_ctrl = 32\ntf_guess = 3\ntf_min = 1\ntf_max = 4\n"
        "tau_max = 7 8\ntau_mode = soft\ntau_weight = 50\ntau_points = 200\n"
        "qd_max = 9 10\nqd_mode = pointwise\nlqr_q = 1 2 3 4\nlqr_r = 5 6\ntick_hz = 100000\n"
        "tau_sat = 11 12\nwatchdog = 0.25\nstarts = 100000\nseed = 4294967295\n"
        "time_limit = 2.5\n";
    swing_task t;
    swing_task_error e;
    int rc = parse_str(text, &t, &e);
    if (rc)
        printf("  %d: %s: %s\n", e.line, e.key, e.msg);
    CHECK_INT(rc, SWING_STATUS_OK);
    CHECK_NEAR(t.model.m_kg[1], 2.0, TOL_EXACT);
    CHECK_NEAR(t.model.l_m[1], 4.0, TOL_EXACT);
    CHECK_NEAR(t.model.r_m[1], 0.5, TOL_EXACT);
    CHECK_NEAR(t.model.I_kgm2[0], 0.1, TOL_EXACT);
    CHECK_NEAR(t.model.b_Nms[1], 0.06, TOL_EXACT);
    CHECK_NEAR(t.model.g_m_s2, 0.0, TOL_EXACT);
    CHECK_NEAR(t.q0[3], 4.0, TOL_EXACT);
    CHECK_NEAR(t.qf[0], 5.0, TOL_EXACT);
    CHECK_INT(t.n_ctrl, 32);
    CHECK_NEAR(t.tf_guess_s, 3.0, TOL_EXACT);
    CHECK_NEAR(t.tf_min_s, 1.0, TOL_EXACT);
    CHECK_NEAR(t.tf_max_s, 4.0, TOL_EXACT);
    CHECK_INT(t.tau_mode, SWING_TAU_SOFT);
    CHECK_NEAR(t.tau_max_Nm[1], 8.0, TOL_EXACT);
    CHECK_NEAR(t.tau_weight, 50.0, TOL_EXACT);
    CHECK_INT(t.tau_points, 200);
    CHECK_INT(t.vel_mode, SWING_VEL_POINTWISE);
    CHECK_NEAR(t.qd_max_rad_s[0], 9.0, TOL_EXACT);
    CHECK_NEAR(t.lqr_q[2], 3.0, TOL_EXACT);
    CHECK_NEAR(t.lqr_r[0], 5.0, TOL_EXACT);
    CHECK_INT(t.tick_hz, 100000);
    CHECK_NEAR(t.tau_sat_Nm[0], 11.0, TOL_EXACT);   /* explicit tau_sat wins over tau_max */
    CHECK_NEAR(t.watchdog_rad, 0.25, TOL_EXACT);
    CHECK_INT(t.starts, 100000);
    CHECK(t.seed == 4294967295UL);
    CHECK_NEAR(t.time_limit_s, 2.5, TOL_EXACT);
    /* the line of each key, for messages after parsing (the gate of issue 10) */
    CHECK_INT(swing_task_key_line(&t, "m1"), 1);
    CHECK_INT(swing_task_key_line(&t, "tick_hz"), 26);
    CHECK_INT(swing_task_key_line(&t, "time_limit"), 31);
    CHECK_INT(swing_task_key_line(&t, "no_such_key"), 0);
}

static void expressions_should_evaluate_like_c(void)
{
    const char *text = "q0 = 3*pi/4 -pi/8 (1 + 2)*3 --1.5e1\n"
                       "qf = .5 2. +3 2*(pi-1)/(1+1)\nn_ctrl = 2*3\nm1 = 1-2*0.25\n"
                       "tau_max = 1e-3 1E+1\n";
    swing_task t;
    swing_task_error e;
    int rc = parse_str(text, &t, &e);
    if (rc)
        printf("  %d: %s: %s\n", e.line, e.key, e.msg);
    CHECK_INT(rc, SWING_STATUS_OK);
    CHECK_NEAR(t.q0[0], 3 * PI / 4, TOL_EXACT);
    CHECK_NEAR(t.q0[1], -PI / 8, TOL_EXACT);
    CHECK_NEAR(t.q0[2], 9.0, TOL_EXACT);
    CHECK_NEAR(t.q0[3], 15.0, TOL_EXACT);
    CHECK_NEAR(t.qf[0], 0.5, TOL_EXACT);
    CHECK_NEAR(t.qf[1], 2.0, TOL_EXACT);
    CHECK_NEAR(t.qf[2], 3.0, TOL_EXACT);
    CHECK_NEAR(t.qf[3], 2 * (PI - 1) / (1 + 1), TOL_EXACT);
    CHECK_INT(t.n_ctrl, 6);
    CHECK_NEAR(t.model.m_kg[0], 0.5, TOL_EXACT);
    CHECK_NEAR(t.tau_max_Nm[0], 1e-3, TOL_EXACT);
    CHECK_NEAR(t.tau_max_Nm[1], 10.0, TOL_EXACT);
}

static void layout_should_tolerate_comments_blanks_crlf_and_bom(void)
{
    const char *text = "\xEF\xBB\xBF# a comment \xCE\xB8 (UTF-8 in comments is fine)\r\n"
                       "\r\n   \t\n  q0\t=\t0 0 0 0   # trailing comment\r\n"
                       "qf=1 0 0 0#no blank before the comment\r\n"
                       "n_ctrl = 5"; /* no final newline */
    swing_task t;
    swing_task_error e;
    int rc = parse_str(text, &t, &e);
    if (rc)
        printf("  %d: %s: %s\n", e.line, e.key, e.msg);
    CHECK_INT(rc, SWING_STATUS_OK);
    CHECK_NEAR(t.qf[0], 1.0, TOL_EXACT);
    CHECK_INT(t.n_ctrl, 5);
}

static void modes_should_default_from_the_limits_given(void)
{
    swing_task t;
    swing_task_error e;
    char buf[512];
    snprintf(buf, sizeof buf, "%stau_max = 1 2\nqd_max = 3 4\n", MIN_TASK);
    CHECK_INT(parse_str(buf, &t, &e), SWING_STATUS_OK);
    CHECK_INT(t.tau_mode, SWING_TAU_HARD);
    CHECK_INT(t.vel_mode, SWING_VEL_HULL);
    CHECK_NEAR(t.tau_sat_Nm[1], 2.0, TOL_EXACT);
    snprintf(buf, sizeof buf, "%stau_max = 1 2\ntau_mode = none\nqd_mode = none\n", MIN_TASK);
    CHECK_INT(parse_str(buf, &t, &e), SWING_STATUS_OK);
    CHECK_INT(t.tau_mode, SWING_TAU_NONE);
    CHECK_INT(t.vel_mode, SWING_VEL_NONE);
}

static void payload_and_stop_keys_should_parse_and_check(void)
{
    swing_task t;
    swing_task_error e;
    const char *base = "q0 = 0 0 0 0\nqf = 1 0 -2 1\nn_ctrl = 7\n";
    char buf[512];
    snprintf(buf, sizeof buf, "%spayload_kg = 0.1\nrelease = yes\nstop_n_ctrl = 9\n"
             "stop_tf_min = 0.2\nstop_tf_max = 2\nstop_q_min = -1 -2\nstop_q_max = 1 2\n"
             "stop_optional = yes\n", base);
    CHECK_INT(parse_str(buf, &t, &e), SWING_STATUS_OK);
    CHECK_NEAR(t.payload_kg, 0.1, TOL_EXACT);
    CHECK_INT(t.release, 1);
    CHECK_NEAR(t.model.m_kg[1], 0.6, 1e-15);       /* folded in: m2' = m2 + mp */
    CHECK_NEAR(t.model_arm.m_kg[1], 0.5, TOL_EXACT);
    CHECK_INT(t.stop_n_ctrl, 9);
    CHECK_NEAR(t.stop_tf_min_s, 0.2, TOL_EXACT);
    CHECK_INT(t.stop_q_box, 1);
    CHECK_NEAR(t.stop_q_max[1], 2.0, TOL_EXACT);
    CHECK_INT(t.stop_optional, 1);
    CHECK_INT(swing_task_needs_stop(&t), 1);
    {
        swing_model after;
        swing_task_model_after(&t, &after);
        CHECK_NEAR(after.m_kg[1], 0.5, TOL_EXACT);
    }
    CHECK_INT(parse_str(base, &t, &e), SWING_STATUS_OK);   /* the defaults */
    CHECK_INT(t.stop_n_ctrl, 0);   /* auto */
    CHECK_INT(t.release, 0);
    CHECK_INT(t.stop_q_box, 0);
    CHECK_INT(t.stop_optional, 0);
    snprintf(buf, sizeof buf, "%srelease = yes\n", base);
    CHECK_INT(parse_str(buf, &t, &e), SWING_STATUS_EPARSE);
    CHECK(strstr(e.msg, "needs payload_kg") != 0 && e.line == 4);
    snprintf(buf, sizeof buf, "%srelease = maybe\n", base);
    CHECK_INT(parse_str(buf, &t, &e), SWING_STATUS_EPARSE);
    CHECK(strstr(e.msg, "expected yes or no") != 0);
    snprintf(buf, sizeof buf, "%spayload_kg = -0.1\n", base);
    CHECK_INT(parse_str(buf, &t, &e), SWING_STATUS_EPARSE);
    snprintf(buf, sizeof buf, "%sstop_q_min = 0 0\n", base);
    CHECK_INT(parse_str(buf, &t, &e), SWING_STATUS_EPARSE);
    CHECK(strstr(e.msg, "come together") != 0);
    snprintf(buf, sizeof buf, "%sstop_q_min = 0 1\nstop_q_max = 1 0\n", base);
    CHECK_INT(parse_str(buf, &t, &e), SWING_STATUS_EPARSE);
    snprintf(buf, sizeof buf, "%sstop_tf_min = 3\nstop_tf_max = 2\n", base);
    CHECK_INT(parse_str(buf, &t, &e), SWING_STATUS_EPARSE);
    CHECK(strstr(e.msg, "stop_tf_min <= stop_tf_max") != 0 && e.line == 5);
    snprintf(buf, sizeof buf, "%sstop_tf_min = 0.001\n", base);
    CHECK_INT(parse_str(buf, &t, &e), SWING_STATUS_EPARSE);
    CHECK(strstr(e.msg, "shorter than one tick") != 0);
    snprintf(buf, sizeof buf, "%sstop_n_ctrl = 4\n", base);
    CHECK_INT(parse_str(buf, &t, &e), SWING_STATUS_EPARSE);
    /* a target */
    snprintf(buf, sizeof buf, "%spayload_kg = 0.1\nrelease = yes\ntarget = 2 -1\n"
             "qf_min = 0 -1 -8 -8\nqf_max = 2 1 8 8\n", base);
    CHECK_INT(parse_str(buf, &t, &e), SWING_STATUS_OK);
    CHECK_INT(t.target_set, 1);
    CHECK_INT(t.qf_box, 1);
    CHECK_NEAR(t.target_xy_m[1], -1.0, TOL_EXACT);
    CHECK_NEAR(t.qf_max[3], 8.0, TOL_EXACT);
    CHECK_INT(swing_task_needs_stop(&t), 1);
    snprintf(buf, sizeof buf, "%starget = 2 -1\n", base);
    CHECK_INT(parse_str(buf, &t, &e), SWING_STATUS_EPARSE);
    CHECK(strstr(e.msg, "released") != 0);
    snprintf(buf, sizeof buf, "%sqf_min = 0 -1 -8 -8\nqf_max = 2 1 8 8\n", base);
    CHECK_INT(parse_str(buf, &t, &e), SWING_STATUS_EPARSE);
    CHECK(strstr(e.msg, "need target") != 0);
    snprintf(buf, sizeof buf, "%spayload_kg = 0.1\nrelease = yes\ntarget = 2 -1\n"
             "qf_min = 0 -1 -8 -8\n", base);
    CHECK_INT(parse_str(buf, &t, &e), SWING_STATUS_EPARSE);
    CHECK(strstr(e.msg, "come together") != 0);
    snprintf(buf, sizeof buf, "%spayload_kg = 0.1\nrelease = yes\ntarget = 2 -1\ng = 0\n", base);
    CHECK_INT(parse_str(buf, &t, &e), SWING_STATUS_EPARSE);
    CHECK(strstr(e.msg, "needs gravity") != 0);
}

/* issue 13: torque rate, objectives, fixed duration, smooth ends; the sweep's key query */
static void motion_keys_should_parse_and_check(void)
{
    swing_task t;
    swing_task_error e;
    CHECK(parse_str("q0 = 0 0 0 0\nqf = 1 0 0 0\nn_ctrl = 7\ntau_max = 9 9\ntaud_max = 20 15\n"
                    "objective = effort+time\ntime_weight = 0.5\nsmooth_ends = both\n", &t, &e)
          == SWING_STATUS_OK);
    CHECK(t.taud_max_Nm_s[0] == 20.0 && t.taud_max_Nm_s[1] == 15.0);
    CHECK(t.objective == SWING_OBJ_EFFORT_TIME && t.time_weight == 0.5);
    CHECK(t.smooth_ends == (SWING_SMOOTH_START | SWING_SMOOTH_END));
    CHECK(parse_str("q0 = 0 0 0 0\nqf = 1 0 0 0\nn_ctrl = 6\ntf = 1.5\n", &t, &e)
          == SWING_STATUS_OK);
    CHECK(t.tf_guess_s == 1.5 && t.tf_min_s == 1.5 && t.tf_max_s == 1.5);
    CHECK(t.objective == SWING_OBJ_EFFORT && t.smooth_ends == 0 && t.taud_max_Nm_s[0] == 0.0);
    CHECK(parse_str("q0 = 0 0 0 0\nqf = 1 0 0 0\nn_ctrl = 6\ntaud_max = 5 5\n"
                    "objective = time\n", &t, &e) == SWING_STATUS_OK); /* a rate bound is one */
    CHECK(t.objective == SWING_OBJ_TIME);
    EXPECT_ERR("q0 = 0 0 0 0\nqf = 1 0 0 0\nn_ctrl = 6\nobjective = time\n", 4, "objective",
               "needs a hard bound");
    EXPECT_ERR("q0 = 0 0 0 0\nqf = 1 0 0 0\nn_ctrl = 6\ntau_max = 1 1\nsmooth_ends = end\n", 5,
               "smooth_ends", "qdd = 0 at t_f needs |tau1|");
    CHECK(swing_task_key_numbers("q0") == 4 && swing_task_key_numbers("taud_max") == 2);
    CHECK(swing_task_key_numbers("tf") == 1 && swing_task_key_numbers("objective") == 0);
    CHECK(swing_task_key_numbers("nope") == -1);
}

static void syntax_errors_should_name_line_and_key(void)
{
    EXPECT_ERR("", 0, "", "file is empty");
    EXPECT_ERR("# only a comment\n\n", 0, "", "no 'key = value' lines");
    EXPECT_ERR("q0 = 0 0 0 0\nqf = 1 0 0 0\nn_ctlr = 6\n", 3, "n_ctlr",
               "unknown key (did you mean 'n_ctrl'?)");
    EXPECT_ERR("M1 = 1\n", 1, "M1", "did you mean 'm1'?");
    EXPECT_ERR("flux_capacitor = 1\n", 1, "flux_capacitor", "unknown key (the keys are listed");
    EXPECT_ERR("q0 = 0 0 0 0\n\nq0 = 1 0 0 0\n", 3, "q0", "duplicate key (first set on line 1)");
    EXPECT_ERR("q0 0 0 0 0\n", 1, "q0", "expected '=' after the key, got '0 0 0 0'");
    EXPECT_ERR("q0\n", 1, "q0", "expected '= value' after the key");
    EXPECT_ERR("q0 =   # nothing\n", 1, "q0", "expected a value after '='");
    EXPECT_ERR("= 3\n", 1, "", "expected 'key = value', got '= 3'");
    EXPECT_ERR("3 = 3\n", 1, "", "expected 'key = value'");
    EXPECT_ERR("q0 = 0 0 0\n", 1, "q0",
               "expected 4 numbers (theta1 theta2 theta1_dot theta2_dot), got 3");
    EXPECT_ERR("q0 = 0 0 0 0 0\n", 1, "q0", "got 5");
    EXPECT_ERR("m1 = 1 2\n", 1, "m1", "expected 1 number (link 1 mass [kg]), got 2");
    EXPECT_ERR("m1 = 3 * pi\n", 1, "m1", "write an expression without spaces");
    EXPECT_ERR("q0 = 1 2 (1 + 2) * 3\n", 1, "q0", "no blanks outside parentheses");
    EXPECT_ERR("m1 = abc\n", 1, "m1", "unknown name 'abc'");
    EXPECT_ERR("m1 = 0.5kg\n", 1, "m1", "missing operator");
    EXPECT_ERR("m1 = 2pi\n", 1, "m1", "missing operator");
    EXPECT_ERR("m1 = 1.2.3\n", 1, "m1", "missing operator");
    EXPECT_ERR("m1 = 1e\n", 1, "m1", "exponent needs digits");
    EXPECT_ERR("m1 = 0x10\n", 1, "m1", "missing operator");
    EXPECT_ERR("m1 = (1+2\n", 1, "m1", "missing ')'");
    EXPECT_ERR("m1 = 1+2)\n", 1, "m1", "unexpected ')'");
    EXPECT_ERR("m1 = 1+\n", 1, "m1", "but the value ended");
    EXPECT_ERR("m1 = 1/0\n", 1, "m1", "division by zero");
    EXPECT_ERR("m1 = 1,5\n", 1, "m1", "trailing characters");
    EXPECT_ERR("q0 = 0 0 x 0\n", 1, "q0", "malformed number 3 'x'");
    EXPECT_ERR("tau_mode = firm\n", 1, "tau_mode", "expected one of hard, soft or none, got 'firm'");
    EXPECT_ERR("qd_mode = 1\n", 1, "qd_mode", "expected one of hull, pointwise or none");
    EXPECT_ERR("m1 = ((((((((((((((((((((((((((((((((((1))))))))))))))))))))))))))))))))))\n", 1,
               "m1", "nested too deeply");
}

static void nonfinite_numbers_should_be_rejected(void)
{
    EXPECT_ERR("m1 = nan\n", 1, "m1", "NaN and infinity are not allowed");
    EXPECT_ERR("m1 = -INF\n", 1, "m1", "NaN and infinity are not allowed");
    EXPECT_ERR("m1 = Infinity\n", 1, "m1", "NaN and infinity are not allowed");
    EXPECT_ERR("m1 = 1e999\n", 1, "m1", "too large for a double");
    EXPECT_ERR("m1 = 1e300*1e300\n", 1, "m1", "overflows a double");
    EXPECT_ERR("m1 = 1e300/1e-300\n", 1, "m1", "overflows a double");
    EXPECT_ERR("q0 = 0 0 0 1e308+1e308\n", 1, "q0", "overflows a double");
}

static void out_of_range_values_should_say_the_range(void)
{
    char buf[512];
    EXPECT_ERR("m1 = 0\n", 1, "m1", "value 0 out of range: expected > 0 (link 1 mass [kg])");
    EXPECT_ERR("l2 = -0.5\n", 1, "l2", "expected > 0");
    EXPECT_ERR("r1 = -1\n", 1, "r1", "expected >= 0");
    EXPECT_ERR("I2 = -0.01\n", 1, "I2", "expected >= 0");
    EXPECT_ERR("b1 = -1\n", 1, "b1", "expected >= 0");
    EXPECT_ERR("g = -9.81\n", 1, "g", "expected >= 0");
    EXPECT_ERR("n_ctrl = 4\n", 1, "n_ctrl", "expected an integer in 5..32");
    EXPECT_ERR("n_ctrl = 33\n", 1, "n_ctrl", "got 33");
    EXPECT_ERR("n_ctrl = 100000\n", 1, "n_ctrl", "expected an integer in 5..32");
    EXPECT_ERR("n_ctrl = 8.5\n", 1, "n_ctrl", "got 8.5");
    EXPECT_ERR("tick_hz = 0\n", 1, "tick_hz", "expected an integer in 1..100000");
    EXPECT_ERR("tick_hz = -1000\n", 1, "tick_hz", "expected an integer in 1..100000");
    /* the runtime's range (SWING_CTRL_MAX_TICK_HZ): issue 10 */
    EXPECT_ERR("tick_hz = 1000000\n", 1, "tick_hz", "expected an integer in 1..100000");
    EXPECT_ERR("time_limit = 0\n", 1, "time_limit", "expected > 0");
    EXPECT_ERR("\xEF\xBB\xBF\xEF\xBB\xBFq0 = 0 0 0 0\n", 1, "", "two UTF-8 byte-order marks");
    EXPECT_ERR("tau_points = 1\n", 1, "tau_points", "2..200");
    EXPECT_ERR("starts = 0\n", 1, "starts", "1..100000");
    EXPECT_ERR("seed = -1\n", 1, "seed", "0..4294967295");
    EXPECT_ERR("tau_max = 1 0\n", 1, "tau_max", "(number 2 of 2) out of range: expected > 0");
    EXPECT_ERR("qd_max = -1 1\n", 1, "qd_max", "(number 1 of 2)");
    EXPECT_ERR("lqr_q = 1 1 -1 1\n", 1, "lqr_q", "expected >= 0");
    EXPECT_ERR("lqr_r = 1 0\n", 1, "lqr_r", "expected > 0");
    EXPECT_ERR("tau_sat = 0 1\n", 1, "tau_sat", "expected > 0");
    EXPECT_ERR("watchdog = 0\n", 1, "watchdog", "expected > 0");
    EXPECT_ERR("tau_weight = 0\n", 1, "tau_weight", "expected > 0");
    EXPECT_ERR("tf_min = 0\n", 1, "tf_min", "expected > 0");
    snprintf(buf, sizeof buf, "%stf_min = 5\ntf_max = 1\n", MIN_TASK);
    EXPECT_ERR(buf, 5, "tf_max", "expected tf_min <= tf_max, got tf_min = 5 > tf_max = 1");
    snprintf(buf, sizeof buf, "%stf_guess = 50\n", MIN_TASK);
    EXPECT_ERR(buf, 4, "tf_guess", "expected tf_guess <= tf_max");
    snprintf(buf, sizeof buf, "%stf_guess = 0.05\n", MIN_TASK);
    EXPECT_ERR(buf, 4, "tf_guess", "expected tf_min <= tf_guess");
    snprintf(buf, sizeof buf, "%stick_hz = 1\n", MIN_TASK);
    EXPECT_ERR(buf, 4, "tick_hz", "shorter than one tick");
    snprintf(buf, sizeof buf, "%stau_mode = hard\n", MIN_TASK);
    EXPECT_ERR(buf, 4, "tau_mode", "tau_mode = hard needs tau_max");
    snprintf(buf, sizeof buf, "%sqd_mode = pointwise\n", MIN_TASK);
    EXPECT_ERR(buf, 4, "qd_mode", "qd_mode = pointwise needs qd_max");
    snprintf(buf, sizeof buf, "%sI2 = 0\nr2 = 0\n", MIN_TASK);
    EXPECT_ERR(buf, 5, "r2", "link 2 has no inertia");
}

static void missing_required_keys_should_report_line_0(void)
{
    EXPECT_ERR("qf = 1 0 0 0\nn_ctrl = 6\n", 0, "q0",
               "missing required key (expected q0 = 4 numbers: theta1 theta2");
    EXPECT_ERR("q0 = 1 0 0 0\nn_ctrl = 6\n", 0, "qf", "missing required key");
    EXPECT_ERR("q0 = 1 0 0 0\nqf = 1 0 0 0\n", 0, "n_ctrl", "missing required key");
}

static void binary_and_oversized_input_should_be_rejected(void)
{
    static const char nul[] = "q0 = 0 0\0 0 0\n";
    static const char bin[] = "\x7f" "ELF\x02\x01\x01";
    static const char ctl[] = "# fine\nm1 = 1\x1b[31m\n";
    static const char utf[] = "m1 = 1 \xC2\xB5\n";
    char *big;
    size_t n = 5000, i;
    expect_error(nul, sizeof nul - 1, 1, "q0", "control byte 0x00 at column 9", __LINE__);
    expect_error(bin, sizeof bin - 1, 1, "", "control byte 0x7F at column 1", __LINE__);
    expect_error(ctl, sizeof ctl - 1, 2, "m1", "control byte 0x1B at column 7", __LINE__);
    expect_error(utf, sizeof utf - 1, 1, "m1", "non-ASCII byte 0xC2 at column 8", __LINE__);
    expect_error("\xFF\xFEq\0", 4, 1, "", "file is UTF-16 encoded", __LINE__);
    expect_error("m1 = 1\rm2 = 1\n", 14, 1, "m1", "control byte 0x0D", __LINE__);
    big = malloc(2 * 1024 * 1024);
    if (!big) {
        CHECK(big != NULL);
        return;
    }
    memcpy(big, "q0 = 0 0 0 0\nm2 = ", 18);
    for (i = 18; i < 18 + n; i++)
        big[i] = '1';
    big[i++] = '\n';
    expect_error(big, i, 2, "m2", "line is 5005 bytes long; at most 4096", __LINE__);
    memset(big, ' ', 2 * 1024 * 1024);
    expect_error(big, 1024 * 1024 + 1, 0, "", "at most 1048576 bytes", __LINE__);
    free(big);
}

static void load_should_report_io_errors(void)
{
    swing_task t;
    swing_task_error e;
    CHECK_INT(swing_task_load("tests/no/such.task", &t, &e), SWING_STATUS_EIO);
    CHECK_INT(e.line, 0);
    CHECK(strcmp(e.file, "tests/no/such.task") == 0);
    CHECK(strstr(e.msg, "cannot open: No such file") != NULL);
    CHECK_INT(swing_task_load("tests", &t, &e), SWING_STATUS_EIO);
    CHECK(strstr(e.msg, "cannot read") != NULL);
    CHECK_INT(swing_task_load("/dev/null", &t, &e), SWING_STATUS_EPARSE);
    CHECK(strstr(e.msg, "file is empty") != NULL);
    CHECK_INT(swing_task_load("/dev/zero", &t, &e), SWING_STATUS_EPARSE);
    CHECK(strstr(e.msg, "larger than 1048576 bytes") != NULL);
}

static void failed_parse_should_leave_defaults_in_task(void)
{
    swing_task t;
    swing_task_error e;
    CHECK_INT(parse_str("m1 = 7\nq0 = 0\n", &t, &e), SWING_STATUS_EPARSE);
    CHECK_NEAR(t.model.m_kg[0], 0.5, TOL_EXACT);
    CHECK_INT(t.n_ctrl, 0);
}

int main(void)
{
    RUN(shoulder_task_should_parse_as_report_section_3_2);
    RUN(throw_task_should_parse_as_report_section_3_3);
    RUN(omitted_keys_should_take_documented_defaults);
    RUN(every_key_should_be_settable);
    RUN(expressions_should_evaluate_like_c);
    RUN(layout_should_tolerate_comments_blanks_crlf_and_bom);
    RUN(modes_should_default_from_the_limits_given);
    RUN(payload_and_stop_keys_should_parse_and_check);
    RUN(motion_keys_should_parse_and_check);
    RUN(syntax_errors_should_name_line_and_key);
    RUN(nonfinite_numbers_should_be_rejected);
    RUN(out_of_range_values_should_say_the_range);
    RUN(missing_required_keys_should_report_line_0);
    RUN(binary_and_oversized_input_should_be_rejected);
    RUN(load_should_report_io_errors);
    RUN(failed_parse_should_leave_defaults_in_task);
    return TEST_SUMMARY();
}
