/*
 * test_errors.c - every error of a file at once: the loaders (schema_bind_all,
 * shipfile_load_all, scenario_load_all) report each independent mistake of a ship file
 * and of a scenario at its own line and column, in file order, up to SCHEMA_MAX_ERRORS;
 * they stop where going on would be meaningless; the first error stays the one the
 * ab_error holds; mistakes in --set overrides are gathered with the file's; the
 * missing-hull messages name every way to give a hull; and
 * `abeam check` prints them all with their count.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scenarios/scenario.h"
#include "scenarios/shipfile.h"
#include "tests/testutil.h"

/* text with the first occurrence of from replaced by to (malloc'd); fails when absent */
static char *edit(const char *text, const char *from, const char *to)
{
	const char *p = strstr(text, from);
	if (!p)
		fail_msg("\"%s\" is not in the text", from);
	size_t n = strlen(text) + strlen(to) + 1;
	char *out = malloc(n);
	snprintf(out, n, "%.*s%s%s", (int)(p - text), text, to, p + strlen(from));
	return out;
}

/* text with the part from the first `from` up to the `upto` after it replaced by with
 * (malloc'd); fails when either is absent */
static char *splice(const char *text, const char *from, const char *upto, const char *with)
{
	const char *a = strstr(text, from), *b = a ? strstr(a, upto) : NULL;
	if (!b)
		fail_msg("\"%s\" ... \"%s\" is not in the text", from, upto);
	size_t n = strlen(text) + strlen(with) + 1;
	char *out = malloc(n);
	snprintf(out, n, "%.*s%s%s", (int)(a - text), text, with, b);
	return out;
}

/* The 1-based line and column of the first occurrence of needle in text. */
static void pos_of(const char *text, const char *needle, int *line, int *col)
{
	const char *p = strstr(text, needle);
	if (!p)
		fail_msg("\"%s\" is not in the text", needle);
	*line = 1;
	const char *start = text;
	for (const char *c = text; c < p; c++)
		if (*c == '\n') {
			(*line)++;
			start = c + 1;
		}
	*col = (int)(p - start) + 1;
}

/* One expected error: the text it is at (its first occurrence), the field, a part of
 * the message. */
struct want {
	const char *at, *field, *msg;
};

static void expect_list(const struct schema_errors *all, const ab_error *first, const char *text,
                        const char *path, const struct want *w, int n)
{
	if (all->n != n) {
		for (int i = 0; i < all->n; i++) {
			char buf[2048];
			print_message("  %s\n", ab_error_format(&all->list[i], buf, sizeof buf));
		}
		fail_msg("%d errors, expected %d", all->n, n);
	}
	assert_int_equal(all->capped, 0);
	for (int i = 0; i < n; i++) {
		const ab_error *e = &all->list[i];
		int line, col;
		pos_of(text, w[i].at, &line, &col);
		char buf[2048];
		ab_error_format(e, buf, sizeof buf);
		if (e->status != AB_EINPUT || strcmp(e->file, path) || e->line != line || e->column != col ||
		    strcmp(e->field, w[i].field) || !strstr(e->msg, w[i].msg))
			fail_msg("error %d: %s; expected %s:%d:%d: %s: ...%s...", i, buf, path, line, col, w[i].field,
			         w[i].msg);
	}
	/* the first is the one the ab_error holds, so callers that read only it see no change */
	assert_int_equal(first->status, AB_EINPUT);
	assert_int_equal(first->line, all->list[0].line);
	assert_int_equal(first->column, all->list[0].column);
	assert_string_equal(first->field, all->list[0].field);
	assert_string_equal(first->msg, all->list[0].msg);
}

static char *mariner_text(void)
{
	char *t = tu_read(tu_src("scenarios/ships/mariner.yaml"), NULL);
	assert_non_null(t);
	return t;
}

