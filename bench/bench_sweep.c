/* bench_sweep.c - how much more control points can buy (make bench-sweep, issue 11 item 4): the
 * shoulder task, unconstrained and as shipped (|tau| <= 2, hull |qd| <= 5), default multi-start
 * at n_ctrl = 6 .. 32, next to a fine reference computed here: the best n = 32 optimum refined
 * exactly to n = 61 points (knot insertion: (61-3) = 2 (32-3), so J(61) <= J(32) before any
 * solve) and re-optimised there by both backends (built-in SQP and, when present, Ipopt with the
 * exact Hessian); the lower one is the reference. The runtime takes at most 32 points; 61 is
 * only a yardstick for the continuous-time optimum in that basin. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "swing_opt.h"
#include "swing_sqp.h"
#include "swing_status.h"
#include "swing_task.h"
#ifdef SWING_HAVE_IPOPT
#include "swing_ipopt.h"
#endif

#define N_FINE 61

static const int ns[] = {6, 8, 10, 12, 16, 20, 24, 28, 32};
#define NN ((int)(sizeof(ns) / sizeof(ns[0])))

static swing_problem pb32, pbf;

int main(int argc, char **argv)
{
    int lim, i, threads = 2;
    FILE *md = 0;
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "-o") && i + 1 < argc) {
            md = fopen(argv[++i], "w");
            if (!md) {
                fprintf(stderr, "bench_sweep: cannot write %s\n", argv[i]);
                return 3;
            }
        } else if (!strcmp(argv[i], "--threads") && i + 1 < argc)
            threads = atoi(argv[++i]);
        else {
            printf("usage: bench_sweep [-o MD] [--threads T]\n");
            return 1;
        }
    }
    printf("## J(n) against a fine reference (`make bench-sweep`)\n\n"
           "Shoulder task, t_f in [0.1, 30] s, default multi-start (continuation, %d threads). "
           "Reference: the n = 32 optimum refined exactly to n = %d and re-optimised "
           "(lower of the built-in SQP and Ipopt, exact Hessian). gap = J(n) / J_ref - 1.\n\n",
           threads, N_FINE);
    for (lim = 0; lim < 2; lim++) {
        swing_task t;
        swing_task_error err;
        swing_opt_opts o;
        static swing_opt_result r;
        double J[NN], tf[NN], ts[NN], Jref = HUGE_VAL, tfref = 0.0, Jfine0 = 0.0;
        double x32[SWING_PROBLEM_MAX_NX], xf[SWING_PROBLEM_MAX_NX], x[SWING_PROBLEM_MAX_NX];
        double P32[2][SWING_SPLINE_MAX_CTRL], Pf[2][SWING_SPLINE_MAX_CTRL], tf32;
        const char *how = "none";
        int have32 = 0, j, it_b = 0;
        swing_sqp_opts so;
        swing_sqp_result sr;
        void *w;
        if (swing_task_load("tasks/shoulder.task", &t, &err) != SWING_STATUS_OK) {
            fprintf(stderr, "bench_sweep: %s:%d: %s (run from the repository root)\n", err.file,
                    err.line, err.msg);
            return 2;
        }
        t.tf_min_s = 0.1;
        t.tf_max_s = 30.0;
        if (lim == 0) {
            t.tau_mode = SWING_TAU_NONE;
            t.vel_mode = SWING_VEL_NONE;
        }
        for (i = 0; i < NN; i++) {
            t.n_ctrl = ns[i];
            swing_opt_defaults(&t, &o);
            o.threads = threads;
            o.snap_tf = 0;
            w = malloc(swing_opt_memsize(&t, &o));
            J[i] = (double)NAN;
            tf[i] = ts[i] = 0.0;
            if (w && swing_opt_solve(&t, &o, w, &r) == SWING_STATUS_OK && r.stats.n_converged > 0) {
                J[i] = r.J_free;
                tf[i] = r.tf_free_s;
                ts[i] = r.time_s;
                if (ns[i] == 32) {
                    memcpy(x32, r.x_free, sizeof(x32));
                    have32 = 1;
                }
            }
            free(w);
            fprintf(stderr, "bench-sweep: %s n=%d J %.6g (%.1f s)\n", lim ? "limited" : "free",
                    ns[i], J[i], ts[i]);
        }
        if (have32) {
            t.n_ctrl = 32;
            swing_problem_init(&pb32, &t, 32);
            t.n_ctrl = N_FINE;
            swing_problem_init(&pbf, &t, N_FINE);
            tf32 = swing_problem_expand(&pb32, x32, P32);
            for (j = 0; j < 2; j++)
                swing_spline_refit(32, P32[j], N_FINE, tf32, pbf.bc[j], Pf[j]);
            swing_problem_pack(&pbf, Pf, tf32, xf);
            swing_problem_objective(&pbf, xf, 0, 0, &Jfine0);
            swing_sqp_defaults(&so);
            so.max_iter = 500;
            w = malloc(swing_sqp_memsize(&pbf));
            memcpy(x, xf, sizeof(x));
            if (w && swing_sqp_solve(&pbf, x, &so, &sr, w) == SWING_SQP_CONVERGED) {
                Jref = sr.effort;
                tfref = x[pbf.nx - 1];
                how = "builtin";
                it_b = sr.iters;
            }
            free(w);
#ifdef SWING_HAVE_IPOPT
            memcpy(x, xf, sizeof(x));
            if (swing_ipopt_solve(&pbf, x, &so, &sr) == SWING_SQP_CONVERGED && sr.effort < Jref) {
                Jref = sr.effort;
                tfref = x[pbf.nx - 1];
                how = "ipopt";
            }
#endif
        }
        printf("### %s\n\n", lim ? "shoulder as shipped: |tau| <= 2, hull |qd| <= 5"
                                 : "shoulder unconstrained");
        printf("| n | J(n) | t_f [s] | gap to reference | solve [s] |\n|---|---|---|---|---|\n");
        for (i = 0; i < NN; i++)
            printf("| %d | %.6g | %.3f | %+.2f %% | %.2f |\n", ns[i], J[i], tf[i],
                   100.0 * (J[i] / Jref - 1.0), ts[i]);
        printf("| %d (reference) | %.6g | %.3f | - | - |\n\n", N_FINE, Jref, tfref);
        printf("Reference: n = 32 optimum refined to %d points gives J = %.6g unchanged "
               "(exact refinement), re-optimised to %.6g (%s%s%d builtin iterations).\n\n",
               N_FINE, Jfine0, Jref, how, it_b ? ", " : ", ", it_b);
        if (md) {
            fprintf(md, "### %s\n\n| n | J(n) | t_f [s] | gap | solve [s] |\n|---|---|---|---|---|\n",
                    lim ? "shoulder |tau|<=2, hull |qd|<=5" : "shoulder unconstrained");
            for (i = 0; i < NN; i++)
                fprintf(md, "| %d | %.6g | %.3f | %+.2f %% | %.2f |\n", ns[i], J[i], tf[i],
                        100.0 * (J[i] / Jref - 1.0), ts[i]);
            fprintf(md, "| %d (ref) | %.6g | %.3f | - | - |\n\n", N_FINE, Jref, tfref);
        }
    }
    if (md)
        fclose(md);
    return 0;
}
