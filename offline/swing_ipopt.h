/* swing_ipopt.h - the optional Ipopt backend (Debian coinor-libipopt-dev): the same problem
 * (swing_problem.h), the same exact first derivatives and the exact Lagrangian Hessian, in
 * sparse form (or a limited-memory Hessian on request). Built only when pkg-config finds ipopt
 * (Makefile defines SWING_HAVE_IPOPT). */
#ifndef SWING_IPOPT_H
#define SWING_IPOPT_H

#include "swing_problem.h"
#include "swing_sqp.h"

/* Same contract as swing_sqp_solve (outcome codes, result fields; kkt = Ipopt's dual
 * infeasibility), no workspace. */
int swing_ipopt_solve(const swing_problem *pb, double *x, const swing_sqp_opts *opts,
                      swing_sqp_result *res);

enum { SWING_IPOPT_EXACT = 0, SWING_IPOPT_LBFGS = 1 };

/* The same with a choice of Hessian: SWING_IPOPT_EXACT (what swing_ipopt_solve uses) or
 * SWING_IPOPT_LBFGS (Ipopt's limited-memory quasi-Newton). */
int swing_ipopt_solve_hess(const swing_problem *pb, double *x, const swing_sqp_opts *opts,
                           int hess, swing_sqp_result *res);

#endif
