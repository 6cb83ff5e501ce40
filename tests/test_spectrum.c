/*
 * test_spectrum.c - amplitude and envelope spectra against signals whose
 * spectrum is known: sines on and between bins, DC and Nyquist, Parseval,
 * and amplitude-modulated carriers whose envelope is known; the FIR taps
 * against scipy.signal.firwin (= MATLAB fir1); the Hann line estimator on
 * sines anywhere between bins.
 */
#include "bs_test.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

enum { N = 35000 };
static const double FS = 1e5; /* 2.857 Hz bins, as the paper */

static double *signal(void)
{
	double *x = malloc(N * sizeof *x);
	assert_non_null(x);
	return x;
}

static void sine_on_a_bin_reads_its_amplitude(void **state)
{
	(void)state;
	double *x = signal();
	double f = 36 * FS / N; /* 102.857 Hz, the ORDF bin */
	for (int k = 0; k < N; k++)
		x[k] = 2.385 * sin(2 * M_PI * f * k / FS + 0.3);
	bs_fft_ws *ws = bs_fft_ws_new(N, NULL);
	assert_non_null(ws);
	bs_spectrum sp = { 0 };
	assert_int_equal(bs_amplitude_spectrum(ws, x, FS, BS_SCALING_SINGLE_SIDED, &sp), BS_OK);
	assert_int_equal(sp.n, N / 2 + 1);
	assert_rel(sp.df, FS / N, 1e-15);
	double bin;
	assert_rel(bs_spectrum_line(&sp, 102.99, &bin), 2.385, 1e-10);
	assert_rel(bin, f, 1e-12);
	assert_true(sp.amp[35] < 1e-10 && sp.amp[37] < 1e-10);
	assert_int_equal(bs_amplitude_spectrum(ws, x, FS, BS_SCALING_PAPER, &sp), BS_OK);
	assert_rel(sp.amp[36], 2.385 / 2, 1e-10);
	assert_true(isnan(bs_spectrum_line(&sp, 60000, NULL)));
	bs_spectrum_done(&sp);
	bs_fft_ws_free(ws);
	free(x);
}

static void sine_between_bins_scallops(void **state)
{
	(void)state;
	double *x = signal();
	double f = 36.5 * FS / N;
	for (int k = 0; k < N; k++)
		x[k] = 1.7 * cos(2 * M_PI * f * k / FS);
	bs_fft_ws *ws = bs_fft_ws_new(N, NULL);
	bs_spectrum sp = { 0 };
	bs_amplitude_spectrum(ws, x, FS, BS_SCALING_SINGLE_SIDED, &sp);
	/* Rectangular window, half a bin off: about 2/pi of the amplitude
	 * (the mirror image at -f adds 0.7 %); exactly the direct DFT. */
	assert_rel(sp.amp[36], 1.7 * 2 / M_PI, 1e-2);
	for (int bin = 35; bin <= 38; bin++) {
		double re = 0, im = 0;
		for (int k = 0; k < N; k++) {
			double ph = -2 * M_PI * fmod((double)bin * k / N, 1.0);
			re += x[k] * cos(ph);
			im += x[k] * sin(ph);
		}
		assert_rel(sp.amp[bin], 2 * sqrt(re * re + im * im) / N, 1e-9);
	}
	bs_spectrum_done(&sp);
	bs_fft_ws_free(ws);
	free(x);
}

