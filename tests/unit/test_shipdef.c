/*
 * test_shipdef.c - what shipdef_complete derives (parabolic forms, GM, form
 * coefficients, appendage positions) and the errors it gives, and shipdef_summarize on
 * the MARINER file.
 *
 * References: the power-law body V = Sm L p/(p+1), so Cp = p/(p+1) and p = Cp/(1 - Cp)
 * (docs/theory/hull.md §2); a box barge has KB = T/2 (Morrish: T (5/6 - 1/3)) and
 * BM = It/V = (L B^3/12)/(L B T) = B^2/(12 T) (any text on hydrostatics, e.g. Rawson &
 * Tupper, Basic Ship Theory, §4); MARINER primes m' = 798e-5, Iz' = 39.2e-5,
 * xG' = -0.023 (Chislett & Strom-Tejsen 1965 via MSS mariner.m), and the file's design
 * notes at the top of scenarios/ships/mariner.yaml. Sections from offsets: a box B x T
 * holds B T, a triangle (V) B T/2 with its centroid 2T/3 above the keel.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "scenarios/shipfile.h"
#include "sim/hull.h"
#include "sim/shipdef.h"
#include "tests/testutil.h"

/* A ship as the loader leaves it before completion: every "NaN: derived" field NaN. */
static struct ship_def *base_def(double L, double B, double T, double mass)
{
	struct ship_def *sd = calloc(1, sizeof *sd);
	assert_non_null(sd);
	struct ship_particulars *p = &sd->p;
	p->lpp = L;
	p->beam = B;
	p->draft = T;
	p->mass = mass;
	p->rho = 1025.0;
	p->kg = p->zg = p->gm = p->lcg = NAN;
	p->kxx = 0.4 * B;
	p->kzz = 0.25 * L;
	struct ship_form_def *f = &sd->hull.form;
	f->form = SHIP_FORM_TABLE;
	f->midship_area = f->volume = f->displacement = f->exponent = NAN;
	f->stations = 41;
	sd->res.cm = sd->res.cwp = sd->res.lcb = sd->res.wetted = NAN;
	sd->rudder.area = 10.0;
	sd->rudder.aspect = 1.6;
	sd->rudder.x = sd->rudder.z = sd->rudder.x_h = NAN;
	sd->prop.diameter = 4.0;
	sd->prop.x = sd->prop.wake = sd->prop.thrust_deduction = NAN;
	return sd;
}

static void parabolic(struct ship_def *sd, double sm, double volume, double exponent)
{
	sd->hull.form.form = SHIP_FORM_PARABOLIC;
	sd->hull.form.midship_area = sm;
	sd->hull.form.volume = volume;
	sd->hull.form.exponent = exponent;
}

