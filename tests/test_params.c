/*
 * test_params.c - the parameter table itself (names, units, ranges, offsets)
 * and the accessors every front-end uses.
 */
#include "bs_test.h"

#include <math.h>
#include <string.h>

/* The unit a key's suffix promises, for the suffixes the table uses. */
static const char *unit_for_suffix(const char *key)
{
	static const char *const map[][2] = {
		{ "_mm", "mm" }, { "_um", "um" }, { "_gpa", "GPa" }, { "_deg", "deg" },
		{ "_s", "s" }, { "_hz", "Hz" }, { "_kg", "kg" }, { "_n", "N" },
		{ "_rpm", "r/min" }, { "_ns_per_m", "N s/m" }, { "_mm_per_s", "mm/s" },
		{ "_n_per_m", "N/m" }, { "_pct", "%" }, { "_db", "dB" }, { "_mg", "mg" },
		{ "_m", "m" },
	};
	size_t len = strlen(key), best = 0;
	const char *unit = NULL;
	for (size_t i = 0; i < sizeof map / sizeof map[0]; i++) {
		size_t l = strlen(map[i][0]);
		if (l < len && strcmp(key + len - l, map[i][0]) == 0 && l > best) {
			best = l;
			unit = map[i][1];
		}
	}
	return unit;
}

static void table_is_well_formed(void **state)
{
	(void)state;
	size_t n;
	const bs_param *p = bs_params(&n);
	assert_true(n >= 30);
	for (size_t i = 0; i < n; i++) {
		const char *dot = strchr(p[i].key, '.');
		assert_non_null(dot);                       /* group.name */
		assert_null(strchr(dot + 1, '.'));
		assert_true(p[i].help && strlen(p[i].help) > 10);
		assert_true(p[i].offset < sizeof(bs_scenario));
		assert_true(p[i].min <= p[i].def || (p[i].flags & BS_PARAM_ZERO_AUTO) ||
			    ((p[i].flags & BS_PARAM_AUTO_WORD) && p[i].def == BS_PARAM_AUTO_VALUE));
		assert_true(p[i].def <= p[i].max);
		assert_true(p[i].scale > 0);
		assert_true(p[i].step > 0);
		for (size_t j = 0; j < i; j++) {
			assert_string_not_equal(p[i].key, p[j].key);
			assert_true(p[i].offset != p[j].offset);
		}
		const char *unit = unit_for_suffix(p[i].key);
		if (unit && p[i].type == BS_PARAM_DOUBLE)
			assert_string_equal(p[i].unit, unit);
		if (p[i].type == BS_PARAM_CHOICE) {
			assert_non_null(p[i].choices);
			int count = 0;
			while (p[i].choices[count])
				count++;
			assert_int_equal(count - 1, (int)p[i].max);
		}
		assert_ptr_equal(bs_param_find(p[i].key), &p[i]);
		/* A group's rows are adjacent: a group never starts twice. */
		if (bs_param_starts_group(p, i))
			for (size_t j = 0; j < i; j++)
				assert_false(bs_param_group_length(&p[j]) ==
						     bs_param_group_length(&p[i]) &&
					     strncmp(p[j].key, p[i].key,
						     bs_param_group_length(&p[i])) == 0);
	}
	/* Keys the issue names must exist. */
	static const char *const required[] = {
		"bearing.balls", "bearing.ball_diameter_mm", "bearing.pitch_diameter_mm",
		"bearing.outer_race_diameter_mm", "bearing.inner_race_diameter_mm",
		"bearing.groove_curvature", "bearing.youngs_modulus_gpa", "bearing.poisson_ratio",
		"bearing.clearance_um", "bearing.stiffness", "bearing.damping_ns_per_m",
		"load.mass_kg", "load.radial_n", "speed.shaft_rpm", "defect.shape",
		"defect.length_mm", "defect.depth_mm", "defect.angle_deg", "defect.span",
		"solver.method", "solver.step_s", "solver.duration_s", "analysis.window_start_s",
		"initial.x_um", "initial.y_um",
	};
	for (size_t i = 0; i < sizeof required / sizeof required[0]; i++)
		assert_non_null(bs_param_find(required[i]));
}

static void default_is_the_paper_case(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_scenario_default(&sc);
	assert_int_equal(bs_scenario_validate(&sc, NULL), BS_OK);
	assert_int_equal(sc.bearing.balls, 7);
	assert_rel(sc.bearing.ball_diameter, 11.5e-3, 1e-15);
	assert_rel(sc.bearing.clearance, 12.5e-6, 1e-15);
	assert_rel(sc.defect.angle, 1.5 * M_PI, 1e-15);
	assert_rel(sc.initial.y, 1e-6, 1e-15);
	assert_int_equal(sc.solver.method, BS_METHOD_DP54); /* converged by default */
	assert_rel(sc.solver.rtol, 1e-13, 0);
	assert_int_equal(bs_scenario_window_samples(&sc), 35000);
	assert_rel(bs_scenario_sample_rate(&sc), 1e5, 1e-12);
}

