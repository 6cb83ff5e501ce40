/*
 * model.c - ball positions, defect drop and the equations of motion
 * (doc/model.md eqs. 1, 4, 5, 6, 7).
 */
#include "model_deriv.h"

#include <math.h>
#include <string.h>

/* The model of one defect from its dimensions; false when it has none. */
static int defect_init(bs_model_defect *df, const bs_model *m, const bs_defect *src,
		       const bs_defect_dims *dd, const bs_derived *d)
{
	if (src->shape == BS_DEFECT_NONE || !(dd->dmax > 0 || dd->dmax_inner_race > 0))
		return 0;
	df->shape = src->shape;
	df->location = src->location;
	df->drop = dd->dmax;
	df->drop_inner_race = dd->dmax_inner_race;
	df->omega_defect = df->location == BS_LOCATION_INNER ? d->omega_shaft : 0;
	df->alpha = fmod(src->angle, 2 * M_PI);
	if (df->alpha < 0)
		df->alpha += 2 * M_PI;
	df->half_span = dd->span / 2;
	/* In-defect test |sin(theta - alpha)| <= sin(half span): precise for small spans. */
	df->sin_half_span = sin(df->half_span);
	/* Balls whose offset from the centre can be within the half span: the
	 * one just behind and the one just ahead, and more for wide defects. */
	df->reach = (int)floor(df->half_span * m->inv_pitch + 1e-9);
	df->cos_alpha = cos(df->alpha);
	df->sin_alpha = sin(df->alpha);
	/* Edges: rate * t + offset = phase (mod pitch).  Outer race: every
	 * ball crosses alpha -/+ hs when theta0 + omega_c t does (mod the ball
	 * pitch).  Inner race: the ball's angle relative to the defect,
	 * theta0 + (omega_c - omega_s) t, so (omega_s - omega_c) t - theta0 =
	 * -(alpha -/+ hs).  Ball: its spin angle alpha + omega_spin t meets a
	 * race every half turn, wherever the cage has put the ball. */
	if (df->location == BS_LOCATION_BALL) {
		df->edge_rate = m->omega_spin;
		df->edge_offset = 0;
		df->edge_pitch = M_PI;
		df->edge_phase[0] = -df->half_span - df->alpha;
		df->edge_phase[1] = df->half_span - df->alpha;
	} else if (df->location == BS_LOCATION_INNER) {
		df->edge_rate = df->omega_defect - m->omega_cage;
		df->edge_offset = -m->cage0;
		df->edge_pitch = 2 * M_PI / m->balls;
		df->edge_phase[0] = -(df->alpha - df->half_span);
		df->edge_phase[1] = -(df->alpha + df->half_span);
	} else {
		df->edge_rate = m->omega_cage;
		df->edge_offset = m->cage0;
		df->edge_pitch = 2 * M_PI / m->balls;
		df->edge_phase[0] = df->alpha - df->half_span;
		df->edge_phase[1] = df->alpha + df->half_span;
	}
	return 1;
}

void bs_model_init(bs_model *m, const bs_scenario *sc, const bs_derived *d)
{
	m->balls = sc->bearing.balls;
	m->stiffness = d->stiffness;
	m->damping = sc->bearing.damping;
	m->inv_mass = 1 / sc->load.mass;
	m->stiffness_per_mass = d->stiffness / sc->load.mass;
	m->load = sc->load.radial;
	m->clearance = sc->bearing.clearance;
	m->omega_cage = d->omega_cage;
	m->cage0 = sc->initial.cage;
	m->omega_spin = d->omega_spin;
	m->inv_pitch = m->balls / (2 * M_PI);
	m->inv_balls = 1.0 / m->balls;
	m->lanes = (m->balls + 1) & ~1;
	m->slip = NULL;
	/* The first defect's dimensions are the derived ones; the others'
	 * come from the same geometry.  Defects without a drop are left out. */
	bs_defect_dims first = {
		.span = d->defect_span, .dmax = d->dmax, .dmax_inner_race = d->dmax_inner_race,
	};
	m->n_defects = defect_init(&m->def[0], m, &sc->defect, &first, d);
	for (int k = 0; k < sc->n_more_defects && k < BS_MAX_DEFECTS - 1; k++) {
		bs_defect_dims dd;
		bs_defect_dimensions(&sc->bearing, &sc->more_defects[k], &dd);
		m->n_defects += defect_init(&m->def[m->n_defects], m, &sc->more_defects[k], &dd, d);
	}
	memset(m->ball_cos, 0, sizeof m->ball_cos);
	memset(m->ball_sin, 0, sizeof m->ball_sin);
	for (int i = 0; i < m->balls; i++) {
		double phi = 2 * M_PI * i / m->balls;
		m->ball_cos[i] = cos(phi);
		m->ball_sin[i] = sin(phi);
	}
}

