/* swing_arith.h - the runtime's private arithmetic (not installed, not for callers): the tick
 * and init operations for the number type swing_scalar.h picked, the inlining macros and the
 * FNV-1a hashing of the checksum. Only runtime/ (and the tests, built with -Iruntime) include
 * it; a file that includes swing_ctrl.h sees none of it. */
#ifndef SWING_ARITH_H
#define SWING_ARITH_H

#include <stdint.h>
#include "swing_scalar.h"

/* Helpers the tick must not call out of line (a call costs more than their body). */
#if defined(__GNUC__)
#define SWING_SCALAR_INLINE static inline __attribute__((always_inline))
#else
#define SWING_SCALAR_INLINE static inline
#endif
/* Init-only helpers that are a few instructions but used many times: one out-of-line copy
 * (smaller flash on a Cortex-M0+; init is not timed). */
#if defined(__GNUC__)
#define SWING_SCALAR_COLD static __attribute__((noinline, unused))
#else
#define SWING_SCALAR_COLD static inline
#endif

/* ---- Arithmetic for the runtime -------------------------------------------------------------
 * The saturating helpers (swing_r_add, _sub, _mul, init's swing_r_muldiv, _div) take
 * `uint32_t *ov`: in the q16 build it is incremented once per saturation (a sum, product or
 * conversion that left the Q16.16 range and was clipped); the float and double builds never
 * touch it. Helpers marked "init" are not used on the per-tick path; the tick uses the
 * unchecked "_fit" helpers below, under the range proof of swing_ctrl_init.
 * q16 products go through (a*b + 2^15) >> 16, i.e. rounded to nearest, ties towards
 * +infinity, then saturated. sin/cos results are Q16.16 in [-1, 1]; angles enter them as
 * Q16.16 radians and are turned into a Q0.32 fraction of a turn (wraps exactly modulo 2 pi).
 * Right shifts of negative values are arithmetic (gcc, clang and arm-none-eabi-gcc all
 * guarantee it). */

/* Sine and cosine of a Q16.16 angle [rad], results Q16.16. Quarter-wave table of 128 entries
 * with linear interpolation (runtime/swing_scalar.c). Worst-case error against libm for the
 * exact value of the Q16.16 input: 1.55 lsb (2.4e-5) + 7e-10 |x|, i.e. 1.55 lsb for any angle
 * the runtime sees (measured 1.50 lsb over [-4 pi, 4 pi] by tests/rt_scalar.c).
 * Integer only, declared in every build (the q16 one uses it); any int32_t input is valid (the angle wraps exactly). */
void swing_q16_sincos(int32_t x_rad, int32_t *s, int32_t *c);

/* init (q16): floor((a b + r) / den) for den > 0, or UINT32_MAX when the quotient does not fit
 * 32 bits. The 64-bit product from four 16 x 16 products, the division by 32 shift-subtract
 * steps: no 64-bit multiply or divide, so no libgcc helper on a Cortex-M0+ (runtime/swing_scalar.c).
 * Integer only, declared in every build; only the q16 build's init uses it. */
uint32_t swing_q16_umuldiv(uint32_t a, uint32_t b, uint32_t den, uint32_t r);

#if defined(SWING_SCALAR_DOUBLE) || defined(SWING_SCALAR_FLOAT)

#if defined(SWING_SCALAR_DOUBLE)
#include <math.h>
/* Host reference build: libm sin/cos (the double runtime is not meant for an MCU). */
static inline void swing_r_sincos(swing_real x, swing_real *s, swing_real *c)
{
    *s = sin(x);
    *c = cos(x);
}
#define SWING_R_SINCOS_MAX HUGE_VAL /* any finite angle */
#else
/* Single-precision sin and cos without libm (Cody-Waite reduction to [-pi/4, pi/4] by the
 * quadrant n = round(2x/pi) with pi/2 = 1.5703125 (n * it is exact for |n| < 2^16) + the rest
 * rounded to float (its error 3e-11 |n| is far below the bound), Cephes sinf/cosf polynomials).
 * n comes from adding 1.5 2^23 (the sum is rounded to an integer, ties to even; its low bits
 * are n mod 4), the quadrant is an exact rotation by a 4-entry table: no branch, no float-to-int
 * conversion. Error <= 2e-7 + |x| * 1e-7 for |x| <= 1000 (tests/rt_scalar.c measures it); the
 * runtime only passes angles bounded by meas_q_max_rad (|x| < 2^21 keeps n exact). */
