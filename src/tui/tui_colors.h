/*
 * tui_colors.h - theme roles (config/theme.h) as curses attributes.
 *
 * With colours, each role gets a colour pair whose foreground is the
 * theme's colour mapped to the terminal's palette (the 6x6x6 cube of 256-
 * colour terminals, else the nearest of the six basic hues) on the
 * terminal's own background.  Without colours (no colour support, NO_COLOR
 * set, or a monochrome theme) roles become bold, dim, reverse and
 * underline, so every distinction survives.
 */
#ifndef BS_TUI_COLORS_H
#define BS_TUI_COLORS_H

#include <curses.h>
#include "config/theme.h"
#include "tui/tui_grid.h"

typedef struct tui_colors {
	int color;                     /* 1 when colour pairs are in use */
	attr_t attr[TUI_ROLE_COUNT];   /* attribute (with pair) of each role */
} tui_colors;

/*
 * Set up c for the running curses screen: colours from theme t when
 * want_color and the terminal has them (call after initscr).
 */
void tui_colors_init(tui_colors *c, const bs_theme *t, int want_color);

/* Terminal colour index nearest to rgb for a palette of ncolors (8 or 256+). */
int tui_color_index(const bs_rgba *rgb, int ncolors);

#endif /* BS_TUI_COLORS_H */
