/*
 * caveats.c - the verdict on a result, as a list of caveats (caveats.h).
 *
 * Everything here is computed from what the run measured (the trace, the
 * Poincare sections, the contact, the derived geometry) and from the
 * ensemble and convergence checks when they ran; nothing is a rule of thumb
 * on the scenario's parameters.
 */
#include "bearingsim/caveats.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "bearingsim/convergence.h"
#include "bearingsim/ensemble.h"
#include "bearingsim/metric_table.h"
#include "bearingsim/model.h"
#include "bearingsim/run.h"

/* Relative difference of a window metric from the settled one that makes
 * the window "mixed": the ensemble's threshold for quoted amplitudes. */
#define MIXED_THRESHOLD 0.01
/* A window must hold this many ball passes to resolve the ball-pass
 * frequency to 10 % (resolution 1 / window). */
#define MIN_PASSES_RESOLVED 10
/* Tolerance above which dp54 leaves defect cases unconverged (doc/model.md). */
#define LOOSE_RTOL 1e-12

static const struct {
	const char *name;
	int severity;
} code_info[BS_CAVEAT_CODE_COUNT] = {
	[BS_CAVEAT_NO_CONTACT] = { "no_contact", BS_SEVERITY_WARNING },
	[BS_CAVEAT_NOT_CONVERGED] = { "not_converged", BS_SEVERITY_WARNING },
	[BS_CAVEAT_SENSITIVE] = { "sensitive", BS_SEVERITY_WARNING },
	[BS_CAVEAT_BIMODAL] = { "bimodal", BS_SEVERITY_WARNING },
	[BS_CAVEAT_MULTIPLE_RESPONSES] = { "multiple_responses", BS_SEVERITY_WARNING },
	[BS_CAVEAT_IRREGULAR] = { "irregular", BS_SEVERITY_WARNING },
	[BS_CAVEAT_SETTLING] = { "settling", BS_SEVERITY_WARNING },
	[BS_CAVEAT_TRANSIENT_IN_WINDOW] = { "transient_in_window", BS_SEVERITY_WARNING },
	[BS_CAVEAT_LOOSE_TOLERANCE] = { "loose_tolerance", BS_SEVERITY_CAUTION },
	[BS_CAVEAT_NOT_CLASSIFIED] = { "not_classified", BS_SEVERITY_CAUTION },
	[BS_CAVEAT_APERIODIC_FORCING] = { "aperiodic_forcing", BS_SEVERITY_CAUTION },
	[BS_CAVEAT_WINDOW_TOO_SHORT] = { "window_too_short", BS_SEVERITY_CAUTION },
	[BS_CAVEAT_BOTTOMED_OUT] = { "bottomed_out", BS_SEVERITY_INFO },
	[BS_CAVEAT_PERIODIC] = { "periodic", BS_SEVERITY_INFO },
};

const char *bs_caveat_code_name(int code)
{
	return code >= 0 && code < BS_CAVEAT_CODE_COUNT ? code_info[code].name : "unknown";
}

int bs_caveat_code_parse(const char *name, size_t len)
{
	for (int c = 0; name && c < BS_CAVEAT_CODE_COUNT; c++)
		if (strlen(code_info[c].name) == len && strncmp(code_info[c].name, name, len) == 0)
			return c;
	return -1;
}

int bs_caveat_code_severity(int code)
{
	return code >= 0 && code < BS_CAVEAT_CODE_COUNT ? code_info[code].severity
							: BS_SEVERITY_INFO;
}

const char *bs_caveat_severity_name(int severity)
{
	switch (severity) {
	case BS_SEVERITY_WARNING: return "warning";
	case BS_SEVERITY_CAUTION: return "caution";
	default: return "info";
	}
}

const bs_caveat *bs_caveats_find(const bs_caveats *c, int code)
{
	for (int i = 0; i < c->n; i++)
		if (c->item[i].code == code)
			return &c->item[i];
	return NULL;
}

int bs_caveats_serious(const bs_caveats *c)
{
	int n = 0;
	for (int i = 0; i < c->n; i++)
		n += c->item[i].severity > BS_SEVERITY_INFO;
	return n;
}