static const float swing_r_quarter[4][2] = {{1.0f, 0.0f}, {0.0f, 1.0f}, {-1.0f, 0.0f},
                                            {0.0f, -1.0f}}; /* (cos, sin)(n pi/2) */
SWING_SCALAR_INLINE void swing_r_sincos(swing_real x, swing_real *s, swing_real *c)
{
    union {
        float f;
        uint32_t u;
    } t;
    const float *rq;
    float nf, r, z, sr, cr;
    t.f = x * 0.636619772f + 12582912.0f;
    nf = t.f - 12582912.0f;
    r = (x - nf * 1.5703125f) - nf * 4.8382679e-4f;
    z = r * r;
    sr = ((-1.9515295891e-4f * z + 8.3321608736e-3f) * z - 1.6666654611e-1f) * z * r + r;
    cr = ((2.443315711809948e-5f * z - 1.388731625493765e-3f) * z + 4.166664568298827e-2f) * z * z
         - 0.5f * z + 1.0f;
    /* quadrant n: (s, c) = (sr, cr), (cr, -sr), (-sr, -cr), (-cr, sr), i.e. a rotation by
     * (cos, sin)(n pi/2): products by 0 and +-1 and sums with 0 are exact, and one table
     * load pair replaces the select-and-flip integer code (fewer instructions on the M4F) */
    rq = swing_r_quarter[t.u & 3u];
    *s = sr * rq[0] + cr * rq[1];
    *c = cr * rq[0] - sr * rq[1];
}
/* the largest |angle| the bound above is proven (measured) for: init refuses a larger
 * meas_q_max_rad (tests/rt_scalar.c sweeps [-1000, 1000]) */
#define SWING_R_SINCOS_MAX 1000.0f
#endif

/* A tick helper the tick calls twice (once per joint): inlined where its arithmetic is a few
 * instructions (float, double); one out-of-line copy in q16, where it is mostly calls to the
 * product helpers anyway (saves flash on a Cortex-M0+ for ~10 instructions of call). */
#define SWING_SCALAR_TICK2 SWING_SCALAR_INLINE

static inline swing_real swing_r_add(swing_real a, swing_real b, uint32_t *ov)
{
    (void)ov;
    return a + b;
}
static inline swing_real swing_r_sub(swing_real a, swing_real b, uint32_t *ov)
{
    (void)ov;
    return a - b;
}
static inline swing_real swing_r_mul(swing_real a, swing_real b, uint32_t *ov)
{
    (void)ov;
    return a * b;
}
/* The spline parameter u in [0, 1] (swing_u_at): a swing_real here; SWING_U_ONE is u = 1. */
typedef swing_real swing_u;
#define SWING_U_ONE SWING_R_ONE
/* c * u with u in [0, 1] (the spline parameter). */
static inline swing_real swing_r_mulu(swing_real c, swing_u u)
{
    return c * u;
}
/* init: a * num / den, den > 0. */
static inline swing_real swing_r_muldiv(swing_real a, uint32_t num, uint32_t den, uint32_t *ov)
{
    (void)ov;
    return a * (swing_real)num / (swing_real)den;
}
/* init: a / b, b > 0. */
static inline swing_real swing_r_div(swing_real a, swing_real b, uint32_t *ov)
{
    (void)ov;
    return a / b;
}
/* init, range proof: sum and product of bounds (values >= 0). Plain operations here. */
static inline swing_real swing_r_badd(swing_real a, swing_real b)
{
    return a + b;
}
static inline swing_real swing_r_bmul(swing_real a, swing_real b)
{
    return a * b;
}
/* init: the resolution of stored values of magnitude <= m (m >= 0), for the planned stop's
 * continuity check (swing_ctrl_init): a bound on one stored value's rounding and on the
 * evaluation's, 8 units in the last place at m (float sums of points up to 8 m round at that
 * size), and never below the producer's own tolerance, 1e-9 (1 + m) (swing_header.h,
 * SWING_HEADER_STOP_CONT_TOL): (1 + m) 2^-29 in double, (1 + m) 2^-20 in float. */
