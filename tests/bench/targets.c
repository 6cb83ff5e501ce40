/*
 * targets.c - `make bench`'s verdict: speed as a user sees it (issue 14).
 *
 * Every case is a whole process: fork and exec of build/bearingsim (or of
 * the peer), its CPU time (user + sys, from wait4's rusage, children
 * included since a process's threads are in it), its wall time and its
 * peak resident memory (the largest over the rounds).  The
 * cases run in alternating order, ROUNDS rounds after one uncounted warm-up
 * round (page cache, FFTW wisdom cache), and each is reported as the median
 * with its interquartile range, because the machine is shared.
 *
 * The peer is peer_rk4.c: a straightforward C RK4 of the same model, step
 * and span, computing the time metrics only.  Before timing, the bench
 * checks that the peer and bearingsim give the same time metrics.
 *
 * The workbench's key-to-readouts latency is not a process: it comes from
 * `bench_tui --median-ms`, in process, wall time.
 *
 * Usage: targets BEARINGSIM PEER BENCH_TUI SRCDIR JSON_OUT.  Environment:
 * BS_BENCH_ROUNDS (default 15; fewer is allowed for a quick look, and the
 * table then says it is no verdict), BS_BENCH_COMMIT (recorded in the JSON).  Exit 0 whether targets are met or
 * not; 1 if a case fails to run.
 */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

enum { MAX_ROUNDS = 101, MAX_ARGS = 16 };

typedef struct proc_case {
	const char *key;
	const char *label;
	const char *args[MAX_ARGS]; /* after the program; NULL-terminated */
	int peer;                   /* runs the peer instead of bearingsim */
	double cpu[MAX_ROUNDS], wall[MAX_ROUNDS];
	long rss_kib;               /* peak resident set, the largest of the rounds */
} proc_case;

typedef struct stat3 {
	double median, q1, q3;
} stat3;

static const char *bearingsim, *peer, *bench_tui, *srcdir;
static char study_cfg[4096];

static proc_case cases[] = {
	{ "paper", "run --preset paper", { "run", "--preset", "paper", "--quiet" }, 0, { 0 },
	  { 0 }, 0 },
	{ "paper_dt1e-6", "run --preset paper --set solver.step_s=1e-6",
	  { "run", "--preset", "paper", "--set", "solver.step_s=1e-6", "--quiet" }, 0, { 0 },
	  { 0 }, 0 },
	{ "default_dp54", "run (default scenario, dp54)", { "run", "--quiet" }, 0, { 0 }, { 0 }, 0 },
	{ "ensemble32", "run --preset paper --ensemble 32 --jobs 1",
	  { "run", "--preset", "paper", "--ensemble", "32", "--jobs", "1", "--quiet" }, 0, { 0 },
	  { 0 }, 0 },
	{ "length_study", "sweep length-study.cfg --ensemble 8 --jobs 2",
	  { "sweep", study_cfg, "--ensemble", "8", "--jobs", "2", "--quiet" }, 0, { 0 }, { 0 }, 0 },
	{ "info", "info (start-up, nothing simulated)", { "info" }, 0, { 0 }, { 0 }, 0 },
	{ "peer", "peer: straightforward C RK4, dt 1e-5", { "1e-5" }, 1, { 0 }, { 0 }, 0 },
	{ "peer_dt1e-6", "peer: straightforward C RK4, dt 1e-6", { "1e-6" }, 1, { 0 }, { 0 }, 0 },
};
enum { NCASES = sizeof cases / sizeof cases[0] };

static proc_case *find(const char *key)
{
	for (int i = 0; i < NCASES; i++)
		if (strcmp(cases[i].key, key) == 0)
			return &cases[i];
	abort();
}

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Runs prog with args; its stdout goes to out (a file descriptor) or
 * /dev/null.  Fills CPU and wall seconds and the peak resident set (KiB).
 * Returns 0, or -1 if it could not run or did not exit 0. */
