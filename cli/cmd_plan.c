/*
 * cmd_plan.c - `abeam plan SCENARIO`: the operational plan of an UNREP or an overtaking
 * and its guidance report: the runs and studies of opt/plan.c, written as plan.json,
 * the report (report.html, report.pdf) and the runs behind it.
 *
 * Layer 7 (command line). Progress on a terminal with the stage and the time left;
 * Ctrl-C stops and writes what was done. Under an MPI launch (docs/cluster.md §8) every
 * rank makes the shared stages, each its share of the rest, and rank 0 gathers, merges
 * and writes. Must not hold physics.
 */
#include <getopt.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "../opt/plan.h"
#include "../reports/outfile.h"
#include "../reports/planjson.h"
#include "../reports/report.h"
#include "../sim/ab_alloc.h"
#include "cli.h"
#include "ranks.h"

#ifndef ABEAM_VERSION
#define ABEAM_VERSION "0"
#endif

static const char plan_help[] =
	"usage: abeam plan SCENARIO [-o DIR] [--set PATH=VALUE]... [--force] [--no-report]\n"
	"\n"
	"The operational plan of an UNREP or an overtaking and its guidance report. Runs the\n"
	"scenario, finds the minimum safe and the recommended lateral separation against a\n"
	"rudder failure at the worst instant, the time left after a rudder jam and a hard\n"
	"over at three separations with and without the crew's reaction, the safe envelopes\n"
	"against speed and, in waves, against the wave height and angle, and (UNREP) the\n"
	"breakaway settings; the scenario's plan: block says which (docs/plan.md). Writes\n"
	"into DIR (default: plan-NAME):\n"
	"  report.html       the guidance report, one self-contained file: the guidance card\n"
	"                    first, every number linked to its evidence in the pages after\n"
	"  report.pdf        the same, for print\n"
	"  plan.json         every number of the report, the card first\n"
	"  plan-timing.json  wall time and worlds run\n"
	"  nominal/          `abeam run` outputs of the scenario as planned\n"
	"  binding/          the same for the failure that sets the minimum separation\n"
	"Exit code 0 when the plan was made (also when the scenario as planned breaks a limit:\n"
	"the report says so), 3 when the nominal run failed, 130 when stopped by Ctrl-C (what\n"
	"was done is written).\n"
	"\n"
	"  -o, --output DIR   output folder (an existing non-empty one needs --force)\n"
	"  --set PATH=VALUE   override any field of the scenario, its ships or its plan: block\n"
	"  --no-report        only plan.json and the runs\n"
	"  -h, --help         this text\n"
	"\n"
	"In an MPI build, `mpirun -n K abeam plan ...` shares the studies out over K ranks\n"
	"and writes what one process would (docs/cluster.md).\n"
	"\n"
	"example:\n"
	"  abeam plan scenarios/library/unrep-waves.yaml -o out/plan\n";

struct popts {
	const char *file, *dir;
	int force, report;
	struct cli_sets sets;
};

static int parse_opts(int argc, char **argv, struct popts *o)
{
	static const struct option opts[] = {{"output", required_argument, NULL, 'o'}, {"set", required_argument, NULL, 's'},
	                                     {"force", no_argument, NULL, 'f'},        {"no-report", no_argument, NULL, 'n'},
	                                     {"help", no_argument, NULL, 'h'},         {NULL, 0, NULL, 0}};
	memset(o, 0, sizeof *o);
	o->report = 1;
	int ch;
	optind = 1;
	while ((ch = getopt_long(argc, argv, "ho:", opts, NULL)) != -1) {
		switch (ch) {
		case 'h': fputs(plan_help, stdout); return -1;
		case 'o': o->dir = optarg; break;
		case 'f': o->force = 1; break;
		case 'n': o->report = 0; break;
		case 's':
			if (!cli_add_set(&o->sets, optarg))
				return CLI_USAGE;
			break;
		default: return cli_usage_error("plan", "unknown option");
		}
	}
	if (optind != argc - 1)
		return cli_usage_error("plan", "expected one SCENARIO file");
	o->file = argv[optind];
	return 0;
}

static volatile sig_atomic_t stop_flag;

static void on_sigint(int sig)
{
	(void)sig;
	stop_flag = 1;
	signal(SIGINT, SIG_DFL);
}

struct progress {
	struct cli *c;
	double t0, shown;
};

static void on_progress(void *ctx, const char *stage, double fraction)
{
	struct progress *p = ctx;
	double t = ab_clock();
	if (!p->c->progress || t - p->shown < 0.2)
		return;
	p->shown = t;
	char what[160];
	double el = t - p->t0;
	if (fraction > 0.05)
		snprintf(what, sizeof what, "abeam plan: %s, about %.0f s left", stage, el * (1.0 - fraction) / fraction);
	else
		snprintf(what, sizeof what, "abeam plan: %s", stage);
	cli_progress(p->c, what, fraction);
}

/* ---- outputs -------------------------------------------------------------------------------- */

struct out_ctx {
	const struct planjson *pj;
	const struct plan_result *r;
};

