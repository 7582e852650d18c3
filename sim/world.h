/*
 * world.h - one or two ships, each with its control law, the loads between them and the
 * environment, integrated as one system by SUNDIALS CVODES with root functions for the
 * events (the laws' switches, failures, hull contact).
 *
 * Layer 5 (world). Lifecycle: world_create (copies the configuration) -> world_restore
 * (optional: branch from a snapshot of another world) or world_set_sensitivities
 * (optional: forward sensitivities to parameters) -> world_advance (in pieces, or
 * world_run to the end; feeds a recorder) -> world_save / world_time / world_state ->
 * world_destroy. A run returns AB_OK, AB_CONTACT (stopped at contact as asked) or AB_ENUM
 * (the integrator failed: the message names the CVODES flag and the time, and the state
 * at the last good step is kept). Must not read files, parse YAML or print.
 */
#ifndef WORLD_H
#define WORLD_H

#include "ab.h"
#include "contact.h"
#include "ctl.h"
#include "failure.h"
#include "nt.h"
#include "ship.h"
#include "shipdef.h"
#include "waves.h"
#include "wload.h"

#define WORLD_MAX_SHIPS 2
#define WORLD_RTOL 1e-7 /* default relative tolerance (docs/theory/integration.md §2) */

/* A ship of the world. */
struct world_ship_cfg {
	struct ship_def def;          /* the ship (copied) */
	double x0, y0, psi0;          /* [m, m, rad] start, earth axes */
	double u0;                    /* [m/s] steady forward speed at the start */
	const struct ctl_law *law;    /* its control law (borrowed const table) */
	struct ctl_cfg ctl;           /* the law's settings (self, other, start filled by the world) */
	struct ctl_failures fail;     /* injected failures */
};

struct world_config {
	int nships;
	struct world_ship_cfg ship[WORLD_MAX_SHIPS];
	double t_end;                 /* [s] */
	double dt_out;                /* [s] sampling interval of the recorder */
	double rtol;                  /* [-] CVODES relative tolerance; 0: WORLD_RTOL */
	int trim;                     /* [-] 1: start each ship on its steady straight course (v, rudder, rpm) */
	int interaction;              /* [-] 0 none, 1 sway force and yaw moment, 2 and the surge force */
	double depth;                 /* [m] water depth for the interaction; NaN: deep */
	const nt_table *table;        /* interaction table of the two hulls (borrowed); NULL: built here */
	int stop_at_contact;          /* [-] 1: the run ends at the first hull contact (AB_CONTACT) */
	struct waves_def waves;       /* the waves (kind WAVES_CALM: none) */
	/* each ship's table of the mean wave loads about its centre of gravity over encounter
	 * angle and forward speed (docs/theory/waves.md), from world_wave_table_create;
	 * borrowed; NULL: built here when there are waves */
	const wload *wave_table[WORLD_MAX_SHIPS];
};

/* One sample of the run. */
struct world_ship_sample {
	double x[SHIP_NX];            /* [SI] state (ship_state_index) */
	struct ship_orders o;         /* what the law ordered */
	struct hf_output f;           /* the back-end's forces */
	struct ship_ext ext;          /* the interaction loads, midship (zero with one ship) */
	struct ship_ext wave;         /* the mean wave loads, midship (zero in calm water) */
};
struct world_sample {
	double t;                     /* [s] */
	int nships;
	struct world_ship_sample s[WORLD_MAX_SHIPS];
	double clearance;             /* [m] signed hull-to-hull distance (two ships; NaN with one) */
	struct contact_result near;   /* the nearest points of the hulls, each in its ship's axes */
};

/* Something that happened, at an exact (root-found) time. */
struct world_event {
	double t;                     /* [s] */
	int ship;                     /* [-] index, -1 for both */
	char kind[24];                /* "heading_change", "rudder_reversal", "yaw_check", "rudder_jam", ... */
	double value;                 /* [SI] kind-specific */
	double x[SHIP_NX];            /* [SI] the ship's state then (ship_state_index) */
	char text[128];               /* for people */
};

struct world_recorder {
	void *ctx;
	void (*sample)(void *ctx, const struct world_sample *s);
	void (*event)(void *ctx, const struct world_event *e);
	int lean;                     /* 1: the samples need no hull forces (world_sample.s[].f stays zero,
	                                 and a sample costs less): what metrics need */
};

/* The whole state of a world at a time: the ships' and the laws' continuous states, the
 * laws' memory, the failures in force, the saturation marks, contact. A failure at t_f
 * branches from the nominal run's snapshot at t_f instead of running from t = 0; the
 * branched run equals the unbranched one to the integrator's tolerance (the integrator
 * restarts there, as it does at every event). Plain data. */
#define WORLD_MAX_X (WORLD_MAX_SHIPS * (SHIP_NX + CTL_MAX_X + FAILURE_HELM_STAGES))
struct world_snapshot {
	double t;                     /* [s] */
	int nships;                   /* [-] */
	int nx;                       /* [-] entries of y in use */
	double y[WORLD_MAX_X];        /* [SI] ship states (SHIP_NX each), then the laws' states */
	_Alignas(double) unsigned char mem[WORLD_MAX_SHIPS][CTL_MEM_BYTES]; /* the laws' memory */
	struct failure_state fs[WORLD_MAX_SHIPS]; /* [-] failures in force, reactions begun */
	int coff[WORLD_MAX_SHIPS];    /* [-] where each law's states are in y */
	int hoff[WORLD_MAX_SHIPS];    /* [-] where each delayed helm's states are in y, -1 without */
	int sat[WORLD_MAX_SHIPS][3];  /* [-] saturation marks in force */
	int contact;                  /* [-] the hulls have touched */
	struct contact_warm warm;     /* supports of the last clearance query */
	char laws[WORLD_MAX_SHIPS][CTL_NAME]; /* the laws it was taken with (a restore checks them) */
};

