/*
 * test_scenario.c - the scenario loader as a hostile user meets it: every input of
 * docs/hostile-inputs.md that a scenario file can carry is refused with the file, the
 * line and column, the field and a message that says what was wanted; entries that take
 * their hull-force model from the ship file; --set overrides; the validity warnings; the
 * regular waves' length and frequency; and the shipped scenarios all load.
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

#include "scenarios/scenario.h"
#include "tests/testutil.h"

/* A one-ship scenario; @SHIP@ becomes the MARINER's file, @X@ the lines a case adds. */
static const char *const base = "name: h\n"
                                "duration: 100 s\n"
                                "ships:\n"
                                "  A:\n"
                                "    ship: @SHIP@\n"
                                "    model: slender_body\n"
                                "    initial: {x: 0 m, y: 0 m, heading: 0 deg, speed: 10 kn}\n"
                                "    controller: {type: pd, kp: 1, kd: 10 s}\n"
                                "@X@";

/* text with @X@ replaced by extra, then every @SHIP@ by ship, into a malloc'd string */
static char *replace(const char *text, const char *tok, const char *with)
{
	size_t n = 0, lt = strlen(tok);
	for (const char *p = strstr(text, tok); p; p = strstr(p + lt, tok))
		n++;
	char *out = malloc(strlen(text) + n * strlen(with) + 1), *o = out;
	for (const char *p = text; *p;) {
		if (!strncmp(p, tok, lt)) {
			o += sprintf(o, "%s", with);
			p += lt;
		} else {
			*o++ = *p++;
		}
	}
	*o = '\0';
	return out;
}

static char *expand(const char *text, const char *ship, const char *extra)
{
	char *a = replace(text, "@X@", extra), *b = replace(a, "@SHIP@", ship);
	free(a);
	return b;
}

/* A copy of base with the first occurrence of from replaced by to. */
static char *edit(const char *from, const char *to)
{
	const char *p = strstr(base, from);
	assert_non_null(p);
	size_t n = strlen(base) + strlen(to) + 1;
	char *out = malloc(n);
	snprintf(out, n, "%.*s%s%s", (int)(p - base), base, to, p + strlen(from));
	return out;
}

struct hostile {
	const char *name;  /* what is tried */
	const char *text;  /* the file, NULL: edited from base by from -> to */
	const char *from, *to;
	const char *extra; /* lines added at the end of base */
	ab_status status;  /* expected */
	int line, column;  /* expected position, 0: none */
	const char *field; /* expected field, "" none */
	const char *msg;   /* a part of the message */
};

