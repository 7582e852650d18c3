/*
 * evaluate.c - a design judged in all its cases: the nominal run, failure windows by
 * branches from the nominal run's snapshots, perturbed scenarios.
 *
 * Layer 6 (opt). The nominal run keeps a snapshot every SNAP_DT, with its metrics so far;
 * a failure at instant t restores the last snapshot before t and runs on with the failure
 * set at t, continuing those metrics, so that the instants of a window cost what is left
 * of each run, not a run each, and measure the whole run. The worst instant is found on
 * a grid, then on finer grids around the worst point (each round's points in parallel).
 * Results are placed by index, so any number of threads gives the same numbers. Must not
 * print or write files.
 */
#include "evaluate.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "../sim/ab_alloc.h"
#include "../sim/failure.h"
#include "../sim/world.h"
#include "run.h"

#define SNAP_DT 10.0   /* [s] snapshots of the nominal run: a branch starts at most this before its instant */
#define REFINE_PTS 6   /* points of each refinement round around the worst one */
#define MAX_ROUNDS 6   /* refinement rounds at the most */
/* [s] the default spacing of a window's first grid at the most (else a tenth of the
 * window): the clearance after a failure swings with the instant at the periods of the
 * ships' relative motion, ~190 s alongside for the MARINER pair (tests/unit/
 * test_evaluate.c), and a grid coarser than a sixth of that can miss the deepest swing:
 * a tenth of unrep-rudder-failure.yaml's default window, 158 s, found a worst instant
 * 3.8 m above the true one, at the clearance the study called the least safe. */
#define MAX_STEP 30.0

/* The snapshots of one nominal run, at k SNAP_DT for k < n (fewer when it stopped early),
 * each with the run's metrics so far, which a branch from it continues. */
struct snapshots {
	size_t n, cap;
	struct world_snapshot *s;
	struct metrics_acc *acc;
};

/* A branch's recorder: the nominal run's metrics continued, without the sample at the
 * snapshot's time, which they have taken in already and the restored world records again. */
struct branch_rec {
	struct metrics_acc *acc;
	double t0; /* [s] the snapshot's time */
};

static void branch_sample(void *ctx, const struct world_sample *s)
{
	const struct branch_rec *b = ctx;
	if (s->t > b->t0)
		metrics_sample(b->acc, s);
}

static void branch_event(void *ctx, const struct world_event *e)
{
	metrics_event(((const struct branch_rec *)ctx)->acc, e);
}

/* The sensitivities a run asks for: the design's variables that are gains of a ship of
 * its scenario (offsets into its world's configuration), and where the metrics of the
 * perturbed samples go (mp[j], mm[j]: every variable's, the nominal metrics for one that
 * is not in this run). NULL in a run without. */
struct sens_run {
	size_t n;                              /* [-] design variables */
	int in[STUDY_MAX_VARS];                /* [-] 1: a gain of a ship of this run */
	size_t off[STUDY_MAX_VARS];            /* [byte] its offset in struct world_config */
	double h[STUDY_MAX_VARS];              /* [SI] perturbation */
	struct metrics mp[STUDY_MAX_VARS], mm[STUDY_MAX_VARS];
};

/* The gain a path names (`ships.<id>.controller.kp` or `.kd`): the ship's index in sc
 * and the gain's offset in its ship's configuration; -1 when it is none or not in sc. */
static int gain_of(const struct scenario *sc, const char *path, size_t *off)
{
	static const char *const key[2] = {".controller.kp", ".controller.kd"};
	static const size_t at[2] = {offsetof(struct world_ship_cfg, ctl.def.kp), offsetof(struct world_ship_cfg, ctl.def.kd)};
	if (strncmp(path, "ships.", 6) != 0)
		return -1;
	for (int k = 0; k < 2; k++) {
		size_t lp = strlen(path), lk = strlen(key[k]);
		if (lp <= 6 + lk || strcmp(path + lp - lk, key[k]) != 0)
			continue;
		for (size_t i = 0; i < sc->nships; i++)
			if (strlen(sc->ships[i].id) == lp - 6 - lk && !strncmp(sc->ships[i].id, path + 6, lp - 6 - lk)) {
				*off = offsetof(struct world_config, ship) + i * sizeof(struct world_ship_cfg) + at[k];
				return (int)i;
			}
	}
	return -1;
}

