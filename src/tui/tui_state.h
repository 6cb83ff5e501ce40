/*
 * tui_state.h - everything the workbench shows, as plain data.
 *
 * Key handlers (tui_keys.h) change a tui_state and return what must be
 * redrawn; the draw functions (tui_draw.h) only read it; the loop
 * (tui_app.h, or tui_batch.h without a terminal) moves runs between the
 * state and the worker.  Nothing here touches curses, so tests build a
 * state, press keys and look at the fields.
 */
#ifndef BS_TUI_STATE_H
#define BS_TUI_STATE_H

#include "bearingsim/run.h"
#include "tui/tui_form.h"
#include "tui/tui_line.h"
#include "tui/tui_teach.h"
#include "tui/tui_worker.h"

/* Regions of the screen, for "redraw only what changed". */
enum tui_dirty {
	TUI_DIRTY_TABS     = 1 << 0,
	TUI_DIRTY_FORM     = 1 << 1,
	TUI_DIRTY_READOUTS = 1 << 2,
	TUI_DIRTY_PLOT     = 1 << 3,
	TUI_DIRTY_HELPLINE = 1 << 4,
	TUI_DIRTY_STATUS   = 1 << 5,
	TUI_DIRTY_OVERLAY  = 1 << 6,
	TUI_DIRTY_ALL      = (1 << 7) - 1
};

typedef enum tui_mode {
	TUI_MODE_NORMAL = 0,
	TUI_MODE_EDIT,        /* typing a field value */
	TUI_MODE_PROMPT,      /* typing a path (save, export, load) */
	TUI_MODE_MENU,        /* choosing a preset or file to load */
	TUI_MODE_HELP,        /* the ? overlay */
	TUI_MODE_COUNT
} tui_mode;

typedef enum tui_prompt {
	TUI_PROMPT_SAVE = 0,
	TUI_PROMPT_SAVE_CONFIRM, /* the file exists: y to replace it */
	TUI_PROMPT_QUIT_CONFIRM, /* unsaved edits: y to quit anyway */
	TUI_PROMPT_EXPORT,
	TUI_PROMPT_EXPORT_CONFIRM, /* the case's files exist there: y to replace them */
	TUI_PROMPT_LOAD,
	TUI_PROMPT_MEASURE       /* a measured signal: "PATH [FS]" */
} tui_prompt;

typedef enum tui_view {
	TUI_VIEW_WAVES = 0,   /* y and ÿ stacked */
	TUI_VIEW_Y,
	TUI_VIEW_ACC,
	TUI_VIEW_ORBIT,
	TUI_VIEW_ENVELOPE,
	TUI_VIEW_SPECTRUM,    /* displacement spectrum */
	TUI_VIEW_MEASURED,    /* a measurement's envelope above the run's (tui_measure.h) */
	TUI_VIEW_COUNT
} tui_view;

/* What the help overlay shows. */
enum tui_overlay {
	TUI_OVERLAY_KEYS = 0,  /* ?: the key table */
	TUI_OVERLAY_CAVEATS,   /* w: every caveat of the verdict */
	TUI_OVERLAY_DETAIL     /* i: the help line in full */
};

#define TUI_MENU_MAX 64
#define TUI_PATH_MAX 1024

typedef struct tui_menu_item {
	char label[96];
	char path[TUI_PATH_MAX];  /* preset name or file; "" = "type a path" */
	int is_preset;
} tui_menu_item;

