/* rt_ctrl.c - tests of the runtime controller (swing_ctrl.h), built once per scalar type. */
#include <stdio.h>
#include <stdlib.h>
#include "rt_fixture.h"
#include "swing_arith.h" /* private (tests are built with -Iruntime) */
#include "swing_test.h"

/* Tolerances per scalar type, with the reason:
 * - REF_Q/QD/QDD: the reference against the double spline on the same stored control points.
 *   double: rounding only. float: coefficients rounded to 24 bits, |q| <= 2.4, qd coefficients
 *   carry 1/h = 5, qdd 1/h^2 = 25. q16: coefficients rounded to 2^-16 (1.5e-5) then scaled by
 *   1/h and 1/h^2, plus u within 1 lsb of r/N.
 * - TAU: torque against double inverse dynamics on the same states; the reference error enters
 *   times Kp = 400 and the inertia (<= 0.33), q16 sin/cos adds <= 2e-5 * 4.9 N m. */
#if SWING_R_FIXED
#define TOL_REF_Q 4e-5
#define TOL_REF_QD 2e-4
#define TOL_REF_QDD 2e-3
#define TOL_TAU 5e-3
#else
#define TOL_REF_Q (sizeof(swing_real) == 4 ? 1e-6 : 1e-12)
#define TOL_REF_QD (sizeof(swing_real) == 4 ? 1e-5 : 1e-11)
#define TOL_REF_QDD (sizeof(swing_real) == 4 ? 1e-4 : 1e-10)
#define TOL_TAU (sizeof(swing_real) == 4 ? 2e-4 : 1e-10)
#endif

static double worst_tau_diff; /* printed: float/q16 vs double torque on the same states */

static double D(swing_real x)
{
    return SWING_R_TO_DOUBLE(x);
}

static void set_meas(swing_meas *m, const double q[2], const double qd[2])
{
    int j;
    for (j = 0; j < 2; ++j) {
        m->q_rad[j] = SWING_R_FROM_DOUBLE(q[j]);
        m->qd_rad_s[j] = SWING_R_FROM_DOUBLE(qd[j]);
    }
}

/* Expected torque from the double model: inverse dynamics at qdd_ref + K e (eq. 2.10). */
static void expected_tau(const rt_fixture *f, const double qr[2], const double qdr[2],
                         const double qddr[2], const swing_meas *m, double tau[2])
{
    double q[2], qd[2], e[4], v[2];
    int i, k;
    for (i = 0; i < 2; ++i) {
        q[i] = D(m->q_rad[i]);
        qd[i] = D(m->qd_rad_s[i]);
        e[i] = qr[i] - q[i];
        e[2 + i] = qdr[i] - qd[i];
    }
    for (i = 0; i < 2; ++i) {
        v[i] = qddr[i];
        for (k = 0; k < 4; ++k)
            v[i] += D(f->p.K[i][k]) * e[k];
    }
    swing_model_inverse(&f->mdl, q, qd, v, tau);
}

static void ctrl_should_accept_valid_params(void)
{
    static rt_fixture f;
    static swing_ctrl ctl;
    rt_fixture_shoulder(&f, 20.0);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_OK);
    CHECK_INT(ctl.c.n_seg, 5);
    CHECK_INT(ctl.d.ticks, 0);
    /* a motion that does not end at rest needs a planned stop: without one it is sure to fault */
    rt_fixture_throw(&f, 3.5);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_EINVAL);
    rt_fixture_add_stop(&f);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_OK);
}

static void ctrl_should_reject_null_and_bad_tag(void)
{
    static rt_fixture f;
    static swing_ctrl ctl;
    swing_meas m;
    swing_cmd cmd;
    memset(&m, 0, sizeof(m));
    rt_fixture_shoulder(&f, 20.0);
    CHECK_INT(swing_ctrl_init(NULL, &f.p), SWING_STATUS_EINVAL);
    CHECK_INT(swing_ctrl_init(&ctl, NULL), SWING_STATUS_EINVAL);
    f.p.format = SWING_PARAMS_FORMAT + 1u;
    f.p.checksum = swing_params_checksum(&f.p);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_EFORMAT);
    /* a failed init leaves ctl unusable: step refuses with zero torque */
    cmd.tau_Nm[0] = cmd.tau_Nm[1] = SWING_R_ONE;
    CHECK_INT(swing_ctrl_step(&ctl, &m, &cmd), SWING_STATUS_EINVAL);
    CHECK(cmd.tau_Nm[0] == SWING_R_ZERO && cmd.tau_Nm[1] == SWING_R_ZERO);
    CHECK_INT(swing_ctrl_reset(&ctl), SWING_STATUS_EINVAL);
}

static void ctrl_should_reject_bad_checksum(void)
{
    static rt_fixture f;
    static swing_ctrl ctl;
    rt_fixture_shoulder(&f, 20.0);
    f.p.checksum ^= 1u;
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_ECHECKSUM);
    rt_fixture_shoulder(&f, 20.0);
    f.traj[3] = (swing_pval)(f.traj[3] + SWING_R_FROM_DOUBLE(0.25)); /* data changed, sum not */
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_ECHECKSUM);
}

static void ctrl_should_reject_nonfinite_param(void)
{
    static rt_fixture f;
    static swing_ctrl ctl;
    if (SWING_R_FIXED) {
        /* Q16.16 storage has no NaN/inf: nothing to reject; check the type really cannot */
        CHECK(swing_r_isfinite(SWING_PVAL(1.0)));
        return;
    }
    rt_fixture_shoulder(&f, 20.0);
    f.p.K[1][2] = (swing_pval)(SWING_R_TO_DOUBLE(f.p.K[1][2]) + strtod("nan", NULL));
    f.p.checksum = swing_params_checksum(&f.p);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_ENONFINITE);
    rt_fixture_shoulder(&f, 20.0);
    f.traj[4] = (swing_pval)strtod("inf", NULL);
    rt_fixture_seal(&f);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_ENONFINITE);
}