static const struct hostile cases[] = {
	{"empty file", "", NULL, NULL, "", AB_EINPUT, 1, 1, "", "the file is empty"},
	{"binary garbage", "\x89PNG\r\n\x1a\n\xff\xfe\x01", NULL, NULL, "", AB_EINPUT, 0, 0, "", "not a text file"},
	{"deep nesting", "a: [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[", NULL, NULL,
	 "", AB_EINPUT, 1, 67, "", "nesting deeper than 64 levels"},
	{"alias bomb (billion laughs)",
	 "a: &a [x,x,x,x,x,x,x,x,x]\nb: &b [*a,*a,*a,*a,*a,*a,*a,*a,*a]\nc: &c [*b,*b,*b,*b,*b,*b,*b,*b,*b]\n"
	 "d: &d [*c,*c,*c,*c,*c,*c,*c,*c,*c]\ne: &e [*d,*d,*d,*d,*d,*d,*d,*d,*d]\n"
	 "f: &f [*e,*e,*e,*e,*e,*e,*e,*e,*e]\ng: &g [*f,*f,*f,*f,*f,*f,*f,*f,*f]\n",
	 NULL, NULL, "", AB_EINPUT, 6, 0, "", "expands to more than"},
	{"duplicate key", NULL, NULL, NULL, "name: again\n", AB_EINPUT, 9, 1, "name", "duplicate key \"name\" (first at line 1)"},
	{"number overflow", NULL, "duration: 100 s", "duration: 1e400 s", "", AB_EINPUT, 2, 11, "duration",
	 "out of the representable range"},
	{"huge number", NULL, "duration: 100 s", "duration: 1e30 s", "", AB_EINPUT, 2, 11, "duration", "must be between"},
	{"negative time", NULL, "duration: 100 s", "duration: -5 s", "", AB_EINPUT, 2, 11, "duration", "must be between"},
	{".nan", NULL, "duration: 100 s", "duration: .nan", "", AB_EINPUT, 2, 11, "duration", "not a finite number"},
	{".inf with a unit", NULL, "x: 0 m,", "x: .inf m,", "", AB_EINPUT, 7, 18, "ships.A.initial.x", "not a finite number"},
	{"nan with a unit", NULL, "speed: 10 kn", "speed: nan kn", "", AB_EINPUT, 7, 54, "ships.A.initial.speed",
	 "not a finite number"},
	{"a hex number", NULL, "kp: 1,", "kp: 0x10,", "", AB_EINPUT, 8, 32, "ships.A.controller.kp", "unknown unit"},
	{"an unknown unit", NULL, "speed: 10 kn", "speed: 10 mph", "", AB_EINPUT, 7, 54, "ships.A.initial.speed", "mph"},
	{"a wrong dimension", NULL, "speed: 10 kn", "speed: 10 m", "", AB_EINPUT, 7, 54, "ships.A.initial.speed",
	 "expected a speed"},
	{"a number without its unit", NULL, "speed: 10 kn", "speed: 10", "", AB_EINPUT, 7, 54, "ships.A.initial.speed",
	 "10 has no unit; write \"10 kn\" or \"10 m/s\""},
	{"0.5 without its unit", NULL, "speed: 10 kn", "speed: 0.5", "", AB_EINPUT, 7, 54, "ships.A.initial.speed",
	 "0.5 has no unit; write \"0.5 kn\" or \"0.5 m/s\""},
	{"a number without its unit in a list", NULL, "kd: 10 s}",
	 "kd: 10 s, course_changes: {at: [100 s, 200], to: [5 deg, 1 deg]}}", "", AB_EINPUT, 8, 74,
	 "ships.A.controller.course_changes.at[1]", "200 has no unit; write \"200 s\""},
	{"a list for the ships", "name: h\nduration: 100 s\nships: [1, 2]\n", NULL, NULL, "", AB_EINPUT, 3, 8, "ships",
	 "expected a mapping of names"},
	{"a word for a mapping", NULL, "initial: {x: 0 m, y: 0 m, heading: 0 deg, speed: 10 kn}", "initial: fast", "",
	 AB_EINPUT, 7, 14, "ships.A.initial", "got a single value"},
	{"a list for a number", NULL, "kp: 1,", "kp: [1],", "", AB_EINPUT, 8, 32, "ships.A.controller.kp", "got a list"},
	{"a number for a mapping", NULL, "controller: {type: pd, kp: 1, kd: 10 s}", "controller: 5", "", AB_EINPUT, 8,
	 17, "ships.A.controller", "got a single value"},
	{"a word for an enum", NULL, "type: pd", "type: autopilot", "", AB_EINPUT, 8, 24, "ships.A.controller.type",
	 "pd"},
	{"zero length", NULL, NULL, NULL, "    particulars: {lpp: 0 m}\n", AB_EINPUT, 9, 24, "ships.A.particulars.lpp",
	 "must be positive"},
	{"negative beam", NULL, NULL, NULL, "    particulars: {beam: -5 m}\n", AB_EINPUT, 9, 25,
	 "ships.A.particulars.beam", "must be positive"},
	{"an unknown key", NULL, NULL, NULL, "    controler: {kp: 2}\n", AB_EINPUT, 9, 5, "ships.A.controler",
	 "did you mean \"controller\""},
	{"a missing ship file", NULL, "ship: @SHIP@", "ship: nothere.yaml", "", AB_EIO, 5, 11, "ships.A.ship",
	 "cannot read the ship file"},
	{"a folder as the ship file", NULL, "ship: @SHIP@", "ship: /", "", AB_EIO, 5, 11, "ships.A.ship",
	 "cannot read the ship file"},
	{"three ships", NULL, NULL, NULL,
	 "  B:\n    ship: @SHIP@\n    initial: {x: 0 m, y: 90 m, heading: 0 deg, speed: 10 kn}\n"
	 "  C:\n    ship: @SHIP@\n    initial: {x: 0 m, y: 190 m, heading: 0 deg, speed: 10 kn}\n",
	 AB_EINPUT, 12, 3, "ships.C", "at most 2"},
	{"a tab in the indentation", "name: h\n\tduration: 5 s\n", NULL, NULL, "", AB_EINPUT, 2, 1, "", "tab"},
	{"a 5000-character key", NULL, NULL, NULL, NULL, AB_EINPUT, 9, 0, "", "YAML syntax"},
	{"waves with two lengths", NULL, NULL, NULL,
	 "environment:\n  waves: {amplitude: 1 m, length_ratio: 1, period: 9 s, heading: 180 deg}\n", AB_EINPUT, 10,
	 10, "environment.waves.length", "one of length, length_ratio and period (2 given)"},
	{"waves and a sea", NULL, NULL, NULL,
	 "environment:\n  waves: {amplitude: 1 m, length_ratio: 1, heading: 180 deg}\n"
	 "  sea: {hs: 3 m, tp: 9 s, heading: 150 deg}\n",
	 AB_EINPUT, 11, 8, "environment.sea", "not both"},
	{"a breaking sea", NULL, NULL, NULL, "environment:\n  sea: {hs: 8 m, tp: 5 s, heading: 150 deg}\n", AB_EINPUT,
	 10, 8, "environment.sea.hs", "breaks"},
	{"a sea height without its unit", NULL, NULL, NULL, "environment:\n  sea: {hs: 3, tp: 9 s, heading: 150 deg}\n",
	 AB_EINPUT, 10, 13, "environment.sea.hs", "write \"3 m\""},
	{"unrep without an approach ship", NULL, NULL, NULL, "unrep: {clearance: 40 m}\n", AB_EINPUT, 9, 8, "unrep",
	 "role approach"},
	{"the unrep law on a guide", NULL, "type: pd", "type: unrep", "", AB_EINPUT, 0, 0, "", "unrep"},
	{"course changes without their courses", NULL, "kd: 10 s}",
	 "kd: 10 s, course_changes: {at: [100 s, 200 s], to: [5 deg]}}", "", AB_EINPUT, 8, 0,
	 "ships.A.controller.course_changes.to", "one new course for each time"},
	{"course changes out of order", NULL, "kd: 10 s}", "kd: 10 s, course_changes: {at: [200 s, 100 s], to: [5 deg, 1 deg]}}",
	 "", AB_EINPUT, 8, 0, "ships.A.controller.course_changes.at[1]", "increas"},
	{"a scenario without its keys", "name: h\n", NULL, NULL, "", AB_EINPUT, 1, 1, "duration", "missing required key"},
	{"one reaction and a list of them", NULL, NULL, NULL,
	 "    failures: {rudder_jam_time: 5 s, reaction: {delay: 1 s}, reactions: [{delay: 2 s}]}\n", AB_EINPUT, 9, 0,
	 "ships.A.failures.reaction", "not both"},
	{"a counter-rudder without its angle", NULL, NULL, NULL,
	 "    failures: {rudder_jam_time: 5 s, reaction: {action: counter_rudder}}\n", AB_EINPUT, 9, 0,
	 "ships.A.failures.reaction.rudder", "counter-rudder needs the angle"},
	{"a breakaway without its offset", NULL, NULL, NULL,
	 "    failures: {hard_over_time: 5 s, reactions: [{action: breakaway}]}\n", AB_EINPUT, 9, 0,
	 "ships.A.failures.reactions[0].offset", "heading offset"},
	{"a misspelt action", NULL, NULL, NULL,
	 "    failures: {rudder_jam_time: 5 s, reaction: {action: hand_steer}}\n", AB_EINPUT, 9, 0,
	 "ships.A.failures.reaction.action", "did you mean \"hand_steering\""},
	{"a list of reactions that is not a list", NULL, NULL, NULL,
	 "    failures: {rudder_jam_time: 5 s, reactions: {action: hand_steering}}\n", AB_EINPUT, 9, 0,
	 "ships.A.failures.reactions", "expected a list"},
	{"too many reactions", NULL, NULL, NULL,
	 "    failures: {rudder_jam_time: 5 s, reactions: [{}, {}, {}, {}, {}]}\n", AB_EINPUT, 9, 0,
	 "ships.A.failures.reactions", "more than 4 entries"},
	{"a delayed helm without its delay", NULL, NULL, NULL, "    failures: {helm_delay_time: 5 s}\n", AB_EINPUT, 9,
	 0, "ships.A.failures.helm_delay", "needs its delay"},
	{"a hard over to nowhere", NULL, NULL, NULL,
	 "    failures: {hard_over_time: 5 s, hard_over_side: up}\n", AB_EINPUT, 9, 0,
	 "ships.A.failures.hard_over_side", "toward"},
	{"a safety limit in seconds", NULL, NULL, NULL, "safety: {min_clearance: 10 s}\n", AB_EINPUT, 9, 0,
	 "safety.min_clearance", "expected a length"},
	{"a rudder margin over 1", NULL, NULL, NULL, "safety: {rudder_margin: 1.5}\n", AB_EINPUT, 9, 0,
	 "safety.rudder_margin", "must be between"},
	{"a sea envelope in calm water", NULL, NULL, NULL, "plan:\n  wave_heights: [0 m, 2 m]\n", AB_EINPUT, 10, 17,
	 "plan.wave_heights", "the scenario is in calm water"},
	{"a negative wave height", NULL, NULL, NULL,
	 "environment: {waves: {amplitude: 1 m, length: 100 m, heading: 180 deg}}\nplan: {wave_heights: [-1 m, 2 m]}\n",
	 AB_EINPUT, 10, 23, "plan.wave_heights", "0 m (calm water) or more"},
	{"a clearance without relative_to", NULL, "x: 0 m, y: 0 m, heading: 0 deg, speed: 10 kn", "x: 0 m, y: 0 m, speed: 10 kn, clearance: 40 m", "  B:\n    ship: @SHIP@\n    model: slender_body\n    initial: {x: 0 m, y: 90 m, heading: 0 deg, speed: 10 kn}\n", AB_EINPUT, 7,
	 0, "ships.A.initial.clearance", "give `relative_to: NAME` too"},
	{"a ship placed from itself", NULL, "x: 0 m, y: 0 m, heading: 0 deg, speed: 10 kn", "relative_to: A, clearance: 40 m, side: port, speed: 10 kn", "  B:\n    ship: @SHIP@\n    model: slender_body\n    initial: {x: 0 m, y: 90 m, heading: 0 deg, speed: 10 kn}\n",
	 AB_EINPUT, 7, 0, "ships.A.initial.relative_to", "not itself"},
	{"a ship placed from nobody", NULL, "x: 0 m, y: 0 m, heading: 0 deg, speed: 10 kn", "relative_to: C, clearance: 40 m, side: port, speed: 10 kn", "  B:\n    ship: @SHIP@\n    model: slender_body\n    initial: {x: 0 m, y: 90 m, heading: 0 deg, speed: 10 kn}\n",
	 AB_EINPUT, 7, 0, "ships.A.initial.relative_to", "no ship `C`"},
	{"two ships placed from each other", NULL, "x: 0 m, y: 0 m, heading: 0 deg, speed: 10 kn", "relative_to: B, clearance: 40 m, side: port, speed: 10 kn",
	 "  B:\n    ship: @SHIP@\n    model: slender_body\n    initial: {relative_to: A, clearance: 40 m, side: port, speed: 10 kn}\n", AB_EINPUT, 7, 0, "ships.A.initial.relative_to", "B is placed relative to A in turn"},
	{"x beside relative_to", NULL, "x: 0 m, y: 0 m, heading: 0 deg, speed: 10 kn", "relative_to: B, x: 5 m, clearance: 40 m, side: port, speed: 10 kn", "  B:\n    ship: @SHIP@\n    model: slender_body\n    initial: {x: 0 m, y: 90 m, heading: 0 deg, speed: 10 kn}\n",
	 AB_EINPUT, 7, 0, "ships.A.initial.x", "not x and y"},
	{"relative_to without a distance", NULL, "x: 0 m, y: 0 m, heading: 0 deg, speed: 10 kn", "relative_to: B, side: port, speed: 10 kn", "  B:\n    ship: @SHIP@\n    model: slender_body\n    initial: {x: 0 m, y: 90 m, heading: 0 deg, speed: 10 kn}\n", AB_EINPUT, 7, 0,
	 "ships.A.initial.clearance", "not neither"},
	{"relative_to with both distances", NULL, "x: 0 m, y: 0 m, heading: 0 deg, speed: 10 kn",
	 "relative_to: B, clearance: 40 m, separation: 60 m, side: port, speed: 10 kn", "  B:\n    ship: @SHIP@\n    model: slender_body\n    initial: {x: 0 m, y: 90 m, heading: 0 deg, speed: 10 kn}\n", AB_EINPUT, 7, 0,
	 "ships.A.initial.separation", "not both"},
	{"relative_to without a side", NULL, "x: 0 m, y: 0 m, heading: 0 deg, speed: 10 kn", "relative_to: B, clearance: 40 m, speed: 10 kn", "  B:\n    ship: @SHIP@\n    model: slender_body\n    initial: {x: 0 m, y: 90 m, heading: 0 deg, speed: 10 kn}\n", AB_EINPUT, 7, 0,
	 "ships.A.initial.side", "side: starboard"},
	{"a heading and a course", NULL, "x: 0 m, y: 0 m, heading: 0 deg, speed: 10 kn", "x: 0 m, y: 0 m, heading: 0 deg, course: 090 deg, speed: 10 kn", "",
	 AB_EINPUT, 7, 0, "ships.A.initial.course", "not both"},
	{"a course past 360 deg", NULL, "x: 0 m, y: 0 m, heading: 0 deg, speed: 10 kn", "x: 0 m, y: 0 m, course: 400 deg, speed: 10 kn", "", AB_EINPUT, 7, 0,
	 "ships.A.initial.course", "must be between"},
};

