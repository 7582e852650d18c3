/*
 * test_sens.c - the world's forward sensitivities (sim/world.c, world_set_sensitivities)
 * against central differences of whole runs on the smooth overtaking (ship A's PD kp and
 * kd, no failure): the state at the end, and metrics taken from the perturbed samples;
 * misuse is refused.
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
#include <time.h>

#include "opt/run.h"
#include "scenarios/scenario.h"
#include "sim/metrics.h"
#include "sim/world.h"
#include "tests/testutil.h"

#define NPAR 2

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Byte offsets of ship 0's kp and kd in struct world_config. */
static size_t gain_offset(int which)
{
	return offsetof(struct world_config, ship) +
	       (which ? offsetof(struct world_ship_cfg, ctl.def.kd) : offsetof(struct world_ship_cfg, ctl.def.kp));
}

static double *gain(struct world_config *cfg, int which)
{
	return (double *)(void *)((unsigned char *)cfg + gain_offset(which));
}

struct fixture {
	struct scenario sc;
	struct world_config cfg;
	struct metrics_config mc;
};

static struct fixture *overtaking(void)
{
	struct fixture *f = calloc(1, sizeof *f);
	ab_error e;
	if (scenario_load(tu_src("scenarios/library/overtaking.yaml"), NULL, 0, &f->sc, &e))
		fail_msg("%s", e.msg);
	assert_int_equal(run_world_config(&f->sc, &f->cfg, &e), AB_OK);
	f->cfg.table = world_table_create(&f->cfg, &e);
	assert_non_null(f->cfg.table);
	run_metrics_config(&f->sc, &f->mc);
	return f;
}

static void fixture_free(struct fixture *f)
{
	nt_table_destroy((nt_table *)(uintptr_t)f->cfg.table);
	free(f);
}

/* The metrics compared: smooth functions of the samples on this path. */
#define NMET 5
static void pick(const struct metrics *m, double *v)
{
	v[0] = m->ks_clearance;
	v[1] = m->ship[0].ms_heading_error;
	v[2] = m->ship[0].ms_rudder_rate;
	v[3] = m->cpa;
	v[4] = m->ship[0].peak_y;
}

/* A plain run of cfg at relative tolerance rtol: its metrics and the state at the end. */
static void plain(const struct fixture *f, const struct world_config *cfg, double rtol, double *met, double *y,
                  int *nx)
{
	struct world_config c = *cfg;
	c.rtol = rtol;
	ab_error e;
	world *w = world_create(&c, &e);
	assert_non_null(w);
	struct metrics_acc acc;
	metrics_begin(&acc, &f->mc);
	struct world_recorder rec = metrics_recorder(&acc);
	assert_int_equal(world_run(w, &rec, &e), AB_OK);
	struct metrics m;
	metrics_end(&acc, &m);
	pick(&m, met);
	*nx = world_nstates(w);
	for (int i = 0; i < 2; i++)
		memcpy(y + i * SHIP_NX, world_state(w, i), SHIP_NX * sizeof y[0]);
	world_destroy(w);
}

