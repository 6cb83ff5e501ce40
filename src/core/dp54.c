/*
 * dp54.c - adaptive Dormand-Prince 5(4) with dense output, landing on every
 * defect edge.
 *
 * References:
 *   J. R. Dormand, P. J. Prince, "A family of embedded Runge-Kutta
 *   formulae", J. Comput. Appl. Math. 6 (1980) 19-26: the tableau (FSAL, 7
 *   stages, 6 new evaluations per step, 5th-order solution propagated).
 *   E. Hairer, S. P. Norsett, G. Wanner, "Solving Ordinary Differential
 *   Equations I", 2nd ed., Springer 1993: sec. II.4 (error estimate, scaled
 *   RMS norm, starting step), sec. II.5 (Table 5.2 and the 4th-order
 *   continuous extension of DOPRI5 used as dense output, as in the authors'
 *   code dopri5.f), sec. II.6 / IV.2 (PI step-size control, beta = 0.04).
 *
 * Non-smoothness, and how it is handled:
 *  - Defect edges (MODEL.md eq. 4: the rectangular drop jumps, the half-sine
 *    drop has a kink) are known in closed form (bs_model_next_edge); no step
 *    crosses one.  A step that would reach past the next edge is clipped to
 *    land on it exactly, and the defect membership is fixed for the whole
 *    inter-edge interval (as rk4-aligned does), so every step integrates a
 *    right-hand side that is smooth in t.
 *  - Contact loss/re-contact (eq. 6: F = K delta^1.5 for delta > 0) is not
 *    located: the force is C^1 in delta (F' = 1.5 K delta^0.5 -> 0), so the
 *    solution is C^3 with a |tau|^3.5 term at each change.  The embedded
 *    error estimate sees that term (it is O(h^2.5) in velocity) and the
 *    controller shortens the steps around it, at the cost of a few rejected
 *    steps per event; the global error stays proportional to the tolerance
 *    (measured in tests/test_dp54.c and tests/bench/bench_solver.c).
 *
 * Tolerances: component j is accepted when |err_j| <= atol_j + rtol *
 * max(|y0_j|, |y1_j|) in the RMS sense (HNW I eq. II.4.11).  atol for x and y
 * is solver.atol_m; for the velocities it is atol_m * omega_ref (m/s), where
 * omega_ref = sqrt(k_lin / M) is the contact's natural angular frequency
 * under the static load: one ball carrying W, delta_s = (W/K)^(2/3),
 * k_lin = dF/d delta = 1.5 W / delta_s.  A displacement error of atol_m in an
 * oscillation at omega_ref comes with a velocity error of atol_m * omega_ref,
 * so both components are held to the same physical accuracy.
 */
#include "dp54.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Butcher tableau, Dormand & Prince (1980), HNW I Table 5.2. */
static const double C2 = 1.0 / 5, C3 = 3.0 / 10, C4 = 4.0 / 5, C5 = 8.0 / 9;
static const double A21 = 1.0 / 5;
static const double A31 = 3.0 / 40, A32 = 9.0 / 40;
static const double A41 = 44.0 / 45, A42 = -56.0 / 15, A43 = 32.0 / 9;
static const double A51 = 19372.0 / 6561, A52 = -25360.0 / 2187, A53 = 64448.0 / 6561,
		    A54 = -212.0 / 729;
static const double A61 = 9017.0 / 3168, A62 = -355.0 / 33, A63 = 46732.0 / 5247,
		    A64 = 49.0 / 176, A65 = -5103.0 / 18656;
/* 5th-order weights (= row 7, FSAL). */
static const double B1 = 35.0 / 384, B3 = 500.0 / 1113, B4 = 125.0 / 192,
		    B5 = -2187.0 / 6784, B6 = 11.0 / 84;
/* b - b_hat: the error estimate. */
static const double E1 = 71.0 / 57600, E3 = -71.0 / 16695, E4 = 71.0 / 1920,
		    E5 = -17253.0 / 339200, E6 = 22.0 / 525, E7 = -1.0 / 40;
/* Dense output (Hairer's dopri5.f, contd5), 4th order. */
static const double D1 = -12715105075.0 / 11282082432.0, D3 = 87487479700.0 / 32700410799.0,
		    D4 = -10690763975.0 / 1880347072.0, D5 = 701980252875.0 / 199316789632.0,
		    D6 = -1453857185.0 / 822651844.0, D7 = 69997945.0 / 29380423.0;

