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

void swing_header_input_from_task(const swing_task *task, swing_header_input *in)
{
    swing_model_consts c;
    memset(in, 0, sizeof *in);
    memcpy(in->name, task->name, sizeof in->name);
    in->name[sizeof in->name - 1] = '\0';
    in->n_ctrl = task->n_ctrl;
    in->tick_hz = task->tick_hz > 0 ? (uint32_t)task->tick_hz : 0u;
    swing_model_consts_get(&task->model, &c);
    in->model[0] = c.alpha;
    in->model[1] = c.beta;
    in->model[2] = c.delta;
    in->model[3] = c.g1;
    in->model[4] = c.g2;
    in->model[5] = task->model.b_Nms[0];
    in->model[6] = task->model.b_Nms[1];
    in->tau_max_Nm[0] = task->tau_sat_Nm[0];
    in->tau_max_Nm[1] = task->tau_sat_Nm[1];
    in->err_max_rad = task->watchdog_rad;
    in->meas_q_max_rad = 100.0;
    in->meas_qd_max_rad_s = 100.0;
}

/* ---- values and checksums ----------------------------------------------------------------- */

/* The value list in swing_params field order, with names for messages. */
#define HDR_MAX_VALS (2 * SWING_PARAMS_MAX_CTRL + 1 + 7 + 8 + 2 + 3)

typedef struct value_list {
    double v[HDR_MAX_VALS];
    int n;
} value_list;

static void value_name(const swing_header_input *in, int i, char *out, size_t cap)
{
    static const char *const model[7] = {"alpha", "beta", "delta", "g1", "g2", "b1", "b2"};
    int n = in->n_ctrl;
    if (i < 2 * n)
        snprintf(out, cap, "ctrl[%d][%d]", i / n, i % n);
    else if (i == 2 * n)
        snprintf(out, cap, "tf_s");
    else if ((i -= 2 * n + 1) < 7)
        snprintf(out, cap, "model %s", model[i]);
    else if ((i -= 7) < 8)
        snprintf(out, cap, "K[%d][%d]", i / 4, i % 4);
    else if ((i -= 8) < 2)
        snprintf(out, cap, "tau_max_Nm[%d]", i);
    else
        snprintf(out, cap, "%s", i == 2 ? "err_max_rad" : i == 3 ? "meas_q_max_rad"
                                                                  : "meas_qd_max_rad_s");
}

static void collect(const swing_header_input *in, value_list *vl)
{
    int j, i;
    vl->n = 0;
    for (j = 0; j < 2; j++)
        for (i = 0; i < in->n_ctrl; i++)
            vl->v[vl->n++] = in->ctrl[j][i];
    vl->v[vl->n++] = in->tf_s;
    for (i = 0; i < 7; i++)
        vl->v[vl->n++] = in->model[i];
    for (j = 0; j < 2; j++)
        for (i = 0; i < 4; i++)
            vl->v[vl->n++] = in->K[j][i];
    vl->v[vl->n++] = in->tau_max_Nm[0];
    vl->v[vl->n++] = in->tau_max_Nm[1];
    vl->v[vl->n++] = in->err_max_rad;
    vl->v[vl->n++] = in->meas_q_max_rad;
    vl->v[vl->n++] = in->meas_qd_max_rad_s;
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

static int check_input(const swing_header_input *in, value_list *vl, char *msg, size_t cap)
{
    size_t i, nlen = strnlen(in->name, sizeof in->name);
    double tf_exact;
    int k;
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
    collect(in, vl);
    for (k = 0; k < vl->n; k++) {
        char name[40];
        int32_t q;
        value_name(in, k, name, sizeof name);
        if (!isfinite(vl->v[k])) {
            set_msg(msg, cap, "%s is not finite", name);
            return SWING_STATUS_ENONFINITE;
        }
        if (stores(in, SWING_HEADER_STORAGE_Q16) && q16_of(vl->v[k], &q)) {
            set_msg(msg, cap, "%s = %g does not fit Q16.16 (-32768 .. 32767.99998)", name,
                    vl->v[k]);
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
    value_list vl;
    uint32_t ints[4];
    int rc, s, k;
    if (!in || !sums) {
        set_msg(msg, msg_cap, "no input");
        return SWING_STATUS_EINVAL;
    }
    rc = check_input(in, &vl, msg, msg_cap);
    if (rc)
        return rc;
    ints[0] = SWING_PARAMS_FORMAT;
    ints[1] = (uint32_t)in->n_ctrl;
    ints[2] = in->tick_hz;
    ints[3] = in->ticks_per_seg;
    for (s = 0; s < 3; s++) {
        uint32_t h = 0x811c9dc5u;
        for (k = 0; k < 4; k++)
            h = fnv32_bytes(h, ints[k], 4);
        for (k = 0; k < vl.n; k++) {
            double x = vl.v[k];
            if (s == 0) {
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
    putf(s, "#define SWING_GEN_%s_N_CTRL %d\n\n", up, n);

    PUTS(s, "/* ==== trajectory ========================================================="
           "==================\n");
    putf(s, " * 2 * %d + 1 values: uniform cubic B-spline control points (report eq. 1.20), "
         "then t_f. */\n", n);
    putf(s, "static const swing_pval swing_gen_%s_traj[2 * SWING_GEN_%s_N_CTRL + 1] = {\n", name,
         up);
    putf(s, "    /* joint 1 control points p_0 .. p_%d [rad] */\n", n - 1);
    put_vals(s, in->ctrl[0], n, 0, 4);
    putf(s, "    /* joint 2 control points p_0 .. p_%d [rad] */\n", n - 1);
    put_vals(s, in->ctrl[1], n, 0, 4);
    PUTS(s, "    /* t_f [s] = ticks_per_seg * (n_ctrl - 3) / tick_hz */\n");
    put_vals(s, &in->tf_s, 1, 1, 4);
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
