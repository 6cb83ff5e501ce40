/*
 * tui_line.h - a one-line text editor (field values, file names), kept
 * apart from curses so that its behaviour is tested without a terminal.
 * Text is ASCII: values and paths typed at a prompt.
 */
#ifndef BS_TUI_LINE_H
#define BS_TUI_LINE_H

#include <stddef.h>

#define TUI_LINE_MAX 1024

typedef struct tui_line {
	char text[TUI_LINE_MAX]; /* NUL-terminated */
	size_t len;              /* bytes in text */
	size_t cursor;           /* insertion point, 0 .. len */
} tui_line;

/* Start with text s (may be NULL), cursor at its end. */
void tui_line_set(tui_line *l, const char *s);

/* Insert printable character c at the cursor; returns 1 when taken. */
int tui_line_insert(tui_line *l, int c);

/* Delete before (backspace) / at (delete) the cursor; returns 1 on change. */
int tui_line_backspace(tui_line *l);
int tui_line_delete(tui_line *l);

/* Move the cursor by delta bytes, clamped; or to the start / end. */
void tui_line_move(tui_line *l, int delta);
void tui_line_home(tui_line *l);
void tui_line_end(tui_line *l);

/* Ctrl-U: delete everything before the cursor. */
void tui_line_kill_start(tui_line *l);

#endif /* BS_TUI_LINE_H */
