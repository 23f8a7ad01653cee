/* sil_harness.h - software-in-the-loop harness: the RK4 plant (double, src/swing_plant.c) and
 * the runtime controller (this build's scalar type) stepped together, one scenario at a time,
 * with per-tick invariants (finite, |tau| within the limit, tracking error within the
 * scenario's bound) and the figures a scenario asserts on (final state, effort, peaks, faults).
 * Included by tests/rt_sil*.c and tests/sil_gains.c; everything is static. */
#ifndef SIL_HARNESS_H
#define SIL_HARNESS_H

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "swing_ctrl.h"
#include "swing_arith.h" /* private (tests are built with -Iruntime) */
#include "swing_header.h"
#include "swing_lqr.h"
#include "swing_model.h"
#include "swing_opt.h"
#include "swing_plant.h"
#include "swing_pset.h"
#include "swing_spline.h"
#include "swing_stop.h"
#include "swing_task.h"

#define SIL_PI 3.14159265358979323846
#define SIL_MAX_DELAY 8

/* |tau| may exceed the task's tau_sat by the rounding of the stored limit: half a Q16.16 step
 * (7.6e-6) in q16, one float ulp of 3.5 (2.4e-7) in float. */
#define SIL_TAU_LIMIT_TOL 1e-5

/* ---- one task, solved once at one tick rate --------------------------------------------------- */

typedef struct sil_case {
    swing_task task;
    swing_opt_result res;
    double K[2][4];        /* LQR gain of the task's weights, nu x nx, row-major */
    uint32_t n_ticks;      /* ticks to t_f: ticks_per_seg * (n_ctrl - 3) */
    double dt_s;           /* 1 / tick_hz */
    /* the planned stop after t_f (issue 12), as swingopt plans it and writes it into the
     * header, when the task's final state is not at rest and a stop within the limits exists */
    int have_stop;
    swing_task stop_task;
    swing_opt_result stop_res;
} sil_case;

/* Load the task file at path, set its tick rate, solve it as `make offline` does
 * (swing_opt_defaults: the task's starts and seed, continuation) except that starts > 0
 * overrides the start count, and print the figures. Returns 0 on success. */
static inline int sil_case_solve(sil_case *c, const char *path, int tick_hz, int starts)
{
    swing_task_error err;
    swing_opt_opts opts;
    void *work;
    int st;
    memset(c, 0, sizeof(*c));
    st = swing_task_load(path, &c->task, &err);
    if (st != SWING_STATUS_OK) {
        printf("%s:%d: %s: %s\n", err.file, err.line, err.key, err.msg);
        return -1;
    }
    c->task.tick_hz = tick_hz;
    if (swing_lqr_error_gain(c->task.lqr_q, c->task.lqr_r, c->K) != SWING_STATUS_OK) {
        printf("%s: no LQR gain\n", path);
        return -1;
    }
    swing_opt_defaults(&c->task, &opts);
    if (starts > 0)
        opts.starts = starts;
    work = malloc(swing_opt_memsize(&c->task, &opts));
    if (!work)
        return -1;
    st = swing_opt_solve(&c->task, &opts, work, &c->res);
    free(work);
    if (st != SWING_STATUS_OK || c->res.status != SWING_SQP_CONVERGED) {
        printf("%s at %d Hz: solve failed (%s, solver status %d)\n", path, tick_hz,
               swing_status_str(st), c->res.status);
        return -1;
    }
    if (swing_task_needs_stop(&c->task)) {
        int ok = 0;
        st = swing_stop_plan(&c->task, &c->res, &opts, &c->stop_task, &c->stop_res, &ok, 0);
        c->have_stop = st == SWING_STATUS_OK && ok;
        printf("planned stop of %-8s at %5d Hz: %s, J = %.6f over %.4f s, n_ctrl %d, torque "
               "peaks %.3f %.3f N m (planned to %.3g)\n", c->task.name, tick_hz,
               c->have_stop ? "within the limits" : "NONE within the limits", c->stop_res.J,
               c->stop_res.tf_s, c->stop_res.n_ctrl, c->stop_res.verify.tau_peak_Nm[0],
               c->stop_res.verify.tau_peak_Nm[1], c->stop_task.tau_max_Nm[0]);
    }
    c->n_ticks = c->res.ticks_per_seg * (uint32_t)(c->res.n_ctrl - 3);
    c->dt_s = 1.0 / tick_hz;
    printf("solved %-8s at %5d Hz: J = %.6f N^2 m^2 s, t_f = %.4f s (%u ticks), "
           "torque margin %.3f N m, %.2f s\n",
           c->task.name, tick_hz, c->res.J, c->res.tf_s, (unsigned)c->n_ticks,
           c->res.verify.tau_margin_Nm, c->res.time_s);
    return 0;
}

