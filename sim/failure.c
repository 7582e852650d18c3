/*
 * failure.c - failures of a ship's steering, engine and heading reference, and the
 * crew's reactions, as changes of the ship's orders.
 *
 * Layer 5 (world). Pure: the state lives in the world (and its snapshots); these
 * functions read and change it. docs/theory/safety.md §5 gives the models and why.
 * Must not integrate, allocate or print.
 */
#include "failure.h"

#include <math.h>
#include <string.h>

static const char *const kind_names[FAILURE_NKINDS] = {"rudder_jam", "hard_over",     "engine_loss",
                                                       "gyro_fault", "helm_delay",    "shaft_loss",
                                                       "one_rudder_jam", "rudder_loss"};

const char *const failure_which_names[] = {"port", "starboard", NULL};

int failure_needs_twin(int kind)
{
	return kind == FAILURE_SHAFT || kind == FAILURE_ONE_JAM || kind == FAILURE_RUDDER_LOSS;
}

/* The unit a twin failure takes: 0 port, 1 starboard (anything else counts as starboard). */
static int which_of(int w)
{
	return w == 0 ? 0 : 1;
}

void failure_init(struct failure_state *s)
{
	memset(s, 0, sizeof *s);
	s->t_first = s->rudder_hold = s->gyro_psi = AB_NAN;
	s->rate_scale = 1.0;
}

const char *failure_kind_name(int kind)
{
	return kind >= 0 && kind < FAILURE_NKINDS ? kind_names[kind] : "?";
}

double failure_time(const struct ctl_failures *f, int kind)
{
	switch (kind) {
	case FAILURE_JAM: return f->rudder_jam_time;
	case FAILURE_HARD_OVER: return f->hard_over_time;
	case FAILURE_ENGINE: return f->engine_loss_time;
	case FAILURE_GYRO: return f->gyro_fault_time;
	case FAILURE_HELM: return f->helm_delay > 0.0 ? f->helm_delay_time : AB_NAN;
	case FAILURE_SHAFT: return f->shaft_loss_time;
	case FAILURE_ONE_JAM: return f->one_rudder_jam_time;
	case FAILURE_RUDDER_LOSS: return f->rudder_loss_time;
	}
	return AB_NAN;
}

/* The rudder angle [rad] of a hard over to `side` (enum ctl_side) for a ship on `side_of`
 * (+1 to port of the other ship, -1 to starboard, 0 alone): toward the other ship is a
 * turn to starboard for a ship to port of it, and starboard rudder is + (docs/theory/axes.md). */
static double hard_over_angle(int side, double side_of, double max_angle)
{
	switch (side) {
	case CTL_SIDE_PORT: return -max_angle;
	case CTL_SIDE_STARBOARD: return max_angle;
	case CTL_SIDE_AWAY: return side_of < 0.0 ? max_angle : -max_angle;
	default: return side_of < 0.0 ? -max_angle : max_angle; /* toward; alone: to starboard */
	}
}

/* One of two shafts or rudders fails: the unit's bit, what its event records and says. */
static void begin_one_of_two(struct failure_state *s, const struct ctl_failures *f, int kind, const double *x,
                             double *value, char *text, size_t n)
{
	int w = which_of(kind == FAILURE_SHAFT     ? f->shaft_loss_which
	                 : kind == FAILURE_ONE_JAM ? f->one_rudder_jam_which
	                                           : f->rudder_loss_which);
	const char *one = failure_which_names[w], *other = failure_which_names[1 - w];
	if (kind == FAILURE_SHAFT) {
		s->trail = 1u << w;
		*value = x[SX_N];
		ab_format(text, n, "the %s shaft is lost (its screw trails; the %s one keeps its order)", one, other);
	} else if (kind == FAILURE_ONE_JAM) {
		s->held = 1u << w;
		s->one_hold = isfinite(f->one_rudder_jam_angle) ? f->one_rudder_jam_angle : x[SX_DELTA];
		*value = s->one_hold;
		ab_format(text, n, "the %s rudder jams at %+.1f deg (the %s one still answers)", one, s->one_hold / AB_DEG,
		          other);
	} else {
		s->gone = 1u << w;
		*value = x[SX_DELTA];
		ab_format(text, n, "the %s rudder is lost (the %s one still answers)", one, other);
	}
}

