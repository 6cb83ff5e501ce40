/*
 * cmd_analyze.c - `bearingsim analyze FILE`: the analysis of `run` applied
 * to a measured signal (reader, metrics, spectra, kurtogram, envelope,
 * fault search), as a table, JSON, a spectra CSV and figures, optionally
 * beside a simulation of the same bearing at the measured speed.
 */
#include "cli/figure_help.h"
#include "cli/commands.h"

#include <locale.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bearingsim/bearingsim.h"
#include "bearingsim/window.h"
#include "cli/analyze_output.h"
#include "cli/options.h"
#include "cli/progress.h"
#include "cli/scenario_args.h"
#include "io/signal_analyze.h"

/* "LO:HI" in Hz, or "auto". */
static int parse_band(const char *text, bs_analyze_opts *ao)
{
	if (strcmp(text, "auto") == 0) {
		ao->band_auto = 1;
		return 0;
	}
	char *end;
	double lo = strtod(text, &end);
	if (*end != ':')
		return -1;
	double hi = strtod(end + 1, &end);
	if (*end || !(lo > 0 && hi > lo))
		return -1;
	ao->band_auto = 0;
	ao->band_low = lo;
	ao->band_high = hi;
	return 0;
}

static int bad_value(const char *cmd, const bs_cli_option *opt, const char *value,
		     const char *expected)
{
	fprintf(stderr, "bearingsim %s: %s %s: expected %s\n", cmd, opt->name, value, expected);
	return -1;
}

#define HANDLER(fn) static int fn(void *ctx, const bs_cli_option *opt, const char *v, \
				  const char *cmd)

HANDLER(set_fs)
{
	bs_analyze_cli *o = ctx;
	char *end;
	o->mo.request.fs = strtod(v, &end);
	return *end || !(o->mo.request.fs > 0) ? bad_value(cmd, opt, v, "a sample rate in Hz, "
							   "e.g. 12000") : 0;
}

HANDLER(set_rpm)
{
	bs_analyze_cli *o = ctx;
	char *end;
	if (strcmp(v, "auto") == 0) {
		o->mo.rpm_auto = 1;
		return 0;
	}
	o->mo.rpm = strtod(v, &end);
	return *end || !(o->mo.rpm >= 1 && o->mo.rpm <= 1e5)
		? bad_value(cmd, opt, v, "a shaft speed from 1 to 100000 r/min, or auto") : 0;
}

HANDLER(set_units)
{
	if (strcmp(v, "g") && strcmp(v, "m/s2"))
		return bad_value(cmd, opt, v, "g or m/s2");
	((bs_analyze_cli *)ctx)->units = v;
	return 0;
}

HANDLER(set_band)
{
	return parse_band(v, &((bs_analyze_cli *)ctx)->mo.analysis)
		? bad_value(cmd, opt, v, "LO:HI in Hz with 0 < LO < HI, or auto") : 0;
}

HANDLER(set_window)
{
	bs_analyze_cli *o = ctx;
	o->mo.analysis.window = bs_window_from_name(v);
	return o->mo.analysis.window < 0 ? bad_value(cmd, opt, v, "hann, flattop or rect") : 0;
}

HANDLER(set_tolerance)
{
	char *end;
	double pct = strtod(v, &end);
	if (*end == '%')
		end++;
	if (*end || !(pct >= 0.1 && pct <= 10))
		return bad_value(cmd, opt, v, "a percentage from 0.1 to 10");
	((bs_analyze_cli *)ctx)->mo.fault.tolerance = pct / 100;
	return 0;
}

HANDLER(set_harmonics)
{
	return bs_cli_parse_int(cmd, opt->name, v, 1, BS_FAULT_MAX_HARMONICS,
				&((bs_analyze_cli *)ctx)->mo.fault.harmonics);
}

HANDLER(set_compare)
{
	(void)cmd;
	bs_analyze_cli *o = ctx;
	if (strcmp(opt->name, "--compare") == 0)
		o->compare.file = v;
	else
		o->compare.preset = v;
	o->comparing = 1;
	return 0;
}
#undef HANDLER

static int take_path(void *ctx, const char *word)
{
	bs_analyze_cli *o = ctx;
	if (o->path)
		return -1;
	o->path = word;
	return 0;
}

