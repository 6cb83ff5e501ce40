/*
 * tui_form.h - the parameter form, generated from the parameter table.
 *
 * Panels group the table's rows by key prefix ("defect." -> Defect); the
 * rows of a panel, their names, units, ranges and help all come from
 * params.h, so a parameter added to the table appears in the form with no
 * change here.  Stepping (+/-) and validation are pure functions of a
 * scenario, tested without a terminal.
 */
#ifndef BS_TUI_FORM_H
#define BS_TUI_FORM_H

#include <stddef.h>
#include "bearingsim/params.h"

#define TUI_PANEL_MAX 8
#define TUI_PANEL_ROWS_MAX 48

typedef struct tui_panel {
	const char *title;                 /* "Defect" */
	int nrows;
	const bs_param *rows[TUI_PANEL_ROWS_MAX];
} tui_panel;

/*
 * The panels, in display order; *count gets their number.  Every row of
 * the parameter table is in exactly one panel.  Static storage, built on
 * first use (call once from the main thread before starting workers).
 */
const tui_panel *tui_form_panels(int *count);

/* Index of the panel holding key, and its row there in *row; -1 if none. */
int tui_form_locate(const char *key, int *row);

/*
 * Short display name of a parameter: the key without its group and its
 * unit suffix, underscores as spaces ("defect.length_mm" -> "length").
 */
void tui_form_label(const bs_param *p, char *buf, size_t size);

/* The value of p in sc as shown in the form, with its unit ("0.5 mm"). */
void tui_form_value(const bs_scenario *sc, const bs_param *p, int utf8,
		    char *buf, size_t size);

/*
 * Step p by dir (+1 / -1) in sc: choices cycle; LOG_STEP rows multiply or
 * divide by step; others add step and round to a multiple of it; the
 * result is clamped into range (ZERO_AUTO rows step between 0 = auto and
 * min).  The whole scenario is then validated; on any error sc is left
 * unchanged, err says why and the status is returned.  BS_OK when the
 * value was already at the end of its range too (nothing changes).
 */
int tui_form_step(bs_scenario *sc, const bs_param *p, int dir, bs_error *err);

/*
 * Check text as the new value of p for sc, without changing sc: parsed
 * and range-checked by the table, then the whole scenario validated (so
 * "length 12 mm" is refused while Db is 11.5 mm).  On success *out (may
 * be NULL) gets the updated scenario.  Returns BS_OK or the error.
 */
int tui_form_try(const bs_scenario *sc, const bs_param *p, const char *text,
		 bs_scenario *out, bs_error *err);

/* 1 when a and b hold the same value for every row of the table. */
int tui_scenario_equal(const bs_scenario *a, const bs_scenario *b);

#endif /* BS_TUI_FORM_H */
