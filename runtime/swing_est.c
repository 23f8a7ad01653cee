/* swing_est.c - the encoder estimator (swing_est.h): counter unwrapping, glitch and stale
 * checks, and a per-joint steady-state Kalman filter in count units that predicts with the
 * controller's commanded acceleration. No malloc, no stdio, bounded loops only. */
#include <stddef.h>
#include "swing_est.h"
#include "swing_arith.h"

/* the tick's helpers are inlined even at -Os (a call costs more than their body on a
 * Cortex-M0+) */
#if defined(__GNUC__)
#define EST_INLINE static inline __attribute__((always_inline))
#else
#define EST_INLINE static inline
#endif

#define SWING_EST_MAGIC 0x53535353u /* "SSSS": initialised */
#define SWING_EST_RUN 0x52525252u   /* "RRRR": initialised and started (a Thumb-2 immediate:
                                       the tick's compare needs no literal load) */
#define SWING_EST_MIN_CPT 32u       /* counts per turn: rad per count < 0.25 (q16: Q0.32 < 2^30) */
#define SWING_EST_MAX_CPT 1048576u  /* 2^20: rad per count keeps >= 15 bits in Q0.32 */
#define SWING_EST_MAX_GLITCH 4096u
#define SWING_EST_ACC_MAX 16384.0   /* the largest commanded acceleration [rad/s^2]: the bound of
                                       swing_ctrl's q16 range proof on every tick value
                                       (SWING_R_TICK_MAX); swing_est_step clips to it */

/* ---- arithmetic that differs between the number types --------------------------------------
 * (kept here, not in swing_scalar.h, until the runtime's private arithmetic header exists)
 * est_count(c)    an integer count c (|c| <= 16384) as a swing_real number of counts
 * est_mulk(a, k)  a * k for a constant 0 <= k < 0.25 stored with 32 fractional bits in q16
 *                 (Q0.32 in the int32: rad per count and dt^2 / rad per count are far below
 *                 the Q16.16 step); |a| <= 16384
 * est_qa(...)     the angle of count position pos (|pos rpc| <= 16384 rad), rpc = rad per
 *                 count (q16: kept exactly in two words, see below)
 * est_half(x)     x / 2 (q16: rounded down; init only)
 * EST_SHR(x, rnd, n)  a state kept times 2^n back to its own scale: q16 (x + rnd) >> n with
 *                 rnd = 2^(n-1) (0 for n = 0), rounded to nearest, ties up; float/double keep
 *                 no scale (n = 0: powers of two are exact there), so x
 * EST_PRED(w, s, rnd, n) the prediction's w + s / 2 (q16: both kept times 2^n, rnd = 2^n)
 * EST_SCALED      1 when the states are kept scaled (q16: finer than the Q16.16 step) */
#if SWING_R_FIXED
/* (a k + 2^31) >> 32 from 16-bit halves (a = ah 2^16 + al, k = kh 2^16 + kl, kh < 2^14, |ah| <=
 * 2^14): ah kh + ((ah kl + al kh + (al kl >> 16) + 2^15) >> 16), every term and the inner sum
 * within 31 bits. Rounded to nearest, ties towards +infinity, like swing_r_mul. */
static inline swing_real est_mulk(swing_real a, swing_real k)
{
    int32_t ah = a >> 16, kh = k >> 16;
    uint32_t al = (uint32_t)a & 0xFFFFu, kl = (uint32_t)k & 0xFFFFu;
    int32_t mid = ah * (int32_t)kl + (int32_t)(al * (uint32_t)kh) + (int32_t)((al * kl) >> 16) +
                  0x8000;
    return ah * kh + (mid >> 16);
}
EST_INLINE swing_real est_count(int32_t c)
{
    return (int32_t)((uint32_t)c << 16);
}
/* x k for a tick factor (swing_est.h swing_est_k): t = floor(x m / 2^16) exactly from two
 * 16x16-bit products (x = xh 2^16 + xl, |xh| <= 2^14 since |x| <= 16384, m < 2^16: |xh m| <
 * 2^30, xl m < 2^32), then the rounding shift (ties up). Error <= 1 lsb + 2^-16 |x k|. */
EST_INLINE swing_real est_kmul(swing_real x, const swing_est_k *k)
{
    int32_t t = (x >> 16) * k->k + (int32_t)((((uint32_t)x & 0xFFFFu) * (uint32_t)k->k) >> 16);
    return (int32_t)((uint32_t)t + k->rnd) >> k->n;
}
/* The innovation's products (|x| <= glitch_counts G): one 32-bit product. x' = x 2^-p rounded
 * (est_pre, p = c->r_pre: |x'| <= 2^16), m < 2^15 (so |x' m| < 2^31), x k = (x' m + rnd) >> n.
 * Error <= 1 lsb + G 2^-16 k + 2^-15 |x k|: the innovation's resolution is G / 2^15 counts. */
EST_INLINE swing_real est_pre(swing_real x, uint32_t p, uint32_t prnd)
{
    return (int32_t)((uint32_t)x + prnd) >> p;
}
EST_INLINE swing_real est_kmul1(swing_real xp, const swing_est_k *k)
{
    return (int32_t)((uint32_t)(xp * k->k) + k->rnd) >> k->n;
}
/* -(x k) (the tick's dq = (L1 - 1) r: k holds 1 - L1, a mantissa is not negative) */
EST_INLINE swing_real est_kmul1_neg(swing_real xp, const swing_est_k *k)
{
    return (int32_t)(0u - (uint32_t)est_kmul1(xp, k));
}
/* x k for a factor that may be >= 1: t shifted left by ln first (ln = 0 below 1) */
EST_INLINE swing_real est_kmul_ln(swing_real x, const swing_est_k *k, uint32_t ln)
{
    int32_t t = (x >> 16) * k->k + (int32_t)((((uint32_t)x & 0xFFFFu) * (uint32_t)k->k) >> 16);
    return (int32_t)(((uint32_t)t << ln) + k->rnd) >> k->n;
}
/* init: the tick factor of v 2^-s (v >= 0; s = 32 for a Q0.32 factor, 16 + n for Q16.16 times
 * 2^-n) for a product whose Q16.16 input is taken times 2^-p (est_kmul: p = 16; est_kmul1: the
 * innovation's pre-shift): the mantissa rounded to mbits bits; *ln its left shift, refused
 * (1) when ln is NULL and one would be needed */
