/* rt_oracle.c - the q16 range proof of swing_ctrl_init, tested as an oracle (issue 9 point 2).
 * runtime/swing_ctrl.c is compiled into this test with SWING_ARITH_ORACLE: every unchecked
 * tick operation (swing_r_*_fit, swing_r_mulu) is done by its saturating, counting twin and
 * compared with the unchecked result (runtime/swing_arith.h). Parameter sets are pushed to
 * the edge of what init accepts (bisection along a random direction in parameter space), then
 * stepped with adversarial measurements (tracking errors at +-err_max, speeds at +-W, angles
 * anywhere in +-Qm after a fault). The proof holds when no accepted set ever saturates or
 * disagrees; just outside the edge init must refuse with ERANGE. q16 only (float and double
 * have no unchecked operations to check). */
#define SWING_ARITH_ORACLE 1
#include "swing_ctrl.c"
#include <stdio.h>
#include <string.h>
#include "swing_test.h"

#if defined(SWING_SCALAR_Q16)
swing_arith_oracle_count swing_arith_oracle;

#define OR_SETS 3000      /* random directions; most give a set at the edge of acceptance */
#define OR_TICKS 240u     /* ticks per run (three runs per set: track, brake, sensor fault) */

typedef struct or_rng {
    uint64_t s;
} or_rng;

static double or_u(or_rng *r) /* uniform [0, 1) */
{
    r->s = r->s * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(r->s >> 11) * (1.0 / 9007199254740992.0);
}

static double or_logu(or_rng *r, double lo, double hi)
{
    return lo * exp(or_u(r) * log(hi / lo));
}

static double or_sign(or_rng *r)
{
    return or_u(r) < 0.5 ? -1.0 : 1.0;
}

/* Q16.16 of x, clipped to the storage range (the test scales values far beyond it). */
static swing_pval or_pv(double x)
{
    if (x > 32767.0)
        x = 32767.0;
    if (x < -32767.0)
        x = -32767.0;
    return SWING_R_FROM_DOUBLE(x);
}

/* A parameter set in double, in groups the bisection scales together. */
enum { OR_G_PTS, OR_G_INERTIA, OR_G_GRAV, OR_G_DAMP, OR_G_KP, OR_G_KD, OR_G_QM, OR_G_W, OR_G_ERR,
       OR_G_AFTER, OR_NG }; /* OR_G_AFTER: the model after t_f of a planned stop, on its own */
typedef struct or_set {
    uint32_t n_ctrl, hz, seg;
    double pts[2][SWING_PARAMS_MAX_CTRL];
    double model[7], K[2][4], tau_max[2], err, qm, w;
    uint32_t stop_n, stop_seg; /* a planned stop after t_f (format v2) when stop_n > 0 */
    double stop_pts[2][SWING_PARAMS_MAX_CTRL], after[7];
} or_set;

typedef struct or_params {
    swing_params p;
    swing_pval traj[SWING_PARAMS_MAX_TRAJ];
} or_params;

