/* rt_sil_throw.c - the throw and the target throw end to end (issue 12 item 4): the real
 * generated headers of tasks/throw.task and tasks/throw_target.task (made by mk/sil.mk with
 * swingopt, so they carry the planned stop after t_f, format v2 SWING_PARAMS_SEC_STOP) in this
 * build's scalar type, at their 1 kHz, on the RK4 plant that drops a released payload at t_f.
 * Asserted, nominal (and the target throw with a 1-tick delay): no fault, status DONE at the
 * end, |qd| < 0.01 rad/s on both joints 1 s after the stop ends, |tau| <= tau_sat on every
 * tick; the target's payload, flown ballistically from the plant's tip state at the release
 * tick (swing_throw_check), lands within 1 mm at 1 kHz nominal. The full matrix (200 Hz /
 * 10 kHz, the 34 mismatch draws, noise) is "make sil-throw" (tests/sil_throw.c). */
#include "sil_harness.h"
#include "swing_stop.h"
#include "swing_test.h"
#include "../generated/swing_gen_throw.h"
#include "../generated/swing_gen_throw_target.h"

#define REST_QD 0.01   /* rad/s, 1 s after the stop ends (issue 12) */

static void throw_header_should_stop_at_rest(const char *path, const swing_params *p)
{
    static sil_case c;
    swing_model arm;
    double stop_s;
    int d;
    CHECK_INT(sil_case_from_header(&c, path, p), 0);
    /* the header carries the planned stop (swingopt writes it for a final state not at rest) */
    CHECK(p->sections & SWING_PARAMS_SEC_STOP);
    CHECK(p->stop.n_ctrl >= SWING_PARAMS_MIN_CTRL);
    stop_s = (double)p->stop.ticks_per_seg * (double)(p->stop.n_ctrl - 3u) / (double)p->tick_hz;
    swing_task_model_after(&c.task, &arm);
    for (d = 0; d < (c.task.target_set ? 2 : 1); d++) {
        sil_scn s;
        sil_out o;
        double err = 0.0, qd_end;
        memset(&s, 0, sizeof(s));
        s.name = d ? "1-tick delay" : "nominal";
        s.params = p;
        s.delay_ticks = d;
        s.extra_s = stop_s + 1.0;   /* the stop, then 1 s of hold */
        sil_run(&c, &s, &o);
        qd_end = fmax(fabs(o.x_end[2]), fabs(o.x_end[3]));
        if (c.task.target_set)
            err = fabs(swing_throw_check(&arm, o.x_rel, c.task.target_xy_m[1], 1e-6, 0, 0)
                       - c.task.target_xy_m[0]);
        printf("  %-13s %-12s %-6s stop %.3f s: faults %u, last status %s, |qd| %.2e rad/s 1 s "
               "after the stop, tau peak %.3f %.3f of %.3g N m%s", c.task.name, s.name,
               SWING_SCALAR_NAME, stop_s, (unsigned)o.faults, swing_status_str(o.last_status),
               qd_end, o.tau_peak[0], o.tau_peak[1], c.task.tau_sat_Nm[0],
               c.task.target_set ? ", landing error " : "\n");
        if (c.task.target_set)
            printf("%.3g mm\n", 1e3 * err);
        CHECK_INT(o.init_status, SWING_STATUS_OK);
        CHECK_INT(o.n_nonfinite, 0);
        CHECK_INT(o.n_over_limit, 0);
        CHECK_INT(o.n_plant_fail, 0);
        CHECK_INT(o.faults, 0);
        CHECK_INT(o.first_error_status, 0);
        CHECK_INT(o.last_status, SWING_STATUS_DONE);
        if (d == 0) {
            CHECK(qd_end < REST_QD);
            if (c.task.target_set)
                CHECK(err <= 1e-3);
        }
    }
}

static void throw_should_stop_at_rest(void)
{
    throw_header_should_stop_at_rest("tasks/throw.task", &swing_gen_throw);
}

static void target_throw_should_land_within_1_mm_and_stop_at_rest(void)
{
    throw_header_should_stop_at_rest("tasks/throw_target.task", &swing_gen_throw_target);
}

int main(void)
{
    printf("SIL on the generated throw headers (planned stop after t_f), %s runtime\n",
           SWING_SCALAR_NAME);
    RUN(throw_should_stop_at_rest);
    RUN(target_throw_should_land_within_1_mm_and_stop_at_rest);
    return TEST_SUMMARY();
}