static void test_parabolic_fit(void **state)
{
	(void)state;
	const double L = 120.0, B = 18.0, T = 6.0, rho = 1025.0, V = 7000.0;
	ab_error e;
	/* midship area and displacement: p fitted so that V = Sm L p/(p+1) */
	struct ship_def *sd = base_def(L, B, T, V * rho);
	parabolic(sd, 95.0, NAN, NAN);
	sd->p.zg = 0.0;
	if (shipdef_complete(sd, &e))
		fail_msg("%s", e.msg);
	double cp = V / (95.0 * L);
	/* the same formula: rounding of V = m/rho and two quotients, a few ulp of p ~ 4 */
	tu_assert_near(sd->hull.form.exponent, cp / (1.0 - cp), 3e-14);
	tu_assert_rel(sd->hull.form.volume, V, 2e-16); /* one division */
	/* the stations for plots and strips are the power law, evenly spaced, ends at +-L/2 */
	struct ship_sections *sec = &sd->hull.sec;
	assert_int_equal(sec->n, 41);
	assert_int_equal(sec->narea, 41);
	assert_int_equal(sec->nbeam, 0);
	assert_true(sec->x[0] == -0.5 * L && sec->x[40] == 0.5 * L && sec->x[20] == 0.0);
	struct hull_curve c;
	hull_curve_power(&c, 95.0, sd->hull.form.exponent, 0.0, 0.5 * L);
	for (size_t i = 0; i < sec->n; i++)
		assert_true(sec->area[i] == hull_area(&c, sec->x[i], NULL));
	/* the curve's volume is the displacement: the check of complete_form holds to 1e-9,
	 * and Cp = V/(Sm L) by construction */
	struct hull_curve cc;
	hull_curve_init(&cc, &sd->hull, L);
	tu_assert_rel(hull_volume(&cc), V, 1e-12);
	/* form coefficients derived from the curve: Cm = Sm/(B T), LCB = 0 (symmetric power
	 * law: hull_moment is exactly 0); one quotient: 1 ulp */
	tu_assert_near(sd->res.cm, 95.0 / (B * T), 1e-15);
	assert_true(sd->res.lcb == 0.0);
	free(sd);

	/* the displacement given on the form itself (a hull-form-only file has no mass) */
	sd = base_def(L, B, T, NAN);
	parabolic(sd, 95.0, NAN, NAN);
	sd->hull.form.displacement = V * rho;
	if (shipdef_complete(sd, &e))
		fail_msg("%s", e.msg);
	tu_assert_rel(sd->hull.form.volume, V, 2e-16); /* as above */
	tu_assert_near(sd->hull.form.exponent, cp / (1.0 - cp), 3e-14);
	assert_true(isnan(sd->p.gm)); /* no KG: no GM */
	free(sd);

	/* displacement only: the parabola (p = 2) and Sm = V (p+1)/(p L) */
	sd = base_def(L, B, T, V * rho);
	parabolic(sd, NAN, NAN, NAN);
	if (shipdef_complete(sd, &e))
		fail_msg("%s", e.msg);
	assert_true(sd->hull.form.exponent == 2.0);
	tu_assert_near(sd->hull.form.midship_area, V * 1.5 / L, 1e-12 * V / L); /* rounding */
	free(sd);

	/* displacement and exponent: Sm from them */
	sd = base_def(L, B, T, V * rho);
	parabolic(sd, NAN, NAN, 3.0);
	if (shipdef_complete(sd, &e))
		fail_msg("%s", e.msg);
	tu_assert_near(sd->hull.form.midship_area, V * 4.0 / (3.0 * L), 1e-12 * V / L); /* rounding */
	free(sd);

	/* midship area only (no mass, no displacement): the parabola */
	sd = base_def(L, B, T, NAN);
	parabolic(sd, 80.0, NAN, NAN);
	if (shipdef_complete(sd, &e))
		fail_msg("%s", e.msg);
	assert_true(sd->hull.form.exponent == 2.0 && sd->hull.form.midship_area == 80.0);
	free(sd);

	/* all three, consistent: accepted as given */
	sd = base_def(L, B, T, NAN);
	parabolic(sd, 90.0, 90.0 * L * 1.5 / 2.5, 1.5);
	if (shipdef_complete(sd, &e))
		fail_msg("%s", e.msg);
	assert_true(sd->hull.form.exponent == 1.5 && sd->hull.form.midship_area == 90.0);
	free(sd);
}

static void expect_error(struct ship_def *sd, const char *field, const char *want)
{
	ab_error e;
	ab_error_clear(&e);
	ab_status s = shipdef_complete(sd, &e);
	if (s != AB_EINPUT)
		fail_msg("accepted (%s)", want);
	assert_int_equal(e.status, AB_EINPUT);
	if (strcmp(e.field, field) != 0)
		fail_msg("field \"%s\", expected \"%s\" (%s)", e.field, field, e.msg);
	if (!strstr(e.msg, want))
		fail_msg("\"%s\" lacks \"%s\"", e.msg, want);
	free(sd);
}

