/* swing_report_svg.c - the figures of a run and of a sweep (swing_report_svg.h), drawn with the
 * plotting helpers of swing_svg.h; every file goes through swing_afile (atomic). */
#include <math.h>
#include <stdio.h>
#include "swing_afile.h"
#include "swing_report_svg.h"
#include "swing_status.h"
#include "swing_svg.h"

#define C_J1 "#1f5fa8"     /* joint 1: blue */
#define C_J2 "#e07b00"     /* joint 2: orange */
#define C_LIM "#c8102e"    /* limits: red, dashed */
#define C_REF "#555555"
#define DASH_LIM "6,4"
#define DASH_DES "5,3"

#define TRAJ_STRIDE (sizeof(swing_report_traj_pt) / sizeof(double))
#define SIL_STRIDE (sizeof(swing_report_sil_pt) / sizeof(double))

static void fig_title(FILE *f, double w, const char *s)
{
    swing_svg_text(f, w / 2, 22, "middle", 15, 0, "bold", s);
}

int swing_report_svg_traj(const char *path, const swing_task *task,
                          const swing_report_traj_pt *pts, int n, char *msg, size_t msg_cap)
{
    return swing_report_svg_traj_stop(path, task, pts, n, -1.0, msg, msg_cap);
}

int swing_report_svg_traj_stop(const char *path, const swing_task *task,
                               const swing_report_traj_pt *pts, int n, double tf_s, char *msg,
                               size_t msg_cap)
{
    const double W = 760, PX = 80, PW = 640, PH = 170, GAP = 80, TOP = 62;
    const double *t = &pts[0].t_s;
    swing_svg_legend_item leg[3];
    swing_svg_panel p;
    char title[160];
    double lo, hi;
    swing_afile a;
    int st, j, nleg;

    if (!task || !pts || n < 2)
        return SWING_STATUS_EINVAL;
    st = swing_afile_open(&a, path, msg, msg_cap);
    if (st)
        return st;
    swing_svg_begin(a.f, W, TOP + 4 * PH + 3 * GAP + 55);
    if (tf_s > 0.0)
        snprintf(title, sizeof(title),
                 "Task %s: trajectory to t_f = %.4g s, planned stop to %.4g s", task->name, tf_s,
                 pts[n - 1].t_s);
    else
        snprintf(title, sizeof(title), "Task %s: optimised trajectory, t_f = %.4g s",
                 task->name, pts[n - 1].t_s);
    fig_title(a.f, W, title);
    leg[0] = (swing_svg_legend_item){C_J1, 0, 0, "joint 1"};
    leg[1] = (swing_svg_legend_item){C_J2, 0, 0, "joint 2"};
    leg[2] = (swing_svg_legend_item){C_LIM, DASH_LIM, 0, "limit"};

    /* angles */
    lo = 1e300;
    hi = -1e300;
    swing_svg_range_of(&lo, &hi, &pts[0].q_rad[0], TRAJ_STRIDE, n);
    swing_svg_range_of(&lo, &hi, &pts[0].q_rad[1], TRAJ_STRIDE, n);
    swing_svg_panel_begin(a.f, &p, 1, PX, TOP, PW, PH, 0, pts[n - 1].t_s, 1, lo, hi, 0,
                          "time t [s]", "angle [rad]",
                          "Joint angles (theta1 from +x, theta2 relative)");
    for (j = 0; j < 2; j++)
        swing_svg_line(a.f, &p, t, TRAJ_STRIDE, &pts[0].q_rad[j], TRAJ_STRIDE, n, j ? C_J2 : C_J1,
                       2.0, 0);
    if (tf_s > 0.0)
        swing_svg_vline(a.f, &p, tf_s, C_LIM, DASH_LIM, "t_f: release, stop");
    swing_svg_legend(a.f, PX + PW - 6, TOP + 6, leg, 2);

    /* velocities */
    lo = 1e300;
    hi = -1e300;
    swing_svg_range_of(&lo, &hi, &pts[0].qd_rad_s[0], TRAJ_STRIDE, n);
    swing_svg_range_of(&lo, &hi, &pts[0].qd_rad_s[1], TRAJ_STRIDE, n);
    nleg = 2;
    if (task->vel_mode != SWING_VEL_NONE) {
        for (j = 0; j < 2; j++) {
            swing_svg_range_add(&lo, &hi, task->qd_max_rad_s[j]);
            swing_svg_range_add(&lo, &hi, -task->qd_max_rad_s[j]);
        }
        nleg = 3;
    }
    swing_svg_panel_begin(a.f, &p, 2, PX, TOP + PH + GAP, PW, PH, 0, pts[n - 1].t_s, 1, lo, hi, 0,
                          "time t [s]", "velocity [rad/s]", "Joint velocities");
    if (task->vel_mode != SWING_VEL_NONE)
        for (j = 0; j < 2; j++) {
            swing_svg_hline(a.f, &p, task->qd_max_rad_s[j], C_LIM, DASH_LIM);
            swing_svg_hline(a.f, &p, -task->qd_max_rad_s[j], C_LIM, DASH_LIM);
        }
    for (j = 0; j < 2; j++)
        swing_svg_line(a.f, &p, t, TRAJ_STRIDE, &pts[0].qd_rad_s[j], TRAJ_STRIDE, n,
                       j ? C_J2 : C_J1, 2.0, 0);
    if (tf_s > 0.0)
        swing_svg_vline(a.f, &p, tf_s, C_LIM, DASH_LIM, "t_f: release, stop");
    swing_svg_legend(a.f, PX + PW - 6, TOP + PH + GAP + 6, leg, nleg);

    /* torques */
    lo = 1e300;
    hi = -1e300;
    swing_svg_range_of(&lo, &hi, &pts[0].tau_Nm[0], TRAJ_STRIDE, n);
    swing_svg_range_of(&lo, &hi, &pts[0].tau_Nm[1], TRAJ_STRIDE, n);
    nleg = 2;
    if (task->tau_mode != SWING_TAU_NONE) {
        for (j = 0; j < 2; j++) {
            swing_svg_range_add(&lo, &hi, task->tau_max_Nm[j]);
            swing_svg_range_add(&lo, &hi, -task->tau_max_Nm[j]);
        }
        nleg = 3;
    }
    swing_svg_panel_begin(a.f, &p, 3, PX, TOP + 2 * (PH + GAP), PW, PH, 0, pts[n - 1].t_s, 1, lo,
                          hi, 0, "time t [s]", "torque [N m]",
                          "Joint torques (inverse dynamics, eq. A.6)");
    if (task->tau_mode != SWING_TAU_NONE)
        for (j = 0; j < 2; j++) {
            swing_svg_hline(a.f, &p, task->tau_max_Nm[j], C_LIM, DASH_LIM);
            swing_svg_hline(a.f, &p, -task->tau_max_Nm[j], C_LIM, DASH_LIM);
        }
    for (j = 0; j < 2; j++)
        swing_svg_line(a.f, &p, t, TRAJ_STRIDE, &pts[0].tau_Nm[j], TRAJ_STRIDE, n, j ? C_J2 : C_J1,
                       2.0, 0);
    if (tf_s > 0.0)
        swing_svg_vline(a.f, &p, tf_s, C_LIM, DASH_LIM, "t_f: release, stop");
    swing_svg_legend(a.f, PX + PW - 6, TOP + 2 * (PH + GAP) + 6, leg, nleg);

    /* torque rates (issue 13): jumps at the knots, the spline's jerk is piecewise constant */
    lo = 1e300;
    hi = -1e300;
    swing_svg_range_of(&lo, &hi, &pts[0].taud_Nm_s[0], TRAJ_STRIDE, n);
    swing_svg_range_of(&lo, &hi, &pts[0].taud_Nm_s[1], TRAJ_STRIDE, n);
    nleg = 2;
    if (task->taud_max_Nm_s[0] > 0) {
        for (j = 0; j < 2; j++) {
            swing_svg_range_add(&lo, &hi, task->taud_max_Nm_s[j]);
            swing_svg_range_add(&lo, &hi, -task->taud_max_Nm_s[j]);
        }
        nleg = 3;
    }
    swing_svg_panel_begin(a.f, &p, 4, PX, TOP + 3 * (PH + GAP), PW, PH, 0, pts[n - 1].t_s, 1, lo,
                          hi, 0, "time t [s]", "torque rate [N m/s]",
                          "Torque rates d\xcf\x84/dt (jumps at the knots: piecewise-constant jerk)");
    if (task->taud_max_Nm_s[0] > 0)
        for (j = 0; j < 2; j++) {
            swing_svg_hline(a.f, &p, task->taud_max_Nm_s[j], C_LIM, DASH_LIM);
            swing_svg_hline(a.f, &p, -task->taud_max_Nm_s[j], C_LIM, DASH_LIM);
        }
    for (j = 0; j < 2; j++)
        swing_svg_line(a.f, &p, t, TRAJ_STRIDE, &pts[0].taud_Nm_s[j], TRAJ_STRIDE, n,
                       j ? C_J2 : C_J1, 2.0, 0);
    if (tf_s > 0.0)
        swing_svg_vline(a.f, &p, tf_s, C_LIM, DASH_LIM, "t_f: release, stop");
    swing_svg_legend(a.f, PX + PW - 6, TOP + 3 * (PH + GAP) + 6, leg, nleg);
    swing_svg_end(a.f);
    return swing_afile_commit(&a, 0, msg, msg_cap);
}

