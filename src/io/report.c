/*
 * report.c - tables and JSON of scenarios, derived quantities and runs,
 * shared by the CLI and the workbench (report.h).
 */
#include "io/report.h"

#include <math.h>
#include <string.h>

#include "io/display_units.h"
#include "io/number_format.h"

#define RAD2DEG (180 / M_PI)

void bs_report_scenario(FILE *fp, const bs_scenario *sc, int utf8)
{
	const bs_bearing *b = &sc->bearing;
	const char *deg = bs_display_unit("deg", utf8);
	fprintf(fp, "Bearing  %d balls, Db %g mm, Dc %g mm, clearance %g %s; load %g N, "
		"mass %g kg, %g r/min\n", b->balls, b->ball_diameter * 1e3,
		b->pitch_diameter * 1e3, b->clearance * 1e6, bs_display_unit("um", utf8),
		sc->load.radial, sc->load.mass, sc->speed.shaft_rpm);
	if (sc->defect.shape == BS_DEFECT_NONE)
		fprintf(fp, "Defect   none (normal bearing)\n");
	else
		fprintf(fp, "Defect   %s, length %g mm, depth %g mm, at %g%s%s%s\n",
			bs_defect_shape_name(sc->defect.shape), sc->defect.length * 1e3,
			sc->defect.depth * 1e3, sc->defect.angle * RAD2DEG, deg,
			sc->defect.location == BS_LOCATION_INNER ? ", on the inner race"
			: sc->defect.location == BS_LOCATION_BALL ? ", on ball 1" : "",
			sc->n_more_defects > 0 ? ", and more (the scenario's defect list)" : "");
	if (sc->path.enabled)
		fprintf(fp, "Path     housing %g kg on %g N/m, sensor resonance %g Hz (zeta %g); "
			"output %s\n", sc->path.housing_mass, sc->path.housing_stiffness,
			sc->path.resonance, sc->path.resonance_damping,
			sc->analysis.output == BS_OUTPUT_SENSOR ? "sensor"
			: sc->analysis.output == BS_OUTPUT_HOUSING ? "housing" : "shaft");
	double fs = bs_scenario_sample_rate(sc);
	size_t n = bs_scenario_window_samples(sc);
	fprintf(fp, "Solver   %s, step %g s", bs_method_name(sc->solver.method), sc->solver.step);
	if (sc->solver.method == BS_METHOD_DP54)
		fprintf(fp, " (max), rtol %g", sc->solver.rtol);
	fprintf(fp, ", span 0 to %g s\n", bs_scenario_duration(sc));
	if (bs_scenario_window_auto(sc))
		fprintf(fp, "Window   auto: the last whole ball passes after the response settles, "
			"within 0 to %g s at %g kHz\n", bs_scenario_duration(sc), fs / 1e3);
	else
		fprintf(fp, "Window   %g to %g s at %g kHz: %zu samples, %.4g Hz resolution\n",
			sc->analysis.window_start, bs_scenario_duration(sc), fs / 1e3, n,
			fs / (double)n);
}

int bs_report_window(const bs_scenario *sc, char *buf, size_t size)
{
	if (bs_scenario_window_auto(sc))
		return snprintf(buf, size, "window auto (settled part) of 0 to %g s",
				bs_scenario_duration(sc));
	return snprintf(buf, size, "window %g to %g s", sc->analysis.window_start,
			bs_scenario_duration(sc));
}

void bs_report_derived(FILE *fp, const bs_scenario *sc, const bs_derived *d, int utf8)
{
	const char *um = bs_display_unit("um", utf8);
	fprintf(fp, "\nDerived\n");
	/* Stiffnesses are about 1e10: four digits in powers of ten read best
	 * (JSON keeps every digit). */
	char k[4][32];
	fprintf(fp, "  %-28s %s N/m^1.5 (%s)\n", "stiffness K",
		bs_format_compact(k[0], sizeof k[0], d->stiffness, 4),
		d->stiffness_overridden ? "given"
		: sc->bearing.stiffness_model == BS_STIFFNESS_HARRIS ? "Harris, exact"
								  : "Hamrock-Brewe, eq. 9");
	fprintf(fp, "  %-28s %s / %s N/m^1.5\n", "  inner / outer contact",
		bs_format_compact(k[0], sizeof k[0], d->stiffness_inner, 4),
		bs_format_compact(k[1], sizeof k[1], d->stiffness_outer, 4));
	fprintf(fp, "  %-28s %s (Hamrock-Brewe) / %s (Harris) N/m^1.5\n", "  series K by model",
		bs_format_compact(k[2], sizeof k[2], d->stiffness_hamrock_brewe, 4),
		bs_format_compact(k[3], sizeof k[3], d->stiffness_harris, 4));
	if (sc->defect.shape != BS_DEFECT_NONE) {
		fprintf(fp, "  %-28s %.5f mm (%.4g %s)%s\n", "defect drop Dmax", d->dmax * 1e3,
			d->dmax * 1e6, um,
			d->bottomed_out ? ": the ball reaches the bottom, the depth is used" : "");
		fprintf(fp, "  %-28s %.4f%s (%s rule; the other gives %.4f%s)\n", "defect span",
			d->defect_span * RAD2DEG, bs_display_unit("deg", utf8),
			sc->defect.span == BS_SPAN_GEOMETRIC ? "geometric" : "paper",
			(sc->defect.span == BS_SPAN_GEOMETRIC ? d->defect_span_paper
							      : d->defect_span_geometric) * RAD2DEG,
			bs_display_unit("deg", utf8));
		fprintf(fp, "  %-28s %.4g ms\n", "time a ball spends in it", d->defect_duration * 1e3);
	}
	const bs_fault_freqs *f = &d->freq;
	/* One name per frequency: BPFO is the paper's ORDF and, for a normal
	 * bearing, the varying-compliance frequency VCF (doc/model.md). */
	const struct { const char *name; double hz; } lines[] = {
		{ "shaft", f->shaft }, { "FTF (cage)", f->ftf }, { "BPFO (outer race)", f->bpfo },
		{ "BPFI (inner race)", f->bpfi }, { "BSF (ball spin)", f->bsf },
		{ utf8 ? "2\xc3\x97" "BSF" : "2 x BSF", f->bsf2 },
	};
	for (size_t i = 0; i < sizeof lines / sizeof lines[0]; i++)
		fprintf(fp, "  %-*s %9.4f Hz\n", 28 + (int)strlen(lines[i].name) -
			bs_display_width(lines[i].name), lines[i].name, lines[i].hz);
}

