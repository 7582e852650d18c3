/*
 * test_schema.c - the table-driven binder of scenarios/schema.c on a small schema of its
 * own: defaults, binding (units, ranges, required, NaN defaults, enums, arrays, nested
 * maps, dicts, aliases, paths, partial binding), every error with its file:line:column,
 * the check functions, path look-up, the visitor, Froude scaling and the reference writer.
 *
 * Reference values are hand-computed. A quantity is bound as number x the unit's factor
 * in units.c (one product, and pow(f, 1) = f), so "10 kn" is exactly 10.0 * AB_KNOT and
 * "20 t" exactly 20000 kg; they are compared with ==. Positions are counted by hand in
 * the YAML texts below (1-based, libyaml's marks + 1). Froude scaling uses lambda = 4, so
 * that every factor lambda^(m + 3 kg + s/2) is a power of two (4, 16, 64, 2, 1/2, 8) and
 * the scaled values are exact. Printed numbers follow schema.c's formats (%.10g in SI,
 * %.6g in the familiar unit); the texts were worked out with those formats by hand and
 * checked with Python's % operator, which is C's printf.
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

#include "scenarios/schema.h"
#include "tests/testutil.h"

/* ---- the test schema ------------------------------------------------------------------ */

static const char *const kinds[] = {"derivative", "slender_body", "mmg", NULL};

struct t_gear {
	double rate; /* [rad/s] */
	int mode;    /* index into kinds */
};

struct t_tank {
	char name[SCHEMA_KEYLEN]; /* the dict key: first, as ST_DICT requires */
	double mass;              /* [kg] */
	double rho;               /* [kg/m^3] */
};

struct t_ship {
	char name[16];
	double length;    /* [m] */
	double draft;     /* [m] */
	double speed;     /* [m/s] */
	double heading;   /* [rad] */
	double period;    /* [s] */
	double area;      /* [m^2] */
	double mass;      /* [kg] */
	double thrust;    /* [N] */
	double decel;     /* [m/s^2] */
	double viscosity; /* [m^2/s] */
	double rho;       /* [kg/m^3] */
	int count;
	int bias;
	int model;
	char table[64];
	double x[4];      /* [m] */
	size_t nx;
	struct t_gear gear;
	struct t_tank tanks[3];
	size_t ntanks;
};

static char check_log[256]; /* the order the check functions ran in */

static void log_check(const char *what)
{
	size_t n = strlen(check_log);
	snprintf(check_log + n, sizeof check_log - n, "%s;", what);
}

/* A cross-field rule: the MMG gear turns at most 5 deg/s. */
static ab_status gear_check(void *obj, const ynode *node, const char *path, ab_error *err)
{
	const struct t_gear *g = obj;
	log_check("gear");
	if (g->mode == 2 && g->rate > 5.0 * AB_DEG)
		return schema_fail(err, ytree_get(node, "rate"), path, "rate",
		                   "the mmg gear turns at most 5 deg/s, got %g", g->rate / AB_DEG);
	return AB_OK;
}

static ab_status tank_check(void *obj, const ynode *node, const char *path, ab_error *err)
{
	(void)node, (void)err;
	char what[64];
	snprintf(what, sizeof what, "tank %s at %s", ((const struct t_tank *)obj)->name, path);
	log_check(what);
	return AB_OK;
}

static ab_status ship_check(void *obj, const ynode *node, const char *path, ab_error *err)
{
	(void)obj, (void)node, (void)path, (void)err;
	log_check("ship");
	return AB_OK;
}

static const schema_field gear_fields[] = {
	SF_QTYR(struct t_gear, "rate", rate, 0, UNITS_D_ANGRATE, 2.0 * AB_DEG, 0.5 * AB_DEG, 10.0 * AB_DEG,
	        "steering rate"),
	SF_ENUM(struct t_gear, "mode", mode, kinds, 1, "hull-force model"),
};
static const schema gear_schema = SCHEMA_DEF("gear", gear_fields, gear_check, "The steering gear.");

static const schema_field tank_fields[] = {
	SF_QTY(struct t_tank, "mass", mass, SF_REQUIRED | SF_POSITIVE, UNITS_D_MASS, 0.0, "what it holds"),
	SF_QTY(struct t_tank, "density", rho, SF_NOSCALE, UNITS_D_DENSITY, 1025.0, "of what it holds"),
};
static const schema tank_schema = SCHEMA_DEF("tank", tank_fields, tank_check, "A tank.");

