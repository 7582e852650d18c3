/*
 * cmd_sweep.c - `abeam sweep SCENARIO --grid PATH=FROM:TO:N ...`: the scenario run at
 * every point of a grid over up to three of its fields, written as sweep.csv, sweep.json
 * and heatmaps or line plots with the safety limit; checkpointed, so that a sweep stopped
 * by Ctrl-C or killed resumes with --resume.
 *
 * Layer 7 (command line). Parses the grid with the fields' units, runs opt/sweep.c,
 * writes through reports/. Progress on a terminal; SIGINT stops it cleanly (exit 130,
 * the checkpoint kept). Under an MPI launch (cli/ranks.c) the points are dealt to the
 * ranks in rounds and rank 0 gathers, checkpoints and writes them, the bytes of a
 * one-rank run (docs/cluster.md). Must not hold physics, nor call MPI itself.
 */
#include <getopt.h>
#include <math.h>
#include <omp.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "../opt/sweep.h"
#include "../reports/fig_sweep.h"
#include "../reports/outfile.h"
#include "../reports/sweepout.h"
#include "../sim/ab_alloc.h"
#include "cli.h"
#include "ranks.h"

#ifndef ABEAM_VERSION
#define ABEAM_VERSION "0"
#endif

static const char sweep_help[] =
	"usage: abeam sweep SCENARIO --grid PATH=FROM:TO:N [--grid ...] [-o DIR] [-j THREADS]\n"
	"                   [--resume] [--force] [--set PATH=VALUE]... [--no-plots]\n"
	"\n"
	"Runs the scenario at every point of a grid over up to three of its fields (any\n"
	"quantity --set can change), N values of each from FROM to TO, and judges each run by\n"
	"the scenario's safety: limits (docs/sweeps.md). Writes into DIR (default: sweep-NAME):\n"
	"  sweep.csv          one row per point in grid order (the last --grid varies fastest):\n"
	"                     the grid's values with their units, the run's status, contact,\n"
	"                     least clearance and its time, CPA, UNREP's time to clear and RMS\n"
	"                     clearance error, each ship's largest rudder, after a failure the\n"
	"                     least clearance, the time to react and to contact, the verdict\n"
	"                     and the first limit violated\n"
	"  sweep.json         the grid, the counts, how many points are safe and the safe\n"
	"                     region's bounds, the version, the scenario file and --set values\n"
	"  clearance.png      two variables: the least clearance as a heatmap, the safety\n"
	"                     limit contoured, unsafe points crossed; one variable: a line plot\n"
	"  time-to-react.png  the same of the time to react, when a ship has a failure\n"
	"  sweep.checkpoint   every point as it is done (kept; --resume reads it)\n"
	"Exit code 0 when done, 4 when no point of the grid is safe, 130 when stopped by\n"
	"Ctrl-C (resume with the same command and --resume), 5 when a file cannot be written.\n"
	"Under mpirun or srun (a build with -DABEAM_MPI=ON) the points are split over the\n"
	"ranks and rank 0 writes what one process would (docs/cluster.md).\n"
	"\n"
	"  --grid PATH=FROM:TO:N  a grid variable: FROM and TO with their units where the\n"
	"                         field has a dimension, N >= 2 values (repeatable, at most 3)\n"
	"  -o, --output DIR       output folder (an existing non-empty one needs --force or\n"
	"                         --resume)\n"
	"  -j, --threads N        worlds run at once (default: every core, or OMP_NUM_THREADS)\n"
	"  --resume               go on from DIR/sweep.checkpoint (the same scenario, --set\n"
	"                         values and grid: another sweep's checkpoint is refused)\n"
	"  --force                start again in an existing folder\n"
	"  --set PATH=VALUE       override any field of the scenario or its ships (repeatable)\n"
	"  --no-plots             no figures\n"
	"  -h, --help             this text\n"
	"\n"
	"examples:\n"
	"  abeam sweep scenarios/library/unrep-calm.yaml --grid unrep.clearance=20m:80m:13 \\\n"
	"      --grid ships.A.initial.speed=10kn:16kn:7 -o out/sweep\n"
	"  abeam sweep scenarios/library/unrep-rudder-failure.yaml --grid unrep.clearance=25m:60m:8 \\\n"
	"      --grid ships.A.failures.hard_over_time=1000s:2400s:8 -o out/hard-over -j 2\n"
	"  abeam sweep scenarios/library/overtaking.yaml --grid ships.B.initial.y=-40m:-200m:17\n";

