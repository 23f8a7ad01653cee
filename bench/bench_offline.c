/* bench_offline.c - the optimiser bench matrix (make bench-offline): shoulder and throw x
 * {unconstrained, |tau| bounded, |tau| + hull |qd| bounded} x n_ctrl 6..12 (+ shoulder n = 20),
 * both backends side by side in one run (same starts, alternated, same machine load), the issue's
 * reference values, the speed targets and the nesting check. Markdown to stdout and to -o FILE. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "swing_opt.h"
#include "swing_sqp.h"
#include "swing_status.h"
#include "swing_task.h"
#ifdef SWING_HAVE_IPOPT
#include "swing_ipopt.h"
#endif

#define N_MIN 6
#define N_MAX 12
#define N_EXTRA 20         /* the third reference: shoulder, 20 points, |tau| <= 2 */
#define MAX_PAIRS 256
#define NEST_REL_TOL 1e-9  /* J(n) <= J(k) (1 + this): the nested optimum refits exactly */
#define QUALITY_TARGET 1.001

enum { LIM_FREE = 0, LIM_TAU = 1, LIM_TAU_HULL = 2, NLIM = 3 };
enum { BK_BUILTIN = 0, BK_IPOPT = 1, BK_LBFGS = 2, NBK = 3 };
static const char *task_names[2] = {"shoulder", "throw"};
static const double task_tau_max[2] = {2.0, 3.5};
static const char *bk_names[NBK] = {"builtin", "ipopt", "ipopt-lbfgs"};

/* One backend's figures for one cell. */
typedef struct bk_fig {
    int have_ms;             /* default multi-start run */
    int status;
    double J, J_free, tf_s, tf_free_s;
    int tf_at_bound, within_1pct, n_conv, starts;
    double tau_margin, qd_margin, tau_peak;
    double ms_time_s, ms_start_median_s;
    int have_pairs, pairs_conv;
    double pair_median_s, pair_total_s, pair_bestJ;
} bk_fig;

typedef struct cell {
    int task, lim, n;
    bk_fig bk[NBK];
    double ref_J, ref_tf;    /* issue 3 reference (0 = none) */
    double best_known;
    double bc_rate_excess;   /* > 0: a boundary joint rate exceeds the velocity bound by this */
} cell;

typedef struct bench_opts {
    int starts, pairs, target_pairs, threads;
    int ipopt_ms;            /* 0 none, 1 n = 8 cells (default), 2 all */
    int quick;               /* n = 8 only */
    const char *out;
} bench_opts;

static FILE *md;             /* the markdown copy */

