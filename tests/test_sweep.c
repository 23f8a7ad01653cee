/* test_sweep.c - the parameter-study machinery (issue 13): the --sweep spec, the task re-read with
 * one key (or one of its numbers) replaced, line numbers kept for messages. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>
#include "swing_test.h"
#include "swing_status.h"
#include "swing_sweep.h"

static const char *TASK = "# t\nq0 = 0 0 0 0\nqf = pi/2  0  0 0   # up\nn_ctrl = 8\n"
                          "tau_max = 2 2\nb1 = 0.1\n";

static void spec_should_parse_and_refuse(void)
{
    swing_sweep_spec sp;
    char msg[256];
    CHECK(swing_sweep_parse("b1=0..0.4:5", &sp, msg, sizeof msg) == 0);
    CHECK(!strcmp(sp.key, "b1") && sp.index == 0 && sp.a == 0.0 && sp.b == 0.4 && sp.n == 5);
    CHECK(swing_sweep_value(&sp, 1) == 0.1 && swing_sweep_value(&sp, 4) == 0.4);
    CHECK(swing_sweep_parse("qf[1]=-1e-1..2.5:3", &sp, msg, sizeof msg) == 0);
    CHECK(sp.index == 1 && sp.a == -0.1 && sp.b == 2.5);
    CHECK(swing_sweep_parse("qf[5]=0..1:3", &sp, msg, sizeof msg) != 0);
    CHECK(swing_sweep_parse("smooth_ends=0..1:3", &sp, msg, sizeof msg) != 0);
    CHECK(strstr(msg, "takes a word") != 0);
    CHECK(swing_sweep_parse("b1=1..2:1", &sp, msg, sizeof msg) != 0);   /* N = 1 needs A = B */
    CHECK(swing_sweep_parse("b1=0..1", &sp, msg, sizeof msg) != 0);
    CHECK(swing_sweep_parse("b1=0..1:1001", &sp, msg, sizeof msg) != 0);
}

static void override_should_replace_one_key(void)
{
    swing_sweep_spec sp;
    swing_task t;
    swing_task_error e;
    char msg[256];
    CHECK(swing_sweep_parse("qf[1]=0..1:2", &sp, msg, sizeof msg) == 0);
    CHECK(swing_sweep_parse_task(TASK, strlen(TASK), "x.task", &sp, 1.25, &t, &e)
          == SWING_STATUS_OK);
    CHECK(t.qf[0] == 1.25 && t.qf[1] == 0.0 && t.n_ctrl == 8 && t.model.b_Nms[0] == 0.1);
    CHECK(swing_sweep_parse("tau_max=0..1:2", &sp, msg, sizeof msg) == 0);
    CHECK(swing_sweep_parse_task(TASK, strlen(TASK), "x.task", &sp, 3.0, &t, &e)
          == SWING_STATUS_OK);
    CHECK(t.tau_max_Nm[0] == 3.0 && t.tau_max_Nm[1] == 3.0);
    /* a key not in the file is added; an indexed one needs it */
    CHECK(swing_sweep_parse("b2=0..1:2", &sp, msg, sizeof msg) == 0);
    CHECK(swing_sweep_parse_task(TASK, strlen(TASK), "x.task", &sp, 0.3, &t, &e)
          == SWING_STATUS_OK);
    CHECK(t.model.b_Nms[1] == 0.3);
    CHECK(swing_sweep_parse("taud_max[2]=0..1:2", &sp, msg, sizeof msg) == 0);
    CHECK(swing_sweep_parse_task(TASK, strlen(TASK), "x.task", &sp, 3.0, &t, &e)
          == SWING_STATUS_EPARSE);
    /* a refused value names the file and the new line (after the file's own lines) */
    CHECK(swing_sweep_parse("n_ctrl=0..1:2", &sp, msg, sizeof msg) == 0);
    CHECK(swing_sweep_parse_task(TASK, strlen(TASK), "x.task", &sp, 4.0, &t, &e)
          == SWING_STATUS_EPARSE);
    CHECK(!strcmp(e.key, "n_ctrl") && e.line == 7 && !strcmp(e.file, "x.task"));
}

static void outputs_should_hold_every_row(void)
{
    swing_sweep_spec sp;
    swing_sweep_row rows[2];
    char msg[256], buf[4096], path[64];
    FILE *f;
    size_t n;
    memset(rows, 0, sizeof rows);
    rows[0].value = 0.5;
    rows[0].J = 1.25;
    rows[0].ok = 1;
    rows[1].value = 1.0;
    rows[1].J = (double)NAN; /* a failed value: null in JSON, nan in CSV */
    CHECK(swing_sweep_parse("qf[1]=0.5..1:2", &sp, msg, sizeof msg) == 0);
    snprintf(path, sizeof path, "/tmp/test_sweep_%d.json", (int)getpid());
    CHECK(swing_sweep_write_json(path, "t", "x", &sp, rows, 2, msg, sizeof msg) == 0);
    f = fopen(path, "rb");
    CHECK(f != 0);
    if (f) {
        n = fread(buf, 1, sizeof buf - 1, f);
        buf[n] = '\0';
        fclose(f);
        CHECK(strstr(buf, "\"key\": \"qf[1]\"") != 0 && strstr(buf, "\"J_N2m2s\": 1.25") != 0);
        CHECK(strstr(buf, "\"J_N2m2s\": null") != 0 && strstr(buf, "\"ok\": false") != 0);
    }
    remove(path);
    snprintf(path, sizeof path, "/tmp/test_sweep_%d.csv", (int)getpid());
    CHECK(swing_sweep_write_csv(path, &sp, rows, 2, msg, sizeof msg) == 0);
    f = fopen(path, "rb");
    CHECK(f != 0);
    if (f) {
        n = fread(buf, 1, sizeof buf - 1, f);
        buf[n] = '\0';
        fclose(f);
        CHECK(strncmp(buf, "qf[1],J_N2m2s,", 14) == 0 && strstr(buf, "\n1,nan,") != 0);
    }
    remove(path);
}

int main(void)
{
    RUN(outputs_should_hold_every_row);
    RUN(spec_should_parse_and_refuse);
    RUN(override_should_replace_one_key);
    return TEST_SUMMARY();
}
