/*
 * test_maneuver.c - standard maneuvers of the MARINER: the steady turn's 2U/r against
 * the fitted track circle, port/starboard symmetry without the zero-rudder bias, Froude
 * scaling of the 1.4-scaled ship, the trimmed approach holding its course, the zigzag's
 * events in order, the full astern stopping test's reaches.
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

static struct ship_def *load(const char *rel, const struct shipfile_set *sets, size_t nsets)
{
	return tu_ship(rel, sets, nsets);
}

static struct maneuver_result run(const struct ship_def *sd, int kind, double rudder, double check, double speed,
                                  double duration)
{
	return tu_maneuver(sd, kind, rudder, check, speed, duration, 1.0);
}

static void test_steady_turn_diameter(void **state)
{
	(void)state;
	struct ship_def *sd = load("scenarios/ships/mariner.yaml", NULL, 0);
	struct maneuver_result r = run(sd, CTL_PROG_TURN, 35 * AB_DEG, 0, AB_NAN, 1800.0);
	/* after 1800 s the turn is steady: the circle fitted to the last revolution and 2U/r
	 * agree to the residual drift of speed and yaw rate over that revolution (< 1e-4) */
	assert_true(isfinite(r.turning.fitted_diameter));
	if (fabs(r.turning.fitted_diameter / r.turning.steady_diameter - 1) > 1e-4)
		fail_msg("fitted %.4f m, 2U/r %.4f m", r.turning.fitted_diameter, r.turning.steady_diameter);
	assert_true(r.turning.steady_yaw_rate < 0); /* + rudder: starboard turn, clockwise */
	assert_true(r.turning.advance > 0 && r.turning.transfer > 0);
	assert_true(r.turning.time_to_180 > r.turning.time_to_90);
	free(sd);
}

static void test_symmetry_without_bias(void **state)
{
	(void)state;
	struct shipfile_set nobias[] = {{"derivative.bias", "false"}};
	struct ship_def *sd = load("scenarios/ships/mariner.yaml", nobias, 1);
	struct maneuver_result a = run(sd, CTL_PROG_TURN, 35 * AB_DEG, 0, AB_NAN, 600.0);
	struct maneuver_result b = run(sd, CTL_PROG_TURN, -35 * AB_DEG, 0, AB_NAN, 600.0);
	/* a mirror image: the same numbers to the integrator's tolerance (rtol 1e-8) */
	tu_assert_rel(a.turning.advance, b.turning.advance, 1e-7);
	tu_assert_rel(a.turning.tactical_diameter, b.turning.tactical_diameter, 1e-7);
	tu_assert_near(a.turning.steady_yaw_rate, -b.turning.steady_yaw_rate, 1e-9);
	tu_assert_near(a.trim_delta, 0.0, 1e-12);
	tu_assert_near(a.trim_v, 0.0, 1e-12);
	free(sd);
	/* with the set's bias the turns differ, and the approach needs rudder */
	sd = load("scenarios/ships/mariner.yaml", NULL, 0);
	a = run(sd, CTL_PROG_TURN, 35 * AB_DEG, 0, AB_NAN, 600.0);
	b = run(sd, CTL_PROG_TURN, -35 * AB_DEG, 0, AB_NAN, 600.0);
	assert_true(fabs(a.turning.tactical_diameter / b.turning.tactical_diameter - 1) > 1e-3);
	assert_true(fabs(a.trim_delta) > 0.5 * AB_DEG);
	free(sd);
}

