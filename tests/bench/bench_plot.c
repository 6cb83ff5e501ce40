/*
 * bench_plot.c - how long the figures take to render.
 *
 * The four-panel report of the default scenario (the paper's normal
 * bearing: a 0.35 s window at 100 kHz, 35,000 samples per channel) is
 * rendered to PNG repeatedly after one warm-up render (which also pays for
 * fontconfig's start-up); the target is under 150 ms per figure at the
 * default resolution.  Also prints the other kinds and formats for scale.
 * Prints the median wall time and, beside it, the CPU time of the process
 * (the two differ when other work shares the machine).  Asserts nothing
 * about time.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "bearingsim/bearingsim.h"
#include "plot/figures.h"

#define REPEAT 7

static double clock_ms(clockid_t id)
{
	struct timespec t;
	clock_gettime(id, &t);
	return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

static double cpu_median; /* CPU ms of the last time_kind */

static int cmp(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return x < y ? -1 : x > y;
}

/* Median time of REPEAT renders of kind to path, ms; negative on error. */
static double time_kind(const bs_result *r, const char *kind, const char *path,
			const bs_figure_opts *o)
{
	double t[REPEAT], c[REPEAT];
	bs_error err;
	if (bs_figure_write(r, kind, path, o, &err)) {
		fprintf(stderr, "bench_plot: %s\n", err.msg);
		return -1;
	}
	for (int i = 0; i < REPEAT; i++) {
		double a = clock_ms(CLOCK_MONOTONIC), ca = clock_ms(CLOCK_PROCESS_CPUTIME_ID);
		if (bs_figure_write(r, kind, path, o, &err)) {
			fprintf(stderr, "bench_plot: %s\n", err.msg);
			return -1;
		}
		t[i] = clock_ms(CLOCK_MONOTONIC) - a;
		c[i] = clock_ms(CLOCK_PROCESS_CPUTIME_ID) - ca;
	}
	qsort(t, REPEAT, sizeof t[0], cmp);
	qsort(c, REPEAT, sizeof c[0], cmp);
	cpu_median = c[REPEAT / 2];
	return t[REPEAT / 2];
}

int main(void)
{
	char dir[] = "/tmp/bench_plot.XXXXXX";
	if (!mkdtemp(dir)) {
		perror("bench_plot: mkdtemp");
		return 1;
	}
	bs_scenario sc;
	bs_scenario_default(&sc);
	bs_result r;
	bs_error err;
	if (bs_run(&sc, NULL, &r, &err)) {
		fprintf(stderr, "bench_plot: %s\n", err.msg);
		return 1;
	}
	printf("bench_plot: default scenario, %zu samples per channel, %zu spectrum bins\n",
	       r.trace.n, r.disp.n);

	char path[256];
	int fail = 0;
	bs_figure_opts o;
	memset(&o, 0, sizeof o);
	snprintf(path, sizeof path, "%s/report.png", dir);
	double ms = time_kind(&r, "report", path, &o);
	fail |= ms < 0;
	printf("  report  png  180x140 mm, 200 dpi (default)  %7.1f ms per figure (cpu %.1f ms; target < 150 ms)\n",
	       ms, cpu_median);
	static const double dpis[] = { 100, 300, 600 };
	for (size_t i = 0; i < sizeof dpis / sizeof dpis[0]; i++) {
		o.dpi = dpis[i];
		ms = time_kind(&r, "report", path, &o);
		fail |= ms < 0;
		printf("  report  png  180x140 mm, %3.0f dpi            %7.1f ms (cpu %.1f)\n", dpis[i], ms,
		       cpu_median);
	}
	o.dpi = 0;
	static const char *const ext[] = { "pdf", "svg" };
	for (size_t i = 0; i < 2; i++) {
		snprintf(path, sizeof path, "%s/report.%s", dir, ext[i]);
		ms = time_kind(&r, "report", path, &o);
		fail |= ms < 0;
		printf("  report  %s  180x140 mm                     %7.1f ms (cpu %.1f)\n", ext[i], ms,
		       cpu_median);
	}
	static const char *const kinds[] = { "orbit", "waveform", "spectrum", "envelope" };
	for (size_t i = 0; i < 4; i++) {
		snprintf(path, sizeof path, "%s/%s.png", dir, kinds[i]);
		ms = time_kind(&r, kinds[i], path, &o);
		fail |= ms < 0;
		printf("  %-8s png  default size, 200 dpi         %7.1f ms (cpu %.1f)\n", kinds[i], ms,
		       cpu_median);
	}
	bs_result_done(&r);

	/* Leave nothing behind. */
	static const char *const files[] = { "report.png", "report.pdf", "report.svg", "orbit.png",
					     "waveform.png", "spectrum.png", "envelope.png" };
	for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
		snprintf(path, sizeof path, "%s/%s", dir, files[i]);
		unlink(path);
	}
	rmdir(dir);
	return fail;
}
