/* rt_sil_throw.c - the target throw end to end (issue 12): the real generated header of
 * tasks/throw_target.task (made by mk/sil.mk) in this build's scalar type, on the RK4 plant that
 * drops the released payload at t_f. The payload, flown ballistically from the plant's tip state
 * at the release tick (swing_throw_check), lands within 1 mm of the target at 1 kHz; up to t_f no
 * fault, no torque beyond tau_sat. (After t_f the runtime's own part decides: judged once the
 * header carries the planned stop.) */
#include "sil_harness.h"
#include "swing_stop.h"
#include "swing_test.h"
#include "../generated/swing_gen_throw_target.h"

static int case_from_header(sil_case *c, const char *path, const swing_params *p)
{
    swing_task_error err;
    uint32_t n = p->n_ctrl, i;
    int j, k;
    memset(c, 0, sizeof(*c));
    if (swing_task_load(path, &c->task, &err) != SWING_STATUS_OK) {
        printf("%s:%d: %s\n", err.file, err.line, err.msg);
        return -1;
    }
    c->task.tick_hz = (int)p->tick_hz;
    c->res.n_ctrl = (int)n;
    for (j = 0; j < 2; j++)
        for (i = 0; i < n; i++)
            c->res.P[j][i] = SWING_R_TO_DOUBLE(p->traj[(uint32_t)j * n + i]);
    c->res.tf_s = (double)p->ticks_per_seg * (double)(n - 3u) / (double)p->tick_hz;
    c->res.ticks_per_seg = p->ticks_per_seg;
    for (j = 0; j < 2; j++)
        for (k = 0; k < 4; k++)
            c->K[j][k] = SWING_R_TO_DOUBLE(p->K[j][k]);
    c->res.J = sil_spline_effort(&c->task.model, c->res.n_ctrl, c->res.P[0], c->res.P[1],
                                 c->res.tf_s);
    c->n_ticks = p->ticks_per_seg * (n - 3u);
    c->dt_s = 1.0 / (double)p->tick_hz;
    return 0;
}

static void target_throw_should_land_within_1_mm_in_closed_loop(void)
{
    static sil_case c;
    swing_model arm;
    int d;
    CHECK_INT(case_from_header(&c, "tasks/throw_target.task", &swing_gen_throw_target), 0);
    swing_task_model_after(&c.task, &arm);
    for (d = 0; d < 2; d++) {
        sil_scn s;
        sil_out o;
        double xl, err, ideal[4], xi;
        memset(&s, 0, sizeof(s));
        s.name = d ? "1-tick delay" : "nominal";
        s.params = &swing_gen_throw_target;
        s.delay_ticks = d;
        sil_run(&c, &s, &o);
        xl = swing_throw_check(&arm, o.x_rel, c.task.target_xy_m[1], 1e-6, 0, 0);
        err = fabs(xl - c.task.target_xy_m[0]);
        {   /* the header's own release (its points in this storage) for comparison */
            double z[6];
            swing_stop_release_state(&c.res, z);
            memcpy(ideal, z, sizeof(ideal));
            xi = swing_throw_check(&arm, ideal, c.task.target_xy_m[1], 1e-6, 0, 0);
        }
        printf("  %-14s %-6s release plant (%.5f %.5f %.4f %.4f), lands at %.5f m: error %.3g mm "
               "(header's spline: %.3g mm); tau peak %.3f %.3f of %.3g; faults %u\n", s.name,
               SWING_SCALAR_NAME, o.x_rel[0], o.x_rel[1], o.x_rel[2], o.x_rel[3], xl, 1e3 * err,
               1e3 * fabs(xi - c.task.target_xy_m[0]), o.tau_peak[0], o.tau_peak[1],
               c.task.tau_sat_Nm[0], (unsigned)o.faults);
        CHECK_INT(o.init_status, SWING_STATUS_OK);
        CHECK_INT(o.n_nonfinite, 0);
        CHECK_INT(o.n_over_limit, 0);
        CHECK_INT(o.faults, 0);
        if (d == 0)
            CHECK(err <= 1e-3);
    }
}

int main(void)
{
    printf("SIL on the generated target-throw header, %s runtime\n", SWING_SCALAR_NAME);
    RUN(target_throw_should_land_within_1_mm_in_closed_loop);
    return TEST_SUMMARY();
}
