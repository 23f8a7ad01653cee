/* bench_random.c - the randomised task benchmark of issue 11 (make bench-random): seeded random
 * models, boundary states and binding limits (bench/random_cells.h), the default multi-start on
 * every cell against a reference stored in bench/random_ref.txt. Both sides are delivered
 * points: t_f snapped to whole ticks per segment, the bounds held at every runtime tick and
 * densely (rc_deliverable, the default's own delivery checks); a reference failing them is
 * dropped, not compared against.
 *
 *   bench_random [--ref FILE] [--update] [-o MD] [--starts N] [--threads T] [--only I,J,..]
 *       runs the default on every cell of FILE, prints the distribution of J_default / J_ref
 *       (delivered efforts); any lower J passing the delivery checks replaces the reference in
 *       build/random_ref.txt (--update: in FILE itself). --start-seed X adds X to every cell
 *       task's seed: the same cells, another draw of the default's starts (bench/pool_random.py
 *       compares such runs against the lowest J any of them found).
 *   bench_random --make-ref OUT --from IN [--deep K] [--threads T] [--range A-B]
 *       the cells (bounds) of IN kept; per cell the lowest J passing the delivery checks among:
 *       IN's point as stored, IN's point through the default's delivery path
 *       (swing_opt_deliver_from: solved, snapped, verified per tick, the grid refined where
 *       violated), and with K > 0 a deep run (K x the default starts, all the default's seeding
 *       strategies, delivered) and, when Ipopt is built in, Ipopt (exact Hessian) polishing the
 *       stored and the deep free-t_f points, each delivered by the built-in path, and the deep
 *       point delivered with Ipopt as the backend.
 *   bench_random --make-ref OUT [--seed S] [--cells N] [--deep K] [--threads T]
 *       draws new cells: the bounds from the looser cell's reference (random_cells.h), then as
 *       above without an IN point. */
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

#define LOW_CONV_DIV 50 /* "few starts converged": at most 1 in this many (the table's column) */
#define Q_TIGHT 1.001   /* issue 11 targets: >= 95 % of cells within this ... */
#define Q_LOOSE 1.01    /* ... and all within this */
#define IMPROVE_REL 1e-9 /* a run's J replaces the reference when lower by more than this */
#define RAISE_TRIES 3   /* make-ref: raises of a bound nothing met */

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
    int ok;          /* the delivered (snapped, verified) solve converged: J, x hold it */
    int any;         /* some start converged: J_free, x_free hold the best free-t_f point */
    int status, fallback;
    double J, J_free, time_s, cpu_s, x[SWING_PROBLEM_MAX_NX], x_free[SWING_PROBLEM_MAX_NX];
    int nx, starts;
    int round_starts, converged; /* the final n's round: its starts, how many converged */
} run_out;

/* The delivered motion of r (control points, snapped t_f) as a free-t_f decision vector of the
 * cell's problem, so rc_deliverable and the reference file see it like any other point. */
static swing_problem pb_pack;
static int pack_delivered(const swing_task *t, swing_opt_result *r, double *x)
{
    if (swing_problem_init(&pb_pack, t, t->n_ctrl) != SWING_STATUS_OK)
        return 0;
    swing_problem_pack(&pb_pack, r->P, r->tf_s, x);
    return pb_pack.nx;
}

static void fill_out(const swing_task *t, swing_opt_result *r, double c0, run_out *ro)
{
    memset(ro, 0, sizeof(*ro));
    ro->status = r->status;
    ro->any = r->stats.n_converged > 0 && r->nx_free > 0;
    ro->ok = r->status == SWING_SQP_CONVERGED;
    ro->fallback = r->stats.n_fallback;
    ro->J = r->J;
    ro->J_free = r->J_free;
    ro->time_s = r->time_s;
    ro->starts = r->stats.starts + r->stats.n_kicks + r->stats.n_regularised;
    ro->round_starts = r->stats.starts;
    ro->converged = r->stats.n_converged;
    memcpy(ro->x_free, r->x_free, sizeof(ro->x_free));
    ro->nx = ro->ok ? pack_delivered(t, r, ro->x) : 0;
    ro->ok = ro->ok && ro->nx > 0;
    ro->cpu_s = cpu_s() - c0;
}