/* Eq. (4) for a ball at offset u = theta - alpha (rad) from the defect centre. */
static double drop_at(const bs_model_defect *df, double u)
{
	switch (df->shape) {
	case BS_DEFECT_RECTANGULAR:
		return df->drop;
	case BS_DEFECT_HALFSINE:
		/* sin(pi (u + hs) / (2 hs)) == cos(pi u / (2 hs)) */
		return df->drop * cos(M_PI * u / (2 * df->half_span));
	default:
		return 0;
	}
}

/* Drop of the ball at (c, s), from its offset to the defect centre at
 * (ca, sa) (cos, sin of the centre's angle). */
static double drop_of(const bs_model_defect *df, double ca, double sa, double c, double s)
{
	if (df->shape != BS_DEFECT_HALFSINE)
		return drop_at(df, 0);
	return drop_at(df, atan2(s * ca - c * sa, c * ca + s * sa));
}

/*
 * A defect on ball 1: its spin angle psi = alpha + omega_spin t faces the
 * outer race at psi = 0 and the inner race at psi = pi (mod 2 pi), so it
 * strikes a race twice per spin period (2 x BSF).  The cage carries the
 * ball through the load zone, which sets how hard each strike is.
 */
static void ball_defect(const bs_model *m, const bs_model_defect *df, int k, double t,
			bs_balls *b)
{
	double psi = df->alpha + m->omega_spin * t;
	double u = remainder(psi, M_PI); /* offset from the race-facing direction */
	int facing_inner = fabs(remainder(psi, 2 * M_PI)) > M_PI / 2;
	double peak = facing_inner ? df->drop_inner_race : df->drop;
	b->drop[k][0] = df->shape == BS_DEFECT_HALFSINE
				? peak * cos(M_PI * u / (2 * df->half_span)) : peak;
	uint64_t bit = (uint64_t)1 << (k * m->balls);
	b->drop_known |= bit;
	if (fabs(u) <= df->half_span)
		b->in_defect |= bit;
}

