/*
 * run.c - the whole pipeline of one run: validate, derive, integrate in
 * chunks (progress, cancel), then metrics and spectra of the window.
 */
#include "bearingsim/run.h"
#include "bearingsim/noise.h"
#include "bearingsim/velocity.h"

#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fft_ws.h"
#include "sim_internal.h"

/* Simulated time per advance call: small enough for a live progress bar
 * and a prompt cancel, large enough that the call overhead is nil. */
#define BS_RUN_CHUNKS 100

static double thread_cpu_seconds(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/*
 * One FFT workspace per thread, kept between runs: its buffers are a few
 * MiB whose fresh pages cost more to fault in than the transforms do.  A
 * thread-specific key (not shared state) frees it when the thread ends.
 */
static pthread_key_t ws_key;
static pthread_once_t ws_once = PTHREAD_ONCE_INIT;

static void free_cached_ws(void *ws) { bs_fft_ws_free(ws); }

static void make_ws_key(void) { pthread_key_create(&ws_key, free_cached_ws); }

/* The calling thread's workspace for length n (made or remade as needed). */
static bs_fft_ws *thread_ws(size_t n, bs_error *err)
{
	pthread_once(&ws_once, make_ws_key);
	bs_fft_ws *ws = pthread_getspecific(ws_key);
	if (ws && bs_fft_ws_length(ws) == n)
		return ws;
	bs_fft_ws_free(ws);
	pthread_setspecific(ws_key, NULL);
	ws = bs_fft_ws_new(n, err);
	if (ws)
		pthread_setspecific(ws_key, ws);
	return ws;
}

/*
 * Fault lines are searched this many bins either side of the fault
 * frequency: a sine's largest Hann bin lies within half a bin of it, and
 * one bin more leaves room for a line pulled by a neighbour; lines closer
 * than that are not resolved by the Hann main lobe (+-2 bins) anyway.
 */
#define LINE_SEARCH_BINS 1.5

/* The paper's reading: the bins nearest f of the rectangular spectra. */
static void read_bins(const bs_scenario *sc, double f, const bs_spectrum *disp,
		      const bs_spectrum *env, bs_metrics *m)
{
	m->disp_line = bs_spectrum_line(disp, f, &m->line_frequency);
	m->env_line = bs_spectrum_line(env, f, &m->env_line_frequency);
	for (size_t k = 1; k < env->n && (double)k * env->df <= sc->analysis.env_peak_max; k++) {
		if (env->amp[k] > m->env_peak) {
			m->env_peak = env->amp[k];
			m->env_peak_frequency = (double)k * env->df;
		}
	}
}

/*
 * Lines of the Hann spectra of y and of the envelope (mean removed, in
 * place), interpolated: they do not depend on where f falls against the
 * bins (README, "Fault lines").
 */
static int read_interpolated(bs_fft_ws *ws, const bs_scenario *sc, const bs_trace *tr,
			     const double *y, double *envelope, double f, bs_metrics *m)
{
	bs_spectrum hann = { 0 };
	bs_spectral_line line;
	int rc = bs_amplitude_spectrum_windowed(ws, y, tr->fs, sc->analysis.scaling,
						BS_WINDOW_HANN, &hann);
	if (rc)
		return rc;
	double halfwidth = LINE_SEARCH_BINS * hann.df;
	bs_spectrum_peak_near(&hann, f, halfwidth, &line);
	m->disp_line = line.amplitude;
	m->line_frequency = line.frequency;

	double mean = 0;
	for (size_t k = 0; k < tr->n; k++)
		mean += envelope[k];
	mean /= (double)tr->n;
	for (size_t k = 0; k < tr->n; k++)
		envelope[k] -= mean;
	if (!(rc = bs_amplitude_spectrum_windowed(ws, envelope, tr->fs, BS_SCALING_SINGLE_SIDED,
						  BS_WINDOW_HANN, &hann))) {
		bs_spectrum_peak_near(&hann, f, halfwidth, &line);
		m->env_line = line.amplitude;
		m->env_line_frequency = line.frequency;
		bs_spectrum_peak_largest(&hann, 0, sc->analysis.env_peak_max, &line);
		m->env_peak = line.amplitude;
		m->env_peak_frequency = line.frequency;
	}
	bs_spectrum_done(&hann);
	return rc;
}

int bs_analyse(const bs_scenario *sc, const bs_derived *d, const bs_trace *tr,
	       bs_fft_ws *ws, bs_spectrum *disp, bs_spectrum *env, bs_metrics *m,
	       bs_error *err)
{
	int rc = BS_OK;
	if (tr->n < 2)
		return bs_error_set(err, BS_ERR_RANGE, "", "a trace of %zu samples cannot be analysed",
				    tr->n);
	if (ws && bs_fft_ws_length(ws) != tr->n)
		return bs_error_set(err, BS_ERR_RANGE, "",
				    "FFT workspace of length %zu given for a trace of %zu samples",
				    bs_fft_ws_length(ws), tr->n);
	if (!ws && !(ws = thread_ws(tr->n, err)))
		return err ? (int)err->status : BS_ERR_FFT;
	memset(m, 0, sizeof *m);
	/* y and y'' of the chosen output: shaft, housing or sensor. */
	const double *out_y, *out_a;
	bs_trace_output(tr, sc->analysis.output, &out_y, &out_a);
	double *envelope = bs_fft_ws_scratch(ws);
	bs_signal_stats_compute(tr->x, tr->n, &m->x);
	bs_signal_stats_compute(out_y, tr->n, &m->y);
	bs_signal_stats_compute(tr->ax, tr->n, &m->ax);
	bs_signal_stats_compute(out_a, tr->n, &m->ay);
	if ((rc = bs_velocity_rms_band(ws, out_a, tr->fs, BS_VELOCITY_BAND_LOW_HZ,
				       BS_VELOCITY_BAND_HIGH_HZ, &m->vel_rms, err)))
		goto out;

	if ((rc = bs_amplitude_spectrum(ws, out_y, tr->fs, sc->analysis.scaling, disp)))
		goto out;
	bs_envelope_opts eo = {
		.method = sc->analysis.envelope,
		.band_low = sc->analysis.envelope_band_low,
		.band_high = sc->analysis.envelope_band_high,
	};
	if ((rc = bs_envelope_spectrum(ws, out_a, tr->fs, &eo, env, envelope, err)))
		goto out;

	bs_response_classify(tr, bs_response_forcing_hz(sc, d), &m->response);
	/* The line the defect's location excites (BPFO, BPFI, 2xBSF; the
	 * VCF = ORDF = BPFO of the varying compliance without a defect). */
	if (sc->analysis.line_estimator == BS_LINE_BIN)
		read_bins(sc, d->fault_frequency, disp, env, m);
	else if ((rc = read_interpolated(ws, sc, tr, out_y, envelope, d->fault_frequency, m)))
		goto out;
	m->env_peak_order = m->env_peak_frequency / d->freq.bpfo;
out:
	if (rc == BS_ERR_NOMEM)
		bs_error_set(err, rc, "", "cannot allocate the spectra");
	return rc;
}

/*
 * analysis.window_start_s = auto: keep the last whole ball passes after the
 * response settled (run.h).  The trace's channels are moved down in place.
 */
static void choose_window(const bs_scenario *sc, const bs_derived *d, bs_trace *tr)
{
	double f = bs_response_forcing_hz(sc, d), span = bs_scenario_duration(sc);
	double from = bs_response_settled_from(tr, f, span / 2, NULL);
	if (!isfinite(from))
		from = span / 2;
	double t_end = tr->t0 + (double)tr->n / tr->fs;
	double passes = floor((t_end - from) * f + 1e-9);
	size_t m = passes >= 1 ? (size_t)llround(passes / f * tr->fs) : tr->n;
	if (m < 64)
		m = 64;  /* bs_scenario_validate guarantees the span holds this many */
	if (m >= tr->n)
		return;
	size_t k0 = tr->n - m;
	double *chan[] = { tr->x, tr->y, tr->vx, tr->vy, tr->ax, tr->ay,
			   tr->housing_y, tr->housing_a, tr->sensor_y, tr->sensor_a };
	for (size_t c = 0; c < sizeof chan / sizeof chan[0]; c++)
		if (chan[c]) /* the path's channels exist only with the path */
			memmove(chan[c], chan[c] + k0, m * sizeof *chan[c]);
	tr->t0 = bs_trace_time(tr, k0);
	tr->n = m;
}

void bs_result_done(bs_result *out)
{
	if (!out)
		return;
	bs_trace_done(&out->trace);
	bs_spectrum_done(&out->disp);
	bs_spectrum_done(&out->env);
	memset(out, 0, sizeof *out);
}

/*
 * The run's first part: the checks, the derived quantities into out, and
 * the simulator (NULL with *rc and err set on failure).
 */
static bs_sim *run_start(const bs_scenario *sc, bs_result *out, int *rc, bs_error *err)
{
	memset(out, 0, sizeof *out);
	bs_error_clear(err);
	if ((*rc = bs_scenario_validate(sc, err)))
		return NULL;
	out->scenario = *sc;
	/* The result states the span it simulated (auto resolved, scenario.h). */
	out->scenario.solver.duration = bs_scenario_duration(sc);
	if ((*rc = bs_derive(sc, &out->derived, err)))
		return NULL;
	/* The simulation records from bs_scenario_record_start (0 for auto). */
	bs_scenario rec = *sc;
	rec.analysis.window_start = bs_scenario_record_start(sc);
	bs_sim *sim = bs_sim_new(&rec, &out->derived, err);
	if (!sim)
		*rc = err ? (int)err->status : BS_ERR_NOMEM;
	return sim;
}

/* The run's cancel flag, as bs_run reports it. */
static int run_cancelled(const bs_run_hooks *hooks, bs_error *err)
{
	if (hooks && hooks->cancel && atomic_load(hooks->cancel))
		return bs_error_set(err, BS_ERR_CANCELLED, "", "the run was cancelled");
	return BS_OK;
}

/*
 * The run's last part, after the integration ended with rc: the trace and
 * statistics into out (sim is freed), the window, the noise, the analysis
 * and the verdict.  On failure out is released.
 */
static int run_finish(const bs_scenario *sc, bs_sim *sim, int rc, bs_result *out, bs_error *err)
{
	bs_sim_stats(sim, &out->stats);
	bs_sim_take_trace(sim, &out->trace);
	bs_sim_free(sim);
	if (!rc && bs_scenario_window_auto(sc)) {
		choose_window(sc, &out->derived, &out->trace);
		out->window_auto = 1;
		out->scenario.analysis.window_start = out->trace.t0;
	}
	if (!rc)
		bs_noise_apply(sc, &out->trace);
	if (!rc)
		rc = bs_analyse(sc, &out->derived, &out->trace, NULL, &out->disp, &out->env,
				&out->metrics, err);
	if (rc) {
		bs_result_done(out);
		return rc;
	}
	/* The verdict: without contact the motion is a free decay inside the
	 * clearance, and without a forcing that repeats every ball pass no
	 * response can; either way the sections mean nothing (caveats.h). */
	out->contact_fraction = bs_contact_fraction(sc, &out->derived, &out->trace);
	if (out->contact_fraction <= 0 || !bs_response_forcing_periodic(sc, NULL)) {
		memset(&out->metrics.response, 0, sizeof out->metrics.response);
		out->metrics.response.cls = BS_RESPONSE_NONE;
		out->metrics.response.settled_from = out->metrics.response.settle_estimate = NAN;
	}
	bs_caveats_build(&out->caveats, out, NULL, NULL);
	return BS_OK;
}

int bs_run_group(const bs_scenario *const *sc, int n, const bs_run_hooks *hooks,
		 bs_result *out, bs_error *err, int *failed)
{
	double cpu0 = thread_cpu_seconds();
	bs_sim *sim[BS_RUN_GROUP_MAX] = { 0 };
	int rc = BS_OK;
	*failed = -1;
	if (n < 1 || n > BS_RUN_GROUP_MAX) {
		*failed = 0;
		return bs_error_set(&err[0], BS_ERR_RANGE, "", "a group holds 1 to %d runs (got %d)",
				    BS_RUN_GROUP_MAX, n);
	}
	for (int i = 0; i < n && !rc; i++)
		if (!(sim[i] = run_start(sc[i], &out[i], &rc, &err[i])))
			*failed = i;
	double span = rc ? 0 : bs_scenario_duration(sc[0]), chunk = span / BS_RUN_CHUNKS;
	while (!rc && !bs_sim_done(sim[0])) {
		if ((rc = run_cancelled(hooks, &err[0]))) {
			*failed = 0;
			break;
		}
		if ((rc = bs_sim_advance_group(sim, n, bs_sim_time(sim[0]) + chunk, failed, err)))
			break;
		if (hooks && hooks->progress)
			hooks->progress(hooks->user, bs_sim_progress(sim[0]));
	}
	double shared = (thread_cpu_seconds() - cpu0) / n;
	for (int i = 0; i < n; i++) {
		if (!sim[i]) {
			if (i != *failed)
				memset(&out[i], 0, sizeof out[i]);
			continue;
		}
		double cpu1 = thread_cpu_seconds();
		int ri = run_finish(sc[i], sim[i], rc ? (i == *failed ? rc : BS_ERR_CANCELLED) : BS_OK,
				    &out[i], &err[i]);
		if (ri && !rc) {
			rc = ri;
			*failed = i;
		}
		if (!ri)
			out[i].cpu_seconds = shared + thread_cpu_seconds() - cpu1;
	}
	if (rc)
		for (int i = 0; i < n; i++)
			if (i != *failed)
				bs_result_done(&out[i]);
	return rc;
}

/* A group of one: the same pipeline, the single kernel's advance. */
int bs_run(const bs_scenario *sc, const bs_run_hooks *hooks, bs_result *out, bs_error *err)
{
	int failed;
	bs_error unused;
	return bs_run_group(&sc, 1, hooks, out, err ? err : &unused, &failed);
}
