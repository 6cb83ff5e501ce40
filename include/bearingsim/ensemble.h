/*
 * ensemble.h - many runs of one scenario from minutely different initial
 * states, and what their spread says about each metric.
 *
 * Where the response is chaotic (MODEL.md, "What the numbers hide"), one run
 * gives one sample of a distribution: member i starts from
 *     x0 + eps L u_i,   y0 + eps L v_i,
 * eps = perturbation, L = max(hypot(x0, y0), 1 um), (u_i, v_i) uniform in
 * [-1, 1]^2 from a counter-based generator keyed by (seed, i), so member i
 * is the same run whatever the thread count or order.  Member 0 is the
 * unperturbed scenario.  Velocities are not perturbed.
 *
 * For each metric of metric_table.h the ensemble reports the median and the
 * 5 % and 95 % percentiles (linear interpolation between order statistics,
 * numpy's default "linear" / Hyndman-Fan type 7), and flags the metric
 * "sensitive" when (p95 - p05) / |median| exceeds the metric's threshold
 * (bs_ensemble_threshold).  The scenario is sensitive when any metric that
 * takes part in the verdict is.
 */
#ifndef BS_ENSEMBLE_H
#define BS_ENSEMBLE_H

#include <stddef.h>
#include <stdint.h>
#include "bearingsim/run.h"
#include "bearingsim/metric_table.h"

#define BS_ENSEMBLE_DEFAULT_PERTURBATION 1e-10
#define BS_ENSEMBLE_DEFAULT_SEED 20240611u
#define BS_ENSEMBLE_MAX_MEMBERS 100000

typedef struct bs_ensemble_opts {
	int members;          /* N >= 1 */
	double perturbation;  /* relative size eps, >= 0 (0: identical members) */
	uint64_t seed;        /* generator key */
	int jobs;             /* worker threads; <= 0: all online cores */
} bs_ensemble_opts;

/* members = 1, perturbation 1e-10, the default seed, jobs = 0. */
void bs_ensemble_opts_default(bs_ensemble_opts *o);

/* Distribution of one metric over the members, SI units. */
typedef struct bs_ensemble_stat {
	double median, p05, p95;
	double min, max;
	double spread;      /* (p95 - p05) / |median|; 0 when all equal; INFINITY if median == 0 */
	double threshold;   /* spread above which the metric is sensitive */
	int verdict;        /* 1 when this metric takes part in the scenario's verdict */
	int sensitive;      /* spread > threshold */
} bs_ensemble_stat;

typedef struct bs_ensemble {
	bs_ensemble_opts opts;    /* as run (jobs resolved) */
	int members;
	size_t n_metrics;         /* = length of the metric table */
	const bs_metric_def *defs;/* the metric table (static) */
	bs_metrics *member;       /* [members] metrics of each member, owned */
	bs_solver_stats *stats;   /* [members] solver statistics, owned */
	bs_ensemble_stat *stat;   /* [n_metrics], in metric-table order, owned */
	int sensitive;            /* any verdict metric sensitive */
	double wall_seconds;      /* elapsed time of the whole ensemble */
	double cpu_seconds;       /* sum of the members' thread CPU times */
} bs_ensemble;

/*
 * Run the ensemble of sc and summarise it into out (free with
 * bs_ensemble_done).  hooks may be NULL; progress is called with the
 * fraction of members finished, from worker threads but never two at once;
 * cancel stops all members promptly (BS_ERR_CANCELLED).  If a member fails,
 * the others are stopped and the error of the lowest-numbered failing member
 * is returned, with "ensemble member i: " before its message.  On error out
 * is empty.  Re-entrant; starts and joins its own threads.
 */
int bs_ensemble_run(const bs_scenario *sc, const bs_ensemble_opts *opts,
		    const bs_run_hooks *hooks, bs_ensemble *out, bs_error *err);

/* Free what out owns; out becomes empty.  Safe on a zeroed struct. */
void bs_ensemble_done(bs_ensemble *out);

/*
 * Initial state of member i (m, m/s): the scenario's, perturbed as above.
 * Deterministic in (seed, i) and independent of everything else.
 */
void bs_ensemble_member_initial(const bs_scenario *sc, const bs_ensemble_opts *opts,
				int i, bs_initial *out);

/*
 * Percentile p in [0, 1] of sorted[0..n-1] (ascending), linear interpolation
 * at rank p (n - 1) as numpy.percentile's default.  NAN when n == 0.
 */
double bs_percentile_sorted(const double *sorted, size_t n, double p);

/*
 * Summarise values[0..n-1] (sorted in place) against a relative threshold.
 * Non-finite values make every statistic NAN and the metric sensitive.
 */
void bs_ensemble_summarise(double *values, size_t n, double threshold,
			   bs_ensemble_stat *out);

/*
 * Relative-spread threshold for the metric with this key, and whether it
 * takes part in the scenario's verdict (*verdict may be NULL).  The numbers
 * and the reasons are in ensemble.c.
 */
double bs_ensemble_threshold(const char *key, int *verdict);

/* Worker threads "jobs <= 0" resolves to: the online cores, at least 1. */
int bs_ensemble_default_jobs(void);

#endif /* BS_ENSEMBLE_H */
