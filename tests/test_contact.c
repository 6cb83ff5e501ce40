/*
 * test_contact.c - bs_contact_fraction against its definition: bs_model_eval
 * at every sample of the window, counted.  The rotation shortcut
 * (contact.c) must give the same count on runs that touch all the time,
 * part of the time and never, with one defect or several, under preload, and
 * on the locations that take the full evaluation.
 */
#include "bs_test.h"

#include <math.h>

#include "bearingsim/caveats.h"
#include "bearingsim/model.h"

static double by_definition(const bs_result *r)
{
	bs_model m;
	bs_model_init(&m, &r->scenario, &r->derived);
	size_t touching = 0;
	for (size_t k = 0; k < r->trace.n; k++) {
		double s[4] = { r->trace.x[k], r->trace.y[k], r->trace.vx[k], r->trace.vy[k] }, ds[4];
		touching += bs_model_eval(&m, bs_trace_time(&r->trace, k), s, ds) > 0;
	}
	return (double)touching / (double)r->trace.n;
}

static void check(const char *a, const char *b, const char *c, double lo, double hi)
{
	bs_scenario sc;
	bs_result r;
	bs_test_scenario(&sc, "solver.method=rk4", "solver.duration_s=0.3",
			 "analysis.window_start_s=0.1", a, b, c, NULL);
	bs_test_run(&sc, &r);
	double fast = bs_contact_fraction(&r.scenario, &r.derived, &r.trace);
	print_message("%s %s %s: %.6f\n", a ? a : "", b ? b : "", c ? c : "", fast);
	assert_true(fast == by_definition(&r));
	assert_true(fast == r.contact_fraction);
	CHECK_RANGE(fast, lo, hi);
	bs_result_done(&r);
}

static void paper_case(void **state)
{
	(void)state;
	check(NULL, NULL, NULL, 0.99, 1);
}

static void large_rectangular_defect(void **state)
{
	(void)state;
	check("defect.shape=rectangular", "defect.length_mm=2", NULL, 0.5, 1);
}

static void part_time_contact(void **state)
{
	(void)state;
	/* a light load in a wide clearance: the shaft leaves the balls at times */
	check("load.radial_n=2", "bearing.clearance_um=40", "defect.length_mm=2", 0.01, 0.999);
}

static void no_load(void **state)
{
	(void)state;
	check("load.radial_n=0", NULL, NULL, 0, 0.999);
}

static void preload(void **state)
{
	(void)state;
	check("bearing.clearance_um=-2", NULL, NULL, 1, 1);
}

static void inner_race_takes_the_definition(void **state)
{
	(void)state;
	check("defect.location=inner", NULL, NULL, 0.999, 1);
}

static void several_outer_defects(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_result r;
	bs_test_scenario(&sc, "solver.method=rk4", "solver.duration_s=0.3",
			 "analysis.window_start_s=0.1", "defect.length_mm=1.5", NULL);
	sc.n_more_defects = 1;
	sc.more_defects[0] = sc.defect;
	sc.more_defects[0].angle = 250 * M_PI / 180;
	bs_test_run(&sc, &r);
	double fast = bs_contact_fraction(&r.scenario, &r.derived, &r.trace);
	assert_true(fast == by_definition(&r));
	bs_result_done(&r);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(paper_case),
		cmocka_unit_test(large_rectangular_defect),
		cmocka_unit_test(part_time_contact),
		cmocka_unit_test(no_load),
		cmocka_unit_test(preload),
		cmocka_unit_test(inner_race_takes_the_definition),
		cmocka_unit_test(several_outer_defects),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
