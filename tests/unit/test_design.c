/*
 * test_design.c - a study's design variables as scenario paths (opt/design.c): the
 * bounds and start checked by design_init, a design vector written by design_apply
 * (and refused outside a field's own range), values read by design_get and written by
 * design_format in the units a file uses, and design_snap's round values.
 *
 * Test support, not part of any layer. The scenario is the library's overtaking run
 * (scenarios/library/overtaking.yaml); the expected values are its own numbers.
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

#include "opt/design.h"
#include "tests/testutil.h"

static struct scenario *load(void)
{
	struct scenario *sc = calloc(1, sizeof *sc);
	ab_error e;
	if (!sc || scenario_load(tu_src("scenarios/library/overtaking.yaml"), NULL, 0, sc, &e))
		fail_msg("overtaking.yaml: %s", e.msg);
	return sc;
}

/* A study variable as the loader makes it: the texts, and their values read by
 * units_parse (start NULL: the scenario's value). */
static struct study_var var(const char *path, const char *from, const char *to, const char *start)
{
	struct study_var v;
	memset(&v, 0, sizeof v);
	ab_strlcpy(v.path, path, sizeof v.path);
	ab_strlcpy(v.from, from, sizeof v.from);
	ab_strlcpy(v.to, to, sizeof v.to);
	ab_strlcpy(v.start, start ? start : "", sizeof v.start);
	ab_error e;
	units_dim any;
	if (units_parse(from, UNITS_ANY, &v.lo, &any, &e) || units_parse(to, UNITS_ANY, &v.hi, &any, &e))
		fail_msg("%s: %s", path, e.msg);
	v.x0 = AB_NAN;
	if (start && units_parse(start, UNITS_ANY, &v.x0, &any, &e))
		fail_msg("%s: %s", path, e.msg);
	return v;
}

/* design_init that fails the test unless it succeeds. */
static void init_ok(struct design *d, const struct scenario *sc, const struct study_var *v, size_t n)
{
	ab_error e;
	ab_status s = design_init(d, sc, v, n, &e);
	if (s != AB_OK)
		fail_msg("design_init: %s: %s", ab_status_name(s), e.msg);
}

/* design_init that must refuse with AB_EINPUT and a message holding each of want[]. */
static void init_refused(const struct scenario *sc, const struct study_var *v, size_t n, const char *const *want,
                         size_t nwant)
{
	struct design d;
	ab_error e = {0};
	ab_status s = design_init(&d, sc, v, n, &e);
	if (s != AB_EINPUT)
		fail_msg("design_init gave %s, not AB_EINPUT (%s)", ab_status_name(s), e.msg);
	for (size_t i = 0; i < nwant; i++)
		if (!strstr(e.msg, want[i]))
			fail_msg("'%s' does not name '%s'", e.msg, want[i]);
}

/* The variables, their dimensions and bounds, the scenario's values as the starts;
 * bounds written the wrong way round are swapped. */
static void test_init(void **state)
{
	(void)state;
	struct scenario *sc = load();
	struct study_var v[] = {
		var("ships.B.initial.y", "-20 m", "-100 m", NULL), /* from > to: swapped */
		var("ships.A.initial.speed", "8 kn", "14 kn", NULL),
		var("ships.A.initial.heading", "-10 deg", "10 deg", "2.5 deg"),
		var("ships.A.controller.kp", "1", "10", NULL),
	};
	struct design d;
	init_ok(&d, sc, v, 4);
	assert_int_equal(d.n, 4);
	assert_string_equal(d.path[0], "ships.B.initial.y");
	assert_string_equal(d.path[3], "ships.A.controller.kp");
	assert_true(units_dim_eq(d.dim[0], UNITS_LENGTH) && units_dim_eq(d.dim[1], UNITS_SPEED));
	assert_true(units_dim_eq(d.dim[2], UNITS_ANGLE) && units_dim_eq(d.dim[3], UNITS_NONE));
	/* exact: the bounds are the loader's values, moved, not recomputed */
	assert_true(d.lo[0] == -100.0 && d.hi[0] == -20.0);
	assert_true(d.lo[1] == 8.0 * AB_KNOT && d.hi[1] == 14.0 * AB_KNOT);
	/* the starts: the file's -57.77 m, 10.5 kn and kp 4 (the same conversions as the
	 * loader's, so exact), and the given 2.5 deg */
	assert_true(d.x0[0] == -57.77 && d.x0[1] == 10.5 * AB_KNOT && d.x0[3] == 4.0);
	assert_true(d.x0[2] == 2.5 * AB_DEG);
	/* the scenario's own value outside the bounds (y = -57.77 m, bounds -40 to -20 m)
	 * and no start given: the middle */
	v[0] = var("ships.B.initial.y", "-40 m", "-20 m", NULL);
	init_ok(&d, sc, v, 1);
	assert_true(d.x0[0] == -30.0);
	free(sc);
}

