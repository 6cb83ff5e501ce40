/*
 * params.c - the parameter table (see params.h) and the generic accessors
 * that every front-end uses to read, set and describe parameters.
 */
#include "bearingsim/params.h"

#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bearingsim/number_text.h"
#include "bearingsim/suggest.h"

static const char *const shape_names[] = { "none", "rectangular", "halfsine", NULL };
static const char *const location_names[] = { "outer", "inner", "ball", NULL };
static const char *const onoff_names[] = { "off", "on", NULL };
static const char *const output_names[] = { "shaft", "housing", "sensor", NULL };
static const char *const span_names[] = { "paper", "geometric", NULL };
static const char *const stiffness_names[] = { "hamrock-brewe", "harris", NULL };
static const char *const method_names[] = { "rk4", "rk4-aligned", "dp54", NULL };
static const char *const scaling_names[] = { "single-sided", "paper", NULL };
static const char *const envelope_names[] = { "demod", "hilbert", "hilbert-band", NULL };
static const char *const line_estimator_names[] = { "interpolated", "bin", NULL };
/* Orders of bs_yscale (plot/plotmodel.h) and bs_window (window.h). */
static const char *const y_scale_names[] = { "linear", "log", "db", NULL };
static const char *const window_names[] = { "rect", "hann", "flattop", NULL };
static const char *const accel_names[] = { "m/s2", "g", NULL }; /* bs_accel_unit */

#define OFF(field) offsetof(bs_scenario, field)
#define D(k, u, f, sc, def, lo, hi, st, fl, h) \
	{ k, u, BS_PARAM_DOUBLE, OFF(f), sc, def, lo, hi, st, NULL, fl, h }
#define I(k, f, def, lo, hi, h) \
	{ k, "", BS_PARAM_INT, OFF(f), 1, def, lo, hi, 1, NULL, 0, h }
#define C(k, f, names, def, h) \
	{ k, "", BS_PARAM_CHOICE, OFF(f), 1, def, 0, \
	  (double)(sizeof names / sizeof names[0] - 2), 1, names, 0, h }

/*
 * Defaults are the paper's SKF 6305 case (doc/model.md, "Inputs") with the
 * half-sine 0.5 mm defect, solved by the adaptive dp54 at a tolerance that
 * converges it; the paper's own scheme is `--preset paper` (README,
 * "Which solver, and when to trust a number").
 */
