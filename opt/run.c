/*
 * run.c - a scenario turned into a world, run, and judged.
 *
 * Layer 6 (opt). Finds each ship's control law by name in the registry and copies the
 * ships; everything physical happens in sim/. Must not print or write files.
 */
#include "run.h"

#include "../sim/ab_alloc.h"

#include <math.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

ab_status run_world_config(const struct scenario *sc, struct world_config *cfg, ab_error *err)
{
	memset(cfg, 0, sizeof *cfg);
	if (sc->nships < 1 || sc->nships > WORLD_MAX_SHIPS)
		return ab_fail(err, AB_EINPUT, "a scenario needs one or two ships");
	cfg->nships = (int)sc->nships;
	cfg->t_end = sc->duration;
	cfg->dt_out = sc->out.dt;
	cfg->trim = 1;
	cfg->interaction = sc->inter.enabled ? (sc->inter.surge ? 2 : 1) : 0;
	cfg->depth = sc->env.depth;
	cfg->stop_at_contact = sc->out.stop_at_contact;
	run_waves_def(sc, &cfg->waves);
	for (size_t i = 0; i < sc->nships; i++) {
		const struct scenario_ship *e = &sc->ships[i];
		struct world_ship_cfg *w = &cfg->ship[i];
		w->def = e->ship;
		w->x0 = e->init.x;
		w->y0 = e->init.y;
		w->psi0 = e->init.heading;
		w->u0 = e->init.speed;
		if (!(w->law = ctl_law_find(e->ctl.law)))
			return ab_fail(err, AB_EINPUT, "ships.%s.controller.type: no control law `%s`", e->id, e->ctl.law);
		w->ctl.def = e->ctl;
		w->ctl.unrep = sc->unrep;
		w->fail = e->fail;
	}
	return AB_OK;
}

void run_metrics_config(const struct scenario *sc, struct metrics_config *mc)
{
	memset(mc, 0, sizeof *mc);
	mc->nships = (int)sc->nships;
	for (size_t i = 0; i < sc->nships && i < WORLD_MAX_SHIPS; i++) {
		const struct scenario_ship *e = &sc->ships[i];
		mc->role[i] = e->role;
		ab_strlcpy(mc->id[i], e->id, sizeof mc->id[i]);
		mc->max_angle[i] = e->ship.rudder.max_angle;
		mc->lpp[i] = e->ship.p.lpp;
		mc->beam[i] = e->ship.p.beam;
	}
	mc->unrep_clearance = sc->has_unrep ? sc->unrep.clearance : AB_NAN;
	mc->min_clearance = sc->safety.min_clearance;
}

void run_waves_def(const struct scenario *sc, struct waves_def *w)
{
	*w = waves_def_default();
	const struct scenario_env *e = &sc->env;
	if (e->waves.enabled) {
		const struct scenario_waves *r = &e->waves;
		w->kind = WAVES_REGULAR;
		w->amplitude = r->amplitude;
		w->heading = r->heading;
		(void)scenario_wave_length(sc, &w->omega);
	} else if (e->sea.enabled) {
		const struct scenario_sea *q = &e->sea;
		w->kind = WAVES_SEA;
		w->heading = q->heading;
		w->spectrum = q->spectrum == SCENARIO_SPEC_ITTC ? WAVES_ITTC : WAVES_JONSWAP;
		w->hs = q->hs;
		w->tp = q->tp;
		w->gamma = q->gamma;
		w->spreading = q->spreading;
	}
	w->headings = e->wave_loads.headings;
	w->speeds = e->wave_loads.speeds;
	/* the default top speed hangs on the ships, not on their start, so that the runs of
	 * a sweep over the speeds share one table */
	double top = 0.0;
	for (size_t i = 0; i < sc->nships; i++)
		top = fmax(top, sc->ships[i].ship.p.speed);
	w->speed_max = isfinite(e->wave_loads.speed_max) ? e->wave_loads.speed_max : 1.5 * top;
}

struct run_tables {
	nt_table *nt;
	wload *wave[WORLD_MAX_SHIPS];            /* owned; wave[1] NULL when shared */
	int shared;                              /* [-] 1: ship 1 uses ship 0's table */
	struct waves_def waves;                  /* the waves the tables were built for */
	struct ship_def ship[WORLD_MAX_SHIPS];   /* and the ships */
};