struct wopts {
	const char *file, *dir;
	int force, resume, plots, threads;
	struct cli_sets sets;
	char *grid[SWEEP_MAX_VARS];
	int ngrid;
};

enum { O_GRID = 256, O_RESUME, O_FORCE, O_SET, O_NOPLOTS };

static int parse_threads(const char *t, int *out)
{
	char *e;
	long v = strtol(t, &e, 10);
	if (*e || e == t || v < 1 || v > 1024)
		return cli_usage_error("sweep", "-j %s: give the number of threads, 1 to 1024", t);
	*out = (int)v;
	return 0;
}

static int parse_opts(int argc, char **argv, struct wopts *o)
{
	static const struct option opts[] = {
		{"output", required_argument, NULL, 'o'},   {"threads", required_argument, NULL, 'j'},
		{"grid", required_argument, NULL, O_GRID},  {"resume", no_argument, NULL, O_RESUME},
		{"force", no_argument, NULL, O_FORCE},      {"set", required_argument, NULL, O_SET},
		{"no-plots", no_argument, NULL, O_NOPLOTS}, {"help", no_argument, NULL, 'h'},
		{NULL, 0, NULL, 0}};
	memset(o, 0, sizeof *o);
	o->plots = 1;
	int ch, rc;
	optind = 1;
	while ((ch = getopt_long(argc, argv, "ho:j:", opts, NULL)) != -1) {
		switch (ch) {
		case 'h': fputs(sweep_help, stdout); return -1;
		case 'o': o->dir = optarg; break;
		case 'j':
			if ((rc = parse_threads(optarg, &o->threads)) != 0)
				return rc;
			break;
		case O_RESUME: o->resume = 1; break;
		case O_FORCE: o->force = 1; break;
		case O_NOPLOTS: o->plots = 0; break;
		case O_SET:
			if (!cli_add_set(&o->sets, optarg))
				return CLI_USAGE;
			break;
		case O_GRID:
			if (o->ngrid >= SWEEP_MAX_VARS)
				return cli_usage_error("sweep", "--grid: at most %d grid variables", SWEEP_MAX_VARS);
			o->grid[o->ngrid++] = optarg;
			break;
		default: return cli_usage_error("sweep", "unknown option");
		}
	}
	if (optind != argc - 1)
		return cli_usage_error("sweep", "expected one SCENARIO file");
	if (o->ngrid == 0)
		return cli_usage_error("sweep", "--grid PATH=FROM:TO:N is needed (e.g. --grid unrep.clearance=20m:80m:13)");
	if (o->resume && o->force)
		return cli_usage_error("sweep", "--resume goes on from the checkpoint, --force starts again: not both");
	o->file = argv[optind];
	return 0;
}

/* ---- the grid: PATH=FROM:TO:N with the field's units ---------------------------------- */

/* The part of text between separators, trimmed, into buf. */
static void trimmed(const char *a, size_t len, char *buf, size_t n)
{
	while (len > 0 && (*a == ' ' || *a == '\t')) {
		a++;
		len--;
	}
	while (len > 0 && (a[len - 1] == ' ' || a[len - 1] == '\t'))
		len--;
	if (len >= n)
		len = n - 1;
	memcpy(buf, a, len);
	buf[len] = '\0';
}

/* FROM and TO of one --grid read with the dimension of its field (a bare number but 0 is
 * refused, with the fix, where the field has a dimension). */
static int grid_ends(const char *arg, const char *path, const char *parts[2], units_dim dim, const char *n_text,
                     struct sweep_var *v)
{
	double f;
	char sym[48];
	units_shown(dim, &f, sym, sizeof sym);
	bool dimensional = sym[0] != '\0';
	char fix[2][160];
	bool bare = false;
	const char *first = NULL;
	for (int k = 0; k < 2; k++) {
		double num;
		bool b = dimensional && units_parse_number(parts[k], &num) && num != 0.0;
		if (b && !first)
			first = parts[k];
		snprintf(fix[k], sizeof fix[k], "%s%s%s", parts[k], b ? " " : "", b ? sym : "");
		bare = bare || b;
	}
	if (bare)
		return cli_usage_error("sweep", "--grid %s: %s has no unit; write --grid \"%s=%s:%s:%s\"", arg, first, path,
		                       fix[0], fix[1], n_text);
	double *out[2] = {&v->from, &v->to};
	for (int k = 0; k < 2; k++) {
		ab_error e;
		if (units_parse(parts[k], dim, out[k], NULL, &e) != AB_OK)
			return cli_usage_error("sweep", "--grid %s: %s %s", arg, k ? "TO" : "FROM", e.msg);
	}
	return 0;
}