static const bs_param table[] = {
	I("bearing.balls", bearing.balls, 7, 3, BS_MAX_BALLS,
	  "Number of balls Z"),
	D("bearing.ball_diameter_mm", "mm", bearing.ball_diameter, 1e-3,
	  11.5, 0.5, 200, 0.1, 0, "Ball diameter Db"),
	D("bearing.pitch_diameter_mm", "mm", bearing.pitch_diameter, 1e-3,
	  43.5, 2, 2000, 0.5, 0, "Pitch diameter Dc"),
	D("bearing.outer_race_diameter_mm", "mm", bearing.outer_race_diameter, 1e-3,
	  55, 2, 2000, 0.5, 0, "Outer raceway diameter Do at the contact (Dc + Db)"),
	D("bearing.inner_race_diameter_mm", "mm", bearing.inner_race_diameter, 1e-3,
	  32, 1, 2000, 0.5, 0, "Inner raceway diameter Di at the contact (Dc - Db)"),
	D("bearing.groove_curvature", "", bearing.groove_curvature, 1,
	  0.53, 0.501, 0.7, 0.005, 0, "Groove curvature ratio f = groove radius / Db (both races)"),
	D("bearing.youngs_modulus_gpa", "GPa", bearing.youngs_modulus, 1e9,
	  206, 1, 1000, 1, 0, "Young's modulus E of balls and races"),
	D("bearing.poisson_ratio", "", bearing.poisson_ratio, 1,
	  0.3, 0, 0.49, 0.01, 0, "Poisson's ratio of balls and races"),
	D("bearing.clearance_um", "um", bearing.clearance, 1e-6,
	  12.5, -50, 500, 0.5, 0, "Radial clearance gamma (negative: preload)"),
	D("bearing.stiffness", "N/m^1.5", bearing.stiffness, 1,
	  0, 1e6, 1e13, 1.1, BS_PARAM_ZERO_AUTO | BS_PARAM_LOG_STEP,
	  "Load-deflection constant K; 0 = compute from geometry (eq. 9)"),
	C("bearing.stiffness_model", bearing.stiffness_model, stiffness_names, 0,
	  "Hertz solution for K: Hamrock-Brewe curve fits (paper) or Harris's exact elliptic integrals"),
	D("bearing.damping_ns_per_m", "N s/m", bearing.damping, 1,
	  200, 0, 1e6, 10, 0, "Equivalent viscous damping C"),
	D("load.mass_kg", "kg", load.mass, 1,
	  3, 0.01, 1e4, 0.1, 0, "Lumped mass M of inner race and shaft"),
	D("load.radial_n", "N", load.radial, 1,
	  100, 0, 1e6, 10, 0, "Radial load W, acting in -Y"),
	D("speed.shaft_rpm", "r/min", speed.shaft_rpm, 1,
	  2400, 1, 1e5, 100, 0, "Shaft speed Ns"),
	C("defect.shape", defect.shape, shape_names, 2,
	  "Defect function (eq. 4): none, rectangular or half-sine"),
	D("defect.length_mm", "mm", defect.length, 1e-3,
	  0.5, 0.001, 50, 0.05, 0, "Defect length Ld along the race (must be below Db)"),
	D("defect.depth_mm", "mm", defect.depth, 1e-3,
	  0.1, 0.0001, 10, 0.01, 0, "Defect depth Dd (the ball bottoms out when eq. 2 exceeds it)"),
	D("defect.angle_deg", "deg", defect.angle, M_PI / 180,
	  270, 0, 360, 5, 0, "Defect centre angle at t = 0, from +X counter-clockwise (270 = bottom); ball: from outward"),
	C("defect.span", defect.span, span_names, 0,
	  "Angular span rule (eq. 3): paper 2 asin(Ld/Ro) or geometric 2 asin(Ld/2Ro)"),
	C("defect.location", defect.location, location_names, 0,
	  "Where the defect is: outer race (fixed), inner race (turns with the shaft), ball 1 (spins)"),
	/* The path to the sensor: every default is an assumption of a small
	 * test rig (README, "Defects and the path to the sensor"). */
	C("path.enabled", path.enabled, onoff_names, 0,
	  "Path to the sensor (Sawalhi & Randall 2008): housing mass and a sensor resonator"),
	D("path.housing_mass_kg", "kg", path.housing_mass, 1,
	  5, 0.01, 1e4, 0.5, 0, "Housing (pedestal) mass Mp carrying the outer race"),
	D("path.housing_stiffness_n_per_m", "N/m", path.housing_stiffness, 1,
	  5e7, 1e3, 1e12, 2, BS_PARAM_LOG_STEP, "Housing support stiffness kp to ground (x and y)"),
	D("path.housing_damping_ns_per_m", "N s/m", path.housing_damping, 1,
	  1000, 0, 1e7, 100, 0, "Housing support damping cp"),
	D("path.resonator_mass_kg", "kg", path.resonator_mass, 1,
	  0.1, 1e-4, 100, 0.05, 0, "Mass mr of the structure under the sensor (one vertical mode)"),
	D("path.resonance_hz", "Hz", path.resonance, 1,
	  16000, 100, 1e6, 1.1, BS_PARAM_LOG_STEP,
	  "Its resonance fr on the housing (must be below the trace's Nyquist rate)"),
	D("path.resonance_damping_ratio", "", path.resonance_damping, 1,
	  0.02, 0.001, 0.5, 0.005, 0, "Its damping ratio zeta (lightly damped)"),
	D("slip.jitter_pct", "%", slip.jitter, 0.01,
	  0, 0, 10, 0.5, 0, "Random cage-speed jitter per ball pass, standard deviation (1-2 % is typical)"),
	D("slip.mean_pct", "%", slip.mean, 0.01,
	  0, -10, 10, 0.1, 0, "Mean slip: the cage runs this much below its kinematic speed"),
	C("noise.enabled", noise.enabled, onoff_names, 0,
	  "Additive white measurement noise on the output's acceleration"),
	D("noise.snr_db", "dB", noise.snr_db, 1,
	  20, -20, 120, 1, 0, "Signal-to-noise ratio of that noise, RMS over the window"),
	D("noise.resolution_mg", "mg", noise.resolution, 9.80665e-3,
	  0, 0, 1000, 0.1, 0, "Sensor resolution: its own noise floor, RMS in thousandths of g (adds to the SNR's)"),
	I("random.seed", random.seed, 1, 0, 2147483647,
	  "Seed of every random part (slip, noise); ensembles vary it per member"),
	C("solver.method", solver.method, method_names, 2,
	  "Integrator: rk4 (paper, fixed step), rk4-aligned (steps land on defect edges), dp54 (adaptive)"),
	D("solver.step_s", "s", solver.step, 1,
	  1e-5, 1e-8, 1e-3, 2, BS_PARAM_LOG_STEP, "Fixed step (rk4, rk4-aligned); largest step (dp54)"),
	D("solver.duration_s", "s", solver.duration, 1,
	  BS_PARAM_AUTO_VALUE, 0.001, 100, 0.1, BS_PARAM_AUTO_WORD,
	  "Simulated span from t = 0; auto = 0.7 s (the paper's) for outer-race defects, "
	  "the window start + 1.8 s for inner-race and ball defects, whose shaft- and "
	  "cage-modulated lines stand out of their combination lines only in bins under 0.6 Hz"),
	D("solver.rtol", "", solver.rtol, 1,
	  1e-13, 1e-14, 1e-2, 10, BS_PARAM_LOG_STEP,
	  "Relative tolerance (dp54); 1e-13 converges the paper's cases to 0.01 %"),
	D("solver.atol_m", "m", solver.atol, 1,
	  0, 1e-22, 1e-6, 10, BS_PARAM_ZERO_AUTO | BS_PARAM_LOG_STEP,
	  "Absolute tolerance on displacement (dp54); 0 = rtol x 10 um"),
	D("analysis.window_start_s", "s", analysis.window_start, 1,
	  0.35, 0, 100, 0.05, BS_PARAM_AUTO_WORD,
	  "Start of the analysis window, which ends at solver.duration_s; auto = the last "
	  "whole ball passes after the response has settled"),
	D("analysis.sample_rate_hz", "Hz", analysis.sample_rate, 1,
	  0, 100, 1e8, 2, BS_PARAM_ZERO_AUTO | BS_PARAM_LOG_STEP,
	  "Sample rate of the trace; 0 = 1/solver.step_s"),
	C("analysis.envelope", analysis.envelope, envelope_names, 0,
	  "Envelope method: demod (MATLAB envspectrum, paper), hilbert (broadband), hilbert-band"),
	D("analysis.envelope_band_low_hz", "Hz", analysis.envelope_band_low, 1,
	  0, 1, 1e7, 500, BS_PARAM_ZERO_AUTO, "Envelope band lower edge; 0 = fs/4"),
	D("analysis.envelope_band_high_hz", "Hz", analysis.envelope_band_high, 1,
	  0, 1, 1e7, 500, BS_PARAM_ZERO_AUTO, "Envelope band upper edge; 0 = 3 fs/8"),
	C("analysis.spectrum_scaling", analysis.scaling, scaling_names, 0,
	  "Displacement spectrum: single-sided 2|X|/N, or the paper's |X|/N"),
	C("analysis.line_estimator", analysis.line_estimator, line_estimator_names, 0,
	  "Fault lines: interpolated (Hann window, peak near the fault frequency) or bin (paper: nearest bin)"),
	D("analysis.env_peak_max_hz", "Hz", analysis.env_peak_max, 1,
	  1000, 10, 1e7, 100, 0, "Upper end of the search for the largest envelope line (env_peak)"),
	C("analysis.output", analysis.output, output_names, 0,
	  "Signal the metrics and spectra use: shaft, housing or sensor (the last two need the path)"),
	D("initial.x_um", "um", initial.x, 1e-6,
	  1, -1000, 1000, 0.5, 0, "Initial displacement x0"),
	D("initial.y_um", "um", initial.y, 1e-6,
	  1, -1000, 1000, 0.5, 0, "Initial displacement y0"),
	D("initial.vx_mm_per_s", "mm/s", initial.vx, 1e-3,
	  0, -1e4, 1e4, 1, 0, "Initial velocity of x"),
	D("initial.vy_mm_per_s", "mm/s", initial.vy, 1e-3,
	  0, -1e4, 1e4, 1, 0, "Initial velocity of y"),
	D("initial.cage_deg", "deg", initial.cage, M_PI / 180,
	  0, 0, 360, 5, 0, "Cage angle at t = 0: ball 1's angle from +X counter-clockwise; "
	  "with race defects one ball pitch (360/Z) only relabels the balls"),
	D("plot.max_frequency_hz", "Hz", plot.max_frequency, 1,
	  1000, 10, 1e7, 100, 0, "Upper end of spectrum plots"),
	D("plot.waveform_start_s", "s", plot.waveform_start, 1,
	  0.5, 0, 100, 0.05, 0, "Start of the time-waveform plots (clipped to the window)"),
	D("plot.waveform_end_s", "s", plot.waveform_end, 1,
	  0.7, 0, 100, 0.05, 0, "End of the time-waveform plots (clipped to the window)"),
	I("plot.harmonics", plot.harmonics, 5, 1, 20,
	  "Fault-frequency markers drawn: the fundamental and its harmonics"),
	C("plot.y_scale", plot.y_scale, y_scale_names, 0,
	  "Amplitude axis of the spectra drawn: linear, log (decades) or db (20 log10, re 1 unit)"),
	C("plot.spectrum_window", plot.spectrum_window, window_names, 1,
	  "Window of the spectra drawn (the readouts keep analysis.line_estimator's): rect, hann, flattop"),
	I("plot.welch_segments", plot.welch_segments, 1, 1, 64,
	  "Spectra drawn as Welch averages of this many half-overlapping segments; 1 = one FFT"),
	C("display.acceleration", display.acceleration, accel_names, 0,
	  "Unit of accelerations in tables: m/s2 or g (9.80665 m/s^2); JSON and CSV stay SI"),
};

