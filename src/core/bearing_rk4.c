/*
 * bearing_rk4.c - the fused fixed-step RK4 kernel of the bearing system
 * (bearing_rk4.h).  Each line mirrors the generic path it replaces, in the
 * same order of operations, so that every bit agrees: the tables as
 * system_bearing.c's begin_step and table_at make them, the stages as
 * rk4.c's rk4_stages, the bookkeeping as rk4_step, the check and the
 * samples as sim.c's bs_sim_advance and sample_step.
 */
#include "bearing_rk4.h"

#include <math.h>

#include "model_deriv.h"
#include "sim_internal.h"
#include "stepper_impl.h"

int bs_bearing_rk4_serves(const bs_sim *sim)
{
	return sim->st->type == &bs_stepper_rk4 && sim->sys.dim == BS_STATE_DIM &&
	       !sim->bearing.path.enabled;
}

const bs_balls *bs_bearing_rk4_kept_table(const bs_bearing_system *bs, double t)
{
	if (bs->bm->t == t)
		return bs->bm;
	if (bs->b1->t == t)
		return bs->b1;
	if (bs->b0->t == t)
		return bs->b0;
	int last = (bs->ring_next + BS_BEARING_RING - 1) % BS_BEARING_RING;
	int before = (last + BS_BEARING_RING - 1) % BS_BEARING_RING;
	if (bs->ring[last].t == t)
		return &bs->ring[last];
	if (bs->ring[before].t == t)
		return &bs->ring[before];
	return NULL;
}

void bs_bearing_rk4_step_tables(const bs_bearing_system *bs, long n, const bs_balls *b0,
				double tm, double t1, bs_balls *bm, bs_balls *b1)
{
	const bs_model *m = &bs->m;
	const bs_model_shortcut *sc = &bs->shortcut;
	if (n % BS_BEARING_RESYNC_STEPS == 0 || m->slip) {
		bs_model_balls_exact(m, sc, tm, bm);
		bs_model_balls_exact(m, sc, t1, b1);
		return;
	}
	double ch = bs->rot_half[0], sh = bs->rot_half[1];
	double c0 = b0->c[0], s0 = b0->s[0];
	double cm = c0 * ch - s0 * sh, sm = s0 * ch + c0 * sh;
	bs_model_balls_by(m, sc, tm, bs_model_cage_angle(m, tm), cm, sm, bm);
	bs_model_balls_by(m, sc, t1, bs_model_cage_angle(m, t1), cm * ch - sm * sh,
			  sm * ch + cm * sh, b1);
}

/* A sample strictly inside the step just taken (another sample rate):
 * the generic sampler's dense output and fresh evaluation, with the table
 * that table_at would give (the step's own at its middle, else exact). */
static void dense_sample(bs_sim *sim, double ts, double tm, const bs_balls *bm, double s[4],
			 double f[4])
{
	bs_stepper_dense(sim->st, ts, s);
	if (ts == tm)
		bs_model_deriv_inline(&sim->bearing.m, bm, BS_PIECE_BY_TIME, s, f);
	else
		sim->sys.rhs(sim->sys.ctx, ts, s, BS_PIECE_BY_TIME, f);
	sim->st->stats.evaluations++;
}

void bs_bearing_rk4_set_last(bs_step *ls, double t0, double t1, const double *s0, const double *f0,
		     const double *s1, const double *f1)
{
	ls->t0 = t0;
	ls->t1 = t1;
	for (int j = 0; j < 4; j++) {
		ls->s0[j] = s0[j];
		ls->f0[j] = f0[j];
		ls->s1[j] = s1[j];
		ls->f1[j] = f1[j];
	}
	ls->f1_by_time = 1;
	ls->on_event = 0;
}

