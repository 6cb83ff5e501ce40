/*
 * cmd_run.c - `bearingsim run`: simulate one scenario and report it as a
 * table (default) or JSON, optionally writing the trace as CSV.
 */
#include "cli/figure_help.h"
#include "cli/commands.h"

#include <locale.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "bearingsim/bearingsim.h"
#include "cli/front_gui.h"
#include "cli/progress.h"
#include "io/report.h"
#include "io/report_json.h"
#include "cli/run_ensemble.h"
#include "cli/scenario_args.h"
#include "cli/signals.h"
#include "cli/trace_csv.h"
#include "config/reference_file.h"
#include "io/atomic_file.h"
#include "io/dirs.h"
#include "io/display_units.h"
#include "io/json.h"
#include "io/spectra_csv.h"

typedef struct run_opts {
	bs_cli_scenario scenario;
	bs_cli_output json;     /* --json[=FILE] */
	int quiet;
	const char *csv;
	const char *spectra;    /* --spectra FILE.csv */
	const char *figures;    /* --figures DIR */
	const char *formats;    /* --format png,pdf,svg */
	const char *theme;      /* --theme NAME */
	bs_cli_trust trust;     /* --ensemble, --check-convergence (run_ensemble.h) */
} run_opts;

#define FIELD(f) offsetof(run_opts, f)
static const bs_cli_option run_options[] = {
	{ "--json", NULL, BS_ARG_OPTIONAL, "FILE", ".json",
	  "one JSON object, SI units, on stdout instead of the\n"
	  "table, or into FILE (the table still prints)",
	  bs_cli_store_output, FIELD(json) },
	{ "--csv", NULL, BS_ARG_REQUIRED, "FILE", NULL,
	  "write the analysis window (t, x, y, vx, vy, ax, ay);\n"
	  "- is stdout, instead of the table", bs_cli_store_string, FIELD(csv) },
	{ "--spectra", NULL, BS_ARG_REQUIRED, "FILE.csv", NULL,
	  "write frequency_hz, the spectrum of y (m) and the\n"
	  "envelope spectrum of ay (m/s^2); - is stdout, instead\n"
	  "of the table", bs_cli_store_string, FIELD(spectra) },
	{ "--figures", NULL, BS_ARG_REQUIRED, "DIR", NULL,
	  "write the report, orbit, waveform, spectrum and envelope\n"
	  "figures into DIR (created if missing)", bs_cli_store_string, FIELD(figures) },
	{ "--format", NULL, BS_ARG_REQUIRED, "LIST", NULL,
	  BS_CLI_FORMAT_HELP, bs_cli_store_string, FIELD(formats) },
	{ "--theme", NULL, BS_ARG_REQUIRED, "NAME", NULL,
	  BS_CLI_THEME_HELP, bs_cli_store_string, FIELD(theme) },
	{ "--quiet", "-q", BS_ARG_NONE, NULL, NULL, "no progress bar", bs_cli_store_true,
	  FIELD(quiet) },
};
#undef FIELD

static int parse(run_opts *o, int argc, char **argv)
{
	bs_cli_spec spec = {
		.cmd = "run",
		.synopsis =
			"usage: bearingsim run [FILE] [--preset NAME] [--set KEY=VALUE]... [options]\n"
			"Simulate the scenario (the built-in paper case when no FILE is given) and\n"
			"print its readouts.\n\n"
			"  FILE                 scenario file (libconfig); see examples/\n",
		.groups = { bs_cli_scenario_group(&o->scenario), bs_cli_trust_group(&o->trust),
			    { run_options, sizeof run_options / sizeof run_options[0], o } },
		.positional = bs_cli_scenario_file,
		.positional_ctx = &o->scenario,
	};
	int rc = bs_cli_parse(&spec, argc, argv);
	if (rc)
		return rc == BS_CLI_HELP ? -1 : rc;
	const char *to_stdout[3] = { o->json.to_stdout ? "--json" : NULL,
				     o->csv && strcmp(o->csv, "-") == 0 ? "--csv -" : NULL,
				     o->spectra && strcmp(o->spectra, "-") == 0 ? "--spectra -"
										  : NULL };
	for (int a = 0; a < 3; a++)
		for (int b = a + 1; b < 3; b++)
			if (to_stdout[a] && to_stdout[b]) {
				fprintf(stderr, "bearingsim run: %s and %s both write to stdout\n",
					to_stdout[a], to_stdout[b]);
				return BS_EXIT_USAGE;
			}
	return bs_cli_trust_check(&o->trust);
}