#define S struct t_ship
static const schema_field ship_fields[] = {
	SF_STR(S, "name", name, 0, "unnamed", "what to call it"),
	SF_QTY(S, "length", length, SF_REQUIRED | SF_POSITIVE, UNITS_D_LENGTH, 0.0, "between perpendiculars"),
	/* an alias repeats its field's default (NaN here, as shipfile.c's "mass" does):
	 * schema_defaults writes alias fields too, so an alias with another default would
	 * overwrite the one before it */
	{.key = "lpp", .type = ST_QTY, .offset = offsetof(S, length), .flags = SF_ALIAS | SF_NAN_DEFAULT | SF_POSITIVE,
	 .dim = UNITS_D_LENGTH, .doc = "the same as length"},
	SF_QTY(S, "draft", draft, SF_NAN_DEFAULT | SF_POSITIVE, UNITS_D_LENGTH, 0.0,
	       "derived from the length when absent"),
	SF_QTYR(S, "speed", speed, 0, UNITS_D_SPEED, 5.0, 0.0, 20.0, "service speed"),
	SF_QTY(S, "heading", heading, 0, UNITS_D_ANGLE, 0.0, "course"),
	SF_QTY(S, "period", period, 0, UNITS_D_TIME, 10.0, "roll period"),
	SF_QTY(S, "area", area, 0, UNITS_D_AREA, 1.0, "rudder area"),
	SF_QTY(S, "mass", mass, 0, UNITS_D_MASS, 1000.0, "displacement"),
	SF_QTY(S, "thrust", thrust, 0, UNITS_D_FORCE, 0.0, "bollard pull"),
	SF_QTY(S, "decel", decel, 0, UNITS_D_ACCEL, 0.5, "braking limit"),
	SF_QTY(S, "viscosity", viscosity, SF_NOSCALE, UNITS_D_KINVISC, 1.19e-6, "of the water"),
	SF_QTY(S, "density", rho, SF_NOSCALE, UNITS_D_DENSITY, 1025.0, "of the water"),
	SF_INT(S, "count", count, 0, 2, 0, 10, "propellers"),
	SF_BOOL(S, "bias", bias, 1, "keep the bias"),
	SF_ENUM(S, "model", model, kinds, 0, "hull-force model"),
	SF_PATH(S, "table", table, 0, "a table file"),
	SF_ARR(S, "x", x, nx, 4, SF_INCREASING, UNITS_D_LENGTH, "stations"),
	SF_MAP(S, "gear", gear, gear_schema, 0, "steering gear"),
	{.key = "tanks", .type = ST_DICT, .offset = offsetof(S, tanks), .count_offset = offsetof(S, ntanks),
	 .stride = sizeof(struct t_tank), .size = 3, .sub = &tank_schema, .doc = "tanks by name"},
};
#undef S
static const schema ship_schema = SCHEMA_DEF("ship", ship_fields, ship_check, "A test ship.");

/* Every value of the full text, one per line (positions are used by the tests below). */
static const char *const full_text = "name: Test\n"                                  /* 1 */
                                     "length: 100 m\n"                               /* 2 */
                                     "draft: 6 m\n"                                  /* 3 */
                                     "speed: 10 kn\n"                                /* 4 */
                                     "heading: 90 deg\n"                             /* 5 */
                                     "period: 2 min\n"                               /* 6 */
                                     "area: 2.5 m^2\n"                               /* 7 */
                                     "mass: 20 t\n"                                  /* 8 */
                                     "thrust: 1 kN\n"                                /* 9 */
                                     "viscosity: 1.19e-6 m^2/s\n"                    /* 10 */
                                     "count: 3\n"                                    /* 11 */
                                     "bias: no\n"                                    /* 12 */
                                     "model: mmg\n"                                  /* 13 */
                                     "table: hull.csv\n"                             /* 14 */
                                     "x: [1 m, 2.5 m, 4 m]\n"                        /* 15 */
                                     "gear: {rate: 3 deg/s, mode: slender_body}\n"   /* 16 */
                                     "tanks:\n"                                      /* 17 */
                                     "  fore: {mass: 20 t}\n"                        /* 18 */
                                     "  aft: {mass: 5 t, density: 1 t/m^3}\n";       /* 19 */

/* Loads text (named name) into a new tree; fails the test when it does not load. */
static ytree *tree(const char *text, const char *name)
{
	ytree *t = ytree_create();
	ab_error e;
	assert_non_null(t);
	if (ytree_load_string(t, text, strlen(text), name, false, &e))
		fail_msg("%s:%d:%d: %s", e.file, e.line, e.column, e.msg);
	return t;
}

/* Defaults, then binds text (named "dir/t.yaml") onto sh; returns the binder's status. */
static ab_status bind_text(const char *text, struct t_ship *sh, bool partial, ab_error *e)
{
	ytree *t = tree(text, "dir/t.yaml");
	if (!partial)
		schema_defaults(&ship_schema, sh);
	ab_error_clear(e);
	ab_status st = schema_bind(&ship_schema, sh, ytree_root(t), "", partial, e);
	ytree_destroy(t);
	return st;
}

static struct t_ship *bound_full(void)
{
	struct t_ship *sh = calloc(1, sizeof *sh);
	ab_error e;
	assert_non_null(sh);
	if (bind_text(full_text, sh, false, &e))
		fail_msg("%s:%d:%d: %s: %s", e.file, e.line, e.column, e.field, e.msg);
	return sh;
}

/* ---- defaults and binding ------------------------------------------------------------- */

