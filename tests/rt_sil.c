/* rt_sil.c - SIL regression and scenarios (issue 2 "Plant and SIL", issue 5 "SIL scenarios"):
 * the RK4 plant (double) and the runtime of this build's scalar type, for both shipped tasks,
 * each task solved once per tick rate. Every scenario states what the controller must achieve
 * and asserts it; its figures are printed (docs/sil.md has the table). */
#include "sil_harness.h"
#include "swing_test.h"

#define N_HZ 3
static const int tick_hz[N_HZ] = {200, 1000, 10000};
static sil_case cases[2][N_HZ]; /* [shoulder, throw][200 Hz, 1 kHz, 10 kHz] */

#define IS_FLOAT (!SWING_R_FIXED && sizeof(swing_real) == 4)
#define IS_DOUBLE (!SWING_R_FIXED && sizeof(swing_real) == 8)

/* ---- targets and tolerances, with their reasons ------------------------------------------- */
/* Issue 2: 2-norm of the 4-vector state error at t_f and effort against the optimiser's J. */
#define TGT_ERR_1K 1e-2
#define TGT_EFF_1K 0.01
#define TGT_ERR_10K 1e-3
#define TGT_EFF_10K 0.001
/* 200 Hz has no target in the issues: zero-order hold over 5 ms costs a half-tick lag, |e|4
 * scales with the tick period (measured 6.4e-3 shoulder, 4.7e-2 throw, 5x the 1 kHz figures);
 * the bound is twice the throw's figure. */
#define TGT_ERR_200 0.1
#define TGT_EFF_200 0.02
/* Per-tick tracking bound |q_d - q| in nominal runs: the half-tick lag times the peak joint
 * speed (<= 5 rad/s) over the tick period, x2: 2.5 qd_max dt. */
#define TRACK_NOMINAL(dt) (12.5 * (dt))
/* Issue 5: the mismatch runs must end within this of the final posture on both joints. */
#define TGT_MISMATCH_RAD 0.05
/* Issue 5 for the reduced-precision builds: final posture error (q16) and effort relative to
 * the double controller's closed loop on the same scenario. */
#define TGT_Q16_POSTURE_RAD 5e-3
#define TGT_EFF_VS_DOUBLE 0.01
/* Largest |tau - tau_double| on the same measurement (tracking ticks). double: the same
 * equations, rounding only. float: 24-bit coefficients times Kp = 900 and |M| <= 0.33.
 * q16: 2^-16 coefficients and measurement, sin/cos 1.2 lsb, times the default gains
 * (Kp = 900: 1.5e-5 rad x 900 x 0.33 kg m^2 = 4.5e-3 N m per quantised angle, reference and
 * measurement both); measured <= 1.1e-2 N m at 10 kHz (u resolution over 5243-tick segments),
 * 7.3e-3 with the softer Kp = 400. */
#define TOL_DTAU (SWING_R_FIXED ? 2e-2 : (IS_FLOAT ? 5e-4 : 1e-9))
/* "at rest" after a fault: the brake law's LQR damping (Kd = 60) leaves this after 3 s. */
#define TOL_REST_RAD_S 1e-2
/* after safe torque off the plant is passive: its energy may only rise by the RK4 error
 * (test_plant: 1e-12 J drift over 2 s), with margin */
#define TOL_PASSIVE_J 1e-6

static double eq_max(const sil_out *o)
{
    return fmax(fabs(o->err[0]), fabs(o->err[1]));
}

/* Print the seed and the scenario if any check since `before` failed. */
static void scn_done(const sil_case *c, const sil_scn *s, int before)
{
    if (swing_test_failures != before)
        printf("  ^ FAILED: scenario %s, task %s, %s build, %d Hz, seed %lu\n", s->name,
               c->task.name, SWING_SCALAR_NAME, c->task.tick_hz, s->seed);
}

static void scn_init(sil_scn *s, const char *name, unsigned long seed)
{
    memset(s, 0, sizeof(*s));
    s->name = name;
    s->seed = seed;
}

/* Invariants every non-fault scenario must keep on every tick. */
static void check_clean(const sil_out *o)
{
    CHECK_INT(o->init_status, SWING_STATUS_OK);
    CHECK_INT(o->n_nonfinite, 0);
    CHECK_INT(o->n_over_limit, 0);
    CHECK_INT(o->n_over_track, 0);
    CHECK_INT(o->n_plant_fail, 0);
    CHECK_INT(o->first_error_status, 0);
    CHECK_INT(o->faults, 0);
    CHECK(o->dtau_max_Nm <= TOL_DTAU);
}

