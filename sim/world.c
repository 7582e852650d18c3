/*
 * world.c - ships, laws and events integrated together by CVODES.
 *
 * Layer 5 (world). The state vector is the ships' states (SHIP_NX each) followed by the
 * laws' own states. Root functions: each law's, then each ship's failure times. At a
 * root the laws change their discrete state and CVODES is restarted there, because the
 * right-hand side jumps. BDF with Newton iteration and a dense difference-quotient
 * Jacobian (docs/theory/integration.md gives the reasons and the tolerances).
 * Must not read files or print; CVODES's own messages are captured into the error.
 */
#include "world.h"

#include <cvodes/cvodes.h>

#include "ab_alloc.h"
#include "failure.h"
#include "rudder.h"
#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#define WORLD_MAX_STEPS 20000 /* [-] steps between two samples before the run is given up */
#define SAT_ENTER 1e-6 /* [-] share of a limit inside which an order starts to count as saturated */
#define SAT_LEAVE 1e-4 /* [-] share of a limit inside which it stops (hysteresis, see saturation_roots) */
#define NFAIL_G (FAILURE_NKINDS + CTL_MAX_REACTIONS) /* failure and reaction roots of a ship */
#define MAX_G (WORLD_MAX_SHIPS * (CTL_MAX_G + NFAIL_G + 3) + 1) /* laws, failures, saturations; contact */

struct world {
	struct world_config cfg;
	int n;                                  /* ships */
	struct ship_model model[WORLD_MAX_SHIPS];
	_Alignas(double) unsigned char mem[WORLD_MAX_SHIPS][CTL_MEM_BYTES]; /* each law's memory */
	struct failure_state fs[WORLD_MAX_SHIPS]; /* what has failed, what the crew did */
	double trim_v[WORLD_MAX_SHIPS], trim_delta[WORLD_MAX_SHIPS], trim_n[WORLD_MAX_SHIPS];
	struct contact_hull hull[WORLD_MAX_SHIPS]; /* convex outlines for clearance */
	struct contact_warm warm;               /* supports of the last clearance query */
	nt_table *own_table;                    /* the interaction table when built here */
	const nt_table *table;                  /* the one in use (own or borrowed), NULL: none */
	wload *own_wave[WORLD_MAX_SHIPS];       /* the wave-load tables built here */
	const wload *wave[WORLD_MAX_SHIPS];     /* the ones in use (own or borrowed), NULL: none */
	int gcontact;                           /* index of the contact root, -1 without */
	int contact;                            /* a contact happened (and the run stops if asked) */
	int coff[WORLD_MAX_SHIPS];              /* offset of each law's states */
	int hoff[WORLD_MAX_SHIPS];              /* offset of each ship's delayed-helm states, -1 without */
	int goff[WORLD_MAX_SHIPS];              /* offset of each law's roots */
	int gfail[WORLD_MAX_SHIPS];             /* offset of each ship's failure roots, then its reactions' */
	int gsat[WORLD_MAX_SHIPS];              /* offset of each ship's three saturation roots */
	int sat[WORLD_MAX_SHIPS][3];            /* [-] 1 while that limit is reached (as last reported) */
	int nx, ng;
	SUNContext sun;
	void *cv;
	N_Vector y, atol;
	N_Vector yret;                          /* CVODES's last return: the state at t_ret */
	N_Vector yk;                            /* a sample's state, interpolated within the last step */
	SUNMatrix A;
	SUNLinearSolver ls;
	double t;                               /* [s] time reached: the state is w->y there */
	double t_ret;                           /* [s] time of CVODES's last return (>= t; NaN: none held) */
	int ret;                                /* what that return was (CV_SUCCESS, CV_ROOT_RETURN, ...), held
	                                           until the world reaches it */
	long k_next;                            /* [-] index of the next sample (at k dt_out) */
	long nrhs;
	int nsteps_gap;                         /* steps since the last sample */
	int started;                            /* the starting sample has been recorded */
	int done;                               /* stopped (contact as asked, or a failure): no further advance */
	int restored;                           /* restored from a snapshot */
	char cv_msg[256];                       /* last message of CVODES */
	struct world_sens sens;                 /* forward sensitivities (sens.n = 0: none) */
	N_Vector *ys;                           /* [SI per parameter unit] dy/dp_j at the time reached */
	N_Vector *ysret;                        /* the same at t_ret */
	N_Vector *ysk;                          /* the same at a sample interpolated within the last step */
	const struct world_recorder *user;      /* the recorder of the advance in progress (sensitivities) */
	int nsv;                                /* [-] vectors in each of ys, ysret, ysk */
};

static void make_view(const world *w, double t, const double *y, struct ctl_view *v)
{
	v->t = t;
	v->nships = w->n;
	for (int i = 0; i < WORLD_MAX_SHIPS; i++) {
		v->x[i] = i < w->n ? y + i * SHIP_NX : NULL;
		v->model[i] = i < w->n ? &w->model[i] : NULL;
	}
}

/* The orders of ship i after its law, its failures and its crew's reactions; the law
 * sees the heading the ship's instruments give (a failed gyro). *helm_cmd (may be NULL):
 * the rudder order entering the delayed helm. */
static void ship_orders_at(const world *w, int i, const struct ctl_view *v, const double *y, struct ship_orders *o,
                           double *dxc, double *helm_cmd)
{
	const struct world_ship_cfg *sc = &w->cfg.ship[i];
	const struct failure_state *fs = &w->fs[i];
	const double *x = y + i * SHIP_NX;
	memset(o, 0, sizeof *o);
	o->psi_ref = AB_NAN; /* a law without a heading reference leaves it so */
	double scratch[CTL_MAX_X];
	struct ctl_view sensed = *v;
	double xs[SHIP_NX];
	if (fs->active & (1u << FAILURE_GYRO)) {
		memcpy(xs, x, sizeof xs);
		xs[SX_PSI] = failure_sensed_heading(fs, x[SX_PSI]);
		sensed.x[i] = xs;
	}
	sc->law->orders(&sc->ctl, &sensed, y + w->coff[i], w->mem[i], o, dxc ? dxc : scratch);
	failure_orders(fs, &sc->ctl, &w->model[i], x, w->hoff[i] >= 0 ? y + w->hoff[i] : NULL, o, helm_cmd);
}

/* Interaction loads of the two ships at state y, in each ship's axes (zero without). */
static void interaction(const world *w, const double *y, struct ship_ext ext[WORLD_MAX_SHIPS])
{
	memset(ext, 0, WORLD_MAX_SHIPS * sizeof ext[0]);
	if (!w->table || w->n < 2)
		return;
	const double *a = y, *b = y + SHIP_NX;
	struct nt_pose pa = {a[SX_X], a[SX_Y], a[SX_PSI]}, pb = {b[SX_X], b[SX_Y], b[SX_PSI]};
	struct nt_loads l;
	/* below the table's smallest separation (overlap) the values are its continuation,
	 * still filled; at heading differences past 90 deg the model has no meaning: zero */
	if (nt_table_eval_poses(w->table, &pa, &pb, a[SX_U], b[SX_U], &l) != AB_OK &&
	    !(isfinite(l.y1) && isfinite(l.y2)))
		return;
	int surge = w->cfg.interaction >= 2;
	ext[0] = (struct ship_ext){surge ? l.x1 : 0.0, l.y1, l.n1};
	ext[1] = (struct ship_ext){surge ? l.x2 : 0.0, l.y2, l.n2};
}

