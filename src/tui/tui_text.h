/*
 * tui_text.h - text measured in terminal columns.
 *
 * Every glyph the workbench prints is one column wide (ASCII, µ, ², °, ÿ,
 * box drawing, braille), so the width of a UTF-8 string is its number of
 * code points.  These helpers pad and cut by columns, never in the middle
 * of a multi-byte character.
 */
#ifndef BS_TUI_TEXT_H
#define BS_TUI_TEXT_H

#include <stddef.h>

/* Columns taken by UTF-8 text s (code points; NULL is 0). */
int tui_text_width(const char *s);

/* Byte length of the longest prefix of s that fits in cols columns. */
size_t tui_text_prefix(const char *s, int cols);

/*
 * Write s into buf (size bytes, always NUL-terminated when size > 0) cut
 * or padded with spaces to exactly cols columns; right != 0 aligns it to
 * the right.  Returns buf.
 */
char *tui_text_fit(char *buf, size_t size, const char *s, int cols, int right);

/* Append UTF-8 code point cp to buf at *len (bounded by size). */
void tui_text_put_cp(char *buf, size_t size, size_t *len, unsigned cp);

#endif /* BS_TUI_TEXT_H */