static void test_against_differences(void **state)
{
	(void)state;
	struct fixture *f = overtaking();
	ab_error e;
	world *w = world_create(&f->cfg, &e);
	assert_non_null(w);
	struct world_sens sens;
	memset(&sens, 0, sizeof sens);
	sens.n = NPAR;
	struct metrics_acc acc[2][NPAR];
	for (int j = 0; j < NPAR; j++) {
		sens.off[j] = gain_offset(j);
		sens.h[j] = 1e-6 * *gain(&f->cfg, j);
		metrics_begin(&acc[0][j], &f->mc);
		metrics_begin(&acc[1][j], &f->mc);
		sens.plus[j] = metrics_recorder(&acc[0][j]);
		sens.minus[j] = metrics_recorder(&acc[1][j]);
	}
	assert_int_equal(world_set_sensitivities(w, &sens, &e), AB_OK);
	struct metrics_acc nominal;
	metrics_begin(&nominal, &f->mc);
	struct world_recorder rec = metrics_recorder(&nominal);
	long r0 = world_rhs_evals(w);
	double t0 = now();
	assert_int_equal(world_run(w, &rec, &e), AB_OK);
	long nrhs = world_rhs_evals(w) - r0;
	double wall = now() - t0;
	/* the cost of one gradient by each method, for docs/studies.md: one run with the
	 * sensitivities against 2 NPAR plain runs at the same tolerance */
	long nrhs_fd = 0;
	double wall_fd = now();
	for (int k = 0; k < 2 * NPAR; k++) {
		world *v = world_create(&f->cfg, &e);
		assert_non_null(v);
		struct metrics_acc a;
		metrics_begin(&a, &f->mc);
		struct world_recorder r = metrics_recorder(&a);
		assert_int_equal(world_run(v, &r, &e), AB_OK);
		nrhs_fd += world_rhs_evals(v);
		world_destroy(v);
	}
	wall_fd = now() - wall_fd;
	printf("# one gradient in %d gains: sensitivities %ld right-hand sides %.3f s; central differences %ld, %.3f s\n",
	       NPAR, nrhs, wall, nrhs_fd, wall_fd);
	int nx = world_nstates(w);
	double *s = calloc((size_t)nx, sizeof *s);
	for (int j = 0; j < NPAR; j++) {
		world_sensitivity(w, j, s);
		struct metrics mp, mm;
		metrics_end(&acc[0][j], &mp);
		metrics_end(&acc[1][j], &mm);
		double vp[NMET], vm[NMET], dm[NMET];
		pick(&mp, vp);
		pick(&mm, vm);
		for (int k = 0; k < NMET; k++)
			dm[k] = (vp[k] - vm[k]) / (2.0 * sens.h[j]);
		struct world_config c = f->cfg;
		double p0 = *gain(&c, j), dp = 1e-3 * p0;
		double mp2[NMET], mm2[NMET], yp[2 * SHIP_NX], ym[2 * SHIP_NX];
		int n2;
		*gain(&c, j) = p0 + dp;
		plain(f, &c, 1e-10, mp2, yp, &n2);
		*gain(&c, j) = p0 - dp;
		plain(f, &c, 1e-10, mm2, ym, &n2);
		/* 1e-4 relative: the figure. The differences are of runs at rtol 1e-10 with
		 * steps of 1e-3 p: integration noise ~1e-10/1e-3 = 1e-7 and truncation ~(1e-3)^2
		 * relative, so what is left is the sensitivities' own error (rtol 1e-7, the DQ
		 * right-hand side); measured: at most 4e-5 */
		double dd = 0.0, nn = 0.0; /* the positions of both ships, as one vector */
		for (int i = 0; i < 2; i++)
			for (int k = SX_X; k <= SX_Y; k++) {
				int q = i * SHIP_NX + k;
				double fd = (yp[q] - ym[q]) / (2.0 * dp);
				dd += (s[q] - fd) * (s[q] - fd);
				nn += fd * fd;
			}
		tu_assert_near(sqrt(dd), 0.0, 1e-4 * sqrt(nn));
		for (int k = 0; k < NMET; k++)
			tu_assert_rel(dm[k], (mp2[k] - mm2[k]) / (2.0 * dp), 1e-4);
	}
	free(s);
	world_destroy(w);
	fixture_free(f);
}

/* Sensitivities are set up once, before the run, on parameters inside the configuration;
 * a world with them is not restored from a snapshot. */
static void test_misuse(void **state)
{
	(void)state;
	struct fixture *f = overtaking();
	ab_error e;
	struct world_sens sens;
	memset(&sens, 0, sizeof sens);
	sens.n = 1;
	sens.off[0] = gain_offset(0);
	sens.h[0] = 1e-6;
	world *w = world_create(&f->cfg, &e);
	struct world_sens bad = sens;
	bad.n = 0;
	assert_int_equal(world_set_sensitivities(w, &bad, &e), AB_EUSAGE);
	bad = sens;
	bad.off[0] = sizeof(struct world_config);
	assert_int_equal(world_set_sensitivities(w, &bad, &e), AB_EUSAGE);
	bad = sens;
	bad.h[0] = 0.0;
	assert_int_equal(world_set_sensitivities(w, &bad, &e), AB_EUSAGE);
	assert_int_equal(world_set_sensitivities(w, &sens, &e), AB_OK);
	assert_int_equal(world_set_sensitivities(w, &sens, &e), AB_EUSAGE); /* once */
	struct world_snapshot *snap = calloc(1, sizeof *snap);
	world_save(w, snap);
	assert_int_equal(world_restore(w, snap, &e), AB_EUSAGE);
	assert_non_null(strstr(e.msg, "snapshot holds none"));
	world_destroy(w);
	w = world_create(&f->cfg, &e);
	assert_int_equal(world_advance(w, 10.0, NULL, &e), AB_OK);
	assert_int_equal(world_set_sensitivities(w, &sens, &e), AB_EUSAGE); /* advanced */
	world_destroy(w);
	w = world_create(&f->cfg, &e);
	assert_int_equal(world_restore(w, snap, &e), AB_OK);
	assert_int_equal(world_set_sensitivities(w, &sens, &e), AB_EUSAGE); /* restored */
	world_destroy(w);
	free(snap);
	fixture_free(f);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_against_differences),
		cmocka_unit_test(test_misuse),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