/* The mean wave loads on ship i at state x, moved from its centre of gravity to midship
 * (the point the equations of motion take moments about): N_mid = N_G + x_G Y
 * (docs/theory/waves.md eq. 5). Zero without a table. */
static struct ship_ext wave_loads(const world *w, int i, const double *x)
{
	const wload *t = w->wave[i];
	if (!t)
		return (struct ship_ext){0.0, 0.0, 0.0};
	struct wload_value v;
	double scale = waves_scale(&w->cfg.waves);
	wload_eval(t, w->cfg.waves.heading + x[SX_PSI], fmax(x[SX_U], 0.0), &v);
	double xg = w->cfg.ship[i].def.p.lcg;
	return (struct ship_ext){scale * v.x, scale * v.y, scale * (v.n + xg * v.y)};
}

/* Queries come at nearby times (steps, root searches, samples): each starts from the
 * supports the last one ended with. */
static double clearance_at(world *w, const double *y, struct contact_result *r)
{
	const double *a = y, *b = y + SHIP_NX;
	struct contact_pose pa = {a[SX_X], a[SX_Y], a[SX_PSI]}, pb = {b[SX_X], b[SX_Y], b[SX_PSI]};
	return contact_distance_warm(&w->hull[0], &pa, &w->hull[1], &pb, r, &w->warm);
}

/* The right-hand side dy (may be NULL) and the sample s (may be NULL) at (t, y); a lean
 * sample (no dy, `lean`) leaves the hull forces' breakdown zero and skips their model. */
static void eval(world *w, double t, const double *y, double *dy, struct world_sample *s, int lean)
{
	struct ctl_view v;
	make_view(w, t, y, &v);
	struct ship_ext exts[WORLD_MAX_SHIPS];
	interaction(w, y, exts);
	for (int i = 0; i < w->n; i++) {
		struct ship_orders o;
		double dxc[CTL_MAX_X] = {0}, helm_cmd = 0.0;
		ship_orders_at(w, i, &v, y, &o, dxc, &helm_cmd);
		struct ship_ext ext = exts[i], wave = wave_loads(w, i, y + i * SHIP_NX);
		struct ship_ext sum = {ext.X + wave.X, ext.Y + wave.Y, ext.N + wave.N};
		struct hf_output f;
		double dxs[SHIP_NX];
		if (dy || !lean)
			ship_derivs(&w->model[i], y + i * SHIP_NX, &o, &sum, dxs, &f);
		else
			memset(&f, 0, sizeof f);
		if (dy) {
			memcpy(dy + i * SHIP_NX, dxs, sizeof dxs);
			memcpy(dy + w->coff[i], dxc, (size_t)w->cfg.ship[i].law->nx * sizeof dxc[0]);
			if (w->hoff[i] >= 0)
				failure_helm_rates(&w->fs[i], w->cfg.ship[i].fail.helm_delay, helm_cmd, y + w->hoff[i],
				                   dy + w->hoff[i]);
		}
		if (s) {
			memcpy(s->s[i].x, y + i * SHIP_NX, sizeof s->s[i].x);
			s->s[i].o = o;
			s->s[i].f = f;
			s->s[i].ext = ext;
			s->s[i].wave = wave;
		}
	}
}

static int rhs(sunrealtype t, N_Vector yv, N_Vector dyv, void *ud)
{
	world *w = ud;
	const double *y = N_VGetArrayPointer(yv);
	double *dy = N_VGetArrayPointer(dyv);
	w->nrhs++;
	for (int k = 0; k < w->nx; k++)
		if (!isfinite(y[k]))
			return 1; /* recoverable: CVODES retries with a smaller step */
	eval(w, t, y, dy, NULL, 0);
	for (int k = 0; k < w->nx; k++)
		if (!isfinite(dy[k]))
			return 1;
	return 0;
}

/* Parameter j of the sensitivities, in the world's own configuration. */
static double *sens_param(world *w, int j)
{
	return (double *)(void *)((unsigned char *)&w->cfg + w->sens.off[j]);
}

/* CVODES's sensitivity right-hand side (fS1) for parameter j: the directional derivative
 * of f along (s_j, e_j) by a central difference, (f(t, y + d s_j, p + d e_j) -
 * f(t, y - d s_j, p - d e_j)) / (2 d), d = min(1 / max(|s_j|_wrms, 1 / (pbar sqrt r)),
 * pbar sqrt r), r the relative tolerance, pbar = max(|p_j|, 1): the scaling of CVODES's own
 * difference quotients for sensitivities (Hindmarsh & Serban, CVODES user guide,
 * forward sensitivity analysis; docs/theory/integration.md §6 eq. 2). The parameter is
 * restored. */
static int sens_rhs(int ns, sunrealtype t, N_Vector yv, N_Vector ydot, int j, N_Vector sv, N_Vector sdot, void *ud,
                    N_Vector tmp1, N_Vector tmp2)
{
	world *w = ud;
	(void)ns;
	(void)ydot;
	double *p = sens_param(w, j), p0 = *p;
	double rtol = w->cfg.rtol > 0 ? w->cfg.rtol : WORLD_RTOL, rdel = sqrt(rtol);
	double pbar = fmax(fabs(p0), 1.0);
	if (CVodeGetErrWeights(w->cv, tmp2) < 0)
		N_VConst(1.0, tmp2);
	double norm = N_VWrmsNorm(sv, tmp2);
	double d = fmin(1.0 / fmax(norm, 1.0 / (pbar * rdel)), pbar * rdel);
	N_VLinearSum(1.0, yv, d, sv, tmp1);
	*p = p0 + d;
	int r = rhs(t, tmp1, sdot, w);
	N_VLinearSum(1.0, yv, -d, sv, tmp1);
	*p = p0 - d;
	if (r == 0)
		r = rhs(t, tmp1, tmp2, w);
	*p = p0;
	if (r == 0)
		N_VLinearSum(0.5 / d, sdot, -0.5 / d, tmp2, sdot);
	return r;
}

/* The margins of ship i's orders to its limits, negative while saturated: the rudder
 * order to the rudder's angle limit, the rudder's rate (servo lag) to the gear's rate
 * limit, the shaft-speed order to the shaft's limit. With hysteresis: a limit is reached
 * a millionth inside it (a law that clips its order holds it exactly at the limit, and
 * CVODES refuses a root function that stays at zero) and left only 1e-4 inside it, so
 * that an order riding on its limit (a rudder moving at exactly its rate limit) cannot
 * make roots in quick succession, which CVODES refuses too (CV_ILL_INPUT, "root found
 * at and very near"; tests/soak found it). Marks only: the equations do not change where
 * they cross zero, so they never restart the integrator. */
