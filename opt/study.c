/*
 * study.c - a study: its design, its cases, its constraints, the optimiser's loop, the
 * best point kept, the registry of the kinds.
 *
 * Layer 6 (opt). Every evaluation is evaluate_design over the study's cases; a gradient
 * is central differences over the variables, evaluated in parallel (docs/studies.md
 * §5). The best feasible point (least objective with every margin >= -CTOL) and the
 * least violated one are kept from every evaluation, so a budget, a stop or a failing
 * optimiser still leave an answer. Must not print or write files.
 */
#include "study.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "../sim/ab_alloc.h"
#include "run.h"
#include "../scenarios/suggest.h"

#define CTOL 1e-6       /* [SI] a margin counts as kept above -CTOL (mm of clearance would be 1e-3) */
#define FAILED_G -1e3   /* [SI] the margin of a case whose run failed: far outside, but finite */
#define TTL_CAP 1e4     /* [s] a time to react that never ends, for the optimiser */
#define FD_STEP 1e-4    /* [-] central differences' step, relative to each variable's range */
/* [-] the sensitivities' perturbed samples' step, relative to each variable's range: the
 * samples lie on the linearised trajectory, so there is no integration noise to step over,
 * and rounding costs ~1e-16/1e-6 = 1e-10 relative (docs/theory/integration.md §6 eq. 3) */
#define SENS_STEP 1e-6

const struct study_kind *const study_kinds[] = {&study_clearance, &study_gains, &study_disengage, NULL};

struct study {
	struct scenario *base;            /* the scenario the designs are applied to */
	struct scenario *best_sc;         /* the scenario with the optimum applied */
	struct scenario_study spec;
	const struct study_kind *kind;
	const struct backend *backend;
	struct design d;
	struct evaluate_config ec;
	int sens;                         /* [-] 1: gradients by forward sensitivities, 0: central differences */
	run_tables *table;
	struct study_result res;
	struct study_eval *hist;
	size_t nhist, caphist;
	int have_best, have_least;
	double best_x[STUDY_MAX_VARS], best_f;
	double least_x[STUDY_MAX_VARS], least_g;
	study_progress_fn progress;
	void *progress_ctx;
	const volatile sig_atomic_t *stop_flag;
	double t0;                        /* [s] wall clock at the start of the run */
	/* windows searched in full at some designs: their deepest local minima, the hints
	 * for designs near them (docs/studies.md §2) */
	struct hint_rec {
		double x[STUDY_MAX_VARS];
		size_t n[STUDY_MAX_WINDOWS];
		double t[STUDY_MAX_WINDOWS][EVAL_MAX_HINTS];
	} rec[16];
	size_t nrec;
	int hints;                        /* [-] 1: the kind searches near designs around hints */
	int full;                         /* [-] 1: every window searched in full for now */
	ab_status failure;                /* a run that failed inside the optimiser's loop */
	ab_error failure_err;
};

const char *study_status_name(int status)
{
	static const char *const names[] = {"converged", "infeasible", "budget", "stopped", "failed"};
	return status >= 0 && status <= STUDY_FAILED ? names[status] : "?";
}

static const struct study_kind *find_kind(const char *name, ab_error *err)
{
	const char *names[8];
	size_t n = 0;
	for (int i = 0; study_kinds[i]; i++) {
		if (!strcmp(study_kinds[i]->name, name))
			return study_kinds[i];
		if (n < 8)
			names[n++] = study_kinds[i]->name;
	}
	const char *best = suggest_closest(name, names, n);
	ab_fail(err, AB_EINPUT, "no study `%s`%s%s%s; the studies are clearance, gains and disengage", name,
	        best ? " (did you mean `" : "", best ? best : "", best ? "`?)" : "");
	return NULL;
}

static const struct backend *find_backend(const char *name, const struct backend *extra, ab_error *err)
{
	if (!strcmp(name, "nlopt"))
		name = "cobyla"; /* NLopt's local derivative-free method with constraints */
	const struct backend *b = backend_find(name, extra);
	if (b)
		return b;
	const char *names[12];
	size_t n = 0;
	for (int i = 0; backend_list[i] && n < 11; i++)
		names[n++] = backend_list[i]->name;
	names[n++] = "ipopt";
	const char *best = suggest_closest(name, names, n);
	if (!strcmp(name, "ipopt"))
		ab_fail(err, AB_EINPUT, "the Ipopt back-end is not loaded (the module abeam-ipopt.so)");
	else
		ab_fail(err, AB_EINPUT, "no back-end `%s`%s%s%s", name, best ? " (did you mean `" : "", best ? best : "",
		        best ? "`?)" : "");
	return NULL;
}

