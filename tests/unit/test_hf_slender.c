/*
 * test_hf_slender.c - the slender-body back-end on the MARINER's synthesised sections,
 * against the MARINER derivative set: linear derivatives and a 35 deg turn, for the
 * three stern conditions; the Munk terms and the rudder's effective aspect ratio on their
 * own; the KVLCC2's turn against its free-running tests. The agreement measured is
 * tabulated in docs/theory/maneuvering.md §3.5 and docs/validation.md; the margins below
 * are that measured agreement plus a few per cent, so a change in the model shows here
 * first.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "scenarios/shipfile.h"
#include "sim/maneuver.h"
#include "sim/ship.h"
#include "tests/testutil.h"

static struct ship_def *mariner(int model, int stern)
{
	struct ship_def *sd = calloc(1, sizeof *sd);
	ab_error e;
	if (shipfile_load(tu_src("scenarios/ships/mariner.yaml"), NULL, 0, false, sd, &e))
		fail_msg("%s", e.msg);
	sd->model = model;
	sd->slender.stern = stern;
	return sd;
}

static void linear_aspect(int stern, double aspect_eff, struct hf_linear *lin)
{
	struct ship_def *sd = mariner(SHIP_MODEL_SLENDER, stern);
	if (isfinite(aspect_eff))
		sd->rudder.aspect_eff = aspect_eff;
	struct ship_model *m = calloc(1, sizeof *m);
	ab_error e;
	assert_int_equal(ship_model_init(m, sd, &e), AB_OK);
	double v, d, n;
	assert_int_equal(ship_trim(m, sd->deriv.u0, &v, &d, &n, &e), AB_OK);
	hf_linear_derivatives(m->hf, m->ws, sd->deriv.u0, n, sd->p.lpp, sd->p.rho, lin);
	free(m);
	free(sd);
}

static void linear(int stern, struct hf_linear *lin)
{
	linear_aspect(stern, AB_NAN, lin);
}

static void within(double got, double want, double rel, const char *what)
{
	if (fabs(got / want - 1.0) > rel)
		fail_msg("%s: %.1f vs the set's %.1f (x 1e-5), more than %.0f %% apart", what, got * 1e5, want * 1e5,
		         100 * rel);
}

static void test_linear_derivatives(void **state)
{
	(void)state;
	struct hf_linear f, c, k;
	linear(SHIP_STERN_FROZEN, &f);
	linear(SHIP_STERN_CLASSIC, &c);
	linear(SHIP_STERN_FACTOR, &k);
	/* frozen (default): measured 31.5, 15.4, 29.1, 3.0 % from Yv, Yr, Nv, Nr of the set */
	within(f.Yv, -1160e-5, 0.34, "Yv");
	within(f.Yr, -499e-5, 0.18, "Yr");
	within(f.Nv, -264e-5, 0.32, "Nv");
	within(f.Nr, -166e-5, 0.06, "Nr");
	/* the rudder, its lift slope at twice the geometric aspect ratio: measured 5.9 % and
	 * 3.8 % stronger than the set's (a_H = 0.25 assumed) */
	within(f.Yd, 278e-5, 0.09, "Ydelta");
	within(f.Nd, -139e-5, 0.07, "Ndelta");
	/* all three are straight-line stable; frozen is the closest to the set's margin
	 * (60824e-10): classic and factor are several times too stable */
	assert_true(f.stability > 0 && c.stability > 0 && k.stability > 0);
	double set = 60824e-10;
	assert_true(fabs(log(f.stability / set)) < fabs(log(c.stability / set)));
	assert_true(fabs(log(f.stability / set)) < fabs(log(k.stability / set)));
}

/* The surge added mass A11 enters the sway and yaw equations only through Kirchhoff's
 * Munk terms, Y = -A11 u r and N = +A11 u v (Fossen's C_A(nu); in abeam's axes both keep
 * the signs of the z-down form, docs/theory/axes.md): the forces of two hulls that differ
 * only in A11 must differ by exactly these, at any state, up to round-off in Y and N. */
static void test_munk_terms(void **state)
{
	(void)state;
	struct ship_def *sd = mariner(SHIP_MODEL_SLENDER, SHIP_STERN_FROZEN);
	struct ship_model *a = calloc(1, sizeof *a), *b = calloc(1, sizeof *b);
	ab_error e;
	sd->slender.xudot = 0.0;
	assert_int_equal(ship_model_init(a, sd, &e), AB_OK);
	sd->slender.xudot = 0.08;
	assert_int_equal(ship_model_init(b, sd, &e), AB_OK);
	struct hf_input in = {.u = 7.0, .v = 0.4, .r = -0.006, .delta = 0.2, .n = 1.1};
	struct hf_output fa, fb;
	a->hf->forces(a->ws, &in, &fa);
	b->hf->forces(b->ws, &in, &fb);
	double a11 = 0.08 * sd->p.mass;
	/* the terms are 5.7e4 N and 3.8e6 N m: 1e-9 of the totals is many ulps of the sums
	 * and orders of magnitude below a wrong sign or factor */
	assert_true(fabs((fb.Y - fa.Y) - (-a11 * in.u * in.r)) < 1e-9 * fabs(fa.Y));
	assert_true(fabs((fb.N - fa.N) - (a11 * in.u * in.v)) < 1e-9 * fabs(fa.N));
	assert_true(fabs(fb.X - fa.X) <= 1e-12 * fabs(fa.X));
	free(a);
	free(b);
	free(sd);
}