/* Desired state of the double spline (the optimiser's control points) at t. */
static inline void sil_ref(const sil_case *c, double t_s, double q[2], double qd[2], double qdd[2])
{
    int j;
    for (j = 0; j < 2; j++)
        swing_spline_eval(c->res.n_ctrl, c->res.P[j], c->res.tf_s, t_s, &q[j], &qd[j], &qdd[j]);
}

/* ---- a parameter set for this build's scalar type ------------------------------------------- */

typedef struct sil_params {
    swing_params p;        /* p.traj points at traj below: do not copy the struct */
    swing_pval traj[SWING_PARAMS_MAX_TRAJ];
} sil_params;

/* What the offline tool would generate for c (swing_header_input_from_task for the limits),
 * with gain K and watchdog err_max_rad (<= 0: the task's), built by swing_pset_build. Returns
 * its status (OK, or why the header writer would refuse the set). */
static inline int sil_params_make(sil_params *sp, const sil_case *c, const double K[2][4],
                                  double err_max_rad)
{
    swing_header_input in;
    int i, j;
    swing_header_input_from_task(&c->task, &in);
    in.n_ctrl = c->res.n_ctrl;
    for (j = 0; j < 2; j++)
        for (i = 0; i < c->res.n_ctrl; i++)
            in.ctrl[j][i] = c->res.P[j][i];
    in.tf_s = c->res.tf_s;
    in.ticks_per_seg = c->res.ticks_per_seg;
    memcpy(in.K, K, sizeof(in.K));
    if (err_max_rad > 0)
        in.err_max_rad = err_max_rad;
    if (c->have_stop) {
        /* the stop section as swingopt writes it (swing_stop_section -> set_stop) */
        double pts[2 * SWING_PARAMS_MAX_CTRL + 1], ctrl[2][SWING_PARAMS_MAX_CTRL], model[7];
        uint32_t n = 0, tps = 0;
        int st = swing_stop_section(&c->stop_task, &c->stop_res, &n, &tps, model, pts);
        if (st != SWING_STATUS_OK)
            return st;
        memset(ctrl, 0, sizeof ctrl);
        for (j = 0; j < 2; j++)
            for (i = 0; i < (int)n; i++)
                ctrl[j][i] = pts[(uint32_t)j * n + (uint32_t)i];
        st = swing_header_set_stop(&in, (int)n, (const double(*)[SWING_PARAMS_MAX_CTRL])ctrl,
                                   tps, model, 0, 0);
        if (st != SWING_STATUS_OK)
            return st;
    }
    return swing_pset_build(&in, sp->traj, &sp->p);
}

/* ---- the double controller: the same law in double from src/, for comparisons -------------- */

/* tau = M(q)(qdd_d + K e) + C(q, qd) qd + B qd + G(q) (report eq. 2.10, u = -K e), with the
 * task's model (the controller's belief), e = [q_d - q; qd_d - qd], clipped to +-tau_sat. */
static inline void sil_law_double(const sil_case *c, const double K[2][4], const double qr[2],
                           const double qdr[2], const double qddr[2], const double q[2],
                           const double qd[2], double tau[2])
{
    double e[4], v[2], M[2][2], n[2];
    int i, k;
    for (i = 0; i < 2; i++) {
        e[i] = qr[i] - q[i];
        e[2 + i] = qdr[i] - qd[i];
    }
    for (i = 0; i < 2; i++) {
        v[i] = qddr[i];
        for (k = 0; k < 4; k++)
            v[i] += K[i][k] * e[k];
    }
    swing_model_mass(&c->task.model, q, M);
    swing_model_bias(&c->task.model, q, qd, n);
    for (i = 0; i < 2; i++) {
        double lim = c->task.tau_sat_Nm[i];
        tau[i] = M[i][0] * v[0] + M[i][1] * v[1] + n[i];
        if (tau[i] > lim)
            tau[i] = lim;
        if (tau[i] < -lim)
            tau[i] = -lim;
    }
}

/* ---- scenarios ---------------------------------------------------------------------------- */

typedef enum sil_fault {
    SIL_FAULT_NONE = 0,
    SIL_FAULT_NAN,          /* q1 reads NaN for one tick (q16: full scale, it has no NaN) */
    SIL_FAULT_RANGE_Q,      /* q1 reads 1e4 rad for one tick (q16: 32767) */
    SIL_FAULT_RANGE_QD,     /* qd2 reads 1e4 rad/s for one tick */
    SIL_FAULT_FROZEN,       /* the sensor repeats its last reading from fault_t_s on */
    SIL_FAULT_STALL         /* the control task misses stall_ticks ticks from fault_t_s on */
} sil_fault;

