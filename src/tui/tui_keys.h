/*
 * tui_keys.h - the key table and its handlers.
 *
 * Each binding names the keys, the modes it works in, a help text and a
 * handler.  A handler changes the state and returns flags: the regions to
 * redraw (enum tui_dirty) plus TUI_KEY_RERUN / TUI_KEY_QUIT; the loop
 * applies them (htop's HandlerResult, nnn's bindings[]).  The same table
 * prints the ? overlay, so help and behaviour cannot drift apart.
 * Keys are curses key codes (KEY_UP ...) or characters; nothing here needs
 * a terminal.
 */
#ifndef BS_TUI_KEYS_H
#define BS_TUI_KEYS_H

#include <stddef.h>
#include "tui/tui_readouts.h"
#include "tui/tui_state.h"

/* Flags returned by handlers, above the dirty bits. */
#define TUI_KEY_HANDLED (1u << 8)
#define TUI_KEY_RERUN   (1u << 9)
#define TUI_KEY_QUIT    (1u << 10)

/* Control characters as keys. */
#define TUI_CTRL(c) ((c) & 0x1f)
#define TUI_KEY_ESC 27

typedef unsigned (*tui_handler)(tui_state *st, int key);

typedef struct tui_binding {
	unsigned modes;        /* mask of 1 << tui_mode */
	int keys[6];           /* key codes, 0-terminated */
	const char *label;     /* keys as the help shows them, "Up/k" */
	const char *help;      /* what it does, "" to leave it out of the help */
	tui_handler fn;
} tui_binding;

/* The table; *count gets its length. */
const tui_binding *tui_bindings(size_t *count);

/*
 * Dispatch key in the state's mode: run the first binding of this mode
 * that lists key (or the mode's text input for printable keys), apply its
 * flags to st (dirty, want_run, quit) and return them; 0 when no binding
 * took the key.
 */
unsigned tui_handle_key(tui_state *st, int key);

/*
 * The ? overlay generated from the table: one line per binding with help,
 * grouped by mode, width columns.  Returns the number of lines written.
 */
int tui_help_lines(tui_text_line *out, int max, int width);

/* Key code for a name ("enter", "down", "tab", "ctrl-g", "f5", "a"), or -1. */
int tui_key_from_name(const char *name);

#endif /* BS_TUI_KEYS_H */
