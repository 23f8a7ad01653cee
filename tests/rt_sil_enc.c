/* rt_sil_enc.c - SIL with encoder counts through the runtime estimator (issue 14): the RK4
 * plant (double), an incremental encoder (counts per turn, a narrow hardware counter that
 * wraps, optional one tick of delay), swing_est and swing_ctrl of this build's scalar type.
 * Shoulder and throw at 1 kHz; effort against J, final error, saturated ticks in the motion, the
 * planned stop (the throw's header) and a 3 s hold, torque RMS in the hold; the 34 mismatch
 * draws of rt_sil with a 12-bit encoder; a glitch and a frozen encoder latch EFAULT. */
#include "sil_harness.h"
#include "swing_est.h"
#include "swing_estdesign.h"
#include "swing_test.h"
#include "../generated/swing_gen_shoulder.h"
#include "../generated/swing_gen_throw.h"

static sil_case cases[2]; /* shoulder, throw at 1 kHz, from their generated headers */

/* A case from the task file (model, boundary states, limits) and the generated header (points,
 * t_f, ticks, K) as the runtime reads them, J recomputed from the header's own points: nothing
 * is solved here (as rt_sil_gen.c). */
static int case_from_header(sil_case *c, const char *path, const swing_params *p)
{
    if (sil_case_from_header(c, path, p) != 0)
        return -1;
    printf("case %-8s from its generated header: J (recomputed) %.6f, t_f %.4f s, %u ticks\n",
           c->task.name, c->res.J, c->res.tf_s, (unsigned)c->n_ticks);
    return 0;
}

/* ---- targets (issue 14, SIL at 1 kHz, 4096 counts/turn) and tolerances ---------------------- */
#define TGT_EFFORT 0.10       /* effort <= J (1 + 10 %) */
#define TGT_MISMATCH_RAD 0.05 /* mismatch draws: final error at t_f */
#define N_DRAWS 34
#define HOLD_S 3.0            /* the hold after t_f */

typedef struct enc_scn {
    const char *name;
    uint32_t cpt;        /* counts per turn */
    uint32_t bits;       /* counter width */
    uint32_t count0;     /* counter reading at q0 (near the top: the counter wraps early) */
    int delay;           /* encoder reading this many ticks old (0 or 1) */
    double m_scale[2], I_scale[2], r_scale[2], b_Nms, tau_c_Nm; /* plant mismatch, 0: none */
    double hold_s;       /* simulate this long after t_f */
    double hold_factor;  /* the design's hold factor; 0: swing_estdesign_from_task's */
    int glitch_tick;     /* add glitch_counts + 1 to joint 1's reading on this tick (0: none) */
    int freeze_tick;     /* joint 2's reading freezes from this tick (0: none) */
    double diff_fc_hz;   /* > 0: no estimator, the user's first attempt instead: the count's
                            angle and its difference through a first-order low-pass (docs/sil.md) */
    const swing_params *hdr; /* non-NULL: controller and estimator straight from this generated
                            header (its est section: cpt and bits must be the header's; a header
                            without one gets the section make_est designs, checksum redone);
                            NULL: the case's set with the section make_est designs */
} enc_scn;

typedef struct enc_out {
    int init_st, est_init_st;
    double effort_rel;   /* effort over [0, t_f) / J - 1 */
    double e_tf[2];      /* q(t_f) - q_f [rad] */
    double e_end[2];     /* q - q_d at the end of the hold [rad] (q_d: the runtime's hold) */
    double ed_end[2];    /* qd at the end of the hold */
    uint32_t sat_motion, sat_stop, sat_hold, n_over_limit, n_nonfinite;
    uint32_t stop_ticks; /* ticks from t_f to the final hold (the planned stop; 0: none) */
    double tau_rms_hold; /* sqrt(mean |tau|^2 / 2) over the hold ticks, per joint averaged */
    double tau_pp_hold[2]; /* peak-to-peak torque over the last second of the hold */
    double est_q_rms, est_qd_rms; /* estimate error vs the true (delayed) state, motion */
    uint32_t ctrl_faults, est_faults, fault_tick;
    int32_t first_err;
    int last_st;         /* swing_ctrl_step's status on the last tick */
    uint32_t hold_moves; /* count changes on either joint during the last second of the hold */
    double hold_err_max; /* largest |q - q_hold| over the last second of the hold [counts] */
    uint32_t n_after_fault_torque; /* ticks after the first fault with a non-zero torque */
    uint32_t stale_w;    /* the estimator's stale window W */
    double dqdd_max;     /* largest |swing_ctrl's qdd_cmd - the double model's| [rad/s^2] */
} enc_out;

static swing_estdesign_in design_in(const sil_case *c, uint32_t cpt, uint32_t bits)
{
    swing_task t = c->task;
    swing_estdesign_in in;
    t.encoder_counts = (int)cpt;
    t.encoder_bits = (int)bits;
    swing_estdesign_from_task(&t, &in);
    return in;
}