static void test_hostile_inputs(void **state)
{
	(void)state;
	const char *ship = tu_src("scenarios/ships/mariner.yaml");
	char shipbuf[1024];
	snprintf(shipbuf, sizeof shipbuf, "%s", ship);
	char longkey[5100];
	memset(longkey, 'k', 5000);
	snprintf(longkey + 5000, sizeof longkey - 5000, ": 1\n");
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		const struct hostile *c = &cases[i];
		char *raw = c->text ? strdup(c->text) : c->from ? edit(c->from, c->to) : strdup(base);
		char *text = expand(raw, shipbuf, c->extra ? c->extra : longkey);
		const char *path = tu_write((int)(i % 8), "s.yaml", text);
		struct scenario *sc = calloc(1, sizeof *sc);
		ab_error e;
		ab_error_clear(&e);
		ab_status s = scenario_load(path, NULL, 0, sc, &e);
		char all[2048];
		ab_error_format(&e, all, sizeof all);
		if (s != c->status || !strstr(all, c->msg))
			fail_msg("%s: status %s, expected %s; message: %s", c->name, ab_status_name(s),
			         ab_status_name(c->status), all);
		/* the position is in the file the user wrote */
		if (c->line) {
			if (strcmp(e.file, path) || e.line != c->line || (c->column && e.column != c->column))
				fail_msg("%s: at %s:%d:%d, expected line %d column %d: %s", c->name, e.file, e.line, e.column,
				         c->line, c->column, all);
		}
		if (c->field[0] && strcmp(e.field, c->field))
			fail_msg("%s: field \"%s\", expected \"%s\"", c->name, e.field, c->field);
		free(sc);
		free(text);
		free(raw);
	}
}

