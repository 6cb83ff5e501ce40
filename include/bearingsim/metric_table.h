/*
 * metric_table.h - the readouts of a run, named once.
 *
 * Every front-end that shows, writes or aggregates metrics (tables, JSON,
 * CSV, ensembles, sweeps, the TUI) walks this table, so a metric has one key,
 * one label and one display unit everywhere.
 */
#ifndef BS_METRIC_TABLE_H
#define BS_METRIC_TABLE_H

#include <stddef.h>
#include "bearingsim/run.h"

typedef struct bs_metric_def {
	const char *key;        /* JSON/CSV key, "y_ptp" */
	const char *label;      /* short human label, "PTP of y" */
	const char *unit;       /* SI unit of the value, "m" */
	const char *display_unit; /* unit shown to people, "um" (ASCII; "µm" in UI) */
	double display_scale;   /* display value = SI value * display_scale */
	int paper;              /* 1 for the readouts the paper reports */
	double (*get)(const bs_metrics *m);
} bs_metric_def;

/* The table; *count gets its length. */
const bs_metric_def *bs_metric_defs(size_t *count);

/* Row with this key, or NULL. */
const bs_metric_def *bs_metric_find(const char *key);

#endif /* BS_METRIC_TABLE_H */
