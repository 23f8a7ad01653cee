/* swing_header.c - renders and atomically writes the generated parameter header
 * (swing_header.h): banner without timestamp, "%.17g" reals inside SWING_PVAL(), FNV-1a 32
 * checksums for double, float and Q16.16 storage exactly as swing_params.h defines them. */
#include <errno.h>
#include <float.h>
#include <fcntl.h>
#include <inttypes.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "swing_afile.h"
#include "swing_header.h"
#include "swing_model.h"
#include "swing_status.h"

#define HDR_MAX_PATH 4096

#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
static void set_msg(char *msg, size_t cap, const char *fmt, ...);

static void set_msg(char *msg, size_t cap, const char *fmt, ...)
{
    va_list ap;
    if (!msg || cap == 0)
        return;
    va_start(ap, fmt);
    vsnprintf(msg, cap, fmt, ap);
    va_end(ap);
}

uint64_t swing_header_hash64(const void *data, size_t len)
{
    const unsigned char *p = data;
    uint64_t h = 0xcbf29ce484222325u;
    size_t i;
    for (i = 0; i < len; i++) {
        h ^= p[i];
        h *= 0x100000001b3u;
    }
    return h;
}

void swing_header_model_consts(const swing_model *mdl, double model[7])
{
    swing_model_consts c;
    swing_model_consts_get(mdl, &c);
    model[0] = c.alpha;
    model[1] = c.beta;
    model[2] = c.delta;
    model[3] = c.g1;
    model[4] = c.g2;
    model[5] = mdl->b_Nms[0];
    model[6] = mdl->b_Nms[1];
}

void swing_header_input_from_task(const swing_task *task, swing_header_input *in)
{
    memset(in, 0, sizeof *in);
    memcpy(in->name, task->name, sizeof in->name);
    in->name[sizeof in->name - 1] = '\0';
    in->n_ctrl = task->n_ctrl;
    in->tick_hz = task->tick_hz > 0 ? (uint32_t)task->tick_hz : 0u;
    swing_header_model_consts(&task->model, in->model);
    in->tau_max_Nm[0] = task->tau_sat_Nm[0];
    in->tau_max_Nm[1] = task->tau_sat_Nm[1];
    in->err_max_rad = task->watchdog_rad;
    in->meas_q_max_rad = 100.0;
    in->meas_qd_max_rad_s = 100.0;
}

/* ---- format v2 sections (docs/runtime.md, "Parameter format v2") ----------------------------- */

int swing_header_set_stop(swing_header_input *in, int n_ctrl,
                          const double ctrl[2][SWING_PARAMS_MAX_CTRL], uint32_t ticks_per_seg,
                          const double model_after[7], char *msg, size_t msg_cap)
{
    swing_header_stop *sp;
    int i, j;
    if (!in || !ctrl || !model_after) {
        set_msg(msg, msg_cap, "no input");
        return SWING_STATUS_EINVAL;
    }
    sp = &in->stop;
    if (n_ctrl < SWING_PARAMS_MIN_CTRL || n_ctrl > SWING_PARAMS_MAX_CTRL || ticks_per_seg < 1 ||
        ticks_per_seg > 65535u || in->tick_hz < 1) {
        set_msg(msg, msg_cap, "stop n_ctrl = %d, ticks_per_seg = %lu, tick_hz = %lu: expected "
                "%d..%d, 1..65535 and tick_hz set first", n_ctrl, (unsigned long)ticks_per_seg,
                (unsigned long)in->tick_hz, SWING_PARAMS_MIN_CTRL, SWING_PARAMS_MAX_CTRL);
        return SWING_STATUS_ERANGE;
    }
    for (j = 0; j < 2; j++) {
        /* the end at rest: the last three points equal. A spline solved with qd = qdd = 0 at
         * its end has them equal to rounding; the runtime holds the last one, so they are
         * stored as the same value (bit-equal in every storage) */
        const double *P = ctrl[j];
        double last = P[n_ctrl - 1], scale = 1.0 + fabs(last);
        if (!(fabs(P[n_ctrl - 2] - last) <= 1e-9 * scale &&
              fabs(P[n_ctrl - 3] - last) <= 1e-9 * scale)) {
            set_msg(msg, msg_cap, "stop ctrl[%d]: the last three points %.17g %.17g %.17g are not "
                    "equal (the stop must end at rest)", j, P[n_ctrl - 3], P[n_ctrl - 2], last);
            return SWING_STATUS_EINVAL;
        }
        for (i = 0; i < n_ctrl; i++)
            sp->ctrl[j][i] = i >= n_ctrl - 3 ? last : P[i];
    }
    sp->n_ctrl = n_ctrl;
    sp->ticks_per_seg = ticks_per_seg;
    sp->tf_s = (double)ticks_per_seg * (double)(n_ctrl - 3) / (double)in->tick_hz;
    for (i = 0; i < 7; i++)
        sp->model[i] = model_after[i];
    in->sections |= SWING_PARAMS_SEC_STOP;
    return SWING_STATUS_OK;
}

