/*
 * test_dp54.c - the adaptive Dormand-Prince 5(4) stepper (src/core/dp54.c).
 *
 * Spans are short (0.02-0.1 s): the checks compare solutions of one
 * scenario with each other, which needs no steady state, and the cases are
 * non-chaotic over these spans so differences measure the solver only.
 */
#include "bs_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bearingsim/bearingsim.h"
#include "core/sim_internal.h"

static void base(bs_scenario *sc, int shape, double ld_mm, double duration)
{
	bs_scenario_default(sc);
	sc->defect.shape = shape;
	if (ld_mm > 0)
		sc->defect.length = ld_mm * 1e-3;
	sc->solver.duration = duration;
	sc->analysis.window_start = duration / 2;
	sc->analysis.sample_rate = 1e4;
}

static void dp54(bs_scenario *sc, double rtol)
{
	sc->solver.method = BS_METHOD_DP54;
	sc->solver.rtol = rtol;
	sc->solver.atol = rtol * 1e-5; /* rtol of a 10 um displacement */
}

/* A sim of sc, which must be valid (bs_sim_new checks it too). */
static bs_sim *make(const bs_scenario *sc)
{
	bs_error err;
	bs_derived d;
	if (bs_scenario_validate(sc, &err))
		fail_msg("validate: %s", err.msg);
	assert_int_equal(bs_derive(sc, &d, &err), BS_OK);
	bs_sim *sim = bs_sim_new(sc, &d, &err);
	if (!sim)
		fail_msg("bs_sim_new: %s", err.msg);
	return sim;
}


static void run_trace(const bs_scenario *sc, bs_trace *tr, bs_solver_stats *stats)
{
	bs_error err;
	bs_sim *sim = make(sc);
	int rc = bs_sim_advance(sim, INFINITY, &err);
	if (rc)
		fail_msg("advance: %s", err.msg);
	if (stats)
		bs_sim_stats(sim, stats);
	assert_int_equal(bs_sim_samples(sim), sim->tr.n);
	bs_sim_take_trace(sim, tr);
	bs_sim_free(sim);
}

/* max |a - b| over y, relative to max |b| */
static double trace_diff(const bs_trace *a, const bs_trace *b)
{
	double e = 0, m = 0;
	assert_int_equal(a->n, b->n);
	for (size_t k = 0; k < a->n; k++) {
		e = fmax(e, fabs(a->y[k] - b->y[k]));
		m = fmax(m, fabs(b->y[k]));
	}
	return e / m;
}

/*
 * dp54 agrees with rk4-aligned at a small step.  rk4-aligned at 2.5e-7 s is
 * good to about 2e-8 of y (its order is about 2, not 4, once balls lose
 * contact: see test_convergence.c); dp54 at rtol 1e-12 to about 3e-9.
 */
static void test_against_rk4_aligned(void **state)
{
	(void)state;
	static const struct { int shape; double ld; } cases[] = {
		{ BS_DEFECT_NONE, 0 },
		{ BS_DEFECT_RECTANGULAR, 0.25 },
		{ BS_DEFECT_HALFSINE, 0.5 },
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		bs_scenario a, b;
		base(&a, cases[i].shape, cases[i].ld, 0.05);
		b = a;
		dp54(&a, 1e-12);
		b.solver.method = BS_METHOD_RK4_ALIGNED;
		b.solver.step = 2.5e-7;
		bs_trace ta, tb;
		bs_solver_stats st;
		run_trace(&a, &ta, &st);
		run_trace(&b, &tb, NULL);
		double e = trace_diff(&ta, &tb);
		print_message("shape %d Ld %.2f mm: dp54(1e-12) vs rk4-aligned(2.5e-7) "
			      "rel. max diff of y %.3g; %ld steps, %ld rejected\n",
			      cases[i].shape, cases[i].ld, e, st.steps, st.rejected);
		/* the half-sine case amplifies errors in its transient: 3e-7 */
		CHECK_RANGE(e, 0, 3e-7);
		bs_trace_done(&ta);
		bs_trace_done(&tb);
	}
}

/*
 * Tolerance proportionality: the error against a much tighter run falls
 * about as fast as the tolerance, through contact loss and defect edges
 * (measured x320 for x100 here).  step_s is raised to 1e-4 so that the
 * tolerance, not the step bound, sets the step.  The error itself is ~1e3
 * rtol: the impacts after the start amplify local errors.
 */
static void test_tolerance_proportionality(void **state)
{
	(void)state;
	bs_scenario r, a, b;
	base(&r, BS_DEFECT_RECTANGULAR, 0.05, 0.05);
	a = b = r;
	dp54(&r, 1e-14);
	dp54(&a, 1e-8);
	dp54(&b, 1e-10);
	a.solver.step = b.solver.step = 1e-4;
	bs_trace tr, ta, tb;
	run_trace(&r, &tr, NULL);
	run_trace(&a, &ta, NULL);
	run_trace(&b, &tb, NULL);
	double ea = trace_diff(&ta, &tr), eb = trace_diff(&tb, &tr);
	print_message("rel. error rtol 1e-8: %.3g, 1e-10: %.3g, ratio %.1f\n", ea, eb, ea / eb);
	CHECK_RANGE(ea / eb, 30, 3000);
	CHECK_RANGE(eb, 0, 1e-6);
	bs_trace_done(&tr);
	bs_trace_done(&ta);
	bs_trace_done(&tb);
}

