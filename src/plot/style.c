/* style.c - type and line sizes, text drawing (see style.h). */
#include "plot/style.h"

#include <string.h>

void bs_style_init(bs_style *s, const bs_theme *t)
{
	s->theme = t;
	s->font_tick = 7.0;
	s->font_label = 8.0;
	s->font_title = 9.0;
	s->font_small = 7.0;
	s->axis_width = 0.75;
	s->grid_width = 0.75;
	s->line_width = t->line_width > 0 ? t->line_width : 1.0;
	s->tick_len = 3.0;
	s->pad = 3.0;
}

void bs_set_color(cairo_t *cr, const bs_rgba *c)
{
	if (c->a >= 1.0)
		cairo_set_source_rgb(cr, c->r, c->g, c->b);
	else
		cairo_set_source_rgba(cr, c->r, c->g, c->b, c->a);
}

void bs_set_font(cairo_t *cr, const bs_style *s, double size, int bold)
{
	const char *family = s->theme && s->theme->font[0] ? s->theme->font : "DejaVu Sans";
	cairo_select_font_face(cr, family, CAIRO_FONT_SLANT_NORMAL,
			       bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
	cairo_set_font_size(cr, size);
}

double bs_text_width(cairo_t *cr, const bs_style *s, double size, int bold,
		     const char *text, double *cap)
{
	cairo_text_extents_t te;
	bs_set_font(cr, s, size, bold);
	cairo_text_extents(cr, text, &te);
	if (cap)
		*cap = 0.73 * size; /* DejaVu Sans cap height is 0.729 em */
	return te.x_advance;
}

void bs_text(cairo_t *cr, const bs_style *s, double size, int bold, const bs_rgba *c,
	     double x, double y, double ha, double va, double angle, const char *text)
{
	double cap;
	double w = bs_text_width(cr, s, size, bold, text, &cap);
	cairo_save(cr);
	cairo_translate(cr, x, y);
	if (angle != 0)
		cairo_rotate(cr, -angle);
	bs_set_color(cr, c);
	cairo_move_to(cr, -ha * w, cap * (1.0 - va));
	cairo_show_text(cr, text);
	cairo_new_path(cr);
	cairo_restore(cr);
}

char *bs_text_minus(const char *in, char *out, size_t size)
{
	size_t o = 0;
	if (size == 0)
		return out;
	for (const char *p = in; *p && o + 1 < size; p++) {
		if (*p == '-' && o + 4 < size) {
			memcpy(out + o, "\u2212", 3);
			o += 3;
		} else if (*p != '-') {
			out[o++] = *p;
		} else {
			break;
		}
	}
	out[o] = '\0';
	return out;
}