#if defined(SWING_SCALAR_DOUBLE)
#define SWING_R_RES_REL 1.862645149230957e-09 /* 2^-29 */
#else
#define SWING_R_RES_REL 9.5367431640625e-07f /* 2^-20 */
#endif
static inline swing_real swing_r_res(swing_real m)
{
    return (SWING_R_ONE + m) * SWING_R_RES_REL;
}
/* init: smallest integer >= a (a >= 0), clipped to [0, lim]. */
static inline uint32_t swing_r_ceil_u32(swing_real a, uint32_t lim)
{
    uint32_t n;
    if (!(a >= SWING_R_ZERO))
        return 0;
    if (a >= (swing_real)lim)
        return lim;
    n = (uint32_t)a;
    return ((swing_real)n < a) ? n + 1u : n;
}
static inline swing_real swing_r_abs(swing_real a)
{
    return a < SWING_R_ZERO ? -a : a;
}
/* 0 for NaN and +-infinity (no libm: inf - inf and NaN - NaN are NaN). */
static inline int swing_r_isfinite(swing_real a)
{
    swing_real z = a - a;
    return z == z;
}
static inline swing_uinv swing_uinv_make(uint32_t n_ticks)
{
    return SWING_R_ONE / (swing_real)n_ticks;
}
/* u = r / N for 0 <= r <= N. */
static inline swing_u swing_u_at(uint32_t r, swing_uinv inv)
{
    return (swing_real)r * inv;
}

/* ---- tick arithmetic: the caller has proved the result fits (swing_ctrl_init's range check),
 * so nothing saturates and nothing is counted. Plain float/double operations here. */
#define SWING_R_TICK_MAX SWING_R_LIT(1e30) /* largest magnitude init lets a tick value reach */
/* Float and double run no range-proof program: swing_ctrl_init refuses a set with a stored
 * model constant, gain, control point or sensor bound beyond SWING_R_STORE_MAX (2^20 float,
 * 2^30 double), which keeps every tick value far below the type's overflow (the argument is at
 * swing_ctrl_bounded, swing_ctrl.c; docs/runtime.md, "q16 sheet"). */
#define SWING_R_RANGE_PROOF 0
#if defined(SWING_SCALAR_DOUBLE)
#define SWING_R_STORE_MAX 1073741824.0 /* 2^30 */
#else
#define SWING_R_STORE_MAX 1048576.0f /* 2^20 */
#endif
static inline swing_real swing_r_add_fit(swing_real a, swing_real b)
{
    return a + b;
}
static inline swing_real swing_r_sub_fit(swing_real a, swing_real b)
{
    return a - b;
}
static inline swing_real swing_r_mul_fit(swing_real a, swing_real b)
{
    return a * b;
}
/* a * n for a small integer n (2, 3, 6) */
static inline swing_real swing_r_scale_fit(swing_real a, int32_t n)
{
    return a * (swing_real)n;
}
/* a / 6, rounded */
static inline swing_real swing_r_div6_fit(swing_real a)
{
    return a * SWING_R_LIT(0.16666666666666666);
}
/* swing_rmag: a key that orders |x| (x <= y in key order iff |x| <= |y|), cheap to compare.
 * NaN keys above every other (so "key <= limit key" is false for NaN and +-inf).
 * SWING_R_MAG_NEVER is a key no finite value reaches; swing_r_unseen() a value no reading that
 * passes the limit checks equals (the stale rule's "no previous reading").
 * float: the bit pattern shifted left by one (drops the sign; on a Cortex-M the shift folds
 * into the compare: one integer instruction, no FPU status transfer); double: |x|. */