/* Step-size control, HNW I sec. II.4 and IV.2 (dopri5.f defaults). */
#define DP_SAFE 0.9
#define DP_FAC_MIN 0.2      /* new step >= 0.2 h */
#define DP_FAC_MAX 10.0     /* new step <= 10 h */
#define DP_BETA 0.04        /* PI (Gustafsson) stabilisation */
#define DP_EXPO (0.2 - 0.75 * DP_BETA)

typedef struct dp54_state {
	double rtol;
	double atol[4];     /* m, m, m/s, m/s */
	double hmax;        /* s, solver.step_s */
	double h;           /* s, next trial step */
	double err_old;     /* scaled error of the last accepted step (PI) */
	double edge;        /* s, next defect edge after t (INFINITY: none) */
	double k[7][4];     /* stages of the last accepted step; k[6] = f(t1) */
	double rc[5][4];    /* dense output coefficients of the last step */
	double t0, t1, hs;  /* s, ends and length of the last accepted step */
	bs_balls bt[4];     /* ball tables at t0 + c2..c5 h */
} dp54_state;

double bs_dp54_omega_ref(const bs_model *m)
{
	double k = m->stiffness, w = m->load;
	double delta = w > 0 && k > 0 ? cbrt((w / k) * (w / k)) : 1e-6;
	double klin = 1.5 * k * sqrt(delta);
	return sqrt(klin * m->inv_mass);
}

static void state_free(void *p) { free(p); }

/* Scaled RMS norm of v with weights from s0, s1 (HNW I eq. II.4.11). */
static double scaled_norm(const dp54_state *ds, const double v[4], const double s0[4],
			  const double s1[4])
{
	double sum = 0;
	for (int j = 0; j < 4; j++) {
		double sk = ds->atol[j] + ds->rtol * fmax(fabs(s0[j]), fabs(s1[j]));
		double q = v[j] / sk;
		sum += q * q;
	}
	return sqrt(sum / 4);
}

/* Next edge strictly after t, robust to t sitting exactly on one. */
static double next_edge(const bs_model *m, double t)
{
	double guard = fmax(1e-15, 4 * DBL_EPSILON * fabs(t));
	double te = bs_model_next_edge(m, t, guard);
	while (te <= t + guard)
		te = bs_model_next_edge(m, te, guard);
	return te;
}

/*
 * Starting step, HNW I sec. II.4 ("automatic selection of the initial step
 * size"): from the sizes of y0, f0 and a finite-difference estimate of f'.
 */
static double initial_step(struct bs_sim *sim, dp54_state *ds, const double f0[4])
{
	const double *s0 = sim->s;
	double zero[4] = { 0, 0, 0, 0 };
	double d0 = scaled_norm(ds, s0, zero, zero);
	double d1 = scaled_norm(ds, f0, zero, zero);
	double h0 = d0 < 1e-5 || d1 < 1e-5 ? 1e-6 : 0.01 * d0 / d1;
	h0 = fmin(h0, ds->hmax);
	double s1[4], f1[4], df[4];
	for (int j = 0; j < 4; j++)
		s1[j] = s0[j] + h0 * f0[j];
	bs_balls b;
	bs_model_balls(&sim->m, sim->t + h0, &b);
	bs_model_deriv(&sim->m, &b, sim->mask, s1, f1);
	sim->stats.evaluations++;
	for (int j = 0; j < 4; j++)
		df[j] = (f1[j] - f0[j]) / h0;
	double d2 = scaled_norm(ds, df, zero, zero);
	double dm = fmax(d1, d2);
	double h1 = dm <= 1e-15 ? fmax(1e-6, h0 * 1e-3) : pow(0.01 / dm, 0.2);
	return fmin(fmin(100 * h0, h1), ds->hmax);
}

int bs_dp54_init(struct bs_sim *sim, bs_error *err)
{
	const bs_solver *so = &sim->sc.solver;
	if (!(so->rtol > 0) || !(so->atol >= 0))
		return bs_error_set(err, BS_ERR_RANGE, "solver.rtol",
				    "dp54 needs solver.rtol > 0 and solver.atol_m >= 0 (got %g, %g)",
				    so->rtol, so->atol);
	dp54_state *ds = calloc(1, sizeof *ds);
	if (!ds)
		return bs_error_set(err, BS_ERR_NOMEM, "", "cannot allocate the dp54 state");
	ds->rtol = so->rtol;
	double w = bs_dp54_omega_ref(&sim->m);
	/* atol_m = 0: follow rtol, as for a 10 um displacement (the clearance's
	 * scale), so that tightening rtol alone keeps tightening the control. */
	double atol = so->atol > 0 ? so->atol : so->rtol * BS_DP54_AUTO_ATOL_SCALE;
	ds->atol[0] = ds->atol[1] = atol;
	ds->atol[2] = ds->atol[3] = atol * w;
	ds->hmax = so->step;
	ds->h = 0;          /* chosen by the first step */
	ds->err_old = 1e-4;
	ds->edge = next_edge(&sim->m, sim->t);
	sim->method_state = ds;
	sim->method_free = state_free;
	return BS_OK;
}