/* Membership and drops of race defect k (number k of the model's) at t. */
static void race_defect(const bs_model *m, const bs_model_defect *df, int k, double t,
			double cage, bs_balls *b)
{
	/* The defect centre: fixed on the outer race, turning with the shaft
	 * on the inner race. */
	double alpha = df->alpha;
	double ca = df->cos_alpha, sa = df->sin_alpha;
	if (df->omega_defect != 0) {
		alpha += df->omega_defect * t;
		ca = cos(alpha);
		sa = sin(alpha);
		b->defect_c[k] = ca;
		b->defect_s[k] = sa;
	}
	/* Only the balls nearest the defect centre can be in it: with a span
	 * below the ball pitch that is one ball, at most two. */
	double q = (alpha - cage) * m->inv_pitch; /* centre, in ball pitches */
	long turns = (long)(q * m->inv_balls);
	if (q < (double)turns * m->balls)
		turns--;
	/* The ball just behind the centre, + Z so that the loop below stays positive. */
	int near = (int)(q - (double)turns * m->balls) + m->balls;
	/* Drops are kept for balls a hair outside too: an edge-aligned step
	 * that ends on an edge counts its ball in, whatever round-off says. */
	double reach_known = df->sin_half_span * (1 + 1e-6) + 1e-12;
	int shift = k * m->balls;
	for (int j = near - df->reach; j <= near + 1 + df->reach; j++) {
		int i = j; /* j mod Z without a division: j lies in [0, 3Z) */
		while (i >= m->balls)
			i -= m->balls;
		double c = b->c[i], s = b->s[i];
		double along = c * ca + s * sa;        /* cos(theta - alpha) */
		double across = fabs(s * ca - c * sa); /* |sin(theta - alpha)| */
		if (along <= 0 || across > reach_known)
			continue;
		uint64_t bit = (uint64_t)1 << (shift + i);
		b->drop[k][i] = drop_of(df, ca, sa, c, s);
		b->drop_known |= bit;
		if (across <= df->sin_half_span)
			b->in_defect |= bit;
	}
}

static size_t slip_segment(const bs_slip_schedule *sl, double t)
{
	if (!(t > 0))
		return 0;
	double k = floor(t / sl->seg);
	return k >= (double)(sl->n - 1) ? sl->n - 1 : (size_t)k;
}

double bs_model_cage_angle(const bs_model *m, double t)
{
	const bs_slip_schedule *sl = m->slip;
	if (!sl)
		return m->cage0 + m->omega_cage * t;
	size_t k = slip_segment(sl, t);
	return sl->phase[k] + sl->omega[k] * (t - (double)k * sl->seg);
}

void bs_model_balls_rotate(const bs_model *m, double t, double cc, double cs, bs_balls *b)
{
	b->t = t;
#ifdef __SSE2__
	__m128d vc = _mm_set1_pd(cc), vs = _mm_set1_pd(cs);
	__m128d km = _mm_set1_pd(m->stiffness_per_mass);
	for (int p = 0; p < m->lanes; p += 2) {
		__m128d bc = _mm_load_pd(m->ball_cos + p), bsn = _mm_load_pd(m->ball_sin + p);
		__m128d c = _mm_sub_pd(_mm_mul_pd(vc, bc), _mm_mul_pd(vs, bsn));
		__m128d sn = _mm_add_pd(_mm_mul_pd(vs, bc), _mm_mul_pd(vc, bsn));
		_mm_store_pd(b->c + p, c);
		_mm_store_pd(b->s + p, sn);
		_mm_store_pd(b->kc + p, _mm_mul_pd(km, c));
		_mm_store_pd(b->ks + p, _mm_mul_pd(km, sn));
	}
#else
	for (int i = 0; i < m->lanes; i++) {
		b->c[i] = cc * m->ball_cos[i] - cs * m->ball_sin[i];
		b->s[i] = cs * m->ball_cos[i] + cc * m->ball_sin[i];
		b->kc[i] = m->stiffness_per_mass * b->c[i];
		b->ks[i] = m->stiffness_per_mass * b->s[i];
	}
#endif
	b->in_defect = 0;
	b->drop_known = 0;
	for (int k = 0; k < m->n_defects; k++) {
		b->defect_c[k] = m->def[k].cos_alpha;
		b->defect_s[k] = m->def[k].sin_alpha;
	}
}

/*
 * Ball membership from the closed form.  Ball i sits at 2 pi i / Z + cage,
 * so the ball nearest an outer-race defect centre alpha is (alpha - cage)
 * Z / (2 pi) pitches from a whole number of pitches.  When, for every
 * defect, that distance exceeds the widest angle the table's own test
 * could accept (asin of its reach, plus a margin far above the round-off
 * of the tables: 1e-9 rad against 1e-13), no ball is in or next to a
 * defect and the table's defect tests would set nothing: the rotation
 * alone gives the same table.  Otherwise (and for inner-race, ball and
 * wide defects) the full table is made.
 */
