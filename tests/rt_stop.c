/* rt_stop.c - the planned stop after t_f in the runtime (format v2, SWING_PARAMS_SEC_STOP;
 * issue 12 item 1 runtime side), built once per scalar type. The throw fixture (release at
 * qd = [-3, -6] rad/s) gets a stop spline fitted here to its release state: its first three
 * points from q, qd, qdd at t_f (report eq. 1.20, 1.21), its last three equal (rest). Checked:
 * continuity of q, qd, qdd at t_f, rest and hold at the end, the model switch at t_f, that the
 * checksum covers every new field, and init's refusals. */
#include <stdio.h>
#include <stdlib.h>
#include "rt_fixture.h"
#include "swing_test.h"

#define STOP_N 8u      /* stop control points per joint */
#define STOP_SEG 100u  /* stop ticks per segment at 1 kHz: the stop lasts 0.5 s */

/* tolerances of the stored reference against the double spline, per build */
#define TOL_Q (SWING_R_FIXED ? 2e-4 : sizeof(swing_real) == 4 ? 2e-5 : 1e-12)
#define TOL_QD (SWING_R_FIXED ? 5e-3 : sizeof(swing_real) == 4 ? 2e-4 : 1e-9)
#define TOL_QDD (SWING_R_FIXED ? 0.1 : sizeof(swing_real) == 4 ? 5e-3 : 1e-6)
#define TOL_TAU (SWING_R_FIXED ? 0.01 : sizeof(swing_real) == 4 ? 2e-4 : 1e-9)

static double D(swing_real x)
{
    return SWING_R_TO_DOUBLE(x);
}

/* release state of the fixture (double, from the stored points) and the stop fitted to it */
typedef struct stop_case {
    rt_fixture f;
    double rel[3][2]; /* q, qd, qdd at t_f per joint */
    double q_end[2];  /* where the stop rests */
    double model_after[7];
} stop_case;

/* Points P0..P2 of a uniform cubic B-spline with segment h that start at (q, qd, qdd):
 * q = (P0 + 4 P1 + P2) / 6, qd = (P2 - P0) / (2h), qdd = (P0 - 2 P1 + P2) / h^2. */
static void start_points(double q, double qd, double qdd, double h, double P[3])
{
    double p1 = q - h * h * qdd / 6.0, mid = 3.0 * q - 2.0 * p1; /* (P0 + P2) / 2 */
    P[0] = mid - h * qd;
    P[1] = p1;
    P[2] = mid + h * qd;
}

static void stop_make(stop_case *sc)
{
    rt_fixture *f = &sc->f;
    uint32_t n, kf, j, i;
    double h = (double)STOP_SEG / 1000.0, T = h * (STOP_N - 3u);
    swing_pval *P;
    rt_fixture_throw(f, 20.0);
    n = f->p.n_ctrl;
    kf = f->p.ticks_per_seg * (n - 3u);
    rt_ref_double(f, kf, sc->rel[0], sc->rel[1], sc->rel[2]);
    P = f->traj + 2u * n + 1u;
    for (j = 0; j < 2u; ++j) {
        double S[3], end;
        start_points(sc->rel[0][j], sc->rel[1][j], sc->rel[2][j], h, S);
        end = sc->rel[0][j] + sc->rel[1][j] * T / 3.0;
        for (i = 0; i < STOP_N; ++i) {
            double x = i < 3u            ? S[i]
                       : i + 3u >= STOP_N ? end
                                          : S[2] + (end - S[2]) * (double)(i - 2u) / 3.0;
            P[j * STOP_N + i] = SWING_R_FROM_DOUBLE(x);
        }
        sc->q_end[j] = D(P[j * STOP_N + STOP_N - 1u]);
    }
    P[2u * STOP_N] = SWING_R_FROM_DOUBLE(T);
    /* the payload released: the arm is lighter after t_f (alpha, g1, g2 smaller) */
    for (i = 0; i < 7u; ++i)
        sc->model_after[i] = D(f->p.model[i]);
    sc->model_after[0] *= 0.8;
    sc->model_after[3] *= 0.7;
    sc->model_after[4] *= 0.6;
    for (i = 0; i < 7u; ++i)
        f->p.stop.model[i] = SWING_R_FROM_DOUBLE(sc->model_after[i]);
    f->p.sections = SWING_PARAMS_SEC_STOP;
    f->p.stop.n_ctrl = STOP_N;
    f->p.stop.ticks_per_seg = STOP_SEG;
    rt_fixture_seal(f);
}