static void json_writer(FILE *f, const void *ctx)
{
	planjson_write(f, ((const struct out_ctx *)ctx)->pj);
}

static void timing_writer(FILE *f, const void *ctx)
{
	const struct plan_result *r = ((const struct out_ctx *)ctx)->r;
	fprintf(f, "{\n  \"wall_time_s\": %.6g,\n  \"runs\": %ld,\n  \"runs_per_s\": %.6g,\n  \"stages\": [", r->wall,
	        r->runs, r->wall > 0 ? (double)r->runs / r->wall : 0.0);
	for (size_t i = 0; i < r->nstages; i++)
		fprintf(f, "%s\n    {\"stage\": \"%s\", \"wall_time_s\": %.6g, \"runs\": %ld}", i ? "," : "", r->stage[i].name,
		        r->stage[i].wall, r->stage[i].runs);
	fprintf(f, "%s]\n}\n", r->nstages ? "\n  " : "");
}

/* A run of the plan written as `abeam run` writes it, into DIR/name. */
static int write_run(struct cli *c, const char *dir, const char *name, const struct scenario *sc, const trace *tr,
                     const trace *without, const struct run_result *r, ab_status s, const char *msg,
                     outfile_dir **sub)
{
	char path[1200];
	ab_format(path, sizeof path, "%s/%s", dir, name);
	ab_error err;
	ab_error_clear(&err);
	*sub = outfile_dir_open(path, true, &err);
	if (!*sub)
		return cli_report(c, &err);
	if (s < 0)
		ab_fail(&err, s, "%s", msg && msg[0] ? msg : "the run failed");
	return cli_write_run(c, *sub, sc, tr, r->has_without ? without : NULL, r, s, &err, 1);
}

static int write_all(struct cli *c, const struct popts *o, outfile_dir *d, const char *dir, const plan *pl,
                     outfile_dir **subs)
{
	const struct plan_result *r = plan_result(pl);
	const struct scenario *sc = plan_scenario(pl);
	int rc = write_run(c, dir, "nominal", sc, plan_nominal_trace(pl), plan_nominal_without(pl), &r->nominal,
	                   r->nominal_status, r->nominal_message, &subs[0]);
	if (!rc && r->binding_case >= 0 && r->binding.ran)
		rc = write_run(c, dir, "binding", plan_binding_scenario(pl), plan_binding_trace(pl), plan_binding_without(pl),
		               &r->binding, r->binding_status, "", &subs[1]);
	const char *sets[CLI_MAX_SETS];
	char buf[CLI_MAX_SETS][200];
	for (size_t i = 0; i < o->sets.n; i++) {
		snprintf(buf[i], sizeof buf[i], "%s=%s", o->sets.set[i].path, o->sets.set[i].value);
		sets[i] = buf[i];
	}
	struct planjson pj = {r, sc, o->file, ABEAM_VERSION, sets, o->sets.n};
	struct out_ctx oc = {&pj, r};
	if (!rc)
		rc = cli_write_file(c, d, "plan.json", json_writer, &oc);
	if (!rc)
		rc = cli_write_file(c, d, "plan-timing.json", timing_writer, &oc);
	if (!rc && o->report) {
		ab_error err;
		ab_error_clear(&err);
		const struct plot_api *api = cli_plot_module(&err);
		struct report_in in = {pl, o->file, ABEAM_VERSION, sets, o->sets.n};
		if (!api || report_write(api, d, &in, &err))
			rc = cli_report(c, &err);
	}
	return rc;
}

static void say(struct cli *c, const plan *pl, const char *dir)
{
	if (c->verbosity <= 0)
		return;
	const struct plan_result *r = plan_result(pl);
	const struct scenario *sc = plan_scenario(pl);
	fprintf(stderr, "abeam: plan of %s%s: %ld runs in %.1f s\n", sc->name, r->stopped ? " (stopped: partial)" : "",
	        r->runs, r->wall);
	if (r->clearance_ok)
		fprintf(stderr, "abeam:   minimum safe %s=%s, recommended %s\n", r->var_path, r->clearance.text[0],
		        r->clearance.recommended_text);
	else
		fprintf(stderr, "abeam:   no minimum safe separation: %s\n", r->clearance_message);
	fprintf(stderr, "abeam:   report: %s/report.html (and report.pdf)\n", dir);
}

/* Every part's start agreed: rank 0 says when another could not start (its messages are
 * silenced), and every rank returns rank 0's code. */
static int agree(struct cli *c, int rc)
{
	int worst = ranks_max(rc != 0);
	if (ranks_rank() == 0 && !rc && worst) {
		fprintf(stderr, "abeam: plan: another rank of the %d could not start (its messages are silenced: run the "
		        "command alone there to see them)\n", ranks_size());
		rc = CLI_INPUT;
	}
	(void)c;
	ranks_bcast(&rc, sizeof rc);
	return rc;
}

/* The parts' results gathered on rank 0 and merged into its plan; 0 or the exit code (on
 * every rank). */
