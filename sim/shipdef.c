/*
 * shipdef.c - what a ship file may leave out, derived from what it gives.
 *
 * Layer 1 (geometry and particulars). Every derivation here is stated with its source in
 * docs/theory/hull.md. Must not model forces or time; no allocation.
 */
#include "shipdef.h"

#include <math.h>
#include <string.h>

#include "hull.h"

/* Largest relative disagreement allowed between the sections' volume and the
 * displacement: tables read off a lines plan rarely disagree by more than a few
 * per cent; 10 % means a wrong unit or a wrong table (docs/input-files.md). */
#define SHIPDEF_VOLUME_TOL 0.10

/* Largest disagreement allowed between a section's area from the offsets and the
 * sectional-area curve at its station, as a fraction of the largest area: two readings
 * of one lines plan agree to a few per cent of the midship area; 5 % apart is another
 * hull, a wrong unit or a shifted station (docs/theory/hull.md §7). */
#define SHIPDEF_OFFSETS_TOL 0.05

/* Displaced volume [m^3] = mass / rho. */
static double shipdef_volume(const struct ship_def *sd)
{
	return sd->p.mass / sd->p.rho;
}

static ab_status fail_field(ab_error *err, const char *field, const char *fmt, double a, double b)
{
	ab_fail(err, AB_EINPUT, fmt, a, b);
	ab_strlcpy(err->field, field, sizeof err->field);
	return AB_EINPUT;
}

/* Station k of the offsets: the submerged area of the polygon its points make with the
 * centreline and the waterline, both sides, 2 sum (y_j + y_j+1)/2 (z_j+1 - z_j), exact
 * for the straight segments (docs/theory/hull.md §7); the waterline beam 2 y_last; the
 * section's own draft z_last - z_first (a keel that rises aft makes it shallower). */
static void offsets_section(const struct ship_offsets *o, size_t k, double *area, double *beam, double *draft)
{
	const double *y = o->y + o->first[k], *z = o->z + o->first[k];
	size_t n = o->count[k];
	double a = 0.0;
	for (size_t j = 0; j + 1 < n; j++)
		a += (y[j] + y[j + 1]) * (z[j + 1] - z[j]);
	*area = a;
	*beam = 2.0 * y[n - 1];
	*draft = z[n - 1] - z[0];
}

/* The sectional-area table (areas, beams, drafts) and the waterline from the offsets,
 * where the file gives none. *derived: the table is the offsets'. */
static ab_status complete_offsets(struct ship_def *sd, int *derived, ab_error *err)
{
	const struct ship_offsets *o = &sd->hull.off;
	*derived = 0;
	if (o->n == 0)
		return AB_OK;
	if (o->n < 3 || o->n > SHIPDEF_MAX_STATIONS)
		return fail_field(err, "hull.offsets", "offsets need 3 to %g stations, got %g", SHIPDEF_MAX_STATIONS,
		                  (double)o->n);
	for (size_t k = 0; k < o->n; k++)
		if (o->count[k] < 2 || o->first[k] + o->count[k] > SHIPDEF_MAX_OFFSET_POINTS ||
		    (k > 0 && !(o->x[k] > o->x[k - 1])))
			return fail_field(err, "hull.offsets", "station %g: fewer than 2 points, points past the arrays or x "
			                  "not increasing (x = %g m)", (double)k, o->x[k]);
	struct ship_sections *sec = &sd->hull.sec;
	if (sd->hull.form.form == SHIP_FORM_TABLE && sec->n == 0) {
		sec->n = sec->narea = sec->nbeam = sec->ndraft = o->n;
		for (size_t k = 0; k < o->n; k++) {
			sec->x[k] = o->x[k];
			offsets_section(o, k, &sec->area[k], &sec->beam[k], &sec->draft[k]);
		}
		*derived = 1;
	}
	struct ship_waterline *wl = &sd->hull.wl;
	if (wl->n == 0) {
		wl->n = wl->nhb = o->n;
		for (size_t k = 0; k < o->n; k++) {
			wl->x[k] = o->x[k];
			wl->half_breadth[k] = o->y[o->first[k] + o->count[k] - 1];
		}
	}
	return AB_OK;
}

