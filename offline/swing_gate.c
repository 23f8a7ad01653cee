/* swing_gate.c - the pre-solve gate and the post-solve runtime check of swingopt (swing_gate.h,
 * issue 10). The runtime's own swing_ctrl_init runs on a provisional parameter set that holds
 * what the task fixes (model constants, K, limits, tick rate, the longest segment, a flat
 * reference through the boundary angle of largest |q|): whatever it refuses there it refuses for
 * every trajectory of the task (a trajectory passes through q0 and qf, so its control-point and
 * reference bounds can only be larger; a longer segment than the longest allowed cannot occur). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "swing_ctrl.h"
#include "swing_estdesign.h"
#include "swing_gate.h"
#include "swing_lqr.h"
#include "swing_model.h"
#include "swing_status.h"

/* swing_task.c's tick_hz range is the runtime's (no include of the runtime's config there) */
typedef char swing_gate_tick_hz_matches[SWING_CTRL_MAX_TICK_HZ == 100000u ? 1 : -1];

static const char *const storage_names[3] = {"double", "float", "q16"};

const char *swing_rtgate_name(int storage)
{
    return storage >= 0 && storage < 3 ? storage_names[storage] : "?";
}

int swing_rtgate_check(int storage, const swing_header_input *in, swing_rtgate_why *why)
{
    switch (storage) {
    case SWING_RTGATE_DOUBLE: return swing_rtgate_double(in, why);
    case SWING_RTGATE_FLOAT: return swing_rtgate_float(in, why);
    case SWING_RTGATE_Q16: return swing_rtgate_q16(in, why);
    default: return SWING_STATUS_EINVAL;
    }
}

unsigned swing_gate_storage_mask(const char *s)
{
    int i;
    if (!strcmp(s, "all"))
        return SWING_RTGATE_ALL;
    for (i = 0; i < 3; i++)
        if (!strcmp(s, storage_names[i]))
            return 1u << i;
    return 0;
}

const char *swing_gate_storage_list(unsigned mask, char *buf, size_t cap)
{
    size_t n = 0;
    int i;
    buf[0] = '\0';
    for (i = 0; i < 3; i++)
        if (mask & (1u << i)) {
            snprintf(buf + n, cap - n, "%s%s", n ? ", " : "", storage_names[i]);
            n = strlen(buf);
        }
    return buf;
}

/* ---- blame: the key (the later one set in the file of a group), the others named ------------ */

static int line_of(const swing_task *t, const char *k)
{
    return swing_task_key_line(t, k);
}

/* The key of keys[0..n) set latest in the file (keys[0] if none is set). */
static const char *later_key(const swing_task *t, const char *const *keys, int n)
{
    int i, best = 0;
    for (i = 1; i < n; i++)
        if (line_of(t, keys[i]) > line_of(t, keys[best]))
            best = i;
    return keys[best];
}

#if defined(__GNUC__)
__attribute__((format(printf, 4, 5)))
#endif
static int blame(swing_task_error *err, const swing_task *t, const char *key, const char *fmt,
                 ...);

static int blame(swing_task_error *err, const swing_task *t, const char *key, const char *fmt,
                 ...)
{
    va_list ap;
    err->line = key ? line_of(t, key) : 0;
    snprintf(err->key, sizeof err->key, "%s", key ? key : "");
    va_start(ap, fmt);
    vsnprintf(err->msg, sizeof err->msg, fmt, ap);
    va_end(ap);
    return -1;
}

static int is_c_identifier(const char *s)
{
    size_t i;
    if (!s[0])
        return 0;
    for (i = 0; s[i]; i++) {
        char c = s[i];
        if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' ||
              (i > 0 && c >= '0' && c <= '9')))
            return 0;
    }
    return 1;
}

/* Task keys behind each model constant (swing_model_consts, eq. A.6). */
static const char *const keys_alpha[] = {"I1", "I2", "m1", "r1", "m2", "l1", "r2"};
static const char *const keys_beta[] = {"m2", "l1", "r2"};
static const char *const keys_delta[] = {"I2", "m2", "r2"};
static const char *const keys_g1[] = {"m1", "r1", "m2", "l1", "g"};
static const char *const keys_g2[] = {"m2", "r2", "g"};
static const char *const keys_b1[] = {"b1"};
static const char *const keys_b2[] = {"b2"};
static const char *const keys_model_all[] = {"m1", "m2", "l1", "r1", "r2", "I1", "I2", "g"};
static const char *const keys_lqr[] = {"lqr_q", "lqr_r"};
static const char *const model_what[7] = {
    "alpha = I1 + I2 + m1 r1^2 + m2 (l1^2 + r2^2) [kg m^2]", "beta = m2 l1 r2 [kg m^2]",
    "delta = I2 + m2 r2^2 [kg m^2]", "g1 = (m1 r1 + m2 l1) g [N m]", "g2 = m2 r2 g [N m]",
    "b1 [N m s/rad]", "b2 [N m s/rad]"};