/* The constraints' count for the cases the configuration makes (fixed for the study). */
static size_t count_constraints(const study *st)
{
	size_t ncases = 1 + st->ec.nwindows + 2 * st->ec.nperturb, m = ncases; /* the step cases have none */
	if (isfinite(st->spec.reaction_time))
		m += st->ec.nwindows;
	if (isfinite(st->spec.rudder_margin))
		m++;
	if (isfinite(st->spec.max_error))
		m++;
	return m;
}

/* The constraints of an evaluation: names, values, limits, margins. smooth: the nominal
 * and perturbed cases by the smooth least clearance (for gradients; docs/studies.md §4). */
static size_t constraints(const study *st, const struct evaluation *ev, int smooth, struct study_constraint *c)
{
	const struct scenario_study *sp = &st->spec;
	size_t ncases = 1 + st->ec.nwindows + 2 * st->ec.nperturb, m = 0;
	for (size_t i = 0; i < ncases; i++) {
		struct study_constraint *k = &c[m++];
		memset(k, 0, sizeof *k);
		k->ecase = (int)i;
		k->price = AB_NAN;
		ab_strlcpy(k->unit, "m", sizeof k->unit);
		k->limit = sp->margin;
		if (i >= ev->ncases) {
			snprintf(k->name, sizeof k->name, "least clearance, case %zu (not run)", i);
			k->value = AB_NAN;
			k->g = FAILED_G;
			continue;
		}
		const struct evaluate_case *e = &ev->c[i];
		snprintf(k->name, sizeof k->name, "least clearance%s, %s", e->kind == EVAL_WINDOW ? " after the failure" : "",
		         e->name);
		double v = e->clearance;
		if (smooth && e->kind != EVAL_WINDOW && isfinite(e->m.ks_clearance))
			v = e->m.ks_clearance;
		k->value = v;
		k->g = e->status < 0 || !isfinite(v) ? FAILED_G : v - sp->margin;
	}
	for (size_t i = 0; isfinite(sp->reaction_time) && i < st->ec.nwindows; i++) {
		struct study_constraint *k = &c[m++];
		memset(k, 0, sizeof *k);
		k->ecase = (int)(1 + i);
		k->price = AB_NAN;
		ab_strlcpy(k->unit, "s", sizeof k->unit);
		k->limit = sp->reaction_time;
		const struct evaluate_case *e = 1 + i < ev->ncases ? &ev->c[1 + i] : NULL;
		snprintf(k->name, sizeof k->name, "time to react, %s", e ? e->name : "(not run)");
		k->value = e ? fmin(e->time_to_limit, TTL_CAP) : AB_NAN;
		k->g = e && e->status >= 0 ? k->value - sp->reaction_time : FAILED_G;
	}
	if (isfinite(sp->rudder_margin)) {
		struct study_constraint *k = &c[m++];
		memset(k, 0, sizeof *k);
		k->price = AB_NAN;
		snprintf(k->name, sizeof k->name, "rudder margin, nominal");
		double v = AB_INF;
		for (size_t s = 0; s < st->base->nships; s++)
			v = fmin(v, ev->c[0].m.ship[s].rudder_margin_normal);
		k->value = v;
		k->limit = sp->rudder_margin;
		k->g = ev->c[0].status < 0 ? FAILED_G : v - sp->rudder_margin;
	}
	if (isfinite(sp->max_error)) {
		struct study_constraint *k = &c[m++];
		memset(k, 0, sizeof *k);
		k->price = AB_NAN;
		ab_strlcpy(k->unit, "m", sizeof k->unit);
		snprintf(k->name, sizeof k->name, "RMS clearance error alongside, nominal");
		double v = ev->c[0].m.rms_clearance_error;
		k->value = v;
		k->limit = sp->max_error;
		k->g = isfinite(v) && ev->c[0].status >= 0 ? sp->max_error - v : FAILED_G;
	}
	return m;
}

/* [m] The least clearance over the cases of an evaluation (a window's after the failure;
 * the step cases have one ship). */
static double least_clearance(const struct evaluation *e)
{
	double clear = AB_INF;
	for (size_t i = 0; i < e->ncases; i++)
		if (e->c[i].kind != EVAL_STEP)
			clear = fmin(clear, e->c[i].clearance);
	return clear;
}

static void history_add(study *st, const double *x, double f, double gmin, double clear)
{
	if (st->nhist == st->caphist) {
		size_t cap = st->caphist ? 2 * st->caphist : 256;
		struct study_eval *p = ab_realloc(st->hist, cap * sizeof *p);
		if (!p)
			return; /* the history is a record; the study goes on without the rest of it */
		st->hist = p;
		st->caphist = cap;
	}
	struct study_eval *h = &st->hist[st->nhist++];
	memset(h, 0, sizeof *h);
	memcpy(h->x, x, st->d.n * sizeof x[0]);
	h->f = f;
	h->gmin = gmin;
	h->clear = clear;
	h->best = st->have_best ? st->best_f : AB_NAN;
}

