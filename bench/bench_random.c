/* bench_random.c - the randomised task benchmark of issue 11 (make bench-random): seeded random
 * models, boundary states and binding limits (bench/random_cells.h), the default multi-start on
 * every cell against a deep reference stored in bench/random_ref.txt.
 *
 *   bench_random [--ref FILE] [--update] [-o MD] [--starts N] [--threads T] [--only I,J,..]
 *       runs the default on every cell of FILE, prints the distribution of J_default / J_ref;
 *       any lower feasible J found replaces the reference in build/random_ref.txt (--update:
 *       in FILE itself).
 *   bench_random --make-ref FILE [--seed S] [--cells N] [--deep K] [--threads T]
 *       computes the cells' bounds and deep references: K x the default starts (16), all the
 *       default's seeding strategies, then Ipopt (when built in) re-solving from the best point;
 *       the lower of the two backends is kept. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "random_cells.h"
#include "swing_opt.h"
#include "swing_sqp.h"
#include "swing_status.h"
#ifdef SWING_HAVE_IPOPT
#include "swing_ipopt.h"
#endif

#define Q_TIGHT 1.001   /* issue 11 targets: >= 95 % of cells within this ... */
#define Q_LOOSE 1.01    /* ... and all within this */
#define IMPROVE_REL 1e-9
#define RAISE_TRIES 3   /* make-ref: raises of a bound nothing met */ /* a run's J replaces the reference when lower by more than this */

static FILE *md;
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

static double cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

typedef struct run_out {
    int ok;          /* some start converged: x, J hold the best free-t_f point */
    int delivered;   /* the final (snapped, verified) solve converged */
    int status;
    double J, time_s, cpu_s, x[SWING_PROBLEM_MAX_NX];
    int nx, starts;
} run_out;

static int run_default(const swing_task *t, int starts, int threads, int snap, run_out *ro)
{
    swing_opt_opts o;
    static swing_opt_result r;
    void *work;
    double c0 = cpu_s();
    swing_opt_defaults(t, &o);
    if (starts > 0)
        o.starts = starts;
    o.threads = threads;
    o.snap_tf = snap;
    memset(ro, 0, sizeof(*ro));
    work = malloc(swing_opt_memsize(t, &o));
    if (!work || swing_opt_solve(t, &o, work, &r) != SWING_STATUS_OK) {
        free(work);
        return -1;
    }
    free(work);
    ro->cpu_s = cpu_s() - c0;
    if (getenv("BENCH_RANDOM_VERBOSE"))
        fprintf(stderr, "  status %s, %d of %d converged, J_free %.9g, refound %d, random starts "
                "%d, kicks %d, regularised %d, refine rounds %d, %.3f s\n",
                swing_sqp_status_str(r.status), r.stats.n_converged, r.stats.starts, r.J_free,
                r.stats.refound, r.stats.random_starts, r.stats.n_kicks, r.stats.n_regularised,
                r.refine_rounds, r.time_s);
    ro->status = r.status;
    /* x_free is the best converged start (offer() re-checks its feasibility); the delivered
     * result (status) must have converged too, or the user was told "infeasible" */
    ro->ok = r.stats.n_converged > 0;
    ro->delivered = r.status == SWING_SQP_CONVERGED;
    ro->J = r.J_free;
    ro->time_s = r.time_s;
    ro->cpu_s = cpu_s() - c0;
    ro->nx = r.nx_free;
    ro->starts = r.stats.starts + r.stats.n_kicks + r.stats.n_regularised;
    memcpy(ro->x, r.x_free, sizeof(ro->x));
    return 0;
}

/* Take x as the cell's reference if it is feasible and lower. */
static int offer(unsigned long seed, rc_cell *c, const double *x, int nx, const char *how)
{
    double J, v;
    rc_cell tmp = *c;
    tmp.nx = nx;
    if (!rc_eval(seed, &tmp, x, &J, &v) || !(v <= 1e-7) || !isfinite(J))
        return 0;
    if (c->have_ref && !(J < c->J_ref * (1.0 - IMPROVE_REL)))
        return 0;
    c->have_ref = 1;
    c->J_ref = J;
    c->nx = nx;
    memcpy(c->x_ref, x, sizeof(double) * (size_t)nx);
    snprintf(c->how, sizeof(c->how), "%s", how);
    return 1;
}