/* The world's sensitivities of a run to the variables of sr in it, their metrics to
 * acc (plus, then minus). */
static ab_status sens_setup(world *w, const struct metrics_config *mc, struct sens_run *sr,
                            struct metrics_acc (*acc)[WORLD_MAX_SENS], ab_error *err)
{
	struct world_sens ws;
	memset(&ws, 0, sizeof ws);
	for (size_t j = 0; j < sr->n; j++) {
		if (!sr->in[j])
			continue;
		int q = ws.n++;
		ws.off[q] = sr->off[j];
		ws.h[q] = sr->h[j];
		for (int side = 0; side < 2; side++)
			metrics_begin(&acc[side][q], mc);
		ws.plus[q] = metrics_recorder(&acc[0][q]);
		ws.minus[q] = metrics_recorder(&acc[1][q]);
	}
	return ws.n ? world_set_sensitivities(w, &ws, err) : AB_OK;
}

/* The perturbed metrics of a run with sensitivities into sr (the nominal m for the
 * variables not in it). */
static void sens_end(struct sens_run *sr, struct metrics_acc (*acc)[WORLD_MAX_SENS], const struct metrics *m)
{
	int q = 0;
	for (size_t j = 0; j < sr->n; j++) {
		if (!sr->in[j] || !acc) {
			sr->mp[j] = sr->mm[j] = *m;
			continue;
		}
		metrics_end(&acc[0][q], &sr->mp[j]);
		metrics_end(&acc[1][q], &sr->mm[j]);
		q++;
	}
}

/* A run of sc with streamed metrics (margin: the limit a failure's time is counted to),
 * from a snapshot when from is not NULL (its metrics so far in from_acc, continued),
 * keeping snapshots every SNAP_DT when snaps is not NULL. The run's status; m is filled
 * in every case. */
static ab_status run_metrics(const struct scenario *sc, const run_tables *table, double margin,
                             const struct world_snapshot *from, const struct metrics_acc *from_acc,
                             struct snapshots *snaps, struct sens_run *sr, struct metrics *m, long *rhs,
                             ab_error *err)
{
	struct metrics_config mc;
	run_metrics_config(sc, &mc);
	mc.min_clearance = margin;
	struct metrics_acc acc;
	metrics_begin(&acc, &mc);
	world *w = run_world_make(sc, table, err);
	ab_status s = w ? AB_OK : (err && err->status ? err->status : AB_EINPUT);
	if (s == AB_OK && from)
		s = world_restore(w, from, err);
	struct metrics_acc(*sacc)[WORLD_MAX_SENS] = sr ? ab_malloc(2 * sizeof *sacc) : NULL;
	int sens_on = 0;
	if (s == AB_OK && sr) {
		s = sacc ? sens_setup(w, &mc, sr, sacc, err) : ab_fail(err, AB_ENOMEM, "out of memory");
		sens_on = 1;
	}
	struct world_recorder rec = metrics_recorder(&acc);
	struct branch_rec br = {&acc, from ? from->t : 0.0};
	if (from && from_acc) {
		acc = *from_acc; /* the same configuration: the nominal run's, margin included */
		rec = (struct world_recorder){&br, branch_sample, branch_event, 1};
	}
	for (size_t k = 0; s == AB_OK && snaps && k < snaps->cap; k++) {
		double t = (double)k * SNAP_DT;
		if (t >= sc->duration)
			break;
		if (t > world_time(w) || k == 0) /* at 0: the first sample, so that every snapshot's metrics have it */
			s = world_advance(w, t, &rec, err);
		if (s == AB_OK) {
			world_save(w, &snaps->s[k]);
			snaps->acc[k] = acc;
			snaps->n = k + 1;
		}
	}
	if (s == AB_OK && world_time(w) < sc->duration)
		s = world_run(w, &rec, err);
	if (w)
		*rhs += world_rhs_evals(w);
	world_destroy(w);
	metrics_end(&acc, m);
	if (sr)
		sens_end(sr, sens_on ? sacc : NULL, m);
	ab_free(sacc);
	return s;
}

static int ship_index(const struct scenario *sc, const char *id)
{
	for (size_t i = 0; i < sc->nships; i++)
		if (!strcmp(sc->ships[i].id, id))
			return (int)i;
	return -1;
}

