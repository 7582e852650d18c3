/*
 * hf_mmg.c - the MMG standard model of Yasukawa & Yoshimura (2015): hull polynomial,
 * quadratic-KT propeller with the wake changing in maneuvering, and the rudder with
 * flow straightening and slipstream.
 *
 * Layer 3 (ship). Evaluated in the paper's own z-down axes (y to starboard, yaw
 * clockwise, rudder + to starboard-turning) and turned into abeam's: Y and N change
 * sign, X and the rudder angle do not (docs/theory/maneuvering.md §4). Hull derivatives
 * are hull-only, so the rigid-body and added-mass Coriolis terms are written out.
 * Must not know about time or control.
 */
#include <math.h>
#include <string.h>

#include "hf.h"
#include "rudder.h"

struct mmg_ws {
	struct ship_mmg c;        /* coefficients */
	double L, d, rho;         /* [m], [m], [kg/m^3] */
	double m, xg, izg;        /* [kg], [m], [kg m^2] */
	double mx, my, jz;        /* [kg], [kg], [kg m^2] added masses */
	double dp;                /* [m] propeller diameter */
	struct rudder_params rud; /* the rudder as published: no stall, eta and ct as they come */
	double j0;                /* [-] advance ratio where the quadratic KT is zero (AB_INF: none) */
	struct prop_curve fq;     /* the quadratic KT as a table, continued by the four-quadrant series */
	double beta_w;            /* [rad] windmilling pitch angle of a trailing shaft */
	struct hf_units un;       /* one screw and rudder, or twin ones at their y */
};

/* The smallest positive J of k0 + k1 J + k2 J^2 = 0 [-]; AB_INF when there is none. */
static double quadratic_j0(double k0, double k1, double k2)
{
	if (k2 == 0.0)
		return k1 < 0.0 && k0 > 0.0 ? -k0 / k1 : AB_INF;
	double disc = k1 * k1 - 4.0 * k2 * k0;
	if (disc < 0.0)
		return AB_INF;
	double r1 = (-k1 - sqrt(disc)) / (2.0 * k2), r2 = (-k1 + sqrt(disc)) / (2.0 * k2);
	double lo = fmin(r1, r2), hi = fmax(r1, r2);
	return lo > 0.0 ? lo : (hi > 0.0 ? hi : AB_INF);
}

/* The four-quadrant curve of the MMG screw: its quadratic KT tabulated from J = 0 to 1.3 j0
 * (KQ: the B-series of the file's propeller, for the blend only), continued by the series
 * of prop.c outside the first quadrant (docs/theory/propulsion.md §2, eq. 12). */
static void mmg_curve(struct mmg_ws *w, const struct ship_def *sd)
{
	const struct ship_mmg *c = &w->c;
	struct ship_propeller p = sd->prop;
	p.nj = 0;
	struct prop_curve bseries;
	prop_curve_init(&bseries, &p);
	double top = isfinite(w->j0) ? w->j0 : 1.0;
	size_t n = 0;
	for (int i = 0; i <= 13; i++) {
		double j = top * 0.1 * i, kt, kq;
		prop_kt_kq(&bseries, j, &kt, &kq);
		p.j[n] = j;
		p.kt[n] = c->k0 + c->k1 * j + c->k2 * j * j;
		p.kq[n] = kq;
		n++;
	}
	p.nj = p.nkt = p.nkq = n;
	prop_curve_init(&w->fq, &p);
	w->beta_w = prop_windmill_beta(&w->fq);
}

