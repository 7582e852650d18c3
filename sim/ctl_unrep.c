/*
 * ctl_unrep.c - the joint UNREP controller of the approach ship: approach, slowing by
 * the "bridge personality" law, station keeping abeam at the ordered clearance,
 * acceleration away (the seed's eq. 4, or a smooth quintic), and the breakaway turn.
 *
 * Layer 4 (control). Phases are the law's discrete state, switched by root functions:
 * the longitudinal separation reaching the slowing distance and the station, the
 * disengagement time, the relative speed reaching the breakaway speed. The rudder
 * follows a relative (integral) LOS track at the clearance from the guide, damped on
 * the yaw rate and the lateral velocity relative to the guide's, the speed loop the
 * phase's speed. docs/theory/control.md §4 (a reconstruction: the seed does
 * not print Abkowitz et al.'s laws). Must not know how the ships are integrated.
 */
#include <math.h>

#include "ctl.h"

enum phase { APPROACH = 0, DECEL = 1, STATION = 2, DISENGAGE = 3, BREAKAWAY = 4 };
static const char *const phase_names[] = {"approach", "slowing", "station", "disengaging", "breakaway"};

/* Band of the separation error [m] below which the PERS law hands over to the linear
 * station-keeping law; the linear law's gain matches the PERS slope there (§4.2). */
#define STATION_BAND 5.0
#define BREAKAWAY_RAMP 60.0 /* [s] the heading offset builds up over this time */
#define KV_DEFAULT 2.0      /* [s/m] the relative track's damping (docs/theory/control.md §5) */

struct unrep_settings {
	struct ctl_guidance g; /* the relative track's LOS law, lookahead, ILOS gain */
	double kv;             /* [s/m] rudder per relative lateral velocity (rad per m/s), + off the track */
};

#define US struct unrep_settings
static const struct ctl_param unrep_params[] = {
	CTL_GUIDANCE_PARAMS(US, g, CTL_LOS_SEED, 500.0, 0.0),
	CTL_PARAM_QTY(US, "kv", kv, CTL_DIM_PER_SPEED, 0, KV_DEFAULT, 0.0, 100.0,
	              "rudder per relative lateral velocity: the damping of the relative track (0: none)"),
};
#undef US

struct unrep_mem {
	int phase;             /* [-] enum phase */
	double t_phase;        /* [s] when it began */
	double u_alongside;    /* [m/s] guide speed when disengaging began (the acceleration law's u0) */
	double t_breakaway;    /* [s] breakaway start time */
	struct ctl_course course; /* the divergence watch */
};

/* Separation along the guide's heading [m], + while the approach ship is astern, less
 * the ordered station (station + = approach ship ahead). */
static double separation_error(const struct ctl_cfg *c, const struct ctl_view *v)
{
	const double *a = v->x[c->self], *g = v->x[c->other];
	double psi = g[SX_PSI];
	double xi = (g[SX_X] - a[SX_X]) * cos(psi) + (g[SX_Y] - a[SX_Y]) * sin(psi);
	return xi + c->unrep.station;
}

static double guide_speed(const struct ctl_cfg *c, const struct ctl_view *v)
{
	const double *g = v->x[c->other];
	return hypot(g[SX_U], g[SX_V]);
}

/* PERS = d0/du0^2; desired relative speed DES = sqrt(e/PERS) (seed §2.2.2 with the square
 * root that makes it a speed); linear below the band, with the PERS slope there. */
static double closing_speed(const struct ctl_unrep *u, double e)
{
	double pers = u->decel_distance / (u->decel_speed * u->decel_speed);
	if (e > STATION_BAND)
		return sqrt(e / pers);
	return e / sqrt(STATION_BAND * pers);
}

/* The acceleration law from t_des: the seed's u0 + dU tau^3, capped at cap u0, or a
 * minimum-jerk quintic with a smooth cap (for gradient-based studies). */
static double disengage_speed(const struct ctl_unrep *u, double t, double u0)
{
	double span = u->end_time - u->disengage_time;
	double tau = span > 0 ? (t - u->disengage_time) / span : 1.0;
	tau = tau < 0 ? 0 : (tau > 1 ? 1 : tau);
	double cap = u->cap * u0;
	if (u->accel_law == CTL_ACCEL_SEED) {
		double s = u0 + u->delta_u * tau * tau * tau;
		return s < cap ? s : cap;
	}
	double s = u0 + u->delta_u * tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
	/* smooth minimum of s and cap with a 0.1 m/s corner (log-sum-exp) */
	const double k = 0.1;
	double m = s < cap ? s : cap;
	return m - k * log(exp((m - s) / k) + exp((m - cap) / k));
}

