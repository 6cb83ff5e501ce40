/*
 * kurtogram.c - the fast kurtogram's 1/3-binary band tree, each band's
 * complex envelope from the FFT bins of that band (see kurtogram.h).
 */
#include "bearingsim/kurtogram.h"

#include <complex.h>
#include <fftw3.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "core/fft_planner.h"

/* Fewest complex-envelope samples a band keeps, so its kurtosis means something. */
#define MIN_BAND_SAMPLES 32
#define MAX_LEVELS 7

struct bs_kurtogram_acc {
	size_t n;
	double fs;
	int rows;
	int bands[BS_KURTOGRAM_MAX_ROWS];
	size_t m[BS_KURTOGRAM_MAX_ROWS];      /* bins (= envelope samples) per band */
	double *s2[BS_KURTOGRAM_MAX_ROWS];    /* sum |c|^2 per band */
	double *s4[BS_KURTOGRAM_MAX_ROWS];    /* sum |c|^4 per band */
	fftw_plan back[BS_KURTOGRAM_MAX_ROWS];
	fftw_plan r2c;
	double *real;
	fftw_complex *half, *band;
	size_t segments;
};

void bs_kurtogram_band(const bs_kurtogram *kg, int r, int b, double *lo, double *hi)
{
	double w = kg->fs / 2 / kg->bands[r];
	*lo = b * w;
	*hi = (b + 1) * w;
}

double bs_kurtogram_best(const bs_kurtogram *kg, double min_bw, int *row, int *band)
{
	double best = NAN;
	for (int r = 0; r < kg->rows; r++) {
		if (kg->fs / 2 / kg->bands[r] < min_bw)
			continue;
		for (int b = 1; b < kg->bands[r]; b++) /* b = 0 touches DC */
			if (isfinite(kg->k[r][b]) && !(kg->k[r][b] <= best)) {
				best = kg->k[r][b];
				*row = r;
				*band = b;
			}
	}
	return best;
}

void bs_kurtogram_done(bs_kurtogram *kg)
{
	if (!kg)
		return;
	for (int r = 0; r < kg->rows; r++)
		free(kg->k[r]);
	memset(kg, 0, sizeof *kg);
}

void bs_kurtogram_acc_free(bs_kurtogram_acc *acc)
{
	if (!acc)
		return;
	bs_fft_planner_lock();
	for (int r = 0; r < acc->rows; r++)
		if (acc->back[r])
			fftw_destroy_plan(acc->back[r]);
	if (acc->r2c)
		fftw_destroy_plan(acc->r2c);
	bs_fft_planner_unlock();
	for (int r = 0; r < acc->rows; r++) {
		free(acc->s2[r]);
		free(acc->s4[r]);
	}
	fftw_free(acc->real);
	fftw_free(acc->half);
	fftw_free(acc->band);
	free(acc);
}

/* Rows of the 1/3-binary tree: 1, 2, 3, 4, 6, 8, ... up to 2^levels bands. */
static int tree_rows(int levels, int *bands)
{
	int rows = 0;
	bands[rows++] = 1;
	for (int k = 1; k <= levels; k++) {
		bands[rows++] = 1 << k;
		if (k < levels)
			bands[rows++] = 3 << (k - 1);
	}
	return rows;
}

