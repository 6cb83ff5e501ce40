/* signals.c - interrupt flag for cancellable runs. */
#include "cli/signals.h"

#include <signal.h>
#include <string.h>
#include <unistd.h>

atomic_int bs_interrupted;

static void on_signal(int sig)
{
	if (atomic_exchange(&bs_interrupted, 1)) {
		signal(sig, SIG_DFL);
		raise(sig);
	}
}

void bs_signals_install(void)
{
	struct sigaction sa;
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_signal;
	sigemptyset(&sa.sa_mask);
	sigaction(SIGINT, &sa, NULL);
	sigaction(SIGTERM, &sa, NULL);
}
