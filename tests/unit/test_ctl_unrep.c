/*
 * test_ctl_unrep.c - the joint UNREP controller (sim/ctl_unrep.c, docs/theory/control.md
 * §5) on two slender-body MARINERs set up as scenarios/library/unrep-calm.yaml: the
 * phases approach -> slowing -> station -> disengaging -> breakaway come in order at
 * their triggers (the separation error at the slowing distance and at 5 m, the
 * disengagement time, the relative speed at the breakaway speed); the slowing follows
 * the PERS law to within what the speed loop lags; a start inside the slowing distance
 * or at the station begins there; the acceleration laws (the seed's eq. 4 and the smooth
 * quintic) raise the speed monotonically to the cap, the smooth one more smoothly, and
 * the speed overshoots the cap only by what the speed loop explains.
 *
 * The speed loop's lag is judged with its linear model: surge M du/dt = T_n dn - R_u du
 * with the feed-forward n_ff(u_ref) and PI on e = u_ref - u gives M I'' + c I' + K_i I =
 * M du_ref/dt for I = integral of e, K_i = T_n n_max speed_ki, c = R_u + T_n n_max speed_kp.
 * A change da in the rate of the ordered speed then leaves a transient speed error of at
 * most da sqrt(M/K_i) exp(-zeta acos(zeta)/sqrt(1 - zeta^2)), zeta = c/(2 sqrt(K_i M)):
 * the peak of I' for I'' + 2 zeta w I' + w^2 I = 0, I(0) = M da/K_i, I'(0) = 0.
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
#include "sim/ctl.h"
#include "sim/hf.h"
#include "sim/ship.h"
#include "sim/trace.h"
#include "sim/world.h"
#include "tests/testutil.h"

#define KN AB_KNOT
#define SPEED_KP 0.3   /* [s/m] the scenario loader's defaults (scenarios/scenario.c) */
#define SPEED_KI 0.005 /* [1/m] */

static void ship_cfg(struct world_ship_cfg *w, const struct ship_def *sd, const struct ctl_law *law, double x0,
                     double y0, double u0)
{
	memset(w, 0, sizeof *w);
	w->def = *sd;
	w->x0 = x0;
	w->y0 = y0;
	w->u0 = u0;
	w->law = law;
	struct ctl_def *d = &w->ctl.def;
	int unrep = law == &ctl_unrep_law;
	ctl_def_init(d, law);
	/* the gains of scenarios/library/unrep-calm.yaml: A kd 150 s, lookahead 300 m, kv
	 * 2 s/m; the guide kd 100 s on its default law (integral LOS, 400 m) */
	d->kp = 4.0;
	d->kd = unrep ? 150.0 : 100.0;
	tu_set(w, "los", CTL_LOS_INTEGRAL);
	tu_set(w, "lookahead", unrep ? 300.0 : 400.0);
	tu_set(w, "kappa", 0.5);
	if (unrep)
		tu_set(w, "kv", 2.0);
	d->speed_kp = SPEED_KP;
	d->speed_ki = SPEED_KI;
	ctl_failures_none(&w->fail);
}

/* scenarios/library/unrep-calm.yaml: A (approach, 10 kn) starts at xa, 0; B (guide,
 * integral LOS, 8 kn) at 800 m, 63.14 m to starboard (40 m hull to hull). */
static struct world_config *unrep_calm(const struct ship_def *sd, double xa, double ua, double t_end)
{
	struct world_config *cfg = calloc(1, sizeof *cfg);
	cfg->nships = 2;
	cfg->t_end = t_end;
	cfg->dt_out = 1.0;
	cfg->trim = 1;
	cfg->interaction = 1;
	cfg->depth = AB_NAN;
	cfg->stop_at_contact = 1;
	ship_cfg(&cfg->ship[0], sd, &ctl_unrep_law, xa, 0.0, ua);
	ship_cfg(&cfg->ship[1], sd, &ctl_los_law, 800.0, -63.14, 8 * KN);
	struct ctl_unrep *u = &cfg->ship[0].ctl.unrep;
	u->clearance = 40.0;
	u->station = 0.0;
	u->decel_distance = 200.0;
	u->decel_speed = 2 * KN;
	u->disengage_time = 3300.0;
	u->end_time = 4000.0;
	u->delta_u = 4 * KN;
	u->cap = 1.4;
	u->accel_law = CTL_ACCEL_SEED;
	u->breakaway_speed = 1.6 * KN;
	u->breakaway_offset = 10 * AB_DEG;
	return cfg;
}

