/* rt_fixture.h - parameter sets for the runtime tests (tests/rt_*.c): built from double values
 * by swing_pset_build for whatever scalar type the test is compiled with, checksum filled in. */
#ifndef RT_FIXTURE_H
#define RT_FIXTURE_H

#include <math.h>
#include <string.h>
#include "swing_ctrl.h"
#include "swing_model.h"
#include "swing_pset.h"
#include "swing_spline.h"

#define RT_PI 3.14159265358979323846

typedef struct rt_fixture {
    swing_params p;
    swing_pval traj[SWING_PARAMS_MAX_TRAJ];
    double traj_d[SWING_PARAMS_MAX_TRAJ]; /* the stored values, read back as double */
    swing_model mdl;                              /* the double model the params encode */
} rt_fixture;

/* Re-read the stored values as double and refresh the checksum. */
static void rt_fixture_seal(rt_fixture *f)
{
    uint32_t i;
    for (i = 0; i < 2u * f->p.n_ctrl + 1u && i < 2u * SWING_PARAMS_MAX_CTRL + 1u; ++i)
        f->traj_d[i] = SWING_R_TO_DOUBLE(f->traj[i]);
    f->p.checksum = swing_params_checksum(&f->p);
}

/* Joint trajectories: the cubic polynomial meeting bc1/bc2 ({theta0, omega0, thetaf, omegaf}),
 * as control points (swing_spline_fit_cubic), plus a wiggle of `wig` rad on the free points so
 * the spline is not a single polynomial. Table 3.1 model with damping b1 = b2 = 0.1.
 * K: Kp = 400, Kd = 40 per joint (the first default LQR weights, w = 20 rad/s). */
static void rt_fixture_make(rt_fixture *f, uint32_t n_ctrl, uint32_t tick_hz, uint32_t seg_ticks,
                            const double bc1[4], const double bc2[4], double wig, double tau_max)
{
    static swing_header_input in; /* 2.6 kB: not on the stack */
    double tf = (double)seg_ticks * (double)(n_ctrl - 3u) / (double)tick_hz;
    swing_model_consts mc;
    uint32_t i;
    memset(f, 0, sizeof(*f));
    memset(&in, 0, sizeof(in));
    swing_model_default(&f->mdl);
    f->mdl.b_Nms[0] = 0.1;
    f->mdl.b_Nms[1] = 0.1;
    swing_model_consts_get(&f->mdl, &mc);
    for (i = 0; i < 2u; ++i) {
        /* free points p_2..p_{m-2} of the cubic fit plus a wiggle, then re-expanded so the
         * boundary states stay exact (eq. 2.5-2.8) */
        double fr[SWING_PARAMS_MAX_CTRL];
        uint32_t k;
        swing_spline_fit_cubic((int)n_ctrl, tf, i ? bc2 : bc1, in.ctrl[i]);
        for (k = 0; k + 4u < n_ctrl; ++k)
            fr[k] = in.ctrl[i][k + 2u] + wig * (i ? cos(1.3 * k) : sin(1.7 * k + 0.4));
        swing_spline_expand((int)n_ctrl, tf, i ? bc2 : bc1, fr, in.ctrl[i]);
    }
    strcpy(in.name, "rt_fixture");
    in.n_ctrl = (int)n_ctrl;
    in.tf_s = tf;
    in.tick_hz = tick_hz;
    in.ticks_per_seg = seg_ticks;
    in.model[0] = mc.alpha;
    in.model[1] = mc.beta;
    in.model[2] = mc.delta;
    in.model[3] = mc.g1;
    in.model[4] = mc.g2;
    in.model[5] = f->mdl.b_Nms[0];
    in.model[6] = f->mdl.b_Nms[1];
    in.K[0][0] = in.K[1][1] = 400.0;
    in.K[0][2] = in.K[1][3] = 40.0;
    in.tau_max_Nm[0] = in.tau_max_Nm[1] = tau_max;
    in.err_max_rad = 0.5;
    in.meas_q_max_rad = 4.0 * RT_PI;
    in.meas_qd_max_rad_s = 50.0;
    /* a set the header writer refuses stays zeroed: init then fails with EFORMAT */
    (void)swing_pset_build(&in, f->traj, &f->p);
    rt_fixture_seal(f);
}