void evaluate_window_times(const struct scenario *sc, const struct study_window *w, const struct metrics *m,
                           double *from, double *to)
{
	double a, b;
	if (sc->has_unrep) {
		double t_dis = isfinite(sc->unrep.disengage_time) ? sc->unrep.disengage_time : sc->duration;
		a = isfinite(m->time_to_station) ? m->time_to_station + 60.0 : 0.0;
		b = t_dis - 60.0;
	} else {
		/* a jam before the passage leaves the ship without its autopilot the longest:
		 * from the start to 200 s after the closest approach */
		double tc = isfinite(m->tcpa) ? m->tcpa : 0.5 * sc->duration;
		a = 0.0;
		b = tc + 200.0;
	}
	a = isfinite(w->from) ? w->from : a;
	b = isfinite(w->to) ? w->to : b;
	*from = fmax(0.0, a);
	*to = fmin(sc->duration - 1.0, b);
	if (!(*to > *from))
		*to = *from;
}

/* sc with ship i's failure of the window's kind at time t. */
static void set_failure(struct scenario *sc, int i, const struct study_window *w, double t)
{
	struct ctl_failures *f = &sc->ships[i].fail;
	switch (w->kind) {
	case FAILURE_JAM:
		f->rudder_jam_time = t;
		f->rudder_jam_angle = w->angle;
		break;
	case FAILURE_HARD_OVER:
		f->hard_over_time = t;
		f->hard_over_side = w->side;
		break;
	case FAILURE_ENGINE: f->engine_loss_time = t; break;
	case FAILURE_GYRO: f->gyro_fault_time = t; break;
	case FAILURE_HELM: f->helm_delay_time = t; break; /* the delay is the ship's own (checked) */
	case FAILURE_SHAFT:
		f->shaft_loss_time = t;
		f->shaft_loss_which = w->side == CTL_SIDE_PORT ? 0 : 1; /* checked: port or starboard */
		break;
	case FAILURE_ONE_JAM:
		f->one_rudder_jam_time = t;
		f->one_rudder_jam_which = w->side == CTL_SIDE_PORT ? 0 : 1;
		f->one_rudder_jam_angle = w->angle;
		break;
	case FAILURE_RUDDER_LOSS:
		f->rudder_loss_time = t;
		f->rudder_loss_which = w->side == CTL_SIDE_PORT ? 0 : 1;
		break;
	}
}

/* One instant of a window: the branch and what it gives. */
struct instant {
	double t;
	double clearance;      /* [m] least clearance after the failure */
	double time_to_limit;  /* [s] inf: never below the margin */
	ab_status status;
	struct metrics m;
	long rhs;
	ab_error err;
};

static void branch_at(const struct scenario *sc, const struct evaluate_config *ec, const struct snapshots *snaps,
                      const struct study_window *w, int ship, struct scenario *scratch, struct instant *in)
{
	*scratch = *sc;
	set_failure(scratch, ship, w, in->t);
	if (ec->horizon > 0.0 && in->t + ec->horizon < scratch->duration)
		scratch->duration = in->t + ec->horizon;
	size_t k = (size_t)floor(in->t / SNAP_DT);
	if (k >= snaps->n)
		k = snaps->n - 1;
	in->rhs = 0;
	ab_error_clear(&in->err);
	in->status = run_metrics(scratch, ec->table, ec->margin, &snaps->s[k], &snaps->acc[k], NULL, NULL, &in->m, &in->rhs,
	                         &in->err);
	const struct metrics_failure *f = &in->m.after[ship];
	in->clearance = isfinite(f->min_clearance) ? f->min_clearance : AB_INF;
	in->time_to_limit = isfinite(f->time_to_limit) ? f->time_to_limit : AB_INF;
	if (in->status < 0)
		in->clearance = -AB_INF; /* a branch the integrator gave up on counts as the worst */
}

/* 1 when instant a is worse than b: less clearance after the failure (to a millimetre),
 * then, among equals (both in contact, say), less time to the margin. */
static int worse(const struct instant *a, const struct instant *b)
{
	if (fabs(a->clearance - b->clearance) > 1e-3 || !isfinite(a->clearance) || !isfinite(b->clearance))
		return a->clearance < b->clearance;
	return a->time_to_limit < b->time_to_limit;
}

