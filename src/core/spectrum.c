/*
 * spectrum.c - amplitude and envelope spectra on FFTW3 plans made once per
 * signal length (see spectrum.h for scaling conventions).  The envelope
 * follows MATLAB's envspectrum(x, fs, 'Method', 'demod') as doc/model.md states.
 */
#include "bearingsim/spectrum.h"

#include <complex.h>
#include <fftw3.h>
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#ifdef __SSE2__
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

#include "bearingsim/scenario.h"
#include "core/bigbuf.h"
#include "core/fft_planner.h"
#include "core/fft_ws.h"

/* FFTW's planner is not thread-safe; executing plans is. */
static pthread_mutex_t planner_lock = PTHREAD_MUTEX_INITIALIZER;

void bs_fft_planner_lock(void) { pthread_mutex_lock(&planner_lock); }
void bs_fft_planner_unlock(void) { pthread_mutex_unlock(&planner_lock); }

/* A plan made without wisdom since the last import; under planner_lock. */
static int wisdom_grew;

/* Wisdom recorded by estimate planning gives the same plan either way. */
fftw_plan bs_fft_plan_r2c(int n, double *in, fftw_complex *out)
{
	fftw_plan p = fftw_plan_dft_r2c_1d(n, in, out, FFTW_ESTIMATE | FFTW_WISDOM_ONLY);
	if (!p && (p = fftw_plan_dft_r2c_1d(n, in, out, FFTW_ESTIMATE)))
		wisdom_grew = 1;
	return p;
}

fftw_plan bs_fft_plan_backward(int n, fftw_complex *in, fftw_complex *out)
{
	fftw_plan p = fftw_plan_dft_1d(n, in, out, FFTW_BACKWARD, FFTW_ESTIMATE | FFTW_WISDOM_ONLY);
	if (!p && (p = fftw_plan_dft_1d(n, in, out, FFTW_BACKWARD, FFTW_ESTIMATE)))
		wisdom_grew = 1;
	return p;
}

int bs_fft_wisdom_grew(void)
{
	pthread_mutex_lock(&planner_lock);
	int grew = wisdom_grew;
	pthread_mutex_unlock(&planner_lock);
	return grew;
}

int bs_fft_wisdom_import(const char *text)
{
	if (!text)
		return 0;
	pthread_mutex_lock(&planner_lock);
	int ok = fftw_import_wisdom_from_string(text);
	if (ok)
		wisdom_grew = 0;
	pthread_mutex_unlock(&planner_lock);
	return ok != 0;
}

char *bs_fft_wisdom_export(void)
{
	pthread_mutex_lock(&planner_lock);
	char *text = fftw_export_wisdom_to_string();
	pthread_mutex_unlock(&planner_lock);
	return text;
}

/* The arrays share one block (bigbuf.h): one huge page holds them all
 * for the paper case's 35,000 samples. */
struct bs_fft_ws {
	size_t n;
	void *block;           /* every array below */
	double *real;          /* n */
	fftw_complex *half;    /* n/2 + 1 */
	fftw_complex *full;    /* n, for the analytic signal */
	double *env;           /* n, envelope scratch */
	double *win;           /* n, window of kind win_kind (-1: not made yet) */
	double *scratch;       /* n, the caller's (bs_fft_ws_scratch) */
	int win_kind;
	double win_sum;        /* sum of win: n times its coherent gain */
	fftw_plan r2c;         /* real -> half */
	fftw_plan c2c_back;    /* full -> full, inverse; made on first use */
};

/* |re + i im| without hypot's overflow care, which costs more than the FFT. */
static inline double magnitude(double re, double im)
{
	return sqrt(re * re + im * im);
}

int bs_spectrum_init(bs_spectrum *sp, size_t bins, double df)
{
	/* Large at fine steps (175,001 bins at dt 1e-6): a big buffer. */
	sp->amp = bins <= SIZE_MAX / sizeof *sp->amp
			  ? bs_bigbuf_alloc((bins ? bins : 1) * sizeof *sp->amp)
			  : NULL;
	sp->n = sp->amp ? bins : 0;
	sp->df = df;
	sp->window = BS_WINDOW_RECT;
	return sp->amp ? BS_OK : BS_ERR_NOMEM;
}

