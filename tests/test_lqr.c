/* test_lqr.c - CARE solver: residual, closed form of the double integrator, stability. */
#include <math.h>
#include <string.h>
#include "swing_test.h"
#include "swing_lqr.h"
#include "swing_linalg.h"
#include "swing_status.h"

static void care_should_have_small_residual_on_a_general_system(void)
{
    /* an unstable, coupled 3-state 2-input system (not the double integrator) */
    const double A[9] = {0.5, 1.0, 0.0, -0.3, 0.2, 2.0, 1.0, 0.0, -1.0};
    const double B[6] = {1.0, 0.0, 0.0, 0.5, 0.3, 1.0};
    const double Q[9] = {2.0, 0.1, 0.0, 0.1, 1.0, 0.0, 0.0, 0.0, 3.0};
    const double R[4] = {1.0, 0.2, 0.2, 0.5};
    double P[9], K[6], res;
    CHECK_INT(swing_lqr_care(3, 2, A, B, Q, R, P, K), SWING_STATUS_OK);
    res = swing_lqr_residual(3, 2, A, B, Q, R, P);
    printf("general CARE residual %.3g\n", res);
    CHECK(res < 1e-9);
    CHECK_INT(swing_chol_factor(P, 3), 0); /* stabilising solution is positive definite */
}

static void error_gain_should_match_double_integrator_closed_form(void)
{
    /* per joint: kp = sqrt(q1/r), kd = sqrt(q2/r + 2 kp) */
    const double q[4] = {160000, 90000, 800, 300}, r[2] = {1.0, 2.0};
    double K[2][4];
    int j;
    CHECK_INT(swing_lqr_error_gain(q, r, K), SWING_STATUS_OK);
    for (j = 0; j < 2; j++) {
        const double kp = sqrt(q[j] / r[j]), kd = sqrt(q[2 + j] / r[j] + 2.0 * kp);
        CHECK_NEAR(K[j][j], kp, 1e-8 * kp);
        CHECK_NEAR(K[j][2 + j], kd, 1e-8 * kd);
        CHECK_NEAR(K[j][1 - j], 0.0, 1e-8);
        CHECK_NEAR(K[j][3 - j], 0.0, 1e-8);
    }
}

/* e' = (A - B K) e from e(0) = 1 rad must decay: closed loop is stable. */
static void closed_loop_should_be_stable(void)
{
    const double q[4] = {160000, 160000, 800, 800}, r[2] = {1, 1};
    double K[2][4], x[4] = {1.0, -0.5, 0.0, 0.0}, dt = 1e-4;
    int k, i;
    CHECK_INT(swing_lqr_error_gain(q, r, K), SWING_STATUS_OK);
    for (k = 0; k < 20000; k++) { /* 2 s, explicit Euler is fine at this step */
        double u0 = -(K[0][0] * x[0] + K[0][1] * x[1] + K[0][2] * x[2] + K[0][3] * x[3]);
        double u1 = -(K[1][0] * x[0] + K[1][1] * x[1] + K[1][2] * x[2] + K[1][3] * x[3]);
        double dx[4] = {x[2], x[3], u0, u1};
        for (i = 0; i < 4; i++)
            x[i] += dt * dx[i];
    }
    CHECK(fabs(x[0]) < 1e-6 && fabs(x[1]) < 1e-6);
}

int main(void)
{
    RUN(care_should_have_small_residual_on_a_general_system);
    RUN(error_gain_should_match_double_integrator_closed_form);
    RUN(closed_loop_should_be_stable);
    return TEST_SUMMARY();
}
