/*
 * cmd_plot.c - `bearingsim plot KIND`: simulate the scenario and write one
 * figure (plot/figures.h), or an overlay of several scenarios with
 * --compare.
 */
#include "cli/figure_help.h"
#include "cli/commands.h"

#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bearingsim/bearingsim.h"
#include "cli/options.h"
#include "cli/progress.h"
#include "cli/scenario_args.h"
#include "cli/signals.h"
#include "plot/canvas.h"
#include "plot/figures.h"

#define MAX_COMPARE 7

typedef struct plot_opts {
	const char *kind;
	bs_cli_scenario scenario;
	const char *output;
	const char *compare[MAX_COMPARE];   /* further scenario files */
	int ncompare;
	const char *labels[MAX_COMPARE + 1];/* --label, in run order */
	int nlabels;
	bs_figure_opts fig;
	int quiet;
} plot_opts;

static int set_size(void *ctx, const bs_cli_option *opt, const char *v, const char *cmd)
{
	plot_opts *o = ctx;
	if (bs_figure_parse_size(v, &o->fig.width_mm, &o->fig.height_mm) ||
	    o->fig.width_mm < 10 || o->fig.height_mm < 10 ||
	    o->fig.width_mm > 2000 || o->fig.height_mm > 2000) {
		fprintf(stderr, "bearingsim %s: %s \"%s\": expected WxH with unit mm, cm or in, "
			"each 10 to 2000 mm (e.g. 180x120mm)\n", cmd, opt->name, v);
		return -1;
	}
	return 0;
}

static int set_dpi(void *ctx, const bs_cli_option *opt, const char *v, const char *cmd)
{
	return bs_cli_parse_double(cmd, opt->name, v, 30, 2400, "a number from 30 to 2400",
				   &((plot_opts *)ctx)->fig.dpi);
}

static int set_markers(void *ctx, const bs_cli_option *opt, const char *v, const char *cmd)
{
	if (bs_figure_parse_markers(v, &((plot_opts *)ctx)->fig.markers) == 0)
		return 0;
	fprintf(stderr, "bearingsim %s: %s \"%s\": expected a list of bpfo, bpfi, bsf, 2bsf, "
		"ftf, shaft, or all, or none\n", cmd, opt->name, v);
	return -1;
}

static int add_label(void *ctx, const bs_cli_option *opt, const char *v, const char *cmd)
{
	plot_opts *o = ctx;
	if (o->nlabels == MAX_COMPARE + 1) {
		fprintf(stderr, "bearingsim %s: at most %d %s\n", cmd, MAX_COMPARE + 1, opt->name);
		return -1;
	}
	o->labels[o->nlabels++] = v;
	return 0;
}

static int add_compare(void *ctx, const bs_cli_option *opt, const char *v, const char *cmd)
{
	plot_opts *o = ctx;
	if (o->ncompare == MAX_COMPARE) {
		fprintf(stderr, "bearingsim %s: at most %d %s\n", cmd, MAX_COMPARE, opt->name);
		return -1;
	}
	o->compare[o->ncompare++] = v;
	return 0;
}

/* KIND first, then the scenario FILE. */
static int positional(void *ctx, const char *word)
{
	plot_opts *o = ctx;
	if (!o->kind) {
		o->kind = word;
		return 0;
	}
	return bs_cli_scenario_file(&o->scenario, word);
}

#define FIELD(f) offsetof(plot_opts, f)
static const bs_cli_option plot_options[] = {
	{ "--output", "-o", BS_ARG_REQUIRED, "PATH", NULL, "the figure file to write (required)",
	  bs_cli_store_string, FIELD(output) },
	{ "--theme", NULL, BS_ARG_REQUIRED, "NAME", NULL,
	  BS_CLI_THEME_HELP, bs_cli_store_string, FIELD(fig.theme) },
	{ "--size", NULL, BS_ARG_REQUIRED, "WxH[mm|cm|in]", NULL,
	  "page size, e.g. 180x120mm or 7x5in", set_size, 0 },
	{ "--dpi", NULL, BS_ARG_REQUIRED, "N", NULL, "PNG resolution (default 200)", set_dpi, 0 },
	{ "--markers", NULL, BS_ARG_REQUIRED, "LIST", NULL,
	  "fault frequencies to mark: bpfo,bpfi,bsf,2bsf,ftf,\n"
	  "shaft, all or none (default bpfo)", set_markers, 0 },
	{ "--title", NULL, BS_ARG_REQUIRED, "TEXT", NULL, "title instead of the case description",
	  bs_cli_store_string, FIELD(fig.title) },
	{ "--caption", NULL, BS_ARG_REQUIRED, "TEXT", NULL, "caption under the figure",
	  bs_cli_store_string, FIELD(fig.caption) },
	{ "--compare", NULL, BS_ARG_REQUIRED, "FILE", NULL,
	  "overlay this scenario too (repeatable, up to 7; kinds\n"
	  "waveform, spectrum, envelope); --set applies to all", add_compare, 0 },
	{ "--label", NULL, BS_ARG_REQUIRED, "TEXT", NULL,
	  "legend label of the next run (first FILE, then each\n"
	  "--compare in order)", add_label, 0 },
	{ "--quiet", "-q", BS_ARG_NONE, NULL, NULL, "no progress bar", bs_cli_store_true,
	  FIELD(quiet) },
};
#undef FIELD

