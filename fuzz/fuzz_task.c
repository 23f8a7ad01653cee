/* fuzz_task.c - libFuzzer target for the task-file parser: any bytes in, a status out, no crash,
 * no leak, no undefined behaviour, and a successful parse always yields a task inside the
 * documented ranges. Build and run: make fuzz FUZZ_SECONDS=60 (mk/input.mk). */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "swing_params.h"
#include "swing_status.h"
#include "swing_task.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void check_task(const swing_task *t)
{
    int i;
    /* invariants the parser promises on success (docs/taskfile.md); abort() makes a finding */
    if (t->n_ctrl < SWING_PARAMS_MIN_CTRL || t->n_ctrl > SWING_PARAMS_MAX_CTRL)
        abort();
    for (i = 0; i < 4; i++)
        if (!isfinite(t->q0[i]) || !isfinite(t->qf[i]) || !(t->lqr_q[i] >= 0.0))
            abort();
    for (i = 0; i < 2; i++)
        if (!(t->model.m_kg[i] > 0.0) || !(t->model.l_m[i] > 0.0) || !(t->lqr_r[i] > 0.0) ||
            !(t->tau_sat_Nm[i] > 0.0) || !isfinite(t->tau_sat_Nm[i]))
            abort();
    if (!(t->tf_min_s > 0.0 && t->tf_min_s <= t->tf_guess_s && t->tf_guess_s <= t->tf_max_s))
        abort();
    if (t->tick_hz < 1 || t->tick_hz > 1000000 || t->starts < 1 || t->tau_points < 2)
        abort();
    if (t->tau_mode != SWING_TAU_NONE && !(t->tau_max_Nm[0] > 0.0 && t->tau_max_Nm[1] > 0.0))
        abort();
    if (t->vel_mode != SWING_VEL_NONE && !(t->qd_max_rad_s[0] > 0.0 && t->qd_max_rad_s[1] > 0.0))
        abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    swing_task task;
    swing_task_error err;
    /* an exact-size heap copy so ASan sees any read past the end: the parser must not need a
     * terminating NUL */
    char *text = malloc(size ? size : 1);
    int rc;
    if (!text)
        return 0;
    if (size)
        memcpy(text, data, size);
    rc = swing_task_parse(text, size, "fuzz.task", &task, &err);
    if (rc == SWING_STATUS_OK) {
        check_task(&task);
    } else {
        if (rc != SWING_STATUS_EPARSE || err.line < 0 || !memchr(err.msg, '\0', sizeof err.msg) ||
            !memchr(err.key, '\0', sizeof err.key) || err.msg[0] == '\0')
            abort();
    }
    free(text);
    return 0;
}
