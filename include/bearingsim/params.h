/*
 * params.h - the one parameter table.
 *
 * Each row names one scenario parameter as users write it ("defect.length_mm":
 * the name carries the display unit), says where it lives in bs_scenario, how
 * to convert display units to SI, and its default, range, TUI step and help.
 * Config loading, validation, --set overrides, the TUI form, `bearingsim
 * params` and the README's parameter list are all generated from it.
 */
#ifndef BS_PARAMS_H
#define BS_PARAMS_H

#include <stddef.h>
#include "bearingsim/scenario.h"

typedef enum bs_param_type {
	BS_PARAM_DOUBLE,   /* double in the struct, SI = display * scale */
	BS_PARAM_INT,      /* int in the struct, no scaling */
	BS_PARAM_CHOICE    /* int in the struct, an index into choices[] */
} bs_param_type;

enum bs_param_flags {
	BS_PARAM_ZERO_AUTO = 1 << 0, /* 0 means "derive it"; the range applies otherwise */
	BS_PARAM_LOG_STEP  = 1 << 1, /* +/- multiply/divide by step instead of adding */
	/* The word "auto" (in files: the string "auto") means "choose it from
	 * the run"; it is stored as BS_PARAM_AUTO_VALUE, outside the range. */
	BS_PARAM_AUTO_WORD = 1 << 2
};

/* Display value that stands for "auto" in a BS_PARAM_AUTO_WORD row. */
#define BS_PARAM_AUTO_VALUE (-1.0)

typedef struct bs_param {
	const char *key;      /* "group.name_unit", as in files and --set */
	const char *unit;     /* display unit, "mm", "um", "N/m^1.5", "" */
	bs_param_type type;
	size_t offset;        /* offsetof(bs_scenario, ...) */
	double scale;         /* SI value = display value * scale (1 for INT/CHOICE) */
	double def;           /* default, display unit (choice index for CHOICE) */
	double min, max;      /* allowed closed range, display unit */
	double step;          /* TUI increment, display unit (factor if LOG_STEP) */
	const char *const *choices; /* NULL-terminated names, CHOICE only */
	unsigned flags;       /* bs_param_flags */
	const char *help;     /* one line, no trailing period */
} bs_param;

/* The table, in display order (grouped by section); *count gets its length. */
const bs_param *bs_params(size_t *count);

/* Length of the group part of p's key: 6 for "defect.length_mm". */
size_t bs_param_group_length(const bs_param *p);

/* 1 when row i of the table starts a group (rows of a group are adjacent). */
int bs_param_starts_group(const bs_param *table, size_t i);

/* Row with this exact key, or NULL. */
const bs_param *bs_param_find(const char *key);

/*
 * Current value in display units (choice index for CHOICE): the shortest
 * decimal that bs_param_set stores as the value sc holds, so that setting
 * what was read changes nothing (500 um reads as 500, where SI / scale would
 * give 500.00000000000006); a stored value no decimal maps to reads as
 * SI / scale.
 */
double bs_param_get(const bs_scenario *sc, const bs_param *p);

/* 1 when p is a BS_PARAM_AUTO_WORD row set to "auto" in sc. */
int bs_param_is_auto(const bs_scenario *sc, const bs_param *p);

/*
 * The value, in p's display unit, that "auto" stands for in sc before a
 * run (solver.duration_s: bs_scenario_duration), or NAN when only the run
 * decides it (analysis.window_start_s).  A front-end steps from it.
 */
double bs_param_auto_value(const bs_scenario *sc, const bs_param *p);

/*
 * Set a value given in display units (choice index for CHOICE), range-checked.
 * Returns BS_OK, BS_ERR_TYPE (non-integer for INT/CHOICE) or BS_ERR_RANGE;
 * sc is unchanged on error.
 */
int bs_param_set(bs_scenario *sc, const bs_param *p, double value, bs_error *err);

/*
 * Range-check the value sc holds for p, as bs_scenario_validate does: every
 * value bs_param_set accepted passes, the documented bounds included (the
 * stored SI value is compared with the bounds converted the same way).
 * Returns BS_OK, BS_ERR_TYPE or BS_ERR_RANGE with the value in display units.
 */
int bs_param_check(const bs_scenario *sc, const bs_param *p, bs_error *err);

/*
 * Set err to BS_ERR_UNKNOWN_KEY for a key that is not in the table, with
 * "did you mean" and the closest key when one is close (suggest.h).
 * Returns BS_ERR_UNKNOWN_KEY.
 */
int bs_param_unknown(const char *key, bs_error *err);

/*
 * Parse text as the parameter's value and set it: a number for DOUBLE/INT
 * (no trailing garbage; "auto" where the row allows it), a choice name for
 * CHOICE.  Errors as bs_param_set, plus BS_ERR_PARSE for text that is not a
 * number.  A subnormal (1e-310) is a number, then range-checked; text beyond
 * the double range is BS_ERR_RANGE.
 */
int bs_param_set_text(bs_scenario *sc, const bs_param *p, const char *text,
		      bs_error *err);

/*
 * Parse "key=value" (as given to --set) and apply it.  BS_ERR_PARSE when '='
 * is missing, BS_ERR_UNKNOWN_KEY (as bs_param_unknown) when the key is not in
 * the table.
 */
int bs_param_assign(bs_scenario *sc, const char *assignment, bs_error *err);

/* Write the current value as text ("0.5", "halfsine", "auto"); returns snprintf's count. */
int bs_param_format(const bs_scenario *sc, const bs_param *p, char *buf, size_t size);

/* Write the allowed range as text ("0.01 to 2.5 mm", "none|rectangular|halfsine"). */
int bs_param_format_range(const bs_param *p, char *buf, size_t size);

/* Index of choice name in p->choices, or -1. */
int bs_param_choice_index(const bs_param *p, const char *name);

#endif /* BS_PARAMS_H */
