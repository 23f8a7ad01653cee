/* swing_report_csv.c - CSV time series (swing_report_csv.h): one header row with units in the
 * column names, reals "%.17g", non-finite as nan / inf / -inf. */
#include <math.h>
#include <stdio.h>
#include "swing_afile.h"
#include "swing_report_csv.h"
#include "swing_sqp.h"
#include "swing_status.h"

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
        csv_num(a.f, p->qd_des_rad_s[0], 0);
        csv_num(a.f, p->qd_des_rad_s[1], 0);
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
