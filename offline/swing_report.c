/* swing_report.c - JSON summary, CSV time series and SVG figures of a run (swing_report.h).
 * Hand-written JSON (reals "%.17g", non-finite as null), CSV with units in the column names,
 * SVG drawn with a few plotting helpers below; every file goes through swing_afile (atomic). */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "swing_ctrl.h"
#include "swing_model.h"
#include "swing_plant.h"
#include "swing_afile.h"
#include "swing_report.h"
#include "swing_spline.h"
#include "swing_sqp.h"
#include "swing_status.h"

#define SVG_MAX_POLY 800          /* points per polyline: a figure stays small and smooth */

/* ---- trajectory and closed loop ---------------------------------------------------------------- */

int swing_report_traj(const swing_task *task, const swing_opt_result *res, int n,
                      swing_report_traj_pt *pts)
{
    int k, j;
    if (!task || !res || !pts || n < 2 || res->n_ctrl < SWING_SPLINE_MIN_CTRL || !(res->tf_s > 0))
        return SWING_STATUS_EINVAL;
    for (k = 0; k < n; k++) {
        swing_report_traj_pt *p = &pts[k];
        /* t exactly 0 and t_f at the ends; k / (n-1) keeps the interior evenly spaced */
        p->t_s = k == n - 1 ? res->tf_s : res->tf_s * (double)k / (double)(n - 1);
        for (j = 0; j < 2; j++)
            swing_spline_eval(res->n_ctrl, res->P[j], res->tf_s, p->t_s, &p->q_rad[j],
                              &p->qd_rad_s[j], &p->qdd_rad_s2[j]);
        swing_model_inverse(&task->model, p->q_rad, p->qd_rad_s, p->qdd_rad_s2, p->tau_Nm);
    }
    return SWING_STATUS_OK;
}

/* The runtime's parameter set from the header input (double storage, as the header defines). */
static int params_from_input(const swing_header_input *in, swing_pval *traj, swing_params *p)
{
    uint32_t sums[3];
    int i, j, n = in->n_ctrl;
    if (n < SWING_PARAMS_MIN_CTRL || n > SWING_PARAMS_MAX_CTRL)
        return SWING_STATUS_ERANGE;
    if (swing_header_checksums(in, sums, 0, 0) != SWING_STATUS_OK)
        return SWING_STATUS_ERANGE;
    memset(p, 0, sizeof(*p));
    p->format = SWING_PARAMS_FORMAT;
    p->n_ctrl = (uint32_t)n;
    p->tick_hz = in->tick_hz;
    p->ticks_per_seg = in->ticks_per_seg;
    for (i = 0; i < n; i++) {
        traj[i] = in->ctrl[0][i];
        traj[n + i] = in->ctrl[1][i];
    }
    traj[2 * n] = in->tf_s;
    p->traj = traj;
    for (i = 0; i < 7; i++)
        p->model[i] = in->model[i];
    for (i = 0; i < 2; i++)
        for (j = 0; j < 4; j++)
            p->K[i][j] = in->K[i][j];
    p->tau_max_Nm[0] = in->tau_max_Nm[0];
    p->tau_max_Nm[1] = in->tau_max_Nm[1];
    p->err_max_rad = in->err_max_rad;
    p->meas_q_max_rad = in->meas_q_max_rad;
    p->meas_qd_max_rad_s = in->meas_qd_max_rad_s;
    p->checksum = SWING_PVAL_CHECKSUM(sums[0], sums[1], sums[2]);
    return SWING_STATUS_OK;
}

int swing_report_sil_len(const swing_header_input *hin, int *n_out)
{
    static swing_ctrl ctl;   /* ~5 kB: kept off the stack */
    swing_pval traj[2 * SWING_PARAMS_MAX_CTRL + 1];
    swing_params p;
    double ticks;
    int st;
    if (!hin || !n_out)
        return SWING_STATUS_EINVAL;
    st = params_from_input(hin, traj, &p);
    if (st == SWING_STATUS_OK)
        st = swing_ctrl_init(&ctl, &p);
    if (st != SWING_STATUS_OK)
        return st;
    ticks = (double)ctl.c.n_seg * ctl.c.seg_ticks + ctl.c.tail_ticks
            + ceil(SWING_REPORT_SIL_HOLD_S * hin->tick_hz) + 1.0;
    *n_out = (int)ticks;
    return SWING_STATUS_OK;
}

int swing_report_sil(const swing_header_input *hin, const swing_task *task, int n,
                     swing_report_sil_pt *pts, swing_report_sil_sum *sum)
{
    static swing_ctrl ctl;
    swing_pval traj[2 * SWING_PARAMS_MAX_CTRL + 1];
    swing_params p;
    swing_plant_opts po;
    swing_plant pl;
    swing_report_sil_sum s;
    double dt;
    int st, k, j;

    if (!hin || !task || !pts || n < 1)
        return SWING_STATUS_EINVAL;
    st = params_from_input(hin, traj, &p);
    if (st == SWING_STATUS_OK)
        st = swing_ctrl_init(&ctl, &p);
    if (st != SWING_STATUS_OK)
        return st;
    memset(&s, 0, sizeof(s));
    s.tf_ticks = (int)(ctl.c.n_seg * ctl.c.seg_ticks);
    dt = 1.0 / hin->tick_hz;
    swing_plant_opts_default(&po, &task->model);
    st = swing_plant_init(&pl, &po, task->q0);
    if (st != SWING_STATUS_OK)
        return st;
    s.fault_tick = -1;
    for (k = 0; k < n; k++) {
        swing_report_sil_pt *pt = &pts[k];
        swing_meas meas;
        swing_cmd cmd;
        double e;
        pt->t_s = k * dt;
        (void)swing_ctrl_reference(&ctl, (uint32_t)k, pt->qdes_rad, pt->qddes_rad_s, 0);
        for (j = 0; j < 2; j++) {
            meas.q_rad[j] = pl.x[j];
            meas.qd_rad_s[j] = pl.x[2 + j];
        }
        pt->status = swing_ctrl_step(&ctl, &meas, &cmd);
        if (pt->status < 0 && s.fault_tick < 0)
            s.fault_tick = k;
        for (j = 0; j < 2; j++) {
            pt->q_rad[j] = pl.x[j];
            pt->qd_rad_s[j] = pl.x[2 + j];
            pt->tau_Nm[j] = cmd.tau_Nm[j];
            pt->err_rad[j] = pt->qdes_rad[j] - pl.x[j];
            e = fabs(pt->err_rad[j]);
            if (e > s.err_peak_rad)
                s.err_peak_rad = e;
            if (k <= s.tf_ticks && e > s.err_peak_tf_rad)
                s.err_peak_tf_rad = e;
            if (fabs(cmd.tau_Nm[j]) > s.tau_peak_Nm[j])
                s.tau_peak_Nm[j] = fabs(cmd.tau_Nm[j]);
        }
        /* a refused step leaves the state as it was; the controller's watchdog then acts */
        (void)swing_plant_step(&pl, cmd.tau_Nm, dt, SWING_REPORT_RK4_SUBSTEPS);
        s.final_status = pt->status;
    }
    s.ticks = n;
    s.sat_ticks = (int)ctl.d.sat_ticks;
    s.faults = ctl.d.faults;
    for (j = 0; j < 2; j++)
        s.final_err_rad[j] = ctl.c.hold_q_rad[j] - pts[n - 1].q_rad[j];
    if (sum)
        *sum = s;
    return SWING_STATUS_OK;
}

/* ---- JSON ----------------------------------------------------------------------------------------- */

#define JW_MAX_DEPTH 16

typedef struct jw {
    FILE *f;
    int depth;
    int count[JW_MAX_DEPTH];   /* items written at each level */
} jw;

static void jw_str_raw(FILE *f, const char *s)
{
    fputc('"', f);
    for (; s && *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            fprintf(f, "\\%c", c);
        else if (c == '\n')
            fputs("\\n", f);
        else if (c == '\t')
            fputs("\\t", f);
        else if (c < 0x20)
            fprintf(f, "\\u%04x", c);
        else
            fputc(c, f);
    }
    fputc('"', f);
}

