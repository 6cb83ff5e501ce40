/*
 * test_tui_keys.c - the workbench without a terminal: key handlers change
 * the state as the help says, edits are validated as typed, +/- respect
 * the table's steps, the form covers the whole parameter table, results
 * land where they belong, and the worker supersedes old jobs.
 */
#include "bs_test.h"
#include "bs_tui_test.h"

#include <curses.h>
#include <stdlib.h>
#include <string.h>

#include "tui/tui_driver.h"
#include "tui/tui_keys.h"
#include "tui/tui_text.h"
#include "tui/tui_view.h"

static tui_state st;

static int setup(void **state)
{
	(void)state;
	bs_tui_init(&st);
	return 0;
}

static int teardown(void **state)
{
	(void)state;
	tui_state_done(&st);
	return 0;
}

static void keys(const char *s)
{
	bs_tui_type(&st, s);
}

static void select_key(const char *key)
{
	bs_tui_select(&st, key);
}

static double value(const char *key)
{
	return bs_param_get(&st.sc, bs_param_find(key));
}

static void form_covers_table(void **state)
{
	(void)state;
	size_t n;
	const bs_param *p = bs_params(&n);
	int np;
	const tui_panel *pa = tui_form_panels(&np);
	assert_true(np >= 4);
	for (size_t i = 0; i < n; i++) {
		int seen = 0;
		for (int k = 0; k < np; k++)
			for (int r = 0; r < pa[k].nrows; r++)
				seen += pa[k].rows[r] == &p[i];
		assert_int_equal(seen, 1);
	}
	char l[64];
	tui_form_label(bs_param_find("defect.length_mm"), l, sizeof l);
	assert_string_equal(l, "length");
	tui_form_label(bs_param_find("bearing.damping_ns_per_m"), l, sizeof l);
	assert_string_equal(l, "damping");
	tui_form_label(bs_param_find("bearing.outer_race_diameter_mm"), l, sizeof l);
	assert_string_equal(l, "outer race diameter");
}

static void starts_on_defect_panel(void **state)
{
	(void)state;
	assert_string_equal(tui_state_param(&st)->key, "defect.shape");
	assert_int_equal(st.mode, TUI_MODE_NORMAL);
	assert_int_equal(st.autorun, 0);
}

static void navigation_wraps(void **state)
{
	(void)state;
	int np;
	const tui_panel *pa = tui_form_panels(&np);
	int panel = st.panel;
	unsigned f = tui_handle_key(&st, KEY_UP);
	assert_true(f & TUI_KEY_HANDLED);
	assert_true(f & TUI_DIRTY_FORM);
	assert_false(f & TUI_DIRTY_PLOT); /* moving the selection redraws no plot */
	assert_int_equal(st.row[panel], pa[panel].nrows - 1);
	tui_handle_key(&st, KEY_DOWN);
	assert_int_equal(st.row[panel], 0);
	for (int i = 0; i < np; i++)
		tui_handle_key(&st, '\t');
	assert_int_equal(st.panel, panel);
	tui_handle_key(&st, KEY_BTAB);
	assert_int_equal(st.panel, (panel + np - 1) % np);
	tui_handle_key(&st, KEY_RIGHT);
	assert_int_equal(st.panel, panel);
}

static void typing_validates_and_commits(void **state)
{
	(void)state;
	select_key("defect.length_mm");
	keys("1");
	assert_int_equal(st.mode, TUI_MODE_EDIT);
	assert_string_equal(st.edit_error, "");
	keys("00");  /* 100 mm: outside the table's range */
	assert_non_null(strstr(st.edit_error, "out of range"));
	tui_form_line hl;
	tui_view_helpline(&st, 200, &hl, 1);
	assert_int_equal(hl.line.role, TUI_ROLE_WARN);
	assert_non_null(strstr(hl.line.text, "defect.length_mm"));
	tui_handle_key(&st, '\n');  /* refused: still editing, value unchanged */
	assert_int_equal(st.mode, TUI_MODE_EDIT);
	assert_rel(value("defect.length_mm"), 0.5, 1e-12);
	tui_handle_key(&st, KEY_BACKSPACE);
	tui_handle_key(&st, KEY_BACKSPACE);
	keys(".0");
	assert_string_equal(st.line.text, "1.0");
	assert_string_equal(st.edit_error, "");
	unsigned f = tui_handle_key(&st, '\r');
	assert_true(f & TUI_DIRTY_READOUTS);
	assert_int_equal(st.mode, TUI_MODE_NORMAL);
	assert_rel(value("defect.length_mm"), 1.0, 1e-12);
	assert_false(st.want_run); /* auto-run is off */
}