/* Every defect edge is a step end; no step crosses one; steps <= step_s. */
static void test_lands_on_edges(void **state)
{
	(void)state;
	bs_scenario sc;
	base(&sc, BS_DEFECT_RECTANGULAR, 0.5, 0.1);
	dp54(&sc, 1e-9);
	sc.solver.step = 2e-5;
	bs_sim *sim = make(&sc);
	bs_error err;
	long expected = 0;
	for (double t = bs_model_next_edge(&sim->bearing.m, 0, 1e-15); t <= bs_scenario_duration(&sc);
	     t = bs_model_next_edge(&sim->bearing.m, t, 1e-15))
		expected++;
	while (!bs_sim_done(sim)) {
		double t0 = sim->st->t;
		assert_int_equal(bs_stepper_step(sim->st, &err), BS_OK);
		double t1 = sim->st->t;
		double te = bs_model_next_edge(&sim->bearing.m, t0, 1e-15);
		if (te < t1 - 1e-15)
			fail_msg("step [%.15g, %.15g] crosses the edge at %.15g", t0, t1, te);
		assert_true(t1 - t0 <= sc.solver.step * (1 + 1e-12));
	}
	bs_solver_stats st;
	bs_sim_stats(sim, &st);
	print_message("edges %ld (expected %ld), steps %ld, rejected %ld, h %.3g..%.3g\n",
		      st.edges, expected, st.steps, st.rejected, st.step_min, st.step_max);
	assert_int_equal(st.edges, expected);
	assert_true(expected > 20);
	assert_true(st.step_max <= sc.solver.step);
	assert_true(st.step_min > 0);
	assert_true(st.evaluations >= 6 * (st.steps + st.rejected));
	bs_sim_free(sim);
}

/*
 * Dense output: equals the step solution at both ends of a step, has the
 * step's end derivatives (it is C^1), and its error at mid-step falls as h^5
 * (a 4th-order continuous extension, HNW I sec. II.6): ratio 32 per halving.
 * The preloaded bearing (clearance -20 um) keeps every ball in contact, so
 * the right-hand side is smooth and the order is not masked by contact loss.
 */
static void test_dense_output(void **state)
{
	(void)state;
	bs_error err;
	bs_scenario sc;
	base(&sc, BS_DEFECT_NONE, 0, 0.02);
	sc.bearing.clearance = -20e-6;
	dp54(&sc, 1e-12);
	bs_sim *sim = make(&sc);
	/* Step to t = 0.01 and check the ends of a few steps. */
	while (sim->st->t < 0.01) {
		assert_int_equal(bs_stepper_step(sim->st, &err), BS_OK);
		const bs_step *st = &sim->st->last;
		double s[4], sp[4], sm[4];
		/* exact up to the rounding of y0 + (y1 - y0) */
		bs_stepper_dense(sim->st, st->t0, s);
		for (int j = 0; j < 4; j++)
			assert_true(fabs(s[j] - st->s0[j]) <= 1e-15 * fabs(st->s0[j]));
		bs_stepper_dense(sim->st, st->t1, s);
		for (int j = 0; j < 4; j++)
			if (!(fabs(s[j] - st->s1[j]) <= 4e-15 * (fabs(st->s0[j]) + fabs(st->s1[j]))))
				fail_msg("t %.17g j %d: dense %.17g s1 %.17g s0 %.17g", st->t1, j, s[j], st->s1[j], st->s0[j]);
		double h = st->t1 - st->t0, eps = 1e-4 * h;
		bs_stepper_dense(sim->st, st->t0 + eps, sp);
		bs_stepper_dense(sim->st, st->t0 - eps, sm);
		for (int j = 0; j < 2; j++) {
			double d = (sp[j] - sm[j]) / (2 * eps);
			assert_true(fabs(d - st->f0[j]) <= 1e-6 * fabs(st->f0[j]) + 1e-12);
		}
	}
	double t0 = sim->st->t, s0[4];
	bs_sim_state(sim, s0);
	bs_sim_free(sim);

	double prev = 0;
	for (double h = 8e-5; h > 1.5e-5; h /= 2) {
		/* one step of exactly h from (t0, s0) at a loose tolerance */
		bs_scenario a = sc;
		a.solver.rtol = 1e-3;
		a.solver.atol = 1e-9;
		a.solver.step = h;
		sim = make(&a);
		bs_stepper_reset(sim->st, t0, s0);
		bs_stepper_dp54_set_next_step(sim->st, h);
		assert_int_equal(bs_stepper_step(sim->st, &err), BS_OK);
		assert_true(fabs(sim->st->t - (t0 + h)) < 1e-15);
		double mid[4];
		bs_stepper_dense(sim->st, t0 + h / 2, mid);
		bs_sim_free(sim);
		/* reference: a tight run from (t0, s0) that ends at the midpoint */
		bs_scenario r = sc;
		dp54(&r, 1e-14);
		r.solver.duration = t0 + h / 2;
		r.analysis.window_start = 0;
		r.analysis.sample_rate = 1e4; /* the 64 samples a valid window needs */
		sim = make(&r);
		bs_stepper_reset(sim->st, t0, s0);
		assert_int_equal(bs_sim_advance(sim, INFINITY, &err), BS_OK);
		double e = fabs(sim->st->y[1] - mid[1]) + fabs(sim->st->y[0] - mid[0]);
		bs_sim_free(sim);
		print_message("h %.3g: dense output error at mid-step %.3g m\n", h, e);
		if (prev > 0) {
			print_message("  ratio to the step twice as long: %.1f\n", prev / e);
			CHECK_RANGE(prev / e, 20, 48);
		}
		prev = e;
	}
}

