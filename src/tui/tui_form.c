/* tui_form.c - panels and field operations over the parameter table. */
#include "tui/tui_form.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/display_units.h"

/* Which key groups go on which panel.  Anything else lands on the last. */
static const struct {
	const char *title;
	const char *groups[3];
} layout[] = {
	{ "Geometry", { "bearing", NULL } },
	{ "Load/speed", { "load", "speed", NULL } },
	{ "Defect", { "defect", NULL } },
	{ "Solver", { "solver", "analysis", NULL } },
	{ "Init/plot", { "initial", "plot", NULL } },
};
#define NPANELS ((int)(sizeof layout / sizeof layout[0]))

static tui_panel panels[NPANELS];
static int built;

static int in_group(const char *key, const char *group)
{
	size_t n = strlen(group);
	return strncmp(key, group, n) == 0 && key[n] == '.';
}

static void build(void)
{
	size_t n;
	const bs_param *p = bs_params(&n);
	for (int k = 0; k < NPANELS; k++) {
		panels[k].title = layout[k].title;
		panels[k].nrows = 0;
	}
	for (size_t i = 0; i < n; i++) {
		int target = NPANELS - 1;
		for (int k = 0; k < NPANELS; k++)
			for (int g = 0; layout[k].groups[g]; g++)
				if (in_group(p[i].key, layout[k].groups[g])) {
					target = k;
					goto found;
				}
found:
		if (panels[target].nrows < TUI_PANEL_ROWS_MAX)
			panels[target].rows[panels[target].nrows++] = &p[i];
	}
	built = 1;
}

const tui_panel *tui_form_panels(int *count)
{
	if (!built)
		build();
	if (count)
		*count = NPANELS;
	return panels;
}

int tui_form_locate(const char *key, int *row)
{
	int np;
	const tui_panel *pa = tui_form_panels(&np);
	for (int k = 0; k < np; k++)
		for (int r = 0; r < pa[k].nrows; r++)
			if (strcmp(pa[k].rows[r]->key, key) == 0) {
				if (row)
					*row = r;
				return k;
			}
	return -1;
}

void tui_form_label(const bs_param *p, char *buf, size_t size)
{
	/* Unit suffixes as the keys spell them, longest first. */
	static const char *const suffix[] = {
		"_mm_per_s", "_ns_per_m", "_rpm", "_gpa", "_deg", "_mm", "_um",
		"_kg", "_hz", "_n", "_s", "_m", NULL
	};
	const char *dot = strchr(p->key, '.');
	const char *name = dot ? dot + 1 : p->key;
	size_t len = strlen(name);
	for (int i = 0; suffix[i]; i++) {
		size_t sl = strlen(suffix[i]);
		if (len > sl && strcmp(name + len - sl, suffix[i]) == 0) {
			len -= sl;
			break;
		}
	}
	if (len >= size)
		len = size ? size - 1 : 0;
	for (size_t i = 0; i < len; i++)
		buf[i] = name[i] == '_' ? ' ' : name[i];
	if (size)
		buf[len] = '\0';
}

void tui_form_value(const bs_scenario *sc, const bs_param *p, int utf8, char *buf,
		    size_t size)
{
	char v[64];
	bs_param_format(sc, p, v, sizeof v);
	if (((p->flags & BS_PARAM_ZERO_AUTO) && bs_param_get(sc, p) == 0) ||
	    bs_param_is_auto(sc, p)) {
		snprintf(buf, size, "auto");
		return;
	}
	const char *unit = bs_display_unit(p->unit, utf8);
	snprintf(buf, size, "%s%s%s", v, unit[0] && strcmp(p->unit, "deg") ? " " : "", unit);
}

/* Round v to a multiple of step, keeping the noise of scale factors out. */
static double snap(double v, double step)
{
	if (step <= 0)
		return v;
	double r = round(v / step) * step;
	/* 12 significant digits: enough for any value a person types. */
	char buf[32];
	snprintf(buf, sizeof buf, "%.12g", r);
	return strtod(buf, NULL);
}

int tui_form_step(bs_scenario *sc, const bs_param *p, int dir, bs_error *err)
{
	double v = bs_param_get(sc, p), nv;
	bs_error_clear(err);
	if (p->type == BS_PARAM_CHOICE) {
		int n = (int)p->max + 1;
		nv = (double)((((int)v + dir) % n + n) % n);
	} else if (p->type == BS_PARAM_INT) {
		nv = v + dir * (p->step >= 1 ? p->step : 1);
	} else if ((p->flags & BS_PARAM_ZERO_AUTO) && v == 0) {
		if (dir < 0)
			return BS_OK;
		nv = p->min;
	} else if (bs_param_is_auto(sc, p)) {
		/* From what auto stands for (or the row's default), one step away. */
		double base = bs_param_auto_value(sc, p);
		if (!isfinite(base))
			base = p->def;
		nv = snap(base + dir * p->step, p->step);
	} else if (p->flags & BS_PARAM_LOG_STEP) {
		nv = dir > 0 ? v * p->step : v / p->step;
		char buf[32];
		snprintf(buf, sizeof buf, "%.6g", nv);
		nv = strtod(buf, NULL);
	} else {
		nv = snap(v + dir * p->step, p->step);
	}
	if (p->type != BS_PARAM_CHOICE) {
		if (nv > p->max)
			nv = p->max;
		if (nv < p->min)
			nv = (p->flags & BS_PARAM_ZERO_AUTO) && dir < 0 ? 0 : p->min;
	}
	if (nv == v)
		return BS_OK;
	bs_scenario tmp = *sc;
	int rc = bs_param_set(&tmp, p, nv, err);
	if (!rc)
		rc = bs_scenario_validate(&tmp, err);
	if (!rc)
		*sc = tmp;
	return rc;
}

int tui_form_try(const bs_scenario *sc, const bs_param *p, const char *text, bs_scenario *out,
		 bs_error *err)
{
	bs_scenario tmp = *sc;
	bs_error_clear(err);
	while (*text == ' ')
		text++;
	if (!*text)
		return bs_error_set(err, BS_ERR_PARSE, p->key, "type a value for %s", p->key);
	int rc = bs_param_set_text(&tmp, p, text, err);
	if (!rc)
		rc = bs_scenario_validate(&tmp, err);
	if (!rc && out)
		*out = tmp;
	return rc;
}

int tui_scenario_equal(const bs_scenario *a, const bs_scenario *b)
{
	size_t n;
	const bs_param *p = bs_params(&n);
	for (size_t i = 0; i < n; i++)
		if (bs_param_get(a, &p[i]) != bs_param_get(b, &p[i]))
			return 0;
	return 1;
}