static void ctrl_should_reject_out_of_range_sizes(void)
{
    static rt_fixture f;
    static swing_ctrl ctl;
    rt_fixture_shoulder(&f, 20.0);
    f.p.n_ctrl = SWING_PARAMS_MIN_CTRL - 1u;
    rt_fixture_seal(&f);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_ERANGE);
    f.p.n_ctrl = SWING_CTRL_MAX_CTRL + 1u;
    f.p.checksum = swing_params_checksum(&f.p);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_ERANGE);
    rt_fixture_shoulder(&f, 20.0);
    f.p.tick_hz = 0;
    rt_fixture_seal(&f);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_ERANGE);
    rt_fixture_shoulder(&f, 20.0);
    f.p.ticks_per_seg = 0;
    rt_fixture_seal(&f);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_ERANGE);
    rt_fixture_shoulder(&f, 20.0);
    f.traj[2 * f.p.n_ctrl] = SWING_R_FROM_DOUBLE(0.0); /* t_f = 0 */
    rt_fixture_seal(&f);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_ERANGE);
    rt_fixture_shoulder(&f, 20.0);
    f.traj[2 * f.p.n_ctrl] = SWING_R_FROM_DOUBLE(1.01); /* t_f not the clock's 1.0 s */
    rt_fixture_seal(&f);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_ERANGE);
    rt_fixture_shoulder(&f, 20.0);
    f.p.tau_max_Nm[1] = SWING_R_FROM_DOUBLE(0.0);
    rt_fixture_seal(&f);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_ERANGE);
    rt_fixture_shoulder(&f, 20.0);
    f.p.model[1] = SWING_R_FROM_DOUBLE(0.3); /* beta^2 > alpha delta - delta^2: M indefinite */
    rt_fixture_seal(&f);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_ERANGE);
}

/* q16: init refuses a set whose tick values could leave the range it proves (K e with a
 * 50 rad/s velocity error and Kd = 400 is 20000 rad/s^2); float and double accept it. */
static void ctrl_should_refuse_params_beyond_tick_range(void)
{
    static rt_fixture f;
    static swing_ctrl ctl;
    rt_fixture_shoulder(&f, 20.0);
    f.p.K[0][2] = f.p.K[1][3] = SWING_R_FROM_DOUBLE(400.0);
    rt_fixture_seal(&f);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_R_FIXED ? SWING_STATUS_ERANGE : SWING_STATUS_OK);
}

/* Float and double (no range-proof program): init refuses a stored model constant, gain,
 * control point or sensor bound beyond B = SWING_R_STORE_MAX, not tau_max / err_max; and a set
 * with every bounded value at +-B, the shortest segments and extreme readings computes finite
 * values on every tick (the soundness argument at swing_ctrl_bounded). q16: its range proof. */
static void ctrl_should_refuse_values_beyond_the_float_bound(void)
{
    static rt_fixture f;
    static swing_ctrl ctl;
    const double B = (double)SWING_R_STORE_MAX;
    uint32_t i, k, n;
    int j, t;
    if (SWING_R_RANGE_PROOF)
        return;
    for (i = 0; i < 6u; ++i)
        for (t = 0; t < 2; ++t) {
            swing_pval big = SWING_R_FROM_DOUBLE(t ? -2.0 * B : 2.0 * B);
            rt_fixture_shoulder(&f, 20.0);
            switch (i) {
            case 0: f.traj[1] = big; break;            /* a control point of joint 1 */
            case 1: f.traj[f.p.n_ctrl + 4u] = big; break; /* one of joint 2 */
            case 2: f.p.model[0] = big; break;         /* alpha */
            case 3: f.p.model[4] = big; break;         /* g2 */
            case 4: f.p.K[1][2] = big; break;          /* a gain */
            default: f.p.meas_qd_max_rad_s = big; break; /* W */
            }
            rt_fixture_seal(&f);
            CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_ERANGE);
        }
    /* tau_max and err_max are compared only: not bounded */
    rt_fixture_shoulder(&f, 20.0);
    f.p.tau_max_Nm[0] = f.p.err_max_rad = SWING_R_FROM_DOUBLE(1e30);
    rt_fixture_seal(&f);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_OK);
    /* everything at the bound: points +-B, alpha = B, delta = B / 2, beta = B / 4, the rest B,
     * one tick per segment at 100 kHz (the largest 1/h, 1/h^2) */
    rt_fixture_shoulder(&f, 20.0);
    n = f.p.n_ctrl;
    for (i = 0; i < 2u * n; ++i)
        f.traj[i] = SWING_R_FROM_DOUBLE((i % 3u) ? B : -B);
    for (j = 0; j < 2; ++j) /* at rest at t_f (no stop section) */
        f.traj[(uint32_t)j * n + n - 1u] = f.traj[(uint32_t)j * n + n - 3u];
    f.p.tick_hz = SWING_CTRL_MAX_TICK_HZ;
    f.p.ticks_per_seg = 1u;
    f.traj[2u * n] = SWING_R_FROM_DOUBLE((double)(n - 3u) / (double)SWING_CTRL_MAX_TICK_HZ);
    f.p.model[0] = SWING_R_FROM_DOUBLE(B);
    f.p.model[1] = SWING_R_FROM_DOUBLE(-B / 4);
    f.p.model[2] = SWING_R_FROM_DOUBLE(B / 2);
    for (i = 3u; i < 7u; ++i)
        f.p.model[i] = SWING_R_FROM_DOUBLE(B);
    for (j = 0; j < 2; ++j)
        for (k = 0; k < 4u; ++k)
            f.p.K[j][k] = SWING_R_FROM_DOUBLE(k % 2u ? -B : B);
    f.p.meas_qd_max_rad_s = SWING_R_FROM_DOUBLE(B);
    f.p.meas_q_max_rad = SWING_R_FROM_DOUBLE(B < (double)SWING_R_SINCOS_MAX ? B : (double)SWING_R_SINCOS_MAX);
    f.p.err_max_rad = SWING_R_FROM_DOUBLE(1e30);
    rt_fixture_seal(&f);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_OK);
    for (k = 0; k < 40u; ++k) {
        double qm = SWING_R_TO_DOUBLE(f.p.meas_q_max_rad);
        swing_meas m;
        swing_cmd cmd;
        for (j = 0; j < 2; ++j) {
            m.q_rad[j] = SWING_R_FROM_DOUBLE(((k >> j) & 1u) ? qm : -qm);
            m.qd_rad_s[j] = SWING_R_FROM_DOUBLE(((k >> (j + 2)) & 1u) ? B : -B);
        }
        (void)swing_ctrl_step(&ctl, &m, &cmd);
        for (j = 0; j < 2; ++j) {
            CHECK(swing_r_isfinite(ctl.s.tau_law[j]) && swing_r_isfinite(ctl.s.qdd_cmd[j]));
            CHECK(fabs(D(ctl.s.qdd_cmd[j])) < 1e30);
            CHECK(swing_r_isfinite(cmd.tau_Nm[j]));
        }
    }
}

