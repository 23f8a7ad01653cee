/* rt_scalar.c - tests of the scalar helpers (swing_scalar.h, runtime/swing_scalar.c), built once
 * per scalar type: sin/cos error bounds against libm, fixed-point saturation, the u clock. */
#include <stdio.h>
#include "swing_ctrl.h"
#include "swing_arith.h" /* private (tests are built with -Iruntime) */
#include "swing_test.h"

/* Worst-case sin/cos errors, stated in swing_scalar.h:
 * q16 table (128 entries): 1.55 lsb of Q16.16 (table rounding 0.5 + interpolation 0.6 +
 * result rounding 0.5, measured 1.50) for the exact value of the Q16.16 input, plus 7e-10 |x|
 * from the rad-to-turn constant; float polynomial: 2e-7 + 1e-7 |x| (|x| <= 1000); double: libm. */
#define TOL_Q16_TRIG (1.55 / 65536.0)

static void scalar_q16_sincos_should_be_within_bound(void)
{
    double worst = 0, worst_x = 0;
    int64_t x;
    /* every Q16.16 angle in [-4 pi, 4 pi], then a coarse sweep of the whole int32 range */
    for (x = -823550; x <= 823550; ++x) {
        int32_t s, c;
        double a = (double)x / 65536.0, es, ec;
        swing_q16_sincos((int32_t)x, &s, &c);
        es = fabs((double)s / 65536.0 - sin(a));
        ec = fabs((double)c / 65536.0 - cos(a));
        if (es > worst || ec > worst) {
            worst = fmax(es, ec);
            worst_x = a;
        }
    }
    printf("  q16 sin/cos worst error %.3g (%.2f lsb) at x = %.6f rad for |x| <= 4 pi\n", worst,
           worst * 65536.0, worst_x);
    CHECK_NEAR(worst, 0.0, TOL_Q16_TRIG);
    worst = 0;
    for (x = INT32_MIN; x <= INT32_MAX; x += 65521) {
        int32_t s, c;
        double a = (double)x / 65536.0, bound = TOL_Q16_TRIG + 7e-10 * fabs(a);
        swing_q16_sincos((int32_t)x, &s, &c);
        worst = fmax(worst, fabs((double)s / 65536.0 - sin(a)) / bound);
        worst = fmax(worst, fabs((double)c / 65536.0 - cos(a)) / bound);
    }
    printf("  q16 sin/cos over the whole int32 range: worst %.2f of the bound\n", worst);
    CHECK(worst <= 1.0);
}

static void scalar_sincos_should_match_libm(void)
{
    double worst = 0, tol;
    int i;
    for (i = -200000; i <= 200000; ++i) {
        double a = (double)i * 1e-4 * 3.14159; /* [-62.8, 62.8] rad */
        swing_real x = SWING_R_FROM_DOUBLE(a), s, c;
        double xa = SWING_R_TO_DOUBLE(x), e;
        swing_r_sincos(x, &s, &c);
        e = fmax(fabs(SWING_R_TO_DOUBLE(s) - sin(xa)), fabs(SWING_R_TO_DOUBLE(c) - cos(xa)));
        if (!SWING_R_FIXED && sizeof(swing_real) == 4)
            e /= 2e-7 + 1e-7 * fabs(xa); /* float: relative to its stated bound */
        worst = fmax(worst, e);
    }
    tol = SWING_R_FIXED ? TOL_Q16_TRIG : (sizeof(swing_real) == 4 ? 1.0 : 1e-15);
    printf("  [%s] swing_r_sincos worst error %.3g%s\n", SWING_SCALAR_NAME, worst,
           (!SWING_R_FIXED && sizeof(swing_real) == 4) ? " of the bound 2e-7 + 1e-7 |x|" : "");
    CHECK_NEAR(worst, 0.0, tol);
}

/* The float sin/cos bound 2e-7 + 1e-7 |x| over the whole range init accepts for angles
 * (SWING_R_SINCOS_MAX = 1000 rad): 4 million angles across [-1000, 1000]. */
static void scalar_float_sincos_should_hold_its_bound_to_1000_rad(void)
{
    double worst = 0, worst_x = 0;
    int i;
    if (SWING_R_FIXED || sizeof(swing_real) != 4) {
        printf("  [%s] (float only)\n", SWING_SCALAR_NAME);
        return;
    }
    for (i = -2000000; i <= 2000000; ++i) {
        swing_real x = SWING_R_FROM_DOUBLE((double)i * 5e-4), s, c;
        double xa = SWING_R_TO_DOUBLE(x), e;
        swing_r_sincos(x, &s, &c);
        e = fmax(fabs(SWING_R_TO_DOUBLE(s) - sin(xa)), fabs(SWING_R_TO_DOUBLE(c) - cos(xa)));
        e /= 2e-7 + 1e-7 * fabs(xa);
        if (e > worst) {
            worst = e;
            worst_x = xa;
        }
    }
    printf("  [float] sin/cos over [-1000, 1000] rad: worst %.2f of the bound (at %.4f rad)\n",
           worst, worst_x);
    CHECK(worst <= 1.0);
    CHECK(SWING_R_TO_DOUBLE(SWING_R_SINCOS_MAX) == 1000.0);
}

