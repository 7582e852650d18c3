/*
 * cmd_check.c - `abeam check FILE`: validate a ship or scenario file and print what it
 * resolves to, in SI, with the figures derived from it.
 *
 * Layer 7 (command line). Reads through scenarios/, prints here. Must not hold physics.
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../scenarios/scenario.h"
#include "../scenarios/shipfile.h"
#include "../sim/hf.h"
#include "../sim/ship.h"
#include "../sim/shipdef.h"
#include "cli.h"

static const char check_help[] =
	"usage: abeam check [--set PATH=VALUE]... FILE\n"
	"\n"
	"Validates a ship file or a scenario file and prints every value it resolves to, in\n"
	"SI units, then the figures derived from it (hull coefficients, hydrostatics). A\n"
	"bad file gives file:line:column, the field and what was expected, and exit code 2.\n"
	"\n"
	"  --set PATH=VALUE   override a field before checking (repeatable), e.g.\n"
	"                     --set rudder.area=\"30 m^2\"   --set ships.A.initial.speed=\"9 kn\"\n"
	"  -h, --help         this text\n"
	"\n"
	"example:\n"
	"  abeam check scenarios/ships/mariner.yaml\n"
	"  abeam check scenarios/library/unrep-calm.yaml --set ships.A.controller.kp=3\n";

/* The data blocks of the hull-force models a ship does not use are left out. */
static bool unused_block(const char *path, int model)
{
	static const char *const blocks[] = {"derivative.", "slender_body.", "mmg."};
	for (int m = 0; m < 3; m++) {
		if (m == model)
			continue;
		const char *p = strstr(path, blocks[m]);
		if (p && (p == path || p[-1] == '.'))
			return true;
	}
	return false;
}

static void print_value(void *ctx, const char *path, const schema_field *f, const char *text)
{
	const int *model = ctx;
	if (model && unused_block(path, *model))
		return;
	printf("%-40s %s", path, text);
	if (f->doc)
		printf("    # %s", f->doc);
	printf("\n");
}

static void print_propulsion(const struct ship_def *sd, const char *indent)
{
	struct ship_model *m = calloc(1, sizeof *m);
	ab_error e;
	if (!m || ship_model_init(m, sd, &e) != AB_OK) {
		free(m);
		return;
	}
	if (m->uses_rpm) {
		double n = ship_steady_rpm(m, sd->p.speed);
		printf("%sshaft speed at nominal speed     %.2f rpm (of %.1f)\n", indent, 60.0 * n, 60.0 * m->n_max);
		if (sd->model != SHIP_MODEL_MMG) {
			struct hf_drive d;
			hf_drive_init(&d, sd);
			printf("%swake fraction, thrust deduction  %.4f, %.4f\n", indent, d.w, d.t);
			printf("%sresistance at nominal speed      %.1f kN\n", indent, resist_total(&d.res, sd->p.speed) / 1e3);
			printf("%sfour-quadrant series             %s\n", indent, d.curve.fq_name);
		}
		printf("%sspeed range of the propulsion    %.2f to %.2f kn\n", indent, m->rpm_u[0] / AB_KNOT,
		       m->rpm_u[m->nrpm - 1] / AB_KNOT);
		printf("%sfull astern, reversal below      %.1f rpm, %.1f rpm; astern torque limit %.0f kN m\n", indent,
		       60.0 * m->n_astern, 60.0 * m->n_reverse, m->q_astern / 1e3);
	}
	struct hf_linear lin;
	double n = m->uses_rpm ? ship_steady_rpm(m, sd->p.speed) : 0.0;
	hf_linear_derivatives(m->hf, m->ws, sd->p.speed, n, sd->p.lpp, sd->p.rho, &lin);
	printf("%slinear derivatives (x1e-5)       Yv %.1f, Yr %.1f, Nv %.1f, Nr %.1f, Yd %.1f, Nd %.1f\n", indent,
	       lin.Yv * 1e5, lin.Yr * 1e5, lin.Nv * 1e5, lin.Nr * 1e5, lin.Yd * 1e5, lin.Nd * 1e5);
	printf("%sstraight-line stability          %s (Yv Nr - Nv Yr = %.4g)\n", indent,
	       lin.stability > 0 ? "stable" : "unstable", lin.stability);
	free(m);
}