static void saturation_roots(const world *w, int i, const struct ctl_view *v, const double *y, double *g)
{
	const struct ship_model *m = &w->model[i];
	const double *x = y + i * SHIP_NX;
	struct ship_orders o;
	ship_orders_at(w, i, v, y, &o, NULL, NULL);
	g[0] = g[1] = g[2] = 1.0;
	if (!o.rudder_jam && isfinite(o.delta)) {
		double cmd = fmax(-m->max_angle, fmin(m->max_angle, o.delta));
		double rate = (cmd - x[SX_DELTA]) / rudder_servo_lag(m->tau_rudder); /* rudder_rate */
		double max_rate = m->max_rate * (o.rate_scale > 0.0 ? o.rate_scale : 1.0);
		g[0] = m->max_angle * (1.0 - (w->sat[i][0] ? SAT_LEAVE : SAT_ENTER)) - fabs(o.delta);
		g[1] = max_rate * (1.0 - (w->sat[i][1] ? SAT_LEAVE : -SAT_ENTER)) - fabs(rate);
	}
	if (m->uses_rpm && !o.engine_off && isfinite(o.n))
		g[2] = m->n_max * (1.0 - (w->sat[i][2] ? SAT_LEAVE : SAT_ENTER)) - o.n;
}

static int roots(sunrealtype t, N_Vector yv, sunrealtype *g, void *ud)
{
	world *w = ud;
	const double *y = N_VGetArrayPointer(yv);
	struct ctl_view v;
	make_view(w, t, y, &v);
	for (int i = 0; i < w->n; i++) {
		const struct world_ship_cfg *sc = &w->cfg.ship[i];
		if (sc->law->ng)
			sc->law->roots(&sc->ctl, &v, y + w->coff[i], w->mem[i], g + w->goff[i]);
		double *gf = g + w->gfail[i];
		for (int k = 0; k < FAILURE_NKINDS; k++) {
			double tk = failure_time(&sc->fail, k);
			gf[k] = isfinite(tk) ? t - tk : 1.0;
		}
		for (int k = 0; k < CTL_MAX_REACTIONS; k++) {
			double tk = failure_reaction_time(&w->fs[i], &sc->fail, k);
			gf[FAILURE_NKINDS + k] = isfinite(tk) ? t - tk : 1.0;
		}
		saturation_roots(w, i, &v, y, g + w->gsat[i]);
	}
	if (w->gcontact >= 0)
		g[w->gcontact] = clearance_at(w, y, NULL);
	return 0;
}

static void on_cvode_error(int code, const char *module, const char *function, char *msg, void *ud)
{
	world *w = ud;
	(void)code;
	(void)module;
	ab_strlcpy(w->cv_msg, function, sizeof w->cv_msg);
	size_t k = strlen(w->cv_msg);
	if (k + 3 < sizeof w->cv_msg) {
		w->cv_msg[k] = ':';
		w->cv_msg[k + 1] = ' ';
		ab_strlcpy(w->cv_msg + k + 2, msg, sizeof w->cv_msg - k - 2);
	}
}

static ab_status cv_fail(world *w, ab_error *err, const char *what, int flag)
{
	const char *name = CVodeGetReturnFlagName(flag);
	ab_fail(err, AB_ENUM, "CVODES %s failed at t = %.6g s: %s (%s)", what, w->t, name ? name : "?",
	        w->cv_msg[0] ? w->cv_msg : "no message");
	free((void *)name);
	return AB_ENUM;
}

static void set_tolerances(world *w)
{
	double *a = N_VGetArrayPointer(w->atol);
	/* absolute tolerances by component: 1e-5 m in position, 1e-8 m/s in speed, 1e-8 rad
	 * and rad/s in angles and rates (a heading error of 1e-8 rad moves a bow 100 m from
	 * midship by 1e-6 m: a tenth of the position's), 1e-8 rev/s in the shaft
	 * (docs/theory/integration.md §2) */
	static const double per[SHIP_NX] = {1e-8, 1e-8, 1e-8, 1e-8, 1e-8, 1e-5, 1e-5, 1e-8, 1e-8, 1e-8};
	for (int i = 0; i < w->n; i++)
		memcpy(a + i * SHIP_NX, per, sizeof per);
	for (int k = w->n * SHIP_NX; k < w->nx; k++)
		a[k] = 1e-8;
}

/* SUNDIALS's constructors allocate: each is a fault point (ab_alloc.h). */
static ab_status setup_cvodes(world *w, ab_error *err)
{
	if (ab_alloc_fails() || SUNContext_Create(NULL, &w->sun) != 0) {
		w->sun = NULL;
		return ab_fail(err, AB_ENOMEM, "out of memory creating the SUNDIALS context");
	}
	w->y = ab_alloc_fails() ? NULL : N_VNew_Serial(w->nx, w->sun);
	w->atol = ab_alloc_fails() ? NULL : N_VNew_Serial(w->nx, w->sun);
	w->yret = ab_alloc_fails() ? NULL : N_VNew_Serial(w->nx, w->sun);
	w->yk = ab_alloc_fails() ? NULL : N_VNew_Serial(w->nx, w->sun);
	w->cv = ab_alloc_fails() ? NULL : CVodeCreate(CV_BDF, w->sun);
	if (!w->y || !w->atol || !w->yret || !w->yk || !w->cv)
		return ab_fail(err, AB_ENOMEM, "out of memory creating the integrator");
	/* every state defined from the start: the delayed helm's take their values only when
	 * the failure begins, and CVODES reads the whole vector in its norms before that */
	N_VConst(0.0, w->y);
	N_VConst(0.0, w->atol);
	N_VConst(0.0, w->yret);
	N_VConst(0.0, w->yk);
	w->t_ret = AB_NAN;
	CVodeSetErrHandlerFn(w->cv, on_cvode_error, w);
	return AB_OK;
}

static ab_status start_cvodes(world *w, ab_error *err)
{
	if (ab_alloc_fails())
		return ab_fail(err, AB_ENOMEM, "out of memory initialising the integrator");
	int f = CVodeInit(w->cv, rhs, 0.0, w->y);
	if (f < 0)
		return f == CV_MEM_FAIL ? ab_fail(err, AB_ENOMEM, "out of memory initialising the integrator")
		                        : cv_fail(w, err, "initialisation", f);
	set_tolerances(w);
	double rtol = w->cfg.rtol > 0 ? w->cfg.rtol : WORLD_RTOL;
	if (ab_alloc_fails())
		return ab_fail(err, AB_ENOMEM, "out of memory setting the tolerances");
	f = CVodeSVtolerances(w->cv, rtol, w->atol);
	if (f < 0)
		return cv_fail(w, err, "tolerances", f);
	CVodeSetUserData(w->cv, w);
	/* Newton with a dense difference-quotient Jacobian: the rudder servo (1 s) and the
	 * shaft lag would hold a fixed-point iteration to steps below their time constants */
	w->A = ab_alloc_fails() ? NULL : SUNDenseMatrix(w->nx, w->nx, w->sun);
	w->ls = w->A && !ab_alloc_fails() ? SUNLinSol_Dense(w->y, w->A, w->sun) : NULL;
	if (!w->ls || ab_alloc_fails() || CVodeSetLinearSolver(w->cv, w->ls, w->A) < 0)
		return ab_fail(err, AB_ENOMEM, "out of memory setting up the dense linear solver");
	CVodeSetMaxNumSteps(w->cv, WORLD_MAX_STEPS);
	CVodeSetMaxStep(w->cv, 5.0); /* no step may jump over a short event window */
	CVodeSetStopTime(w->cv, w->cfg.t_end); /* the last step ends at the end, not past it */
	if (w->ng > 0 && ab_alloc_fails())
		return ab_fail(err, AB_ENOMEM, "out of memory setting up the event roots");
	if (w->ng > 0 && (f = CVodeRootInit(w->cv, w->ng, roots)) < 0)
		return f == CV_MEM_FAIL ? ab_fail(err, AB_ENOMEM, "out of memory setting up the event roots")
		                        : cv_fail(w, err, "root setup", f);
	return AB_OK;
}