int failure_begin(struct failure_state *s, const struct ctl_failures *f, int kind, double t, const double *x,
                  double side, double max_angle, double *value, char *text, size_t n)
{
	unsigned bit = 1u << kind;
	if (s->begun & bit)
		return 0;
	s->begun |= bit;
	s->active |= bit;
	if (isnan(s->t_first))
		s->t_first = t;
	*value = AB_NAN;
	switch (kind) {
	case FAILURE_JAM:
		s->rudder_hold = f->rudder_jam_angle; /* NaN: where it is */
		*value = isfinite(f->rudder_jam_angle) ? f->rudder_jam_angle : x[SX_DELTA];
		ab_format(text, n, "the rudder jams at %+.1f deg", *value / AB_DEG);
		break;
	case FAILURE_HARD_OVER:
		s->rudder_hold = hard_over_angle(f->hard_over_side, side, max_angle);
		*value = s->rudder_hold;
		ab_format(text, n, "rudder hard over to %s (%+.0f deg, %s)", s->rudder_hold > 0 ? "starboard" : "port",
		          s->rudder_hold / AB_DEG, ctl_side_names[f->hard_over_side]);
		break;
	case FAILURE_ENGINE:
		*value = x[SX_N];
		ab_format(text, n, "the engine stops");
		break;
	case FAILURE_GYRO:
		s->gyro_psi = isnan(f->gyro_error) ? x[SX_PSI] : AB_NAN;
		s->gyro_error = isnan(f->gyro_error) ? 0.0 : f->gyro_error;
		*value = isnan(f->gyro_error) ? x[SX_PSI] : f->gyro_error;
		if (isnan(f->gyro_error))
			ab_format(text, n, "the heading reference sticks at %.1f deg", x[SX_PSI] / AB_DEG);
		else
			ab_format(text, n, "the heading reference reads %+.1f deg off", f->gyro_error / AB_DEG);
		break;
	case FAILURE_HELM:
		*value = f->helm_delay;
		ab_format(text, n, "rudder orders reach the steering gear %.0f s late", f->helm_delay);
		break;
	case FAILURE_SHAFT:
	case FAILURE_ONE_JAM:
	case FAILURE_RUDDER_LOSS: begin_one_of_two(s, f, kind, x, value, text, n); break;
	}
	return 1;
}

double failure_reaction_time(const struct failure_state *s, const struct ctl_failures *f, int k)
{
	if (k < 0 || (size_t)k >= f->nreactions || isnan(s->t_first))
		return AB_NAN;
	return s->t_first + f->reaction[k].delay;
}

/* The steering failures a crew that takes over the steering leaves behind (a jammed one of
 * two rudders too: its gear taken over by hand; a lost rudder or shaft stays lost). */
#define STEERING                                                                                                  \
	((1u << FAILURE_JAM) | (1u << FAILURE_HARD_OVER) | (1u << FAILURE_GYRO) | (1u << FAILURE_HELM) |          \
	 (1u << FAILURE_ONE_JAM))

int failure_react(struct failure_state *s, const struct ctl_failures *f, int k, double t, const double *x,
                  const double *other, double side, char *text, size_t n)
{
	(void)t;
	unsigned bit = 1u << k;
	if ((size_t)k >= f->nreactions || (s->reacted & bit))
		return 0;
	s->reacted |= bit;
	const struct ctl_reaction *r = &f->reaction[k];
	/* away from the other ship: a ship to its port turns to port (heading +, rudder -);
	 * alone, away from the side the failed rudder went to */
	double away = side != 0.0 ? side : (isfinite(s->rudder_hold) ? (s->rudder_hold > 0 ? 1.0 : -1.0)
	                                                             : (x[SX_DELTA] > 0 ? 1.0 : -1.0));
	switch (r->action) {
	case CTL_ACT_HAND_STEERING:
		s->active &= ~STEERING;
		s->rate_scale = r->rate;
		ab_format(text, n, "hand steering (the gear at %.0f %% rate)", 100.0 * r->rate);
		break;
	case CTL_ACT_COUNTER_RUDDER:
		s->active &= ~STEERING;
		s->steer = FAILURE_STEER_RUDDER;
		s->steer_value = -away * r->rudder;
		ab_format(text, n, "counter-rudder %+.0f deg", s->steer_value / AB_DEG);
		break;
	case CTL_ACT_STOP_ENGINE:
		s->active |= 1u << FAILURE_ENGINE;
		ab_format(text, n, "the engine is stopped");
		break;
	case CTL_ACT_BREAKAWAY: {
		double base = other ? other[SX_PSI] : x[SX_PSI];
		s->steer = FAILURE_STEER_HEADING;
		s->steer_value = base + away * r->offset;
		s->speed = FAILURE_SPEED_ORDERED;
		s->speed_value = hypot(x[SX_U], x[SX_V]) + r->speed;
		ab_format(text, n, "breakaway: heading %.1f deg, %.1f kn", s->steer_value / AB_DEG, s->speed_value / AB_KNOT);
		break;
	}
	case CTL_ACT_CRASH_STOP:
		s->speed = FAILURE_SPEED_ASTERN;
		ab_format(text, n, "crash stop: full astern from %.1f kn", x[SX_U] / AB_KNOT);
		break;
	case CTL_ACT_HOLD_COURSE:
		s->steer = FAILURE_STEER_HEADING;
		s->steer_value = failure_sensed_heading(s, x[SX_PSI]);
		ab_format(text, n, "holding course %.1f deg", s->steer_value / AB_DEG);
		break;
	case CTL_ACT_TURN_AWAY:
		s->steer = FAILURE_STEER_HEADING;
		s->steer_value = failure_sensed_heading(s, x[SX_PSI]) + away * r->offset;
		ab_format(text, n, "turning away to %.1f deg", s->steer_value / AB_DEG);
		break;
	default: return 0;
	}
	return 1;
}

