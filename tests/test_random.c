/* test_random.c - the randomised task cells of make bench-random against their committed deep
 * reference (bench/random_ref.txt): every stored reference point is real and deliverable (its J
 * re-evaluated, and it passes the default's delivery checks: t_f snapped to whole ticks per
 * segment, the bounds held at every tick and densely), the delivery path turns a grid-only
 * free-t_f point into a deliverable one, and the default's delivered J reaches the reference
 * on a handful of cells (the first FAST_CELLS, n = 6 and 8: seconds, not the bench's minutes). */
#include <stdlib.h>
#include <string.h>
#include "../bench/random_cells.h"
#include "swing_opt.h"
#include "swing_sqp.h"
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
        {
            double J2, mg;
            const char *why = "";
            const int ok = rc_deliverable(set.seed, c, c->x_ref, c->nx, &J2, &mg, &why);
            if (!ok)
                printf("  %s: %s (margin %.3g N m)\n", c->name, why, mg);
            CHECK(ok);
        }
    }
    CHECK(nref >= set.ncells * 9 / 10); /* the cells are meant to be feasible */
    printf("  %d cells, %d with a reference point, all re-evaluated and deliverable\n",
           set.ncells, nref);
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
        CHECK(r.J <= c->J_ref * (1.0 + DEFAULT_REL_TOL)); /* delivered against delivered */
        printf("  %-18s J_default %.6g  J_ref %.6g  ratio %.6f  %.2f s\n", c->name, r.J,
               c->J_ref, r.J / c->J_ref, r.time_s);
    }
}

/* swing_opt_deliver_from: from a torque-bounded cell's free-t_f grid minimum (not deliverable as
 * is: t_f between whole ticks per segment), the default's finish gives a point that passes the
 * delivery checks, at an effort within DEFAULT_REL_TOL of the stored reference. */