__attribute__((flatten)) int bs_bearing_rk4_advance(bs_sim *sim, double stop, bs_error *err)
{
	bs_stepper *st = sim->st;
	bs_bearing_system *bs = &sim->bearing;
	const bs_model *m = &bs->m;
	if (!st->f_valid || st->f_piece != BS_PIECE_BY_TIME || !(st->t < stop) ||
	    st->n + 1 >= st->n_grid)
		return BS_OK;
	const bs_balls *kept = bs_bearing_rk4_kept_table(bs, st->t);
	if (!kept)
		return BS_OK;

	bs_balls tab[3];
	bs_balls *b0 = &tab[0], *bm = &tab[1], *b1 = &tab[2];
	*b0 = *kept;
	bs_trace *tr = &sim->tr;
	size_t k = sim->k;
	long n = st->n;
	double t0 = st->t, t_prev = t0;
	/* State and derivative at the step's start and end; swapped, not copied. */
	_Alignas(16) double sbuf[2][4], fbuf[2][4], y[4], k2[4], k3[4], k4[4];
	double *s0 = sbuf[0], *s1 = sbuf[1], *f0 = fbuf[0], *f1 = fbuf[1];
	for (int j = 0; j < 4; j++) {
		s0[j] = st->y[j];
		f0[j] = st->f[j];
	}
	int rc = BS_OK;
	while (t0 < stop && n + 1 < st->n_grid) {
		double t1 = bs_stepper_grid_time(st, n + 1);
		double h = t1 - t0, tm = 0.5 * (t0 + t1);
		bs_bearing_rk4_step_tables(bs, n, b0, tm, t1, bm, b1);
		for (int j = 0; j < 4; j++)
			y[j] = s0[j] + h / 2 * f0[j];
		bs_model_deriv_inline(m, bm, BS_PIECE_BY_TIME, y, k2);
		for (int j = 0; j < 4; j++)
			y[j] = s0[j] + h / 2 * k2[j];
		bs_model_deriv_inline(m, bm, BS_PIECE_BY_TIME, y, k3);
		for (int j = 0; j < 4; j++)
			y[j] = s0[j] + h * k3[j];
		bs_model_deriv_inline(m, b1, BS_PIECE_BY_TIME, y, k4);
		for (int j = 0; j < 4; j++)
			s1[j] = s0[j] + h / 6 * (f0[j] + 2 * (k2[j] + k3[j]) + k4[j]);
		bs_model_deriv_inline(m, b1, BS_PIECE_BY_TIME, s1, f1);
		st->stats.evaluations += 4;
		st->stats.steps++;
		n++;
		if (n < st->n_grid)
			bs_stepper_note_step(&st->stats, t1 - t0);
		if (bs_sim_diverged(s1))
			rc = bs_sim_diverged_error(t1, err);
		for (int last_set = 0; !rc && k < tr->n; k++) {
			double ts = tr->t0 + (double)k * sim->sample_dt;
			if (ts > t1 + sim->sample_tol)
				break;
			if (fabs(ts - t1) <= sim->sample_tol) {
				bs_sim_store_shaft(tr, k, s1, f1);
				continue;
			}
			_Alignas(16) double sd[4], fd[4];
			if (!last_set++)
				bs_bearing_rk4_set_last(&st->last, t0, t1, s0, f0, s1, f1);
			dense_sample(sim, ts, tm, bm, sd, fd);
			bs_sim_store_shaft(tr, k, sd, fd);
		}
		t_prev = t0;
		t0 = t1;
		double *sw = s0;
		s0 = s1;
		s1 = sw;
		sw = f0;
		f0 = f1;
		f1 = sw;
		bs_balls *spare = b0;
		b0 = b1;
		b1 = spare;
		if (rc)
			break;
	}
	if (n == st->n)
		return rc;
	/* Hand the state back as the generic stepper would have left it. */
	bs_bearing_rk4_set_last(&st->last, t_prev, t0, s1, f1, s0, f0);
	st->t = t0;
	st->n = n;
	for (int j = 0; j < 4; j++) {
		st->y[j] = s0[j];
		st->f[j] = f0[j];
	}
	st->f_piece = BS_PIECE_BY_TIME;
	st->f_valid = 1;
	*bs->b1 = *b0; /* the table at the new start, where table_at looks first */
	sim->k = k;
	return rc;
}
