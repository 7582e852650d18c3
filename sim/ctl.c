/*
 * ctl.c - what the control laws share: the settings every law has, look-up by name,
 * defaults and programmatic settings, course changes, the divergence watch, the speed
 * loop, angle wrapping.
 *
 * Layer 4 (control). Must not know how the ships are integrated or hold a law's table
 * (the registry is sim/ctl_registry.c).
 */
#include "ctl.h"

#include <math.h>
#include <string.h>

const char *const ctl_los_names[] = {"seed", "lookahead", "integral", NULL};
const char *const ctl_action_names[] = {"hand_steering", "counter_rudder", "stop_engine", "breakaway",
                                        "hold_course",   "turn_away",      "crash_stop", NULL};
const char *const ctl_side_names[] = {"toward", "away", "port", "starboard", NULL};

void ctl_failures_none(struct ctl_failures *f)
{
	memset(f, 0, sizeof *f);
	f->rudder_jam_time = f->rudder_jam_angle = f->hard_over_time = f->engine_loss_time = AB_NAN;
	f->gyro_fault_time = f->gyro_error = f->helm_delay_time = AB_NAN;
	f->shaft_loss_time = f->one_rudder_jam_time = f->one_rudder_jam_angle = f->rudder_loss_time = AB_NAN;
	f->helm_delay = 0.0;
}

#define CD struct ctl_def
const struct ctl_param ctl_common_params[] = {
	CTL_PARAM_QTY(CD, "kp", kp, CTL_DIM_NONE, 0, 1.0, 0.0, 100.0, "rudder per heading error"),
	CTL_PARAM_QTY(CD, "kd", kd, CTL_DIM_TIME, 0, 10.0, 0.0, 1000.0, "rudder per yaw rate"),
	CTL_PARAM_QTY(CD, "speed", speed, CTL_DIM_SPEED, CTL_P_NAN_DEFAULT, AB_NAN, 0.0, 30.0,
	              "ordered speed, held on rpm (default: the initial speed)"),
	CTL_PARAM_QTY(CD, "speed_kp", speed_kp, CTL_DIM_PER_SPEED, 0, 0.3, 0.0, 100.0,
	              "speed loop: shaft order per speed error, as a fraction of max rpm per m/s"),
	CTL_PARAM_QTY(CD, "speed_ki", speed_ki, CTL_DIM_PER_LENGTH, 0, 0.005, 0.0, 10.0,
	              "speed loop: integral gain, fraction of max rpm per m of accumulated speed error"),
};
#undef CD
const size_t ctl_common_nparams = sizeof ctl_common_params / sizeof ctl_common_params[0];

const struct ctl_law *ctl_law_find(const char *name)
{
	for (int i = 0; ctl_laws[i]; i++)
		if (strcmp(ctl_laws[i]->name, name) == 0)
			return ctl_laws[i];
	return NULL;
}

/* The default values of a table of settings into the struct at base. */
static void params_defaults(const struct ctl_param *p, size_t n, void *base)
{
	for (size_t i = 0; i < n; i++) {
		unsigned char *at = (unsigned char *)base + p[i].offset;
		if (p[i].type == CTL_P_ENUM)
			*(int *)(void *)at = (int)p[i].def;
		else
			*(double *)(void *)at = (p[i].flags & CTL_P_NAN_DEFAULT) ? AB_NAN : p[i].def;
	}
}

void ctl_def_init(struct ctl_def *d, const struct ctl_law *law)
{
	memset(d, 0, sizeof *d);
	ab_strlcpy(d->law, law->name, sizeof d->law);
	params_defaults(ctl_common_params, ctl_common_nparams, d);
	params_defaults(law->params, law->nparams, d->settings);
}

ab_status ctl_param_set(struct ctl_def *d, const struct ctl_law *law, const char *key, double value, ab_error *err)
{
	for (size_t i = 0; i < law->nparams; i++) {
		const struct ctl_param *p = &law->params[i];
		if (strcmp(p->key, key) != 0)
			continue;
		if (p->type == CTL_P_QTY && p->min < p->max && !(value >= p->min && value <= p->max))
			return ab_fail(err, AB_EUSAGE, "%s.%s: %g is outside [%g, %g]", law->name, key, value, p->min, p->max);
		unsigned char *at = d->settings + p->offset;
		if (p->type == CTL_P_ENUM)
			*(int *)(void *)at = (int)value;
		else
			*(double *)(void *)at = value;
		return AB_OK;
	}
	return ab_fail(err, AB_EUSAGE, "the law `%s` has no setting `%s`", law->name, key);
}