/* One --grid into v, the path looked up in sc. */
static int parse_grid(const char *arg, const struct scenario *sc, struct sweep_var *v, char ends[2][64])
{
	memset(v, 0, sizeof *v);
	const char *eq = strchr(arg, '=');
	const char *c1 = eq ? strchr(eq + 1, ':') : NULL, *c2 = c1 ? strchr(c1 + 1, ':') : NULL;
	if (!eq || eq == arg || !c1 || !c2 || strchr(c2 + 1, ':'))
		return cli_usage_error("sweep", "--grid %s: give PATH=FROM:TO:N, with units (e.g. --grid "
		                                "unrep.clearance=20m:80m:13)", arg);
	char n_text[32];
	if ((size_t)(eq - arg) >= sizeof v->path)
		return cli_usage_error("sweep", "--grid %s: the path is too long", arg);
	trimmed(arg, (size_t)(eq - arg), v->path, sizeof v->path);
	trimmed(eq + 1, (size_t)(c1 - eq - 1), ends[0], 64);
	trimmed(c1 + 1, (size_t)(c2 - c1 - 1), ends[1], 64);
	trimmed(c2 + 1, strlen(c2 + 1), n_text, sizeof n_text);
	char *e;
	long n = strtol(n_text, &e, 10);
	if (!n_text[0] || *e || n < 2 || n > SWEEP_MAX_N)
		return cli_usage_error("sweep", "--grid %s: N is the number of values, a whole number from 2 to %d, "
		                                "not \"%s\"", arg, SWEEP_MAX_N, n_text);
	v->n = (int)n;
	if (!ends[0][0] || !ends[1][0])
		return cli_usage_error("sweep", "--grid %s: FROM and TO are both needed", arg);
	units_dim dim;
	ab_error err;
	if (sweep_var_dim(sc, v->path, &dim, &err) != AB_OK)
		return cli_usage_error("sweep", "--grid %s: %s", arg, err.msg);
	const char *parts[2] = {ends[0], ends[1]};
	return grid_ends(arg, v->path, parts, dim, n_text, v);
}

/* The scenario loaded with the user's --set pairs and `path=value` after them; every
 * error of the file into all (may be NULL). */
static ab_status load_with(const struct wopts *o, const char *path, const char *value, struct scenario *sc,
                           struct schema_errors *all, ab_error *err)
{
	struct shipfile_set sets[CLI_MAX_SETS + 1];
	size_t n = 0;
	for (size_t i = 0; i < o->sets.n; i++)
		sets[n++] = o->sets.set[i];
	if (path)
		sets[n++] = (struct shipfile_set){path, value};
	return scenario_load_all(o->file, sets, n, sc, all, err);
}

/* Each variable's ends as the loader would make them (`--set PATH=FROM`, `=TO`) against
 * the sweep's own writing of them: a field the loader derives others from is refused. */
static int check_derived(struct cli *c, const struct wopts *o, const sweep *sw, char ends[][2][64])
{
	struct scenario *sc = ab_calloc(1, sizeof *sc);
	if (!sc)
		return cli_nomem(c);
	int rc = 0;
	for (size_t i = 0; !rc && i < sweep_nvars(sw); i++)
		for (int k = 0; !rc && k < 2; k++) {
			const struct sweep_var *v = sweep_var(sw, i);
			ab_error err;
			if (load_with(o, v->path, ends[i][k], sc, NULL, &err) != AB_OK)
				rc = cli_usage_error("sweep", "--grid %s: %s", o->grid[i], err.msg);
			else if (sweep_check_loaded(sw, i, k ? v->to : v->from, sc, &err) != AB_OK)
				rc = cli_usage_error("sweep", "--grid %s: %s", o->grid[i], err.msg);
		}
	ab_free(sc);
	return rc;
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
	size_t first;      /* [-] points done before this run (resumed) */
	double t0, shown;  /* [s] */
};

static void on_progress(void *ctx, size_t done, size_t total)
{
	struct progress *p = ctx;
	double t = ab_clock();
	if (!p->c->progress || (t - p->shown < 0.2 && done < total))
		return;
	p->shown = t;
	double rate = (double)(done - p->first) / fmax(t - p->t0, 1e-9);
	fprintf(stderr, "\r\033[Kabeam sweep: %zu of %zu points (%.1f/s)", done, total, rate);
	if (rate > 0.0 && done < total)
		fprintf(stderr, ", %.0f s left", (double)(total - done) / rate);
	fflush(stderr);
}

