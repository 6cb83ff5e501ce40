/*
 * figframe.h - one figure page: its canvas, theme and type sizes, a title
 * block at the top and a caption at the bottom.  Panels (panels.h, or any
 * bs_axes) fill the space between.
 *
 *   bs_fig f;
 *   if (bs_fig_begin(&f, "out.pdf", 120, 80, opts, "Sweep", err)) return err->status;
 *   double top = bs_fig_header(&f, "Title", "a line of readouts");
 *   double bottom = bs_fig_caption(&f, opts->caption);
 *   ... panels in (0, top) .. (f.width, bottom) ...
 *   return bs_fig_end(&f, err);
 */
#ifndef BS_FIGFRAME_H
#define BS_FIGFRAME_H

#include "plot/canvas.h"
#include "plot/figures.h"
#include "plot/style.h"

typedef struct bs_fig {
	bs_canvas canvas;
	cairo_t *cr;            /* canvas.cr */
	bs_theme theme;
	bs_style st;            /* points at theme */
	double width, height;   /* page, pt */
	unsigned markers;       /* bs_mark_flags from the options */
} bs_fig;

/*
 * Load the theme named in o (NULL o = defaults), take the page size from o
 * or def_w_mm x def_h_mm, open the canvas for path (an in-memory raster
 * when path is NULL, for tests) and paint the background.  doc_title goes
 * into the PDF/SVG metadata.  Errors as bs_theme_load and bs_canvas_open;
 * f is then empty.  f must not be moved after this (f->st points into it).
 */
int bs_fig_begin(bs_fig *f, const char *path, double def_w_mm, double def_h_mm,
		 const bs_figure_opts *o, const char *doc_title, bs_error *err);

/*
 * Draw a bold title and, when subtitle is non-NULL, smaller lines under it
 * (separated by '\n'), all left-aligned at the top.  Returns the y (pt) below them.
 */
double bs_fig_header(bs_fig *f, const char *title, const char *subtitle);

/*
 * Draw caption (NULL or "" for none) at the bottom of the page, wrapped at
 * word boundaries to the page width.  Returns the y (pt) above it.
 */
double bs_fig_caption(bs_fig *f, const char *caption);

/* Write the file (bs_canvas_close) and release f.  f is empty afterwards. */
int bs_fig_end(bs_fig *f, bs_error *err);

/* Release f without writing; no file is left.  Safe on an empty f. */
void bs_fig_abort(bs_fig *f);

/*
 * Format v with 4 significant digits for text: "51.17", "0.00995",
 * "4.78×10⁻⁵" (UTF-8).  Returns buf.
 */
char *bs_fig_number(double v, char *buf, size_t size);

#endif /* BS_FIGFRAME_H */