int swing_report_svg_baseline(const char *path, const swing_task *task,
                              const swing_opt_result *res, char *msg, size_t msg_cap)
{
    enum { NB = 240 };
    const double W = 760, H = 470, PX = 80, PY = 50, PW = 640, PH = 340;
    double tf[NB], J[NB], xlo, xhi, lo = 1e300, hi = -1e300, ref;
    char title[160], lab[3][96];
    swing_svg_legend_item leg[3];
    swing_svg_panel p;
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
        swing_svg_range_add(&lo, &hi, J[k]);
    }
    swing_svg_range_add(&lo, &hi, res->J);
    st = swing_afile_open(&a, path, msg, msg_cap);
    if (st)
        return st;
    swing_svg_begin(a.f, W, H);
    snprintf(title, sizeof(title), "Task %s: effort J against motion time t_f", task->name);
    fig_title(a.f, W, title);
    swing_svg_panel_begin(a.f, &p, 1, PX, PY, PW, PH, xlo, xhi, 0, 0.8 * lo, 1.25 * hi, 1,
                          "motion time t_f [s]",
                          "effort J = 1/2 \xe2\x88\xab |tau|\xc2\xb2 dt [N\xc2\xb2 m\xc2\xb2 s]",
                          0);
    swing_svg_line(a.f, &p, tf, 1, J, 1, NB, C_REF, 2.0, 0);
    swing_svg_marker(a.f, swing_svg_x(&p, res->baseline_tf_s), swing_svg_y(&p, res->baseline_J), 3,
                     C_REF);
    swing_svg_marker(a.f, swing_svg_x(&p, res->tf_s), swing_svg_y(&p, res->J), 2, C_LIM);
    swing_svg_vline(a.f, &p, res->tf_s, C_LIM, "2,3", 0);
    snprintf(lab[0], sizeof(lab[0]), "cubic polynomial J(t_f) (unconstrained)");
    snprintf(lab[1], sizeof(lab[1]), "best cubic: J = %.4g at t_f = %.3g s", res->baseline_J,
             res->baseline_tf_s);
    snprintf(lab[2], sizeof(lab[2]), "optimised spline (n = %d): J* = %.4g at t_f = %.3g s",
             res->n_ctrl, res->J, res->tf_s);
    leg[0] = (swing_svg_legend_item){C_REF, 0, 0, lab[0]};
    leg[1] = (swing_svg_legend_item){C_REF, 0, 3, lab[1]};
    leg[2] = (swing_svg_legend_item){C_LIM, 0, 2, lab[2]};
    swing_svg_legend(a.f, PX + PW - 6, PY + 6, leg, 3);
    snprintf(title, sizeof(title), "saving against the best cubic: %.1f %%",
             100.0 * (1.0 - res->J / res->baseline_J));
    swing_svg_text(a.f, PX + PW / 2, H - 18, "middle", 12, 0, 0, title);
    swing_svg_end(a.f);
    return swing_afile_commit(&a, 0, msg, msg_cap);
}

