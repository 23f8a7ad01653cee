/* test_stop.c - the planned stop after t_f (issue 12): continuity with the release state, at rest
 * at its end, limits at every tick, the end-posture box, the model after release, and no stop
 * when the limits allow none. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "swing_test.h"
#include "swing_stop.h"
#include "swing_model.h"
#include "swing_spline.h"
#include "swing_status.h"

#define PI 3.14159265358979323846

static void throw_task(swing_task *t)
{
    swing_task_defaults(t);
    t->q0[0] = 3 * PI / 4;
    t->q0[1] = t->q0[2] = t->q0[3] = 0.0;
    t->qf[0] = 3 * PI / 8;
    t->qf[1] = -PI / 8;
    t->qf[2] = -3.0;
    t->qf[3] = -6.0;
    t->n_ctrl = 8;
    t->tau_mode = SWING_TAU_HARD;
    t->tau_max_Nm[0] = t->tau_max_Nm[1] = 3.5;
    t->tau_sat_Nm[0] = t->tau_sat_Nm[1] = 3.5;
    t->starts = 8;
}

/* A main result standing for a solved motion: the cubic fit at t_f = 2.34 s. */
static void fake_main(const swing_task *t, swing_opt_result *r)
{
    int j;
    memset(r, 0, sizeof(*r));
    r->n_ctrl = t->n_ctrl;
    r->tf_s = 2.34;
    for (j = 0; j < 2; j++) {
        const double bc[4] = {t->q0[j], t->q0[2 + j], t->qf[j], t->qf[2 + j]};
        swing_spline_fit_cubic(t->n_ctrl, r->tf_s, bc, r->P[j]);
    }
}

static int solve_stop(const swing_task *t, const swing_opt_result *mr, swing_task *st,
                      swing_opt_result *sr)
{
    swing_opt_opts o;
    void *work;
    int rc;
    swing_opt_defaults(t, &o);
    o.starts = 8;
    o.continuation = 0;
    o.threads = 1;
    work = malloc(swing_stop_memsize(t, mr, &o));
    CHECK(work != 0);
    rc = swing_stop_solve(t, mr, &o, work, st, sr);
    free(work);
    return rc;
}

static void stop_should_start_at_release_and_end_at_rest_within_limits(void)
{
    swing_task t, st;
    swing_opt_result mr, sr;
    double rel[6];
    int j, k, pass;
    for (pass = 0; pass < 2; pass++) {
        throw_task(&t);
        t.stop_tau_share = 1.0;   /* the full bound (stop_tau_share: its own test below) */
        if (pass) {   /* a payload released at t_f, a box on the end posture */
            t.payload_kg = 0.1;
            t.release = 1;
            t.model_arm = t.model;
            swing_model_add_tip_mass(&t.model_arm, 0.1, &t.model);
            t.stop_q_box = 1;
            t.stop_q_min[0] = -2.5;
            t.stop_q_max[0] = 1.5;
            t.stop_q_min[1] = -2.5;
            t.stop_q_max[1] = 1.5;
        }
        fake_main(&t, &mr);
        swing_stop_release_state(&mr, rel);
        CHECK_NEAR(rel[2], -3.0, 1e-12);
        CHECK_INT(solve_stop(&t, &mr, &st, &sr), SWING_STATUS_OK);
        printf("  pass %d: stop J %.4g over %.4g s, end (%.3f, %.3f), tau margin %.3g\n", pass,
               sr.J, sr.tf_s, sr.P[0][sr.n_ctrl - 1], sr.P[1][sr.n_ctrl - 1],
               sr.verify.tau_margin_Nm);
        CHECK(swing_stop_ok(&st, &sr));
        CHECK(sr.verify.tau_margin_Nm >= 0.0);   /* at every tick and 64 points per segment */
        CHECK(sr.tf_s >= st.tf_min_s - 1e-12 && sr.tf_s <= st.tf_max_s + 1e-12);
        CHECK_NEAR(sr.tf_s, (double)sr.ticks_per_seg * (sr.n_ctrl - 3) / t.tick_hz, 1e-12);
        CHECK(st.model.m_kg[1] == 0.5);          /* the arm after release, without the payload */
        {   /* the format-v2 stop section: points, duration, the model after release */
            double traj[2 * SWING_SPLINE_MAX_CTRL + 1], mdl[7];
            uint32_t n, tps;
            swing_model_consts mc;
            CHECK_INT(swing_stop_section(&st, &sr, &n, &tps, mdl, traj), SWING_STATUS_OK);
            CHECK_INT((int)n, sr.n_ctrl);
            CHECK(tps == sr.ticks_per_seg && traj[2 * n] == sr.tf_s);
            CHECK(traj[n - 1] == traj[n - 3] && traj[2 * n - 1] == traj[2 * n - 3]);
            swing_model_consts_get(&st.model, &mc);
            CHECK(mdl[0] == mc.alpha && mdl[4] == mc.g2);
            if (pass) {   /* the payload is gone: link 2's constants are the bare arm's */
                swing_model_consts mm;
                swing_model_consts_get(&t.model, &mm);
                CHECK(mdl[4] < mm.g2);
            }
        }
        for (j = 0; j < 2; j++) {
            double z[3];
            const double *p = sr.P[j];
            const int m = sr.n_ctrl - 1;
            swing_spline_eval(sr.n_ctrl, p, sr.tf_s, 0.0, &z[0], &z[1], &z[2]);
            for (k = 0; k < 3; k++)   /* q, qd, qdd continuous at t_f */
                CHECK_NEAR(z[k], rel[2 * k + j], 1e-9 * (1 + fabs(rel[2 * k + j])));
            CHECK(p[m] == p[m - 1] && p[m - 1] == p[m - 2]);   /* at rest: runtime holds it */
            if (pass)
                CHECK(p[m] >= t.stop_q_min[j] - 1e-8 && p[m] <= t.stop_q_max[j] + 1e-8);
        }
    }
}

