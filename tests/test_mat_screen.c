/*
 * test_mat_screen.c - the check of a .mat file's declared sizes before
 * libmatio reads it (src/io/signal_mat_screen.c): crafted v5 and v4 files
 * whose headers claim more than the file holds are refused with messages
 * naming the variable or element, without the reader allocating what they
 * claim; the CWRU records and files libmatio writes (v4, v5 plain and
 * compressed, v7.3) pass and read as before.
 */
#include "bs_test.h"
#include "bs_mat_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <zlib.h>

#include "io/signal_mat_screen.h"
#include "io/signal_reader.h"

/* A file image under construction, in the byte order be says. */
typedef struct image {
	uint8_t b[1 << 16];
	size_t n;
	int be;
} image;

static void put(image *f, const void *p, size_t n)
{
	assert_true(f->n + n <= sizeof f->b);
	memcpy(f->b + f->n, p, n);
	f->n += n;
}

static void put32(image *f, uint32_t v)
{
	uint8_t b[4];
	for (int i = 0; i < 4; i++)
		b[i] = (uint8_t)(f->be ? v >> (24 - 8 * i) : v >> (8 * i));
	put(f, b, 4);
}

static void pad8(image *f)
{
	static const uint8_t zero[8];
	put(f, zero, (8 - f->n % 8) % 8);
}

static void v5_header(image *f, int be)
{
	f->n = 0;
	f->be = be;
	char text[116];
	memset(text, ' ', sizeof text);
	memcpy(text, "MATLAB 5.0 MAT-file, test_mat_screen", 36);
	put(f, text, sizeof text);
	put(f, "\0\0\0\0\0\0\0\0", 8);
	put(f, be ? "\x01\x00MI" : "\x00\x01IM", 4);
}

/*
 * A matrix element (tag, flags, dimensions, name, data of data_type) at the
 * end of f.  declared: the element's byte count, 0 for the true one;
 * data_declared the same for its data sub-element.
 */
static void matrix(image *f, unsigned cls, const int32_t *dims, int rank, const char *name,
		   uint32_t data_type, const void *data, uint32_t bytes, uint32_t declared,
		   uint32_t data_declared)
{
	size_t start = f->n;
	put32(f, 14);
	put32(f, 0); /* patched below */
	put32(f, 6);
	put32(f, 8);
	put32(f, cls);
	put32(f, 0);
	put32(f, 5);
	put32(f, (uint32_t)rank * 4);
	for (int i = 0; i < rank; i++)
		put32(f, (uint32_t)dims[i]);
	pad8(f);
	put32(f, 1);
	put32(f, (uint32_t)strlen(name));
	put(f, name, strlen(name));
	pad8(f);
	if (data_type) {
		put32(f, data_type);
		put32(f, data_declared ? data_declared : bytes);
		put(f, data, bytes);
		pad8(f);
	}
	uint32_t total = declared ? declared : (uint32_t)(f->n - start - 8);
	image t = { .be = f->be };
	put32(&t, total);
	memcpy(f->b + start + 4, t.b, 4);
}

/* The inner element image compressed into one miCOMPRESSED element of f. */
static void compressed(image *f, const image *inner)
{
	uLongf z = compressBound(inner->n);
	uint8_t *out = malloc(z);
	assert_non_null(out);
	assert_int_equal(compress2(out, &z, inner->b, inner->n, 6), Z_OK);
	put32(f, 15);
	put32(f, (uint32_t)z);
	put(f, out, z);
	free(out);
}

/* Zero bytes up to size: a crafted header in a file of that size. */
static void pad_to(image *f, size_t size)
{
	assert_true(f->n <= size && size <= sizeof f->b);
	memset(f->b + f->n, 0, size - f->n);
	f->n = size;
}

static const char *save(const image *f, const char *name)
{
	const char *path = bs_test_tmp_path(name);
	FILE *fp = fopen(path, "wb");
	assert_non_null(fp);
	assert_int_equal(fwrite(f->b, 1, f->n, fp), f->n);
	fclose(fp);
	return path;
}

static const uint8_t ones[2800] = { 1 };
static const int32_t huge_vector[2] = { 1, 268435455 }; /* 2 GiB of doubles */

/* The screen refuses path with status, its message holding each fragment. */
static void refused(const char *path, int status, const char *f1, const char *f2)
{
	bs_error err;
	bs_error_clear(&err);
	int rc = bs_mat_screen(path, BS_SIGNAL_MAX_BYTES, &err);
	if (rc != status || !strstr(err.msg, f1) || (f2 && !strstr(err.msg, f2)))
		fail_msg("%s: status %d (want %d): \"%s\" (want \"%s\", \"%s\")", path, rc, status,
			 err.msg, f1, f2 ? f2 : "");
}