static void set_text_and_format_round_trip(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_error err;
	bs_scenario_default(&sc);
	const bs_param *len = bs_param_find("defect.length_mm");
	assert_int_equal(bs_param_set_text(&sc, len, "1.25", &err), BS_OK);
	assert_rel(sc.defect.length, 1.25e-3, 1e-15);
	char buf[64];
	bs_param_format(&sc, len, buf, sizeof buf);
	assert_string_equal(buf, "1.25");
	assert_int_equal(bs_param_assign(&sc, "defect.shape=rectangular", &err), BS_OK);
	assert_int_equal(sc.defect.shape, BS_DEFECT_RECTANGULAR);
	bs_param_format(&sc, bs_param_find("defect.shape"), buf, sizeof buf);
	assert_string_equal(buf, "rectangular");
	assert_int_equal(bs_param_assign(&sc, "bearing.stiffness=0", &err), BS_OK); /* auto */
}

static void bad_values_are_refused_with_the_range(void **state)
{
	(void)state;
	bs_scenario sc, before;
	bs_error err;
	bs_scenario_default(&sc);
	before = sc;
	assert_int_equal(bs_param_assign(&sc, "defect.length_mm=99", &err), BS_ERR_RANGE);
	assert_string_equal(err.key, "defect.length_mm");
	assert_non_null(strstr(err.msg, "0.001 to 50 mm"));
	assert_int_equal(bs_param_assign(&sc, "defect.length_mm=abc", &err), BS_ERR_PARSE);
	assert_int_equal(bs_param_assign(&sc, "defect.length_mm=1.0x", &err), BS_ERR_PARSE);
	assert_int_equal(bs_param_assign(&sc, "defect.length_mm=nan", &err), BS_ERR_RANGE);
	assert_int_equal(bs_param_assign(&sc, "bearing.balls=7.5", &err), BS_ERR_TYPE);
	assert_int_equal(bs_param_assign(&sc, "defect.shape=square", &err), BS_ERR_RANGE);
	assert_non_null(strstr(err.msg, "none|rectangular|halfsine"));
	assert_int_equal(bs_param_assign(&sc, "defect.lenght_mm=1", &err), BS_ERR_UNKNOWN_KEY);
	assert_int_equal(bs_param_assign(&sc, "no-equals-sign", &err), BS_ERR_PARSE);
	assert_int_equal(bs_param_assign(&sc, "bearing.stiffness=10", &err), BS_ERR_RANGE);
	assert_memory_equal(&sc, &before, sizeof sc); /* nothing changed */
}

/* "auto" for the window start: text, format, range text, validation. */
static void window_start_auto(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_error err;
	bs_scenario_default(&sc);
	assert_false(bs_scenario_window_auto(&sc));
	assert_int_equal(bs_param_assign(&sc, "analysis.window_start_s=auto", &err), BS_OK);
	assert_true(bs_scenario_window_auto(&sc));
	const bs_param *p = bs_param_find("analysis.window_start_s");
	assert_true(bs_param_is_auto(&sc, p));
	char buf[64];
	bs_param_format(&sc, p, buf, sizeof buf);
	assert_string_equal(buf, "auto");
	bs_param_format_range(p, buf, sizeof buf);
	assert_string_equal(buf, "auto or 0 to 100 s");
	assert_true(bs_scenario_record_start(&sc) == 0);
	assert_int_equal(bs_scenario_validate(&sc, &err), BS_OK);
	/* The word is the row's alone; other negatives stay out of range. */
	assert_int_equal(bs_param_assign(&sc, "solver.step_s=auto", &err), BS_ERR_PARSE);
	assert_int_equal(bs_param_assign(&sc, "solver.duration_s=-1.5", &err), BS_ERR_RANGE);
	assert_int_equal(bs_param_assign(&sc, "analysis.window_start_s=-2", &err), BS_ERR_RANGE);
	assert_int_equal(bs_param_assign(&sc, "analysis.window_start_s=0.4", &err), BS_OK);
	assert_false(bs_param_is_auto(&sc, p));
}