/* The estimator section the offline tool would write for c (swing_estdesign). */
static int make_est(const sil_case *c, const enc_scn *s, swing_params_est *pe,
                    swing_estdesign_out *dout)
{
    swing_estdesign_in in = design_in(c, s->cpt, s->bits);
    int st, j, k;
    double st1[3], st2[3];
    if (s->hold_factor > 0)
        in.hold_factor = s->hold_factor;
    st = swing_estdesign(&in, dout);
    if (st != SWING_STATUS_OK)
        return st;
    memset(pe, 0, sizeof(*pe));
    pe->counts_per_turn = s->cpt;
    pe->counter_bits = s->bits;
    pe->glitch_counts = dout->glitch_counts;
    for (j = 0; j < 2; j++) {
        swing_estdesign_stored(dout->L[j], st1);
        swing_estdesign_stored(dout->L_hold[j], st2);
        for (k = 0; k < 3; k++) {
            pe->L[j][k] = SWING_R_FROM_DOUBLE(st1[k]);
            pe->L_hold[j][k] = SWING_R_FROM_DOUBLE(st2[k]);
        }
    }
    return SWING_STATUS_OK;
}

static uint32_t enc_read(const enc_scn *s, double q)
{
    double rpc = 2.0 * SIL_PI / (double)s->cpt;
    int64_t n = (int64_t)floor(q / rpc + 0.5);
    uint64_t mask = s->bits >= 32 ? 0xFFFFFFFFull : ((1ull << s->bits) - 1ull);
    return (uint32_t)(((uint64_t)(int64_t)s->count0 + (uint64_t)n) & mask);
}

/* optional recording of the estimator's inputs (the "vectors" mode: mcu test vectors) */
#define REC_MAX 1400
static uint32_t rec_k0, rec_n, rec_counts[REC_MAX][2], rec_flags[REC_MAX];
static double rec_qdd[REC_MAX][2], rec_tl[REC_MAX][2], rec_tau[REC_MAX][2];
static int rec_on;
static swing_params_est rec_pe;

