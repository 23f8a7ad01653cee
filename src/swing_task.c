/* swing_task.c - the task-file parser: line-oriented "key = value" text with '#' comments and
 * tiny constant expressions (3*pi/4). Robust to arbitrary bytes (it is fuzzed, fuzz/fuzz_task.c);
 * every error names the file, the 1-based line, the key and what was expected (docs/taskfile.md). */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "swing_spline.h"
#include "swing_params.h"
#include "swing_status.h"
#include "swing_task.h"

#define TASK_MAX_LINE 4096               /* bytes per line, terminator excluded */
#define TASK_MAX_FILE (1024L * 1024L)    /* bytes per file */
#define TASK_MAX_NUMS 4                  /* most numbers any key takes */
#define TASK_MAX_DEPTH 32                /* expression nesting: parentheses + unary signs */
#define TASK_PI 3.14159265358979323846

/* ---- the key table ------------------------------------------------------------------------ */

enum key_id {
    KEY_M1, KEY_M2, KEY_L1, KEY_L2, KEY_R1, KEY_R2, KEY_I1, KEY_I2, KEY_B1, KEY_B2, KEY_G,
    KEY_Q0, KEY_QF, KEY_N_CTRL, KEY_TF_GUESS, KEY_TF_MIN, KEY_TF_MAX,
    KEY_TAU_MAX, KEY_TAU_MODE, KEY_TAU_WEIGHT, KEY_TAU_POINTS, KEY_QD_MAX, KEY_QD_MODE,
    KEY_LQR_Q, KEY_LQR_R, KEY_TICK_HZ, KEY_TAU_SAT, KEY_WATCHDOG, KEY_STARTS, KEY_SEED,
    KEY_TAUD_MAX, KEY_OBJECTIVE, KEY_TIME_WEIGHT, KEY_TF, KEY_SMOOTH_ENDS,
    KEY_PAYLOAD_KG, KEY_RELEASE, KEY_STOP_N_CTRL, KEY_STOP_TF_MIN, KEY_STOP_TF_MAX,
    KEY_STOP_Q_MIN, KEY_STOP_Q_MAX, KEY_STOP_OPTIONAL, KEY_STOP_TAU_SHARE,
    KEY_ENC_COUNTS, KEY_ENC_NOISE, KEY_ENC_BITS, KEY_TARGET, KEY_QF_MIN, KEY_QF_MAX,
    KEY_TIME_LIMIT, KEY_TARGET_OBJECTIVE,
    KEY_COUNT
};

enum key_kind { KIND_REAL, KIND_INT, KIND_TAU_MODE, KIND_VEL_MODE, KIND_OBJECTIVE, KIND_SMOOTH,
                KIND_YESNO, KIND_TARGET_OBJ };


/* Range rule for each number: lo < x (lo_open) or lo <= x, and x <= hi. */
typedef struct key_def {
    const char *name;
    int kind;
    int count;            /* numbers expected (1 for the mode words) */
    double lo, hi;
    int lo_open;
    const char *what;     /* what the numbers are, for messages */
} key_def;

#define BIG 1e300
static const key_def key_defs[KEY_COUNT] = {
    {"m1", KIND_REAL, 1, 0.0, BIG, 1, "link 1 mass [kg]"},
    {"m2", KIND_REAL, 1, 0.0, BIG, 1, "link 2 mass [kg]"},
    {"l1", KIND_REAL, 1, 0.0, BIG, 1, "link 1 length [m]"},
    {"l2", KIND_REAL, 1, 0.0, BIG, 1, "link 2 length [m]"},
    {"r1", KIND_REAL, 1, 0.0, BIG, 0, "joint 1 to link 1 centre of mass [m]"},
    {"r2", KIND_REAL, 1, 0.0, BIG, 0, "joint 2 to link 2 centre of mass [m]"},
    {"I1", KIND_REAL, 1, 0.0, BIG, 0, "link 1 inertia about its centre of mass [kg m^2]"},
    {"I2", KIND_REAL, 1, 0.0, BIG, 0, "link 2 inertia about its centre of mass [kg m^2]"},
    {"b1", KIND_REAL, 1, 0.0, BIG, 0, "joint 1 viscous damping [N m s/rad]"},
    {"b2", KIND_REAL, 1, 0.0, BIG, 0, "joint 2 viscous damping [N m s/rad]"},
    {"g", KIND_REAL, 1, 0.0, BIG, 0, "gravity [m/s^2]"},
    {"q0", KIND_REAL, 4, -BIG, BIG, 0, "theta1 theta2 theta1_dot theta2_dot"},
    {"qf", KIND_REAL, 4, -BIG, BIG, 0, "theta1 theta2 theta1_dot theta2_dot"},
    {"n_ctrl", KIND_INT, 1, SWING_PARAMS_MIN_CTRL, SWING_PARAMS_MAX_CTRL, 0,
     "control points per joint"},
    {"tf_guess", KIND_REAL, 1, 0.0, BIG, 1, "initial guess of t_f [s]"},
    {"tf_min", KIND_REAL, 1, 0.0, BIG, 1, "lower bound of t_f [s]"},
    {"tf_max", KIND_REAL, 1, 0.0, BIG, 1, "upper bound of t_f [s]"},
    {"tau_max", KIND_REAL, 2, 0.0, BIG, 1, "joint 1, joint 2 torque bound [N m]"},
    {"tau_mode", KIND_TAU_MODE, 1, 0.0, 0.0, 0, "hard, soft or none"},
    {"tau_weight", KIND_REAL, 1, 0.0, BIG, 1, "soft torque-penalty weight W"},
    {"tau_points", KIND_INT, 1, 2.0, 200.0, 0, "torque-constraint points per segment"},
    {"qd_max", KIND_REAL, 2, 0.0, BIG, 1, "joint 1, joint 2 velocity bound [rad/s]"},
    {"qd_mode", KIND_VEL_MODE, 1, 0.0, 0.0, 0, "hull, pointwise or none"},
    {"lqr_q", KIND_REAL, 4, 0.0, BIG, 0, "Q diagonal on e1 e2 e1_dot e2_dot"},
    {"lqr_r", KIND_REAL, 2, 0.0, BIG, 1, "R diagonal on joint 1, joint 2"},
    /* the runtime's range (SWING_CTRL_MAX_TICK_HZ, checked in offline/swing_gate.c) */
    {"tick_hz", KIND_INT, 1, 1.0, 100000.0, 0, "control tick rate [Hz], the runtime's range"},
    {"tau_sat", KIND_REAL, 2, 0.0, BIG, 1, "joint 1, joint 2 runtime torque clip [N m]"},
    {"watchdog", KIND_REAL, 1, 0.0, BIG, 1, "tracking-error bound [rad]"},
    {"starts", KIND_INT, 1, 1.0, 100000.0, 0, "multi-start count"},
    {"seed", KIND_INT, 1, 0.0, 4294967295.0, 0, "multi-start seed"},
    {"taud_max", KIND_REAL, 2, 0.0, BIG, 1, "joint 1, joint 2 torque-rate bound [N m/s]"},
    {"objective", KIND_OBJECTIVE, 1, 0.0, 0.0, 0, "effort, time or effort+time"},
    {"time_weight", KIND_REAL, 1, 0.0, BIG, 1, "weight w of J + w t_f [N^2 m^2 s per s]"},
    {"tf", KIND_REAL, 1, 0.0, BIG, 1, "fixed duration t_f [s]"},
    {"smooth_ends", KIND_SMOOTH, 1, 0.0, 0.0, 0, "none, start, end or both"},
    {"payload_kg", KIND_REAL, 1, 0.0, BIG, 0, "point mass at the tip of link 2 [kg]"},
    {"release", KIND_YESNO, 1, 0.0, 0.0, 0, "yes or no"},
    {"stop_n_ctrl", KIND_INT, 1, 6.0, SWING_PARAMS_MAX_CTRL, 0,
     "planned-stop control points per joint"},
    {"stop_tf_min", KIND_REAL, 1, 0.0, BIG, 1, "lower bound of the stop's duration [s]"},
    {"stop_tf_max", KIND_REAL, 1, 0.0, BIG, 1, "upper bound of the stop's duration [s]"},
    {"stop_q_min", KIND_REAL, 2, -BIG, BIG, 0, "theta1 theta2 lower bound of the stop's end [rad]"},
    {"stop_q_max", KIND_REAL, 2, -BIG, BIG, 0, "theta1 theta2 upper bound of the stop's end [rad]"},
    {"stop_optional", KIND_YESNO, 1, 0.0, 0.0, 0, "yes or no"},
    {"stop_tau_share", KIND_REAL, 1, 0.0, 1.0, 1,
     "share of the torque bound the planned stop is planned to (0 < share <= 1)"},
    {"encoder_counts", KIND_INT, 1, 0.0, 1048576.0, 0,
     "encoder counts per turn (0: no estimator; else 32..1048576)"},
    {"encoder_noise", KIND_REAL, 1, 0.0, 1000.0, 0, "rms count noise beyond quantisation [counts]"},
    {"encoder_bits", KIND_INT, 1, 8.0, 32.0, 0, "encoder counter width [bits]"},
    {"target", KIND_REAL, 2, -BIG, BIG, 0, "landing point x y [m] of the released payload"},
    {"qf_min", KIND_REAL, 4, -BIG, BIG, 0, "lower bound of the release state theta1 theta2 "
     "theta1_dot theta2_dot"},
    {"qf_max", KIND_REAL, 4, -BIG, BIG, 0, "upper bound of the release state theta1 theta2 "
     "theta1_dot theta2_dot"},
    {"time_limit", KIND_REAL, 1, 0.0, 1e6, 1, "solve time limit [s]"},
    {"target_objective", KIND_TARGET_OBJ, 1, 0.0, 0.0, 0, "motion or motion+stop"},
};

