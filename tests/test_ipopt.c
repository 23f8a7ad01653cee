/* test_ipopt.c - the Ipopt backend against the built-in solver: same starts
 * (swing_opt_start_point), same minima; polishing one backend's optimum with the other; outcome
 * codes; concurrent calls. Built without Ipopt it reports the skip and passes. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "swing_test.h"
#include "swing_opt.h"
#include "swing_sqp.h"
#include "swing_status.h"

#ifndef SWING_HAVE_IPOPT
int main(void)
{
    printf("skipped: built without Ipopt\n");
    return TEST_SUMMARY();
}
#else
#include <pthread.h>
#include "swing_ipopt.h"

#define PI 3.14159265358979323846
#define NSTARTS 12          /* identical starts per constraint set */
/* The brief's agreement bound on J: both solvers stop at KKT ~1e-6 relative or better, and J is
 * quadratic in the distance to the minimum, so a shared minimum gives J equal to ~1e-9; 1e-6
 * leaves room for the flat t_f direction. */
#define J_REL_TOL 1e-6
/* Two runs in the same basin: J within this, then they must agree to J_REL_TOL. Distinct local
 * minima of this problem differ by far more (1.612 / 2.484 / 2.541 for shoulder n = 8). */
#define SAME_BASIN_REL 1e-3
/* x agreement (rad, and s for t_f): the effort is flat along some control-point directions, so
 * x is determined to ~sqrt(J_REL_TOL) where J is to J_REL_TOL. */
#define X_TOL 2e-3

typedef enum { CASE_FREE = 0, CASE_TAU = 1, CASE_TAU_HULL = 2 } case_id;
static const char *case_name[3] = {"unconstrained", "|tau|<=2", "|tau|<=2 & hull |qd|<=5"};

static void make_task(swing_task *t, case_id c)
{
    swing_task_defaults(t);
    strcpy(t->name, "shoulder");
    memset(t->q0, 0, sizeof(t->q0));
    memset(t->qf, 0, sizeof(t->qf));
    t->qf[0] = PI / 2;
    t->n_ctrl = 8;
    t->tf_guess_s = 2.0;
    t->tf_min_s = 0.1;
    t->tf_max_s = 30.0;
    t->tau_points = 10;
    t->tau_mode = c == CASE_FREE ? SWING_TAU_NONE : SWING_TAU_HARD;
    t->tau_max_Nm[0] = t->tau_max_Nm[1] = 2.0;
    t->vel_mode = c == CASE_TAU_HULL ? SWING_VEL_HULL : SWING_VEL_NONE;
    t->qd_max_rad_s[0] = t->qd_max_rad_s[1] = 5.0;
}

static double xdist(int n, const double *a, const double *b)
{
    double d = 0.0;
    int i;
    for (i = 0; i < n; i++)
        if (fabs(a[i] - b[i]) > d)
            d = fabs(a[i] - b[i]);
    return d;
}

static swing_problem pb_shared; /* large: static, not on the stack */

/* From the same starts: wherever both converge into the same basin they agree on J and x.
 * Prints how many starts both converged and how many met in the same minimum. */
static void backends_should_agree_from_the_same_starts(void)
{
    swing_task task;
    swing_sqp_opts o;
    swing_sqp_result rb, ri;
    swing_problem *pb = &pb_shared;
    double x0[SWING_PROBLEM_MAX_NX], xb[SWING_PROBLEM_MAX_NX], xi[SWING_PROBLEM_MAX_NX];
    void *w;
    int c, k, total_same = 0;
    swing_sqp_defaults(&o);
    for (c = 0; c < 3; c++) {
        int both = 0, same = 0, nb = 0, ni = 0;
        make_task(&task, (case_id)c);
        CHECK_INT(swing_problem_init(pb, &task, 0), SWING_STATUS_OK);
        w = malloc(swing_sqp_memsize(pb));
        CHECK(w != 0);
        if (!w)
            return;
        for (k = 0; k < NSTARTS; k++) {
            swing_opt_start_point(pb, &task, task.seed, k, x0);
            memcpy(xb, x0, sizeof(x0));
            memcpy(xi, x0, sizeof(x0));
            swing_sqp_solve(pb, xb, &o, &rb, w);
            swing_ipopt_solve(pb, xi, &o, &ri);
            nb += rb.status == SWING_SQP_CONVERGED;
            ni += ri.status == SWING_SQP_CONVERGED;
            if (ri.status == SWING_SQP_CONVERGED) {
                /* a converged Ipopt result meets our own tests, not only Ipopt's */
                CHECK(ri.viol <= o.viol_tol);
                CHECK(ri.kkt <= 1e-4 * (1.0 + fabs(ri.f)));
            }
            if (rb.status != SWING_SQP_CONVERGED || ri.status != SWING_SQP_CONVERGED)
                continue;
            both++;
            if (fabs(rb.effort - ri.effort) > SAME_BASIN_REL * rb.effort)
                continue;
            same++;
            CHECK_NEAR(ri.effort, rb.effort, J_REL_TOL * rb.effort);
            CHECK_NEAR(xdist(pb->nx, xb, xi), 0.0, X_TOL);
        }
        printf("  shoulder n=8 %-24s %2d starts: builtin %2d converged, ipopt %2d, both %2d, "
               "same minimum %2d\n", case_name[c], NSTARTS, nb, ni, both, same);
        total_same += same;
        free(w);
    }
    /* The landscape has many local minima and the two methods take different paths from a
     * start, so a shared minimum is not guaranteed per case (the polish test below covers every
     * case); over all cases the comparison must have compared something. */
    CHECK(total_same >= 1);
}

