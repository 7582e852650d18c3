/*
 * nt_table.c - the C1 table of the Newman-Tuck integrals that the simulator reads
 * (docs/theory/interaction.md §8.3): stagger correlations, node values, bicubic Hermite
 * patches and the tapers beyond the domain.
 *
 * Layer 2 (hydrodynamics). nt_table_create first forms the stagger correlations
 * C(t) = int F(x) G(x + t) dx of the two curves, so that each node value is one integral
 * over t (~50 us), then nt_table_integrals reads the patches (~0.1 us a call, reentrant).
 * Checks and the depth-image kernel are nt.c's (nt_impl.h). Must not: print, step time,
 * know about controllers; allocate outside nt_table_create.
 */
#include "nt.h"

#include "ab_alloc.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nt_impl.h"
#include "quad.h"

/* ---- table path: stagger correlations --------------------------------------------------- */

/* The four correlations C(t) = int F(x) G(x + t) dx (t = x2 - x1) at the nodes of a
 * composite rule in t, each pre-multiplied by its weight: C_A of S1' S2', C_B of x S1' S2',
 * C_C1 of S1 S2', C_C2 of S1' S2, and C_B + t C_A for b2 (docs/theory/interaction.md eq. 18). */
struct corr {
	size_t n;
	double *buf;            /* one block of 6 n values */
	double *t;              /* [m] */
	double *ca, *cb, *cc1;  /* [m^4], [m^5], [m^5] */
	double *cc2, *cb2;      /* [m^5], [m^5] */
};

struct corr_ctx {
	const struct hull_curve *c1, *c2;
	double t, lref;
};

static void corr_fn(double x, void *ctx, double *f)
{
	const struct corr_ctx *k = ctx;
	double d1, d2, s1 = hull_area(k->c1, x, &d1), s2 = hull_area(k->c2, x + k->t, &d2);
	f[0] = d1 * d2;
	f[1] = x * d1 * d2 / k->lref;
	f[2] = s1 * d2 / k->lref;
	f[3] = d1 * s2 / k->lref;
}

/* One piece [a, b] of the overlap: exact 3-point Gauss when both curves are PCHIP tables
 * (the products are quintics at most), adaptive Gauss-Kronrod otherwise. */