static void test_froude_scaling(void **state)
{
	(void)state;
	const double l = 1.4, s = sqrt(1.4);
	struct ship_def *a = load("scenarios/ships/mariner.yaml", NULL, 0);
	/* the same ship scaled by 1.4 with its steering gear scaled too: rates / sqrt(1.4),
	 * time constant * sqrt(1.4) (5/sqrt(1.4) = 4.2258 deg/s, 1.1832 s) */
	struct ship_def *b = load("scenarios/ships/mariner-1.4.yaml", NULL, 0);
	b->rudder.max_rate = a->rudder.max_rate / s;
	b->rudder.time_constant = a->rudder.time_constant * s;
	b->p.zg = a->p.zg * l; /* irrelevant to a frozen-roll run, scaled for form's sake */
	struct maneuver_result ra = run(a, CTL_PROG_TURN, 35 * AB_DEG, 0, AB_NAN, 1200.0);
	struct maneuver_spec m = {CTL_PROG_TURN, 35 * AB_DEG, 0, AB_NAN, 1200.0 * s, s, 0.0};
	trace *tr = trace_create();
	struct maneuver_result rb;
	ab_error e;
	if (maneuver_run(b, &m, tr, &rb, &e))
		fail_msg("%s", e.msg);
	trace_destroy(tr);
	/* the prime-system model is Froude-invariant: every length x 1.4 and time x sqrt(1.4),
	 * to the integrator's tolerance */
	tu_assert_near(rb.speed / ra.speed, s, 1e-12);
	if (fabs(rb.turning.advance / ra.turning.advance - l) > 1e-6 ||
	    fabs(rb.turning.tactical_diameter / ra.turning.tactical_diameter - l) > 1e-6 ||
	    fabs(rb.turning.time_to_90 / ra.turning.time_to_90 - s) > 1e-6)
		fail_msg("advance ratio %.9f, TD ratio %.9f, t90 ratio %.9f", rb.turning.advance / ra.turning.advance,
		         rb.turning.tactical_diameter / ra.turning.tactical_diameter,
		         rb.turning.time_to_90 / ra.turning.time_to_90);
	/* with the unscaled (dimensional) gear of mariner-1.4.yaml the bigger ship's rudder
	 * is relatively quicker, and the copy is no longer exact */
	struct ship_def *c = load("scenarios/ships/mariner-1.4.yaml", NULL, 0);
	tr = trace_create();
	struct maneuver_result rc;
	if (maneuver_run(c, &m, tr, &rc, &e))
		fail_msg("%s", e.msg);
	trace_destroy(tr);
	assert_true(fabs(rc.turning.advance / ra.turning.advance - l) > 1e-4);
	assert_true(rc.turning.advance < rb.turning.advance);
	free(a);
	free(b);
	free(c);
}

static void test_trim_holds_course(void **state)
{
	(void)state;
	struct ship_def *sd = load("scenarios/ships/mariner.yaml", NULL, 0);
	struct world_config *cfg = calloc(1, sizeof *cfg);
	cfg->nships = 1;
	cfg->t_end = 600.0;
	cfg->dt_out = 10.0;
	cfg->trim = 1;
	cfg->ship[0].def = *sd;
	cfg->ship[0].u0 = sd->deriv.u0;
	cfg->ship[0].law = &ctl_turn_law;
	ctl_failures_none(&cfg->ship[0].fail);
	ab_error e;
	world *w = world_create(cfg, &e);
	assert_non_null(w);
	double v, delta, n;
	world_start_trim(w, 0, &v, &delta, &n);
	world_destroy(w);
	/* order the trim rudder: the ship is in equilibrium and keeps its heading */
	tu_set(&cfg->ship[0], "rudder", delta);
	w = world_create(cfg, &e);
	assert_non_null(w);
	assert_int_equal(world_run(w, NULL, &e), AB_OK);
	const double *x = world_state(w, 0);
	/* 600 s of equilibrium: only the surge is not balanced by the set's X (no balance
	 * term at u0: Xvv v^2 + Xdd delta^2 ~ 1e-7 of the scale), so heading drift stays tiny */
	tu_assert_near(x[SX_PSI], 0.0, 1e-4);
	tu_assert_near(x[SX_R], 0.0, 1e-7);
	world_destroy(w);
	free(cfg);
	free(sd);
}

