/*
 * test_locations.c - defects on the inner race and on a ball: drops and
 * spans in closed form, the defect's motion (with the shaft, with the
 * ball's spin), the derived fault line, and the envelope spectra the
 * physics gives: BPFI with +/-1x sidebands from the load zone, 2xBSF with
 * the cage's FTF modulation.
 */
#include "bs_test.h"

#include <math.h>
#include <stdlib.h>

static void closed_form_drops(void **state)
{
	(void)state;
	/* Inner race Ri = 16 mm, Rb = 5.75 mm, Ld = 0.5 mm. */
	double ri = 16e-3, rb = 5.75e-3, h = 0.25e-3;
	double want = (ri + rb) - sqrt(ri * ri - h * h) - sqrt(rb * rb - h * h);
	assert_rel(bs_defect_drop_inner(32e-3, 11.5e-3, 0.5e-3), want, 1e-12);
	CHECK_RANGE(want, 7.38e-6, 7.40e-6);
	assert_true(isnan(bs_defect_drop_inner(32e-3, 11.5e-3, 12e-3)));

	bs_scenario sc;
	bs_scenario_default(&sc);
	double o, i;
	bs_defect_drop_ball(&sc.bearing, 0.5e-3, &o, &i);
	double sag_b = rb - sqrt(rb * rb - h * h);
	double sag_o = 27.5e-3 - sqrt(27.5e-3 * 27.5e-3 - h * h);
	double sag_i = ri - sqrt(ri * ri - h * h);
	assert_rel(o, sag_b - sag_o, 1e-12);
	assert_rel(i, sag_b + sag_i, 1e-12);
	assert_true(i > o && o > 0);
}

static void derived_follows_the_location(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_derived d;
	bs_test_scenario(&sc, "defect.location=inner", NULL);
	assert_int_equal(bs_derive(&sc, &d, NULL), BS_OK);
	assert_rel(d.fault_frequency, d.freq.bpfi, 0);
	assert_string_equal(d.fault_name, "BPFI");
	assert_rel(d.defect_span, 2 * asin(0.5 / 16), 1e-12);
	assert_rel(d.defect_duration, d.defect_span / (d.omega_shaft - d.omega_cage), 1e-12);
	assert_rel(d.dmax, bs_defect_drop_inner(32e-3, 11.5e-3, 0.5e-3), 1e-12);

	bs_test_scenario(&sc, "defect.location=ball", NULL);
	assert_int_equal(bs_derive(&sc, &d, NULL), BS_OK);
	assert_rel(d.fault_frequency, d.freq.bsf2, 0);
	assert_rel(d.omega_spin, 2 * M_PI * d.freq.bsf, 1e-12);
	assert_rel(d.defect_span, 2 * asin(0.5 / 5.75), 1e-12);
	assert_true(d.dmax_inner_race > d.dmax);

	bs_test_scenario(&sc, "defect.location=outer", NULL);
	assert_int_equal(bs_derive(&sc, &d, NULL), BS_OK);
	assert_rel(d.fault_frequency, d.freq.bpfo, 0);
	assert_rel(d.dmax_inner_race, 0, 0);
	bs_test_scenario(&sc, "defect.shape=none", "defect.location=inner", NULL);
	assert_int_equal(bs_derive(&sc, &d, NULL), BS_OK);
	assert_string_equal(d.fault_name, "BPFO"); /* one name: VCF is BPFO */
}

/* The model of the default scenario with one or two assignments. */
static void model_of(const char *a, const char *b, bs_derived *d, bs_model *m)
{
	bs_scenario sc;
	bs_test_scenario(&sc, a, b, NULL);
	bs_derive(&sc, d, NULL);
	bs_model_init(m, &sc, d);
}

/* The inner defect turns with the shaft: a ball is in it exactly when its
 * angle is within half the span of alpha + omega_s t. */