static ab_status corr_piece(struct corr_ctx *k, double a, double b, double atol, double *sum)
{
	double v[4];
	if (k->c1->kind == HULL_CURVE_TABLE && k->c2->kind == HULL_CURVE_TABLE) {
		static const double gx[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
		static const double gw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
		double m = 0.5 * (a + b), h = 0.5 * (b - a);
		for (int i = 0; i < 3; i++) {
			corr_fn(m + h * gx[i], k, v);
			for (int j = 0; j < 4; j++)
				sum[j] += h * gw[i] * v[j];
		}
		return AB_OK;
	}
	ab_status st = quad_adapt(corr_fn, k, 4, a, b, 1e-14, atol, v, NULL);
	for (int j = 0; j < 4; j++)
		sum[j] += v[j];
	return st;
}

/* C_A, C_B, C_C1, C_C2 at t, split where either curve has a panel end. */
static ab_status corr_eval(const struct hull_curve *c1, const struct hull_curve *c2, double t, double atol,
                           double *out)
{
	struct quad_break b1[SHIPDEF_MAX_STATIONS], b2[SHIPDEF_MAX_STATIONS], br[2 * SHIPDEF_MAX_STATIONS + 2];
	double lo = fmax(c1->xa, c2->xa - t), hi = fmin(c1->xb, c2->xb - t);
	out[0] = out[1] = out[2] = out[3] = 0.0;
	if (!(hi > lo))
		return AB_OK;
	size_t n1 = nt_curve_breaks(c1, b1), n2 = nt_curve_breaks(c2, b2), nb = 0;
	br[nb++] = (struct quad_break){lo, 0};
	br[nb++] = (struct quad_break){hi, 0};
	for (size_t i = 0; i < n1; i++)
		if (b1[i].x > lo && b1[i].x < hi)
			br[nb++] = b1[i];
	for (size_t i = 0; i < n2; i++)
		if (b2[i].x - t > lo && b2[i].x - t < hi)
			br[nb++] = (struct quad_break){b2[i].x - t, b2[i].singular};
	nb = quad_breaks_merge(br, nb, 1e-13 * (hi - lo));
	struct corr_ctx k = {c1, c2, t, fmax(nt_curve_len(c1), nt_curve_len(c2))};
	ab_status st = AB_OK;
	for (size_t i = 0; i + 1 < nb && !st; i++)
		st = corr_piece(&k, br[i].x, br[i + 1].x, atol, out);
	for (int j = 1; j < 4; j++)
		out[j] *= k.lref;
	return st;
}

/* Panel ends in t: every alignment t = x2_j - x1_i of a panel end of S1' with one of S2',
 * singular if either is. br must hold n1 n2 entries. Returns the merged count. */
static size_t corr_breaks(const struct hull_curve *c1, const struct hull_curve *c2, struct quad_break *br)
{
	struct quad_break b1[SHIPDEF_MAX_STATIONS], b2[SHIPDEF_MAX_STATIONS];
	size_t n1 = nt_curve_breaks(c1, b1), n2 = nt_curve_breaks(c2, b2), k = 0;
	for (size_t i = 0; i < n1; i++)
		for (size_t j = 0; j < n2; j++)
			br[k++] = (struct quad_break){b2[j].x - b1[i].x, b1[i].singular | b2[j].singular};
	return quad_breaks_merge(br, k, 1e-12 * (nt_curve_len(c1) + nt_curve_len(c2)));
}

static void corr_free(struct corr *c)
{
	ab_free(c->buf);
	memset(c, 0, sizeof *c);
}

/* Scale of C_A: (V1/L1)(V2/L2)/min(L1, L2), for the absolute tolerance of its pieces. */
static double corr_scale(const struct hull_curve *c1, const struct hull_curve *c2)
{
	double l1 = nt_curve_len(c1), l2 = nt_curve_len(c2);
	return hull_volume(c1) / l1 * hull_volume(c2) / l2 / fmin(l1, l2);
}

/* Builds the t-grid resolving eta_min and the correlations at its nodes. */
static ab_status corr_build(const struct hull_curve *c1, const struct hull_curve *c2, double eta_min,
                            const struct nt_opts *o, struct corr *c, ab_error *err)
{
	struct quad_rules r;
	quad_rules_init(&r, o->de_step);
	struct quad_break *br = ab_malloc(nt_curve_nbreaks(c1) * nt_curve_nbreaks(c2) * sizeof *br);
	if (!br)
		return ab_fail(err, AB_ENOMEM, "out of memory for the stagger grid");
	size_t nb = corr_breaks(c1, c2, br);
	int nmin = c1->kind == HULL_CURVE_TABLE && c2->kind == HULL_CURVE_TABLE ? 4 : 10;
	double lmin = fmin(nt_curve_len(c1), nt_curve_len(c2));
	struct quad_grid_spec sp = {fmin(o->panel * eta_min, lmin / 8.0), 2.0 * o->panel * eta_min, NT_QTOL, nmin};
	size_t n = quad_grid(&r, br, nb, &sp, NULL, NULL, 0);
	c->buf = ab_malloc(6 * n * sizeof *c->buf);
	if (!c->buf) {
		ab_free(br);
		return ab_fail(err, AB_ENOMEM, "out of memory for %zu stagger nodes", n);
	}
	c->n = n;
	c->t = c->buf;
	c->ca = c->t + n;
	c->cb = c->ca + n;
	c->cc1 = c->cb + n;
	c->cc2 = c->cc1 + n;
	c->cb2 = c->cc2 + n;
	quad_grid(&r, br, nb, &sp, c->t, c->ca, n);
	ab_free(br);
	return AB_OK;
}

/* Fills the weighted correlations at the nodes corr_build placed (weights in c->ca). */
static ab_status corr_fill(const struct hull_curve *c1, const struct hull_curve *c2, struct corr *c,
                           ab_error *err)
{
	double atol = 1e-15 * corr_scale(c1, c2);
	long n = (long)c->n, bad = n;
	/* the nodes are independent: in parallel, the first that fails reported */
#pragma omp parallel for schedule(dynamic, 8) reduction(min : bad)
	for (long li = 0; li < n; li++) {
		size_t i = (size_t)li;
		double w = c->ca[i], t = c->t[i], v[4];
		if (corr_eval(c1, c2, t, atol, v)) {
			bad = bad < li ? bad : li;
			continue;
		}
		c->ca[i] = w * v[0];
		c->cb[i] = w * v[1];
		c->cc1[i] = w * v[2];
		c->cc2[i] = w * v[3];
		c->cb2[i] = w * (v[1] + t * v[0]);
	}
	if (bad < n)
		return ab_fail(err, AB_ENUM, "the hull correlation at t = %g m did not converge", c->t[bad]);
	return AB_OK;
}

/* The six integrals and their derivatives (value, d/dxi, d/deta, d2/dxi deta) at (xi, eta),
 * from the correlations (docs/theory/interaction.md eq. 18). */
static void corr_node(const struct corr *c, const struct nt_kern *k, double xi, double eta, double v[NT_NQ][4])
{
	double acc[NT_NQ][4] = {{0.0}}, e2 = eta * eta;
	for (size_t i = 0; i < c->n; i++) {
		double d = xi - c->t[i], s[3];
		nt_kern_sums(k, d * d + e2, 3, s);
		double ka[4] = {eta * s[0], -3.0 * eta * d * s[1], s[0] - 3.0 * e2 * s[1],
		                -3.0 * d * s[1] + 15.0 * e2 * d * s[2]};
		double ke[4] = {d * s[0], s[0] - 3.0 * d * d * s[1], -3.0 * d * eta * s[1],
		                -3.0 * eta * s[1] + 15.0 * d * d * eta * s[2]};
		for (int m = 0; m < 4; m++) {
			acc[0][m] += c->ca[i] * ka[m];
			acc[1][m] -= c->ca[i] * ke[m];
			acc[2][m] += c->cb[i] * ka[m];
			acc[3][m] += c->cc1[i] * ka[m];
			acc[4][m] -= c->cb2[i] * ka[m];
			acc[5][m] -= c->cc2[i] * ka[m];
		}
	}
	for (int q = 0; q < NT_NQ; q++)
		for (int m = 0; m < 4; m++)
			v[q][m] = acc[q][m] / NT_TWO_PI;
}

/* ---- table ---------------------------------------------------------------------------------- */

struct nt_table {
	struct hull_curve c[2];
	double rho;           /* [kg/m^3] */
	struct nt_kern k;
	double x0, hx;        /* [m] first xi node and step */
	double s0, hs;        /* [-] first ln|eta| node and step */
	size_t nx, ns;
	double taper_x;       /* [m] */
	double taper_s;       /* [-] */
	double *node;         /* [nx][ns][NT_NQ][4]: value, d/dxi, d/ds, d2/dxi ds (s = ln|eta|) */
	struct nt_table_info info;
};

void nt_table_config_default(struct nt_table_config *c, const struct nt_ship *s1, const struct nt_ship *s2)
{
	nt_opts_default(&c->opts);
	c->n_xi = c->n_eta = 0;
	c->tol = 1e-4;
	c->xi_min = c->xi_max = c->eta_min = c->eta_max = AB_NAN;
	if (!s1 || !s2 || !s1->curve || !s2->curve)
		return;
	double l1 = nt_curve_len(s1->curve), l2 = nt_curve_len(s2->curve);
	c->xi_min = -(l1 + l2);
	c->xi_max = l1 + l2;
	c->eta_min = 0.5 * (s1->beam + s2->beam);
	c->eta_max = 2.0 * fmax(l1, l2);
}

static ab_status table_checks(const struct nt_ship *s1, const struct nt_ship *s2, const struct nt_table_config *c,
                              ab_error *err)
{
	if (!c)
		return ab_fail(err, AB_EUSAGE, "no table configuration");
	ab_status st = nt_check_pair(s1, s2, &c->opts, err);
	if (st)
		return st;
	if (!(isfinite(c->xi_min) && isfinite(c->xi_max) && c->xi_max > c->xi_min))
		return ab_fail(err, AB_EINPUT, "stagger range [%g, %g] m is empty or not finite", c->xi_min, c->xi_max);
	if (!(isfinite(c->eta_max) && c->eta_max > c->eta_min && c->eta_min > 0.0))
		return ab_fail(err, AB_EINPUT, "separation range [%g, %g] m must satisfy 0 < min < max", c->eta_min,
		               c->eta_max);
	st = nt_check_eta(c->eta_min, s1, s2, c->opts.allow_overlap, err);
	if (st)
		return st;
	if ((c->n_xi && c->n_xi < 4) || (c->n_eta && c->n_eta < 4) || c->n_xi > 100000 || c->n_eta > 10000)
		return ab_fail(err, AB_EINPUT, "table nodes must be 0 (automatic) or 4.. (%zu, %zu)", c->n_xi, c->n_eta);
	if (!(c->tol >= 1e-9 && c->tol <= 0.1))
		return ab_fail(err, AB_EINPUT, "table tolerance must be in [1e-9, 0.1] (%g)", c->tol);
	return AB_OK;
}

/* Cubic Hermite basis on [0, 1]: values at 0, 1, slopes at 0, 1; and their derivatives. */
static void hermite(double u, double *h, double *dh)
{
	double u2 = u * u, u3 = u2 * u;
	h[0] = 2.0 * u3 - 3.0 * u2 + 1.0;
	h[1] = -2.0 * u3 + 3.0 * u2;
	h[2] = u3 - 2.0 * u2 + u;
	h[3] = u3 - u2;
	dh[0] = 6.0 * u2 - 6.0 * u;
	dh[1] = -dh[0];
	dh[2] = 3.0 * u2 - 4.0 * u + 1.0;
	dh[3] = 3.0 * u2 - 2.0 * u;
}

static double *table_at(const nt_table *t, size_t i, size_t j)
{
	return t->node + (i * t->ns + j) * NT_NQ * 4;
}

/* Cell index and local coordinate of x on a uniform grid of n nodes (x clamped inside). */
static size_t cell_of(double x, double x0, double h, size_t n, double *u)
{
	double r = (x - x0) / h;
	if (r <= 0.0)
		r = 0.0;
	if (r >= (double)(n - 1))
		r = (double)(n - 1);
	size_t i = (size_t)r;
	if (i > n - 2)
		i = n - 2;
	*u = r - (double)i;
	return i;
}

/* Bicubic Hermite patch at (xi, s), both inside the grid: g[q] = value, d/dxi, d/ds, d2;
 * the first nm of them (1: the values only, what a load needs inside the grid). */
static void table_patch(const nt_table *t, double xi, double s, double g[NT_NQ][4], int nm)
{
	double u, v, hu[4], du[4], hv[4], dv[4], w[4][16];
	size_t i = cell_of(xi, t->x0, t->hx, t->nx, &u), j = cell_of(s, t->s0, t->hs, t->ns, &v);
	hermite(u, hu, du);
	hermite(v, hv, dv);
	for (int a = 0; a < 2; a++) {
		for (int b = 0; b < 2; b++) {
			double X[2] = {hu[a], t->hx * hu[2 + a]}, dX[2] = {du[a] / t->hx, du[2 + a]};
			double S[2] = {hv[b], t->hs * hv[2 + b]}, dS[2] = {dv[b] / t->hs, dv[2 + b]};
			for (int d = 0; d < 4; d++) {
				int k = (a * 2 + b) * 4 + d, dx = d & 1, ds = d >> 1;
				w[0][k] = X[dx] * S[ds];
				w[1][k] = dX[dx] * S[ds];
				w[2][k] = X[dx] * dS[ds];
				w[3][k] = dX[dx] * dS[ds];
			}
		}
	}
	const double *nd[4] = {table_at(t, i, j), table_at(t, i, j + 1), table_at(t, i + 1, j),
	                       table_at(t, i + 1, j + 1)};
	for (int q = 0; q < NT_NQ; q++)
		for (int m = 0; m < nm; m++) {
			double sum = 0.0;
			for (int c = 0; c < 4; c++)
				for (int d = 0; d < 4; d++)
					sum += w[m][c * 4 + d] * nd[c][q * 4 + d];
			g[q][m] = sum;
		}
}

/* C1 fall to 0 beyond a boundary: g(sig) = f H00(sig) + l fo H10(sig) for sig = distance
 * / l in [0, 1], 0 beyond, applied to a value/derivative pair along the tapered direction
 * (f, fo: value and outward derivative; p, po: the same for the cross derivative). */
static void taper1(double sig, double l, double *f, double *fo, double *p, double *po)
{
	if (sig >= 1.0) {
		*f = *fo = *p = *po = 0.0;
		return;
	}
	double h[4], dh[4];
	hermite(sig, h, dh);
	double g = *f * h[0] + l * *fo * h[2], go = (*f * dh[0] + l * *fo * dh[2]) / l;
	double q = *p * h[0] + l * *po * h[2], qo = (*p * dh[0] + l * *po * dh[2]) / l;
	*f = g;
	*fo = go;
	*p = q;
	*po = qo;
}

/* Extends the patch value g (at the clamped point) to (xi, s) outside the grid. */
static void table_extend(const nt_table *t, double xi, double s, double g[4])
{
	double xmax = t->x0 + t->hx * (double)(t->nx - 1), smax = t->s0 + t->hs * (double)(t->ns - 1);
	if (xi > xmax) {
		taper1((xi - xmax) / t->taper_x, t->taper_x, &g[0], &g[1], &g[2], &g[3]);
	} else if (xi < t->x0) {
		double fo = -g[1], po = -g[3];
		taper1((t->x0 - xi) / t->taper_x, t->taper_x, &g[0], &fo, &g[2], &po);
		g[1] = -fo;
		g[3] = -po;
	}
	if (s > smax) {
		taper1((s - smax) / t->taper_s, t->taper_s, &g[0], &g[2], &g[1], &g[3]);
	} else if (s < t->s0) {
		double ds = s - t->s0;
		g[0] += ds * g[2];
		g[1] += ds * g[3];
	}
}

static void ints_from(const double v[NT_NQ], struct nt_integrals *o)
{
	o->a = v[0];
	o->e = v[1];
	o->b1 = v[2];
	o->c1 = v[3];
	o->b2 = v[4];
	o->c2 = v[5];
}

static void ints_to(const struct nt_integrals *o, double v[NT_NQ])
{
	v[0] = o->a;
	v[1] = o->e;
	v[2] = o->b1;
	v[3] = o->c1;
	v[4] = o->b2;
	v[5] = o->c2;
}

/* Node values at every (xi_i, eta_j), with d/deta turned into d/d(ln eta). */
static void table_fill(nt_table *t, const struct corr *c)
{
	/* the nodes are independent: filled in parallel, each by one thread, the same values
	 * for any number of threads */
	long nx = (long)t->nx;
#pragma omp parallel for schedule(static)
	for (long li = 0; li < nx; li++) {
		size_t i = (size_t)li;
		double v[NT_NQ][4];
		for (size_t j = 0; j < t->ns; j++) {
			double eta = exp(t->s0 + t->hs * (double)j), *nd = table_at(t, i, j);
			corr_node(c, &t->k, t->x0 + t->hx * (double)i, eta, v);
			for (int q = 0; q < NT_NQ; q++) {
				nd[q * 4 + 0] = v[q][0];
				nd[q * 4 + 1] = v[q][1];
				nd[q * 4 + 2] = eta * v[q][2];
				nd[q * 4 + 3] = eta * v[q][3];
			}
		}
	}
	double pk[NT_NQ] = {0.0};
	for (size_t n = 0; n < t->nx * t->ns; n++)
		for (int q = 0; q < NT_NQ; q++)
			pk[q] = fmax(pk[q], fabs(t->node[n * NT_NQ * 4 + q * 4]));
	ints_from(pk, &t->info.peak);
}

/* Largest interpolation error at (xi, s) relative to each integral's peak. */
static double table_err_at(const nt_table *t, const struct corr *c, double xi, double s)
{
	double g[NT_NQ][4], v[NT_NQ][4], pk[NT_NQ], e = 0.0;
	table_patch(t, xi, s, g, 4);
	corr_node(c, &t->k, xi, exp(s), v);
	ints_to(&t->info.peak, pk);
	for (int q = 0; q < NT_NQ; q++)
		if (pk[q] > 0.0)
			e = fmax(e, fabs(g[q][0] - v[q][0]) / pk[q]);
	return e;
}

/* Samples the interpolation error: mid-edges along xi on four eta lines (ex), mid-edges
 * along ln eta on about 17 xi lines (es), and the cell centres of both sets (ec). */
static void table_check(const nt_table *t, const struct corr *c, double e[3])
{
	size_t js[4] = {0, (t->ns - 1) / 4, (t->ns - 1) / 2, 3 * (t->ns - 1) / 4};
	size_t step = (t->nx - 1) / 16 ? (t->nx - 1) / 16 : 1;
	/* in parallel; a maximum does not depend on the order it is taken in */
	double e0 = 0.0, e1 = 0.0, e2 = 0.0;
	long n1 = (long)(4 * (t->nx - 1)), nstep = (long)((t->nx - 2) / step + 1);
#pragma omp parallel for schedule(static) reduction(max : e0, e2)
	for (long q = 0; q < n1; q++) {
		size_t k = (size_t)q / (t->nx - 1), i = (size_t)q % (t->nx - 1);
		double s = t->s0 + t->hs * (double)js[k], x = t->x0 + t->hx * ((double)i + 0.5);
		e0 = fmax(e0, table_err_at(t, c, x, s));
		e2 = fmax(e2, table_err_at(t, c, x, s + 0.5 * t->hs));
	}
#pragma omp parallel for schedule(static) reduction(max : e1, e2)
	for (long q = 0; q < nstep; q++) {
		double x = t->x0 + t->hx * (double)((size_t)q * step);
		for (size_t j = 0; j + 1 < t->ns; j++) {
			double s = t->s0 + t->hs * ((double)j + 0.5);
			e1 = fmax(e1, table_err_at(t, c, x, s));
			e2 = fmax(e2, table_err_at(t, c, x + 0.5 * t->hx, s));
		}
	}
	e[0] = e0;
	e[1] = e1;
	e[2] = e2;
}

/* Grid spacing for the first try of an automatic table: a quarter of eta_min in xi and
 * 0.1 in ln eta; tests/unit/test_nt_table.c and the table's own sampled error keep these honest. */
#define NT_AUTO_HX 0.25
#define NT_AUTO_HS 0.1

static ab_status table_grid(nt_table *t, size_t nx, size_t ns, const struct nt_table_config *c, ab_error *err)
{
	ab_free(t->node);
	t->nx = nx;
	t->ns = ns;
	t->x0 = c->xi_min;
	t->hx = (c->xi_max - c->xi_min) / (double)(nx - 1);
	t->s0 = log(c->eta_min);
	t->hs = (log(c->eta_max) - t->s0) / (double)(ns - 1);
	t->node = ab_malloc(nx * ns * NT_NQ * 4 * sizeof *t->node);
	if (!t->node)
		return ab_fail(err, AB_ENOMEM, "out of memory for a %zu x %zu interaction table", nx, ns);
	return AB_OK;
}

/* Builds the nodes, refining an automatic direction while its sampled error is above tol/2. */
static ab_status table_build(nt_table *t, const struct nt_table_config *c, const struct corr *cr, ab_error *err)
{
	size_t nx = c->n_xi, ns = c->n_eta;
	if (!nx)
		nx = (size_t)ceil((c->xi_max - c->xi_min) / (NT_AUTO_HX * c->eta_min)) + 1;
	if (!ns)
		ns = (size_t)ceil(log(c->eta_max / c->eta_min) / NT_AUTO_HS) + 1;
	nx = nx < 4 ? 4 : nx;
	ns = ns < 4 ? 4 : ns;
	for (int pass = 0;; pass++) {
		ab_status st = table_grid(t, nx, ns, c, err);
		if (st)
			return st;
		table_fill(t, cr);
		double e[3];
		table_check(t, cr, e);
		t->info.err_est = fmax(e[0], fmax(e[1], e[2]));
		int fx = !c->n_xi && (e[0] > 0.5 * c->tol || e[2] > 0.5 * c->tol);
		int fs = !c->n_eta && (e[1] > 0.5 * c->tol || e[2] > 0.5 * c->tol);
		if (!fx && !fs)
			return AB_OK;
		if (pass == 3)
			return ab_fail(err, AB_ENUM, "the interaction table misses its tolerance %g (sampled error %g)",
			               c->tol, t->info.err_est);
		nx = fx ? 2 * nx - 1 : nx;
		ns = fs ? 2 * ns - 1 : ns;
	}
}

static void table_info_fill(nt_table *t, const struct nt_table_config *c, size_t nq)
{
	t->info.xi_min = c->xi_min;
	t->info.xi_max = c->xi_max;
	t->info.eta_min = c->eta_min;
	t->info.eta_max = c->eta_max;
	t->info.n_xi = t->nx;
	t->info.n_eta = t->ns;
	t->info.taper_xi = t->taper_x;
	t->info.taper_eta = t->taper_s;
	t->info.n_quad = nq;
}

nt_table *nt_table_create(const struct nt_ship *s1, const struct nt_ship *s2, const struct nt_table_config *c,
                          ab_error *err)
{
	if (table_checks(s1, s2, c, err))
		return NULL;
	nt_table *t = ab_calloc(1, sizeof *t);
	struct corr cr = {0};
	if (!t) {
		ab_fail(err, AB_ENOMEM, "out of memory for the interaction table");
		return NULL;
	}
	t->c[0] = *s1->curve;
	t->c[1] = *s2->curve;
	t->rho = c->opts.rho;
	t->k = nt_kern_make(&c->opts, &t->c[0], &t->c[1]);
	t->taper_x = 0.25 * (c->xi_max - c->xi_min);
	t->taper_s = log(2.0);
	ab_status st = corr_build(&t->c[0], &t->c[1], c->eta_min, &c->opts, &cr, err);
	if (!st)
		st = corr_fill(&t->c[0], &t->c[1], &cr, err);
	if (!st)
		st = table_build(t, c, &cr, err);
	table_info_fill(t, c, cr.n);
	corr_free(&cr);
	if (st) {
		nt_table_destroy(t);
		return NULL;
	}
	return t;
}

void nt_table_destroy(nt_table *t)
{
	if (!t)
		return;
	ab_free(t->node);
	ab_free(t);
}

void nt_table_get_info(const nt_table *t, struct nt_table_info *info)
{
	*info = t->info;
}

/* Parity in eta: a, b1, c1, b2, c2 are odd (kernel eta/D^3), e is even (kernel x/D^3). */
static const int nt_odd[NT_NQ] = {1, 0, 1, 1, 1, 1};

ab_status nt_table_integrals(const nt_table *t, double xi, double eta, struct nt_integrals *v,
                             struct nt_integrals *d_xi, struct nt_integrals *d_eta)
{
	double g[NT_NQ][4] = {{0.0}}, val[NT_NQ] = {0.0}, dx[NT_NQ] = {0.0}, de[NT_NQ] = {0.0};
	ab_status st = AB_OK;
	if (!isfinite(xi) || !isfinite(eta) || eta == 0.0) {
		st = AB_EINPUT;
	} else {
		double ae = fabs(eta), sg = eta < 0.0 ? -1.0 : 1.0, s = log(ae);
		double smax = t->s0 + t->hs * (double)(t->ns - 1), xmax = t->x0 + t->hx * (double)(t->nx - 1);
		/* the derivatives when asked for, or for the extension beyond the grid */
		int inside = xi >= t->x0 && xi <= xmax && s >= t->s0 && s <= smax;
		table_patch(t, fmin(fmax(xi, t->x0), xmax), fmin(fmax(s, t->s0), smax), g, d_xi || d_eta || !inside ? 4 : 1);
		for (int q = 0; q < NT_NQ; q++) {
			table_extend(t, xi, s, g[q]);
			double p = nt_odd[q] ? sg : 1.0;
			val[q] = p * g[q][0];
			dx[q] = p * g[q][1];
			de[q] = p * sg * g[q][2] / ae;
		}
		st = s < t->s0 ? AB_EINPUT : AB_OK;
	}
	if (v)
		ints_from(val, v);
	if (d_xi)
		ints_from(dx, d_xi);
	if (d_eta)
		ints_from(de, d_eta);
	return st;
}

ab_status nt_table_eval(const nt_table *t, double xi, double eta, double u1, double u2, struct nt_loads *out,
                        struct nt_loads_grad *grad)
{
	struct nt_integrals v, dx, de;
	ab_status st = nt_table_integrals(t, xi, eta, &v, grad ? &dx : NULL, grad ? &de : NULL);
	if (!isfinite(u1) || !isfinite(u2)) {
		u1 = u2 = 0.0;
		st = AB_EINPUT;
	}
	nt_loads_from_integrals(&v, t->rho, u1, u2, out);
	if (grad) {
		nt_loads_from_integrals(&dx, t->rho, u1, u2, &grad->d_xi);
		nt_loads_from_integrals(&de, t->rho, u1, u2, &grad->d_eta);
	}
	return st;
}

ab_status nt_table_eval_poses(const nt_table *t, const struct nt_pose *p1, const struct nt_pose *p2, double u1,
                              double u2, struct nt_loads *out)
{
	struct nt_frame f;
	ab_status st = nt_frame_from_poses(p1, p2, &f, NULL);
	if (st) {
		*out = (struct nt_loads){0};
		return st;
	}
	st = nt_table_eval(t, f.xi, f.eta, u1 * cos(f.d1), u2 * cos(f.d2), out, NULL);
	nt_loads_to_body(&f, out);
	return st;
}