static void test_parabolic_errors(void **state)
{
	(void)state;
	const double L = 120.0, B = 18.0, T = 6.0, rho = 1025.0, V = 7000.0;
	/* over-determined: Sm, p and V that disagree (the curve holds Sm L p/(p+1)) */
	struct ship_def *sd = base_def(L, B, T, V * rho);
	parabolic(sd, 95.0, NAN, 2.0);
	expect_error(sd, "hull.sectional_area.exponent", "midship area, exponent and volume disagree");
	sd = base_def(L, B, T, NAN);
	parabolic(sd, 95.0, 5000.0, 1.0);
	expect_error(sd, "hull.sectional_area.exponent", "the curve holds 5700 m^3, not 5000 m^3");
	/* Cp out of 0.2..0.95: too full and too fine */
	sd = base_def(L, B, T, V * rho);
	parabolic(sd, V / (0.96 * L), NAN, NAN);
	expect_error(sd, "particulars.displacement", "prismatic coefficient Cp = V/(Sm L) = 0.96, and a ship's is 0.2 "
	             "to 0.95: the displacement is too large (or the midship area too small)");
	sd = base_def(L, B, T, V * rho);
	parabolic(sd, V / (0.19 * L), NAN, NAN);
	expect_error(sd, "particulars.displacement", "Cp = V/(Sm L) = 0.19, and a ship's is 0.2 to 0.95: the "
	             "displacement is too small (or the midship area too large)");
	/* just inside the range: accepted */
	ab_error e;
	sd = base_def(L, B, T, V * rho);
	parabolic(sd, V / (0.94 * L), NAN, NAN);
	assert_int_equal(shipdef_complete(sd, &e), AB_OK);
	free(sd);
	/* nothing to scale the curve by */
	sd = base_def(L, B, T, NAN);
	parabolic(sd, NAN, NAN, 2.0);
	expect_error(sd, "hull.sectional_area.midship_area", "needs a midship area or a displacement");
}

/* A box barge from a table: constant sections B T, and beams B. */
static struct ship_def *box(double L, double B, double T)
{
	struct ship_def *sd = base_def(L, B, T, 1025.0 * L * B * T);
	struct ship_sections *sec = &sd->hull.sec;
	sec->n = sec->narea = sec->nbeam = 5;
	for (size_t i = 0; i < 5; i++) {
		sec->x[i] = -0.5 * L + L * (double)i / 4.0;
		sec->area[i] = B * T;
		sec->beam[i] = B;
	}
	return sd;
}

static void test_box_gm(void **state)
{
	(void)state;
	const double L = 80.0, B = 16.0, T = 4.0;
	struct ship_def *sd = box(L, B, T);
	sd->p.zg = 1.5; /* KG = T + 1.5 */
	ab_error e;
	if (shipdef_complete(sd, &e))
		fail_msg("%s", e.msg);
	assert_true(sd->p.kg == T + 1.5);
	/* GM = KB + BM - KG = T/2 + B^2/(12 T) - KG: every integral is exact for a box
	 * (Simpson and PCHIP on constants), so only rounding: 1e-13 m */
	double gm = 0.5 * T + B * B / (12.0 * T) - (T + 1.5);
	if (fabs(sd->p.gm - gm) > 1e-13)
		fail_msg("GM %.15g, analytic %.15g", sd->p.gm, gm);
	/* form coefficients of a box: Cm = Cwp = 1, LCB at midship; rounding of one quotient,
	 * of the 401-term Simpson sum (1e-13), of the symmetric Gauss sums (1e-15 L) */
	tu_assert_near(sd->res.cm, 1.0, 1e-15);
	tu_assert_near(sd->res.cwp, 1.0, 1e-13);
	tu_assert_near(sd->res.lcb, 0.0, 1e-15);
	/* appendage defaults (shipdef.c complete_appendages): rudder at the aft
	 * perpendicular, the hull force at -0.45 L, the centre of effort half a span above
	 * the keel when the span fits under the waterline, the screw 0.7 D forward of the stock */
	double span = sqrt(10.0 * 1.6);
	assert_true(sd->rudder.x == -0.5 * L);
	assert_true(sd->rudder.x_h == -0.45 * L);
	tu_assert_near(sd->rudder.z, -(T - 0.5 * span), 1e-15); /* same expression */
	tu_assert_near(sd->prop.x, -0.5 * L + 0.7 * 4.0, 1e-14);
	free(sd);

	/* kg given instead of zg: zg follows */
	sd = box(L, B, T);
	sd->p.kg = 3.0;
	assert_int_equal(shipdef_complete(sd, &e), AB_OK);
	assert_true(sd->p.zg == 3.0 - T);
	tu_assert_near(sd->p.gm, 0.5 * T + B * B / (12.0 * T) - 3.0, 1e-13); /* as above */
	free(sd);

	/* a GM given in the file is kept; a span deeper than the draft puts the rudder's
	 * centre of effort at half draft; given positions are kept */
	sd = box(L, B, T);
	sd->p.zg = 0.0;
	sd->p.gm = 0.7;
	sd->rudder.area = 40.0;
	sd->rudder.x = -38.0;
	sd->prop.x = -35.0;
	assert_int_equal(shipdef_complete(sd, &e), AB_OK);
	assert_true(sd->p.gm == 0.7);
	assert_true(sd->rudder.z == -0.5 * T);
	assert_true(sd->rudder.x == -38.0 && sd->prop.x == -35.0);
	free(sd);

	/* KG above the metacentre: KM = T/2 + B^2/(12T) = 7.33 m; KG 7.5 m capsizes, and the
	 * message has the parts and names the kg given (zg when that is given) */
	sd = box(L, B, T);
	sd->p.kg = 7.5;
	expect_error(sd, "particulars.kg", "GM = KB + BM - KG = 2.000 + 5.333 - 7.500 = -0.167 m: the ship would capsize");
	sd = box(L, B, T);
	sd->p.zg = 3.5; /* KG = zg + T = 7.5 m */
	expect_error(sd, "particulars.zg", "the ship would capsize; KG too high?");
}