#if defined(SWING_SCALAR_DOUBLE)
#define SWING_R_MAG_NEVER HUGE_VAL
static inline swing_rmag swing_r_mag(swing_real x)
{
    return x < 0.0 ? -x : x;
}
static inline swing_real swing_r_of_mag(swing_rmag m)
{
    return m;
}
static inline swing_real swing_r_unseen(void)
{
    return (double)NAN; /* equal to nothing */
}
/* 1 when a and b are the same reading (bit-identical; the stale-sensor check). */
static inline int swing_r_same(swing_real a, swing_real b)
{
    return a == b;
}
/* x clipped to +-lim (lim >= 0, lim_m = its key); NaN -> 0; *sat = 1 when changed. */
static inline swing_real swing_r_clip(swing_real x, swing_real lim, swing_rmag lim_m, int *sat)
{
    (void)lim_m;
    if (x <= lim && x >= -lim)
        return x;
    *sat = 1;
    return x > lim ? lim : (x < -lim ? -lim : 0.0);
}
#else
#define SWING_R_MAG_NEVER 0xFFFFFFFFu /* a NaN's key */
static inline swing_rmag swing_r_mag(swing_real x)
{
    union {
        float f;
        uint32_t u;
    } b;
    b.f = x;
    return b.u << 1;
}
/* the non-negative value of a key */
static inline swing_real swing_r_of_mag(swing_rmag m)
{
    union {
        float f;
        uint32_t u;
    } b;
    b.u = m >> 1;
    return b.f;
}
static inline swing_real swing_r_unseen(void)
{
    return swing_r_of_mag(SWING_R_MAG_NEVER); /* a NaN: refused as a reading */
}
/* 1 when a and b are the same reading: the same bits (an integer compare). */
static inline int swing_r_same(swing_real a, swing_real b)
{
    union {
        float f;
        uint32_t u;
    } x, y;
    x.f = a;
    y.f = b;
    return x.u == y.u;
}
static inline swing_real swing_r_clip(swing_real x, swing_real lim, swing_rmag lim_m, int *sat)
{
    union {
        float f;
        uint32_t u;
    } b;
    (void)lim;
    b.f = x;
    if ((b.u << 1) <= lim_m)
        return x;
    *sat = 1;
    b.u = (b.u << 1) > 0xFF000000u ? 0u : (b.u & 0x80000000u) | (lim_m >> 1);
    return b.f;
}
#endif

#else /* SWING_SCALAR_Q16 */

#define SWING_Q16_MAX INT32_MAX
#if defined(__GNUC__)
#define SWING_SCALAR_TICK2 static __attribute__((noinline, unused)) /* see the float build's */
#else
#define SWING_SCALAR_TICK2 static inline
#endif
static inline int32_t swing_q16_sat64(int64_t x, uint32_t *ov)
{
    if (x > (int64_t)SWING_Q16_MAX) {
        ++*ov;
        return SWING_Q16_MAX;
    }
    if (x < -(int64_t)SWING_Q16_MAX) {
        ++*ov;
        return -SWING_Q16_MAX;
    }
    return (int32_t)x;
}
static inline void swing_r_sincos(swing_real x, swing_real *s, swing_real *c)
{
    swing_q16_sincos(x, s, c);
}
#define SWING_R_SINCOS_MAX SWING_Q16_MAX /* any angle: the turn wraps exactly */
/* Saturating sum: 32-bit add, overflow detected from the signs (cheap on a Cortex-M0). */
static inline swing_real swing_r_add(swing_real a, swing_real b, uint32_t *ov)
{
    uint32_t s = (uint32_t)a + (uint32_t)b;
    if ((int32_t)(((uint32_t)a ^ s) & ((uint32_t)b ^ s)) < 0) {
        ++*ov;
        return a < 0 ? -SWING_Q16_MAX : SWING_Q16_MAX;
    }
    if (s == 0x80000000u) { /* INT32_MIN: clip to the symmetric range */
        ++*ov;
        return -SWING_Q16_MAX;
    }
    return (int32_t)s;
}
static inline swing_real swing_r_sub(swing_real a, swing_real b, uint32_t *ov)
{
    uint32_t s = (uint32_t)a - (uint32_t)b;
    if ((int32_t)(((uint32_t)a ^ (uint32_t)b) & ((uint32_t)a ^ s)) < 0) {
        ++*ov;
        return a < 0 ? -SWING_Q16_MAX : SWING_Q16_MAX;
    }
    if (s == 0x80000000u) {
        ++*ov;
        return -SWING_Q16_MAX;
    }
    return (int32_t)s;
}
/* Q16.16 x Q16.16 -> Q16.16: (a*b + 2^15) >> 16 in int64_t, saturated. Computed as four 32-bit
 * partial products summed in int64_t (a = ah 2^16 + al, b = bh 2^16 + bl, al, bl unsigned):
 * ah bh 2^16 + ah bl + al bh + ((al bl + 2^15) >> 16), bit-identical to the 64 x 64 product
 * (tests/rt_scalar.c) but without libgcc's __aeabi_lmul on a Cortex-M0. */
