/* tui_state.c - the workbench's state and the results it owns. */
#include "tui/tui_state.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tui/tui_measure.h"

static void free_result(bs_result **r)
{
	if (*r) {
		bs_result_done(*r);
		free(*r);
		*r = NULL;
	}
}

/* Drop the current result, unless it is also the pinned baseline. */
static void drop_current(tui_state *st)
{
	if (st->current == st->pinned)
		st->current = NULL;
	else
		free_result(&st->current);
}

void tui_state_unpin(tui_state *st)
{
	if (st->pinned != st->current)
		free_result(&st->pinned);
	st->pinned = NULL;
	st->have_baseline = 0;
}

void tui_state_init(tui_state *st, const bs_scenario *sc, int utf8)
{
	memset(st, 0, sizeof *st);
	st->sc = *sc;
	st->clean = *sc;
	st->utf8 = utf8;
	st->braille = utf8;
	st->ascii_hint = !utf8;
	if (!utf8)
		tui_state_status(st, 0, "%s", TUI_ASCII_HINT);
	int row = 0;
	int panel = tui_form_locate("defect.shape", &row);
	st->panel = panel >= 0 ? panel : 0;
	st->view = TUI_VIEW_WAVES;
	st->teach_job = -1;
	snprintf(st->export_dir, sizeof st->export_dir, "bearingsim-export");
	st->dirty = TUI_DIRTY_ALL;
}

void tui_state_done(tui_state *st)
{
	tui_state_unpin(st);
	free_result(&st->current);
	tui_measure_free(st);
	free(st->kept);
	st->kept = NULL;
}

void tui_state_set_origin(tui_state *st, const char *file, const char *preset, char *kept)
{
	if (file != st->file)
		snprintf(st->file, sizeof st->file, "%s", file ? file : "");
	if (preset != st->preset)
		snprintf(st->preset, sizeof st->preset, "%s", preset ? preset : "");
	if (st->file[0])
		st->preset[0] = '\0';
	if (kept != st->kept)
		free(st->kept);
	st->kept = kept;
	st->clean = st->sc;
	st->dirty |= TUI_DIRTY_TABS;
}

int tui_state_modified(const tui_state *st)
{
	return !tui_scenario_equal(&st->sc, &st->clean);
}

int tui_state_asking(const tui_state *st)
{
	return st->mode == TUI_MODE_PROMPT && (st->prompt == TUI_PROMPT_SAVE_CONFIRM ||
					       st->prompt == TUI_PROMPT_QUIT_CONFIRM ||
					       st->prompt == TUI_PROMPT_EXPORT_CONFIRM);
}

const bs_param *tui_state_param(const tui_state *st)
{
	int np;
	const tui_panel *pa = tui_form_panels(&np);
	const tui_panel *p = &pa[st->panel];
	if (!p->nrows)
		return NULL;
	int r = st->row[st->panel];
	return p->rows[r < p->nrows ? r : p->nrows - 1];
}

void tui_state_status(tui_state *st, int warn, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(st->status, sizeof st->status, fmt, ap);
	va_end(ap);
	st->status_warn = warn;
	st->dirty |= TUI_DIRTY_STATUS;
}

int tui_state_fresh(const tui_state *st)
{
	return st->current && !st->stale;
}

void tui_state_set_scenario(tui_state *st, const bs_scenario *sc)
{
	st->sc = *sc;
	st->stale = !st->current || !tui_scenario_equal(&st->current_sc, sc);
	if (!st->stale)
		return;
	if (st->autorun)
		st->want_run = 1;
	st->dirty |= TUI_DIRTY_FORM | TUI_DIRTY_READOUTS | TUI_DIRTY_STATUS | TUI_DIRTY_TABS |
		     TUI_DIRTY_PLOT;
}

/* 1 ok, 2 failed, 0 unknown: what is known of slot for the current scenario. */
static int teach_known(const tui_state *st, int slot)
{
	if (slot < 0 || slot >= TUI_TEACH_SLOTS || !st->teach_have[slot])
		return 0;
	bs_scenario want;
	tui_teach_slot_scenario(&st->sc, slot, &want);
	return tui_scenario_equal(&want, &st->teach_sc[slot]) ? st->teach_have[slot] : 0;
}

static int slot_of_step(const tui_state *st, int i)
{
	if (i < 0 || i >= TUI_TEACH_STEPS)
		return -1;
	return tui_teach_shape_index(&st->sc) * TUI_TEACH_STEPS + i;
}

const bs_metrics *tui_state_teach_slot_metrics(const tui_state *st, int slot)
{
	return teach_known(st, slot) == 1 ? &st->teach_metrics[slot] : NULL;
}

const bs_caveats *tui_state_teach_slot_caveats(const tui_state *st, int slot)
{
	return teach_known(st, slot) == 1 ? &st->teach_caveats[slot] : NULL;
}

const bs_metrics *tui_state_teach_metrics(const tui_state *st, int i)
{
	return tui_state_teach_slot_metrics(st, slot_of_step(st, i));
}

