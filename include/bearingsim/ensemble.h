/*
 * ensemble.h - many runs of one scenario from different initial states, and
 * what they say about each metric.  Two kinds answer two questions
 * (doc/model.md, "What the numbers hide" and "Transients"):
 *
 * chaos   Is the run sensitive to a nudge?  Member i starts from
 *             x0 + eps L u_i,   y0 + eps L v_i,
 *         eps = perturbation, L = max(hypot(x0, y0), 1 um); velocities are
 *         not perturbed.  A spread beyond the thresholds means chaos (or a
 *         chaotic transient): the verdict is "sensitive".
 * starts  Which responses does the bearing have?  Member i starts anywhere a
 *         shaft can plausibly be: displacement uniform over the disc of
 *         radius max(clearance, 1 um), each velocity component uniform in
 *         +-clearance x BPFO (the clearance crossed once per ball pass),
 *         and the cage angle at t = 0 (initial.cage_deg) uniform within one
 *         ball pitch, [0, 2 pi / Z): a whole pitch only relabels the balls.
 *         With a defect on a ball the balls differ, so it is uniform in
 *         [0, 2 pi) (bs_ensemble_cage_span).  Members are grouped by PTP of
 *         y (a new group where sorted values jump by more than 1 %); the
 *         verdict lists the distinct responses and how many starts reach
 *         each.
 *
 * Random parts (slip.jitter_pct, noise.*): member i >= 1 of either kind
 * runs with its own random.seed, drawn from (seed, i) and the scenario's
 * random.seed, so an ensemble samples the slip and the noise as well; its
 * spread then includes theirs (bs_ensemble_verdict.random says so).
 *
 * (u_i, v_i, ...) come from a counter-based generator keyed by (seed, i), so
 * member i is the same run whatever the thread count or order.  Member 0 is
 * the scenario's own run in both kinds: its start and its random.seed.
 *
 * For each metric of metric_table.h the ensemble reports the median and the
 * 5 % and 95 % percentiles (linear interpolation between order statistics,
 * numpy's default "linear" / Hyndman-Fan type 7), and flags the metric
 * "sensitive" when (p95 - p05) / |median| exceeds the metric's threshold
 * (bs_ensemble_threshold).  The scenario is sensitive when any metric that
 * takes part in the verdict is (chaos kind only).
 *
 * A metric is bimodal when a median describes neither of two groups of
 * its members, so the modes (each group's median) and their counts are
 * reported.  Two tests, on the sorted values:
 *  - a clear gap: split at the widest gap, each side holds at least 2
 *    members and 10 % of them, and the gap is wider than threshold x
 *    |median| and than twice the wider side's own range;
 *  - a tight cluster the median misses: at least 2 members and 20 % of
 *    them (not all) agree within the threshold (they reached the same
 *    response), at 20 times the sample's mean density or more, and the
 *    median lies outside them; the other group is the rest.
 * Both were calibrated on unimodal samples (uniform, normal, lognormal,
 * exponential; 16 and 32 members): fewer than 1 % are flagged.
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
/* Members the verdicts need: a 5-95 % range that is not the extremes, and
 * room for two groups of at least 2 in the bimodality test.  The CLI's
 * advice and the workbench's default use it. */
#define BS_ENSEMBLE_RECOMMENDED_MEMBERS 16
/* Distinct responses a start-state verdict lists (the rest are counted). */
#define BS_ENSEMBLE_MAX_RESPONSES 6

typedef enum bs_ensemble_kind {
	BS_ENSEMBLE_CHAOS = 0,  /* tiny perturbations: sensitive dependence */
	BS_ENSEMBLE_STARTS      /* plausible starts: coexisting responses */
} bs_ensemble_kind;

typedef struct bs_ensemble_opts {
	int kind;             /* bs_ensemble_kind */
	int members;          /* N >= 1 */
	double perturbation;  /* relative size eps, >= 0 (0: identical members) */
	uint64_t seed;        /* generator key */
	int jobs;             /* worker threads; <= 0: all online cores */
	/* NULL, or bs_run's result for the very scenario of the ensemble
	 * (borrowed): it is member 0, the unperturbed one, and is not run again
	 * (the ensemble's cpu_seconds then leaves it out). */
	const struct bs_result *nominal;
} bs_ensemble_opts;

/* chaos, members = 1, perturbation 1e-10, the default seed, jobs = 0, no nominal. */
void bs_ensemble_opts_default(bs_ensemble_opts *o);

