/* velocity.c - band RMS of velocity from acceleration (velocity.h). */
#include "bearingsim/velocity.h"

#include <math.h>

#include "bearingsim/scenario.h"
#include "bearingsim/window.h"
#include "fft_ws.h"

/* The Hann window's equivalent noise bandwidth, exactly (window.h). */
#define HANN_ENBW_BINS 1.5

int bs_velocity_rms_band(bs_fft_ws *ws, const double *a, double fs, double f_low,
			 double f_high, double *out, bs_error *err)
{
	size_t n = bs_fft_ws_length(ws);
	*out = 0;
	if (n < 2 || !(f_low >= 0 && f_high >= f_low) || !(fs > 0))
		return bs_error_set(err, BS_ERR_RANGE, "", "velocity band %g to %g Hz of %zu "
				    "samples at %g Hz", f_low, f_high, n, fs);
	double *x = bs_fft_ws_input(ws); /* the windowed spectrum works in place */
	double mean = 0;
	for (size_t k = 0; k < n; k++)
		mean += a[k];
	mean /= (double)n;
	for (size_t k = 0; k < n; k++)
		x[k] = a[k] - mean;
	bs_spectrum sp = { 0 };
	int rc = bs_amplitude_spectrum_windowed(ws, x, fs, BS_SCALING_SINGLE_SIDED,
						BS_WINDOW_HANN, &sp);
	if (rc) {
		bs_spectrum_done(&sp);
		return bs_error_set(err, rc, "", "cannot compute the velocity spectrum");
	}
	double ms = 0;
	for (size_t k = 1; k < sp.n; k++) {
		double f = (double)k * sp.df;
		if (f < f_low || f > f_high)
			continue;
		double v = sp.amp[k] / (2 * M_PI * f);
		ms += v * v;
	}
	bs_spectrum_done(&sp);
	*out = sqrt(ms / (2 * HANN_ENBW_BINS));
	return BS_OK;
}