int bs_caveats_codes(const bs_caveats *c, const char *sep, char *buf, size_t size)
{
	int total = 0;
	if (size)
		buf[0] = '\0';
	for (int i = 0; i < c->n; i++) {
		size_t used = (size_t)total < size ? (size_t)total : size;
		total += snprintf(buf + used, size - used, "%s%s", i ? sep : "",
				  bs_caveat_code_name(c->item[i].code));
	}
	return total;
}

void bs_caveats_flags(const bs_caveats *c, int *flags)
{
	memset(flags, 0, BS_CAVEAT_CODE_COUNT * sizeof *flags);
	for (int i = 0; i < c->n; i++)
		flags[c->item[i].code] = 1;
}

/* Append a caveat with a printf message (NULL if the list were full). */
static bs_caveat *add(bs_caveats *c, int code, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));

static bs_caveat *add(bs_caveats *c, int code, const char *fmt, ...)
{
	if (c->n >= BS_CAVEATS_MAX)  /* cannot happen: there is room for every code */
		return NULL;
	bs_caveat *v = &c->item[c->n++];
	memset(v, 0, sizeof *v);
	v->code = code;
	v->severity = code_info[code].severity;
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(v->message, sizeof v->message, fmt, ap);
	va_end(ap);
	return v;
}

static void number(bs_caveat *v, const char *name, double value)
{
	if (v && v->n_numbers < BS_CAVEAT_NUMBERS)
		v->number[v->n_numbers++] = (bs_caveat_number){ name, value };
}

static double ptp(const double *v, size_t n)
{
	double lo = INFINITY, hi = -INFINITY;
	for (size_t i = 0; i < n; i++) {
		lo = fmin(lo, v[i]);
		hi = fmax(hi, v[i]);
	}
	return n ? hi - lo : NAN;
}

/* A metric value with its display unit, "2.686 um". */
static void show(const char *key, double si, char *buf, size_t size)
{
	const bs_metric_def *d = bs_metric_find(key);
	if (!d) {
		snprintf(buf, size, "%.4g", si);
		return;
	}
	snprintf(buf, size, "%.4g%s%s", si * d->display_scale, d->display_unit[0] ? " " : "",
		 d->display_unit);
}

static const char *label(const char *key)
{
	const bs_metric_def *d = bs_metric_find(key);
	return d ? d->label : key;
}

static void response_caveat(bs_caveats *c, const bs_result *r, const bs_ensemble_verdict *ens)
{
	const bs_response *resp = &r->metrics.response;
	const bs_trace *tr = &r->trace;
	double t_end = tr->t0 + (double)tr->n / tr->fs;
	bs_caveat *v;
	switch (resp->cls) {
	case BS_RESPONSE_PERIODIC:
		v = add(c, BS_CAVEAT_PERIODIC, "period-%d from %.3g s: Poincare sections "
			"%d ball pass%s apart repeat to %.1e of the range", resp->period,
			resp->settled_from, resp->period, resp->period > 1 ? "es" : "",
			resp->mismatch);
		number(v, "period", resp->period);
		number(v, "settled_from_s", resp->settled_from);
		number(v, "mismatch", resp->mismatch);
		break;
	case BS_RESPONSE_SETTLING: {
		/* Enough span to settle and then fill a window as long as this one. */
		double want = ceil(10 * (resp->settle_estimate + (t_end - tr->t0))) / 10;
		v = add(c, BS_CAVEAT_SETTLING, "still settling towards period-%d: the window holds "
			"a transient (sections %d pass%s apart differ by %.2g %% of the range, "
			"%.2g %% at its start); at that rate it settles at about %.2g s: simulate "
			"about %.2g s longer (solver.duration_s = %g, analysis.window_start_s = auto)",
			resp->period, resp->period, resp->period > 1 ? "es" : "",
			100 * resp->mismatch, 100 * resp->initial_mismatch, resp->settle_estimate,
			want - r->scenario.solver.duration, want);
		number(v, "mismatch", resp->mismatch);
		number(v, "initial_mismatch", resp->initial_mismatch);
		number(v, "settle_estimate_s", resp->settle_estimate);
		number(v, "suggested_duration_s", want);
		break;
	}
	case BS_RESPONSE_IRREGULAR: {
		char what[200];
		if (!ens)
			snprintf(what, sizeof what, "no ensemble ran: --ensemble %d tells whether it "
				 "is chaotic, --ensemble %d --ensemble-kind starts which responses "
				 "exist", BS_ENSEMBLE_RECOMMENDED_MEMBERS,
				 BS_ENSEMBLE_RECOMMENDED_MEMBERS);
		else if (ens->kind == BS_ENSEMBLE_CHAOS)
			snprintf(what, sizeof what, "%s", ens->sensitive
				 ? "the chaos ensemble finds it sensitive: chaotic"
				 : "the chaos ensemble finds it not sensitive: quasi-periodic, or "
				   "a transient slower than the window");
		else
			snprintf(what, sizeof what, "a chaos ensemble (--ensemble %d) tells whether "
				 "it is sensitive", BS_ENSEMBLE_RECOMMENDED_MEMBERS);
		v = add(c, BS_CAVEAT_IRREGULAR, "sections 1 to %d ball passes apart "
			"neither repeat nor converge (closest: %d apart, %.2g %% of the range); %s",
			BS_POINCARE_MAX_PERIOD, resp->period, 100 * resp->mismatch, what);
		number(v, "closest_period", resp->period);
		number(v, "mismatch", resp->mismatch);
		break;
	}
	case BS_RESPONSE_TOO_SHORT:
		v = add(c, BS_CAVEAT_NOT_CLASSIFIED, "the window holds %d ball "
			"passes, %d are needed (lengthen solver.duration_s or start the window "
			"earlier)", resp->sections, BS_POINCARE_MIN_SECTIONS);
		number(v, "sections", resp->sections);
		number(v, "sections_needed", BS_POINCARE_MIN_SECTIONS);
		break;
	default:
		break;
	}
}

