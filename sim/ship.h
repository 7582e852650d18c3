/*
 * ship.h - one ship's equations of motion: a hull-force back-end, the steering gear,
 * the shaft, roll, and the kinematics in earth axes.
 *
 * Layer 3 (ship). The state of a ship is SHIP_NX numbers (ship_state_index); ship_derivs
 * gives their rates for the orders of its controllers and the loads of the outside
 * world (the other ship, waves), so that any integrator can advance it.
 * Must not know about the other ship, control laws or how it is integrated.
 */
#ifndef SHIP_H
#define SHIP_H

#include <stddef.h>

#include "ab.h"
#include "hf.h"
#include "shipdef.h"

enum ship_state_index {
	SX_U = 0, /* [m/s] surge velocity, ship axes */
	SX_V,     /* [m/s] sway velocity at midship, + to port */
	SX_R,     /* [rad/s] yaw rate, + counter-clockwise */
	SX_P,     /* [rad/s] roll rate, + port side up */
	SX_PHI,   /* [rad] heel */
	SX_X,     /* [m] earth x of midship */
	SX_Y,     /* [m] earth y of midship */
	SX_PSI,   /* [rad] heading, ccw from earth x (not wrapped) */
	SX_DELTA, /* [rad] rudder angle, + turns to starboard */
	SX_N,     /* [1/s] shaft speed, rev/s */
	SHIP_NX
};

#define SHIP_OUTLINE_MAX 96

struct ship_model {
	char name[SHIPDEF_NAME];
	const struct hf_model *hf;     /* the back-end (borrowed const table) */
	double ws[HF_WS_BYTES / sizeof(double)]; /* its workspace */
	double minv[3][3];             /* [1/kg, ...] inverse mass matrix for (u, v, r) */
	double lpp, beam, draft;       /* [m] */
	double mass;                   /* [kg] */
	double rho;                    /* [kg/m^3] */
	double max_angle;              /* [rad] rudder limit */
	double max_rate;               /* [rad/s] rudder rate limit */
	double tau_rudder;             /* [s] servo lag */
	double n_max;                  /* [1/s] shaft speed limit */
	double n_rate;                 /* [1/s^2] shaft acceleration limit */
	double tau_n;                  /* [s] shaft lag */
	double n_astern;               /* [1/s] full astern shaft speed (> 0; the shaft turns at -n_astern) */
	double n_reverse;              /* [1/s] the engine can be started astern once |n| is below this */
	double q_astern;               /* [N m] the engine's astern torque limit (0: none known) */
	int uses_rpm;                  /* [-] the surge balance depends on the shaft speed */
	int roll_free;                 /* [-] roll is integrated */
	double i44;                    /* [kg m^2] roll inertia, rigid body and added */
	double c44;                    /* [N m] roll restoring rho g V GM */
	double b44;                    /* [N m s] linear roll damping */
	double z_hull;                 /* [m] lever of the hull's side force above the CG (negative: below) */
	double z_rudder;               /* [m] lever of the rudder force above the CG */
	double speed;                  /* [m/s] nominal speed */
	size_t nrpm;                   /* rows of the steady-speed propulsion curve */
	double rpm_u[16];              /* [m/s] speeds of that curve */
	double rpm_n[16];              /* [1/s] shaft speed of the steady straight course there */
	double rpm_d[16];              /* [s] PCHIP slopes dn/du */
	size_t noutline;               /* waterline outline vertices */
	double ox[SHIP_OUTLINE_MAX];   /* [m] outline x, ship axes, counter-clockwise */
	double oy[SHIP_OUTLINE_MAX];   /* [m] outline y, ship axes */
};

/* What the ship's controllers order and what has failed. */
struct ship_orders {
	double delta;    /* [rad] ordered rudder angle */
	double n;        /* [1/s] ordered shaft speed */
	int rudder_jam;  /* [-] 1: the rudder does not move */
	int engine_off;  /* [-] 1: the shaft runs down (order 0, rate limit kept) */
	int astern;      /* [-] 1: full astern (n ignored): the engine stopped until the shaft is below the
	                  * reversal speed, then driven to -n_astern; engine_off wins */
	double rate_scale; /* [-] the steering gear's rate limit times this (hand steering); 0: 1 */
	double psi_ref;    /* [rad] the heading the law steers for (earth, ccw), for the records; NaN: none */
	unsigned trail;    /* [-] twin screws: bit k (HF_PORT, HF_STARBOARD): that shaft is lost and trails */
	unsigned held;     /* [-] twin rudders: bit k: that rudder is held at delta_held (the other follows delta) */
	unsigned gone;     /* [-] twin rudders: bit k: that rudder is lost */
	double delta_held; /* [rad] the held rudder's angle */
};

/* Loads from outside the ship about midship, ship axes, acting at half draft. */
struct ship_ext {
	double X;  /* [N] */
	double Y;  /* [N] + to port */
	double N;  /* [N m] + counter-clockwise */
};

/* Builds the model of a completed ship_def (copies what it needs). */
AB_NODISCARD ab_status ship_model_init(struct ship_model *m, const struct ship_def *sd, ab_error *err);

/* Rates dx of the state x; f (may be NULL) receives the back-end's forces.
 * docs/theory/maneuvering.md §1 (equations of motion) and §5 (roll). */
void ship_derivs(const struct ship_model *m, const double *x, const struct ship_orders *o, const struct ship_ext *e,
                 double *dx, struct hf_output *f);

/* The steady straight course at forward speed u: sway velocity, rudder angle and shaft
 * speed for which X = Y = N = 0 (r = 0). The zero-rudder bias of a derivative set needs
 * a small rudder and drift; a symmetric model gives v = delta = 0. AB_ENUM when no
 * solution within the rudder and rpm limits. */
AB_NODISCARD ab_status ship_trim(const struct ship_model *m, double u, double *v, double *delta, double *n,
                                 ab_error *err);

/* Shaft speed [1/s] of the steady straight course at forward speed u, from the curve
 * tabulated at init (0.1 to 1.6 times the nominal speed); clamped to the shaft's range.
 * 0 for a model that does not use rpm. */
double ship_steady_rpm(const struct ship_model *m, double u);

/* Initial state of a ship on a steady straight course. */
void ship_initial_state(double *x, double x0, double y0, double psi, double u, double v, double delta, double n);

#endif