/* The hints of the nearest design whose windows were searched in full (distance in
 * fractions of each variable's range), when the kind uses them and none is forced. */
static void use_hints(study *st, const double *x)
{
	memset(st->ec.nhint, 0, sizeof st->ec.nhint);
	if (!st->hints || st->full || st->nrec == 0 || st->ec.nwindows == 0)
		return;
	size_t best = 0;
	double dbest = AB_INF;
	for (size_t r = 0; r < st->nrec; r++) {
		double d = 0.0;
		for (size_t i = 0; i < st->d.n; i++) {
			double q = (x[i] - st->rec[r].x[i]) / (st->d.hi[i] - st->d.lo[i]);
			d += q * q;
		}
		if (d < dbest)
			dbest = d, best = r;
	}
	for (size_t w = 0; w < st->ec.nwindows; w++) {
		st->ec.nhint[w] = st->rec[best].n[w];
		memcpy(st->ec.hint[w], st->rec[best].t[w], sizeof st->ec.hint[w]);
	}
}

/* A design whose windows were all searched in full becomes a source of hints. */
static void keep_hints(study *st, const double *x, const struct evaluation *e)
{
	if (st->nrec >= sizeof st->rec / sizeof st->rec[0] || st->ec.nwindows == 0)
		return;
	struct hint_rec *r = &st->rec[st->nrec];
	memcpy(r->x, x, sizeof r->x);
	for (size_t w = 0; w < st->ec.nwindows; w++) {
		const struct evaluate_case *c = 1 + w < e->ncases ? &e->c[1 + w] : NULL;
		if (!c || !c->full || c->nminima == 0)
			return;
		r->n[w] = c->nminima;
		memcpy(r->t[w], c->minima, sizeof r->t[w]);
	}
	st->nrec++;
}

void study_full_windows(study *st, int on)
{
	st->full = on;
}

ab_status study_evaluate(study *st, const double *x, double *f, double *g, double *gmin, struct evaluation *ev,
                         ab_error *err)
{
	struct evaluation *e = ev ? ev : ab_malloc(sizeof *e);
	if (!e)
		return ab_fail(err, AB_ENOMEM, "out of memory");
	double xc[STUDY_MAX_VARS];
	for (size_t i = 0; i < st->d.n; i++)
		xc[i] = fmin(st->d.hi[i], fmax(st->d.lo[i], x[i]));
	use_hints(st, xc);
	ab_status s = evaluate_design(st->base, &st->d, xc, &st->ec, e, err);
	memset(st->ec.nhint, 0, sizeof st->ec.nhint);
	if (s == AB_OK)
		keep_hints(st, xc, e);
	if (s == AB_OK) {
		struct study_constraint c[STUDY_MAX_CONSTRAINTS];
		size_t m = constraints(st, e, st->backend->gradients, c);
		double least = AB_INF;
		for (size_t i = 0; i < m; i++) {
			if (g)
				g[i] = c[i].g;
			least = fmin(least, c[i].g);
		}
		double fv = st->kind->objective(st, xc, e);
		*f = fv;
		if (gmin)
			*gmin = least;
		st->res.runs += e->runs;
		if (least >= -CTOL && (!st->have_best || fv < st->best_f)) {
			st->have_best = 1;
			st->best_f = fv;
			memcpy(st->best_x, xc, sizeof xc);
		}
		if (!st->have_least || least > st->least_g) {
			st->have_least = 1;
			st->least_g = least;
			memcpy(st->least_x, xc, sizeof xc);
		}
		st->res.evals++;
		history_add(st, xc, fv, least, least_clearance(e));
		if (st->progress)
			st->progress(st->progress_ctx, st->res.evals, fv, least, st->have_best ? st->best_f : AB_NAN);
	}
	if (!ev)
		ab_free(e);
	return s;
}

/* ---- the back-end's view ------------------------------------------------------------------ */

struct fd_point {
	double x[STUDY_MAX_VARS];
	double f, g[STUDY_MAX_CONSTRAINTS];
	ab_status s;
	ab_error err;
};

/* Central differences of f and g at x, the 2n points in parallel (their evaluations are
 * the study's, so they enter the history and the best point). */