static void cross_check_refuses_length_over_ball(void **state)
{
	(void)state;
	select_key("defect.length_mm");
	keys("12");  /* in the table's range, but longer than Db = 11.5 mm */
	assert_true(st.edit_error[0] != '\0');
	tui_handle_key(&st, TUI_CTRL('g'));  /* Ctrl-G cancels as Esc does */
	assert_int_equal(st.mode, TUI_MODE_NORMAL);
	assert_rel(value("defect.length_mm"), 0.5, 1e-12);
	keys("3");
	tui_handle_key(&st, TUI_KEY_ESC);
	assert_int_equal(st.mode, TUI_MODE_NORMAL);
	assert_rel(value("defect.length_mm"), 0.5, 1e-12);
}

static void steps_follow_the_table(void **state)
{
	(void)state;
	select_key("defect.length_mm");
	keys("+");
	assert_rel(value("defect.length_mm"), 0.55, 1e-12);
	keys("--");
	assert_rel(value("defect.length_mm"), 0.45, 1e-12);

	select_key("solver.step_s");  /* LOG_STEP: multiply by 2 */
	double h = value("solver.step_s");
	keys("+");
	assert_rel(value("solver.step_s"), 2 * h, 1e-9);
	keys("-");
	assert_rel(value("solver.step_s"), h, 1e-9);

	select_key("defect.shape");  /* choices cycle, both ways */
	int shape = st.sc.defect.shape;
	keys("+++");
	assert_int_equal(st.sc.defect.shape, shape);
	keys(" ");
	assert_int_equal(st.sc.defect.shape, (shape + 1) % 3);

	select_key("analysis.envelope_band_low_hz");  /* ZERO_AUTO: 0 <-> min */
	st.sc.analysis.envelope_band_low = 0;
	keys("-");
	assert_rel(value("analysis.envelope_band_low_hz"), 0, 0);
	keys("+");
	assert_rel(value("analysis.envelope_band_low_hz"),
		   bs_param_find("analysis.envelope_band_low_hz")->min, 1e-12);
	keys("-");
	assert_rel(value("analysis.envelope_band_low_hz"), 0, 0);

	/* AUTO_WORD: a step from auto starts at what it stands for. */
	select_key("solver.duration_s");
	assert_true(bs_scenario_duration_auto(&st.sc));
	keys("+");
	assert_rel(value("solver.duration_s"), 0.8, 1e-12);
	bs_param_set_text(&st.sc, bs_param_find("solver.duration_s"), "auto", NULL);
	keys("-");
	assert_rel(value("solver.duration_s"), 0.6, 1e-12);
	select_key("analysis.window_start_s"); /* only the run knows: the default */
	bs_param_set_text(&st.sc, bs_param_find("analysis.window_start_s"), "auto", NULL);
	keys("+");
	assert_rel(value("analysis.window_start_s"), 0.4, 1e-12);

	/* A step the scenario check refuses leaves it unchanged and says why. */
	select_key("analysis.sample_rate_hz");
	bs_scenario before = st.sc;
	keys("+");
	if (!tui_scenario_equal(&before, &st.sc))
		assert_true(st.sc.analysis.sample_rate >= 100);
	else
		assert_true(st.status_warn);

	select_key("bearing.balls");  /* clamped at the end of the range */
	bs_param_set(&st.sc, bs_param_find("bearing.balls"), 3, NULL);
	keys("-");
	assert_int_equal(st.sc.bearing.balls, 3);
	assert_non_null(strstr(st.status, "end of its range"));
}

static void autorun_asks_for_runs(void **state)
{
	(void)state;
	unsigned f = tui_handle_key(&st, 'a');
	assert_true(st.autorun);
	assert_true(f & TUI_DIRTY_TABS);
	select_key("defect.length_mm");
	st.want_run = 0;
	keys("+");
	assert_true(st.want_run);
	st.want_run = 0;
	f = tui_handle_key(&st, 'r');
	assert_true(f & TUI_KEY_RERUN);
	assert_true(st.want_run);
}