static const bs_cli_spec *plot_spec(plot_opts *o, bs_cli_spec *spec)
{
	*spec = (bs_cli_spec){
		.cmd = "plot",
		.synopsis =
			"usage: bearingsim plot KIND [FILE] [--preset NAME] [--set KEY=VALUE]... -o PATH [options]\n"
			"Simulate the scenario and write one figure; the type comes from PATH's\n"
			"extension (.png, .pdf, .svg).\n\n"
			"kinds: report (orbit, waveforms, spectrum, envelope spectrum on one page),\n"
			"       orbit, waveform, spectrum, envelope\n\n"
			"  FILE                 scenario file (libconfig); see examples/\n",
		.groups = { bs_cli_scenario_group(&o->scenario),
			    { plot_options, sizeof plot_options / sizeof plot_options[0], o } },
		.positional = positional,
		.positional_ctx = o,
	};
	return spec;
}

static int parse(plot_opts *o, int argc, char **argv)
{
	bs_cli_spec spec;
	int rc = bs_cli_parse(plot_spec(o, &spec), argc, argv);
	if (rc)
		return rc == BS_CLI_HELP ? -1 : rc;
	if (!o->kind)
		return bs_cli_usage_error(&spec, "which figure? (report, orbit, waveform, spectrum, "
					  "envelope)");
	int compare = o->ncompare > 0;
	if (!bs_figure_kind_valid(o->kind, compare)) {
		fprintf(stderr, "bearingsim plot: unknown figure kind \"%s\" (expected %s)\n", o->kind,
			compare ? "waveform, spectrum or envelope with --compare" :
			"report, orbit, waveform, spectrum or envelope");
		return BS_EXIT_USAGE;
	}
	if (!o->output) {
		fputs("bearingsim plot: -o PATH is required (the figure file to write)\n", stderr);
		return BS_EXIT_USAGE;
	}
	if (bs_format_from_path(o->output) < 0) {
		fprintf(stderr, "bearingsim plot: -o %s: the name must end in .png, .pdf or .svg\n",
			o->output);
		return BS_EXIT_USAGE;
	}
	return 0;
}

/* Run one scenario; prints the error and returns the exit status. */
static int simulate(const bs_cli_scenario *cs, int quiet, bs_result *r)
{
	bs_scenario sc;
	int rc = bs_cli_scenario_build(cs, &sc);
	if (rc)
		return rc;
	bs_progress bar;
	bs_progress_init(&bar, "simulating", quiet);
	bs_run_hooks hooks = { bs_progress_hook, &bar, &bs_interrupted };
	bs_error err;
	rc = bs_run(&sc, &hooks, r, &err);
	bs_progress_done(&bar);
	if (rc) {
		fprintf(stderr, "bearingsim: %s%s%s\n", cs->file ? cs->file : "",
			cs->file ? ": " : "", err.msg[0] ? err.msg : bs_strerror(rc));
		return bs_exit_status(rc);
	}
	return 0;
}

int bs_cmd_plot(int argc, char **argv)
{
	plot_opts o;
	memset(&o, 0, sizeof o);
	int rc = parse(&o, argc, argv);
	if (rc)
		return rc < 0 ? BS_EXIT_OK : rc;
	bs_signals_install();

	size_t n = 1 + (size_t)o.ncompare;
	bs_result runs[MAX_COMPARE + 1];
	memset(runs, 0, sizeof runs);
	size_t done = 0;
	for (size_t i = 0; i < n && rc == 0; i++) {
		bs_cli_scenario cs = o.scenario;
		if (i > 0)
			cs.file = o.compare[i - 1];
		rc = simulate(&cs, o.quiet, &runs[i]);
		if (rc == 0)
			done++;
	}
	if (rc == 0) {
		const bs_result *rp[MAX_COMPARE + 1];
		const char *labels[MAX_COMPARE + 1] = { NULL };
		for (size_t i = 0; i < n; i++) {
			rp[i] = &runs[i];
			labels[i] = i < (size_t)o.nlabels ? o.labels[i] : NULL;
		}
		bs_error err;
		int st = n > 1 ? bs_figure_write_compare(rp, labels, n, o.kind, o.output, &o.fig, &err)
			       : bs_figure_write(rp[0], o.kind, o.output, &o.fig, &err);
		if (st) {
			fprintf(stderr, "bearingsim plot: %s\n", err.msg);
			rc = bs_exit_status(st);
		} else if (!o.quiet) {
			fprintf(stderr, "bearingsim plot: wrote %s\n", o.output);
		}
	}
	for (size_t i = 0; i < done; i++)
		bs_result_done(&runs[i]);
	return rc;
}
