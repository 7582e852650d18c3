/*
 * test_cli_study.c - `abeam study` as a planner uses it: the options turned into the
 * study block, the outputs (study.json, timing.json, the figures, the checking runs), its
 * --set pairs re-run by `abeam run`, reruns byte-identical, the refusals with their exit
 * codes, Ctrl-C keeping what was found, and the Ipopt module loaded on demand.
 *
 * Test support (layer: tests). Runs the abeam binary (ABEAM_BIN).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "tests/testutil.h"

static char out[1 << 16];

static int sh(const char *fmt, ...)
{
	char cmd[4096];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(cmd, sizeof cmd, fmt, ap);
	va_end(ap);
	return tu_run(cmd, out, sizeof out);
}

static int exists(const char *dir, const char *name)
{
	char p[1200];
	struct stat st;
	snprintf(p, sizeof p, "%s/%s", dir, name);
	return stat(p, &st) == 0;
}

/* The strings of study.json's "set": [...] array, as --set options for a shell. */
static void set_options(const char *json, char *buf, size_t n)
{
	const char *p = strstr(json, "\"set\": [");
	assert_non_null(p);
	p += strlen("\"set\": [");
	const char *end = strchr(p, ']');
	assert_non_null(end);
	buf[0] = '\0';
	for (;;) {
		const char *a = strchr(p, '"');
		if (!a || a > end)
			break;
		const char *b = strchr(a + 1, '"');
		assert_true(b && b < end);
		size_t k = strlen(buf);
		snprintf(buf + k, n - k, " --set '%.*s'", (int)(b - a - 1), a + 1);
		p = b + 1;
	}
}

static const char *overtaking(void)
{
	static char path[1024];
	snprintf(path, sizeof path, "%s", tu_src("scenarios/library/overtaking.yaml"));
	return path;
}

/* The planner's first question, with no study file: the least passing distance keeping
 * 10 m in the nominal case. */
static void clearance_from_options(void **state)
{
	(void)state;
	const char *a = tu_abeam(), *sc = overtaking();
	char d[900], d2[900], d3[900];
	snprintf(d, sizeof d, "%s/s", tu_tmpdir());
	assert_int_equal(sh("%s study clearance %s --vary ships.B.initial.y=-40m:-200m --margin 10m --set "
	                    "'study.failures=[]' -o %s",
	                    a, sc, d),
	                 0);
	assert_non_null(strstr(out, "converged"));
	assert_non_null(strstr(out, "checked by a plain run (nominal/)"));
	assert_non_null(strstr(out, "limits kept"));
	const char *want[] = {"study.json", "timing.json", "convergence.png", "margin.png", "nominal/summary.json",
	                      "nominal/timeseries.csv", "nominal/trajectory.png"};
	for (size_t i = 0; i < sizeof want / sizeof want[0]; i++)
		if (!exists(d, want[i]))
			fail_msg("%s/%s missing", d, want[i]);
	assert_false(exists(d, "binding")); /* the nominal case binds: no second run */
	char p[1200];
	snprintf(p, sizeof p, "%s/study.json", d);
	size_t len;
	char *json = tu_read(p, &len);
	assert_non_null(json);
	assert_non_null(strstr(json, "\"status\": \"converged\""));
	assert_non_null(strstr(json, "\"ships.B.initial.y\": \"-"));
	assert_non_null(strstr(json, "\"holds\": true"));
	/* its --set pairs are what `abeam run` takes: the run keeps the 10 m */
	char sets[2048];
	set_options(json, sets, sizeof sets);
	assert_non_null(strstr(sets, "--set 'ships.B.initial.y=-"));
	snprintf(d2, sizeof d2, "%s/r", tu_tmpdir());
	assert_int_equal(sh("%s run %s %s --set 'safety.min_clearance=10 m' --no-plots -o %s", a, sc, sets, d2), 0);
	/* a rerun writes the same study.json, byte for byte */
	snprintf(d3, sizeof d3, "%s/s2", tu_tmpdir());
	assert_int_equal(sh("%s -q study clearance %s --vary ships.B.initial.y=-40m:-200m --margin 10m --set "
	                    "'study.failures=[]' --no-plots --no-runs -o %s",
	                    a, sc, d3),
	                 0);
	snprintf(p, sizeof p, "%s/study.json", d3);
	size_t len3;
	char *json3 = tu_read(p, &len3);
	assert_non_null(json3);
	/* the checking runs are listed in the first (--no-runs leaves them out): compare up to them */
	const char *c1 = strstr(json, "\"checked_by_runs\""), *c3 = strstr(json3, "\"checked_by_runs\"");
	assert_non_null(c1);
	assert_non_null(c3);
	assert_int_equal(c1 - json, c3 - json3);
	assert_memory_equal(json, json3, (size_t)(c1 - json));
	const char *h1 = strstr(json, "\"settings\""), *h3 = strstr(json3, "\"settings\"");
	assert_string_equal(h1, h3);
	free(json);
	free(json3);
	/* an existing folder is refused before the search, not at its end */
	assert_int_equal(sh("%s study clearance %s --set 'study.failures=[]' -o %s", a, sc, d), 5);
	assert_non_null(strstr(out, "--force"));
	assert_null(strstr(out, "evaluations"));
}