/* Restarts CVODES at the time reached (after an event, or from a snapshot), the
 * sensitivities with it as they are (kept continuous). */
static ab_status restart(world *w, const char *what, ab_error *err)
{
	int f = CVodeReInit(w->cv, w->t, w->y);
	if (f >= 0 && w->sens.n > 0)
		f = CVodeSensReInit(w->cv, CV_STAGGERED, w->ys);
	return f < 0 ? cv_fail(w, err, what, f) : AB_OK;
}

static ab_status init_ship(world *w, int i, ab_error *err)
{
	struct world_ship_cfg *sc = &w->cfg.ship[i];
	ab_status s = ship_model_init(&w->model[i], &sc->def, err);
	if (s)
		return s;
	double v = 0.0, delta = 0.0, n = 0.0;
	if (w->cfg.trim) {
		s = ship_trim(&w->model[i], sc->u0, &v, &delta, &n, err);
		if (s)
			return s;
	}
	w->trim_v[i] = v;
	w->trim_delta[i] = delta;
	w->trim_n[i] = n;
	sc->ctl.self = i;
	sc->ctl.other = w->n > 1 ? 1 - i : -1;
	sc->ctl.x0 = sc->x0;
	sc->ctl.y0 = sc->y0;
	sc->ctl.psi0 = sc->psi0;
	sc->ctl.u0 = sc->u0;
	sc->ctl.n0 = n;
	sc->ctl.delta0 = delta;
	if (isnan(sc->ctl.unrep.end_time))
		sc->ctl.unrep.end_time = w->cfg.t_end; /* ctl.h: NaN means the run's duration */
	double *y = N_VGetArrayPointer(w->y);
	ship_initial_state(y + i * SHIP_NX, sc->x0, sc->y0, sc->psi0, sc->u0, v, delta, n);
	return AB_OK;
}

static ab_status layout(world *w, ab_error *err)
{
	int nx = w->n * SHIP_NX, ng = 0;
	for (int i = 0; i < w->n; i++) {
		const struct ctl_law *law = w->cfg.ship[i].law;
		if (!law || law->nx > CTL_MAX_X || law->ng > CTL_MAX_G || law->mem_size > CTL_MEM_BYTES ||
		    law->settings_size > CTL_SETTINGS_BYTES)
			return ab_fail(err, AB_EUSAGE, "ship %d: no control law, or a law larger than ctl.h allows", i);
		if ((law->needs & CTL_NEEDS_OTHER) && w->n < 2)
			return ab_fail(err, AB_EUSAGE, "ship %d: the law `%s` steers relative to a second ship", i, law->name);
		w->coff[i] = nx;
		nx += law->nx;
		w->goff[i] = ng;
		ng += law->ng;
	}
	for (int i = 0; i < w->n; i++) {
		const struct ctl_failures *f = &w->cfg.ship[i].fail;
		w->hoff[i] = -1;
		if (isfinite(failure_time(f, FAILURE_HELM))) {
			w->hoff[i] = nx;
			nx += FAILURE_HELM_STAGES;
		}
		if (f->nreactions > CTL_MAX_REACTIONS)
			return ab_fail(err, AB_EUSAGE, "ship %d: more than %d reactions", i, CTL_MAX_REACTIONS);
		failure_init(&w->fs[i]);
		w->gfail[i] = ng;
		ng += NFAIL_G;
		w->gsat[i] = ng;
		ng += 3;
	}
	w->gcontact = w->n > 1 ? ng++ : -1;
	w->nx = nx;
	w->ng = ng;
	w->k_next = 1;
	return AB_OK;
}

nt_table *world_table_create(const struct world_config *cfg, ab_error *err)
{
	if (cfg->nships != 2) {
		ab_fail(err, AB_EINPUT, "an interaction table needs two ships, not %d", cfg->nships);
		return NULL;
	}
	struct hull_curve c[2];
	struct nt_ship s[2];
	for (int i = 0; i < 2; i++) {
		hull_curve_init(&c[i], &cfg->ship[i].def.hull, cfg->ship[i].def.p.lpp);
		nt_ship_init(&s[i], &c[i], &cfg->ship[i].def);
	}
	struct nt_table_config tc;
	nt_table_config_default(&tc, &s[0], &s[1]);
	tc.opts.rho = cfg->ship[0].def.p.rho;
	tc.opts.depth = isfinite(cfg->depth) ? cfg->depth : AB_INF;
	tc.opts.allow_overlap = 1; /* the table spans close passes; contact is judged separately */
	nt_table *t = nt_table_create(&s[0], &s[1], &tc, err);
	if (!t)
		ab_error_prefix(err, "interaction table");
	return t;
}

wload *world_wave_table_create(const struct world_config *cfg, int i, int threads, ab_error *err)
{
	if (i < 0 || i >= cfg->nships)
		return ab_fail(err, AB_EUSAGE, "no ship %d for a wave-load table", i), NULL;
	return waves_table_create(&cfg->ship[i].def, &cfg->waves, threads, err);
}

int world_wave_table_source(const struct world_config *cfg, int i)
{
	return i > 0 && !memcmp(&cfg->ship[0].def, &cfg->ship[i].def, sizeof cfg->ship[i].def) ? 0 : i;
}

/* Each ship's wave-load table: the configuration's, or built here (on every thread
 * OpenMP offers; one ship's table serves the other when the ships are the same). */
static ab_status setup_waves(world *w, ab_error *err)
{
	if (w->cfg.waves.kind == WAVES_CALM)
		return AB_OK;
#ifdef _OPENMP
	int threads = omp_get_max_threads();
#else
	int threads = 1;
#endif
	for (int i = 0; i < w->n; i++) {
		if (w->cfg.wave_table[i]) {
			w->wave[i] = w->cfg.wave_table[i];
			continue;
		}
		int src = world_wave_table_source(&w->cfg, i);
		if (src != i && w->own_wave[src]) {
			w->wave[i] = w->own_wave[src];
			continue;
		}
		if (!(w->own_wave[i] = world_wave_table_create(&w->cfg, i, threads, err)))
			return err ? err->status : AB_ENUM;
		w->wave[i] = w->own_wave[i];
	}
	return AB_OK;
}

