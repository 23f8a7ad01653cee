/* swing_sqp.h - the built-in NLP solver: SQP with the exact Lagrangian Hessian (or Gauss-Newton:
 * the effort is a sum of squared quadrature residuals), an elastic dense QP subproblem, a box trust
 * region and an l-inf exact-penalty line search. libc + libm only; caller-owned workspace. */
#ifndef SWING_SQP_H
#define SWING_SQP_H

#include <stddef.h>
#include "swing_problem.h"

typedef enum swing_sqp_status {
    SWING_SQP_CONVERGED = 0,   /* KKT conditions met to tolerance */
    SWING_SQP_ITERLIMIT = 1,   /* max_iter reached; x is the last iterate */
    SWING_SQP_INFEASIBLE = 2,  /* stopped with constraint violation > tol; x = least violation */
    SWING_SQP_NUMERIC = -1     /* QP or factorisation failure, or non-finite values */
} swing_sqp_status;

typedef enum swing_sqp_hess {
    SWING_SQP_HESS_GN = 0,     /* Gauss-Newton: J'J of the quadrature residuals (PSD) */
    SWING_SQP_HESS_EXACT = 1   /* exact Lagrangian Hessian (analytic second derivatives),
                                  eigenvalues clipped to stay positive definite */
} swing_sqp_hess;

typedef struct swing_sqp_opts {
    int hessian;               /* swing_sqp_hess, default EXACT */
    int max_iter;              /* default 200 */
    double tol;                /* step / KKT tolerance, default 1e-8 */
    double viol_tol;           /* max constraint violation (relative rows), default 1e-8 */
    double kkt_tol;            /* Lagrangian gradient, relative to 1 + |f|, default 1e-5 */
} swing_sqp_opts;

typedef struct swing_sqp_result {
    int status;                /* swing_sqp_status */
    int iters, qp_iters, f_evals;
    double f;                  /* objective at x (effort + soft penalty) */
    double effort;             /* effort part, J = 1/2 int |tau|^2 dt */
    double kkt;                /* inf-norm of the Lagrangian gradient */
    double viol;               /* max(0, max_i c_i(x)) */
} swing_sqp_result;

void swing_sqp_defaults(swing_sqp_opts *opts);
const char *swing_sqp_status_str(int status);

/* Workspace bytes for this problem (depends on nx and the constraint count). */
size_t swing_sqp_memsize(const swing_problem *pb);

/* Solve from x (in: start, clipped to the bounds; out: solution). work: memsize bytes. */
int swing_sqp_solve(const swing_problem *pb, double *x, const swing_sqp_opts *opts,
                    swing_sqp_result *res, void *work);

#endif
