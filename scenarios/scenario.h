/*
 * scenario.h - scenario files: two ships (each a ship file with overrides), their
 * start, autopilots and failures, the environment, the UNREP settings and the outputs.
 *
 * Layer 6 (scenarios). Every value of a loaded scenario is addressable by a dotted path
 * (`ships.A.rudder.max_angle`, `unrep.clearance`) through scenario_schema, which is how
 * --set, studies and sweeps change it. The format is documented in docs/input-files.md
 * with an annotated example. Must not print; nothing half-loaded reaches the caller.
 */
#ifndef SCENARIO_H
#define SCENARIO_H

#include "../sim/ab.h"
#include "../sim/ctl.h"
#include "../sim/shipdef.h"
#include "schema.h"
#include "shipfile.h"

#define SCENARIO_MAX_SHIPS 2

enum scenario_role { ROLE_FREE = 0, ROLE_OVERTAKING, ROLE_OVERTAKEN, ROLE_APPROACH, ROLE_GUIDE };

enum scenario_side { SCENARIO_PORT = 0, SCENARIO_STARBOARD = 1 };

/* Where a ship starts, in earth axes (x north when compass courses are used, y to port
 * of x, i.e. west; heading ccw from x), or by relation to the other ship as a bridge team
 * gives it (docs/scenarios.md, "Placing the ships"): then x, y (and the heading, unless
 * given) are derived by scenario_place. */
struct scenario_initial {
	double x;        /* [m] earth */
	double y;        /* [m] earth */
	double heading;  /* [rad] ccw from the earth x axis */
	double speed;    /* [m/s] steady forward speed at t = 0 */
	double course;   /* [rad] compass course, clockwise from north (the earth x axis); NaN: heading given */
	char relative_to[SCHEMA_KEYLEN]; /* the other ship's name; "": placed by x, y */
	double clearance;  /* [m] hull to hull laterally, square to the other's heading; NaN: separation given */
	double separation; /* [m] centreline to centreline laterally; NaN: clearance given */
	int side;          /* enum scenario_side: on which side of the other ship */
	double stagger;    /* [m] midship ahead (+) or astern (-) of the other's midship, along its heading */
	int same_heading;  /* [-] 1: the heading is the other ship's (none given) */
};

struct scenario_ship {
	char id[SCHEMA_KEYLEN];     /* the name under ships: (first member: the dict key) */
	char file[256];             /* the ship file, resolved against the scenario's folder */
	int role;                   /* enum scenario_role */
	struct scenario_initial init;
	struct ctl_def ctl;
	struct ctl_failures fail;
	struct ship_def ship;       /* the ship file with the overrides of this entry applied */
	char init_file[256];        /* where `initial:` was written (for errors found later, e.g. an
	                               overlap at the start); "" when unknown */
	int init_line, init_col;    /* [-] its 1-based line and column */
};

/* Regular incident waves (docs/theory/seakeeping.md). */
struct scenario_waves {
	int enabled;     /* [-] 1 when a waves: block is given */
	double amplitude;/* [m] */
	double length;   /* [m] wave length; NaN: from length_ratio or period */
	double length_ratio; /* [-] wave length / lpp of the first ship; NaN: from length or period */
	double period;   /* [s] wave period (deep water); NaN: from length or length_ratio */
	double heading;  /* [rad] the seed's wave angle eta: the waves travel towards the earth direction -eta
	                    (ccw from earth x), so a ship heading psi meets them at chi = eta + psi
	                    (180 deg: head seas for heading 0; 90 deg: from the port beam) */
};

enum scenario_spectrum { SCENARIO_SPEC_JONSWAP = 0, SCENARIO_SPEC_ITTC = 1 };
struct scenario_sea {
	int enabled;     /* [-] 1 when a sea: block is given */
	int spectrum;    /* enum scenario_spectrum */
	double hs;       /* [m] significant wave height */
	double tp;       /* [s] peak period */
	double gamma;    /* [-] JONSWAP peak enhancement */
	double heading;  /* [rad] mean wave angle, as waves.heading */
	double spreading;/* [-] exponent s of the cos^2s spreading; 0: long-crested */
};

/* How the mean wave loads enter the manoeuvring (docs/theory/waves.md). */
struct scenario_wave_loads {
	int headings;    /* [-] encounter angles of each ship's table over the full circle */
	int speeds;      /* [-] speeds of the table, 0 to speed_max */
	double speed_max;/* [m/s] top speed of the table; NaN: 1.25 times the fastest ship's start or nominal speed */
};