/* What design_init refuses, each with a message that names the variable. */
static void test_init_refused(void **state)
{
	(void)state;
	struct scenario *sc = load();
	struct study_var v[STUDY_MAX_VARS + 1];
	v[0] = var("ships.A.initial.speed", "8 kn", "14 kn", NULL);
	/* equal bounds */
	v[1] = var("ships.B.initial.y", "-30 m", "-30 m", NULL);
	init_refused(sc, v, 2, (const char *const[]){"study.vary[1]", "ships.B.initial.y", "equal"}, 3);
	/* a path that names no field, and one that names a field that is not a quantity */
	v[1] = var("ships.B.initial.z", "1 m", "2 m", NULL);
	init_refused(sc, v, 2, (const char *const[]){"study.vary[1]", "ships.B.initial.z"}, 2);
	v[1] = var("ships.B.model", "1", "2", NULL);
	init_refused(sc, v, 2, (const char *const[]){"study.vary[1]", "ships.B.model", "not a quantity"}, 3);
	/* a given start outside the bounds */
	v[1] = var("ships.A.initial.heading", "-10 deg", "10 deg", "15 deg");
	init_refused(sc, v, 2, (const char *const[]){"study.vary[1]", "ships.A.initial.heading", "15 deg", "outside"}, 4);
	/* none, or more than a study takes */
	for (size_t i = 0; i <= STUDY_MAX_VARS; i++)
		v[i] = v[0];
	init_refused(sc, v, 0, (const char *const[]){"design variables"}, 1);
	init_refused(sc, v, STUDY_MAX_VARS + 1, (const char *const[]){"design variables"}, 1);
	/* a failing look-up without an error to fill: refused all the same */
	v[1] = var("ships.B.initial.z", "1 m", "2 m", NULL);
	struct design d;
	assert_int_equal(design_init(&d, sc, v, 2, NULL), AB_EINPUT);
	/* B placed from A (initial.relative_to): its x and y are derived, and refused as
	 * variables; its clearance is one, and B follows it when applied */
	struct scenario_initial *b = &sc->ships[1].init;
	ab_strlcpy(b->relative_to, "A", sizeof b->relative_to);
	b->clearance = 30.0;
	b->separation = AB_NAN;
	b->side = SCENARIO_STARBOARD;
	b->stagger = 0.0;
	v[0] = var("ships.B.initial.y", "-40 m", "-200 m", NULL);
	init_refused(sc, v, 1, (const char *const[]){"ships.B.initial.y", "placed relative to A", "initial.clearance"}, 3);
	v[0] = var("ships.B.initial.clearance", "20 m", "100 m", NULL);
	init_ok(&d, sc, v, 1);
	double x = 50.0;
	assert_int_equal(design_apply(&d, &x, sc, NULL), AB_OK);
	/* starboard of A on A's heading 0: y = A's y - (50 m + the two half beams) */
	tu_assert_near(b->y, sc->ships[0].init.y - 50.0 - 0.5 * (sc->ships[0].ship.p.beam + sc->ships[1].ship.p.beam),
	               1e-9);
	free(sc);
}

/* design_apply writes each value into its field (read back by design_get, exactly) and
 * refuses a value its field's own range refuses (what the loader would say). */
static void test_apply(void **state)
{
	(void)state;
	struct scenario *sc = load(), *copy = malloc(sizeof *copy);
	struct study_var v[] = {
		var("ships.B.initial.y", "-100 m", "-20 m", NULL),
		var("ships.A.initial.speed", "0 kn", "80 kn", NULL), /* wider than the field's 0..30 m/s */
		var("ships.A.particulars.beam", "0 m", "40 m", NULL), /* SF_POSITIVE */
	};
	struct design d;
	init_ok(&d, sc, v, 3);
	*copy = *sc;
	ab_error e;
	const double x[] = {-42.5, 12.25 * AB_KNOT, 21.0};
	assert_int_equal(design_apply(&d, x, copy, &e), AB_OK);
	assert_true(copy->ships[1].init.y == -42.5 && copy->ships[0].init.speed == 12.25 * AB_KNOT);
	assert_true(copy->ships[0].ship.p.beam == 21.0);
	for (size_t i = 0; i < d.n; i++) {
		double got;
		units_dim dim;
		assert_int_equal(design_get(copy, d.path[i], &got, &dim, &e), AB_OK);
		assert_true(got == x[i] && units_dim_eq(dim, d.dim[i]));
	}
	/* the rest of the scenario is untouched */
	assert_true(copy->ships[1].init.x == sc->ships[1].init.x && copy->ships[0].init.y == sc->ships[0].init.y);
	/* 60 kn is over the speed field's 30 m/s; a beam of 0 is not positive */
	const double fast[] = {-42.5, 60.0 * AB_KNOT, 21.0}, flat[] = {-42.5, 10.0 * AB_KNOT, 0.0};
	assert_int_equal(design_apply(&d, fast, copy, &e), AB_EINPUT);
	assert_non_null(strstr(e.msg, "ships.A.initial.speed"));
	assert_non_null(strstr(e.msg, "60 kn"));
	assert_int_equal(design_apply(&d, flat, copy, &e), AB_EINPUT);
	assert_non_null(strstr(e.msg, "ships.A.particulars.beam"));
	/* NaN is outside every range */
	const double nan_speed[] = {-42.5, AB_NAN, 21.0};
	assert_int_equal(design_apply(&d, nan_speed, copy, &e), AB_EINPUT);
	free(copy);
	free(sc);
}

