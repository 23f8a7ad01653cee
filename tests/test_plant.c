/* test_plant.c - the SIL plant (swing_plant.h): RK4 accuracy, energy, damping, friction,
 * disturbance hook, scaling and its refusals. */
#include <string.h>
#include "swing_plant.h"
#include "swing_status.h"
#include "swing_test.h"

/* RK4 at 0.25 ms on a swinging, unactuated, undamped arm for 2 s: global error O(h^4), energy
 * drift measured 1e-12 J; 1e-9 J leaves room for other compilers and flags. */
#define TOL_ENERGY_J 1e-9
/* Step halving: RK4's global error drops 16x (12 allows for the not yet asymptotic regime);
 * the 0.5 ms vs 0.25 ms difference must stay below 1e-9 rad (measured 7.8e-11). */
#define TOL_RK4_RATIO 12.0
#define TOL_RK4_RAD 1e-9

static void plant_should_conserve_energy_without_torque_or_damping(void)
{
    swing_model mdl;
    swing_plant_opts o;
    swing_plant pl;
    const double x0[4] = {0.3, 1.1, 2.0, -1.0}, tau[2] = {0.0, 0.0};
    double E0;
    int k;
    swing_model_default(&mdl);
    swing_plant_opts_default(&o, &mdl);
    CHECK_INT(swing_plant_init(&pl, &o, x0), SWING_STATUS_OK);
    E0 = swing_plant_energy(&pl);
    for (k = 0; k < 2000; k++)
        CHECK_INT(swing_plant_step(&pl, tau, 1e-3, 4), SWING_STATUS_OK);
    CHECK_NEAR(swing_plant_energy(&pl), E0, TOL_ENERGY_J);
    CHECK_NEAR(pl.t_s, 2.0, 1e-12);
    CHECK_INT(pl.steps, 2000);
}

static void plant_should_converge_at_fourth_order(void)
{
    swing_model mdl;
    swing_plant_opts o;
    swing_plant a, b, c;
    const double x0[4] = {0.0, 0.5, 1.0, 0.0}, tau[2] = {0.4, -0.2};
    double d_ab = 0.0, d_bc = 0.0;
    int k;
    swing_model_default(&mdl);
    mdl.b_Nms[0] = mdl.b_Nms[1] = 0.05;
    swing_plant_opts_default(&o, &mdl);
    swing_plant_init(&a, &o, x0);
    swing_plant_init(&b, &o, x0);
    swing_plant_init(&c, &o, x0);
    for (k = 0; k < 1000; k++) {
        swing_plant_step(&a, tau, 1e-3, 1);
        swing_plant_step(&b, tau, 1e-3, 2);
        swing_plant_step(&c, tau, 1e-3, 4);
    }
    for (k = 0; k < 4; k++) {
        d_ab = fmax(d_ab, fabs(a.x[k] - b.x[k]));
        d_bc = fmax(d_bc, fabs(b.x[k] - c.x[k]));
    }
    printf("  RK4 step halving: %.3g, %.3g (ratio %.1f)\n", d_ab, d_bc, d_ab / d_bc);
    CHECK(d_ab / d_bc > TOL_RK4_RATIO);
    CHECK(d_bc < TOL_RK4_RAD);
}

static void plant_should_lose_energy_to_damping_and_friction(void)
{
    swing_model mdl;
    swing_plant_opts o;
    swing_plant pl;
    const double x0[4] = {0.3, 1.1, 2.0, -1.0}, tau[2] = {0.0, 0.0};
    double E_prev;
    int k, rose = 0;
    swing_model_default(&mdl);
    mdl.b_Nms[0] = mdl.b_Nms[1] = 0.05;
    swing_plant_opts_default(&o, &mdl);
    o.tau_c_Nm[0] = o.tau_c_Nm[1] = 0.05;
    swing_plant_init(&pl, &o, x0);
    E_prev = swing_plant_energy(&pl);
    for (k = 0; k < 2000; k++) {
        double E;
        swing_plant_step(&pl, tau, 1e-3, 4);
        E = swing_plant_energy(&pl);
        if (E > E_prev + 1e-12)
            rose++;
        E_prev = E;
    }
    CHECK_INT(rose, 0);
}

/* Friction opposes the velocity: on a horizontal-gravity-free arm it is the only force. */
static void plant_friction_should_oppose_motion(void)
{
    swing_model mdl;
    swing_plant_opts o;
    swing_plant pl;
    const double x[4] = {0.0, 0.0, 1.0, -1.0}, tau[2] = {0.0, 0.0};
    double qdd[2], M[2][2], f[2];
    swing_model_default(&mdl);
    mdl.g_m_s2 = 0.0;
    swing_plant_opts_default(&o, &mdl);
    o.tau_c_Nm[0] = 0.1;
    o.tau_c_Nm[1] = 0.2;
    swing_plant_init(&pl, &o, x);
    /* with qd1 = -qd2 at theta2 = 0 the Coriolis terms vanish: M qdd = -friction */
    CHECK_INT(swing_plant_accel(&pl, 0.0, x, tau, qdd), SWING_STATUS_OK);
    swing_model_mass(&mdl, x, M);
    f[0] = M[0][0] * qdd[0] + M[0][1] * qdd[1];
    f[1] = M[1][0] * qdd[0] + M[1][1] * qdd[1];
    CHECK_NEAR(f[0], -0.1 * tanh(1.0 / 1e-2), 1e-12);
    CHECK_NEAR(f[1], 0.2 * tanh(1.0 / 1e-2), 1e-12);
}