static void test_defaults(void **state)
{
	(void)state;
	struct t_ship sh;
	memset(&sh, 0xab, sizeof sh);
	schema_defaults(&ship_schema, &sh);
	assert_string_equal(sh.name, "unnamed");                    /* defstr */
	assert_true(isnan(sh.length));                              /* required: NaN until bound */
	assert_true(isnan(sh.draft));                               /* SF_NAN_DEFAULT */
	assert_true(sh.speed == 5.0 && sh.heading == 0.0 && sh.period == 10.0 && sh.area == 1.0);
	assert_true(sh.mass == 1000.0 && sh.thrust == 0.0 && sh.decel == 0.5);
	assert_true(sh.viscosity == 1.19e-6 && sh.rho == 1025.0);
	assert_int_equal(sh.count, 2);
	assert_int_equal(sh.bias, 1);
	assert_int_equal(sh.model, 0);
	assert_string_equal(sh.table, "");                          /* no defstr: empty */
	assert_int_equal(sh.nx, 0);                                 /* counts 0 */
	assert_true(sh.gear.rate == 2.0 * AB_DEG);                  /* nested map: its own defaults */
	assert_int_equal(sh.gear.mode, 1);
	assert_int_equal(sh.ntanks, 0);
}

static void test_bind_full(void **state)
{
	(void)state;
	struct t_ship *sh = bound_full();
	assert_string_equal(sh->name, "Test");
	assert_true(sh->length == 100.0);
	assert_true(sh->draft == 6.0);
	assert_true(sh->speed == 10.0 * AB_KNOT);
	assert_true(sh->heading == 90.0 * AB_DEG);
	assert_true(sh->period == 120.0);        /* 2 min */
	assert_true(sh->area == 2.5);
	assert_true(sh->mass == 20000.0);        /* 20 t */
	assert_true(sh->thrust == 1000.0);       /* 1 kN */
	assert_true(sh->viscosity == 1.19e-6);   /* x pow(1, 2) pow(1, -1) = 1 */
	assert_true(sh->decel == 0.5);           /* absent: the default */
	assert_true(sh->rho == 1025.0);
	assert_int_equal(sh->count, 3);
	assert_int_equal(sh->bias, 0);           /* "no" */
	assert_int_equal(sh->model, 2);          /* mmg */
	assert_string_equal(sh->table, "dir/hull.csv"); /* resolved against dir/t.yaml */
	assert_int_equal(sh->nx, 3);
	assert_true(sh->x[0] == 1.0 && sh->x[1] == 2.5 && sh->x[2] == 4.0);
	assert_true(sh->gear.rate == 3.0 * AB_DEG);
	assert_int_equal(sh->gear.mode, 1);      /* slender_body */
	assert_int_equal(sh->ntanks, 2);         /* in file order */
	assert_string_equal(sh->tanks[0].name, "fore");
	assert_true(sh->tanks[0].mass == 20000.0 && sh->tanks[0].rho == 1025.0); /* density: default */
	assert_string_equal(sh->tanks[1].name, "aft");
	assert_true(sh->tanks[1].mass == 5000.0 && sh->tanks[1].rho == 1000.0);  /* 1 t/m^3 */
	free(sh);
}

static void test_bind_forms(void **state)
{
	(void)state;
	struct t_ship sh;
	ab_error e;
	/* an alias binds the field before it; the draft given; a list with its unit once;
	 * true for a bool; an absolute path stays as written */
	assert_int_equal(bind_text("lpp: 80 m\nlength: 120 m\ndraft: 0.5 m\nbias: yes\n"
	                           "x: {unit: ft, values: [1, 2]}\ntable: /abs/h.csv\n",
	                           &sh, false, &e),
	                 AB_OK);
	assert_true(sh.length == 120.0); /* the later key wins: both write one field */
	assert_true(sh.draft == 0.5);
	assert_int_equal(sh.bias, 1);
	assert_int_equal(sh.nx, 2);
	assert_true(sh.x[0] == 1.0 * 0.3048 && sh.x[1] == 2.0 * 0.3048); /* the international foot */
	assert_string_equal(sh.table, "/abs/h.csv");
	/* the range is inclusive at both ends: 0 and 20 m/s pass */
	assert_int_equal(bind_text("length: 1 m\nspeed: 0 m/s\n", &sh, false, &e), AB_OK);
	assert_int_equal(bind_text("length: 1 m\nspeed: 20 m/s\n", &sh, false, &e), AB_OK);
	assert_true(sh.speed == 20.0);
	/* a bare number for a quantity with a dimension is refused, with the fix in the
	 * field's familiar unit, at the value (bad_inputs has the message in full); a bare 0
	 * is zero in every unit, and taken */
	assert_int_equal(bind_text("length: 1 m\nspeed: 20\n", &sh, false, &e), AB_EINPUT);
	assert_true(e.line == 2 && e.column == 8);
	assert_string_equal(e.field, "speed");
	assert_non_null(strstr(e.msg, "20 has no unit; write \"20 kn\" or \"20 m/s\""));
	sh.speed = 1.0;
	assert_int_equal(bind_text("length: 1 m\nspeed: 0\nx: [0, 1 m]\n", &sh, false, &e), AB_OK);
	assert_true(sh.speed == 0.0 && sh.x[0] == 0.0 && sh.x[1] == 1.0);
	assert_int_equal(bind_text("length: 1 m\nspeed: -0.0e1\n", &sh, false, &e), AB_OK);
	assert_true(sh.speed == 0.0);
	/* absent with SF_NAN_DEFAULT: still NaN after binding */
	assert_true(isnan(sh.draft));
}