/* design_get reads the scenario's values in SI with their dimensions; design_format
 * writes them as a file would (speeds in kn, angles in deg, the rest in SI), and
 * units_parse reads that text back to 12 significant digits: %.12g rounds to half a unit
 * of the 12th, at most 5e-12 relative (a mantissa of 1.000...; units.h says 1e-12, which
 * 13.8126048796 kn misses by 1.4e-12), and the unit's factor adds an ulp or two. */
static void test_get_format(void **state)
{
	(void)state;
	struct scenario *sc = load();
	ab_error e;
	double v;
	units_dim dim;
	assert_int_equal(design_get(sc, "ships.A.initial.speed", &v, &dim, &e), AB_OK);
	assert_true(v == 10.5 * AB_KNOT && units_dim_eq(dim, UNITS_SPEED));
	assert_int_equal(design_get(sc, "ships.B.initial.y", &v, NULL, &e), AB_OK); /* dim may be NULL */
	assert_true(v == -57.77);
	assert_int_equal(design_get(sc, "ships.B.initial.z", &v, &dim, &e), AB_EUSAGE);
	assert_int_equal(design_get(sc, "ships.B.model", &v, &dim, &e), AB_EUSAGE);
	assert_non_null(strstr(e.msg, "not a quantity"));

	struct study_var vars[] = {
		var("ships.A.initial.speed", "8 kn", "14 kn", NULL),
		var("ships.A.initial.heading", "-10 deg", "10 deg", NULL),
		var("ships.B.initial.y", "-100 m", "-20 m", NULL),
		var("ships.A.controller.kp", "1", "10", NULL),
	};
	struct design d;
	init_ok(&d, sc, vars, 4);
	char buf[64];
	assert_string_equal(design_format(&d, 0, d.x0[0], buf, sizeof buf), "10.5 kn");
	assert_string_equal(design_format(&d, 1, 7.5 * AB_DEG, buf, sizeof buf), "7.5 deg");
	assert_string_equal(design_format(&d, 2, d.x0[2], buf, sizeof buf), "-57.77 m");
	assert_string_equal(design_format(&d, 3, d.x0[3], buf, sizeof buf), "4");
	/* awkward values, every variable: the text reads back to within 12 digits */
	const double t[] = {1.0 / 3.0, M_PI, -2.0 / 7.0, 1e-3 + 1e-9};
	for (size_t i = 0; i < d.n; i++)
		for (size_t k = 0; k < sizeof t / sizeof t[0]; k++) {
			double x = t[k] * (d.hi[i] - d.lo[i]) + d.lo[i], back;
			design_format(&d, i, x, buf, sizeof buf);
			assert_int_equal(units_parse(buf, d.dim[i], &back, NULL, &e), AB_OK);
			tu_assert_rel(back, x, 5e-12 + 1e-15);
		}
	free(sc);
}

/* The snapped value of variable i at x in direction dir, checked against design.h: on
 * a grid of step `step` in the shown unit (factor f), the nearest or the next one in dir,
 * within the bounds, and its text reading back exactly. */
static double snap_check(const struct design *d, size_t i, double x, int dir, double step, double f)
{
	double y = design_snap(d, i, x, dir);
	assert_true(y >= d->lo[i] && y <= d->hi[i]);
	char buf[64];
	double back;
	ab_error e;
	design_format(d, i, y, buf, sizeof buf);
	assert_int_equal(units_parse(buf, d->dim[i], &back, NULL, &e), AB_OK);
	if (back != y)
		fail_msg("%s: %.17g snapped to %.17g, whose text '%s' reads %.17g", d->path[i], x, y, buf, back);
	if (y == d->lo[i] || y == d->hi[i])
		return y; /* a bound: the snap is clamped there */
	/* on the grid: y/f/step an integer to the rounding of the decimal text (1e-9 of a
	 * step, the tolerance design_snap's own ceil and floor use) */
	double k = y / f / step;
	tu_assert_near(k, nearbyint(k), 1e-6);
	double dist = (y - x) / f / step; /* in steps */
	if (dir == 0)
		assert_true(fabs(dist) <= 0.5 + 1e-6);
	else if (dir > 0)
		assert_true(dist >= -1e-6 && dist < 1.0 + 1e-6);
	else
		assert_true(dist <= 1e-6 && dist > -1.0 - 1e-6);
	return y;
}