/* ---- issue 2: nominal regression at 200 Hz, 1 kHz, 10 kHz ---------------------------------- */

/* The closed loop reaches x_f with the optimiser's effort; no fault, no clipping, every tick
 * finite and within the tracking bound; the reduced-precision builds end where the double
 * controller does (q16 posture < 5e-3 rad) with its effort to 1 %. */
static void sil_nominal_should_reach_final_state_with_optimal_effort(void)
{
    static const double tgt_err[N_HZ] = {TGT_ERR_200, TGT_ERR_1K, TGT_ERR_10K};
    static const double tgt_eff[N_HZ] = {TGT_EFF_200, TGT_EFF_1K, TGT_EFF_10K};
    int t, h;
    for (t = 0; t < 2; t++)
        for (h = 0; h < N_HZ; h++) {
            const sil_case *c = &cases[t][h];
            int before = swing_test_failures;
            sil_scn s, sd;
            sil_out o, od;
            scn_init(&s, "nominal", 1);
            s.track_bound_rad = TRACK_NOMINAL(c->dt_s);
            sil_run(c, &s, &o);
            sil_print(c, &s, &o);
            sd = s;
            sd.host_law = 1;
            sil_run(c, &sd, &od);
            printf("  %-18s %-8s %-6s %5d Hz  double law: |e|4 %8.2e, effort %+.4f %% of J; "
                   "this build's effort %+.4f %% of it, track peak %.2e rad\n",
                   "", c->task.name, SWING_SCALAR_NAME, c->task.tick_hz, od.err_norm,
                   100 * od.effort_rel, 100 * (o.effort / od.effort - 1), o.track_peak_rad);
            check_clean(&o);
            CHECK_INT(o.sat_ticks, 0);
            CHECK(fabs(o.effort / od.effort - 1) <= TGT_EFF_VS_DOUBLE);
            if (SWING_R_FIXED) {
                CHECK(eq_max(&o) < TGT_Q16_POSTURE_RAD);
            } else {
                CHECK(o.err_norm < tgt_err[h]);
                CHECK(fabs(o.effort_rel) < tgt_eff[h]);
            }
            /* the double build is the double law, tick for tick */
            if (IS_DOUBLE) {
                CHECK_NEAR(o.effort, od.effort, 1e-9 * od.effort);
                CHECK_NEAR(o.err_norm, od.err_norm, 1e-9);
            }
            /* the double law itself meets the targets */
            CHECK(od.err_norm < tgt_err[h]);
            CHECK(fabs(od.effort_rel) < tgt_eff[h]);
            scn_done(c, &s, before);
        }
}

/* Rest-to-rest (shoulder): after t_f the runtime holds the final posture: 1 s later the arm
 * is still there to 1e-3 rad and at rest, no fault. (The throw's planned stop and its hold:
 * tests/rt_stop.c, tests/rt_sil_throw.c.) */
static void sil_shoulder_should_hold_final_posture_after_tf(void)
{
    const sil_case *c = &cases[0][1];
    int before = swing_test_failures, j;
    sil_scn s;
    sil_out o;
    scn_init(&s, "hold after t_f", 1);
    s.extra_s = 1.0;
    sil_run(c, &s, &o);
    sil_print(c, &s, &o);
    check_clean(&o);
    for (j = 0; j < 4; j++)
        CHECK_NEAR(o.x_end[j], c->task.qf[j], 1e-3);
    scn_done(c, &s, before);
}

/* ---- feedback earns its place ------------------------------------------------------------ */

/* Feed-forward only (K = 0, watchdog off) with an exact model ends far off: the zero-order
 * hold alone leaves >= 10x the closed loop's posture error; with the mismatch plant of the
 * next test it ends more than 0.5 rad away. */