static void stop_should_fail_when_no_stop_meets_the_limits(void)
{
    swing_task t, st;
    swing_opt_result mr, sr;
    throw_task(&t);
    fake_main(&t, &mr);
    t.tau_sat_Nm[0] = t.tau_sat_Nm[1] = 0.3;   /* the stop is bounded by tau_sat too */
    t.stop_tf_max_s = 0.5;
    CHECK_INT(solve_stop(&t, &mr, &st, &sr), SWING_STATUS_OK);
    CHECK_NEAR(st.tau_max_Nm[0], 0.3, 0.0);
    CHECK(!swing_stop_ok(&st, &sr));
}

/* stop_tau_share: the stop is planned to that share of min(tau_max, tau_sat), never below the
 * release state's own torque under the model after t_f; swing_stop_plan (auto sizes) finds one
 * within 0.7 of 3.5 N m for the throw (8 points do not: 11 do, as swingopt reports). */
static void stop_should_plan_to_the_share_of_the_torque_bound(void)
{
    swing_task t, st;
    swing_opt_result mr, sr;
    swing_opt_opts o;
    double rel[6], tau0[2];
    int ok = 0, tried = 0, j;
    throw_task(&t);
    CHECK_NEAR(t.stop_tau_share, SWING_TASK_STOP_TAU_SHARE, 0.0);
    fake_main(&t, &mr);
    swing_stop_release_state(&mr, rel);
    swing_opt_defaults(&t, &o);
    o.starts = 8;
    o.threads = 1;
    CHECK_INT(swing_stop_plan(&t, &mr, &o, &st, &sr, &ok, &tried), SWING_STATUS_OK);
    swing_model_inverse(&st.model, rel, rel + 2, rel + 4, tau0);
    printf("  share %.2f: bound %.4g %.4g N m (release torque %.4g %.4g), n_ctrl %d after %d "
           "tries, peaks %.4g %.4g, within: %d\n", t.stop_tau_share, st.tau_max_Nm[0],
           st.tau_max_Nm[1], tau0[0], tau0[1], sr.n_ctrl, tried, sr.verify.tau_peak_Nm[0],
           sr.verify.tau_peak_Nm[1], ok);
    CHECK(ok);
    for (j = 0; j < 2; j++) {
        CHECK_NEAR(st.tau_max_Nm[j], fmin(3.5, fmax(0.7 * 3.5, fabs(tau0[j]))), 1e-15);
        CHECK(sr.verify.tau_peak_Nm[j] <= st.tau_max_Nm[j] + 1e-9);
    }
    /* a share below the release torque: the bound is the release torque (the stop cannot
     * change it), capped at the full bound */
    t.stop_tau_share = 0.05;
    t.stop_n_ctrl = 8;
    swing_stop_task(&t, rel, &st);
    for (j = 0; j < 2; j++)
        CHECK_NEAR(st.tau_max_Nm[j], fmin(3.5, fmax(0.05 * 3.5, fabs(tau0[j]))), 1e-15);
    CHECK(fabs(tau0[0]) > 0.05 * 3.5 || fabs(tau0[1]) > 0.05 * 3.5);
    /* none within that: swing_stop_plan plans once more to the full bound */
    CHECK_INT(swing_stop_plan(&t, &mr, &o, &st, &sr, &ok, &tried), SWING_STATUS_OK);
    printf("  share 0.05: %d tries, bound %.4g %.4g N m, within: %d\n", tried, st.tau_max_Nm[0],
           st.tau_max_Nm[1], ok);
    CHECK_INT(tried, 2);
    CHECK(ok);
    CHECK_NEAR(st.tau_max_Nm[0], 3.5, 0.0);
    CHECK_NEAR(st.tau_max_Nm[1], 3.5, 0.0);
}