/* A bad input and what the binder must say about it, and where. */
struct bad {
	const char *text;
	int line, col;
	const char *field, *msg;
};

static const struct bad bad_inputs[] = {
	{"speed: 10 kn\n", 1, 1, "length",
	 "missing required key \"length\" (a length (m): between perpendiculars)"},
	{"length: -5 m\n", 1, 9, "length", "must be positive, got -5 m (between perpendiculars)"},
	{"length: 1 m\ndraft: 0 m\n", 2, 8, "draft", "must be positive, got 0 m (derived from the length when absent)"},
	{"length: 100 m\nspeed: 50 kn\n", 2, 8, "speed",
	 "must be between 0 m/s (0 kn) and 20 m/s (38.8769 kn), got 25.72222222 m/s (50 kn)"},
	{"length: 10 kn\n", 1, 9, "length",
	 "expected a length (m), got \"10 kn\": that is a speed (m/s); write m, km, ft, yd or nmi"},
	{"length: [1, 2]\n", 1, 9, "length", "expected a length (m), got a list"},
	{"length: ~\n", 1, 9, "length", "expected a length (m), got nothing"},
	{"length: 100 m\nlenght: 1 m\n", 2, 1, "lenght", "unknown key \"lenght\" (did you mean \"length\"?)"},
	{"length: 100 m\nmodel: slender_bdy\n", 2, 8, "model",
	 "unknown choice \"slender_bdy\" (did you mean \"slender_body\"?); expected one of: derivative, "
	 "slender_body, mmg"},
	{"length: 100 m\nmodel: xyz\n", 2, 8, "model",
	 "unknown choice \"xyz\"; expected one of: derivative, slender_body, mmg"},
	/* a bare number where the field has a dimension: refused with the fix, in the field's
	 * familiar unit; in a list, at the item */
	{"length: 100\n", 1, 9, "length", "100 has no unit; write \"100 m\""},
	{"length: 1 m\nspeed: 20\n", 2, 8, "speed", "20 has no unit; write \"20 kn\" or \"20 m/s\""},
	{"length: 1 m\nspeed: 0.5\n", 2, 8, "speed", "0.5 has no unit; write \"0.5 kn\" or \"0.5 m/s\""},
	{"length: 100 m\ngear: {rate: 3}\n", 2, 14, "gear.rate", "3 has no unit; write \"3 deg/s\" or \"3 rad/s\""},
	{"length: 100 m\nx: [1 m, 2]\n", 2, 10, "x[1]", "2 has no unit; write \"2 m\""},
	{"length: 100 m\nx: [0, 2]\n", 2, 8, "x[1]", "2 has no unit; write \"2 m\""},
	{"length: 100 m\nx: [1 m, 3 m, 2 m]\n", 2, 15, "x[2]", "must increase along the list (2 after 3)"},
	{"length: 100 m\nx: [1 m, 1 m]\n", 2, 10, "x[1]", "must increase along the list (1 after 1)"},
	{"length: 100 m\nx: [1 m, 2 m, 3 m, 4 m, 5 m]\n", 2, 4, "x", "more than 4 entries (5 given)"},
	{"length: 100 m\nx: []\n", 2, 4, "x", "the list is empty"},
	{"length: 100 m\nx: 5 m\n", 2, 4, "x", "expected a list like [1, 2, 3]"},
	{"length: 100 m\nx: {unit: kg, values: [1]}\n", 2, 11, "x", "expected a length (m), got unit \"kg\""},
	{"length: 100 m\nx: {unit: m, values: [1 m]}\n", 2, 23, "x[0]",
	 "expected a plain number (the unit is given once for the list), got \"1 m\""},
	{"length: 100 m\nx: {unit: m}\n", 2, 4, "x", "a list with a unit needs both \"unit\" and \"values\""},
	{"length: 100 m\ncount: 2.5\n", 2, 8, "count", "expected a whole number, got \"2.5\""},
	{"length: 100 m\ncount: 11\n", 2, 8, "count", "must be between 0 and 10, got 11"},
	{"length: 100 m\nbias: maybe\n", 2, 7, "bias", "expected true or false, got \"maybe\""},
	{"length: 100 m\nname: abcdefghijklmnop\n", 2, 7, "name", "longer than 15 characters"},
	{"length: 100 m\ngear: {rate: 20 deg/s}\n", 2, 14, "gear.rate",
	 "must be between 0.00872664626 rad/s (0.5 deg/s) and 0.1745329252 rad/s (10 deg/s), got 0.3490658504 "
	 "rad/s (20 deg/s)"},
	{"length: 100 m\ngear: {mode: mgm}\n", 2, 14, "gear.mode",
	 "unknown choice \"mgm\" (did you mean \"mmg\"?); expected one of: derivative, slender_body, mmg"},
	{"length: 100 m\ngear: 5\n", 2, 7, "gear", "expected a mapping of keys (gear), got a single value"},
	{"length: 100 m\ntanks: {fore: {density: 1 t/m^3}}\n", 2, 15, "tanks.fore.mass",
	 "missing required key \"mass\" (a mass (kg): what it holds)"},
	{"length: 100 m\ntanks: {fore: {mass: 0 t}}\n", 2, 22, "tanks.fore.mass",
	 "must be positive, got 0 kg (0 t) (what it holds)"},
	{"length: 100 m\ntanks: {a: {mass: 1 t}, b: {mass: 1 t}, c: {mass: 1 t}, d: {mass: 1 t}}\n", 2, 57, "tanks.d",
	 "at most 3 entries are allowed here"},
	{"length: 100 m\ntanks: {\"a b\": {mass: 1 t}}\n", 2, 9, "tanks.a b",
	 "a name must be 1 to 31 letters, digits, '_' or '-'"},
	{"length: 100 m\ntanks: {}\n", 2, 8, "tanks", "no entries"},
	{"length: 100 m\ntanks: [a]\n", 2, 8, "tanks", "expected a mapping of names to entries"},
};