static void passes(const char *path)
{
	bs_error err;
	bs_error_clear(&err);
	if (bs_mat_screen(path, BS_SIGNAL_MAX_BYTES, &err) != BS_OK)
		fail_msg("%s refused: %s", path, err.msg);
}

/* The file: a 3 KB v5 file whose matrix claims 2 GB, in either byte order. */
static void crafted_2gb(image *f, int be)
{
	v5_header(f, be);
	matrix(f, 6, huge_vector, 2, "X001_DE_time", 9, ones, sizeof ones, 0x7ffffff8, 0x7fffffc0);
	pad_to(f, 3000);
}

static void element_larger_than_file(void **state)
{
	(void)state;
	static image f;
	crafted_2gb(&f, 0);
	refused(save(&f, "le.mat"), BS_ERR_IO, "variable \"X001_DE_time\" (element 1 at byte 128)",
		"declares 2147483640 bytes, but 2864 follow its tag (the file is 3000 bytes)");
	crafted_2gb(&f, 1);
	refused(save(&f, "be.mat"), BS_ERR_IO, "\"X001_DE_time\"", "declares 2147483640 bytes");
	/* A second element claiming past the end, after a good one. */
	v5_header(&f, 0);
	int32_t one[2] = { 1, 1 };
	double rpm = 1796;
	matrix(&f, 6, one, 2, "X001RPM", 9, &rpm, 8, 0, 0);
	matrix(&f, 6, one, 2, "X001_DE_time", 9, &rpm, 8, 4096, 0);
	refused(save(&f, "second.mat"), BS_ERR_IO, "\"X001_DE_time\" (element 2 at byte 200)",
		"declares 4096 bytes");
}

static void dimensions_beyond_data(void **state)
{
	(void)state;
	static image f;
	v5_header(&f, 0);
	matrix(&f, 6, huge_vector, 2, "X001_DE_time", 9, ones, sizeof ones, 0, 0);
	refused(save(&f, "dims.mat"), BS_ERR_IO, "variable \"X001_DE_time\"",
		"dimensions 1x268435455 claim 2147483640 bytes (elements of 8 bytes) but it holds "
		"2800");
	/* The data sub-element claims more than its matrix element. */
	v5_header(&f, 0);
	matrix(&f, 6, huge_vector, 2, "X002_DE_time", 9, ones, sizeof ones, 0, 0x7fffffc0);
	refused(save(&f, "data.mat"), BS_ERR_IO, "\"X002_DE_time\"",
		"its data declares 2147483584 bytes, past the 2864 bytes of its element");
	/* Dimensions whose product overflows 64 bits. */
	static const int32_t wide[4] = { 0x7fffffff, 0x7fffffff, 0x7fffffff, 0x7fffffff };
	v5_header(&f, 1);
	matrix(&f, 6, wide, 4, "wide", 9, ones, 8, 0, 0);
	refused(save(&f, "overflow.mat"), BS_ERR_IO, "\"wide\"", "overflow");
	/* A name claiming 4 GiB (a fuzzer's file), the array flags tagged as
	 * libmatio does not read them: it still reads the dimensions and name. */
	v5_header(&f, 0);
	int32_t one[2] = { 1, 1 };
	double x = 1;
	matrix(&f, 6, one, 2, "name", 9, &x, 8, 0, 0);
	static const uint8_t odd_flags[4] = { 0x06, 0x10, 0, 0 }, long_name[4] = { 0x0c, 0, 0xf9, 0xff };
	memcpy(f.b + 136, odd_flags, 4);
	memcpy(f.b + 172, long_name, 4);
	refused(save(&f, "name.mat"), BS_ERR_IO, "element 1 at byte 128",
		"its name runs past the 64 bytes of its element");
	/* A cell array of 10^8 cells and no cell in it. */
	static const int32_t cells[2] = { 1, 100000000 };
	v5_header(&f, 0);
	matrix(&f, 1, cells, 2, "c", 0, NULL, 0, 0, 0);
	refused(save(&f, "cell.mat"), BS_ERR_IO, "\"c\"", "cells of at least 8 bytes");
}