/* "base[k]" into buf of n bytes (sim/ has no snprintf). */
static void field_index(char *buf, size_t n, const char *base, size_t k)
{
	char digits[24];
	size_t d = 0;
	do {
		digits[d++] = (char)('0' + k % 10);
		k /= 10;
	} while (k && d < sizeof digits);
	ab_strlcpy(buf, base, n);
	size_t m = strlen(buf);
	for (size_t i = 0; i < d + 2 && m + i + 1 < n; i++) {
		buf[m + i] = i == 0 ? '[' : i == d + 1 ? ']' : digits[d - i];
		buf[m + i + 1] = '\0';
	}
}

/* The offsets' areas against a sectional-area curve given beside them. */
static ab_status check_offsets_curve(const struct ship_def *sd, const struct hull_curve *c, ab_error *err)
{
	const struct ship_offsets *o = &sd->hull.off;
	double smax = hull_max_area(c, NULL);
	for (size_t k = 0; k < o->n; k++) {
		double a, b, t;
		offsets_section(o, k, &a, &b, &t);
		double s = hull_area(c, o->x[k], NULL);
		if (fabs(a - s) > SHIPDEF_OFFSETS_TOL * smax) {
			ab_fail(err, AB_EINPUT,
			        "the offsets at x = %.6g m hold %.6g m^2, the sectional-area curve %.6g m^2 there: more than "
			        "5%% of the largest area (%.6g m^2) apart",
			        o->x[k], a, s, smax);
			field_index(err->field, sizeof err->field, "hull.offsets", k);
			return AB_EINPUT;
		}
	}
	return AB_OK;
}

static ab_status complete_form(struct ship_def *sd, ab_error *err)
{
	struct ship_form_def *f = &sd->hull.form;
	if (f->form != SHIP_FORM_PARABOLIC)
		return AB_OK;
	double L = sd->p.lpp;
	if (isnan(f->volume) && isfinite(f->displacement))
		f->volume = f->displacement / sd->p.rho;
	if (isnan(f->volume) && isfinite(sd->p.mass))
		f->volume = shipdef_volume(sd);
	if (isnan(f->midship_area)) {
		if (isnan(f->volume))
			return fail_field(err, "hull.sectional_area.midship_area",
			                  "a parabolic form needs a midship area or a displacement (%g, %g)", f->midship_area,
			                  f->volume);
		if (isnan(f->exponent))
			f->exponent = 2.0;
		/* V = Sm L p/(p+1): docs/theory/hull.md §2 */
		f->midship_area = f->volume * (f->exponent + 1.0) / (f->exponent * L);
	} else if (isnan(f->exponent)) {
		if (isnan(f->volume)) {
			f->exponent = 2.0;
		} else {
			double cp = f->volume / (f->midship_area * L);
			if (!(cp > 0.2 && cp < 0.95))
				return fail_field(err, "hull.sectional_area.midship_area",
				                  "the midship area and the volume give a prismatic coefficient %.3f; "
				                  "expected 0.2 to 0.95 (volume %.6g m^3)",
				                  cp, f->volume);
			f->exponent = cp / (1.0 - cp);
		}
	}
	if (!isnan(f->volume)) {
		double v = f->midship_area * L * f->exponent / (f->exponent + 1.0);
		if (fabs(v / f->volume - 1.0) > 1e-9)
			return fail_field(err, "hull.sectional_area.exponent",
			                  "midship area, exponent and volume disagree: the curve holds %.6g m^3, not %.6g m^3",
			                  v, f->volume);
	}
	/* Stations for plots, the slender-body strips and the check output. */
	struct ship_sections *sec = &sd->hull.sec;
	struct hull_curve c;
	hull_curve_power(&c, f->midship_area, f->exponent, 0.0, 0.5 * L);
	sec->n = (size_t)f->stations;
	for (size_t i = 0; i < sec->n; i++) {
		sec->x[i] = -0.5 * L + L * (double)i / (double)(sec->n - 1);
		sec->area[i] = hull_area(&c, sec->x[i], NULL);
	}
	sec->narea = sec->n;
	sec->nbeam = sec->ndraft = 0;
	return AB_OK;
}

