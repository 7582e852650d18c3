/*
 * test_run.c - one scenario run (opt/run.c): the scenario turned into a world (laws
 * chosen by controller type; starts, settings and failures copied), the metrics'
 * configuration, a full run of the library's overtaking scenario, reuse of a prebuilt
 * interaction table, and the two ways a run fails: ships overlapping at the start
 * (refused by world_create) and an integrator that gives up (the samples up to it kept
 * and judged).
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
#include "sim/hull.h"
#include "tests/testutil.h"

static struct scenario *load(const char *rel, const struct shipfile_set *sets, size_t nsets)
{
	struct scenario *sc = calloc(1, sizeof *sc);
	ab_error e;
	if (scenario_load(tu_src(rel), sets, nsets, sc, &e))
		fail_msg("%s: %s", rel, e.msg);
	return sc;
}

static void test_world_config(void **state)
{
	(void)state;
	struct scenario *sc = load("scenarios/library/overtaking-rudder-failure.yaml", NULL, 0);
	struct world_config *cfg = calloc(1, sizeof *cfg);
	ab_error e;
	assert_int_equal(run_world_config(sc, cfg, &e), AB_OK);
	assert_int_equal(cfg->nships, 2);
	assert_true(cfg->t_end == sc->duration && cfg->t_end == 2000.0);
	assert_true(cfg->dt_out == sc->out.dt && cfg->trim == 1 && cfg->stop_at_contact == 1);
	assert_int_equal(cfg->interaction, 2); /* enabled, with the surge force (its default) */
	assert_true(isnan(cfg->depth) && cfg->table == NULL);
	for (int i = 0; i < 2; i++) {
		const struct scenario_ship *s = &sc->ships[i];
		const struct world_ship_cfg *w = &cfg->ship[i];
		assert_true(w->x0 == s->init.x && w->y0 == s->init.y && w->psi0 == s->init.heading && w->u0 == s->init.speed);
		assert_ptr_equal(w->law, &ctl_pd_law);
		assert_memory_equal(&w->ctl.def, &s->ctl, sizeof s->ctl);
		assert_memory_equal(&w->ctl.unrep, &sc->unrep, sizeof sc->unrep);
		assert_memory_equal(&w->fail, &s->fail, sizeof s->fail);
		assert_memory_equal(&w->def, &s->ship, sizeof s->ship);
	}
	/* the values themselves, from the file (exact: 10.5 kn and 57.77 m are what the
	 * loader converted, compared with the same conversion) */
	assert_true(cfg->ship[1].x0 == 1200.0 && cfg->ship[1].y0 == -57.77);
	assert_true(cfg->ship[0].u0 == 10.5 * (1852.0 / 3600.0));
	assert_true(cfg->ship[0].fail.rudder_jam_time == 500.0 && isnan(cfg->ship[1].fail.rudder_jam_time));
	assert_true(isnan(cfg->ship[0].fail.engine_loss_time));

	/* every registered law by its name, and an unknown name refused */
	size_t nlaws = 0;
	while (ctl_laws[nlaws])
		nlaws++;
	for (size_t k = 0; k < nlaws; k++) {
		ab_strlcpy(sc->ships[0].ctl.law, ctl_laws[k]->name, sizeof sc->ships[0].ctl.law);
		ab_strlcpy(sc->ships[1].ctl.law, ctl_laws[(k + 1) % nlaws]->name, sizeof sc->ships[1].ctl.law);
		assert_int_equal(run_world_config(sc, cfg, &e), AB_OK);
		assert_ptr_equal(cfg->ship[0].law, ctl_laws[k]);
		assert_ptr_equal(cfg->ship[1].law, ctl_laws[(k + 1) % nlaws]);
		assert_string_equal(cfg->ship[0].ctl.def.law, ctl_laws[k]->name);
	}
	ab_strlcpy(sc->ships[0].ctl.law, "no-such-law", sizeof sc->ships[0].ctl.law);
	assert_int_equal(run_world_config(sc, cfg, &e), AB_EINPUT);
	assert_non_null(strstr(e.msg, "no-such-law"));
	ab_strlcpy(sc->ships[0].ctl.law, "pd", sizeof sc->ships[0].ctl.law);
	/* the interaction switches */
	sc->inter.surge = 0;
	assert_int_equal(run_world_config(sc, cfg, &e), AB_OK);
	assert_int_equal(cfg->interaction, 1);
	sc->inter.enabled = 0;
	assert_int_equal(run_world_config(sc, cfg, &e), AB_OK);
	assert_int_equal(cfg->interaction, 0);
	/* no ships, or too many */
	sc->nships = 0;
	assert_int_equal(run_world_config(sc, cfg, &e), AB_EINPUT);
	sc->nships = WORLD_MAX_SHIPS + 1;
	assert_int_equal(run_world_config(sc, cfg, &e), AB_EINPUT);
	free(cfg);
	free(sc);
}

