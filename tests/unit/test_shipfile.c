/*
 * test_shipfile.c - every rule of the ship-file loader, one test per error class, each
 * checking the message and its file:line:column; --set; derived (Froude-scaled) ships;
 * hull-form-only files; the shipped ship files load.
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

#include "scenarios/shipfile.h"
#include "tests/testutil.h"

/* A small but complete ship: a box-ish hull with parabolic ends. */
static const char good[] =
	"name: test ship\n"                                   /* 1 */
	"particulars:\n"                                      /* 2 */
	"  lpp: 100 m\n"                                      /* 3 */
	"  beam: 16 m\n"                                      /* 4 */
	"  draft: 6 m\n"                                      /* 5 */
	"  displacement: 7000 t\n"                            /* 6 */
	"  lcg: 0 m\n"                                        /* 7 */
	"  zg: 0.5 m\n"                                       /* 8 */
	"  kxx: 6 m\n"                                        /* 9 */
	"  kzz: 25 m\n"                                       /* 10 */
	"  speed: 12 kn\n"                                    /* 11 */
	"hull:\n"                                             /* 12 */
	"  sectional_area:\n"                                 /* 13 */
	"    x: {unit: m, values: [-50, -25, 0, 25, 50]}\n"   /* 14 */
	"    area: [0 m^2, 80 m^2, 94 m^2, 80 m^2, 0 m^2]\n"  /* 15 */
	"rudder:\n"                                           /* 16 */
	"  area: 12 m^2\n"                                    /* 17 */
	"  max_angle: 35 deg\n"                               /* 18 */
	"propeller:\n"                                        /* 19 */
	"  diameter: 4 m\n"                                   /* 20 */
	"  max_rpm: 150 rpm\n"                                /* 21 */
	"model: slender_body\n";                              /* 22 */

/* The same ship with its hull as section offsets: a box-like midship (a flat bottom out
 * to 8 m, then the side), V-ish quarter sections, and the ends as lines of no breadth. */
static const char good_off[] =
	"name: offsets ship\n"                                     /* 1 */
	"particulars:\n"                                           /* 2 */
	"  lpp: 100 m\n"                                           /* 3 */
	"  beam: 16 m\n"                                           /* 4 */
	"  draft: 6 m\n"                                           /* 5 */
	"  displacement: 7000 t\n"                                 /* 6 */
	"  lcg: 0 m\n"                                             /* 7 */
	"  zg: -1.5 m\n"                                           /* 8 */
	"  kxx: 6 m\n"                                             /* 9 */
	"  kzz: 25 m\n"                                            /* 10 */
	"  speed: 12 kn\n"                                         /* 11 */
	"hull:\n"                                                  /* 12 */
	"  offsets:\n"                                             /* 13 */
	"    - {x: -50 m, y: [0, 0], z: [0, 6 m]}\n"               /* 14 */
	"    - {x: -25 m, y: [0, 6 m, 7 m], z: [0, 0, 6 m]}\n"     /* 15 */
	"    - {x: 0, y: {unit: m, values: [0, 8, 8]}, z: {unit: m, values: [0, 0, 6]}}\n" /* 16 */
	"    - {x: 25 m, y: [0, 6 m, 7 m], z: [0, 0, 6 m]}\n"      /* 17 */
	"    - {x: 50 m, y: [0, 0], z: [0, 6 m]}\n"                /* 18 */
	"rudder:\n"                                                /* 19 */
	"  area: 12 m^2\n"                                         /* 20 */
	"  max_angle: 35 deg\n"                                    /* 21 */
	"propeller:\n"                                             /* 22 */
	"  diameter: 4 m\n"                                        /* 23 */
	"  max_rpm: 150 rpm\n"                                     /* 24 */
	"model: slender_body\n";                                    /* 25 */

/* base with the text `from` replaced by `to` (or with `to` appended when from is NULL). */
static const char *variant_of(const char *base, const char *from, const char *to)
{
	static char buf[8192];
	if (!from) {
		snprintf(buf, sizeof buf, "%s%s", base, to);
		return buf;
	}
	const char *p = strstr(base, from);
	assert_non_null(p);
	snprintf(buf, sizeof buf, "%.*s%s%s", (int)(p - base), base, to, p + strlen(from));
	return buf;
}


static ab_status load_text(const char *text, struct ship_def *sd, ab_error *e, const char **path)
{
	*path = tu_write(1, "ship.yaml", text);
	ab_error_clear(e);
	return shipfile_load(*path, NULL, 0, false, sd, e);
}

struct bad {
	const char *from, *to; /* edit of `good` */
	int line, col;          /* expected position */
	const char *field;      /* expected field path */
	const char *want;       /* expected substring of the message */
};

static void expect_bad_in(const char *base, const struct bad *b, size_t i)
{
	struct ship_def *sd = malloc(sizeof *sd);
	memset(sd, 0xab, sizeof *sd);
	ab_error e;
	const char *path;
	ab_status s = load_text(variant_of(base, b->from, b->to), sd, &e, &path);
	if (s != AB_EINPUT)
		fail_msg("case %zu (%s): accepted", i, b->want);
	if (!strstr(e.msg, b->want))
		fail_msg("case %zu: \"%s\" lacks \"%s\"", i, e.msg, b->want);
	if (strcmp(e.file, path) != 0)
		fail_msg("case %zu: file \"%s\"", i, e.file);
	if (e.line != b->line || e.column != b->col)
		fail_msg("case %zu: at %d:%d, expected %d:%d (%s)", i, e.line, e.column, b->line, b->col, e.msg);
	if (strcmp(e.field, b->field) != 0)
		fail_msg("case %zu: field \"%s\", expected \"%s\"", i, e.field, b->field);
	/* nothing half-loaded: the caller's struct is untouched */
	unsigned char *bytes = (unsigned char *)sd;
	for (size_t k = 0; k < sizeof *sd; k++)
		if (bytes[k] != 0xab)
			fail_msg("case %zu: output written at byte %zu", i, k);
	free(sd);
}

static void expect_bad(const struct bad *b, size_t i)
{
	expect_bad_in(good, b, i);
}

static void test_good_loads(void **state)
{
	(void)state;
	struct ship_def *sd = calloc(1, sizeof *sd);
	ab_error e;
	const char *path;
	ab_status s = load_text(good, sd, &e, &path);
	if (s)
		fail_msg("%s", e.msg);
	assert_string_equal(sd->name, "test ship");
	assert_true(sd->p.lpp == 100.0);
	assert_true(sd->p.mass == 7000e3);
	tu_assert_near(sd->p.speed, 12 * 1852.0 / 3600.0, 1e-12);
	tu_assert_near(sd->rudder.max_angle, 35 * M_PI / 180, 1e-15);
	tu_assert_near(sd->p.kg, 6.5, 1e-12);            /* kg = zg + draft */
	assert_true(sd->rudder.x == -50.0);              /* default: -lpp/2 */
	assert_true(isfinite(sd->p.gm) && sd->p.gm > 0); /* derived from the hydrostatics */
	assert_int_equal(sd->model, SHIP_MODEL_SLENDER);
	assert_true(sd->p.rho == 1025.0);
	free(sd);
}

