/*
 * test_analyze_readers.c - the measured-signal readers and the file-to-
 * diagnosis pipeline: the CWRU excerpts in tests/data give the published
 * answers (130 outer race, 169 inner race, 97 healthy), the same signal as
 * .mat, CSV, WAV and FLAC gives the same answer, and bad files are refused
 * with messages naming the variable, column or position.
 */
#include "bs_test.h"
#include "bs_mat_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <sndfile.h>

#include "io/signal_analyze.h"
#include "io/signal_reader.h"

static char tmpdir[256];

static int setup(void **state)
{
	(void)state;
	snprintf(tmpdir, sizeof tmpdir, "/tmp/bs_readers_XXXXXX");
	return mkdtemp(tmpdir) ? 0 : -1;
}

static int teardown(void **state)
{
	(void)state;
	char cmd[300];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
	return system(cmd) == 0 ? 0 : -1;
}

static const char *tmp_path(const char *name)
{
	static char buf[4][512];
	static int i;
	i = (i + 1) % 4;
	snprintf(buf[i], sizeof buf[i], "%s/%s", tmpdir, name);
	return buf[i];
}

static void write_text(const char *path, const char *text)
{
	FILE *fp = fopen(path, "w");
	assert_non_null(fp);
	fputs(text, fp);
	fclose(fp);
}

/* Options as `analyze --preset cwru-6205` builds them: the 6205-2RS JEM. */
static void cwru_opts(bs_measured_opts *o)
{
	memset(o, 0, sizeof *o);
	bs_scenario sc;
	bs_scenario_default(&sc);
	o->bearing = sc.bearing;
	o->bearing.balls = 9;
	o->bearing.ball_diameter = 0.3126 * 0.0254;
	o->bearing.pitch_diameter = 1.537 * 0.0254;
	o->nominal_rpm = 1796;
	o->analysis.band_auto = 1;
	o->request.fs = 12000;
}

static void analyse_ok(const char *path, const bs_measured_opts *o, bs_measured *me)
{
	bs_error err;
	bs_error_clear(&err);
	int rc = bs_measured_analyze(path, o, me, &err);
	if (rc)
		fail_msg("%s: %s", path, err.msg);
}

static const char *excerpt(const char *rec)
{
	static char rel[64];
	snprintf(rel, sizeof rel, "tests/data/cwru%s_de_1s.mat", rec);
	return bs_test_src_path(rel);
}

static void cwru_excerpts_diagnosed(void **state)
{
	(void)state;
	bs_measured_opts o;
	cwru_opts(&o);
	bs_measured me;
	analyse_ok(excerpt("130"), &o, &me);
	assert_string_equal(me.info.channel, "X130_DE_time");
	assert_string_equal(me.info.rpm_variable, "X130RPM");
	assert_rel(me.rpm, 1796, 1e-12);
	assert_string_equal(me.rpm_source, "file");
	assert_int_equal(me.info.frames, 12000);
	assert_true(me.faults[BS_FAULT_BPFO].detected);
	assert_false(me.faults[BS_FAULT_BPFI].detected);
	assert_int_equal(me.diagnosis_family, BS_FAULT_BPFO);
	/* CWRU 130's outer-race line sits 0.3 % above kinematic BPFO (107.3 Hz). */
	assert_rel(me.faults[BS_FAULT_BPFO].line[0].found_hz, 107.6, 0.01);
	bs_measured_done(&me);

	analyse_ok(excerpt("169"), &o, &me);
	assert_true(me.faults[BS_FAULT_BPFI].detected);
	assert_false(me.faults[BS_FAULT_BPFO].detected);
	assert_int_equal(me.diagnosis_family, BS_FAULT_BPFI);
	assert_rel(me.faults[BS_FAULT_BPFI].line[0].found_hz, 162.0, 0.01);
	bs_measured_done(&me);

	analyse_ok(excerpt("097"), &o, &me);
	for (int i = 0; i < BS_FAULT_FAMILIES; i++)
		if (i != BS_FAULT_SHAFT && me.faults[i].detected)
			fail_msg("record 97 (healthy): %s detected", me.faults[i].name);
	assert_int_equal(me.diagnosis_family, -1);
	assert_non_null(strstr(me.diagnosis, "no bearing fault"));
	bs_measured_done(&me);
}

/* The excerpt's samples, through the reader. */
static double *read_all(const char *path, size_t *n)
{
	bs_signal_request rq = { .fs = 12000 };
	bs_signal_reader *rd;
	bs_signal_info info;
	bs_error err;
	assert_int_equal(bs_signal_open(path, &rq, &rd, &info, &err), BS_OK);
	double *x = malloc(info.frames * sizeof *x);
	size_t got, total = 0;
	while (bs_signal_read(rd, x + total, info.frames - total, &got, &err) == BS_OK && got)
		total += got;
	assert_int_equal(total, info.frames);
	bs_signal_close(rd);
	*n = total;
	return x;
}

