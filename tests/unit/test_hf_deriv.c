/*
 * test_hf_deriv.c - the derivative back-end against an independent transcription of
 * MSS mariner.m (Fossen; Chislett & Strom-Tejsen 1965), written here in mariner.m's own
 * z-down axes: state derivatives at random states, a hand-computed force, the linear
 * stability of the set, and a 1200 s turning circle integrated by RK4 against the world.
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

/* ---- mariner.m, transcribed (z down, y starboard, psi clockwise) ---------------- */

#define L_M 160.93
#define U0_M 7.7175

static void mariner_ref(const double x[7], double ui, double xdot[7])
{
	const double U = sqrt((U0_M + x[0]) * (U0_M + x[0]) + x[1] * x[1]);
	double delta_c = -ui;
	const double u = x[0] / U, v = x[1] / U, r = x[2] * L_M / U, psi = x[5], delta = x[6];
	const double dmax = 40 * M_PI / 180, ddmax = 5 * M_PI / 180;
	const double m = 798e-5, Iz = 39.2e-5, xG = -0.023;
	const double Xudot = -42e-5, Yvdot = -748e-5, Nvdot = 4.646e-5, Xu = -184e-5, Yrdot = -9.354e-5,
	             Nrdot = -43.8e-5, Xuu = -110e-5, Yv = -1160e-5, Nv = -264e-5, Xuuu = -215e-5, Yr = -499e-5,
	             Nr = -166e-5, Xvv = -899e-5, Yvvv = -8078e-5, Nvvv = 1636e-5, Xrr = 18e-5, Yvvr = 15356e-5,
	             Nvvr = -5483e-5, Xdd = -95e-5, Yvu = -1160e-5, Nvu = -264e-5, Xudd = -190e-5, Yru = -499e-5,
	             Nru = -166e-5, Xrv = 798e-5, Yd = 278e-5, Nd = -139e-5, Xvd = 93e-5, Yddd = -90e-5,
	             Nddd = 45e-5, Xuvd = 93e-5, Yud = 556e-5, Nud = -278e-5, Yuud = 278e-5, Nuud = -139e-5,
	             Yvdd = -4e-5, Nvdd = 13e-5, Yvvd = 1190e-5, Nvvd = -489e-5, Y0 = -4e-5, N0 = 3e-5,
	             Y0u = -8e-5, N0u = 6e-5, Y0uu = -4e-5, N0uu = 3e-5;
	const double m11 = m - Xudot, m22 = m - Yvdot, m23 = m * xG - Yrdot, m32 = m * xG - Nvdot, m33 = Iz - Nrdot;
	if (fabs(delta_c) >= dmax)
		delta_c = copysign(dmax, delta_c);
	double delta_dot = delta_c - delta;
	if (fabs(delta_dot) >= ddmax)
		delta_dot = copysign(ddmax, delta_dot);
	const double X = Xu * u + Xuu * u * u + Xuuu * u * u * u + Xvv * v * v + Xrr * r * r + Xrv * r * v +
	                 Xdd * delta * delta + Xudd * u * delta * delta + Xvd * v * delta + Xuvd * u * v * delta;
	const double Y = Yv * v + Yr * r + Yvvv * v * v * v + Yvvr * v * v * r + Yvu * v * u + Yru * r * u + Yd * delta +
	                 Yddd * delta * delta * delta + Yud * u * delta + Yuud * u * u * delta + Yvdd * v * delta * delta +
	                 Yvvd * v * v * delta + (Y0 + Y0u * u + Y0uu * u * u);
	const double N = Nv * v + Nr * r + Nvvv * v * v * v + Nvvr * v * v * r + Nvu * v * u + Nru * r * u + Nd * delta +
	                 Nddd * delta * delta * delta + Nud * u * delta + Nuud * u * u * delta + Nvdd * v * delta * delta +
	                 Nvvd * v * v * delta + (N0 + N0u * u + N0uu * u * u);
	const double det = m22 * m33 - m23 * m32;
	xdot[0] = X * (U * U / L_M) / m11;
	xdot[1] = -(-m33 * Y + m23 * N) * (U * U / L_M) / det;
	xdot[2] = (-m32 * Y + m22 * N) * (U * U / (L_M * L_M)) / det;
	xdot[3] = (cos(psi) * (U0_M / U + u) - sin(psi) * v) * U;
	xdot[4] = (sin(psi) * (U0_M / U + u) + cos(psi) * v) * U;
	xdot[5] = r * (U / L_M);
	xdot[6] = delta_dot;
}

/* abeam's state of the same ship: z up, y to port, psi counter-clockwise, rudder + to
 * starboard-turning = -(mariner.m's internal delta). */
static void to_abeam(const double m[7], double a[SHIP_NX])
{
	memset(a, 0, SHIP_NX * sizeof a[0]);
	a[SX_U] = U0_M + m[0];
	a[SX_V] = -m[1];
	a[SX_R] = -m[2];
	a[SX_X] = m[3];
	a[SX_Y] = -m[4];
	a[SX_PSI] = -m[5];
	a[SX_DELTA] = -m[6];
}

