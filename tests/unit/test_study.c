/*
 * test_study.c - the planning studies (opt/study.c and its kinds) against answers found
 * independently: the minimum safe clearance against a bisection over plain runs, the
 * worst failure instant's answer against plain runs around it, NLopt against Ipopt on
 * the gains study, reruns identical for any thread count, an infeasible study's least
 * violated point, budgets and stops, and every optimum re-run as a plain run with its
 * --set pairs.
 *
 * Test support (layer: tests). The scenarios are the library's, shortened where a case
 * allows it so that the sanitizer build stays within the CI budget.
 */
#include <math.h>
#include <omp.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "opt/backend_ipopt.h"
#include "opt/run.h"
#include "opt/study.h"
#include "reports/studyjson.h"
#include "tests/testutil.h"

/* ---- helpers -------------------------------------------------------------------------------- */

/* The library scenario rel with "PATH=VALUE" overrides, calloc'ed; fails the test when it
 * does not load. */
static struct scenario *load(const char *rel, const char *const *sets, size_t n)
{
	struct shipfile_set s[32];
	char buf[32][256];
	assert_true(n <= 32);
	for (size_t i = 0; i < n; i++) {
		snprintf(buf[i], sizeof buf[i], "%s", sets[i]);
		char *eq = strchr(buf[i], '=');
		assert_non_null(eq);
		*eq = '\0';
		s[i].path = buf[i];
		s[i].value = eq + 1;
	}
	struct scenario *sc = calloc(1, sizeof *sc);
	assert_non_null(sc);
	ab_error e;
	if (scenario_load(tu_src(rel), s, n, sc, &e) != AB_OK)
		fail_msg("%s: %s", rel, e.msg);
	return sc;
}

static study *make(const struct scenario *sc, const char *kind)
{
	ab_error e;
	study *st = study_create(sc, kind, &backend_ipopt, &e);
	if (!st)
		fail_msg("study_create: %s", e.msg);
	return st;
}

static void run_ok(study *st)
{
	ab_error e;
	ab_error_clear(&e);
	if (study_run(st, &e) != AB_OK)
		fail_msg("study_run: %s", e.msg);
	fprintf(stderr, "TIMING %s %s %d evals %.2f s\n", study_result(st)->kind, study_result(st)->backend, study_result(st)->evals, study_result(st)->wall);
}

/* The least clearance of a plain run of sc (the whole run, metrics streamed). */
static double plain_clearance(const struct scenario *sc, struct metrics *out)
{
	trace *tr = trace_create();
	struct metrics m;
	long rhs;
	ab_error e;
	ab_status s = run_scenario(sc, NULL, tr, &m, &rhs, &e);
	trace_destroy(tr);
	if (s < 0)
		fail_msg("plain run: %s", e.msg);
	if (out)
		*out = m;
	return m.min_clearance;
}

/* Case k of the study's result re-run as a plain run with the --set pairs the study
 * gives for it (applied to the scenario's file, as `abeam run` would): the run keeps the
 * study's limits (its verdict passes) and gives the clearance the study claims. */
