/*
 * ensemble.c - perturbed-initial-state ensembles on the core's parallel-for
 * (parallel.h), and their percentile summaries (see ensemble.h).
 *
 * References: R. J. Hyndman, Y. Fan, "Sample quantiles in statistical
 * packages", Am. Stat. 50 (1996) 361-365 (definition 7, numpy's default);
 * G. Steele, D. Lea, C. Flood, "Fast splittable pseudorandom number
 * generators", OOPSLA 2014 (the SplitMix64 finaliser used as a counter-based
 * generator, so member i's perturbation depends on (seed, i) only).
 */
#include "bearingsim/ensemble.h"
#include "bearingsim/number_text.h"

#include <math.h>
#include <stdio.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "parallel.h"

/*
 * Thresholds on the relative 5-95 % spread, (p95 - p05) / |median|.
 *
 * Measured (tests/bench/bench_solver.c prints the table; numbers in the
 * issue-3 report): with eps = 1e-10, members of periodic cases (normal
 * bearing, rectangular 0.05 and 0.25 mm, half-sine 0.5 mm past its
 * transient) agree to better than 1e-5 in every metric, because a stable
 * periodic orbit forgets the perturbation.  Chaotic cases spread by 5-60 %
 * in PTP of y and y'' and in the extremes, and by 0.3-5 % in RMS values
 * and envelope lines.  Between 1e-5 and the chaotic spreads there are more
 * than two decades, so the threshold is not delicate; it is set where a
 * spread starts to matter to a reader of the number:
 *  - 1 % for the amplitudes people quote (PTP, extremes, RMS, lines): a
 *    number that moves by more than 1 % with a 1e-10 nudge of x0 is not a
 *    property of the bearing but of the run;
 *  - 5 % for crest factor and kurtosis, ratios of peaks that vary more
 *    even between well-converged periodic responses of similar cases;
 *  - frequencies (where the fault lines were found, the largest envelope
 *    line's frequency and its order) take no part in the verdict: a line's
 *    interpolated location wanders by a few % in a chaotic window (3 % for
 *    rectangular 2 mm over 0.1-0.2 s), and the largest line can jump
 *    between two near-equal harmonics; 5 % marks them as spread.
 */
static const struct {
	const char *key;
	double threshold;
	int verdict;
} thresholds[] = {
	{ "crest_factor", 0.05, 1 },
	{ "kurtosis", 0.05, 1 },
	{ "env_peak_frequency", 0.05, 0 },
	{ "env_peak_order", 0.05, 0 },
	{ "line_frequency", 0.05, 0 },
	{ "env_line_frequency", 0.05, 0 },
};
#define DEFAULT_THRESHOLD 0.01

double bs_ensemble_threshold(const char *key, int *verdict)
{
	for (size_t i = 0; i < sizeof thresholds / sizeof thresholds[0]; i++)
		if (strcmp(thresholds[i].key, key) == 0) {
			if (verdict)
				*verdict = thresholds[i].verdict;
			return thresholds[i].threshold;
		}
	if (verdict)
		*verdict = 1;
	return DEFAULT_THRESHOLD;
}

const char *bs_ensemble_kind_name(int kind)
{
	return kind == BS_ENSEMBLE_STARTS ? "starts" : "chaos";
}

int bs_ensemble_kind_parse(const char *name)
{
	if (name && strcmp(name, "chaos") == 0)
		return BS_ENSEMBLE_CHAOS;
	if (name && strcmp(name, "starts") == 0)
		return BS_ENSEMBLE_STARTS;
	return -1;
}

void bs_ensemble_opts_default(bs_ensemble_opts *o)
{
	o->kind = BS_ENSEMBLE_CHAOS;
	o->members = 1;
	o->perturbation = BS_ENSEMBLE_DEFAULT_PERTURBATION;
	o->seed = BS_ENSEMBLE_DEFAULT_SEED;
	o->jobs = 0;
	o->nominal = NULL;
}

int bs_ensemble_default_jobs(void)
{
	long n = sysconf(_SC_NPROCESSORS_ONLN);
	return n >= 1 ? (int)(n > 256 ? 256 : n) : 1;
}

/* SplitMix64 finaliser: a bijective mix of a 64-bit counter. */
static uint64_t mix64(uint64_t z)
{
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
	return z ^ (z >> 31);
}