/* Distribution of one metric over the members, SI units. */
typedef struct bs_ensemble_stat {
	double median, p05, p95;
	double min, max;
	double spread;      /* (p95 - p05) / |median|; 0 when all equal; INFINITY if median == 0 */
	double threshold;   /* spread above which the metric is sensitive */
	int verdict;        /* 1 when this metric takes part in the scenario's verdict */
	int sensitive;      /* spread > threshold */
	int bimodal;        /* two groups with a clear gap (see above) */
	double mode[2];     /* bimodal: median of the lower and the upper group */
	int mode_count[2];  /* bimodal: members in each */
} bs_ensemble_stat;

/* One distinct response of a start-state ensemble. */
typedef struct bs_ensemble_response {
	double y_ptp;       /* median PTP of y of its members, m */
	int count;          /* members that reach it */
	int cls, period;    /* response class and period of its first member */
} bs_ensemble_response;

/*
 * What an ensemble contributes to a result's caveats (caveats.h): a plain
 * value, so a front-end can keep it without the members.
 */
typedef struct bs_ensemble_verdict {
	int kind;                 /* bs_ensemble_kind */
	int members;
	double perturbation;      /* chaos kind */
	int sensitive;            /* chaos kind: any verdict metric sensitive */
	int random;               /* the scenario has random parts (slip jitter, noise),
				   * so members differ in their seeds too */
	char worst_key[32];       /* verdict metric furthest over its threshold */
	double worst_spread, worst_threshold;
	int bimodal;              /* how many verdict metrics are bimodal */
	char bimodal_key[32];     /* PTP of y if it is one, else the first one */
	double mode[2];           /* its modes, SI */
	int mode_count[2];
	int n_responses;          /* starts kind: distinct responses (listed <= MAX) */
	bs_ensemble_response response[BS_ENSEMBLE_MAX_RESPONSES]; /* most common first */
} bs_ensemble_verdict;

typedef struct bs_ensemble {
	bs_ensemble_opts opts;    /* as run (jobs resolved) */
	int members;
	size_t n_metrics;         /* = length of the metric table */
	const bs_metric_def *defs;/* the metric table (static) */
	bs_metrics *member;       /* [members] metrics of each member, owned */
	bs_initial *initial;      /* [members] initial state of each member, owned */
	int *seed;                /* [members] random.seed of each member, owned */
	bs_solver_stats *stats;   /* [members] solver statistics, owned */
	bs_ensemble_stat *stat;   /* [n_metrics], in metric-table order, owned */
	int sensitive;            /* any verdict metric sensitive (chaos kind) */
	bs_ensemble_verdict verdict;
	bs_caveats caveats;       /* member 0's (the scenario's own run) verdict
				   * with the ensemble's findings (caveats.h) */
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
 * Initial state of member i (m, m/s, cage angle in rad) for the ensemble's
 * kind, as above.  Deterministic in (seed, i) and the scenario, independent
 * of everything else.
 */
void bs_ensemble_member_initial(const bs_scenario *sc, const bs_ensemble_opts *opts,
				int i, bs_initial *out);

/* random.seed of member i: the scenario's for i = 0, else one drawn from
 * (opts->seed, i, sc->random.seed), in 0 to 2147483647. */
int bs_ensemble_member_seed(const bs_scenario *sc, const bs_ensemble_opts *opts, int i);

/* The scenario member i runs: sc with member i's initial state and seed. */
void bs_ensemble_member(const bs_scenario *sc, const bs_ensemble_opts *opts, int i,
			bs_scenario *out);

/* Range (rad) a start-state ensemble draws the cage angle from: one ball
 * pitch, 2 pi / Z, or a full turn when a defect is on a ball. */
double bs_ensemble_cage_span(const bs_scenario *sc);

/* "chaos", "starts"; bs_ensemble_kind_parse gives -1 for anything else. */
const char *bs_ensemble_kind_name(int kind);
int bs_ensemble_kind_parse(const char *name);

/*
 * Group sorted values[0..n-1] (ascending, finite) where consecutive values
 * differ by more than rel x the larger magnitude; writes each group's first
 * index into starts[0..max-1] and returns the number of groups (which may
 * exceed max; only max starts are written).
 */
int bs_ensemble_groups(const double *sorted, int n, double rel, int *starts, int max);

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
