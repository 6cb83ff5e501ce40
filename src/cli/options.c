/* options.c - "--name VALUE" / "--name=VALUE" and whole-number values. */
#include "cli/options.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int bs_cli_opt_value(const char *cmd, const char *name, int argc, char **argv, int *i,
		     const char **value)
{
	const char *a = argv[*i];
	size_t len = strlen(name);
	if (strncmp(a, name, len) != 0)
		return 0;
	if (a[len] == '=') {
		*value = a + len + 1;
		return 1;
	}
	if (a[len] != '\0')
		return 0;
	if (*i + 1 >= argc) {
		fprintf(stderr, "bearingsim%s%s: %s needs a value\n", *cmd ? " " : "", cmd, name);
		return -1;
	}
	*value = argv[++*i];
	return 1;
}

int bs_cli_parse_int(const char *cmd, const char *opt, const char *text, int lo, int hi,
		     int *out)
{
	char *end;
	errno = 0;
	long v = strtol(text, &end, 10);
	if (end == text || *end || errno || v < lo || v > hi) {
		fprintf(stderr, "bearingsim %s: %s %s: give a whole number from %d to %d\n", cmd,
			opt, text, lo, hi);
		return -1;
	}
	*out = (int)v;
	return 0;
}