/* q, qd, qdd of a uniform cubic B-spline where three consecutive points p[0..2] meet: u = 1
 * of the segment ending with them (t_f), u = 0 of the one starting with them (report eq.
 * 1.20-1.22): (p0 + 4 p1 + p2) / 6, (p2 - p0) / (2 h), (p0 - 2 p1 + p2) / h^2 */
static void spline_end_state(const double *p, double h, double z[3])
{
    z[0] = (p[0] + 4.0 * p[1] + p[2]) / 6.0;
    z[1] = (p[2] - p[0]) / (2.0 * h);
    z[2] = (p[0] - 2.0 * p[1] + p[2]) / (h * h);
}

int swing_header_stop_continuity(const swing_header_input *in, double dev_out[3], char *msg,
                                 size_t msg_cap)
{
    static const char *const what[3] = {"q", "qd", "qdd"};
    static const char *const unit[3] = {"rad", "rad/s", "rad/s^2"};
    double dev[3] = {0.0, 0.0, 0.0}, hm, hs;
    int j, k, i, bad_j = -1, bad_k = -1;
    double bad_a = 0.0, bad_b = 0.0;
    if (dev_out)
        dev_out[0] = dev_out[1] = dev_out[2] = 0.0;
    set_msg(msg, msg_cap, "ok");
    if (!in)
        return SWING_STATUS_EINVAL;
    if (!(in->sections & SWING_PARAMS_SEC_STOP))
        return SWING_STATUS_OK;
    if (in->n_ctrl < SWING_PARAMS_MIN_CTRL || in->n_ctrl > SWING_PARAMS_MAX_CTRL
        || in->stop.n_ctrl < SWING_PARAMS_MIN_CTRL || in->stop.n_ctrl > SWING_PARAMS_MAX_CTRL
        || !(in->tf_s > 0.0) || !(in->stop.tf_s > 0.0)) {
        set_msg(msg, msg_cap, "stop continuity: n_ctrl %d / %d, t_f %g / %g s: expected %d..%d "
                "points and durations > 0", in->n_ctrl, in->stop.n_ctrl, in->tf_s, in->stop.tf_s,
                SWING_PARAMS_MIN_CTRL, SWING_PARAMS_MAX_CTRL);
        return SWING_STATUS_EINVAL;
    }
    hm = in->tf_s / (in->n_ctrl - 3);
    hs = in->stop.tf_s / (in->stop.n_ctrl - 3);
    for (j = 0; j < 2; j++) {
        const double *pm = &in->ctrl[j][in->n_ctrl - 3], *ps = in->stop.ctrl[j];
        double zm[3], zs[3], pmax = 0.0, tol[3];
        for (i = 0; i < 3; i++)
            pmax = fmax(pmax, fmax(fabs(pm[i]), fabs(ps[i])));
        spline_end_state(pm, hm, zm);
        spline_end_state(ps, hs, zs);
        tol[0] = SWING_HEADER_STOP_CONT_TOL * (1.0 + pmax);
        tol[1] = tol[0] * (1.0 / hm + 1.0 / hs);
        tol[2] = 4.0 * tol[0] * (1.0 / (hm * hm) + 1.0 / (hs * hs));
        for (k = 0; k < 3; k++) {
            const double d = fabs(zm[k] - zs[k]);
            if (!(d <= dev[k]))
                dev[k] = d;   /* NaN-safe: a NaN deviation is kept and fails below */
            if (!(d <= tol[k]) && bad_j < 0) {
                bad_j = j;
                bad_k = k;
                bad_a = zm[k];
                bad_b = zs[k];
            }
        }
    }
    if (dev_out)
        for (k = 0; k < 3; k++)
            dev_out[k] = dev[k];
    if (bad_j >= 0) {
        set_msg(msg, msg_cap, "the planned stop does not continue the motion: joint %d %s at "
                "t_f is %.17g %s, the stop starts at %.17g (|difference| %.3g beyond the "
                "tolerance of %g relative to the points)", bad_j + 1, what[bad_k], bad_a,
                unit[bad_k], bad_b, fabs(bad_a - bad_b), SWING_HEADER_STOP_CONT_TOL);
        return SWING_STATUS_EINVAL;
    }
    return SWING_STATUS_OK;
}

void swing_header_set_est(swing_header_input *in, const swing_header_est *est)
{
    in->est = *est;
    in->sections |= SWING_PARAMS_SEC_EST;
}

/* ---- values and checksums ----------------------------------------------------------------- */

/* Every field the checksum covers, in swing_params declaration order (swing_params.h): the
 * uint32_t fields and the reals, each tagged with its field and index for messages. */
#define HDR_MAX_VALS (4 + 2 * (2 * SWING_PARAMS_MAX_CTRL + 1) + 20 + 3 + 7 + 3 + 12)

