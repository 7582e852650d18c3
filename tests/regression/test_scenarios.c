/*
 * test_scenarios.c - the paper's scenarios run as the user runs them, held to what the
 * seed paper describes (Skejic, Berg & Faltinsen; its Figs. 9 and 10 and their text):
 * overtaking - A catches B near x = 5000 m, attraction abeam, bows pushed apart abeam,
 * repulsion before and after, no contact; with A's rudder failing at 500 s - contact
 * before A is abeam, A's bow on B's side or quarter; UNREP in calm water - station
 * reached, clearance held, disengagement clears without contact; UNREP with A's rudder
 * hard over toward the guide alongside - the time left to the crew, with the crew's
 * reaction after 30 s and without it; UNREP in the seed's regular waves - station held,
 * both ships pushed with the waves, both rudders to port alongside; the guide's course
 * changes alongside - followed without ringing; UNREP with the twin-screw approach ship's
 * shaft toward the guide lost alongside - held by the rudder, no danger.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "opt/run.h"
#include "tests/testutil.h"

struct result {
	struct scenario *sc;
	trace *tr;
	struct metrics m;
	ab_status st;
};

static struct result run(const char *rel)
{
	struct result r;
	r.sc = calloc(1, sizeof *r.sc);
	ab_error e;
	if (scenario_load(tu_src(rel), NULL, 0, r.sc, &e))
		fail_msg("%s: %s", rel, e.msg);
	r.tr = trace_create();
	long rhs;
	r.st = run_scenario(r.sc, NULL, r.tr, &r.m, &rhs, &e);
	if (r.st < 0)
		fail_msg("%s: %s", rel, e.msg);
	return r;
}

/* Loads rel and executes it with its branch without the reactions into tr and *r,
 * expecting the status want; the scenario, calloc'ed. */
static struct scenario *execute(const char *rel, trace *tr, struct run_result *r, ab_status want)
{
	struct scenario *sc = calloc(1, sizeof *sc);
	ab_error e;
	if (scenario_load(tu_src(rel), NULL, 0, sc, &e))
		fail_msg("%s: %s", rel, e.msg);
	assert_int_equal(run_execute(sc, NULL, NULL, tr, r, &e), want);
	return sc;
}

static void done(struct result *r)
{
	trace_destroy(r->tr);
	free(r->sc);
}

/* Stagger of A ahead of B along B's heading. */
static double stagger(const struct world_sample *s)
{
	const double *a = s->s[0].x, *b = s->s[1].x;
	return (a[SX_X] - b[SX_X]) * cos(b[SX_PSI]) + (a[SX_Y] - b[SX_Y]) * sin(b[SX_PSI]);
}

static size_t abeam_index(const struct result *r)
{
	const struct world_sample *s = trace_samples(r->tr);
	size_t n = trace_nsamples(r->tr), best = 0;
	for (size_t i = 0; i < n; i++)
		if (fabs(stagger(&s[i])) < fabs(stagger(&s[best])))
			best = i;
	return best;
}

static void test_overtaking(void **state)
{
	(void)state;
	struct result r = run("scenarios/library/overtaking.yaml");
	assert_int_equal(r.st, AB_OK);
	assert_false(r.m.contact);
	const struct world_sample *s = trace_samples(r.tr);
	size_t i = abeam_index(&r);
	/* "catches up near x = 5000 m": A abeam of B within +-10 % of that */
	double xa = s[i].s[0].x[SX_X];
	if (fabs(xa - 5000.0) > 500.0)
		fail_msg("abeam at x = %.0f m", xa);
	/* B is to starboard of A: attraction is Y_A < 0 (to starboard) and Y_B > 0 (to port) */
	assert_true(s[i].s[0].ext.Y < 0 && s[i].s[1].ext.Y > 0);
	/* bows pushed apart abeam: A's bow to port (N_A > 0), B's to starboard (N_B < 0) */
	assert_true(s[i].s[0].ext.N > 0 && s[i].s[1].ext.N < 0);
	/* repulsion before and after: a sample a ship length astern and ahead of abeam */
	double L = r.sc->ships[1].ship.p.lpp;
	int before = 0, after = 0;
	for (size_t k = 0; k < trace_nsamples(r.tr); k++) {
		double st = stagger(&s[k]);
		before |= st < -0.8 * L && st > -1.2 * L && s[k].s[0].ext.Y > 0;
		after |= st > 0.8 * L && st < 1.2 * L && s[k].s[0].ext.Y > 0;
	}
	assert_true(before && after);
	/* the least clearance comes abeam, in the attraction phase, and the gap holds: the
	 * autopilots keep more than half of the 30 m */
	assert_int_equal(r.m.min_clearance_phase, 1);
	assert_true(r.m.min_clearance > 15.0 && r.m.min_clearance < 30.0);
	assert_non_null(strstr(r.m.colreg, "A overtakes B"));
	done(&r);
}

