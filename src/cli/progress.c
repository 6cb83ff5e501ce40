/* progress.c - progress bar on a terminal's stderr. */
#include "cli/progress.h"

#include <time.h>
#include <unistd.h>

double bs_wall_seconds(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void bs_progress_init(bs_progress *p, const char *label, int quiet)
{
	p->enabled = !quiet && isatty(STDERR_FILENO);
	p->label = label;
	p->start = bs_wall_seconds();
	p->last_percent = -1;
}

void bs_progress_update(bs_progress *p, double done, double total)
{
	if (!p->enabled)
		return;
	double frac = total > 0 ? done / total : done;
	int percent = (int)(100 * frac);
	if (percent == p->last_percent)
		return;
	p->last_percent = percent;
	double elapsed = bs_wall_seconds() - p->start;
	int width = 30, fill = (int)(width * frac);
	fprintf(stderr, "\r%s [", p->label);
	for (int i = 0; i < width; i++)
		fputc(i < fill ? '#' : '.', stderr);
	fprintf(stderr, "] %3d%%", percent);
	if (total > 0)
		fprintf(stderr, " %.0f/%.0f, %.1f/s", done, total, elapsed > 0 ? done / elapsed : 0);
	if (frac > 0.01)
		fprintf(stderr, ", %.0f s left", elapsed * (1 - frac) / frac);
	fputs("\033[K", stderr);
	fflush(stderr);
}

void bs_progress_done(bs_progress *p)
{
	if (p->enabled)
		fputs("\r\033[K", stderr);
}

void bs_progress_hook(void *user, double fraction)
{
	bs_progress_update(user, fraction, 0);
}
