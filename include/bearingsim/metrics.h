/*
 * metrics.h - time-domain statistics of a signal, as the paper (MATLAB)
 * computes them: rms = sqrt(mean(x^2)) without mean removal, crest factor
 * max|x| / rms, kurtosis = m4 / m2^2 of the mean-removed signal (3 for a
 * Gaussian, MATLAB's bias-uncorrected definition).
 */
#ifndef BS_METRICS_H
#define BS_METRICS_H

#include <stddef.h>

typedef struct bs_signal_stats {
	double min, max;   /* signal units */
	double ptp;        /* max - min */
	double mean;
	double rms;        /* sqrt(mean(x^2)) */
	double std;        /* population standard deviation */
	double peak;       /* max |x| */
	double crest;      /* peak / rms; 0 when rms == 0 */
	double kurtosis;   /* m4 / m2^2; 0 when the signal is constant */
} bs_signal_stats;

/* Statistics of x[0..n-1].  n == 0 gives all zeros. Two passes, no allocation. */
void bs_signal_stats_compute(const double *x, size_t n, bs_signal_stats *out);

#endif /* BS_METRICS_H */