const bs_caveats *tui_state_teach_caveats(const tui_state *st, int i)
{
	return tui_state_teach_slot_caveats(st, slot_of_step(st, i));
}

int tui_state_teach_missing(const tui_state *st)
{
	int cur = slot_of_step(st, tui_teach_step_of(&st->sc));
	if (cur >= 0 && !teach_known(st, cur))
		return cur;
	int own = tui_teach_shape_index(&st->sc);
	for (int k = 0; k < TUI_TEACH_SHAPES; k++) {
		int shape = k == 0 ? own : 1 - own;
		for (int i = 0; i < TUI_TEACH_STEPS; i++)
			if (!teach_known(st, shape * TUI_TEACH_STEPS + i))
				return shape * TUI_TEACH_STEPS + i;
	}
	return -1;
}

/*
 * Remember the readouts of r if it is one of the teaching slots of asked,
 * the scenario it was run for (r's own states auto values resolved).
 */
static void teach_store(tui_state *st, const bs_scenario *asked, const bs_result *r)
{
	for (int slot = 0; slot < TUI_TEACH_SLOTS; slot++) {
		bs_scenario want;
		tui_teach_slot_scenario(asked, slot, &want);
		if (tui_scenario_equal(&want, asked)) {
			st->teach_have[slot] = 1;
			st->teach_metrics[slot] = r->metrics;
			st->teach_caveats[slot] = r->caveats;
			st->teach_sc[slot] = *asked;
			return;
		}
	}
}

unsigned tui_state_take_result(tui_state *st, tui_job_result *job)
{
	unsigned dirty = TUI_DIRTY_STATUS;
	int mine = job->id == st->job_id;
	if (job->ensemble) {
		if (mine) {
			st->running = 0;
			st->progress = 0;
		}
		if (job->rc) {
			if (mine)
				tui_state_status(st, 1, "ensemble %s: %s",
						 job->rc == BS_ERR_CANCELLED ? "cancelled" : "failed",
						 job->err.msg[0] ? job->err.msg : bs_strerror(job->rc));
			return dirty;
		}
		st->have_ens = 1;
		st->ens_sc = job->scenario;
		st->ens_members = job->members;
		st->ens_sensitive = job->sensitive;
		memcpy(st->ens_stat, job->stat, sizeof st->ens_stat);
		st->ens_verdict = job->verdict;
		snprintf(st->ens_worst, sizeof st->ens_worst, "%s", job->worst_key);
		st->ens_worst_spread = job->worst_spread;
		if (mine)
			tui_state_status(st, job->sensitive, "ensemble of %d runs: %s", job->members,
					 job->sensitive ? "SENSITIVE, single values mislead here"
							: "not sensitive");
		return dirty | TUI_DIRTY_READOUTS;
	}
	if (mine && !(job->rc == BS_OK && job->members > 1)) {
		st->running = 0;
		st->progress = 0;
	}
	if (job->tag >= 0 && job->tag == st->teach_job)
		st->teach_job = -1;
	if (job->rc) {
		if (job->tag >= 0 && job->tag < TUI_TEACH_SLOTS && job->rc != BS_ERR_CANCELLED) {
			st->teach_have[job->tag] = 2; /* do not retry a failing step */
			st->teach_sc[job->tag] = job->scenario;
		}
		if (mine)
			tui_state_status(st, 1, "run %s: %s",
					 job->rc == BS_ERR_CANCELLED ? "cancelled" : "failed",
					 job->err.msg[0] ? job->err.msg : bs_strerror(job->rc));
		tui_job_result_done(job);
		return dirty;
	}
	bs_result *r = job->result;
	job->result = NULL;
	teach_store(st, &job->scenario, r);
	if (st->teach)
		dirty |= TUI_DIRTY_FORM | TUI_DIRTY_HELPLINE;
	if (mine || tui_scenario_equal(&job->scenario, &st->sc)) {
		drop_current(st);
		st->current = r;
		st->current_sc = job->scenario;
		st->stale = !tui_scenario_equal(&job->scenario, &st->sc);
		st->last_wall = job->wall_seconds;
		if (mine) {
			if (st->ascii_hint) /* said once, beside the first result */
				tui_state_status(st, 0, "run done in %.0f ms; %s",
						 job->wall_seconds * 1e3, TUI_ASCII_HINT);
			else
				tui_state_status(st, 0, "run done in %.0f ms (%.0f ms CPU)%s%s",
						 job->wall_seconds * 1e3, r->cpu_seconds * 1e3,
						 st->stale ? "; settings changed since: r to run them"
							   : "",
						 job->members > 1 ? "; ensemble running" : "");
			st->ascii_hint = 0;
		}
		dirty |= TUI_DIRTY_READOUTS | TUI_DIRTY_PLOT | TUI_DIRTY_TABS;
	} else {
		free_result(&r);
	}
	return dirty;
}
