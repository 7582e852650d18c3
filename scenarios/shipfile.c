/*
 * shipfile.c - the ship schema tables, derived ships, hull-form-only files, and the
 * load -> override -> check -> complete sequence.
 *
 * Layer 6 (scenarios). The tables below are the single description of a ship file: the
 * binder, `abeam check`, path look-ups and docs/input-files.md all read them.
 * Must not print; binds into scratch memory and copies out only on success.
 */
#include "shipfile.h"

#include "../sim/ab_alloc.h"

#include "../sim/hf.h"
#include "../sim/ship.h"

#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DEG AB_DEG
#define MAX_DERIVE_DEPTH 4

/* ---- particulars --------------------------------------------------------------------- */

/* A mass within the length has k <= L/2 about its centre (the bound is two point masses
 * at the ends): a larger pitch radius is a wrong unit or a wrong length. */
static ab_status check_kyy(const struct ship_particulars *p, const ynode *node, const char *path, ab_error *err)
{
	if (p->kyy > 0.5 * p->lpp)
		return schema_fail(err, node ? ytree_get(node, "kyy") : NULL, path, "kyy",
		                   "a pitch radius of gyration of %.4g m exceeds half the length (%.4g m)", p->kyy,
		                   0.5 * p->lpp);
	return AB_OK;
}

/* The same bound for the yaw radius: a kzz above half the length is a wrong unit or length
 * (a ship's is about 0.25 L). */
static ab_status check_kzz(const struct ship_particulars *p, const ynode *node, const char *path, ab_error *err)
{
	if (p->kzz > 0.5 * p->lpp)
		return schema_fail(err, node ? ytree_get(node, "kzz") : NULL, path, "kzz",
		                   "a yaw radius of gyration of %.4g m exceeds half the length (%.4g m); a ship's is "
		                   "about 0.25 L (%.4g m)", p->kzz, 0.5 * p->lpp, 0.25 * p->lpp);
	return AB_OK;
}

static ab_status check_particulars(void *obj, const ynode *node, const char *path, ab_error *err)
{
	struct ship_particulars *p = obj;
	if (node && ytree_get(node, "mass") && ytree_get(node, "displacement"))
		return schema_fail(err, ytree_get(node, "mass"), path, "mass",
		                   "give the displacement or the mass, not both");
	if (node && ytree_get(node, "kg") && ytree_get(node, "zg"))
		return schema_fail(err, ytree_get(node, "kg"), path, "kg",
		                   "give kg (above the keel) or zg (above the waterline), not both");
	if (isnan(p->mass))
		return schema_fail(err, node, path, "displacement",
		                   "missing required key \"displacement\" (a mass (kg), e.g. 17045 t)");
	if (isnan(p->kg) && isnan(p->zg))
		return schema_fail(err, node, path, "zg",
		                   "missing the height of the centre of gravity: give zg (m, + up from the "
		                   "waterline) or kg (m, above the keel)");
	if (p->draft >= p->beam * 2.0 || p->beam >= p->lpp)
		return schema_fail(err, node, path, "beam",
		                   "implausible proportions: L = %.4g m, B = %.4g m, T = %.4g m", p->lpp, p->beam,
		                   p->draft);
	if (isfinite(p->zg) && (p->zg < -p->draft || p->zg > 3.0 * p->draft))
		return schema_fail(err, ytree_get(node, "zg"), path, "zg",
		                   "the centre of gravity at z = %.4g m is outside the ship (draft %.4g m)", p->zg,
		                   p->draft);
	if (check_kyy(p, node, path, err) || check_kzz(p, node, path, err))
		return AB_EINPUT;
	if (fabs(p->lcg) > 0.25 * p->lpp)
		return schema_fail(err, ytree_get(node, "lcg"), path, "lcg",
		                   "the centre of gravity %.4g m from midship is not within the middle half", p->lcg);
	return AB_OK;
}

#define P struct ship_particulars
static const schema_field particulars_fields[] = {
	SF_QTY(P, "lpp", lpp, SF_REQUIRED | SF_POSITIVE, UNITS_D_LENGTH, 0, "length between perpendiculars"),
	SF_QTY(P, "beam", beam, SF_REQUIRED | SF_POSITIVE, UNITS_D_LENGTH, 0, "moulded beam"),
	SF_QTY(P, "draft", draft, SF_REQUIRED | SF_POSITIVE, UNITS_D_LENGTH, 0, "mean draft"),
	SF_QTY(P, "displacement", mass, SF_NAN_DEFAULT | SF_POSITIVE, UNITS_D_MASS, 0,
	       "displacement (mass); required, or give `mass`"),
	SF_QTY(P, "mass", mass, SF_NAN_DEFAULT | SF_POSITIVE | SF_ALIAS, UNITS_D_MASS, 0, "the same as displacement"),
	SF_QTY(P, "lcg", lcg, 0, UNITS_D_LENGTH, 0, "x of the centre of gravity, + forward of midship"),
	SF_QTY(P, "zg", zg, SF_NAN_DEFAULT, UNITS_D_LENGTH, 0, "z of the centre of gravity, + up from the waterline (zg or kg is required)"),
	SF_QTY(P, "kg", kg, SF_NAN_DEFAULT | SF_POSITIVE, UNITS_D_LENGTH, 0,
	       "height of the centre of gravity above the keel (instead of zg)"),
	SF_QTY(P, "kxx", kxx, SF_NAN_DEFAULT | SF_POSITIVE, UNITS_D_LENGTH, 0,
	       "roll radius of gyration (default: 0.40 B, with a warning)"),
	SF_QTY(P, "kzz", kzz, SF_NAN_DEFAULT | SF_POSITIVE, UNITS_D_LENGTH, 0,
	       "yaw radius of gyration (default: 0.25 lpp, with a warning)"),
	SF_QTY(P, "kyy", kyy, SF_NAN_DEFAULT | SF_POSITIVE, UNITS_D_LENGTH, 0,
	       "pitch radius of gyration (default: 0.25 lpp, applied by the seakeeping module)"),
	SF_QTYR(P, "rho", rho, SF_NOSCALE, UNITS_D_DENSITY, 1025.0, 990.0, 1050.0, "water density"),
	SF_QTY(P, "gm", gm, SF_NAN_DEFAULT | SF_POSITIVE, UNITS_D_LENGTH, 0,
	       "transverse metacentric height (default: from the hydrostatics and KG)"),
	SF_QTYR(P, "speed", speed, SF_REQUIRED, UNITS_D_SPEED, 0, 0.5, 30.0, "nominal (service or test) speed"),
};
#undef P
static const schema particulars_schema = SCHEMA_DEF("particulars", particulars_fields, check_particulars,
	"Main particulars and mass properties, in ship axes: x forward of midship, z up from the waterline.");

/* ---- section offsets ------------------------------------------------------------------- */

/* The binder's lists want one struct per entry, but ship_offsets keeps its points packed
 * (first and count into the shared y and z). So the entries of `offsets` are laid over the
 * struct one double apart: entry i starts at off.x[i], so its `x` is off.x[i] itself, and
 * the tables bind, check, scale, dump and address it like any quantity. Its y and z are
 * bound into scratch places (off.y[i], off.z[i] onward, their counts into off.count[i] and
 * off.first[i]) that read_offsets overwrites with the packed points, read from the same
 * node again; SF_ALIAS keeps the dump and Froude scaling off the scratch, and
 * shipfile_bind_tree scales the packed points itself. The scratch of entry i ends at
 * index i + STATION_POINTS - 1 <= SHIPDEF_MAX_OFFSET_POINTS - 1: inside the arrays. */
#define STATION_POINTS (SHIPDEF_MAX_OFFSET_POINTS - SHIPDEF_MAX_STATIONS + 1)
_Static_assert(sizeof(size_t) == sizeof(double), "the offsets' entries are one double apart, over size_t counts");

/* The last height of a section may differ from the draft by this fraction of the draft:
 * offsets tables give heights to 3 or 4 figures (0.1 % of a 8.23 m draft is 8 mm); more
 * is another waterline, a trimmed ship or a wrong unit. */
#define OFFSETS_DRAFT_TOL 1e-3

#define OF struct ship_offsets
#define OF_AT(m) (offsetof(OF, m) - offsetof(OF, x))
static const schema_field station_fields[] = {
	{.key = "x", .type = ST_QTY, .offset = 0, .flags = SF_REQUIRED, .dim = UNITS_D_LENGTH,
	 .doc = "station, + forward of midship; stations stern first, x increasing"},
	{.key = "y", .type = ST_ARRAY, .offset = OF_AT(y), .count_offset = OF_AT(count), .size = STATION_POINTS,
	 .flags = SF_REQUIRED | SF_ALIAS, .dim = UNITS_D_LENGTH,
	 .doc = "half-breadths from the keel (0: on the centreline) to the waterline"},
	{.key = "z", .type = ST_ARRAY, .offset = OF_AT(z), .count_offset = OF_AT(first), .size = STATION_POINTS,
	 .flags = SF_REQUIRED | SF_ALIAS, .dim = UNITS_D_LENGTH,
	 .doc = "heights above the keel (baseline) of the same points, rising; the last is the draft"},
};
#undef OF_AT
#undef OF
static const schema station_schema = SCHEMA_DEF("station", station_fields, NULL,
	"One section of the offsets: its points on the port side, from the keel on the centreline to the "
	"waterline. At most 8192 points over all stations.");

