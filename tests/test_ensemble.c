/*
 * test_ensemble.c - percentiles, perturbations, the sensitivity verdict and
 * thread-count independence (src/core/ensemble.c).
 *
 * The runs use dp54 at the default rtol 1e-10 over spans shortened where the
 * physics allows: the periodic cases are periodic from ~0.1 s on, and the
 * chaotic rectangular 2 mm case spreads within the first 0.1 s.  Each member
 * then costs ~10 ms.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bearingsim/bearingsim.h"
#include "bearingsim/ensemble.h"

#define CHECK_RANGE_(v, lo, hi)                                                      \
	do {                                                                         \
		double v_ = (v);                                                     \
		if (!(v_ >= (lo) && v_ <= (hi)))                                     \
			fail_msg("%s = %.6g not in [%g, %g]", #v, v_, (double)(lo), (double)(hi)); \
	} while (0)

#define CHECK_CLOSE(v, want, tol)                                                     \
	do {                                                                          \
		double v_ = (v), w_ = (want);                                         \
		if (!(fabs(v_ - w_) <= (tol)))                                        \
			fail_msg("%s = %.17g, want %.17g +- %g", #v, v_, w_, (double)(tol)); \
	} while (0)

/* numpy.percentile(np.arange(1, 102), [5, 50, 95]) = [6, 51, 96]. */
static void test_percentile_known(void **state)
{
	(void)state;
	double x[101];
	for (int i = 0; i < 101; i++)
		x[i] = i + 1;
	CHECK_CLOSE(bs_percentile_sorted(x, 101, 0.05), 6, 0);
	CHECK_CLOSE(bs_percentile_sorted(x, 101, 0.5), 51, 0);
	CHECK_CLOSE(bs_percentile_sorted(x, 101, 0.95), 96, 0);
	CHECK_CLOSE(bs_percentile_sorted(x, 101, 0), 1, 0);
	CHECK_CLOSE(bs_percentile_sorted(x, 101, 1), 101, 0);
	/* numpy.percentile([1, 2, 3, 4], [5, 50, 95]) = [1.15, 2.5, 3.85] */
	double y[4] = { 1, 2, 3, 4 };
	CHECK_CLOSE(bs_percentile_sorted(y, 4, 0.05), 1.15, 1e-15);
	CHECK_CLOSE(bs_percentile_sorted(y, 4, 0.5), 2.5, 0);
	CHECK_CLOSE(bs_percentile_sorted(y, 4, 0.95), 3.85, 1e-15);
	double z[1] = { 7 };
	CHECK_CLOSE(bs_percentile_sorted(z, 1, 0.05), 7, 0);
	assert_true(isnan(bs_percentile_sorted(z, 0, 0.5)));
}

/*
 * A known distribution: 2001 equally spaced quantiles of the standard
 * normal, shuffled: the percentiles must be the right order statistics
 * and match the population's (-1.6449, 0, 1.6449) to the grid's resolution.
 */
static double norm_ppf(double p)
{
	/* invert erf by Newton from a good start; |error| < 1e-12 here */
	double x = 0;
	for (int i = 0; i < 100; i++) {
		double f = 0.5 * erfc(-x / sqrt(2)) - p;
		double d = exp(-x * x / 2) / sqrt(2 * M_PI);
		double dx = f / d;
		x -= dx;
		if (fabs(dx) < 1e-15)
			break;
	}
	return x;
}