/* shoulder-like: joint 1 0 -> pi/2, joint 2 0 -> 0.3, rest to rest, 8 points, 1 kHz, t_f = 1 s. */
static void rt_fixture_shoulder(rt_fixture *f, double tau_max)
{
    static const double bc1[4] = {0.0, 0.0, RT_PI / 2, 0.0};
    static const double bc2[4] = {0.0, 0.0, 0.3, 0.0};
    rt_fixture_make(f, 8, 1000, 200, bc1, bc2, 0.05, tau_max);
}

/* throw (report 3.3): q0 = [3pi/4, 0], qf = [3pi/8, -pi/8], qdf = [-3, -6], t_f = 0.625 s. */
static void rt_fixture_throw(rt_fixture *f, double tau_max)
{
    static const double bc1[4] = {3 * RT_PI / 4, 0.0, 3 * RT_PI / 8, -3.0};
    static const double bc2[4] = {0.0, 0.0, -RT_PI / 8, -6.0};
    rt_fixture_make(f, 8, 1000, 125, bc1, bc2, 0.0, tau_max);
}

/* The double reference state at tick k from the stored control points. */
static void rt_ref_double(const rt_fixture *f, uint32_t k, double q[2], double qd[2],
                          double qdd[2])
{
    uint32_t n = f->p.n_ctrl;
    double tf = (double)f->p.ticks_per_seg * (double)(n - 3u) / (double)f->p.tick_hz;
    double t = (double)k / (double)f->p.tick_hz;
    int j;
    for (j = 0; j < 2; ++j)
        swing_spline_eval((int)n, f->traj_d + (uint32_t)j * n, tf, t, &q[j], &qd[j], &qdd[j]);
}

/* A planned stop after t_f (format v2 section, the motion's model): 8 points per joint, 100
 * ticks per segment (0.5 s at 1 kHz), starting at the spline's q, qd, qdd at t_f (uniform cubic
 * B-spline: q = (P0 + 4 P1 + P2) / 6, qd = (P2 - P0) / 2h, qdd = (P0 - 2 P1 + P2) / h^2) and
 * resting at q(t_f) + qd(t_f) T / 3 (where a braking tail of the same length would rest). A
 * motion that does not end at rest needs one: init refuses it without. */
static inline void rt_fixture_add_stop(rt_fixture *f)
{
    const uint32_t ns = 8u, seg = 100u, n = f->p.n_ctrl;
    double h = (double)seg / (double)f->p.tick_hz, T = h * (double)(ns - 3u);
    double rq[2], rqd[2], rqdd[2];
    swing_pval *P = f->traj + 2u * n + 1u;
    uint32_t i, j;
    rt_ref_double(f, f->p.ticks_per_seg * (n - 3u), rq, rqd, rqdd);
    for (j = 0; j < 2u; ++j) {
        double p1 = rq[j] - h * h * rqdd[j] / 6.0, mid = 3.0 * rq[j] - 2.0 * p1;
        double S[3], end = rq[j] + rqd[j] * T / 3.0;
        S[0] = mid - h * rqd[j];
        S[1] = p1;
        S[2] = mid + h * rqd[j];
        for (i = 0; i < ns; ++i)
            P[j * ns + i] = SWING_R_FROM_DOUBLE(i < 3u ? S[i] : i + 3u >= ns ? end
                                                : S[2] + (end - S[2]) * (double)(i - 2u) / 3.0);
    }
    P[2u * ns] = SWING_R_FROM_DOUBLE(T);
    for (i = 0; i < 7u; ++i)
        f->p.stop.model[i] = f->p.model[i];
    f->p.sections |= SWING_PARAMS_SEC_STOP;
    f->p.stop.n_ctrl = ns;
    f->p.stop.ticks_per_seg = seg;
    rt_fixture_seal(f);
}

#endif
