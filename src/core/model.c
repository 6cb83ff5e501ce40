/*
 * model.c - ball positions, defect drop and the equations of motion
 * (MODEL.md eqs. 1, 4, 5, 6, 7).
 */
#include "bearingsim/model.h"

#include <math.h>

void bs_model_init(bs_model *m, const bs_scenario *sc, const bs_derived *d)
{
	m->balls = sc->bearing.balls;
	m->stiffness = d->stiffness;
	m->damping = sc->bearing.damping;
	m->inv_mass = 1 / sc->load.mass;
	m->load = sc->load.radial;
	m->clearance = sc->bearing.clearance;
	m->omega_cage = d->omega_cage;
	m->shape = d->dmax > 0 ? sc->defect.shape : BS_DEFECT_NONE;
	m->drop = d->dmax;
	m->alpha = fmod(sc->defect.angle, 2 * M_PI);
	if (m->alpha < 0)
		m->alpha += 2 * M_PI;
	m->half_span = d->defect_span / 2;
	/* In-defect test |sin(theta - alpha)| <= sin(half span): precise for small spans. */
	m->sin_half_span = sin(m->half_span);
	m->inv_pitch = m->balls / (2 * M_PI);
	m->reach = (int)ceil(m->half_span * m->inv_pitch) + 1;
	m->cos_alpha = cos(m->alpha);
	m->sin_alpha = sin(m->alpha);
	for (int i = 0; i < m->balls; i++) {
		double phi = 2 * M_PI * i / m->balls;
		m->ball_cos[i] = cos(phi);
		m->ball_sin[i] = sin(phi);
	}
}

void bs_model_balls_from(const bs_model *m, double t, double cc, double cs, bs_balls *b)
{
	b->t = t;
	for (int i = 0; i < m->balls; i++) {
		b->c[i] = cc * m->ball_cos[i] - cs * m->ball_sin[i];
		b->s[i] = cs * m->ball_cos[i] + cc * m->ball_sin[i];
	}
	b->in_defect = 0;
	if (m->shape == BS_DEFECT_NONE)
		return;
	/* Only the balls nearest the defect centre can be in it: with a span
	 * below the ball pitch that is one ball, at most two. */
	double q = (m->alpha - m->omega_cage * t) * m->inv_pitch;
	double rel = q - m->balls * floor(q / m->balls); /* in [0, Z) */
	int near = (int)rel + m->balls; /* the ball just behind the centre, + Z */
	for (int k = near - m->reach + 1; k <= near + m->reach; k++) {
		int i = k % m->balls;
		double c = b->c[i], s = b->s[i];
		double along = c * m->cos_alpha + s * m->sin_alpha;  /* cos(theta - alpha) */
		double across = s * m->cos_alpha - c * m->sin_alpha; /* sin(theta - alpha) */
		if (along > 0 && fabs(across) <= m->sin_half_span)
			b->in_defect |= (uint64_t)1 << i;
	}
}

void bs_model_balls(const bs_model *m, double t, bs_balls *b)
{
	double phase = m->omega_cage * t;
	bs_model_balls_from(m, t, cos(phase), sin(phase), b);
}

/* Eq. (4) for a ball at offset u = theta - alpha (rad) from the defect centre. */
static double drop_at(const bs_model *m, double u)
{
	switch (m->shape) {
	case BS_DEFECT_RECTANGULAR:
		return m->drop;
	case BS_DEFECT_HALFSINE:
		/* sin(pi (u + hs) / (2 hs)) == cos(pi u / (2 hs)) */
		return m->drop * cos(M_PI * u / (2 * m->half_span));
	default:
		return 0;
	}
}

double bs_model_drop(const bs_model *m, double theta)
{
	return drop_at(m, remainder(theta - m->alpha, 2 * M_PI));
}

int bs_model_deriv(const bs_model *m, const bs_balls *b, uint64_t membership,
		   const double s[4], double ds[4])
{
	uint64_t in = membership == BS_MEMBERSHIP_BY_TIME ? b->in_defect : membership;
	double x = s[0], y = s[1], fx = 0, fy = 0;
	int contacts = 0;
	for (int i = 0; i < m->balls; i++) {
		double c = b->c[i], sn = b->s[i];
		double delta = x * c + y * sn - m->clearance; /* eq. (5) */
		if (in & ((uint64_t)1 << i)) {
			double u = m->shape == BS_DEFECT_HALFSINE
					   ? atan2(sn * m->cos_alpha - c * m->sin_alpha,
						   c * m->cos_alpha + sn * m->sin_alpha)
					   : 0;
			delta -= drop_at(m, u);
		}
		if (delta > 0) { /* eq. (6): a ball out of contact carries nothing */
			double f = m->stiffness * delta * sqrt(delta);
			fx += f * c;
			fy += f * sn;
			contacts++;
		}
	}
	ds[0] = s[2];
	ds[1] = s[3];
	ds[2] = (-m->damping * s[2] - fx) * m->inv_mass;
	ds[3] = (-m->load - m->damping * s[3] - fy) * m->inv_mass;
	return contacts;
}

int bs_model_eval(const bs_model *m, double t, const double s[4], double ds[4])
{
	bs_balls b;
	bs_model_balls(m, t, &b);
	return bs_model_deriv(m, &b, BS_MEMBERSHIP_BY_TIME, s, ds);
}

double bs_model_next_edge(const bs_model *m, double t, double guard)
{
	if (m->shape == BS_DEFECT_NONE)
		return INFINITY;
	/* Ball i sits at 2 pi i/Z + wc t, so every ball crosses an edge e when
	 * wc t = e (mod P), P = 2 pi / Z: the edges form two arithmetic series. */
	double pitch = 2 * M_PI / m->balls;
	double phase = m->omega_cage * (t + guard);
	double edges[2] = { m->alpha - m->half_span, m->alpha + m->half_span };
	double best = INFINITY;
	for (int k = 0; k < 2; k++) {
		double e0 = fmod(edges[k], pitch);
		if (e0 < 0)
			e0 += pitch;
		double j = floor((phase - e0) / pitch) + 1;
		double te = (e0 + j * pitch) / m->omega_cage;
		if (te <= t + guard)
			te = (e0 + (j + 1) * pitch) / m->omega_cage;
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
