/* swing_sweep.c - parameter studies: the sweep spec, the task re-read with one key replaced,
 * and the sweep's CSV and SVG (swing_sweep.h). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "swing_afile.h"
#include "swing_status.h"
#include "swing_svg.h"
#include "swing_sweep.h"

#define SWEEP_MAX_FILE (1024L * 1024L)

static int is_key_char(int c, int first)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' ||
           (!first && c >= '0' && c <= '9');
}

int swing_sweep_parse(const char *arg, swing_sweep_spec *sp, char *msg, size_t msg_cap)
{
    const char *eq = strchr(arg, '='), *p;
    char *end;
    size_t kl;
    int cnt;
    long n;
    memset(sp, 0, sizeof(*sp));
    if (!eq) {
        snprintf(msg, msg_cap, "expected KEY=A..B:N, got '%s'", arg);
        return -1;
    }
    for (kl = 0; arg + kl < eq && is_key_char((unsigned char)arg[kl], kl == 0); kl++)
        ;
    if (kl == 0 || kl >= sizeof(sp->key)) {
        snprintf(msg, msg_cap, "expected a task key before '=', got '%s'", arg);
        return -1;
    }
    memcpy(sp->key, arg, kl);
    sp->key[kl] = '\0';
    p = arg + kl;
    if (*p == '[') {
        long ix = strtol(p + 1, &end, 10);
        if (end == p + 1 || *end != ']' || ix < 1 || ix > 4) {
            snprintf(msg, msg_cap, "expected KEY[i] with i = 1..4, got '%.*s'", (int)(eq - arg),
                     arg);
            return -1;
        }
        sp->index = (int)ix;
        p = end + 1;
    }
    if (p != eq) {
        snprintf(msg, msg_cap, "expected KEY=A..B:N or KEY[i]=A..B:N, got '%s'", arg);
        return -1;
    }
    cnt = swing_task_key_numbers(sp->key);
    if (cnt < 0) {
        snprintf(msg, msg_cap, "'%s' is not a task key (docs/taskfile.md lists them)", sp->key);
        return -1;
    }
    if (cnt == 0) {
        snprintf(msg, msg_cap, "'%s' takes a word, not a number: it cannot be swept", sp->key);
        return -1;
    }
    if (sp->index > cnt) {
        snprintf(msg, msg_cap, "%s has %d number%s: index %d is out of range", sp->key, cnt,
                 cnt == 1 ? "" : "s", sp->index);
        return -1;
    }
    {
        /* A..B:N - A and B are read as whole substrings ("0..0.4" is not "0." then ".0.4") */
        const char *dots = strstr(eq + 1, ".."), *colon = dots ? strchr(dots + 2, ':') : 0;
        char na[64], nb[64];
        size_t la = dots ? (size_t)(dots - (eq + 1)) : 0, lb = colon ? (size_t)(colon - (dots + 2)) : 0;
        if (!dots || !colon || la == 0 || lb == 0 || la >= sizeof(na) || lb >= sizeof(nb)) {
            snprintf(msg, msg_cap, "expected %s=A..B:N (numbers A, B; N values), got '%s'",
                     sp->key, arg);
            return -1;
        }
        memcpy(na, eq + 1, la);
        na[la] = '\0';
        memcpy(nb, dots + 2, lb);
        nb[lb] = '\0';
        errno = 0;
        sp->a = strtod(na, &end);
        if (*end || end == na || errno || !isfinite(sp->a)) {
            snprintf(msg, msg_cap, "expected a number A in %s=A..B:N, got '%s'", sp->key, na);
            return -1;
        }
        sp->b = strtod(nb, &end);
        if (*end || end == nb || errno || !isfinite(sp->b)) {
            snprintf(msg, msg_cap, "expected a number B in %s=A..B:N, got '%s'", sp->key, nb);
            return -1;
        }
        end = (char *)(uintptr_t)colon;
    }
    p = end + 1;
    n = strtol(p, &end, 10);
    if (end == p || *end || n < 1 || n > SWING_SWEEP_MAX || (n == 1 && sp->a != sp->b)) {
        snprintf(msg, msg_cap, "expected N = 1..%d values after ':' (N = 1 needs A = B), got "
                 "'%s'", SWING_SWEEP_MAX, p);
        return -1;
    }
    sp->n = (int)n;
    return 0;
}

