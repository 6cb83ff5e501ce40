/*
 * cmd_merge.c - `bearingsim merge PART... [-o FILE]`: join the CSV or JSON
 * files of a sharded sweep (sweep --shard K/N) into the file the whole
 * sweep would have written.
 *
 * Parts are read as sweep_output.h lays them out: a header (every line of
 * it the same in all parts of one study except the shard line), then one
 * row per line, each starting with its grid index.  Parts that do not
 * belong together (another version, grid, scenario, ensemble size or file
 * type) are rejected with the first line that differs, exit status 2, and
 * nothing is written.  The rows are written in grid order.
 */
#include "cli/commands.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/sweep_output.h"
#include "io/atomic_file.h"

enum part_type { PART_CSV, PART_JSON };

typedef struct part {
	const char *path;
	int type;
	char *text;          /* whole file, owned; lines point into it */
	char **line;         /* all lines (NUL-terminated in place) */
	size_t nlines;
	size_t nheader;      /* lines before the rows */
	size_t first_row, nrows; /* rows are line[first_row .. first_row + nrows) */
	size_t points;       /* grid size from the header */
} part;

typedef struct row_ref {
	size_t index;
	const char *text;    /* the row line, without JSON's trailing comma */
	int part;
} row_ref;

static void usage(FILE *fp)
{
	fputs("usage: bearingsim merge PART... [-o FILE] [--partial]\n"
	      "Join the CSV or JSON files written by `bearingsim sweep --shard K/N` into one,\n"
	      "rows in grid order: the file the unsharded sweep writes.\n\n"
	      "  -o FILE, --output FILE  write there (atomically) instead of stdout\n"
	      "  --partial            write even when points are missing (a shard not run\n"
	      "                       or interrupted); the shard line then says \"partial\"\n"
	      "  -h, --help           this text\n", fp);
}

static void part_free(part *p)
{
	free(p->text);
	free(p->line);
	memset(p, 0, sizeof *p);
}

/* Read the file and cut it into lines. */
static int read_lines(part *p)
{
	FILE *fp = fopen(p->path, "rb");
	if (!fp) {
		fprintf(stderr, "bearingsim merge: %s: %s\n", p->path, strerror(errno));
		return -1;
	}
	size_t cap = 1 << 16, len = 0;
	char *buf = malloc(cap + 1);
	size_t got;
	while (buf && (got = fread(buf + len, 1, cap - len, fp)) > 0) {
		len += got;
		if (len == cap) {
			char *nb = realloc(buf, 2 * cap + 1);
			if (!nb) {
				free(buf);
				buf = NULL;
				break;
			}
			buf = nb;
			cap *= 2;
		}
	}
	int bad = ferror(fp);
	fclose(fp);
	if (!buf || bad) {
		free(buf);
		fprintf(stderr, "bearingsim merge: %s: cannot read the file\n", p->path);
		return -1;
	}
	buf[len] = '\0';
	size_t n = 1;
	for (size_t i = 0; i < len; i++)
		n += buf[i] == '\n';
	p->line = malloc(n * sizeof *p->line);
	if (!p->line) {
		free(buf);
		fprintf(stderr, "bearingsim merge: out of memory\n");
		return -1;
	}
	p->text = buf;
	char *s = buf;
	p->nlines = 0;
	while (*s) {
		char *nl = strchr(s, '\n');
		if (nl)
			*nl = '\0';
		p->line[p->nlines++] = s;
		if (!nl)
			break;
		s = nl + 1;
	}
	return 0;
}

static int not_sweep(const part *p, const char *why)
{
	fprintf(stderr, "bearingsim merge: %s is not a file written by bearingsim sweep (%s)\n",
		p->path, why);
	return -1;
}

/* Index at the start of a row (CSV "12,..." or JSON {"index":12,...}). */
static int row_index(const char *s, size_t *out)
{
	if (strncmp(s, "{\"index\":", 9) == 0)
		s += 9;
	char *end;
	errno = 0;
	unsigned long long v = strtoull(s, &end, 10);
	if (end == s || errno || (*end != ',' && *end != '}'))
		return -1;
	*out = (size_t)v;
	return 0;
}

