/* fuzz_rt_body.c - one number type's half of the runtime fuzz target (fuzz/fuzz_rt.c, issue 10):
 * compiled once per storage with -DSWING_SCALAR_<S> -DFUZZ_RT_ENTRY=fuzz_rt_<s> and linked with
 * that storage's runtime into one object whose only global symbol is the entry (mk/input.mk,
 * "fuzz-rt"). From a valid parameter set, the input mutates fields (raw storage bits, scaled
 * reals, NaN, inf, the integers), recomputes the checksum unless asked not to, runs
 * swing_ctrl_init, and on acceptance steps the controller on hostile measurements (NaN, inf,
 * huge, raw bits, a frozen reading, the reference itself). Asserted (abort: a crash for
 * libFuzzer): init returns only its documented statuses; every step returns a documented status,
 * its torques are finite and within +-tau_max_Nm, the status is also in cmd.status; reference
 * and reset behave. ASan/UBSan catch the rest. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "swing_ctrl.h"
#ifdef FUZZ_RT_TRACE /* a self-check of the harness: what init said, how far the steps went */
#include <stdio.h>
#define TRACE(...) fprintf(stderr, __VA_ARGS__)
#else
#define TRACE(...) ((void)0)
#endif

#ifndef FUZZ_RT_ENTRY
#error "compile with -DFUZZ_RT_ENTRY=fuzz_rt_<storage>"
#endif

int FUZZ_RT_ENTRY(const uint8_t *data, size_t size);

#define NPV 20 /* the reals after traj: model[7], K[8], tau_max[2], err, meas_q, meas_qd */
#define MAX_STEPS 4000

typedef struct rd {
    const uint8_t *p;
    size_t n;
} rd;

static uint32_t take(rd *r, int bytes)
{
    uint32_t v = 0;
    int i;
    for (i = 0; i < bytes; i++) {
        v |= (uint32_t)(r->n ? *r->p : 0u) << (8 * i);
        if (r->n) {
            r->p++;
            r->n--;
        }
    }
    return v;
}

static swing_pval pv(double x)
{
#if SWING_SCALAR_ID == SWING_SCALAR_ID_Q16
    if (!(x < 32767.0 && x > -32767.0)) /* SWING_PVAL is defined only within the range */
        x = x > 0 ? 32767.0 : -32767.0;
#elif SWING_SCALAR_ID == SWING_SCALAR_ID_FLOAT
    if (!(x < 3e38 && x > -3e38))
        x = x > 0 ? 3e38 : -3e38;
#endif
    return SWING_PVAL(x);
}

/* A real from 4 bytes: sign, a 16-bit mantissa and an exponent in [-40, 40] (never beyond the
 * q16 conversion's defined range in that build), or a special value. */
static double real_of(uint32_t b)
{
    double m = (double)(b & 0xFFFFu) / 65536.0, x;
    int e = (int)((b >> 16) & 0x7Fu) - 40, k;
    switch ((b >> 24) & 0x7u) {
    case 0:
        return 0.0;
    case 1:
        return (b >> 27) & 1u ? 1e-30 : 1e-320;
    default:
        break;
    }
    x = m;
    for (k = 0; k < e && k < 40; k++)
        x *= 2.0;
    for (k = 0; k > e && k > -40; k--)
        x *= 0.5;
    if ((b >> 31) & 1u)
        x = -x;
#if SWING_SCALAR_ID == SWING_SCALAR_ID_Q16
    if (x > 32767.0 || x < -32767.0)
        x = x > 0 ? 32767.0 : -32767.0;
#endif
    return x;
}

/* Raw storage bits (any pattern: NaN, inf, denormals in float/double; any int32 in q16). */
static swing_pval raw_of(uint32_t b, uint32_t b2)
{
    swing_pval v;
#if SWING_SCALAR_ID == SWING_SCALAR_ID_DOUBLE
    uint64_t u = ((uint64_t)b2 << 32) | b;
    memcpy(&v, &u, sizeof v);
#else
    (void)b2;
    memcpy(&v, &b, sizeof v);
#endif
    return v;
}

static swing_pval special_of(uint32_t b)
{
    switch (b % 6u) {
#if SWING_SCALAR_ID == SWING_SCALAR_ID_Q16
    case 0: return (swing_pval)INT32_MAX;
    case 1: return (swing_pval)INT32_MIN;
    case 2: return (swing_pval)(-INT32_MAX);
    case 3: return (swing_pval)1;
    case 4: return (swing_pval)-1;
#elif SWING_SCALAR_ID == SWING_SCALAR_ID_FLOAT
    case 0: return raw_of(0x7FC00000u, 0);    /* NaN */
    case 1: return raw_of(0x7F800000u, 0);    /* +inf */
    case 2: return raw_of(0xFF800000u, 0);    /* -inf */
    case 3: return 1e30f;
    case 4: return 1e-40f;                    /* a denormal */
#else
    case 0: return raw_of(0u, 0x7FF80000u);   /* NaN */
    case 1: return raw_of(0u, 0x7FF00000u);   /* +inf */
    case 2: return raw_of(0u, 0xFFF00000u);   /* -inf */
    case 3: return 1e300;
    case 4: return 1e-310;                    /* a denormal */
#endif
    default: return (swing_pval)0;
    }
}

