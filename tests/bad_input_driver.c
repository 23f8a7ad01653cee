/* bad_input_driver.c - a stand-in for the CLI's input side, used by tests/test_bad_input.sh only
 * while build/swingopt does not exist: same arguments, messages and exit statuses
 * (docs/taskfile.md, "Exit status"), no optimisation: a parsed task gets the cubic initial
 * guess written as its header.
 * Usage: bad_input_driver <task file> -o <header path> [--solver s] [-q] [--force] */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "swing_header.h"
#include "swing_spline.h"
#include "swing_status.h"
#include "swing_task.h"

static int usage(void)
{
    fprintf(stderr, "usage: bad_input_driver <task file> -o <header path> [--solver builtin|ipopt] "
                    "[-q] [--force]\n");
    return 1;
}

int main(int argc, char **argv)
{
    const char *task_path = NULL, *out = NULL;
    swing_task task;
    swing_task_error err;
    swing_header_input in;
    char msg[512];
    double bc[4], ticks;
    int i, j, rc;

    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "-o") && i + 1 < argc)
            out = argv[++i];
        else if (!strcmp(argv[i], "--solver") && i + 1 < argc)
            i++;
        else if (!strcmp(argv[i], "-q") || !strcmp(argv[i], "--force"))
            continue;
        else if (argv[i][0] != '-' && !task_path)
            task_path = argv[i];
        else
            return usage();
    }
    if (!task_path || !out)
        return usage();

    rc = swing_task_load(task_path, &task, &err);
    if (rc) {
        if (err.line > 0)
            fprintf(stderr, "%s:%d: ", err.file, err.line);
        else
            fprintf(stderr, "%s: ", err.file);
        if (err.key[0])
            fprintf(stderr, "%s: ", err.key);
        fprintf(stderr, "%s\n", err.msg);
        return rc == SWING_STATUS_EIO ? 3 : 2;
    }

    swing_header_input_from_task(&task, &in);
    ticks = floor(task.tf_guess_s * task.tick_hz / (task.n_ctrl - 3) + 0.5);
    in.ticks_per_seg = (uint32_t)(ticks < 1.0 ? 1.0 : ticks);
    in.tf_s = (double)in.ticks_per_seg * (task.n_ctrl - 3) / (double)in.tick_hz;
    for (j = 0; j < 2; j++) {
        bc[0] = task.q0[j];
        bc[1] = task.q0[2 + j];
        bc[2] = task.qf[j];
        bc[3] = task.qf[2 + j];
        swing_spline_fit_cubic(task.n_ctrl, in.tf_s, bc, in.ctrl[j]);
    }
    snprintf(in.tool_version, sizeof in.tool_version, "bad_input_driver");
    snprintf(in.summary, sizeof in.summary, "stand-in: cubic initial guess, not optimised");
    rc = swing_header_write(out, &in, msg, sizeof msg);
    if (rc) {
        fprintf(stderr, "%s\n", msg);
        return rc == SWING_STATUS_EIO ? 3 : 5;
    }
    return 0;
}
