/*
 * rk4.c - the classic fourth-order Runge-Kutta steppers.
 *
 * "rk4" is the paper's scheme: a fixed step on the grid n*h, the defect
 * membership of each ball decided at every stage time, so a step may cross a
 * defect edge (which is why its results are not converged, MODEL.md).
 * "rk4-aligned" keeps the grid but splits any step that contains a defect
 * edge so that the edge is a step end, and fixes the membership for the whole
 * step: the integrand is then smooth inside every step and RK4 keeps its
 * fourth order.  Ball positions at a step's three distinct times (t, t+h/2,
 * t+h) are computed once and shared by its stages.
 */
#include "sim_internal.h"

#include <math.h>

/*
 * Exact cage angles are recomputed every this many grid steps; in between,
 * the angle advances by rotating with the precomputed half-step rotation,
 * which replaces two sincos calls per step by eight multiplications.  The
 * round-off drift over one period stays below 1e-14 rad.
 */
#define RESYNC_STEPS 64

/*
 * Ball tables at the middle and end of [t0, t1].  On a full grid step the
 * cage angle of ball 1 (which sits at the cage angle itself) is rotated on
 * from b0; otherwise, and every RESYNC_STEPS, it is computed exactly.
 */
static void stage_balls(struct bs_sim *sim, double t0, double t1, int grid_step)
{
	const bs_model *m = &sim->m;
	if (grid_step && sim->n % RESYNC_STEPS != 0 && sim->b0->t == t0) {
		double ch = sim->rot_half[0], sh = sim->rot_half[1];
		double c0 = sim->b0->c[0], s0 = sim->b0->s[0];
		double cm = c0 * ch - s0 * sh, sm = s0 * ch + c0 * sh;
		bs_model_balls_from(m, 0.5 * (t0 + t1), cm, sm, sim->bm);
		bs_model_balls_from(m, t1, cm * ch - sm * sh, sm * ch + cm * sh, sim->b1);
		return;
	}
	bs_model_balls(m, 0.5 * (t0 + t1), sim->bm);
	bs_model_balls(m, t1, sim->b1);
}

/* Stages 2-4 of RK4 from (t0, s0) with k1 given, on the tables bm and b1. */
static void rk4_stages(struct bs_sim *sim, double t0, double t1, uint64_t mask,
		       const double s0[4], const double k1[4], double s1[4])
{
	const bs_model *m = &sim->m;
	double h = t1 - t0, y[4], k2[4], k3[4], k4[4];
	for (int j = 0; j < 4; j++)
		y[j] = s0[j] + h / 2 * k1[j];
	bs_model_deriv(m, sim->bm, mask, y, k2);
	for (int j = 0; j < 4; j++)
		y[j] = s0[j] + h / 2 * k2[j];
	bs_model_deriv(m, sim->bm, mask, y, k3);
	for (int j = 0; j < 4; j++)
		y[j] = s0[j] + h * k3[j];
	bs_model_deriv(m, sim->b1, mask, y, k4);
	for (int j = 0; j < 4; j++)
		s1[j] = s0[j] + h / 6 * (k1[j] + 2 * (k2[j] + k3[j]) + k4[j]);
	sim->stats.evaluations += 3;
}

/* Balls at the current time, reusing the end-of-step table when it matches. */
static const bs_balls *balls_now(struct bs_sim *sim)
{
	bs_balls *old = sim->b0;
	sim->b0 = sim->b1; /* the last step's end is this step's start */
	sim->b1 = old;
	if (sim->b0->t != sim->t)
		bs_model_balls(&sim->m, sim->t, sim->b0);
	return sim->b0;
}