/* One station as read for packing: the same keys, into a struct of its own. */
struct station_read {
	double x;                               /* [m] */
	size_t ny, nz;                          /* [-] */
	double y[SHIPDEF_MAX_OFFSET_POINTS];    /* [m] */
	double z[SHIPDEF_MAX_OFFSET_POINTS];    /* [m] */
};
#define SR struct station_read
static const schema_field station_read_fields[] = {
	SF_QTY(SR, "x", x, SF_REQUIRED, UNITS_D_LENGTH, 0, NULL),
	SF_ARR(SR, "y", y, ny, SHIPDEF_MAX_OFFSET_POINTS, SF_REQUIRED, UNITS_D_LENGTH, NULL),
	SF_ARR(SR, "z", z, nz, SHIPDEF_MAX_OFFSET_POINTS, SF_REQUIRED, UNITS_D_LENGTH, NULL),
};
#undef SR
static const schema station_read_schema = SCHEMA_DEF("station", station_read_fields, NULL, NULL);

/* The node of the j-th value of list key of a station (written [..] or {unit, values}),
 * else the key's node, else the station's. */
static const ynode *station_value(const ynode *station, const char *key, size_t j)
{
	const ynode *v = station ? ytree_get(station, key) : NULL;
	const ynode *list = v && v->kind == YN_MAP ? ytree_get(v, "values") : v;
	if (list && list->kind == YN_SEQ && j < list->n)
		return list->items[j];
	return v ? v : station;
}

/* 1 when segments p0-p1 and q0-q1 share a point (orientation tests, exact in doubles). */
static int segments_meet(const double *p0, const double *p1, const double *q0, const double *q1)
{
	double d1 = (q1[0] - q0[0]) * (p0[1] - q0[1]) - (q1[1] - q0[1]) * (p0[0] - q0[0]);
	double d2 = (q1[0] - q0[0]) * (p1[1] - q0[1]) - (q1[1] - q0[1]) * (p1[0] - q0[0]);
	double d3 = (p1[0] - p0[0]) * (q0[1] - p0[1]) - (p1[1] - p0[1]) * (q0[0] - p0[0]);
	double d4 = (p1[0] - p0[0]) * (q1[1] - p0[1]) - (p1[1] - p0[1]) * (q1[0] - p0[0]);
	if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
		return 1;
	/* collinear touching: an end of one on the other */
	const double *ends[4][3] = {{q0, q1, p0}, {q0, q1, p1}, {p0, p1, q0}, {p0, p1, q1}};
	double d[4] = {d1, d2, d3, d4};
	for (int k = 0; k < 4; k++) {
		const double *a = ends[k][0], *b = ends[k][1], *c = ends[k][2];
		if (d[k] == 0 && fmin(a[0], b[0]) <= c[0] && c[0] <= fmax(a[0], b[0]) && fmin(a[1], b[1]) <= c[1] &&
		    c[1] <= fmax(a[1], b[1]))
			return 1;
	}
	return 0;
}

/* The rules of one section's points, each at the offending value. */
static ab_status check_section(const struct ship_offsets *o, size_t k, const ynode *st, const char *path,
                               ab_error *err)
{
	const double *y = o->y + o->first[k], *z = o->z + o->first[k];
	size_t n = o->count[k];
	char key[48];
	if (y[0] != 0.0)
		return schema_fail(err, station_value(st, "y", 0), path, "y[0]",
		                   "the first point is the keel and must be on the centreline (0 m), got %.6g m "
		                   "(a flat bottom starts with a point at y = 0 m)", y[0]);
	for (size_t j = 0; j < n; j++) {
		snprintf(key, sizeof key, "y[%zu]", j);
		if (y[j] < 0.0)
			return schema_fail(err, station_value(st, "y", j), path, key, "half-breadth %.6g m is negative",
			                   y[j]);
		snprintf(key, sizeof key, "z[%zu]", j);
		if (j == 0 && z[0] < 0.0)
			return schema_fail(err, station_value(st, "z", 0), path, key,
			                   "height %.6g m is below the keel (heights are measured up from the baseline)",
			                   z[0]);
		if (j > 0 && z[j] < z[j - 1])
			return schema_fail(err, station_value(st, "z", j), path, "z",
			                   "heights must rise from the keel to the waterline (%.6g m after %.6g m, at "
			                   "point %zu)", z[j], z[j - 1], j);
		snprintf(key, sizeof key, "y[%zu]", j);
		if (j > 0 && z[j] == z[j - 1] && y[j] == y[j - 1])
			return schema_fail(err, station_value(st, "y", j), path, key,
			                   "point %zu repeats point %zu (a segment of no length)", j, j - 1);
	}
	/* z never falls, so segments can only meet where the outline runs level: fold-backs */
	for (size_t a = 0; a + 1 < n; a++) {
		for (size_t b = a + 1; b + 1 < n; b++) {
			double pa[2] = {y[a], z[a]}, pb[2] = {y[a + 1], z[a + 1]};
			double qa[2] = {y[b], z[b]}, qb[2] = {y[b + 1], z[b + 1]};
			int meet;
			if (b == a + 1) /* neighbours share pb; they overlap only folding back on a line */
				meet = (pb[0] - pa[0]) * (qb[1] - qa[1]) == (pb[1] - pa[1]) * (qb[0] - qa[0]) &&
				       (pb[0] - pa[0]) * (qb[0] - qa[0]) + (pb[1] - pa[1]) * (qb[1] - qa[1]) < 0;
			else
				meet = segments_meet(pa, pb, qa, qb);
			if (meet) {
				snprintf(key, sizeof key, "y[%zu]", b + 1);
				return schema_fail(err, station_value(st, "y", b + 1), path, key,
				                   "the section crosses itself: segment %zu-%zu meets segment %zu-%zu", a, a + 1,
				                   b, b + 1);
			}
		}
	}
	return AB_OK;
}

/* Packs the stations of list (the `offsets` node) into o and checks every section. */
static ab_status read_offsets(struct ship_offsets *o, const ynode *list, const char *path, ab_error *err)
{
	struct station_read *r = ab_malloc(sizeof *r);
	if (!r)
		return ab_fail(err, AB_ENOMEM, "out of memory");
	ab_status s = AB_OK;
	size_t np = 0, k;
	if (list->n < 3)
		s = schema_fail(err, list, path, "", "offsets need at least 3 stations, got %zu", list->n);
	for (k = 0; s == AB_OK && k < list->n; k++) {
		const ynode *st = list->items[k];
		char ipath[96];
		snprintf(ipath, sizeof ipath, "%s[%zu]", path, k);
		schema_defaults(&station_read_schema, r);
		s = schema_bind(&station_read_schema, r, st, ipath, false, err);
		if (s == AB_OK && r->nz != r->ny)
			s = schema_fail(err, ytree_get(st, "z"), ipath, "z",
			                "%zu heights (z) for %zu half-breadths (y): one of each per point", r->nz, r->ny);
		else if (s == AB_OK && r->ny < 2)
			s = schema_fail(err, ytree_get(st, "y"), ipath, "y",
			                "a section needs at least 2 points, the keel and the waterline (got %zu)", r->ny);
		else if (s == AB_OK && np + r->ny > SHIPDEF_MAX_OFFSET_POINTS)
			s = schema_fail(err, st, ipath, "y",
			                "more than %d offset points over all stations (this one would end at point %zu)",
			                SHIPDEF_MAX_OFFSET_POINTS, np + r->ny);
		else if (s == AB_OK && k > 0 && !(r->x > o->x[k - 1]))
			s = schema_fail(err, ytree_get(st, "x"), ipath, "x",
			                "stations must increase in x, stern first (%.6g m after %.6g m)", r->x, o->x[k - 1]);
		if (s)
			break;
		o->x[k] = r->x;
		o->first[k] = np;
		o->count[k] = r->ny;
		memcpy(o->y + np, r->y, r->ny * sizeof r->y[0]);
		memcpy(o->z + np, r->z, r->ny * sizeof r->z[0]);
		np += r->ny;
		s = check_section(o, k, st, ipath, err);
	}
	ab_free(r);
	o->n = s ? 0 : list->n;
	o->npoints = s ? 0 : np;
	return s;
}

/* The offsets' rules that need the particulars (the draft), then the packing: off_node
 * is the `offsets` node (NULL when the offsets come from a base ship or a ship file the
 * scenario entry names: they were read and checked there; errors are then placed at
 * ship_node). */
static ab_status check_offsets(struct ship_def *sd, const ynode *off_node, const ynode *ship_node, const char *path,
                               ab_error *err)
{
	struct ship_offsets *o = &sd->hull.off;
	if (off_node) {
		ab_status s = read_offsets(o, off_node, path, err);
		if (s)
			return s;
	}
	double t = sd->p.draft;
	for (size_t k = 0; k < o->n && isfinite(t); k++) {
		double zl = o->z[o->first[k] + o->count[k] - 1];
		if (fabs(zl - t) > OFFSETS_DRAFT_TOL * t) {
			char ipath[96], key[48];
			snprintf(ipath, sizeof ipath, "%s[%zu]", path, k);
			snprintf(key, sizeof key, "z[%zu]", o->count[k] - 1);
			const ynode *st = off_node && k < off_node->n ? off_node->items[k] : NULL;
			return schema_fail(err, st ? station_value(st, "z", o->count[k] - 1) : ship_node, ipath, key,
			                   "the last point is on the waterline: its height must be the draft %.6g m "
			                   "(within 0.1 %%), got %.6g m", t, zl);
		}
	}
	return AB_OK;
}

