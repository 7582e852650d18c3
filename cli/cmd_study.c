/*
 * cmd_study.c - `abeam study KIND SCENARIO`: a planning study (minimum safe clearance,
 * autopilot gains, disengagement), its answer written as study.json with --set pairs,
 * its figures, and plain runs of the nominal and the binding case that check it.
 *
 * Layer 7 (command line). Turns the command's options into --set pairs of the scenario's
 * study block, runs opt/study.c, writes through reports/. Progress on a terminal; SIGINT
 * stops the search and keeps what it found. Must not hold physics.
 */
#include <getopt.h>
#include <math.h>
#include <omp.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "../opt/run.h"
#include "../opt/study.h"
#include "../reports/fig_step.h"
#include "../reports/fig_study.h"
#include "../reports/outfile.h"
#include "../reports/studyjson.h"
#include "../sim/ab_alloc.h"
#include "cli.h"

static const char study_help[] =
	"usage: abeam study KIND SCENARIO [options]\n"
	"\n"
	"A planning study of a scenario, its answer checked by plain runs. KIND:\n"
	"  clearance   the minimum safe lateral separation (UNREP: the clearance ordered\n"
	"              alongside; overtaking: the passing distance) at which every case keeps\n"
	"              the margin, a failure at the worst instant of its window included; the\n"
	"              margin curve and a recommended value with more margin\n"
	"  gains       the PD autopilot gains of each ship that minimise the heading error and\n"
	"              rudder activity, under the clearance constraints and step cases\n"
	"  disengage   the breakaway's speed step, threshold and offset that clear soonest\n"
	"The scenario's study: block sets the rest (docs/studies.md); the options override it.\n"
	"Writes into DIR (default: study-KIND-NAME):\n"
	"  study.json        status, the optimum as --set pairs (PATH=VALUE with units), the\n"
	"                    constraints and which binds, the binding case and instant, the\n"
	"                    margin curve, the cases, the history, the checking runs\n"
	"  timing.json       wall time and evaluations per second (study.json stays the same\n"
	"                    bytes on every rerun)\n"
	"  convergence.png   the objective and the least margin of every evaluation\n"
	"  margin.png        clearance: the least clearance over the cases against separation\n"
	"  step-ID.png       gains: the step test of ship ID's tuned autopilot\n"
	"  nominal/          `abeam run` outputs of the optimum, no failure\n"
	"  binding/          the same of the binding case (its failure at its worst instant)\n"
	"Exit code 0 when a feasible optimum was found (also within the budget), 4 when no\n"
	"design keeps the limits (study.json holds the least violated), 3 when a run or the\n"
	"optimiser failed, 130 when stopped by Ctrl-C (what was found so far is written).\n"
	"\n"
	"  --backend NAME         bisection, cobyla (or nlopt), bobyqa, isres, direct, ipopt\n"
	"  --vary PATH=FROM:TO[:START]  a design variable and its bounds, with units (repeatable)\n"
	"  --margin LENGTH        least hull-to-hull clearance in every case\n"
	"  --reaction-time TIME   after a failure the clearance keeps the margin this long\n"
	"  --failure SHIP:KIND[:FROM:TO][:SIDE]  a failure at any instant of a window (repeatable;\n"
	"                         KIND rudder_jam, hard_over, engine_loss, gyro_fault, helm_delay,\n"
	"                         and for twin screws and rudders shaft_loss, one_rudder_jam,\n"
	"                         rudder_loss; SIDE a hard over's, or which of the two: port|starboard)\n"
	"  --max-evals N, --max-time TIME, --starts N, --seed N   the search's budget and starts\n"
	"  -o, --output DIR       output folder (an existing non-empty one needs --force)\n"
	"  --set PATH=VALUE       override any field of the scenario, its ships or its study\n"
	"  --no-runs              no checking runs\n"
	"  --no-plots             no figures\n"
	"  -h, --help             this text\n"
	"\n"
	"examples:\n"
	"  abeam study clearance scenarios/library/unrep-rudder-failure.yaml -o out/clearance\n"
	"  abeam study clearance scenarios/library/overtaking.yaml --vary ships.B.initial.y=-40m:-200m --margin 10m\n"
	"  abeam study gains scenarios/library/overtaking.yaml --backend ipopt\n";