static void finish_step(struct bs_sim *sim, double t1, const double s1[4], uint64_t mask)
{
	bs_step *st = &sim->last;
	st->t1 = t1;
	for (int j = 0; j < 4; j++)
		st->s1[j] = s1[j];
	bs_model_deriv(&sim->m, sim->b1, mask, s1, st->f1);
	sim->stats.evaluations++;
	sim->t = t1;
	for (int j = 0; j < 4; j++) {
		sim->s[j] = s1[j];
		sim->f[j] = st->f1[j];
	}
	sim->f_mask = mask;
	sim->f_valid = 1;
	sim->stats.steps++;
}

static void note_step_size(bs_solver_stats *st, double h)
{
	if (st->step_min == 0 || h < st->step_min)
		st->step_min = h;
	if (h > st->step_max)
		st->step_max = h;
}

int bs_sim_step_rk4(struct bs_sim *sim, bs_error *err)
{
	(void)err;
	bs_step *st = &sim->last;
	const bs_balls *b0 = balls_now(sim);
	double t0 = sim->t, t1 = bs_sim_grid_time(sim, sim->n + 1);
	st->t0 = t0;
	st->dense = NULL;
	for (int j = 0; j < 4; j++)
		st->s0[j] = sim->s[j];
	if (!sim->f_valid) {
		bs_model_deriv(&sim->m, b0, BS_MEMBERSHIP_BY_TIME, st->s0, sim->f);
		sim->stats.evaluations++;
	}
	for (int j = 0; j < 4; j++)
		st->f0[j] = sim->f[j];
	double s1[4];
	stage_balls(sim, t0, t1, sim->n + 1 < sim->n_grid);
	rk4_stages(sim, t0, t1, BS_MEMBERSHIP_BY_TIME, st->s0, st->f0, s1);
	finish_step(sim, t1, s1, BS_MEMBERSHIP_BY_TIME);
	st->f1_by_time = 1;
	sim->n++;
	if (sim->n < sim->n_grid)
		note_step_size(&sim->stats, t1 - t0);
	return BS_OK;
}

int bs_sim_step_rk4_aligned(struct bs_sim *sim, bs_error *err)
{
	(void)err;
	bs_step *st = &sim->last;
	double t0 = sim->t, tg = bs_sim_grid_time(sim, sim->n + 1);
	double guard = 1e-9 * sim->h;
	double te = bs_model_next_edge(&sim->m, t0, guard);
	double t1;
	int on_edge;
	if (te < tg - guard) { /* an edge inside the grid step: stop on it */
		t1 = te;
		on_edge = 1;
	} else {               /* the grid point, which may itself be an edge */
		t1 = tg;
		on_edge = te <= tg + guard;
	}
	if (!sim->mask_valid) {
		sim->mask = bs_model_membership(&sim->m, t0, t1);
		sim->mask_valid = 1;
	}
	const bs_balls *b0 = balls_now(sim);
	st->t0 = t0;
	st->dense = NULL;
	for (int j = 0; j < 4; j++)
		st->s0[j] = sim->s[j];
	if (!sim->f_valid || sim->f_mask != sim->mask) {
		bs_model_deriv(&sim->m, b0, sim->mask, st->s0, sim->f);
		sim->stats.evaluations++;
	}
	for (int j = 0; j < 4; j++)
		st->f0[j] = sim->f[j];
	double s1[4];
	stage_balls(sim, t0, t1, t1 == tg && t0 == bs_sim_grid_time(sim, sim->n) &&
				 sim->n + 1 < sim->n_grid);
	rk4_stages(sim, t0, t1, sim->mask, st->s0, st->f0, s1);
	finish_step(sim, t1, s1, sim->mask);
	/* At an edge the by-time membership at t1 is ambiguous: let the
	 * sampler evaluate it afresh; inside an interval it equals the mask. */
	st->f1_by_time = !on_edge;
	if (on_edge) {
		sim->mask_valid = 0;
		sim->stats.edges++;
	}
	if (t1 == tg) {
		sim->n++;
		if (!on_edge && t0 == bs_sim_grid_time(sim, sim->n - 1) && sim->n < sim->n_grid)
			note_step_size(&sim->stats, t1 - t0);
	}
	return BS_OK;
}
