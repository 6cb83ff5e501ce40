/*
 * tui_app.c - curses lifetime, signals and the event loop.
 *
 * The loop sleeps in poll(2) on the keyboard and the worker's pipe, so a
 * finished run is drawn the moment it arrives and an idle workbench uses
 * no CPU; while a run is going it wakes ten times a second for the
 * progress bar.
 */
#include "tui/tui_app.h"

#include <curses.h>
#include <errno.h>
#include <poll.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "config/theme.h"
#include "tui/tui_draw.h"
#include "tui/tui_driver.h"
#include "tui/tui_keys.h"

static volatile sig_atomic_t quit_signal;
static volatile sig_atomic_t curses_active;

static void on_quit(int sig)
{
	quit_signal = sig;
}

/* A crash must not leave the terminal in raw mode on the alternate screen. */
static void on_crash(int sig)
{
	if (curses_active)
		endwin();
	signal(sig, SIG_DFL);
	raise(sig);
}

static void install(void)
{
	struct sigaction sa;
	memset(&sa, 0, sizeof sa);
	sigemptyset(&sa.sa_mask);
	sa.sa_handler = on_quit;   /* no SA_RESTART: poll() returns at once */
	sigaction(SIGINT, &sa, NULL);
	sigaction(SIGTERM, &sa, NULL);
	sigaction(SIGHUP, &sa, NULL);
	sa.sa_handler = on_crash;
	sa.sa_flags = SA_RESETHAND;
	int crash[] = { SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT };
	for (size_t i = 0; i < sizeof crash / sizeof crash[0]; i++)
		sigaction(crash[i], &sa, NULL);
}

static void restore(void)
{
	struct sigaction sa;
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = SIG_DFL;
	int sigs[] = { SIGINT, SIGTERM, SIGHUP, SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT };
	for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++)
		sigaction(sigs[i], &sa, NULL);
}

int tui_app_run(tui_state *st, const tui_app_opts *opts)
{
	if (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO)) {
		fprintf(stderr, "bearingsim tui: needs a terminal (use --batch SCRIPT to script it)\n");
		return 1;
	}
	bs_theme theme;
	bs_error err;
	if (bs_theme_load(opts->theme, &theme, &err)) {
		fprintf(stderr, "bearingsim tui: theme: %s\n", err.msg);
		return 1;
	}
	const char *nc = getenv("NO_COLOR");
	int want_color = !(nc && nc[0]);

	tui_worker *w = tui_worker_new(&err);
	if (!w) {
		fprintf(stderr, "bearingsim tui: %s\n", err.msg);
		return 1;
	}
	if (!initscr()) {
		tui_worker_free(w);
		fprintf(stderr, "bearingsim tui: cannot initialise the terminal\n");
		return 1;
	}
	curses_active = 1;
	install();
	cbreak();
	noecho();
	nonl();
	keypad(stdscr, TRUE);
	nodelay(stdscr, TRUE);
	curs_set(0);
	set_escdelay(25);
	if (opts->ascii)
		st->braille = st->utf8 = 0;

	tui_screen scr;
	tui_screen_init(&scr, &theme, want_color, st->braille, st->utf8);
	if (opts->run_at_start)
		st->want_run = 1;
	st->dirty = TUI_DIRTY_ALL;

	while (!st->quit && !quit_signal) {
		/* Collect first: a finished job may let the next one start now. */
		tui_drive_collect(st, w);
		tui_drive_submit(st, w);
		tui_screen_draw(&scr, st);
		if (tui_drive_export(st)) {
			tui_screen_draw(&scr, st);
			continue;
		}

		struct pollfd fds[2] = { { STDIN_FILENO, POLLIN, 0 },
					 { tui_worker_fd(w), POLLIN, 0 } };
		int timeout = st->running || st->teach_job >= 0 ? 100 : 1000;
		if (poll(fds, 2, timeout) < 0 && errno != EINTR)
			break;
		int ch;
		while (!st->quit && (ch = getch()) != ERR) {
			if (ch == KEY_RESIZE) {
				tui_screen_resize(&scr, st);
				continue;
			}
			if (scr.too_small && ch != 'q' && ch != TUI_CTRL('c'))
				continue;
			tui_handle_key(st, ch);
			if (ch == TUI_CTRL('l'))
				clearok(curscr, TRUE);
			tui_drive_submit(st, w);
		}
	}

	tui_worker_free(w);
	tui_screen_done(&scr);
	endwin();
	curses_active = 0;
	restore();
	return 0;
}