static struct scenario *load(const char *text, const struct shipfile_set *sets, size_t n, ab_error *e)
{
	const char *path = tu_write(0, "s.yaml", text);
	struct scenario *sc = calloc(1, sizeof *sc);
	ab_error_clear(e);
	if (scenario_load(path, sets, n, sc, e)) {
		free(sc);
		return NULL;
	}
	return sc;
}

static void test_model_from_the_ship_file(void **state)
{
	(void)state;
	/* an entry that does not say `model:` takes the ship file's (the MARINER's is the
	 * derivative set), with the set's data from the file */
	char *raw = edit("    model: slender_body\n", "    model: derivative\n    derivative: {surge: propeller}\n");
	char *text = expand(raw, tu_src("scenarios/ships/mariner.yaml"), "");
	char *noline = edit("    model: slender_body\n", "    derivative: {surge: propeller}\n");
	char *text2 = expand(noline, tu_src("scenarios/ships/mariner.yaml"), "");
	ab_error e;
	struct scenario *a = load(text, NULL, 0, &e), *b = load(text2, NULL, 0, &e);
	if (!a || !b)
		fail_msg("%s", e.msg);
	assert_int_equal(b->ships[0].ship.model, SHIP_MODEL_DERIVATIVE);
	assert_true(b->ships[0].ship.deriv.u0 > 7.0);
	assert_memory_equal(&a->ships[0].ship, &b->ships[0].ship, sizeof a->ships[0].ship);
	/* asking for a model whose data no file gives is refused at the entry's `model:` */
	char *mmg = edit("model: slender_body", "model: mmg");
	char *text3 = expand(mmg, tu_src("scenarios/ships/mariner.yaml"), "");
	assert_null(load(text3, NULL, 0, &e));
	assert_int_equal(e.line, 6);
	assert_non_null(strstr(e.msg, "needs its data under `mmg:`"));
	free(a);
	free(b);
	free(raw);
	free(text);
	free(noline);
	free(text2);
	free(mmg);
	free(text3);
}