static void compressed_claims(void **state)
{
	(void)state;
	static image f, inner;
	/* Honest byte counts, dimensions of 2 GiB. */
	v5_header(&inner, 0);
	inner.n = 0;
	matrix(&inner, 6, huge_vector, 2, "X003_DE_time", 9, ones, sizeof ones, 0, 0);
	v5_header(&f, 0);
	compressed(&f, &inner);
	pad_to(&f, 3000);
	refused(save(&f, "z_dims.mat"), BS_ERR_IO, "variable \"X003_DE_time\" (element 1",
		"dimensions 1x268435455 claim 2147483640 bytes");
	/* The inner element and its data claim 2 GiB: more than deflate can give. */
	inner.n = 0;
	matrix(&inner, 6, huge_vector, 2, "X004_DE_time", 9, ones, sizeof ones, 0x7ffffff8,
	       0x7fffffc0);
	v5_header(&f, 0);
	compressed(&f, &inner);
	refused(save(&f, "z_claim.mat"), BS_ERR_IO, "\"X004_DE_time\"",
		"compressed bytes can inflate to");
	/* A compressed element claiming more than the file. */
	size_t end = f.n;
	f.n = 128 + 4;
	put32(&f, 0x7ffffff0);
	f.n = end;
	refused(save(&f, "z_short.mat"), BS_ERR_IO, "\"X004_DE_time\"", "declares 2147483632 bytes");
	/* A true 8 MiB of zeros, over a 1 MiB cap: the reader's cap, BS_ERR_RANGE. */
	size_t n = 1 << 20;
	double *zero = calloc(n, sizeof *zero);
	assert_non_null(zero);
	const char *path = bs_test_tmp_path("z_zeros.mat");
	bs_test_write_mat(path, MAT_FT_MAT5, MAT_COMPRESSION_ZLIB, zero, n);
	free(zero);
	passes(path);
	bs_error err;
	bs_error_clear(&err);
	assert_int_equal(bs_mat_screen(path, 1 << 20, &err), BS_ERR_RANGE);
	if (!strstr(err.msg, "\"X130_DE_time\"") || !strstr(err.msg, "8 MiB in memory, more than "
							      "the 1 MiB read whole"))
		fail_msg("%s", err.msg);
}

static void truncated_tag(void **state)
{
	(void)state;
	static image f;
	v5_header(&f, 0);
	int32_t one[2] = { 1, 1 };
	double rpm = 1796;
	matrix(&f, 6, one, 2, "X001RPM", 9, &rpm, 8, 0, 0);
	put(&f, "\x0e\0\0\0\x40", 5);
	refused(save(&f, "tag.mat"), BS_ERR_IO, "element 2 at byte 200",
		"truncated tag (5 of 8 bytes; the file is 205 bytes)");
	/* Zeros short of a tag are padding, not a claim. */
	f.n -= 5;
	put(&f, "\0\0\0\0", 4);
	passes(save(&f, "padded.mat"));
}

static void v4_claims(void **state)
{
	(void)state;
	static image f = { .be = 0 };
	f.n = 0;
	put32(&f, 0); /* MOPT 0000: little-endian doubles */
	put32(&f, 268435455);
	put32(&f, 1);
	put32(&f, 0);
	put32(&f, 13);
	put(&f, "X001_DE_time", 13);
	pad_to(&f, 3000);
	refused(save(&f, "v4.mat"), BS_ERR_IO, "variable \"X001_DE_time\" (matrix 1 at byte 0)",
		"268435455x1 with its name need 2147483653 bytes, but 2980 follow");
	/* libmatio reads the type word in either byte order, its M digit then
	 * gives the order of the rest: here a big-endian word, little-endian
	 * rows, columns and name length (a fuzzer's file). */
	static const uint8_t mixed[24] = { 0, 0, 0, 0x28, 0, 0, 0x7e, 0x7e, 1, 0, 0, 0,
					   0, 0, 0, 0, 2, 0, 0, 0, 'x', 0 };
	f.n = 0;
	put(&f, mixed, sizeof mixed);
	refused(save(&f, "mixed.mat"), BS_ERR_IO, "variable \"x\" (matrix 1 at byte 0)",
		"2122186752x1 with its name need 4244373506 bytes, but 4 follow");
}

/* The reader gives exactly x[0..n) from path. */
static void reads_exactly(const char *path, const double *x, size_t n)
{
	bs_signal_request rq = { .fs = 12000 };
	bs_signal_reader *rd = NULL;
	bs_signal_info info;
	bs_error err;
	bs_error_clear(&err);
	if (bs_signal_open(path, &rq, &rd, &info, &err) != BS_OK)
		fail_msg("%s: %s", path, err.msg);
	assert_int_equal(info.frames, n);
	double *y = malloc(n * sizeof *y);
	assert_non_null(y);
	size_t got = 0;
	assert_int_equal(bs_signal_read(rd, y, n, &got, &err), BS_OK);
	assert_int_equal(got, n);
	assert_memory_equal(x, y, n * sizeof *y);
	free(y);
	bs_signal_close(rd);
}