static void rerun_case(const study *st, const char *rel, const char *const *user, size_t nuser, size_t k)
{
	const struct study_result *r = study_result(st);
	struct scenario *tmp = calloc(1, sizeof *tmp);
	char sets[EVAL_MAX_SETS][160];
	size_t nsets = 0;
	ab_error e;
	assert_non_null(tmp);
	if (study_case_scenario(st, k, tmp, sets, &nsets, &e) != AB_OK)
		fail_msg("study_case_scenario: %s", e.msg);
	const char *all[32];
	size_t n = 0;
	for (size_t i = 0; i < nuser; i++)
		all[n++] = user[i];
	for (size_t i = 0; i < nsets; i++)
		all[n++] = sets[i];
	struct scenario *sc = load(rel, all, n);
	trace *tr = trace_create();
	struct run_result rr;
	memset(&rr, 0, sizeof rr);
	ab_status s = run_execute(sc, NULL, NULL, tr, &rr, &e);
	assert_true(s >= 0);
	assert_true(rr.verdict.pass);
	const struct evaluate_case *c = &r->at.c[k];
	double got = c->kind == EVAL_WINDOW ? rr.m.after[c->ship].min_clearance : rr.m.min_clearance;
	/* the study's case was branched from a snapshot of the nominal run, the plain run goes
	 * from t = 0 with the failure at the same instant: world_advance in pieces and restored
	 * snapshots are bit-identical to one run (test_world.c), the failure instant's text
	 * (%.10g s) moves it by at most 5e-7 s; but the steps CVODES takes after the restart
	 * depend on the instant's last bits, a scatter test_evaluate.c measured at up to
	 * 1.1e-5 m (its BRANCH_TOL, 1e-4 m, is ten times that), grown through the swing after
	 * a hard over: 2.8e-5 m since the slender-body corrections, 15 micrometres with the
	 * approach ship's relative-track damping (kv); 0.1 mm allowed, a hundredth of the
	 * 0.011 m the bisection resolves (clearance_with_failure_window) */
	tu_assert_near(got, c->clearance, 1e-4);
	assert_true(got >= study_spec((study *)st)->margin - 1e-5);
	trace_destroy(tr);
	free(sc);
	free(tmp);
}

/* ---- clearance ------------------------------------------------------------------------------ */

/* The overtaking's minimum passing distance in the nominal case alone (`failures: []`)
 * against a bisection over plain runs of ships.B.initial.y written here. */
static void clearance_matches_plain_bisection(void **state)
{
	(void)state;
	const char *sets[] = {"study.failures=[]", "study.margin=10 m"};
	struct scenario *sc = load("scenarios/library/overtaking.yaml", sets, 2);
	study *st = make(sc, "clearance");
	run_ok(st);
	const struct study_result *r = study_result(st);
	assert_int_equal(r->status, STUDY_CONVERGED);
	assert_int_equal(r->n, 1);
	assert_string_equal(r->path[0], "ships.B.initial.y");
	assert_int_equal(r->at.ncases, 1);
	/* independent: B's start across the track by bisection between a start that is unsafe
	 * and one that is safe, each judged by its plain run's least clearance; the bracket is
	 * 3 m either side of the study's answer (more than its rounding step and tolerance
	 * below), and its two ends are checked by plain runs before the bisection trusts it */
	struct scenario *p = calloc(1, sizeof *p);
	assert_non_null(p);
	double near = r->x[0] + 3.0, far = r->x[0] - 3.0; /* m: B starts to starboard of A */
	*p = *sc;
	p->ships[1].init.y = near;
	assert_true(plain_clearance(p, NULL) < 10.0);
	p->ships[1].init.y = far;
	assert_true(plain_clearance(p, NULL) >= 10.0);
	while (fabs(far - near) > 0.01) {
		double mid = 0.5 * (near + far);
		p->ships[1].init.y = mid;
		if (plain_clearance(p, NULL) >= 10.0)
			far = mid;
		else
			near = mid;
	}
	/* the study stops at tol 1e-3 of its bracket and rounds to the next 0.01 m or 0.1 m that
	 * keeps the margin (design_snap, a thousandth of the range): its answer lies on the safe
	 * side of the limit, within one rounding step plus the bisection's width of it */
	double step = 0.1;
	assert_true(r->x[0] <= far + 0.01);
	assert_true(r->x[0] >= far - step - 0.01 - 1e-3 * 160.0);
	/* the binding case is the nominal run at the margin */
	assert_int_equal(r->c[r->binding].ecase, 0);
	assert_true(r->c[r->binding].g >= 0.0);
	const char *none[] = {NULL};
	rerun_case(st, "scenarios/library/overtaking.yaml", none, 0, 0);
	free(p);
	study_destroy(st);
	free(sc);
}

/* UNREP with the approach ship's rudder hard over toward the guide at any time of a
 * window: the answer keeps the margin at the worst instant (a plain run), and a separation
 * one resolution step less does not keep it at some instant of a grid of plain runs
 * around the worst (the study's answer is the least, not just a safe one). */
static const char *const unrep_sets[] = {"duration=1600 s", "study.tol=0.003", "study.margin=10 m",
                                         "study.vary=[{path: unrep.clearance, from: 50 m, to: 80 m}]",
                                         "study.failures=[{ship: A, kind: hard_over, from: 1350 s, to: 1450 s}]"};