/* tasks/throw_target.task with few starts: the release lands within 1 mm of the target by the
 * independent ballistic integration, inside the release box, and its stop is within limits. */
static void target_throw_should_land_within_1_mm(void)
{
    swing_task t, st;
    swing_task_error e;
    swing_opt_opts o;
    swing_opt_result r, sr;
    double z[6], tip[4], tl, xl;
    void *work;
    int j;
    CHECK_INT(swing_task_load("tasks/throw_target.task", &t, &e), SWING_STATUS_OK);
    swing_opt_defaults(&t, &o);
    o.starts = 16;
    o.continuation = 0;
    o.threads = 1;
    work = malloc(swing_opt_memsize(&t, &o));
    CHECK_INT(swing_opt_solve(&t, &o, work, &r), SWING_STATUS_OK);
    free(work);
    CHECK_INT(r.status, SWING_SQP_CONVERGED);
    swing_stop_release_state(&r, z);
    xl = swing_throw_check(&t.model, z, t.target_xy_m[1], 1e-6, &tl, tip);
    printf("  J %.4g at t_f %.4g s; release (%.3f, %.3f, %.3f, %.3f); flight %.3f s, lands at "
           "%.5f m (error %.3g mm), tip speed %.3f m/s\n", r.J, r.tf_s, z[0], z[1], z[2], z[3],
           tl, xl, 1e3 * fabs(xl - t.target_xy_m[0]), sqrt(tip[2] * tip[2] + tip[3] * tip[3]));
    CHECK(fabs(xl - t.target_xy_m[0]) <= 1e-3);
    CHECK_NEAR(swing_problem_landing_x(&t.model, z, t.target_xy_m[1], 0), xl, 1e-6);
    for (j = 0; j < 4; j++)
        CHECK(z[j] >= t.qf_min[j] - 1e-6 && z[j] <= t.qf_max[j] + 1e-6);
    CHECK(r.verify.tau_margin_Nm >= 0.0);
    swing_opt_defaults(&t, &o);
    o.starts = 8;
    o.continuation = 0;
    o.threads = 1;
    work = malloc(swing_stop_memsize(&t, &r, &o));
    CHECK_INT(swing_stop_solve(&t, &r, &o, work, &st, &sr), SWING_STATUS_OK);
    free(work);
    CHECK(swing_stop_ok(&st, &sr));
    CHECK(st.model.m_kg[1] == t.model_arm.m_kg[1]);   /* released: the arm without it */
    for (j = 0; j < 2; j++) {
        const double *p = sr.P[j];
        const int m = sr.n_ctrl - 1;
        double q0, v0, a0;
        swing_spline_eval(sr.n_ctrl, p, sr.tf_s, 0.0, &q0, &v0, &a0);
        CHECK(p[m] == p[m - 1] && p[m - 1] == p[m - 2]);   /* at rest */
        CHECK_NEAR(v0, z[2 + j], 1e-9 * (1 + fabs(z[2 + j])));
        CHECK_NEAR(a0, z[4 + j], 1e-9 * (1 + fabs(z[4 + j])));
    }
}

int main(void)
{
    RUN(target_throw_should_land_within_1_mm);
    RUN(stop_should_start_at_release_and_end_at_rest_within_limits);
    RUN(stop_should_fail_when_no_stop_meets_the_limits);
    RUN(stop_should_plan_to_the_share_of_the_torque_bound);
    return TEST_SUMMARY();
}
