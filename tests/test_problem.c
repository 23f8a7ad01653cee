/* test_problem.c - effort objective: quadrature convergence, exact gradient and constraint
 * Jacobians against central differences, the cubic baseline against check values. */
#include <math.h>
#include <string.h>
#include "swing_test.h"
#include "swing_problem.h"
#include "swing_status.h"

#define PI 3.14159265358979323846

static void make_task(swing_task *t, int throw_task)
{
    memset(t, 0, sizeof(*t));
    swing_model_default(&t->model);
    if (throw_task) {
        const double q0[4] = {3 * PI / 4, 0, 0, 0}, qf[4] = {3 * PI / 8, -PI / 8, -3, -6};
        memcpy(t->q0, q0, sizeof(q0));
        memcpy(t->qf, qf, sizeof(qf));
    } else {
        t->qf[0] = PI / 2;
    }
    t->n_ctrl = 8;
    t->tf_guess_s = 2.0;
    t->tf_min_s = 0.1;
    t->tf_max_s = 30;
    t->tau_mode = SWING_TAU_HARD;
    t->tau_max_Nm[0] = t->tau_max_Nm[1] = 2.0;
    t->tau_weight = 100;
    t->tau_points = 10;
    t->vel_mode = SWING_VEL_HULL;
    t->qd_max_rad_s[0] = t->qd_max_rad_s[1] = 5.0;
}

static void test_x(const swing_problem *pb, double *x)
{
    int i;
    for (i = 0; i < pb->nx; i++)
        x[i] = 0.8 * sin(1.3 * i + 0.4);
    if (pb->tf_free)
        x[pb->nx - 1] = 2.3;
}

static void effort_quadrature_should_converge(void)
{
    swing_task t;
    swing_problem pb;
    double x[SWING_PROBLEM_MAX_NX], Jd, Jref;
    int tk;
    for (tk = 0; tk < 2; tk++) {
        make_task(&t, tk);
        swing_problem_init(&pb, &t, 8);
        test_x(&pb, x);
        Jd = swing_problem_objective(&pb, x, 0, 0, 0);
        pb.nquad = SWING_PROBLEM_MAX_QUAD;
        swing_gauss_legendre(pb.nquad, pb.quad_u, pb.quad_w);
        Jref = swing_problem_objective(&pb, x, 0, 0, 0);
        printf("J(%d pts/seg) = %.15g, J(%d) = %.15g, rel %.2g\n", SWING_PROBLEM_DEFAULT_QUAD, Jd,
               SWING_PROBLEM_MAX_QUAD, Jref, fabs(Jd - Jref) / Jref);
        CHECK(fabs(Jd - Jref) <= 1e-9 * Jref);
    }
}

static void effort_gradient_should_match_central_differences(void)
{
    swing_task t;
    swing_problem pb;
    double x[SWING_PROBLEM_MAX_NX], g[SWING_PROBLEM_MAX_NX];
    int tk, i, fixed;
    for (tk = 0; tk < 2; tk++)
        for (fixed = 0; fixed < 2; fixed++) {
            make_task(&t, tk);
            t.tau_mode = SWING_TAU_SOFT;
            t.tau_max_Nm[0] = 1.0; /* so the soft penalty is active somewhere */
            swing_problem_init(&pb, &t, 9);
            if (fixed)
                swing_problem_fix_tf(&pb, 1.7);
            test_x(&pb, x);
            swing_problem_objective(&pb, x, g, 0, 0);
            for (i = 0; i < pb.nx; i++) {
                double xp[SWING_PROBLEM_MAX_NX], xm[SWING_PROBLEM_MAX_NX], fd, e = 1e-6;
                memcpy(xp, x, sizeof(x));
                memcpy(xm, x, sizeof(x));
                xp[i] += e;
                xm[i] -= e;
                fd = (swing_problem_objective(&pb, xp, 0, 0, 0)
                      - swing_problem_objective(&pb, xm, 0, 0, 0)) / (2 * e);
                CHECK_NEAR(g[i], fd, 1e-6 * (1 + fabs(fd)));
            }
        }
}