static void test_summary_known_distribution(void **state)
{
	(void)state;
	enum { N = 2001 };
	static double v[N];
	for (int i = 0; i < N; i++)
		v[i] = 10 + norm_ppf((i + 0.5) / N);
	/* deterministic shuffle */
	uint64_t s = 12345;
	for (int i = N - 1; i > 0; i--) {
		s = s * 6364136223846793005u + 1442695040888963407u;
		int j = (int)((s >> 33) % (uint64_t)(i + 1));
		double t = v[i];
		v[i] = v[j];
		v[j] = t;
	}
	bs_ensemble_stat st;
	bs_ensemble_summarise(v, N, 0.01, &st);
	CHECK_CLOSE(st.median, 10, 1e-12);
	/* type 7 at p = 0.05 is order statistic 100 (0-based) exactly ... */
	CHECK_CLOSE(st.p05, 10 + norm_ppf(100.5 / N), 1e-12);
	CHECK_CLOSE(st.p95, 10 + norm_ppf(1900.5 / N), 1e-12);
	/* ... and close to the population quantiles +-1.6449 */
	CHECK_CLOSE(st.p05, 10 - 1.6448536269514722, 3e-3);
	CHECK_CLOSE(st.p95, 10 + 1.6448536269514722, 3e-3);
	CHECK_CLOSE(st.spread, 2 * 1.6448536269514722 / 10, 6e-4);
	assert_true(st.sensitive);
	assert_true(st.min < st.p05 && st.max > st.p95);

	double u[5] = { 3, 3, 3, 3, 3 };
	bs_ensemble_summarise(u, 5, 0.01, &st);
	assert_true(st.spread == 0 && !st.sensitive && st.median == 3);
	double w[3] = { 1, NAN, 2 };
	bs_ensemble_summarise(w, 3, 0.01, &st);
	assert_true(isnan(st.median) && st.sensitive);
}

static void test_thresholds(void **state)
{
	(void)state;
	int verdict;
	CHECK_CLOSE(bs_ensemble_threshold("y_ptp", &verdict), 0.01, 0);
	assert_int_equal(verdict, 1);
	CHECK_CLOSE(bs_ensemble_threshold("kurtosis", &verdict), 0.05, 0);
	bs_ensemble_threshold("line_frequency", &verdict);
	assert_int_equal(verdict, 0);
	/* every row of the metric table has a threshold in (0, 1) */
	size_t n;
	const bs_metric_def *d = bs_metric_defs(&n);
	for (size_t i = 0; i < n; i++) {
		double t = bs_ensemble_threshold(d[i].key, NULL);
		assert_true(t > 0 && t < 1);
	}
}

/* Perturbations: deterministic, of the stated size, member 0 unperturbed. */
static void test_member_initial(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_scenario_default(&sc);
	bs_ensemble_opts o;
	bs_ensemble_opts_default(&o);
	bs_initial a, b;
	bs_ensemble_member_initial(&sc, &o, 0, &a);
	assert_true(a.x == sc.initial.x && a.y == sc.initial.y);
	double len = hypot(sc.initial.x, sc.initial.y), maxdev = 0;
	for (int i = 1; i < 200; i++) {
		bs_ensemble_member_initial(&sc, &o, i, &a);
		bs_ensemble_member_initial(&sc, &o, i, &b);
		assert_memory_equal(&a, &b, sizeof a);
		double dx = fabs(a.x - sc.initial.x) / len, dy = fabs(a.y - sc.initial.y) / len;
		assert_true(dx <= 1e-10 * 1.0001 && dy <= 1e-10 * 1.0001);
		assert_true(dx > 0 || dy > 0);
		maxdev = fmax(maxdev, fmax(dx, dy));
		assert_true(a.vx == sc.initial.vx && a.vy == sc.initial.vy);
	}
	assert_true(maxdev > 0.9e-10);  /* the draws cover the range */
	o.seed++;
	bs_ensemble_member_initial(&sc, &o, 1, &b);
	bs_ensemble_member_initial(&sc, &(bs_ensemble_opts){ .members = 1, .perturbation = 1e-10,
				    .seed = BS_ENSEMBLE_DEFAULT_SEED }, 1, &a);
	assert_true(a.x != b.x);
}

/* The default scenario and start-state options of n members. */
static void starts_of_default(bs_scenario *sc, bs_ensemble_opts *o, int n)
{
	bs_scenario_default(sc);
	bs_ensemble_opts_default(o);
	o->kind = BS_ENSEMBLE_STARTS;
	o->members = n;
}