static void print_summary(const struct ship_def *sd, const char *indent)
{
	struct shipdef_summary s;
	shipdef_summarize(sd, &s);
	printf("%s# derived\n", indent);
	if (isfinite(s.volume))
		printf("%svolume (displacement / rho)      %.6g m^3\n", indent, s.volume);
	printf("%svolume of the sections           %.6g m^3", indent, s.section_volume);
	if (isfinite(s.volume))
		printf("  (%+.2f %%)", 100.0 * (s.section_volume / s.volume - 1.0));
	printf("\n%sLCB of the sections              %.4f m\n", indent, s.lcb);
	printf("%sCb, Cp, Cm, Cwp                  %.4f, %.4f, %.4f, %.4f\n", indent, s.cb, s.cp, s.cm, s.cwp);
	printf("%sKB (Morrish), BM                 %.3f m, %.3f m\n", indent, s.kb, s.bm);
	if (!sd->source.hull_only) {
		printf("%sm', Iz', xG'                     %.6g, %.6g, %.6g\n", indent, s.m_prime, s.iz_prime,
		       s.xg_prime);
		printf("%sFroude number at nominal speed   %.4f\n", indent, s.froude);
		printf("%srudder span                      %.3f m\n", indent, s.rudder_span);
		print_propulsion(sd, indent);
	}
}

static int check_ship(struct cli *c, const char *path, const struct cli_sets *sets)
{
	struct ship_def *sd = calloc(1, sizeof *sd);
	if (!sd)
		return cli_nomem(c);
	ab_error err;
	ab_error_clear(&err);
	struct schema_errors all = {0};
	ab_status s = shipfile_load_all(path, sets->set, sets->n, true, sd, &all, &err);
	if (s) {
		free(sd);
		return cli_report_all(c, &err, &all);
	}
	printf("# %s: a %s, valid%s\n", path, sd->source.hull_only ? "hull-form-only ship file" : "ship file",
	       sd->source.nwarnings ? " (with warnings, on stderr)" : "");
	for (int i = 0; i < sd->source.nwarnings; i++)
		cli_warn(c, &sd->source.warnings[i]);
	schema_visit(sd->source.hull_only ? &shipfile_hull_only_schema : &shipfile_schema, sd, "", print_value,
	             &sd->model);
	print_summary(sd, "");
	free(sd);
	return CLI_OK;
}

static int check_scenario(struct cli *c, const char *path, const struct cli_sets *sets)
{
	struct scenario *sc = calloc(1, sizeof *sc);
	if (!sc)
		return cli_nomem(c);
	ab_error err;
	ab_error_clear(&err);
	struct schema_errors all = {0};
	ab_status s = scenario_load_all(path, sets->set, sets->n, sc, &all, &err);
	if (s) {
		free(sc);
		return cli_report_all(c, &err, &all);
	}
	printf("# %s: a scenario file, valid%s\n", path, sc->nwarnings ? " (with warnings, on stderr)" : "");
	for (int i = 0; i < sc->nwarnings; i++)
		cli_warn(c, &sc->warnings[i]);
	int model = -1; /* per ship below */
	schema_visit(&scenario_schema, sc, "", print_value, &model);
	for (size_t i = 0; i < sc->nships; i++) {
		printf("# ship %s\n", sc->ships[i].id);
		print_summary(&sc->ships[i].ship, "  ");
	}
	free(sc);
	return CLI_OK;
}

int cmd_check(struct cli *c, int argc, char **argv)
{
	static const struct option opts[] = {{"set", required_argument, NULL, 's'},
	                                     {"help", no_argument, NULL, 'h'},
	                                     {NULL, 0, NULL, 0}};
	struct cli_sets sets = {.n = 0};
	int ch;
	optind = 1;
	while ((ch = getopt_long(argc, argv, "hs:", opts, NULL)) != -1) {
		if (ch == 'h') {
			fputs(check_help, stdout);
			return CLI_OK;
		}
		if (ch == 's') {
			if (!cli_add_set(&sets, optarg))
				return CLI_USAGE;
			continue;
		}
		return cli_usage_error("check", "unknown option");
	}
	if (optind != argc - 1)
		return cli_usage_error("check", "expected one FILE");
	const char *path = argv[optind];
	int kind = SCENARIO_FILE_SHIP;
	ab_error err;
	ab_error_clear(&err);
	ab_status s = scenario_sniff(path, &kind, &err);
	if (s)
		return cli_report(c, &err);
	return kind == SCENARIO_FILE_SCENARIO ? check_scenario(c, path, &sets) : check_ship(c, path, &sets);
}
