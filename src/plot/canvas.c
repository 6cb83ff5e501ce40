/* canvas.c - Cairo surfaces for figure files (see canvas.h). */
#include "plot/canvas.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

int bs_format_from_path(const char *path)
{
	const char *dot = strrchr(path, '.');
	const char *slash = strrchr(path, '/');
	if (!dot || (slash && dot < slash))
		return -1;
	if (!strcasecmp(dot, ".png"))
		return BS_FORMAT_PNG;
	if (!strcasecmp(dot, ".pdf"))
		return BS_FORMAT_PDF;
	if (!strcasecmp(dot, ".svg"))
		return BS_FORMAT_SVG;
	return -1;
}

const char *bs_format_ext(int format)
{
	switch (format) {
	case BS_FORMAT_PNG: return "png";
	case BS_FORMAT_PDF: return "pdf";
	case BS_FORMAT_SVG: return "svg";
	default: return "";
	}
}

static cairo_status_t write_stream(void *closure, const unsigned char *data,
				   unsigned int length)
{
	FILE *fp = closure;
	if (length && fwrite(data, 1, length, fp) != length)
		return CAIRO_STATUS_WRITE_ERROR;
	return CAIRO_STATUS_SUCCESS;
}

static int check_size(double width, double height, double dpi, bs_error *err)
{
	/* 1 mm .. 2 m, and a raster below 2^15 pixels a side (Cairo's limit). */
	if (!(width >= 2.8 && width <= 5670 && height >= 2.8 && height <= 5670))
		return bs_error_set(err, BS_ERR_INVALID, "size",
				    "figure size %.4g x %.4g pt is outside 1 mm to 2000 mm",
				    width, height);
	if (!(dpi >= 30 && dpi <= 2400))
		return bs_error_set(err, BS_ERR_INVALID, "dpi",
				    "dpi = %g is outside 30 to 2400", dpi);
	if (width / 72 * dpi >= 32767 || height / 72 * dpi >= 32767)
		return bs_error_set(err, BS_ERR_INVALID, "dpi",
				    "%.4g x %.4g pt at %g dpi is too many pixels (32767 a side at most)",
				    width, height, dpi);
	return BS_OK;
}

/* Same text layout in every format: no hinting of outlines or metrics. */
static void setup_context(bs_canvas *c)
{
	cairo_font_options_t *fo = cairo_font_options_create();
	cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
	cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
	cairo_font_options_set_antialias(fo, CAIRO_ANTIALIAS_GRAY);
	cairo_set_font_options(c->cr, fo);
	cairo_font_options_destroy(fo);
	if (c->width_px > 0)
		cairo_scale(c->cr, c->width_px / c->width, c->height_px / c->height);
}

static int make_raster(bs_canvas *c, double width, double height, double dpi, bs_error *err)
{
	c->width_px = (int)lround(width / 72 * dpi);
	c->height_px = (int)lround(height / 72 * dpi);
	if (c->width_px < 1)
		c->width_px = 1;
	if (c->height_px < 1)
		c->height_px = 1;
	c->surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, c->width_px, c->height_px);
	if (cairo_surface_status(c->surface) != CAIRO_STATUS_SUCCESS)
		return bs_error_set(err, BS_ERR_NOMEM, "", "cannot make a %d x %d image: %s",
				    c->width_px, c->height_px,
				    cairo_status_to_string(cairo_surface_status(c->surface)));
	return BS_OK;
}

static int make_context(bs_canvas *c, const char *what, bs_error *err)
{
	c->cr = cairo_create(c->surface);
	if (cairo_status(c->cr) != CAIRO_STATUS_SUCCESS)
		return bs_error_set(err, BS_ERR_NOMEM, "", "%s: %s", what,
				    cairo_status_to_string(cairo_status(c->cr)));
	setup_context(c);
	return BS_OK;
}

