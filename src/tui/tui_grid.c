/* tui_grid.c - character-cell canvas with braille / ASCII dots. */
#include "tui/tui_grid.h"

#include <stdlib.h>
#include <string.h>

#include "tui/tui_text.h"

int tui_grid_init(tui_grid *g, int w, int h, int braille, int utf8)
{
	memset(g, 0, sizeof *g);
	if (w < 1 || h < 1)
		return -1;
	g->cell = calloc((size_t)w * (size_t)h, sizeof *g->cell);
	if (!g->cell)
		return -1;
	g->w = w;
	g->h = h;
	g->braille = braille && utf8;
	g->utf8 = utf8;
	return 0;
}

void tui_grid_done(tui_grid *g)
{
	free(g->cell);
	memset(g, 0, sizeof *g);
}

void tui_grid_clear(tui_grid *g)
{
	if (g->cell)
		memset(g->cell, 0, (size_t)g->w * (size_t)g->h * sizeof *g->cell);
}

tui_cell *tui_grid_at(tui_grid *g, int x, int y)
{
	if (x < 0 || y < 0 || x >= g->w || y >= g->h)
		return NULL;
	return &g->cell[(size_t)y * (size_t)g->w + (size_t)x];
}

void tui_grid_text(tui_grid *g, int x, int y, const char *s, int role)
{
	while (s && *s) {
		size_t n = 1;
		while (s[n] && ((unsigned char)s[n] & 0xc0) == 0x80)
			n++;
		tui_cell *c = tui_grid_at(g, x, y);
		if (c && n < sizeof c->glyph) {
			memcpy(c->glyph, s, n);
			c->glyph[n] = '\0';
			c->dots = 0;
			c->role = (unsigned char)role;
		}
		s += n;
		x++;
	}
}

int tui_grid_dots_x(const tui_grid *g)
{
	return g->braille ? 2 : 1;
}

int tui_grid_dots_y(const tui_grid *g)
{
	return g->braille ? 4 : 2;
}

void tui_grid_dot(tui_grid *g, int x0, int y0, int px, int py, int role)
{
	if (px < 0 || py < 0)
		return;
	int dx = tui_grid_dots_x(g), dy = tui_grid_dots_y(g);
	tui_cell *c = tui_grid_at(g, x0 + px / dx, y0 + py / dy);
	if (!c)
		return;
	int sx = px % dx, sy = py % dy;
	unsigned bit;
	if (g->braille) {
		/* Braille dot numbering: 1 2 3 7 down the left, 4 5 6 8 down the right. */
		static const unsigned char map[2][4] = { { 0x01, 0x02, 0x04, 0x40 },
							 { 0x08, 0x10, 0x20, 0x80 } };
		bit = map[sx][sy];
	} else {
		bit = sy ? 2 : 1;
	}
	if (c->glyph[0])
		c->glyph[0] = '\0';
	c->dots |= (unsigned char)bit;
	c->role = (unsigned char)role;
}

void tui_cell_glyph(const tui_grid *g, const tui_cell *c, char *buf)
{
	if (c->glyph[0]) {
		memcpy(buf, c->glyph, sizeof c->glyph);
		return;
	}
	if (!c->dots) {
		strcpy(buf, " ");
		return;
	}
	if (g->braille) {
		size_t len = 0;
		buf[0] = '\0';
		tui_text_put_cp(buf, 5, &len, 0x2800u + c->dots);
		return;
	}
	static const char ascii[] = " '.:";
	buf[0] = ascii[c->dots & 3];
	buf[1] = '\0';
}

void tui_grid_row_text(const tui_grid *g, int y, char *buf, size_t size)
{
	size_t len = 0, keep = 0;
	if (!size)
		return;
	buf[0] = '\0';
	for (int x = 0; y >= 0 && y < g->h && x < g->w; x++) {
		char gl[8];
		tui_cell_glyph(g, &g->cell[(size_t)y * (size_t)g->w + (size_t)x], gl);
		size_t n = strlen(gl);
		if (len + n >= size)
			break;
		memcpy(buf + len, gl, n);
		len += n;
		if (strcmp(gl, " "))
			keep = len;
	}
	buf[keep] = '\0';
}