#undef D
#undef I
#undef C
#undef OFF

const bs_param *bs_params(size_t *count)
{
	if (count)
		*count = sizeof table / sizeof table[0];
	return table;
}

size_t bs_param_group_length(const bs_param *p)
{
	const char *dot = strchr(p->key, '.');
	return dot ? (size_t)(dot - p->key) : strlen(p->key);
}

int bs_param_starts_group(const bs_param *t, size_t i)
{
	size_t len = bs_param_group_length(&t[i]);
	return i == 0 || bs_param_group_length(&t[i - 1]) != len ||
	       strncmp(t[i - 1].key, t[i].key, len) != 0;
}

const bs_param *bs_param_find(const char *key)
{
	if (!key)
		return NULL;
	for (size_t i = 0; i < sizeof table / sizeof table[0]; i++)
		if (strcmp(table[i].key, key) == 0)
			return &table[i];
	return NULL;
}

static double *dfield(bs_scenario *sc, const bs_param *p)
{
	return (double *)((char *)sc + p->offset);
}

static int *ifield(bs_scenario *sc, const bs_param *p)
{
	return (int *)((char *)sc + p->offset);
}

double bs_param_get(const bs_scenario *sc, const bs_param *p)
{
	bs_scenario *s = (bs_scenario *)sc; /* read only */
	if (p->type != BS_PARAM_DOUBLE)
		return (double)*ifield(s, p);
	/*
	 * The decimal that bs_param_set turns into this SI value, not si / scale:
	 * 500 um is stored as 500 * 1e-6, and 500e-6 / 1e-6 is 500.00000000000006,
	 * which setting again would refuse.
	 */
	char text[BS_NUMBER_TEXT_MAX];
	bs_number_text_scaled(*dfield(s, p), p->scale, text, sizeof text);
	return strtod(text, NULL);
}