/* The draws of one member, each its own number of the generator. */
enum { DRAW_X, DRAW_Y, DRAW_VX, DRAW_VY, DRAW_CAGE, DRAW_SEED };

/* 64 random bits from (seed, member, draw). */
static uint64_t draw_bits(uint64_t seed, int member, int draw)
{
	uint64_t key = mix64(seed + 0x9e3779b97f4a7c15u * ((uint64_t)member * 2 + 1));
	return mix64(key + 0x9e3779b97f4a7c15u * (uint64_t)(draw + 1));
}

/* Uniform in [-1, 1) from (seed, member, draw). */
static double uniform_pm1(uint64_t seed, int member, int draw)
{
	return (double)(draw_bits(seed, member, draw) >> 11) * 0x1p-52 - 1.0;
}

/* A defect on a ball tells the balls apart: the starts then span a whole turn. */
double bs_ensemble_cage_span(const bs_scenario *sc)
{
	return bs_scenario_has_defect_at(sc, BS_LOCATION_BALL) ? 2 * M_PI
							       : 2 * M_PI / sc->bearing.balls;
}

void bs_ensemble_member_initial(const bs_scenario *sc, const bs_ensemble_opts *opts,
				int i, bs_initial *out)
{
	*out = sc->initial;
	if (i == 0)
		return;
	if (opts->kind == BS_ENSEMBLE_STARTS) {
		/* Uniform over the disc: radius sqrt(u) R, angle uniform. */
		double radius = fmax(sc->bearing.clearance, 1e-6);
		double r = radius * sqrt(0.5 * (uniform_pm1(opts->seed, i, DRAW_X) + 1));
		double phi = M_PI * uniform_pm1(opts->seed, i, DRAW_Y);
		bs_derived d;
		bs_error err;
		double bpfo = bs_derive(sc, &d, &err) == BS_OK ? d.freq.bpfo : 0;
		double vmax = radius * bpfo;
		out->x = r * cos(phi);
		out->y = r * sin(phi);
		out->vx = vmax * uniform_pm1(opts->seed, i, DRAW_VX);
		out->vy = vmax * uniform_pm1(opts->seed, i, DRAW_VY);
		/* [0, span): one ball pitch, below 360 deg (initial.cage_deg's range) */
		out->cage = bs_ensemble_cage_span(sc) * 0.5 *
			    (uniform_pm1(opts->seed, i, DRAW_CAGE) + 1);
		return;
	}
	if (opts->perturbation == 0)
		return;
	double len = fmax(hypot(sc->initial.x, sc->initial.y), 1e-6);
	double a = opts->perturbation * len;
	out->x += a * uniform_pm1(opts->seed, i, DRAW_X);
	out->y += a * uniform_pm1(opts->seed, i, DRAW_Y);
}

int bs_ensemble_member_seed(const bs_scenario *sc, const bs_ensemble_opts *opts, int i)
{
	if (i == 0)
		return sc->random.seed;
	/* The scenario's seed is mixed in so that changing random.seed changes
	 * every member's randomness, not member 0's alone. */
	uint64_t z = mix64(draw_bits(opts->seed, i, DRAW_SEED) + (uint64_t)sc->random.seed);
	return (int)(z >> 33); /* 31 bits: 0 to 2147483647, random.seed's range */
}

void bs_ensemble_member(const bs_scenario *sc, const bs_ensemble_opts *opts, int i,
			bs_scenario *out)
{
	*out = *sc;
	bs_ensemble_member_initial(sc, opts, i, &out->initial);
	out->random.seed = bs_ensemble_member_seed(sc, opts, i);
}

double bs_percentile_sorted(const double *sorted, size_t n, double p)
{
	if (n == 0)
		return NAN;
	if (n == 1 || p <= 0)
		return sorted[0];
	if (p >= 1)
		return sorted[n - 1];
	double r = p * (double)(n - 1);
	size_t lo = (size_t)floor(r);
	if (lo >= n - 1)
		return sorted[n - 1];
	double f = r - (double)lo;
	/* a + f (b - a) is exact at f = 0 and keeps equal neighbours equal */
	return sorted[lo] + f * (sorted[lo + 1] - sorted[lo]);
}

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

