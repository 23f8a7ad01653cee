/* test_opt.c - the optimiser end to end: cubic baseline against the check values, every
 * constraint type verified densely, multi-start determinism (seed, thread count), nesting
 * consistency with continuation, and each solver outcome code. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "swing_test.h"
#include "swing_opt.h"
#include "swing_status.h"

#define PI 3.14159265358979323846

static void task_shoulder(swing_task *t)
{
    memset(t, 0, sizeof(*t));
    swing_task_defaults(t);
    strcpy(t->name, "shoulder");
    memset(t->q0, 0, sizeof(t->q0)); /* required keys: defaults leave them NaN */
    memset(t->qf, 0, sizeof(t->qf));
    t->qf[0] = PI / 2;
    t->n_ctrl = 8;
    t->tau_mode = SWING_TAU_HARD;
    t->tau_max_Nm[0] = t->tau_max_Nm[1] = 2.0;
    t->tau_sat_Nm[0] = t->tau_sat_Nm[1] = 2.0;
}

static void task_throw(swing_task *t)
{
    const double q0[4] = {3 * PI / 4, 0, 0, 0}, qf[4] = {3 * PI / 8, -PI / 8, -3, -6};
    task_shoulder(t);
    strcpy(t->name, "throw");
    memcpy(t->q0, q0, sizeof(q0));
    memcpy(t->qf, qf, sizeof(qf));
    t->tau_max_Nm[0] = t->tau_max_Nm[1] = 3.5;
}

static int solve(const swing_task *t, int starts, int threads, int cont, swing_opt_result *r)
{
    swing_opt_opts o;
    void *w;
    int st;
    swing_opt_defaults(t, &o);
    o.starts = starts;
    o.threads = threads;
    o.continuation = cont;
    w = malloc(swing_opt_memsize(t, &o));
    st = swing_opt_solve(t, &o, w, r);
    free(w);
    return st;
}

/* check-values.md: shoulder J(2 s) = 14.705, best 11.468 at 1.105 s; throw best 6.728 at 0.625 s */
static void baseline_should_match_check_values(void)
{
    swing_task t;
    double J, tf;
    task_shoulder(&t);
    CHECK_NEAR(swing_opt_cubic_effort(&t, 2.0), 14.705, 5e-4);
    swing_opt_baseline(&t, &J, &tf);
    CHECK_NEAR(J, 11.468, 5e-4);
    CHECK_NEAR(tf, 1.105, 5e-4);
    task_throw(&t);
    CHECK_NEAR(swing_opt_cubic_effort(&t, 2.0), 18.387, 5e-4);
    swing_opt_baseline(&t, &J, &tf);
    CHECK_NEAR(J, 6.728, 5e-4);
    CHECK_NEAR(tf, 0.625, 5e-4);
}

/* Each constraint type: the result holds its limit at every tick and on the dense grid. */
static void every_constraint_type_should_hold_densely(void)
{
    static const struct { int tau, vel; double tmax, vmax; } cases[] = {
        {SWING_TAU_NONE, SWING_VEL_NONE, 0, 0},
        {SWING_TAU_HARD, SWING_VEL_NONE, 2.0, 0},
        {SWING_TAU_HARD, SWING_VEL_HULL, 2.0, 5.0},
        {SWING_TAU_HARD, SWING_VEL_POINTWISE, 2.0, 4.5},
        {SWING_TAU_SOFT, SWING_VEL_HULL, 2.0, 5.0},
    };
    size_t c;
    for (c = 0; c < sizeof(cases) / sizeof(cases[0]); c++) {
        swing_task t;
        swing_opt_result r;
        task_shoulder(&t);
        t.tau_mode = (swing_tau_mode)cases[c].tau;
        t.vel_mode = (swing_vel_mode)cases[c].vel;
        t.tau_max_Nm[0] = t.tau_max_Nm[1] = cases[c].tmax;
        t.qd_max_rad_s[0] = t.qd_max_rad_s[1] = cases[c].vmax;
        CHECK_INT(solve(&t, 12, 2, 0, &r), SWING_STATUS_OK);
        printf("  tau_mode %d vel_mode %d: %s J %.6g t_f %.4g, margins tau %.3g N m, qd %.3g rad/s\n",
               cases[c].tau, cases[c].vel, swing_sqp_status_str(r.status), r.J, r.tf_s,
               r.verify.tau_margin_Nm, r.verify.qd_margin_rad_s);
        CHECK_INT(r.status, SWING_SQP_CONVERGED);
        CHECK(r.J < r.baseline_J);
        if (cases[c].tau == SWING_TAU_HARD)
            CHECK(r.verify.tau_margin_Nm >= 0.0);
        if (cases[c].vel != SWING_VEL_NONE)
            CHECK(r.verify.qd_margin_rad_s >= -1e-9);
        /* snapped: a segment is a whole number of ticks */
        CHECK_NEAR(r.tf_s, (double)r.ticks_per_seg * (t.n_ctrl - 3) / t.tick_hz, 1e-12);
    }
}

