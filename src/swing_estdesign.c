/* swing_estdesign.c - steady-state Kalman gains for the encoder estimator (swing_estdesign.h,
 * runtime/swing_est.c): the discrete Riccati recursion on the per-joint constant-acceleration
 * model in count units. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "swing_estdesign.h"
#include "swing_model.h"
#include "swing_status.h"

#define ED_PI 3.14159265358979323846
#define ED_MAX_ITER 200000

static void mat3_mul(double A[3][3], double B[3][3], double C[3][3])
{
    int i, j, k;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            double s = 0.0;
            for (k = 0; k < 3; k++)
                s += A[i][k] * B[k][j];
            C[i][j] = s;
        }
}

static void mat3_t(double A[3][3], double T[3][3])
{
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            T[i][j] = A[j][i];
}

/* Largest |eigenvalue| of a 3x3 matrix: roots of its characteristic polynomial
 * l^3 - c2 l^2 + c1 l - c0 (c2 trace, c1 sum of principal 2x2 minors, c0 determinant),
 * one real root by bisection and the other two from the quadratic that remains. */
static double mat3_spectral_radius(double A[3][3])
{
    double c2 = A[0][0] + A[1][1] + A[2][2];
    double c1 = A[0][0] * A[1][1] - A[0][1] * A[1][0] + A[0][0] * A[2][2] - A[0][2] * A[2][0] +
                A[1][1] * A[2][2] - A[1][2] * A[2][1];
    double c0 = A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
                A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
                A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
    double lo = -1.0 - fabs(c2) - fabs(c1) - fabs(c0), hi = -lo, r, b, c, disc, m;
    int i;
    for (i = 0; i < 200; i++) { /* p(lo) < 0 < p(hi): a real root in between */
        double mid = 0.5 * (lo + hi), p = ((mid - c2) * mid + c1) * mid - c0;
        if (p > 0)
            hi = mid;
        else
            lo = mid;
    }
    r = 0.5 * (lo + hi);
    /* l^3 - c2 l^2 + c1 l - c0 = (l - r)(l^2 + b l + c) */
    b = r - c2;
    c = c1 + r * b;
    disc = b * b - 4.0 * c;
    if (disc < 0)
        m = sqrt(fabs(c));
    else
        m = fmax(fabs(0.5 * (-b + sqrt(disc))), fabs(0.5 * (-b - sqrt(disc))));
    return fmax(fabs(r), m);
}

/* One joint's steady-state gain for white acceleration sa and bias walk sb per tick [counts/
 * tick^2], measurement variance R [counts^2]. Returns iterations, or -1 (no convergence). */
static int ed_kalman(double sa, double sb, double R, double L[3], double *pole, double *sdq,
                     double *sdw)
{
    double F[3][3] = {{1.0, 1.0, 0.5}, {0.0, 1.0, 1.0}, {0.0, 0.0, 1.0}}, Ft[3][3];
    double Q[3][3] = {{0.25 * sa * sa, 0.5 * sa * sa, 0.0}, {0.5 * sa * sa, sa * sa, 0.0},
                      {0.0, 0.0, sb * sb}};
    double P[3][3] = {{R, 0, 0}, {0, R, 0}, {0, 0, R}}, Pm[3][3], T[3][3], A[3][3];
    int it, i, k;
    mat3_t(F, Ft);
    for (it = 0; it < ED_MAX_ITER; it++) {
        double S, Pn[3][3], diff = 0.0, scale = 0.0;
        /* a priori P- = F P F' + Q, gain L = P- H' / (H P- H' + R), a posteriori
         * P = (I - L H) P- */
        mat3_mul(F, P, T);
        mat3_mul(T, Ft, Pm);
        for (i = 0; i < 3; i++)
            for (k = 0; k < 3; k++)
                Pm[i][k] += Q[i][k];
        S = Pm[0][0] + R;
        for (i = 0; i < 3; i++)
            L[i] = Pm[i][0] / S;
        for (i = 0; i < 3; i++)
            for (k = 0; k < 3; k++) {
                Pn[i][k] = Pm[i][k] - L[i] * Pm[0][k];
                diff = fmax(diff, fabs(Pn[i][k] - P[i][k]));
                scale = fmax(scale, fabs(Pn[i][k]));
            }
        memcpy(P, Pn, sizeof(P));
        if (!(scale < 1e300))
            return -1;
        if (it > 10 && diff <= 1e-14 * scale)
            break;
    }
    if (it >= ED_MAX_ITER)
        return -1;
    /* error dynamics of the a-posteriori estimate: e+ = (I - L H) F e */
    for (i = 0; i < 3; i++)
        for (k = 0; k < 3; k++)
            A[i][k] = F[i][k] - L[i] * F[0][k];
    *pole = mat3_spectral_radius(A);
    *sdq = sqrt(P[0][0]);
    *sdw = sqrt(P[1][1]);
    return it;
}

