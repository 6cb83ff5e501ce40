/*
 * sim.c - the step-wise simulation object: set-up, the advance loop, and the
 * sampler that turns steps into the uniform trace of the analysis window.
 */
#include "sim_internal.h"

#include "bearing_rk4.h"
#include "bearing_rk4_lanes.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* atol_m = 0 means rtol times this displacement (m). */
#define BS_SIM_AUTO_ATOL_SCALE 1e-5

bs_sim *bs_sim_new(const bs_scenario *sc, const bs_derived *d, bs_error *err)
{
	/* A library caller may hand over a scenario no front-end has checked:
	 * a zero step or a window past the end would size the trace wrongly. */
	if (bs_scenario_validate(sc, err) != BS_OK)
		return NULL;
	const bs_stepper_type *type = bs_stepper_for_method(sc->solver.method);
	if (!type) {
		bs_error_set(err, BS_ERR_INVALID, "solver.method", "unknown solver method %d",
			     sc->solver.method);
		return NULL;
	}
	bs_sim *sim = calloc(1, sizeof *sim);
	if (!sim) {
		bs_error_set(err, BS_ERR_NOMEM, "", "cannot allocate the simulation");
		return NULL;
	}
	sim->sc = *sc;
	sim->d = *d;
	if (bs_bearing_system_init(&sim->bearing, sc, d, sc->solver.step, &sim->sys, err)) {
		free(sim);
		return NULL;
	}

	double fs = bs_scenario_sample_rate(sc);
	size_t n = bs_scenario_window_samples(sc);
	if (bs_trace_init(&sim->tr, n, sc->analysis.window_start, fs) ||
	    (sc->path.enabled && bs_trace_add_path(&sim->tr))) {
		bs_trace_done(&sim->tr);
		bs_bearing_system_done(&sim->bearing);
		free(sim);
		bs_error_set(err, BS_ERR_NOMEM, "analysis.sample_rate_hz",
			     "cannot allocate a trace of %zu samples", n);
		return NULL;
	}
	sim->sample_tol = 1e-9 * fmin(sc->solver.step, 1 / fs);
	sim->sample_dt = 1 / fs;

	/* atol_m = 0: follow rtol, as for a 10 um displacement (the clearance's
	 * scale), so that tightening rtol alone keeps tightening the control. */
	double atol[BS_SYSTEM_MAX_DIM];
	bs_bearing_atol(&sim->bearing.m, sim->sys.dim,
			sc->solver.atol != 0
				? sc->solver.atol : sc->solver.rtol * BS_SIM_AUTO_ATOL_SCALE,
			atol);
	bs_stepper_opts opts = {
		.h = sc->solver.step,
		.t_end = bs_scenario_duration(sc),
		.rtol = sc->solver.rtol,
		.atol = atol,
	};
	double y0[BS_SYSTEM_MAX_DIM];
	bs_bearing_initial_state(&sim->bearing, sc, y0);
	sim->st = bs_stepper_new(type, &sim->sys, &opts, 0, y0, err);
	if (!sim->st) {
		bs_sim_free(sim);
		return NULL;
	}
	return sim;
}

void bs_sim_free(bs_sim *sim)
{
	if (!sim)
		return;
	bs_stepper_free(sim->st);
	bs_trace_done(&sim->tr);
	bs_bearing_system_done(&sim->bearing);
	free(sim);
}

static void store_sample(bs_sim *sim, const double *s, const double *f)
{
	size_t k = sim->k++;
	bs_trace *tr = &sim->tr;
	bs_sim_store_shaft(tr, k, s, f);
	if (tr->housing_y) {
		tr->housing_y[k] = s[BS_STATE_HOUSING + 1];
		tr->housing_a[k] = f[BS_STATE_HOUSING + 3];
		tr->sensor_y[k] = s[BS_STATE_RESONATOR];
		tr->sensor_a[k] = f[BS_STATE_RESONATOR + 1];
	}
}

/* Fill every trace sample that falls in the last step (t0, t1]. */
static void sample_step(bs_sim *sim)
{
	bs_stepper *stp = sim->st;
	const bs_step *st = &stp->last;
	while (sim->k < sim->tr.n) {
		/* k / fs as a multiplication: the tolerance absorbs the rounding. */
		double ts = sim->tr.t0 + (double)sim->k * sim->sample_dt;
		if (ts > st->t1 + sim->sample_tol)
			break;
		double s[BS_SYSTEM_MAX_DIM], f[BS_SYSTEM_MAX_DIM];
		if (fabs(ts - st->t1) <= sim->sample_tol) {
			memcpy(s, st->s1, (size_t)sim->sys.dim * sizeof *s);
			if (st->f1_by_time) {
				store_sample(sim, s, st->f1);
				continue;
			}
		} else {
			bs_stepper_dense(stp, ts, s);
		}
		/* Acceleration from eq. (7) at the sample, never by differencing. */
		sim->sys.rhs(sim->sys.ctx, ts, s, BS_PIECE_BY_TIME, f);
		stp->stats.evaluations++;
		store_sample(sim, s, f);
	}
}