/* Froude scaling of the packed points (the tables scale the stations' x). */
static void scale_offsets(struct ship_offsets *o, double lambda)
{
	for (size_t j = 0; j < o->npoints; j++) {
		o->y[j] *= lambda;
		o->z[j] *= lambda;
	}
}

/* ---- hull form ------------------------------------------------------------------------ */

static const char *const form_names[] = {"table", "parabolic", "coefficients", NULL};

/* Every way to give a hull form, for the messages of a ship file that gives none. */
#define HULL_WAYS                                                                                                \
	"a hull form is a `sectional_area:` table (lists `x` and `area`, stern first), or `sectional_area: {form: "  \
	"parabolic}` with its midship_area and/or displacement (exponent, stations optional), or `sectional_area: "   \
	"{form: coefficients}` with cb, cp, cm, cwp, lcb (those the others give may be left out), or the section "   \
	"`offsets:` (docs/input-files.md)"

/* The coefficient form's keys belong to it alone, and it takes no table nor parabola keys. */
static ab_status check_coefficients(const struct ship_hull *h, const ynode *node, const char *path, ab_error *err)
{
	static const char *const own[] = {"cb", "cp", "cm", "cwp", "lcb"};
	static const char *const other[] = {"x", "area", "beam", "draft", "midship_area", "exponent"};
	int coef = h->form.form == SHIP_FORM_COEFFICIENTS;
	for (size_t i = 0; node && i < (coef ? sizeof other : sizeof own) / sizeof own[0]; i++) {
		const char *k = coef ? other[i] : own[i];
		const ynode *v = ytree_get(node, k);
		if (v)
			return schema_fail(err, v, path, k,
			                   coef ? "`form: coefficients` generates the sections from cb, cp, cm, cwp and lcb: "
			                          "it takes no `%s`"
			                        : "`%s` is a key of `form: coefficients` (the sections from the form "
			                          "coefficients)", k);
	}
	return AB_OK;
}

static ab_status check_sections(void *obj, const ynode *node, const char *path, ab_error *err)
{
	struct ship_hull *h = obj;
	struct ship_sections *s = &h->sec;
	ab_status cs = check_coefficients(h, node, path, err);
	if (cs || h->form.form == SHIP_FORM_COEFFICIENTS)
		return cs;
	if (h->form.form == SHIP_FORM_PARABOLIC) {
		if (node && (ytree_get(node, "x") || ytree_get(node, "area")))
			return schema_fail(err, node, path, "form",
			                   "a parabolic form is generated: give midship_area and/or a displacement, "
			                   "not x and area");
		return AB_OK;
	}
	if (node && (ytree_get(node, "midship_area") || ytree_get(node, "exponent")))
		return schema_fail(err, node, path, "form", "midship_area and exponent need `form: parabolic`");
	if (!node && s->n == 0)
		return AB_OK; /* no table: the offsets give it, or check_ship asks for the hull */
	if (s->n == 0 && node && !ytree_get(node, "x") && !ytree_get(node, "area"))
		return schema_fail(err, node, path, NULL, "no hull form here; " HULL_WAYS);
	if (s->n < 3)
		return schema_fail(err, node, path, "x",
		                   "a sectional-area table needs at least 3 stations (x and area), got %zu", s->n);
	const ynode *an = node ? ytree_get(node, "area") : NULL;
	if (s->narea != s->n)
		return schema_fail(err, an ? an : node, path, "area",
		                   "%zu areas for %zu stations: x and area must be the same length", s->narea, s->n);
	for (size_t i = 0; i < s->n; i++)
		if (s->area[i] < 0)
			return schema_fail(err, an, path, "area", "area[%zu] = %.4g m^2 is negative", i, s->area[i]);
	if ((s->nbeam && s->nbeam != s->n) || (s->ndraft && s->ndraft != s->n))
		return schema_fail(err, node, path, s->nbeam != s->n ? "beam" : "draft",
		                   "beam and draft, when given, need one value per station (%zu)", s->n);
	return AB_OK;
}

#define H struct ship_hull
static const schema_field sections_fields[] = {
	SF_ENUM(H, "form", form.form, form_names, SHIP_FORM_TABLE,
	        "`table` (x and area), `parabolic` (S = Sm (1 - |2x/L|^p)) or `coefficients` (from cb, cp, cm, cwp, lcb)"),
	SF_ARR(H, "x", sec.x, sec.n, SHIPDEF_MAX_STATIONS, SF_INCREASING, UNITS_D_LENGTH,
	       "stations, + forward of midship, stern first"),
	SF_ARR(H, "area", sec.area, sec.narea, SHIPDEF_MAX_STATIONS, 0, UNITS_D_AREA, "submerged sectional area"),
	SF_ARR(H, "beam", sec.beam, sec.nbeam, SHIPDEF_MAX_STATIONS, 0, UNITS_D_LENGTH,
	       "waterline beam of each section (optional)"),
	SF_ARR(H, "draft", sec.draft, sec.ndraft, SHIPDEF_MAX_STATIONS, 0, UNITS_D_LENGTH,
	       "draft of each section (optional)"),
	SF_QTY(H, "midship_area", form.midship_area, SF_NAN_DEFAULT | SF_POSITIVE, UNITS_D_AREA, 0,
	       "parabolic: largest sectional area"),
	SF_QTY(H, "volume", form.volume, SF_NAN_DEFAULT | SF_POSITIVE, UNITS_D_VOLUME, 0,
	       "parabolic: volume to fit (default: displacement / rho)"),
	SF_QTY(H, "displacement", form.displacement, SF_NAN_DEFAULT | SF_POSITIVE, UNITS_D_MASS, 0,
	       "parabolic: displacement to fit, as a mass"),
	SF_QTYR(H, "exponent", form.exponent, SF_NAN_DEFAULT, UNITS_D_NONE, 0, 0.3, 10.0,
	        "parabolic: exponent p (2: a parabola; default: fitted to the volume, else 2)"),
	SF_INT(H, "stations", form.stations, 0, 41, 5, SHIPDEF_MAX_STATIONS, "parabolic: stations generated"),
	SF_QTYR(H, "cb", form.cb, SF_NAN_DEFAULT, UNITS_D_NONE, 0, 0.25, 0.95,
	        "coefficients: block coefficient V/(L B T) (default: from the displacement; checked against it)"),
	SF_QTYR(H, "cp", form.cp, SF_NAN_DEFAULT, UNITS_D_NONE, 0, 0.4, 0.95,
	        "coefficients: prismatic coefficient V/(Sm L) (default: Cb/Cm)"),
	SF_QTYR(H, "cm", form.cm, SF_NAN_DEFAULT, UNITS_D_NONE, 0, 0.5, 1.0,
	        "coefficients: midship section coefficient Sm/(B T) (default: Cb/Cp)"),
	SF_QTYR(H, "cwp", form.cwp, SF_NAN_DEFAULT, UNITS_D_NONE, 0, 0.5, 0.98,
	        "coefficients: waterplane coefficient Awp/(L B) (default: no waterline, (B/2) sqrt(S/Smax))"),
	SF_QTY(H, "lcb", form.lcb, SF_NAN_DEFAULT, UNITS_D_LENGTH, 0,
	       "coefficients: x of the centre of buoyancy, + forward of midship (default: the lcg)"),
};
static const schema sections_schema = SCHEMA_DEF("sectional_area", sections_fields, check_sections,
	"The submerged sectional-area curve S(x), as a table or a parametric form.");

static ab_status check_waterline(void *obj, const ynode *node, const char *path, ab_error *err)
{
	struct ship_waterline *w = obj;
	if (w->n == 0 && w->nhb == 0)
		return AB_OK;
	const ynode *hb = node ? ytree_get(node, "half_breadth") : NULL;
	if (w->n < 3 || w->nhb != w->n)
		return schema_fail(err, hb ? hb : node, path, "half_breadth",
		                   "a waterline needs x and half_breadth of the same length, at least 3 (got %zu and %zu)",
		                   w->n, w->nhb);
	for (size_t i = 0; i < w->n; i++)
		if (w->half_breadth[i] < 0)
			return schema_fail(err, hb, path, "half_breadth", "half_breadth[%zu] is negative", i);
	return AB_OK;
}

#define W struct ship_waterline
static const schema_field waterline_fields[] = {
	SF_ARR(W, "x", x, n, SHIPDEF_MAX_STATIONS, SF_INCREASING | SF_REQUIRED, UNITS_D_LENGTH,
	       "stations, + forward of midship, stern first"),
	SF_ARR(W, "half_breadth", half_breadth, nhb, SHIPDEF_MAX_STATIONS, SF_REQUIRED, UNITS_D_LENGTH,
	       "half-breadth of the waterline"),
};
#undef W
static const schema waterline_schema = SCHEMA_DEF("waterline", waterline_fields, check_waterline,
	"The waterline outline used for hull-to-hull clearance. Default: from the "
                                        "sections' beams, else (B/2) sqrt(S/Smax).");