/* The sampler fills the whole uniform grid from the dense output. */
static void test_fills_sample_grid(void **state)
{
	(void)state;
	bs_scenario a, b;
	base(&a, BS_DEFECT_RECTANGULAR, 0.05, 0.05);
	a.analysis.sample_rate = 1e6;  /* several samples inside every step */
	b = a;
	dp54(&a, 1e-12);
	a.solver.step = 1e-4;
	b.solver.method = BS_METHOD_RK4_ALIGNED;
	b.solver.step = 1.25e-7;
	bs_trace ta, tb;
	bs_solver_stats st;
	run_trace(&a, &ta, &st);
	run_trace(&b, &tb, NULL);
	double e = trace_diff(&ta, &tb);
	double ea = 0, am = 0;
	for (size_t k = 0; k < ta.n; k++) {
		ea = fmax(ea, fabs(ta.ay[k] - tb.ay[k]));
		am = fmax(am, fabs(tb.ay[k]));
	}
	print_message("%zu samples from %ld steps: rel. max diff y %.3g, y'' %.3g\n", ta.n,
		      st.steps, e, ea / am);
	assert_true((double)ta.n > 2.0 * (double)st.steps); /* window: half the steps */
	CHECK_RANGE(e, 0, 1e-7);
	CHECK_RANGE(ea / am, 0, 1e-6);
	bs_trace_done(&ta);
	bs_trace_done(&tb);
}

/* A non-finite state makes the step collapse: BS_ERR_DIVERGED, not a hang. */
static void test_underflow_diverges(void **state)
{
	(void)state;
	bs_scenario sc;
	base(&sc, BS_DEFECT_NONE, 0, 0.02);
	dp54(&sc, 1e-10);
	bs_sim *sim = make(&sc);
	sim->st->y[1] = NAN;
	bs_error err;
	bs_error_clear(&err);
	assert_int_equal(bs_stepper_step(sim->st, &err), BS_ERR_DIVERGED);
	assert_non_null(strstr(err.msg, "dp54"));
	bs_sim_free(sim);
}

static void test_bad_tolerance(void **state)
{
	(void)state;
	bs_scenario sc;
	base(&sc, BS_DEFECT_NONE, 0, 0.02);
	dp54(&sc, 1e-10);
	sc.solver.rtol = 0;
	bs_derived d;
	bs_error err;
	assert_int_equal(bs_derive(&sc, &d, &err), BS_OK);
	assert_null(bs_sim_new(&sc, &d, &err));
	assert_int_equal(err.status, BS_ERR_RANGE);
	/* atol_m = 0 is automatic (rtol x 10 um), not an error */
	sc.solver.rtol = 1e-10;
	sc.solver.atol = 0;
	bs_sim *sim = bs_sim_new(&sc, &d, &err);
	assert_non_null(sim);
	assert_int_equal(bs_sim_advance(sim, 0.001, &err), BS_OK);
	bs_sim_free(sim);
}

/* omega_ref for the paper's bearing: sqrt(1.5 W / (delta_s M)) ~ 3.25e3 rad/s. */
static void test_omega_ref(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_scenario_default(&sc);
	bs_derived d;
	bs_model m;
	bs_error err;
	assert_int_equal(bs_derive(&sc, &d, &err), BS_OK);
	bs_model_init(&m, &sc, &d);
	double ds = cbrt(pow(100 / d.stiffness, 2));
	double w = sqrt(1.5 * 100 / ds / 3);
	CHECK_RANGE(bs_bearing_omega_ref(&m), w * (1 - 1e-12), w * (1 + 1e-12));
	CHECK_RANGE(w, 3.2e3, 3.3e3);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_against_rk4_aligned),
		cmocka_unit_test(test_tolerance_proportionality),
		cmocka_unit_test(test_lands_on_edges),
		cmocka_unit_test(test_dense_output),
		cmocka_unit_test(test_fills_sample_grid),
		cmocka_unit_test(test_underflow_diverges),
		cmocka_unit_test(test_bad_tolerance),
		cmocka_unit_test(test_omega_ref),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
