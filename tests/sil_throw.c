/* sil_throw.c - "make sil-throw": the throw and the target throw in closed loop (issue 12 item 4),
 * per scalar type, each task solved at 200 Hz, 1 kHz and 10 kHz with its planned stop after t_f
 * (swing_stop_plan, written into the parameter set as swingopt writes it into the header). At
 * every rate: nominal, the 34 mismatch draws of rt_sil.c (masses and inertias +-20 %, CoM
 * +-10 %, b = 0.05, Coulomb 0.05, seed 20240605), sensor noise (1e-3 rad, 1e-2 rad/s) and a
 * 1-tick measurement delay. Per scenario: faults latched, the last status, ticks with |tau| >
 * tau_sat, the plant's max |qd| 1 s after the stop ends, peak torque against tau_sat, and for
 * the target the landing error of the payload released from the plant's tip state at t_f
 * (ballistic integration, swing_throw_check). Exit status 1 when a scenario faults, ends other
 * than DONE, or exceeds tau_sat, or a nominal run is not at rest (|qd| >= 0.01 rad/s): the
 * fast subset of these checks is tests/rt_sil_throw.c in make test. */
#include "sil_harness.h"
#include "swing_stop.h"

#define REST_QD 0.01

static int n_bad;

static void scn(sil_scn *s, const char *name, double extra_s)
{
    memset(s, 0, sizeof(*s));
    s->name = name;
    s->seed = 1;
    s->extra_s = extra_s;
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

static int bad(const sil_out *o)
{
    return o->init_status != SWING_STATUS_OK || o->faults != 0 || o->n_over_limit != 0
           || o->n_nonfinite != 0 || o->last_status != SWING_STATUS_DONE;
}

static void row(const sil_case *c, const char *what, int rate, const sil_out *o, double land,
                int nominal)
{
    char lt[32];
    const double qd = fmax(fabs(o->x_end[2]), fabs(o->x_end[3]));
    const int b = bad(o) || (nominal && !(qd < REST_QD));
    if (c->task.target_set)
        snprintf(lt, sizeof(lt), "%.3g mm", 1e3 * land);
    else
        snprintf(lt, sizeof(lt), "-");
    printf("| %s | %s | %s | %d | %u | %s | %u | %.2e | %.3f, %.3f of %.3g | %s |%s\n",
           c->task.name, SWING_SCALAR_NAME, what, rate, (unsigned)o->faults,
           o->init_status != SWING_STATUS_OK ? "init refused" : swing_status_str(o->last_status),
           (unsigned)o->n_over_limit, qd, o->tau_peak[0], o->tau_peak[1], c->task.tau_sat_Nm[0],
           lt, b ? " FAIL" : "");
    n_bad += b;
}

int main(void)
{
    static const char *paths[2] = {"tasks/throw.task", "tasks/throw_target.task"};
    static const int rates[3] = {200, 1000, 10000};
    static sil_case c;
    int t, r, d, j;
    printf("| task | scalar | scenario | Hz | faults | last status | ticks over tau_sat | max "
           "|qd| 1 s after the stop [rad/s] | tau peak [N m] | landing error |\n"
           "|---|---|---|---|---|---|---|---|---|---|\n");
    for (t = 0; t < 2; t++)
        for (r = 0; r < 3; r++) {
            sil_scn s;
            sil_out o;
            double extra;
            if (sil_case_solve(&c, paths[t], rates[r], 0) != 0)
                return 1;
            if (!c.have_stop) {
                printf("%s at %d Hz: no planned stop within the limits\n", paths[t], rates[r]);
                n_bad++;
                continue;
            }
            extra = c.stop_res.tf_s + 1.0;   /* the stop, then 1 s of hold */
            scn(&s, "nominal", extra);
            sil_run(&c, &s, &o);
            row(&c, "nominal", rates[r], &o, landing_err(&c, &o), 1);
            {
                sil_rng rng;
                unsigned nf = 0, nb = 0, nover = 0;
                double worst_qd = 0, worst_tau = 0, worst_land = 0;
                rng.s = 20240605u;
                for (d = 0; d < 34; d++) {
                    scn(&s, "mismatch", extra);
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
                    nb += (unsigned)bad(&o);
                    nover += (unsigned)o.n_over_limit;
                    worst_qd = fmax(worst_qd, fmax(fabs(o.x_end[2]), fabs(o.x_end[3])));
                    worst_tau = fmax(worst_tau, fmax(o.tau_peak[0], o.tau_peak[1]));
                    worst_land = fmax(worst_land, landing_err(&c, &o));
                }
                printf("| %s | %s | 34 mismatch draws | %d | %u of 34 faulted | %u of 34 not "
                       "DONE or faulted | %u | worst %.2e | worst %.3f of %.3g | ", c.task.name,
                       SWING_SCALAR_NAME, rates[r], nf, nb, nover, worst_qd, worst_tau,
                       c.task.tau_sat_Nm[0]);
                if (c.task.target_set)
                    printf("worst %.3g mm |%s\n", 1e3 * worst_land, nb ? " FAIL" : "");
                else
                    printf("- |%s\n", nb ? " FAIL" : "");
                n_bad += nb != 0;
            }
            scn(&s, "noise", extra);
            s.noise_q_rad = 1e-3;
            s.noise_qd_rad_s = 1e-2;
            sil_run(&c, &s, &o);
            row(&c, "noise 1e-3 rad, 1e-2 rad/s", rates[r], &o, landing_err(&c, &o), 0);
            scn(&s, "delay", extra);
            s.delay_ticks = 1;
            sil_run(&c, &s, &o);
            row(&c, "1-tick delay", rates[r], &o, landing_err(&c, &o), 0);
        }
    printf("sil-throw %s: %s (%d failing rows)\n", SWING_SCALAR_NAME, n_bad ? "FAILED" : "passed",
           n_bad);
    return n_bad ? 1 : 0;
}