/* One backend's optimum is a fixed point of the other: the same formulation, the same
 * optimality conditions. */
static void each_backend_should_keep_the_others_optimum(void)
{
    swing_task task;
    swing_sqp_opts o;
    swing_sqp_result r1, r2;
    swing_problem *pb = &pb_shared;
    double x[SWING_PROBLEM_MAX_NX], x1[SWING_PROBLEM_MAX_NX];
    void *w;
    int c, k;
    swing_sqp_defaults(&o);
    for (c = 0; c < 3; c++) {
        make_task(&task, (case_id)c);
        swing_problem_init(pb, &task, 0);
        w = malloc(swing_sqp_memsize(pb));
        CHECK(w != 0);
        if (!w)
            return;
        /* Ipopt's optimum from the first start it converges on, polished by the built-in */
        for (k = 0; k < NSTARTS; k++) {
            swing_opt_start_point(pb, &task, task.seed, k, x);
            if (swing_ipopt_solve(pb, x, &o, &r1) == SWING_SQP_CONVERGED)
                break;
        }
        CHECK(k < NSTARTS);
        memcpy(x1, x, sizeof(x));
        CHECK_INT(swing_sqp_solve(pb, x, &o, &r2, w), SWING_SQP_CONVERGED);
        CHECK_NEAR(r2.effort, r1.effort, J_REL_TOL * r1.effort);
        CHECK_NEAR(xdist(pb->nx, x, x1), 0.0, X_TOL);
        /* and the built-in's optimum polished by Ipopt */
        for (k = 0; k < NSTARTS; k++) {
            swing_opt_start_point(pb, &task, task.seed, k, x);
            if (swing_sqp_solve(pb, x, &o, &r1, w) == SWING_SQP_CONVERGED)
                break;
        }
        CHECK(k < NSTARTS);
        memcpy(x1, x, sizeof(x));
        CHECK_INT(swing_ipopt_solve(pb, x, &o, &r2), SWING_SQP_CONVERGED);
        CHECK_NEAR(r2.effort, r1.effort, J_REL_TOL * r1.effort);
        CHECK_NEAR(xdist(pb->nx, x, x1), 0.0, X_TOL);
        printf("  %-24s polish: J %.9f (ipopt) / %.9f (builtin)\n", case_name[c], r2.effort,
               r1.effort);
        free(w);
    }
}

static void ipopt_should_report_iteration_limit_and_infeasible(void)
{
    swing_task task;
    swing_sqp_opts o;
    swing_sqp_result r;
    swing_problem *pb = &pb_shared;
    double x[SWING_PROBLEM_MAX_NX];
    swing_sqp_defaults(&o);
    make_task(&task, CASE_FREE);
    swing_problem_init(pb, &task, 0);
    swing_opt_start_point(pb, &task, task.seed, 0, x);
    o.max_iter = 3;
    CHECK_INT(swing_ipopt_solve(pb, x, &o, &r), SWING_SQP_ITERLIMIT);
    CHECK(r.iters <= 3);
    CHECK(isfinite(r.f) && r.f == r.effort);
    /* |tau| <= 0.05 N m cannot hold the arm against gravity for any t_f */
    swing_sqp_defaults(&o);
    make_task(&task, CASE_TAU);
    task.tau_max_Nm[0] = task.tau_max_Nm[1] = 0.05;
    swing_problem_init(pb, &task, 0);
    swing_opt_start_point(pb, &task, task.seed, 0, x);
    CHECK_INT(swing_ipopt_solve(pb, x, &o, &r), SWING_SQP_INFEASIBLE);
    CHECK(r.viol > o.viol_tol);
}

