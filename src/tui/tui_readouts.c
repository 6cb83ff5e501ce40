/* tui_readouts.c - readout lines shared by the screen and the batch mode. */
#include "tui/tui_readouts.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "bearingsim/metric_table.h"
#include "io/display_units.h"
#include "tui/tui_grid.h"
#include "tui/tui_text.h"

const char *const tui_readout_keys[] = {
	"y_ptp", "acc_ptp", "acc_rms", "crest_factor", "kurtosis", "env_line", NULL
};

/* Short labels where the table's would not fit a 38-column panel. */
static const char *short_label(const bs_metric_def *d, int utf8, char *buf, size_t size)
{
	static const struct { const char *key, *label; } shorter[] = {
		{ "crest_factor", "crest factor" },
		{ "kurtosis", "kurtosis" },
		{ "env_line", "envelope @ORDF" },
	};
	const char *l = d->label;
	for (size_t i = 0; i < sizeof shorter / sizeof shorter[0]; i++)
		if (strcmp(d->key, shorter[i].key) == 0)
			l = shorter[i].label;
	const char *acc = strstr(l, "y''");
	if (utf8 && acc)
		snprintf(buf, size, "%.*s\xc3\xbf%s", (int)(acc - l), l, acc + 3);
	else
		snprintf(buf, size, "%s", l);
	return buf;
}

void tui_readouts_delta(double now, double base, char *buf, size_t size)
{
	if (!isfinite(now) || !isfinite(base) || base == 0) {
		snprintf(buf, size, "%s", "");
		return;
	}
	double pct = 100 * (now - base) / fabs(base);
	if (fabs(pct) >= 9999)
		snprintf(buf, size, "%+.0fx", (now - base) / fabs(base));
	else if (fabs(pct) >= 10)
		snprintf(buf, size, "%+.0f%%", pct);
	else
		snprintf(buf, size, "%+.1f%%", pct);
}

void tui_readouts_verdict(const tui_state *st, char *buf, size_t size, int *warn)
{
	*warn = 0;
	const bs_result *r = st->current;
	if (!r) {
		snprintf(buf, size, "no run yet: r runs the scenario");
		return;
	}
	/*
	 * Ensemble hook.  include/bearingsim/ensemble.h is being written
	 * elsewhere; when it lands, a run with ensembles on carries its
	 * verdict and it is reported here first ("sensitive: PTP spread 34 %").
	 * Until then the workbench says what it knows without one.
	 */
	const bs_scenario *sc = &r->scenario;
	if (st->have_ens && tui_scenario_equal(&st->ens_sc, sc)) {
		*warn = st->ens_sensitive;
		snprintf(buf, size, "%s (%d runs): %s spread %.1f%%",
			 st->ens_sensitive ? "SENSITIVE" : "robust", st->ens_members,
			 st->ens_worst, 100 * st->ens_worst_spread);
		return;
	}
	if (sc->defect.shape != BS_DEFECT_NONE && tui_teach_chaotic(sc)) {
		*warn = 1;
		snprintf(buf, size, "chaotic range: PTP unreliable");
	} else if (sc->defect.shape != BS_DEFECT_NONE && sc->solver.method == BS_METHOD_RK4) {
		snprintf(buf, size, "paper scheme (rk4): not converged");
	} else {
		snprintf(buf, size, st->ensemble ? "ensemble pending" : "no ensemble: E turns them on");
	}
}

int tui_readouts_lines(const tui_state *st, int width, tui_text_line *out, int max)
{
	int n = 0;
	const bs_result *r = st->current;
	int utf8 = st->utf8;
	char tmp[256];
	if (width > 255)
		width = 255;
	if (max <= 0)
		return 0;
	memset(out, 0, sizeof *out * (size_t)max);

	/* Heading: what the numbers are of, and whether they are current. */
	const char *right = st->have_baseline ? (utf8 ? "\xce\x94 vs pin" : "vs pin") : "p pins";
	const char *left = !r ? "Readouts" : st->stale ? "Readouts (stale: r runs)" : "Readouts";
	int rw = tui_text_width(right);
	if (width - rw - 1 >= tui_text_width(left)) {
		char head[200];
		tui_text_fit(head, sizeof head, left, width - rw, 0);
		snprintf(out[n].text, sizeof out[n].text, "%s%s", head, right);
	} else {
		tui_text_fit(out[n].text, sizeof out[n].text, left, width, 0);
	}
	out[n++].role = TUI_ROLE_TITLE;

	int lw = width - 24;
	if (lw < 8)
		lw = 8;
	for (int k = 0; tui_readout_keys[k] && n < max; k++) {
		const bs_metric_def *d = bs_metric_find(tui_readout_keys[k]);
		if (!d)
			continue;
		char label[64], lab[96], val[32], delta[32] = "";
		short_label(d, utf8, label, sizeof label);
		tui_text_fit(lab, sizeof lab, label, lw, 0);
		if (r) {
			double v = d->get(&r->metrics) * d->display_scale;
			snprintf(val, sizeof val, "%.4g", v);
			if (st->have_baseline)
				tui_readouts_delta(v, d->get(&st->baseline) * d->display_scale,
						   delta, sizeof delta);
		} else {
			snprintf(val, sizeof val, "-");
		}
		const char *u = bs_display_unit(d->display_unit, utf8);
		char fv[48], fu[48], fd[48];
		tui_text_fit(fv, sizeof fv, val, 9, 1);
		tui_text_fit(fu, sizeof fu, u, 6, 0);
		tui_text_fit(fd, sizeof fd, delta, 7, 1);
		snprintf(tmp, sizeof tmp, "%s %s %s%s", lab, fv, fu, fd);
		tui_text_fit(out[n].text, sizeof out[n].text, tmp, width, 0);
		out[n++].role = st->stale ? TUI_ROLE_DIM : TUI_ROLE_TEXT;
	}

	/* Fault frequencies from geometry (eq. 8), known even before a run. */
	bs_derived d;
	bs_error err;
	if (n < max && bs_derive(&st->sc, &d, &err) == BS_OK) {
		snprintf(tmp, sizeof tmp, "BPFO %.2f BPFI %.2f shaft %.1f Hz", d.freq.bpfo,
			 d.freq.bpfi, d.freq.shaft);
		tui_text_fit(out[n].text, sizeof out[n].text, tmp, width, 0);
		out[n++].role = TUI_ROLE_TEXT;
		if (n < max) {
			snprintf(tmp, sizeof tmp, "BSF %.2f  2%sBSF %.2f  FTF %.2f", d.freq.bsf,
				 utf8 ? "\xc3\x97" : "x", d.freq.bsf2, d.freq.ftf);
			tui_text_fit(out[n].text, sizeof out[n].text, tmp, width, 0);
			out[n++].role = TUI_ROLE_TEXT;
		}
	}
	if (n < max) {
		int warn;
		tui_readouts_verdict(st, tmp, sizeof tmp, &warn);
		tui_text_fit(out[n].text, sizeof out[n].text, tmp, width, 0);
		out[n++].role = warn ? TUI_ROLE_WARN : TUI_ROLE_DIM;
	}
	return n;
}
