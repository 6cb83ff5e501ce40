/*
 * run.h - one complete run: derive, integrate, analyse.
 *
 * bs_run() is what front-ends call: it owns the whole pipeline of doc/model.md
 * (solver -> trace of the analysis window -> metrics and spectra) and fills a
 * bs_result that the caller frees with bs_result_done().
 */
#ifndef BS_RUN_H
#define BS_RUN_H

#include <stdatomic.h>
#include "bearingsim/geometry.h"
#include "bearingsim/solver.h"
#include "bearingsim/spectrum.h"
#include "bearingsim/metrics.h"
#include "bearingsim/poincare.h"
#include "bearingsim/caveats.h"

/* The readouts of one run, SI units. */
typedef struct bs_metrics {
	bs_signal_stats x, y;     /* displacement, m */
	bs_signal_stats ax, ay;   /* acceleration, m/s^2 */
	/* RMS velocity of y over ISO 10816 / 20816's 10 to 1000 Hz, from ay
	 * integrated in the frequency domain (velocity.h), m/s. */
	double vel_rms;
	/*
	 * Fault lines (README, "Fault lines"), read as analysis.line_estimator
	 * says: interpolated - the Hann-spectrum peak within 1.5 bins of the
	 * VCF/ORDF, frequency and amplitude interpolated (frequency NAN when no
	 * peak lies there); bin - the paper's, the rectangular-window bin
	 * nearest the VCF/ORDF and its frequency.
	 */
	double line_frequency;    /* where the y spectrum's line was found, Hz */
	double disp_line;         /* its amplitude, m */
	double env_line_frequency;/* where the envelope spectrum's line was found, Hz */
	double env_line;          /* its amplitude (envelope of ay), m/s^2 */
	/* Largest envelope line up to analysis.env_peak_max_hz, wherever it is;
	 * often a harmonic of the fault line, not the line itself. */
	double env_peak;          /* m/s^2 */
	double env_peak_frequency;/* where it is, Hz */
	double env_peak_order;    /* env_peak_frequency / BPFO: 1 the fault line, 2 its
				     second harmonic, 0.5 a subharmonic (period-2) */
	bs_response response;     /* periodic, settling or irregular (poincare.h) */
} bs_metrics;

typedef struct bs_result {
	bs_scenario scenario;     /* copy of what was run; an auto window start is
				   * replaced by the start chosen */
	int window_auto;          /* 1 when the run chose the window (scenario.h) */
	bs_derived derived;
	bs_solver_stats stats;
	bs_trace trace;           /* analysis window, owned */
	bs_spectrum disp;         /* amplitude spectrum of y, m, owned */
	bs_spectrum env;          /* envelope spectrum of ay, m/s^2, owned */
	bs_metrics metrics;
	double contact_fraction;  /* window samples with a ball in contact, 0..1 */
	bs_caveats caveats;       /* the verdict from the run alone (caveats.h);
				   * rebuilt by front-ends that ran an ensemble */
	double cpu_seconds;       /* thread CPU time spent in bs_run */
} bs_result;

typedef struct bs_run_hooks {
	/* Called now and then with the fraction done (0..1); may be NULL. */
	void (*progress)(void *user, double fraction);
	void *user;
	/* When non-NULL and non-zero, the run stops with BS_ERR_CANCELLED. */
	const atomic_int *cancel;
} bs_run_hooks;

/*
 * Validate sc, simulate and analyse it.  hooks may be NULL.
 * With analysis.window_start_s = auto the whole span is recorded and the
 * window is the last whole ball passes (1/BPFO each) from the time the
 * Poincare sections repeat (bs_response_settled_from, judged against the
 * ranges over the span's second half); where they never do, the last
 * whole passes of the span's second half, and the verdict says it has
 * not settled.
 * On success out owns its buffers (bs_result_done); on error out is empty and
 * err says why (validation errors name the key and range).
 */
int bs_run(const bs_scenario *sc, const bs_run_hooks *hooks, bs_result *out,
	   bs_error *err);

/* The most runs bs_run_group integrates side by side. */
#define BS_RUN_GROUP_MAX 8

/*
 * bs_run for n (1 .. BS_RUN_GROUP_MAX) scenarios at once: out[i] and err[i]
 * are run i's.  Where the scenarios differ only in the initial state and
 * random.seed, use the paper's scheme (solver.method = rk4) without slip or
 * the path, and sample at the step (analysis.sample_rate_hz = 0), their
 * integration advances them in lanes of one loop that share the ball
 * tables (bearing_rk4_lanes.h); otherwise one after the other.  Either way
 * every result is bit-identical to bs_run's for its scenario.
 * Returns BS_OK with every out[i] owned by the caller, or the first
 * failure's status with *failed its index, out[*failed] empty and
 * err[*failed] saying why; the other results are then released too.  Each
 * cpu_seconds holds an equal share of the shared integration.
 */
int bs_run_group(const bs_scenario *const *sc, int n, const bs_run_hooks *hooks,
		 bs_result *out, bs_error *err, int *failed);

/*
 * Analyse a trace that is already filled: metrics and both spectra.
 * ws may be NULL (the calling thread's cached workspace is used: made on
 * first use, remade for a new length, freed when the thread ends) or one of
 * the trace length.  Returns BS_OK, BS_ERR_RANGE (with err) for a workspace
 * of another length or a trace of fewer than 2 samples, BS_ERR_NOMEM.
 */
int bs_analyse(const bs_scenario *sc, const bs_derived *d, const bs_trace *tr,
	       bs_fft_ws *ws, bs_spectrum *disp, bs_spectrum *env,
	       bs_metrics *m, bs_error *err);

/* Free everything out owns; out becomes empty.  Safe on a zeroed result. */
void bs_result_done(bs_result *out);

#endif /* BS_RUN_H */
