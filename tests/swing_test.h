/* swing_test.h - the minimal test harness: each check prints file:line and both values. */
#ifndef SWING_TEST_H
#define SWING_TEST_H

#include <math.h>
#include <stdio.h>

static int swing_test_failures;
static int swing_test_checks;

#define CHECK(cond)                                                                   \
    do {                                                                              \
        swing_test_checks++;                                                          \
        if (!(cond)) {                                                                \
            swing_test_failures++;                                                    \
            printf("%s:%d: CHECK(%s) failed\n", __FILE__, __LINE__, #cond);           \
        }                                                                             \
    } while (0)

/* |a - b| <= tol, printing both values on failure. */
#define CHECK_NEAR(a, b, tol)                                                         \
    do {                                                                              \
        double ca_ = (double)(a), cb_ = (double)(b), ct_ = (double)(tol);             \
        swing_test_checks++;                                                          \
        if (!(fabs(ca_ - cb_) <= ct_)) {                                              \
            swing_test_failures++;                                                    \
            printf("%s:%d: %s = %.17g, %s = %.17g, |diff| = %.3g > %.3g\n", __FILE__,  \
                   __LINE__, #a, ca_, #b, cb_, fabs(ca_ - cb_), ct_);                 \
        }                                                                             \
    } while (0)

#define CHECK_INT(a, b)                                                               \
    do {                                                                              \
        long ca_ = (long)(a), cb_ = (long)(b);                                        \
        swing_test_checks++;                                                          \
        if (ca_ != cb_) {                                                             \
            swing_test_failures++;                                                    \
            printf("%s:%d: %s = %ld, expected %s = %ld\n", __FILE__, __LINE__, #a, ca_, \
                   #b, cb_);                                                          \
        }                                                                             \
    } while (0)

#define RUN(test)                                                                     \
    do {                                                                              \
        int before_ = swing_test_failures;                                            \
        test();                                                                       \
        printf("%s %s\n", swing_test_failures == before_ ? "ok  " : "FAIL", #test);    \
    } while (0)

#define TEST_SUMMARY()                                                                \
    (printf("%d checks, %d failed\n", swing_test_checks, swing_test_failures),         \
     swing_test_failures ? 1 : 0)

#endif