static void enc_run(const sil_case *c, const enc_scn *s, enc_out *o)
{
    static sil_params sp;
    static swing_ctrl ctl;
    static swing_est est;
    static swing_params hq;
    const swing_params *pp = &sp.p;
    swing_params_est pe;
    swing_estdesign_out dout;
    swing_plant_opts po;
    swing_plant pl;
    const uint32_t N = c->n_ticks, hold = (uint32_t)floor(s->hold_s * c->task.tick_hz + 0.5);
    uint32_t M = N; /* the first tick of the final hold (after the planned stop, if any) */
    const uint32_t last_s = (uint32_t)c->task.tick_hz;
    double x_prev[4], tau[2] = {0, 0}, m1[2], I1[2], r1[2], sq_hold = 0, eq2 = 0, ed2 = 0;
    double tmin[2] = {1e9, 1e9}, tmax[2] = {-1e9, -1e9};
    uint32_t flags = 0, k, cnt_prev[2] = {0, 0}, frozen2 = 0;
    swing_cmd cmd_last;
    double qb_prev[2] = {0, 0}, qdb[2] = {0, 0};
    int j, S = (int)ceil(4000.0 / c->task.tick_hz), latched = 0;
    memset(o, 0, sizeof(*o));
    for (j = 0; j < 2; j++) {
        m1[j] = s->m_scale[j] > 0 ? s->m_scale[j] : 1.0;
        I1[j] = s->I_scale[j] > 0 ? s->I_scale[j] : 1.0;
        r1[j] = s->r_scale[j] > 0 ? s->r_scale[j] : 1.0;
    }
    swing_plant_opts_default(&po, &c->task.model);
    swing_plant_model_scale(&c->task.model, m1, I1, r1, &po.model);
    po.model.b_Nms[0] = c->task.model.b_Nms[0] + s->b_Nms;
    po.model.b_Nms[1] = c->task.model.b_Nms[1] + s->b_Nms;
    po.tau_c_Nm[0] = po.tau_c_Nm[1] = s->tau_c_Nm;
    swing_plant_init(&pl, &po, c->task.q0);
    memcpy(x_prev, c->task.q0, sizeof(x_prev));
    o->init_st = sil_params_make(&sp, c, c->K, 0.0);
    if (s->hdr && (s->hdr->sections & SWING_PARAMS_SEC_EST)) {
        pp = s->hdr;
        pe = s->hdr->est;
    } else if (s->hdr) {
        /* a header without an est section (its task has no encoder keys): the header's set
         * (points, K, the planned stop) with the section swingopt would design for it */
        hq = *s->hdr;
        o->est_init_st = make_est(c, s, &pe, &dout);
        hq.est = pe;
        hq.sections |= SWING_PARAMS_SEC_EST;
        hq.checksum = swing_params_checksum(&hq);
        pp = &hq;
    } else {
        /* the case's set with the designed section (what swingopt writes for the task) */
        o->est_init_st = make_est(c, s, &pe, &dout);
        sp.p.est = pe;
        sp.p.sections |= SWING_PARAMS_SEC_EST;
        sp.p.checksum = swing_params_checksum(&sp.p);
    }
    if (o->init_st == SWING_STATUS_OK)
        o->init_st = swing_ctrl_init(&ctl, pp);
    if (o->init_st != SWING_STATUS_OK)
        return;
    /* a header with the planned stop runs through it (swing_ctrl_motion_ticks: the whole
     * planned motion) and holds after it; the case's sets (the throw's carries the header's
     * stop: a motion not at rest at t_f needs one) are judged to t_f, then their hold ticks */
    if (s->hdr && (pp->sections & SWING_PARAMS_SEC_STOP) && swing_ctrl_motion_ticks(&ctl) > N)
        M = swing_ctrl_motion_ticks(&ctl);
    o->stop_ticks = M - N;
    if (o->est_init_st == SWING_STATUS_OK)
        o->est_init_st = swing_est_init(&est, pp);
    if (o->est_init_st != SWING_STATUS_OK)
        return;
    {
        uint32_t c0[2] = {enc_read(s, c->task.q0[0]), enc_read(s, c->task.q0[1])};
        swing_real q0[2] = {sil_real(c->task.q0[0]), sil_real(c->task.q0[1])};
        /* homing: the caller knows the angle at the start count (the count's own angle) */
        double rpc = 2.0 * SIL_PI / (double)s->cpt;
        q0[0] = sil_real(rpc * floor(c->task.q0[0] / rpc + 0.5));
        q0[1] = sil_real(rpc * floor(c->task.q0[1] / rpc + 0.5));
        swing_est_start(&est, c0, q0);
    }
    o->fault_tick = UINT32_MAX;
    for (k = 0; k < M + hold; k++) {
        const double *xs = s->delay ? x_prev : pl.x;
        uint32_t cnt[2];
        swing_meas m;
        swing_cmd cmd;
        int st;
        for (j = 0; j < 2; j++)
            cnt[j] = enc_read(s, xs[j]);
        if (s->glitch_tick && k == (uint32_t)s->glitch_tick)
            cnt[0] += pe.glitch_counts + 1u;
        if (s->freeze_tick && k >= (uint32_t)s->freeze_tick)
            cnt[1] = frozen2;
        else
            frozen2 = cnt[1];
        if (k + last_s >= M + hold && k > M)
            for (j = 0; j < 2; j++)
                if (cnt[j] != cnt_prev[j])
                    o->hold_moves++;
        cnt_prev[0] = cnt[0];
        cnt_prev[1] = cnt[1];
        if (rec_on && k >= rec_k0 && rec_n < REC_MAX) {
            rec_counts[rec_n][0] = cnt[0];
            rec_counts[rec_n][1] = cnt[1];
            for (j = 0; j < 2; j++) {
                rec_qdd[rec_n][j] = sil_d(ctl.s.qdd_cmd[j]);
                rec_tl[rec_n][j] = sil_d(ctl.s.tau_law[j]);
                rec_tau[rec_n][j] = k ? sil_d(cmd_last.tau_Nm[j]) : 0.0;
            }
            rec_flags[rec_n] = flags;
            rec_n++;
            rec_pe = pe;
        }
        st = swing_est_tick(&est, cnt, k ? &ctl : NULL, k ? &cmd_last : NULL, &m);
        if (s->diff_fc_hz > 0) {
            /* the baseline: filtered differencing of the counts' angles */
            double a_f = 1.0 - exp(-2.0 * SIL_PI * s->diff_fc_hz * c->dt_s);
            for (j = 0; j < 2; j++) {
                double qa = sil_d(est.s.j[j].q0) + 2.0 * SIL_PI / s->cpt * est.s.j[j].pos;
                if (k == 0)
                    qb_prev[j] = qa;
                qdb[j] += a_f * ((qa - qb_prev[j]) * c->task.tick_hz - qdb[j]);
                qb_prev[j] = qa;
                m.q_rad[j] = sil_real(qa);
                m.qd_rad_s[j] = sil_real(qdb[j]);
            }
        }
        if (st != SWING_STATUS_OK && !o->est_faults) {
            o->est_faults = est.s.faults;
            o->fault_tick = k;
        }
        if (st == SWING_STATUS_OK && k < N)
            for (j = 0; j < 2; j++) {
                double dq = sil_d(m.q_rad[j]) - xs[j], dqd = sil_d(m.qd_rad_s[j]) - xs[2 + j];
                eq2 += dq * dq;
                ed2 += dqd * dqd;
            }
        st = swing_ctrl_step(&ctl, &m, &cmd);
        o->last_st = st;
        if (st < 0 && !latched) {
            latched = 1;
            o->first_err = st;
        }
        if (o->est_faults && (sil_d(cmd.tau_Nm[0]) != 0.0 || sil_d(cmd.tau_Nm[1]) != 0.0))
            o->n_after_fault_torque++;
        /* the estimator's next input (swing_est_tick): the acceleration the model gives the
         * applied torque at the estimate, M^-1 (tau - C qd - B qd - G), from swing_ctrl's v
         * and, on a clipped tick, its correction; checked here against the double model */
        {
            double qh[2], qdh[2], tq[2] = {sil_d(cmd.tau_Nm[0]), sil_d(cmd.tau_Nm[1])}, a[2];
            swing_real ar[2] = {ctl.s.qdd_cmd[0], ctl.s.qdd_cmd[1]};
            int ok = !latched;
            if (!swing_r_same(cmd.tau_Nm[0], ctl.s.tau_law[0]) ||
                !swing_r_same(cmd.tau_Nm[1], ctl.s.tau_law[1]))
                ok = 0; /* clipped: the correction is computed inside swing_est_tick */
            for (j = 0; j < 2; j++) {
                qh[j] = sil_d(m.q_rad[j]);
                qdh[j] = sil_d(m.qd_rad_s[j]);
                if (!isfinite(qh[j]) || !isfinite(qdh[j]))
                    ok = 0;
            }
            if (ok && swing_model_forward(&c->task.model, qh, qdh, tq, a) == 0)
                for (j = 0; j < 2; j++) {
                    double dd = fabs(a[j] - sil_d(ar[j]));
                    if (dd > o->dqdd_max)
                        o->dqdd_max = dd;
                }
        }
        flags = cmd.flags;
        cmd_last = cmd;
        tau[0] = sil_d(cmd.tau_Nm[0]);
        tau[1] = sil_d(cmd.tau_Nm[1]);
        if (!sil_finite2(tau))
            o->n_nonfinite++;
        for (j = 0; j < 2; j++)
            if (fabs(tau[j]) > c->task.tau_sat_Nm[j] + SIL_TAU_LIMIT_TOL)
                o->n_over_limit++;
        if (cmd.flags & SWING_CTRL_FLAG_SATURATED) {
            if (k < N)
                o->sat_motion++;
            else if (k < M)
                o->sat_stop++;
            else
                o->sat_hold++;
        }
        if (k < N)
            o->effort_rel += 0.5 * (tau[0] * tau[0] + tau[1] * tau[1]) * c->dt_s;
        else if (k >= M)
            sq_hold += 0.5 * (tau[0] * tau[0] + tau[1] * tau[1]);
        if (k + last_s >= M + hold && k >= M) {
            swing_real qh[2];
            swing_ctrl_reference(&ctl, k, qh, NULL, NULL);
            for (j = 0; j < 2; j++) {
                double e = fabs(pl.x[j] - sil_d(qh[j])) * (double)s->cpt / (2.0 * SIL_PI);
                tmin[j] = fmin(tmin[j], tau[j]);
                tmax[j] = fmax(tmax[j], tau[j]);
                o->hold_err_max = fmax(o->hold_err_max, e);
            }
        }
        memcpy(x_prev, pl.x, sizeof(x_prev));
        if (swing_plant_step(&pl, tau, c->dt_s, S) != SWING_STATUS_OK)
            break;
        if (k + 1 == N)
            for (j = 0; j < 2; j++)
                o->e_tf[j] = pl.x[j] - c->task.qf[j];
    }
    o->effort_rel = o->effort_rel / c->res.J - 1.0;
    if (hold > 0) {
        swing_real qr[2];
        swing_ctrl_reference(&ctl, M + hold, qr, NULL, NULL);
        o->tau_rms_hold = sqrt(sq_hold / hold);
        for (j = 0; j < 2; j++) {
            o->e_end[j] = pl.x[j] - sil_d(qr[j]);
            o->ed_end[j] = pl.x[2 + j];
            o->tau_pp_hold[j] = tmax[j] - tmin[j];
        }
    }
    o->est_q_rms = sqrt(eq2 / (2.0 * N));
    o->est_qd_rms = sqrt(ed2 / (2.0 * N));
    o->ctrl_faults = ctl.d.faults;
    o->stale_w = est.c.stale_ticks;
}