/* Start-state members: anywhere in the clearance disc, small velocities. */
static void test_start_states(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_ensemble_opts o;
	starts_of_default(&sc, &o, 1);
	bs_derived d;
	bs_error err;
	assert_int_equal(bs_derive(&sc, &d, &err), BS_OK);
	double gamma = sc.bearing.clearance, vmax = gamma * d.freq.bpfo, rmax = 0, vbig = 0;
	int left = 0, below = 0, first_half = 0;
	double pitch = 2 * M_PI / sc.bearing.balls, cmin = INFINITY, cmax = 0;
	bs_initial a;
	sc.initial.cage = 0.3;
	bs_ensemble_member_initial(&sc, &o, 0, &a);
	assert_memory_equal(&a, &sc.initial, sizeof a); /* member 0: the scenario's start */
	for (int i = 1; i < 400; i++) {
		bs_ensemble_member_initial(&sc, &o, i, &a);
		double r = hypot(a.x, a.y);
		assert_true(r <= gamma);
		assert_true(fabs(a.vx) <= vmax && fabs(a.vy) <= vmax);
		assert_true(a.cage >= 0 && a.cage < pitch); /* one ball pitch */
		rmax = fmax(rmax, r);
		vbig = fmax(vbig, fmax(fabs(a.vx), fabs(a.vy)));
		cmin = fmin(cmin, a.cage);
		cmax = fmax(cmax, a.cage);
		left += a.x < 0;
		below += a.y < 0;
		first_half += a.cage < pitch / 2;
	}
	/* The draws cover the disc, the velocity box and the pitch. */
	assert_true(rmax > 0.97 * gamma && vbig > 0.97 * vmax);
	assert_true(left > 150 && left < 250 && below > 150 && below < 250);
	assert_true(cmin < 0.03 * pitch && cmax > 0.97 * pitch);
	assert_true(first_half > 150 && first_half < 250);
	/* A defect on ball 1 makes the balls differ: a whole turn. */
	sc.defect.location = BS_LOCATION_BALL;
	assert_true(bs_ensemble_cage_span(&sc) == 2 * M_PI);
	for (int i = 1, wide = 0; i < 400; i++) {
		bs_ensemble_member_initial(&sc, &o, i, &a);
		assert_true(a.cage >= 0 && a.cage < 2 * M_PI);
		wide += a.cage > M_PI;
		if (i == 399)
			assert_true(wide > 150 && wide < 250);
	}
	assert_int_equal(bs_ensemble_kind_parse("starts"), BS_ENSEMBLE_STARTS);
	assert_int_equal(bs_ensemble_kind_parse("chaos"), BS_ENSEMBLE_CHAOS);
	assert_int_equal(bs_ensemble_kind_parse("other"), -1);
	assert_string_equal(bs_ensemble_kind_name(BS_ENSEMBLE_STARTS), "starts");
}

