/*
 * scenario.h - everything that defines one simulation, as plain SI values.
 *
 * A scenario is filled from the parameter table's defaults (params.h), then
 * from preset and scenario files, TUI edits and --set overrides, and is
 * validated once (bs_scenario_validate) before anything is computed from it.
 * The struct is a value: copy it freely, it owns no memory.
 */
#ifndef BS_SCENARIO_H
#define BS_SCENARIO_H

#include "bearingsim/status.h"

/* Upper bound on the number of balls (the per-step ball tables are fixed-size). */
#define BS_MAX_BALLS 64

/* Upper bound on the defects of one scenario (the first plus a file's list);
 * together they also need defects x balls <= 63 (one bit per ball and defect). */
#define BS_MAX_DEFECTS 4

typedef enum bs_defect_shape {
	BS_DEFECT_NONE = 0,     /* normal bearing */
	BS_DEFECT_RECTANGULAR,  /* eq. (4): constant drop Dmax over the span */
	BS_DEFECT_HALFSINE      /* eq. (4): drop Dmax * sin over the span */
} bs_defect_shape;

typedef enum bs_defect_location {
	BS_LOCATION_OUTER = 0,  /* on the stationary outer race (the paper's case) */
	BS_LOCATION_INNER,      /* on the inner race, turning with the shaft */
	BS_LOCATION_BALL        /* on ball 1, turning with its spin */
} bs_defect_location;

typedef enum bs_span_rule {
	BS_SPAN_PAPER = 0,      /* eq. (3): 2 asin(Ld / Ro), reproduces the paper */
	BS_SPAN_GEOMETRIC       /* eq. (3): 2 asin(Ld / (2 Ro)), the chord's angle */
} bs_span_rule;

typedef enum bs_stiffness_model {
	BS_STIFFNESS_HAMROCK_BREWE = 0, /* eq. (9) curve fits (paper's K) */
	BS_STIFFNESS_HARRIS             /* exact elliptic-integral Hertz solution */
} bs_stiffness_model;

typedef enum bs_method {
	BS_METHOD_RK4 = 0,      /* paper: classic RK4, fixed step, samples = steps */
	BS_METHOD_RK4_ALIGNED,  /* classic RK4 whose steps land on defect edges */
	BS_METHOD_DP54          /* Dormand-Prince 5(4), adaptive, edge-aligned */
} bs_method;

typedef enum bs_spectrum_scaling {
	BS_SCALING_SINGLE_SIDED = 0, /* 2|X|/N: a sine of amplitude A reads A */
	BS_SCALING_PAPER             /* |X|/N: the paper's two-sided magnitude */
} bs_spectrum_scaling;

typedef enum bs_envelope_method {
	BS_ENVELOPE_DEMOD = 0,  /* MATLAB envspectrum 'demod' on the band (paper) */
	BS_ENVELOPE_HILBERT,    /* |analytic signal| of the broadband signal */
	BS_ENVELOPE_HILBERT_BAND /* ideal band-pass on the band, then Hilbert */
} bs_envelope_method;

/* Unit accelerations are shown in (tables, workbench); values stay SI. */
typedef enum bs_accel_unit {
	BS_ACCEL_MS2 = 0, /* m/s^2 */
	BS_ACCEL_G        /* standard gravity, 9.80665 m/s^2 */
} bs_accel_unit;

#define BS_STANDARD_GRAVITY 9.80665 /* m/s^2, exact (CGPM 1901) */

typedef enum bs_line_estimator {
	BS_LINE_INTERPOLATED = 0, /* Hann window, peak near the fault frequency, interpolated */
	BS_LINE_BIN               /* paper: rectangular window, bin nearest the fault frequency */
} bs_line_estimator;

typedef struct bs_bearing {
	int balls;                 /* Z, number of balls */
	double ball_diameter;      /* Db, m */
	double pitch_diameter;     /* Dc, m */
	double outer_race_diameter;/* Do, m, at the contact */
	double inner_race_diameter;/* Di, m, at the contact */
	double groove_curvature;   /* f = groove radius / Db, both races, - */
	double youngs_modulus;     /* E, Pa */
	double poisson_ratio;      /* nu, - */
	double clearance;          /* gamma, radial clearance, m */
	double stiffness;          /* K override, N/m^1.5; 0 = compute by eq. (9) */
	int stiffness_model;       /* bs_stiffness_model, used when stiffness == 0 */
	double damping;            /* C, N s/m */
} bs_bearing;