typedef char swing_task_key_table_fits[KEY_COUNT <= SWING_TASK_MAX_KEYS ? 1 : -1];

/* ---- errors --------------------------------------------------------------------------------- */

static void copy_str(char *dst, size_t cap, const char *src, size_t len)
{
    if (len >= cap)
        len = cap - 1;
    memcpy(dst, src, len);
    dst[len] = '\0';
}

/* Fill err (line 0 = whole file); returns SWING_STATUS_EPARSE. fmt is printf-like. */
#if defined(__GNUC__)
__attribute__((format(printf, 5, 6)))
#endif
static int fail(swing_task_error *err, int line, const char *key, size_t key_len,
                const char *fmt, ...);

static int fail(swing_task_error *err, int line, const char *key, size_t key_len,
                const char *fmt, ...)
{
    va_list ap;
    err->line = line;
    copy_str(err->key, sizeof err->key, key ? key : "", key ? key_len : 0);
    va_start(ap, fmt);
    vsnprintf(err->msg, sizeof err->msg, fmt, ap);
    va_end(ap);
    return SWING_STATUS_EPARSE;
}

/* A short printable excerpt of user text for a message (input is already checked to be
 * printable ASCII outside comments; this is a second guard). */
static void excerpt(char *dst, size_t cap, const char *s, size_t len)
{
    size_t i, n = 0, lim = cap > 4 ? cap - 4 : 0;
    for (i = 0; i < len && n < lim; i++) {
        unsigned char c = (unsigned char)s[i];
        dst[n++] = (c >= 0x20 && c < 0x7f) ? (char)c : '?';
    }
    if (i < len && cap >= 4) {
        memcpy(dst + n, "...", 3);
        n += 3;
    }
    if (cap > 0)
        dst[n < cap ? n : cap - 1] = '\0';
}

/* ---- expressions: number | pi | ( expr ) with unary +-, then * /, then + - ---------------------- */

typedef struct expr {
    const char *s, *end;
    int depth;
    char msg[160];
} expr;