void bs_spectrum_done(bs_spectrum *sp)
{
	if (!sp)
		return;
	bs_bigbuf_free(sp->amp);
	memset(sp, 0, sizeof *sp);
}

double bs_spectrum_line(const bs_spectrum *sp, double f, double *bin_freq)
{
	double k = round(f / sp->df);
	if (!(k >= 0 && k < (double)sp->n))
		return NAN;
	if (bin_freq)
		*bin_freq = k * sp->df;
	return sp->amp[(size_t)k];
}

/*
 * Periodic Hann response to a sine d bins off the bin centre, relative to on
 * the bin: sinc(d) / (1 - d^2) (the kernel's three-term sum for large n).
 */
static double hann_response(double d)
{
	if (fabs(d) < 1e-9)
		return 1.0;
	if (fabs(fabs(d) - 1.0) < 1e-9)
		return 0.5;
	return sin(M_PI * d) / (M_PI * d * (1.0 - d * d));
}

/* Interpolate the Hann peak at bin k (0 < k < n-1, a local maximum). */
static void hann_interpolate(const bs_spectrum *sp, size_t k, bs_spectral_line *out)
{
	double peak = sp->amp[k], left = sp->amp[k - 1], right = sp->amp[k + 1];
	double side = right >= left ? 1.0 : -1.0;
	double a = peak > 0 ? (side > 0 ? right : left) / peak : 0.0;
	/* A neighbour under half the peak (interference) would put d on the
	 * other side; the sine is then within half a bin of k either way. */
	double d = side * fmax((2 * a - 1) / (a + 1), 0.0);
	out->frequency = ((double)k + d) * sp->df;
	out->amplitude = peak / hann_response(d);
	out->found = 1;
}

static int is_local_max(const bs_spectrum *sp, size_t k)
{
	return sp->amp[k] >= sp->amp[k - 1] && sp->amp[k] >= sp->amp[k + 1];
}

/* Bins [*lo, *hi] covering f_lo .. f_hi with both neighbours and k >= min_bin;
 * 0 when there are none. */
static int bin_range(const bs_spectrum *sp, double f_lo, double f_hi, size_t min_bin,
		     size_t *lo, size_t *hi)
{
	if (sp->n < 3 || !(sp->df > 0) || !(f_lo <= f_hi))
		return 0;
	double a = fmax(ceil(f_lo / sp->df), (double)min_bin);
	double b = fmin(floor(f_hi / sp->df), (double)(sp->n - 2));
	if (!(a <= b))
		return 0;
	*lo = (size_t)a;
	*hi = (size_t)b;
	return 1;
}

/*
 * The largest local maximum among the bins covering f_lo .. f_hi (k >=
 * min_bin), 0 when there is none; *top (if non-NULL) gets the largest bin
 * there, local maximum or not (0 when the range holds no bin).
 */
static size_t largest_peak(const bs_spectrum *sp, double f_lo, double f_hi, size_t min_bin,
			   size_t *top)
{
	size_t lo, hi, best = 0, big = 0;
	if (bin_range(sp, f_lo, f_hi, min_bin, &lo, &hi))
		for (size_t k = lo; k <= hi; k++) {
			if (!big || sp->amp[k] > sp->amp[big])
				big = k;
			if (is_local_max(sp, k) && (!best || sp->amp[k] > sp->amp[best]))
				best = k;
		}
	if (top)
		*top = big;
	return best;
}

int bs_spectrum_peak_near(const bs_spectrum *sp, double f, double halfwidth,
			  bs_spectral_line *out)
{
	if (sp->window != BS_WINDOW_HANN)
		return BS_ERR_INVALID;
	size_t best = largest_peak(sp, f - halfwidth, f + halfwidth, 1, NULL);
	if (best) {
		hann_interpolate(sp, best, out);
		return BS_OK;
	}
	out->found = 0;
	out->frequency = NAN;
	double k = round(f / sp->df);
	out->amplitude = k >= 0 && k < (double)sp->n
			 ? sp->amp[(size_t)k] / hann_response(f / sp->df - k) : NAN;
	return BS_OK;
}

int bs_spectrum_peak_largest(const bs_spectrum *sp, double f_lo, double f_hi,
			     bs_spectral_line *out)
{
	if (sp->window != BS_WINDOW_HANN)
		return BS_ERR_INVALID;
	size_t top, best = largest_peak(sp, f_lo, f_hi, 2, &top);
	if (best) {
		hann_interpolate(sp, best, out);
		return BS_OK;
	}
	out->found = 0;
	out->frequency = NAN;
	out->amplitude = top ? sp->amp[top] : NAN;
	return BS_OK;
}