static ab_status differences(study *st, const double *x, double *df, double *dg, ab_error *err)
{
	size_t n = st->d.n, m = st->res.m;
	struct fd_point *pt = ab_calloc(2 * n, sizeof *pt);
	if (!pt)
		return ab_fail(err, AB_ENOMEM, "out of memory");
	for (size_t k = 0; k < 2 * n; k++) {
		memcpy(pt[k].x, x, n * sizeof x[0]);
		double h = FD_STEP * (st->d.hi[k / 2] - st->d.lo[k / 2]);
		pt[k].x[k / 2] += k % 2 ? -h : h;
	}
	/* the evaluations update the study's record: one at a time into it, in index order */
	struct evaluation *ev = ab_calloc(2 * n, sizeof *ev);
	if (!ev) {
		ab_free(pt);
		return ab_fail(err, AB_ENOMEM, "out of memory");
	}
#pragma omp parallel for schedule(dynamic, 1)
	for (int k = 0; k < (int)(2 * n); k++) {
		double xc[STUDY_MAX_VARS];
		for (size_t i = 0; i < n; i++)
			xc[i] = fmin(st->d.hi[i], fmax(st->d.lo[i], pt[k].x[i]));
		pt[k].s = evaluate_design(st->base, &st->d, xc, &st->ec, &ev[k], &pt[k].err);
	}
	ab_status s = AB_OK;
	for (size_t k = 0; k < 2 * n && s == AB_OK; k++) {
		if (pt[k].s != AB_OK) {
			s = pt[k].s;
			if (err)
				*err = pt[k].err;
			break;
		}
		struct study_constraint c[STUDY_MAX_CONSTRAINTS];
		constraints(st, &ev[k], 1, c);
		pt[k].f = st->kind->objective(st, pt[k].x, &ev[k]);
		double least = AB_INF;
		for (size_t i = 0; i < m; i++) {
			pt[k].g[i] = c[i].g;
			least = fmin(least, c[i].g);
		}
		st->res.evals++;
		st->res.runs += ev[k].runs;
		history_add(st, pt[k].x, pt[k].f, least, least_clearance(&ev[k]));
	}
	for (size_t j = 0; s == AB_OK && j < n; j++) {
		double span = pt[2 * j].x[j] - pt[2 * j + 1].x[j];
		df[j] = (pt[2 * j].f - pt[2 * j + 1].f) / span;
		for (size_t i = 0; i < m; i++)
			dg[i * n + j] = (pt[2 * j].g[i] - pt[2 * j + 1].g[i]) / span;
	}
	ab_free(ev);
	ab_free(pt);
	return s;
}

/* f and g of an evaluation as the back-end sees them (the smooth constraints). */
static void f_and_g(const study *st, const double *x, const struct evaluation *ev, double *f, double *g)
{
	struct study_constraint c[STUDY_MAX_CONSTRAINTS];
	constraints(st, ev, 1, c);
	*f = st->kind->objective(st, x, ev);
	for (size_t i = 0; i < st->res.m; i++)
		g[i] = c[i].g;
}

/* The gradients of f and g at x by the world's forward sensitivities: one evaluation
 * whose every case gives the metrics at x +- h e_j on its linearised trajectory; f and g
 * of those, by central difference (docs/studies.md §5). The evaluation is the study's. */
static ab_status sensitivities(study *st, const double *x, double *df, double *dg, ab_error *err)
{
	size_t n = st->d.n, m = st->res.m;
	struct evaluation *ev = ab_calloc(1 + 2 * n, sizeof *ev);
	if (!ev)
		return ab_fail(err, AB_ENOMEM, "out of memory");
	struct evaluate_sens es;
	memset(&es, 0, sizeof es);
	es.plus = ev + 1;
	es.minus = ev + 1 + n;
	double xc[STUDY_MAX_VARS];
	for (size_t i = 0; i < n; i++) {
		xc[i] = fmin(st->d.hi[i], fmax(st->d.lo[i], x[i]));
		es.h[i] = SENS_STEP * (st->d.hi[i] - st->d.lo[i]);
	}
	ab_status s = evaluate_design_sens(st->base, &st->d, xc, &st->ec, &ev[0], &es, err);
	if (s == AB_OK) {
		st->res.evals++;
		st->res.runs += ev[0].runs;
	}
	for (size_t j = 0; s == AB_OK && j < n; j++) {
		double xp[STUDY_MAX_VARS], xm[STUDY_MAX_VARS], fp, fm, gp[STUDY_MAX_CONSTRAINTS], gm[STUDY_MAX_CONSTRAINTS];
		memcpy(xp, xc, n * sizeof xc[0]);
		memcpy(xm, xc, n * sizeof xc[0]);
		xp[j] += es.h[j];
		xm[j] -= es.h[j];
		f_and_g(st, xp, &es.plus[j], &fp, gp);
		f_and_g(st, xm, &es.minus[j], &fm, gm);
		df[j] = (fp - fm) / (2.0 * es.h[j]);
		for (size_t i = 0; i < m; i++)
			dg[i * n + j] = (gp[i] - gm[i]) / (2.0 * es.h[j]);
	}
	ab_free(ev);
	return s;
}