static void test_error_classes(void **state)
{
	(void)state;
	const struct bad cases[] = {
		/* wrong dimension, at the value */
		{"  area: 12 m^2\n", "  area: 25 kn\n", 17, 9, "rudder.area", "expected an area (m^2), got \"25 kn\""},
		/* unknown key with did-you-mean, at the key */
		{"  area: 12 m^2\n", "  aera: 12 m^2\n", 17, 3, "rudder.aera", "unknown key \"aera\" (did you mean \"area\"?)"},
		/* unknown key without a close match lists the keys */
		{"model: slender_body\n", "colour: red\n", 22, 1, "colour", "expected one of: name, derive, particulars"},
		/* missing required key, at its mapping */
		{"  lpp: 100 m\n", "", 3, 3, "particulars.lpp", "missing required key \"lpp\" (a length (m)"},
		/* duplicate key */
		{"  beam: 16 m\n", "  beam: 16 m\n  beam: 17 m\n", 5, 3, "beam", "duplicate key \"beam\" (first at line 4)"},
		/* non-finite */
		{"  beam: 16 m\n", "  beam: .nan\n", 4, 9, "particulars.beam", "not a finite number"},
		/* huge number */
		{"  beam: 16 m\n", "  beam: 1e400 m\n", 4, 9, "particulars.beam", "out of the representable range"},
		/* out of range */
		{"  max_angle: 35 deg\n", "  max_angle: 100 deg\n", 18, 14, "rudder.max_angle",
		 "must be between 0.0872664626 rad (5 deg) and 1.221730476 rad (70 deg)"},
		/* zero and negative dimensions */
		{"  beam: 16 m\n", "  beam: 0 m\n", 4, 9, "particulars.beam", "must be positive"},
		{"  draft: 6 m\n", "  draft: -6 m\n", 5, 10, "particulars.draft", "must be positive"},
		/* wrong types */
		{"rudder:\n  area: 12 m^2\n  max_angle: 35 deg\n", "rudder: 5\n", 16, 9, "rudder",
		 "expected a mapping of keys (rudder), got a single value"},
		{"  beam: 16 m\n", "  beam: [16]\n", 4, 9, "particulars.beam", "expected a length (m), got a list"},
		{"  beam: 16 m\n", "  beam:\n", 4, 8, "particulars.beam", "expected a length (m), got nothing"},
		{"    x: {unit: m, values: [-50, -25, 0, 25, 50]}\n", "    x: 7\n", 14, 8, "hull.sectional_area.x",
		 "expected a list"},
		{"  max_rpm: 150 rpm\n", "  max_rpm: 150 rpm\n  blades: 3.5\n", 22, 11, "propeller.blades",
		 "expected a whole number"},
		/* unknown choice */
		{"model: slender_body\n", "model: slendr_body\n", 22, 8, "model",
		 "unknown choice \"slendr_body\" (did you mean \"slender_body\"?)"},
		/* tables */
		{"values: [-50, -25, 0, 25, 50]", "values: [-50, -25, 0, 0, 50]", 14, 40, "hull.sectional_area.x[3]",
		 "must increase along the list"},
		{"80 m^2, 0 m^2]", "80 m^2]", 15, 11, "hull.sectional_area.area", "4 areas for 5 stations"},
		{"    x: {unit: m, values: [-50, -25, 0, 25, 50]}\n    area: [0 m^2, 80 m^2, 94 m^2, 80 m^2, 0 m^2]\n",
		 "    x: [-50 m, 50 m]\n    area: [0 m^2, 0 m^2]\n", 14, 5, "hull.sectional_area.x", "at least 3 stations"},
		{"94 m^2", "-94 m^2", 15, 11, "hull.sectional_area.area", "area[2] = -94 m^2 is negative"},
		{"[0 m^2, 80 m^2, 94 m^2, 80 m^2, 0 m^2]", "[0 m^2, 800 m^2, 940 m^2, 800 m^2, 0 m^2]", 14, 5,
		 "hull.sectional_area", "the sectional areas hold"},
		{"{unit: m, values: [-50, -25, 0, 25, 50]}", "[-50 m, -25 kn, 0 m, 25 m, 50 m]", 14, 16,
		 "hull.sectional_area.x[1]", "expected a length (m), got \"-25 kn\""},
		{"unit: m,", "unit: kn,", 14, 15, "hull.sectional_area.x", "expected a length (m), got unit \"kn\""},
		/* a bare number where the field has a dimension: refused with the fix, in the
		 * field's familiar unit; in a list, at the item */
		{"  beam: 16 m\n", "  beam: 16\n", 4, 9, "particulars.beam",
		 "16 has no unit; write \"16 m\""},
		{"  speed: 12 kn\n", "  speed: 12\n", 11, 10, "particulars.speed", "12 has no unit; write \"12 kn\" or \"12 m/s\""},
		{"  max_angle: 35 deg\n", "  max_angle: 35\n", 18, 14, "rudder.max_angle",
		 "35 has no unit; write \"35 deg\" or \"35 rad\""},
		{"[0 m^2, 80 m^2,", "[0 m^2, 80,", 15, 19, "hull.sectional_area.area[1]", "80 has no unit; write \"80 m^2\""},
		{"[0 m^2, 80 m^2,", "[0, 80,", 15, 15, "hull.sectional_area.area[1]", "80 has no unit; write \"80 m^2\""},
		/* cross-field rules */
		{"  displacement: 7000 t\n", "  displacement: 7000 t\n  mass: 7000 t\n", 7, 9, "particulars.mass",
		 "give the displacement or the mass, not both"},
		{"  displacement: 7000 t\n", "", 3, 3, "particulars.displacement", "missing required key \"displacement\""},
		{"  zg: 0.5 m\n", "  zg: 0.5 m\n  kg: 6.5 m\n", 9, 7, "particulars.kg", "give kg (above the keel) or zg"},
		{"  zg: 0.5 m\n", "  zg: 30 m\n", 8, 7, "particulars.zg", "outside the ship"},
		{"  zg: 0.5 m\n", "  zg: 10 m\n", 8, 7, "particulars.zg", "the ship would capsize"},
		{"propeller:\n  diameter: 4 m\n  max_rpm: 150 rpm\n", "", 1, 1, "propeller", "needs a `propeller:`"},
		{"model: slender_body\n", "model: mmg\n", 22, 8, "model", "model `mmg` needs its data under `mmg:`"},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
		expect_bad(&cases[i], i);
}

static void test_set(void **state)
{
	(void)state;
	const char *path = tu_write(2, "ship.yaml", good);
	struct ship_def *sd = calloc(1, sizeof *sd);
	ab_error e;
	struct shipfile_set sets[] = {{"rudder.area", "30 m^2"}, {"rudder.time_constant", "2 s"},
	                              {"hull.sectional_area.area[2]", "95 m^2"}};
	assert_int_equal(shipfile_load(path, sets, 3, false, sd, &e), AB_OK);
	assert_true(sd->rudder.area == 30.0);
	assert_true(sd->rudder.time_constant == 2.0);
	assert_true(sd->hull.sec.area[2] == 95.0);
	struct shipfile_set bad[] = {{"rudder.aera", "30 m^2"}};
	assert_int_equal(shipfile_load(path, bad, 1, false, sd, &e), AB_EINPUT);
	assert_string_equal(e.file, "--set rudder.aera");
	assert_string_equal(e.field, "rudder.aera");
	assert_non_null(strstr(e.msg, "did you mean \"area\""));
	struct shipfile_set badv[] = {{"rudder.area", "25 kn"}};
	assert_int_equal(shipfile_load(path, badv, 1, false, sd, &e), AB_EINPUT);
	char buf[1024];
	ab_error_format(&e, buf, sizeof buf);
	assert_string_equal(buf, "--set rudder.area: rudder.area: expected an area (m^2), got \"25 kn\": "
	                         "that is a speed (m/s); write m^2 or ft^2");
	/* a bare number in --set meets the file's rule: refused with the fix */
	struct shipfile_set bare[] = {{"rudder.area", "30"}};
	assert_int_equal(shipfile_load(path, bare, 1, false, sd, &e), AB_EINPUT);
	ab_error_format(&e, buf, sizeof buf);
	assert_string_equal(buf, "--set rudder.area: rudder.area: 30 has no unit; write \"30 m^2\"");
	struct shipfile_set empty[] = {{"rudder.area", ""}};
	assert_int_equal(shipfile_load(path, empty, 1, false, sd, &e), AB_EINPUT);
	assert_non_null(strstr(e.msg, "no value"));
	struct shipfile_set cross[] = {{"rudder.area.x", "1"}};
	assert_int_equal(shipfile_load(path, cross, 1, false, sd, &e), AB_EUSAGE);
	free(sd);
}

static void test_shipped_files(void **state)
{
	(void)state;
	struct ship_def *a = calloc(1, sizeof *a), *b = calloc(1, sizeof *b);
	ab_error e;
	if (shipfile_load(tu_src("scenarios/ships/mariner.yaml"), NULL, 0, false, a, &e))
		fail_msg("mariner: %s:%d:%d: %s", e.file, e.line, e.column, e.msg);
	/* the particulars reproduce the set's primes (mariner.m): m' = 798e-5, Iz' = 39.2e-5,
	 * xG' = -0.023, to the 7 digits the file carries */
	double h = 0.5 * a->p.rho * pow(a->p.lpp, 3);
	tu_assert_rel(a->p.mass / h, 798e-5, 1e-7);
	tu_assert_rel(a->p.mass * a->p.kzz * a->p.kzz / (h * a->p.lpp * a->p.lpp), 39.2e-5, 1e-6);
	tu_assert_rel(a->p.lcg / a->p.lpp, -0.023, 1e-6);
	if (shipfile_load(tu_src("scenarios/ships/mariner-1.4.yaml"), NULL, 0, false, b, &e))
		fail_msg("mariner-1.4: %s:%d:%d: %s", e.file, e.line, e.column, e.msg);
	/* Froude scaling by 1.4: lengths, masses, speeds, rates; overrides on top */
	const double l = 1.4;
	tu_assert_near(b->p.lpp, l * a->p.lpp, 1e-9);
	tu_assert_near(b->p.mass, l * l * l * a->p.mass, 1e-3);
	tu_assert_near(b->p.speed, sqrt(l) * a->p.speed, 1e-12);
	tu_assert_near(b->deriv.u0, sqrt(l) * a->deriv.u0, 1e-12);
	tu_assert_near(b->prop.rpm_max, a->prop.rpm_max / sqrt(l), 1e-12);
	tu_assert_near(b->prop.diameter, 9.38, 1e-9);                  /* seed: 9.38 m */
	tu_assert_near(b->hull.sec.area[20], l * l * a->hull.sec.area[20], 1e-9);
	assert_true(b->rudder.area == 35.74);                          /* seed's DNV estimate */
	tu_assert_near(b->p.zg, -3.90, 1e-12);                         /* seed */
	tu_assert_near(b->rudder.max_rate, a->rudder.max_rate, 1e-15); /* same gear */
	assert_true(b->deriv.Yv == a->deriv.Yv);                       /* primes unchanged */
	assert_true(b->rudder.max_angle == a->rudder.max_angle);       /* angles unchanged */
	assert_true(b->p.rho == a->p.rho);                             /* water unchanged */
	assert_string_equal(b->name, "MARINER x1.4");
	assert_true(b->source.froude_scale == 1.4);
	assert_non_null(strstr(b->source.from, "mariner.yaml"));
	/* the files written before offsets and kyy existed load as they did: no offsets, kyy
	 * left to its default, the waterline from their own tables */
	const char *const files[] = {"mariner.yaml", "mariner-1.4.yaml", "kvlcc2-l7.yaml", "olna.yaml",
	                             "king-george-v.yaml"};
	for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
		char rel[96];
		snprintf(rel, sizeof rel, "scenarios/ships/%s", files[i]);
		if (shipfile_load(tu_src(rel), NULL, 0, true, a, &e))
			fail_msg("%s: %s:%d:%d: %s", files[i], e.file, e.line, e.column, e.msg);
		assert_int_equal(a->hull.off.n, 0);
		assert_int_equal(a->hull.wl.n, 0);
		assert_true(isnan(a->p.kyy));
	}
	free(a);
	free(b);
}

