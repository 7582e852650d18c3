/*
 * ship.c - equations of motion of one ship, steering gear, shaft, roll, and the steady
 * straight course.
 *
 * Layer 3 (ship). Surge, sway and yaw come from the back-end's mass matrix and forces;
 * roll is driven by the lateral forces at their levers about the CG and restored by GM
 * (docs/theory/maneuvering.md §5). Must not know about the other ship or control laws.
 */
#include "ship.h"

#include <math.h>
#include <string.h>

#include "hull.h"
#include "pchip.h"
#include "rudder.h"

static ab_status invert_mass(struct ship_model *m, ab_error *err)
{
	double M[3][3];
	m->hf->mass(m->ws, M);
	if (!(M[0][0] > 0))
		return ab_fail(err, AB_EINPUT, "%s: the surge mass is not positive", m->name);
	double det = M[1][1] * M[2][2] - M[1][2] * M[2][1];
	if (!(det > 0) || !(M[1][1] > 0))
		return ab_fail(err, AB_EINPUT, "%s: the sway-yaw mass matrix is not positive definite", m->name);
	memset(m->minv, 0, sizeof m->minv);
	m->minv[0][0] = 1.0 / M[0][0];
	m->minv[1][1] = M[2][2] / det;
	m->minv[1][2] = -M[1][2] / det;
	m->minv[2][1] = -M[2][1] / det;
	m->minv[2][2] = M[1][1] / det;
	return AB_OK;
}

static void init_roll(struct ship_model *m, const struct ship_def *sd)
{
	const struct ship_particulars *p = &sd->p;
	m->roll_free = sd->roll.mode == SHIP_ROLL_FREE;
	m->i44 = p->mass * p->kxx * p->kxx * (1.0 + sd->roll.added_inertia);
	m->c44 = p->rho * AB_G * (p->mass / p->rho) * (isfinite(p->gm) ? p->gm : 0.0);
	m->b44 = 2.0 * sd->roll.damping * sqrt(fmax(m->c44, 0.0) * m->i44);
	m->z_hull = -0.5 * p->draft - p->zg;
	m->z_rudder = sd->rudder.z - p->zg;
}

/* The propulsion curve n(u) of the steady straight course, for speed orders. Speeds the
 * shaft cannot reach end the table. */
static void tabulate_rpm(struct ship_model *m)
{
	m->nrpm = 0;
	for (int k = 0; k < 16; k++) {
		double u = m->speed * (0.1 + 0.1 * k), v, d, n;
		if (ship_trim(m, u, &v, &d, &n, NULL) != AB_OK)
			break;
		m->rpm_u[m->nrpm] = u;
		m->rpm_n[m->nrpm] = n;
		m->nrpm++;
	}
	if (m->nrpm >= 2)
		pchip_slopes(m->nrpm, m->rpm_u, m->rpm_n, m->rpm_d);
}

/* The astern limits from the astern power fraction p by the propeller law (Q ~ n^2,
 * P ~ n^3 at a fixed beta): full astern n_max p^(1/3), and a torque limit p^(2/3) times
 * the rated torque, the torque of the steady course at the nominal speed carried to n_max
 * along the propeller law (docs/theory/propulsion.md §5). */
static void init_astern(struct ship_model *m, const struct ship_def *sd)
{
	double p = fmax(sd->prop.astern_power, 0.0);
	m->n_astern = m->n_max * cbrt(p);
	m->n_reverse = m->n_max * sd->prop.astern_reversal;
	m->q_astern = 0.0;
	double n0 = ship_steady_rpm(m, m->speed);
	if (!(n0 > 0.0))
		return;
	struct hf_input in = {.u = m->speed, .v = 0.0, .r = 0.0, .delta = 0.0, .n = n0};
	struct hf_output f;
	m->hf->forces(m->ws, &in, &f);
	m->q_astern = fabs(f.torque) * (m->n_max / n0) * (m->n_max / n0) * cbrt(p * p);
}

ab_status ship_model_init(struct ship_model *m, const struct ship_def *sd, ab_error *err)
{
	memset(m, 0, sizeof *m);
	ab_strlcpy(m->name, sd->name, sizeof m->name);
	if (sd->model < 0 || (size_t)sd->model >= hf_model_count())
		return ab_fail(err, AB_EINPUT, "%s: unknown hull-force model", sd->name);
	m->hf = hf_models[sd->model];
	if (m->hf->ws_size > sizeof m->ws)
		return ab_fail(err, AB_EUSAGE, "%s: back-end workspace too large", sd->name);
	ab_status s = m->hf->init(m->ws, sd, err);
	if (s) {
		ab_error_prefix(err, "%s", sd->name);
		return s;
	}
	s = invert_mass(m, err);
	if (s)
		return s;
	m->lpp = sd->p.lpp;
	m->beam = sd->p.beam;
	m->draft = sd->p.draft;
	m->mass = sd->p.mass;
	m->rho = sd->p.rho;
	m->max_angle = sd->rudder.max_angle;
	m->max_rate = sd->rudder.max_rate;
	m->tau_rudder = sd->rudder.time_constant;
	m->n_max = isfinite(sd->prop.rpm_max) ? sd->prop.rpm_max : 0.0;
	m->n_rate = sd->prop.rpm_rate;
	m->tau_n = sd->prop.time_constant;
	m->uses_rpm = m->hf->uses_rpm(m->ws);
	m->speed = sd->p.speed;
	init_roll(m, sd);
	struct hull_curve c;
	hull_curve_init(&c, &sd->hull, sd->p.lpp);
	m->noutline = hull_outline(sd, &c, SHIP_OUTLINE_MAX / 2, m->ox, m->oy);
	if (m->uses_rpm) {
		tabulate_rpm(m);
		init_astern(m, sd);
	}
	return AB_OK;
}