bs_kurtogram_acc *bs_kurtogram_acc_new(size_t n, double fs, int levels, bs_error *err)
{
	if (n < 4 * MIN_BAND_SAMPLES || n > (size_t)INT32_MAX || !(fs > 0)) {
		bs_error_set(err, BS_ERR_RANGE, "", "kurtogram segment of %zu samples at %g Hz: need "
			     "at least %d samples", n, fs, 4 * MIN_BAND_SAMPLES);
		return NULL;
	}
	int fit = 0; /* most levels that leave every band MIN_BAND_SAMPLES bins */
	while (fit < MAX_LEVELS && (n / 2) >> (fit + 1) >= MIN_BAND_SAMPLES)
		fit++;
	if (levels <= 0 || levels > fit)
		levels = fit;
	bs_kurtogram_acc *acc = calloc(1, sizeof *acc);
	if (!acc)
		goto nomem;
	acc->n = n;
	acc->fs = fs;
	acc->rows = tree_rows(levels, acc->bands);
	acc->real = fftw_alloc_real(n);
	acc->half = fftw_alloc_complex(n / 2 + 1);
	acc->band = fftw_alloc_complex(n / 2);
	if (!acc->real || !acc->half || !acc->band)
		goto nomem;
	for (int r = 0; r < acc->rows; r++) {
		acc->m[r] = (n / 2) / (size_t)acc->bands[r];
		acc->s2[r] = calloc((size_t)acc->bands[r], sizeof(double));
		acc->s4[r] = calloc((size_t)acc->bands[r], sizeof(double));
		if (!acc->s2[r] || !acc->s4[r])
			goto nomem;
	}
	int planned = 1;
	bs_fft_planner_lock();
	acc->r2c = bs_fft_plan_r2c((int)n, acc->real, acc->half);
	planned = acc->r2c != NULL;
	for (int r = 0; r < acc->rows && planned; r++) {
		acc->back[r] = bs_fft_plan_backward((int)acc->m[r], acc->band, acc->band);
		planned = acc->back[r] != NULL;
	}
	bs_fft_planner_unlock();
	if (!planned) {
		bs_kurtogram_acc_free(acc);
		bs_error_set(err, BS_ERR_FFT, "", "FFTW could not plan the kurtogram of %zu samples", n);
		return NULL;
	}
	return acc;
nomem:
	bs_kurtogram_acc_free(acc);
	bs_error_set(err, BS_ERR_NOMEM, "", "cannot allocate a kurtogram of %zu samples", n);
	return NULL;
}

void bs_kurtogram_acc_add(bs_kurtogram_acc *acc, const double *x)
{
	size_t n = acc->n;
	double mean = 0;
	for (size_t i = 0; i < n; i++)
		mean += x[i];
	mean /= (double)n;
	/* 1/n keeps |c|^4 well inside double range for any signal units. */
	double scale = 1.0 / (double)n;
	for (size_t i = 0; i < n; i++)
		acc->real[i] = (x[i] - mean) * scale;
	fftw_execute(acc->r2c);
	for (int r = 0; r < acc->rows; r++) {
		size_t m = acc->m[r];
		for (int b = 0; b < acc->bands[r]; b++) {
			/* The band's bins moved to baseband: |c| does not see the shift. */
			size_t start = (size_t)((double)b * (double)(n / 2) / acc->bands[r]);
			memcpy(acc->band, acc->half + start, m * sizeof *acc->band);
			fftw_execute_dft(acc->back[r], acc->band, acc->band);
			double s2 = 0, s4 = 0;
			for (size_t i = 0; i < m; i++) {
				double p = creal(acc->band[i]) * creal(acc->band[i]) +
					   cimag(acc->band[i]) * cimag(acc->band[i]);
				s2 += p;
				s4 += p * p;
			}
			acc->s2[r][b] += s2;
			acc->s4[r][b] += s4;
		}
	}
	acc->segments++;
}

int bs_kurtogram_acc_result(const bs_kurtogram_acc *acc, bs_kurtogram *out, bs_error *err)
{
	memset(out, 0, sizeof *out);
	if (acc->segments == 0)
		return bs_error_set(err, BS_ERR_INVALID, "", "the kurtogram has no segment");
	out->fs = acc->fs;
	out->segments = acc->segments;
	for (int r = 0; r < acc->rows; r++) {
		out->k[r] = malloc((size_t)acc->bands[r] * sizeof(double));
		if (!out->k[r]) {
			bs_kurtogram_done(out);
			return bs_error_set(err, BS_ERR_NOMEM, "", "cannot allocate the kurtogram");
		}
		out->rows = r + 1;
		out->bands[r] = acc->bands[r];
		out->level[r] = log2(acc->bands[r]);
		double count = (double)acc->m[r] * (double)acc->segments;
		for (int b = 0; b < acc->bands[r]; b++) {
			double m2 = acc->s2[r][b] / count, m4 = acc->s4[r][b] / count;
			out->k[r][b] = m2 > 0 ? m4 / (m2 * m2) - 2 : NAN;
		}
	}
	return BS_OK;
}