#define MAX_OPT_ITEMS 8

struct sopts {
	const char *kind, *file, *dir;
	int force, plots, runs;
	struct cli_sets sets;          /* the user's --set pairs */
	char *vary[MAX_OPT_ITEMS], *failure[MAX_OPT_ITEMS];
	int nvary, nfailure;
	const char *backend, *margin, *reaction, *max_evals, *max_time, *starts, *seed;
};

enum { O_BACKEND = 256, O_VARY, O_MARGIN, O_REACT, O_FAILURE, O_EVALS, O_TIME, O_STARTS, O_SEED, O_NORUNS, O_NOPLOTS,
       O_FORCE, O_SET };

static int parse_opts(int argc, char **argv, struct sopts *o)
{
	static const struct option opts[] = {
		{"output", required_argument, NULL, 'o'},  {"set", required_argument, NULL, O_SET},
		{"force", no_argument, NULL, O_FORCE},     {"no-plots", no_argument, NULL, O_NOPLOTS},
		{"no-runs", no_argument, NULL, O_NORUNS},  {"backend", required_argument, NULL, O_BACKEND},
		{"vary", required_argument, NULL, O_VARY}, {"margin", required_argument, NULL, O_MARGIN},
		{"reaction-time", required_argument, NULL, O_REACT},
		{"failure", required_argument, NULL, O_FAILURE},
		{"max-evals", required_argument, NULL, O_EVALS},
		{"max-time", required_argument, NULL, O_TIME},
		{"starts", required_argument, NULL, O_STARTS},
		{"seed", required_argument, NULL, O_SEED},
		{"help", no_argument, NULL, 'h'},          {NULL, 0, NULL, 0}};
	memset(o, 0, sizeof *o);
	o->plots = o->runs = 1;
	int ch;
	optind = 1;
	while ((ch = getopt_long(argc, argv, "ho:", opts, NULL)) != -1) {
		switch (ch) {
		case 'h': fputs(study_help, stdout); return -1;
		case 'o': o->dir = optarg; break;
		case O_FORCE: o->force = 1; break;
		case O_NOPLOTS: o->plots = 0; break;
		case O_NORUNS: o->runs = 0; break;
		case O_SET:
			if (!cli_add_set(&o->sets, optarg))
				return CLI_USAGE;
			break;
		case O_BACKEND: o->backend = optarg; break;
		case O_MARGIN: o->margin = optarg; break;
		case O_REACT: o->reaction = optarg; break;
		case O_EVALS: o->max_evals = optarg; break;
		case O_TIME: o->max_time = optarg; break;
		case O_STARTS: o->starts = optarg; break;
		case O_SEED: o->seed = optarg; break;
		case O_VARY:
			if (o->nvary >= MAX_OPT_ITEMS)
				return cli_usage_error("study", "at most %d --vary", MAX_OPT_ITEMS);
			o->vary[o->nvary++] = optarg;
			break;
		case O_FAILURE:
			if (o->nfailure >= MAX_OPT_ITEMS)
				return cli_usage_error("study", "at most %d --failure", MAX_OPT_ITEMS);
			o->failure[o->nfailure++] = optarg;
			break;
		default: return cli_usage_error("study", "unknown option");
		}
	}
	if (optind != argc - 2)
		return cli_usage_error("study", "expected KIND (clearance, gains, disengage) and one SCENARIO file");
	o->kind = argv[optind];
	o->file = argv[optind + 1];
	return 0;
}

/* ---- the options as --set pairs of the study block ------------------------------------------ */