typedef struct bs_load {
	double mass;               /* M, kg, inner race + shaft */
	double radial;             /* W, N, acting in -Y */
} bs_load;

typedef struct bs_speed {
	double shaft_rpm;          /* Ns, r/min */
} bs_speed;

typedef struct bs_defect {
	int shape;                 /* bs_defect_shape */
	double length;             /* Ld, m, along the race */
	double depth;              /* Dd, m */
	double angle;              /* alpha, rad: outer race, from +X counter-clockwise;
				    * inner race, the same at t = 0 (it turns with the
				    * shaft); ball, the defect's spin angle from the
				    * outward radial at t = 0 */
	int location;              /* bs_defect_location */
	int span;                  /* bs_span_rule */
} bs_defect;

typedef struct bs_solver {
	int method;                /* bs_method */
	double step;               /* s: fixed step (rk4*), initial step bound (dp54) */
	double duration;           /* s, simulated span from t = 0 */
	double rtol;               /* -, dp54 relative tolerance */
	double atol;               /* m, dp54 absolute tolerance on displacement */
} bs_solver;

typedef enum bs_output {
	BS_OUTPUT_SHAFT = 0,    /* the inner race and shaft (the paper's y, y'') */
	BS_OUTPUT_HOUSING,      /* the housing / pedestal mass (path on) */
	BS_OUTPUT_SENSOR        /* the resonator under the accelerometer (path on) */
} bs_output;

/*
 * The path to the sensor, after Sawalhi & Randall (MSSP 22, 2008): the
 * bearing's outer race sits in a housing (pedestal) mass on a spring and
 * damper to ground, and a lightly damped single-degree-of-freedom resonator
 * on the housing stands for the structure under the accelerometer (its
 * vertical motion is what the sensor reads).  Off: the housing is rigid
 * and fixed, the paper's 2-DOF model.
 */
typedef struct bs_path {
	int enabled;               /* 0 off, 1 on */
	double housing_mass;       /* Mp, kg */
	double housing_stiffness;  /* kp, N/m, housing to ground, both directions */
	double housing_damping;    /* cp, N s/m */
	double resonator_mass;     /* mr, kg */
	double resonance;          /* fr, Hz: sqrt(kr / mr) / 2 pi */
	double resonance_damping;  /* zeta_r, - */
} bs_path;

/*
 * Slip (Randall & Antoni, MSSP 25, 2011): real bearings do not roll at
 * their kinematic speed.  The cage turns at omega_c (1 - mean + jitter xi_k)
 * in ball-pass-long segments k, xi_k independent standard normal draws from
 * random.seed, so impact intervals wander by about jitter.
 */
typedef struct bs_slip {
	double jitter;             /* -, standard deviation of the cage speed per ball pass */
	double mean;               /* -, mean slip: cage this fraction below kinematic */
} bs_slip;

/* Additive white Gaussian measurement noise on the output's acceleration. */
typedef struct bs_noise {
	int enabled;               /* 0 off, 1 on */
	double snr_db;             /* dB: 20 log10(RMS signal / RMS noise) over the window */
	double resolution;         /* m/s^2: the sensor's own noise floor, RMS (datasheets
				    * give it in g); adds to the SNR's */
} bs_noise;

/* Every random part of a run (slip, noise) draws from this seed. */
typedef struct bs_random {
	int seed;                  /* ensembles give each member its own */
} bs_random;

typedef struct bs_analysis {
	double window_start;       /* s, analysis window is [window_start, duration);
				    * BS_ANALYSIS_WINDOW_AUTO: chosen by the run (run.h) */
	double sample_rate;        /* Hz; 0 = 1/step */
	double envelope_band_low;  /* Hz; 0 = fs/4 (MATLAB envspectrum default) */
	double envelope_band_high; /* Hz; 0 = 3 fs/8 */
	int envelope;              /* bs_envelope_method */
	int scaling;               /* bs_spectrum_scaling of the displacement spectrum */
	int line_estimator;        /* bs_line_estimator: how disp_line and env_line are read */
	double env_peak_max;       /* Hz, upper end of the search for the largest envelope line */
	int output;                /* bs_output the metrics and spectra use */
} bs_analysis;