static void multistart_should_not_depend_on_threads_or_run(void)
{
    swing_task t;
    swing_opt_result a, b, c;
    task_throw(&t);
    CHECK_INT(solve(&t, 16, 1, 1, &a), SWING_STATUS_OK);
    CHECK_INT(solve(&t, 16, 2, 1, &b), SWING_STATUS_OK);
    CHECK_INT(solve(&t, 16, 2, 1, &c), SWING_STATUS_OK);
    CHECK(memcmp(a.P, b.P, sizeof(a.P)) == 0 && a.tf_s == b.tf_s && a.J == b.J);
    CHECK(memcmp(b.P, c.P, sizeof(b.P)) == 0 && b.tf_s == c.tf_s);
    CHECK_INT(a.stats.n_converged, b.stats.n_converged);
    t.seed = 7; /* another seed explores other starts: still a valid, converged answer */
    CHECK_INT(solve(&t, 16, 2, 1, &c), SWING_STATUS_OK);
    CHECK_INT(c.status, SWING_SQP_CONVERGED);
}

/* Uniform splines nest: 5 points (2 segments) sit inside 7 (4) and 9 (6). */
static void nested_splines_should_not_be_worse(void)
{
    swing_task t;
    swing_opt_result r5, r7, r9;
    task_shoulder(&t);
    t.n_ctrl = 5;
    CHECK_INT(solve(&t, 8, 2, 1, &r5), SWING_STATUS_OK);
    t.n_ctrl = 7;
    CHECK_INT(solve(&t, 8, 2, 1, &r7), SWING_STATUS_OK);
    t.n_ctrl = 9;
    CHECK_INT(solve(&t, 8, 2, 1, &r9), SWING_STATUS_OK);
    printf("  J_free: n=5 %.8g, n=7 %.8g, n=9 %.8g\n", r5.J_free, r7.J_free, r9.J_free);
    CHECK(r7.J_free <= r5.J_free * (1 + 1e-9));
    CHECK(r9.J_free <= r5.J_free * (1 + 1e-9));
}

static void outcome_codes_should_be_reported(void)
{
    swing_task t;
    swing_problem pb;
    swing_sqp_opts o;
    swing_sqp_result r;
    double x[SWING_PROBLEM_MAX_NX];
    void *w;
    task_shoulder(&t);
    swing_problem_init(&pb, &t, 8);
    w = malloc(swing_sqp_memsize(&pb));
    swing_sqp_defaults(&o);
    /* converged, with a small KKT residual */
    swing_opt_start_point(&pb, &t, 1, 0, x);
    pb.tau_mode = SWING_TAU_NONE;
    CHECK_INT(swing_sqp_solve(&pb, x, &o, &r, w), SWING_SQP_CONVERGED);
    CHECK(r.kkt <= o.kkt_tol * (1 + fabs(r.f)));
    {   /* the Gauss-Newton option converges too (to a local minimum of its own: the problem
         * has many, and the two Hessians take different paths from the same start) */
        o.hessian = SWING_SQP_HESS_GN;
        o.max_iter = 500;
        swing_opt_start_point(&pb, &t, 1, 0, x);
        CHECK_INT(swing_sqp_solve(&pb, x, &o, &r, w), SWING_SQP_CONVERGED);
        CHECK(r.kkt <= o.kkt_tol * (1 + fabs(r.f)));
        swing_sqp_defaults(&o);
    }
    /* iteration limit */
    o.max_iter = 2;
    swing_opt_start_point(&pb, &t, 1, 0, x);
    CHECK_INT(swing_sqp_solve(&pb, x, &o, &r, w), SWING_SQP_ITERLIMIT);
    swing_sqp_defaults(&o);
    /* infeasible: 0.01 N m cannot even hold the arm against gravity */
    pb.tau_mode = SWING_TAU_HARD;
    pb.tau_max_Nm[0] = pb.tau_max_Nm[1] = 0.01;
    swing_opt_start_point(&pb, &t, 1, 0, x);
    CHECK_INT(swing_sqp_solve(&pb, x, &o, &r, w), SWING_SQP_INFEASIBLE);
    CHECK(r.viol > o.viol_tol);
    /* numerical failure: a model that evaluates to NaN */
    pb.tau_mode = SWING_TAU_NONE;
    pb.model.g_m_s2 = (double)NAN;
    swing_opt_start_point(&pb, &t, 1, 0, x);
    CHECK_INT(swing_sqp_solve(&pb, x, &o, &r, w), SWING_SQP_NUMERIC);
    free(w);
}

