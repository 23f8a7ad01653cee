/* swing_sqp.c - SQP for the trajectory problem (report section 2.6 names SQP; this one has exact
 * first derivatives, a Gauss-Newton Hessian and an elastic QP so a locally inconsistent
 * linearisation still gives a step that reduces the violation). */
#include <math.h>
#include <string.h>
#include "swing_sqp.h"
#include "swing_qp.h"
#include "swing_linalg.h"

/* Up to this many variables the indefinite Hessian is convexified by clipping eigenvalues (better
 * steps: n_ctrl = 8 finds more and better minima); above, by a shift tau I (Jacobi costs O(n^3)
 * per sweep and dominated the solve at n_ctrl = 20). */
#define EIG_CLIP_MAX_NX 24

void swing_sqp_defaults(swing_sqp_opts *opts)
{
    opts->max_iter = 200;
    opts->tol = 1e-8;
    opts->viol_tol = 1e-8;
    opts->hessian = SWING_SQP_HESS_EXACT;
    opts->kkt_tol = 1e-5;
}

const char *swing_sqp_status_str(int status)
{
    switch (status) {
    case SWING_SQP_CONVERGED: return "converged";
    case SWING_SQP_ITERLIMIT: return "iteration limit";
    case SWING_SQP_INFEASIBLE: return "infeasible";
    case SWING_SQP_NUMERIC: return "numerical failure";
    default: return "unknown";
    }
}

typedef struct sqp_mem {
    double *grad, *H, *c, *Jc, *xt, *ct, *Hq, *gq, *Gq, *hq, *dq, *lam;
    double *lamc, *g2, *gl0, *V, *ev;   /* Lagrangian-Hessian workspace */
    int *sel;                           /* QP row -> constraint index */
    void *qpw;
} sqp_mem;

static size_t layout(const swing_problem *pb, void *work, sqp_mem *mm)
{
    const size_t nx = (size_t)pb->nx, nc = (size_t)swing_problem_ncon(pb);
    const size_t nq = nx + 1, mq = nc + 2 * nx + 1;
    const size_t nd = nx + nx * nx + nc + nc * nx + nx + nc + nq * nq + nq + mq * nq + mq + nq + mq
                      + nc + nx + nx + nx * nx + nx;
    const size_t ni = (nc * sizeof(int) + sizeof(double) - 1) / sizeof(double);
    const size_t bytes = (nd + ni) * sizeof(double) + swing_qp_memsize((int)nq, (int)mq);
    if (work && mm) {
        double *p = (double *)work;
        mm->grad = p; p += nx;
        mm->H = p; p += nx * nx;
        mm->c = p; p += nc;
        mm->Jc = p; p += nc * nx;
        mm->xt = p; p += nx;
        mm->ct = p; p += nc;
        mm->Hq = p; p += nq * nq;
        mm->gq = p; p += nq;
        mm->Gq = p; p += mq * nq;
        mm->hq = p; p += mq;
        mm->dq = p; p += nq;
        mm->lam = p; p += mq;
        mm->lamc = p; p += nc;
        mm->g2 = p; p += nx;
        mm->gl0 = p; p += nx;
        mm->V = p; p += nx * nx;
        mm->ev = p; p += nx;
        /* int storage carved from the double-aligned buffer (no value is reinterpreted) */
        /* cppcheck-suppress invalidPointerCast */
        mm->sel = (int *)p;
        p += ni;
        mm->qpw = p;
    }
    return bytes;
}

size_t swing_sqp_memsize(const swing_problem *pb)
{
    return layout(pb, 0, 0);
}

static double max_viol(int n, const double *c)
{
    double v = 0.0;
    int i;
    for (i = 0; i < n; i++)
        if (c[i] > v)
            v = c[i];
    return v;
}