struct scenario_env {
	double depth;    /* [m] water depth; NaN: deep water */
	struct scenario_waves waves;
	struct scenario_sea sea;
	struct scenario_wave_loads wave_loads;
};

struct scenario_interaction {
	int enabled;     /* [-] Newman-Tuck sway force and yaw moment between the ships */
	int surge;       /* [-] include the surge interaction force */
};

struct scenario_output {
	double dt;            /* [s] sampling interval of the time series */
	double outline_every; /* [s] interval of hull outlines drawn on trajectory plots */
	int stop_at_contact;  /* [-] end the run at the first hull contact */
};

/* The limits a run is judged by (docs/theory/safety.md §6); NaN: not judged. */
struct scenario_safety {
	double min_clearance;   /* [m] least hull-to-hull clearance; a failure's time to react ends below it (0: contact) */
	double rudder_margin;   /* [-] least 1 - max|rudder|/limit of every ship before a failure; NaN: not judged */
	double time_to_react;   /* [s] least time from a failure until the clearance falls below min_clearance; NaN: not judged */
	int given;              /* [-] a safety: block was written (min_clearance is then judged too) */
};

/* A planning study of the scenario (docs/studies.md): what it varies, what it must hold
 * in which cases, and how it searches. The values of `vary` are texts until the study
 * reads them with the dimension of their path's field (the loader checks them). */
#define STUDY_MAX_VARS 8
#define STUDY_MAX_WINDOWS 4
#define STUDY_MAX_PERTURB 4
#define STUDY_TEXT 48
struct study_var {
	char path[128];          /* a scenario field, as --set takes it */
	char from[STUDY_TEXT];   /* its lower bound, with its unit ("10 m") */
	char to[STUDY_TEXT];     /* its upper bound */
	char start[STUDY_TEXT];  /* where the search starts; "": the scenario's value */
	double lo, hi, x0;       /* [SI] the same, read by the loader (x0 NaN: the scenario's) */
	int line, col;           /* [-] where the entry is written (for later errors); 0: --set */
};
/* A failure at any instant of a window: the case whose worst instant the study finds. */
struct study_window {
	char ship[SCHEMA_KEYLEN]; /* the ship that fails */
	int kind;                /* failure_kind (sim/failure.h): rudder_jam, hard_over, engine_loss, gyro_fault, helm_delay */
	double from, to;         /* [s] the window; NaN: while alongside (UNREP) or around the passage (overtaking) */
	double step;             /* [s] spacing of the instants tried before refining; NaN: a tenth of the window, <= 30 s */
	int side;                /* enum ctl_side: a hard over's side */
	double angle;            /* [rad] a jam's angle; NaN: where the rudder is */
};
/* A scenario field perturbed both ways: the design must hold in both. */
struct study_perturb {
	char path[128];
	char by[STUDY_TEXT];     /* the change, with its unit ("0.5 kn") */
	double delta;            /* [SI] the same */
};
struct scenario_study {
	int given;               /* [-] a study: block was written */
	char kind[24];           /* the study (opt/study.c's registry: clearance, gains, disengage); "": the command's */
	char backend[24];        /* the optimiser (opt/backend.c's registry); "": the kind's */
	char file[256];          /* where the block is written, "" when not in a file */
	int line, col;           /* [-] its position (for the errors the study finds) */
	size_t nvars;
	struct study_var var[STUDY_MAX_VARS];
	double margin;           /* [m] least hull-to-hull clearance in every case */
	double rudder_margin;    /* [-] least rudder margin in the nominal case; NaN: none */
	double reaction_time;    /* [s] after a failure the clearance stays above the margin at least this long; NaN: none */
	double max_error;        /* [m] UNREP: largest RMS clearance error alongside; NaN: none */
	double horizon;          /* [s] a failure's run is followed this long; NaN: the kind's (UNREP 600 s, else to the end) */
	size_t nwindows;
	struct study_window window[STUDY_MAX_WINDOWS];
	int windows_given;       /* [-] `failures:` was written (an empty list: no failure case) */
	size_t nperturb;
	struct study_perturb perturb[STUDY_MAX_PERTURB];
	double w_track;          /* [1/rad^2] gains: weight of the mean square heading error */
	double w_rudder;         /* [s^2/rad^2] gains: weight of the mean square rudder rate */
	double step;             /* [rad] gains: the course change of each tuned ship's autopilot step case; 0: none */
	double step_time;        /* [s] gains: the length of that case */
	double recommend;        /* [m] clearance: the recommended value keeps this much more than the margin */
	int max_evals;           /* [-] budget in evaluations of the objective */
	double max_time;         /* [s] budget in wall time */
	int starts;              /* [-] multi-start: local searches from this many starting points */
	int seed;                /* [-] of the starting points and the stochastic back-ends */
	double tol;              /* [-] relative tolerance of the design variables */
	char gradient[24];       /* Ipopt: "differences" ("": the same) */
};