static void test_bind_errors(void **state)
{
	(void)state;
	for (size_t i = 0; i < sizeof bad_inputs / sizeof bad_inputs[0]; i++) {
		const struct bad *b = &bad_inputs[i];
		struct t_ship sh;
		ab_error e;
		ab_status st = bind_text(b->text, &sh, false, &e);
		if (st != AB_EINPUT || strcmp(e.file, "dir/t.yaml") || e.line != b->line || e.column != b->col ||
		    strcmp(e.field, b->field) || strcmp(e.msg, b->msg) || e.status != AB_EINPUT)
			fail_msg("case %zu (%s): got %s %s:%d:%d [%s] \"%s\"\n  expected %d:%d [%s] \"%s\"", i,
			         b->text, ab_status_name(st), e.file, e.line, e.column, e.field, e.msg, b->line, b->col,
			         b->field, b->msg);
	}
	/* the list of keys when no key is close (the order of the table) */
	struct t_ship sh;
	ab_error e;
	assert_int_equal(bind_text("length: 100 m\nzzz: 1\n", &sh, false, &e), AB_EINPUT);
	assert_string_equal(e.msg, "unknown key \"zzz\"; expected one of: name, length, lpp, draft, speed, heading, "
	                           "period, area, mass, thrust, decel, viscosity, density, count, bias, model, table, "
	                           "x, gear, tanks");
	/* and the whole message as the CLI prints it */
	char buf[1024];
	assert_int_equal(bind_text("length: 100 m\ngear: {rate: 20 deg/s}\n", &sh, false, &e), AB_EINPUT);
	assert_string_equal(ab_error_format(&e, buf, sizeof buf),
	                    "dir/t.yaml:2:14: gear.rate: must be between 0.00872664626 rad/s (0.5 deg/s) and "
	                    "0.1745329252 rad/s (10 deg/s), got 0.3490658504 rad/s (20 deg/s)");
}

static void test_bind_partial(void **state)
{
	(void)state;
	struct t_ship *sh = bound_full();
	ab_error e;
	/* only what is given changes; required keys are not asked for; an alias works; a
	 * dict entry that exists is updated in place, a new one is added with its defaults */
	assert_int_equal(bind_text("lpp: 120 m\nspeed: 12 kn\ngear: {mode: mmg}\n"
	                           "tanks: {aft: {density: 1.025 t/m^3}, mid: {density: 0.9 t/m^3}}\n",
	                           sh, true, &e),
	                 AB_OK);
	assert_true(sh->length == 120.0);
	assert_true(sh->speed == 12.0 * AB_KNOT);
	assert_true(sh->draft == 6.0 && sh->period == 120.0); /* untouched */
	assert_int_equal(sh->gear.mode, 2);
	assert_true(sh->gear.rate == 3.0 * AB_DEG);           /* untouched in the same map */
	assert_int_equal(sh->ntanks, 3);
	assert_string_equal(sh->tanks[1].name, "aft");
	assert_true(sh->tanks[1].mass == 5000.0 && sh->tanks[1].rho == 1.025 * 1000.0);
	assert_string_equal(sh->tanks[2].name, "mid");
	assert_true(isnan(sh->tanks[2].mass) && sh->tanks[2].rho == 0.9 * 1000.0); /* required: not asked */
	/* an empty dict is no error in a partial binding; checks still apply to what is given */
	assert_int_equal(bind_text("tanks: {}\n", sh, true, &e), AB_OK);
	assert_int_equal(bind_text("speed: 30 m/s\n", sh, true, &e), AB_EINPUT);
	assert_string_equal(e.field, "speed");
	free(sh);
}