/* Text appended to buf as a YAML double-quoted scalar. */
static void yaml_quoted(char *buf, size_t n, const char *text, size_t len)
{
	size_t k = strlen(buf);
	if (k + 1 < n)
		buf[k++] = '"';
	for (size_t i = 0; i < len && k + 2 < n; i++) {
		if (text[i] == '"' || text[i] == '\\')
			buf[k++] = '\\';
		buf[k++] = text[i];
	}
	if (k + 1 < n)
		buf[k++] = '"';
	buf[k] = '\0';
}

static void append(char *buf, size_t n, const char *s)
{
	size_t k = strlen(buf);
	ab_strlcpy(buf + k, s, n - k);
}

/* The fields of "A:B:C" as pointers and lengths; count returned (at most max). */
static int split(const char *s, char sep, const char **part, size_t *len, int max)
{
	int n = 0;
	const char *p = s;
	while (n < max) {
		const char *q = strchr(p, sep);
		part[n] = p;
		len[n] = q ? (size_t)(q - p) : strlen(p);
		n++;
		if (!q)
			break;
		p = q + 1;
	}
	return n;
}

/* --vary PATH=FROM:TO[:START] -> study.vary=[{path: "PATH", from: "FROM", ...}, ...] */
static int vary_set(const struct sopts *o, char *buf, size_t n)
{
	ab_strlcpy(buf, "[", n);
	for (int i = 0; i < o->nvary; i++) {
		const char *v = o->vary[i], *eq = strchr(v, '=');
		const char *part[4];
		size_t len[4];
		int k = eq ? split(eq + 1, ':', part, len, 4) : 0;
		if (!eq || eq == v || k < 2 || k > 3 || len[0] == 0 || len[1] == 0)
			return cli_usage_error("study", "--vary %s: give PATH=FROM:TO or PATH=FROM:TO:START, with units "
			                                "(e.g. --vary ships.B.initial.y=-40m:-200m)",
			                       v);
		append(buf, n, i ? ", {path: " : "{path: ");
		yaml_quoted(buf, n, v, (size_t)(eq - v));
		static const char *const keys[3] = {", from: ", ", to: ", ", start: "};
		for (int j = 0; j < k; j++) {
			append(buf, n, keys[j]);
			yaml_quoted(buf, n, part[j], len[j]);
		}
		append(buf, n, "}");
	}
	append(buf, n, "]");
	return 0;
}

/* --failure SHIP:KIND[:FROM:TO][:SIDE] -> study.failures=[{ship: "A", kind: "hard_over", ...}] */
static int failure_set(const struct sopts *o, char *buf, size_t n)
{
	ab_strlcpy(buf, "[", n);
	for (int i = 0; i < o->nfailure; i++) {
		const char *part[6];
		size_t len[6];
		int k = split(o->failure[i], ':', part, len, 6);
		if (k < 2 || k > 5 || len[0] == 0 || len[1] == 0)
			return cli_usage_error("study", "--failure %s: give SHIP:KIND or SHIP:KIND:FROM:TO, and :SIDE for a "
			                                "side (e.g. --failure A:hard_over:1000s:3000s, "
			                                "--failure A:shaft_loss:starboard)",
			                       o->failure[i]);
		static const char *const keys[4] = {"{ship: ", ", kind: ", ", from: ", ", to: "};
		int side = k % 2; /* 3 or 5 parts: the last is the side */
		append(buf, n, i ? ", " : "");
		for (int j = 0; j < k - side; j++) {
			append(buf, n, keys[j]);
			yaml_quoted(buf, n, part[j], len[j]);
		}
		if (side) {
			append(buf, n, ", side: ");
			yaml_quoted(buf, n, part[k - 1], len[k - 1]);
		}
		append(buf, n, "}");
	}
	append(buf, n, "]");
	return 0;
}

#define SETBUF 2048

