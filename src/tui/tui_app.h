/*
 * tui_app.h - the interactive workbench on a terminal: curses set-up and
 * tear-down, signals, and the one loop that reads keys with a timeout,
 * polls the worker and redraws what changed.
 */
#ifndef BS_TUI_APP_H
#define BS_TUI_APP_H

#include "tui/tui_state.h"

typedef struct tui_app_opts {
	const char *theme;   /* theme name or path; NULL: default (NO_COLOR aware) */
	int ascii;           /* 1: no braille or box drawing even in UTF-8 */
	int run_at_start;    /* 1: run the scenario as soon as the screen is up */
} tui_app_opts;

/*
 * Run the workbench on the terminal until the user quits.  The terminal
 * is restored on return, on SIGINT/SIGTERM/SIGHUP (which quit), and on a
 * crash signal (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT: endwin, then the
 * signal is raised again).  Returns 0, or 1 with a message on stderr when
 * the terminal cannot be used.
 */
int tui_app_run(tui_state *st, const tui_app_opts *opts);

#endif /* BS_TUI_APP_H */