ab_status study_gradient(study *st, const double *x, double *df, double *dg, ab_error *err)
{
	return st->sens ? sensitivities(st, x, df, dg, err) : differences(st, x, df, dg, err);
}

static ab_status problem_eval(void *ctx, const double *x, double *f, double *g, double *df, double *dg, ab_error *err)
{
	study *st = ctx;
	ab_status s = study_evaluate(st, x, f, g, NULL, NULL, err);
	if (s == AB_OK && df)
		s = study_gradient(st, x, df, dg, err);
	if (s != AB_OK && st->failure == AB_OK) {
		st->failure = s;
		if (err)
			st->failure_err = *err;
	}
	return s;
}

static int problem_stop(void *ctx)
{
	study *st = ctx;
	if (st->stop_flag && *st->stop_flag)
		return 1;
	return st->res.evals >= st->spec.max_evals || ab_clock() - st->t0 >= st->spec.max_time;
}

/* Starting points of a multi-start: the design's start, then points of a seeded
 * low-discrepancy sequence (additive recurrence on the golden ratio's powers, offset by
 * the seed) across the bounds. */
static void start_point(const study *st, int k, double *x)
{
	if (k == 0) {
		memcpy(x, st->d.x0, st->d.n * sizeof x[0]);
		return;
	}
	/* R_d sequence (Roberts 2018): alpha_i = 1/phi_d^(i+1), phi_d the root of x^(d+1) = x + 1 */
	double phi = 2.0;
	for (int it = 0; it < 40; it++)
		phi = pow(1.0 + phi, 1.0 / (double)(st->d.n + 1));
	double a = 1.0;
	for (size_t i = 0; i < st->d.n; i++) {
		a /= phi;
		double u = fmod(0.5 + (double)(k + st->spec.seed) * a, 1.0);
		x[i] = st->d.lo[i] + u * (st->d.hi[i] - st->d.lo[i]);
	}
}

/* A study whose gradients sensitivities can give: a gains study (its objective and
 * constraints are means and extremes over the samples, none an event's time; an UNREP
 * clearance error alongside is measured from the time on station: refused), on
 * smooth paths (evaluate_sens_refusal). */
static ab_status sens_check(study *st, ab_error *err)
{
	const char *why = NULL;
	if (st->kind != &study_gains)
		why = "only the gains study takes them (the disengage study's objective is a time of events, which has "
		      "no sensitivities, and the clearance study searches without gradients)";
	else if (isfinite(st->spec.max_error))
		why = "the RMS clearance error alongside is measured from the time on station, an event's time";
	else
		why = evaluate_sens_refusal(st->base, &st->d, &st->ec);
	if (why)
		return ab_fail(err, AB_EINPUT, "study.gradient `sensitivities`: %s; use `differences`", why);
	st->sens = 1;
	return AB_OK;
}

/* The step cases of a gains study: each ship whose controller a design variable names. */
static void tuned_ships(study *st)
{
	st->ec.step = st->spec.step;
	st->ec.step_time = st->spec.step_time;
	for (size_t i = 0; i < st->base->nships; i++) {
		char prefix[SCHEMA_KEYLEN + 24];
		snprintf(prefix, sizeof prefix, "ships.%s.controller.", st->base->ships[i].id);
		for (size_t k = 0; k < st->d.n; k++)
			if (!strncmp(st->d.path[k], prefix, strlen(prefix))) {
				st->ec.step_ship[st->ec.nsteps++] = (int)i;
				break;
			}
	}
}

/* ---- lifecycle ------------------------------------------------------------------------------ */

