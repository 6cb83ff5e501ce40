/*
 * plotmodel.c - ticks, ranges, decimation and markers (see plotmodel.h).
 *
 * Tick choice follows the usual "nice number" scheme (Heckbert, Graphics
 * Gems 1990; gnuplot's quantize_normal_tics) restricted to the mantissas
 * {1, 2, 2.5, 5}: the smallest such step that keeps the count within bounds.
 */
#include "plot/plotmodel.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const double mantissas[] = { 1.0, 2.0, 2.5, 5.0 };

/* 10^k computed so that 10^-3 is the double nearest 0.001, not 0.0009999. */
static double pow10i(int k)
{
	double p = 1.0;
	for (int i = 0; i < (k < 0 ? -k : k); i++)
		p *= 10.0;
	return k < 0 ? 1.0 / p : p;
}

/* i * m * 10^k with one rounding, so that 3 x 0.1 prints as 0.3. */
static double tick_value(long long i, double m, int k)
{
	double im = (double)i * m;
	return k < 0 ? im / pow10i(-k) : im * pow10i(k);
}

/* Flat or missing spans become something one can draw an axis for. */
static void widen_flat(double *lo, double *hi)
{
	if (!isfinite(*lo) || !isfinite(*hi)) {
		*lo = 0.0;
		*hi = 1.0;
		return;
	}
	if (*lo > *hi) {
		double t = *lo;
		*lo = *hi;
		*hi = t;
	}
	double mag = fmax(fabs(*lo), fabs(*hi));
	if (*hi - *lo > mag * 1e-12 && *hi - *lo > 1e-300)
		return;
	double mid = 0.5 * (*lo + *hi);
	double half = mid != 0.0 ? 0.05 * fabs(mid) : 1.0;
	*lo = mid - half;
	*hi = mid + half;
}

int bs_ticks_nice(double lo, double hi, int max_ticks, bs_ticks *out)
{
	memset(out, 0, sizeof *out);
	widen_flat(&lo, &hi);
	if (max_ticks < 2)
		max_ticks = 2;
	if (max_ticks > BS_TICKS_MAX)
		max_ticks = BS_TICKS_MAX;

	double span = hi - lo;
	int k = (int)floor(log10(span / max_ticks)) - 1;
	double m = 1.0;
	long long i0 = 0, i1 = 0;
	for (int tries = 0; tries < 16; tries++, k++) {
		int found = 0;
		for (size_t j = 0; j < sizeof mantissas / sizeof mantissas[0]; j++) {
			m = mantissas[j];
			double step = tick_value(1, m, k);
			i0 = (long long)ceil(lo / step - 1e-6);
			i1 = (long long)floor(hi / step + 1e-6);
			if (i1 - i0 + 1 <= max_ticks) {
				found = 1;
				break;
			}
		}
		if (found)
			break;
	}
	out->step = tick_value(1, m, k);
	for (long long i = i0; i <= i1 && out->n < BS_TICKS_MAX; i++)
		out->v[out->n++] = tick_value(i, m, k);
	if (out->n == 0) {
		/* Only when the span is below a millionth of a step: never with
		 * the search above, but keep the promise of one tick. */
		out->v[out->n++] = 0.5 * (lo + hi);
	}

	double maxabs = fmax(fabs(out->v[0]), fabs(out->v[out->n - 1]));
	if (maxabs > 0 && (maxabs < 1e-3 || maxabs >= 1e5))
		out->exponent = (int)floor(log10(maxabs) + 1e-9);
	int d = out->exponent - k + (m == 2.5 ? 1 : 0);
	out->decimals = d > 0 ? d : 0;
	return out->n;
}

int bs_tick_label(const bs_ticks *t, double v, char *buf, size_t size)
{
	double s = t->exponent < 0 ? v * pow10i(-t->exponent) : v / pow10i(t->exponent);
	if (fabs(s) < 0.5 * pow10i(-t->decimals))
		s = 0.0;
	char tmp[64];
	int len = snprintf(tmp, sizeof tmp, "%.*f", t->decimals, s);
	if (len > 0 && tmp[0] == '-' && strspn(tmp + 1, "0.") == (size_t)(len - 1)) {
		memmove(tmp, tmp + 1, (size_t)len);
		len--;
	}
	if (size > 0)
		snprintf(buf, size, "%s", tmp);
	return len;
}

/* UTF-8 superscripts for the digits 0-9. */
static const char *const superscripts[10] = {
	"\u2070", "\u00b9", "\u00b2", "\u00b3", "\u2074",
	"\u2075", "\u2076", "\u2077", "\u2078", "\u2079"
};

int bs_tick_exponent_label(const bs_ticks *t, int ascii, char *buf, size_t size)
{
	char tmp[64] = "";
	int e = t->exponent;
	if (e != 0 && ascii) {
		snprintf(tmp, sizeof tmp, "x10^%d", e);
	} else if (e != 0) {
		char digits[16];
		snprintf(digits, sizeof digits, "%d", e < 0 ? -e : e);
		snprintf(tmp, sizeof tmp, "\u00d710%s", e < 0 ? "\u207b" : "");
		for (const char *p = digits; *p; p++)
			strncat(tmp, superscripts[*p - '0'], sizeof tmp - strlen(tmp) - 1);
	}
	if (size > 0)
		snprintf(buf, size, "%s", tmp);
	return (int)strlen(tmp);
}

void bs_range_of(const double *x, size_t n, double pad, double *lo, double *hi)
{
	double a = INFINITY, b = -INFINITY;
	for (size_t i = 0; i < n; i++) {
		if (!isfinite(x[i]))
			continue;
		a = x[i] < a ? x[i] : a;
		b = x[i] > b ? x[i] : b;
	}
	widen_flat(&a, &b);
	if (isfinite(pad) && pad > 0) {
		double w = (b - a) * pad;
		a -= w;
		b += w;
	}
	*lo = a;
	*hi = b;
}

size_t bs_decimate_minmax(const double *y, size_t n, size_t cols, double *ymin,
			  double *ymax)
{
	if (cols == 0 || n == 0)
		return 0;
	if (n <= cols) {
		for (size_t i = 0; i < n; i++)
			ymin[i] = ymax[i] = y[i];
		return n;
	}
	for (size_t c = 0; c < cols; c++) {
		size_t s = (size_t)((unsigned long long)c * n / cols);
		size_t e = (size_t)((unsigned long long)(c + 1) * n / cols);
		if (c > 0)
			s--;
		double a = INFINITY, b = -INFINITY;
		for (size_t i = s; i < e; i++) {
			double v = y[i];
			if (v != v)
				continue;
			a = v < a ? v : a;
			b = v > b ? v : b;
		}
		if (a > b)
			a = b = NAN;
		ymin[c] = a;
		ymax[c] = b;
	}
	return cols;
}

size_t bs_markers_for(double f0, const char *name, int harmonics, double fmax,
		      bs_marker *out, size_t max)
{
	size_t n = 0;
	if (!isfinite(f0) || f0 <= 0)
		return 0;
	for (int k = 1; k <= harmonics && n < max; k++) {
		double f = k * f0;
		if (f > fmax * (1 + 1e-12))
			break;
		out[n].f = f;
		out[n].harmonic = k;
		out[n].name = name;
		n++;
	}
	return n;
}

int bs_marker_label(const bs_marker *m, int ascii, char *buf, size_t size)
{
	const char *name = m->name ? m->name : "";
	if (m->harmonic <= 1)
		return snprintf(buf, size, "%s", name);
	return snprintf(buf, size, "%d%s%s", m->harmonic, ascii ? "x" : "\u00d7", name);
}