/* ---- outputs -------------------------------------------------------------------------------- */

struct out_ctx {
	const sweep *sw;
	const struct sweepout_meta *meta;
};

static void csv_writer(FILE *f, const void *ctx)
{
	sweepout_csv(f, ((const struct out_ctx *)ctx)->sw);
}

static void json_writer(FILE *f, const void *ctx)
{
	const struct out_ctx *k = ctx;
	sweepout_json(f, k->sw, k->meta);
}

/* One figure of the sweep into d. */
static ab_status figure(const struct plot_api *api, outfile_dir *d, const sweep *sw, const char *name,
                        const struct fig_sweep_map *m, ab_error *err)
{
	char path[1200];
	if (!outfile_dir_path(d, name, path, sizeof path))
		return ab_fail(err, AB_EUSAGE, "the output folder's path is too long");
	ab_status s = sweep_nvars(sw) == 2 ? fig_sweep_heatmap(api, path, sw, m, err) : fig_sweep_line(api, path, sw, m, err);
	return s == AB_OK ? outfile_dir_wrote(d, name, err) : s;
}

static int write_figures(struct cli *c, outfile_dir *d, const sweep *sw)
{
	const struct sweep_info *in = sweep_info(sw);
	const struct scenario *sc = sweep_scenario(sw);
	if (sweep_nvars(sw) > 2 || !in->two_ships) {
		if (c->verbosity > 1)
			fprintf(stderr, "abeam: no figures for a grid over %zu variables%s\n", sweep_nvars(sw),
			        in->two_ships ? "" : " of one ship");
		return CLI_OK;
	}
	ab_error err;
	const struct plot_api *api = cli_plot_module(&err);
	if (!api)
		return cli_report(c, &err);
	int map = sweep_nvars(sw) == 2;
	char title[200], limit[96], label[160];
	snprintf(title, sizeof title, "%s: least clearance", sc->name);
	if (in->limit > 0.0)
		snprintf(limit, sizeof limit, "safety limit %.4g m", in->limit);
	else
		snprintf(limit, sizeof limit, "contact (0 m)");
	snprintf(label, sizeof label, "least clearance [m]%s", map ? "; \xc3\x97: unsafe" : "");
	struct fig_sweep_map m = {SWEEP_MIN_CLEARANCE, title, label, in->limit, limit};
	ab_status s = figure(api, d, sw, "clearance.png", &m, &err);
	if (s == AB_OK && in->has_failure) {
		snprintf(title, sizeof title, "%s: time to react after the failure", sc->name);
		snprintf(label, sizeof label, "time to react [s] (to %.4g m)%s", in->limit,
		         map ? "; top: never; \xc3\x97: unsafe" : "; no point: never");
		snprintf(limit, sizeof limit, "safety limit %.4g s", in->react_limit);
		struct fig_sweep_map r = {SWEEP_TIME_TO_REACT, title, label, in->react_limit, limit};
		s = figure(api, d, sw, "time-to-react.png", &r, &err);
	}
	return s == AB_OK ? CLI_OK : cli_report(c, &err);
}

static int write_all(struct cli *c, const struct wopts *o, outfile_dir *d, const sweep *sw)
{
	const char *sets[CLI_MAX_SETS];
	char buf[CLI_MAX_SETS][160];
	for (size_t i = 0; i < o->sets.n; i++) {
		snprintf(buf[i], sizeof buf[i], "%s=%s", o->sets.set[i].path, o->sets.set[i].value);
		sets[i] = buf[i];
	}
	struct sweepout_meta meta = {ABEAM_VERSION, o->file, sets, o->sets.n};
	struct out_ctx k = {sw, &meta};
	int rc = cli_write_file(c, d, "sweep.csv", csv_writer, &k);
	if (!rc)
		rc = cli_write_file(c, d, "sweep.json", json_writer, &k);
	if (!rc && o->plots)
		rc = write_figures(c, d, sw);
	return rc;
}

/* The command again with --resume, quoted for a shell, into buf. */
static void resume_command(int argc, char **argv, char *buf, size_t n)
{
	snprintf(buf, n, "abeam");
	for (int i = 0; i < argc; i++) {
		if (!strcmp(argv[i], "--force") || !strcmp(argv[i], "--resume"))
			continue;
		size_t k = strlen(buf);
		if (strpbrk(argv[i], " \t\"'$`\\*?[]()<>|&;#~") && !strchr(argv[i], '\''))
			snprintf(buf + k, n - k, " '%s'", argv[i]);
		else
			snprintf(buf + k, n - k, " %s", argv[i]);
	}
	size_t k = strlen(buf);
	snprintf(buf + k, n - k, " --resume");
}

