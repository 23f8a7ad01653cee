/* rt_est.c - the encoder estimator (runtime/swing_est.c) in this build's scalar type: init's
 * checks, counter wrap, tracking without lag, the glitch, stale and range faults, and the
 * recursion against a double re-implementation of swing_est.h's equations. */
#include <math.h>
#include <string.h>
#include "swing_est.h"
#include "swing_estdesign.h"
#include "swing_arith.h" /* private (tests are built with -Iruntime) */
#include "swing_test.h"

#define PI 3.14159265358979323846

/* A parameter set with only what swing_est_init reads (tick rate, measurement limits,
 * err_max, the estimator section P.est = E: a 4096-count encoder on a 16-bit counter). */
static swing_params P;
static swing_params_est E;
static swing_estdesign_out D;

static void setup(uint32_t cpt, uint32_t bits, uint32_t hz)
{
    swing_estdesign_in in;
    double st[3];
    int j, k;
    memset(&P, 0, sizeof(P));
    P.tick_hz = hz;
    P.err_max_rad = SWING_R_LIT(0.5);
    P.meas_q_max_rad = SWING_R_LIT(100.0);
    P.meas_qd_max_rad_s = SWING_R_LIT(100.0);
    memset(&in, 0, sizeof(in));
    in.counts_per_turn = cpt;
    in.counter_bits = bits;
    in.tick_hz = hz;
    in.meas_qd_max_rad_s = 100.0;
    in.acc_white_rad_s2[0] = 0.12;
    in.acc_white_rad_s2[1] = 0.97;
    in.acc_walk_rad_s2[0] = 1.2;
    in.acc_walk_rad_s2[1] = 9.7;
    in.hold_factor = 0.01;
    CHECK_INT(swing_estdesign(&in, &D), SWING_STATUS_OK);
    memset(&E, 0, sizeof(E));
    E.counts_per_turn = cpt;
    E.counter_bits = bits;
    E.glitch_counts = D.glitch_counts;
    for (j = 0; j < 2; j++) {
        swing_estdesign_stored(D.L[j], st);
        for (k = 0; k < 3; k++)
            E.L[j][k] = SWING_R_FROM_DOUBLE(st[k]);
        swing_estdesign_stored(D.L_hold[j], st);
        for (k = 0; k < 3; k++)
            E.L_hold[j][k] = SWING_R_FROM_DOUBLE(st[k]);
    }
    P.sections = SWING_PARAMS_SEC_EST;
    P.est = E;
}

/* swing_est_init of P with the estimator section e instead of E */
static int init_e(swing_est *est, const swing_params_est *e)
{
    static swing_params q;
    q = P;
    q.est = *e;
    return swing_est_init(est, &q);
}

static uint32_t count_of(double q, uint32_t cpt, uint32_t bits, uint32_t c0)
{
    double n = floor(q / (2.0 * PI / cpt) + 0.5);
    uint64_t mask = bits >= 32 ? 0xFFFFFFFFull : (1ull << bits) - 1ull;
    return (uint32_t)(((uint64_t)c0 + (uint64_t)(int64_t)n) & mask);
}

/* The design's gains are stable and within the runtime's ranges; the filter is faster than the
 * controller in motion and slower in the hold. */
static void estdesign_should_give_stable_gains(void)
{
    int j;
    setup(4096, 16, 1000);
    for (j = 0; j < 2; j++) {
        CHECK(D.pole_abs[j] < 1.0);
        CHECK(D.pole_abs_hold[j] < 1.0);
        CHECK(D.pole_abs_hold[j] > D.pole_abs[j]);
        CHECK(D.L[j][0] > 0 && D.L[j][0] <= 1 && D.L[j][1] > 0 && D.L[j][1] < 0.25 &&
              D.L[j][2] > 0 && D.L[j][2] < 0.25);
        printf("  joint %d: L %.4g %.4g %.4g (|pole| %.5f), hold %.4g %.4g %.4g (|pole| %.5f), "
               "sd q %.2e rad, qd %.2e rad/s\n", j + 1, D.L[j][0], D.L[j][1], D.L[j][2],
               D.pole_abs[j], D.L_hold[j][0], D.L_hold[j][1], D.L_hold[j][2], D.pole_abs_hold[j],
               D.sd_q_rad[j], D.sd_qd_rad_s[j]);
    }
    CHECK_INT(D.glitch_counts, 68u); /* ceil(100 / (2 pi / 4096 * 1000)) + 2 */
}