static ab_status mmg_init(void *wsp, const struct ship_def *sd, ab_error *err)
{
	struct mmg_ws *w = wsp;
	memset(w, 0, sizeof *w);
	w->c = sd->mmg;
	w->L = sd->p.lpp;
	w->d = sd->p.draft;
	w->rho = sd->p.rho;
	w->m = sd->p.mass;
	w->xg = sd->p.lcg;
	w->izg = sd->p.mass * sd->p.kzz * sd->p.kzz;
	double q = 0.5 * w->rho * w->L * w->L * w->d;
	w->mx = w->c.mx * q;
	w->my = w->c.my * q;
	w->jz = w->c.jz * q * w->L * w->L;
	w->dp = sd->prop.diameter;
	if (!(w->dp > 0) || !(sd->rudder.area > 0) || !(w->c.rudder_span > 0))
		return ab_fail(err, AB_EINPUT, "the MMG model needs a propeller diameter, a rudder area and mmg.rudder_span");
	/* Yasukawa & Yoshimura's rudder as they publish it (docs/theory/maneuvering.md §6.1):
	 * their eps, kappa, f_alpha and two-sided gamma_R; sin(alpha) without a stall; the
	 * slipstream formula for any thrust loading and eta as measured */
	w->rud = (struct rudder_params){
		.area = sd->rudder.area,
		.slope = w->c.f_alpha,
		.eps = w->c.epsilon,
		.kappa = w->c.kappa,
		.eta = w->dp / w->c.rudder_span,
		.gamma_pos = w->c.gamma_pos,
		.gamma_neg = w->c.gamma_neg,
		.stall = AB_INF,
		.neg_loading = 1,
		.cap_eta = 0,
	};
	w->j0 = quadratic_j0(w->c.k0, w->c.k1, w->c.k2);
	mmg_curve(w, sd);
	hf_units_init(&w->un, sd);
	return AB_OK;
}

static void mmg_mass(const void *wsp, double M[3][3])
{
	const struct mmg_ws *w = wsp;
	memset(M, 0, 9 * sizeof M[0][0]);
	M[0][0] = w->m + w->mx;
	M[1][1] = w->m + w->my;
	M[1][2] = M[2][1] = w->xg * w->m;
	M[2][2] = w->izg + w->xg * w->xg * w->m + w->jz;
}

/* Propeller inflow [m/s]: u (1 - w_P) with the wake changing in maneuvering, for the surge
 * speed u at the shaft. Yasukawa & Yoshimura 2015 eq. 12-14. */
static double mmg_inflow(const struct mmg_ws *w, double u, double beta, double rp)
{
	const struct ship_mmg *c = &w->c;
	double bp = beta - c->xP * rp;
	double c2 = bp > 0.0 ? c->C2pos : c->C2neg;
	double onew = (1.0 - c->wP0) * (1.0 + (1.0 - exp(-c->C1 * fabs(bp))) * (c2 - 1.0));
	return u * onew; /* axial inflow u (1 - w_P) */
}

/* Thrust [N] of the screw at shaft speed n with inflow up, and its thrust loading for the
 * rudder. The first quadrant up to zero thrust: Yasukawa & Yoshimura 2015 eq. 11, written
 * for n -> 0; elsewhere the four-quadrant series (docs/theory/propulsion.md eq. 12). */
static double mmg_screw(const struct mmg_ws *w, double up, double n, double *ct)
{
	const struct ship_mmg *c = &w->c;
	double nd = n * w->dp, t;
	if (n > 0.0 && up >= 0.0 && up <= w->j0 * nd)
		/* T = rho n^2 D^4 (k0 + k1 J + k2 J^2) = rho D^2 (k0 (nD)^2 + k1 nD up + k2 up^2) */
		t = w->rho * w->dp * w->dp * (c->k0 * nd * nd + c->k1 * nd * up + c->k2 * up * up);
	else
		t = prop_thrust(&w->fq, w->rho, w->dp, n, up, NULL);
	double q = 0.5 * w->rho * up * up * AB_PI * w->dp * w->dp / 4.0;
	*ct = q > 0.0 ? t / q : 0.0; /* = 8 KT/(pi J^2) */
	return t;
}

/* Rudder: Yasukawa & Yoshimura 2015 eq. 15-22, in z-down axes; inflow, flow
 * straightening and normal force by the one rudder model (rudder.h) */
static void mmg_rudder(const struct mmg_ws *w, double U, double beta, double rp, double up, double ct,
                       double delta, double out[4])
{
	const struct ship_mmg *c = &w->c;
	double ur = rudder_inflow(&w->rud, up, ct);
	double br = beta - c->lR * rp;
	double vr = U * rudder_flow_straightening(&w->rud, br) * br;
	double alpha;
	double fn = rudder_force_either_way(&w->rud, w->rho, delta, ur, vr, &alpha);
	out[0] = -(1.0 - c->tR) * fn * sin(delta);
	out[1] = -(1.0 + c->aH) * fn * cos(delta);
	out[2] = -(c->xR + c->aH * c->xH) * w->L * fn * cos(delta);
	out[3] = alpha;
}

