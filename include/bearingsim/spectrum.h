/*
 * spectrum.h - amplitude and envelope spectra with FFTW3.
 *
 * A bs_fft_ws holds the FFTW plans and buffers for one signal length; make it
 * once and reuse it for every signal of that length (plans are never made in
 * a loop).  Plan creation is serialised internally, so workspaces can be made
 * from several threads; one workspace is used by one thread at a time.
 *
 * Spectra have n/2 + 1 bins at frequencies k * fs / n (k = 0 .. n/2).
 * Single-sided amplitude scaling: bin k holds 2|X_k|/n for 0 < k < n/2 and
 * |X_k|/n at DC and Nyquist, so a sine of amplitude A exactly on a bin reads A.
 * bs_amplitude_spectrum applies no window (rectangular: the paper's choice),
 * so a sine between bins reads low by up to 36 % (scalloping) and leaks into
 * neighbours.  bs_amplitude_spectrum_windowed multiplies by a window
 * (window.h) and divides by its coherent gain; on a Hann spectrum
 * bs_spectrum_peak_near / _largest then find a line and interpolate its
 * frequency and amplitude, wherever it falls against the bins.
 */
#ifndef BS_SPECTRUM_H
#define BS_SPECTRUM_H

#include <stddef.h>
#include "bearingsim/status.h"
#include "bearingsim/window.h"

typedef struct bs_spectrum {
	size_t n;      /* number of bins, signal length / 2 + 1 */
	double df;     /* bin spacing, Hz (fs / signal length) */
	double *amp;   /* amplitude per bin, signal units */
	int window;    /* bs_window the signal was multiplied by */
} bs_spectrum;

/* Allocate bins (zeroed, rectangular window).  BS_OK or BS_ERR_NOMEM.
 * amp then belongs to sp: release it with bs_spectrum_done, never free(),
 * and do not give a spectrum an amp of your own to release. */
int bs_spectrum_init(bs_spectrum *sp, size_t bins, double df);

/* Release; sp becomes empty.  Safe on an empty or zeroed spectrum. */
void bs_spectrum_done(bs_spectrum *sp);

/*
 * Amplitude of the bin nearest frequency f (Hz); *bin_freq (if non-NULL) gets
 * that bin's frequency.  NAN when f is outside the spectrum.
 */
double bs_spectrum_line(const bs_spectrum *sp, double f, double *bin_freq);

/* A spectral line: where a peak was found and its amplitude. */
typedef struct bs_spectral_line {
	double frequency;  /* Hz, interpolated peak; NAN when none was found */
	double amplitude;  /* signal units, in the spectrum's scaling */
	int found;         /* 1 when a local maximum lay in the search range */
} bs_spectral_line;

/*
 * The line near f (Hz) in a Hann spectrum: the largest local maximum among
 * the bins within halfwidth (Hz) of f, its frequency and amplitude
 * interpolated from it and its larger neighbour with the Hann kernel
 * (Grandke 1983, IEEE Trans. Instrum. Meas. 32(2):350: offset
 * d = (2a - 1)/(a + 1) bins for a neighbour/peak ratio a, amplitude
 * peak / (sinc(d) / (1 - d^2))).  Exact for one sine far from others and
 * from DC; see test_spectrum.c for the measured accuracy.  With no local
 * maximum in range, out->found = 0, frequency NAN and amplitude the
 * spectrum's level at f read as if a sine were there (an upper bound on any
 * line hidden in it).  Returns BS_OK, or BS_ERR_INVALID when sp is not a
 * Hann spectrum (out untouched).
 */
int bs_spectrum_peak_near(const bs_spectrum *sp, double f, double halfwidth,
			  bs_spectral_line *out);

/*
 * The largest local maximum of a Hann spectrum among bins from f_lo to f_hi
 * (Hz; bins below 2 are skipped, they hold the signal's mean), interpolated
 * as bs_spectrum_peak_near does.  No local maximum: found = 0, amplitude the
 * largest bin, frequency NAN.  Returns BS_OK or BS_ERR_INVALID (not Hann).
 */
int bs_spectrum_peak_largest(const bs_spectrum *sp, double f_lo, double f_hi,
			     bs_spectral_line *out);

typedef struct bs_fft_ws bs_fft_ws;

/* Plans and buffers for signals of length n >= 16.  NULL with err set on failure. */
bs_fft_ws *bs_fft_ws_new(size_t n, bs_error *err);