int bs_ensemble_groups(const double *sorted, int n, double rel, int *starts, int max)
{
	int groups = 0;
	for (int i = 0; i < n; i++) {
		double big = fmax(fabs(sorted[i]), i ? fabs(sorted[i - 1]) : 0);
		if (i == 0 || sorted[i] - sorted[i - 1] > rel * big) {
			if (groups < max)
				starts[groups] = i;
			groups++;
		}
	}
	return groups;
}

/* Fewest members in each of the two groups, and in a tight cluster. */
static size_t least_members(size_t n, double fraction)
{
	size_t k = (size_t)ceil(fraction * (double)n);
	return k < 2 ? 2 : k;
}

/* The modes of two groups: each one's median and count, lower first. */
static void set_modes(bs_ensemble_stat *out, double m0, size_t c0, double m1, size_t c1)
{
	int swap = m0 > m1;
	out->bimodal = 1;
	out->mode[0] = swap ? m1 : m0;
	out->mode[1] = swap ? m0 : m1;
	out->mode_count[0] = (int)(swap ? c1 : c0);
	out->mode_count[1] = (int)(swap ? c0 : c1);
}

/* Two groups with a clear gap between them (ensemble.h, first test). */
static int gap_modes(const double *v, size_t n, double threshold, bs_ensemble_stat *out)
{
	size_t cut = 0, least = least_members(n, 0.1);
	double gap = -1;
	for (size_t i = 1; i < n; i++)
		if (v[i] - v[i - 1] > gap) {
			gap = v[i] - v[i - 1];
			cut = i;
		}
	if (cut < least || n - cut < least)
		return 0;
	double wide = fmax(v[cut - 1] - v[0], v[n - 1] - v[cut]);
	if (!(gap > threshold * fabs(out->median) && gap > 2 * wide))
		return 0;
	set_modes(out, bs_percentile_sorted(v, cut, 0.5), cut,
		  bs_percentile_sorted(v + cut, n - cut, 0.5), n - cut);
	return 1;
}

/* A tight cluster the median misses (ensemble.h, second test). */
static int cluster_modes(const double *v, size_t n, double threshold, bs_ensemble_stat *out)
{
	size_t best = 0, lo = 0, hi = 0;
	for (size_t i = 0, j = 0; i < n; i++) {
		while (v[i] - v[j] > threshold * fmax(fabs(v[i]), fabs(v[j])))
			j++;
		if (i - j + 1 > best) {
			best = i - j + 1;
			lo = j;
			hi = i;
		}
	}
	double range = v[n - 1] - v[0];
	if (best < least_members(n, 0.2) || best == n || !(range > 0))
		return 0;
	if (out->median >= v[lo] && out->median <= v[hi])
		return 0;
	double width = fmax(v[hi] - v[lo], 1e-3 * threshold * fabs(v[hi]));
	if ((double)best / width < 20 * (double)n / range)
		return 0;
	/* The rest, the members on either side of the cluster, is sorted too:
	 * its median is read through the index map p -> p or p + best. */
	size_t m = n - best;
	double r = 0.5 * (double)(m - 1), f = r - floor(r);
	size_t k = (size_t)floor(r), k1 = k + 1 < m ? k + 1 : k;
	double a = v[k < lo ? k : k + best], b = v[k1 < lo ? k1 : k1 + best];
	set_modes(out, bs_percentile_sorted(v + lo, best, 0.5), best, a + f * (b - a), m);
	return 1;
}

/* Bimodality of sorted values (ensemble.h). */
static void find_modes(const double *v, size_t n, double threshold, bs_ensemble_stat *out)
{
	if (n < 4)
		return;
	if (!gap_modes(v, n, threshold, out))
		cluster_modes(v, n, threshold, out);
}

void bs_ensemble_summarise(double *values, size_t n, double threshold, bs_ensemble_stat *out)
{
	memset(out, 0, sizeof *out);
	out->threshold = threshold;
	out->verdict = 1;
	for (size_t i = 0; i < n; i++)
		if (!isfinite(values[i])) {
			out->median = out->p05 = out->p95 = out->min = out->max = NAN;
			out->spread = NAN;
			out->sensitive = 1;
			return;
		}
	qsort(values, n, sizeof *values, cmp_double);
	out->median = bs_percentile_sorted(values, n, 0.5);
	out->p05 = bs_percentile_sorted(values, n, 0.05);
	out->p95 = bs_percentile_sorted(values, n, 0.95);
	out->min = n ? values[0] : NAN;
	out->max = n ? values[n - 1] : NAN;
	double w = out->p95 - out->p05;
	if (n == 0)
		out->spread = NAN;
	else if (w == 0)
		out->spread = 0;
	else
		out->spread = out->median != 0 ? w / fabs(out->median) : INFINITY;
	out->sensitive = out->spread > threshold;
	find_modes(values, n, threshold, out);
}

