/*
 * sweep_output.h - how a sweep is written: the readable table, CSV and
 * JSON, one row per grid point, and the header both files carry so that
 * `bearingsim merge` can tell parts of one study from strangers.
 *
 * CSV (numbers in SI, %.17g so they read back bit for bit):
 *     # bearingsim 0.1.0 sweep
 *     # vary: defect.length_mm=0.05,0.25,0.5,1,1.5,2,2.3
 *     # vary: defect.shape=rectangular,halfsine
 *     # set: analysis.spectrum_scaling=paper      (every key unlike the default)
 *     # ensemble: 1
 *     # points: 14
 *     # shard: 1/1
 *     index,defect.length_mm,defect.shape,status,members,dmax,bottomed_out,y_min,...
 *     0,0.05,rectangular,ok,1,...
 * With --ensemble N every metric column KEY is followed by KEY_p05 and
 * KEY_p95 and the row ends with sensitive (0/1) and sensitive_metrics
 * (keys joined by ';').  Failed points have status "diverged" or "failed"
 * and empty metrics; points that did not run (Ctrl-C) are left out.
 *
 * JSON: an object with "version", "sweep" (vary, set, ensemble, points,
 * shard), "scenario" (the base, before the varied keys are set) and "rows",
 * one row object per line.  Every line but the shard line is the same in
 * all parts of one study, which is what merge checks.
 */
#ifndef BS_SWEEP_OUTPUT_H
#define BS_SWEEP_OUTPUT_H

#include <stdio.h>

#include "bearingsim/sweep.h"

/* What a sweep file says about the study besides its rows. */
typedef struct bs_sweep_meta {
	const bs_sweep_grid *grid;
	const bs_scenario *base;   /* scenario before the varied keys are set */
	int ensemble;              /* members per point, 1 for single runs */
	double perturbation;       /* relative perturbation of the ensemble members */
	size_t shard_k, shard_n;   /* 1/1 for the whole grid */
} bs_sweep_meta;

/* Prefix of the CSV header line that may differ between parts. */
#define BS_SWEEP_CSV_SHARD "# shard: "
/* Prefix (after indentation) of the JSON line that may differ between parts. */
#define BS_SWEEP_JSON_SHARD "\"shard\": "
/* The JSON line that opens the rows, and its empty form. */
#define BS_SWEEP_JSON_ROWS "  \"rows\": ["
#define BS_SWEEP_JSON_NO_ROWS "  \"rows\": []"

/* Status word of a row: "ok", "diverged", "failed" (or "cancelled"). */
const char *bs_sweep_status_word(int status);

/* Rows that ran (status other than BS_ERR_CANCELLED) in rows[0..n-1]. */
size_t bs_sweep_rows_ran(const bs_sweep_row *rows, size_t n);

/* Write the CSV of rows[0..n-1] (those that ran) to fp (an atomic file). */
void bs_sweep_write_csv(FILE *fp, const bs_sweep_meta *meta, const bs_sweep_row *rows,
			size_t n);

/* Write the JSON document to fp (stdout or an atomic file). */
void bs_sweep_write_json(FILE *fp, const bs_sweep_meta *meta, const bs_sweep_row *rows,
			 size_t n);

/* The readable table on fp: varied keys and the paper's readouts, display units. */
void bs_sweep_write_table(FILE *fp, const bs_sweep_meta *meta, const bs_sweep_row *rows,
			  size_t n, int utf8);

#endif /* BS_SWEEP_OUTPUT_H */