static void enc_print(const sil_case *c, const enc_scn *s, const enc_out *o)
{
    double rpc = 2.0 * SIL_PI / (double)s->cpt;
    printf("  %-16s %-8s %-6s %6u cpt d%d  effort %+7.2f %%  e(t_f) %+.1e %+.1e  "
           "e_end %+.2f %+.2f counts  sat %u/%u/%u (stop %u)  hold rms %.4f N m pp %.3f %.3f  "
           "est rms %.1e rad %.1e rad/s  moves %u  max|e| %.2f  dqdd %.1e  faults %#x/%#x\n",
           s->name, c->task.name, SWING_SCALAR_NAME, (unsigned)s->cpt, s->delay,
           100 * o->effort_rel, o->e_tf[0], o->e_tf[1], o->e_end[0] / rpc, o->e_end[1] / rpc,
           (unsigned)o->sat_motion, (unsigned)o->sat_stop, (unsigned)o->sat_hold,
           (unsigned)o->stop_ticks, o->tau_rms_hold, o->tau_pp_hold[0],
           o->tau_pp_hold[1], o->est_q_rms, o->est_qd_rms, (unsigned)o->hold_moves, o->hold_err_max, o->dqdd_max,
           (unsigned)o->est_faults, (unsigned)o->ctrl_faults);
}

static void scn0(enc_scn *s, const char *name, uint32_t cpt)
{
    memset(s, 0, sizeof(*s));
    s->name = name;
    s->cpt = cpt;
    s->bits = 16;
    s->count0 = 65535u - 7u; /* the 16-bit counter wraps within the first turn */
}

/* Every tick finite and within the limits, no fault of either part. */
/* swing_ctrl's qdd_cmd against the double model's M^-1 (tau - n) on the same estimate and
 * applied torque, unclipped healthy ticks [rad/s^2]: rounding (double, measured 9e-14), float's
 * 24 bits (5e-5); q16: the command's Q16.16 rounding (~7e-3 N m at Kp = 900) over the smallest
 * inertia (delta = 0.041) (5.6e-2) */