/* What `abeam plan` computes beside the nominal run and the minimum safe separation
 * (docs/plan.md). */
#define PLAN_SPEEDS 8
#define PLAN_SEAS 8
struct scenario_plan {
	size_t nspeeds;
	double speeds[PLAN_SPEEDS]; /* [m/s] the envelope's speeds of the guide (overtaken ship); none: the default */
	int envelope;               /* [-] the safe envelope against speed */
	size_t nwave_heights;
	double wave_heights[PLAN_SEAS]; /* [m] the sea envelope's Hs (sea state) or wave heights 2 zeta_a (regular
	                                   waves), 0 for calm water; none: the default */
	size_t nwave_angles;
	double wave_angles[PLAN_SEAS];  /* [rad] the sea envelope's wave angles eta (as environment.waves.heading);
	                                   none: the default */
	int sea_envelope;           /* [-] the safe envelope against the wave height and the wave angle (waves or a sea) */
	int emergency;              /* [-] the time left after a rudder failure, by separation */
	int disengage;              /* [-] UNREP: the breakaway study */
	double tol;                 /* [-] the envelope's studies' tolerance */
	size_t nreactions;          /* the crew's reactions assumed for a failing ship that has none */
	struct ctl_reaction reaction[CTL_MAX_REACTIONS];
	int reactions_given;        /* [-] `reactions:` was written (an empty list: assume none) */
};

#define SCENARIO_MAX_WARNINGS 8

struct scenario {
	char name[64];
	char description[512];
	double duration;      /* [s] */
	size_t nships;
	struct scenario_ship ships[SCENARIO_MAX_SHIPS];
	struct scenario_env env;
	struct scenario_interaction inter;
	int has_unrep;        /* [-] an unrep: block was given */
	struct ctl_unrep unrep;
	struct scenario_output out;
	struct scenario_safety safety;
	struct scenario_study study;
	struct scenario_plan plan;
	/* What the loader accepted but doubts, with positions: a speed or depth outside the
	 * range the theories were made for (docs/hostile-inputs.md). status is AB_OK. */
	int nwarnings;
	ab_error warnings[SCENARIO_MAX_WARNINGS];
};

enum scenario_file_kind { SCENARIO_FILE_SHIP = 0, SCENARIO_FILE_SCENARIO = 1 };

/* Derives the starts of the ships placed by relation to the other (their x, y and, when
 * they give none, heading) from the other's start and both beams: a lateral offset of
 * separation, or clearance + (B1 + B2)/2, to the side given, and the stagger along the
 * other's heading. Called by the loader and after a study changes a field (design_apply);
 * pure. */
void scenario_place(struct scenario *sc);

/* Loads a scenario, applying the --set overrides to the file's tree first. */
AB_NODISCARD ab_status scenario_load(const char *path, const struct shipfile_set *sets, size_t nsets,
                                     struct scenario *out, ab_error *err);

/* As scenario_load, reporting every independent error of the scenario file at once
 * (each added to all, which may be NULL; *err holds the first, and all holds at least it
 * on failure; see schema_bind_all and shipfile_load_all). A
 * ship file an entry names stops at its first error, as does every check across fields,
 * which runs only when every field passed. */
AB_NODISCARD ab_status scenario_load_all(const char *path, const struct shipfile_set *sets, size_t nsets,
                                         struct scenario *out, struct schema_errors *all, ab_error *err);

/* Whether path is a ship file or a scenario, from its top-level keys. */
AB_NODISCARD ab_status scenario_sniff(const char *path, int *kind, ab_error *err);

/* The ship with this id, or NULL. */
struct scenario_ship *scenario_ship_by_id(struct scenario *sc, const char *id);

/* The regular waves' length [m] and, when omega is not NULL, their frequency *omega
 * [rad/s], deep water (omega^2 = g k: docs/theory/waves.md eq. 1), from the one of
 * length, length_ratio (times the first ship's lpp) and period that the waves: block
 * gives; NaN (both) without one. */
double scenario_wave_length(const struct scenario *sc, double *omega);

extern const schema scenario_schema;

#endif
