/*
 * canvas.h - a Cairo drawing surface for one figure file (PNG, PDF, SVG),
 * written atomically.
 *
 * Drawing code always works in points (1/72 in) with the origin at the top
 * left, whatever the format: a PNG canvas is scaled by dpi/72.  Text
 * metrics are unhinted so that PNG, PDF and SVG lay out identically.
 * The file appears only when bs_canvas_close succeeds: output goes to a
 * temporary file beside the target (io/atomic_file.h) that is renamed over
 * it at the end, and removed on any error.
 */
#ifndef BS_CANVAS_H
#define BS_CANVAS_H

#include <cairo.h>

#include "bearingsim/status.h"
#include "io/atomic_file.h"

typedef enum bs_format {
	BS_FORMAT_PNG = 0,
	BS_FORMAT_PDF,
	BS_FORMAT_SVG,
	BS_FORMAT_MEMORY     /* ARGB32 image in memory (tests, previews) */
} bs_format;

typedef struct bs_canvas {
	cairo_surface_t *surface;
	cairo_t *cr;
	int format;            /* bs_format */
	double width, height;  /* page size, pt */
	double dpi;            /* raster resolution (PNG, memory) */
	int width_px, height_px; /* raster size; 0 for PDF and SVG */
	int has_file;          /* 1 while af holds an open temporary file */
	bs_atomic_file af;
} bs_canvas;

/* Format from a path's extension (".png", ".pdf", ".svg", any case), or -1. */
int bs_format_from_path(const char *path);

/* Extension of a file format without the dot ("png"), or "" for memory. */
const char *bs_format_ext(int format);

/*
 * Open a canvas writing to path, its format taken from the extension, of
 * width x height pt; dpi (dots per inch, 30 .. 2400) matters for PNG only.
 * title (may be NULL) goes into the PDF/SVG metadata.
 * Returns BS_OK, BS_ERR_INVALID for an unknown extension or a bad size,
 * BS_ERR_IO naming the path when the file cannot be created (missing or
 * read-only directory), BS_ERR_NOMEM.  On error c is empty.
 */
int bs_canvas_open(bs_canvas *c, const char *path, double width, double height,
		   double dpi, const char *title, bs_error *err);

/*
 * An in-memory ARGB32 canvas of width x height pt at dpi, for tests and
 * previews: read c->surface before bs_canvas_close.  Errors as above.
 */
int bs_canvas_open_memory(bs_canvas *c, double width, double height, double dpi,
			  bs_error *err);

/*
 * Finish drawing: check Cairo's sticky error status once, write the PNG
 * (PDF and SVG are streamed while drawing), and commit the file.  Frees
 * everything c holds, also on error, and returns BS_OK or BS_ERR_IO /
 * BS_ERR_NOMEM with the path and Cairo's reason; no file is left behind
 * on error.
 */
int bs_canvas_close(bs_canvas *c, bs_error *err);

/* Drop the canvas and its temporary file without writing.  Safe to repeat. */
void bs_canvas_abort(bs_canvas *c);

#endif /* BS_CANVAS_H */