double ship_steady_rpm(const struct ship_model *m, double u)
{
	if (!m->uses_rpm || m->nrpm < 2)
		return 0.0;
	double n = pchip_eval(m->nrpm, m->rpm_u, m->rpm_n, m->rpm_d, u, NULL);
	if (u > m->rpm_u[m->nrpm - 1])
		n = m->n_max;
	if (u < m->rpm_u[0])
		n = m->rpm_n[0] * u / m->rpm_u[0];
	return n < 0.0 ? 0.0 : (n > m->n_max ? m->n_max : n);
}

/* Share [-] of the astern torque limit left at the torque demand q: 1 far inside it, -1
 * well beyond it (the water turns the shaft back), linear over 20 % of the limit between
 * and 0 at the limit, so that the rate is continuous in the state
 * (docs/theory/propulsion.md eq. 7b). */
static double astern_margin(const struct ship_model *m, double q)
{
	if (!(m->q_astern > 0.0))
		return 1.0;
	double s = (m->q_astern - fabs(q)) / (0.2 * m->q_astern);
	return s > 1.0 ? 1.0 : (s < -1.0 ? -1.0 : s);
}

static double shaft_rate(const struct ship_model *m, double n, const struct ship_orders *o, double q)
{
	if (!m->uses_rpm)
		return 0.0;
	double cmd = o->engine_off ? 0.0 : o->n, lo = 0.0;
	int astern = o->astern && !o->engine_off && n <= m->n_reverse;
	if (o->astern && !o->engine_off) {
		/* docs/theory/propulsion.md eq. 7a: a direct-reversing engine is stopped and
		 * started astern once the shaft has run down to the reversal speed */
		cmd = astern ? -m->n_astern : 0.0;
		lo = -m->n_astern;
	}
	if (cmd > m->n_max)
		cmd = m->n_max;
	if (cmd < lo)
		cmd = lo;
	double rate = (cmd - n) / (m->tau_n > 0.0 ? m->tau_n : 1.0);
	if (rate > m->n_rate)
		rate = m->n_rate;
	if (rate < -m->n_rate)
		rate = -m->n_rate;
	/* going astern against the torque limit: the shaft gains astern speed only while the
	 * engine has torque in hand, and beyond it is turned back toward zero by the water
	 * (held where it is while still turning ahead); eq. 7b */
	if (astern) {
		double s = astern_margin(m, q);
		if (s >= 0.0)
			rate = rate < 0.0 ? rate * s : rate;
		else
			rate = n < 0.0 ? -s * m->n_rate : 0.0;
	}
	return rate;
}

void ship_derivs(const struct ship_model *m, const double *x, const struct ship_orders *o, const struct ship_ext *e,
                 double *dx, struct hf_output *fo)
{
	struct hf_input in = {.u = x[SX_U], .v = x[SX_V], .r = x[SX_R], .delta = x[SX_DELTA], .n = x[SX_N],
	                      .trail = o->trail, .held = o->held, .gone = o->gone, .delta_held = o->delta_held};
	struct hf_output f;
	m->hf->forces(m->ws, &in, &f);
	double X = f.X, Y = f.Y, N = f.N;
	if (e) {
		X += e->X;
		Y += e->Y;
		N += e->N;
	}
	dx[SX_U] = m->minv[0][0] * X;
	dx[SX_V] = m->minv[1][1] * Y + m->minv[1][2] * N;
	dx[SX_R] = m->minv[2][1] * Y + m->minv[2][2] * N;
	if (m->roll_free) {
		double ye = e ? e->Y : 0.0;
		/* moments about the CG's x axis of the side forces at their heights: K = -z Y */
		double K = -m->z_hull * (f.Y_hull + ye) - m->z_rudder * f.Y_rudder;
		dx[SX_P] = (K - m->c44 * sin(x[SX_PHI]) - m->b44 * x[SX_P]) / m->i44;
		dx[SX_PHI] = x[SX_P];
	} else {
		dx[SX_P] = dx[SX_PHI] = 0.0;
	}
	double c = cos(x[SX_PSI]), s = sin(x[SX_PSI]);
	dx[SX_X] = c * x[SX_U] - s * x[SX_V];
	dx[SX_Y] = s * x[SX_U] + c * x[SX_V];
	dx[SX_PSI] = x[SX_R];
	double rate = m->max_rate * (o->rate_scale > 0.0 ? o->rate_scale : 1.0);
	dx[SX_DELTA] = o->rudder_jam ? 0.0 : rudder_rate(o->delta, x[SX_DELTA], m->max_angle, rate, m->tau_rudder);
	dx[SX_N] = shaft_rate(m, x[SX_N], o, f.torque);
	if (fo)
		*fo = f;
}