run_tables *run_tables_create(const struct scenario *sc, ab_error *err)
{
	run_tables *t = ab_calloc(1, sizeof *t);
	struct world_config *cfg = ab_calloc(1, sizeof *cfg);
	if (!t || !cfg) {
		ab_free(t);
		ab_free(cfg);
		ab_fail(err, AB_ENOMEM, "out of memory");
		return NULL;
	}
	ab_status s = run_world_config(sc, cfg, err);
	if (s == AB_OK && cfg->nships == 2 && cfg->interaction && !(t->nt = world_table_create(cfg, err)))
		s = err ? err->status : AB_ENUM;
	t->waves = cfg->waves;
#ifdef _OPENMP
	int threads = omp_get_max_threads();
#else
	int threads = 1;
#endif
	for (int i = 0; s == AB_OK && i < cfg->nships; i++) {
		t->ship[i] = cfg->ship[i].def;
		if (cfg->waves.kind == WAVES_CALM)
			continue;
		int src = world_wave_table_source(cfg, i);
		if (src != i && t->wave[src]) {
			t->shared = 1;
			continue;
		}
		if (!(t->wave[i] = world_wave_table_create(cfg, i, threads, err)))
			s = err ? err->status : AB_ENUM;
	}
	ab_free(cfg);
	if (s != AB_OK) {
		run_tables_destroy(t);
		return NULL;
	}
	return t;
}

void run_tables_destroy(run_tables *t)
{
	if (!t)
		return;
	nt_table_destroy(t->nt);
	for (int i = 0; i < WORLD_MAX_SHIPS; i++)
		wload_destroy(t->wave[i]);
	ab_free(t);
}

int run_tables_needed(const struct scenario *sc)
{
	return (sc->nships == 2 && sc->inter.enabled) || sc->env.waves.enabled || sc->env.sea.enabled;
}

const nt_table *run_tables_nt(const run_tables *t)
{
	return t ? t->nt : NULL;
}

/* The tables' wave loads fit ship i of cfg: the same ship, and waves that differ at most
 * in their heading and height (the tables are per unit amplitude squared or Hs squared,
 * and over the whole circle of encounter angles). */
static const wload *table_of(const run_tables *t, int i)
{
	return i > 0 && t->shared ? t->wave[0] : t->wave[i];
}

static int waves_fit(const run_tables *t, const struct world_config *cfg, int i)
{
	const struct waves_def *a = &t->waves, *b = &cfg->waves;
	return table_of(t, i) && a->kind == b->kind && a->omega == b->omega && a->spectrum == b->spectrum &&
	       a->tp == b->tp && a->gamma == b->gamma && a->spreading == b->spreading && a->headings == b->headings &&
	       a->speeds == b->speeds && a->speed_max == b->speed_max &&
	       !memcmp(&t->ship[i], &cfg->ship[i].def, sizeof t->ship[i]);
}

/* ---- where a run goes: a trace, or its metrics streamed ---------------------------------
 * Without a trace (a sweep) the metrics are streamed in the order metrics_compute takes a
 * trace's arrays in, the events up to a sample's time before that sample: the world gives
 * a sample and then the events of the same instant (a failure due at the start), so each
 * sample is held until the next one comes (or the run ends) and the events that came
 * meanwhile go first when they are not later than it. Times only grow along a run, so
 * this is the trace's order exactly, and a run without a trace gives its metrics to the
 * bit. Workload: a few events between two samples; the queue grows when there are more. */
struct sink {
	trace *tr;                   /* borrowed; NULL: streamed into acc */
	struct metrics_acc acc;
	struct world_sample held;    /* the last sample, not fed yet */
	int has_held;                /* [-] */
	struct world_event *ev;      /* events waiting: nev of cap, in the order they came */
	size_t nev, cap;
	int oom;                     /* [-] an event could not be kept */
	struct world_recorder rec;
};

/* The events waiting up to time t (in their order, stopping at the first later one), then
 * the held sample. */
static void sink_flush(struct sink *k)
{
	size_t j = 0;
	for (; j < k->nev && k->ev[j].t <= k->held.t; j++)
		metrics_event(&k->acc, &k->ev[j]);
	if (j > 0 && j < k->nev) /* none waiting: ev may be NULL, which memmove may not take */
		memmove(k->ev, k->ev + j, (k->nev - j) * sizeof *k->ev);
	k->nev -= j;
	metrics_sample(&k->acc, &k->held);
	k->has_held = 0;
}

static void sink_sample(void *ctx, const struct world_sample *s)
{
	struct sink *k = ctx;
	if (k->has_held)
		sink_flush(k);
	k->held = *s;
	k->has_held = 1;
}

