/* test_model.c - double-pendulum dynamics against the independent check values, energy, derivatives. */
#include <math.h>
#include "swing_test.h"
#include "swing_model.h"
#include "swing_status.h"

#define PI 3.14159265358979323846
#define TOL_CHECKVAL 1e-9   /* check-values.md prints 12 significant digits */

static void model_should_match_check_values(void)
{
    static const double rows[5][8] = {
        {0, 0, 0, 0, 0, 0, 4.905, 1.22625},
        {PI / 2, 0, 0, 0, 0, 0, 0, 0},
        {0.3, -0.7, 1.2, -2, 0.5, 3, 5.03039481573, 1.2397477704},
        {3 * PI / 4, 0, 0, 0, -1, 2, -3.59335876172, -0.88833969043},
        {-1, 2, -3, 4, 10, -5, 4.58344386443, 1.12018373232},
    };
    swing_model mdl;
    int i;
    swing_model_default(&mdl);
    for (i = 0; i < 5; i++) {
        double tau[2];
        swing_model_inverse(&mdl, rows[i], rows[i] + 2, rows[i] + 4, tau);
        CHECK_NEAR(tau[0], rows[i][6], TOL_CHECKVAL);
        CHECK_NEAR(tau[1], rows[i][7], TOL_CHECKVAL);
    }
    {
        double tau[2];
        mdl.b_Nms[0] = mdl.b_Nms[1] = 0.1;
        swing_model_inverse(&mdl, rows[2], rows[2] + 2, rows[2] + 4, tau);
        CHECK_NEAR(tau[0], 5.15039481573, TOL_CHECKVAL);
        CHECK_NEAR(tau[1], 1.0397477704, TOL_CHECKVAL);
    }
}

/* A payload at the tip folded into link 2 (m2', r2', I2') against the arm's inverse dynamics plus
 * the point mass added by hand: tau_p = J' mp (J qdd + Jdot qd + g e_y), J the tip Jacobian. */
static void payload_should_match_the_point_mass_added_by_hand(void)
{
    swing_model arm, with;
    const double mp = 0.1;
    int k;
    swing_model_default(&arm);
    arm.m_kg[1] = 0.4;
    arm.r_m[1] = 0.2;
    arm.l_m[1] = 0.55;
    arm.I_kgm2[1] = 0.012;
    arm.b_Nms[0] = 0.03;
    swing_model_add_tip_mass(&arm, mp, &with);
    CHECK_NEAR(with.m_kg[1], 0.5, 1e-15);
    CHECK_NEAR(with.r_m[1], (0.4 * 0.2 + 0.1 * 0.55) / 0.5, 1e-15);
    for (k = 0; k < 100; k++) {
        const double q[2] = {sin(k * 1.3) * 3, cos(k * 0.7) * 3};
        const double qd[2] = {sin(k * 2.1) * 5, k * 0.03 - 1.5};
        const double qdd[2] = {cos(k * 0.37) * 20, sin(k * 0.91) * 20};
        const double l1 = arm.l_m[0], l2 = arm.l_m[1], g = arm.g_m_s2;
        const double s1 = sin(q[0]), c1 = cos(q[0]), s12 = sin(q[0] + q[1]), c12 = cos(q[0] + q[1]);
        const double w1 = qd[0], w12 = qd[0] + qd[1];
        /* tip x = l1 c1 + l2 c12, y = l1 s1 + l2 s12 */
        const double Jx[2] = {-l1 * s1 - l2 * s12, -l2 * s12}, Jy[2] = {l1 * c1 + l2 * c12, l2 * c12};
        const double ax = Jx[0] * qdd[0] + Jx[1] * qdd[1] - l1 * c1 * w1 * w1 - l2 * c12 * w12 * w12;
        const double ay = Jy[0] * qdd[0] + Jy[1] * qdd[1] - l1 * s1 * w1 * w1 - l2 * s12 * w12 * w12;
        double ta[2], tw[2];
        int i;
        swing_model_inverse(&arm, q, qd, qdd, ta);
        swing_model_inverse(&with, q, qd, qdd, tw);
        for (i = 0; i < 2; i++)
            CHECK_NEAR(tw[i], ta[i] + mp * (Jx[i] * ax + Jy[i] * (ay + g)), 1e-11);
    }
    swing_model_add_tip_mass(&arm, 0.0, &with);
    CHECK(with.m_kg[1] == arm.m_kg[1] && with.r_m[1] == arm.r_m[1]
          && with.I_kgm2[1] == arm.I_kgm2[1]);
}

static void model_inverse_and_forward_should_agree(void)
{
    swing_model mdl;
    int k;
    swing_model_default(&mdl);
    mdl.b_Nms[0] = 0.05;
    mdl.b_Nms[1] = 0.02;
    for (k = 0; k < 200; k++) {
        double q[2] = {sin(k * 1.3) * 3, cos(k * 0.7) * 3}, qd[2] = {sin(k * 2.1) * 5, k * 0.03 - 3};
        double qdd[2] = {cos(k * 0.37) * 20, sin(k * 0.91) * 20}, tau[2], back[2];
        swing_model_inverse(&mdl, q, qd, qdd, tau);
        CHECK_INT(swing_model_forward(&mdl, q, qd, tau, back), SWING_STATUS_OK);
        CHECK_NEAR(back[0], qdd[0], 1e-10);
        CHECK_NEAR(back[1], qdd[1], 1e-10);
    }
}