/* Init refuses every field outside its range, and NULLs. */
static void est_init_should_refuse_bad_sections(void)
{
    static swing_est est;
    swing_params_est e;
    setup(4096, 16, 1000);
    CHECK_INT(swing_est_init(&est, &P), SWING_STATUS_OK);
    CHECK_INT(swing_est_init(NULL, &P), SWING_STATUS_EINVAL);
    CHECK_INT(swing_est_init(&est, NULL), SWING_STATUS_EINVAL);
    {   /* a set without the section (SWING_PARAMS_SEC_EST not in sections) */
        static swing_params q;
        q = P;
        q.sections = 0;
        CHECK_INT(swing_est_init(&est, &q), SWING_STATUS_EFORMAT);
        q.sections = SWING_PARAMS_SEC_STOP;
        CHECK_INT(swing_est_init(&est, &q), SWING_STATUS_EFORMAT);
    }
    e = E;
    e.counts_per_turn = 31;
    CHECK_INT(init_e(&est, &e), SWING_STATUS_ERANGE);
    e = E;
    e.counts_per_turn = 1048577;
    CHECK_INT(init_e(&est, &e), SWING_STATUS_ERANGE);
    e = E;
    e.counter_bits = 7;
    CHECK_INT(init_e(&est, &e), SWING_STATUS_ERANGE);
    e = E;
    e.counter_bits = 33;
    CHECK_INT(init_e(&est, &e), SWING_STATUS_ERANGE);
    e = E;
    e.glitch_counts = 0;
    CHECK_INT(init_e(&est, &e), SWING_STATUS_ERANGE);
    e = E;
    e.counter_bits = 8; /* 68 >= 2^6 */
    CHECK_INT(init_e(&est, &e), SWING_STATUS_ERANGE);
    e = E;
    e.L[0][0] = SWING_R_ZERO;
    CHECK_INT(init_e(&est, &e), SWING_STATUS_ERANGE);
    e = E;
    e.L[1][0] = SWING_R_LIT(1.5);
    CHECK_INT(init_e(&est, &e), SWING_STATUS_ERANGE);
    e = E;
    e.L_hold[0][1] = SWING_R_LIT(-1.0);
    CHECK_INT(init_e(&est, &e), SWING_STATUS_ERANGE);
    e = E;
    e.L[1][2] = SWING_R_LIT(16384.0);
    CHECK_INT(init_e(&est, &e), SWING_STATUS_ERANGE);
    if (!SWING_R_FIXED) {
        e = E;
        e.L[0][1] = SWING_R_FROM_DOUBLE((double)NAN);
        CHECK_INT(init_e(&est, &e), SWING_STATUS_ENONFINITE);
    }
    /* not started: step refuses */
    {
        uint32_t c[2] = {0, 0};
        swing_real a[2] = {SWING_R_ZERO, SWING_R_ZERO};
        swing_meas m;
        CHECK_INT(swing_est_init(&est, &P), SWING_STATUS_OK);
        CHECK_INT(swing_est_step(&est, c, a, 0, &m), SWING_STATUS_EINVAL);
        CHECK_INT(swing_est_step(NULL, c, a, 0, &m), SWING_STATUS_EINVAL);
    }
}

/* The equations of swing_est.h in double (the reference the builds are compared with). */
typedef struct ref_est {
    double dq[2], w[2], d[2];
    int64_t pos[2];
    uint32_t last[2];
} ref_est;

static void ref_step(ref_est *r, const uint32_t c[2], const double a[2], int hold, uint32_t bits,
                     uint32_t cpt, uint32_t hz, double q0[2], double q[2], double qd[2])
{
    double rpc = 2.0 * PI / cpt, acc_k = 1.0 / (rpc * hz * hz);
    int j;
    for (j = 0; j < 2; j++) {
        const double *L = hold ? D.L_hold[j] : D.L[j];
        uint32_t sh = 32u - bits;
        int32_t dc = (int32_t)((c[j] - r->last[j]) << sh) >> sh;
        double s = acc_k * a[j] + r->d[j], in;
        in = dc - (r->dq[j] + r->w[j] + 0.5 * s);
        r->dq[j] = L[0] * in - in;
        r->w[j] += s + L[1] * in;
        r->d[j] += L[2] * in;
        r->pos[j] += dc;
        r->last[j] = c[j];
        q[j] = q0[j] + rpc * ((double)r->pos[j] + r->dq[j]);
        qd[j] = rpc * hz * r->w[j];
    }
}