/* Separator, indentation and "key": for the next item (key NULL inside arrays). */
static void jw_item(jw *w, const char *key)
{
    if (w->count[w->depth]++)
        fputc(',', w->f);
    fprintf(w->f, "\n%*s", 2 * w->depth, "");
    if (key) {
        jw_str_raw(w->f, key);
        fputs(": ", w->f);
    }
}

static void jw_open(jw *w, const char *key, char c)
{
    if (w->depth > 0 || w->count[0])
        jw_item(w, key);
    fputc(c, w->f);
    if (w->depth < JW_MAX_DEPTH - 1)
        w->depth++;
    w->count[w->depth] = 0;
}

static void jw_close(jw *w, char c)
{
    int had = w->count[w->depth];
    if (w->depth > 0)
        w->depth--;
    if (had)
        fprintf(w->f, "\n%*s", 2 * w->depth, "");
    fputc(c, w->f);
}

static void jw_num_raw(FILE *f, double v)
{
    if (isfinite(v))
        fprintf(f, "%.17g", v);
    else
        fputs("null", f);   /* JSON has no inf/nan: an unbounded margin is null */
}

static void jw_num(jw *w, const char *key, double v)
{
    jw_item(w, key);
    jw_num_raw(w->f, v);
}

static void jw_int(jw *w, const char *key, long v)
{
    jw_item(w, key);
    fprintf(w->f, "%ld", v);
}

static void jw_str(jw *w, const char *key, const char *s)
{
    jw_item(w, key);
    if (s)
        jw_str_raw(w->f, s);
    else
        fputs("null", w->f);
}

static void jw_bool(jw *w, const char *key, int b)
{
    jw_item(w, key);
    fputs(b ? "true" : "false", w->f);
}

/* A short numeric array on one line. */
static void jw_nums(jw *w, const char *key, const double *v, int n)
{
    int i;
    jw_item(w, key);
    fputc('[', w->f);
    for (i = 0; i < n; i++) {
        if (i)
            fputs(", ", w->f);
        jw_num_raw(w->f, v[i]);
    }
    fputc(']', w->f);
}

static const char *tau_mode_str(int m)
{
    return m == SWING_TAU_HARD ? "hard" : (m == SWING_TAU_SOFT ? "soft" : "none");
}

static const char *vel_mode_str(int m)
{
    return m == SWING_VEL_HULL ? "hull" : (m == SWING_VEL_POINTWISE ? "pointwise" : "none");
}

static const char *bound_name(int b)
{
    return b < 0 ? "tf_min" : (b > 0 ? "tf_max" : "none");
}

static void jw_task(jw *w, const swing_task *t, const char *path, uint64_t hash, int have_hash)
{
    char hex[24];
    jw_open(w, "task", '{');
    jw_str(w, "name", t->name);
    jw_str(w, "file", path);
    if (have_hash) {
        snprintf(hex, sizeof(hex), "0x%016llx", (unsigned long long)hash);
        jw_str(w, "input_hash_fnv1a64", hex);
    }
    jw_nums(w, "q0", t->q0, 4);
    jw_nums(w, "qf", t->qf, 4);
    jw_str(w, "state_order", "theta1_rad theta2_rad theta1_dot_rad_s theta2_dot_rad_s");
    jw_num(w, "tf_min_s", t->tf_min_s);
    jw_num(w, "tf_max_s", t->tf_max_s);
    jw_str(w, "tau_mode", tau_mode_str((int)t->tau_mode));
    jw_nums(w, "tau_max_Nm", t->tau_max_Nm, 2);
    jw_str(w, "vel_mode", vel_mode_str((int)t->vel_mode));
    if (t->vel_mode != SWING_VEL_NONE)
        jw_nums(w, "qd_max_rad_s", t->qd_max_rad_s, 2);
    jw_int(w, "tick_hz", t->tick_hz);
    jw_nums(w, "tau_sat_Nm", t->tau_sat_Nm, 2);
    jw_num(w, "watchdog_rad", t->watchdog_rad);
    jw_close(w, '}');
}

int swing_report_write_json(const char *path, const swing_report_run *run, char *msg,
                            size_t msg_cap)
{
    const swing_opt_result *r;
    const swing_task *t;
    swing_afile a;
    jw w;
    int st, j;

    if (!run || !run->task || !run->res || !run->opts)
        return SWING_STATUS_EINVAL;
    st = swing_afile_open(&a, path, msg, msg_cap);
    if (st)
        return st;
    r = run->res;
    t = run->task;
    memset(&w, 0, sizeof(w));
    w.f = a.f;
    jw_open(&w, 0, '{');
    jw_str(&w, "tool", run->tool_version);
    jw_task(&w, t, run->task_path, run->input_hash, 1);
    jw_open(&w, "solver", '{');
    jw_str(&w, "name", r->solver_name);
    jw_str(&w, "status", swing_sqp_status_str(r->status));
    jw_bool(&w, "converged", r->status == SWING_SQP_CONVERGED);
    jw_bool(&w, "ok", run->ok);
    jw_int(&w, "iterations", r->iters);
    jw_num(&w, "kkt", r->kkt);
    jw_num(&w, "max_violation", r->viol);
    jw_int(&w, "seed", (long)run->opts->seed);
    jw_int(&w, "starts", run->opts->starts);
    jw_bool(&w, "continuation", run->opts->continuation);
    jw_num(&w, "solve_time_s", r->time_s);
    jw_close(&w, '}');
    jw_int(&w, "n_ctrl", r->n_ctrl);
    jw_num(&w, "J_N2m2s", r->J);
    jw_num(&w, "objective", r->f);
    jw_num(&w, "tf_s", r->tf_s);
    jw_int(&w, "tick_hz", t->tick_hz);
    jw_int(&w, "ticks_per_seg", (long)r->ticks_per_seg);
    jw_num(&w, "tf_free_s", r->tf_free_s);
    jw_bool(&w, "tf_at_bound", r->tf_at_bound != 0);
    jw_str(&w, "tf_bound", bound_name(r->tf_at_bound));
    jw_open(&w, "baseline", '{');
    jw_str(&w, "kind", "cubic polynomial, best t_f");
    jw_num(&w, "J_N2m2s", r->baseline_J);
    jw_num(&w, "tf_s", r->baseline_tf_s);
    jw_num(&w, "saving_pct", 100.0 * (1.0 - r->J / r->baseline_J));
    jw_close(&w, '}');
    jw_open(&w, "margins", '{');
    jw_int(&w, "verify_points_per_seg", SWING_OPT_VERIFY_PER_SEG);
    jw_bool(&w, "verify_every_tick", 1);
    jw_num(&w, "tau_margin_Nm", r->verify.tau_margin_Nm);
    jw_nums(&w, "tau_peak_Nm", r->verify.tau_peak_Nm, 2);
    jw_num(&w, "qd_margin_rad_s", r->verify.qd_margin_rad_s);
    jw_nums(&w, "qd_peak_rad_s", r->verify.qd_peak_rad_s, 2);
    jw_num(&w, "tau_shrink_Nm", r->tau_shrink_Nm);
    jw_int(&w, "refine_rounds", r->refine_rounds);
    jw_int(&w, "grid_points", r->grid_points);
    jw_close(&w, '}');
    jw_open(&w, "multistart", '{');
    jw_int(&w, "starts", r->stats.starts);
    jw_int(&w, "converged", r->stats.n_converged);
    jw_int(&w, "within_1pct", r->stats.n_within_1pct);
    jw_num(&w, "J_best", r->stats.J_best);
    jw_num(&w, "J_median", r->stats.J_median);
    jw_num(&w, "J_worst", r->stats.J_worst);
    jw_num(&w, "start_time_median_s", r->stats.t_start_median_s);
    jw_close(&w, '}');
    if (run->sil) {
        const swing_report_sil_sum *s = run->sil;
        jw_open(&w, "closed_loop", '{');
        jw_str(&w, "plant", "RK4 of the task model, torque held over each tick");
        jw_int(&w, "ticks", s->ticks);
        jw_int(&w, "tf_ticks", s->tf_ticks);
        jw_int(&w, "saturated_ticks", s->sat_ticks);
        jw_str(&w, "final_status", swing_status_str(s->final_status));
        jw_int(&w, "faults", (long)s->faults);
        jw_int(&w, "fault_tick", s->fault_tick);
        jw_num(&w, "err_peak_rad", s->err_peak_rad);
        jw_num(&w, "err_peak_to_tf_rad", s->err_peak_tf_rad);
        jw_nums(&w, "tau_peak_Nm", s->tau_peak_Nm, 2);
        jw_nums(&w, "final_err_rad", s->final_err_rad, 2);
        jw_close(&w, '}');
    }
    jw_open(&w, "control_points_rad", '[');
    for (j = 0; j < 2; j++) {
        jw_nums(&w, 0, r->P[j], r->n_ctrl);
    }
    jw_close(&w, ']');
    jw_close(&w, '}');
    fputc('\n', a.f);
    return swing_afile_commit(&a, 0, msg, msg_cap);
}

