/* ipopt_backend.c - the optional Ipopt backend (swing_ipopt.h): the problem of swing_problem.h
 * handed to Ipopt's C interface with its exact gradient, the exact constraint Jacobian and the
 * exact Lagrangian Hessian (swing_problem_hessian) in sparse triplet form, or a limited-memory
 * (L-BFGS) Hessian on request, and the result mapped onto the built-in solver's contract.
 * Sparsity: the union of the nonzeros at the start and at two perturbed points (a structural
 * nonzero of these smooth rows is never exactly zero at all three), so the patterns follow
 * whatever rows swing_problem builds without a second copy of its layout here. */
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include "IpStdCInterface.h"
#include "swing_ipopt.h"

/* MUMPS (Ipopt's only linear solver in Debian) is not thread-safe, and Ipopt 3.11 does not guard
 * it (3.14 locks around each MUMPS call). So every instruction of Ipopt and MUMPS runs under this
 * one lock. The lock is dropped inside our evaluation callbacks, which touch only this call's
 * own data: the function evaluations (most of the time here) of several threads overlap, while
 * Ipopt itself runs one thread at a time. This static is the single exception to "no globals". */
static pthread_mutex_t ipopt_lock = PTHREAD_MUTEX_INITIALIZER;

/* Ipopt treats |bound| >= 1e19 as infinite (nlp_{lower,upper}_bound_inf). */
#define IPOPT_INF 2e19

/* Per-call data behind Ipopt's user_data pointer. The constraint rows and their Jacobian are
 * computed together and cached for the point they belong to: Ipopt asks for g and its Jacobian
 * in separate callbacks at the same x. */
typedef struct ipopt_ctx {
    const swing_problem *pb;
    int nx, nc;
    double *xc;        /* [nx] point of the cached c (and Jc when jc_ok) */
    double *c;         /* [nc] */
    double *Jc;        /* [nc * nx] row-major */
    int c_ok, jc_ok;
    int iters, f_evals;
    int nj, nh;        /* sparse Jacobian / lower-triangle Hessian entries */
    int *jr, *jc;      /* [nj] row, column of each Jacobian entry */
    int *hr, *hc;      /* [nh] row >= column of each Hessian entry */
    double *H, *H0, *lam1; /* [nx * nx] dense Hessians, [nc] scaled multipliers */
} ipopt_ctx;

static void unlock_for_eval(void)
{
    pthread_mutex_unlock(&ipopt_lock);
}

static void relock_after_eval(void)
{
    pthread_mutex_lock(&ipopt_lock);
}

static int all_finite(int n, const double *v)
{
    int i;
    for (i = 0; i < n; i++)
        if (!isfinite(v[i]))
            return 0;
    return 1;
}

/* Fills the cache at x: c always, Jc when want_jac. */
static int ctx_constraints(ipopt_ctx *cx, const double *x, int want_jac)
{
    const size_t xb = sizeof(double) * (size_t)cx->nx;
    if (!(cx->c_ok && memcmp(cx->xc, x, xb) == 0 && (cx->jc_ok || !want_jac))) {
        memcpy(cx->xc, x, xb);
        swing_problem_constraints(cx->pb, x, cx->c, want_jac ? cx->Jc : 0);
        cx->c_ok = 1;
        cx->jc_ok = want_jac;
    }
    return all_finite(cx->nc, cx->c) && (!want_jac || all_finite(cx->nc * cx->nx, cx->Jc));
}

static Bool cb_eval_f(Index n, Number *x, Bool new_x, Number *obj, UserDataPtr ud)
{
    ipopt_ctx *cx = (ipopt_ctx *)ud;
    (void)n;
    (void)new_x;
    unlock_for_eval();
    *obj = swing_problem_objective(cx->pb, x, 0, 0, 0);
    cx->f_evals++;
    relock_after_eval();
    return isfinite(*obj) ? TRUE : FALSE;
}

static Bool cb_eval_grad_f(Index n, Number *x, Bool new_x, Number *grad, UserDataPtr ud)
{
    ipopt_ctx *cx = (ipopt_ctx *)ud;
    int ok;
    (void)new_x;
    unlock_for_eval();
    swing_problem_objective(cx->pb, x, grad, 0, 0);
    ok = all_finite(n, grad);
    relock_after_eval();
    return ok ? TRUE : FALSE;
}

static Bool cb_eval_g(Index n, Number *x, Bool new_x, Index m, Number *g, UserDataPtr ud)
{
    ipopt_ctx *cx = (ipopt_ctx *)ud;
    int ok;
    (void)n;
    (void)new_x;
    if (m == 0)
        return TRUE;
    unlock_for_eval();
    ok = ctx_constraints(cx, x, 0);
    memcpy(g, cx->c, sizeof(double) * (size_t)m);
    relock_after_eval();
    return ok ? TRUE : FALSE;
}