int bs_param_is_auto(const bs_scenario *sc, const bs_param *p)
{
	return (p->flags & BS_PARAM_AUTO_WORD) && bs_param_get(sc, p) == BS_PARAM_AUTO_VALUE;
}

double bs_param_auto_value(const bs_scenario *sc, const bs_param *p)
{
	if (p->offset == offsetof(bs_scenario, solver.duration))
		return bs_scenario_duration(sc) / p->scale;
	return NAN;
}

int bs_param_choice_index(const bs_param *p, const char *name)
{
	if (p->type != BS_PARAM_CHOICE || !name)
		return -1;
	for (int i = 0; p->choices[i]; i++)
		if (strcmp(p->choices[i], name) == 0)
			return i;
	return -1;
}

int bs_param_format_range(const bs_param *p, char *buf, size_t size)
{
	if (p->type == BS_PARAM_CHOICE) {
		size_t used = 0;
		int total = 0;
		for (int i = 0; p->choices[i]; i++) {
			int k = snprintf(buf + used, size > used ? size - used : 0, "%s%s",
					 i ? "|" : "", p->choices[i]);
			total += k;
			used = (size_t)total < size ? (size_t)total : size;
		}
		return total;
	}
	char lo[BS_NUMBER_TEXT_MAX], hi[BS_NUMBER_TEXT_MAX];
	bs_number_text(p->min, lo, sizeof lo);
	bs_number_text(p->max, hi, sizeof hi);
	const char *unit = p->unit[0] ? " " : "";
	if (p->flags & BS_PARAM_ZERO_AUTO)
		return snprintf(buf, size, "0 (auto) or %s to %s%s%s", lo, hi, unit, p->unit);
	if (p->flags & BS_PARAM_AUTO_WORD)
		return snprintf(buf, size, "auto or %s to %s%s%s", lo, hi, unit, p->unit);
	return snprintf(buf, size, "%s to %s%s%s", lo, hi, unit, p->unit);
}