static int exp_tau_points; /* experiment (--tau-points N): the solve's torque grid, 0 = task's */
static int exp_redeliver;  /* experiment (--redeliver-dense N): see main */
static int exp_hull_homotopy; /* experiment (--hull-homotopy K): see hull_homotopy */
static int run_default_warm(const swing_task *t0, int starts, int threads,
                            const swing_opt_result *warm, swing_opt_result *keep, run_out *ro);
static int deliver(const swing_task *t, const double *x0, int solver, run_out *ro);

/* Experiment: a tau+hull cell from its torque-only cell's delivered result, the speed bound
 * tightened geometrically from that motion's hull peaks to the cell's bound in K steps (free-t_f
 * SQP from the previous step), then delivered by the default's path. Returns 0 and fills ro when
 * the delivery converged. */
static swing_problem pb_hh;
static int hull_homotopy(unsigned long seed, const rc_cell *c, const rc_cell *looser, int threads,
                         run_out *ro)
{
    static swing_opt_result lr;
    swing_task tl, t, tk;
    run_out rl;
    swing_sqp_opts so;
    swing_sqp_result sr;
    double x[SWING_PROBLEM_MAX_NX], tpk[2], hpk[2], c0 = cpu_s(), w0 = now_s();
    void *w;
    int k, j, rc;
    rc_task(seed, looser, &tl);
    rc_task(seed, c, &t);
    if (run_default_warm(&tl, 0, threads, 0, &lr, &rl) != 0 || !rl.ok)
        return -1;
    if (swing_problem_init(&pb_hh, &tl, c->n) != SWING_STATUS_OK)
        return -1;
    memcpy(x, rl.x, sizeof(x));
    rc_peaks(&pb_hh, x, tpk, hpk);
    swing_sqp_defaults(&so);
    for (k = 1; k < exp_hull_homotopy; k++) {
        tk = t;
        for (j = 0; j < 2; j++)
            if (hpk[j] > c->qd_max[j])
                tk.qd_max_rad_s[j] = hpk[j] * pow(c->qd_max[j] / hpk[j],
                                                  (double)k / exp_hull_homotopy);
        if (swing_problem_init(&pb_hh, &tk, c->n) != SWING_STATUS_OK)
            return -1;
        w = malloc(swing_sqp_memsize(&pb_hh));
        if (!w)
            return -1;
        swing_sqp_solve(&pb_hh, x, &so, &sr, w);
        free(w);
        if (getenv("BENCH_RANDOM_VERBOSE"))
            fprintf(stderr, "  hull homotopy step %d: qd_max %.3f %.3f: %s, J %.6g\n", k,
                    tk.qd_max_rad_s[0], tk.qd_max_rad_s[1], swing_sqp_status_str(sr.status),
                    sr.effort);
        if (sr.status != SWING_SQP_CONVERGED)
            return -1;
    }
    rc = deliver(&t, x, SWING_OPT_BUILTIN, ro);
    ro->time_s = now_s() - w0;
    ro->cpu_s = cpu_s() - c0;
    return rc == 0 && ro->ok ? 0 : -1;
}

/* warm (may be NULL): an earlier result joining the starts (swing_opt_opts.warm); keep (may be
 * NULL) receives the result. */
static int run_default_warm(const swing_task *t0, int starts, int threads,
                            const swing_opt_result *warm, swing_opt_result *keep, run_out *ro)
{
    swing_opt_opts o;
    static swing_opt_result r;
    void *work;
    double c0 = cpu_s();
    swing_task tt = *t0;
    const swing_task *t = &tt;
    if (exp_tau_points > 0)
        tt.tau_points = exp_tau_points;
    swing_opt_defaults(t, &o);
    if (starts > 0)
        o.starts = starts;
    o.threads = threads;
    o.warm = warm;
    work = malloc(swing_opt_memsize(t, &o));
    if (!work || swing_opt_solve(t, &o, work, &r) != SWING_STATUS_OK) {
        free(work);
        return -1;
    }
    free(work);
    if (getenv("BENCH_RANDOM_VERBOSE"))
        fprintf(stderr, "  status %s, %d of %d converged, J_free %.9g, J %.9g, refound %d, "
                "random starts %d, kicks %d, regularised %d, refine rounds %d, fallback %d, "
                "%.3f s\n", swing_sqp_status_str(r.status), r.stats.n_converged, r.stats.starts,
                r.J_free, r.J, r.stats.refound, r.stats.random_starts, r.stats.n_kicks,
                r.stats.n_regularised, r.refine_rounds, r.stats.n_fallback, r.time_s);
    fill_out(t, &r, c0, ro);
    if (keep)
        *keep = r;
    return 0;
}

