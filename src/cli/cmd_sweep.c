/*
 * cmd_sweep.c - `bearingsim sweep`: run a grid of scenarios (one varied key
 * or the product of several) in parallel and report one row per point as a
 * table, CSV, JSON and figures.  Ctrl-C stops the sweep and writes the rows
 * already finished (exit 130).
 */
#include "cli/figure_help.h"
#include "cli/commands.h"

#include <locale.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "bearingsim/bearingsim.h"
#include "bearingsim/ensemble.h"
#include "bearingsim/sweep.h"
#include "cli/front_gui.h"
#include "cli/options.h"
#include "cli/progress.h"
#include "cli/scenario_args.h"
#include "cli/signals.h"
#include "cli/sweep_output.h"
#include "io/sweep_csv_output.h"
#include "io/sweep_table.h"
#include "config/sweep_file.h"
#include "io/atomic_file.h"
#include "io/display_units.h"
#include "io/dirs.h"

#define MAX_VARY BS_SWEEP_MAX_AXES

typedef struct sweep_opts {
	bs_cli_scenario scenario;
	const char *vary[MAX_VARY + 1];
	int nvary;
	int jobs;                /* 0 = all cores */
	int ensemble;            /* 0 = not given */
	double perturbation;     /* 0 = the default */
	const char *csv;
	bs_cli_output json;      /* --json[=FILE] */
	const char *figures;
	const char *formats;
	const char *theme;
	const char *shard;
	int quiet;
} sweep_opts;

static int add_vary(void *ctx, const bs_cli_option *opt, const char *v, const char *cmd)
{
	sweep_opts *o = ctx;
	if (o->nvary == MAX_VARY) {
		fprintf(stderr, "bearingsim %s: more than %d %s options\n", cmd, MAX_VARY, opt->name);
		return -1;
	}
	o->vary[o->nvary++] = v;
	return 0;
}

static int set_ensemble(void *ctx, const bs_cli_option *opt, const char *v, const char *cmd)
{
	return bs_cli_parse_int(cmd, opt->name, v, 1, BS_ENSEMBLE_MAX_MEMBERS,
				&((sweep_opts *)ctx)->ensemble);
}

static int set_perturbation(void *ctx, const bs_cli_option *opt, const char *v, const char *cmd)
{
	sweep_opts *o = ctx;
	if (bs_cli_parse_double(cmd, opt->name, v, 0, 1e-2, "a number above 0 and up to 0.01 "
				"(relative change of x0, y0)", &o->perturbation))
		return -1;
	if (o->perturbation > 0)
		return 0;
	fprintf(stderr, "bearingsim %s: %s %s: give a number above 0 and up to 0.01 (relative "
		"change of x0, y0)\n", cmd, opt->name, v);
	return -1;
}

#define FIELD(f) offsetof(sweep_opts, f)
static const bs_cli_option sweep_options[] = {
	{ "--vary", NULL, BS_ARG_REQUIRED, "KEY=LIST|START:STOP:STEP", NULL,
	  "KEY=V1,V2,...: a list of values (numbers in the key's\n"
	  "unit, or names); KEY=START:STOP:STEP: START, START+STEP,\n"
	  "... up to STOP; repeatable, one grid axis each (FILE\n"
	  "may hold them: sweep = { vary = ( \"...\" ); };)", add_vary, 0 },
	{ "--jobs", "-j", BS_ARG_REQUIRED, "N", NULL, "threads (default: all cores)",
	  bs_cli_store_jobs, FIELD(jobs) },
	{ "--ensemble", NULL, BS_ARG_REQUIRED, "N", NULL,
	  "N runs per point from perturbed initial states:\n"
	  "median, 5-95 % range and a sensitive flag", set_ensemble, 0 },
	{ "--perturbation", NULL, BS_ARG_REQUIRED, "X", NULL,
	  "relative size of the members' change of x0, y0\n(default 1e-10)", set_perturbation, 0 },
	{ "--csv", NULL, BS_ARG_REQUIRED, "FILE", NULL,
	  "one row per point: varied keys and every metric (SI),\n"
	  "its metadata in FILE.meta; - is stdout, instead of the\ntable",
	  bs_cli_store_string, FIELD(csv) },
	{ "--json", NULL, BS_ARG_OPTIONAL, "FILE", ".json",
	  "the same as JSON: on stdout instead of the table, or\n"
	  "into FILE (--json FILE when FILE ends in .json)",
	  bs_cli_store_output, FIELD(json) },
	{ "--figures", NULL, BS_ARG_REQUIRED, "DIR", NULL,
	  "metrics against the varied key, envelope spectra stack", bs_cli_store_string,
	  FIELD(figures) },
	{ "--format", NULL, BS_ARG_REQUIRED, "LIST", NULL,
	  BS_CLI_FORMAT_HELP, bs_cli_store_string, FIELD(formats) },
	{ "--theme", NULL, BS_ARG_REQUIRED, "NAME", NULL,
	  BS_CLI_THEME_HELP, bs_cli_store_string, FIELD(theme) },
	{ "--shard", NULL, BS_ARG_REQUIRED, "K/N", NULL,
	  "run only the K-th of N slices of the grid (then merge)", bs_cli_store_string,
	  FIELD(shard) },
	{ "--quiet", "-q", BS_ARG_NONE, NULL, NULL, "no progress bar", bs_cli_store_true,
	  FIELD(quiet) },
};
#undef FIELD