static void ctrl_reference_should_match_double_spline(void)
{
    static rt_fixture f;
    static swing_ctrl ctl;
    double eq = 0, eqd = 0, eqdd = 0;
    uint32_t k, kend;
    int j, pass;
    for (pass = 0; pass < 2; ++pass) {
        if (pass == 0)
            rt_fixture_shoulder(&f, 20.0);
        else {
            rt_fixture_throw(&f, 3.5);
            rt_fixture_add_stop(&f);
        }
        CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_OK);
        kend = f.p.ticks_per_seg * (f.p.n_ctrl - 3u);
        for (k = 0; k < kend; k += 7u) {
            swing_real q[2], qd[2], qdd[2];
            double rq[2], rqd[2], rqdd[2];
            CHECK_INT(swing_ctrl_reference(&ctl, k, q, qd, qdd), SWING_STATUS_OK);
            rt_ref_double(&f, k, rq, rqd, rqdd);
            for (j = 0; j < 2; ++j) {
                eq = fmax(eq, fabs(D(q[j]) - rq[j]));
                eqd = fmax(eqd, fabs(D(qd[j]) - rqd[j]));
                eqdd = fmax(eqdd, fabs(D(qdd[j]) - rqdd[j]));
            }
        }
    }
    printf("  [%s] reference vs double spline: |dq| %.3g rad, |dqd| %.3g rad/s, |dqdd| %.3g rad/s2\n",
           SWING_SCALAR_NAME, eq, eqd, eqdd);
    CHECK_NEAR(eq, 0.0, TOL_REF_Q);
    CHECK_NEAR(eqd, 0.0, TOL_REF_QD);
    CHECK_NEAR(eqdd, 0.0, TOL_REF_QDD);
}

/* Deterministic pseudo-random offsets in [-1, 1]. */
static double prand(uint32_t *s)
{
    *s = *s * 1664525u + 1013904223u;
    return (double)(*s >> 8) / 8388608.0 - 1.0;
}

static void ctrl_torque_should_match_double_inverse_dynamics(void)
{
    static rt_fixture f;
    static swing_ctrl ctl;
    uint32_t seed = 12345u, k, kend;
    double worst = 0;
    int j, pass;
    for (pass = 0; pass < 2; ++pass) {
        if (pass == 0)
            rt_fixture_shoulder(&f, 1000.0);
        else {
            rt_fixture_throw(&f, 1000.0);
            rt_fixture_add_stop(&f);
        }
        CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_OK);
        kend = f.p.ticks_per_seg * (f.p.n_ctrl - 3u);
        for (k = 0; k < kend; ++k) {
            double rq[2], rqd[2], rqdd[2], q[2], qd[2], tau[2];
            swing_meas m;
            swing_cmd cmd;
            int st;
            rt_ref_double(&f, k, rq, rqd, rqdd);
            for (j = 0; j < 2; ++j) {
                q[j] = rq[j] + 0.02 * prand(&seed);
                qd[j] = rqd[j] + 0.3 * prand(&seed);
            }
            set_meas(&m, q, qd);
            st = swing_ctrl_step(&ctl, &m, &cmd);
            CHECK(st == SWING_STATUS_OK);
            expected_tau(&f, rq, rqd, rqdd, &m, tau);
            for (j = 0; j < 2; ++j)
                worst = fmax(worst, fabs(D(cmd.tau_Nm[j]) - tau[j]));
        }
        CHECK_INT(ctl.d.fixov_count, 0);
    }
    worst_tau_diff = worst;
    printf("  [%s] torque vs double inverse dynamics + LQR: max |dtau| %.3g N m\n",
           SWING_SCALAR_NAME, worst);
    CHECK_NEAR(worst, 0.0, TOL_TAU);
}

/* Check values of /work/shared/reference/check-values.md through the controller: with K = 0
 * and zero reference error the command is pure inverse dynamics at the reference qdd; here at
 * q = [0.3, -0.7], qd = [1.2, -2] and the brake law (q_d = q, qd_d = 0) the velocity part of K
 * is zeroed, so the safe command is M*0 + C qd + B qd + G. */
static void ctrl_torque_should_match_check_values(void)
{
    static rt_fixture f;
    static swing_ctrl ctl;
    swing_meas m;
    swing_cmd cmd;
    double q[2] = {0.0, 0.0}, qd[2] = {0.0, 0.0};
    rt_fixture_shoulder(&f, 20.0);
    f.p.model[5] = f.p.model[6] = SWING_R_ZERO; /* no damping in the check values */
    f.p.K[0][2] = f.p.K[1][3] = SWING_R_ZERO;
    f.p.err_max_rad = SWING_R_FROM_DOUBLE(0.001);
    rt_fixture_seal(&f);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_OK);
    q[0] = 1.0; /* far from the reference: the watchdog latches, the brake law runs */
    set_meas(&m, q, qd);
    CHECK_INT(swing_ctrl_step(&ctl, &m, &cmd), SWING_STATUS_ETRACKING);
    q[0] = 0.0;
    set_meas(&m, q, qd);
    swing_ctrl_step(&ctl, &m, &cmd);
    CHECK_NEAR(D(cmd.tau_Nm[0]), 4.905, 3e-4);
    CHECK_NEAR(D(cmd.tau_Nm[1]), 1.22625, 3e-4);
    q[0] = RT_PI / 2;
    set_meas(&m, q, qd);
    swing_ctrl_step(&ctl, &m, &cmd);
    CHECK_NEAR(D(cmd.tau_Nm[0]), 0.0, 3e-4);
    CHECK_NEAR(D(cmd.tau_Nm[1]), 0.0, 3e-4);
}