static int run_default(const swing_task *t, int starts, int threads, run_out *ro)
{
    return run_default_warm(t, starts, threads, 0, 0, ro);
}

/* The default's delivery path from x0 (swing_opt_deliver_from), built-in or Ipopt backend. */
static int deliver(const swing_task *t, const double *x0, int solver, run_out *ro)
{
    swing_opt_opts o;
    static swing_opt_result r;
    void *work;
    double c0 = cpu_s();
    swing_opt_defaults(t, &o);
    o.threads = 1;
    o.solver = solver;
    memset(ro, 0, sizeof(*ro));
    work = malloc(swing_opt_memsize(t, &o));
    if (!work || swing_opt_deliver_from(t, &o, x0, work, &r) != SWING_STATUS_OK) {
        free(work);
        return -1;
    }
    free(work);
    fill_out(t, &r, c0, ro);
    return 0;
}

/* Take x as the cell's reference if it passes the delivery checks and is lower. */
static int offer(unsigned long seed, rc_cell *c, const double *x, int nx, const char *how)
{
    double J, mg;
    if (nx <= 0 || !rc_deliverable(seed, c, x, nx, &J, &mg, 0))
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

/* Deliver x0 through the built-in path and offer the result. */
static void deliver_offer(unsigned long seed, rc_cell *c, const double *x0, int solver,
                          const char *how)
{
    swing_task t;
    run_out ro;
    rc_task(seed, c, &t);
    if (deliver(&t, x0, solver, &ro) == 0 && ro.ok)
        offer(seed, c, ro.x, ro.nx, how);
}

#ifdef SWING_HAVE_IPOPT
static swing_problem pb_ip;
/* Ipopt (exact Hessian) from x0 on the cell's free-t_f problem (10-point grid), then that point
 * delivered by the built-in path. */
static void ipopt_polish_deliver(unsigned long seed, rc_cell *c, const double *x0, const char *how)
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
        deliver_offer(seed, c, x, SWING_OPT_BUILTIN, how);
}
#endif

static swing_problem pb_pk;

/* "git describe" of the tree that runs (for the reference file's header). */
static void commit_of_tree(char *buf, size_t cap)
{
    FILE *p = popen("git describe --always --dirty --abbrev=12 2>/dev/null", "r");
    snprintf(buf, cap, "unknown");
    if (p) {
        if (fgets(buf, (int)cap, p))
            buf[strcspn(buf, "\n")] = 0;
        pclose(p);
    }
}