static void mmg_forces(const void *wsp, const struct hf_input *in, struct hf_output *out)
{
	const struct mmg_ws *w = wsp;
	const struct ship_mmg *c = &w->c;
	double u = in->u, vm = -in->v, rm = -in->r; /* abeam -> z-down axes */
	double U = sqrt(u * u + vm * vm);
	if (U < 1e-6)
		U = 1e-6;
	/* the drift angle as seen from ahead also in sternway (|u|): continuous through u = 0,
	 * where the ship stops (docs/theory/propulsion.md eq. 12) */
	double v = vm / U, r = rm * w->L / U, beta = atan2(-vm, fabs(u));
	double q = 0.5 * w->rho * w->L * w->d * U * U;
	double v2 = v * v, r2 = r * r;
	/* hull, Yasukawa & Yoshimura 2015 eq. 7-9 */
	double XH = q * (-c->R0 + c->Xvv * v2 + c->Xvr * v * r + c->Xrr * r2 + c->Xvvvv * v2 * v2);
	double YH = q * (c->Yv * v + c->Yr * r + c->Yvvv * v2 * v + c->Yvvr * v2 * r + c->Yvrr * v * r2 + c->Yrrr * r2 * r);
	double NH = q * w->L *
	            (c->Nv * v + c->Nr * r + c->Nvvv * v2 * v + c->Nvvr * v2 * r + c->Nvrr * v * r2 + c->Nrrr * r2 * r);
	double T = 0.0, XR = 0.0, YR = 0.0, NR = 0.0, alpha = 0.0;
	for (int k = 0; k < w->un.screws; k++) {
		/* twin units in z-down axes: y_m = -y; the shaft's surge speed u - r y is the same in both */
		double ym = -w->un.yp[k], uk = w->un.screws == 2 ? u - rm * ym : u;
		double up = mmg_inflow(w, uk, beta, r), ct;
		double nk = in->trail & (1u << k) ? prop_windmill_rpm(w->beta_w, w->dp, up) : in->n;
		double tk = mmg_screw(w, up, nk, &ct);
		T += tk;
		/* the moments of the screw's thrust and of the rudder's drag at their y, N = -y X
		 * (docs/theory/propulsion.md eq. 11) */
		if (w->un.screws == 2)
			NR -= ym * (1.0 - c->tP) * tk;
		if (in->gone & (1u << k))
			continue;
		double rud[4];
		mmg_rudder(w, U, beta, r, up, ct, hf_rudder_angle(in, k), rud);
		XR += rud[0];
		YR += rud[1];
		NR += rud[2];
		if (w->un.screws == 2)
			NR += w->un.yr[k] * rud[0]; /* -y_m X with y_m = -y */
		if (!(in->held & (1u << k)))
			alpha = rud[3];
	}
	/* equations of motion about midship, eq. 4: the Coriolis terms on the right */
	double X = XH + XR + (1.0 - c->tP) * T + (w->m + w->my) * vm * rm + w->xg * w->m * rm * rm;
	double Y = YH + YR - (w->m + w->mx) * u * rm;
	double N = NH + NR - w->xg * w->m * u * rm;
	memset(out, 0, sizeof *out);
	out->X = X;
	out->Y = -Y;
	out->N = -N;
	out->Y_hull = -YH;
	out->Y_rudder = -YR;
	out->thrust = T;
	out->resistance = c->R0 * q;
	out->alpha_rudder = alpha;
}

static int mmg_uses_rpm(const void *ws)
{
	(void)ws;
	return 1;
}

static int mmg_check(const struct ship_def *sd, const char **key, char *why, size_t n)
{
	if (sd->mmg.rudder_span > 0.0) /* required in the block: set exactly when it was given */
		return 0;
	*key = "model";
	ab_format(why, n, "model `mmg` needs its data under `mmg:`");
	return 1;
}

static int mmg_needs_propeller(const struct ship_def *sd)
{
	(void)sd;
	return 1;
}

const struct hf_model hf_mmg_model = {
	.name = "mmg",
	.doc = "MMG standard model (Yasukawa & Yoshimura 2015): hull polynomial, KT(J) quadratic, rudder with "
	       "flow straightening",
	.ws_size = sizeof(struct mmg_ws),
	.init = mmg_init,
	.mass = mmg_mass,
	.forces = mmg_forces,
	.uses_rpm = mmg_uses_rpm,
	.mirror_symmetric = 0,
	.check = mmg_check,
	.needs_propeller = mmg_needs_propeller,
};
