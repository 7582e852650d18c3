/*
 * prop.h - the propeller: open-water curves (Wageningen B-series or a table), their
 * four-quadrant continuation (astern, windmilling, inflow from astern), thrust and
 * torque at any shaft speed and inflow, wake fraction and thrust deduction.
 *
 * Layer 3 (ship parts). Pure functions of plain structs in SI. Shaft speed n in rev/s.
 * Must not know about time, control or the other ship.
 */
#ifndef PROP_H
#define PROP_H

#include "shipdef.h"

/* Open-water curve ready to evaluate: the B-series polynomials at fixed P/D, AE/A0, Z,
 * or a PCHIP table, in the first quadrant up to the zero-thrust advance ratio j0; and
 * the four-quadrant series of the nearest B-series screw blended onto it everywhere
 * else (docs/theory/propulsion.md §2). */
struct prop_curve {
	int table;                      /* [-] 1: from ship_propeller.j/kt/kq */
	double pd, ae, z;               /* [-] P/D, AE/A0, blades (B-series) */
	size_t n;                       /* table rows */
	double j[SHIPDEF_MAX_TABLE];    /* [-] */
	double kt[SHIPDEF_MAX_TABLE];   /* [-] */
	double kq[SHIPDEF_MAX_TABLE];   /* [-] */
	double dkt[SHIPDEF_MAX_TABLE];  /* [-] PCHIP slopes of kt */
	double dkq[SHIPDEF_MAX_TABLE];  /* [-] PCHIP slopes of kq */
	double at[4], aq[4];            /* [-] B-series KT and KQ as cubics in J at this P/D, AE/A0, Z */
	double j0;                      /* [-] advance ratio of zero thrust */
	double kt_slope0;               /* [-] dKT/dJ at j0 */
	double kq0, kq_slope0;          /* [-] KQ and dKQ/dJ at j0 */
	const void *fq;                 /* [-] the four-quadrant series used (borrowed const table of prop.c) */
	const char *fq_name;            /* [-] its name, e.g. "B4-55 P/D 1.0" (static string) */
	double beta0;                   /* [rad] hydrodynamic pitch angle of j0, atan(j0/(0.7 pi)) */
	double dct0, dcq0;              /* [-] own curve less the series at beta = 0 (CT*, CQ*) */
	double dctj, dcqj;              /* [-] own curve less the series at beta0 */
};

/* Width [rad] of the band beyond each edge of the first quadrant over which the four-
 * quadrant series is blended onto the ship's own curve (docs/theory/propulsion.md §2). */
#define PROP_BLEND_WIDTH (20.0 * AB_DEG)

void prop_curve_init(struct prop_curve *c, const struct ship_propeller *p);

/* KT and KQ at advance ratio J >= 0 (J < 0 is clamped to 0): the curve itself up to j0,
 * beyond it a straight continuation with the curve's slope at j0 (a reading of the curve
 * by J alone; prop_thrust uses the four-quadrant model there).
 * Oosterveld & van Oossanen 1975 B-series polynomials; docs/theory/propulsion.md eq. 1. */
void prop_kt_kq(const struct prop_curve *c, double j, double *kt, double *kq);

/* The four-quadrant coefficients CT* = T/(1/2 rho V^2 pi D^2/4) and CQ* = Q/(1/2 rho V^2
 * pi D^3/4), V^2 = va^2 + (0.7 pi n D)^2, at the hydrodynamic pitch angle beta = atan2(va,
 * 0.7 pi n D) in (-pi, pi]: in the first quadrant up to j0 (0 <= beta <= beta0) the
 * ship's own curve; elsewhere the MARIN Fourier series of the nearest B-series screw
 * (Roddy, Hess & Faller 2006, App. B), blended onto the own curve within PROP_BLEND_WIDTH
 * of both edges (docs/theory/propulsion.md eq. 2a-2c). */
void prop_fq(const struct prop_curve *c, double beta, double *ct, double *cq);

/* The series alone, without the blend: CT*, CQ* of the screw c was mapped onto. */
void prop_fq_series(const struct prop_curve *c, double beta, double *ct, double *cq);

/* Thrust [N] (+ ahead) and torque [N m] (+ the sense the engine turns the screw ahead) of
 * a screw of diameter d [m] at shaft speed n [rev/s] (+ ahead, - astern) with axial
 * inflow va [m/s] (+ from ahead): for n > 0, 0 <= va <= j0 n D exactly T = rho n^2 D^4
 * KT(J), J = va/(n D) (eq. 1); elsewhere T = CT*(beta) (pi/8) rho D^2 V^2 (eq. 2), finite
 * through n = 0 and va = 0. q may be NULL. */
double prop_thrust(const struct prop_curve *c, double rho, double d, double n, double va, double *q);

/* The hydrodynamic pitch angle [rad] at which a screw of curve c takes no torque
 * (CQ*(beta) = 0 between the zero-thrust angle beta0 and 90 deg): a lost shaft trailing
 * free (declutched, friction neglected) windmills there. 90 deg (the screw stands still)
 * when the curve has no such angle. docs/theory/propulsion.md eq. 10. */
double prop_windmill_beta(const struct prop_curve *c);

/* Shaft speed [1/s] of a screw of diameter d [m] windmilling at beta_w [rad] in the axial
 * inflow va [m/s]: va / (0.7 pi d tan beta_w); 0 for va <= 0 (no inflow from ahead: the
 * trailing screw is taken as standing) or beta_w = 90 deg. docs/theory/propulsion.md eq. 10. */
double prop_windmill_rpm(double beta_w, double d, double va);

/* Holtrop (1984) single-screw wake fraction and thrust deduction (docs/theory/
 * propulsion.md §3). cv: the viscous resistance coefficient (1 + k1) CF + CA at the
 * speed the wake is wanted for; wetted: the wetted surface [m^2]. With twin screws
 * (sd->prop.count 2) Holtrop's twin-screw formulas, from CB, CV and D/sqrt(BT). */
double prop_holtrop_wake(const struct ship_def *sd, double cv, double wetted);
double prop_holtrop_thrust_deduction(const struct ship_def *sd);

#endif
