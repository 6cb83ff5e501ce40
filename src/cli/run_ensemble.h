/*
 * run_ensemble.h - the `bearingsim run` options that ask how far a number
 * can be trusted, and their output:
 *     --ensemble N          N runs from other initial states (ensemble.h)
 *     --ensemble-kind K     chaos (tiny perturbations, default) or starts
 *                           (plausible starts: which responses exist)
 *     --perturbation X      chaos: their relative size (default 1e-10)
 *     --jobs J, -j J        threads for the ensemble (default: all cores)
 *     --check-convergence   the run again, refined, metric by metric
 *                           (convergence.h)
 *
 *     bs_cli_trust t;  bs_cli_trust_init(&t);
 *     ... in the command's bs_cli_spec:  bs_cli_trust_group(&t)
 *     ... after the main run r:  rc = bs_cli_trust_run(&t, &sc, &r, quiet);
 *     ... table:               bs_cli_trust_print(stdout, &t, utf8);
 *     ... JSON (inside the top-level object):  bs_cli_trust_json(&j, &t);
 *     bs_cli_trust_done(&t);
 */
#ifndef BS_CLI_RUN_ENSEMBLE_H
#define BS_CLI_RUN_ENSEMBLE_H

#include <stdio.h>
#include "bearingsim/convergence.h"
#include "bearingsim/ensemble.h"
#include "cli/options.h"
#include "io/json.h"

typedef struct bs_cli_trust {
	/* options */
	int members;            /* --ensemble N; 0 = none */
	int kind;               /* --ensemble-kind, bs_ensemble_kind */
	int kind_given;
	double perturbation;    /* --perturbation X */
	int perturbation_given;
	int jobs;               /* --jobs J; 0 = all cores */
	int check_convergence;  /* --check-convergence */
	bs_display_prefs display; /* the scenario's, for the tables */
	/* results (valid after bs_cli_trust_run returned 0) */
	int have_ensemble, have_convergence;
	bs_ensemble ensemble;
	bs_convergence convergence;
} bs_cli_trust;

/* Defaults: no ensemble, perturbation 1e-10, all cores, no check. */
void bs_cli_trust_init(bs_cli_trust *t);

/* The options above as a group for a command's bs_cli_spec (options.h). */
bs_cli_group bs_cli_trust_group(bs_cli_trust *t);

/* Check option combinations after parsing; prints and returns 2 if wrong. */
int bs_cli_trust_check(const bs_cli_trust *t);

/* 1 when any of the options asks for extra runs. */
int bs_cli_trust_wanted(const bs_cli_trust *t);

/*
 * Run the ensemble and/or the convergence check for sc, with a progress bar
 * (nominal, bs_run's result for sc or NULL, is the ensemble's member 0)
 * on stderr (unless quiet) and Ctrl-C cancelling.  Prints errors to stderr
 * and returns the process exit status (0 on success).
 */
int bs_cli_trust_run(bs_cli_trust *t, const bs_scenario *sc, const bs_result *nominal,
		     int quiet);

/* The ensemble and convergence tables, with their plain-words verdicts. */
void bs_cli_trust_print(FILE *fp, const bs_cli_trust *t, int utf8);

/*
 * The caveats of r with what the ensemble and the convergence check found
 * (those that ran), into out.
 */
void bs_cli_trust_caveats(const bs_cli_trust *t, const bs_result *r, bs_caveats *out);

/*
 * JSON members "ensemble" and "convergence" (only those that ran), SI units:
 *   ensemble: kind, members, perturbation, seed, jobs, wall_seconds,
 *             sensitive, responses [{y_ptp, count, class, period}] (starts),
 *             per metric key {median, p05, p95, min, max, spread, threshold,
 *             sensitive, bimodal[, modes [{value, count}]]}, and runs: one
 *             object per member {member, seed, initial {x, y, vx, vy, cage},
 *             response {class, period}, metrics {key: value}};
 *   convergence: coarse {method, rtol, atol_m, step_s}, fine {...},
 *             threshold, converged, and per metric key {coarse, fine,
 *             relative_change, converged}.
 */
void bs_cli_trust_json(bs_json *j, const bs_cli_trust *t);

/*
 * "sensitive" when the ensemble flagged metric k (index into
 * bs_metric_defs), "not converged" when the check failed it, else NULL:
 * for a front-end that marks the single-run number where it is shown.
 */
const char *bs_cli_trust_flag(const bs_cli_trust *t, size_t k);

/* Free the results. */
void bs_cli_trust_done(bs_cli_trust *t);

#endif /* BS_CLI_RUN_ENSEMBLE_H */
