/*
 * test_hf_mmg.c - the MMG back-end in itself: the frame conversion (made symmetric, the
 * model mirrors), the side-dependent coefficients (each side's gamma_R is used on its
 * own side), the hull-only derivatives plus the written-out Coriolis terms, the
 * propeller's thrust as the shaft stops (the four-quadrant series beyond zero thrust),
 * the first quadrant unchanged to the bit, and the full astern stopping test.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdlib.h>

#include "scenarios/shipfile.h"
#include "sim/ctl.h"
#include "sim/ship.h"
#include "tests/testutil.h"

static struct ship_model *kvlcc2(const struct shipfile_set *sets, size_t n, struct ship_def **out)
{
	struct ship_def *sd = calloc(1, sizeof *sd);
	ab_error e;
	if (shipfile_load(tu_src("scenarios/ships/kvlcc2-l7.yaml"), sets, n, false, sd, &e))
		fail_msg("%s", e.msg);
	struct ship_model *m = calloc(1, sizeof *m);
	if (ship_model_init(m, sd, &e))
		fail_msg("%s", e.msg);
	*out = sd;
	return m;
}

static void test_symmetric_when_coefficients_are(void **state)
{
	(void)state;
	struct shipfile_set sets[] = {{"mmg.gamma_pos", "0.5"}, {"mmg.gamma_neg", "0.5"}, {"mmg.C2pos", "1.3"},
	                              {"mmg.C2neg", "1.3"}};
	struct ship_def *sd;
	struct ship_model *m = kvlcc2(sets, 4, &sd);
	double U = sd->p.speed, n = 12.0;
	for (int k = 0; k < 50; k++) {
		double v = 0.2 * U * (k / 49.0 - 0.5), r = 0.4 * U / 7 * (0.5 - k / 49.0), d = 0.5 * (k % 7 - 3) / 3.0;
		struct hf_input a = {.u = U, .v = v, .r = r, .delta = d, .n = n}, b = {.u = U, .v = -v, .r = -r, .delta = -d, .n = n};
		struct hf_output fa, fb;
		m->hf->forces(m->ws, &a, &fa);
		m->hf->forces(m->ws, &b, &fb);
		double s = sd->p.mass * U * U / 7;
		/* round-off of the force scale */
		tu_assert_near(fa.X, fb.X, 1e-12 * s);
		tu_assert_near(fa.Y, -fb.Y, 1e-12 * s);
		tu_assert_near(fa.N, -fb.N, 1e-11 * s);
	}
	free(m);
	free(sd);
}

static void test_sides_differ(void **state)
{
	(void)state;
	struct ship_def *sd;
	struct ship_model *m = kvlcc2(NULL, 0, &sd);
	double U = sd->p.speed;
	/* steady starboard turn kinematics in abeam axes: r < 0 and drift to port v > 0; in
	 * MMG's axes beta_R > 0, so gamma_pos = 0.640 straightens the flow at the rudder;
	 * the mirrored port turn uses gamma_neg = 0.395: the rudder sees less cross-flow
	 * there and keeps more angle of attack */
	struct hf_input stb = {.u = U, .v = 0.05 * U, .r = -0.4 * U / 7, .delta = 0, .n = 12}, prt = {.u = U, .v = -0.05 * U, .r = 0.4 * U / 7, .delta = 0, .n = 12};
	struct hf_output fs, fp;
	m->hf->forces(m->ws, &stb, &fs);
	m->hf->forces(m->ws, &prt, &fp);
	assert_true(fabs(fs.alpha_rudder) > fabs(fp.alpha_rudder));
	assert_true(fs.alpha_rudder < 0 && fp.alpha_rudder > 0);
	free(m);
	free(sd);
}

static void test_coriolis_terms(void **state)
{
	(void)state;
	struct ship_def *sd;
	struct ship_model *m = kvlcc2(NULL, 0, &sd);
	struct hf_linear lin;
	hf_linear_derivatives(m->hf, m->ws, sd->p.speed, 12, 7.0, sd->p.rho, &lin);
	/* with the rudder's share, dY/dr includes -(m + m_x) u r: on the paper's scale
	 * (1/2 rho L d U), Y'r - m' - m'x = 0.083 - 0.2935 - 0.022 = -0.2325 for the hull;
	 * converted to the L^2 scale of hf_linear by d/L = 0.46/7 */
	double hull_part = -0.2325 * 0.46 / 7.0;
	assert_true(lin.Yr < 0);
	/* the rudder adds a few per cent (a_H, the slipstream): within 20 % of the hull part */
	tu_assert_rel(lin.Yr, hull_part, 0.2);
	free(m);
	free(sd);
}