/* The summary line; ran points run here in wall [s] on nranks ranks of threads each. */
static void say_done(const struct cli *c, const sweep *sw, const char *dir, int threads, int nranks, size_t ran,
                     double wall)
{
	if (c->verbosity <= 0)
		return;
	const struct sweep_info *in = sweep_info(sw);
	fprintf(stderr, "abeam: sweep of %s: %zu points, %zu safe, %zu unsafe", sweep_scenario(sw)->name, in->npoints,
	        in->safe, in->done - in->safe);
	if (in->failed)
		fprintf(stderr, " (%zu runs failed)", in->failed);
	if (ran && nranks > 1)
		fprintf(stderr, "; %zu run in %.1f s (%.1f worlds/s on %d ranks of %d thread%s)", ran, wall,
		        (double)ran / fmax(wall, 1e-9), nranks, threads, threads == 1 ? "" : "s");
	else if (ran)
		fprintf(stderr, "; %zu run in %.1f s (%.1f worlds/s on %d thread%s)", ran, wall,
		        (double)ran / fmax(wall, 1e-9), threads, threads == 1 ? "" : "s");
	if (in->resumed)
		fprintf(stderr, ", %zu read back from the checkpoint", in->resumed);
	fprintf(stderr, "; written to %s/\n", dir);
}

static void default_dir(const char *file, char *buf, size_t n)
{
	const char *base = strrchr(file, '/');
	base = base ? base + 1 : file;
	const char *dot = strrchr(base, '.');
	ab_format(buf, n, "sweep-%.*s", dot ? (int)(dot - base) : (int)strlen(base), base);
}

/* The grid read against the scenario and the sweep made; 0 or the exit code. */
static int make_sweep(struct cli *c, const struct wopts *o, const struct scenario *sc, sweep **out)
{
	struct sweep_var v[SWEEP_MAX_VARS];
	char ends[SWEEP_MAX_VARS][2][64];
	*out = NULL;
	for (int i = 0; i < o->ngrid; i++) {
		int rc = parse_grid(o->grid[i], sc, &v[i], ends[i]);
		if (rc)
			return rc;
	}
	ab_error err;
	sweep *sw = sweep_create(sc, v, (size_t)o->ngrid, "abeam " ABEAM_VERSION, &err);
	if (!sw)
		return err.status == AB_EUSAGE ? cli_usage_error("sweep", "--grid: %s", err.msg) : cli_report(c, &err);
	int rc = check_derived(c, o, sw, ends);
	if (rc) {
		sweep_destroy(sw);
		return rc;
	}
	*out = sw;
	return 0;
}

/* The output folder: made (or, with --resume, its checkpoint found). */
static int open_dir(struct cli *c, const struct wopts *o, const char *dir, const char *ck, outfile_dir **d)
{
	ab_error err;
	struct stat st;
	if (o->resume && stat(ck, &st) != 0) {
		fprintf(stderr, "abeam: no checkpoint to resume in %s/ (%s): run the sweep without --resume\n", dir, ck);
		return CLI_IO;
	}
	if (!(*d = outfile_dir_open(dir, o->force || o->resume, &err)))
		return cli_report(c, &err);
	/* starting again (--force): an earlier sweep's outputs must not stand beside the new
	 * checkpoint while it runs (a stop would leave them looking like its results) */
	static const char *const outputs[] = {"sweep.csv", "sweep.json", "clearance.png", "time-to-react.png"};
	char path[1200];
	for (size_t i = 0; !o->resume && i < sizeof outputs / sizeof outputs[0]; i++)
		if (outfile_dir_path(*d, outputs[i], path, sizeof path))
			unlink(path); /* absent: nothing to take away */
	return 0;
}

/* Runs the sweep with progress and Ctrl-C; 0 or the exit code (the messages printed). */
static int run_sweep(struct cli *c, int argc, char **argv, sweep *sw, const char *ck)
{
	ab_error err;
	const struct sweep_info *in = sweep_info(sw);
	struct progress p = {c, in->done, ab_clock(), 0.0};
	sweep_set_progress(sw, on_progress, &p);
	stop_flag = 0;
	sweep_set_stop(sw, &stop_flag);
	void (*old)(int) = signal(SIGINT, on_sigint);
	ab_status s = sweep_run(sw, &err);
	signal(SIGINT, old);
	cli_progress_done(c);
	char cmd[4096];
	resume_command(argc, argv, cmd, sizeof cmd);
	if (s != AB_OK) {
		int rc = cli_report(c, &err);
		fprintf(stderr, "abeam: %s keeps every point written before this; when the cause is fixed, resume "
		        "with:\n  %s\n", ck, cmd);
		return rc;
	}
	if (in->stopped) {
		fprintf(stderr, "abeam: sweep stopped after %zu of %zu points; %s keeps them. Resume with:\n  %s\n",
		        in->done, in->npoints, ck, cmd);
		return 130;
	}
	return 0;
}

