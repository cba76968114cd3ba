/*
** test_util.h -- small helpers shared by the cmocka tests.
*/
#ifndef ADAPT_TEST_UTIL_H
#define ADAPT_TEST_UTIL_H

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "core/adapt_math.h"

#define assert_near(a, b, tol)                                                                   \
  do {                                                                                           \
    double a_ = (double)(a), b_ = (double)(b);                                                   \
    if (!(fabs(a_ - b_) <= (tol))) fail_msg("%s = %.9g, expected %.9g (tolerance %g)", #a, a_, b_, (double)(tol)); \
  } while (0)

#define assert_vec3_near(v, ex, ey, ez, tol) \
  do { adapt_vec3 v__ = (v); assert_near(v__.x, ex, tol); assert_near(v__.y, ey, tol); assert_near(v__.z, ez, tol); } while (0)

/* Same rotation (q and -q are equal). */
#define assert_quat_near(a, b, tol)                                                  \
  do {                                                                               \
    adapt_quat a__ = (a), b__ = (b);                                                 \
    float s__ = adapt_q_dot(a__, b__) < 0 ? -1.0f : 1.0f;                            \
    assert_near(a__.x, s__ * b__.x, tol); assert_near(a__.y, s__ * b__.y, tol);      \
    assert_near(a__.z, s__ * b__.z, tol); assert_near(a__.w, s__ * b__.w, tol);      \
  } while (0)

#ifndef ADAPT_THIRDPARTY_DIR
#define ADAPT_THIRDPARTY_DIR "../shared/thirdparty"
#endif
#ifndef ADAPT_ASSETS_BUILD_DIR
#define ADAPT_ASSETS_BUILD_DIR "build/assets"
#endif

#endif
