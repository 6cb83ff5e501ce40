/* figures.c - figure kinds of a run and of comparisons, to files (figures.h). */
#include "plot/figures.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "io/report.h"
#include "plot/figframe.h"
#include "plot/panels.h"

static const char *const run_kinds[] = { "report", "orbit", "waveform", "spectrum", "envelope" };
static const char *const compare_kinds[] = { "waveform", "spectrum", "envelope" };

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

int bs_figure_kind_valid(const char *kind, int compare)
{
	const char *const *k = compare ? compare_kinds : run_kinds;
	size_t n = compare ? COUNT(compare_kinds) : COUNT(run_kinds);
	for (size_t i = 0; kind && i < n; i++)
		if (!strcmp(kind, k[i]))
			return 1;
	return 0;
}

void bs_figure_default_size(const char *kind, int compare, double *width_mm,
			    double *height_mm)
{
	/* Single-column panels are 88 mm wide, the report a full 180 mm page width. */
	if (!strcmp(kind, "report")) {
		*width_mm = 180;
		*height_mm = 140;
	} else if (!strcmp(kind, "waveform")) {
		*width_mm = compare ? 120 : 88;
		*height_mm = compare ? 100 : 88;
	} else if (!strcmp(kind, "orbit")) {
		*width_mm = 88;
		*height_mm = 80;
	} else {
		*width_mm = compare ? 120 : 88;
		*height_mm = compare ? 75 : 66;
	}
}

static const char *kind_title(const char *kind)
{
	if (!strcmp(kind, "orbit"))
		return "Orbit";
	if (!strcmp(kind, "waveform"))
		return "Time waveforms";
	if (!strcmp(kind, "spectrum"))
		return "Displacement spectrum";
	if (!strcmp(kind, "envelope"))
		return "Envelope spectrum";
	return "Report";
}

/* The scheme in a few words, with its step or tolerance. */
static void method_text(const bs_scenario *sc, char *buf, size_t size)
{
	char v[48];
	switch (sc->solver.method) {
	case BS_METHOD_RK4:
		snprintf(buf, size, "classic RK4, step %s \u00b5s (as the paper)",
			 bs_fig_number(sc->solver.step * 1e6, v, sizeof v));
		break;
	case BS_METHOD_RK4_ALIGNED:
		snprintf(buf, size, "classic RK4, edge-aligned steps \u2264 %s \u00b5s",
			 bs_fig_number(sc->solver.step * 1e6, v, sizeof v));
		break;
	case BS_METHOD_DP54:
		snprintf(buf, size, "Dormand\u2013Prince 5(4), rtol %s",
			 bs_fig_number(sc->solver.rtol, v, sizeof v));
		break;
	default:
		snprintf(buf, size, "%s", bs_method_name(sc->solver.method));
		break;
	}
}

void bs_report_readouts(const bs_result *r, char *buf, size_t size)
{
	const bs_metrics *m = &r->metrics;
	const bs_scenario *sc = &r->scenario;
	char a[48], b[48], c[48], d[48], e[48], g[48];
	bs_fig_number(m->y.ptp * 1e6, a, sizeof a);
	bs_fig_number(m->ay.ptp, b, sizeof b);
	bs_fig_number(m->ay.rms, c, sizeof c);
	bs_fig_number(m->ay.kurtosis, d, sizeof d);
	bs_fig_number(m->disp_line * 1e6, e, sizeof e);
	bs_fig_number(m->env_line, g, sizeof g);
	char win0[32], win1[32], method[128], line[96];
	bs_fig_number(r->trace.t0, win0, sizeof win0);
	bs_fig_number(bs_scenario_duration(sc), win1, sizeof win1);
	method_text(sc, method, sizeof method);
	/* No peak near the fault frequency: its level there bounds any line (spectrum.h). */
	if (isfinite(m->line_frequency))
		snprintf(line, sizeof line, "Line at %.2f Hz: spectrum %s", m->line_frequency, e);
	else
		snprintf(line, sizeof line, "No line near %.2f Hz: spectrum \u2264 %s",
			 r->derived.fault_frequency, e);
	/* A cut line is still a readable line: truncation is fine here. */
	int len = snprintf(buf, size,
		 "PTP y = %s \u00b5m  \u00b7  PTP \u00ff = %s m/s\u00b2  \u00b7  RMS \u00ff = %s m/s\u00b2"
		 "  \u00b7  kurtosis \u00ff = %s\n"
		 "%s \u00b5m, envelope %s m/s\u00b2  \u00b7  %s  \u00b7  window %s\u2013%s s, %g kHz",
		 a, b, c, d, line, g, method, win0, win1, r->trace.fs / 1e3);
	(void)len;
}

