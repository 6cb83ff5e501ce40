/*
 * style.h - sizes of a figure's type and lines at print size, and the text
 * primitive every figure uses.
 *
 * All lengths are in pt (1/72 in), the unit of a bs_canvas.  The defaults
 * follow journal practice: 7 pt tick labels, 8 pt axis labels, 9 pt titles,
 * 0.75 pt axes, 1 pt data lines.
 */
#ifndef BS_STYLE_H
#define BS_STYLE_H

#include <cairo.h>

#include "config/theme.h"

typedef struct bs_style {
	const bs_theme *theme;   /* colours and font family, not owned */
	double font_tick;        /* tick labels, pt */
	double font_label;       /* axis labels, pt */
	double font_title;       /* panel and figure titles, pt */
	double font_small;       /* legend, marker labels, caption, pt */
	double axis_width;       /* spines and ticks, pt */
	double grid_width;       /* grid lines, pt */
	double line_width;       /* data lines, pt (from the theme) */
	double tick_len;         /* outward tick length, pt */
	double pad;              /* general spacing, pt */
} bs_style;

/* Fill s with the default sizes for theme t (kept by pointer). */
void bs_style_init(bs_style *s, const bs_theme *t);

/* Set the source colour of cr to c. */
void bs_set_color(cairo_t *cr, const bs_rgba *c);

/* Select the theme's font (regular or bold) at size pt. */
void bs_set_font(cairo_t *cr, const bs_style *s, double size, int bold);

/*
 * Width in pt of text (UTF-8) at size pt; *cap (optional) gets the
 * height of a capital letter, the reference for vertical alignment.
 */
double bs_text_width(cairo_t *cr, const bs_style *s, double size, int bold,
		     const char *text, double *cap);

/*
 * Draw text (UTF-8) at (x, y) pt in colour c.  ha: 0 left, 0.5 centre,
 * 1 right of x.  va: 0 capitals hang from y, 0.5 capitals centred on y,
 * 1 baseline on y.  angle: rotation in radians about (x, y), counter-
 * clockwise (pi/2 for a y-axis label).
 */
void bs_text(cairo_t *cr, const bs_style *s, double size, int bold, const bs_rgba *c,
	     double x, double y, double ha, double va, double angle, const char *text);

/*
 * Copy a number label into out, turning ASCII '-' into the typographic
 * minus U+2212.  Returns out.
 */
char *bs_text_minus(const char *in, char *out, size_t size);

#endif /* BS_STYLE_H */