void bs_fft_ws_free(bs_fft_ws *ws)
{
	if (!ws)
		return;
	pthread_mutex_lock(&planner_lock);
	if (ws->r2c)
		fftw_destroy_plan(ws->r2c);
	if (ws->c2c_back)
		fftw_destroy_plan(ws->c2c_back);
	pthread_mutex_unlock(&planner_lock);
	bs_bigbuf_free(ws->block);
	free(ws);
}

bs_fft_ws *bs_fft_ws_new(size_t n, bs_error *err)
{
	if (n < 16 || n > (size_t)INT32_MAX) {
		bs_error_set(err, BS_ERR_RANGE, "", "FFT length %zu outside 16 .. 2^31", n);
		return NULL;
	}
	bs_fft_ws *ws = calloc(1, sizeof *ws);
	if (!ws)
		goto nomem;
	ws->n = n;
	ws->win_kind = -1;
	/* Offsets in doubles, each array starting on a 64-byte boundary. */
	size_t lane = (n + 7) / 8 * 8, half = (2 * (n / 2 + 1) + 7) / 8 * 8;
	if (!(ws->block = bs_bigbuf_alloc((4 * lane + half + 2 * lane) * sizeof(double))))
		goto nomem;
	double *at = ws->block;
	ws->real = at;
	ws->half = (fftw_complex *)(at += lane);
	ws->full = (fftw_complex *)(at += half);
	ws->env = at += 2 * lane;
	ws->win = at += lane;
	ws->scratch = at + lane;
	/* ESTIMATE: deterministic and instant; MEASURE would time the machine. */
	pthread_mutex_lock(&planner_lock);
	ws->r2c = bs_fft_plan_r2c((int)n, ws->real, ws->half);
	pthread_mutex_unlock(&planner_lock);
	if (!ws->r2c) {
		bs_fft_ws_free(ws);
		bs_error_set(err, BS_ERR_FFT, "", "FFTW could not plan a transform of length %zu", n);
		return NULL;
	}
	return ws;
nomem:
	bs_fft_ws_free(ws);
	bs_error_set(err, BS_ERR_NOMEM, "", "cannot allocate FFT buffers of length %zu", n);
	return NULL;
}

size_t bs_fft_ws_length(const bs_fft_ws *ws) { return ws->n; }

double *bs_fft_ws_input(bs_fft_ws *ws) { return ws->real; }

double *bs_fft_ws_scratch(bs_fft_ws *ws) { return ws->scratch; }

/* Spectrum of ws->real (already filled, multiplied by a window summing to
 * n * gain) into out. */
static int spectrum_of_real(bs_fft_ws *ws, double fs, int scaling, double gain,
			    bs_spectrum *out)
{
	size_t n = ws->n, bins = n / 2 + 1;
	if (out->n != bins) {
		bs_spectrum_done(out);
		if (bs_spectrum_init(out, bins, fs / (double)n))
			return BS_ERR_NOMEM;
	}
	out->df = fs / (double)n;
	out->window = BS_WINDOW_RECT;
	fftw_execute(ws->r2c);
	double inv_n = 1.0 / ((double)n * gain);
	for (size_t k = 0; k < bins; k++) {
		double a = magnitude(creal(ws->half[k]), cimag(ws->half[k])) * inv_n;
		/* Bins with a mirror image (all but DC and, for even n, Nyquist)
		 * carry half the power of their component. */
		int mirrored = k > 0 && 2 * k != n;
		out->amp[k] = scaling == BS_SCALING_PAPER || !mirrored ? a : 2 * a;
	}
	return BS_OK;
}

int bs_amplitude_spectrum(bs_fft_ws *ws, const double *x, double fs, int scaling,
			  bs_spectrum *out)
{
	if (x != ws->real) /* bs_fft_ws_input: already in place */
		memcpy(ws->real, x, ws->n * sizeof *x);
	return spectrum_of_real(ws, fs, scaling, 1.0, out);
}

