/*
 * shipfile.h - ship files: YAML to a validated, completed ship_def.
 *
 * Layer 6 (scenarios). A ship file is either a full ship (particulars, hull form,
 * rudder, propeller, resistance, roll, hull-force model with its data), a ship derived
 * from another by Froude scaling (`derive: {from: FILE, froude_scale: LAMBDA}` plus
 * overrides), or a hull-form-only file (`ship: {name, length, beam, draft,
 * sectional_area}`) for the passing-ship calculator. The schema is documented in
 * docs/input-files.md (generated from the tables here by `abeam schema`).
 * Must not print; nothing is written to the caller's struct unless all checks passed.
 */
#ifndef SHIPFILE_H
#define SHIPFILE_H

#include <stdbool.h>

#include "../sim/ab.h"
#include "../sim/shipdef.h"
#include "schema.h"
#include "ytree.h"

/* One --set PATH=VALUE override. */
struct shipfile_set {
	const char *path;  /* dotted path, borrowed */
	const char *value; /* YAML text of the value, borrowed */
};

/* Loads path into *out, applying the overrides in order. hull_only_ok: a hull-form-only
 * file is accepted (else it is an error asking for a full ship file). */
AB_NODISCARD ab_status shipfile_load(const char *path, const struct shipfile_set *sets, size_t nsets,
                                     bool hull_only_ok, struct ship_def *out, ab_error *err);

/* As shipfile_load, reporting every independent error of the file at once: each is
 * added to all (which may be NULL; see schema_bind_all), *err holding the first. The
 * checks across fields (and the completion) run only when every field passed. On
 * failure all holds at least one error: *err, when nothing else stopped the load
 * (a file that is not YAML, a check across fields). */
AB_NODISCARD ab_status shipfile_load_all(const char *path, const struct shipfile_set *sets, size_t nsets,
                                         bool hull_only_ok, struct ship_def *out, struct schema_errors *all,
                                         ab_error *err);

/* Binds a ship from a tree already loaded (used for scenario entries, whose node merges
 * a ship file with its overrides). A relative `derive.from` is resolved against the file
 * of its node. depth counts derivations (at most 4). Does not complete the ship: call
 * shipfile_finish after all overrides. */
AB_NODISCARD ab_status shipfile_bind_tree(const ynode *root, int depth, struct ship_def *sd, ab_error *err);

/* Runs the schema checks with positions from root, then shipdef_complete, placing any
 * error of the completion at the node of the field it names. */
AB_NODISCARD ab_status shipfile_finish(struct ship_def *sd, const ynode *root, const char *prefix, ab_error *err);

/* Applies one --set to tree t: value is YAML text ("30 m^2", "[1, 2]", "true"), marked
 * as coming from the command line. The path is checked later, by the binder. */
AB_NODISCARD ab_status shipfile_apply_set(ytree *t, const struct shipfile_set *set, ab_error *err);

/* The ship schema (for scenario entries, lookups and the reference). */
extern const schema shipfile_schema;
extern const schema shipfile_hull_only_schema;

#endif