enum hdr_field {
    HF_FORMAT, HF_N_CTRL, HF_TICK_HZ, HF_TICKS_PER_SEG, HF_CTRL, HF_TF, HF_STOP_CTRL, HF_STOP_TF,
    HF_MODEL, HF_K, HF_TAU_MAX, HF_ERR_MAX, HF_Q_MAX, HF_QD_MAX, HF_SECTIONS, HF_STOP_N_CTRL,
    HF_STOP_TICKS, HF_STOP_MODEL, HF_EST_COUNTS, HF_EST_BITS, HF_EST_GLITCH, HF_EST_L,
    HF_EST_L_HOLD
};

typedef struct value_item {
    double v;          /* the value (a uint32_t field exactly) */
    unsigned char u32; /* 1: a uint32_t field (4 bytes LE), 0: a swing_pval */
    unsigned char field;
    unsigned short idx;
} value_item;

typedef struct value_list {
    value_item it[HDR_MAX_VALS];
    int n;
} value_list;

static void value_name(const value_item *it, char *out, size_t cap)
{
    static const char *const model[7] = {"alpha", "beta", "delta", "g1", "g2", "b1", "b2"};
    int i = it->idx;
    switch (it->field) {
    case HF_CTRL: snprintf(out, cap, "ctrl[%d][%d]", i >> 8, i & 0xFF); break;
    case HF_TF: snprintf(out, cap, "tf_s"); break;
    case HF_STOP_CTRL: snprintf(out, cap, "stop ctrl[%d][%d]", i >> 8, i & 0xFF); break;
    case HF_STOP_TF: snprintf(out, cap, "stop tf_s"); break;
    case HF_MODEL: snprintf(out, cap, "model %s", model[i]); break;
    case HF_STOP_MODEL: snprintf(out, cap, "stop model %s", model[i]); break;
    case HF_K: snprintf(out, cap, "K[%d][%d]", i / 4, i % 4); break;
    case HF_TAU_MAX: snprintf(out, cap, "tau_max_Nm[%d]", i); break;
    case HF_ERR_MAX: snprintf(out, cap, "err_max_rad"); break;
    case HF_Q_MAX: snprintf(out, cap, "meas_q_max_rad"); break;
    case HF_QD_MAX: snprintf(out, cap, "meas_qd_max_rad_s"); break;
    case HF_EST_L: snprintf(out, cap, "est L[%d][%d]", i / 3, i % 3); break;
    case HF_EST_L_HOLD: snprintf(out, cap, "est L_hold[%d][%d]", i / 3, i % 3); break;
    default: snprintf(out, cap, "field %d", it->field); break;
    }
}

static void add(value_list *vl, double v, int u32, int field, int idx)
{
    value_item *it = &vl->it[vl->n++];
    it->v = v;
    it->u32 = (unsigned char)u32;
    it->field = (unsigned char)field;
    it->idx = (unsigned short)idx;
}

static void collect(const swing_header_input *in, value_list *vl)
{
    const swing_header_stop *sp = &in->stop;
    int stop = (in->sections & SWING_PARAMS_SEC_STOP) != 0;
    int est = (in->sections & SWING_PARAMS_SEC_EST) != 0;
    int j, i;
    vl->n = 0;
    add(vl, (double)SWING_PARAMS_FORMAT, 1, HF_FORMAT, 0);
    add(vl, (double)in->n_ctrl, 1, HF_N_CTRL, 0);
    add(vl, (double)in->tick_hz, 1, HF_TICK_HZ, 0);
    add(vl, (double)in->ticks_per_seg, 1, HF_TICKS_PER_SEG, 0);
    for (j = 0; j < 2; j++)
        for (i = 0; i < in->n_ctrl; i++)
            add(vl, in->ctrl[j][i], 0, HF_CTRL, j << 8 | i);
    add(vl, in->tf_s, 0, HF_TF, 0);
    if (stop) { /* the stop's points follow the main ones in traj[] */
        for (j = 0; j < 2; j++)
            for (i = 0; i < sp->n_ctrl; i++)
                add(vl, sp->ctrl[j][i], 0, HF_STOP_CTRL, j << 8 | i);
        add(vl, sp->tf_s, 0, HF_STOP_TF, 0);
    }
    for (i = 0; i < 7; i++)
        add(vl, in->model[i], 0, HF_MODEL, i);
    for (j = 0; j < 2; j++)
        for (i = 0; i < 4; i++)
            add(vl, in->K[j][i], 0, HF_K, j * 4 + i);
    add(vl, in->tau_max_Nm[0], 0, HF_TAU_MAX, 0);
    add(vl, in->tau_max_Nm[1], 0, HF_TAU_MAX, 1);
    add(vl, in->err_max_rad, 0, HF_ERR_MAX, 0);
    add(vl, in->meas_q_max_rad, 0, HF_Q_MAX, 0);
    add(vl, in->meas_qd_max_rad_s, 0, HF_QD_MAX, 0);
    /* format v2 sections: an absent one is all zero */
    add(vl, (double)(in->sections & (SWING_PARAMS_SEC_STOP | SWING_PARAMS_SEC_EST)), 1,
        HF_SECTIONS, 0);
    add(vl, stop ? (double)sp->n_ctrl : 0.0, 1, HF_STOP_N_CTRL, 0);
    add(vl, stop ? (double)sp->ticks_per_seg : 0.0, 1, HF_STOP_TICKS, 0);
    for (i = 0; i < 7; i++)
        add(vl, stop ? sp->model[i] : 0.0, 0, HF_STOP_MODEL, i);
    add(vl, est ? (double)in->est.counts_per_turn : 0.0, 1, HF_EST_COUNTS, 0);
    add(vl, est ? (double)in->est.counter_bits : 0.0, 1, HF_EST_BITS, 0);
    add(vl, est ? (double)in->est.glitch_counts : 0.0, 1, HF_EST_GLITCH, 0);
    for (j = 0; j < 2; j++)
        for (i = 0; i < 3; i++)
            add(vl, est ? in->est.L[j][i] : 0.0, 0, HF_EST_L, j * 3 + i);
    for (j = 0; j < 2; j++)
        for (i = 0; i < 3; i++)
            add(vl, est ? in->est.L_hold[j][i] : 0.0, 0, HF_EST_L_HOLD, j * 3 + i);
}

