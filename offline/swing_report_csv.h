/* swing_report_csv.h - CSV time series of a run (the optimised trajectory, the closed loop) and
 * of a sweep: units in the column names, reals "%.17g", written atomically through swing_afile. */
#ifndef SWING_REPORT_CSV_H
#define SWING_REPORT_CSV_H

#include <stddef.h>
#include "swing_report.h"

/* Each returns OK, or EIO (msg says which file and why; the file is left as it was), or EINVAL
 * for bad arguments. */
int swing_report_write_traj_csv(const char *path, const swing_report_traj_pt *pts, int n,
                                char *msg, size_t msg_cap);
int swing_report_write_sil_csv(const char *path, const swing_report_sil_pt *pts, int n,
                               char *msg, size_t msg_cap);
int swing_report_write_sweep_csv(const char *path, const swing_report_sweep_row *rows, int n,
                                 char *msg, size_t msg_cap);

#endif
