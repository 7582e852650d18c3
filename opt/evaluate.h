/*
 * evaluate.h - one design of a study judged in every case it must hold in: the nominal
 * run, a failure at any instant of a window (the worst instant found by branching from
 * the nominal run's snapshots), and perturbed scenarios.
 *
 * Layer 6 (opt). The forward model of the studies: metrics streamed, no time series
 * kept; the failure instants of a window run in parallel (OpenMP), with results that do
 * not depend on the number of threads. Must not print or write files.
 */
#ifndef EVALUATE_H
#define EVALUATE_H

#include "../scenarios/scenario.h"
#include "../sim/metrics.h"
#include "../sim/nt.h"
#include "run.h"
#include "design.h"

enum evaluate_kind { EVAL_NOMINAL = 0, EVAL_WINDOW = 1, EVAL_PERTURBED = 2, EVAL_STEP = 3 };

#define EVAL_MAX_HINTS 3
#define EVAL_MAX_CASES (1 + STUDY_MAX_WINDOWS + 2 * STUDY_MAX_PERTURB + SCENARIO_MAX_SHIPS)

/* What evaluate_design needs beside the scenario and the design. */
struct evaluate_config {
	const run_tables *table;     /* the hull pair's interaction table (borrowed; shared by every run) */
	double margin;             /* [m] the clearance a failure's time to react is counted to */
	size_t nwindows;
	struct study_window window[STUDY_MAX_WINDOWS];
	size_t nperturb;
	struct study_perturb perturb[STUDY_MAX_PERTURB];
	double window_tol;         /* [s] the worst instant to this (0: 2 s) */
	double horizon;            /* [s] a window's failure run ends this long after the failure (0 or inf: at the run's end) */
	/* Instants to search window w around instead of its whole grid (a design near one
	 * whose window was searched in full: its deepest local minima); nhint[w] 0: the whole
	 * window (docs/studies.md §2). */
	size_t nhint[STUDY_MAX_WINDOWS];
	double hint[STUDY_MAX_WINDOWS][EVAL_MAX_HINTS];
	size_t nsteps;             /* autopilot step cases: ship step_ship[k] alone on PD with its gains */
	int step_ship[SCENARIO_MAX_SHIPS];
	double step;               /* [rad] their course change, ordered at 1 s */
	double step_time;          /* [s] their length */
};

struct evaluate_case {
	char name[112];            /* "nominal", "A hard_over at any time in [1000, 3000] s", "ships.B.initial.speed +0.5 kn" */
	int kind;                  /* [-] enum evaluate_kind */
	ab_status status;          /* [-] the run's: AB_OK, AB_CONTACT, or its failure (the case then fails) */
	struct metrics m;          /* [-] its metrics (a window's: of the whole run with the failure at the
	                              worst instant, the nominal run's up to the branch continued by it) */
	double clearance;          /* [m] what the case is judged by: the least clearance (a window: after the failure) */
	double time_to_limit;      /* [s] a window: the shortest time from the failure to below the margin; inf: never */
	double t_worst;            /* [s] a window: the worst instant */
	double from, to;           /* [s] a window: as resolved */
	int tried;                 /* [-] a window: instants tried */
	int ship;                  /* [-] a window: the failing ship's index */
	int full;                  /* [-] a window: 1 searched across its whole grid, 0 around hints */
	size_t nminima;            /* [-] a window searched in full: its deepest local minima over the grid, */
	double minima[EVAL_MAX_HINTS]; /* [s] the worst first: the hints for a design near this one */
};

struct evaluation {
	size_t ncases;
	struct evaluate_case c[EVAL_MAX_CASES];
	long runs;                 /* [-] worlds run, whole or branched */
	long rhs;                  /* [-] right-hand sides of them all */
};

/* The design x of d applied to a copy of base, run in every case of ec into out: the
 * nominal case is that scenario without its failures (the windows bring theirs; the
 * ships' crew reactions stay, for the windows' failures), the windows are branched from
 * it, the perturbed cases are it with a field changed, the step cases one ship of it
 * alone on PD course keeping with its gains, ordered a course change. d may be NULL (base
 * as it is). A case
 * whose run fails (the integrator, contact at the start) is kept with its status, for
 * the study to count as violated; what stops the evaluation is returned: AB_ENOMEM, an
 * input the design makes invalid (AB_EINPUT: a value outside its field's range, ships
 * overlapping at the start), with err filled. */
AB_NODISCARD ab_status evaluate_design(const struct scenario *base, const struct design *d, const double *x,
                                       const struct evaluate_config *ec, struct evaluation *out, ab_error *err);

/* Derivatives of an evaluation by the world's forward sensitivities (docs/studies.md §5,
 * docs/theory/integration.md §6): for design variable j, plus[j] and minus[j] are the
 * evaluation with every case's metrics taken from the samples at p +- h[j] e_j on the
 * linearised trajectory, so that any function F of an evaluation has the derivative
 * (F(plus[j]) - F(minus[j])) / (2 h[j]) along that path. */
struct evaluate_sens {
	double h[STUDY_MAX_VARS];          /* [unit of the variable] perturbation of each (> 0) */
	struct evaluation *plus, *minus;   /* d->n each, filled by evaluate_design_sens */
};

/* Why sensitivities cannot serve d and ec (a sentence for an error), NULL when they can:
 * the design variables must be control-law gains (`ships.<id>.controller.kp` or `.kd`),
 * at most WORLD_MAX_SENS, every ship on PD course keeping (or none: the other laws switch
 * at roots of the state), and the cases free of failure windows (their failures capture
 * the state and branch from snapshots: not smooth paths). */
const char *evaluate_sens_refusal(const struct scenario *base, const struct design *d,
                                  const struct evaluate_config *ec);

/* evaluate_design with the sensitivities of every case: out as evaluate_design's, sens's
 * plus and minus filled. AB_EUSAGE when evaluate_sens_refusal refuses. */
AB_NODISCARD ab_status evaluate_design_sens(const struct scenario *base, const struct design *d, const double *x,
                                            const struct evaluate_config *ec, struct evaluation *out,
                                            const struct evaluate_sens *sens, ab_error *err);

/* The scenario of case k of an evaluation of x (the nominal: the design applied, the
 * failures taken out; a window: its failure at the worst instant; a perturbed case: its
 * field changed) into out, and the --set pairs that make it from base's file beside the
 * design's own (sets[][160], *nsets at most cap): what `abeam run` needs to check it.
 * AB_EUSAGE for a step case (a ship alone is not a --set of the scenario). */
#define EVAL_MAX_SETS 24
AB_NODISCARD ab_status evaluate_case_scenario(const struct scenario *base, const struct design *d, const double *x,
                                              const struct evaluate_config *ec, const struct evaluation *ev,
                                              size_t k, struct scenario *out, char (*sets)[160], size_t *nsets,
                                              ab_error *err);

/* The window [s] a failure window means in a scenario whose nominal run gave m: its own
 * times, or by default while alongside (UNREP: from a minute after station to a minute
 * before disengaging or the end) or before and through the passage (from the start to
 * 200 s after the closest approach, within the run). */
void evaluate_window_times(const struct scenario *sc, const struct study_window *w, const struct metrics *m,
                           double *from, double *to);

#endif