int swing_report_write_sweep_json(const char *path, const char *tool_version,
                                  const swing_task *task, const swing_opt_opts *opts,
                                  const swing_report_sweep_row *rows, int n, char *msg,
                                  size_t msg_cap)
{
    swing_afile a;
    jw w;
    int st, i;
    if (!task || !opts || (!rows && n > 0) || n < 0)
        return SWING_STATUS_EINVAL;
    st = swing_afile_open(&a, path, msg, msg_cap);
    if (st)
        return st;
    memset(&w, 0, sizeof(w));
    w.f = a.f;
    jw_open(&w, 0, '{');
    jw_str(&w, "tool", tool_version);
    jw_task(&w, task, 0, 0, 0);
    jw_int(&w, "seed", (long)opts->seed);
    jw_int(&w, "starts", opts->starts);
    jw_open(&w, "sweep", '[');
    for (i = 0; i < n; i++) {
        const swing_report_sweep_row *r = &rows[i];
        jw_open(&w, 0, '{');
        jw_int(&w, "n_ctrl", r->n_ctrl);
        jw_str(&w, "status", swing_sqp_status_str(r->status));
        jw_bool(&w, "ok", r->ok);
        jw_num(&w, "J_N2m2s", r->J);
        jw_num(&w, "tf_s", r->tf_s);
        jw_num(&w, "tf_free_s", r->tf_free_s);
        jw_bool(&w, "tf_at_bound", r->tf_at_bound != 0);
        jw_str(&w, "tf_bound", bound_name(r->tf_at_bound));
        jw_num(&w, "solve_time_s", r->time_s);
        jw_int(&w, "iterations", r->iters);
        jw_num(&w, "kkt", r->kkt);
        jw_int(&w, "starts_converged", r->n_converged);
        jw_num(&w, "tau_margin_Nm", r->tau_margin_Nm);
        jw_num(&w, "qd_margin_rad_s", r->qd_margin_rad_s);
        jw_close(&w, '}');
    }
    jw_close(&w, ']');
    jw_close(&w, '}');
    fputc('\n', a.f);
    return swing_afile_commit(&a, 0, msg, msg_cap);
}

/* ---- CSV ------------------------------------------------------------------------------------------ */

static void csv_num(FILE *f, double v, int last)
{
    if (isfinite(v))
        fprintf(f, "%.17g", v);
    else
        fputs(v != v ? "nan" : (v > 0 ? "inf" : "-inf"), f);
    fputc(last ? '\n' : ',', f);
}

int swing_report_write_traj_csv(const char *path, const swing_report_traj_pt *pts, int n,
                                char *msg, size_t msg_cap)
{
    swing_afile a;
    int st, k;
    if (!pts || n < 1)
        return SWING_STATUS_EINVAL;
    st = swing_afile_open(&a, path, msg, msg_cap);
    if (st)
        return st;
    fputs("t_s,q1_rad,q2_rad,qd1_rad_s,qd2_rad_s,qdd1_rad_s2,qdd2_rad_s2,tau1_Nm,tau2_Nm\n", a.f);
    for (k = 0; k < n; k++) {
        const swing_report_traj_pt *p = &pts[k];
        csv_num(a.f, p->t_s, 0);
        csv_num(a.f, p->q_rad[0], 0);
        csv_num(a.f, p->q_rad[1], 0);
        csv_num(a.f, p->qd_rad_s[0], 0);
        csv_num(a.f, p->qd_rad_s[1], 0);
        csv_num(a.f, p->qdd_rad_s2[0], 0);
        csv_num(a.f, p->qdd_rad_s2[1], 0);
        csv_num(a.f, p->tau_Nm[0], 0);
        csv_num(a.f, p->tau_Nm[1], 1);
    }
    return swing_afile_commit(&a, 0, msg, msg_cap);
}

int swing_report_write_sil_csv(const char *path, const swing_report_sil_pt *pts, int n,
                               char *msg, size_t msg_cap)
{
    swing_afile a;
    int st, k;
    if (!pts || n < 1)
        return SWING_STATUS_EINVAL;
    st = swing_afile_open(&a, path, msg, msg_cap);
    if (st)
        return st;
    fputs("t_s,q1_des_rad,q2_des_rad,qd1_des_rad_s,qd2_des_rad_s,q1_rad,q2_rad,qd1_rad_s,"
          "qd2_rad_s,tau1_cmd_Nm,tau2_cmd_Nm,err1_rad,err2_rad,status\n", a.f);
    for (k = 0; k < n; k++) {
        const swing_report_sil_pt *p = &pts[k];
        csv_num(a.f, p->t_s, 0);
        csv_num(a.f, p->qdes_rad[0], 0);
        csv_num(a.f, p->qdes_rad[1], 0);
        csv_num(a.f, p->qddes_rad_s[0], 0);
        csv_num(a.f, p->qddes_rad_s[1], 0);
        csv_num(a.f, p->q_rad[0], 0);
        csv_num(a.f, p->q_rad[1], 0);
        csv_num(a.f, p->qd_rad_s[0], 0);
        csv_num(a.f, p->qd_rad_s[1], 0);
        csv_num(a.f, p->tau_Nm[0], 0);
        csv_num(a.f, p->tau_Nm[1], 0);
        csv_num(a.f, p->err_rad[0], 0);
        csv_num(a.f, p->err_rad[1], 0);
        fprintf(a.f, "%s\n", swing_status_str(p->status));
    }
    return swing_afile_commit(&a, 0, msg, msg_cap);
}

int swing_report_write_sweep_csv(const char *path, const swing_report_sweep_row *rows, int n,
                                 char *msg, size_t msg_cap)
{
    swing_afile a;
    int st, i;
    if (!rows || n < 1)
        return SWING_STATUS_EINVAL;
    st = swing_afile_open(&a, path, msg, msg_cap);
    if (st)
        return st;
    fputs("n_ctrl,J_N2m2s,tf_s,tf_free_s,tf_at_bound,solve_time_s,iterations,kkt,"
          "starts_converged,tau_margin_Nm,qd_margin_rad_s,status,ok\n", a.f);
    for (i = 0; i < n; i++) {
        const swing_report_sweep_row *r = &rows[i];
        fprintf(a.f, "%d,", r->n_ctrl);
        csv_num(a.f, r->J, 0);
        csv_num(a.f, r->tf_s, 0);
        csv_num(a.f, r->tf_free_s, 0);
        fprintf(a.f, "%d,", r->tf_at_bound);
        csv_num(a.f, r->time_s, 0);
        fprintf(a.f, "%d,", r->iters);
        csv_num(a.f, r->kkt, 0);
        fprintf(a.f, "%d,", r->n_converged);
        csv_num(a.f, r->tau_margin_Nm, 0);
        csv_num(a.f, r->qd_margin_rad_s, 0);
        fprintf(a.f, "%s,%d\n", swing_sqp_status_str(r->status), r->ok);
    }
    return swing_afile_commit(&a, 0, msg, msg_cap);
}