static void print_json(FILE *fp, const bs_result *r, const bs_caveats *c,
		       const bs_cli_trust *trust)
{
	bs_json j;
	bs_json_init(&j, fp, 1);
	bs_json_object_begin(&j, NULL);
	bs_json_run(&j, r, c);
	bs_cli_trust_json(&j, trust);
	bs_json_object_end(&j);
	bs_json_finish(&j);
}

/* --json=FILE, atomically; 0 or the exit status. */
static int write_json_file(const char *path, const bs_result *r, const bs_caveats *c,
			   const bs_cli_trust *trust)
{
	bs_atomic_file af;
	bs_error err;
	if (bs_output_open(&af, path, &err) == 0) {
		print_json(af.fp, r, c, trust);
		if (bs_atomic_commit(&af, &err) == 0)
			return 0;
	}
	fprintf(stderr, "bearingsim: --json %s\n", err.msg);
	return BS_EXIT_USAGE;
}

/* A file option named "-" writes stdout, where the table would go. */
static int stdout_taken(const run_opts *o)
{
	return (o->csv && strcmp(o->csv, "-") == 0) || (o->spectra && strcmp(o->spectra, "-") == 0);
}

static void print_table(const bs_result *r, const bs_caveats *c, const bs_reference *ref,
			const bs_cli_trust *trust)
{
	int utf8 = bs_locale_is_utf8();
	bs_report_scenario(stdout, &r->scenario, utf8);
	if (r->window_auto)
		printf("         (analysis.window_start_s = auto chose this window)\n");
	bs_report_derived(stdout, &r->scenario, &r->derived, utf8);
	size_t n;
	bs_metric_defs(&n);
	const char *flags[64] = { 0 };
	for (size_t k = 0; k < n && k < 64; k++)
		flags[k] = bs_cli_trust_flag(trust, k);
	bs_report_metrics(stdout, r, ref, flags, utf8);
	bs_report_solver(stdout, r);
	bs_cli_trust_print(stdout, trust, utf8);
	bs_report_caveats(stdout, c, utf8);
}

/* The stem of the figure files: the scenario file's name, or "run". */
static void figure_stem(const run_opts *o, char *stem, size_t size)
{
	const char *file = o->scenario.file;
	const char *base = file ? strrchr(file, '/') : NULL;
	base = base ? base + 1 : file;
	if (!base || !*base) {
		snprintf(stem, size, "run");
		return;
	}
	snprintf(stem, size, "%s", base);
	char *dot = strrchr(stem, '.');
	if (dot && dot != stem)
		*dot = '\0';
}

/* --figures: the figure set of the run with its verdict as the caption,
 * the written paths on stderr. */
static int write_figures(const run_opts *o, const bs_result *r, const bs_caveats *c)
{
	bs_error err;
	if (bs_make_dirs(o->figures, &err)) {
		fprintf(stderr, "bearingsim: --figures %s\n", err.msg);
		return BS_EXIT_USAGE;
	}
	char stem[256], list[4096] = "";
	figure_stem(o, stem, sizeof stem);
	char caption[1024];
	bs_report_caveats_caption(c, 1, caption, sizeof caption);
	bs_figure_opts fo = { .formats = o->formats, .theme = o->theme, .caption = caption };
	int rc = bs_front_gui_get(NULL)->write_run_figures(r, o->figures, stem, &fo, list,
							    sizeof list, &err);
	if (rc) {
		fprintf(stderr, "bearingsim: --figures %s\n", err.msg);
		return bs_exit_status(rc);
	}
	if (!o->quiet)
		fprintf(stderr, "figures:\n%s%s", list,
			list[0] && list[strlen(list) - 1] != '\n' ? "\n" : "");
	return 0;
}

