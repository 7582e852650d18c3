/*
 * ctl.h - what a ship's controllers are told: the control-law interface and its
 * registry, each law's settings described by its own table, the joint UNREP settings and
 * the injected failures, as plain data in SI units.
 *
 * Layer 4 (control). A control law is one const table (struct ctl_law) in its own file
 * and one line in sim/ctl_registry.c: its name, its settings (keys, units, defaults,
 * ranges, docs: the scenario loader builds the `controller:` schema from them), what it
 * needs (the other ship, the unrep: block), the sizes of its settings and of its memory,
 * and its functions. The world runs it; one conformance test runs every registered law
 * (docs/adding.md). Angles in rad, + counter-clockwise seen from above (heading) and +
 * to starboard-turning (rudder). Must not know how the ships are integrated.
 */
#ifndef CTL_H
#define CTL_H

#include <stddef.h>

#include "ship.h"

#define CTL_NAME 24            /* bytes of a law's name */
#define CTL_MAX_LEGS 16        /* course changes of one ship */
#define CTL_SETTINGS_BYTES 128 /* a law's own settings struct (the largest: LOS, 56 bytes) */
#define CTL_MEM_BYTES 128      /* a law's own memory struct (the largest: LOS, 48 bytes) */
#define CTL_MAX_PARAMS 12      /* settings of one law */
#define CTL_MAX_X 4            /* continuous states of a law */
#define CTL_MAX_G 8            /* root functions of a law */

/* The dimension of a setting: exponents of m, kg, s and rad (what the loaders' units
 * check against). */
struct ctl_dim {
	signed char m, kg, s, rad; /* [-] exponents */
};
#define CTL_DIM_NONE {0, 0, 0, 0}
#define CTL_DIM_LENGTH {1, 0, 0, 0}
#define CTL_DIM_TIME {0, 0, 1, 0}
#define CTL_DIM_SPEED {1, 0, -1, 0}
#define CTL_DIM_ANGLE {0, 0, 0, 1}
#define CTL_DIM_ANGRATE {0, 0, -1, 1}
#define CTL_DIM_PER_SPEED {-1, 0, 1, 0}
#define CTL_DIM_PER_LENGTH {-1, 0, 0, 0}

enum ctl_param_type { CTL_P_QTY = 0, CTL_P_ENUM = 1 };
enum ctl_param_flags {
	CTL_P_NAN_DEFAULT = 1u << 0, /* absent means NaN: the law decides (e.g. the initial heading) */
	CTL_P_POSITIVE = 1u << 1     /* the value must be > 0 */
};

/* One setting of a law (or of every law: ctl_common_params), as a key of the scenario's
 * `controller:` block. */
struct ctl_param {
	const char *key;          /* key in the file */
	int type;                 /* enum ctl_param_type: a double, or an int indexing names */
	size_t offset;            /* [-] of the value in its struct (the law's settings, or ctl_def) */
	struct ctl_dim dim;       /* quantities */
	unsigned flags;           /* enum ctl_param_flags */
	double def;               /* [SI] default (enumerations: the index) */
	double min, max;          /* [SI] accepted range, min <= value <= max; min = max: none */
	const char *const *names; /* enumerations: NULL-terminated */
	const char *doc;          /* one line for the reference and the errors */
};

/* Table entries (S: the struct the value lives in). */
#define CTL_PARAM_QTY(S, k, m, d, fl, dv, lo, hi, txt)                                                           \
	{.key = k, .type = CTL_P_QTY, .offset = offsetof(S, m), .dim = d, .flags = (fl), .def = (dv), .min = (lo), \
	 .max = (hi), .doc = txt}
#define CTL_PARAM_ENUM(S, k, m, nm, dv, txt) \
	{.key = k, .type = CTL_P_ENUM, .offset = offsetof(S, m), .names = nm, .def = (dv), .doc = txt}

/* One ship's autopilot: the law's name, the settings every law shares (gains, speed
 * order, course changes) and the law's own settings. ctl_def_init fills it with a law's
 * defaults; the scenario loader from the file. */