/* A fast swing through the counter's wrap (16-bit counter, 4096 counts/turn: 65536 wraps at
 * 16 turns; the start sits 40 counts below it), q = q0 + v t + a t^2 / 2 with the commanded
 * acceleration known: the estimate agrees with the double equations (tolerance per build) and
 * with the true motion (no lag: within a count and 2 % of the speed after 0.2 s); then the
 * hold gains on DONE. */
static void est_should_track_through_the_wrap_without_lag(void)
{
    static swing_est est;
    ref_est ref;
    const uint32_t cpt = 4096, bits = 16, hz = 1000, c0 = 65536u - 40u;
    const double acc[2] = {30.0, -80.0}, v0[2] = {-2.0, 4.0};
    double q0[2] = {0.3, -0.2}, tol_q = SWING_R_FIXED ? 2e-4 : (sizeof(swing_real) == 4 ? 2e-5 : 1e-12);
    double tol_qd = SWING_R_FIXED ? 2e-2 : (sizeof(swing_real) == 4 ? 2e-3 : 1e-9);
    double dq_max = 0, dqd_max = 0, eq_max = 0, eqd_max = 0;
    uint32_t c[2], wraps = 0;
    swing_real q0r[2], ar[2];
    int k, j;
    setup(cpt, bits, hz);
    CHECK_INT(swing_est_init(&est, &P), SWING_STATUS_OK);
    memset(&ref, 0, sizeof(ref));
    for (j = 0; j < 2; j++) {
        /* the start angle is a count's own angle (homing) */
        q0[j] = 2.0 * PI / cpt * floor(q0[j] / (2.0 * PI / cpt) + 0.5);
        q0r[j] = SWING_R_FROM_DOUBLE(q0[j]);
        c[j] = c0;
        ref.last[j] = c0;
    }
    CHECK_INT(swing_est_start(&est, c, q0r), SWING_STATUS_OK);
    for (k = 1; k <= 600; k++) {
        double t = (double)k / hz, qt[2], qdt[2], qr[2], qdr[2], ad[2];
        swing_meas m;
        for (j = 0; j < 2; j++) {
            double tt = t < 0.5 ? t : 0.5; /* constant acceleration for 0.5 s, then constant v */
            qt[j] = q0[j] + v0[j] * t + 0.5 * acc[j] * tt * tt + acc[j] * 0.5 * (t - tt);
            qdt[j] = v0[j] + acc[j] * tt;
            ad[j] = (t - 1.0 / hz) < 0.5 ? acc[j] : 0.0; /* last tick's command */
            ar[j] = SWING_R_FROM_DOUBLE(ad[j]);
            {
                uint32_t cn = count_of(qt[j] - q0[j], cpt, bits, c0);
                if ((cn > c[j] ? cn - c[j] : c[j] - cn) > 32768u)
                    wraps++;
                c[j] = cn;
            }
        }
        CHECK_INT(swing_est_step(&est, c, ar, 0, &m), SWING_STATUS_OK);
        ref_step(&ref, c, ad, 0, bits, cpt, hz, q0, qr, qdr);
        for (j = 0; j < 2; j++) {
            dq_max = fmax(dq_max, fabs(SWING_R_TO_DOUBLE(m.q_rad[j]) - qr[j]));
            dqd_max = fmax(dqd_max, fabs(SWING_R_TO_DOUBLE(m.qd_rad_s[j]) - qdr[j]));
            if (k > 200) {
                eq_max = fmax(eq_max, fabs(SWING_R_TO_DOUBLE(m.q_rad[j]) - qt[j]));
                eqd_max = fmax(eqd_max, fabs(SWING_R_TO_DOUBLE(m.qd_rad_s[j]) - qdt[j]) /
                                            fabs(qdt[j]));
            }
        }
    }
    printf("  %s: vs the double equations %.2e rad, %.2e rad/s; vs the motion %.2e rad "
           "(%.2f counts), %.2f %% of the speed; the counter wrapped %u times\n",
           SWING_SCALAR_NAME, dq_max, dqd_max, eq_max, eq_max / (2 * PI / cpt), 100 * eqd_max,
           (unsigned)wraps);
    CHECK(dq_max <= tol_q);
    CHECK(dqd_max <= tol_qd);
    CHECK(eq_max <= 2.0 * PI / cpt);
    CHECK(eqd_max <= 0.02);
    CHECK_INT(est.s.faults, 0);
    CHECK(wraps >= 2);
}

/* One reading glitch_counts + 1 counts off latches GLITCH on that tick: the output is a
 * reading swing_ctrl refuses, and stays so; start clears it. */
