/*
 * display_units.h - units as people read them: "µm" and "m/s²" where the
 * terminal speaks UTF-8, the ASCII spelling ("um", "m/s^2") elsewhere.
 */
#ifndef BS_DISPLAY_UNITS_H
#define BS_DISPLAY_UNITS_H

/* 1 when the current LC_CTYPE codeset is UTF-8 (call setlocale first). */
int bs_locale_is_utf8(void);

/* The unit to print for an ASCII unit from the tables; static storage. */
const char *bs_display_unit(const char *ascii_unit, int utf8);

/* Columns a UTF-8 string takes on a terminal (all our symbols are narrow). */
int bs_display_width(const char *s);

#endif /* BS_DISPLAY_UNITS_H */