static void refusals(void **state)
{
	(void)state;
	const char *a = tu_abeam(), *sc = overtaking();
	char d[900];
	snprintf(d, sizeof d, "%s/x", tu_tmpdir());
	assert_int_equal(sh("%s study --help", a), 0);
	assert_non_null(strstr(out, "example"));
	assert_int_equal(sh("%s --help", a), 0);
	assert_non_null(strstr(out, "study"));
	/* a bare number: the unit is asked for */
	assert_int_equal(sh("%s study clearance %s --margin 10 -o %s", a, sc, d), 2);
	assert_non_null(strstr(out, "study.margin"));
	assert_false(exists(d, ""));
	assert_int_equal(sh("%s study clearance %s --vary ships.B.initial.y=-40m -o %s", a, sc, d), 1);
	assert_non_null(strstr(out, "PATH=FROM:TO"));
	assert_int_equal(sh("%s study clearance %s --vary ships.B.initial.yy=-40m:-50m -o %s", a, sc, d), 2);
	assert_non_null(strstr(out, "did you mean"));
	assert_int_equal(sh("%s study clearance %s --vary ships.B.initial.y=-40kn:-50kn -o %s", a, sc, d), 2);
	assert_non_null(strstr(out, "length"));
	assert_int_equal(sh("%s study clearence %s -o %s", a, sc, d), 2);
	assert_non_null(strstr(out, "did you mean `clearance`"));
	assert_int_equal(sh("%s study gains %s --backend cobila -o %s", a, sc, d), 2);
	assert_non_null(strstr(out, "did you mean `cobyla`"));
	assert_int_equal(sh("%s study clearance %s --failure A -o %s", a, sc, d), 1);
	assert_non_null(strstr(out, "SHIP:KIND"));
	assert_int_equal(sh("%s study clearance %s --failure Z:rudder_jam -o %s", a, sc, d), 2);
	assert_non_null(strstr(out, "no ship \"Z\""));
	/* a failure of one of two: the side is the last part, and a ship with one is refused */
	assert_int_equal(sh("%s study clearance %s --failure A:shaft_loss:starboard -o %s", a, sc, d), 2);
	assert_non_null(strstr(out, "needs a ship with two shafts"));
	assert_int_equal(sh("%s study clearance %s --failure A:shaft_loss:1000s:2000s:toward -o %s", a,
	                    tu_src("scenarios/library/unrep-shaft-loss.yaml"), d), 2);
	assert_non_null(strstr(out, "side: port or starboard"));
	assert_int_equal(sh("%s study clearance", a), 1);
	assert_false(exists(d, ""));
}

/* Ctrl-C during a search: exit 130, and what was found so far written with status
 * "stopped". The signal comes a second in, well after the handler is set (the study
 * starts within a few milliseconds) and before the search ends (the gains study takes
 * several seconds). --foreground: without it timeout sends the signal twice, to the
 * program and then to its process group, and a second SIGINT that arrives after the
 * first was handled ends the program at once, as a second Ctrl-C is meant to (a race
 * that failed CI once). A terminal's Ctrl-C reaches each process once. */
static void sigint_keeps_what_was_found(void **state)
{
	(void)state;
	char d[900];
	snprintf(d, sizeof d, "%s/g", tu_tmpdir());
	int rc = sh("timeout --foreground --preserve-status -s INT 1 %s study gains %s --no-runs -o %s", tu_abeam(),
	            overtaking(), d);
	if (rc != 130)
		fail_msg("exit %d, not 130: %s", rc, out);
	char p[1200];
	snprintf(p, sizeof p, "%s/study.json", d);
	size_t len;
	char *json = tu_read(p, &len);
	if (!json)
		fail_msg("no %s: %s", p, out);
	assert_non_null(strstr(json, "\"status\": \"stopped\""));
	assert_non_null(strstr(json, "\"ships.A.controller.kp\": \""));
	free(json);
}

/* --backend ipopt loads abeam-ipopt.so beside the program. */
static void ipopt_module(void **state)
{
	(void)state;
	char d[900];
	snprintf(d, sizeof d, "%s/i", tu_tmpdir());
	assert_int_equal(sh("%s study gains %s --backend ipopt --vary ships.A.controller.kp=2:8 --max-evals 12 "
	                    "--no-plots -o %s",
	                    tu_abeam(), overtaking(), d),
	                 0);
	char p[1200];
	snprintf(p, sizeof p, "%s/study.json", d);
	size_t len;
	char *json = tu_read(p, &len);
	assert_non_null(json);
	assert_non_null(strstr(json, "\"backend\": \"ipopt\""));
	assert_non_null(strstr(json, "\"gradient\": \"differences\""));
	free(json);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(clearance_from_options),
		cmocka_unit_test(refusals),
		cmocka_unit_test(sigint_keeps_what_was_found),
		cmocka_unit_test(ipopt_module),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