/* The law's separation error: along the guide's heading, + while A is astern, less the
 * station (0 here). */
static double sep_error(const double *a, const double *g)
{
	return (g[SX_X] - a[SX_X]) * cos(g[SX_PSI]) + (g[SX_Y] - a[SX_Y]) * sin(g[SX_PSI]);
}

static double speed(const double *x)
{
	return hypot(x[SX_U], x[SX_V]);
}

/* The guide's state at time t, linear between the 1 s samples. Its accelerations are
 * of order 1e-4 m/s^2 (speed changes of 1e-3 kn over tens of seconds), so the error is
 * |x''| dt^2/8 ~ 1e-5 m in position and 1e-5 m/s in speed. */
static void guide_at(const trace *tr, double t, double *g)
{
	const struct world_sample *s = trace_samples(tr);
	size_t n = trace_nsamples(tr), i = 0;
	while (i + 2 < n && s[i + 1].t <= t)
		i++;
	double w = (t - s[i].t) / (s[i + 1].t - s[i].t);
	for (int k = 0; k < SHIP_NX; k++)
		g[k] = (1 - w) * s[i].s[1].x[k] + w * s[i + 1].s[1].x[k];
}

/* The phase events of ship 0, in order (at most 8). */
static size_t phases(const trace *tr, const struct world_event **out)
{
	const struct world_event *ev = trace_events(tr);
	size_t m = 0;
	for (size_t k = 0; k < trace_nevents(tr) && m < 8; k++)
		if (!strcmp(ev[k].kind, "phase")) {
			assert_int_equal(ev[k].ship, 0);
			out[m++] = &ev[k];
		}
	return m;
}

/* The speed loop's largest transient error per unit change of the ordered speed's rate
 * [s], at forward speed u (the model in the file's header). */
static double loop_lag(const struct ship_def *sd, double u)
{
	struct ship_model *m = calloc(1, sizeof *m);
	ab_error e;
	if (ship_model_init(m, sd, &e))
		fail_msg("%s", e.msg);
	struct hf_drive d;
	hf_drive_init(&d, sd);
	double M = 1.0 / m->minv[0][0];
	double n = ship_steady_rpm(m, u), h = 1e-4;
	double tn = (1 - d.t) * (hf_drive_thrust(&d, u, n + h, NULL) - hf_drive_thrust(&d, u, n - h, NULL)) / (2 * h);
	double ru = (resist_total(&d.res, u + h) - resist_total(&d.res, u - h)) / (2 * h);
	double ki = tn * m->n_max * SPEED_KI, c = ru + tn * m->n_max * SPEED_KP;
	double zeta = c / (2 * sqrt(ki * M));
	free(m);
	assert_true(zeta > 0 && zeta < 1);
	return sqrt(M / ki) * exp(-zeta * acos(zeta) / sqrt(1 - zeta * zeta));
}

static void test_phase_names(void **state)
{
	(void)state;
	const char *want[] = {"approach", "slowing", "station", "disengaging", "breakaway"};
	for (int p = 0; p < 5; p++)
		assert_string_equal(ctl_unrep_phase_name(p), want[p]);
	assert_string_equal(ctl_unrep_phase_name(-1), "?");
	assert_string_equal(ctl_unrep_phase_name(5), "?");
}

