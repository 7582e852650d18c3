/*
 * test_units.c - the unit parser: every unit of the table, every dimension, the errors.
 *
 * Reference factors: the international foot and yard (1959 agreement), the nautical
 * mile 1852 m and the knot 1852/3600 m/s (BIPM SI Brochure, 9th ed., Table 8).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <string.h>

#include "scenarios/units.h"

struct ok_case {
	const char *text;
	units_dim dim;
	double si;
};

static void test_every_unit(void **state)
{
	(void)state;
	const double kn = 1852.0 / 3600.0, deg = M_PI / 180.0;
	const struct ok_case cases[] = {
		{"160.93 m", UNITS_LENGTH, 160.93},     {"1.5 km", UNITS_LENGTH, 1500.0},
		{"20 cm", UNITS_LENGTH, 0.2},           {"5 mm", UNITS_LENGTH, 0.005},
		{"528 ft", UNITS_LENGTH, 160.9344},     {"300 yd", UNITS_LENGTH, 274.32},
		{"12 in", UNITS_LENGTH, 0.3048},        {"0.5 nmi", UNITS_LENGTH, 926.0},
		{"25.25 m^2", UNITS_AREA, 25.25},       {"3050 ft^2", UNITS_AREA, 3050 * 0.3048 * 0.3048},
		{"16630 m^3", UNITS_VOLUME, 16630.0},   {"17045 t", UNITS_MASS, 17045000.0},
		{"12 kg", UNITS_MASS, 12.0},            {"500 g", UNITS_MASS, 0.5},
		{"1 s", UNITS_TIME, 1.0},               {"250 ms", UNITS_TIME, 0.25},
		{"30 min", UNITS_TIME, 1800.0},         {"2 h", UNITS_TIME, 7200.0},
		{"15 kn", UNITS_SPEED, 15 * kn},        {"15 kt", UNITS_SPEED, 15 * kn},
		{"1 knot", UNITS_SPEED, kn},            {"10.5 knots", UNITS_SPEED, 10.5 * kn},
		{"7.7175 m/s", UNITS_SPEED, 7.7175},    {"36 km/h", UNITS_SPEED, 10.0},
		{"35 deg", UNITS_ANGLE, 35 * deg},      {"0.5 rad", UNITS_ANGLE, 0.5},
		{"160\xc2\xb0", UNITS_ANGLE, 160 * deg}, {"5 deg/s", UNITS_ANGRATE, 5 * deg},
		{"0.1 rad/s", UNITS_ANGRATE, 0.1},      {"120 rpm", UNITS_FREQ, 2.0},
		{"1.5 rps", UNITS_FREQ, 1.5},           {"2 Hz", UNITS_FREQ, 2.0},
		{"0.1 1/s", UNITS_FREQ, 0.1},           {"2 rpm/s", UNITS_FREQRATE, 2.0 / 60.0},
		{"1025 kg/m^3", UNITS_DENSITY, 1025.0}, {"1.025 t/m^3", UNITS_DENSITY, 1025.0},
		{"3 N", UNITS_FORCE, 3.0},              {"100 kN", UNITS_FORCE, 1e5},
		{"1.5 MN", UNITS_FORCE, 1.5e6},         {"2 kN*m", UNITS_MOMENT, 2000.0},
		{"2 kN m", UNITS_MOMENT, 2000.0},       {"2 N.m", UNITS_MOMENT, 2.0},
		{"2 N\xc2\xb7m", UNITS_MOMENT, 2.0},    {"4 kW", UNITS_POWER, 4000.0},
		{"13 MW", UNITS_POWER, 13e6},           {"7 W", UNITS_POWER, 7.0},
		{"3 kPa", {-1, 1, -2, 0}, 3000.0},      {"3 Pa", {-1, 1, -2, 0}, 3.0},
		{"2 kJ", UNITS_MOMENT, 2000.0},         {"2 J", UNITS_MOMENT, 2.0},
		{"9.81 m/s^2", UNITS_ACCEL, 9.81},      {"5 t*m^2", UNITS_INERTIA, 5000.0},
		{"1.19e-6 m^2/s", UNITS_KINVISC, 1.19e-6}, {"50 %", UNITS_NONE, 0.5},
		{"3 m\xc2\xb2", UNITS_AREA, 3.0},        {"3 m\xc2\xb3", UNITS_VOLUME, 3.0},
		{"4 m s^-1", UNITS_SPEED, 4.0},         {"8kn", UNITS_SPEED, 8 * kn},
		{"  -57.77 m  ", UNITS_LENGTH, -57.77}, {"1e3 m", UNITS_LENGTH, 1000.0},
		{".5 m", UNITS_LENGTH, 0.5},            {"+2 m", UNITS_LENGTH, 2.0},
		{"5120 LT", UNITS_MASS, 5120 * 2240 * 0.45359237}, /* the long ton: 2240 lb (exact) */
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		double v = NAN;
		units_dim d;
		ab_error e;
		ab_status s = units_parse(cases[i].text, cases[i].dim, &v, &d, &e);
		if (s != AB_OK)
			fail_msg("\"%s\": %s", cases[i].text, e.msg);
		/* exact factors: agreement to the last bits of the product */
		if (fabs(v - cases[i].si) > 1e-12 * fabs(cases[i].si))
			fail_msg("\"%s\" gave %.17g, expected %.17g", cases[i].text, v, cases[i].si);
		assert_true(units_dim_eq(d, cases[i].dim));
	}
}