static void test_wave_length(void **state)
{
	(void)state;
	/* each of length, length_ratio and period gives the wave length and frequency of deep
	 * water, omega^2 = 2 pi g / lambda (docs/theory/waves.md eq. 1), written out here;
	 * a few roundings each: 1e-12 relative */
	static const char *const waves[3] = {"{amplitude: 1 m, length: 120 m, heading: 180 deg}",
	                                     "{amplitude: 1 m, length_ratio: 0.5, heading: 180 deg}",
	                                     "{amplitude: 1 m, period: 8 s, heading: 180 deg}"};
	for (int k = 0; k < 3; k++) {
		char extra[160];
		snprintf(extra, sizeof extra, "environment:\n  waves: %s\n", waves[k]);
		char *text = expand(base, tu_src("scenarios/ships/mariner.yaml"), extra);
		ab_error e;
		struct scenario *sc = load(text, NULL, 0, &e);
		if (!sc)
			fail_msg("%s", e.msg);
		double g = 9.80665, lpp = sc->ships[0].ship.p.lpp, om = 0.0, lambda = scenario_wave_length(sc, &om);
		double want = k == 0 ? 120.0 : k == 1 ? 0.5 * lpp : g * 64.0 / (2.0 * M_PI);
		tu_assert_rel(lambda, want, 1e-12);
		tu_assert_rel(om * om, 2.0 * M_PI * g / want, 1e-12);
		if (k == 2)
			tu_assert_rel(om, 2.0 * M_PI / 8.0, 1e-12);
		free(sc);
		free(text);
	}
	/* no waves: block, no wave length */
	char *text = expand(base, tu_src("scenarios/ships/mariner.yaml"), "");
	ab_error e;
	struct scenario *sc = load(text, NULL, 0, &e);
	if (!sc)
		fail_msg("%s", e.msg);
	double om = 0.0;
	assert_true(isnan(scenario_wave_length(sc, &om)) && isnan(om));
	free(sc);
	free(text);
}

static void test_sets(void **state)
{
	(void)state;
	char *text = expand(base, tu_src("scenarios/ships/mariner.yaml"), "");
	ab_error e;
	struct shipfile_set ok[] = {{"ships.A.controller.kp", "3"}, {"ships.A.rudder.max_rate", "2.5 deg/s"},
	                            {"duration", "20 min"}};
	struct scenario *sc = load(text, ok, 3, &e);
	if (!sc)
		fail_msg("%s", e.msg);
	assert_true(sc->ships[0].ctl.kp == 3.0);
	tu_assert_near(sc->ships[0].ship.rudder.max_rate, 2.5 * AB_DEG, 1e-15);
	assert_true(sc->duration == 1200.0);
	free(sc);
	/* a path that does not exist: the nearest one that does */
	struct shipfile_set bad[] = {{"ships.A.controler.kp", "3"}};
	assert_null(load(text, bad, 1, &e));
	assert_int_equal(e.status, AB_EINPUT);
	assert_non_null(strstr(e.msg, "did you mean \"controller\""));
	struct shipfile_set badv[] = {{"ships.A.rudder.max_rate", "0 deg/s"}};
	assert_null(load(text, badv, 1, &e));
	assert_non_null(strstr(e.msg, "must be between"));
	/* a bare number meets the file's rule: refused with the fix, --set PATH as the place */
	struct shipfile_set bare[] = {{"ships.A.rudder.max_rate", "2.5"}};
	assert_null(load(text, bare, 1, &e));
	char all[1024];
	ab_error_format(&e, all, sizeof all);
	assert_string_equal(all, "--set ships.A.rudder.max_rate: ships.A.rudder.max_rate: 2.5 has no unit; "
	                         "write \"2.5 deg/s\" or \"2.5 rad/s\"");
	struct shipfile_set bady[] = {{"ships.A.initial.speed", "[1"}};
	assert_null(load(text, bady, 1, &e));
	assert_non_null(strstr(e.msg, "YAML syntax"));
	free(text);
}