static void inner_defect_turns_with_the_shaft(void **state)
{
	(void)state;
	bs_derived d;
	bs_model m;
	model_of("defect.location=inner", NULL, &d, &m);
	int hits = 0;
	for (int k = 0; k < 20000; k++) {
		double t = k * 1e-5;
		bs_balls b;
		bs_model_balls(&m, t, &b);
		for (int i = 0; i < m.balls; i++) {
			double theta = 2 * M_PI * i / m.balls + d.omega_cage * t;
			double u = remainder(theta - (m.def[0].alpha + d.omega_shaft * t), 2 * M_PI);
			int in = fabs(u) <= m.def[0].half_span * (1 - 1e-9);
			int out = fabs(u) > m.def[0].half_span * (1 + 1e-9);
			if (in)
				hits++;
			if ((in && !(b.in_defect >> i & 1)) || (out && (b.in_defect >> i & 1)))
				fail_msg("t %.6g ball %d: u %.6g, half span %.6g, mask %llx", t, i,
					 u, m.def[0].half_span, (unsigned long long)b.in_defect);
		}
	}
	/* 0.2 s at BPFI, each pass lasting defect_duration */
	CHECK_RANGE(hits * 1e-5, 0.9 * 0.2 * d.freq.bpfi * d.defect_duration,
		    1.1 * 0.2 * d.freq.bpfi * d.defect_duration);
}

/* A ball defect meets a race every half spin turn, on ball 1 only. */
static void ball_defect_meets_both_races(void **state)
{
	(void)state;
	bs_derived d;
	bs_model m;
	model_of("defect.location=ball", "defect.shape=rectangular", &d, &m);
	int entries = 0, was = 0;
	double drops[2] = { 0, 0 };
	for (int k = 0; k < 100000; k++) {
		bs_balls b;
		double t = k * 1e-6;
		bs_model_balls(&m, t, &b);
		assert_true((b.in_defect & ~(uint64_t)1) == 0);
		int in = (int)(b.in_defect & 1);
		if (in && !was) {
			drops[entries % 2] = b.drop[0][0];
			entries++;
		}
		was = in;
	}
	/* 0.1 s at 2 x BSF, alternating outer- and inner-race drops */
	CHECK_RANGE(entries, floor(0.1 * d.freq.bsf2) - 1, ceil(0.1 * d.freq.bsf2) + 1);
	assert_true(fabs(drops[0] - drops[1]) > 0.1 * d.dmax);
	assert_rel(fmin(drops[0], drops[1]), d.dmax, 1e-12);
	assert_rel(fmax(drops[0], drops[1]), d.dmax_inner_race, 1e-12);
}

/* rk4-aligned lands on every edge of every location. */
static void edges_of_every_location(void **state)
{
	(void)state;
	const char *loc[] = { "defect.location=inner", "defect.location=ball" };
	for (int k = 0; k < 2; k++) {
		bs_scenario sc;
		bs_result r;
		bs_test_scenario(&sc, loc[k], "solver.method=rk4-aligned", "solver.duration_s=0.1",
				 "analysis.window_start_s=0.05", NULL);
		bs_test_run(&sc, &r);
		double expect = 2 * r.derived.fault_frequency * 0.1;
		print_message("%s: %ld edges, expected %.1f\n", loc[k], r.stats.edges, expect);
		assert_true(fabs((double)r.stats.edges - expect) <= 2);
		bs_result_done(&r);
	}
}

static int by_value(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return x < y ? -1 : x > y;
}

/* Median of the envelope within +/- 100 Hz of f: the local floor. */
static double local_floor(const bs_spectrum *e, double f)
{
	double v[1024];
	size_t n = 0;
	for (size_t k = 1; k < e->n && n < 1024; k++)
		if (fabs((double)k * e->df - f) <= 100)
			v[n++] = e->amp[k];
	qsort(v, n, sizeof *v, by_value);
	return v[n / 2];
}

/* Largest amplitude in the bins next to f. */
static double line_at(const bs_spectrum *e, double f)
{
	size_t k = (size_t)llround(f / e->df);
	return fmax(e->amp[k], fmax(e->amp[k - 1], e->amp[k + 1]));
}

static double ratio_at(const bs_spectrum *e, double f)
{
	return line_at(e, f) / local_floor(e, f);
}

/*
 * The paper's bearing with only the location changed: solver.duration_s =
 * auto then keeps a 1.8 s window (scenario.h).  At the paper's 0.35 s the
 * response's many incommensurate lines (VCF, shaft, BPFI and their
 * combinations) are not resolved and form the floor: the ratios there are
 * about 4 (BPFI) and 4 (sidebands).
 */
static void run_long(const char *location, bs_result *r)
{
	bs_scenario sc;
	bs_test_scenario(&sc, location, NULL);
	bs_test_run(&sc, r);
	assert_rel(r->scenario.solver.duration, 0.35 + BS_MODULATED_WINDOW_S, 1e-12);
}

