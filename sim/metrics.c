/*
 * metrics.c - the run's measures from its samples and events.
 *
 * Layer 5 (world). One pass over the samples for the extremes and the station errors;
 * the events for contact and the UNREP phases. Pure; must not integrate or print.
 */
#include "metrics.h"

#include <math.h>
#include <string.h>

#include "ctl.h"
#include "failure.h"

int metrics_overtaking(const double *a, const double *b)
{
	double dx = a[SX_X] - b[SX_X], dy = a[SX_Y] - b[SX_Y];
	/* relative bearing of a from b's heading; COLREG Rule 13: more than 22.5 deg abaft
	 * the beam is |bearing| > 112.5 deg */
	double bearing = ctl_ssa(atan2(dy, dx) - b[SX_PSI]);
	double va[2] = {a[SX_U] * cos(a[SX_PSI]) - a[SX_V] * sin(a[SX_PSI]), a[SX_U] * sin(a[SX_PSI]) + a[SX_V] * cos(a[SX_PSI])};
	double vb[2] = {b[SX_U] * cos(b[SX_PSI]) - b[SX_V] * sin(b[SX_PSI]), b[SX_U] * sin(b[SX_PSI]) + b[SX_V] * cos(b[SX_PSI])};
	double closing = dx * (va[0] - vb[0]) + dy * (va[1] - vb[1]);
	return fabs(bearing) > 112.5 * AB_DEG && closing < 0.0;
}

static void colreg(const struct metrics_config *mc, const struct world_sample *s0, struct metrics *o)
{
	if (mc->nships < 2) {
		ab_strlcpy(o->colreg, "one ship", sizeof o->colreg);
		return;
	}
	const double *a = s0->s[0].x, *b = s0->s[1].x;
	if (metrics_overtaking(a, b))
		ab_format(o->colreg, sizeof o->colreg, "overtaking: %s overtakes %s (Rule 13)", mc->id[0], mc->id[1]);
	else if (metrics_overtaking(b, a))
		ab_format(o->colreg, sizeof o->colreg, "overtaking: %s overtakes %s (Rule 13)", mc->id[1], mc->id[0]);
	else
		ab_strlcpy(o->colreg, "not an overtaking situation", sizeof o->colreg);
}

static void cpa_predicted(const struct world_sample *s0, struct metrics *o)
{
	const double *a = s0->s[0].x, *b = s0->s[1].x;
	double px = b[SX_X] - a[SX_X], py = b[SX_Y] - a[SX_Y];
	/* velocities over ground, the sway velocity included (a drifting ship's track) */
	double vx = b[SX_U] * cos(b[SX_PSI]) - b[SX_V] * sin(b[SX_PSI]) - (a[SX_U] * cos(a[SX_PSI]) - a[SX_V] * sin(a[SX_PSI]));
	double vy = b[SX_U] * sin(b[SX_PSI]) + b[SX_V] * cos(b[SX_PSI]) - (a[SX_U] * sin(a[SX_PSI]) + a[SX_V] * cos(a[SX_PSI]));
	double v2 = vx * vx + vy * vy;
	/* TCPA = -(p . v)/|v|^2, DCPA = |p + v TCPA|; undefined when not closing or parallel */
	double t = v2 > 1e-12 ? -(px * vx + py * vy) / v2 : AB_NAN;
	o->tcpa_predicted = t > 0 ? t : AB_NAN;
	o->cpa_predicted = t > 0 ? hypot(px + vx * t, py + vy * t) : hypot(px, py);
}

/* Lateral offset of ship b from ship a's centreline, in a's axes (+ to port). */
static double offset(const double *a, const double *b)
{
	return -(b[SX_X] - a[SX_X]) * sin(a[SX_PSI]) + (b[SX_Y] - a[SX_Y]) * cos(a[SX_PSI]);
}

int metrics_is_failure(const char *kind)
{
	for (int i = 0; i < FAILURE_NKINDS; i++)
		if (!strcmp(kind, failure_kind_name(i)))
			return 1;
	return 0;
}

