/*
 * hf_slender.c - slender-body hull forces (Soding 1982 type) for any hull with
 * sections, with an MMG-form rudder in the Brix slipstream and a B-series propeller.
 *
 * Layer 3 (ship). Hull: strip force -(d/dt - U d/dx)(m22 V) with V = v + x r, the stern
 * condition choosing where the sectional momentum leaves the hull, plus cross-flow drag
 * (docs/theory/maneuvering.md §3). The strips are Gauss-Legendre points along the hull,
 * set up once in init; a force call is a loop over them. Must not know about time.
 */
#include <math.h>
#include <string.h>

#include "hf.h"
#include "hull.h"
#include "rudder.h"
#include "section.h"

#define NPANEL 24
#define NGAUSS 3
#define NSTRIP (NPANEL * NGAUSS)

struct slender_ws {
	double xs[NSTRIP];    /* [m] strip positions */
	double ws[NSTRIP];    /* [m] quadrature weights */
	double cdt[NSTRIP];   /* [m] cross-flow drag coefficient times draft */
	double mass, xg, iz;  /* [kg], [m], [kg m^2] rigid body about midship */
	double mx;            /* [kg] surge added mass */
	double my, myx, myxx; /* [kg], [kg m], [kg m^2] integrals of m22, x m22, x^2 m22 */
	double mt, xt;        /* [kg/m], [m] stern section of the U-terms */
	double myf, myxf;     /* [kg], [kg m] integrals of m22, x m22 from xt forward */
	double ctn;           /* [-] */
	double rho;           /* [kg/m^3] */
	struct rudder_params rud; /* the seed's rudder: stall, eta <= 1, no braking slipstream */
	double xr, ah, xh, tr;    /* [m], [-], [m], [-] rudder x, a_H, x_H, t_R */
	struct hf_drive drive;
	struct hf_units un;       /* one screw and rudder, or twin ones at their y */
};

static double strip_draft(const struct ship_def *sd, double x)
{
	const struct ship_sections *s = &sd->hull.sec;
	if (s->ndraft != s->n || s->n < 2)
		return sd->p.draft;
	if (x <= s->x[0])
		return s->draft[0];
	for (size_t i = 0; i + 1 < s->n; i++)
		if (x <= s->x[i + 1])
			return s->draft[i] + (s->draft[i + 1] - s->draft[i]) * (x - s->x[i]) / (s->x[i + 1] - s->x[i]);
	return s->draft[s->n - 1];
}

/* Sway added mass per length at x: Lewis section of the local beam, draft and area; a
 * plate of the local draft where the beam vanishes (stem, sternpost). */
static double m22_at(const struct ship_def *sd, const struct hull_curve *c, double x)
{
	double t = strip_draft(sd, x), b = hull_half_breadth(sd, c, x), s = hull_area(c, x, NULL);
	if (b < 1e-3 * t || s <= 0.0)
		return 0.5 * sd->p.rho * AB_PI * t * t;
	return section_sway_added_mass(sd->p.rho, b, t, s);
}

static void gauss_strips(struct slender_ws *w, double xa, double xb)
{
	static const double gx[NGAUSS] = {-0.7745966692414834, 0.0, 0.7745966692414834};
	static const double gw[NGAUSS] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
	double h = (xb - xa) / NPANEL;
	for (int p = 0; p < NPANEL; p++)
		for (int k = 0; k < NGAUSS; k++) {
			int i = p * NGAUSS + k;
			w->xs[i] = xa + h * (p + 0.5 + 0.5 * gx[k]);
			w->ws[i] = 0.5 * h * gw[k];
		}
}

static void stern_condition(struct slender_ws *w, const struct ship_def *sd, const struct hull_curve *c,
                            const double *m22)
{
	int imax = 0;
	for (int i = 1; i < NSTRIP; i++)
		if (m22[i] > m22[imax])
			imax = i;
	if (sd->slender.stern == SHIP_STERN_FROZEN) {
		w->xt = w->xs[imax];
		w->mt = m22[imax];
	} else {
		w->xt = c->xa;
		w->mt = sd->slender.stern == SHIP_STERN_FACTOR ? sd->slender.stern_factor * m22[imax] : m22_at(sd, c, c->xa);
	}
	w->myf = w->myxf = 0.0;
	for (int i = 0; i < NSTRIP; i++)
		if (w->xs[i] >= w->xt) {
			w->myf += w->ws[i] * m22[i];
			w->myxf += w->ws[i] * w->xs[i] * m22[i];
		}
}