static void test_phases_in_order(void **state)
{
	(void)state;
	struct ship_def *sd = tu_mariner("slender_body");
	struct world_config *cfg = unrep_calm(sd, 0.0, 10 * KN, 4000.0);
	const struct ctl_unrep *u = &cfg->ship[0].ctl.unrep;
	trace *tr = tu_world_run(cfg, NULL, NULL);
	const struct world_event *ph[8];
	size_t m = phases(tr, ph);
	/* approach is where it starts (no event); then one event per phase, in order */
	assert_int_equal(m, 4);
	for (size_t k = 0; k < m; k++) {
		assert_int_equal((int)ph[k]->value, (int)k + 1);
		assert_non_null(strstr(ph[k]->text, ctl_unrep_phase_name((int)k + 1)));
		if (k > 0)
			assert_true(ph[k]->t > ph[k - 1]->t);
	}
	double g[SHIP_NX];
	/* slowing where the separation error falls through decel_distance, station where it
	 * falls through 5 m: the event's state of A against the guide interpolated to the
	 * event's time (1e-3 m: a hundred times the interpolation's 1e-5 m; the root itself
	 * is located to ~1e-10 s, 1e-10 m at these closing speeds) */
	guide_at(tr, ph[0]->t, g);
	double e1 = sep_error(ph[0]->x, g);
	if (fabs(e1 - u->decel_distance) > 1e-3)
		fail_msg("slowing at a separation error of %.6f m", e1);
	assert_non_null(strstr(ph[0]->text, "separation 200.0 m"));
	guide_at(tr, ph[1]->t, g);
	double e2 = sep_error(ph[1]->x, g);
	if (fabs(e2 - 5.0) > 1e-3)
		fail_msg("station at a separation error of %.6f m", e2);
	/* disengaging at t_des, a time root (CVODES places it to its root tolerance, ~1e-10 s
	 * here; 1e-6 s) */
	tu_assert_near(ph[2]->t, u->disengage_time, 1e-6);
	/* breakaway when A's speed over the guide's reaches breakaway_speed (1e-4 m/s: the
	 * guide's speed interpolated to 1e-5 m/s, A's taken from the event) */
	guide_at(tr, ph[3]->t, g);
	double rel = speed(ph[3]->x) - speed(g);
	if (fabs(rel - u->breakaway_speed) > 1e-4)
		fail_msg("breakaway at a relative speed of %.6f m/s, want %.6f", rel, u->breakaway_speed);
	/* and A is then ahead of the guide (a negative separation error) */
	assert_true(sep_error(ph[3]->x, g) < 0.0);
	trace_destroy(tr);
	free(cfg);
	free(sd);
}

static void test_pers_law(void **state)
{
	(void)state;
	/* PERS = d0/du0^2 with the seed's 200 m and 2 kn: 188.9 s^2/m (the doc's 189). The
	 * relative speed sqrt(e/PERS) then falls at the constant rate du0^2/(2 d0) =
	 * 0.00265 m/s^2 and would reach zero 2 d0/du0 = 389 s after the slowing began (the
	 * doc's "about 390 s"); arithmetic on the figures, to 1e-12 of them */
	const double d0 = 200.0, du0 = 2 * KN, pers = d0 / (du0 * du0);
	tu_assert_near(pers, 188.9, 0.05);
	tu_assert_near(1.0 / (2 * pers), 0.002647, 5e-7);
	tu_assert_near(2 * d0 / du0, 2 * sqrt(pers * d0), 1e-12 * 389);
	tu_assert_near(2 * d0 / du0, 388.8, 0.05);

	struct ship_def *sd = tu_mariner("slender_body");
	struct world_config *cfg = unrep_calm(sd, 0.0, 10 * KN, 1200.0);
	trace *tr = tu_world_run(cfg, NULL, NULL);
	const struct world_event *ph[8];
	assert_true(phases(tr, ph) >= 2);
	double t1 = ph[0]->t, t2 = ph[1]->t;
	const struct world_sample *s = trace_samples(tr);
	size_t n = trace_nsamples(tr);
	/* the approach ran at 10 kn against the guide's 8 kn: exactly du0, so the order is
	 * continuous at the switch, and its rate changes from 0 to -du0^2/(2 d0) there: by the
	 * speed loop's model the achieved relative speed lags the order by at most that
	 * times loop_lag at the slowing speeds (9-10 kn); 25 % over it for the shaft's 5 s
	 * lag, which the model leaves out */
	double bound = 1.25 * loop_lag(sd, 9 * KN) / (2 * pers);
	double worst = 0.0, last = 0.0;
	size_t i_last = 0;
	for (size_t i = 0; i < n; i++) {
		if (s[i].t <= t1 || s[i].t >= t2)
			continue;
		const double *a = s[i].s[0].x, *g = s[i].s[1].x;
		double e = sep_error(a, g);
		double des = sqrt(e / pers), got = a[SX_U] - speed(g);
		worst = fmax(worst, fabs(got - des));
		last = fabs(got - des);
		i_last = i;
	}
	if (worst > bound)
		fail_msg("relative speed off the PERS order by %.4f m/s, bound %.4f", worst, bound);
	/* the loop is type 2 (PI on a plant that integrates force): it follows a constant-rate
	 * order without a standing error, so the lag has died down by the station (its
	 * decay, c/(2M) = 1/(77 s), takes it to e^(-317/77) = 2 % over the 317 s; a quarter
	 * of the bound allowed) */
	assert_true(last < 0.25 * bound);
	/* there the relative speed falls at the constant rate: the order's rate is
	 * -(1/(2 PERS)) w_actual/w_ordered (de/dt = -w_actual), the two within 2 % in the
	 * last 150 s (the lag above against the order's 0.16-0.56 m/s); 5 % for that and the
	 * lag's own drift (least squares over the window) */
	double st = 0, sv = 0, stt = 0, stv = 0, k = 0;
	for (size_t i = i_last - 150; i <= i_last; i++) {
		double t = s[i].t, v = s[i].s[0].x[SX_U] - speed(s[i].s[1].x);
		st += t;
		sv += v;
		stt += t * t;
		stv += t * v;
		k++;
	}
	double slope = (k * stv - st * sv) / (k * stt - st * st);
	if (fabs(-slope * 2 * pers - 1) > 0.05)
		fail_msg("relative speed falls at %.6f m/s^2, PERS law %.6f", -slope, 1 / (2 * pers));
	/* and the time from 200 m to 5 m is the ideal 2 sqrt(PERS) (sqrt(200) - sqrt(5)) =
	 * 327 s, less what running ahead of the order by up to `worst` saves: d sqrt(e)/dt =
	 * -1/(2 sqrt(PERS)) - delta/(2 sqrt(e)), so at most worst 2 PERS ln(sqrt(200/5)) */
	double ideal = 2 * sqrt(pers) * (sqrt(d0) - sqrt(5.0)), saved = worst * 2 * pers * log(sqrt(d0 / 5.0));
	if (fabs(t2 - t1 - ideal) > saved)
		fail_msg("slowing took %.1f s, ideal %.1f s +- %.1f", t2 - t1, ideal, saved);
	trace_destroy(tr);
	free(cfg);
	free(sd);
}

