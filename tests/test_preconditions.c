/*
 * test_preconditions.c - the library's public entry points refuse what
 * they cannot work with, with an error rather than a crash: the checks a
 * program of its own (examples/library) relies on.
 */
#include "bs_test.h"

#include <math.h>
#include <string.h>

#include "bearingsim/bearingsim.h"

/* The default scenario and what it derives to. */
static void default_case(bs_scenario *sc, bs_derived *d)
{
	bs_error err;
	bs_scenario_default(sc);
	assert_int_equal(bs_derive(sc, d, &err), BS_OK);
}

/* bs_analyse with a workspace made for another length (an FFT over the
 * wrong number of samples) or a trace too short to have a spectrum. */
static void analyse_checks_workspace_and_length(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_derived d;
	bs_error err;
	default_case(&sc, &d);
	bs_trace tr;
	assert_int_equal(bs_trace_init(&tr, 1000, 0.0, 1e5), BS_OK);
	for (size_t k = 0; k < tr.n; k++) {
		tr.x[k] = tr.y[k] = 1e-6 * sin(0.01 * (double)k);
		tr.vx[k] = tr.vy[k] = tr.ax[k] = tr.ay[k] = cos(0.01 * (double)k);
	}
	bs_fft_ws *ws = bs_fft_ws_new(512, &err);
	assert_non_null(ws);
	bs_spectrum disp = { 0 }, env = { 0 };
	bs_metrics m;
	assert_int_equal(bs_analyse(&sc, &d, &tr, ws, &disp, &env, &m, &err), BS_ERR_RANGE);
	assert_non_null(strstr(err.msg, "workspace of length 512"));
	bs_fft_ws_free(ws);

	size_t n = tr.n;
	tr.n = 1;
	assert_int_equal(bs_analyse(&sc, &d, &tr, NULL, &disp, &env, &m, &err), BS_ERR_RANGE);
	tr.n = n;
	assert_int_equal(bs_analyse(&sc, &d, &tr, NULL, &disp, &env, &m, &err), BS_OK);
	bs_spectrum_done(&disp);
	bs_spectrum_done(&env);
	bs_trace_done(&tr);
}

/* bs_sim_new validates: a step of zero or a window that starts after the
 * end would otherwise size the trace from nonsense. */
static void sim_new_validates_the_scenario(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_derived d;
	bs_error err;
	default_case(&sc, &d);
	bs_scenario bad = sc;
	bad.solver.step = 0;
	assert_null(bs_sim_new(&bad, &d, &err));
	assert_string_equal(err.key, "solver.step_s");
	bad = sc;
	bad.analysis.window_start = 2 * bs_scenario_duration(&sc);
	assert_null(bs_sim_new(&bad, &d, &err));
	assert_true(err.msg[0] != '\0');
	bs_sim *sim = bs_sim_new(&sc, &d, &err);
	assert_non_null(sim);
	bs_sim_free(sim);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(analyse_checks_workspace_and_length),
		cmocka_unit_test(sim_new_validates_the_scenario),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