/* Branches at every instant of ins[n], in parallel; scratch: one scenario per thread. */
static ab_status branch_all(const struct scenario *sc, const struct evaluate_config *ec, const struct snapshots *snaps,
                            const struct study_window *w, int ship, struct instant *ins, int n, ab_error *err)
{
	int fatal = -1;
#pragma omp parallel
	{
		struct scenario *scratch = ab_malloc(sizeof *scratch);
#pragma omp for schedule(dynamic, 1)
		for (int j = 0; j < n; j++) {
			if (scratch)
				branch_at(sc, ec, snaps, w, ship, scratch, &ins[j]);
			else
				ins[j].status = ab_fail(&ins[j].err, AB_ENOMEM, "out of memory");
		}
		ab_free(scratch);
	}
	/* what stops the study, by index so that it does not depend on the threads */
	for (int j = 0; j < n && fatal < 0; j++)
		if (ins[j].status == AB_ENOMEM || ins[j].status == AB_EINPUT || ins[j].status == AB_EUSAGE)
			fatal = j;
	if (fatal >= 0) {
		if (err)
			*err = ins[fatal].err;
		return ins[fatal].status;
	}
	return AB_OK;
}

/* The window's case: a grid, then finer grids around the worst instant. */
/* The deepest local minima of a first pass's clearance over its instants into c (at most
 * EVAL_MAX_HINTS, the worst first; ends count when lower than their one neighbour). */
static void local_minima(const struct instant *ins, int n, struct evaluate_case *c)
{
	int keep[EVAL_MAX_HINTS];
	size_t nk = 0;
	for (int j = 0; j < n; j++) {
		if (ins[j].status < 0 || (j > 0 && worse(&ins[j - 1], &ins[j])) || (j < n - 1 && worse(&ins[j + 1], &ins[j])))
			continue;
		/* j is a local minimum: into the kept, sorted worst first */
		size_t k = nk < EVAL_MAX_HINTS ? nk++ : EVAL_MAX_HINTS;
		for (; k > 0 && worse(&ins[j], &ins[keep[k - 1]]); k--)
			if (k < EVAL_MAX_HINTS)
				keep[k] = keep[k - 1];
		if (k < EVAL_MAX_HINTS)
			keep[k] = j;
	}
	c->nminima = nk;
	for (size_t k = 0; k < nk; k++)
		c->minima[k] = ins[keep[k]].t;
}

static ab_status window_case(const struct scenario *sc, const struct evaluate_config *ec, const struct snapshots *snaps,
                             size_t wi, const struct metrics *nominal, struct evaluate_case *c, long *runs, long *rhs,
                             ab_error *err)
{
	const struct study_window *w = &ec->window[wi];
	int ship = ship_index(sc, w->ship);
	if (ship < 0)
		return ab_fail(err, AB_EINPUT, "study.failures: no ship \"%s\"", w->ship);
	if (w->kind == FAILURE_HELM && !(sc->ships[ship].fail.helm_delay > 0.0))
		return ab_fail(err, AB_EINPUT, "study.failures: a delayed helm of %s needs its delay, "
		               "ships.%s.failures.helm_delay", w->ship, w->ship);
	double from, to;
	evaluate_window_times(sc, w, nominal, &from, &to);
	c->from = from;
	c->to = to;
	c->ship = ship;
	snprintf(c->name, sizeof c->name, "%s %s at any time in [%.0f, %.0f] s", w->ship, failure_kind_name(w->kind),
	         from, to);
	double step = isfinite(w->step) ? w->step : fmin((to - from) / 10.0, MAX_STEP);
	int n = step > 0.0 ? (int)floor((to - from) / step + 1e-9) + 1 : 1;
	if (n > 200)
		n = 200, step = (to - from) / 199.0;
	size_t nh = ec->nhint[wi] < EVAL_MAX_HINTS ? ec->nhint[wi] : EVAL_MAX_HINTS;
	c->full = nh == 0;
	if (nh > 0)
		n = 3 * (int)nh; /* each hint and a grid step either side of it */
	struct instant *ins = ab_calloc((size_t)(n > REFINE_PTS ? n : REFINE_PTS), sizeof *ins);
	if (!ins)
		return ab_fail(err, AB_ENOMEM, "out of memory");
	for (int j = 0; j < n; j++)
		ins[j].t = nh ? fmin(to, fmax(from, ec->hint[wi][j / 3] + step * (double)(j % 3 - 1))) : from + step * j;
	ab_status s = branch_all(sc, ec, snaps, w, ship, ins, n, err);
	c->nminima = 0;
	if (s == AB_OK && nh == 0)
		local_minima(ins, n, c);
	struct instant best = {.clearance = AB_INF};
	double ttl = AB_INF;
	int tried = 0;
	for (int j = 0; s == AB_OK && j < n; j++) {
		*rhs += ins[j].rhs;
		ttl = fmin(ttl, ins[j].time_to_limit);
		if (j == 0 || worse(&ins[j], &best))
			best = ins[j];
	}
	tried += n;
	double lo = fmax(from, best.t - step), hi = fmin(to, best.t + step);
	double tol = ec->window_tol > 0.0 ? ec->window_tol : 2.0;
	for (int round = 0; s == AB_OK && n > 1 && hi - lo > tol && round < MAX_ROUNDS; round++) {
		double h = (hi - lo) / (REFINE_PTS + 1);
		for (int j = 0; j < REFINE_PTS; j++)
			ins[j] = (struct instant){.t = lo + h * (j + 1)};
		s = branch_all(sc, ec, snaps, w, ship, ins, REFINE_PTS, err);
		for (int j = 0; s == AB_OK && j < REFINE_PTS; j++) {
			*rhs += ins[j].rhs;
			ttl = fmin(ttl, ins[j].time_to_limit);
			if (worse(&ins[j], &best))
				best = ins[j];
		}
		tried += REFINE_PTS;
		lo = fmax(from, best.t - h);
		hi = fmin(to, best.t + h);
	}
	ab_free(ins);
	*runs += tried;
	c->kind = EVAL_WINDOW;
	c->tried = tried;
	c->t_worst = best.t;
	c->status = best.status;
	c->m = best.m;
	c->clearance = best.clearance;
	c->time_to_limit = ttl;
	return s;
}