study *study_create(const struct scenario *sc, const char *kind, const struct backend *extra, ab_error *err)
{
	study *st = ab_calloc(1, sizeof *st);
	if (!st) {
		ab_fail(err, AB_ENOMEM, "out of memory");
		return NULL;
	}
	st->base = ab_malloc(sizeof *st->base);
	st->best_sc = ab_malloc(sizeof *st->best_sc);
	ab_status s = st->base && st->best_sc ? AB_OK : ab_fail(err, AB_ENOMEM, "out of memory");
	if (s == AB_OK) {
		*st->base = *sc;
		*st->best_sc = *sc;
		st->spec = sc->study;
		if (kind && kind[0])
			ab_strlcpy(st->spec.kind, kind, sizeof st->spec.kind);
		if (!st->spec.kind[0])
			s = ab_fail(err, AB_EINPUT, "which study? give the kind (clearance, gains, disengage)");
	}
	if (s == AB_OK && !(st->kind = find_kind(st->spec.kind, err)))
		s = AB_EINPUT;
	if (s == AB_OK && st->spec.gradient[0] && strcmp(st->spec.gradient, "differences") != 0 &&
	    strcmp(st->spec.gradient, "sensitivities") != 0)
		s = ab_fail(err, AB_EINPUT, "study.gradient `%s`: `differences` (central differences) or `sensitivities` "
		                            "(CVODES forward sensitivities, smooth studies)",
		            st->spec.gradient);
	if (s == AB_OK && !st->spec.backend[0])
		ab_strlcpy(st->spec.backend, st->kind->backend, sizeof st->spec.backend);
	if (s == AB_OK && !(st->backend = find_backend(st->spec.backend, extra, err)))
		s = AB_EINPUT;
	if (s == AB_OK)
		s = st->kind->defaults(&st->spec, st->base, err);
	if (s == AB_OK)
		s = design_init(&st->d, st->base, st->spec.var, st->spec.nvars, err);
	if (s == AB_OK && st->d.n > st->backend->max_n)
		s = ab_fail(err, AB_EINPUT, "the `%s` back-end takes %zu design variable%s, the study has %zu",
		            st->backend->name, st->backend->max_n, st->backend->max_n == 1 ? "" : "s", st->d.n);
	if (s == AB_OK) {
		st->ec.margin = st->spec.margin;
		st->ec.horizon = isfinite(st->spec.horizon) ? st->spec.horizon : sc->has_unrep ? 600.0 : AB_INF;
		st->ec.nwindows = st->spec.nwindows;
		memcpy(st->ec.window, st->spec.window, sizeof st->ec.window);
		st->ec.nperturb = st->spec.nperturb;
		memcpy(st->ec.perturb, st->spec.perturb, sizeof st->ec.perturb);
		if (st->kind == &study_gains && st->spec.step > 0.0)
			tuned_ships(st);
		st->res.m = count_constraints(st);
		if (st->res.m > STUDY_MAX_CONSTRAINTS)
			s = ab_fail(err, AB_EINPUT, "the study has %zu constraints, at most %d", st->res.m, STUDY_MAX_CONSTRAINTS);
	}
	if (s == AB_OK && !strcmp(st->spec.gradient, "sensitivities"))
		s = sens_check(st, err);
	if (s) {
		study_destroy(st);
		return NULL;
	}
	ab_strlcpy(st->res.kind, st->kind->name, sizeof st->res.kind);
	ab_strlcpy(st->res.backend, st->backend->name, sizeof st->res.backend);
	ab_strlcpy(st->res.objective, st->kind->objective_name, sizeof st->res.objective);
	ab_strlcpy(st->res.objective_unit, st->kind->objective_unit, sizeof st->res.objective_unit);
	if (st->backend->gradients)
		ab_strlcpy(st->res.gradient, st->spec.gradient[0] ? st->spec.gradient : "differences",
		           sizeof st->res.gradient);
	st->res.recommended = AB_NAN;
	st->hints = st->kind->hints;
	return st;
}

void study_set_progress(study *st, study_progress_fn fn, void *ctx)
{
	st->progress = fn;
	st->progress_ctx = ctx;
}

void study_set_stop(study *st, const volatile sig_atomic_t *flag)
{
	st->stop_flag = flag;
}

/* The back-end from each starting point; the best of them (kept by study_evaluate). */
static int search(study *st, struct backend_result *last, ab_error *err)
{
	struct backend_problem p;
	memset(&p, 0, sizeof p);
	p.n = st->d.n;
	p.m = st->res.m;
	memcpy(p.lo, st->d.lo, p.n * sizeof p.lo[0]);
	memcpy(p.hi, st->d.hi, p.n * sizeof p.hi[0]);
	p.eval = problem_eval;
	p.ctx = st;
	p.stop = problem_stop;
	p.xtol = st->spec.tol;
	p.ctol = CTOL;
	p.seed = st->spec.seed;
	int outcome = BACKEND_CONVERGED;
	for (int k = 0; k < st->spec.starts && outcome != BACKEND_STOPPED; k++) {
		start_point(st, k, p.x0);
		p.max_evals = st->spec.max_evals - st->res.evals;
		if (p.max_evals <= 0) {
			outcome = BACKEND_BUDGET;
			break;
		}
		ab_status s = st->backend->solve(&p, last, err);
		if (s != AB_OK || last->outcome == BACKEND_FAILED) {
			outcome = BACKEND_FAILED;
			if (s == AB_OK)
				ab_fail(err, AB_ENUM, "%s: %s", st->backend->name, last->message);
			break;
		}
		if (last->outcome != BACKEND_CONVERGED)
			outcome = last->outcome;
		/* a back-end stopped by problem_stop: by the user, or by the budget */
		if (problem_stop(st) && (outcome == BACKEND_CONVERGED || outcome == BACKEND_STOPPED))
			outcome = st->stop_flag && *st->stop_flag ? BACKEND_STOPPED : BACKEND_BUDGET;
	}
	return outcome;
}

