/* tui_line.c - one-line editor (see tui_line.h). */
#include "tui/tui_line.h"

#include <string.h>

void tui_line_set(tui_line *l, const char *s)
{
	size_t n = s ? strlen(s) : 0;
	if (n >= TUI_LINE_MAX)
		n = TUI_LINE_MAX - 1;
	if (n)
		memcpy(l->text, s, n);
	l->text[n] = '\0';
	l->len = l->cursor = n;
}

int tui_line_insert(tui_line *l, int c)
{
	if (c < 0x20 || c > 0x7e || l->len + 1 >= TUI_LINE_MAX)
		return 0;
	memmove(l->text + l->cursor + 1, l->text + l->cursor, l->len - l->cursor + 1);
	l->text[l->cursor++] = (char)c;
	l->len++;
	return 1;
}

int tui_line_backspace(tui_line *l)
{
	if (!l->cursor)
		return 0;
	memmove(l->text + l->cursor - 1, l->text + l->cursor, l->len - l->cursor + 1);
	l->cursor--;
	l->len--;
	return 1;
}

int tui_line_delete(tui_line *l)
{
	if (l->cursor == l->len)
		return 0;
	memmove(l->text + l->cursor, l->text + l->cursor + 1, l->len - l->cursor);
	l->len--;
	return 1;
}

void tui_line_move(tui_line *l, int delta)
{
	long c = (long)l->cursor + delta;
	if (c < 0)
		c = 0;
	if (c > (long)l->len)
		c = (long)l->len;
	l->cursor = (size_t)c;
}

void tui_line_home(tui_line *l)
{
	l->cursor = 0;
}

void tui_line_end(tui_line *l)
{
	l->cursor = l->len;
}

void tui_line_kill_start(tui_line *l)
{
	memmove(l->text, l->text + l->cursor, l->len - l->cursor + 1);
	l->len -= l->cursor;
	l->cursor = 0;
}