/* Two tight groups with a clear gap are bimodal; a spread-out sample is not. */
static void test_bimodal(void **state)
{
	(void)state;
	bs_ensemble_stat s;
	double two[16];
	for (int i = 0; i < 16; i++)
		two[i] = i % 3 == 0 ? 35.1 + 0.01 * i : 14.3 + 0.01 * i; /* 6 high, 10 low */
	bs_ensemble_summarise(two, 16, 0.01, &s);
	assert_true(s.bimodal);
	assert_int_equal(s.mode_count[0], 10);
	assert_int_equal(s.mode_count[1], 6);
	CHECK_RANGE_(s.mode[0], 14.3, 14.5);
	CHECK_RANGE_(s.mode[1], 35.1, 35.3);
	double spread[16];
	for (int i = 0; i < 16; i++)
		spread[i] = 10 + (double)((i * 7) % 16); /* 10 .. 25, evenly */
	bs_ensemble_summarise(spread, 16, 0.01, &s);
	assert_false(s.bimodal);
	/* One outlier is not a mode: each group needs 2 members and 10 %. */
	double one[16];
	for (int i = 0; i < 16; i++)
		one[i] = i ? 2.686 : 4.746;
	bs_ensemble_summarise(one, 16, 0.01, &s);
	assert_false(s.bimodal);
	/* A tight cluster the median misses: half-sine 1 mm's PTP of y (um) over
	 * 16 members, 5 on the 7.1 um orbit, the rest still in a transient. */
	double hs1[16] = { 7.07, 7.10, 7.12, 7.13, 7.14, 10.40, 10.50, 33.87,
			   36.36, 40.21, 41.76, 49.30, 57.69, 60.45, 61.21, 62.09 };
	bs_ensemble_summarise(hs1, 16, 0.01, &s);
	assert_true(s.bimodal);
	CHECK_RANGE_(s.mode[0], 7.1, 7.13);
	assert_int_equal(s.mode_count[0], 5);
	assert_int_equal(s.mode_count[1], 11);
	CHECK_RANGE_(s.mode[1], 36.36, 49.30);
	/* ... but not when the median is inside the cluster. */
	double most[16] = { 7.07, 7.10, 7.10, 7.11, 7.11, 7.12, 7.12, 7.13,
			    7.13, 7.14, 10.40, 33.87, 40.21, 49.30, 57.69, 62.09 };
	bs_ensemble_summarise(most, 16, 0.01, &s);
	assert_false(s.bimodal);
	/* Groups by relative jumps. */
	double v[6] = { 1, 1.001, 1.002, 2, 2.001, 5 };
	int starts[6];
	assert_int_equal(bs_ensemble_groups(v, 6, 0.01, starts, 6), 3);
	assert_int_equal(starts[1], 3);
	assert_int_equal(starts[2], 5);
	assert_int_equal(bs_ensemble_groups(v, 6, 0.01, starts, 1), 3); /* counts beyond max */
}

/*
 * The default case from plausible starts (issue 9): most starts reach the
 * 2.686 um period-1 response within the paper's window; the paper's own
 * start (member 0) is still settling there at 4.746 um.
 */
static void test_start_ensemble_default(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_ensemble_opts o;
	starts_of_default(&sc, &o, 16);
	bs_ensemble e;
	bs_error err;
	assert_int_equal(bs_ensemble_run(&sc, &o, NULL, &e, &err), BS_OK);
	const bs_ensemble_verdict *v = &e.verdict;
	for (int i = 0; i < v->n_responses && i < BS_ENSEMBLE_MAX_RESPONSES; i++)
		print_message("response %d: %.4g um, %d of 16 (%s)\n", i, v->response[i].y_ptp * 1e6,
			      v->response[i].count, bs_response_class_name(v->response[i].cls));
	assert_true(v->n_responses >= 2);
	CHECK_CLOSE(v->response[0].y_ptp, 2.686e-6, 0.005e-6);
	/* 13 of 16 with the default generator key (README, "Which responses") */
	assert_true(v->response[0].count >= 12);
	assert_int_equal(v->response[0].cls, BS_RESPONSE_PERIODIC);
	/* the members started from cage angles across the pitch */
	double cmin = INFINITY, cmax = 0;
	for (int i = 1; i < 16; i++) {
		cmin = fmin(cmin, e.initial[i].cage);
		cmax = fmax(cmax, e.initial[i].cage);
	}
	assert_true(cmax - cmin > 0.5 * 2 * M_PI / sc.bearing.balls);
	assert_false(e.sensitive); /* a start ensemble says nothing about chaos */
	/* Every member's start and metrics are kept. */
	assert_memory_equal(&e.initial[0], &sc.initial, sizeof sc.initial);
	CHECK_CLOSE(e.member[0].y.ptp, 4.746e-6, 0.005e-6);
	/* The ensemble's verdict: member 0's caveats with what it found. */
	assert_non_null(bs_caveats_find(&e.caveats, BS_CAVEAT_MULTIPLE_RESPONSES));
	assert_non_null(bs_caveats_find(&e.caveats, BS_CAVEAT_SETTLING));
	assert_null(bs_caveats_find(&e.caveats, BS_CAVEAT_SENSITIVE));
	bs_ensemble_done(&e);
}