/* The exact Hessian (the default) and Ipopt's L-BFGS: from the built-in optimum moved by
 * 0.05 rad / 2 % t_f both return to it, and the exact one in no more iterations. */
static void exact_and_lbfgs_hessians_should_agree(void)
{
    swing_task task;
    swing_sqp_opts o;
    swing_sqp_result rb, re, rl;
    swing_problem *pb = &pb_shared;
    double x0[SWING_PROBLEM_MAX_NX], xe[SWING_PROBLEM_MAX_NX], xl[SWING_PROBLEM_MAX_NX];
    void *w;
    int c, k, j;
    swing_sqp_defaults(&o);
    for (c = 0; c < 3; c++) {
        make_task(&task, (case_id)c);
        swing_problem_init(pb, &task, 0);
        w = malloc(swing_sqp_memsize(pb));
        if (!w)
            return;
        for (k = 0; k < NSTARTS; k++) {
            swing_opt_start_point(pb, &task, task.seed, k, x0);
            if (swing_sqp_solve(pb, x0, &o, &rb, w) == SWING_SQP_CONVERGED)
                break;
        }
        free(w);
        CHECK_INT(rb.status, SWING_SQP_CONVERGED);
        for (j = 0; j < pb->nx; j++)
            x0[j] = j == pb->nx - 1 ? 1.02 * x0[j] : x0[j] + (j % 2 ? 0.05 : -0.05);
        memcpy(xe, x0, sizeof(xe));
        memcpy(xl, x0, sizeof(xl));
        CHECK_INT(swing_ipopt_solve_hess(pb, xe, &o, SWING_IPOPT_EXACT, &re), SWING_SQP_CONVERGED);
        CHECK_INT(swing_ipopt_solve_hess(pb, xl, &o, SWING_IPOPT_LBFGS, &rl), SWING_SQP_CONVERGED);
        CHECK_NEAR(re.effort, rb.effort, J_REL_TOL * rb.effort);
        CHECK_NEAR(rl.effort, rb.effort, J_REL_TOL * rb.effort);
        CHECK(re.iters <= rl.iters);
        printf("  %-24s J %.9f: exact Hessian %d iterations, L-BFGS %d\n", case_name[c],
               re.effort, re.iters, rl.iters);
    }
}

/* ---- concurrent calls: the result of a start does not depend on another thread's solve ---- */

typedef struct job {
    const swing_problem *pb;
    const swing_task *task;
    int k0;
    double J[4];
} job;

static void *run_job(void *arg)
{
    job *jb = (job *)arg;
    swing_sqp_opts o;
    swing_sqp_result r;
    double x[SWING_PROBLEM_MAX_NX];
    int i;
    swing_sqp_defaults(&o);
    for (i = 0; i < 4; i++) {
        swing_opt_start_point(jb->pb, jb->task, jb->task->seed, jb->k0 + i, x);
        swing_ipopt_solve(jb->pb, x, &o, &r);
        jb->J[i] = r.status == SWING_SQP_CONVERGED ? r.effort : -1.0;
    }
    return 0;
}

static void ipopt_should_give_the_same_results_from_concurrent_threads(void)
{
    swing_task task;
    swing_problem *pb = &pb_shared;
    job seq[2], par[2];
    pthread_t th[2];
    int t, i;
    make_task(&task, CASE_TAU_HULL);
    swing_problem_init(pb, &task, 0);
    for (t = 0; t < 2; t++) {
        seq[t].pb = par[t].pb = pb;
        seq[t].task = par[t].task = &task;
        seq[t].k0 = par[t].k0 = 4 * t;
        run_job(&seq[t]);
    }
    for (t = 0; t < 2; t++)
        CHECK_INT(pthread_create(&th[t], 0, run_job, &par[t]), 0);
    for (t = 0; t < 2; t++)
        pthread_join(th[t], 0);
    for (t = 0; t < 2; t++)
        for (i = 0; i < 4; i++)
            CHECK_NEAR(par[t].J[i], seq[t].J[i], 1e-12 * fabs(seq[t].J[i]));
}

int main(void)
{
    RUN(backends_should_agree_from_the_same_starts);
    RUN(each_backend_should_keep_the_others_optimum);
    RUN(ipopt_should_report_iteration_limit_and_infeasible);
    RUN(exact_and_lbfgs_hessians_should_agree);
    RUN(ipopt_should_give_the_same_results_from_concurrent_threads);
    return TEST_SUMMARY();
}
#endif
