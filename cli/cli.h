/*
 * cli.h - what the subcommands of `abeam` share: verbosity, progress, errors, exit codes.
 *
 * Layer 7 (command line), the only layer that prints, exits or reads argv.
 * Exit codes (docs/cli.md): 0 ok, 1 usage, 2 input, 3 numerical failure, 4 a safety
 * criterion violated, 5 I/O, 6 out of memory. Must not hold physics.
 */
#ifndef CLI_H
#define CLI_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "../sim/ab.h"
#include "../scenarios/shipfile.h"
#include "../scenarios/units.h"

enum cli_exit {
	CLI_OK = 0,
	CLI_USAGE = 1,
	CLI_INPUT = 2,
	CLI_NUMERIC = 3,
	CLI_CRITERION = 4,
	CLI_IO = 5,
	CLI_NOMEM = 6
};

struct cli {
	int verbosity;       /* 0 quiet (-q), 1 normal, 2 verbose (-v) */
	bool progress;       /* stderr is a terminal and not quiet */
	const char *argv0;   /* program name for messages */
};

#define CLI_MAX_SETS 64

/* Options every command that reads a file accepts: --set PATH=VALUE (repeatable). */
struct cli_sets {
	struct shipfile_set set[CLI_MAX_SETS];
	size_t n;
};

/* Parses "PATH=VALUE" into sets; false (with a message printed) when malformed or full. */
bool cli_add_set(struct cli_sets *sets, char *arg);

/* Exit code for a status. */
int cli_exit_code(ab_status s);

/* Prints "abeam: file:line:col: field: message" to stderr and returns the exit code. */
int cli_report(const struct cli *c, const ab_error *e);

/* Prints "abeam: out of memory" and returns CLI_NOMEM. */
int cli_nomem(const struct cli *c);

/* A quantity given on the command line to option opt of command cmd, with a unit of
 * dimension dim ("10.5 kn", "35deg"), into *out [SI]. A bare number other than 0 is
 * refused (docs/cli.md, "Quantities in options"), the message giving the fix with suggested_unit
 * ("kn", "deg", "m"): --rudder 35: 35 has no unit; write --rudder "35 deg".
 * 0, or CLI_USAGE with the message printed. */
int cli_quantity(const char *cmd, const char *opt, const char *text, units_dim dim, const char *suggested_unit,
                 double *out);

/* The same for n (at most 4) quantities separated by sep ("-400 m:400 m:5 m"), into
 * out[0..n-1]; each part but a bare 0 needs its unit, and the fix shows the whole value
 * with the bare parts given suggested_unit. */
int cli_quantities(const char *cmd, const char *opt, const char *text, char sep, size_t n, units_dim dim,
                   const char *suggested_unit, double *out);

/* Prints every error of a load on stderr, one a line as cli_report does ("abeam:
 * file:line:column: field: message"), then "abeam: N errors" when there are more than
 * one, and returns the exit code of e (the first; all may be NULL or empty: e alone). */
int cli_report_all(const struct cli *c, const ab_error *e, const struct schema_errors *all);

/* Prints a warning on stderr ("abeam: warning: file:line:column: field: message"),
 * unless -q. */
void cli_warn(const struct cli *c, const ab_error *w);

/* Prints a usage error ("abeam CMD: msg; see abeam CMD --help") and returns CLI_USAGE. */
int cli_usage_error(const char *cmd, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* The default output folder of a command on file: prefix and the file's name without
 * its folder and extension ("run-" and "a/overtaking.yaml": "run-overtaking"). */
void cli_default_dir(const char *prefix, const char *file, char *buf, size_t n);

/* Progress on stderr, rewritten in place, only when c->progress; done ends the line. */
void cli_progress(const struct cli *c, const char *what, double fraction);
void cli_progress_done(const struct cli *c);
/* Makes a process silent (verbosity 0, no progress, stdout and stderr to /dev/null): the
 * MPI ranks other than 0, for which rank 0 prints. */
void cli_quiet_rank(struct cli *c);

/* The plot module (reports/, cairo), loaded on first use from beside the executable.
 * NULL with a message in err when it cannot be loaded. */
struct plot_api;
const struct plot_api *cli_plot_module(ab_error *err);

/* The Ipopt back-end's table (the module abeam-ipopt.so), loaded on first use. NULL
 * with a message in err when it cannot be loaded. */
struct backend;
const struct backend *cli_ipopt_module(ab_error *err);

/* What a scenario run writes into the folder d (runout.c): timeseries.csv,
 * summary.json and, with plots, the figures (reports/fig_run.c). run and err: how the
 * run ended. 0, or the exit code with the message printed (what was written stays
 * registered in d, for the caller to abandon). */
struct outfile_dir;
struct scenario;
struct run_result;
typedef struct trace trace;
int cli_write_run(struct cli *c, struct outfile_dir *d, const struct scenario *sc, const trace *tr,
                  const trace *without, const struct run_result *r, ab_status run, const ab_error *err, int plots);
/* One file `name` of the folder d, written atomically by writer(stream, ctx). */
int cli_write_file(struct cli *c, struct outfile_dir *d, const char *name, void (*writer)(FILE *f, const void *ctx),
                   const void *ctx);

/* Subcommands: each parses its own options and returns an exit code. */
int cmd_check(struct cli *c, int argc, char **argv);
int cmd_schema(struct cli *c, int argc, char **argv);
int cmd_maneuver(struct cli *c, int argc, char **argv);
int cmd_forces(struct cli *c, int argc, char **argv);
int cmd_seakeeping(struct cli *c, int argc, char **argv);
int cmd_validate(struct cli *c, int argc, char **argv);
int cmd_run(struct cli *c, int argc, char **argv);
int cmd_study(struct cli *c, int argc, char **argv);
int cmd_plan(struct cli *c, int argc, char **argv);
int cmd_sweep(struct cli *c, int argc, char **argv);

#endif