double failure_sensed_heading(const struct failure_state *s, double psi)
{
	if (!(s->active & (1u << FAILURE_GYRO)))
		return psi;
	return isfinite(s->gyro_psi) ? s->gyro_psi : psi + s->gyro_error;
}

void failure_orders(const struct failure_state *s, const struct ctl_cfg *c, const struct ship_model *m,
                    const double *x, const double *helm, struct ship_orders *o, double *helm_cmd)
{
	/* the crew's steering: PD on an ordered heading with the autopilot's gains (by the
	 * heading the instruments give), or a rudder held; docs/theory/control.md eq. 1 */
	if (s->steer == FAILURE_STEER_HEADING) {
		o->delta = c->def.kd * x[SX_R] - c->def.kp * ctl_ssa(s->steer_value - failure_sensed_heading(s, x[SX_PSI]));
		o->psi_ref = s->steer_value;
	} else if (s->steer == FAILURE_STEER_RUDDER) {
		o->delta = s->steer_value;
		o->psi_ref = AB_NAN;
	}
	if (s->speed == FAILURE_SPEED_ORDERED) {
		/* the speed loop's feed-forward and proportional parts (its integral is the law's) */
		double scratch;
		struct ctl_def d = c->def;
		d.speed_ki = 0.0;
		o->n = ctl_speed_order(m, &d, s->speed_value, x[SX_U], 0.0, &scratch);
	} else if (s->speed == FAILURE_SPEED_ASTERN) {
		/* full astern while the ship makes headway through the water; dead in the water,
		 * the engine is stopped (docs/theory/safety.md §5) */
		o->n = 0.0;
		o->astern = x[SX_U] > 0.0;
	}
	if (helm_cmd)
		*helm_cmd = o->delta;
	if ((s->active & (1u << FAILURE_HELM)) && helm)
		o->delta = helm[FAILURE_HELM_STAGES - 1];
	if (s->active & ((1u << FAILURE_JAM) | (1u << FAILURE_HARD_OVER))) {
		if (isfinite(s->rudder_hold))
			o->delta = s->rudder_hold; /* driven there by the gear, then held */
		else
			o->rudder_jam = 1;
	}
	if (s->active & (1u << FAILURE_ENGINE))
		o->engine_off = 1;
	/* one of two: the other screw and rudder follow the orders (docs/theory/safety.md §5.1) */
	if (s->active & (1u << FAILURE_SHAFT))
		o->trail |= s->trail;
	if (s->active & (1u << FAILURE_ONE_JAM)) {
		o->held |= s->held;
		o->delta_held = s->one_hold;
	}
	if (s->active & (1u << FAILURE_RUDDER_LOSS))
		o->gone |= s->gone;
	o->rate_scale = s->rate_scale;
}

void failure_helm_rates(const struct failure_state *s, double delay, double cmd, const double *helm, double *dhelm)
{
	if (!(s->active & (1u << FAILURE_HELM)) || !(delay > 0.0)) {
		for (int k = 0; k < FAILURE_HELM_STAGES; k++)
			dhelm[k] = 0.0;
		return;
	}
	/* n first-order lags of delay/n each: mean delay `delay` (an Erlang-n transport
	 * lag; docs/theory/safety.md §5) */
	double tau = delay / FAILURE_HELM_STAGES, in = cmd;
	for (int k = 0; k < FAILURE_HELM_STAGES; k++) {
		dhelm[k] = (in - helm[k]) / tau;
		in = helm[k];
	}
}