/* A scenario field changed by delta [SI]. */
static ab_status perturbed(const struct scenario *base, const struct study_perturb *p, double sign,
                           struct scenario *out, ab_error *err)
{
	*out = *base;
	struct design one;
	memset(&one, 0, sizeof one);
	double now;
	ab_status s = design_get(base, p->path, &now, &one.dim[0], err);
	if (s)
		return s;
	one.n = 1;
	ab_strlcpy(one.path[0], p->path, sizeof one.path[0]);
	double x = now + sign * p->delta;
	return design_apply(&one, &x, out, err);
}

/* Ship i of sc alone on PD course keeping with its gains and speed loop, ordered a
 * course change of `change` at 1 s: the autopilot's step case (docs/studies.md §3). */
static void step_scenario(const struct scenario *sc, int i, double change, double t_end, struct scenario *out)
{
	*out = *sc;
	out->nships = 1;
	out->ships[0] = sc->ships[i];
	struct scenario_ship *e = &out->ships[0];
	const struct ctl_def keep = e->ctl;
	ctl_def_init(&e->ctl, &ctl_pd_law);
	e->ctl.kp = keep.kp;
	e->ctl.kd = keep.kd;
	e->ctl.speed = keep.speed;
	e->ctl.speed_kp = keep.speed_kp;
	e->ctl.speed_ki = keep.speed_ki;
	e->ctl.nlegs = e->ctl.nlegs_to = 1;
	e->ctl.leg_time[0] = 1.0;
	e->ctl.leg_course[0] = e->init.heading + change;
	e->ctl.leg_rate = 0.0;
	e->role = ROLE_FREE;
	ctl_failures_none(&e->fail);
	out->has_unrep = 0;
	out->inter.enabled = 0;
	out->duration = t_end;
	out->safety.given = 0;
}

/* The sensitivities of an evaluation in progress: the request, and each run's. */
struct sens_eval {
	const struct design *d;
	const struct evaluate_sens *es;
	struct sens_run run;
};

/* The request of sv for a run of sc (NULL without sensitivities). */
static struct sens_run *sens_for(struct sens_eval *sv, const struct scenario *sc)
{
	if (!sv)
		return NULL;
	struct sens_run *r = &sv->run;
	r->n = sv->d->n;
	for (size_t j = 0; j < r->n; j++) {
		r->in[j] = gain_of(sc, sv->d->path[j], &r->off[j]) >= 0;
		r->h[j] = sv->es->h[j];
	}
	return r;
}