/* issue 13: the torque-rate bound holds at every tick with both knot sides (it binds for the
 * throw: unbounded peak 46 N m/s); smooth ends give qdd = 0 at both ends; the time objective
 * is shorter than the effort optimum and its snapped t_f keeps every bound. */
static void rate_smooth_and_time_should_hold(void)
{
    swing_task t;
    swing_opt_result r, re;
    double qdd;
    int j, e;
    task_throw(&t);
    t.taud_max_Nm_s[0] = t.taud_max_Nm_s[1] = 20.0;
    CHECK(solve(&t, 16, 2, 0, &r) == SWING_STATUS_OK);
    CHECK(r.status == SWING_SQP_CONVERGED);
    CHECK(r.verify.taud_margin_Nm_s >= 0.0 && r.verify.taud_margin_Nm_s < 1.0); /* it binds */
    CHECK(r.verify.taud_peak_Nm_s[0] <= 20.0 && r.verify.taud_peak_Nm_s[1] <= 20.0);
    CHECK(r.verify.tau_margin_Nm >= 0.0);

    task_shoulder(&t);
    t.tau_mode = SWING_TAU_NONE; /* holding 4.9 N m > 2: a smooth rest start needs more */
    t.smooth_ends = SWING_SMOOTH_START | SWING_SMOOTH_END;
    CHECK(solve(&t, 16, 2, 1, &r) == SWING_STATUS_OK);
    CHECK(r.status == SWING_SQP_CONVERGED);
    for (j = 0; j < 2; j++)
        for (e = 0; e < 2; e++) {
            swing_spline_eval(r.n_ctrl, r.P[j], r.tf_s, e ? r.tf_s : 0.0, 0, 0, &qdd);
            CHECK(fabs(qdd) < 1e-9);
        }

    task_shoulder(&t);
    CHECK(solve(&t, 16, 2, 0, &re) == SWING_STATUS_OK);
    t.objective = SWING_OBJ_TIME;
    CHECK(solve(&t, 16, 2, 0, &r) == SWING_STATUS_OK);
    CHECK(r.status == SWING_SQP_CONVERGED);
    printf("shoulder |tau| <= 2: min time %.6g s (snapped %.6g), effort optimum at %.6g s\n",
           r.tf_free_s, r.tf_s, re.tf_s);
    CHECK(r.tf_free_s < re.tf_free_s);
    CHECK(r.tf_s >= r.tf_free_s - 1e-12 && r.tf_s < r.tf_free_s + 0.005 + 1e-12);
    CHECK(r.verify.tau_margin_Nm >= 0.0);
}

int main(void)
{
    RUN(rate_smooth_and_time_should_hold);
    RUN(baseline_should_match_check_values);
    RUN(every_constraint_type_should_hold_densely);
    RUN(multistart_should_not_depend_on_threads_or_run);
    RUN(nested_splines_should_not_be_worse);
    RUN(outcome_codes_should_be_reported);
    return TEST_SUMMARY();
}
