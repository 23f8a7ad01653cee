/* swing_report_svg.h - the SVG figures of a run and of a sweep, drawn with swing_svg.h, written
 * atomically through swing_afile. */
#ifndef SWING_REPORT_SVG_H
#define SWING_REPORT_SVG_H

#include <stddef.h>
#include "swing_opt.h"
#include "swing_report.h"
#include "swing_task.h"

/* SVG figures. traj: joint angles, velocities (with +-qd_max) and torques (with +-tau_max)
 * against time. baseline: the cubic polynomial's J(t_f) (report Fig. 3.3) with its minimum and
 * the optimised (t_f, J*) marked. arm: stop-motion of the arm in the x-y plane (report Fig. B.2
 * style), x1 = l1 cos th1, y1 = l1 sin th1, x2 = x1 + l2 cos(th1 + th2), y2 = y1 + l2 sin(...).
 * sil: desired vs actual angles, tracking error, commanded torque with limits. sweep: J* and
 * solve time against n_ctrl. Each returns OK, or EIO (msg says which file and
 * why; the file is left as it was), or EINVAL for bad arguments. */
int swing_report_svg_traj(const char *path, const swing_task *task,
                          const swing_report_traj_pt *pts, int n, char *msg, size_t msg_cap);
/* The same with the planned stop appended (pts past tf_s): a marker line at t_f (tf_s <= 0:
 * none, as swing_report_svg_traj). */
int swing_report_svg_traj_stop(const char *path, const swing_task *task,
                               const swing_report_traj_pt *pts, int n, double tf_s, char *msg,
                               size_t msg_cap);
int swing_report_svg_baseline(const char *path, const swing_task *task,
                              const swing_opt_result *res, char *msg, size_t msg_cap);
int swing_report_svg_arm(const char *path, const swing_task *task,
                         const swing_report_traj_pt *pts, int n, char *msg, size_t msg_cap);
int swing_report_svg_sil(const char *path, const swing_task *task, const swing_report_sil_pt *pts,
                         int n, double tf_s, char *msg, size_t msg_cap);
int swing_report_svg_sweep(const char *path, const swing_task *task,
                           const swing_report_sweep_row *rows, int n, double baseline_J,
                           char *msg, size_t msg_cap);


#endif