/* A `hull:` needs its sectional-area curve, from a table, a form or the offsets. */
static ab_status check_hull(void *obj, const ynode *node, const char *path, ab_error *err)
{
	const struct ship_hull *h = obj;
	if (node && !ytree_get(node, "sectional_area") && !ytree_get(node, "offsets") && h->sec.n == 0 &&
	    h->off.n == 0 && h->form.form == SHIP_FORM_TABLE)
		return schema_fail(err, node, path, "sectional_area",
		                   "missing required key \"sectional_area\" (the sectional-area curve), or give the "
		                   "section `offsets:`; " HULL_WAYS);
	return AB_OK;
}

static const schema_field hull_fields[] = {
	{.key = "sectional_area", .type = ST_MAP, .offset = 0, .sub = &sections_schema,
	 .doc = "sectional-area curve (required unless `offsets` are given; checked against them when both are)"},
	SF_MAP(H, "waterline", wl, waterline_schema, 0, "waterline outline (optional)"),
	{.key = "offsets", .type = ST_LIST, .offset = offsetof(H, off.x), .count_offset = offsetof(H, off.n),
	 .size = SHIPDEF_MAX_STATIONS, .stride = sizeof(double), .sub = &station_schema,
	 .doc = "section offsets, stern first (optional; give the sectional areas and waterline when no table is given)"},
};
#undef H
static const schema hull_schema = SCHEMA_DEF("hull", hull_fields, check_hull,
	"The hull form below the waterline: a sectional-area curve, or the section offsets, or both.");

/* ---- rudder, propeller, resistance, roll ------------------------------------------------- */

static const char *const lift_names[] = {"fujii", "soding", NULL};

#define R struct ship_rudder
static const schema_field rudder_fields[] = {
	SF_QTY(R, "area", area, SF_REQUIRED | SF_POSITIVE, UNITS_D_AREA, 0, "movable rudder area"),
	SF_QTYR(R, "aspect_ratio", aspect, 0, UNITS_D_NONE, 1.5, 0.3, 6.0, "geometric aspect ratio span^2/area"),
	SF_QTYR(R, "effective_aspect_ratio", aspect_eff, SF_NAN_DEFAULT, UNITS_D_NONE, 0, 0.3, 12.0,
	        "aspect ratio of the lift slope (default: the geometric; up to twice it for a rudder close under the "
	        "hull, whose mirror image the hull makes)"),
	SF_QTY(R, "x", x, SF_NAN_DEFAULT, UNITS_D_LENGTH, 0, "x of the rudder stock (default -lpp/2)"),
	SF_QTY(R, "z", z, SF_NAN_DEFAULT, UNITS_D_LENGTH, 0, "z of the centre of effort (default from the span)"),
	SF_QTYR(R, "max_angle", max_angle, 0, UNITS_D_ANGLE, 35.0 * DEG, 5.0 * DEG, 70.0 * DEG,
	        "mechanical rudder limit"),
	SF_QTYR(R, "max_rate", max_rate, 0, UNITS_D_ANGRATE, 65.0 / 28.0 * DEG, 0.1 * DEG, 30.0 * DEG,
	        "steering-gear rate limit (default: SOLAS 35 deg to 30 deg the other side in 28 s)"),
	SF_QTYR(R, "time_constant", time_constant, 0, UNITS_D_TIME, 0.0, 0.0, 30.0,
	        "first-order servo lag (0: none given; the gear is then integrated with the shortest lag, 0.1 s)"),
	SF_QTYR(R, "flow_rectification", gamma, 0, UNITS_D_NONE, 1.0, 0.0, 2.0,
	        "flow-rectification factor on the cross-flow at the rudder (1: none; seed value)"),
	SF_QTYR(R, "stall_angle", stall_angle, 0, UNITS_D_ANGLE, 35.0 * DEG, 10.0 * DEG, 60.0 * DEG,
	        "effective angle of attack at stall"),
	SF_QTYR(R, "hull_force_factor", a_h, 0, UNITS_D_NONE, 0.25, 0.0, 1.0,
	        "a_H: side force the rudder induces on the hull, as a fraction of its own (slender-body model)"),
	SF_QTY(R, "hull_force_x", x_h, SF_NAN_DEFAULT, UNITS_D_LENGTH, 0,
	       "x_H where that force acts (default -0.45 lpp)"),
	SF_QTYR(R, "drag_deduction", t_r, 0, UNITS_D_NONE, 0.3, 0.0, 1.0,
	        "t_R: steering resistance deduction (slender-body model)"),
	SF_ENUM(R, "lift_slope", lift_slope, lift_names, SHIP_LIFT_FUJII,
	        "lift-curve slope law: Fujii 6.13 L/(L + 2.25), or Soding 2 pi L (L + 1)/(L + 2)^2"),
	SF_INT(R, "count", count, 0, 0, 0, 2,
	       "rudders: 1, or 2 (one in each screw's slipstream, each as this block describes); 0 (default): one per screw"),
	SF_QTY(R, "spacing", spacing, SF_NAN_DEFAULT | SF_POSITIVE, UNITS_D_LENGTH, 0,
	       "twin rudders: lateral distance between the two rudder stocks (default: the shafts' spacing)"),
};
#undef R
static const schema rudder_schema = SCHEMA_DEF("rudder", rudder_fields, NULL,
	"Rudder and steering gear. Positive rudder angle turns the ship to starboard.");

static ab_status check_open_water(void *obj, const ynode *node, const char *path, ab_error *err)
{
	struct ship_propeller *p = obj;
	if (p->nj == 0 && p->nkt == 0 && p->nkq == 0)
		return AB_OK;
	if (p->nkt != p->nj || p->nkq != p->nj)
		return schema_fail(err, node, path, p->nkt != p->nj ? "kt" : "kq",
		                   "j, kt and kq need the same number of values (%zu, %zu, %zu)", p->nj, p->nkt, p->nkq);
	if (p->nj < 3)
		return schema_fail(err, node, path, "j", "an open-water table needs at least 3 rows");
	return AB_OK;
}

#define PR struct ship_propeller
static const schema_field open_water_fields[] = {
	SF_ARR(PR, "j", j, nj, SHIPDEF_MAX_TABLE, SF_REQUIRED | SF_INCREASING, UNITS_D_NONE, "advance ratio J"),
	SF_ARR(PR, "kt", kt, nkt, SHIPDEF_MAX_TABLE, SF_REQUIRED, UNITS_D_NONE, "thrust coefficient KT"),
	SF_ARR(PR, "kq", kq, nkq, SHIPDEF_MAX_TABLE, SF_REQUIRED, UNITS_D_NONE, "torque coefficient KQ"),
};
static const schema open_water_schema = SCHEMA_DEF("open_water", open_water_fields, check_open_water,
	"An open-water curve as a table, instead of the B-series polynomials.");

static const schema_field propeller_fields[] = {
	SF_QTY(PR, "diameter", diameter, SF_REQUIRED | SF_POSITIVE, UNITS_D_LENGTH, 0, "propeller diameter"),
	SF_QTYR(PR, "pitch_ratio", pitch_ratio, 0, UNITS_D_NONE, 1.0, 0.5, 1.4, "P/D (Wageningen B-series range)"),
	SF_QTYR(PR, "blade_area_ratio", area_ratio, 0, UNITS_D_NONE, 0.55, 0.3, 1.05,
	        "expanded blade area ratio AE/A0 (B-series range)"),
	SF_INT(PR, "blades", blades, 0, 4, 2, 7, "number of blades (B-series: 2 to 7)"),
	SF_QTYR(PR, "wake_fraction", wake, SF_NAN_DEFAULT, UNITS_D_NONE, 0, 0.0, 0.6,
	        "Taylor wake fraction w (default: Holtrop 1984)"),
	SF_QTYR(PR, "thrust_deduction", thrust_deduction, SF_NAN_DEFAULT, UNITS_D_NONE, 0, 0.0, 0.5,
	        "thrust deduction t (default: Holtrop 1984)"),
	SF_QTY(PR, "x", x, SF_NAN_DEFAULT, UNITS_D_LENGTH, 0, "x of the propeller (default: 0.7 D ahead of the rudder)"),
	SF_QTYR(PR, "slipstream_factor", km, 0, UNITS_D_NONE, 0.5, 0.0, 1.0,
	        "Brix factor Km of the slipstream speed at the rudder (0.5 at the disc, 1 far behind)"),
	SF_QTY(PR, "max_rpm", rpm_max, SF_REQUIRED | SF_POSITIVE, UNITS_D_FREQ, 0, "largest shaft speed"),
	SF_QTY(PR, "max_rpm_rate", rpm_rate, SF_POSITIVE, UNITS_D_FREQRATE, 0.5 / 60.0 * 10.0,
	       "largest rate of change of shaft speed (default 5 rpm/s)"),
	SF_QTYR(PR, "time_constant", time_constant, 0, UNITS_D_TIME, 5.0, 0.0, 120.0,
	        "first-order lag of the shaft speed behind its order"),
	SF_QTYR(PR, "astern_power", astern_power, 0, UNITS_D_NONE, 0.6, 0.05, 1.0,
	        "power available astern as a fraction of ahead; full astern is max_rpm times its cube root "
	        "(default 0.6: a motor ship's crash stop as CHIRP Maritime reports it)"),
	SF_QTYR(PR, "astern_reversal", astern_reversal, 0, UNITS_D_NONE, 0.3, 0.0, 1.0,
	        "shaft speed, as a fraction of max_rpm, to which the stopped shaft must run down before the engine "
	        "can be started astern (default 0.3: a direct-reversing diesel; 1 for a plant that reverses at once)"),
	{.key = "open_water", .type = ST_MAP, .offset = 0, .sub = &open_water_schema,
	 .doc = "open-water table (optional)"},
	SF_INT(PR, "count", count, 0, 1, 1, 2,
	       "screws: 1 on the centreline, or 2 (port and starboard, each as this block describes, one shaft speed)"),
	SF_QTY(PR, "shaft_spacing", spacing, SF_NAN_DEFAULT | SF_POSITIVE, UNITS_D_LENGTH, 0,
	       "twin screws: lateral distance between the two shafts (required with count: 2)"),
};
#undef PR
static const schema propeller_schema = SCHEMA_DEF("propeller", propeller_fields, NULL,
	"Single screw: a Wageningen B-series propeller or an open-water table.");