/* The paper reports y in a range and the readouts the metric table marks. */
void bs_report_metrics(FILE *fp, const bs_result *r, const bs_reference *ref,
		       const char *const *flags, int utf8)
{
	size_t n;
	const bs_metric_def *defs = bs_metric_defs(&n);
	int with_ref = ref && ref->source;
	fprintf(fp, "\nReadouts, %g to %g s\n", r->trace.t0,
		r->trace.t0 + (double)r->trace.n / r->trace.fs);
	/* Values line up on their decimal points: VALUE_INT columns to the point. */
	enum { LABEL = 30, VALUE_INT = 7, VALUE_FRAC = 10 };
	if (with_ref)
		fprintf(fp, "  %-*s %*s %-6s %*s %9s\n", LABEL, "", VALUE_INT + 3, "bearingsim",
			"", VALUE_FRAC - 3 + VALUE_INT + 3, ref->source, "diff");
	for (size_t i = 0; i < n; i++) {
		const bs_metric_def *m = &defs[i];
		const char *unit;
		double scale = bs_display_metric(m, &r->scenario.display, utf8, &unit);
		double v = m->get(&r->metrics) * scale;
		char ascii[64], label[96], num[48];
		if (strcmp(m->key, "disp_line") == 0 || strcmp(m->key, "env_line") == 0)
			snprintf(ascii, sizeof ascii, "%s at %.3f Hz",
				 strcmp(m->key, "disp_line") == 0 ? "y spectrum" : "envelope of y''",
				 strcmp(m->key, "disp_line") == 0 ? r->metrics.line_frequency
								 : r->metrics.env_line_frequency);
		else
			snprintf(ascii, sizeof ascii, "%s", m->label);
		bs_display_text(ascii, utf8, label, sizeof label);
		int has_ref = with_ref && i < 64 && isfinite(ref->value[i]);
		int more = has_ref || (flags && flags[i]);
		bs_format_aligned(num, sizeof num, v, 6, VALUE_INT, more || unit[0] ? VALUE_FRAC : 0);
		fprintf(fp, "  %-*s %s%s%s%*s", LABEL + (int)strlen(label) - bs_display_width(label),
			label, num, unit[0] || more ? " " : "", unit,
			more ? 6 - bs_display_width(unit) : 0, "");
		if (has_ref) {
			double pv = ref->value[i] * scale;
			fprintf(fp, " %s %+8.2f%%",
				bs_format_aligned(num, sizeof num, pv, 6, VALUE_INT, VALUE_FRAC),
				100 * (v - pv) / fabs(pv));
		}
		if (flags && flags[i])
			fprintf(fp, "  (%s)", flags[i]);
		fputc('\n', fp);
	}
}

void bs_report_solver(FILE *fp, const bs_result *r)
{
	const bs_solver_stats *st = &r->stats;
	fprintf(fp, "\nSolver   %ld steps", st->steps);
	if (st->rejected)
		fprintf(fp, " (%ld rejected)", st->rejected);
	if (st->edges)
		fprintf(fp, ", %ld defect edges hit exactly", st->edges);
	fprintf(fp, ", %ld evaluations, %.1f ms CPU\n", st->evaluations, r->cpu_seconds * 1e3);
}

void bs_report_caveats(FILE *fp, const bs_caveats *c, int utf8)
{
	fprintf(fp, "\nVerdict  ");
	if (!c->n) {
		fprintf(fp, "nothing to report\n");
		return;
	}
	int serious = bs_caveats_serious(c);
	if (serious)
		fprintf(fp, "%d caveat%s\n", serious, serious > 1 ? "s" : "");
	else /* only information, e.g. "periodic": nothing limits the numbers */
		fprintf(fp, "nothing limits these numbers\n");
	for (int i = 0; i < c->n; i++) {
		char text[2 * BS_CAVEAT_MESSAGE_MAX];
		fprintf(fp, "  %-8s %s: %s\n", bs_caveat_severity_name(c->item[i].severity),
			bs_caveat_code_name(c->item[i].code),
			bs_display_text(c->item[i].message, utf8, text, sizeof text));
	}
}

void bs_report_caveats_caption(const bs_caveats *c, int utf8, char *buf, size_t size)
{
	size_t used = 0;
	int serious = bs_caveats_serious(c);
	if (size)
		buf[0] = '\0';
	for (int i = 0; i < c->n && used < size; i++) {
		const bs_caveat *v = &c->item[i];
		if (serious && v->severity == BS_SEVERITY_INFO)
			continue;
		char text[2 * BS_CAVEAT_MESSAGE_MAX];
		used += (size_t)snprintf(buf + used, size - used, "%s%s: %s", used ? "; " : "Verdict: ",
					 bs_caveat_code_name(v->code),
					 bs_display_text(v->message, utf8, text, sizeof text));
		if (!serious)
			break;
	}
	if (used && used < size)
		snprintf(buf + used, size - used, ".");
}