/* The user's --set pairs after the options' (so a --set refines what an option made). */
static int study_sets(struct sopts *o, struct cli_sets *all, char (*bufs)[SETBUF])
{
	all->n = 0;
	int nb = 0;
	struct {
		const char *path, *value;
	} simple[] = {{"study.backend", o->backend},     {"study.margin", o->margin},
	              {"study.reaction_time", o->reaction}, {"study.max_evals", o->max_evals},
	              {"study.max_time", o->max_time},   {"study.starts", o->starts},
	              {"study.seed", o->seed}};
	for (size_t i = 0; i < sizeof simple / sizeof simple[0]; i++)
		if (simple[i].value) {
			all->set[all->n].path = simple[i].path;
			all->set[all->n++].value = simple[i].value;
		}
	if (o->nvary) {
		int rc = vary_set(o, bufs[nb], SETBUF);
		if (rc)
			return rc;
		all->set[all->n].path = "study.vary";
		all->set[all->n++].value = bufs[nb++];
	}
	if (o->nfailure) {
		int rc = failure_set(o, bufs[nb], SETBUF);
		if (rc)
			return rc;
		all->set[all->n].path = "study.failures";
		all->set[all->n++].value = bufs[nb++];
	}
	for (size_t i = 0; i < o->sets.n; i++) {
		if (all->n >= CLI_MAX_SETS)
			return cli_usage_error("study", "too many --set and study options");
		all->set[all->n++] = o->sets.set[i];
	}
	return 0;
}

/* ---- progress and Ctrl-C ------------------------------------------------------------------ */

static volatile sig_atomic_t stop_flag;

static void on_sigint(int sig)
{
	(void)sig;
	stop_flag = 1;
	signal(SIGINT, SIG_DFL); /* a second Ctrl-C ends the program at once */
}

struct progress {
	struct cli *c;
	const char *kind, *unit;
	double t0, shown;
};

static void on_progress(void *ctx, int evals, double f, double gmin, double best)
{
	struct progress *p = ctx;
	double t = ab_clock();
	if (!p->c->progress || t - p->shown < 0.2)
		return;
	p->shown = t;
	char b[48];
	if (isfinite(best))
		snprintf(b, sizeof b, "best %.5g %s", best, p->unit);
	else
		snprintf(b, sizeof b, "no feasible point yet");
	fprintf(stderr, "\r\033[Kabeam study %s: evaluation %d (%.1f/s), objective %.5g %s, least margin %+.3g; %s", p->kind,
	        evals, evals / fmax(t - p->t0, 1e-9), f, p->unit, gmin, b);
	fflush(stderr);
}

/* ---- the checking runs ---------------------------------------------------------------------- */

struct check_run {
	struct studyjson_check j;
	char role[16], dir[32];
	char sets[CLI_MAX_SETS + EVAL_MAX_SETS][160];
	const char *setp[CLI_MAX_SETS + EVAL_MAX_SETS];
	int verdict_pass;
};

struct folder {
	const char *dir;
	outfile_dir *d;
};

static ab_status make_folder(void *ctx, ab_error *err)
{
	struct folder *f = ctx;
	f->d = outfile_dir_open(f->dir, true, err);
	return f->d ? AB_OK : err->status;
}

/* Case k of the result re-run as a plain run into DIR/role, judged by the study's
 * limits; what it gives beside what the study's evaluation gave. */