static void test_derive_errors(void **state)
{
	(void)state;
	struct ship_def *sd = calloc(1, sizeof *sd);
	ab_error e;
	const char *self = tu_write(3, "loop.yaml", "derive: {from: loop.yaml, froude_scale: 2}\nname: loop\n");
	assert_int_equal(shipfile_load(self, NULL, 0, false, sd, &e), AB_EINPUT);
	assert_non_null(strstr(e.msg, "more than 4 deep"));
	const char *missing = tu_write(3, "d.yaml", "derive: {from: none.yaml}\nname: d\n");
	assert_int_equal(shipfile_load(missing, NULL, 0, false, sd, &e), AB_EIO);
	assert_non_null(strstr(e.msg, "cannot open"));
	free(sd);
}

static void test_hull_only(void **state)
{
	(void)state;
	struct ship_def *sd = calloc(1, sizeof *sd);
	ab_error e;
	const char *p = tu_write(4, "kgv.yaml",
	                         "ship:\n  name: KGV\n  length: 225.56 m\n  beam: 31.39 m\n  draft: 8.93 m\n"
	                         "  sectional_area: {form: parabolic, midship_area: 283.35 m^2, displacement: 36890 t}\n");
	assert_int_equal(shipfile_load(p, NULL, 0, false, sd, &e), AB_EINPUT);
	assert_non_null(strstr(e.msg, "hull-form-only"));
	if (shipfile_load(p, NULL, 0, true, sd, &e))
		fail_msg("%s", e.msg);
	assert_true(sd->source.hull_only);
	/* S = Sm (1 - |2x/L|^p) with V = Sm L p/(p+1): p = Cp/(1 - Cp), Cp = V/(Sm L) */
	double v = 36890e3 / 1025.0, cp = v / (283.35 * 225.56);
	tu_assert_near(sd->hull.form.exponent, cp / (1 - cp), 1e-12);
	const char *q = tu_write(4, "p.yaml", "ship:\n  name: P\n  length: 100 m\n  beam: 10 m\n  draft: 5 m\n"
	                                      "  sectional_area: {form: parabolic, midship_area: 40 m^2}\n");
	assert_int_equal(shipfile_load(q, NULL, 0, true, sd, &e), AB_OK);
	assert_true(sd->hull.form.exponent == 2.0);
	const char *r = tu_write(4, "r.yaml", "ship:\n  name: P\n  length: 100 m\n  beam: 10 m\n  draft: 5 m\n"
	                                      "  sectional_area: {form: parabolic, x: [1 m, 2 m, 3 m]}\n");
	assert_int_equal(shipfile_load(r, NULL, 0, true, sd, &e), AB_EINPUT);
	assert_non_null(strstr(e.msg, "not x and area"));
	free(sd);
}