static void write_sound(const char *path, int format, const double *x, size_t n, double scale)
{
	SF_INFO si = { .samplerate = 12000, .channels = 2, .format = format };
	SNDFILE *sf = sf_open(path, SFM_WRITE, &si);
	assert_non_null(sf);
	double *frames = malloc(2 * n * sizeof *frames);
	for (size_t i = 0; i < n; i++) { /* channel 2 is the signal, channel 1 silence */
		frames[2 * i] = 0;
		frames[2 * i + 1] = x[i] * scale;
	}
	assert_int_equal(sf_writef_double(sf, frames, (sf_count_t)n), (sf_count_t)n);
	sf_close(sf);
	free(frames);
}

static void expect_refused(const char *path, const bs_signal_request *rq, int status,
			   const char *frag1, const char *frag2);

static void every_mat_version(void **state)
{
	(void)state;
	size_t n;
	double *x = read_all(excerpt("130"), &n);
	/* HDF5: Debian's libmatio has it */
	bs_test_write_mat(tmp_path("v73.mat"), MAT_FT_MAT73, MAT_COMPRESSION_NONE, x, n);
	bs_test_write_mat(tmp_path("v4.mat"), MAT_FT_MAT4, MAT_COMPRESSION_NONE, x, n);
	bs_measured_opts o;
	cwru_opts(&o);
	bs_measured ref, me;
	analyse_ok(excerpt("130"), &o, &ref);
	assert_string_equal(ref.info.format, "MAT v5");
	static const char *const files[] = { "v73.mat", "v4.mat" }, *const names[] = { "MAT v7.3",
										      "MAT v4" };
	for (int i = 0; i < 2; i++) {
		analyse_ok(tmp_path(files[i]), &o, &me);
		assert_string_equal(me.info.format, names[i]);
		assert_string_equal(me.info.rpm_variable, "X130RPM");
		assert_rel(me.m.stats.kurtosis, ref.m.stats.kurtosis, 1e-12);
		assert_rel(me.faults[BS_FAULT_BPFO].line[0].amplitude,
			   ref.faults[BS_FAULT_BPFO].line[0].amplitude, 1e-12);
		bs_measured_done(&me);
	}
	bs_measured_done(&ref);
	free(x);
}

static void same_answer_in_every_format(void **state)
{
	(void)state;
	size_t n;
	double *x = read_all(excerpt("130"), &n);
	/* CSV with a time column and comments; TSV without, rate from --fs. */
	FILE *fp = fopen(tmp_path("rec.csv"), "w");
	FILE *tp = fopen(tmp_path("rec.tsv"), "w");
	fputs("# CWRU record 130, drive end, g\ntime_s,DE\n", fp);
	fputs("FE\tDE\n", tp);
	for (size_t i = 0; i < n; i++) {
		fprintf(fp, "%.9f,%.17g\n", (double)i / 12000, x[i]);
		fprintf(tp, "0\t%.17g\n", x[i]);
	}
	fclose(fp);
	fclose(tp);
	write_sound(tmp_path("rec.wav"), SF_FORMAT_WAV | SF_FORMAT_DOUBLE, x, n, 1);
	write_sound(tmp_path("rec.flac"), SF_FORMAT_FLAC | SF_FORMAT_PCM_24, x, n, 0.1);
	bs_signal_request none = { 0 }, third = { .channel = "3" };
	expect_refused(tmp_path("rec.wav"), &none, BS_ERR_UNKNOWN_KEY, "2 channels", "--channel 1 to 2");
	expect_refused(tmp_path("rec.wav"), &third, BS_ERR_UNKNOWN_KEY, "\"3\"", "1 to 2");

	bs_measured_opts o;
	cwru_opts(&o);
	bs_measured ref, me;
	analyse_ok(excerpt("130"), &o, &ref);
	o.rpm = 1796;
	o.request.fs = 0; /* from the time column */
	analyse_ok(tmp_path("rec.csv"), &o, &me);
	assert_string_equal(me.info.format, "CSV");
	assert_string_equal(me.info.channel, "DE");
	assert_rel(me.info.fs, 12000, 1e-9);
	assert_rel(me.m.stats.kurtosis, ref.m.stats.kurtosis, 1e-12);
	assert_rel(me.m.band_low, ref.m.band_low, 1e-9);
	assert_rel(me.faults[BS_FAULT_BPFO].line[0].amplitude,
		   ref.faults[BS_FAULT_BPFO].line[0].amplitude, 1e-6);
	assert_int_equal(me.diagnosis_family, ref.diagnosis_family);
	bs_measured_done(&me);

	o.request.fs = 12000;
	o.request.channel = "DE";
	analyse_ok(tmp_path("rec.tsv"), &o, &me);
	assert_string_equal(me.info.format, "TSV");
	assert_rel(me.m.stats.kurtosis, ref.m.stats.kurtosis, 1e-12);
	bs_measured_done(&me);

	o.request.fs = 0;
	o.request.channel = "2";
	analyse_ok(tmp_path("rec.wav"), &o, &me); /* double WAV: the values as stored */
	assert_string_equal(me.info.format, "WAV");
	assert_rel(me.m.stats.rms, ref.m.stats.rms, 1e-12);
	assert_rel(me.faults[BS_FAULT_BPFO].line[0].found_hz,
		   ref.faults[BS_FAULT_BPFO].line[0].found_hz, 1e-9);
	assert_int_equal(me.diagnosis_family, ref.diagnosis_family);
	bs_measured_done(&me);

	analyse_ok(tmp_path("rec.flac"), &o, &me); /* 24-bit PCM, a tenth of full scale */
	assert_string_equal(me.info.format, "FLAC");
	assert_rel(me.m.stats.kurtosis, ref.m.stats.kurtosis, 1e-4);
	assert_rel(me.faults[BS_FAULT_BPFO].line[0].found_hz,
		   ref.faults[BS_FAULT_BPFO].line[0].found_hz, 1e-4);
	for (int i = 0; i < BS_FAULT_FAMILIES; i++)
		assert_int_equal(me.faults[i].detected, ref.faults[i].detected);
	bs_measured_done(&me);
	bs_measured_done(&ref);
	free(x);
}