static void ctrl_should_saturate_and_count(void)
{
    static rt_fixture f;
    static swing_ctrl ctl;
    swing_meas m;
    swing_cmd cmd;
    double q[2] = {0.0, 0.0}, qd[2] = {0.0, 0.0};
    int i;
    rt_fixture_shoulder(&f, 2.0); /* gravity at q = 0 needs 4.9 N m on joint 1 */
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_OK);
    set_meas(&m, q, qd);
    for (i = 0; i < 10; ++i) {
        CHECK_INT(swing_ctrl_step(&ctl, &m, &cmd), SWING_STATUS_SATURATED);
        CHECK(cmd.tau_Nm[0] == f.p.tau_max_Nm[0]);
        CHECK(cmd.flags & SWING_CTRL_FLAG_SATURATED);
        CHECK(swing_r_abs(cmd.tau_Nm[1]) <= f.p.tau_max_Nm[1]);
    }
    CHECK_INT(ctl.d.sat_ticks, 10);
    CHECK_INT(ctl.d.ticks, 10);
}

static void ctrl_should_latch_fault_on_nan(void)
{
    static rt_fixture f;
    static swing_ctrl ctl;
    swing_meas m;
    swing_cmd cmd;
    double q[2] = {0.0, 0.0}, qd[2] = {0.0, 0.0}, g[2];
    double zero[2] = {0.0, 0.0};
    rt_fixture_shoulder(&f, 20.0);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_OK);
    set_meas(&m, q, qd);
    CHECK_INT(swing_ctrl_step(&ctl, &m, &cmd), SWING_STATUS_OK);
    if (!SWING_R_FIXED)
        m.qd_rad_s[1] = (swing_real)strtod("nan", NULL);
    else
        m.qd_rad_s[1] = SWING_R_FROM_DOUBLE(60.0); /* q16 cannot be NaN: beyond 50 rad/s */
    CHECK_INT(swing_ctrl_step(&ctl, &m, &cmd), SWING_STATUS_EFAULT);
    CHECK(ctl.d.faults == SWING_CTRL_FAULT_MEAS_QD);
    CHECK_INT(ctl.d.fault_tick, 1);
    CHECK(cmd.flags & SWING_CTRL_FLAG_SAFE);
    /* q sane, qd not: brake law with qd = 0 is pure gravity compensation */
    swing_model_inverse(&f.mdl, q, zero, zero, g);
    CHECK_NEAR(D(cmd.tau_Nm[0]), g[0], 3e-4);
    CHECK_NEAR(D(cmd.tau_Nm[1]), g[1], 3e-4);
    /* the fault stays latched when the sensor recovers; the brake law damps qd */
    qd[0] = 1.0;
    set_meas(&m, q, qd);
    CHECK_INT(swing_ctrl_step(&ctl, &m, &cmd), SWING_STATUS_EFAULT);
    CHECK(D(cmd.tau_Nm[0]) < g[0] - 1.0); /* opposes the motion */
    /* q out of range: zero torque */
    q[1] = 100.0;
    set_meas(&m, q, qd);
    CHECK_INT(swing_ctrl_step(&ctl, &m, &cmd), SWING_STATUS_EFAULT);
    CHECK(cmd.tau_Nm[0] == SWING_R_ZERO && cmd.tau_Nm[1] == SWING_R_ZERO);
    CHECK(ctl.d.faults == (SWING_CTRL_FAULT_MEAS_QD | SWING_CTRL_FAULT_MEAS_Q));
    if (!SWING_R_FIXED) {
        m.q_rad[0] = (swing_real)strtod("inf", NULL);
        CHECK_INT(swing_ctrl_step(&ctl, &m, &cmd), SWING_STATUS_EFAULT);
        CHECK(cmd.tau_Nm[0] == SWING_R_ZERO && cmd.tau_Nm[1] == SWING_R_ZERO);
    }
}

static void ctrl_should_trip_tracking_watchdog(void)
{
    static rt_fixture f;
    static swing_ctrl ctl;
    swing_meas m;
    swing_cmd cmd;
    double q[2] = {0.0, 0.0}, qd[2] = {0.0, 0.0};
    int i;
    rt_fixture_shoulder(&f, 20.0);
    f.p.err_max_rad = SWING_R_FROM_DOUBLE(0.1);
    rt_fixture_seal(&f);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_OK);
    /* the arm does not move: q_d - q grows with the trajectory until it passes 0.1 rad. The
     * reading dithers by 1e-4 rad (a live sensor on a stopped arm), so the stale rule stays
     * quiet and the watchdog is what trips. */
    for (i = 0; i < 1000; ++i) {
        q[0] = q[1] = (i & 1) ? 1e-4 : 0.0;
        set_meas(&m, q, qd);
        if (swing_ctrl_step(&ctl, &m, &cmd) < 0)
            break;
    }
    CHECK_INT(cmd.status, SWING_STATUS_ETRACKING);
    CHECK(ctl.d.faults == SWING_CTRL_FAULT_TRACKING);
    CHECK(D(ctl.d.err_peak_rad) > 0.1 && D(ctl.d.err_peak_rad) < 0.11);
    CHECK(i > 100 && i < 1000);
    CHECK_INT(swing_ctrl_step(&ctl, &m, &cmd), SWING_STATUS_ETRACKING); /* latched */
    CHECK(cmd.flags & SWING_CTRL_FLAG_SAFE);
    CHECK(!(cmd.flags & SWING_CTRL_FLAG_STO)); /* braking on the live sensor ... */
    for (i = 2; i < (int)ctl.c.brake_ticks; ++i)
        swing_ctrl_step(&ctl, &m, &cmd);
    CHECK(!(cmd.flags & SWING_CTRL_FLAG_STO));
    CHECK_INT(swing_ctrl_step(&ctl, &m, &cmd), SWING_STATUS_ETRACKING);
    CHECK(cmd.flags & SWING_CTRL_FLAG_STO); /* ... for brake_ticks, then safe torque off */
    CHECK(cmd.tau_Nm[0] == SWING_R_ZERO && cmd.tau_Nm[1] == SWING_R_ZERO);
}