struct ctl_def {
	char law[CTL_NAME];   /* name of the control law (sim/ctl_registry.c) */
	double kp;            /* [-] rudder per heading error (rad/rad) */
	double kd;            /* [s] rudder per yaw rate (rad per rad/s) */
	double speed;         /* [m/s] ordered speed held on rpm; NaN: initial speed */
	double speed_kp;      /* [s/m] shaft order per speed error, as a fraction of max rpm */
	double speed_ki;      /* [1/m] the same per accumulated speed error (integral) */
	size_t nlegs;         /* course changes ordered (laws with CTL_COURSE_CHANGES) */
	size_t nlegs_to;      /* entries of leg_course (the file's count; equal to nlegs) */
	double leg_time[CTL_MAX_LEGS];   /* [s] when each is ordered, increasing */
	double leg_course[CTL_MAX_LEGS]; /* [rad] the new heading (PD) or track direction (LOS), earth, ccw */
	double leg_rate;      /* [rad/s] rate the ordered course swings to each new one; 0: a step */
	_Alignas(double) unsigned char settings[CTL_SETTINGS_BYTES]; /* the law's own settings struct */
};

/* The settings every law shares, with their defaults (offsets into struct ctl_def). */
extern const struct ctl_param ctl_common_params[];
extern const size_t ctl_common_nparams;

/* The law's settings struct inside a ctl_def (type T, declared in the law's file). */
#define CTL_SETTINGS(T, d) ((const T *)(const void *)(d)->settings)

/* What a bridge team does after a failure (docs/theory/safety.md §5). */
enum ctl_action {
	CTL_ACT_HAND_STEERING = 0,  /* steering taken over (hand or emergency steering): the rudder obeys again, at rate */
	CTL_ACT_COUNTER_RUDDER = 1, /* steering taken over, the rudder put to `rudder` away from the other ship and held */
	CTL_ACT_STOP_ENGINE = 2,    /* the engine stopped: the shaft runs down */
	CTL_ACT_BREAKAWAY = 3,      /* emergency breakaway: steer `offset` away from the other ship's heading, `speed` more */
	CTL_ACT_HOLD_COURSE = 4,    /* the guide holds the course it is on (PD on the heading then) */
	CTL_ACT_TURN_AWAY = 5,      /* turn `offset` away from the other ship (PD on the heading then, offset) */
	CTL_ACT_CRASH_STOP = 6      /* full astern while the ship makes headway, then the engine stopped */
};
extern const char *const ctl_action_names[]; /* as in scenario files, NULL-terminated */

struct ctl_reaction {
	int action;     /* enum ctl_action */
	double delay;   /* [s] after the ship's first failure */
	double rate;    /* [-] hand steering: the gear's rate limit times this (emergency steering is slower) */
	double rudder;  /* [rad] counter-rudder: the angle, + away from the other ship */
	double offset;  /* [rad] breakaway, turn away: heading offset away from the other ship */
	double speed;   /* [m/s] breakaway: speed added to the ship's speed then */
};

/* Which way a steering gear fails hard over. */
enum ctl_side { CTL_SIDE_TOWARD = 0, CTL_SIDE_AWAY = 1, CTL_SIDE_PORT = 2, CTL_SIDE_STARBOARD = 3 };
extern const char *const ctl_side_names[]; /* "toward", "away", "port", "starboard" */

#define CTL_MAX_REACTIONS 4

/* Injected failures of one ship and the crew's reactions; NaN times mean "never"
 * (ctl_failures_none). The first failure of the ship starts the reactions' clock. */
struct ctl_failures {
	double rudder_jam_time;  /* [s] the rudder stops moving */
	double rudder_jam_angle; /* [rad] angle it jams at (the gear drives it there); NaN: wherever it is */
	double hard_over_time;   /* [s] the steering gear runs the rudder hard over, and it stays there */
	int hard_over_side;      /* enum ctl_side: toward the other ship (the usual worst case), away, port, starboard */
	double engine_loss_time; /* [s] the shaft speed decays to zero */
	double gyro_fault_time;  /* [s] the heading reference fails: the autopilot steers by a wrong heading */
	double gyro_error;       /* [rad] NaN: it sticks at the heading of that time; else it reads this much more (+ ccw) */
	double helm_delay_time;  /* [s] from then on the rudder orders reach the steering gear late */
	double helm_delay;       /* [s] by this much: the mean delay of a three-stage lag (docs/theory/safety.md §5) */
	double shaft_loss_time;  /* [s] twin screws: one shaft is lost, its screw trails (windmills); NaN: never */
	int shaft_loss_which;    /* [-] which: 0 port, 1 starboard (HF_PORT, HF_STARBOARD) */
	double one_rudder_jam_time;  /* [s] twin rudders: one jams, the other still follows the order; NaN: never */
	int one_rudder_jam_which;    /* [-] which: 0 port, 1 starboard */
	double one_rudder_jam_angle; /* [rad] the angle it is held at; NaN: where it is */
	double rudder_loss_time; /* [s] twin rudders: one is lost (no force); NaN: never */
	int rudder_loss_which;   /* [-] which: 0 port, 1 starboard */
	size_t nreactions;       /* [-] reactions, in the order of their delays */
	struct ctl_reaction reaction[CTL_MAX_REACTIONS];
	struct ctl_reaction one; /* the loader's: a single `reaction:` (copied into reaction[0]) */
};

