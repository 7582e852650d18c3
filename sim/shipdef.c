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

/* The largest midship coefficient let through. Above 1 the midship section is fuller than
 * its rectangle B x T, which a real section is not; but published particulars round: the
 * KING GEORGE V's quoted midship section is 1.1 % more than B T (Cm = 1.011, kept as
 * published in scenarios/ships/king-george-v.yaml). So 1 to 1.02 passes (with a warning)
 * and more is a wrong area, beam or draft (docs/ships.md, "The checks"). */
#define SHIPDEF_CM_MAX 1.02

/* Proportions that make a too-small BM the likely cause of a negative GM: L/B above 12
 * or B/T below 1.5 are outside displacement ships (a Wigley hull has L/B 10, B/T 1.6; a
 * beam in feet read as metres gives L/B near 30), so the beam is named, else the KG. */
#define SHIPDEF_GM_LB 12.0
#define SHIPDEF_GM_BT 1.5
/* B/T above this (wide ferries and barges reach 5) makes the draft the likely culprit of
 * a section fuller than B x T: a draft in feet read as metres gives B/T near 9. */
#define SHIPDEF_BT_MAX 6.0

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

/* Names field in err, which ab_fail (the argument, evaluated first) has filled: s. */
static ab_status at_field(ab_error *err, const char *field, ab_status s)
{
	if (err)
		ab_strlcpy(err->field, field, sizeof err->field);
	return s;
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

/* Where the parabolic form's volume came from: the key to name when it is wrong. */
static const char *form_volume_field(const struct ship_form_def *f, int from_particulars)
{
	if (from_particulars)
		return "particulars.displacement";
	return isfinite(f->displacement) ? "hull.sectional_area.displacement" : "hull.sectional_area.volume";
}

/* A midship area and a volume whose prismatic Cp = V/(Sm L) is no ship's: names the
 * volume's key, and a mass in kg meant as t (or the reverse) when 1000 times would fit. */
static ab_status parabolic_cp_fail(const struct ship_form_def *f, double cp, int from_p, ab_error *err)
{
	const char *hint = cp * 1000.0 > 0.2 && cp * 1000.0 < 0.95   ? ": a mass in kg where t was meant?"
	                   : cp / 1000.0 > 0.2 && cp / 1000.0 < 0.95 ? ": a mass in t where kg was meant?"
	                   : cp < 0.2 ? " (or the midship area too large)" : " (or the midship area too small)";
	ab_fail(err, AB_EINPUT,
	        "the displacement (V = %.6g m^3) and the midship area %.6g m^2 give a prismatic coefficient "
	        "Cp = V/(Sm L) = %.3g, and a ship's is 0.2 to 0.95: the displacement is too %s%s",
	        f->volume, f->midship_area, cp, cp < 0.2 ? "small" : "large", hint);
	ab_strlcpy(err->field, form_volume_field(f, from_p), sizeof err->field);
	return AB_EINPUT;
}

static ab_status complete_form(struct ship_def *sd, ab_error *err)
{
	struct ship_form_def *f = &sd->hull.form;
	if (f->form != SHIP_FORM_PARABOLIC)
		return AB_OK;
	double L = sd->p.lpp;
	if (isnan(f->volume) && isfinite(f->displacement))
		f->volume = f->displacement / sd->p.rho;
	int vol_from_p = isnan(f->volume) && isfinite(sd->p.mass);
	if (vol_from_p)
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
		if (f->midship_area > SHIPDEF_CM_MAX * sd->p.beam * sd->p.draft)
			return at_field(err, "hull.sectional_area.form",
			                ab_fail(err, AB_EINPUT,
			                        "the parabolic form (p = %.4g) that holds the displacement needs a midship "
			                        "area of %.6g m^2, Cm = Sm/(B T) = %.3f, more than %.2f: give the "
			                        "midship_area, or use `form: coefficients` with cm",
			                        f->exponent, f->midship_area, f->midship_area / (sd->p.beam * sd->p.draft),
			                        SHIPDEF_CM_MAX));
	} else if (isnan(f->exponent)) {
		if (isnan(f->volume)) {
			f->exponent = 2.0;
		} else {
			double cp = f->volume / (f->midship_area * L);
			if (!(cp > 0.2 && cp < 0.95))
				return parabolic_cp_fail(f, cp, vol_from_p, err);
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

/* ---- the coefficient form (docs/theory/hull.md §2a) ------------------------------------ */

/* The half-body prismatics the form may use: exponents p = C/(1 - C) from 0.5 (a hollow,
 * pointed end) to 10 (a nearly parallel body, as the parabolic form's exponent range) */
#define COEF_C_MIN (1.0 / 3.0)
#define COEF_C_MAX (10.0 / 11.0)

/* Cb given beside a displacement: planners round Cb to 2 or 3 figures (0.005 of 0.5 is
 * 1 %); 2 % apart is another displacement, draft or unit. The same for Cb against Cp Cm. */
#define COEF_CB_TOL 0.02

/* First moment of a half body S = Sm (1 - xi^p) on xi in [0, 1], over Sm:
 * p/(2 (p + 2)) = C/(2 (2 - C)) with C = p/(p + 1) (docs/theory/hull.md eq. 2b) */
static double half_body_moment(double c)
{
	return c / (2.0 * (2.0 - c));
}

/* LCB [m] of the two-part form with half-body prismatics cf (fore) and ca (aft): eq. 2b */
static double coef_lcb(double cf, double ca, double lpp)
{
	return 0.5 * lpp * (half_body_moment(cf) - half_body_moment(ca)) / (cf + ca);
}

/* Cb, Cp and Cm of the form from the displacement and what the file gives of them. */
static ab_status coef_fineness(struct ship_def *sd, double *vol, ab_error *err)
{
	struct ship_form_def *f = &sd->hull.form;
	const struct ship_particulars *p = &sd->p;
	double lbt = p->lpp * p->beam * p->draft;
	if (isnan(*vol) && isnan(f->cb))
		return fail_field(err, "hull.sectional_area.cb",
		                  "the coefficient form needs a displacement or cb (got neither: %g, %g)", *vol, f->cb);
	if (isnan(*vol))
		*vol = f->cb * lbt;
	double cb = *vol / lbt;
	if (isfinite(f->cb) && fabs(f->cb / cb - 1.0) > COEF_CB_TOL)
		return fail_field(err, "hull.sectional_area.cb",
		                  "cb = %.4g, but the displacement over L B T gives Cb = %.4g: the displacement, a "
		                  "main dimension or cb is wrong (more than 2 %% apart)", f->cb, cb);
	if (isnan(f->cm) && isnan(f->cp))
		return fail_field(err, "hull.sectional_area.cm",
		                  "the coefficient form needs cm or cp (or both; got %g and %g)", f->cm, f->cp);
	if (isfinite(f->cm) && isfinite(f->cp) && fabs(f->cp * f->cm / cb - 1.0) > COEF_CB_TOL)
		return fail_field(err, "hull.sectional_area.cp",
		                  "Cb = Cp Cm, but cp x cm = %.4g and Cb = %.4g (from the displacement and L B T): one "
		                  "of cp, cm or the displacement is wrong", f->cp * f->cm, cb);
	int cp_given = isfinite(f->cp);
	if (isnan(f->cm))
		f->cm = cb / f->cp;
	f->cp = cb / f->cm;
	if (f->cm > 1.0)
		return fail_field(err, "hull.sectional_area.cp",
		                  "Cm = Cb/Cp = %.4g is more than 1 (a midship section fuller than B x T): cp is too "
		                  "small for Cb = %.4g", f->cm, cb);
	if (!cp_given && f->cp > COEF_C_MAX)
		return fail_field(err, "hull.sectional_area.cm",
		                  "Cp = Cb/Cm = %.4g: Cb = %.4g must be less than Cm (a hull finer than its midship "
		                  "section's prism): cm is too small, or the displacement too large", f->cp, cb);
	f->cb = cb;
	return AB_OK;
}

/* The fore and after bodies' prismatics that hold Cp and the LCB: cf + ca = 2 Cp, and the
 * LCB of eq. 2b increases with cf, so bisection on cf finds it (docs/theory/hull.md §2a). */
static ab_status coef_split(struct ship_form_def *f, double lpp, ab_error *err)
{
	double lo = fmax(COEF_C_MIN, 2.0 * f->cp - COEF_C_MAX), hi = fmin(COEF_C_MAX, 2.0 * f->cp - COEF_C_MIN);
	if (!(lo <= hi))
		return fail_field(err, "hull.sectional_area.cp",
		                  "Cp = %.4g is outside what the form can make (%.3f to 0.909)", f->cp, COEF_C_MIN);
	double a = coef_lcb(lo, 2.0 * f->cp - lo, lpp), b = coef_lcb(hi, 2.0 * f->cp - hi, lpp);
	if (f->lcb < a || f->lcb > b) {
		ab_fail(err, AB_EINPUT,
		        "an LCB of %.4g m is out of reach with Cp = %.4g: the form's LCB lies between %.4g m and "
		        "%.4g m (%.2f %% to %.2f %% of L)", f->lcb, f->cp, a, b, 100.0 * a / lpp, 100.0 * b / lpp);
		ab_strlcpy(err->field, "hull.sectional_area.lcb", sizeof err->field);
		return AB_EINPUT;
	}
	for (int i = 0; i < 200 && hi - lo > 1e-15; i++) {
		double mid = 0.5 * (lo + hi);
		if (coef_lcb(mid, 2.0 * f->cp - mid, lpp) < f->lcb)
			lo = mid;
		else
			hi = mid;
	}
	double cf = 0.5 * (lo + hi), ca = 2.0 * f->cp - cf;
	f->p_fwd = cf / (1.0 - cf);
	f->p_aft = ca / (1.0 - ca);
	return AB_OK;
}

/* The stations of the form, S = Sm (1 - |xi|^p) with p the fore or after body's (eq. 2a),
 * and when cwp is given the waterline b = (B/2) (1 - |xi|^q), q = Cwp/(1 - Cwp) (eq. 3a);
 * every section must fit in the rectangle of its waterline beam and the draft. */
static ab_status coef_stations(struct ship_def *sd, ab_error *err)
{
	struct ship_form_def *f = &sd->hull.form;
	struct ship_sections *sec = &sd->hull.sec;
	struct ship_waterline *wl = &sd->hull.wl;
	double L = sd->p.lpp, sm = f->cm * sd->p.beam * sd->p.draft;
	f->q_wl = isfinite(f->cwp) ? f->cwp / (1.0 - f->cwp) : AB_NAN;
	if (isfinite(f->q_wl) && wl->n)
		return fail_field(err, "hull.sectional_area.cwp", "give cwp or a `waterline:` table, not both (%g, %g "
		                  "stations)", f->cwp, (double)wl->n);
	sec->n = sec->narea = (size_t)f->stations;
	sec->nbeam = sec->ndraft = 0;
	if (isfinite(f->q_wl))
		wl->n = wl->nhb = sec->n;
	int gen_wl = isfinite(f->q_wl);
	for (size_t i = 0; i < sec->n; i++) {
		double xi = -1.0 + 2.0 * (double)i / (double)(sec->n - 1);
		sec->x[i] = 0.5 * L * xi;
		sec->area[i] = sm * (1.0 - pow(fabs(xi), xi > 0.0 ? f->p_fwd : f->p_aft));
		if (!gen_wl)
			continue;
		wl->x[i] = sec->x[i];
		wl->half_breadth[i] = 0.5 * sd->p.beam * (1.0 - pow(fabs(xi), f->q_wl));
		if (sec->area[i] > 2.0 * wl->half_breadth[i] * sd->p.draft * (1.0 + 1e-12))
			return fail_field(err, "hull.sectional_area.cwp",
			                  "Cwp = %.4g is too fine for the sections: at x = %.4g m the section would be "
			                  "fuller than its waterline beam times the draft (raise cwp, or lower cp or cm)",
			                  f->cwp, sec->x[i]);
	}
	return AB_OK;
}

static ab_status complete_coefficients(struct ship_def *sd, ab_error *err)
{
	struct ship_form_def *f = &sd->hull.form;
	double vol = isfinite(f->volume) ? f->volume : isfinite(f->displacement) ? f->displacement / sd->p.rho
	                                                                          : shipdef_volume(sd);
	ab_status s = coef_fineness(sd, &vol, err);
	if (s)
		return s;
	f->volume = vol;
	if (isnan(f->lcb))
		f->lcb = isfinite(sd->p.lcg) ? sd->p.lcg : 0.0;
	if (f->stations % 2 == 0)
		return fail_field(err, "hull.sectional_area.stations",
		                  "the coefficient form needs an odd number of stations (one at midship), got %g (%g "
		                  "intervals)", (double)f->stations, (double)(f->stations - 1));
	s = coef_split(f, sd->p.lpp, err);
	return s ? s : coef_stations(sd, err);
}

/* The largest section within B x T (to SHIPDEF_CM_MAX) and the displacement within the
 * largest section's prism (Cb <= Cm, i.e. Cp <= 1); field names the sections' key. */
static ab_status check_fullness(const struct ship_def *sd, const struct hull_curve *c, const char *field,
                                ab_error *err)
{
	const struct ship_particulars *p = &sd->p;
	const struct ship_form_def *f = &sd->hull.form;
	double sm = hull_max_area(c, NULL), bt = p->beam * p->draft;
	char key[64];
	ab_strlcpy(key, field, sizeof key);
	if (f->form == SHIP_FORM_PARABOLIC)
		ab_strlcpy(key, "hull.sectional_area.midship_area", sizeof key);
	else if (f->form == SHIP_FORM_TABLE && strcmp(field, "hull.sectional_area") == 0)
		ab_strlcpy(key, "hull.sectional_area.area", sizeof key);
	if (p->lpp / p->beam > SHIPDEF_GM_LB || p->beam / p->draft < SHIPDEF_GM_BT)
		ab_strlcpy(key, "particulars.beam", sizeof key); /* no ship's proportions: the beam first */
	else if (p->beam / p->draft > SHIPDEF_BT_MAX)
		ab_strlcpy(key, "particulars.draft", sizeof key);
	if (sm > SHIPDEF_CM_MAX * bt)
		return at_field(err, key,
		                ab_fail(err, AB_EINPUT,
		                        "the largest section, %.6g m^2, is more than B x T = %.6g m^2 (beam %.6g m, draft "
		                        "%.6g m): Cm = %.3f, and %.2f is the most a section can have; a wrong area, beam "
		                        "or draft (or unit)", sm, bt, p->beam, p->draft, sm / bt, SHIPDEF_CM_MAX));
	double v = isfinite(p->mass) ? shipdef_volume(sd) : hull_volume(c);
	if (v > sm * p->lpp)
		return at_field(err, isfinite(p->mass) ? "particulars.displacement" : key,
		                ab_fail(err, AB_EINPUT,
		                        "the displaced volume %.6g m^3 is more than the largest section times the length "
		                        "(%.6g m^2 x %.6g m): Cp = %.3f > 1, Cb above Cm; the displacement or the "
		                        "sections are wrong", v, sm, p->lpp, v / (sm * p->lpp)));
	return AB_OK;
}

/* A negative GM, with its parts and the likely culprit: the beam when the proportions are
 * no ship's (a small BM), else the height of the centre of gravity (cg_field). */
static ab_status gm_fail(const struct ship_def *sd, double kb, double bm, const char *cg_field, ab_error *err)
{
	const struct ship_particulars *p = &sd->p;
	double lb = p->lpp / p->beam, bt = p->beam / p->draft;
	int beam = lb > SHIPDEF_GM_LB || bt < SHIPDEF_GM_BT;
	ab_fail(err, AB_EINPUT,
	        "GM = KB + BM - KG = %.3f + %.3f - %.3f = %.3f m: the ship would capsize; %s (L/B = %.3g, B/T = %.3g)",
	        kb, bm, p->kg, p->gm,
	        beam ? "BM = I_T/V is small because the beam is small for the length and draft: a beam in a wrong unit?"
	             : "KG too high?",
	        lb, bt);
	return at_field(err, beam ? "particulars.beam" : cg_field, AB_EINPUT);
}

static ab_status complete_hydrostatics(struct ship_def *sd, const struct hull_curve *c, const char *field,
                                      const char *cg_field, ab_error *err)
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
	ab_status s = check_fullness(sd, c, field, err);
	if (s)
		return s;
	struct hull_waterplane wp = hull_waterplane(sd, c);
	struct ship_particulars *p = &sd->p;
	if (isnan(p->gm) && isfinite(p->kg)) {
		double v = isfinite(p->mass) ? shipdef_volume(sd) : vol;
		double kb = hull_kb_morrish(p->draft, v, wp.area);
		p->gm = kb + wp.it / v - p->kg;
		if (!(p->gm > 0.0))
			return gm_fail(sd, kb, wp.it / v, cg_field, err);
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
	const char *cg_field = isnan(p->zg) && isfinite(p->kg) ? "particulars.kg" : "particulars.zg";
	if (isnan(p->zg) && isfinite(p->kg))
		p->zg = p->kg - p->draft;
	else if (isnan(p->kg) && isfinite(p->zg))
		p->kg = p->zg + p->draft;
	int derived;
	ab_status s = complete_offsets(sd, &derived, err);
	if (s)
		return s;
	s = sd->hull.form.form == SHIP_FORM_COEFFICIENTS ? complete_coefficients(sd, err) : complete_form(sd, err);
	if (s)
		return s;
	struct hull_curve c;
	hull_curve_init(&c, &sd->hull, p->lpp);
	if (!derived && (s = check_offsets_curve(sd, &c, err)) != AB_OK)
		return s;
	s = complete_hydrostatics(sd, &c, derived ? "hull.offsets" : "hull.sectional_area", cg_field, err);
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