static void test_check(void **state)
{
	(void)state;
	struct t_ship *sh = bound_full();
	ab_error e;
	ytree *t = tree(full_text, "dir/t.yaml");
	/* innermost first: the map, each dict entry (with its path), then the ship */
	check_log[0] = '\0';
	assert_int_equal(schema_check(&ship_schema, sh, ytree_root(t), "", &e), AB_OK);
	assert_string_equal(check_log, "gear;tank fore at tanks.fore;tank aft at tanks.aft;ship;");
	ytree_destroy(t);
	/* a failing rule points at the value it is about (line 2, column 14) */
	t = tree("length: 100 m\ngear: {rate: 8 deg/s, mode: mmg}\n", "c.yaml");
	schema_defaults(&ship_schema, sh);
	assert_int_equal(schema_bind(&ship_schema, sh, ytree_root(t), "", false, &e), AB_OK);
	check_log[0] = '\0';
	assert_int_equal(schema_check(&ship_schema, sh, ytree_root(t), "", &e), AB_EINPUT);
	assert_string_equal(check_log, "gear;");             /* stops at the first failure */
	assert_string_equal(e.file, "c.yaml");
	assert_int_equal(e.line, 2);
	assert_int_equal(e.column, 14);
	assert_string_equal(e.field, "gear.rate");
	assert_string_equal(e.msg, "the mmg gear turns at most 5 deg/s, got 8");
	/* without the tree: the same rule, no position */
	assert_int_equal(schema_check(&ship_schema, sh, NULL, "", &e), AB_EINPUT);
	assert_string_equal(e.file, "");
	assert_int_equal(e.line, 0);
	assert_string_equal(e.field, "gear.rate");
	ytree_destroy(t);
	free(sh);
}

/* ---- schema_fail -------------------------------------------------------------------- */

static void test_fail_positions(void **state)
{
	(void)state;
	ytree *t = tree("gear:\n  rate: 3 deg/s\nx: [1, 2]\n", "f.yaml");
	ab_error e;
	/* a block-map value: line 2, column 9 ("  rate: " is 8 characters) */
	const ynode *rate = ytree_find(ytree_root(t), "gear.rate");
	assert_int_equal(schema_fail(&e, rate, "gear", "rate", "bad %s %d", "rate", 7), AB_EINPUT);
	assert_int_equal(e.status, AB_EINPUT);
	assert_string_equal(e.file, "f.yaml");
	assert_int_equal(e.line, 2);
	assert_int_equal(e.column, 9);
	assert_string_equal(e.field, "gear.rate");
	assert_string_equal(e.msg, "bad rate 7");
	/* a flow-sequence item: line 3, column 8; a map: where its first key starts */
	assert_int_equal(schema_fail(&e, ytree_find(ytree_root(t), "x[1]"), "", "x[1]", "no"), AB_EINPUT);
	assert_true(e.line == 3 && e.column == 8);
	assert_string_equal(e.field, "x[1]"); /* an empty prefix adds no dot */
	assert_int_equal(schema_fail(&e, ytree_get(ytree_root(t), "gear"), "", "gear", "no"), AB_EINPUT);
	assert_true(e.line == 2 && e.column == 3);
	/* no node: no position; no key: the prefix alone, without its trailing dot */
	assert_int_equal(schema_fail(&e, NULL, "ships.A", NULL, "whole"), AB_EINPUT);
	assert_string_equal(e.file, "");
	assert_true(e.line == 0 && e.column == 0);
	assert_string_equal(e.field, "ships.A");
	/* no error object: only the status */
	assert_int_equal(schema_fail(NULL, NULL, "a", "b", "x"), AB_EINPUT);
	ytree_destroy(t);
}

/* ---- look-up ------------------------------------------------------------------------ */

static void test_lookup(void **state)
{
	(void)state;
	struct t_ship *sh = bound_full();
	const schema_field *f = NULL;
	void *v = NULL;
	ab_error e;
	assert_int_equal(schema_lookup(&ship_schema, sh, "length", &f, &v, &e), AB_OK);
	assert_true(f == &ship_fields[1] && v == &sh->length);
	assert_int_equal(schema_lookup(&ship_schema, sh, "lpp", &f, &v, &e), AB_OK); /* the alias: same value */
	assert_true(f == &ship_fields[2] && v == &sh->length);
	assert_int_equal(schema_lookup(&ship_schema, sh, "gear.rate", &f, &v, &e), AB_OK);
	assert_true(f == &gear_fields[0] && v == &sh->gear.rate);
	assert_int_equal(schema_lookup(&ship_schema, sh, "tanks.aft.mass", &f, &v, &e), AB_OK);
	assert_true(f == &tank_fields[0] && v == &sh->tanks[1].mass);
	assert_int_equal(schema_lookup(&ship_schema, sh, "x[2]", &f, &v, &e), AB_OK);
	assert_true(f->type == ST_ARRAY && v == &sh->x[2]);
	assert_int_equal(schema_lookup(&ship_schema, sh, "x", &f, &v, &e), AB_OK); /* the whole array */
	assert_true(v == &sh->x[0]);
	assert_int_equal(schema_lookup(&ship_schema, sh, "model", &f, &v, &e), AB_OK);
	assert_true(f->type == ST_ENUM && *(int *)v == 2);
	const struct {
		const char *path, *msg;
	} bad[] = {
		{"lenght", "no field \"lenght\" in path \"lenght\" (did you mean \"length\"?)"},
		{"gear.rat", "no field \"rat\" in path \"gear.rat\" (did you mean \"rate\"?)"},
		{"zzzzzz", "no field \"zzzzzz\" in path \"zzzzzz\""},
		{"tanks.aftt.mass",
		 "no entry \"aftt\" under \"tanks\" in path \"tanks.aftt.mass\" (did you mean \"aft\"?)"},
		{"tanks.port.mass", "no entry \"port\" under \"tanks\" in path \"tanks.port.mass\""},
		{"tanks.fore", "path \"tanks.fore\" names a whole entry, not a value"},
		{"gear", "path \"gear\" names a group of fields, not a value"},
		{"length.x", "path \"length.x\": \"length\" is a value, it has no fields"},
		{"x[3]", "path \"x[3]\": index 3 out of range (3 entries)"},
		{"x[a]", "bad index in path \"x[a]\""},
		{"x[-1]", "bad index in path \"x[-1]\""},
		{"", "empty path"},
	};
	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
		ab_error_clear(&e);
		ab_status st = schema_lookup(&ship_schema, sh, bad[i].path, &f, &v, &e);
		if (st != AB_EUSAGE || strcmp(e.msg, bad[i].msg))
			fail_msg("\"%s\": %s \"%s\", expected \"%s\"", bad[i].path, ab_status_name(st), e.msg,
			         bad[i].msg);
	}
	free(sh);
}