static void est_glitch_should_latch_until_start(void)
{
    static swing_est est;
    uint32_t c[2] = {100, 200};
    swing_real a[2] = {SWING_R_ZERO, SWING_R_ZERO}, q0[2] = {SWING_R_ZERO, SWING_R_ZERO};
    swing_meas m;
    int k;
    setup(4096, 16, 1000);
    CHECK_INT(swing_est_init(&est, &P), SWING_STATUS_OK);
    CHECK_INT(swing_est_start(&est, c, q0), SWING_STATUS_OK);
    for (k = 0; k < 10; k++)
        CHECK_INT(swing_est_step(&est, c, a, 0, &m), SWING_STATUS_OK);
    c[1] += D.glitch_counts; /* the largest allowed jump: the prediction is 68 counts off too */
    CHECK_INT(swing_est_step(&est, c, a, 0, &m), SWING_STATUS_OK);
    c[1] -= D.glitch_counts;
    CHECK_INT(swing_est_start(&est, c, q0), SWING_STATUS_OK);
    c[0] += D.glitch_counts + 1u;
    CHECK_INT(swing_est_step(&est, c, a, 0, &m), SWING_STATUS_EFAULT);
    CHECK_INT(est.s.faults, SWING_EST_FAULT_GLITCH);
    CHECK(!(swing_r_mag(m.q_rad[0]) <= swing_r_mag(P.meas_q_max_rad)));
    c[0] -= D.glitch_counts + 1u;
    CHECK_INT(swing_est_step(&est, c, a, 0, &m), SWING_STATUS_EFAULT);
    CHECK_INT(swing_est_start(&est, c, q0), SWING_STATUS_OK);
    CHECK_INT(swing_est_step(&est, c, a, 0, &m), SWING_STATUS_OK);
    /* a counter wrap is not a glitch: 65535 -> 0 is one count */
    c[0] = 65535u;
    CHECK_INT(swing_est_start(&est, c, q0), SWING_STATUS_OK);
    c[0] = 0u;
    CHECK_INT(swing_est_step(&est, c, a, 0, &m), SWING_STATUS_OK);
    CHECK_INT(est.s.j[0].pos, 1);
}

/* Stale rule on counts: a joint moving at 3 rad/s whose count freezes trips STALE after W
 * unchanged ticks; a joint at rest never does. */
static void est_frozen_count_should_trip_the_stale_rule(void)
{
    static swing_est est;
    uint32_t c[2] = {0, 0}, k, frozen = 0, tripped = 0;
    swing_real a[2] = {SWING_R_ZERO, SWING_R_ZERO}, q0[2] = {SWING_R_ZERO, SWING_R_ZERO};
    swing_meas m;
    setup(4096, 32, 1000);
    CHECK_INT(swing_est_init(&est, &P), SWING_STATUS_OK);
    CHECK_INT(est.c.stale_ticks, 40u); /* round(8 0.5 1000 / 100) */
    CHECK_INT(swing_est_start(&est, c, q0), SWING_STATUS_OK);
    for (k = 1; k < 2000 && !tripped; k++) {
        if (k < 500)
            c[0] = count_of(3.0 * k / 1000.0, 4096, 32, 0);
        else if (!frozen)
            frozen = k;
        if (swing_est_step(&est, c, a, 0, &m) != SWING_STATUS_OK)
            tripped = k;
    }
    printf("  frozen on tick %u, STALE on tick %u (W = %u)\n", (unsigned)frozen,
           (unsigned)tripped, (unsigned)est.c.stale_ticks);
    CHECK_INT(est.s.faults, SWING_EST_FAULT_STALE);
    CHECK(tripped >= frozen + est.c.stale_ticks - 1u && tripped <= frozen + est.c.stale_ticks);
    /* at rest: 5 s of the same count, no fault */
    CHECK_INT(swing_est_start(&est, c, q0), SWING_STATUS_OK);
    for (k = 0; k < 5000; k++)
        CHECK_INT(swing_est_step(&est, c, a, SWING_CTRL_FLAG_DONE, &m), SWING_STATUS_OK);
}

/* swing_est_tick = swing_est_step with a = ctl's v, plus M(q2)^-1 (tau - tau_law) when the
 * applied command differs from the law's (a clipped tick): the same state as swing_est_step
 * given that acceleration computed in double (model of the shipped tasks, q2 = 0.7 rad). */