static void views_and_help_and_quit(void **state)
{
	(void)state;
	unsigned f = tui_handle_key(&st, 'v');
	assert_int_equal(st.view, 1);
	assert_int_equal(f & TUI_DIRTY_ALL, TUI_DIRTY_PLOT);
	tui_handle_key(&st, 'V');
	tui_handle_key(&st, 'V');
	assert_int_equal(st.view, TUI_VIEW_COUNT - 1);

	tui_handle_key(&st, '?');
	assert_int_equal(st.mode, TUI_MODE_HELP);
	/* Every entry is there in full, wrapped rather than cut, at 80 and at
	 * 60 columns (the overlay's width there is 56). */
	for (int width = 78; width >= 52; width -= 26) {
		tui_text_line l[128];
		int n = tui_help_lines(l, 128, width);
		assert_true(n < 128);
		char all[16384] = "";
		for (int k = 0; k < n; k++) {
			assert_true(tui_text_width(l[k].text) <= width);
			const char *t = l[k].text;
			while (*t == ' ')
				t++;
			size_t e = strlen(all);
			while (e && all[e - 1] == ' ')
				all[--e] = '\0';
			strcat(all, " ");
			strcat(all, t);
		}
		size_t nb;
		const tui_binding *b = tui_bindings(&nb);
		for (size_t i = 0; i < nb; i++) {
			if (!b[i].help[0] || b[i].modes == ~0u)
				continue;
			if (!strstr(all, b[i].help))
				fail_msg("help entry cut at %d columns: %s", width, b[i].help);
		}
	}
	tui_handle_key(&st, 'q');  /* q closes the help, it does not quit */
	assert_int_equal(st.mode, TUI_MODE_NORMAL);
	assert_false(st.quit);
	f = tui_handle_key(&st, 'q');
	assert_true(f & TUI_KEY_QUIT);
	assert_true(st.quit);
	st.quit = 0;
	tui_handle_key(&st, TUI_CTRL('c'));
	assert_true(st.quit);
}

static void key_names(void **state)
{
	(void)state;
	assert_int_equal(tui_key_from_name("enter"), '\n');
	assert_int_equal(tui_key_from_name("down"), KEY_DOWN);
	assert_int_equal(tui_key_from_name("ctrl-g"), 7);
	assert_int_equal(tui_key_from_name("x"), 'x');
	assert_int_equal(tui_key_from_name("nonsense"), -1);
}

static void teaching_steps_paper_lengths(void **state)
{
	(void)state;
	unsigned f = tui_handle_key(&st, 't');
	assert_true(st.teach);
	assert_true(f & TUI_DIRTY_ALL);
	int step = tui_teach_step_of(&st.sc);
	assert_int_equal(step, 2); /* default 0.5 mm is a paper length */
	tui_handle_key(&st, KEY_RIGHT);
	assert_rel(st.sc.defect.length * 1e3, 1.0, 1e-12);
	assert_true(st.want_run); /* teaching always runs */
	tui_handle_key(&st, ']');
	tui_handle_key(&st, ']');
	tui_handle_key(&st, ']');
	tui_handle_key(&st, ']');
	assert_rel(st.sc.defect.length * 1e3, 2.3, 1e-12);
	tui_handle_key(&st, '[');
	assert_rel(st.sc.defect.length * 1e3, 2.0, 1e-12);
	char buf[512];
	/* The explanation carries the computed verdict, not a rule on the length. */
	bs_caveats c = { .n = 1 };
	c.item[0].code = BS_CAVEAT_IRREGULAR;
	c.item[0].severity = BS_SEVERITY_WARNING;
	tui_teach_explain(5, NULL, NULL, &c, buf, sizeof buf);
	assert_non_null(strstr(buf, "irregular, single values mislead"));
	assert_true(tui_teach_doubtful(&c));
	c.item[0].code = BS_CAVEAT_PERIODIC;
	c.item[0].severity = BS_SEVERITY_INFO;
	tui_teach_explain(5, NULL, NULL, &c, buf, sizeof buf);
	assert_non_null(strstr(buf, "periodic here"));
	assert_false(tui_teach_doubtful(&c));
	tui_teach_explain(0, NULL, NULL, NULL, buf, sizeof buf);
	assert_null(strstr(buf, "verdict"));
	assert_false(tui_teach_doubtful(NULL));
	tui_form_line lines[24];
	tui_view_form(&st, 38, 14, lines);
	/* Both shapes side by side, the form's own starred. */
	assert_non_null(strstr(lines[0].line.text, "crest factor"));
	assert_non_null(strstr(lines[1].line.text, "rect"));
	assert_non_null(strstr(lines[1].line.text, "hsine*"));
	/* Both shapes get computed: the slots of the other shape are asked for too. */
	int missing = tui_state_teach_missing(&st);
	assert_true(missing >= TUI_TEACH_STEPS); /* the form's shape (half-sine) is slot 7.. */
	bs_scenario rect;
	tui_teach_slot_scenario(&st.sc, 3, &rect);
	assert_int_equal(rect.defect.shape, BS_DEFECT_RECTANGULAR);
	assert_rel(rect.defect.length * 1e3, 1.0, 1e-12);
	/* Leaving puts back the length (and shape) the form had before. */
	tui_handle_key(&st, 't');
	assert_false(st.teach);
	assert_rel(st.sc.defect.length * 1e3, 0.5, 1e-12);
	assert_int_equal(st.sc.defect.shape, BS_DEFECT_HALFSINE);
	st.sc.defect.shape = BS_DEFECT_NONE;
	st.sc.defect.length = 0.7e-3;
	tui_handle_key(&st, 't'); /* a normal bearing is taught as half-sine */
	assert_int_equal(st.sc.defect.shape, BS_DEFECT_HALFSINE);
	assert_rel(st.sc.defect.length * 1e3, 1.0, 1e-12);
	tui_handle_key(&st, 't');
	assert_int_equal(st.sc.defect.shape, BS_DEFECT_NONE);
	assert_rel(st.sc.defect.length * 1e3, 0.7, 1e-12);
}

