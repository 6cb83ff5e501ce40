/*
 * test_bearing_rk4_lanes.c - the lanes kernel (bearing_rk4_lanes.h): a group
 * of members advanced side by side must leave every member's trace, state
 * and statistics bit-identical to advancing it alone, on both instruction
 * sets, for every defect shape and location, several defects, preload, odd
 * group sizes, odd pieces and divergence; bs_run_group's results must be
 * bs_run's; a chaos ensemble must not depend on how its members are grouped.
 */
#include "bs_test.h"

#include <math.h>
#include <string.h>

#include "bearingsim/ensemble.h"
#include "core/bearing_rk4_lanes.h"
#include "core/sim_internal.h"

/* Chaos-ensemble members 0 .. n-1 of base. */
static void members(const bs_scenario *base, int n, bs_scenario *sc)
{
	bs_ensemble_opts o;
	bs_ensemble_opts_default(&o);
	o.perturbation = 1e-3;
	for (int i = 0; i < n; i++)
		bs_ensemble_member(base, &o, i, &sc[i]);
}

static void assert_same(const double *a, const double *b, size_t n, const char *what, int member)
{
	for (size_t i = 0; i < n; i++)
		if (memcmp(&a[i], &b[i], sizeof a[i]) != 0)
			fail_msg("member %d %s[%zu]: lanes %.17g, alone %.17g", member, what, i,
				 a[i], b[i]);
}

/* n members of base in a group on isa against each alone; the group's status. */
static int check_group(const bs_scenario *base, int n, bs_lanes_isa isa, double piece,
		       int *failed)
{
	bs_scenario sc[BS_LANES_MAX];
	bs_sim *g[BS_LANES_MAX], *a[BS_LANES_MAX];
	members(base, n, sc);
	for (int i = 0; i < n; i++) {
		g[i] = bs_test_sim(&sc[i]);
		g[i]->lanes_isa = isa;
		a[i] = bs_test_sim(&sc[i]);
	}
	assert_true(bs_bearing_rk4_lanes_compatible(g, n));
	bs_error err[BS_LANES_MAX];
	int rc = BS_OK;
	*failed = -1;
	while (!rc && !bs_sim_done(g[0]))
		rc = bs_sim_advance_group(g, n, isinf(piece) ? INFINITY : bs_sim_time(g[0]) + piece,
					  failed, err);
	int lowest = -1, rc_alone = BS_OK;
	for (int i = 0; i < n; i++) {
		bs_error e;
		int r = BS_OK;
		while (!r && !bs_sim_done(a[i]))
			r = bs_sim_advance(a[i], INFINITY, &e);
		if (r && lowest < 0) {
			lowest = i;
			rc_alone = r;
			if (rc)
				assert_string_equal(err[*failed].msg, e.msg);
		}
	}
	assert_int_equal(rc, rc_alone);
	assert_int_equal(*failed, lowest);
	for (int i = 0; i < n && !rc; i++) {
		const bs_trace *x = bs_sim_trace(g[i]), *y = bs_sim_trace(a[i]);
		size_t k = bs_sim_samples(a[i]);
		assert_int_equal(bs_sim_samples(g[i]), k);
		assert_same(x->x, y->x, k, "x", i);
		assert_same(x->y, y->y, k, "y", i);
		assert_same(x->vx, y->vx, k, "vx", i);
		assert_same(x->vy, y->vy, k, "vy", i);
		assert_same(x->ax, y->ax, k, "ax", i);
		assert_same(x->ay, y->ay, k, "ay", i);
		double sg[4], sa[4];
		bs_sim_state(g[i], sg);
		bs_sim_state(a[i], sa);
		assert_memory_equal(sg, sa, sizeof sg);
		bs_solver_stats tg, ta;
		bs_sim_stats(g[i], &tg);
		bs_sim_stats(a[i], &ta);
		assert_int_equal(tg.steps, ta.steps);
		assert_int_equal(tg.evaluations, ta.evaluations);
		assert_memory_equal(&tg.step_min, &ta.step_min, sizeof tg.step_min);
		assert_memory_equal(&tg.step_max, &ta.step_max, sizeof tg.step_max);
	}
	for (int i = 0; i < n; i++) {
		bs_sim_free(g[i]);
		bs_sim_free(a[i]);
	}
	return rc;
}

/* Every instruction set this processor has; groups wider than a loop go in several. */
static void both_isas(const bs_scenario *sc, int n, double piece)
{
	static const bs_lanes_isa isa[] = { BS_LANES_PORTABLE, BS_LANES_AVX2, BS_LANES_AVX512,
					    BS_LANES_SINGLE };
	for (size_t k = 0; k < sizeof isa / sizeof isa[0]; k++) {
		int failed;
		if (bs_lanes_isa_available(isa[k]))
			assert_int_equal(check_group(sc, n, isa[k], piece, &failed), BS_OK);
	}
}

static void rk4(bs_scenario *sc, const char *a, const char *b)
{
	bs_test_scenario(sc, "solver.method=rk4", "solver.duration_s=0.2",
			 "analysis.window_start_s=0.05", a, b, NULL);
}

static void paper_case_in_lanes(void **state)
{
	(void)state;
	bs_scenario sc;
	rk4(&sc, NULL, NULL);
	for (int n = 1; n <= BS_LANES_MAX; n++)
		both_isas(&sc, n, INFINITY);
	both_isas(&sc, 3, 0.0012345); /* advances that end between grid points */
	both_isas(&sc, 7, 0.0012345);
}

