/* swing_rtgate_rt.c - one storage's half of swing_rtgate.h: compiled once per storage with
 * -DSWING_SCALAR_<S> -DSWING_RTGATE_ENTRY=swing_rtgate_<s>, linked with that storage's runtime
 * objects into one relocatable object whose only global symbol is the entry (Makefile, "rtgate"),
 * so three runtimes live in one tool. Builds the parameter set exactly as the generated header
 * does (SWING_PVAL of the "%.17g" reals, the checksum this storage computes) and runs
 * swing_ctrl_init; on a refusal, finds which field or check it was with the runtime's own
 * helpers (swing_scalar.h) and re-runs init on probes (flat reference, K = 0). */
#include <float.h>
#include <stdio.h>
#include <string.h>

#include "swing_arith.h" /* the runtime's own helpers: the same arithmetic as its init */
#include "swing_ctrl.h"
#include "swing_est.h"
#include "swing_pset.h" /* the format v2 sections, as every parameter-set builder fills them */
#include "swing_rtgate.h"

#ifndef SWING_RTGATE_ENTRY
#error "compile with -DSWING_RTGATE_ENTRY=swing_rtgate_<storage>"
#endif

#define NV_MAX (2 * SWING_PARAMS_MAX_CTRL + 1 + SWING_CTRL_NPV_GATE)
#define SWING_CTRL_NPV_GATE 20

static const char *const lim_name[5] = {"tau_max_Nm[0] (task tau_sat)", "tau_max_Nm[1] (task tau_sat)",
                                        "err_max_rad (task watchdog)", "meas_q_max_rad",
                                        "meas_qd_max_rad_s"};

static void value_name(int n, int i, char *out, size_t cap)
{
    static const char *const model[7] = {"alpha", "beta", "delta", "g1", "g2", "b1", "b2"};
    if (i < 2 * n)
        snprintf(out, cap, "control point %d of joint %d", i % n, i / n + 1);
    else if (i == 2 * n)
        snprintf(out, cap, "t_f");
    else if ((i -= 2 * n + 1) < 7)
        snprintf(out, cap, "model constant %s", model[i]);
    else if ((i -= 7) < 8)
        snprintf(out, cap, "LQR gain K[%d][%d]", i / 4, i % 4);
    else
        snprintf(out, cap, "%s", lim_name[i - 8]);
}

/* The value list in field order (the checksum's order after the integers). */
static int collect(const swing_header_input *in, double *v)
{
    int j, i, k = 0, n = in->n_ctrl;
    for (j = 0; j < 2; j++)
        for (i = 0; i < n; i++)
            v[k++] = in->ctrl[j][i];
    v[k++] = in->tf_s;
    for (i = 0; i < 7; i++)
        v[k++] = in->model[i];
    for (j = 0; j < 2; j++)
        for (i = 0; i < 4; i++)
            v[k++] = in->K[j][i];
    v[k++] = in->tau_max_Nm[0];
    v[k++] = in->tau_max_Nm[1];
    v[k++] = in->err_max_rad;
    v[k++] = in->meas_q_max_rad;
    v[k++] = in->meas_qd_max_rad_s;
    return k;
}

/* Can x be stored as this build's swing_pval (SWING_PVAL is defined only then)? */
static int storable(double x)
{
    if (!(x == x) || x - x != 0.0)
        return 0;
#if SWING_SCALAR_ID == SWING_SCALAR_ID_Q16
    {
        double y = x * 65536.0 + (x >= 0 ? 0.5 : -0.5);
        return y < 2147483648.0 && y > -2147483649.0;
    }
#elif SWING_SCALAR_ID == SWING_SCALAR_ID_FLOAT
    return x <= (double)FLT_MAX && x >= -(double)FLT_MAX;
#else
    return 1;
#endif
}

static swing_pval pv_of(double x)
{
    return SWING_PVAL(x);
}

typedef struct pset {
    swing_params p;
    swing_pval traj[SWING_PARAMS_MAX_TRAJ];
} pset;

