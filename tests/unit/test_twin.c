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

#include "scenarios/scenario.h"
#include "scenarios/shipfile.h"
#include "sim/hf.h"
#include "sim/ctl.h"
#include "sim/failure.h"
#include "sim/maneuver.h"
#include "sim/metrics.h"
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

/* The single ship m1 at a and its twin m2 at a with sqrt(2) times the shaft speed give the
 * same forces to 1e-9 of their scale (L [m]: the moment's lever). */
static void same_forces(const struct ship_model *m1, const struct ship_model *m2, const struct hf_input *a, double L)
{
	struct hf_input b = *a;
	b.n = sqrt(2.0) * a->n;
	struct hf_output fa, fb;
	m1->hf->forces(m1->ws, a, &fa);
	m2->hf->forces(m2->ws, &b, &fb);
	double scale = fabs(fa.X) + fabs(fa.Y) + fabs(fa.N) / L;
	tu_assert_near(fb.X, fa.X, 1e-9 * scale);
	tu_assert_near(fb.Y, fa.Y, 1e-9 * scale);
	tu_assert_near(fb.N, fa.N, 1e-9 * scale * L);
	tu_assert_near(fb.thrust, fa.thrust, 1e-9 * scale);
	tu_assert_near(fb.Y_rudder, fa.Y_rudder, 1e-9 * scale);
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
				same_forces(m1, m2, &a, s1->p.lpp);
			}
	free(m1);
	free(m2);
	free(s1);
	free(s2);
}

/* What the twin model changes by design: in a turn the screw at y sees u - r y, and the
 * thrust difference turns the ship back, dN/dr = 2 y^2 (1 - t) dT/du per screw
 * (docs/theory/propulsion.md eq. 13). Both sides by central differences of step h: their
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

/* The starboard shaft lost at speed, rudder amidships: the port screw drives, the
 * starboard one drags, N = -y_p (1 - t)(T_port - T_stbd) < 0 turns the ship clockwise, to
 * starboard (docs/theory/axes.md: yaw + counter-clockwise); a lost port shaft the other way,
 * by the same amount (a symmetric model). */
static void test_shaft_loss_turns_toward_it(void **state)
{
	(void)state;
	struct ship_def *sd = tu_ship(TWIN, NULL, 0);
	struct ship_model *m = model(sd);
	double u = 7.7, n = ship_steady_rpm(m, u);
	struct hf_input stb = {.u = u, .n = n, .trail = 1u << HF_STARBOARD}, prt = stb, both = stb;
	prt.trail = 1u << HF_PORT;
	both.trail = 0;
	struct hf_output fs, fp, fb;
	m->hf->forces(m->ws, &stb, &fs);
	m->hf->forces(m->ws, &prt, &fp);
	m->hf->forces(m->ws, &both, &fb);
	assert_true(fs.N < 0.0 && fp.N > 0.0);
	tu_assert_near(fs.N, -fp.N, 1e-9 * fabs(fp.N));
	/* the trailing screw windmills at zero torque and drags: less thrust than half */
	assert_true(fs.thrust < 0.5 * fb.thrust);
	free(m);
	free(sd);
}

/* Linear derivatives of the model about (u, 0, 0, 0, n) with the failure of in: central
 * differences of step h (v in m/s, delta in rad). */
static void derivs_at(const struct ship_model *m, struct hf_input in, double d[2][2], double f0[2])
{
	struct hf_output f;
	m->hf->forces(m->ws, &in, &f);
	f0[0] = f.Y;
	f0[1] = f.N;
	for (int j = 0; j < 2; j++) {
		double h = j == 0 ? 1e-4 : 1e-5;
		struct hf_input p = in, q = in;
		*(j == 0 ? &p.v : &p.delta) += h;
		*(j == 0 ? &q.v : &q.delta) -= h;
		struct hf_output fp, fq;
		m->hf->forces(m->ws, &p, &fp);
		m->hf->forces(m->ws, &q, &fq);
		d[0][j] = (fp.Y - fq.Y) / (2.0 * h);
		d[1][j] = (fp.N - fq.N) / (2.0 * h);
	}
}

/* A twin-screw MARINER under its autopilot loses its starboard shaft at 300 s: the event
 * is recorded, the ship first turns to starboard, and the autopilot holds the course with
 * a standing rudder to port. That rudder against the hand computation of the moment
 * balance at the run's final speed and shaft speed: the asymmetric Y0, N0 of the failed
 * drive at v = delta = 0 balanced by the linear sway and rudder terms of the failed ship,
 * Yv v + Yd delta = -Y0, Nv v + Nd delta = -N0 (docs/theory/safety.md §5.1). The linear
 * balance leaves out the terms of second order in v and delta (the rudder's sin and cos,
 * the cross-flow drag |V| V), of relative size |delta| and |v|/u against the linear ones:
 * 0.6 % and 0.13 % at the -0.32 deg and -0.010 m/s found; 1 % holds them. */