/* Ball passes the report's waveform panel zooms on (the whole span is its overview). */
#define REPORT_PASSES 4

/*
 * The caption of a figure of r: the user's, then what the pictures do not
 * say themselves (how the y spectrum is scaled when it is the paper's
 * |Y|/N, the window the spectra were drawn with).
 */
static const char *caption_of(const bs_result *r, const char *kind, const char *user, char *buf,
			      size_t size)
{
	int spectra = !strcmp(kind, "report") || !strcmp(kind, "spectrum") ||
		      !strcmp(kind, "envelope");
	const bs_plot_prefs *pp = &r->scenario.plot;
	char note[256] = "";
	if (spectra && r->scenario.analysis.scaling == BS_SCALING_PAPER && strcmp(kind, "envelope"))
		snprintf(note, sizeof note, "Amplitude of y as the paper's |Y|/N, half the "
			 "single-sided amplitude. ");
	if (spectra && (pp->spectrum_window != BS_WINDOW_RECT || pp->welch_segments > 1)) {
		static const char *const shown[] = { [BS_WINDOW_RECT] = "rectangular",
						     [BS_WINDOW_HANN] = "Hann",
						     [BS_WINDOW_FLATTOP] = "flat-top" };
		int w = pp->spectrum_window;
		const char *name = w >= 0 && w < BS_WINDOW_COUNT ? shown[w] : bs_window_name(w);
		size_t used = strlen(note);
		if (pp->welch_segments > 1)
			snprintf(note + used, sizeof note - used, "Spectra drawn as Welch averages of %d "
				 "half-overlapping segments, %s window. ", pp->welch_segments, name);
		else
			snprintf(note + used, sizeof note - used, "Spectra drawn with a %s window. ",
				 name);
	}
	if (!note[0])
		return user;
	size_t nl = strlen(note);
	note[nl - 1] = '\0'; /* the trailing space */
	snprintf(buf, size, "%s%s%s", user && *user ? user : "", user && *user ? " " : "", note);
	return buf;
}

static void draw_report(bs_fig *f, const bs_result *r, const char *title,
			const char *caption)
{
	/* An empty title (--title "") is a journal figure: no header at all. */
	double top = f->st.pad * 0.5;
	if (title && *title) {
		char sub[1024];
		bs_report_readouts(r, sub, sizeof sub);
		top = bs_fig_header(f, title, sub);
	}
	double bottom = bs_fig_caption(f, caption);
	double gap = 4.0;
	double cw = (f->width - gap) / 2, chh = (bottom - top - gap) / 2;
	const bs_result *runs[1] = { r };
	bs_panel_orbit(f, 0, top, cw, chh, runs, NULL, 1, "(a) Orbit");
	bs_panel_waveforms(f, cw + gap, top, cw, chh, runs, NULL, 1, "(b) Time waveforms",
			   REPORT_PASSES);
	bs_panel_spectrum(f, 0, top + chh + gap, cw, chh, runs, NULL, 1,
			  BS_SPECTRUM_DISPLACEMENT, "(c) Spectrum of y");
	bs_panel_spectrum(f, cw + gap, top + chh + gap, cw, chh, runs, NULL, 1,
			  BS_SPECTRUM_ENVELOPE, "(d) Envelope spectrum of \u00ff");
}