static void scalar_should_saturate_and_count(void)
{
    uint32_t ov = 0;
    swing_real big = SWING_R_FROM_DOUBLE(30000.0), r;
    if (!SWING_R_FIXED) {
        r = swing_r_add(big, big, &ov); /* floating point: no saturation, nothing counted */
        CHECK_NEAR(SWING_R_TO_DOUBLE(r), 60000.0, 0.0);
        CHECK_INT(ov, 0);
        return;
    }
    r = swing_r_add(big, big, &ov);
    CHECK(r == INT32_MAX);
    CHECK_INT(ov, 1);
    r = swing_r_sub(-big, big, &ov);
    CHECK(r == -INT32_MAX);
    CHECK_INT(ov, 2);
    r = swing_r_mul(big, SWING_R_FROM_DOUBLE(-2.0), &ov);
    CHECK(r == -INT32_MAX);
    CHECK_INT(ov, 3);
    r = swing_r_mul(SWING_R_FROM_DOUBLE(1.5), SWING_R_FROM_DOUBLE(-2.25), &ov);
    CHECK_NEAR(SWING_R_TO_DOUBLE(r), -3.375, 0.0);
    r = swing_r_add((swing_real)(INT32_MIN + 1), (swing_real)-1, &ov); /* INT32_MIN is clipped to the symmetric range */
    CHECK(r == -INT32_MAX);
    CHECK_INT(ov, 4);
    CHECK(swing_r_abs((swing_real)INT32_MIN) == (swing_real)INT32_MAX);
}

static void scalar_mulu_should_equal_int64_product(void)
{
    uint32_t s = 1u, ov = 0, bad = 0;
    int i;
    for (i = 0; i < 1000000; ++i) {
        swing_real c;
        swing_u u;
        s = s * 1664525u + 1013904223u;
        c = (swing_real)(SWING_R_FIXED ? (int32_t)s : (int32_t)(s >> 12) - 524288);
#if defined(SWING_SCALAR_Q16)
        /* u in Q0.32 (SWING_U_ONE included): (c u + 2^31) >> 32 in int64_t, for every c
         * below 32767 2^16 (its precondition) */
        u = i % 1000 == 0 ? SWING_U_ONE : s * 2246822519u + (s >> 13);
        if (c >= 32767 * 65536)
            c = i % 2 ? 32767 * 65536 - 1 : (swing_real)(c - 65536);
        bad += swing_r_mulu(c, u) !=
               (swing_real)(((int64_t)c * (int64_t)u + 2147483648LL) >> 32);
        if (u == SWING_U_ONE && c != INT32_MIN)
            bad += swing_r_mulu(c, u) != c;
#else
        u = (swing_real)((double)((s >> 7) % 65537u) / 65536.0);
        bad += swing_r_mulu(c, u) != swing_r_mul(c, u, &ov);
#endif
        if (SWING_R_FIXED) { /* swing_r_mul against the plain int64 formula, full range */
            uint32_t o2 = 0, t = s * 2654435761u;
            int64_t w = ((int64_t)(int32_t)s * (int32_t)(t >> (s & 15u)) + 0x8000) >> 16;
            int32_t e = w > INT32_MAX ? INT32_MAX : (w < -INT32_MAX ? -INT32_MAX : (int32_t)w);
            bad += swing_r_mul((swing_real)(int32_t)s, (swing_real)(int32_t)(t >> (s & 15u)), &o2)
                   != (swing_real)e;
        }
    }
    CHECK_INT(bad, 0);
    CHECK_INT(ov, 0);
}

/* The tick's unsaturated q16 helpers equal the int64 formulas wherever the result fits (the
 * range init proves): products to +-16384, /6 for |a| <= 16384; the turn conversion of sin/cos
 * is checked through the sin/cos bound above. */