static void out(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vprintf(fmt, ap);
    va_end(ap);
    if (md) {
        va_start(ap, fmt);
        vfprintf(md, fmt, ap);
        va_end(ap);
    }
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    if (n <= 0)
        return (double)NAN;
    qsort(v, (size_t)n, sizeof(double), cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* The task of a cell: the shipped task file with the cell's limits, t_f in [0.1, 30] s and the
 * torque bound imposed at 10 points per segment (the reference setting). */
static int make_task(int tk, int lim, int n, swing_task *t)
{
    char path[64];
    swing_task_error err;
    snprintf(path, sizeof(path), "tasks/%s.task", task_names[tk]);
    if (swing_task_load(path, t, &err) != SWING_STATUS_OK) {
        fprintf(stderr, "bench_offline: %s:%d: %s (run from the repository root)\n", err.file,
                err.line, err.msg);
        return -1;
    }
    t->n_ctrl = n;
    t->tf_min_s = 0.1;
    t->tf_max_s = 30.0;
    t->tau_points = 10;
    t->tau_mode = lim == LIM_FREE ? SWING_TAU_NONE : SWING_TAU_HARD;
    t->tau_max_Nm[0] = t->tau_max_Nm[1] = task_tau_max[tk];
    t->vel_mode = lim == LIM_TAU_HULL ? SWING_VEL_HULL : SWING_VEL_NONE;
    t->qd_max_rad_s[0] = t->qd_max_rad_s[1] = 5.0;
    return 0;
}

static void run_ms(const swing_task *t, int solver, const bench_opts *bo, bk_fig *f)
{
    swing_opt_opts o;
    swing_opt_result r;
    void *work;
    swing_opt_defaults(t, &o);
    o.starts = bo->starts;
    o.threads = bo->threads;
    o.solver = solver;
    work = malloc(swing_opt_memsize(t, &o));
    if (!work || swing_opt_solve(t, &o, work, &r) != SWING_STATUS_OK) {
        free(work);
        f->have_ms = -1;
        return;
    }
    free(work);
    f->have_ms = 1;
    f->status = r.status;
    f->J = r.J;
    f->J_free = r.stats.J_best;
    f->tf_s = r.tf_s;
    f->tf_free_s = r.tf_free_s;
    f->tf_at_bound = r.tf_at_bound;
    f->within_1pct = r.stats.n_within_1pct;
    f->n_conv = r.stats.n_converged;
    f->starts = r.stats.starts;
    f->tau_margin = r.verify.tau_margin_Nm;
    f->qd_margin = r.verify.qd_margin_rad_s;
    f->tau_peak = fmax(r.verify.tau_peak_Nm[0], r.verify.tau_peak_Nm[1]);
    f->ms_time_s = r.time_s;
    f->ms_start_median_s = r.stats.t_start_median_s;
}

static swing_problem pb_pairs; /* large: static */

/* Single starts 0..npairs-1 of the multi-start, each solved by every backend present, in
 * alternating order so both see the same machine load. */
static void run_pairs(const swing_task *t, int npairs, cell *c)
{
    static double ts[NBK][MAX_PAIRS];
    double x0[SWING_PROBLEM_MAX_NX], x[SWING_PROBLEM_MAX_NX];
    swing_sqp_opts so;
    swing_sqp_result r;
    void *w;
    int k, b, nb = swing_opt_have_ipopt() ? NBK : 1;
    if (npairs > MAX_PAIRS)
        npairs = MAX_PAIRS;
    if (swing_problem_init(&pb_pairs, t, 0) != SWING_STATUS_OK)
        return;
    w = malloc(swing_sqp_memsize(&pb_pairs));
    if (!w)
        return;
    swing_sqp_defaults(&so);
    for (b = 0; b < nb; b++) {
        c->bk[b].have_pairs = 1;
        c->bk[b].pairs_conv = 0;
        c->bk[b].pair_total_s = 0.0;
        c->bk[b].pair_bestJ = HUGE_VAL;
    }
    for (k = 0; k < npairs; k++) {
        swing_opt_start_point(&pb_pairs, t, t->seed, k, x0);
        for (b = 0; b < nb; b++) {
            const int bb = (b + k) % nb; /* rotate the order: each backend sees the same load */
            double t0;
            memcpy(x, x0, sizeof(x));
            t0 = now_s();
#ifdef SWING_HAVE_IPOPT
            if (bb == BK_IPOPT)
                swing_ipopt_solve_hess(&pb_pairs, x, &so, SWING_IPOPT_EXACT, &r);
            else if (bb == BK_LBFGS)
                swing_ipopt_solve_hess(&pb_pairs, x, &so, SWING_IPOPT_LBFGS, &r);
            else
#endif
                swing_sqp_solve(&pb_pairs, x, &so, &r, w);
            ts[bb][k] = now_s() - t0;
            c->bk[bb].pair_total_s += ts[bb][k];
            if (r.status == SWING_SQP_CONVERGED) {
                c->bk[bb].pairs_conv++;
                if (r.effort < c->bk[bb].pair_bestJ)
                    c->bk[bb].pair_bestJ = r.effort;
            }
        }
    }
    for (b = 0; b < nb; b++)
        c->bk[b].pair_median_s = median(ts[b], npairs);
    free(w);
}

static void set_reference(cell *c)
{
    c->ref_J = c->ref_tf = 0.0;
    if (c->task != 0)
        return;
    if (c->n == 8 && c->lim == LIM_FREE) {
        c->ref_J = 1.046;
        c->ref_tf = 2.87;
    } else if (c->n == 8 && c->lim == LIM_TAU_HULL) {
        c->ref_J = 1.612;
        c->ref_tf = 2.62;
    } else if (c->n == N_EXTRA && c->lim == LIM_TAU) {
        c->ref_J = 0.312;
        c->ref_tf = 3.08;
    }
}

static int usage(void)
{
    printf("usage: bench_offline [-o FILE] [--starts N] [--pairs M] [--target-pairs M]\n"
           "                     [--threads T] [--ipopt-ms none|n8|all] [--quick]\n"
           "  --starts N        default multi-start size (64)\n"
           "  --pairs M         single starts per cell solved by both backends (8)\n"
           "  --target-pairs M  the same for the speed-target cell shoulder |tau|<=2 n=8 (32)\n"
           "  --ipopt-ms W      Ipopt default multi-start: none, n8 cells only (default), all\n"
           "                    (Ipopt's multi-start takes 10-200 s per cell)\n"
           "  --quick           n = 8 rows only\n");
    return 1;
}

static int cell_ok(const bk_fig *f)
{
    return f->have_ms == 1 && f->status == SWING_SQP_CONVERGED;
}

static const char *lim_name(int tk, int lim)
{
    static char buf[3][48];
    if (lim == LIM_FREE)
        return "unconstrained";
    snprintf(buf[lim], sizeof(buf[lim]), lim == LIM_TAU ? "\\|tau\\|<=%g" :
             "\\|tau\\|<=%g, hull \\|qd\\|<=5", task_tau_max[tk]);
    return buf[lim];
}

/* Margins near zero (an active bound) in exponent form, so a small violation shows its size. */
static void fmt_margin(char *s, size_t cap, double m)
{
    if (isinf(m))
        snprintf(s, cap, "-");
    else if (fabs(m) < 1e-3)
        snprintf(s, cap, "%+.1e", m);
    else
        snprintf(s, cap, "%+.3f", m);
}

int main(int argc, char **argv)
{
    static cell cells[2 * NLIM * (N_MAX - N_MIN + 2)];
    bench_opts bo;
    int nc = 0, i, j, b, tk, lim, n, nest_viol = 0, nest_checked = 0;
    const int nb = swing_opt_have_ipopt() ? NBK : 1;
    double t_begin = now_s(), bJ[2], btf[2];
    memset(&bo, 0, sizeof(bo));
    bo.starts = 96; /* the task default */
    bo.pairs = 8;
    bo.target_pairs = 32;
    bo.threads = 2;
    bo.ipopt_ms = 1;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : 0;
        if (!strcmp(a, "-o") && v) {
            bo.out = v;
            i++;
        } else if (!strcmp(a, "--starts") && v) {
            bo.starts = atoi(v);
            i++;
        } else if (!strcmp(a, "--pairs") && v) {
            bo.pairs = atoi(v);
            i++;
        } else if (!strcmp(a, "--target-pairs") && v) {
            bo.target_pairs = atoi(v);
            i++;
        } else if (!strcmp(a, "--threads") && v) {
            bo.threads = atoi(v);
            i++;
        } else if (!strcmp(a, "--ipopt-ms") && v) {
            bo.ipopt_ms = !strcmp(v, "none") ? 0 : (!strcmp(v, "all") ? 2 : 1);
            i++;
        } else if (!strcmp(a, "--quick"))
            bo.quick = 1;
        else
            return usage();
    }
    if (bo.starts < 1 || bo.pairs < 1 || bo.target_pairs < 1 || bo.threads < 1)
        return usage();
    if (bo.out && !(md = fopen(bo.out, "w"))) {
        fprintf(stderr, "bench_offline: cannot write %s\n", bo.out);
        return 3;
    }

    /* ---- measure ---- */
    for (tk = 0; tk < 2; tk++)
        for (lim = 0; lim < NLIM; lim++)
            for (n = N_MIN; n <= N_MAX + 1; n++) {
                swing_task t;
                cell *c;
                const int nn = n == N_MAX + 1 ? N_EXTRA : n;
                const int target = tk == 0 && lim == LIM_TAU && nn == 8;
                if (nn == N_EXTRA && !(tk == 0 && lim == LIM_TAU))
                    continue;
                if (bo.quick && nn != 8)
                    continue;
                c = &cells[nc];
                memset(c, 0, sizeof(*c));
                c->task = tk;
                c->lim = lim;
                c->n = nn;
                set_reference(c);
                if (make_task(tk, lim, nn, &t) != 0)
                    return 2;
                if (t.vel_mode != SWING_VEL_NONE)
                    for (j = 0; j < 2; j++) {
                        const double e = fmax(fabs(t.q0[2 + j]), fabs(t.qf[2 + j]))
                                         - t.qd_max_rad_s[j];
                        if (e > c->bc_rate_excess)
                            c->bc_rate_excess = e;
                    }
                fprintf(stderr, "bench: %s %s n=%d ...\n", task_names[tk], lim_name(tk, lim), nn);
                run_pairs(&t, target ? bo.target_pairs : (nn == N_EXTRA ? 2 : bo.pairs), c);
                run_ms(&t, SWING_OPT_BUILTIN, &bo, &c->bk[BK_BUILTIN]);
                if (nb > 1 && (bo.ipopt_ms == 2 || (bo.ipopt_ms == 1 && nn == 8)))
                    run_ms(&t, SWING_OPT_IPOPT, &bo, &c->bk[BK_IPOPT]);
                nc++;
            }

    /* best known per cell: references, every figure of this run, and the nested cells */
    for (i = 0; i < nc; i++) {
        cell *c = &cells[i];
        double best = c->ref_J > 0.0 ? c->ref_J : HUGE_VAL;
        for (b = 0; b < nb; b++) {
            if (cell_ok(&c->bk[b]) && c->bk[b].J_free < best)
                best = c->bk[b].J_free;
            if (c->bk[b].have_pairs && c->bk[b].pair_bestJ < best)
                best = c->bk[b].pair_bestJ;
        }
        c->best_known = best;
    }
    for (i = 0; i < nc; i++)
        for (j = 0; j < nc; j++) {
            cell *c = &cells[i], *k = &cells[j];
            if (c->task == k->task && c->lim == k->lim && k->n < c->n
                && (c->n - 3) % (k->n - 3) == 0 && k->best_known < c->best_known)
                c->best_known = k->best_known;
        }

    /* ---- report ---- */
    out("## Offline optimiser bench (`make bench-offline`)\n\n");
    out("Measured in one run: per cell, starts 0..M-1 of the multi-start solved by each backend "
        "alternately (\"1 start\": median wall time, single thread), then the default multi-start "
        "(%d starts, continuation on, %d threads). t_f in [0.1, 30] s, torque bound at 10 points "
        "per segment, margins from the driver's verification (every 1 kHz tick + %d points per "
        "segment). J = effort [N^2 m^2 s]: \"J grid\" = best free-t_f optimum of the multi-start "
        "on the 10-points-per-segment formulation (the issue's references are on it), "
        "\"J header\" = the delivered trajectory after t_f snapping and any grid refinement "
        "the dense verification needed. J/best = J grid against the best known (issue "
        "reference, any figure of this run, nested smaller splines). Backends: %s.\n\n",
        bo.starts, bo.threads, SWING_OPT_VERIFY_PER_SEG, nb > 1 ? "builtin, ipopt (exact "
        "Hessian, sparse Jacobian and Hessian), ipopt-lbfgs (Ipopt's limited-memory Hessian, "
        "single starts only)" : "builtin");
    out("| task | limits | n | backend | J grid | J/best | J header | t_f [s] | t_f bound "
        "| tau margin [N m] | qd margin [rad/s] | 1 start [ms] | multi-start [s] "
        "| conv / within 1%% | reference |\n");
    out("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (i = 0; i < nc; i++) {
        cell *c = &cells[i];
        for (b = 0; b < nb; b++) {
            bk_fig *f = &c->bk[b];
            char J[32] = "-", Jh[32] = "-", rel[32] = "-", tf[32] = "-", bnd[32] = "-", tm[32] = "-";
            char qm[32] = "-", one[48] = "-", ms[32] = "-", cw[32] = "-", ref[80] = "";
            if (f->have_pairs) {
                if (b != BK_BUILTIN && c->bk[0].pair_median_s > 0.0)
                    snprintf(one, sizeof(one), "%.2f (%.0fx)", 1e3 * f->pair_median_s,
                             f->pair_median_s / c->bk[0].pair_median_s);
                else
                    snprintf(one, sizeof(one), "%.2f", 1e3 * f->pair_median_s);
            }
            if (f->have_ms == 1) {
                if (f->status == SWING_SQP_CONVERGED) {
                    snprintf(J, sizeof(J), "%.5f", f->J_free);
                    snprintf(Jh, sizeof(Jh), "%.5f", f->J);
                    snprintf(rel, sizeof(rel), "%.4f%s", f->J_free / c->best_known,
                             f->J_free > QUALITY_TARGET * c->best_known ? " **!**" : "");
                } else
                    snprintf(J, sizeof(J), "%s", swing_sqp_status_str(f->status));
                snprintf(tf, sizeof(tf), "%.3f", f->tf_s);
                snprintf(bnd, sizeof(bnd), "%s", f->tf_at_bound < 0 ? "tf_min" :
                         (f->tf_at_bound > 0 ? "tf_max" : "no"));
                fmt_margin(tm, sizeof(tm), f->tau_margin);
                if (isinf(f->tau_margin))
                    snprintf(tm, sizeof(tm), "(peak %.3f)", f->tau_peak);
                fmt_margin(qm, sizeof(qm), f->qd_margin);
                snprintf(ms, sizeof(ms), "%.3f", f->ms_time_s);
                snprintf(cw, sizeof(cw), "%d / %d", f->n_conv, f->within_1pct);
            } else if (f->have_ms < 0)
                snprintf(J, sizeof(J), "error");
            else if (f->have_pairs && f->pairs_conv > 0)
                snprintf(J, sizeof(J), "(%.5f)", f->pair_bestJ);
            if (b == 0 && c->ref_J > 0.0)
                snprintf(ref, sizeof(ref), "%.3f at %.2f s", c->ref_J, c->ref_tf);
            if (b == 0 && c->bc_rate_excess > 0.0)
                snprintf(ref, sizeof(ref), "infeasible: boundary rate exceeds bound by %.3g",
                         c->bc_rate_excess);
            out("| %s | %s | %d | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n",
                task_names[c->task], lim_name(c->task, c->lim), c->n, bk_names[b], J, rel, Jh,
                tf, bnd, tm, qm, one, ms, cw, ref);
        }
    }
    out("\nJ in parentheses: best of the single starts only (no multi-start run for that "
        "backend; `--ipopt-ms all` runs it everywhere). \"1 start\" for ipopt: median and its "
        "ratio to the builtin median on the same starts. **!** marks J > %.3f x best known.\n\n",
        QUALITY_TARGET);

    for (tk = 0; tk < 2; tk++) {
        swing_task t;
        if (make_task(tk, LIM_FREE, 8, &t) != 0)
            return 2;
        swing_opt_baseline(&t, &bJ[tk], &btf[tk]);
    }
    out("Best cubic polynomial (report Fig. 3.3): shoulder J = %.4f at t_f = %.4f s "
        "(issue: 11.47 at 1.105 s); throw J = %.4f at t_f = %.4f s.\n\n",
        bJ[0], btf[0], bJ[1], btf[1]);

    /* nesting: J(n) <= J(k) when (n - 3) is a multiple of (k - 3), on the free-t_f optima */
    out("### Nesting check (J(n) <= J(k) when (n-3) is a multiple of (k-3), free-t_f optima)\n\n");
    for (b = 0; b < nb; b++)
        for (i = 0; i < nc; i++)
            for (j = 0; j < nc; j++) {
                cell *c = &cells[i], *k = &cells[j];
                if (c->task != k->task || c->lim != k->lim || k->n >= c->n
                    || (c->n - 3) % (k->n - 3) != 0)
                    continue;
                if (!cell_ok(&c->bk[b]) || !cell_ok(&k->bk[b]))
                    continue;
                nest_checked++;
                if (c->bk[b].J_free > k->bk[b].J_free * (1.0 + NEST_REL_TOL)) {
                    nest_viol++;
                    out("- VIOLATION %s: %s %s J(%d) = %.9f > J(%d) = %.9f\n", bk_names[b],
                        task_names[c->task], lim_name(c->task, c->lim), c->n, c->bk[b].J_free,
                        k->n, k->bk[b].J_free);
                }
            }
    out("%d pairs checked, %d violations.\n\n", nest_checked, nest_viol);

    /* speed and quality targets */
    out("### Targets (issue 3)\n\n");
    for (i = 0; i < nc; i++) {
        cell *c = &cells[i];
        if (c->task == 0 && c->lim == LIM_TAU && c->n == 8) {
            out("- one start, shoulder \\|tau\\|<=2, n=8: builtin median %.2f ms over %d starts "
                "(target <= 5 ms): %s\n", 1e3 * c->bk[0].pair_median_s, bo.target_pairs,
                1e3 * c->bk[0].pair_median_s <= 5.0 ? "met" : "NOT met");
            if (cell_ok(&c->bk[0]) || c->bk[0].have_ms == 1)
                out("- default multi-start (%d starts, continuation), same cell: builtin %.3f s "
                    "(target <= 0.5 s): %s\n", c->bk[0].starts, c->bk[0].ms_time_s,
                    c->bk[0].ms_time_s <= 0.5 ? "met" : "NOT met");
            if (nb > 1) {
                out("- builtin vs Ipopt (exact Hessian) on the same %d starts: median %.2f ms vs %.2f ms = %.1fx, "
                    "total %.3f s vs %.3f s = %.1fx (target >= 20x, exact-Hessian Ipopt): %s\n", bo.target_pairs,
                    1e3 * c->bk[0].pair_median_s, 1e3 * c->bk[1].pair_median_s,
                    c->bk[1].pair_median_s / c->bk[0].pair_median_s, c->bk[0].pair_total_s,
                    c->bk[1].pair_total_s, c->bk[1].pair_total_s / c->bk[0].pair_total_s,
                    c->bk[1].pair_median_s >= 20.0 * c->bk[0].pair_median_s ? "met" : "NOT met");
                out("- builtin vs Ipopt with L-BFGS (the previous backend) on the same %d starts: "
                    "median %.2f ms vs %.2f ms = %.1fx, total %.1fx\n", bo.target_pairs,
                    1e3 * c->bk[0].pair_median_s, 1e3 * c->bk[2].pair_median_s,
                    c->bk[2].pair_median_s / c->bk[0].pair_median_s,
                    c->bk[2].pair_total_s / c->bk[0].pair_total_s);
                if (c->bk[1].have_ms == 1)
                    out("- default multi-start, same cell: Ipopt %.3f s = %.1fx the builtin\n",
                        c->bk[1].ms_time_s, c->bk[1].ms_time_s / c->bk[0].ms_time_s);
            }
        }
    }
    {
        int rows = 0, met = 0;
        for (i = 0; i < nc; i++)
            if (cell_ok(&cells[i].bk[0])) {
                rows++;
                met += cells[i].bk[0].J_free <= QUALITY_TARGET * cells[i].best_known;
            }
        out("- quality, builtin default multi-start J grid <= %.3f x best known: %d of %d "
            "converged rows\n", QUALITY_TARGET, met, rows);
    }
    out("- nesting: %d violations in %d pairs\n", nest_viol, nest_checked);
    out("\nBench wall time %.1f s.\n", now_s() - t_begin);
    if (md)
        fclose(md);
    return 0;
}