static inline swing_real swing_r_mul(swing_real a, swing_real b, uint32_t *ov)
{
    int32_t ah = a >> 16, bh = b >> 16;
    uint32_t al = (uint32_t)a & 0xFFFFu, bl = (uint32_t)b & 0xFFFFu;
    int64_t r = (int64_t)(ah * bh) * 65536 + (int64_t)(ah * (int32_t)bl) +
                (int64_t)((int32_t)al * bh) + (int64_t)((al * bl + 0x8000u) >> 16);
    return swing_q16_sat64(r, ov);
}
/* The spline parameter u in [0, 1) as a Q0.32 fraction (uint32_t u / 2^32), and SWING_U_ONE =
 * 2^32 - 1 standing for u = 1 (the end of a piece: init's evaluation there). Why 32 bits: q(u)
 * moves by qd h per unit of u (h the piece's duration), e.g. 6 rad/s x 0.44 s = 2.7 rad, so a
 * Q16.16 u (rounded, +-0.5 lsb, jittering from tick to tick) put +-1.3 lsb of jitter on q_d and
 * so on the command (x Kp x M: 4.8 mN m per lsb of q for Kp 900, M11 0.35 kg m^2: 4.8 N m/s at
 * 1 kHz, the q16 excess of the torque rate in tests/rt_sil_rate.c); a Q0.32 u moves it to
 * 2^-16 lsb. */
typedef uint32_t swing_u;
#define SWING_U_ONE 0xFFFFFFFFu
/* c * u / 2^32 rounded, (c u + 2^31) >> 32, for u in Q0.32 (the spline parameter): |result| <=
 * |c| so it never saturates, and SWING_U_ONE gives c exactly ((c (2^32 - 1) + 2^31) >> 32 = c).
 * Four 32-bit products, c = ch 2^16 + cl, u = uh 2^16 + ul, cl uh = th 2^16 + tl (cl, uh, ul,
 * th, tl unsigned): ch uh + th + floor((ch ul + tl + floor(cl ul / 2^16) + 2^15) / 2^16)
 * (dropping cl ul's low half inside a floor by 2^16 of an integer cannot change it). Every
 * term fits 32 bits, and the middle sum does for ch <= 32766, i.e. exact for every c below
 * 32767 2^16 (the tick's values are <= SWING_R_TICK_MAX = 2^30: tests/rt_scalar.c). */
SWING_SCALAR_INLINE swing_real swing_r_mulu(swing_real c, swing_u u)
{
    int32_t ch = c >> 16;
    uint32_t cl = (uint32_t)c & 0xFFFFu, uh = u >> 16, ul = u & 0xFFFFu, t = cl * uh;
    uint32_t mid = (uint32_t)(ch * (int32_t)ul) + (t & 0xFFFFu) + ((cl * ul) >> 16) + 0x8000u;
    return ch * (int32_t)uh + (int32_t)(t >> 16) + ((int32_t)mid >> 16);
}

/* init: a * num / den rounded to nearest (ties away from zero), saturated; den > 0,
 * num < 2^31. Equal to (|a| num + floor(den / 2)) / den in 64-bit arithmetic with a's sign,
 * computed by swing_q16_umuldiv (no libgcc 64-bit helpers). */
static inline swing_real swing_r_muldiv(swing_real a, uint32_t num, uint32_t den, uint32_t *ov)
{
    uint32_t q = swing_q16_umuldiv(a < 0 ? 0u - (uint32_t)a : (uint32_t)a, num, den, den / 2u);
    if (q > (uint32_t)SWING_Q16_MAX) {
        ++*ov;
        q = (uint32_t)SWING_Q16_MAX;
    }
    return a < 0 ? -(int32_t)q : (int32_t)q;
}
/* init: a / b rounded to nearest (ties away from zero), b > 0, saturated. */
static inline swing_real swing_r_div(swing_real a, swing_real b, uint32_t *ov)
{
    return swing_r_muldiv(a, 65536u, (uint32_t)b, ov);
}
/* init, range proof: sum and product of bounds (values >= 0, Q16.16), the product rounded like
 * swing_r_mul. Not counted: a result beyond the range is clipped to INT32_MAX, which is above
 * every limit the proof compares with, so a clipped bound is refused. */