/* ---- SVG plotting helpers ------------------------------------------------------------------------- */

#define C_J1 "#1f5fa8"     /* joint 1: blue */
#define C_J2 "#e07b00"     /* joint 2: orange */
#define C_LIM "#c8102e"    /* limits: red, dashed */
#define C_REF "#555555"
#define DASH_LIM "6,4"
#define DASH_DES "5,3"

typedef struct svg_panel {
    double px, py, pw, ph;          /* plot area [px]: left, top, width, height */
    double xmin, xmax, ymin, ymax;  /* data range shown */
    double xstep, ystep;            /* tick spacing (linear axes) */
    int ylog;                       /* 1: log10 y axis */
    int id;                         /* clip path id */
} svg_panel;

static double sx(const svg_panel *p, double x)
{
    return p->px + (x - p->xmin) / (p->xmax - p->xmin) * p->pw;
}

static double sy(const svg_panel *p, double y)
{
    if (p->ylog) {
        double ly = log10(y > 1e-300 ? y : 1e-300);
        return p->py + p->ph - (ly - log10(p->ymin)) / (log10(p->ymax) - log10(p->ymin)) * p->ph;
    }
    return p->py + p->ph - (y - p->ymin) / (p->ymax - p->ymin) * p->ph;
}

static void svg_text_esc(FILE *f, const char *s)
{
    for (; *s; s++) {
        if (*s == '<')
            fputs("&lt;", f);
        else if (*s == '>')
            fputs("&gt;", f);
        else if (*s == '&')
            fputs("&amp;", f);
        else
            fputc(*s, f);
    }
}

/* anchor: "start", "middle", "end"; rot: degrees about (x, y). */
static void svg_text(FILE *f, double x, double y, const char *anchor, double size, double rot,
                     const char *weight, const char *s)
{
    fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"%s\" font-size=\"%.0f\"", x, y, anchor,
            size);
    if (weight)
        fprintf(f, " font-weight=\"%s\"", weight);
    if (rot != 0.0)
        fprintf(f, " transform=\"rotate(%.0f %.1f %.1f)\"", rot, x, y);
    fputc('>', f);
    svg_text_esc(f, s);
    fputs("</text>\n", f);
}

static void svg_begin(FILE *f, double w, double h)
{
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
               "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
               "viewBox=\"0 0 %.0f %.0f\" font-family=\"DejaVu Sans, Helvetica, Arial, "
               "sans-serif\" font-size=\"12\">\n"
               "<rect x=\"0\" y=\"0\" width=\"%.0f\" height=\"%.0f\" fill=\"white\"/>\n",
            w, h, w, h, w, h);
}

static void svg_end(FILE *f)
{
    fputs("</svg>\n", f);
}

/* A "nice" tick step (1, 2, 5 x 10^k) giving about `target` intervals over [lo, hi]. */
static double nice_step(double lo, double hi, double target)
{
    double raw = (hi - lo) / target, mag, nrm;
    if (!(raw > 0) || !isfinite(raw))
        return 1.0;
    mag = pow(10.0, floor(log10(raw)));
    nrm = raw / mag;
    return (nrm < 1.5 ? 1.0 : nrm < 3.0 ? 2.0 : nrm < 7.0 ? 5.0 : 10.0) * mag;
}

static void fmt_tick(char *buf, size_t cap, double v, double step)
{
    int dec = 0;
    if (fabs(v) < 1e-9 * step)
        v = 0.0;
    if (step < 1.0)
        dec = (int)ceil(-log10(step) - 1e-9);
    if (fabs(v) >= 1e5 || (v != 0.0 && fabs(v) < 1e-4))
        snprintf(buf, cap, "%g", v);
    else
        snprintf(buf, cap, "%.*f", dec, v);
}

/* Data range -> shown range: pad, guard a flat range, round out to whole ticks. */
static void axis_fit(double lo, double hi, double target, double *amin, double *amax,
                     double *step)
{
    double pad;
    if (!isfinite(lo) || !isfinite(hi) || lo > hi) {
        lo = 0.0;
        hi = 1.0;
    }
    if (hi - lo < 1e-12 * (fabs(lo) + fabs(hi)) + 1e-12) {
        pad = fabs(lo) > 0 ? 0.1 * fabs(lo) : 1.0;
        lo -= pad;
        hi += pad;
    }
    /* a little air, so a curve or a limit line does not run along the frame */
    pad = 0.03 * (hi - lo);
    lo = (lo >= 0 && lo - pad < 0) ? 0.0 : lo - pad;   /* keep a one-signed range one-signed */
    hi = (hi <= 0 && hi + pad > 0) ? 0.0 : hi + pad;
    *step = nice_step(lo, hi, target);
    *amin = floor(lo / *step + 1e-9) * *step;
    *amax = ceil(hi / *step - 1e-9) * *step;
}

static void range_add(double *lo, double *hi, double v)
{
    if (!isfinite(v))
        return;
    if (v < *lo)
        *lo = v;
    if (v > *hi)
        *hi = v;
}

/* Min/max of n values spaced `stride` doubles apart. */
static void range_of(double *lo, double *hi, const double *v, size_t stride, int n)
{
    int k;
    for (k = 0; k < n; k++)
        range_add(lo, hi, v[(size_t)k * stride]);
}

/* Frame, grid, tick labels, axis labels, title and the clip path of one panel. The x and y
 * ranges given are data ranges; linear axes are rounded out to whole ticks, except those
 * marked in exact (bit 0 x, bit 1 y), which are kept as given (ticks inside). */
