/*
 * cmd_run.c - `abeam run SCENARIO`: one scenario run, written as a time series, a summary
 * with the metrics and events, and the figures.
 *
 * Layer 7 (command line). Runs through opt/run.c, writes through reports/. Shows progress
 * on a terminal. Must not hold physics.
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../opt/run.h"
#include "../sim/ab_alloc.h"
#include "../reports/outfile.h"
#include "cli.h"

static const char run_help[] =
	"usage: abeam run SCENARIO [-o DIR] [--set PATH=VALUE]... [--force] [--no-plots]\n"
	"\n"
	"Runs a scenario (two ships, their autopilots, the interaction between them) and writes\n"
	"into DIR (default: run-NAME, NAME the scenario file's):\n"
	"  timeseries.csv    every ship's state, orders and loads per sample, with units, and\n"
	"                    the signed hull-to-hull clearance\n"
	"  summary.json      how the run ended, the metrics (contact, least clearance, CPA,\n"
	"                    COLREG, rudder used, UNREP times), the events, every input resolved\n"
	"  trajectory.png    the tracks and a close-up of the hulls at the least clearance\n"
	"  timeseries.png    clearance, rudder, interaction loads and speeds against time\n"
	"  series-vs-x.png   the same against the stagger of the ships\n"
	"  failure.png       after a failure: the same from just before it, the time left,\n"
	"                    and the run without the crew's reactions beside it\n"
	"Exit code 4 when the hulls touched, 3 when the integrator failed (the outputs hold\n"
	"the run up to the failure).\n"
	"\n"
	"  -o, --output DIR   output folder (made; an existing non-empty one needs --force)\n"
	"  --set PATH=VALUE   override any field of the scenario or its ships (repeatable)\n"
	"  --no-plots         write only the CSV and the JSON\n"
	"  -h, --help         this text\n"
	"\n"
	"example:\n"
	"  abeam run scenarios/library/overtaking.yaml -o out/overtaking\n"
	"  abeam run scenarios/library/overtaking.yaml --set ships.A.failures.rudder_jam_time=\"500 s\"\n";

struct ropts {
	const char *file, *dir;
	int force, plots;
	struct cli_sets sets;
};

/* The run's tap: progress on a terminal. */
struct progress {
	struct cli *c;
	double t_end, shown;
};

static void prog_sample(void *ctx, const struct world_sample *s)
{
	struct progress *p = ctx;
	if (s->t - p->shown >= 0.01 * p->t_end) {
		cli_progress(p->c, "abeam run", s->t / p->t_end);
		p->shown = s->t;
	}
}

static int parse_opts(int argc, char **argv, struct ropts *o)
{
	static const struct option opts[] = {{"output", required_argument, NULL, 'o'}, {"set", required_argument, NULL, 's'},
	                                     {"force", no_argument, NULL, 'f'},        {"no-plots", no_argument, NULL, 'n'},
	                                     {"help", no_argument, NULL, 'h'},         {NULL, 0, NULL, 0}};
	memset(o, 0, sizeof *o);
	o->plots = 1;
	int ch;
	optind = 1;
	while ((ch = getopt_long(argc, argv, "ho:", opts, NULL)) != -1) {
		switch (ch) {
		case 'h': fputs(run_help, stdout); return -1;
		case 'o': o->dir = optarg; break;
		case 'f': o->force = 1; break;
		case 'n': o->plots = 0; break;
		case 's':
			if (!cli_add_set(&o->sets, optarg))
				return CLI_USAGE;
			break;
		default: return cli_usage_error("run", "unknown option");
		}
	}
	if (optind != argc - 1)
		return cli_usage_error("run", "expected one SCENARIO file");
	o->file = argv[optind];
	return 0;
}

/* The output folder, made once the world is built (run_hooks.before): a start the world
 * refuses makes no folder, and a non-empty one without --force is refused before the run. */
struct folder {
	const char *dir;
	int force;
	outfile_dir *d;
};

