/* test_stop.c - the planned stop after t_f (issue 12): continuity with the release state, at rest
 * at its end, limits at every tick, the end-posture box, the model after release, and no stop
 * when the limits allow none. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "swing_test.h"
#include "swing_stop.h"
#include "swing_relstop.h"
#include "swing_problem.h"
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

/* The stop-effort model in the motion's objective (target_objective = motion+stop): its
 * gradient against central differences of swing_problem_objective, its Gauss-Newton Hessian
 * (dz' H dz) and the exact Hessian (swing_problem_hessian, t_f's curvature of z included)
 * against differences of the gradient, at a point off the optimum with t_f free. */
static void relcost_derivatives_should_match_differences(void)
{
    static swing_task t;
    static swing_problem pb, pb0;
    swing_task_error e;
    double x[SWING_PROBLEM_MAX_NX], xp[SWING_PROBLEM_MAX_NX], g[SWING_PROBLEM_MAX_NX];
    double gp[SWING_PROBLEM_MAX_NX], gm[SWING_PROBLEM_MAX_NX], g0[SWING_PROBLEM_MAX_NX];
    static double H[SWING_PROBLEM_MAX_NX * SWING_PROBLEM_MAX_NX];
    static double Hgn[SWING_PROBLEM_MAX_NX * SWING_PROBLEM_MAX_NX];
    static double H0[SWING_PROBLEM_MAX_NX * SWING_PROBLEM_MAX_NX];
    static double Hgn0[SWING_PROBLEM_MAX_NX * SWING_PROBLEM_MAX_NX];
    double worst_g = 0.0, worst_h = 0.0, worst_gn = 0.0, f, f0, z[6], tau[2];
    int a, b, k, nx;
    CHECK_INT(swing_task_load("tasks/throw_target.task", &t, &e), SWING_STATUS_OK);
    t.target_objective = SWING_TARGET_OBJ_MOTION_STOP;
    t.relcost_on = 1;
    for (a = 0; a < 6; a++) {
        t.relbox_lo[a] = -1e3;
        t.relbox_hi[a] = 1e3;
        t.relcost_z0[a] = 0.3 * a - 1.0;
        t.relcost_g[a] = 0.1 * (a + 1) * (a % 2 ? -1.0 : 1.0);
        for (b = 0; b < 6; b++)   /* a PSD matrix: B' B with B_ab = 0.2 + 0.1 (a - b) */
            for (k = 0, t.relcost_H[6 * a + b] = 0.0; k < 6; k++)
                t.relcost_H[6 * a + b] += (0.2 + 0.1 * (k - a)) * (0.2 + 0.1 * (k - b));
    }
    CHECK_INT(swing_problem_init(&pb, &t, 0), SWING_STATUS_OK);
    t.relcost_on = 0;
    CHECK_INT(swing_problem_init(&pb0, &t, 0), SWING_STATUS_OK);
    CHECK(pb.relcost_on == 1 && pb.tf_free && pb.nx == pb0.nx);
    nx = pb.nx;
    swing_opt_start_point(&pb, &t, 1, 3, x);
    /* f with the model = f without it + phi(z(x)), z the spline's end state */
    f = swing_problem_objective(&pb, x, g, Hgn, 0);
    f0 = swing_problem_objective(&pb0, x, g0, Hgn0, 0);
    swing_problem_state(&pb, x, x[pb.itf], z, tau);
    {
        double phi = 0.0;
        for (a = 0; a < 6; a++) {
            const double da = z[a] - t.relcost_z0[a];
            phi += t.relcost_g[a] * da;
            for (b = 0; b < 6; b++)
                phi += 0.5 * da * t.relcost_H[6 * a + b] * (z[b] - t.relcost_z0[b]);
        }
        CHECK_NEAR(f - f0, phi, 1e-12 * (1.0 + fabs(phi)));
    }
    swing_problem_hessian(&pb, x, 0, 0.0, H);
    swing_problem_hessian(&pb0, x, 0, 0.0, H0);
    for (k = 0; k < nx; k++) {
        const double hk = 1e-6 * (1.0 + fabs(x[k]));
        double fp, fm;
        memcpy(xp, x, sizeof(double) * (size_t)nx);
        xp[k] = x[k] + hk;
        fp = swing_problem_objective(&pb, xp, gp, 0, 0) - swing_problem_objective(&pb0, xp, 0, 0, 0);
        swing_problem_objective(&pb0, xp, g0, 0, 0);
        for (a = 0; a < nx; a++)
            gp[a] -= g0[a];
        xp[k] = x[k] - hk;
        fm = swing_problem_objective(&pb, xp, gm, 0, 0) - swing_problem_objective(&pb0, xp, 0, 0, 0);
        swing_problem_objective(&pb0, xp, g0, 0, 0);
        for (a = 0; a < nx; a++)
            gm[a] -= g0[a];
        swing_problem_objective(&pb0, x, g0, 0, 0);
        worst_g = fmax(worst_g, fabs((fp - fm) / (2.0 * hk) - (g[k] - g0[k]))
                                    / (1.0 + fabs(g[k] - g0[k])));
        for (a = 0; a < nx; a++) {
            const double fd = (gp[a] - gm[a]) / (2.0 * hk);
            const double hx = H[a * nx + k] - H0[a * nx + k];
            worst_h = fmax(worst_h, fabs(fd - hx) / (1.0 + fabs(hx)));
            /* Gauss-Newton: exact in the free points (z is linear in them at fixed t_f) */
            if (a != pb.itf && k != pb.itf)
                worst_gn = fmax(worst_gn, fabs(fd - (Hgn[a * nx + k] - Hgn0[a * nx + k]))
                                              / (1.0 + fabs(hx)));
        }
    }
    printf("  relcost: gradient %.2g, exact Hessian %.2g, Gauss-Newton (points) %.2g relative "
           "to differences\n", worst_g, worst_h, worst_gn);
    CHECK(worst_g < 1e-6);
    CHECK(worst_h < 1e-5);
    CHECK(worst_gn < 1e-5);
}