/* tau = M(q) qdd + C(q, qd) qd + B qd + G(q) from stored model constants m (eq. A.6) */
static void model_tau(const swing_pval *mp, const double q[2], const double qd[2],
                      const double qdd[2], double tau[2])
{
    double m[7], c2 = cos(q[1]), s2 = sin(q[1]), c1 = cos(q[0]), c12 = cos(q[0] + q[1]);
    int i;
    for (i = 0; i < 7; ++i)
        m[i] = D(mp[i]);
    tau[0] = (m[0] + 2 * m[1] * c2) * qdd[0] + (m[2] + m[1] * c2) * qdd[1] -
             m[1] * s2 * qd[1] * (2 * qd[0] + qd[1]) + m[5] * qd[0] + m[3] * c1 + m[4] * c12;
    tau[1] = (m[2] + m[1] * c2) * qdd[0] + m[2] * qdd[1] + m[1] * s2 * qd[0] * qd[0] +
             m[6] * qd[1] + m[4] * c12;
}

static void stop_should_continue_the_release_state_at_tf(void)
{
    static stop_case sc;
    static swing_ctrl ctl, tail;
    swing_real q[2], qd[2], qdd[2], q0[2], qd0[2], qdd0[2];
    uint32_t kf;
    int j;
    stop_make(&sc);
    CHECK_INT(swing_ctrl_init(&ctl, &sc.f.p), SWING_STATUS_OK);
    kf = sc.f.p.ticks_per_seg * (sc.f.p.n_ctrl - 3u);
    CHECK_INT(swing_ctrl_motion_ticks(&ctl), kf + (STOP_N - 3u) * STOP_SEG);
    CHECK_INT(swing_ctrl_reference(&ctl, kf - 1u, q0, qd0, qdd0), SWING_STATUS_OK);
    CHECK_INT(swing_ctrl_reference(&ctl, kf, q, qd, qdd), SWING_STATUS_DONE);
    for (j = 0; j < 2; ++j) {
        /* the first stop tick is the release state of the main spline ... */
        CHECK_NEAR(D(q[j]), sc.rel[0][j], TOL_Q);
        CHECK_NEAR(D(qd[j]), sc.rel[1][j], TOL_QD);
        CHECK_NEAR(D(qdd[j]), sc.rel[2][j], TOL_QDD);
        /* ... one tick after the last main tick: q, qd, qdd continuous (one tick of motion) */
        CHECK_NEAR(D(q[j]), D(q0[j]), 0.01);
        CHECK_NEAR(D(qd[j]), D(qd0[j]), 0.1);
        CHECK_NEAR(D(qdd[j]), D(qdd0[j]), 2.0 + TOL_QDD);
    }
    printf("  [%s] at t_f: qdd main %.3f %.3f, stop %.3f %.3f rad/s^2 (release %.3f %.3f)\n",
           SWING_SCALAR_NAME, D(qdd0[0]), D(qdd0[1]), D(qdd[0]), D(qdd[1]), sc.rel[2][0],
           sc.rel[2][1]);
    /* without the stop section this motion (not at rest at t_f) is refused: sure to fault */
    sc.f.p.sections = 0;
    sc.f.p.stop.n_ctrl = sc.f.p.stop.ticks_per_seg = 0;
    memset(sc.f.p.stop.model, 0, sizeof sc.f.p.stop.model);
    rt_fixture_seal(&sc.f);
    CHECK_INT(swing_ctrl_init(&tail, &sc.f.p), SWING_STATUS_EINVAL);
}

static void stop_should_end_at_rest_and_hold(void)
{
    static stop_case sc;
    static swing_ctrl ctl;
    swing_real q[2], qd[2], qdd[2];
    uint32_t km, k;
    int j;
    stop_make(&sc);
    CHECK_INT(swing_ctrl_init(&ctl, &sc.f.p), SWING_STATUS_OK);
    km = swing_ctrl_motion_ticks(&ctl);
    for (k = km; k < km + 2000u; k += 999u) {
        CHECK_INT(swing_ctrl_reference(&ctl, k, q, qd, qdd), SWING_STATUS_DONE);
        for (j = 0; j < 2; ++j) {
            CHECK(q[j] == SWING_R_FROM_DOUBLE(sc.q_end[j])); /* the stop's last point, exactly */
            CHECK(qd[j] == SWING_R_ZERO && qdd[j] == SWING_R_ZERO);
        }
    }
    /* the last stop tick is already at rest to a tick's worth of motion */
    swing_ctrl_reference(&ctl, km - 1u, q, qd, qdd);
    for (j = 0; j < 2; ++j) {
        CHECK_NEAR(D(q[j]), sc.q_end[j], 1e-4 + TOL_Q);
        CHECK_NEAR(D(qd[j]), 0.0, 0.01 + TOL_QD);
    }
}