static ab_status build_table(world *w, ab_error *err)
{
	w->own_table = world_table_create(&w->cfg, err);
	if (!w->own_table)
		return err ? err->status : AB_ENUM;
	w->table = w->own_table;
	return AB_OK;
}

/* Two ships: clearance outlines, the interaction table, each law's side of the other. */
static ab_status setup_pair(world *w, ab_error *err)
{
	for (int i = 0; i < 2; i++) {
		const struct ship_model *m = &w->model[i];
		if (contact_hull_init(&w->hull[i], m->ox, m->oy, m->noutline) != 0)
			return ab_fail(err, AB_EINPUT, "%s: its waterline outline has no area", m->name);
	}
	const double *y = N_VGetArrayPointer(w->y);
	struct contact_result r;
	double d = clearance_at(w, y, &r);
	if (d < 0.0)
		return ab_fail(err, AB_EINPUT,
		               "the ships overlap at the start by %.2f m (%s at x = %+.1f m, %s at x = %+.1f m): move them "
		               "apart",
		               -d, w->model[0].name, r.ax, w->model[1].name, r.bx);
	for (int i = 0; i < 2; i++) {
		const double *me = y + i * SHIP_NX, *ot = y + (1 - i) * SHIP_NX;
		double ye = ctl_cross_track(ot[SX_X], ot[SX_Y], ot[SX_PSI], me[SX_X], me[SX_Y]);
		w->cfg.ship[i].ctl.side = ye >= 0.0 ? 1.0 : -1.0;
	}
	if (w->cfg.interaction) {
		if (w->cfg.table)
			w->table = w->cfg.table;
		else
			return build_table(w, err);
	}
	return AB_OK;
}

world *world_create(const struct world_config *cfg, ab_error *err)
{
	if (cfg->nships < 1 || cfg->nships > WORLD_MAX_SHIPS || !(cfg->t_end > 0) || !(cfg->dt_out > 0)) {
		ab_fail(err, AB_EUSAGE, "a world needs 1 or 2 ships, a positive duration and sampling interval");
		return NULL;
	}
	world *w = ab_calloc(1, sizeof *w);
	if (!w) {
		ab_fail(err, AB_ENOMEM, "out of memory");
		return NULL;
	}
	w->cfg = *cfg;
	w->n = cfg->nships;
	ab_status s = layout(w, err);
	if (s == AB_OK)
		s = setup_cvodes(w, err);
	for (int i = 0; s == AB_OK && i < w->n; i++)
		s = init_ship(w, i, err);
	if (s == AB_OK && w->n > 1)
		s = setup_pair(w, err);
	if (s == AB_OK)
		s = setup_waves(w, err);
	if (s == AB_OK) {
		struct ctl_view v;
		double *y = N_VGetArrayPointer(w->y);
		make_view(w, 0.0, y, &v);
		for (int i = 0; i < w->n; i++)
			w->cfg.ship[i].law->start(&w->cfg.ship[i].ctl, &v, y + w->coff[i], w->mem[i]);
		s = start_cvodes(w, err);
	}
	if (s) {
		world_destroy(w);
		return NULL;
	}
	return w;
}

static void emit(const struct world_recorder *rec, double t, int ship, const char *kind, double value,
                 const double *x, const char *text)
{
	if (!rec || !rec->event)
		return;
	struct world_event e;
	memset(&e, 0, sizeof e);
	e.t = t;
	e.ship = ship;
	ab_strlcpy(e.kind, kind, sizeof e.kind);
	e.value = value;
	if (x)
		memcpy(e.x, x, sizeof e.x);
	ab_strlcpy(e.text, text, sizeof e.text);
	rec->event(rec->ctx, &e);
}

/* Events of ship i's saturation roots that crossed (dir[k] -1: into the limit, +1: out):
 * value 1 entering, 0 leaving; the text says by how much the order asks beyond it. */
/* Reports saturation k of ship i starting (on = 1) or ending, unless already so. */
static void saturation_event(world *w, int i, int k, int on, const double *y, const struct world_recorder *rec)
{
	static const char *const kind[3] = {"rudder_limit", "rudder_rate_limit", "rpm_limit"};
	static const char *const what[3] = {"rudder order at the angle limit (%.1f deg)",
	                                    "rudder moving at the gear's rate limit (%.2f deg/s)",
	                                    "shaft-speed order at the shaft's limit (%.0f rpm)"};
	if (w->sat[i][k] == on)
		return;
	w->sat[i][k] = on;
	const struct ship_model *m = &w->model[i];
	const double lim[3] = {m->max_angle / AB_DEG, m->max_rate / AB_DEG, m->n_max * 60.0};
	char text[160], body[120];
	ab_format(body, sizeof body, what[k], lim[k]);
	ab_format(text, sizeof text, "%s %s", on ? "starts:" : "ends:", body);
	emit(rec, w->t, i, kind[k], on ? 1.0 : 0.0, y + i * SHIP_NX, text);
}

/* Events of ship i's saturation roots that crossed (dir[k] -1: into the limit, +1: out). */
static void saturation_events(world *w, int i, const int *dir, const double *y, const struct world_recorder *rec)
{
	for (int k = 0; k < 3; k++)
		if (dir[k])
			saturation_event(w, i, k, dir[k] < 0, y, rec);
}

/* Saturations that began or ended without a root crossing: in force from the start, or
 * switched by a jump of the orders at an event (a course change, a phase, a failure).
 * A margin within a billionth of its limit of zero is left to the roots. */
static void sync_saturations(world *w, const struct world_recorder *rec)
{
	double *y = N_VGetArrayPointer(w->y);
	struct ctl_view v;
	make_view(w, w->t, y, &v);
	for (int i = 0; i < w->n; i++) {
		const struct ship_model *m = &w->model[i];
		const double scale[3] = {m->max_angle, m->max_rate, m->n_max};
		double g[3];
		saturation_roots(w, i, &v, y, g);
		for (int k = 0; k < 3; k++)
			if (fabs(g[k]) > 1e-9 * scale[k])
				saturation_event(w, i, k, g[k] < 0.0, y, rec);
	}
}

/* The rudder order ship i's delayed helm takes in now. */
static double helm_input(const world *w, int i)
{
	const double *y = N_VGetArrayPointer(w->y);
	struct ctl_view v;
	make_view(w, w->t, y, &v);
	struct ship_orders o;
	double cmd = 0.0;
	ship_orders_at(w, i, &v, y, &o, NULL, &cmd);
	return cmd;
}

/* Failure `kind` of ship i begins now (once): its event; a delayed helm starts from the
 * order it takes in. 1 when it began. */