static void test_start_inside(void **state)
{
	(void)state;
	struct ship_def *sd = tu_mariner("slender_body");
	/* 100 m astern of the guide, inside the 200 m slowing distance: it starts in the
	 * slowing phase, so there is no slowing event, the first is the station; and its first
	 * order is already below the shaft speed of its own 10 kn (the PERS order there is
	 * 8 kn + sqrt(100/PERS) = 9.4 kn) */
	struct world_config *cfg = unrep_calm(sd, 700.0, 10 * KN, 1200.0);
	trace *tr = tu_world_run(cfg, NULL, NULL);
	const struct world_event *ph[8];
	size_t m = phases(tr, ph);
	assert_true(m >= 1);
	assert_int_equal((int)ph[0]->value, 2);
	const struct world_sample *s = trace_samples(tr);
	struct ship_model *mdl = calloc(1, sizeof *mdl);
	ab_error e;
	assert_int_equal(ship_model_init(mdl, sd, &e), AB_OK);
	assert_true(s[0].s[0].o.n < ship_steady_rpm(mdl, 10 * KN));
	trace_destroy(tr);
	free(cfg);
	/* abeam at the start (separation error 0): it starts on station; the first event is
	 * the disengagement */
	cfg = unrep_calm(sd, 800.0, 8 * KN, 3400.0);
	tr = tu_world_run(cfg, NULL, NULL);
	m = phases(tr, ph);
	assert_int_equal(m, 1);
	assert_int_equal((int)ph[0]->value, 3);
	trace_destroy(tr);
	free(cfg);
	free(mdl);
	free(sd);
}

struct accel_run {
	double u0;        /* [m/s] the guide's speed at t_des */
	double t_cap;     /* [s] when the uncapped law reaches cap u0 */
	double peak;      /* [m/s] highest speed of A after t_des */
	double d2;        /* [m/s] largest |second difference| of A's speed after t_des */
	double u_end;     /* [m/s] A's speed at the end */
	int monotonic;    /* A's speed rose at every sample from t_des to t_cap */
};