/* Sparse pattern: entry k is (jr[k], jc[k]) of the row-major dense Jc. */
static Bool cb_eval_jac_g(Index n, Number *x, Bool new_x, Index m, Index nele, Index *iRow,
                          Index *jCol, Number *values, UserDataPtr ud)
{
    ipopt_ctx *cx = (ipopt_ctx *)ud;
    int ok, k;
    (void)new_x;
    (void)m;
    if (!values) {
        for (k = 0; k < nele; k++) {
            iRow[k] = cx->jr[k];
            jCol[k] = cx->jc[k];
        }
        return TRUE;
    }
    if (nele == 0)
        return TRUE;
    unlock_for_eval();
    ok = ctx_constraints(cx, x, 1);
    for (k = 0; k < nele; k++)
        values[k] = cx->Jc[cx->jr[k] * n + cx->jc[k]];
    relock_after_eval();
    return ok ? TRUE : FALSE;
}

/* obj_factor grad^2 f + sum lambda_i grad^2 c_i, lower triangle on the sparse pattern.
 * swing_problem_hessian gives grad^2 f + sum lam_i grad^2 c_i: with obj_factor > 0 it is called
 * with lambda / obj_factor and scaled; with obj_factor = 0 (Ipopt's restoration phase) the
 * objective part is subtracted. Rows with a zero multiplier are skipped (they add nothing). */
static Bool cb_eval_h(Index n, Number *x, Bool new_x, Number obj_factor, Index m, Number *lambda,
                      Bool new_lambda, Index nele, Index *iRow, Index *jCol, Number *values,
                      UserDataPtr ud)
{
    ipopt_ctx *cx = (ipopt_ctx *)ud;
    int k, i, ok = 1;
    (void)new_x;
    (void)new_lambda;
    if (!values) {
        for (k = 0; k < nele; k++) {
            iRow[k] = cx->hr[k];
            jCol[k] = cx->hc[k];
        }
        return TRUE;
    }
    unlock_for_eval();
    if (obj_factor > 0.0) {
        for (i = 0; i < m; i++)
            cx->lam1[i] = lambda[i] / obj_factor;
        swing_problem_hessian(cx->pb, x, m ? cx->lam1 : 0, 0.0, cx->H);
        for (k = 0; k < nele; k++)
            values[k] = obj_factor * cx->H[cx->hr[k] * n + cx->hc[k]];
    } else {
        swing_problem_hessian(cx->pb, x, m ? lambda : 0, 0.0, cx->H);
        swing_problem_hessian(cx->pb, x, 0, 0.0, cx->H0);
        for (k = 0; k < nele; k++)
            values[k] = cx->H[cx->hr[k] * n + cx->hc[k]] - cx->H0[cx->hr[k] * n + cx->hc[k]];
    }
    ok = all_finite(nele, values);
    relock_after_eval();
    return ok ? TRUE : FALSE;
}

/* The sparse patterns: union of the nonzeros of Jc and of the full Lagrangian Hessian (all
 * multipliers 1) at x0 and at two points moved by deterministic pseudo-random steps inside the
 * box. Fills cx->nj, jr, jc, nh, hr, hc; mask is nc * nx + nx * nx bytes of scratch. */
static void find_patterns(ipopt_ctx *cx, const double *x0, const double *xl, const double *xu,
                          double *xt, unsigned char *mask)
{
    const int nx = cx->nx, nc = cx->nc;
    unsigned long long s = 0x9E3779B97F4A7C15ull;
    int t, i, j;
    memset(mask, 0, (size_t)nc * (size_t)nx + (size_t)nx * (size_t)nx);
    for (i = 0; i < nc; i++)
        cx->lam1[i] = 1.0;
    for (t = 0; t < 3; t++) {
        for (j = 0; j < nx; j++) {
            double v = x0[j];
            if (t > 0) {
                s = s * 6364136223846793005ull + 1442695040888963407ull;
                v += (0.05 + 0.1 * (double)(s >> 11) * (1.0 / 9007199254740992.0))
                     * (t == 1 ? 1.0 : -1.0) * (fabs(v) + 0.3);
            }
            xt[j] = v < xl[j] ? xl[j] : (v > xu[j] ? xu[j] : v);
        }
        cx->c_ok = 0;
        if (nc) {
            ctx_constraints(cx, xt, 1);
            for (i = 0; i < nc * nx; i++)
                if (cx->Jc[i] != 0.0 || !isfinite(cx->Jc[i]))
                    mask[i] = 1;
        }
        swing_problem_hessian(cx->pb, xt, nc ? cx->lam1 : 0, -1.0, cx->H);
        for (i = 0; i < nx; i++)
            for (j = 0; j <= i; j++)
                if (cx->H[i * nx + j] != 0.0 || !isfinite(cx->H[i * nx + j]))
                    mask[nc * nx + i * nx + j] = 1;
    }
    cx->c_ok = 0;
    cx->nj = cx->nh = 0;
    for (i = 0; i < nc; i++)
        for (j = 0; j < nx; j++)
            if (mask[i * nx + j]) {
                cx->jr[cx->nj] = i;
                cx->jc[cx->nj++] = j;
            }
    for (i = 0; i < nx; i++)
        for (j = 0; j <= i; j++)
            if (mask[nc * nx + i * nx + j]) {
                cx->hr[cx->nh] = i;
                cx->hc[cx->nh++] = j;
            }
}

