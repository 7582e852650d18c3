/*
 * study.h - a planning study: design variables (scenario paths), an objective and
 * constraints built from the runs' metrics in every case the design must hold in, an
 * optimiser, and what was found — the optimum as `--set` pairs, the binding case and
 * instant, the history, and the kind's own results (docs/studies.md).
 *
 * Layer 6 (opt). Lifecycle: study_create (copies the scenario; the kind by name) ->
 * study_set_* -> study_run -> study_result -> study_destroy. The best feasible point
 * seen is kept whatever the optimiser does (a budget, a stop, its failure). The kinds
 * (clearance, gains, disengage) are const tables in their own files, registered in
 * study.c. Must not print or write files.
 */
#ifndef STUDY_H
#define STUDY_H

#include <signal.h>

#include "../scenarios/scenario.h"
#include "../sim/maneuver.h"
#include "backend.h"
#include "design.h"
#include "evaluate.h"

typedef struct study study;

enum study_status {
	STUDY_CONVERGED = 0,  /* the optimiser converged to a feasible point */
	STUDY_INFEASIBLE = 1, /* no feasible point found: the least violated one is given */
	STUDY_BUDGET = 2,     /* out of evaluations or time: the best feasible point so far */
	STUDY_STOPPED = 3,    /* stopped (SIGINT): the best feasible point so far */
	STUDY_FAILED = 4      /* a run or the optimiser failed: the best point so far, and why */
};
const char *study_status_name(int status); /* "converged", "infeasible", ... */

#define STUDY_MAX_CONSTRAINTS BACKEND_MAX_M
#define STUDY_CURVE 64

/* A constraint g >= 0 of the study at the optimum. */
struct study_constraint {
	char name[96];       /* "least clearance, nominal", "time to react, A hard_over ..." */
	char unit[16];       /* of value and limit */
	double value;        /* [SI] what the design gives */
	double limit;        /* [SI] what it must give */
	double g;            /* [SI] the margin: value - limit (or limit - value), >= 0 kept */
	int binding;         /* [-] 1: the least margin, or within the tolerance of 0 */
	double price;        /* [objective/SI] Ipopt: the objective's rise per unit the limit is tightened; NaN */
	int ecase;           /* [-] the evaluation case it comes from */
};

/* One evaluation in the history. */
struct study_eval {
	double x[STUDY_MAX_VARS];
	double f;            /* objective */
	double gmin;         /* least constraint margin */
	double clear;        /* [m] least clearance over the cases (after the failure, for a window) */
	double best;         /* best feasible objective so far (NaN: none yet) */
};

/* The gains study: a tuned autopilot as the linearised ship and its step test see it. */
struct study_autopilot {
	int ship;                            /* [-] index in the scenario */
	double kp, kd;                       /* [-], [s] the tuned gains */
	double speed;                        /* [m/s] the ship's speed in the scenario */
	double change;                       /* [rad] the step test's course change */
	struct maneuver_nomoto nomoto;       /* K, T of the linearised ship at that speed */
	struct maneuver_closed_loop closed;  /* first-order model under the gains: w_n, zeta, ... */
	struct maneuver_margins margins;     /* the linear sway-yaw model with the gear: crossover, phase and gain margins */
	struct maneuver_step step;           /* the simulated step test, measured */
};

struct study_result {
	int status;                          /* enum study_status */
	char kind[24], backend[24];
	char message[320];                   /* what the optimiser said; why it failed */
	char objective[96];                  /* what f is */
	char objective_unit[16];
	size_t n;
	char path[STUDY_MAX_VARS][128];      /* the design variables */
	double x[STUDY_MAX_VARS];            /* [SI] the optimum (or the least violated point) */
	char text[STUDY_MAX_VARS][64];       /* the same with its unit: path=text is a valid --set */
	double f;                            /* [objective unit] its objective */
	size_t m;
	struct study_constraint c[STUDY_MAX_CONSTRAINTS];
	int binding;                         /* [-] index of the binding constraint */
	struct evaluation at;                /* the evaluation of the optimum (its cases, the worst instants) */
	int evals;                           /* [-] evaluations of the objective (a gradient counts 2n more by differences, 1 by sensitivities) */
	long runs;                           /* [-] worlds run, whole or branched */
	double wall;                         /* [s] wall time */
	char gradient[24];                   /* "", "differences" or "sensitivities" */
	/* the kind's own results */
	size_t ncurve;                       /* clearance: the margin curve (its grid and every point the search tried), by x */
	double curve_x[STUDY_CURVE];         /* [SI] the separation */
	double curve_g[STUDY_CURVE];         /* [m] the least margin over the cases there */
	double curve_clear[STUDY_CURVE];     /* [m] the least clearance over the cases there */
	double recommended;                  /* [SI] clearance: the value with `recommend` more margin; NaN */
	char recommended_text[64];
	size_t nautopilot;                   /* gains: each tuned ship's loop */
	struct study_autopilot autopilot[SCENARIO_MAX_SHIPS];
};

