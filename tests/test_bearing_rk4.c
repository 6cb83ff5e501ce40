/*
 * test_bearing_rk4.c - the fused rk4 kernel (bearing_rk4.h) against the
 * generic stepper it stands in for: whole traces, final states and solver
 * statistics must agree to the last bit, for every defect shape and
 * location, several defects, slip, the closed-form membership shortcut
 * around defects of every width, sample rates on and off the step ends,
 * advances in odd pieces, spans that end off the grid, and divergence.
 */
#include "bs_test.h"

#include <math.h>
#include <string.h>

#include "core/bearing_rk4.h"
#include "core/sim_internal.h"

/* sc simulated to the end in advances of `piece` s (INFINITY: one), by the
 * fused path or the generic one.  Returns the status of the last advance. */
static int simulate(const bs_scenario *sc, int generic, double piece, bs_sim **out,
		    bs_error *err)
{
	bs_sim *sim = bs_test_sim(sc);
	sim->generic_only = generic;
	int rc = BS_OK;
	while (!bs_sim_done(sim) && rc == BS_OK)
		rc = bs_sim_advance(sim, isinf(piece) ? INFINITY : bs_sim_time(sim) + piece, err);
	*out = sim;
	return rc;
}

static void assert_same_array(const double *a, const double *b, size_t n, const char *what)
{
	for (size_t i = 0; i < n; i++)
		if (memcmp(&a[i], &b[i], sizeof a[i]) != 0)
			fail_msg("%s[%zu]: fused %.17g, generic %.17g", what, i, a[i], b[i]);
}

/* The fused and the generic path give the same bits for sc. */
static void check_same(const bs_scenario *sc, double piece)
{
	bs_sim *f, *g;
	bs_error ef, eg;
	int rf = simulate(sc, 0, piece, &f, &ef), rg = simulate(sc, 1, piece, &g, &eg);
	assert_int_equal(bs_bearing_rk4_serves(f), sc->solver.method == BS_METHOD_RK4 &&
						   !sc->path.enabled);
	assert_int_equal(rf, rg);
	if (rf)
		assert_string_equal(ef.msg, eg.msg);
	const bs_trace *a = bs_sim_trace(f), *b = bs_sim_trace(g);
	assert_int_equal(bs_sim_samples(f), bs_sim_samples(g));
	size_t n = bs_sim_samples(f);
	assert_same_array(a->x, b->x, n, "x");
	assert_same_array(a->y, b->y, n, "y");
	assert_same_array(a->vx, b->vx, n, "vx");
	assert_same_array(a->vy, b->vy, n, "vy");
	assert_same_array(a->ax, b->ax, n, "ax");
	assert_same_array(a->ay, b->ay, n, "ay");
	double sf[4], sg[4];
	bs_sim_state(f, sf);
	bs_sim_state(g, sg);
	assert_memory_equal(sf, sg, sizeof sf);
	bs_solver_stats tf, tg;
	bs_sim_stats(f, &tf);
	bs_sim_stats(g, &tg);
	assert_int_equal(tf.steps, tg.steps);
	assert_int_equal(tf.evaluations, tg.evaluations);
	assert_int_equal(tf.edges, tg.edges);
	assert_memory_equal(&tf.step_min, &tg.step_min, sizeof tf.step_min);
	assert_memory_equal(&tf.step_max, &tg.step_max, sizeof tf.step_max);
	bs_sim_free(f);
	bs_sim_free(g);
}

/* The paper's case and its neighbours, at the paper's sampling. */
static void paper_cases_are_bit_identical(void **state)
{
	(void)state;
	const char *shape[] = { "defect.shape=halfsine", "defect.shape=rectangular",
				"defect.shape=none" };
	for (int i = 0; i < 3; i++) {
		bs_scenario sc;
		bs_test_scenario(&sc, "solver.method=rk4", shape[i], NULL);
		check_same(&sc, INFINITY);
	}
	bs_scenario sc;
	bs_test_scenario(&sc, "solver.method=rk4", "defect.length_mm=2.3", NULL); /* wide */
	check_same(&sc, INFINITY);
	bs_test_scenario(&sc, "solver.method=rk4", "solver.step_s=1e-6", "solver.duration_s=0.05",
			 "analysis.window_start_s=0.02", NULL);
	check_same(&sc, INFINITY);
}