/* A bare 0 is zero in every unit: taken for any quantity, in the file, in a list and in
 * --set; a bare non-zero number, 0.5 too, is still refused. */
static void test_bare_zero(void **state)
{
	(void)state;
	char *zeros = edit("initial: {x: 0 m, y: 0 m, heading: 0 deg, speed: 10 kn}",
	                   "initial: {x: 0, y: -0.0, heading: 0e0, speed: 10 kn}");
	char *ed = replace(zeros, "kd: 10 s}", "kd: 10 s, course_changes: {at: [0, 50 s], to: [0, 5 deg]}}");
	char *text = expand(ed, tu_src("scenarios/ships/mariner.yaml"), "");
	ab_error e;
	struct shipfile_set set[] = {{"ships.A.controller.kd", "0"}};
	struct scenario *sc = load(text, set, 1, &e);
	if (!sc)
		fail_msg("%s", e.msg);
	assert_true(sc->ships[0].init.x == 0.0 && sc->ships[0].init.y == 0.0 && sc->ships[0].init.heading == 0.0);
	assert_true(sc->ships[0].ctl.kd == 0.0);
	free(sc);
	struct shipfile_set half[] = {{"ships.A.controller.kd", "0.5"}};
	assert_null(load(text, half, 1, &e));
	assert_string_equal(e.msg, "0.5 has no unit; write \"0.5 s\"");
	free(zeros);
	free(ed);
	free(text);
}

static void test_validity_warnings(void **state)
{
	(void)state;
	const char *ship = tu_src("scenarios/ships/mariner.yaml");
	ab_error e;
	/* within the ranges: no warning */
	char *text = expand(base, ship, "");
	struct scenario *sc = load(text, NULL, 0, &e);
	assert_non_null(sc);
	assert_int_equal(sc->nwarnings, 0);
	free(sc);
	free(text);
	/* 25 kn on a 161 m hull is Fn 0.32; the derivative set 67 % from its 15 kn */
	char *raw = edit("speed: 10 kn", "speed: 25 kn");
	text = expand(raw, ship, "");
	struct shipfile_set d[] = {{"ships.A.model", "derivative"}, {"ships.A.derivative.surge", "propeller"}};
	sc = load(text, d, 2, &e);
	if (!sc)
		fail_msg("%s", e.msg);
	assert_int_equal(sc->nwarnings, 2);
	assert_int_equal(sc->warnings[0].status, AB_OK);
	assert_int_equal(sc->warnings[0].line, 7);
	assert_string_equal(sc->warnings[0].field, "ships.A.initial.speed");
	assert_non_null(strstr(sc->warnings[0].msg, "Froude number 0.32"));
	assert_non_null(strstr(sc->warnings[1].msg, "the 15.0 kn the derivative set is written about"));
	free(sc);
	free(text);
	free(raw);
	/* shallow water: 10 kn in 5 m is a depth Froude number of 0.73 */
	text = expand(base, ship, "environment: {depth: 5 m}\n");
	sc = load(text, NULL, 0, &e);
	if (!sc)
		fail_msg("%s", e.msg);
	assert_int_equal(sc->nwarnings, 2);
	assert_non_null(strstr(sc->warnings[0].msg, "depth Froude number 0.73"));
	assert_non_null(strstr(sc->warnings[1].msg, "less than A's draft 8.23 m: its keel is below the sea bed"));
	free(sc);
	free(text);
	/* the ship file's own warnings come with the scenario's, under the entry's path */
	text = expand(base, ship, "");
	struct shipfile_set r[] = {{"ships.A.rudder.area", "2 m^2"}};
	sc = load(text, r, 1, &e);
	if (!sc)
		fail_msg("%s", e.msg);
	assert_int_equal(sc->nwarnings, 1);
	assert_int_equal(sc->warnings[0].status, AB_OK);
	assert_string_equal(sc->warnings[0].field, "ships.A.rudder.area");
	assert_non_null(strstr(sc->warnings[0].msg, "the rudder area is 0.15 % of L T"));
	free(sc);
	free(text);
}

/* base with its A edited (from -> to) and the lines of a ship B (B's ship file @SHIP@)
 * added, loaded; NULL with e filled when refused. */
