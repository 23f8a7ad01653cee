/* swing_report_json.h - the JSON summary of a run and of a sweep (hand-written JSON: reals
 * "%.17g", non-finite as null), written atomically through swing_afile (temp file, fsync,
 * rename, as the header). */
#ifndef SWING_REPORT_JSON_H
#define SWING_REPORT_JSON_H

#include <stddef.h>
#include "swing_opt.h"
#include "swing_report.h"
#include "swing_task.h"

/* Each returns OK, or EIO (msg says which file and why; the file is left as it was), or EINVAL
 * for bad arguments. */
int swing_report_write_json(const char *path, const swing_report_run *run, char *msg,
                            size_t msg_cap);
int swing_report_write_sweep_json(const char *path, const char *tool_version,
                                  const swing_task *task, const swing_opt_opts *opts,
                                  const swing_report_sweep_row *rows, int n, char *msg,
                                  size_t msg_cap);

#endif
