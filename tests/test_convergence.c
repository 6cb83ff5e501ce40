/*
 * test_convergence.c - the convergence order of rk4-aligned, and the
 * two-run convergence check (src/core/convergence.c).
 *
 * Order measurements run 0.1 s (window 0.05-0.1 s): the cases are periodic
 * or slowly decaying there, so the error is the integrator's, not chaos'.
 * The error is the largest |y - y_ref| over the window's samples (1e4 Hz),
 * y_ref from dp54 at rtol 1e-14 (itself good to ~1e-14 m here, checked
 * against rk4-aligned at 5e-8 s).
 *
 * What the measurements show (and the tests hold):
 *  - where every ball stays in contact (preload, clearance -20 um), the
 *    right-hand side is smooth between defect edges and rk4-aligned is a
 *    4th-order method through the edges: error ratio 16.0 per halving;
 *    plain rk4, whose steps straddle the edges, is 1st order there;
 *  - with clearance, balls leave and regain contact every ball pass.  The
 *    force K delta^1.5 is only C^1 at delta = 0, so a fixed step containing
 *    a contact change has a local error O(h^2.5) whatever the step's
 *    alignment (an endpoint singularity defeats a polynomial rule too), and
 *    the global error is O(h^2.5) with an erratic constant: ratios per
 *    halving scatter between 2 and 36, the order over a 16x range of steps
 *    comes out 2.2-3.0.  Edge alignment cannot fix this; only shorter
 *    steps near each contact change can, which dp54's error control does.
 */
#include "bs_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bearingsim/bearingsim.h"
#include "bearingsim/convergence.h"

static void base(bs_scenario *sc, int shape, double ld_mm, double clearance_um)
{
	bs_scenario_default(sc);
	sc->defect.shape = shape;
	if (ld_mm > 0)
		sc->defect.length = ld_mm * 1e-3;
	sc->bearing.clearance = clearance_um * 1e-6;
	sc->solver.duration = 0.1;
	sc->analysis.window_start = 0.05;
	sc->analysis.sample_rate = 1e4;
}

static void run_trace(const bs_scenario *sc, bs_trace *tr)
{
	bs_error err;
	bs_derived d;
	if (bs_scenario_validate(sc, &err) || bs_derive(sc, &d, &err))
		fail_msg("scenario: %s", err.msg);
	bs_sim *sim = bs_sim_new(sc, &d, &err);
	if (!sim || bs_sim_advance(sim, INFINITY, &err))
		fail_msg("run: %s", err.msg);
	bs_sim_take_trace(sim, tr);
	bs_sim_free(sim);
}

static double max_err(const bs_trace *a, const bs_trace *ref)
{
	double e = 0;
	for (size_t k = 0; k < a->n; k++)
		e = fmax(e, fabs(a->y[k] - ref->y[k]));
	return e;
}

/* Errors of method at steps h0, h0/2, ... (n of them) against dp54 1e-14. */
static void errors(const bs_scenario *sc, int method, double h0, int n, double *e)
{
	bs_scenario r = *sc;
	r.solver.method = BS_METHOD_DP54;
	r.solver.rtol = 1e-14;
	r.solver.atol = 1e-19;
	bs_trace ref;
	run_trace(&r, &ref);
	double h = h0;
	for (int i = 0; i < n; i++, h /= 2) {
		bs_scenario a = *sc;
		a.solver.method = method;
		a.solver.step = h;
		bs_trace tr;
		run_trace(&a, &tr);
		e[i] = max_err(&tr, &ref);
		print_message("  h %.4g s: max |y - y_ref| %.3e m%s", h, e[i], i ? "" : "\n");
		if (i)
			print_message(", ratio %.2f\n", e[i - 1] / e[i]);
		bs_trace_done(&tr);
	}
	bs_trace_done(&ref);
}