static int check_case(struct cli *c, const struct sopts *o, const study *st, size_t k, const char *role,
                      const char *topdir, struct check_run *cr, outfile_dir **sub)
{
	const struct study_result *r = study_result(st);
	const struct evaluate_case *ec = &r->at.c[k];
	memset(&cr->j, 0, sizeof cr->j);
	ab_strlcpy(cr->role, role, sizeof cr->role);
	ab_strlcpy(cr->dir, role, sizeof cr->dir);
	cr->j.role = cr->role;
	cr->j.dir = cr->dir;
	cr->j.ecase = (int)k;
	size_t n = 0;
	for (size_t i = 0; i < o->sets.n; i++) {
		if (!strncmp(o->sets.set[i].path, "study.", 6))
			continue; /* the study's settings are no part of the run */
		snprintf(cr->sets[n++], 160, "%s=%s", o->sets.set[i].path, o->sets.set[i].value);
	}
	struct scenario *sc = ab_malloc(sizeof *sc);
	trace *tr = trace_create(), *without = o->plots ? trace_create() : NULL;
	ab_error err;
	ab_error_clear(&err);
	size_t ncase = 0;
	ab_status s = sc && tr && (without || !o->plots) ? AB_OK : ab_fail(&err, AB_ENOMEM, "out of memory");
	if (s == AB_OK)
		s = study_case_scenario(st, k, sc, cr->sets + n, &ncase, &err);
	n += ncase;
	for (size_t i = 0; i < n; i++)
		cr->setp[i] = cr->sets[i];
	cr->j.sets = cr->setp;
	cr->j.nsets = n;
	char path[1100];
	ab_format(path, sizeof path, "%s/%s", topdir, role);
	struct folder fo = {path, NULL};
	struct run_hooks hooks = {NULL, make_folder, &fo, without};
	struct run_result rr;
	memset(&rr, 0, sizeof rr);
	if (s == AB_OK)
		s = run_execute(sc, study_table(st), &hooks, tr, &rr, &err);
	int rc = 0;
	if (!rr.ran || s == AB_ENOMEM) {
		outfile_dir_abandon(fo.d);
		fo.d = NULL;
		rc = cli_report(c, &err);
	} else {
		rc = cli_write_run(c, fo.d, sc, tr, without, &rr, s, &err, o->plots);
		cr->j.ran = 1;
		int w = ec->kind == EVAL_WINDOW ? ec->ship : -1;
		cr->j.clearance = w >= 0 ? rr.m.after[w].min_clearance : rr.m.min_clearance;
		cr->j.time_to_limit = w >= 0 ? rr.m.after[w].time_to_limit : AB_NAN;
		cr->j.study_clearance = ec->clearance;
		cr->j.holds = s >= 0 && rr.verdict.pass;
		if (!cr->j.holds && c->verbosity > 0) {
			const struct run_limit *l = rr.verdict.failed >= 0 ? &rr.verdict.lim[rr.verdict.failed] : NULL;
			fprintf(stderr, "abeam: warning: the %s run does not keep the study's limits: %s\n", role,
			        l ? l->text : err.msg);
		}
	}
	*sub = fo.d;
	ab_free(sc);
	trace_destroy(tr);
	trace_destroy(without);
	return rc;
}

/* ---- outputs -------------------------------------------------------------------------------- */

struct json_ctx {
	const struct studyjson *s;
	const struct study_result *r;
	int threads;
};

static void json_writer(FILE *f, const void *ctx)
{
	studyjson_write(f, ((const struct json_ctx *)ctx)->s);
}

static void timing_writer(FILE *f, const void *ctx)
{
	const struct json_ctx *k = ctx;
	studyjson_write_timing(f, k->r, k->threads);
}

/* The gains study: the step test of a tuned autopilot, step-ID.png. */
static ab_status step_figure(const struct plot_api *api, outfile_dir *d, const struct scenario *sc,
                             const struct study_autopilot *a, ab_error *err)
{
	const struct scenario_ship *ship = &sc->ships[a->ship];
	struct maneuver_step_spec m;
	memset(&m, 0, sizeof m);
	m.law = &ctl_pd_law;
	m.g.kp = a->kp;
	m.g.kd = a->kd;
	m.g.change = a->change;
	m.g.lookahead = AB_NAN;
	m.band = m.duration = m.dt = AB_NAN;
	m.speed = a->speed;
	trace *tr = trace_create();
	struct maneuver_step_result *res = ab_malloc(sizeof *res);
	ab_status s = tr && res ? maneuver_step_run(&ship->ship, &m, tr, res, err) : ab_fail(err, AB_ENOMEM, "out of memory");
	char name[64], path[1200], label[96];
	snprintf(name, sizeof name, "step-%s.png", ship->id);
	snprintf(label, sizeof label, "%s (%s)", ship->id, ship->ship.name);
	if (s == AB_OK && !outfile_dir_path(d, name, path, sizeof path))
		s = ab_fail(err, AB_EUSAGE, "the output folder's path is too long");
	if (s == AB_OK)
		s = fig_step_test(api, path, label, tr, res, err);
	if (s == AB_OK)
		s = outfile_dir_wrote(d, name, err);
	ab_free(res);
	trace_destroy(tr);
	return s;
}