SWING_SCALAR_COLD swing_real swing_r_badd(swing_real a, swing_real b)
{
    uint32_t s = (uint32_t)a + (uint32_t)b; /* a, b <= INT32_MAX: no wrap */
    return s > (uint32_t)SWING_Q16_MAX ? SWING_Q16_MAX : (int32_t)s;
}
SWING_SCALAR_COLD swing_real swing_r_bmul(swing_real a, swing_real b)
{
    uint32_t q = swing_q16_umuldiv((uint32_t)a, (uint32_t)b, 65536u, 32768u);
    return q > (uint32_t)SWING_Q16_MAX ? SWING_Q16_MAX : (int32_t)q;
}
/* init: the resolution of stored values (see the float build's): one lsb, whatever m. */
static inline swing_real swing_r_res(swing_real m)
{
    (void)m;
    return 1;
}
/* init: smallest integer >= a (a >= 0), clipped to [0, lim]. */
static inline uint32_t swing_r_ceil_u32(swing_real a, uint32_t lim)
{
    uint32_t n;
    if (a <= 0)
        return 0;
    n = ((uint32_t)a + 0xFFFFu) >> 16;
    return n > lim ? lim : n;
}
SWING_SCALAR_COLD swing_real swing_r_abs(swing_real a)
{
    if (a == INT32_MIN)
        return SWING_Q16_MAX;
    return a < 0 ? -a : a;
}
static inline int swing_r_isfinite(swing_real a)
{
    (void)a;
    return 1;
}
static inline swing_uinv swing_uinv_make(uint32_t n_ticks)
{
    if (n_ticks <= 1u)
        return 0xFFFFFFFFu; /* r is always 0 */
    return swing_q16_umuldiv(0xFFFFFFFFu, 1u, n_ticks, 0u) + 1u; /* floor((2^32 - 1) / N) + 1 */
}
/* u = r / N in Q0.32 for 0 <= r <= N <= 65535 (r = N gives SWING_U_ONE): r inv with inv =
 * 2^32 / N + eps, 0 < eps <= 1, is r 2^32 / N + r eps, above the exact value by less than
 * r 2^-32 (< 2^-16): a smooth ramp in r, no jitter from tick to tick. */
static inline swing_u swing_u_at(uint32_t r, swing_uinv inv)
{
    uint32_t x = r * inv;
    return x < r ? SWING_U_ONE : x; /* r == N >= 2: the product wrapped past 2^32 (N = 1: 1 inv
                                       is SWING_U_ONE itself) */
}

/* ---- tick arithmetic (q16): the caller has proved the result fits.
 * swing_ctrl_init bounds every value the tick computes (control points, reference, errors,
 * K e, the model terms and every partial sum of them) from the parameters and the measurement
 * limits, and refuses the set (ERANGE) unless all bounds are <= SWING_R_TICK_MAX = 16384.0,
 * half the Q16.16 range, so rounding (a few lsb per operation) cannot reach +-32768 either.
 * Under that proof these helpers cannot overflow: no saturation, nothing counted, and the
 * results are bit-identical to the saturating helpers above. Sums wrap as uint32_t (never
 * reached, but no signed-overflow UB either). */
#define SWING_R_TICK_MAX ((int32_t)(16384 * 65536 - 1))
#define SWING_R_RANGE_PROOF 1 /* q16: swing_ctrl_init proves every tick value's range */
#define SWING_R_STORE_MAX (SWING_R_TICK_MAX / 8) /* q16: the proof's bound on a control point */
static inline swing_real swing_r_add_fit(swing_real a, swing_real b)
{
    return (int32_t)((uint32_t)a + (uint32_t)b);
}
static inline swing_real swing_r_sub_fit(swing_real a, swing_real b)
{
    return (int32_t)((uint32_t)a - (uint32_t)b);
}
/* (a b + 2^15) >> 16 from four 32-bit partial products summed modulo 2^32 (a = ah 2^16 + al,
 * b = bh 2^16 + bl, al, bl unsigned): exact whenever the result fits int32, so bit-identical to
 * swing_r_mul there. Each partial fits: |ah bl|, |al bh| < 2^31, al bl < 2^32 - 2^17. No 64-bit
 * arithmetic, no __aeabi_lmul: 4 MULS on a Cortex-M0+. */