static void est_tick_should_add_the_clip_acceleration(void)
{
    static swing_est e1, e2;
    static swing_params pm;
    static swing_ctrl ctl;
    const double al = 0.20375, be = 0.0625, de = 0.04125, q2 = 0.7, dt0 = 0.6, dt1 = -0.3;
    uint32_t c[2] = {1000, 2000};
    swing_real q0[2], a[2];
    swing_cmd last;
    swing_meas m1, m2;
    double m11 = al + 2 * be * cos(q2), m12 = de + be * cos(q2), det = m11 * de - m12 * m12;
    double tol = SWING_R_FIXED ? 1e-3 : (sizeof(swing_real) == 4 ? 1e-5 : 1e-9);
    int j;
    setup(4096, 16, 1000);
    pm = P;
    pm.model[0] = SWING_R_FROM_DOUBLE(al);
    pm.model[1] = SWING_R_FROM_DOUBLE(be);
    pm.model[2] = SWING_R_FROM_DOUBLE(de);
    q0[0] = SWING_R_ZERO;
    q0[1] = SWING_R_FROM_DOUBLE(2.0 * PI / 4096 * floor(q2 / (2.0 * PI / 4096) + 0.5));
    CHECK_INT(swing_est_init(&e1, &pm), SWING_STATUS_OK);
    CHECK_INT(swing_est_init(&e2, &pm), SWING_STATUS_OK);
    CHECK_INT(swing_est_start(&e1, c, q0), SWING_STATUS_OK);
    CHECK_INT(swing_est_start(&e2, c, q0), SWING_STATUS_OK);
    memset(&ctl, 0, sizeof(ctl));
    ctl.s.qdd_cmd[0] = SWING_R_FROM_DOUBLE(3.0);
    ctl.s.qdd_cmd[1] = SWING_R_FROM_DOUBLE(-5.0);
    ctl.s.tau_law[0] = SWING_R_FROM_DOUBLE(2.5);
    ctl.s.tau_law[1] = SWING_R_FROM_DOUBLE(1.0);
    last.tau_Nm[0] = SWING_R_FROM_DOUBLE(2.5 + dt0);
    last.tau_Nm[1] = SWING_R_FROM_DOUBLE(1.0 + dt1);
    last.flags = SWING_CTRL_FLAG_SATURATED;
    last.status = SWING_STATUS_SATURATED;
    {
        double qq2 = SWING_R_TO_DOUBLE(q0[1]);
        m11 = al + 2 * be * cos(qq2);
        m12 = de + be * cos(qq2);
        det = m11 * de - m12 * m12;
    }
    a[0] = SWING_R_FROM_DOUBLE(3.0 + (de * dt0 - m12 * dt1) / det);
    a[1] = SWING_R_FROM_DOUBLE(-5.0 + (m11 * dt1 - m12 * dt0) / det);
    CHECK_INT(swing_est_tick(&e1, c, &ctl, &last, &m1), SWING_STATUS_OK);
    CHECK_INT(swing_est_step(&e2, c, a, last.flags, &m2), SWING_STATUS_OK);
    for (j = 0; j < 2; j++) {
        CHECK_NEAR(SWING_R_TO_DOUBLE(m1.qd_rad_s[j]), SWING_R_TO_DOUBLE(m2.qd_rad_s[j]), tol);
        printf("  joint %d: qd %.6f (tick) vs %.6f (step with the double correction)\n", j + 1,
               SWING_R_TO_DOUBLE(m1.qd_rad_s[j]), SWING_R_TO_DOUBLE(m2.qd_rad_s[j]));
    }
    /* without the correction (v alone) the estimate is measurably elsewhere */
    {
        static swing_est e3;
        swing_meas m3;
        CHECK_INT(swing_est_init(&e3, &pm), SWING_STATUS_OK);
        CHECK_INT(swing_est_start(&e3, c, q0), SWING_STATUS_OK);
        CHECK_INT(swing_est_step(&e3, c, ctl.s.qdd_cmd, last.flags, &m3), SWING_STATUS_OK);
        printf("  without the correction: qd %.6f %.6f\n", SWING_R_TO_DOUBLE(m3.qd_rad_s[0]),
               SWING_R_TO_DOUBLE(m3.qd_rad_s[1]));
        for (j = 0; j < 2; j++)
            CHECK(fabs(SWING_R_TO_DOUBLE(m3.qd_rad_s[j]) - SWING_R_TO_DOUBLE(m1.qd_rad_s[j])) >
                  5.0 * tol);
    }
    /* the first tick (no command yet): a = 0 */
    CHECK_INT(swing_est_start(&e1, c, q0), SWING_STATUS_OK);
    CHECK_INT(swing_est_tick(&e1, c, NULL, NULL, &m1), SWING_STATUS_OK);
    CHECK_NEAR(SWING_R_TO_DOUBLE(m1.qd_rad_s[0]), 0.0, 0.0);
}