static void dc_nyquist_and_parseval(void **state)
{
	(void)state;
	double *x = signal();
	for (int k = 0; k < N; k++)
		x[k] = 0.75 + 0.25 * (k % 2 ? -1 : 1);
	bs_fft_ws *ws = bs_fft_ws_new(N, NULL);
	bs_spectrum sp = { 0 };
	bs_amplitude_spectrum(ws, x, FS, BS_SCALING_SINGLE_SIDED, &sp);
	assert_rel(sp.amp[0], 0.75, 1e-12);
	assert_rel(sp.amp[N / 2], 0.25, 1e-12);

	unsigned long long lcg = 12345; /* deterministic broadband noise */
	double power = 0;
	for (int k = 0; k < N; k++) {
		lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
		x[k] = (double)(lcg >> 11) / 9007199254740992.0 - 0.3;
		power += x[k] * x[k] / N;
	}
	bs_amplitude_spectrum(ws, x, FS, BS_SCALING_SINGLE_SIDED, &sp);
	double sum = sp.amp[0] * sp.amp[0] + sp.amp[N / 2] * sp.amp[N / 2];
	for (size_t k = 1; k < N / 2; k++)
		sum += sp.amp[k] * sp.amp[k] / 2;
	assert_rel(sum, power, 1e-12);
	bs_spectrum_done(&sp);
	bs_fft_ws_free(ws);
	free(x);
}

static void odd_length_has_no_nyquist_bin(void **state)
{
	(void)state;
	enum { M = 1001 };
	double x[M];
	for (int k = 0; k < M; k++)
		x[k] = 0.5 * cos(2 * M_PI * 500.0 * k / M);
	bs_fft_ws *ws = bs_fft_ws_new(M, NULL);
	bs_spectrum sp = { 0 };
	bs_amplitude_spectrum(ws, x, M, BS_SCALING_SINGLE_SIDED, &sp);
	assert_int_equal(sp.n, 501);
	assert_rel(sp.amp[500], 0.5, 1e-10);
	bs_spectrum_done(&sp);
	bs_fft_ws_free(ws);
}

static void fir_matches_scipy_firwin(void **state)
{
	(void)state;
	double h[51], g[11];
	bs_fir_lowpass(50, 0.125, h); /* scipy.signal.firwin(51, 0.125, window='hamming') */
	assert_rel(h[0], -3.89292868e-04, 1e-8);
	assert_near(h[1], 0, 1e-17);
	assert_rel(h[10], -3.22668786e-03, 1e-8);
	assert_rel(h[20], 5.35793417e-02, 1e-8);
	assert_rel(h[25], 1.24837969e-01, 1e-8);
	assert_rel(h[30], h[20], 1e-14); /* linear phase: symmetric */
	double sum = 0;
	for (int i = 0; i < 51; i++)
		sum += h[i];
	assert_rel(sum, 1, 1e-14);
	bs_fir_lowpass(10, 0.3, g); /* firwin(11, 0.3, window='hamming') */
	assert_rel(g[0], -0.00521554, 1e-6);
	assert_rel(g[3], 0.10573869, 1e-6);
	assert_rel(g[5], 0.30722052, 1e-6);
}

/* x = (1 + m cos(2 pi fm t)) cos(2 pi fc t): the envelope's line at fm is m. */
static void am_envelope(int method, double fc, double lo, double hi)
{
	double *x = signal();
	double fm = 35 * FS / N, m = 0.3; /* 100 Hz, on a bin */
	for (int k = 0; k < N; k++) {
		double t = k / FS;
		x[k] = 0.02 + (1 + m * cos(2 * M_PI * fm * t)) * cos(2 * M_PI * fc * t);
	}
	bs_fft_ws *ws = bs_fft_ws_new(N, NULL);
	bs_spectrum sp = { 0 };
	bs_envelope_opts o = { .method = method, .band_low = lo, .band_high = hi };
	double *env = signal();
	assert_int_equal(bs_envelope_spectrum(ws, x, FS, &o, &sp, env, NULL), BS_OK);
	assert_rel(bs_spectrum_line(&sp, fm, NULL), m, 1e-2);
	assert_true(bs_spectrum_line(&sp, 2 * fm, NULL) < 2e-3);
	assert_true(bs_spectrum_line(&sp, 3 * fm, NULL) < 2e-3);
	assert_true(sp.amp[0] < 1e-12); /* the envelope's mean is removed */
	/* Away from the filter's start-up at the ends, the envelope is 1 + m cos. */
	for (int k = 1000; k < N - 1000; k += 997)
		assert_near(env[k], 1 + m * cos(2 * M_PI * fm * k / FS), 2e-3);
	bs_spectrum_done(&sp);
	bs_fft_ws_free(ws);
	free(env);
	free(x);
}

