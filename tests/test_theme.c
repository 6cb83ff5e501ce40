/*
 * test_theme.c - colour themes: the compiled-in default, the shipped
 * theme files in themes/, lookup order (user's directory first), NO_COLOR, and
 * error messages that name the file, the line and the key.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "config/theme.h"

static char tmpdir[] = "/tmp/test_theme.XXXXXX";

static int setup(void **state)
{
	(void)state;
	if (!mkdtemp(tmpdir))
		return -1;
	/* Search the source tree's themes, and an empty user directory. */
	const char *src = getenv("BS_SRCDIR");
	setenv("BEARINGSIM_DATADIR", src ? src : ".", 1);
	setenv("XDG_CONFIG_HOME", tmpdir, 1);
	unsetenv("NO_COLOR");
	return 0;
}

static int teardown(void **state)
{
	(void)state;
	char cmd[256];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
	return system(cmd) == 0 ? 0 : -1;
}

static void write_file(const char *path, const char *text)
{
	FILE *fp = fopen(path, "w");
	assert_non_null(fp);
	fputs(text, fp);
	fclose(fp);
}

static int same_color(const bs_rgba *a, const bs_rgba *b)
{
	return fabs(a->r - b->r) < 1e-9 && fabs(a->g - b->g) < 1e-9 &&
	       fabs(a->b - b->b) < 1e-9 && fabs(a->a - b->a) < 1e-9;
}

static void assert_same_theme(const bs_theme *a, const bs_theme *b)
{
	assert_string_equal(a->name, b->name);
	assert_int_equal(a->monochrome, b->monochrome);
	assert_string_equal(a->font, b->font);
	assert_true(a->line_width == b->line_width);
	assert_true(same_color(&a->background, &b->background));
	assert_true(same_color(&a->axis, &b->axis));
	assert_true(same_color(&a->grid, &b->grid));
	assert_true(same_color(&a->text, &b->text));
	assert_true(same_color(&a->marker, &b->marker));
	assert_true(same_color(&a->highlight, &b->highlight));
	assert_true(same_color(&a->warn, &b->warn));
	assert_int_equal(a->nseries, b->nseries);
	for (int i = 0; i < a->nseries; i++) {
		assert_true(same_color(&a->series[i].color, &b->series[i].color));
		assert_int_equal(a->series[i].ndash, b->series[i].ndash);
		for (int j = 0; j < a->series[i].ndash; j++)
			assert_true(a->series[i].dash[j] == b->series[i].dash[j]);
	}
}

static void test_color_parse(void **state)
{
	(void)state;
	bs_rgba c;
	assert_int_equal(bs_color_parse("#0072b2", &c), 0);
	assert_true(c.r == 0 && fabs(c.g - 0x72 / 255.0) < 1e-12 && fabs(c.b - 0xb2 / 255.0) < 1e-12);
	assert_true(c.a == 1);
	assert_int_equal(bs_color_parse("#D55E0080", &c), 0);
	assert_true(fabs(c.r - 0xd5 / 255.0) < 1e-12 && fabs(c.a - 0x80 / 255.0) < 1e-12);
	assert_int_equal(bs_color_parse("#fff", &c), 0);
	assert_true(c.r == 1 && c.g == 1 && c.b == 1);
	bs_rgba keep = c;
	assert_int_equal(bs_color_parse("0072b2", &c), -1);
	assert_int_equal(bs_color_parse("#0072b", &c), -1);
	assert_int_equal(bs_color_parse("#0072bg", &c), -1);
	assert_int_equal(bs_color_parse("#", &c), -1);
	assert_int_equal(bs_color_parse(NULL, &c), -1);
	assert_true(same_color(&c, &keep));
}