/* A study of kind `kind` ("clearance", "gains", "disengage"; "" for sc's study block's)
 * on a copy of sc, with the study block's settings and the kind's defaults for what it
 * leaves out. NULL with err filled: an unknown kind or back-end (did-you-mean), design
 * variables that name no quantity, a back-end that cannot take the design. extra: a
 * back-end not linked into the library (Ipopt's module; may be NULL). */
study *study_create(const struct scenario *sc, const char *kind, const struct backend *extra, ab_error *err);

/* Progress after every evaluation: evaluations so far, the objective and least margin
 * of the last, the best feasible objective (NaN: none yet). ctx borrowed. */
typedef void (*study_progress_fn)(void *ctx, int evals, double f, double gmin, double best);
void study_set_progress(study *st, study_progress_fn fn, void *ctx);

/* The study stops at its next evaluation once *flag is nonzero (SIGINT; borrowed). */
void study_set_stop(study *st, const volatile sig_atomic_t *flag);

/* Runs it. AB_OK whatever the outcome (the result's status says it), or AB_ENOMEM /
 * AB_EINPUT / AB_ENUM when it could not be carried out at all (err says why; a result is
 * still kept where there is one). */
AB_NODISCARD ab_status study_run(study *st, ab_error *err);

/* What it found (borrowed; valid until study_destroy), and its history. */
const struct study_result *study_result(const study *st);
const struct study_eval *study_history(const study *st, size_t *n);

/* The scenario with the optimum applied (borrowed), for the plain runs that check it. */
const struct scenario *study_scenario(const study *st);
/* The design (its variables, bounds, dimensions; borrowed). */
const struct design *study_design(const study *st);

/* The scenario of case k of the result's evaluation (the optimum or the least violated
 * point) and the --set pairs that make it from the scenario's file (evaluate.h's
 * evaluate_case_scenario), with the study's limits as the run's safety limits
 * (safety.min_clearance = margin, safety.time_to_react = reaction_time,
 * safety.rudder_margin): a plain `abeam run` with them passes exactly when the case
 * keeps what the study claims (but for max_error, which runs do not judge). */
AB_NODISCARD ab_status study_case_scenario(const study *st, size_t k, struct scenario *out, char (*sets)[160],
                                           size_t *nsets, ab_error *err);

/* The hull pair's interaction table for the study's runs, made elsewhere for the same two
 * hulls (borrowed; must outlive the study); without one study_run makes its own. */
void study_set_table(study *st, const run_tables *table);
/* The table the study's runs share (borrowed; NULL: one ship, or before study_run). */
const run_tables *study_table(const study *st);

void study_destroy(study *st); /* NULL is a no-op */

/* ---- the kinds ---------------------------------------------------------------------------- */

/* What a kind decides: its defaults, its objective and constraints, its results. */
struct study_kind {
	const char *name;
	const char *doc;
	const char *backend;      /* the default optimiser */
	/* Fills what the study block left out (variables, failure windows) for sc. */
	ab_status (*defaults)(struct scenario_study *spec, const struct scenario *sc, ab_error *err);
	/* The objective of the evaluation ev of design x (its name and unit below). */
	double (*objective)(const study *st, const double *x, const struct evaluation *ev);
	const char *objective_name;
	const char *objective_unit;
	/* Before the search: may narrow the design's bounds (the clearance's bracket) and
	 * fill its results (the margin curve). May be NULL. */
	ab_status (*before)(study *st, ab_error *err);
	/* 1: a design near one whose windows were searched in full is searched around that
	 * one's deepest minima (a bisection's neighbouring designs); the answer is checked
	 * with a full search. */
	int hints;
	/* After it: the kind's results at the optimum. May be NULL. */
	ab_status (*after)(study *st, ab_error *err);
};

extern const struct study_kind study_clearance;
extern const struct study_kind study_gains;
extern const struct study_kind study_disengage;
extern const struct study_kind *const study_kinds[]; /* NULL-terminated */

/* For the kinds' before/after: the study's evaluation of x (f, margins g[m], least
 * margin), counted in the history; the spec, the base scenario, the result to fill. */
AB_NODISCARD ab_status study_evaluate(study *st, const double *x, double *f, double *g, double *gmin,
                                      struct evaluation *ev, ab_error *err);
struct scenario_study *study_spec(study *st);
/* on: every window searched across its whole grid (the kind's before() grid, the checks of
 * an answer); off: designs near one searched in full are searched around its hints. */
void study_full_windows(study *st, int on);

/* The gradients the back-end gets at x: df[n] and dg[m][n] row by row, by the study's
 * method (study.gradient: central differences, or forward sensitivities). Their
 * evaluations count as the study's. */
AB_NODISCARD ab_status study_gradient(study *st, const double *x, double *df, double *dg, ab_error *err);
const struct scenario *study_base(const study *st);
struct study_result *study_result_mut(study *st);
struct design *study_design_mut(study *st);

#endif