typedef struct sil_scn {
    const char *name;
    unsigned long seed;     /* noise generator */
    int own_K;              /* 1: use K below, 0: the task's LQR gain */
    double K[2][4];
    double err_max_rad;     /* runtime watchdog; 0: the task's */
    int substeps;           /* RK4 steps per tick; 0: as many as make each <= 0.25 ms */
    int host_law;           /* 1: run the double law of sil_law_double instead of the runtime */
    /* plant mismatch (the controller keeps the task's model) */
    double m_scale[2], I_scale[2], r_scale[2]; /* 0 means 1 */
    double b_Nms;           /* plant viscous damping, both joints */
    double tau_c_Nm;        /* plant Coulomb friction, both joints (tanh, eps 0.01 rad/s) */
    /* sensing (the user's sensor pipeline, see docs/sil.md) */
    double enc_counts;      /* encoder counts per turn; 0: exact angles */
    int vel_diff;           /* 1: velocity by differencing the measured angles */
    double vel_fc_hz;       /* first-order low-pass on the differenced velocity; 0: none */
    double noise_q_rad, noise_qd_rad_s; /* std dev of additive Gaussian noise */
    int delay_ticks;        /* measurement is this many ticks old (<= SIL_MAX_DELAY) */
    /* actuation */
    double pulse_Nm[2], pulse_t0_s, pulse_len_s; /* disturbance torque pulse at the joints */
    /* faults */
    sil_fault fault;
    double fault_t_s;
    uint32_t stall_ticks;
    double extra_s;         /* keep simulating this long after the controller's t_f */
    double track_bound_rad; /* per-tick bound on |q_d - q| (true q) while tracking; 0: none */
    const swing_params *params; /* run the runtime on these (a generated header) instead of
                                   the set built from the case; K, limits must match it */
} sil_scn;

typedef struct sil_out {
    int init_status;
    double err[4];          /* x(t_f) - x_f: q1, q2 [rad], qd1, qd2 [rad/s] */
    double err_norm;        /* 2-norm of err */
    double effort;          /* 1/2 sum |tau|^2 dt over the ticks before t_f (applied torque) */
    double effort_rel;      /* effort / J - 1 */
    double tau_peak[2];     /* largest |tau| applied, whole run */
    double track_peak_rad;  /* largest |q_d - q| while tracking (true q, before any fault) */
    double dtau_max_Nm;     /* largest |tau_runtime - tau_double| on the same measurement,
                               tracking ticks with a sane measurement, no fault */
    double safe_dtau_max_Nm; /* the same for the safe command after a fault */
    double x_end[4];        /* state at the end of the run (after extra_s) */
    uint32_t sat_ticks, faults, fault_tick, fixov;
    int32_t first_error_status; /* first negative status returned, 0 if none */
    int32_t last_status;        /* swing_ctrl_step's status on the last controller tick */
    uint32_t first_error_tick;  /* controller tick it was returned on */
    uint32_t n_nonfinite, n_over_limit, n_over_track, n_plant_fail, n_not_safe;
    uint32_t fault_at_tick;     /* controller tick at which the fault was injected */
    uint32_t track_bad_tick;    /* frozen: first tick |q_d - q_meas| > err_max (host) */
    uint32_t stale_tick;        /* first tick the stale rule of swing_ctrl.h is decidable, by
                                   the harness's own copy of the rule on the same readings */
    uint32_t sto_tick;          /* first tick the runtime commanded safe torque off */
    uint32_t n_sto_wrong;       /* ticks whose STO flag differs from the documented rule */
    double E_sto_J;             /* plant energy when safe torque off began */
    double E_rise_J;            /* largest E - E_sto afterwards (passive: <= 0 + RK4 error) */
    double qd_1s[2];            /* plant |qd| 1 s after the fault was injected */
    double qd_passive_bound;    /* sqrt(2 (E_sto - V_min) / lambda_min(M)): a passive arm
                                   with energy E_sto cannot move faster */
    /* commanded torque rate (issue 13), no fault latched: the largest |tau_k - tau_k-1| tick_hz
     * over the tracking ticks; the commands at tick 0, tick N-1 (last before t_f), tick N */
    double rate_peak_Nm_s[2];
    double rate10_peak_Nm_s[2]; /* the same over 10 ticks: |tau_k - tau_k-10| tick_hz / 10 */
    double tau_first[2], tau_last[2], tau_after[2];
    double x_rel[4];            /* plant state at the controller's t_f: the release (issue 12);
                                   a released payload leaves the plant's arm there */
} sil_out;