/* ---- visit ---------------------------------------------------------------------------- */

static void collect(void *ctx, const char *path, const schema_field *f, const char *text)
{
	(void)f;
	char *buf = ctx;
	size_t n = strlen(buf);
	snprintf(buf + n, 4096 - n, "%s = %s\n", path, text);
}

static void test_visit(void **state)
{
	(void)state;
	struct t_ship *sh = bound_full();
	char *buf = calloc(1, 4096);
	assert_non_null(buf);
	schema_visit(&ship_schema, sh, "ships.A", collect, buf);
	/* file order, the alias not again, maps and dict entries by their paths; SI with a
	 * familiar unit beside angles, rates, speeds and masses */
	assert_string_equal(buf, "ships.A.name = Test\n"
	                         "ships.A.length = 100 m\n"
	                         "ships.A.draft = 6 m\n"
	                         "ships.A.speed = 5.144444444 m/s (10 kn)\n"
	                         "ships.A.heading = 1.570796327 rad (90 deg)\n"
	                         "ships.A.period = 120 s\n"
	                         "ships.A.area = 2.5 m^2\n"
	                         "ships.A.mass = 20000 kg (20 t)\n"
	                         "ships.A.thrust = 1000 m*kg/s^2\n"
	                         "ships.A.decel = 0.5 m/s^2\n"
	                         "ships.A.viscosity = 1.19e-06 m^2/s\n"
	                         "ships.A.density = 1025 kg/m^3\n"
	                         "ships.A.count = 3\n"
	                         "ships.A.bias = false\n"
	                         "ships.A.model = mmg\n"
	                         "ships.A.table = dir/hull.csv\n"
	                         "ships.A.x = [1, 2.5, 4] m\n"
	                         "ships.A.gear.rate = 0.05235987756 rad/s (3 deg/s)\n"
	                         "ships.A.gear.mode = slender_body\n"
	                         "ships.A.tanks.fore.mass = 20000 kg (20 t)\n"
	                         "ships.A.tanks.fore.density = 1025 kg/m^3\n"
	                         "ships.A.tanks.aft.mass = 5000 kg (5 t)\n"
	                         "ships.A.tanks.aft.density = 1000 kg/m^3\n");
	/* an absent optional value and an empty list */
	sh->draft = AB_NAN;
	sh->nx = 0;
	buf[0] = '\0';
	schema_visit(&ship_schema, sh, "", collect, buf);
	assert_non_null(strstr(buf, "\ndraft = (not set)\n"));
	assert_non_null(strstr(buf, "\nx = (none)\n"));
	assert_non_null(strstr(buf, "\ngear.rate = ")); /* no prefix: no leading dot */
	free(buf);
	free(sh);
}

/* ---- Froude scaling ------------------------------------------------------------------- */

static void test_froude_scale(void **state)
{
	(void)state;
	struct t_ship *sh = bound_full();
	sh->x[3] = 7.0; /* beyond the count: not a value, not scaled */
	sh->draft = AB_NAN;
	schema_froude_scale(&ship_schema, sh, 4.0);
	/* lambda^(m + 3 kg + s/2) with lambda = 4 */
	assert_true(sh->length == 400.0);                 /* m: 4 (once, though "lpp" shares it) */
	assert_true(isnan(sh->draft));                    /* NaN stays NaN */
	assert_true(sh->speed == 2.0 * 10.0 * AB_KNOT);   /* m/s: 4^(1/2) = 2 */
	assert_true(sh->heading == 90.0 * AB_DEG);        /* rad: unchanged */
	assert_true(sh->period == 240.0);                 /* s: 2 */
	assert_true(sh->area == 40.0);                    /* m^2: 16 */
	assert_true(sh->mass == 64.0 * 20000.0);          /* kg: 4^3 */
	assert_true(sh->thrust == 64.0 * 1000.0);         /* N = kg m/s^2: 4^(3 + 1 - 1) */
	assert_true(sh->decel == 0.5);                    /* m/s^2: 4^0, g is the same at both scales */
	assert_true(sh->viscosity == 1.19e-6);            /* SF_NOSCALE (m^2/s would be 8) */
	assert_true(sh->rho == 1025.0);                   /* kg/m^3: 4^0, and SF_NOSCALE */
	assert_true(sh->count == 3 && sh->bias == 0 && sh->model == 2);
	assert_true(sh->x[0] == 4.0 && sh->x[1] == 10.0 && sh->x[2] == 16.0 && sh->x[3] == 7.0);
	assert_true(sh->gear.rate == 0.5 * 3.0 * AB_DEG); /* rad/s: 4^(-1/2), the radian not counted */
	assert_int_equal(sh->gear.mode, 1);
	assert_true(sh->tanks[0].mass == 64.0 * 20000.0 && sh->tanks[1].mass == 64.0 * 5000.0);
	assert_true(sh->tanks[0].rho == 1025.0 && sh->tanks[1].rho == 1000.0);
	free(sh);
}

