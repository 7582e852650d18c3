/*
 * design.c - design variables as scenario paths.
 *
 * Layer 6 (opt). Reads and writes scenario fields through the schema's path look-up, so
 * a study varies exactly what --set would change. Must not run anything or print.
 */
#include "design.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The field at path and the address of its value in sc (a quantity). */
static ab_status field(struct scenario *sc, const char *path, const schema_field **f, double **v, ab_error *err)
{
	void *p = NULL;
	ab_status s = schema_lookup(&scenario_schema, sc, path, f, &p, err);
	if (s)
		return s;
	if ((*f)->type != ST_QTY)
		return ab_fail(err, AB_EUSAGE, "%s is not a quantity; a study varies quantities", path);
	*v = p;
	return AB_OK;
}

/* AB_EINPUT when path is the x, y (or the heading it takes) of a ship placed from the
 * other one: those are derived, and a study varies what they come from. */
static ab_status placed(const struct scenario *sc, const char *path, ab_error *err)
{
	for (size_t i = 0; i < sc->nships; i++) {
		const struct scenario_ship *e = &sc->ships[i];
		if (!e->init.relative_to[0])
			continue;
		static const char *const derived[] = {"x", "y", "heading"};
		for (int k = 0; k < 3; k++) {
			char p[SCHEMA_KEYLEN + 32];
			snprintf(p, sizeof p, "ships.%s.initial.%s", e->id, derived[k]);
			if ((k < 2 || e->init.same_heading) && !strcmp(path, p))
				return ab_fail(err, AB_EINPUT,
				               "%s: ship %s is placed relative to %s; vary initial.clearance, initial.separation or "
				               "initial.stagger instead",
				               path, e->id, e->init.relative_to);
		}
	}
	return AB_OK;
}

ab_status design_get(const struct scenario *sc, const char *path, double *v, units_dim *dim, ab_error *err)
{
	const schema_field *f = NULL;
	double *p = NULL;
	/* the look-up does not write: the cast keeps schema_lookup's one signature */
	ab_status s = field((struct scenario *)sc, path, &f, &p, err);
	if (s)
		return s;
	*v = *p;
	if (dim)
		*dim = f->dim;
	return AB_OK;
}

ab_status design_init(struct design *d, const struct scenario *sc, const struct study_var *v, size_t n,
                      ab_error *err)
{
	memset(d, 0, sizeof *d);
	if (n == 0 || n > STUDY_MAX_VARS)
		return ab_fail(err, AB_EINPUT, "a study needs 1 to %d design variables, not %zu", STUDY_MAX_VARS, n);
	for (size_t i = 0; i < n; i++) {
		double now;
		ab_status s = design_get(sc, v[i].path, &now, &d->dim[i], err);
		if (s) {
			/* the look-up's message, prefixed (formatting err->msg into itself would read
			 * what it overwrites; err may be NULL) */
			ab_error_prefix(err, "study.vary[%zu]", i);
			if (err)
				err->status = AB_EINPUT;
			return AB_EINPUT;
		}
		ab_status sp = placed(sc, v[i].path, err);
		if (sp)
			return sp;
		ab_strlcpy(d->path[i], v[i].path, sizeof d->path[i]);
		d->lo[i] = fmin(v[i].lo, v[i].hi);
		d->hi[i] = fmax(v[i].lo, v[i].hi);
		d->x0[i] = isfinite(v[i].x0) ? v[i].x0 : now;
		if (!(d->hi[i] > d->lo[i]))
			return ab_fail(err, AB_EINPUT, "study.vary[%zu] (%s): the bounds %s and %s are equal", i, v[i].path,
			               v[i].from, v[i].to);
		if (!(d->x0[i] >= d->lo[i] && d->x0[i] <= d->hi[i])) {
			/* the scenario's own value outside the bounds: start in the middle */
			if (isfinite(v[i].x0))
				return ab_fail(err, AB_EINPUT, "study.vary[%zu] (%s): the start %s is outside %s to %s", i,
				               v[i].path, v[i].start, v[i].from, v[i].to);
			d->x0[i] = 0.5 * (d->lo[i] + d->hi[i]);
		}
	}
	d->n = n;
	return AB_OK;
}

ab_status design_apply(const struct design *d, const double *x, struct scenario *sc, ab_error *err)
{
	for (size_t i = 0; i < d->n; i++) {
		const schema_field *f = NULL;
		double *p = NULL;
		ab_status s = field(sc, d->path[i], &f, &p, err);
		if (s)
			return s;
		char buf[64];
		if (((f->flags & SF_RANGE) && !(x[i] >= f->min && x[i] <= f->max)) || ((f->flags & SF_POSITIVE) && !(x[i] > 0)))
			return ab_fail(err, AB_EINPUT, "%s = %s is outside the field's range", d->path[i],
			               design_format(d, i, x[i], buf, sizeof buf));
		*p = x[i];
	}
	scenario_place(sc); /* a ship placed from the other follows it */
	return AB_OK;
}

char *design_format(const struct design *d, size_t i, double x, char *buf, size_t n)
{
	return units_format(x, d->dim[i], buf, n);
}

double design_snap(const struct design *d, size_t i, double x, int dir)
{
	double f;
	char sym[48];
	units_shown(d->dim[i], &f, sym, sizeof sym);
	double range = (d->hi[i] - d->lo[i]) / f;
	if (!(range > 0.0) || !isfinite(x))
		return x;
	double step = pow(10.0, floor(log10(range)) - 3.0), v = x / f / step;
	v = dir > 0 ? ceil(v - 1e-9) : dir < 0 ? floor(v + 1e-9) : nearbyint(v);
	/* the decimal text of the rounded value, read back: exactly what a --set gives */
	char text[64];
	int digits = (int)fmax(0.0, -floor(log10(step) + 0.5));
	snprintf(text, sizeof text, "%.*f", digits, v * step);
	double y = strtod(text, NULL) * f;
	return fmin(d->hi[i], fmax(d->lo[i], y));
}
