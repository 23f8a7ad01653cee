/* test_spline.c - B-spline boundary states, derivatives, cubic fit and refit. */
#include <math.h>
#include "swing_test.h"
#include "swing_spline.h"
#include "swing_status.h"

static void make_points(int n, double tf, const double bc[4], double *p)
{
    double freev[SWING_SPLINE_MAX_CTRL];
    int j;
    for (j = 0; j < n - 4; j++)
        freev[j] = sin(1.7 * j + 0.3) * 2.0;
    swing_spline_expand(n, tf, bc, freev, p);
}

static void spline_should_meet_boundary_state(void)
{
    const double bc[4] = {0.7, -1.3, 2.1, 0.4}, tf = 2.37;
    int n;
    for (n = SWING_SPLINE_MIN_CTRL; n <= 20; n++) {
        double p[SWING_SPLINE_MAX_CTRL], q, qd;
        make_points(n, tf, bc, p);
        swing_spline_eval(n, p, tf, 0.0, &q, &qd, 0);
        CHECK_NEAR(q, bc[0], 1e-14);
        CHECK_NEAR(qd, bc[1], 1e-13);
        swing_spline_eval(n, p, tf, tf, &q, &qd, 0);
        CHECK_NEAR(q, bc[2], 1e-14);
        CHECK_NEAR(qd, bc[3], 1e-13);
    }
}

static void spline_derivatives_should_be_true_derivatives(void)
{
    const double bc[4] = {0.2, 0.5, -1.0, 3.0}, tf = 1.9, eps = 1e-5;
    double p[9];
    int k;
    make_points(9, tf, bc, p);
    for (k = 1; k < 100; k++) {
        double t = tf * k / 100.0 + 1e-3, q, qd, qdd, qp, qm, vp, vm;
        swing_spline_eval(9, p, tf, t, &q, &qd, &qdd);
        swing_spline_eval(9, p, tf, t + eps, &qp, &vp, 0);
        swing_spline_eval(9, p, tf, t - eps, &qm, &vm, 0);
        CHECK_NEAR(qd, (qp - qm) / (2 * eps), 1e-7);
        CHECK_NEAR(qdd, (vp - vm) / (2 * eps), 1e-6);
    }
}

static void spline_should_be_c2_across_knots(void)
{
    const double bc[4] = {0.0, 0.0, 1.5, 0.0}, tf = 3.0;
    double p[10];
    int s;
    make_points(10, tf, bc, p);
    for (s = 1; s < 7; s++) {
        double t = s * tf / 7, a[3], b[3];
        swing_spline_eval(10, p, tf, t - 1e-12, a, a + 1, a + 2);
        swing_spline_eval(10, p, tf, t + 1e-12, b, b + 1, b + 2);
        CHECK_NEAR(a[0], b[0], 1e-9);
        CHECK_NEAR(a[1], b[1], 1e-9);
        CHECK_NEAR(a[2], b[2], 1e-6);
    }
}

static void cubic_fit_should_reproduce_the_polynomial(void)
{
    const double bc[4] = {3 * 3.14159265358979 / 4, 0.0, 3 * 3.14159265358979 / 8, -3.0};
    int n, k;
    for (n = 5; n <= 14; n++) {
        double p[SWING_SPLINE_MAX_CTRL], tf = 1.3;
        swing_spline_fit_cubic(n, tf, bc, p);
        for (k = 0; k <= 50; k++) {
            double t = tf * k / 50, a[3], c[3];
            swing_spline_eval(n, p, tf, t, a, a + 1, a + 2);
            swing_cubic_eval(tf, bc, t, c, c + 1, c + 2);
            CHECK_NEAR(a[0], c[0], 1e-12);
            CHECK_NEAR(a[1], c[1], 1e-11);
            CHECK_NEAR(a[2], c[2], 1e-10);
        }
    }
}

static void refit_should_be_exact_for_nested_splines(void)
{
    const double bc[4] = {0.1, 0.2, -0.4, 1.0}, tf = 2.0;
    double p8[8], p13[13], p10[10];
    int k;
    make_points(8, tf, bc, p8);
    CHECK_INT(swing_spline_refit(8, p8, 13, tf, bc, p13), SWING_STATUS_OK); /* 10 = 2 x 5 segs */
    CHECK_INT(swing_spline_refit(8, p8, 10, tf, bc, p10), SWING_STATUS_OK); /* 7 segs: not nested */
    for (k = 0; k <= 100; k++) {
        double t = tf * k / 100, a, b, c;
        swing_spline_eval(8, p8, tf, t, &a, 0, 0);
        swing_spline_eval(13, p13, tf, t, &b, 0, 0);
        swing_spline_eval(10, p10, tf, t, &c, 0, 0);
        CHECK_NEAR(a, b, 1e-11);
        CHECK_NEAR(a, c, 0.05); /* a least-squares fit, not exact */
    }
}

int main(void)
{
    RUN(spline_should_meet_boundary_state);
    RUN(spline_derivatives_should_be_true_derivatives);
    RUN(spline_should_be_c2_across_knots);
    RUN(cubic_fit_should_reproduce_the_polynomial);
    RUN(refit_should_be_exact_for_nested_splines);
    return TEST_SUMMARY();
}