int bs_amplitude_spectrum_windowed(bs_fft_ws *ws, const double *x, double fs, int scaling,
				   int window, bs_spectrum *out)
{
	size_t n = ws->n;
	if (window < 0 || window >= BS_WINDOW_COUNT)
		return BS_ERR_RANGE;
	if (ws->win_kind != window) {
		bs_window_fill(window, n, ws->win);
		ws->win_kind = window;
		ws->win_sum = bs_window_coherent_gain(ws->win, n) * (double)n;
	}
	for (size_t k = 0; k < n; k++)
		ws->real[k] = x[k] * ws->win[k];
	int rc = spectrum_of_real(ws, fs, scaling, ws->win_sum / (double)n, out);
	if (!rc)
		out->window = window;
	return rc;
}

void bs_fir_lowpass(int order, double wn, double *h)
{
	double sum = 0;
	for (int k = 0; k <= order; k++) {
		double m = k - order / 2.0;
		double ideal = m == 0 ? wn : sin(M_PI * wn * m) / (M_PI * m);
		double hamming = order > 0 ? 0.54 - 0.46 * cos(2 * M_PI * k / order) : 1;
		h[k] = ideal * hamming;
		sum += h[k];
	}
	for (int k = 0; k <= order; k++)
		h[k] /= sum;
}

static double mean_of(const double *x, size_t n)
{
	double s = 0;
	for (size_t i = 0; i < n; i++)
		s += x[i];
	return s / (double)n;
}

/* Samples between exact re-computations of the mixing phasor. */
#define PHASOR_RESYNC 256

/*
 * Output k of the 'same' convolution of the complex signal z (interleaved
 * re, im) with the order+1 taps h, near the ends where the taps overhang.
 */
static void fir_edge(const double *z, long n, const double *h, int order, long k,
		     double *re, double *im)
{
	long half = order / 2;
	double ar = 0, ai = 0;
	for (long j = 0; j <= order; j++) {
		long i = k + half - j;
		if (i >= 0 && i < n) {
			ar += h[j] * z[2 * i];
			ai += h[j] * z[2 * i + 1];
		}
	}
	*re = ar;
	*im = ai;
}

/*
 * Output k of the convolution inside the signal, the symmetric taps folded
 * (h[j] = h[order - j]): re and im as one SSE2 pair, in two accumulators
 * that halve the chain of dependent additions.
 */
static inline void fir_interior(const double *z, long k, long half, const double *h, double *re,
				double *im)
{
#ifdef __SSE2__
	const double *up = z + 2 * (k + half), *down = z + 2 * (k - half);
	__m128d acc = _mm_mul_pd(_mm_set1_pd(h[half]), _mm_loadu_pd(z + 2 * k));
	__m128d acc2 = _mm_setzero_pd();
	long j = 0;
	for (; j + 1 < half; j += 2) {
		__m128d p0 = _mm_add_pd(_mm_loadu_pd(up - 2 * j), _mm_loadu_pd(down + 2 * j));
		__m128d p1 = _mm_add_pd(_mm_loadu_pd(up - 2 * j - 2), _mm_loadu_pd(down + 2 * j + 2));
		acc = _mm_add_pd(acc, _mm_mul_pd(_mm_set1_pd(h[j]), p0));
		acc2 = _mm_add_pd(acc2, _mm_mul_pd(_mm_set1_pd(h[j + 1]), p1));
	}
	if (j < half)
		acc = _mm_add_pd(acc, _mm_mul_pd(_mm_set1_pd(h[j]), _mm_add_pd(_mm_loadu_pd(up - 2 * j),
									  _mm_loadu_pd(down + 2 * j))));
	acc = _mm_add_pd(acc, acc2);
	*re = _mm_cvtsd_f64(acc);
	*im = _mm_cvtsd_f64(_mm_unpackhi_pd(acc, acc));
#else
	double r = h[half] * z[2 * k], i = h[half] * z[2 * k + 1], r2 = 0, i2 = 0;
	long j = 0;
	for (; j + 1 < half; j += 2) {
		r += h[j] * (z[2 * (k + half - j)] + z[2 * (k - half + j)]);
		i += h[j] * (z[2 * (k + half - j) + 1] + z[2 * (k - half + j) + 1]);
		r2 += h[j + 1] * (z[2 * (k + half - j - 1)] + z[2 * (k - half + j + 1)]);
		i2 += h[j + 1] * (z[2 * (k + half - j - 1) + 1] + z[2 * (k - half + j + 1) + 1]);
	}
	if (j < half) {
		r += h[j] * (z[2 * (k + half - j)] + z[2 * (k - half + j)]);
		i += h[j] * (z[2 * (k + half - j) + 1] + z[2 * (k - half + j) + 1]);
	}
	*re = r + r2;
	*im = i + i2;
#endif
}