typedef struct tui_state {
	bs_scenario sc;           /* what the form shows; always valid */
	char file[TUI_PATH_MAX];  /* scenario file last loaded or saved, "" none */
	char preset[96];          /* preset last opened (then file is ""), "" none */
	char *kept;               /* groups kept from file for saving, owned, or NULL
				   * (config/scenario_save.h) */
	bs_scenario clean;        /* sc as last opened or saved: edits are unsaved
				   * while the two differ */
	int utf8;                 /* UTF-8 locale: µm, ÿ, braille */
	int braille;              /* draw plots with braille dots */
	int ascii_hint;           /* 1: ASCII because the locale is not UTF-8, and
				   * the status line has not said so yet */

	int panel;                /* tui_form_panels() index */
	int row[TUI_PANEL_MAX];   /* selected row of each panel */
	int top[TUI_PANEL_MAX];   /* first visible row (scrolling) */

	tui_mode mode;
	tui_line line;            /* edit / prompt text */
	int prompt;               /* tui_prompt */
	char edit_error[BS_ERROR_MSG_MAX]; /* "" while the typed value is valid */
	char pending_save[TUI_PATH_MAX];   /* path awaiting overwrite confirmation */
	tui_menu_item menu[TUI_MENU_MAX];
	int menu_n, menu_sel;
	int help_top;             /* first line of the help overlay shown */
	int help_caveats;         /* what the overlay lists: enum tui_overlay */

	int view;                 /* tui_view */
	int teach;                /* 1 in teaching mode */
	int autorun;              /* 1: every accepted edit starts a run */
	int zoom;                 /* 1: waveforms show the last few ball passes */
	double cursor_hz;         /* frequency cursor of the spectrum views, Hz; 0 = off */
	int want_export;          /* export into export_dir once the screen shows it:
				   * 1 asks before replacing files, 2 replaces */
	int ensemble;             /* ensemble members after each run; 0 = off */

	/* The last ensemble summary, valid for the scenario it was run on. */
	int have_ens;
	bs_scenario ens_sc;
	int ens_members, ens_sensitive;
	bs_ensemble_verdict ens_verdict; /* what the caveats take from it */
	bs_ensemble_stat ens_stat[TUI_ENS_METRICS];
	char ens_worst[32];       /* metric that decides the verdict */
	double ens_worst_spread;

	bs_result *current;       /* last run of sc (or of an earlier sc); owned */
	bs_scenario current_sc;   /* the scenario current was asked for: its
				   * result states auto values resolved */
	int stale;                /* 1 when sc changed since current was run */
	int have_baseline;        /* 1 once a run was pinned */
	bs_metrics baseline;      /* readouts of the pinned run */
	bs_result *pinned;        /* the pinned run itself (owned; may be current too),
				   * overlaid on the plots and exported beside it */
	char baseline_label[96];  /* what it was ("halfsine 0.5 mm") */
	/* Teaching mode keeps only the readouts of each step of both shapes
	 * (slots, tui_teach.h), with the scenario they belong to (valid while
	 * it matches the form's but for shape and length). */
	int teach_have[TUI_TEACH_SLOTS];
	bs_metrics teach_metrics[TUI_TEACH_SLOTS];
	bs_caveats teach_caveats[TUI_TEACH_SLOTS];
	bs_scenario teach_sc[TUI_TEACH_SLOTS];
	int teach_job;            /* slot being computed in the background, or -1 */
	bs_scenario teach_from;   /* the form's scenario when teaching began: its
				   * defect shape and length come back at the end */

	int want_run;             /* a run of sc was asked for (loop submits it) */
	int want_cancel;          /* the running job should stop */
	int running;              /* a job of ours is with the worker */
	unsigned job_id;          /* id of the newest submitted job of sc */
	double progress;          /* 0..1 of the running job */
	double last_wall;         /* submit-to-result time of the last run, s */

	struct bs_measured *measured; /* loaded with m, or NULL; owned */
	char measured_name[TUI_PATH_MAX]; /* as typed: "PATH [FS]" */

	char export_dir[TUI_PATH_MAX];
	char status[512];         /* message on the status line */
	int status_warn;          /* 1: show it as a warning */
	unsigned dirty;           /* enum tui_dirty */
	int quit;
} tui_state;

/* What the status line says when the locale is not UTF-8. */
#define TUI_ASCII_HINT "ASCII: no UTF-8 locale (LANG=C.UTF-8 gives braille)"

/* Defaults: sc, Defect panel, waveform view, auto-run off, everything dirty. */
void tui_state_init(tui_state *st, const bs_scenario *sc, int utf8);

/* Free all results and the kept groups. */
void tui_state_done(tui_state *st);

/*
 * Record where the scenario now in st->sc came from: a file (kept: its
 * foreign groups, ownership passes to st, may be NULL) or a preset (file
 * NULL or "").  Marks the scenario as saved.
 */
void tui_state_set_origin(tui_state *st, const char *file, const char *preset, char *kept);

/* Forget the pinned baseline (and free its run unless it is current). */
void tui_state_unpin(tui_state *st);

/* 1 when the scenario has edits that were not saved. */
int tui_state_modified(const tui_state *st);

/* 1 while a y/n question is on the status line (replace a file, quit). */
int tui_state_asking(const tui_state *st);

/* The parameter selected in the form. */
const bs_param *tui_state_param(const tui_state *st);

/* Show a message on the status line (printf-style). */
void tui_state_status(tui_state *st, int warn, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));

/*
 * Replace the scenario after an accepted edit, load or teaching step:
 * marks the result stale and, with auto-run on, asks for a run.
 */
void tui_state_set_scenario(tui_state *st, const bs_scenario *sc);

/*
 * Take a finished job (ownership of r->result passes to st, or it is
 * freed when nobody needs it).  A run of the current scenario becomes
 * current; teaching steps go into the cache.  Returns the dirty regions.
 */
unsigned tui_state_take_result(tui_state *st, tui_job_result *r);

/* Readouts of teaching step i of the form's shape, or NULL. */
const bs_metrics *tui_state_teach_metrics(const tui_state *st, int i);

/* The verdict of teaching step i of the form's shape, or NULL. */
const bs_caveats *tui_state_teach_caveats(const tui_state *st, int i);

/* Readouts / verdict of teaching slot `slot` (either shape), or NULL. */
const bs_metrics *tui_state_teach_slot_metrics(const tui_state *st, int slot);
const bs_caveats *tui_state_teach_slot_caveats(const tui_state *st, int slot);

/* The teaching slot that still needs a run, or -1: the step on screen
 * first, then the form's shape, then the other shape. */
int tui_state_teach_missing(const tui_state *st);

/* 1 when the current result belongs to the scenario in the form. */
int tui_state_fresh(const tui_state *st);

#endif /* BS_TUI_STATE_H */