static ab_status complete_hydrostatics(struct ship_def *sd, const struct hull_curve *c, const char *field,
                                      ab_error *err)
{
	double vol = hull_volume(c);
	if (isfinite(sd->p.mass)) {
		double v = shipdef_volume(sd);
		if (fabs(vol / v - 1.0) > SHIPDEF_VOLUME_TOL)
			return fail_field(err, field,
			                  "the sectional areas hold %.6g m^3 but the displacement is %.6g m^3 "
			                  "(more than 10%% apart: a wrong unit or table?)",
			                  vol, v);
	}
	struct hull_waterplane wp = hull_waterplane(sd, c);
	struct ship_particulars *p = &sd->p;
	if (isnan(p->gm) && isfinite(p->kg)) {
		double v = isfinite(p->mass) ? shipdef_volume(sd) : vol;
		p->gm = hull_kb_morrish(p->draft, v, wp.area) + wp.it / v - p->kg;
		if (!(p->gm > 0.0))
			return fail_field(err, "particulars.zg",
			                  "the hydrostatics give GM = %.3f m (KG %.3f m too high?): the ship would capsize",
			                  p->gm, p->kg);
	}
	struct ship_resistance *r = &sd->res;
	if (isnan(r->cm))
		r->cm = hull_max_area(c, NULL) / (p->beam * p->draft);
	if (isnan(r->cwp))
		r->cwp = wp.area / (p->lpp * p->beam);
	if (isnan(r->lcb))
		r->lcb = hull_moment(c) / vol / p->lpp;
	return AB_OK;
}

static void complete_appendages(struct ship_def *sd)
{
	struct ship_rudder *ru = &sd->rudder;
	double span = sqrt(ru->area * ru->aspect);
	if (isnan(ru->x))
		ru->x = -0.5 * sd->p.lpp;
	if (isnan(ru->x_h))
		ru->x_h = -0.45 * sd->p.lpp;
	if (isnan(ru->aspect_eff))
		ru->aspect_eff = ru->aspect;
	if (isnan(ru->z))
		ru->z = span < sd->p.draft ? -(sd->p.draft - 0.5 * span) : -0.5 * sd->p.draft;
	struct ship_propeller *pr = &sd->prop;
	/* typical clearance: screw about 0.7 D forward of the rudder stock (KVLCC2: 0.02 L) */
	if (isnan(pr->x) && isfinite(pr->diameter))
		pr->x = ru->x + 0.7 * pr->diameter;
	/* twin screws: a rudder behind each, at the shafts' spacing unless given */
	if (pr->count != 2 || !isfinite(pr->diameter)) {
		pr->count = 1;
		pr->spacing = 0.0;
	}
	if (ru->count == 0)
		ru->count = pr->count;
	if (isnan(ru->spacing))
		ru->spacing = pr->spacing;
}

ab_status shipdef_complete(struct ship_def *sd, ab_error *err)
{
	struct ship_particulars *p = &sd->p;
	if (isnan(p->zg) && isfinite(p->kg))
		p->zg = p->kg - p->draft;
	else if (isnan(p->kg) && isfinite(p->zg))
		p->kg = p->zg + p->draft;
	int derived;
	ab_status s = complete_offsets(sd, &derived, err);
	if (s)
		return s;
	s = complete_form(sd, err);
	if (s)
		return s;
	struct hull_curve c;
	hull_curve_init(&c, &sd->hull, p->lpp);
	if (!derived && (s = check_offsets_curve(sd, &c, err)) != AB_OK)
		return s;
	s = complete_hydrostatics(sd, &c, derived ? "hull.offsets" : "hull.sectional_area", err);
	if (s)
		return s;
	complete_appendages(sd);
	return AB_OK;
}

void shipdef_summarize(const struct ship_def *sd, struct shipdef_summary *o)
{
	const struct ship_particulars *p = &sd->p;
	struct hull_curve c;
	hull_curve_init(&c, &sd->hull, p->lpp);
	struct hull_waterplane wp = hull_waterplane(sd, &c);
	o->volume = shipdef_volume(sd);
	o->section_volume = hull_volume(&c);
	o->lcb = hull_moment(&c) / o->section_volume;
	o->max_area = hull_max_area(&c, NULL);
	double v = isfinite(o->volume) ? o->volume : o->section_volume;
	o->cb = v / (p->lpp * p->beam * p->draft);
	o->cm = o->max_area / (p->beam * p->draft);
	o->cp = v / (o->max_area * p->lpp);
	o->waterplane = wp.area;
	o->cwp = wp.area / (p->lpp * p->beam);
	o->kb = hull_kb_morrish(p->draft, v, wp.area);
	o->bm = wp.it / v;
	double half = 0.5 * p->rho;
	double L = p->lpp;
	o->m_prime = p->mass / (half * L * L * L);
	o->iz_prime = p->mass * p->kzz * p->kzz / (half * L * L * L * L * L);
	o->xg_prime = p->lcg / L;
	o->froude = p->speed / sqrt(AB_G * L);
	o->rudder_span = sqrt(sd->rudder.area * sd->rudder.aspect);
}