/* Free the workspace and its plans.  NULL is allowed. */
void bs_fft_ws_free(bs_fft_ws *ws);

/* Signal length the workspace was made for. */
size_t bs_fft_ws_length(const bs_fft_ws *ws);

/*
 * FFTW wisdom, as text, so that a front-end can keep what the planner learnt
 * between processes: planning a length afresh costs milliseconds, a plan
 * from wisdom a fraction of one.  Every plan the core makes is
 * FFTW_ESTIMATE, and wisdom that estimate planning recorded gives the same
 * plans again, so every number is bit-identical with or without it.  Wisdom
 * from more patient planning (the fftw-wisdom tool, FFTW_MEASURE) would be
 * used too and could change the last bits of spectra: import only text that
 * bs_fft_wisdom_export wrote.  Both hold the planner lock (thread-safe).
 *
 * bs_fft_wisdom_import: 1 if FFTW accepted text, 0 if not (a malformed or
 * foreign text, another FFTW build), NULL text gives 0.
 * bs_fft_wisdom_export: all wisdom of this process; the caller frees it
 * with free().  NULL when out of memory.
 */
int bs_fft_wisdom_import(const char *text);
char *bs_fft_wisdom_export(void);

/*
 * 1 when the core planned a transform that the wisdom did not hold since
 * the last successful bs_fft_wisdom_import (or since the process started),
 * so that an export could hold more; 0 when every plan came from wisdom
 * and exporting it again (which hashes it all, a third of a millisecond)
 * would give back what was imported.
 */
int bs_fft_wisdom_grew(void);

/*
 * Amplitude spectrum of x[0..n-1] (n = workspace length) sampled at fs (Hz).
 * scaling: bs_spectrum_scaling (single-sided 2|X|/n, or the paper's |X|/n).
 * out is (re)initialised to n/2+1 bins.  Returns BS_OK or BS_ERR_NOMEM.
 */
int bs_amplitude_spectrum(bs_fft_ws *ws, const double *x, double fs, int scaling,
			  bs_spectrum *out);

/*
 * The same for x multiplied by the periodic window (bs_window), scaled by
 * 1 / coherent gain so that a sine of amplitude A on a bin reads A.
 * The window is computed once per workspace and kept.  out->window is set.
 * Returns BS_OK, BS_ERR_NOMEM, or BS_ERR_RANGE for an unknown window.
 */
int bs_amplitude_spectrum_windowed(bs_fft_ws *ws, const double *x, double fs, int scaling,
				   int window, bs_spectrum *out);

typedef struct bs_envelope_opts {
	int method;        /* bs_envelope_method */
	double band_low;   /* Hz; 0 = fs/4 */
	double band_high;  /* Hz; 0 = 3 fs/8 */
	int fir_order;     /* demod low-pass order, 0..BS_FIR_ORDER_MAX; 0 = 50 (MATLAB default) */
} bs_envelope_opts;

/* Highest demod low-pass order: its taps live on the stack. */
#define BS_FIR_ORDER_MAX 1024

/*
 * Envelope spectrum of x (length n, sampled at fs) as doc/model.md describes:
 * demod  - remove mean; mix down by the band centre; Hamming-window FIR
 *          low-pass of the half bandwidth, centred; envelope = 2|z|;
 * hilbert - |x - mean + i H(x - mean)| of the whole band;
 * hilbert-band - the same after an ideal (FFT-mask) band-pass.
 * Then the envelope's mean is removed and its single-sided amplitude
 * spectrum taken.  envelope (optional, n values) receives the envelope.
 * Returns BS_OK, BS_ERR_RANGE for a band outside (0, fs/2) or a fir_order
 * outside 0..BS_FIR_ORDER_MAX, BS_ERR_NOMEM.
 */
int bs_envelope_spectrum(bs_fft_ws *ws, const double *x, double fs,
			 const bs_envelope_opts *opts, bs_spectrum *out,
			 double *envelope, bs_error *err);

/*
 * Window-method FIR low-pass (Hamming), like MATLAB fir1(order, wn):
 * order+1 taps into h, cut-off wn as a fraction of Nyquist (0 < wn < 1),
 * scaled to unit gain at DC.
 */
void bs_fir_lowpass(int order, double wn, double *h);

#endif /* BS_SPECTRUM_H */
