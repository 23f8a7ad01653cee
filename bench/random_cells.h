/* random_cells.h - the randomised task cells of make bench-random (issue 11) and their deep
 * reference file (bench/random_ref.txt), shared by bench/bench_random.c and tests/test_random.c.
 *
 * Cells come in triples drawn from splitmix64(seed, triple): one model and one pair of boundary
 * states, solved unconstrained (lim 0), with a torque bound (lim 1) and with the torque bound
 * plus a hull speed bound (lim 2). n_ctrl cycles through 6, 8, 10, 12 over the triples. Ranges
 * (issue 11): masses 0.1-2 kg, lengths 0.2-1 m, centre of mass 0.2-0.8 of the length, inertia a
 * rod's m l^2 / 12 times 0.5-2 (log-uniform), damping per joint 0 (half the draws) or 0.02-0.2 N m s;
 * boundary states: angles uniform in [-pi, pi], rest to rest, moving start, moving end or both
 * (rates uniform in [-3, 3] rad/s). The bounds are not drawn here: they depend on the reference
 * optimum of the looser cell (torque bound = 0.6-0.9 x the unconstrained optimum's peak per joint,
 * speed bound = 0.6-0.9 x the torque-bounded optimum's hull peak, at least 1.05 x the boundary
 * rates), so the reference generator fixes them once and the file stores them.
 * All functions static inline: each user takes what it needs. */
#ifndef RANDOM_CELLS_H
#define RANDOM_CELLS_H

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "swing_problem.h"
#include "swing_task.h"

#define RC_MAX_CELLS 240
#define RC_PI 3.14159265358979323846

enum { RC_FREE = 0, RC_TAU = 1, RC_TAU_HULL = 2 };

typedef struct rc_cell {
    int idx, n, lim;
    char name[32];
    double tau_max[2], qd_max[2];   /* bounds (0 where the cell has none) */
    double frac;                    /* the drawn binding fraction (0.6-0.9) */
    int have_ref;                   /* 1: J_ref and x_ref hold a feasible point */
    double J_ref;
    int nx;
    double x_ref[SWING_PROBLEM_MAX_NX];
    char how[24];                   /* which run found the reference */
} rc_cell;

typedef struct rc_set {
    unsigned long seed;
    int ncells;
    char command[1024];             /* the command (and commit) that made the file */
    rc_cell c[RC_MAX_CELLS];
} rc_set;

