/* trace.c - storage of the analysis window. */
#include "bearingsim/trace.h"

#include <stdint.h>
#include <string.h>

#include "bearingsim/scenario.h"
#include "bearingsim/status.h"
#include "bigbuf.h"

/* count zeroed channels of n samples in one block: one mapping, so few
 * page faults when the samples are first written (bigbuf.h). */
static double *channels(size_t n, size_t count)
{
	if (n > SIZE_MAX / sizeof(double) / count)
		return NULL;
	return bs_bigbuf_alloc((n ? n : 1) * count * sizeof(double));
}

int bs_trace_init(bs_trace *tr, size_t n, double t0, double fs)
{
	memset(tr, 0, sizeof *tr);
	double *block = channels(n, 6);
	if (!block)
		return BS_ERR_NOMEM;
	tr->n = n;
	tr->t0 = t0;
	tr->fs = fs;
	tr->x = block;
	tr->y = block + n;
	tr->vx = block + 2 * n;
	tr->vy = block + 3 * n;
	tr->ax = block + 4 * n;
	tr->ay = block + 5 * n;
	return BS_OK;
}

int bs_trace_add_path(bs_trace *tr)
{
	size_t n = tr->n;
	double *block = channels(n, 4);
	if (!block)
		return BS_ERR_NOMEM;
	tr->housing_y = block;
	tr->housing_a = block + n;
	tr->sensor_y = block + 2 * n;
	tr->sensor_a = block + 3 * n;
	return BS_OK;
}

void bs_trace_output(const bs_trace *tr, int output, const double **y, const double **a)
{
	*y = tr->y;
	*a = tr->ay;
	if (output == BS_OUTPUT_HOUSING && tr->housing_y) {
		*y = tr->housing_y;
		*a = tr->housing_a;
	} else if (output == BS_OUTPUT_SENSOR && tr->sensor_y) {
		*y = tr->sensor_y;
		*a = tr->sensor_a;
	}
}

void bs_trace_done(bs_trace *tr)
{
	if (!tr)
		return;
	bs_bigbuf_free(tr->housing_y); /* the path block starts there */
	bs_bigbuf_free(tr->x); /* the block starts at x */
	memset(tr, 0, sizeof *tr);
}