static int est_kmake_p(swing_est_k *k, swing_real x, uint32_t s, uint32_t p, uint32_t mbits,
                       uint32_t *ln)
{
    uint32_t e = 0, v = (uint32_t)x, m = v, sh, top = (1u << mbits) - 1u;
    while (m > top) {
        ++e;
        m = (v >> e) + ((v >> (e - 1u)) & 1u); /* rounded; <= 2^mbits exactly at the top */
    }
    sh = s - e;
    if (ln)
        *ln = 0;
    if (sh < p) {
        if (!ln)
            return 1;
        *ln = p - sh;
        sh = p;
    }
    k->k = (int32_t)m;
    k->n = sh - p;
    k->rnd = k->n ? 1u << (k->n - 1u) : 0u;
    return 0;
}
static int est_kmake(swing_est_k *k, swing_real x, uint32_t s, uint32_t *ln)
{
    return est_kmake_p(k, x, s, 16u, 16u, ln);
}
/* init: the innovation products' pre-shift p for |x| <= g (Q16.16: the least with g 2^-p + 1
 * <= 2^15, at most 4: a resolution of 1/4096 count or finer; with at most 8, 1/256 count, the q16
 * hold of 65536 counts at 10 kHz drifted to 1.39 counts) and their mantissa bits mb (<= 15, the
 * most with (g 2^-p + 1) (2^mb - 1) <= 2^30: the product plus its rounding term fits; 11 bits
 * at glitch_counts 68) */
static uint32_t est_pre_shift(swing_real g, uint32_t *mb)
{
    uint32_t p = 0, xm;
    while (p < 4u && ((uint32_t)g >> p) + 1u > 32768u)
        ++p;
    xm = ((uint32_t)g >> p) + 1u;
    *mb = 15u;
    while (*mb > 1u && (uint64_t)xm * ((1u << *mb) - 1u) > 0x40000000u)
        --*mb;
    return p;
}
static int est_kmake1(swing_est_k *k, swing_real x, uint32_t s, uint32_t p, uint32_t mb)
{
    return est_kmake_p(k, x, s, p, mb, NULL);
}
#define EST_L1K(l1) (SWING_R_ONE - (l1)) /* 1 - L1 in Q16.16 (0 < L1 <= 1) */
/* init: rpc (1 - L1) in Q0.32 (rpc < 2^30 in Q0.32, 1 - L1 < 2^16 in Q16.16: exact to 1 lsb) */
static swing_real est_lq(swing_real rpc, swing_real l1)
{
    return (int32_t)(((uint64_t)(uint32_t)rpc * (uint32_t)(SWING_R_ONE - l1)) >> 16);
}
#define EST_KQD(v, n) (v) /* q16: the shift is est_kmake's s */
/* |x| >= V (the stale rule): q16 stores V - 1 and 2 (V - 1) for the one unsigned compare */
#define EST_GE_V(x, c) ((uint32_t)(x) + (c)->stale_v_m > (c)->stale_v_m2)
static void est_v_bound(swing_est_const *c)
{
    uint32_t v = c->stale_v_m ? c->stale_v_m : 1u; /* at least one lsb */
    c->stale_v_m = v - 1u;
    c->stale_v_m2 = 2u * (v - 1u);
}
/* the count change u mod 2^b (b = min(bits, 16)) as an integer dc and as Q16.16 counts dcq:
 * one shift pair (shift = 32 - b, shift_q = shift - 16) */
#define EST_DCOUNT(u, c, dc, dcq)                                                               \
    do {                                                                                        \
        (dcq) = (int32_t)((u) << (c)->shift) >> (c)->shift_q;                                  \
        (dc) = (dcq) >> 16;                                                                     \
    } while (0)
#define EST_Q32 32u /* est_kmake's s of a Q0.32 factor, of a Q16.16 one */
#define EST_Q16 16u
/* |x| beyond m as the unsigned compare of x + m with 2 m = m2 (m < 2^30) */
#define EST_OUT(x, m, m2) ((uint32_t)(x) + (m) > (m2))
/* The count's angle after a change dc, kept exactly: Q = pos rpc (rpc in Q0.32) as qa_hi =
 * q0 + floor(Q / 2^16), qa_lo = Q mod 2^16, updated with dc rpc = dc rpc_hi 2^16 + dc rpc_lo
 * (|dc| <= G: both products within 2^29); returns q0 + pos rpc / 2^16 rounded to nearest, bit
 * for bit the four-product swing_r_mul_fit(pos, rpc), for two products. */
EST_INLINE swing_real est_qa(swing_est_joint *s, const swing_est_const *c, int32_t dc,
                             int32_t pos)
{
    int32_t t = (int32_t)s->qa_lo + dc * (int32_t)c->rpc_lo;
    int32_t hi = s->qa_hi + dc * (int32_t)c->rpc_hi + (t >> 16);
    uint32_t lo = (uint32_t)t & 0xFFFFu;
    (void)pos;
    s->qa_lo = lo;
    s->qa_hi = hi;
    return (int32_t)((uint32_t)hi + ((lo + 0x8000u) >> 16));
}
/* init: rad per count 2 pi / N in Q0.32 (2 pi 2^29 = 3373259426.3, times 8 / N) */
static swing_real est_rpc(uint32_t n)
{
    return (int32_t)swing_q16_umuldiv(3373259426u, 8u, n, n / 2u);
}
/* init: rad per count * tick_hz in Q16.16 */
static swing_real est_rpc_hz(swing_real rpc, uint32_t hz)
{
    uint32_t v = swing_q16_umuldiv((uint32_t)rpc, hz, 65536u, 32768u);
    return v > (uint32_t)INT32_MAX ? INT32_MAX : (int32_t)v;
}
/* init: dt^2 / rad per count = N / (2 pi hz^2) in Q0.32 (UINT32_MAX-clipped: refused) */
static swing_real est_acc_k(uint32_t n, uint32_t hz)
{
    uint32_t a = swing_q16_umuldiv(683565276u, 1u, hz, hz / 2u); /* 2^32 / (2 pi hz) */
    uint32_t v = swing_q16_umuldiv(a, n, hz, hz / 2u);
    return v > (uint32_t)INT32_MAX ? INT32_MAX : (int32_t)v;
}
/* init: 2 q_max / rad per count, rounded up (UINT32_MAX when it does not fit) */
static uint32_t est_pos_max(swing_real q_max, swing_real rpc)
{
    return swing_q16_umuldiv((uint32_t)q_max, 131072u, (uint32_t)rpc, (uint32_t)rpc - 1u);
}
#define EST_K_LIMIT ((int32_t)0x40000000) /* est_mulk's k < 2^30, i.e. 0.25 */
/* x / 2 rounded down (the tick's s / 2; init: bounds) */
static inline swing_real est_half(swing_real x)
{
    return x >> 1;
}
#define EST_SCALED 1
#define EST_SHR(x, rnd, n) ((int32_t)((uint32_t)(x) + (rnd)) >> (n))
/* the prediction's w + s / 2 from their values kept times 2^n: (2 w + s + 2^n) >> (n + 1), one
 * rounding shift (|2 w + s| <= 2 (w_max + 2 a_max) 2^n <= 16384.0: init's vel_shift rule) */