static void clearance_with_failure_window(void **state)
{
	(void)state;
	struct scenario *sc = load("scenarios/library/unrep-rudder-failure.yaml", unrep_sets, 5);
	study *st = make(sc, "clearance");
	run_ok(st);
	const struct study_result *r = study_result(st);
	assert_int_equal(r->status, STUDY_CONVERGED);
	assert_int_equal(r->at.ncases, 2);
	const struct evaluate_case *w = &r->at.c[1];
	assert_int_equal(w->kind, EVAL_WINDOW);
	assert_int_equal(r->c[r->binding].ecase, 1); /* the failure binds, not the nominal run */
	assert_true(w->t_worst >= 1350.0 && w->t_worst <= 1450.0);
	rerun_case(st, "scenarios/library/unrep-rudder-failure.yaml", unrep_sets, 2, 0);
	rerun_case(st, "scenarios/library/unrep-rudder-failure.yaml", unrep_sets, 2, 1);
	/* a separation 0.1 m less loses the margin at some instant within 20 s of the worst, 2 s
	 * apart (the worst instant is found to window_tol = 2 s, and t_worst itself is among
	 * them): the bisection's bracket is 3.75 m wide (the curve's grid over 50-80 m) and stops
	 * at tol 3e-3 of it, 0.011 m, the rounding up adds at most 1 mm (design_snap: a thousandth
	 * of the 3.75 m), so 0.1 m is nine times what the answer may lie above the limit */
	struct scenario *p = calloc(1, sizeof *p);
	assert_non_null(p);
	double least = INFINITY;
	for (double t = w->t_worst - 20.0; t <= w->t_worst + 20.0; t += 2.0) {
		*p = *study_scenario(st);
		p->unrep.clearance = r->x[0] - 0.1;
		p->ships[0].fail.hard_over_time = t;
		p->ships[0].fail.hard_over_side = CTL_SIDE_TOWARD;
		struct metrics m;
		plain_clearance(p, &m);
		least = fmin(least, m.after[0].min_clearance);
	}
	assert_true(least < 10.0);
	/* the margin curve: sorted, its least clearance growing with the separation past the
	 * limit (the search's points among the grid's) */
	assert_true(r->ncurve >= 9);
	for (size_t i = 1; i < r->ncurve; i++)
		assert_true(r->curve_x[i] > r->curve_x[i - 1]);
	assert_true(isfinite(r->recommended));
	assert_true(r->recommended > r->x[0]);
	free(p);
	study_destroy(st);
	free(sc);
}

/* No separation in the bounds keeps a 40 m margin in the overtaking: infeasible, and the
 * point given is the least violated (the widest separation). */
static void infeasible_gives_least_violated(void **state)
{
	(void)state;
	const char *sets[] = {"study.failures=[]", "study.margin=60 m",
	                      "study.vary=[{path: ships.B.initial.y, from: -40 m, to: -70 m}]"};
	struct scenario *sc = load("scenarios/library/overtaking.yaml", sets, 3);
	study *st = make(sc, "clearance");
	run_ok(st);
	const struct study_result *r = study_result(st);
	assert_int_equal(r->status, STUDY_INFEASIBLE);
	/* 60 m cannot be kept: B's start at -70 m leaves 42 m hull to hull before the passage
	 * draws them together. The least clearance grows with the separation (margin curve): the
	 * least violated point is the far bound, -70 m, as design_snap leaves it */
	tu_assert_near(r->x[0], -70.0, 1e-9);
	assert_true(r->c[r->binding].g < 0.0);
	study_destroy(st);
	free(sc);
}

/* ---- gains ---------------------------------------------------------------------------------- */

/* Ship A's kp and kd on the overtaking (B's autopilot as it is): COBYLA and Ipopt (central
 * differences) reach the same objective. */
static const char *const gains_sets[] = {
	"study.vary=[{path: ships.A.controller.kp, from: 1, to: 20}, {path: ships.A.controller.kd, from: 5 s, to: 200 s}]"};