typedef struct sil_rng {
    uint64_t s;
} sil_rng;

/* splitmix64 */
static inline uint64_t sil_rng_next(sil_rng *r)
{
    uint64_t z = (r->s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}
static inline double sil_rng_uniform(sil_rng *r) /* (0, 1) */
{
    return ((double)(sil_rng_next(r) >> 11) + 0.5) / 9007199254740992.0;
}
static inline double sil_rng_gauss(sil_rng *r)
{
    double u1 = sil_rng_uniform(r), u2 = sil_rng_uniform(r);
    return sqrt(-2.0 * log(u1)) * cos(2.0 * SIL_PI * u2);
}

typedef struct sil_pulse {
    double t0, t1, tau[2];
} sil_pulse;

static inline void sil_pulse_fn(void *ctx, double t_s, const double x[4], double tau_Nm[2])
{
    const sil_pulse *p = (const sil_pulse *)ctx;
    int on = t_s >= p->t0 && t_s < p->t1;
    (void)x;
    tau_Nm[0] = on ? p->tau[0] : 0.0;
    tau_Nm[1] = on ? p->tau[1] : 0.0;
}

/* A double reading as this build's swing_real. q16 has no NaN and saturates at +-32767: a
 * NaN or huge reading arrives as full scale (what a saturating converter would deliver). */
static inline swing_real sil_real(double x)
{
    if (SWING_R_FIXED) {
        if (!(x == x) || x > 32767.0)
            x = 32767.0;
        if (x < -32767.0)
            x = -32767.0;
    }
    return SWING_R_FROM_DOUBLE(x);
}

static inline double sil_d(swing_real x)
{
    return SWING_R_TO_DOUBLE(x);
}

static inline int sil_finite2(const double v[2])
{
    return isfinite(v[0]) && isfinite(v[1]);
}

/* Run scenario s on case c. Prints nothing; fills o. */
static inline void sil_run(const sil_case *c, const sil_scn *s, sil_out *o)
{
    static sil_params sp; /* large: not on the stack */
    static swing_ctrl ctl;
    const double hz = (double)c->task.tick_hz, dt = c->dt_s;
    const uint32_t N = c->n_ticks;
    const uint32_t extra = (uint32_t)floor(s->extra_s * hz + 0.5);
    const double (*K)[4] = s->own_K ? s->K : c->K;
    double ring[SIL_MAX_DELAY + 1][4], q_prev[2], qd_filt[2], frozen_q[2], frozen_qd[2];
    double tau[2] = {0.0, 0.0}, a_filt, x0[4], enc_step, tau10[10][2];
    const swing_params *pp;
    swing_plant_opts po;
    swing_plant pl;
    sil_pulse pulse;
    sil_rng rng;
    uint32_t k_plant = 0, k_ctrl = 0, stall_left = 0, fault_k;
    int j, S, latched = 0, have_final = 0, frozen = 0, stalled_done = 0, have_last = 0;
    swing_real q_last[2] = {SWING_R_ZERO, SWING_R_ZERO};
    uint32_t stale_n[2];
    double m1[2], I1[2], r1[2];

    memset(o, 0, sizeof(*o));
    rng.s = (uint64_t)s->seed * 0x2545F4914F6CDD1Dull + 1u;
    for (j = 0; j < 2; j++) {
        m1[j] = s->m_scale[j] > 0 ? s->m_scale[j] : 1.0;
        I1[j] = s->I_scale[j] > 0 ? s->I_scale[j] : 1.0;
        r1[j] = s->r_scale[j] > 0 ? s->r_scale[j] : 1.0;
    }
    swing_plant_opts_default(&po, &c->task.model);
    swing_plant_model_scale(&c->task.model, m1, I1, r1, &po.model);
    po.model.b_Nms[0] = c->task.model.b_Nms[0] + s->b_Nms;
    po.model.b_Nms[1] = c->task.model.b_Nms[1] + s->b_Nms;
    po.tau_c_Nm[0] = po.tau_c_Nm[1] = s->tau_c_Nm;
    if (s->pulse_len_s > 0) {
        pulse.t0 = s->pulse_t0_s;
        pulse.t1 = s->pulse_t0_s + s->pulse_len_s;
        pulse.tau[0] = s->pulse_Nm[0];
        pulse.tau[1] = s->pulse_Nm[1];
        po.disturb = sil_pulse_fn;
        po.disturb_ctx = &pulse;
    }
    memcpy(x0, c->task.q0, sizeof(x0));
    swing_plant_init(&pl, &po, x0);
    S = s->substeps > 0 ? s->substeps : (int)ceil(4000.0 / hz);

    j = sil_params_make(&sp, c, K, s->err_max_rad);
    pp = s->params ? s->params : &sp.p;
    o->init_status = swing_ctrl_init(&ctl, pp);
    if (!s->params && j != SWING_STATUS_OK)
        o->init_status = j; /* the header writer would refuse the set (init saw it zeroed) */
    if (o->init_status != SWING_STATUS_OK && !s->host_law)
        return;

    for (j = 0; j <= SIL_MAX_DELAY; j++)
        memcpy(ring[j], x0, sizeof(x0));
    enc_step = s->enc_counts > 0 ? 2.0 * SIL_PI / s->enc_counts : 0.0;
    for (j = 0; j < 2; j++) {
        q_prev[j] = enc_step > 0 ? enc_step * floor(x0[j] / enc_step + 0.5) : x0[j];
        qd_filt[j] = x0[2 + j];
    }
    a_filt = s->vel_fc_hz > 0 ? 1.0 - exp(-2.0 * SIL_PI * s->vel_fc_hz * dt) : 1.0;
    fault_k = s->fault != SIL_FAULT_NONE ? (uint32_t)floor(s->fault_t_s * hz + 0.5) : UINT32_MAX;
    o->fault_at_tick = fault_k;
    o->track_bad_tick = UINT32_MAX;
    o->stale_tick = o->sto_tick = UINT32_MAX;
    frozen_q[0] = frozen_q[1] = frozen_qd[0] = frozen_qd[1] = 0.0;
    stale_n[0] = stale_n[1] = 0;

    while (k_ctrl < N + extra) {
        double xs[4], qm[2], qdm[2], qr[2], qdr[2], qddr[2];
        int tracking = k_ctrl < N, sane = 1;
        /* ---- sensor: delay, quantisation, differencing + filter, noise, faults ---- */
        memmove(ring[1], ring[0], sizeof(ring[0]) * SIL_MAX_DELAY);
        memcpy(ring[0], pl.x, sizeof(ring[0]));
        memcpy(xs, ring[s->delay_ticks <= SIL_MAX_DELAY ? s->delay_ticks : SIL_MAX_DELAY],
               sizeof(xs));
        for (j = 0; j < 2; j++) {
            double q = enc_step > 0 ? enc_step * floor(xs[j] / enc_step + 0.5) : xs[j];
            if (s->vel_diff) {
                double raw = (q - q_prev[j]) * hz;
                qd_filt[j] += a_filt * (raw - qd_filt[j]);
                qdm[j] = qd_filt[j];
            } else {
                qdm[j] = xs[2 + j];
            }
            q_prev[j] = q;
            qm[j] = q;
            if (s->noise_q_rad > 0)
                qm[j] += s->noise_q_rad * sil_rng_gauss(&rng);
            if (s->noise_qd_rad_s > 0)
                qdm[j] += s->noise_qd_rad_s * sil_rng_gauss(&rng);
        }
        if (s->fault == SIL_FAULT_FROZEN) {
            if (k_plant == fault_k) {
                frozen = 1;
                memcpy(frozen_q, qm, sizeof(qm));
                memcpy(frozen_qd, qdm, sizeof(qdm));
            }
            if (frozen) {
                memcpy(qm, frozen_q, sizeof(qm));
                memcpy(qdm, frozen_qd, sizeof(qdm));
            }
        }
        if (k_plant == fault_k) {
            if (s->fault == SIL_FAULT_NAN)
                qm[0] = (double)NAN;
            else if (s->fault == SIL_FAULT_RANGE_Q)
                qm[0] = 1e4;
            else if (s->fault == SIL_FAULT_RANGE_QD)
                qdm[1] = 1e4;
        }
        if (s->fault == SIL_FAULT_STALL && k_plant == fault_k && !stalled_done) {
            stall_left = s->stall_ticks;
            stalled_done = 1;
        }
        if (stall_left > 0) {
            /* the control task missed this tick: the actuator holds the last command and the
             * controller's tick clock does not advance */
            --stall_left;
        } else {
            /* ---- controller ---- */
            double td[2];
            int have_td = 0;
            if (tracking)
                sil_ref(c, (double)k_ctrl * dt, qr, qdr, qddr);
            for (j = 0; j < 2; j++)
                if (!(isfinite(qm[j]) && fabs(qm[j]) <= sil_d(pp->meas_q_max_rad) &&
                      isfinite(qdm[j]) && fabs(qdm[j]) <= sil_d(pp->meas_qd_max_rad_s)))
                    sane = 0;
            /* frozen sensor: the first tick the stale reading is err_max from the reference */
            if (tracking && !latched && frozen && o->track_bad_tick == UINT32_MAX)
                for (j = 0; j < 2; j++)
                    if (fabs(qr[j] - qm[j]) > sil_d(pp->err_max_rad))
                        o->track_bad_tick = k_ctrl;
            if (s->host_law) {
                if (tracking)
                    sil_law_double(c, K, qr, qdr, qddr, qm, qdm, tau);
            } else {
                swing_meas m;
                swing_cmd cmd;
                int st;
                for (j = 0; j < 2; j++) {
                    m.q_rad[j] = sil_real(qm[j]);
                    m.qd_rad_s[j] = sil_real(qdm[j]);
                }
                /* the stale rule of swing_ctrl.h, on the readings as the runtime gets them:
                 * q unchanged and |qd| >= V, or |qd_d| >= V while not latched (host reference) */
                {
                    double v = sil_d(swing_r_of_mag(ctl.c.stale_qd_m));
                    for (j = 0; j < 2; j++) {
                        int moving = fabs(sil_d(m.qd_rad_s[j])) >= v ||
                                     (!latched && tracking && fabs(qdr[j]) >= v);
                        stale_n[j] = (have_last && m.q_rad[j] == q_last[j] && moving)
                                         ? stale_n[j] + 1u : 0u;
                        if (stale_n[j] >= ctl.c.stale_ticks && o->stale_tick == UINT32_MAX)
                            o->stale_tick = k_ctrl;
                        q_last[j] = m.q_rad[j];
                    }
                    have_last = 1;
                }
                st = swing_ctrl_step(&ctl, &m, &cmd);
                o->last_status = st;
                tau[0] = sil_d(cmd.tau_Nm[0]);
                tau[1] = sil_d(cmd.tau_Nm[1]);
                if (st < 0 && !latched) {
                    latched = 1;
                    o->first_error_status = st;
                    o->first_error_tick = k_ctrl;
                }
                if (latched) {
                    /* safe torque off (swing_ctrl.h): after a stale fault, or brake_ticks
                     * after an ETRACKING latch */
                    int sto = (ctl.d.faults & SWING_CTRL_FAULT_STALE) ||
                              (o->first_error_status == SWING_STATUS_ETRACKING &&
                               k_ctrl - o->first_error_tick >= ctl.c.brake_ticks);
                    if (sto != !!(cmd.flags & SWING_CTRL_FLAG_STO))
                        o->n_sto_wrong++;
                    if (sto && o->sto_tick == UINT32_MAX) {
                        o->sto_tick = k_ctrl;
                        o->E_sto_J = swing_model_energy(&po.model, pl.x, pl.x + 2);
                    }
                }
                if (latched && (cmd.flags & SWING_CTRL_FLAG_STO)) {
                    td[0] = td[1] = 0.0;
                } else if (latched) {
                    /* the safe command (swing_ctrl.h): brake on the sane q, else zero */
                    double qm2[2], qd_use[2], z[2] = {0.0, 0.0};
                    int q_ok = 1, qd_ok = 1;
                    for (j = 0; j < 2; j++) {
                        qm2[j] = sil_d(m.q_rad[j]);
                        qd_use[j] = sil_d(m.qd_rad_s[j]);
                        if (!(isfinite(qm2[j]) && fabs(qm2[j]) <= sil_d(pp->meas_q_max_rad)))
                            q_ok = 0;
                        if (!(isfinite(qd_use[j]) &&
                              fabs(qd_use[j]) <= sil_d(pp->meas_qd_max_rad_s)))
                            qd_ok = 0;
                    }
                    if (!qd_ok)
                        qd_use[0] = qd_use[1] = 0.0;
                    if (q_ok) {
                        sil_law_double(c, K, qm2, z, z, qm2, qd_use, td);
                    } else {
                        td[0] = td[1] = 0.0;
                    }
                }
                if (latched) { /* STO or brake: this tick's command must be the safe one */
                    for (j = 0; j < 2; j++)
                        if (fabs(td[j] - tau[j]) > o->safe_dtau_max_Nm)
                            o->safe_dtau_max_Nm = fabs(td[j] - tau[j]);
                    if (!(cmd.flags & SWING_CTRL_FLAG_SAFE))
                        o->n_not_safe++;
                } else if (tracking && sane) {
                    /* the double controller on the measurement as the runtime saw it */
                    double qm2[2] = {sil_d(m.q_rad[0]), sil_d(m.q_rad[1])};
                    double qdm2[2] = {sil_d(m.qd_rad_s[0]), sil_d(m.qd_rad_s[1])};
                    sil_law_double(c, K, qr, qdr, qddr, qm2, qdm2, td);
                    have_td = 1;
                }
                if (have_td)
                    for (j = 0; j < 2; j++)
                        if (fabs(td[j] - tau[j]) > o->dtau_max_Nm)
                            o->dtau_max_Nm = fabs(td[j] - tau[j]);
            }
            /* ---- commanded torque rate (issue 13) ---- */
            if (!latched) {
                if (tracking) {
                    for (j = 0; j < 2; j++)
                        if (k_ctrl >= 10 && fabs(tau[j] - tau10[k_ctrl % 10][j]) * hz / 10.0
                                                > o->rate10_peak_Nm_s[j])
                            o->rate10_peak_Nm_s[j] = fabs(tau[j] - tau10[k_ctrl % 10][j]) * hz
                                                     / 10.0;
                    memcpy(tau10[k_ctrl % 10], tau, sizeof(tau10[0]));
                }
                for (j = 0; j < 2; j++) {
                    if (k_ctrl > 0 && tracking
                        && fabs(tau[j] - o->tau_after[j]) * hz > o->rate_peak_Nm_s[j])
                        o->rate_peak_Nm_s[j] = fabs(tau[j] - o->tau_after[j]) * hz;
                    if (k_ctrl == 0)
                        o->tau_first[j] = tau[j];
                    if (k_ctrl + 1 == N)
                        o->tau_last[j] = tau[j];
                    if (k_ctrl <= N)
                        o->tau_after[j] = tau[j]; /* the previous command, until tick N */
                }
            }
            /* ---- per-tick invariants ---- */
            if (tracking && !latched) {
                for (j = 0; j < 2; j++) {
                    double e = fabs(qr[j] - pl.x[j]);
                    if (e > o->track_peak_rad)
                        o->track_peak_rad = e;
                    if (s->track_bound_rad > 0 && e > s->track_bound_rad)
                        o->n_over_track++;
                }
            }
            ++k_ctrl;
        }
        if (!sil_finite2(tau))
            o->n_nonfinite++;
        for (j = 0; j < 2; j++) {
            if (fabs(tau[j]) > c->task.tau_sat_Nm[j] + SIL_TAU_LIMIT_TOL)
                o->n_over_limit++;
            if (fabs(tau[j]) > o->tau_peak[j])
                o->tau_peak[j] = fabs(tau[j]);
        }
        /* effort of the applied (zero-order-held) torque up to the controller's t_f */
        if (!have_final)
            o->effort += 0.5 * (tau[0] * tau[0] + tau[1] * tau[1]) * dt;
        if (swing_plant_step(&pl, tau, dt, S) != SWING_STATUS_OK) {
            o->n_plant_fail++;
            break;
        }
        ++k_plant;
        if (o->sto_tick != UINT32_MAX) {
            double rise = swing_model_energy(&po.model, pl.x, pl.x + 2) - o->E_sto_J;
            if (rise > o->E_rise_J)
                o->E_rise_J = rise;
        }
        if (fault_k != UINT32_MAX && k_plant == fault_k + (uint32_t)floor(hz + 0.5)) {
            o->qd_1s[0] = fabs(pl.x[2]);
            o->qd_1s[1] = fabs(pl.x[3]);
        }
        if (k_ctrl == N && !have_final && stall_left == 0) {
            have_final = 1;
            for (j = 0; j < 4; j++) {
                o->err[j] = pl.x[j] - c->task.qf[j];
                o->x_rel[j] = pl.x[j];
            }
            if (c->task.release && c->task.payload_kg > 0.0) {
                /* the payload leaves: the plant is the (mismatched) arm without it from now on */
                swing_model arm;
                swing_task_model_after(&c->task, &arm);
                swing_plant_model_scale(&arm, m1, I1, r1, &po.model);
                po.model.b_Nms[0] = arm.b_Nms[0] + s->b_Nms;
                po.model.b_Nms[1] = arm.b_Nms[1] + s->b_Nms;
                pl.o.model = po.model;
            }
        }
    }
    o->err_norm = sqrt(o->err[0] * o->err[0] + o->err[1] * o->err[1] + o->err[2] * o->err[2] +
                       o->err[3] * o->err[3]);
    o->effort_rel = o->effort / c->res.J - 1.0;
    memcpy(o->x_end, pl.x, sizeof(o->x_end));
    if (o->sto_tick != UINT32_MAX) {
        /* V_min: hanging straight down; lambda_min(M) over theta2 (M does not depend on theta1) */
        double qdown[2] = {-0.5 * SIL_PI, 0.0}, z[2] = {0.0, 0.0}, lmin = 1e300, Mm[2][2];
        double vmin = swing_model_energy(&po.model, qdown, z);
        int i;
        for (i = 0; i < 720; i++) {
            double qq[2] = {0.0, (double)i * SIL_PI / 360.0}, tr, det;
            swing_model_mass(&po.model, qq, Mm);
            tr = Mm[0][0] + Mm[1][1];
            det = Mm[0][0] * Mm[1][1] - Mm[0][1] * Mm[1][0];
            lmin = fmin(lmin, 0.5 * tr - sqrt(fmax(0.25 * tr * tr - det, 0.0)));
        }
        o->qd_passive_bound = sqrt(2.0 * fmax(o->E_sto_J - vmin, 0.0) / lmin);
    }
    o->sat_ticks = ctl.d.sat_ticks;
    o->faults = ctl.d.faults;
    o->fault_tick = ctl.d.fault_tick;
    o->fixov = ctl.d.fixov_count;
    (void)latched;
}

/* One line of figures for a scenario. */
static inline void sil_print(const sil_case *c, const sil_scn *s, const sil_out *o)
{
    printf("  %-18s %-8s %-6s %5d Hz  e_q %+9.2e %+9.2e  |e|4 %8.2e  effort %8.5f (J %+7.3f %%)"
           "  |tau| %.3f %.3f  sat %u  faults %#x  dtau %.1e\n",
           s->name, c->task.name, SWING_SCALAR_NAME, c->task.tick_hz, o->err[0], o->err[1],
           o->err_norm, o->effort, 100.0 * o->effort_rel, o->tau_peak[0], o->tau_peak[1],
           (unsigned)o->sat_ticks, (unsigned)o->faults, o->dtau_max_Nm);
}

/* The effort 1/2 int |tau|^2 dt of the double spline's inverse dynamics (no controller), by
 * 8-point Gauss-Legendre on 16 sub-intervals per segment: an independent check of J. */
static inline double sil_spline_effort(const swing_model *mdl, int n_ctrl, const double *p1,
                                const double *p2, double tf_s)
{
    static const double gx[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                 0.9602898564975363};
    static const double gw[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                 0.1012285362903763};
    int nint = (n_ctrl - 3) * 16, i, g, sgn;
    double dh = tf_s / nint, J = 0.0;
    for (i = 0; i < nint; i++)
        for (g = 0; g < 4; g++)
            for (sgn = -1; sgn <= 1; sgn += 2) {
                double t = dh * (i + 0.5 + 0.5 * sgn * gx[g]), q[2], qd[2], qdd[2], tau[2];
                swing_spline_eval(n_ctrl, p1, tf_s, t, &q[0], &qd[0], &qdd[0]);
                swing_spline_eval(n_ctrl, p2, tf_s, t, &q[1], &qd[1], &qdd[1]);
                swing_model_inverse(mdl, q, qd, qdd, tau);
                J += 0.5 * dh * 0.5 * gw[g] * (tau[0] * tau[0] + tau[1] * tau[1]);
            }
    return J;
}

/* A case from a generated header: the task file for the model and limits, the header's control
 * points, t_f, ticks and K (in this build's storage, read back as double). Returns 0, or -1
 * (printed) when the task file does not load. */
static inline int sil_case_from_header(sil_case *c, const char *path, const swing_params *p)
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
    if (p->sections & SWING_PARAMS_SEC_STOP) {
        /* the header's planned stop (as stored), so sil_params_make writes it again: a motion
         * that does not end at rest is refused without one */
        const uint32_t ns = p->stop.n_ctrl;
        double rel[6];
        swing_stop_release_state(&c->res, rel);
        swing_stop_task(&c->task, rel, &c->stop_task); /* the model after t_f, tick_hz */
        c->stop_res.n_ctrl = (int)ns;
        for (j = 0; j < 2; j++)
            for (i = 0; i < ns; i++)
                c->stop_res.P[j][i] = SWING_R_TO_DOUBLE(p->traj[2u * n + 1u + (uint32_t)j * ns + i]);
        c->stop_res.ticks_per_seg = p->stop.ticks_per_seg;
        c->stop_res.tf_s = (double)p->stop.ticks_per_seg * (double)(ns - 3u) / (double)p->tick_hz;
        c->stop_res.status = SWING_SQP_CONVERGED;
        c->have_stop = 1;
    }
    return 0;
}

#endif