static int parse(sweep_opts *o, int argc, char **argv)
{
	bs_cli_spec spec = {
		.cmd = "sweep",
		.synopsis =
			"usage: bearingsim sweep [FILE] --vary KEY=LIST|START:STOP:STEP [--vary ...]\n"
			"                        [--set KEY=VALUE]... [--preset NAME] [options]\n"
			"Run the scenario for every point of a grid (the product of the --vary axes,\n"
			"the first varying slowest) in parallel, one row per point.\n\n"
			"  FILE                 scenario file (libconfig); see examples/\n",
		.groups = { bs_cli_scenario_group(&o->scenario),
			    { sweep_options, sizeof sweep_options / sizeof sweep_options[0], o } },
		.positional = bs_cli_scenario_file,
		.positional_ctx = &o->scenario,
	};
	int rc = bs_cli_parse(&spec, argc, argv);
	return rc == BS_CLI_HELP ? -1 : rc;
}

/* Length of the key part of an axis spec. */
static size_t spec_key_len(const char *spec)
{
	const char *eq = strchr(spec, '=');
	return eq ? (size_t)(eq - spec) : strlen(spec);
}

static int same_key(const char *a, const char *b)
{
	size_t la = spec_key_len(a), lb = spec_key_len(b);
	return la == lb && strncmp(a, b, la) == 0;
}

/*
 * The grid: the file's axes (those not given again on the command line,
 * which wins), then the --vary axes in order.
 */
static int build_grid(const sweep_opts *o, const bs_sweep_file *sf, bs_sweep_grid *g)
{
	bs_error err;
	bs_sweep_grid_init(g);
	for (int i = 0; i < sf->nvary; i++) {
		int overridden = 0;
		for (int k = 0; k < o->nvary; k++)
			overridden |= same_key(sf->vary[i], o->vary[k]);
		if (overridden)
			continue;
		if (bs_sweep_grid_add(g, sf->vary[i], &err)) {
			fprintf(stderr, "bearingsim: %s:%d: sweep.vary: %s\n", sf->path,
				sf->vary_line[i], err.msg);
			return BS_EXIT_USAGE;
		}
	}
	for (int k = 0; k < o->nvary; k++) {
		if (bs_sweep_grid_add(g, o->vary[k], &err)) {
			fprintf(stderr, "bearingsim: --vary %s: %s\n", o->vary[k], err.msg);
			return BS_EXIT_USAGE;
		}
	}
	if (g->naxes == 0) {
		fprintf(stderr, "bearingsim sweep: nothing to vary: give --vary KEY=V1,V2,... "
				"or a sweep group in the scenario file\n");
		return BS_EXIT_USAGE;
	}
	return 0;
}

static void on_progress(void *user, const bs_sweep_progress *p)
{
	bs_progress_update(user, p->done, (double)p->total);
}

/* A folder to write figures into (created if missing), or a message and exit 2. */
static int check_dir(const char *dir)
{
	bs_error err;
	if (bs_make_dirs(dir, &err)) {
		fprintf(stderr, "bearingsim: --figures %s\n", err.msg);
		return BS_EXIT_USAGE;
	}
	if (access(dir, W_OK) != 0) {
		fprintf(stderr, "bearingsim: --figures %s: not writable\n", dir);
		return BS_EXIT_USAGE;
	}
	return 0;
}

/*
 * The file options, refused at once when they cannot be written or name
 * one file twice; the files themselves are created only when the rows are
 * ready (a long sweep leaves no temporary file behind while it runs).
 */
