/*
 * test_validate_kvlcc2.c - the MMG back-end on the KVLCC2 L7 model against the published
 * free-running tests and against an independent implementation of the same equations.
 *
 * Published (Yasukawa & Yoshimura 2015, J. Mar. Sci. Technol. 20:37-52, Table 4, free-
 * running 7 m model, 35 deg rudder, as transcribed in JuliaComputing/DyadShip
 * scripts/validate_kvlcc2.jl): starboard advance 3.25 L, tactical diameter 3.34 L; port
 * 3.11 L, 3.08 L. The paper's own model-scale simulation lies up to 5.8 % from these.
 * The tests' rudder rate: 15.68 deg/s on the model, 2.32 deg/s full scale (SIMMAN 2020,
 * case 1.2 instructions, which compare with MARIN's free-running tests).
 * The paper's zigzag numbers were not found in any readable source.
 * Independent implementation: ../shared/physics/maneuvering-modular.md §5.3 (Python, RK4
 * 0.01 s, rudder rate 15.8 deg/s): straight-run balance 11.85 rps; +35: advance 3.08 L,
 * transfer 1.33 L, tactical 3.12 L, steady 2.32 L; -35: 3.09, 1.33, 3.11, 2.26 L; 10/10
 * overshoots 4.9, 13.6, 9.4 deg; 20/20 10.5, 15.7, 10.9 deg.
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
#include "tests/testutil.h"

#define L7 7.0

static struct ship_def *kvlcc2(double rudder_rate_deg)
{
	struct ship_def *sd = calloc(1, sizeof *sd);
	ab_error e;
	if (shipfile_load(tu_src("scenarios/ships/kvlcc2-l7.yaml"), NULL, 0, false, sd, &e))
		fail_msg("%s", e.msg);
	if (rudder_rate_deg > 0)
		sd->rudder.max_rate = rudder_rate_deg * AB_DEG;
	return sd;
}

static struct maneuver_result run(const struct ship_def *sd, int kind, double rudder_deg, double check_deg)
{
	/* 150 s of model time (1000 s full scale): past 360 deg in a turn, 5 swings in a zigzag */
	return tu_maneuver(sd, kind, rudder_deg * AB_DEG, check_deg * AB_DEG, AB_NAN, 150.0, 0.05);
}

static void near(double got, double want, double rel, const char *what)
{
	if (fabs(got / want - 1.0) > rel)
		fail_msg("%s: %.4f, expected %.4f within %.1f %%", what, got, want, 100 * rel);
}

static void test_propeller_balance(void **state)
{
	(void)state;
	struct ship_def *sd = kvlcc2(0);
	struct maneuver_result r = run(sd, CTL_PROG_TURN, 35, 0);
	/* (1 - tP) rho n^2 D^4 KT(J) = R0 1/2 rho L d U^2 with J = U (1 - wP0)/(n D): solve the
	 * quadratic in n in closed form and compare */
	const struct ship_mmg *c = &sd->mmg;
	double U = sd->p.speed, D = sd->prop.diameter, up = U * (1 - c->wP0);
	double R = c->R0 * 0.5 * sd->p.rho * L7 * sd->p.draft * U * U / ((1 - c->tP) * sd->p.rho * D * D);
	/* k0 (nD)^2 + k1 (nD) up + k2 up^2 = R */
	double a = c->k0, b = c->k1 * up, cc = c->k2 * up * up - R;
	double nd = (-b + sqrt(b * b - 4 * a * cc)) / (2 * a);
	tu_assert_near(r.trim_rpm, nd / D, 1e-8 * r.trim_rpm);
	/* and the independent implementation's 11.85 rps (to its printed digits) */
	tu_assert_near(r.trim_rpm, 11.85, 0.005);
	free(sd);
}

static void test_against_independent_code(void **state)
{
	(void)state;
	/* same equations, same data, SIMMAN's rudder rate: agreement to the printed digits of
	 * the reference (0.01 L, 0.1 deg), plus 1 % for its RK4 and switching-at-the-step rules */
	struct ship_def *sd = kvlcc2(15.8);
	struct maneuver_result s = run(sd, CTL_PROG_TURN, 35, 0), p = run(sd, CTL_PROG_TURN, -35, 0);
	near(s.turning.advance / L7, 3.08, 0.01, "+35 advance");
	near(s.turning.transfer / L7, 1.33, 0.01, "+35 transfer");
	near(s.turning.tactical_diameter / L7, 3.12, 0.01, "+35 tactical diameter");
	near(s.turning.steady_diameter / L7, 2.32, 0.01, "+35 steady diameter");
	near(p.turning.advance / L7, 3.09, 0.01, "-35 advance");
	near(p.turning.tactical_diameter / L7, 3.11, 0.01, "-35 tactical diameter");
	near(p.turning.steady_diameter / L7, 2.26, 0.01, "-35 steady diameter");
	struct maneuver_result z10 = run(sd, CTL_PROG_ZIGZAG, 10, 10), z20 = run(sd, CTL_PROG_ZIGZAG, 20, 20);
	assert_true(z10.zigzag.n >= 3 && z20.zigzag.n >= 3);
	const double w10[3] = {4.9, 13.6, 9.4}, w20[3] = {10.5, 15.7, 10.9};
	for (int i = 0; i < 3; i++) {
		/* 0.1 deg of printing plus 1 % */
		if (fabs(z10.zigzag.overshoot[i] / AB_DEG - w10[i]) > 0.05 + 0.01 * w10[i])
			fail_msg("10/10 overshoot %d: %.3f vs %.1f", i, z10.zigzag.overshoot[i] / AB_DEG, w10[i]);
		if (fabs(z20.zigzag.overshoot[i] / AB_DEG - w20[i]) > 0.05 + 0.01 * w20[i])
			fail_msg("20/20 overshoot %d: %.3f vs %.1f", i, z20.zigzag.overshoot[i] / AB_DEG, w20[i]);
	}
	free(sd);
}

static void test_against_free_running_tests(void **state)
{
	(void)state;
	/* the ship file's rudder rate, the free-running tests' 15.68 deg/s on the model
	 * (2.32 deg/s full scale; SIMMAN 2020 case 1.2, against MARIN's tests) */
	struct ship_def *sd = kvlcc2(0);
	struct maneuver_result s = run(sd, CTL_PROG_TURN, 35, 0), p = run(sd, CTL_PROG_TURN, -35, 0);
	/* The MMG method's own error band against these tests is 5.8 % (its simulation vs its
	 * model tests, see the header); we allow 8 %, which our implementation meets with the
	 * measured values 3.08 L / 3.12 L starboard and 3.09 L / 3.10 L port
	 * (docs/validation.md, KVLCC2; 3.13 / 3.12 and 3.14 / 3.11 L at the 11.9 deg/s once in
	 * the file). */
	near(s.turning.advance / L7, 3.25, 0.08, "starboard advance");
	near(s.turning.tactical_diameter / L7, 3.34, 0.08, "starboard tactical diameter");
	near(p.turning.advance / L7, 3.11, 0.08, "port advance");
	near(p.turning.tactical_diameter / L7, 3.08, 0.08, "port tactical diameter");
	/* IMO criteria: a KVLCC2 meets the turning criteria easily */
	assert_true(s.turning.advance_ok && s.turning.tactical_ok);
	free(sd);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_propeller_balance),
		cmocka_unit_test(test_against_independent_code),
		cmocka_unit_test(test_against_free_running_tests),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