static inline uint64_t rc_mix(uint64_t *s)
{
    uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

static inline double rc_u(uint64_t *s, double lo, double hi)
{
    return lo + (hi - lo) * ((double)(rc_mix(s) >> 11) * (1.0 / 9007199254740992.0));
}

static inline int rc_n_of(int idx)
{
    static const int ns[4] = {6, 8, 10, 12};
    return ns[(idx / 3) % 4];
}

/* The binding fraction of a cell (drawn, not tuned): 0.6-0.9. */
static inline double rc_frac_of(unsigned long seed, int idx)
{
    uint64_t s = (uint64_t)seed * 0xD1B54A32D192ED03ull + 0x7F4A7C15ull * (uint64_t)(unsigned)(idx + 1);
    return rc_u(&s, 0.6, 0.9);
}

static inline void rc_name(unsigned long seed, int idx, char *buf, size_t cap)
{
    static const char *lims[3] = {"free", "tau", "tau+hull"};
    (void)seed;
    snprintf(buf, cap, "r%02d-n%d-%s", idx / 3, rc_n_of(idx), lims[idx % 3]);
}

/* The task of cell idx (model, boundary states, n, limits from c). t_f in [0.1, 30] s, guess 2 s,
 * the torque bound at 10 points per segment, default starts and seed: what a user would write. */
static inline void rc_task(unsigned long seed, const rc_cell *c, swing_task *t)
{
    uint64_t s = (uint64_t)seed * 0x2545F4914F6CDD1Dull + 0x3C6EF372ull * (uint64_t)(unsigned)(c->idx / 3 + 1);
    int j, kind;
    swing_task_defaults(t);
    snprintf(t->name, sizeof(t->name), "%s", c->name);
    for (j = 0; j < 2; j++) {
        const double m = rc_u(&s, 0.1, 2.0), l = rc_u(&s, 0.2, 1.0);
        t->model.m_kg[j] = m;
        t->model.l_m[j] = l;
        t->model.r_m[j] = rc_u(&s, 0.2, 0.8) * l;
        t->model.I_kgm2[j] = m * l * l / 12.0 * exp(rc_u(&s, log(0.5), log(2.0)));
        t->model.b_Nms[j] = rc_u(&s, 0.0, 1.0) < 0.5 ? 0.0 : rc_u(&s, 0.02, 0.2);
    }
    for (j = 0; j < 2; j++) {
        t->q0[j] = rc_u(&s, -RC_PI, RC_PI);
        t->qf[j] = rc_u(&s, -RC_PI, RC_PI);
    }
    kind = (int)rc_u(&s, 0.0, 4.0); /* 0 rest-rest, 1 moving start, 2 moving end, 3 both */
    for (j = 0; j < 2; j++) {
        const double a = rc_u(&s, -3.0, 3.0), b = rc_u(&s, -3.0, 3.0);
        t->q0[2 + j] = (kind & 1) ? a : 0.0;
        t->qf[2 + j] = (kind & 2) ? b : 0.0;
    }
    t->n_ctrl = c->n;
    t->tf_guess_s = 2.0;
    t->tf_min_s = 0.1;
    t->tf_max_s = 30.0;
    t->tau_points = 10;
    t->tau_mode = c->lim == RC_FREE ? SWING_TAU_NONE : SWING_TAU_HARD;
    t->vel_mode = c->lim == RC_TAU_HULL ? SWING_VEL_HULL : SWING_VEL_NONE;
    for (j = 0; j < 2; j++) {
        t->tau_max_Nm[j] = c->lim == RC_FREE ? 100.0 : c->tau_max[j];
        t->qd_max_rad_s[j] = c->lim == RC_TAU_HULL ? c->qd_max[j] : 100.0;
        t->tau_sat_Nm[j] = c->lim == RC_FREE ? 100.0 : c->tau_max[j];
    }
}

static inline void rc_init_cells(rc_set *set, unsigned long seed, int ncells)
{
    int i;
    memset(set, 0, sizeof(*set));
    set->seed = seed;
    set->ncells = ncells > RC_MAX_CELLS ? RC_MAX_CELLS : ncells;
    for (i = 0; i < set->ncells; i++) {
        rc_cell *c = &set->c[i];
        c->idx = i;
        c->n = rc_n_of(i);
        c->lim = i % 3;
        c->frac = rc_frac_of(seed, i);
        rc_name(seed, i, c->name, sizeof(c->name));
    }
}

/* Peaks of a point: |tau_j| (64 points per segment) and the hull speed max |p_{i+1} - p_i| / h. */
static inline void rc_peaks(const swing_problem *pb, const double *x, double tau_pk[2],
                            double hull_pk[2])
{
    swing_verify v;
    double P[2][SWING_SPLINE_MAX_CTRL], tf, h;
    int j, i;
    swing_problem_verify(pb, x, 0, 64, &v);
    tf = swing_problem_expand(pb, x, P);
    h = tf / (pb->n_ctrl - 3);
    for (j = 0; j < 2; j++) {
        tau_pk[j] = v.tau_peak_Nm[j];
        hull_pk[j] = 0.0;
        for (i = 0; i + 1 < pb->n_ctrl; i++)
            if (fabs(P[j][i + 1] - P[j][i]) / h > hull_pk[j])
                hull_pk[j] = fabs(P[j][i + 1] - P[j][i]) / h;
    }
}

/* Effort and worst relative violation (constraint rows and box bounds) of x for the cell's task;
 * returns 0 if the cell's problem cannot be set up. */
static inline int rc_eval(unsigned long seed, const rc_cell *c, const double *x, double *J,
                          double *viol)
{
    static swing_problem pb;
    static double cv[SWING_PROBLEM_MAX_PTS * 2 + 8 * SWING_SPLINE_MAX_CTRL];
    swing_task t;
    double lb[SWING_PROBLEM_MAX_NX], ub[SWING_PROBLEM_MAX_NX], v = 0.0;
    int i, nc;
    rc_task(seed, c, &t);
    if (swing_problem_init(&pb, &t, c->n) != 0 || pb.nx != c->nx)
        return 0;
    nc = swing_problem_ncon(&pb);
    if (nc > (int)(sizeof(cv) / sizeof(cv[0])))
        return 0;
    swing_problem_objective(&pb, x, 0, 0, J);
    swing_problem_constraints(&pb, x, cv, 0);
    for (i = 0; i < nc; i++)
        if (cv[i] > v)
            v = cv[i];
    swing_problem_bounds(&pb, lb, ub);
    for (i = 0; i < pb.nx; i++) {
        if (lb[i] - x[i] > v)
            v = lb[i] - x[i];
        if (x[i] - ub[i] > v)
            v = x[i] - ub[i];
    }
    *viol = v;
    return 1;
}

/* The delivery checks of the default's output (offline/swing_opt.c solve_n's finish), on x (a
 * free-t_f decision vector of the cell's problem): the rows and boxes hold (rc_eval, 1e-7
 * relative), t_f is a whole number of ticks per segment (snap_tf), and the torque bound holds at
 * every runtime tick (task tick_hz) and SWING_RC_VERIFY_PER_SEG points per segment
 * (swing_problem_verify, margin >= 0). Returns 1 when x passes; J, the torque margin [N m] (+inf
 * without a bound) and why (a short reason, may be NULL) are filled either way when x can be
 * evaluated. */
#define SWING_RC_VERIFY_PER_SEG 64 /* = SWING_OPT_VERIFY_PER_SEG */
static inline int rc_deliverable(unsigned long seed, const rc_cell *c, const double *x, int nx,
                                 double *J, double *margin, const char **why)
{
    static swing_problem pbd;
    swing_task t;
    swing_verify v;
    rc_cell tmp = *c;
    double viol = HUGE_VAL, tf, N, per;
    const char *w = "ok";
    int ok = 1;
    *J = HUGE_VAL;
    *margin = -HUGE_VAL;
    tmp.nx = nx;
    rc_task(seed, &tmp, &t);
    if (!rc_eval(seed, &tmp, x, J, &viol) || swing_problem_init(&pbd, &t, c->n) != 0
        || pbd.nx != nx) {
        if (why)
            *why = "cannot evaluate";
        return 0;
    }
    swing_problem_verify(&pbd, x, t.tick_hz, SWING_RC_VERIFY_PER_SEG, &v);
    *margin = v.tau_margin_Nm;
    tf = x[nx - 1];
    per = (double)(c->n - 3) / t.tick_hz;
    N = tf / per;
    if (!isfinite(*J) || !(viol <= 1e-7)) {
        ok = 0;
        w = "rows or boxes violated";
    } else if (!(fabs(N - floor(N + 0.5)) <= 1e-9 * (1.0 + N)) || N < 0.5) {
        ok = 0;
        w = "t_f not snapped to whole ticks per segment";
    } else if (t.tau_mode != SWING_TAU_NONE && !(v.tau_margin_Nm >= 0.0)) {
        ok = 0;
        w = "torque bound exceeded at a tick or between grid points";
    } else if (t.vel_mode == SWING_VEL_POINTWISE && !(v.qd_margin_rad_s >= 0.0)) {
        ok = 0;
        w = "speed bound exceeded between grid points";
    }
    if (why)
        *why = w;
    return ok;
}

/* ---- the reference file --------------------------------------------------------------------
 * # comment lines; "seed S", "cells N", "command ...", then one line per cell:
 * cell IDX NAME n N lim L frac F tau T1 T2 qd Q1 Q2 J (J|none) how WHO nx NX x X1 .. XNX */

static inline int rc_write(const rc_set *set, const char *path)
{
    char tmp[512];
    FILE *f;
    int i, k;
    snprintf(tmp, sizeof(tmp), "%s.tmp", path);
    f = fopen(tmp, "w");
    if (!f)
        return -1;
    fprintf(f, "# random_ref.txt - deep references of make bench-random (bench/random_cells.h)\n"
               "# J = effort [N^2 m^2 s] of the best point known that passes the default's\n"
               "# delivery checks (rc_deliverable: t_f snapped to whole ticks per segment, the\n"
               "# bounds held at every runtime tick and 64 points per segment), x = that point\n"
               "# (free control points of joint 1, of joint 2, t_f). Any run finding a lower J\n"
               "# passing the same checks replaces it (bench_random --update).\n");
    fprintf(f, "seed %lu\ncells %d\ncommand %s\n", set->seed, set->ncells, set->command);
    for (i = 0; i < set->ncells; i++) {
        const rc_cell *c = &set->c[i];
        fprintf(f, "cell %d %s n %d lim %d frac %.17g tau %.17g %.17g qd %.17g %.17g J ", c->idx,
                c->name, c->n, c->lim, c->frac, c->tau_max[0], c->tau_max[1], c->qd_max[0],
                c->qd_max[1]);
        if (c->have_ref)
            fprintf(f, "%.17g", c->J_ref);
        else
            fprintf(f, "none");
        fprintf(f, " how %s nx %d x", c->how[0] ? c->how : "-", c->have_ref ? c->nx : 0);
        for (k = 0; c->have_ref && k < c->nx; k++)
            fprintf(f, " %.17g", c->x_ref[k]);
        fprintf(f, "\n");
    }
    if (fclose(f) != 0)
        return -1;
    return rename(tmp, path) == 0 ? 0 : -1;
}

/* Returns 0, or the 1-based line of the first bad line (-1: cannot open). */
static inline int rc_read(rc_set *set, const char *path)
{
    static char line[16384];
    FILE *f = fopen(path, "r");
    int ln = 0, bad = 0;
    if (!f)
        return -1;
    memset(set, 0, sizeof(*set));
    while (!bad && fgets(line, sizeof(line), f)) {
        char *p = line, *e;
        ln++;
        if (line[0] == '#' || line[0] == '\n')
            continue;
        if (!strncmp(line, "seed ", 5))
            set->seed = strtoul(line + 5, 0, 10);
        else if (!strncmp(line, "cells ", 6))
            set->ncells = atoi(line + 6);
        else if (!strncmp(line, "command ", 8)) {
            size_t L = strcspn(line + 8, "\n");
            if (L >= sizeof(set->command))
                L = sizeof(set->command) - 1;
            memcpy(set->command, line + 8, L);
            set->command[L] = 0;
        } else if (!strncmp(line, "cell ", 5)) {
            rc_cell c;
            char name[32], Js[64], how[24];
            int pos = 0, k;
            memset(&c, 0, sizeof(c));
            if (sscanf(p, "cell %d %31s n %d lim %d frac %lf tau %lf %lf qd %lf %lf J %63s how %23s nx %d x%n",
                       &c.idx, name, &c.n, &c.lim, &c.frac, &c.tau_max[0], &c.tau_max[1],
                       &c.qd_max[0], &c.qd_max[1], Js, how, &c.nx, &pos) != 12
                || c.idx < 0 || c.idx >= RC_MAX_CELLS || c.nx < 0 || c.nx > SWING_PROBLEM_MAX_NX) {
                bad = ln;
                break;
            }
            snprintf(c.name, sizeof(c.name), "%s", name);
            snprintf(c.how, sizeof(c.how), "%s", how);
            c.have_ref = strcmp(Js, "none") != 0;
            if (c.have_ref)
                c.J_ref = strtod(Js, 0);
            p += pos;
            for (k = 0; k < c.nx; k++) {
                c.x_ref[k] = strtod(p, &e);
                if (e == p) {
                    bad = ln;
                    break;
                }
                p = e;
            }
            set->c[c.idx] = c;
        } else
            bad = ln;
    }
    fclose(f);
    if (!bad && (set->ncells < 1 || set->ncells > RC_MAX_CELLS))
        bad = ln;
    return bad;
}

#endif
