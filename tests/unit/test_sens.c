/*
 * test_sens.c - the forward sensitivities: the world's (sim/world.c,
 * world_set_sensitivities) against central differences of whole runs on the smooth
 * overtaking (ship A's PD kp and kd, no failure), the state at the end and metrics taken
 * from the perturbed samples, misuse refused; the gains study's (study.gradient:
 * sensitivities) against differences of its evaluations, the studies it cannot serve
 * refused with their reason, and Ipopt reaching the optimum it reaches on differences.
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

#include "opt/backend_ipopt.h"
#include "opt/run.h"
#include "opt/study.h"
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

/* ---- the gains study ------------------------------------------------------------------------ */

static const char *const gains_vary =
	"study.vary=[{path: ships.A.controller.kp, from: 1, to: 20}, {path: ships.A.controller.kd, from: 5 s, to: 200 s}]";

/* overtaking.yaml with the sets, its gains study on Ipopt by gradient method `gradient`. */
static study *gains_study(const char *gradient, const char *extra, struct scenario *sc, ab_error *e)
{
	struct shipfile_set set[3];
	char buf[3][256];
	const char *text[3] = {gains_vary, "study.backend=ipopt", extra};
	size_t n = extra ? 3 : 2;
	for (size_t i = 0; i < n; i++) {
		snprintf(buf[i], sizeof buf[i], "%s", text[i]);
		char *eq = strchr(buf[i], '=');
		*eq = '\0';
		set[i].path = buf[i];
		set[i].value = eq + 1;
	}
	if (scenario_load(tu_src("scenarios/library/overtaking.yaml"), set, n, sc, e))
		fail_msg("%s", e->msg);
	ab_strlcpy(sc->study.gradient, gradient, sizeof sc->study.gradient);
	return study_create(sc, "gains", &backend_ipopt, e);
}

/* f and g of the study at x (its smooth constraints, as the back-end sees them). */
static void f_g(study *st, const double *x, double *f, double *g)
{
	ab_error e;
	if (study_evaluate(st, x, f, g, NULL, NULL, &e))
		fail_msg("%s", e.msg);
}

/* At the scenario's gains, the sensitivity gradient of the objective and of every
 * constraint against central differences of whole evaluations. */
static void test_study_gradient(void **state)
{
	(void)state;
	struct scenario *sc = calloc(1, sizeof *sc);
	ab_error e;
	study *st = gains_study("sensitivities", NULL, sc, &e);
	if (!st)
		fail_msg("%s", e.msg);
	assert_string_equal(study_result(st)->gradient, "sensitivities");
	run_tables *tab = run_tables_create(sc, &e);
	assert_non_null(tab);
	study_set_table(st, tab);
	size_t m = study_result(st)->m;
	double x[2] = {sc->ships[0].ctl.kp, sc->ships[0].ctl.kd}, df[2], dg[2 * STUDY_MAX_CONSTRAINTS];
	double t0 = now();
	assert_int_equal(study_gradient(st, x, df, dg, &e), AB_OK);
	double wall_s = now() - t0;
	/* the differences: Richardson's extrapolation of central differences at steps h and
	 * h/2, (4 D(h/2) - D(h)) / 3, truncation O(h^4), h = 1e-2 x. A study runs at rtol 1e-7
	 * (no key changes it), and its objective is flat here (df/dkp = 2.5e-6 against f =
	 * 1e-3): the whole runs' integration noise makes D(h) and D(h/2) differ by 1.1 %, and
	 * d(ks clearance)/dkd of these differences is 1.2e-4 off the same derivative by
	 * differences at rtol 1e-10 (test_against_differences), which the sensitivities match
	 * to 2e-7. So the 1e-4 is checked there, on the runs' metrics; here the
	 * wiring is checked to 1e-2, the noise measured (the largest difference seen: 4e-3) */
	for (int j = 0; j < 2; j++) {
		double d[2][1 + STUDY_MAX_CONSTRAINTS];
		for (int r = 0; r < 2; r++) {
			double h = 1e-2 * x[j] / (r ? 2.0 : 1.0), xp[2] = {x[0], x[1]}, xm[2] = {x[0], x[1]};
			xp[j] += h;
			xm[j] -= h;
			double fp, fm, gp[STUDY_MAX_CONSTRAINTS], gm[STUDY_MAX_CONSTRAINTS];
			f_g(st, xp, &fp, gp);
			f_g(st, xm, &fm, gm);
			d[r][0] = (fp - fm) / (2.0 * h);
			for (size_t i = 0; i < m; i++)
				d[r][1 + i] = (gp[i] - gm[i]) / (2.0 * h);
		}
		double want = (4.0 * d[1][0] - d[0][0]) / 3.0;
		printf("# D(h) %.9g, D(h/2) %.9g\n", d[0][0], d[1][0]);
		printf("# d f / d x%d: sensitivities %.9g, differences %.9g\n", j, df[j], want);
		tu_assert_rel(df[j], want, 1e-2);
		for (size_t i = 0; i < m; i++) {
			want = (4.0 * d[1][1 + i] - d[0][1 + i]) / 3.0;
			printf("# d g%zu / d x%d: sensitivities %.9g, differences %.9g\n", i, j, dg[i * 2 + j], want);
			tu_assert_rel(dg[i * 2 + j], want, 1e-2);
		}
	}
	study_destroy(st);
	/* the same gradient by the study's own differences, for the cost */
	st = gains_study("differences", NULL, sc, &e);
	study_set_table(st, tab);
	t0 = now();
	assert_int_equal(study_gradient(st, x, df, dg, &e), AB_OK);
	printf("# one study gradient: sensitivities %.3f s, differences %.3f s\n", wall_s, now() - t0);
	study_destroy(st);
	run_tables_destroy(tab);
	free(sc);
}