/* Do the window's time metrics mix the transient with the settled response? */
static void transient_caveat(bs_caveats *c, const bs_result *r)
{
	const bs_response *resp = &r->metrics.response;
	const bs_trace *tr = &r->trace;
	double f = bs_response_forcing_hz(&r->scenario, &r->derived);
	double from;
	const char *part;
	if (resp->cls == BS_RESPONSE_PERIODIC && resp->settled_from > tr->t0 + 1.5 / f) {
		from = resp->settled_from;
		part = "settled";
	} else if (resp->cls == BS_RESPONSE_SETTLING) {
		/* The last passes the verdict judged: the nearest to the steady state. */
		from = bs_trace_time(tr, tr->n - 1) - 6.0 * resp->period / f;
		part = "latest";
	} else {
		return;
	}
	size_t k = (size_t)fmax(0, (from - tr->t0) * tr->fs);
	if (k + 2 >= tr->n)
		return;
	/* The metrics' own channels: the shaft's, or the housing's or sensor's. */
	const double *y, *a;
	bs_trace_output(tr, r->scenario.analysis.output, &y, &a);
	double y_win = r->metrics.y.ptp, a_win = r->metrics.ay.ptp;
	double y_end = ptp(y + k, tr->n - k), a_end = ptp(a + k, tr->n - k);
	double dy = fabs(y_win - y_end) / fmax(fabs(y_end), 1e-300);
	double da = fabs(a_win - a_end) / fmax(fabs(a_end), 1e-300);
	if (!(dy > MIXED_THRESHOLD || da > MIXED_THRESHOLD))
		return;
	bs_caveat *v = add(c, BS_CAVEAT_TRANSIENT_IN_WINDOW, "the window mixes a transient with "
			   "the %s response: PTP of y %.4g um over the window, %.4g um from %.3g s "
			   "on (PTP of y'' %.4g vs %.4g m/s^2); analysis.window_start_s = auto "
			   "analyses only the settled part", part, y_win * 1e6, y_end * 1e6, from,
			   a_win, a_end);
	number(v, "from_s", from);
	number(v, "ptp_y_window_m", y_win);
	number(v, "ptp_y_from_m", y_end);
	number(v, "ptp_acc_from_m_per_s2", a_end);
}