/* The MARINER file, with its mass properties set to the primes exactly (the file carries
 * them to 7 digits), so that what is compared is the model, not the rounding. */
static struct ship_def *mariner(void)
{
	struct ship_def *sd = calloc(1, sizeof *sd);
	ab_error e;
	if (shipfile_load(tu_src("scenarios/ships/mariner.yaml"), NULL, 0, false, sd, &e))
		fail_msg("%s", e.msg);
	double q3 = 0.5 * sd->p.rho * pow(L_M, 3);
	sd->p.mass = 798e-5 * q3;
	sd->p.kzz = L_M * sqrt(39.2e-5 / 798e-5);
	sd->p.lcg = -0.023 * L_M;
	return sd;
}

static double urand(double lo, double hi)
{
	return lo + (hi - lo) * (double)rand() / RAND_MAX;
}

static void test_derivatives_match_reference(void **state)
{
	(void)state;
	struct ship_def *sd = mariner();
	struct ship_model *sm = malloc(sizeof *sm);
	ab_error e;
	assert_int_equal(ship_model_init(sm, sd, &e), AB_OK);
	srand(12345);
	for (int k = 0; k < 500; k++) {
		double xm[7] = {urand(-2, 1), urand(-1.5, 1.5), urand(-0.02, 0.02), urand(-1e4, 1e4), urand(-1e4, 1e4),
		                urand(-7, 7), urand(-0.7, 0.7)};
		double ui = urand(-0.8, 0.8), dm[7], xa[SHIP_NX], da[SHIP_NX];
		mariner_ref(xm, ui, dm);
		to_abeam(xm, xa);
		struct ship_orders o = {.delta = ui};
		ship_derivs(sm, xa, &o, NULL, da, NULL);
		const double want[7] = {dm[0], -dm[1], -dm[2], dm[3], -dm[4], -dm[5], -dm[6]};
		const int idx[7] = {SX_U, SX_V, SX_R, SX_X, SX_Y, SX_PSI, SX_DELTA};
		for (int i = 0; i < 7; i++) {
			/* the same arithmetic in another order: round-off, amplified at most by the
			 * cancellation in the 2x2 solve (|m23 N| ~ |m33 Y| at some states) */
			double tol = 1e-9 * fabs(want[i]) + 1e-15;
			if (fabs(da[idx[i]] - want[i]) > tol)
				fail_msg("state %d component %d: %.17g vs %.17g", k, i, da[idx[i]], want[i]);
		}
	}
	free(sm);
	free(sd);
}

static void test_hand_computed_force(void **state)
{
	(void)state;
	struct ship_def *sd = mariner();
	struct ship_model *sm = malloc(sizeof *sm);
	ab_error e;
	assert_int_equal(ship_model_init(sm, sd, &e), AB_OK);
	/* At u = u0, v' = 0.1 (to port), r = 0, delta = 0, so u' = (u - u0)/U = 0:
	 * Y' = Yv v' + Yvvv v'^3 + Y0 = -1160e-5 (0.1) - 8078e-5 (1e-3) + 4e-5 = -1.20078e-3
	 * N' = Nv v' + Nvvv v'^3 + N0 = -264e-5 (0.1) + 1636e-5 (1e-3) - 3e-5 = -2.7764e-4
	 * (the set's Y0 = -4e-5 to starboard is +4e-5 to port; N0 = +3e-5 clockwise is -3e-5
	 * counter-clockwise). With v = 0.1 U and u = u0: U = u0 / sqrt(1 - 0.01). */
	double U = U0_M / sqrt(1.0 - 0.01);
	struct hf_input in = {.u = U0_M, .v = 0.1 * U, .r = 0.0, .delta = 0.0, .n = 0.0};
	struct hf_output f;
	sm->hf->forces(sm->ws, &in, &f);
	double q = 0.5 * 1025.0 * L_M * L_M * U * U;
	tu_assert_near(f.Y / q, -1.20078e-3, 1e-15);
	tu_assert_near(f.N / (q * L_M), -2.7764e-4, 1e-15);
	free(sm);
	free(sd);
}

static void test_linear_stability(void **state)
{
	(void)state;
	struct ship_def *sd = mariner();
	struct ship_model *sm = malloc(sizeof *sm);
	ab_error e;
	assert_int_equal(ship_model_init(sm, sd, &e), AB_OK);
	struct hf_linear lin;
	hf_linear_derivatives(sm->hf, sm->ws, sd->deriv.u0, 0.0, sd->p.lpp, sd->p.rho, &lin);
	/* the set's lumped linear derivatives (maneuvering.md §2), central differences with
	 * steps of 1e-5: truncation error ~ (1e-5)^2 times the cubic terms, < 1e-9 */
	tu_assert_near(lin.Yv, -1160e-5, 1e-8);
	tu_assert_near(lin.Yr, -499e-5, 1e-8);
	tu_assert_near(lin.Nv, -264e-5, 1e-8);
	tu_assert_near(lin.Nr, -166e-5, 1e-8);
	tu_assert_near(lin.Yd, 278e-5, 1e-8); /* + rudder turns to starboard: a force to port aft */
	tu_assert_near(lin.Nd, -139e-5, 1e-8);
	/* Yv Nr - Nv Yr = (-1160)(-166) - (-264)(-499) = 60824 (x 1e-10) > 0: stable, weakly */
	tu_assert_near(lin.stability, 60824e-10, 1e-12);
	free(sm);
	free(sd);
}