static ab_status slender_init(void *wsp, const struct ship_def *sd, ab_error *err)
{
	struct slender_ws *w = wsp;
	memset(w, 0, sizeof *w);
	if (!(sd->prop.diameter > 0) || !(sd->rudder.area > 0))
		return ab_fail(err, AB_EINPUT, "the slender-body model needs a rudder and a propeller");
	struct hull_curve c;
	hull_curve_init(&c, &sd->hull, sd->p.lpp);
	gauss_strips(w, c.xa, c.xb);
	double m22[NSTRIP];
	for (int i = 0; i < NSTRIP; i++) {
		double x = w->xs[i], t = strip_draft(sd, x);
		m22[i] = m22_at(sd, &c, x);
		double cd = isfinite(sd->slender.cd) ? sd->slender.cd
		                                      : section_hoerner_cd(hull_half_breadth(sd, &c, x) / t);
		w->cdt[i] = cd * t;
		w->my += w->ws[i] * m22[i];
		w->myx += w->ws[i] * x * m22[i];
		w->myxx += w->ws[i] * x * x * m22[i];
	}
	stern_condition(w, sd, &c, m22);
	w->rho = sd->p.rho;
	w->mass = sd->p.mass;
	w->xg = sd->p.lcg;
	w->iz = sd->p.mass * (sd->p.kzz * sd->p.kzz + sd->p.lcg * sd->p.lcg);
	w->mx = sd->slender.xudot * sd->p.mass;
	w->ctn = sd->slender.ctn;
	hf_drive_init(&w->drive, sd);
	const struct ship_rudder *ru = &sd->rudder;
	/* docs/theory/maneuvering.md §6.1: the seed's one flow-rectification factor on both
	 * sides, eps = 1 (the inflow is the screw's own), Brix's K_m as kappa, a smooth stall;
	 * a screw wider than the span covers all of it, and a braking screw's slipstream is
	 * not modelled (counted as none) */
	w->rud = (struct rudder_params){
		.area = ru->area,
		.slope = rudder_lift_slope(ru->aspect_eff, ru->lift_slope),
		.eps = 1.0,
		.kappa = w->drive.km,
		.eta = sd->prop.diameter / sqrt(ru->area * ru->aspect),
		.gamma_pos = ru->gamma,
		.gamma_neg = ru->gamma,
		.stall = ru->stall_angle,
		.neg_loading = 0,
		.cap_eta = 1,
	};
	w->xr = ru->x;
	w->ah = ru->a_h;
	w->xh = ru->x_h;
	w->tr = ru->t_r;
	hf_units_init(&w->un, sd);
	return AB_OK;
}

static void slender_mass(const void *wsp, double M[3][3])
{
	const struct slender_ws *w = wsp;
	memset(M, 0, 9 * sizeof M[0][0]);
	M[0][0] = w->mass + w->mx;
	M[1][1] = w->mass + w->my;
	M[1][2] = M[2][1] = w->mass * w->xg + w->myx;
	M[2][2] = w->iz + w->myxx;
}

/* Rudder in the slipstream, MMG form (Yasukawa & Yoshimura 2015 eq. 15-22) with the
 * geometric cross-flow at the rudder times the flow-rectification factor; the one rudder
 * model of rudder.h. u: the surge speed at its screw's shaft, delta: its angle. */
static void rudder_forces(const struct slender_ws *w, const struct hf_input *in, double u, double delta, double ct,
                          double *X, double *Y, double *N, double *alpha)
{
	double va = u * (1.0 - w->drive.w);
	double ur = rudder_inflow(&w->rud, va, ct);
	double vl = in->v + w->xr * in->r;
	double vr = rudder_flow_straightening(&w->rud, vl) * vl;
	double fn = rudder_force_either_way(&w->rud, w->rho, delta, ur, vr, alpha);
	*X = -(1.0 - w->tr) * fn * sin(delta);
	*Y = (1.0 + w->ah) * fn * cos(delta);
	*N = (w->xr + w->ah * w->xh) * fn * cos(delta);
}