#define TOL_QDD (SWING_R_FIXED ? 0.2 : (sizeof(swing_real) == 4 ? 5e-4 : 1e-9))

static void check_clean(const enc_out *o)
{
    CHECK(o->dqdd_max <= TOL_QDD);
    CHECK_INT(o->init_st, SWING_STATUS_OK);
    CHECK_INT(o->est_init_st, SWING_STATUS_OK);
    CHECK_INT(o->n_nonfinite, 0);
    CHECK_INT(o->n_over_limit, 0);
    CHECK_INT(o->est_faults, 0);
    CHECK_INT(o->ctrl_faults, 0);
}

static void failed(const sil_case *c, const enc_scn *s, int before)
{
    if (swing_test_failures != before)
        printf("  ^ FAILED: %s, %s, %s build, %u counts/turn, delay %d\n", s->name,
               c->task.name, SWING_SCALAR_NAME, (unsigned)s->cpt, s->delay);
}

/* Issue 14 targets, 1 kHz: 12-bit (4096) and 16-bit (65536) encoders, with and without one tick
 * of delay. Effort <= J + 10 % (both tasks, all four); the shoulder's final posture within one
 * count at t_f and over the last second of a 3 s hold (no delay), no saturated tick in the
 * hold. The throw here is its motion only (the case's set has no planned stop, and the braking
 * tail after t_f needs more than 3.5 N m); its stop and hold: enc_throw_hold_should_be_quiet. */
static void enc_should_meet_targets(void)
{
    static const uint32_t cpts[2] = {4096, 65536};
    int t, e, d, j;
    for (t = 0; t < 2; t++)
        for (e = 0; e < 2; e++)
            for (d = 0; d < 2; d++) {
                const sil_case *c = &cases[t];
                int before = swing_test_failures;
                enc_scn s;
                enc_out o;
                scn0(&s, "nominal", cpts[e]);
                s.delay = d;
                s.hold_s = t == 0 ? HOLD_S : 0.0;
                enc_run(c, &s, &o);
                enc_print(c, &s, &o);
                check_clean(&o);
                CHECK(o.effort_rel <= TGT_EFFORT);
                /* within one count of the 12-bit encoder (the target's) */
                if (d == 0)
                    for (j = 0; j < 2; j++)
                        CHECK(fabs(o.e_tf[j]) <= 2.0 * SIL_PI / 4096.0);
                if (t == 0) {
                    CHECK_INT(o.sat_hold, 0);
                    CHECK(o.hold_err_max <= 1.0);
                }
                failed(c, &s, before);
            }
}

/* The throw's hold (issue 14 targets, 1 kHz, 4096 counts on a 16-bit counter): the generated
 * header of tasks/throw.task (the planned stop after t_f, format v2 SWING_PARAMS_SEC_STOP) with
 * the estimator section swingopt designs for 4096 counts (the task has no encoder keys), run
 * through the stop and a 3 s hold after it: no fault, DONE, effort <= J + 10 %, no saturated
 * tick in the hold, within one count over its last second. With one tick of delay: reported. */
static void enc_throw_hold_should_be_quiet(void)
{
    const sil_case *c = &cases[1];
    int d;
    for (d = 0; d < 2; d++) {
        int before = swing_test_failures;
        enc_scn s;
        enc_out o;
        scn0(&s, d ? "throw hold d1" : "throw hold", 4096);
        s.delay = d;
        s.hdr = &swing_gen_throw;
        s.hold_s = HOLD_S;
        enc_run(c, &s, &o);
        enc_print(c, &s, &o);
        CHECK(swing_gen_throw.sections & SWING_PARAMS_SEC_STOP);
        CHECK(o.stop_ticks > 0);
        if (d == 0) {
            check_clean(&o);
            CHECK_INT(o.first_err, 0);
            CHECK_INT(o.last_st, SWING_STATUS_DONE);
            CHECK(o.effort_rel <= TGT_EFFORT);
            CHECK_INT(o.sat_hold, 0);
            CHECK(o.hold_err_max <= 1.0);
        }
        failed(c, &s, before);
    }
}

/* The 34 mismatch draws of rt_sil (seed 20240605: +-20 % masses and inertias, +-10 % centre
 * offsets, 0.05 N m s/rad viscous and 0.05 N m Coulomb friction) with the 12-bit encoder, each
 * through t_f and a 3 s hold after it: the shoulder from the case's set, the throw from its
 * generated header (through its planned stop, then the hold; as enc_throw_hold_should_be_quiet).
 * No fault, DONE at the end, final posture within 0.05 rad at t_f and at the end of the hold,
 * no saturated tick in the hold. Reported: the worst of each, the hold's torque RMS. */