int bs_sim_advance(bs_sim *sim, double t_stop, bs_error *err)
{
	double stop = fmin(t_stop, sim->st->t_end);
	int fused = !sim->generic_only && bs_bearing_rk4_serves(sim);
	while (sim->st->t < stop && !bs_sim_done(sim)) {
		/* The fused kernel takes the steps it can; the rest are generic. */
		int rc = fused ? bs_bearing_rk4_advance(sim, stop, err) : BS_OK;
		if (rc)
			return rc;
		if (!(sim->st->t < stop))
			break;
		rc = bs_stepper_step(sim->st, err);
		if (rc)
			return rc;
		if (bs_sim_diverged(sim->st->y))
			return bs_sim_diverged_error(sim->st->t, err);
		sample_step(sim);
	}
	return BS_OK;
}

/* One grid step of sim by the single path (fused or generic), which also
 * words a divergence. */
static int single_step(bs_sim *sim, double stop, bs_error *err)
{
	double next = bs_stepper_grid_time(sim->st, sim->st->n + 1);
	return bs_sim_advance(sim, fmin(stop, next), err);
}

/* sim[0 .. n-1], compatible and at most one loop of isa wide, side by side
 * to t_stop; on failure *lane is the member whose single step failed. */
static int advance_lockstep(bs_sim *const *sim, int n, double t_stop, bs_lanes_isa isa,
			    int *lane, bs_error *err)
{
	*lane = 0;
	if (n == 1) /* the single kernel, without a call per step */
		return bs_sim_advance(sim[0], t_stop, err);
	double stop = fmin(t_stop, sim[0]->st->t_end);
	while (sim[0]->st->t < stop && !bs_sim_done(sim[0])) {
		bs_bearing_rk4_lanes_advance(sim, n, stop, isa);
		if (!(sim[0]->st->t < stop))
			break;
		for (int i = 0; i < n; i++) {
			int rc = single_step(sim[i], stop, &err[i]);
			if (rc) {
				*lane = i;
				return rc;
			}
		}
	}
	return BS_OK;
}

int bs_sim_advance_group(bs_sim *const *sim, int n, double t_stop, int *failed, bs_error *err)
{
	bs_lanes_isa isa = sim[0]->lanes_isa ? (bs_lanes_isa)sim[0]->lanes_isa
					     : bs_lanes_isa_chosen();
	int width = n > 1 && bs_bearing_rk4_lanes_compatible(sim, n) ? bs_lanes_width(isa) : 1;
	int lanes = width > 1;
	for (int first = 0; first < n; first += width) {
		int count = n - first < width ? n - first : width, lane = 0;
		int rc = lanes ? advance_lockstep(sim + first, count, t_stop, isa, &lane, err + first)
			       : bs_sim_advance(sim[first], t_stop, &err[first]);
		if (!rc)
			continue;
		/* Report the lowest member that fails, as separate runs would. */
		*failed = first + lane;
		for (int j = 0; j < *failed; j++) {
			int rj = BS_OK;
			while (!rj && !bs_sim_done(sim[j]))
				rj = bs_sim_advance(sim[j], sim[j]->st->t_end, &err[j]);
			if (rj) {
				*failed = j;
				return rj;
			}
		}
		return rc;
	}
	return BS_OK;
}

int bs_sim_diverged_error(double t, bs_error *err)
{
	return bs_error_set(err, BS_ERR_DIVERGED, "solver.step_s",
			    "the solution diverged at t = %.6g s "
			    "(try a smaller solver.step_s or another solver.method)", t);
}

double bs_sim_time(const bs_sim *sim) { return sim->st->t; }

double bs_sim_progress(const bs_sim *sim) { return fmin(1, sim->st->t / sim->st->t_end); }

int bs_sim_done(const bs_sim *sim)
{
	return sim->st->t >= sim->st->t_end;
}

void bs_sim_state(const bs_sim *sim, double s[4]) { memcpy(s, sim->st->y, 4 * sizeof *s); }

const bs_trace *bs_sim_trace(const bs_sim *sim) { return &sim->tr; }

size_t bs_sim_samples(const bs_sim *sim) { return sim->k; }

void bs_sim_take_trace(bs_sim *sim, bs_trace *out)
{
	*out = sim->tr;
	memset(&sim->tr, 0, sizeof sim->tr);
}

void bs_sim_stats(const bs_sim *sim, bs_solver_stats *out) { *out = sim->st->stats; }
