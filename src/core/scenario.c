/*
 * scenario.c - defaults from the parameter table, and the checks that span
 * several parameters (each parameter's own range is the table's business).
 */
#include "bearingsim/scenario.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "bearingsim/number_text.h"
#include "bearingsim/params.h"

/* Largest analysis trace we allocate: 6 channels x 8 bytes x 2e7 = 960 MB. */
#define BS_MAX_SAMPLES 20000000u

void bs_scenario_default(bs_scenario *sc)
{
	size_t n;
	const bs_param *p = bs_params(&n);
	memset(sc, 0, sizeof *sc);
	for (size_t i = 0; i < n; i++)
		bs_param_set(sc, &p[i], p[i].def, NULL);
}

double bs_scenario_sample_rate(const bs_scenario *sc)
{
	return sc->analysis.sample_rate > 0 ? sc->analysis.sample_rate : 1.0 / sc->solver.step;
}

int bs_scenario_window_auto(const bs_scenario *sc)
{
	return sc->analysis.window_start == BS_ANALYSIS_WINDOW_AUTO;
}

double bs_scenario_record_start(const bs_scenario *sc)
{
	return bs_scenario_window_auto(sc) ? 0 : sc->analysis.window_start;
}

int bs_scenario_duration_auto(const bs_scenario *sc)
{
	return sc->solver.duration == BS_PARAM_AUTO_VALUE;
}

int bs_scenario_has_defect_at(const bs_scenario *sc, int location)
{
	if (sc->defect.shape != BS_DEFECT_NONE && sc->defect.location == location)
		return 1;
	for (int k = 0; k < sc->n_more_defects && k < BS_MAX_DEFECTS - 1; k++)
		if (sc->more_defects[k].shape != BS_DEFECT_NONE &&
		    sc->more_defects[k].location == location)
			return 1;
	return 0;
}

double bs_scenario_duration(const bs_scenario *sc)
{
	if (!bs_scenario_duration_auto(sc))
		return sc->solver.duration;
	if (!bs_scenario_has_defect_at(sc, BS_LOCATION_INNER) &&
	    !bs_scenario_has_defect_at(sc, BS_LOCATION_BALL))
		return BS_PAPER_SPAN_S;
	/* The window as the user placed it; auto windows start at the paper's 0.35 s. */
	double start = bs_scenario_window_auto(sc) ? BS_PAPER_SPAN_S / 2 : sc->analysis.window_start;
	return fmax(BS_PAPER_SPAN_S, start + BS_MODULATED_WINDOW_S);
}

size_t bs_scenario_window_samples(const bs_scenario *sc)
{
	double n = (bs_scenario_duration(sc) - bs_scenario_record_start(sc)) *
		   bs_scenario_sample_rate(sc);
	return n > 0 ? (size_t)llround(n) : 0;
}

const char *bs_defect_shape_name(int shape)
{
	const bs_param *p = bs_param_find("defect.shape");
	return shape >= 0 && shape <= (int)p->max ? p->choices[shape] : "?";
}

const char *bs_method_name(int method)
{
	const bs_param *p = bs_param_find("solver.method");
	return method >= 0 && method <= (int)p->max ? p->choices[method] : "?";
}

static int check_ranges(const bs_scenario *sc, bs_error *err)
{
	size_t n;
	const bs_param *p = bs_params(&n);
	for (size_t i = 0; i < n; i++) {
		int rc = bs_param_check(sc, &p[i], err);
		if (rc)
			return rc;
	}
	return BS_OK;
}

/* An SI length as text in mm, as it was typed, for messages (number_text.h). */
#define MM(metres) bs_num_scaled((metres), 1e-3).s