static int run_process(const char *prog, const char *const *args, int out, double *cpu,
		       double *wall, long *rss_kib)
{
	const char *argv[MAX_ARGS + 2] = { prog };
	for (int i = 0; args[i]; i++)
		argv[i + 1] = args[i];
	double t0 = now();
	pid_t pid = fork();
	if (pid < 0)
		return -1;
	if (pid == 0) {
		int null = open("/dev/null", O_WRONLY);
		dup2(out >= 0 ? out : null, STDOUT_FILENO);
		dup2(null, STDERR_FILENO);
		execv(prog, (char *const *)argv);
		_exit(127);
	}
	int status;
	struct rusage ru;
	while (wait4(pid, &status, 0, &ru) < 0)
		if (errno != EINTR)
			return -1;
	*wall = now() - t0;
	*cpu = (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec +
	       (double)ru.ru_stime.tv_sec + 1e-6 * (double)ru.ru_stime.tv_usec;
	*rss_kib = ru.ru_maxrss;
	return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? 0 : -1;
}

static int run_case(proc_case *c, int round)
{
	double cpu, wall;
	long rss;
	if (run_process(c->peer ? peer : bearingsim, c->args, -1, &cpu, &wall, &rss)) {
		fprintf(stderr, "targets: \"%s\" failed\n", c->label);
		return -1;
	}
	if (round >= 0) {
		c->cpu[round] = cpu * 1e3;
		c->wall[round] = wall * 1e3;
		if (rss > c->rss_kib)
			c->rss_kib = rss;
	}
	return 0;
}

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

static stat3 stats(const double *v, int n)
{
	double s[MAX_ROUNDS];
	memcpy(s, v, (size_t)n * sizeof *s);
	qsort(s, (size_t)n, sizeof *s, cmp_double);
	return (stat3){ s[n / 2], s[n / 4], s[(3 * n) / 4] };
}

/* Captures a process's stdout into buf (NUL-terminated); 0 or -1. */
static int capture(const char *prog, const char *const *args, char *buf, size_t cap)
{
	char path[] = "/tmp/bs-bench-XXXXXX";
	int fd = mkstemp(path);
	if (fd < 0)
		return -1;
	unlink(path);
	double cpu, wall;
	long rss;
	int rc = run_process(prog, args, fd, &cpu, &wall, &rss);
	ssize_t got = rc ? -1 : pread(fd, buf, cap - 1, 0);
	close(fd);
	if (got < 0)
		return -1;
	buf[got] = 0;
	return 0;
}

static double json_number(const char *json, const char *key)
{
	char pat[64];
	snprintf(pat, sizeof pat, "\"%s\": ", key);
	const char *p = strstr(json, pat);
	return p ? strtod(p + strlen(pat), NULL) : NAN;
}

/* The peer must compute what bearingsim computes: its time metrics at
 * dt 1e-5 against `run --preset paper --json`.  Returns the worst relative
 * difference, or -1 if either fails. */
static double check_peer(void)
{
	static char json[1 << 20];
	char line[256];
	const char *run_args[] = { "run", "--preset", "paper", "--json", "--quiet", NULL };
	const char *peer_args[] = { "1e-5", NULL };
	if (capture(bearingsim, run_args, json, sizeof json) ||
	    capture(peer, peer_args, line, sizeof line))
		return -1;
	double p[4];
	if (sscanf(line, "%lf %lf %lf %lf", &p[0], &p[1], &p[2], &p[3]) != 4)
		return -1;
	const char *keys[4] = { "y_ptp", "acc_ptp", "acc_rms", "kurtosis" };
	double worst = 0;
	for (int i = 0; i < 4; i++) {
		double b = json_number(json, keys[i]);
		if (!isfinite(b))
			return -1;
		worst = fmax(worst, fabs(p[i] - b) / fabs(b));
	}
	return worst;
}

typedef struct target {
	const char *name;
	const char *command;
	const char *unit;
	double measured, q1, q3, limit;
	int at_least; /* the limit is a minimum (a ratio), not a maximum */
} target;

static int met(const target *t)
{
	return t->at_least ? t->measured >= t->limit : t->measured <= t->limit;
}

static void print_target(const target *t)
{
	printf("  %-46s %8.2f %-4s (IQR %7.2f-%-7.2f) %s %6.2f  %s\n", t->name, t->measured,
	       t->unit, t->q1, t->q3, t->at_least ? ">=" : "<=", t->limit,
	       met(t) ? "met" : "missed");
}

static void json_target(FILE *fp, const target *t, int last)
{
	fprintf(fp,
		"    {\"name\": \"%s\", \"command\": \"%s\", \"unit\": \"%s\", \"measured\": %.6g, "
		"\"q1\": %.6g, \"q3\": %.6g, \"%s\": %.6g, \"met\": %s}%s\n",
		t->name, t->command, t->unit, t->measured, t->q1, t->q3,
		t->at_least ? "minimum" : "maximum", t->limit, met(t) ? "true" : "false",
		last ? "" : ",");
}

int main(int argc, char **argv)
{
	if (argc != 6) {
		fprintf(stderr, "usage: targets BEARINGSIM PEER BENCH_TUI SRCDIR JSON_OUT\n");
		return 2;
	}
	bearingsim = argv[1];
	peer = argv[2];
	bench_tui = argv[3];
	srcdir = argv[4];
	const char *json_out = argv[5];
	snprintf(study_cfg, sizeof study_cfg, "%s/examples/paper/length-study.cfg", srcdir);
	const char *r = getenv("BS_BENCH_ROUNDS");
	int rounds = r ? atoi(r) : 15;
	if (rounds < 3 || rounds > MAX_ROUNDS) {
		fprintf(stderr, "targets: BS_BENCH_ROUNDS must be 3 to %d\n", MAX_ROUNDS);
		return 2;
	}

	double agree = check_peer();
	if (agree < 0) {
		fprintf(stderr, "targets: the peer or bearingsim failed to give time metrics\n");
		return 1;
	}
	double load[1] = { 0 };
	getloadavg(load, 1);
	printf("targets: whole processes, CPU = user + sys (wait4), median of %d alternating rounds "
	       "after one warm-up; %ld cores, load average %.2f at the start\n",
	       rounds, sysconf(_SC_NPROCESSORS_ONLN), load[0]);
	for (int k = -1; k < rounds; k++)
		for (int i = 0; i < NCASES; i++) /* rotate the order: no case always runs first */
			if (run_case(&cases[(i + (k < 0 ? 0 : k)) % NCASES], k))
				return 1;
	char tui_line[128];
	const char *tui_args[] = { "--median-ms", NULL };
	stat3 tui;
	if (capture(bench_tui, tui_args, tui_line, sizeof tui_line) ||
	    sscanf(tui_line, "%lf %lf %lf", &tui.median, &tui.q1, &tui.q3) != 3) {
		fprintf(stderr, "targets: bench_tui --median-ms failed\n");
		return 1;
	}

	printf("\n  %-48s %22s %22s %8s\n", "case", "CPU ms (IQR)", "wall ms (IQR)", "peak MiB");
	stat3 cpu[NCASES], wall[NCASES];
	for (int i = 0; i < NCASES; i++) {
		cpu[i] = stats(cases[i].cpu, rounds);
		wall[i] = stats(cases[i].wall, rounds);
		printf("  %-48s %8.2f (%5.2f-%6.2f) %8.2f (%5.2f-%6.2f) %8.1f\n", cases[i].label,
		       cpu[i].median, cpu[i].q1, cpu[i].q3, wall[i].median, wall[i].q1, wall[i].q3,
		       cases[i].rss_kib / 1024.0);
	}
	stat3 paper = cpu[find("paper") - cases], peer5 = cpu[find("peer") - cases];
	stat3 fine = cpu[find("paper_dt1e-6") - cases], dp54 = cpu[find("default_dp54") - cases];
	stat3 ens = cpu[find("ensemble32") - cases], study = wall[find("length_study") - cases];
	/* The ensemble in single runs' CPU: its quartiles over the paper median. */
	target t[] = {
		{ "paper case CPU", "run --preset paper", "ms", paper.median, paper.q1, paper.q3, 8,
		  0 },
		{ "paper case, peer CPU / ours", "peer_rk4 1e-5", "x", peer5.median / paper.median,
		  peer5.q1 / paper.q3, peer5.q3 / paper.q1, 8, 1 },
		{ "dt 1e-6 CPU", "run --preset paper --set solver.step_s=1e-6", "ms", fine.median,
		  fine.q1, fine.q3, 65, 0 },
		{ "default dp54 CPU", "run", "ms", dp54.median, dp54.q1, dp54.q3, 40, 0 },
		{ "32-member ensemble, 1 job, in paper runs", "run --preset paper --ensemble 32 --jobs 1",
		  "runs", ens.median / paper.median, ens.q1 / paper.median, ens.q3 / paper.median, 12.8,
		  0 },
		{ "14-point length study x 8, 2 jobs, wall",
		  "sweep examples/paper/length-study.cfg --ensemble 8 --jobs 2", "ms", study.median,
		  study.q1, study.q3, 400, 0 },
		{ "workbench key to readouts (in process, wall)", "bench_tui --median-ms", "ms",
		  tui.median, tui.q1, tui.q3, 50, 0 },
	};
	enum { NT = sizeof t / sizeof t[0] };
	printf("\n  %-46s %13s %22s %9s\n", "target (issue 14)", "measured", "", "limit");
	int n_met = 0;
	for (int i = 0; i < NT; i++) {
		print_target(&t[i]);
		n_met += met(&t[i]);
	}
	printf("\n  %d of %d targets met%s.\n  The peer computes only the time metrics of y and the\n"
	       "  acceleration (no spectra, envelope, response verdict or JSON); it agrees with\n"
	       "  `run --preset paper --json` to %.1e (worst relative difference of y_ptp,\n"
	       "  acc_ptp, acc_rms, kurtosis).  Ratios use medians, their IQR the quartiles; the\n"
	       "  IQR shows the noise of a shared machine.\n",
	       n_met, NT, rounds < 15 ? " (fewer than 15 rounds: a quick look, not a verdict)" : "",
	       agree);

	char tmp[4096];
	snprintf(tmp, sizeof tmp, "%s.tmp", json_out);
	FILE *fp = fopen(tmp, "w");
	if (!fp) {
		fprintf(stderr, "targets: cannot write %s\n", tmp);
		return 1;
	}
	const char *commit = getenv("BS_BENCH_COMMIT");
	char date[32];
	time_t now_s = time(NULL);
	strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", gmtime(&now_s));
	fprintf(fp, "{\n  \"commit\": \"%s\",\n  \"date\": \"%s\",\n", commit ? commit : "", date);
	fprintf(fp, "  \"rounds\": %d,\n  \"cores\": %ld,\n  \"load_average\": %.2f,\n", rounds,
		sysconf(_SC_NPROCESSORS_ONLN), load[0]);
	fprintf(fp, "  \"peer_relative_difference\": %.3g,\n  \"cases\": {\n", agree);
	for (int i = 0; i < NCASES; i++)
		fprintf(fp,
			"    \"%s\": {\"cpu_ms\": %.4g, \"cpu_q1\": %.4g, \"cpu_q3\": %.4g, "
			"\"wall_ms\": %.4g, \"wall_q1\": %.4g, \"wall_q3\": %.4g, "
			"\"peak_rss_kib\": %ld}%s\n",
			cases[i].key, cpu[i].median, cpu[i].q1, cpu[i].q3, wall[i].median, wall[i].q1,
			wall[i].q3, cases[i].rss_kib, i + 1 < NCASES ? "," : "");
	fprintf(fp, "  },\n  \"targets\": [\n");
	for (int i = 0; i < NT; i++)
		json_target(fp, &t[i], i + 1 == NT);
	fprintf(fp, "  ]\n}\n");
	if (fclose(fp) || rename(tmp, json_out)) {
		fprintf(stderr, "targets: cannot write %s\n", json_out);
		return 1;
	}
	printf("  (written to %s)\n", json_out);
	return 0;
}