static void sil_feedforward_only_should_end_far_off(void)
{
    int t;
    for (t = 0; t < 2; t++) {
        const sil_case *c = &cases[t][1];
        int before = swing_test_failures;
        sil_scn s;
        sil_out o, oc, om;
        scn_init(&s, "nominal", 1);
        sil_run(c, &s, &oc);
        scn_init(&s, "ff only, exact", 1);
        s.own_K = 1; /* K = 0 */
        s.err_max_rad = 1000.0;
        sil_run(c, &s, &o);
        sil_print(c, &s, &o);
        s.name = "ff only, mismatch";
        s.m_scale[0] = s.m_scale[1] = s.I_scale[0] = s.I_scale[1] = 1.2;
        s.r_scale[0] = s.r_scale[1] = 1.1;
        s.b_Nms = 0.05;
        s.tau_c_Nm = 0.05;
        sil_run(c, &s, &om);
        sil_print(c, &s, &om);
        CHECK(eq_max(&o) > 10.0 * eq_max(&oc));
        CHECK(eq_max(&om) > 0.5);
        CHECK_INT(o.n_over_limit + om.n_over_limit, 0);
        scn_done(c, &s, before);
    }
}

/* ---- model mismatch --------------------------------------------------------------------- */

/* Plant masses and inertias +-20 %, CoM offsets +-10 %, b = 0.05 N m s/rad and Coulomb
 * 0.05 N m (tanh, eps 0.01 rad/s) in the plant only: the two corners and 32 seeded draws
 * (each factor uniform in its range). Must end within 0.05 rad of the final posture on both
 * joints, no watchdog trip, torque within limits, with the default gains (w = 30 rad/s,
 * Kp 900, Kd 60). The softer w = 20 (Kp 400, Kd 40) misses on the throw in the heavy-link-2 draws
 * (4 of 34, worst 0.063 rad, no torque limit involved: docs/sil.md); that is why w = 30 is the
 * default. */
#define N_DRAWS 34
static void sil_mismatch_should_end_near_final_posture(void)
{
    int t, d;
    for (t = 0; t < 2; t++) {
        const sil_case *c = &cases[t][1];
        double worst = 0.0, worst_eff = 0.0;
        unsigned worst_sat = 0, n_over = 0;
        sil_rng rng;
        rng.s = 20240605u;
        for (d = 0; d < N_DRAWS; d++) {
            int before = swing_test_failures, j;
            double lim = TGT_MISMATCH_RAD;
            sil_scn s;
            sil_out o;
            scn_init(&s, "mismatch", 20240605u);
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
            sil_run(c, &s, &o);
            if (d < 2)
                sil_print(c, &s, &o);
            if (eq_max(&o) >= TGT_MISMATCH_RAD)
                n_over++;
            CHECK_INT(o.n_nonfinite, 0);
            CHECK_INT(o.n_over_limit, 0);
            CHECK_INT(o.faults, 0);
            CHECK(eq_max(&o) < lim);
            if (eq_max(&o) > worst)
                worst = eq_max(&o);
            if (o.effort_rel > worst_eff)
                worst_eff = o.effort_rel;
            if (o.sat_ticks > worst_sat)
                worst_sat = o.sat_ticks;
            if (swing_test_failures != before)
                printf("  ^ FAILED: draw %d (m %.3f %.3f, I %.3f %.3f, r %.3f %.3f)\n", d,
                       s.m_scale[0], s.m_scale[1], s.I_scale[0], s.I_scale[1],
                       s.r_scale[0], s.r_scale[1]);
            scn_done(c, &s, before);
        }
        printf("  %-18s %-8s %-6s  %d draws (seed 20240605): worst |e_q| %.4f rad, %u of "
               "them >= 0.05 rad, effort up to %+.1f %%, up to %u saturated ticks\n",
               "mismatch", c->task.name, SWING_SCALAR_NAME, N_DRAWS,
               worst, n_over, 100 * worst_eff, worst_sat);
    }
}

/* ---- sensing ------------------------------------------------------------------------------ */

/* Encoder 4096 counts/turn, velocity by differencing through a 20 Hz first-order filter (the
 * user's sensor pipeline), Gaussian noise (1e-3 rad, 1e-2 rad/s), one tick of delay: each
 * must finish without a fault, within limits, near the final state. Bounds are ~2x measured. */
