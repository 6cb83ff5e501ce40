/* options.h - the option-value conventions every subcommand shares. */
#ifndef BS_OPTIONS_H
#define BS_OPTIONS_H

/*
 * argv[*i] as "NAME VALUE" or "NAME=VALUE": returns 1 with *value set and
 * *i left on the last argument used (the caller's loop steps past it); 0
 * when argv[*i] is something else; -1 when the value is missing, after
 * printing "bearingsim CMD: NAME needs a value" (CMD may be "").
 */
int bs_cli_opt_value(const char *cmd, const char *name, int argc, char **argv, int *i,
		     const char **value);

/*
 * text as a whole number in [lo, hi] into *out: 0, or -1 after printing
 * "bearingsim CMD: OPT TEXT: give a whole number from LO to HI".
 */
int bs_cli_parse_int(const char *cmd, const char *opt, const char *text, int lo, int hi,
		     int *out);

#endif /* BS_OPTIONS_H */