static void panel_begin(FILE *f, svg_panel *p, int id, double px, double py, double pw, double ph,
                        double xlo, double xhi, int exact, double ylo, double yhi, int ylog,
                        const char *xlabel, const char *ylabel, const char *title)
{
    char buf[64];
    double v;
    int dec, k;

    p->px = px;
    p->py = py;
    p->pw = pw;
    p->ph = ph;
    p->id = id;
    p->ylog = ylog;
    if ((exact & 1) && xhi > xlo) {
        p->xmin = xlo;
        p->xmax = xhi;
        p->xstep = nice_step(xlo, xhi, pw / 90.0);
    } else {
        axis_fit(xlo, xhi, pw / 90.0, &p->xmin, &p->xmax, &p->xstep);
    }
    if (ylog) {
        if (!(ylo > 0))
            ylo = 1e-3;
        if (!(yhi > ylo))
            yhi = 10.0 * ylo;
        p->ymin = pow(10.0, floor(log10(ylo) + 1e-9));
        p->ymax = pow(10.0, ceil(log10(yhi) - 1e-9));
        p->ystep = 0;
    } else if ((exact & 2) && yhi > ylo) {
        p->ymin = ylo;
        p->ymax = yhi;
        p->ystep = nice_step(ylo, yhi, ph / 40.0);
    } else {
        axis_fit(ylo, yhi, ph / 40.0, &p->ymin, &p->ymax, &p->ystep);
    }

    fprintf(f, "<defs><clipPath id=\"clip%d\"><rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" "
               "height=\"%.1f\"/></clipPath></defs>\n", id, px, py, pw, ph);
    fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"#fbfbfb\" "
               "stroke=\"none\"/>\n", px, py, pw, ph);
    /* x grid and labels */
    for (k = (int)ceil(p->xmin / p->xstep - 1e-9); k * p->xstep <= p->xmax + 1e-9 * p->xstep;
         k++) {
        double X;
        v = k * p->xstep;
        X = sx(p, v);
        fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#e2e2e2\"/>\n",
                X, py, X, py + ph);
        fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#333\"/>\n", X,
                py + ph, X, py + ph + 4);
        fmt_tick(buf, sizeof(buf), v, p->xstep);
        svg_text(f, X, py + ph + 16, "middle", 11, 0, 0, buf);
    }
    /* y grid and labels */
    if (ylog) {
        int d0 = (int)floor(log10(p->ymin) + 0.5), d1 = (int)floor(log10(p->ymax) + 0.5), d, m;
        for (d = d0; d <= d1; d++) {
            for (m = 1; m <= 9; m++) {
                double Y;
                v = m * pow(10.0, d);
                if (v > p->ymax * (1 + 1e-9))
                    break;
                Y = sy(p, v);
                fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" "
                           "stroke=\"%s\"/>\n", px, Y, px + pw, Y, m == 1 ? "#d8d8d8" : "#f0f0f0");
                if (m == 1 || ((m == 2 || m == 5) && d1 - d0 <= 2)) {
                    fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" "
                               "stroke=\"#333\"/>\n", px - 4, Y, px, Y);
                    dec = d < 0 ? -d : 0;
                    snprintf(buf, sizeof(buf), "%.*f", dec, v);
                    svg_text(f, px - 7, Y + 4, "end", 11, 0, 0, buf);
                }
            }
        }
    } else {
        for (k = (int)ceil(p->ymin / p->ystep - 1e-9);
             k * p->ystep <= p->ymax + 1e-9 * p->ystep; k++) {
            double Y;
            v = k * p->ystep;
            Y = sy(p, v);
            fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" "
                       "stroke=\"%s\"/>\n", px, Y, px + pw, Y, k == 0 ? "#b0b0b0" : "#e2e2e2");
            fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#333\"/>\n",
                    px - 4, Y, px, Y);
            fmt_tick(buf, sizeof(buf), v, p->ystep);
            svg_text(f, px - 7, Y + 4, "end", 11, 0, 0, buf);
        }
    }
    fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" "
               "stroke=\"#333\"/>\n", px, py, pw, ph);
    if (xlabel)
        svg_text(f, px + pw / 2, py + ph + 34, "middle", 12, 0, 0, xlabel);
    if (ylabel)
        svg_text(f, px - 52, py + ph / 2, "middle", 12, -90, 0, ylabel);
    if (title)
        svg_text(f, px, py - 8, "start", 13, 0, "bold", title);
}

/* A polyline through n points (x[k*xs], y[k*ys]), decimated to about SVG_MAX_POLY points. */
static void panel_line(FILE *f, const svg_panel *p, const double *x, size_t xs, const double *y,
                       size_t ys, int n, const char *color, double width, const char *dash)
{
    int k, step = n > SVG_MAX_POLY ? (n + SVG_MAX_POLY - 1) / SVG_MAX_POLY : 1, col = 0;
    if (n < 1)
        return;
    fprintf(f, "<polyline clip-path=\"url(#clip%d)\" fill=\"none\" stroke=\"%s\" "
               "stroke-width=\"%.1f\" stroke-linejoin=\"round\"", p->id, color, width);
    if (dash)
        fprintf(f, " stroke-dasharray=\"%s\"", dash);
    fputs(" points=\"", f);
    for (k = 0;; k += step) {
        if (k > n - 1)
            k = n - 1;
        col += fprintf(f, "%.1f,%.1f ", sx(p, x[(size_t)k * xs]), sy(p, y[(size_t)k * ys]));
        if (col > 90) {
            fputc('\n', f);
            col = 0;
        }
        if (k == n - 1)
            break;
    }
    fputs("\"/>\n", f);
}

static void panel_hline(FILE *f, const svg_panel *p, double y, const char *color,
                        const char *dash)
{
    fprintf(f, "<line clip-path=\"url(#clip%d)\" x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" "
               "stroke=\"%s\" stroke-width=\"1.3\"%s%s%s/>\n", p->id, p->px, sy(p, y),
            p->px + p->pw, sy(p, y), color, dash ? " stroke-dasharray=\"" : "", dash ? dash : "",
            dash ? "\"" : "");
}

static void panel_vline(FILE *f, const svg_panel *p, double x, const char *color,
                        const char *dash, const char *label)
{
    double X = sx(p, x);
    fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" "
               "stroke-width=\"1\"%s%s%s/>\n", X, p->py, X, p->py + p->ph, color,
            dash ? " stroke-dasharray=\"" : "", dash ? dash : "", dash ? "\"" : "");
    /* t_f-like labels sit top left of the line, others (a fault) bottom right */
    if (label && label[0] == 't')
        svg_text(f, X - 3, p->py + 12, "end", 10, 0, 0, label);
    else if (label)
        svg_text(f, X + 3, p->py + p->ph - 5, "start", 10, 0, 0, label);
}

typedef struct legend_item {
    const char *color;
    const char *dash;      /* NULL: solid */
    int marker;            /* 0 line, 1 filled circle, 2 diamond, 3 hollow circle */
    const char *text;
} legend_item;

static void svg_marker(FILE *f, double X, double Y, int marker, const char *color)
{
    if (marker == 2)
        fprintf(f, "<path d=\"M %.1f %.1f l 6 6 l -6 6 l -6 -6 z\" fill=\"%s\" stroke=\"#222\" "
                   "stroke-width=\"0.8\"/>\n", X, Y - 6, color);
    else
        fprintf(f, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"4.5\" fill=\"%s\" stroke=\"%s\" "
                   "stroke-width=\"1.5\"/>\n", X, Y, marker == 3 ? "white" : color, color);
}

/* Legend box with its top-right corner at (x, y). */
static void svg_legend(FILE *f, double x, double y, const legend_item *it, int n)
{
    double w = 0, h = 8 + 16.0 * n;
    int i;
    for (i = 0; i < n; i++) {
        double tw = 6.5 * (double)strlen(it[i].text) + 40;
        if (tw > w)
            w = tw;
    }
    x -= w;
    fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"white\" "
               "fill-opacity=\"0.92\" stroke=\"#999\"/>\n", x, y, w, h);
    for (i = 0; i < n; i++) {
        double Y = y + 14 + 16.0 * i;
        if (it[i].marker)
            svg_marker(f, x + 18, Y - 4, it[i].marker, it[i].color);
        else
            fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" "
                       "stroke-width=\"2\"%s%s%s/>\n", x + 6, Y - 4, x + 30, Y - 4, it[i].color,
                    it[i].dash ? " stroke-dasharray=\"" : "", it[i].dash ? it[i].dash : "",
                    it[i].dash ? "\"" : "");
        svg_text(f, x + 36, Y, "start", 11, 0, 0, it[i].text);
    }
}

#define TRAJ_STRIDE (sizeof(swing_report_traj_pt) / sizeof(double))
#define SIL_STRIDE (sizeof(swing_report_sil_pt) / sizeof(double))

/* ---- figures -------------------------------------------------------------------------------------- */

static void fig_title(FILE *f, double w, const char *s)
{
    svg_text(f, w / 2, 22, "middle", 15, 0, "bold", s);
}