static struct scenario *load_pair(const char *from, const char *to, const char *b_lines, ab_error *e)
{
	char *raw = edit(from, to), *text = expand(raw, tu_src("scenarios/ships/mariner.yaml"), b_lines);
	struct scenario *sc = load(text, NULL, 0, e);
	free(text);
	free(raw);
	return sc;
}

/* Ships placed as a bridge team gives it, against hand-computed positions: B on course 090
 * (east, heading -90 deg: x is north, y west) at the origin; A 45 m hull to hull on B's
 * starboard side (south, -x) and 370 m astern (west, +y), on B's heading. The MARINER's
 * beam is 23.17 m, so the centrelines are 45 + 23.17 = 68.17 m apart. A study's change of
 * the clearance moves A with it (scenario_place), and A's derived y is not a field to vary. */
static void test_placement(void **state)
{
	(void)state;
	ab_error e;
	const char *at = "x: 0 m, y: 0 m, heading: 0 deg, speed: 10 kn";
	const char *b = "  B:\n    ship: @SHIP@\n    model: slender_body\n"
	                "    initial: {x: 0 m, y: 0 m, course: 090 deg, speed: 10 kn}\n";
	struct scenario *sc =
	    load_pair(at, "relative_to: B, clearance: 45 m, side: starboard, stagger: -370 m, speed: 10 kn", b, &e);
	if (!sc)
		fail_msg("%s", e.msg);
	const struct scenario_initial *a = &sc->ships[0].init, *bi = &sc->ships[1].init;
	tu_assert_near(bi->heading, -0.5 * AB_PI, 1e-15);
	tu_assert_near(a->x, -68.17, 1e-9); /* 1e-9 m: round-off of the sums above */
	tu_assert_near(a->y, 370.0, 1e-9);
	tu_assert_near(a->heading, bi->heading, 0.0);
	assert_int_equal(sc->nwarnings, 0);
	/* the clearance changed as a study changes it: the place follows */
	sc->ships[0].init.clearance = 55.0;
	scenario_place(sc);
	tu_assert_near(sc->ships[0].init.x, -78.17, 1e-9);
	free(sc);
	/* by separation, to port, ahead: 60 m centreline to centreline north of B, 100 m east */
	sc = load_pair(at, "relative_to: B, separation: 60 m, side: port, stagger: 100 m, speed: 10 kn", b, &e);
	if (!sc)
		fail_msg("%s", e.msg);
	tu_assert_near(sc->ships[0].init.x, 60.0, 1e-9);
	tu_assert_near(sc->ships[0].init.y, -100.0, 1e-9);
	free(sc);
	/* a --set of a derived coordinate is refused at the loader */
	char *raw = edit(at, "relative_to: B, clearance: 45 m, side: starboard, speed: 10 kn");
	char *text = expand(raw, tu_src("scenarios/ships/mariner.yaml"), b);
	struct shipfile_set y[] = {{"ships.A.initial.y", "5 m"}};
	assert_null(load(text, y, 1, &e));
	assert_string_equal(e.field, "ships.A.initial.y");
	free(text);
	free(raw);
}

/* Set-ups the roles or the water contradict are named (and still load). */
static void test_setup_warnings(void **state)
{
	(void)state;
	ab_error e;
	/* an approach ship slower than its guide, astern of it, and on a crossing course */
	struct scenario *sc = load_pair(
	    "initial: {x: 0 m, y: 0 m, heading: 0 deg, speed: 10 kn}\n    controller: {type: pd, kp: 1, kd: 10 s}",
	    "role: approach\n    initial: {x: -500 m, y: 0 m, heading: 40 deg, speed: 8 kn}\n    controller: {type: unrep}",
	    "  B:\n    ship: @SHIP@\n    model: slender_body\n    role: guide\n"
	    "    initial: {x: 0 m, y: 63.14 m, heading: 0 deg, speed: 10 kn}\n"
	    "unrep: {clearance: 40 m}\nenvironment: {depth: 20 m}\n",
	    &e);
	if (!sc)
		fail_msg("%s", e.msg);
	char all[4096] = "";
	for (int i = 0; i < sc->nwarnings; i++) {
		strcat(all, sc->warnings[i].field);
		strcat(all, ": ");
		strcat(all, sc->warnings[i].msg);
		strcat(all, "\n");
	}
	assert_int_equal(sc->nwarnings, 3);
	/* 20 m over the MARINER's 8.23 m draft is 2.43 drafts */
	assert_non_null(strstr(all, "environment.depth: the depth 20.00 m is 2.43 times A's draft"));
	assert_non_null(strstr(all, "ships.A.initial.speed: the approach ship A (8.0 kn) starts astern"));
	assert_non_null(strstr(all, "ships.A.initial.heading: the approach ship A heads 40 deg off its guide B"));
	free(sc);
	/* an overtaking that opens: the overtaking ship astern and slower */
	sc = load_pair("initial: {x: 0 m, y: 0 m, heading: 0 deg, speed: 10 kn}",
	               "role: overtaking\n    initial: {x: -500 m, y: 0 m, heading: 0 deg, speed: 8 kn}",
	               "  B:\n    ship: @SHIP@\n    model: slender_body\n    role: overtaken\n"
	               "    initial: {x: 0 m, y: 90 m, heading: 0 deg, speed: 10 kn}\n",
	               &e);
	if (!sc)
		fail_msg("%s", e.msg);
	assert_int_equal(sc->nwarnings, 1);
	assert_non_null(strstr(sc->warnings[0].msg, "the ships open, and there is no overtaking"));
	free(sc);
}