static void test_shaft_loss_standing_rudder(void **state)
{
	(void)state;
	struct ship_def *sd = tu_ship(TWIN, NULL, 0);
	struct world_config *cfg = tu_one_ship(sd, &ctl_pd_law, sd->p.speed, 2400.0);
	cfg->ship[0].fail.shaft_loss_time = 300.0;
	cfg->ship[0].fail.shaft_loss_which = HF_STARBOARD;
	trace *tr = tu_world_run(cfg, NULL, NULL);
	const struct world_sample *s = trace_samples(tr);
	size_t ns = trace_nsamples(tr);
	const struct world_event *ev = trace_events(tr);
	int seen = 0;
	for (size_t i = 0; i < trace_nevents(tr); i++)
		if (!strcmp(ev[i].kind, "shaft_loss")) {
			seen = 1;
			tu_assert_near(ev[i].t, 300.0, 1e-6);
			assert_true(metrics_is_failure(ev[i].kind));
		}
	assert_true(seen);
	double psi_min = 0.0;
	for (size_t i = 0; i < ns; i++)
		if (s[i].t > 300.0 && s[i].t < 400.0)
			psi_min = fmin(psi_min, s[i].s[0].x[SX_PSI]);
	assert_true(psi_min < -0.05 * AB_DEG); /* to starboard first (-0.09 deg under the autopilot) */
	const struct world_ship_sample *last = &s[ns - 1].s[0];
	const double *x = last->x;
	assert_true(last->o.trail == 1u << HF_STARBOARD);
	tu_assert_near(x[SX_R], 0.0, 1e-4 * AB_DEG); /* settled */
	struct ship_model *m = model(sd);
	struct hf_input in = {.u = x[SX_U], .n = x[SX_N], .trail = last->o.trail};
	double d[2][2], f0[2];
	derivs_at(m, in, d, f0);
	double det = d[0][0] * d[1][1] - d[0][1] * d[1][0];
	double v = (-f0[0] * d[1][1] + f0[1] * d[0][1]) / det;
	double delta = (-f0[1] * d[0][0] + f0[0] * d[1][0]) / det;
	fprintf(stderr, "standing rudder %.5f deg (hand: %.5f deg), drift %.6f m/s (hand: %.6f), speed %.3f m/s, "
	        "%.1f rpm, N0 %.4g N m\n", x[SX_DELTA] / AB_DEG, delta / AB_DEG, x[SX_V], v, x[SX_U], 60 * x[SX_N], f0[1]);
	assert_true(x[SX_DELTA] < 0.0); /* port rudder against the swing to starboard */
	tu_assert_rel(x[SX_DELTA], delta, 0.01);
	free(m);
	trace_destroy(tr);
	free(cfg);
	free(sd);
}

/* A single-screw ship given a failure of one of two: refused at the key's position. */
static void test_single_refused(void **state)
{
	(void)state;
	static const char *const kinds[] = {"shaft_loss_time", "one_rudder_jam_time", "rudder_loss_time"};
	char ship[4096];
	assert_non_null(realpath(tu_src(SINGLE), ship));
	for (size_t k = 0; k < 3; k++) {
		char text[5120];
		snprintf(text, sizeof text,
		         "name: t\nduration: 100 s\nships:\n  A:\n    ship: %s\n"
		         "    initial: {x: 0 m, y: 0 m, heading: 0 deg, speed: 15 kn}\n"
		         "    failures:\n      %s: 50 s\n",
		         ship, kinds[k]);
		const char *path = tu_write(0, "single.yaml", text);
		struct scenario *sc = calloc(1, sizeof *sc);
		ab_error e;
		assert_int_not_equal(scenario_load(path, NULL, 0, sc, &e), AB_OK);
		if (!strstr(e.field, kinds[k]) || !strstr(e.msg, "has one") || e.line != 8)
			fail_msg("%s: %s line %d: %s", kinds[k], e.field, e.line, e.msg);
		free(sc);
	}
}

/* One rudder of two jammed where it is, the other following the order; hand steering
 * frees it (the gear taken over), a lost rudder stays lost. */