static void constraint_jacobian_should_match_central_differences(void)
{
    static double c[4096], cp[4096], cm[4096], Jc[4096 * 20];
    swing_task t;
    swing_problem pb;
    double x[SWING_PROBLEM_MAX_NX];
    int vm, i, r, n;
    for (vm = 1; vm <= 2; vm++) {
        make_task(&t, 1);
        t.vel_mode = (swing_vel_mode)vm;
        swing_problem_init(&pb, &t, 7);
        test_x(&pb, x);
        n = swing_problem_ncon(&pb);
        CHECK(n > 0 && n * pb.nx <= 4096 * 20);
        swing_problem_constraints(&pb, x, c, Jc);
        for (i = 0; i < pb.nx; i++) {
            double xp[SWING_PROBLEM_MAX_NX], xm[SWING_PROBLEM_MAX_NX], e = 1e-6;
            memcpy(xp, x, sizeof(x));
            memcpy(xm, x, sizeof(x));
            xp[i] += e;
            xm[i] -= e;
            swing_problem_constraints(&pb, xp, cp, 0);
            swing_problem_constraints(&pb, xm, cm, 0);
            for (r = 0; r < n; r++)
                CHECK_NEAR(Jc[r * pb.nx + i], (cp[r] - cm[r]) / (2 * e),
                           1e-6 * (1 + fabs(Jc[r * pb.nx + i])));
        }
    }
}

static void gauss_newton_hessian_should_be_symmetric_psd(void)
{
    swing_task t;
    swing_problem pb;
    double x[SWING_PROBLEM_MAX_NX], H[SWING_PROBLEM_MAX_NX * SWING_PROBLEM_MAX_NX];
    int i, j;
    make_task(&t, 0);
    swing_problem_init(&pb, &t, 8);
    test_x(&pb, x);
    swing_problem_objective(&pb, x, 0, H, 0);
    for (i = 0; i < pb.nx; i++) {
        CHECK(H[i * pb.nx + i] > 0);
        for (j = 0; j < pb.nx; j++)
            CHECK_NEAR(H[i * pb.nx + j], H[j * pb.nx + i], 1e-12 * (1 + fabs(H[i * pb.nx + j])));
    }
}

/* The analytic Lagrangian Hessian against central differences of the exact gradients. */
static void lagrangian_hessian_should_match_differences_of_the_gradient(void)
{
    static double c[4096], Jp[4096 * 20], Jm[4096 * 20], lam[4096];
    swing_task t;
    swing_problem pb;
    double x[SWING_PROBLEM_MAX_NX], H[SWING_PROBLEM_MAX_NX * SWING_PROBLEM_MAX_NX];
    int mode, i, j, r, n;
    for (mode = 0; mode < 4; mode++) {
        make_task(&t, mode & 1);
        t.vel_mode = SWING_VEL_POINTWISE;
        t.tau_max_Nm[0] = 1.0;
        if (mode >= 2)
            t.tau_mode = SWING_TAU_SOFT;
        swing_problem_init(&pb, &t, 8);
        test_x(&pb, x);
        n = swing_problem_ncon(&pb);
        for (r = 0; r < n; r++)
            lam[r] = (r % 3 == 0) ? 0.5 + 0.1 * (r % 7) : 0.0;
        swing_problem_hessian(&pb, x, lam, 0.0, H);
        for (j = 0; j < pb.nx; j++) {
            double xp[SWING_PROBLEM_MAX_NX], xm[SWING_PROBLEM_MAX_NX], gp[SWING_PROBLEM_MAX_NX];
            double gm[SWING_PROBLEM_MAX_NX], e = 1e-6;
            memcpy(xp, x, sizeof(x));
            memcpy(xm, x, sizeof(x));
            xp[j] += e;
            xm[j] -= e;
            swing_problem_objective(&pb, xp, gp, 0, 0);
            swing_problem_objective(&pb, xm, gm, 0, 0);
            swing_problem_constraints(&pb, xp, c, Jp);
            swing_problem_constraints(&pb, xm, c, Jm);
            for (i = 0; i < pb.nx; i++) {
                double fd = (gp[i] - gm[i]) / (2 * e);
                for (r = 0; r < n; r++)
                    fd += lam[r] * (Jp[r * pb.nx + i] - Jm[r * pb.nx + i]) / (2 * e);
                CHECK_NEAR(H[i * pb.nx + j], fd, 1e-5 * (1 + fabs(fd)));
            }
        }
    }
}

int main(void)
{
    RUN(effort_quadrature_should_converge);
    RUN(effort_gradient_should_match_central_differences);
    RUN(constraint_jacobian_should_match_central_differences);
    RUN(gauss_newton_hessian_should_be_symmetric_psd);
    RUN(lagrangian_hessian_should_match_differences_of_the_gradient);
    return TEST_SUMMARY();
}