/* Shared by the two tests below: the target throw with few starts, its motion-only optimum. */
static void target_fast(swing_task *t, swing_opt_opts *o, swing_opt_result *r)
{
    swing_task_error e;
    void *work;
    CHECK_INT(swing_task_load("tasks/throw_target.task", t, &e), SWING_STATUS_OK);
    t->target_objective = SWING_TARGET_OBJ_MOTION_STOP;
    swing_opt_defaults(t, o);
    o->starts = 8;
    o->continuation = 0;
    o->threads = 1;
    work = malloc(swing_opt_memsize(t, o));
    CHECK_INT(swing_opt_solve(t, o, work, r), SWING_STATUS_OK);
    free(work);
    CHECK_INT(r->status, SWING_SQP_CONVERGED);
}

/* The stop-effort model V(z) ~ V0 + g' d + 1/2 d' H d at the release of the motion-only
 * optimum: g against differences of V at twice the model's step, the model against V at a
 * step 10 times larger (error third order: far below the first-order change). */
static void stop_model_should_predict_the_stop_effort(void)
{
    static swing_task t, st;
    static swing_opt_result r, sr;
    swing_opt_opts o;
    double z0[6], V0, g[6], H[36], z[6], d[6], V, pred, lin, worst = 0.0;
    int a, b, ok = 0, n = 0;
    target_fast(&t, &o, &r);
    CHECK_INT(swing_stop_plan(&t, &r, &o, &st, &sr, &ok, 0), SWING_STATUS_OK);
    CHECK(ok);
    swing_stop_release_state(&r, z0);
    CHECK_INT(swing_relstop_model(&t, sr.n_ctrl, 0.7, z0, sr.x_free, sr.nx_free, &V0, g, H, &n),
              SWING_STATUS_OK);
    CHECK_INT(n, 73);   /* 1 + 12 + 60 stop solves */
    CHECK(fabs(V0 - sr.J) <= 1e-3 * sr.J);   /* the delivered stop: snapped, refined grid */
    for (a = 0; a < 6; a++) {
        double vp, vm;
        const double h = 2.0 * SWING_RELSTOP_FD_REL * fmax(1.0, fabs(z0[a]));
        memcpy(z, z0, sizeof z);
        z[a] += h;
        CHECK_INT(swing_relstop_value(&t, sr.n_ctrl, 0.7, z, sr.x_free, sr.nx_free, &vp, 0),
                  SWING_STATUS_OK);
        z[a] -= 2.0 * h;
        CHECK_INT(swing_relstop_value(&t, sr.n_ctrl, 0.7, z, sr.x_free, sr.nx_free, &vm, 0),
                  SWING_STATUS_OK);
        worst = fmax(worst, fabs((vp - vm) / (2.0 * h) - g[a]) / (1e-3 + fabs(g[a])));
        for (b = 0; b < a; b++)
            CHECK(H[6 * a + b] == H[6 * b + a]);
    }
    printf("  stop model at the release: V0 %.6g (delivered %.6g), g = %.4g %.4g %.4g %.4g %.4g "
           "%.4g; g vs differences at 2x step: %.2g relative\n", V0, sr.J, g[0], g[1], g[2],
           g[3], g[4], g[5], worst);
    CHECK(worst < 1e-3);
    for (a = 0; a < 6; a++)   /* a step of 1e-2 relative in every component */
        d[a] = (a % 2 ? -1e-2 : 1e-2) * fmax(1.0, fabs(z0[a]));
    for (a = 0; a < 6; a++)
        z[a] = z0[a] + d[a];
    CHECK_INT(swing_relstop_value(&t, sr.n_ctrl, 0.7, z, sr.x_free, sr.nx_free, &V, 0),
              SWING_STATUS_OK);
    lin = 0.0;
    pred = V0;
    for (a = 0; a < 6; a++) {
        lin += g[a] * d[a];
        pred += g[a] * d[a];
        for (b = 0; b < 6; b++)
            pred += 0.5 * d[a] * H[6 * a + b] * d[b];
    }
    printf("  V at a 1e-2 step: %.8g, model %.8g (first-order change %.3g)\n", V, pred, lin);
    CHECK(fabs(V - pred) < 0.02 * fabs(lin));
}

