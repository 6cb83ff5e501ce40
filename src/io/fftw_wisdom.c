/* fftw_wisdom.c - the FFTW wisdom cache (fftw_wisdom.h). */
#include "io/fftw_wisdom.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bearingsim/spectrum.h"
#include "io/atomic_file.h"
#include "io/dirs.h"

/* First line of the file: ours, and the version of its layout. */
static const char header[] = "bearingsim fftw wisdom 1\n";
/* Far above any real wisdom (about 1 kB per length): a bigger file is not ours. */
enum { MAX_WISDOM = 1 << 20 };

static int cache_dir(char *out, size_t size)
{
	const char *xdg = getenv("XDG_CACHE_HOME");
	const char *home = getenv("HOME");
	int n;
	if (xdg && xdg[0] == '/') /* the XDG spec: relative paths are invalid */
		n = snprintf(out, size, "%s/bearingsim", xdg);
	else if (home && home[0])
		n = snprintf(out, size, "%s/.cache/bearingsim", home);
	else
		return -1;
	return n > 0 && (size_t)n < size ? 0 : -1;
}

int bs_wisdom_path(char *out, size_t size)
{
	char dir[PATH_MAX];
	if (cache_dir(dir, sizeof dir))
		return -1;
	int n = snprintf(out, size, "%s/fftw-wisdom", dir);
	return n > 0 && (size_t)n < size ? 0 : -1;
}

/* The whole file after our header, NUL-terminated; NULL if absent or not ours. */
static char *read_cache(const char *path)
{
	FILE *fp = fopen(path, "rb");
	if (!fp)
		return NULL;
	char *text = malloc(MAX_WISDOM + 1);
	size_t n = text ? fread(text, 1, MAX_WISDOM + 1, fp) : 0;
	fclose(fp);
	size_t h = sizeof header - 1;
	if (!text || n > MAX_WISDOM || n < h || memcmp(text, header, h) != 0) {
		free(text);
		return NULL;
	}
	memmove(text, text + h, n - h);
	text[n - h] = '\0';
	return text;
}

char *bs_wisdom_load(void)
{
	char path[PATH_MAX];
	if (bs_wisdom_path(path, sizeof path))
		return NULL;
	char *text = read_cache(path);
	if (text && !bs_fft_wisdom_import(text)) {
		free(text);
		return NULL;
	}
	return text;
}

static int cmp_line(const void *a, const void *b)
{
	return strcmp(*(char *const *)a, *(char *const *)b);
}

/* The lines of text, sorted, in one allocation (pointers, then the copy). */
static char **sorted_lines(const char *text, size_t *count)
{
	size_t n = 1, len = strlen(text);
	for (const char *p = text; *p; p++)
		n += *p == '\n';
	char **line = malloc(n * sizeof *line + len + 1);
	if (!line)
		return NULL;
	char *copy = (char *)(line + n);
	memcpy(copy, text, len + 1);
	*count = 0;
	for (char *p = copy, *nl; p; p = nl ? nl + 1 : NULL) {
		if ((nl = strchr(p, '\n')))
			*nl = '\0';
		line[(*count)++] = p;
	}
	qsort(line, *count, sizeof *line, cmp_line);
	return line;
}

/* FFTW exports its entries in hash-table order, which changes from process
 * to process: the same wisdom is the same set of lines. */
static int same_wisdom(const char *a, const char *b)
{
	size_t na, nb;
	char **la = sorted_lines(a, &na), **lb = sorted_lines(b, &nb);
	int same = la && lb && na == nb;
	for (size_t i = 0; same && i < na; i++)
		same = strcmp(la[i], lb[i]) == 0;
	free(la);
	free(lb);
	return same;
}

void bs_wisdom_save(char *loaded)
{
	char dir[PATH_MAX], path[PATH_MAX];
	char *now = NULL;
	if (loaded && !bs_fft_wisdom_grew())
		goto out; /* every plan came from the file: it holds them all */
	now = bs_fft_wisdom_export();
	if (!now || (loaded && same_wisdom(now, loaded)) || cache_dir(dir, sizeof dir) ||
	    bs_wisdom_path(path, sizeof path))
		goto out;
	bs_error err;
	bs_atomic_file af;
	if (bs_make_dirs(dir, &err) || bs_atomic_open(&af, path, &err))
		goto out;
	fputs(header, af.fp);
	fputs(now, af.fp);
	bs_atomic_commit(&af, &err); /* on failure the old file stays: fine */
out:
	free(now);
	free(loaded);
}
