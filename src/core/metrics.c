/* metrics.c - time-domain statistics (see metrics.h for the definitions). */
#include "bearingsim/metrics.h"

#include <math.h>
#include <string.h>

void bs_signal_stats_compute(const double *x, size_t n, bs_signal_stats *out)
{
	memset(out, 0, sizeof *out);
	if (n == 0)
		return;
	double lo = x[0], hi = x[0], sum = 0, sum2 = 0;
	for (size_t i = 0; i < n; i++) {
		double v = x[i];
		lo = v < lo ? v : lo;
		hi = v > hi ? v : hi;
		sum += v;
		sum2 += v * v;
	}
	double mean = sum / (double)n;
	/* Second pass for the central moments: one pass loses digits when the
	 * mean dwarfs the spread, as it does for y (about -17 um +- 1 um). */
	double m2 = 0, m4 = 0;
	for (size_t i = 0; i < n; i++) {
		double d = x[i] - mean, d2 = d * d;
		m2 += d2;
		m4 += d2 * d2;
	}
	m2 /= (double)n;
	m4 /= (double)n;
	out->min = lo;
	out->max = hi;
	out->ptp = hi - lo;
	out->mean = mean;
	out->rms = sqrt(sum2 / (double)n);
	out->std = sqrt(m2);
	out->peak = fmax(fabs(lo), fabs(hi));
	out->crest = out->rms > 0 ? out->peak / out->rms : 0;
	out->kurtosis = m2 > 0 ? m4 / (m2 * m2) : 0;
}