static void unrep_start(const struct ctl_cfg *c, const struct ctl_view *v, double *xc, void *mem)
{
	struct unrep_mem *m = mem;
	xc[0] = xc[1] = 0.0;
	/* a start already inside the slowing distance, or at the station, begins there */
	double e = separation_error(c, v);
	m->phase = e <= STATION_BAND ? STATION : (e <= c->unrep.decel_distance ? DECEL : APPROACH);
	m->t_phase = 0.0;
	m->u_alongside = c->u0; /* set when disengaging */
	m->t_breakaway = 0.0;
}

static double phase_speed(const struct ctl_cfg *c, const struct ctl_view *v, const struct unrep_mem *m)
{
	double ub = guide_speed(c, v), e = separation_error(c, v);
	switch (m->phase) {
	case APPROACH: return ctl_speed_ref(c);
	case DECEL:
	case STATION: return ub + closing_speed(&c->unrep, e);
	default: return disengage_speed(&c->unrep, v->t, m->u_alongside);
	}
}

/* The desired heading: the relative (I)LOS track, or the breakaway heading. */
static double unrep_desired(const struct ctl_cfg *c, const struct ctl_view *v, const double *xc,
                            const struct unrep_mem *m, double *dint)
{
	const struct ctl_guidance *gd = &CTL_SETTINGS(struct unrep_settings, &c->def)->g;
	*dint = 0.0;
	if (m->phase == BREAKAWAY) {
		/* turn away from the guide, ramped in (NWP 4-01.4: a turn away, clear of the rigs) */
		double ramp = fmin(1.0, (v->t - m->t_breakaway) / BREAKAWAY_RAMP);
		return v->x[c->other][SX_PSI] + c->side * c->unrep.breakaway_offset * ramp;
	}
	double dir, ye = ctl_relative_track(c, v, c->unrep.clearance, &dir);
	double kappa = gd->mode == CTL_LOS_INTEGRAL ? gd->kappa : 0.0;
	if (kappa > 0.0)
		*dint = ctl_ilos_rate(ye, xc[0], gd->lookahead, kappa);
	return ctl_los_heading(dir, ye, xc[0], gd->lookahead, kappa);
}

/* The rate of the relative track's cross-track error [m/s], + moving to port of it: the
 * approach ship's lateral velocity relative to the guide, normal to the guide's heading,
 * in the guide's turning axes (the time derivative of ctl_relative_track's error). */
static double relative_lateral_velocity(const double *a, const double *g)
{
	double ca = cos(a[SX_PSI]), sa = sin(a[SX_PSI]), cg = cos(g[SX_PSI]), sg = sin(g[SX_PSI]);
	double vx = (ca * a[SX_U] - sa * a[SX_V]) - (cg * g[SX_U] - sg * g[SX_V]);
	double vy = (sa * a[SX_U] + ca * a[SX_V]) - (sg * g[SX_U] + cg * g[SX_V]);
	double dx = a[SX_X] - g[SX_X], dy = a[SX_Y] - g[SX_Y];
	/* docs/theory/control.md eq. 5b: d/dt of y_e = -dx sin(psi_B) + dy cos(psi_B) */
	return -vx * sg + vy * cg - g[SX_R] * (dx * cg + dy * sg);
}

static void unrep_orders(const struct ctl_cfg *c, const struct ctl_view *v, const double *xc, const void *mem,
                         struct ship_orders *o, double *dxc)
{
	const double *a = v->x[c->self], *g = v->x[c->other];
	const struct unrep_mem *m = mem;
	double psi_d = unrep_desired(c, v, xc, mem, &dxc[0]);
	o->psi_ref = psi_d;
	/* the damping acts on the yaw rate relative to the guide's: when the guide turns,
	 * the approach ship's autopilot turns with it instead of resisting the turn
	 * (docs/theory/control.md §5; NWP 4-01.4's course changes alongside); and, on the
	 * relative track, on the relative lateral velocity (the damping term of Abkowitz's
	 * kind of station-keeping law; docs/theory/control.md eq. 5c) */
	o->delta = c->def.kd * (a[SX_R] - g[SX_R]) - c->def.kp * ctl_ssa(psi_d - a[SX_PSI]);
	if (m->phase != BREAKAWAY)
		o->delta += CTL_SETTINGS(struct unrep_settings, &c->def)->kv * relative_lateral_velocity(a, g);
	o->n = ctl_speed_order(v->model[c->self], &c->def, phase_speed(c, v, mem), a[SX_U], xc[1], &dxc[1]);
}