/* Stepping on the reference itself (e = 0): the torque is the inverse dynamics of the piece's
 * model - the motion's up to t_f, stop.model from t_f on, in tracking and in the brake. */
static void stop_should_switch_the_model_at_tf(void)
{
    static stop_case sc;
    static swing_ctrl ctl;
    uint32_t kf, k;
    double worst[2] = {0, 0}, gap = 0;
    stop_make(&sc);
    CHECK_INT(swing_ctrl_init(&ctl, &sc.f.p), SWING_STATUS_OK);
    kf = sc.f.p.ticks_per_seg * (sc.f.p.n_ctrl - 3u);
    for (k = 0; k < kf + 200u; ++k) {
        swing_real qr[2], qdr[2], qddr[2];
        swing_meas m;
        swing_cmd cmd;
        double q[2], qd[2], qdd[2], t_main[2], t_after[2];
        int j, after = k >= kf;
        swing_ctrl_reference(&ctl, k, qr, qdr, qddr);
        for (j = 0; j < 2; ++j) {
            m.q_rad[j] = qr[j];
            m.qd_rad_s[j] = qdr[j];
            q[j] = D(qr[j]);
            qd[j] = D(qdr[j]);
            qdd[j] = D(qddr[j]);
        }
        swing_ctrl_step(&ctl, &m, &cmd);
        CHECK(cmd.status == (after ? SWING_STATUS_DONE : SWING_STATUS_OK));
        model_tau(sc.f.p.model, q, qd, qdd, t_main);
        model_tau(sc.f.p.stop.model, q, qd, qdd, t_after);
        for (j = 0; j < 2; ++j) {
            double d = fabs(D(cmd.tau_Nm[j]) - (after ? t_after[j] : t_main[j]));
            if (d > worst[after])
                worst[after] = d;
            if (after && fabs(t_after[j] - t_main[j]) > gap)
                gap = fabs(t_after[j] - t_main[j]);
        }
    }
    printf("  [%s] torque vs the piece's model: before t_f %.2g N m, after %.2g N m (the two "
           "models differ by up to %.2f N m there)\n", SWING_SCALAR_NAME, worst[0], worst[1], gap);
    CHECK(worst[0] <= TOL_TAU && worst[1] <= TOL_TAU);
    CHECK(gap > 0.5); /* the switch is visible: the other model would be far off */
    /* the brake after t_f uses the model after t_f too: gravity compensation of the lighter arm */
    {
        swing_meas m;
        swing_cmd cmd;
        double q[2], zero[2] = {0, 0}, t_after[2];
        int j;
        for (j = 0; j < 2; ++j) {
            q[j] = sc.q_end[j] + 2.0; /* far off: the watchdog trips */
            m.q_rad[j] = SWING_R_FROM_DOUBLE(q[j]);
            m.qd_rad_s[j] = SWING_R_ZERO;
            q[j] = D(m.q_rad[j]);
        }
        CHECK_INT(swing_ctrl_step(&ctl, &m, &cmd), SWING_STATUS_ETRACKING);
        model_tau(sc.f.p.stop.model, q, zero, zero, t_after);
        for (j = 0; j < 2; ++j)
            CHECK_NEAR(D(cmd.tau_Nm[j]), t_after[j], TOL_TAU);
    }
}

/* Closed loop on the double plant (RK4, 4 substeps per tick) through the stop, with the model
 * after t_f equal to the motion's (no payload to release: the plant is the fixture's model
 * throughout): no fault, DONE, the arm at rest at the stop's end 1 s after it, torque within
 * tau_max (this hand-made stop is no minimum-effort one: it needs up to 16.8 N m of the 20). */