/* All balls in contact: rk4-aligned is 4th order through the defect edges. */
static void test_rk4_aligned_order_smooth(void **state)
{
	(void)state;
	static const struct { int shape; double ld; } cases[] = {
		{ BS_DEFECT_NONE, 0 },
		{ BS_DEFECT_RECTANGULAR, 0.05 },
		{ BS_DEFECT_RECTANGULAR, 0.25 },
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		bs_scenario sc;
		base(&sc, cases[i].shape, cases[i].ld, -20);
		print_message("preloaded, shape %d, Ld %.2f mm, rk4-aligned:\n", cases[i].shape,
			      cases[i].ld);
		double e[4];
		errors(&sc, BS_METHOD_RK4_ALIGNED, 1e-5, 4, e);
		for (int k = 1; k < 4; k++)
			CHECK_RANGE(e[k - 1] / e[k], 15.0, 17.0);
	}
}

/* Plain rk4 straddles the rectangular jumps: first order, which is why the
 * aligned scheme exists. */
static void test_rk4_straddling_edges_is_first_order(void **state)
{
	(void)state;
	bs_scenario sc;
	base(&sc, BS_DEFECT_RECTANGULAR, 0.25, -20);
	print_message("preloaded, rectangular 0.25 mm, plain rk4:\n");
	double e[3];
	errors(&sc, BS_METHOD_RK4, 1e-5, 3, e);
	for (int k = 1; k < 3; k++)
		CHECK_RANGE(e[k - 1] / e[k], 0.5, 8.0);
}

/*
 * With clearance (the real cases): contact loss limits rk4-aligned to about
 * order 2.5.  Measured over 1e-5 .. 6.25e-7 s (16x): the error falls
 * 410-4400-fold, an observed order of 2.17-3.03, with ratios per halving
 * between 1.8 and 36.  Held: order in [1.8, 3.5], and every halving still
 * reduces the error (ratio > 1.3).  A ratio of 16 is not reachable here
 * by any fixed-step scheme; see the file comment.
 */
static void test_rk4_aligned_order_contact_loss(void **state)
{
	(void)state;
	static const struct { int shape; double ld; } cases[] = {
		{ BS_DEFECT_NONE, 0 },
		{ BS_DEFECT_RECTANGULAR, 0.05 },
		{ BS_DEFECT_RECTANGULAR, 0.25 },
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		bs_scenario sc;
		base(&sc, cases[i].shape, cases[i].ld, 12.5);
		print_message("clearance 12.5 um, shape %d, Ld %.2f mm, rk4-aligned:\n",
			      cases[i].shape, cases[i].ld);
		double e[5];
		errors(&sc, BS_METHOD_RK4_ALIGNED, 1e-5, 5, e);
		double order = log2(e[0] / e[4]) / 4;
		print_message("  observed order over 1e-5 .. 6.25e-7 s: %.2f\n", order);
		CHECK_RANGE(order, 1.8, 3.5);
		for (int k = 1; k < 5; k++)
			CHECK_RANGE(e[k - 1] / e[k], 1.3, 64);
	}
}

static void test_refine(void **state)
{
	(void)state;
	bs_scenario sc, f;
	bs_error err;
	bs_scenario_default(&sc);
	sc.solver.method = BS_METHOD_RK4;
	assert_int_equal(bs_convergence_refine(&sc, &f, &err), BS_OK);
	assert_true(f.solver.step == sc.solver.step / 2);
	assert_true(f.analysis.sample_rate == 1 / sc.solver.step); /* pinned */
	sc.solver.method = BS_METHOD_DP54;
	sc.solver.rtol = 1e-10;
	sc.solver.atol = 1e-15;
	assert_int_equal(bs_convergence_refine(&sc, &f, &err), BS_OK);
	assert_true(fabs(f.solver.rtol - 1e-12) < 1e-27 && fabs(f.solver.atol - 1e-17) < 1e-32);
	assert_true(f.solver.step == sc.solver.step);
	sc.solver.rtol = 1e-13; /* only tenfold room left above the finest 1e-14 */
	assert_int_equal(bs_convergence_refine(&sc, &f, &err), BS_OK);
	assert_true(fabs(f.solver.rtol - 1e-14) < 1e-29 && fabs(f.solver.atol - 1e-16) < 1e-31);
	sc.solver.rtol = 1e-14;
	assert_int_equal(bs_convergence_refine(&sc, &f, &err), BS_ERR_RANGE);
	assert_string_equal(err.key, "solver.rtol");
}