/* auto is the paper's span for the outer race and follows the window elsewhere. */
static void auto_span(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_test_scenario(&sc, NULL);
	assert_true(bs_scenario_duration_auto(&sc));
	assert_rel(bs_scenario_duration(&sc), BS_PAPER_SPAN_S, 0);
	bs_test_scenario(&sc, "defect.shape=none", "defect.location=ball", NULL);
	assert_rel(bs_scenario_duration(&sc), BS_PAPER_SPAN_S, 0);
	bs_test_scenario(&sc, "defect.location=inner", "analysis.window_start_s=1", NULL);
	assert_rel(bs_scenario_duration(&sc), 1 + BS_MODULATED_WINDOW_S, 1e-12);
	bs_test_scenario(&sc, "defect.location=ball", "analysis.window_start_s=auto", NULL);
	assert_rel(bs_scenario_duration(&sc), 0.35 + BS_MODULATED_WINDOW_S, 1e-12);
	bs_test_scenario(&sc, "defect.location=inner", "solver.duration_s=0.5", NULL);
	assert_false(bs_scenario_duration_auto(&sc));
	assert_rel(bs_scenario_duration(&sc), 0.5, 0);
	/* a second defect off the outer race lengthens the span too */
	bs_test_scenario(&sc, NULL);
	sc.n_more_defects = 1;
	sc.more_defects[0] = sc.defect;
	sc.more_defects[0].location = BS_LOCATION_INNER;
	assert_rel(bs_scenario_duration(&sc), 0.35 + BS_MODULATED_WINDOW_S, 1e-12);
}

static void inner_race_envelope(void **state)
{
	(void)state;
	bs_result r;
	run_long("defect.location=inner", &r);
	const bs_fault_freqs *f = &r.derived.freq;
	double line = ratio_at(&r.env, f->bpfi);
	double lo = ratio_at(&r.env, f->bpfi - f->shaft), hi = ratio_at(&r.env, f->bpfi + f->shaft);
	print_message("BPFI %.1f x floor, -1x %.1f, +1x %.1f, BPFO %.1f\n", line, lo, hi,
		      ratio_at(&r.env, f->bpfo));
	CHECK_RANGE(line, 10, 1e6);
	CHECK_RANGE(lo, 3, 1e6);
	CHECK_RANGE(hi, 3, 1e6);
	CHECK_RANGE(ratio_at(&r.env, f->bpfo), 0, 3); /* no outer-race line */
	/* the metrics read the line at BPFI */
	CHECK_RANGE(r.metrics.line_frequency, f->bpfi - r.env.df, f->bpfi + r.env.df);
	bs_result_done(&r);
}

static void ball_envelope(void **state)
{
	(void)state;
	bs_result r;
	run_long("defect.location=ball", &r);
	const bs_fault_freqs *f = &r.derived.freq;
	double line = ratio_at(&r.env, f->bsf2), cage = ratio_at(&r.env, f->ftf);
	print_message("2xBSF %.1f x floor, FTF %.1f, BSF %.1f\n", line, cage,
		      ratio_at(&r.env, f->bsf));
	CHECK_RANGE(line, 10, 1e6);
	CHECK_RANGE(cage, 3, 1e6); /* the cage carries the ball through the load zone */
	bs_result_done(&r);
}

static void bad_ball_defects(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_error err;
	bs_test_scenario(&sc, "defect.location=ball", "defect.length_mm=6", NULL);
	assert_int_equal(bs_scenario_validate(&sc, &err), BS_ERR_INVALID);
	assert_string_equal(err.key, "defect.length_mm");
	bs_test_scenario(&sc, "defect.location=ball", "defect.length_mm=6",
			 "defect.span=geometric", NULL);
	assert_int_equal(bs_scenario_validate(&sc, &err), BS_OK);
	bs_test_scenario(&sc, "defect.location=ball", "defect.length_mm=11.5",
			 "defect.span=geometric", NULL);
	assert_int_equal(bs_scenario_validate(&sc, &err), BS_ERR_INVALID);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(closed_form_drops),
		cmocka_unit_test(derived_follows_the_location),
		cmocka_unit_test(inner_defect_turns_with_the_shaft),
		cmocka_unit_test(ball_defect_meets_both_races),
		cmocka_unit_test(edges_of_every_location),
		cmocka_unit_test(auto_span),
		cmocka_unit_test(inner_race_envelope),
		cmocka_unit_test(ball_envelope),
		cmocka_unit_test(bad_ball_defects),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