/* ---- more than one rank (mpirun, srun: docs/cluster.md) ------------------------------------ */

/* Points per thread of a rank in one round: the rounds' ends, where every rank waits for
 * the slowest and rank 0 takes in the others' points, cost about one point's time each
 * per round, about 3 % at 32; rank 0 holds ranks x threads x 32 points of a round. */
#define RANKS_ROUND 32

/* What a rank says at the end of a round besides its points. */
struct rank_head {
	int status;    /* [-] ab_status of its sweep_run_points: AB_OK, or what stops the sweep */
	int stopped;   /* [-] 1: Ctrl-C there */
	uint64_t fp;   /* [-] its sweep's fingerprint (at the start) */
	ab_error err;  /* why, when status is not AB_OK */
};

/* Every rank's exit code so far, and at the start their sweeps' fingerprints, agreed:
 * rank 0 says what failed where (its own messages are printed already, the others' are
 * silenced) and every rank returns the same code. */
static int agree(struct cli *c, int rc, const sweep *sw)
{
	int k = ranks_size();
	struct rank_head mine = {rc, 0, sw ? sweep_info(sw)->fingerprint : 0, {0}};
	struct rank_head *all = ranks_rank() == 0 ? ab_calloc((size_t)k, sizeof *all) : NULL;
	if (ranks_rank() == 0 && !all)
		ranks_abort(cli_nomem(c)); /* the others wait in the gather: end them too */
	ranks_gather(&mine, sizeof mine, all);
	for (int r = 1; all && r < k && !rc; r++) {
		char a[32], b[32];
		if (all[r].status) {
			fprintf(stderr, "abeam: sweep: rank %d of %d could not start (exit code %d; its messages are "
			        "silenced: run the command alone there to see them)\n", r, k, all[r].status);
			rc = all[r].status;
		} else if (all[r].fp != mine.fp) {
			fprintf(stderr, "abeam: sweep: rank %d's sweep is not rank 0's (fingerprint %s, not %s): every rank "
			        "must read the same scenario files with the same abeam\n", r,
			        sweep_fingerprint_text(all[r].fp, a, sizeof a), sweep_fingerprint_text(mine.fp, b, sizeof b));
			rc = CLI_INPUT;
		}
	}
	ab_free(all);
	ranks_bcast(&rc, sizeof rc);
	return rc;
}

/* What the ranks share while they run: the points left, in grid order, and the buffers. */
struct split {
	size_t *todo, m;             /* [-] the grid indices not done, m of them */
	size_t per;                  /* [-] a rank's points in a round, at most */
	size_t *idx;                 /* per */
	struct sweep_point *send;    /* per */
	struct sweep_point *recv;    /* rank 0: ranks x per */
	struct rank_head *heads;     /* rank 0: ranks */
};

static void split_free(struct split *sp)
{
	ab_free(sp->todo);
	ab_free(sp->idx);
	ab_free(sp->send);
	ab_free(sp->recv);
	ab_free(sp->heads);
}

/* The points left (rank 0's, after its checkpoint was read back, for every rank) and the
 * buffers; 0 or CLI_NOMEM on every rank. */
static int split_make(struct cli *c, const sweep *sw, int threads, struct split *sp)
{
	size_t np = sweep_npoints(sw), k = (size_t)ranks_size();
	int lead = ranks_rank() == 0;
	memset(sp, 0, sizeof *sp);
	sp->per = (size_t)RANKS_ROUND * (size_t)threads;
	unsigned char *done = ab_calloc(np, 1);
	sp->todo = ab_malloc(np * sizeof *sp->todo);
	sp->idx = ab_malloc(sp->per * sizeof *sp->idx);
	sp->send = ab_malloc(sp->per * sizeof *sp->send);
	sp->recv = lead ? ab_malloc(k * sp->per * sizeof *sp->recv) : NULL;
	sp->heads = lead ? ab_malloc(k * sizeof *sp->heads) : NULL;
	int bad = !done || !sp->todo || !sp->idx || !sp->send || (lead && (!sp->recv || !sp->heads));
	if (ranks_max(bad)) {
		ab_free(done);
		split_free(sp);
		return lead ? cli_nomem(c) : CLI_NOMEM;
	}
	for (size_t i = 0; lead && i < np; i++)
		done[i] = (unsigned char)sweep_point(sw, i)->done;
	ranks_bcast(done, np);
	for (size_t i = 0; i < np; i++)
		if (!done[i])
			sp->todo[sp->m++] = i;
	ab_free(done);
	return 0;
}