/* Issue 10.6: the ETRACKING brake ends in safe torque off brake_ticks after the latch whatever
 * the uptime. diag.ticks saturates at UINT32_MAX (49.7 days at 1 kHz); preset just below it,
 * a watchdog trip there used to brake forever (the rule read ticks - fault_tick). */
static void ctrl_brake_should_end_in_sto_when_the_tick_counter_saturates(void)
{
    static rt_fixture f;
    static swing_ctrl ctl;
    swing_meas m;
    swing_cmd cmd;
    double q[2], qd[2] = {0.0, 0.0};
    swing_real qr[2];
    uint32_t i;
    rt_fixture_shoulder(&f, 20.0);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_OK);
    ctl.d.ticks = UINT32_MAX - 5u; /* caller-owned state: as after 4294967290 steps */
    swing_ctrl_reference(&ctl, 0, qr, NULL, NULL);
    q[0] = D(qr[0]) + 1.0; /* 1 rad off: the watchdog trips on this very tick */
    q[1] = D(qr[1]);
    set_meas(&m, q, qd);
    CHECK_INT(swing_ctrl_step(&ctl, &m, &cmd), SWING_STATUS_ETRACKING);
    CHECK_INT(ctl.d.fault_tick, UINT32_MAX - 5u);
    CHECK(!(cmd.flags & SWING_CTRL_FLAG_STO));
    for (i = 1; i < ctl.c.brake_ticks; ++i) {
        q[1] = D(qr[1]) + ((i & 1u) ? 1e-4 : 0.0); /* a live reading */
        set_meas(&m, q, qd);
        swing_ctrl_step(&ctl, &m, &cmd);
        if (cmd.flags & SWING_CTRL_FLAG_STO)
            break;
    }
    CHECK_INT(i, ctl.c.brake_ticks); /* braked the whole 0.5 s ... */
    CHECK(ctl.d.ticks == UINT32_MAX);  /* ... while the tick counter sat at its maximum */
    CHECK_INT(swing_ctrl_step(&ctl, &m, &cmd), SWING_STATUS_ETRACKING);
    CHECK(cmd.flags & SWING_CTRL_FLAG_STO); /* then safe torque off, exactly on time */
    CHECK(cmd.tau_Nm[0] == SWING_R_ZERO && cmd.tau_Nm[1] == SWING_R_ZERO);
    for (i = 0; i < 2000u; ++i)
        swing_ctrl_step(&ctl, &m, &cmd);
    CHECK(cmd.flags & SWING_CTRL_FLAG_STO); /* and it stays off */
    /* after a reset the next trip brakes its full time again (the count restarts at the latch) */
    CHECK_INT(swing_ctrl_reset(&ctl), SWING_STATUS_OK);
    ctl.d.ticks = UINT32_MAX;
    set_meas(&m, q, qd);
    CHECK_INT(swing_ctrl_step(&ctl, &m, &cmd), SWING_STATUS_ETRACKING);
    for (i = 1; i <= ctl.c.brake_ticks && !(cmd.flags & SWING_CTRL_FLAG_STO); ++i)
        swing_ctrl_step(&ctl, &m, &cmd);
    CHECK_INT(i, ctl.c.brake_ticks + 1u);
    CHECK(cmd.flags & SWING_CTRL_FLAG_STO);
}

/* Issue 10.6: init refuses a meas_q_max_rad beyond the angles this build's sin/cos is proven
 * for (float: 1000 rad, the range tests/rt_scalar.c sweeps); q16 wraps exactly and double is
 * libm, so they accept any storable limit. */
static void ctrl_should_refuse_angle_limit_beyond_sincos_range(void)
{
    static rt_fixture f;
    static swing_ctrl ctl;
    int is_float = !SWING_R_FIXED && sizeof(swing_real) == 4;
    rt_fixture_shoulder(&f, 20.0);
    f.p.meas_q_max_rad = SWING_R_FROM_DOUBLE(1000.0);
    rt_fixture_seal(&f);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_OK);
    f.p.meas_q_max_rad = SWING_R_FROM_DOUBLE(1000.5);
    rt_fixture_seal(&f);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), is_float ? SWING_STATUS_ERANGE : SWING_STATUS_OK);
    f.p.meas_q_max_rad = SWING_R_FROM_DOUBLE(1e7); /* the case: brake torque off by 2 N m */
    if (SWING_R_FIXED) /* about the largest q16 proves: the tick forms 6 (q_d - q), 6 (Q + Qm)
                          <= 16384 (swing_ctrl_range_ok) */
        f.p.meas_q_max_rad = SWING_R_FROM_DOUBLE(2700.0);
    rt_fixture_seal(&f);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), is_float ? SWING_STATUS_ERANGE : SWING_STATUS_OK);
    if (SWING_R_FIXED) { /* and beyond it, the proof refuses */
        f.p.meas_q_max_rad = SWING_R_FROM_DOUBLE(2740.0);
        rt_fixture_seal(&f);
        CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_ERANGE);
    }
}

/* A frozen reading while the reference moves: the stale rule (swing_ctrl.h) latches EFAULT
 * with SWING_CTRL_FAULT_STALE on the W-th unchanged tick with |qd_d| >= V, exactly, and the
 * command is zero torque (safe torque off) from that tick on. W and V from the parameters. */