static Bool cb_intermediate(Index alg_mod, Index iter_count, Number obj_value, Number inf_pr,
                            Number inf_du, Number mu, Number d_norm, Number reg_size,
                            Number alpha_du, Number alpha_pr, Index ls_trials, UserDataPtr ud)
{
    ipopt_ctx *cx = (ipopt_ctx *)ud;
    (void)alg_mod; (void)obj_value; (void)inf_pr; (void)inf_du; (void)mu; (void)d_norm;
    (void)reg_size; (void)alpha_du; (void)alpha_pr; (void)ls_trials;
    cx->iters = iter_count;
    return TRUE;
}

static int map_status(int app_status)
{
    switch (app_status) {
    case Solve_Succeeded:
    case Solved_To_Acceptable_Level:
        return SWING_SQP_CONVERGED;
    case Maximum_Iterations_Exceeded:
        return SWING_SQP_ITERLIMIT;
    case Infeasible_Problem_Detected:
        return SWING_SQP_INFEASIBLE;
    default:
        return SWING_SQP_NUMERIC;
    }
}

/* Buffers: x_L, x_U, zL, zU, grad [nx each]; g_L, g_U, g, lam [nc each]; the cache; the
 * Hessians and the pattern arrays. */
static double *alloc_buffers(int nx, int nc, double **p, ipopt_ctx *cx, unsigned char **mask)
{
    const size_t nd = (size_t)nx * 7 + (size_t)nc * 6 + (size_t)nc * (size_t)nx
                      + 2 * (size_t)nx * (size_t)nx + 1;
    const size_t ni = 2 * (size_t)nc * (size_t)nx + (size_t)nx * (size_t)(nx + 1) + 1;
    const size_t nm = (size_t)nc * (size_t)nx + (size_t)nx * (size_t)nx + 1;
    double *base = (double *)malloc(nd * sizeof(double) + ni * sizeof(int) + nm), *q = base;
    int k, *ip;
    if (!base)
        return 0;
    for (k = 0; k < 5; k++, q += nx)
        p[k] = q;               /* x_L, x_U, zL, zU, grad */
    for (k = 5; k < 9; k++, q += nc)
        p[k] = q;               /* g_L, g_U, g, lam */
    p[9] = q; q += nx;          /* xc */
    p[10] = q; q += nc;         /* c */
    p[11] = q; q += (size_t)nc * (size_t)nx; /* Jc */
    p[12] = q; q += nx;         /* pattern probe point */
    cx->H = q; q += (size_t)nx * (size_t)nx;
    cx->H0 = q; q += (size_t)nx * (size_t)nx;
    cx->lam1 = q; q += nc + 1;
    ip = (int *)(void *)q;
    cx->jr = ip; ip += (size_t)nc * (size_t)nx;
    cx->jc = ip; ip += (size_t)nc * (size_t)nx;
    cx->hr = ip; ip += (size_t)nx * (size_t)(nx + 1) / 2;
    cx->hc = ip; ip += (size_t)nx * (size_t)(nx + 1) / 2;
    *mask = (unsigned char *)(void *)(ip + 1);
    return base;
}

int swing_ipopt_solve(const swing_problem *pb, double *x, const swing_sqp_opts *opts,
                      swing_sqp_result *res)
{
    return swing_ipopt_solve_hess(pb, x, opts, SWING_IPOPT_EXACT, res);
}