#define EST_PRED(w, sa, rnd, n)                                                                 \
    ((int32_t)((uint32_t)(w) + (uint32_t)(w) + (uint32_t)(sa) + (rnd)) >> ((n) + 1u))
/* init: a bound x >= 0 kept times 2^n back to its own scale, rounded up */
static swing_real est_unscale_up(swing_real x, uint32_t n)
{
    return (int32_t)(((uint32_t)x + (1u << n) - 1u) >> n);
}
/* init: a gain stored in units of 2^-16 (Q16.16 of 65536 L) is the Q0.32 of L: as it is */
static swing_real est_k16(swing_pval v)
{
    return v;
}
#else
static inline swing_real est_mulk(swing_real a, swing_real k)
{
    return a * k;
}
EST_INLINE swing_real est_count(int32_t c)
{
    return (swing_real)c;
}
EST_INLINE swing_real est_pre(swing_real x, uint32_t p, uint32_t prnd)
{
    (void)p;
    (void)prnd;
    return x;
}
EST_INLINE swing_real est_kmul1(swing_real xp, const swing_est_k *k)
{
    return xp * k->k;
}
static int est_kmake(swing_est_k *k, swing_real v, uint32_t s, uint32_t *ln)
{
    (void)s;
    if (ln)
        *ln = 0;
    k->k = v;
    k->n = k->rnd = 0;
    return 0;
}
#define EST_L1K(l1) ((l1) - SWING_R_ONE)
static swing_real est_lq(swing_real rpc, swing_real l1)
{
    return rpc * (l1 - SWING_R_ONE);
}
static uint32_t est_pre_shift(swing_real g, uint32_t *mb)
{
    (void)g;
    *mb = 0;
    return 0;
}
static int est_kmake1(swing_est_k *k, swing_real x, uint32_t s, uint32_t p, uint32_t mb)
{
    (void)p;
    (void)mb;
    return est_kmake(k, x, s, NULL);
}
#define EST_Q32 0u
#define EST_DCOUNT(u, c, dc, dcq)                                                               \
    do {                                                                                        \
        (dc) = (int32_t)((u) << (c)->shift) >> (c)->shift;                                     \
        (dcq) = (swing_real)(dc);                                                               \
    } while (0)
#define EST_GE_V(x, c) (swing_r_mag(x) >= (c)->stale_v_m)
static void est_v_bound(swing_est_const *c)
{
    (void)c;
}
#define EST_KQD(v, n) (v) /* n = 0 */
#define EST_Q16 0u
#define EST_OUT(x, m, m2) (!(swing_r_mag(x) <= (m)))
static swing_real est_rpc(uint32_t n)
{
    return SWING_R_LIT(6.283185307179586) / (swing_real)n;
}
static swing_real est_rpc_hz(swing_real rpc, uint32_t hz)
{
    return rpc * (swing_real)hz;
}
static swing_real est_acc_k(uint32_t n, uint32_t hz)
{
    return (swing_real)n / (SWING_R_LIT(6.283185307179586) * (swing_real)hz * (swing_real)hz);
}
static uint32_t est_pos_max(swing_real q_max, swing_real rpc)
{
    return swing_r_ceil_u32(SWING_R_LIT(2.0) * q_max / rpc, 0xFFFFFFFFu);
}
#define EST_K_LIMIT SWING_R_LIT(0.25)
static swing_real est_k16(swing_pval v)
{
    return v * SWING_R_LIT(1.52587890625e-05); /* 2^-16: exact */
}
static inline swing_real est_half(swing_real x)
{
    return x * SWING_R_LIT(0.5);
}
#define EST_SCALED 0
#define EST_SHR(x, rnd, n) (x)
#define EST_PRED(w, sa, rnd, n) ((w) + (sa) * SWING_R_LIT(0.5))
static swing_real est_unscale_up(swing_real x, uint32_t n)
{
    (void)n; /* n = 0: nothing is kept scaled */
    return x;
}
#endif

/* init: 0 < L1 <= 1; L2, L3 (2^-16 units) in [0, 16384) */
static int est_gains_ok(const swing_pval L[3])
{
    swing_real k16 = SWING_R_LIT(16384.0);
    return L[0] > SWING_R_ZERO && L[0] <= SWING_R_ONE && L[1] >= SWING_R_ZERO && L[1] < k16 &&
           L[2] >= SWING_R_ZERO && L[2] < k16;
}

/* |x| <= lim as keys (false for NaN) */
static inline int est_le(swing_real x, swing_rmag lim_m)
{
    return swing_r_mag(x) <= lim_m;
}