static inline swing_real swing_r_mul_fit(swing_real a, swing_real b)
{
    int32_t ah = a >> 16, bh = b >> 16;
    uint32_t al = (uint32_t)a & 0xFFFFu, bl = (uint32_t)b & 0xFFFFu;
    uint32_t r = ((uint32_t)(ah * bh) << 16) + (uint32_t)(ah * (int32_t)bl) +
                 (uint32_t)((int32_t)al * bh) + ((al * bl + 0x8000u) >> 16);
    return (int32_t)r;
}
/* a * n for a small integer n (2, 3, 6): exact. */
static inline swing_real swing_r_scale_fit(swing_real a, int32_t n)
{
    return (int32_t)((uint32_t)a * (uint32_t)n);
}
/* a / 6 rounded to nearest (error <= 0.5 lsb + 8e-11 |a|) for |a| <= 16384.0: a k / 2^32 with
 * k = round(2^32 / 6) = 715827883 = kh 2^16 + kl (kh = 10922, kl = 43691), a = ah 2^16 + al:
 * (a k + 2^31) >> 32 = ah kh + ((ah kl + al kh + ((al kl) >> 16) + 2^15) >> 16), every term
 * within 32 bits because |ah| <= 2^14. */
static inline swing_real swing_r_div6_fit(swing_real a)
{
    int32_t ah = a >> 16;
    uint32_t al = (uint32_t)a & 0xFFFFu;
    int32_t mid = ah * 43691 + (int32_t)(al * 10922u) + (int32_t)((al * 43691u) >> 16) + 0x8000;
    return ah * 10922 + (mid >> 16);
}
/* swing_rmag (q16): |x| as uint32_t (|INT32_MIN| = 2^31 is above every valid value). */
#define SWING_R_MAG_NEVER 0xFFFFFFFFu
static inline swing_rmag swing_r_mag(swing_real x)
{
    return x < 0 ? 0u - (uint32_t)x : (uint32_t)x;
}
static inline swing_real swing_r_of_mag(swing_rmag m)
{
    return (int32_t)m; /* m <= INT32_MAX for every value the tick passes */
}
static inline swing_real swing_r_unseen(void)
{
    return INT32_MIN; /* |x| = 2^31: beyond every limit init accepts */
}
/* 1 when a and b are the same reading. */
static inline int swing_r_same(swing_real a, swing_real b)
{
    return a == b;
}
/* x clipped to +-lim (lim >= 0); *sat = 1 when changed. */
SWING_SCALAR_TICK2 swing_real swing_r_clip(swing_real x, swing_real lim, swing_rmag lim_m, int *sat)
{
    (void)lim_m;
    if (x > lim) {
        *sat = 1;
        return lim;
    }
    if (x < -lim) {
        *sat = 1;
        return -lim;
    }
    return x;
}

#endif

/* ---- the range-proof oracle (tests only: tests/rt_oracle.c) ---------------------------------
 * With SWING_ARITH_ORACLE defined (q16 build), every unchecked tick operation (_fit, and the
 * spline parameter product swing_r_mulu) is done by its saturating, counting twin instead and
 * compared with the unchecked result: swing_arith_oracle.ov counts saturations and operations
 * whose precondition failed or whose result differs, swing_arith_oracle.peak is the largest
 * |result| seen. swing_ctrl_step then adds the tick's count to diag.fixov_count and sets
 * SWING_CTRL_FLAG_FIXOV. The definition lives in the test. Without it (every real build)
 * SWING_ARITH_OV_TAKE() is 0: the range proof says nothing can saturate, so diag.fixov_count
 * stays 0 and the flag is never set. */