static void results_and_baseline(void **state)
{
	(void)state;
	tui_text_line l[TUI_READOUT_LINES];
	int n = tui_readouts_lines(&st, 38, l, TUI_READOUT_LINES);
	assert_int_equal(n, TUI_READOUT_LINES);
	assert_non_null(strstr(l[1].text, "PTP of y"));
	assert_non_null(strstr(l[7].text, "BPFO 102.99"));

	bs_error err;
	tui_worker *w = tui_worker_new(&err);
	assert_non_null(w);
	st.sc.solver.duration = 0.2;   /* short runs keep the test quick */
	st.sc.analysis.window_start = 0.1;
	st.sc.plot.waveform_start = 0.1;
	st.sc.plot.waveform_end = 0.2;
	tui_handle_key(&st, 'r');
	tui_drive_submit(&st, w);
	assert_true(st.running);
	assert_int_equal(tui_drive_settle(&st, w, 30), 0);
	assert_non_null(st.current);
	assert_false(st.stale);
	assert_false(st.running);
	assert_non_null(strstr(st.status, "run done"));

	/* The trust line is the core's verdict: its most serious caveat and how
	 * many more (a 0.1 s window holds 10 passes: too few to classify). */
	n = tui_readouts_lines(&st, 38, l, TUI_READOUT_LINES);
	bs_caveats c;
	tui_readouts_caveats(&st, &c);
	assert_true(c.n > 0);
	char trust[256];
	int warn;
	tui_readouts_verdict(&st, trust, sizeof trust, &warn);
	assert_non_null(strstr(trust, bs_caveat_code_name(c.item[0].code)));
	assert_non_null(strstr(l[n - 1].text, bs_caveat_code_name(c.item[0].code)));
	assert_non_null(bs_caveats_find(&c, BS_CAVEAT_NOT_CLASSIFIED));
	/* E turns on ensembles of the size the verdict's rules need. */
	tui_handle_key(&st, 'E');
	assert_int_equal(st.ensemble, BS_ENSEMBLE_RECOMMENDED_MEMBERS);
	tui_handle_key(&st, 'E');
	assert_int_equal(st.ensemble, 0);
	/* w opens the full list over the screen; w closes it again. */
	tui_handle_key(&st, 'w');
	assert_int_equal(st.mode, TUI_MODE_HELP);
	tui_text_line ov[32];
	int sel, no = tui_view_overlay(&st, 60, ov, 32, &sel);
	assert_true(no >= 1 + c.n);
	assert_non_null(strstr(ov[0].text, "Verdict"));
	int found = 0;
	for (int i = 0; i < no; i++)
		found |= strstr(ov[i].text, "not_classified") != NULL;
	assert_true(found);
	tui_handle_key(&st, 'w');
	assert_int_equal(st.mode, TUI_MODE_NORMAL);

	tui_handle_key(&st, 'p');
	assert_true(st.have_baseline);
	n = tui_readouts_lines(&st, 38, l, TUI_READOUT_LINES);
	assert_non_null(strstr(l[0].text, "pin"));
	assert_non_null(strstr(l[1].text, "+0.0%"));
	/* The pinned value stands beside the current one: the same number twice. */
	{
		char a[32], b[32];
		assert_int_equal(sscanf(l[1].text, "PTP y %31s %31s", a, b), 2);
		assert_string_equal(a, b);
	}
	const bs_result *pinned = st.pinned;
	assert_ptr_equal(pinned, st.current);

	/* An edit makes the readouts stale until the next run. */
	select_key("defect.length_mm");
	keys("1\n");
	assert_true(st.stale);
	n = tui_readouts_lines(&st, 38, l, TUI_READOUT_LINES);
	assert_non_null(strstr(l[0].text, "stale"));

	/* Two quick submissions: the first is superseded, only the last lands. */
	tui_handle_key(&st, 'r');
	tui_drive_submit(&st, w);
	select_key("defect.length_mm");
	keys("1.5\n");
	tui_handle_key(&st, 'r');
	tui_drive_submit(&st, w);
	assert_int_equal(tui_drive_settle(&st, w, 30), 0);
	assert_false(st.stale);
	assert_rel(st.current->scenario.defect.length, 1.5e-3, 1e-12);
	/* The pinned run outlived the runs after it, and is drawn under them. */
	assert_ptr_equal(st.pinned, pinned);
	assert_true(st.pinned != st.current);
	assert_rel(st.pinned->scenario.defect.length, 0.5e-3, 1e-12);
	{
		tui_grid pg;
		assert_int_equal(tui_grid_init(&pg, 42, 21, 1, 1), 0);
		for (int v = TUI_VIEW_WAVES; v <= TUI_VIEW_SPECTRUM; v++) {
			st.view = v;
			tui_view_plot(&st, &pg);
			int nb = 0;
			for (int y = 0; y < pg.h; y++)
				for (int x = 0; x < pg.w; x++)
					nb += tui_grid_at(&pg, x, y)->role == TUI_ROLE_BASELINE;
			if (nb == 0)
				fail_msg("view %d draws no baseline", v);
		}
		tui_grid_done(&pg);
		st.view = TUI_VIEW_WAVES;
	}

	/* The plot of the run draws axes and data. */
	tui_grid g;
	assert_int_equal(tui_grid_init(&g, 42, 21, 1, 1), 0);
	for (int v = 0; v < TUI_VIEW_COUNT; v++) {
		st.view = v;
		tui_view_plot(&st, &g);
		char row[1024];
		tui_grid_row_text(&g, 0, row, sizeof row);
		assert_true(strlen(row) > 3);
	}
	tui_grid_done(&g);
	tui_worker_free(w);
}