static double gains_with(const char *backend, double *x)
{
	char b[64];
	snprintf(b, sizeof b, "study.backend=%s", backend);
	const char *sets[] = {gains_sets[0], b};
	struct scenario *sc = load("scenarios/library/overtaking.yaml", sets, 2);
	study *st = make(sc, "gains");
	run_ok(st);
	const struct study_result *r = study_result(st);
	assert_int_equal(r->status, STUDY_CONVERGED);
	x[0] = r->x[0];
	x[1] = r->x[1];
	double f = r->f;
	/* the tuned loop's linear margins and its step test come with it */
	assert_int_equal(r->nautopilot, 1);
	assert_true(r->autopilot[0].margins.stable);
	assert_true(r->autopilot[0].margins.phase_margin > 0.0);
	assert_true(isfinite(r->autopilot[0].step.overshoot_pct));
	const char *none[] = {NULL};
	rerun_case(st, "scenarios/library/overtaking.yaml", none, 0, 0);
	study_destroy(st);
	free(sc);
	return f;
}

static void gains_nlopt_and_ipopt_agree(void **state)
{
	(void)state;
	double xc[2], xi[2];
	double fc = gains_with("cobyla", xc), fi = gains_with("ipopt", xi);
	/* the objective is flat about its minimum: in the full four-gain study of docs/studies.md
	 * §3 the two back-ends' optima differ by 10-15 % in the gains and 0.1 % in the objective;
	 * both stop at tol 1e-3 of the design, and the optima are rounded to a thousandth of the
	 * range (design_snap). 1 % in the objective is ten times that measured difference; the
	 * gains within 30 %, a loose statement that both found the same valley */
	tu_assert_rel(fi, fc, 1e-2);
	tu_assert_rel(xi[0], xc[0], 0.3);
	tu_assert_rel(xi[1], xc[1], 0.3);
}

/* ---- determinism, budgets, stops ------------------------------------------------------------ */

static char *json_of(const study *st, const struct scenario *sc)
{
	char *buf = NULL;
	size_t len = 0;
	FILE *f = open_memstream(&buf, &len);
	assert_non_null(f);
	size_t nh;
	const struct study_eval *h = study_history(st, &nh);
	const struct study_result *r = study_result(st);
	const char *ids[2] = {sc->ships[0].id, sc->ships[1].id};
	struct studyjson sj = {r, study_status_name(r->status), study_design(st), study_spec((study *)st), h, nh,
	                       "overtaking.yaml", sc->name, ids, NULL, 0, NULL, 0};
	studyjson_write(f, &sj);
	fclose(f);
	return buf;
}

/* The window study with one thread and with two: the same history and the same
 * study.json bytes (the failure instants run in parallel; their results must not depend
 * on who ran them). */
static void reruns_identical_for_any_threads(void **state)
{
	(void)state;
	const char *sets[] = {"duration=1500 s", "study.margin=10 m", "study.tol=0.01",
	                      "study.vary=[{path: ships.B.initial.y, from: -110 m, to: -140 m}]",
	                      "study.failures=[{ship: A, kind: rudder_jam, from: 0 s, to: 300 s, step: 100 s}]"};
	struct scenario *sc = load("scenarios/library/overtaking.yaml", sets, 5);
	char *json[2];
	int threads[2] = {1, 2};
	int keep = omp_get_max_threads();
	for (int k = 0; k < 2; k++) {
		omp_set_num_threads(threads[k]);
		study *st = make(sc, "clearance");
		run_ok(st);
		assert_int_equal(study_result(st)->status, STUDY_CONVERGED);
		json[k] = json_of(st, sc);
		study_destroy(st);
	}
	omp_set_num_threads(keep);
	assert_string_equal(json[0], json[1]);
	free(json[0]);
	free(json[1]);
	free(sc);
}