#if defined(SWING_ARITH_ORACLE) && defined(SWING_SCALAR_Q16)
typedef struct swing_arith_oracle_count {
    uint32_t ov;   /* saturations, failed preconditions and disagreements since the last take */
    uint32_t peak; /* largest |result| of an unchecked operation, Q16.16 */
} swing_arith_oracle_count;
extern swing_arith_oracle_count swing_arith_oracle;
static inline swing_real swing_oracle_seen(swing_real checked, swing_real fit, uint32_t ov)
{
    uint32_t m = swing_r_mag(checked);
    swing_arith_oracle.ov += ov + (uint32_t)(checked != fit);
    if (m > swing_arith_oracle.peak)
        swing_arith_oracle.peak = m;
    return checked;
}
static inline swing_real swing_oracle_add(swing_real a, swing_real b)
{
    uint32_t ov = 0;
    swing_real r = swing_r_add(a, b, &ov);
    return swing_oracle_seen(r, swing_r_add_fit(a, b), ov);
}
static inline swing_real swing_oracle_sub(swing_real a, swing_real b)
{
    uint32_t ov = 0;
    swing_real r = swing_r_sub(a, b, &ov);
    return swing_oracle_seen(r, swing_r_sub_fit(a, b), ov);
}
static inline swing_real swing_oracle_mul(swing_real a, swing_real b)
{
    uint32_t ov = 0;
    swing_real r = swing_r_mul(a, b, &ov);
    return swing_oracle_seen(r, swing_r_mul_fit(a, b), ov);
}
static inline swing_real swing_oracle_scale(swing_real a, int32_t n)
{
    uint32_t ov = 0;
    swing_real r = swing_q16_sat64((int64_t)a * n, &ov);
    return swing_oracle_seen(r, swing_r_scale_fit(a, n), ov);
}
static inline swing_real swing_oracle_div6(swing_real a)
{
    /* round(a / 6) as the fit helper rounds it: (a k + 2^31) >> 32, k = round(2^32 / 6) */
    swing_real r = (swing_real)(((int64_t)a * 715827883 + 2147483648LL) >> 32);
    return swing_oracle_seen(r, swing_r_div6_fit(a), swing_r_mag(a) > (uint32_t)SWING_R_TICK_MAX);
}
static inline swing_real swing_oracle_mulu(swing_real c, swing_u u)
{
    /* (c u + 2^31) >> 32 in int64_t: |c u| < 2^63 */
    swing_real r = (swing_real)(((int64_t)c * (int64_t)u + 2147483648LL) >> 32);
    return swing_oracle_seen(r, swing_r_mulu(c, u), 0u);
}
#define swing_r_add_fit swing_oracle_add
#define swing_r_sub_fit swing_oracle_sub
#define swing_r_mul_fit swing_oracle_mul
#define swing_r_scale_fit swing_oracle_scale
#define swing_r_div6_fit swing_oracle_div6
#define swing_r_mulu swing_oracle_mulu
static inline uint32_t swing_oracle_take(void)
{
    uint32_t n = swing_arith_oracle.ov;
    swing_arith_oracle.ov = 0;
    return n;
}
#define SWING_ARITH_OV_TAKE() swing_oracle_take()
#else
#define SWING_ARITH_OV_TAKE() 0u
#endif

/* FNV-1a 32-bit over the little-endian storage bits of one parameter (swing_params.h). */
static inline uint32_t swing_fnv1a_u32(uint32_t h, uint32_t v)
{
    int i;
    for (i = 0; i < 4; ++i) {
        h ^= (v >> (8 * i)) & 0xFFu;
        h *= 16777619u;
    }
    return h;
}
static inline uint32_t swing_pval_fnv1a(uint32_t h, swing_pval v)
{
#if defined(SWING_SCALAR_DOUBLE)
    union {
        double d;
        uint64_t u;
    } b;
    b.d = v;
    h = swing_fnv1a_u32(h, (uint32_t)b.u);
    return swing_fnv1a_u32(h, (uint32_t)(b.u >> 32));
#elif defined(SWING_SCALAR_FLOAT)
    union {
        float f;
        uint32_t u;
    } b;
    b.f = v;
    return swing_fnv1a_u32(h, b.u);
#else
    return swing_fnv1a_u32(h, (uint32_t)v);
#endif
}

#endif