/* The default is Okabe-Ito light, with a distinct dash pattern per series. */
static void test_default_is_light(void **state)
{
	(void)state;
	bs_theme t, u;
	bs_theme_default(&t);
	assert_string_equal(t.name, "light");
	assert_int_equal(t.monochrome, 0);
	bs_rgba blue;
	bs_color_parse("#0072b2", &blue);
	assert_true(same_color(&t.series[0].color, &blue));
	assert_int_equal(t.series[0].ndash, 0);
	for (int i = 1; i < t.nseries; i++)
		for (int j = 0; j < i; j++)
			assert_true(t.series[i].ndash != t.series[j].ndash ||
				    memcmp(t.series[i].dash, t.series[j].dash, sizeof t.series[i].dash));
	assert_int_equal(bs_theme_builtin("default", &u), 0);
	assert_same_theme(&t, &u);
	assert_int_equal(bs_theme_builtin("nonesuch", &u), -1);
	/* series cycle */
	assert_ptr_equal(bs_theme_series(&t, t.nseries), &t.series[0]);
	assert_ptr_equal(bs_theme_series(&t, 1), &t.series[1]);
}

/* themes/light.cfg and themes/print.cfg say exactly what is compiled in. */
static void test_files_match_builtins(void **state)
{
	(void)state;
	static const char *const names[] = { "light", "print" };
	for (size_t i = 0; i < 2; i++) {
		bs_theme file, builtin;
		bs_error err;
		char path[1024];
		snprintf(path, sizeof path, "%s/themes/%s.cfg", getenv("BEARINGSIM_DATADIR"), names[i]);
		int rc = bs_theme_load_file(path, &file, &err);
		if (rc)
			fail_msg("%s", err.msg);
		assert_int_equal(bs_theme_builtin(names[i], &builtin), 0);
		assert_same_theme(&file, &builtin);
	}
}

/* Print is greyscale: r = g = b for every colour, and dash patterns tell series apart. */
static void test_print_is_grey(void **state)
{
	(void)state;
	bs_theme t;
	bs_error err;
	assert_int_equal(bs_theme_load("print", &t, &err), BS_OK);
	assert_int_equal(t.monochrome, 1);
	const bs_rgba *roles[] = { &t.background, &t.axis, &t.grid, &t.text, &t.marker,
				   &t.highlight, &t.warn };
	for (size_t i = 0; i < sizeof roles / sizeof roles[0]; i++)
		assert_true(roles[i]->r == roles[i]->g && roles[i]->g == roles[i]->b);
	for (int i = 0; i < t.nseries; i++) {
		assert_true(t.series[i].color.r == t.series[i].color.g &&
			    t.series[i].color.g == t.series[i].color.b);
		for (int j = 0; j < i; j++)
			assert_true(t.series[i].ndash != t.series[j].ndash ||
				    memcmp(t.series[i].dash, t.series[j].dash, sizeof t.series[i].dash));
	}
}

static void test_dark_loads(void **state)
{
	(void)state;
	bs_theme t;
	bs_error err;
	int rc = bs_theme_load("dark", &t, &err);
	if (rc)
		fail_msg("%s", err.msg);
	assert_string_equal(t.name, "dark");
	/* a dark background with light text */
	assert_true(t.background.r + t.background.g + t.background.b < 0.5);
	assert_true(t.text.r + t.text.g + t.text.b > 2.5);
	assert_int_equal(t.nseries, 7);
}

static void test_no_color(void **state)
{
	(void)state;
	bs_theme t;
	bs_error err;
	assert_string_equal(bs_theme_default_name(), "light");
	setenv("NO_COLOR", "1", 1);
	assert_string_equal(bs_theme_default_name(), "print");
	assert_int_equal(bs_theme_load(NULL, &t, &err), BS_OK);
	assert_string_equal(t.name, "print");
	/* an explicit name still wins */
	assert_int_equal(bs_theme_load("light", &t, &err), BS_OK);
	assert_string_equal(t.name, "light");
	setenv("NO_COLOR", "", 1); /* empty means unset (no-color.org) */
	assert_string_equal(bs_theme_default_name(), "light");
	unsetenv("NO_COLOR");
}

/* A user's themes/NAME.cfg hides the installed one; keys left out keep the default. */
static void test_user_dir_first(void **state)
{
	(void)state;
	char dir[512], path[600];
	snprintf(dir, sizeof dir, "%s/bearingsim", tmpdir);
	mkdir(dir, 0755);
	snprintf(dir, sizeof dir, "%s/bearingsim/themes", tmpdir);
	mkdir(dir, 0755);
	snprintf(path, sizeof path, "%s/light.cfg", dir);
	write_file(path, "background = \"#fafaf0\";\nseries = ( { color = \"#123456\"; } );\n");
	bs_theme t, def;
	bs_error err;
	int rc = bs_theme_load("light", &t, &err);
	if (rc)
		fail_msg("%s", err.msg);
	bs_rgba bg;
	bs_color_parse("#fafaf0", &bg);
	assert_true(same_color(&t.background, &bg));
	assert_int_equal(t.nseries, 1);
	bs_theme_default(&def);
	assert_true(same_color(&t.axis, &def.axis));
	unlink(path);
	/* gone: the installed light theme again */
	assert_int_equal(bs_theme_load("light", &t, &err), BS_OK);
	assert_true(same_color(&t.background, &def.background));
}

