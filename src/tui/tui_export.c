/*
 * tui_export.c - figures (plot/figures.h, PNG and PDF) and metrics JSON
 * (cli/report.h, the same object `bearingsim run --json` prints) of one run.
 */
#include "tui/tui_export.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "bearingsim/bearingsim.h"
#include "cli/report.h"
#include "io/atomic_file.h"
#include "io/json.h"

/* The figures arrive with the plot helper's work; build without them until then. */
#if defined(__has_include)
#if __has_include("plot/figures.h")
#include "plot/figures.h"
#define HAVE_FIGURES 1
#endif
#endif
#ifndef HAVE_FIGURES
#define HAVE_FIGURES 0
#endif

int tui_export_has_figures(void)
{
	return HAVE_FIGURES;
}

/* mkdir -p: create dir and its missing parents. */
static int make_dirs(const char *dir, bs_error *err)
{
	char path[4096];
	size_t n = strlen(dir);
	if (n == 0 || n >= sizeof path)
		return bs_error_set(err, BS_ERR_IO, "", "export folder \"%s\" is not usable", dir);
	memcpy(path, dir, n + 1);
	for (size_t i = 1; i <= n; i++) {
		if (path[i] != '/' && path[i] != '\0')
			continue;
		char c = path[i];
		path[i] = '\0';
		if (mkdir(path, 0777) && errno != EEXIST)
			return bs_error_set(err, BS_ERR_IO, "", "cannot create folder %s: %s", path,
					    strerror(errno));
		path[i] = c;
	}
	struct stat sb;
	if (stat(dir, &sb) || !S_ISDIR(sb.st_mode))
		return bs_error_set(err, BS_ERR_IO, "", "%s is not a folder", dir);
	return BS_OK;
}

int tui_export_json(const bs_result *r, const char *path, bs_error *err)
{
	bs_atomic_file af;
	int rc = bs_atomic_open(&af, path, err);
	if (rc)
		return rc;
	bs_json j;
	bs_json_init(&j, af.fp, 1);
	bs_json_object_begin(&j, NULL);
	bs_json_string(&j, "version", BS_VERSION);
	bs_json_scenario(&j, &r->scenario);
	bs_json_derived(&j, &r->scenario, &r->derived);
	bs_json_result_body(&j, r);
	bs_json_object_end(&j);
	bs_json_finish(&j);
	return bs_atomic_commit(&af, err);
}

static void add(char *list, size_t size, const char *name)
{
	size_t used = strlen(list);
	if (used + 1 < size)
		snprintf(list + used, size - used, "%s%s", used ? ", " : "", name);
}

int tui_export_run(const bs_result *r, const char *dir, const char *stem, char *list,
		   size_t size, int *nfiles, bs_error *err)
{
	char path[4096];
	int rc;
	if (size)
		list[0] = '\0';
	*nfiles = 0;
	if ((rc = make_dirs(dir, err)))
		return rc;
	snprintf(path, sizeof path, "%s/%s.json", dir, stem);
	if ((rc = tui_export_json(r, path, err)))
		return rc;
	char name[512];
	snprintf(name, sizeof name, "%s.json", stem);
	add(list, size, name);
	(*nfiles)++;
#if HAVE_FIGURES
	bs_figure_opts o;
	memset(&o, 0, sizeof o);
	o.formats = "png,pdf";
	char written[8192];
	rc = bs_figures_write_run(r, dir, stem, &o, written, sizeof written, err);
	for (char *line = written, *nl; rc == BS_OK && *line; line = nl + 1) {
		nl = strchr(line, '\n');
		if (!nl)
			break;
		*nl = '\0';
		const char *base = strrchr(line, '/');
		(*nfiles)++;
		if (*nfiles <= 3)
			add(list, size, base ? base + 1 : line);
	}
	if (*nfiles > 3) {
		char more[48];
		snprintf(more, sizeof more, "... (%d files)", *nfiles);
		add(list, size, more);
	}
#endif
	return rc;
}