int swing_est_init(swing_est *est, const swing_params *p)
{
    const swing_params_est *pe;
    swing_est_const *c;
    swing_est_cold *g;
    swing_real lim = SWING_R_TICK_MAX, gb, s, w_max, d_max;
    uint32_t hz, ov = 0, w;
    int j, k;
    if (!est || !p)
        return SWING_STATUS_EINVAL;
    est->s.magic = 0;
    if (!(p->sections & SWING_PARAMS_SEC_EST))
        return SWING_STATUS_EFORMAT;
    pe = &p->est;
    c = &est->c;
    g = &est->g;
    hz = p->tick_hz;
    for (j = 0; j < 2; ++j)
        for (k = 0; k < 3; ++k)
            if (!swing_r_isfinite(pe->L[j][k]) || !swing_r_isfinite(pe->L_hold[j][k]))
                return SWING_STATUS_ENONFINITE;
    if (pe->counts_per_turn < SWING_EST_MIN_CPT || pe->counts_per_turn > SWING_EST_MAX_CPT ||
        pe->counter_bits < 8u || pe->counter_bits > 32u || pe->glitch_counts < 1u ||
        pe->glitch_counts > SWING_EST_MAX_GLITCH ||
        pe->glitch_counts >= (1u << (pe->counter_bits - 2u)) || hz < 1u ||
        hz > SWING_CTRL_MAX_TICK_HZ)
        return SWING_STATUS_ERANGE;
    for (j = 0; j < 2; ++j) {
        /* 0 < L1 <= 1 keeps |dq| <= |r| (the range proof below); L2, L3 in 2^-16 units, in
         * [0, 16384): est_mulk factors below 0.25 */
        if (!est_gains_ok(pe->L[j]) || !est_gains_ok(pe->L_hold[j]))
            return SWING_STATUS_ERANGE;
        g->L[j][0] = pe->L[j][0];
        g->Lh[j][0] = pe->L_hold[j][0];
        for (k = 1; k < 3; ++k) {
            g->L[j][k] = est_k16(pe->L[j][k]);
            g->Lh[j][k] = est_k16(pe->L_hold[j][k]);
        }
    }
    g->glitch = pe->glitch_counts;
    c->shift = 32u - (pe->counter_bits < 16u ? pe->counter_bits : 16u);
    c->shift_q = c->shift - 16u;
    c->rpc = est_rpc(pe->counts_per_turn);
    c->rpc_hi = (uint32_t)c->rpc >> 16; /* q16: its 16-bit halves (est_qa) */
    c->rpc_lo = (uint32_t)c->rpc & 0xFFFFu;
    g->rpc_hz = est_rpc_hz(c->rpc, hz);
    g->acc_k = est_acc_k(pe->counts_per_turn, hz);
    g->acc_max = SWING_R_LIT(SWING_EST_ACC_MAX);
    if (!(g->acc_k < EST_K_LIMIT) || !(g->rpc_hz > SWING_R_ZERO) || !(g->rpc_hz <= lim))
        return SWING_STATUS_ERANGE;
    /* velocity bound: meas_qd_max in counts/tick; the stale rule's V = that / 64 */
    w_max = swing_r_div(p->meas_qd_max_rad_s, g->rpc_hz, &ov);
    c->w_max_m = swing_r_mag(w_max);
    c->stale_v_m = swing_r_mag(swing_r_muldiv(w_max, 1u, 64u, &ov));
    d_max = est_mulk(g->acc_max, g->acc_k); /* bias: as large as the largest command */
    {
        /* the bias state is kept times 2^bias_shift (q16: finer than the Q16.16 step, which a
         * hold's slow gains would round away): the largest shift in [1, 12] with every bias
         * gain L3 2^shift < 0.25 (est_mulk) and d_max 2^shift <= 4096 */
        swing_real kl = EST_K_LIMIT, dl = SWING_R_LIT(4096.0), l3 = SWING_R_ZERO;
        uint32_t n;
        for (j = 0; j < 2; ++j) {
            if (g->L[j][2] > l3)
                l3 = g->L[j][2];
            if (g->Lh[j][2] > l3)
                l3 = g->Lh[j][2];
        }
        kl = est_half(kl);
        dl = est_half(dl);
        if (!(l3 < kl) || !(d_max <= dl))
            return SWING_STATUS_ERANGE;
        for (n = 1u; n < 12u; ++n) {
            if (!(l3 < est_half(kl)) || !(d_max <= est_half(dl)))
                break;
            kl = est_half(kl);
            dl = est_half(dl);
        }
        if (!EST_SCALED)
            n = 0; /* float/double: the scale is a power of two, exact, so none is kept */
        g->bias_shift = (uint16_t)n;
        for (j = 0; j < 2; ++j) /* L3 2^n: exact (powers of two) */
            for (k = 0; k < (int)n; ++k) {
                g->L[j][2] = swing_r_add_fit(g->L[j][2], g->L[j][2]);
                g->Lh[j][2] = swing_r_add_fit(g->Lh[j][2], g->Lh[j][2]);
            }
        for (k = 0; k < (int)n; ++k)
            d_max = swing_r_add_fit(d_max, d_max); /* <= 4096: the bound on the kept bias */
    }
    c->d_max_m = swing_r_mag(d_max);
    {
        /* the velocity w and the tick's s kept times 2^vel_shift (q16: at 10 kHz a 1 rad/s^2
         * acceleration is 0.43 of the Q16.16 step of s in counts/tick^2): the largest shift in
         * [0, bias_shift] with L2 2^shift < 0.25, acc_k 2^shift < 0.25 and (w_max + 2 a_max)
         * 2^shift <= 8192 (a_max = acc_max acc_k, the largest commanded s) */
        swing_real kl = EST_K_LIMIT, wl = SWING_R_LIT(8192.0), l2 = SWING_R_ZERO, a0;
        swing_real wb = swing_r_badd(w_max, swing_r_badd(est_mulk(g->acc_max, g->acc_k),
                                                         est_mulk(g->acc_max, g->acc_k)));
        uint32_t n = 0;
        for (j = 0; j < 2; ++j) {
            if (g->L[j][1] > l2)
                l2 = g->L[j][1];
            if (g->Lh[j][1] > l2)
                l2 = g->Lh[j][1];
        }
        a0 = g->acc_k > l2 ? g->acc_k : l2;
        if (!(wb <= wl))
            return SWING_STATUS_ERANGE;
        while (n < g->bias_shift && a0 < est_half(kl) && wb <= est_half(wl)) {
            kl = est_half(kl);
            wl = est_half(wl);
            ++n;
        }
        c->vel_shift = (uint16_t)n;
        c->bias_n = g->bias_shift - n;
        c->half_rnd = 1u << n;
        c->bias_rnd = c->bias_n ? 1u << (c->bias_n - 1u) : 0u;
        for (k = 0; k < (int)n; ++k) { /* times 2^n: exact (powers of two) */
            g->acc_k = swing_r_add_fit(g->acc_k, g->acc_k);
            for (j = 0; j < 2; ++j) {
                g->L[j][1] = swing_r_add_fit(g->L[j][1], g->L[j][1]);
                g->Lh[j][1] = swing_r_add_fit(g->Lh[j][1], g->Lh[j][1]);
            }
        }
        {
            swing_real wmx = w_max, vv = swing_r_muldiv(w_max, 1u, 64u, &ov);
            for (k = 0; k < (int)n; ++k) {
                wmx = swing_r_add_fit(wmx, wmx);
                vv = swing_r_add_fit(vv, vv);
            }
            c->w_max_m = swing_r_mag(wmx);
            c->stale_v_m = swing_r_mag(vv);
            est_v_bound(c);
        }
    }
    gb = est_count((int32_t)g->glitch);
    c->r_max_m = swing_r_mag(gb);
    c->pos_max = est_pos_max(p->meas_q_max_rad, c->rpc);
    c->pos_max2 = 2u * c->pos_max; /* pos_max <= 2^30 (below) */
    {
        /* the stale window W as swing_ctrl's (the same expression: the same W in every build;
         * a W beyond the range is clipped, not refused) */
        uint32_t ov2 = 0;
        w = swing_r_ceil_u32(swing_r_sub_fit(swing_r_muldiv(swing_r_div(p->err_max_rad,
                                                                        p->meas_qd_max_rad_s,
                                                                        &ov2), 8u * hz, 1u, &ov2),
                                             SWING_R_LIT(0.5)), 65535u);
        c->stale_ticks = w < 2u ? 2u : w;
    }
    /* q16 range proof: every value a tick computes, from the checks the tick makes (|r| <= G,
     * |w| <= w_max, |d| <= d_max, |pos| <= pos_max: each checked before the state takes it, so
     * the state stays in range also after a fault), the inputs' bounds (|qdd_cmd| <= acc_max =
     * 16384: swing_ctrl's own proof for swing_est_tick, the clip for swing_est_step; |q0| <=
     * meas_q_max) and 0 < L1 <= 1, |L2|, |L3| <= 1 (so |dq| <= |r| <= G and |L r| <= G):
     * (d_max here: the bound of the acceleration, D = d_max 2^bias_shift of the kept bias)
     *   s = acc_k qdd + d 2^-shift       <= S = 2 d_max
     *   D + L3' r                        <= D + G
     *   r = c - dq - (2 w + s) / 2       partial sums <= 2 G + w_max + S (c itself may be up to
     *                                    2^15 counts: a difference beyond the int32 wraps to
     *                                    a magnitude > 2^30 and fails |r| <= G)
     *   w + s + L2 r                     <= w_max + S + G
     *   q = qa + rpc dq, qa = q0 + rpc pos   <= 3 meas_q_max + rpc G   (rad)
     * each <= 16384 (half the Q16.16 range, as swing_ctrl's proof). The products: est_kmul's
     * input |x| <= 16384 (qdd_cmd, w), est_kmul1's pre-shifted innovation and mantissa chosen
     * here so that product and rounding term stay <= 2^31, est_qa's c rpc with |c| <= 2 G +
     * w_max + S <= 16384 counts after the r test. Float/double: init refuses the same sets; the
     * tick makes only the checks its est_joint lists. */
    /* S: the unscaled s bound (acc_k and d_max are kept scaled) */
    s = swing_r_badd(est_unscale_up(est_mulk(g->acc_max, g->acc_k), c->vel_shift),
                     est_unscale_up(d_max, g->bias_shift));
    s = swing_r_badd(s, s);
    if (ov || c->pos_max > 0x40000000u || !(w_max <= lim) ||
        !(swing_r_badd(swing_r_badd(gb, gb), swing_r_badd(w_max, s)) <= lim) ||
        !(swing_r_badd(swing_r_badd(w_max, s), gb) <= lim) || !(swing_r_badd(d_max, gb) <= lim) ||
        !(swing_r_badd(swing_r_badd(swing_r_badd(p->meas_q_max_rad, p->meas_q_max_rad),
                                    p->meas_q_max_rad),
                       est_mulk(gb, c->rpc)) <= lim))
        return SWING_STATUS_ERANGE;
    g->q_lim_m = swing_r_mag(p->meas_q_max_rad);
    g->acc_max_m = swing_r_mag(g->acc_max);
    /* the q16 range compares' 2 b (every bound < 2^30 here: each <= 16384.0); float: unused */
    g->acc_max_m2 = 2u * (uint32_t)g->acc_max_m;
    c->r_max_m2 = 2u * (uint32_t)c->r_max_m;
    c->w_max_m2 = 2u * (uint32_t)c->w_max_m;
    c->d_max_m2 = 2u * (uint32_t)c->d_max_m;
    /* the tick's factors (q16: 16-bit mantissas, swing_est.h); all below 1 but qd's */
    {
        uint32_t mb, pp = c->r_pre = est_pre_shift(gb, &mb);
        uint32_t bad = (uint32_t)est_kmake(&c->kacc, g->acc_k, EST_Q32, NULL) |
                       (uint32_t)est_kmake1(&c->krpc, c->rpc, EST_Q32, pp, mb) |
                       (uint32_t)est_kmake(&c->kqd, EST_KQD(g->rpc_hz, c->vel_shift),
                                           EST_Q16 + c->vel_shift, &c->qd_ln);
        for (j = 0; j < 2; ++j) {
            bad |= (uint32_t)est_kmake1(&g->kL[j][0], EST_L1K(g->L[j][0]), EST_Q16, pp, mb);
            bad |= (uint32_t)est_kmake1(&g->kLh[j][0], EST_L1K(g->Lh[j][0]), EST_Q16, pp, mb);
            bad |= (uint32_t)est_kmake1(&g->kL[j][3], est_lq(c->rpc, g->L[j][0]), EST_Q32, pp, mb);
            bad |= (uint32_t)est_kmake1(&g->kLh[j][3], est_lq(c->rpc, g->Lh[j][0]), EST_Q32, pp,
                                        mb);
            for (k = 1; k < 3; ++k) {
                bad |= (uint32_t)est_kmake1(&g->kL[j][k], g->L[j][k], EST_Q32, pp, mb);
                bad |= (uint32_t)est_kmake1(&g->kLh[j][k], g->Lh[j][k], EST_Q32, pp, mb);
            }
        }
        c->r_prnd = pp ? 1u << (pp - 1u) : 0u;
        if (bad)
            return SWING_STATUS_ERANGE; /* not reached: each factor is checked below 0.25 / 1 */
    }
    g->p = p;
    est->s.magic = SWING_EST_MAGIC;
    return SWING_STATUS_OK;
}