static void stop_closed_loop_should_come_to_rest(void)
{
    static stop_case sc;
    static swing_ctrl ctl;
    double x[4], dt = 1e-3 / 4.0, peak = 0.0, rq[2], rqd[2], rqdd[2];
    uint32_t k, kend;
    int st = 0, sub, i, j, faults = 0;
    stop_make(&sc);
    for (i = 0; i < 7; ++i)
        sc.f.p.stop.model[i] = sc.f.p.model[i];
    rt_fixture_seal(&sc.f);
    CHECK_INT(swing_ctrl_init(&ctl, &sc.f.p), SWING_STATUS_OK);
    kend = swing_ctrl_motion_ticks(&ctl) + 1000u;
    rt_ref_double(&sc.f, 0, rq, rqd, rqdd);
    x[0] = rq[0], x[1] = rq[1], x[2] = rqd[0], x[3] = rqd[1];
    for (k = 0; k < kend; ++k) {
        swing_meas m;
        swing_cmd cmd;
        double tau[2];
        for (j = 0; j < 2; ++j) {
            m.q_rad[j] = SWING_R_FROM_DOUBLE(x[j]);
            m.qd_rad_s[j] = SWING_R_FROM_DOUBLE(x[2 + j]);
        }
        st = swing_ctrl_step(&ctl, &m, &cmd);
        faults += st < 0;
        for (j = 0; j < 2; ++j) {
            tau[j] = D(cmd.tau_Nm[j]);
            peak = fmax(peak, fabs(tau[j]));
        }
        for (sub = 0; sub < 4; ++sub) {
            double k1[4], k2[4], k3[4], k4[4], y[4];
            swing_model_forward(&sc.f.mdl, x, x + 2, tau, k1 + 2);
            k1[0] = x[2], k1[1] = x[3];
            for (i = 0; i < 4; ++i) y[i] = x[i] + 0.5 * dt * k1[i];
            swing_model_forward(&sc.f.mdl, y, y + 2, tau, k2 + 2);
            k2[0] = y[2], k2[1] = y[3];
            for (i = 0; i < 4; ++i) y[i] = x[i] + 0.5 * dt * k2[i];
            swing_model_forward(&sc.f.mdl, y, y + 2, tau, k3 + 2);
            k3[0] = y[2], k3[1] = y[3];
            for (i = 0; i < 4; ++i) y[i] = x[i] + dt * k3[i];
            swing_model_forward(&sc.f.mdl, y, y + 2, tau, k4 + 2);
            k4[0] = y[2], k4[1] = y[3];
            for (i = 0; i < 4; ++i)
                x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
    printf("  [%s] closed loop through the stop: end q = [%.4f %.4f] (stop end [%.4f %.4f]), "
           "qd = [%.2g %.2g] rad/s 1 s after it, peak |tau| %.2f N m, status %d\n",
           SWING_SCALAR_NAME, x[0], x[1], sc.q_end[0], sc.q_end[1], x[2], x[3], peak, st);
    CHECK_INT(faults, 0);
    CHECK_INT(st, SWING_STATUS_DONE);
    CHECK(fabs(x[2]) < 0.01 && fabs(x[3]) < 0.01);
    CHECK(fabs(x[0] - sc.q_end[0]) < 0.01 && fabs(x[1] - sc.q_end[1]) < 0.01);
    CHECK(peak <= D(sc.f.p.tau_max_Nm[0]));
}

/* Every field of format v2 is under the checksum: changed without resealing, init refuses. */
static void stop_checksum_should_cover_every_new_field(void)
{
    static stop_case sc;
    static swing_ctrl ctl;
    swing_pval one = SWING_R_FROM_DOUBLE(SWING_R_FIXED ? 1.0 / 65536.0 : 1e-3);
    uint32_t i, n, bad = 0, tried = 0;
    stop_make(&sc);
    n = sc.f.p.n_ctrl;
#define TRY(stmt, undo)                                                               \
    do {                                                                              \
        stmt;                                                                         \
        ++tried;                                                                      \
        bad += swing_ctrl_init(&ctl, &sc.f.p) != SWING_STATUS_ECHECKSUM;              \
        undo;                                                                         \
    } while (0)
    for (i = 0; i < 2u * STOP_N + 1u; ++i) /* the stop's points and duration in traj[] */
        TRY(sc.f.traj[2u * n + 1u + i] += one, sc.f.traj[2u * n + 1u + i] -= one);
    for (i = 0; i < 7u; ++i)
        TRY(sc.f.p.stop.model[i] += one, sc.f.p.stop.model[i] -= one);
    TRY(sc.f.p.stop.n_ctrl = STOP_N - 1u, sc.f.p.stop.n_ctrl = STOP_N);
    TRY(sc.f.p.stop.ticks_per_seg = STOP_SEG + 1u, sc.f.p.stop.ticks_per_seg = STOP_SEG);
    TRY(sc.f.p.sections |= SWING_PARAMS_SEC_EST, sc.f.p.sections = SWING_PARAMS_SEC_STOP);
    TRY(sc.f.p.est.counts_per_turn = 4096u, sc.f.p.est.counts_per_turn = 0);
    TRY(sc.f.p.est.counter_bits = 16u, sc.f.p.est.counter_bits = 0);
    TRY(sc.f.p.est.glitch_counts = 8u, sc.f.p.est.glitch_counts = 0);
    for (i = 0; i < 6u; ++i) {
        TRY(sc.f.p.est.L[i / 3u][i % 3u] += one, sc.f.p.est.L[i / 3u][i % 3u] -= one);
        TRY(sc.f.p.est.L_hold[i / 3u][i % 3u] += one, sc.f.p.est.L_hold[i / 3u][i % 3u] -= one);
    }
#undef TRY
    printf("  [%s] %u changes of format-v2 fields, %u not refused as ECHECKSUM\n",
           SWING_SCALAR_NAME, tried, bad);
    CHECK_INT(bad, 0);
    CHECK_INT(swing_ctrl_init(&ctl, &sc.f.p), SWING_STATUS_OK); /* every change undone */
}

/* Resealed (checksum right), a stop section the runtime cannot follow is refused. */
static void stop_init_should_refuse_bad_sections(void)
{
    static stop_case sc;
    static swing_ctrl ctl;
    swing_pval *P;
    uint32_t n;
    stop_make(&sc);
    n = sc.f.p.n_ctrl;
    P = sc.f.traj + 2u * n + 1u;
#define EXPECT(stmt, st, undo)                                                        \
    do {                                                                              \
        stmt;                                                                         \
        rt_fixture_seal(&sc.f);                                                       \
        CHECK_INT(swing_ctrl_init(&ctl, &sc.f.p), st);                                \
        undo;                                                                         \
        rt_fixture_seal(&sc.f);                                                       \
    } while (0)
    /* duration not ticks_per_seg (n - 3) / tick_hz: one tick too long */
    EXPECT(P[2u * STOP_N] = SWING_R_FROM_DOUBLE(0.501), SWING_STATUS_ERANGE,
           P[2u * STOP_N] = SWING_R_FROM_DOUBLE(0.5));
    EXPECT(sc.f.p.stop.ticks_per_seg = 0, SWING_STATUS_ERANGE,
           sc.f.p.stop.ticks_per_seg = STOP_SEG);
    EXPECT(sc.f.p.stop.ticks_per_seg = 65536u, SWING_STATUS_ERANGE,
           sc.f.p.stop.ticks_per_seg = STOP_SEG);
    EXPECT(sc.f.p.stop.n_ctrl = 4u, SWING_STATUS_ERANGE, sc.f.p.stop.n_ctrl = STOP_N);
    EXPECT(sc.f.p.stop.n_ctrl = SWING_PARAMS_MAX_CTRL + 1u, SWING_STATUS_ERANGE,
           sc.f.p.stop.n_ctrl = STOP_N);
    /* not at rest at its end: the last three points of joint 2 differ */
    EXPECT(P[2u * STOP_N - 1u] += SWING_R_FROM_DOUBLE(0.01), SWING_STATUS_ERANGE,
           P[2u * STOP_N - 1u] -= SWING_R_FROM_DOUBLE(0.01));
    /* the model after t_f not positive definite (delta = alpha) */
    EXPECT(sc.f.p.stop.model[2] = sc.f.p.stop.model[0], SWING_STATUS_ERANGE,
           sc.f.p.stop.model[2] = SWING_R_FROM_DOUBLE(sc.model_after[2]));
    if (!SWING_R_FIXED) {
        swing_pval nan_v = (swing_pval)(SWING_R_FIXED ? 0 : strtod("nan", NULL));
        EXPECT(sc.f.p.stop.model[4] = nan_v, SWING_STATUS_ENONFINITE,
               sc.f.p.stop.model[4] = SWING_R_FROM_DOUBLE(sc.model_after[4]));
        EXPECT(P[3] = nan_v, SWING_STATUS_ENONFINITE, P[3] = P[2]);
    }
    /* unknown section bit; a stop field while the section is absent */
    EXPECT(sc.f.p.sections = SWING_PARAMS_SEC_STOP | 0x4u, SWING_STATUS_EFORMAT,
           sc.f.p.sections = SWING_PARAMS_SEC_STOP);
    EXPECT(sc.f.p.sections = 0, SWING_STATUS_ERANGE, sc.f.p.sections = SWING_PARAMS_SEC_STOP);
    /* q16 range proof: it covers the stop's points and the model after t_f too */
    EXPECT(P[4] = SWING_R_FROM_DOUBLE(3000.0),
           SWING_R_FIXED ? SWING_STATUS_ERANGE : SWING_STATUS_OK, P[4] = P[3]);
    EXPECT(sc.f.p.stop.model[0] = SWING_R_FROM_DOUBLE(12000.0),
           SWING_R_FIXED ? SWING_STATUS_ERANGE : SWING_STATUS_OK,
           sc.f.p.stop.model[0] = SWING_R_FROM_DOUBLE(sc.model_after[0]));
#undef EXPECT
    CHECK_INT(swing_ctrl_init(&ctl, &sc.f.p), SWING_STATUS_OK); /* every change undone */
}

/* Init checks that the stop starts at the motion's end state (swing_ctrl_stop_continues): a
 * header whose stop jumps in q, qd or qdd alone at t_f is refused (ERANGE), in every storage,
 * by jumps of 1e-3 rad, 1e-2 rad/s, 0.3 rad/s^2; a change of its start by a quarter of the
 * q tolerance (the storage's resolution, swing_r_res) is accepted. */
static void stop_init_should_refuse_a_jump_at_tf(void)
{
    static stop_case sc;
    static swing_ctrl ctl;
    swing_pval *P, d = SWING_R_FROM_DOUBLE(1e-3), d2 = SWING_R_FROM_DOUBLE(5e-4), r;
    uint32_t j, i;
    double m = 0.0;
    stop_make(&sc);
    P = sc.f.traj + 2u * sc.f.p.n_ctrl + 1u;
    CHECK_INT(swing_ctrl_init(&ctl, &sc.f.p), SWING_STATUS_OK);
    for (j = 0; j < 2u; ++j) {
        swing_pval *S = P + j * STOP_N, s0 = S[0], s1 = S[1], s2 = S[2];
#define JUMP(a, b, c)                                                                   \
    do {                                                                                \
        S[0] = (swing_pval)(s0 + (a));                                                  \
        S[1] = (swing_pval)(s1 + (b));                                                  \
        S[2] = (swing_pval)(s2 + (c));                                                  \
        rt_fixture_seal(&sc.f);                                                         \
        CHECK_INT(swing_ctrl_init(&ctl, &sc.f.p), SWING_STATUS_ERANGE);                \
        S[0] = s0;                                                                      \
        S[1] = s1;                                                                      \
        S[2] = s2;                                                                      \
    } while (0)
        JUMP(d, d, d);     /* q + 1e-3 rad, qd and qdd unchanged */
        JUMP(-d, 0, d);    /* qd + 2e-3 / (2 h) = 1e-2 rad/s */
        JUMP(d, -d2, d);   /* qdd + 3e-3 / h^2 = 0.3 rad/s^2, q and qd unchanged */
#undef JUMP
        for (i = 0; i < 3u; ++i)
            m = fmax(m, fmax(fabs(D(S[i])), fabs(D(sc.f.traj[j * sc.f.p.n_ctrl +
                                                              sc.f.p.n_ctrl - 1u - i]))));
    }
    /* inside: the start moved by R (a quarter of the q tolerance 4 R) */
    r = SWING_R_FIXED ? 1 : (swing_pval)((1.0 + m) * (sizeof(swing_real) == 4 ? 0x1p-20 : 0x1p-29));
    for (i = 0; i < 3u; ++i)
        P[i] = (swing_pval)(P[i] + r);
    rt_fixture_seal(&sc.f);
    CHECK_INT(swing_ctrl_init(&ctl, &sc.f.p), SWING_STATUS_OK);
    printf("  [%s] a stop that jumps at t_f by 1e-3 rad, 1e-2 rad/s or 0.3 rad/s^2: ERANGE; moved "
           "by %.3g rad: accepted\n", SWING_SCALAR_NAME, D(r));
}

int main(void)
{
    (void)rt_fixture_shoulder; /* the fixture header's other task: not needed here */
    RUN(stop_should_continue_the_release_state_at_tf);
    RUN(stop_should_end_at_rest_and_hold);
    RUN(stop_should_switch_the_model_at_tf);
    RUN(stop_closed_loop_should_come_to_rest);
    RUN(stop_checksum_should_cover_every_new_field);
    RUN(stop_init_should_refuse_bad_sections);
    RUN(stop_init_should_refuse_a_jump_at_tf);
    return TEST_SUMMARY();
}
