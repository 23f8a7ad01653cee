/* swing_report_json.c - JSON summary of a run and of a sweep (swing_report_json.h): a small
 * streaming writer (indentation, separators, escaping), reals "%.17g", non-finite as null. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "swing_afile.h"
#include "swing_report_json.h"
#include "swing_sqp.h"
#include "swing_status.h"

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
    if (t->taud_max_Nm_s[0] > 0)
        jw_nums(w, "taud_max_Nm_s", t->taud_max_Nm_s, 2);
    jw_nums(w, "tau_max_Nm", t->tau_max_Nm, 2);
    jw_str(w, "vel_mode", vel_mode_str((int)t->vel_mode));
    if (t->vel_mode != SWING_VEL_NONE)
        jw_nums(w, "qd_max_rad_s", t->qd_max_rad_s, 2);
    jw_int(w, "tick_hz", t->tick_hz);
    jw_nums(w, "tau_sat_Nm", t->tau_sat_Nm, 2);
    jw_num(w, "payload_kg", t->payload_kg);
    jw_bool(w, "release", t->release);
    if (t->target_set) {
        jw_nums(w, "target_m", t->target_xy_m, 2);
        jw_str(w, "target_objective",
               t->target_objective == SWING_TARGET_OBJ_MOTION_STOP ? "motion+stop" : "motion");
    }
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
    jw_str(&w, "objective_kind", t->objective == SWING_OBJ_TIME ? "time"
                                 : (t->objective == SWING_OBJ_EFFORT_TIME ? "effort+time"
                                                                           : "effort"));
    if (t->objective == SWING_OBJ_EFFORT_TIME)
        jw_num(&w, "time_weight", t->time_weight);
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
    jw_num(&w, "taud_margin_Nm_s", r->verify.taud_margin_Nm_s);
    jw_nums(&w, "taud_peak_Nm_s", r->verify.taud_peak_Nm_s, 2);
    jw_num(&w, "taud_shrink_Nm_s", r->taud_shrink_Nm_s);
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
        jw_nums(&w, "final_qd_rad_s", s->final_qd_rad_s, 2);
        jw_str(&w, "after_tf", s->stop_ticks > 0 ? "planned stop, then hold"
                                                  : "hold q(t_f)");
        jw_int(&w, "stop_ticks", s->stop_ticks);
        jw_num(&w, "rest_after_s", s->rest_after_s);
        jw_bool(&w, "at_rest", fabs(s->final_qd_rad_s[0]) < SWING_REPORT_REST_QD
                                   && fabs(s->final_qd_rad_s[1]) < SWING_REPORT_REST_QD);
        jw_nums(&w, "release_state", s->release_x, 4);
        if (t->target_set) {
            jw_num(&w, "landing_x_m", s->land_x_m);
            jw_num(&w, "landing_error_m", s->land_err_m);
        }
        jw_close(&w, '}');
    }
    if (run->release) {
        const swing_report_release *rl = run->release;
        jw_open(&w, "release", '{');
        jw_nums(&w, "q_rad", rl->z, 2);
        jw_nums(&w, "qd_rad_s", rl->z + 2, 2);
        jw_nums(&w, "qdd_rad_s2", rl->z + 4, 2);
        jw_nums(&w, "tip_m", rl->tip, 2);
        jw_nums(&w, "tip_velocity_m_s", rl->tip + 2, 2);
        jw_num(&w, "tip_speed_m_s", rl->speed_m_s);
        jw_num(&w, "flight_s", rl->flight_s);
        jw_num(&w, "landing_x_m", rl->land_x_m);
        jw_nums(&w, "target_m", rl->target_xy_m, 2);
        jw_num(&w, "landing_error_m", rl->err_m);
        jw_str(&w, "landing_check", "ballistic integration, 1e-6 s steps, no drag");
        jw_close(&w, '}');
    }
    if (run->stop && run->stop_task) {
        const swing_opt_result *sr = run->stop;
        double qe[2];
        qe[0] = sr->P[0][sr->n_ctrl - 1];
        qe[1] = sr->P[1][sr->n_ctrl - 1];
        jw_open(&w, "stop", '{');
        jw_str(&w, "status", swing_sqp_status_str(sr->status));
        jw_bool(&w, "ok", run->stop_ok);
        jw_str(&w, "limits", run->stop_task->tau_mode == SWING_TAU_NONE
                                 ? "none (no stop within the task's limits: the least-effort "
                                   "stop without the torque, torque-rate and speed limits)"
                                 : "the task's torque and speed limits");
        jw_str(&w, "model", run->task->release && run->task->payload_kg > 0
                                ? "arm without the payload" : "the motion's");
        jw_int(&w, "n_ctrl", sr->n_ctrl);
        jw_num(&w, "duration_s", sr->tf_s);
        jw_int(&w, "ticks_per_seg", (long)sr->ticks_per_seg);
        jw_num(&w, "J_N2m2s", sr->J);
        jw_num(&w, "J_motion_plus_stop_N2m2s", r->J + sr->J); /* what motion+stop minimises */
        jw_nums(&w, "rest_q_rad", qe, 2);
        jw_nums(&w, "tau_bound_Nm", run->stop_task->tau_max_Nm, 2);
        jw_num(&w, "tau_margin_Nm", sr->verify.tau_margin_Nm);
        jw_nums(&w, "tau_peak_Nm", sr->verify.tau_peak_Nm, 2);
        jw_num(&w, "qd_margin_rad_s", sr->verify.qd_margin_rad_s);
        jw_nums(&w, "qd_peak_rad_s", sr->verify.qd_peak_rad_s, 2);
        jw_open(&w, "control_points_rad", '[');
        for (j = 0; j < 2; j++)
            jw_nums(&w, 0, sr->P[j], sr->n_ctrl);
        jw_close(&w, ']');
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