/* RK4 of the reference, h = 0.01 s, with linear interpolation of the heading crossings */
struct ref_turn {
	double advance, transfer, tactical, steady_d;
};

static void reference_turn(double ui, double duration, struct ref_turn *o)
{
	double x[7] = {0}, h = 0.01, prev[7];
	int have90 = 0, have180 = 0;
	const int nsteps = (int)(duration / h + 0.5);
	for (int s = 0; s < nsteps; s++) {
		double k1[7], k2[7], k3[7], k4[7], y[7];
		memcpy(prev, x, sizeof x);
		mariner_ref(x, ui, k1);
		for (int i = 0; i < 7; i++)
			y[i] = x[i] + 0.5 * h * k1[i];
		mariner_ref(y, ui, k2);
		for (int i = 0; i < 7; i++)
			y[i] = x[i] + 0.5 * h * k2[i];
		mariner_ref(y, ui, k3);
		for (int i = 0; i < 7; i++)
			y[i] = x[i] + h * k3[i];
		mariner_ref(y, ui, k4);
		for (int i = 0; i < 7; i++)
			x[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
		double c = fabs(x[5]), p = fabs(prev[5]);
		if (!have90 && c >= M_PI / 2) {
			double f = (M_PI / 2 - p) / (c - p);
			o->advance = prev[3] + f * (x[3] - prev[3]);
			o->transfer = fabs(prev[4] + f * (x[4] - prev[4]));
			have90 = 1;
		}
		if (!have180 && c >= M_PI) {
			double f = (M_PI - p) / (c - p);
			o->tactical = fabs(prev[4] + f * (x[4] - prev[4]));
			have180 = 1;
		}
	}
	double U = hypot(U0_M + x[0], x[1]);
	o->steady_d = 2.0 * U / fabs(x[2]);
}

static void test_turning_circle_reproduced(void **state)
{
	(void)state;
	struct ship_def *sd = mariner();
	for (int side = -1; side <= 1; side += 2) {
		struct ref_turn ref;
		reference_turn(side * 35.0 * M_PI / 180.0, 1200.0, &ref);
		/* mariner.m starts from rest in the rudder with u = v = r = 0: no trim */
		struct world_config *cfg = calloc(1, sizeof *cfg);
		cfg->nships = 1;
		cfg->t_end = 1200.0;
		cfg->dt_out = 1.0;
		cfg->trim = 0;
		cfg->ship[0].def = *sd;
		cfg->ship[0].u0 = U0_M;
		cfg->ship[0].law = &ctl_turn_law;
		ctl_def_init(&cfg->ship[0].ctl.def, &ctl_turn_law);
		tu_set(&cfg->ship[0], "rudder", side * 35.0 * AB_DEG);
		ctl_failures_none(&cfg->ship[0].fail);
		ab_error e;
		world *w = world_create(cfg, &e);
		if (!w)
			fail_msg("%s", e.msg);
		trace *tr = trace_create();
		assert_int_equal(world_run(w, trace_recorder(tr), &e), AB_OK);
		struct imo_track track = {trace_samples(tr), trace_nsamples(tr), 0};
		struct imo_turning t;
		imo_turning_measures(&track, trace_events(tr), trace_nevents(tr), sd->p.lpp, side * 35.0 * AB_DEG, &t);
		/* RK4 at 0.01 s and CVODES at rtol 1e-8 are both far below 1e-5 relative on a
		 * 1200 s run; the inertia primes differ by < 1e-6 (see above) */
		if (fabs(t.advance / ref.advance - 1) > 1e-5 || fabs(t.transfer / ref.transfer - 1) > 1e-5 ||
		    fabs(t.tactical_diameter / ref.tactical - 1) > 1e-5 || fabs(t.steady_diameter / ref.steady_d - 1) > 1e-5)
			fail_msg("side %d: advance %.4f/%.4f transfer %.4f/%.4f TD %.4f/%.4f SD %.4f/%.4f", side, t.advance,
			         ref.advance, t.transfer, ref.transfer, t.tactical_diameter, ref.tactical, t.steady_diameter,
			         ref.steady_d);
		trace_destroy(tr);
		world_destroy(w);
		free(cfg);
	}
	free(sd);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_derivatives_match_reference),
		cmocka_unit_test(test_hand_computed_force),
		cmocka_unit_test(test_linear_stability),
		cmocka_unit_test(test_turning_circle_reproduced),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