static int is_digit(int c) { return c >= '0' && c <= '9'; }
static int is_alpha(int c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
static int is_space(int c) { return c == ' ' || c == '\t'; }

static int expr_sum(expr *e, double *v);

/* Blanks only occur inside parentheses: the value was split at the others. */
static void expr_skip(expr *e)
{
    while (e->s < e->end && is_space((unsigned char)*e->s))
        e->s++;
}

static int expr_fail(expr *e, const char *what)
{
    snprintf(e->msg, sizeof e->msg, "%s", what);
    return -1;
}

static int expr_number(expr *e, double *v)
{
    /* decimal only: digits [. digits] [e[+-]digits]; strtod alone would also take hex, inf and
     * nan, and a locale's decimal comma. */
    const char *p = e->s, *start = e->s;
    char buf[TASK_MAX_LINE + 1];
    size_t n;
    int digits = 0;
    while (p < e->end && is_digit((unsigned char)*p)) {
        p++;
        digits++;
    }
    if (p < e->end && *p == '.') {
        p++;
        while (p < e->end && is_digit((unsigned char)*p)) {
            p++;
            digits++;
        }
    }
    if (digits == 0)
        return expr_fail(e, "a '.' must be followed or preceded by digits");
    if (p < e->end && (*p == 'e' || *p == 'E')) {
        const char *q = p + 1;
        if (q < e->end && (*q == '+' || *q == '-'))
            q++;
        if (q >= e->end || !is_digit((unsigned char)*q))
            return expr_fail(e, "exponent needs digits (e.g. 1e-3)");
        while (q < e->end && is_digit((unsigned char)*q))
            q++;
        p = q;
    }
    n = (size_t)(p - start);
    if (n > TASK_MAX_LINE)
        return expr_fail(e, "number too long");
    memcpy(buf, start, n);
    buf[n] = '\0';
    errno = 0;
    *v = strtod(buf, NULL);
    if (!isfinite(*v) || (errno == ERANGE && fabs(*v) > 1.0))
        return expr_fail(e, "number too large for a double");
    e->s = p;
    return 0;
}

static int expr_primary(expr *e, double *v)
{
    unsigned char c;
    expr_skip(e);
    if (e->s >= e->end)
        return expr_fail(e, "expected a number, 'pi' or '(' but the value ended");
    c = (unsigned char)*e->s;
    if (c == '(') {
        if (++e->depth > TASK_MAX_DEPTH)
            return expr_fail(e, "expression nested too deeply");
        e->s++;
        if (expr_sum(e, v))
            return -1;
        expr_skip(e);
        if (e->s >= e->end || *e->s != ')')
            return expr_fail(e, "missing ')'");
        e->s++;
        e->depth--;
    } else if (is_digit(c) || c == '.') {
        if (expr_number(e, v))
            return -1;
    } else if (is_alpha(c)) {
        const char *w = e->s;
        size_t n;
        while (e->s < e->end && (is_alpha((unsigned char)*e->s) || is_digit((unsigned char)*e->s)))
            e->s++;
        n = (size_t)(e->s - w);
        if (n == 2 && memcmp(w, "pi", 2) == 0) {
            *v = TASK_PI;
        } else {
            char word[24];
            size_t i;
            excerpt(word, sizeof word, w, n);
            for (i = 0; word[i]; i++)
                word[i] = (char)((word[i] >= 'A' && word[i] <= 'Z') ? word[i] + 32 : word[i]);
            if (!strcmp(word, "nan") || !strcmp(word, "inf") || !strcmp(word, "infinity"))
                return expr_fail(e, "NaN and infinity are not allowed: expected a finite number");
            excerpt(word, sizeof word, w, n);
            snprintf(e->msg, sizeof e->msg, "unknown name '%s' (the only name allowed is 'pi')",
                     word);
            return -1;
        }
    } else if (c == ')') {
        return expr_fail(e, "unexpected ')'");
    } else if (c == '*' || c == '/') {
        snprintf(e->msg, sizeof e->msg, "unexpected '%c' (write expressions with no blanks "
                 "outside parentheses: 3*pi/4 or (3 * pi / 4))", (char)c);
        return -1;
    } else {
        snprintf(e->msg, sizeof e->msg, "unexpected character '%c'",
                 (c >= 0x20 && c < 0x7f) ? (char)c : '?');
        return -1;
    }
    /* "2pi" or "3(4)": say how to write it */
    if (e->s < e->end && (is_alpha((unsigned char)*e->s) || is_digit((unsigned char)*e->s) ||
                          *e->s == '(' || *e->s == '.'))
        return expr_fail(e, "missing operator (write products with '*', e.g. 2*pi)");
    return 0;
}

static int expr_unary(expr *e, double *v)
{
    expr_skip(e);
    if (e->s < e->end && (*e->s == '-' || *e->s == '+')) {
        int neg = *e->s == '-';
        int rc;
        if (++e->depth > TASK_MAX_DEPTH)
            return expr_fail(e, "expression nested too deeply");
        e->s++;
        rc = expr_unary(e, v);
        e->depth--;
        if (rc)
            return rc;
        if (neg)
            *v = -*v;
        return 0;
    }
    return expr_primary(e, v);
}

static int expr_product(expr *e, double *v)
{
    if (expr_unary(e, v))
        return -1;
    expr_skip(e);
    while (e->s < e->end && (*e->s == '*' || *e->s == '/')) {
        char op = *e->s++;
        double r;
        if (expr_unary(e, &r))
            return -1;
        if (op == '/' && r == 0.0)
            return expr_fail(e, "division by zero");
        *v = op == '*' ? *v * r : *v / r;
        if (!isfinite(*v))
            return expr_fail(e, "result overflows a double");
        expr_skip(e);
    }
    return 0;
}

static int expr_sum(expr *e, double *v)
{
    if (expr_product(e, v))
        return -1;
    expr_skip(e);
    while (e->s < e->end && (*e->s == '+' || *e->s == '-')) {
        char op = *e->s++;
        double r;
        if (expr_product(e, &r))
            return -1;
        *v = op == '+' ? *v + r : *v - r;
        if (!isfinite(*v))
            return expr_fail(e, "result overflows a double");
        expr_skip(e);
    }
    return 0;
}

/* Evaluate one item (no blanks outside parentheses). Returns 0 or -1 with msg set. */
static int expr_eval(const char *s, size_t len, double *v, char *msg, size_t msg_cap)
{
    expr e;
    e.s = s;
    e.end = s + len;
    e.depth = 0;
    e.msg[0] = '\0';
    if (expr_sum(&e, v) == 0) {
        if (e.s == e.end)
            return 0;
        expr_fail(&e, *e.s == ')' ? "unexpected ')'" : "trailing characters after the number");
    }
    snprintf(msg, msg_cap, "%s", e.msg);
    return -1;
}

/* ---- helpers for keys and lines ---------------------------------------------------------------- */

static int find_key(const char *k, size_t n)
{
    int i;
    for (i = 0; i < KEY_COUNT; i++)
        if (strlen(key_defs[i].name) == n && memcmp(key_defs[i].name, k, n) == 0)
            return i;
    return -1;
}

/* Edit distance, case-insensitive, bounded to short keys (longer ones never match closely). */
static int key_distance(const char *a, size_t na, const char *b)
{
    int row[40], i, j;
    size_t nb = strlen(b);
    if (na >= 39 || nb >= 39)
        return 99;
    for (j = 0; j <= (int)nb; j++)
        row[j] = j;
    for (i = 1; i <= (int)na; i++) {
        int diag = row[0];
        row[0] = i;
        for (j = 1; j <= (int)nb; j++) {
            int ca = (unsigned char)a[i - 1], cb = (unsigned char)b[j - 1];
            int up = row[j], best;
            if (ca >= 'A' && ca <= 'Z')
                ca += 32;
            if (cb >= 'A' && cb <= 'Z')
                cb += 32;
            best = diag + (ca != cb);
            if (up + 1 < best)
                best = up + 1;
            if (row[j - 1] + 1 < best)
                best = row[j - 1] + 1;
            diag = up;
            row[j] = best;
        }
    }
    return row[nb];
}

static const char *suggest_key(const char *k, size_t n)
{
    int i, best = -1, best_d = 99;
    for (i = 0; i < KEY_COUNT; i++) {
        int d = key_distance(k, n, key_defs[i].name);
        if (d < best_d) {
            best_d = d;
            best = i;
        }
    }
    /* one edit for short keys, two for longer ones: "tfmax" -> tf_max, "M1" -> m1 */
    if (best >= 0 && (best_d <= 1 || (best_d == 2 && n >= 5)))
        return key_defs[best].name;
    return NULL;
}

static void task_name_from(const char *fname, char *name, size_t cap)
{
    const char *base = fname, *p, *dot = NULL;
    for (p = fname; *p; p++)
        if (*p == '/')
            base = p + 1;
    for (p = base; *p; p++)
        if (*p == '.' && p != base)
            dot = p;
    copy_str(name, cap, base, dot ? (size_t)(dot - base) : strlen(base));
}

typedef struct parse_state {
    const char *file;
    swing_task t;
    int line_of[KEY_COUNT];   /* 0 = not set in the file */
    swing_task_error *err;
} parse_state;

/* Store the parsed numbers of key id into the task. */
static void apply_numbers(swing_task *t, int id, const double *v)
{
    swing_model *m = &t->model;
    switch (id) {
    case KEY_M1: m->m_kg[0] = v[0]; break;
    case KEY_M2: m->m_kg[1] = v[0]; break;
    case KEY_L1: m->l_m[0] = v[0]; break;
    case KEY_L2: m->l_m[1] = v[0]; break;
    case KEY_R1: m->r_m[0] = v[0]; break;
    case KEY_R2: m->r_m[1] = v[0]; break;
    case KEY_I1: m->I_kgm2[0] = v[0]; break;
    case KEY_I2: m->I_kgm2[1] = v[0]; break;
    case KEY_B1: m->b_Nms[0] = v[0]; break;
    case KEY_B2: m->b_Nms[1] = v[0]; break;
    case KEY_G: m->g_m_s2 = v[0]; break;
    case KEY_Q0: memcpy(t->q0, v, sizeof t->q0); break;
    case KEY_QF: memcpy(t->qf, v, sizeof t->qf); break;
    case KEY_N_CTRL: t->n_ctrl = (int)v[0]; break;
    case KEY_TF_GUESS: t->tf_guess_s = v[0]; break;
    case KEY_TF_MIN: t->tf_min_s = v[0]; break;
    case KEY_TF_MAX: t->tf_max_s = v[0]; break;
    case KEY_TAU_MAX: memcpy(t->tau_max_Nm, v, sizeof t->tau_max_Nm); break;
    case KEY_TAU_WEIGHT: t->tau_weight = v[0]; break;
    case KEY_TAU_POINTS: t->tau_points = (int)v[0]; break;
    case KEY_QD_MAX: memcpy(t->qd_max_rad_s, v, sizeof t->qd_max_rad_s); break;
    case KEY_LQR_Q: memcpy(t->lqr_q, v, sizeof t->lqr_q); break;
    case KEY_LQR_R: memcpy(t->lqr_r, v, sizeof t->lqr_r); break;
    case KEY_TICK_HZ: t->tick_hz = (int)v[0]; break;
    case KEY_TAU_SAT: memcpy(t->tau_sat_Nm, v, sizeof t->tau_sat_Nm); break;
    case KEY_WATCHDOG: t->watchdog_rad = v[0]; break;
    case KEY_STARTS: t->starts = (int)v[0]; break;
    case KEY_SEED: t->seed = (unsigned long)v[0]; break;
    case KEY_TAUD_MAX: memcpy(t->taud_max_Nm_s, v, sizeof t->taud_max_Nm_s); break;
    case KEY_TIME_WEIGHT: t->time_weight = v[0]; break;
    case KEY_TF: t->tf_guess_s = t->tf_min_s = t->tf_max_s = v[0]; break;
    case KEY_PAYLOAD_KG: t->payload_kg = v[0]; break;
    case KEY_STOP_N_CTRL: t->stop_n_ctrl = (int)v[0]; break;
    case KEY_STOP_TF_MIN: t->stop_tf_min_s = v[0]; break;
    case KEY_STOP_TF_MAX: t->stop_tf_max_s = v[0]; break;
    case KEY_STOP_Q_MIN: memcpy(t->stop_q_min, v, sizeof t->stop_q_min); break;
    case KEY_STOP_Q_MAX: memcpy(t->stop_q_max, v, sizeof t->stop_q_max); break;
    case KEY_STOP_TAU_SHARE: t->stop_tau_share = v[0]; break;
    case KEY_ENC_COUNTS: t->encoder_counts = (int)v[0]; break;
    case KEY_ENC_NOISE: t->encoder_noise = v[0]; break;
    case KEY_ENC_BITS: t->encoder_bits = (int)v[0]; break;
    case KEY_TARGET: memcpy(t->target_xy_m, v, sizeof t->target_xy_m); t->target_set = 1; break;
    case KEY_QF_MIN: memcpy(t->qf_min, v, sizeof t->qf_min); break;
    case KEY_QF_MAX: memcpy(t->qf_max, v, sizeof t->qf_max); break;
    case KEY_TIME_LIMIT: t->time_limit_s = v[0]; break;
    default: break;
    }
}

static int is_word(const char *v, size_t n, const char *w)
{
    return strlen(w) == n && memcmp(v, w, n) == 0;
}

/* Parse the value text of key id (trimmed, non-empty, printable ASCII). */
static int parse_value(parse_state *ps, int line, int id, const char *val, size_t vlen)
{
    const key_def *kd = &key_defs[id];
    const char *kname = kd->name;
    size_t klen = strlen(kname);
    double v[TASK_MAX_NUMS] = {0.0, 0.0, 0.0, 0.0};
    size_t i = 0;
    int n = 0;
    char ex[48];

    if (kd->kind == KIND_YESNO) {
        int yes;
        if (is_word(val, vlen, "yes"))
            yes = 1;
        else if (is_word(val, vlen, "no"))
            yes = 0;
        else {
            excerpt(ex, sizeof ex, val, vlen);
            return fail(ps->err, line, kname, klen, "expected yes or no, got '%s'", ex);
        }
        if (id == KEY_RELEASE)
            ps->t.release = yes;
        else
            ps->t.stop_optional = yes;
        return SWING_STATUS_OK;
    }
    if (kd->kind == KIND_TAU_MODE || kd->kind == KIND_VEL_MODE || kd->kind == KIND_OBJECTIVE
        || kd->kind == KIND_SMOOTH || kd->kind == KIND_TARGET_OBJ) {
        if (kd->kind == KIND_TARGET_OBJ) {
            if (is_word(val, vlen, "motion"))
                ps->t.target_objective = SWING_TARGET_OBJ_MOTION;
            else if (is_word(val, vlen, "motion+stop"))
                ps->t.target_objective = SWING_TARGET_OBJ_MOTION_STOP;
            else
                goto bad_word;
        } else if (kd->kind == KIND_OBJECTIVE) {
            if (is_word(val, vlen, "effort"))
                ps->t.objective = SWING_OBJ_EFFORT;
            else if (is_word(val, vlen, "time"))
                ps->t.objective = SWING_OBJ_TIME;
            else if (is_word(val, vlen, "effort+time"))
                ps->t.objective = SWING_OBJ_EFFORT_TIME;
            else
                goto bad_word;
        } else if (kd->kind == KIND_SMOOTH) {
            if (is_word(val, vlen, "none"))
                ps->t.smooth_ends = 0;
            else if (is_word(val, vlen, "start"))
                ps->t.smooth_ends = SWING_SMOOTH_START;
            else if (is_word(val, vlen, "end"))
                ps->t.smooth_ends = SWING_SMOOTH_END;
            else if (is_word(val, vlen, "both"))
                ps->t.smooth_ends = SWING_SMOOTH_START | SWING_SMOOTH_END;
            else
                goto bad_word;
        } else if (kd->kind == KIND_TAU_MODE) {
            if (is_word(val, vlen, "hard"))
                ps->t.tau_mode = SWING_TAU_HARD;
            else if (is_word(val, vlen, "soft"))
                ps->t.tau_mode = SWING_TAU_SOFT;
            else if (is_word(val, vlen, "none"))
                ps->t.tau_mode = SWING_TAU_NONE;
            else
                goto bad_word;
        } else {
            if (is_word(val, vlen, "hull"))
                ps->t.vel_mode = SWING_VEL_HULL;
            else if (is_word(val, vlen, "pointwise"))
                ps->t.vel_mode = SWING_VEL_POINTWISE;
            else if (is_word(val, vlen, "none"))
                ps->t.vel_mode = SWING_VEL_NONE;
            else
                goto bad_word;
        }
        return SWING_STATUS_OK;
    bad_word:
        excerpt(ex, sizeof ex, val, vlen);
        return fail(ps->err, line, kname, klen, "expected one of %s, got '%s'", kd->what, ex);
    }

    /* numbers: split at whitespace outside parentheses */
    while (i < vlen) {
        size_t start, depth = 0;
        char emsg[160];
        double x;
        while (i < vlen && is_space((unsigned char)val[i]))
            i++;
        if (i >= vlen)
            break;
        start = i;
        while (i < vlen && (depth > 0 || !is_space((unsigned char)val[i]))) {
            if (val[i] == '(')
                depth++;
            else if (val[i] == ')' && depth > 0)
                depth--;
            i++;
        }
        n++;
        if (n > kd->count)
            continue;   /* count them all for the message */
        excerpt(ex, sizeof ex, val + start, i - start);
        if (expr_eval(val + start, i - start, &x, emsg, sizeof emsg)) {
            if (kd->count == 1)
                return fail(ps->err, line, kname, klen, "malformed number '%s': %s", ex, emsg);
            return fail(ps->err, line, kname, klen, "malformed number %d '%s': %s", n, ex, emsg);
        }
        v[n - 1] = x;
    }
    if (n != kd->count) {
        if (n > kd->count && kd->count == 1 &&
            (memchr(val, '*', vlen) || memchr(val, '/', vlen) || memchr(val, '+', vlen)))
            return fail(ps->err, line, kname, klen,
                        "expected 1 number (%s), got %d: write an expression without spaces "
                        "(3*pi/4) or in parentheses", kd->what, n);
        return fail(ps->err, line, kname, klen, "expected %d number%s (%s), got %d", kd->count,
                    kd->count == 1 ? "" : "s", kd->what, n);
    }
    for (n = 0; n < kd->count; n++) {
        double x = v[n];
        char pos[48] = "";
        if (kd->count > 1)
            snprintf(pos, sizeof pos, " (number %d of %d)", n + 1, kd->count);
        if (kd->kind == KIND_INT) {
            if (x != floor(x) || x < kd->lo || x > kd->hi)
                return fail(ps->err, line, kname, klen, "expected an integer in %.0f..%.0f (%s), "
                            "got %.17g", kd->lo, kd->hi, kd->what, x);
        } else if (kd->lo_open ? !(x > kd->lo) : !(x >= kd->lo)) {
            return fail(ps->err, line, kname, klen, "value %g%s out of range: expected %s %g (%s)",
                        x, pos, kd->lo_open ? ">" : ">=", kd->lo, kd->what);
        } else if (x > kd->hi) {
            return fail(ps->err, line, kname, klen, "value %g%s out of range: expected <= %g (%s)",
                        x, pos, kd->hi, kd->what);
        }
    }
    apply_numbers(&ps->t, id, v);
    return SWING_STATUS_OK;
}

/* One line without its terminator. */
static int parse_line(parse_state *ps, int line, const char *s, size_t len)
{
    size_t i, comment = len, k0, k1, v0, v1;
    int id;
    char ex[48];

    /* the key, if the line starts with one, for messages about the line itself */
    for (k0 = 0; k0 < len && is_space((unsigned char)s[k0]); k0++)
        ;
    for (k1 = k0; k1 < len && (is_alpha((unsigned char)s[k1]) ||
                               (k1 > k0 && is_digit((unsigned char)s[k1])));
         k1++)
        ;
    if (len > TASK_MAX_LINE)
        return fail(ps->err, line, s + k0, k1 - k0,
                    "line is %lu bytes long; at most %d bytes per line are allowed",
                    (unsigned long)len, TASK_MAX_LINE);
    for (i = 0; i < len; i++) {
        unsigned char c = (unsigned char)s[i];
        if (c == '#' && comment == len)
            comment = i;
        if ((c < 0x20 && c != '\t') || c == 0x7f)
            return fail(ps->err, line, i < comment ? s + k0 : NULL, k1 - k0,
                        "control byte 0x%02X at column %lu: a task file is plain text", c,
                        (unsigned long)i + 1);
        if (c >= 0x80 && i < comment)
            return fail(ps->err, line, s + k0, i < k1 ? 0 : k1 - k0,
                        "non-ASCII byte 0x%02X at column %lu (only comments may hold UTF-8)", c,
                        (unsigned long)i + 1);
    }
    len = comment;
    while (len > 0 && is_space((unsigned char)s[len - 1]))
        len--;
    if (k0 >= len)
        return SWING_STATUS_OK;   /* blank or comment-only */
    if (k1 == k0) {
        excerpt(ex, sizeof ex, s + k0, len - k0);
        return fail(ps->err, line, NULL, 0, "expected 'key = value', got '%s'", ex);
    }
    for (v0 = k1; v0 < len && is_space((unsigned char)s[v0]); v0++)
        ;
    id = find_key(s + k0, k1 - k0);
    if (id < 0) {
        const char *sug = suggest_key(s + k0, k1 - k0);
        if (sug)
            return fail(ps->err, line, s + k0, k1 - k0, "unknown key (did you mean '%s'?)", sug);
        return fail(ps->err, line, s + k0, k1 - k0,
                    "unknown key (the keys are listed in docs/taskfile.md)");
    }
    if (v0 >= len || s[v0] != '=') {
        excerpt(ex, sizeof ex, s + v0, len - v0);
        if (v0 >= len)
            return fail(ps->err, line, s + k0, k1 - k0, "expected '= value' after the key");
        return fail(ps->err, line, s + k0, k1 - k0, "expected '=' after the key, got '%s'", ex);
    }
    if (ps->line_of[id])
        return fail(ps->err, line, s + k0, k1 - k0, "duplicate key (first set on line %d)",
                    ps->line_of[id]);
    for (v0++; v0 < len && is_space((unsigned char)s[v0]); v0++)
        ;
    v1 = len;
    if (v0 >= v1)
        return fail(ps->err, line, s + k0, k1 - k0, "expected a value after '=' (%s)",
                    key_defs[id].what);
    ps->line_of[id] = line;
    return parse_value(ps, line, id, s + v0, v1 - v0);
}

/* The key of a pair to blame: the one set later in the file (a default has line 0). */
static int later(const parse_state *ps, int a, int b)
{
    return ps->line_of[b] > ps->line_of[a] ? b : a;
}

static int fail_key(parse_state *ps, int id, const char *fmt, double x, double y)
{
    return fail(ps->err, ps->line_of[id], key_defs[id].name, strlen(key_defs[id].name), fmt, x,
                y);
}

/* Relations between keys and the defaults that depend on other keys. */
static int finish(parse_state *ps)
{
    swing_task *t = &ps->t;
    static const int required[] = {KEY_Q0, KEY_QF, KEY_N_CTRL};
    size_t i;
    double seg_ticks;

    for (i = 0; i < sizeof required / sizeof required[0]; i++) {
        int id = required[i];
        if (!ps->line_of[id])
            return fail(ps->err, 0, key_defs[id].name, strlen(key_defs[id].name),
                        "missing required key (expected %s = %d number%s: %s)", key_defs[id].name,
                        key_defs[id].count, key_defs[id].count == 1 ? "" : "s", key_defs[id].what);
    }
    if (ps->line_of[KEY_TF]) {
        /* tf = value is tf_guess = tf_min = tf_max = value: the three may not be set too */
        static const int tfk[] = {KEY_TF_GUESS, KEY_TF_MIN, KEY_TF_MAX};
        for (i = 0; i < 3; i++)
            if (ps->line_of[tfk[i]])
                return fail(ps->err, ps->line_of[later(ps, KEY_TF, tfk[i])],
                            key_defs[later(ps, KEY_TF, tfk[i])].name,
                            strlen(key_defs[later(ps, KEY_TF, tfk[i])].name),
                            "tf (a fixed duration) and %s exclude each other: give either tf "
                            "or tf_guess/tf_min/tf_max", key_defs[tfk[i]].name);
        if (t->objective == SWING_OBJ_TIME || t->objective == SWING_OBJ_EFFORT_TIME)
            return fail(ps->err, ps->line_of[later(ps, KEY_TF, KEY_OBJECTIVE)],
                        key_defs[later(ps, KEY_TF, KEY_OBJECTIVE)].name,
                        strlen(key_defs[later(ps, KEY_TF, KEY_OBJECTIVE)].name),
                        "objective = %s minimises t_f, but tf fixes it: drop one of them",
                        t->objective == SWING_OBJ_TIME ? "time" : "effort+time");
    }
    if (t->tf_min_s > t->tf_max_s)
        return fail_key(ps, later(ps, KEY_TF_MIN, KEY_TF_MAX),
                        "expected tf_min <= tf_max, got tf_min = %g > tf_max = %g", t->tf_min_s,
                        t->tf_max_s);
    if (t->tf_guess_s < t->tf_min_s)
        return fail_key(ps, later(ps, KEY_TF_GUESS, KEY_TF_MIN),
                        "expected tf_min <= tf_guess, got tf_guess = %g < tf_min = %g",
                        t->tf_guess_s, t->tf_min_s);
    if (t->tf_guess_s > t->tf_max_s)
        return fail_key(ps, later(ps, KEY_TF_GUESS, KEY_TF_MAX),
                        "expected tf_guess <= tf_max, got tf_guess = %g > tf_max = %g",
                        t->tf_guess_s, t->tf_max_s);
    /* the runtime counts whole ticks per segment in a uint32_t (swing_params.h) */
    seg_ticks = t->tf_min_s * t->tick_hz / (t->n_ctrl - 3);
    if (seg_ticks < 1.0)
        return fail_key(ps, later(ps, KEY_TF_MIN, KEY_TICK_HZ),
                        "tf_min = %g s at tick_hz = %g leaves a spline segment shorter than one "
                        "tick; raise tf_min or tick_hz", t->tf_min_s, (double)t->tick_hz);
    seg_ticks = t->tf_max_s * t->tick_hz / (t->n_ctrl - 3);
    if (seg_ticks > 4294967295.0)
        return fail_key(ps, later(ps, KEY_TF_MAX, KEY_TICK_HZ),
                        "tf_max = %g s at tick_hz = %g makes a spline segment longer than "
                        "2^32-1 ticks", t->tf_max_s, (double)t->tick_hz);
    /* det M(q) >= (I1 + m1 r1^2)(I2 + m2 r2^2) > 0 keeps forward dynamics defined */
    if (!(t->model.I_kgm2[0] + t->model.m_kg[0] * t->model.r_m[0] * t->model.r_m[0] > 0.0))
        return fail_key(ps, later(ps, KEY_I1, KEY_R1),
                        "link 1 has no inertia: expected I1 + m1 r1^2 > 0, got I1 = %g, r1 = %g",
                        t->model.I_kgm2[0], t->model.r_m[0]);
    if (!(t->model.I_kgm2[1] + t->model.m_kg[1] * t->model.r_m[1] * t->model.r_m[1] > 0.0))
        return fail_key(ps, later(ps, KEY_I2, KEY_R2),
                        "link 2 has no inertia: expected I2 + m2 r2^2 > 0, got I2 = %g, r2 = %g",
                        t->model.I_kgm2[1], t->model.r_m[1]);

    if (ps->line_of[KEY_TAU_MODE]) {
        if (t->tau_mode != SWING_TAU_NONE && !ps->line_of[KEY_TAU_MAX])
            return fail(ps->err, ps->line_of[KEY_TAU_MODE], "tau_mode", 8,
                        "tau_mode = %s needs tau_max = <joint 1> <joint 2> [N m]",
                        t->tau_mode == SWING_TAU_HARD ? "hard" : "soft");
    } else {
        t->tau_mode = ps->line_of[KEY_TAU_MAX] ? SWING_TAU_HARD : SWING_TAU_NONE;
    }
    if (ps->line_of[KEY_QD_MODE]) {
        if (t->vel_mode != SWING_VEL_NONE && !ps->line_of[KEY_QD_MAX])
            return fail(ps->err, ps->line_of[KEY_QD_MODE], "qd_mode", 7,
                        "qd_mode = %s needs qd_max = <joint 1> <joint 2> [rad/s]",
                        t->vel_mode == SWING_VEL_HULL ? "hull" : "pointwise");
    } else {
        t->vel_mode = ps->line_of[KEY_QD_MAX] ? SWING_VEL_HULL : SWING_VEL_NONE;
    }
    if (!ps->line_of[KEY_TAU_SAT] && ps->line_of[KEY_TAU_MAX])
        memcpy(t->tau_sat_Nm, t->tau_max_Nm, sizeof t->tau_sat_Nm);
    if (t->smooth_ends != 0 && t->n_ctrl < (t->smooth_ends == 3 ? 7 : 6))
        return fail_key(ps, later(ps, KEY_SMOOTH_ENDS, KEY_N_CTRL),
                        "smooth_ends fixes qdd at %g end(s): expected n_ctrl >= %g (one free "
                        "point per joint)", t->smooth_ends == 3 ? 2.0 : 1.0,
                        t->smooth_ends == 3 ? 7.0 : 6.0);
    if (t->objective == SWING_OBJ_TIME && t->tau_mode != SWING_TAU_HARD
        && !ps->line_of[KEY_TAUD_MAX] && t->vel_mode == SWING_VEL_NONE)
        return fail(ps->err, ps->line_of[KEY_OBJECTIVE], "objective", 9,
                    "objective = time needs a hard bound (tau_max with tau_mode = hard, "
                    "taud_max or qd_max): without one the minimum time is zero");
    if (t->objective == SWING_OBJ_EFFORT_TIME && !ps->line_of[KEY_TIME_WEIGHT])
        return fail(ps->err, ps->line_of[KEY_OBJECTIVE], "objective", 9,
                    "objective = effort+time needs time_weight = w [N^2 m^2 s per s]");
    if (ps->line_of[KEY_TIME_WEIGHT] && t->objective != SWING_OBJ_EFFORT_TIME)
        return fail(ps->err, ps->line_of[KEY_TIME_WEIGHT], "time_weight", 11,
                    "time_weight applies only to objective = effort+time (objective is %s)",
                    t->objective == SWING_OBJ_TIME ? "time" : "effort");
    /* payload and the planned stop */
    if (ps->line_of[KEY_RELEASE] && t->release && !(t->payload_kg > 0.0))
        return fail(ps->err, ps->line_of[KEY_RELEASE], "release", 7,
                    "release = yes needs payload_kg = <mass> [kg] > 0");
    t->model_arm = t->model;
    swing_model_add_tip_mass(&t->model_arm, t->payload_kg, &t->model);
    if (t->stop_tf_min_s > t->stop_tf_max_s)
        return fail_key(ps, later(ps, KEY_STOP_TF_MIN, KEY_STOP_TF_MAX),
                        "expected stop_tf_min <= stop_tf_max, got stop_tf_min = %g > stop_tf_max "
                        "= %g", t->stop_tf_min_s, t->stop_tf_max_s);
    if ((swing_task_needs_stop(t) || ps->line_of[KEY_STOP_TF_MIN] || ps->line_of[KEY_STOP_N_CTRL])
        && t->stop_tf_min_s * t->tick_hz
                   / ((t->stop_n_ctrl ? t->stop_n_ctrl : SWING_TASK_STOP_N_CTRL) - 3) < 1.0)
        return fail_key(ps, later(ps, KEY_STOP_TF_MIN, KEY_STOP_N_CTRL),
                        "stop_tf_min = %g s leaves a stop segment shorter than one tick at "
                        "tick_hz = %g; raise stop_tf_min", t->stop_tf_min_s, (double)t->tick_hz);
    if (ps->line_of[KEY_STOP_Q_MIN] || ps->line_of[KEY_STOP_Q_MAX]) {
        int j;
        if (!ps->line_of[KEY_STOP_Q_MIN] || !ps->line_of[KEY_STOP_Q_MAX]) {
            const int id = ps->line_of[KEY_STOP_Q_MIN] ? KEY_STOP_Q_MIN : KEY_STOP_Q_MAX;
            return fail(ps->err, ps->line_of[id], key_defs[id].name, strlen(key_defs[id].name),
                        "stop_q_min and stop_q_max come together (the stop's end-posture box)");
        }
        for (j = 0; j < 2; j++)
            if (t->stop_q_min[j] > t->stop_q_max[j])
                return fail_key(ps, later(ps, KEY_STOP_Q_MIN, KEY_STOP_Q_MAX),
                                "expected stop_q_min <= stop_q_max, got %g > %g",
                                t->stop_q_min[j], t->stop_q_max[j]);
        t->stop_q_box = 1;
    }
    /* the runtime estimator (swing_est.h) takes 32..2^20 counts per turn */
    if (t->encoder_counts != 0 && t->encoder_counts < 32)
        return fail_key(ps, KEY_ENC_COUNTS,
                        "expected encoder_counts = 0 (no estimator) or 32..1048576, got %g",
                        (double)t->encoder_counts, 0.0);
    if (t->target_set && !(t->model.g_m_s2 > 0.0))
        return fail_key(ps, later(ps, KEY_TARGET, KEY_G),
                        "a target needs gravity: expected g > 0, got %g%.0s", t->model.g_m_s2, 0.0);
    if (t->target_set && !(t->payload_kg > 0.0 && t->release))
        return fail(ps->err, ps->line_of[KEY_TARGET], "target", 6,
                    "a target needs a payload that is released: payload_kg = <mass> and "
                    "release = yes");
    if (ps->line_of[KEY_TARGET_OBJECTIVE] && !t->target_set)
        return fail(ps->err, ps->line_of[KEY_TARGET_OBJECTIVE], "target_objective", 16,
                    "target_objective says what a free release state minimises: it needs "
                    "target = x y");
    if (t->target_objective == SWING_TARGET_OBJ_MOTION_STOP && t->objective == SWING_OBJ_TIME)
        return fail_key(ps, later(ps, KEY_TARGET_OBJECTIVE, KEY_OBJECTIVE),
                        "target_objective = motion+stop adds the stop's effort to the motion's: "
                        "expected objective = effort or effort+time, not time%.0s%.0s", 0.0, 0.0);
    if (ps->line_of[KEY_QF_MIN] || ps->line_of[KEY_QF_MAX]) {
        int j;
        const int id = ps->line_of[KEY_QF_MIN] ? KEY_QF_MIN : KEY_QF_MAX;
        if (!t->target_set)
            return fail(ps->err, ps->line_of[id], key_defs[id].name, strlen(key_defs[id].name),
                        "qf_min/qf_max bound a free release state: they need target = x y");
        if (!ps->line_of[KEY_QF_MIN] || !ps->line_of[KEY_QF_MAX])
            return fail(ps->err, ps->line_of[id], key_defs[id].name, strlen(key_defs[id].name),
                        "qf_min and qf_max come together (the release-state box)");
        for (j = 0; j < 4; j++)
            if (t->qf_min[j] > t->qf_max[j])
                return fail_key(ps, later(ps, KEY_QF_MIN, KEY_QF_MAX),
                                "expected qf_min <= qf_max, got %g > %g", t->qf_min[j],
                                t->qf_max[j]);
        t->qf_box = 1;
    }
    if (t->smooth_ends != 0 && t->tau_mode == SWING_TAU_HARD) {
        /* with qdd = 0 the end torque is fixed by the end state alone (the holding torque at
         * a rest end), with the payload on the arm during the motion: no path can help if it
         * exceeds the bound. A target throw's release state is free: not checked there. */
        int e, j;
        for (e = 0; e < 2; e++) {
            const double *st = e ? t->qf : t->q0;
            const double zero[2] = {0.0, 0.0};
            double tau[2];
            if (!(t->smooth_ends & (e ? SWING_SMOOTH_END : SWING_SMOOTH_START))
                || (e && t->target_set))
                continue;
            swing_model_inverse(&t->model, st, st + 2, zero, tau);
            for (j = 0; j < 2; j++)
                if (fabs(tau[j]) > t->tau_max_Nm[j])
                    return fail(ps->err, ps->line_of[later(ps, KEY_SMOOTH_ENDS, KEY_TAU_MAX)],
                                key_defs[later(ps, KEY_SMOOTH_ENDS, KEY_TAU_MAX)].name,
                                strlen(key_defs[later(ps, KEY_SMOOTH_ENDS, KEY_TAU_MAX)].name),
                                "qdd = 0 at %s needs |tau%d| = %.4g N m there "
                                "(%s), more than tau_max = %g: no trajectory meets both",
                                e ? "t_f" : "t = 0", j + 1, fabs(tau[j]),
                                (st[2] == 0.0 && st[3] == 0.0) ? "the holding torque"
                                                               : "the end state's torque",
                                t->tau_max_Nm[j]);
        }
    }
    return SWING_STATUS_OK;
}

void swing_task_model_after(const swing_task *task, swing_model *out)
{
    *out = (task->release && task->payload_kg > 0.0) ? task->model_arm : task->model;
}

int swing_task_needs_stop(const swing_task *task)
{
    return task->target_set || task->qf[2] != 0.0 || task->qf[3] != 0.0;
}

int swing_task_key_line(const swing_task *task, const char *key)
{
    int id = key ? find_key(key, strlen(key)) : -1;
    return task && id >= 0 ? task->key_line[id] : 0;
}

/* ---- public API ------------------------------------------------------------------------------- */

void swing_task_defaults(swing_task *task)
{
    int i;
    memset(task, 0, sizeof *task);
    swing_model_default(&task->model);
    for (i = 0; i < 4; i++) {
        task->q0[i] = (double)NAN;
        task->qf[i] = (double)NAN;
    }
    task->n_ctrl = 0;
    task->tf_guess_s = 2.0;
    task->tf_min_s = 0.1;
    task->tf_max_s = 30.0;
    task->tau_mode = SWING_TAU_NONE;
    task->tau_weight = 100.0;
    task->tau_points = 10;
    task->vel_mode = SWING_VEL_NONE;
    /* w = 30 rad/s, zeta = 1 on the error dynamics (Kp = w^2 = 900, Kd = 2w = 60): the SIL gain
     * study (docs/sil.md) - w = 20 misses the 0.05 rad mismatch target on the throw */
    task->lqr_q[0] = 810000.0;
    task->lqr_q[1] = 810000.0;
    task->lqr_q[2] = 1800.0;
    task->lqr_q[3] = 1800.0;
    task->lqr_r[0] = 1.0;
    task->lqr_r[1] = 1.0;
    task->tick_hz = 1000;
    task->tau_sat_Nm[0] = 100.0;
    task->tau_sat_Nm[1] = 100.0;
    task->watchdog_rad = 0.5;
    task->starts = 96;
    task->seed = 1;
    task->model_arm = task->model;
    task->stop_n_ctrl = 0;   /* auto: SWING_TASK_STOP_N_CTRL, more points if needed */
    task->stop_tf_min_s = SWING_TASK_STOP_TF_MIN;
    task->stop_tf_max_s = SWING_TASK_STOP_TF_MAX;
    task->stop_tau_share = SWING_TASK_STOP_TAU_SHARE;
    task->encoder_counts = 0;
    task->encoder_noise = 0.0;
    task->encoder_bits = 32;
}

int swing_task_parse(const char *text, size_t len, const char *fname, swing_task *task,
                     swing_task_error *err)
{
    parse_state ps;
    swing_task_error dummy;
    size_t pos = 0;
    int line = 0, rc, any = 0;

    if (!err)
        err = &dummy;
    memset(err, 0, sizeof *err);
    if (!fname)
        fname = "<input>";
    copy_str(err->file, sizeof err->file, fname, strlen(fname));
    if (!task || (!text && len > 0))
        return fail(err, 0, NULL, 0, "internal: no task or text given");
    swing_task_defaults(task);

    memset(ps.line_of, 0, sizeof ps.line_of);
    ps.file = fname;
    ps.err = err;
    swing_task_defaults(&ps.t);
    task_name_from(fname, ps.t.name, sizeof ps.t.name);

    if (len > (size_t)TASK_MAX_FILE)
        return fail(err, 0, NULL, 0, "file is %lu bytes; at most %ld bytes are allowed",
                    (unsigned long)len, TASK_MAX_FILE);
    if (len >= 3 && memcmp(text, "\xEF\xBB\xBF", 3) == 0)
        pos = 3;   /* a UTF-8 byte-order mark some editors write */
    if (len >= 6 && memcmp(text + 3, "\xEF\xBB\xBF", 3) == 0 && pos == 3)
        return fail(err, 1, NULL, 0, "file starts with two UTF-8 byte-order marks (at most one "
                    "is allowed): save it as plain ASCII or UTF-8 text");
    if (len >= 2 && (memcmp(text, "\xFF\xFE", 2) == 0 || memcmp(text, "\xFE\xFF", 2) == 0))
        return fail(err, 1, NULL, 0, "file is UTF-16 encoded (byte-order mark 0x%02X 0x%02X): "
                    "save it as plain ASCII or UTF-8 text", (unsigned char)text[0],
                    (unsigned char)text[1]);
    if (pos >= len)
        return fail(err, 0, NULL, 0, "file is empty: expected 'key = value' lines with at least "
                    "q0, qf and n_ctrl");
    while (pos < len) {   /* at most 1 MiB, so the line count fits an int */
        const char *s = text + pos;
        size_t n = 0;
        while (pos + n < len && s[n] != '\n')
            n++;
        pos += n + 1;
        line++;
        if (n > 0 && s[n - 1] == '\r')
            n--;   /* CRLF */
        rc = parse_line(&ps, line, s, n);
        if (rc)
            return rc;
    }
    for (rc = 0; rc < KEY_COUNT; rc++)
        any |= ps.line_of[rc] != 0;
    if (!any)
        return fail(err, 0, NULL, 0, "no 'key = value' lines (only blanks and comments): "
                    "expected at least q0, qf and n_ctrl");
    rc = finish(&ps);
    if (rc)
        return rc;
    memcpy(ps.t.key_line, ps.line_of, sizeof ps.line_of);
    *task = ps.t;
    return SWING_STATUS_OK;
}

int swing_task_key_numbers(const char *key)
{
    int id = key ? find_key(key, strlen(key)) : -1;
    if (id < 0)
        return -1;
    return (key_defs[id].kind == KIND_REAL || key_defs[id].kind == KIND_INT) ? key_defs[id].count
                                                                             : 0;
}

int swing_task_load(const char *path, swing_task *task, swing_task_error *err)
{
    swing_task_error dummy;
    FILE *fp;
    char *buf;
    size_t n = 0;
    int rc, read_err, saved;

    if (!err)
        err = &dummy;
    memset(err, 0, sizeof *err);
    if (!path || !task) {
        copy_str(err->msg, sizeof err->msg, "internal: no path or task given", 31);
        return SWING_STATUS_EINVAL;
    }
    copy_str(err->file, sizeof err->file, path, strlen(path));
    swing_task_defaults(task);
    fp = fopen(path, "rb");
    if (!fp) {
        snprintf(err->msg, sizeof err->msg, "cannot open: %s", strerror(errno));
        return SWING_STATUS_EIO;
    }
    /* one bounded buffer: the whole file plus one byte to detect "too large" */
    buf = malloc((size_t)TASK_MAX_FILE + 1);
    if (!buf) {
        fclose(fp);
        snprintf(err->msg, sizeof err->msg, "cannot read: out of memory");
        return SWING_STATUS_EIO;
    }
    while (n < (size_t)TASK_MAX_FILE + 1) {
        size_t got = fread(buf + n, 1, (size_t)TASK_MAX_FILE + 1 - n, fp);
        if (got == 0)
            break;
        n += got;
    }
    read_err = ferror(fp);
    saved = errno;
    fclose(fp);
    if (read_err) {
        free(buf);
        snprintf(err->msg, sizeof err->msg, "cannot read: %s", strerror(saved));
        return SWING_STATUS_EIO;
    }
    if (n > (size_t)TASK_MAX_FILE) {
        free(buf);
        snprintf(err->msg, sizeof err->msg,
                 "file is larger than %ld bytes (1 MiB): not a task file?", TASK_MAX_FILE);
        return SWING_STATUS_EPARSE;
    }
    rc = swing_task_parse(buf, n, path, task, err);
    free(buf);
    return rc;
}