static void solver_caveats(bs_caveats *c, const bs_result *r, const bs_convergence *conv)
{
	const bs_scenario *sc = &r->scenario;
	int defect = sc->defect.shape != BS_DEFECT_NONE;
	if (conv) {
		if (conv->converged)
			return;
		size_t worst = 0;
		for (size_t k = 0; k < conv->n_metrics; k++)
			if (conv->metric[k].verdict && !conv->metric[k].converged &&
			    !(conv->metric[k].relative_change <= conv->metric[worst].relative_change))
				worst = k;
		bs_caveat *v = add(c, BS_CAVEAT_NOT_CONVERGED, "not converged (measured): refining "
				   "the solver changes %s by %.3g %% (threshold %.3g %%); tighten "
				   "solver.rtol (dp54) or shorten solver.step_s and check again",
				   conv->defs[worst].label, 100 * conv->metric[worst].relative_change,
				   100 * conv->threshold);
		number(v, "measured", 1);
		number(v, "relative_change", conv->metric[worst].relative_change);
		number(v, "threshold", conv->threshold);
		return;
	}
	if (sc->solver.method == BS_METHOD_RK4 && defect) {
		bs_caveat *v = add(c, BS_CAVEAT_NOT_CONVERGED, "not converged (stated, not measured): "
				   "rk4 with a fixed step lets steps straddle the defect edges, so "
				   "these numbers reproduce the paper but not the model; "
				   "solver.method = dp54 converges them, --check-convergence measures "
				   "by how much they move");
		number(v, "measured", 0);
		number(v, "step_s", sc->solver.step);
	} else if (sc->solver.method == BS_METHOD_DP54 && defect && sc->solver.rtol > LOOSE_RTOL) {
		bs_caveat *v = add(c, BS_CAVEAT_LOOSE_TOLERANCE, "solver.rtol = %g "
				   "above %g leaves defect cases unconverged by up to several percent "
				   "(--check-convergence measures it)", sc->solver.rtol, LOOSE_RTOL);
		number(v, "rtol", sc->solver.rtol);
		number(v, "rtol_converged", LOOSE_RTOL);
	}
}

static void ensemble_caveats(bs_caveats *c, const bs_result *r, const bs_ensemble_verdict *e)
{
	char a[48], b[48];
	if (e->kind == BS_ENSEMBLE_CHAOS && e->sensitive) {
		bs_caveat *v = add(c, BS_CAVEAT_SENSITIVE, "%d runs that differ by %g in "
				   "the initial state%s spread %s by %.3g %% (threshold %.3g %%): a "
				   "single run is one sample; quote the ensemble's median and 5-95 %% "
				   "range", e->members, e->perturbation,
				   e->random ? " and in their random seeds (slip jitter, noise)" : "",
				   label(e->worst_key), 100 * e->worst_spread,
				   100 * e->worst_threshold);
		number(v, "members", e->members);
		number(v, "perturbation", e->perturbation);
		number(v, "spread", e->worst_spread);
		number(v, "threshold", e->worst_threshold);
	}
	if (e->kind == BS_ENSEMBLE_STARTS && e->n_responses > 1) {
		char list[200] = "";
		size_t used = 0;
		int shown = e->n_responses < BS_ENSEMBLE_MAX_RESPONSES ? e->n_responses
								      : BS_ENSEMBLE_MAX_RESPONSES;
		for (int i = 0; i < shown && i < 3 && used < sizeof list; i++) {
			show("y_ptp", e->response[i].y_ptp, a, sizeof a);
			used += (size_t)snprintf(list + used, sizeof list - used, "%s%s (%d of %d%s)",
						 i ? ", " : "", a, e->response[i].count, e->members,
						 i ? "" : " starts");
		}
		show("y_ptp", r->metrics.y.ptp, b, sizeof b);
		bs_caveat *v = add(c, BS_CAVEAT_MULTIPLE_RESPONSES, "%d starts reach %d responses, "
				   "PTP of y %s%s; this run gives %s", e->members, e->n_responses, list,
				   e->n_responses > 3 ? ", ..." : "", b);
		number(v, "responses", e->n_responses);
		number(v, "most_common_ptp_y_m", e->response[0].y_ptp);
		number(v, "most_common_count", e->response[0].count);
		number(v, "members", e->members);
	}
	if (e->bimodal) {
		show(e->bimodal_key, e->mode[0], a, sizeof a);
		show(e->bimodal_key, e->mode[1], b, sizeof b);
		char more[48] = "";
		if (e->bimodal > 1)
			snprintf(more, sizeof more, " (and %d more metric%s)", e->bimodal - 1,
				 e->bimodal > 2 ? "s" : "");
		bs_caveat *v = add(c, BS_CAVEAT_BIMODAL, "%s falls into two groups, %s (%d "
				   "of %d) and %s (%d of %d)%s; a median between them describes "
				   "neither", label(e->bimodal_key), a, e->mode_count[0], e->members,
				   b, e->mode_count[1], e->members, more);
		number(v, "metrics", e->bimodal);
		number(v, "mode_low", e->mode[0]);
		number(v, "count_low", e->mode_count[0]);
		number(v, "mode_high", e->mode[1]);
		number(v, "count_high", e->mode_count[1]);
	}
}

