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
		{ "env_line", "env. at fault" }, /* the location's fault frequency */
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

int tui_text_lines_wrap(tui_text_line *out, int *n, int max, const char *text, int width,
			int indent, int role)
{
	int first = 1;
	if (indent >= width)
		indent = 0;
	for (size_t off = 0; text[off] && *n < max; first = 0) {
		int room = first ? width : width - indent;
		size_t next, len = tui_text_wrap_line(text + off, room, &next);
		char piece[sizeof out->text];
		if (len > sizeof piece - (size_t)indent - 1)
			len = sizeof piece - (size_t)indent - 1;
		snprintf(piece, sizeof piece, "%*s%.*s", first ? 0 : indent, "", (int)len, text + off);
		tui_text_fit(out[*n].text, sizeof out[*n].text, piece, width, 0);
		out[(*n)++].role = role;
		off += next;
	}
	return *n;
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

void tui_readouts_caveats(const tui_state *st, bs_caveats *out)
{
	const bs_result *r = st->current;
	if (!r) {
		memset(out, 0, sizeof *out);
		return;
	}
	int with_ens = st->have_ens && tui_scenario_equal(&st->ens_sc, &st->current_sc);
	bs_caveats_build(out, r, with_ens ? &st->ens_verdict : NULL, NULL);
}

void tui_readouts_verdict(const tui_state *st, char *buf, size_t size, int *warn)
{
	*warn = 0;
	if (!st->current) {
		snprintf(buf, size, "no run yet: r runs the scenario");
		return;
	}
	bs_caveats c;
	tui_readouts_caveats(st, &c);
	int serious = bs_caveats_serious(&c);
	if (!c.n) {
		snprintf(buf, size, "no caveats");
		return;
	}
	/* The list is sorted: item 0 is the most serious caveat. */
	const bs_caveat *top = &c.item[0];
	*warn = top->severity == BS_SEVERITY_WARNING;
	char text[2 * BS_CAVEAT_MESSAGE_MAX];
	bs_display_text(top->message, st->utf8, text, sizeof text);
	if (serious > 1)
		snprintf(buf, size, "%s +%d (w): %s", bs_caveat_code_name(top->code), serious - 1,
			 text);
	else if (serious == 1)
		snprintf(buf, size, "%s (w): %s", bs_caveat_code_name(top->code), text);
	else
		snprintf(buf, size, "%s: %s", bs_caveat_code_name(top->code), text);
}

int tui_readouts_caveat_lines(const tui_state *st, int width, tui_text_line *out, int max)
{
	int n = 0;
	if (max <= 0)
		return 0;
	bs_caveats c;
	tui_readouts_caveats(st, &c);
	tui_text_fit(out[n].text, sizeof out[n].text,
		     st->current ? "Verdict (w or q closes)" : "Verdict: no run yet", width, 0);
	out[n++].role = TUI_ROLE_TITLE;
	for (int i = 0; i < c.n && n < max; i++) {
		const bs_caveat *v = &c.item[i];
		int role = v->severity == BS_SEVERITY_WARNING ? TUI_ROLE_WARN : TUI_ROLE_TEXT;
		char msg[2 * BS_CAVEAT_MESSAGE_MAX], text[2 * BS_CAVEAT_MESSAGE_MAX + 64];
		snprintf(text, sizeof text, "%s %s: %s", bs_caveat_severity_name(v->severity),
			 bs_caveat_code_name(v->code),
			 bs_display_text(v->message, st->utf8, msg, sizeof msg));
		tui_text_lines_wrap(out, &n, max, text, width, 2, role);
	}
	return n;
}

int tui_readouts_lines(const tui_state *st, int width, tui_text_line *out, int max)
{
	int n = 0;
	const bs_result *r = st->current;
	int utf8 = st->utf8;
	char tmp[512];
	if (width > 255)
		width = 255;
	if (max <= 0)
		return 0;
	memset(out, 0, sizeof *out * (size_t)max);

	/* Heading: what the numbers are of, and whether they are current; with
	 * a baseline, the column titles over the values. */
	int pin = st->have_baseline;
	int lw = width - (pin ? 30 : 24);
	if (lw < 8)
		lw = 8;
	const char *right = "p pins";
	char cols[96] = "";
	if (pin) {
		char d[16];
		tui_text_fit(d, sizeof d, utf8 ? "\xce\x94" : "chg", 6, 1);
		snprintf(cols, sizeof cols, "%8s %8s      %s", "now", "pin", d);
		right = cols;
	}
	const char *left = !r ? "Readouts" : st->stale ? "Readouts (stale: r runs)" : "Readouts";
	int rw = tui_text_width(right);
	if (width - rw - 1 >= tui_text_width(left)) {
		char head[200];
		tui_text_fit(head, sizeof head, left, width - rw, 0);
		snprintf(out[n].text, sizeof out[n].text, "%s%s", head, right);
	} else if (pin && tui_text_width(left) > lw) {
		/* Stale with a baseline: the columns still get their titles. */
		char head[200];
		tui_text_fit(head, sizeof head, "(stale)", width - rw, 0);
		snprintf(out[n].text, sizeof out[n].text, "%s%s", head, right);
	} else {
		tui_text_fit(out[n].text, sizeof out[n].text, left, width, 0);
	}
	out[n++].role = TUI_ROLE_TITLE;

	/* On a short screen the last line still goes to the verdict. */
	for (int k = 0; tui_readout_keys[k] && n < max - 1; k++) {
		const bs_metric_def *d = bs_metric_find(tui_readout_keys[k]);
		if (!d)
			continue;
		char label[64], lab[96], val[32], bval[32] = "", delta[32] = "";
		short_label(d, utf8, label, sizeof label);
		/* Beside a baseline the labels get 8 columns: say it in fewer words. */
		static const struct { const char *key, *label; } pinned[] = {
			{ "y_ptp", "PTP y" },      { "acc_ptp", "PTP y''" },
			{ "acc_rms", "RMS y''" },  { "crest_factor", "crest" },
			{ "env_line", "env line" },
		};
		for (size_t i = 0; pin && i < sizeof pinned / sizeof pinned[0]; i++)
			if (strcmp(d->key, pinned[i].key) == 0) {
				const char *acc = strstr(pinned[i].label, "y''");
				if (utf8 && acc)
					snprintf(label, sizeof label, "%.*s\xc3\xbf",
						 (int)(acc - pinned[i].label), pinned[i].label);
				else
					snprintf(label, sizeof label, "%s", pinned[i].label);
			}
		tui_text_ellipsize(lab, sizeof lab, label, lw, utf8);
		if (r) {
			double v = d->get(&r->metrics) * d->display_scale;
			snprintf(val, sizeof val, "%.4g", v);
			if (pin) {
				double b = d->get(&st->baseline) * d->display_scale;
				snprintf(bval, sizeof bval, "%.4g", b);
				tui_readouts_delta(v, b, delta, sizeof delta);
			}
		} else {
			snprintf(val, sizeof val, "-");
		}
		const char *u = bs_display_unit(d->display_unit, utf8);
		char fv[48], fb[48], fu[48], fd[48];
		/* A wide value pushes its unit right rather than lose digits. */
		int w0 = pin ? 8 : 9;
		int vw = tui_text_width(val) > w0 ? tui_text_width(val) : w0;
		int bw = tui_text_width(bval) > w0 ? tui_text_width(bval) : w0;
		tui_text_fit(fv, sizeof fv, val, vw, 1);
		tui_text_fit(fu, sizeof fu, u, pin ? 5 : 6, 0);
		tui_text_fit(fd, sizeof fd, delta, pin ? 6 : 7, 1);
		if (pin) {
			tui_text_fit(fb, sizeof fb, bval, bw, 1);
			snprintf(tmp, sizeof tmp, "%s %s %s %s%s", lab, fv, fb, fu, fd);
		} else {
			snprintf(tmp, sizeof tmp, "%s %s %s%s", lab, fv, fu, fd);
		}
		tui_text_ellipsize(out[n].text, sizeof out[n].text, tmp, width, utf8);
		out[n++].role = TUI_ROLE_TEXT;
	}

	/* Fault frequencies from geometry (eq. 8), known even before a run. */
	bs_derived d;
	bs_error err;
	if (n < max - 1 && bs_derive(&st->sc, &d, &err) == BS_OK) {
		snprintf(tmp, sizeof tmp, "BPFO %.2f BPFI %.2f shaft %.1f Hz", d.freq.bpfo,
			 d.freq.bpfi, d.freq.shaft);
		tui_text_ellipsize(out[n].text, sizeof out[n].text, tmp, width, utf8);
		out[n++].role = TUI_ROLE_TEXT;
		if (n < max - 1) {
			snprintf(tmp, sizeof tmp, "BSF %.2f  2%sBSF %.2f  FTF %.2f", d.freq.bsf,
				 utf8 ? "\xc3\x97" : "x", d.freq.bsf2, d.freq.ftf);
			tui_text_ellipsize(out[n].text, sizeof out[n].text, tmp, width, utf8);
			out[n++].role = TUI_ROLE_TEXT;
		}
	}
	if (n < max) {
		int warn;
		tui_readouts_verdict(st, tmp, sizeof tmp, &warn);
		tui_text_ellipsize(out[n].text, sizeof out[n].text, tmp, width, utf8);
		out[n++].role = warn ? TUI_ROLE_WARN : TUI_ROLE_TEXT;
	}
	return n;
}
