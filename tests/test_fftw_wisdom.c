/*
 * test_fftw_wisdom.c - FFTW wisdom: the core's import and export
 * (spectrum.h) give the same spectra to the last bit, and the front-end's
 * cache (io/fftw_wisdom.h) finds its file by the XDG rules, reads only what
 * it wrote and rewrites it only when the wisdom grew.
 */
#include "bs_test.h"

#include <fftw3.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io/fftw_wisdom.h"

enum { N = 35000 }; /* the paper's window: 0.35 s at 100 kHz */

static void spectrum_of_test_signal(double *amp)
{
	static double x[N];
	for (int i = 0; i < N; i++)
		x[i] = sin(0.013 * i) + 0.25 * sin(0.5 * i + 1e-4 * i * i);
	bs_error err;
	bs_fft_ws *ws = bs_fft_ws_new(N, &err);
	assert_non_null(ws);
	bs_spectrum sp = { 0 };
	assert_int_equal(bs_amplitude_spectrum(ws, x, 1e5, BS_SCALING_SINGLE_SIDED, &sp), BS_OK);
	memcpy(amp, sp.amp, (N / 2 + 1) * sizeof *amp);
	bs_spectrum_done(&sp);
	bs_fft_ws_free(ws);
}

static void import_refuses_what_is_not_wisdom(void **state)
{
	(void)state;
	assert_int_equal(bs_fft_wisdom_import(NULL), 0);
	assert_int_equal(bs_fft_wisdom_import("not wisdom at all"), 0);
	assert_int_equal(bs_fft_wisdom_import("(fftw-3.3.10 fftw_wisdom #x1 #x2 #x3 #x4"), 0);
}

/* Planned afresh, or from the wisdom of an earlier planning: the same bits. */
static void wisdom_gives_the_same_bits(void **state)
{
	(void)state;
	static double fresh[N / 2 + 1], again[N / 2 + 1];
	fftw_forget_wisdom();
	spectrum_of_test_signal(fresh);
	char *w = bs_fft_wisdom_export();
	assert_non_null(w);
	assert_non_null(strstr(w, "fftw_wisdom"));
	fftw_forget_wisdom();
	assert_int_equal(bs_fft_wisdom_import(w), 1);
	spectrum_of_test_signal(again);
	assert_memory_equal(fresh, again, sizeof fresh);
	char *w2 = bs_fft_wisdom_export(); /* nothing new was learnt */
	assert_int_equal(strlen(w2), strlen(w));
	free(w);
	free(w2);
}

static char cache_root[64];

static ino_t inode_of(const char *path)
{
	struct stat st;
	return stat(path, &st) == 0 ? st.st_ino : 0;
}

static void cache_follows_the_xdg_rules(void **state)
{
	(void)state;
	char path[4096];
	setenv("XDG_CACHE_HOME", "/x/cache", 1);
	assert_int_equal(bs_wisdom_path(path, sizeof path), 0);
	assert_string_equal(path, "/x/cache/bearingsim/fftw-wisdom");
	setenv("XDG_CACHE_HOME", "relative/cache", 1); /* invalid by the spec: ignored */
	setenv("HOME", "/home/u", 1);
	assert_int_equal(bs_wisdom_path(path, sizeof path), 0);
	assert_string_equal(path, "/home/u/.cache/bearingsim/fftw-wisdom");
	unsetenv("XDG_CACHE_HOME");
	unsetenv("HOME");
	assert_int_equal(bs_wisdom_path(path, sizeof path), -1);
	assert_null(bs_wisdom_load());
	bs_wisdom_save(NULL); /* no home: nothing to do, no crash */
}

static void cache_round_trip(void **state)
{
	(void)state;
	char path[4096];
	snprintf(cache_root, sizeof cache_root, "/tmp/bs-wisdom-XXXXXX");
	assert_non_null(mkdtemp(cache_root));
	setenv("XDG_CACHE_HOME", cache_root, 1);
	assert_int_equal(bs_wisdom_path(path, sizeof path), 0);
	assert_null(bs_wisdom_load()); /* nothing cached yet */

	static double amp[N / 2 + 1];
	spectrum_of_test_signal(amp);
	bs_wisdom_save(NULL); /* creates the folder and the file */
	FILE *fp = fopen(path, "r");
	assert_non_null(fp);
	char line[64] = "";
	assert_non_null(fgets(line, sizeof line, fp));
	fclose(fp);
	assert_string_equal(line, "bearingsim fftw wisdom 1\n");

	char *loaded = bs_wisdom_load();
	assert_non_null(loaded);
	ino_t before = inode_of(path);
	bs_wisdom_save(loaded); /* the same wisdom: the file stays as it is */
	assert_true(inode_of(path) == before);

	/* FFTW's own files (no header of ours) are not read, and get replaced. */
	fp = fopen(path, "w");
	assert_non_null(fp);
	char *raw = bs_fft_wisdom_export();
	fputs(raw, fp);
	fclose(fp);
	free(raw);
	assert_null(bs_wisdom_load());
	bs_wisdom_save(NULL);
	loaded = bs_wisdom_load();
	assert_non_null(loaded);
	free(loaded);

	unlink(path);
	char dir[4096];
	snprintf(dir, sizeof dir, "%s/bearingsim", cache_root);
	rmdir(dir);
	rmdir(cache_root);
}

/* After an import, only a length the wisdom lacks counts as growth. */
static void growth_is_a_length_planned_afresh(void **state)
{
	(void)state;
	static double amp[N / 2 + 1];
	spectrum_of_test_signal(amp); /* N is now known to this process */
	char *text = bs_fft_wisdom_export();
	assert_non_null(text);
	assert_int_equal(bs_fft_wisdom_import(text), 1);
	free(text);
	assert_int_equal(bs_fft_wisdom_grew(), 0);
	spectrum_of_test_signal(amp); /* from wisdom */
	assert_int_equal(bs_fft_wisdom_grew(), 0);
	bs_error err;
	bs_fft_ws *ws = bs_fft_ws_new(N + 14, &err); /* a length never planned here */
	assert_non_null(ws);
	bs_fft_ws_free(ws);
	assert_int_equal(bs_fft_wisdom_grew(), 1);
}

/* A cache that cannot be written (its folder is a file) is skipped quietly. */
static void unwritable_cache_is_skipped(void **state)
{
	(void)state;
	char file[64];
	snprintf(file, sizeof file, "/tmp/bs-wisdom-file-XXXXXX");
	int fd = mkstemp(file);
	assert_true(fd >= 0);
	close(fd);
	setenv("XDG_CACHE_HOME", file, 1);
	assert_null(bs_wisdom_load());
	bs_wisdom_save(NULL);
	struct stat st;
	assert_int_equal(stat(file, &st), 0);
	assert_true(S_ISREG(st.st_mode) && st.st_size == 0);
	unlink(file);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(import_refuses_what_is_not_wisdom),
		cmocka_unit_test(wisdom_gives_the_same_bits),
		cmocka_unit_test(cache_follows_the_xdg_rules),
		cmocka_unit_test(cache_round_trip),
		cmocka_unit_test(growth_is_a_length_planned_afresh),
		cmocka_unit_test(unwritable_cache_is_skipped),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