static void draw_kind(bs_fig *f, const bs_result *const *runs, const char *const *labels,
		      size_t n, const char *kind, const char *title, const char *caption)
{
	char cap[2048];
	if (!strcmp(kind, "report")) {
		draw_report(f, runs[0], title, caption_of(runs[0], kind, caption, cap, sizeof cap));
		return;
	}
	double top = bs_fig_header(f, title, NULL);
	double bottom = bs_fig_caption(f, caption_of(runs[0], kind, caption, cap, sizeof cap));
	double h = bottom - top;
	if (!strcmp(kind, "orbit"))
		bs_panel_orbit(f, 0, top, f->width, h, runs, labels, n, NULL);
	else if (!strcmp(kind, "waveform"))
		bs_panel_waveforms(f, 0, top, f->width, h, runs, labels, n, NULL, 0);
	else
		bs_panel_spectrum(f, 0, top, f->width, h, runs, labels, n,
				  !strcmp(kind, "envelope") ? BS_SPECTRUM_ENVELOPE :
				  BS_SPECTRUM_DISPLACEMENT, NULL);
}

static int render(const bs_result *const *runs, const char *const *labels, size_t n,
		  const char *kind, int compare, const char *path, const bs_figure_opts *o,
		  bs_error *err)
{
	static const bs_figure_opts none;
	if (!o)
		o = &none;
	if (!bs_figure_kind_valid(kind, compare))
		return bs_error_set(err, BS_ERR_INVALID, "kind",
				    "unknown figure kind \"%s\" (expected %s)", kind ? kind : "",
				    compare ? "waveform, spectrum or envelope" :
				    "report, orbit, waveform, spectrum or envelope");
	if (n < 1 || n > BS_THEME_SERIES_MAX)
		return bs_error_set(err, BS_ERR_INVALID, "", "a comparison takes 1 to %d runs, not %zu",
				    BS_THEME_SERIES_MAX, n);
	double w, h;
	bs_figure_default_size(kind, compare, &w, &h);

	char title[256];
	if (o->title)
		snprintf(title, sizeof title, "%s", o->title);
	else if (compare)
		snprintf(title, sizeof title, "%s, %g r/min", kind_title(kind),
			 runs[0]->scenario.speed.shaft_rpm);
	else if (!strcmp(kind, "report"))
		bs_case_title(&runs[0]->scenario, 1, title, sizeof title);
	else
		bs_case_title(&runs[0]->scenario, 0, title, sizeof title);

	bs_fig f;
	int rc = bs_fig_begin(&f, path, w, h, o, title, err);
	if (rc)
		return rc;
	/* A run's figure carries its verdict unless the caller gave a caption. */
	char verdict[1024] = "";
	if (!o->caption && !compare)
		bs_report_caveats_caption(&runs[0]->caveats, 1, verdict, sizeof verdict);
	draw_kind(&f, runs, labels, n, kind, title, o->caption ? o->caption : verdict);
	return bs_fig_end(&f, err);
}

int bs_figure_write(const bs_result *r, const char *kind, const char *path,
		    const bs_figure_opts *o, bs_error *err)
{
	const bs_result *runs[1] = { r };
	return render(runs, NULL, 1, kind, 0, path, o, err);
}

int bs_figure_write_compare(const bs_result *const *runs, const char *const *labels,
			    size_t n, const char *kind, const char *path,
			    const bs_figure_opts *o, bs_error *err)
{
	return render(runs, labels, n, kind, 1, path, o, err);
}

int bs_figure_parse_formats(const char *text, char fmts[][8], int max, bs_error *err)
{
	int n = 0;
	const char *p = text && *text ? text : "png";
	while (*p) {
		size_t len = strcspn(p, ",");
		char probe[24];
		snprintf(probe, sizeof probe, "x.%.*s", (int)(len < 8 ? len : 8), p);
		int fmt = len && len < 5 ? bs_format_from_path(probe) : -1;
		if (fmt < 0)
			return bs_error_set(err, BS_ERR_INVALID, "format",
					    "unknown figure format \"%.*s\" (expected png, pdf or svg)",
					    (int)len, p), -1;
		int dup = 0;
		for (int i = 0; i < n; i++)
			dup |= !strcmp(fmts[i], bs_format_ext(fmt));
		if (!dup && n < max)
			snprintf(fmts[n++], 8, "%s", bs_format_ext(fmt));
		p += len;
		if (*p == ',')
			p++;
	}
	return n;
}