static void expect_error(const char *text, int status, const char *key, const char *needle)
{
	char path[600];
	snprintf(path, sizeof path, "%s/bad.cfg", tmpdir);
	write_file(path, text);
	bs_theme t, def;
	bs_error err;
	bs_error_clear(&err);
	int rc = bs_theme_load_file(path, &t, &err);
	if (rc != status || strcmp(err.key, key) || !strstr(err.msg, needle) ||
	    !strstr(err.msg, path))
		fail_msg("rc %d key \"%s\" msg \"%s\" (want %d, \"%s\", \"%s\")", rc, err.key,
			 err.msg, status, key, needle);
	/* t is left usable: the default */
	bs_theme_default(&def);
	assert_same_theme(&t, &def);
}

static void test_errors(void **state)
{
	(void)state;
	expect_error("background = \"#ffffff\"\naxis = ;\n", BS_ERR_PARSE, "", ":2:");
	expect_error("\n\ngrid = \"#12345\";\n", BS_ERR_PARSE, "grid", ":3: grid = \"#12345\"");
	expect_error("text = 3;\n", BS_ERR_TYPE, "text", ":1: text must be a colour");
	expect_error("backgruond = \"#ffffff\";\n", BS_ERR_UNKNOWN_KEY, "backgruond",
		     "unknown key backgruond");
	expect_error("line_width_pt = 9;\n", BS_ERR_RANGE, "line_width_pt", "outside 0.5 to 3 pt");
	expect_error("series = ( { color = \"#000000\"; dash = [ 1.0 ]; } );\n", BS_ERR_RANGE,
		     "series[0]", "even number");
	expect_error("series = ( { dash = [ ]; } );\n", BS_ERR_TYPE, "series[0]", "with a color");
	expect_error("series = ( );\n", BS_ERR_RANGE, "series", "list of 1 to 8");
	expect_error("monochrome = 1;\n", BS_ERR_TYPE, "monochrome", "true or false");

	bs_theme t;
	bs_error err;
	assert_int_equal(bs_theme_load_file("/nonexistent/x.cfg", &t, &err), BS_ERR_IO);
	assert_non_null(strstr(err.msg, "/nonexistent/x.cfg"));
	assert_int_equal(bs_theme_load("nonesuch", &t, &err), BS_ERR_IO);
	assert_non_null(strstr(err.msg, "\"nonesuch\" not found"));
	assert_non_null(strstr(err.msg, "searched"));
	assert_int_equal(bs_theme_load("./no/such/theme.cfg", &t, &err), BS_ERR_IO);
}

static void test_builtin_fallback(void **state)
{
	(void)state;
	/* With no theme files anywhere, light and print still work. */
	setenv("BEARINGSIM_DATADIR", "/nonexistent", 1);
	bs_theme t;
	bs_error err;
	assert_int_equal(bs_theme_load("print", &t, &err), BS_OK);
	assert_string_equal(t.name, "print");
	assert_int_equal(bs_theme_load(NULL, &t, &err), BS_OK);
	assert_string_equal(t.name, "light");
	const char *src = getenv("BS_SRCDIR");
	setenv("BEARINGSIM_DATADIR", src ? src : ".", 1);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_color_parse),
		cmocka_unit_test(test_default_is_light),
		cmocka_unit_test(test_files_match_builtins),
		cmocka_unit_test(test_print_is_grey),
		cmocka_unit_test(test_dark_loads),
		cmocka_unit_test(test_no_color),
		cmocka_unit_test(test_user_dir_first),
		cmocka_unit_test(test_errors),
		cmocka_unit_test(test_builtin_fallback),
	};
	return cmocka_run_group_tests(tests, setup, teardown);
}