static void enc_mismatch_should_stay_within_target(void)
{
    int t, d, j;
    for (t = 0; t < 2; t++) {
        const sil_case *c = &cases[t];
        double worst = 0, worst_end = 0, worst_eff = -1, rms_min = 1e9, rms_max = 0, cmax = 0;
        unsigned worst_sat = 0, worst_stop = 0, worst_hold = 0;
        sil_rng rng;
        rng.s = 20240605u;
        for (d = 0; d < N_DRAWS; d++) {
            int before = swing_test_failures;
            enc_scn s;
            enc_out o;
            scn0(&s, "mismatch", 4096);
            for (j = 0; j < 2; j++) {
                if (d < 2) {
                    double sg = d == 0 ? 1.0 : -1.0;
                    s.m_scale[j] = s.I_scale[j] = 1.0 + 0.2 * sg;
                    s.r_scale[j] = 1.0 + 0.1 * sg;
                } else {
                    s.m_scale[j] = 0.8 + 0.4 * sil_rng_uniform(&rng);
                    s.I_scale[j] = 0.8 + 0.4 * sil_rng_uniform(&rng);
                    s.r_scale[j] = 0.9 + 0.2 * sil_rng_uniform(&rng);
                }
            }
            s.b_Nms = 0.05;
            s.tau_c_Nm = 0.05;
            s.hold_s = HOLD_S;
            if (t == 1)
                s.hdr = &swing_gen_throw; /* its planned stop, then the hold */
            enc_run(c, &s, &o);
            if (d < 2)
                enc_print(c, &s, &o);
            check_clean(&o);
            CHECK_INT(o.first_err, 0);
            CHECK_INT(o.last_st, SWING_STATUS_DONE);
            CHECK_INT(o.sat_hold, 0);
            for (j = 0; j < 2; j++) {
                CHECK(fabs(o.e_tf[j]) <= TGT_MISMATCH_RAD);
                CHECK(fabs(o.e_end[j]) <= TGT_MISMATCH_RAD);
                worst = fmax(worst, fabs(o.e_tf[j]));
                worst_end = fmax(worst_end, fabs(o.e_end[j]));
            }
            worst_eff = fmax(worst_eff, o.effort_rel);
            if (o.sat_motion > worst_sat)
                worst_sat = o.sat_motion;
            if (o.sat_stop > worst_stop)
                worst_stop = o.sat_stop;
            if (o.sat_hold > worst_hold)
                worst_hold = o.sat_hold;
            rms_min = fmin(rms_min, o.tau_rms_hold);
            rms_max = fmax(rms_max, o.tau_rms_hold);
            cmax = fmax(cmax, o.hold_err_max);
            if (swing_test_failures != before)
                printf("  ^ FAILED: draw %d (m %.3f %.3f, I %.3f %.3f, r %.3f %.3f)\n", d,
                       s.m_scale[0], s.m_scale[1], s.I_scale[0], s.I_scale[1], s.r_scale[0],
                       s.r_scale[1]);
        }
        printf("  %-16s %-8s %-6s  %d draws (seed 20240605), 4096 counts/turn: worst |e_q(t_f)| "
               "%.4f rad, effort up to %+.1f %%, up to %u saturated ticks; after t_f "
               "(stop, 3 s hold): up to %u / %u saturated ticks, worst |e_q| at the end %.4f rad, "
               "largest over the last 1 s %.2f counts, hold torque RMS %.3f-%.3f N m\n",
               "mismatch", c->task.name, SWING_SCALAR_NAME, N_DRAWS, worst, 100 * worst_eff,
               worst_sat, worst_stop, worst_hold, worst_end, cmax, rms_min, rms_max);
    }
}

/* A count glitch (one reading glitch_counts + 1 away) latches the estimator's EFAULT on that
 * tick, and the controller's EFAULT with zero torque from then on; a frozen encoder at speed
 * trips the stale rule on counts within W ticks once the joint has moved at >= V. A 32-bit
 * counter that wraps mid-motion is unwrapped. */
static void enc_faults_should_latch(void)
{
    const sil_case *c = &cases[0];
    int before = swing_test_failures;
    enc_scn s;
    enc_out o;
    scn0(&s, "glitch", 4096);
    s.glitch_tick = (int)(c->n_ticks / 2);
    enc_run(c, &s, &o);
    enc_print(c, &s, &o);
    CHECK_INT(o.est_faults, SWING_EST_FAULT_GLITCH);
    CHECK_INT(o.fault_tick, (uint32_t)s.glitch_tick);
    CHECK(o.ctrl_faults & SWING_CTRL_FAULT_MEAS_Q);
    CHECK_INT(o.first_err, SWING_STATUS_EFAULT);
    CHECK_INT(o.n_after_fault_torque, 0);
    failed(c, &s, before);

    before = swing_test_failures;
    scn0(&s, "frozen", 4096);
    s.freeze_tick = (int)(c->n_ticks / 2);
    enc_run(c, &s, &o);
    enc_print(c, &s, &o);
    CHECK_INT(o.est_faults, SWING_EST_FAULT_STALE);
    /* W ticks after the last change (the count froze on freeze_tick: its first unchanged tick
     * is freeze_tick + 1 at the earliest) */
    CHECK(o.fault_tick >= (uint32_t)s.freeze_tick && o.fault_tick <= (uint32_t)s.freeze_tick +
                                                                       o.stale_w + 1u);
    CHECK(o.ctrl_faults & SWING_CTRL_FAULT_MEAS_Q);
    CHECK_INT(o.n_after_fault_torque, 0);
    failed(c, &s, before);

    before = swing_test_failures;
    scn0(&s, "32-bit wrap", 4096);
    s.bits = 32;
    s.count0 = 0xFFFFFFFFu - 300u; /* the shoulder's joint 1 passes it after 300 counts */
    enc_run(c, &s, &o);
    enc_print(c, &s, &o);
    check_clean(&o);
    CHECK(o.effort_rel <= TGT_EFFORT);
    failed(c, &s, before);
}