typedef struct bs_initial {
	double x, y;               /* m */
	double vx, vy;             /* m/s */
	double cage;               /* rad: cage angle theta0 at t = 0, ball 1's angle
				    * (eq. 1: theta_i = theta0 + omega_c t + 2 pi (i-1)/Z) */
} bs_initial;

/*
 * Display preferences that travel with a scenario (figures, TUI plots).
 * The core never reads them; they live here so that one parameter table
 * and one file format cover everything a user sets.
 */
typedef struct bs_plot_prefs {
	double max_frequency;      /* Hz, upper end of spectrum plots */
	double waveform_start;     /* s, start of the time-waveform span shown */
	double waveform_end;       /* s, end of it (clipped to the window) */
	int harmonics;             /* fault-frequency markers: fundamental + harmonics */
	int y_scale;               /* amplitude axis of spectra: bs_yscale (plot/plotmodel.h) */
	int spectrum_window;       /* bs_window of the spectra drawn (not of the readouts) */
	int welch_segments;        /* 1: one FFT of the window; k > 1: Welch, k half-overlapping segments */
} bs_plot_prefs;

/* How numbers are shown; never changes a computed value, JSON or CSV. */
typedef struct bs_display_prefs {
	int acceleration;          /* bs_accel_unit */
} bs_display_prefs;

typedef struct bs_scenario {
	bs_bearing bearing;
	bs_load load;
	bs_speed speed;
	bs_defect defect;          /* the first defect: the table's defect.* rows, --set */
	bs_defect more_defects[BS_MAX_DEFECTS - 1]; /* further ones, from a file's defect list */
	int n_more_defects;
	bs_path path;
	bs_slip slip;
	bs_noise noise;
	bs_random random;
	bs_solver solver;
	bs_analysis analysis;
	bs_initial initial;
	bs_plot_prefs plot;
	bs_display_prefs display;
} bs_scenario;

/* Fill sc with the built-in default: the paper's SKF 6305 case (doc/model.md). */
void bs_scenario_default(bs_scenario *sc);

/*
 * Check every parameter against its range and the parameters against each
 * other (Do > Db, Ld < Db, window inside the span, ...).
 * Returns BS_OK, or BS_ERR_RANGE / BS_ERR_INVALID with err naming the key
 * and the allowed range in the parameter's display unit.
 */
int bs_scenario_validate(const bs_scenario *sc, bs_error *err);

/* analysis.window_start_s = auto: the last whole ball passes after the
 * response has settled (stored as params.h's BS_PARAM_AUTO_VALUE). */
#define BS_ANALYSIS_WINDOW_AUTO (-1.0)

/* 1 when the analysis window is chosen by the run. */
int bs_scenario_window_auto(const bs_scenario *sc);

/* Where the trace starts, s: window_start, or 0 when the window is auto
 * (the whole span is recorded and the window chosen from it). */
double bs_scenario_record_start(const bs_scenario *sc);

/*
 * solver.duration_s = auto (stored as BS_PARAM_AUTO_VALUE) resolves to the
 * paper's 0.7 s when every defect is on the outer race (or there is none).
 * An inner-race defect is modulated by the shaft and a ball defect by the
 * cage: their lines stand among many combination lines (m BPFI + k 1x,
 * m 2xBSF + k FTF) that a 0.35 s window (2.9 Hz bins) cannot resolve, so
 * auto then keeps a window of BS_MODULATED_WINDOW_S after the window start.
 */
#define BS_PAPER_SPAN_S 0.7
#define BS_MODULATED_WINDOW_S 1.8

/* 1 when a defect of sc (the first or one of the list), of a shape other
 * than none, sits at location (bs_defect_location). */
int bs_scenario_has_defect_at(const bs_scenario *sc, int location);

/* The simulated span, s, with auto resolved as above. */
double bs_scenario_duration(const bs_scenario *sc);

/* 1 when solver.duration_s is auto. */
int bs_scenario_duration_auto(const bs_scenario *sc);

/* Effective sample rate of the analysis trace, Hz (resolves the 0 = auto). */
double bs_scenario_sample_rate(const bs_scenario *sc);

/* Number of samples recorded: round((T - record start) * fs). */
size_t bs_scenario_window_samples(const bs_scenario *sc);

/* Names of enum values, as used in files and on the command line. */
const char *bs_defect_shape_name(int shape);
const char *bs_method_name(int method);

#endif /* BS_SCENARIO_H */