static void test_overtaking_rudder_failure(void **state)
{
	(void)state;
	struct result r = run("scenarios/library/overtaking-rudder-failure.yaml");
	assert_int_equal(r.st, AB_CONTACT);
	assert_true(r.m.contact && r.m.contact_time > 500.0);
	/* the time left after the failure at 500 s is what the planner reports */
	assert_true(r.m.failure_time == 500.0);
	tu_assert_near(r.m.time_to_contact, r.m.contact_time - 500.0, 1e-9);
	const struct world_sample *s = trace_samples(r.tr);
	const struct world_sample *last = &s[trace_nsamples(r.tr) - 1];
	/* contact while A is still astern of abeam */
	assert_true(stagger(last) < 0.0);
	/* where: on A forward of midship (its bow half), on B abaft its bow quarter */
	assert_true(last->near.ax > 0.0);
	assert_true(last->near.bx < 0.25 * r.sc->ships[1].ship.p.lpp);
	/* the jammed rudder stayed where it jammed */
	tu_assert_near(last->s[0].x[SX_DELTA], 0.0, 1e-3);
	done(&r);
}

static void test_unrep_calm(void **state)
{
	(void)state;
	struct result r = run("scenarios/library/unrep-calm.yaml");
	assert_int_equal(r.st, AB_OK);
	assert_false(r.m.contact);
	assert_true(isnan(r.m.failure_time) && isnan(r.m.time_to_contact));
	/* station reached, and about 30 minutes or more alongside */
	assert_true(isfinite(r.m.time_to_station) && r.m.time_to_station < 1500.0);
	assert_true(r.m.time_alongside > 1800.0);
	/* Clearance held: RMS error under 2 m and every sample within 4 m (10 %) of the
	 * ordered 40 m once on station, 60 s after arriving (the approach transient). The
	 * band is a tenth of the ordered clearance, well inside NWP 4-01.4's 24-61 m. */
	assert_true(r.m.rms_clearance_error < 2.0);
	const struct world_sample *s = trace_samples(r.tr);
	double t_dis = AB_NAN;
	const struct world_event *ev = trace_events(r.tr);
	for (size_t k = 0; k < trace_nevents(r.tr); k++)
		if (!strcmp(ev[k].kind, "phase") && (int)ev[k].value == 3)
			t_dis = ev[k].t;
	assert_true(isfinite(t_dis));
	for (size_t k = 0; k < trace_nsamples(r.tr); k++)
		if (s[k].t > r.m.time_to_station + 60.0 && s[k].t < t_dis && fabs(s[k].clearance - 40.0) > 4.0)
			fail_msg("clearance %.2f m at %.0f s", s[k].clearance, s[k].t);
	/* the disengagement clears: breakaway happened and A ends clear ahead */
	int breakaway = 0;
	for (size_t k = 0; k < trace_nevents(r.tr); k++)
		breakaway |= !strcmp(ev[k].kind, "phase") && (int)ev[k].value == 4;
	assert_true(breakaway);
	assert_true(isfinite(r.m.time_to_clear));
	assert_true(r.m.min_clearance > 30.0);
	/* the guide holds its line (its default law, integral LOS on its track): within 10 m
	 * of its start's y, a quarter of the ordered clearance, to the disengagement order
	 * (5.1 m seen, the interaction's pull during the approach); the seed's bearing law
	 * (`los: seed`) lets it drift 41 m towards the approach ship's side */
	double y0 = s[0].s[1].x[SX_Y];
	for (size_t k = 0; k < trace_nsamples(r.tr) && s[k].t < t_dis; k++)
		if (fabs(s[k].s[1].x[SX_Y] - y0) > 10.0)
			fail_msg("the guide %.2f m off its track at %.0f s", s[k].s[1].x[SX_Y] - y0, s[k].t);
	done(&r);
}