/* The generated header's estimator section (tasks/shoulder.task: encoder_counts 4096,
 * encoder_bits 16, written by swingopt as format v2 SWING_PARAMS_SEC_EST) drives the estimator
 * in this build's scalar type: it is exactly the section the design gives the task (every field,
 * in its storage bits), the header's own set meets the issue-14 targets through swing_ctrl_init +
 * swing_est_init(&est, &swing_gen_shoulder), and the run is the designed set's, bit for bit.
 * The checksum covers the section; a set without it is refused. */
static void enc_header_section_should_drive_the_estimator(void)
{
    static swing_params q;
    static swing_ctrl ctl;
    static swing_est est;
    const swing_params *h = &swing_gen_shoulder;
    const sil_case *c = &cases[0];
    int before = swing_test_failures, j, k;
    swing_params_est pe;
    swing_estdesign_out dout;
    enc_scn s;
    enc_out oh, od;
    CHECK(h->sections & SWING_PARAMS_SEC_EST);
    CHECK_INT(h->est.counts_per_turn, 4096u);
    CHECK_INT(h->est.counter_bits, 16u);
    scn0(&s, "header", 4096);
    s.bits = h->est.counter_bits;
    CHECK_INT(make_est(c, &s, &pe, &dout), SWING_STATUS_OK);
    CHECK_INT(h->est.glitch_counts, pe.glitch_counts);
    for (j = 0; j < 2; j++)
        for (k = 0; k < 3; k++) {
            CHECK(swing_r_same(h->est.L[j][k], pe.L[j][k]));
            CHECK(swing_r_same(h->est.L_hold[j][k], pe.L_hold[j][k]));
        }
    s.hold_s = HOLD_S;
    s.hdr = h;
    enc_run(c, &s, &oh);
    enc_print(c, &s, &oh);
    check_clean(&oh);
    CHECK(oh.effort_rel <= TGT_EFFORT);
    for (j = 0; j < 2; j++)
        CHECK(fabs(oh.e_tf[j]) <= 2.0 * SIL_PI / 4096.0);
    CHECK_INT(oh.sat_hold, 0);
    CHECK(oh.hold_err_max <= 1.0);
    s.hdr = NULL;
    s.name = "designed";
    enc_run(c, &s, &od);
    CHECK(oh.effort_rel == od.effort_rel);
    CHECK(oh.tau_rms_hold == od.tau_rms_hold);
    CHECK(oh.e_end[0] == od.e_end[0] && oh.e_end[1] == od.e_end[1]);
    /* the checksum covers the section; without SEC_EST the estimator refuses the set */
    q = *h;
    q.est.L[1][2] = q.est.L_hold[1][2];
    CHECK_INT(swing_ctrl_init(&ctl, &q), SWING_STATUS_ECHECKSUM);
    q = *h;
    q.sections &= ~SWING_PARAMS_SEC_EST;
    memset(&q.est, 0, sizeof(q.est));
    q.checksum = swing_params_checksum(&q);
    CHECK_INT(swing_ctrl_init(&ctl, &q), SWING_STATUS_OK);
    CHECK_INT(swing_est_init(&est, &q), SWING_STATUS_EFORMAT);
    CHECK_INT(swing_est_init(&est, h), SWING_STATUS_OK);
    failed(c, &s, before);
}

