/*
 * run_ensemble.c - `bearingsim run --ensemble / --check-convergence`:
 * options, runs with progress and cancel, tables and JSON (run_ensemble.h).
 */
#include "cli/run_ensemble.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "cli/commands.h"
#include "cli/options.h"
#include "cli/progress.h"
#include "io/report_json.h"
#include "cli/signals.h"
#include "io/display_units.h"

/* Fewer members than this give a rough 5-95 % range and too few for the
 * bimodality test (ensemble.h). */
#define FEW_MEMBERS BS_ENSEMBLE_RECOMMENDED_MEMBERS

void bs_cli_trust_init(bs_cli_trust *t)
{
	memset(t, 0, sizeof *t);
	t->perturbation = BS_ENSEMBLE_DEFAULT_PERTURBATION;
}

static int set_members(void *ctx, const bs_cli_option *opt, const char *v, const char *cmd)
{
	bs_cli_trust *t = ctx;
	return bs_cli_parse_int(cmd, opt->name, v, 2, BS_ENSEMBLE_MAX_MEMBERS, &t->members);
}

static int set_perturbation(void *ctx, const bs_cli_option *opt, const char *v, const char *cmd)
{
	bs_cli_trust *t = ctx;
	t->perturbation_given = 1;
	return bs_cli_parse_double(cmd, opt->name, v, 0, 1e-2, "a number from 0 to 0.01 "
				   "(relative size of the change to x0, y0)", &t->perturbation);
}

static int set_kind(void *ctx, const bs_cli_option *opt, const char *v, const char *cmd)
{
	bs_cli_trust *t = ctx;
	t->kind = bs_ensemble_kind_parse(v);
	t->kind_given = 1;
	if (t->kind >= 0)
		return 0;
	fprintf(stderr, "bearingsim %s: %s %s: give chaos (tiny perturbations: is it sensitive?) "
		"or starts (plausible starts: which responses exist?)\n", cmd, opt->name, v);
	return -1;
}

/* BS_ENSEMBLE_RECOMMENDED_MEMBERS as text, for the help. */
#define STR_(x) #x
#define STR(x) STR_(x)

static const bs_cli_option trust_options[] = {
	{ "--ensemble", NULL, BS_ARG_REQUIRED, "N", NULL,
	  "also run N members from other initial states; report\n"
	  "the median and 5-95 % range of every metric, and\n"
	  "modes where a metric is bimodal; N >= " STR(BS_ENSEMBLE_RECOMMENDED_MEMBERS)
	  " recommended\n(the range and the bimodality test need it)", set_members, 0 },
	{ "--ensemble-kind", NULL, BS_ARG_REQUIRED, "K", NULL,
	  "chaos (default): x0, y0 perturbed by --perturbation;\n"
	  "verdict: sensitive or not (chaotic)\n"
	  "starts: displacement anywhere in the clearance, small\n"
	  "velocities; verdict: the distinct responses and how\n"
	  "many starts reach each", set_kind, 0 },
	{ "--perturbation", NULL, BS_ARG_REQUIRED, "X", NULL,
	  "chaos: relative size of the perturbation of x0, y0", set_perturbation, 0 },
	{ "--jobs", "-j", BS_ARG_REQUIRED, "N", NULL,
	  "ensemble threads (default: all cores); results do\nnot depend on it",
	  bs_cli_store_jobs, offsetof(bs_cli_trust, jobs) },
	{ "--check-convergence", NULL, BS_ARG_NONE, NULL, NULL,
	  "run again refined (dp54: rtol and atol_m / 100;\nrk4*: step / 2) and report each "
	  "metric's change", bs_cli_store_true, offsetof(bs_cli_trust, check_convergence) },
};

#undef STR
#undef STR_

bs_cli_group bs_cli_trust_group(bs_cli_trust *t)
{
	return (bs_cli_group){ trust_options, sizeof trust_options / sizeof trust_options[0], t };
}

