/*
 * bs_test.h - what the cmocka tests share: the cmocka includes in the order
 * it needs, relative-tolerance assertions, and scenario shortcuts.
 */
#ifndef BS_TEST_H
#define BS_TEST_H

#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include "bearingsim/bearingsim.h"

/* Fail unless |actual - expected| <= rel * |expected|, printing both. */
#define assert_rel(actual, expected, rel) \
	bs_test_assert_rel((actual), (expected), (rel), #actual, __FILE__, __LINE__)
/* Fail unless |actual - expected| <= abs. */
#define assert_near(actual, expected, abs) \
	bs_test_assert_near((actual), (expected), (abs), #actual, __FILE__, __LINE__)

void bs_test_assert_rel(double actual, double expected, double rel, const char *what,
			const char *file, int line);
void bs_test_assert_near(double actual, double expected, double abs, const char *what,
			 const char *file, int line);

/* Fail, showing the value, unless lo <= v <= hi. */
#define CHECK_RANGE(v, lo, hi)                                                       \
	do {                                                                         \
		double v_ = (v);                                                     \
		if (!(v_ >= (lo) && v_ <= (hi)))                                     \
			fail_msg("%s = %.6g not in [%.6g, %.6g]", #v, v_, (double)(lo), \
				 (double)(hi));                                      \
	} while (0)

/* The default scenario with each "key=value" of the NULL-terminated list applied. */
void bs_test_scenario(bs_scenario *sc, ...);

/* A simulator of sc (validated, derived); fails the test if it cannot be made. */
bs_sim *bs_test_sim(const bs_scenario *sc);

/* Run sc or fail the test with the error message; caller frees r. */
void bs_test_run(const bs_scenario *sc, bs_result *r);

/* Write text to dir/name, failing the test on error; the path in a static buffer. */
const char *bs_test_write_file(const char *dir, const char *name, const char *text);

/* Path below the source tree ($BS_SRCDIR, or "." when unset); static buffer. */
const char *bs_test_src_path(const char *relative);

/*
 * A fresh temporary folder per test: pass these as cmocka setup and
 * teardown; bs_test_tmp_path gives NAME inside it (four static buffers, so
 * a few can be used at once).
 */
int bs_test_tmpdir_setup(void **state);
int bs_test_tmpdir_teardown(void **state);
const char *bs_test_tmpdir(void);
const char *bs_test_tmp_path(const char *name);

#endif /* BS_TEST_H */