/* Q16.16 exactly as SWING_PVAL does it: x * 65536 rounded half away from zero, then truncated
 * by the cast; defined only when the sum lies strictly inside (INT32_MIN - 1, INT32_MAX + 1). */
static int q16_of(double x, int32_t *q)
{
    double y = x * 65536.0 + (x >= 0 ? 0.5 : -0.5);
    if (!(y < 2147483648.0 && y > -2147483649.0))
        return -1;
    *q = (int32_t)y;
    return 0;
}

static uint32_t fnv32_bytes(uint32_t h, uint64_t bits, int nbytes)
{
    int k;
    for (k = 0; k < nbytes; k++) {
        h ^= (uint32_t)((bits >> (8 * k)) & 0xffu);
        h *= 0x01000193u;
    }
    return h;
}

/* Does the header support this storage (SWING_HEADER_STORAGE_*)? */
static int stores(const swing_header_input *in, unsigned storage)
{
    return in->storages == 0 || (in->storages & storage) != 0;
}

/* The format v2 sections: known bits only; the stop's sizes, its duration exactly
 * ticks_per_seg (n_ctrl - 3) / tick_hz, at rest at its end (last three points equal). */
static int check_sections(const swing_header_input *in, char *msg, size_t cap)
{
    const swing_header_stop *sp = &in->stop;
    double tf_exact;
    int j;
    if (in->sections & ~(SWING_PARAMS_SEC_STOP | SWING_PARAMS_SEC_EST)) {
        set_msg(msg, cap, "sections = 0x%x: unknown section bits (format v2 knows STOP 0x1, "
                "EST 0x2)", in->sections);
        return SWING_STATUS_EINVAL;
    }
    if (!(in->sections & SWING_PARAMS_SEC_STOP))
        return SWING_STATUS_OK;
    if (sp->n_ctrl < SWING_PARAMS_MIN_CTRL || sp->n_ctrl > SWING_PARAMS_MAX_CTRL ||
        sp->ticks_per_seg < 1 || sp->ticks_per_seg > 65535u) {
        set_msg(msg, cap, "stop n_ctrl = %d, ticks_per_seg = %lu: expected %d..%d and 1..65535",
                sp->n_ctrl, (unsigned long)sp->ticks_per_seg, SWING_PARAMS_MIN_CTRL,
                SWING_PARAMS_MAX_CTRL);
        return SWING_STATUS_ERANGE;
    }
    tf_exact = (double)sp->ticks_per_seg * (double)(sp->n_ctrl - 3) / (double)in->tick_hz;
    if (!(fabs(sp->tf_s - tf_exact) <= 1e-12 * tf_exact)) {
        set_msg(msg, cap, "stop tf_s = %.17g is not ticks_per_seg * (n_ctrl - 3) / tick_hz = "
                "%.17g", sp->tf_s, tf_exact);
        return SWING_STATUS_EINVAL;
    }
    for (j = 0; j < 2; j++) {
        const double *P = sp->ctrl[j];
        int n = sp->n_ctrl;
        if (!(P[n - 1] == P[n - 2] && P[n - 2] == P[n - 3])) {
            set_msg(msg, cap, "stop ctrl[%d]: the last three points %.17g %.17g %.17g are not "
                    "equal (the stop must end at rest)", j, P[n - 3], P[n - 2], P[n - 1]);
            return SWING_STATUS_EINVAL;
        }
    }
    return SWING_STATUS_OK;
}