int bs_cli_trust_check(const bs_cli_trust *t)
{
	if (t->perturbation_given && !t->members) {
		fprintf(stderr, "bearingsim run: --perturbation needs --ensemble N\n");
		return BS_EXIT_USAGE;
	}
	if (t->kind_given && !t->members) {
		fprintf(stderr, "bearingsim run: --ensemble-kind needs --ensemble N\n");
		return BS_EXIT_USAGE;
	}
	if (t->perturbation_given && t->kind == BS_ENSEMBLE_STARTS) {
		fprintf(stderr, "bearingsim run: --perturbation applies to --ensemble-kind chaos; "
			"starts draws whole initial states\n");
		return BS_EXIT_USAGE;
	}
	return 0;
}

int bs_cli_trust_wanted(const bs_cli_trust *t)
{
	return t->members > 0 || t->check_convergence;
}

int bs_cli_trust_run(bs_cli_trust *t, const bs_scenario *sc, const bs_result *nominal,
		     int quiet)
{
	bs_error err;
	int rc;
	t->display = sc->display;
	bs_signals_install();
	if (t->members) {
		bs_ensemble_opts o;
		bs_ensemble_opts_default(&o);
		o.members = t->members;
		o.kind = t->kind;
		o.perturbation = t->perturbation;
		o.jobs = t->jobs;
		o.nominal = nominal;
		bs_progress bar;
		bs_progress_init(&bar, "ensemble", quiet);
		bs_run_hooks h = { bs_progress_hook, &bar, &bs_interrupted };
		rc = bs_ensemble_run(sc, &o, &h, &t->ensemble, &err);
		bs_progress_done(&bar);
		if (rc) {
			fprintf(stderr, "bearingsim: %s\n", err.msg[0] ? err.msg : bs_strerror(rc));
			return bs_exit_status(rc);
		}
		t->have_ensemble = 1;
	}
	if (t->check_convergence) {
		bs_progress bar;
		bs_progress_init(&bar, "convergence check", quiet);
		bs_run_hooks h = { bs_progress_hook, &bar, &bs_interrupted };
		rc = bs_convergence_run(sc, 0, &h, &t->convergence, &err);
		bs_progress_done(&bar);
		if (rc) {
			fprintf(stderr, "bearingsim: --check-convergence: %s\n",
				err.msg[0] ? err.msg : bs_strerror(rc));
			bs_cli_trust_done(t);
			return bs_exit_status(rc);
		}
		t->have_convergence = 1;
	}
	return 0;
}

static void print_value(FILE *fp, double v)
{
	if (!isfinite(v))
		fprintf(fp, " %11s", "-");
	else
		fprintf(fp, " %11.5g", v);
}

static void print_percent(FILE *fp, double r)
{
	if (!isfinite(r))
		fprintf(fp, " %9s", "inf");
	else if (r == 0)
		fprintf(fp, " %9s", "0");
	else if (r < 1e-4)
		fprintf(fp, " %9.1e", r);
	else
		fprintf(fp, " %8.3g%%", 100 * r);
}

static void pad_unit(FILE *fp, const char *u)
{
	fprintf(fp, " %s", u);
	for (int w = bs_display_width(u); w < 6; w++)
		fputc(' ', fp);
}