/* The clip correction uses the model of the tick that made the last command: on the first tick
 * after t_f (the clock already in the stop's first piece, r = 0) that was the motion's model,
 * not the one after t_f; one tick later, the one after t_f. */
static void est_tick_should_use_the_last_commands_model_at_t_f(void)
{
    static swing_est e1, e2;
    static swing_params pm;
    static swing_ctrl ctl;
    static swing_pval after[7];
    const double al = 0.20375, be = 0.0625, de = 0.04125, dt0 = 0.6, dt1 = -0.3;
    const double al2 = 0.10375, be2 = 0.03125, de2 = 0.02125; /* the payload released */
    uint32_t c[2] = {1000, 2000};
    swing_real q0[2], a[2];
    swing_cmd last;
    swing_meas m1, m2;
    double tol = SWING_R_FIXED ? 1e-3 : (sizeof(swing_real) == 4 ? 1e-5 : 1e-9);
    int j, r;
    setup(4096, 16, 1000);
    pm = P;
    pm.model[0] = SWING_R_FROM_DOUBLE(al);
    pm.model[1] = SWING_R_FROM_DOUBLE(be);
    pm.model[2] = SWING_R_FROM_DOUBLE(de);
    after[0] = SWING_R_FROM_DOUBLE(al2);
    after[1] = SWING_R_FROM_DOUBLE(be2);
    after[2] = SWING_R_FROM_DOUBLE(de2);
    q0[0] = q0[1] = SWING_R_ZERO;
    for (r = 0; r < 2; r++) {
        /* r = 0: the last command was the motion's last tick; r = 1: the stop's first */
        double A = r ? al2 : al, B = r ? be2 : be, D_ = r ? de2 : de;
        double m11 = A + 2 * B, m12 = D_ + B, det = m11 * D_ - m12 * m12;
        memset(&ctl, 0, sizeof(ctl));
        ctl.c.p = &pm;
        ctl.c.n_seg = 4;
        ctl.s.seg = 4;
        ctl.s.r = (uint32_t)r;
        ctl.s.cur.model = after;
        ctl.s.qdd_cmd[0] = SWING_R_FROM_DOUBLE(3.0);
        ctl.s.qdd_cmd[1] = SWING_R_FROM_DOUBLE(-5.0);
        ctl.s.tau_law[0] = SWING_R_FROM_DOUBLE(2.5);
        ctl.s.tau_law[1] = SWING_R_FROM_DOUBLE(1.0);
        last.tau_Nm[0] = SWING_R_FROM_DOUBLE(2.5 + dt0);
        last.tau_Nm[1] = SWING_R_FROM_DOUBLE(1.0 + dt1);
        last.flags = SWING_CTRL_FLAG_SATURATED | (r ? SWING_CTRL_FLAG_DONE : 0u);
        last.status = SWING_STATUS_SATURATED;
        a[0] = SWING_R_FROM_DOUBLE(3.0 + (D_ * dt0 - m12 * dt1) / det);
        a[1] = SWING_R_FROM_DOUBLE(-5.0 + (m11 * dt1 - m12 * dt0) / det);
        CHECK_INT(swing_est_init(&e1, &pm), SWING_STATUS_OK);
        CHECK_INT(swing_est_init(&e2, &pm), SWING_STATUS_OK);
        CHECK_INT(swing_est_start(&e1, c, q0), SWING_STATUS_OK);
        CHECK_INT(swing_est_start(&e2, c, q0), SWING_STATUS_OK);
        CHECK_INT(swing_est_tick(&e1, c, &ctl, &last, &m1), SWING_STATUS_OK);
        CHECK_INT(swing_est_step(&e2, c, a, last.flags, &m2), SWING_STATUS_OK);
        for (j = 0; j < 2; j++)
            CHECK_NEAR(SWING_R_TO_DOUBLE(m1.qd_rad_s[j]), SWING_R_TO_DOUBLE(m2.qd_rad_s[j]), tol);
    }
}

/* swing_est_tick takes the hold gains only in the final hold: DONE in last's flags with ctl's
 * clock in a planned stop's piece (cur.len > 0) runs the motion's gains, the same state as
 * swing_est_step without DONE; with cur.len = 0 (the final hold) the hold's, as step with DONE.
 * The two gain sets differ measurably after a few ticks with the count moving. */