static int write_figures(struct cli *c, outfile_dir *d, const study *st, const struct scenario *sc)
{
	const struct study_result *r = study_result(st);
	size_t nh;
	const struct study_eval *h = study_history(st, &nh);
	ab_error err;
	const struct plot_api *api = cli_plot_module(&err);
	if (!api)
		return cli_report(c, &err);
	char path[1200], title[256], flabel[128];
	snprintf(title, sizeof title, "%s study of %s (%s): %s", r->kind, sc->name, r->backend,
	         study_status_name(r->status));
	snprintf(flabel, sizeof flabel, "%s [%s]", r->objective, r->objective_unit[0] ? r->objective_unit : "-");
	ab_status s = AB_OK;
	if (nh > 0) {
		outfile_dir_path(d, "convergence.png", path, sizeof path);
		s = fig_study_convergence(api, path, title, h, nh, flabel, "least constraint margin [m or s]", &err);
		if (s == AB_OK)
			s = outfile_dir_wrote(d, "convergence.png", &err);
	}
	if (s == AB_OK && r->ncurve >= 2 && r->n == 1) {
		char xl[200], safe[96], rec[96], sym[48];
		double factor;
		units_shown(study_design(st)->dim[0], &factor, sym, sizeof sym);
		snprintf(xl, sizeof xl, "%s [%s]", r->path[0], sym[0] ? sym : "-");
		snprintf(safe, sizeof safe, "minimum safe %s", r->text[0]);
		snprintf(rec, sizeof rec, "recommended %s", r->recommended_text);
		snprintf(title, sizeof title, "%s: least clearance after the worst failure against %s", sc->name, r->path[0]);
		outfile_dir_path(d, "margin.png", path, sizeof path);
		s = fig_study_margin(api, path, NULL, title, xl, factor, r, study_spec((study *)st)->margin, safe, rec, &err);
		if (s == AB_OK)
			s = outfile_dir_wrote(d, "margin.png", &err);
	}
	for (size_t i = 0; s == AB_OK && i < r->nautopilot; i++)
		s = step_figure(api, d, sc, &r->autopilot[i], &err);
	return s ? cli_report(c, &err) : CLI_OK;
}

static int exit_for(const struct study_result *r)
{
	switch (r->status) {
	case STUDY_CONVERGED:
	case STUDY_BUDGET: return CLI_OK;
	case STUDY_INFEASIBLE: return CLI_CRITERION;
	case STUDY_STOPPED: return 130;
	default: return CLI_NUMERIC;
	}
}

