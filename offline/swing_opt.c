/* swing_opt.c - multi-start driver, continuation, t_f snapping, torque-limit verification and
 * grid refinement, cubic baseline. Deterministic: start k depends only on (seed, k), results are
 * reduced in start order, so the thread count never changes the answer. */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "swing_opt.h"
#include "swing_status.h"
#ifdef SWING_HAVE_IPOPT
#include "swing_ipopt.h"
#endif

#define MAX_THREADS 16
#define MAX_STARTS 100000
#define NTOPO 8      /* topology starts: a joint swung once around (2 pi), each way (below) */
#define HOMO_TOP 4   /* limited problems: the best distinct minima of the relaxed problem ... */
#define HOMO_STEPS 4 /* ... each walked to the real bounds in this many tightening steps */
#define RESCUE 4     /* near-feasible unconverged ends re-solved from where they stopped */
#define RESCUE_VIOL 1e-3
#define NEXTRA (NTOPO + HOMO_TOP + RESCUE)
#define ADAPT_MIN 48   /* adaptive stop: at least this many random starts ... */
#define ADAPT_BATCH 16 /* ... then batches of this many ... */
#define ADAPT_K 6      /* ... until the best has been found this many times (or the cap) */
#define ADAPT_REL 1e-7 /* "the same minimum": f within this, relative */
#define WIDE_AMP 3.0   /* random starts' wide layer: sine modes of up to 3 or 6 rad (below) */

