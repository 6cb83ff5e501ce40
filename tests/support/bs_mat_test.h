/*
 * bs_mat_test.h - MATLAB files for the reader tests, written by libmatio.
 */
#ifndef BS_MAT_TEST_H
#define BS_MAT_TEST_H

#include <stddef.h>

#include <matio.h>

/*
 * Write x[0..n) as CWRU's X130_DE_time (an n x 1 double) and X130RPM = 1796
 * to path, as MAT version ver with compression z (v5 only); fails the test
 * on error.
 */
void bs_test_write_mat(const char *path, enum mat_ft ver, enum matio_compression z,
		       const double *x, size_t n);

#endif /* BS_MAT_TEST_H */
