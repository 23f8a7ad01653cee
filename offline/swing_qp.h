/* swing_qp.h - dense strictly convex QP, by a dual active-set method (Goldfarb-Idnani) and,
 * as a cross-check, a primal-dual interior-point method (Mehrotra predictor-corrector):
 *   min 1/2 x'Hx + g'x  s.t.  G x <= h,
 * H n x n symmetric positive definite, G m x n row-major. Caller-owned workspace. */
#ifndef SWING_QP_H
#define SWING_QP_H

#include <stddef.h>

typedef enum swing_qp_status {
    SWING_QP_SOLVED = 0,
    SWING_QP_MAXITER = 1,
    SWING_QP_INFEASIBLE = 2,
    SWING_QP_NUMERIC = -1
} swing_qp_status;

/* Bytes of workspace for n variables and m inequality rows. */
size_t swing_qp_memsize(int n, int m);

/* Solve by the Goldfarb-Idnani dual active-set method (H must be positive definite).
 * x[n] out, lam[m] out (multipliers, >= 0). work: swing_qp_memsize bytes, aligned
 * for double. iters (may be NULL) receives the iteration count. */
int swing_qp_solve(int n, int m, const double *H, const double *g, const double *G,
                   const double *h, double *x, double *lam, void *work, int *iters);

/* The same problem by the primal-dual interior-point method (kept as an independent check). */
int swing_qp_solve_ipm(int n, int m, const double *H, const double *g, const double *G,
                       const double *h, double *x, double *lam, void *work, int *iters);

#endif