/* Most serious first; the code order within a severity (insertion: stable). */
static void sort(bs_caveats *c)
{
	for (int i = 1; i < c->n; i++) {
		bs_caveat v = c->item[i];
		int j = i;
		while (j > 0 && (c->item[j - 1].severity < v.severity ||
				 (c->item[j - 1].severity == v.severity && c->item[j - 1].code > v.code))) {
			c->item[j] = c->item[j - 1];
			j--;
		}
		c->item[j] = v;
	}
}

void bs_caveats_build(bs_caveats *out, const bs_result *r, const bs_ensemble_verdict *ens,
		      const bs_convergence *conv)
{
	memset(out, 0, sizeof *out);
	const bs_scenario *sc = &r->scenario;
	const bs_trace *tr = &r->trace;
	double f = bs_response_forcing_hz(sc, &r->derived);
	const char *why;
	if (r->contact_fraction <= 0) {
		bs_caveat *v = add(out, BS_CAVEAT_NO_CONTACT, "no ball is in contact over the "
				   "window (load.radial_n = %g N): the shaft floats in the clearance, "
				   "so no metric describes the bearing and the response has no class; "
				   "apply a radial load", sc->load.radial);
		number(v, "contact_fraction", r->contact_fraction);
		number(v, "radial_load_n", sc->load.radial);
	} else if (!bs_response_forcing_periodic(sc, &why)) {
		bs_caveat *v = add(out, BS_CAVEAT_APERIODIC_FORCING, "%s, so the forcing does not "
				   "repeat every ball pass and no response class is given (no "
				   "periodic response to find); whether the numbers depend on the "
				   "initial state, --ensemble %d tells", why,
				   BS_ENSEMBLE_RECOMMENDED_MEMBERS);
		number(v, "ball_pass_hz", f);
	} else {
		response_caveat(out, r, ens);
		transient_caveat(out, r);
	}
	solver_caveats(out, r, conv);
	if (ens)
		ensemble_caveats(out, r, ens);
	double window = tr->fs > 0 ? (double)tr->n / tr->fs : 0;
	if (window * f < MIN_PASSES_RESOLVED) {
		bs_caveat *v = add(out, BS_CAVEAT_WINDOW_TOO_SHORT, "%.3g s hold "
				   "%.3g ball passes, so spectral lines are %.3g Hz apart against a "
				   "ball-pass frequency of %.4g Hz (at least %d passes resolve it to "
				   "10 %%)", window, window * f, 1 / window, f, MIN_PASSES_RESOLVED);
		number(v, "window_s", window);
		number(v, "passes", window * f);
		number(v, "resolution_hz", 1 / window);
		number(v, "bpfo_hz", f);
	}
	if (sc->defect.shape != BS_DEFECT_NONE && r->derived.bottomed_out) {
		bs_caveat *v = add(out, BS_CAVEAT_BOTTOMED_OUT, "the ball reaches the bottom of the "
				   "defect (eq. 2 gives %.4g mm, above defect.depth_mm = %g): the depth "
				   "is used as the drop", r->derived.dmax_geometric * 1e3,
				   sc->defect.depth * 1e3);
		number(v, "dmax_geometric_m", r->derived.dmax_geometric);
		number(v, "depth_m", sc->defect.depth);
	}
	sort(out);
}