static void print_ensemble(FILE *fp, const bs_ensemble *e, const bs_display_prefs *prefs,
			   int utf8)
{
	if (e->opts.kind == BS_ENSEMBLE_STARTS)
		fprintf(fp, "\nEnsemble  starts: %d members from anywhere in the clearance with "
			"small velocities, %d threads, %.2f s\n", e->members, e->opts.jobs,
			e->wall_seconds);
	else
		fprintf(fp, "\nEnsemble  chaos: %d members, x0 and y0 perturbed by up to %g "
			"(relative), %d threads, %.2f s\n", e->members, e->opts.perturbation,
			e->opts.jobs, e->wall_seconds);
	fprintf(fp, "  %-28s %-6s %11s %11s %11s %9s\n", "metric", "unit", "median", "5 %",
		"95 %", "spread");
	for (size_t k = 0; k < e->n_metrics; k++) {
		const bs_metric_def *d = &e->defs[k];
		const bs_ensemble_stat *s = &e->stat[k];
		char label[64];
		const char *unit;
		double scale = bs_display_metric(d, prefs, utf8, &unit);
		bs_display_text(d->label, utf8, label, sizeof label);
		fprintf(fp, "  %-*s", 28 + (int)strlen(label) - bs_display_width(label), label);
		pad_unit(fp, unit);
		print_value(fp, s->median * scale);
		print_value(fp, s->p05 * scale);
		print_value(fp, s->p95 * scale);
		print_percent(fp, s->spread);
		if (s->sensitive && s->verdict && e->opts.kind == BS_ENSEMBLE_CHAOS)
			fprintf(fp, "  sensitive (> %g %%)", 100 * s->threshold);
		if (s->bimodal)
			fprintf(fp, "  bimodal: %.5g (%d), %.5g (%d)", s->mode[0] * scale,
				s->mode_count[0], s->mode[1] * scale, s->mode_count[1]);
		fputc('\n', fp);
	}
	if (e->opts.kind == BS_ENSEMBLE_STARTS) {
		const bs_ensemble_verdict *v = &e->verdict;
		fprintf(fp, "Verdict: %d distinct response%s by PTP of y:\n", v->n_responses,
			v->n_responses == 1 ? "" : "s");
		int shown = v->n_responses < BS_ENSEMBLE_MAX_RESPONSES ? v->n_responses
								      : BS_ENSEMBLE_MAX_RESPONSES;
		for (int i = 0; i < shown; i++)
			fprintf(fp, "  %9.4g %s  %d of %d starts  (%s, period-%d)\n",
				v->response[i].y_ptp * 1e6, bs_display_unit("um", utf8),
				v->response[i].count, e->members,
				bs_response_class_name(v->response[i].cls), v->response[i].period);
		if (v->n_responses > shown)
			fprintf(fp, "  ... and %d more\n", v->n_responses - shown);
	} else if (e->sensitive)
		fprintf(fp, "Verdict: SENSITIVE. Runs that differ by %g in the initial state\n"
			"  give visibly different numbers: the response is chaotic, or still in a\n"
			"  chaotic transient, over this window. A single run is one sample: quote\n"
			"  the median and the 5-95 %% range, and trust most the metrics not marked\n"
			"  sensitive.\n", e->opts.perturbation);
	else
		fprintf(fp, "Verdict: not sensitive. All %d members agree within the thresholds\n"
			"  (1 %%; 5 %% for crest factor and kurtosis): the numbers do not depend on\n"
			"  the initial state. Whether they depend on the step or the tolerance is\n"
			"  what --check-convergence tells.\n", e->members);
	if (e->members < FEW_MEMBERS)
		fprintf(fp, "Note: with %d members the 5-95 %% range is rough; use "
			"--ensemble %d or more.\n", e->members, FEW_MEMBERS);
}

static void describe_solver(FILE *fp, const bs_scenario *sc)
{
	if (sc->solver.method == BS_METHOD_DP54)
		fprintf(fp, "dp54 rtol %g, atol_m %g", sc->solver.rtol, sc->solver.atol);
	else
		fprintf(fp, "%s step %g s", bs_method_name(sc->solver.method), sc->solver.step);
}

static void print_convergence(FILE *fp, const bs_convergence *c, int utf8)
{
	fprintf(fp, "\nConvergence  ");
	describe_solver(fp, &c->coarse_sc);
	fprintf(fp, "  ->  ");
	describe_solver(fp, &c->fine_sc);
	fprintf(fp, "\n  %-28s %-6s %11s %11s %9s\n", "metric", "unit", "as run", "refined",
		"change");
	for (size_t k = 0; k < c->n_metrics; k++) {
		const bs_metric_def *d = &c->defs[k];
		const bs_convergence_metric *m = &c->metric[k];
		char label[64];
		const char *unit;
		double scale = bs_display_metric(d, &c->coarse_sc.display, utf8, &unit);
		bs_display_text(d->label, utf8, label, sizeof label);
		fprintf(fp, "  %-*s", 28 + (int)strlen(label) - bs_display_width(label), label);
		pad_unit(fp, unit);
		print_value(fp, m->coarse * scale);
		print_value(fp, m->fine * scale);
		print_percent(fp, m->relative_change);
		if (m->verdict && !m->converged)
			fprintf(fp, "  not converged");
		fputc('\n', fp);
	}
	if (c->converged)
		fprintf(fp, "Verdict: converged. Refining changes no metric by more than %g %%.\n",
			100 * c->threshold);
	else
		fprintf(fp, "Verdict: NOT converged. Refining changes some metrics by more than\n"
			"  %g %%: tighten solver.rtol and solver.atol_m (dp54) or shorten\n"
			"  solver.step_s and check again. If the change stays large at every\n"
			"  setting the case is chaotic, and --ensemble gives the honest answer.\n",
			100 * c->threshold);
	fprintf(fp, "Solver   %ld -> %ld steps, %.2f s CPU for both\n", c->coarse_stats.steps,
		c->fine_stats.steps, c->cpu_seconds);
}