static const char *model_key(const swing_task *t, int i)
{
    static const char *const *const groups[7] = {keys_alpha, keys_beta, keys_delta, keys_g1,
                                                 keys_g2, keys_b1, keys_b2};
    static const int counts[7] = {7, 3, 3, 5, 3, 1, 1};
    return later_key(t, groups[i], counts[i]);
}

static const char *tau_key(const swing_task *t)
{
    return line_of(t, "tau_sat") || !line_of(t, "tau_max") ? "tau_sat" : "tau_max";
}

/* A refusal of storage s on the provisional set, as a task-file error. */
static int blame_rtgate(swing_task_error *err, const swing_task *t, const swing_header_input *h,
                        int s, const swing_rtgate_why *w)
{
    const char *sn = swing_rtgate_name(s);
    int n = h->n_ctrl, i = w->idx;
    switch (w->field) {
    case SWING_RTGATE_F_STORE:
    case SWING_RTGATE_F_BOUND: {
        /* STORE: not representable; BOUND: beyond the float / double init bound B */
        const char *no = w->field == SWING_RTGATE_F_BOUND ? "refuses" : "cannot store";
        if (i < 0)
            return blame(err, t, 0, "the %s runtime %s a value of the format v2 sections: %s",
                         sn, no, w->what);
        if (i < 2 * n) {
            int j = i / n;
            const char *k = (t->target_set || fabs(t->q0[j]) >= fabs(t->qf[j])) ? "q0" : "qf";
            return blame(err, t, k, "theta%d = %g rad: the %s runtime %s it (%s)",
                         j + 1, j ? h->ctrl[1][0] : h->ctrl[0][0], sn, no, w->what);
        }
        if (i == 2 * n)
            return blame(err, t, "tf_max", "the %s runtime %s t_f: %s", sn, no, w->what);
        i -= 2 * n + 1;
        if (i >= 0 && i < 7)
            return blame(err, t, model_key(t, i), "model constant %s: the %s runtime %s it: %s",
                         model_what[i], sn, no, w->what);
        i -= 7;
        if (i >= 0 && i < 8)
            return blame(err, t, later_key(t, keys_lqr, 2), "the LQR gain of lqr_q, lqr_r: the "
                         "%s runtime %s it: %s", sn, no, w->what);
        i -= 8;
        if (i == 0 || i == 1)
            return blame(err, t, tau_key(t), "the %s runtime %s the torque clip: %s", sn, no,
                         w->what);
        if (i == 2)
            return blame(err, t, "watchdog", "the %s runtime %s it: %s", sn, no, w->what);
        return blame(err, t, 0, "the %s runtime %s a sensor bound: %s", sn, no, w->what);
    }
    case SWING_RTGATE_F_LIMIT:
        if (i == 0 || i == 1)
            return blame(err, t, tau_key(t), "joint %d: %s (%s storage)", i + 1, w->what, sn);
        if (i == 2)
            return blame(err, t, "watchdog", "%s (%s storage)", w->what, sn);
        return blame(err, t, 0, "%s (%s storage)", w->what, sn);
    case SWING_RTGATE_F_TICK_HZ:
        return blame(err, t, "tick_hz", "%s", w->what);
    case SWING_RTGATE_F_SEG_TICKS:
    case SWING_RTGATE_F_TF: {
        static const char *const k[3] = {"tf_max", "tick_hz", "n_ctrl"};
        return blame(err, t, later_key(t, k, 3), "%s (the %s runtime; keys tf_min, tf_max, "
                     "tick_hz, n_ctrl)", w->what, sn);
    }
    case SWING_RTGATE_F_DERIVED: {
        static const char *const k[2] = {"tf_max", "tick_hz"};
        return blame(err, t, later_key(t, k, 2), "even the longest segment the task allows "
                     "(tf_max = %g s, n_ctrl %d): %s", t->tf_max_s, n, w->what);
    }
    case SWING_RTGATE_F_EST: {
        static const char *const k[4] = {"encoder_counts", "encoder_bits", "encoder_noise",
                                         "tick_hz"};
        return blame(err, t, later_key(t, k, 4), "the %s runtime's estimator refuses the "
                     "encoder (encoder_counts %d, encoder_bits %d): %s", sn, t->encoder_counts,
                     t->encoder_bits, w->what);
    }
    case SWING_RTGATE_F_MASS:
        return blame(err, t, later_key(t, keys_model_all, 8), "the %s runtime refuses the "
                     "model (keys m1 m2 l1 r1 r2 I1 I2): %s", sn, w->what);
    case SWING_RTGATE_F_TRAJ: {
        static const char *const k[2] = {"q0", "qf"};
        return blame(err, t, later_key(t, k, 2), "the %s runtime refuses even a motion that "
                     "stays at the boundary angles: %s", sn, w->what);
    }
    case SWING_RTGATE_F_GAIN: {
        /* K times the error bounds, times the inertia: blame the later of the keys set */
        static const char *const k[] = {"lqr_q", "lqr_r", "m1", "m2", "l1", "r1", "r2", "I1",
                                        "I2", "watchdog"};
        return blame(err, t, later_key(t, k, 10), "the %s runtime refuses the LQR gain of "
                     "lqr_q = %g %g %g %g, lqr_r = %g %g with this model (alpha %g, delta %g "
                     "kg m^2) and watchdog %g rad: %s", sn, t->lqr_q[0], t->lqr_q[1],
                     t->lqr_q[2], t->lqr_q[3], t->lqr_r[0], t->lqr_r[1], h->model[0],
                     h->model[2], t->watchdog_rad, w->what);
    }
    default: {
        static const char *const k[] = {"m1", "m2", "l1", "r1", "r2", "I1", "I2", "g", "b1",
                                        "b2", "tau_sat", "tau_max", "watchdog", "q0", "qf"};
        return blame(err, t, later_key(t, k, 15), "the %s runtime refuses this task before "
                     "any trajectory: %s", sn, w->what);
    }
    }
}