static void test_thrust_as_shaft_stops(void **state)
{
	(void)state;
	struct ship_def *sd;
	struct ship_model *m = kvlcc2(NULL, 0, &sd);
	double U = sd->p.speed, prev = 0;
	for (int k = 0; k <= 100; k++) {
		double n = 12.0 * (1.0 - k / 100.0);
		struct hf_input in = {.u = U, .v = 0, .r = 0, .delta = 0, .n = n};
		struct hf_output f;
		m->hf->forces(m->ws, &in, &f);
		assert_true(isfinite(f.thrust) && isfinite(f.X));
		/* falls as the shaft slows while the screw still drives: the quadratic KT up to
		 * zero thrust, then the four-quadrant series blended on (docs/theory/propulsion.md
		 * eq. 12); the dragging screw's thrust near n = 0 follows the series' ripple */
		if (k > 0 && prev > 0.0)
			assert_true(f.thrust < prev);
		prev = f.thrust;
	}
	/* at n = 0 the locked screw of the series the file's B4-55 P/D 1.0 maps on: CT*(90 deg)
	 * = -0.5795 (Tabaczek & Bugalski 2014, Table 1, four decimals: half a unit of the last
	 * is the tolerance) */
	double up = U * (1 - sd->mmg.wP0);
	double want = -0.5795 * AB_PI / 8.0 * sd->p.rho * 0.216 * 0.216 * up * up;
	if (fabs(prev - want) > 0.00005 / 0.5795 * fabs(want))
		fail_msg("thrust at n = 0: %.17g, expected %.17g", prev, want);
	free(m);
	free(sd);
}

/* The first quadrant up to zero thrust is Yasukawa & Yoshimura's quadratic KT to the bit
 * (compared with ==): every result from before the four quadrants stays as it was. */
static void test_first_quadrant_exact(void **state)
{
	(void)state;
	struct ship_def *sd;
	struct ship_model *m = kvlcc2(NULL, 0, &sd);
	const struct ship_mmg *c = &sd->mmg;
	double D = sd->prop.diameter, u = sd->p.speed;
	for (int k = 3; k <= 20; k++) {
		double n = 2.0 * k; /* J = u (1 - wP0)/(n D) from 0.55 at 6 rps to 0.08 at 40 rps: below j0 = 0.768 */
		struct hf_input in = {.u = u, .n = n};
		struct hf_output f;
		m->hf->forces(m->ws, &in, &f);
		double up = u * ((1.0 - c->wP0) * 1.0), nd = n * D;
		double want = sd->p.rho * D * D * (c->k0 * nd * nd + c->k1 * nd * up + c->k2 * up * up);
		assert_true(f.thrust == want);
	}
	free(m);
	free(sd);
}

/* The full astern stopping test of the MMG KVLCC2 runs (the shaft reversed, the inflow
 * from ahead: the series' second quadrant) and stops the ship: 17.1 s and 12.67 m
 * (1.81 L) at model scale, measured at this commit with the file's max_rpm 30 rps (full
 * astern 25.3 rps, twice the approach's 11.9 rps); held to 10 %, a change of the astern
 * model that moves it further is worth a look. */
static void test_crash_stop(void **state)
{
	(void)state;
	struct ship_def *sd;
	struct ship_model *m = kvlcc2(NULL, 0, &sd);
	struct maneuver_result r = tu_maneuver(sd, CTL_PROG_STOP, 0.0, 0.0, AB_NAN, 120.0, 0.1);
	assert_int_equal(r.stopping.track_ok, 1);
	tu_assert_rel(r.stopping.time_to_stop, 17.1, 0.1);
	tu_assert_rel(r.stopping.track_reach, 12.67, 0.1);
	free(m);
	free(sd);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_symmetric_when_coefficients_are),
		cmocka_unit_test(test_sides_differ),
		cmocka_unit_test(test_coriolis_terms),
		cmocka_unit_test(test_thrust_as_shaft_stops),
		cmocka_unit_test(test_first_quadrant_exact),
		cmocka_unit_test(test_crash_stop),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