void bs_cli_trust_print(FILE *fp, const bs_cli_trust *t, int utf8)
{
	if (t->have_ensemble)
		print_ensemble(fp, &t->ensemble, &t->display, utf8);
	if (t->have_convergence)
		print_convergence(fp, &t->convergence, utf8);
}

static void json_solver(bs_json *j, const char *key, const bs_scenario *sc)
{
	bs_json_object_begin(j, key);
	bs_json_string(j, "method", bs_method_name(sc->solver.method));
	bs_json_number(j, "rtol", sc->solver.rtol);
	bs_json_number(j, "atol_m", sc->solver.atol);
	bs_json_number(j, "step_s", sc->solver.step);
	bs_json_object_end(j);
}

static void json_stats(bs_json *j, const char *key, const bs_solver_stats *st)
{
	bs_json_object_begin(j, key);
	bs_json_stats(j, st);
	bs_json_object_end(j);
}

static void json_responses(bs_json *j, const bs_ensemble_verdict *v)
{
	bs_json_array_begin(j, "responses");
	int shown = v->n_responses < BS_ENSEMBLE_MAX_RESPONSES ? v->n_responses
							      : BS_ENSEMBLE_MAX_RESPONSES;
	for (int i = 0; i < shown; i++) {
		bs_json_object_begin(j, NULL);
		bs_json_number(j, "y_ptp", v->response[i].y_ptp);
		bs_json_int(j, "count", v->response[i].count);
		bs_json_string(j, "class", bs_response_class_name(v->response[i].cls));
		bs_json_int(j, "period", v->response[i].period);
		bs_json_object_end(j);
	}
	bs_json_array_end(j);
	bs_json_int(j, "distinct_responses", v->n_responses);
}

/* Every member: its start, its response class and all its metrics. */
static void json_runs(bs_json *j, const bs_ensemble *e)
{
	bs_json_array_begin(j, "runs");
	for (int i = 0; i < e->members; i++) {
		bs_json_object_begin(j, NULL);
		bs_json_int(j, "member", i);
		bs_json_int(j, "seed", e->seed[i]);
		bs_json_object_begin(j, "initial");
		bs_json_number(j, "x", e->initial[i].x);
		bs_json_number(j, "y", e->initial[i].y);
		bs_json_number(j, "vx", e->initial[i].vx);
		bs_json_number(j, "vy", e->initial[i].vy);
		bs_json_number(j, "cage", e->initial[i].cage);
		bs_json_object_end(j);
		bs_json_object_begin(j, "response");
		bs_json_string(j, "class", bs_response_class_name(e->member[i].response.cls));
		bs_json_int(j, "period", e->member[i].response.period);
		bs_json_object_end(j);
		bs_json_object_begin(j, "metrics");
		for (size_t k = 0; k < e->n_metrics; k++)
			bs_json_number(j, e->defs[k].key, e->defs[k].get(&e->member[i]));
		bs_json_object_end(j);
		bs_json_object_end(j);
	}
	bs_json_array_end(j);
}

void bs_cli_trust_caveats(const bs_cli_trust *t, const bs_result *r, bs_caveats *out)
{
	bs_caveats_build(out, r, t->have_ensemble ? &t->ensemble.verdict : NULL,
			 t->have_convergence ? &t->convergence : NULL);
}