static int check_input(const swing_header_input *in, value_list *vl, char *msg, size_t cap)
{
    size_t i, nlen = strnlen(in->name, sizeof in->name);
    double tf_exact;
    int k, rc;
    if (nlen == 0 || nlen >= sizeof in->name) {
        set_msg(msg, cap, "task name is empty or longer than %d bytes", (int)sizeof in->name - 1);
        return SWING_STATUS_EINVAL;
    }
    for (i = 0; i < nlen; i++) {
        char c = in->name[i];
        int ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' ||
                 (i > 0 && c >= '0' && c <= '9');
        if (!ok) {
            set_msg(msg, cap, "task name '%.63s' is not a C identifier (letters, digits, '_'; "
                    "rename the task file)", in->name);
            return SWING_STATUS_EINVAL;
        }
    }
    if (in->n_ctrl < SWING_PARAMS_MIN_CTRL || in->n_ctrl > SWING_PARAMS_MAX_CTRL) {
        set_msg(msg, cap, "n_ctrl = %d: expected %d..%d", in->n_ctrl, SWING_PARAMS_MIN_CTRL,
                SWING_PARAMS_MAX_CTRL);
        return SWING_STATUS_ERANGE;
    }
    if (in->tick_hz < 1 || in->ticks_per_seg < 1) {
        set_msg(msg, cap, "tick_hz = %lu, ticks_per_seg = %lu: both must be >= 1",
                (unsigned long)in->tick_hz, (unsigned long)in->ticks_per_seg);
        return SWING_STATUS_ERANGE;
    }
    rc = check_sections(in, msg, cap);
    if (rc)
        return rc;
    collect(in, vl);
    for (k = 0; k < vl->n; k++) {
        char name[40];
        int32_t q;
        if (vl->it[k].u32)
            continue;
        value_name(&vl->it[k], name, sizeof name);
        if (!isfinite(vl->it[k].v)) {
            set_msg(msg, cap, "%s is not finite", name);
            return SWING_STATUS_ENONFINITE;
        }
        if (stores(in, SWING_HEADER_STORAGE_Q16) && q16_of(vl->it[k].v, &q)) {
            set_msg(msg, cap, "%s = %g does not fit Q16.16 (-32768 .. 32767.99998)", name,
                    vl->it[k].v);
            return SWING_STATUS_ERANGE;
        }
    }
    /* swing_params.h promises t_f = ticks_per_seg (n_ctrl - 3) / tick_hz exactly */
    tf_exact = (double)in->ticks_per_seg * (double)(in->n_ctrl - 3) / (double)in->tick_hz;
    if (!(fabs(in->tf_s - tf_exact) <= 1e-12 * tf_exact)) {
        set_msg(msg, cap, "tf_s = %.17g is not ticks_per_seg * (n_ctrl - 3) / tick_hz = %.17g",
                in->tf_s, tf_exact);
        return SWING_STATUS_EINVAL;
    }
    return SWING_STATUS_OK;
}

int swing_header_checksums(const swing_header_input *in, uint32_t sums[3], char *msg,
                           size_t msg_cap)
{
    value_list vls; /* ~3 kB */
    value_list *vl = &vls;
    int rc, s, k;
    if (!in || !sums) {
        set_msg(msg, msg_cap, "no input");
        return SWING_STATUS_EINVAL;
    }
    rc = check_input(in, vl, msg, msg_cap);
    if (rc)
        return rc;
    for (s = 0; s < 3; s++) {
        uint32_t h = 0x811c9dc5u;
        for (k = 0; k < vl->n; k++) {
            double x = vl->it[k].v;
            if (vl->it[k].u32) {
                h = fnv32_bytes(h, (uint32_t)x, 4);
            } else if (s == 0) {
                uint64_t b;
                memcpy(&b, &x, sizeof b);
                h = fnv32_bytes(h, b, 8);
            } else if (s == 1) {
                float f = fabs(x) <= (double)FLT_MAX ? (float)x : 0.0f; /* else: no float build */
                uint32_t b;
                memcpy(&b, &f, sizeof b);
                h = fnv32_bytes(h, b, 4);
            } else {
                int32_t q = 0;
                (void)q16_of(x, &q);   /* range checked above */
                h = fnv32_bytes(h, (uint32_t)q, 4);
            }
        }
        sums[s] = h;
    }
    return SWING_STATUS_OK;
}

/* ---- rendering ------------------------------------------------------------------------------- */

/* Output goes to a buffer (counting what it needs) and/or a stream (noting the first error). */
typedef struct sink {
    char *buf;
    size_t cap, len;
    FILE *fp;
    int io_errno;
    int io_failed;
} sink;

#define PUTS(s, lit) put((s), (lit), sizeof(lit) - 1)

static void put(sink *s, const char *str, size_t n)
{
    if (s->buf && s->len + n < s->cap)
        memcpy(s->buf + s->len, str, n);
    if (s->fp && !s->io_failed && n > 0 && fwrite(str, 1, n, s->fp) != n) {
        s->io_failed = 1;
        s->io_errno = errno;
    }
    s->len += n;
}

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
static void putf(sink *s, const char *fmt, ...);

static void putf(sink *s, const char *fmt, ...)
{
    char tmp[256];
    int n;
    va_list ap;
    va_start(ap, fmt);
    n = vsnprintf(tmp, sizeof tmp, fmt, ap);
    va_end(ap);
    if (n > 0)
        put(s, tmp, (size_t)n < sizeof tmp ? (size_t)n : sizeof tmp - 1);
}