static void budget_and_stop_keep_the_best(void **state)
{
	(void)state;
	const char *sets[] = {gains_sets[0], "study.max_evals=5"};
	struct scenario *sc = load("scenarios/library/overtaking.yaml", sets, 2);
	study *st = make(sc, "gains");
	run_ok(st);
	const struct study_result *r = study_result(st);
	assert_int_equal(r->status, STUDY_BUDGET);
	/* the scenario's own gains (the start) keep the margin: the point kept is feasible, every
	 * constraint held */
	assert_int_equal(r->n, 2);
	for (size_t i = 0; i < r->m; i++)
		assert_true(r->c[i].g >= 0.0);
	size_t nh;
	study_history(st, &nh);
	assert_true(nh >= 5);
	study_destroy(st);
	/* stopped before it starts (Ctrl-C at once): stopped, with the start point kept */
	st = make(sc, "gains");
	static volatile sig_atomic_t flag = 1;
	study_set_stop(st, &flag);
	run_ok(st);
	r = study_result(st);
	assert_int_equal(r->status, STUDY_STOPPED);
	assert_int_equal(r->n, 2);
	assert_true(isfinite(r->f));
	study_destroy(st);
	free(sc);
}

/* ---- disengage ------------------------------------------------------------------------------ */

/* The breakaway of the calm-water UNREP: the optimum clears sooner than the scenario's
 * own settings and keeps the margin, re-run as a plain run. */
static void disengage_clears_sooner(void **state)
{
	(void)state;
	struct scenario *sc = load("scenarios/library/unrep-calm.yaml", NULL, 0);
	struct metrics m0;
	plain_clearance(sc, &m0);
	study *st = make(sc, "disengage");
	run_ok(st);
	const struct study_result *r = study_result(st);
	assert_int_equal(r->status, STUDY_CONVERGED);
	assert_true(isfinite(m0.time_to_clear));
	/* the scenario's own breakaway is inside the bounds (the kind's defaults span it), so
	 * the search can only do better than it; 1 s better at least, a tenth of the seed's
	 * sampling of the run's measures (output.dt 1 s: a run's time to clear is interpolated,
	 * not stepped) would already count */
	assert_true(r->f < m0.time_to_clear - 1.0);
	const char *none[] = {NULL};
	rerun_case(st, "scenarios/library/unrep-calm.yaml", none, 0, 0);
	study_destroy(st);
	free(sc);
}

/* ---- refusals ------------------------------------------------------------------------------- */

static void refusals(void **state)
{
	(void)state;
	struct scenario *sc = load("scenarios/library/overtaking.yaml", NULL, 0);
	ab_error e;
	assert_null(study_create(sc, "clearence", NULL, &e));
	assert_non_null(strstr(e.msg, "did you mean `clearance`"));
	ab_strlcpy(sc->study.backend, "cobila", sizeof sc->study.backend);
	assert_null(study_create(sc, "gains", NULL, &e));
	assert_non_null(strstr(e.msg, "did you mean `cobyla`"));
	ab_strlcpy(sc->study.backend, "ipopt", sizeof sc->study.backend);
	assert_null(study_create(sc, "gains", NULL, &e));
	assert_non_null(strstr(e.msg, "not loaded"));
	/* bisection takes one variable; the gains study has four */
	ab_strlcpy(sc->study.backend, "bisection", sizeof sc->study.backend);
	assert_null(study_create(sc, "gains", NULL, &e));
	assert_non_null(strstr(e.msg, "takes 1 design variable"));
	/* `nlopt` is NLopt's local method */
	ab_strlcpy(sc->study.backend, "nlopt", sizeof sc->study.backend);
	study *st = study_create(sc, "gains", NULL, &e);
	assert_non_null(st);
	assert_string_equal(study_result(st)->backend, "cobyla");
	study_destroy(st);
	sc->study.backend[0] = '\0';
	ab_strlcpy(sc->study.gradient, "adjoint", sizeof sc->study.gradient);
	assert_null(study_create(sc, "gains", &backend_ipopt, &e));
	assert_non_null(strstr(e.msg, "`differences` (central differences) or `sensitivities`"));
	free(sc);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(clearance_matches_plain_bisection),
		cmocka_unit_test(clearance_with_failure_window),
		cmocka_unit_test(infeasible_gives_least_violated),
		cmocka_unit_test(gains_nlopt_and_ipopt_agree),
		cmocka_unit_test(reruns_identical_for_any_threads),
		cmocka_unit_test(budget_and_stop_keep_the_best),
		cmocka_unit_test(disengage_clears_sooner),
		cmocka_unit_test(refusals),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