int swing_gate_task(swing_task *t, unsigned storages, swing_header_input *hin,
                    swing_task_error *err, char *note, size_t note_cap)
{
    const int nseg = t->n_ctrl - 3;
    const double per = (double)nseg / t->tick_hz; /* t_f per tick of segment length */
    const double nmax_rt = (double)SWING_CTRL_MAX_SEG_TICKS;
    double nlo, nhi, G[2], zero[2] = {0.0, 0.0};
    int j, s;

    if (note && note_cap)
        note[0] = '\0';
    if (!is_c_identifier(t->name))
        return blame(err, t, 0, "task name '%s' (the file name without its extension) is not a "
                     "C identifier: the header defines swing_gen_<name>; rename the file "
                     "(letters, digits, '_', not starting with a digit) or give --name NAME",
                     t->name);
    /* whole ticks per segment within [tf_min, tf_max], at most the runtime's 65535 (the solver
     * snaps t_f to N per, swing_opt.c) */
    nlo = ceil(t->tf_min_s / per);
    if (nlo * per < t->tf_min_s)
        nlo += 1.0;
    if (nlo > nmax_rt) {
        static const char *const k[3] = {"tf_min", "tick_hz", "n_ctrl"};
        return blame(err, t, later_key(t, k, 3), "tf_min = %g s at tick_hz = %d and n_ctrl = %d "
                     "needs spline segments of %.0f ticks; the runtime takes at most %.0f ticks "
                     "per segment (SWING_CTRL_MAX_SEG_TICKS): tf_min <= %.9g s, or raise n_ctrl",
                     t->tf_min_s, t->tick_hz, t->n_ctrl, nlo, nmax_rt, nmax_rt * per);
    }
    if (t->tf_max_s > nmax_rt * per) {
        if (line_of(t, "tf_max")) {
            static const char *const k[3] = {"tf_max", "tick_hz", "n_ctrl"};
            return blame(err, t, later_key(t, k, 3), "tf_max = %g s at tick_hz = %d and "
                         "n_ctrl = %d allows spline segments of %.0f ticks; the runtime takes at "
                         "most %.0f ticks per segment (SWING_CTRL_MAX_SEG_TICKS): tf_max <= %.9g "
                         "s, or raise n_ctrl", t->tf_max_s, t->tick_hz, t->n_ctrl,
                         floor(t->tf_max_s / per), nmax_rt, nmax_rt * per);
        }
        if (note && note_cap)
            snprintf(note, note_cap, "tf_max (default %g s) lowered to %.9g s: the runtime takes "
                     "at most %.0f ticks per spline segment at tick_hz = %d, n_ctrl = %d",
                     t->tf_max_s, nmax_rt * per, nmax_rt, t->tick_hz, t->n_ctrl);
        t->tf_max_s = nmax_rt * per;
        if (t->tf_guess_s > t->tf_max_s)
            t->tf_guess_s = t->tf_max_s;
        if (t->tf_min_s > t->tf_max_s) /* cannot happen: nlo <= nmax_rt */
            t->tf_min_s = t->tf_max_s;
    }
    nhi = floor(t->tf_max_s / per);
    if (nhi * per > t->tf_max_s)
        nhi -= 1.0;
    if (nhi < nlo) {
        static const char *const k[3] = {"tf_min", "tf_max", "tick_hz"};
        return blame(err, t, later_key(t, k, 3), "no whole number of ticks per spline segment: "
                     "t_f in [tf_min, tf_max] = [%.9g, %.9g] s must be a multiple of (n_ctrl - 3) "
                     "/ tick_hz = %.9g s (n_ctrl %d, tick_hz %d; keys tf_min, tf_max, tick_hz), "
                     "e.g. %.9g or %.9g s", t->tf_min_s, t->tf_max_s, per, t->n_ctrl, t->tick_hz,
                     nhi * per, nlo * per);
    }

    swing_header_input_from_task(t, hin);
    { /* the estimator section (format v2) when the task has an encoder */
        static const char *const k[3] = {"encoder_counts", "encoder_noise", "tick_hz"};
        char m[256];
        if (swing_estdesign_header(t, hin, m, sizeof m) != SWING_STATUS_OK)
            return blame(err, t, later_key(t, k, 3), "%s", m);
    }
    if (swing_lqr_error_gain(t->lqr_q, t->lqr_r, hin->K) != SWING_STATUS_OK)
        return blame(err, t, later_key(t, keys_lqr, 2), "the Riccati equation has no "
                     "stabilising solution for lqr_q = %g %g %g %g, lqr_r = %g %g (keys lqr_q, "
                     "lqr_r): expected weights > 0 on both angles and lqr_r of a size the "
                     "double solver resolves", t->lqr_q[0], t->lqr_q[1], t->lqr_q[2], t->lqr_q[3],
                     t->lqr_r[0], t->lqr_r[1]);
    for (j = 0; j < 2; j++)
        for (s = 0; s < 4; s++)
            if (!isfinite(hin->K[j][s]))
                return blame(err, t, later_key(t, keys_lqr, 2), "the LQR gain of lqr_q, lqr_r "
                             "is not finite");

    /* the final posture must be holdable within the runtime's clip (rest-to-rest: after t_f the
     * runtime holds qf, so tau_sat >= |G(qf)|) */
    if (t->qf[2] == 0.0 && t->qf[3] == 0.0 && !t->target_set) { /* target: qf is free */
        swing_model_inverse(&t->model, t->qf, zero, zero, G);
        for (j = 0; j < 2; j++)
            if (fabs(G[j]) > t->tau_sat_Nm[j])
                return blame(err, t, tau_key(t), "joint %d: holding the final posture qf takes "
                             "|tau| = %.6g N m (gravity), beyond the runtime's clip tau_sat = %g N "
                             "m: every header of this task would saturate and trip the watchdog "
                             "after t_f", j + 1, fabs(G[j]), t->tau_sat_Nm[j]);
    }

    /* the provisional set: the longest segment, a flat reference at the boundary angle of
     * largest |q| per joint */
    hin->ticks_per_seg = (uint32_t)nhi;
    hin->tf_s = nhi * (double)nseg / (double)t->tick_hz;
    for (j = 0; j < 2; j++) {
        /* with a target the release state is free: only q0 is certain */
        double q = (t->target_set || fabs(t->q0[j]) >= fabs(t->qf[j])) ? t->q0[j] : t->qf[j];
        for (s = 0; s < t->n_ctrl; s++)
            hin->ctrl[j][s] = q;
    }
    for (s = 0; s < 3; s++) {
        swing_rtgate_why w;
        if (!(storages & (1u << s)))
            continue;
        if (swing_rtgate_check(s, hin, &w) != SWING_STATUS_OK)
            return blame_rtgate(err, t, hin, s, &w);
    }
    return 0;
}

int swing_gate_params(const swing_header_input *hin, unsigned storages, int *storage_out,
                      swing_rtgate_why *why)
{
    int s;
    for (s = 0; s < 3; s++) {
        if (!(storages & (1u << s)))
            continue;
        if (swing_rtgate_check(s, hin, why) != SWING_STATUS_OK) {
            if (storage_out)
                *storage_out = s;
            return -1;
        }
    }
    return 0;
}