static void ctrl_should_latch_stale_sensor(void)
{
    static rt_fixture f;
    static swing_ctrl ctl;
    swing_meas m;
    swing_cmd cmd;
    swing_real qr[2], qdr[2];
    double q[2] = {0.0, 0.0}, qd[2] = {0.0, 0.0};
    uint32_t k, n = 0, expect = UINT32_MAX, w;
    int st = 0;
    rt_fixture_shoulder(&f, 20.0);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_OK);
    w = (uint32_t)floor(8.0 * D(f.p.err_max_rad) * f.p.tick_hz / D(f.p.meas_qd_max_rad_s) + 0.5);
    printf("  [%s] stale rule: W = %u ticks, V = %.4f rad/s (err_max %.3g, meas_qd_max %.3g, "
           "%u Hz)\n", SWING_SCALAR_NAME, (unsigned)ctl.c.stale_ticks,
           D(swing_r_of_mag(ctl.c.stale_qd_m)), D(f.p.err_max_rad), D(f.p.meas_qd_max_rad_s),
           (unsigned)f.p.tick_hz);
    CHECK_INT(ctl.c.stale_ticks, w < 2u ? 2u : w);
    CHECK_NEAR(D(swing_r_of_mag(ctl.c.stale_qd_m)), D(f.p.meas_qd_max_rad_s) / 64.0, 1e-4);
    set_meas(&m, q, qd); /* frozen at the start posture, reading zero velocity */
    for (k = 0; k < 1000 && expect == UINT32_MAX; ++k) {
        swing_ctrl_reference(&ctl, k, qr, qdr, NULL);
        /* the rule as documented: unchanged (every tick but the first) and |qd_d| >= V */
        n = (k > 0 && swing_r_mag(qdr[0]) >= ctl.c.stale_qd_m) ? n + 1u : 0u;
        if (n >= ctl.c.stale_ticks)
            expect = k;
        st = swing_ctrl_step(&ctl, &m, &cmd);
        if (expect == UINT32_MAX)
            CHECK(st >= 0);
    }
    CHECK(expect != UINT32_MAX);
    CHECK_INT(st, SWING_STATUS_EFAULT);
    CHECK_INT(ctl.d.fault_tick, expect);
    CHECK(ctl.d.faults == SWING_CTRL_FAULT_STALE);
    CHECK((cmd.flags & SWING_CTRL_FLAG_STO) && (cmd.flags & SWING_CTRL_FLAG_SAFE));
    CHECK(cmd.tau_Nm[0] == SWING_R_ZERO && cmd.tau_Nm[1] == SWING_R_ZERO);
    q[0] = 0.3; /* the sensor comes back: still latched, still zero torque */
    set_meas(&m, q, qd);
    CHECK_INT(swing_ctrl_step(&ctl, &m, &cmd), SWING_STATUS_EFAULT);
    CHECK(cmd.tau_Nm[0] == SWING_R_ZERO && cmd.tau_Nm[1] == SWING_R_ZERO);
    CHECK_INT(swing_ctrl_reset(&ctl), SWING_STATUS_OK);
    CHECK_INT(ctl.s.sto, 0);
    CHECK_INT(ctl.s.stale_n[0], 0);
}

static void ctrl_reset_should_restore_initial_state(void)
{
    static rt_fixture f;
    static swing_ctrl ctl, fresh;
    swing_meas m;
    swing_cmd a, b;
    double q[2] = {0.01, -0.02}, qd[2] = {0.1, 0.2};
    int i;
    rt_fixture_shoulder(&f, 20.0);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_OK);
    CHECK_INT(swing_ctrl_init(&fresh, &f.p), SWING_STATUS_OK);
    set_meas(&m, q, qd);
    for (i = 0; i < 300; ++i)
        swing_ctrl_step(&ctl, &m, &a);
    m.q_rad[0] = SWING_R_FROM_DOUBLE(50.0);
    CHECK_INT(swing_ctrl_step(&ctl, &m, &a), SWING_STATUS_EFAULT);
    CHECK_INT(swing_ctrl_reset(&ctl), SWING_STATUS_OK);
    CHECK_INT(ctl.d.ticks, 0);
    CHECK_INT(ctl.d.faults, 0);
    CHECK_INT(ctl.d.sat_ticks, 0);
    CHECK(ctl.d.err_peak_rad == SWING_R_ZERO);
    set_meas(&m, q, qd);
    for (i = 0; i < 50; ++i) {
        CHECK_INT(swing_ctrl_step(&ctl, &m, &a), swing_ctrl_step(&fresh, &m, &b));
        CHECK(a.tau_Nm[0] == b.tau_Nm[0] && a.tau_Nm[1] == b.tau_Nm[1]);
    }
}

/* Follow the reference exactly through t_f: DONE from t_f on, the command stays within the
 * limits and its largest tick-to-tick change across t_f is printed. */
static double follow_through_tf(const rt_fixture *f, swing_ctrl *ctl, uint32_t extra,
                                double *jump_tf)
{
    uint32_t kf = f->p.ticks_per_seg * (f->p.n_ctrl - 3u), k;
    double prev[2] = {0, 0}, worst = 0;
    for (k = 0; k < kf + extra; ++k) {
        swing_real q[2], qd[2];
        swing_meas m;
        swing_cmd cmd;
        int st, j;
        swing_ctrl_reference(ctl, k, q, qd, NULL);
        for (j = 0; j < 2; ++j) {
            m.q_rad[j] = q[j];
            m.qd_rad_s[j] = qd[j];
        }
        st = swing_ctrl_step(ctl, &m, &cmd);
        CHECK(k < kf ? (st == SWING_STATUS_OK || st == SWING_STATUS_SATURATED)
                     : (st == SWING_STATUS_DONE || st == SWING_STATUS_SATURATED));
        CHECK(k < kf || (cmd.flags & SWING_CTRL_FLAG_DONE));
        for (j = 0; j < 2; ++j) {
            double t = D(cmd.tau_Nm[j]);
            CHECK(fabs(t) <= D(f->p.tau_max_Nm[j]));
            if (k == kf)
                *jump_tf = fmax(*jump_tf, fabs(t - prev[j]));
            if (k > 0)
                worst = fmax(worst, fabs(t - prev[j]));
            prev[j] = t;
        }
    }
    return worst;
}