/* The mean of a sample quantity of ship i (0 rudder, 1 wave sway force, 2 wave surge
 * force, 3 heading, 4 sway velocity) over the station-keeping phase of r (from 60 s
 * after reaching station to the disengagement order). */
static double station_mean(const struct result *r, int i, int what)
{
	const struct world_sample *s = trace_samples(r->tr);
	const struct world_event *ev = trace_events(r->tr);
	double t_dis = AB_NAN, sum = 0.0;
	size_t n = 0;
	for (size_t k = 0; k < trace_nevents(r->tr); k++)
		if (!strcmp(ev[k].kind, "phase") && (int)ev[k].value == 3 && isnan(t_dis))
			t_dis = ev[k].t;
	for (size_t k = 0; k < trace_nsamples(r->tr); k++)
		if (s[k].t > r->m.time_to_station + 60.0 && s[k].t < t_dis) {
			const struct world_ship_sample *w = &s[k].s[i];
			sum += what == 0 ? w->x[SX_DELTA] : what == 1 ? w->wave.Y : what == 2 ? w->wave.X
			                                  : what == 3 ? w->x[SX_PSI] : w->x[SX_V];
			n++;
		}
	return n ? sum / (double)n : AB_NAN;
}

static void test_unrep_waves(void **state)
{
	(void)state;
	/* the seed's Fig. 10 case: regular waves of 1.5 m from 160 deg (port bow), lambda/L 0.9 */
	struct result r = run("scenarios/library/unrep-waves.yaml"), c = run("scenarios/library/unrep-calm.yaml");
	assert_int_equal(c.st, AB_OK);
	assert_int_equal(r.st, AB_OK);
	assert_false(r.m.contact);
	/* station is reached and held for about 30 minutes, as in calm water (test_unrep_calm) */
	assert_true(isfinite(r.m.time_to_station) && r.m.time_to_station < 1500.0);
	assert_true(r.m.time_alongside > 1800.0);
	assert_true(r.m.rms_clearance_error < 2.0);
	for (int i = 0; i < 2; i++) {
		/* "both advancing ships are drifting in the direction of the incident regular
		 * waves": the mean wave loads push each ship to starboard and astern, and each
		 * holds its line crabbing, bow into the waves (heading to port, sway velocity
		 * through the water to starboard) */
		assert_true(station_mean(&r, i, 1) < 0.0);
		assert_true(station_mean(&r, i, 2) < 0.0);
		assert_true(station_mean(&r, i, 3) > 0.0);
		assert_true(station_mean(&r, i, 4) < 0.0);
	}
	/* "The position of the rudder on both ships is in the port direction": the guide's is
	 * (its calm-water port helm against the interaction stays to port). The approach
	 * ship's is near zero (+0.03 deg; +0.62 deg to starboard in calm water, where the
	 * interaction's pull towards the guide sets its balance): not tested, docs/scenarios.md */
	assert_true(station_mean(&c, 1, 0) < 0.0);
	assert_true(station_mean(&r, 1, 0) < 0.0);
	assert_true(isfinite(r.m.time_to_clear));
	done(&r);
	done(&c);
}