double swing_sweep_value(const swing_sweep_spec *sp, int k)
{
    if (sp->n <= 1)
        return sp->a;
    if (k == sp->n - 1)
        return sp->b;
    {
        /* 15 significant digits: 0.05, not 0.049999999999999996, goes into the task */
        char buf[40];
        snprintf(buf, sizeof(buf), "%.15g", sp->a + (sp->b - sp->a) * k / (sp->n - 1));
        return strtod(buf, 0);
    }
}

/* The key at the start of line s (length len), as the parser reads it. */
static int line_is_key(const char *s, size_t len, const char *key)
{
    size_t i = 0, k0, kl = strlen(key);
    while (i < len && (s[i] == ' ' || s[i] == '\t'))
        i++;
    k0 = i;
    while (i < len && is_key_char((unsigned char)s[i], i == k0))
        i++;
    return i - k0 == kl && memcmp(s + k0, key, kl) == 0;
}

int swing_sweep_parse_task(const char *text, size_t n, const char *fname,
                           const swing_sweep_spec *sp, double value, swing_task *task,
                           swing_task_error *err)
{
    const char *buf = text;
    char *out, num[64], vals[4][64];
    size_t pos = 0, o = 0, cap;
    int rc, cnt = swing_task_key_numbers(sp->key), nv = 0, k, found = 0;
    memset(err, 0, sizeof(*err));
    snprintf(err->file, sizeof(err->file), "%s", fname);
    if (n > (size_t)SWEEP_MAX_FILE) {
        snprintf(err->msg, sizeof(err->msg), "file is larger than 1 MiB: not a task file?");
        return SWING_STATUS_EPARSE;
    }
    cap = 2 * n + 512; /* every line may gain a "#", plus the new line */
    out = malloc(cap);
    if (!out) {
        snprintf(err->msg, sizeof(err->msg), "out of memory");
        return SWING_STATUS_EIO;
    }
    /* the key's own line becomes a comment (line numbers stay), its numbers are kept for an
     * indexed sweep; the new value goes on a line of its own at the end */
    while (pos < n) {
        size_t l = 0;
        while (pos + l < n && buf[pos + l] != '\n')
            l++;
        if (line_is_key(buf + pos, l, sp->key)) {
            const char *e = memchr(buf + pos, '=', l);
            found = 1;
            if (e) {
                size_t i = (size_t)(e - (buf + pos)) + 1;
                nv = 0;
                while (i < l && buf[pos + i] != '#' && buf[pos + i] != '\r') {
                    size_t t0, depth = 0;
                    while (i < l && (buf[pos + i] == ' ' || buf[pos + i] == '\t'))
                        i++;
                    if (i >= l || buf[pos + i] == '#' || buf[pos + i] == '\r')
                        break;
                    t0 = i;
                    while (i < l && buf[pos + i] != '#' && buf[pos + i] != '\r' &&
                           (depth > 0 || (buf[pos + i] != ' ' && buf[pos + i] != '\t'))) {
                        if (buf[pos + i] == '(')
                            depth++;
                        else if (buf[pos + i] == ')' && depth > 0)
                            depth--;
                        i++;
                    }
                    if (nv < 4 && i - t0 < sizeof(vals[0])) {
                        memcpy(vals[nv], buf + pos + t0, i - t0);
                        vals[nv][i - t0] = '\0';
                    }
                    nv++;
                }
            }
            out[o++] = '#';
        }
        memcpy(out + o, buf + pos, l);
        o += l;
        out[o++] = '\n';
        pos += l + 1;
    }
    snprintf(num, sizeof(num), "%.17g", value);
    if (sp->index > 0 && (!found || nv != cnt)) {
        free(out);
        snprintf(err->key, sizeof(err->key), "%s", sp->key);
        snprintf(err->msg, sizeof(err->msg), "--sweep %s[%d] needs '%s = <%d numbers>' in the "
                 "task file (the other numbers come from it)", sp->key, sp->index, sp->key, cnt);
        return SWING_STATUS_EPARSE;
    }
    o += (size_t)snprintf(out + o, cap - o, "%s =", sp->key);
    for (k = 0; k < cnt; k++)
        o += (size_t)snprintf(out + o, cap - o, " %s",
                              (sp->index == 0 || sp->index == k + 1) ? num : vals[k]);
    o += (size_t)snprintf(out + o, cap - o, "   # --sweep\n");
    rc = swing_task_parse(out, o, fname, task, err);
    free(out);
    return rc;
}