static void shapes_and_locations_in_lanes(void **state)
{
	(void)state;
	bs_scenario sc;
	rk4(&sc, "defect.shape=rectangular", "defect.length_mm=2");
	both_isas(&sc, BS_LANES_MAX, INFINITY);
	rk4(&sc, "defect.location=inner", NULL);
	both_isas(&sc, 4, INFINITY);
	rk4(&sc, "defect.location=ball", "defect.length_mm=1");
	both_isas(&sc, 4, INFINITY);
	rk4(&sc, "bearing.clearance_um=-2", NULL);
	both_isas(&sc, 2, INFINITY);
	rk4(&sc, "defect.shape=none", NULL);
	both_isas(&sc, 4, INFINITY);
	rk4(&sc, "defect.length_mm=1.5", NULL);
	sc.n_more_defects = 1;
	sc.more_defects[0] = sc.defect;
	sc.more_defects[0].angle = 250 * M_PI / 180;
	both_isas(&sc, 4, INFINITY);
}

static void divergence_names_the_lowest_member(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_test_scenario(&sc, "solver.method=rk4", "solver.step_s=0.001", "solver.duration_s=0.5",
			 "analysis.window_start_s=0.1", NULL);
	int failed;
	assert_int_equal(check_group(&sc, 4, BS_LANES_PORTABLE, INFINITY, &failed),
			 BS_ERR_DIVERGED);
	assert_int_equal(check_group(&sc, 6, bs_lanes_isa_chosen(), INFINITY, &failed),
			 BS_ERR_DIVERGED);
}

static void incompatible_groups_are_refused(void **state)
{
	(void)state;
	bs_scenario sc[2];
	rk4(&sc[0], NULL, NULL);
	rk4(&sc[1], "load.radial_n=120", NULL);
	bs_sim *s[2] = { bs_test_sim(&sc[0]), bs_test_sim(&sc[1]) };
	assert_false(bs_bearing_rk4_lanes_compatible(s, 2));
	bs_sim_free(s[1]);
	rk4(&sc[1], "analysis.sample_rate_hz=50000", NULL);
	s[1] = bs_test_sim(&sc[1]);
	assert_false(bs_bearing_rk4_lanes_compatible(s, 2));
	bs_sim_free(s[1]);
	rk4(&sc[1], "slip.jitter_pct=1", NULL);
	s[1] = bs_test_sim(&sc[1]);
	assert_false(bs_bearing_rk4_lanes_compatible(s, 2));
	bs_sim_free(s[1]);
	rk4(&sc[1], "initial.cage_deg=10", NULL);
	s[1] = bs_test_sim(&sc[1]);
	assert_false(bs_bearing_rk4_lanes_compatible(s, 2));
	bs_sim_free(s[1]);
	bs_sim_free(s[0]);
}

/* bs_run_group gives bs_run's metrics, bit for bit, compatible or not. */
static void run_group_is_bs_run(void **state)
{
	(void)state;
	bs_scenario base, sc[BS_RUN_GROUP_MAX];
	const bs_scenario *each[BS_RUN_GROUP_MAX];
	rk4(&base, NULL, NULL);
	members(&base, BS_RUN_GROUP_MAX, sc);
	bs_scenario normal = sc[3];
	bs_scenario odd = sc[3];
	odd.load.radial = 150; /* one incompatible member: the group runs them in turn */
	for (int pass = 0; pass < 3; pass++) {
		sc[3] = pass == 0 ? odd : normal;
		for (int i = 0; i < BS_RUN_GROUP_MAX; i++)
			each[i] = &sc[i];
		int n = pass == 1 ? 3 : BS_RUN_GROUP_MAX;
		bs_result g[BS_RUN_GROUP_MAX];
		bs_error err[BS_RUN_GROUP_MAX];
		int failed;
		assert_int_equal(bs_run_group(each, n, NULL, g, err, &failed), BS_OK);
		for (int i = 0; i < n; i++) {
			bs_result r;
			bs_test_run(&sc[i], &r);
			assert_memory_equal(&g[i].metrics, &r.metrics, sizeof r.metrics);
			assert_true(g[i].contact_fraction == r.contact_fraction);
			assert_int_equal(g[i].caveats.n, r.caveats.n);
			bs_result_done(&r);
			bs_result_done(&g[i]);
		}
	}
}

/* The ensemble's numbers do not depend on its jobs, hence on its groups. */
static void ensemble_is_the_same_in_any_groups(void **state)
{
	(void)state;
	bs_scenario sc;
	rk4(&sc, NULL, NULL);
	bs_ensemble_opts o;
	bs_ensemble_opts_default(&o);
	o.members = 9;
	bs_ensemble e[3];
	bs_error err;
	int jobs[3] = { 1, 3, 9 }; /* groups of 4, 3 and 1 */
	for (int k = 0; k < 3; k++) {
		o.jobs = jobs[k];
		assert_int_equal(bs_ensemble_run(&sc, &o, NULL, &e[k], &err), BS_OK);
	}
	for (int k = 1; k < 3; k++)
		for (int i = 0; i < o.members; i++)
			assert_memory_equal(&e[k].member[i], &e[0].member[i], sizeof e[0].member[i]);
	for (int k = 0; k < 3; k++)
		bs_ensemble_done(&e[k]);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(paper_case_in_lanes),
		cmocka_unit_test(shapes_and_locations_in_lanes),
		cmocka_unit_test(divergence_names_the_lowest_member),
		cmocka_unit_test(incompatible_groups_are_refused),
		cmocka_unit_test(run_group_is_bs_run),
		cmocka_unit_test(ensemble_is_the_same_in_any_groups),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