static void unrep_roots(const struct ctl_cfg *c, const struct ctl_view *v, const double *xc, const void *mem,
                        double *g)
{
	const struct unrep_mem *m = mem;
	double e = separation_error(c, v);
	const double *a = v->x[c->self];
	g[0] = m->phase == APPROACH ? e - c->unrep.decel_distance : 1.0;
	g[1] = m->phase == DECEL ? e - STATION_BAND : 1.0;
	/* stays t - t_dis, > 0, after a disengaging time that came before the station: no
	 * second crossing, so a station reached later is kept to the end */
	g[2] = m->phase <= STATION && isfinite(c->unrep.disengage_time) ? v->t - c->unrep.disengage_time : -1.0;
	g[3] = m->phase == DISENGAGE ? hypot(a[SX_U], a[SX_V]) - guide_speed(c, v) - c->unrep.breakaway_speed : -1.0;
	double dint;
	g[4] = ctl_divergence_root(unrep_desired(c, v, xc, m, &dint), a[SX_PSI]);
}

static int unrep_on_root(const struct ctl_cfg *c, const struct ctl_view *v, double *xc, void *mem, int which,
                         int dir, struct ctl_note *note)
{
	struct unrep_mem *m = mem;
	if (which == 4) {
		double dint;
		return ctl_divergence_note(&m->course, v->t, unrep_desired(c, v, xc, m, &dint), v->x[c->self][SX_PSI], dir,
		                           note);
	}
	if (which == 2 && dir > 0 && m->phase < STATION) {
		/* the disengaging time has come before the station: no station, so nothing to
		 * disengage from; the ship goes on to the station it is making for */
		ab_format(note->kind, sizeof note->kind, "no_station");
		note->value = m->phase;
		ab_format(note->text, sizeof note->text,
		          "disengaging time reached before station (still %s, separation %.1f m): no disengaging",
		          phase_names[m->phase], separation_error(c, v));
		return CTL_ROOT_NOTE;
	}
	int next = -1;
	if (which == 0 && dir < 0 && m->phase == APPROACH)
		next = DECEL;
	else if (which == 1 && dir < 0 && m->phase == DECEL)
		next = STATION;
	else if (which == 2 && dir > 0 && m->phase == STATION)
		next = DISENGAGE;
	else if (which == 3 && dir > 0 && m->phase == DISENGAGE)
		next = BREAKAWAY;
	if (next < 0)
		return 0;
	if (next == DISENGAGE)
		m->u_alongside = guide_speed(c, v);
	if (next == BREAKAWAY)
		m->t_breakaway = v->t;
	m->phase = next;
	m->t_phase = v->t;
	ab_format(note->kind, sizeof note->kind, "phase");
	note->value = next;
	double sep = separation_error(c, v);
	if (fabs(sep) < 0.05)
		sep = 0.0; /* printed to 0.1 m: no "-0.0" */
	ab_format(note->text, sizeof note->text, "%s (separation %.1f m)", phase_names[next], sep);
	return CTL_ROOT_NOTE | CTL_ROOT_SWITCH;
}

const struct ctl_law ctl_unrep_law = {
	.name = "unrep",
	.doc = "joint UNREP controller of the approach ship: approach, PERS slowing, station keeping, "
	       "acceleration (seed eq. 4 or smooth) and breakaway",
	.needs = CTL_NEEDS_OTHER | CTL_NEEDS_UNREP | CTL_NEEDS_APPROACH,
	.params = unrep_params,
	.nparams = sizeof unrep_params / sizeof unrep_params[0],
	.settings_size = sizeof(struct unrep_settings),
	.mem_size = sizeof(struct unrep_mem),
	.nx = 2,
	.ng = 5,
	.start = unrep_start,
	.orders = unrep_orders,
	.roots = unrep_roots,
	.on_root = unrep_on_root,
};

const char *ctl_unrep_phase_name(int phase)
{
	return phase >= 0 && phase <= BREAKAWAY ? phase_names[phase] : "?";
}
