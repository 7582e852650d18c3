/*
 * test_twin.c - twin screws and twin rudders: the ship-file keys and their refusals, the
 * twin ship against the same ship with one screw of the same total thrust and one rudder
 * of the same total area (equal on a straight course, the yaw damping of the screws'
 * lateral positions in a turn), the lost shaft and the held or lost rudder.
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
#include "sim/hf.h"
#include "sim/maneuver.h"
#include "sim/ship.h"
#include "tests/testutil.h"

#define TWIN "scenarios/ships/mariner-twin.yaml"
#define SINGLE "scenarios/ships/mariner.yaml"
/* the twin's screws: the MARINER's disc area split in two, D = 6.7 m / sqrt(2) exactly */
#define D_TWIN "4.737615433949868 m"

static struct ship_model *model(const struct ship_def *sd)
{
	struct ship_model *m = calloc(1, sizeof *m);
	ab_error e;
	if (ship_model_init(m, sd, &e))
		fail_msg("%s", e.msg);
	return m;
}

/* The pair compared: the same wake and thrust deduction in both (Holtrop's single- and
 * twin-screw formulas differ by design), the twin's diameter exact; spacing as given. */
static void pair(const char *spacing, struct ship_def **single, struct ship_def **twin)
{
	struct shipfile_set s1[] = {{"model", "slender_body"}, {"propeller.wake_fraction", "0.25"},
	                            {"propeller.thrust_deduction", "0.2"}};
	struct shipfile_set s2[] = {{"propeller.wake_fraction", "0.25"}, {"propeller.thrust_deduction", "0.2"},
	                            {"propeller.diameter", D_TWIN}, {"propeller.shaft_spacing", spacing}};
	*single = tu_ship(SINGLE, s1, 3);
	*twin = tu_ship(TWIN, s2, 4);
}

static void expect_refusal(const char *rel, const struct shipfile_set *sets, size_t n, const char *field,
                           const char *words)
{
	struct ship_def *sd = calloc(1, sizeof *sd);
	ab_error e;
	ab_status s = shipfile_load(tu_src(rel), sets, n, false, sd, &e);
	if (s == AB_OK)
		fail_msg("%s: accepted, expected a refusal about %s", rel, field);
	if (!strstr(e.field, field) || !strstr(e.msg, words))
		fail_msg("%s: the error is not about %s with \"%s\": %s: %s", rel, field, words, e.field, e.msg);
	free(sd);
}

static void test_keys(void **state)
{
	(void)state;
	struct ship_def *sd = tu_ship(TWIN, NULL, 0);
	assert_int_equal(sd->prop.count, 2);
	assert_int_equal(sd->rudder.count, 2); /* one per screw by default */
	tu_assert_near(sd->prop.spacing, 9.0, 0.0);
	tu_assert_near(sd->rudder.spacing, 9.0, 0.0); /* the shafts' by default */
	free(sd);
	sd = tu_ship(SINGLE, NULL, 0);
	assert_int_equal(sd->prop.count, 1);
	assert_int_equal(sd->rudder.count, 1);
	tu_assert_near(sd->prop.spacing, 0.0, 0.0);
	free(sd);
	struct shipfile_set nospace[] = {{"propeller.shaft_spacing", "none"}};
	expect_refusal(TWIN, nospace, 1, "shaft_spacing", "need their lateral distance");
	struct shipfile_set wide[] = {{"propeller.shaft_spacing", "20 m"}};
	expect_refusal(TWIN, wide, 1, "shaft_spacing", "do not fit within the beam");
	struct shipfile_set one[] = {{"rudder.count", "1"}};
	expect_refusal(TWIN, one, 1, "rudder.count", "one rudder in each screw's slipstream");
	struct shipfile_set deriv[] = {{"model", "derivative"}};
	expect_refusal(TWIN, deriv, 1, "propeller.count", "slender_body or mmg");
	struct shipfile_set lone[] = {{"propeller.shaft_spacing", "9 m"}};
	expect_refusal(SINGLE, lone, 1, "shaft_spacing", "needs twin screws");
}

/* On a straight course (r = 0) every twin unit sees the single one's inflow: each screw
 * gives half the thrust at sqrt(2) times the shaft speed (n^2 D^4 halves at the same J)
 * and each rudder half the force (half the area, the same D/span and thrust loading). The
 * forces agree to rounding: 1e-9 of their scale is many ulps above it, and far below any
 * modelled difference. */
