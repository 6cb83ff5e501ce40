/*
 * plotmodel.h - the plot model shared by the Cairo figures and the terminal
 * plots: "nice" ticks and their labels, data ranges, min/max decimation for
 * display, and fault-frequency marker placement.
 *
 * Everything here is a pure function of its arguments: no drawing library,
 * no allocation, no I/O, so it is tested on its own (tests/test_plot_ticks.c)
 * and the renderers (gnuplot's terminal drivers are the model) only map the
 * result to pixels or character cells.
 */
#ifndef BS_PLOTMODEL_H
#define BS_PLOTMODEL_H

#include <stddef.h>

/* Most ticks a bs_ticks holds. */
#define BS_TICKS_MAX 32

/*
 * Tick marks of one axis.
 * v[0..n-1]: tick values in data units, ascending, all inside [lo, hi].
 * step:      spacing, data units, of the form {1, 2, 2.5, 5} x 10^k.
 * exponent:  0, or the power of ten the labels are divided by when the
 *            values are very small or very large (|v| < 1e-3 or >= 1e5):
 *            the axis then shows "x10^exponent" once instead of long labels.
 * decimals:  digits after the point that label every tick exactly, for the
 *            values divided by 10^exponent.
 */
typedef struct bs_ticks {
	int n;
	double v[BS_TICKS_MAX];
	double step;
	int decimals;
	int exponent;
} bs_ticks;

/*
 * "Nice" ticks ({1, 2, 2.5, 5} x 10^k) inside [lo, hi], at most max_ticks
 * of them (clamped to 2 .. BS_TICKS_MAX), choosing the smallest such step:
 * [0, 9.4157] with 6 gives 0 2 4 6 8.  lo > hi is swapped; a zero or
 * non-finite span is widened first as bs_range_of does.  A tick within a
 * millionth of a step outside the range still counts as inside.
 * Returns out->n (at least 1).
 */
int bs_ticks_nice(double lo, double hi, int max_ticks, bs_ticks *out);

/*
 * Label of tick value v (data units) with t's decimals and exponent, written
 * to buf (always NUL-terminated when size > 0): "2", "-11.5", "0.25", never
 * "-0" or "1e-05"-style noise (v is divided by 10^t->exponent first).
 * Plain ASCII; renderers may swap '-' for a typographic minus.
 * Returns the length of the label (as snprintf).
 */
int bs_tick_label(const bs_ticks *t, double v, char *buf, size_t size);

/*
 * Label of the axis multiplier "x10^e" for t->exponent != 0, written as
 * ASCII ("x10^-4") when ascii is non-zero, or with UTF-8 "×10⁻⁴" otherwise.
 * Writes "" when the exponent is 0.  Returns the length in bytes.
 */
int bs_tick_exponent_label(const bs_ticks *t, int ascii, char *buf, size_t size);

/*
 * Data range of x[0..n-1], ignoring NaN and infinities, widened on each side
 * by pad (a fraction of the span, e.g. 0.05).  A flat signal gets a span of
 * 10 % of its value (or [-1, 1] around zero); no finite sample gives [0, 1].
 * lo and hi must not be NULL.
 */
void bs_range_of(const double *x, size_t n, double pad, double *lo, double *hi);

/*
 * Min/max decimation of y[0..n-1] into cols columns for display: column c
 * covers samples [c n / cols, (c + 1) n / cols) plus the last sample of the
 * column before it, so neighbouring columns overlap by one sample and a
 * continuous signal drawn from min to max of each column leaves no gaps.
 * Every peak survives (no aliasing, unlike taking every k-th sample).
 * NaN samples are skipped; a column with none finite gets NaN.
 * When n <= cols each sample is its own column (ymin = ymax = y).
 * ymin and ymax hold cols values (caller's storage).
 * Returns the number of columns written: min(n, cols).
 */
size_t bs_decimate_minmax(const double *y, size_t n, size_t cols, double *ymin,
			  double *ymax);

/*
 * A fault-frequency marker: frequency f (Hz), harmonic number (1 = the
 * fundamental) and the name of the fundamental ("BPFO"), a static string
 * owned by the caller of bs_markers_for.
 */
typedef struct bs_marker {
	double f;
	int harmonic;
	const char *name;
} bs_marker;

/*
 * Markers at k f0 for k = 1 .. harmonics with k f0 <= fmax (Hz), into
 * out[0..max-1].  name is stored, not copied.  f0 <= 0 or non-finite gives
 * none.  Returns the number written.
 */
size_t bs_markers_for(double f0, const char *name, int harmonics, double fmax,
		      bs_marker *out, size_t max);

/*
 * Label of a marker: "BPFO" for the fundamental, "2×BPFO" (UTF-8 ×) for a
 * harmonic, or "2xBPFO" when ascii is non-zero.  Returns the length in bytes.
 */
int bs_marker_label(const bs_marker *m, int ascii, char *buf, size_t size);

/* Linear map of v from [lo, hi] to [p0, p1] (pixels, cells); lo == hi maps to the middle. */
static inline double bs_scale_map(double v, double lo, double hi, double p0, double p1)
{
	if (hi == lo)
		return 0.5 * (p0 + p1);
	return p0 + (v - lo) * (p1 - p0) / (hi - lo);
}

#endif /* BS_PLOTMODEL_H */