/* The checking runs, study.json, timing.json and the figures, into d. */
static int write_all(struct cli *c, const struct sopts *o, outfile_dir *d, const char *dir, study *st,
                     const struct scenario *sc, outfile_dir **subs, struct check_run *cr, size_t *ncr)
{
	const struct study_result *r = study_result(st);
	int rc = 0;
	*ncr = 0;
	int binding = r->m > 0 ? r->c[r->binding].ecase : 0;
	if (o->runs && r->at.ncases > 0) {
		rc = check_case(c, o, st, 0, "nominal", dir, &cr[0], &subs[0]);
		(*ncr)++;
		if (!rc && binding > 0 && (size_t)binding < r->at.ncases && r->at.c[binding].kind != EVAL_STEP) {
			rc = check_case(c, o, st, (size_t)binding, "binding", dir, &cr[1], &subs[1]);
			(*ncr)++;
		}
	}
	struct studyjson_check checks[2];
	for (size_t i = 0; i < *ncr; i++)
		checks[i] = cr[i].j;
	const char *user[CLI_MAX_SETS];
	char userbuf[CLI_MAX_SETS][160];
	size_t nuser = 0;
	for (size_t i = 0; i < o->sets.n; i++)
		if (strncmp(o->sets.set[i].path, "study.", 6)) {
			snprintf(userbuf[nuser], 160, "%s=%s", o->sets.set[i].path, o->sets.set[i].value);
			user[nuser] = userbuf[nuser];
			nuser++;
		}
	size_t nh;
	const struct study_eval *h = study_history(st, &nh);
	const char *ids[SCENARIO_MAX_SHIPS];
	for (size_t i = 0; i < sc->nships; i++)
		ids[i] = sc->ships[i].id;
	struct studyjson sj = {r, study_status_name(r->status), study_design(st), study_spec(st), h, nh, o->file,
	                       sc->name, ids, user, nuser, checks, *ncr};
	struct json_ctx jc = {&sj, r, omp_get_max_threads()};
	if (!rc)
		rc = cli_write_file(c, d, "study.json", json_writer, &jc);
	if (!rc)
		rc = cli_write_file(c, d, "timing.json", timing_writer, &jc);
	if (!rc && o->plots)
		rc = write_figures(c, d, st, sc);
	return rc;
}

static void say_result(struct cli *c, const struct scenario *sc, const study *st, const char *dir,
                       const struct check_run *cr, size_t ncr)
{
	if (c->verbosity <= 0)
		return;
	const struct study_result *r = study_result(st);
	fprintf(stderr, "abeam: %s study of %s: %s after %d evaluations (%ld runs, %.1f s)\n", r->kind, sc->name,
	        study_status_name(r->status), r->evals, r->runs, r->wall);
	if (r->message[0] && r->status != STUDY_CONVERGED)
		fprintf(stderr, "abeam:   %s\n", r->message);
	for (size_t i = 0; i < r->n; i++)
		fprintf(stderr, "abeam:   %s%s=%s\n", r->status == STUDY_INFEASIBLE ? "least violated: " : "", r->path[i],
		        r->text[i]);
	if (isfinite(r->recommended))
		fprintf(stderr, "abeam:   recommended %s=%s\n", r->path[0], r->recommended_text);
	if (r->m > 0) {
		const struct study_constraint *b = &r->c[r->binding];
		const struct evaluate_case *e = &r->at.c[b->ecase];
		fprintf(stderr, "abeam:   binding: %s = %.4g %s (limit %.4g)", b->name, b->value, b->unit, b->limit);
		if (e->kind == EVAL_WINDOW)
			fprintf(stderr, ", the failure at %.1f s", e->t_worst);
		fputc('\n', stderr);
	}
	for (size_t i = 0; i < r->nautopilot; i++) {
		const struct study_autopilot *a = &r->autopilot[i];
		fprintf(stderr,
		        "abeam:   %s autopilot: crossover %.3f rad/s, phase margin %.0f deg%s; a %.0f deg step overshoots "
		        "%.1f %%, settles in %.0f s\n",
		        sc->ships[a->ship].id, a->margins.crossover, a->margins.phase_margin / AB_DEG,
		        a->margins.stable ? (a->margins.open_loop_unstable ? " (the ship alone is unstable)" : "") : " (UNSTABLE)", a->change / AB_DEG, a->step.overshoot_pct, a->step.settling_time);
	}
	for (size_t i = 0; i < ncr; i++)
		if (cr[i].j.ran)
			fprintf(stderr, "abeam:   checked by a plain run (%s/): least clearance %.3f m (study %.3f m), %s\n",
			        cr[i].dir, cr[i].j.clearance, cr[i].j.study_clearance,
			        cr[i].j.holds ? "limits kept" : "LIMITS NOT KEPT");
	fprintf(stderr, "abeam:   written to %s/\n", dir);
}