static ab_status make_folder(void *ctx, ab_error *err)
{
	struct folder *f = ctx;
	f->d = outfile_dir_open(f->dir, f->force, err);
	return f->d ? AB_OK : err->status;
}

/* Everything the run writes; on any failure what was written is taken back. */
static int write_all(struct cli *c, const struct ropts *o, struct folder *fo, const struct scenario *sc,
                     const trace *tr, const trace *without, const struct run_result *r, ab_status run,
                     const ab_error *err)
{
	int rc = cli_write_run(c, fo->d, sc, tr, without, r, run, err, o->plots);
	if (rc) {
		outfile_dir_abandon(fo->d);
		fo->d = NULL;
	}
	return rc;
}

int cmd_run(struct cli *c, int argc, char **argv)
{
	struct ropts o;
	int rc = parse_opts(argc, argv, &o);
	if (rc)
		return rc < 0 ? CLI_OK : rc;
	char dir[1024];
	if (o.dir)
		ab_strlcpy(dir, o.dir, sizeof dir);
	else
		cli_default_dir("run-", o.file, dir, sizeof dir);
	struct scenario *sc = ab_calloc(1, sizeof *sc);
	trace *tr = trace_create(), *without = o.plots ? trace_create() : NULL; /* without: for failure.png */
	if (!sc || !tr || (o.plots && !without)) {
		ab_free(sc);
		trace_destroy(tr);
		trace_destroy(without);
		return cli_nomem(c);
	}
	ab_error err;
	ab_error_clear(&err);
	struct schema_errors all = {0}; /* every error of the file; empty when it loaded */
	ab_status s = scenario_load_all(o.file, o.sets.set, o.sets.n, sc, &all, &err);
	for (int i = 0; s == AB_OK && i < sc->nwarnings; i++)
		cli_warn(c, &sc->warnings[i]);
	struct folder fo = {dir, o.force, NULL};
	struct progress prog = {c, sc->duration, 0.0};
	struct world_recorder tap = {&prog, prog_sample, NULL, 1};
	struct run_hooks hooks = {&tap, make_folder, &fo, without};
	struct run_result r;
	memset(&r, 0, sizeof r);
	if (s == AB_OK)
		s = run_execute(sc, NULL, &hooks, tr, &r, &err);
	cli_progress_done(c);
	if (!r.ran || s == AB_ENOMEM) {
		/* refused, or out of memory (the trace is incomplete): nothing is written, and a
		 * folder made for the run is taken back */
		outfile_dir_abandon(fo.d);
		rc = cli_report_all(c, &err, &all);
	} else {
		rc = write_all(c, &o, &fo, sc, tr, without, &r, s, &err);
		if (!rc && s < 0)
			rc = cli_report(c, &err); /* the integrator failed: the outputs hold the run up to it */
		else if (!rc && !r.verdict.pass) {
			const struct run_limit *l = &r.verdict.lim[r.verdict.failed];
			fprintf(stderr, "abeam: %s: safety limit %s violated: %s\n", sc->name, l->name, l->text);
			rc = CLI_CRITERION;
		}
		outfile_dir_close(fo.d); /* NULL when write_all took it back */
	}
	if (c->verbosity > 0 && r.ran && s != AB_ENOMEM && (rc == CLI_OK || rc == CLI_CRITERION || s == AB_ENUM)) {
		const char *how = s == AB_CONTACT ? "stopped at contact" : s < 0 ? "failed" : "completed";
		/* an UNREP that never came alongside says so */
		const char *alongside = sc->has_unrep && isnan(r.m.time_to_station) ? "; never on station" : "";
		if (sc->nships > 1)
			fprintf(stderr, "abeam: %s: %s at %.0f s%s; least clearance %.1f m at %.0f s; written to %s/\n",
			        sc->name, how, r.m.duration, alongside, r.m.min_clearance, r.m.min_clearance_time, dir);
		else
			fprintf(stderr, "abeam: %s: %s at %.0f s (one ship); written to %s/\n", sc->name, how, r.m.duration,
			        dir);
	}
	ab_free(sc);
	trace_destroy(tr);
	trace_destroy(without);
	return rc;
}