static int parse_csv(part *p)
{
	size_t i = 0;
	while (i < p->nlines && p->line[i][0] == '#') {
		if (strncmp(p->line[i], "# points: ", 10) == 0)
			p->points = (size_t)strtoull(p->line[i] + 10, NULL, 10);
		i++;
	}
	if (i == p->nlines || strncmp(p->line[i], "index,", 6) != 0)
		return not_sweep(p, "no column header after the # lines");
	p->nheader = i + 1;
	p->first_row = i + 1;
	size_t end = p->nlines;
	while (end > p->first_row && p->line[end - 1][0] == '\0')
		end--;
	p->nrows = end - p->first_row;
	return 0;
}

static int parse_json(part *p)
{
	size_t i = 0;
	while (i < p->nlines && strcmp(p->line[i], BS_SWEEP_JSON_ROWS) != 0 &&
	       strcmp(p->line[i], BS_SWEEP_JSON_NO_ROWS) != 0) {
		const char *s = strstr(p->line[i], "\"points\": ");
		if (s && strncmp(p->line[i], "    \"points\"", 12) == 0)
			p->points = (size_t)strtoull(s + 10, NULL, 10);
		i++;
	}
	if (i == p->nlines)
		return not_sweep(p, "no \"rows\" array");
	p->nheader = i + 1;
	p->first_row = i + 1;
	int empty = strcmp(p->line[i], BS_SWEEP_JSON_NO_ROWS) == 0;
	size_t k = p->first_row;
	if (!empty) {
		while (k < p->nlines && strcmp(p->line[k], "  ]") != 0)
			k++;
		if (k == p->nlines)
			return not_sweep(p, "the \"rows\" array does not end");
	}
	p->nrows = k - p->first_row;
	size_t tail = empty ? k : k + 1;
	if (tail >= p->nlines || strcmp(p->line[tail], "}") != 0)
		return not_sweep(p, "unexpected text after the rows");
	/* Rows are "    {...}," or "    {...}": keep the object only. */
	for (size_t r = p->first_row; r < p->first_row + p->nrows; r++) {
		char *s = p->line[r];
		while (*s == ' ')
			s++;
		size_t len = strlen(s);
		if (len && s[len - 1] == ',')
			s[--len] = '\0';
		if (s[0] != '{' || !len || s[len - 1] != '}')
			return not_sweep(p, "a row is not one object on one line");
		p->line[r] = s;
	}
	return 0;
}

static int load_part(part *p, const char *path)
{
	memset(p, 0, sizeof *p);
	p->path = path;
	if (read_lines(p))
		return -1;
	if (p->nlines && strncmp(p->line[0], "# bearingsim ", 13) == 0 &&
	    strstr(p->line[0], " sweep")) {
		p->type = PART_CSV;
		if (parse_csv(p))
			return -1;
	} else if (p->nlines > 1 && strcmp(p->line[0], "{") == 0 &&
		   strncmp(p->line[1], "  \"version\": ", 13) == 0) {
		p->type = PART_JSON;
		if (parse_json(p))
			return -1;
	} else {
		return not_sweep(p, "it starts neither with \"# bearingsim ... sweep\" nor with "
				    "a sweep JSON object");
	}
	for (size_t r = p->first_row; r < p->first_row + p->nrows; r++) {
		size_t idx;
		if (row_index(p->line[r], &idx) || idx >= p->points) {
			fprintf(stderr, "bearingsim merge: %s:%zu: not a row of a %zu-point grid\n",
				p->path, r + 1, p->points);
			return -1;
		}
	}
	return 0;
}

static int is_shard_line(const part *p, const char *s)
{
	if (p->type == PART_CSV)
		return strncmp(s, BS_SWEEP_CSV_SHARD, strlen(BS_SWEEP_CSV_SHARD)) == 0;
	while (*s == ' ')
		s++;
	return strncmp(s, BS_SWEEP_JSON_SHARD, strlen(BS_SWEEP_JSON_SHARD)) == 0;
}