static void test_metrics_config(void **state)
{
	(void)state;
	struct scenario *sc = load("scenarios/library/overtaking.yaml", NULL, 0);
	struct metrics_config mc;
	run_metrics_config(sc, &mc);
	assert_int_equal(mc.nships, 2);
	assert_int_equal(mc.role[0], METRICS_OVERTAKING);
	assert_int_equal(mc.role[1], METRICS_OVERTAKEN);
	assert_string_equal(mc.id[0], "A");
	assert_string_equal(mc.id[1], "B");
	for (int i = 0; i < 2; i++) {
		assert_true(mc.max_angle[i] == sc->ships[i].ship.rudder.max_angle);
		assert_true(mc.lpp[i] == sc->ships[i].ship.p.lpp && mc.beam[i] == sc->ships[i].ship.p.beam);
	}
	/* B is the 1.4-scaled MARINER: 1.4 times the length (1e-9 m: the scaling's product) */
	assert_true(fabs(mc.lpp[1] - 1.4 * mc.lpp[0]) < 1e-9);
	assert_true(isnan(mc.unrep_clearance));
	free(sc);
	sc = load("scenarios/library/unrep-calm.yaml", NULL, 0);
	run_metrics_config(sc, &mc);
	assert_int_equal(mc.role[0], METRICS_APPROACH);
	assert_int_equal(mc.role[1], METRICS_GUIDE);
	assert_true(mc.unrep_clearance == 40.0);
	free(sc);
}

static void test_overtaking_run(void **state)
{
	(void)state;
	struct scenario *sc = load("scenarios/library/overtaking.yaml", NULL, 0);
	trace *tr = trace_create();
	struct metrics m;
	long rhs = 0;
	ab_error e;
	ab_status s = run_scenario(sc, NULL, tr, &m, &rhs, &e);
	if (s != AB_OK)
		fail_msg("%s: %s", ab_status_name(s), e.msg);
	assert_false(m.contact);
	/* every sample from 0 to the duration at dt, both ends included */
	size_t want = (size_t)(sc->duration / sc->out.dt) + 1;
	assert_int_equal(trace_nsamples(tr), want);
	const struct world_sample *smp = trace_samples(tr);
	assert_true(smp[0].t == 0.0 && smp[want - 1].t == sc->duration);
	assert_true(m.duration == sc->duration && rhs > 0);
	/* the metrics are those of the trace */
	assert_true(isfinite(m.min_clearance) && m.min_clearance > 0);
	assert_non_null(strstr(m.colreg, "A overtakes B"));
	trace_destroy(tr);
	free(sc);
}

static void test_prebuilt_table(void **state)
{
	(void)state;
	struct scenario *sc = load("scenarios/library/overtaking.yaml", NULL, 0);
	ab_error e;
	run_tables *t = run_tables_create(sc, &e);
	assert_non_null(t);
	assert_non_null(run_tables_nt(t));
	trace *own = trace_create(), *reused = trace_create();
	struct metrics m1, m2;
	assert_int_equal(run_scenario(sc, NULL, own, &m1, NULL, &e), AB_OK);
	assert_int_equal(run_scenario(sc, t, reused, &m2, NULL, &e), AB_OK);
	/* the same table, so the same numbers, bit for bit */
	assert_int_equal(trace_nsamples(own), trace_nsamples(reused));
	assert_memory_equal(trace_samples(own), trace_samples(reused), trace_nsamples(own) * sizeof(struct world_sample));
	assert_int_equal(trace_nevents(own), trace_nevents(reused));
	assert_true(m1.min_clearance == m2.min_clearance && m1.min_clearance_time == m2.min_clearance_time);
	/* the table is borrowed: still usable, freed by its owner */
	trace_destroy(reused);
	reused = trace_create();
	assert_int_equal(run_scenario(sc, t, reused, &m2, NULL, &e), AB_OK);
	assert_int_equal(trace_nsamples(reused), trace_nsamples(own));
	trace_destroy(own);
	trace_destroy(reused);
	run_tables_destroy(t);
	free(sc);
}