static void est_tick_should_take_the_hold_gains_only_in_the_final_hold(void)
{
    static swing_est et, es;
    static swing_ctrl ctl;
    uint32_t c[2] = {1000, 2000}, k;
    swing_real q0[2] = {SWING_R_ZERO, SWING_R_ZERO};
    swing_cmd last;
    swing_meas mt, ms;
    double gap = 0;
    int hold, j;
    setup(4096, 16, 1000);
    memset(&ctl, 0, sizeof(ctl));
    ctl.s.qdd_cmd[0] = SWING_R_FROM_DOUBLE(2.0);
    ctl.s.qdd_cmd[1] = SWING_R_FROM_DOUBLE(-3.0);
    memset(&last, 0, sizeof(last));
    last.flags = SWING_CTRL_FLAG_DONE;
    last.status = SWING_STATUS_DONE;
    for (hold = 0; hold < 2; hold++) {
        ctl.s.cur.len = hold ? 0u : 128u; /* a stop's piece, or the final hold */
        CHECK_INT(swing_est_init(&et, &P), SWING_STATUS_OK);
        CHECK_INT(swing_est_init(&es, &P), SWING_STATUS_OK);
        CHECK_INT(swing_est_start(&et, c, q0), SWING_STATUS_OK);
        CHECK_INT(swing_est_start(&es, c, q0), SWING_STATUS_OK);
        for (k = 1; k <= 20; k++) {
            uint32_t cc[2] = {c[0] + k, c[1] - 2u * k}; /* moving: the innovation is not 0 */
            CHECK_INT(swing_est_tick(&et, cc, &ctl, &last, &mt), SWING_STATUS_OK);
            CHECK_INT(swing_est_step(&es, cc, ctl.s.qdd_cmd, hold ? SWING_CTRL_FLAG_DONE : 0u,
                                     &ms), SWING_STATUS_OK);
            for (j = 0; j < 2; j++) {
                CHECK(swing_r_same(mt.q_rad[j], ms.q_rad[j]));
                CHECK(swing_r_same(mt.qd_rad_s[j], ms.qd_rad_s[j]));
            }
        }
        /* the other gain set gives another estimate (so the checks above can fail) */
        CHECK_INT(swing_est_start(&es, c, q0), SWING_STATUS_OK);
        for (k = 1; k <= 20; k++) {
            uint32_t cc[2] = {c[0] + k, c[1] - 2u * k};
            CHECK_INT(swing_est_step(&es, cc, ctl.s.qdd_cmd, hold ? 0u : SWING_CTRL_FLAG_DONE,
                                     &ms), SWING_STATUS_OK);
        }
        for (j = 0; j < 2; j++)
            gap = fmax(gap, fabs(SWING_R_TO_DOUBLE(mt.qd_rad_s[j]) -
                                 SWING_R_TO_DOUBLE(ms.qd_rad_s[j])));
        printf("  %s: qd %.4f %.4f, the other gains' %.4f %.4f rad/s\n",
               hold ? "final hold (hold gains)" : "stop piece (motion gains)",
               SWING_R_TO_DOUBLE(mt.qd_rad_s[0]), SWING_R_TO_DOUBLE(mt.qd_rad_s[1]),
               SWING_R_TO_DOUBLE(ms.qd_rad_s[0]), SWING_R_TO_DOUBLE(ms.qd_rad_s[1]));
        CHECK(gap > 0.01);
    }
}

/* Only the low counter_bits bits count, for every width 8..32: across the wrap 2^bits - 1 -> 0,
 * with the unused high bits of the reading changing, each tick is one count forward or back. */
static void est_wrap_should_count_one_per_step_for_every_counter_width(void)
{
    static swing_est est;
    static const uint32_t widths[] = {8u, 12u, 24u, 31u, 32u};
    swing_real a[2] = {SWING_R_ZERO, SWING_R_ZERO}, q0[2] = {SWING_R_ZERO, SWING_R_ZERO};
    swing_meas m;
    uint32_t w, k;
    for (w = 0; w < sizeof widths / sizeof widths[0]; w++) {
        uint32_t bits = widths[w];
        uint32_t mask = bits >= 32u ? 0xFFFFFFFFu : (1u << bits) - 1u, c[2];
        setup(bits < 12u ? 512u : 4096u, bits, 1000); /* 8 bits: 68 glitch counts do not fit */
        CHECK_INT(swing_est_init(&est, &P), SWING_STATUS_OK);
        c[0] = mask - 2u;           /* forward across the wrap */
        c[1] = 1u;                  /* backward across it */
        CHECK_INT(swing_est_start(&est, c, q0), SWING_STATUS_OK);
        for (k = 1; k <= 6; k++) {
            uint32_t junk = bits >= 32u ? 0u : (k * 0x9E3779B9u) & ~mask;
            c[0] = ((mask - 2u + k) & mask) | junk;
            c[1] = ((1u - k) & mask) | junk;
            CHECK_INT(swing_est_step(&est, c, a, 0, &m), SWING_STATUS_OK);
            CHECK_INT(est.s.j[0].pos, (int32_t)k);
            CHECK_INT(est.s.j[1].pos, -(int32_t)k);
        }
    }
}

