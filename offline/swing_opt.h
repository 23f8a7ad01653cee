/* swing_opt.h - the optimisation driver: deterministic multi-start SQP, continuation from all
 * smaller splines, t_f snapped to the tick grid, hard torque limits verified at every runtime
 * tick and on a dense grid (with grid refinement), and the cubic-polynomial baseline. */
#ifndef SWING_OPT_H
#define SWING_OPT_H

#include <stddef.h>
#include <stdint.h>
#include "swing_problem.h"
#include "swing_sqp.h"
#include "swing_task.h"

#define SWING_OPT_EXTRA_PTS 512      /* refinement may add this many torque-grid points */
#define SWING_OPT_VERIFY_PER_SEG 64  /* dense verification grid, points per segment (>= 50) */

typedef enum swing_opt_solver {
    SWING_OPT_BUILTIN = 0,
    SWING_OPT_IPOPT = 1              /* only when built with Ipopt (swing_opt_have_ipopt) */
} swing_opt_solver;

typedef struct swing_opt_opts {
    int starts;                  /* multi-start count (task->starts by default) */
    unsigned long seed;          /* task->seed by default */
    int threads;                 /* worker threads (result does not depend on it) */
    int continuation;            /* 1: also solve every smaller spline (a quarter of the starts
                                    each) and start from their refitted optima (default 1) */
    int snap_tf;                 /* 1: snap t_f so a segment is a whole number of ticks (1) */
    int solver;                  /* swing_opt_solver */
    swing_sqp_opts sqp;
    /* warm start (a sweep's neighbouring value, issue 13): this earlier result, refitted to
     * the task's n_ctrl and boundary states, joins the starts; NULL: none */
    const struct swing_opt_result *warm;
    /* progress: called with (done, total) after each start, from worker threads under a lock */
    void (*progress)(void *ctx, int done, int total);
    void *progress_ctx;
    /* time-limit hook (issue 10, --time-limit): 0 = none; else a swing_opt_now_s() time after
     * which no further start begins (checked in ms_worker before each start; the first start
     * of every multi-start round always runs, so there is a best point). Skipped starts count
     * in stats.n_cut; the solve then finishes with the best point so far. */
    double deadline_s;
} swing_opt_opts;

typedef struct swing_opt_stats {
    int starts, n_converged;     /* starts run, starts that converged feasibly */
    int n_within_1pct;           /* converged starts with J <= 1.01 J_best */
    double J_best, J_median, J_worst;  /* over converged starts */
    double t_start_median_s;     /* median wall time of one start */
    int n_kicks;                 /* basin-hopping re-solves around the best minima */
    int n_regularised;           /* starts of the torque-regularised round */
    double J_before_kicks;       /* J_best of the random starts alone */
    int n_cut;                   /* starts of the random round skipped at opts.deadline_s */
    int random_starts;           /* random starts run (adaptive: stops once the best minimum
                                    was found ADAPT_K times, at most opts.starts) */
    int n_rescued;               /* near-feasible unconverged ends re-solved (rescue) */
    int n_fallback;              /* 0, or which next-best minimum was delivered instead */
    int n_dense;                 /* finishes re-tried on the dense torque grid (DENSE_MULT) */
    int n_resoft;                /* refinements re-done with a soft phase first (REFINE_LOSS) */
    int refound;                 /* how many starts of the round ended in the best minimum */
} swing_opt_stats;

typedef struct swing_opt_result {
    int status;                  /* swing_sqp_status of the final solve */
    int n_ctrl;
    double P[2][SWING_SPLINE_MAX_CTRL];  /* control points [rad], joint x point */
    double tf_s;                 /* final time (snapped when snap_tf) */
    double tf_free_s;            /* t_f of the best free-t_f solution, before snapping */
    double J_free;               /* its effort (splines nest: J_free(n) <= J_free(k) whenever
                                    (n-3) is a multiple of (k-3), with continuation on) */
    int tf_at_bound;             /* the free-t_f optimum sits on a bound: -1 tf_min, +1 tf_max */
    uint32_t ticks_per_seg;      /* tf_s = ticks_per_seg * (n_ctrl - 3) / tick_hz */
    double J;                    /* effort 1/2 int |tau|^2 dt [N^2 m^2 s] */
    double f;                    /* objective (effort + soft penalty) */
    int iters;                   /* SQP iterations of the best start */
    double kkt, viol;
    swing_verify verify;         /* limits at every tick and SWING_OPT_VERIFY_PER_SEG per seg */
    int refine_rounds, grid_points;
    double tau_shrink_Nm;        /* tightening beyond the 1e-7 tau_max solver margin (0 if none) */
    double taud_shrink_Nm_s;     /* the same for the torque-rate bound */
    swing_opt_stats stats;
    double baseline_J, baseline_tf_s;  /* best cubic polynomial (report Fig. 3.3) */
    double time_s;               /* wall time of the whole solve */
    char solver_name[16];
    int nx_free;                 /* the best free-t_f point (J_free) as a decision vector of */
    double x_free[SWING_PROBLEM_MAX_NX]; /* swing_problem_init(task), before snapping */
} swing_opt_result;

void swing_opt_defaults(const swing_task *task, swing_opt_opts *opts);

/* Bytes of workspace swing_opt_solve needs for this task and options. */
size_t swing_opt_memsize(const swing_task *task, const swing_opt_opts *opts);

/* Solve the task. work: swing_opt_memsize bytes (aligned for double). Returns OK (result
 * filled; check result->status for the solver outcome), EINVAL (bad task / options / tick rate
 * too low for the spline) or ENOMEM. */
int swing_opt_solve(const swing_task *task, const swing_opt_opts *opts, void *work,
                    swing_opt_result *res);

/* Deliver from x0 (free-t_f decision vector of swing_problem_init(task)): one round of x0 and
 * start 0, then the same finish as swing_opt_solve (snap, per-tick + dense verification, grid
 * refinement, fallback). For references that must pass the default's delivery checks. */
int swing_opt_deliver_from(const swing_task *task, const swing_opt_opts *opts, const double *x0,
                           void *work, swing_opt_result *res);

/* The cubic-polynomial baseline: J of the cubic meeting the boundary states for a given t_f,
 * and its minimum over [tf_min, tf_max] (scan + golden section). */
double swing_opt_cubic_effort(const swing_task *task, double tf_s);
void swing_opt_baseline(const swing_task *task, double *J_best, double *tf_best_s);

/* Starting point number k of the multi-start (k = 0: the report's cubic fit at tf_guess). */
void swing_opt_start_point(const swing_problem *pb, const swing_task *task, unsigned long seed,
                           int k, double *x);

int swing_opt_have_ipopt(void);

/* Monotonic clock [s] of the time-limit hook (opts.deadline_s). */
double swing_opt_now_s(void);

#endif