int main(int argc, char **argv)
{
    if (case_from_header(&cases[0], "tasks/shoulder.task", &swing_gen_shoulder) ||
        case_from_header(&cases[1], "tasks/throw.task", &swing_gen_throw))
        return 1;
    if (argc > 2 && strcmp(argv[1], "vectors") == 0) {
        /* 1400 ticks of the shoulder's estimator inputs (4096 counts, 16-bit counter) from tick
         * 1900 on: the motion's end, DONE at 2620 and the hold; printed as a C header */
        enc_scn s;
        enc_out o;
        FILE *f = fopen(argv[2], "w");
        uint32_t i;
        int j, k;
        if (!f)
            return 1;
        scn0(&s, "vectors", 4096);
        s.hold_s = HOLD_S;
        rec_on = 1;
        rec_k0 = 1900;
        enc_run(&cases[0], &s, &o);
        fprintf(f, "/* est_vectors.h - generated by build/tests/double/rt_sil_enc vectors (the "
                   "shoulder, 4096 counts/turn,\n * 16-bit counter, ticks %u..%u of the double SIL "
                   "run): the estimator's inputs (mcu/est_image.c). */\n",
                (unsigned)rec_k0, (unsigned)(rec_k0 + rec_n - 1));
        {
            swing_model_consts mc;
            swing_model_consts_get(&cases[0].task.model, &mc);
            fprintf(f, "#define EST_TICKS %uu\n#define EST_TICK_HZ %uu\n#define EST_ALPHA %.17g\n"
                       "#define EST_BETA %.17g\n#define EST_DELTA %.17g\n",
                    (unsigned)rec_n, (unsigned)cases[0].task.tick_hz, mc.alpha, mc.beta, mc.delta);
        }
        fprintf(f, "static const swing_params_est est_section = {%uu, %uu, %uu,\n    {",
                rec_pe.counts_per_turn, rec_pe.counter_bits, rec_pe.glitch_counts);
        for (j = 0; j < 2; j++) {
            fprintf(f, "%s{", j ? ", " : "");
            for (k = 0; k < 3; k++)
                fprintf(f, "%sSWING_PVAL(%.17g)", k ? ", " : "", sil_d(rec_pe.L[j][k]));
            fprintf(f, "}");
        }
        fprintf(f, "},\n    {");
        for (j = 0; j < 2; j++) {
            fprintf(f, "%s{", j ? ", " : "");
            for (k = 0; k < 3; k++)
                fprintf(f, "%sSWING_PVAL(%.17g)", k ? ", " : "", sil_d(rec_pe.L_hold[j][k]));
            fprintf(f, "}");
        }
        fprintf(f, "}};\nstatic const uint32_t est_counts[EST_TICKS][2] = {\n");
        for (i = 0; i < rec_n; i++)
            fprintf(f, "{%uu, %uu},%s", rec_counts[i][0], rec_counts[i][1], i % 4 == 3 ? "\n" : " ");
        fprintf(f, "};\n/* per tick: the controller's qdd_cmd[2], tau_law[2], the applied tau[2] */\n"
                   "static const swing_pval est_ctl[EST_TICKS][6] = {\n");
        for (i = 0; i < rec_n; i++)
            fprintf(f, "{SWING_PVAL(%.9g), SWING_PVAL(%.9g), SWING_PVAL(%.9g), SWING_PVAL(%.9g), "
                       "SWING_PVAL(%.9g), SWING_PVAL(%.9g)},\n", rec_qdd[i][0], rec_qdd[i][1],
                    rec_tl[i][0], rec_tl[i][1], rec_tau[i][0], rec_tau[i][1]);
        fprintf(f, "};\nstatic const uint8_t est_flags[EST_TICKS] = {\n");
        for (i = 0; i < rec_n; i++)
            fprintf(f, "%u,%s", (unsigned)rec_flags[i], i % 20 == 19 ? "\n" : "");
        fprintf(f, "};\n");
        fclose(f);
        return 0;
    }
    if (argc > 1 && strcmp(argv[1], "rates") == 0) {
        /* other tick rates (solved here, 8 starts): 200 Hz and 10 kHz, 4096 / 65536 counts */
        static sil_case rc;
        static const int hzs[2] = {200, 10000};
        static const char *paths[2] = {"tasks/shoulder.task", "tasks/throw.task"};
        int t, h, e;
        for (t = 0; t < 2; t++)
            for (h = 0; h < 2; h++) {
                if (sil_case_solve(&rc, paths[t], hzs[h], 8))
                    continue;
                for (e = 0; e < 2; e++) {
                    enc_scn s;
                    enc_out o;
                    scn0(&s, "rate", e ? 65536 : 4096);
                    s.hold_s = t == 0 ? HOLD_S : 0.0;
                    enc_run(&rc, &s, &o);
                    if (o.est_init_st != SWING_STATUS_OK)
                        printf("  rate %d Hz %u counts: estimator refused (%s)\n", hzs[h],
                               (unsigned)s.cpt, swing_status_str(o.est_init_st));
                    else
                        enc_print(&rc, &s, &o);
                }
            }
        return 0;
    }
    if (argc > 1 && strcmp(argv[1], "baseline") == 0) {
        /* the same runs with 20 Hz filtered differencing instead of swing_est */
        int t, e, d;
        for (t = 0; t < 2; t++)
            for (e = 0; e < 2; e++)
                for (d = 0; d < 2; d++) {
                    enc_scn s;
                    enc_out o;
                    scn0(&s, "diff+20Hz", e ? 65536 : 4096);
                    s.delay = d;
                    s.diff_fc_hz = 20.0;
                    s.hold_s = t == 0 ? HOLD_S : 0.0;
                    enc_run(&cases[t], &s, &o);
                    enc_print(&cases[t], &s, &o);
                }
        return 0;
    }
    if (argc > 1 && strcmp(argv[1], "hold-sweep") == 0) {
        /* the hold gains: process noise times f (make sil-enc-sweep; docs/runtime.md) */
        static const double f[5] = {1.0, 0.1, 0.03, 0.01, 0.001};
        int i, e;
        for (e = 0; e < 2; e++)
            for (i = 0; i < 5; i++) {
                enc_scn s;
                enc_out o;
                scn0(&s, "hold f", e ? 65536 : 4096);
                s.hold_factor = f[i];
                s.hold_s = HOLD_S;
                enc_run(&cases[0], &s, &o);
                printf("f = %-6g", f[i]);
                enc_print(&cases[0], &s, &o);
            }
        return 0;
    }
    RUN(enc_header_section_should_drive_the_estimator);
    RUN(enc_should_meet_targets);
    RUN(enc_throw_hold_should_be_quiet);
    RUN(enc_mismatch_should_stay_within_target);
    RUN(enc_faults_should_latch);
    return TEST_SUMMARY();
}