static void save_refuses_to_clobber(void **state)
{
	(void)state;
	char dir[] = "/tmp/bs_test_tui_XXXXXX";
	assert_non_null(mkdtemp(dir));
	char path[256];
	snprintf(path, sizeof path, "%s/mine.cfg", dir);
	FILE *fp = fopen(path, "w");
	assert_non_null(fp);
	fputs("# the user's own file\n", fp);
	fclose(fp);
	tui_handle_key(&st, 's');
	assert_int_equal(st.mode, TUI_MODE_PROMPT);
	tui_handle_key(&st, TUI_CTRL('u'));
	keys(path);
	tui_handle_key(&st, '\n');
	assert_int_equal(st.prompt, TUI_PROMPT_SAVE_CONFIRM);
	tui_handle_key(&st, 'n');  /* keep it */
	fp = fopen(path, "r");
	char line[64] = "";
	assert_non_null(fgets(line, sizeof line, fp));
	fclose(fp);
	assert_string_equal(line, "# the user's own file\n");
	tui_handle_key(&st, 's');
	tui_handle_key(&st, TUI_CTRL('u'));
	keys(path);
	tui_handle_key(&st, '\n');
	tui_handle_key(&st, 'y');
	assert_non_null(strstr(st.status, "saved"));
	assert_int_equal(tui_handle_key(&st, 'o') & TUI_KEY_HANDLED, TUI_KEY_HANDLED);
	assert_int_equal(st.mode, TUI_MODE_MENU);
	assert_true(st.menu_n >= 1);
	tui_handle_key(&st, TUI_KEY_ESC);
	assert_int_equal(st.mode, TUI_MODE_NORMAL);
	char cmd[300];
	snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
	assert_int_equal(system(cmd), 0);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(form_covers_table),
		cmocka_unit_test_setup_teardown(starts_on_defect_panel, setup, teardown),
		cmocka_unit_test_setup_teardown(navigation_wraps, setup, teardown),
		cmocka_unit_test_setup_teardown(typing_validates_and_commits, setup, teardown),
		cmocka_unit_test_setup_teardown(cross_check_refuses_length_over_ball, setup, teardown),
		cmocka_unit_test_setup_teardown(steps_follow_the_table, setup, teardown),
		cmocka_unit_test_setup_teardown(autorun_asks_for_runs, setup, teardown),
		cmocka_unit_test_setup_teardown(views_and_help_and_quit, setup, teardown),
		cmocka_unit_test(key_names),
		cmocka_unit_test_setup_teardown(teaching_steps_paper_lengths, setup, teardown),
		cmocka_unit_test_setup_teardown(results_and_baseline, setup, teardown),
		cmocka_unit_test_setup_teardown(save_refuses_to_clobber, setup, teardown),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