static void shortened(bs_scenario *sc, int shape, double ld_mm, double duration)
{
	bs_scenario_default(sc);
	sc->defect.shape = shape;
	sc->defect.length = ld_mm * 1e-3;
	sc->solver.method = BS_METHOD_DP54;
	sc->solver.duration = duration;
	sc->analysis.window_start = duration / 2;
}

static void run_ensemble(const bs_scenario *sc, int n, int jobs, bs_ensemble *e)
{
	bs_ensemble_opts o;
	bs_ensemble_opts_default(&o);
	o.members = n;
	o.jobs = jobs;
	bs_error err;
	int rc = bs_ensemble_run(sc, &o, NULL, e, &err);
	if (rc)
		fail_msg("ensemble: %s", err.msg);
}

static const bs_ensemble_stat *stat_of(const bs_ensemble *e, const char *key)
{
	for (size_t k = 0; k < e->n_metrics; k++)
		if (strcmp(e->defs[k].key, key) == 0)
			return &e->stat[k];
	fail_msg("no metric %s", key);
	return NULL;
}

static void show(const char *what, const bs_ensemble *e)
{
	const bs_ensemble_stat *p = stat_of(e, "y_ptp"), *a = stat_of(e, "acc_ptp"),
			       *r = stat_of(e, "acc_rms");
	print_message("%s: %s; spread PTPY %.3g, PTPAY %.3g, RMS y'' %.3g (%d members, %.2f s)\n",
		      what, e->sensitive ? "SENSITIVE" : "not sensitive", p->spread, a->spread,
		      r->spread, e->members, e->wall_seconds);
}

/* A periodic case is not flagged; its spread is orders below the threshold. */
static void test_periodic_not_sensitive(void **state)
{
	(void)state;
	static const struct { int shape; double ld; } cases[] = {
		{ BS_DEFECT_NONE, 0.5 },
		{ BS_DEFECT_RECTANGULAR, 0.05 },
	};
	for (size_t i = 0; i < 2; i++) {
		bs_scenario sc;
		shortened(&sc, cases[i].shape, cases[i].ld, 0.2);
		bs_ensemble e;
		run_ensemble(&sc, 8, 0, &e);
		show(cases[i].shape == BS_DEFECT_NONE ? "normal" : "rectangular 0.05 mm", &e);
		assert_false(e.sensitive);
		for (size_t k = 0; k < e.n_metrics; k++)
			if (e.stat[k].verdict)
				assert_true(e.stat[k].spread < 1e-3 * e.stat[k].threshold);
		bs_ensemble_done(&e);
	}
}

/* A chaotic case is flagged, PTP of y first of all. */
static void test_chaotic_sensitive(void **state)
{
	(void)state;
	bs_scenario sc;
	shortened(&sc, BS_DEFECT_RECTANGULAR, 2.0, 0.2);
	bs_ensemble e;
	run_ensemble(&sc, 8, 0, &e);
	show("rectangular 2 mm", &e);
	assert_true(e.sensitive);
	assert_true(stat_of(&e, "y_ptp")->sensitive);
	assert_true(stat_of(&e, "y_ptp")->spread > 0.05);
	assert_false(stat_of(&e, "line_frequency")->sensitive);
	bs_ensemble_done(&e);
}