#ifdef SWING_HAVE_IPOPT
static swing_problem pb_ip;
/* Ipopt from x on the cell's problem; offers the result. */
static void ipopt_polish(unsigned long seed, rc_cell *c, const double *x0)
{
    swing_task t;
    swing_sqp_opts so;
    swing_sqp_result r;
    double x[SWING_PROBLEM_MAX_NX];
    rc_task(seed, c, &t);
    if (swing_problem_init(&pb_ip, &t, c->n) != SWING_STATUS_OK)
        return;
    swing_sqp_defaults(&so);
    memcpy(x, x0, sizeof(x));
    swing_ipopt_solve(&pb_ip, x, &so, &r);
    if (r.status == SWING_SQP_CONVERGED)
        offer(seed, c, x, pb_ip.nx, "ipopt-polish");
}
#endif

/* The reference's worst torque margin at every runtime tick and SWING_OPT_VERIFY_PER_SEG points
 * per segment [N m]: the reference is feasible on the 10-point torque grid, the delivered motion
 * must be at every tick (negative: over the bound between grid points). */
static swing_problem pb_tick;
static double ref_tick_margin(unsigned long seed, const rc_cell *c)
{
    swing_task t;
    swing_verify v;
    rc_task(seed, c, &t);
    if (swing_problem_init(&pb_tick, &t, c->n) != SWING_STATUS_OK || pb_tick.nx != c->nx)
        return 0.0;
    swing_problem_verify(&pb_tick, c->x_ref, t.tick_hz, SWING_OPT_VERIFY_PER_SEG, &v);
    return v.tau_margin_Nm;
}

static swing_problem pb_pk;

static int make_ref(const char *path, unsigned long seed, int ncells, int deep, int threads,
                    int from, int to, int argc, char **argv)
{
    static rc_set set;
    int i, a;
    size_t len = 0;
    double t0 = now_s();
    rc_init_cells(&set, seed, ncells);
    len += (size_t)snprintf(set.command, sizeof(set.command), "./build/bench/bench_random");
    for (a = 1; a < argc && len < sizeof(set.command); a++)
        len += (size_t)snprintf(set.command + len, sizeof(set.command) - len, " %s", argv[a]);
    for (i = from; i < set.ncells && i < to; i++) {
        rc_cell *c = &set.c[i];
        swing_task t;
        run_out ro;
        double tpk[2], hpk[2];
        int j;
        snprintf(c->how, sizeof(c->how), "no-feasible"); /* computed; replaced when found */
        if (c->lim == RC_TAU) {
            const rc_cell *u = &set.c[i - 1];
            if (!u->have_ref) {
                fprintf(stderr, "%s: no unconstrained reference, cell skipped\n", c->name);
                continue;
            }
            rc_task(seed, u, &t);
            swing_problem_init(&pb_pk, &t, u->n);
            rc_peaks(&pb_pk, u->x_ref, tpk, hpk);
            for (j = 0; j < 2; j++)
                c->tau_max[j] = c->frac * tpk[j];
        } else if (c->lim == RC_TAU_HULL) {
            const rc_cell *u = set.c[i - 1].have_ref ? &set.c[i - 1] : &set.c[i - 2];
            if (!u->have_ref) {
                fprintf(stderr, "%s: no looser reference, cell skipped\n", c->name);
                continue;
            }
            rc_task(seed, u, &t);
            swing_problem_init(&pb_pk, &t, u->n);
            rc_peaks(&pb_pk, u->x_ref, tpk, hpk);
            for (j = 0; j < 2; j++) {
                const double bcr = fmax(fabs(t.q0[2 + j]), fabs(t.qf[2 + j]));
                c->tau_max[j] = set.c[i - 1].tau_max[j];
                c->qd_max[j] = fmax(c->frac * hpk[j], 1.05 * bcr);
            }
        }
        /* a drawn bound the search cannot meet (the cell is then infeasible for everyone) is
         * raised toward the looser optimum's peak: f -> f + (1 - f) / 2, at most RAISE_TRIES
         * times, each try with 2x the default starts; the final bound gets the deep search */
        for (j = 0; c->lim != RC_FREE && j < RAISE_TRIES; j++) {
            double f1;
            int q;
            rc_task(seed, c, &t);
            if (run_default(&t, 2 * t.starts, threads, 0, &ro) == 0 && ro.ok)
                break;
            f1 = c->frac + (1.0 - c->frac) / 2.0;
            for (q = 0; q < 2; q++) {
                if (c->lim == RC_TAU)
                    c->tau_max[q] *= f1 / c->frac;
                else {
                    const double bcr = fmax(fabs(t.q0[2 + q]), fabs(t.qf[2 + q]));
                    c->qd_max[q] = fmax(c->qd_max[q] * f1 / c->frac, 1.05 * bcr);
                }
            }
            fprintf(stderr, "make-ref: %s: nothing feasible at fraction %.3f, raised to %.3f\n",
                    c->name, c->frac, f1);
            c->frac = f1;
        }
        rc_task(seed, c, &t);
        memset(&ro, 0, sizeof(ro));
        if (run_default(&t, deep * t.starts, threads, 0, &ro) == 0 && ro.ok)
            offer(seed, c, ro.x, ro.nx, "deep-builtin");
#ifdef SWING_HAVE_IPOPT
        if (ro.nx > 0)
            ipopt_polish(seed, c, ro.x);
#endif
        fprintf(stderr, "make-ref: %s  J %s%.6g (%s)  %.1f s\n", c->name, c->have_ref ? "" : "none ",
                c->have_ref ? c->J_ref : 0.0, c->how, ro.time_s);
        if (rc_write(&set, path) != 0) { /* after each cell: a long run can be stopped */
            fprintf(stderr, "bench_random: cannot write %s\n", path);
            return 3;
        }
    }
    fprintf(stderr, "make-ref: %d cells in %.0f s -> %s\n", set.ncells, now_s() - t0, path);
    return 0;
}

