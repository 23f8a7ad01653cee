/* rt_sil_rate.c - SIL confirmation of issue 13 for this build's scalar type: the runtime tick
 * is unchanged, the header carries the trajectory. With taud_max, the closed loop's commanded
 * torque rate at 1 kHz stays within 1.1 x taud_max in the nominal run (throw, where the bound
 * binds: unbounded peak 46 N m/s); at a smooth rest end the torque step between the holding
 * torque and the first / last command is <= taud_max / tick_hz, and <= 1 % of tau_max without a
 * rate bound. Fast: few starts, no continuation.
 * Asserted per tick for every scalar type, and over 10 ticks (10 ms: where a current loop's
 * bandwidth sees it). q16: one lsb of position error (2^-16 rad) x Kp 900 x M11 0.35 kg m^2 is
 * 4.8 mN m, 4.8 N m/s at 1 kHz, so the reference's rounding matters: the runtime evaluates the
 * spline at a Q0.32 u and forms 6 (q_d - q) at 1/6 lsb (runtime/swing_arith.h, swing_ctrl.c);
 * with a Q16.16 u and q_d rounded to the lsb the throw's peak per tick was 1.36 x taud_max.
 * What stays is the reading's own quantisation (the SIL rounds the plant's angle to Q16.16):
 * up to 4.8 N m/s per tick, +0.7 at this run's peak (1.093 x): the per-tick margin in q16 is
 * 0.15 N m/s on this task, the 10-tick one 1.3 N m/s. */
#include "sil_harness.h"
#include "swing_test.h"

#define TAUD 20.0

static int solve_task(sil_case *c, const swing_task *t)
{
    swing_opt_opts opts;
    void *work;
    int st;
    memset(c, 0, sizeof(*c));
    c->task = *t;
    if (swing_lqr_error_gain(c->task.lqr_q, c->task.lqr_r, c->K) != SWING_STATUS_OK)
        return -1;
    swing_opt_defaults(&c->task, &opts);
    opts.starts = 16;
    opts.continuation = 0;
    work = malloc(swing_opt_memsize(&c->task, &opts));
    if (!work)
        return -1;
    st = swing_opt_solve(&c->task, &opts, work, &c->res);
    free(work);
    if (st != SWING_STATUS_OK || c->res.status != SWING_SQP_CONVERGED)
        return -1;
    if (swing_task_needs_stop(&c->task)) {
        /* a motion not at rest at t_f needs its planned stop (the runtime refuses it without).
         * The throw has none within 3.5 N m and 20 N m/s (the stop is rate-bounded too), so
         * the one swingopt writes with stop_optional = yes: without the limits. The rates
         * below are measured up to t_f. */
        int ok = 0;
        st = swing_stop_plan(&c->task, &c->res, &opts, &c->stop_task, &c->stop_res, &ok, 0);
        if (st == SWING_STATUS_OK && !ok)
            st = swing_stop_plan_free(&c->task, &c->res, &opts, &c->stop_task, &c->stop_res);
        if (st != SWING_STATUS_OK || c->stop_res.status != SWING_SQP_CONVERGED)
            return -1;
        c->have_stop = 1;
    }
    c->n_ticks = c->res.ticks_per_seg * (uint32_t)(c->res.n_ctrl - 3);
    c->dt_s = 1.0 / c->task.tick_hz;
    return 0;
}

static void base_task(swing_task *t, int throw_task)
{
    swing_task_defaults(t);
    memset(t->q0, 0, sizeof(t->q0));
    memset(t->qf, 0, sizeof(t->qf));
    if (throw_task) {
        const double q0[4] = {3 * SIL_PI / 4, 0, 0, 0}, qf[4] = {3 * SIL_PI / 8, -SIL_PI / 8, -3, -6};
        memcpy(t->q0, q0, sizeof(q0));
        memcpy(t->qf, qf, sizeof(qf));
        strcpy(t->name, "throw");
    } else {
        t->qf[0] = SIL_PI / 2;
        strcpy(t->name, "shoulder");
    }
    t->n_ctrl = 8;
    t->tick_hz = 1000;
}

static void run_nominal(const sil_case *c, sil_out *o)
{
    sil_scn s;
    memset(&s, 0, sizeof(s));
    s.name = "nominal";
    s.seed = 1;
    s.extra_s = 0.01;
    sil_run(c, &s, o);
}

