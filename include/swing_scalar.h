/* swing_scalar.h - the one switch that picks the runtime's number type (Lua luaconf.h pattern).
 * Build with -DSWING_SCALAR_DOUBLE (default), -DSWING_SCALAR_FLOAT or -DSWING_SCALAR_Q16.
 * This public header holds only the choice: the storage and working types, the literal macros
 * and the host conversions. The arithmetic that differs between types is private to the
 * runtime (runtime/swing_arith.h); no other file tests the switch. */
#ifndef SWING_SCALAR_H
#define SWING_SCALAR_H

#include <stdint.h>

#if !defined(SWING_SCALAR_DOUBLE) && !defined(SWING_SCALAR_FLOAT) && !defined(SWING_SCALAR_Q16)
#define SWING_SCALAR_DOUBLE 1
#endif

#if (defined(SWING_SCALAR_DOUBLE) + defined(SWING_SCALAR_FLOAT) + defined(SWING_SCALAR_Q16)) != 1
#error "define exactly one of SWING_SCALAR_DOUBLE, SWING_SCALAR_FLOAT, SWING_SCALAR_Q16"
#endif

/* SWING_SCALAR_ID: this build's storage as a number the preprocessor can compare (a generated
 * header's #if/#error guard on the storages it supports: issue 10). */
#define SWING_SCALAR_ID_DOUBLE 1
#define SWING_SCALAR_ID_FLOAT 2
#define SWING_SCALAR_ID_Q16 3

/* swing_pval: how a generated parameter is stored (const, may live in flash).
 * SWING_PVAL(x) turns a real literal into that storage at compile time (a constant
 * expression: no run-time float operation even in the q16 build).
 * SWING_PVAL_CHECKSUM(d, f, q) picks the generated header's checksum for this storage.
 *
 * swing_real is the runtime's working number: measurements, references, torques. It has the
 * same representation as swing_pval, so parameters are used as they are stored.
 * swing_uinv is the per-segment constant that turns a tick-within-segment r into the spline
 * parameter u = r / N (N ticks per segment), a pure function of the integer r (no drift).
 * swing_rmag is a key that orders |x| (cheap per-tick limit compares; runtime/swing_arith.h).
 *
 * Fixed-point formats (q16 build). All signals are Q16.16 in int32_t: angles [rad], angular
 * velocities [rad/s], accelerations [rad/s^2], torques [N m], gains, model constants and the
 * spline parameter u in [0, 1] (u = 1 is 65536). Range +-32767.99998 (saturated symmetric at
 * +-INT32_MAX, so abs and negation never overflow), step 2^-16 = 1.53e-5, rounded half away
 * from zero. */
#if defined(SWING_SCALAR_DOUBLE)
typedef double swing_pval;
typedef double swing_real;
typedef double swing_uinv;
typedef double swing_rmag;
#define SWING_PVAL(x) (x)
#define SWING_PVAL_CHECKSUM(d, f, q) (d)
#define SWING_SCALAR_NAME "double"
#define SWING_SCALAR_ID SWING_SCALAR_ID_DOUBLE
#define SWING_R_LIT(x) (x)
#elif defined(SWING_SCALAR_FLOAT)
typedef float swing_pval;
typedef float swing_real;
typedef float swing_uinv;
typedef uint32_t swing_rmag;
#define SWING_PVAL(x) ((float)(x))
#define SWING_PVAL_CHECKSUM(d, f, q) (f)
#define SWING_SCALAR_NAME "float"
#define SWING_SCALAR_ID SWING_SCALAR_ID_FLOAT
#define SWING_R_LIT(x) ((float)(x))
#else
typedef int32_t swing_pval;
typedef int32_t swing_real;
typedef uint32_t swing_uinv; /* ceil(2^32 / N), N <= 65535: r * inv < 2^32 for r < N */
typedef uint32_t swing_rmag;
#define SWING_PVAL(x) ((int32_t)((x) * 65536.0 + ((x) >= 0 ? 0.5 : -0.5)))
#define SWING_PVAL_CHECKSUM(d, f, q) (q)
#define SWING_SCALAR_NAME "q16"
#define SWING_SCALAR_ID SWING_SCALAR_ID_Q16
#define SWING_R_LIT(x) SWING_PVAL(x)
#endif

#if defined(SWING_SCALAR_Q16)
#define SWING_R_ZERO ((int32_t)0)
#define SWING_R_ONE ((int32_t)65536)
#define SWING_R_FIXED 1 /* no NaN/inf, saturating arithmetic */
/* Host/test conversions (double arithmetic: never used by the runtime itself). */
#define SWING_R_TO_DOUBLE(x) ((double)(x) / 65536.0)
#define SWING_R_FROM_DOUBLE(x) SWING_PVAL(x)
#else
#define SWING_R_ZERO SWING_R_LIT(0.0)
#define SWING_R_ONE SWING_R_LIT(1.0)
#define SWING_R_FIXED 0
#define SWING_R_TO_DOUBLE(x) ((double)(x))
#define SWING_R_FROM_DOUBLE(x) ((swing_real)(x))
#endif

#endif