/* Same seed, same numbers, bit for bit, with 1, 2 and 3 threads. */
static void test_thread_count_invariance(void **state)
{
	(void)state;
	bs_scenario sc;
	shortened(&sc, BS_DEFECT_RECTANGULAR, 1.0, 0.1);
	bs_ensemble e1, e2, e3;
	run_ensemble(&sc, 6, 1, &e1);
	run_ensemble(&sc, 6, 2, &e2);
	run_ensemble(&sc, 6, 3, &e3);
	assert_int_equal(e2.opts.jobs, 2);
	assert_memory_equal(e1.member, e2.member, 6 * sizeof *e1.member);
	assert_memory_equal(e1.member, e3.member, 6 * sizeof *e1.member);
	assert_memory_equal(e1.stat, e2.stat, e1.n_metrics * sizeof *e1.stat);
	assert_memory_equal(e1.stat, e3.stat, e1.n_metrics * sizeof *e1.stat);
	/* and the members do differ: the test would be vacuous otherwise */
	assert_true(e1.member[1].y.ptp != e1.member[2].y.ptp);
	bs_ensemble_done(&e1);
	bs_ensemble_done(&e2);
	bs_ensemble_done(&e3);
}

/* Member seeds: member 0 keeps the scenario's, the others get their own,
 * deterministic in (ensemble seed, i, scenario seed), in both kinds. */
static void test_member_seeds(void **state)
{
	(void)state;
	bs_scenario sc, m;
	bs_scenario_default(&sc);
	sc.random.seed = 5;
	bs_ensemble_opts o;
	bs_ensemble_opts_default(&o);
	for (int kind = BS_ENSEMBLE_CHAOS; kind <= BS_ENSEMBLE_STARTS; kind++) {
		o.kind = kind;
		int seen[64];
		for (int i = 0; i < 64; i++) {
			bs_ensemble_member(&sc, &o, i, &m);
			seen[i] = m.random.seed;
			assert_int_equal(seen[i], bs_ensemble_member_seed(&sc, &o, i));
			assert_true(seen[i] >= 0);
			for (int j = 0; j < i; j++)
				assert_int_not_equal(seen[i], seen[j]);
			bs_initial a;
			bs_ensemble_member_initial(&sc, &o, i, &a);
			assert_memory_equal(&m.initial, &a, sizeof a);
		}
		assert_int_equal(seen[0], 5);
	}
	/* another scenario seed changes every member's, another key too */
	int s1 = bs_ensemble_member_seed(&sc, &o, 1);
	sc.random.seed = 6;
	assert_int_not_equal(bs_ensemble_member_seed(&sc, &o, 1), s1);
	sc.random.seed = 5;
	o.seed++;
	assert_int_not_equal(bs_ensemble_member_seed(&sc, &o, 1), s1);
}

/*
 * A slip and noise ensemble with no perturbation at all: the members differ
 * only by their seeds, each is the single run of its seed, and the thread
 * count changes nothing.
 */
static void test_random_parts_sampled(void **state)
{
	(void)state;
	bs_scenario sc;
	shortened(&sc, BS_DEFECT_RECTANGULAR, 0.25, 0.1);
	sc.slip.jitter = 0.015;
	sc.noise.enabled = 1;
	bs_ensemble_opts o;
	bs_ensemble_opts_default(&o);
	o.members = 4;
	o.perturbation = 0;
	bs_ensemble e1, e2;
	bs_error err;
	o.jobs = 1;
	assert_int_equal(bs_ensemble_run(&sc, &o, NULL, &e1, &err), BS_OK);
	o.jobs = 2;
	assert_int_equal(bs_ensemble_run(&sc, &o, NULL, &e2, &err), BS_OK);
	assert_int_equal(e2.opts.jobs, 2);
	assert_memory_equal(e1.member, e2.member, 4 * sizeof *e1.member);
	assert_memory_equal(e1.seed, e2.seed, 4 * sizeof *e1.seed);
	assert_memory_equal(e1.stat, e2.stat, e1.n_metrics * sizeof *e1.stat);
	assert_int_equal(e1.seed[0], sc.random.seed);
	assert_true(e1.verdict.random);
	for (int i = 1; i < 4; i++) {
		assert_true(e1.member[i].y.ptp != e1.member[0].y.ptp);
		assert_true(e1.member[i].ay.rms != e1.member[0].ay.rms);
	}
	/* member 2 is the plain run of its scenario */
	bs_scenario m;
	bs_ensemble_member(&sc, &o, 2, &m);
	assert_int_equal(m.random.seed, e1.seed[2]);
	bs_result r;
	assert_int_equal(bs_run(&m, NULL, &r, &err), BS_OK);
	assert_memory_equal(&r.metrics, &e1.member[2], sizeof r.metrics);
	bs_result_done(&r);
	bs_ensemble_done(&e1);
	bs_ensemble_done(&e2);
}