void bs_model_shortcut_init(const bs_model *m, bs_model_shortcut *sc)
{
	sc->usable = m->n_defects > 0;
	for (int k = 0; k < m->n_defects; k++) {
		const bs_model_defect *df = &m->def[k];
		/* The loosest test in race_defect: "drop known", a hair outside. */
		double reach = df->sin_half_span * (1 + 1e-6) + 1e-12;
		if (df->location != BS_LOCATION_OUTER || df->omega_defect != 0 || df->reach != 0 ||
		    !(reach < 0.5)) {
			sc->usable = 0;
			return;
		}
		sc->limit[k] = (asin(reach) + 1e-9) * m->inv_pitch;
	}
}

void bs_model_balls_from(const bs_model *m, double t, double cage, double cc, double cs,
			 bs_balls *b)
{
	bs_model_balls_rotate(m, t, cc, cs, b);
	for (int k = 0; k < m->n_defects; k++) {
		const bs_model_defect *df = &m->def[k];
		if (df->location == BS_LOCATION_BALL)
			ball_defect(m, df, k, t, b);
		else
			race_defect(m, df, k, t, cage, b);
	}
}

void bs_model_balls(const bs_model *m, double t, bs_balls *b)
{
	double phase = bs_model_cage_angle(m, t);
	bs_model_balls_from(m, t, phase, cos(phase), sin(phase), b);
}

double bs_model_drop(const bs_model *m, double theta)
{
	if (m->n_defects == 0)
		return 0;
	return drop_at(&m->def[0], remainder(theta - m->def[0].alpha, 2 * M_PI));
}

/* Drop of ball i in defect k of table b, computed afresh if not kept. */
static double defect_drop(const bs_model *m, const bs_balls *b, int k, int i)
{
	if (b->drop_known & ((uint64_t)1 << (k * m->balls + i)))
		return b->drop[k][i];
	return drop_of(&m->def[k], b->defect_c[k], b->defect_s[k], b->c[i], b->s[i]);
}

double bs_model_table_drop(const bs_model *m, const bs_balls *b, uint64_t in, int i)
{
	if (m->n_defects == 1)
		return defect_drop(m, b, 0, i);
	double sum = 0;
	for (int k = 0; k < m->n_defects; k++)
		if (in & ((uint64_t)1 << (k * m->balls + i)))
			sum += defect_drop(m, b, k, i);
	return sum;
}

uint64_t bs_model_balls_in(const bs_model *m, uint64_t in)
{
	uint64_t all = 0, ball_bits = ((uint64_t)1 << m->balls) - 1;
	for (int k = 0; k < m->n_defects; k++)
		all |= (in >> (k * m->balls)) & ball_bits;
	return all;
}

static void accelerations(const bs_model *m, const double s[4], double fx, double fy,
			  double ds[4])
{
	ds[0] = s[2];
	ds[1] = s[3];
	ds[2] = (-m->damping * s[2] - fx) * m->inv_mass;
	ds[3] = (-m->load - m->damping * s[3] - fy) * m->inv_mass;
}

int bs_model_deriv_reference(const bs_model *m, const bs_balls *b, uint64_t membership,
			     const double s[4], double ds[4])
{
	uint64_t per = membership == BS_MEMBERSHIP_BY_TIME ? b->in_defect : membership;
	uint64_t in = m->n_defects > 1 ? bs_model_balls_in(m, per) : per;
	double x = s[0], y = s[1], fx = 0, fy = 0;
	int contacts = 0;
	for (int i = 0; i < m->balls; i++) {
		double c = b->c[i], sn = b->s[i];
		double delta = x * c + y * sn - m->clearance; /* eq. (5) */
		if (in & ((uint64_t)1 << i))
			delta -= bs_model_table_drop(m, b, per, i);
		if (delta > 0) { /* eq. (6): a ball out of contact carries nothing */
			double f = m->stiffness * delta * sqrt(delta);
			fx += f * c;
			fy += f * sn;
			contacts++;
		}
	}
	accelerations(m, s, fx, fy, ds);
	return contacts;
}

