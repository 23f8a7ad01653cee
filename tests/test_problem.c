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


/* General boundary conditions for the derivative tests: cfg 0 default; 1 smooth ends (qdd = 0
 * fixed at both ends, issue 13); 2 a stop (start q, qd, qdd fixed, qdd non-zero; end at rest
 * with a boxed free posture); 3 a free release (end q, qd free, boxed); 4 mixed per joint
 * (start q only / qdd only, end qd only / nothing). Boxes are set so some rows are active. */
#define N_BC_CFG 5
static void set_bc_cfg(swing_problem *pb, int cfg)
{
    const double inf = HUGE_VAL;
    int j;
    for (j = 0; j < 2; j++) {
        const double s0[3] = {pb->bc[j][0], pb->bc[j][1], 0.0}, sf[3] = {pb->bc[j][2], pb->bc[j][3], 0.0};
        const double a0[3] = {pb->bc[j][0], -1.5 + j, 4.0 - 7.0 * j};
        const double lo[3] = {-0.3, -2.0, -inf}, hi[3] = {0.2, 1.0, inf};
        switch (cfg) {
        case 1:
            CHECK_INT(swing_problem_set_bc(pb, j, 0, 7u, s0, 0, 0), SWING_STATUS_OK);
            CHECK_INT(swing_problem_set_bc(pb, j, 1, 7u, sf, 0, 0), SWING_STATUS_OK);
            break;
        case 2:
            CHECK_INT(swing_problem_set_bc(pb, j, 0, 7u, a0, 0, 0), SWING_STATUS_OK);
            CHECK_INT(swing_problem_set_bc(pb, j, 1, SWING_BC_QD | SWING_BC_QDD, sf, lo, hi),
                      SWING_STATUS_OK);
            break;
        case 3:   /* with a landing target: the exact landing rows too */
            CHECK_INT(swing_problem_set_bc(pb, j, 1, 0u, sf, lo, hi), SWING_STATUS_OK);
            pb->target_on = 1;
            pb->target_xy_m[0] = 2.0;
            pb->target_xy_m[1] = -1.0;
            pb->target_tol_m = 1e-4;
            break;
        case 4:
            CHECK_INT(swing_problem_set_bc(pb, j, 0, j ? SWING_BC_QDD : SWING_BC_Q, a0, lo, hi),
                      SWING_STATUS_OK);
            CHECK_INT(swing_problem_set_bc(pb, j, 1, j ? 0u : SWING_BC_QD, sf, lo, hi),
                      SWING_STATUS_OK);
            break;
        default:
            break;
        }
    }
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
    int tk, i, fixed, cfg;
    for (cfg = 0; cfg < N_BC_CFG; cfg++)
    for (tk = 0; tk < 2; tk++)
        for (fixed = 0; fixed < 2; fixed++) {
            make_task(&t, tk);
            t.tau_mode = SWING_TAU_SOFT;
            t.tau_max_Nm[0] = 1.0; /* so the soft penalty is active somewhere */
            swing_problem_init(&pb, &t, 9);
            set_bc_cfg(&pb, cfg);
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
    int vm, i, r, n, cfg;
    for (cfg = 0; cfg < N_BC_CFG; cfg++)
    for (vm = 1; vm <= 4; vm++) {
        make_task(&t, 1);
        t.vel_mode = (swing_vel_mode)(vm > 2 ? vm - 2 : vm);
        if (vm > 2) { /* with the torque-rate rows (both knot sides), damping on */
            t.taud_max_Nm_s[0] = 20.0;
            t.taud_max_Nm_s[1] = 15.0;
            t.model.b_Nms[0] = 0.3;
            t.model.b_Nms[1] = 0.2;
        }
        swing_problem_init(&pb, &t, 7);
        set_bc_cfg(&pb, cfg);
        if (vm == 4)
            swing_problem_fix_tf(&pb, 1.3);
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
    int mode, i, j, r, n, cfg;
    for (cfg = 0; cfg < N_BC_CFG; cfg++)
    for (mode = 0; mode < 9; mode++) {
        make_task(&t, mode & 1);
        t.vel_mode = (mode >= 4 && mode < 6) ? SWING_VEL_HULL : SWING_VEL_POINTWISE;
        t.tau_max_Nm[0] = 1.0;
        if (mode == 2 || mode == 3 || mode == 7)
            t.tau_mode = SWING_TAU_SOFT;
        if (mode >= 6) { /* torque-rate rows (third partials through the jets), and the
                          * effort+time objective */
            t.taud_max_Nm_s[0] = 20.0;
            t.taud_max_Nm_s[1] = 15.0;
            t.model.b_Nms[0] = 0.3;
            t.objective = SWING_OBJ_EFFORT_TIME;
            t.time_weight = 0.7;
        }
        swing_problem_init(&pb, &t, 8);
        set_bc_cfg(&pb, cfg);
        if (mode == 8)
            swing_problem_fix_tf(&pb, 1.9);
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

/* The generalised ends hold: fixed values exactly, and the task path (bc_custom) matches
 * swing_problem_set_bc; the default mask is swing_spline_expand bit for bit. */
static void general_boundary_conditions_should_hold_exactly(void)
{
    swing_task t;
    swing_problem pb;
    double x[SWING_PROBLEM_MAX_NX], P[2][SWING_SPLINE_MAX_CTRL], P4[SWING_SPLINE_MAX_CTRL];
    unsigned m0, m1;
    int j, n, e, k, nbad = 0, nok = 0;
    for (n = 5; n <= 9; n++)
        for (m0 = 0; m0 < 8; m0++)
            for (m1 = 0; m1 < 8; m1++) {
                const double v0[3] = {0.4, -1.1, 2.5}, v1[3] = {-0.7, 3.0, -6.0};
                double tf, z[2][6];
                int rc = 0;
                make_task(&t, 1);
                swing_problem_init(&pb, &t, n);
                for (j = 0; j < 2; j++) {
                    rc |= swing_problem_set_bc(&pb, j, 0, m0, v0, 0, 0);
                    rc |= swing_problem_set_bc(&pb, j, 1, m1, v1, 0, 0);
                }
                if (rc) {   /* only when the two ends' eliminations collide */
                    CHECK(n <= 6);
                    nbad++;
                    continue;
                }
                nok++;
                test_x(&pb, x);
                tf = swing_problem_expand(&pb, x, P);
                swing_problem_state(&pb, x, 0.0, z[0], 0);
                swing_problem_state(&pb, x, tf, z[1], 0);
                for (e = 0; e < 2; e++)
                    for (k = 0; k < 3; k++)
                        if ((e ? m1 : m0) & (1u << k))
                            for (j = 0; j < 2; j++)
                                CHECK_NEAR(z[e][2 * k + j], (e ? v1 : v0)[k], 1e-9);
                CHECK_INT(pb.nx, pb.nfree[0] + pb.nfree[1] + 1);
            }
    printf("  %d mask pairs x n laid out, %d refused (ends collide)\n", nok, nbad);
    /* default: the general expansion is the old one, bit for bit */
    make_task(&t, 1);
    swing_problem_init(&pb, &t, 9);
    test_x(&pb, x);
    swing_problem_expand(&pb, x, P);
    for (j = 0; j < 2; j++) {
        swing_spline_expand(9, x[pb.itf], pb.bc[j], x + j * 5, P4);
        CHECK(memcmp(P4, P[j], 9 * sizeof(double)) == 0);
    }
    /* the task keys reach the problem: bc_custom with smooth ends == set_bc */
    {
        swing_problem pb2;
        double c1[256], c2[256];
        make_task(&t, 0);
        t.bc_custom = 1;
        for (j = 0; j < 2; j++)
            for (e = 0; e < 2; e++) {
                t.bc_fixed[j][e] = 7u;
                for (k = 0; k < 3; k++) {
                    t.bc_lo[j][e][k] = -HUGE_VAL;
                    t.bc_hi[j][e][k] = HUGE_VAL;
                }
            }
        CHECK_INT(swing_problem_init(&pb, &t, 8), SWING_STATUS_OK);
        t.bc_custom = 0;
        swing_problem_init(&pb2, &t, 8);
        set_bc_cfg(&pb2, 1);
        CHECK_INT(pb.nx, pb2.nx);
        CHECK_INT(pb.nx, 2 * (8 - 6) + 1);
        test_x(&pb, x);
        CHECK(swing_problem_ncon(&pb) <= 256);
        swing_problem_constraints(&pb, x, c1, 0);
        swing_problem_constraints(&pb2, x, c2, 0);
        CHECK(memcmp(c1, c2, sizeof(double) * (size_t)swing_problem_ncon(&pb)) == 0);
    }
}

/* dtau/dt against central differences of the inverse dynamics in time, inside segments and
 * one-sided at the knots (jerk is piecewise constant, so the two sides differ). */
static void torque_rate_should_match_time_differences_of_tau(void)
{
    swing_task t;
    swing_problem pb;
    double x[SWING_PROBLEM_MAX_NX];
    int tk, s, k, i, jumps = 0;
    for (tk = 0; tk < 2; tk++) {
        make_task(&t, tk);
        t.model.b_Nms[0] = 0.4;
        t.model.b_Nms[1] = 0.1;
        swing_problem_init(&pb, &t, 9);
        test_x(&pb, x);
        for (s = 0; s < pb.nseg; s++)
            for (k = 0; k <= 4; k++) {
                const double h = x[pb.nx - 1] / pb.nseg, u = k / 4.0, e = 1e-5;
                double td[2], z[6], tp[2], tm[2], t0 = (s + u) * h, fd;
                swing_problem_taud(&pb, x, s, u, td);
                for (i = 0; i < 2; i++) {
                    /* one-sided at the knots: a second-order difference from inside segment s */
                    if (k == 0) {
                        double t2[2];
                        swing_problem_state(&pb, x, t0 + e, z, tp);
                        swing_problem_state(&pb, x, t0 + 2 * e, z, tm);
                        swing_problem_state(&pb, x, t0 + 1e-12, z, t2);
                        fd = (-3.0 * t2[i] + 4.0 * tp[i] - tm[i]) / (2 * e);
                    } else if (k == 4) {
                        double t2[2];
                        swing_problem_state(&pb, x, t0 - e, z, tp);
                        swing_problem_state(&pb, x, t0 - 2 * e, z, tm);
                        swing_problem_state(&pb, x, t0 - 1e-12, z, t2);
                        fd = (3.0 * t2[i] - 4.0 * tp[i] + tm[i]) / (2 * e);
                    } else {
                        swing_problem_state(&pb, x, t0 + e, z, tp);
                        swing_problem_state(&pb, x, t0 - e, z, tm);
                        fd = (tp[i] - tm[i]) / (2 * e);
                    }
                    CHECK_NEAR(td[i], fd, 1e-5 * (1 + fabs(fd)));
                }
                if (k == 4 && s + 1 < pb.nseg) {
                    double tr[2];
                    swing_problem_taud(&pb, x, s + 1, 0.0, tr);
                    if (fabs(tr[0] - td[0]) > 1e-3)
                        jumps++;
                }
            }
    }
    CHECK(jumps > 0); /* the one-sided values really differ: both must be bounded */
}

static void time_objectives_should_have_exact_gradients(void)
{
    swing_task t;
    swing_problem pb;
    double x[SWING_PROBLEM_MAX_NX], g[SWING_PROBLEM_MAX_NX], J, f;
    int ob, i;
    for (ob = 1; ob <= 2; ob++) {
        make_task(&t, 0);
        t.objective = ob;
        t.time_weight = 0.5;
        swing_problem_init(&pb, &t, 8);
        test_x(&pb, x);
        f = swing_problem_objective(&pb, x, g, 0, &J);
        CHECK_NEAR(f, ob == 1 ? x[pb.nx - 1] : J + 0.5 * x[pb.nx - 1], 1e-12 * (1 + f));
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
        swing_problem_fix_tf(&pb, 1.5); /* fixed t_f: the effort is minimised */
        test_x(&pb, x);
        f = swing_problem_objective(&pb, x, 0, 0, &J);
        CHECK(f == J);
    }
}

/* The landing point against an independent ballistic integration (semi-implicit steps of
 * 1e-6 s to the floor crossing, interpolated). */
static void landing_point_should_match_a_ballistic_integration(void)
{
    swing_model mdl;
    int k;
    swing_model_default(&mdl);
    for (k = 0; k < 5; k++) {
        const double z[4] = {0.3 + 0.4 * k, -0.2 * k, -2.0 + 0.7 * k, -3.0 + k};
        const double yf = -1.0, dt = 1e-6;
        double x = mdl.l_m[0] * cos(z[0]) + mdl.l_m[1] * cos(z[0] + z[1]);
        double y = mdl.l_m[0] * sin(z[0]) + mdl.l_m[1] * sin(z[0] + z[1]);
        double vx = (-mdl.l_m[0] * sin(z[0]) * z[2] - mdl.l_m[1] * sin(z[0] + z[1]) * (z[2] + z[3]));
        double vy = (mdl.l_m[0] * cos(z[0]) * z[2] + mdl.l_m[1] * cos(z[0] + z[1]) * (z[2] + z[3]));
        double t = 0.0, tl, xl;
        while (y > yf) {
            const double y0 = y, x0 = x;
            /* exact for constant gravity: y += vy dt - g dt^2/2 */
            x += vx * dt;
            y += vy * dt - 0.5 * mdl.g_m_s2 * dt * dt;
            vy -= mdl.g_m_s2 * dt;
            t += dt;
            if (y <= yf) {
                const double f = (y0 - yf) / (y0 - y);
                x = x0 + f * (x - x0);
                t = t - dt + f * dt;
            }
        }
        xl = swing_problem_landing_x(&mdl, z, yf, &tl);
        CHECK_NEAR(xl, x, 1e-6);
        CHECK_NEAR(tl, t, 1e-6);
    }
}

int main(void)
{
    RUN(landing_point_should_match_a_ballistic_integration);
    RUN(torque_rate_should_match_time_differences_of_tau);
    RUN(time_objectives_should_have_exact_gradients);
    RUN(general_boundary_conditions_should_hold_exactly);
    RUN(effort_quadrature_should_converge);
    RUN(effort_gradient_should_match_central_differences);
    RUN(constraint_jacobian_should_match_central_differences);
    RUN(gauss_newton_hessian_should_be_symmetric_psd);
    RUN(lagrangian_hessian_should_match_differences_of_the_gradient);
    return TEST_SUMMARY();
}