/* "%.17g" always reads back as the same double; a '.0' keeps the literal a double. */
static void fmt_real(double x, char out[40])
{
    int n = snprintf(out, 40, "%.17g", x);
    if (n > 0 && n < 37 && !strpbrk(out, ".e"))
        memcpy(out + n, ".0", 3);
}

/* Comment text: printable ASCII only, and nothing that ends or nests the comment or forms a
 * trigraph ("*" "/", "/" "*", "??"). */
static void put_comment_text(sink *s, const char *text, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++) {
        char c = text[i];
        char next = i + 1 < n ? text[i + 1] : '\0';
        if ((unsigned char)c < 0x20 || (unsigned char)c >= 0x7f)
            c = '?';
        put(s, &c, 1);
        if ((c == '*' && next == '/') || (c == '/' && next == '*') || (c == '?' && next == '?'))
            PUTS(s, " ");
    }
}

/* Two values per line at indent columns; a trailing comma unless it is the last group. */
static void put_vals(sink *s, const double *v, int n, int last_group, int indent)
{
    int i;
    char r[40];
    for (i = 0; i < n; i++) {
        fmt_real(v[i], r);
        putf(s, "%*sSWING_PVAL(%s)%s", i % 2 == 0 ? indent : 1, "", r,
             (last_group && i == n - 1) ? "" : ",");
        if (i % 2 == 1 || i == n - 1)
            PUTS(s, "\n");
    }
}

/* The storages the header supports as a compile-time guard: a build of another storage stops
 * at #error (issue 10). Nothing when it supports all three. */
static void render_storage_guard(const swing_header_input *in, sink *s)
{
    static const char *const name[3] = {"double", "float", "q16"};
    static const char *const id[3] = {"SWING_SCALAR_ID_DOUBLE", "SWING_SCALAR_ID_FLOAT",
                                      "SWING_SCALAR_ID_Q16"};
    char list[32] = "";
    size_t len = 0;
    int i, first = 1;
    if ((in->storages & 0x7u) == 0x7u || in->storages == 0)
        return;
    for (i = 0; i < 3; i++)
        if (in->storages & (1u << i)) {
            int w = snprintf(list + len, sizeof list - len, "%s%s", first ? "" : ", ", name[i]);
            if (w > 0 && (size_t)w < sizeof list - len)
                len += (size_t)w;
            first = 0;
        }
    putf(s, "/* storage guard: this parameter set was checked (swingopt --storage) for %s only */\n"
         "#if !defined(SWING_SCALAR_ID) || (", list);
    for (i = 0, first = 1; i < 3; i++)
        if (in->storages & (1u << i)) {
            putf(s, "%sSWING_SCALAR_ID != %s", first ? "" : " && ", id[i]);
            first = 0;
        }
    putf(s, ")\n#error \"swing_gen_%s.h supports %s storage only (swingopt --storage): "
         "regenerate it for this build\"\n#endif\n\n", in->name, list);
}

/* The planned stop's points in traj[], after t_f (format v2, SWING_PARAMS_SEC_STOP). */
static void render_stop_points(const swing_header_input *in, sink *s)
{
    const swing_header_stop *sp = &in->stop;
    int n = sp->n_ctrl;
    putf(s, "    /* planned stop after t_f: joint 1 control points p_0 .. p_%d [rad] */\n", n - 1);
    put_vals(s, sp->ctrl[0], n, 0, 4);
    putf(s, "    /* planned stop: joint 2 control points p_0 .. p_%d [rad] */\n", n - 1);
    put_vals(s, sp->ctrl[1], n, 0, 4);
    PUTS(s, "    /* planned stop duration [s] = stop.ticks_per_seg * (stop.n_ctrl - 3) / tick_hz "
           "*/\n");
    put_vals(s, &sp->tf_s, 1, 1, 4);
}

/* The format v2 sections of the struct: sections, stop, est (absent: all zero). */
static void render_sections(const swing_header_input *in, const char *up, sink *s)
{
    static const double zero[7] = {0, 0, 0, 0, 0, 0, 0};
    int stop = (in->sections & SWING_PARAMS_SEC_STOP) != 0;
    int est = (in->sections & SWING_PARAMS_SEC_EST) != 0;
    int j, k;
    putf(s, "    %uu, /* sections:%s%s%s */\n", in->sections,
         stop ? " SWING_PARAMS_SEC_STOP" : "", est ? " SWING_PARAMS_SEC_EST" : "",
         (stop || est) ? "" : " none (at rest at t_f: the runtime holds q(t_f))");
    if (stop) {
        PUTS(s, "    /* stop: the planned stop after t_f and the model after t_f (alpha, beta, "
               "delta, g1, g2, b1, b2) */\n");
        putf(s, "    {SWING_GEN_%s_STOP_N_CTRL, %luu, {\n", up,
             (unsigned long)in->stop.ticks_per_seg);
        put_vals(s, in->stop.model, 7, 1, 8);
        PUTS(s, "    }},\n");
    } else {
        PUTS(s, "    /* stop: none */\n    {0u, 0u, {\n");
        put_vals(s, zero, 7, 1, 8);
        PUTS(s, "    }},\n");
    }
    if (est) {
        PUTS(s, "    /* est: counts_per_turn, counter_bits, glitch_counts, L[2][3], L_hold[2][3] "
               "(swing_est.h) */\n");
        putf(s, "    {%luu, %luu, %luu,\n", (unsigned long)in->est.counts_per_turn,
             (unsigned long)in->est.counter_bits, (unsigned long)in->est.glitch_counts);
    } else {
        PUTS(s, "    /* est: none */\n    {0u, 0u, 0u,\n");
    }
    for (k = 0; k < 2; k++) { /* L, then L_hold */
        PUTS(s, "        {\n");
        for (j = 0; j < 2; j++) {
            PUTS(s, "            {\n");
            put_vals(s, !est ? zero : k ? in->est.L_hold[j] : in->est.L[j], 3, 1, 16);
            if (j == 0)
                PUTS(s, "            },\n");
            else
                PUTS(s, "            }\n");
        }
        if (k == 0)
            PUTS(s, "        },\n");
        else
            PUTS(s, "        }\n");
    }
    PUTS(s, "    },\n");
}