/* No failure, no reaction. */
void ctl_failures_none(struct ctl_failures *f);

/* The joint UNREP controller of the approach ship (docs/theory/control.md §4). */
enum ctl_accel_law { CTL_ACCEL_SEED = 0, CTL_ACCEL_SMOOTH = 1 };
struct ctl_unrep {
	double clearance;        /* [m] desired hull-to-hull lateral clearance alongside */
	double station;          /* [m] desired stagger, + approach ship ahead of the guide */
	double decel_distance;   /* [m] longitudinal separation at which slowing starts */
	double decel_speed;      /* [m/s] relative speed there (PERS = distance / speed^2) */
	double disengage_time;   /* [s] t_des: when the approach ship starts to accelerate */
	double end_time;         /* [s] t_end of the acceleration law; NaN: the run's duration */
	double delta_u;          /* [m/s] speed added by the acceleration law */
	double cap;              /* [-] largest speed as a multiple of the speed alongside */
	int accel_law;           /* enum ctl_accel_law */
	double breakaway_speed;  /* [m/s] relative speed at which the breakaway starts */
	double breakaway_offset; /* [rad] heading offset away from the guide during breakaway */
};

/* Everything a law is configured with, for the ship it steers. */
struct ctl_cfg {
	struct ctl_def def;        /* autopilot, speed order, the law's settings */
	struct ctl_unrep unrep;    /* joint UNREP controller (laws with CTL_NEEDS_UNREP) */
	int self;                  /* [-] index of the ship steered */
	int other;                 /* [-] index of the other ship, -1 when alone */
	double x0, y0, psi0, u0;   /* [m, m, rad, m/s] start */
	double n0;                 /* [1/s] steady shaft speed at the start */
	double side;               /* [-] +1 when the ship starts to port of the other, -1 to starboard */
	double delta0;             /* [rad] rudder of the steady straight course at the start */
};

/* What a law may look at: time and every ship's state. */
struct ctl_view {
	double t;                               /* [s] */
	int nships;
	const double *x[2];                     /* [SI] ship states, SHIP_NX each */
	const struct ship_model *model[2];
};

/* Course keeping's discrete state, shared by the laws that steer a course of their own:
 * the course changes passed and the divergence watch. Part of those laws' memory. */
struct ctl_course {
	int leg;           /* [-] course changes passed (0: the initial course) */
	double leg_x;      /* [m] earth x of the ship when the last course change was ordered */
	double leg_y;      /* [m] earth y of the same */
	double leg_t;      /* [s] time of the last course change */
	double leg_from;   /* [rad] ordered course just before it */
	double leg_u;      /* [m/s] the ship's speed over ground then (the radius of a swung turn's arc) */
	int diverged;      /* [-] 1 once the heading error passed CTL_DIVERGENCE (recorded once) */
	double t_diverged; /* [s] when */
};

/* Something a law wants recorded when one of its roots fires. */
struct ctl_note {
	char kind[24];     /* e.g. "heading_change", "rudder_reversal", "yaw_check", "phase" */
	double value;      /* [SI] kind-specific */
	char text[96];     /* for people */
};

/* What a law needs and takes (struct ctl_law.needs). */
enum ctl_needs {
	CTL_NEEDS_OTHER = 1u << 0,    /* steers relative to a second ship */
	CTL_NEEDS_UNREP = 1u << 1,    /* reads the scenario's unrep: block */
	CTL_NEEDS_APPROACH = 1u << 2, /* only for the ship with role approach */
	CTL_COURSE_CHANGES = 1u << 3, /* takes ordered course changes */
	CTL_PROGRAM = 1u << 4         /* a standard maneuver's rudder program (abeam maneuver) */
};