static void envelope_demod_of_am(void **state)
{
	(void)state;
	am_envelope(BS_ENVELOPE_DEMOD, 31250, 0, 0); /* default band 25-37.5 kHz */
}

static void envelope_hilbert_of_am(void **state)
{
	(void)state;
	am_envelope(BS_ENVELOPE_HILBERT, 10000, 0, 0);
	am_envelope(BS_ENVELOPE_HILBERT_BAND, 10000, 8000, 12000);
	am_envelope(BS_ENVELOPE_DEMOD, 10000, 8000, 12000);
}

/* The band-pass is real: a carrier outside the band leaves no envelope. */
/*
 * The demod envelope as its definition, one output after another in plain
 * C, in the order envelope_demod documents: the mean removed, the band
 * mixed down by the phasor recurrence (exact every 256 samples), the
 * folded taps in two accumulators (even taps, odd taps) inside the signal,
 * the plain sum where the taps overhang, 2|z|.  The SIMD paths (SSE2 per
 * output, AVX2 two outputs a vector) must give these bits.
 */
static void demod_reference(const double *x, long n, double fs, double lo, double hi, int order,
			    double *env)
{
	double mean = 0;
	for (long i = 0; i < n; i++)
		mean += x[i];
	mean /= (double)n;
	double cycles = (lo + hi) / 2 / fs, *z = malloc(2 * (size_t)n * sizeof *z);
	double h[BS_FIR_ORDER_MAX + 1], sc = cos(-2 * M_PI * cycles), ss = sin(-2 * M_PI * cycles);
	double pc = 1, ps = 0;
	for (long k = 0; k < n; k++) {
		if (k % 256 == 0) {
			double ph = -2 * M_PI * fmod(cycles * (double)k, 1.0);
			pc = cos(ph);
			ps = sin(ph);
		}
		double v = x[k] - mean;
		z[2 * k] = v * pc;
		z[2 * k + 1] = v * ps;
		double c = pc * sc - ps * ss;
		ps = ps * sc + pc * ss;
		pc = c;
	}
	bs_fir_lowpass(order, (hi - lo) / 2 / (fs / 2), h);
	long half = order / 2;
	for (long k = 0; k < n; k++) {
		double re = 0, im = 0;
		if (order % 2 == 0 && k >= half && k + half < n) {
			double r2 = 0, i2 = 0;
			re = h[half] * z[2 * k];
			im = h[half] * z[2 * k + 1];
			long j = 0;
			for (; j + 1 < half; j += 2) {
				re += h[j] * (z[2 * (k + half - j)] + z[2 * (k - half + j)]);
				im += h[j] * (z[2 * (k + half - j) + 1] + z[2 * (k - half + j) + 1]);
				r2 += h[j + 1] * (z[2 * (k + half - j - 1)] + z[2 * (k - half + j + 1)]);
				i2 += h[j + 1] *
				      (z[2 * (k + half - j - 1) + 1] + z[2 * (k - half + j + 1) + 1]);
			}
			if (j < half) {
				re += h[j] * (z[2 * (k + half - j)] + z[2 * (k - half + j)]);
				im += h[j] * (z[2 * (k + half - j) + 1] + z[2 * (k - half + j) + 1]);
			}
			re += r2;
			im += i2;
		} else {
			for (long j = 0; j <= order; j++) {
				long i = k + half - j;
				if (i >= 0 && i < n) {
					re += h[j] * z[2 * i];
					im += h[j] * z[2 * i + 1];
				}
			}
		}
		env[k] = 2 * sqrt(re * re + im * im);
	}
	free(z);
}