static void sink_event(void *ctx, const struct world_event *e)
{
	struct sink *k = ctx;
	if (k->nev == k->cap) {
		size_t cap = k->cap ? 2 * k->cap : 8;
		struct world_event *ev = ab_realloc(k->ev, cap * sizeof *ev);
		if (!ev) {
			k->oom = 1;
			return;
		}
		k->ev = ev;
		k->cap = cap;
	}
	k->ev[k->nev++] = *e;
}

static void sink_init(struct sink *k, const struct scenario *sc, trace *tr)
{
	memset(k, 0, sizeof *k);
	k->tr = tr;
	struct metrics_config mc;
	run_metrics_config(sc, &mc);
	metrics_begin(&k->acc, &mc);
	k->rec = (struct world_recorder){k, sink_sample, sink_event, 1};
}

static const struct world_recorder *sink_recorder(struct sink *k)
{
	return k->tr ? trace_recorder(k->tr) : &k->rec;
}

/* AB_ENOMEM when something could not be kept. */
static ab_status sink_status(const struct sink *k)
{
	return k->tr ? trace_status(k->tr) : k->oom ? AB_ENOMEM : AB_OK;
}

/* The metrics of what the sink took in (nothing when the world could not be built). */
static void sink_metrics(struct sink *k, const struct scenario *sc, struct metrics *m)
{
	if (k->tr) {
		struct metrics_config mc;
		run_metrics_config(sc, &mc);
		metrics_compute(&mc, trace_samples(k->tr), trace_nsamples(k->tr), trace_events(k->tr),
		                trace_nevents(k->tr), m);
		return;
	}
	if (k->has_held)
		sink_flush(k);
	for (size_t j = 0; j < k->nev; j++)
		metrics_event(&k->acc, &k->ev[j]);
	k->nev = 0;
	metrics_end(&k->acc, m);
}

static void sink_free(struct sink *k)
{
	ab_free(k->ev);
	k->ev = NULL;
	k->nev = k->cap = 0;
}

/* A start the world refuses (the ships overlap) is about the second ship's `initial:`:
 * the error points there when the loader kept its position. */
static void position_refusal(const struct scenario *sc, ab_error *err)
{
	const struct scenario_ship *b = &sc->ships[sc->nships - 1];
	if (!err || err->status != AB_EINPUT || err->file[0] || !b->init_file[0])
		return;
	char msg[sizeof err->msg], field[96];
	ab_strlcpy(msg, err->msg, sizeof msg);
	ab_format(field, sizeof field, "ships.%s.initial", b->id);
	(void)ab_fail_at(err, AB_EINPUT, b->init_file, b->init_line, b->init_col, field, "%s", msg);
}

/* A recorder feeding the trace and the caller's tap. */
struct both {
	const struct world_recorder *a, *b;
};

static void both_sample(void *ctx, const struct world_sample *s)
{
	const struct both *r = ctx;
	r->a->sample(r->a->ctx, s);
	if (r->b && r->b->sample)
		r->b->sample(r->b->ctx, s);
}

static void both_event(void *ctx, const struct world_event *e)
{
	const struct both *r = ctx;
	r->a->event(r->a->ctx, e);
	if (r->b && r->b->event)
		r->b->event(r->b->ctx, e);
}

world *run_world_make(const struct scenario *sc, const run_tables *table, ab_error *err)
{
	struct world_config *cfg = ab_calloc(1, sizeof *cfg);
	if (!cfg) {
		ab_fail(err, AB_ENOMEM, "out of memory");
		return NULL;
	}
	world *w = NULL;
	if (run_world_config(sc, cfg, err) == AB_OK) {
		cfg->table = run_tables_nt(table);
		for (int i = 0; table && i < cfg->nships; i++)
			if (waves_fit(table, cfg, i))
				cfg->wave_table[i] = table_of(table, i);
		if (!(w = world_create(cfg, err)))
			position_refusal(sc, err);
	}
	ab_free(cfg);
	return w;
}

static void limit(struct run_verdict *v, const char *name, double value, double lim, int pass, const char *fmt,
                  ...) AB_PRINTF(6, 7);
