/*
 * hf.c - the registry of hull-force back-ends and the propeller/resistance drive they
 * share.
 *
 * Layer 3 (ship). Must not know about time integration or control.
 */
#include "hf.h"

#include <math.h>
#include <string.h>

const struct hf_model *const hf_models[] = {&hf_deriv_model, &hf_slender_model, &hf_mmg_model, NULL};

size_t hf_model_count(void)
{
	size_t n = 0;
	while (hf_models[n])
		n++;
	return n;
}

void hf_drive_init(struct hf_drive *d, const struct ship_def *sd)
{
	prop_curve_init(&d->curve, &sd->prop);
	resist_init(&d->res, sd);
	d->d = sd->prop.diameter;
	d->rho = sd->p.rho;
	d->km = sd->prop.km;
	double cv = resist_cv(&d->res, sd->p.speed);
	d->w = isfinite(sd->prop.wake) ? sd->prop.wake : prop_holtrop_wake(sd, cv, d->res.wetted);
	d->t = isfinite(sd->prop.thrust_deduction) ? sd->prop.thrust_deduction : prop_holtrop_thrust_deduction(sd);
	d->beta_w = prop_windmill_beta(&d->curve);
}

void hf_units_init(struct hf_units *u, const struct ship_def *sd)
{
	memset(u, 0, sizeof *u);
	u->screws = sd->prop.count == 2 ? 2 : 1;
	if (u->screws == 2) {
		double sr = sd->rudder.spacing > 0.0 ? sd->rudder.spacing : sd->prop.spacing;
		u->yp[HF_PORT] = 0.5 * sd->prop.spacing;
		u->yp[HF_STARBOARD] = -0.5 * sd->prop.spacing;
		u->yr[HF_PORT] = 0.5 * sr;
		u->yr[HF_STARBOARD] = -0.5 * sr;
	}
}

double hf_screw(const struct hf_input *in, const struct hf_units *un, int k, double w, double beta_w, double d,
                double *uk)
{
	/* the shaft's axial speed in a turn: u - r y (docs/theory/propulsion.md eq. 9) */
	*uk = un->screws == 2 ? in->u - in->r * un->yp[k] : in->u;
	if (in->trail & (1u << k))
		return prop_windmill_rpm(beta_w, d, *uk * (1.0 - w));
	return in->n;
}

double hf_rudder_angle(const struct hf_input *in, int k)
{
	return in->held & (1u << k) ? in->delta_held : in->delta;
}

double hf_drive_thrust(const struct hf_drive *d, double u, double n, double *ct)
{
	double va = u * (1.0 - d->w);
	double t = prop_thrust(&d->curve, d->rho, d->d, n, va, NULL);
	if (ct) {
		double q = 0.5 * d->rho * va * va * AB_PI * d->d * d->d / 4.0;
		*ct = q > 0.0 ? t / q : 0.0;
	}
	return t;
}

double hf_drive_torque(const struct hf_drive *d, double u, double n)
{
	double q;
	prop_thrust(&d->curve, d->rho, d->d, n, u * (1.0 - d->w), &q);
	return q;
}

static void diff(const struct hf_model *m, const void *ws, const struct hf_input *base, int which, double h,
                 double *dY, double *dN)
{
	struct hf_input p = *base, q = *base;
	double *pp = which == 0 ? &p.v : which == 1 ? &p.r : &p.delta;
	double *qq = which == 0 ? &q.v : which == 1 ? &q.r : &q.delta;
	*pp += h;
	*qq -= h;
	struct hf_output fp, fq;
	m->forces(ws, &p, &fp);
	m->forces(ws, &q, &fq);
	*dY = (fp.Y - fq.Y) / (2.0 * h);
	*dN = (fp.N - fq.N) / (2.0 * h);
}

void hf_linear_derivatives(const struct hf_model *m, const void *ws, double u, double n, double L, double rho,
                           struct hf_linear *o)
{
	struct hf_input base = {.u = u, .v = 0.0, .r = 0.0, .delta = 0.0, .n = n};
	double q = 0.5 * rho * L * L;
	double dY, dN;
	/* steps small against the states' scales, large against round-off: v' and r' ~ 1e-5 */
	diff(m, ws, &base, 0, 1e-5 * u, &dY, &dN);
	o->Yv = dY / (q * u);
	o->Nv = dN / (q * L * u);
	diff(m, ws, &base, 1, 1e-5 * u / L, &dY, &dN);
	o->Yr = dY / (q * L * u);
	o->Nr = dN / (q * L * L * u);
	diff(m, ws, &base, 2, 1e-5, &dY, &dN);
	o->Yd = dY / (q * u * u);
	o->Nd = dN / (q * L * u * u);
	o->stability = o->Yv * o->Nr - o->Nv * o->Yr;
}