static int begin_failure(world *w, int i, int kind, const struct world_recorder *rec)
{
	double *y = N_VGetArrayPointer(w->y), value;
	const double *x = y + i * SHIP_NX;
	const struct world_ship_cfg *sc = &w->cfg.ship[i];
	double cmd = kind == FAILURE_HELM && w->hoff[i] >= 0 ? helm_input(w, i) : 0.0;
	char text[128];
	if (!failure_begin(&w->fs[i], &sc->fail, kind, w->t, x, w->n > 1 ? sc->ctl.side : 0.0, w->model[i].max_angle,
	                   &value, text, sizeof text))
		return 0;
	if (kind == FAILURE_HELM && w->hoff[i] >= 0)
		for (int k = 0; k < FAILURE_HELM_STAGES; k++)
			y[w->hoff[i] + k] = cmd;
	emit(rec, w->t, i, failure_kind_name(kind), value, x, text);
	return 1;
}

/* Reaction k of ship i begins now (once): its event. 1 when it began. */
static int begin_reaction(world *w, int i, int k, const struct world_recorder *rec)
{
	const double *y = N_VGetArrayPointer(w->y);
	const struct world_ship_cfg *sc = &w->cfg.ship[i];
	char text[128];
	if (!failure_react(&w->fs[i], &sc->fail, k, w->t, y + i * SHIP_NX, w->n > 1 ? y + (1 - i) * SHIP_NX : NULL,
	                   w->n > 1 ? sc->ctl.side : 0.0, text, sizeof text))
		return 0;
	emit(rec, w->t, i, "reaction", sc->fail.reaction[k].action, y + i * SHIP_NX, text);
	return 1;
}

/* Failures and reactions due at or before the time reached that have not begun (a
 * branched run that starts after them, a failure at t = 0, a reaction without delay):
 * they begin now. 1 when any did. */
static int begin_due(world *w, const struct world_recorder *rec)
{
	int changed = 0;
	for (int i = 0; i < w->n; i++) {
		const struct ctl_failures *f = &w->cfg.ship[i].fail;
		for (int k = 0; k < FAILURE_NKINDS; k++)
			if (failure_time(f, k) <= w->t)
				changed |= begin_failure(w, i, k, rec);
		for (int k = 0; k < (int)f->nreactions; k++)
			if (failure_reaction_time(&w->fs[i], f, k) <= w->t)
				changed |= begin_reaction(w, i, k, rec);
	}
	return changed;
}

/* Returns 1 when the right-hand side changed (a law switched, a failure began), so that
 * the integrator must restart; marks that only record something do not. */
static int handle_roots(world *w, const struct world_recorder *rec)
{
	int found[MAX_G] = {0}, changed = 0;
	CVodeGetRootInfo(w->cv, found);
	double *y = N_VGetArrayPointer(w->y);
	struct ctl_view v;
	make_view(w, w->t, y, &v);
	for (int i = 0; i < w->n; i++) {
		const struct world_ship_cfg *sc = &w->cfg.ship[i];
		for (int k = 0; k < sc->law->ng; k++) {
			int dir = found[w->goff[i] + k];
			struct ctl_note note;
			memset(&note, 0, sizeof note);
			int r = dir ? sc->law->on_root(&sc->ctl, &v, y + w->coff[i], w->mem[i], k, dir, &note) : 0;
			if (r & CTL_ROOT_NOTE)
				emit(rec, w->t, i, note.kind, note.value, y + i * SHIP_NX, note.text);
			changed |= (r & CTL_ROOT_SWITCH) != 0;
		}
		for (int k = 0; k < FAILURE_NKINDS; k++)
			if (found[w->gfail[i] + k] > 0)
				changed |= begin_failure(w, i, k, rec);
		for (int k = 0; k < CTL_MAX_REACTIONS; k++)
			if (found[w->gfail[i] + FAILURE_NKINDS + k] > 0)
				changed |= begin_reaction(w, i, k, rec);
		saturation_events(w, i, found + w->gsat[i], y, rec);
	}
	if (w->gcontact >= 0 && found[w->gcontact] < 0 && !w->contact) {
		struct contact_result r;
		clearance_at(w, y, &r);
		char text[128];
		ab_format(text, sizeof text, "hull contact: %s at x = %+.1f m, y = %+.1f m on %s at x = %+.1f m, y = %+.1f m",
		          w->model[0].name, r.ax, r.ay, w->model[1].name, r.bx, r.by);
		emit(rec, w->t, -1, "contact", r.ax, y, text);
		w->contact = 1;
	}
	return changed;
}

/* The sample at (t, y) to rec (unless it has no callback); lean when it needs no hull
 * forces. */
static void sample_to(world *w, const struct world_recorder *rec, double t, const double *y)
{
	if (!rec || !rec->sample)
		return;
	struct world_sample s;
	memset(&s, 0, sizeof s);
	s.t = t;
	s.nships = w->n;
	eval(w, t, y, NULL, &s, rec->lean);
	s.clearance = w->n > 1 ? clearance_at(w, y, &s.near) : AB_NAN;
	rec->sample(rec->ctx, &s);
}

/* The sample at (t, y) to the recorder, and with sensitivities ys (dy/dp_j at t) the
 * perturbed samples at (y +- h_j s_j, p +- h_j e_j) to theirs; those leave the nominal
 * run as it was (parameters, the clearance's warm start). */
static void record_at(world *w, const struct world_recorder *rec, double t, const double *y, N_Vector *ys)
{
	if (w->sens.n > 0 && rec)
		rec = w->user;
	sample_to(w, rec, t, y);
	if (!ys || w->sens.n == 0)
		return;
	struct contact_warm warm = w->warm;
	double yp[WORLD_MAX_X];
	for (int j = 0; j < w->sens.n; j++) {
		const double *sj = N_VGetArrayPointer(ys[j]);
		double *p = sens_param(w, j), p0 = *p, h = w->sens.h[j];
		for (int side = 0; side < 2; side++) {
			double a = side ? -h : h;
			for (int k = 0; k < w->nx; k++)
				yp[k] = y[k] + a * sj[k];
			*p = p0 + a;
			sample_to(w, side ? &w->sens.minus[j] : &w->sens.plus[j], t, yp);
		}
		*p = p0;
	}
	w->warm = warm;
}

static void record(world *w, const struct world_recorder *rec)
{
	record_at(w, rec, w->t, N_VGetArrayPointer(w->y), w->ys);
}

/* The samples on the grid after the time reached and before t (at t too when `at`), each
 * interpolated within CVODES's last step (CVodeGetDky of order 0: the step's own
 * polynomial, so a sample costs no step). */
static ab_status record_until(world *w, const struct world_recorder *rec, double t, int at, ab_error *err)
{
	for (;;) {
		double tk = (double)w->k_next * w->cfg.dt_out;
		if (!(tk < t || (at && tk == t)))
			return AB_OK;
		if (tk == w->t) {
			record_at(w, rec, tk, N_VGetArrayPointer(w->y), w->ys);
		} else if (tk == w->t_ret) {
			record_at(w, rec, tk, N_VGetArrayPointer(w->yret), w->ysret);
		} else if (w->sens.n > 0 || (rec && rec->sample)) {
			int f = CVodeGetDky(w->cv, tk, 0, w->yk);
			for (int j = 0; f >= 0 && j < w->sens.n; j++)
				f = CVodeGetSensDky1(w->cv, tk, 0, j, w->ysk[j]);
			if (f < 0)
				return cv_fail(w, err, "interpolation of a sample", f);
			record_at(w, rec, tk, N_VGetArrayPointer(w->yk), w->ysk);
		}
		w->k_next++;
		w->nsteps_gap = 0;
	}
}