int bs_canvas_open(bs_canvas *c, const char *path, double width, double height,
		   double dpi, const char *title, bs_error *err)
{
	memset(c, 0, sizeof *c);
	int format = bs_format_from_path(path);
	if (format < 0)
		return bs_error_set(err, BS_ERR_INVALID, "", "%s: unknown figure type "
				    "(the name must end in .png, .pdf or .svg)", path);
	int rc = check_size(width, height, dpi, err);
	if (rc)
		return rc;
	c->format = format;
	c->width = width;
	c->height = height;
	c->dpi = dpi;
	if ((rc = bs_atomic_open(&c->af, path, err)) != BS_OK)
		return rc;
	c->has_file = 1;

	switch (format) {
	case BS_FORMAT_PNG:
		rc = make_raster(c, width, height, dpi, err);
		break;
	case BS_FORMAT_PDF:
		c->surface = cairo_pdf_surface_create_for_stream(write_stream, c->af.fp,
								 width, height);
		if (cairo_surface_status(c->surface) == CAIRO_STATUS_SUCCESS) {
			cairo_pdf_surface_set_metadata(c->surface, CAIRO_PDF_METADATA_CREATOR,
						       "bearingsim");
			if (title)
				cairo_pdf_surface_set_metadata(c->surface,
							       CAIRO_PDF_METADATA_TITLE, title);
		}
		break;
	case BS_FORMAT_SVG:
		c->surface = cairo_svg_surface_create_for_stream(write_stream, c->af.fp,
								 width, height);
		if (cairo_surface_status(c->surface) == CAIRO_STATUS_SUCCESS)
			cairo_svg_surface_set_document_unit(c->surface, CAIRO_SVG_UNIT_PT);
		break;
	}
	if (rc == BS_OK && cairo_surface_status(c->surface) != CAIRO_STATUS_SUCCESS)
		rc = bs_error_set(err, BS_ERR_IO, "", "%s: %s", path,
				  cairo_status_to_string(cairo_surface_status(c->surface)));
	if (rc == BS_OK)
		rc = make_context(c, path, err);
	if (rc != BS_OK)
		bs_canvas_abort(c);
	return rc;
}

int bs_canvas_open_memory(bs_canvas *c, double width, double height, double dpi,
			  bs_error *err)
{
	memset(c, 0, sizeof *c);
	int rc = check_size(width, height, dpi, err);
	if (rc)
		return rc;
	c->format = BS_FORMAT_MEMORY;
	c->width = width;
	c->height = height;
	c->dpi = dpi;
	rc = make_raster(c, width, height, dpi, err);
	if (rc == BS_OK)
		rc = make_context(c, "memory canvas", err);
	if (rc != BS_OK)
		bs_canvas_abort(c);
	return rc;
}

int bs_canvas_close(bs_canvas *c, bs_error *err)
{
	char path[1024];
	snprintf(path, sizeof path, "%s", c->has_file ? c->af.path : "figure");
	/* Cairo errors are sticky: one check covers every drawing call. */
	cairo_status_t st = c->cr ? cairo_status(c->cr) : CAIRO_STATUS_NULL_POINTER;
	if (st == CAIRO_STATUS_SUCCESS) {
		cairo_destroy(c->cr);
		c->cr = NULL;
		if (c->format == BS_FORMAT_PNG)
			st = cairo_surface_write_to_png_stream(c->surface, write_stream, c->af.fp);
		else
			cairo_surface_finish(c->surface);
		if (st == CAIRO_STATUS_SUCCESS)
			st = cairo_surface_status(c->surface);
	}
	if (st != CAIRO_STATUS_SUCCESS) {
		bs_canvas_abort(c);
		return bs_error_set(err, st == CAIRO_STATUS_NO_MEMORY ? BS_ERR_NOMEM : BS_ERR_IO,
				    "", "%s: cannot draw the figure: %s", path,
				    cairo_status_to_string(st));
	}
	cairo_surface_destroy(c->surface);
	c->surface = NULL;
	int rc = BS_OK;
	if (c->has_file) {
		c->has_file = 0;
		rc = bs_atomic_commit(&c->af, err);
	}
	memset(c, 0, sizeof *c);
	return rc;
}

void bs_canvas_abort(bs_canvas *c)
{
	if (c->cr)
		cairo_destroy(c->cr);
	if (c->surface) {
		/* Finishing a stream surface would write to the file; it is
		 * removed next anyway, so the stream just gets closed. */
		cairo_surface_destroy(c->surface);
	}
	if (c->has_file)
		bs_atomic_abort(&c->af);
	memset(c, 0, sizeof *c);
}