static void build(const swing_header_input *in, const double *v, pset *s)
{
    int i, j, n = in->n_ctrl, k = 0;
    memset(s, 0, sizeof *s);
    s->p.format = SWING_PARAMS_FORMAT;
    s->p.n_ctrl = (uint32_t)n;
    s->p.tick_hz = in->tick_hz;
    s->p.ticks_per_seg = in->ticks_per_seg;
    for (i = 0; i < 2 * n + 1; i++)
        s->traj[i] = pv_of(v[k++]);
    s->p.traj = s->traj;
    for (i = 0; i < 7; i++)
        s->p.model[i] = pv_of(v[k++]);
    for (j = 0; j < 2; j++)
        for (i = 0; i < 4; i++)
            s->p.K[j][i] = pv_of(v[k++]);
    s->p.tau_max_Nm[0] = pv_of(v[k++]);
    s->p.tau_max_Nm[1] = pv_of(v[k++]);
    s->p.err_max_rad = pv_of(v[k++]);
    s->p.meas_q_max_rad = pv_of(v[k++]);
    s->p.meas_qd_max_rad_s = pv_of(v[k++]);
    swing_pset_sections(in, s->traj, &s->p);
    s->p.checksum = swing_params_checksum(&s->p);
}

static swing_ctrl g_ctl; /* a few hundred bytes: off the stack */
static swing_est g_est;

static int init_of(pset *s)
{
    s->p.checksum = swing_params_checksum(&s->p);
    return swing_ctrl_init(&g_ctl, &s->p);
}

static int say(swing_rtgate_why *why, int st, swing_rtgate_field f, int idx, const char *fmt,
               double a, double b)
{
    if (why) {
        why->status = st;
        why->field = f;
        why->idx = idx;
        snprintf(why->what, sizeof why->what, fmt, a, b);
    }
    return st;
}