static void or_random(or_rng *r, or_set *s)
{
    uint32_t j, k;
    double de, al, bmax;
    memset(s, 0, sizeof *s);
    s->n_ctrl = 5u + (uint32_t)(or_u(r) * 6.0);
    s->hz = 50u + (uint32_t)(or_u(r) * 1000.0);
    s->seg = 2u + (uint32_t)(or_u(r) * 16.0);
    for (j = 0; j < 2; ++j) {
        double amp = or_logu(r, 0.05, 2.0), off = or_sign(r) * or_u(r) * amp;
        for (k = 0; k < s->n_ctrl; ++k)
            s->pts[j][k] = off + amp * (2.0 * or_u(r) - 1.0);
    }
    de = or_logu(r, 0.01, 1.0);
    al = de * (1.2 + 3.0 * or_u(r));
    bmax = sqrt(al * de - de * de);
    s->model[0] = al;
    s->model[1] = or_sign(r) * 0.9 * bmax * or_u(r);
    s->model[2] = de;
    s->model[3] = or_sign(r) * 20.0 * or_u(r);
    s->model[4] = or_sign(r) * 10.0 * or_u(r);
    s->model[5] = 2.0 * or_u(r);
    s->model[6] = 2.0 * or_u(r);
    for (j = 0; j < 2; ++j)
        for (k = 0; k < 4; ++k) {
            int diag = (k & 1u) == j;
            double big = k < 2 ? 400.0 : 40.0;
            s->K[j][k] = or_sign(r) * big * or_u(r) * (diag ? 1.0 : 0.2);
        }
    s->tau_max[0] = or_logu(r, 0.5, 50.0);
    s->tau_max[1] = or_logu(r, 0.5, 50.0);
    s->err = or_logu(r, 0.01, 5.0);
    s->qm = or_logu(r, 1.0, 100.0);
    s->w = or_logu(r, 1.0, 50.0);
    if (or_u(r) < 0.5) {
        /* half the sets carry a planned stop: its own points (ending at rest), segment length
         * and a model after t_f (inertia and gravity scaled by their own factors) */
        uint32_t n = s->n_ctrl, ns;
        double h = (double)s->seg / (double)s->hz, hs;
        s->stop_n = ns = 5u + (uint32_t)(or_u(r) * 4.0);
        s->stop_seg = 2u + (uint32_t)(or_u(r) * 16.0);
        hs = (double)s->stop_seg / (double)s->hz;
        for (j = 0; j < 2; ++j) {
            /* its first three points continue the motion's q, qd, qdd at t_f (init checks
             * it; report eq. 1.20, 1.21), linear in the points: the scaling keeps it */
            const double *pm = &s->pts[j][n - 3u];
            double q = (pm[0] + 4.0 * pm[1] + pm[2]) / 6.0, qd = (pm[2] - pm[0]) / (2.0 * h);
            double qdd = (pm[0] - 2.0 * pm[1] + pm[2]) / (h * h), amp = or_logu(r, 0.05, 2.0);
            double p1 = q - hs * hs * qdd / 6.0, mid = 3.0 * q - 2.0 * p1, rest;
            s->stop_pts[j][0] = mid - hs * qd;
            s->stop_pts[j][1] = p1;
            s->stop_pts[j][2] = mid + hs * qd;
            rest = ns - 3u < 3u ? s->stop_pts[j][ns - 3u] : amp * (2.0 * or_u(r) - 1.0);
            for (k = 3; k < ns; ++k)
                s->stop_pts[j][k] = k + 3u >= ns ? rest : amp * (2.0 * or_u(r) - 1.0);
        }
        for (k = 0; k < 7; ++k)
            s->after[k] = s->model[k] * (k < 3 ? 0.5 + or_u(r) : k < 5 ? 2.0 * or_u(r) : 1.0);
    } else {
        /* without a stop the motion must end at rest (init refuses it otherwise): qd(t_f) =
         * (P[n-1] - P[n-3]) / 2h = 0; the hold is q(t_f) */
        for (j = 0; j < 2; ++j)
            s->pts[j][s->n_ctrl - 1u] = s->pts[j][s->n_ctrl - 3u];
    }
}

/* The set scaled by exp(t w[g]) per group g, stored and sealed. */
static void or_build(const or_set *s, const double w[OR_NG], double t, or_params *o)
{
    double f[OR_NG];
    uint32_t j, k, n = s->n_ctrl;
    int g;
    for (g = 0; g < OR_NG; ++g)
        f[g] = exp(t * w[g]);
    memset(o, 0, sizeof *o);
    for (j = 0; j < 2; ++j)
        for (k = 0; k < n; ++k)
            o->traj[j * n + k] = or_pv(s->pts[j][k] * f[OR_G_PTS]);
    o->traj[2 * n] = or_pv((double)s->seg * (double)(n - 3u) / (double)s->hz);
    o->p.format = SWING_PARAMS_FORMAT;
    o->p.n_ctrl = n;
    o->p.tick_hz = s->hz;
    o->p.ticks_per_seg = s->seg;
    o->p.traj = o->traj;
    for (k = 0; k < 3; ++k)
        o->p.model[k] = or_pv(s->model[k] * f[OR_G_INERTIA]);
    for (k = 3; k < 5; ++k)
        o->p.model[k] = or_pv(s->model[k] * f[OR_G_GRAV]);
    for (k = 5; k < 7; ++k)
        o->p.model[k] = or_pv(s->model[k] * f[OR_G_DAMP]);
    for (j = 0; j < 2; ++j)
        for (k = 0; k < 4; ++k)
            o->p.K[j][k] = or_pv(s->K[j][k] * f[k < 2 ? OR_G_KP : OR_G_KD]);
    o->p.tau_max_Nm[0] = or_pv(s->tau_max[0]);
    o->p.tau_max_Nm[1] = or_pv(s->tau_max[1]);
    o->p.err_max_rad = or_pv(s->err * f[OR_G_ERR]);
    o->p.meas_q_max_rad = or_pv(s->qm * f[OR_G_QM]);
    o->p.meas_qd_max_rad_s = or_pv(s->w * f[OR_G_W]);
    if (s->stop_n) {
        uint32_t ns = s->stop_n;
        swing_pval *P = o->traj + 2u * n + 1u;
        for (j = 0; j < 2; ++j)
            for (k = 0; k < ns; ++k)
                P[j * ns + k] = or_pv(s->stop_pts[j][k] * f[OR_G_PTS]);
        P[2u * ns] = or_pv((double)s->stop_seg * (double)(ns - 3u) / (double)s->hz);
        o->p.sections = SWING_PARAMS_SEC_STOP;
        o->p.stop.n_ctrl = ns;
        o->p.stop.ticks_per_seg = s->stop_seg;
        for (k = 0; k < 7; ++k)
            o->p.stop.model[k] = or_pv(s->after[k] * f[OR_G_AFTER] *
                                       f[k < 3 ? OR_G_INERTIA : k < 5 ? OR_G_GRAV : OR_G_DAMP]);
    }
    o->p.checksum = swing_params_checksum(&o->p);
}