/* Case k of out, just run with the request sv, into the perturbed evaluations. */
static void sens_case(const struct sens_eval *sv, const struct evaluation *out, size_t k)
{
	if (!sv)
		return;
	for (size_t j = 0; j < sv->run.n; j++)
		for (int side = 0; side < 2; side++) {
			struct evaluation *e = side ? &sv->es->minus[j] : &sv->es->plus[j];
			struct evaluate_case *c = &e->c[k];
			*c = out->c[k];
			c->m = side ? sv->run.mm[j] : sv->run.mp[j];
			if (c->kind != EVAL_STEP)
				c->clearance = c->m.min_clearance;
			e->ncases = k + 1;
			e->runs = out->runs;
			e->rhs = out->rhs;
		}
}

static ab_status evaluate_all(const struct scenario *base, const struct design *d, const double *x,
                              const struct evaluate_config *ec, struct evaluation *out, struct sens_eval *sv,
                              ab_error *err)
{
	memset(out, 0, sizeof *out);
	struct scenario *sc = ab_malloc(sizeof *sc), *tmp = ab_malloc(sizeof *tmp);
	struct snapshots snaps = {0, (size_t)ceil(base->duration / SNAP_DT) + 1, NULL, NULL};
	snaps.s = ab_malloc(snaps.cap * sizeof *snaps.s);
	snaps.acc = ab_malloc(snaps.cap * sizeof *snaps.acc);
	ab_status s = sc && tmp && snaps.s && snaps.acc ? AB_OK : ab_fail(err, AB_ENOMEM, "out of memory");
	if (s == AB_OK) {
		*sc = *base;
		s = d ? design_apply(d, x, sc, err) : AB_OK;
		/* the nominal case has no failure; the windows bring theirs (the ships' reactions stay) */
		for (size_t i = 0; i < sc->nships; i++) {
			struct ctl_failures *f = &sc->ships[i].fail;
			f->rudder_jam_time = f->hard_over_time = f->engine_loss_time = AB_NAN;
			f->gyro_fault_time = f->helm_delay_time = AB_NAN;
		}
	}
	struct evaluate_case *nom = &out->c[0];
	if (s == AB_OK) {
		snprintf(nom->name, sizeof nom->name, "nominal");
		nom->kind = EVAL_NOMINAL;
		nom->status = run_metrics(sc, ec->table, ec->margin, NULL, NULL, ec->nwindows ? &snaps : NULL,
		                          sens_for(sv, sc), &nom->m, &out->rhs, err);
		out->runs++;
		out->ncases = 1;
		nom->clearance = nom->m.min_clearance;
		nom->time_to_limit = AB_INF;
		sens_case(sv, out, 0);
		if (nom->status == AB_ENOMEM || nom->status == AB_EINPUT || nom->status == AB_EUSAGE)
			s = nom->status;
	}
	for (size_t i = 0; s == AB_OK && i < ec->nwindows && snaps.n > 0; i++) {
		s = window_case(sc, ec, &snaps, i, &nom->m, &out->c[out->ncases], &out->runs, &out->rhs, err);
		if (s == AB_OK)
			out->ncases++;
	}
	for (size_t i = 0; s == AB_OK && i < 2 * ec->nperturb; i++) {
		const struct study_perturb *p = &ec->perturb[i / 2];
		double sign = i % 2 ? -1.0 : 1.0;
		s = perturbed(sc, p, sign, tmp, err);
		if (s)
			break;
		struct evaluate_case *c = &out->c[out->ncases++];
		snprintf(c->name, sizeof c->name, "%s %s%s", p->path, sign > 0 ? "+" : "-", p->by);
		c->kind = EVAL_PERTURBED;
		c->status = run_metrics(tmp, ec->table, ec->margin, NULL, NULL, NULL, sens_for(sv, tmp), &c->m, &out->rhs, err);
		c->clearance = c->m.min_clearance;
		c->time_to_limit = AB_INF;
		out->runs++;
		sens_case(sv, out, out->ncases - 1);
		if (c->status == AB_ENOMEM || c->status == AB_EINPUT)
			s = c->status;
	}
	for (size_t k = 0; s == AB_OK && k < ec->nsteps; k++) {
		int i = ec->step_ship[k];
		step_scenario(sc, i, ec->step, ec->step_time, tmp);
		struct evaluate_case *c = &out->c[out->ncases++];
		snprintf(c->name, sizeof c->name, "%s alone, a %.0f deg course change", sc->ships[i].id, ec->step / AB_DEG);
		c->kind = EVAL_STEP;
		c->ship = i;
		c->status = run_metrics(tmp, NULL, ec->margin, NULL, NULL, NULL, sens_for(sv, tmp), &c->m, &out->rhs, err);
		c->clearance = AB_INF; /* alone: nothing to clear */
		c->time_to_limit = AB_INF;
		out->runs++;
		sens_case(sv, out, out->ncases - 1);
		if (c->status == AB_ENOMEM || c->status == AB_EINPUT)
			s = c->status;
	}
	ab_free(snaps.acc);
	ab_free(snaps.s);
	ab_free(tmp);
	ab_free(sc);
	return s;
}