/* The rudder derivatives at zero drift scale with the lift slope alone (F_N is linear
 * in the angle there, the stall's tanh has slope 1 at 0, the inflow does not depend on
 * the rudder angle): Yd and Nd at the effective aspect ratio 2.4 against 1.2 are in the
 * ratio of Fujii's formula, 6.13 A/(A + 2.25) (docs/theory/maneuvering.md eq. 20),
 * evaluated here by hand. The finite differences are central over 1e-5 rad, so the
 * ratio holds to ~1e-9; 1e-6 leaves room and still sees a slope off by a part in 1e6. */
static void test_effective_aspect_ratio(void **state)
{
	(void)state;
	struct hf_linear g, m;
	linear_aspect(SHIP_STERN_FROZEN, 1.2, &g);
	linear_aspect(SHIP_STERN_FROZEN, 2.4, &m);
	double want = (6.13 * 2.4 / (2.4 + 2.25)) / (6.13 * 1.2 / (1.2 + 2.25));
	assert_true(fabs(m.Yd / g.Yd / want - 1.0) < 1e-6);
	assert_true(fabs(m.Nd / g.Nd / want - 1.0) < 1e-6);
	/* the MARINER file gives 2.4; a copy without the key has the geometric 1.2 */
	struct ship_def *sd = mariner(SHIP_MODEL_SLENDER, SHIP_STERN_FROZEN);
	assert_true(sd->rudder.aspect_eff == 2.4);
	char *text = tu_read(tu_src("scenarios/ships/mariner.yaml"), NULL);
	char *key = strstr(text, "  effective_aspect_ratio: 2.4\n");
	assert_non_null(key);
	memset(key, ' ', strlen("  effective_aspect_ratio: 2.4"));
	ab_error e;
	struct ship_def *k = calloc(1, sizeof *k);
	if (shipfile_load(tu_write(0, "mariner-geometric.yaml", text), NULL, 0, false, k, &e))
		fail_msg("%s", e.msg);
	assert_true(k->rudder.aspect_eff == 1.2 && k->rudder.aspect == 1.2);
	free(text);
	free(k);
	free(sd);
}

static double tactical(int model, int stern)
{
	struct ship_def *sd = mariner(model, stern);
	struct maneuver_result r = tu_maneuver(sd, CTL_PROG_TURN, 35 * AB_DEG, 0, AB_NAN, 600, 1);
	free(sd);
	return r.turning.tactical_diameter;
}

static void test_turning_against_derivative_model(void **state)
{
	(void)state;
	double d = tactical(SHIP_MODEL_DERIVATIVE, 0);
	double f = tactical(SHIP_MODEL_SLENDER, SHIP_STERN_FROZEN);
	/* measured: 774 m against 1029 m, 24.8 % tighter (its rudder about as strong as the
	 * set's, its hull less stable); margin 28 % */
	if (fabs(f / d - 1) > 0.28)
		fail_msg("slender-body tactical diameter %.0f m vs the derivative model's %.0f m", f, d);
	assert_true(tactical(SHIP_MODEL_SLENDER, SHIP_STERN_CLASSIC) > f);
}

/* The same back-end on a second hull: the KVLCC2 L7 model (its parabolic sections, the
 * rudder at twice its aspect ratio) in a 35 deg turn at 1.179 m/s, against its free-running
 * tests (Yasukawa & Yoshimura 2015, Table 4, starboard: advance 3.25 L, tactical diameter
 * 3.34 L; tests/validation/test_validate_kvlcc2.c). Measured 3.96 L and 3.85 L, 22 % and
 * 15 % wide; held to 25 % and 18 %, so that a change of the model shows here. */
static void test_kvlcc2_turn(void **state)
{
	(void)state;
	struct ship_def *sd = calloc(1, sizeof *sd);
	ab_error e;
	if (shipfile_load(tu_src("scenarios/ships/kvlcc2-l7.yaml"), NULL, 0, false, sd, &e))
		fail_msg("%s", e.msg);
	sd->model = SHIP_MODEL_SLENDER;
	struct maneuver_spec ms = {CTL_PROG_TURN, 35 * AB_DEG, 0, AB_NAN, 150.0, 0.05, 0};
	trace *tr = trace_create();
	struct maneuver_result r;
	if (maneuver_run(sd, &ms, tr, &r, &e))
		fail_msg("%s", e.msg);
	trace_destroy(tr);
	double adv = r.turning.advance / sd->p.lpp, td = r.turning.tactical_diameter / sd->p.lpp;
	if (fabs(adv / 3.25 - 1) > 0.25 || fabs(td / 3.34 - 1) > 0.18)
		fail_msg("KVLCC2 slender-body turn: advance %.2f L, tactical diameter %.2f L", adv, td);
	free(sd);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_linear_derivatives),
		cmocka_unit_test(test_munk_terms),
		cmocka_unit_test(test_effective_aspect_ratio),
		cmocka_unit_test(test_turning_against_derivative_model),
		cmocka_unit_test(test_kvlcc2_turn),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
