/*
 * figure_help.h - the help texts of the figure options that run, sweep,
 * analyze and plot share, written once so that the commands describe
 * --theme and --format alike.  (Each command's --figures says which figures
 * it writes.)
 */
#ifndef BS_FIGURE_HELP_H
#define BS_FIGURE_HELP_H

#define BS_CLI_THEME_HELP \
	"figure theme: light (default; print when NO_COLOR is set),\n" \
	"dark, print, or a path to a theme file"

#define BS_CLI_FORMAT_HELP "figure formats, png,pdf,svg (default png)"

#endif /* BS_FIGURE_HELP_H */
