/*
 * tui_driver.h - the glue between the state and the worker, shared by the
 * terminal loop and the batch mode so that both run the same logic:
 * submit what the handlers asked for, collect what the worker finished,
 * and keep the teaching-mode table filled in the background.
 */
#ifndef BS_TUI_DRIVER_H
#define BS_TUI_DRIVER_H

#include "tui/tui_state.h"
#include "tui/tui_worker.h"

/*
 * Act on st->want_run / st->want_cancel; when the worker is idle in
 * teaching mode, start the next missing step.  Call after every key.
 */
void tui_drive_submit(tui_state *st, tui_worker *w);

/*
 * Take every finished job into st and refresh the progress.  Returns the
 * regions that changed (also ORed into st->dirty).
 */
unsigned tui_drive_collect(tui_state *st, tui_worker *w);

/*
 * Carry out an export the handlers asked for (st->want_export), after the
 * "exporting" status has been drawn.  Returns the regions to redraw.
 */
unsigned tui_drive_export(tui_state *st);

/*
 * Batch and bench: submit, then wait until the worker is idle and every
 * result is taken (at most timeout_s seconds).  Returns 0, or -1 on
 * timeout.
 */
int tui_drive_settle(tui_state *st, tui_worker *w, double timeout_s);

#endif /* BS_TUI_DRIVER_H */