static void test_overlap_at_start(void **state)
{
	(void)state;
	/* B brought beside A, 10 m apart centre to centre: the hulls (beams 23.17 and
	 * 32.44 m) overlap */
	struct shipfile_set sets[] = {{"ships.B.initial.x", "0 m"}, {"ships.B.initial.y", "-10 m"}};
	struct scenario *sc = load("scenarios/library/overtaking.yaml", sets, 2);
	trace *tr = trace_create();
	struct metrics m;
	memset(&m, 0x55, sizeof m);
	ab_error e;
	ab_status s = run_scenario(sc, NULL, tr, &m, NULL, &e);
	assert_int_equal(s, AB_EINPUT);
	assert_int_equal(e.status, AB_EINPUT);
	/* named, with its depth: the half beams 11.585 and 16.22 m less the 10 m, 17.8 m
	 * (0.1 m: the convex outline polygons' widest points against the tabulated beams) */
	const char *p = strstr(e.msg, "overlap at the start by ");
	if (!p)
		fail_msg("message: %s", e.msg);
	double depth = atof(p + strlen("overlap at the start by "));
	double want = 0.5 * (sc->ships[0].ship.p.beam + sc->ships[1].ship.p.beam) - 10.0;
	if (fabs(depth - want) > 0.1)
		fail_msg("overlap of %.2f m named, %.2f m expected: %s", depth, want, e.msg);
	assert_int_equal(trace_nsamples(tr), 0);
	/* nothing was run: the metrics are those of no samples (run.h: the metrics of what
	 * was run either way) */
	assert_true(m.duration == 0.0 && !m.contact && isnan(m.min_clearance_time) && isnan(m.contact_time));
	trace_destroy(tr);
	free(sc);
}

static void test_integrator_failure(void **state)
{
	(void)state;
	/* A made violently unstable (sway and yaw "damping" of the wrong sign, a hundred
	 * times too large; tests/unit/test_world.c does the same to one ship): the integrator
	 * gives up. The derivative set's polynomial surge holds only its own speed, so it is
	 * written about A's 10.5 kn. */
	struct shipfile_set sets[] = {{"ships.A.model", "derivative"},
	                              {"ships.A.derivative.surge", "polynomial"},
	                              {"ships.A.derivative.u0", "10.5 kn"},
	                              {"ships.A.derivative.Yv", "116000"},
	                              {"ships.A.derivative.Nr", "16600"}};
	struct scenario *sc = load("scenarios/library/overtaking.yaml", sets, 5);
	trace *tr = trace_create();
	struct metrics m;
	memset(&m, 0x55, sizeof m);
	long rhs = 0;
	ab_error e;
	ab_status s = run_scenario(sc, NULL, tr, &m, &rhs, &e);
	if (s != AB_ENUM)
		fail_msg("%s: %s", ab_status_name(s), e.msg);
	assert_non_null(strstr(e.msg, "CVODES"));
	assert_true(rhs > 0);
	/* the samples up to the failure are kept, and judged */
	size_t n = trace_nsamples(tr);
	assert_true(n >= 2 && n < (size_t)(sc->duration / sc->out.dt) + 1);
	const struct world_sample *smp = trace_samples(tr);
	assert_true(m.duration == smp[n - 1].t && m.duration < sc->duration);
	assert_true(isfinite(m.min_clearance) && isfinite(m.cpa) && m.ship[0].max_rudder > 0);
	/* it failed because A spun up: its yaw rate at the last sample is far beyond a
	 * steering ship's (1 deg/s) */
	assert_true(fabs(smp[n - 1].s[0].x[SX_R]) > 1.0 * AB_DEG);
	trace_destroy(tr);
	free(sc);
}

/* The verdict: contact always; the least clearance with a safety block; the rudder
 * margin before a failure and the time to react where given; the first violated named. */