static void real_files_pass(void **state)
{
	(void)state;
	/* The CWRU records pass and read as libmatio alone reads them. */
	static const char *const records[] = { "097", "130", "169" };
	char rel[64], var[32];
	for (int i = 0; i < 3; i++) {
		snprintf(rel, sizeof rel, "tests/data/cwru%s_de_1s.mat", records[i]);
		snprintf(var, sizeof var, "X%s_DE_time", records[i]);
		const char *path = bs_test_src_path(rel);
		passes(path);
		mat_t *mat = Mat_Open(path, MAT_ACC_RDONLY);
		assert_non_null(mat);
		matvar_t *v = Mat_VarRead(mat, var);
		assert_non_null(v);
		assert_int_equal(v->class_type, MAT_C_DOUBLE);
		reads_exactly(path, v->data, v->nbytes / sizeof(double));
		Mat_VarFree(v);
		Mat_Close(mat);
	}
	size_t n = 12000;
	double *x = malloc(n * sizeof *x);
	assert_non_null(x);
	for (size_t i = 0; i < n; i++)
		x[i] = sin(0.01 * (double)i) + 1e-3 * (double)(i % 7);
	static const struct { const char *name; enum mat_ft ver; enum matio_compression z; } kinds[] = {
		{ "v5.mat", MAT_FT_MAT5, MAT_COMPRESSION_NONE },
		{ "v5z.mat", MAT_FT_MAT5, MAT_COMPRESSION_ZLIB },
		{ "v4.mat", MAT_FT_MAT4, MAT_COMPRESSION_NONE },
		{ "v73.mat", MAT_FT_MAT73, MAT_COMPRESSION_NONE },
	};
	for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++) {
		const char *path = bs_test_tmp_path(kinds[i].name);
		bs_test_write_mat(path, kinds[i].ver, kinds[i].z, x, n);
		passes(path);
		reads_exactly(path, x, n);
	}
	/* MATLAB stores a double array of small integers as uint8: its data
	 * needs 1 byte a number, not 8. */
	static image f;
	v5_header(&f, 1);
	uint8_t small[300];
	for (size_t i = 0; i < sizeof small; i++) {
		small[i] = (uint8_t)(i % 200);
		x[i] = small[i];
	}
	matrix(&f, 6, (const int32_t[]){ 1, 300 }, 2, "X001_DE_time", 2, small, sizeof small, 0, 0);
	const char *path = save(&f, "narrow.mat");
	passes(path);
	reads_exactly(path, x, sizeof small);
	free(x);
}

#if defined(__SANITIZE_ADDRESS__)
#define BS_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define BS_ASAN 1
#endif
#endif

/* Peak resident memory of this process, KiB. */
static long max_rss_kib(void)
{
	struct rusage ru;
	return getrusage(RUSAGE_SELF, &ru) == 0 ? ru.ru_maxrss : -1;
}

/*
 * The crafted files fail in a child limited to 400 MB of address space (not
 * under AddressSanitizer, whose shadow needs terabytes), with the screen's
 * message rather than an out-of-memory, and its peak memory grows by less
 * than 32 MiB (libmatio alone touched 2 GB).
 */
static void crafted_files_fail_without_allocating(void **state)
{
	(void)state;
	static image f, inner;
	crafted_2gb(&f, 0);
	const char *plain = save(&f, "plain.mat");
	inner.n = 0;
	inner.be = 0;
	matrix(&inner, 6, huge_vector, 2, "X001_DE_time", 9, ones, sizeof ones, 0x7ffffff8,
	       0x7fffffc0);
	v5_header(&f, 0);
	compressed(&f, &inner);
	pad_to(&f, 3000);
	const char *packed = save(&f, "packed.mat");
	fflush(NULL);
	pid_t pid = fork();
	assert_true(pid >= 0);
	if (pid == 0) {
#ifndef BS_ASAN
		struct rlimit lim = { 400L << 20, 400L << 20 };
		if (setrlimit(RLIMIT_AS, &lim) != 0)
			_exit(10);
#endif
		long before = max_rss_kib();
		const char *paths[2] = { plain, packed };
		for (int i = 0; i < 2; i++) {
			bs_signal_request rq = { .fs = 12000 };
			bs_signal_reader *rd = NULL;
			bs_signal_info info;
			bs_error err;
			bs_error_clear(&err);
			if (bs_signal_open(paths[i], &rq, &rd, &info, &err) != BS_ERR_IO)
				_exit(11 + i);
			if (!strstr(err.msg, "\"X001_DE_time\"") || !strstr(err.msg, "2147483"))
				_exit(13 + i);
		}
		_exit(max_rss_kib() - before < 32 * 1024 ? 0 : 15);
	}
	int status = 0;
	assert_int_equal(waitpid(pid, &status, 0), pid);
	assert_true(WIFEXITED(status));
	assert_int_equal(WEXITSTATUS(status), 0);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(element_larger_than_file),
		cmocka_unit_test(dimensions_beyond_data),
		cmocka_unit_test(compressed_claims),
		cmocka_unit_test(truncated_tag),
		cmocka_unit_test(v4_claims),
		cmocka_unit_test(real_files_pass),
		cmocka_unit_test(crafted_files_fail_without_allocating),
	};
	return cmocka_run_group_tests(tests, bs_test_tmpdir_setup, bs_test_tmpdir_teardown);
}