static const char *const resist_names[] = {"holtrop", "table", "coefficient", NULL};

static ab_status check_resistance(void *obj, const ynode *node, const char *path, ab_error *err)
{
	struct ship_resistance *r = obj;
	if (r->method == SHIP_RES_TABLE) {
		if (r->n < 2)
			return schema_fail(err, node, path, "table", "method `table` needs a table of at least 2 rows");
		const ynode *t = node ? ytree_get(node, "table") : NULL;
		const ynode *f = t ? ytree_get(t, "force") : NULL;
		if (r->nforce != r->n)
			return schema_fail(err, f ? f : node, path, "table.force",
			                   "speed and force need the same number of values (%zu and %zu)", r->n, r->nforce);
		for (size_t i = 0; i < r->n; i++)
			if (r->table_force[i] < 0)
				return schema_fail(err, f, path, "table.force", "force[%zu] is negative", i);
	}
	if (r->method == SHIP_RES_COEFFICIENT && !(r->ct > 0))
		return schema_fail(err, node, path, "ct", "method `coefficient` needs ct > 0");
	return AB_OK;
}

#define RS struct ship_resistance
static const schema_field res_table_fields[] = {
	SF_ARR(RS, "speed", table_speed, n, SHIPDEF_MAX_TABLE, SF_REQUIRED | SF_INCREASING, UNITS_D_SPEED, "speed"),
	SF_ARR(RS, "force", table_force, nforce, SHIPDEF_MAX_TABLE, SF_REQUIRED, UNITS_D_FORCE, "total resistance"),
};
static const schema res_table_schema = SCHEMA_DEF("table", res_table_fields, NULL,
	"Calm-water resistance against speed.");
static const schema_field resistance_fields[] = {
	SF_ENUM(RS, "method", method, resist_names, SHIP_RES_HOLTROP,
	        "`holtrop` (Holtrop & Mennen 1982/Holtrop 1984), `table`, or `coefficient` (R = 1/2 rho S U^2 ct)"),
	SF_QTYR(RS, "ct", ct, 0, UNITS_D_NONE, 0.0, 0.0, 0.02, "total resistance coefficient (method coefficient)"),
	SF_QTYR(RS, "cm", cm, SF_NAN_DEFAULT, UNITS_D_NONE, 0, 0.5, 1.0, "midship coefficient (default: from sections)"),
	SF_QTYR(RS, "cwp", cwp, SF_NAN_DEFAULT, UNITS_D_NONE, 0, 0.4, 1.0,
	        "waterplane coefficient (default: from the waterline)"),
	SF_QTYR(RS, "lcb", lcb, SF_NAN_DEFAULT, UNITS_D_NONE, 0, -0.1, 0.1,
	        "LCB as a fraction of lpp, + forward of midship (default: from sections)"),
	SF_QTYR(RS, "stern_shape", cstern, 0, UNITS_D_NONE, 0.0, -25.0, 10.0,
	        "Holtrop C_stern: -25 pram, -10 V, 0 normal, +10 U-shaped"),
	SF_QTY(RS, "wetted_surface", wetted, SF_NAN_DEFAULT | SF_POSITIVE, UNITS_D_AREA, 0,
	       "wetted surface (default: Holtrop's estimate)"),
	SF_QTYR(RS, "appendage_factor", k_app, 0, UNITS_D_NONE, 1.4, 1.0, 5.0,
	        "1 + k2 of the rudder (Holtrop: 1.3 to 1.5 behind the stern)"),
	SF_QTYR(RS, "viscosity", viscosity, SF_NOSCALE, UNITS_D_KINVISC, 1.1883e-6, 0.5e-6, 2.0e-6,
	        "kinematic viscosity (default: sea water at 15 C, ITTC 7.5-02-01-03)"),
	{.key = "table", .type = ST_MAP, .offset = 0, .sub = &res_table_schema,
	 .doc = "resistance table (method table)"},
};
#undef RS
static const schema resistance_schema = SCHEMA_DEF("resistance", resistance_fields, check_resistance,
	"Calm-water resistance R(U) of the hull.");

static const char *const roll_names[] = {"frozen", "free", NULL};
#define RL struct ship_roll_def
static const schema_field roll_fields[] = {
	SF_ENUM(RL, "mode", mode, roll_names, SHIP_ROLL_FROZEN, "`frozen` (phi = 0) or `free` (roll integrated)"),
	SF_QTYR(RL, "damping", damping, 0, UNITS_D_NONE, 0.05, 0.0, 1.0, "roll damping as a fraction of critical"),
	SF_QTYR(RL, "added_inertia", added_inertia, 0, UNITS_D_NONE, 0.2, 0.0, 1.0,
	        "roll added inertia as a fraction of the rigid-body inertia"),
};
#undef RL
static const schema roll_schema = SCHEMA_DEF("roll", roll_fields, NULL,
	"Roll: restoring from GM, linear damping, heel from the lateral forces.");

/* ---- hull-force models ------------------------------------------------------------------- */

static const char *const surge_names[] = {"polynomial", "propeller", NULL};
#define DV struct ship_derivatives
#define DC(name) SF_QTY(DV, #name, name, 0, UNITS_D_NONE, 0.0, NULL)
static const schema_field derivative_fields[] = {
	SF_QTYR(DV, "u0", u0, SF_REQUIRED, UNITS_D_SPEED, 0, 0.5, 30.0, "speed the set is written about"),
	SF_QTYR(DV, "scale", scale, 0, UNITS_D_NONE, 1.0, 1e-9, 1.0, "factor the coefficients are written in (1e-5)"),
	SF_BOOL(DV, "bias", bias, 1, "keep the zero-rudder side force and yaw moment Y0, N0 (single-screw asymmetry)"),
	SF_ENUM(DV, "surge", surge, surge_names, SHIP_SURGE_POLYNOMIAL,
	        "`polynomial`: the set's X(u) about u0; `propeller`: thrust - resistance (any speed)"),
	DC(Xudot), DC(Xu), DC(Xuu), DC(Xuuu), DC(Xvv), DC(Xrr), DC(Xdd), DC(Xudd), DC(Xrv), DC(Xvd), DC(Xuvd),
	DC(Yvdot), DC(Yrdot), DC(Yv), DC(Yr), DC(Yvvv), DC(Yvvr), DC(Yvu), DC(Yru), DC(Yd), DC(Yddd), DC(Yud),
	DC(Yuud), DC(Yvdd), DC(Yvvd), DC(Y0), DC(Y0u), DC(Y0uu),
	DC(Nvdot), DC(Nrdot), DC(Nv), DC(Nr), DC(Nvvv), DC(Nvvr), DC(Nvu), DC(Nru), DC(Nd), DC(Nddd), DC(Nud),
	DC(Nuud), DC(Nvdd), DC(Nvvd), DC(N0), DC(N0u), DC(N0uu),
};
#undef DC
#undef DV
static const schema derivative_schema = SCHEMA_DEF("derivative", derivative_fields, NULL,
	"Abkowitz-type derivative set in the prime system on lpp and the instantaneous speed (MARINER form: "
	"Chislett & Strom-Tejsen 1965, MSS mariner.m). Coefficients are written times `scale`; rigid-body "
	"terms are lumped into Yr, Nr and Xrv as in the published set. Absent coefficients are zero.");

static const char *const stern_names[] = {"classic", "frozen", "factor", NULL};
#define SB struct ship_slender
static const schema_field slender_fields[] = {
	SF_ENUM(SB, "stern", stern, stern_names, SHIP_STERN_FROZEN,
	        "stern condition: `classic` (potential flow to the last section), `frozen` (momentum shed aft of "
	        "the largest section), `factor` (c_T times the largest section)"),
	SF_QTYR(SB, "stern_factor", stern_factor, 0, UNITS_D_NONE, 1.0, 0.0, 2.0, "c_T of the `factor` condition"),
	SF_QTYR(SB, "cross_flow_drag", cd, SF_NAN_DEFAULT, UNITS_D_NONE, 0, 0.0, 3.0,
	        "sectional cross-flow drag coefficient (default: Hoerner's curve of B/2T)"),
	SF_QTYR(SB, "ctn", ctn, 0, UNITS_D_NONE, 1.0, 0.0, 3.0, "C_TN of the sway-yaw surge coupling (seed: 1.0)"),
	SF_QTYR(SB, "surge_added_mass", xudot, 0, UNITS_D_NONE, 0.05, 0.0, 0.5,
	        "surge added mass as a fraction of the mass"),
};
#undef SB
static const schema slender_schema = SCHEMA_DEF("slender_body", slender_fields, NULL,
	"Slender-body hull forces from the sectional added mass (Soding 1982).");

