/*
 * progress.h - a one-line progress bar on stderr, only when stderr is a
 * terminal (pipes and CI logs stay clean).
 */
#ifndef BS_PROGRESS_H
#define BS_PROGRESS_H

#include <stdio.h>

typedef struct bs_progress {
	int enabled;       /* 0 when stderr is not a terminal or --quiet */
	const char *label;
	double start;      /* wall clock, s */
	int last_percent;
} bs_progress;

/* Prepare a bar; quiet forces it off. */
void bs_progress_init(bs_progress *p, const char *label, int quiet);

/* Show done/total (fraction when total == 0) with rate and time left. */
void bs_progress_update(bs_progress *p, double done, double total);

/* Erase the bar. */
void bs_progress_done(bs_progress *p);

/* Hook for bs_run_hooks.progress (user = bs_progress*). */
void bs_progress_hook(void *user, double fraction);

/* Wall-clock seconds (monotonic). */
double bs_wall_seconds(void);

#endif /* BS_PROGRESS_H */