/* The make-test check of target_objective = motion+stop: the delivered J_motion + J_stop is not
 * above the motion-only optimum's (on throw_target it is lower), the release still lands
 * within 1 mm (independent ballistic check) inside qf_min..qf_max, the motion within its
 * limits at every tick, and its planned stop within the stop's. */
static void motion_stop_should_not_raise_the_sum(void)
{
    static swing_task t, st;
    static swing_opt_result r, r0, sr;
    swing_opt_opts o;
    swing_relstop_info ri;
    double z[6], xl, s0, s1;
    int j, ok = 0;
    target_fast(&t, &o, &r);
    r0 = r;
    CHECK_INT(swing_relstop_solve(&t, &o, &r, &ri), SWING_STATUS_OK);
    s0 = ri.J_motion0 + ri.J_stop0;
    s1 = ri.J_motion + ri.J_stop;
    printf("  motion+stop: %.6g + %.6g = %.6g (motion alone: %.6g + %.6g = %.6g, %.2f %% lower); "
           "%d re-solves, %d accepted, %d stop solves\n", ri.J_motion, ri.J_stop, s1,
           ri.J_motion0, ri.J_stop0, s0, 100.0 * (s0 - s1) / s0, ri.iters, ri.accepted,
           ri.stop_solves);
    CHECK(ri.J_motion0 == r0.J);
    CHECK(s1 <= s0);
    CHECK(s1 < s0);               /* throw_target: the stop's effort matters */
    CHECK(ri.J_motion == r.J);
    CHECK_INT(r.status, SWING_SQP_CONVERGED);
    CHECK(r.verify.tau_margin_Nm >= 0.0);
    swing_stop_release_state(&r, z);
    xl = swing_throw_check(&t.model, z, t.target_xy_m[1], 1e-6, 0, 0);
    CHECK(fabs(xl - t.target_xy_m[0]) <= 1e-3);
    for (j = 0; j < 4; j++)
        CHECK(z[j] >= t.qf_min[j] - 1e-6 && z[j] <= t.qf_max[j] + 1e-6);
    CHECK_INT(swing_stop_plan(&t, &r, &o, &st, &sr, &ok, 0), SWING_STATUS_OK);
    CHECK(ok);
    CHECK(sr.J == ri.J_stop);     /* the stop reported is the one swingopt plans */
}

int main(void)
{
    RUN(target_throw_should_land_within_1_mm);
    RUN(stop_should_start_at_release_and_end_at_rest_within_limits);
    RUN(stop_should_fail_when_no_stop_meets_the_limits);
    RUN(stop_should_plan_to_the_share_of_the_torque_bound);
    RUN(relcost_derivatives_should_match_differences);
    RUN(stop_model_should_predict_the_stop_effort);
    RUN(motion_stop_should_not_raise_the_sum);
    return TEST_SUMMARY();
}