/* bs_signal_open must fail with status and every fragment in the message. */
static void expect_refused(const char *path, const bs_signal_request *rq, int status,
			   const char *frag1, const char *frag2)
{
	bs_signal_reader *rd = NULL;
	bs_signal_info info;
	bs_error err;
	bs_error_clear(&err);
	int rc = bs_signal_open(path, rq, &rd, &info, &err);
	if (rc == BS_OK) { /* some errors surface only when reading */
		double buf[256];
		size_t got;
		do
			rc = bs_signal_read(rd, buf, 256, &got, &err);
		while (rc == BS_OK && got);
		bs_signal_close(rd);
	}
	if (rc != status)
		fail_msg("%s: status %d (%s), want %d", path, rc, err.msg, status);
	if (frag1 && !strstr(err.msg, frag1))
		fail_msg("%s: \"%s\" lacks \"%s\"", path, err.msg, frag1);
	if (frag2 && !strstr(err.msg, frag2))
		fail_msg("%s: \"%s\" lacks \"%s\"", path, err.msg, frag2);
}

static void bad_files_refused(void **state)
{
	(void)state;
	bs_signal_request none = { 0 }, fs = { .fs = 12000 };
	bs_signal_request fe = { .fs = 12000, .channel = "FE" };
	bs_signal_request col = { .channel = "DE" };
	/* Unknown channel: the available ones are listed. */
	expect_refused(excerpt("130"), &fe, BS_ERR_UNKNOWN_KEY, "_FE_time", "X130_DE_time");
	/* .mat without a rate. */
	expect_refused(excerpt("130"), &none, BS_ERR_RANGE, "X130_DE_time", "--fs");
	/* An absurd --fs. */
	bs_signal_request absurd = { .fs = 1e12 };
	expect_refused(excerpt("130"), &absurd, BS_ERR_RANGE, "--fs", "plausible");

	write_text(tmp_path("empty.csv"), "");
	expect_refused(tmp_path("empty.csv"), &fs, BS_ERR_IO, "empty", NULL);
	write_text(tmp_path("comments.csv"), "# nothing\n\n# here\n");
	expect_refused(tmp_path("comments.csv"), &fs, BS_ERR_IO, "no data", NULL);
	write_text(tmp_path("text.csv"), "t,DE\n0,1\n0.1,abc\n");
	expect_refused(tmp_path("text.csv"), &col, BS_ERR_TYPE, "line 3, column \"DE\"", "abc");
	write_text(tmp_path("nan.csv"), "t,DE\n0,1\n0.1,2\n0.2,nan\n");
	expect_refused(tmp_path("nan.csv"), &col, BS_ERR_INVALID, "line 4", "NaN");
	write_text(tmp_path("short.csv"), "t,DE\n0,1\n0.1\n");
	expect_refused(tmp_path("short.csv"), &col, BS_ERR_PARSE, "line 3", "DE");
	write_text(tmp_path("uneven.csv"), "t,DE\n0,1\n0.1,2\n0.5,3\n");
	expect_refused(tmp_path("uneven.csv"), &col, BS_ERR_RANGE, "line 4", "equal steps");
	write_text(tmp_path("norate.csv"), "DE\n1\n2\n");
	expect_refused(tmp_path("norate.csv"), &none, BS_ERR_RANGE, "DE", "--fs");
	write_text(tmp_path("two.csv"), "a,b\n1,2\n");
	bs_signal_request c = { .fs = 100, .channel = "z" };
	expect_refused(tmp_path("two.csv"), &c, BS_ERR_UNKNOWN_KEY, "\"a\", \"b\"", NULL);
	expect_refused(tmp_path("two.csv"), &fs, BS_ERR_UNKNOWN_KEY, "--channel", NULL);
	/* A NaN in a sound file: the position is given. */
	double x[1000] = { 0 };
	x[700] = NAN;
	SF_INFO si = { .samplerate = 1000, .channels = 1, .format = SF_FORMAT_WAV | SF_FORMAT_DOUBLE };
	SNDFILE *sf = sf_open(tmp_path("nan.wav"), SFM_WRITE, &si);
	sf_writef_double(sf, x, 1000);
	sf_close(sf);
	expect_refused(tmp_path("nan.wav"), &none, BS_ERR_INVALID, "sample 701", "NaN");
	/* A truncated WAV: the header announces more than the file holds. */
	x[700] = 0;
	sf = sf_open(tmp_path("cut.wav"), SFM_WRITE, &si);
	sf_writef_double(sf, x, 1000);
	sf_close(sf);
	assert_int_equal(truncate(tmp_path("cut.wav"), 2000), 0);
	bs_measured_opts o;
	cwru_opts(&o);
	o.request.fs = 0;
	o.rpm = 1796;
	bs_measured me;
	bs_error err;
	int rc = bs_measured_analyze(tmp_path("cut.wav"), &o, &me, &err);
	assert_true(rc != BS_OK);
	assert_non_null(strstr(err.msg, "truncated"));
	/* Not a signal file at all. */
	write_text(tmp_path("notes.bin"), "just some words, not a signal\n");
	expect_refused(tmp_path("notes.bin"), &none, BS_ERR_PARSE, "unsupported format", "WAV");
	write_text(tmp_path("fake.mat"), "MATLAB 5.0 MAT-file, truncated right here");
	expect_refused(tmp_path("fake.mat"), &fs, BS_ERR_PARSE, "MATLAB", NULL);
	/* The size cap. */
	bs_signal_request capped = { .fs = 12000, .max_bytes = 1000 };
	expect_refused(excerpt("130"), &capped, BS_ERR_RANGE, "larger than", NULL);
	/* No speed in the file and none given. */
	write_text(tmp_path("nospeed.csv"), "t,DE\n");
	FILE *fp = fopen(tmp_path("nospeed.csv"), "a");
	for (int i = 0; i < 2000; i++)
		fprintf(fp, "%g,%g\n", i / 1000.0, sin(i * 0.3));
	fclose(fp);
	o.rpm = 0;
	rc = bs_measured_analyze(tmp_path("nospeed.csv"), &o, &me, &err);
	assert_int_equal(rc, BS_ERR_INVALID);
	assert_string_equal(err.key, "rpm");
	/* ... and not estimable: no shaft line near the nominal speed. */
	o.rpm_auto = 1;
	rc = bs_measured_analyze(tmp_path("nospeed.csv"), &o, &me, &err);
	assert_int_equal(rc, BS_ERR_INVALID);
	assert_non_null(strstr(err.msg, "cannot be estimated"));
}

static void rpm_estimated_from_the_spectrum(void **state)
{
	(void)state;
	bs_measured_opts o;
	cwru_opts(&o);
	o.rpm_auto = 1;
	o.nominal_rpm = 1750; /* the CSV has no RPM; estimate near 1750 */
	size_t n;
	double *x = read_all(excerpt("169"), &n);
	FILE *fp = fopen(tmp_path("169.csv"), "w");
	fputs("DE\n", fp);
	for (size_t i = 0; i < n; i++)
		fprintf(fp, "%.17g\n", x[i]);
	fclose(fp);
	free(x);
	bs_measured me;
	analyse_ok(tmp_path("169.csv"), &o, &me);
	assert_string_equal(me.rpm_source, "estimated");
	assert_rel(me.rpm, 1796, 0.005);
	assert_true(me.faults[BS_FAULT_BPFI].detected);
	bs_measured_done(&me);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(cwru_excerpts_diagnosed),
		cmocka_unit_test(same_answer_in_every_format),
		cmocka_unit_test(every_mat_version),
		cmocka_unit_test(bad_files_refused),
		cmocka_unit_test(rpm_estimated_from_the_spectrum),
	};
	return cmocka_run_group_tests(tests, setup, teardown);
}
