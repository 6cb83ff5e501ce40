/* figframe.c - figure page: canvas, theme, title block, caption (figframe.h). */
#include "plot/figframe.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define PT_PER_MM (72.0 / 25.4)

int bs_fig_begin(bs_fig *f, const char *path, double def_w_mm, double def_h_mm,
		 const bs_figure_opts *o, const char *doc_title, bs_error *err)
{
	static const bs_figure_opts none;
	memset(f, 0, sizeof *f);
	if (!o)
		o = &none;
	int rc = bs_theme_load(o->theme, &f->theme, err);
	if (rc)
		return rc;
	bs_style_init(&f->st, &f->theme);
	double w = (o->width_mm > 0 ? o->width_mm : def_w_mm) * PT_PER_MM;
	double h = (o->height_mm > 0 ? o->height_mm : def_h_mm) * PT_PER_MM;
	double dpi = o->dpi > 0 ? o->dpi : 200;
	rc = path ? bs_canvas_open(&f->canvas, path, w, h, dpi, doc_title, err)
		  : bs_canvas_open_memory(&f->canvas, w, h, dpi, err);
	if (rc)
		return rc;
	f->cr = f->canvas.cr;
	f->width = w;
	f->height = h;
	f->markers = o->markers;
	bs_set_color(f->cr, &f->theme.background);
	cairo_paint(f->cr);
	return BS_OK;
}

/* Wrap text to width (pt) and, when draw, draw it from y0 down; returns the line count. */
static int wrap(bs_fig *f, const char *text, double width, double y0, int draw)
{
	const bs_style *st = &f->st;
	double lh = st->font_small * 1.3;
	int lines = 0;
	const char *p = text;
	while (*p) {
		char line[512] = "";
		size_t len = 0;
		const char *q = p, *cut = NULL;
		/* Take words while they fit; a word longer than the line is split. */
		while (*q && *q != '\n') {
			const char *e = q;
			while (*e && *e != ' ' && *e != '\n')
				e++;
			char trial[512];
			snprintf(trial, sizeof trial, "%.*s", (int)(e - p), p);
			if (cut && bs_text_width(f->cr, st, st->font_small, 0, trial, NULL) > width)
				break;
			cut = e;
			q = *e == ' ' ? e + 1 : e;
		}
		if (!cut)
			cut = q;
		len = (size_t)(cut - p);
		snprintf(line, sizeof line, "%.*s", (int)len, p);
		if (draw)
			bs_text(f->cr, st, st->font_small, 0, &f->theme.text, st->pad * 1.5,
				y0 + lines * lh, 0, 0, 0, line);
		lines++;
		p = cut;
		while (*p == ' ' || *p == '\n')
			p++;
	}
	return lines;
}

double bs_fig_header(bs_fig *f, const char *title, const char *subtitle)
{
	const bs_style *st = &f->st;
	double y = st->pad * 1.5;
	if (title && *title) {
		/* Shrink a long title to fit the page, down to the axis-label size. */
		double size = st->font_title + 1, avail = f->width - 3 * st->pad;
		while (size > st->font_label &&
		       bs_text_width(f->cr, st, size, 1, title, NULL) > avail)
			size -= 0.5;
		bs_text(f->cr, st, size, 1, &f->theme.text, st->pad * 1.5, y, 0, 0, 0, title);
		y += size * 1.25;
	}
	/* Subtitle lines are separated by '\n' and wrapped to the page. */
	if (subtitle && *subtitle) {
		y += 1.0;
		int n = wrap(f, subtitle, f->width - 3 * st->pad, y, 1);
		y += n * st->font_small * 1.3 - st->font_small * 0.1;
	}
	return y + st->pad * 0.5;
}

double bs_fig_caption(bs_fig *f, const char *caption)
{
	const bs_style *st = &f->st;
	if (!caption || !*caption)
		return f->height - st->pad;
	double width = f->width - 3 * st->pad;
	int n = wrap(f, caption, width, 0, 0);
	double lh = st->font_small * 1.3;
	double top = f->height - st->pad * 1.5 - (n - 1) * lh - st->font_small * 0.95;
	wrap(f, caption, width, top, 1);
	return top - st->pad;
}

int bs_fig_end(bs_fig *f, bs_error *err)
{
	int rc = bs_canvas_close(&f->canvas, err);
	memset(f, 0, sizeof *f);
	return rc;
}

void bs_fig_abort(bs_fig *f)
{
	bs_canvas_abort(&f->canvas);
	memset(f, 0, sizeof *f);
}

char *bs_fig_number(double v, char *buf, size_t size)
{
	double a = fabs(v);
	if (!isfinite(v)) {
		snprintf(buf, size, "%s", v != v ? "NaN" : v > 0 ? "\u221e" : "\u2212\u221e");
		return buf;
	}
	if (a == 0 || (a >= 1e-4 && a < 1e6)) {
		char tmp[64];
		snprintf(tmp, sizeof tmp, "%.4g", v);
		return bs_text_minus(tmp, buf, size);
	}
	int e = (int)floor(log10(a));
	double m = v / pow(10, e);
	if (fabs(m) >= 9.9995) {
		m /= 10;
		e++;
	}
	static const char *const sup[10] = {
		"\u2070", "\u00b9", "\u00b2", "\u00b3", "\u2074",
		"\u2075", "\u2076", "\u2077", "\u2078", "\u2079"
	};
	char mant[32], ex[64] = "", digits[16];
	snprintf(mant, sizeof mant, "%.3g", m);
	snprintf(digits, sizeof digits, "%d", e < 0 ? -e : e);
	if (e < 0)
		strcat(ex, "\u207b");
	for (const char *p = digits; *p; p++)
		strcat(ex, sup[*p - '0']);
	char tmp[128];
	snprintf(tmp, sizeof tmp, "%s\u00d710%s", mant, ex);
	return bs_text_minus(tmp, buf, size);
}