static void test_unrep_course_change(void **state)
{
	(void)state;
	struct result r = run("scenarios/library/unrep-course-change.yaml");
	assert_int_equal(r.st, AB_OK);
	assert_false(r.m.contact);
	const struct world_event *ev = trace_events(r.tr);
	int changes = 0;
	for (size_t k = 0; k < trace_nevents(r.tr); k++)
		if (!strcmp(ev[k].kind, "course_change")) {
			assert_string_equal(r.sc->ships[ev[k].ship].id, "B");
			changes++;
		}
	assert_int_equal(changes, 2);
	/* the guide has come round to 10 deg, and the approach ship with it, before
	 * disengaging at 3300 s; to 0.5 deg: alongside, each PD loop holds the interaction's
	 * yaw moment with a standing heading error, rudder / kp = 1.2 deg / 4 = 0.3 deg */
	const struct world_sample *s = trace_samples(r.tr);
	const struct world_sample *before = &s[3299];
	tu_assert_near(before->s[1].x[SX_PSI], 10 * AB_DEG, 0.5 * AB_DEG);
	tu_assert_near(before->s[0].x[SX_PSI], 10 * AB_DEG, 0.5 * AB_DEG);
	/* Each 5 deg change (the most NWP 4-01.4 §2.1.1 asks of a guide) is followed without
	 * ringing (issue 15): the approach ship's heading relative to the guide's overshoots
	 * its value before the change by at most 1.5 deg, and the clearance stays within 3 m
	 * of the ordered 40 m (a turn of the guide's 161 m hull by 1.5 deg moves its ends by
	 * 2.1 m; the band is the figure the issue asks for). Before the relative track's
	 * damping (kv) and the retuned gains: +3.6 deg and then -2.8 deg, a 150 s period,
	 * 31.5 m least clearance. Each change is judged until the next, or the disengagement. */
	const double t_change[2] = {1800.0, 2400.0}, t_next[2] = {2400.0, 3300.0};
	for (int c = 0; c < 2; c++) {
		double rel0 = 0.0;
		for (size_t k = (size_t)t_change[c] - 60; k < (size_t)t_change[c]; k++)
			rel0 += (s[k].s[0].x[SX_PSI] - s[k].s[1].x[SX_PSI]) / 60.0;
		for (size_t k = (size_t)t_change[c]; k < (size_t)t_next[c]; k++) {
			double rel = s[k].s[0].x[SX_PSI] - s[k].s[1].x[SX_PSI] - rel0;
			if (fabs(rel) > 1.5 * AB_DEG)
				fail_msg("relative heading %+.2f deg from its %.2f deg before at %.0f s", rel / AB_DEG,
				         rel0 / AB_DEG, s[k].t);
			if (fabs(s[k].clearance - 40.0) > 3.0)
				fail_msg("clearance %.2f m at %.0f s", s[k].clearance, s[k].t);
		}
	}
	done(&r);
}

/* A's rudder hard over toward B at 2000 s, 40 m hull to hull at 8 kn: the hulls touch
 * about 67.5 s later without a reaction (A's forward body on B's side), and hand steering after 30 s at half the gear's rate then breakaway after 60 s only
 * delays it (the swing is too far along): the lesson of the run. The clearance falls
 * below the 15 m limit 59 s after the failure without the reaction. Figures measured on
 * this model (76 s and 67 s before the rudder's lift slope saw the hull's mirror image,
 * which makes the hard-over rudder 48 % stronger); held to 10 %: a change of the model
 * that moves them further is worth a look. */