static void limit(struct run_verdict *v, const char *name, double value, double lim, int pass, const char *fmt, ...)
{
	if (v->n >= RUN_MAX_LIMITS)
		return;
	struct run_limit *l = &v->lim[v->n];
	ab_strlcpy(l->name, name, sizeof l->name);
	l->value = value;
	l->limit = lim;
	l->pass = pass;
	va_list ap;
	va_start(ap, fmt);
	char text[sizeof l->text];
	vsnprintf(text, sizeof text, fmt, ap);
	va_end(ap);
	ab_strlcpy(l->text, text, sizeof l->text);
	if (!pass && v->failed < 0)
		v->failed = v->n;
	v->pass &= pass;
	v->n++;
}

void run_judge(const struct scenario *sc, const struct metrics *m, struct run_verdict *v)
{
	memset(v, 0, sizeof *v);
	v->pass = 1;
	v->failed = -1;
	const struct scenario_safety *sf = &sc->safety;
	int two = sc->nships > 1;
	if (two && m->contact)
		limit(v, "contact", 1.0, 0.0, 0, "the hulls touched at %.1f s", m->contact_time);
	else if (two)
		limit(v, "contact", 0.0, 0.0, 1, "no contact");
	if (two && sf->given)
		limit(v, "safety.min_clearance", m->min_clearance, sf->min_clearance,
		      !(m->min_clearance < sf->min_clearance), "least clearance %.1f m at %.0f s, at least %.1f m",
		      m->min_clearance, m->min_clearance_time, sf->min_clearance);
	if (isfinite(sf->rudder_margin)) {
		double worst = AB_INF;
		int k = 0;
		for (size_t i = 0; i < sc->nships; i++)
			if (m->ship[i].rudder_margin_normal < worst) {
				worst = m->ship[i].rudder_margin_normal;
				k = (int)i;
			}
		limit(v, "safety.rudder_margin", worst, sf->rudder_margin, !(worst < sf->rudder_margin),
		      "rudder margin of %s %.0f %% (largest rudder %.1f deg before a failure), at least %.0f %%",
		      sc->ships[k].id, 100.0 * worst, m->ship[k].max_rudder_normal / AB_DEG, 100.0 * sf->rudder_margin);
	}
	if (two && isfinite(sf->time_to_react)) {
		double worst = AB_INF;
		int k = -1;
		for (size_t i = 0; i < sc->nships; i++) {
			const struct metrics_failure *f = &m->after[i];
			if (isfinite(f->time) && isfinite(f->time_to_limit) && f->time_to_limit < worst) {
				worst = f->time_to_limit;
				k = (int)i;
			}
		}
		if (k >= 0)
			limit(v, "safety.time_to_react", worst, sf->time_to_react, !(worst < sf->time_to_react),
			      "%.0f s from the failure of %s until the clearance fell below %.1f m, at least %.0f s", worst,
			      sc->ships[k].id, sf->min_clearance, sf->time_to_react);
		else
			limit(v, "safety.time_to_react", AB_INF, sf->time_to_react, 1,
			      "the clearance never fell below %.1f m after a failure", sf->min_clearance);
	}
}

/* The earliest time a crew reacts in sc [s]: each ship's first configured failure plus
 * its shortest delay; NaN when no ship has a reaction. */
static double first_reaction(const struct scenario *sc)
{
	double t = AB_NAN;
	for (size_t i = 0; i < sc->nships; i++) {
		const struct ctl_failures *f = &sc->ships[i].fail;
		double tf = AB_INF, d = AB_INF;
		for (int k = 0; k < FAILURE_NKINDS; k++)
			if (failure_time(f, k) < tf)
				tf = failure_time(f, k);
		for (size_t k = 0; k < f->nreactions; k++)
			d = fmin(d, f->reaction[k].delay);
		if (isfinite(tf) && isfinite(d) && !(tf + d >= t))
			t = tf + d;
	}
	return t;
}

/* Feeds the samples and events before t_stop on to another recorder (the main trace and
 * the tap, while the run without reactions is the run with them). */
struct before {
	const struct world_recorder *own, *also;
	double t_stop;
};

static void before_sample(void *ctx, const struct world_sample *s)
{
	const struct before *b = ctx;
	b->own->sample(b->own->ctx, s);
	if (s->t < b->t_stop)
		b->also->sample(b->also->ctx, s);
}

static void before_event(void *ctx, const struct world_event *e)
{
	const struct before *b = ctx;
	b->own->event(b->own->ctx, e);
	if (e->t <= b->t_stop) /* a failure at the branch time is the branch's past */
		b->also->event(b->also->ctx, e);
}

/* The run with reactions: the same failures without them up to the first reaction (into
 * tr too), snapshot there, on without them to the end (res->without), and from the
 * snapshot with them to the end (tr). */