/* The standard maneuvers' programs (IMO MSC.137(76)): ctl_turn_law, ctl_zigzag_law,
 * ctl_stop_law (the full astern stopping test). */
enum ctl_program_kind { CTL_PROG_TURN = 0, CTL_PROG_ZIGZAG = 1, CTL_PROG_STOP = 2 };

/* What on_root reports. */
enum ctl_root_flags {
	CTL_ROOT_NOTE = 1,  /* note is filled: worth recording */
	CTL_ROOT_SWITCH = 2 /* the law's discrete state changed its orders: the integrator restarts */
};

struct ctl_law {
	const char *name;               /* as in scenario files (`controller.type`) */
	const char *doc;                /* one line for the reference and --help */
	unsigned needs;                 /* enum ctl_needs */
	const struct ctl_param *params; /* the law's own settings (offsets into its settings struct) */
	size_t nparams;                 /* [-] <= CTL_MAX_PARAMS */
	size_t settings_size;           /* [bytes] of its settings struct, <= CTL_SETTINGS_BYTES */
	size_t mem_size;                /* [bytes] of its memory struct, <= CTL_MEM_BYTES */
	int nx;                         /* [-] continuous states (integrators) */
	int ng;                         /* [-] root functions */
	/* Settings that cannot go together (ranges are checked from params already): 0, or
	 * 1 with the key at fault and why. has_other: a second ship exists. May be NULL. */
	int (*check)(const struct ctl_def *d, int has_other, const char **key, char *why, size_t n);
	/* The law's states and memory (mem_size bytes, zeroed) at the start. */
	void (*start)(const struct ctl_cfg *c, const struct ctl_view *v, double *xc, void *mem);
	/* Orders for the ship and the rates of the law's own states. */
	void (*orders)(const struct ctl_cfg *c, const struct ctl_view *v, const double *xc, const void *mem,
	               struct ship_orders *o, double *dxc);
	/* Root functions g[0..ng-1]; an event is a sign change. NULL when ng = 0. */
	void (*roots)(const struct ctl_cfg *c, const struct ctl_view *v, const double *xc, const void *mem, double *g);
	/* Root `which` fired (dir +1 rising, -1 falling): enum ctl_root_flags. NULL when ng = 0. */
	int (*on_root)(const struct ctl_cfg *c, const struct ctl_view *v, double *xc, void *mem, int which, int dir,
	               struct ctl_note *note);
};

extern const struct ctl_law ctl_turn_law;
extern const struct ctl_law ctl_zigzag_law;
extern const struct ctl_law ctl_stop_law;
extern const struct ctl_law ctl_pd_law;
extern const struct ctl_law ctl_none_law;
extern const struct ctl_law ctl_los_law;
extern const struct ctl_law ctl_unrep_law;

/* All registered laws, NULL-terminated (sim/ctl_registry.c: the conformance test, the
 * loader's `controller.type` names and look-up). */
extern const struct ctl_law *const ctl_laws[];

/* The law of a name, or NULL. */
const struct ctl_law *ctl_law_find(const char *name);

/* d for law: its name, the shared settings' defaults, the law's settings' defaults, no
 * course changes. */
void ctl_def_init(struct ctl_def *d, const struct ctl_law *law);

/* Sets the law's setting `key` in d (programmatic configurations: maneuvers, tests);
 * AB_EUSAGE when the law has no such setting or the value is out of its range. */
AB_NODISCARD ab_status ctl_param_set(struct ctl_def *d, const struct ctl_law *law, const char *key, double value,
                                     ab_error *err);

/* Name of an UNREP phase (the `value` of its "phase" events). */
const char *ctl_unrep_phase_name(int phase);

/* Course changes (docs/theory/control.md §4): the root that fires at the next one's time
 * (1 when none is left), and its handling: the leg advances, the ship's position is kept
 * as the new track's origin, and the note says so (a CTL_ROOT_* flag set). */
double ctl_leg_root(const struct ctl_def *d, const struct ctl_course *k, double t);
int ctl_leg_note(const struct ctl_cfg *c, const struct ctl_view *v, struct ctl_course *k, int dir,
                 double course_now, struct ctl_note *note); /* course_now [rad]: the law's ordered course */