/* Blend from a light to a dark blue: frame k of n. */
static void frame_color(char *buf, size_t cap, int k, int n)
{
    double s = n > 1 ? (double)k / (n - 1) : 1.0;
    int r = (int)(190 - 160 * s), g = (int)(205 - 140 * s), b = (int)(230 - 70 * s);
    snprintf(buf, cap, "#%02x%02x%02x", r, g, b);
}

#define FLIGHT_PTS 120

/* The payload's free flight from the tip at point q (the release) down to the target's line:
 * x(t) = x0 + vx t, y(t) = y0 + vy t - g t^2 / 2, sampled at k points. Returns k (0 if none). */
static int flight_points(const swing_task *task, const swing_report_traj_pt *q, double *fx,
                         double *fy, int k)
{
    const double l1 = task->model.l_m[0], l2 = task->model.l_m[1], g = task->model.g_m_s2;
    const double a = q->q_rad[0], b = a + q->q_rad[1], wa = q->qd_rad_s[0];
    const double wb = wa + q->qd_rad_s[1];
    const double x0 = l1 * cos(a) + l2 * cos(b), y0 = l1 * sin(a) + l2 * sin(b);
    const double vx = -l1 * sin(a) * wa - l2 * sin(b) * wb;
    const double vy = l1 * cos(a) * wa + l2 * cos(b) * wb;
    const double D = vy * vy + 2.0 * g * (y0 - task->target_xy_m[1]);
    double T;
    int m;
    if (!(g > 0.0) || k < 2)
        return 0;
    T = (vy + (D > 0.0 ? sqrt(D) : 0.0)) / g;
    for (m = 0; m < k; m++) {
        const double t = T * m / (k - 1);
        fx[m] = x0 + vx * t;
        fy[m] = y0 + vy * t - 0.5 * g * t * t;
    }
    return k;
}

