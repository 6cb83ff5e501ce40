/* tui_text.c - column arithmetic for UTF-8 text (see tui_text.h). */
#include "tui/tui_text.h"

#include <string.h>

static int is_cont(unsigned char c)
{
	return (c & 0xc0) == 0x80;
}

int tui_text_width(const char *s)
{
	int w = 0;
	if (!s)
		return 0;
	for (; *s; s++)
		if (!is_cont((unsigned char)*s))
			w++;
	return w;
}

size_t tui_text_prefix(const char *s, int cols)
{
	size_t i = 0;
	int w = 0;
	if (!s)
		return 0;
	while (s[i]) {
		if (!is_cont((unsigned char)s[i])) {
			if (w == cols)
				break;
			w++;
		}
		i++;
	}
	return i;
}

char *tui_text_fit(char *buf, size_t size, const char *s, int cols, int right)
{
	if (!size)
		return buf;
	if (!s)
		s = "";
	if (cols < 0)
		cols = 0;
	size_t n = tui_text_prefix(s, cols);
	int pad = cols - tui_text_width(s);
	if (pad < 0)
		pad = 0;
	size_t len = 0;
	if (right)
		for (; pad > 0 && len + 1 < size; pad--)
			buf[len++] = ' ';
	if (len + n >= size)
		n = size - 1 - len;
	memcpy(buf + len, s, n);
	len += n;
	for (; pad > 0 && len + 1 < size; pad--)
		buf[len++] = ' ';
	buf[len] = '\0';
	return buf;
}

void tui_text_put_cp(char *buf, size_t size, size_t *len, unsigned cp)
{
	unsigned char u[4];
	size_t n;
	if (cp < 0x80) {
		u[0] = (unsigned char)cp;
		n = 1;
	} else if (cp < 0x800) {
		u[0] = (unsigned char)(0xc0 | (cp >> 6));
		u[1] = (unsigned char)(0x80 | (cp & 0x3f));
		n = 2;
	} else {
		u[0] = (unsigned char)(0xe0 | (cp >> 12));
		u[1] = (unsigned char)(0x80 | ((cp >> 6) & 0x3f));
		u[2] = (unsigned char)(0x80 | (cp & 0x3f));
		n = 3;
	}
	if (*len + n >= size)
		return;
	memcpy(buf + *len, u, n);
	*len += n;
	buf[*len] = '\0';
}