typedef struct or_tally {
    uint32_t sets, unbounded, runs, ticks, init_ov, tick_ov, refused_ok, statuses_bad, stops;
    uint32_t peak;        /* largest |unchecked result| on any accepted set, Q16.16 */
    uint32_t seen[3];     /* ticks in tracking / latched brake / safe torque off */
} or_tally;

/* One run: mode 0 tracks with the errors at their limits, mode 1 trips the watchdog at tick
 * k0 and then feeds arbitrary angles, mode 2 a sensor fault at k0. */
static void or_run(swing_ctrl *ctl, or_rng *r, int mode, or_tally *ty)
{
    const swing_params *p = ctl->c.p;
    double err = SWING_R_TO_DOUBLE(p->err_max_rad), qm = SWING_R_TO_DOUBLE(p->meas_q_max_rad);
    double w = SWING_R_TO_DOUBLE(p->meas_qd_max_rad_s);
    uint32_t k, k0 = (uint32_t)(or_u(r) * 60.0), n = swing_ctrl_motion_ticks(ctl) + 20u;
    if (n > OR_TICKS)
        n = OR_TICKS;
    (void)swing_ctrl_reset(ctl);
    for (k = 0; k < n; ++k) {
        swing_real qr[2], qdr[2];
        swing_meas m;
        swing_cmd cmd;
        int j, st;
        (void)swing_ctrl_reference(ctl, k, qr, qdr, NULL);
        for (j = 0; j < 2; ++j) {
            double q, qd = or_sign(r) * w;
            if (mode == 0 || k < k0) {
                q = SWING_R_TO_DOUBLE(qr[j]) + or_sign(r) * err;
                if (fabs(q) > qm) /* keep it a valid reading: the error is then smaller */
                    q = q > 0 ? qm : -qm;
                if (or_u(r) < 0.3) /* against the reference speed */
                    qd = SWING_R_TO_DOUBLE(qdr[j]) > 0 ? -w : w;
            } else if (k == k0) {
                q = mode == 1 ? SWING_R_TO_DOUBLE(qr[j]) + 2.0 * err + 0.01 : 2.0 * qm + 1.0;
            } else {
                double c = or_u(r);
                q = c < 0.3 ? or_sign(r) * qm : c < 0.5 ? or_sign(r) * 1.5707963 :
                    (2.0 * or_u(r) - 1.0) * qm;
            }
            m.q_rad[j] = SWING_R_FROM_DOUBLE(fmax(-32767.0, fmin(32767.0, q)));
            m.qd_rad_s[j] = SWING_R_FROM_DOUBLE(qd);
        }
        st = swing_ctrl_step(ctl, &m, &cmd);
        ++ty->ticks;
        if (cmd.flags & SWING_CTRL_FLAG_STO)
            ++ty->seen[2];
        else if (cmd.flags & SWING_CTRL_FLAG_SAFE)
            ++ty->seen[1];
        else
            ++ty->seen[0];
        if (st != SWING_STATUS_OK && st != SWING_STATUS_SATURATED && st != SWING_STATUS_DONE &&
            st != SWING_STATUS_EFAULT && st != SWING_STATUS_ETRACKING)
            ++ty->statuses_bad;
        if (cmd.tau_Nm[0] > p->tau_max_Nm[0] || cmd.tau_Nm[0] < -p->tau_max_Nm[0] ||
            cmd.tau_Nm[1] > p->tau_max_Nm[1] || cmd.tau_Nm[1] < -p->tau_max_Nm[1])
            ++ty->statuses_bad;
    }
    ty->tick_ov += ctl->d.fixov_count + swing_oracle_take(); /* reference() calls too */
    ++ty->runs;
}

static int or_init(swing_ctrl *ctl, const or_set *s, const double w[OR_NG], double t,
                   or_params *o)
{
    or_build(s, w, t, o);
    return swing_ctrl_init(ctl, &o->p);
}

