/*
 * signals.h - Ctrl-C as a polite request: the first SIGINT/SIGTERM sets a
 * flag that long computations poll (bs_run_hooks.cancel); a second one ends
 * the process at once.
 */
#ifndef BS_SIGNALS_H
#define BS_SIGNALS_H

#include <stdatomic.h>

/* The flag; non-zero once an interrupt arrived. */
extern atomic_int bs_interrupted;

/* Install the handlers (idempotent). */
void bs_signals_install(void);

#endif /* BS_SIGNALS_H */