void bs_dp54_set_next_step(struct bs_sim *sim, double h)
{
	dp54_state *ds = sim->method_state;
	ds->h = h;
	ds->err_old = 1e-4;
}

/* The continuous extension on the last step (HNW I sec. II.6, dopri5.f contd5). */
static void dp54_dense(const struct bs_sim *sim, double t, double s[4])
{
	const dp54_state *ds = sim->method_state;
	/* theta and 1 - theta from both ends, so each is exact at its end */
	double th = (t - ds->t0) / ds->hs, th1 = (ds->t1 - t) / ds->hs;
	for (int j = 0; j < 4; j++)
		s[j] = ds->rc[0][j] +
		       th * (ds->rc[1][j] +
			     th1 * (ds->rc[2][j] + th * (ds->rc[3][j] + th1 * ds->rc[4][j])));
}

static void note_step_size(bs_solver_stats *st, double h)
{
	if (st->step_min == 0 || h < st->step_min)
		st->step_min = h;
	if (h > st->step_max)
		st->step_max = h;
}

int bs_dp54_step(struct bs_sim *sim, bs_error *err)
{
	dp54_state *ds = sim->method_state;
	const bs_model *m = &sim->m;
	bs_step *st = &sim->last;
	double (*k)[4] = ds->k;
	double t0 = sim->t;

	if (ds->edge <= t0)
		ds->edge = next_edge(m, t0);
	int edge_first = ds->edge <= sim->t_end;
	double target = edge_first ? ds->edge : sim->t_end;
	if (!sim->mask_valid) {
		/* Constant on the open interval up to the next edge; its middle
		 * decides (t_end bounds it when there is no edge before the end). */
		sim->mask = bs_model_membership(m, t0, target);
		sim->mask_valid = 1;
	}
	uint64_t mask = sim->mask;

	/* The last step's end table is this step's start table. */
	bs_balls *spare = sim->b0;
	sim->b0 = sim->b1;
	sim->b1 = spare;
	if (sim->b0->t != t0)
		bs_model_balls(m, t0, sim->b0);
	if (!sim->f_valid || sim->f_mask != mask) {
		bs_model_deriv(m, sim->b0, mask, sim->s, sim->f);
		sim->stats.evaluations++;
	}
	memcpy(k[0], sim->f, sizeof k[0]);
	if (ds->h <= 0)
		ds->h = initial_step(sim, ds, k[0]);

	const double *y0 = sim->s;
	double y[4], y1[4], e[4];
	double h, hp, t1;
	int lands, rejected_here = 0;
	for (;;) {
		hp = fmin(ds->h, ds->hmax);
		double rem = target - t0;
		h = hp;
		lands = 0;
		if (rem <= fmin(1.1 * hp, ds->hmax)) { /* reach the edge or end exactly */
			h = rem;
			lands = 1;
		} else if (rem < 2 * hp) { /* two even steps, never a sliver */
			h = rem / 2;
		}
		t1 = lands ? target : t0 + h;
		if (!(h > 8 * DBL_EPSILON * fmax(fabs(t0), 1e-3)) || t1 == t0)
			return bs_error_set(err, BS_ERR_DIVERGED, "solver.rtol",
					    "dp54: the step fell to %.3g s at t = %.9g s, below what "
					    "the time resolution allows (solver.rtol = %g, "
					    "solver.atol_m = %g); the solution is probably singular "
					    "there; try a looser tolerance or solver.method = "
					    "\"rk4-aligned\"", h, t0, ds->rtol, ds->atol[0]);

		bs_model_balls(m, t0 + C2 * h, &ds->bt[0]);
		bs_model_balls(m, t0 + C3 * h, &ds->bt[1]);
		bs_model_balls(m, t0 + C4 * h, &ds->bt[2]);
		bs_model_balls(m, t0 + C5 * h, &ds->bt[3]);
		bs_model_balls(m, t1, sim->b1);

		for (int j = 0; j < 4; j++)
			y[j] = y0[j] + h * A21 * k[0][j];
		bs_model_deriv(m, &ds->bt[0], mask, y, k[1]);
		for (int j = 0; j < 4; j++)
			y[j] = y0[j] + h * (A31 * k[0][j] + A32 * k[1][j]);
		bs_model_deriv(m, &ds->bt[1], mask, y, k[2]);
		for (int j = 0; j < 4; j++)
			y[j] = y0[j] + h * (A41 * k[0][j] + A42 * k[1][j] + A43 * k[2][j]);
		bs_model_deriv(m, &ds->bt[2], mask, y, k[3]);
		for (int j = 0; j < 4; j++)
			y[j] = y0[j] + h * (A51 * k[0][j] + A52 * k[1][j] + A53 * k[2][j] +
					    A54 * k[3][j]);
		bs_model_deriv(m, &ds->bt[3], mask, y, k[4]);
		for (int j = 0; j < 4; j++)
			y[j] = y0[j] + h * (A61 * k[0][j] + A62 * k[1][j] + A63 * k[2][j] +
					    A64 * k[3][j] + A65 * k[4][j]);
		bs_model_deriv(m, sim->b1, mask, y, k[5]);
		for (int j = 0; j < 4; j++)
			y1[j] = y0[j] + h * (B1 * k[0][j] + B3 * k[2][j] + B4 * k[3][j] +
					     B5 * k[4][j] + B6 * k[5][j]);
		bs_model_deriv(m, sim->b1, mask, y1, k[6]);
		sim->stats.evaluations += 6;

		for (int j = 0; j < 4; j++)
			e[j] = h * (E1 * k[0][j] + E3 * k[2][j] + E4 * k[3][j] + E5 * k[4][j] +
				    E6 * k[5][j] + E7 * k[6][j]);
		double en = scaled_norm(ds, e, y0, y1);
		if (!isfinite(en)) {   /* a stage left the model: much smaller step */
			ds->h = 0.1 * h;
			sim->stats.rejected++;
			rejected_here = 1;
			continue;
		}
		if (en <= 1) {
			/* PI controller, HNW I eq. IV.2.43c as in dopri5.f. */
			double fac = pow(en, DP_EXPO) / pow(ds->err_old, DP_BETA) / DP_SAFE;
			fac = fmax(1 / DP_FAC_MAX, fmin(1 / DP_FAC_MIN, fac));
			double hn = h / fac;
			if (rejected_here)
				hn = fmin(hn, h);
			/* A step shortened to meet an edge says little about the
			 * step the solution allows: keep the trial step. */
			if (h < hp)
				hn = fmax(hn, hp);
			ds->h = hn;
			ds->err_old = fmax(en, 1e-4);
			break;
		}
		double fac = fmin(1 / DP_FAC_MIN, pow(en, DP_EXPO) / DP_SAFE);
		ds->h = h / fac;
		sim->stats.rejected++;
		rejected_here = 1;
	}

	/* Accepted: record the step for the sampler and the next step. */
	st->t0 = t0;
	st->t1 = t1;
	memcpy(st->s0, y0, sizeof st->s0);
	memcpy(st->f0, k[0], sizeof st->f0);
	memcpy(st->s1, y1, sizeof st->s1);
	memcpy(st->f1, k[6], sizeof st->f1);
	ds->t0 = t0;
	ds->t1 = t1;
	ds->hs = t1 - t0;
	for (int j = 0; j < 4; j++) {
		double dy = y1[j] - y0[j], bspl = h * k[0][j] - dy;
		ds->rc[0][j] = y0[j];
		ds->rc[1][j] = dy;
		ds->rc[2][j] = bspl;
		ds->rc[3][j] = dy - h * k[6][j] - bspl;
		ds->rc[4][j] = h * (D1 * k[0][j] + D3 * k[2][j] + D4 * k[3][j] + D5 * k[4][j] +
				    D6 * k[5][j] + D7 * k[6][j]);
	}
	st->dense = dp54_dense;

	int on_edge = lands && edge_first;
	/* Inside an interval the step's membership is the by-time one; at an
	 * edge it is only the left limit, so the sampler evaluates afresh. */
	st->f1_by_time = !on_edge;
	sim->t = t1;
	memcpy(sim->s, y1, sizeof sim->s);
	memcpy(sim->f, k[6], sizeof sim->f);
	sim->f_mask = mask;
	sim->f_valid = 1;
	sim->stats.steps++;
	if (on_edge) {
		sim->mask_valid = 0;
		sim->stats.edges++;
		ds->edge = next_edge(m, t1);
	}
	if (h == hp)
		note_step_size(&sim->stats, h);
	return BS_OK;
}