/* What a differing header line means, for the message. */
static const char *difference(const part *p, size_t i)
{
	const char *s = p->line[i];
	if (p->type == PART_CSV) {
		if (strncmp(s, "# bearingsim", 12) == 0)
			return "they were made by different bearingsim versions";
		if (strncmp(s, "# vary:", 7) == 0 || strncmp(s, "# points:", 9) == 0)
			return "they are parts of different grids (--vary)";
		if (strncmp(s, "# set:", 6) == 0)
			return "they were run with different scenarios (FILE, --preset, --set)";
		if (strncmp(s, "# ensemble:", 11) == 0)
			return "they were run with different --ensemble sizes";
		if (s[0] == '#')
			return "their headers differ";
		return "their columns differ (another version or --ensemble)";
	}
	/* JSON: name the enclosing member at indentation 2 or 4. */
	if (strstr(s, "\"version\""))
		return "they were made by different bearingsim versions";
	for (size_t k = i + 1; k-- > 0;) {
		const char *t = p->line[k];
		if (strncmp(t, "    \"vary\"", 10) == 0 || strncmp(t, "    \"points\"", 12) == 0)
			return "they are parts of different grids (--vary)";
		if (strncmp(t, "    \"set\"", 9) == 0 || strncmp(t, "  \"scenario\"", 12) == 0)
			return "they were run with different scenarios (FILE, --preset, --set)";
		if (strncmp(t, "    \"ensemble\"", 14) == 0)
			return "they were run with different --ensemble sizes";
		if (strncmp(t, "  \"", 3) == 0)
			break;
	}
	return "their headers differ";
}

/* Reject b unless it belongs with a. */
static int check_match(const part *a, const part *b)
{
	if (a->type != b->type) {
		fprintf(stderr, "bearingsim merge: %s is %s but %s is %s: merge parts of one kind\n",
			a->path, a->type == PART_CSV ? "CSV" : "JSON", b->path,
			b->type == PART_CSV ? "CSV" : "JSON");
		return -1;
	}
	size_t n = a->nheader < b->nheader ? a->nheader : b->nheader;
	size_t i = 0;
	for (; i < n; i++) {
		if (is_shard_line(a, a->line[i]) && is_shard_line(b, b->line[i]))
			continue;
		if (strcmp(a->line[i], b->line[i]) != 0)
			break;
	}
	if (i == n && a->nheader == b->nheader)
		return 0;
	const part *which = i < a->nheader ? a : b;
	fprintf(stderr, "bearingsim merge: %s and %s are not parts of one sweep: %s.\n"
			"  %s:%zu: %s\n  %s:%zu: %s\n",
		a->path, b->path, difference(which, i < which->nheader ? i : which->nheader - 1),
		a->path, i + 1, i < a->nheader ? a->line[i] : "(header ends)", b->path, i + 1,
		i < b->nheader ? b->line[i] : "(header ends)");
	return -1;
}

static int by_index(const void *x, const void *y)
{
	const row_ref *a = x, *b = y;
	return (a->index > b->index) - (a->index < b->index);
}

static void write_merged(FILE *fp, const part *h, const row_ref *rows, size_t n, int complete)
{
	for (size_t i = 0; i < h->nheader; i++) {
		const char *s = h->line[i];
		if (h->type == PART_CSV && is_shard_line(h, s)) {
			fprintf(fp, "%s%s\n", BS_SWEEP_CSV_SHARD, complete ? "1/1" : "partial");
		} else if (h->type == PART_JSON && is_shard_line(h, s)) {
			int indent = (int)(strchr(s, '"') - s);
			fprintf(fp, "%*s%s\"%s\"%s\n", indent, "", BS_SWEEP_JSON_SHARD,
				complete ? "1/1" : "partial", s[strlen(s) - 1] == ',' ? "," : "");
		} else if (h->type == PART_JSON && i + 1 == h->nheader) {
			fprintf(fp, "%s\n", n ? BS_SWEEP_JSON_ROWS : BS_SWEEP_JSON_NO_ROWS);
		} else {
			fprintf(fp, "%s\n", s);
		}
	}
	for (size_t r = 0; r < n; r++) {
		if (h->type == PART_CSV)
			fprintf(fp, "%s\n", rows[r].text);
		else
			fprintf(fp, "    %s%s\n", rows[r].text, r + 1 < n ? "," : "");
	}
	if (h->type == PART_JSON)
		fputs(n ? "  ]\n}\n" : "}\n", fp);
}