/* The kept point rounded to round values (design_snap), so that what is reported and
 * re-run reads as a person would write it: to the nearest when that keeps the margins
 * (or, with no feasible point, violates them no more), else one variable alone the
 * other way; else the point as found. */
static ab_status snapped(study *st, double *x, ab_error *err)
{
	const int feasible = st->have_best;
	const double *x0 = feasible ? st->best_x : st->least_x;
	memcpy(x, x0, st->d.n * sizeof x[0]);
	double g0 = AB_NAN;
	for (int attempt = 0; attempt <= (int)st->d.n; attempt++) {
		double y[STUDY_MAX_VARS];
		int moved = 0;
		for (size_t i = 0; i < st->d.n; i++) {
			double nearest = design_snap(&st->d, i, x0[i], 0);
			y[i] = nearest;
			if (attempt == (int)i + 1) /* the other way for this variable */
				y[i] = design_snap(&st->d, i, x0[i], nearest >= x0[i] ? -1 : 1);
			moved |= y[i] != x0[i];
		}
		if (!moved)
			return AB_OK;
		double f, gmin;
		ab_status s = study_evaluate(st, y, &f, NULL, &gmin, NULL, err);
		if (s)
			return s;
		if (isnan(g0) && !feasible) {
			/* the least violated point's own margin, to compare with */
			double fx;
			s = study_evaluate(st, x0, &fx, NULL, &g0, NULL, err);
			if (s)
				return s;
		}
		if (feasible ? gmin >= -CTOL : gmin >= g0) {
			memcpy(x, y, st->d.n * sizeof y[0]);
			return AB_OK;
		}
	}
	return AB_OK;
}

/* The result at the kept point: its evaluation, constraints, binding one, texts. */
static ab_status finish(study *st, const struct backend_result *last, ab_error *err)
{
	struct study_result *r = &st->res;
	double x[STUDY_MAX_VARS];
	ab_status s = snapped(st, x, err);
	if (s)
		return s;
	double f, g[STUDY_MAX_CONSTRAINTS];
	r->n = st->d.n;
	s = study_evaluate(st, x, &f, g, NULL, &r->at, err);
	if (s)
		return s;
	memcpy(r->x, x, r->n * sizeof x[0]);
	r->f = f;
	for (size_t i = 0; i < r->n; i++) {
		ab_strlcpy(r->path[i], st->d.path[i], sizeof r->path[i]);
		design_format(&st->d, i, x[i], r->text[i], sizeof r->text[i]);
	}
	/* the exact least clearance is what is reported (and verified), smooth or not */
	constraints(st, &r->at, 0, r->c);
	r->binding = 0;
	for (size_t i = 0; i < r->m; i++) {
		if (r->c[i].g < r->c[r->binding].g)
			r->binding = (int)i;
		r->c[i].price = last && isfinite(last->mult[i]) ? last->mult[i] : AB_NAN;
	}
	double scale = fmax(1e-3, 1e-3 * fabs(r->c[r->binding].limit));
	for (size_t i = 0; i < r->m; i++)
		r->c[i].binding = (int)i == r->binding || fabs(r->c[i].g) <= scale;
	*st->best_sc = *st->base;
	return design_apply(&st->d, x, st->best_sc, err);
}

