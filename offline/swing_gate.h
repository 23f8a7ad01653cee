/* swing_gate.h - one gate for every header (issue 10): before the solve, everything the runtime's
 * swing_ctrl_init will check that the task already decides, for every storage the header is
 * meant for, reported as a task-file error (file:line: key: ..., the runtime's limit in the
 * text); after the solve, swing_ctrl_init itself of the double, float and q16 builds on the
 * final parameter set (swing_rtgate.h). */
#ifndef SWING_GATE_H
#define SWING_GATE_H

#include "swing_header.h"
#include "swing_rtgate.h"
#include "swing_task.h"

/* Pre-solve gate. task: parsed (and with --n-ctrl applied); a default tf_max beyond the
 * runtime's 65535 ticks per segment is lowered to it here (an explicit one is an error).
 * storages: SWING_RTGATE_ALL or a mask of (1 << SWING_RTGATE_*). On success hin holds the
 * task's fields and the LQR gain K (trajectory fields: a provisional flat one) and *note says
 * what was adjusted ("" if nothing). Returns 0, or -1 with err filled (file, line of the key
 * to blame - for a relation between keys the later one, the other named in msg -, key, msg). */
int swing_gate_task(swing_task *task, unsigned storages, swing_header_input *hin,
                    swing_task_error *err, char *note, size_t note_cap);

/* Post-solve: swing_ctrl_init of every storage in the mask on hin (the header's exact values).
 * Returns -1 with the first refusal in *why and its storage in *storage_out, or 0. */
int swing_gate_params(const swing_header_input *hin, unsigned storages, int *storage_out,
                      swing_rtgate_why *why);

/* Parse "double", "float", "q16" or "all" into a mask; 0 if not one of them. */
unsigned swing_gate_storage_mask(const char *s);

/* "double, float, q16" (the storages of mask) into buf. */
const char *swing_gate_storage_list(unsigned mask, char *buf, size_t cap);

#endif
