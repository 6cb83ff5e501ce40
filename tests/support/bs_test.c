/* bs_test.c - shared test helpers (see bs_test.h). */
#include "bs_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

void bs_test_assert_rel(double actual, double expected, double rel, const char *what,
			const char *file, int line)
{
	double err = fabs(actual - expected);
	if (!(err <= rel * fabs(expected))) {
		print_error("%s = %.12g, expected %.12g within %.3g relative (off by %.3g)\n",
			    what, actual, expected, rel, expected ? err / fabs(expected) : err);
		_fail(file, line);
	}
}

void bs_test_assert_near(double actual, double expected, double abs, const char *what,
			 const char *file, int line)
{
	if (!(fabs(actual - expected) <= abs)) {
		print_error("%s = %.12g, expected %.12g within %.3g\n", what, actual, expected, abs);
		_fail(file, line);
	}
}

void bs_test_scenario(bs_scenario *sc, ...)
{
	bs_scenario_default(sc);
	va_list ap;
	va_start(ap, sc);
	const char *kv;
	while ((kv = va_arg(ap, const char *))) {
		bs_error err;
		if (bs_param_assign(sc, kv, &err)) {
			print_error("%s: %s\n", kv, err.msg);
			fail();
		}
	}
	va_end(ap);
}

bs_sim *bs_test_sim(const bs_scenario *sc)
{
	bs_derived d;
	bs_error err;
	if (bs_scenario_validate(sc, &err))
		fail_msg("invalid scenario: %s", err.msg);
	assert_int_equal(bs_derive(sc, &d, NULL), BS_OK);
	bs_sim *sim = bs_sim_new(sc, &d, NULL);
	assert_non_null(sim);
	return sim;
}

void bs_test_run(const bs_scenario *sc, bs_result *r)
{
	bs_error err;
	int rc = bs_run(sc, NULL, r, &err);
	if (rc) {
		print_error("bs_run: %s (%s)\n", err.msg, bs_strerror(rc));
		fail();
	}
}

const char *bs_test_src_path(const char *relative)
{
	static char buf[4096];
	const char *root = getenv("BS_SRCDIR");
	snprintf(buf, sizeof buf, "%s/%s", root && *root ? root : ".", relative);
	return buf;
}

const char *bs_test_write_file(const char *dir, const char *name, const char *text)
{
	static char path[256];
	snprintf(path, sizeof path, "%s/%s", dir, name);
	FILE *fp = fopen(path, "w");
	assert_non_null(fp);
	fputs(text, fp);
	fclose(fp);
	return path;
}

static char tmpdir[256];

int bs_test_tmpdir_setup(void **state)
{
	(void)state;
	snprintf(tmpdir, sizeof tmpdir, "/tmp/bs-test-XXXXXX");
	return mkdtemp(tmpdir) ? 0 : -1;
}

int bs_test_tmpdir_teardown(void **state)
{
	(void)state;
	char cmd[300];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
	return system(cmd) == 0 ? 0 : -1;
}

const char *bs_test_tmpdir(void)
{
	return tmpdir;
}

const char *bs_test_tmp_path(const char *name)
{
	static char buf[4][512];
	static int i;
	i = (i + 1) % 4;
	snprintf(buf[i], sizeof buf[i], "%s/%s", tmpdir, name);
	return buf[i];
}