static struct accel_run accel(const struct ship_def *sd, int law)
{
	/* to 5000 s, a 1000 s after the law's end, so that the speed settles */
	struct world_config *cfg = unrep_calm(sd, 0.0, 10 * KN, 5000.0);
	struct ctl_unrep *un = &cfg->ship[0].ctl.unrep;
	un->accel_law = law;
	trace *tr = tu_world_run(cfg, NULL, NULL);
	const struct world_sample *s = trace_samples(tr);
	size_t n = trace_nsamples(tr), i0 = (size_t)un->disengage_time;
	assert_true(s[i0].t == un->disengage_time);
	struct accel_run r;
	r.u0 = speed(s[i0].s[1].x);
	/* tau^3 = (cap - 1) u0/dU for the seed, the quintic equal to it for the smooth one */
	double q = (un->cap - 1) * r.u0 / un->delta_u, tau = cbrt(q);
	if (law == CTL_ACCEL_SMOOTH) {
		double lo = 0, hi = 1;
		for (int it = 0; it < 60; it++) {
			tau = 0.5 * (lo + hi);
			if (tau * tau * tau * (10 + tau * (-15 + 6 * tau)) < q)
				lo = tau;
			else
				hi = tau;
		}
	}
	r.t_cap = un->disengage_time + tau * (un->end_time - un->disengage_time);
	r.peak = r.d2 = 0.0;
	r.monotonic = 1;
	for (size_t i = i0; i < n; i++) {
		double ua = s[i].s[0].x[SX_U];
		r.peak = fmax(r.peak, ua);
		if (i > i0 && s[i].t <= r.t_cap && ua <= s[i - 1].s[0].x[SX_U])
			r.monotonic = 0;
		if (i > i0 && i + 1 < n)
			r.d2 = fmax(r.d2, fabs(s[i + 1].s[0].x[SX_U] - 2 * ua + s[i - 1].s[0].x[SX_U]));
	}
	r.u_end = s[n - 1].s[0].x[SX_U];
	trace_destroy(tr);
	free(cfg);
	return r;
}

static void test_acceleration_laws(void **state)
{
	(void)state;
	struct ship_def *sd = tu_mariner("slender_body");
	const double cap = 1.4, du = 4 * KN, span = 700.0;
	struct accel_run seed = accel(sd, CTL_ACCEL_SEED), smooth = accel(sd, CTL_ACCEL_SMOOTH);
	/* the speed rises at every sample until the law reaches its cap */
	assert_true(seed.monotonic && smooth.monotonic);
	/* settled at the end on the cap: the seed's min(u0 + dU tau^3, cap u0) = cap u0; the
	 * smooth minimum m - k log(exp((m - s)/k) + exp((m - cap u0)/k)), k = 0.1 m/s, at
	 * tau = 1, a little (1.6 mm/s here) under it. 1e-5 m/s: 1000 s after the law ended
	 * the PI loop's transient (decay c/(2M) = 1/(62 s) at this speed) has fallen to e^-16
	 * of its ~0.1 m/s, and
	 * the integration's rtol 1e-7 is 6e-7 m/s of this speed: ten times both */
	double cu0 = cap * seed.u0, s1 = seed.u0 + du, k = 0.1;
	double smooth_cap = cu0 - k * log(exp((cu0 - s1) / k) + 1.0);
	if (fabs(seed.u_end - cu0) > 1e-5)
		fail_msg("seed law settles at %.5f m/s, cap %.5f", seed.u_end, cu0);
	if (fabs(smooth.u_end - smooth_cap) > 1e-5)
		fail_msg("smooth law settles at %.5f m/s, smooth cap %.5f", smooth.u_end, smooth_cap);
	assert_true(smooth_cap < cu0 - 1e-3 && smooth.u_end < seed.u_end - 1e-3);
	/* The laws' speed never exceeds the cap; the ship's does, by the speed loop's
	 * overshoot where the order stops rising: at most the order's rate there times
	 * loop_lag at the cap speed (25 % over it for the unmodelled shaft lag). The seed's
	 * rate at the cap is 3 dU tau_c^2/span; the smooth law bends into its cap over
	 * k = 0.1 m/s, so its overshoot is below that of its rate at t_cap. */
	double lag = 1.25 * loop_lag(sd, cu0);
	double tc = (seed.t_cap - 3300.0) / span, rate_seed = 3 * du * tc * tc / span;
	double over_seed = seed.peak - cu0, over_smooth = smooth.peak - cu0;
	if (over_seed > rate_seed * lag)
		fail_msg("seed law: %.4f m/s over the cap, the speed loop explains %.4f", over_seed, rate_seed * lag);
	double ts = (smooth.t_cap - 3300.0) / span;
	double rate_smooth = du * 30 * ts * ts * (1 - ts) * (1 - ts) / span;
	if (over_smooth > rate_smooth * lag)
		fail_msg("smooth law: %.4f m/s over the cap, the speed loop explains %.4f", over_smooth, rate_smooth * lag);
	/* the smooth law is smoother: a smaller largest second difference of the speed, and
	 * a smaller overshoot */
	if (!(smooth.d2 < seed.d2))
		fail_msg("second difference: smooth %.3g, seed %.3g m/s", smooth.d2, seed.d2);
	assert_true(over_smooth < over_seed);
	free(sd);
}