int swing_report_svg_traj(const char *path, const swing_task *task,
                          const swing_report_traj_pt *pts, int n, char *msg, size_t msg_cap)
{
    const double W = 760, PX = 80, PW = 640, PH = 170, GAP = 80, TOP = 62;
    const double *t = &pts[0].t_s;
    legend_item leg[3];
    svg_panel p;
    char title[160];
    double lo, hi;
    swing_afile a;
    int st, j, nleg;

    if (!task || !pts || n < 2)
        return SWING_STATUS_EINVAL;
    st = swing_afile_open(&a, path, msg, msg_cap);
    if (st)
        return st;
    svg_begin(a.f, W, TOP + 3 * PH + 2 * GAP + 55);
    snprintf(title, sizeof(title), "Task %s: optimised trajectory, t_f = %.4g s",
             task->name, pts[n - 1].t_s);
    fig_title(a.f, W, title);
    leg[0] = (legend_item){C_J1, 0, 0, "joint 1"};
    leg[1] = (legend_item){C_J2, 0, 0, "joint 2"};
    leg[2] = (legend_item){C_LIM, DASH_LIM, 0, "limit"};

    /* angles */
    lo = 1e300;
    hi = -1e300;
    range_of(&lo, &hi, &pts[0].q_rad[0], TRAJ_STRIDE, n);
    range_of(&lo, &hi, &pts[0].q_rad[1], TRAJ_STRIDE, n);
    panel_begin(a.f, &p, 1, PX, TOP, PW, PH, 0, pts[n - 1].t_s, 1, lo, hi, 0, "time t [s]",
                "angle [rad]", "Joint angles (theta1 from +x, theta2 relative)");
    for (j = 0; j < 2; j++)
        panel_line(a.f, &p, t, TRAJ_STRIDE, &pts[0].q_rad[j], TRAJ_STRIDE, n, j ? C_J2 : C_J1,
                   2.0, 0);
    svg_legend(a.f, PX + PW - 6, TOP + 6, leg, 2);

    /* velocities */
    lo = 1e300;
    hi = -1e300;
    range_of(&lo, &hi, &pts[0].qd_rad_s[0], TRAJ_STRIDE, n);
    range_of(&lo, &hi, &pts[0].qd_rad_s[1], TRAJ_STRIDE, n);
    nleg = 2;
    if (task->vel_mode != SWING_VEL_NONE) {
        for (j = 0; j < 2; j++) {
            range_add(&lo, &hi, task->qd_max_rad_s[j]);
            range_add(&lo, &hi, -task->qd_max_rad_s[j]);
        }
        nleg = 3;
    }
    panel_begin(a.f, &p, 2, PX, TOP + PH + GAP, PW, PH, 0, pts[n - 1].t_s, 1, lo, hi, 0,
                "time t [s]", "velocity [rad/s]", "Joint velocities");
    if (task->vel_mode != SWING_VEL_NONE)
        for (j = 0; j < 2; j++) {
            panel_hline(a.f, &p, task->qd_max_rad_s[j], C_LIM, DASH_LIM);
            panel_hline(a.f, &p, -task->qd_max_rad_s[j], C_LIM, DASH_LIM);
        }
    for (j = 0; j < 2; j++)
        panel_line(a.f, &p, t, TRAJ_STRIDE, &pts[0].qd_rad_s[j], TRAJ_STRIDE, n,
                   j ? C_J2 : C_J1, 2.0, 0);
    svg_legend(a.f, PX + PW - 6, TOP + PH + GAP + 6, leg, nleg);

    /* torques */
    lo = 1e300;
    hi = -1e300;
    range_of(&lo, &hi, &pts[0].tau_Nm[0], TRAJ_STRIDE, n);
    range_of(&lo, &hi, &pts[0].tau_Nm[1], TRAJ_STRIDE, n);
    nleg = 2;
    if (task->tau_mode != SWING_TAU_NONE) {
        for (j = 0; j < 2; j++) {
            range_add(&lo, &hi, task->tau_max_Nm[j]);
            range_add(&lo, &hi, -task->tau_max_Nm[j]);
        }
        nleg = 3;
    }
    panel_begin(a.f, &p, 3, PX, TOP + 2 * (PH + GAP), PW, PH, 0, pts[n - 1].t_s, 1, lo, hi, 0,
                "time t [s]", "torque [N m]", "Joint torques (inverse dynamics, eq. A.6)");
    if (task->tau_mode != SWING_TAU_NONE)
        for (j = 0; j < 2; j++) {
            panel_hline(a.f, &p, task->tau_max_Nm[j], C_LIM, DASH_LIM);
            panel_hline(a.f, &p, -task->tau_max_Nm[j], C_LIM, DASH_LIM);
        }
    for (j = 0; j < 2; j++)
        panel_line(a.f, &p, t, TRAJ_STRIDE, &pts[0].tau_Nm[j], TRAJ_STRIDE, n, j ? C_J2 : C_J1,
                   2.0, 0);
    svg_legend(a.f, PX + PW - 6, TOP + 2 * (PH + GAP) + 6, leg, nleg);
    svg_end(a.f);
    return swing_afile_commit(&a, 0, msg, msg_cap);
}

int swing_report_svg_baseline(const char *path, const swing_task *task,
                              const swing_opt_result *res, char *msg, size_t msg_cap)
{
    enum { NB = 240 };
    const double W = 760, H = 470, PX = 80, PY = 50, PW = 640, PH = 340;
    double tf[NB], J[NB], xlo, xhi, lo = 1e300, hi = -1e300, ref;
    char title[160], lab[3][96];
    legend_item leg[3];
    svg_panel p;
    swing_afile a;
    int st, k;

    if (!task || !res)
        return SWING_STATUS_EINVAL;
    ref = res->baseline_tf_s < res->tf_s ? res->baseline_tf_s : res->tf_s;
    xlo = 0.4 * ref;
    xhi = 2.5 * (res->baseline_tf_s > res->tf_s ? res->baseline_tf_s : res->tf_s);
    if (xlo < task->tf_min_s)
        xlo = task->tf_min_s;
    if (xhi > task->tf_max_s)
        xhi = task->tf_max_s;
    if (!(xhi > xlo))
        xhi = xlo + 1.0;
    for (k = 0; k < NB; k++) {
        tf[k] = xlo + (xhi - xlo) * k / (NB - 1);
        J[k] = swing_opt_cubic_effort(task, tf[k]);
        range_add(&lo, &hi, J[k]);
    }
    range_add(&lo, &hi, res->J);
    st = swing_afile_open(&a, path, msg, msg_cap);
    if (st)
        return st;
    svg_begin(a.f, W, H);
    snprintf(title, sizeof(title), "Task %s: effort J against motion time t_f", task->name);
    fig_title(a.f, W, title);
    panel_begin(a.f, &p, 1, PX, PY, PW, PH, xlo, xhi, 0, 0.8 * lo, 1.25 * hi, 1,
                "motion time t_f [s]", "effort J = 1/2 \xe2\x88\xab |tau|\xc2\xb2 dt [N\xc2\xb2 m\xc2\xb2 s]",
                0);
    panel_line(a.f, &p, tf, 1, J, 1, NB, C_REF, 2.0, 0);
    svg_marker(a.f, sx(&p, res->baseline_tf_s), sy(&p, res->baseline_J), 3, C_REF);
    svg_marker(a.f, sx(&p, res->tf_s), sy(&p, res->J), 2, C_LIM);
    panel_vline(a.f, &p, res->tf_s, C_LIM, "2,3", 0);
    snprintf(lab[0], sizeof(lab[0]), "cubic polynomial J(t_f) (unconstrained)");
    snprintf(lab[1], sizeof(lab[1]), "best cubic: J = %.4g at t_f = %.3g s", res->baseline_J,
             res->baseline_tf_s);
    snprintf(lab[2], sizeof(lab[2]), "optimised spline (n = %d): J* = %.4g at t_f = %.3g s",
             res->n_ctrl, res->J, res->tf_s);
    leg[0] = (legend_item){C_REF, 0, 0, lab[0]};
    leg[1] = (legend_item){C_REF, 0, 3, lab[1]};
    leg[2] = (legend_item){C_LIM, 0, 2, lab[2]};
    svg_legend(a.f, PX + PW - 6, PY + 6, leg, 3);
    snprintf(title, sizeof(title), "saving against the best cubic: %.1f %%",
             100.0 * (1.0 - res->J / res->baseline_J));
    svg_text(a.f, PX + PW / 2, H - 18, "middle", 12, 0, 0, title);
    svg_end(a.f);
    return swing_afile_commit(&a, 0, msg, msg_cap);
}

/* Blend from a light to a dark blue: frame k of n. */
static void frame_color(char *buf, size_t cap, int k, int n)
{
    double s = n > 1 ? (double)k / (n - 1) : 1.0;
    int r = (int)(190 - 160 * s), g = (int)(205 - 140 * s), b = (int)(230 - 70 * s);
    snprintf(buf, cap, "#%02x%02x%02x", r, g, b);
}