/* Loads a ship file's text with and without the list; the first error must be the same. */
static ab_status load_ship(const char *text, const char **path, struct schema_errors *all, ab_error *e)
{
	*path = tu_write(0, "ship.yaml", text);
	struct ship_def *sd = calloc(1, sizeof *sd);
	ab_error one;
	ab_error_clear(&one);
	ab_status s1 = shipfile_load(*path, NULL, 0, true, sd, &one);
	ab_error_clear(e);
	memset(all, 0, sizeof *all);
	ab_status s = shipfile_load_all(*path, NULL, 0, true, sd, all, e);
	free(sd);
	assert_int_equal(s, s1);
	assert_string_equal(e->msg, one.msg);
	assert_int_equal(e->line, one.line);
	return s;
}

/* A ship file with four independent mistakes: a bare number, an unknown key, a value
 * out of range, a misspelt choice: all four, in file order, each at its own place. */
static void test_ship_file_four_mistakes(void **state)
{
	(void)state;
	char *m = mariner_text();
	char *a = edit(m, "  beam: 23.17 m", "  beam: 23.17");
	char *b = edit(a, "  draft: 8.23 m\n", "  draft: 8.23 m\n  colour: red\n");
	char *c = edit(b, "  aspect_ratio: 1.2", "  aspect_ratio: 9");
	char *text = edit(c, "  mode: frozen", "  mode: frozn");
	const char *path;
	struct schema_errors all;
	ab_error e;
	assert_int_equal(load_ship(text, &path, &all, &e), AB_EINPUT);
	const struct want w[] = {
		{"23.17\n", "particulars.beam", "23.17 has no unit; write \"23.17 m\""},
		{"colour", "particulars.colour", "unknown key \"colour\""},
		{"9\n", "rudder.aspect_ratio", "must be between 0.3 and 6, got 9"},
		{"frozn", "roll.mode", "unknown choice \"frozn\" (did you mean \"frozen\"?)"},
	};
	expect_list(&all, &e, text, path, w, 4);
	free(text);
	free(c);
	free(b);
	free(a);
	free(m);
}

/* Thirty unknown keys: twenty reported (SCHEMA_MAX_ERRORS), in order, and capped set. */
static void test_capped_at_twenty(void **state)
{
	(void)state;
	char *m = mariner_text();
	size_t n = strlen(m) + 30 * 32 + 1;
	char *text = malloc(n);
	size_t k = (size_t)snprintf(text, n, "%s\n", m);
	for (int i = 0; i < 30; i++)
		k += (size_t)snprintf(text + k, n - k, "bogus_%02d: 1\n", i);
	const char *path;
	struct schema_errors all;
	ab_error e;
	assert_int_equal(load_ship(text, &path, &all, &e), AB_EINPUT);
	assert_int_equal(SCHEMA_MAX_ERRORS, 20);
	assert_int_equal(all.n, SCHEMA_MAX_ERRORS);
	assert_int_equal(all.capped, 1);
	for (int i = 0; i < all.n; i++) {
		char key[32];
		snprintf(key, sizeof key, "bogus_%02d", i);
		int line, col;
		pos_of(text, key, &line, &col);
		assert_string_equal(all.list[i].field, key);
		assert_int_equal(all.list[i].line, line);
		assert_int_equal(all.list[i].column, col);
	}
	free(text);
	free(m);
}

/* Where going on means nothing: a file that is not YAML gives its one error and no
 * list; a block of the wrong type is one error, not one per key it lacks; a cross-field
 * check (the missing hull) is skipped when a field failed. */