/* A bare number is a plain number: accepted where the field has no dimension, refused
 * with the fix where it has one (the project's rule: which unit was meant is not ours to
 * guess), unless it is 0, which is zero in every unit. */
static void test_bare_number(void **state)
{
	(void)state;
	double v;
	ab_error e;
	/* refused, with the fix (test_errors has the messages); the fix, as written, is read */
	assert_int_equal(units_parse("120 rpm", UNITS_FREQ, &v, NULL, &e), AB_OK);
	assert_int_equal(units_parse("2e5 N*m", UNITS_MOMENT, &v, NULL, &e), AB_OK);
	/* a bare 0, however written, fits any dimension: no unit has an offset */
	const char *zeros[] = {"0", "0.0", "-0", "+0", " 0e0 ", ".0", "0E-7"};
	const units_dim dims[] = {UNITS_TIME, UNITS_SPEED, UNITS_ANGLE, UNITS_LENGTH, UNITS_FREQ, UNITS_MOMENT};
	for (size_t i = 0; i < sizeof zeros / sizeof zeros[0]; i++)
		for (size_t j = 0; j < sizeof dims / sizeof dims[0]; j++) {
			units_dim d = UNITS_NONE;
			v = NAN;
			if (units_parse(zeros[i], dims[j], &v, &d, &e) != AB_OK)
				fail_msg("\"%s\": %s", zeros[i], e.msg);
			assert_true(v == 0.0 && units_dim_eq(d, dims[j]));
		}
	assert_int_equal(units_parse("0.25", UNITS_NONE, &v, NULL, &e), AB_OK);
	assert_true(v == 0.25);
	units_dim d;
	assert_int_equal(units_parse("4", UNITS_ANY, &v, &d, &e), AB_OK);
	assert_true(units_dim_eq(d, UNITS_NONE));
}

struct bad_case {
	const char *text;
	units_dim dim;
	const char *want; /* substring of the message */
};