static void test_straight_equals_single(void **state)
{
	(void)state;
	struct ship_def *s1, *s2;
	pair("9 m", &s1, &s2);
	struct ship_model *m1 = model(s1), *m2 = model(s2);
	const double v[] = {0.0, 0.3, -0.5}, d[] = {0.0, 0.2, -0.35}, n[] = {1.2, 1.8, 0.0, -1.0};
	for (size_t i = 0; i < 3; i++)
		for (size_t j = 0; j < 3; j++)
			for (size_t k = 0; k < 4; k++) {
				struct hf_input a = {.u = 7.7, .v = v[i], .delta = d[j], .n = n[k]};
				struct hf_input b = a;
				b.n = sqrt(2.0) * n[k];
				struct hf_output fa, fb;
				m1->hf->forces(m1->ws, &a, &fa);
				m2->hf->forces(m2->ws, &b, &fb);
				double scale = fabs(fa.X) + fabs(fa.Y) + fabs(fa.N) / s1->p.lpp;
				tu_assert_near(fb.X, fa.X, 1e-9 * scale);
				tu_assert_near(fb.Y, fa.Y, 1e-9 * scale);
				tu_assert_near(fb.N, fa.N, 1e-9 * scale * s1->p.lpp);
				tu_assert_near(fb.thrust, fa.thrust, 1e-9 * scale);
				tu_assert_near(fb.Y_rudder, fa.Y_rudder, 1e-9 * scale);
			}
	free(m1);
	free(m2);
	free(s1);
	free(s2);
}

/* What the twin model changes by design: in a turn the screw at y sees u - r y, and the
 * thrust difference turns the ship back, dN/dr = 2 y^2 (1 - t) dT/du per screw
 * (docs/theory/propulsion.md eq. 30). Both sides by central differences of step h: their
 * truncation is (h y / u)^2 ~ 1e-9 relative, rounding ~ 1e-10; 1e-6 relative holds both. */
static void test_turn_yaw_damping(void **state)
{
	(void)state;
	struct ship_def *s1, *s2;
	pair("9 m", &s1, &s2);
	struct ship_model *m1 = model(s1), *m2 = model(s2);
	double u = 7.7, n1 = 1.8, n2 = sqrt(2.0) * n1, h = 1e-4, y = 4.5;
	double dn[2];
	for (int s = 0; s < 2; s++) {
		struct ship_model *m = s ? m2 : m1;
		struct hf_input p = {.u = u, .r = h, .n = s ? n2 : n1}, q = p;
		q.r = -h;
		struct hf_output fp, fq;
		m->hf->forces(m->ws, &p, &fp);
		m->hf->forces(m->ws, &q, &fq);
		dn[s] = (fp.N - fq.N) / (2.0 * h);
	}
	struct hf_drive dr;
	hf_drive_init(&dr, s2);
	double dh = 1e-4;
	double dtdu = (hf_drive_thrust(&dr, u + dh, n2, NULL) - hf_drive_thrust(&dr, u - dh, n2, NULL)) / (2.0 * dh);
	double want = 2.0 * y * y * (1.0 - 0.2) * dtdu;
	assert_true(want < 0.0); /* more thrust from the inner screw: it damps the turn */
	tu_assert_rel(dn[1] - dn[0], want, 1e-6);
	free(m1);
	free(m2);
	free(s1);
	free(s2);
}

static struct maneuver_result turn(const struct ship_def *sd)
{
	return tu_maneuver(sd, CTL_PROG_TURN, 35.0 * AB_DEG, 0.0, AB_NAN, 1500.0, 1.0);
}

/* The turning circle of the twin ship and of its single-screw twin: the added yaw
 * damping of the screws' spacing widens the circle (docs/theory/propulsion.md §8 gives the
 * figures); with the shafts 1 mm apart the two are the same ship (the integrator's
 * tolerance aside: 1e-3 m on a circle of ~700 m). */
static void test_turning_circle(void **state)
{
	(void)state;
	struct ship_def *s1, *s2, *s3, *s4;
	pair("9 m", &s1, &s2);
	pair("1 mm", &s3, &s4);
	struct maneuver_result a = turn(s1), b = turn(s2), c = turn(s4);
	fprintf(stderr, "tactical diameter: single %.2f m, twin 9 m apart %.2f m (%+.2f %%), 1 mm apart %.4f m\n",
	        a.turning.tactical_diameter, b.turning.tactical_diameter,
	        100.0 * (b.turning.tactical_diameter / a.turning.tactical_diameter - 1.0), c.turning.tactical_diameter);
	fprintf(stderr, "advance: single %.2f m, twin %.2f m; steady speed %.3f, %.3f m/s\n", a.turning.advance,
	        b.turning.advance, a.turning.steady_speed, b.turning.steady_speed);
	assert_true(b.turning.tactical_diameter > a.turning.tactical_diameter);
	tu_assert_near(c.turning.tactical_diameter, a.turning.tactical_diameter, 1e-3);
	free(s1);
	free(s2);
	free(s3);
	free(s4);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_keys),
		cmocka_unit_test(test_straight_equals_single),
		cmocka_unit_test(test_turn_yaw_damping),
		cmocka_unit_test(test_turning_circle),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