int swing_report_svg_arm(const char *path, const swing_task *task,
                         const swing_report_traj_pt *pts, int n, char *msg, size_t msg_cap)
{
    enum { FRAMES = 13 };
    const double W = 640, H = 640, PX = 70, PY = 50;
    double l1 = task ? task->model.l_m[0] : 0, l2 = task ? task->model.l_m[1] : 0;
    double reach, side, cx, cy, plot;
    double ex[SVG_MAX_POLY], ey[SVG_MAX_POLY];
    char col[16], col1[16], title[160];
    legend_item leg[3];
    svg_panel p;
    swing_afile a;
    int st, k, m, ne;

    if (!task || !pts || n < 2)
        return SWING_STATUS_EINVAL;
    st = swing_afile_open(&a, path, msg, msg_cap);
    if (st)
        return st;
    /* equal scales: a square plot area, the range centred on the workspace actually used */
    {
        double xl = 0, xh = 0, yl = 0, yh = 0;
        for (k = 0; k < n; k++) {
            double t1 = pts[k].q_rad[0], t12 = t1 + pts[k].q_rad[1];
            double x1 = l1 * cos(t1), y1 = l1 * sin(t1);
            range_add(&xl, &xh, x1);
            range_add(&yl, &yh, y1);
            range_add(&xl, &xh, x1 + l2 * cos(t12));
            range_add(&yl, &yh, y1 + l2 * sin(t12));
        }
        reach = l1 + l2;
        side = (xh - xl > yh - yl ? xh - xl : yh - yl) + 0.2 * reach;
        cx = 0.5 * (xl + xh);
        cy = 0.5 * (yl + yh);
    }
    svg_begin(a.f, W, H);
    snprintf(title, sizeof(title), "Task %s: stop-motion of the arm, %d frames over %.3g s",
             task->name, FRAMES, pts[n - 1].t_s);
    fig_title(a.f, W, title);
    plot = W - PX - 30;
    panel_begin(a.f, &p, 1, PX, PY, plot, plot, cx - side / 2, cx + side / 2, 3, cy - side / 2,
                cy + side / 2, 0, "x [m]", "y [m]", 0);
    /* end-effector path */
    ne = n < SVG_MAX_POLY ? n : SVG_MAX_POLY;
    for (m = 0; m < ne; m++) {
        const swing_report_traj_pt *q = &pts[(size_t)m * (size_t)(n - 1) / (size_t)(ne - 1)];
        double t1 = q->q_rad[0], t12 = t1 + q->q_rad[1];
        ex[m] = l1 * cos(t1) + l2 * cos(t12);
        ey[m] = l1 * sin(t1) + l2 * sin(t12);
    }
    panel_line(a.f, &p, ex, 1, ey, 1, ne, C_J2, 1.2, "4,3");
    for (m = 0; m < FRAMES; m++) {
        const swing_report_traj_pt *q = &pts[(size_t)m * (size_t)(n - 1) / (FRAMES - 1)];
        double t1 = q->q_rad[0], t12 = t1 + q->q_rad[1];
        double x1 = l1 * cos(t1), y1 = l1 * sin(t1);
        double x2 = x1 + l2 * cos(t12), y2 = y1 + l2 * sin(t12);
        double w = (m == 0 || m == FRAMES - 1) ? 3.2 : 2.2;
        frame_color(col, sizeof(col), m, FRAMES);
        fprintf(a.f, "<polyline clip-path=\"url(#clip1)\" fill=\"none\" stroke=\"%s\" "
                     "stroke-width=\"%.1f\" stroke-linecap=\"round\" stroke-linejoin=\"round\" "
                     "points=\"%.1f,%.1f %.1f,%.1f %.1f,%.1f\"/>\n", col, w, sx(&p, 0), sy(&p, 0),
                sx(&p, x1), sy(&p, y1), sx(&p, x2), sy(&p, y2));
        fprintf(a.f, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3\" fill=\"white\" stroke=\"%s\" "
                     "stroke-width=\"1.5\"/>\n", sx(&p, x1), sy(&p, y1), col);
        fprintf(a.f, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3.5\" fill=\"%s\"/>\n", sx(&p, x2),
                sy(&p, y2), col);
        {
            /* the frame's time beside its tip, pushed outwards from the base */
            double d = sqrt(x2 * x2 + y2 * y2);
            double ux = d > 1e-9 ? x2 / d : 1.0, uy = d > 1e-9 ? y2 / d : 0.0;
            char tl[24];
            snprintf(tl, sizeof(tl), "%.2f s", q->t_s);
            svg_text(a.f, sx(&p, x2) + 17 * ux, sy(&p, y2) - 17 * uy + 4, "middle", 9, 0, 0, tl);
        }
    }
    /* base: a fixed pivot */
    fprintf(a.f, "<path d=\"M %.1f %.1f l -9 14 l 18 0 z\" fill=\"#777\"/>\n"
                 "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"4.5\" fill=\"#222\"/>\n",
            sx(&p, 0), sy(&p, 0), sx(&p, 0), sy(&p, 0));
    /* gravity arrow */
    fprintf(a.f, "<g stroke=\"#444\" stroke-width=\"1.5\" fill=\"#444\">"
                 "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\"/>"
                 "<path d=\"M %.1f %.1f l -5 -9 l 10 0 z\"/></g>\n",
            PX + plot - 26, PY + plot - 70, PX + plot - 26, PY + plot - 30, PX + plot - 26,
            PY + plot - 22);
    svg_text(a.f, PX + plot - 34, PY + plot - 48, "end", 11, 0, 0, "g");
    frame_color(col, sizeof(col), 0, FRAMES);
    frame_color(col1, sizeof(col1), FRAMES - 1, FRAMES);
    leg[0] = (legend_item){col, 0, 0, "t = 0"};
    leg[1] = (legend_item){col1, 0, 0, "t = t_f"};
    leg[2] = (legend_item){C_J2, "4,3", 0, "end-effector path"};
    svg_legend(a.f, PX + plot - 6, PY + 6, leg, 3);
    svg_end(a.f);
    return swing_afile_commit(&a, 0, msg, msg_cap);
}