ab_status evaluate_design(const struct scenario *base, const struct design *d, const double *x,
                          const struct evaluate_config *ec, struct evaluation *out, ab_error *err)
{
	return evaluate_all(base, d, x, ec, out, NULL, err);
}

const char *evaluate_sens_refusal(const struct scenario *base, const struct design *d,
                                  const struct evaluate_config *ec)
{
	if (ec->nwindows > 0)
		return "a study with failure windows has no smooth path (a failure captures the state, and its runs branch "
		       "from snapshots)";
	/* PD course keeping (its course changes at given times) and no law are smooth; the
	 * others switch at roots of the state (a zigzag's reversal, a waypoint, an UNREP
	 * phase), at times the gains move */
	for (size_t i = 0; i < base->nships; i++)
		if (strcmp(base->ships[i].ctl.law, "pd") != 0 && strcmp(base->ships[i].ctl.law, "none") != 0)
			return "a control law other than pd switches at times the gains move (a reversal, a waypoint, a "
			       "phase): not a smooth path";
	if (!d || d->n == 0 || d->n > WORLD_MAX_SENS)
		return "sensitivities take 1 to 4 design variables";
	for (size_t j = 0; j < d->n; j++) {
		size_t off;
		if (gain_of(base, d->path[j], &off) < 0)
			return "sensitivities take only control-law gains (ships.<id>.controller.kp or .kd) as design "
			       "variables: the right-hand side reads them, and they do not move the start";
	}
	return NULL;
}

ab_status evaluate_design_sens(const struct scenario *base, const struct design *d, const double *x,
                               const struct evaluate_config *ec, struct evaluation *out,
                               const struct evaluate_sens *sens, ab_error *err)
{
	const char *why = evaluate_sens_refusal(base, d, ec);
	if (why)
		return ab_fail(err, AB_EUSAGE, "%s", why);
	struct sens_eval *sv = ab_calloc(1, sizeof *sv);
	if (!sv)
		return ab_fail(err, AB_ENOMEM, "out of memory");
	sv->d = d;
	sv->es = sens;
	for (size_t j = 0; j < d->n; j++) {
		memset(&sens->plus[j], 0, sizeof sens->plus[j]);
		memset(&sens->minus[j], 0, sizeof sens->minus[j]);
	}
	ab_status s = evaluate_all(base, d, x, ec, out, sv, err);
	ab_free(sv);
	return s;
}

/* The --set key of a failure kind's time. */
static const char *time_key(int kind)
{
	switch (kind) {
	case FAILURE_JAM: return "rudder_jam_time";
	case FAILURE_HARD_OVER: return "hard_over_time";
	case FAILURE_ENGINE: return "engine_loss_time";
	case FAILURE_GYRO: return "gyro_fault_time";
	case FAILURE_SHAFT: return "shaft_loss_time";
	case FAILURE_ONE_JAM: return "one_rudder_jam_time";
	case FAILURE_RUDDER_LOSS: return "rudder_loss_time";
	default: return "helm_delay_time";
	}
}

static void add_set(char (*sets)[160], size_t *n, const char *fmt, ...) AB_PRINTF(3, 4);
static void add_set(char (*sets)[160], size_t *n, const char *fmt, ...)
{
	if (*n >= EVAL_MAX_SETS)
		return;
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(sets[*n], 160, fmt, ap);
	va_end(ap);
	(*n)++;
}