ab_status study_run(study *st, ab_error *err)
{
	st->t0 = ab_clock();
	const struct scenario *sc = st->base;
	if (!st->ec.table && run_tables_needed(sc)) {
		if (!(st->table = run_tables_create(sc, err)))
			return err && err->status ? err->status : AB_ENOMEM;
		st->ec.table = st->table;
	}
	struct study_result *r = &st->res;
	struct backend_result last;
	memset(&last, 0, sizeof last);
	for (size_t i = 0; i < BACKEND_MAX_M; i++)
		last.mult[i] = AB_NAN;
	ab_status s = st->kind->before ? st->kind->before(st, err) : AB_OK;
	int outcome = BACKEND_CONVERGED;
	if (s == AB_OK)
		outcome = search(st, &last, err);
	if (s == AB_OK && st->hints && st->have_best && outcome != BACKEND_FAILED && st->failure == AB_OK) {
		/* the answer checked with every window searched in full; where a hint missed the
		 * worst instant, the search again, in full */
		double f, gmin, x[STUDY_MAX_VARS];
		memcpy(x, st->best_x, sizeof x);
		st->full = 1;
		s = study_evaluate(st, x, &f, NULL, &gmin, NULL, err);
		if (s == AB_OK && gmin < -CTOL) {
			st->hints = 0;
			st->have_best = st->have_least = 0;
			outcome = search(st, &last, err);
		}
		st->full = 0;
	}
	ab_strlcpy(r->message, last.message, sizeof r->message);
	if (st->failure != AB_OK) {
		/* a run failed inside the loop: say which, keep what was found */
		ab_format(r->message, sizeof r->message, "%s", st->failure_err.msg);
		outcome = BACKEND_FAILED;
	} else if (outcome == BACKEND_FAILED && err && err->msg[0]) {
		ab_strlcpy(r->message, err->msg, sizeof r->message);
	}
	if (s != AB_OK && !st->have_best && !st->have_least) {
		r->status = STUDY_FAILED;
		r->wall = ab_clock() - st->t0;
		return s;
	}
	if (st->have_best || st->have_least) {
		st->full = 1; /* the result's evaluation searches every window in full */
		ab_status fs = finish(st, &last, err);
		st->full = 0;
		if (fs != AB_OK) {
			r->status = STUDY_FAILED;
			r->wall = ab_clock() - st->t0;
			return fs;
		}
	}
	if (s == AB_OK && st->kind->after && st->have_best)
		s = st->kind->after(st, err);
	switch (outcome) {
	case BACKEND_BUDGET: r->status = STUDY_BUDGET; break;
	case BACKEND_STOPPED: r->status = STUDY_STOPPED; break;
	case BACKEND_FAILED: r->status = STUDY_FAILED; break;
	default: r->status = st->have_best ? STUDY_CONVERGED : STUDY_INFEASIBLE;
	}
	if (!st->have_best && r->status != STUDY_FAILED)
		r->status = STUDY_INFEASIBLE;
	r->wall = ab_clock() - st->t0;
	return s == AB_OK || st->have_best || st->have_least ? AB_OK : s;
}

const struct study_result *study_result(const study *st)
{
	return &st->res;
}

const struct study_eval *study_history(const study *st, size_t *n)
{
	*n = st->nhist;
	return st->hist;
}

const struct scenario *study_scenario(const study *st)
{
	return st->best_sc;
}

const struct design *study_design(const study *st)
{
	return &st->d;
}

ab_status study_case_scenario(const study *st, size_t k, struct scenario *out, char (*sets)[160], size_t *nsets,
                              ab_error *err)
{
	ab_status s = evaluate_case_scenario(st->base, &st->d, st->res.x, &st->ec, &st->res.at, k, out, sets, nsets, err);
	if (s)
		return s;
	const struct scenario_study *sp = &st->spec;
	out->safety.given = 1;
	out->safety.min_clearance = sp->margin;
	out->safety.time_to_react = sp->reaction_time;
	out->safety.rudder_margin = sp->rudder_margin;
	char v[64];
	if (*nsets < EVAL_MAX_SETS)
		snprintf(sets[(*nsets)++], 160, "safety.min_clearance=%s", units_format(sp->margin, UNITS_LENGTH, v, sizeof v));
	if (*nsets < EVAL_MAX_SETS)
		snprintf(sets[(*nsets)++], 160, "safety.time_to_react=%s",
		         isfinite(sp->reaction_time) ? units_format(sp->reaction_time, UNITS_TIME, v, sizeof v) : "none");
	if (*nsets < EVAL_MAX_SETS && isfinite(sp->rudder_margin))
		snprintf(sets[(*nsets)++], 160, "safety.rudder_margin=%.6g", sp->rudder_margin);
	else if (*nsets < EVAL_MAX_SETS)
		snprintf(sets[(*nsets)++], 160, "safety.rudder_margin=none");
	return AB_OK;
}

void study_set_table(study *st, const run_tables *table)
{
	st->ec.table = table;
}

const run_tables *study_table(const study *st)
{
	return st->ec.table;
}

struct scenario_study *study_spec(study *st)
{
	return &st->spec;
}

const struct scenario *study_base(const study *st)
{
	return st->base;
}

struct study_result *study_result_mut(study *st)
{
	return &st->res;
}

struct design *study_design_mut(study *st)
{
	return &st->d;
}

void study_destroy(study *st)
{
	if (!st)
		return;
	run_tables_destroy(st->table);
	ab_free(st->hist);
	ab_free(st->base);
	ab_free(st->best_sc);
	ab_free(st);
}