int bs_exit_status(int status)
{
	switch (status) {
	case BS_OK:
		return BS_EXIT_OK;
	case BS_ERR_UNKNOWN_KEY:
	case BS_ERR_TYPE:
	case BS_ERR_RANGE:
	case BS_ERR_PARSE:
	case BS_ERR_INVALID:
	case BS_ERR_IO:
	case BS_ERR_MISMATCH:
		return BS_EXIT_USAGE;
	case BS_ERR_CANCELLED:
		return BS_EXIT_INTERRUPTED;
	default:
		return BS_EXIT_FAIL;
	}
}

int bs_cmd_run(int argc, char **argv)
{
	run_opts o = { 0 };
	bs_cli_trust_init(&o.trust);
	int rc = parse(&o, argc, argv);
	if (rc)
		return rc < 0 ? BS_EXIT_OK : rc;
	setlocale(LC_CTYPE, "");

	bs_scenario sc;
	bs_config_doc *doc;
	if ((rc = bs_cli_scenario_build_doc(&o.scenario, &sc, &doc)))
		return rc;
	bs_reference ref = { 0 };
	bs_error err;
	/* A bad output path fails before the run, not after it. */
	const char *outputs[][2] = { { "--csv", o.csv }, { "--spectra", o.spectra },
				     { "--json", o.json.file } };
	for (int k = 0; k < 3; k++) {
		if (outputs[k][1] && bs_output_check(outputs[k][1], &err)) {
			fprintf(stderr, "bearingsim: %s %s\n", outputs[k][0], err.msg);
			bs_config_doc_free(doc);
			return BS_EXIT_USAGE;
		}
	}
	rc = doc ? bs_reference_read(doc, &ref, &err) : BS_OK;
	bs_config_doc_free(doc);
	if (rc) {
		fprintf(stderr, "bearingsim: %s\n", err.msg);
		return BS_EXIT_USAGE;
	}
	/* Figures need the drawing plugin: load it before the run, not after. */
	if (o.figures && !bs_front_gui_get(&err)) {
		fprintf(stderr, "bearingsim: --figures: %s\n", err.msg);
		return BS_EXIT_FAIL;
	}

	bs_signals_install();
	bs_progress bar;
	int json_stdout = o.json.to_stdout;
	bs_progress_init(&bar, "simulating", o.quiet || json_stdout);
	bs_run_hooks hooks = { bs_progress_hook, &bar, &bs_interrupted };
	bs_result r;
	rc = bs_run(&sc, &hooks, &r, &err);
	bs_progress_done(&bar);
	if (rc) {
		fprintf(stderr, "bearingsim: %s\n", err.msg[0] ? err.msg : bs_strerror(rc));
		return bs_exit_status(rc);
	}

	if (o.csv && (rc = bs_trace_write_csv(&r.trace, o.csv, &err))) {
		fprintf(stderr, "bearingsim: --csv %s\n", err.msg);
		bs_result_done(&r);
		return bs_exit_status(rc);
	}
	if (o.spectra && (rc = bs_spectra_write_csv(o.spectra, &r.disp, "m", &r.env, "m_per_s2",
						    &err))) {
		fprintf(stderr, "bearingsim: --spectra %s\n", err.msg);
		bs_result_done(&r);
		return bs_exit_status(rc);
	}
	if (bs_cli_trust_wanted(&o.trust) &&
	    (rc = bs_cli_trust_run(&o.trust, &sc, &r, o.quiet || json_stdout))) {
		bs_result_done(&r);
		return rc;
	}
	bs_caveats verdict;
	bs_cli_trust_caveats(&o.trust, &r, &verdict);
	if ((o.figures && (rc = write_figures(&o, &r, &verdict))) ||
	    (o.json.file && (rc = write_json_file(o.json.file, &r, &verdict, &o.trust)))) {
		bs_cli_trust_done(&o.trust);
		bs_result_done(&r);
		return rc;
	}
	if (json_stdout)
		print_json(stdout, &r, &verdict, &o.trust);
	else if (!stdout_taken(&o))
		print_table(&r, &verdict, &ref, &o.trust);
	bs_cli_trust_done(&o.trust);
	bs_result_done(&r);
	return BS_EXIT_OK; /* main checks that stdout was written */
}