static void test_unrep_rudder_failure(void **state)
{
	(void)state;
	trace *tr = trace_create();
	struct run_result r;
	ab_error e;
	struct scenario *sc = execute("scenarios/library/unrep-rudder-failure.yaml", tr, &r, AB_CONTACT);
	const struct metrics_failure *a = &r.m.after[0], *b = &r.without.after[0];
	tu_assert_near(a->time, 2000.0, 1e-9);
	tu_assert_near(a->reaction_time, 2030.0, 1e-9);
	assert_true(r.has_without);
	tu_assert_near(r.t_branch, 2030.0, 0.0);
	assert_true(isnan(b->reaction_time));
	/* without: contact about 67.5 s after the failure, below 15 m about 59 s after */
	assert_true(r.without.contact);
	tu_assert_rel(b->time_to_contact, 67.5, 0.1);
	tu_assert_rel(b->time_to_limit, 59.2, 0.1);
	/* with: later, and still contact */
	assert_true(r.m.contact);
	assert_true(a->time_to_contact > b->time_to_contact + 5.0);
	assert_true(a->time_to_limit > b->time_to_limit);
	/* judged: contact is the first limit violated; the time to react (60 s) is kept */
	assert_false(r.verdict.pass);
	assert_string_equal(r.verdict.lim[r.verdict.failed].name, "contact");
	int ttr = 0;
	for (int i = 0; i < r.verdict.n; i++)
		if (!strcmp(r.verdict.lim[i].name, "safety.time_to_react")) {
			ttr = 1;
			assert_true(r.verdict.lim[i].pass);
		}
	assert_true(ttr);
	/* a quicker crew saves it: after 15 s no contact (least clearance measured 18.2 m;
	 * 14.6 m before the approach ship's kv damping); after 10 s it stays above the 15 m
	 * limit (measured 26.3 m) */
	sc->ships[0].fail.reaction[0].delay = 15.0;
	trace_destroy(tr);
	tr = trace_create();
	assert_int_equal(run_execute(sc, NULL, NULL, tr, &r, &e), AB_OK);
	assert_false(r.m.contact);
	assert_true(r.without.contact); /* the failure alone still ends in contact */
	sc->ships[0].fail.reaction[0].delay = 10.0;
	trace_destroy(tr);
	tr = trace_create();
	assert_int_equal(run_execute(sc, NULL, NULL, tr, &r, &e), AB_OK);
	assert_false(r.m.contact);
	assert_true(r.m.after[0].min_clearance > 15.0);
	assert_true(r.verdict.pass);
	trace_destroy(tr);
	free(sc);
}

/* UNREP with the twin-screw approach ship's starboard shaft (toward the guide) lost at
 * 2000 s, breakaway after 60 s: the event at its time, the autopilot's port rudder
 * against the swing toward the guide while on station, and no danger with or without the
 * reaction: least clearance after the failure 38.3 m with it, 39.2 m without (measured
 * at 7e805e7; held to 10 %, as the rudder failure's times above). */
static void test_unrep_shaft_loss(void **state)
{
	(void)state;
	trace *tr = trace_create();
	struct run_result r;
	struct scenario *sc = execute("scenarios/library/unrep-shaft-loss.yaml", tr, &r, AB_OK);
	const struct metrics_failure *a = &r.m.after[0], *b = &r.without.after[0];
	tu_assert_near(a->time, 2000.0, 1e-9);
	tu_assert_near(a->reaction_time, 2060.0, 1e-9);
	assert_true(r.has_without && !r.m.contact && !r.without.contact);
	tu_assert_rel(a->min_clearance, 38.3, 0.1);
	tu_assert_rel(b->min_clearance, 39.2, 0.1);
	int seen = 0;
	for (size_t i = 0; i < trace_nevents(tr); i++)
		seen |= !strcmp(trace_events(tr)[i].kind, "shaft_loss") && trace_events(tr)[i].ship == 0;
	assert_true(seen);
	/* before the reaction: A swings toward the guide (to starboard, heading down) and its
	 * rudder moves to port, from +0.46 deg on station to -0.07 deg at 2060 s (measured) */
	const struct world_sample *s = trace_samples(tr);
	double d0 = AB_NAN, d1 = AB_NAN, psi0 = AB_NAN, psi_min = AB_INF;
	for (size_t i = 0; i < trace_nsamples(tr); i++) {
		if (s[i].t == 1999.0) {
			d0 = s[i].s[0].x[SX_DELTA];
			psi0 = s[i].s[0].x[SX_PSI];
		}
		if (s[i].t == 2059.0)
			d1 = s[i].s[0].x[SX_DELTA];
		if (s[i].t > 2000.0 && s[i].t < 2060.0)
			psi_min = fmin(psi_min, s[i].s[0].x[SX_PSI]);
	}
	assert_true(d1 < d0 - 0.3 * AB_DEG);
	assert_true(psi_min < psi0);
	trace_destroy(tr);
	free(sc);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_overtaking),
		cmocka_unit_test(test_unrep_shaft_loss),
		cmocka_unit_test(test_overtaking_rudder_failure),
		cmocka_unit_test(test_unrep_calm),
		cmocka_unit_test(test_unrep_waves),
		cmocka_unit_test(test_unrep_course_change),
		cmocka_unit_test(test_unrep_rudder_failure),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