static void test_end_time_default(void **state)
{
	(void)state;
	/* ctl.h: end_time NaN means the run's duration; the same run as with it given */
	struct ship_def *sd = tu_mariner("slender_body");
	struct world_config *a = unrep_calm(sd, 0.0, 10 * KN, 4000.0), *b = unrep_calm(sd, 0.0, 10 * KN, 4000.0);
	b->ship[0].ctl.unrep.end_time = AB_NAN;
	trace *ta = tu_world_run(a, NULL, NULL), *tb = tu_world_run(b, NULL, NULL);
	size_t n = trace_nsamples(ta);
	assert_int_equal(n, trace_nsamples(tb));
	const struct world_sample *sa = trace_samples(ta), *sb = trace_samples(tb);
	for (size_t i = 0; i < n; i++)
		if (sa[i].s[0].x[SX_U] != sb[i].s[0].x[SX_U])
			fail_msg("at %.0f s: %.4f kn with end_time NaN, %.4f kn with end_time = the duration",
			         sa[i].t, sb[i].s[0].x[SX_U] / KN, sa[i].s[0].x[SX_U] / KN);
	/* bit for bit: the default is the same number, not an approximation of it */
	assert_memory_equal(sa, sb, n * sizeof(struct world_sample));
	trace_destroy(ta);
	trace_destroy(tb);
	free(a);
	free(b);
	free(sd);
}

/* An unreachable station: the guide steams faster than the approach ship's ordered
 * speed, so the separation error only grows. The law stays in its approach phase, the
 * run completes (no failure, no event), and the gap opens at the speed difference. */
static void test_unreachable_station(void **state)
{
	(void)state;
	struct ship_def *sd = tu_mariner("slender_body");
	struct world_config *cfg = unrep_calm(sd, 0.0, 10 * KN, 1200.0);
	cfg->ship[1].u0 = 12 * KN;
	/* a disengaging time inside the run: with no station there is nothing to disengage
	 * from, so no phase event fires, and the time is noted once */
	cfg->ship[0].ctl.unrep.disengage_time = 600.0;
	trace *tr = tu_world_run(cfg, NULL, NULL);
	int noted = 0;
	for (size_t i = 0; i < trace_nevents(tr); i++) {
		const struct world_event *e = &trace_events(tr)[i];
		assert_string_not_equal(e->kind, "phase");
		if (!strcmp(e->kind, "no_station")) {
			noted++;
			tu_assert_near(e->t, 600.0, 1e-6); /* 1e-6 s: the root's location */
			assert_non_null(strstr(e->text, "disengaging time reached before station (still approach"));
		}
	}
	assert_int_equal(noted, 1);
	const struct world_sample *s = trace_samples(tr), *last = &s[trace_nsamples(tr) - 1];
	assert_true(last->t == 1200.0);
	double opened = sep_error(last->s[0].x, last->s[1].x) - sep_error(s[0].s[0].x, s[0].s[1].x);
	/* 2 kn for 1200 s is 1235 m; the ships keep their speeds to 2 % (the guide's LOS and
	 * the approach ship's speed loop both hold them) */
	tu_assert_near(opened, 2 * KN * 1200.0, 0.02 * 2 * KN * 1200.0);
	trace_destroy(tr);
	free(cfg);
	free(sd);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_phase_names),
		cmocka_unit_test(test_phases_in_order),
		cmocka_unit_test(test_pers_law),
		cmocka_unit_test(test_start_inside),
		cmocka_unit_test(test_acceleration_laws),
		cmocka_unit_test(test_end_time_default),
		cmocka_unit_test(test_unreachable_station),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
