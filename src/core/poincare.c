/*
 * poincare.c - Poincare sections at the ball-pass period and the verdict on
 * the response (see poincare.h; MODEL.md, "Transients").
 */
#include "bearingsim/poincare.h"

#include <math.h>
#include <string.h>

/* Fewest sections for a verdict: a period-8 test needs 8 back and a few more. */
#define MIN_SECTIONS 12
/* The last this many section pairs decide whether a period repeats. */
#define JUDGED_PAIRS 6
/* Stored sections: a window of several seconds; more are not needed. */
#define MAX_SECTIONS 4096

typedef struct section {
	double s[4]; /* x, y, vx, vy, each divided by its range over the window */
} section;

const char *bs_response_class_name(int cls)
{
	switch (cls) {
	case BS_RESPONSE_PERIODIC: return "periodic";
	case BS_RESPONSE_SETTLING: return "settling";
	case BS_RESPONSE_IRREGULAR: return "irregular";
	default: return "too-short";
	}
}

static double range_of(const double *v, size_t n)
{
	double lo = v[0], hi = v[0];
	for (size_t i = 1; i < n; i++) {
		lo = v[i] < lo ? v[i] : lo;
		hi = v[i] > hi ? v[i] : hi;
	}
	return hi - lo;
}

/* Cubic Hermite on [k, k+1] of a channel with its derivative channel. */
static double hermite(const double *f, const double *df, size_t k, double u, double h)
{
	double v = 1 - u;
	return (1 + 2 * u) * v * v * f[k] + u * v * v * h * df[k] + u * u * (3 - 2 * u) * f[k + 1] -
	       u * u * v * h * df[k + 1];
}

static double distance(const section *a, const section *b)
{
	double d = 0;
	for (int c = 0; c < 4; c++)
		d = fmax(d, fabs(a->s[c] - b->s[c]));
	return d;
}

/* Largest distance of sections n apart among the JUDGED_PAIRS ending at `last`. */
static double mismatch_at(const section *p, int last, int n)
{
	double worst = 0;
	for (int k = last; k > last - JUDGED_PAIRS && k - n >= 0; k--)
		worst = fmax(worst, distance(&p[k], &p[k - n]));
	return worst;
}

void bs_response_classify(const bs_trace *tr, double forcing_hz, bs_response *out)
{
	static const double tiny = 1e-300;
	memset(out, 0, sizeof *out);
	out->cls = BS_RESPONSE_TOO_SHORT;
	if (tr->n < 4 || !(forcing_hz > 0))
		return;
	const double *chan[4] = { tr->x, tr->y, tr->vx, tr->vy };
	const double *dchan[4] = { tr->vx, tr->vy, tr->ax, tr->ay };
	double scale[4];
	for (int c = 0; c < 4; c++)
		scale[c] = fmax(range_of(chan[c], tr->n), tiny);

	/* Sections at absolute times k / f inside the window. */
	double period = 1 / forcing_hz, h = 1 / tr->fs;
	double t_end = bs_trace_time(tr, tr->n - 1);
	double k0 = ceil(tr->t0 * forcing_hz);
	section p[MAX_SECTIONS];
	int n = 0;
	for (double k = k0; n < MAX_SECTIONS; k++) {
		double t = k * period;
		if (t > t_end)
			break;
		double pos = (t - tr->t0) * tr->fs;
		size_t j = (size_t)pos;
		if (j >= tr->n - 1)
			j = tr->n - 2;
		double u = pos - (double)j;
		for (int c = 0; c < 4; c++)
			p[n].s[c] = hermite(chan[c], dchan[c], j, u, h) / scale[c];
		n++;
	}
	out->sections = n;
	if (n < MIN_SECTIONS)
		return;

	/* Periodic: the smallest n whose sections repeat. */
	int max_q = BS_POINCARE_MAX_PERIOD < n - JUDGED_PAIRS ? BS_POINCARE_MAX_PERIOD
							     : n - JUDGED_PAIRS - 1;
	for (int q = 1; q <= max_q; q++) {
		double m = mismatch_at(p, n - 1, q);
		if (m < BS_POINCARE_TOLERANCE) {
			out->cls = BS_RESPONSE_PERIODIC;
			out->period = q;
			out->mismatch = m;
			out->initial_mismatch = mismatch_at(p, q + JUDGED_PAIRS - 1, q);
			return;
		}
	}
	/* Settling: for the smallest n, the mismatch shrinks steadily, by at
	 * least a factor 3 over the window and in both of its halves. */
	for (int q = 1; q <= max_q; q++) {
		int first = q + JUDGED_PAIRS - 1, mid = (first + n - 1) / 2;
		double m0 = mismatch_at(p, first, q), m_mid = mismatch_at(p, mid, q);
		double m1 = mismatch_at(p, n - 1, q);
		if (q == 1 || m1 < out->mismatch) { /* report the closest candidate */
			out->period = q;
			out->mismatch = m1;
			out->initial_mismatch = m0;
		}
		if (m1 < m0 / 3 && m_mid < m0 && m1 < m_mid) {
			out->cls = BS_RESPONSE_SETTLING;
			out->period = q;
			out->mismatch = m1;
			out->initial_mismatch = m0;
			/* Geometric decay: passes until the mismatch meets the tolerance. */
			double rate = log(m1 / m0) / fmax((double)(n - 1 - first), 1);
			out->sections_to_settle = log(BS_POINCARE_TOLERANCE / m1) / rate;
			return;
		}
	}
	out->cls = BS_RESPONSE_IRREGULAR;
}