/* Orders even and odd, small and large, odd and even lengths: bit for bit. */
static void envelope_demod_is_its_definition(void **state)
{
	(void)state;
	const int orders[] = { 50, 2, 3, 51, 200, 1024 };
	const long lengths[] = { 5000, 4999, 2100 };
	for (size_t li = 0; li < sizeof lengths / sizeof lengths[0]; li++) {
		long n = lengths[li];
		double fs = 20000, *x = malloc((size_t)n * sizeof *x);
		double *got = malloc((size_t)n * sizeof *got), *want = malloc((size_t)n * sizeof *want);
		uint64_t r = 7;
		for (long k = 0; k < n; k++) {
			r = r * 6364136223846793005u + 1442695040888963407u;
			x[k] = 0.3 + sin(2 * M_PI * 5100 * (double)k / fs) * (1 + 0.5 * sin(0.07 * k)) +
			       (double)(r >> 11) / 9007199254740992.0;
		}
		bs_error err;
		bs_fft_ws *ws = bs_fft_ws_new((size_t)n, &err);
		assert_non_null(ws);
		for (size_t oi = 0; oi < sizeof orders / sizeof orders[0]; oi++) {
			bs_envelope_opts o = { .method = BS_ENVELOPE_DEMOD, .fir_order = orders[oi] };
			bs_spectrum sp = { 0 };
			assert_int_equal(bs_envelope_spectrum(ws, x, fs, &o, &sp, got, &err), BS_OK);
			demod_reference(x, n, fs, fs / 4, 3 * fs / 8, orders[oi], want);
			for (long k = 0; k < n; k++)
				if (memcmp(&got[k], &want[k], sizeof got[k]))
					fail_msg("order %d, n %ld, sample %ld: %.17g, definition %.17g",
						 orders[oi], n, k, got[k], want[k]);
			bs_spectrum_done(&sp);
		}
		bs_fft_ws_free(ws);
		free(x);
		free(got);
		free(want);
	}
}

static void envelope_band_rejects_out_of_band(void **state)
{
	(void)state;
	double *x = signal();
	for (int k = 0; k < N; k++)
		x[k] = (1 + 0.3 * cos(2 * M_PI * 100 * k / FS)) * cos(2 * M_PI * 5000 * k / FS);
	bs_fft_ws *ws = bs_fft_ws_new(N, NULL);
	bs_spectrum sp = { 0 };
	bs_envelope_opts o = { .method = BS_ENVELOPE_DEMOD };
	assert_int_equal(bs_envelope_spectrum(ws, x, FS, &o, &sp, NULL, NULL), BS_OK);
	assert_true(bs_spectrum_line(&sp, 100, NULL) < 1e-3);
	bs_error err;
	o.band_low = 30000;
	o.band_high = 60000;
	assert_int_equal(bs_envelope_spectrum(ws, x, FS, &o, &sp, NULL, &err), BS_ERR_RANGE);
	bs_spectrum_done(&sp);
	bs_fft_ws_free(ws);
	free(x);
}

/* The demod low-pass order is checked before its taps are put on the stack:
 * an order in the millions used to size a VLA and overflow it. */
static void envelope_rejects_absurd_fir_order(void **state)
{
	(void)state;
	double *x = signal();
	for (int k = 0; k < N; k++)
		x[k] = cos(2 * M_PI * 5000 * k / FS);
	bs_fft_ws *ws = bs_fft_ws_new(N, NULL);
	bs_spectrum sp = { 0 };
	bs_error err;
	bs_envelope_opts o = { .method = BS_ENVELOPE_DEMOD, .fir_order = 100000000 };
	assert_int_equal(bs_envelope_spectrum(ws, x, FS, &o, &sp, NULL, &err), BS_ERR_RANGE);
	assert_non_null(strstr(err.msg, "fir_order"));
	o.fir_order = -1;
	assert_int_equal(bs_envelope_spectrum(ws, x, FS, &o, &sp, NULL, &err), BS_ERR_RANGE);
	o.fir_order = BS_FIR_ORDER_MAX;
	assert_int_equal(bs_envelope_spectrum(ws, x, FS, &o, &sp, NULL, &err), BS_OK);
	bs_spectrum_done(&sp);
	bs_fft_ws_free(ws);
	free(x);
}