typedef struct pool {
	const bs_scenario *sc;
	const bs_ensemble_opts *opts;
	const bs_run_hooks *hooks;
	bs_ensemble *out;
	atomic_int stop;       /* set on failure or external cancel: members stop */
	pthread_mutex_t lock;  /* guards everything below and the progress hook */
	int done;
	int fail_member;       /* lowest failing member, -1 when none */
	bs_error fail_err;
	double cpu;
	bs_result nominal;     /* member 0, kept for the verdict (trace included) */
	int group_size;        /* members per bs_run_group: 1 .. BS_RUN_GROUP_MAX */
	int first;             /* the first member to run: 1 when the caller gave member 0 */
} pool;

/* bs_run's progress hook: forward the caller's cancel flag to the pool. */
static void member_progress(void *user, double fraction)
{
	(void)fraction;
	pool *p = user;
	if (p->hooks && p->hooks->cancel && atomic_load(p->hooks->cancel))
		atomic_store(&p->stop, 1);
}

/* The parallel-for's stop: a failure or the caller's cancel. */
static int members_stop(void *user)
{
	pool *p = user;
	if (atomic_load(&p->stop))
		return 1;
	if (p->hooks && p->hooks->cancel && atomic_load(p->hooks->cancel)) {
		atomic_store(&p->stop, 1);
		return 1;
	}
	return 0;
}

/* Member i's scenario, its initial state and seed recorded in out. */
static void record_member(const bs_scenario *sc, const bs_ensemble_opts *opts, bs_ensemble *out,
			  int i, bs_scenario *member)
{
	bs_ensemble_member(sc, opts, i, member);
	out->initial[i] = member->initial;
	out->seed[i] = member->random.seed;
}

/*
 * Members group * p->group_size onwards (p->group_size of them, the last
 * group fewer), on any thread.  bs_run_group advances a group's members in
 * the lanes of one loop; each result is the one bs_run would give.
 */
static void run_members(void *user, size_t group, int worker)
{
	(void)worker;
	pool *p = user;
	int n = p->out->members, first = p->first + (int)group * p->group_size;
	int count = n - first < p->group_size ? n - first : p->group_size;
	bs_run_hooks rh = { .progress = member_progress, .user = p, .cancel = &p->stop };
	bs_scenario sc[BS_RUN_GROUP_MAX];
	const bs_scenario *each[BS_RUN_GROUP_MAX] = { 0 };
	for (int i = 0; i < count; i++) {
		record_member(p->sc, p->opts, p->out, first + i, &sc[i]);
		each[i] = &sc[i];
	}
	bs_result r[BS_RUN_GROUP_MAX];
	bs_error err[BS_RUN_GROUP_MAX];
	int failed = -1;
	int rc = bs_run_group(each, count, &rh, r, err, &failed);
	pthread_mutex_lock(&p->lock);
	if (rc == BS_OK) {
		for (int i = 0; i < count; i++) {
			p->out->member[first + i] = r[i].metrics;
			p->out->stats[first + i] = r[i].stats;
			p->cpu += r[i].cpu_seconds;
			p->done++;
			if (p->hooks && p->hooks->progress)
				p->hooks->progress(p->hooks->user, (double)p->done / n);
		}
	} else if (rc != BS_ERR_CANCELLED &&
		   (p->fail_member < 0 || first + failed < p->fail_member)) {
		p->fail_member = first + failed;
		p->fail_err = err[failed];
		atomic_store(&p->stop, 1);
	}
	int keep = rc == BS_OK && first == 0;
	if (keep)
		p->nominal = r[0];  /* freed by bs_ensemble_run after the verdict */
	pthread_mutex_unlock(&p->lock);
	for (int i = rc == BS_OK ? keep : count; i < count; i++)
		bs_result_done(&r[i]);
}

void bs_ensemble_done(bs_ensemble *out)
{
	if (!out)
		return;
	free(out->member);
	free(out->initial);
	free(out->seed);
	free(out->stats);
	free(out->stat);
	memset(out, 0, sizeof *out);
}