#define DELIVER_CELL 1
static void delivery_path_should_make_a_grid_minimum_deliverable(void)
{
    static swing_problem pb;
    const rc_cell *c;
    swing_task t;
    swing_opt_opts o;
    swing_sqp_opts so;
    swing_sqp_result sr;
    static swing_opt_result r;
    double x[SWING_PROBLEM_MAX_NX], xd[SWING_PROBLEM_MAX_NX], J, mg;
    void *w;
    if (set.ncells <= DELIVER_CELL || !set.c[DELIVER_CELL].have_ref)
        return;
    c = &set.c[DELIVER_CELL];
    rc_task(set.seed, c, &t);
    CHECK_INT(swing_problem_init(&pb, &t, c->n), SWING_STATUS_OK);
    memcpy(x, c->x_ref, sizeof(x));
    swing_sqp_defaults(&so);
    w = malloc(swing_sqp_memsize(&pb));
    CHECK(w != 0);
    if (!w)
        return;
    CHECK_INT(swing_sqp_solve(&pb, x, &so, &sr, w), SWING_STATUS_OK);
    free(w);
    CHECK_INT(sr.status, SWING_SQP_CONVERGED);
    CHECK(!rc_deliverable(set.seed, c, x, pb.nx, &J, &mg, 0)); /* free t_f: not snapped */
    swing_opt_defaults(&t, &o);
    w = malloc(swing_opt_memsize(&t, &o));
    CHECK(w != 0);
    if (!w)
        return;
    CHECK_INT(swing_opt_deliver_from(&t, &o, x, w, &r), SWING_STATUS_OK);
    free(w);
    CHECK_INT(r.status, SWING_SQP_CONVERGED);
    swing_problem_pack(&pb, r.P, r.tf_s, xd);
    CHECK(rc_deliverable(set.seed, c, xd, pb.nx, &J, &mg, 0));
    CHECK_NEAR(J, r.J, 1e-9 * r.J);
    CHECK(J <= c->J_ref * (1.0 + DEFAULT_REL_TOL));
    printf("  %-18s grid minimum J %.6g at t_f %.6f s -> delivered J %.6g at %.6f s, margin "
           "%.3g N m\n", c->name, sr.effort, x[pb.nx - 1], J, r.tf_s, mg);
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

/* Cell c solved by the default at 2 threads into r and at 1 into r1 (the same bytes expected);
 * returns 0 (a failed check) if the workspace or a solve failed. */
static int solve_at_1_and_2_threads(const rc_cell *c, swing_opt_result *r, swing_opt_result *r1)
{
    swing_task t;
    swing_opt_opts o;
    void *w;
    int ok;
    rc_task(set.seed, c, &t);
    swing_opt_defaults(&t, &o);
    o.threads = 2;
    w = malloc(swing_opt_memsize(&t, &o));
    CHECK(w != 0);
    if (!w)
        return 0;
    ok = swing_opt_solve(&t, &o, w, r) == SWING_STATUS_OK;
    o.threads = 1;
    ok = (swing_opt_solve(&t, &o, w, r1) == SWING_STATUS_OK) && ok;
    free(w);
    CHECK(ok);
    return ok;
}

/* Cell 17 (r05-n8-tau+hull, n = 8): the default finds one grid minimum, whose torque between the
 * 10 points per segment is over the bound and whose refined solves fail, and no other minimum to
 * fall back to; re-solved on the 4x denser torque grid (dense_resolve) it must deliver, at the
 * reference, with the same bytes at 1 and 2 threads. */
#define DENSE_CELL 17
static void default_should_redeliver_a_failed_minimum_on_a_denser_grid(void)
{
    const rc_cell *c;
    static swing_opt_result r, r1;
    if (set.ncells <= DENSE_CELL)
        return;
    c = &set.c[DENSE_CELL];
    if (!solve_at_1_and_2_threads(c, &r, &r1))
        return;
    CHECK_INT(r.status, SWING_SQP_CONVERGED);
    CHECK(r.stats.n_dense >= 1);
    CHECK(r.verify.tau_margin_Nm >= 0.0);
    CHECK(c->have_ref && r.J <= c->J_ref * (1.0 + DEFAULT_REL_TOL));
    CHECK(memcmp(r.P, r1.P, sizeof(r.P)) == 0 && r.tf_s == r1.tf_s);
    printf("  %-18s delivered J %.6g (free %.6g, %d dense re-deliveries), reference %.6g\n",
           c->name, r.J, r.J_free, r.stats.n_dense, c->J_ref);
}

/* Cell 21 (r07-n12-free, n = 12): the round and its kicks end 2.2 % above the reference, whose
 * motion differs in one joint-2 control point (2.3 rad); the exploration after the round (its
 * hop rounds' local kicks, within the work budget of a cheap task) must reach the reference, with
 * the same bytes at 1 and 2 threads (the budget counts iterations, not time). */
#define EXPLORE_CELL 21
static void default_should_explore_a_cheap_task_to_its_reference(void)
{
    const rc_cell *c;
    static swing_opt_result r, r1;
    if (set.ncells <= EXPLORE_CELL || !set.c[EXPLORE_CELL].have_ref)
        return;
    c = &set.c[EXPLORE_CELL];
    if (!solve_at_1_and_2_threads(c, &r, &r1))
        return;
    CHECK_INT(r.status, SWING_SQP_CONVERGED);
    CHECK(r.J <= c->J_ref * (1.0 + DEFAULT_REL_TOL));
    CHECK(memcmp(r.P, r1.P, sizeof(r.P)) == 0 && r.tf_s == r1.tf_s);
    CHECK_INT(r.stats.starts, r1.stats.starts);
    CHECK_INT(r.stats.n_kicks, r1.stats.n_kicks);
    printf("  %-18s delivered J %.6g, reference %.6g (%d random starts, %d kicks), %.2f s\n",
           c->name, r.J, c->J_ref, r.stats.random_starts, r.stats.n_kicks, r.time_s);
}

int main(void)
{
    RUN(reference_points_should_be_real);
    RUN(delivery_path_should_make_a_grid_minimum_deliverable);
    RUN(default_should_reach_the_reference_on_small_cells);
    RUN(default_should_deliver_when_the_best_minimum_fails_verification);
    RUN(default_should_redeliver_a_failed_minimum_on_a_denser_grid);
    RUN(default_should_explore_a_cheap_task_to_its_reference);
    return TEST_SUMMARY();
}
