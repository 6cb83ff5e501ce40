/*
 * convergence.h - is a number a property of the model or of the step size?
 *
 * Runs a scenario twice, as given ("coarse") and refined ("fine": dp54 with
 * rtol and atol_m divided by 100 (or down to the finest rtol allowed, 1e-14); rk4 and rk4-aligned with half the step,
 * the trace kept at the coarse run's sample rate so both analyse the same
 * grid), and reports per metric of metric_table.h the relative change
 * |fine - coarse| / |fine| and whether it is below the threshold.
 *
 * A chaotic case does not converge in this sense at any tolerance (the
 * refinement acts like a perturbation of the initial state); use an
 * ensemble there (ensemble.h).
 */
#ifndef BS_CONVERGENCE_H
#define BS_CONVERGENCE_H

#include <stddef.h>
#include "bearingsim/run.h"
#include "bearingsim/metric_table.h"

/* Relative change below which a metric counts as converged: 0.1 %. */
#define BS_CONVERGENCE_DEFAULT_THRESHOLD 1e-3

typedef struct bs_convergence_metric {
	double coarse, fine;     /* SI units */
	double relative_change;  /* |fine - coarse| / |fine|; 0 when both are 0 */
	int verdict;             /* 1 when the metric takes part in the verdict */
	int converged;           /* relative_change <= threshold */
} bs_convergence_metric;

typedef struct bs_convergence {
	bs_scenario coarse_sc, fine_sc;   /* the two scenarios as run */
	double threshold;                 /* as used */
	size_t n_metrics;
	const bs_metric_def *defs;        /* the metric table (static) */
	bs_convergence_metric *metric;    /* [n_metrics], owned */
	bs_solver_stats coarse_stats, fine_stats;
	int converged;                    /* every verdict metric converged */
	double cpu_seconds;               /* both runs */
} bs_convergence;

/*
 * The refined scenario of sc (see above).  Returns BS_OK, or BS_ERR_RANGE
 * when sc is already at the finest step or tolerance the parameter table
 * allows (err names the parameter).
 */
int bs_convergence_refine(const bs_scenario *sc, bs_scenario *fine, bs_error *err);

/*
 * Run sc and its refinement (the two in parallel threads) and compare.
 * threshold <= 0 means BS_CONVERGENCE_DEFAULT_THRESHOLD.  hooks may be NULL;
 * progress follows the fine run and is called from a worker thread; cancel
 * stops both (BS_ERR_CANCELLED).  On error out is empty.  Free with
 * bs_convergence_done.  Re-entrant.
 */
int bs_convergence_run(const bs_scenario *sc, double threshold, const bs_run_hooks *hooks,
		       bs_convergence *out, bs_error *err);

/* Free what out owns; out becomes empty.  Safe on a zeroed struct. */
void bs_convergence_done(bs_convergence *out);

#endif /* BS_CONVERGENCE_H */