/* Every rule of the offsets, at the value that breaks it. */
static void test_offsets_errors(void **state)
{
	(void)state;
	const struct bad cases[] = {
		{"z: [0, 0, 6 m]}\n    - {x: 0", "z: [0, 6 m]}\n    - {x: 0", 15, 39, "hull.offsets[1].z",
		 "2 heights (z) for 3 half-breadths (y)"},
		{"y: [0, 0], z: [0, 6 m]}\n    - {x: -25", "y: [0], z: [6 m]}\n    - {x: -25", 14, 21, "hull.offsets[0].y",
		 "a section needs at least 2 points, the keel and the waterline (got 1)"},
		{"y: [0, 6 m, 7 m], z: [0, 0, 6 m]}\n    - {x: 0", "y: [0, -6 m, 7 m], z: [0, 0, 6 m]}\n    - {x: 0", 15, 25, "hull.offsets[1].y[1]",
		 "half-breadth -6 m is negative"},
		{"z: [0, 0, 6 m]}\n    - {x: 0", "z: [0, 7 m, 6 m]}\n    - {x: 0", 15, 48, "hull.offsets[1].z",
		 "heights must rise from the keel to the waterline (6 m after 7 m, at point 2)"},
		{"z: [0, 0, 6 m]}\n    - {x: 50", "z: [0, 0, 5.9 m]}\n    - {x: 50", 17, 45, "hull.offsets[3].z[2]",
		 "its height must be the draft 6 m (within 0.1 %), got 5.9 m"},
		{"y: [0, 6 m, 7 m], z: [0, 0, 6 m]}\n    - {x: 0", "y: [1 m, 6 m, 7 m], z: [0, 0, 6 m]}\n    - {x: 0", 15, 22, "hull.offsets[1].y[0]",
		 "the first point is the keel and must be on the centreline (0 m), got 1 m"},
		{"values: [0, 8, 8]}, z: {unit: m, values: [0, 0, 6]}", "values: [0, 8, 4, 8]}, z: {unit: m, values: [0, 0, 0, 6]}", 16, 42, "hull.offsets[2].y[2]",
		 "the section crosses itself: segment 0-1 meets segment 1-2"},
		{"{x: 25 m,", "{x: -30 m,", 17, 11, "hull.offsets[3].x",
		 "stations must increase in x, stern first (-30 m after 0 m)"},
		{"values: [0, 8, 8]}, z: {unit: m, values: [0, 0, 6]}", "values: [0, 8, 8, 8]}, z: {unit: m, values: [0, 0, 0, 6]}", 16, 42, "hull.offsets[2].y[2]",
		 "point 2 repeats point 1 (a segment of no length)"},
		{"z: [0, 0, 6 m]}\n    - {x: 0", "z: [-1 m, 0, 6 m]}\n    - {x: 0", 15, 40, "hull.offsets[1].z[0]",
		 "height -1 m is below the keel"},
		{"    - {x: -25 m, y: [0, 6 m, 7 m], z: [0, 0, 6 m]}\n    - {x: 0, y: {unit: m, values: [0, 8, 8]}, z: {unit: m, values: [0, 0, 6]}}\n    - {x: 25 m, y: [0, 6 m, 7 m], z: [0, 0, 6 m]}\n", "", 14, 5, "hull.offsets",
		 "offsets need at least 3 stations, got 2"},
		{"    - {x: 50 m, y: [0, 0], z: [0, 6 m]}\n", "    - {x: 50 m, y: [0, 0], z: [0, 6 m]}\n  sectional_area: {x: [-50 m, 0, 50 m], area: [0, 150 m^2, 0]}\n", 15, 7, "hull.offsets[1]",
		 "more than 5% of the largest area"},
		{"  kzz: 25 m\n", "  kzz: 25 m\n  kyy: 60 m\n", 11, 8, "particulars.kyy",
		 "a pitch radius of gyration of 60 m exceeds half the length (50 m)"},
		{"  offsets:\n    - {x: -50 m, y: [0, 0], z: [0, 6 m]}\n    - {x: -25 m, y: [0, 6 m, 7 m], z: [0, 0, 6 m]}\n    - {x: 0, y: {unit: m, values: [0, 8, 8]}, z: {unit: m, values: [0, 0, 6]}}\n    - {x: 25 m, y: [0, 6 m, 7 m], z: [0, 0, 6 m]}\n    - {x: 50 m, y: [0, 0], z: [0, 6 m]}\n", "  waterline: {x: [-50 m, 0, 50 m], half_breadth: [0, 8 m, 0]}\n", 13, 3, "hull.sectional_area",
		 "missing required key \"sectional_area\" (the sectional-area curve), or give the section `offsets:`"},
		{"y: [0, 0], z: [0, 6 m]}\n    - {x: -25", "yy: [0, 0], z: [0, 6 m]}\n    - {x: -25", 14, 18, "hull.offsets[0].yy",
		 "unknown key \"yy\" (did you mean \"y\"?)"},
		{"6 m, 7 m], z: [0, 0, 6 m]}\n    - {x: 0", "6, 7 m], z: [0, 0, 6 m]}\n    - {x: 0", 15, 25, "hull.offsets[1].y[1]",
		 "6 has no unit; write \"6 m\""},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
		expect_bad_in(good_off, &cases[i], i);
}

/* More than SHIPDEF_MAX_OFFSET_POINTS (8192) points over all stations: 4 stations of 2100,
 * refused at the station that would pass the limit. */
static void test_offsets_too_many(void **state)
{
	(void)state;
	static char text[262144]; /* 4 x 2100 points of about 15 characters */
	size_t k = (size_t)snprintf(text, sizeof text, "%.*s", (int)(strstr(good_off, "  offsets:") - good_off),
	                            good_off);
	k += (size_t)snprintf(text + k, sizeof text - k, "  offsets:\n");
	for (int st = 0; st < 4; st++) {
		k += (size_t)snprintf(text + k, sizeof text - k, "    - {x: %d m, y: {unit: m, values: [0", -45 + 30 * st);
		for (int j = 1; j < 2100; j++)
			k += (size_t)snprintf(text + k, sizeof text - k, ", %d", j == 2099 ? 7 : 0);
		k += (size_t)snprintf(text + k, sizeof text - k, "]}, z: {unit: m, values: [0");
		for (int j = 1; j < 2100; j++)
			k += (size_t)snprintf(text + k, sizeof text - k, ", %.10g", 6.0 * j / 2099.0);
		k += (size_t)snprintf(text + k, sizeof text - k, "]}}\n");
	}
	snprintf(text + k, sizeof text - k, "%s", strstr(good_off, "rudder:"));
	struct ship_def *sd = calloc(1, sizeof *sd);
	ab_error e;
	const char *path;
	assert_int_equal(load_text(text, sd, &e, &path), AB_EINPUT);
	assert_string_equal(e.field, "hull.offsets[3].y");
	assert_non_null(strstr(e.msg, "more than 8192 offset points over all stations (this one would end at point 8400)"));
	assert_int_equal(e.line, 17);
	assert_int_equal(e.column, 7);
	free(sd);
}

static void test_offsets_load(void **state)
{
	(void)state;
	struct ship_def *sd = calloc(1, sizeof *sd);
	ab_error e;
	const char *path;
	if (load_text(good_off, sd, &e, &path))
		fail_msg("%s:%d:%d: %s", e.file, e.line, e.column, e.msg);
	const struct ship_offsets *o = &sd->hull.off;
	assert_int_equal(o->n, 5);
	assert_int_equal(o->npoints, 13);
	const size_t first[5] = {0, 2, 5, 8, 11}, count[5] = {2, 3, 3, 3, 2};
	for (size_t k = 0; k < 5; k++) {
		assert_true(o->x[k] == -50.0 + 25.0 * (double)k);
		assert_int_equal(o->first[k], first[k]);
		assert_int_equal(o->count[k], count[k]);
	}
	/* station 2, written {unit: m, values: [...]}: in SI, keel first */
	assert_true(o->y[5] == 0.0 && o->y[6] == 8.0 && o->y[7] == 8.0);
	assert_true(o->z[5] == 0.0 && o->z[6] == 0.0 && o->z[7] == 6.0);
	/* the sectional areas from the segments, 2 sum (y_j + y_j+1)/2 dz: the quarter
	 * sections (0,0)-(6,0)-(7,6) hold (6 + 7) 6 = 78 m^2, the box 2 8 6 = 96 m^2; beams and
	 * the waterline from the last points; every number exact in doubles */
	const double area[5] = {0, 78, 96, 78, 0}, beam[5] = {0, 14, 16, 14, 0};
	assert_int_equal(sd->hull.sec.n, 5);
	for (size_t k = 0; k < 5; k++) {
		assert_true(sd->hull.sec.x[k] == o->x[k]);
		assert_true(sd->hull.sec.area[k] == area[k]);
		assert_true(sd->hull.sec.beam[k] == beam[k]);
		assert_true(sd->hull.sec.draft[k] == 6.0);
		assert_true(sd->hull.wl.half_breadth[k] == 0.5 * beam[k]);
	}
	/* kyy absent: NaN, the seakeeping module's 0.25 lpp (shipdef.h) */
	assert_true(isnan(sd->p.kyy));
	/* --set reaches the points: the file's rules apply to them */
	const char *p = tu_write(5, "off.yaml", good_off);
	struct shipfile_set sets[] = {{"hull.offsets[1].y", "[0, 6 m, 7.5 m]"}, {"particulars.kyy", "24 m"}};
	if (shipfile_load(p, sets, 2, false, sd, &e))
		fail_msg("%s", e.msg);
	assert_true(sd->hull.sec.area[1] == 81.0); /* (6 + 7.5) 6 */
	assert_true(sd->p.kyy == 24.0);
	struct shipfile_set bad[] = {{"hull.offsets[1].y", "[0, -6 m, 7.5 m]"}};
	assert_int_equal(shipfile_load(p, bad, 1, false, sd, &e), AB_EINPUT);
	assert_string_equal(e.field, "hull.offsets[1].y[1]");
	assert_string_equal(e.file, "--set hull.offsets[1].y");
	/* a table beside the offsets within 5 % of the largest area: the table is the curve */
	const char *t = tu_write(5, "both.yaml",
	                         variant_of(good_off, "rudder:\n",
	                                    "  sectional_area:\n    x: [-50 m, -25 m, 0, 25 m, 50 m]\n"
	                                    "    area: [0, 80 m^2, 95 m^2, 80 m^2, 0]\nrudder:\n"));
	if (shipfile_load(t, NULL, 0, false, sd, &e))
		fail_msg("%s:%d:%d: %s", e.file, e.line, e.column, e.msg);
	assert_true(sd->hull.sec.area[2] == 95.0);
	assert_true(sd->hull.wl.half_breadth[2] == 8.0);
	free(sd);
}

/* Writes text as name in the folder of the file beside; returns its path (static). */
static const char *write_beside(const char *beside, const char *name, const char *text)
{
	static char path[2][1024];
	static int slot;
	char *p = path[slot++ % 2];
	const char *slash = strrchr(beside, '/');
	snprintf(p, sizeof path[0], "%.*s/%s", (int)(slash - beside), beside, name);
	FILE *f = fopen(p, "w");
	assert_non_null(f);
	fputs(text, f);
	fclose(f);
	return p;
}

/* A derived ship scales the points and kyy as lengths (Froude, lambda = 2). */
static void test_offsets_derived(void **state)
{
	(void)state;
	struct ship_def *a = calloc(1, sizeof *a), *b = calloc(1, sizeof *b);
	ab_error e;
	const char *base = tu_write(6, "base.yaml", variant_of(good_off, "  kzz: 25 m\n", "  kzz: 25 m\n  kyy: 22 m\n"));
	const char *d = write_beside(base, "d.yaml", "derive: {from: base.yaml, froude_scale: 2}\nname: twice\n");
	if (shipfile_load(base, NULL, 0, false, a, &e))
		fail_msg("%s", e.msg);
	if (shipfile_load(d, NULL, 0, false, b, &e))
		fail_msg("%s:%d:%d: %s", e.file, e.line, e.column, e.msg);
	assert_true(b->p.kyy == 2.0 * a->p.kyy);
	assert_int_equal(b->hull.off.n, a->hull.off.n);
	assert_int_equal(b->hull.off.npoints, a->hull.off.npoints);
	for (size_t k = 0; k < a->hull.off.n; k++) {
		assert_true(b->hull.off.x[k] == 2.0 * a->hull.off.x[k]);
		assert_int_equal(b->hull.off.count[k], a->hull.off.count[k]);
		assert_true(b->hull.sec.area[k] == 4.0 * a->hull.sec.area[k]); /* powers of 2: exact */
	}
	for (size_t j = 0; j < a->hull.off.npoints; j++)
		assert_true(b->hull.off.y[j] == 2.0 * a->hull.off.y[j] && b->hull.off.z[j] == 2.0 * a->hull.off.z[j]);
	assert_true(b->p.draft == 12.0);
	/* the derived ship's own offsets replace the base's, as given */
	const char *o = write_beside(base, "o.yaml",
	                         "derive: {from: base.yaml, froude_scale: 2}\nname: own\nhull:\n  offsets:\n"
	                         "    - {x: -100 m, y: [0, 0], z: [0, 12 m]}\n    - {x: 0, y: [0, 16 m, 16 m], z: [0, 0, 12 m]}\n"
	                         "    - {x: 100 m, y: [0, 0], z: [0, 12 m]}\n");
	if (shipfile_load(o, NULL, 0, false, b, &e))
		fail_msg("%s:%d:%d: %s", e.file, e.line, e.column, e.msg);
	assert_int_equal(b->hull.off.n, 3);
	assert_true(b->hull.sec.area[1] == 2.0 * 16.0 * 12.0);
	free(a);
	free(b);
}

/* Wigley I (Journee 1992): the form coefficients of the shipped offsets against the
 * formula's exact integrals, Cb = 2/3 (2/3 + 0.2 (1/3 - 1/5)) + (1/3 - 1/11) 128/315,
 * Cwp = 2/3 + 0.2 (1/3 - 1/5), Cm = 10/11 (../shared/physics/seakeeping.md §5.1:
 * 0.561, 0.693, 0.909). */
static void test_wigley(void **state)
{
	(void)state;
	struct ship_def *sd = calloc(1, sizeof *sd);
	ab_error e;
	if (shipfile_load(tu_src("scenarios/ships/wigley-1.yaml"), NULL, 0, true, sd, &e))
		fail_msg("%s:%d:%d: %s", e.file, e.line, e.column, e.msg);
	assert_true(sd->source.hull_only);
	assert_int_equal(sd->hull.off.n, 21);
	assert_int_equal(sd->hull.off.npoints, 21 * 11);
	struct shipdef_summary s;
	shipdef_summarize(sd, &s);
	const double L = 3.0, B = 0.3, T = 0.1875;
	const double cwp = 2.0 / 3.0 + 0.2 * (1.0 / 3.0 - 1.0 / 5.0);
	const double cb = 2.0 / 3.0 * cwp + (1.0 / 3.0 - 1.0 / 11.0) * 128.0 / 315.0, cm = 10.0 / 11.0;
	/* the midship section is eta = 1 - zeta^10; its 10 chords lie inside it (it is concave
	 * in z), short by the trapezoid rule's error sum h^3/12 |y''| (Abramowitz & Stegun
	 * 25.4.2), bounded here with |y''| = 45 B zeta^8/T^2 at each chord's lower end, both
	 * sides: the section coefficient is below 10/11 by no more than that bound */
	double bound = 0.0;
	for (int j = 0; j < 10; j++) {
		double h = T * (2.0 * j + 1.0) / 100.0, ze = 1.0 - j * j / 100.0;
		bound += 2.0 * h * h * h / 12.0 * 45.0 * B * pow(ze, 8) / (T * T) / (B * T);
	}
	if (!(s.cm <= cm && s.cm >= cm - bound))
		fail_msg("Cm %.5f, exact %.5f, the chords' bound %.5f", s.cm, cm, bound);
	/* Cb from the sections' volume (not the displacement): every section is short like
	 * the midship one at most (the bilge term that bends it fades as (1 - xi^2)^4), plus
	 * PCHIP along x at 21 stations, second order in L/20: (1/20)^2 = 0.0025 of Cb at most */
	double cbs = s.section_volume / (L * B * T);
	if (!(cbs <= cb && cbs >= cb - bound - 0.0025 * cb))
		fail_msg("Cb of the sections %.5f, exact %.5f", cbs, cb);
	/* the waterline points are exact; PCHIP between them, second order in L/20, and
	 * Simpson on 400 strips: within (1/20)^2 of Cwp */
	if (fabs(s.cwp - cwp) > 0.0025 * cwp)
		fail_msg("Cwp %.5f, exact %.5f", s.cwp, cwp);
	/* the displacement is rho times the exact volume, to the file's 5 digits */
	tu_assert_rel(s.volume, cb * L * B * T, 1e-5);
	assert_true(sd->p.kyy == 0.25 * L);
	assert_true(sd->p.gm > 0.0);
	free(sd);
}

/* A planner's ship: the particulars and the form coefficients, no sections. */
static const char planner[] =
	"name: planner ship\n"                                /* 1 */
	"particulars:\n"                                      /* 2 */
	"  lpp: 135 m\n"                                      /* 3 */
	"  beam: 16 m\n"                                      /* 4 */
	"  draft: 5 m\n"                                      /* 5 */
	"  displacement: 5203 t\n"                            /* 6 */
	"  lcg: -2 m\n"                                       /* 7 */
	"  kg: 7.2 m\n"                                       /* 8 */
	"  kxx: 6.1 m\n"                                      /* 9 */
	"  kzz: 33.75 m\n"                                    /* 10 */
	"  speed: 18 kn\n"                                    /* 11 */
	"hull:\n"                                             /* 12 */
	"  sectional_area:\n"                                 /* 13 */
	"    form: coefficients\n"                            /* 14 */
	"    cm: 0.78\n"                                      /* 15 */
	"    cwp: 0.75\n"                                     /* 16 */
	"    lcb: -2 m\n"                                     /* 17 */
	"rudder:\n"                                           /* 18 */
	"  area: 14 m^2\n"                                    /* 19 */
	"  max_angle: 35 deg\n"                               /* 20 */
	"propeller:\n"                                        /* 21 */
	"  diameter: 4.2 m\n"                                 /* 22 */
	"  max_rpm: 200 rpm\n"                                /* 23 */
	"model: slender_body\n";                              /* 24 */

/* The relative error of the sections' volume, against V = displacement/rho, of the
 * planner ship generated on n stations; *sd is the loaded ship. */
static double planner_volume_error(int n, struct ship_def *sd, struct shipdef_summary *sum)
{
	char st[64];
	snprintf(st, sizeof st, "    form: coefficients\n    stations: %d\n", n);
	ab_error e;
	const char *path;
	if (load_text(variant_of(planner, "    form: coefficients\n", st), sd, &e, &path))
		fail_msg("%d stations: %s:%d:%d: %s", n, e.file, e.line, e.column, e.msg);
	shipdef_summarize(sd, sum);
	return sum->section_volume / sum->volume - 1.0;
}

/* The coefficient form honours what it was given: Cb, Cp and Cm exactly (they come from
 * the displacement and the midship station, which is the largest, PCHIP not overshooting
 * its data); the sections' volume, LCB and Cwp to the quadrature error of the generated
 * stations, which the test measures by halving the spacing. */
static void test_coefficient_form(void **state)
{
	(void)state;
	struct ship_def *sd = calloc(1, sizeof *sd);
	struct shipdef_summary s41, s81;
	double e41 = planner_volume_error(41, sd, &s41);
	double cb = 5203e3 / 1025.0 / (135.0 * 16.0 * 5.0);
	tu_assert_rel(s41.cb, cb, 1e-14);                 /* the displacement's */
	tu_assert_rel(s41.cm, 0.78, 1e-14);               /* Sm = Cm B T at the midship station */
	tu_assert_rel(s41.cp, cb / 0.78, 1e-14);          /* Cp = Cb/Cm */
	tu_assert_rel(sd->hull.form.cp, cb / 0.78, 1e-14);
	assert_true(sd->hull.form.p_aft > sd->hull.form.p_fwd); /* LCB aft: the fuller run */
	/* 41 stations: the PCHIP interpolant of S = Sm (1 - |xi|^p) holds the volume to 1e-4
	 * (measured 3.5e-5), the LCB to 1e-5 L and Cwp to 1e-5 (Simpson on 400 intervals of
	 * the interpolated waterline); halving the spacing shrinks the volume error at least
	 * four-fold (PCHIP is second-order or better on smooth data, Fritsch & Carlson 1980) */
	assert_true(fabs(e41) < 1e-4);
	tu_assert_near(s41.lcb, -2.0, 1e-5 * 135.0);
	tu_assert_near(s41.cwp, 0.75, 1e-5);
	double e81 = planner_volume_error(81, sd, &s81);
	if (!(fabs(e81) < 0.25 * fabs(e41)))
		fail_msg("volume error %g at 41 stations, %g at 81: not converging", e41, e81);
	tu_assert_near(s81.lcb, -2.0, 0.25 * fabs(s41.lcb + 2.0) + 1e-12);
	/* the LCB defaults to the lcg, as it must for an even keel */
	char no_lcb[8192];
	snprintf(no_lcb, sizeof no_lcb, "%s", variant_of(planner, "    lcb: -2 m\n", ""));
	ab_error err;
	const char *path;
	if (load_text(variant_of(no_lcb, "  lcg: -2 m\n", "  lcg: 1.5 m\n"), sd, &err, &path))
		fail_msg("%s", err.msg);
	shipdef_summarize(sd, &s41);
	tu_assert_near(s41.lcb, 1.5, 1e-5 * 135.0);
	/* the shipped planner-style frigate loads, and holds its coefficients */
	if (shipfile_load(tu_src("scenarios/ships/frigate-135.yaml"), NULL, 0, false, sd, &err))
		fail_msg("frigate-135: %s:%d:%d: %s", err.file, err.line, err.column, err.msg);
	shipdef_summarize(sd, &s41);
	tu_assert_rel(s41.cb, 0.47, 1e-4); /* 5203 t: Cb to the 4 figures of the displacement */
	tu_assert_rel(s41.cm, 0.78, 1e-14);
	tu_assert_near(s41.cwp, 0.75, 1e-5);
	tu_assert_near(s41.lcb, -2.0, 1e-5 * 135.0);
	free(sd);
}

/* Every rule of the coefficient form, each at the key the user got wrong. */
static void test_coefficient_errors(void **state)
{
	(void)state;
	const struct bad cases[] = {
		{"    cm: 0.78\n", "    cm: 0.78\n    cb: 0.52\n", 16, 9, "hull.sectional_area.cb",
		 "cb = 0.52, but the displacement over L B T gives Cb = 0.47"},
		{"    cm: 0.78\n", "    cm: 0.78\n    cp: 0.70\n", 16, 9, "hull.sectional_area.cp",
		 "Cb = Cp Cm, but cp x cm = 0.546 and Cb = 0.47"},
		{"    cm: 0.78\n", "    cp: 0.45\n", 15, 9, "hull.sectional_area.cp", "Cm = Cb/Cp = 1.044 is more than 1"},
		{"    cm: 0.78\n", "    cm: 0.5\n", 15, 9, "hull.sectional_area.cm", "Cb = 0.47 must be less than Cm"},
		{"    cm: 0.78\n", "    cm: 1.05\n", 15, 9, "hull.sectional_area.cm", "must be between 0.5 and 1"},
		{"    cm: 0.78\n", "", 14, 5, "hull.sectional_area.cm", "needs cm or cp"},
		{"    lcb: -2 m\n", "    lcb: -20 m\n", 17, 10, "hull.sectional_area.lcb",
		 "an LCB of -20 m is out of reach with Cp = 0.6026"},
		{"    cwp: 0.75\n", "    cwp: 0.55\n", 16, 10, "hull.sectional_area.cwp", "Cwp = 0.55 is too fine"},
		{"    form: coefficients\n", "    form: coefficients\n    stations: 40\n", 15, 15,
		 "hull.sectional_area.stations", "an odd number of stations"},
		{"    form: coefficients\n", "    form: coefficients\n    midship_area: 60 m^2\n", 15, 19,
		 "hull.sectional_area.midship_area", "it takes no `midship_area`"},
		{"    form: coefficients\n", "    form: parabolic\n", 15, 9, "hull.sectional_area.cm",
		 "`cm` is a key of `form: coefficients`"},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
		expect_bad_in(planner, &cases[i], i);
}

/* The plausibility checks of any hull form, each naming the likely culprit at its key. */
static void test_plausibility(void **state)
{
	(void)state;
	const char *area = "[0 m^2, 80 m^2, 94 m^2, 80 m^2, 0 m^2]";
	const struct bad cases[] = {
		/* a beam in feet: Cm = 94/(4.88 x 6) = 3.2, and L/B = 20.5 names the beam */
		{"  beam: 16 m\n", "  beam: 16 ft\n", 4, 9, "particulars.beam",
		 "the largest section, 94 m^2, is more than B x T = 29.2608 m^2"},
		/* normal proportions: the areas are named (Cm = 94/84 = 1.12) */
		{"  beam: 16 m\n", "  beam: 14 m\n", 15, 11, "hull.sectional_area.area", "Cm = 1.119, and 1.02 is the most"},
		/* a box of sections with 5 % more displacement than it holds: Cp > 1 */
		{area, "[94 m^2, 94 m^2, 94 m^2, 94 m^2, 94 m^2]\n  # 10117 t", 6, 17, "particulars.displacement",
		 "Cp = 1.050 > 1, Cb above Cm"},
		/* the parabola scaled to the displacement, no midship area: Cm = 1.5 V/(L B T) */
		{"    x: {unit: m, values: [-50, -25, 0, 25, 50]}\n    area: [0 m^2, 80 m^2, 94 m^2, 80 m^2, 0 m^2]\n",
		 "    form: parabolic\n", 14, 11, "hull.sectional_area.form",
		 "needs a midship area of 102.439 m^2, Cm = Sm/(B T) = 1.067, more than 1.02"},
		/* kg for t: the prismatic coefficient of a parabolic form, and the culprit */
		{"    x: {unit: m, values: [-50, -25, 0, 25, 50]}\n    area: [0 m^2, 80 m^2, 94 m^2, 80 m^2, 0 m^2]\n",
		 "    form: parabolic\n    midship_area: 94 m^2\n  # kg", 6, 17, "particulars.displacement",
		 "Cp = V/(Sm L) = 0.000727, and a ship's is 0.2 to 0.95: the displacement is too small: a mass in kg "
		 "where t was meant?"},
		/* a negative GM with a ship's proportions: the KG the file gives */
		{"  zg: 0.5 m\n", "  kg: 16 m\n", 8, 7, "particulars.kg", "- 16.000 = -9.433 m: the ship would capsize; KG too high?"},
		{"  kzz: 25 m\n", "  kzz: 82 m\n", 10, 8, "particulars.kzz", "exceeds half the length (50 m)"},
		/* a power without ^, at the value, with the spelling that reads */
		{"  area: 12 m^2\n", "  area: 12 m2\n", 17, 9, "rudder.area",
		 "cannot read the unit \"m2\" at \"2\": a power is written with ^ (did you mean \"m^2\"?)"},
		/* the nominal speed out of the engine's reach */
		{"  speed: 12 kn\n", "  speed: 29 kn\n", 11, 10, "particulars.speed",
		 "the nominal speed 29 kn is out of the engine's reach"},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		const struct bad *b = &cases[i];
		if (strstr(b->to, "# 10117 t")) {
			char t[8192];
			snprintf(t, sizeof t, "%s", variant_of(good, "  displacement: 7000 t\n", "  displacement: 10117 t\n"));
			struct bad c = *b;
			c.to = "[94 m^2, 94 m^2, 94 m^2, 94 m^2, 94 m^2]";
			expect_bad_in(t, &c, i);
		} else if (strstr(b->to, "# kg")) {
			char t[8192];
			snprintf(t, sizeof t, "%s", variant_of(good, "  displacement: 7000 t\n", "  displacement: 7000 kg\n"));
			struct bad c = *b;
			c.to = "    form: parabolic\n    midship_area: 94 m^2\n";
			expect_bad_in(t, &c, i);
		} else {
			expect_bad(b, i);
		}
	}
	/* a narrow hull whose sections fit its beam, with a negative GM: L/B = 12.5 names the beam */
	char narrow[8192];
	snprintf(narrow, sizeof narrow, "%s", variant_of(good, "  beam: 16 m\n", "  beam: 8 m\n"));
	char t2[8192];
	snprintf(t2, sizeof t2, "%s", variant_of(narrow, "  displacement: 7000 t\n", "  displacement: 3500 t\n"));
	const struct bad nb = {area, "[0 m^2, 40 m^2, 47 m^2, 40 m^2, 0 m^2]", 4, 9, "particulars.beam",
	                       "BM = I_T/V is small because the beam is small"};
	expect_bad_in(t2, &nb, 100);
}

/* A CFD or lines-program export: 301 stations load, and hold the volume of the curve. */
static void test_many_stations(void **state)
{
	(void)state;
	static char text[32768];
	enum { N = 301 };
	size_t k = (size_t)snprintf(text, sizeof text, "%.*s", (int)(strstr(good, "    x:") - good), good);
	k += (size_t)snprintf(text + k, sizeof text - k, "    x: {unit: m, values: [");
	for (int i = 0; i < N; i++)
		k += (size_t)snprintf(text + k, sizeof text - k, "%s%.10g", i ? ", " : "", -50.0 + 100.0 * i / (N - 1));
	k += (size_t)snprintf(text + k, sizeof text - k, "]}\n    area: {unit: m^2, values: [");
	/* S = 102.4 (1 - xi^2): the parabola holding 7000 t, V = (2/3) Sm L */
	double sm = 1.5 * 7000e3 / 1025.0 / 100.0;
	for (int i = 0; i < N; i++) {
		double xi = -1.0 + 2.0 * i / (N - 1);
		k += (size_t)snprintf(text + k, sizeof text - k, "%s%.10g", i ? ", " : "", 0.98 * sm * (1.0 - xi * xi));
	}
	snprintf(text + k, sizeof text - k, "]}\n%s", strstr(good, "rudder:"));
	struct ship_def *sd = calloc(1, sizeof *sd);
	ab_error e;
	const char *path;
	/* 0.98 Sm: Cm = 0.98 x 102.4/96 = 1.045 would be refused; an 18 m beam makes it 0.93
	 * (and the GM positive) */
	if (load_text(variant_of(text, "  beam: 16 m\n", "  beam: 18 m\n"), sd, &e, &path))
		fail_msg("%s:%d:%d: %s", e.file, e.line, e.column, e.msg);
	assert_int_equal(sd->hull.sec.n, N);
	struct shipdef_summary sum;
	shipdef_summarize(sd, &sum);
	/* PCHIP on 301 stations of a parabola: the volume to 1e-6 (the interpolation error
	 * is O(h^3) per piece with h = L/300, Fritsch & Carlson 1980) */
	tu_assert_rel(sum.section_volume, 0.98 * sm * 100.0 * 2.0 / 3.0, 1e-6);
	free(sd);
}

/* A warning of ship sd: its field, position and a part of its message. */
static void expect_warning(const struct ship_def *sd, int k, const char *field, int line, int col, const char *want)
{
	if (k >= sd->source.nwarnings)
		fail_msg("warning %d of %d (%s)", k, sd->source.nwarnings, want);
	const ab_error *w = &sd->source.warnings[k];
	assert_int_equal(w->status, AB_OK);
	if (strcmp(w->field, field) != 0 || w->line != line || w->column != col || !strstr(w->msg, want))
		fail_msg("warning %d: %s:%d:%d: %s: %s; expected %s at %d:%d with \"%s\"", k, w->file, w->line, w->column,
		         w->field, w->msg, field, line, col, want);
}

/* The defaults a planner may leave to the loader, and the plausibility warnings, each at
 * its key (or, for a key the file lacks, at its mapping). */
static void test_defaults_and_warnings(void **state)
{
	(void)state;
	struct ship_def *sd = calloc(1, sizeof *sd);
	ab_error e;
	const char *path;
	/* a displacement in long tons (2240 lb) reads: 5120.8 LT is 5203.0 t */
	if (load_text(variant_of(planner, "5203 t", "5120.8 LT"), sd, &e, &path))
		fail_msg("%s", e.msg);
	tu_assert_rel(sd->p.mass, 5120.8 * 2240.0 * 0.45359237, 1e-15);
	/* the planner ship as it is: no warning */
	if (load_text(planner, sd, &e, &path))
		fail_msg("%s", e.msg);
	assert_int_equal(sd->source.nwarnings, 0);
	/* no kxx, no kzz: 0.40 B and 0.25 L, announced at the particulars' first key */
	char t[8192];
	snprintf(t, sizeof t, "%s", variant_of(planner, "  kxx: 6.1 m\n  kzz: 33.75 m\n", ""));
	if (load_text(t, sd, &e, &path))
		fail_msg("%s", e.msg);
	assert_true(sd->p.kxx == 0.40 * 16.0 && sd->p.kzz == 0.25 * 135.0);
	assert_int_equal(sd->source.nwarnings, 2);
	expect_warning(sd, 0, "particulars.kxx", 3, 3, "kxx not given: 6.4 m = 0.40 B taken");
	expect_warning(sd, 1, "particulars.kzz", 3, 3, "kzz not given: 33.75 m = 0.25 L taken");
	/* a rudder of 3 m^2 is 0.44 % of L T; kzz 0.3 L is at the edge, 0.35 L beyond it */
	if (load_text(variant_of(planner, "  area: 14 m^2\n", "  area: 3 m^2\n"), sd, &e, &path))
		fail_msg("%s", e.msg);
	assert_int_equal(sd->source.nwarnings, 1);
	expect_warning(sd, 0, "rudder.area", 19, 9, "the rudder area is 0.44 % of L T");
	if (load_text(variant_of(planner, "  kzz: 33.75 m\n", "  kzz: 47.25 m\n"), sd, &e, &path))
		fail_msg("%s", e.msg);
	expect_warning(sd, 0, "particulars.kzz", 10, 8, "kzz = 0.350 L");
	/* 26 kn on 135 m is Fn 0.37 (a shaft fast enough for it) */
	snprintf(t, sizeof t, "%s", variant_of(planner, "  speed: 18 kn\n", "  speed: 26 kn\n"));
	if (load_text(variant_of(t, "  max_rpm: 200 rpm\n", "  max_rpm: 400 rpm\n"), sd, &e, &path))
		fail_msg("%s", e.msg);
	expect_warning(sd, 0, "particulars.speed", 11, 10, "Froude number 0.37 at the nominal speed");
	/* KING GEORGE V's published Cm 1.011: taken, with a warning at the midship area */
	if (shipfile_load(tu_src("scenarios/ships/king-george-v.yaml"), NULL, 0, true, sd, &e))
		fail_msg("%s", e.msg);
	assert_int_equal(sd->source.nwarnings, 1);
	expect_warning(sd, 0, "hull.sectional_area.midship_area", 26, 51, "Cm = 1.0108: the largest section is fuller");
	free(sd);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_good_loads),    cmocka_unit_test(test_error_classes),
		cmocka_unit_test(test_set),           cmocka_unit_test(test_shipped_files),
		cmocka_unit_test(test_derive_errors), cmocka_unit_test(test_hull_only),
		cmocka_unit_test(test_offsets_errors), cmocka_unit_test(test_offsets_too_many),
		cmocka_unit_test(test_offsets_load),   cmocka_unit_test(test_offsets_derived),
		cmocka_unit_test(test_wigley),
		cmocka_unit_test(test_coefficient_form), cmocka_unit_test(test_coefficient_errors),
		cmocka_unit_test(test_plausibility),     cmocka_unit_test(test_many_stations),
		cmocka_unit_test(test_defaults_and_warnings),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
