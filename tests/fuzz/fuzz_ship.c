/*
 * fuzz_ship.c - fuzz target of the ship-file loader (scenarios/shipfile.c and below it
 * ytree, schema, units, shipdef_complete), and of what a loaded ship is used for first:
 * its data sheet and its maneuvering model with the steady straight course.
 *
 * Tests (tests/fuzz). The input is written to a file (the loader reads files, with
 * derivations relative to them: `derive: {from: ../ships/mariner.yaml}` works) and
 * loaded as a full ship, then as a hull-form-only file. Invariants: a failure has a
 * message; a loaded ship has positive, finite main dimensions; a model that initialises
 * trims at its nominal speed or says why not.
 */
#include <math.h>
#include <stdlib.h>

#include "fuzz.h"
#include "scenarios/shipfile.h"
#include "sim/ship.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	if (size > 65536)
		return 0;
	const char *path = fuzz_write_input("ship.yaml", data, size);
	if (!path)
		return 0;
	struct ship_def *sd = calloc(1, sizeof *sd);
	struct ship_model *m = calloc(1, sizeof *m);
	if (!sd || !m) {
		free(sd);
		free(m);
		return 0;
	}
	ab_error e;
	for (int hull_only = 0; hull_only < 2; hull_only++) {
		struct schema_errors all = {0};
		if (shipfile_load_all(path, NULL, 0, hull_only, sd, &all, &e) != AB_OK) {
			fuzz_check_failed_load(&e, &all);
			continue;
		}
		fuzz_check(sd->p.lpp > 0 && isfinite(sd->p.lpp) && sd->p.beam > 0 && isfinite(sd->p.beam),
		           "a loaded ship has finite, positive main dimensions");
		struct shipdef_summary s;
		shipdef_summarize(sd, &s);
		if (hull_only)
			continue;
		if (ship_model_init(m, sd, &e) != AB_OK) {
			fuzz_check(e.msg[0] != '\0', "a model that cannot be made says why");
			continue;
		}
		double v, delta, n;
		if (ship_trim(m, sd->p.speed, &v, &delta, &n, &e) == AB_OK)
			fuzz_check(isfinite(v) && fabs(delta) <= m->max_angle + 1e-12 && isfinite(n),
			           "a trim is finite and within the rudder's limit");
	}
	free(m);
	free(sd);
	return 0;
}