void bs_cli_trust_json(bs_json *j, const bs_cli_trust *t)
{
	if (t->have_ensemble) {
		const bs_ensemble *e = &t->ensemble;
		bs_json_object_begin(j, "ensemble");
		bs_json_string(j, "kind", bs_ensemble_kind_name(e->opts.kind));
		bs_json_int(j, "members", e->members);
		bs_json_number(j, "perturbation", e->opts.perturbation);
		bs_json_int(j, "seed", (long long)e->opts.seed);
		bs_json_int(j, "jobs", e->opts.jobs);
		bs_json_number(j, "wall_seconds", e->wall_seconds);
		bs_json_bool(j, "sensitive", e->sensitive);
		if (e->opts.kind == BS_ENSEMBLE_STARTS)
			json_responses(j, &e->verdict);
		for (size_t k = 0; k < e->n_metrics; k++) {
			const bs_ensemble_stat *s = &e->stat[k];
			bs_json_object_begin(j, e->defs[k].key);
			bs_json_number(j, "median", s->median);
			bs_json_number(j, "p05", s->p05);
			bs_json_number(j, "p95", s->p95);
			bs_json_number(j, "min", s->min);
			bs_json_number(j, "max", s->max);
			bs_json_number(j, "spread", s->spread);
			bs_json_number(j, "threshold", s->threshold);
			bs_json_bool(j, "sensitive", e->opts.kind == BS_ENSEMBLE_CHAOS &&
						     s->verdict && s->sensitive);
			bs_json_bool(j, "bimodal", s->bimodal);
			if (s->bimodal) {
				bs_json_array_begin(j, "modes");
				for (int m = 0; m < 2; m++) {
					bs_json_object_begin(j, NULL);
					bs_json_number(j, "value", s->mode[m]);
					bs_json_int(j, "count", s->mode_count[m]);
					bs_json_object_end(j);
				}
				bs_json_array_end(j);
			}
			bs_json_object_end(j);
		}
		json_runs(j, e);
		bs_json_object_end(j);
	}
	if (t->have_convergence) {
		const bs_convergence *c = &t->convergence;
		bs_json_object_begin(j, "convergence");
		json_solver(j, "coarse", &c->coarse_sc);
		json_solver(j, "fine", &c->fine_sc);
		json_stats(j, "coarse_stats", &c->coarse_stats);
		json_stats(j, "fine_stats", &c->fine_stats);
		bs_json_number(j, "threshold", c->threshold);
		bs_json_bool(j, "converged", c->converged);
		for (size_t k = 0; k < c->n_metrics; k++) {
			const bs_convergence_metric *m = &c->metric[k];
			bs_json_object_begin(j, c->defs[k].key);
			bs_json_number(j, "coarse", m->coarse);
			bs_json_number(j, "fine", m->fine);
			bs_json_number(j, "relative_change", m->relative_change);
			bs_json_bool(j, "converged", m->converged);
			bs_json_object_end(j);
		}
		bs_json_object_end(j);
	}
}

const char *bs_cli_trust_flag(const bs_cli_trust *t, size_t k)
{
	if (t->have_ensemble && k < t->ensemble.n_metrics && t->ensemble.stat[k].verdict &&
	    t->ensemble.stat[k].sensitive && t->ensemble.opts.kind == BS_ENSEMBLE_CHAOS)
		return "sensitive";
	if (t->have_ensemble && k < t->ensemble.n_metrics && t->ensemble.stat[k].verdict &&
	    t->ensemble.stat[k].bimodal)
		return "bimodal";
	if (t->have_convergence && k < t->convergence.n_metrics &&
	    t->convergence.metric[k].verdict && !t->convergence.metric[k].converged)
		return "not converged";
	return NULL;
}

void bs_cli_trust_done(bs_cli_trust *t)
{
	bs_ensemble_done(&t->ensemble);
	bs_convergence_done(&t->convergence);
	t->have_ensemble = t->have_convergence = 0;
}