static void test_stops(void **state)
{
	(void)state;
	const char *path;
	struct schema_errors all;
	ab_error e;
	assert_int_equal(load_ship("name: x\nparticulars: [\n", &path, &all, &e), AB_EINPUT);
	assert_int_equal(all.n, 1); /* that one error, and no other */
	assert_non_null(strstr(e.msg, "YAML"));
	assert_string_equal(all.list[0].msg, e.msg);

	char *m = mariner_text();
	char *text = splice(m, "rudder:\n", "propeller:", "rudder: 5\n");
	char *text2 = edit(text, "  lpp: 160.93 m", "  lpp: 160.93 kn");
	assert_int_equal(load_ship(text2, &path, &all, &e), AB_EINPUT);
	const struct want w[] = {
		{"160.93 kn", "particulars.lpp", "expected a length"},
		{"5\n", "rudder", "expected a mapping of keys (rudder), got a single value"},
	};
	expect_list(&all, &e, text2, path, w, 2);

	/* no hull and an unknown key: the key alone (check_ship's missing hull is skipped) */
	char *nohull = splice(m, "hull:\n", "rudder:\n", "");
	char *bad = edit(nohull, "  draft: 8.23 m\n", "  draft: 8.23 m\n  colour: red\n");
	assert_int_equal(load_ship(bad, &path, &all, &e), AB_EINPUT);
	const struct want w2[] = {{"colour", "particulars.colour", "unknown key"}};
	expect_list(&all, &e, bad, path, w2, 1);
	free(bad);
	free(nohull);
	free(text2);
	free(text);
	free(m);
}

/* The hull missing three ways: each message names every way to give one (a table, a
 * parabolic or a coefficient form, the offsets), at the file's top, at `hull:`'s
 * mapping, at the empty `sectional_area:`. */
static void test_missing_hull(void **state)
{
	(void)state;
	char *m = mariner_text();
	const char *repl[] = {"", "hull:\n  waterline: {x: [-80 m, 0, 80 m], half_breadth: [0, 11 m, 0]}\n",
	                      "hull:\n  sectional_area: {}\n"};
	const char *fields[] = {"hull", "hull.sectional_area", "hull.sectional_area"};
	const char *at[] = {"name:", "waterline: {x", "{}"};
	for (int i = 0; i < 3; i++) {
		char *t2 = splice(m, "hull:\n", "rudder:\n", repl[i]);
		const char *path;
		struct schema_errors all;
		ab_error e;
		assert_int_equal(load_ship(t2, &path, &all, &e), AB_EINPUT);
		assert_int_equal(all.n, 1); /* a check across fields: in the list too, alone */
		assert_string_equal(all.list[0].msg, e.msg);
		int line, col;
		pos_of(t2, at[i], &line, &col);
		char buf[2048];
		ab_error_format(&e, buf, sizeof buf);
		if (e.line != line || e.column != col || strcmp(e.field, fields[i]))
			fail_msg("case %d: %s; expected line %d column %d field %s", i, buf, line, col, fields[i]);
		const char *ways[] = {"sectional_area:` table", "`x` and `area`", "form: parabolic", "midship_area",
		                      "form: coefficients", "cb, cp, cm, cwp, lcb", "`offsets:`"};
		for (size_t k = 0; k < sizeof ways / sizeof ways[0]; k++)
			if (!strstr(e.msg, ways[k]))
				fail_msg("case %d: \"%s\" is not in: %s", i, ways[k], e.msg);
		free(t2);
	}
	free(m);
}

/* A scenario with four independent mistakes, in the scenario and in a ship entry. */
static void test_scenario_four_mistakes(void **state)
{
	(void)state;
	char text[2048];
	snprintf(text, sizeof text,
	         "name: h\n"
	         "duration: 1e6 s\n"
	         "ships:\n"
	         "  A:\n"
	         "    ship: %s\n"
	         "    role: overtakng\n"
	         "    model: slender_body\n"
	         "    initial: {x: 0 m, y: 0 m, heading: 0 deg, speed: 10}\n"
	         "    controller: {type: pd, kp: 1, kd: 10 s}\n"
	         "    colour: red\n",
	         tu_src("scenarios/ships/mariner.yaml"));
	const char *path = tu_write(0, "s.yaml", text);
	struct scenario *sc = calloc(1, sizeof *sc);
	ab_error one, e;
	ab_error_clear(&one);
	ab_error_clear(&e);
	assert_int_equal(scenario_load(path, NULL, 0, sc, &one), AB_EINPUT);
	struct schema_errors all = {0};
	assert_int_equal(scenario_load_all(path, NULL, 0, sc, &all, &e), AB_EINPUT);
	assert_string_equal(e.msg, one.msg);
	const struct want w[] = {
		{"1e6 s", "duration", "must be between"},
		{"overtakng", "ships.A.role", "unknown choice \"overtakng\" (did you mean \"overtaking\"?)"},
		{"10}", "ships.A.initial.speed", "10 has no unit"},
		{"colour", "ships.A.colour", "unknown key \"colour\""},
	};
	expect_list(&all, &e, text, path, w, 4);
	free(sc);
}