/* Failures, a list of reactions and the safety limits, by their paths. */
static void test_failures_and_safety(void **state)
{
	(void)state;
	char *text = expand(base, tu_src("scenarios/ships/mariner.yaml"),
	                    "    failures:\n"
	                    "      hard_over_time: 100 s\n"
	                    "      hard_over_side: away\n"
	                    "      gyro_fault_time: 300 s\n"
	                    "      reactions:\n"
	                    "        - {action: hand_steering, delay: 20 s, rate: 0.5}\n"
	                    "        - {action: turn_away, delay: 45 s, offset: 10 deg}\n"
	                    "safety: {min_clearance: 12 m, time_to_react: 1 min}\n");
	ab_error e;
	struct scenario *sc = load(text, NULL, 0, &e);
	if (!sc)
		fail_msg("%s", e.msg);
	const struct ctl_failures *f = &sc->ships[0].fail;
	tu_assert_near(f->hard_over_time, 100.0, 0.0);
	assert_int_equal(f->hard_over_side, CTL_SIDE_AWAY);
	tu_assert_near(f->gyro_fault_time, 300.0, 0.0);
	assert_true(isnan(f->gyro_error) && isnan(f->rudder_jam_time) && isnan(f->helm_delay_time));
	assert_int_equal(f->nreactions, 2);
	assert_int_equal(f->reaction[1].action, CTL_ACT_TURN_AWAY);
	tu_assert_near(f->reaction[1].offset, 10 * AB_DEG, 1e-15);
	tu_assert_near(f->reaction[0].rate, 0.5, 0.0);
	assert_true(sc->safety.given);
	tu_assert_near(sc->safety.min_clearance, 12.0, 0.0);
	tu_assert_near(sc->safety.time_to_react, 60.0, 0.0);
	assert_true(isnan(sc->safety.rudder_margin));
	const schema_field *fd;
	void *v;
	assert_int_equal(schema_lookup(&scenario_schema, sc, "ships.A.failures.reactions[1].delay", &fd, &v, &e), AB_OK);
	tu_assert_near(*(double *)v, 45.0, 0.0);
	assert_int_equal(schema_lookup(&scenario_schema, sc, "ships.A.failures.reactions[2].delay", &fd, &v, &e),
	                 AB_EUSAGE);
	assert_non_null(strstr(e.msg, "out of range"));
	/* a single reaction is the list's first; an override of the whole list by --set */
	free(sc);
	free(text);
	text = expand(base, tu_src("scenarios/ships/mariner.yaml"),
	              "    failures: {rudder_jam_time: 5 s, reaction: {action: stop_engine, delay: 1 min}}\n");
	struct shipfile_set sets[] = {{"ships.A.failures.rudder_jam_angle", "10 deg"}};
	sc = load(text, sets, 1, &e);
	if (!sc)
		fail_msg("%s", e.msg);
	assert_int_equal(sc->ships[0].fail.nreactions, 1);
	assert_int_equal(sc->ships[0].fail.reaction[0].action, CTL_ACT_STOP_ENGINE);
	tu_assert_near(sc->ships[0].fail.reaction[0].delay, 60.0, 0.0);
	tu_assert_near(sc->ships[0].fail.rudder_jam_angle, 10 * AB_DEG, 1e-15);
	assert_false(sc->safety.given);
	tu_assert_near(sc->safety.min_clearance, 0.0, 0.0); /* without the block: contact */
	free(sc);
	free(text);
}

static void test_library_loads(void **state)
{
	(void)state;
	const char *files[] = {"scenarios/library/overtaking.yaml", "scenarios/library/overtaking-rudder-failure.yaml",
	                       "scenarios/library/unrep-calm.yaml", "scenarios/library/unrep-waves.yaml",
	                       "scenarios/library/unrep-sea-state.yaml", "scenarios/library/unrep-shaft-loss.yaml"};
	for (int i = 0; i < 6; i++) {
		struct scenario *sc = calloc(1, sizeof *sc);
		ab_error e;
		if (scenario_load(tu_src(files[i]), NULL, 0, sc, &e))
			fail_msg("%s: %s", files[i], e.msg);
		assert_int_equal(sc->nships, 2);
		assert_int_equal(sc->nwarnings, 0);
		free(sc);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_hostile_inputs),
		cmocka_unit_test(test_model_from_the_ship_file),
		cmocka_unit_test(test_sets),
		cmocka_unit_test(test_wave_length),
		cmocka_unit_test(test_bare_zero),
		cmocka_unit_test(test_validity_warnings),
		cmocka_unit_test(test_placement),
		cmocka_unit_test(test_setup_warnings),
		cmocka_unit_test(test_failures_and_safety),
		cmocka_unit_test(test_library_loads),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