static void render(const swing_header_input *in, const uint32_t sums[3], sink *s)
{
    char up[64], r[40];
    const char *name = in->name;
    const char *p, *e;
    size_t i;
    int n = in->n_ctrl;

    for (i = 0; i < sizeof up - 1 && name[i]; i++)
        up[i] = (char)((name[i] >= 'a' && name[i] <= 'z') ? name[i] - 32 : name[i]);
    up[i] = '\0';

    putf(s, "/* swing_gen_%s.h - swingopt parameter header for task \"%s\".\n", name, name);
    PUTS(s, " * DO NOT EDIT: generated by ");
    put_comment_text(s, in->tool_version, strnlen(in->tool_version, sizeof in->tool_version));
    putf(s, ".\n * Regenerate with: make offline TASK=%s\n", name);
    putf(s, " * input:   task file FNV-1a 64 = 0x%016" PRIx64 "\n", in->input_hash);
    putf(s, " * format:  SWING_PARAMS_FORMAT 0x%08lx, %d control points per joint, tick %lu Hz\n",
         (unsigned long)SWING_PARAMS_FORMAT, n, (unsigned long)in->tick_hz);
    PUTS(s, " * storage: SWING_PVAL() per scalar build (-DSWING_SCALAR_DOUBLE, _FLOAT or _Q16);\n"
           " *          the checksum (swing_params.h) is given for all three.\n");
    p = in->summary;
    e = p + strnlen(in->summary, sizeof in->summary);
    if (p < e)
        PUTS(s, " *\n");
    while (p < e) {
        size_t len = 0;
        while (p + len < e && p[len] != '\n')
            len++;
        if (len)
            PUTS(s, " * ");
        else
            PUTS(s, " *");
        put_comment_text(s, p, len);
        PUTS(s, "\n");
        p += len + 1;
    }
    PUTS(s, " */\n");
    putf(s, "#ifndef SWING_GEN_%s_H\n#define SWING_GEN_%s_H\n\n", up, up);
    PUTS(s, "#include \"swing_params.h\"\n\n");
    render_storage_guard(in, s);
    putf(s, "#define SWING_GEN_%s_N_CTRL %d\n", up, n);
    if (in->sections & SWING_PARAMS_SEC_STOP)
        putf(s, "#define SWING_GEN_%s_STOP_N_CTRL %d\n", up, in->stop.n_ctrl);
    PUTS(s, "\n");

    PUTS(s, "/* ==== trajectory ========================================================="
           "==================\n");
    putf(s, " * 2 * %d + 1 values: uniform cubic B-spline control points (report eq. 1.20), "
         "then t_f. */\n", n);
    if (in->sections & SWING_PARAMS_SEC_STOP)
        putf(s, "static const swing_pval swing_gen_%s_traj[2 * SWING_GEN_%s_N_CTRL + 1 + "
             "2 * SWING_GEN_%s_STOP_N_CTRL + 1] = {\n", name, up, up);
    else
        putf(s, "static const swing_pval swing_gen_%s_traj[2 * SWING_GEN_%s_N_CTRL + 1] = {\n",
             name, up);
    putf(s, "    /* joint 1 control points p_0 .. p_%d [rad] */\n", n - 1);
    put_vals(s, in->ctrl[0], n, 0, 4);
    putf(s, "    /* joint 2 control points p_0 .. p_%d [rad] */\n", n - 1);
    put_vals(s, in->ctrl[1], n, 0, 4);
    PUTS(s, "    /* t_f [s] = ticks_per_seg * (n_ctrl - 3) / tick_hz */\n");
    put_vals(s, &in->tf_s, 1, !(in->sections & SWING_PARAMS_SEC_STOP), 4);
    if (in->sections & SWING_PARAMS_SEC_STOP)
        render_stop_points(in, s);
    PUTS(s, "};\n\n");

    PUTS(s, "/* ==== runtime extras ====================================================="
           "==================\n");
    PUTS(s, " * Model constants, LQR gain and limits the runtime needs (swing_params.h). */\n");
    putf(s, "static const swing_params swing_gen_%s = {\n", name);
    PUTS(s, "    SWING_PARAMS_FORMAT,\n");
    putf(s, "    SWING_GEN_%s_N_CTRL, /* n_ctrl */\n", up);
    putf(s, "    %luu, /* tick_hz [Hz] */\n", (unsigned long)in->tick_hz);
    putf(s, "    %luu, /* ticks_per_seg: segment length h in ticks */\n",
         (unsigned long)in->ticks_per_seg);
    putf(s, "    swing_gen_%s_traj,\n", name);
    PUTS(s, "    /* model: alpha, beta, delta [kg m^2], g1, g2 [N m], b1, b2 [N m s/rad] "
           "(eq. A.6) */\n    {\n");
    put_vals(s, in->model, 7, 1, 8);
    PUTS(s, "    },\n");
    PUTS(s, "    /* K: LQR gain, nu x nx, row-major, on e = [q_d - q; qd_d - qd] */\n    {\n");
    for (i = 0; i < 2; i++) {
        PUTS(s, "        {\n");
        put_vals(s, in->K[i], 4, 1, 12);
        if (i == 0)
            PUTS(s, "        },\n");
        else
            PUTS(s, "        }\n");
    }
    PUTS(s, "    },\n");
    PUTS(s, "    /* tau_max_Nm: actuator clip per joint */\n    {\n");
    put_vals(s, in->tau_max_Nm, 2, 1, 8);
    PUTS(s, "    },\n");
    fmt_real(in->err_max_rad, r);
    putf(s, "    SWING_PVAL(%s), /* err_max_rad: tracking-error watchdog */\n", r);
    fmt_real(in->meas_q_max_rad, r);
    putf(s, "    SWING_PVAL(%s), /* meas_q_max_rad: |q| sensor-fault bound */\n", r);
    fmt_real(in->meas_qd_max_rad_s, r);
    putf(s, "    SWING_PVAL(%s), /* meas_qd_max_rad_s: |qd| sensor-fault bound */\n", r);
    render_sections(in, up, s);
    PUTS(s, "    /* checksum: FNV-1a 32 for double, float, q16 storage */\n");
    putf(s, "    SWING_PVAL_CHECKSUM(0x%08lxu, 0x%08lxu, 0x%08lxu)\n", (unsigned long)sums[0],
         (unsigned long)sums[1], (unsigned long)sums[2]);
    PUTS(s, "};\n\n");
    putf(s, "#endif /* SWING_GEN_%s_H */\n", up);
}