int bs_cmd_merge(int argc, char **argv)
{
	const char *output = NULL;
	int partial = 0, nparts = 0;
	const char **paths = calloc((size_t)argc + 1, sizeof *paths);
	if (!paths)
		return BS_EXIT_FAIL;
	for (int i = 1; i < argc; i++) {
		const char *a = argv[i];
		if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
			usage(stdout);
			free(paths);
			return BS_EXIT_OK;
		} else if ((strcmp(a, "-o") == 0 || strcmp(a, "--output") == 0) && i + 1 < argc) {
			output = argv[++i];
		} else if (strncmp(a, "--output=", 9) == 0) {
			output = a + 9;
		} else if (strcmp(a, "--partial") == 0) {
			partial = 1;
		} else if (a[0] == '-' && a[1]) {
			fprintf(stderr, "bearingsim merge: unknown or incomplete option \"%s\"\n", a);
			usage(stderr);
			free(paths);
			return BS_EXIT_USAGE;
		} else {
			paths[nparts++] = a;
		}
	}
	if (nparts == 0) {
		usage(stderr);
		free(paths);
		return BS_EXIT_USAGE;
	}

	int rc = BS_EXIT_USAGE;
	part *parts = calloc((size_t)nparts, sizeof *parts);
	row_ref *rows = NULL;
	size_t nrows = 0;
	if (!parts)
		goto out;
	for (int k = 0; k < nparts; k++) {
		if (load_part(&parts[k], paths[k]))
			goto out;
		if (k && check_match(&parts[0], &parts[k]))
			goto out;
		nrows += parts[k].nrows;
	}
	rows = malloc((nrows ? nrows : 1) * sizeof *rows);
	if (!rows)
		goto out;
	size_t m = 0;
	for (int k = 0; k < nparts; k++)
		for (size_t r = 0; r < parts[k].nrows; r++) {
			row_ref *rr = &rows[m++];
			rr->text = parts[k].line[parts[k].first_row + r];
			rr->part = k;
			row_index(rr->text, &rr->index);
		}
	qsort(rows, nrows, sizeof *rows, by_index);
	for (size_t r = 1; r < nrows; r++) {
		if (rows[r].index == rows[r - 1].index) {
			fprintf(stderr, "bearingsim merge: point %zu is in both %s and %s (the same "
					"shard twice?)\n", rows[r].index, paths[rows[r - 1].part],
				paths[rows[r].part]);
			goto out;
		}
	}
	size_t points = parts[0].points;
	if (nrows < points) {
		size_t first = 0;
		while (first < nrows && rows[first].index == first)
			first++;
		fprintf(stderr, "bearingsim merge: %s%zu of %zu points are missing (the first is "
				"point %zu): a shard was not run, not given or interrupted%s\n",
			partial ? "warning: " : "", points - nrows, points, first,
			partial ? "" : "; --partial writes the rest anyway");
		if (!partial)
			goto out;
	}

	if (output) {
		bs_atomic_file af;
		bs_error err;
		if (bs_atomic_open(&af, output, &err)) {
			fprintf(stderr, "bearingsim merge: -o %s\n", err.msg);
			goto out;
		}
		write_merged(af.fp, &parts[0], rows, nrows, nrows == points);
		if (bs_atomic_commit(&af, &err)) {
			fprintf(stderr, "bearingsim merge: -o %s\n", err.msg);
			goto out;
		}
	} else {
		write_merged(stdout, &parts[0], rows, nrows, nrows == points);
		if (fflush(stdout) != 0) {
			rc = BS_EXIT_FAIL;
			goto out;
		}
	}
	rc = BS_EXIT_OK;
out:
	for (int k = 0; parts && k < nparts; k++)
		part_free(&parts[k]);
	free(parts);
	free(rows);
	free(paths);
	return rc;
}