int bs_figures_write_set(const char *const *kinds, size_t nkinds, const char *dir,
			 const char *stem, const char *formats, bs_figure_writer write, void *user,
			 char *written, size_t written_size, bs_error *err)
{
	char fmts[3][8];
	int nf = bs_figure_parse_formats(formats, fmts, 3, err);
	if (nf < 0)
		return err ? err->status : BS_ERR_INVALID;
	if (written && written_size)
		written[0] = '\0';
	size_t used = 0;
	for (int i = 0; i < nf; i++) {
		for (size_t k = 0; k < nkinds; k++) {
			char path[4096];
			snprintf(path, sizeof path, "%s%s%s-%s.%s", dir && *dir ? dir : ".",
				 dir && *dir && dir[strlen(dir) - 1] == '/' ? "" : "/",
				 stem && *stem ? stem : "bearingsim", kinds[k], fmts[i]);
			int rc = write(user, kinds[k], path, err);
			if (rc)
				return rc;
			if (written && used < written_size)
				used += (size_t)snprintf(written + used, written_size - used, "%s\n", path);
		}
	}
	return BS_OK;
}

typedef struct run_set {
	const bs_result *r;
	const bs_figure_opts *o;
} run_set;

static int write_run_kind(void *user, const char *kind, const char *path, bs_error *err)
{
	const run_set *rs = user;
	return bs_figure_write(rs->r, kind, path, rs->o, err);
}

int bs_figures_write_run(const bs_result *r, const char *dir, const char *stem,
			 const bs_figure_opts *o, char *written, size_t written_size,
			 bs_error *err)
{
	run_set rs = { r, o };
	return bs_figures_write_set(run_kinds, COUNT(run_kinds), dir, stem, o ? o->formats : NULL,
				    write_run_kind, &rs, written, written_size, err);
}

int bs_figure_parse_size(const char *text, double *width_mm, double *height_mm)
{
	if (!text)
		return -1;
	char *end;
	double w = strtod(text, &end);
	if (end == text || (*end != 'x' && *end != 'X'))
		return -1;
	const char *p = end + 1;
	double h = strtod(p, &end);
	if (end == p)
		return -1;
	double unit = 1;
	if (!strcmp(end, "") || !strcmp(end, "mm"))
		unit = 1;
	else if (!strcmp(end, "cm"))
		unit = 10;
	else if (!strcmp(end, "in"))
		unit = 25.4;
	else
		return -1;
	if (!(w > 0 && h > 0 && isfinite(w) && isfinite(h)))
		return -1;
	*width_mm = w * unit;
	*height_mm = h * unit;
	return 0;
}

int bs_figure_parse_markers(const char *text, unsigned *flags)
{
	static const struct { const char *name; unsigned flag; } names[] = {
		{ "bpfo", BS_MARK_BPFO }, { "ordf", BS_MARK_BPFO }, { "vcf", BS_MARK_BPFO },
		{ "bpfi", BS_MARK_BPFI }, { "bsf", BS_MARK_BSF }, { "2bsf", BS_MARK_BSF2 },
		{ "ftf", BS_MARK_FTF }, { "shaft", BS_MARK_SHAFT },
		{ "all", BS_MARK_BPFO | BS_MARK_BPFI | BS_MARK_BSF | BS_MARK_BSF2 | BS_MARK_FTF |
			 BS_MARK_SHAFT },
		{ "none", BS_MARK_NONE },
	};
	unsigned f = 0;
	const char *p = text ? text : "";
	if (!*p)
		return -1;
	while (*p) {
		size_t len = strcspn(p, ",");
		int found = 0;
		for (size_t i = 0; i < COUNT(names) && !found; i++)
			if (strlen(names[i].name) == len && !strncasecmp(p, names[i].name, len)) {
				f |= names[i].flag;
				found = 1;
			}
		if (!found)
			return -1;
		p += len;
		if (*p == ',')
			p++;
	}
	*flags = f;
	return 0;
}