int swing_header_render(const swing_header_input *in, char *buf, size_t cap, size_t *len_out,
                        char *msg, size_t msg_cap)
{
    uint32_t sums[3];
    sink s;
    int rc;
    if (len_out)
        *len_out = 0;
    if (buf && cap > 0)
        buf[0] = '\0';
    set_msg(msg, msg_cap, "ok");
    rc = swing_header_checksums(in, sums, msg, msg_cap);
    if (rc)
        return rc;
    memset(&s, 0, sizeof s);
    s.buf = buf;
    s.cap = buf ? cap : 0;
    render(in, sums, &s);
    if (len_out)
        *len_out = s.len;
    if (!buf || s.len >= cap) {
        if (buf && cap > 0)
            buf[0] = '\0';
        set_msg(msg, msg_cap, "buffer of %lu bytes too small: the header needs %lu + 1",
                (unsigned long)cap, (unsigned long)s.len);
        return SWING_STATUS_ENOMEM;
    }
    buf[s.len] = '\0';
    return SWING_STATUS_OK;
}

/* ---- atomic write ------------------------------------------------------------------------------ */

int swing_header_write(const char *path, const swing_header_input *in, char *msg,
                       size_t msg_cap)
{
    uint32_t sums[3];
    swing_afile af;
    sink s;
    int rc;

    if (!path || !in || !*path) {
        set_msg(msg, msg_cap, "no output path given");
        return SWING_STATUS_EINVAL;
    }
    if (strlen(path) >= HDR_MAX_PATH) {
        set_msg(msg, msg_cap, "output path longer than %d bytes", HDR_MAX_PATH - 1);
        return SWING_STATUS_EIO;
    }
    rc = swing_header_checksums(in, sums, msg, msg_cap);   /* validate before touching files */
    if (rc)
        return rc;
    rc = swing_afile_open(&af, path, msg, msg_cap);
    if (rc)
        return rc;
    memset(&s, 0, sizeof s);
    s.fp = af.f;
    render(in, sums, &s);
    rc = swing_afile_commit(&af, s.io_failed ? (s.io_errno ? s.io_errno : EIO) : 0, msg, msg_cap);
    if (rc)
        return rc;
    set_msg(msg, msg_cap, "wrote %s (%lu bytes)", path, (unsigned long)s.len);
    return SWING_STATUS_OK;
}