static void ctrl_should_hold_final_posture_after_tf(void)
{
    static rt_fixture f;
    static swing_ctrl ctl;
    swing_real q[2], qd[2], qdd[2];
    double rq[2], rqd[2], rqdd[2], jump = 0;
    uint32_t kf;
    int j;
    rt_fixture_shoulder(&f, 20.0);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_OK);
    kf = f.p.ticks_per_seg * (f.p.n_ctrl - 3u);
    rt_ref_double(&f, kf, rq, rqd, rqdd);
    CHECK_INT(swing_ctrl_reference(&ctl, kf + 5000u, q, qd, qdd), SWING_STATUS_DONE);
    for (j = 0; j < 2; ++j) {
        CHECK_NEAR(D(q[j]), rq[j], TOL_REF_Q); /* rest to rest: the final posture */
        CHECK(qd[j] == SWING_R_ZERO && qdd[j] == SWING_R_ZERO);
    }
    follow_through_tf(&f, &ctl, 2000u, &jump);
    printf("  [%s] shoulder: torque step at t_f %.3g N m (= M qdd_d(t_f^-))\n", SWING_SCALAR_NAME,
           jump);
}

/* Closed loop with the double plant (RK4, 4 substeps per tick, zero-order hold on tau) from the
 * reference's initial state; returns the final plant state and the last status. */
static int closed_loop(const rt_fixture *f, swing_ctrl *ctl, uint32_t ticks, double x[4],
                       double *tau_peak)
{
    double dt = 1.0 / (double)f->p.tick_hz / 4.0, rq[2], rqd[2], rqdd[2];
    uint32_t k;
    int st = 0, sub, j;
    rt_ref_double(f, 0, rq, rqd, rqdd);
    x[0] = rq[0], x[1] = rq[1], x[2] = rqd[0], x[3] = rqd[1];
    *tau_peak = 0;
    for (k = 0; k < ticks; ++k) {
        swing_meas m;
        swing_cmd cmd;
        double tau[2];
        set_meas(&m, x, x + 2);
        st = swing_ctrl_step(ctl, &m, &cmd);
        for (j = 0; j < 2; ++j) {
            tau[j] = D(cmd.tau_Nm[j]);
            *tau_peak = fmax(*tau_peak, fabs(tau[j]) / D(f->p.tau_max_Nm[j]));
        }
        for (sub = 0; sub < 4; ++sub) {
            double k1[4], k2[4], k3[4], k4[4], y[4];
            int i;
            swing_model_forward(&f->mdl, x, x + 2, tau, k1 + 2);
            k1[0] = x[2], k1[1] = x[3];
            for (i = 0; i < 4; ++i) y[i] = x[i] + 0.5 * dt * k1[i];
            swing_model_forward(&f->mdl, y, y + 2, tau, k2 + 2);
            k2[0] = y[2], k2[1] = y[3];
            for (i = 0; i < 4; ++i) y[i] = x[i] + 0.5 * dt * k2[i];
            swing_model_forward(&f->mdl, y, y + 2, tau, k3 + 2);
            k3[0] = y[2], k3[1] = y[3];
            for (i = 0; i < 4; ++i) y[i] = x[i] + dt * k3[i];
            swing_model_forward(&f->mdl, y, y + 2, tau, k4 + 2);
            k4[0] = y[2], k4[1] = y[3];
            for (i = 0; i < 4; ++i)
                x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
    return st;
}

/* Throw with a planned stop (rt_fixture_add_stop; without one init refuses it): q_d, qd_d
 * continuous at t_f; the stop ends at rest. Closed loop (double plant) with a torque budget the
 * cubic throw, the stop and the hold posture fit in (20 N m: the arm comes to rest at the hold point,
 * status DONE) and with the task's 3.5 N m (gravity at the hold posture needs more: the arm
 * sags, the watchdog latches, the brake law runs brake_ticks, then safe torque off; nothing
 * exceeds the limit). */
static void ctrl_should_brake_throw_to_rest_after_tf(void)
{
    static rt_fixture f;
    static swing_ctrl ctl;
    swing_real q0[2], qd0[2], q1[2], qd1[2], qh[2], qdh[2];
    double rq[2], rqd[2], rqdd[2], x[4], peak;
    uint32_t kf;
    int j, st;
    rt_fixture_throw(&f, 20.0); /* the fixture's stop (not optimised) needs more than 8 N m */
    rt_fixture_add_stop(&f);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_OK);
    kf = f.p.ticks_per_seg * (f.p.n_ctrl - 3u);
    swing_ctrl_reference(&ctl, kf - 1u, q0, qd0, NULL);
    swing_ctrl_reference(&ctl, kf, q1, qd1, NULL);
    rt_ref_double(&f, kf, rq, rqd, rqdd);
    for (j = 0; j < 2; ++j) {
        CHECK_NEAR(D(q1[j]), rq[j], TOL_REF_Q);
        CHECK_NEAR(D(qd1[j]), rqd[j], TOL_REF_QD);
        CHECK_NEAR(D(qd1[j]), D(qd0[j]), 0.05); /* one tick of acceleration */
    }
    CHECK_INT(swing_ctrl_reference(&ctl, kf + ctl.c.n_after * ctl.c.tail_ticks, qh, qdh, NULL),
              SWING_STATUS_DONE);
    CHECK(qdh[0] == SWING_R_ZERO && qdh[1] == SWING_R_ZERO);
    /* the motion length query: t_f plus the stop; the reference is constant from there on */
    CHECK_INT(swing_ctrl_motion_ticks(&ctl), kf + ctl.c.n_after * ctl.c.tail_ticks);
    CHECK_INT(swing_ctrl_motion_ticks(NULL), 0);
    swing_ctrl_reference(&ctl, swing_ctrl_motion_ticks(&ctl) - ctl.c.tail_ticks, q0, qd0, NULL);
    CHECK(qd0[0] != SWING_R_ZERO || qd0[1] != SWING_R_ZERO); /* still braking in the last piece */
    st = closed_loop(&f, &ctl, swing_ctrl_motion_ticks(&ctl) + 2000u, x, &peak);
    printf("  [%s] throw, tau_max 20: stop %u ticks, hold q_d = [%.3f %.3f], end q = [%.3f %.3f] "
           "qd = [%.2g %.2g], status %d, peak |tau|/tau_max %.2f, watchdog peak %.3f rad\n",
           SWING_SCALAR_NAME, (unsigned)(swing_ctrl_motion_ticks(&ctl) - kf), D(qh[0]), D(qh[1]), x[0], x[1], x[2],
           x[3], st, peak, D(ctl.d.err_peak_rad));
    CHECK_INT(st, SWING_STATUS_DONE);
    CHECK(fabs(x[0] - D(qh[0])) < 0.01 && fabs(x[1] - D(qh[1])) < 0.01);
    CHECK(fabs(x[2]) < 0.01 && fabs(x[3]) < 0.01);
    CHECK(peak <= 1.0);

    rt_fixture_throw(&f, 3.5);
    rt_fixture_add_stop(&f);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_OK);
    st = closed_loop(&f, &ctl, swing_ctrl_motion_ticks(&ctl) + 4000u, x, &peak);
    printf("  [%s] throw, tau_max 3.5: stop %u ticks, end q = [%.3f %.3f] qd = [%.2g %.2g], "
           "status %d (faults 0x%x at tick %u), peak |tau|/tau_max %.2f\n",
           SWING_SCALAR_NAME, (unsigned)(swing_ctrl_motion_ticks(&ctl) - kf), x[0], x[1], x[2], x[3], st,
           (unsigned)ctl.d.faults, (unsigned)ctl.d.fault_tick, peak);
    CHECK(peak <= 1.0);
    /* the brake law ran for brake_ticks after the watchdog, then safe torque off: the arm
     * swings passively (zero torque, nothing added) */
    CHECK_INT(st, SWING_STATUS_ETRACKING);
    CHECK_INT(ctl.s.sto, 1);
    {
        swing_meas m;
        swing_cmd cmd;
        set_meas(&m, x, x + 2);
        swing_ctrl_step(&ctl, &m, &cmd);
        CHECK(cmd.tau_Nm[0] == SWING_R_ZERO && cmd.tau_Nm[1] == SWING_R_ZERO);
        CHECK(cmd.flags & SWING_CTRL_FLAG_STO);
    }
}