static void test_errors(void **state)
{
	(void)state;
	const struct bad_case cases[] = {
		{"25 kn", UNITS_AREA, "expected an area (m^2), got \"25 kn\": that is a speed (m/s)"},
		{"10 m", UNITS_SPEED, "expected a speed (m/s), got \"10 m\": that is a length"},
		{"35 deg", UNITS_LENGTH, "that is an angle (rad)"},
		{"5 deg/s", UNITS_FREQ, "that is an angular rate"},
		{"120 rpm", UNITS_ANGRATE, "that is a rate of revolution"},
		{"3 furlongs", UNITS_LENGTH, "unknown unit \"furlongs\""},
		{"3 mtr", UNITS_LENGTH, "unknown unit \"mtr\""},
		{"3 kgs", UNITS_MASS, "(did you mean \"kg\"?)"},
		{"2 nm", UNITS_LENGTH, "write nmi for the nautical mile"},
		{"2 NM", UNITS_LENGTH, "write nmi"},
		{"13000 hp", UNITS_POWER, "write kW"},
		{"10 kts", UNITS_SPEED, "write kn"},
		{"nan", UNITS_LENGTH, "not a finite number"},
		{".nan", UNITS_LENGTH, "not a finite number"},
		{".inf m", UNITS_LENGTH, "not a finite number"},
		{"-inf", UNITS_LENGTH, "not a finite number"},
		{"1e999 m", UNITS_LENGTH, "out of the representable range"},
		{"1e-999 m", UNITS_LENGTH, "out of the representable range"},
		{"1e308 km", UNITS_LENGTH, "overflows"},
		{"0x10 m", UNITS_LENGTH, "unknown unit \"x\""},
		{"abc", UNITS_LENGTH, "expected a length (m), got \"abc\""},
		{"", UNITS_LENGTH, "expected a length"},
		{"3 m^", UNITS_AREA, "bad exponent"},
		{"3 m^22", UNITS_AREA, "bad exponent"},
		{"3 m2", UNITS_AREA, "a power is written with ^ (did you mean \"m^2\"?)"},
		{"3 ft3", UNITS_VOLUME, "(did you mean \"ft^3\"?)"},
		{"3 kg/m3", UNITS_DENSITY, "(did you mean \"kg/m^3\"?)"},
		{"3 m/", UNITS_LENGTH, "incomplete unit"},
		{"3 m**2", UNITS_AREA, "(did you mean \"m^2\"?)"},
		{"3 lt", UNITS_MASS, "(did you mean \"LT\"?)"},
		{"3 m^0", UNITS_NONE, "bad exponent"},
		/* a bare number other than 0 (test_bare_number): the fix in the unit units_format
		 * shows and the SI one when they differ; where it shows SI, the first usual unit
		 * rather than the bare SI symbol */
		{"0.698", UNITS_ANGLE, "0.698 has no unit; write \"0.698 deg\" or \"0.698 rad\""},
		{"23.17", UNITS_LENGTH, "23.17 has no unit; write \"23.17 m\""},
		{" 10.5 ", UNITS_SPEED, "10.5 has no unit; write \"10.5 kn\" or \"10.5 m/s\""},
		{"3", UNITS_ANGRATE, "3 has no unit; write \"3 deg/s\" or \"3 rad/s\""},
		{"120", UNITS_FREQ, "120 has no unit; write \"120 rpm\""},
		{"2e5", UNITS_MOMENT, "2e5 has no unit; write \"2e5 N*m\""},
		{"0.5", UNITS_TIME, "0.5 has no unit; write \"0.5 s\""},
		{"-1e-9", UNITS_LENGTH, "-1e-9 has no unit; write \"-1e-9 m\""},
		{"1e-400", UNITS_LENGTH, "out of the representable range"},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		double v = 42.0;
		ab_error e;
		ab_error_clear(&e);
		ab_status s = units_parse(cases[i].text, cases[i].dim, &v, NULL, &e);
		if (s != AB_EINPUT)
			fail_msg("\"%s\" was accepted (%.17g)", cases[i].text, v);
		if (!strstr(e.msg, cases[i].want))
			fail_msg("\"%s\": message \"%s\" lacks \"%s\"", cases[i].text, e.msg, cases[i].want);
		assert_true(v == 42.0); /* nothing stored on failure */
	}
}

static void test_describe(void **state)
{
	(void)state;
	char buf[64];
	assert_string_equal(units_dim_describe(UNITS_AREA, buf, sizeof buf), "an area (m^2)");
	assert_string_equal(units_dim_symbol(UNITS_DENSITY, buf, sizeof buf), "kg/m^3");
	assert_string_equal(units_dim_symbol(UNITS_FORCE, buf, sizeof buf), "m*kg/s^2");
	assert_string_equal(units_dim_symbol(UNITS_FREQ, buf, sizeof buf), "1/s");
	assert_string_equal(units_dim_symbol(UNITS_NONE, buf, sizeof buf), "1");
	assert_string_equal(units_dim_describe((units_dim){5, 0, 0, 0}, buf, sizeof buf), "a quantity in m^5");
}

static void test_plain_number(void **state)
{
	(void)state;
	double v;
	assert_true(units_parse_number(" 12.5 ", &v) && v == 12.5);
	assert_false(units_parse_number("12.5 m", &v));
	assert_false(units_parse_number("inf", &v));
	assert_false(units_parse_number("", &v));
	assert_false(units_parse_number("1e400", &v));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_every_unit), cmocka_unit_test(test_bare_number),
		cmocka_unit_test(test_errors),     cmocka_unit_test(test_describe),
		cmocka_unit_test(test_plain_number),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