static double clip(double v, double lo, double hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

/* Exact Lagrangian Hessian of f + lam'c (swing_problem_hessian: second derivatives of the
 * inverse dynamics through the spline), eigenvalues clipped from below (modified Newton) so the
 * QP stays strictly convex. On exit mm->H holds the result (Gauss-Newton if the eigen-solver
 * fails). */
static void lagrangian_hessian(const swing_problem *pb, const double *x, sqp_mem *mm, int nc,
                               int *fev)
{
    const int nx = pb->nx;
    double lmax = 0.0, emax = 0.0, floor_;
    int i, j, k;
    for (i = 0; i < nc; i++)
        if (mm->lamc[i] > lmax)
            lmax = mm->lamc[i];
    swing_problem_hessian(pb, x, nc ? mm->lamc : 0, 1e-9 * lmax, mm->Hq);
    (*fev)++;
    for (j = 0; j < nx; j++)
        for (k = 0; k < j; k++) {
            const double v = 0.5 * (mm->Hq[j * nx + k] + mm->Hq[k * nx + j]);
            mm->Hq[j * nx + k] = mm->Hq[k * nx + j] = v;
        }
    {
        /* Positive definite as it is? Else, for large nx, convexify by a multiple of the identity
         * (Nocedal & Wright, Alg. 3.3): the smallest tau of a geometric search with H + tau I
         * positive definite and sane pivots. */
        double dmax = 0.0, tau = 0.0;
        int tries;
        for (j = 0; j < nx; j++)
            if (fabs(mm->Hq[j * nx + j]) > dmax)
                dmax = fabs(mm->Hq[j * nx + j]);
        if (dmax == 0.0)
            dmax = 1.0;
        for (tries = 0; tries < 60 && (tries == 0 || nx > EIG_CLIP_MAX_NX); tries++) {
            double pmin = HUGE_VAL;
            memcpy(mm->V, mm->Hq, sizeof(double) * (size_t)(nx * nx));
            for (j = 0; j < nx; j++)
                mm->V[j * nx + j] += tau;
            if (swing_chol_factor(mm->V, nx) == 0) {
                for (j = 0; j < nx; j++)
                    if (mm->V[j * nx + j] * mm->V[j * nx + j] < pmin)
                        pmin = mm->V[j * nx + j] * mm->V[j * nx + j];
                if (pmin >= 1e-6 * dmax)
                    break;
            }
            tau = tau == 0.0 ? 1e-4 * dmax : 2.0 * tau;
        }
        if (tries < 60 && (tau == 0.0 || nx > EIG_CLIP_MAX_NX)) {
            memcpy(mm->H, mm->Hq, sizeof(double) * (size_t)(nx * nx));
            for (j = 0; j < nx; j++)
                mm->H[j * nx + j] += tau;
            return;
        }
    }
    if (swing_sym_eig(mm->Hq, nx, mm->ev, mm->V) != 0) {
        swing_problem_objective(pb, x, 0, mm->H, 0); /* fall back to Gauss-Newton */
        return;
    }
    for (j = 0; j < nx; j++)
        if (fabs(mm->ev[j]) > emax)
            emax = fabs(mm->ev[j]);
    floor_ = 1e-6 * emax + 1e-12;
    for (j = 0; j < nx; j++)
        if (mm->ev[j] < floor_)
            mm->ev[j] = floor_;
    for (j = 0; j < nx; j++)
        for (k = 0; k <= j; k++) {
            double v = 0.0;
            for (i = 0; i < nx; i++)
                v += mm->V[j * nx + i] * mm->ev[i] * mm->V[k * nx + i];
            mm->H[j * nx + k] = mm->H[k * nx + j] = v;
        }
}

/* Assemble the QP in (d, t):  min 1/2 d'Hd + grad'd + nu t + 1e-8 t^2/2
 *   s.t. c_i + Jc_i d <= t (selected rows), lb - x <= d <= ub - x, |d_j| <= delta_j, t >= 0.
 * A row is left out when it cannot reach zero anywhere in the box: c_i + sum_j |Jc_ij| r_j < 0
 * with r_j the box half-width - leaving it out changes nothing, it only saves time.
 * Returns the number of QP rows; box half-widths in r[]. */
static int build_qp(const swing_problem *pb, const double *x, const double *lb, const double *ub,
                    double delta, double nu, int nc, sqp_mem *mm, int *nsel)
{
    const int nx = pb->nx, nq = nx + 1;
    double r[SWING_PROBLEM_MAX_NX], hmax = 0.0;
    int i, j, m = 0;
    for (j = 0; j < nx; j++) {
        const double sc = (pb->tf_free && j == nx - 1) ? x[j] : 1.0; /* t_f steps relative */
        const double a = ub[j] - x[j], b = x[j] - lb[j];
        r[j] = delta * sc;
        if (a > r[j] && b > r[j])
            continue;
        r[j] = a > b ? a : b;
        if (r[j] > delta * sc)
            r[j] = delta * sc;
    }
    for (j = 0; j < nx; j++)
        if (mm->H[j * nx + j] > hmax)
            hmax = mm->H[j * nx + j];
    for (j = 0; j < nx; j++) {
        for (i = 0; i < nx; i++)
            mm->Hq[j * nq + i] = mm->H[j * nx + i];
        mm->Hq[j * nq + nx] = 0.0;
        mm->Hq[nx * nq + j] = 0.0;
        mm->Hq[j * nq + j] += 1e-10 * (1.0 + hmax);
        mm->gq[j] = mm->grad[j];
    }
    mm->Hq[nx * nq + nx] = 1e-8;
    mm->gq[nx] = nc ? nu : 0.0; /* S-l-inf-QP: the QP's penalty is the merit's */
    *nsel = 0;
    for (i = 0; i < nc; i++) {
        double reach = mm->c[i];
        const double *Ji = mm->Jc + i * nx;
        for (j = 0; j < nx; j++)
            reach += fabs(Ji[j]) * r[j];
        if (reach < 0.0)
            continue;
        for (j = 0; j < nx; j++)
            mm->Gq[m * nq + j] = Ji[j];
        mm->Gq[m * nq + nx] = -1.0;
        mm->hq[m] = -mm->c[i];
        mm->sel[(*nsel)++] = i;
        m++;
    }
    for (j = 0; j < nx; j++) {
        const double dub = ub[j] - x[j], dlb = x[j] - lb[j];
        const double sc = (pb->tf_free && j == nx - 1) ? x[j] : 1.0;
        memset(mm->Gq + m * nq, 0, sizeof(double) * (size_t)(2 * nq));
        mm->Gq[m * nq + j] = 1.0;
        mm->hq[m] = dub < delta * sc ? dub : delta * sc;
        mm->Gq[(m + 1) * nq + j] = -1.0;
        mm->hq[m + 1] = dlb < delta * sc ? dlb : delta * sc;
        m += 2;
    }
    memset(mm->Gq + m * nq, 0, sizeof(double) * (size_t)nq);
    mm->Gq[m * nq + nx] = -1.0;
    mm->hq[m] = 0.0;
    return m + 1;
}

int swing_sqp_solve(const swing_problem *pb, double *x, const swing_sqp_opts *opts,
                    swing_sqp_result *res, void *work)
{
    const int nx = pb->nx, nc = swing_problem_ncon(pb), nq = nx + 1;
    double lb[SWING_PROBLEM_MAX_NX], ub[SWING_PROBLEM_MAX_NX], delta = 1.0;
    double nu = 100.0, f, phi, kkt = HUGE_VAL, best_viol = HUGE_VAL;
    sqp_mem mm;
    int it, i, j, ls, gn, status = SWING_SQP_ITERLIMIT, last_gain = 0;

    memset(res, 0, sizeof(*res));
    if (!work || !x || !opts) {
        res->status = SWING_SQP_NUMERIC;
        return SWING_SQP_NUMERIC;
    }
    gn = opts->hessian == SWING_SQP_HESS_GN; /* else H comes from lagrangian_hessian */
    layout(pb, work, &mm);
    for (i = 0; i < nc; i++)
        mm.lamc[i] = 0.0;
    swing_problem_bounds(pb, lb, ub);
    for (j = 0; j < nx; j++)
        x[j] = clip(x[j], lb[j], ub[j]);

    f = swing_problem_objective(pb, x, mm.grad, gn ? mm.H : 0, &res->effort);
    if (nc)
        swing_problem_constraints(pb, x, mm.c, mm.Jc);
    res->f_evals = 1;
    for (it = 0; it < opts->max_iter; it++) {
        double D, dn = 0.0, xn = 0.0, a, lin_viol, lsum = 0.0, viol;
        int qit, qs, accepted = 0, mq, nsel, row;
        if (!isfinite(f)) {
            status = SWING_SQP_NUMERIC;
            break;
        }
        viol = max_viol(nc, mm.c);
        /* an infeasible run that has stopped making progress will not recover: stop early */
        if (viol < 0.9 * best_viol) {
            best_viol = viol;
            last_gain = it;
        } else if (viol > opts->viol_tol && it - last_gain >= 15) {
            status = SWING_SQP_INFEASIBLE;
            break;
        }
        if (opts->hessian == SWING_SQP_HESS_EXACT)
            lagrangian_hessian(pb, x, &mm, nc, &res->f_evals);
        mq = build_qp(pb, x, lb, ub, delta, nu, nc, &mm, &nsel);
        qs = swing_qp_solve(nq, mq, mm.Hq, mm.gq, mm.Gq, mm.hq, mm.dq, mm.lam, mm.qpw, &qit);
        res->qp_iters += qit;
        if (qs == SWING_QP_NUMERIC) {
            status = SWING_SQP_NUMERIC;
            break;
        }
        for (i = 0; i < nc; i++)
            mm.lamc[i] = 0.0;
        for (row = 0; row < nsel; row++)
            mm.lamc[mm.sel[row]] = mm.lam[row];
        /* Lagrangian gradient at x with the QP's multipliers (trust-region rows excluded) */
        kkt = 0.0;
        for (j = 0; j < nx; j++) {
            double gl = mm.grad[j];
            const int rb = nsel + 2 * j;
            for (row = 0; row < nsel; row++)
                gl += mm.Jc[mm.sel[row] * nx + j] * mm.lam[row];
            if (mm.hq[rb] >= ub[j] - x[j])
                gl += mm.lam[rb];
            if (mm.hq[rb + 1] >= x[j] - lb[j])
                gl -= mm.lam[rb + 1];
            if (fabs(gl) > kkt)
                kkt = fabs(gl);
        }
        for (j = 0; j < nx; j++) {
            if (fabs(mm.dq[j]) > dn)
                dn = fabs(mm.dq[j]);
            if (fabs(x[j]) > xn)
                xn = fabs(x[j]);
        }
        if (viol <= opts->viol_tol
            && (kkt <= opts->kkt_tol * (1.0 + fabs(f)) || dn <= opts->tol * (1.0 + xn))) {
            status = SWING_SQP_CONVERGED;
            break;
        }
        if (nc && mm.dq[nx] > 1e-7 && mm.dq[nx] > 0.9 * viol && nu < 1e9) {
            /* the linearisation cannot be met inside the trust region: weigh feasibility more
             * (Fletcher's S-l1-QP rule) and re-solve the QP from the same point */
            nu *= 10.0;
            if (delta < 1e-3)
                delta = 1e-3;
            continue;
        }
        if (nc && mm.dq[nx] <= 1e-7) {
            /* consistent linearisation: the merit needs nu > sum of multipliers; let nu come
             * back down (by at most 10x per iteration) so feasibility does not freeze the steps */
            for (i = 0; i < nc; i++)
                lsum += mm.lamc[i];
            lsum = 2.0 * lsum > 10.0 ? 2.0 * lsum : 10.0;
            nu = lsum > nu ? lsum : (lsum > 0.1 * nu ? lsum : 0.1 * nu);
        }
        /* l-inf merit phi = f + nu max(0, max c) (it matches the single elastic slack) and its
         * directional derivative along the QP step */
        lin_viol = 0.0;
        for (row = 0; row < nsel; row++) {
            double v = mm.c[mm.sel[row]];
            for (j = 0; j < nx; j++)
                v += mm.Jc[mm.sel[row] * nx + j] * mm.dq[j];
            if (v > lin_viol)
                lin_viol = v;
        }
        D = -nu * (viol - lin_viol);
        for (j = 0; j < nx; j++)
            D += mm.grad[j] * mm.dq[j];
        phi = f + nu * viol;
        if (D >= 0.0) {
            status = SWING_SQP_NUMERIC; /* no descent left: classified below by KKT / viol */
            break;
        }
        for (ls = 0, a = 1.0; ls < 34; ls++, a *= 0.5) { /* a down to 2^-33 ~ 1e-10 */
            double ft, eff;
            for (j = 0; j < nx; j++)
                mm.xt[j] = clip(x[j] + a * mm.dq[j], lb[j], ub[j]);
            ft = swing_problem_objective(pb, mm.xt, 0, 0, &eff);
            res->f_evals++;
            if (nc)
                swing_problem_constraints(pb, mm.xt, mm.ct, 0);
            if (isfinite(ft) && ft + nu * max_viol(nc, mm.ct) <= phi + 1e-4 * a * D) {
                accepted = 1;
                break;
            }
            if (a == 1.0 && nc) {
                /* second-order correction (Nocedal & Wright 18.3) against the Maratos effect:
                 * re-solve the QP with c(x+d) - Jc d in place of c(x), try x + d_soc */
                double dsoc[SWING_PROBLEM_MAX_NX + 1], lam_keep;
                for (row = 0; row < nsel; row++) {
                    double v = mm.ct[mm.sel[row]];
                    for (j = 0; j < nx; j++)
                        v -= mm.Jc[mm.sel[row] * nx + j] * mm.dq[j];
                    mm.hq[row] = -v;
                }
                memcpy(dsoc, mm.dq, sizeof(double) * (size_t)nq);
                lam_keep = mm.lam[0];
                qs = swing_qp_solve(nq, mq, mm.Hq, mm.gq, mm.Gq, mm.hq, mm.dq, mm.lam, mm.qpw,
                                    &qit);
                res->qp_iters += qit;
                (void)lam_keep;
                if (qs != SWING_QP_NUMERIC) {
                    for (j = 0; j < nx; j++)
                        mm.xt[j] = clip(x[j] + mm.dq[j], lb[j], ub[j]);
                    ft = swing_problem_objective(pb, mm.xt, 0, 0, &eff);
                    swing_problem_constraints(pb, mm.xt, mm.ct, 0);
                    res->f_evals++;
                    if (isfinite(ft) && ft + nu * max_viol(nc, mm.ct) <= phi + 1e-4 * D) {
                        accepted = 1;
                        break;
                    }
                }
                memcpy(mm.dq, dsoc, sizeof(double) * (size_t)nq); /* back to the plain step */
            }
        }
        if (!accepted) {
            if (delta < 1e-12) {
                status = SWING_SQP_NUMERIC;
                break;
            }
            delta = 0.1 * dn < delta ? 0.1 * dn : 0.1 * delta;
            continue;
        }
        if (a == 1.0 && dn >= 0.5 * delta)
            delta *= 2.0;
        else if (a < 1.0)
            delta = a * dn > 1e-3 ? a * dn : 1e-3;
        memcpy(x, mm.xt, sizeof(double) * (size_t)nx);
        f = swing_problem_objective(pb, x, mm.grad, gn ? mm.H : 0, &res->effort);
        if (nc)
            swing_problem_constraints(pb, x, mm.c, mm.Jc);
        res->f_evals++;
    }
    res->iters = it;
    res->f = f;
    res->kkt = kkt;
    res->viol = max_viol(nc, mm.c);
    /* outcome: infeasible beats everything; a stalled run that meets KKT counts as converged */
    if (res->viol > opts->viol_tol)
        status = SWING_SQP_INFEASIBLE;
    else if (status != SWING_SQP_CONVERGED && isfinite(f) && kkt <= opts->kkt_tol * (1.0 + fabs(f)))
        status = SWING_SQP_CONVERGED;
    res->status = status;
    return status;
}