int SWING_RTGATE_ENTRY(const swing_header_input *in, swing_rtgate_why *why)
{
    static pset s, probe;
    double v[NV_MAX];
    char name[64];
    int nv, i, st;
    if (why) {
        memset(why, 0, sizeof *why);
        why->idx = -1;
    }
    if (!in)
        return say(why, SWING_STATUS_EINVAL, SWING_RTGATE_F_OTHER, -1, "no input", 0, 0);
    if (in->n_ctrl < SWING_PARAMS_MIN_CTRL || in->n_ctrl > SWING_CTRL_MAX_CTRL)
        return say(why, SWING_STATUS_ERANGE, SWING_RTGATE_F_OTHER, -1,
                   "n_ctrl = %g outside the runtime's %g..", (double)in->n_ctrl,
                   (double)SWING_PARAMS_MIN_CTRL);
    if (in->tick_hz < 1u || in->tick_hz > SWING_CTRL_MAX_TICK_HZ)
        return say(why, SWING_STATUS_ERANGE, SWING_RTGATE_F_TICK_HZ, -1,
                   "tick_hz = %.0f Hz: the runtime takes 1..%.0f Hz (SWING_CTRL_MAX_TICK_HZ)",
                   (double)in->tick_hz, (double)SWING_CTRL_MAX_TICK_HZ);
    if (in->ticks_per_seg < 1u || in->ticks_per_seg > SWING_CTRL_MAX_SEG_TICKS)
        return say(why, SWING_STATUS_ERANGE, SWING_RTGATE_F_SEG_TICKS, -1,
                   "ticks_per_seg = %.0f: the runtime takes 1..%.0f ticks per spline segment "
                   "(SWING_CTRL_MAX_SEG_TICKS)", (double)in->ticks_per_seg,
                   (double)SWING_CTRL_MAX_SEG_TICKS);
    nv = collect(in, v);
    for (i = 0; i < nv; i++)
        if (!storable(v[i])) {
            value_name(in->n_ctrl, i, name, sizeof name);
            if (why) {
                why->status = SWING_STATUS_ERANGE;
                why->field = SWING_RTGATE_F_STORE;
                why->idx = i;
                snprintf(why->what, sizeof why->what, "%s = %g cannot be stored as %s%s", name,
                         v[i], SWING_SCALAR_NAME,
                         SWING_SCALAR_ID == SWING_SCALAR_ID_Q16
                             ? " (Q16.16: -32768 .. 32767.99998)"
                             : SWING_SCALAR_ID == SWING_SCALAR_ID_FLOAT ? " (|x| <= 3.4e38)" : "");
            }
            return SWING_STATUS_ERANGE;
        }
    /* the format v2 sections (the planned stop, the estimator) are values of the set too */
    {
        double sv[2 * SWING_PARAMS_MAX_CTRL + 1 + 7 + 12];
        int ns = 0, j;
        if (in->sections & SWING_PARAMS_SEC_STOP) {
            const int n = in->stop.n_ctrl >= 0 && in->stop.n_ctrl <= SWING_PARAMS_MAX_CTRL
                              ? in->stop.n_ctrl : 0;
            for (j = 0; j < 2; j++)
                for (i = 0; i < n; i++)
                    sv[ns++] = in->stop.ctrl[j][i];
            sv[ns++] = in->stop.tf_s;
            for (i = 0; i < 7; i++)
                sv[ns++] = in->stop.model[i];
        }
        if (in->sections & SWING_PARAMS_SEC_EST)
            for (j = 0; j < 2; j++)
                for (i = 0; i < 3; i++) {
                    sv[ns++] = in->est.L[j][i];
                    sv[ns++] = in->est.L_hold[j][i];
                }
        for (i = 0; i < ns; i++)
            if (!storable(sv[i])) {
                if (why) {
                    why->status = SWING_STATUS_ERANGE;
                    why->field = SWING_RTGATE_F_STORE;
                    why->idx = -1;
                    snprintf(why->what, sizeof why->what, "a value of the format v2 sections "
                             "(%s) = %g cannot be stored as %s",
                             (in->sections & SWING_PARAMS_SEC_STOP) && i < 2 * in->stop.n_ctrl + 8
                                 ? "the planned stop: its points, duration, model after t_f"
                                 : "the estimator's gains", sv[i], SWING_SCALAR_NAME);
                }
                return SWING_STATUS_ERANGE;
            }
    }
    build(in, v, &s);
    st = swing_ctrl_init(&g_ctl, &s.p);
    if (st == SWING_STATUS_OK && (s.p.sections & SWING_PARAMS_SEC_EST)) {
        /* the estimator section: swing_est_init on the same set (ranges, q16 range proof) */
        st = swing_est_init(&g_est, &s.p);
        if (st == SWING_STATUS_ERANGE)
            return say(why, st, SWING_RTGATE_F_EST, -1,
                       "swing_est_init: a field beyond its range (glitch_counts %.0f must be "
                       "< 2^(counter_bits - 2) = %.0f) or a tick value beyond the estimator's "
                       "range proof (docs/runtime.md, Estimator)", (double)in->est.glitch_counts,
                       in->est.counter_bits >= 2u && in->est.counter_bits <= 32u
                           ? (double)(1ull << (in->est.counter_bits - 2u)) : 0.0);
        if (st != SWING_STATUS_OK)
            return say(why, st, SWING_RTGATE_F_EST, -1,
                       "swing_est_init refused the section (status %.0f)", (double)st, 0);
    }
    if (st == SWING_STATUS_OK)
        return say(why, st, SWING_RTGATE_F_NONE, -1, "accepted", 0, 0);
    if (st == SWING_STATUS_EINVAL && !(s.p.sections & SWING_PARAMS_SEC_STOP)) {
        /* qd(t_f) = (P[n-1] - P[n-3]) / 2h per joint, h = ticks_per_seg / tick_hz */
        const double k = (double)in->tick_hz / (2.0 * (double)in->ticks_per_seg);
        const int n = in->n_ctrl;
        return say(why, st, SWING_RTGATE_F_OTHER, -1, "the motion does not end at rest "
                   "(qd(t_f) = %g, %g rad/s) and the set has no planned stop: sure to fault, "
                   "the runtime refuses it", (in->ctrl[0][n - 1] - in->ctrl[0][n - 3]) * k,
                   (in->ctrl[1][n - 1] - in->ctrl[1][n - 3]) * k);
    }
    if (st != SWING_STATUS_ERANGE)
        return say(why, st, SWING_RTGATE_F_OTHER, -1, "init refused the set (status %.0f)",
                   (double)st, 0);
    /* the limits: > 0 once stored (a float denormal flushes, a q16 value rounds to 0) */
    {
        const swing_pval lim[5] = {s.p.tau_max_Nm[0], s.p.tau_max_Nm[1], s.p.err_max_rad,
                                   s.p.meas_q_max_rad, s.p.meas_qd_max_rad_s};
        for (i = 0; i < 5; i++)
            if (!(lim[i] > SWING_R_ZERO)) {
                if (why) {
                    why->status = st;
                    why->field = SWING_RTGATE_F_LIMIT;
                    why->idx = i;
                    snprintf(why->what, sizeof why->what,
                             "%s = %g is %g once stored as %s: the runtime needs every limit > 0"
                             "%s", lim_name[i], v[nv - 5 + i], SWING_R_TO_DOUBLE(lim[i]),
                             SWING_SCALAR_NAME,
                             SWING_SCALAR_ID == SWING_SCALAR_ID_Q16
                                 ? " (Q16.16 step 1.5e-05)"
                                 : SWING_SCALAR_ID == SWING_SCALAR_ID_FLOAT
                                       ? " (float: smallest normal 1.2e-38)" : "");
                }
                return st;
            }
    }
    /* t_f: the clock's motion time ticks_per_seg (n_ctrl - 3) / tick_hz (the runtime's check) */
    {
        uint32_t ov = 0, n = s.p.n_ctrl;
        swing_real tf = s.p.traj[2u * n];
        swing_real te = swing_r_muldiv(SWING_R_ONE, s.p.ticks_per_seg * (n - 3u), s.p.tick_hz, &ov);
        swing_real tol = swing_r_badd(swing_r_muldiv(te, 1u, 1000000u, &ov), SWING_R_LIT(3.1e-5));
        if (ov || !(tf > SWING_R_ZERO) ||
            !((tf > te ? swing_r_sub_fit(tf, te) : swing_r_sub_fit(te, tf)) <= tol))
            return say(why, st, SWING_RTGATE_F_TF, -1,
                       "t_f = %.9g s is not the clock's motion time %.9g s in this storage "
                       "(ticks_per_seg (n_ctrl - 3) / tick_hz, beyond the range or the "
                       "tolerance)", SWING_R_TO_DOUBLE(tf), SWING_R_TO_DOUBLE(te));
    }
    /* the mass matrix, exactly as init checks it */
    {
        swing_real al = s.p.model[0], be = swing_r_abs(s.p.model[1]), de = s.p.model[2], lhs;
        int bad = !(al > SWING_R_ZERO) || !(de > SWING_R_ZERO);
        if (!bad) {
            lhs = swing_r_bmul(al, de);
            bad = !(lhs > swing_r_badd(swing_r_bmul(de, de), swing_r_bmul(be, be))) ||
                  !(lhs < SWING_R_TICK_MAX);
        }
        if (bad)
            return say(why, st, SWING_RTGATE_F_MASS, -1,
                       "mass matrix: alpha delta = %g must exceed delta^2 + beta^2 = %g in this "
                       "storage and stay below the tick range %g",
                       SWING_R_TO_DOUBLE(al) * SWING_R_TO_DOUBLE(de),
                       SWING_R_TO_DOUBLE(de) * SWING_R_TO_DOUBLE(de) +
                           SWING_R_TO_DOUBLE(be) * SWING_R_TO_DOUBLE(be));
    }
    /* float, double: every stored model constant, gain, control point and sensor bound
     * within B (swing_ctrl_bounded, instead of q16's range proof), as stored */
    if (!SWING_R_RANGE_PROOF) {
        const double B = (double)SWING_R_STORE_MAX;
        const swing_pval *sp = s.traj + 2 * in->n_ctrl + 1;
        int ns = (s.p.sections & SWING_PARAMS_SEC_STOP) ? (int)s.p.stop.n_ctrl : 0;
        for (i = 0; i < nv; i++) {
            /* the value list: ctrl (2n), t_f, model 7, K 8, tau_max 2, err_max, Qm, W */
            int lim = i - (2 * in->n_ctrl + 16);
            if (i == 2 * in->n_ctrl || lim == 0 || lim == 1 || lim == 2)
                continue; /* t_f, tau_max, err_max: not bounded */
            if (!(swing_r_abs(pv_of(v[i])) <= SWING_R_STORE_MAX)) {
                value_name(in->n_ctrl, i, name, sizeof name);
                if (why) {
                    why->status = st;
                    why->field = SWING_RTGATE_F_BOUND;
                    why->idx = i;
                    snprintf(why->what, sizeof why->what, "%s = %g is beyond the %s runtime's "
                             "bound B = %.0f (2^%d) on every stored model constant, gain, control "
                             "point and sensor bound (swing_ctrl_init)", name, v[i],
                             SWING_SCALAR_NAME, B, B > 2e6 ? 30 : 20);
                }
                return st;
            }
        }
        for (i = 0; i < 2 * ns + 8; i++) {
            swing_real x = i < 2 * ns ? sp[i] : i == 2 * ns ? SWING_R_ZERO
                                                            : s.p.stop.model[i - 2 * ns - 1];
            if (!(swing_r_abs(x) <= SWING_R_STORE_MAX))
                return say(why, st, SWING_RTGATE_F_BOUND, -1, "a value of the planned stop (its "
                           "control points, the model after t_f) = %g is beyond the runtime's "
                           "bound B = %.0f (swing_ctrl_init)", SWING_R_TO_DOUBLE(x), B);
        }
    }
    /* 1/h and 1/h^2 of the segment */
    {
        uint32_t ov = 0, hz = s.p.tick_hz, N = s.p.ticks_per_seg;
        swing_real kh = swing_r_muldiv(SWING_R_ONE, hz, N, &ov);
        (void)swing_r_muldiv(SWING_R_ONE, hz, 2u * N, &ov);
        (void)swing_r_muldiv(kh, hz, N, &ov);
        if (ov)
            return say(why, st, SWING_RTGATE_F_DERIVED, -1,
                       "1/h^2 = %g s^-2 of a %g s spline segment overflows Q16.16 (segments "
                       "must be >= 5.6 ms for the q16 runtime)",
                       ((double)hz / N) * ((double)hz / N), (double)N / hz);
    }
    /* probes: a flat reference (each joint at its first control point), then also K = 0 */
    probe = s;
    probe.p.traj = probe.traj;
    for (i = 0; i < 2 * in->n_ctrl; i++)
        probe.traj[i] = s.traj[i < in->n_ctrl ? 0 : in->n_ctrl];
    if (init_of(&probe) == SWING_STATUS_OK) {
        double pmax = 0.0;
        for (i = 0; i < 2 * in->n_ctrl; i++)
            if (v[i] > pmax || -v[i] > pmax)
                pmax = v[i] > 0 ? v[i] : -v[i];
        return say(why, st, SWING_RTGATE_F_TRAJ, -1,
                   "the reference (control points up to %g rad, their speeds and accelerations) "
                   "takes a tick value beyond the runtime's tick range %g (swing_ctrl_init's range "
                   "proof)", pmax, SWING_R_TO_DOUBLE(SWING_R_TICK_MAX));
    }
    {
        int j, k;
        for (j = 0; j < 2; j++)
            for (k = 0; k < 4; k++)
                probe.p.K[j][k] = SWING_R_ZERO;
    }
    if (init_of(&probe) == SWING_STATUS_OK) {
        double kmax = 0.0;
        for (i = 0; i < 8; i++) {
            double k = v[2 * in->n_ctrl + 8 + i];
            if (k > kmax || -k > kmax)
                kmax = k > 0 ? k : -k;
        }
        return say(why, st, SWING_RTGATE_F_GAIN, -1,
                   "the LQR gain K (largest |K| %g) takes a tick value beyond the runtime's tick "
                   "range %g (swing_ctrl_init's range proof: K times the error bounds)", kmax,
                   SWING_R_TO_DOUBLE(SWING_R_TICK_MAX));
    }
    return say(why, st, SWING_RTGATE_F_RANGE, -1,
               "the model constants and limits take a tick value beyond the runtime's tick range "
               "%g (swing_ctrl_init's range proof: torque bound from alpha, beta, delta, g1, g2, "
               "tau_sat and the measurement bounds %g)", SWING_R_TO_DOUBLE(SWING_R_TICK_MAX),
               v[nv - 1]);
}