static void sil_sensing_should_stay_on_track(void)
{
    int t, k;
    for (t = 0; t < 2; t++)
        for (k = 0; k < 4; k++) {
            const sil_case *c = &cases[t][1];
            int before = swing_test_failures;
            sil_scn s;
            sil_out o;
            double lim_q = 0.0, lim_norm = 0.0;
            scn_init(&s, "", 7u + (unsigned long)k);
            switch (k) {
            case 0:
                s.name = "encoder 4096+20Hz";
                s.enc_counts = 4096;
                s.vel_diff = 1;
                s.vel_fc_hz = 20;
                lim_q = 0.04;     /* measured <= 0.0174 */
                lim_norm = 0.2;   /* measured <= 0.076 (velocity: quantisation / filter) */
                break;
            case 1:
                s.name = "noise";
                s.noise_q_rad = 1e-3;
                s.noise_qd_rad_s = 1e-2;
                lim_q = 5e-3;     /* measured <= 7e-4 */
                lim_norm = 3e-2;  /* measured <= 1.1e-2 */
                break;
            case 2:
                s.name = "delay 1 tick";
                s.delay_ticks = 1;
                lim_q = 1e-2;     /* measured <= 4.2e-3 */
                lim_norm = 5e-2;  /* measured <= 2.4e-2 */
                break;
            default:
                s.name = "all three";
                s.enc_counts = 4096;
                s.vel_diff = 1;
                s.vel_fc_hz = 20;
                s.noise_q_rad = 1e-3;
                s.noise_qd_rad_s = 1e-2;
                s.delay_ticks = 1;
                lim_q = 0.05;
                lim_norm = 0.3;
                break;
            }
            sil_run(c, &s, &o);
            sil_print(c, &s, &o);
            CHECK_INT(o.n_nonfinite, 0);
            CHECK_INT(o.n_over_limit, 0);
            CHECK_INT(o.faults, 0);
            CHECK(eq_max(&o) < lim_q);
            CHECK(o.err_norm < lim_norm);
            CHECK(o.dtau_max_Nm <= TOL_DTAU);
            scn_done(c, &s, before);
        }
}

/* ---- actuation ---------------------------------------------------------------------------- */

/* A disturbance pulse at t_f / 2: (a) 1 N m for 50 ms: no clipping needed, the loop recovers
 * to the nominal final error; (b) a pulse as large as the actuator limit for 50 ms drives the
 * command into the limits (saturation exercised), the loop still recovers: no fault, |e|4 < 1e-2;
 * (c) beyond recovery: the watchdog latches and the safe command takes over. */
static void sil_disturbance_pulse_should_be_rejected_within_limits(void)
{
    int t, k;
    for (t = 0; t < 2; t++)
        for (k = 0; k < 3; k++) {
            const sil_case *c = &cases[t][1];
            int before = swing_test_failures;
            sil_scn s;
            sil_out o;
            scn_init(&s, k == 0 ? "pulse 1Nm 50ms" : (k == 1 ? "pulse saturating" :
                                                       "pulse unrecoverable"), 1);
            s.pulse_t0_s = 0.5 * c->res.tf_s;
            s.pulse_len_s = k == 2 ? 0.3 : 0.05;
            /* saturating: a pulse as large as the actuator's limit */
            s.pulse_Nm[0] = k == 0 ? 1.0 : (k == 1 ? c->task.tau_sat_Nm[0] : 4.0);
            s.pulse_Nm[1] = k == 0 ? 1.0 : (k == 1 ? c->task.tau_sat_Nm[1] : 4.0);
            s.extra_s = k == 2 ? 3.0 : 0.0;
            sil_run(c, &s, &o);
            sil_print(c, &s, &o);
            CHECK_INT(o.n_nonfinite, 0);
            CHECK_INT(o.n_over_limit, 0);
            if (k < 2) {
                CHECK_INT(o.faults, 0);
                CHECK(o.err_norm < TGT_ERR_1K);
                if (k == 1)
                    CHECK(o.sat_ticks > 0);
            } else {
                CHECK_INT(o.faults, SWING_CTRL_FAULT_TRACKING);
                CHECK_INT(o.first_error_status, SWING_STATUS_ETRACKING);
                CHECK_INT(o.n_not_safe, 0);
                CHECK(o.safe_dtau_max_Nm <= TOL_DTAU);
                /* brake on the live sensor for brake_ticks, then safe torque off: from then on
                 * the arm is passive (no energy added), so it cannot outrun its energy */
                printf("  %-18s %-8s %-6s  ETRACKING on tick %u, safe torque off on tick %u; "
                       "end |qd| = %.2f %.2f rad/s (passive bound %.2f)\n", "", c->task.name,
                       SWING_SCALAR_NAME, (unsigned)o.first_error_tick, (unsigned)o.sto_tick,
                       fabs(o.x_end[2]), fabs(o.x_end[3]), o.qd_passive_bound);
                CHECK_INT(o.n_sto_wrong, 0);
                CHECK_INT(o.sto_tick, o.first_error_tick + 500u); /* brake_ticks at 1 kHz */
                CHECK(o.E_rise_J <= TOL_PASSIVE_J);
                CHECK(fabs(o.x_end[2]) <= o.qd_passive_bound &&
                      fabs(o.x_end[3]) <= o.qd_passive_bound);
            }
            scn_done(c, &s, before);
        }
}