static void cross_checks_name_the_keys(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_error err;
	bs_test_scenario(&sc, "defect.length_mm=12", NULL);
	assert_int_equal(bs_scenario_validate(&sc, &err), BS_ERR_INVALID);
	assert_string_equal(err.key, "defect.length_mm");
	bs_test_scenario(&sc, "analysis.window_start_s=0.8", NULL);
	assert_int_equal(bs_scenario_validate(&sc, &err), BS_ERR_INVALID);
	assert_string_equal(err.key, "analysis.window_start_s");
	bs_test_scenario(&sc, "bearing.balls=20", NULL);
	assert_int_equal(bs_scenario_validate(&sc, &err), BS_ERR_INVALID);
	assert_string_equal(err.key, "bearing.balls");
	bs_test_scenario(&sc, "bearing.pitch_diameter_mm=60", NULL);
	assert_int_equal(bs_scenario_validate(&sc, &err), BS_ERR_INVALID);
	bs_test_scenario(&sc, "analysis.envelope_band_low_hz=40000", NULL);
	assert_int_equal(bs_scenario_validate(&sc, &err), BS_ERR_INVALID);
	/* A value set directly in the struct is caught too. */
	bs_scenario_default(&sc);
	sc.load.mass = -1;
	assert_int_equal(bs_scenario_validate(&sc, &err), BS_ERR_RANGE);
	assert_string_equal(err.key, "load.mass_kg");
}

/* Apply text to p on the default scenario; return the status, err filled. */
static int set_at(const bs_param *p, double value, bs_scenario *sc, bs_error *err)
{
	char text[BS_NUMBER_TEXT_MAX];
	bs_number_text(value, text, sizeof text);
	bs_scenario_default(sc);
	return bs_param_set_text(sc, p, text, err);
}

/*
 * Every numeric row, at each documented bound and one step outside: the
 * bound is accepted by --set, files and the validation after them (which
 * used to compare 500e-6 / 1e-6 = 500.00000000000006 with 500), and reads
 * back as itself (sweep lists re-set what they read); the next double
 * outside is refused, and so is the next SI double set directly.
 */
static void every_documented_bound_is_exact(void **state)
{
	(void)state;
	size_t n;
	const bs_param *p = bs_params(&n);
	for (size_t i = 0; i < n; i++) {
		if (p[i].type == BS_PARAM_CHOICE)
			continue;
		const double bounds[2] = { p[i].min, p[i].max };
		for (int side = 0; side < 2; side++) {
			bs_scenario sc;
			bs_error err;
			double bound = bounds[side], away = side ? INFINITY : -INFINITY;
			int rc = set_at(&p[i], bound, &sc, &err);
			if (rc)
				fail_msg("%s at its bound: %s", p[i].key, err.msg);
			if ((rc = bs_param_check(&sc, &p[i], &err)))
				fail_msg("%s at its bound, checked: %s", p[i].key, err.msg);
			/* What is read back is the bound, so setting it again is accepted. */
			if (bs_param_get(&sc, &p[i]) != bound)
				fail_msg("%s reads back as %.17g, not %.17g", p[i].key,
					 bs_param_get(&sc, &p[i]), bound);
			rc = bs_scenario_validate(&sc, &err);
			if (rc == BS_ERR_RANGE)
				fail_msg("%s at its bound, validated: %s", p[i].key, err.msg);

			double outside = p[i].type == BS_PARAM_INT ? bound + (side ? 1 : -1)
								   : nextafter(bound, away);
			if ((p[i].flags & BS_PARAM_ZERO_AUTO) && outside == 0)
				continue;
			bs_scenario before;
			bs_scenario_default(&before);
			if (set_at(&p[i], outside, &sc, &err) != BS_ERR_RANGE)
				fail_msg("%s = %.17g (outside) was accepted", p[i].key, outside);
			assert_memory_equal(&sc, &before, sizeof sc);
			char text[BS_NUMBER_TEXT_MAX];
			bs_number_text(outside, text, sizeof text);
			assert_non_null(strstr(err.msg, text)); /* the real digits */

			if (p[i].type != BS_PARAM_DOUBLE)
				continue;
			double *field = (double *)(void *)((char *)&sc + p[i].offset);
			*field = nextafter(bound * p[i].scale, away);
			if (bs_param_check(&sc, &p[i], &err) != BS_ERR_RANGE ||
			    bs_scenario_validate(&sc, &err) != BS_ERR_RANGE)
				fail_msg("%s: SI value %.17g beyond the bound passed", p[i].key, *field);
		}
	}
	/* The cases the issue names. */
	bs_scenario sc;
	bs_test_scenario(&sc, "bearing.clearance_um=500", "initial.x_um=1000",
			 "initial.y_um=-1000", NULL);
	assert_int_equal(bs_scenario_validate(&sc, NULL), BS_OK);
	bs_test_scenario(&sc, "initial.x_um=-1000", "initial.y_um=1000", NULL);
	assert_int_equal(bs_scenario_validate(&sc, NULL), BS_OK);
}