void swing_estdesign_stored(const double L[3], double stored[3])
{
    stored[0] = L[0];
    stored[1] = L[1] * 65536.0;
    stored[2] = L[2] * 65536.0;
}

int swing_estdesign(const swing_estdesign_in *in, swing_estdesign_out *out)
{
    double rpc, hz, R, g;
    int j, worst = 0;
    if (!in || !out)
        return SWING_STATUS_EINVAL;
    memset(out, 0, sizeof(*out));
    if (in->counts_per_turn < 32u || in->counts_per_turn > 1048576u || in->tick_hz < 1u ||
        in->counter_bits < 8u || in->counter_bits > 32u || !(in->noise_counts >= 0.0) ||
        !(in->noise_counts < 1e3) || !(in->meas_qd_max_rad_s > 0.0) ||
        !(in->hold_factor > 0.0 && in->hold_factor <= 1.0))
        return SWING_STATUS_EINVAL;
    hz = (double)in->tick_hz;
    rpc = 2.0 * ED_PI / (double)in->counts_per_turn;
    R = 1.0 / 12.0 + in->noise_counts * in->noise_counts;
    g = ceil(in->meas_qd_max_rad_s / (rpc * hz)) + 2.0;
    out->glitch_counts = g > 4096.0 ? 4096u : (uint32_t)g;
    for (j = 0; j < 2; j++) {
        /* process noise in counts: white acceleration (counts/tick^2 per tick) through
         * G_a = [1/2 1 0]', bias random walk per tick on d */
        double sa = in->acc_white_rad_s2[j] / (hz * hz) / rpc;
        double sb = in->acc_walk_rad_s2[j] / sqrt(hz) / (hz * hz) / rpc, sdq, sdw, p2, u1, u2;
        int it, ith;
        if (!(sa >= 0.0) || !(sb >= 0.0) || !(sa + sb > 0.0) || !(sa < 1e6) || !(sb < 1e6))
            return SWING_STATUS_EINVAL;
        it = ed_kalman(sa, sb, R, out->L[j], &out->pole_abs[j], &sdq, &sdw);
        ith = ed_kalman(sa * in->hold_factor, sb * in->hold_factor, R, out->L_hold[j], &p2,
                        &u1, &u2);
        if (it < 0 || ith < 0)
            return SWING_STATUS_ENUMERIC;
        out->pole_abs_hold[j] = p2;
        if (it > worst)
            worst = it;
        if (ith > worst)
            worst = ith;
        out->sd_q_rad[j] = sdq * rpc;
        out->sd_qd_rad_s[j] = sdw * rpc * hz;
        /* the runtime's ranges (swing_est.h): 0 < L1 <= 1, 0 <= L2, L3 < 0.25 */
        if (!(out->L[j][0] > 0 && out->L[j][0] <= 1 && out->L[j][1] >= 0 && out->L[j][1] < 0.25 &&
              out->L[j][2] >= 0 && out->L[j][2] < 0.25 && out->L_hold[j][0] > 0 &&
              out->L_hold[j][1] >= 0 && out->L_hold[j][2] >= 0))
            return SWING_STATUS_ENUMERIC;
    }
    out->iterations = worst;
    return SWING_STATUS_OK;
}