int swing_est_start(swing_est *est, const uint32_t counts[2], const swing_real q_rad[2])
{
    int j;
    if (!est || (est->s.magic != SWING_EST_MAGIC && est->s.magic != SWING_EST_RUN) || !counts ||
        !q_rad)
        return SWING_STATUS_EINVAL;
    for (j = 0; j < 2; ++j)
        if (!est_le(q_rad[j], est->g.q_lim_m))
            return SWING_STATUS_ERANGE;
    for (j = 0; j < 2; ++j) {
        swing_est_joint *s = &est->s.j[j];
        s->last = counts[j];
        s->pos = 0;
        s->q0 = q_rad[j];
        s->dq = s->w = s->d = SWING_R_ZERO;
        s->qa = s->qa_hi = q_rad[j];
        s->qa_lo = 0;
        s->still_n = 0;
        s->still_w = SWING_R_ZERO;
    }
    est->s.faults = 0;
    est->s.magic = SWING_EST_RUN;
    return SWING_STATUS_OK;
}

/* a commanded acceleration beyond +-acc_max (or NaN: no prediction from it) */
#if defined(__GNUC__)
__attribute__((noinline))
#endif
static swing_real est_acc_clip(const swing_est_cold *g, swing_real a)
{
    if (a > SWING_R_ZERO)
        return g->acc_max;
    if (a < SWING_R_ZERO)
        return swing_r_sub_fit(SWING_R_ZERO, g->acc_max);
    return SWING_R_ZERO;
}

