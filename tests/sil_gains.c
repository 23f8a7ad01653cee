/* sil_gains.c - the gain study behind the default LQR weights (docs/sil.md): closed-loop
 * figures for critically damped gains Kp = w^2, Kd = 2 w at several bandwidths w, tick rates,
 * model mismatch, sensor noise, encoder quantisation and delay. Prints a table, asserts nothing
 * (the regression tests are tests/rt_sil.c); run by "make sil-gains". */
#include "sil_harness.h"

#define N_W 6
#define N_HZ 3

static sil_case cases[2][N_HZ];

/* LQR weights that give Kp = w^2, Kd = 2 w (zeta = 1) on the double integrator of eq. 1.7:
 * K = [sqrt(q_p), sqrt(q_v + 2 sqrt(q_p))] with R = 1, so q_p = w^4, q_v = 2 w^2. */
static void gains_for(double w, double K[2][4])
{
    const double q[4] = {w * w * w * w, w * w * w * w, 2 * w * w, 2 * w * w}, r[2] = {1, 1};
    swing_lqr_error_gain(q, r, K);
}

static void scn_init(sil_scn *s, const char *name, double K[2][4])
{
    memset(s, 0, sizeof(*s));
    s->name = name;
    s->own_K = 1;
    memcpy(s->K, K, sizeof(s->K));
    s->seed = 1;
}

static void mismatch(sil_scn *s, double sgn)
{
    s->m_scale[0] = s->m_scale[1] = 1.0 + 0.2 * sgn;
    s->I_scale[0] = s->I_scale[1] = 1.0 + 0.2 * sgn;
    s->r_scale[0] = s->r_scale[1] = 1.0 + 0.1 * sgn;
    s->b_Nms = 0.05;
    s->tau_c_Nm = 0.05;
}

static double eq_max(const sil_out *o)
{
    return fmax(fabs(o->err[0]), fabs(o->err[1]));
}

int main(void)
{
    static const char *paths[2] = {"tasks/shoulder.task", "tasks/throw.task"};
    static const int hz[N_HZ] = {200, 1000, 10000};
    static const double ws[N_W] = {5, 10, 20, 30, 40, 80};
    int t, h, i;
    for (t = 0; t < 2; t++)
        for (h = 0; h < N_HZ; h++)
            if (sil_case_solve(&cases[t][h], paths[t], hz[h], 0) != 0)
                return 1;
    printf("\nGain study (Kp = w^2, Kd = 2w, both joints; 'x' = watchdog tripped)\n");
    printf("nominal: |e|4 at t_f and effort vs J per tick rate; 1 kHz: mismatch +-20 %% "
           "(max |e_q| [rad], saturated ticks), noise 1e-3 rad / 1e-2 rad/s (effort), encoder "
           "4096 + 20 Hz velocity filter (max |e_q|, effort), 1-tick delay (|e|4)\n");
    for (t = 0; t < 2; t++) {
        printf("\n%-8s %5s | %-19s | %-19s | %-19s | %-13s %-13s | %-8s | %-17s | %-8s\n",
               cases[t][0].task.name, "w", "200 Hz", "1 kHz", "10 kHz", "mismatch+", "mismatch-",
               "noise", "encoder", "delay");
        for (i = 0; i < N_W; i++) {
            double K[2][4];
            sil_scn s;
            sil_out o;
            gains_for(ws[i], K);
            printf("%-8s %5.0f |", "", ws[i]);
            for (h = 0; h < N_HZ; h++) {
                scn_init(&s, "nominal", K);
                sil_run(&cases[t][h], &s, &o);
                printf(" %8.2e %+7.3f%%%s |", o.err_norm, 100 * o.effort_rel,
                       o.faults ? "x" : " ");
            }
            scn_init(&s, "mismatch+", K);
            mismatch(&s, 1.0);
            sil_run(&cases[t][1], &s, &o);
            printf(" %7.4f %4u%s", eq_max(&o), (unsigned)o.sat_ticks, o.faults ? "x" : " ");
            scn_init(&s, "mismatch-", K);
            mismatch(&s, -1.0);
            sil_run(&cases[t][1], &s, &o);
            printf(" %7.4f %4u%s|", eq_max(&o), (unsigned)o.sat_ticks, o.faults ? "x" : " ");
            scn_init(&s, "noise", K);
            s.noise_q_rad = 1e-3;
            s.noise_qd_rad_s = 1e-2;
            sil_run(&cases[t][1], &s, &o);
            printf(" %+6.1f%%%s|", 100 * o.effort_rel, o.faults ? "x" : " ");
            scn_init(&s, "encoder", K);
            s.enc_counts = 4096;
            s.vel_diff = 1;
            s.vel_fc_hz = 20;
            sil_run(&cases[t][1], &s, &o);
            printf(" %7.4f %+7.1f%%%s|", eq_max(&o), 100 * o.effort_rel, o.faults ? "x" : " ");
            scn_init(&s, "delay", K);
            s.delay_ticks = 1;
            sil_run(&cases[t][1], &s, &o);
            printf(" %8.2e%s\n", o.err_norm, o.faults ? "x" : " ");
        }
    }
    return 0;
}