/* Fill x with dc + a cos(2 pi f t + phase) + a/2 cos(4 pi f t), the shape of y. */
static void sine_with_harmonic(double *x, double dc, double a, double f, double phase)
{
	for (int k = 0; k < N; k++) {
		double t = k / FS;
		x[k] = dc + a * cos(2 * M_PI * f * t + phase) + 0.5 * a * cos(4 * M_PI * f * t);
	}
}

/*
 * The estimator's promise: a sine anywhere between bins reads its amplitude
 * and frequency, with a DC 10x larger and a harmonic beside it.  Measured:
 * amplitude within 2e-5, frequency within 3e-4 bins (bins 8 to 400); the
 * bin nearest f reads up to 32 % low on the same sines.  Asserted: 1e-4
 * (0.01 %) and 1e-3 bins.
 */
static void hann_line_reads_sines_anywhere(void **state)
{
	(void)state;
	double *x = signal();
	bs_fft_ws *ws = bs_fft_ws_new(N, NULL);
	bs_spectrum sp = { 0 }, rect = { 0 };
	double df = FS / N, worst_amp = 0, worst_f = 0, worst_bin = 0;
	for (int i = 0; i < 24; i++) {
		/* bins 8 .. 400, offsets spread over the whole bin */
		double f = (8 + i * i * 0.68 + fmod(i * 0.618034, 1.0)) * df, a = 0.7 + 0.05 * i;
		sine_with_harmonic(x, -10 * a, a, f, 0.4 * i);
		assert_int_equal(bs_amplitude_spectrum_windowed(ws, x, FS, BS_SCALING_SINGLE_SIDED,
								BS_WINDOW_HANN, &sp), BS_OK);
		assert_int_equal(sp.window, BS_WINDOW_HANN);
		bs_spectral_line line;
		assert_int_equal(bs_spectrum_peak_near(&sp, f * 1.003, 1.5 * df, &line), BS_OK);
		assert_true(line.found);
		worst_amp = fmax(worst_amp, fabs(line.amplitude / a - 1));
		worst_f = fmax(worst_f, fabs(line.frequency - f) / df);
		bs_amplitude_spectrum(ws, x, FS, BS_SCALING_SINGLE_SIDED, &rect);
		worst_bin = fmax(worst_bin, fabs(bs_spectrum_line(&rect, f, NULL) / a - 1));
	}
	print_message("Hann line: amplitude within %.2g, frequency within %.2g bins; "
		      "nearest bin within %.2g\n", worst_amp, worst_f, worst_bin);
	assert_true(worst_amp < 1e-4);
	assert_true(worst_f < 1e-3);
	assert_true(worst_bin > 0.3); /* what the estimator is for */
	bs_spectrum_done(&sp);
	bs_spectrum_done(&rect);
	bs_fft_ws_free(ws);
	free(x);
}

/* The largest line in a range, its harmonic neighbours and what lies beyond. */
static void hann_largest_line_in_range(void **state)
{
	(void)state;
	double *x = signal();
	for (int k = 0; k < N; k++) {
		double t = k / FS;
		x[k] = 0.3 + 0.5 * cos(2 * M_PI * 107.3 * t) + 0.8 * cos(2 * M_PI * 214.6 * t) +
		       0.3 * cos(2 * M_PI * 321.9 * t) + 2.0 * cos(2 * M_PI * 1200.4 * t);
	}
	bs_fft_ws *ws = bs_fft_ws_new(N, NULL);
	bs_spectrum sp = { 0 };
	bs_amplitude_spectrum_windowed(ws, x, FS, BS_SCALING_SINGLE_SIDED, BS_WINDOW_HANN, &sp);
	bs_spectral_line line;
	assert_int_equal(bs_spectrum_peak_largest(&sp, 0, 1000, &line), BS_OK);
	assert_true(line.found);
	assert_rel(line.frequency, 214.6, 1e-6);
	assert_rel(line.amplitude, 0.8, 1e-4);
	bs_spectrum_peak_largest(&sp, 0, 2000, &line);
	assert_rel(line.amplitude, 2.0, 1e-4);
	bs_spectrum_peak_near(&sp, 107.3, 1.5 * sp.df, &line);
	assert_rel(line.amplitude, 0.5, 1e-4);
	/* The paper's scaling halves every amplitude. */
	bs_amplitude_spectrum_windowed(ws, x, FS, BS_SCALING_PAPER, BS_WINDOW_HANN, &sp);
	bs_spectrum_peak_near(&sp, 107.3, 1.5 * sp.df, &line);
	assert_rel(line.amplitude, 0.25, 1e-4);
	bs_spectrum_done(&sp);
	bs_fft_ws_free(ws);
	free(x);
}