int swing_report_svg_sil(const char *path, const swing_task *task, const swing_report_sil_pt *pts,
                         int n, double tf_s, char *msg, size_t msg_cap)
{
    enum { MAXE = 4 * SVG_MAX_POLY };
    const double W = 760, PX = 80, PW = 640, PH = 170, GAP = 80, TOP = 62;
    const double *t = &pts[0].t_s;
    static double emrad[2][MAXE], te[MAXE];
    legend_item leg[4];
    svg_panel p;
    char title[160];
    double lo, hi;
    swing_afile a;
    int st, j, k, ne, step, fault_k = -1;
    char fault_lab[48];

    if (!task || !pts || n < 2)
        return SWING_STATUS_EINVAL;
    for (k = 0; k < n && fault_k < 0; k++)
        if (pts[k].status < 0)
            fault_k = k;
    if (fault_k >= 0)
        snprintf(fault_lab, sizeof(fault_lab), "fault: %s", swing_status_str(pts[fault_k].status));
    st = swing_afile_open(&a, path, msg, msg_cap);
    if (st)
        return st;
    svg_begin(a.f, W, TOP + 3 * PH + 2 * GAP + 55);
    snprintf(title, sizeof(title), "Task %s: closed loop (runtime controller + RK4 plant, %d Hz)",
             task->name, task->tick_hz);
    fig_title(a.f, W, title);

    lo = 1e300;
    hi = -1e300;
    for (j = 0; j < 2; j++) {
        range_of(&lo, &hi, &pts[0].qdes_rad[j], SIL_STRIDE, n);
        range_of(&lo, &hi, &pts[0].q_rad[j], SIL_STRIDE, n);
    }
    panel_begin(a.f, &p, 1, PX, TOP, PW, PH, 0, pts[n - 1].t_s, 1, lo, hi, 0, "time t [s]",
                "angle [rad]", "Desired (dashed) and actual (solid) joint angles");
    panel_vline(a.f, &p, tf_s, "#666", "2,3", "t_f");
    if (fault_k >= 0)
        panel_vline(a.f, &p, pts[fault_k].t_s, C_LIM, "2,2", fault_lab);
    for (j = 0; j < 2; j++) {
        panel_line(a.f, &p, t, SIL_STRIDE, &pts[0].q_rad[j], SIL_STRIDE, n, j ? C_J2 : C_J1, 2.0,
                   0);
        panel_line(a.f, &p, t, SIL_STRIDE, &pts[0].qdes_rad[j], SIL_STRIDE, n, "#111", 1.2,
                   DASH_DES);
    }
    leg[0] = (legend_item){C_J1, 0, 0, "joint 1 actual"};
    leg[1] = (legend_item){C_J2, 0, 0, "joint 2 actual"};
    leg[2] = (legend_item){"#111", DASH_DES, 0, "desired"};
    svg_legend(a.f, PX + PW - 6, TOP + 6, leg, 3);

    /* tracking error in mrad, decimated by block maxima so a spike is not lost */
    step = n > MAXE ? (n + MAXE - 1) / MAXE : 1;
    ne = 0;
    lo = 1e300;
    hi = -1e300;
    for (k = 0; k < n && ne < MAXE; k += step, ne++) {
        int i, end = k + step < n ? k + step : n;
        te[ne] = pts[k].t_s;
        for (j = 0; j < 2; j++) {
            double e = pts[k].err_rad[j];
            for (i = k; i < end; i++)
                if (fabs(pts[i].err_rad[j]) > fabs(e))
                    e = pts[i].err_rad[j];
            emrad[j][ne] = 1e3 * e;
            range_add(&lo, &hi, emrad[j][ne]);
        }
    }
    panel_begin(a.f, &p, 2, PX, TOP + PH + GAP, PW, PH, 0, pts[n - 1].t_s, 1, lo, hi, 0,
                "time t [s]", "error q_d - q [mrad]", "Tracking error");
    panel_vline(a.f, &p, tf_s, "#666", "2,3", "t_f");
    if (fault_k >= 0)
        panel_vline(a.f, &p, pts[fault_k].t_s, C_LIM, "2,2", fault_lab);
    for (j = 0; j < 2; j++)
        panel_line(a.f, &p, te, 1, emrad[j], 1, ne, j ? C_J2 : C_J1, 1.6, 0);
    leg[0] = (legend_item){C_J1, 0, 0, "joint 1"};
    leg[1] = (legend_item){C_J2, 0, 0, "joint 2"};
    svg_legend(a.f, PX + PW - 6, TOP + PH + GAP + 6, leg, 2);

    lo = 1e300;
    hi = -1e300;
    for (j = 0; j < 2; j++) {
        range_of(&lo, &hi, &pts[0].tau_Nm[j], SIL_STRIDE, n);
        range_add(&lo, &hi, task->tau_sat_Nm[j]);
        range_add(&lo, &hi, -task->tau_sat_Nm[j]);
    }
    panel_begin(a.f, &p, 3, PX, TOP + 2 * (PH + GAP), PW, PH, 0, pts[n - 1].t_s, 1, lo, hi, 0,
                "time t [s]", "torque [N m]", "Commanded torque (clipped to the actuator limit)");
    panel_vline(a.f, &p, tf_s, "#666", "2,3", "t_f");
    if (fault_k >= 0)
        panel_vline(a.f, &p, pts[fault_k].t_s, C_LIM, "2,2", fault_lab);
    for (j = 0; j < 2; j++) {
        panel_hline(a.f, &p, task->tau_sat_Nm[j], C_LIM, DASH_LIM);
        panel_hline(a.f, &p, -task->tau_sat_Nm[j], C_LIM, DASH_LIM);
    }
    for (j = 0; j < 2; j++)
        panel_line(a.f, &p, t, SIL_STRIDE, &pts[0].tau_Nm[j], SIL_STRIDE, n, j ? C_J2 : C_J1,
                   1.8, 0);
    leg[2] = (legend_item){C_LIM, DASH_LIM, 0, "actuator limit"};
    svg_legend(a.f, PX + PW - 6, TOP + 2 * (PH + GAP) + 6, leg, 3);
    svg_end(a.f);
    return swing_afile_commit(&a, 0, msg, msg_cap);
}

int swing_report_svg_sweep(const char *path, const swing_task *task,
                           const swing_report_sweep_row *rows, int n, double baseline_J,
                           char *msg, size_t msg_cap)
{
    enum { MAXR = SWING_PARAMS_MAX_CTRL + 1 };
    const double W = 760, PX = 80, PW = 640, PH = 220, GAP = 80, TOP = 62;
    double x[MAXR], y[MAXR], ts[MAXR], lo = 1e300, hi = -1e300, xlo, xhi;
    char title[160], lab[96];
    legend_item leg[4];
    svg_panel p;
    swing_afile a;
    int st, i, m = 0;

    if (!task || !rows || n < 1)
        return SWING_STATUS_EINVAL;
    for (i = 0; i < n && m < MAXR; i++) {
        x[m] = rows[i].n_ctrl;
        y[m] = rows[i].J;
        ts[m] = rows[i].time_s;
        range_add(&lo, &hi, rows[i].J);
        m++;
    }
    if (isfinite(baseline_J))
        range_add(&lo, &hi, baseline_J);
    st = swing_afile_open(&a, path, msg, msg_cap);
    if (st)
        return st;
    svg_begin(a.f, W, TOP + 2 * PH + GAP + 55);
    snprintf(title, sizeof(title), "Task %s: optimal effort and solve time against n_ctrl",
             task->name);
    fig_title(a.f, W, title);
    xlo = x[0] - 0.5;
    xhi = x[m - 1] + 0.5;
    /* J* spans decades between few and many points: log axis */
    panel_begin(a.f, &p, 1, PX, TOP, PW, PH, xlo, xhi, 1, 0.9 * lo, 1.1 * hi, 1,
                "control points per joint n_ctrl", "J* [N\xc2\xb2 m\xc2\xb2 s]",
                "Optimal effort J* (log scale)");
    if (isfinite(baseline_J))
        panel_hline(a.f, &p, baseline_J, C_REF, DASH_LIM);
    panel_line(a.f, &p, x, 1, y, 1, m, C_J1, 1.5, 0);
    for (i = 0; i < m; i++)
        svg_marker(a.f, sx(&p, x[i]), sy(&p, y[i]),
                   !rows[i].ok ? 2 : (rows[i].tf_at_bound ? 3 : 1), !rows[i].ok ? C_LIM : C_J1);
    leg[0] = (legend_item){C_J1, 0, 1, "J*, t_f interior"};
    leg[1] = (legend_item){C_J1, 0, 3, "J*, t_f at a bound"};
    leg[2] = (legend_item){C_LIM, 0, 2, "not converged / limits not met"};
    snprintf(lab, sizeof(lab), "best cubic polynomial J = %.4g", baseline_J);
    leg[3] = (legend_item){C_REF, DASH_LIM, 0, lab};
    svg_legend(a.f, PX + PW - 6, TOP + 6, leg, isfinite(baseline_J) ? 4 : 3);

    lo = 0;
    hi = -1e300;
    for (i = 0; i < m; i++)
        range_add(&lo, &hi, ts[i]);
    panel_begin(a.f, &p, 2, PX, TOP + PH + GAP, PW, PH, xlo, xhi, 1, lo, hi, 0,
                "control points per joint n_ctrl", "solve time [s]",
                "Solve time (whole multi-start)");
    panel_line(a.f, &p, x, 1, ts, 1, m, C_J2, 1.5, 0);
    for (i = 0; i < m; i++)
        svg_marker(a.f, sx(&p, x[i]), sy(&p, ts[i]), 1, C_J2);
    svg_end(a.f);
    return swing_afile_commit(&a, 0, msg, msg_cap);
}