static double wall_now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Distinct responses of a start-state ensemble, grouped by PTP of y. */
static void find_responses(bs_ensemble *e, double *vals)
{
	bs_ensemble_verdict *v = &e->verdict;
	int n = e->members, *order = malloc((size_t)n * sizeof *order);
	if (!order)
		return;  /* the verdict then lists no responses; the statistics stand */
	for (int i = 0; i < n; i++)
		vals[i] = e->member[i].y.ptp;
	/* Insertion sort of member indices by value: n is small and the order
	 * of equal values must not depend on the library's qsort. */
	for (int i = 0; i < n; i++) {
		int j = i;
		while (j > 0 && vals[order[j - 1]] > vals[i])
			order[j] = order[j - 1], j--;
		order[j] = i;
	}
	double *sorted = malloc((size_t)n * sizeof *sorted);
	int *starts = malloc((size_t)(n + 1) * sizeof *starts);
	if (sorted && starts) {
		for (int i = 0; i < n; i++)
			sorted[i] = vals[order[i]];
		int g = bs_ensemble_groups(sorted, n, DEFAULT_THRESHOLD, starts, n);
		starts[g] = n;
		v->n_responses = g;
		/* Most common first; among equals the smaller response first
		 * (insertion into a short list: stable, no qsort order issues). */
		int kept = 0;
		for (int k = 0; k < g; k++) {
			int count = starts[k + 1] - starts[k];
			const bs_metrics *first = &e->member[order[starts[k]]];
			bs_ensemble_response r = {
				.y_ptp = bs_percentile_sorted(sorted + starts[k], (size_t)count, 0.5),
				.count = count, .cls = first->response.cls,
				.period = first->response.period,
			};
			int j = kept;
			while (j > 0 && v->response[j - 1].count < count)
				j--;
			if (j >= BS_ENSEMBLE_MAX_RESPONSES)
				continue;
			if (kept < BS_ENSEMBLE_MAX_RESPONSES)
				kept++;
			memmove(&v->response[j + 1], &v->response[j],
				(size_t)(kept - 1 - j) * sizeof r);
			v->response[j] = r;
		}
	}
	free(starts);
	free(sorted);
	free(order);
}

/* The ensemble's contribution to the caveats (ensemble.h, caveats.h). */
static void make_verdict(bs_ensemble *e, int random_parts, double *vals)
{
	bs_ensemble_verdict *v = &e->verdict;
	memset(v, 0, sizeof *v);
	v->kind = e->opts.kind;
	v->members = e->members;
	v->perturbation = e->opts.perturbation;
	v->sensitive = e->sensitive;
	v->random = random_parts;
	double worst = -1;
	for (size_t k = 0; k < e->n_metrics; k++) {
		const bs_ensemble_stat *s = &e->stat[k];
		if (!s->verdict)
			continue;
		double ratio = s->threshold > 0 ? s->spread / s->threshold : 0;
		if (ratio != ratio || ratio > 1e300)
			ratio = 1e300;
		if (ratio > worst) {
			worst = ratio;
			snprintf(v->worst_key, sizeof v->worst_key, "%s", e->defs[k].key);
			v->worst_spread = s->spread;
			v->worst_threshold = s->threshold;
		}
		if (!s->bimodal)
			continue;
		v->bimodal++;
		/* The caveat names the headline metric when it is bimodal. */
		if (v->bimodal == 1 || strcmp(e->defs[k].key, "y_ptp") == 0) {
			snprintf(v->bimodal_key, sizeof v->bimodal_key, "%s", e->defs[k].key);
			memcpy(v->mode, s->mode, sizeof v->mode);
			memcpy(v->mode_count, s->mode_count, sizeof v->mode_count);
		}
	}
	if (v->kind == BS_ENSEMBLE_STARTS)
		find_responses(e, vals);
}

