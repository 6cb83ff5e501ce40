/* test_metrics.c - time statistics on signals with known values. */
#include "bs_test.h"

#include <math.h>
#include <stdlib.h>

static void sine_statistics(void **state)
{
	(void)state;
	enum { N = 4000 };
	static double x[N];
	for (int i = 0; i < N; i++) /* 20 whole periods, amplitude 2.385 */
		x[i] = 2.385 * sin(2 * M_PI * 20 * i / N) + 0.5;
	bs_signal_stats s;
	bs_signal_stats_compute(x, N, &s);
	assert_rel(s.mean, 0.5, 1e-12);
	assert_rel(s.std, 2.385 / sqrt(2), 1e-12);
	assert_rel(s.rms, sqrt(2.385 * 2.385 / 2 + 0.25), 1e-12);
	assert_rel(s.max, 2.885, 1e-12);
	assert_rel(s.min, -1.885, 1e-12);
	assert_rel(s.ptp, 4.77, 1e-12);
	assert_rel(s.peak, 2.885, 1e-12);
	assert_rel(s.crest, 2.885 / s.rms, 1e-12);
	assert_rel(s.kurtosis, 1.5, 1e-9); /* sine: 3/2 */
}

static void uniform_and_impulsive_kurtosis(void **state)
{
	(void)state;
	enum { N = 100001 };
	double *x = malloc(N * sizeof *x);
	for (int i = 0; i < N; i++) /* an evenly spaced ramp is a uniform distribution */
		x[i] = -1 + 2.0 * i / (N - 1);
	bs_signal_stats s;
	bs_signal_stats_compute(x, N, &s);
	assert_rel(s.kurtosis, 1.8, 1e-4);
	/* One spike of height h in n zeros: kurtosis (n - 3 + 3/n) ~ n. */
	for (int i = 0; i < 1000; i++)
		x[i] = 0;
	x[500] = 7;
	bs_signal_stats_compute(x, 1000, &s);
	double n = 1000;
	assert_rel(s.kurtosis, (n * n - 3 * n + 3) / (n - 1), 1e-10);
	assert_rel(s.crest, sqrt(n), 1e-12);
	free(x);
}

static void degenerate_signals(void **state)
{
	(void)state;
	double c[5] = { 3, 3, 3, 3, 3 };
	bs_signal_stats s;
	bs_signal_stats_compute(c, 5, &s);
	assert_rel(s.ptp, 0, 0);
	assert_rel(s.kurtosis, 0, 0);
	assert_rel(s.rms, 3, 1e-15);
	bs_signal_stats_compute(c, 0, &s);
	assert_rel(s.rms, 0, 0);
}

/* A large mean must not eat the spread (y is about -17 um +- 0.5 um). */
static void offset_does_not_cost_digits(void **state)
{
	(void)state;
	enum { N = 1000 };
	double x[N];
	for (int i = 0; i < N; i++)
		x[i] = -17.2e-6 + 0.5e-6 * sin(2 * M_PI * 5 * i / N);
	bs_signal_stats s;
	bs_signal_stats_compute(x, N, &s);
	assert_rel(s.std, 0.5e-6 / sqrt(2), 1e-10);
	assert_rel(s.kurtosis, 1.5, 1e-8);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(sine_statistics),
		cmocka_unit_test(uniform_and_impulsive_kurtosis),
		cmocka_unit_test(degenerate_signals),
		cmocka_unit_test(offset_does_not_cost_digits),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
