/*
 * failure.h - what has failed on a ship and what its crew has done about it: the
 * discrete state the world keeps for each ship, and how it changes the ship's orders,
 * the heading its autopilot sees, and the steering gear.
 *
 * Layer 5 (world). Pure functions of plain structs; the world calls them at the roots
 * of the failure and reaction times and in every evaluation (docs/theory/safety.md §5).
 * Must not integrate, allocate, or know the control laws beyond struct ctl_law's orders.
 */
#ifndef FAILURE_H
#define FAILURE_H

#include "ctl.h"

/* The failures, as bits of struct failure_state.active and as the kinds of their events. */
enum failure_kind {
	FAILURE_JAM = 0,    /* "rudder_jam" */
	FAILURE_HARD_OVER,  /* "hard_over" */
	FAILURE_ENGINE,     /* "engine_loss" */
	FAILURE_GYRO,       /* "gyro_fault" */
	FAILURE_HELM,       /* "helm_delay" */
	FAILURE_SHAFT,      /* "shaft_loss": one of two shafts */
	FAILURE_ONE_JAM,    /* "one_rudder_jam": one of two rudders */
	FAILURE_RUDDER_LOSS, /* "rudder_loss": one of two rudders */
	FAILURE_NKINDS
};

/* How the ship is steered and driven once the crew has reacted. */
enum failure_steer { FAILURE_STEER_LAW = 0, FAILURE_STEER_HEADING = 1, FAILURE_STEER_RUDDER = 2 };
enum failure_speed { FAILURE_SPEED_LAW = 0, FAILURE_SPEED_ORDERED = 1, FAILURE_SPEED_ASTERN = 2 };

#define FAILURE_HELM_STAGES 3 /* lags in series of the delayed helm (docs/theory/safety.md §5) */

struct failure_state {
	double t_first;      /* [s] the ship's first failure; NaN: none yet */
	unsigned begun;      /* [-] bit k: failure k has happened (each happens once) */
	unsigned active;     /* [-] bit k: failure k in force (a reaction may end it) */
	unsigned reacted;    /* [-] bit k: reaction k has begun */
	double rudder_hold;  /* [rad] where a jam with an angle or a hard over holds the rudder; NaN: where it stopped */
	double gyro_psi;     /* [rad] the heading a stuck gyro reads; NaN: it reads true plus the error */
	double gyro_error;   /* [rad] what the faulty gyro adds to the true heading */
	int steer;           /* [-] enum failure_steer */
	double steer_value;  /* [rad] the heading (PD) or the rudder ordered */
	double rate_scale;   /* [-] the steering gear's rate limit times this (1; hand steering: less) */
	int speed;           /* [-] enum failure_speed */
	double speed_value;  /* [m/s] the speed ordered */
	double one_hold;     /* [rad] where the jammed one of two rudders is held */
	unsigned trail;      /* [-] bit HF_PORT or HF_STARBOARD: the lost shaft (while shaft_loss is in force) */
	unsigned held;       /* [-] bit of the jammed one of two rudders */
	unsigned gone;       /* [-] bit of the lost one of two rudders */
};

/* The names of the twin units a failure takes (`which:`), index HF_PORT, HF_STARBOARD. */
extern const char *const failure_which_names[]; /* "port", "starboard" */

/* 1 when failure `kind` needs twin screws (shaft_loss) or twin rudders (the others of
 * one of two rudders). */
int failure_needs_twin(int kind);

/* The state of a ship nothing has happened to. */
void failure_init(struct failure_state *s);

/* Name of a failure kind (its events' kind). */
const char *failure_kind_name(int kind);

/* The time failure `kind` of f is due [s] (NaN: never). */
double failure_time(const struct ctl_failures *f, int kind);

/* Failure `kind` begins now (time t, ship state x, side +1 when the ship is to port of
 * the other ship or 0 alone, max_angle the rudder's limit): the state changes, text
 * says what happened for the event, value what its event records. 1 when it began, 0
 * when it had happened already (a failure happens once, even after a reaction ended it). */
int failure_begin(struct failure_state *s, const struct ctl_failures *f, int kind, double t, const double *x,
                  double side, double max_angle, double *value, char *text, size_t n);

/* Reaction k of f begins now: time t, the ship's state x, the other ship's (NULL alone),
 * side as above. text says what the crew does. 1 when it began. */
int failure_react(struct failure_state *s, const struct ctl_failures *f, int k, double t, const double *x,
                  const double *other, double side, char *text, size_t n);

/* The time reaction k is due [s] (NaN: never, or no failure yet). */
double failure_reaction_time(const struct failure_state *s, const struct ctl_failures *f, int k);

/* The heading [rad] the ship's instruments give its autopilot for the true heading psi. */
double failure_sensed_heading(const struct failure_state *s, double psi);

/* The orders after the failures and the reactions, from the law's orders o (changed in
 * place): the crew's steering and speed (a crash stop: full astern while u > 0, then the
 * engine stopped), the delayed helm (helm: its lag states, NULL without), the jammed or
 * hard-over rudder, the stopped engine. c, m, x: the ship's
 * autopilot settings, model and state (x true; the crew steers by the sensed heading).
 * *helm_cmd (may be NULL): the rudder order that enters the delayed helm. */
void failure_orders(const struct failure_state *s, const struct ctl_cfg *c, const struct ship_model *m,
                    const double *x, const double *helm, struct ship_orders *o, double *helm_cmd);

/* The rates of the delayed helm's lag states for the order cmd [rad] (the law's, or the
 * crew's) and the delay [s]; zero while the failure is not in force. */
void failure_helm_rates(const struct failure_state *s, double delay, double cmd, const double *helm, double *dhelm);

#endif