static int check_outputs(sweep_opts *o)
{
	bs_error err;
	if (o->csv && o->json.to_stdout && strcmp(o->csv, "-") == 0) {
		fputs("bearingsim sweep: --csv - and --json both write to stdout\n", stderr);
		return BS_EXIT_USAGE;
	}
	if (o->csv && o->json.file && bs_output_same(o->csv, o->json.file)) {
		fprintf(stderr, "bearingsim sweep: --csv %s and --json=%s name the same file\n",
			o->csv, o->json.file);
		return BS_EXIT_USAGE;
	}
	if (o->csv && bs_sweep_csv_check(o->csv, &err)) {
		fprintf(stderr, "bearingsim: --csv %s\n", err.msg);
		return BS_EXIT_USAGE;
	}
	if (o->json.file && bs_output_check(o->json.file, &err)) {
		fprintf(stderr, "bearingsim: --json %s\n", err.msg);
		return BS_EXIT_USAGE;
	}
	return 0;
}

typedef void (*sweep_writer)(FILE *fp, const bs_sweep_meta *meta, const bs_sweep_row *rows,
			     size_t n);

/* One file option's output, written atomically; 0 or an exit status. */
static int write_file(const char *opt, const char *path, sweep_writer write,
		      const bs_sweep_meta *meta, const bs_sweep_row *rows, size_t n)
{
	bs_atomic_file af;
	bs_error err;
	if (bs_output_open(&af, path, &err)) {
		fprintf(stderr, "bearingsim: %s %s\n", opt, err.msg);
		return BS_EXIT_USAGE;
	}
	write(af.fp, meta, rows, n);
	if (bs_atomic_commit(&af, &err)) {
		fprintf(stderr, "bearingsim: %s %s\n", opt, err.msg);
		return BS_EXIT_USAGE;
	}
	return 0;
}

/* --csv: FILE and FILE.meta (stdout alone for "-"); 0 or an exit status. */
static int write_csv(const char *path, const bs_sweep_meta *meta, const bs_sweep_row *rows,
		     size_t n)
{
	bs_sweep_csv_output out;
	bs_error err;
	if (bs_sweep_csv_open(&out, path, &err)) {
		fprintf(stderr, "bearingsim: --csv %s\n", err.msg);
		return BS_EXIT_USAGE;
	}
	bs_sweep_write_csv_split(bs_sweep_csv_meta(&out), out.csv.fp, meta, rows, n);
	if (bs_sweep_csv_commit(&out, &err)) {
		fprintf(stderr, "bearingsim: --csv %s\n", err.msg);
		return BS_EXIT_USAGE;
	}
	return 0;
}

/* CSV, JSON and the table (unless a file option took stdout); 0 or an exit status. */
static int write_outputs(const sweep_opts *o, const bs_sweep_meta *meta,
			 const bs_sweep_row *rows, size_t n)
{
	int rc = 0;
	if (o->csv)
		rc = write_csv(o->csv, meta, rows, n);
	if (o->json.file) {
		int r = write_file("--json", o->json.file, bs_sweep_write_json, meta, rows, n);
		rc = rc ? rc : r;
	}
	if (o->json.to_stdout)
		bs_sweep_write_json(stdout, meta, rows, n);
	else if (!o->csv || strcmp(o->csv, "-") != 0)
		bs_sweep_write_table(stdout, meta, rows, n, bs_locale_is_utf8());
	return rc;
}

static int write_figures(const sweep_opts *o, const bs_sweep_meta *meta,
			 const bs_sweep_row *rows, size_t n)
{
	bs_figure_opts fo = { 0 };
	fo.formats = o->formats;
	fo.theme = o->theme;
	char written[4096] = "";
	bs_error err;
	int rc = bs_front_gui_get(NULL)->write_sweep_figures(o->figures, meta->grid, meta->base,
							      meta->ensemble, meta->perturbation,
							      rows, n, &fo, written,
							      sizeof written, &err);
	if (!o->quiet && written[0])
		fputs(written, stderr);
	if (rc) {
		fprintf(stderr, "bearingsim: --figures %s: %s\n", o->figures, err.msg);
		return bs_exit_status(rc);
	}
	return 0;
}