#if defined(__GNUC__)
#define SWING_EST_TICK static inline __attribute__((always_inline))
#define EST_RESTRICT __restrict__
#else
#define SWING_EST_TICK static inline
#define EST_RESTRICT
#endif

#if SWING_R_FIXED
/* One joint's tick (swing_est_step): the equations of swing_est.h. Returns SWING_EST_FAULT_*
 * bits; on a fault the joint's state is left part-updated (the fault latches, start resets).
 * The order of the work is the cost's: everything a moving joint needs inline, the count
 * position's angle and the stale rule's reset only on a tick whose count changed. */
SWING_EST_TICK uint32_t est_joint(const swing_est_const *EST_RESTRICT c,
                                  swing_est_joint *EST_RESTRICT s,
                                  const swing_est_k *EST_RESTRICT L, uint32_t count, swing_real a,
                                  swing_real *EST_RESTRICT q, swing_real *EST_RESTRICT qd)
{
    /* the count change mod 2^min(bits, 16) as a signed number (the wrap of the counter; a
     * wider counter is taken mod 2^16: 2^16 divides its 2^bits, and a change of 2^15 or more
     * in one tick is a glitch either way), dcq as a swing_real number of counts */
    int32_t dc;
    swing_real dcq, sa, r, rp, w, d, dq, dqk;
    EST_DCOUNT(count - s->last, c, dc, dcq);
    s->last = count; /* here (only on a change, as float's, costs the M0+ +5 per tick) */
    /* s (times 2^vel_shift): the commanded acceleration and the bias in counts/tick^2 */
    sa = swing_r_add_fit(est_kmul(a, &c->kacc), EST_SHR(s->d, c->bias_rnd, c->bias_n));
    /* innovation: the new count against the prediction (offset from the old count) */
    r = swing_r_sub_fit(swing_r_sub_fit(dcq, s->dq), EST_PRED(s->w, sa, c->half_rnd, c->vel_shift));
    /* the glitch test, one compare: the count more than glitch_counts from the prediction
     * (q16: |dcq| <= 2^31 and |dq + prediction| <= 2^29, so a difference the int32 cannot
     * hold wraps to a magnitude above 2^30, far beyond the bound) */
    if (EST_OUT(r, c->r_max_m, c->r_max_m2))
        return SWING_EST_FAULT_GLITCH;
    rp = est_pre(r, c->r_pre, c->r_prnd);
    dq = est_kmul1_neg(rp, &L[0]); /* L1 r - r */
    w = swing_r_add_fit(swing_r_add_fit(s->w, sa), est_kmul1(rp, &L[1]));
    d = swing_r_add_fit(s->d, est_kmul1(rp, &L[2]));
    if (EST_OUT(w, c->w_max_m, c->w_max_m2) || EST_OUT(d, c->d_max_m, c->d_max_m2))
        return SWING_EST_FAULT_RANGE;
    s->dq = dq;
    s->w = w;
    s->d = d;
    *qd = est_kmul_ln(w, &c->kqd, c->qd_ln);
    dqk = est_kmul1_neg(rp, &L[3]); /* rad per count dq = rpc (L1 - 1) r */
    if (dc != 0) {
        /* the count moved: the count position (|pos| <= pos_max: one unsigned compare), its
         * angle and the stale rule's reset */
        int32_t pos = (int32_t)((uint32_t)s->pos + (uint32_t)dc);
        swing_real qa;
        if ((uint32_t)pos + c->pos_max > c->pos_max2)
            return SWING_EST_FAULT_RANGE; /* before the angle: the q16 proof's |pos| bound */
        qa = est_qa(s, c, dc, pos);
        s->pos = pos;
        s->qa = qa;
        s->still_n = 0;
        s->still_w = w;
        *q = swing_r_add_fit(qa, dqk);
        return 0u;
    }
    *q = swing_r_add_fit(s->qa, dqk);
    {
        /* the stale rule on counts (swing_est.h): W ticks without a change after |w| reached V
         * since the count last changed. In W ticks at V a joint moves err_max / 8 (40 counts
         * of a 4096-count encoder at the shipped limits); stopping within one count from V
         * needs V^2 / (2 rad_per_count), 800 rad/s^2 there. */
        uint32_t n = s->still_n;
        if (n < c->stale_ticks)
            s->still_n = ++n;
        if (EST_GE_V(w, c))
            s->still_w = w; /* once |still_w| >= V it stays so until the count changes */
        return (n >= c->stale_ticks && EST_GE_V(s->still_w, c)) ? SWING_EST_FAULT_STALE : 0u;
    }
}
#else
/* One joint's tick, float / double: the equations of swing_est.h with the checks this number
 * type needs for q16's safety behaviour: the glitch test (which also catches every NaN / inf)
 * and the stale rule. q16's checks of |w|, |d| and |pos| are not made: they keep q16's sums
 * within Q16.16 (its range proof), and float / double have nothing there to overflow:
 *  - non-finite: a NaN / inf in a state (dq, w, d) or in a reaches r on this tick (r = c - dq -
 *    (w + s / 2), s = acc_k a + d; inf - inf is NaN), and the compare of r's key with
 *    glitch_counts' fails for NaN and inf (swing_r_mag orders them above every finite value);
 *    the state takes nothing before it. After it |r| <= G and |c| <= 2^15, so |dq + w + s / 2|
 *    <= 2^15 + G, and the new states are sums of finite terms (w + s overflows only if |s / 2|
 *    alone is beyond the largest finite value).
 *  - |w| > w_max (q16: RANGE) is |qd| > meas_qd_max_rad_s (qd = rpc f w, w_max = meas_qd_max /
 *    (rpc f)), a reading swing_ctrl_step refuses itself (EFAULT, zero torque). The bias d acts
 *    only through the prediction: on the next w (that check) and on r (GLITCH).
 *  - |pos| > pos_max (q16: RANGE, pos_max = 2 meas_q_max / rpc): |q| = |q0 + rpc (pos + dq)|
 *    is beyond meas_q_max_rad (|q0| <= meas_q_max, |dq| < G) before |pos| exceeds pos_max + G,
 *    a reading swing_ctrl_step refuses. pos (uint32 arithmetic, |c| <= 2^15 a tick) wraps only
 *    at 2^31 counts; (float) pos is exact to 2^24.
 * So float / double never set SWING_EST_FAULT_RANGE; GLITCH and STALE are q16's. The arithmetic
 * is the shared tick's, operation for operation (the same output bits). */