/* ---- outputs -------------------------------------------------------------------------------- */

static void csv_num(FILE *f, double v, int last)
{
    if (isfinite(v))
        fprintf(f, "%.17g", v);
    else
        fputs(v != v ? "nan" : (v > 0 ? "inf" : "-inf"), f);
    fputc(last ? '\n' : ',', f);
}

static void key_label(const swing_sweep_spec *sp, char *buf, size_t cap)
{
    if (sp->index > 0)
        snprintf(buf, cap, "%s[%d]", sp->key, sp->index);
    else
        snprintf(buf, cap, "%s", sp->key);
}

int swing_sweep_write_csv(const char *path, const swing_sweep_spec *sp,
                          const swing_sweep_row *rows, int n, char *msg, size_t msg_cap)
{
    swing_afile a;
    char kl[80];
    int st, i;
    if (!sp || !rows || n < 1)
        return SWING_STATUS_EINVAL;
    st = swing_afile_open(&a, path, msg, msg_cap);
    if (st)
        return st;
    key_label(sp, kl, sizeof(kl));
    fprintf(a.f, "%s,J_N2m2s,objective,tf_s,tf_free_s,tf_at_bound,tau_peak_Nm,taud_peak_Nm_s,"
                 "qd_peak_rad_s,solve_time_s,iterations,status,ok\n", kl);
    for (i = 0; i < n; i++) {
        const swing_sweep_row *r = &rows[i];
        csv_num(a.f, r->value, 0);
        csv_num(a.f, r->J, 0);
        csv_num(a.f, r->f, 0);
        csv_num(a.f, r->tf_s, 0);
        csv_num(a.f, r->tf_free_s, 0);
        fprintf(a.f, "%d,", r->tf_at_bound);
        csv_num(a.f, r->tau_peak_Nm, 0);
        csv_num(a.f, r->taud_peak_Nm_s, 0);
        csv_num(a.f, r->qd_peak_rad_s, 0);
        csv_num(a.f, r->time_s, 0);
        fprintf(a.f, "%d,%s,%d\n", r->iters,
                r->status == 0 ? "converged" : (r->status == 1 ? "iteration limit"
                                                : (r->status == 2 ? "infeasible" : "failed")),
                r->ok);
    }
    return swing_afile_commit(&a, 0, msg, msg_cap);
}

int swing_sweep_write_svg(const char *path, const char *task_name, const swing_sweep_spec *sp,
                          const swing_sweep_row *rows, int n, char *msg, size_t msg_cap)
{
    static const char *ylab[3] = {"J [N\xc2\xb2 m\xc2\xb2 s]", "t_f [s]", "peak |\xcf\x84| [N m]"};
    static const char *ttl[3] = {"Effort J", "Duration t_f", "Peak torque (both joints)"};
    static const char *col[3] = {"#1f5fa8", "#2a7f3f", "#e07b00"};
    const double W = 760, PX = 80, PW = 640, PH = 180, GAP = 66, TOP = 62;
    double x[SWING_SWEEP_MAX], y[SWING_SWEEP_MAX], xlo = 1e300, xhi = -1e300;
    char title[200], kl[80];
    swing_svg_panel p;
    swing_svg_legend_item leg[2];
    swing_afile a;
    int st, i, q;
    if (!sp || !rows || n < 1 || n > SWING_SWEEP_MAX)
        return SWING_STATUS_EINVAL;
    key_label(sp, kl, sizeof(kl));
    for (i = 0; i < n; i++) {
        x[i] = rows[i].value;
        swing_svg_range_add(&xlo, &xhi, x[i]);
    }
    if (!(xhi > xlo)) {
        xlo -= 0.5;
        xhi += 0.5;
    }
    st = swing_afile_open(&a, path, msg, msg_cap);
    if (st)
        return st;
    swing_svg_begin(a.f, W, TOP + 3 * PH + 2 * GAP + 100);
    snprintf(title, sizeof(title), "Task %s: J, t_f and peak torque against %s", task_name, kl);
    swing_svg_text(a.f, W / 2, 22, "middle", 15, 0, "bold", title);
    for (q = 0; q < 3; q++) {
        double lo = 1e300, hi = -1e300;
        for (i = 0; i < n; i++) {
            y[i] = q == 0 ? rows[i].J : (q == 1 ? rows[i].tf_s : rows[i].tau_peak_Nm);
            swing_svg_range_add(&lo, &hi, y[i]);
        }
        if (q != 1)
            lo = lo > 0 ? 0 : lo;
        if (!(hi > lo)) {
            lo -= 0.5;
            hi += 0.5;
        }
        swing_svg_panel_begin(a.f, &p, q + 1, PX, TOP + q * (PH + GAP), PW, PH, xlo, xhi, 1, lo,
                              hi, 0, kl, ylab[q], ttl[q]);
        swing_svg_line(a.f, &p, x, 1, y, 1, n, col[q], 1.5, 0);
        for (i = 0; i < n; i++)
            if (isfinite(y[i]))
                swing_svg_marker(a.f, swing_svg_x(&p, x[i]), swing_svg_y(&p, y[i]),
                                 rows[i].ok ? 1 : 2, rows[i].ok ? col[q] : "#c8102e");
    }
    leg[0] = (swing_svg_legend_item){col[0], 0, 1, "converged, limits met"};
    leg[1] = (swing_svg_legend_item){"#c8102e", 0, 2, "not converged / limits not met"};
    swing_svg_legend(a.f, PX + PW, TOP + 3 * PH + 2 * GAP + 52, leg, 2); /* below the panels */
    swing_svg_end(a.f);
    return swing_afile_commit(&a, 0, msg, msg_cap);
}