/* The envelope 2|z * h| at outputs from .. to-1 by fir_edge. */
static void fir_edges(const double *z, long n, const double *h, int order, long from, long to,
		      double *env)
{
	for (long k = from; k < to; k++) {
		double re, im;
		fir_edge(z, n, h, order, k, &re, &im);
		env[k] = 2 * magnitude(re, im);
	}
}

#if defined(__x86_64__) && defined(__GNUC__)
#define BS_HAVE_FIR_AVX2 1
/*
 * fir_interior for outputs k and k+1 at once, from k0 while k+1 < k1, and
 * their envelope: the lower half of each 256-bit vector is output k's SSE2
 * pair and the upper half output k+1's (their samples are adjacent), so
 * every operation is fir_interior's, in its order.  Returns the first
 * output not done.
 */
__attribute__((target("avx2"))) static long fir_interior_avx2(const double *z, long k0, long k1,
							     long half, const double *h,
							     double *env)
{
	long k = k0;
	for (; k + 1 < k1; k += 2) {
		const double *up = z + 2 * (k + half), *down = z + 2 * (k - half);
		__m256d acc = _mm256_mul_pd(_mm256_broadcast_sd(&h[half]),
					    _mm256_loadu_pd(z + 2 * k));
		__m256d acc2 = _mm256_setzero_pd();
		long j = 0;
		for (; j + 1 < half; j += 2) {
			__m256d p0 = _mm256_add_pd(_mm256_loadu_pd(up - 2 * j),
						   _mm256_loadu_pd(down + 2 * j));
			__m256d p1 = _mm256_add_pd(_mm256_loadu_pd(up - 2 * j - 2),
						   _mm256_loadu_pd(down + 2 * j + 2));
			acc = _mm256_add_pd(acc, _mm256_mul_pd(_mm256_broadcast_sd(&h[j]), p0));
			acc2 = _mm256_add_pd(acc2, _mm256_mul_pd(_mm256_broadcast_sd(&h[j + 1]), p1));
		}
		if (j < half)
			acc = _mm256_add_pd(acc, _mm256_mul_pd(_mm256_broadcast_sd(&h[j]),
							       _mm256_add_pd(_mm256_loadu_pd(up - 2 * j),
									     _mm256_loadu_pd(down + 2 * j))));
		acc = _mm256_add_pd(acc, acc2);
		_Alignas(32) double out[4];
		_mm256_store_pd(out, acc);
		env[k] = 2 * magnitude(out[0], out[1]);
		env[k + 1] = 2 * magnitude(out[2], out[3]);
	}
	return k;
}
#endif

/*
 * Complex demodulation: mix the band down to DC, low-pass it with a
 * linear-phase FIR applied as a centred ('same') convolution, and take
 * 2|z|.  Inside the signal the symmetric taps are folded, h[j] = h[order-j],
 * halving the multiplications; re and im are filtered as one SSE2 pair
 * (fir_interior), two outputs at once with AVX2 (the same bits;
 * tests/test_spectrum.c holds both to the definition).
 */
