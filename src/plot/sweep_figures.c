/* sweep_figures.c - figures of a parameter study (see sweep_figures.h). */
#include "plot/sweep_figures.h"

int bs_sweep_figures_write(const char *dir, const bs_sweep_grid *g, const bs_scenario *base,
			   int members, const bs_sweep_row *rows, size_t n,
			   const bs_figure_opts *o, char *written, size_t written_size,
			   bs_error *err)
{
	(void)dir; (void)g; (void)base; (void)members; (void)rows; (void)n; (void)o;
	(void)written; (void)written_size; (void)err;
	return BS_OK;
}