void metrics_begin(struct metrics_acc *a, const struct metrics_config *mc)
{
	memset(a, 0, sizeof *a);
	a->mc = *mc;
	struct metrics *o = &a->m;
	o->contact_time = o->min_clearance_time = o->tcpa = o->ks_clearance = AB_NAN;
	o->time_to_station = o->time_alongside = o->rms_clearance_error = o->time_to_clear = AB_NAN;
	o->cpa_predicted = o->tcpa_predicted = AB_NAN;
	o->failure_time = o->time_to_contact = AB_NAN;
	o->min_clearance = o->min_seed_clearance = o->cpa = AB_INF;
	for (int k = 0; k < WORLD_MAX_SHIPS; k++) {
		o->ship[k].mean_rudder_station = AB_NAN;
		struct metrics_failure *f = &o->after[k];
		f->time = f->reaction_time = f->min_clearance_time = f->time_to_limit = f->time_to_contact = AB_NAN;
		f->min_clearance = AB_INF;
	}
	a->t_dis = AB_NAN;
}

/* The rudder and the interaction peaks of each ship. */
static void ship_extremes(struct metrics_acc *a, const struct world_sample *s)
{
	for (int k = 0; k < a->mc.nships; k++) {
		const struct world_ship_sample *w = &s->s[k];
		struct metrics_ship *m = &a->m.ship[k];
		m->max_rudder = fmax(m->max_rudder, fabs(w->x[SX_DELTA]));
		if (isnan(a->m.failure_time))
			m->max_rudder_normal = fmax(m->max_rudder_normal, fabs(w->x[SX_DELTA]));
		m->peak_y = fmax(m->peak_y, fabs(w->ext.Y));
		m->peak_n = fmax(m->peak_n, fabs(w->ext.N));
		if (a->n > 0 && s->t > a->last.t) {
			double rate = (w->x[SX_DELTA] - a->last.s[k].x[SX_DELTA]) / (s->t - a->last.t);
			m->max_rudder_rate = fmax(m->max_rudder_rate, fabs(rate));
			a->rr2[k] += rate * rate;
			a->nrr[k]++;
		}
		if (isfinite(w->o.psi_ref)) {
			double e = ctl_ssa(w->x[SX_PSI] - w->o.psi_ref);
			a->he2[k] += e * e;
			a->nhe[k]++;
		}
	}
}

/* The smooth least clearance: a time-weighted log-sum-exp kept relative to a reference
 * that follows the least value, so that no exponent overflows (docs/studies.md §4). */
static void ks_sample(struct metrics_acc *a, const struct world_sample *s)
{
	double rho = a->mc.ks_rho > 0.0 ? a->mc.ks_rho : 1.0;
	double dt = a->n > 0 ? s->t - a->last.t : 0.0;
	if (!isfinite(s->clearance))
		return;
	if (a->ks_t == 0.0 && a->ks_sum == 0.0) {
		a->ks_ref = s->clearance;
		a->ks_sum = 0.0;
	}
	if (s->clearance < a->ks_ref) {
		a->ks_sum *= exp(-rho * (a->ks_ref - s->clearance));
		a->ks_ref = s->clearance;
	}
	/* each sample stands for the time since the previous (the first for a moment) */
	double w = a->n > 0 ? dt : 1e-9;
	a->ks_sum += w * exp(-rho * (s->clearance - a->ks_ref));
	a->ks_t += w;
}

/* After a ship's failure: the least clearance, and when it first fell below the limit
 * (interpolated between the samples that bracket it). */
static void after_failure(struct metrics_acc *a, const struct world_sample *s)
{
	for (int k = 0; k < a->mc.nships; k++) {
		struct metrics_failure *f = &a->m.after[k];
		if (isnan(f->time) || s->t < f->time)
			continue;
		if (s->clearance < f->min_clearance) {
			f->min_clearance = s->clearance;
			f->min_clearance_time = s->t;
		}
		double lim = a->mc.min_clearance;
		if (isnan(f->time_to_limit) && s->clearance < lim) {
			double t = s->t;
			if (a->n > 0 && a->last.t >= f->time && a->last.clearance >= lim && a->last.clearance > s->clearance)
				t = a->last.t + (s->t - a->last.t) * (a->last.clearance - lim) / (a->last.clearance - s->clearance);
			f->time_to_limit = t - f->time;
		}
	}
}