/* A prism whose 5 stations all have the section (y, z), n points, as offsets only. */
static struct ship_def *prism(double L, double B, double T, double mass, size_t n, const double *y, const double *z)
{
	struct ship_def *sd = base_def(L, B, T, mass);
	struct ship_offsets *o = &sd->hull.off;
	o->n = 5;
	for (size_t k = 0; k < 5; k++) {
		o->x[k] = -0.5 * L + L * (double)k / 4.0;
		o->first[k] = k * n;
		o->count[k] = n;
		memcpy(o->y + k * n, y, n * sizeof *y);
		memcpy(o->z + k * n, z, n * sizeof *z);
	}
	o->npoints = 5 * n;
	return sd;
}

static void test_offsets_box_triangle(void **state)
{
	(void)state;
	const double L = 80.0, B = 16.0, T = 4.0;
	/* a box section from the keel out along a flat bottom and up the side: area B T,
	 * beam B, draft T, and the box barge's hydrostatics (GM = T/2 + B^2/(12 T) - KG),
	 * every integral exact as in test_box_gm: rounding only, 1e-13 */
	const double yb[3] = {0.0, 0.5 * B, 0.5 * B}, zb[3] = {0.0, 0.0, T};
	struct ship_def *sd = prism(L, B, T, 1025.0 * L * B * T, 3, yb, zb);
	sd->p.kg = 3.0;
	ab_error e;
	if (shipdef_complete(sd, &e))
		fail_msg("%s", e.msg);
	assert_int_equal(sd->hull.sec.n, 5);
	assert_int_equal(sd->hull.sec.narea, 5);
	for (size_t k = 0; k < 5; k++) {
		assert_true(sd->hull.sec.x[k] == sd->hull.off.x[k]);
		assert_true(sd->hull.sec.area[k] == B * T); /* 2 (B/2 + B/2)/2 T: exact in doubles */
		assert_true(sd->hull.sec.beam[k] == B);
		assert_true(sd->hull.sec.draft[k] == T);
		assert_true(sd->hull.wl.x[k] == sd->hull.off.x[k]);
		assert_true(sd->hull.wl.half_breadth[k] == 0.5 * B);
	}
	tu_assert_near(sd->p.gm, 0.5 * T + B * B / (12.0 * T) - 3.0, 1e-13);
	tu_assert_near(sd->res.cm, 1.0, 1e-15);
	tu_assert_near(sd->res.cwp, 1.0, 1e-13);
	free(sd);

	/* a triangle (V) section, keel to the waterline corner: area B T / 2, so Cm = 0.5 and
	 * the volume L B T / 2; its centre of buoyancy is 2T/3 above the keel, which Morrish's
	 * T (5/6 - V/(3 Awp T)) gives exactly for Awp = L B: rounding only */
	const double yt[2] = {0.0, 0.5 * B}, zt[2] = {0.0, T};
	sd = prism(L, B, T, 1025.0 * 0.5 * L * B * T, 2, yt, zt);
	assert_int_equal(shipdef_complete(sd, &e), AB_OK);
	for (size_t k = 0; k < 5; k++)
		assert_true(sd->hull.sec.area[k] == 0.5 * B * T);
	struct shipdef_summary sum;
	shipdef_summarize(sd, &sum);
	tu_assert_near(sum.section_volume, 0.5 * L * B * T, 1e-9); /* PCHIP on constants */
	tu_assert_near(sum.cm, 0.5, 1e-15);
	tu_assert_near(sum.kb, 2.0 * T / 3.0, 1e-12);
	free(sd);

	/* a keel that rises: a section from 1 m above the baseline is 1 m shallower */
	const double yr[2] = {0.0, 0.5 * B}, zr[2] = {1.0, T};
	sd = prism(L, B, T, 1025.0 * 0.5 * L * B * (T - 1.0), 2, yr, zr);
	assert_int_equal(shipdef_complete(sd, &e), AB_OK);
	assert_true(sd->hull.sec.draft[2] == T - 1.0);
	assert_true(sd->hull.sec.area[2] == 0.5 * B * (T - 1.0));
	free(sd);
}