static int make_ref(const char *path, const char *from, unsigned long seed, int ncells, int deep,
                    int threads, int rfrom, int rto, int argc, char **argv)
{
    static rc_set set;
    int i, a;
    size_t len = 0;
    char commit[64];
    double t0 = now_s();
    if (from) {
        int rc = rc_read(&set, from);
        if (rc != 0) {
            fprintf(stderr, "bench_random: %s:%d: %s\n", from, rc < 0 ? 0 : rc,
                    rc < 0 ? "cannot open" : "not a reference line");
            return 2;
        }
        seed = set.seed;
    } else
        rc_init_cells(&set, seed, ncells);
    commit_of_tree(commit, sizeof(commit));
    len += (size_t)snprintf(set.command, sizeof(set.command), "./build/bench/bench_random");
    for (a = 1; a < argc && len < sizeof(set.command); a++)
        len += (size_t)snprintf(set.command + len, sizeof(set.command) - len, " %s", argv[a]);
    if (len < sizeof(set.command))
        snprintf(set.command + len, sizeof(set.command) - len, " (commit %s)", commit);
    for (i = rfrom; i < set.ncells && i < rto; i++) {
        rc_cell *c = &set.c[i];
        swing_task t;
        run_out ro;
        double tpk[2], hpk[2], x_in[SWING_PROBLEM_MAX_NX];
        const int nx_in = c->nx;
        double tc = now_s();
        int j;
        memcpy(x_in, c->x_ref, sizeof(x_in));
        c->have_ref = 0;
        c->nx = 0;
        snprintf(c->how, sizeof(c->how), "none-deliverable"); /* replaced when found */
        if (!from && c->lim == RC_TAU) {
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
        } else if (!from && c->lim == RC_TAU_HULL) {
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
        /* new cells: a drawn bound the search cannot meet (the cell is then infeasible for
         * everyone) is raised toward the looser optimum's peak: f -> f + (1 - f) / 2, at most
         * RAISE_TRIES times, each try with 2x the default starts */
        for (j = 0; !from && c->lim != RC_FREE && j < RAISE_TRIES; j++) {
            double f1;
            int q;
            rc_task(seed, c, &t);
            if (run_default(&t, 2 * t.starts, threads, &ro) == 0 && ro.ok)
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
            fprintf(stderr, "make-ref: %s: nothing delivered at fraction %.3f, raised to %.3f\n",
                    c->name, c->frac, f1);
            c->frac = f1;
        }
        rc_task(seed, c, &t);
        if (from && nx_in > 0) {
            offer(seed, c, x_in, nx_in, "stored");
            deliver_offer(seed, c, x_in, SWING_OPT_BUILTIN, "stored-delivered");
#ifdef SWING_HAVE_IPOPT
            ipopt_polish_deliver(seed, c, x_in, "stored-ipopt");
#endif
        }
        memset(&ro, 0, sizeof(ro));
        if (deep > 0 && run_default(&t, deep * t.starts, threads, &ro) == 0) {
            if (ro.ok)
                offer(seed, c, ro.x, ro.nx, "deep-builtin");
#ifdef SWING_HAVE_IPOPT
            if (ro.any) {
                ipopt_polish_deliver(seed, c, ro.x_free, "deep-ipopt-polish");
                deliver_offer(seed, c, ro.x_free, SWING_OPT_IPOPT, "deep-ipopt-deliver");
            }
#endif
        }
        fprintf(stderr, "make-ref: %s  J %s%.9g (%s)  %.1f s\n", c->name, c->have_ref ? "" : "none ",
                c->have_ref ? c->J_ref : 0.0, c->how, now_s() - tc);
        if (rc_write(&set, path) != 0) { /* after each cell: a long run can be stopped */
            fprintf(stderr, "bench_random: cannot write %s\n", path);
            return 3;
        }
    }
    fprintf(stderr, "make-ref: %d cells in %.0f s -> %s\n", set.ncells, now_s() - t0, path);
    return 0;
}

/* Merge reference files of the same seed and cells (e.g. made for disjoint --range parts, or
 * any runs' build/random_ref.txt): per cell the lowest J among the entries that pass the
 * delivery checks (re-checked here). */
static int merge_refs(const char *outp, int nin, char **in)
{
    static rc_set acc, one;
    int f, i;
    double J, mg;
    for (f = 0; f < nin; f++) {
        int rc = rc_read(f ? &one : &acc, in[f]);
        if (rc != 0) {
            fprintf(stderr, "bench_random: %s:%d: cannot read\n", in[f], rc < 0 ? 0 : rc);
            return 2;
        }
        if (!f) {
            for (i = 0; i < acc.ncells; i++) {
                rc_cell *a = &acc.c[i];
                if (a->have_ref && !rc_deliverable(acc.seed, a, a->x_ref, a->nx, &J, &mg, 0)) {
                    a->have_ref = 0;
                    a->nx = 0;
                    snprintf(a->how, sizeof(a->how), "none-deliverable");
                }
            }
            continue;
        }
        if (one.seed != acc.seed || one.ncells != acc.ncells) {
            fprintf(stderr, "bench_random: %s: seed or cell count differs\n", in[f]);
            return 2;
        }
        for (i = 0; i < acc.ncells; i++) {
            rc_cell *a = &acc.c[i];
            const rc_cell *b = &one.c[i];
            if (memcmp(a->tau_max, b->tau_max, sizeof(a->tau_max))
                || memcmp(a->qd_max, b->qd_max, sizeof(a->qd_max))) {
                fprintf(stderr, "bench_random: %s: %s: bounds differ\n", in[f], b->name);
                return 2;
            }
            if (b->have_ref && rc_deliverable(acc.seed, b, b->x_ref, b->nx, &J, &mg, 0)
                && (!a->have_ref || J < a->J_ref))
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
           "                    [--start-seed X]  (X added to each task's seed: other starts)\n"
           "                    [--only I,J,...] [--warm-looser | --warm-stretch]\n"
           "                    [--tau-points N] [--redeliver-dense N] [--hull-homotopy K]\n"
           "                    (experiments: README)\n"
           "       bench_random --make-ref OUT [--from IN] [--seed S] [--cells N] [--deep K]\n"
           "                    [--threads T] [--range A-B]   (cells A..B-1 only, A a multiple of 3)\n"
           "       bench_random --merge OUT IN1 IN2 ...\n");
    return 1;
}

int main(int argc, char **argv)
{
    static rc_set set;
    static run_out ro[RC_MAX_CELLS];
    static int only[RC_MAX_CELLS];
    static char dropped[RC_MAX_CELLS][64];
    const char *ref = "bench/random_ref.txt", *mkref = 0, *mdpath = 0, *from = 0;
    unsigned long seed = 1;
    int ncells = 60, deep = 16, threads = 2, starts = 0, update = 0, i, rc, any_only = 0;
    unsigned long start_seed = 0; /* added to every cell task's seed: another draw of the starts */
    int rfrom = 0, rto = RC_MAX_CELLS;
    int n_run = 0, n_t = 0, n_l = 0, n_false_inf = 0, n_improved = 0, n_noref = 0, n_both_inf = 0;
    int n_lowconv = 0, n_lowconv_miss = 0;
    int n_dropped = 0, n_fb = 0, warm_looser = 0;
    double times[RC_MAX_CELLS], cpus[RC_MAX_CELLS], ratio[RC_MAX_CELLS], t_begin = now_s();
    double c_begin = cpu_s();
    int order[RC_MAX_CELLS];
    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : 0;
        if (!strcmp(a, "--ref") && v)
            ref = argv[++i];
        else if (!strcmp(a, "--make-ref") && v)
            mkref = argv[++i];
        else if (!strcmp(a, "--from") && v)
            from = argv[++i];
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
        else if (!strcmp(a, "--start-seed") && v)
            start_seed = strtoul(argv[++i], 0, 10);
        else if (!strcmp(a, "--range") && v) {
            if (sscanf(argv[++i], "%d-%d", &rfrom, &rto) != 2 || rfrom < 0 || rfrom % 3
                || rto <= rfrom)
                return usage();
        } else if (!strcmp(a, "--merge") && v)
            return merge_refs(v, argc - i - 2, argv + i + 2);
        else if (!strcmp(a, "--update"))
            update = 1;
        else if (!strcmp(a, "--warm-looser"))
            warm_looser = 1;
        else if (!strcmp(a, "--warm-stretch"))
            warm_looser = 2;
        else if (!strcmp(a, "--tau-points") && v)
            exp_tau_points = atoi(argv[++i]);
        else if (!strcmp(a, "--redeliver-dense") && v)
            exp_redeliver = atoi(argv[++i]);
        else if (!strcmp(a, "--hull-homotopy") && v)
            exp_hull_homotopy = atoi(argv[++i]);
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
    if (ncells < 3 || ncells > RC_MAX_CELLS || deep < 0 || threads < 1)
        return usage();
    if (mkref)
        return make_ref(mkref, from, seed, ncells, deep, threads, rfrom, rto, argc, argv);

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
        double J, mg;
        const char *why;
        int redelivered;
        if (any_only && !only[i])
            continue;
        /* only references that pass the delivery checks count */
        if (c->have_ref && !rc_deliverable(set.seed, c, c->x_ref, c->nx, &J, &mg, &why)) {
            snprintf(dropped[i], sizeof(dropped[i]), "%s", why);
            c->have_ref = 0;
            c->nx = 0;
            snprintf(c->how, sizeof(c->how), "none-deliverable");
            n_dropped++;
        }
        rc_task(set.seed, c, &t);
        t.seed += start_seed;
        fprintf(stderr, "bench-random: %s ...\n", c->name);
        if (warm_looser && c->lim != RC_FREE) {
            /* experiment (--warm-looser): the same task with the next looser limit set solved
             * first (default), its delivered result a warm start of this one; the time
             * columns are this cell's own solve */
            static swing_opt_result lr;
            swing_task tl;
            run_out rl;
            rc_task(set.seed, &set.c[i - 1], &tl);
            if (run_default_warm(&tl, starts, threads, 0, &lr, &rl) != 0 || lr.status != SWING_SQP_CONVERGED)
                rc = run_default(&t, starts, threads, &ro[i]);
            else {
                if (warm_looser == 2 && c->lim == RC_TAU_HULL) {
                    /* --warm-stretch: the looser motion slowed down (same path, t_f scaled)
                     * until its hull speeds meet this cell's bound */
                    double st = 1.0;
                    int j, k;
                    for (j = 0; j < 2; j++)
                        for (k = 0; k + 1 < lr.n_ctrl; k++) {
                            const double v = fabs(lr.P[j][k + 1] - lr.P[j][k]) * (lr.n_ctrl - 3)
                                             / lr.tf_s / c->qd_max[j];
                            if (v > st)
                                st = v;
                        }
                    lr.tf_s = fmin(lr.tf_s * st * 1.02, t.tf_max_s);
                }
                rc = run_default_warm(&t, starts, threads, &lr, 0, &ro[i]);
            }
        } else
            rc = run_default(&t, starts, threads, &ro[i]);
        if (rc != 0) {
            fprintf(stderr, "bench_random: %s: solve refused the task\n", c->name);
            return 4;
        }
        redelivered = 0;
        if (exp_hull_homotopy > 0 && c->lim == RC_TAU_HULL) {
            run_out rh;
            if (hull_homotopy(set.seed, c, &set.c[i - 1], threads, &rh) == 0) {
                fprintf(stderr, "  hull homotopy: delivered J %.9g (default %s %.9g)\n", rh.J,
                        ro[i].ok ? "J" : "infeasible, J_free", ro[i].ok ? ro[i].J : ro[i].J_free);
                if (!ro[i].ok || rh.J < ro[i].J) {
                    rh.starts = ro[i].starts;
                    rh.time_s += ro[i].time_s;
                    rh.cpu_s += ro[i].cpu_s;
                    ro[i] = rh;
                    redelivered = 2;
                }
            } else
                fprintf(stderr, "  hull homotopy: no delivered point\n");
        }
        if (exp_redeliver > 0 && !ro[i].ok && ro[i].any) {
            /* experiment (--redeliver-dense N): a grid minimum the default could not deliver,
             * delivered again with an N-point torque grid (the time columns include it) */
            swing_task td = t;
            run_out rd;
            const double tw = ro[i].time_s, tc = ro[i].cpu_s;
            td.tau_points = exp_redeliver;
            if (deliver(&td, ro[i].x_free, SWING_OPT_BUILTIN, &rd) == 0 && rd.ok) {
                rd.J_free = ro[i].J_free;
                rd.any = 1;
                rd.starts = ro[i].starts;
                rd.fallback = ro[i].fallback;
                rd.time_s += tw;
                rd.cpu_s += tc;
                ro[i] = rd;
                redelivered = 1;
                fprintf(stderr, "  redelivered on %d points: J %.9g\n", exp_redeliver, rd.J);
            }
        }
        if (ro[i].ok && offer(set.seed, c, ro[i].x, ro[i].nx,
                              exp_tau_points ? "default-tau-points" :
                              redelivered == 2 ? "hull-homotopy" :
                              redelivered ? "default-redeliver" :
                              (warm_looser && c->lim != RC_FREE ? "default-warm-looser" : "default")))
            n_improved++;
    }

    out("## Randomised task bench (`make bench-random`)\n\n");
    out("%d cells, seed %lu (bench/random_cells.h), reference file %s, made by `%s`. "
        "Default multi-start (%s starts, %d threads, start seed: task seed + %lu). Both J are delivered efforts: t_f snapped "
        "to whole ticks per segment, the bounds held at every runtime tick and 64 points per "
        "segment (the default's delivery checks; a stored reference failing them is dropped). "
        "J_ref = the lowest such J known (reference file or any run since); J_free = the "
        "default's best free-t_f grid minimum before delivery.\n\n",
        set.ncells, set.seed, ref, set.command, starts > 0 ? "forced" : "task default", threads,
        start_seed);
    out("| cell | tau_max [N m] | qd_max [rad/s] | J_ref | J_default | J_free | ratio | "
        "time [s] | CPU [s] | starts | converged | fallback | ref by |\n");
    out("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (i = 0; i < set.ncells; i++) {
        const rc_cell *c = &set.c[i];
        char tb[48] = "-", qb[48] = "-", jr[32] = "none", jd[32], jf[32] = "-", ra[32] = "-";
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
        if (ro[i].any)
            snprintf(jf, sizeof(jf), "%.6g", ro[i].J_free);
        times[n_run] = ro[i].time_s;
        cpus[n_run] = ro[i].cpu_s;
        order[n_run] = i;
        ratio[i] = HUGE_VAL;
        n_fb += ro[i].fallback > 0;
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
        if (ro[i].converged * LOW_CONV_DIV <= ro[i].round_starts) {
            n_lowconv++;
            n_lowconv_miss += !(ratio[i] <= Q_TIGHT);
        }
        out("| %s | %s | %s | %s | %s | %s | %s | %.3f | %.3f | %d | %d of %d | %d | %s%s%s |\n",
            c->name, tb, qb, jr, jd, jf, ra, ro[i].time_s, ro[i].cpu_s, ro[i].starts,
            ro[i].converged, ro[i].round_starts, ro[i].fallback, c->how,
            dropped[i][0] ? "; stored one dropped: " : "", dropped[i]);
        n_run++;
    }
    if (n_run == 0) {
        if (md)
            fclose(md);
        return 0;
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
    out("\n### Distribution of J_default / J_ref (delivered, per-tick verified)\n\n");
    out("| figure | value | target |\n|---|---|---|\n");
    out("| cells | %d | >= 60 |\n", n_run);
    out("| within %.3fx | %d (%.1f %%) | >= 95 %% |\n", Q_TIGHT, n_t, 100.0 * n_t / n_run);
    out("| within %.2fx | %d (%.1f %%) | 100 %% |\n", Q_LOOSE, n_l, 100.0 * n_l / n_run);
    out("| called infeasible, a per-tick-verified reference exists | %d | 0 |\n", n_false_inf);
    out("| infeasible in both (no deliverable point known) | %d | - |\n", n_both_inf);
    out("| stored references failing the delivery checks (dropped) | %d | 0 |\n", n_dropped);
    out("| default delivered a fallback minimum | %d | - |\n", n_fb);
    out("| solve time median / worst, wall [s] | %.3f / %.3f | <= 1 / <= 3 |\n",
        times[n_run / 2], times[n_run - 1]);
    out("| solve time median / worst, CPU of all threads [s] | %.3f / %.3f | - |\n",
        cpus[n_run / 2], cpus[n_run - 1]);
    out("| reference improved by this run | %d | - |\n", n_improved);
    out("| cells where at most 1 in %d of the final round's starts converged: all / missing "
        "%.3fx | %d / %d of %d | - |\n", LOW_CONV_DIV, Q_TIGHT, n_lowconv, n_lowconv_miss,
        n_run - n_t);
    out("\nWorst cells: ");
    for (i = 0; i < n_run && i < 8; i++) {
        const int k = order[i];
        if (ratio[k] <= Q_TIGHT)
            break;
        if (isinf(ratio[k]))
            out("%s%s (not solved)", i ? ", " : "", set.c[k].name);
        else
            out("%s%s %.5f", i ? ", " : "", set.c[k].name, ratio[k]);
    }
    if (n_run > 0 && ratio[order[0]] <= Q_TIGHT)
        out("none above %.3fx", Q_TIGHT);
    out("\n\nBench wall time %.1f s, CPU %.1f s.\n", now_s() - t_begin, cpu_s() - c_begin);
    if (n_improved > 0 || n_noref > 0 || n_dropped > 0) {
        const char *dst = update ? ref : "build/random_ref.txt";
        if (any_only && update)
            fprintf(stderr, "bench-random: --only with --update: the cells not run keep their "
                    "stored entries\n");
        if (rc_write(&set, dst) == 0)
            fprintf(stderr, "bench-random: %d references improved, %d dropped, written to %s%s\n",
                    n_improved, n_dropped, dst, update ? "" : " (--update writes the committed file)");
    }
    if (md)
        fclose(md);
    return 0;
}