/* How far ship p's midship is ahead of ship g's along g's heading [m]. */
static double ahead_of(const struct world_sample *s, int p, int g)
{
	const double *a = s->s[p].x, *b = s->s[g].x;
	return (a[SX_X] - b[SX_X]) * cos(b[SX_PSI]) + (a[SX_Y] - b[SX_Y]) * sin(b[SX_PSI]);
}

/* The UNREP phases are those of ctl_unrep.c: 2 station, 3 disengaging. */
static void unrep_sample(struct metrics_acc *a, const struct world_sample *s)
{
	struct metrics *o = &a->m;
	int app = a->mc.role[0] == METRICS_APPROACH ? 0 : 1, gd = 1 - app;
	/* on station: from reaching it until disengaging or the first failure (after which
	 * the crew may break away: not a station-keeping error) */
	if (isfinite(o->time_to_station) && s->t >= o->time_to_station && !(s->t > a->t_dis) &&
	    !(s->t > o->failure_time)) {
		double e = s->clearance - a->mc.unrep_clearance;
		a->sq += e * e;
		a->rudder_sum += s->s[app].x[SX_DELTA];
		a->nstation++;
	}
	if (isfinite(a->t_dis) && s->t > a->t_dis && isnan(o->time_to_clear)) {
		double clear = 0.5 * (a->mc.lpp[0] + a->mc.lpp[1]), now = ahead_of(s, app, gd);
		if (now > clear) {
			/* interpolated between the samples that bracket it: a time that moves smoothly
			 * with the design, for the studies */
			double t = s->t;
			if (a->n > 0 && a->last.t >= a->t_dis) {
				double before = ahead_of(&a->last, app, gd);
				if (before <= clear && now > before)
					t = a->last.t + (s->t - a->last.t) * (clear - before) / (now - before);
			}
			o->time_to_clear = t - a->t_dis;
		}
	}
}

void metrics_sample(struct metrics_acc *a, const struct world_sample *s)
{
	struct metrics *o = &a->m;
	if (a->n == 0)
		a->first = *s;
	ship_extremes(a, s);
	if (a->mc.nships >= 2) {
		const double *p = s->s[0].x, *q = s->s[1].x;
		double eta = offset(p, q);
		if (s->clearance < o->min_clearance) {
			o->min_clearance = s->clearance;
			o->min_clearance_time = s->t;
			double y = s->s[0].ext.Y;
			o->min_clearance_phase = y == 0.0 ? 0 : (y * eta > 0 ? 1 : -1);
		}
		o->min_seed_clearance = fmin(o->min_seed_clearance, fabs(eta) - 0.5 * (a->mc.beam[0] + a->mc.beam[1]));
		double d = hypot(q[SX_X] - p[SX_X], q[SX_Y] - p[SX_Y]);
		if (d < o->cpa) {
			o->cpa = d;
			o->tcpa = s->t;
		}
		after_failure(a, s);
		ks_sample(a, s);
		if (isfinite(a->mc.unrep_clearance))
			unrep_sample(a, s);
	}
	o->duration = s->t;
	a->last = *s;
	a->n++;
}

void metrics_event(struct metrics_acc *a, const struct world_event *e)
{
	struct metrics *o = &a->m;
	if (!strcmp(e->kind, "contact") && !o->contact) {
		o->contact = 1;
		o->contact_time = e->t;
		ab_strlcpy(o->contact_text, e->text, sizeof o->contact_text);
		for (int k = 0; k < WORLD_MAX_SHIPS; k++)
			if (isfinite(o->after[k].time) && e->t >= o->after[k].time)
				o->after[k].time_to_contact = e->t - o->after[k].time;
	}
	if (metrics_is_failure(e->kind)) {
		if (isnan(o->failure_time))
			o->failure_time = e->t;
		if (e->ship >= 0 && e->ship < WORLD_MAX_SHIPS && isnan(o->after[e->ship].time))
			o->after[e->ship].time = e->t;
	}
	if (!strcmp(e->kind, "reaction") && e->ship >= 0 && e->ship < WORLD_MAX_SHIPS &&
	    isnan(o->after[e->ship].reaction_time))
		o->after[e->ship].reaction_time = e->t;
	if (!strcmp(e->kind, "phase") && isfinite(a->mc.unrep_clearance)) {
		if ((int)e->value == 2 && isnan(o->time_to_station))
			o->time_to_station = e->t;
		if ((int)e->value == 3 && isnan(a->t_dis))
			a->t_dis = e->t;
	}
}