/* The first piece of a run: the starting sample, the failures already due, the
 * saturations in force. */
static ab_status first_piece(world *w, const struct world_recorder *rec, ab_error *err)
{
	w->started = 1;
	record(w, rec);
	if (begin_due(w, rec)) {
		ab_status s = restart(w, "restart after a failure", err);
		if (s)
			return s;
	}
	sync_saturations(w, rec);
	return AB_OK;
}

/* Takes CVODES's held return at t_ret in: the time reached becomes t_ret, its events are
 * handled (and CVODES restarted when they change the right-hand side), then the sample
 * due there. */
static ab_status reach_return(world *w, const struct world_recorder *rec, ab_error *err)
{
	ab_status s = record_until(w, rec, w->t_ret, 0, err);
	if (s)
		return s;
	w->t = w->t_ret;
	N_VScale(1.0, w->yret, w->y);
	for (int j = 0; j < w->sens.n; j++)
		N_VScale(1.0, w->ysret[j], w->ys[j]);
	int ret = w->ret;
	w->t_ret = AB_NAN;
	if (ret == CV_ROOT_RETURN) {
		if (handle_roots(w, rec) | begin_due(w, rec)) { /* a failure may make a reaction due at once */
			ab_status s2 = restart(w, "restart after an event", err);
			if (s2)
				return s2;
			sync_saturations(w, rec);
		}
		if (w->contact && w->cfg.stop_at_contact) {
			record(w, rec);
			return AB_CONTACT;
		}
	}
	return record_until(w, rec, w->t, 1, err);
}

/* One step of CVODES (or up to the next root in it), held until the world reaches it. */
static ab_status step_one(world *w, ab_error *err)
{
	/* tout only sizes the first step after a (re)start (CVODES's initial step estimate takes
	 * the distance to tout): the next sample's, as the sampling grid suggests */
	double tret = w->t, tout = fmin((double)w->k_next * w->cfg.dt_out, w->cfg.t_end);
	int f = CVode(w->cv, tout > w->t ? tout : w->cfg.t_end, w->yret, &tret, CV_ONE_STEP);
	if (f < 0) { /* CVODES returns its last good step's state: the world keeps it */
		w->t = tret;
		N_VScale(1.0, w->yret, w->y);
		return cv_fail(w, err, "integration", f);
	}
	/* CVODES's own limit counts steps within one call; here a call is one step, so the
	 * steps since the last sample are counted against the same limit (a right-hand side
	 * that fails past some time makes ever shorter steps towards it) */
	if (++w->nsteps_gap > WORLD_MAX_STEPS) {
		w->t = tret;
		N_VScale(1.0, w->yret, w->y);
		return ab_fail(err, AB_ENUM,
		               "CVODES integration failed at t = %.6g s: CV_TOO_MUCH_WORK (%d steps without reaching the next "
		               "sample at t = %.6g s)",
		               tret, WORLD_MAX_STEPS, (double)w->k_next * w->cfg.dt_out);
	}
	if (w->sens.n > 0) {
		double ts = tret;
		int g = CVodeGetSens(w->cv, &ts, w->ysret);
		if (g < 0)
			return cv_fail(w, err, "sensitivities of a step", g);
	}
	w->t_ret = tret;
	w->ret = f;
	return AB_OK;
}

/* An event to the recorder of the advance and to the perturbed samples' recorders. */
static void fan_event(void *ctx, const struct world_event *e)
{
	const world *w = ctx;
	if (w->user && w->user->event)
		w->user->event(w->user->ctx, e);
	for (int j = 0; j < w->sens.n; j++) {
		if (w->sens.plus[j].event)
			w->sens.plus[j].event(w->sens.plus[j].ctx, e);
		if (w->sens.minus[j].event)
			w->sens.minus[j].event(w->sens.minus[j].ctx, e);
	}
}

/* The world goes on step by step; a step that ends past t_stop is held there: the state
 * at t_stop is the step's interpolant, and CVODES goes on from its own step's end when
 * the world advances again, so that where a run stops (a snapshot's time) never changes
 * its trajectory. */
ab_status world_advance(world *w, double t_stop, const struct world_recorder *rec, ab_error *err)
{
	if (w->done)
		return ab_fail(err, AB_EUSAGE, "the run has ended at t = %.6g s; create another world", w->t);
	/* with sensitivities the events go to the perturbed samples' recorders too */
	struct world_recorder fan = {w, NULL, fan_event, rec ? rec->lean : 1};
	if (w->sens.n > 0) {
		w->user = rec;
		rec = &fan;
	}
	ab_status s = w->started ? AB_OK : first_piece(w, rec, err);
	double t_end = fmin(t_stop, w->cfg.t_end);
	while (s == AB_OK && w->t < t_end) {
		if (isnan(w->t_ret))
			s = step_one(w, err);
		if (s != AB_OK)
			break;
		if (w->t_ret <= t_end) {
			s = reach_return(w, rec, err);
			continue;
		}
		s = record_until(w, rec, t_end, 1, err);
		int f = s ? 0 : CVodeGetDky(w->cv, t_end, 0, w->y);
		for (int j = 0; f >= 0 && s == AB_OK && j < w->sens.n; j++)
			f = CVodeGetSensDky1(w->cv, t_end, 0, j, w->ys[j]);
		if (f < 0)
			s = cv_fail(w, err, "interpolation at the stop", f);
		if (s == AB_OK)
			w->t = t_end;
	}
	if (s != AB_OK || w->t >= w->cfg.t_end)
		w->done = 1; /* at the end, at contact, or failed */
	return s;
}

ab_status world_run(world *w, const struct world_recorder *rec, ab_error *err)
{
	return world_advance(w, w->cfg.t_end, rec, err);
}

void world_save(const world *w, struct world_snapshot *snap)
{
	memset(snap, 0, sizeof *snap);
	snap->t = w->t;
	snap->nships = w->n;
	snap->nx = w->nx;
	memcpy(snap->y, N_VGetArrayPointer(w->y), (size_t)w->nx * sizeof snap->y[0]);
	memcpy(snap->mem, w->mem, sizeof snap->mem);
	memcpy(snap->fs, w->fs, sizeof snap->fs);
	memcpy(snap->coff, w->coff, sizeof snap->coff);
	memcpy(snap->hoff, w->hoff, sizeof snap->hoff);
	memcpy(snap->sat, w->sat, sizeof snap->sat);
	snap->contact = w->contact;
	snap->warm = w->warm;
	for (int i = 0; i < w->n; i++)
		ab_strlcpy(snap->laws[i], w->cfg.ship[i].law->name, sizeof snap->laws[i]);
}

/* States of the ships and the laws: the part of y every world of the same laws lays out
 * alike (the delayed helms' states follow it, where a ship has one). */