/* The clock is integers only: after 1e7 steps the phase is exactly what k / N, k % N give.
 * Longest motion the runtime accepts: 29 segments of 65535 ticks (1.9e6 ticks), then the tail
 * and the hold; the check runs on every tick and the reference at the last tick of the motion
 * is compared with the double spline at t = k / tick_hz. */
static void ctrl_clock_should_not_drift_over_1e7_ticks(void)
{
    static rt_fixture f;
    static swing_ctrl ctl;
    static const double bc1[4] = {0.0, 0.0, 1.0, 0.0}, bc2[4] = {0.0, 0.0, -1.0, 0.0};
    swing_meas m;
    swing_cmd cmd;
    uint32_t k, N = SWING_CTRL_MAX_SEG_TICKS, kend, bad = 0;
    rt_fixture_make(&f, SWING_CTRL_MAX_CTRL, 100000u, N, bc1, bc2, 0.01, 20.0);
    f.p.err_max_rad = SWING_R_FROM_DOUBLE(100.0);
    rt_fixture_seal(&f);
    CHECK_INT(swing_ctrl_init(&ctl, &f.p), SWING_STATUS_OK);
    kend = N * ctl.c.n_seg;
    memset(&m, 0, sizeof(m));
    for (k = 0; k < 10000000u; ++k) {
        uint32_t seg = k / N, r = k % N;
        if (seg >= ctl.c.n_seg) { /* at rest at t_f, no stop: the hold from t_f on */
            seg = ctl.c.n_seg;
            r = 0;
        }
        bad += (ctl.s.seg != seg || ctl.s.r != r);
        if (k == kend - 1u) {
            swing_real q[2], qd[2];
            double rq[2], rqd[2], rqdd[2];
            swing_ctrl_reference(&ctl, k, q, qd, NULL);
            rt_ref_double(&f, k, rq, rqd, rqdd);
            CHECK_NEAR(D(q[0]), rq[0], TOL_REF_Q);
            CHECK_NEAR(D(qd[1]), rqd[1], TOL_REF_QD);
        }
        swing_ctrl_step(&ctl, &m, &cmd);
    }
    CHECK_INT(bad, 0);
    CHECK_INT(ctl.d.ticks, 10000000);
    CHECK_INT(ctl.s.seg, ctl.c.n_seg);
}

int main(void)
{
    RUN(ctrl_should_accept_valid_params);
    RUN(ctrl_should_reject_null_and_bad_tag);
    RUN(ctrl_should_reject_bad_checksum);
    RUN(ctrl_should_reject_nonfinite_param);
    RUN(ctrl_should_reject_out_of_range_sizes);
    RUN(ctrl_should_refuse_params_beyond_tick_range);
    RUN(ctrl_should_refuse_values_beyond_the_float_bound);
    RUN(ctrl_reference_should_match_double_spline);
    RUN(ctrl_torque_should_match_double_inverse_dynamics);
    RUN(ctrl_torque_should_match_check_values);
    RUN(ctrl_should_saturate_and_count);
    RUN(ctrl_should_latch_fault_on_nan);
    RUN(ctrl_should_trip_tracking_watchdog);
    RUN(ctrl_brake_should_end_in_sto_when_the_tick_counter_saturates);
    RUN(ctrl_should_refuse_angle_limit_beyond_sincos_range);
    RUN(ctrl_should_latch_stale_sensor);
    RUN(ctrl_reset_should_restore_initial_state);
    RUN(ctrl_should_hold_final_posture_after_tf);
    RUN(ctrl_should_brake_throw_to_rest_after_tf);
    RUN(ctrl_clock_should_not_drift_over_1e7_ticks);
    printf("  [%s] worst torque difference from double on the same states: %.3g N m\n",
           SWING_SCALAR_NAME, worst_tau_diff);
    return TEST_SUMMARY();
}