ab_status evaluate_case_scenario(const struct scenario *base, const struct design *d, const double *x,
                                 const struct evaluate_config *ec, const struct evaluation *ev, size_t k,
                                 struct scenario *out, char (*sets)[160], size_t *nsets, ab_error *err)
{
	*nsets = 0;
	if (k >= ev->ncases)
		return ab_fail(err, AB_EUSAGE, "no case %zu", k);
	const struct evaluate_case *c = &ev->c[k];
	if (c->kind == EVAL_STEP)
		return ab_fail(err, AB_EUSAGE, "a step case runs a ship alone: not a --set of the scenario");
	*out = *base;
	ab_status s = d ? design_apply(d, x, out, err) : AB_OK;
	if (s)
		return s;
	for (size_t i = 0; d && i < d->n; i++) {
		char v[64];
		add_set(sets, nsets, "%s=%s", d->path[i], design_format(d, i, x[i], v, sizeof v));
	}
	for (size_t i = 0; i < out->nships; i++) {
		struct ctl_failures *f = &out->ships[i].fail;
		for (int kind = 0; kind < FAILURE_NKINDS; kind++)
			if (isfinite(failure_time(f, kind)))
				add_set(sets, nsets, "ships.%s.failures.%s=none", out->ships[i].id, time_key(kind));
		f->rudder_jam_time = f->hard_over_time = f->engine_loss_time = AB_NAN;
		f->gyro_fault_time = f->helm_delay_time = AB_NAN;
		f->shaft_loss_time = f->one_rudder_jam_time = f->rudder_loss_time = AB_NAN;
	}
	if (c->kind == EVAL_WINDOW) {
		const struct study_window *w = &ec->window[k - 1];
		set_failure(out, c->ship, w, c->t_worst);
		const char *id = out->ships[c->ship].id;
		/* replace the `none` of the same key (the window sets it) */
		char key[96];
		snprintf(key, sizeof key, "ships.%s.failures.%s=", id, time_key(w->kind));
		size_t j = 0;
		for (size_t i = 0; i < *nsets; i++)
			if (strncmp(sets[i], key, strlen(key)) != 0)
				memmove(sets[j++], sets[i], 160);
		*nsets = j;
		add_set(sets, nsets, "ships.%s.failures.%s=%.10g s", id, time_key(w->kind), c->t_worst);
		if (w->kind == FAILURE_HARD_OVER)
			add_set(sets, nsets, "ships.%s.failures.hard_over_side=%s", id, ctl_side_names[w->side]);
		if (failure_needs_twin(w->kind))
			add_set(sets, nsets, "ships.%s.failures.%.*s_which=%s", id, (int)(strlen(time_key(w->kind)) - 5),
			        time_key(w->kind), ctl_side_names[w->side]);
		if (w->kind == FAILURE_JAM)
			add_set(sets, nsets, "ships.%s.failures.rudder_jam_angle=%s", id, "none");
		if (w->kind == FAILURE_JAM && isfinite(w->angle))
			snprintf(sets[*nsets - 1], 160, "ships.%s.failures.rudder_jam_angle=%.10g deg", id, w->angle / AB_DEG);
		if (w->kind == FAILURE_ONE_JAM && isfinite(w->angle))
			add_set(sets, nsets, "ships.%s.failures.one_rudder_jam_angle=%.10g deg", id, w->angle / AB_DEG);
		else if (w->kind == FAILURE_ONE_JAM)
			add_set(sets, nsets, "ships.%s.failures.one_rudder_jam_angle=none", id);
	}
	if (c->kind == EVAL_PERTURBED) {
		size_t p = (k - 1 - ec->nwindows) / 2;
		double sign = (k - 1 - ec->nwindows) % 2 ? -1.0 : 1.0;
		struct scenario *tmp = ab_malloc(sizeof *tmp);
		if (!tmp)
			return ab_fail(err, AB_ENOMEM, "out of memory");
		s = perturbed(out, &ec->perturb[p], sign, tmp, err);
		double v;
		units_dim dim;
		if (s == AB_OK && (s = design_get(tmp, ec->perturb[p].path, &v, &dim, err)) == AB_OK) {
			char text[64];
			add_set(sets, nsets, "%s=%s", ec->perturb[p].path, units_format(v, dim, text, sizeof text));
			*out = *tmp;
		}
		ab_free(tmp);
	}
	return s;
}