int bs_param_format(const bs_scenario *sc, const bs_param *p, char *buf, size_t size)
{
	double v = bs_param_get(sc, p);
	if (p->type == BS_PARAM_CHOICE) {
		int i = (int)v;
		return snprintf(buf, size, "%s", i >= 0 && i <= (int)p->max ? p->choices[i] : "?");
	}
	if (p->type == BS_PARAM_INT)
		return snprintf(buf, size, "%d", (int)v);
	if (bs_param_is_auto(sc, p))
		return snprintf(buf, size, "auto");
	/* %.10g keeps user-typed values exact (1e-5, 0.53) but hides scale round-off. */
	return snprintf(buf, size, "%.10g", v);
}

/* "key = value is out of range (allowed: ...)", value already as text. */
static int range_error(const bs_param *p, const char *value, bs_error *err)
{
	char range[128];
	bs_param_format_range(p, range, sizeof range);
	return bs_error_set(err, BS_ERR_RANGE, p->key, "%s = %s is out of range (allowed: %s)",
			    p->key, value, range);
}

/* The checks of bs_param_set on a value in display units. */
static int check_display(const bs_param *p, double value, bs_error *err)
{
	char text[BS_NUMBER_TEXT_MAX];
	bs_number_text(value, text, sizeof text);
	if (!isfinite(value))
		return bs_error_set(err, BS_ERR_RANGE, p->key, "%s must be a finite number", p->key);
	if (p->type != BS_PARAM_DOUBLE && value != floor(value))
		return bs_error_set(err, BS_ERR_TYPE, p->key, "%s takes a whole number, not %s",
				    p->key, text);
	/* In the display unit, as documented: every bound is exact as written. */
	int auto_zero = (p->flags & BS_PARAM_ZERO_AUTO) && value == 0;
	int auto_word = (p->flags & BS_PARAM_AUTO_WORD) && value == BS_PARAM_AUTO_VALUE;
	if (!auto_zero && !auto_word && (value < p->min || value > p->max))
		return range_error(p, text, err);
	return BS_OK;
}

int bs_param_set(bs_scenario *sc, const bs_param *p, double value, bs_error *err)
{
	int rc = check_display(p, value, err);
	if (rc)
		return rc;
	if (p->type == BS_PARAM_DOUBLE)
		*dfield(sc, p) = value * p->scale;
	else
		*ifield(sc, p) = (int)value;
	return BS_OK;
}