static void model_jacobian_should_match_central_differences(void)
{
    swing_model mdl;
    const double eps = 1e-6, tol = 1e-7; /* central difference error ~ eps^2 * |tau'''| */
    int k, i, j;
    swing_model_default(&mdl);
    mdl.b_Nms[0] = 0.07;
    mdl.b_Nms[1] = 0.03;
    for (k = 0; k < 20; k++) {
        double z[6] = {sin(k * 1.1) * 2, cos(k * 0.3) * 2, sin(k * 0.5) * 4, cos(k * 1.7) * 4,
                       sin(k * 0.2) * 9, cos(k * 0.8) * 9};
        double tau[2], J[3][2][2];
        swing_model_inverse_jac(&mdl, z, z + 2, z + 4, tau, J[0], J[1], J[2]);
        for (j = 0; j < 6; j++) {
            double zp[6], zm[6], tp[2], tm[2];
            for (i = 0; i < 6; i++)
                zp[i] = zm[i] = z[i];
            zp[j] += eps;
            zm[j] -= eps;
            swing_model_inverse(&mdl, zp, zp + 2, zp + 4, tp);
            swing_model_inverse(&mdl, zm, zm + 2, zm + 4, tm);
            for (i = 0; i < 2; i++)
                CHECK_NEAR(J[j / 2][i][j % 2], (tp[i] - tm[i]) / (2 * eps), tol);
        }
    }
}

static void model_hessian_should_match_differences_of_the_jacobian(void)
{
    swing_model mdl;
    const double eps = 1e-6, tol = 1e-6;
    int k, i, a, b;
    swing_model_default(&mdl);
    for (k = 0; k < 20; k++) {
        double z[6] = {sin(k * 0.9) * 2, cos(k * 0.4) * 2, sin(k * 0.6) * 4, cos(k * 1.3) * 4,
                       sin(k * 0.25) * 9, cos(k * 0.7) * 9};
        double S[2][6][6];
        swing_model_inverse_hess(&mdl, z, z + 2, z + 4, S);
        for (b = 0; b < 6; b++) {
            double zp[6], zm[6], Jp[3][2][2], Jm[3][2][2], tau[2];
            for (i = 0; i < 6; i++)
                zp[i] = zm[i] = z[i];
            zp[b] += eps;
            zm[b] -= eps;
            swing_model_inverse_jac(&mdl, zp, zp + 2, zp + 4, tau, Jp[0], Jp[1], Jp[2]);
            swing_model_inverse_jac(&mdl, zm, zm + 2, zm + 4, tau, Jm[0], Jm[1], Jm[2]);
            for (i = 0; i < 2; i++)
                for (a = 0; a < 6; a++)
                    CHECK_NEAR(S[i][a][b], (Jp[a / 2][i][a % 2] - Jm[a / 2][i][a % 2]) / (2 * eps),
                               tol);
        }
    }
}

/* RK4 with tau = 0, b = 0: energy must be conserved to integration accuracy. */
static void model_should_conserve_energy_without_torque(void)
{
    swing_model mdl;
    double x[4] = {0.3, 1.0, 0.0, 0.0}, e0, e1, dt = 1e-4;
    const double zero[2] = {0, 0};
    int k, i;
    swing_model_default(&mdl);
    e0 = swing_model_energy(&mdl, x, x + 2);
    for (k = 0; k < 50000; k++) { /* 5 s of chaotic swinging */
        double k1[4], k2[4], k3[4], k4[4], y[4];
        swing_model_forward(&mdl, x, x + 2, zero, k1 + 2);
        k1[0] = x[2]; k1[1] = x[3];
        for (i = 0; i < 4; i++) y[i] = x[i] + 0.5 * dt * k1[i];
        swing_model_forward(&mdl, y, y + 2, zero, k2 + 2);
        k2[0] = y[2]; k2[1] = y[3];
        for (i = 0; i < 4; i++) y[i] = x[i] + 0.5 * dt * k2[i];
        swing_model_forward(&mdl, y, y + 2, zero, k3 + 2);
        k3[0] = y[2]; k3[1] = y[3];
        for (i = 0; i < 4; i++) y[i] = x[i] + dt * k3[i];
        swing_model_forward(&mdl, y, y + 2, zero, k4 + 2);
        k4[0] = y[2]; k4[1] = y[3];
        for (i = 0; i < 4; i++) x[i] += dt / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
    e1 = swing_model_energy(&mdl, x, x + 2);
    printf("energy drift over 5 s: %.3g J (of %.3g)\n", e1 - e0, e0);
    CHECK_NEAR(e1, e0, 1e-8);
    CHECK(fabs(x[0] - 0.3) > 1e-3); /* it did move */
}

int main(void)
{
    RUN(model_should_match_check_values);
    RUN(payload_should_match_the_point_mass_added_by_hand);
    RUN(model_inverse_and_forward_should_agree);
    RUN(model_jacobian_should_match_central_differences);
    RUN(model_hessian_should_match_differences_of_the_jacobian);
    RUN(model_should_conserve_energy_without_torque);
    return TEST_SUMMARY();
}