SWING_EST_TICK uint32_t est_joint(swing_est_joint *EST_RESTRICT s,
                                  const swing_est_k *EST_RESTRICT L, uint32_t count, swing_real a,
                                  uint32_t shift, swing_real kacc, swing_rmag g, swing_real kqd,
                                  swing_real rpc, uint32_t wst, swing_rmag v,
                                  swing_real *EST_RESTRICT q, swing_real *EST_RESTRICT qd)
{
    int32_t dc = (int32_t)((count - s->last) << shift) >> shift;
    swing_real sa = a * kacc + s->d;
    swing_real r = ((swing_real)dc - s->dq) - (s->w + sa * SWING_R_LIT(0.5));
    swing_real w, dqk;
    if (!(swing_r_mag(r) <= g))
        return SWING_EST_FAULT_GLITCH; /* also NaN / inf */
    w = (s->w + sa) + r * L[1].k;
    s->dq = r * L[0].k;
    s->w = w;
    s->d = s->d + r * L[2].k;
    *qd = w * kqd;
    dqk = r * L[3].k; /* rad per count dq: rpc (L1 - 1) r */
    if (dc != 0) {
        int32_t pos = (int32_t)((uint32_t)s->pos + (uint32_t)dc);
        swing_real qa = s->q0 + (swing_real)pos * rpc;
        s->last = count; /* only here: dc = 0 is the same reading mod 2^min(bits, 16) */
        s->pos = pos;
        s->qa = qa;
        s->still_n = 0;
        s->still_w = w;
        *q = qa + dqk;
        return 0u;
    }
    *q = s->qa + dqk;
    {
        /* the stale rule as q16's (the order of the tests is the cost's) */
        uint32_t n = s->still_n;
        if (swing_r_mag(w) >= v)
            s->still_w = w;
        if (n < wst) {
            s->still_n = ++n;
            if (n < wst)
                return 0u;
        }
        return swing_r_mag(s->still_w) >= v ? SWING_EST_FAULT_STALE : 0u;
    }
}
#endif

/* a latched fault: the position is no longer known, a reading swing_ctrl_step refuses
 * (EFAULT, and zero torque since q is not sane). Out of line. */
#if defined(__GNUC__)
__attribute__((noinline))
#endif
static int est_fail(swing_est *est, uint32_t bad, swing_meas *meas)
{
    est->s.faults |= bad;
    meas->q_rad[0] = meas->q_rad[1] = swing_r_unseen();
    meas->qd_rad_s[0] = meas->qd_rad_s[1] = swing_r_unseen();
    return SWING_STATUS_EFAULT;
}

/* The tick proper (swing_est_step, swing_est_tick): |qdd_cmd| <= acc_max, which swing_est_step
 * makes sure of and the controller's own range proof gives swing_est_tick's ctl->s.qdd_cmd
 * (swing_ctrl_init: every value its tick computes <= SWING_R_TICK_MAX). Out of line: both
 * entries tail-call it. */
#if SWING_R_FIXED
#if defined(__GNUC__)
__attribute__((noinline))
#endif
static int est_core(swing_est *est, const uint32_t counts[2], const swing_real qdd_cmd_rad_s2[2],
                    uint32_t ctrl_flags, swing_meas *meas)
#else
/* float / double: also inlined into swing_est_tick's usual path (est_core below for the rest) */
SWING_EST_TICK int est_run(swing_est *est, const uint32_t counts[2],
                           const swing_real qdd_cmd_rad_s2[2], uint32_t ctrl_flags,
                           swing_meas *meas)
#endif
{
    const swing_est_const *c;
    const swing_est_cold *g;
    const swing_est_k(*L)[4];
    uint32_t bad;
    if (!est || est->s.magic != SWING_EST_RUN || !counts || !meas)
        return SWING_STATUS_EINVAL;
    c = &est->c;
    g = &est->g;
    L = (ctrl_flags & SWING_CTRL_FLAG_DONE) ? g->kLh : g->kL; /* the hold's own (slower) gains */
#if SWING_R_FIXED
    bad = est_joint(c, &est->s.j[0], L[0], counts[0], qdd_cmd_rad_s2[0], &meas->q_rad[0],
                    &meas->qd_rad_s[0]);
    bad |= est_joint(c, &est->s.j[1], L[1], counts[1], qdd_cmd_rad_s2[1], &meas->q_rad[1],
                     &meas->qd_rad_s[1]);
#else
    {
        /* the constants once for both joints */
        uint32_t shift = c->shift, wst = c->stale_ticks;
        swing_real kacc = c->kacc.k, kqd = c->kqd.k, rpc = c->rpc;
        swing_rmag gm = c->r_max_m, v = c->stale_v_m;
        bad = est_joint(&est->s.j[0], L[0], counts[0], qdd_cmd_rad_s2[0], shift, kacc, gm, kqd,
                        rpc, wst, v, &meas->q_rad[0], &meas->qd_rad_s[0]);
        bad |= est_joint(&est->s.j[1], L[1], counts[1], qdd_cmd_rad_s2[1], shift, kacc, gm, kqd,
                         rpc, wst, v, &meas->q_rad[1], &meas->qd_rad_s[1]);
    }
#endif
    if (bad | est->s.faults)
        return est_fail(est, bad, meas);
    return SWING_STATUS_OK;
}
#if !SWING_R_FIXED
#if defined(__GNUC__)
__attribute__((noinline))
#endif
static int est_core(swing_est *est, const uint32_t counts[2], const swing_real qdd_cmd_rad_s2[2],
                    uint32_t ctrl_flags, swing_meas *meas)
{
    return est_run(est, counts, qdd_cmd_rad_s2, ctrl_flags, meas);
}
#endif