#define FIELD(f) offsetof(bs_analyze_cli, f)
static const bs_cli_option analyze_options[] = {
	{ "--channel", NULL, BS_ARG_REQUIRED, "C", NULL,
	  "DE, FE, BA (CWRU), a variable or column name, an index", bs_cli_store_string,
	  FIELD(mo.request.channel) },
	{ "--time-column", NULL, BS_ARG_REQUIRED, "C", NULL,
	  "CSV column of times (default: one named t, t_s, time, time_s)", bs_cli_store_string,
	  FIELD(mo.request.time_column) },
	{ "--fs", NULL, BS_ARG_REQUIRED, "HZ", NULL,
	  "sample rate (when the file has none, or to override it)", set_fs, 0 },
	{ "--rpm", NULL, BS_ARG_REQUIRED, "R|auto", NULL,
	  "shaft speed, r/min (default: the file's *RPM variable);\n"
	  "auto estimates it near the file's or speed.shaft_rpm", set_rpm, 0 },
	{ "--units", NULL, BS_ARG_REQUIRED, "g|m/s2", NULL,
	  "units of the samples (default g, as CWRU records)", set_units, 0 },
	{ "--band", NULL, BS_ARG_REQUIRED, "LO:HI|auto", NULL,
	  "envelope band, Hz (default auto: the fast kurtogram)", set_band, 0 },
	{ "--window", NULL, BS_ARG_REQUIRED, "W", NULL,
	  "Welch window: hann (default), flattop, rect", set_window, 0 },
	{ "--tolerance", NULL, BS_ARG_REQUIRED, "PCT", NULL,
	  "search window around each fault line (default 2 %)", set_tolerance, 0 },
	{ "--harmonics", NULL, BS_ARG_REQUIRED, "N", NULL,
	  "harmonics searched per family (default 3)", set_harmonics, 0 },
	{ "--json", NULL, BS_ARG_NONE, NULL, NULL, "one JSON object on stdout",
	  bs_cli_store_true, FIELD(json) },
	{ "--spectra", NULL, BS_ARG_REQUIRED, "FILE.csv", NULL,
	  "frequency, Welch spectrum and envelope spectrum;\n"
	  "- is stdout, instead of the table", bs_cli_store_string, FIELD(spectra) },
	{ "--figures", NULL, BS_ARG_REQUIRED, "DIR", NULL,
	  "waveform, spectrum, envelope and kurtogram figures", bs_cli_store_string,
	  FIELD(figures) },
	{ "--format", NULL, BS_ARG_REQUIRED, "LIST", NULL,
	  BS_CLI_FORMAT_HELP, bs_cli_store_string, FIELD(formats) },
	{ "--theme", NULL, BS_ARG_REQUIRED, "NAME", NULL,
	  BS_CLI_THEME_HELP, bs_cli_store_string, FIELD(theme) },
	{ "--compare", NULL, BS_ARG_REQUIRED, "FILE", NULL,
	  "simulate that scenario at the measured speed and compare", set_compare, 0 },
	{ "--compare-preset", NULL, BS_ARG_REQUIRED, "P", NULL, "the same for a preset",
	  set_compare, 0 },
	{ "--quiet", "-q", BS_ARG_NONE, NULL, NULL, "no progress bar", bs_cli_store_true,
	  FIELD(quiet) },
};
#undef FIELD

static int parse(bs_analyze_cli *o, int argc, char **argv)
{
	o->mo.analysis.band_auto = 1;
	o->mo.analysis.window = BS_WINDOW_HANN;
	o->mo.fault.tolerance = 0.02;
	o->mo.fault.harmonics = 3;
	o->units = "g";
	bs_cli_spec spec = {
		.cmd = "analyze",
		.synopsis =
			"usage: bearingsim analyze FILE [options]\n"
			"Analyse a measured vibration signal (.mat v4/v5/v7.3, .csv/.tsv, WAV, FLAC, ...):\n"
			"time metrics, Welch spectrum, kurtogram, envelope spectrum and a search for\n"
			"each bearing fault family, then a diagnosis.  --preset and --set give the\n"
			"bearing (bearing.*) and, for --compare, the simulation.\n\n",
		.groups = { { analyze_options, sizeof analyze_options / sizeof analyze_options[0], o },
			    bs_cli_scenario_group(&o->scenario) },
		.positional = take_path,
		.positional_ctx = o,
	};
	int rc = bs_cli_parse(&spec, argc, argv);
	if (rc)
		return rc == BS_CLI_HELP ? -1 : rc;
	if (!o->path)
		return bs_cli_usage_error(&spec, "no FILE given");
	if (o->spectra && o->json && strcmp(o->spectra, "-") == 0) {
		fputs("bearingsim analyze: --spectra - and --json both write to stdout\n", stderr);
		return BS_EXIT_USAGE;
	}
	return 0;
}

static void progress_hook(void *user, double fraction)
{
	bs_progress_update(user, fraction, 0);
}

int bs_cmd_analyze(int argc, char **argv)
{
	bs_analyze_cli o = { 0 };
	int rc = parse(&o, argc, argv);
	if (rc)
		return rc < 0 ? BS_EXIT_OK : rc;
	setlocale(LC_CTYPE, "");
	bs_scenario sc;
	if ((rc = bs_cli_scenario_build(&o.scenario, &sc)))
		return rc;
	o.mo.bearing = sc.bearing;
	o.mo.nominal_rpm = sc.speed.shaft_rpm;
	o.mo.keep_samples = BS_ANALYZE_WAVE_SAMPLES;

	bs_progress bar;
	bs_progress_init(&bar, "analysing", o.quiet || o.json);
	o.mo.progress = progress_hook;
	o.mo.progress_user = &bar;
	bs_measured me;
	bs_error err;
	bs_error_clear(&err);
	rc = bs_measured_analyze(o.path, &o.mo, &me, &err);
	bs_progress_done(&bar);
	if (rc) {
		fprintf(stderr, "bearingsim analyze: %s: %s\n", o.path,
			err.msg[0] ? err.msg : bs_strerror(rc));
		return bs_exit_status(rc);
	}
	rc = bs_analyze_outputs(&o, &me);
	bs_measured_done(&me);
	return rc;
}