void ship_initial_state(double *x, double x0, double y0, double psi, double u, double v, double delta, double n)
{
	memset(x, 0, SHIP_NX * sizeof x[0]);
	x[SX_U] = u;
	x[SX_V] = v;
	x[SX_X] = x0;
	x[SX_Y] = y0;
	x[SX_PSI] = psi;
	x[SX_DELTA] = delta;
	x[SX_N] = n;
}

static void trim_residual(const struct ship_model *m, double u, const double z[3], double res[3])
{
	struct hf_input in = {.u = u, .v = z[0], .r = 0.0, .delta = z[1], .n = z[2]};
	struct hf_output f;
	m->hf->forces(m->ws, &in, &f);
	/* scaled to order one: forces by the rudder's scale m U^2 / L */
	double k = m->mass * (u * u + 1e-6) / m->lpp;
	res[0] = f.X / k;
	res[1] = f.Y / k;
	res[2] = f.N / (k * m->lpp);
}

static int solve3(double A[3][3], double b[3])
{
	for (int c = 0; c < 3; c++) {
		int p = c;
		for (int r = c + 1; r < 3; r++)
			if (fabs(A[r][c]) > fabs(A[p][c]))
				p = r;
		if (fabs(A[p][c]) < 1e-300)
			return -1;
		for (int k = 0; k < 3; k++) {
			double t = A[c][k];
			A[c][k] = A[p][k];
			A[p][k] = t;
		}
		double t = b[c];
		b[c] = b[p];
		b[p] = t;
		for (int r = c + 1; r < 3; r++) {
			double f = A[r][c] / A[c][c];
			for (int k = c; k < 3; k++)
				A[r][k] -= f * A[c][k];
			b[r] -= f * b[c];
		}
	}
	for (int c = 2; c >= 0; c--) {
		for (int k = c + 1; k < 3; k++)
			b[c] -= A[c][k] * b[k];
		b[c] /= A[c][c];
	}
	return 0;
}

ab_status ship_trim(const struct ship_model *m, double u, double *v, double *delta, double *n, ab_error *err)
{
	/* Newton on (v, delta, n) with a difference Jacobian; without a propeller the surge
	 * equation is not solved (the set's X has no balance term) and n stays 0. */
	double z[3] = {0.0, 0.0, m->uses_rpm ? 0.5 * m->n_max : 0.0};
	const double h[3] = {1e-6 * (u + 1.0), 1e-7, 1e-6 * (m->n_max + 1.0)};
	int nz = m->uses_rpm ? 3 : 2;
	for (int it = 0; it < 50; it++) {
		double r0[3], J[3][3] = {{0}};
		trim_residual(m, u, z, r0);
		double rr[3] = {r0[1], r0[2], r0[0]}; /* Y, N, X */
		double norm = fabs(rr[0]) + fabs(rr[1]) + (nz == 3 ? fabs(rr[2]) : 0.0);
		if (norm < 1e-12) {
			*v = z[0];
			*delta = z[1];
			*n = z[2];
			if (fabs(z[1]) > m->max_angle || (m->uses_rpm && z[2] > m->n_max))
				break;
			return AB_OK;
		}
		for (int j = 0; j < nz; j++) {
			double zp[3] = {z[0], z[1], z[2]}, rp[3];
			zp[j] += h[j];
			trim_residual(m, u, zp, rp);
			J[0][j] = (rp[1] - r0[1]) / h[j];
			J[1][j] = (rp[2] - r0[2]) / h[j];
			J[2][j] = (rp[0] - r0[0]) / h[j];
		}
		if (nz == 2) {
			J[2][2] = 1.0;
			rr[2] = 0.0;
		}
		double step[3] = {-rr[0], -rr[1], -rr[2]};
		if (solve3(J, step) != 0)
			break;
		for (int j = 0; j < nz; j++)
			z[j] += step[j];
	}
	return ab_fail(err, AB_ENUM,
	               "%s: no steady straight course at %.3f m/s (%.2f kn) within the limits (rudder %.2f deg, "
	               "shaft %.1f rpm of %.1f)",
	               m->name, u, u / AB_KNOT, z[1] / AB_DEG, 60.0 * z[2], 60.0 * m->n_max);
}