int swing_report_svg_arm(const char *path, const swing_task *task,
                         const swing_report_traj_pt *pts, int n, char *msg, size_t msg_cap)
{
    enum { FRAMES = 13 };
    const double W = 640, H = 640, PX = 70, PY = 50;
    double l1 = task ? task->model.l_m[0] : 0, l2 = task ? task->model.l_m[1] : 0;
    double reach, side, cx, cy, plot;
    double ex[SWING_SVG_MAX_POLY], ey[SWING_SVG_MAX_POLY];
    double fx[FLIGHT_PTS], fy[FLIGHT_PTS];
    int fl_n = 0;
    char col[16], col1[16], title[160];
    swing_svg_legend_item leg[3];
    swing_svg_panel p;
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
            swing_svg_range_add(&xl, &xh, x1);
            swing_svg_range_add(&yl, &yh, y1);
            swing_svg_range_add(&xl, &xh, x1 + l2 * cos(t12));
            swing_svg_range_add(&yl, &yh, y1 + l2 * sin(t12));
        }
        if (task->target_set) {
            /* the flight from the release (last point) to the target's line */
            fl_n = flight_points(task, &pts[n - 1], fx, fy, FLIGHT_PTS);
            for (m = 0; m < fl_n; m++) {
                swing_svg_range_add(&xl, &xh, fx[m]);
                swing_svg_range_add(&yl, &yh, fy[m]);
            }
            swing_svg_range_add(&xl, &xh, task->target_xy_m[0]);
            swing_svg_range_add(&yl, &yh, task->target_xy_m[1]);
        }
        reach = l1 + l2;
        side = (xh - xl > yh - yl ? xh - xl : yh - yl) + 0.2 * reach;
        cx = 0.5 * (xl + xh);
        cy = 0.5 * (yl + yh);
    }
    swing_svg_begin(a.f, W, H);
    snprintf(title, sizeof(title), "Task %s: stop-motion of the arm, %d frames over %.3g s",
             task->name, FRAMES, pts[n - 1].t_s);
    fig_title(a.f, W, title);
    plot = W - PX - 30;
    swing_svg_panel_begin(a.f, &p, 1, PX, PY, plot, plot, cx - side / 2, cx + side / 2, 3,
                          cy - side / 2, cy + side / 2, 0, "x [m]", "y [m]", 0);
    /* end-effector path */
    ne = n < SWING_SVG_MAX_POLY ? n : SWING_SVG_MAX_POLY;
    for (m = 0; m < ne; m++) {
        const swing_report_traj_pt *q = &pts[(size_t)m * (size_t)(n - 1) / (size_t)(ne - 1)];
        double t1 = q->q_rad[0], t12 = t1 + q->q_rad[1];
        ex[m] = l1 * cos(t1) + l2 * cos(t12);
        ey[m] = l1 * sin(t1) + l2 * sin(t12);
    }
    swing_svg_line(a.f, &p, ex, 1, ey, 1, ne, C_J2, 1.2, "4,3");
    if (task->target_set && fl_n > 1) {
        double gx[2], gy[2];
        gx[0] = cx - side / 2;
        gx[1] = cx + side / 2;
        gy[0] = gy[1] = task->target_xy_m[1];
        swing_svg_line(a.f, &p, gx, 1, gy, 1, 2, "#999", 1.0, 0);   /* the floor */
        swing_svg_line(a.f, &p, fx, 1, fy, 1, fl_n, C_J1, 1.6, "2,3"); /* the flight */
        swing_svg_marker(a.f, swing_svg_x(&p, task->target_xy_m[0]),
                         swing_svg_y(&p, task->target_xy_m[1]), 2, "#c00");
        swing_svg_text(a.f, swing_svg_x(&p, task->target_xy_m[0]),
                       swing_svg_y(&p, task->target_xy_m[1]) + 16, "middle", 10, 0, 0, "target");
    }
    for (m = 0; m < FRAMES; m++) {
        const swing_report_traj_pt *q = &pts[(size_t)m * (size_t)(n - 1) / (FRAMES - 1)];
        double t1 = q->q_rad[0], t12 = t1 + q->q_rad[1];
        double x1 = l1 * cos(t1), y1 = l1 * sin(t1);
        double x2 = x1 + l2 * cos(t12), y2 = y1 + l2 * sin(t12);
        double w = (m == 0 || m == FRAMES - 1) ? 3.2 : 2.2;
        frame_color(col, sizeof(col), m, FRAMES);
        fprintf(a.f, "<polyline clip-path=\"url(#clip1)\" fill=\"none\" stroke=\"%s\" "
                     "stroke-width=\"%.1f\" stroke-linecap=\"round\" stroke-linejoin=\"round\" "
                     "points=\"%.1f,%.1f %.1f,%.1f %.1f,%.1f\"/>\n", col, w,
                swing_svg_x(&p, 0), swing_svg_y(&p, 0), swing_svg_x(&p, x1), swing_svg_y(&p, y1),
                swing_svg_x(&p, x2), swing_svg_y(&p, y2));
        fprintf(a.f, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3\" fill=\"white\" stroke=\"%s\" "
                     "stroke-width=\"1.5\"/>\n", swing_svg_x(&p, x1), swing_svg_y(&p, y1), col);
        fprintf(a.f, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3.5\" fill=\"%s\"/>\n",
                swing_svg_x(&p, x2), swing_svg_y(&p, y2), col);
        {
            /* the frame's time beside its tip, pushed outwards from the base */
            double d = sqrt(x2 * x2 + y2 * y2);
            double ux = d > 1e-9 ? x2 / d : 1.0, uy = d > 1e-9 ? y2 / d : 0.0;
            char tl[24];
            snprintf(tl, sizeof(tl), "%.2f s", q->t_s);
            swing_svg_text(a.f, swing_svg_x(&p, x2) + 17 * ux, swing_svg_y(&p, y2) - 17 * uy + 4,
                           "middle", 9, 0, 0, tl);
        }
    }
    /* base: a fixed pivot */
    fprintf(a.f, "<path d=\"M %.1f %.1f l -9 14 l 18 0 z\" fill=\"#777\"/>\n"
                 "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"4.5\" fill=\"#222\"/>\n",
            swing_svg_x(&p, 0), swing_svg_y(&p, 0), swing_svg_x(&p, 0), swing_svg_y(&p, 0));
    /* gravity arrow */
    fprintf(a.f, "<g stroke=\"#444\" stroke-width=\"1.5\" fill=\"#444\">"
                 "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\"/>"
                 "<path d=\"M %.1f %.1f l -5 -9 l 10 0 z\"/></g>\n",
            PX + plot - 26, PY + plot - 70, PX + plot - 26, PY + plot - 30, PX + plot - 26,
            PY + plot - 22);
    swing_svg_text(a.f, PX + plot - 34, PY + plot - 48, "end", 11, 0, 0, "g");
    frame_color(col, sizeof(col), 0, FRAMES);
    frame_color(col1, sizeof(col1), FRAMES - 1, FRAMES);
    leg[0] = (swing_svg_legend_item){col, 0, 0, "t = 0"};
    leg[1] = (swing_svg_legend_item){col1, 0, 0, "t = t_f"};
    leg[2] = (swing_svg_legend_item){C_J2, "4,3", 0, "end-effector path"};
    swing_svg_legend(a.f, PX + plot - 6, PY + 6, leg, 3);
    swing_svg_end(a.f);
    return swing_afile_commit(&a, 0, msg, msg_cap);
}