/* The screws and the rudders in their slipstreams: thrust T [N], the torque of a driven
 * screw [N m], the rudders' forces X, Y, N and the moment of the screws' thrust about
 * midship; one screw and rudder on the centreline, or each twin unit at its y
 * (docs/theory/propulsion.md eq. 9-11). */
static void units(const struct slender_ws *w, const struct hf_input *in, struct hf_output *out, double *Xr,
                  double *Yr, double *Nr, double *Np)
{
	double ct;
	if (w->un.screws == 1) {
		out->thrust = hf_drive_thrust(&w->drive, in->u, in->n, &ct);
		out->torque = hf_drive_torque(&w->drive, in->u, in->n);
		rudder_forces(w, in, in->u, in->delta, ct, Xr, Yr, Nr, &out->alpha_rudder);
		*Np = 0.0;
		return;
	}
	int driven = 0;
	*Xr = *Yr = *Nr = *Np = 0.0;
	for (int k = 0; k < 2; k++) {
		double uk, nk = hf_screw(in, &w->un, k, w->drive.w, w->drive.beta_w, w->drive.d, &uk);
		double tk = hf_drive_thrust(&w->drive, uk, nk, &ct);
		out->thrust += tk;
		/* a thrust T at y turns the ship by -y T (N = x Y - y X) */
		*Np -= w->un.yp[k] * (1.0 - w->drive.t) * tk;
		if (!(in->trail & (1u << k))) {
			out->torque += hf_drive_torque(&w->drive, uk, nk);
			driven++;
		}
		if (in->gone & (1u << k))
			continue;
		double x, y, n, a;
		rudder_forces(w, in, uk, hf_rudder_angle(in, k), ct, &x, &y, &n, &a);
		*Xr += x;
		*Yr += y;
		*Nr += n - w->un.yr[k] * x;
		if (!(in->held & (1u << k)))
			out->alpha_rudder = a;
	}
	out->torque /= driven > 0 ? driven : 1;
}

/* Soding 1982 / Skejic & Faltinsen 2008 strip theory; docs/theory/maneuvering.md eq. 12-16 */
static void slender_forces(const void *wsp, const struct hf_input *in, struct hf_output *out)
{
	const struct slender_ws *w = wsp;
	double u = in->u, v = in->v, r = in->r;
	double vt = v + w->xt * r;
	double Yh = -u * w->mt * vt;
	double Nh = -u * w->xt * w->mt * vt - u * v * w->myf - u * r * w->myxf;
	for (int i = 0; i < NSTRIP; i++) {
		double V = v + w->xs[i] * r;
		double f = -0.5 * w->rho * w->cdt[i] * fabs(V) * V * w->ws[i];
		Yh += f;
		Nh += f * w->xs[i];
	}
	memset(out, 0, sizeof *out);
	double Xr, Yr, Nr, Np;
	units(w, in, out, &Xr, &Yr, &Nr, &Np);
	out->resistance = resist_total(&w->drive.res, u);
	double Xa = w->ctn * (w->my * v * r + w->myx * r * r);
	double Xrb = w->mass * (v * r + w->xg * r * r);
	out->X = (1.0 - w->drive.t) * out->thrust - out->resistance + Xr + Xa + Xrb;
	out->Y_hull = Yh;
	out->Y_rudder = Yr;
	/* the surge added mass's Munk terms, -A11 u r and +A11 u v: Kirchhoff's equations,
	 * Fossen's C_A(nu); docs/theory/maneuvering.md eq. 14a */
	out->Y = Yh + Yr - (w->mass + w->mx) * u * r;
	out->N = Nh + Nr - w->mass * w->xg * u * r + w->mx * u * v;
	if (w->un.screws == 2)
		out->N += Np;
}

static int slender_uses_rpm(const void *ws)
{
	(void)ws;
	return 1;
}

static int slender_needs_propeller(const struct ship_def *sd)
{
	(void)sd;
	return 1;
}

const struct hf_model hf_slender_model = {
	.name = "slender_body",
	.doc = "slender-body strip theory from the sections (Soding 1982), MMG-form rudder, B-series screw",
	.ws_size = sizeof(struct slender_ws),
	.init = slender_init,
	.mass = slender_mass,
	.forces = slender_forces,
	.uses_rpm = slender_uses_rpm,
	.mirror_symmetric = 1,
	.needs_propeller = slender_needs_propeller,
};