/* Studies the sensitivities cannot serve are refused with the reason. */
static void test_study_refusals(void **state)
{
	(void)state;
	struct scenario *sc = calloc(1, sizeof *sc);
	ab_error e;
	/* a failure window: not a smooth path */
	assert_null(gains_study("sensitivities",
	                        "study.failures=[{ship: A, kind: rudder_jam, from: 100 s, to: 200 s}]", sc, &e));
	assert_non_null(strstr(e.msg, "failure windows has no smooth path"));
	/* a design variable the right-hand side does not read: a start */
	assert_null(gains_study("sensitivities",
	                        "study.vary=[{path: ships.B.initial.y, from: -80 m, to: -50 m}]", sc, &e));
	assert_non_null(strstr(e.msg, "only control-law gains"));
	/* a law that switches at roots of the state: the UNREP's phases */
	struct scenario *u = calloc(1, sizeof *u);
	if (scenario_load(tu_src("scenarios/library/unrep-calm.yaml"), NULL, 0, u, &e))
		fail_msg("%s", e.msg);
	ab_strlcpy(u->study.gradient, "sensitivities", sizeof u->study.gradient);
	ab_strlcpy(u->study.backend, "ipopt", sizeof u->study.backend);
	assert_null(study_create(u, "gains", &backend_ipopt, &e));
	assert_non_null(strstr(e.msg, "other than pd switches"));
	/* a study of event times */
	assert_null(study_create(u, "disengage", &backend_ipopt, &e));
	assert_non_null(strstr(e.msg, "only the gains study"));
	free(u);
	free(sc);
}

/* Ipopt on the sensitivities reaches the optimum it reaches on differences. */
static void test_ipopt_converges(void **state)
{
	(void)state;
	double xs[2][2], fs[2];
	for (int k = 0; k < 2; k++) {
		struct scenario *sc = calloc(1, sizeof *sc);
		ab_error e;
		study *st = gains_study(k ? "sensitivities" : "differences", NULL, sc, &e);
		if (!st)
			fail_msg("%s", e.msg);
		if (study_run(st, &e))
			fail_msg("%s", e.msg);
		const struct study_result *r = study_result(st);
		assert_int_equal(r->status, STUDY_CONVERGED);
		assert_string_equal(r->gradient, k ? "sensitivities" : "differences");
		fs[k] = r->f;
		xs[k][0] = r->x[0];
		xs[k][1] = r->x[1];
		printf("# ipopt on %s: f %.9g at kp %.6g, kd %.6g s; %d evaluations, %.2f s\n", r->gradient, r->f, r->x[0],
		       r->x[1], r->evals, r->wall);
		study_destroy(st);
		free(sc);
	}
	/* test_study's tolerances for two searches of the same valley (gains_nlopt_and_ipopt_agree):
	 * 1 % in the objective, 30 % in the gains */
	tu_assert_rel(fs[1], fs[0], 1e-2);
	tu_assert_rel(xs[1][0], xs[0][0], 0.3);
	tu_assert_rel(xs[1][1], xs[0][1], 0.3);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_against_differences),
		cmocka_unit_test(test_misuse),
		cmocka_unit_test(test_study_gradient),
		cmocka_unit_test(test_study_refusals),
		cmocka_unit_test(test_ipopt_converges),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
