/* rt_sil_gen.c - the end-to-end path: the real generated headers of both shipped tasks
 * (build/swingopt tasks/X.task -o generated/swing_gen_X.h, made by mk/sil.mk before this file
 * compiles) included here under this build's scalar type, run by the runtime on the RK4 plant.
 * Nothing is re-solved: J is recomputed from the header's own control points. */
#include "sil_harness.h"
#include "swing_test.h"
#include "../generated/swing_gen_shoulder.h"
#include "../generated/swing_gen_throw.h"

/* Issue 2 targets at the header's tick rate (1 kHz for both shipped tasks); q16 is held to its
 * posture target (issue 5) since its stored points are rounded to 1.5e-5 rad. */
#define TGT_ERR 1e-2
#define TGT_EFF 0.01
#define TGT_Q16_POSTURE_RAD 5e-3

/* A case from the task file (boundary states, model, limits) and the header (points, t_f,
 * ticks, K) as the runtime reads them back. */
/* The generated header initialises the runtime (format, checksum, ranges), and the closed
 * loop on it reaches the task's final state with the header's effort. */
static void generated_header_should_drive_the_plant_to_the_final_state(void)
{
    static const char *paths[2] = {"tasks/shoulder.task", "tasks/throw.task"};
    const swing_params *ps[2] = {&swing_gen_shoulder, &swing_gen_throw};
    static sil_case c;
    int t;
    for (t = 0; t < 2; t++) {
        sil_scn s;
        sil_out o;
        int before = swing_test_failures;
        if (sil_case_from_header(&c, paths[t], ps[t]) != 0) {
            CHECK(0);
            continue;
        }
        memset(&s, 0, sizeof(s));
        s.name = "generated header";
        s.params = ps[t];
        s.track_bound_rad = 12.5 * c.dt_s; /* as rt_sil.c TRACK_NOMINAL */
        sil_run(&c, &s, &o);
        sil_print(&c, &s, &o);
        printf("  %-18s %-8s %-6s  header J (recomputed) %.6f, t_f %.4f s, %u ticks\n", "",
               c.task.name, SWING_SCALAR_NAME, c.res.J, c.res.tf_s, (unsigned)c.n_ticks);
        CHECK_INT(o.init_status, SWING_STATUS_OK);
        CHECK_INT(o.n_nonfinite, 0);
        CHECK_INT(o.n_over_limit, 0);
        CHECK_INT(o.n_over_track, 0);
        CHECK_INT(o.faults, 0);
        CHECK_INT(o.first_error_status, 0);
        if (SWING_R_FIXED) {
            CHECK(fabs(o.err[0]) < TGT_Q16_POSTURE_RAD && fabs(o.err[1]) < TGT_Q16_POSTURE_RAD);
        } else {
            CHECK(o.err_norm < TGT_ERR);
        }
        CHECK(fabs(o.effort_rel) < TGT_EFF);
        if (swing_test_failures != before)
            printf("  ^ FAILED: generated header of %s, %s build\n", c.task.name,
                   SWING_SCALAR_NAME);
    }
}

int main(void)
{
    printf("SIL on the generated headers, %s runtime\n", SWING_SCALAR_NAME);
    RUN(generated_header_should_drive_the_plant_to_the_final_state);
    return TEST_SUMMARY();
}