/* The ordered course at time t after k->leg > 0 changes: the new course, reached from
 * the old at the rate leg_rate (docs/theory/control.md §4). */
double ctl_leg_course(const struct ctl_def *d, const struct ctl_course *k, double t);
/* Its rate [rad/s]: +-leg_rate while the ordered course swings, else 0. The course
 * keepers damp the yaw rate relative to it (the turn's feed-forward). */
double ctl_leg_course_rate(const struct ctl_def *d, const struct ctl_course *k, double t);

/* Heading change to starboard since psi0 [rad]: psi0 - psi (abeam's heading is ccw). */
double ctl_heading_change(double psi0, double psi);

/* Heading error past which a course-keeping law has lost its ship (a "divergence"
 * event: gains that make the loop unstable, a jammed rudder hard over). */
#define CTL_DIVERGENCE (60.0 * AB_DEG)

/* The divergence root of a course-keeping law and its note (shared by PD, LOS, UNREP):
 * recorded once (CTL_ROOT_NOTE), never a switch of the orders. */
double ctl_divergence_root(double psi_d, double psi);
int ctl_divergence_note(struct ctl_course *k, double t, double psi_d, double psi, int dir, struct ctl_note *note);

/* Smallest signed angle equal to a modulo 2 pi, in [-pi, pi). */
double ctl_ssa(double a);

/* The speed loop on the shaft: feed-forward from the ship's steady propulsion curve at
 * u_ref, plus d->speed_kp and d->speed_ki (fractions of max rpm per m/s and per m) on
 * the error and its integral. *dinteg receives the integral's rate with back-calculation
 * anti-windup (Astrom & Hagglund 1995, §3.5): the part of the order the shaft cannot
 * follow bleeds the integral off with a 10 s tracking time, continuously, so that the
 * integrator never chatters at a limit. docs/theory/control.md §2. */
double ctl_speed_order(const struct ship_model *m, const struct ctl_def *d, double u_ref, double u, double integ,
                       double *dinteg);

/* Cross-track error [m] of a ship at (x, y) from the track through (xk, yk) with
 * direction dir: + when the ship is to port of it. */
double ctl_cross_track(double xk, double yk, double dir, double x, double y);

/* Cross-track error of ship c->self from the line that runs parallel to the other
 * ship's centreline at `clearance` [m] hull to hull (on the side it started on), and the
 * line's direction. */
double ctl_relative_track(const struct ctl_cfg *c, const struct ctl_view *v, double clearance, double *dir);

/* Desired heading of lookahead / integral LOS and the ILOS integral's rate. */
double ctl_los_heading(double dir, double ye, double yint, double lookahead, double kappa);
double ctl_ilos_rate(double ye, double yint, double lookahead, double kappa);

/* The LOS guidance settings shared by the laws that follow a track (LOS, UNREP). */
enum ctl_los_mode { CTL_LOS_SEED = 0, CTL_LOS_LOOKAHEAD = 1, CTL_LOS_INTEGRAL = 2 };
extern const char *const ctl_los_names[]; /* "seed", "lookahead", "integral" */
struct ctl_guidance {
	int mode;         /* enum ctl_los_mode */
	double lookahead; /* [m] LOS lookahead distance */
	double kappa;     /* [m/s] integral LOS gain (y_int is in s: d y_int/dt is dimensionless) */
};
/* Their table entries, for a settings struct S with a struct ctl_guidance member g, with
 * the law's defaults: dmode (enum ctl_los_mode), dlook [m] (lookahead), dkappa [m/s]. */
#define CTL_GUIDANCE_PARAMS(S, g, dmode, dlook, dkappa)                                                        \
	CTL_PARAM_ENUM(S, "los", g.mode, ctl_los_names, dmode,                                                   \
	               "LOS law: `seed` (bearing from the way point), `lookahead`, `integral`"),                 \
	CTL_PARAM_QTY(S, "lookahead", g.lookahead, CTL_DIM_LENGTH, 0, dlook, 0.0, 1e5, "LOS lookahead distance"), \
	CTL_PARAM_QTY(S, "kappa", g.kappa, CTL_DIM_SPEED, 0, dkappa, 0.0, 10.0,                                  \
	              "integral LOS gain (the integral state is in seconds)")

/* The ordered speed of a law: d->speed, or the initial speed. */
double ctl_speed_ref(const struct ctl_cfg *c);

#endif