int bs_ensemble_run(const bs_scenario *sc, const bs_ensemble_opts *opts,
		    const bs_run_hooks *hooks, bs_ensemble *out, bs_error *err)
{
	double t0 = wall_now();
	memset(out, 0, sizeof *out);
	bs_error_clear(err);
	if (opts->members < 1 || opts->members > BS_ENSEMBLE_MAX_MEMBERS)
		return bs_error_set(err, BS_ERR_RANGE, "ensemble",
				    "--ensemble %d is outside 1 to %d members", opts->members,
				    BS_ENSEMBLE_MAX_MEMBERS);
	if (opts->kind != BS_ENSEMBLE_CHAOS && opts->kind != BS_ENSEMBLE_STARTS)
		return bs_error_set(err, BS_ERR_RANGE, "ensemble-kind",
				    "ensemble kind %d is neither chaos nor starts", opts->kind);
	if (!(opts->perturbation >= 0 && opts->perturbation <= 1e-2))
		return bs_error_set(err, BS_ERR_RANGE, "perturbation",
				    "--perturbation %s is outside 0 to 0.01", bs_num(opts->perturbation).s);
	int rc = bs_scenario_validate(sc, err);
	if (rc)
		return rc;

	int n = opts->members;
	out->opts = *opts;
	out->members = n;
	out->defs = bs_metric_defs(&out->n_metrics);
	out->member = calloc((size_t)n, sizeof *out->member);
	out->initial = calloc((size_t)n, sizeof *out->initial);
	out->seed = calloc((size_t)n, sizeof *out->seed);
	out->stats = calloc((size_t)n, sizeof *out->stats);
	out->stat = calloc(out->n_metrics, sizeof *out->stat);
	double *vals = malloc((size_t)n * sizeof *vals);
	if (!out->member || !out->initial || !out->seed || !out->stats || !out->stat || !vals) {
		free(vals);
		bs_ensemble_done(out);
		return bs_error_set(err, BS_ERR_NOMEM, "", "cannot allocate an ensemble of %d", n);
	}

	int jobs = opts->jobs > 0 ? opts->jobs : bs_ensemble_default_jobs();
	if (jobs > n)
		jobs = n;
	out->opts.jobs = jobs;

	/* Member 0 is the scenario itself: the caller may have run it. */
	int first = opts->nominal ? 1 : 0;
	if (first) {
		bs_scenario m0;
		record_member(sc, opts, out, 0, &m0);
		out->member[0] = opts->nominal->metrics;
		out->stats[0] = opts->nominal->stats;
	}
	/* Groups enough to keep every job busy, as large as the lanes allow. */
	int per_job = (n - first + jobs - 1) / jobs;
	pool p = { .sc = sc, .opts = opts, .hooks = hooks, .out = out, .fail_member = -1,
		   .group_size = per_job < 1 ? 1 : per_job < BS_RUN_GROUP_MAX ? per_job
							       : BS_RUN_GROUP_MAX,
		   .first = first, .done = first };
	atomic_init(&p.stop, 0);
	pthread_mutex_init(&p.lock, NULL);
	size_t groups = ((size_t)(n - first) + (size_t)p.group_size - 1) / (size_t)p.group_size;
	bs_parallel_for(jobs, groups, run_members, members_stop, &p);
	pthread_mutex_destroy(&p.lock);

	if (p.fail_member >= 0) {
		rc = bs_error_set(err, p.fail_err.status, p.fail_err.key, "ensemble member %d: %s",
				  p.fail_member, p.fail_err.msg);
	} else if (p.done < n) {
		rc = bs_error_set(err, BS_ERR_CANCELLED, "", "the ensemble was cancelled after "
				  "%d of %d members", p.done, n);
	}
	if (rc) {
		bs_result_done(&p.nominal);
		free(vals);
		bs_ensemble_done(out);
		return rc;
	}

	for (size_t k = 0; k < out->n_metrics; k++) {
		const bs_metric_def *d = &out->defs[k];
		for (int i = 0; i < n; i++)
			vals[i] = d->get(&out->member[i]);
		int verdict;
		double th = bs_ensemble_threshold(d->key, &verdict);
		bs_ensemble_summarise(vals, (size_t)n, th, &out->stat[k]);
		out->stat[k].verdict = verdict;
		if (opts->kind == BS_ENSEMBLE_CHAOS && verdict && out->stat[k].sensitive)
			out->sensitive = 1;
	}
	make_verdict(out, sc->slip.jitter > 0 || sc->noise.enabled, vals);
	bs_caveats_build(&out->caveats, first ? opts->nominal : &p.nominal, &out->verdict, NULL);
	bs_result_done(&p.nominal);
	free(vals);
	out->cpu_seconds = p.cpu;
	out->wall_seconds = wall_now() - t0;
	return BS_OK;
}