static void test_judge(void **state)
{
	(void)state;
	struct scenario *sc = load("scenarios/library/overtaking.yaml", NULL, 0);
	struct metrics m;
	memset(&m, 0, sizeof m);
	m.min_clearance = 12.0;
	m.min_clearance_time = 900.0;
	for (int k = 0; k < 2; k++) {
		m.after[k].time = m.after[k].time_to_limit = AB_NAN;
		m.ship[k].rudder_margin_normal = 0.5;
	}
	struct run_verdict v;
	run_judge(sc, &m, &v);
	assert_int_equal(v.n, 1); /* no safety block: contact only */
	assert_true(v.pass && v.failed == -1);
	assert_string_equal(v.lim[0].name, "contact");
	sc->safety.given = 1;
	sc->safety.min_clearance = 15.0;
	sc->safety.rudder_margin = 0.6;
	sc->safety.time_to_react = 60.0;
	m.after[1].time = 500.0;
	m.after[1].time_to_limit = 75.0;
	run_judge(sc, &m, &v);
	assert_int_equal(v.n, 4);
	assert_false(v.pass);
	assert_string_equal(v.lim[v.failed].name, "safety.min_clearance"); /* the first: 12 m < 15 m */
	assert_false(v.lim[2].pass); /* the rudder margin 50 % < 60 % */
	assert_true(v.lim[3].pass);  /* 75 s >= 60 s */
	tu_assert_near(v.lim[3].value, 75.0, 0.0);
	assert_non_null(strstr(v.lim[1].text, "least clearance 12.0 m"));
	m.contact = 1;
	m.contact_time = 950.0;
	run_judge(sc, &m, &v);
	assert_string_equal(v.lim[v.failed].name, "contact");
	free(sc);
}

struct taps {
	size_t samples, reactions;
};

static void tap_sample(void *ctx, const struct world_sample *s)
{
	(void)s;
	((struct taps *)ctx)->samples++;
}

static void tap_event(void *ctx, const struct world_event *e)
{
	((struct taps *)ctx)->reactions += strcmp(e->kind, "reaction") == 0;
}

/* With reactions: the main trace runs on one grid (no sample twice at the branch), the
 * tap sees what the trace gets, and the run without the reactions comes back in its own
 * trace, equal to the main one up to the branch. */
static void test_with_and_without_reactions(void **state)
{
	(void)state;
	struct shipfile_set sets[] = {{"duration", "2150 s"}};
	struct scenario *sc = load("scenarios/library/unrep-rudder-failure.yaml", sets, 1);
	trace *tr = trace_create(), *alone = trace_create();
	struct taps tp = {0, 0};
	struct world_recorder tap = {&tp, tap_sample, tap_event, 0};
	struct run_hooks hooks = {&tap, NULL, NULL, alone};
	struct run_result r;
	ab_error e;
	ab_status s = run_execute(sc, NULL, &hooks, tr, &r, &e);
	assert_true(s == AB_OK || s == AB_CONTACT);
	assert_true(r.has_without);
	tu_assert_near(r.t_branch, 2030.0, 0.0);
	const struct world_sample *a = trace_samples(tr), *b = trace_samples(alone);
	size_t n = trace_nsamples(tr);
	assert_int_equal(tp.samples, n);
	assert_int_equal(tp.reactions, 2);
	for (size_t i = 1; i < n; i++)
		assert_true(a[i].t > a[i - 1].t);
	for (size_t i = 0; i < n && a[i].t < 2030.0; i++)
		assert_memory_equal(&a[i], &b[i], sizeof a[i]); /* one run up to the branch */
	tu_assert_near(r.without.after[0].time, 2000.0, 1e-9);
	assert_true(isnan(r.without.after[0].reaction_time));
	assert_true(r.rhs_evals > 0);
	trace_destroy(tr);
	trace_destroy(alone);
	free(sc);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_world_config),
		cmocka_unit_test(test_metrics_config),
		cmocka_unit_test(test_overtaking_run),
		cmocka_unit_test(test_prebuilt_table),
		cmocka_unit_test(test_overlap_at_start),
		cmocka_unit_test(test_integrator_failure),
		cmocka_unit_test(test_judge),
		cmocka_unit_test(test_with_and_without_reactions),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
