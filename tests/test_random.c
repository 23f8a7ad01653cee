/* test_random.c - the randomised task cells of make bench-random against their committed deep
 * reference (bench/random_ref.txt): every stored reference point is real (its J and feasibility
 * re-evaluated here), and the default multi-start reaches the reference on a handful of cells
 * (the first FAST_CELLS, n = 6 and 8: seconds, not the bench's minutes). */
#include <stdlib.h>
#include <string.h>
#include "../bench/random_cells.h"
#include "swing_opt.h"
#include "swing_status.h"
#include "swing_test.h"

#define REF_PATH "bench/random_ref.txt"
#define REF_J_REL_TOL 1e-9      /* a stored point re-evaluates to its stored J */
#define REF_VIOL_TOL 1e-7       /* and is feasible (relative constraint rows) */
#define DEFAULT_REL_TOL 1e-3    /* issue 11: the default within 1.001 x the reference */
#define FAST_CELLS 6            /* cells 0..5: two triples, n = 6 and n = 8 */

static rc_set set;

static void reference_points_should_be_real(void)
{
    int i, nref = 0;
    CHECK_INT(rc_read(&set, REF_PATH), 0);
    CHECK(set.ncells >= 60);
    for (i = 0; i < set.ncells; i++) {
        const rc_cell *c = &set.c[i];
        double J = 0.0, v = 1.0;
        CHECK_INT(c->idx, i);
        CHECK_INT(c->n, rc_n_of(i));
        CHECK_INT(c->lim, i % 3);
        if (!c->have_ref)
            continue;
        nref++;
        CHECK(rc_eval(set.seed, c, c->x_ref, &J, &v));
        CHECK_NEAR(J, c->J_ref, REF_J_REL_TOL * c->J_ref);
        CHECK(v <= REF_VIOL_TOL);
    }
    CHECK(nref >= set.ncells * 9 / 10); /* the cells are meant to be feasible */
    printf("  %d cells, %d with a reference point, all re-evaluated\n", set.ncells, nref);
}

static void default_should_reach_the_reference_on_small_cells(void)
{
    int i;
    for (i = 0; i < FAST_CELLS && i < set.ncells; i++) {
        const rc_cell *c = &set.c[i];
        swing_task t;
        swing_opt_opts o;
        static swing_opt_result r;
        void *w;
        rc_task(set.seed, c, &t);
        swing_opt_defaults(&t, &o);
        w = malloc(swing_opt_memsize(&t, &o));
        CHECK(w != 0);
        if (!w)
            return;
        CHECK_INT(swing_opt_solve(&t, &o, w, &r), SWING_STATUS_OK);
        free(w);
        if (!c->have_ref)
            continue;
        CHECK_INT(r.status, SWING_SQP_CONVERGED);
        CHECK(r.J_free <= c->J_ref * (1.0 + DEFAULT_REL_TOL));
        printf("  %-18s J_default %.6g  J_ref %.6g  ratio %.6f  %.2f s\n", c->name, r.J_free,
               c->J_ref, r.J_free / c->J_ref, r.time_s);
    }
}

/* Cell 25 (r08-n6-tau, n = 6): the best grid minimum violates the torque bound between the grid
 * points by 9 % and its refined solves fail; the default must still deliver a verified motion
 * (the next distinct minimum, finished instead), not "infeasible". */
#define FALLBACK_CELL 25
static void default_should_deliver_when_the_best_minimum_fails_verification(void)
{
    const rc_cell *c;
    swing_task t;
    swing_opt_opts o;
    static swing_opt_result r;
    void *w;
    if (set.ncells <= FALLBACK_CELL)
        return;
    c = &set.c[FALLBACK_CELL];
    rc_task(set.seed, c, &t);
    swing_opt_defaults(&t, &o);
    w = malloc(swing_opt_memsize(&t, &o));
    CHECK(w != 0);
    if (!w)
        return;
    CHECK_INT(swing_opt_solve(&t, &o, w, &r), SWING_STATUS_OK);
    free(w);
    CHECK_INT(r.status, SWING_SQP_CONVERGED);
    CHECK(r.verify.tau_margin_Nm >= 0.0);
    CHECK(r.stats.n_fallback >= 1);
    printf("  %-18s delivered J %.6g (free %.6g, minimum %d of the pool), margin %.4f N m\n",
           c->name, r.J, r.J_free, r.stats.n_fallback + 1, r.verify.tau_margin_Nm);
}

int main(void)
{
    RUN(reference_points_should_be_real);
    RUN(default_should_reach_the_reference_on_small_cells);
    RUN(default_should_deliver_when_the_best_minimum_fails_verification);
    return TEST_SUMMARY();
}
