/*
 * test_ctl.c - the control laws' registry and shared parts: one conformance test over
 * every registered law (each runs a one-ship world without error, with finite orders and
 * the steering gear's limits respected), the angle wrap, and the propulsion curve the
 * speed loop feeds forward from.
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
#include "sim/ctl.h"
#include "sim/prop.h"
#include "sim/trace.h"
#include "sim/world.h"
#include "tests/testutil.h"

static void test_every_law(void **state)
{
	(void)state;
	struct ship_def *sd = tu_mariner("slender_body");
	int k = 0;
	for (; ctl_laws[k]; k++) {
		const struct ctl_law *law = ctl_laws[k];
		assert_non_null(law->name);
		assert_non_null(law->doc);
		assert_true(law->nx >= 0 && law->nx <= CTL_MAX_X && law->ng >= 0 && law->ng <= CTL_MAX_G);
		assert_true((law->ng == 0) == (law->roots == NULL) && (law->ng == 0) == (law->on_root == NULL));
		assert_ptr_equal(ctl_law_find(law->name), law);
		struct world_config *cfg = tu_one_ship(sd, law, sd->p.speed, 300.0);
		/* every law runs with a second ship beside it (the UNREP law needs one): the same
		 * ship on PD course keeping 200 m ahead and 60 m to starboard */
		cfg->nships = 2;
		cfg->ship[1] = cfg->ship[0];
		tu_law(&cfg->ship[1], &ctl_pd_law);
		cfg->ship[1].x0 = 200.0;
		cfg->ship[1].y0 = -60.0;
		cfg->ship[1].u0 = 0.8 * sd->p.speed;
		struct ctl_unrep *u = &cfg->ship[0].ctl.unrep;
		u->clearance = 35.0;
		u->decel_distance = 200.0;
		u->decel_speed = 0.2 * sd->p.speed;
		u->disengage_time = 200.0;
		u->end_time = 300.0;
		u->delta_u = 0.3 * sd->p.speed;
		u->cap = 1.4;
		u->breakaway_speed = 0.15 * sd->p.speed;
		u->breakaway_offset = 10 * AB_DEG;
		trace *tr = tu_world_run(cfg, NULL, NULL);
		const struct world_sample *s = trace_samples(tr);
		double prev = s[0].s[0].x[SX_DELTA];
		for (size_t i = 0; i < trace_nsamples(tr); i++) {
			const struct world_ship_sample *w = &s[i].s[0];
			assert_true(isfinite(w->o.delta) && isfinite(w->o.n));
			/* the gear's limits hold whatever the law orders (1e-12: round-off). The rate over
			 * a sample, where the gear can run at its limit for the whole second, within 1e-6
			 * rad: the samples are the integrator's interpolant within a step, and across the
			 * kinks where the gear starts or stops running at its limit (marked, not restarted:
			 * docs/theory/integration.md §3) it departs from the solution by up to 3.0e-7 rad
			 * here (measured, the UNREP law's rudder swinging at 282-287 s); 1e-6 rad is 6e-5
			 * deg, below any gear's resolution */
			assert_true(fabs(w->x[SX_DELTA]) <= sd->rudder.max_angle + 1e-12);
			if (i > 0)
				assert_true(fabs(w->x[SX_DELTA] - prev) <= sd->rudder.max_rate * 1.0 + 1e-6);
			prev = w->x[SX_DELTA];
		}
		trace_destroy(tr);
		free(cfg);
	}
	assert_true(k > 0); /* the table rules of every law: test_ctl_registry.c */
	assert_null(ctl_law_find("no such law"));
	free(sd);
}

static void test_ssa(void **state)
{
	(void)state;
	tu_assert_near(ctl_ssa(0.0), 0.0, 1e-15);
	tu_assert_near(ctl_ssa(3 * M_PI / 2), -M_PI / 2, 1e-12);
	tu_assert_near(ctl_ssa(-3 * M_PI / 2), M_PI / 2, 1e-12);
	tu_assert_near(ctl_ssa(M_PI), -M_PI, 1e-12);
	tu_assert_near(ctl_ssa(7 * 2 * M_PI + 0.1), 0.1, 1e-12);
}

static void test_speed_at_rpm(void **state)
{
	(void)state;
	struct ship_def *sd = tu_mariner("slender_body");
	struct ship_model *m = calloc(1, sizeof *m);
	ab_error e;
	assert_int_equal(ship_model_init(m, sd, &e), AB_OK);
	/* the shaft speed of the steady 8 kn course, then the speed at which thrust balances
	 * resistance at that shaft speed, found independently by bisection */
	double n = ship_steady_rpm(m, 8 * AB_KNOT);
	struct hf_drive d;
	hf_drive_init(&d, sd);
	double lo = 1.0, hi = 12.0;
	for (int it = 0; it < 80; it++) {
		double u = 0.5 * (lo + hi);
		double x = (1 - d.t) * hf_drive_thrust(&d, u, n, NULL) - resist_total(&d.res, u);
		if (x > 0)
			lo = u;
		else
			hi = u;
	}
	/* the propulsion curve is PCHIP through 16 trimmed points: interpolation error, not
	 * physics, between them; 2e-4 of the speed */
	tu_assert_rel(0.5 * (lo + hi), 8 * AB_KNOT, 2e-4);
	/* rpm rises with speed */
	assert_true(ship_steady_rpm(m, 12 * AB_KNOT) > n);
	free(m);
	free(sd);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_every_law),
		cmocka_unit_test(test_ssa),
		cmocka_unit_test(test_speed_at_rpm),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