/* Forward sensitivities of a run to up to WORLD_MAX_SENS parameters of its configuration
 * (docs/theory/integration.md §6): each a double inside struct world_config that the
 * right-hand side reads (a control law's gain), named by its byte offset in it (e.g.
 * offsetof(struct world_config, ship) + i sizeof(struct world_ship_cfg) +
 * offsetof(struct world_ship_cfg, ctl.def.kp)). The sensitivities start at zero and are
 * kept continuous across events: the jumps an event whose time depends on a parameter
 * would add are left out, so they are the derivatives only where the run's path is
 * smooth (no switch or failure whose time moves with the parameters). plus[j] and
 * minus[j] (each may have no callbacks) take the samples at (y +- h[j] s_j, p +- h[j] e_j),
 * s_j = dy/dp_j at the sample's time (points of the linearised trajectory), and every
 * event as it is: a recorder fed with each gives a derivative of what it accumulates by
 * central difference, (M+ - M-)/(2 h[j]), free of integration noise. */
#define WORLD_MAX_SENS 4
struct world_sens {
	int n;                                   /* [-] parameters, 1..WORLD_MAX_SENS */
	size_t off[WORLD_MAX_SENS];              /* [byte] offset of each in struct world_config */
	double h[WORLD_MAX_SENS];                /* [unit of the parameter] perturbation of the samples (> 0) */
	struct world_recorder plus[WORLD_MAX_SENS], minus[WORLD_MAX_SENS]; /* borrowed callbacks */
};

typedef struct world world;

/* Builds a world (ship models, initial trim, interaction table, CVODES). NULL with err
 * filled on failure: AB_EINPUT when two ships overlap at the start. */
world *world_create(const struct world_config *cfg, ab_error *err);

/* The interaction table world_create would build for the two ships of cfg, to share
 * between many worlds of the same hulls, water depth and density (cfg->table). The
 * caller owns it (nt_table_destroy). NULL with err filled on failure. */
nt_table *world_table_create(const struct world_config *cfg, ab_error *err);

/* The mean wave-load table world_create would build for ship i of cfg in cfg->waves (not
 * calm), to share between worlds of the same ship and waves (cfg->wave_table[i]); on up
 * to threads threads. The caller owns it (wload_destroy). NULL with err filled. */
wload *world_wave_table_create(const struct world_config *cfg, int i, int threads, ab_error *err);

/* The ship whose wave-load table ship i of cfg reads: 0 when ship i > 0 is the same ship
 * as ship 0 (the seed's two MARINERs: one table, borrowed twice), else i itself. */
int world_wave_table_source(const struct world_config *cfg, int i);

/* Continues a world that has not advanced yet from snap (borrowed for the call), taken
 * from a world of the same ships and laws (its configuration may differ otherwise, e.g. in
 * its failures): time, states, the laws' memory, failures and marks. Failures of w's
 * configuration due at or before snap->t begin at once. AB_EUSAGE when the layouts differ
 * or w has advanced. */
AB_NODISCARD ab_status world_restore(world *w, const struct world_snapshot *snap, ab_error *err);

/* Integrates from the time reached to t_stop (clipped to cfg->t_end), feeding rec
 * (borrowed; may be NULL) with the samples at multiples of cfg->dt_out and the events; the
 * first call also records the starting sample. May be called again with a later t_stop
 * (the samples continue on the same grid). AB_OK, AB_CONTACT (stopped at contact as
 * asked; no further advance), or a failure. */
AB_NODISCARD ab_status world_advance(world *w, double t_stop, const struct world_recorder *rec, ab_error *err);

/* world_advance to cfg->t_end. */
AB_NODISCARD ab_status world_run(world *w, const struct world_recorder *rec, ab_error *err);

/* Sets up the forward sensitivities (sens copied) of a world that has not advanced and
 * was not restored: AB_EUSAGE otherwise, or for an offset that is not a double inside
 * struct world_config; a world restored later refuses them (a snapshot holds none). */
AB_NODISCARD ab_status world_set_sensitivities(world *w, const struct world_sens *sens, ab_error *err);

/* dy/dp_j at the time reached into s (world_nstates values, ordered as a snapshot's y). */
void world_sensitivity(const world *w, int j, double *s);

/* Entries of the state vector (ships, laws, delayed helms). */
int world_nstates(const world *w);

/* The world's whole state now, into snap. */
void world_save(const world *w, struct world_snapshot *snap);

/* Time reached [s], the state of ship i (SHIP_NX values, borrowed), and the number of
 * right-hand-side evaluations so far. */
double world_time(const world *w);
const double *world_state(const world *w, int i);
long world_rhs_evals(const world *w);
/* The steady straight course each ship started on. */
void world_start_trim(const world *w, int i, double *v, double *delta, double *n);

void world_destroy(world *w); /* NULL is a no-op */

#endif