/* Merge reference files of the same seed and cell count (e.g. made for disjoint --range
 * parts): per cell the computed entry with the lowest feasible J. */
static int merge_refs(const char *outp, int nin, char **in)
{
    static rc_set acc, one;
    int f, i;
    for (f = 0; f < nin; f++) {
        int rc = rc_read(f ? &one : &acc, in[f]);
        if (rc != 0) {
            fprintf(stderr, "bench_random: %s:%d: cannot read\n", in[f], rc < 0 ? 0 : rc);
            return 2;
        }
        if (!f)
            continue;
        if (one.seed != acc.seed || one.ncells != acc.ncells) {
            fprintf(stderr, "bench_random: %s: seed or cell count differs\n", in[f]);
            return 2;
        }
        for (i = 0; i < acc.ncells; i++) {
            rc_cell *a = &acc.c[i];
            const rc_cell *b = &one.c[i];
            const int a_done = strcmp(a->how, "-") != 0, b_done = strcmp(b->how, "-") != 0;
            if ((b_done && !a_done) || (b->have_ref && (!a->have_ref || b->J_ref < a->J_ref)))
                *a = *b;
        }
        snprintf(acc.command + strlen(acc.command), sizeof(acc.command) - strlen(acc.command),
                 " + %s", one.command);
    }
    return rc_write(&acc, outp) == 0 ? 0 : 3;
}

static int usage(void)
{
    printf("usage: bench_random [--ref FILE] [--update] [-o MD] [--starts N] [--threads T]\n"
           "                    [--only I,J,...]\n"
           "       bench_random --make-ref FILE [--seed S] [--cells N] [--deep K] [--threads T]\n"
           "                    [--range A-B]   (cells A..B-1 only, A a multiple of 3)\n"
           "       bench_random --merge OUT IN1 IN2 ...\n");
    return 1;
}