int swing_est_step(swing_est *est, const uint32_t counts[2], const swing_real qdd_cmd_rad_s2[2],
                   uint32_t ctrl_flags, swing_meas *meas)
{
    swing_real a[2];
    int j;
    if (!est || est->s.magic != SWING_EST_RUN || !qdd_cmd_rad_s2)
        return SWING_STATUS_EINVAL;
    for (j = 0; j < 2; ++j) {
        a[j] = qdd_cmd_rad_s2[j];
        if (EST_OUT(a[j], est->g.acc_max_m, est->g.acc_max_m2))
            a[j] = est_acc_clip(&est->g, a[j]);
    }
    return est_core(est, counts, a, ctrl_flags, meas);
}

/* A tick whose command was clipped or zeroed (last->flags has SATURATED or SAFE): the
 * acceleration the model gives the applied torque, a = v + M(q)^-1 (tau_applied - tau_law), M
 * at the estimate's q2 (the last tick's, from the state: report eq. A.6), then swing_est_step.
 * Saturating arithmetic; out of line: only on such ticks. */
#if defined(__GNUC__)
__attribute__((noinline))
#endif
static int est_tick_clipped(swing_est *est, const uint32_t counts[2], const swing_ctrl *ctl,
                            const swing_cmd *last, uint32_t flags, swing_meas *meas)
{
    swing_real a[2], s2, c2, m11, m12, det, q2, d0, d1;
    const swing_est_joint *j2 = &est->s.j[1];
    const swing_pval *m;
    uint32_t ov = 0;
    a[0] = ctl->s.qdd_cmd[0];
    a[1] = ctl->s.qdd_cmd[1];
    if (est->s.magic != SWING_EST_RUN ||
        (swing_r_same(last->tau_Nm[0], ctl->s.tau_law[0]) &&
         swing_r_same(last->tau_Nm[1], ctl->s.tau_law[1])))
        return swing_est_step(est, counts, a, flags, meas);
    /* the controller's model of the tick that made last (the one after t_f past it, format
     * v2); its own parameter set's if ctl was never initialised. The clock has moved on since:
     * at the first piece after t_f with r = 0, last was the motion's. */
    m = ctl->s.cur.model ? ctl->s.cur.model : est->g.p->model;
    if (ctl->s.cur.model && ctl->c.p && ctl->s.seg == ctl->c.n_seg && ctl->s.r == 0u)
        m = ctl->c.p->model;
    d0 = swing_r_sub(last->tau_Nm[0], ctl->s.tau_law[0], &ov);
    d1 = swing_r_sub(last->tau_Nm[1], ctl->s.tau_law[1], &ov);
    /* q2 as the last tick's output (the same expression as est_joint's) */
    q2 = swing_r_add_fit(j2->qa, est_kmul1(est_pre(j2->dq, est->c.r_pre, est->c.r_prnd),
                                           &est->c.krpc));
    swing_r_sincos(q2, &s2, &c2);
    m12 = swing_r_add(m[2], swing_r_mul(m[1], c2, &ov), &ov);
    m11 = swing_r_add(m[0], swing_r_mul(swing_r_add(m[1], m[1], &ov), c2, &ov), &ov);
    det = swing_r_sub(swing_r_mul(m11, m[2], &ov), swing_r_mul(m12, m12, &ov), &ov);
    if (det > SWING_R_ZERO) {
        /* M^-1 = [delta -M12; -M12 M11] / det, one division (q16: 1 / det <= 1 / det_min of
         * the positive-definite M, Q16.16 step relative 1.5e-5 / (1 / det)) */
        det = swing_r_div(SWING_R_ONE, det, &ov);
        a[0] = swing_r_add(a[0], swing_r_mul(swing_r_sub(swing_r_mul(m[2], d0, &ov),
                                                         swing_r_mul(m12, d1, &ov), &ov),
                                             det, &ov),
                           &ov);
        a[1] = swing_r_add(a[1], swing_r_mul(swing_r_sub(swing_r_mul(m11, d1, &ov),
                                                         swing_r_mul(m12, d0, &ov), &ov),
                                             det, &ov),
                           &ov);
    }
    return swing_est_step(est, counts, a, flags, meas);
}

static const swing_real est_zero2[2] = {SWING_R_ZERO, SWING_R_ZERO};

int swing_est_tick(swing_est *est, const uint32_t counts[2], const swing_ctrl *ctl,
                   const swing_cmd *last, swing_meas *meas)
{
    uint32_t flags;
    if (!ctl || !last)
        return est_core(est, counts, est_zero2, 0u, meas);
    /* the hold gains in the final hold only: DONE starts at t_f, which with a planned stop
     * (format v2) is the stop's first tick, a motion like any other (the slow hold filter lags
     * it when the plant is not the model: the 34 mismatch draws of rt_sil_enc faulted in the
     * throw's stop with it). ctl's clock is at this tick's piece; len 0 is the final hold. */
    flags = ctl->s.cur.len ? last->flags & ~SWING_CTRL_FLAG_DONE : last->flags;
    /* only a clipped or zeroed command differs from the law's (swing_ctrl_step sets SATURATED
     * on a clip, SAFE on every zeroed command) */
    if (flags & (SWING_CTRL_FLAG_SATURATED | SWING_CTRL_FLAG_SAFE))
        return est_tick_clipped(est, counts, ctl, last, flags, meas);
#if SWING_R_FIXED
    return est_core(est, counts, ctl->s.qdd_cmd, flags, meas);
#else
    return est_run(est, counts, ctl->s.qdd_cmd, flags, meas); /* inline: the usual tick */
#endif
}
