/*
 * fuzz_scenario.c - fuzz target of the scenario loader (scenarios/scenario.c, with the
 * ship files it names and the --set overrides) and of the world configuration made from
 * a scenario (opt/run.c).
 *
 * Tests (tests/fuzz). Leading lines `#!set PATH=VALUE` (YAML comments, so that a seed
 * stays a valid scenario) are applied as `abeam run --set` would. The input is written
 * to library/ of a folder laid out as scenarios/, so `ship: ../ships/mariner.yaml`
 * resolves. Invariants: a failure has a message and a status; a loaded scenario has one
 * or two ships, a positive duration and sampling interval, and gives a world
 * configuration.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz.h"
#include "opt/run.h"

#define MAX_SETS 8

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	if (size > 65536)
		return 0;
	const char *path = fuzz_write_input("in.yaml", data, size);
	if (!path)
		return 0;
	/* the overrides: copies of the leading "#!set " lines, split at the first '=' */
	char *text = malloc(size + 1);
	struct scenario *sc = calloc(1, sizeof *sc);
	struct world_config *cfg = calloc(1, sizeof *cfg);
	if (!text || !sc || !cfg)
		goto out;
	memcpy(text, data, size);
	text[size] = '\0';
	struct shipfile_set sets[MAX_SETS];
	size_t nsets = 0;
	char *line = text;
	while (nsets < MAX_SETS && !strncmp(line, "#!set ", 6)) {
		char *end = strchr(line, '\n');
		if (end)
			*end = '\0';
		char *eq = strchr(line + 6, '=');
		if (eq) {
			*eq = '\0';
			sets[nsets++] = (struct shipfile_set){line + 6, eq + 1};
		}
		if (!end)
			break;
		line = end + 1;
	}
	ab_error e;
	struct schema_errors all = {0};
	if (scenario_load_all(path, sets, nsets, sc, &all, &e) != AB_OK) {
		fuzz_check_failed_load(&e, &all);
		goto out;
	}
	fuzz_check(sc->nships >= 1 && sc->nships <= SCENARIO_MAX_SHIPS, "one or two ships");
	fuzz_check(sc->duration > 0 && isfinite(sc->duration) && sc->out.dt > 0 && isfinite(sc->out.dt),
	           "a positive, finite duration and sampling interval");
	fuzz_check(run_world_config(sc, cfg, &e) == AB_OK, "a loaded scenario gives a world");
	struct metrics_config mc;
	run_metrics_config(sc, &mc);
out:
	free(cfg);
	free(sc);
	free(text);
	return 0;
}