static ab_status run_with_reactions(const struct scenario *sc, world *w, const run_tables *table,
                                    const struct world_recorder *rec, double t_r, trace *keep, struct run_result *res,
                                    ab_error *err)
{
	struct scenario *bare = ab_malloc(sizeof *bare);
	struct sink alone_sink, *alone = &alone_sink;
	ab_status s = bare ? AB_OK : ab_fail(err, AB_ENOMEM, "out of memory");
	if (s == AB_OK) {
		*bare = *sc;
		for (size_t i = 0; i < bare->nships; i++)
			bare->ships[i].fail.nreactions = 0;
	}
	sink_init(alone, bare ? bare : sc, keep); /* without a trace to keep it in: streamed */
	world *wb = s == AB_OK ? run_world_make(bare, table, err) : NULL;
	if (s == AB_OK && !wb)
		s = err && err->status ? err->status : AB_ENOMEM;
	struct world_snapshot *snap = s == AB_OK ? ab_malloc(sizeof *snap) : NULL;
	if (s == AB_OK && !snap)
		s = ab_fail(err, AB_ENOMEM, "out of memory");
	if (s == AB_OK) {
		struct before b = {sink_recorder(alone), rec, t_r};
		struct world_recorder r2 = {&b, before_sample, before_event, b.own->lean && rec->lean};
		s = world_advance(wb, t_r, &r2, err);
		if (s == AB_OK) {
			world_save(wb, snap);
			ab_status sb = world_run(wb, sink_recorder(alone), err);
			res->rhs_evals += world_rhs_evals(wb);
			if (sb == AB_OK || sb == AB_CONTACT) {
				res->has_without = 1;
				res->t_branch = t_r;
				sink_metrics(alone, bare, &res->without);
				run_judge(bare, &res->without, &res->without_verdict);
			}
			s = world_restore(w, snap, err);
			if (s == AB_OK)
				s = world_run(w, rec, err);
		}
		/* the reactions' time is past the end, or the run stopped before it (contact) */
		if (s == AB_OK && !(world_time(wb) >= t_r))
			s = world_run(w, rec, err);
		if (sink_status(alone) && (s == AB_OK || s == AB_CONTACT))
			s = ab_fail(err, AB_ENOMEM, "out of memory recording the run without the reactions");
	}
	world_destroy(wb);
	sink_free(alone);
	ab_free(snap);
	ab_free(bare);
	return s;
}

ab_status run_execute(const struct scenario *sc, const run_tables *table, const struct run_hooks *hooks, trace *tr,
                      struct run_result *res, ab_error *err)
{
	struct run_result local;
	if (!res)
		res = &local;
	memset(res, 0, sizeof *res);
	struct sink main_sink, *main = &main_sink;
	sink_init(main, sc, tr);
	world *w = run_world_make(sc, table, err);
	ab_status s = w ? AB_OK : (err && err->status ? err->status : AB_EINPUT);
	if (s == AB_OK && hooks && hooks->before)
		s = hooks->before(hooks->ctx, err);
	res->world = w ? AB_OK : s;
	if (s == AB_OK) {
		struct both rec2 = {sink_recorder(main), hooks ? hooks->tap : NULL};
		struct world_recorder rec = {&rec2, both_sample, both_event,
		                             rec2.a->lean && (!rec2.b || !rec2.b->sample || rec2.b->lean)};
		double t_r = first_reaction(sc);
		if (isfinite(t_r) && t_r > 0.0 && t_r < sc->duration)
			s = run_with_reactions(sc, w, table, &rec, t_r, hooks ? hooks->without : NULL, res, err);
		else
			s = world_run(w, &rec, err);
		res->world = s;
		res->ran = 1;
		res->rhs_evals += world_rhs_evals(w);
		if (sink_status(main) && (s == AB_OK || s == AB_CONTACT))
			s = ab_fail(err, AB_ENOMEM, "out of memory recording the run at t = %.6g s", world_time(w));
	}
	world_destroy(w);
	sink_metrics(main, sc, &res->m);
	run_judge(sc, &res->m, &res->verdict);
	sink_free(main);
	return s;
}

ab_status run_scenario(const struct scenario *sc, const run_tables *table, trace *tr, struct metrics *m, long *rhs,
                       ab_error *err)
{
	struct run_result r;
	ab_status s = run_execute(sc, table, NULL, tr, &r, err);
	if (m)
		*m = r.m;
	if (rhs)
		*rhs = r.rhs_evals;
	return s;
}
