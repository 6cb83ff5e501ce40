/*
 * bench_core.c - the paper's case end to end (integrate 0.7 s, all metrics,
 * both spectra) at dt = 1e-5 and 1e-6: thread CPU time per run, simulated
 * seconds per CPU second, and the process's memory peak.
 *
 * Targets (issue 2): under 10 ms at 1e-5, under 60 ms at 1e-6.  The first
 * run of a process also pays FFTW's one-time planner start-up, reported
 * separately; sweeps, ensembles and the workbench pay it once.
 */
#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>

#include "bearingsim/bearingsim.h"

enum { REPEATS = 15 };

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

static long peak_rss_kib(void)
{
	struct rusage ru;
	getrusage(RUSAGE_SELF, &ru);
	return ru.ru_maxrss;
}

static int bench(const char *label, double step, double *first_ms)
{
	bs_scenario sc;
	bs_scenario_default(&sc);
	sc.solver.method = BS_METHOD_RK4; /* the paper's scheme */
	sc.solver.step = step;
	double ms[REPEATS];
	for (int i = 0; i < REPEATS; i++) {
		bs_result r;
		bs_error err;
		if (bs_run(&sc, NULL, &r, &err)) {
			fprintf(stderr, "bench_core: %s\n", err.msg);
			return 1;
		}
		ms[i] = r.cpu_seconds * 1e3;
		bs_result_done(&r);
	}
	if (first_ms)
		*first_ms = ms[0];
	qsort(ms + 1, REPEATS - 1, sizeof ms[0], cmp_double);
	double median = ms[REPEATS / 2];
	printf("  %-34s median %7.2f ms CPU (min %6.2f, max %6.2f)   %6.1f simulated s per CPU s\n",
	       label, median, ms[1], ms[REPEATS - 1], bs_scenario_duration(&sc) / (median / 1e3));
	return 0;
}

int main(void)
{
	double first;
	printf("bench_core: paper case, half-sine 0.5 mm, rk4, 0.7 s, metrics + both spectra, "
	       "%d runs each\n", REPEATS);
	if (bench("dt = 1e-5 s", 1e-5, &first))
		return 1;
	printf("  %-34s %7.2f ms CPU (FFTW planner start-up, page faults)\n",
	       "  first run of the process", first);
	long rss5 = peak_rss_kib();
	if (bench("dt = 1e-6 s", 1e-6, NULL))
		return 1;
	printf("  memory peak (max RSS): %.1f MiB after dt = 1e-5, %.1f MiB after dt = 1e-6\n",
	       rss5 / 1024.0, peak_rss_kib() / 1024.0);
	return 0;
}