/* ---- faults ------------------------------------------------------------------------------- */

/* At t_f / 2: a NaN angle, an angle of 1e4 rad, a velocity of 1e4 rad/s (one tick each):
 * the fault is raised on that very tick (EFAULT returned, diag.fault_tick = that tick, the
 * right fault bit), every later tick is the safe command of swing_ctrl.h (flag set, torque as
 * the double brake law on the same measurement), never beyond the limits, and the arm is at
 * rest 3 s later. */
static void sil_bad_measurement_should_fault_within_one_tick(void)
{
    static const sil_fault kinds[3] = {SIL_FAULT_NAN, SIL_FAULT_RANGE_Q, SIL_FAULT_RANGE_QD};
    static const char *names[3] = {"fault NaN q", "fault q 1e4 rad", "fault qd 1e4 rad/s"};
    static const uint32_t bits[3] = {SWING_CTRL_FAULT_MEAS_Q, SWING_CTRL_FAULT_MEAS_Q,
                                     SWING_CTRL_FAULT_MEAS_QD};
    int t, k;
    for (t = 0; t < 2; t++)
        for (k = 0; k < 3; k++) {
            const sil_case *c = &cases[t][1];
            int before = swing_test_failures;
            sil_scn s;
            sil_out o;
            scn_init(&s, names[k], 1);
            s.fault = kinds[k];
            s.fault_t_s = 0.5 * c->res.tf_s;
            s.extra_s = 3.0;
            sil_run(c, &s, &o);
            sil_print(c, &s, &o);
            printf("  %-18s %-8s %-6s  injected tick %u, error status %d on tick %u, "
                   "fault_tick %u; at rest at q = %.3f %.3f rad\n", "", c->task.name,
                   SWING_SCALAR_NAME, (unsigned)o.fault_at_tick, (int)o.first_error_status,
                   (unsigned)o.first_error_tick, (unsigned)o.fault_tick, o.x_end[0], o.x_end[1]);
            CHECK_INT(o.first_error_status, SWING_STATUS_EFAULT);
            CHECK_INT(o.first_error_tick, o.fault_at_tick);
            CHECK_INT(o.fault_tick, o.fault_at_tick);
            CHECK_INT(o.faults, bits[k]);
            CHECK_INT(o.n_not_safe, 0);
            CHECK_INT(o.n_sto_wrong, 0); /* a bad value is no stale sensor: brake, no STO */
            CHECK_INT(o.sto_tick, UINT32_MAX);
            CHECK(o.safe_dtau_max_Nm <= TOL_DTAU);
            CHECK_INT(o.n_nonfinite, 0);
            CHECK_INT(o.n_over_limit, 0);
            CHECK_INT(o.n_over_track, 0);
            CHECK(fabs(o.x_end[2]) < TOL_REST_RAD_S && fabs(o.x_end[3]) < TOL_REST_RAD_S);
            scn_done(c, &s, before);
        }
}

/* A sensor that freezes at t_f / 2 (q and qd repeat their last reading). The stale rule of
 * swing_ctrl.h becomes decidable W ticks later (the harness runs its own copy of the rule on
 * the same readings): the runtime must latch EFAULT with SWING_CTRL_FAULT_STALE within one
 * tick of that, and from then on command zero torque (safe torque off). The arm is then
 * passive: its energy never rises above the value at the switch-off, and 1 s after the freeze
 * |qd| is within what a passive pendulum with that energy can reach. (Before the stale rule the
 * watchdog tripped 122 / 245 ticks after the freeze and the brake law on the stale reading
 * was a constant torque: link 2 spun up to 137 / 100 rad/s, docs/sil.md.) */
