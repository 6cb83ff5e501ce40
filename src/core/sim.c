/*
 * sim.c - the step-wise simulation object: set-up, the advance loop, and the
 * sampler that turns steps into the uniform trace of the analysis window.
 */
#include "sim_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "dp54.h"

/* A state this far from the centre (m) has left the model's validity. */
#define BS_DIVERGED_DISPLACEMENT 0.1

double bs_sim_grid_time(const struct bs_sim *sim, long n)
{
	return n >= sim->n_grid ? sim->t_end : (double)n * sim->h;
}

bs_sim *bs_sim_new(const bs_scenario *sc, const bs_derived *d, bs_error *err)
{
	bs_sim *sim = calloc(1, sizeof *sim);
	if (!sim) {
		bs_error_set(err, BS_ERR_NOMEM, "", "cannot allocate the simulation");
		return NULL;
	}
	sim->sc = *sc;
	sim->d = *d;
	bs_model_init(&sim->m, sc, d);
	sim->h = sc->solver.step;
	sim->t_end = sc->solver.duration;
	/* Grid points closer than 1e-9 h to the end merge with it. */
	sim->n_grid = (long)ceil(sim->t_end / sim->h - 1e-9);
	sim->s[0] = sc->initial.x;
	sim->s[1] = sc->initial.y;
	sim->s[2] = sc->initial.vx;
	sim->s[3] = sc->initial.vy;
	sim->b0 = &sim->tables[0];
	sim->bm = &sim->tables[1];
	sim->b1 = &sim->tables[2];
	sim->b0->t = sim->b1->t = NAN;
	sim->rot_half[0] = cos(sim->m.omega_cage * sim->h / 2);
	sim->rot_half[1] = sin(sim->m.omega_cage * sim->h / 2);

	double fs = bs_scenario_sample_rate(sc);
	size_t n = bs_scenario_window_samples(sc);
	if (bs_trace_init(&sim->tr, n, sc->analysis.window_start, fs)) {
		free(sim);
		bs_error_set(err, BS_ERR_NOMEM, "analysis.sample_rate_hz",
			     "cannot allocate a trace of %zu samples", n);
		return NULL;
	}
	sim->sample_tol = 1e-9 * fmin(sim->h, 1 / fs);
	sim->sample_dt = 1 / fs;

	if (sc->solver.method == BS_METHOD_DP54 && bs_dp54_init(sim, err)) {
		bs_sim_free(sim);
		return NULL;
	}
	return sim;
}

void bs_sim_free(bs_sim *sim)
{
	if (!sim)
		return;
	if (sim->method_free)
		sim->method_free(sim->method_state);
	bs_trace_done(&sim->tr);
	free(sim);
}

/* Cubic Hermite interpolation on the last step from s and f at both ends. */
static void hermite(const bs_step *st, double t, double out[4])
{
	double h = st->t1 - st->t0, u = (t - st->t0) / h, v = 1 - u;
	double h00 = (1 + 2 * u) * v * v, h10 = u * v * v;
	double h01 = u * u * (3 - 2 * u), h11 = -u * u * v;
	for (int j = 0; j < 4; j++)
		out[j] = h00 * st->s0[j] + h10 * h * st->f0[j] + h01 * st->s1[j] +
			 h11 * h * st->f1[j];
}

static void store_sample(bs_sim *sim, const double s[4], const double f[4])
{
	size_t k = sim->k++;
	sim->tr.x[k] = s[0];
	sim->tr.y[k] = s[1];
	sim->tr.vx[k] = s[2];
	sim->tr.vy[k] = s[3];
	sim->tr.ax[k] = f[2];
	sim->tr.ay[k] = f[3];
}

/* Fill every trace sample that falls in the last step (t0, t1]. */
static void sample_step(bs_sim *sim)
{
	const bs_step *st = &sim->last;
	while (sim->k < sim->tr.n) {
		/* k / fs as a multiplication: the tolerance absorbs the rounding. */
		double ts = sim->tr.t0 + (double)sim->k * sim->sample_dt;
		if (ts > st->t1 + sim->sample_tol)
			break;
		double s[4], f[4];
		if (fabs(ts - st->t1) <= sim->sample_tol) {
			memcpy(s, st->s1, sizeof s);
			if (st->f1_by_time) {
				store_sample(sim, s, st->f1);
				continue;
			}
		} else if (st->dense) {
			st->dense(sim, ts, s);
		} else {
			hermite(st, ts, s);
		}
		/* Acceleration from eq. (7) at the sample, never by differencing. */
		bs_model_eval(&sim->m, ts, s, f);
		sim->stats.evaluations++;
		store_sample(sim, s, f);
	}
}

static int step_once(bs_sim *sim, bs_error *err)
{
	switch (sim->sc.solver.method) {
	case BS_METHOD_RK4:
		return bs_sim_step_rk4(sim, err);
	case BS_METHOD_RK4_ALIGNED:
		return bs_sim_step_rk4_aligned(sim, err);
	case BS_METHOD_DP54:
		return bs_dp54_step(sim, err);
	default:
		return bs_error_set(err, BS_ERR_INVALID, "solver.method", "unknown solver method %d",
				    sim->sc.solver.method);
	}
}

int bs_sim_advance(bs_sim *sim, double t_stop, bs_error *err)
{
	double stop = fmin(t_stop, sim->t_end);
	while (sim->t < stop && !bs_sim_done(sim)) {
		int rc = step_once(sim, err);
		if (rc)
			return rc;
		const double *s = sim->s;
		if (!(isfinite(s[0]) && isfinite(s[1]) && isfinite(s[2]) && isfinite(s[3])) ||
		    fabs(s[0]) > BS_DIVERGED_DISPLACEMENT || fabs(s[1]) > BS_DIVERGED_DISPLACEMENT)
			return bs_error_set(err, BS_ERR_DIVERGED, "solver.step_s",
					    "the solution diverged at t = %.6g s "
					    "(try a smaller solver.step_s or another solver.method)",
					    sim->t);
		sample_step(sim);
	}
	return BS_OK;
}

double bs_sim_time(const bs_sim *sim) { return sim->t; }

double bs_sim_progress(const bs_sim *sim) { return fmin(1, sim->t / sim->t_end); }

int bs_sim_done(const bs_sim *sim)
{
	return sim->t >= sim->t_end;
}

void bs_sim_state(const bs_sim *sim, double s[4]) { memcpy(s, sim->s, 4 * sizeof *s); }

const bs_trace *bs_sim_trace(const bs_sim *sim) { return &sim->tr; }

size_t bs_sim_samples(const bs_sim *sim) { return sim->k; }

void bs_sim_take_trace(bs_sim *sim, bs_trace *out)
{
	*out = sim->tr;
	memset(&sim->tr, 0, sizeof sim->tr);
}

void bs_sim_stats(const bs_sim *sim, bs_solver_stats *out) { *out = sim->stats; }