#define MG struct ship_mmg
#define MC(name, fl, txt) SF_QTY(MG, #name, name, fl, UNITS_D_NONE, 0.0, txt)
static const schema_field mmg_fields[] = {
	MC(R0, SF_REQUIRED, "resistance coefficient R'0"), MC(Xvv, 0, NULL), MC(Xvr, 0, NULL), MC(Xrr, 0, NULL),
	MC(Xvvvv, 0, NULL), MC(Yv, SF_REQUIRED, NULL), MC(Yr, SF_REQUIRED, NULL), MC(Yvvv, 0, NULL),
	MC(Yvvr, 0, NULL), MC(Yvrr, 0, NULL), MC(Yrrr, 0, NULL), MC(Nv, SF_REQUIRED, NULL),
	MC(Nr, SF_REQUIRED, NULL), MC(Nvvv, 0, NULL), MC(Nvvr, 0, NULL), MC(Nvrr, 0, NULL), MC(Nrrr, 0, NULL),
	MC(mx, SF_REQUIRED, "surge added mass m'x"), MC(my, SF_REQUIRED, "sway added mass m'y"),
	MC(jz, SF_REQUIRED, "yaw added inertia J'z"), MC(tP, SF_REQUIRED, "thrust deduction"),
	MC(wP0, SF_REQUIRED, "wake fraction in straight motion"), MC(k0, SF_REQUIRED, "KT = k0 + k1 J + k2 J^2"),
	MC(k1, SF_REQUIRED, NULL), MC(k2, SF_REQUIRED, NULL), MC(xP, SF_REQUIRED, "x'P of the propeller"),
	MC(C1, SF_REQUIRED, "wake change in maneuvering"), MC(C2pos, SF_REQUIRED, "C2 for beta_P > 0"),
	MC(C2neg, SF_REQUIRED, "C2 for beta_P < 0"), MC(tR, SF_REQUIRED, "steering resistance deduction"),
	MC(aH, SF_REQUIRED, "rudder force increase factor"), MC(xH, SF_REQUIRED, "x'H of the induced hull force"),
	MC(xR, SF_REQUIRED, "x'R of the rudder"), MC(gamma_neg, SF_REQUIRED, "flow straightening, beta_R < 0"),
	MC(gamma_pos, SF_REQUIRED, "flow straightening, beta_R > 0"), MC(lR, SF_REQUIRED, "l'R"),
	MC(epsilon, SF_REQUIRED, "wake ratio (1 - wR)/(1 - wP)"), MC(kappa, SF_REQUIRED, "slipstream factor"),
	MC(f_alpha, SF_REQUIRED, "rudder lift gradient"),
	SF_QTY(MG, "rudder_span", rudder_span, SF_REQUIRED | SF_POSITIVE, UNITS_D_LENGTH, 0, "rudder span H_R"),
};
#undef MC
#undef MG
static const schema mmg_schema = SCHEMA_DEF("mmg", mmg_fields, NULL,
	"MMG standard model (Yasukawa & Yoshimura 2015): hull coefficients on "
                                  "1/2 rho lpp d U^2, propeller and rudder interaction coefficients.");

/* ---- the ship ------------------------------------------------------------------------------- */

/* The names of the hull-force back-ends, from their registry (sim/hf.c). */
static const char *model_name_at(size_t i)
{
	return i < hf_model_count() ? hf_models[i]->name : NULL;
}

/* A field's node under the ship's node (NULL when not written there), for an error's position. */
static const ynode *twin_key(const ynode *node, const char *key)
{
	const ynode *k = node ? ytree_find(node, key) : NULL;
	return k ? k : node;
}

/* Twin screws and twin rudders: the spacing given, inside the beam, a rudder per screw, a
 * back-end that takes them (docs/ships.md, docs/theory/propulsion.md §8). */
static ab_status check_twin(const struct ship_def *sd, const ynode *node, const char *path, ab_error *err)
{
	int screws = sd->prop.count == 2 && isfinite(sd->prop.diameter) ? 2 : 1;
	double s = sd->prop.spacing;
	if (screws == 2 && !(s > 0.0))
		return schema_fail(err, twin_key(node, "propeller.count"), path, "propeller.shaft_spacing",
		                   "twin screws need their lateral distance, e.g. shaft_spacing: 10 m");
	if (screws == 2 && !(s + sd->prop.diameter < sd->p.beam))
		return schema_fail(err, twin_key(node, "propeller.shaft_spacing"), path, "propeller.shaft_spacing",
		                   "%.2f m apart, screws of %.2f m do not fit within the beam of %.2f m", s,
		                   sd->prop.diameter, sd->p.beam);
	if (screws == 1 && s > 0.0)
		return schema_fail(err, twin_key(node, "propeller.shaft_spacing"), path, "propeller.shaft_spacing",
		                   "a shaft spacing needs twin screws (propeller.count: 2)");
	if (sd->rudder.count != 0 && sd->rudder.count != screws)
		return schema_fail(err, twin_key(node, "rudder.count"), path, "rudder.count",
		                   "%d rudder%s behind %d screw%s: abeam models one rudder in each screw's slipstream",
		                   sd->rudder.count, sd->rudder.count > 1 ? "s" : "", screws, screws > 1 ? "s" : "");
	if (screws == 1 && sd->rudder.spacing > 0.0)
		return schema_fail(err, twin_key(node, "rudder.spacing"), path, "rudder.spacing",
		                   "a rudder spacing needs twin rudders behind twin screws");
	if (screws == 2 && isfinite(sd->rudder.spacing) && !(sd->rudder.spacing < sd->p.beam))
		return schema_fail(err, twin_key(node, "rudder.spacing"), path, "rudder.spacing",
		                   "%.2f m apart, the rudders are not within the beam of %.2f m", sd->rudder.spacing,
		                   sd->p.beam);
	if (screws == 2 && sd->model == SHIP_MODEL_DERIVATIVE)
		return schema_fail(err, twin_key(node, "propeller.count"), path, "propeller.count",
		                   "twin screws need a back-end that places each screw and rudder: model slender_body or mmg");
	return AB_OK;
}

static ab_status check_ship(void *obj, const ynode *node, const char *path, ab_error *err)
{
	struct ship_def *sd = obj;
	const ynode *hn = node ? ytree_get(node, "hull") : NULL;
	char opath[96];
	snprintf(opath, sizeof opath, "%s%shull.offsets", path, path[0] ? "." : "");
	ab_status s = check_offsets(sd, hn ? ytree_get(hn, "offsets") : NULL, node, opath, err);
	if (s)
		return s;
	/* what the back-end needs, from its table; judged by the data, not by the keys under
	 * node: a scenario entry or a derived ship has its data from the ship file or the base */
	const struct hf_model *hm = hf_models[sd->model];
	const char *key = NULL;
	char why[256];
	if (hm->check && hm->check(sd, &key, why, sizeof why) && node) {
		const ynode *k = ytree_get(node, key);
		return schema_fail(err, k ? k : node, path, key, "%s", why);
	}
	if (hm->needs_propeller && hm->needs_propeller(sd) && isnan(sd->prop.diameter))
		return schema_fail(err, node, path, "propeller",
		                   "the `%s` model needs a `propeller:` (diameter, max_rpm, ...)", hm->name);
	if (isnan(sd->rudder.area))
		return schema_fail(err, node, path, "rudder", "missing the `rudder:` (area, ...)");
	s = check_twin(sd, node, path, err);
	if (s)
		return s;
	if (sd->hull.sec.n == 0 && sd->hull.off.n == 0 && sd->hull.form.form == SHIP_FORM_TABLE)
		return schema_fail(err, node, path, "hull", "missing the `hull:` with the hull form; " HULL_WAYS);
	return AB_OK;
}

static const schema_field source_fields[] = {
	SF_PATH(struct ship_source, "from", from, SF_REQUIRED, "the ship file this one is derived from"),
	SF_QTYR(struct ship_source, "froude_scale", froude_scale, 0, UNITS_D_NONE, 1.0, 0.01, 100.0,
	        "geometric scale: lengths x lambda, masses x lambda^3, times and speeds x sqrt(lambda)"),
};
static const schema source_schema = SCHEMA_DEF("derive", source_fields, NULL,
	"A ship made from another by Froude scaling; the keys beside `derive` override the scaled values.");

