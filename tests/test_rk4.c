/*
 * test_rk4.c - the fixed-step steppers: fourth-order convergence on a smooth
 * problem, exact defect edges in rk4-aligned, the sampler, cancel and
 * divergence.
 */
#include "bs_test.h"

#include <math.h>
#include <stdlib.h>

/* Final state of sc run with step h. */
static void final_state(bs_scenario sc, double h, double s[4])
{
	bs_derived d;
	sc.solver.step = h;
	assert_int_equal(bs_scenario_validate(&sc, NULL), BS_OK);
	bs_derive(&sc, &d, NULL);
	bs_sim *sim = bs_sim_new(&sc, &d, NULL);
	assert_non_null(sim);
	assert_int_equal(bs_sim_advance(sim, INFINITY, NULL), BS_OK);
	bs_sim_state(sim, s);
	bs_sim_free(sim);
}

static double distance(const double a[4], const double b[4])
{
	return hypot(a[0] - b[0], a[1] - b[1]);
}

/* With preload every ball stays in contact, the right-hand side is smooth,
 * and halving the step must cut the error 16-fold. */
static void fourth_order_on_a_smooth_problem(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_test_scenario(&sc, "solver.method=rk4", "defect.shape=none", "bearing.clearance_um=-15",
			 "solver.duration_s=0.02", "analysis.window_start_s=0.01",
			 "analysis.sample_rate_hz=10000", NULL);
	double ref[4], s1[4], s2[4], s3[4];
	final_state(sc, 1.25e-6, ref);
	final_state(sc, 4e-5, s1);
	final_state(sc, 2e-5, s2);
	final_state(sc, 1e-5, s3);
	double e1 = distance(s1, ref), e2 = distance(s2, ref), e3 = distance(s3, ref);
	print_message("rk4 errors %.3e %.3e %.3e, ratios %.2f %.2f\n", e1, e2, e3, e1 / e2,
		      e2 / e3);
	assert_true(e1 / e2 > 14.5 && e1 / e2 < 17.5);
	assert_true(e2 / e3 > 14.5 && e2 / e3 < 17.5);
}

static void aligned_steps_land_on_every_edge(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_result r;
	bs_test_scenario(&sc, "defect.shape=rectangular", "solver.method=rk4-aligned", NULL);
	bs_test_run(&sc, &r);
	double expect = 2 * r.derived.freq.bpfo * bs_scenario_duration(&sc); /* entries + exits */
	assert_true(fabs((double)r.stats.edges - expect) <= 1);
	assert_true(r.stats.steps >= 70000 + r.stats.edges - 2);
	assert_int_equal(r.trace.n, 35000);
	bs_result_done(&r);
}

/* Without a defect there is no edge: rk4-aligned is rk4, bit for bit. */
static void aligned_equals_plain_without_a_defect(void **state)
{
	(void)state;
	bs_scenario a, b;
	bs_result ra, rb;
	bs_test_scenario(&a, "solver.method=rk4", "defect.shape=none", "solver.duration_s=0.1",
			 "analysis.window_start_s=0.05", NULL);
	b = a;
	b.solver.method = BS_METHOD_RK4_ALIGNED;
	bs_test_run(&a, &ra);
	bs_test_run(&b, &rb);
	assert_memory_equal(ra.trace.y, rb.trace.y, ra.trace.n * sizeof(double));
	assert_memory_equal(ra.trace.ay, rb.trace.ay, ra.trace.n * sizeof(double));
	bs_result_done(&ra);
	bs_result_done(&rb);
}

/* Samples on step ends are the steps themselves; between them, the cubic
 * Hermite interpolant stays within RK4's own error. */
static void sampler_on_and_between_steps(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_result full, half, third;
	bs_test_scenario(&sc, "solver.method=rk4", "defect.shape=none", "solver.duration_s=0.1",
			 "analysis.window_start_s=0.05", NULL);
	bs_test_run(&sc, &full);
	sc.analysis.sample_rate = 5e4;
	bs_test_run(&sc, &half);
	assert_int_equal(half.trace.n, full.trace.n / 2);
	for (size_t k = 0; k < half.trace.n; k++) {
		assert_true(half.trace.y[k] == full.trace.y[2 * k]);
		assert_true(half.trace.ay[k] == full.trace.ay[2 * k]);
	}
	sc.analysis.sample_rate = 3e4; /* 3.33 steps per sample */
	bs_test_run(&sc, &third);
	assert_int_equal(third.trace.n, 1500);
	for (size_t k = 0; k < third.trace.n; k += 7) {
		double t = bs_trace_time(&third.trace, k);
		size_t j = (size_t)floor((t - full.trace.t0) * 1e5);
		if (j + 1 >= full.trace.n)
			break;
		/* y is smooth here: bracketed by its neighbours to within 0.5 nm */
		double lo = fmin(full.trace.y[j], full.trace.y[j + 1]) - 5e-10;
		double hi = fmax(full.trace.y[j], full.trace.y[j + 1]) + 5e-10;
		assert_true(third.trace.y[k] >= lo && third.trace.y[k] <= hi);
	}
	bs_result_done(&full);
	bs_result_done(&half);
	bs_result_done(&third);
}

static void cancel_on_progress(void *user, double fraction)
{
	(void)fraction;
	atomic_store((atomic_int *)user, 1);
}

static void cancel_stops_the_run(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_result r;
	bs_error err;
	atomic_int flag = 0;
	bs_run_hooks hooks = { cancel_on_progress, &flag, &flag };
	bs_scenario_default(&sc);
	assert_int_equal(bs_run(&sc, &hooks, &r, &err), BS_ERR_CANCELLED);
	assert_null(r.trace.y);
	assert_int_equal(r.trace.n, 0);
}

static void unstable_step_reports_divergence(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_result r;
	bs_error err;
	bs_test_scenario(&sc, "solver.method=rk4", "defect.shape=none", "solver.step_s=0.001",
			 "analysis.sample_rate_hz=1000", NULL);
	assert_int_equal(bs_run(&sc, NULL, &r, &err), BS_ERR_DIVERGED);
	assert_string_equal(err.key, "solver.step_s");
	assert_null(r.trace.y);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(fourth_order_on_a_smooth_problem),
		cmocka_unit_test(aligned_steps_land_on_every_edge),
		cmocka_unit_test(aligned_equals_plain_without_a_defect),
		cmocka_unit_test(sampler_on_and_between_steps),
		cmocka_unit_test(cancel_stops_the_run),
		cmocka_unit_test(unstable_step_reports_divergence),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