static void oracle_should_find_no_overflow_at_the_edge_of_acceptance(void)
{
    static swing_ctrl ctl;
    static or_params o;
    or_tally ty;
    or_rng r;
    int i;
    memset(&ty, 0, sizeof ty);
    r.s = 20261212u;
    for (i = 0; i < OR_SETS; ++i) {
        or_set s;
        double w[OR_NG], lo = 0.0, hi, step = 1.0;
        int g, it, st;
        or_random(&r, &s);
        /* a random direction: a few groups grow at random relative rates */
        for (g = 0; g < OR_NG; ++g)
            w[g] = or_u(&r) < 0.5 ? or_u(&r) : 0.0;
        w[(int)(or_u(&r) * OR_NG)] = 1.0;
        /* a start inside the range: scale the direction down until init accepts */
        while (or_init(&ctl, &s, w, lo, &o) != SWING_STATUS_OK && lo > -64.0)
            lo -= 2.0;
        if (lo <= -64.0)
            continue; /* out of range along this direction whatever its scale */
        hi = lo + 1.0;
        while (or_init(&ctl, &s, w, hi, &o) == SWING_STATUS_OK && hi < 64.0) {
            lo = hi;
            step *= 2.0;
            hi = lo + step;
        }
        if (hi >= 64.0) {
            ++ty.unbounded; /* this direction never leaves the range (err_max only, say) */
            continue;
        }
        for (it = 0; it < 40 && hi - lo > 1e-9 * (1.0 + hi); ++it) {
            double mid = 0.5 * (lo + hi);
            if (or_init(&ctl, &s, w, mid, &o) == SWING_STATUS_OK)
                lo = mid;
            else
                hi = mid;
        }
        /* just outside: refused, and as a range error */
        st = or_init(&ctl, &s, w, hi, &o);
        ty.refused_ok += st == SWING_STATUS_ERANGE;
        CHECK_INT(st, SWING_STATUS_ERANGE);
        /* just inside: accepted; init itself and every tick within range */
        (void)swing_oracle_take();
        st = or_init(&ctl, &s, w, lo, &o);
        CHECK_INT(st, SWING_STATUS_OK);
        if (st != SWING_STATUS_OK)
            continue;
        ty.init_ov += swing_oracle_take();
        swing_arith_oracle.peak = 0;
        or_run(&ctl, &r, 0, &ty);
        or_run(&ctl, &r, 1, &ty);
        or_run(&ctl, &r, 2, &ty);
        if (swing_arith_oracle.peak > ty.peak)
            ty.peak = swing_arith_oracle.peak;
        ++ty.sets;
        ty.stops += s.stop_n != 0;
    }
    printf("  %u sets at the edge of acceptance (%u with a planned stop and its model after t_f; "
           "%u directions without an edge skipped), %u refused with ERANGE just outside\n",
           ty.sets, ty.stops, ty.unbounded, ty.refused_ok);
    printf("  %u runs, %u ticks (%u tracking, %u braking, %u torque off): overflow events "
           "%u in init, %u in ticks; largest |value| %.1f = %.4f of SWING_R_TICK_MAX\n",
           ty.runs, ty.ticks, ty.seen[0], ty.seen[1], ty.seen[2], ty.init_ov, ty.tick_ov,
           (double)ty.peak / 65536.0, (double)ty.peak / (double)SWING_R_TICK_MAX);
    CHECK(ty.sets >= 1500u);
    CHECK(ty.stops >= 500u);
    CHECK(ty.seen[0] > 0u && ty.seen[1] > 0u && ty.seen[2] > 0u);
    CHECK_INT(ty.init_ov, 0);
    CHECK_INT(ty.tick_ov, 0);
    CHECK_INT(ty.statuses_bad, 0);
    CHECK(ty.peak <= (uint32_t)SWING_R_TICK_MAX);
}

/* The oracle itself must see an overflow when there is one: a sum beyond the range counts. */
static void oracle_should_count_a_real_overflow(void)
{
    swing_real big = SWING_R_FROM_DOUBLE(30000.0);
    (void)swing_oracle_take();
    (void)swing_r_add_fit(big, big);
    CHECK_INT(swing_oracle_take(), 2); /* saturated, and differs from the wrapped sum */
    (void)swing_r_mul_fit(SWING_R_FROM_DOUBLE(1.5), SWING_R_FROM_DOUBLE(-2.25));
    CHECK_INT(swing_oracle_take(), 0);
    (void)swing_r_div6_fit(SWING_R_FROM_DOUBLE(20000.0)); /* beyond its precondition */
    CHECK(swing_oracle_take() >= 1u);
}
#endif

int main(void)
{
#if defined(SWING_SCALAR_Q16)
    RUN(oracle_should_count_a_real_overflow);
    RUN(oracle_should_find_no_overflow_at_the_edge_of_acceptance);
#else
    printf("rt_oracle: q16 only (the %s build has no unchecked operations)\n", SWING_SCALAR_NAME);
#endif
    return TEST_SUMMARY();
}