void metrics_end(struct metrics_acc *a, struct metrics *out)
{
	struct metrics *o = &a->m;
	if (a->n == 0) {
		/* nothing was run: nothing measured */
		o->min_clearance = o->min_seed_clearance = o->cpa = AB_NAN;
		for (int k = 0; k < WORLD_MAX_SHIPS; k++)
			o->after[k].min_clearance = AB_NAN;
		*out = *o;
		return;
	}
	for (int k = 0; k < a->mc.nships; k++) {
		o->ship[k].rudder_margin = 1.0 - o->ship[k].max_rudder / a->mc.max_angle[k];
		o->ship[k].rudder_margin_normal = 1.0 - o->ship[k].max_rudder_normal / a->mc.max_angle[k];
		o->ship[k].ms_heading_error = a->nhe[k] ? a->he2[k] / (double)a->nhe[k] : AB_NAN;
		o->ship[k].ms_rudder_rate = a->nrr[k] ? a->rr2[k] / (double)a->nrr[k] : 0.0;
	}
	double rho = a->mc.ks_rho > 0.0 ? a->mc.ks_rho : 1.0;
	o->ks_clearance = a->ks_t > 0.0 ? a->ks_ref - log(a->ks_sum / a->ks_t) / rho : AB_NAN;
	colreg(&a->mc, &a->first, o);
	if (a->mc.nships < 2) {
		o->min_clearance = o->min_seed_clearance = o->cpa = AB_NAN;
	} else {
		cpa_predicted(&a->first, o);
		/* the time left to the crew after a failure (docs/theory/safety.md §4) */
		if (o->contact && o->contact_time >= o->failure_time)
			o->time_to_contact = o->contact_time - o->failure_time;
		if (isfinite(a->mc.unrep_clearance)) {
			double t_off = isfinite(a->t_dis) ? a->t_dis : a->last.t;
			if (o->failure_time < t_off)
				t_off = o->failure_time;
			o->time_alongside = isfinite(o->time_to_station) ? t_off - o->time_to_station : AB_NAN;
			int app = a->mc.role[0] == METRICS_APPROACH ? 0 : 1;
			o->rms_clearance_error = a->nstation ? sqrt(a->sq / (double)a->nstation) : AB_NAN;
			o->ship[app].mean_rudder_station = a->nstation ? a->rudder_sum / (double)a->nstation : AB_NAN;
		}
	}
	for (int k = 0; k < WORLD_MAX_SHIPS; k++)
		if (!isfinite(o->after[k].min_clearance))
			o->after[k].min_clearance = AB_NAN;
	*out = *o;
}

static void rec_sample(void *ctx, const struct world_sample *s)
{
	metrics_sample(ctx, s);
}

static void rec_event(void *ctx, const struct world_event *e)
{
	metrics_event(ctx, e);
}

struct world_recorder metrics_recorder(struct metrics_acc *a)
{
	return (struct world_recorder){a, rec_sample, rec_event, 1};
}

void metrics_compute(const struct metrics_config *mc, const struct world_sample *s, size_t n,
                     const struct world_event *ev, size_t nev, struct metrics *out)
{
	struct metrics_acc a;
	metrics_begin(&a, mc);
	size_t j = 0;
	for (size_t i = 0; i < n; i++) {
		for (; j < nev && ev[j].t <= s[i].t; j++)
			metrics_event(&a, &ev[j]);
		metrics_sample(&a, &s[i]);
	}
	for (; j < nev; j++)
		metrics_event(&a, &ev[j]);
	metrics_end(&a, out);
}