/* No line near f: found = 0, no frequency, the level there; misuse refused. */
static void hann_line_absent_or_misused(void **state)
{
	(void)state;
	double *x = signal();
	sine_with_harmonic(x, 1.0, 1.0, 50.3, 0.1);
	bs_fft_ws *ws = bs_fft_ws_new(N, NULL);
	bs_spectrum sp = { 0 };
	bs_amplitude_spectrum_windowed(ws, x, FS, BS_SCALING_SINGLE_SIDED, BS_WINDOW_HANN, &sp);
	bs_spectral_line line;
	/* 77 Hz: between the lines at 50.3 and 100.6 Hz, only their skirts. */
	assert_int_equal(bs_spectrum_peak_near(&sp, 77, 1.5 * sp.df, &line), BS_OK);
	assert_false(line.found);
	assert_true(isnan(line.frequency));
	/* Hann leakage 9 bins out: sinc(d) / (d^2 - 1) = 4e-4 of the line. */
	assert_true(line.amplitude > 1e-4 && line.amplitude < 1e-3);
	/* A rectangular spectrum cannot be interpolated as Hann. */
	bs_amplitude_spectrum(ws, x, FS, BS_SCALING_SINGLE_SIDED, &sp);
	line.amplitude = 42;
	assert_int_equal(bs_spectrum_peak_near(&sp, 50.3, 3, &line), BS_ERR_INVALID);
	assert_int_equal(bs_spectrum_peak_largest(&sp, 0, 1000, &line), BS_ERR_INVALID);
	assert_true(line.amplitude == 42);
	assert_int_equal(bs_amplitude_spectrum_windowed(ws, x, FS, 0, BS_WINDOW_COUNT, &sp),
			 BS_ERR_RANGE);
	/* Flat-top through the same path: on-bin sine reads its amplitude. */
	for (int k = 0; k < N; k++)
		x[k] = 0.9 * sin(2 * M_PI * 36 * k / N);
	bs_amplitude_spectrum_windowed(ws, x, FS, BS_SCALING_SINGLE_SIDED, BS_WINDOW_FLATTOP, &sp);
	assert_rel(sp.amp[36], 0.9, 1e-9);
	bs_spectrum_done(&sp);
	bs_fft_ws_free(ws);
	free(x);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(sine_on_a_bin_reads_its_amplitude),
		cmocka_unit_test(sine_between_bins_scallops),
		cmocka_unit_test(dc_nyquist_and_parseval),
		cmocka_unit_test(odd_length_has_no_nyquist_bin),
		cmocka_unit_test(fir_matches_scipy_firwin),
		cmocka_unit_test(envelope_demod_of_am),
		cmocka_unit_test(envelope_hilbert_of_am),
		cmocka_unit_test(envelope_demod_is_its_definition),
		cmocka_unit_test(envelope_band_rejects_out_of_band),
		cmocka_unit_test(envelope_rejects_absurd_fir_order),
		cmocka_unit_test(hann_line_reads_sines_anywhere),
		cmocka_unit_test(hann_largest_line_in_range),
		cmocka_unit_test(hann_line_absent_or_misused),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
