/*
** test_util.h -- small helpers shared by the cmocka tests.
*/
#ifndef ADAPT_TEST_UTIL_H
#define ADAPT_TEST_UTIL_H

#include <math.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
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

/* A scratch folder per test (cmocka setup/teardown): test_tmpdir holds its
** path; teardown removes it and everything in it. */
static char test_tmpdir[256];

static inline int test_tmpdir_setup(void **state) {
  (void)state;
  snprintf(test_tmpdir, sizeof test_tmpdir, "/tmp/adapt-test-XXXXXX");
  return mkdtemp(test_tmpdir) ? 0 : -1;
}

static inline int test_tmpdir_teardown(void **state) {
  (void)state;
  char cmd[300];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", test_tmpdir);
  return system(cmd) == 0 ? 0 : -1;
}

#ifndef ADAPT_THIRDPARTY_DIR
#define ADAPT_THIRDPARTY_DIR "../shared/thirdparty"
#endif
#ifndef ADAPT_ASSETS_BUILD_DIR
#define ADAPT_ASSETS_BUILD_DIR "build/assets"
#endif

#endif