#define S struct ship_def
static const schema_field ship_fields[] = {
	SF_STR(S, "name", name, SF_REQUIRED, "", "name shown in reports"),
	SF_MAP(S, "derive", source, source_schema, 0, "derive from another ship file (optional)"),
	SF_MAP(S, "particulars", p, particulars_schema, SF_REQUIRED, "main particulars"),
	SF_MAP(S, "hull", hull, hull_schema, 0, "hull form"),
	SF_MAP(S, "rudder", rudder, rudder_schema, 0, "rudder and steering gear"),
	SF_MAP(S, "propeller", prop, propeller_schema, 0, "propeller and engine"),
	SF_MAP(S, "resistance", res, resistance_schema, 0, "calm-water resistance"),
	SF_MAP(S, "roll", roll, roll_schema, 0, "roll"),
	{.key = "model", .type = ST_ENUM, .offset = offsetof(S, model), .name_at = model_name_at,
	 .def = SHIP_MODEL_SLENDER, .doc = "hull-force back-end (the registry of sim/hf.c)"},
	SF_MAP(S, "derivative", deriv, derivative_schema, 0, "data of the derivative model"),
	SF_MAP(S, "slender_body", slender, slender_schema, 0, "settings of the slender-body model"),
	SF_MAP(S, "mmg", mmg, mmg_schema, 0, "data of the MMG model"),
};
const schema shipfile_schema = SCHEMA_DEF("ship", ship_fields, check_ship,
	"A ship file: one ship; every quantity with a dimension carries its unit (a bare 0 aside).");

/* Hull-form-only file: `ship: {name, length, beam, draft, sectional_area}`. */
static const schema_field hull_only_inner[] = {
	SF_STR(S, "name", name, SF_REQUIRED, "", "name shown in tables and plots"),
	SF_QTY(S, "length", p.lpp, SF_REQUIRED | SF_POSITIVE, UNITS_D_LENGTH, 0, "length between perpendiculars"),
	SF_QTY(S, "beam", p.beam, SF_REQUIRED | SF_POSITIVE, UNITS_D_LENGTH, 0, "beam"),
	SF_QTY(S, "draft", p.draft, SF_REQUIRED | SF_POSITIVE, UNITS_D_LENGTH, 0, "draft"),
	SF_QTY(S, "displacement", p.mass, SF_NAN_DEFAULT | SF_POSITIVE, UNITS_D_MASS, 0,
	       "displacement (optional; checked against the sections)"),
	SF_QTYR(S, "rho", p.rho, SF_NOSCALE, UNITS_D_DENSITY, 1025.0, 990.0, 1050.0, "water density"),
	SF_QTYR(S, "speed", p.speed, 0, UNITS_D_SPEED, 0.0, 0.0, 30.0, "nominal speed (optional)"),
	SF_QTY(S, "kg", p.kg, SF_NAN_DEFAULT | SF_POSITIVE, UNITS_D_LENGTH, 0,
	       "height of the centre of gravity above the keel (optional; gives GM)"),
	SF_QTY(S, "kyy", p.kyy, SF_NAN_DEFAULT | SF_POSITIVE, UNITS_D_LENGTH, 0,
	       "pitch radius of gyration (optional; default 0.25 length, applied by the seakeeping module)"),
	{.key = "sectional_area", .type = ST_MAP, .offset = offsetof(S, hull), .sub = &sections_schema,
	 .doc = "sectional-area curve (required unless `offsets` are given)"},
	SF_MAP(S, "waterline", hull.wl, waterline_schema, 0, "waterline outline (optional)"),
	{.key = "offsets", .type = ST_LIST, .offset = offsetof(S, hull.off.x), .count_offset = offsetof(S, hull.off.n),
	 .size = SHIPDEF_MAX_STATIONS, .stride = sizeof(double), .sub = &station_schema,
	 .doc = "section offsets, stern first (optional; give the sectional areas and waterline when no table is given)"},
};

/* A hull-form-only file: its curve from a table, a form or the offsets; the offsets read. */
static ab_status check_hull_only(void *obj, const ynode *node, const char *path, ab_error *err)
{
	struct ship_def *sd = obj;
	if (node && !ytree_get(node, "sectional_area") && !ytree_get(node, "offsets"))
		return schema_fail(err, node, path, "sectional_area",
		                   "missing required key \"sectional_area\" (the sectional-area curve), or give the "
		                   "section `offsets:`; " HULL_WAYS);
	char opath[96];
	snprintf(opath, sizeof opath, "%s%soffsets", path, path[0] ? "." : "");
	ab_status s = check_offsets(sd, node ? ytree_get(node, "offsets") : NULL, node, opath, err);
	return s ? s : check_kyy(&sd->p, node, path, err);
}
static const schema hull_only_inner_schema = SCHEMA_DEF("ship (hull form only)", hull_only_inner,
	check_hull_only, NULL);
static const schema_field hull_only_fields[] = {
	{.key = "ship", .type = ST_MAP, .offset = 0, .sub = &hull_only_inner_schema, .flags = SF_REQUIRED,
	 .doc = "the hull"},
};
#undef S
const schema shipfile_hull_only_schema = SCHEMA_DEF("hull-form-only ship file", hull_only_fields, NULL,
	"Enough of a ship for `abeam forces`: length, beam, draft and the sectional-area curve; with "
	"the offsets, the mass, kg and kyy, enough for the seakeeping of a towed model.");

/* ---- loading ---------------------------------------------------------------------------------- */

ab_status shipfile_apply_set(ytree *t, const struct shipfile_set *set, ab_error *err)
{
	ytree *v = ytree_create();
	if (!v)
		return ab_fail(err, AB_ENOMEM, "out of memory");
	char name[200];
	snprintf(name, sizeof name, "--set %s", set->path);
	ab_status s = ytree_load_string(v, set->value, strlen(set->value), name, true, err);
	if (s == AB_EINPUT && err && strstr(err->msg, "the file is empty")) {
		ab_fail_at(err, AB_EINPUT, name, 0, 0, set->path, "no value after '='");
	} else if (s == AB_OK) {
		ytree_clear_marks(ytree_root(v));
		s = ytree_set(t, set->path, ytree_root(v), err);
		if (s)
			ab_error_prefix(err, "--set %s", set->path);
	}
	ytree_destroy(v);
	return s;
}

static bool is_hull_only(const ynode *root)
{
	return ytree_get(root, "ship") && !ytree_get(root, "particulars");
}

/* shipfile_bind_tree, adding every independent error of root's own file to all (may be
 * NULL); a base ship that fails stops there, with its first error. */
static ab_status bind_tree(const ynode *root, int depth, struct ship_def *sd, struct schema_errors *all,
                           ab_error *err)
{
	const ynode *dn = ytree_get(root, "derive");
	if (!dn) {
		schema_defaults(&shipfile_schema, sd);
		return schema_bind_all(&shipfile_schema, sd, root, "", false, all, err);
	}
	if (depth >= MAX_DERIVE_DEPTH)
		return ab_fail_at(err, AB_EINPUT, dn->file, dn->line, dn->col, "derive",
		                  "ships derived from ships more than %d deep (a loop?)", MAX_DERIVE_DEPTH);
	struct ship_source src;
	schema_defaults(&source_schema, &src);
	ab_status s = schema_bind_all(&source_schema, &src, dn, "derive", false, all, err);
	if (s)
		return s;
	ytree *base = ytree_create();
	if (!base)
		return ab_fail(err, AB_ENOMEM, "out of memory");
	s = ytree_load_file(base, src.from, err);
	if (s == AB_OK && is_hull_only(ytree_root(base)))
		s = ab_fail_at(err, AB_EINPUT, dn->file, dn->line, dn->col, "derive.from",
		               "%s is a hull-form-only file; a derived ship needs a full ship file", src.from);
	if (s == AB_OK)
		s = shipfile_bind_tree(ytree_root(base), depth + 1, sd, err);
	if (s == AB_OK)
		s = schema_check(&shipfile_schema, sd, ytree_root(base), "", err);
	ytree_destroy(base);
	if (s) {
		if (err && !strstr(err->msg, "(in the base of"))
			ab_error_prefix(err, "(in the base of %s)", dn->file);
		return s;
	}
	schema_froude_scale(&shipfile_schema, sd, src.froude_scale);
	scale_offsets(&sd->hull.off, src.froude_scale);
	s = schema_bind_all(&shipfile_schema, sd, root, "", true, all, err);
	if (s == AB_OK)
		sd->source.froude_scale = src.froude_scale;
	return s;
}

ab_status shipfile_bind_tree(const ynode *root, int depth, struct ship_def *sd, ab_error *err)
{
	return bind_tree(root, depth, sd, NULL, err);
}

/* ---- defaults and warnings ------------------------------------------------------------- */

/* The node of a ship field (dotted, as shipdef_complete names it) under root, or of the
 * nearest mapping above it that the file has, or root. */
static const ynode *node_at(const struct ship_def *sd, const ynode *root, const char *prefix, const char *field)
{
	if (sd->source.hull_only && strncmp(field, "hull.", 5) == 0)
		field += 5;
	char full[256];
	snprintf(full, sizeof full, "%s%s%s%s", prefix, prefix[0] ? "." : "", sd->source.hull_only ? "ship." : "",
	         field);
	const ynode *n = ytree_find(root, full + strlen(prefix) + (prefix[0] ? 1 : 0));
	for (char *dot; !n && (dot = strrchr(full, '.')) != NULL;) {
		*dot = '\0';
		n = ytree_find(root, full + strlen(prefix) + (prefix[0] ? 1 : 0));
	}
	return n ? n : root;
}

/* Adds a warning about field (at its node, or its mapping's when the file lacks it). */
static void ship_warn(struct ship_def *sd, const ynode *root, const char *prefix, const char *field,
                      const char *fmt, ...) AB_PRINTF(5, 6);