static const bs_convergence_metric *metric(const bs_convergence *c, const char *key)
{
	for (size_t k = 0; k < c->n_metrics; k++)
		if (strcmp(c->defs[k].key, key) == 0)
			return &c->metric[k];
	fail_msg("no metric %s", key);
	return NULL;
}

static void show(const char *what, const bs_convergence *c)
{
	print_message("%s: %s; change PTPY %.2e, PTPAY %.2e, RMS y'' %.2e\n", what,
		      c->converged ? "converged" : "NOT converged",
		      metric(c, "y_ptp")->relative_change, metric(c, "acc_ptp")->relative_change,
		      metric(c, "acc_rms")->relative_change);
}

/*
 * The done-when: half-sine 0.5 mm, dp54 from the default rtol 1e-13
 * to 1e-14 (atol_m automatic, rtol x 10 um) changes PTPY, PTPAY and RMS of
 * y'' by < 0.1 % over the paper's 0.7 s.  Measured: 3e-5, 1e-5, 1e-5.  (At
 * 1e-12 the chaotic transient in the window leaves 0.1-0.2 % in PTPY,
 * depending on round-off: why 1e-13 is the default.)
 */
static void test_halfsine_converges(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_scenario_default(&sc);
	sc.defect.shape = BS_DEFECT_HALFSINE;
	sc.solver.method = BS_METHOD_DP54;
	sc.solver.rtol = 1e-13;
	sc.solver.atol = 0;
	bs_convergence c;
	bs_error err;
	if (bs_convergence_run(&sc, 0, NULL, &c, &err))
		fail_msg("%s", err.msg);
	show("half-sine 0.5 mm, dp54 1e-13 vs 1e-14", &c);
	assert_true(metric(&c, "y_ptp")->converged);
	assert_true(metric(&c, "acc_ptp")->converged);
	assert_true(metric(&c, "acc_rms")->converged);
	CHECK_RANGE(metric(&c, "y_ptp")->fine * 1e6, 4.74, 4.76);
	assert_true(c.fine_stats.steps > c.coarse_stats.steps);
	bs_convergence_done(&c);
}

/* ... and the paper's scheme is not converged there: halving its step moves
 * PTPY by tens of percent (2.735 um at 1e-5 s). */
static void test_paper_scheme_not_converged(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_scenario_default(&sc);
	sc.solver.method = BS_METHOD_RK4; /* the paper's scheme */
	sc.defect.shape = BS_DEFECT_HALFSINE;
	bs_convergence c;
	bs_error err;
	if (bs_convergence_run(&sc, 0, NULL, &c, &err))
		fail_msg("%s", err.msg);
	show("half-sine 0.5 mm, rk4 1e-5 vs 5e-6", &c);
	assert_false(c.converged);
	CHECK_RANGE(metric(&c, "y_ptp")->coarse * 1e6, 2.73, 2.74);
	assert_true(metric(&c, "y_ptp")->relative_change > 0.01);
	assert_true(metric(&c, "line_frequency")->converged);
	bs_convergence_done(&c);
}

/* A periodic case converges at the default tolerance. */
static void test_normal_converges(void **state)
{
	(void)state;
	bs_scenario sc;
	base(&sc, BS_DEFECT_NONE, 0, 12.5);
	sc.analysis.sample_rate = 0;
	sc.solver.method = BS_METHOD_DP54;
	sc.solver.atol = 1e-15;
	bs_convergence c;
	bs_error err;
	if (bs_convergence_run(&sc, 0, NULL, &c, &err))
		fail_msg("%s", err.msg);
	show("normal bearing 0.1 s, dp54 1e-10 vs 1e-12", &c);
	assert_true(c.converged);
	assert_true(metric(&c, "y_ptp")->relative_change < 1e-5);
	bs_convergence_done(&c);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_rk4_aligned_order_smooth),
		cmocka_unit_test(test_rk4_straddling_edges_is_first_order),
		cmocka_unit_test(test_rk4_aligned_order_contact_loss),
		cmocka_unit_test(test_refine),
		cmocka_unit_test(test_halfsine_converges),
		cmocka_unit_test(test_paper_scheme_not_converged),
		cmocka_unit_test(test_normal_converges),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