/* Rank 0: the round's points of the other ranks taken in (slot, counts, checkpoint), what
 * they said looked at; the round's verdict: 0 go on, 130 stopped, or the exit code with
 * the message printed. */
static int take_in(struct cli *c, sweep *sw, struct split *sp, size_t pos, size_t end)
{
	int k = ranks_size(), verdict = 0;
	for (int r = 0; r < k; r++) {
		ab_error e;
		size_t n = 0, *ridx = sp->idx; /* rank 0's own are in already: its idx is free */
		for (size_t j = pos + (size_t)r; r > 0 && j < end; j += (size_t)k)
			ridx[n++] = sp->todo[j];
		if (r > 0 && sweep_put_points(sw, ridx, sp->recv + (size_t)r * sp->per, n, &e) != AB_OK && !verdict)
			verdict = cli_report(c, &e);
		const struct rank_head *h = &sp->heads[r];
		if (h->status != AB_OK && !verdict) {
			if (r > 0)
				fprintf(stderr, "abeam: sweep: rank %d of %d failed:\n", r, k);
			verdict = cli_report(c, &h->err);
		}
		if (h->stopped && !verdict)
			verdict = 130;
	}
	return verdict;
}

/* This rank's share of the round todo[pos..end) run (round-robin: neighbouring points
 * cost alike) and sent to rank 0 with what it says. */
static void run_round(sweep *sw, struct split *sp, size_t pos, size_t end)
{
	size_t k = (size_t)ranks_size(), n = 0;
	for (size_t j = pos + (size_t)ranks_rank(); j < end; j += k)
		sp->idx[n++] = sp->todo[j];
	struct rank_head h = {AB_OK, 0, 0, {0}};
	h.status = sweep_run_points(sw, sp->idx, n, &h.err);
	h.stopped = sweep_info(sw)->stopped;
	memset(sp->send, 0, sp->per * sizeof *sp->send); /* not done: skipped by rank 0 */
	for (size_t i = 0; i < n; i++)
		sp->send[i] = *sweep_point(sw, sp->idx[i]);
	ranks_gather(&h, sizeof h, sp->heads);
	ranks_gather(sp->send, sp->per * sizeof *sp->send, sp->recv);
}

/* Runs the sweep's points left over every rank, round by round, rank 0 taking in the
 * others' points (and checkpointing them) at the end of each; 0 or the exit code, the
 * same on every rank (rank 0 printed why). */
static int run_ranks(struct cli *c, int argc, char **argv, sweep *sw, const char *ck, int threads)
{
	int lead = ranks_rank() == 0, verdict = 0;
	size_t k = (size_t)ranks_size();
	struct split sp;
	int rc = split_make(c, sw, threads, &sp);
	if (rc)
		return rc;
	struct progress p = {c, sweep_info(sw)->done, ab_clock(), 0.0};
	if (lead)
		sweep_set_progress(sw, on_progress, &p);
	stop_flag = 0;
	sweep_set_stop(sw, &stop_flag);
	void (*old)(int) = signal(SIGINT, on_sigint);
	for (size_t pos = 0; pos < sp.m && !verdict; pos += k * sp.per) {
		size_t end = pos + k * sp.per < sp.m ? pos + k * sp.per : sp.m;
		run_round(sw, &sp, pos, end);
		if (lead) {
			verdict = take_in(c, sw, &sp, pos, end);
			on_progress(&p, sweep_info(sw)->done, sweep_npoints(sw));
		}
		ranks_bcast(&verdict, sizeof verdict);
	}
	signal(SIGINT, old);
	cli_progress_done(c);
	split_free(&sp);
	if (lead && verdict) {
		char cmd[4096];
		resume_command(argc, argv, cmd, sizeof cmd);
		if (verdict == 130)
			fprintf(stderr, "abeam: sweep stopped after %zu of %zu points; %s keeps them. Resume (with any "
			        "number of ranks) with:\n  mpirun -n %zu %s\n", sweep_info(sw)->done, sweep_npoints(sw), ck,
			        k, cmd);
		else
			fprintf(stderr, "abeam: %s keeps every point written before this; when the cause is fixed, resume "
			        "with:\n  mpirun -n %zu %s\n", ck, k, cmd);
	}
	return verdict;
}