int bs_cmd_sweep(int argc, char **argv)
{
	sweep_opts o = { 0 };
	int rc = parse(&o, argc, argv);
	if (rc)
		return rc < 0 ? BS_EXIT_OK : rc;
	setlocale(LC_CTYPE, "");

	bs_scenario base;
	bs_config_doc *doc;
	if ((rc = bs_cli_scenario_build_doc(&o.scenario, &base, &doc)))
		return rc;
	bs_error err;
	bs_sweep_file sf = { 0 };
	rc = doc ? bs_sweep_file_read(doc, &sf, &err) : BS_OK;
	bs_config_doc_free(doc);
	if (rc) {
		fprintf(stderr, "bearingsim: %s\n", err.msg);
		return BS_EXIT_USAGE;
	}
	bs_sweep_grid g;
	rc = build_grid(&o, &sf, &g);
	int members = o.ensemble ? o.ensemble : sf.ensemble ? sf.ensemble : 1;
	bs_sweep_file_done(&sf);
	if (rc)
		goto out_grid;
	if (bs_sweep_grid_check(&g, &base, NULL, &err)) {
		fprintf(stderr, "bearingsim: %s%s%s\n", o.scenario.file ? o.scenario.file : "",
			o.scenario.file ? ": " : "", err.msg);
		rc = BS_EXIT_USAGE;
		goto out_grid;
	}

	size_t k = 1, nshards = 1, size = bs_sweep_grid_size(&g);
	if (o.shard && bs_sweep_shard_parse(o.shard, &k, &nshards, &err)) {
		fprintf(stderr, "bearingsim: --%s\n", err.msg);
		rc = BS_EXIT_USAGE;
		goto out_grid;
	}
	if (o.figures && (rc = check_dir(o.figures)))
		goto out_grid;
	/* Figures need the drawing plugin: load it before the runs, not after. */
	if (o.figures && !bs_front_gui_get(&err)) {
		fprintf(stderr, "bearingsim: --figures: %s\n", err.msg);
		rc = BS_EXIT_FAIL;
		goto out_grid;
	}
	size_t npoints = bs_sweep_shard_count(size, k, nshards);
	size_t *points = malloc((npoints ? npoints : 1) * sizeof *points);
	bs_sweep_row *rows = calloc(npoints ? npoints : 1, sizeof *rows);
	if (!points || !rows) {
		fprintf(stderr, "bearingsim: cannot allocate %zu sweep rows\n", npoints);
		rc = BS_EXIT_FAIL;
		goto out_rows;
	}
	bs_sweep_shard_points(size, k, nshards, points);
	if ((rc = check_outputs(&o)))
		goto out_rows;

	bs_signals_install();
	bs_progress bar;
	bs_progress_init(&bar, "sweep", o.quiet);
	bs_sweep_opts so = {
		.jobs = o.jobs, .ensemble = members, .perturbation = o.perturbation,
		.keep_spectra = o.figures != NULL,
		.progress = on_progress, .user = &bar, .cancel = &bs_interrupted,
	};
	double t0 = bs_wall_seconds();
	int status = bs_sweep_run(&g, &base, points, npoints, &so, rows, &err);
	double wall = bs_wall_seconds() - t0;
	bs_progress_done(&bar);
	if (status && status != BS_ERR_CANCELLED) {
		fprintf(stderr, "bearingsim: %s\n", err.msg);
		rc = bs_exit_status(status);
		goto out_rows;
	}

	bs_sweep_meta meta = { &g, &base, members,
			       o.perturbation > 0 ? o.perturbation : BS_ENSEMBLE_DEFAULT_PERTURBATION,
			       k, nshards };
	rc = write_outputs(&o, &meta, rows, npoints);
	size_t ran = bs_sweep_rows_ran(rows, npoints), failed = 0;
	for (size_t j = 0; j < npoints; j++)
		failed += rows[j].status != BS_OK && rows[j].status != BS_ERR_CANCELLED;
	if (status == BS_ERR_CANCELLED) {
		fprintf(stderr, "bearingsim: interrupted: %zu of %zu points finished and written\n",
			ran, npoints);
		rc = BS_EXIT_INTERRUPTED;
		goto out_rows;
	}
	if (!rc && o.figures)
		rc = write_figures(&o, &meta, rows, npoints);
	if (bar.enabled)
		fprintf(stderr, "%zu points in %.2f s (%d jobs)\n", npoints, wall,
			o.jobs ? o.jobs : bs_sweep_default_jobs());
	if (!rc && failed) {
		fprintf(stderr, "bearingsim: %zu of %zu points failed (see their status)\n", failed,
			npoints);
		rc = BS_EXIT_FAIL;
	}
out_rows:
	if (rows)
		bs_sweep_rows_done(rows, npoints);
	free(rows);
	free(points);
out_grid:
	bs_sweep_grid_done(&g);
	return rc;
}