int bs_param_check(const bs_scenario *sc, const bs_param *p, bs_error *err)
{
	if (p->type != BS_PARAM_DOUBLE)
		return check_display(p, bs_param_get(sc, p), err);
	/*
	 * The stored SI value against the bounds converted exactly as
	 * bs_param_set converts values: rounding is monotonic, so whatever
	 * bs_param_set accepted passes, bounds included (500 um is stored as
	 * 500 * 1e-6, and 500e-6 / 1e-6 would be 500.00000000000006).
	 */
	double si = *dfield((bs_scenario *)sc, p); /* read only */
	if (!isfinite(si))
		return bs_error_set(err, BS_ERR_RANGE, p->key, "%s must be a finite number", p->key);
	if ((p->flags & BS_PARAM_ZERO_AUTO) && si == 0)
		return BS_OK;
	if ((p->flags & BS_PARAM_AUTO_WORD) && si == BS_PARAM_AUTO_VALUE * p->scale)
		return BS_OK;
	if (si < p->min * p->scale || si > p->max * p->scale) {
		char text[BS_NUMBER_TEXT_MAX];
		bs_number_text_scaled(si, p->scale, text, sizeof text);
		return range_error(p, text, err);
	}
	return BS_OK;
}

int bs_param_unknown(const char *key, bs_error *err)
{
	bs_suggest s;
	bs_suggest_init(&s, key);
	for (size_t i = 0; i < sizeof table / sizeof table[0]; i++)
		bs_suggest_offer(&s, table[i].key);
	const char *best = bs_suggest_best(&s);
	if (best)
		return bs_error_set(err, BS_ERR_UNKNOWN_KEY, key,
				    "unknown parameter \"%s\" (did you mean \"%s\"?)", key, best);
	return bs_error_set(err, BS_ERR_UNKNOWN_KEY, key,
			    "unknown parameter \"%s\" (bearingsim params lists them)", key);
}

int bs_param_set_text(bs_scenario *sc, const bs_param *p, const char *text, bs_error *err)
{
	if (p->type == BS_PARAM_CHOICE) {
		int i = bs_param_choice_index(p, text);
		if (i < 0) {
			char range[128];
			bs_param_format_range(p, range, sizeof range);
			return bs_error_set(err, BS_ERR_RANGE, p->key,
					    "%s = \"%s\" is not one of %s", p->key, text, range);
		}
		return bs_param_set(sc, p, i, err);
	}
	if ((p->flags & BS_PARAM_AUTO_WORD) && strcmp(text, "auto") == 0)
		return bs_param_set(sc, p, BS_PARAM_AUTO_VALUE, err);
	char *end;
	errno = 0;
	double v = strtod(text, &end);
	while (end != text && (*end == ' ' || *end == '\t'))
		end++;
	if (end == text || *end != '\0')
		return bs_error_set(err, BS_ERR_PARSE, p->key, "%s = \"%s\" is not a number%s%s%s",
				    p->key, text, p->unit[0] ? " in " : "", p->unit,
				    p->flags & BS_PARAM_AUTO_WORD ? " or auto" : "");
	/* ERANGE on a subnormal (1e-310) still gives the number: the range decides. */
	if (errno == ERANGE && isinf(v))
		return bs_error_set(err, BS_ERR_RANGE, p->key,
				    "%s = %s is beyond the largest double (about 1.8e308)", p->key, text);
	if (errno == ERANGE && v == 0)
		return bs_error_set(err, BS_ERR_RANGE, p->key,
				    "%s = %s is below the smallest double (about 4.9e-324)", p->key, text);
	return bs_param_set(sc, p, v, err);
}

int bs_param_assign(bs_scenario *sc, const char *assignment, bs_error *err)
{
	const char *eq = strchr(assignment, '=');
	if (!eq || eq == assignment)
		return bs_error_set(err, BS_ERR_PARSE, "",
				    "\"%s\" is not of the form key=value", assignment);
	char key[96];
	size_t len = (size_t)(eq - assignment);
	if (len >= sizeof key)
		len = sizeof key - 1;
	memcpy(key, assignment, len);
	key[len] = '\0';
	const bs_param *p = bs_param_find(key);
	if (!p)
		return bs_param_unknown(key, err);
	return bs_param_set_text(sc, p, eq + 1, err);
}