static void commanded_rate_should_stay_within_bound(void)
{
    static sil_case c;
    swing_task t;
    sil_out o;
    int j;
    base_task(&t, 1);
    t.tau_mode = SWING_TAU_HARD;
    t.tau_max_Nm[0] = t.tau_max_Nm[1] = 3.5;
    t.tau_sat_Nm[0] = t.tau_sat_Nm[1] = 3.5;
    t.taud_max_Nm_s[0] = t.taud_max_Nm_s[1] = TAUD;
    CHECK(solve_task(&c, &t) == 0);
    run_nominal(&c, &o);
    printf("  throw, taud_max %g N m/s, %s, 1 kHz: offline peak %.4f %.4f N m/s; closed loop "
           "commanded peak per tick %.4f %.4f N m/s (%.4f x bound), over 10 ticks %.4f %.4f "
           "(%.4f x); faults %#x\n", TAUD,
           SWING_SCALAR_NAME, c.res.verify.taud_peak_Nm_s[0], c.res.verify.taud_peak_Nm_s[1],
           o.rate_peak_Nm_s[0], o.rate_peak_Nm_s[1],
           fmax(o.rate_peak_Nm_s[0], o.rate_peak_Nm_s[1]) / TAUD, o.rate10_peak_Nm_s[0],
           o.rate10_peak_Nm_s[1], fmax(o.rate10_peak_Nm_s[0], o.rate10_peak_Nm_s[1]) / TAUD,
           (unsigned)o.faults);
    CHECK_INT(o.init_status, SWING_STATUS_OK); /* the runtime took the set: a real run */
    CHECK(c.res.verify.taud_margin_Nm_s >= 0.0);
    CHECK(c.res.verify.taud_margin_Nm_s < 0.05 * TAUD); /* the bound binds */
    CHECK_INT(o.faults, 0);
    for (j = 0; j < 2; j++) {
        CHECK(o.rate10_peak_Nm_s[j] <= 1.1 * TAUD);
        CHECK(o.rate_peak_Nm_s[j] <= 1.1 * TAUD);
    }
}

/* |first command - holding torque at q0| and |first command after t_f - last before|. */
static void steps(const sil_case *c, const sil_out *o, double st[2])
{
    double z[2] = {0.0, 0.0}, g0[2];
    swing_model_inverse(&c->task.model, c->task.q0, z, z, g0);
    st[0] = fmax(fabs(o->tau_first[0] - g0[0]), fabs(o->tau_first[1] - g0[1]));
    st[1] = fmax(fabs(o->tau_after[0] - o->tau_last[0]), fabs(o->tau_after[1] - o->tau_last[1]));
}

static void smooth_end_steps_should_be_small(void)
{
    static sil_case c;
    swing_task t;
    sil_out o;
    double st[2];
    /* shoulder, smooth at both rest ends, rate bound: the holding torque 4.9 N m needs a
     * torque bound above the shipped 2 N m, so none here (runtime clip 100 N m) */
    base_task(&t, 0);
    t.smooth_ends = SWING_SMOOTH_START | SWING_SMOOTH_END;
    t.taud_max_Nm_s[0] = t.taud_max_Nm_s[1] = TAUD;
    CHECK(solve_task(&c, &t) == 0);
    run_nominal(&c, &o);
    CHECK_INT(o.init_status, SWING_STATUS_OK);
    steps(&c, &o, st);
    printf("  shoulder, smooth_ends both, taud_max %g, %s, 1 kHz: step at t = 0 %.3g N m, at "
           "t_f %.3g N m (bound taud_max/tick_hz = %.3g); peak rate per tick %.4f %.4f, over "
           "10 ticks %.4f %.4f N m/s\n", TAUD, SWING_SCALAR_NAME, st[0], st[1], TAUD / 1000.0,
           o.rate_peak_Nm_s[0], o.rate_peak_Nm_s[1], o.rate10_peak_Nm_s[0],
           o.rate10_peak_Nm_s[1]);
    CHECK(st[0] <= TAUD / 1000.0);
    CHECK(st[1] <= TAUD / 1000.0);
    CHECK(o.rate10_peak_Nm_s[0] <= 1.1 * TAUD && o.rate10_peak_Nm_s[1] <= 1.1 * TAUD);
    CHECK(o.rate_peak_Nm_s[0] <= 1.1 * TAUD && o.rate_peak_Nm_s[1] <= 1.1 * TAUD);
    /* without the rate bound the same task's ends: the step is at most 1 % of a torque bound
     * of 10 N m (tau_sat, what the drive is sized for) */
    t.taud_max_Nm_s[0] = t.taud_max_Nm_s[1] = 0.0;
    t.tau_sat_Nm[0] = t.tau_sat_Nm[1] = 10.0;
    CHECK(solve_task(&c, &t) == 0);
    run_nominal(&c, &o);
    CHECK_INT(o.init_status, SWING_STATUS_OK);
    steps(&c, &o, st);
    printf("  shoulder, smooth_ends both, no rate bound, %s, 1 kHz: step at t = 0 %.3g N m, at "
           "t_f %.3g N m (1 %% of 10 N m = 0.1)\n", SWING_SCALAR_NAME, st[0], st[1]);
    CHECK(st[0] <= 0.01 * 10.0);
    CHECK(st[1] <= 0.01 * 10.0);
    /* and the shipped shoulder (no smooth ends): the 6 N m step of issue 13 */
    t.smooth_ends = 0;
    CHECK(solve_task(&c, &t) == 0);
    run_nominal(&c, &o);
    CHECK_INT(o.init_status, SWING_STATUS_OK);
    steps(&c, &o, st);
    printf("  shoulder, smooth_ends none, %s, 1 kHz: step at t = 0 %.3g N m, at t_f %.3g N m\n",
           SWING_SCALAR_NAME, st[0], st[1]);
    CHECK(st[0] > 0.1); /* the measure sees a real step */
}

int main(void)
{
    RUN(commanded_rate_should_stay_within_bound);
    RUN(smooth_end_steps_should_be_small);
    return TEST_SUMMARY();
}
