/*
 * resist.c - Holtrop & Mennen (1982) resistance, tables, and the coefficient method.
 *
 * Layer 3 (ship parts). The speed-independent parts are computed in resist_init so that
 * a call in the integrator costs a few exp/log. Must not know about propellers or time.
 */
#include "resist.h"

#include <math.h>
#include <string.h>

#include "pchip.h"

/* Holtrop & Mennen 1982 with the form factor of Holtrop 1984; no bulb (c2 = 1), no
 * immersed transom (c5 = 1); docs/theory/propulsion.md §1. */
static void holtrop_init(struct resist_hull *h, const struct ship_def *sd)
{
	const struct ship_resistance *r = &sd->res;
	double L = h->L, B = h->B, T = h->T, vol = h->vol;
	double cb = vol / (L * B * T), cm = r->cm, cwp = r->cwp, cp = cb / cm, lcb = 100.0 * r->lcb;
	h->cp = cp;
	h->wetted = isfinite(r->wetted) ? r->wetted
	                                 : L * (2.0 * T + B) * sqrt(cm) *
	                                       (0.453 + 0.4425 * cb - 0.2862 * cm - 0.003467 * B / T + 0.3696 * cwp);
	double lr = L * (1.0 - cp + 0.06 * cp * lcb / (4.0 * cp - 1.0));
	double c14 = 1.0 + 0.011 * r->cstern;
	h->k1 = 0.93 + 0.487118 * c14 * pow(B / L, 1.06806) * pow(T / L, 0.46106) * pow(L / lr, 0.121563) *
	                   pow(L * L * L / vol, 0.36486) * pow(1.0 - cp, -0.604247);
	double bl = B / L;
	double c7 = bl < 0.11 ? 0.229577 * pow(bl, 0.33333) : (bl < 0.25 ? bl : 0.5 - 0.0625 * L / B);
	double ie = 1.0 + 89.0 * exp(-pow(L / B, 0.80856) * pow(1.0 - cwp, 0.30484) *
	                              pow(1.0 - cp - 0.0225 * lcb, 0.6367) * pow(lr / B, 0.34574) *
	                              pow(100.0 * vol / (L * L * L), 0.16302));
	h->c1 = 2223105.0 * pow(c7, 3.78613) * pow(T / B, 1.07961) * pow(90.0 - ie, -1.37565);
	double c16 = cp < 0.8 ? 8.07981 * cp - 13.8673 * cp * cp + 6.984388 * cp * cp * cp : 1.73014 - 0.7067 * cp;
	h->m1 = 0.0140407 * L / T - 1.75254 * cbrt(vol) / L - 4.79323 * B / L - c16;
	double l3v = L * L * L / vol;
	h->c15 = l3v < 512.0 ? -1.69385 : (l3v < 1726.91 ? -1.69385 + (L / cbrt(vol) - 8.0) / 2.36 : 0.0);
	h->lambda = L / B < 12.0 ? 1.446 * cp - 0.03 * L / B : 1.446 * cp - 0.36;
	double c4 = fmin(T / L, 0.04);
	h->ca = 0.006 * pow(L + 100.0, -0.16) - 0.00205 + 0.003 * sqrt(L / 7.5) * pow(cb, 4) * (0.04 - c4);
	/* rudder (each of twin ones), both sides wetted, with its form factor 1 + k2 */
	h->app = isfinite(sd->rudder.area) ? 2.0 * sd->rudder.area * (sd->rudder.count == 2 ? 2.0 : 1.0) * r->k_app : 0.0;
}

void resist_init(struct resist_hull *h, const struct ship_def *sd)
{
	memset(h, 0, sizeof *h);
	h->method = sd->res.method;
	h->L = sd->p.lpp;
	h->B = sd->p.beam;
	h->T = sd->p.draft;
	h->vol = sd->p.mass / sd->p.rho;
	h->rho = sd->p.rho;
	h->nu = sd->res.viscosity;
	h->ct = sd->res.ct;
	holtrop_init(h, sd);
	if (h->method == SHIP_RES_TABLE) {
		h->n = sd->res.n;
		memcpy(h->ts, sd->res.table_speed, h->n * sizeof h->ts[0]);
		memcpy(h->tf, sd->res.table_force, h->n * sizeof h->tf[0]);
		pchip_slopes(h->n, h->ts, h->tf, h->td);
	}
}

static double cf_ittc57(const struct resist_hull *h, double u)
{
	/* ITTC 1957 friction line, CF = 0.075/(log10 Re - 2)^2 */
	double re = u * h->L / h->nu;
	if (re < 1e5)
		re = 1e5; /* below model scale the line is meaningless; keep it bounded */
	double lg = log10(re) - 2.0;
	return 0.075 / (lg * lg);
}

double resist_cv(const struct resist_hull *h, double u)
{
	return h->k1 * cf_ittc57(h, fabs(u)) + h->ca;
}

static double holtrop(const struct resist_hull *h, double u)
{
	double q = 0.5 * h->rho * u * u;
	double cf = cf_ittc57(h, u);
	double r = q * (h->wetted * (h->k1 * cf + h->ca) + h->app * cf);
	double fn = u / sqrt(AB_G * h->L);
	if (fn > 0.02) {
		/* R_W = c1 c2 c5 rho g V exp(m1 Fn^-0.9 + m2 cos(lambda Fn^-2)), 1982 form */
		double m2 = h->c15 * h->cp * h->cp * exp(-0.1 / (fn * fn));
		r += h->c1 * h->vol * h->rho * AB_G * exp(h->m1 * pow(fn, -0.9) + m2 * cos(h->lambda / (fn * fn)));
	}
	return r;
}

double resist_total(const struct resist_hull *h, double u)
{
	double a = fabs(u), r;
	switch (h->method) {
	case SHIP_RES_TABLE: {
		/* quadratic through the end rows outside the table, PCHIP inside */
		if (a <= h->ts[0]) {
			r = h->tf[0] * (a / h->ts[0]) * (a / h->ts[0]);
		} else if (a >= h->ts[h->n - 1]) {
			double last = h->ts[h->n - 1];
			r = h->tf[h->n - 1] * (a / last) * (a / last);
		} else {
			r = pchip_eval(h->n, h->ts, h->tf, h->td, a, NULL);
		}
		break;
	}
	case SHIP_RES_COEFFICIENT: r = 0.5 * h->rho * h->wetted * h->ct * a * a; break;
	default: r = holtrop(h, a); break;
	}
	return u < 0 ? -r : r;
}