/* ---- the command ---------------------------------------------------------------------------- */

/* The outputs written and the summary printed (rank 0); 0 or the exit code. */
static int finish(struct cli *c, const struct wopts *o, outfile_dir **d, const sweep *sw, const char *dir,
                  size_t ran, double wall)
{
	int rc = write_all(c, o, *d, sw);
	if (rc) {
		/* a full disk, say: the outputs written are taken back, the checkpoint stays */
		outfile_dir_abandon(*d);
		*d = NULL;
		return rc;
	}
	int threads = o->threads > 0 ? o->threads : omp_get_max_threads();
	say_done(c, sw, dir, threads, ranks_size(), ran, wall);
	rc = sweep_info(sw)->safe == 0 ? CLI_CRITERION : CLI_OK;
	if (rc == CLI_CRITERION && c->verbosity > 0)
		fprintf(stderr, "abeam: no point of the grid keeps the safety limits\n");
	return rc;
}

/* Made ready to run: the grid read, the sweep made, the folder and the checkpoint (rank 0
 * only); 0 or the exit code. */
static int prepare(struct cli *c, const struct wopts *o, struct scenario *sc, const char *dir, const char *ck,
                   sweep **sw, outfile_dir **d)
{
	ab_error err;
	int rc = 0, lead = ranks_rank() == 0;
	struct schema_errors all = {0};
	if (load_with(o, NULL, NULL, sc, &all, &err) != AB_OK)
		rc = cli_report_all(c, &err, &all);
	for (int i = 0; !rc && i < sc->nwarnings; i++)
		cli_warn(c, &sc->warnings[i]);
	if (!rc)
		rc = make_sweep(c, o, sc, sw);
	if (!rc && lead)
		rc = open_dir(c, o, dir, ck, d);
	if (!rc) {
		sweep_set_threads(*sw, o->threads);
		if (lead && sweep_set_checkpoint(*sw, ck, o->resume, &err) != AB_OK)
			rc = cli_report(c, &err);
	}
	return rc;
}

static int sweep_main(struct cli *c, int argc, char **argv)
{
	struct wopts o;
	int rc = parse_opts(argc, argv, &o); /* the same on every rank: no need to agree */
	if (rc)
		return rc < 0 ? CLI_OK : rc;
	int many = ranks_size() > 1, threads = o.threads > 0 ? o.threads : omp_get_max_threads();
	char dir[1024], ck[1100];
	if (o.dir)
		ab_strlcpy(dir, o.dir, sizeof dir);
	else
		default_dir(o.file, dir, sizeof dir);
	ab_format(ck, sizeof ck, "%s/sweep.checkpoint", dir);
	struct scenario *sc = ab_calloc(1, sizeof *sc);
	sweep *sw = NULL;
	outfile_dir *d = NULL;
	rc = sc ? prepare(c, &o, sc, dir, ck, &sw, &d) : cli_nomem(c);
	if (many)
		rc = agree(c, rc, sw);
	size_t before = sw ? sweep_info(sw)->done : 0;
	double t0 = ab_clock();
	if (!rc)
		rc = many ? run_ranks(c, argc, argv, sw, ck, threads) : run_sweep(c, argc, argv, sw, ck);
	if (!rc && ranks_rank() == 0)
		rc = many ? finish(c, &o, &d, sw, dir, sweep_info(sw)->done - before, ab_clock() - t0)
		          : finish(c, &o, &d, sw, dir, sweep_info(sw)->ran, sweep_info(sw)->wall);
	if (many)
		ranks_bcast(&rc, sizeof rc); /* rank 0's: every rank exits with it */
	outfile_dir_close(d); /* what was written stays; the checkpoint always does */
	sweep_destroy(sw);
	ab_free(sc);
	return rc;
}

int cmd_sweep(struct cli *c, int argc, char **argv)
{
	char msg[512];
	if (ranks_begin(msg, sizeof msg) != 0) {
		fprintf(stderr, "abeam: sweep: %s\n", msg);
		return CLI_USAGE;
	}
	if (ranks_rank() > 0)
		cli_quiet_rank(c); /* rank 0 prints for all */
	int rc = sweep_main(c, argc, argv);
	ranks_end();
	return rc;
}