static void test_offsets_with_table(void **state)
{
	(void)state;
	const double L = 80.0, B = 16.0, T = 4.0;
	const double yb[3] = {0.0, 0.5 * B, 0.5 * B}, zb[3] = {0.0, 0.0, T};
	/* a table beside the offsets within 5 % of the largest area: the table is kept */
	struct ship_def *sd = prism(L, B, T, 1025.0 * L * B * T, 3, yb, zb);
	struct ship_sections *sec = &sd->hull.sec;
	sec->n = sec->narea = 3;
	double x[3] = {-40.0, 0.0, 40.0}, a[3] = {0.97 * B * T, B * T, 0.97 * B * T};
	memcpy(sec->x, x, sizeof x);
	memcpy(sec->area, a, sizeof a);
	ab_error e;
	if (shipdef_complete(sd, &e))
		fail_msg("%s", e.msg);
	assert_int_equal(sd->hull.sec.n, 3);
	assert_true(sd->hull.sec.area[0] == 0.97 * B * T);
	assert_int_equal(sd->hull.wl.n, 5); /* the waterline from the offsets */
	free(sd);
	/* 6 % apart at the ends: the first station that disagrees is named */
	sd = prism(L, B, T, 1025.0 * L * B * T, 3, yb, zb);
	sec = &sd->hull.sec;
	sec->n = sec->narea = 3;
	a[0] = a[2] = 0.94 * B * T;
	memcpy(sec->x, x, sizeof x);
	memcpy(sec->area, a, sizeof a);
	expect_error(sd, "hull.offsets[0]", "more than 5% of the largest area");
	/* too few stations, or a station of one point, from a caller that skipped the loader */
	sd = prism(L, B, T, 1025.0 * L * B * T, 3, yb, zb);
	sd->hull.off.n = 2;
	expect_error(sd, "hull.offsets", "offsets need 3 to 512 stations, got 2");
	sd = prism(L, B, T, 1025.0 * L * B * T, 3, yb, zb);
	sd->hull.off.count[3] = 1;
	expect_error(sd, "hull.offsets", "station 3: fewer than 2 points");
	/* the displacement is checked against the offsets' volume, and named there */
	sd = prism(L, B, T, 2.0 * 1025.0 * L * B * T, 3, yb, zb);
	expect_error(sd, "hull.offsets", "the sectional areas hold");
}

static void test_volume_mismatch(void **state)
{
	(void)state;
	const double L = 80.0, B = 16.0, T = 4.0;
	/* sections holding 9 % more than the displacement: accepted (lines plans disagree by
	 * a few per cent); 11 % more or less: the 10 % limit of shipdef.c */
	ab_error e;
	struct ship_def *sd = box(L, B, T);
	sd->p.mass /= 1.09;
	assert_int_equal(shipdef_complete(sd, &e), AB_OK);
	free(sd);
	sd = box(L, B, T);
	sd->p.mass /= 1.11;
	expect_error(sd, "hull.sectional_area", "more than 10% apart");
	sd = box(L, B, T);
	sd->p.mass /= 0.89;
	expect_error(sd, "hull.sectional_area", "the sectional areas hold 5120 m^3 but the displacement is 5752.81 m^3");
	/* a wrong unit (areas in ft^2 read as m^2) is the case the limit is for */
	sd = box(L, B, T);
	for (size_t i = 0; i < 5; i++)
		sd->hull.sec.area[i] /= 0.3048 * 0.3048;
	expect_error(sd, "hull.sectional_area", "a wrong unit or table?");
}