double ctl_heading_change(double psi0, double psi)
{
	return psi0 - psi;
}

double ctl_ssa(double a)
{
	double r = fmod(a + AB_PI, 2.0 * AB_PI);
	if (r < 0.0)
		r += 2.0 * AB_PI;
	return r - AB_PI;
}

double ctl_speed_order(const struct ship_model *m, const struct ctl_def *d, double u_ref, double u, double integ,
                       double *dinteg)
{
	double e = u_ref - u;
	double n = ship_steady_rpm(m, u_ref) + m->n_max * (d->speed_kp * e + d->speed_ki * integ);
	double sat = n > m->n_max ? m->n_max : (n < 0.0 ? 0.0 : n);
	const double t_track = 10.0; /* [s] */
	*dinteg = d->speed_ki > 0.0 ? e - (n - sat) / (m->n_max * d->speed_ki * t_track) : 0.0;
	return sat;
}

double ctl_speed_ref(const struct ctl_cfg *c)
{
	return isfinite(c->def.speed) ? c->def.speed : c->u0;
}

double ctl_divergence_root(double psi_d, double psi)
{
	return CTL_DIVERGENCE - fabs(ctl_ssa(psi_d - psi));
}

int ctl_divergence_note(struct ctl_course *k, double t, double psi_d, double psi, int dir, struct ctl_note *note)
{
	if (dir > 0 || k->diverged)
		return 0; /* recorded once, when the error first grows past the limit */
	k->diverged = 1;
	k->t_diverged = t;
	ab_format(note->kind, sizeof note->kind, "divergence");
	note->value = ctl_ssa(psi_d - psi);
	ab_format(note->text, sizeof note->text, "heading error beyond %.0f deg (the autopilot has lost the ship)",
	          CTL_DIVERGENCE / AB_DEG);
	return CTL_ROOT_NOTE;
}

double ctl_leg_root(const struct ctl_def *d, const struct ctl_course *k, double t)
{
	return k->leg >= 0 && (size_t)k->leg < d->nlegs ? t - d->leg_time[k->leg] : 1.0;
}

double ctl_leg_course(const struct ctl_def *d, const struct ctl_course *k, double t)
{
	double to = d->leg_course[k->leg - 1];
	if (!(d->leg_rate > 0.0))
		return to;
	/* ramp from the old course at leg_rate; docs/theory/control.md §4 */
	double step = to - k->leg_from, swing = d->leg_rate * (t - k->leg_t);
	return fabs(step) <= swing ? to : k->leg_from + copysign(swing, step);
}

double ctl_leg_course_rate(const struct ctl_def *d, const struct ctl_course *k, double t)
{
	if (k->leg <= 0 || !(d->leg_rate > 0.0))
		return 0.0;
	/* the ramp's slope while it swings, 0 once the new course is reached */
	double step = d->leg_course[k->leg - 1] - k->leg_from;
	return fabs(step) > d->leg_rate * (t - k->leg_t) ? copysign(d->leg_rate, step) : 0.0;
}

int ctl_leg_note(const struct ctl_cfg *c, const struct ctl_view *v, struct ctl_course *k, int dir,
                 double course_now, struct ctl_note *note)
{
	if (dir < 0 || k->leg < 0 || (size_t)k->leg >= c->def.nlegs)
		return 0;
	const double *x = v->x[c->self];
	k->leg_from = course_now;
	k->leg_t = v->t;
	k->leg_x = x[SX_X];
	k->leg_y = x[SX_Y];
	k->leg_u = hypot(x[SX_U], x[SX_V]);
	double to = c->def.leg_course[k->leg];
	k->leg++;
	k->diverged = 0; /* a new course: the divergence watch starts again */
	ab_format(note->kind, sizeof note->kind, "course_change");
	note->value = to;
	ab_format(note->text, sizeof note->text, "course change %d: new course %.1f deg", k->leg, to / AB_DEG);
	return CTL_ROOT_NOTE | CTL_ROOT_SWITCH;
}
