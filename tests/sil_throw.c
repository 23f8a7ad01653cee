/* sil_throw.c - "make sil-throw": the throw and the target throw in closed loop (issue 12 item 4),
 * per scalar type: 200 Hz, 1 kHz, 10 kHz nominal; at 1 kHz the 34 mismatch draws of rt_sil.c
 * (masses and inertias +-20 %, CoM +-10 %, b = 0.05, Coulomb 0.05, seed 20240605), sensor noise
 * (1e-3 rad, 1e-2 rad/s) and a 1-tick measurement delay. Per scenario: faults latched, the first
 * error status, the plant's |qd| at the end of the run (t_f + the runtime's after-t_f part + 1 s),
 * peak torque against tau_sat, and for the target the landing error of the payload released
 * from the plant's tip state at t_f (ballistic integration, swing_throw_check). A measurement,
 * not a test: it asserts nothing (the runtime's planned stop is not on main yet: after t_f the
 * runtime runs its braking tail). */
#include "sil_harness.h"
#include "swing_stop.h"

static void scn(sil_scn *s, const char *name)
{
    memset(s, 0, sizeof(*s));
    s->name = name;
    s->seed = 1;
    s->extra_s = 2.0;
}

static double landing_err(const sil_case *c, const sil_out *o)
{
    swing_model arm;
    if (!c->task.target_set)
        return 0.0;
    swing_task_model_after(&c->task, &arm);
    return fabs(swing_throw_check(&arm, o->x_rel, c->task.target_xy_m[1], 1e-6, 0, 0)
                - c->task.target_xy_m[0]);
}

static void row(const sil_case *c, const char *what, int rate, const sil_out *o, double land)
{
    char lt[32];
    if (c->task.target_set)
        snprintf(lt, sizeof(lt), "%.3g mm", 1e3 * land);
    else
        snprintf(lt, sizeof(lt), "-");
    printf("| %s | %s | %s | %d | %u | %d | %.2e | %.3f, %.3f (sat %.3g) | %s |\n",
           c->task.name, SWING_SCALAR_NAME, what, rate, (unsigned)o->faults,
           (int)o->first_error_status, fmax(fabs(o->x_end[2]), fabs(o->x_end[3])), o->tau_peak[0],
           o->tau_peak[1], c->task.tau_sat_Nm[0], lt);
}

int main(void)
{
    static const char *paths[2] = {"tasks/throw.task", "tasks/throw_target.task"};
    static const int rates[3] = {200, 1000, 10000};
    static sil_case c;
    int t, r, d, j;
    printf("| task | scalar | scenario | Hz | faults | first error | max end qd [rad/s] | "
           "tau peak [N m] | landing |\n|---|---|---|---|---|---|---|---|---|\n");
    for (t = 0; t < 2; t++)
        for (r = 0; r < 3; r++) {
            sil_scn s;
            sil_out o;
            if (sil_case_solve(&c, paths[t], rates[r], 0) != 0)
                return 1;
            scn(&s, "nominal");
            sil_run(&c, &s, &o);
            row(&c, "nominal", rates[r], &o, landing_err(&c, &o));
            if (rates[r] != 1000)
                continue;
            {
                sil_rng rng;
                unsigned nf = 0;
                double worst_qd = 0, worst_tau = 0, worst_land = 0;
                rng.s = 20240605u;
                for (d = 0; d < 34; d++) {
                    scn(&s, "mismatch");
                    for (j = 0; j < 2; j++) {
                        if (d < 2) {
                            double sg = d == 0 ? 1.0 : -1.0;
                            s.m_scale[j] = s.I_scale[j] = 1.0 + 0.2 * sg;
                            s.r_scale[j] = 1.0 + 0.1 * sg;
                        } else {
                            s.m_scale[j] = 0.8 + 0.4 * sil_rng_uniform(&rng);
                            s.I_scale[j] = 0.8 + 0.4 * sil_rng_uniform(&rng);
                            s.r_scale[j] = 0.9 + 0.2 * sil_rng_uniform(&rng);
                        }
                    }
                    s.b_Nms = 0.05;
                    s.tau_c_Nm = 0.05;
                    sil_run(&c, &s, &o);
                    nf += o.faults != 0;
                    worst_qd = fmax(worst_qd, fmax(fabs(o.x_end[2]), fabs(o.x_end[3])));
                    worst_tau = fmax(worst_tau, fmax(o.tau_peak[0], o.tau_peak[1]));
                    worst_land = fmax(worst_land, landing_err(&c, &o));
                }
                printf("| %s | %s | 34 mismatch draws | 1000 | %u of 34 faulted | | worst "
                       "%.2e | worst %.3f (sat %.3g) | worst %.3g mm |\n", c.task.name,
                       SWING_SCALAR_NAME, nf, worst_qd, worst_tau, c.task.tau_sat_Nm[0],
                       1e3 * worst_land);
            }
            scn(&s, "noise");
            s.noise_q_rad = 1e-3;
            s.noise_qd_rad_s = 1e-2;
            sil_run(&c, &s, &o);
            row(&c, "noise 1e-3 rad, 1e-2 rad/s", 1000, &o, landing_err(&c, &o));
            scn(&s, "delay");
            s.delay_ticks = 1;
            sil_run(&c, &s, &o);
            row(&c, "1-tick delay", 1000, &o, landing_err(&c, &o));
        }
    return 0;
}
