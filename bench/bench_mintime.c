/* bench_mintime.c - the time objective against an independent check (make bench-mintime):
 * objective = time gives t_f* (free t_f, grid refined, before rounding to the tick grid); the
 * check never uses the time objective: it asks, for fixed durations T, whether a trajectory
 * meeting every bound exists (objective effort, t_f fixed at T, multi-start, verified at every
 * tick and 64 points per segment), scans T over [0.6, 1.6] t_f* and bisects the first
 * infeasible -> feasible step to 1e-5 relative. Target (issue 13): |t_bf - t_f*| <= 1e-3 t_f*.
 * Usage: bench_mintime TASK_FILE [--n-ctrl N] [--starts S]; the task must set objective = time. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "swing_opt.h"
#include "swing_status.h"
#include "swing_task.h"

static int starts_opt = 32;

static int solve(const swing_task *t, int snap, swing_opt_result *r)
{
    swing_opt_opts o;
    void *w;
    int st;
    swing_opt_defaults(t, &o);
    o.starts = starts_opt;
    o.snap_tf = snap;
    w = malloc(swing_opt_memsize(t, &o));
    if (!w)
        return SWING_STATUS_ENOMEM;
    st = swing_opt_solve(t, &o, w, r);
    free(w);
    return st;
}

/* Every bound of the task held (verified densely and at every tick) by a converged solve. */
static int feasible_at(const swing_task *t0, double T)
{
    swing_task t = *t0;
    swing_opt_result r;
    t.objective = SWING_OBJ_EFFORT;
    t.tf_guess_s = t.tf_min_s = t.tf_max_s = T;
    if (solve(&t, 0, &r) != SWING_STATUS_OK || r.status != SWING_SQP_CONVERGED)
        return 0;
    if (t.tau_mode == SWING_TAU_HARD && r.verify.tau_margin_Nm < 0.0)
        return 0;
    if (t.vel_mode != SWING_VEL_NONE && r.verify.qd_margin_rad_s < -1e-9)
        return 0;
    if (t.taud_max_Nm_s[0] > 0 && r.verify.taud_margin_Nm_s < 0.0)
        return 0;
    return 1;
}

int main(int argc, char **argv)
{
    swing_task t;
    swing_task_error err;
    swing_opt_result r;
    double tstar, lo = 0, hi = 0, prev = 0;
    int i, n_ctrl = 0, k, nscan = 21, found = 0, prev_ok = 0;
    if (argc < 2) {
        fprintf(stderr, "usage: bench_mintime TASK_FILE [--n-ctrl N] [--starts S]\n");
        return 1;
    }
    for (i = 2; i + 1 < argc; i += 2) {
        if (!strcmp(argv[i], "--n-ctrl"))
            n_ctrl = atoi(argv[i + 1]);
        else if (!strcmp(argv[i], "--starts"))
            starts_opt = atoi(argv[i + 1]);
    }
    if (swing_task_load(argv[1], &t, &err) != SWING_STATUS_OK) {
        fprintf(stderr, "%s:%d: %s: %s\n", err.file, err.line, err.key, err.msg);
        return 2;
    }
    if (n_ctrl)
        t.n_ctrl = n_ctrl;
    if (t.objective != SWING_OBJ_TIME) {
        fprintf(stderr, "bench_mintime: %s: expected objective = time\n", argv[1]);
        return 2;
    }
    if (solve(&t, 0, &r) != SWING_STATUS_OK || r.status != SWING_SQP_CONVERGED) {
        fprintf(stderr, "bench_mintime: the time objective did not converge\n");
        return 4;
    }
    tstar = r.tf_free_s;
    printf("task %s, n_ctrl %d, %d starts: time objective t_f* = %.7g s (J there %.6g)\n",
           t.name, t.n_ctrl, starts_opt, tstar, r.J);
    printf("scan of fixed-t_f feasibility (objective effort, t_f fixed):\n");
    for (k = 0; k < nscan; k++) {
        const double T = tstar * (0.6 + 1.0 * k / (nscan - 1));
        const int ok = feasible_at(&t, T);
        printf("  T = %.6g s: %s\n", T, ok ? "feasible" : "infeasible");
        if (ok && !prev_ok && k > 0 && !found) {
            lo = prev;
            hi = T;
            found = 1;
        }
        prev = T;
        prev_ok = ok;
    }
    if (!found) {
        printf("no infeasible -> feasible step in the scan\n");
        return 4;
    }
    while (hi - lo > 1e-5 * hi) {
        const double mid = 0.5 * (lo + hi);
        if (feasible_at(&t, mid))
            hi = mid;
        else
            lo = mid;
    }
    printf("brute force: shortest feasible fixed t_f = %.7g s (bracket %.7g..%.7g)\n", hi, lo, hi);
    printf("time objective %.7g s vs brute force %.7g s: relative difference %.2e (target "
           "<= 1e-3): %s\n", tstar, hi, fabs(tstar - hi) / hi,
           fabs(tstar - hi) <= 1e-3 * hi ? "PASS" : "FAIL");
    return fabs(tstar - hi) <= 1e-3 * hi ? 0 : 4;
}
