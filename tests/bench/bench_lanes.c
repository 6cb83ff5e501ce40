/*
 * bench_lanes.c - the lanes kernel (bearing_rk4_lanes.h) in process: the
 * integration of a 32-member chaos ensemble of the paper case (rk4, dt
 * 1e-5, 0.7 s), one member at a time and in groups on each instruction
 * set this processor has, as nanoseconds per member-step (median of 7).
 * Prints, asserts nothing; the whole-process ensemble target is in
 * targets.c.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bearingsim/bearingsim.h"
#include "bearingsim/ensemble.h"
#include "core/bearing_rk4_lanes.h"
#include "core/sim_internal.h"

#define MEMBERS 32
#define REPEATS 7

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int by_value(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return x < y ? -1 : x > y;
}

/* Seconds to integrate every member in groups of `group` on isa. */
static double integrate(const bs_scenario *sc, int group, bs_lanes_isa isa, long *steps)
{
	bs_derived d;
	bs_error err;
	if (bs_derive(&sc[0], &d, &err)) {
		fprintf(stderr, "bench_lanes: %s\n", err.msg);
		exit(1);
	}
	bs_sim *sim[MEMBERS];
	for (int i = 0; i < MEMBERS; i++) {
		if (!(sim[i] = bs_sim_new(&sc[i], &d, &err))) {
			fprintf(stderr, "bench_lanes: %s\n", err.msg);
			exit(1);
		}
		sim[i]->lanes_isa = isa;
	}
	double t0 = now();
	for (int first = 0; first < MEMBERS; first += group) {
		bs_error e[BS_LANES_MAX];
		int failed;
		while (!bs_sim_done(sim[first]))
			if (bs_sim_advance_group(sim + first, group, INFINITY, &failed, e)) {
				fprintf(stderr, "bench_lanes: %s\n", e[failed].msg);
				exit(1);
			}
	}
	double t = now() - t0;
	bs_solver_stats st;
	bs_sim_stats(sim[0], &st);
	*steps = st.steps;
	for (int i = 0; i < MEMBERS; i++)
		bs_sim_free(sim[i]);
	return t;
}

static void row(const char *label, const bs_scenario *sc, int group, bs_lanes_isa isa)
{
	double t[REPEATS];
	long steps = 0;
	for (int r = 0; r < REPEATS; r++)
		t[r] = integrate(sc, group, isa, &steps);
	qsort(t, REPEATS, sizeof *t, by_value);
	double ns = t[REPEATS / 2] / ((double)MEMBERS * (double)steps) * 1e9;
	printf("  %-28s %7.1f ns per member-step   %6.1f ms for %d members\n", label, ns,
	       t[REPEATS / 2] * 1e3, MEMBERS);
}

int main(void)
{
	bs_scenario base, sc[MEMBERS];
	bs_scenario_default(&base);
	bs_error err;
	if (bs_param_assign(&base, "solver.method=rk4", &err)) {
		fprintf(stderr, "bench_lanes: %s\n", err.msg);
		return 1;
	}
	bs_ensemble_opts o;
	bs_ensemble_opts_default(&o);
	for (int i = 0; i < MEMBERS; i++)
		bs_ensemble_member(&base, &o, i, &sc[i]);
	printf("lanes kernel: integration of a %d-member ensemble of the paper case, "
	       "in process (the processor's choice: %s)\n", MEMBERS,
	       bs_lanes_isa_name(BS_LANES_AUTO));
	row("one member at a time", sc, 1, BS_LANES_AUTO);
	static const struct { const char *name; bs_lanes_isa isa; } sets[] = {
		{ "portable", BS_LANES_PORTABLE }, { "avx2", BS_LANES_AVX2 },
		{ "avx512", BS_LANES_AVX512 }, { "single", BS_LANES_SINGLE },
	};
	for (size_t k = 0; k < sizeof sets / sizeof sets[0]; k++) {
		if (!bs_lanes_isa_available(sets[k].isa))
			continue;
		char label[64];
		int w = bs_lanes_width(sets[k].isa);
		snprintf(label, sizeof label, "%s, groups of %d", sets[k].name, w);
		row(label, sc, w, sets[k].isa);
		if (w < BS_LANES_MAX) {
			snprintf(label, sizeof label, "%s, groups of %d", sets[k].name, BS_LANES_MAX);
			row(label, sc, BS_LANES_MAX, sets[k].isa);
		}
	}
	return 0;
}