static void scalar_fit_helpers_should_equal_int64_formulas(void)
{
    uint32_t s = 7u, bad = 0;
    int i;
    if (!SWING_R_FIXED) {
        CHECK_NEAR(SWING_R_TO_DOUBLE(swing_r_div6_fit(SWING_R_FROM_DOUBLE(3.0))), 0.5, 1e-7);
        return;
    }
    for (i = 0; i < 2000000; ++i) {
        int32_t a, b, d;
        int64_t w;
        s = s * 1664525u + 1013904223u;
        a = (int32_t)s >> (s & 15u);
        b = (int32_t)(s * 2654435761u) >> ((s >> 4) & 15u);
        w = ((int64_t)a * b + 0x8000) >> 16;
        if (w < 1073741824 && w > -1073741824) /* |result| < 16384.0 */
            bad += swing_r_mul_fit((swing_real)a, (swing_real)b) != (swing_real)(int32_t)w;
        d = (int32_t)(s % 2147418113u) - 1073709056; /* |d| <= 16384.0 */
        bad += swing_r_div6_fit((swing_real)d)
               != (swing_real)(int32_t)(((int64_t)d * 715827883 + 0x80000000LL) >> 32);
    }
    CHECK_INT(bad, 0);
}

/* init's multiply-divide without 64-bit libgcc helpers equals the uint64_t formula, including
 * the "does not fit" answer; the q16 muldiv/div built on it equal the former int64 code. */
static void scalar_umuldiv_should_equal_uint64_formula(void)
{
    uint32_t s = 11u, bad = 0, ov = 0;
    int i;
    for (i = 0; i < 2000000; ++i) {
        uint32_t a, b, den, r, q;
        uint64_t w;
        s = s * 1664525u + 1013904223u;
        a = s >> (s & 31u);
        b = (s * 2654435761u) >> ((s >> 5) & 31u);
        den = ((s * 40503u) >> ((s >> 10) & 31u)) | 1u;
        r = (i & 1) ? den / 2u : s % den;
        w = ((uint64_t)a * b + r) / den;
        q = swing_q16_umuldiv(a, b, den, r);
        bad += q != (w > 0xFFFFFFFFu ? 0xFFFFFFFFu : (uint32_t)w);
        if (SWING_R_FIXED && b < 0x80000000u) { /* the former int64 swing_r_muldiv */
            int64_t p = (int64_t)(int32_t)a * (int64_t)b, h = (int64_t)(den / 2u);
            p = p >= 0 ? (p + h) / (int64_t)den : -((-p + h) / (int64_t)den);
            p = p > INT32_MAX ? INT32_MAX : (p < -INT32_MAX ? -INT32_MAX : p);
            bad += swing_r_muldiv((swing_real)(int32_t)a, b, den, &ov) != (swing_real)p;
        }
    }
    CHECK_INT(bad, 0);
    CHECK_INT(swing_q16_umuldiv(0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu), 0xFFFFFFFFu);
    CHECK_INT(swing_q16_umuldiv(0xFFFFFFFFu, 1u, 7u, 0u), 0xFFFFFFFFu / 7u);
}

/* u = r / N from the integer tick: q16 in Q0.32, r inv with inv = ceil(2^32 / N) is above the
 * exact value by less than r 2^-32 (a ramp, no rounding); float/double within rounding; r = N
 * -> 1. */
static void scalar_u_clock_should_be_exact_function_of_tick(void)
{
    static const uint32_t ns[] = {1u, 2u, 3u, 7u, 125u, 200u, 1000u, 4096u, 65521u, 65535u};
    double worst = 0;
    unsigned i;
    for (i = 0; i < sizeof(ns) / sizeof(ns[0]); ++i) {
        uint32_t n = ns[i], r;
        swing_uinv inv = swing_uinv_make(n);
        for (r = 0; r < n; ++r) {
#if defined(SWING_SCALAR_Q16)
            double u = (double)swing_u_at(r, inv) / 4294967296.0, ex = (double)r / (double)n;
            CHECK(u >= ex && u - ex < (double)r / 4294967296.0 + 1e-15);
#else
            double u = (double)swing_u_at(r, inv);
#endif
            worst = fmax(worst, fabs(u - (double)r / (double)n));
        }
#if defined(SWING_SCALAR_Q16)
        CHECK(swing_u_at(n, inv) == SWING_U_ONE);
#else
        CHECK_NEAR((double)swing_u_at(n, inv), 1.0, 1e-6);
#endif
        CHECK(swing_u_at(0, inv) == 0);
    }
    printf("  [%s] u = r/N worst error %.3g\n", SWING_SCALAR_NAME, worst);
    CHECK_NEAR(worst, 0.0, SWING_R_FIXED ? 65535.0 / 4294967296.0 : 1e-6);
}

int main(void)
{
    RUN(scalar_q16_sincos_should_be_within_bound);
    RUN(scalar_sincos_should_match_libm);
    RUN(scalar_float_sincos_should_hold_its_bound_to_1000_rad);
    RUN(scalar_should_saturate_and_count);
    RUN(scalar_mulu_should_equal_int64_product);
    RUN(scalar_fit_helpers_should_equal_int64_formulas);
    RUN(scalar_umuldiv_should_equal_uint64_formula);
    RUN(scalar_u_clock_should_be_exact_function_of_tick);
    return TEST_SUMMARY();
}
