/*
 * contact.c - the share of the analysis window in which any ball touches
 * (caveats.h), the test behind no_contact.
 *
 * Its definition is bs_model_eval at every sample: the ball tables from the
 * cage angle (a sine and cosine each), the drops, the contact test.  That
 * cost as much as a quarter of the paper case, so when every defect sits
 * still on the outer race and the cage turns at a constant rate, the ball
 * angles follow by rotation from a sine and cosine taken afresh every
 * BS_CONTACT_RESYNC samples, and the drops are not needed: a drop only
 * deepens the gap, so a ball away from every defect that touches decides,
 * and no ball touching before any drop decides the other way.  Only a
 * sample where neither holds with a margin far above the rotation's
 * round-off (about 1e-20 m here against a margin of 1e-15 m) is evaluated in
 * full, so the count is the definition's.
 */
#include "bearingsim/caveats.h"

#include <math.h>

#include "bearingsim/model.h"
#include "bearingsim/scenario.h"
#include "bearingsim/trace.h"

#define BS_CONTACT_RESYNC 256

/* bs_model_eval's contact test at sample k, in full. */
static int touches_exactly(const bs_model *m, const bs_trace *tr, size_t k)
{
	double s[4] = { tr->x[k], tr->y[k], tr->vx[k], tr->vy[k] }, ds[4];
	return bs_model_eval(m, bs_trace_time(tr, k), s, ds) > 0;
}

/* 1 when the rotation shortcut gives the definition's answer for m. */
static int shortcut_applies(const bs_model *m)
{
	if (m->slip)
		return 0;
	for (int k = 0; k < m->n_defects; k++)
		if (m->def[k].location != BS_LOCATION_OUTER || m->def[k].omega_defect != 0 ||
		    m->def[k].drop < 0)
			return 0;
	return 1;
}

double bs_contact_fraction(const bs_scenario *sc, const bs_derived *d, const bs_trace *tr)
{
	if (tr->n == 0)
		return 0;
	bs_model m;
	bs_model_init(&m, sc, d);
	size_t touching = 0;
	if (!shortcut_applies(&m)) {
		for (size_t k = 0; k < tr->n; k++)
			touching += touches_exactly(&m, tr, k);
		return (double)touching / (double)tr->n;
	}
	/* A ball is near defect k when cos(ball - centre) exceeds this: twice
	 * the half span and a milliradian, well outside membership's test. */
	double near_cos[BS_MAX_DEFECTS];
	for (int k = 0; k < m.n_defects; k++)
		near_cos[k] = cos(fmin(M_PI, 2 * m.def[k].half_span + 1e-3));
	double step = m.omega_cage / tr->fs, rc = cos(step), rs = sin(step);
	double cc = 0, cs = 0;
	int hint = 0;
	for (size_t k = 0; k < tr->n; k++) {
		if (k % BS_CONTACT_RESYNC == 0) {
			double cage = bs_model_cage_angle(&m, bs_trace_time(tr, k));
			cc = cos(cage);
			cs = sin(cage);
		} else {
			double c = cc * rc - cs * rs;
			cs = cs * rc + cc * rs;
			cc = c;
		}
		double x = tr->x[k], y = tr->y[k];
		double margin = 1e-15 + 1e-12 * (fabs(x) + fabs(y));
		int far_touch = 0, maybe = 0;
		/* The ball that decided the last sample first: it mostly decides this one. */
		for (int r = 0; r < m.balls && !far_touch; r++) {
			int i = hint + r < m.balls ? hint + r : hint + r - m.balls;
			double c = cc * m.ball_cos[i] - cs * m.ball_sin[i];
			double s = cs * m.ball_cos[i] + cc * m.ball_sin[i];
			double gap = x * c + y * s - m.clearance; /* before any drop */
			if (gap < -margin)
				continue;
			int near = 0;
			for (int j = 0; j < m.n_defects; j++)
				near |= c * m.def[j].cos_alpha + s * m.def[j].sin_alpha > near_cos[j];
			if (gap > margin && !near) {
				far_touch = 1;
				hint = i;
			} else {
				maybe = 1;
			}
		}
		if (far_touch)
			touching++;
		else if (maybe)
			touching += touches_exactly(&m, tr, k);
	}
	return (double)touching / (double)tr->n;
}