int cmd_study(struct cli *c, int argc, char **argv)
{
	struct sopts o;
	int rc = parse_opts(argc, argv, &o);
	if (rc)
		return rc < 0 ? CLI_OK : rc;
	char dir[1024], prefix[64];
	ab_format(prefix, sizeof prefix, "study-%s-", o.kind);
	if (o.dir)
		ab_strlcpy(dir, o.dir, sizeof dir);
	else
		cli_default_dir(prefix, o.file, dir, sizeof dir);
	struct cli_sets *all = ab_malloc(sizeof *all);
	char(*bufs)[SETBUF] = ab_malloc(2 * SETBUF);
	struct scenario *sc = ab_calloc(1, sizeof *sc);
	struct check_run *cr = ab_calloc(2, sizeof *cr);
	if (!all || !bufs || !sc || !cr) {
		ab_free(all);
		ab_free(bufs);
		ab_free(sc);
		ab_free(cr);
		return cli_nomem(c);
	}
	rc = study_sets(&o, all, bufs);
	ab_error err;
	ab_error_clear(&err);
	study *st = NULL;
	outfile_dir *d = NULL, *subs[2] = {NULL, NULL};
	struct schema_errors errs = {0};
	if (!rc && scenario_load_all(o.file, all->set, all->n, sc, &errs, &err) != AB_OK)
		rc = cli_report_all(c, &err, &errs);
	for (int i = 0; !rc && i < sc->nwarnings; i++)
		cli_warn(c, &sc->warnings[i]);
	const struct backend *extra = NULL;
	if (!rc && !strcmp(sc->study.backend, "ipopt") && !(extra = cli_ipopt_module(&err)))
		rc = cli_report(c, &err);
	if (!rc && !(st = study_create(sc, o.kind, extra, &err)))
		rc = err.status == AB_ENOMEM ? cli_nomem(c) : cli_report(c, &err);
	/* the folder before the search, so that a long study is not refused at its end */
	if (!rc && !(d = outfile_dir_open(dir, o.force, &err)))
		rc = cli_report(c, &err);
	if (!rc) {
		struct progress p = {c, study_result(st)->kind, study_result(st)->objective_unit, ab_clock(), 0.0};
		study_set_progress(st, on_progress, &p);
		stop_flag = 0;
		study_set_stop(st, &stop_flag);
		void (*old)(int) = signal(SIGINT, on_sigint);
		ab_status s = study_run(st, &err);
		signal(SIGINT, old);
		cli_progress_done(c);
		const struct study_result *r = study_result(st);
		if (s != AB_OK && r->n == 0) {
			/* nothing was found to keep */
			outfile_dir_abandon(d);
			d = NULL;
			rc = err.status == AB_ENOMEM ? cli_nomem(c) : cli_report(c, &err);
		} else {
			size_t ncr = 0;
			rc = write_all(c, &o, d, dir, st, sc, subs, cr, &ncr);
			if (rc) {
				for (int i = 0; i < 2; i++)
					outfile_dir_abandon(subs[i]);
				outfile_dir_abandon(d);
				d = NULL;
				subs[0] = subs[1] = NULL;
			} else {
				say_result(c, sc, st, dir, cr, ncr);
				if (s != AB_OK)
					rc = cli_report(c, &err);
				else
					rc = exit_for(r);
				for (size_t i = 0; rc == CLI_OK && i < ncr; i++)
					if (cr[i].j.ran && !cr[i].j.holds)
						rc = CLI_CRITERION;
			}
		}
	}
	for (int i = 0; i < 2; i++)
		outfile_dir_close(subs[i]);
	outfile_dir_close(d);
	study_destroy(st);
	ab_free(all);
	ab_free(bufs);
	ab_free(sc);
	ab_free(cr);
	return rc;
}