static void sil_frozen_sensor_should_fault_and_release(void)
{
    int t;
    for (t = 0; t < 2; t++) {
        const sil_case *c = &cases[t][1];
        int before = swing_test_failures;
        sil_scn s;
        sil_out o;
        scn_init(&s, "frozen sensor", 1);
        s.fault = SIL_FAULT_FROZEN;
        s.fault_t_s = 0.5 * c->res.tf_s;
        s.extra_s = 1.0;
        sil_run(c, &s, &o);
        sil_print(c, &s, &o);
        printf("  %-18s %-8s %-6s  frozen at tick %u, stale rule decidable at tick %u, EFAULT "
               "(STALE) on tick %u, STO from tick %u; 1 s after the freeze |qd| = %.2f %.2f "
               "rad/s (passive bound %.2f), energy rise %.1e J\n", "", c->task.name, SWING_SCALAR_NAME, (unsigned)o.fault_at_tick,
               (unsigned)o.stale_tick, (unsigned)o.first_error_tick, (unsigned)o.sto_tick,
               o.qd_1s[0], o.qd_1s[1], o.qd_passive_bound, o.E_rise_J);
        CHECK_INT(o.first_error_status, SWING_STATUS_EFAULT);
        CHECK_INT(o.faults, SWING_CTRL_FAULT_STALE);
        CHECK(o.stale_tick != UINT32_MAX);
        CHECK(o.first_error_tick >= o.fault_at_tick);
        CHECK(o.first_error_tick <= o.stale_tick + 1u);
        CHECK(o.first_error_tick + 1u >= o.stale_tick);
        CHECK_INT(o.sto_tick, o.first_error_tick);
        CHECK_INT(o.n_sto_wrong, 0);
        CHECK_INT(o.n_not_safe, 0);
        CHECK(o.safe_dtau_max_Nm == 0.0); /* exactly zero torque */
        CHECK(o.E_rise_J <= TOL_PASSIVE_J);
        CHECK(o.qd_1s[0] <= o.qd_passive_bound && o.qd_1s[1] <= o.qd_passive_bound);
        CHECK_INT(o.n_nonfinite, 0);
        CHECK_INT(o.n_over_limit, 0);
        scn_done(c, &s, before);
    }
}

/* The control task misses 1 or 20 ticks at t_f / 2 (the actuator holds the last command, the
 * runtime's tick clock pauses): no fault, limits kept, and when the runtime's clock reaches
 * t_f the arm is at the final state to the nominal target. */
static void sil_stalled_ticks_should_be_absorbed(void)
{
    static const uint32_t stalls[2] = {1, 20};
    int t, k;
    for (t = 0; t < 2; t++)
        for (k = 0; k < 2; k++) {
            const sil_case *c = &cases[t][1];
            int before = swing_test_failures;
            sil_scn s;
            sil_out o;
            scn_init(&s, k ? "stall 20 ticks" : "stall 1 tick", 1);
            s.fault = SIL_FAULT_STALL;
            s.fault_t_s = 0.5 * c->res.tf_s;
            s.stall_ticks = stalls[k];
            sil_run(c, &s, &o);
            sil_print(c, &s, &o);
            CHECK_INT(o.n_nonfinite, 0);
            CHECK_INT(o.n_over_limit, 0);
            CHECK_INT(o.faults, 0);
            CHECK(o.err_norm < TGT_ERR_1K);
            scn_done(c, &s, before);
        }
}

int main(void)
{
    int t, h;
    static const char *paths[2] = {"tasks/shoulder.task", "tasks/throw.task"};
    printf("SIL, %s runtime\n", SWING_SCALAR_NAME);
    for (t = 0; t < 2; t++)
        for (h = 0; h < N_HZ; h++)
            if (sil_case_solve(&cases[t][h], paths[t], tick_hz[h], 0) != 0) {
                printf("cannot solve %s at %d Hz\n", paths[t], tick_hz[h]);
                return 1;
            }
    RUN(sil_nominal_should_reach_final_state_with_optimal_effort);
    RUN(sil_shoulder_should_hold_final_posture_after_tf);
    RUN(sil_feedforward_only_should_end_far_off);
    RUN(sil_mismatch_should_end_near_final_posture);
    RUN(sil_sensing_should_stay_on_track);
    RUN(sil_disturbance_pulse_should_be_rejected_within_limits);
    RUN(sil_bad_measurement_should_fault_within_one_tick);
    RUN(sil_frozen_sensor_should_fault_and_release);
    RUN(sil_stalled_ticks_should_be_absorbed);
    return TEST_SUMMARY();
}