int swing_ipopt_solve_hess(const swing_problem *pb, double *x, const swing_sqp_opts *opts,
                           int hess, swing_sqp_result *res)
{
    const int nx = pb->nx, nc = swing_problem_ncon(pb);
    double *buf, *p[13], *x_L, *x_U, *zL, *zU, *grad, *g_L, *g_U, *lam, obj = 0.0, kkt = 0.0;
    double tol = opts->tol > 0.0 ? opts->tol : 1e-8;
    double vtol = opts->viol_tol > 0.0 ? opts->viol_tol : 1e-8;
    ipopt_ctx cx;
    IpoptProblem nlp;
    int i, j, app, status;
    unsigned char *mask;

    memset(res, 0, sizeof(*res));
    memset(&cx, 0, sizeof(cx));
    buf = alloc_buffers(nx, nc, p, &cx, &mask);
    if (!buf) {
        res->status = SWING_SQP_NUMERIC;
        return res->status;
    }
    x_L = p[0]; x_U = p[1]; zL = p[2]; zU = p[3]; grad = p[4];
    g_L = p[5]; g_U = p[6]; lam = p[8];
    cx.pb = pb;
    cx.nx = nx;
    cx.nc = nc;
    cx.xc = p[9];
    cx.c = p[10];
    cx.Jc = p[11];

    swing_problem_bounds(pb, x_L, x_U);
    for (j = 0; j < nx; j++)
        x[j] = x[j] < x_L[j] ? x_L[j] : (x[j] > x_U[j] ? x_U[j] : x[j]);
    for (i = 0; i < nc; i++) {
        g_L[i] = -IPOPT_INF;
        g_U[i] = 0.0;
        lam[i] = 0.0;
    }
    find_patterns(&cx, x, x_L, x_U, p[12], mask);

    pthread_mutex_lock(&ipopt_lock);
    nlp = CreateIpoptProblem(nx, x_L, x_U, nc, g_L, g_U, cx.nj, cx.nh, 0, &cb_eval_f, &cb_eval_g,
                             &cb_eval_grad_f, &cb_eval_jac_g, &cb_eval_h);
    if (!nlp) {
        pthread_mutex_unlock(&ipopt_lock);
        free(buf);
        res->status = SWING_SQP_NUMERIC;
        return res->status;
    }
    AddIpoptStrOption(nlp, "sb", "yes");
    AddIpoptIntOption(nlp, "print_level", 0);
    if (hess == SWING_IPOPT_LBFGS)
        AddIpoptStrOption(nlp, "hessian_approximation", "limited-memory");
    AddIpoptStrOption(nlp, "mu_strategy", "adaptive");
    AddIpoptIntOption(nlp, "max_iter", opts->max_iter > 0 ? opts->max_iter : 200);
    /* Ipopt's tol is on its scaled optimality error (the built-in solver's step / KKT test);
     * feasibility in absolute terms as the built-in (rows are relative violations). Bounds are
     * relaxed by at most a tenth of the feasibility tolerance so a converged point stays
     * feasible by our test. */
    AddIpoptNumOption(nlp, "tol", tol);
    AddIpoptNumOption(nlp, "constr_viol_tol", 0.5 * vtol);
    AddIpoptNumOption(nlp, "dual_inf_tol", opts->kkt_tol > 0.0 ? opts->kkt_tol : 1e-6);
    AddIpoptNumOption(nlp, "compl_inf_tol", 0.5 * vtol > 1e-10 ? 0.5 * vtol : 1e-10);
    AddIpoptNumOption(nlp, "bound_relax_factor", 0.1 * vtol);
    AddIpoptNumOption(nlp, "acceptable_tol", 100.0 * tol);
    AddIpoptNumOption(nlp, "acceptable_constr_viol_tol", 0.5 * vtol);
    AddIpoptIntOption(nlp, "acceptable_iter", 10);
    SetIntermediateCallback(nlp, &cb_intermediate);
    app = IpoptSolve(nlp, x, 0, &obj, lam, zL, zU, &cx);
    FreeIpoptProblem(nlp);
    pthread_mutex_unlock(&ipopt_lock);

    /* Final evaluation at the returned x, the same quantities the built-in reports:
     * kkt = inf-norm of grad f + Jc' lam - zL + zU (Ipopt's multipliers, unscaled). */
    status = map_status(app);
    res->f = swing_problem_objective(pb, x, grad, 0, &res->effort);
    res->f_evals = cx.f_evals + 1;
    res->iters = cx.iters;
    if (nc) {
        ctx_constraints(&cx, x, 1);
        for (i = 0; i < nc; i++)
            if (cx.c[i] > res->viol)
                res->viol = cx.c[i];
    }
    for (j = 0; j < nx; j++) {
        double gl = grad[j] - zL[j] + zU[j];
        for (i = 0; i < nc; i++)
            gl += cx.Jc[i * nx + j] * lam[i];
        if (fabs(gl) > kkt || !isfinite(gl))
            kkt = fabs(gl);
    }
    res->kkt = kkt;
    if (!isfinite(res->f) || !all_finite(nx, x))
        status = SWING_SQP_NUMERIC;
    else if (res->viol > vtol)
        status = SWING_SQP_INFEASIBLE; /* as the built-in: infeasible beats everything */
    res->status = status;
    free(buf);
    return status;
}