static int gather(struct cli *c, plan *pl)
{
	int k = ranks_size(), lead = ranks_rank() == 0, rc = 0;
	size_t n = sizeof(struct plan_result);
	unsigned char *all = lead ? ab_malloc((size_t)k * n) : NULL;
	if (lead && !all)
		ranks_abort(cli_nomem(c)); /* the others wait in the gather: end them too */
	ranks_gather(plan_result(pl), n, all);
	for (int r = 1; lead && r < k && !rc; r++) {
		ab_error err;
		ab_error_clear(&err);
		if (plan_merge(pl, (const struct plan_result *)(const void *)(all + (size_t)r * n), r, &err) != AB_OK)
			rc = cli_report(c, &err);
	}
	ab_free(all);
	ranks_bcast(&rc, sizeof rc);
	return rc;
}

static int plan_main(struct cli *c, int argc, char **argv)
{
	struct popts o;
	int rc = parse_opts(argc, argv, &o);
	if (rc)
		return rc < 0 ? CLI_OK : rc;
	char dir[1024];
	if (o.dir)
		ab_strlcpy(dir, o.dir, sizeof dir);
	else
		cli_default_dir("plan-", o.file, dir, sizeof dir);
	struct scenario *sc = ab_calloc(1, sizeof *sc);
	if (!sc)
		return cli_nomem(c);
	ab_error err;
	ab_error_clear(&err);
	plan *pl = NULL;
	outfile_dir *d = NULL, *subs[2] = {NULL, NULL};
	struct schema_errors all = {0};
	if (scenario_load_all(o.file, o.sets.set, o.sets.n, sc, &all, &err) != AB_OK)
		rc = cli_report_all(c, &err, &all);
	for (int i = 0; !rc && i < sc->nwarnings; i++)
		cli_warn(c, &sc->warnings[i]);
	const struct backend *extra = NULL;
	if (!rc && !strcmp(sc->study.backend, "ipopt") && !(extra = cli_ipopt_module(&err)))
		rc = cli_report(c, &err);
	if (!rc && !(pl = plan_create(sc, extra, &err)))
		rc = err.status == AB_ENOMEM ? cli_nomem(c) : cli_report(c, &err);
	int lead = ranks_rank() == 0, many = ranks_size() > 1;
	if (!rc && lead && !(d = outfile_dir_open(dir, o.force, &err)))
		rc = cli_report(c, &err);
	if (many)
		rc = agree(c, rc);
	if (rc && d) {
		outfile_dir_abandon(d); /* another rank's start failed: nothing is written */
		d = NULL;
	}
	if (!rc) {
		struct progress p = {c, ab_clock(), 0.0};
		plan_set_progress(pl, on_progress, &p);
		plan_set_share(pl, ranks_rank(), ranks_size());
		stop_flag = 0;
		plan_set_stop(pl, &stop_flag);
		void (*old)(int) = signal(SIGINT, on_sigint);
		ab_status s = plan_run(pl, &err);
		signal(SIGINT, old);
		cli_progress_done(c);
		const struct plan_result *r = plan_result(pl);
		/* the same on every part (the nominal run and the shared stages are each part's) but
		 * for memory: agreed so that no rank waits in the gather alone */
		int failed = s == AB_ENOMEM || !r->nominal.ran;
		if (many && ranks_max(failed) && !failed) {
			s = AB_ENOMEM;
			ab_fail(&err, AB_ENOMEM, "another rank ran out of memory");
			failed = 1;
		}
		if (!failed && many && (rc = gather(c, pl)) != 0) {
			outfile_dir_abandon(d);
			d = NULL;
		} else if (!lead) {
			rc = 0; /* rank 0 writes and says; its code is every rank's (below) */
		} else if (failed) {
			outfile_dir_abandon(d);
			d = NULL;
			rc = s == AB_ENOMEM ? cli_nomem(c) : cli_report(c, &err);
		} else {
			rc = write_all(c, &o, d, dir, pl, subs);
			if (rc) {
				for (int i = 0; i < 2; i++)
					outfile_dir_abandon(subs[i]);
				subs[0] = subs[1] = NULL;
				outfile_dir_abandon(d);
				d = NULL;
			} else {
				say(c, pl, dir);
				if (r->stopped)
					rc = 130;
				else if (r->nominal_status < 0)
					rc = cli_exit_code(r->nominal_status);
			}
		}
	}
	if (many)
		ranks_bcast(&rc, sizeof rc); /* rank 0's: every rank exits with it */
	for (int i = 0; i < 2; i++)
		outfile_dir_close(subs[i]);
	outfile_dir_close(d);
	plan_destroy(pl);
	ab_free(sc);
	return rc;
}

int cmd_plan(struct cli *c, int argc, char **argv)
{
	char msg[512];
	if (ranks_begin(msg, sizeof msg) != 0) {
		fprintf(stderr, "abeam: plan: %s\n", msg);
		return CLI_USAGE;
	}
	if (ranks_rank() > 0)
		cli_quiet_rank(c); /* rank 0 prints for all */
	int rc = plan_main(c, argc, argv);
	ranks_end();
	return rc;
}