int swing_opt_have_ipopt(void)
{
#ifdef SWING_HAVE_IPOPT
    return 1;
#else
    return 0;
#endif
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

double swing_opt_now_s(void)
{
    return now_s();
}

void swing_opt_defaults(const swing_task *task, swing_opt_opts *opts)
{
    memset(opts, 0, sizeof(*opts));
    opts->starts = task->starts > 0 ? task->starts : 64;
    opts->seed = task->seed;
    opts->threads = 2;
    opts->continuation = 1;
    opts->snap_tf = 1;
    opts->solver = SWING_OPT_BUILTIN;
    swing_sqp_defaults(&opts->sqp);
}

/* ---- baseline --------------------------------------------------------------------------- */

double swing_opt_cubic_effort(const swing_task *task, double tf_s)
{
    /* The cubic is a one-segment spline: integrate its inverse dynamics with 24-point
     * Gauss-Legendre on 8 sub-intervals (converged far below 1e-9 for these smooth curves). */
    double u[24], w[24], J = 0.0, bc[2][4];
    int j, k, sub;
    const int nsub = 8;
    swing_gauss_legendre(24, u, w);
    for (j = 0; j < 2; j++) {
        bc[j][0] = task->q0[j];
        bc[j][1] = task->q0[2 + j];
        bc[j][2] = task->qf[j];
        bc[j][3] = task->qf[2 + j];
    }
    for (sub = 0; sub < nsub; sub++)
        for (k = 0; k < 24; k++) {
            double t = tf_s * (sub + u[k]) / nsub, q[2], qd[2], qdd[2], tau[2];
            for (j = 0; j < 2; j++)
                swing_cubic_eval(tf_s, bc[j], t, q + j, qd + j, qdd + j);
            swing_model_inverse(&task->model, q, qd, qdd, tau);
            J += 0.5 * w[k] * tf_s / nsub * (tau[0] * tau[0] + tau[1] * tau[1]);
        }
    return J;
}

void swing_opt_baseline(const swing_task *task, double *J_best, double *tf_best_s)
{
    const int nscan = 200;
    double lo = log(task->tf_min_s), hi = log(task->tf_max_s), best = HUGE_VAL, tbest = 0.0;
    double a, b, c, d, fc, fd;
    int i, ib = 0;
    for (i = 0; i <= nscan; i++) {
        double t = exp(lo + (hi - lo) * i / nscan), J = swing_opt_cubic_effort(task, t);
        if (J < best) {
            best = J;
            tbest = t;
            ib = i;
        }
    }
    /* golden section on log t_f around the best scan point */
    a = lo + (hi - lo) * (ib > 0 ? ib - 1 : 0) / nscan;
    b = lo + (hi - lo) * (ib < nscan ? ib + 1 : nscan) / nscan;
    c = b - 0.6180339887498949 * (b - a);
    d = a + 0.6180339887498949 * (b - a);
    fc = swing_opt_cubic_effort(task, exp(c));
    fd = swing_opt_cubic_effort(task, exp(d));
    for (i = 0; i < 80 && b - a > 1e-12; i++) {
        if (fc < fd) {
            b = d; d = c; fd = fc;
            c = b - 0.6180339887498949 * (b - a);
            fc = swing_opt_cubic_effort(task, exp(c));
        } else {
            a = c; c = d; fc = fd;
            d = a + 0.6180339887498949 * (b - a);
            fd = swing_opt_cubic_effort(task, exp(d));
        }
    }
    if (fc < best) {
        best = fc;
        tbest = exp(c);
    }
    *J_best = best;
    *tf_best_s = tbest;
}

/* ---- starts ----------------------------------------------------------------------------- */

static uint64_t splitmix64(uint64_t *s)
{
    uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

static double uniform01(uint64_t *s)
{
    return (double)(splitmix64(s) >> 11) * (1.0 / 9007199254740992.0);
}

/* Add a sin(mo pi (f - 1) / (n_ctrl - 3)) to control point f of one joint: sine mode mo over
 * the motion, zero at the spline's ends (f = 1 and f = n_ctrl - 2 are the end knots). */
static void add_mode(const swing_problem *pb, double *Pj, int mo, double a)
{
    int f;
    for (f = 0; f < pb->n_ctrl; f++)
        Pj[f] += a * sin(mo * 3.14159265358979323846 * (f - 1) / (pb->n_ctrl - 3));
}

void swing_opt_start_point(const swing_problem *pb, const swing_task *task, unsigned long seed,
                           int k, double *x)
{
    double P[2][SWING_SPLINE_MAX_CTRL], tf = task->tf_guess_s;
    uint64_t s = (uint64_t)seed * 0x2545F4914F6CDD1Dull + (uint64_t)(unsigned)k;
    int j, f;
    if (!pb->tf_free)
        tf = pb->tf_fixed_s;
    else if (k > 0) {
        /* log-uniform t_f over [tf_guess/3, 3 tf_guess] within the bounds */
        double lo = task->tf_guess_s / 3.0, hi = task->tf_guess_s * 3.0;
        if (lo < task->tf_min_s)
            lo = task->tf_min_s;
        if (hi > task->tf_max_s)
            hi = task->tf_max_s;
        tf = exp(log(lo) + (log(hi) - log(lo)) * uniform01(&s));
    }
    for (j = 0; j < 2; j++)
        swing_spline_fit_cubic(pb->n_ctrl, tf, pb->bc[j], P[j]);
    if (k > 0 && (k & 1)) {
        /* odd starts: perturb the free points independently; amplitude cycles through 0.5, 1,
         * 2 rad so both gentle and wide swings are sampled */
        const double amp = 0.5 * (double)(1 << (k % 3));
        for (j = 0; j < 2; j++)
            for (f = 2; f <= pb->n_ctrl - 3; f++)
                P[j][f] += amp * (2.0 * uniform01(&s) - 1.0);
    } else if (k > 0) {
        /* even starts: smooth swings, one to three low sine modes over the motion (zero at both
         * ends), amplitude up to 1..3 rad - the random point noise alone missed the best basins
         * for n_ctrl >= 9 (shoulder |tau| <= 2, n = 10: J 0.505 against 0.386) */
        const int nm = 1 + (int)(uniform01(&s) * 3.0);
        const double amax = 1.0 + (double)(k % 3);
        int mo;
        for (j = 0; j < 2; j++)
            for (mo = 1; mo <= nm; mo++)
                add_mode(pb, P[j], mo, amax * (2.0 * uniform01(&s) - 1.0));
    }
    if (k > 0) {
        /* every start then gets a wide layer: per joint one to three more low sine modes of up
         * to WIDE_AMP or 2 WIDE_AMP rad (alternately for 4 starts each). Without it no start
         * left +-3 rad of the cubic, and the best points of the random bench's misses swing a
         * joint 6-11 rad: cells called infeasible had no feasible start among 200 (figures and
         * the variants measured: docs/history.md, "the wide start layer") */
        const double aw = WIDE_AMP * (double)(1 + (k / 4) % 2);
        for (j = 0; j < 2; j++) {
            const int nm = 1 + (int)(uniform01(&s) * 3.0);
            int mo;
            for (mo = 1; mo <= nm; mo++)
                add_mode(pb, P[j], mo, aw * (2.0 * uniform01(&s) - 1.0));
        }
    }
    swing_problem_pack(pb, P, tf, x);
}

/* Topology start number k (0..NTOPO-1): the cubic fit at a log-uniform t_f in [tf_guess,
 * 3 tf_guess] plus one half-sine of amplitude 2 pi on joint 1, joint 2 or both (same or opposite
 * ways), each way round: the joint swings once around instead of back and forth. The random
 * starts reach such minima only through their wide layer, and rarely. */
static void topo_start(const swing_problem *pb, const swing_task *task, unsigned long seed, int k,
                       double *x)
{
    static const double amp[NTOPO][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1},
                                         {1, 1}, {-1, -1}, {1, -1}, {-1, 1}};
    double P[2][SWING_SPLINE_MAX_CTRL], tf;
    uint64_t s = (uint64_t)seed * 0x94D049BB133111EBull + 0x70707070ull + (uint64_t)(unsigned)k;
    int j;
    if (!pb->tf_free)
        tf = pb->tf_fixed_s;
    else {
        double lo = task->tf_guess_s, hi = task->tf_guess_s * 3.0;
        if (lo < task->tf_min_s)
            lo = task->tf_min_s;
        if (hi > task->tf_max_s)
            hi = task->tf_max_s;
        if (lo > hi)
            lo = hi;
        tf = exp(log(lo) + (log(hi) - log(lo)) * uniform01(&s));
    }
    for (j = 0; j < 2; j++) {
        swing_spline_fit_cubic(pb->n_ctrl, tf, pb->bc[j], P[j]);
        add_mode(pb, P[j], 1, amp[k % NTOPO][j] * 2.0 * 3.14159265358979323846);
    }
    swing_problem_pack(pb, P, tf, x);
}

/* ---- workspace ------------------------------------------------------------------------------ */

typedef struct start_rec {
    double x[SWING_PROBLEM_MAX_NX];
    swing_sqp_result r;
    double t_s;
    int seeded;               /* 0: soft phase first (hard bounds); 1: a seed or kick, solved
                                 directly; 2: the torque-regularised round, pre-phase on m->pre;
                                 3: a relaxed minimum walked to the bounds (homotopy) */
} start_rec;

/* Delivery fallback: the best distinct converged minima of all rounds. Should the best not
 * survive snapping and the per-tick verification (random cells: its torque peaks between the
 * grid points were 2-9 % over the bound and the refined solves failed: "infeasible" beside a
 * feasible optimum), the next one is finished instead. */
#define FALLBACK_N 4
typedef struct cand_pool cand_pool;
struct cand_pool {
    int n;
    double x[FALLBACK_N][SWING_PROBLEM_MAX_NX];
    swing_sqp_result r[FALLBACK_N];
};

typedef struct opt_mem {
    swing_problem *pb;
    swing_problem *soft[MAX_THREADS]; /* per-thread copy for the soft-penalty phase */
    swing_problem *pre;       /* the torque-regularised pre-phase problem (read-only, shared);
                                 while a result is finished: the problem before it */
    struct cand_pool *pool;   /* delivery fallback candidates (solve_n) */
    swing_problem *snap, *keep; /* the finish: the snapped problem, the first refinement's */
    start_rec *rec;           /* starts + extra seeds */
    char *sqpw[MAX_THREADS];
    size_t sqpw_bytes;
} opt_mem;

static int nthreads(const swing_opt_opts *o)
{
    int t = o->threads < 1 ? 1 : o->threads;
    return t > MAX_THREADS ? MAX_THREADS : t;
}

/* Dense re-delivery (issue 11): should the finish of a converged grid minimum fail (snapping,
 * per-tick verification, refinement), that minimum is solved again on a torque grid DENSE_MULT
 * times as dense and finished there, before the next candidate is tried. Random cell
 * r05-n8-tau+hull: its only minimum, between the 10 points per segment 2-9 % over the bound,
 * failed every refined solve; on 40 points it delivers. Returns the dense tau_points, or 0 when
 * the grid cannot grow (SWING_PROBLEM_MAX_PTS with the refinement's headroom). */
#define DENSE_MULT 4
#define REFINE_LOSS 0.01 /* refinement dearer than this (relative J): refined again, soft first */
static int dense_tau_points(const swing_task *task, int n_ctrl)
{
    const int tp = task->tau_points > 0 ? task->tau_points : 10;
    const int nseg = n_ctrl - 3;
    int d = DENSE_MULT * tp;
    if (nseg < 1)
        return 0;
    if (d * nseg + 1 + SWING_OPT_EXTRA_PTS > SWING_PROBLEM_MAX_PTS)
        d = (SWING_PROBLEM_MAX_PTS - SWING_OPT_EXTRA_PTS - 1) / nseg;
    return d > tp ? d : 0;
}

static size_t sqp_bytes_max(const swing_task *task)
{
    static swing_problem pb; /* large; only its sizes are used */
    static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
    size_t b = 0, bd;
    swing_task td = *task;
    int pass;
    pthread_mutex_lock(&lock);
    td.tau_points = dense_tau_points(task, task->n_ctrl); /* the dense re-delivery's grid */
    for (pass = 0; pass < (td.tau_points > 0 ? 2 : 1); pass++) {
        if (swing_problem_init(&pb, pass ? &td : task, 0) != SWING_STATUS_OK) {
            pthread_mutex_unlock(&lock);
            return 0;
        }
        pb.npts += SWING_OPT_EXTRA_PTS;
        if (pb.npts > SWING_PROBLEM_MAX_PTS)
            pb.npts = SWING_PROBLEM_MAX_PTS;
        bd = swing_sqp_memsize(&pb);
        if (bd > b)
            b = bd;
    }
    pthread_mutex_unlock(&lock);
    return (b + 63) / 64 * 64;
}

#define NSEEDS (SWING_SPLINE_MAX_CTRL - SWING_SPLINE_MIN_CTRL) /* one per smaller n_ctrl */
#define CONT_TOP 3 /* a continuation level's distinct minima passed on as seeds (swing_opt_solve) */

size_t swing_opt_memsize(const swing_task *task, const swing_opt_opts *opts)
{
    const size_t pbb = (sizeof(swing_problem) + 63) / 64 * 64;
    const size_t recb = (sizeof(start_rec) * (size_t)(opts->starts + NSEEDS + NEXTRA) + 63) / 64 * 64;
    const size_t poolb = (sizeof(struct cand_pool) + 63) / 64 * 64;
    return 4 * pbb + poolb + recb + (size_t)nthreads(opts) * (pbb + sqp_bytes_max(task));
}

static void carve(const swing_task *task, const swing_opt_opts *opts, void *work, opt_mem *m)
{
    char *p = (char *)work;
    int t;
    m->pb = (swing_problem *)p;
    p += (sizeof(swing_problem) + 63) / 64 * 64;
    m->pre = (swing_problem *)p;
    p += (sizeof(swing_problem) + 63) / 64 * 64;
    m->pool = (struct cand_pool *)p;
    p += (sizeof(struct cand_pool) + 63) / 64 * 64;
    m->snap = (swing_problem *)p;
    p += (sizeof(swing_problem) + 63) / 64 * 64;
    m->keep = (swing_problem *)p;
    p += (sizeof(swing_problem) + 63) / 64 * 64;
    m->rec = (start_rec *)p;
    p += (sizeof(start_rec) * (size_t)(opts->starts + NSEEDS + NEXTRA) + 63) / 64 * 64;
    m->sqpw_bytes = sqp_bytes_max(task);
    for (t = 0; t < nthreads(opts); t++) {
        m->sqpw[t] = p;
        p += m->sqpw_bytes;
        m->soft[t] = (swing_problem *)p;
        p += (sizeof(swing_problem) + 63) / 64 * 64;
    }
}

static int run_solver(const swing_problem *pb, double *x, const swing_opt_opts *o,
                      swing_sqp_result *r, void *w)
{
#ifdef SWING_HAVE_IPOPT
    if (o->solver == SWING_OPT_IPOPT)
        return swing_ipopt_solve(pb, x, &o->sqp, r);
#endif
    return swing_sqp_solve(pb, x, &o->sqp, r, w);
}

/* ---- the multi-start ---------------------------------------------------------------------- */

typedef struct ms_job {
    const swing_problem *pb;
    const swing_task *task;
    const swing_opt_opts *opts;
    opt_mem *mem;
    int lo, nrec, tid, nthr;    /* this call runs records [lo, nrec) */
    pthread_mutex_t *lock;
    int *done;
} ms_job;

/* One start. With hard torque bounds, first the soft-penalty problem (report eq. 2.17-2.18,
 * W = SOFT_WEIGHT) from the start, then the hard one from there: the penalty phase is cheap and
 * lands most starts near the feasible set, where the hard SQP converges instead of stalling
 * at an infeasible stationary point. soft is caller memory for the problem copy. */
#define SOFT_WEIGHT 1000.0
/* A pre-phase (the soft penalty before the hard problem, the torque-regularised pre-phase) only
 * has to land near a basin, the real problem follows from there: at most this many iterations.
 * Run to convergence, the soft phase took up to 140 iterations (its penalty is only once
 * differentiable) and 60-80 % of a bounded start's time (random n = 12 cells). */
#define PRE_MAX_ITER 30

static void pre_opts(const swing_opt_opts *o, swing_opt_opts *op)
{
    *op = *o;
    if (op->sqp.max_iter > PRE_MAX_ITER)
        op->sqp.max_iter = PRE_MAX_ITER;
}

static void solve_start(const swing_problem *pb, swing_problem *soft, double *x,
                        const swing_opt_opts *o, swing_sqp_result *r, void *w)
{
    int it0 = 0, qit0 = 0, fev0 = 0;
    if (pb->tau_mode == SWING_TAU_HARD) {
        swing_opt_opts op;
        pre_opts(o, &op);
        *soft = *pb;
        soft->tau_mode = SWING_TAU_SOFT;
        soft->tau_weight = SOFT_WEIGHT;
        run_solver(soft, x, &op, r, w);
        it0 = r->iters;
        qit0 = r->qp_iters;
        fev0 = r->f_evals;
    }
    run_solver(pb, x, o, r, w);
    r->iters += it0; /* both phases count */
    r->qp_iters += qit0;
    r->f_evals += fev0;
}

/* The time-limit hook (issue 10): past opts.deadline_s no new start, round or continuation
 * level begins (the first start of a round always runs, so a round always has a best point). */
static int past_deadline(const swing_opt_opts *o)
{
    return o->deadline_s > 0.0 && now_s() >= o->deadline_s;
}

/* Seeding across limit sets, a homotopy on the bounds: x is a minimum of the problem without
 * limits; its torque and hull-speed peaks P are the starting bounds, moved to the real bounds B
 * in HOMO_STEPS hard solves (bound P + (B - P) s, s = 1/HOMO_STEPS .. 1), each from the last.
 * The final solve is the real problem. A bound the relaxed minimum already meets stays as is. */
static void homotopy(const swing_problem *pb, swing_problem *tmp, double *x,
                     const swing_opt_opts *o, swing_sqp_result *r, void *w)
{
    double P[2][SWING_SPLINE_MAX_CTRL], tf, h, tpk[2], vpk[2];
    swing_verify v;
    int j, i, st, it = 0;
    swing_problem_verify(pb, x, 0, SWING_OPT_VERIFY_PER_SEG, &v);
    tf = swing_problem_expand(pb, x, P);
    h = tf / pb->nseg;
    for (j = 0; j < 2; j++) {
        tpk[j] = v.tau_peak_Nm[j];
        vpk[j] = 0.0;
        for (i = 0; i + 1 < pb->n_ctrl; i++)
            if (fabs(P[j][i + 1] - P[j][i]) / h > vpk[j])
                vpk[j] = fabs(P[j][i + 1] - P[j][i]) / h;
    }
    for (st = 1; st <= HOMO_STEPS; st++) {
        const double sfr = (double)st / HOMO_STEPS;
        *tmp = *pb;
        for (j = 0; j < 2 && st < HOMO_STEPS; j++) {
            if (pb->tau_mode == SWING_TAU_HARD && tpk[j] > pb->tau_max_Nm[j])
                tmp->tau_max_Nm[j] = tpk[j] + (pb->tau_max_Nm[j] - tpk[j]) * sfr;
            if (pb->vel_mode == SWING_VEL_HULL && vpk[j] > pb->qd_max_rad_s[j])
                tmp->qd_max_rad_s[j] = vpk[j] + (pb->qd_max_rad_s[j] - vpk[j]) * sfr;
        }
        run_solver(st < HOMO_STEPS ? tmp : pb, x, o, r, w);
        it += r->iters;
    }
    r->iters = it;
}

static void *ms_worker(void *arg)
{
    ms_job *jb = (ms_job *)arg;
    int k;
    for (k = jb->lo + jb->tid; k < jb->nrec; k += jb->nthr) {
        start_rec *rc = &jb->mem->rec[k];
        double t0 = now_s();
        if (k > 0 && past_deadline(jb->opts)) {
            /* the time-limit hook (issue 10): this start is not run and cannot win */
            rc->r.status = SWING_SQP_ITERLIMIT;
            rc->r.f = rc->r.effort = rc->r.viol = rc->r.kkt = HUGE_VAL;
            rc->r.iters = rc->r.qp_iters = rc->r.f_evals = 0;
            rc->t_s = -1.0;
            continue;
        }
        if (rc->seeded == 1)
            run_solver(jb->pb, rc->x, jb->opts, &rc->r, jb->mem->sqpw[jb->tid]);
        else if (rc->seeded == 3)
            homotopy(jb->pb, jb->mem->soft[jb->tid], rc->x, jb->opts, &rc->r,
                     jb->mem->sqpw[jb->tid]);
        else if (rc->seeded == 2) {
            int it0;
            swing_opt_opts op;
            pre_opts(jb->opts, &op);
            run_solver(jb->mem->pre, rc->x, &op, &rc->r, jb->mem->sqpw[jb->tid]);
            it0 = rc->r.iters;
            run_solver(jb->pb, rc->x, jb->opts, &rc->r, jb->mem->sqpw[jb->tid]);
            rc->r.iters += it0;
        } else
            solve_start(jb->pb, jb->mem->soft[jb->tid], rc->x, jb->opts, &rc->r,
                        jb->mem->sqpw[jb->tid]);
        rc->t_s = now_s() - t0;
        if (jb->opts->progress) {
            pthread_mutex_lock(jb->lock);
            (*jb->done)++;
            jb->opts->progress(jb->opts->progress_ctx, *jb->done, jb->nrec);
            pthread_mutex_unlock(jb->lock);
        }
    }
    return 0;
}

static int rec_ok(const start_rec *r)
{
    return r->r.status == SWING_SQP_CONVERGED && isfinite(r->r.f);
}

static int cmp_double(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Runs records [lo, nrec) (x already holds the start; [0, lo) were run before), returns the
 * index of the best of [0, nrec), stats over [0, nrec). */
static int multistart_range(const swing_problem *pb, const swing_task *task,
                            const swing_opt_opts *o, opt_mem *m, int lo, int nrec,
                            swing_opt_stats *st)
{
    pthread_t th[MAX_THREADS];
    ms_job jobs[MAX_THREADS];
    pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
    double Js[MAX_STARTS > 4096 ? 4096 : MAX_STARTS], ts[4096];
    int T = nthreads(o), t, k, best = -1, done = 0, nJ = 0, nt = 0, cut = 0;
    if (T > nrec - lo)
        T = nrec - lo > 0 ? nrec - lo : 1;
    for (t = 0; t < T; t++) {
        jobs[t].pb = pb;
        jobs[t].task = task;
        jobs[t].opts = o;
        jobs[t].mem = m;
        jobs[t].lo = lo;
        jobs[t].nrec = nrec;
        jobs[t].tid = t;
        jobs[t].nthr = T;
        jobs[t].lock = &lock;
        jobs[t].done = &done;
    }
    if (T == 1)
        ms_worker(&jobs[0]);
    else {
        int started = 0;
        for (t = 0; t < T; t++) {
            if (pthread_create(&th[t], 0, ms_worker, &jobs[t]) != 0)
                break;
            started++;
        }
        for (t = 0; t < started; t++)
            pthread_join(th[t], 0);
        /* a thread that could not start: run its share here (same results) */
        for (t = started; t < T; t++)
            ms_worker(&jobs[t]);
    }
    /* reduce in index order: ties keep the lower index, so thread count never matters */
    for (k = 0; k < nrec; k++) {
        const start_rec *r = &m->rec[k];
        if (r->t_s < 0.0) {
            cut++; /* skipped at the deadline */
            continue;
        }
        if (nt < 4096)
            ts[nt++] = r->t_s;
        if (rec_ok(r)) {
            if (nJ < 4096) /* the statistics are of the objective (effort unless t_f counts) */
                Js[nJ++] = swing_problem_objective_kind(pb) == SWING_OBJ_EFFORT ? r->r.effort
                                                                                : r->r.f;
            if (best < 0 || r->r.f < m->rec[best].r.f)
                best = k;
        }
    }
    if (best < 0) /* nothing converged: least violation, then objective */
        for (k = 0; k < nrec; k++) {
            const start_rec *r = &m->rec[k];
            if (best < 0 || r->r.viol < m->rec[best].r.viol
                || (r->r.viol == m->rec[best].r.viol && r->r.f < m->rec[best].r.f))
                best = k;
        }
    memset(st, 0, sizeof(*st));
    st->starts = nrec - cut;
    st->n_cut = cut;
    st->n_converged = nJ;
    if (nJ > 0) {
        qsort(Js, (size_t)nJ, sizeof(double), cmp_double);
        st->J_best = Js[0];
        st->J_median = Js[nJ / 2];
        st->J_worst = Js[nJ - 1];
        for (k = 0; k < nJ; k++)
            if (Js[k] <= 1.01 * Js[0])
                st->n_within_1pct++;
    }
    if (nt > 0) {
        qsort(ts, (size_t)nt, sizeof(double), cmp_double);
        st->t_start_median_s = ts[nt / 2];
    }
    return best;
}

static int multistart(const swing_problem *pb, const swing_task *task, const swing_opt_opts *o,
                      opt_mem *m, int nrec, swing_opt_stats *st)
{
    return multistart_range(pb, task, o, m, 0, nrec, st);
}

/* ---- verification and refinement ------------------------------------------------------------ */

/* Violation of the gridded limits at one instant: torque (hard mode) and velocity (pointwise
 * mode), each as value - bound (> 0 violated). */
static void point_viol(const swing_problem *pb, const double *x, double t, double *vt, double *vv)
{
    double z[6], tau[2];
    int i;
    swing_problem_state(pb, x, t, z, tau);
    *vt = *vv = -HUGE_VAL;
    for (i = 0; i < 2; i++) {
        if (pb->tau_mode == SWING_TAU_HARD && fabs(tau[i]) - (pb->tau_max_Nm[i] - pb->tau_shrink_Nm) > *vt)
            *vt = fabs(tau[i]) - (pb->tau_max_Nm[i] - pb->tau_shrink_Nm);
        if (pb->vel_mode == SWING_VEL_POINTWISE && fabs(z[2 + i]) - pb->qd_max_rad_s[i] > *vv)
            *vv = fabs(z[2 + i]) - pb->qd_max_rad_s[i];
    }
}

/* Add grid points where a gridded limit is violated: per segment, the worst dense-grid or tick
 * point for torque and for velocity. Returns the number added. */
static int refine_grid(swing_problem *pb, const double *x, int tick_hz)
{
    double P[2][SWING_SPLINE_MAX_CTRL], tf, wt[SWING_SPLINE_MAX_CTRL], ut[SWING_SPLINE_MAX_CTRL];
    double wv[SWING_SPLINE_MAX_CTRL], uv[SWING_SPLINE_MAX_CTRL];
    int s, k, added = 0;
    long t, nt;
    tf = swing_problem_expand(pb, x, P);
    for (s = 0; s < pb->nseg; s++) {
        wt[s] = wv[s] = 1e-12; /* only real violations count */
        ut[s] = uv[s] = -1.0;
    }
    nt = tick_hz > 0 ? (long)floor(tf * tick_hz + 1e-9) : -1;
    for (k = 0; k <= pb->nseg * SWING_OPT_VERIFY_PER_SEG + (int)(nt + 1); k++) {
        double tt, u, vt, vv;
        if (k <= pb->nseg * SWING_OPT_VERIFY_PER_SEG)
            tt = tf * k / (pb->nseg * SWING_OPT_VERIFY_PER_SEG);
        else {
            t = k - pb->nseg * SWING_OPT_VERIFY_PER_SEG - 1;
            tt = (double)t / tick_hz;
        }
        swing_spline_locate(pb->n_ctrl, tf, tt, &s, &u);
        point_viol(pb, x, tt, &vt, &vv);
        if (vt > wt[s]) {
            wt[s] = vt;
            ut[s] = u;
        }
        if (vv > wv[s]) {
            wv[s] = vv;
            uv[s] = u;
        }
    }
    for (s = 0; s < pb->nseg; s++) {
        if (ut[s] >= 0.0 && pb->npts < SWING_PROBLEM_MAX_PTS) {
            pb->pt_seg[pb->npts] = s;
            pb->pt_u[pb->npts++] = ut[s];
            added++;
        }
        if (uv[s] >= 0.0 && pb->npts < SWING_PROBLEM_MAX_PTS) {
            pb->pt_seg[pb->npts] = s;
            pb->pt_u[pb->npts++] = uv[s];
            added++;
        }
    }
    return added;
}

static void copy_out(const swing_problem *pb, const double *x, swing_opt_result *res)
{
    res->tf_s = swing_problem_expand(pb, x, res->P);
}

/* A kicked copy of a good point: t_f scaled by up to +-20 %, the control points (shape in index
 * space) moved by one or two smooth sine modes of up to 0.6 rad. */
static void kick_point(const swing_problem *pb, const swing_task *task, const double *xb,
                       unsigned long seed, int k, double *x)
{
    double P[2][SWING_SPLINE_MAX_CTRL], tf;
    uint64_t s = (uint64_t)seed * 0x9E3779B97F4A7C15ull + 0x51ED2701ull + (uint64_t)(unsigned)k;
    const int nm = 1 + (int)(uniform01(&s) * 2.0);
    int j, mo;
    tf = swing_problem_expand(pb, xb, P);
    tf *= exp(0.18 * (2.0 * uniform01(&s) - 1.0));
    if (tf < task->tf_min_s)
        tf = task->tf_min_s;
    if (tf > task->tf_max_s)
        tf = task->tf_max_s;
    for (j = 0; j < 2; j++)
        for (mo = 1; mo <= nm; mo++)
            add_mode(pb, P[j], mo, 0.6 * (2.0 * uniform01(&s) - 1.0));
    swing_problem_pack(pb, P, tf, x);
}

/* A local kick of a good point: one free control point (joint and index drawn) moved by
 * +-0.5..2 rad, t_f kept. The sine kicks move the whole motion a little; a neighbouring minimum
 * that differs in one part of the motion (random cell r07-n12-free: one control point of joint 2
 * 2.3 rad away) is reached by moving that part alone. */
static void local_kick(const swing_problem *pb, const double *xb, unsigned long seed, int k,
                       double *x)
{
    uint64_t s = (uint64_t)seed * 0xD6E8FEB86659FD93ull + 0x10CA1ull + (uint64_t)(unsigned)k;
    const int nf = pb->nfree[0] + pb->nfree[1];
    int i;
    double a;
    memcpy(x, xb, sizeof(double) * (size_t)pb->nx);
    if (nf < 1)
        return;
    i = (int)(uniform01(&s) * nf);
    if (i >= nf)
        i = nf - 1;
    a = 0.5 + 1.5 * uniform01(&s);
    if (uniform01(&s) < 0.5)
        a = -a;
    x[i < pb->nfree[0] ? pb->xoff[0] + i : pb->xoff[1] + i - pb->nfree[0]] += a;
}

/* Transformed copies of a good point, kind 0..NXFORM-1 (the kicks stay within 0.6 rad of it):
 * 0-2: its deviation from the cubic fit (same t_f) reflected, 2 C - P, on joint 1, joint 2 or
 * both (the swing taken the other way); 3: the motion run backwards between the same ends,
 * P'_i = q0 + qf - P_{m-i} (for a rest-to-rest task the time-reversed motion of the reversed
 * task). Only the free points are taken over (pack). */
#define NXFORM 4
static void xform_point(const swing_problem *pb, const double *xb, int kind, double *x)
{
    double P[2][SWING_SPLINE_MAX_CTRL], Q[2][SWING_SPLINE_MAX_CTRL], C[SWING_SPLINE_MAX_CTRL];
    const double tf = swing_problem_expand(pb, xb, P);
    const int n = pb->n_ctrl;
    int j, f;
    for (j = 0; j < 2; j++) {
        swing_spline_fit_cubic(n, tf, pb->bc[j], C);
        for (f = 0; f < n; f++) {
            if (kind == 3)
                Q[j][f] = pb->bc[j][0] + pb->bc[j][2] - P[j][n - 1 - f];
            else if (kind == 2 || kind == j)
                Q[j][f] = 2.0 * C[f] - P[j][f];
            else
                Q[j][f] = P[j][f];
        }
    }
    swing_problem_pack(pb, Q, tf, x);
}

/* The best distinct (by f, 1e-6 relative) converged minima among records [0, nrec), at most K,
 * best first, into top[] / topf[]; returns how many. */
static int top_distinct(const opt_mem *m, int nrec, int K, double top[][SWING_PROBLEM_MAX_NX],
                        double *topf)
{
    int nt = 0, i, k;
    for (i = 0; i < K; i++)
        topf[i] = HUGE_VAL;
    for (k = 0; k < nrec; k++) {
        const start_rec *r = &m->rec[k];
        int pos, dup = 0;
        if (!rec_ok(r))
            continue;
        for (i = 0; i < nt; i++)
            if (fabs(r->r.f - topf[i]) <= 1e-6 * (1.0 + topf[i]))
                dup = 1;
        if (dup)
            continue;
        for (pos = nt < K ? nt : K; pos > 0 && r->r.f < topf[pos - 1]; pos--)
            if (pos < K) {
                topf[pos] = topf[pos - 1];
                memcpy(top[pos], top[pos - 1], sizeof(top[0]));
            }
        if (pos < K) {
            topf[pos] = r->r.f;
            memcpy(top[pos], r->x, sizeof(top[0]));
            if (nt < K)
                nt++;
        }
    }
    return nt;
}

#define REG_MIN_STARTS 8 /* the torque-regularised round needs starts >= 2 x this */
#define KICK_TOP 4   /* basin hopping: the best distinct minima of the multi-start ... */
#define KICK_EACH 8  /* ... each kicked this many times and re-solved */
#define XFORM_TOP 8  /* the best distinct minima given the NXFORM transformed copies (8 against
                        4 on the seed-1 random bench: r05-n8-free 1.134 -> 1.000, +6 % CPU) */
/* Exploration after the round (explore_more, the full-size n only), issue 11. Its work is
 * counted (rec_cost: iterations, not a clock, so the answer is the same on any machine, load
 * and thread count) from the round's first start on; it goes on while that count is below
 * EXPLORE_COST x opts.starts (~1.5x a free n = 12 task's round; a bounded n = 12 round is past
 * it already): a cheap task gets more search, a dear one none. */
#define EXPLORE_COST 60.0
#define EXPLORE_MULT 4   /* at most this many x opts.starts random starts in all */
#define INFEAS_MULT 2    /* nothing converged (bounded): random starts up to this x opts.starts */
#define HOP_ROUNDS 3     /* further hop rounds from the pool, each while the last one improved */
#define LOCAL_EACH 16    /* local kicks (one control point) of each of the ... */
#define LOCAL_TOP 2      /* ... best distinct minima, in the further hop rounds */

/* Verify the gridded limits at every tick and densely; where violated, refine the grid (then
 * tighten the bound) and re-solve, up to 8 rounds. */
static void refine_limits(swing_problem *pb, double *x, const swing_task *task,
                          const swing_opt_opts *o, opt_mem *m, int soft, swing_sqp_result *lastp,
                          swing_opt_result *res)
{
    swing_sqp_result last = *lastp;
    int round;
    res->refine_rounds = 0;
    if (pb->tau_mode == SWING_TAU_HARD || pb->vel_mode == SWING_VEL_POINTWISE || pb->taud_on)
        for (round = 0; round < 8; round++) {
            int tau_bad, vel_bad, taud_bad, added, np0;
            double xs[SWING_PROBLEM_MAX_NX];
            swing_problem_verify(pb, x, task->tick_hz, SWING_OPT_VERIFY_PER_SEG, &res->verify);
            tau_bad = pb->tau_mode == SWING_TAU_HARD && res->verify.tau_margin_Nm < 0.0;
            vel_bad = pb->vel_mode == SWING_VEL_POINTWISE && res->verify.qd_margin_rad_s < 0.0;
            taud_bad = pb->taud_on && res->verify.taud_margin_Nm_s < 0.0;
            if ((!tau_bad && !vel_bad && !taud_bad) || res->status != SWING_SQP_CONVERGED)
                break;
            np0 = pb->npts;
            memcpy(xs, x, sizeof(xs));
            added = round < 4 ? refine_grid(pb, x, task->tick_hz) : 0;
            if (added == 0 && tau_bad) {
                /* the grid alone did not do it: tighten the bound by what is still missing */
                pb->tau_shrink_Nm += 1.5 * -res->verify.tau_margin_Nm;
            }
            if (taud_bad && (round >= 4 || swing_problem_refine_taud(pb, x, task->tick_hz,
                                                                     SWING_OPT_VERIFY_PER_SEG) == 0))
                pb->taud_shrink_Nm_s += 1.5 * -res->verify.taud_margin_Nm_s;
            if (soft && pb->tau_mode == SWING_TAU_HARD) {
                /* the soft penalty first, as a start does (solve_start): from a point the new
                 * grid points find violated, the hard SQP's first steps can leave the basin */
                swing_opt_opts op;
                pre_opts(o, &op);
                *m->soft[0] = *pb;
                m->soft[0]->tau_mode = SWING_TAU_SOFT;
                m->soft[0]->tau_weight = SOFT_WEIGHT;
                run_solver(m->soft[0], x, &op, &last, m->sqpw[0]);
            }
            run_solver(pb, x, o, &last, m->sqpw[0]);
            if (last.status != SWING_SQP_CONVERGED && last.viol <= RESCUE_VIOL)
                run_solver(pb, x, o, &last, m->sqpw[0]); /* once more from where it stopped */
            if (last.status != SWING_SQP_CONVERGED && tau_bad && added > 0) {
                /* the grown grid made the solve fail: back to the last point and torque grid,
                 * tighten the bound by the violation instead */
                memcpy(x, xs, sizeof(xs));
                pb->npts = np0;
                pb->tau_shrink_Nm += 1.5 * -res->verify.tau_margin_Nm;
                run_solver(pb, x, o, &last, m->sqpw[0]);
                if (last.status != SWING_SQP_CONVERGED && last.viol <= RESCUE_VIOL)
                    run_solver(pb, x, o, &last, m->sqpw[0]);
            }
            res->status = last.status;
            res->refine_rounds++;
        }
    *lastp = last;
}


/* The dense re-delivery (DENSE_MULT): x0, a converged minimum of the task's grid whose finish
 * failed, solved again (free t_f, as the multi-start) with the torque grid dense_tau_points()
 * per segment, on m->soft[0] (the multi-start is over). On convergence m->pb becomes that
 * problem, x its minimum, *last its result, and 1 is returned: the caller finishes it (snap,
 * per-tick verification, refinement). Else 0, nothing changed. */
static int dense_resolve(const swing_task *task, const swing_opt_opts *o, opt_mem *m,
                         const double *x0, double *x, swing_sqp_result *last)
{
    swing_problem *pd = m->soft[0];
    swing_task td = *task;
    double xd[SWING_PROBLEM_MAX_NX];
    swing_sqp_result r;
    int np;
    td.tau_points = dense_tau_points(task, m->pb->n_ctrl);
    if (td.tau_points <= 0 || swing_problem_init(pd, &td, m->pb->n_ctrl) != SWING_STATUS_OK
        || pd->nx != m->pre->nx)
        return 0;
    np = pd->npts;
    pd->npts = np + SWING_OPT_EXTRA_PTS <= SWING_PROBLEM_MAX_PTS ? np + SWING_OPT_EXTRA_PTS
                                                                 : SWING_PROBLEM_MAX_PTS;
    if (swing_sqp_memsize(pd) > m->sqpw_bytes) /* the workspace was sized for another n_ctrl */
        return 0;
    pd->npts = np;
    memcpy(xd, x0, sizeof(xd));
    run_solver(pd, xd, o, &r, m->sqpw[0]);
    if (r.status != SWING_SQP_CONVERGED && r.viol <= RESCUE_VIOL)
        run_solver(pd, xd, o, &r, m->sqpw[0]); /* once more from where it stopped */
    if (r.status != SWING_SQP_CONVERGED)
        return 0;
    *m->pb = *pd;
    memcpy(x, xd, sizeof(xd));
    *last = r;
    return 1;
}

/* Merge the converged records [0, nrec) into the pool (best first, distinct by f). */
static void pool_add(cand_pool *cp, const opt_mem *m, int nrec)
{
    int k, i;
    for (k = 0; k < nrec; k++) {
        const start_rec *r = &m->rec[k];
        int pos, dup = 0;
        if (!rec_ok(r))
            continue;
        for (i = 0; i < cp->n; i++)
            if (fabs(r->r.f - cp->r[i].f) <= 1e-6 * (1.0 + fabs(cp->r[i].f)))
                dup = 1;
        if (dup)
            continue;
        for (pos = cp->n < FALLBACK_N ? cp->n : FALLBACK_N; pos > 0 && r->r.f < cp->r[pos - 1].f;
             pos--)
            if (pos < FALLBACK_N) {
                cp->r[pos] = cp->r[pos - 1];
                memcpy(cp->x[pos], cp->x[pos - 1], sizeof(cp->x[0]));
            }
        if (pos < FALLBACK_N) {
            cp->r[pos] = r->r;
            memcpy(cp->x[pos], r->x, sizeof(cp->x[0]));
            if (cp->n < FALLBACK_N)
                cp->n++;
        }
    }
}

/* The finish's grid refinement (refine_limits) of the snapped point. For a bounded task whose
 * refinement raised J by more than REFINE_LOSS over the snapped solve: refined again from the
 * snapped point with a soft phase before each hard solve (a start from a point the new grid
 * points find violated can leave the basin), the lower delivered J stays (stats.n_resoft). */
static void refine_finish(swing_problem *pb, double *x, const swing_task *task,
                          const swing_opt_opts *o, opt_mem *m, int limited,
                          swing_sqp_result *last, swing_opt_result *res)
{
    const size_t xb = sizeof(double) * SWING_PROBLEM_MAX_NX;
    const swing_sqp_result lsnap = *last;
    const int retry = limited && res->status == SWING_SQP_CONVERGED;
    double xsnap[SWING_PROBLEM_MAX_NX], xk[SWING_PROBLEM_MAX_NX];
    swing_opt_result rk;
    swing_sqp_result lk;
    int nres;
    if (retry) {
        *m->snap = *pb;
        memcpy(xsnap, x, xb);
    }
    refine_limits(pb, x, task, o, m, 0, last, res);
    if (!retry || res->status != SWING_SQP_CONVERGED || res->refine_rounds == 0
        || !(last->effort > lsnap.effort * (1.0 + REFINE_LOSS)))
        return;
    /* keep the first refinement, then refine the snapped point again, soft first */
    *m->keep = *pb;
    memcpy(xk, x, xb);
    rk = *res;
    lk = *last;
    nres = res->stats.n_resoft + 1;
    *pb = *m->snap;
    memcpy(x, xsnap, xb);
    *last = lsnap;
    refine_limits(pb, x, task, o, m, 1, last, res);
    if (!(res->status == SWING_SQP_CONVERGED && last->effort < lk.effort)) {
        *pb = *m->keep;
        memcpy(x, xk, xb);
        *last = lk;
        *res = rk;
    }
    res->stats.n_resoft = nres;
}

/* One basin-hopping round around the distinct minima top[0..ntx) (best first): KICK_EACH sine
 * kicks of each of the best KICK_TOP, the NXFORM transformed copies of all, local kicks of the
 * best few; records [0, *nk) of m, run; returns the best record. salt: which round (the kicks
 * of later rounds are other draws). */
static int hop_round(const swing_problem *pb, const swing_task *task, const swing_opt_opts *o,
                     opt_mem *m, double top[][SWING_PROBLEM_MAX_NX], int ntx, int salt, int *nk)
{
    swing_opt_stats st2;
    const int nt = ntx < KICK_TOP ? ntx : KICK_TOP;
    const int ke = KICK_EACH;
    const int nl = salt > 0 ? LOCAL_EACH : 0, nlt = ntx < LOCAL_TOP ? ntx : LOCAL_TOP;
    int k;
    *nk = nt * ke + ntx * NXFORM + nl * nlt;
    for (k = 0; k < nt * ke; k++) {
        kick_point(pb, task, top[k / ke], o->seed, k + 4096 * salt, m->rec[k].x);
        m->rec[k].seeded = 1;
    }
    for (k = 0; k < ntx * NXFORM; k++) {
        xform_point(pb, top[k / NXFORM], k % NXFORM, m->rec[nt * ke + k].x);
        m->rec[nt * ke + k].seeded = 1;
    }
    for (k = 0; k < nl * nlt; k++) {
        local_kick(pb, top[k / nl], o->seed, k + 4096 * salt, m->rec[nt * ke + ntx * NXFORM + k].x);
        m->rec[nt * ke + ntx * NXFORM + k].seeded = 1;
    }
    return multistart(pb, task, o, m, *nk, &st2);
}

/* The work of records [lo, hi): SQP iterations plus QP iterations / 32 (the QP of a bounded
 * problem makes its iterations dearer; the measured per-unit times of free and bounded n = 12
 * random cells agree to ~10 %). A count, not a clock: the same on any machine and thread count. */
static double rec_cost(const opt_mem *m, int lo, int hi)
{
    double c = 0.0;
    int k;
    for (k = lo; k < hi; k++)
        c += m->rec[k].r.iters + m->rec[k].r.qp_iters / 32.0;
    return c;
}

/* Take the best of records [0, n) when lower than *last by more than ADAPT_REL (the same minimum
 * found again keeps the earlier point); returns 1 if taken. */
static int take_better(const opt_mem *m, int b, double *x, swing_sqp_result *last)
{
    const start_rec *r = &m->rec[b];
    if (!rec_ok(r))
        return 0;
    if (last->status == SWING_SQP_CONVERGED
        && !(r->r.f < last->f - ADAPT_REL * (1.0 + fabs(last->f))))
        return 0;
    memcpy(x, r->x, sizeof(r->x));
    *last = r->r;
    return 1;
}

/* One batch of ADAPT_BATCH random starts of the exploration (explore_more), start indices from
 * *kr on: below o->starts as the round's, above it past the regularised round's indices
 * [o->starts, o->starts + o->starts / 2). Solved, pooled, its work added to *cost, counted in
 * res->stats; x / *last take its best when lower (take_better). Returns 1 if they did. */
static int random_batch(const swing_problem *pb, const swing_task *task, const swing_opt_opts *o,
                        opt_mem *m, int *kr, double *cost, double *x, swing_sqp_result *last,
                        swing_opt_result *res)
{
    swing_opt_stats st;
    int k, b;
    for (k = 0; k < ADAPT_BATCH; k++, (*kr)++) {
        const int i = *kr < o->starts ? *kr : *kr + o->starts / 2;
        swing_opt_start_point(pb, task, o->seed, i, m->rec[k].x);
        m->rec[k].seeded = 0;
    }
    b = multistart(pb, task, o, m, ADAPT_BATCH, &st);
    pool_add(m->pool, m, ADAPT_BATCH);
    *cost += rec_cost(m, 0, ADAPT_BATCH);
    res->stats.random_starts += ADAPT_BATCH;
    res->stats.starts += ADAPT_BATCH;
    if (!take_better(m, b, x, last))
        return 0;
    res->stats.J_best = last->effort;
    return 1;
}

/* Up to HOP_ROUNDS hop rounds (hop_round) from the pool's best distinct minima, each while the
 * last one improved x / *last (take_better) and the work *cost is below budget (force: past it
 * too); *salt numbers the rounds. */
static void hop_rounds(const swing_problem *pb, const swing_task *task, const swing_opt_opts *o,
                       opt_mem *m, double budget, int force, int *salt, double *cost, double *x,
                       swing_sqp_result *last, swing_opt_result *res)
{
    int rounds, b, nk;
    for (rounds = 0; rounds < HOP_ROUNDS && (*cost < budget || force) && !past_deadline(o);
         rounds++) {
        b = hop_round(pb, task, o, m, m->pool->x, m->pool->n, (*salt)++, &nk);
        pool_add(m->pool, m, nk);
        *cost += rec_cost(m, 0, nk);
        res->stats.n_kicks += nk;
        if (!take_better(m, b, x, last))
            break;
        res->stats.J_best = last->effort;
    }
}

/* Exploration after the round (issue 11; the misses of the seed-1 random bench: r11-n12-free
 * stopped at 64 starts with a worse minimum re-found 6 times, the better basin took ~170 starts;
 * r07-n12-free's better minimum is one joint-2 control point 2.3 rad away from the found one;
 * r19-n12-tau+hull: 0 of 109 starts converged, 4 of 384 do). x / *last: the best so far, taken
 * over only when a record is lower by more than ADAPT_REL (a re-found minimum keeps its point);
 * kr: random starts run; cost: rec_cost of the round so far.
 * (a) bounded and nothing converged: random starts go on up to INFEAS_MULT x opts.starts before
 *     the task is called infeasible; a point found so is hopped around (b) past the budget.
 * (b) hop rounds from the pool (its best distinct minima): sine kicks, transformed copies and
 *     LOCAL_EACH local kicks (one control point) of each of the best LOCAL_TOP, up to HOP_ROUNDS
 *     while each improves;
 * (c) random starts in ADAPT_BATCH batches, up to EXPLORE_MULT x opts.starts in all;
 * (d) if (c) improved: (b) again.
 * (b)-(d) only while cost < EXPLORE_COST x opts.starts. Returns 0 if still nothing converged. */
static int explore_more(const swing_problem *pb, const swing_task *task, const swing_opt_opts *o,
                        opt_mem *m, int kr, double cost, double *x, swing_sqp_result *last,
                        swing_opt_result *res)
{
    const double budget = EXPLORE_COST * o->starts;
    const int limited = pb->tau_mode == SWING_TAU_HARD || pb->vel_mode == SWING_VEL_HULL;
    const int kr_max = EXPLORE_MULT * o->starts;
    int salt = 1, improved = 0, rescued = 0;
    /* (a) a bounded task where nothing converged: more random starts before "infeasible" */
    while (limited && last->status != SWING_SQP_CONVERGED && kr < INFEAS_MULT * o->starts
           && !past_deadline(o))
        rescued |= random_batch(pb, task, o, m, &kr, &cost, x, last, res);
    if (last->status != SWING_SQP_CONVERGED)
        return 0;
    /* (b) hop from the pool; the first feasible point of a round where nothing else converged
     * even past the budget (no other start explored its neighbourhood) */
    hop_rounds(pb, task, o, m, budget, rescued, &salt, &cost, x, last, res);
    /* (c) random starts while the solve is cheap, (d) hop again if they found a better minimum */
    while (cost < budget && kr < kr_max && !past_deadline(o))
        improved |= random_batch(pb, task, o, m, &kr, &cost, x, last, res);
    if (improved)
        hop_rounds(pb, task, o, m, budget, 0, &salt, &cost, x, last, res);
    return 1;
}

/* Solve one n_ctrl (problem already set up in m->pb, free t_f); extra seeds in seeds[0..ns). */
static int solve_n(const swing_task *task, const swing_opt_opts *o, opt_mem *m,
                   double seeds[][SWING_PROBLEM_MAX_NX], int ns, int full, swing_opt_result *res)
{
    swing_problem *pb = m->pb;
    int nrec;
    int k, best, nh = 0, cnext = 0, dense_tried = 0;
    double cost;
    int kr_end = 0;
    double x[SWING_PROBLEM_MAX_NX], xbest[SWING_PROBLEM_MAX_NX], hx[HOMO_TOP][SWING_PROBLEM_MAX_NX], hf[HOMO_TOP];
    swing_sqp_result last;
    cand_pool *cp = m->pool;
    const int limited = pb->tau_mode == SWING_TAU_HARD || pb->vel_mode == SWING_VEL_HULL;
    if (limited && o->starts >= 16 && !past_deadline(o)) {
        /* the relaxed problem (no torque or speed bound) from a quarter of the starts: its best
         * minima, walked to the bounds, join the round below (seeding across limit sets) */
        swing_opt_stats st0;
        const int nrel = o->starts / 4;
        *m->pre = *pb;
        m->pre->tau_mode = SWING_TAU_NONE;
        m->pre->vel_mode = SWING_VEL_NONE;
        for (k = 0; k < nrel; k++) {
            swing_opt_start_point(m->pre, task, o->seed, k, m->rec[k].x);
            m->rec[k].seeded = 0;
        }
        multistart(m->pre, task, o, m, nrel, &st0);
        nh = top_distinct(m, nrel, HOMO_TOP, hx, hf);
    }
    /* the round: seeds (continuation), topology starts and homotopy walks first, then the
     * random starts in batches until the best has been re-found ADAPT_K times (at least
     * ADAPT_MIN of the starts, at most all opts->starts: the cap) */
    nrec = 0;
    for (k = 0; k < ns; k++) {
        memcpy(m->rec[nrec].x, seeds[k], sizeof(double) * (size_t)pb->nx);
        m->rec[nrec++].seeded = 1;
    }
    if (o->starts >= 16)
        for (k = 0; k < NTOPO; k++) {
            topo_start(pb, task, o->seed, k, m->rec[nrec].x);
            m->rec[nrec++].seeded = 0;
        }
    for (k = 0; k < nh; k++) {
        memcpy(m->rec[nrec].x, hx[k], sizeof(double) * (size_t)pb->nx);
        m->rec[nrec++].seeded = 3;
    }
    {
        int lo = 0, kr = 0, batch = o->starts < ADAPT_MIN ? o->starts : ADAPT_MIN;
        for (;;) {
            int refound = 0;
            for (k = 0; k < batch && kr < o->starts; k++, kr++) {
                swing_opt_start_point(pb, task, o->seed, kr, m->rec[nrec].x);
                m->rec[nrec++].seeded = 0;
            }
            best = multistart_range(pb, task, o, m, lo, nrec, &res->stats);
            lo = nrec;
            if (rec_ok(&m->rec[best]))
                for (k = 0; k < nrec; k++)
                    if (rec_ok(&m->rec[k])
                        && m->rec[k].r.f <= m->rec[best].r.f + ADAPT_REL * (1.0 + fabs(m->rec[best].r.f)))
                        refound++;
            res->stats.refound = refound;
            res->stats.random_starts = kr;
            if (kr >= o->starts || refound >= ADAPT_K || past_deadline(o))
                break;
            batch = ADAPT_BATCH;
        }
        kr_end = kr;
    }
    {
        /* rescue: a start that stopped just short of the tolerances (violation a few 1e-8, or
         * out of iterations) below the best converged f is re-solved from where it stopped;
         * without this the round can end "infeasible" beside a feasible optimum */
        int cand[RESCUE], nc = 0, i;
        const double fb = rec_ok(&m->rec[best]) ? m->rec[best].r.f : HUGE_VAL;
        for (k = 0; k < nrec; k++) {
            const start_rec *r = &m->rec[k];
            int pos;
            if (rec_ok(r) || !(r->r.viol <= RESCUE_VIOL) || !isfinite(r->r.f) || !(r->r.f < fb))
                continue;
            for (pos = nc < RESCUE ? nc : RESCUE; pos > 0 && r->r.f < m->rec[cand[pos - 1]].r.f; pos--)
                if (pos < RESCUE)
                    cand[pos] = cand[pos - 1];
            if (pos < RESCUE) {
                cand[pos] = k;
                if (nc < RESCUE)
                    nc++;
            }
        }
        if (nc > 0) {
            const int lo = nrec;
            for (i = 0; i < nc; i++) {
                memcpy(m->rec[nrec].x, m->rec[cand[i]].x, sizeof(m->rec[0].x));
                m->rec[nrec++].seeded = 1;
            }
            const int rs = res->stats.random_starts, rf = res->stats.refound;
            best = multistart_range(pb, task, o, m, lo, nrec, &res->stats);
            res->stats.random_starts = rs;
            res->stats.refound = rf;
            res->stats.n_rescued = nc;
        }
    }
    memcpy(x, m->rec[best].x, sizeof(x));
    last = m->rec[best].r;
    cp->n = 0;
    pool_add(cp, m, nrec);
    cost = rec_cost(m, 0, nrec);
    res->stats.J_before_kicks = res->stats.J_best;
    if (rec_ok(&m->rec[best]) && o->starts >= KICK_TOP * KICK_EACH && !past_deadline(o)) {
        /* basin hopping around the best distinct minima: cheap, from good points, and it finds
         * neighbouring better minima the random starts missed. Not in the continuation's
         * smaller rounds: the transformed copies there (fecb03e) changed the seeds of the next
         * n and made tasks/throw_target.task worse (J 1.1483 -> 1.2872) */
        double top[XFORM_TOP][SWING_PROBLEM_MAX_NX], topf[XFORM_TOP];
        const int ntx = top_distinct(m, nrec, XFORM_TOP, top, topf);
        int nk;
        const int b2 = hop_round(pb, task, o, m, top, ntx, 0, &nk);
        pool_add(cp, m, nk);
        cost += rec_cost(m, 0, nk);
        res->stats.n_kicks = nk;
        if (rec_ok(&m->rec[b2]) && m->rec[b2].r.f < last.f) {
            memcpy(x, m->rec[b2].x, sizeof(x));
            last = m->rec[b2].r;
            best = b2;
            res->stats.J_best = last.effort;
        }
    }
    if (rec_ok(&m->rec[best]) && o->starts >= 2 * REG_MIN_STARTS && !past_deadline(o)) {
        /* torque-regularised round: fresh starts whose pre-phase penalises torque above 1.2x the
         * best's peak (soft, W = SOFT_WEIGHT), then the real problem. Low-torque motions have
         * low effort, and without a bound most starts wander off to big swings (shoulder
         * unconstrained n = 11: median start J 3.7, best 0.31 found by 1 start in 500). */
        swing_verify v;
        swing_opt_stats st3;
        const int nreg = o->starts / 2;
        int b3, j, nclip = 0;
        swing_problem_verify(pb, x, 0, SWING_OPT_VERIFY_PER_SEG, &v);
        *m->pre = *pb;
        m->pre->tau_mode = SWING_TAU_SOFT;
        m->pre->tau_weight = SOFT_WEIGHT;
        for (j = 0; j < 2; j++) {
            double tv = 1.2 * v.tau_peak_Nm[j];
            if (pb->tau_mode == SWING_TAU_HARD && tv >= pb->tau_max_Nm[j] - pb->tau_shrink_Nm) {
                tv = pb->tau_max_Nm[j] - pb->tau_shrink_Nm;
                nclip++;
            }
            m->pre->tau_max_Nm[j] = tv > 1e-6 ? tv : 1e-6;
        }
        /* both thresholds at the bound: the pre-phase is the random starts' own soft phase, the
         * round would only be more random starts, which the adaptive stop has already judged */
        if (nclip < 2) {
            for (k = 0; k < nreg; k++) {
                swing_opt_start_point(pb, task, o->seed, o->starts + k, m->rec[k].x);
                m->rec[k].seeded = 2;
            }
            b3 = multistart(pb, task, o, m, nreg, &st3);
            pool_add(cp, m, nreg);
            cost += rec_cost(m, 0, nreg);
            res->stats.n_regularised = nreg;
            if (rec_ok(&m->rec[b3]) && m->rec[b3].r.f < last.f) {
                memcpy(x, m->rec[b3].x, sizeof(x));
                last = m->rec[b3].r;
                res->stats.J_best = last.effort;
            }
        }
    }
    if (full && o->starts >= KICK_TOP * KICK_EACH)
        explore_more(pb, task, o, m, kr_end, cost, x, &last, res);
    /* finish the best; should it fail snapping or verification, the next distinct minimum
     * from the pool (problem state restored: snapping fixes t_f, refinement grows the grid) */
    *m->pre = *pb;
    memcpy(xbest, x, sizeof(xbest));
    for (;;) {
        const int cand_converged = last.status == SWING_SQP_CONVERGED;
        res->status = last.status;
        res->iters = last.iters;
        res->tf_free_s = pb->tf_free ? x[pb->nx - 1] : pb->tf_fixed_s; /* tf = value: fixed */
        res->J_free = last.effort;
        res->nx_free = pb->nx;
        memcpy(res->x_free, x, sizeof(double) * (size_t)pb->nx);
        res->tf_at_bound = 0;
        if (res->tf_free_s <= task->tf_min_s * (1.0 + 1e-6))
            res->tf_at_bound = -1;
        if (res->tf_free_s >= task->tf_max_s * (1.0 - 1e-6))
            res->tf_at_bound = 1;
        res->ticks_per_seg = 0;
        if (swing_problem_objective_kind(pb) == SWING_OBJ_TIME && res->status == SWING_SQP_CONVERGED) {
            /* minimum time drives the bounds active at every grid point: hold them between the
             * points (refined grid) before t_f is rounded up to the tick grid */
            refine_limits(pb, x, task, o, m, 0, &last, res);
            res->tf_free_s = x[pb->nx - 1];
        }
        if (o->snap_tf) {
            /* a segment is a whole number of ticks: the runtime's spline clock is then exact */
            const double per = (double)pb->nseg / task->tick_hz;
            double N = floor(res->tf_free_s / per + 0.5), P[2][SWING_SPLINE_MAX_CTRL];
            if (swing_problem_objective_kind(pb) == SWING_OBJ_TIME)
                N = ceil(res->tf_free_s / per - 1e-9); /* minimum time: never below the optimum */
            if (N * per > task->tf_max_s)
                N = floor(task->tf_max_s / per);
            if (N * per < task->tf_min_s)
                N = ceil(task->tf_min_s / per);
            if (!pb->tf_free) /* tf = value: the nearest whole tick per segment */
                N = floor(res->tf_free_s / per + 0.5);
            if (N < 1.0 || (pb->tf_free && N * per > task->tf_max_s) || N > 4294967295.0)
                return SWING_STATUS_EINVAL;
            {
                /* the snapped solve from the free optimum; should it stop short (a hull bound can
                 * turn a hair infeasible at the rounded t_f), once more from where it stopped, then
                 * the neighbouring tick counts */
                static const int dN[5] = {0, 1, -1, 2, -2};
                double x0[SWING_PROBLEM_MAX_NX];
                int a;
                const int tf_was_free = pb->tf_free; /* fix_tf below clears it */
                memcpy(x0, x, sizeof(x0));
                swing_problem_expand(pb, x0, P);
                for (a = 0; a < 5; a++) {
                    const double Na = N + dN[a];
                    if (!tf_was_free && a > 0)
                        break; /* tf = value: that t_f and no other */
                    if (Na < 1.0 || (tf_was_free && (Na * per > task->tf_max_s
                                                     || Na * per < task->tf_min_s)))
                        continue;
                    swing_problem_fix_tf(pb, Na * per);
                    swing_problem_pack(pb, P, Na * per, x);
                    run_solver(pb, x, o, &last, m->sqpw[0]);
                    if (last.status != SWING_SQP_CONVERGED && last.viol <= RESCUE_VIOL)
                        run_solver(pb, x, o, &last, m->sqpw[0]);
                    res->ticks_per_seg = (uint32_t)Na;
                    if (last.status == SWING_SQP_CONVERGED)
                        break;
                }
            }
            res->status = last.status;
        }
        /* gridded limits: verify at every tick and densely; refine the grid where violated */
        refine_finish(pb, x, task, o, m, limited, &last, res);
        if (res->status == SWING_SQP_CONVERGED || !limited || past_deadline(o))
            break;
        if (cand_converged && !dense_tried) {
            dense_tried = 1; /* this candidate once more on the dense grid, then the next */
            if (dense_resolve(task, o, m, cnext > 0 ? cp->x[cnext] : xbest, x, &last)) {
                res->stats.n_dense++;
                continue;
            }
        }
        dense_tried = 0;
        if (++cnext >= cp->n)
            break;
        *pb = *m->pre;
        memcpy(x, cp->x[cnext], sizeof(double) * (size_t)pb->nx);
        last = cp->r[cnext];
        res->stats.n_fallback = cnext;
    }
    res->f = swing_problem_objective(pb, x, 0, 0, &res->J);
    res->kkt = last.kkt;
    res->viol = last.viol;
    swing_problem_verify(pb, x, task->tick_hz, SWING_OPT_VERIFY_PER_SEG, &res->verify);
    res->grid_points = pb->npts;
    res->tau_shrink_Nm = pb->tau_shrink_Nm - pb->tau_shrink_base_Nm; /* what refinement added */
    res->taud_shrink_Nm_s = pb->taud_on ? pb->taud_shrink_Nm_s - 1e-7 * fmin(pb->taud_max_Nm_s[0],
                                                                       pb->taud_max_Nm_s[1]) : 0.0;
    copy_out(pb, x, res);
    return SWING_STATUS_OK;
}

/* Seeding across limit sets (issue 11; random cell r07-n12-tau+hull: the default's best grid
 * minimum 66.3 against 47.7, a basin no start of the bounded problem reached): a task with both a
 * hard torque bound and a hull speed bound is first solved with the torque bound only (the
 * default's multi-start and delivery, without continuation: on the 20 torque + hull random cells
 * of seed 1 that reached the same J as with the full default, 19.3 against 23.1 CPU-s side by
 * side) in the caller's work, before the caller carves it; the delivered result joins the
 * bounded task's starts as a seed (seed_from_result), as a sweep's warm start does. One extra
 * solve per such task. Returns 1 when *lr converged. */
static int solve_torque_only(const swing_task *task, const swing_opt_opts *opts, void *work,
                             swing_opt_result *lr)
{
    swing_task tl = *task;
    swing_opt_opts ol = *opts;
    if (task->tau_mode != SWING_TAU_HARD || task->vel_mode != SWING_VEL_HULL)
        return 0;
    tl.vel_mode = SWING_VEL_NONE;
    ol.progress = 0;
    ol.continuation = 0; /* a seed only; the bounded solve runs its own continuation */
    if (swing_opt_memsize(&tl, &ol) > swing_opt_memsize(task, opts)
        || swing_opt_solve(&tl, &ol, work, lr) != SWING_STATUS_OK)
        return 0;
    return lr->status == SWING_SQP_CONVERGED && lr->n_ctrl >= SWING_SPLINE_MIN_CTRL;
}

/* An earlier result r (any n_ctrl) as a start of pb (free t_f): its control points refitted to
 * pb's n_ctrl and boundary conditions, its t_f clamped to the task's range. */
static void seed_from_result(const swing_problem *pb, const swing_task *task,
                             const swing_opt_result *r, double *x)
{
    double P[2][SWING_SPLINE_MAX_CTRL], tf = r->tf_s;
    int j;
    if (tf < task->tf_min_s)
        tf = task->tf_min_s;
    if (tf > task->tf_max_s)
        tf = task->tf_max_s;
    for (j = 0; j < 2; j++)
        swing_spline_refit(r->n_ctrl, r->P[j], pb->n_ctrl, tf, pb->bc[j], P[j]);
    swing_problem_pack(pb, P, tf, x);
}

int swing_opt_solve(const swing_task *task, const swing_opt_opts *opts, void *work,
                    swing_opt_result *res)
{
    swing_opt_result lres; /* solve_torque_only */
    int have_l;
    opt_mem m;
    double seeds[NSEEDS][SWING_PROBLEM_MAX_NX];
    double bestP[NSEEDS][2][SWING_SPLINE_MAX_CTRL], besttf[NSEEDS];
    int bestn[NSEEDS], nb = 0, ns = 0, k, st, i;
    const int n = task->n_ctrl;
    double t0 = now_s();
    if (!work || opts->starts < 1 || opts->starts > MAX_STARTS || task->tick_hz < 1)
        return SWING_STATUS_EINVAL;
#ifndef SWING_HAVE_IPOPT
    if (opts->solver == SWING_OPT_IPOPT)
        return SWING_STATUS_EINVAL;
#endif
    have_l = solve_torque_only(task, opts, work, &lres);
    carve(task, opts, work, &m);
    memset(res, 0, sizeof(*res));
    /* continuation: every smaller spline first (k = 5 .. n-1, opts->starts each, seeded from
     * all smaller ones), and their optima, refitted to n points, join the starts.
     * The refit is exact when (k-3) divides (n-3) (knot refinement), so J(n) <= J(k) whenever the
     * splines nest; otherwise it is a least-squares fit, still a good start: without it J(n) was
     * not even monotone in n (throw: J(12) = 1.65 > J(9) = 0.49). A smaller spline is a cheaper
     * round with fewer basins, and a basin found there reaches n through its seeds: each level
     * passes on its CONT_TOP lowest distinct minima (the delivered one and the next of its pool),
     * not only its best (one seed made tasks/throw_target.task J 1.1483 -> 1.2872; the variants
     * and their random-bench figures: docs/history.md, "the continuation levels"). */
    if (opts->continuation)
        for (k = SWING_SPLINE_MIN_CTRL; k < n && nb < NSEEDS && !past_deadline(opts); k++) {
            swing_opt_result sub;
            swing_task tk = *task;
            swing_opt_opts o2 = *opts;
            tk.n_ctrl = k;
            o2.snap_tf = 0;
            o2.progress = 0;
            o2.starts = opts->starts;
            if (swing_problem_init(m.pb, &tk, k) != SWING_STATUS_OK)
                continue; /* too few points for the fixed end quantities (smooth ends) */
            ns = 0;
            for (i = 0; i < nb; i++)
                if (ns < NSEEDS) {
                    double P[2][SWING_SPLINE_MAX_CTRL];
                    int j;
                    for (j = 0; j < 2; j++)
                        swing_spline_refit(bestn[i], bestP[i][j], k, besttf[i], m.pb->bc[j], P[j]);
                    swing_problem_pack(m.pb, P, besttf[i], seeds[ns++]);
                }
            st = solve_n(&tk, &o2, &m, seeds, ns, 0, &sub);
            if (st != SWING_STATUS_OK)
                return st;
            if (sub.status == SWING_SQP_CONVERGED) {
                memcpy(bestP[nb], sub.P, sizeof(sub.P));
                besttf[nb] = sub.tf_s;
                bestn[nb] = k;
                nb++;
                /* the level's next distinct minima too (its pool, lowest f first, without the
                 * entry delivered: 0, or the fallback taken), while the later levels keep a
                 * seed each */
                int extra = 0;
                for (i = 0; i < m.pool->n && extra < CONT_TOP - 1 && nb + (n - 1 - k) < NSEEDS;
                     i++) {
                    if (i == sub.stats.n_fallback)
                        continue;
                    besttf[nb] = swing_problem_expand(m.pb, m.pool->x[i], bestP[nb]);
                    bestn[nb] = k;
                    nb++;
                    extra++;
                }
            }
        }
    if (swing_problem_init(m.pb, task, n) != SWING_STATUS_OK)
        return SWING_STATUS_EINVAL;
    ns = 0;
    for (i = 0; i < nb && ns < NSEEDS; i++) {
        double P[2][SWING_SPLINE_MAX_CTRL];
        int j;
        for (j = 0; j < 2; j++)
            swing_spline_refit(bestn[i], bestP[i][j], n, besttf[i], m.pb->bc[j], P[j]);
        swing_problem_pack(m.pb, P, besttf[i], seeds[ns++]);
    }
    if (opts->warm && opts->warm->n_ctrl >= SWING_SPLINE_MIN_CTRL && ns < NSEEDS)
        seed_from_result(m.pb, task, opts->warm, seeds[ns++]); /* a sweep's neighbour */
    if (have_l && ns < NSEEDS)
        seed_from_result(m.pb, task, &lres, seeds[ns++]);
    st = solve_n(task, opts, &m, seeds, ns, 1, res);
    if (st != SWING_STATUS_OK)
        return st;
    res->n_ctrl = n;
    swing_opt_baseline(task, &res->baseline_J, &res->baseline_tf_s);
    res->time_s = now_s() - t0;
    snprintf(res->solver_name, sizeof(res->solver_name), "%s",
             opts->solver == SWING_OPT_IPOPT ? "ipopt" : "builtin");
    return SWING_STATUS_OK;
}

/* Deliver from a given point (issue 11: bench_random's references must pass the same delivery
 * checks as the default's output). x0 (a decision vector of swing_problem_init(task), free t_f)
 * is solved as a seeded start next to start 0 (the cubic fit; opts->starts is taken as 1: no
 * relaxed round, topology starts, kicks or regularised round, no continuation), and the best goes
 * through solve_n's own finish: t_f snapped, verified at every tick and densely, the grid refined
 * where violated, the other converged minimum as the fallback. work: swing_opt_memsize(task,
 * opts) bytes. Returns as swing_opt_solve. */
int swing_opt_deliver_from(const swing_task *task, const swing_opt_opts *opts, const double *x0,
                           void *work, swing_opt_result *res)
{
    opt_mem m;
    swing_opt_opts o = *opts;
    double seeds[1][SWING_PROBLEM_MAX_NX];
    double t0 = now_s();
    int st;
    if (!work || !x0 || opts->starts < 1 || opts->starts > MAX_STARTS || task->tick_hz < 1)
        return SWING_STATUS_EINVAL;
#ifndef SWING_HAVE_IPOPT
    if (opts->solver == SWING_OPT_IPOPT)
        return SWING_STATUS_EINVAL;
#endif
    o.starts = 1; /* fewer records than opts asked memory for */
    o.continuation = 0;
    o.warm = 0;
    carve(task, &o, work, &m);
    memset(res, 0, sizeof(*res));
    if (swing_problem_init(m.pb, task, task->n_ctrl) != SWING_STATUS_OK)
        return SWING_STATUS_EINVAL;
    memcpy(seeds[0], x0, sizeof(double) * (size_t)m.pb->nx);
    st = solve_n(task, &o, &m, seeds, 1, 0, res);
    if (st != SWING_STATUS_OK)
        return st;
    res->n_ctrl = task->n_ctrl;
    swing_opt_baseline(task, &res->baseline_J, &res->baseline_tf_s);
    res->time_s = now_s() - t0;
    snprintf(res->solver_name, sizeof(res->solver_name), "%s",
             o.solver == SWING_OPT_IPOPT ? "ipopt" : "builtin");
    return SWING_STATUS_OK;
}
