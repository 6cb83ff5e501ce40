/*
 * model_deriv.h - eq. (7) as an inline function (private to the core), so
 * that the bearing system's right-hand side (system_bearing.c) carries it in
 * its own body instead of a call per evaluation; bs_model_deriv (model.c)
 * is the same code out of line.
 */
#ifndef BS_MODEL_DERIV_H
#define BS_MODEL_DERIV_H

#include <math.h>

#include "bearingsim/model.h"

#ifdef __SSE2__
#include <emmintrin.h>
#endif

/* Drop (m) of ball i of table b under membership in (bits as in
 * bs_balls.in_defect): the sum over the defects it is in of the drop kept
 * in the table, or computed afresh. */
double bs_model_table_drop(const bs_model *m, const bs_balls *b, uint64_t in, int i);

/* bs_model_balls_from without the defect tests: the ball angles of the
 * cage at (cc, cs), no ball in any defect, the defect centres at t = 0.
 * Exactly what bs_model_balls_from gives when no ball is at a defect and
 * every defect is on the outer race (the fused rk4 kernel's shortcut). */
void bs_model_balls_rotate(const bs_model *m, double t, double cc, double cs, bs_balls *b);

/*
 * The closed-form membership shortcut of bs_model_balls_from (model.c
 * explains it): a table with no ball near an outer-race defect is the
 * rotation alone.  bs_model_balls_by and bs_model_balls_exact give the same
 * tables as bs_model_balls_from and bs_model_balls, bit for bit.
 */
typedef struct bs_model_shortcut {
	int usable;                      /* every defect on the outer race, narrow */
	double limit[BS_MAX_DEFECTS];    /* pitches: nearer than this, test in full */
} bs_model_shortcut;

void bs_model_shortcut_init(const bs_model *m, bs_model_shortcut *sc);

/* 1 when no ball can be within any defect's reach at this cage angle. */
static inline int bs_model_no_ball_near(const bs_model *m, const bs_model_shortcut *sc,
					double cage)
{
	for (int k = 0; k < m->n_defects; k++) {
		double q = (m->def[k].alpha - cage) * m->inv_pitch; /* centre, in ball pitches */
		double whole = (double)(long)q;
		double frac = q - (whole > q ? whole - 1 : whole);   /* in [0, 1) */
		if (frac < sc->limit[k] || 1 - frac < sc->limit[k])
			return 0;
	}
	return 1;
}

/* bs_model_balls_from, by the shortcut when it gives the same table. */
static inline void bs_model_balls_by(const bs_model *m, const bs_model_shortcut *sc, double t,
				     double cage, double cc, double cs, bs_balls *b)
{
	if (sc->usable && bs_model_no_ball_near(m, sc, cage))
		bs_model_balls_rotate(m, t, cc, cs, b);
	else
		bs_model_balls_from(m, t, cage, cc, cs, b);
}

/* bs_model_balls, by the shortcut when it gives the same table. */
static inline void bs_model_balls_exact(const bs_model *m, const bs_model_shortcut *sc, double t,
					bs_balls *b)
{
	double cage = bs_model_cage_angle(m, t);
	bs_model_balls_by(m, sc, t, cage, cos(cage), sin(cage), b);
}

/* The balls (bit i for ball i+1) that membership in puts in any defect. */
uint64_t bs_model_balls_in(const bs_model *m, uint64_t in);

/* See bs_model_deriv (model.h). */
static inline int bs_model_deriv_inline(const bs_model *m, const bs_balls *b,
					uint64_t membership, const double s[4],
					double ds[4])
{
#ifdef __SSE2__
	/* Balls in contact per pair of lanes, by movemask: 0, 1, 1, 2. */
	static const int pair_count[4] = { 0, 1, 1, 2 };
	uint64_t per = membership == BS_MEMBERSHIP_BY_TIME ? b->in_defect : membership;
	/* With several defects the bits are per ball and defect. */
	uint64_t in = m->n_defects > 1 ? bs_model_balls_in(m, per) : per;
	/* Eqs. (5)-(7) two balls at a time; the pad lane has c = s = 0.  The
	 * damping and load terms do not wait for the contact forces.  Values
	 * stay in registers: a vector reload of scalar stores would stall. */
	double base_x = -m->damping * m->inv_mass * s[2];
	double base_y = (-m->load - m->damping * s[3]) * m->inv_mass;
	__m128d x = _mm_set1_pd(s[0]), y = _mm_set1_pd(s[1]), zero = _mm_setzero_pd();
	__m128d gamma = _mm_set1_pd(m->clearance);
	__m128d ax0 = zero, ay0 = zero, ax1 = zero, ay1 = zero; /* two chains, even/odd pairs */
	int contacts = 0;
	for (int p = 0; p < m->lanes; p += 2) {
		__m128d off = gamma;
		if (in & ((uint64_t)3 << p)) { /* a ball of this pair is in the defect: rare */
			double d0 = in & ((uint64_t)1 << p) ? bs_model_table_drop(m, b, per, p) : 0;
			double d1 = in & ((uint64_t)2 << p) ? bs_model_table_drop(m, b, per, p + 1) : 0;
			off = _mm_add_pd(gamma, _mm_set_pd(d1, d0));
		}
		__m128d d = _mm_add_pd(_mm_mul_pd(x, _mm_load_pd(b->c + p)),
				       _mm_mul_pd(y, _mm_load_pd(b->s + p)));
		d = _mm_sub_pd(d, off);
		int touching = _mm_movemask_pd(_mm_cmpgt_pd(d, zero));
		if (!touching) /* most pairs: skip the square root */
			continue;
		contacts += pair_count[touching];
		d = _mm_max_pd(d, zero); /* a ball out of contact carries nothing */
		__m128d f = _mm_mul_pd(d, _mm_sqrt_pd(d)); /* delta^1.5; K/M is in kc, ks */
		__m128d fx = _mm_mul_pd(f, _mm_load_pd(b->kc + p));
		__m128d fy = _mm_mul_pd(f, _mm_load_pd(b->ks + p));
		if (p & 2) {
			ax1 = _mm_add_pd(ax1, fx);
			ay1 = _mm_add_pd(ay1, fy);
		} else {
			ax0 = _mm_add_pd(ax0, fx);
			ay0 = _mm_add_pd(ay0, fy);
		}
	}
	ax0 = _mm_add_pd(ax0, ax1);
	ay0 = _mm_add_pd(ay0, ay1);
	/* Horizontal sums, lane 0 + lane 1. */
	double fx_sum = _mm_cvtsd_f64(_mm_add_sd(ax0, _mm_unpackhi_pd(ax0, ax0)));
	double fy_sum = _mm_cvtsd_f64(_mm_add_sd(ay0, _mm_unpackhi_pd(ay0, ay0)));
	/* Pairs stored as vectors: the stepper reads them back as pairs, and
	 * a vector load of two scalar stores would wait for both to retire. */
	_mm_storeu_pd(ds, _mm_loadu_pd(s + 2));
	_mm_storeu_pd(ds + 2, _mm_set_pd(base_y - fy_sum, base_x - fx_sum));
	/* The pad lane (c = s = 0) touches only under preload: do not count it. */
	if (m->lanes > m->balls && -m->clearance > 0)
		contacts--;
	return contacts;
#else
	return bs_model_deriv_reference(m, b, membership, s, ds);
#endif
}

#endif /* BS_MODEL_DERIV_H */
