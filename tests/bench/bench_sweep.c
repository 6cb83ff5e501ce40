/*
 * bench_sweep.c - speed of `bearingsim sweep` (issue 6): the paper's
 * 14-point defect-length study (examples/paper/length-study.cfg: 7 lengths
 * x 2 defect functions, paper scheme) on 1 and 2 threads, the speed-up, and
 * the same study as 8-member ensembles.  Prints, asserts nothing.
 * Target: the 14-point study under 0.3 s wall on a 2-core machine.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bearingsim/bearingsim.h"
#include "bearingsim/sweep.h"
#include "config/scenario_file.h"
#include "config/sweep_file.h"

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void die(const char *what, const bs_error *err)
{
	fprintf(stderr, "bench_sweep: %s: %s\n", what, err->msg);
	exit(1);
}

/* Best of reps wall times (s) of the whole study; cpu gets the summed point CPU. */
static double time_study(const bs_sweep_grid *g, const bs_scenario *base, int jobs,
			 int ensemble, int reps, double *cpu, bs_sweep_row *rows)
{
	size_t n = bs_sweep_grid_size(g);
	double best = INFINITY;
	for (int r = 0; r < reps; r++) {
		bs_sweep_opts o = { .jobs = jobs, .ensemble = ensemble };
		bs_error err;
		double t0 = now();
		if (bs_sweep_run(g, base, NULL, 0, &o, rows, &err))
			die("sweep", &err);
		double t = now() - t0;
		best = fmin(best, t);
		*cpu = 0;
		for (size_t j = 0; j < n; j++)
			*cpu += rows[j].cpu_seconds;
		if (r + 1 < reps)
			bs_sweep_rows_done(rows, n);
	}
	return best;
}

int main(void)
{
	const char *src = getenv("BS_SRCDIR");
	if (!src)
		src = ".";
	/* Presets from the source tree (the bench runs from the build directory). */
	if (!getenv("BEARINGSIM_DATADIR"))
		setenv("BEARINGSIM_DATADIR", src, 1);
	char path[2048];
	snprintf(path, sizeof path, "%s/examples/paper/length-study.cfg", src);

	bs_error err;
	bs_scenario base;
	bs_scenario_default(&base);
	if (bs_scenario_load_file(&base, path, &err))
		die(path, &err);
	bs_sweep_file sf;
	if (bs_sweep_file_load(path, &sf, &err))
		die(path, &err);
	bs_sweep_grid g;
	bs_sweep_grid_init(&g);
	for (int i = 0; i < sf.nvary; i++)
		if (bs_sweep_grid_add(&g, sf.vary[i], &err))
			die(sf.vary[i], &err);
	bs_sweep_file_done(&sf);
	size_t n = bs_sweep_grid_size(&g);
	bs_sweep_row *rows = calloc(n, sizeof *rows);
	if (!rows)
		return 1;

	printf("bench_sweep: the paper's defect-length study, %zu points (%s, step %g s, "
	       "%g s simulated, %d online cores)\n", n, bs_method_name(base.solver.method),
	       base.solver.step, base.solver.duration, bs_sweep_default_jobs());
	/* 1 and 2 jobs alternate, so a change in the machine's load hits both. */
	double t1 = INFINITY, t2 = INFINITY, cpu1 = INFINITY, cpu2 = INFINITY, c;
	for (int rep = 0; rep < 7; rep++) {
		t1 = fmin(t1, time_study(&g, &base, 1, 1, 1, &c, rows));
		cpu1 = fmin(cpu1, c);
		bs_sweep_rows_done(rows, n);
		t2 = fmin(t2, time_study(&g, &base, 2, 1, 1, &c, rows));
		cpu2 = fmin(cpu2, c);
		if (rep < 6)
			bs_sweep_rows_done(rows, n);
	}
	printf("  1 job : %7.1f ms wall (best of 7), %6.1f ms CPU, %5.1f ms per point\n",
	       t1 * 1e3, cpu1 * 1e3, cpu1 * 1e3 / (double)n);
	printf("  2 jobs: %7.1f ms wall (best of 7), %6.1f ms CPU   target < 300 ms: %s\n",
	       t2 * 1e3, cpu2 * 1e3, t2 < 0.3 ? "met" : "MISSED");
	printf("  speed-up 1 -> 2 jobs: %.2fx (parallel efficiency %.0f %%)\n", t1 / t2,
	       50 * t1 / t2);

	/* The numbers the study prints, as a check that the bench ran the paper's case. */
	size_t k_ptp = (size_t)(bs_metric_find("acc_ptp") - bs_metric_defs(NULL));
	size_t k_env = (size_t)(bs_metric_find("env_line") - bs_metric_defs(NULL));
	printf("  Ld 0.5 mm: PTPAY rectangular %.2f, half-sine %.3f m/s^2 "
	       "(paper 97.758, 51.167); envelope line %.4f, %.5f m/s^2 (paper 0.18, 0.00995)\n",
	       rows[4].value[k_ptp], rows[5].value[k_ptp], rows[4].value[k_env],
	       rows[5].value[k_env]);
	bs_sweep_rows_done(rows, n);

	double cpue;
	double te = time_study(&g, &base, 2, 8, 1, &cpue, rows);
	size_t sensitive = 0;
	for (size_t j = 0; j < n; j++)
		sensitive += rows[j].any_sensitive;
	printf("  --ensemble 8, 2 jobs: %.2f s wall, %.2f s CPU (%zu runs); %zu of %zu points "
	       "sensitive\n", te, cpue, 8 * n, sensitive, n);
	bs_sweep_rows_done(rows, n);
	free(rows);
	bs_sweep_grid_done(&g);
	return 0;
}