static void cancel_now(void *user, double fraction)
{
	(void)fraction;
	atomic_store((atomic_int *)user, 1);
}

static void test_cancel_and_errors(void **state)
{
	(void)state;
	bs_scenario sc;
	shortened(&sc, BS_DEFECT_RECTANGULAR, 0.5, 0.1);
	atomic_int flag;
	atomic_init(&flag, 0);
	bs_run_hooks h = { .progress = cancel_now, .user = &flag, .cancel = &flag };
	bs_ensemble_opts o;
	bs_ensemble_opts_default(&o);
	o.members = 20;
	bs_ensemble e;
	bs_error err;
	assert_int_equal(bs_ensemble_run(&sc, &o, &h, &e, &err), BS_ERR_CANCELLED);
	assert_null(e.member);

	o.members = 0;
	assert_int_equal(bs_ensemble_run(&sc, &o, NULL, &e, &err), BS_ERR_RANGE);
	o.members = 2;
	sc.solver.rtol = 0;   /* invalid for the table: validation error */
	assert_int_not_equal(bs_ensemble_run(&sc, &o, NULL, &e, &err), BS_OK);
	bs_ensemble_done(&e);
}

/* A nominal run handed in is member 0: the same members, stats and verdict. */
static void test_nominal_is_member_0(void **state)
{
	(void)state;
	bs_scenario sc;
	shortened(&sc, BS_DEFECT_HALFSINE, 0.5, 0.2);
	sc.solver.method = BS_METHOD_RK4;
	bs_result r;
	bs_error err;
	assert_int_equal(bs_run(&sc, NULL, &r, &err), BS_OK);
	bs_ensemble_opts o;
	bs_ensemble_opts_default(&o);
	o.members = 6;
	o.jobs = 2;
	bs_ensemble a, b;
	assert_int_equal(bs_ensemble_run(&sc, &o, NULL, &a, &err), BS_OK);
	o.nominal = &r;
	assert_int_equal(bs_ensemble_run(&sc, &o, NULL, &b, &err), BS_OK);
	for (int i = 0; i < o.members; i++) {
		assert_memory_equal(&a.member[i], &b.member[i], sizeof a.member[i]);
		assert_memory_equal(&a.initial[i], &b.initial[i], sizeof a.initial[i]);
		assert_int_equal(a.seed[i], b.seed[i]);
		assert_int_equal(a.stats[i].steps, b.stats[i].steps);
	}
	assert_int_equal(a.sensitive, b.sensitive);
	assert_int_equal(a.caveats.n, b.caveats.n);
	for (int k = 0; k < a.caveats.n; k++)
		assert_string_equal(a.caveats.item[k].message, b.caveats.item[k].message);
	bs_ensemble_done(&a);
	bs_ensemble_done(&b);
	bs_result_done(&r);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_percentile_known),
		cmocka_unit_test(test_summary_known_distribution),
		cmocka_unit_test(test_thresholds),
		cmocka_unit_test(test_member_initial),
		cmocka_unit_test(test_start_states),
		cmocka_unit_test(test_bimodal),
		cmocka_unit_test(test_start_ensemble_default),
		cmocka_unit_test(test_periodic_not_sensitive),
		cmocka_unit_test(test_chaotic_sensitive),
		cmocka_unit_test(test_thread_count_invariance),
		cmocka_unit_test(test_member_seeds),
		cmocka_unit_test(test_random_parts_sampled),
		cmocka_unit_test(test_cancel_and_errors),
		cmocka_unit_test(test_nominal_is_member_0),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