int bs_model_deriv(const bs_model *m, const bs_balls *b, uint64_t membership,
		   const double s[4], double ds[4])
{
	return bs_model_deriv_inline(m, b, membership, s, ds);
}

int bs_model_eval(const bs_model *m, double t, const double s[4], double ds[4])
{
	bs_balls b;
	bs_model_balls(m, t, &b);
	return bs_model_deriv(m, &b, BS_MEMBERSHIP_BY_TIME, s, ds);
}

/*
 * With slip the angles are linear only within a segment: the next edge of
 * defect df on the current segment's law (segment k, cage speed w, cage
 * angle cage at ts).
 */
static double next_edge_slip(const bs_model *m, const bs_model_defect *df, double ts,
			     double w, double cage)
{
	double rate, rho; /* the edge phase variable at ts and its rate */
	if (df->location == BS_LOCATION_BALL) {
		rate = m->omega_spin;
		rho = m->omega_spin * ts;
	} else if (df->location == BS_LOCATION_INNER) {
		rate = df->omega_defect - w;
		rho = df->omega_defect * ts - cage;
	} else {
		rate = w;
		rho = cage;
	}
	double best = INFINITY, pitch = df->edge_pitch;
	for (int e = 0; e < 2; e++) {
		double e0 = fmod(df->edge_phase[e], pitch);
		if (e0 < 0)
			e0 += pitch;
		double target = e0 + (floor((rho - e0) / pitch) + 1) * pitch;
		double te = ts + (target - rho) / rate;
		if (te <= ts)
			te = ts + (target + pitch - rho) / rate;
		best = fmin(best, te);
	}
	return best;
}

/* The next edge of defect df without slip: its angles are linear in t. */
static double next_edge_of(const bs_model_defect *df, double t, double guard)
{
	/* A ball and the defect meet where their relative angle, linear in t
	 * (eq. 1), crosses an edge: rate * t + offset = e (mod pitch) for the
	 * two edge phases e, two arithmetic series (see defect_init). */
	double pitch = df->edge_pitch;
	double phase = df->edge_rate * (t + guard) + df->edge_offset;
	double best = INFINITY;
	for (int k = 0; k < 2; k++) {
		double e0 = fmod(df->edge_phase[k], pitch);
		if (e0 < 0)
			e0 += pitch;
		double j = floor((phase - e0) / pitch) + 1;
		double te = (e0 + j * pitch - df->edge_offset) / df->edge_rate;
		if (te <= t + guard)
			te = (e0 + (j + 1) * pitch - df->edge_offset) / df->edge_rate;
		if (te < best)
			best = te;
	}
	return best;
}

double bs_model_next_edge(const bs_model *m, double t, double guard)
{
	double best = INFINITY;
	const bs_slip_schedule *sl = m->slip;
	if (sl) {
		/* The segment's end is an event too: the cage speed jumps there. */
		double ts = t + guard;
		size_t k = slip_segment(sl, ts);
		double w = sl->omega[k], cage = sl->phase[k] + w * (ts - (double)k * sl->seg);
		best = k + 1 < sl->n ? (double)(k + 1) * sl->seg : INFINITY;
		for (int d = 0; d < m->n_defects; d++)
			best = fmin(best, next_edge_slip(m, &m->def[d], ts, w, cage));
		return best;
	}
	for (int d = 0; d < m->n_defects; d++) {
		double te = next_edge_of(&m->def[d], t, guard);
		if (te < best)
			best = te;
	}
	return best;
}

uint64_t bs_model_membership(const bs_model *m, double t0, double t1)
{
	bs_balls b;
	bs_model_balls(m, 0.5 * (t0 + t1), &b);
	return b.in_defect;
}