static void locations_and_slip_are_bit_identical(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_test_scenario(&sc, "solver.method=rk4", "defect.location=inner", NULL);
	check_same(&sc, INFINITY);
	bs_test_scenario(&sc, "solver.method=rk4", "defect.location=ball", NULL);
	check_same(&sc, INFINITY);
	/* Slip: every table exact, none turned. */
	bs_test_scenario(&sc, "solver.method=rk4", "slip.jitter_pct=1.5", "slip.mean_pct=1",
			 "solver.duration_s=0.2", "analysis.window_start_s=0.1", NULL);
	check_same(&sc, INFINITY);
	/* A cage that starts turned (initial.cage_deg). */
	bs_test_scenario(&sc, "solver.method=rk4", "initial.cage_deg=17", NULL);
	check_same(&sc, INFINITY);
	/* A second defect, as a file's defect list gives it. */
	bs_test_scenario(&sc, "solver.method=rk4", NULL);
	sc.more_defects[0] = sc.defect;
	sc.more_defects[0].angle = 4.0;
	sc.more_defects[0].length = 1.2e-3;
	sc.n_more_defects = 1;
	check_same(&sc, INFINITY);
}

/* The closed-form shortcut around narrow and wide outer-race defects at
 * several angles, and with three at once: every table it skips must be
 * one the full tests leave empty. */
static void shortcut_tables_are_bit_identical(void **state)
{
	(void)state;
	const char *length[] = { "defect.length_mm=0.05", "defect.length_mm=1", "defect.length_mm=2" };
	const char *angle[] = { "defect.angle_deg=0", "defect.angle_deg=123.4", "defect.angle_deg=359.9" };
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			bs_scenario sc;
			bs_test_scenario(&sc, "solver.method=rk4", length[i], angle[j],
					 "solver.duration_s=0.12", "analysis.window_start_s=0.02",
					 NULL);
			check_same(&sc, INFINITY);
		}
	bs_scenario sc;
	bs_test_scenario(&sc, "solver.method=rk4", "defect.shape=rectangular",
			 "solver.duration_s=0.2", "analysis.window_start_s=0.1", NULL);
	for (int k = 0; k < 2; k++) {
		sc.more_defects[k] = sc.defect;
		sc.more_defects[k].angle = 1.0 + 2.1 * k;
		sc.more_defects[k].length = (0.3 + 0.9 * k) * 1e-3;
	}
	sc.n_more_defects = 2;
	check_same(&sc, INFINITY);
}

/* Samples every other step end, at half steps (the step's own middle
 * table) and between steps (dense output); chunks that stop anywhere. */
static void sampling_and_pieces_are_bit_identical(void **state)
{
	(void)state;
	const char *rate[] = { "analysis.sample_rate_hz=50000", "analysis.sample_rate_hz=200000",
			       "analysis.sample_rate_hz=30000" };
	for (int i = 0; i < 3; i++) {
		bs_scenario sc;
		bs_test_scenario(&sc, "solver.method=rk4", rate[i], "solver.duration_s=0.1",
				 "analysis.window_start_s=0.05", NULL);
		check_same(&sc, INFINITY);
	}
	bs_scenario sc;
	bs_test_scenario(&sc, "solver.method=rk4", "solver.duration_s=0.1",
			 "analysis.window_start_s=0.05", NULL);
	check_same(&sc, 0.0012345);
	check_same(&sc, 3e-5);
	/* A span that is not a whole number of steps: a short last step. */
	bs_test_scenario(&sc, "solver.method=rk4", "solver.duration_s=0.0700037",
			 "analysis.window_start_s=0.03", NULL);
	check_same(&sc, INFINITY);
}

/* The same error, at the same step, with the same words. */
static void divergence_is_reported_alike(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_test_scenario(&sc, "solver.method=rk4", "solver.step_s=0.001", "solver.duration_s=0.5",
			 "analysis.window_start_s=0.1", "analysis.sample_rate_hz=1000", NULL);
	bs_sim *f;
	bs_error err;
	assert_int_equal(simulate(&sc, 0, INFINITY, &f, &err), BS_ERR_DIVERGED);
	bs_sim_free(f);
	check_same(&sc, INFINITY);
}

/* Methods the kernel does not serve keep the generic path. */
static void other_methods_are_not_served(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_test_scenario(&sc, "solver.method=rk4-aligned", "solver.duration_s=0.05",
			 "analysis.window_start_s=0.02", NULL);
	check_same(&sc, INFINITY);
	bs_test_scenario(&sc, "solver.method=rk4", "path.enabled=on", "solver.step_s=5e-6",
			 "solver.duration_s=0.05",
			 "analysis.window_start_s=0.02", NULL);
	check_same(&sc, INFINITY);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(paper_cases_are_bit_identical),
		cmocka_unit_test(locations_and_slip_are_bit_identical),
		cmocka_unit_test(shortcut_tables_are_bit_identical),
		cmocka_unit_test(sampling_and_pieces_are_bit_identical),
		cmocka_unit_test(divergence_is_reported_alike),
		cmocka_unit_test(other_methods_are_not_served),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