/* A message never shows a value refused next to an equal-looking bound. */
static void messages_show_the_real_digits(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_error err;
	bs_scenario_default(&sc);
	assert_int_equal(bs_param_assign(&sc, "speed.shaft_rpm=0.99999999999", &err), BS_ERR_RANGE);
	assert_non_null(strstr(err.msg, "speed.shaft_rpm = 0.99999999999 is out of range"));
	assert_non_null(strstr(err.msg, "(allowed: 1 to 100000 r/min)"));
	assert_int_equal(bs_param_assign(&sc, "bearing.balls=3.0000000001", &err), BS_ERR_TYPE);
	assert_non_null(strstr(err.msg, "not 3.0000000001"));
	assert_int_equal(bs_param_assign(&sc, "bearing.clearance_um=500.00000000000006", &err),
			 BS_ERR_RANGE);
	assert_non_null(strstr(err.msg, "= 500.00000000000006 is out"));

	/* Cross-checks print both sides exactly. */
	bs_test_scenario(&sc, "analysis.window_start_s=0.70000000001", NULL);
	assert_int_equal(bs_scenario_validate(&sc, &err), BS_ERR_INVALID);
	assert_non_null(strstr(err.msg, "0.70000000001 must be before solver.duration_s = 0.7"));
	bs_test_scenario(&sc, "defect.length_mm=11.5000000001", NULL);
	assert_int_equal(bs_scenario_validate(&sc, &err), BS_ERR_INVALID);
	assert_non_null(strstr(err.msg, "= 11.5000000001 must be below"));
	assert_non_null(strstr(err.msg, "bearing.ball_diameter_mm = 11.5 "));

	/* A stored SI value shows in the display unit as it was typed. */
	bs_scenario_default(&sc);
	sc.bearing.clearance = 501 * 1e-6; /* what bs_param_set stores for 501 */
	assert_int_equal(bs_scenario_validate(&sc, &err), BS_ERR_RANGE);
	assert_non_null(strstr(err.msg, "bearing.clearance_um = 501 is out of range"));
}

/* Subnormals are numbers (the range decides); beyond the doubles is said so. */
static void subnormal_and_huge_values(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_error err;
	bs_scenario_default(&sc);
	assert_int_equal(bs_param_assign(&sc, "defect.depth_mm=1e-310", &err), BS_ERR_RANGE);
	assert_non_null(strstr(err.msg, "defect.depth_mm = 1e-310 is out of range"));
	assert_int_equal(bs_param_assign(&sc, "initial.vx_mm_per_s=1e-310", &err), BS_OK);
	assert_true(sc.initial.vx > 0 && sc.initial.vx < 1e-300);
	assert_int_equal(bs_param_assign(&sc, "initial.vx_mm_per_s=1e-400", &err), BS_ERR_RANGE);
	assert_non_null(strstr(err.msg, "below the smallest double"));
	assert_int_equal(bs_param_assign(&sc, "initial.vx_mm_per_s=-1e400", &err), BS_ERR_RANGE);
	assert_non_null(strstr(err.msg, "beyond the largest double"));
	/* 0 for an auto parameter is only ever typed as zero, never an underflow. */
	assert_int_equal(bs_param_assign(&sc, "bearing.stiffness=1e-400", &err), BS_ERR_RANGE);
}

static void misspelt_keys_get_a_suggestion(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_error err;
	bs_scenario_default(&sc);
	assert_int_equal(bs_param_assign(&sc, "defect.lenght_mm=1", &err), BS_ERR_UNKNOWN_KEY);
	assert_non_null(strstr(err.msg, "did you mean \"defect.length_mm\"?"));
	assert_int_equal(bs_param_assign(&sc, "defect.length=1", &err), BS_ERR_UNKNOWN_KEY);
	assert_non_null(strstr(err.msg, "did you mean \"defect.length_mm\"?"));
	assert_int_equal(bs_param_assign(&sc, "Speed.Shaft_RPM=1", &err), BS_ERR_UNKNOWN_KEY);
	assert_non_null(strstr(err.msg, "did you mean \"speed.shaft_rpm\"?"));
	/* Nothing close: the list is where to look. */
	assert_int_equal(bs_param_assign(&sc, "colour=red", &err), BS_ERR_UNKNOWN_KEY);
	assert_null(strstr(err.msg, "did you mean"));
	assert_non_null(strstr(err.msg, "bearingsim params"));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(table_is_well_formed),
		cmocka_unit_test(default_is_the_paper_case),
		cmocka_unit_test(set_text_and_format_round_trip),
		cmocka_unit_test(bad_values_are_refused_with_the_range),
		cmocka_unit_test(cross_checks_name_the_keys),
		cmocka_unit_test(window_start_auto),
		cmocka_unit_test(every_documented_bound_is_exact),
		cmocka_unit_test(messages_show_the_real_digits),
		cmocka_unit_test(subnormal_and_huge_values),
		cmocka_unit_test(misspelt_keys_get_a_suggestion),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