/* Mistakes in the --set overrides are gathered with the file's, named by their --set. */
static void test_set_overrides(void **state)
{
	(void)state;
	const struct shipfile_set sets[] = {{"rudder.area", "25"}, {"rudder.aera", "1 m^2"}};
	struct ship_def *sd = calloc(1, sizeof *sd);
	struct schema_errors all = {0};
	ab_error e;
	ab_error_clear(&e);
	assert_int_equal(shipfile_load_all(tu_src("scenarios/ships/mariner.yaml"), sets, 2, false, sd, &all, &e),
	                 AB_EINPUT);
	free(sd);
	assert_int_equal(all.n, 2);
	assert_string_equal(all.list[0].field, "rudder.area");
	assert_string_equal(all.list[0].file, "--set rudder.area");
	assert_non_null(strstr(all.list[0].msg, "25 has no unit"));
	assert_string_equal(all.list[1].field, "rudder.aera");
	assert_non_null(strstr(all.list[1].msg, "unknown key \"aera\" (did you mean \"area\"?)"));
	assert_string_equal(e.msg, all.list[0].msg);
}

/* `abeam check` prints every error, one a line, then their count; exit code 2. */
static void test_check_prints_all(void **state)
{
	(void)state;
	char *m = mariner_text();
	char *a = edit(m, "  beam: 23.17 m", "  beam: 23.17");
	char *text = edit(a, "  mode: frozen", "  mode: frozn");
	const char *path = tu_write(1, "two.yaml", text);
	static char out[16384];
	assert_int_equal(tu_runf(out, sizeof out, "%s check %s", tu_abeam(), path), 2);
	int l1, c1, l2, c2;
	pos_of(text, "23.17\n", &l1, &c1);
	pos_of(text, "frozn", &l2, &c2);
	char w1[512], w2[512];
	snprintf(w1, sizeof w1, "abeam: %s:%d:%d: particulars.beam: 23.17 has no unit", path, l1, c1);
	snprintf(w2, sizeof w2, "abeam: %s:%d:%d: roll.mode: unknown choice", path, l2, c2);
	const char *p1 = strstr(out, w1), *p2 = strstr(out, w2), *p3 = strstr(out, "abeam: 2 errors\n");
	if (!p1 || !p2 || !p3 || !(p1 < p2 && p2 < p3))
		fail_msg("expected, in order:\n%s\n%s\nabeam: 2 errors\ngot:\n%s", w1, w2, out);
	/* one error: as before, no count */
	char *one = edit(m, "  beam: 23.17 m", "  beam: 23.17");
	path = tu_write(2, "one.yaml", one);
	assert_int_equal(tu_runf(out, sizeof out, "%s check %s", tu_abeam(), path), 2);
	assert_non_null(strstr(out, "23.17 has no unit"));
	assert_null(strstr(out, "errors"));
	free(one);
	free(text);
	free(a);
	free(m);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_ship_file_four_mistakes), cmocka_unit_test(test_capped_at_twenty),
		cmocka_unit_test(test_stops),                   cmocka_unit_test(test_missing_hull),
		cmocka_unit_test(test_scenario_four_mistakes),  cmocka_unit_test(test_set_overrides),
		cmocka_unit_test(test_check_prints_all),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