/* swing_est_step clips the acceleration it is given to +-16384 rad/s^2 (the tick's proven
 * range; float/double: NaN as 0): a far larger one gives the same estimate as the bound, and
 * the estimate differs from a = 0 (the clip is not a zeroing). */
static void est_step_should_clip_the_acceleration(void)
{
    static swing_est e1, e2, e3;
    uint32_t c[2] = {500, 600};
    swing_real q0[2] = {SWING_R_ZERO, SWING_R_ZERO}, big[2], lim[2], zero[2];
    swing_meas m1, m2, m3;
    int j;
    setup(4096, 16, 1000);
    big[0] = SWING_R_FROM_DOUBLE(SWING_R_FIXED ? 32000.0 : 1e9);
    big[1] = SWING_R_FROM_DOUBLE(SWING_R_FIXED ? -32000.0 : -1e9);
    lim[0] = SWING_R_FROM_DOUBLE(16384.0 - (SWING_R_FIXED ? 1.0 / 65536.0 : 0.0));
    lim[1] = SWING_R_FROM_DOUBLE(-16384.0 + (SWING_R_FIXED ? 1.0 / 65536.0 : 0.0));
    zero[0] = zero[1] = SWING_R_ZERO;
    CHECK_INT(swing_est_init(&e1, &P), SWING_STATUS_OK);
    CHECK_INT(swing_est_init(&e2, &P), SWING_STATUS_OK);
    CHECK_INT(swing_est_init(&e3, &P), SWING_STATUS_OK);
    CHECK_INT(swing_est_start(&e1, c, q0), SWING_STATUS_OK);
    CHECK_INT(swing_est_start(&e2, c, q0), SWING_STATUS_OK);
    CHECK_INT(swing_est_start(&e3, c, q0), SWING_STATUS_OK);
    CHECK_INT(swing_est_step(&e1, c, big, 0, &m1), SWING_STATUS_OK);
    CHECK_INT(swing_est_step(&e2, c, lim, 0, &m2), SWING_STATUS_OK);
    CHECK_INT(swing_est_step(&e3, c, zero, 0, &m3), SWING_STATUS_OK);
    for (j = 0; j < 2; j++) {
        CHECK_NEAR(SWING_R_TO_DOUBLE(m1.qd_rad_s[j]), SWING_R_TO_DOUBLE(m2.qd_rad_s[j]),
                   SWING_R_FIXED ? 1e-3 : 1e-6);
        CHECK(fabs(SWING_R_TO_DOUBLE(m1.qd_rad_s[j]) - SWING_R_TO_DOUBLE(m3.qd_rad_s[j])) > 1.0);
    }
#if !SWING_R_FIXED
    {
        swing_real nan2[2];
        nan2[0] = nan2[1] = (swing_real)NAN;
        CHECK_INT(swing_est_start(&e1, c, q0), SWING_STATUS_OK);
        CHECK_INT(swing_est_step(&e1, c, nan2, 0, &m1), SWING_STATUS_OK);
        for (j = 0; j < 2; j++)
            CHECK_NEAR(SWING_R_TO_DOUBLE(m1.qd_rad_s[j]), SWING_R_TO_DOUBLE(m3.qd_rad_s[j]), 0.0);
    }
#endif
}

int main(void)
{
    printf("swing_est, %s build\n", SWING_SCALAR_NAME);
    RUN(estdesign_should_give_stable_gains);
    RUN(est_init_should_refuse_bad_sections);
    RUN(est_should_track_through_the_wrap_without_lag);
    RUN(est_glitch_should_latch_until_start);
    RUN(est_wrap_should_count_one_per_step_for_every_counter_width);
    RUN(est_frozen_count_should_trip_the_stale_rule);
    RUN(est_tick_should_add_the_clip_acceleration);
    RUN(est_tick_should_use_the_last_commands_model_at_t_f);
    RUN(est_tick_should_take_the_hold_gains_only_in_the_final_hold);
    RUN(est_step_should_clip_the_acceleration);
    return TEST_SUMMARY();
}