static int core_states(const world *w)
{
	int nx = w->n * SHIP_NX;
	for (int i = 0; i < w->n; i++)
		nx += w->cfg.ship[i].law->nx;
	return nx;
}

ab_status world_restore(world *w, const struct world_snapshot *snap, ab_error *err)
{
	if (w->started)
		return ab_fail(err, AB_EUSAGE, "a world is restored before it advances");
	if (w->sens.n > 0)
		return ab_fail(err, AB_EUSAGE, "a world with sensitivities cannot be restored (a snapshot holds none)");
	int core = core_states(w);
	if (snap->nships != w->n || snap->nx < core || memcmp(snap->coff, w->coff, sizeof w->coff) != 0)
		return ab_fail(err, AB_EUSAGE, "the snapshot has %d ships and %d states, the world %d and %d", snap->nships,
		               snap->nx, w->n, w->nx);
	for (int i = 0; i < w->n; i++)
		if (strcmp(snap->laws[i], w->cfg.ship[i].law->name) != 0)
			return ab_fail(err, AB_EUSAGE, "ship %d: the snapshot was taken with the law `%s`, the world has `%s`", i,
			               snap->laws[i], w->cfg.ship[i].law->name);
	if (!(snap->t >= 0.0 && snap->t < w->cfg.t_end))
		return ab_fail(err, AB_EUSAGE, "the snapshot's time %.6g s is not within the run's [0, %.6g) s", snap->t,
		               w->cfg.t_end);
	w->t = snap->t;
	double *y = N_VGetArrayPointer(w->y);
	memcpy(y, snap->y, (size_t)core * sizeof snap->y[0]);
	memcpy(w->mem, snap->mem, sizeof w->mem);
	memcpy(w->fs, snap->fs, sizeof w->fs);
	memcpy(w->sat, snap->sat, sizeof w->sat);
	w->contact = snap->contact;
	w->warm = snap->warm;
	/* a delayed helm the snapshot's world had too continues; one it lacked starts from
	 * the order it takes in (its failure has not begun there) */
	for (int i = 0; i < w->n; i++) {
		if (w->hoff[i] < 0)
			continue;
		if (snap->hoff[i] >= 0) {
			memcpy(y + w->hoff[i], snap->y + snap->hoff[i], FAILURE_HELM_STAGES * sizeof y[0]);
			continue;
		}
		w->fs[i].active &= ~(1u << FAILURE_HELM);
		double cmd = helm_input(w, i);
		for (int k = 0; k < FAILURE_HELM_STAGES; k++)
			y[w->hoff[i] + k] = cmd;
	}
	/* the next sample on the grid of the run the snapshot came from */
	w->k_next = (long)floor(snap->t / w->cfg.dt_out) + 1;
	w->t_ret = AB_NAN;
	w->restored = 1;
	return restart(w, "restart from a snapshot", err);
}

ab_status world_set_sensitivities(world *w, const struct world_sens *sens, ab_error *err)
{
	if (w->started || w->restored || w->sens.n > 0)
		return ab_fail(err, AB_EUSAGE, "sensitivities are set up once, before a world advances or is restored");
	if (sens->n < 1 || sens->n > WORLD_MAX_SENS)
		return ab_fail(err, AB_EUSAGE, "%d sensitivity parameters: 1 to %d", sens->n, WORLD_MAX_SENS);
	for (int j = 0; j < sens->n; j++)
		if (sens->off[j] % _Alignof(double) != 0 || sens->off[j] + sizeof(double) > sizeof(struct world_config) ||
		    !(sens->h[j] > 0.0))
			return ab_fail(err, AB_EUSAGE,
			               "sensitivity parameter %d: offset %zu is not a double of the configuration, or its "
			               "perturbation %g is not positive",
			               j, sens->off[j], sens->h[j]);
	w->nsv = sens->n;
	w->ys = ab_alloc_fails() ? NULL : N_VCloneVectorArray(sens->n, w->y);
	w->ysret = ab_alloc_fails() ? NULL : N_VCloneVectorArray(sens->n, w->y);
	w->ysk = ab_alloc_fails() ? NULL : N_VCloneVectorArray(sens->n, w->y);
	if (!w->ys || !w->ysret || !w->ysk)
		return ab_fail(err, AB_ENOMEM, "out of memory for the sensitivities");
	w->sens = *sens;
	double pbar[WORLD_MAX_SENS];
	for (int j = 0; j < sens->n; j++) {
		N_VConst(0.0, w->ys[j]); /* the parameters do not move the start */
		N_VConst(0.0, w->ysret[j]);
		N_VConst(0.0, w->ysk[j]);
		pbar[j] = fmax(fabs(*sens_param(w, j)), 1.0);
	}
	int f = CVodeSensInit1(w->cv, sens->n, CV_STAGGERED, sens_rhs, w->ys);
	if (f >= 0)
		f = CVodeSensEEtolerances(w->cv);
	if (f >= 0)
		f = CVodeSetSensParams(w->cv, NULL, pbar, NULL);
	if (f >= 0)
		f = CVodeSetSensErrCon(w->cv, SUNTRUE); /* the sensitivities' error controls the steps too */
	if (f < 0) {
		w->sens.n = 0;
		return f == CV_MEM_FAIL ? ab_fail(err, AB_ENOMEM, "out of memory setting up the sensitivities")
		                        : cv_fail(w, err, "sensitivity setup", f);
	}
	return AB_OK;
}

void world_sensitivity(const world *w, int j, double *s)
{
	memcpy(s, N_VGetArrayPointer(w->ys[j]), (size_t)w->nx * sizeof s[0]);
}

int world_nstates(const world *w)
{
	return w->nx;
}

double world_time(const world *w)
{
	return w->t;
}

const double *world_state(const world *w, int i)
{
	return N_VGetArrayPointer(w->y) + i * SHIP_NX;
}

long world_rhs_evals(const world *w)
{
	return w->nrhs;
}

void world_start_trim(const world *w, int i, double *v, double *delta, double *n)
{
	*v = w->trim_v[i];
	*delta = w->trim_delta[i];
	*n = w->trim_n[i];
}

void world_destroy(world *w)
{
	if (!w)
		return;
	if (w->cv)
		CVodeFree(&w->cv);
	if (w->ls)
		SUNLinSolFree(w->ls);
	if (w->A)
		SUNMatDestroy(w->A);
	if (w->y)
		N_VDestroy(w->y);
	if (w->atol)
		N_VDestroy(w->atol);
	if (w->yret)
		N_VDestroy(w->yret);
	if (w->yk)
		N_VDestroy(w->yk);
	N_Vector *arr[3] = {w->ys, w->ysret, w->ysk};
	for (int k = 0; k < 3; k++)
		if (arr[k])
			N_VDestroyVectorArray(arr[k], w->nsv);
	if (w->sun)
		SUNContext_Free(&w->sun);
	nt_table_destroy(w->own_table);
	for (int i = 0; i < WORLD_MAX_SHIPS; i++)
		wload_destroy(w->own_wave[i]);
	ab_free(w);
}