/* The checks one defect must pass beyond its rows' ranges. */
static int check_defect(const bs_scenario *sc, const bs_defect *d, bs_error *err)
{
	const bs_bearing *b = &sc->bearing;
	if (d->shape != BS_DEFECT_NONE && d->length >= b->ball_diameter)
		return bs_error_set(err, BS_ERR_INVALID, "defect.length_mm",
				    "defect.length_mm = %s must be below the ball diameter "
				    "bearing.ball_diameter_mm = %s (eq. 2 has no solution otherwise)",
				    MM(d->length), MM(b->ball_diameter));

	/* The paper's span rule, 2 asin(Ld / r), needs Ld <= r: on a ball that
	 * is half its diameter. */
	if (d->shape != BS_DEFECT_NONE && d->location == BS_LOCATION_BALL &&
	    d->span == BS_SPAN_PAPER && d->length > b->ball_diameter / 2)
		return bs_error_set(err, BS_ERR_INVALID, "defect.length_mm",
				    "defect.length_mm = %s: a ball defect under defect.span = paper "
				    "must not exceed the ball radius %s mm (use defect.span = "
				    "geometric for up to the ball diameter)",
				    MM(d->length), MM(b->ball_diameter / 2));
	return BS_OK;
}

int bs_scenario_validate(const bs_scenario *sc, bs_error *err)
{
	int rc = check_ranges(sc, err);
	if (rc)
		return rc;

	const bs_bearing *b = &sc->bearing;
	if (!(b->inner_race_diameter < b->pitch_diameter && b->pitch_diameter < b->outer_race_diameter))
		return bs_error_set(err, BS_ERR_INVALID, "bearing.pitch_diameter_mm",
				    "bearing.pitch_diameter_mm = %s must lie between "
				    "bearing.inner_race_diameter_mm = %s and bearing.outer_race_diameter_mm = %s",
				    MM(b->pitch_diameter), MM(b->inner_race_diameter),
				    MM(b->outer_race_diameter));
	if (!(b->ball_diameter < b->outer_race_diameter - b->inner_race_diameter + 1e-12))
		return bs_error_set(err, BS_ERR_INVALID, "bearing.ball_diameter_mm",
				    "bearing.ball_diameter_mm = %s must not exceed the radial gap "
				    "Do - Di = %s mm", MM(b->ball_diameter),
				    MM(b->outer_race_diameter - b->inner_race_diameter));
	if (b->balls * b->ball_diameter >= M_PI * b->pitch_diameter)
		return bs_error_set(err, BS_ERR_INVALID, "bearing.balls",
				    "%d balls of %s mm do not fit on a %s mm pitch circle "
				    "(at most %d)", b->balls, MM(b->ball_diameter),
				    MM(b->pitch_diameter),
				    (int)ceil(M_PI * b->pitch_diameter / b->ball_diameter) - 1);

	int rc2 = check_defect(sc, &sc->defect, err);
	if (rc2)
		return rc2;
	if (sc->n_more_defects < 0 || sc->n_more_defects > BS_MAX_DEFECTS - 1)
		return bs_error_set(err, BS_ERR_INVALID, "defect",
				    "a scenario has 1 to %d defects (got %d)", BS_MAX_DEFECTS,
				    sc->n_more_defects + 1);
	if (sc->n_more_defects > 0 && (sc->n_more_defects + 1) * b->balls > 63)
		return bs_error_set(err, BS_ERR_INVALID, "defect",
				    "%d defects on %d balls: at most 63 ball-defect pairs",
				    sc->n_more_defects + 1, b->balls);
	for (int k = 0; k < sc->n_more_defects; k++) {
		/* Each listed defect meets the table's ranges and the same checks. */
		bs_scenario one = *sc;
		one.defect = sc->more_defects[k];
		one.n_more_defects = 0;
		if ((rc2 = check_ranges(&one, err)) || (rc2 = check_defect(&one, &one.defect, err))) {
			if (err) {
				char msg[BS_ERROR_MSG_MAX];
				snprintf(msg, sizeof msg, "%s", err->msg);
				snprintf(err->msg, sizeof err->msg, "defect %d of the list: %.400s",
					 k + 2, msg);
			}
			return rc2;
		}
	}

	const bs_solver *s = &sc->solver;
	const bs_analysis *a = &sc->analysis;
	double t0 = bs_scenario_record_start(sc), span = bs_scenario_duration(sc);
	if (t0 >= span)
		return bs_error_set(err, BS_ERR_INVALID, "analysis.window_start_s",
				    "analysis.window_start_s = %s must be before solver.duration_s = %s",
				    bs_num(a->window_start).s, bs_num(span).s);
	if (s->step > (span - t0) / 16)
		return bs_error_set(err, BS_ERR_INVALID, "solver.step_s",
				    "solver.step_s = %s is too coarse for an analysis window of %s s "
				    "(at most %s)", bs_num(s->step).s, bs_num(span - t0).s,
				    bs_num((span - t0) / 16).s);

	double fs = bs_scenario_sample_rate(sc);
	size_t n = bs_scenario_window_samples(sc);
	if (n < 64)
		return bs_error_set(err, BS_ERR_INVALID, "analysis.sample_rate_hz",
				    "the analysis window holds %zu samples at %s Hz; at least 64 are needed",
				    n, bs_num(fs).s);
	if (n > BS_MAX_SAMPLES)
		return bs_error_set(err, BS_ERR_INVALID, "analysis.sample_rate_hz",
				    "the analysis window would hold %zu samples at %s Hz; the limit is %u "
				    "(shorten the window or lower analysis.sample_rate_hz)",
				    n, bs_num(fs).s, BS_MAX_SAMPLES);

	double lo = a->envelope_band_low > 0 ? a->envelope_band_low : fs / 4;
	double hi = a->envelope_band_high > 0 ? a->envelope_band_high : 3 * fs / 8;
	if (a->envelope != BS_ENVELOPE_HILBERT && !(lo < hi && hi < fs / 2))
		return bs_error_set(err, BS_ERR_INVALID, "analysis.envelope_band_high_hz",
				    "envelope band %s to %s Hz must satisfy low < high < fs/2 = %s Hz",
				    bs_num(lo).s, bs_num(hi).s, bs_num(fs / 2).s);

	const bs_path *pa = &sc->path;
	if (a->output != BS_OUTPUT_SHAFT && !pa->enabled)
		return bs_error_set(err, BS_ERR_INVALID, "analysis.output",
				    "analysis.output = %s needs path.enabled = on",
				    a->output == BS_OUTPUT_HOUSING ? "housing" : "sensor");
	if (pa->enabled && !(pa->resonance < fs / 2))
		return bs_error_set(err, BS_ERR_INVALID, "path.resonance_hz",
				    "path.resonance_hz = %s must be below the trace's Nyquist rate "
				    "fs/2 = %s Hz (raise analysis.sample_rate_hz or lower the "
				    "resonance)", bs_num(pa->resonance).s, bs_num(fs / 2).s);
	/* A fixed step must resolve the resonance: omega_r h <= 1 keeps RK4's
	 * error per period below 1e-3. */
	if (pa->enabled && s->method != BS_METHOD_DP54 && 2 * M_PI * pa->resonance * s->step > 1)
		return bs_error_set(err, BS_ERR_INVALID, "solver.step_s",
				    "solver.step_s = %s is too coarse for path.resonance_hz = %s "
				    "(at most %s with a fixed-step method)", bs_num(s->step).s,
				    bs_num(pa->resonance).s, bs_num(1 / (2 * M_PI * pa->resonance)).s);

	if (sc->plot.waveform_end <= sc->plot.waveform_start)
		return bs_error_set(err, BS_ERR_INVALID, "plot.waveform_end_s",
				    "plot.waveform_end_s = %s must be after plot.waveform_start_s = %s",
				    bs_num(sc->plot.waveform_end).s, bs_num(sc->plot.waveform_start).s);
	return BS_OK;
}