int main(int argc, char **argv)
{
    static rc_set set;
    static run_out ro[RC_MAX_CELLS];
    static int only[RC_MAX_CELLS];
    const char *ref = "bench/random_ref.txt", *mkref = 0, *mdpath = 0;
    unsigned long seed = 1;
    int ncells = 60, deep = 16, threads = 2, starts = 0, update = 0, i, rc, any_only = 0;
    int from = 0, to = RC_MAX_CELLS;
    int n_run = 0, n_t = 0, n_l = 0, n_false_inf = 0, n_improved = 0, n_noref = 0, n_both_inf = 0;
    double times[RC_MAX_CELLS], cpus[RC_MAX_CELLS], ratio[RC_MAX_CELLS], t_begin = now_s();
    int order[RC_MAX_CELLS];
    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : 0;
        if (!strcmp(a, "--ref") && v)
            ref = argv[++i];
        else if (!strcmp(a, "--make-ref") && v)
            mkref = argv[++i];
        else if (!strcmp(a, "-o") && v)
            mdpath = argv[++i];
        else if (!strcmp(a, "--seed") && v)
            seed = strtoul(argv[++i], 0, 10);
        else if (!strcmp(a, "--cells") && v)
            ncells = atoi(argv[++i]);
        else if (!strcmp(a, "--deep") && v)
            deep = atoi(argv[++i]);
        else if (!strcmp(a, "--threads") && v)
            threads = atoi(argv[++i]);
        else if (!strcmp(a, "--starts") && v)
            starts = atoi(argv[++i]);
        else if (!strcmp(a, "--range") && v) {
            if (sscanf(argv[++i], "%d-%d", &from, &to) != 2 || from < 0 || from % 3 || to <= from)
                return usage();
        } else if (!strcmp(a, "--merge") && v)
            return merge_refs(v, argc - i - 2, argv + i + 2);
        else if (!strcmp(a, "--update"))
            update = 1;
        else if (!strcmp(a, "--only") && v) {
            char *p = argv[++i];
            any_only = 1;
            while (*p) {
                long k = strtol(p, &p, 10);
                if (k >= 0 && k < RC_MAX_CELLS)
                    only[k] = 1;
                if (*p == ',')
                    p++;
                else if (*p)
                    return usage();
            }
        } else
            return usage();
    }
    if (ncells < 3 || ncells > RC_MAX_CELLS || deep < 1 || threads < 1)
        return usage();
    if (mkref)
        return make_ref(mkref, seed, ncells, deep, threads, from, to, argc, argv);

    rc = rc_read(&set, ref);
    if (rc != 0) {
        fprintf(stderr, "bench_random: %s:%d: %s\n", ref, rc < 0 ? 0 : rc,
                rc < 0 ? "cannot open (run from the repository root)" : "not a reference line");
        return 2;
    }
    if (mdpath && !(md = fopen(mdpath, "w"))) {
        fprintf(stderr, "bench_random: cannot write %s\n", mdpath);
        return 3;
    }
    for (i = 0; i < set.ncells; i++) {
        rc_cell *c = &set.c[i];
        swing_task t;
        if (any_only && !only[i])
            continue;
        rc_task(set.seed, c, &t);
        fprintf(stderr, "bench-random: %s ...\n", c->name);
        if (run_default(&t, starts, threads, 1, &ro[i]) != 0) {
            fprintf(stderr, "bench_random: %s: solve refused the task\n", c->name);
            return 4;
        }
        ro[i].nx = ro[i].ok ? ro[i].nx : 0;
        if (ro[i].ok && offer(set.seed, c, ro[i].x, ro[i].nx, "default"))
            n_improved++;
        ro[i].ok = ro[i].ok && ro[i].delivered;
    }

    out("## Randomised task bench (`make bench-random`)\n\n");
    out("%d cells, seed %lu (bench/random_cells.h), reference file %s, made by `%s`. "
        "Default multi-start (%s starts, %d threads, snap on). J_default = its best free-t_f "
        "effort on the 10-points-per-segment grid (the formulation of the reference), "
        "J_ref = the lowest feasible J known (deep reference or any run since).\n\n",
        set.ncells, set.seed, ref, set.command, starts > 0 ? "forced" : "task default", threads);
    out("| cell | tau_max [N m] | qd_max [rad/s] | J_ref | J_default | ratio | time [s] | CPU [s] | starts | ref by |\n");
    out("|---|---|---|---|---|---|---|---|---|---|\n");
    for (i = 0; i < set.ncells; i++) {
        const rc_cell *c = &set.c[i];
        char tb[48] = "-", qb[48] = "-", jr[32] = "none", jd[32], ra[32] = "-";
        if (any_only && !only[i])
            continue;
        if (c->lim != RC_FREE)
            snprintf(tb, sizeof(tb), "%.3f, %.3f", c->tau_max[0], c->tau_max[1]);
        if (c->lim == RC_TAU_HULL)
            snprintf(qb, sizeof(qb), "%.3f, %.3f", c->qd_max[0], c->qd_max[1]);
        if (c->have_ref)
            snprintf(jr, sizeof(jr), "%.6g", c->J_ref);
        if (ro[i].ok)
            snprintf(jd, sizeof(jd), "%.6g", ro[i].J);
        else
            snprintf(jd, sizeof(jd), "%s", swing_sqp_status_str(ro[i].status));
        times[n_run] = ro[i].time_s;
        order[n_run] = i;
        ratio[i] = HUGE_VAL;
        if (c->have_ref && ro[i].ok) {
            ratio[i] = ro[i].J / c->J_ref;
            snprintf(ra, sizeof(ra), "%.5f%s", ratio[i], ratio[i] > Q_LOOSE ? " **!!**" :
                     (ratio[i] > Q_TIGHT ? " **!**" : ""));
        } else if (c->have_ref && !ro[i].ok) {
            n_false_inf++;
            snprintf(ra, sizeof(ra), "**not solved**");
        } else if (!c->have_ref && !ro[i].ok) {
            n_both_inf++;
            ratio[i] = 1.0;
        } else
            n_noref++;
        if (ratio[i] <= Q_TIGHT)
            n_t++;
        if (ratio[i] <= Q_LOOSE)
            n_l++;
        out("| %s | %s | %s | %s | %s | %s | %.3f | %.3f | %d | %s |\n", c->name, tb, qb, jr, jd,
            ra, ro[i].time_s, ro[i].cpu_s, ro[i].starts, c->how);
        cpus[n_run] = ro[i].cpu_s;
        n_run++;
    }
    /* worst cells */
    for (i = 0; i < n_run; i++) {
        int j;
        for (j = i + 1; j < n_run; j++)
            if (ratio[order[j]] > ratio[order[i]]) {
                int tt = order[i];
                order[i] = order[j];
                order[j] = tt;
            }
    }
    qsort(times, (size_t)n_run, sizeof(double), cmp_double);
    qsort(cpus, (size_t)n_run, sizeof(double), cmp_double);
    out("\n### Distribution of J_default / J_ref\n\n");
    out("| figure | value | target |\n|---|---|---|\n");
    out("| cells | %d | >= 60 |\n", n_run);
    out("| within %.3fx | %d (%.1f %%) | >= 95 %% |\n", Q_TIGHT, n_t, 100.0 * n_t / n_run);
    out("| within %.2fx | %d (%.1f %%) | 100 %% |\n", Q_LOOSE, n_l, 100.0 * n_l / n_run);
    out("| called infeasible, reference solved | %d | 0 |\n", n_false_inf);
    out("| infeasible in both (no feasible point known) | %d | - |\n", n_both_inf);
    {
        int nlim = 0, nover = 0;
        for (i = 0; i < set.ncells; i++)
            if ((!any_only || only[i]) && set.c[i].have_ref && set.c[i].lim != RC_FREE) {
                nlim++;
                nover += ref_tick_margin(set.seed, &set.c[i]) < 0.0;
            }
        out("| references over the torque bound between the grid points (checked at every tick) "
            "| %d of %d | - |\n", nover, nlim);
    }
    out("| solve time median / worst [s] | %.3f / %.3f | <= 1 / <= 3 |\n",
        times[n_run / 2], times[n_run - 1]);
    out("| CPU time median / worst [s] (both threads; wall time on an idle 2-core machine ~ "
        "half) | %.3f / %.3f | - |\n", cpus[n_run / 2], cpus[n_run - 1]);
    out("| reference improved by this run | %d | - |\n", n_improved);
    out("\nWorst cells: ");
    for (i = 0; i < n_run && i < 6; i++)
        out("%s%s %s", i ? ", " : "", set.c[order[i]].name,
            isinf(ratio[order[i]]) ? "(not solved)" : "");
    for (i = 0; i < n_run && i < 6; i++)
        if (!isinf(ratio[order[i]]))
            out("%s%s %.5f", i ? "; " : " - ratios: ", set.c[order[i]].name, ratio[order[i]]);
    out("\n\nBench wall time %.1f s.\n", now_s() - t_begin);
    if (n_improved > 0 || n_noref > 0) {
        const char *dst = update ? ref : "build/random_ref.txt";
        if (rc_write(&set, dst) == 0)
            fprintf(stderr, "bench-random: %d references improved, written to %s%s\n", n_improved,
                    dst, update ? "" : " (--update writes the committed file)");
    }
    if (md)
        fclose(md);
    return 0;
}
