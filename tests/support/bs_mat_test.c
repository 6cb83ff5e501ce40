/*
 * bs_mat_test.c - MATLAB files for the reader tests (see bs_mat_test.h).
 */
#include "bs_mat_test.h"

#include "bs_test.h"

void bs_test_write_mat(const char *path, enum mat_ft ver, enum matio_compression z,
		       const double *x, size_t n)
{
	mat_t *mat = Mat_CreateVer(path, NULL, ver);
	assert_non_null(mat);
	size_t dims[2] = { n, 1 }, one[2] = { 1, 1 };
	double rpm = 1796;
	/* libmatio does not write through the pointers: the cast drops const only. */
	matvar_t *v = Mat_VarCreate("X130_DE_time", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
				    (void *)x, MAT_F_DONT_COPY_DATA);
	matvar_t *r = Mat_VarCreate("X130RPM", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, one, &rpm,
				    MAT_F_DONT_COPY_DATA);
	assert_non_null(v);
	assert_non_null(r);
	assert_int_equal(Mat_VarWrite(mat, v, z), 0);
	assert_int_equal(Mat_VarWrite(mat, r, z), 0);
	Mat_VarFree(v);
	Mat_VarFree(r);
	Mat_Close(mat);
}