static void envelope_demod(bs_fft_ws *ws, const double *x, double fs, double lo,
			   double hi, int order, double *env)
{
	long n = (long)ws->n;
	double mean = mean_of(x, ws->n), cycles = (lo + hi) / 2 / fs;
	double *z = (double *)ws->full; /* interleaved re, im */
	double step_c = cos(-2 * M_PI * cycles), step_s = sin(-2 * M_PI * cycles);
	double pc = 1, ps = 0;
	for (long k = 0; k < n; k++) {
		if (k % PHASOR_RESYNC == 0) { /* fmod keeps the phase exact for long signals */
			double ph = -2 * M_PI * fmod(cycles * (double)k, 1.0);
			pc = cos(ph);
			ps = sin(ph);
		}
		double v = x[k] - mean;
		z[2 * k] = v * pc;
		z[2 * k + 1] = v * ps;
		double c = pc * step_c - ps * step_s;
		ps = ps * step_c + pc * step_s;
		pc = c;
	}
	double h[BS_FIR_ORDER_MAX + 1]; /* order is checked by bs_envelope_spectrum */
	bs_fir_lowpass(order, (hi - lo) / 2 / (fs / 2), h);
	long half = order / 2, k = half < n ? half : n;
	if (order % 2 != 0) { /* no centre tap: the taps do not fold */
		fir_edges(z, n, h, order, 0, n, env);
		return;
	}
	fir_edges(z, n, h, order, 0, k, env);
#ifdef BS_HAVE_FIR_AVX2
	if (k + half < n && __builtin_cpu_supports("avx2"))
		k = fir_interior_avx2(z, k, n - half, half, h, env);
#endif
	for (; k + half < n; k++) {
		double re, im;
		fir_interior(z, k, half, h, &re, &im);
		env[k] = 2 * magnitude(re, im);
	}
	fir_edges(z, n, h, order, k, n, env);
}

/* |analytic signal|, optionally after an ideal band-pass [lo, hi]. */
static int envelope_hilbert(bs_fft_ws *ws, const double *x, double fs, int band,
			    double lo, double hi, double *env)
{
	size_t n = ws->n, bins = n / 2 + 1;
	if (!ws->c2c_back) { /* only the Hilbert methods need the inverse transform */
		pthread_mutex_lock(&planner_lock);
		ws->c2c_back = bs_fft_plan_backward((int)n, ws->full, ws->full);
		pthread_mutex_unlock(&planner_lock);
		if (!ws->c2c_back)
			return BS_ERR_FFT;
	}
	double mean = mean_of(x, n);
	for (size_t k = 0; k < n; k++)
		ws->real[k] = x[k] - mean;
	fftw_execute(ws->r2c);
	double df = fs / (double)n;
	for (size_t k = 0; k < n; k++) {
		double complex v = 0;
		if (k < bins) {
			int mirrored = k > 0 && 2 * k != n;
			v = ws->half[k] * (mirrored ? 2.0 : 1.0);
			double f = (double)k * df;
			if (band && (f < lo || f > hi))
				v = 0;
		}
		ws->full[k] = v;
	}
	fftw_execute(ws->c2c_back);
	for (size_t k = 0; k < n; k++)
		env[k] = magnitude(creal(ws->full[k]), cimag(ws->full[k])) / (double)n;
	return BS_OK;
}

int bs_envelope_spectrum(bs_fft_ws *ws, const double *x, double fs,
			 const bs_envelope_opts *opts, bs_spectrum *out,
			 double *envelope, bs_error *err)
{
	size_t n = ws->n;
	double lo = opts->band_low > 0 ? opts->band_low : fs / 4;
	double hi = opts->band_high > 0 ? opts->band_high : 3 * fs / 8;
	if (opts->fir_order < 0 || opts->fir_order > BS_FIR_ORDER_MAX)
		return bs_error_set(err, BS_ERR_RANGE, "",
				    "envelope low-pass order (fir_order) %d is outside 0 to %d", opts->fir_order,
				    BS_FIR_ORDER_MAX);
	int order = opts->fir_order > 0 ? opts->fir_order : 50;
	if (opts->method != BS_ENVELOPE_HILBERT && !(lo > 0 && lo < hi && hi < fs / 2))
		return bs_error_set(err, BS_ERR_RANGE, "analysis.envelope_band_high_hz",
				    "envelope band %g to %g Hz must lie inside (0, fs/2 = %g Hz)",
				    lo, hi, fs / 2);
	double *env = envelope ? envelope : ws->env;
	if (opts->method == BS_ENVELOPE_DEMOD)
		envelope_demod(ws, x, fs, lo, hi, order, env);
	else if (envelope_hilbert(ws, x, fs, opts->method == BS_ENVELOPE_HILBERT_BAND, lo, hi, env))
		return bs_error_set(err, BS_ERR_FFT, "", "FFTW could not plan a transform of length %zu",
				    n);
	double mean = mean_of(env, n);
	for (size_t k = 0; k < n; k++)
		ws->real[k] = env[k] - mean;
	return spectrum_of_real(ws, fs, BS_SCALING_SINGLE_SIDED, 1.0, out);
}