static void test_zigzag_events(void **state)
{
	(void)state;
	struct ship_def *sd = load("scenarios/ships/mariner.yaml", NULL, 0);
	struct maneuver_result r = run(sd, CTL_PROG_ZIGZAG, 20 * AB_DEG, 20 * AB_DEG, AB_NAN, 900.0);
	const struct imo_zigzag *z = &r.zigzag;
	assert_true(z->n >= 4);
	for (size_t i = 0; i < z->n; i++) {
		assert_true(z->overshoot[i] > 0 && z->overshoot[i] < 30 * AB_DEG);
		assert_true(z->overshoot_time[i] > 0);
		if (i > 0)
			assert_true(z->reversal_time[i] > z->reversal_time[i - 1]);
	}
	/* 20/20: first overshoot limit 25 deg (MSC.137(76) 5.3.3.3) */
	tu_assert_near(z->limit_first, 25 * AB_DEG, 1e-12);
	assert_int_equal(z->first_ok, z->overshoot[0] <= 25 * AB_DEG);
	free(sd);
}

/* The stopping test of the slender-body MARINER from 15 kn: it stops (the event), the
 * reaches agree with the speed integrated over the samples by the trapezoidal rule
 * (another way to the same distance: its error, 1 s steps on a smooth u(t), is below
 * dt^2/12 max|du/dt'| t ~ 1 m), the symmetric hull keeps its heading with the rudder
 * amidships, and a momentum bound holds: no stop shorter than (m + m_xx) u0^2 / (2 F)
 * with F the largest decelerating force. MSC.137(76), stopping ability: track reach <= 15 L. */
static void test_crash_stop(void **state)
{
	(void)state;
	struct shipfile_set sets[] = {{"model", "slender_body"}};
	struct ship_def *sd = load("scenarios/ships/mariner.yaml", sets, 1);
	struct maneuver_spec m = {CTL_PROG_STOP, 0.0, 0.0, AB_NAN, 600.0, 1.0, 0.0};
	trace *tr = trace_create();
	struct maneuver_result r;
	ab_error e;
	if (maneuver_run(sd, &m, tr, &r, &e))
		fail_msg("%s", e.msg);
	const struct imo_stopping *st = &r.stopping;
	print_message("MARINER crash stop from %.1f kn: %.0f s, track reach %.0f m (%.2f L), head reach %.0f m\n",
	              r.speed / AB_KNOT, st->time_to_stop, st->track_reach, st->track_reach / sd->p.lpp, st->head_reach);
	assert_true(isfinite(st->time_to_stop) && st->time_to_stop > 0.0);
	assert_int_equal(st->track_ok, st->track_reach <= 15.0 * sd->p.lpp);
	const struct world_sample *s = trace_samples(tr);
	size_t n = trace_nsamples(tr);
	double dist = 0.0, fmax_dec = 0.0;
	for (size_t i = 1; i < n && s[i].t <= st->time_to_stop; i++) {
		dist += 0.5 * (s[i].s[0].x[SX_U] + s[i - 1].s[0].x[SX_U]) * (s[i].t - s[i - 1].t);
		fmax_dec = fmax(fmax_dec, -s[i].s[0].f.X);
	}
	tu_assert_near(st->track_reach, dist, 3.0); /* plus the part after the last sample, < 1 m at u < 1 m/s */
	tu_assert_near(st->head_reach, st->track_reach, 1e-6 * st->track_reach);
	tu_assert_near(st->lateral_deviation, 0.0, 1e-6);
	assert_true(st->track_reach >= sd->p.mass * r.speed * r.speed / (2.0 * fmax_dec));
	/* the shaft went astern and the ship lay stopped at the end (the engine stopped) */
	double nmin = 0.0;
	for (size_t i = 0; i < n; i++)
		nmin = fmin(nmin, s[i].s[0].x[SX_N]);
	assert_true(nmin < -0.5);
	assert_true(fabs(s[n - 1].s[0].x[SX_U]) < 0.5);
	trace_destroy(tr);
	free(sd);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_steady_turn_diameter), cmocka_unit_test(test_symmetry_without_bias),
		cmocka_unit_test(test_froude_scaling),       cmocka_unit_test(test_trim_holds_course),
		cmocka_unit_test(test_zigzag_events),        cmocka_unit_test(test_crash_stop),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