static void fail_if(int bad)
{
    if (bad)
        abort();
}

static int finite_pv(swing_real x)
{
#if SWING_SCALAR_ID == SWING_SCALAR_ID_Q16
    (void)x;
    return 1;
#else
    return x - x == 0;
#endif
}

static swing_real abs_r(swing_real x)
{
    return x < 0 ? -x : x;
}

int FUZZ_RT_ENTRY(const uint8_t *data, size_t size)
{
    static swing_ctrl ctl;
    static swing_params p;
    static swing_pval traj[SWING_PARAMS_MAX_TRAJ];
    swing_pval *blk = &p.model[0];
    rd r;
    uint32_t nops, i, keep_bad_sum = 0, steps;
    int st, j, n = 6;

    r.p = data;
    r.n = size;
    /* a valid start: the shoulder's model and gains, a ramp 0 -> 1.5 rad over 0.3 s at 1 kHz */
    memset(&p, 0, sizeof p);
    memset(traj, 0, sizeof traj);
    p.format = SWING_PARAMS_FORMAT;
    p.n_ctrl = (uint32_t)n;
    p.tick_hz = 1000u;
    p.ticks_per_seg = 100u;
    for (j = 0; j < n; j++) {
        traj[j] = pv(1.5 * j / (n - 1));
        traj[n + j] = pv(-0.5 * j / (n - 1));
    }
    traj[2 * n] = pv(0.3);
    p.traj = traj;
    p.model[0] = pv(0.2075);
    p.model[1] = pv(0.0625);
    p.model[2] = pv(0.04125);
    p.model[3] = pv(3.67875);
    p.model[4] = pv(1.22625);
    p.model[5] = pv(0.0);
    p.model[6] = pv(0.0);
    p.K[0][0] = p.K[1][1] = pv(900.0);
    p.K[0][2] = p.K[1][3] = pv(60.0);
    p.tau_max_Nm[0] = pv(2.0);
    p.tau_max_Nm[1] = pv(2.0);
    p.err_max_rad = pv(0.5);
    p.meas_q_max_rad = pv(100.0);
    p.meas_qd_max_rad_s = pv(100.0);

    nops = take(&r, 1) % 13u;
    for (i = 0; i < nops; i++) {
        uint32_t op = take(&r, 1), a = take(&r, 4);
        uint32_t nn = p.n_ctrl <= SWING_PARAMS_MAX_CTRL ? p.n_ctrl : SWING_PARAMS_MAX_CTRL;
        uint32_t idx = (op >> 4) * 7u + (a >> 8);
        switch (op & 0xFu) {
        case 0: case 1: case 2: /* a real into traj (incl. t_f) or the parameter block */
            idx %= 2u * nn + 1u + NPV;
            if (idx < 2u * nn + 1u)
                traj[idx] = pv(real_of(a));
            else
                blk[idx - (2u * nn + 1u)] = pv(real_of(a));
            break;
        case 3: /* raw bits */
            idx = (op >> 4) % (2u * nn + 1u + NPV);
            if (idx < 2u * nn + 1u)
                traj[idx] = raw_of(a, take(&r, 4));
            else
                blk[idx - (2u * nn + 1u)] = raw_of(a, take(&r, 4));
            break;
        case 4: /* special values */
            idx %= 2u * nn + 1u + NPV;
            if (idx < 2u * nn + 1u)
                traj[idx] = special_of(a);
            else
                blk[idx - (2u * nn + 1u)] = special_of(a);
            break;
        case 5: p.n_ctrl = a % 40u; break;
        case 6: p.tick_hz = (a & 1u) ? a : a % 200000u; break;
        case 7: p.ticks_per_seg = (a & 1u) ? a : a % 70000u; break;
        case 8: p.format = (a & 0xFFu) == 0 ? a : SWING_PARAMS_FORMAT; break;
        case 9: keep_bad_sum = 1; break;
        case 10: /* keep t_f consistent with the clock after changing it (reach deeper) */
            if (p.tick_hz && p.n_ctrl >= 4u && p.n_ctrl <= SWING_PARAMS_MAX_CTRL)
                traj[2u * p.n_ctrl] = pv((double)p.ticks_per_seg * (p.n_ctrl - 3u) / p.tick_hz);
            break;
        case 11: /* format v2: a planned stop after t_f (its points after t_f in traj[], a
                  * model after t_f), valid or mutated by the ops that follow */
            if (p.n_ctrl >= 5u && p.n_ctrl <= SWING_PARAMS_MAX_CTRL) {
                uint32_t ns = 5u + a % 8u, k, base = 2u * p.n_ctrl + 1u;
                p.sections = (a & 0x100u) ? (a >> 9) & 0x7u : SWING_PARAMS_SEC_STOP;
                p.stop.n_ctrl = (a & 0x200u) ? ns + 40u * (a >> 31) : ns;
                p.stop.ticks_per_seg = 1u + (a >> 12) % 200u;
                for (k = 0; k < ns; ++k) {
                    traj[base + k] = traj[p.n_ctrl - 1u];
                    traj[base + ns + k] = traj[2u * p.n_ctrl - 1u];
                }
                if (p.tick_hz)
                    traj[base + 2u * ns] =
                        pv((double)p.stop.ticks_per_seg * (ns - 3u) / p.tick_hz);
                for (k = 0; k < 7u; ++k)
                    p.stop.model[k] = (a & 0x400u) ? pv(real_of(a ^ k)) : blk[k];
            }
            break;
        default: /* scale the whole trajectory */
            for (j = 0; j < 2 * (int)nn; j++)
#if SWING_SCALAR_ID == SWING_SCALAR_ID_Q16
                traj[j] = (swing_pval)((int64_t)traj[j] * (int32_t)(a % 64u) / 8);
#else
                traj[j] = traj[j] * (swing_pval)real_of(a);
#endif
            break;
        }
    }
    p.checksum = swing_params_checksum(&p) ^ keep_bad_sum;

    st = swing_ctrl_init(&ctl, &p);
    TRACE("init %d\n", st);
    fail_if(st != SWING_STATUS_OK && st != SWING_STATUS_EINVAL && st != SWING_STATUS_EFORMAT &&
            st != SWING_STATUS_ERANGE && st != SWING_STATUS_ECHECKSUM &&
            st != SWING_STATUS_ENONFINITE);
    if (st != SWING_STATUS_OK) {
        swing_meas m;
        swing_cmd cmd;
        memset(&m, 0, sizeof m);
        /* a refused set leaves a controller that refuses to step */
        fail_if(swing_ctrl_step(&ctl, &m, &cmd) != SWING_STATUS_EINVAL);
        fail_if(cmd.tau_Nm[0] != 0 || cmd.tau_Nm[1] != 0);
        return 0;
    }
    fail_if(keep_bad_sum != 0); /* a wrong checksum must never be accepted */

    steps = take(&r, 2) % MAX_STEPS;
    for (i = 0; i < steps; i++) {
        swing_meas m;
        swing_cmd cmd;
        swing_real qr[2], qdr[2];
        uint32_t sel = take(&r, 1);
        (void)swing_ctrl_reference(&ctl, i, qr, qdr, 0);
        for (j = 0; j < 2; j++) {
            uint32_t b = r.n ? take(&r, 1) : 0u;
            switch (r.n ? sel & 0x7u : 0u) {
            case 0: case 1: case 2: /* on the reference, with a small offset */
                m.q_rad[j] = qr[j];
                m.qd_rad_s[j] = qdr[j];
#if SWING_SCALAR_ID == SWING_SCALAR_ID_Q16
                m.q_rad[j] += (swing_real)((int32_t)b - 128) * 16;
#else
                m.q_rad[j] += (swing_real)((int)b - 128) * (swing_real)1e-3;
#endif
                break;
            case 3: /* raw bits */
                m.q_rad[j] = raw_of(take(&r, 4), take(&r, 4));
                m.qd_rad_s[j] = raw_of(take(&r, 4), take(&r, 4));
                break;
            case 4: /* specials */
                m.q_rad[j] = special_of(b);
                m.qd_rad_s[j] = special_of(b >> 3);
                break;
            case 5: /* frozen reading */
                m.q_rad[j] = 0;
                m.qd_rad_s[j] = qdr[j];
                break;
            default: /* a real anywhere */
                m.q_rad[j] = pv(real_of(take(&r, 4)));
                m.qd_rad_s[j] = pv(real_of(take(&r, 4)));
                break;
            }
        }
        if ((sel & 0xF8u) == 0xF8u)
            fail_if(swing_ctrl_reset(&ctl) != SWING_STATUS_OK);
        st = swing_ctrl_step(&ctl, &m, &cmd);
        fail_if(st != SWING_STATUS_OK && st != SWING_STATUS_SATURATED &&
                st != SWING_STATUS_DONE && st != SWING_STATUS_EFAULT &&
                st != SWING_STATUS_ETRACKING);
        fail_if(cmd.status != st);
        for (j = 0; j < 2; j++) {
            fail_if(!finite_pv(cmd.tau_Nm[j]));
            fail_if(!(abs_r(cmd.tau_Nm[j]) <= p.tau_max_Nm[j]));
        }
        if (cmd.flags & SWING_CTRL_FLAG_STO)
            fail_if(cmd.tau_Nm[0] != 0 || cmd.tau_Nm[1] != 0);
        TRACE(i + 1 == steps ? "steps %u, last status %d\n" : "", steps, st);
    }
    return 0;
}