static void test_mariner_summary(void **state)
{
	(void)state;
	struct ship_def *sd = calloc(1, sizeof *sd);
	ab_error e;
	if (shipfile_load(tu_src("scenarios/ships/mariner.yaml"), NULL, 0, false, sd, &e))
		fail_msg("%s:%d:%d: %s", e.file, e.line, e.column, e.msg);
	struct shipdef_summary s;
	shipdef_summarize(sd, &s);
	/* the primes the particulars were made from (file header), to 1e-6 relative: the
	 * file carries 7-8 significant digits (17045.423 t, 35.66799 m, -3.70139 m) */
	tu_assert_rel(s.m_prime, 798e-5, 1e-6);
	tu_assert_rel(s.iz_prime, 39.2e-5, 1e-6);
	tu_assert_rel(s.xg_prime, -0.023, 1e-6);
	/* Cb = 16630/(160.93 23.17 8.23) = 0.542 as quoted: to the quoted 3 digits */
	tu_assert_near(s.cb, 0.542, 5e-4);
	/* Cp = 0.553 and Cm = 0.98 as quoted in the header and the physics notes §4.3,
	 * to their digits (the largest tabulated area 186.83 m^2 sets Cm = 0.9798) */
	tu_assert_near(s.cp, 0.553, 5e-4);
	tu_assert_near(s.cm, 0.98, 5e-4);
	/* sections against the displacement: the tables hold the volume to the
	 * 0.005 m^2 rounding of 41 areas (< 0.04 % of V), plus PCHIP's trimming of the peak */
	tu_assert_rel(s.section_volume, s.volume, 1e-3);
	/* LCB of the sections = LCG (even keel), as the file was designed: the peak was
	 * placed for LCB = -3.701 m (4 digits: 5e-4 m), and the areas are rounded to
	 * 0.01 m^2, which moves the first moment by at most 0.005 sum |x_i| h_i and the
	 * centroid by that over V (2.0e-3 m for these stations) */
	const struct ship_sections *sec = &sd->hull.sec;
	double bound = 0.0;
	for (size_t i = 0; i < sec->n; i++) {
		double h = 0.5 * ((i + 1 < sec->n ? sec->x[i + 1] : sec->x[i]) - (i > 0 ? sec->x[i - 1] : sec->x[i]));
		bound += 0.005 * fabs(sec->x[i]) * h;
	}
	bound /= s.volume;
	assert_true(bound > 1.9e-3 && bound < 2.1e-3);
	if (fabs(s.lcb - sd->p.lcg) > 5e-4 + bound)
		fail_msg("LCB %.6f m, LCG %.6f m", s.lcb, sd->p.lcg);
	/* Cwp = (1 + 2 Cb)/3 = 0.695 from the waterline beams (file header): 3 digits */
	tu_assert_near(s.cwp, 0.695, 5e-4);
	/* the rest of the sheet, from its definitions: Fn = U/sqrt(g L) with the CGPM g,
	 * the rudder span sqrt(A aspect), Morrish's KB, BM = It/V (same expressions:
	 * rounding only) */
	tu_assert_near(s.froude, 15.0 * 1852.0 / 3600.0 / sqrt(9.80665 * 160.93), 1e-14);
	tu_assert_near(s.rudder_span, sqrt(25.25 * 1.2), 1e-14);
	tu_assert_near(s.kb, 8.23 * (5.0 / 6.0 - s.volume / (3.0 * s.waterplane * 8.23)), 1e-12);
	assert_true(s.bm > 0.0 && isfinite(sd->p.gm) && sd->p.gm > 0.0);
	tu_assert_near(sd->p.gm, s.kb + s.bm - sd->p.kg, 1e-12);
	free(sd);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_parabolic_fit),   cmocka_unit_test(test_parabolic_errors),
		cmocka_unit_test(test_box_gm),          cmocka_unit_test(test_volume_mismatch),
		cmocka_unit_test(test_mariner_summary), cmocka_unit_test(test_offsets_box_triangle),
		cmocka_unit_test(test_offsets_with_table),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