/* Acceleration the controller's model cannot predict, per joint: a fraction of the actuator's
 * authority a_j = tau_sat_j / M_jj,max (M11 largest at theta2 = 0: alpha + 2 beta; M22 = delta).
 * White: ED_WHITE a_j per tick (model error that changes fast: friction, the clip); the bias
 * random walk: ED_WALK a_j per sqrt(s) (slow model error: mass, inertia, gravity offsets).
 * docs/runtime.md "Estimator" has the sweep these fractions come from. */
#define ED_WHITE 0.02
#define ED_WALK 0.2
#define ED_HOLD 0.01 /* hold: 1 % of the motion's process noise (the sweep: docs/runtime.md) */

int swing_estdesign_from_task(const swing_task *task, swing_estdesign_in *in)
{
    swing_model_consts mc;
    double mjj[2];
    int j;
    if (!task || !in)
        return SWING_STATUS_EINVAL;
    memset(in, 0, sizeof(*in));
    if (task->encoder_counts <= 0 || task->tick_hz <= 0)
        return SWING_STATUS_EINVAL;
    in->counts_per_turn = (uint32_t)task->encoder_counts;
    in->counter_bits = (uint32_t)task->encoder_bits;
    in->noise_counts = task->encoder_noise;
    in->tick_hz = (uint32_t)task->tick_hz;
    in->meas_qd_max_rad_s = 100.0; /* swing_header_input_from_task's meas_qd_max_rad_s */
    swing_model_consts_get(&task->model, &mc);
    mjj[0] = mc.alpha + 2.0 * fabs(mc.beta);
    mjj[1] = mc.delta;
    for (j = 0; j < 2; j++) {
        double a = task->tau_sat_Nm[j] / mjj[j];
        in->acc_white_rad_s2[j] = ED_WHITE * a;
        in->acc_walk_rad_s2[j] = ED_WALK * a;
    }
    in->hold_factor = ED_HOLD;
    return SWING_STATUS_OK;
}

int swing_estdesign_header(const swing_task *task, swing_header_input *hin, char *msg,
                           size_t msg_cap)
{
    swing_estdesign_in in;
    swing_estdesign_out out;
    swing_header_est e;
    int st, j;
    if (!task || !hin)
        return SWING_STATUS_EINVAL;
    if (task->encoder_counts <= 0)
        return SWING_STATUS_OK;
    st = swing_estdesign_from_task(task, &in);
    if (st == SWING_STATUS_OK) {
        in.tick_hz = hin->tick_hz;
        in.meas_qd_max_rad_s = hin->meas_qd_max_rad_s;
        st = swing_estdesign(&in, &out);
    }
    if (st != SWING_STATUS_OK) {
        if (msg && msg_cap)
            snprintf(msg, msg_cap, "no estimator design for encoder_counts = %d, encoder_bits "
                     "= %d, encoder_noise = %g at tick_hz = %u (%s)", task->encoder_counts,
                     task->encoder_bits, task->encoder_noise, (unsigned)hin->tick_hz,
                     st == SWING_STATUS_ENUMERIC ? "the Riccati recursion gives gains outside "
                     "the runtime's ranges or does not converge" : "a design input out of range");
        return st;
    }
    memset(&e, 0, sizeof(e));
    e.counts_per_turn = in.counts_per_turn;
    e.counter_bits = in.counter_bits;
    e.glitch_counts = out.glitch_counts;
    for (j = 0; j < 2; j++) {
        swing_estdesign_stored(out.L[j], e.L[j]);
        swing_estdesign_stored(out.L_hold[j], e.L_hold[j]);
    }
    swing_header_set_est(hin, &e);
    return SWING_STATUS_OK;
}