static void ship_warn(struct ship_def *sd, const ynode *root, const char *prefix, const char *field,
                      const char *fmt, ...)
{
	struct ship_source *src = &sd->source;
	if (src->nwarnings >= SHIPDEF_MAX_WARNINGS)
		return;
	ab_error *w = &src->warnings[src->nwarnings++];
	ab_error_clear(w);
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(w->msg, sizeof w->msg, fmt, ap);
	va_end(ap);
	const ynode *n = root ? node_at(sd, root, prefix, field) : NULL;
	if (n) {
		ab_strlcpy(w->file, n->file, sizeof w->file);
		w->line = n->line;
		w->column = n->col;
	}
	snprintf(w->field, sizeof w->field, "%s%s%s", prefix, prefix[0] ? "." : "", field);
}

/* What a planner may leave out, filled with the value a naval architect would take and
 * announced with its source (docs/ships.md, "Defaults and warnings"). kxx: the usual 0.35
 * to 0.40 B, the upper end as the strip module and the shipped files take (0.4 B);
 * kzz: 0.25 L, the usual estimate of a ship's yaw (and pitch) radius. */
#define DEFAULT_KXX_B 0.40
#define DEFAULT_KZZ_L 0.25
static void apply_defaults(struct ship_def *sd, const ynode *root, const char *prefix)
{
	struct ship_particulars *p = &sd->p;
	if (isnan(p->kxx)) {
		p->kxx = DEFAULT_KXX_B * p->beam;
		ship_warn(sd, root, prefix, "particulars.kxx",
		          "kxx not given: %.4g m = 0.40 B taken (roll radii of gyration are usually 0.35 to 0.40 B; "
		          "give kxx from the weight estimate)", p->kxx);
	}
	if (isnan(p->kzz)) {
		p->kzz = DEFAULT_KZZ_L * p->lpp;
		ship_warn(sd, root, prefix, "particulars.kzz",
		          "kzz not given: %.4g m = 0.25 L taken (the usual estimate of a ship's yaw radius of "
		          "gyration; give kzz from the weight estimate)", p->kzz);
	}
}

/* Limits of the plausibility warnings (docs/ships.md, "Defaults and warnings"): the rudder
 * area is usually 1.5 to 2.5 % of L T (DNV's minimum, (L T/100)(1 + 25 (B/L)^2), is about
 * 1.1 %), warned outside 0.8 to 5 %; kzz/L is 0.22 to 0.28 for ships (MARINER 0.222,
 * KVLCC2 0.25), warned outside 0.18 to 0.32; the Froude number at the nominal speed
 * against the 0.30 the hull-force models are made for (no wave making; scenario.c warns
 * the same of a scenario's initial speed). */
#define WARN_RUDDER_LO 0.008
#define WARN_RUDDER_HI 0.05
#define WARN_KZZ_LO 0.18
#define WARN_KZZ_HI 0.32
#define WARN_FROUDE_SHIP 0.30

static void plausibility_warnings(struct ship_def *sd, const ynode *root, const char *prefix)
{
	const struct ship_particulars *p = &sd->p;
	struct shipdef_summary sum;
	shipdef_summarize(sd, &sum);
	if (sum.cm > 1.0)
		ship_warn(sd, root, prefix,
		          sd->hull.form.form == SHIP_FORM_PARABOLIC ? "hull.sectional_area.midship_area" : "hull.sectional_area",
		          "Cm = %.4f: the largest section is fuller than B x T (taken, as published figures can be; "
		          "more than 1.02 is refused)", sum.cm);
	if (sd->source.hull_only)
		return;
	double ar = sd->rudder.area / (p->lpp * p->draft);
	if (isfinite(ar) && (ar < WARN_RUDDER_LO || ar > WARN_RUDDER_HI))
		ship_warn(sd, root, prefix, "rudder.area",
		          "the rudder area is %.2f %% of L T; ships have 1.5 to 2.5 %% (a wrong unit, or a rudder "
		          "for several?)", 100.0 * ar);
	double kz = p->kzz / p->lpp;
	if (kz < WARN_KZZ_LO || kz > WARN_KZZ_HI)
		ship_warn(sd, root, prefix, "particulars.kzz",
		          "kzz = %.3f L; a ship's is 0.22 to 0.28 L (the yaw inertia sets how fast she turns)", kz);
	if (sum.froude > WARN_FROUDE_SHIP)
		ship_warn(sd, root, prefix, "particulars.speed",
		          "Froude number %.2f at the nominal speed: beyond the %.2f the hull-force models are made for "
		          "(no wave making)", sum.froude, WARN_FROUDE_SHIP);
}

/* The nominal speed within the engine's reach: the steady straight course at it must need
 * no more than max_rpm, else `abeam maneuver` and every run from that speed fail later,
 * far from the key at fault. A model whose build fails here is left to the caller's
 * build, which reports it; a model without a shaft (a derivative set's own X(u)) is not
 * judged. */
static ab_status check_speed(const struct ship_def *sd, ab_error *err)
{
	if (sd->source.hull_only || isnan(sd->prop.diameter) || !(sd->p.speed > 0.0))
		return AB_OK;
	struct ship_model *m = ab_calloc(1, sizeof *m);
	if (!m)
		return ab_fail(err, AB_ENOMEM, "out of memory");
	ab_error e;
	ab_status s = AB_OK;
	double v, d, n;
	if (ship_model_init(m, sd, &e) == AB_OK && m->uses_rpm && ship_trim(m, sd->p.speed, &v, &d, &n, &e) != AB_OK) {
		double top = m->nrpm ? m->rpm_u[m->nrpm - 1] : 0.0;
		s = ab_fail(err, AB_EINPUT,
		            "the nominal speed %.4g kn is out of the engine's reach: with the propeller of %.4g m at "
		            "max_rpm %.4g rpm the steady course stops at %.3g kn (of the speeds tried, in steps of a tenth "
		            "of the nominal; %s); lower the speed, or raise max_rpm, the pitch ratio or the diameter",
		            sd->p.speed / AB_KNOT, sd->prop.diameter, 60.0 * sd->prop.rpm_max, top / AB_KNOT, e.msg);
		ab_strlcpy(err->field, "particulars.speed", sizeof err->field);
	}
	ab_free(m);
	return s;
}

ab_status shipfile_finish(struct ship_def *sd, const ynode *root, const char *prefix, ab_error *err)
{
	const schema *sch = sd->source.hull_only ? &shipfile_hull_only_schema : &shipfile_schema;
	ab_status s = schema_check(sch, sd, root, prefix, err);
	if (s)
		return s;
	ab_error e;
	ab_error_clear(&e);
	sd->source.nwarnings = 0;
	if (!sd->source.hull_only)
		apply_defaults(sd, root, prefix);
	s = shipdef_complete(sd, &e);
	if (s == AB_OK)
		s = check_speed(sd, &e);
	if (s == AB_OK) {
		plausibility_warnings(sd, root, prefix);
		return AB_OK;
	}
	if (err) {
		*err = e;
		const ynode *n = node_at(sd, root, prefix, e.field);
		ab_strlcpy(err->file, n->file, sizeof err->file);
		err->line = n->line;
		err->column = n->col;
	}
	return s;
}

ab_status shipfile_load(const char *path, const struct shipfile_set *sets, size_t nsets, bool hull_only_ok,
                        struct ship_def *out, ab_error *err)
{
	return shipfile_load_all(path, sets, nsets, hull_only_ok, out, NULL, err);
}

ab_status shipfile_load_all(const char *path, const struct shipfile_set *sets, size_t nsets, bool hull_only_ok,
                            struct ship_def *out, struct schema_errors *all, ab_error *err)
{
	ytree *t = ytree_create();
	struct ship_def *sd = ab_calloc(1, sizeof *sd);
	ab_status s = (t && sd) ? AB_OK : ab_fail(err, AB_ENOMEM, "out of memory");
	if (s == AB_OK)
		s = ytree_load_file(t, path, err);
	for (size_t i = 0; s == AB_OK && i < nsets; i++)
		s = shipfile_apply_set(t, &sets[i], err);
	if (s == AB_OK && is_hull_only(ytree_root(t))) {
		if (!hull_only_ok) {
			const ynode *r = ytree_root(t);
			s = ab_fail_at(err, AB_EINPUT, r->file, r->line, r->col, "ship",
			               "this is a hull-form-only file (`ship:`); this command needs a full ship file "
			               "with particulars, rudder and propeller");
		} else {
			schema_defaults(&shipfile_schema, sd);
			s = schema_bind_all(&shipfile_hull_only_schema, sd, ytree_root(t), "", false, all, err);
			sd->source.hull_only = 1;
		}
	} else if (s == AB_OK) {
		s = bind_tree(ytree_root(t), 0, sd, all, err);
	}
	/* the checks across fields run only on a file whose every field passed: one that
	 * failed would be reported again, through a check that reads its default */
	if (s == AB_OK)
		s = shipfile_finish(sd, ytree_root(t), "", err);
	if (s == AB_OK)
		*out = *sd;
	else if (all && all->n == 0)
		(void)schema_errors_add(all, err); /* a failure before or after binding: the list holds it too */
	ab_free(sd);
	ytree_destroy(t);
	return s;
}