/* The step: a round decimal a thousandth of the range or finer, in the shown unit;
 * design.h's own examples (165 m: 0.1 m; 12 kn: 0.01 kn), and a range of 6 kn
 * (0.001 kn), 20 deg (0.01 deg), kp over 1 to 10 (0.001). */
static void test_snap(void **state)
{
	(void)state;
	struct scenario *sc = load();
	struct study_var v[] = {
		var("ships.B.initial.y", "-180 m", "-15 m", NULL),  /* 165 m */
		var("ships.A.initial.speed", "4 kn", "16 kn", NULL), /* 12 kn */
		var("ships.A.initial.speed", "8 kn", "14 kn", NULL), /* 6 kn */
		var("ships.A.initial.heading", "-10 deg", "10 deg", NULL),
		var("ships.A.controller.kp", "1", "10", NULL),
	};
	const double step[] = {0.1, 0.01, 0.001, 0.01, 0.001}, f[] = {1.0, AB_KNOT, AB_KNOT, AB_DEG, 1.0};
	struct design d;
	init_ok(&d, sc, v, 5);
	/* the examples, by value: -57.77 m to -57.8, -57.8 and -57.7 m; 10.12345 kn to
	 * 10.12, 10.13 and 10.12 kn */
	assert_true(design_snap(&d, 0, -57.77, 0) == -57.8);
	assert_true(design_snap(&d, 0, -57.77, +1) == -57.7);
	assert_true(design_snap(&d, 0, -57.77, -1) == -57.8);
	assert_true(design_snap(&d, 1, 10.12345 * AB_KNOT, 0) == 10.12 * AB_KNOT);
	assert_true(design_snap(&d, 1, 10.12345 * AB_KNOT, +1) == 10.13 * AB_KNOT);
	assert_true(design_snap(&d, 1, 10.12345 * AB_KNOT, -1) == 10.12 * AB_KNOT);
	/* the step is a thousandth of the range or finer, and more than a ten-thousandth */
	for (size_t i = 0; i < d.n; i++) {
		double range = (d.hi[i] - d.lo[i]) / f[i];
		assert_true(step[i] <= range / 1000.0 && step[i] > range / 10000.0);
	}
	/* a sweep across each range, every direction */
	for (size_t i = 0; i < d.n; i++)
		for (int k = 0; k <= 400; k++) {
			double x = d.lo[i] + (d.hi[i] - d.lo[i]) * (k + 0.37 * sin(k)) / 400.0;
			x = fmin(d.hi[i], fmax(d.lo[i], x));
			for (int dir = -1; dir <= 1; dir++)
				snap_check(&d, i, x, dir, step[i], f[i]);
		}
	/* a value already on the grid stays there, whichever the direction */
	for (int dir = -1; dir <= 1; dir++)
		assert_true(design_snap(&d, 1, 10.12 * AB_KNOT, dir) == 10.12 * AB_KNOT);
	/* at the bounds: up from the upper, down from the lower stay on them */
	for (size_t i = 0; i < d.n; i++) {
		assert_true(design_snap(&d, i, d.hi[i], +1) == d.hi[i]);
		assert_true(design_snap(&d, i, d.lo[i], -1) == d.lo[i]);
	}
	/* bounds off the grid (8.0004 kn to 13.9996 kn): the snap never leaves them */
	v[2] = var("ships.A.initial.speed", "8.0004 kn", "13.9996 kn", NULL);
	init_ok(&d, sc, v, 3);
	assert_true(design_snap(&d, 2, d.lo[2], -1) == d.lo[2]);
	assert_true(design_snap(&d, 2, d.lo[2], 0) == d.lo[2]); /* 8.000 kn is nearer, and outside */
	assert_true(design_snap(&d, 2, d.hi[2], +1) == d.hi[2]);
	assert_true(design_snap(&d, 2, d.lo[2], +1) == 8.001 * AB_KNOT);
	/* not a number in, the same out */
	assert_true(isnan(design_snap(&d, 0, AB_NAN, 0)));
	free(sc);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_init),       cmocka_unit_test(test_init_refused), cmocka_unit_test(test_apply),
		cmocka_unit_test(test_get_format), cmocka_unit_test(test_snap),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