static void json_num(FILE *f, const char *key, double v, int comma)
{
    fprintf(f, "\"%s\": ", key);
    if (isfinite(v))
        fprintf(f, "%.17g", v);
    else
        fputs("null", f);
    fputs(comma ? ", " : "", f);
}

/* A name as a JSON string (task names and keys are identifiers; anything else is escaped). */
static void json_str(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        const unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            fprintf(f, "\\%c", c);
        else if (c < 0x20)
            fprintf(f, "\\u%04x", c);
        else
            fputc(c, f);
    }
    fputc('"', f);
}

int swing_sweep_write_json(const char *path, const char *tool, const char *task_name,
                           const swing_sweep_spec *sp, const swing_sweep_row *rows, int n,
                           char *msg, size_t msg_cap)
{
    swing_afile a;
    char kl[80];
    int st, i;
    if (!sp || !rows || n < 1 || !tool || !task_name)
        return SWING_STATUS_EINVAL;
    st = swing_afile_open(&a, path, msg, msg_cap);
    if (st)
        return st;
    key_label(sp, kl, sizeof(kl));
    fputs("{\"tool\": ", a.f);
    json_str(a.f, tool);
    fputs(", \"task\": ", a.f);
    json_str(a.f, task_name);
    fputs(", \"key\": ", a.f);
    json_str(a.f, kl);
    fprintf(a.f, ", \"values\": %d, \"rows\": [\n", n);
    for (i = 0; i < n; i++) {
        const swing_sweep_row *r = &rows[i];
        fputs("  {", a.f);
        json_num(a.f, "value", r->value, 1);
        json_num(a.f, "J_N2m2s", r->J, 1);
        json_num(a.f, "objective", r->f, 1);
        json_num(a.f, "tf_s", r->tf_s, 1);
        json_num(a.f, "tf_free_s", r->tf_free_s, 1);
        fprintf(a.f, "\"tf_at_bound\": %d, ", r->tf_at_bound);
        json_num(a.f, "tau_peak_Nm", r->tau_peak_Nm, 1);
        json_num(a.f, "taud_peak_Nm_s", r->taud_peak_Nm_s, 1);
        json_num(a.f, "qd_peak_rad_s", r->qd_peak_rad_s, 1);
        json_num(a.f, "solve_time_s", r->time_s, 1);
        fprintf(a.f, "\"iterations\": %d, \"status\": %d, \"ok\": %s}%s\n", r->iters,
                r->status, r->ok ? "true" : "false", i + 1 < n ? "," : "");
    }
    fputs("]}\n", a.f);
    return swing_afile_commit(&a, 0, msg, msg_cap);
}