/* ---- the reference writer --------------------------------------------------------------- */

struct t_tiny {
	double span; /* [m] */
	double load; /* [N] */
	double trim; /* [m] */
	int on;
	int kind;
	int n;
	struct t_gear gear;
};

static const schema_field tiny_fields[] = {
	SF_QTYR(struct t_tiny, "span", span, 0, UNITS_D_LENGTH, 2.0, 1.0, 3.0, "rudder span"),
	SF_QTY(struct t_tiny, "load", load, SF_REQUIRED | SF_POSITIVE, UNITS_D_FORCE, 0.0, "design load"),
	SF_QTY(struct t_tiny, "trim", trim, SF_NAN_DEFAULT, UNITS_D_LENGTH, 0.0, "from the hydrostatics"),
	SF_BOOL(struct t_tiny, "on", on, 1, "enabled"),
	SF_ENUM(struct t_tiny, "kind", kind, kinds, 2, "model"),
	SF_INT(struct t_tiny, "n", n, 0, 1, 0, 4, "blades"),
	SF_MAP(struct t_tiny, "gear", gear, gear_schema, 0, "steering gear"),
};
static const schema tiny_schema = SCHEMA_DEF("tiny", tiny_fields, NULL, "A tiny table for the reference writer.");

static void put_line(void *ctx, const char *line)
{
	char *buf = ctx;
	size_t n = strlen(buf);
	snprintf(buf + n, 4096 - n, "%s\n", line);
}

static void test_doc(void **state)
{
	(void)state;
	char *buf = calloc(1, 4096);
	assert_non_null(buf);
	schema_doc(&tiny_schema, "", put_line, buf);
	/* one table per mapping, nested ones after it under their dotted path; the
	 * defaults and ranges in the same formats as check prints them */
	assert_string_equal(buf,
	                    "#### `top level` (tiny)\n"
	                    "\n"
	                    "A tiny table for the reference writer.\n"
	                    "\n"
	                    "| key | type | default | meaning |\n"
	                    "|---|---|---|---|\n"
	                    "| `span` | a length (m) | 2 m | rudder span; from 1 m to 3 m |\n"
	                    "| `load` | a force (m*kg/s^2) | **required** | design load; positive |\n"
	                    "| `trim` | a length (m) | not set | from the hydrostatics |\n"
	                    "| `on` | true/false | true | enabled |\n"
	                    "| `kind` | one of: derivative \\| slender_body \\| mmg | mmg | model |\n"
	                    "| `n` | whole number | 1 | blades; from 0 to 4 |\n"
	                    "| `gear` | mapping | — | steering gear |\n"
	                    "\n"
	                    "#### `gear` (gear)\n"
	                    "\n"
	                    "The steering gear.\n"
	                    "\n"
	                    "| key | type | default | meaning |\n"
	                    "|---|---|---|---|\n"
	                    "| `rate` | an angular rate (rad/s) | 0.03490658504 rad/s (2 deg/s) | steering rate; from "
	                    "0.00872664626 rad/s (0.5 deg/s) to 0.1745329252 rad/s (10 deg/s) |\n"
	                    "| `mode` | one of: derivative \\| slender_body \\| mmg | slender_body | hull-force "
	                    "model |\n"
	                    "\n");
	/* under a prefix, the nested table's heading carries the whole path */
	buf[0] = '\0';
	schema_doc(&tiny_schema, "ships.A", put_line, buf);
	assert_non_null(strstr(buf, "#### `ships.A` (tiny)\n"));
	assert_non_null(strstr(buf, "\n#### `ships.A.gear` (gear)\n"));
	free(buf);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_defaults),     cmocka_unit_test(test_bind_full),
		cmocka_unit_test(test_bind_forms),   cmocka_unit_test(test_bind_errors),
		cmocka_unit_test(test_bind_partial), cmocka_unit_test(test_check),
		cmocka_unit_test(test_fail_positions), cmocka_unit_test(test_lookup),
		cmocka_unit_test(test_visit),        cmocka_unit_test(test_froude_scale),
		cmocka_unit_test(test_doc),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