static void const_disturb(void *ctx, double t_s, const double x[4], double tau_Nm[2])
{
    const double *d = (const double *)ctx;
    (void)t_s;
    (void)x;
    tau_Nm[0] = d[0];
    tau_Nm[1] = d[1];
}

static void plant_disturbance_should_add_to_the_torque(void)
{
    swing_model mdl;
    swing_plant_opts o;
    swing_plant a, b;
    const double x0[4] = {0.2, -0.4, 0.5, 0.1}, d[2] = {0.3, -0.7};
    const double tau_a[2] = {0.1, 0.2}, tau_b[2] = {0.4, -0.5};
    int k;
    swing_model_default(&mdl);
    swing_plant_opts_default(&o, &mdl);
    o.disturb = const_disturb;
    o.disturb_ctx = (void *)d;
    swing_plant_init(&a, &o, x0);
    o.disturb = 0;
    swing_plant_init(&b, &o, x0);
    for (k = 0; k < 200; k++) {
        swing_plant_step(&a, tau_a, 1e-3, 2);
        swing_plant_step(&b, tau_b, 1e-3, 2);
    }
    for (k = 0; k < 4; k++)
        CHECK_NEAR(a.x[k], b.x[k], 1e-13);
}

static void plant_should_scale_only_mass_inertia_and_com(void)
{
    swing_model mdl, s;
    const double ms[2] = {1.2, 0.8}, is[2] = {0.9, 1.1}, rs[2] = {1.1, 0.9};
    swing_model_default(&mdl);
    mdl.b_Nms[1] = 0.3;
    swing_plant_model_scale(&mdl, ms, is, rs, &s);
    CHECK_NEAR(s.m_kg[0], 0.6, 1e-15);
    CHECK_NEAR(s.m_kg[1], 0.4, 1e-15);
    CHECK_NEAR(s.I_kgm2[0], 0.009, 1e-15);
    CHECK_NEAR(s.I_kgm2[1], 0.011, 1e-15);
    CHECK_NEAR(s.r_m[0], 0.275, 1e-15);
    CHECK_NEAR(s.r_m[1], 0.225, 1e-15);
    CHECK_NEAR(s.l_m[0], mdl.l_m[0], 0.0);
    CHECK_NEAR(s.b_Nms[1], 0.3, 0.0);
    CHECK_NEAR(s.g_m_s2, mdl.g_m_s2, 0.0);
}

static void plant_should_refuse_bad_input_and_keep_its_state(void)
{
    swing_model mdl;
    swing_plant_opts o;
    swing_plant pl;
    const double x0[4] = {0.1, 0.2, 0.0, 0.0}, bad_x[4] = {(double)NAN, 0.0, 0.0, 0.0};
    const double nan_tau[2] = {(double)NAN, 0.0}, tau[2] = {0.0, 0.0};
    swing_model_default(&mdl);
    swing_plant_opts_default(&o, &mdl);
    CHECK_INT(swing_plant_init(&pl, &o, bad_x), SWING_STATUS_ENONFINITE);
    o.fric_eps_rad_s = 0.0;
    CHECK_INT(swing_plant_init(&pl, &o, x0), SWING_STATUS_EINVAL);
    o.fric_eps_rad_s = 1e-2;
    CHECK_INT(swing_plant_init(&pl, &o, x0), SWING_STATUS_OK);
    CHECK_INT(swing_plant_step(&pl, nan_tau, 1e-3, 1), SWING_STATUS_ENONFINITE);
    CHECK_INT(swing_plant_step(&pl, tau, 0.0, 1), SWING_STATUS_EINVAL);
    CHECK_INT(swing_plant_step(&pl, tau, 1e-3, 0), SWING_STATUS_EINVAL);
    CHECK_INT(swing_plant_step(0, tau, 1e-3, 1), SWING_STATUS_EINVAL);
    CHECK_INT(pl.n_fail, 1);
    CHECK_INT(pl.steps, 0);
    CHECK_NEAR(pl.x[0], 0.1, 0.0);
    CHECK_NEAR(pl.t_s, 0.0, 0.0);
}

int main(void)
{
    RUN(plant_should_conserve_energy_without_torque_or_damping);
    RUN(plant_should_converge_at_fourth_order);
    RUN(plant_should_lose_energy_to_damping_and_friction);
    RUN(plant_friction_should_oppose_motion);
    RUN(plant_disturbance_should_add_to_the_torque);
    RUN(plant_should_scale_only_mass_inertia_and_com);
    RUN(plant_should_refuse_bad_input_and_keep_its_state);
    return TEST_SUMMARY();
}
