/*
 * hf.h - the hull-force back-ends: one interface, a const table per model, a registry
 * that the conformance test runs through.
 *
 * Layer 3 (ship). A back-end turns a ship's velocities, rudder angle and shaft speed
 * into the generalized forces (X, Y, N) about midship, rigid-body Coriolis terms
 * included, and gives the constant mass matrix of the same equations, so that
 * M (du, dv, dr) = F + external loads, in abeam's axes (x forward, y to port, yaw
 * counter-clockwise; docs/theory/axes.md). Roll is the ship layer's (ship.c).
 * Must not know about time integration, control or the other ship.
 */
#ifndef HF_H
#define HF_H

#include <stddef.h>

#include "ab.h"
#include "prop.h"
#include "resist.h"
#include "shipdef.h"

/* What a back-end is evaluated at. */
struct hf_input {
	double u;      /* [m/s] surge velocity at midship, ship axes */
	double v;      /* [m/s] sway velocity at midship, + to port */
	double r;      /* [rad/s] yaw rate, + counter-clockwise */
	double delta;  /* [rad] rudder angle, + turns to starboard */
	double n;      /* [1/s] shaft speed (rev/s) */
	/* Twin screws and rudders (index 0 port, 1 starboard); all 0: every unit healthy. */
	unsigned trail;    /* [-] bit k: screw k's shaft is lost and trails (windmills), not at n */
	unsigned held;     /* [-] bit k: rudder k is held at delta_held, not at delta */
	unsigned gone;     /* [-] bit k: rudder k is lost (gives no force) */
	double delta_held; /* [rad] angle of a held rudder, + turns to starboard */
};

#define HF_PORT 0      /* index of the port screw and rudder of a twin-screw ship */
#define HF_STARBOARD 1 /* index of the starboard ones */

/* What it gives. Lateral forces by origin, for the heeling moment and the records. */
struct hf_output {
	double X, Y, N;        /* [N, N, N m] total about midship, ship axes, net of the rigid-body Coriolis terms */
	double Y_hull;         /* [N] lateral force of the hull (acts near half draft) */
	double Y_rudder;       /* [N] lateral force of the rudder (acts at its centre of effort) */
	double thrust;         /* [N] propeller thrust (0 without a propeller model) */
	double torque;         /* [N m] propeller torque, + the sense the engine turns it ahead (0: not modelled) */
	double resistance;     /* [N] calm-water resistance in the surge balance */
	double alpha_rudder;   /* [rad] effective angle of attack of the rudder */
};

#define HF_WS_BYTES 8192 /* workspace of the largest back-end */

struct hf_model {
	const char *name;  /* as in ship files: "derivative", "slender_body", "mmg" */
	const char *doc;   /* one line for docs and --help */
	size_t ws_size;    /* bytes of its workspace (<= HF_WS_BYTES) */
	/* Precomputes from the ship (copies what it needs; sd may be freed afterwards). */
	ab_status (*init)(void *ws, const struct ship_def *sd, ab_error *err);
	/* Constant mass matrix, rigid body and added mass, for (du, dv, dr) about midship. */
	void (*mass)(const void *ws, double M[3][3]);
	/* Generalized forces at the input state. */
	void (*forces)(const void *ws, const struct hf_input *in, struct hf_output *out);
	/* 1 when the surge balance depends on the shaft speed (a propeller model). */
	int (*uses_rpm)(const void *ws);
	/* 1 when a mirrored state (v, r, delta -> -v, -r, -delta) gives mirrored forces on a
	 * symmetric hull; 0 for models with side-dependent coefficients (MMG's gamma_R, C2). */
	int mirror_symmetric;
	/* What the model needs of a ship beyond its hull and rudder, for the loader to say
	 * before init is called: 0, or 1 with the ship-file key at fault and why. NULL: nothing. */
	int (*check)(const struct ship_def *sd, const char **key, char *why, size_t n);
	/* 1 when this ship, with this model, needs a propeller (`propeller:`). */
	int (*needs_propeller)(const struct ship_def *sd);
};

extern const struct hf_model hf_deriv_model;
extern const struct hf_model hf_slender_model;
extern const struct hf_model hf_mmg_model;

/* All registered back-ends, NULL-terminated, in enum ship_model_kind order (a ship's
 * `model` is its index here; the ship file's `model:` names come from this table). Adding
 * a back-end: its file and its line here (docs/adding.md). */
extern const struct hf_model *const hf_models[];

/* The number of registered back-ends. */
size_t hf_model_count(void);

/* Linear maneuvering derivatives of a back-end about straight motion at speed u with
 * shaft speed n, in the prime system on L (forces / (1/2 rho L^2 U^2), moments / (1/2 rho
 * L^3 U^2), v' = v/U, r' = r L/U), by central differences. They include the rigid-body
 * Coriolis terms (-m u r in Y, -m xG u r in N), as a lumped derivative set does. */
struct hf_linear {
	double Yv, Yr, Nv, Nr, Yd, Nd; /* [-] */
	double stability;              /* [-] Yv Nr - Nv Yr: > 0 is straight-line stable (with Yvdot, Nrdot < 0) */
};
void hf_linear_derivatives(const struct hf_model *m, const void *ws, double u, double n, double L, double rho,
                           struct hf_linear *out);

/* Propeller and resistance of the ship, shared by the back-ends that use a screw. */
struct hf_drive {
	struct prop_curve curve; /* open-water curve */
	struct resist_hull res;  /* resistance */
	double d;                /* [m] propeller diameter */
	double w;                /* [-] wake fraction */
	double t;                /* [-] thrust deduction */
	double rho;              /* [kg/m^3] */
	double km;               /* [-] Brix slipstream factor */
	double beta_w;           /* [rad] windmilling pitch angle of a trailing shaft (prop_windmill_beta) */
};

/* The twin units of a ship, for the back-ends that place each screw and rudder: count and
 * y of the screws and of the rudders (+ to port; index HF_PORT, HF_STARBOARD). */
struct hf_units {
	int screws;      /* [-] 1 or 2 */
	double yp[2];    /* [m] screws' y, ship axes */
	double yr[2];    /* [m] rudders' y, ship axes */
};
void hf_units_init(struct hf_units *u, const struct ship_def *sd);

/* Screw k of the input: the surge speed at its shaft u - r y_k [m/s] (*uk), and its shaft
 * speed [1/s]: the ordered n, or, when its shaft is lost (in->trail), the windmilling
 * speed of the axial inflow uk (1 - w) at beta_w [rad] (prop_windmill_rpm, diameter d [m]).
 * docs/theory/propulsion.md eq. 9-10. */
double hf_screw(const struct hf_input *in, const struct hf_units *un, int k, double w, double beta_w, double d,
                double *uk);

/* Rudder k's angle [rad] for the input: delta, or delta_held when that rudder is held. */
double hf_rudder_angle(const struct hf_input *in, int k);

/* Fills the drive of a ship; wake and thrust deduction from Holtrop (1984) at the
 * nominal speed where the ship file leaves them out. */
void hf_drive_init(struct hf_drive *d, const struct ship_def *sd);

/* Thrust [N] at surge speed u and shaft speed n; *ct: the thrust loading coefficient
 * T/(1/2 rho va^2 pi D^2/4) for the slipstream (0 when va = 0). */
double hf_drive_thrust(const struct hf_drive *d, double u, double n, double *ct);

/* Torque [N m] of the screw at surge speed u and shaft speed n (+ as the engine turns it
 * ahead), open water (relative rotative efficiency 1). */
double hf_drive_torque(const struct hf_drive *d, double u, double n);

#endif