static void test_one_rudder_orders(void **state)
{
	(void)state;
	struct ship_def *sd = tu_ship(TWIN, NULL, 0);
	struct ship_model *m = model(sd);
	struct ctl_failures f;
	ctl_failures_none(&f);
	f.one_rudder_jam_time = 10.0;
	f.one_rudder_jam_which = HF_PORT;
	f.rudder_loss_time = 20.0;
	f.rudder_loss_which = HF_STARBOARD;
	f.nreactions = 1;
	f.reaction[0] = (struct ctl_reaction){.action = CTL_ACT_HAND_STEERING, .delay = 30.0, .rate = 0.5};
	struct failure_state st;
	failure_init(&st);
	double x[SHIP_NX] = {0}, value;
	x[SX_U] = 7.7;
	x[SX_DELTA] = 0.1;
	char text[128];
	assert_int_equal(failure_begin(&st, &f, FAILURE_ONE_JAM, 10.0, x, 0.0, 0.6, &value, text, sizeof text), 1);
	tu_assert_near(value, 0.1, 0.0);
	assert_non_null(strstr(text, "port rudder jams"));
	struct ctl_cfg c;
	memset(&c, 0, sizeof c);
	struct ship_orders o = {.delta = -0.2};
	failure_orders(&st, &c, m, x, NULL, &o, NULL);
	assert_true(o.held == 1u << HF_PORT && o.gone == 0 && o.trail == 0);
	tu_assert_near(o.delta_held, 0.1, 0.0);
	tu_assert_near(o.delta, -0.2, 0.0); /* the starboard rudder follows */
	assert_int_equal(failure_begin(&st, &f, FAILURE_RUDDER_LOSS, 20.0, x, 0.0, 0.6, &value, text, sizeof text), 1);
	assert_int_equal(failure_react(&st, &f, 0, 40.0, x, NULL, 0.0, text, sizeof text), 1);
	struct ship_orders o2 = {.delta = -0.2};
	failure_orders(&st, &c, m, x, NULL, &o2, NULL);
	assert_true(o2.held == 0 && o2.gone == 1u << HF_STARBOARD);
	/* the forces: a rudder held at the ordered angle is a healthy one; with one rudder
	 * lost on a straight course the rudders' side force halves (each gives the same) */
	struct hf_input a = {.u = 7.7, .delta = 0.1, .n = 2.0}, b = a, g = a;
	b.held = 1u << HF_PORT;
	b.delta_held = 0.1;
	g.gone = 1u << HF_STARBOARD;
	struct hf_output fa, fb, fg;
	m->hf->forces(m->ws, &a, &fa);
	m->hf->forces(m->ws, &b, &fb);
	m->hf->forces(m->ws, &g, &fg);
	assert_true(fa.N == fb.N && fa.Y == fb.Y);
	tu_assert_near(fg.Y_rudder, 0.5 * fa.Y_rudder, 1e-12 * fabs(fa.Y_rudder));
	free(m);
	free(sd);
}

/* The MMG back-end takes twin units as the slender-body one does: the KVLCC2 with two
 * screws of D/sqrt(2) and two rudders of half the area and span/sqrt(2) (the same D/H_R),
 * on a straight course, is the KVLCC2 (1e-9 of the forces' scale, as above); with its
 * starboard shaft trailing it turns to starboard. */
static void test_mmg_twin(void **state)
{
	(void)state;
	struct shipfile_set two[] = {{"propeller.count", "2"},           {"propeller.shaft_spacing", "0.3 m"},
	                             {"propeller.diameter", "0.15273506473629425 m"}, {"rudder.area", "0.02695 m^2"},
	                             {"mmg.rudder_span", "0.24395183950935886 m"}};
	struct ship_def *s1 = tu_ship("scenarios/ships/kvlcc2-l7.yaml", NULL, 0);
	struct ship_def *s2 = tu_ship("scenarios/ships/kvlcc2-l7.yaml", two, 5);
	struct ship_model *m1 = model(s1), *m2 = model(s2);
	const double v[] = {0.0, 0.05, -0.08}, d[] = {0.0, 0.2, -0.35}, n[] = {8.0, 11.85, 3.0};
	for (size_t i = 0; i < 3; i++)
		for (size_t j = 0; j < 3; j++)
			for (size_t k = 0; k < 3; k++) {
				struct hf_input a = {.u = 1.179, .v = v[i], .delta = d[j], .n = n[k]};
				same_forces(m1, m2, &a, s1->p.lpp);
			}
	struct hf_input t = {.u = 1.179, .n = sqrt(2.0) * 11.85, .trail = 1u << HF_STARBOARD};
	struct hf_output ft;
	m2->hf->forces(m2->ws, &t, &ft);
	assert_true(ft.N < 0.0);
	free(m1);
	free(m2);
	free(s1);
	free(s2);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_keys),
		cmocka_unit_test(test_straight_equals_single),
		cmocka_unit_test(test_turn_yaw_damping),
		cmocka_unit_test(test_turning_circle),
		cmocka_unit_test(test_shaft_loss_turns_toward_it),
		cmocka_unit_test(test_shaft_loss_standing_rudder),
		cmocka_unit_test(test_single_refused),
		cmocka_unit_test(test_one_rudder_orders),
		cmocka_unit_test(test_mmg_twin),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