int swing_report_svg_sil(const char *path, const swing_task *task, const swing_report_sil_pt *pts,
                         int n, double tf_s, char *msg, size_t msg_cap)
{
    enum { MAXE = 4 * SWING_SVG_MAX_POLY };
    const double W = 760, PX = 80, PW = 640, PH = 170, GAP = 80, TOP = 62;
    const double *t = &pts[0].t_s;
    static double emrad[2][MAXE], te[MAXE];
    swing_svg_legend_item leg[4];
    swing_svg_panel p;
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
    swing_svg_begin(a.f, W, TOP + 3 * PH + 2 * GAP + 55);
    snprintf(title, sizeof(title), "Task %s: closed loop (runtime controller + RK4 plant, %d Hz)",
             task->name, task->tick_hz);
    fig_title(a.f, W, title);

    lo = 1e300;
    hi = -1e300;
    for (j = 0; j < 2; j++) {
        swing_svg_range_of(&lo, &hi, &pts[0].qdes_rad[j], SIL_STRIDE, n);
        swing_svg_range_of(&lo, &hi, &pts[0].q_rad[j], SIL_STRIDE, n);
    }
    swing_svg_panel_begin(a.f, &p, 1, PX, TOP, PW, PH, 0, pts[n - 1].t_s, 1, lo, hi, 0,
                          "time t [s]", "angle [rad]",
                          "Desired (dashed) and actual (solid) joint angles");
    swing_svg_vline(a.f, &p, tf_s, "#666", "2,3", "t_f");
    if (fault_k >= 0)
        swing_svg_vline(a.f, &p, pts[fault_k].t_s, C_LIM, "2,2", fault_lab);
    for (j = 0; j < 2; j++) {
        swing_svg_line(a.f, &p, t, SIL_STRIDE, &pts[0].q_rad[j], SIL_STRIDE, n, j ? C_J2 : C_J1,
                       2.0, 0);
        swing_svg_line(a.f, &p, t, SIL_STRIDE, &pts[0].qdes_rad[j], SIL_STRIDE, n, "#111", 1.2,
                       DASH_DES);
    }
    leg[0] = (swing_svg_legend_item){C_J1, 0, 0, "joint 1 actual"};
    leg[1] = (swing_svg_legend_item){C_J2, 0, 0, "joint 2 actual"};
    leg[2] = (swing_svg_legend_item){"#111", DASH_DES, 0, "desired"};
    swing_svg_legend(a.f, PX + PW - 6, TOP + 6, leg, 3);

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
            swing_svg_range_add(&lo, &hi, emrad[j][ne]);
        }
    }
    swing_svg_panel_begin(a.f, &p, 2, PX, TOP + PH + GAP, PW, PH, 0, pts[n - 1].t_s, 1, lo, hi, 0,
                          "time t [s]", "error q_d - q [mrad]", "Tracking error");
    swing_svg_vline(a.f, &p, tf_s, "#666", "2,3", "t_f");
    if (fault_k >= 0)
        swing_svg_vline(a.f, &p, pts[fault_k].t_s, C_LIM, "2,2", fault_lab);
    for (j = 0; j < 2; j++)
        swing_svg_line(a.f, &p, te, 1, emrad[j], 1, ne, j ? C_J2 : C_J1, 1.6, 0);
    leg[0] = (swing_svg_legend_item){C_J1, 0, 0, "joint 1"};
    leg[1] = (swing_svg_legend_item){C_J2, 0, 0, "joint 2"};
    swing_svg_legend(a.f, PX + PW - 6, TOP + PH + GAP + 6, leg, 2);

    lo = 1e300;
    hi = -1e300;
    for (j = 0; j < 2; j++) {
        swing_svg_range_of(&lo, &hi, &pts[0].tau_Nm[j], SIL_STRIDE, n);
        swing_svg_range_add(&lo, &hi, task->tau_sat_Nm[j]);
        swing_svg_range_add(&lo, &hi, -task->tau_sat_Nm[j]);
    }
    swing_svg_panel_begin(a.f, &p, 3, PX, TOP + 2 * (PH + GAP), PW, PH, 0, pts[n - 1].t_s, 1, lo,
                          hi, 0, "time t [s]", "torque [N m]",
                          "Commanded torque (clipped to the actuator limit)");
    swing_svg_vline(a.f, &p, tf_s, "#666", "2,3", "t_f");
    if (fault_k >= 0)
        swing_svg_vline(a.f, &p, pts[fault_k].t_s, C_LIM, "2,2", fault_lab);
    for (j = 0; j < 2; j++) {
        swing_svg_hline(a.f, &p, task->tau_sat_Nm[j], C_LIM, DASH_LIM);
        swing_svg_hline(a.f, &p, -task->tau_sat_Nm[j], C_LIM, DASH_LIM);
    }
    for (j = 0; j < 2; j++)
        swing_svg_line(a.f, &p, t, SIL_STRIDE, &pts[0].tau_Nm[j], SIL_STRIDE, n, j ? C_J2 : C_J1,
                       1.8, 0);
    leg[2] = (swing_svg_legend_item){C_LIM, DASH_LIM, 0, "actuator limit"};
    swing_svg_legend(a.f, PX + PW - 6, TOP + 2 * (PH + GAP) + 6, leg, 3);
    swing_svg_end(a.f);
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
    swing_svg_legend_item leg[4];
    swing_svg_panel p;
    swing_afile a;
    int st, i, m = 0;

    if (!task || !rows || n < 1)
        return SWING_STATUS_EINVAL;
    for (i = 0; i < n && m < MAXR; i++) {
        x[m] = rows[i].n_ctrl;
        y[m] = rows[i].J;
        ts[m] = rows[i].time_s;
        swing_svg_range_add(&lo, &hi, rows[i].J);
        m++;
    }
    if (isfinite(baseline_J))
        swing_svg_range_add(&lo, &hi, baseline_J);
    st = swing_afile_open(&a, path, msg, msg_cap);
    if (st)
        return st;
    swing_svg_begin(a.f, W, TOP + 2 * PH + GAP + 55);
    snprintf(title, sizeof(title), "Task %s: optimal effort and solve time against n_ctrl",
             task->name);
    fig_title(a.f, W, title);
    xlo = x[0] - 0.5;
    xhi = x[m - 1] + 0.5;
    /* J* spans decades between few and many points: log axis */
    swing_svg_panel_begin(a.f, &p, 1, PX, TOP, PW, PH, xlo, xhi, 1, 0.9 * lo, 1.1 * hi, 1,
                          "control points per joint n_ctrl", "J* [N\xc2\xb2 m\xc2\xb2 s]",
                          "Optimal effort J* (log scale)");
    if (isfinite(baseline_J))
        swing_svg_hline(a.f, &p, baseline_J, C_REF, DASH_LIM);
    swing_svg_line(a.f, &p, x, 1, y, 1, m, C_J1, 1.5, 0);
    for (i = 0; i < m; i++)
        swing_svg_marker(a.f, swing_svg_x(&p, x[i]), swing_svg_y(&p, y[i]),
                         !rows[i].ok ? 2 : (rows[i].tf_at_bound ? 3 : 1),
                         !rows[i].ok ? C_LIM : C_J1);
    leg[0] = (swing_svg_legend_item){C_J1, 0, 1, "J*, t_f interior"};
    leg[1] = (swing_svg_legend_item){C_J1, 0, 3, "J*, t_f at a bound"};
    leg[2] = (swing_svg_legend_item){C_LIM, 0, 2, "not converged / limits not met"};
    snprintf(lab, sizeof(lab), "best cubic polynomial J = %.4g", baseline_J);
    leg[3] = (swing_svg_legend_item){C_REF, DASH_LIM, 0, lab};
    swing_svg_legend(a.f, PX + PW - 6, TOP + 6, leg, isfinite(baseline_J) ? 4 : 3);

    lo = 0;
    hi = -1e300;
    for (i = 0; i < m; i++)
        swing_svg_range_add(&lo, &hi, ts[i]);
    swing_svg_panel_begin(a.f, &p, 2, PX, TOP + PH + GAP, PW, PH, xlo, xhi, 1, lo, hi, 0,
                          "control points per joint n_ctrl", "solve time [s]",
                          "Solve time (whole multi-start)");
    swing_svg_line(a.f, &p, x, 1, ts, 1, m, C_J2, 1.5, 0);
    for (i = 0; i < m; i++)
        swing_svg_marker(a.f, swing_svg_x(&p, x[i]), swing_svg_y(&p, ts[i]), 1, C_J2);
    swing_svg_end(a.f);
    return swing_afile_commit(&a, 0, msg, msg_cap);
}
