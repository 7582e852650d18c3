/*
 * scenario.c - the scenario schema tables and the loader that pulls in ship files.
 *
 * Layer 6 (scenarios). A ship entry names its ship file (`ship: ../ships/mariner.yaml`);
 * the entry's prepare hook loads it, and every other ship-file key written in the entry
 * overrides it, so `ships.A.rudder.area` is a path like any other. Must not print.
 */
#include "scenario.h"
#include "../sim/wload.h"

#include "../sim/failure.h"

#include "../sim/ab_alloc.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <threads.h>

#define DEG AB_DEG

static const char *const role_names[] = {"free", "overtaking", "overtaken", "approach", "guide", NULL};
static const char *const accel_names[] = {"seed", "smooth", NULL};

/* The node at a dotted path under n, or n itself when it is not there (for positions). */
static const ynode *at(const ynode *n, const char *path)
{
	const ynode *k = ytree_find(n, path);
	return k ? k : n;
}

static const char *const side_names[] = {"port", "starboard", NULL};

static ab_status check_initial(void *obj, const ynode *node, const char *path, ab_error *err);

#define IN struct scenario_initial
static const schema_field initial_fields[] = {
	SF_QTY(IN, "x", x, 0, UNITS_D_LENGTH, 0.0, "earth x of the reference point (midship); north for compass courses"),
	SF_QTY(IN, "y", y, 0, UNITS_D_LENGTH, 0.0, "earth y, + to port of the x axis (west)"),
	SF_QTYR(IN, "heading", heading, 0, UNITS_D_ANGLE, 0.0, -360 * DEG, 360 * DEG, "heading, ccw from earth x"),
	SF_QTYR(IN, "course", course, SF_NAN_DEFAULT, UNITS_D_ANGLE, 0, 0.0, 360 * DEG,
	        "compass course instead of heading: clockwise from north, the earth x axis (course 090 deg is heading "
	        "-90 deg)"),
	SF_QTYR(IN, "speed", speed, SF_REQUIRED, UNITS_D_SPEED, 0, 0.0, 30.0, "steady forward speed at t = 0"),
	SF_STR(IN, "relative_to", relative_to, 0, "",
	       "the other ship's name: place this one from it by clearance (or separation), side and stagger "
	       "instead of x, y"),
	SF_QTY(IN, "clearance", clearance, SF_NAN_DEFAULT | SF_POSITIVE, UNITS_D_LENGTH, 0,
	       "relative_to: hull to hull laterally, beam edge to beam edge, square to the other's heading"),
	SF_QTY(IN, "separation", separation, SF_NAN_DEFAULT | SF_POSITIVE, UNITS_D_LENGTH, 0,
	       "relative_to: centreline to centreline laterally (instead of clearance)"),
	SF_ENUM(IN, "side", side, side_names, SCENARIO_PORT, "relative_to: on the other ship's `port` or `starboard` side"),
	SF_QTY(IN, "stagger", stagger, 0, UNITS_D_LENGTH, 0.0,
	       "relative_to: midship ahead (+) or astern (-) of the other's midship, along its heading"),
};
#undef IN
static const schema initial_schema = SCHEMA_DEF("initial", initial_fields, check_initial,
	"Where and how fast a ship starts (steady, straight): by earth x, y and heading (or compass course), or by "
	"relation to the other ship.");

/* The keys of one way of placing a ship, and its course or heading. */
static ab_status check_initial(void *obj, const ynode *node, const char *path, ab_error *err)
{
	struct scenario_initial *in = obj;
	if (!node)
		return AB_OK;
	const ynode *heading = ytree_get(node, "heading"), *course = ytree_get(node, "course");
	if (heading && course)
		return schema_fail(err, course, path, "course", "give a heading or a compass course, not both");
	if (course) /* x north, y west: clockwise from north is minus ccw from x */
		in->heading = remainder(-in->course, 2.0 * AB_PI);
	static const char *const rel[] = {"clearance", "separation", "side", "stagger"};
	if (!in->relative_to[0]) {
		for (size_t k = 0; k < sizeof rel / sizeof rel[0]; k++)
			if (ytree_get(node, rel[k]))
				return schema_fail(err, ytree_get(node, rel[k]), path, rel[k],
				                   "`%s` places a ship from the other one: give `relative_to: NAME` too", rel[k]);
		return AB_OK;
	}
	static const char *const abs_keys[] = {"x", "y"};
	for (size_t k = 0; k < 2; k++)
		if (ytree_get(node, abs_keys[k]))
			return schema_fail(err, ytree_get(node, abs_keys[k]), path, abs_keys[k],
			                   "this ship is placed relative to %s: give clearance (or separation), side and "
			                   "stagger, not x and y",
			                   in->relative_to);
	if (isnan(in->clearance) == isnan(in->separation))
		return schema_fail(err, ytree_get(node, "separation") ? ytree_get(node, "separation") : node, path,
		                   isnan(in->clearance) ? "clearance" : "separation",
		                   "relative_to needs one lateral distance: clearance (hull to hull) or separation "
		                   "(centrelines), not %s",
		                   isnan(in->clearance) ? "neither" : "both");
	if (!ytree_get(node, "side"))
		return schema_fail(err, node, path, "side", "relative_to needs `side: port` or `side: starboard` (of %s)",
		                   in->relative_to);
	in->same_heading = !heading && !course;
	return AB_OK;
}

static ab_status check_legs(void *obj, const ynode *node, const char *path, ab_error *err)
{
	struct ctl_def *c = obj;
	if (!node || !c->nlegs)
		return AB_OK;
	if (c->nlegs != c->nlegs_to)
		return schema_fail(err, ytree_get(node, "to") ? ytree_get(node, "to") : node, path, "to",
		                   "give one new course for each time (%zu times, %zu courses)", c->nlegs, c->nlegs_to);
	for (size_t i = 0; i < c->nlegs; i++) {
		if (!(c->leg_time[i] >= 0.0))
			return schema_fail(err, ytree_get(node, "at"), path, "at", "course changes are ordered at t >= 0");
		if (!(fabs(c->leg_course[i]) <= 2.0 * AB_PI))
			return schema_fail(err, ytree_get(node, "to"), path, "to", "a course is between -360 deg and 360 deg");
	}
	return AB_OK;
}

#define LG struct ctl_def
static const schema_field legs_fields[] = {
	SF_ARR(LG, "at", leg_time, nlegs, CTL_MAX_LEGS, SF_INCREASING | SF_REQUIRED, UNITS_D_TIME,
	       "times the course changes are ordered, increasing"),
	SF_ARR(LG, "to", leg_course, nlegs_to, CTL_MAX_LEGS, SF_REQUIRED, UNITS_D_ANGLE,
	       "the new course at each time (earth, ccw from x)"),
	SF_QTYR(LG, "rate", leg_rate, 0, UNITS_D_ANGRATE, 0.0, 0.0, 0.5,
	        "rate the ordered course swings to each new one (0: a step)"),
};
#undef LG
static const schema legs_schema = SCHEMA_DEF("course_changes", legs_fields, check_legs,
	"Ordered course changes: PD steers to the new heading; LOS turns its track to the new direction through "
	"the ship's position at that time.");

/* ---- the controller: one schema per registered law (sim/ctl_registry.c) -------------------- */

#define MAX_LAWS 32 /* registered laws the loader can hold; 6 are built in */
#define CTL_FIELDS (2 + 8 + CTL_MAX_PARAMS) /* type, course_changes, the shared settings, the law's */

static const char *law_doc(const struct ctl_law *law, char *buf, size_t n)
{
	snprintf(buf, n, "%s.%s%s%s", law->doc, (law->needs & CTL_NEEDS_OTHER) ? " Needs a second ship." : "",
	         (law->needs & CTL_NEEDS_UNREP) ? " Needs the unrep: block." : "",
	         (law->needs & CTL_NEEDS_APPROACH) ? " For the ship with role approach." : "");
	return buf;
}

/* A setting of a law's table as a field of the loader's tables; base: where the struct
 * the setting's offset counts from sits in struct ctl_def. */
static void field_of(const struct ctl_param *p, size_t base, schema_field *f)
{
	memset(f, 0, sizeof *f);
	f->key = p->key;
	f->offset = base + p->offset;
	f->def = p->def;
	f->doc = p->doc;
	if (p->type == CTL_P_ENUM) {
		f->type = ST_ENUM;
		f->names = p->names;
		return;
	}
	f->type = ST_QTY;
	f->dim = (units_dim){p->dim.m, p->dim.kg, p->dim.s, p->dim.rad};
	f->min = p->min;
	f->max = p->max;
	f->flags = (p->min < p->max ? SF_RANGE : 0u) | ((p->flags & CTL_P_NAN_DEFAULT) ? SF_NAN_DEFAULT : 0u) |
	           ((p->flags & CTL_P_POSITIVE) ? SF_POSITIVE : 0u);
}

static struct {
	size_t n;
	schema schemas[MAX_LAWS];
	schema_field fields[MAX_LAWS][CTL_FIELDS];
	char docs[MAX_LAWS][320];
	char type_doc[400]; /* the `type` key's line, naming every law */
} law_tables;
static once_flag law_tables_once = ONCE_FLAG_INIT;

static void build_law_tables(void)
{
	size_t m = (size_t)snprintf(law_tables.type_doc, sizeof law_tables.type_doc, "the control law:");
	for (size_t i = 0; ctl_laws[i] && i < MAX_LAWS && m < sizeof law_tables.type_doc; i++)
		m += (size_t)snprintf(law_tables.type_doc + m, sizeof law_tables.type_doc - m, "%s `%s`", i ? "," : "",
		                      ctl_laws[i]->name);
	if (m < sizeof law_tables.type_doc)
		snprintf(law_tables.type_doc + m, sizeof law_tables.type_doc - m,
		         " (a ship with role `guide`: `%s`, which holds its track)", ctl_los_law.name);
	for (size_t i = 0; ctl_laws[i] && i < MAX_LAWS; i++) {
		const struct ctl_law *law = ctl_laws[i];
		schema_field *f = law_tables.fields[i];
		size_t k = 0;
		f[k++] = (schema_field){.key = "type", .type = ST_STR, .offset = offsetof(struct ctl_def, law),
		                        .size = sizeof(((struct ctl_def *)0)->law), .defstr = ctl_laws[0]->name,
		                        .doc = law_tables.type_doc};
		for (size_t j = 0; j < ctl_common_nparams && k < CTL_FIELDS; j++)
			field_of(&ctl_common_params[j], 0, &f[k++]);
		for (size_t j = 0; j < law->nparams && k < CTL_FIELDS; j++)
			field_of(&law->params[j], offsetof(struct ctl_def, settings), &f[k++]);
		if ((law->needs & CTL_COURSE_CHANGES) && k < CTL_FIELDS)
			f[k++] = (schema_field){.key = "course_changes", .type = ST_MAP, .offset = 0, .sub = &legs_schema,
			                        .doc = "ordered course changes (e.g. of the guide ship during UNREP)"};
		law_tables.schemas[i] = (schema){.name = law->name, .fields = f, .nfields = k,
		                                 .doc = law_doc(law, law_tables.docs[i], sizeof law_tables.docs[i])};
		law_tables.n = i + 1;
	}
}

static const schema *law_schema_at(size_t i)
{
	call_once(&law_tables_once, build_law_tables);
	return i < law_tables.n ? &law_tables.schemas[i] : NULL;
}

static size_t law_index(const char *name)
{
	for (size_t i = 0; ctl_laws[i]; i++)
		if (strcmp(ctl_laws[i]->name, name) == 0)
			return i;
	return 0;
}

static size_t law_of(const void *obj)
{
	return law_index(((const struct ctl_def *)obj)->law);
}

static void law_become(void *obj, size_t i)
{
	ctl_def_init(obj, ctl_laws[i]);
}

static const struct schema_variants ctl_variants = {
	.key = "type", .at = law_schema_at, .of = law_of, .become = law_become, .def = 0};

static const schema ctl_schema = {.name = "controller", .fields = NULL, .nfields = 0, .variants = &ctl_variants,
                                  .doc = "The ship's autopilot and speed order: the keys every law has, then "
                                         "the law's own (by `type`)."};


static ab_status check_reaction(void *obj, const ynode *node, const char *path, ab_error *err)
{
	const struct ctl_reaction *r = obj;
	if (r->action == CTL_ACT_COUNTER_RUDDER && !(r->rudder > 0.0))
		return schema_fail(err, at(node, "rudder"), path, "rudder", "counter-rudder needs the angle it puts "
		                   "the rudder to (+ away from the other ship), e.g. rudder: 20 deg");
	if ((r->action == CTL_ACT_BREAKAWAY || r->action == CTL_ACT_TURN_AWAY) && !(r->offset > 0.0))
		return schema_fail(err, at(node, "offset"), path, "offset", "%s needs the heading offset away from the "
		                   "other ship, e.g. offset: 15 deg", ctl_action_names[r->action]);
	return AB_OK;
}

#define RE struct ctl_reaction
static const schema_field reaction_fields[] = {
	SF_ENUM(RE, "action", action, ctl_action_names, CTL_ACT_HAND_STEERING,
	        "`hand_steering` (the rudder obeys again, at `rate`), `counter_rudder` (held at `rudder` away from the "
	        "other ship), `stop_engine`, `breakaway` (steer `offset` away from the other ship's heading, `speed` "
	        "more), `hold_course`, `turn_away` (`offset` away), `crash_stop` (full astern while the ship makes headway, "
	        "then stop)"),
	SF_QTYR(RE, "delay", delay, 0, UNITS_D_TIME, 30.0, 0.0, 3600.0,
	        "time from the ship's first failure to the reaction (the crew's reaction time)"),
	SF_QTYR(RE, "rate", rate, 0, UNITS_D_NONE, 1.0, 0.05, 1.0,
	        "hand steering: the steering gear's rate limit times this (emergency steering is slower)"),
	SF_QTYR(RE, "rudder", rudder, 0, UNITS_D_ANGLE, 0.0, 0.0, 70 * DEG, "counter-rudder: the angle, away from the other ship"),
	SF_QTYR(RE, "offset", offset, 0, UNITS_D_ANGLE, 0.0, 0.0, 90 * DEG,
	        "breakaway, turn away: the heading offset away from the other ship"),
	SF_QTYR(RE, "speed", speed, 0, UNITS_D_SPEED, 0.0, 0.0, 10.0, "breakaway: the speed added"),
};
#undef RE
static const schema reaction_schema = SCHEMA_DEF("reaction", reaction_fields, check_reaction,
	"What the crew does after the ship's first failure, and when.");

static ab_status check_failures(void *obj, const ynode *node, const char *path, ab_error *err)
{
	struct ctl_failures *f = obj;
	if (!node)
		return AB_OK;
	const ynode *one = ytree_get(node, "reaction"), *many = ytree_get(node, "reactions");
	if (one && many)
		return schema_fail(err, one, path, "reaction", "give one `reaction:` or a list of `reactions:`, not both");
	if (one) {
		f->reaction[0] = f->one;
		f->nreactions = 1;
	}
	if (isfinite(f->helm_delay_time) && !(f->helm_delay > 0.0))
		return schema_fail(err, at(node, "helm_delay_time"), path, "helm_delay", "a delayed helm needs its delay, "
		                   "e.g. helm_delay: 10 s");
	return AB_OK;
}

#define FL struct ctl_failures
static const schema_field fail_fields[] = {
	SF_QTY(FL, "rudder_jam_time", rudder_jam_time, SF_NAN_DEFAULT, UNITS_D_TIME, 0,
	       "time the rudder stops moving (default: never)"),
	SF_QTYR(FL, "rudder_jam_angle", rudder_jam_angle, SF_NAN_DEFAULT, UNITS_D_ANGLE, 0, -70 * DEG, 70 * DEG,
	        "angle it jams at (default: wherever it is)"),
	SF_QTY(FL, "hard_over_time", hard_over_time, SF_NAN_DEFAULT, UNITS_D_TIME, 0,
	       "time the steering gear runs the rudder hard over, where it stays (default: never)"),
	SF_ENUM(FL, "hard_over_side", hard_over_side, ctl_side_names, CTL_SIDE_TOWARD,
	        "`toward` the other ship (the usual worst case), `away`, `port`, `starboard`"),
	SF_QTY(FL, "engine_loss_time", engine_loss_time, SF_NAN_DEFAULT, UNITS_D_TIME, 0,
	       "time the engine stops (default: never)"),
	SF_QTY(FL, "gyro_fault_time", gyro_fault_time, SF_NAN_DEFAULT, UNITS_D_TIME, 0,
	       "time the heading reference fails: the autopilot steers by a wrong heading (default: never)"),
	SF_QTYR(FL, "gyro_error", gyro_error, SF_NAN_DEFAULT, UNITS_D_ANGLE, 0, -180 * DEG, 180 * DEG,
	        "what the failed heading reference reads more (+ ccw) than the true heading (default: it sticks at "
	        "the heading it had)"),
	SF_QTY(FL, "helm_delay_time", helm_delay_time, SF_NAN_DEFAULT, UNITS_D_TIME, 0,
	       "time from which the rudder orders reach the steering gear late (default: never)"),
	SF_QTYR(FL, "helm_delay", helm_delay, 0, UNITS_D_TIME, 0.0, 0.0, 600.0,
	        "how late: the mean delay of a three-stage lag"),
	SF_QTY(FL, "shaft_loss_time", shaft_loss_time, SF_NAN_DEFAULT, UNITS_D_TIME, 0,
	       "twin screws: time one shaft is lost; its screw trails (windmills), the other keeps its order "
	       "(default: never)"),
	SF_ENUM(FL, "shaft_loss_which", shaft_loss_which, failure_which_names, 1, "the lost shaft: `port` or `starboard`"),
	SF_QTY(FL, "one_rudder_jam_time", one_rudder_jam_time, SF_NAN_DEFAULT, UNITS_D_TIME, 0,
	       "twin rudders: time one rudder jams; the other still follows the orders (default: never)"),
	SF_ENUM(FL, "one_rudder_jam_which", one_rudder_jam_which, failure_which_names, 1,
	        "the jammed rudder: `port` or `starboard`"),
	SF_QTYR(FL, "one_rudder_jam_angle", one_rudder_jam_angle, SF_NAN_DEFAULT, UNITS_D_ANGLE, 0, -70 * DEG, 70 * DEG,
	        "angle it is held at, taken at once (default: where the rudders are)"),
	SF_QTY(FL, "rudder_loss_time", rudder_loss_time, SF_NAN_DEFAULT, UNITS_D_TIME, 0,
	       "twin rudders: time one rudder is lost (no force); the other still follows the orders (default: never)"),
	SF_ENUM(FL, "rudder_loss_which", rudder_loss_which, failure_which_names, 1, "the lost rudder: `port` or `starboard`"),
	SF_MAP(FL, "reaction", one, reaction_schema, 0, "the crew's reaction (one)"),
	SF_LIST(FL, "reactions", reaction, nreactions, CTL_MAX_REACTIONS, reaction_schema,
	        "the crew's reactions, each at its own delay (several: e.g. hand steering, then breakaway)"),
};
#undef FL
static const schema fail_schema = SCHEMA_DEF("failures", fail_fields, check_failures,
	"Failures injected during the run, and what the crew does about them (docs/theory/safety.md §5).");

static ab_status load_entry_ship(void *obj, const ynode *node, const char *path, ab_error *err);
static ab_status check_entry(void *obj, const ynode *node, const char *path, ab_error *err);

#define SS struct scenario_ship
static const schema_field entry_fields[] = {
	SF_PATH(SS, "ship", file, SF_REQUIRED, "ship file; any ship-file key written beside it overrides the file"),
	SF_ENUM(SS, "role", role, role_names, ROLE_FREE,
	        "`overtaking`/`overtaken` (COLREG Rule 13), `approach`/`guide` (UNREP), or `free`"),
	SF_MAP(SS, "initial", init, initial_schema, SF_REQUIRED, "start"),
	SF_MAP(SS, "controller", ctl, ctl_schema, 0, "autopilot"),
	SF_MAP(SS, "failures", fail, fail_schema, 0, "failures"),
};
#undef SS
static const schema entry_schema = {
	.name = "ship entry",
	.fields = entry_fields,
	.nfields = SCHEMA_COUNT(entry_fields),
	.base = &shipfile_schema,
	.base_offset = offsetof(struct scenario_ship, ship),
	.check = check_entry,
	.doc = "One ship of the scenario: its ship file, overrides, start, autopilot, failures.",
	.prepare = load_entry_ship,
	.base_preloaded = 1,
};

static ab_status load_entry_ship(void *obj, const ynode *node, const char *path, ab_error *err)
{
	struct scenario_ship *e = obj;
	/* a guide holds its replenishment course and its line (NWP 4-01.4 §2.1): without a
	 * `type` of its own it steers by LOS on its track, integral by default (the seed's
	 * reading is `los: seed`); every other ship by PD. Set before the controller is bound,
	 * which keeps the law an entry holds when its block names none. */
	const ynode *role = ytree_get(node, "role");
	if (role && role->kind == YN_SCALAR && role->text && !strcmp(role->text, role_names[ROLE_GUIDE]))
		ctl_def_init(&e->ctl, &ctl_los_law);
	const ynode *f = ytree_get(node, "ship");
	if (!f || f->kind != YN_SCALAR || ytree_is_null(f))
		return schema_fail(err, f ? f : node, path, "ship",
		                   "missing required key \"ship\" (the ship file, e.g. ../ships/mariner.yaml)");
	char file[sizeof e->file];
	if (!schema_resolve_path(f, file, sizeof file))
		return schema_fail(err, f, path, "ship", "the file name is too long");
	ytree *t = ytree_create();
	if (!t)
		return ab_fail(err, AB_ENOMEM, "out of memory");
	ab_status s = ytree_load_file(t, file, err);
	if (s == AB_EIO && err && err->line == 0) {
		/* the file cannot be read at all: point at the `ship:` that names it */
		char why[sizeof err->msg];
		ab_strlcpy(why, err->msg, sizeof why);
		(void)schema_fail(err, f, path, "ship", "cannot read the ship file %s: %s", file, why);
		err->status = AB_EIO;
		ytree_destroy(t);
		return AB_EIO;
	}
	if (s == AB_OK && ytree_get(ytree_root(t), "ship") && !ytree_get(ytree_root(t), "particulars"))
		s = schema_fail(err, f, path, "ship", "%s is a hull-form-only file; a scenario needs full ship files",
		                file);
	if (s == AB_OK)
		s = shipfile_bind_tree(ytree_root(t), 0, &e->ship, err);
	if (s == AB_OK)
		s = schema_check(&shipfile_schema, &e->ship, ytree_root(t), "", err);
	ytree_destroy(t);
	if (s && err && err->file[0] && strcmp(err->file, f->file) != 0) {
		char where[64];
		snprintf(where, sizeof where, "%s.ship", path);
		ab_error_prefix(err, "(the ship file of %s)", where);
	}
	return s;
}

/* A window of a one-of-two failure: a ship with two, and the unit named by `side`. */
static ab_status check_twin_window(const struct scenario_ship *e, const struct study_window *w, const ynode *node,
                                   const char *where, ab_error *err)
{
	if (!failure_needs_twin(w->kind))
		return AB_OK;
	int twin = w->kind == FAILURE_SHAFT ? e->ship.prop.count == 2 : e->ship.rudder.count == 2;
	if (!twin)
		return schema_fail(err, node, where, "kind", "%s needs a ship with two %s, and %s has one",
		                   failure_kind_name(w->kind), w->kind == FAILURE_SHAFT ? "shafts" : "rudders",
		                   e->ship.name);
	if (w->side != CTL_SIDE_PORT && w->side != CTL_SIDE_STARBOARD)
		return schema_fail(err, node, where, "side", "%s: say which unit fails, side: port or starboard",
		                   failure_kind_name(w->kind));
	return AB_OK;
}

/* The failures of one of two shafts or rudders need a ship with two (docs/scenarios.md). */
static ab_status check_twin_failures(const struct scenario_ship *e, const ynode *node, const char *path,
                                     ab_error *err)
{
	static const char *const keys[FAILURE_NKINDS] = {
		[FAILURE_SHAFT] = "failures.shaft_loss_time",
		[FAILURE_ONE_JAM] = "failures.one_rudder_jam_time",
		[FAILURE_RUDDER_LOSS] = "failures.rudder_loss_time",
	};
	for (int k = 0; k < FAILURE_NKINDS; k++) {
		if (!failure_needs_twin(k) || isnan(failure_time(&e->fail, k)))
			continue;
		int twin = k == FAILURE_SHAFT ? e->ship.prop.count == 2 : e->ship.rudder.count == 2;
		if (!twin)
			return schema_fail(err, at(node, keys[k]), path, keys[k],
			                   "%s needs a ship with two %s, and %s has one (propeller.count, rudder.count)",
			                   failure_kind_name(k), k == FAILURE_SHAFT ? "shafts" : "rudders", e->ship.name);
	}
	return AB_OK;
}

static ab_status check_entry(void *obj, const ynode *node, const char *path, ab_error *err)
{
	struct scenario_ship *e = obj;
	ab_status s = shipfile_finish(&e->ship, node, path, err);
	if (s)
		return s;
	const ynode *in = node ? ytree_get(node, "initial") : NULL;
	e->init_file[0] = '\0';
	e->init_line = e->init_col = 0;
	if (in && in->file) {
		ab_strlcpy(e->init_file, in->file, sizeof e->init_file);
		e->init_line = in->line;
		e->init_col = in->col;
	}
	if (e->init.speed > 0 && e->ship.model == SHIP_MODEL_DERIVATIVE && e->ship.deriv.surge == SHIP_SURGE_POLYNOMIAL &&
	    fabs(e->init.speed / e->ship.deriv.u0 - 1.0) > 0.02)
		return schema_fail(err, at(node, "initial.speed"), path, "initial.speed",
		                   "the derivative model with `surge: polynomial` only holds its set's speed %.4g m/s; "
		                   "start at that speed or set derivative.surge: propeller",
		                   e->ship.deriv.u0);
	return check_twin_failures(e, node, path, err);
}

static ab_status check_waves(void *obj, const ynode *node, const char *path, ab_error *err)
{
	struct scenario_waves *w = obj;
	w->enabled = node != NULL;
	if (!node)
		return AB_OK;
	int given = !isnan(w->length) + !isnan(w->length_ratio) + !isnan(w->period);
	if (given != 1)
		return schema_fail(err, node, path, "length",
		                   "give one of length, length_ratio and period (%d given)", given);
	return AB_OK;
}

#define WV struct scenario_waves
static const schema_field waves_fields[] = {
	SF_QTYR(WV, "amplitude", amplitude, SF_REQUIRED, UNITS_D_LENGTH, 0, 0.0, 10.0, "wave amplitude"),
	SF_QTY(WV, "length", length, SF_NAN_DEFAULT | SF_POSITIVE, UNITS_D_LENGTH, 0, "wave length"),
	SF_QTYR(WV, "length_ratio", length_ratio, SF_NAN_DEFAULT, UNITS_D_NONE, 0, 0.05, 10.0,
	        "wave length over the first ship's lpp"),
	SF_QTYR(WV, "period", period, SF_NAN_DEFAULT, UNITS_D_TIME, 0, 0.5, 40.0, "wave period (deep water)"),
	SF_QTYR(WV, "heading", heading, SF_REQUIRED, UNITS_D_ANGLE, 0, -360 * DEG, 360 * DEG,
	        "the seed's wave angle eta: a ship heading psi meets the waves at eta + psi (180 deg: head seas "
	        "for heading 0; 90 deg: from the port beam)"),
};
#undef WV
static const schema waves_schema = SCHEMA_DEF("waves", waves_fields, check_waves,
	"Regular incident waves, deep water.");

static const char *const spectrum_names[] = {"jonswap", "ittc", NULL};

static ab_status check_sea(void *obj, const ynode *node, const char *path, ab_error *err)
{
	struct scenario_sea *s = obj;
	s->enabled = node != NULL;
	if (!node)
		return AB_OK;
	/* the steepness of the peak wave: beyond about 1/7 the waves break (Michell 1893);
	 * a design sea stays below 1/15 (DNV-RP-C205 §3.5.5.4 uses Hs/Lp limits of that order) */
	double lp = AB_G * s->tp * s->tp / (2.0 * AB_PI);
	if (s->hs / lp > 1.0 / 10.0)
		return schema_fail(err, node, path, "hs", "Hs %.3g m with Tp %.3g s is a steepness Hs/Lp = 1/%.1f: such a "
		                   "sea breaks; raise tp or lower hs", s->hs, s->tp, lp / s->hs);
	if (s->spectrum == SCENARIO_SPEC_ITTC && s->gamma != 3.3 && ytree_get(node, "gamma"))
		return schema_fail(err, ytree_get(node, "gamma"), path, "gamma",
		                   "gamma shapes the JONSWAP spectrum; the ITTC spectrum has none (remove it or say "
		                   "spectrum: jonswap)");
	return AB_OK;
}

#define SE struct scenario_sea
static const schema_field sea_fields[] = {
	SF_ENUM(SE, "spectrum", spectrum, spectrum_names, SCENARIO_SPEC_JONSWAP,
	        "wave spectrum: jonswap (fetch-limited) or ittc (two-parameter Pierson-Moskowitz)"),
	SF_QTYR(SE, "hs", hs, SF_REQUIRED, UNITS_D_LENGTH, 0, 0.0, 20.0,
	        "significant wave height (0 m: calm water, where an envelope or a sweep begins)"),
	SF_QTYR(SE, "tp", tp, SF_REQUIRED, UNITS_D_TIME, 0, 1.0, 30.0, "peak period"),
	SF_QTYR(SE, "gamma", gamma, 0, UNITS_D_NONE, 3.3, 1.0, 10.0, "JONSWAP peak enhancement"),
	SF_QTYR(SE, "heading", heading, SF_REQUIRED, UNITS_D_ANGLE, 0, -360 * DEG, 360 * DEG,
	        "mean wave angle, as waves.heading"),
	SF_QTYR(SE, "spreading", spreading, 0, UNITS_D_NONE, 0.0, 0.0, 100.0,
	        "exponent s of the cos^2s directional spreading (0: long-crested)"),
};
#undef SE
static const schema sea_schema = SCHEMA_DEF("sea", sea_fields, check_sea,
	"An irregular sea state, deep water.");

#define WL struct scenario_wave_loads
static const schema_field wave_loads_fields[] = {
	SF_INT(WL, "headings", headings, 0, 36, 8, WLOAD_MAX_CHI, "encounter angles of the load table (full circle)"),
	SF_INT(WL, "speeds", speeds, 0, 5, 1, WLOAD_MAX_U, "speeds of the load table, 0 to speed_max"),
	SF_QTY(WL, "speed_max", speed_max, SF_NAN_DEFAULT | SF_POSITIVE, UNITS_D_SPEED, 0,
	       "top speed of the load table (default: 1.25 times the fastest ship)"),
};
#undef WL
static const schema wave_loads_schema = SCHEMA_DEF("wave_loads", wave_loads_fields, NULL,
	"How the mean wave loads enter the manoeuvring.");

static ab_status check_env(void *obj, const ynode *node, const char *path, ab_error *err)
{
	struct scenario_env *e = obj;
	if (e->waves.enabled && e->sea.enabled)
		return schema_fail(err, ytree_get(node, "sea"), path, "sea",
		                   "give regular waves or a sea state, not both");
	return AB_OK;
}

#define EV struct scenario_env
static const schema_field env_fields[] = {
	SF_QTY(EV, "depth", depth, SF_NAN_DEFAULT | SF_POSITIVE, UNITS_D_LENGTH, 0, "water depth (default: deep)"),
	SF_MAP(EV, "waves", waves, waves_schema, 0, "regular waves (default: calm water)"),
	SF_MAP(EV, "sea", sea, sea_schema, 0, "an irregular sea state (default: calm water)"),
	SF_MAP(EV, "wave_loads", wave_loads, wave_loads_schema, 0, "the wave-load table"),
};
#undef EV
static const schema env_schema = SCHEMA_DEF("environment", env_fields, check_env,
	"Water depth, waves or a sea state.");

#define IA struct scenario_interaction
static const schema_field inter_fields[] = {
	SF_BOOL(IA, "enabled", enabled, 1, "the ships' interaction forces (Newman & Tuck 1974)"),
	SF_BOOL(IA, "surge", surge, 1, "include the surge interaction force"),
};
#undef IA
static const schema inter_schema = SCHEMA_DEF("interaction", inter_fields, NULL,
	"Hydrodynamic interaction between the ships in calm water.");

#define UN struct ctl_unrep
static const schema_field unrep_fields[] = {
	SF_QTY(UN, "clearance", clearance, SF_REQUIRED | SF_POSITIVE, UNITS_D_LENGTH, 0,
	       "desired hull-to-hull lateral clearance alongside"),
	SF_QTY(UN, "station", station, 0, UNITS_D_LENGTH, 0.0, "desired stagger, + approach ship ahead of the guide"),
	SF_QTY(UN, "decel_distance", decel_distance, SF_POSITIVE, UNITS_D_LENGTH, 200.0,
	       "longitudinal separation at which slowing starts (seed: 200 m)"),
	SF_QTY(UN, "decel_speed", decel_speed, SF_POSITIVE, UNITS_D_SPEED, 2.0 * 1852.0 / 3600.0,
	       "relative speed at that separation (seed: 2 kn)"),
	SF_QTY(UN, "disengage_time", disengage_time, SF_NAN_DEFAULT | SF_POSITIVE, UNITS_D_TIME, 0,
	       "t_des, when the approach ship starts to accelerate away (default: never)"),
	SF_QTY(UN, "end_time", end_time, SF_NAN_DEFAULT | SF_POSITIVE, UNITS_D_TIME, 0,
	       "t_end of the acceleration law (default: the run's duration)"),
	SF_QTY(UN, "delta_u", delta_u, SF_POSITIVE, UNITS_D_SPEED, 4.0 * 1852.0 / 3600.0,
	       "speed added by the acceleration law (seed: 4, read as kn)"),
	SF_QTYR(UN, "cap", cap, 0, UNITS_D_NONE, 1.4, 1.0, 3.0, "largest speed as a multiple of the speed alongside"),
	SF_ENUM(UN, "accel_law", accel_law, accel_names, CTL_ACCEL_SEED,
	        "`seed`: u0 + dU tau^3 (eq. 4); `smooth`: minimum-jerk quintic with a smooth cap"),
	SF_QTY(UN, "breakaway_speed", breakaway_speed, SF_POSITIVE, UNITS_D_SPEED, 1.6 * 1852.0 / 3600.0,
	       "relative speed at which the breakaway turn starts (seed: 1.6 kn)"),
	SF_QTYR(UN, "breakaway_offset", breakaway_offset, 0, UNITS_D_ANGLE, 10.0 * DEG, 0.0, 45.0 * DEG,
	        "heading offset away from the guide during breakaway"),
};
#undef UN
static const schema unrep_schema = SCHEMA_DEF("unrep", unrep_fields, NULL,
	"The joint UNREP controller: approach, station keeping, disengagement.");

#define OU struct scenario_output
static const schema_field out_fields[] = {
	SF_QTYR(OU, "dt", dt, 0, UNITS_D_TIME, 1.0, 0.01, 600.0, "sampling interval of the time series"),
	SF_QTYR(OU, "outline_every", outline_every, 0, UNITS_D_TIME, 100.0, 1.0, 1e5,
	        "interval of hull outlines on trajectory plots"),
	SF_BOOL(OU, "stop_at_contact", stop_at_contact, 1, "end the run at the first hull contact"),
};
#undef OU
static const schema out_schema = SCHEMA_DEF("output", out_fields, NULL,
	"What a run records.");

static ab_status check_safety(void *obj, const ynode *node, const char *path, ab_error *err)
{
	struct scenario_safety *s = obj;
	(void)path;
	(void)err;
	s->given = node != NULL;
	return AB_OK;
}

#define SA struct scenario_safety
static const schema_field safety_fields[] = {
	SF_QTYR(SA, "min_clearance", min_clearance, 0, UNITS_D_LENGTH, 0.0, 0.0, 1000.0,
	        "least hull-to-hull clearance the run must keep; after a failure, the time to react ends when the "
	        "clearance falls below it (default 0 m: contact)"),
	SF_QTYR(SA, "rudder_margin", rudder_margin, SF_NAN_DEFAULT, UNITS_D_NONE, 0, 0.0, 1.0,
	        "least rudder margin 1 - max|rudder|/limit of every ship before any failure (e.g. 0.25: a quarter of "
	        "the rudder kept in hand; default: not judged)"),
	SF_QTYR(SA, "time_to_react", time_to_react, SF_NAN_DEFAULT, UNITS_D_TIME, 0, 0.0, 3600.0,
	        "least time from a ship's failure until the clearance falls below min_clearance (default: not judged)"),
};
#undef SA
static const schema safety_schema = SCHEMA_DEF("safety", safety_fields, check_safety,
	"The limits the run is judged by: the summary says pass or fail for each, and `abeam run` exits 4 naming the "
	"first one violated (docs/theory/safety.md §6). Without this block only contact is judged.");

/* ---- the study block (docs/studies.md) ---------------------------------------------------- */

#define SV struct study_var
static const schema_field var_fields[] = {
	SF_STR(SV, "path", path, SF_REQUIRED, "", "the scenario field varied, as --set takes it (ships.B.initial.y)"),
	SF_STR(SV, "from", from, SF_REQUIRED, "", "its lower bound, with its unit"),
	SF_STR(SV, "to", to, SF_REQUIRED, "", "its upper bound, with its unit"),
	SF_STR(SV, "start", start, 0, "", "where a local search starts (default: the scenario's value)"),
};
#undef SV
static const schema var_schema = SCHEMA_DEF("design variable", var_fields, NULL,
	"A design variable: a scenario field and its bounds, in the field's units.");

/* The failure kinds' names, from sim/failure.c. */
static const char *failure_name_at(size_t i)
{
	return i < FAILURE_NKINDS ? failure_kind_name((int)i) : NULL;
}

#define SW struct study_window
static const schema_field window_fields[] = {
	SF_STR(SW, "ship", ship, SF_REQUIRED, "", "the ship that fails (its name under ships:)"),
	{.key = "kind", .type = ST_ENUM, .offset = offsetof(SW, kind), .name_at = failure_name_at,
	 .def = FAILURE_HARD_OVER, .doc = "the failure (default: hard_over, the usual worst case)"},
	SF_QTY(SW, "from", from, SF_NAN_DEFAULT, UNITS_D_TIME, 0,
	       "the window's start (default: on station for UNREP, around the passage for an overtaking)"),
	SF_QTY(SW, "to", to, SF_NAN_DEFAULT, UNITS_D_TIME, 0, "the window's end (default: as from)"),
	SF_QTY(SW, "step", step, SF_NAN_DEFAULT | SF_POSITIVE, UNITS_D_TIME, 0,
	       "spacing of the instants tried before the worst is refined (default: a tenth of the window, 30 s at most)"),
	SF_ENUM(SW, "side", side, ctl_side_names, CTL_SIDE_TOWARD,
	        "a hard over's side; which of two shafts or rudders fails (`port` or `starboard`)"),
	SF_QTYR(SW, "angle", angle, SF_NAN_DEFAULT, UNITS_D_ANGLE, 0, -70 * DEG, 70 * DEG,
	        "a jam's angle (default: where the rudder is)"),
};
#undef SW
static const schema window_schema = SCHEMA_DEF("failure window", window_fields, NULL,
	"A failure at any instant of a window: the study finds the worst instant by branching from the nominal run.");

#define SP struct study_perturb
static const schema_field perturb_fields[] = {
	SF_STR(SP, "path", path, SF_REQUIRED, "", "the scenario field perturbed"),
	SF_STR(SP, "by", by, SF_REQUIRED, "", "the change both ways, with its unit (0.5 kn)"),
};
#undef SP
static const schema perturb_schema = SCHEMA_DEF("perturbation", perturb_fields, NULL,
	"A scenario field changed both ways: the design must hold in both cases.");

static ab_status check_study(void *obj, const ynode *node, const char *path, ab_error *err)
{
	struct scenario_study *st = obj;
	(void)path;
	(void)err;
	st->given = node != NULL;
	st->windows_given = node && ytree_get(node, "failures") != NULL; /* `failures: []`: none, not the kind's */
	if (node && node->file) {
		ab_strlcpy(st->file, node->file, sizeof st->file);
		st->line = node->line;
		st->col = node->col;
	}
	return AB_OK;
}

#define ST struct scenario_study
static const schema_field study_fields[] = {
	SF_STR(ST, "kind", kind, 0, "", "`clearance`, `gains` or `disengage` (default: the command's)"),
	SF_STR(ST, "backend", backend, 0, "",
	       "the optimiser: `bisection`, `cobyla`, `bobyqa`, `isres`, `direct`, `ipopt` (default: the kind's)"),
	SF_LIST(ST, "vary", var, nvars, STUDY_MAX_VARS, var_schema, "the design variables (default: the kind's)"),
	SF_QTYR(ST, "margin", margin, 0, UNITS_D_LENGTH, 10.0, 0.0, 1000.0,
	        "least hull-to-hull clearance to keep in every case"),
	SF_QTYR(ST, "rudder_margin", rudder_margin, SF_NAN_DEFAULT, UNITS_D_NONE, 0, 0.0, 1.0,
	        "least rudder margin in the nominal case (default: none)"),
	SF_QTYR(ST, "reaction_time", reaction_time, SF_NAN_DEFAULT, UNITS_D_TIME, 0, 0.0, 3600.0,
	        "after a failure, the clearance stays above the margin at least this long (default: until the end)"),
	SF_QTYR(ST, "max_error", max_error, SF_NAN_DEFAULT, UNITS_D_LENGTH, 0, 0.0, 1000.0,
	        "UNREP: largest RMS clearance error alongside (default: none)"),
	SF_QTYR(ST, "horizon", horizon, SF_NAN_DEFAULT, UNITS_D_TIME, 0, 10.0, 86400.0,
	        "how long after a window's failure its run is followed (default: 600 s alongside in an UNREP, the crew's "
	        "reaction and its outcome; to the end of the run for an overtaking, whose passage may come long after)"),
	SF_LIST(ST, "failures", window, nwindows, STUDY_MAX_WINDOWS, window_schema,
	        "failures at any instant of a window (default: the kind's; `[]`: none)"),
	SF_LIST(ST, "perturb", perturb, nperturb, STUDY_MAX_PERTURB, perturb_schema,
	        "scenario fields changed both ways (default: none)"),
	SF_QTYR(ST, "w_track", w_track, 0, UNITS_D_NONE, 1.0, 0.0, 1e6,
	        "gains: weight of the mean square heading error [1/rad^2]"),
	SF_QTYR(ST, "w_rudder", w_rudder, 0, UNITS_D_NONE, 1.0, 0.0, 1e6,
	        "gains: weight of the mean square rudder rate [s^2/rad^2]"),
	SF_QTYR(ST, "step", step, 0, UNITS_D_ANGLE, 10.0 * DEG, 0.0, 90.0 * DEG,
	        "gains: the course change of each tuned ship's autopilot step case (0: none)"),
	SF_QTYR(ST, "step_time", step_time, 0, UNITS_D_TIME, 600.0, 60.0, 7200.0, "gains: the step case's length"),
	SF_QTYR(ST, "recommend", recommend, 0, UNITS_D_LENGTH, 10.0, 0.0, 1000.0,
	        "clearance: the recommended value keeps this much clearance beyond the margin in the worst case"),
	SF_INT(ST, "max_evals", max_evals, 0, 400, 1, 1000000, "budget in evaluations"),
	SF_QTYR(ST, "max_time", max_time, 0, UNITS_D_TIME, 600.0, 1.0, 86400.0, "budget in wall time"),
	SF_INT(ST, "starts", starts, 0, 1, 1, 64, "local searches from this many starting points (multi-start)"),
	SF_INT(ST, "seed", seed, 0, 1, 0, 1000000000, "seed of the starting points and of the stochastic back-ends"),
	SF_QTYR(ST, "tol", tol, 0, UNITS_D_NONE, 1e-3, 1e-8, 0.1, "relative tolerance of the design variables"),
	SF_STR(ST, "gradient", gradient, 0, "",
	       "Ipopt's gradients: `differences` (central differences, the default) or `sensitivities` (CVODES forward "
	       "sensitivities: gains studies without failure windows)"),
};
#undef ST
static const schema study_schema = SCHEMA_DEF("study", study_fields, check_study,
	"A planning study of the scenario (docs/studies.md); `abeam study KIND FILE` runs it, and its command-line "
	"options override these keys.");

#define PL struct scenario_plan
static const schema_field plan_fields[] = {
	SF_ARR(PL, "speeds", speeds, nspeeds, PLAN_SPEEDS, SF_INCREASING, UNITS_D_SPEED,
	       "the safe envelope's speeds of the guide (UNREP) or the overtaken ship, the other keeping its excess "
	       "(default: the scenario's speed, 2 kn less, 2 and 4 kn more)"),
	SF_BOOL(PL, "envelope", envelope, 1, "the minimum safe and recommended separation against speed"),
	SF_ARR(PL, "wave_heights", wave_heights, nwave_heights, PLAN_SEAS, SF_INCREASING, UNITS_D_LENGTH,
	       "the sea envelope's significant wave heights (a sea state) or wave heights, twice the amplitude (regular "
	       "waves); 0 m is calm water (default: 0 m, the scenario's, and 1.5 times the scenario's)"),
	SF_ARR(PL, "wave_angles", wave_angles, nwave_angles, PLAN_SEAS, SF_INCREASING, UNITS_D_ANGLE,
	       "the sea envelope's wave angles, as environment.waves.heading (default: the scenario's and 30 deg to "
	       "either side)"),
	SF_BOOL(PL, "sea_envelope", sea_envelope, 1,
	        "with waves or a sea state: the minimum safe and recommended separation against the wave height and "
	        "the wave angle"),
	SF_BOOL(PL, "emergency", emergency, 1,
	        "the time left after a rudder failure (jammed, hard over toward) at the worst instant, by separation"),
	SF_BOOL(PL, "disengage", disengage, 1, "UNREP: the breakaway settings that clear soonest"),
	SF_QTYR(PL, "tol", tol, 0, UNITS_D_NONE, 0.01, 1e-4, 0.1, "relative tolerance of the envelope's studies"),
	SF_LIST(PL, "reactions", reaction, nreactions, CTL_MAX_REACTIONS, reaction_schema,
	        "the crew's reactions assumed for the failing ship when the scenario gives it none (default: "
	        "hand steering after 30 s at half the gear's rate, then a breakaway or turn 15 deg away, 3 kn more, "
	        "after 60 s; `[]`: none)"),
};
#undef PL
static ab_status check_plan(void *obj, const ynode *node, const char *path, ab_error *err)
{
	struct scenario_plan *p = obj;
	p->reactions_given = node && ytree_get(node, "reactions") != NULL;
	const ynode *hs = node ? ytree_get(node, "wave_heights") : NULL;
	for (size_t i = 0; i < p->nwave_heights; i++)
		if (!(p->wave_heights[i] >= 0.0))
			return schema_fail(err, hs && hs->kind == YN_SEQ && i < hs->n ? hs->items[i] : hs, path, "wave_heights",
			                   "a wave height is 0 m (calm water) or more, got %g m", p->wave_heights[i]);
	return AB_OK;
}
static const schema plan_schema = SCHEMA_DEF("plan", plan_fields, check_plan,
	"What `abeam plan` computes beside the nominal run and the minimum safe separation (docs/plan.md).");

static ab_status check_scenario(void *obj, const ynode *node, const char *path, ab_error *err);

#define SC struct scenario
static const schema_field scenario_fields[] = {
	SF_STR(SC, "name", name, SF_REQUIRED, "", "name shown in reports"),
	SF_STR(SC, "description", description, 0, "", "a sentence or two for the report"),
	SF_QTYR(SC, "duration", duration, SF_REQUIRED, UNITS_D_TIME, 0, 1.0, 86400.0, "length of the run"),
	{.key = "ships", .type = ST_DICT, .offset = offsetof(SC, ships), .count_offset = offsetof(SC, nships),
	 .size = SCENARIO_MAX_SHIPS, .stride = sizeof(struct scenario_ship), .sub = &entry_schema,
	 .flags = SF_REQUIRED, .doc = "the ships by name (one or two)"},
	SF_MAP(SC, "environment", env, env_schema, 0, "depth and waves"),
	SF_MAP(SC, "interaction", inter, inter_schema, 0, "ship-ship interaction"),
	SF_MAP(SC, "unrep", unrep, unrep_schema, 0, "UNREP settings (needs an approach and a guide ship)"),
	SF_MAP(SC, "output", out, out_schema, 0, "outputs"),
	SF_MAP(SC, "safety", safety, safety_schema, 0, "the limits the run is judged by"),
	SF_MAP(SC, "study", study, study_schema, 0, "a planning study of the scenario (abeam study)"),
	SF_MAP(SC, "plan", plan, plan_schema, 0, "what the operational plan holds (abeam plan)"),
};
#undef SC

const schema scenario_schema = SCHEMA_DEF("scenario", scenario_fields, check_scenario,
	"A scenario: two ships, their start and autopilots, the environment, outputs.");

/* Validity limits that warn (docs/hostile-inputs.md, docs/theory/maneuvering.md §1,
 * interaction.md §1): beyond them the run goes on, and says so. */
#define WARN_FROUDE 0.30       /* [-] U / sqrt(g L): hull-force models without wave making */
#define WARN_DEPTH_FROUDE 0.70 /* [-] U / sqrt(g h): the rigid free surface of Newman-Tuck */
#define WARN_DERIV_SPEED 0.30  /* [-] |U/u0 - 1| for a derivative set */

static void warn(struct scenario *sc, const ynode *node, const char *prefix, const char *key, const char *fmt,
                 ...) AB_PRINTF(5, 6);
static void warn(struct scenario *sc, const ynode *node, const char *prefix, const char *key, const char *fmt, ...)
{
	if (sc->nwarnings >= SCENARIO_MAX_WARNINGS)
		return;
	char msg[sizeof sc->warnings[0].msg];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	ab_error *w = &sc->warnings[sc->nwarnings++];
	(void)schema_fail(w, node, prefix, key, "%s", msg);
	w->status = AB_OK;
}

static void validity_warnings(struct scenario *sc, const ynode *node)
{
	const ynode *ships = node ? ytree_get(node, "ships") : NULL;
	const double g = AB_G;
	for (size_t i = 0; i < sc->nships; i++) {
		const struct scenario_ship *e = &sc->ships[i];
		const ynode *en = ships ? ytree_get(ships, e->id) : NULL;
		const ynode *sp = en ? at(en, "initial.speed") : node;
		char prefix[SCHEMA_KEYLEN + 8];
		snprintf(prefix, sizeof prefix, "ships.%s", e->id);
		for (int k = 0; k < e->ship.source.nwarnings && sc->nwarnings < SCENARIO_MAX_WARNINGS; k++)
			sc->warnings[sc->nwarnings++] = e->ship.source.warnings[k]; /* the ship file's, at their keys */
		double u = e->init.speed, fn = u / sqrt(g * e->ship.p.lpp);
		if (fn > WARN_FROUDE)
			warn(sc, sp, prefix, "initial.speed",
			     "Froude number %.2f: beyond the %.2f the hull-force models are made for (no wave making)", fn,
			     WARN_FROUDE);
		if (e->ship.model == SHIP_MODEL_DERIVATIVE && e->ship.deriv.u0 > 0.0 &&
		    fabs(u / e->ship.deriv.u0 - 1.0) > WARN_DERIV_SPEED)
			warn(sc, sp, prefix, "initial.speed",
			     "%.1f kn is %.0f %% from the %.1f kn the derivative set is written about; its linear terms may no "
			     "longer describe the ship (docs/scenarios.md)",
			     u / AB_KNOT, 100.0 * fabs(u / e->ship.deriv.u0 - 1.0), e->ship.deriv.u0 / AB_KNOT);
		const struct ctl_failures *f = &e->fail;
		int failures = 0;
		for (int k = 0; k < FAILURE_NKINDS; k++)
			failures |= isfinite(failure_time(f, k));
		int windows = 0;
		for (size_t k = 0; k < sc->study.nwindows; k++)
			windows |= !strcmp(sc->study.window[k].ship, e->id);
		if (f->nreactions && !failures && !windows && en)
			warn(sc, at(en, "failures"), prefix, "failures",
			     "the crew's reactions wait for a failure, and this ship has none (a study's failure windows "
			     "bring theirs)");
		if (isfinite(sc->env.depth) && sc->inter.enabled && u / sqrt(g * sc->env.depth) > WARN_DEPTH_FROUDE)
			warn(sc, sp, prefix, "initial.speed",
			     "depth Froude number %.2f: beyond the %.2f where the interaction's rigid free surface holds",
			     u / sqrt(g * sc->env.depth), WARN_DEPTH_FROUDE);
	}
}

#define WARN_HEADING (10.0 * DEG) /* [rad] heading difference where the parallel-course interaction gives the
                                      trend only (docs/theory/interaction.md §7) */
#define WARN_SHALLOW 3.0          /* [-] depth / draft below which water is shallow for maneuvering (SNAME's
                                      ship-design wiki NARCIKI, "Shallow water effects") */

/* Set-ups that the roles or the water contradict: an approach ship that cannot come up on
 * its guide, an overtaking that opens, an UNREP or an interaction on crossing courses,
 * shallow water under deep-water hull forces. The run goes on and says so. */
static void setup_warnings(struct scenario *sc, const ynode *node)
{
	const ynode *ships = node ? ytree_get(node, "ships") : NULL;
	const struct scenario_ship *deep = NULL; /* the deepest draft: the one the depth binds */
	for (size_t i = 0; i < sc->nships; i++)
		if (!deep || sc->ships[i].ship.p.draft > deep->ship.p.draft)
			deep = &sc->ships[i];
	double h = sc->env.depth, t = deep ? deep->ship.p.draft : 0.0;
	if (deep && isfinite(h) && h < t)
		warn(sc, at(node, "environment.depth"), "environment", "depth",
		     "the depth %.2f m is less than %s's draft %.2f m: its keel is below the sea bed", h, deep->id, t);
	else if (deep && isfinite(h) && h < WARN_SHALLOW * t)
		warn(sc, at(node, "environment.depth"), "environment", "depth",
		     "the depth %.2f m is %.2f times %s's draft: shallow water (below %.0f drafts, where turning circles "
		     "grow by up to twice), and the hull forces are deep-water ones",
		     h, h / t, deep->id, WARN_SHALLOW);
	if (sc->nships == 2 && sc->inter.enabled && !sc->has_unrep) { /* an UNREP says it its own way, below */
		const struct scenario_ship *e = &sc->ships[0], *o = &sc->ships[1];
		double dpsi = fabs(remainder(o->init.heading - e->init.heading, 2.0 * AB_PI));
		char prefix[SCHEMA_KEYLEN + 8];
		snprintf(prefix, sizeof prefix, "ships.%s", e->id);
		if (dpsi > WARN_HEADING)
			warn(sc, at(ships ? ytree_get(ships, e->id) : NULL, "initial.heading"), prefix, "initial.heading",
			     "%s and %s start %.0f deg apart in heading: the interaction is the parallel-course answer, which "
			     "gives the trend only beyond %.0f deg (docs/theory/interaction.md §7)",
			     e->id, o->id, dpsi / DEG, WARN_HEADING / DEG);
	}
	for (size_t i = 0; sc->nships == 2 && i < 2; i++) {
		const struct scenario_ship *e = &sc->ships[i], *o = &sc->ships[1 - i];
		const ynode *en = ships ? ytree_get(ships, e->id) : NULL;
		char prefix[SCHEMA_KEYLEN + 8];
		snprintf(prefix, sizeof prefix, "ships.%s", e->id);
		/* e's place and its speed along o's heading */
		double c = cos(o->init.heading), s = sin(o->init.heading);
		double along = (e->init.x - o->init.x) * c + (e->init.y - o->init.y) * s;
		double closing = e->init.speed * cos(e->init.heading - o->init.heading) - o->init.speed;
		double dpsi = fabs(remainder(o->init.heading - e->init.heading, 2.0 * AB_PI));
		if (e->role == ROLE_APPROACH && o->role == ROLE_GUIDE) {
			if (along < 0.0 && closing <= 0.0)
				warn(sc, at(en, "initial.speed"), prefix, "initial.speed",
				     "the approach ship %s (%.1f kn) starts astern of its guide %s (%.1f kn) and does not gain on "
				     "it: it never comes alongside, and the run has no station keeping",
				     e->id, e->init.speed / AB_KNOT, o->id, o->init.speed / AB_KNOT);
			if (dpsi > WARN_HEADING)
				warn(sc, at(en, "initial.heading"), prefix, "initial.heading",
				     "the approach ship %s heads %.0f deg off its guide %s: a replenishment is run on parallel "
				     "courses, the guide's course",
				     e->id, dpsi / DEG, o->id);
		}
		if (e->role == ROLE_OVERTAKING && o->role == ROLE_OVERTAKEN) {
			if (along < 0.0 && closing <= 0.0)
				warn(sc, at(en, "initial.speed"), prefix, "initial.speed",
				     "the overtaking ship %s (%.1f kn) starts astern of %s (%.1f kn) and does not gain on it: the "
				     "ships open, and there is no overtaking",
				     e->id, e->init.speed / AB_KNOT, o->id, o->init.speed / AB_KNOT);
			else if (along > 0.0 && closing >= 0.0)
				warn(sc, at(en, "initial.x"), prefix, "initial.x",
				     "the overtaking ship %s starts ahead of %s and draws away: the ships open, and there is no "
				     "overtaking",
				     e->id, o->id);
		}
	}
}

/* What ship e's law needs (a second ship, the unrep: block, the approach role) and its
 * own cross-setting rules, with the position of the key at fault. */
static ab_status check_law(const struct scenario *sc, const struct scenario_ship *e, const ynode *node, ab_error *err)
{
	const struct ctl_law *law = ctl_law_find(e->ctl.law);
	char prefix[SCHEMA_KEYLEN + 24], key[64], why[256];
	snprintf(prefix, sizeof prefix, "ships.%s.controller", e->id);
	const ynode *ctl = ytree_find(node, prefix);
	const ynode *type = ctl ? ytree_get(ctl, "type") : NULL;
	if (!law) /* the binder chose the law from the registry */
		return schema_fail(err, type ? type : node, prefix, "type", "no control law `%s`", e->ctl.law);
	if ((law->needs & CTL_NEEDS_OTHER) && sc->nships < 2)
		return schema_fail(err, type ? type : node, prefix, "type", "the `%s` law steers relative to a second ship",
		                   law->name);
	if ((law->needs & CTL_NEEDS_APPROACH) && e->role != ROLE_APPROACH)
		return schema_fail(err, type ? type : node, prefix, "type", "the `%s` controller is for the approach ship "
		                   "(role: approach)", law->name);
	if ((law->needs & CTL_NEEDS_UNREP) && !sc->has_unrep)
		return schema_fail(err, node, "", "unrep", "ship %s uses the `%s` controller: give an unrep: block", e->id,
		                   law->name);
	const char *bad = NULL;
	if (law->check && law->check(&e->ctl, sc->nships > 1, &bad, why, sizeof why)) {
		const ynode *k = ctl && bad ? ytree_get(ctl, bad) : NULL;
		snprintf(key, sizeof key, "%s", bad ? bad : "type");
		return schema_fail(err, k ? k : (ctl ? ctl : node), prefix, key, "%s", why);
	}
	return AB_OK;
}

/* A design variable's or a perturbation's value text, read with its field's dimension. */
static ab_status study_value(struct scenario *sc, const ynode *node, const char *where, const char *vpath,
                             const char *key, const char *text, double *out, ab_error *err)
{
	const schema_field *f;
	void *v;
	ab_error e;
	char at_path[96];
	snprintf(at_path, sizeof at_path, "%s.%s", where, key);
	const ynode *k = ytree_find(node, at_path);
	if (schema_lookup(&scenario_schema, sc, vpath, &f, &v, &e) != AB_OK)
		return schema_fail(err, k ? k : node, where, "path", "%s", e.msg);
	if (f->type != ST_QTY)
		return schema_fail(err, k ? k : node, where, "path", "%s is not a quantity; a study varies quantities",
		                   vpath);
	if (units_parse(text, f->dim, out, NULL, &e) != AB_OK)
		return schema_fail(err, k ? k : node, where, key, "%s (the dimension of %s)", e.msg, vpath);
	return AB_OK;
}

/* The study's texts read with their fields' dimensions, and its ships named. */
static ab_status check_study_refs(struct scenario *sc, const ynode *node, ab_error *err)
{
	struct scenario_study *st = &sc->study;
	ab_status s = AB_OK;
	for (size_t i = 0; s == AB_OK && i < st->nvars; i++) {
		struct study_var *v = &st->var[i];
		char where[48];
		snprintf(where, sizeof where, "study.vary[%zu]", i);
		s = study_value(sc, node, where, v->path, "from", v->from, &v->lo, err);
		if (s == AB_OK)
			s = study_value(sc, node, where, v->path, "to", v->to, &v->hi, err);
		v->x0 = AB_NAN;
		if (s == AB_OK && v->start[0])
			s = study_value(sc, node, where, v->path, "start", v->start, &v->x0, err);
		const ynode *vn = ytree_find(node, where);
		v->line = vn ? vn->line : 0;
		v->col = vn ? vn->col : 0;
	}
	for (size_t i = 0; s == AB_OK && i < st->nperturb; i++) {
		char where[48];
		snprintf(where, sizeof where, "study.perturb[%zu]", i);
		s = study_value(sc, node, where, st->perturb[i].path, "by", st->perturb[i].by, &st->perturb[i].delta, err);
	}
	for (size_t i = 0; s == AB_OK && i < st->nwindows; i++) {
		const struct study_window *w = &st->window[i];
		const struct scenario_ship *e = NULL;
		for (size_t k = 0; k < sc->nships; k++)
			if (strcmp(sc->ships[k].id, w->ship) == 0)
				e = &sc->ships[k];
		char where[48];
		snprintf(where, sizeof where, "study.failures[%zu]", i);
		if (!e)
			s = schema_fail(err, at(node, where), where, "ship", "no ship \"%s\" under ships:", w->ship);
		else if (isfinite(w->from) && isfinite(w->to) && !(w->to > w->from))
			s = schema_fail(err, at(node, where), where, "to", "the window ends before it begins");
		else
			s = check_twin_window(e, w, at(node, where), where, err);
	}
	return s;
}

void scenario_place(struct scenario *sc)
{
	for (size_t i = 0; i < sc->nships; i++) {
		struct scenario_initial *in = &sc->ships[i].init;
		const struct scenario_ship *o = in->relative_to[0] ? scenario_ship_by_id(sc, in->relative_to) : NULL;
		if (!o || o == &sc->ships[i] || o->init.relative_to[0])
			continue; /* refused by the loader */
		double psi = o->init.heading, c = cos(psi), s = sin(psi);
		double eta = isnan(in->separation) ? in->clearance + 0.5 * (sc->ships[i].ship.p.beam + o->ship.p.beam)
		                                   : in->separation;
		double lat = in->side == SCENARIO_PORT ? eta : -eta; /* port: + to the other's left */
		in->x = o->init.x + in->stagger * c - lat * s;
		in->y = o->init.y + in->stagger * s + lat * c;
		if (in->same_heading)
			in->heading = psi;
	}
}

/* A ship placed from another names one that is there, not itself, and placed by x, y. */
static ab_status check_placement(struct scenario *sc, const ynode *node, ab_error *err)
{
	const ynode *ships = node ? ytree_get(node, "ships") : NULL;
	for (size_t i = 0; i < sc->nships; i++) {
		const struct scenario_ship *e = &sc->ships[i];
		if (!e->init.relative_to[0])
			continue;
		char prefix[SCHEMA_KEYLEN + 16];
		snprintf(prefix, sizeof prefix, "ships.%s.initial", e->id);
		const ynode *en = ships ? ytree_get(ships, e->id) : NULL, *in = en ? ytree_get(en, "initial") : NULL;
		const ynode *at_rel = in ? ytree_get(in, "relative_to") : node;
		const struct scenario_ship *o = scenario_ship_by_id(sc, e->init.relative_to);
		if (!o)
			return schema_fail(err, at_rel, prefix, "relative_to", "no ship `%s` to place %s from", e->init.relative_to,
			                   e->id);
		if (o == e)
			return schema_fail(err, at_rel, prefix, "relative_to", "a ship is placed from the other one, not itself");
		if (o->init.relative_to[0])
			return schema_fail(err, at_rel, prefix, "relative_to",
			                   "%s is placed relative to %s in turn: place one of the two by x and y", o->id,
			                   o->init.relative_to);
	}
	return AB_OK;
}

static ab_status check_scenario(void *obj, const ynode *node, const char *path, ab_error *err)
{
	struct scenario *sc = obj;
	(void)path;
	ab_status ps = check_placement(sc, node, err);
	if (ps)
		return ps;
	scenario_place(sc);
	const ynode *un = node ? ytree_get(node, "unrep") : NULL;
	sc->has_unrep = un != NULL;
	int napproach = 0, nguide = 0;
	for (size_t i = 0; i < sc->nships; i++) {
		napproach += sc->ships[i].role == ROLE_APPROACH;
		nguide += sc->ships[i].role == ROLE_GUIDE;
	}
	if (sc->has_unrep && (napproach != 1 || nguide != 1))
		return schema_fail(err, un, "", "unrep", "an unrep: block needs one ship with role approach and one with "
		                                         "role guide (found %d and %d)",
		                   napproach, nguide);
	for (size_t i = 0; i < sc->nships; i++) {
		ab_status s = check_law(sc, &sc->ships[i], node, err);
		if (s)
			return s;
	}
	if (sc->has_unrep && isnan(sc->unrep.end_time))
		sc->unrep.end_time = sc->duration;
	const struct scenario_plan *pl = &sc->plan;
	if ((pl->nwave_heights || pl->nwave_angles) && !sc->env.waves.enabled && !sc->env.sea.enabled) {
		const ynode *pn = node ? ytree_get(node, "plan") : NULL;
		const char *key = pl->nwave_heights ? "wave_heights" : "wave_angles";
		return schema_fail(err, pn ? ytree_get(pn, key) : NULL, "plan", key,
		                   "the scenario is in calm water: give environment.waves or environment.sea for a sea "
		                   "envelope, or leave plan.%s out",
		                   key);
	}
	sc->nwarnings = 0;
	validity_warnings(sc, node);
	setup_warnings(sc, node);
	return check_study_refs(sc, node, err);
}

struct scenario_ship *scenario_ship_by_id(struct scenario *sc, const char *id)
{
	for (size_t i = 0; i < sc->nships; i++)
		if (strcmp(sc->ships[i].id, id) == 0)
			return &sc->ships[i];
	return NULL;
}

/* deep water: omega^2 = g k, lambda = 2 pi / k (docs/theory/waves.md eq. 1) */
double scenario_wave_length(const struct scenario *sc, double *omega)
{
	const struct scenario_waves *w = &sc->env.waves;
	double lambda = AB_NAN, om = AB_NAN;
	if (w->enabled) {
		double lpp = sc->nships ? sc->ships[0].ship.p.lpp : AB_NAN;
		lambda = !isnan(w->length) ? w->length
		         : !isnan(w->length_ratio) ? w->length_ratio * lpp
		                                   : AB_G * w->period * w->period / (2.0 * AB_PI);
		om = !isnan(w->period) ? 2.0 * AB_PI / w->period : sqrt(AB_G * 2.0 * AB_PI / lambda);
	}
	if (omega)
		*omega = om;
	return lambda;
}

ab_status scenario_load(const char *path, const struct shipfile_set *sets, size_t nsets, struct scenario *out,
                        ab_error *err)
{
	return scenario_load_all(path, sets, nsets, out, NULL, err);
}

ab_status scenario_load_all(const char *path, const struct shipfile_set *sets, size_t nsets, struct scenario *out,
                            struct schema_errors *all, ab_error *err)
{
	ytree *t = ytree_create();
	struct scenario *sc = ab_calloc(1, sizeof *sc);
	ab_status s = (t && sc) ? AB_OK : ab_fail(err, AB_ENOMEM, "out of memory");
	if (s == AB_OK)
		s = ytree_load_file(t, path, err);
	for (size_t i = 0; s == AB_OK && i < nsets; i++)
		s = shipfile_apply_set(t, &sets[i], err);
	if (s == AB_OK) {
		schema_defaults(&scenario_schema, sc);
		s = schema_bind_all(&scenario_schema, sc, ytree_root(t), "", false, all, err);
	}
	/* across fields only when every field passed (see shipfile_load_all) */
	if (s == AB_OK)
		s = schema_check(&scenario_schema, sc, ytree_root(t), "", err);
	if (s == AB_OK)
		*out = *sc;
	else if (all && all->n == 0)
		(void)schema_errors_add(all, err); /* a failure before or after binding: the list holds it too */
	ab_free(sc);
	ytree_destroy(t);
	return s;
}

ab_status scenario_sniff(const char *path, int *kind, ab_error *err)
{
	ytree *t = ytree_create();
	if (!t)
		return ab_fail(err, AB_ENOMEM, "out of memory");
	ab_status s = ytree_load_file(t, path, err);
	if (s == AB_OK) {
		const ynode *r = ytree_root(t);
		if (ytree_get(r, "ships"))
			*kind = SCENARIO_FILE_SCENARIO;
		else if (ytree_get(r, "particulars") || ytree_get(r, "ship") || ytree_get(r, "derive"))
			*kind = SCENARIO_FILE_SHIP;
		else
			s = ab_fail_at(err, AB_EINPUT, path, r->line, r->col, NULL,
			               "neither a ship file (particulars:, ship: or derive: at the top) nor a scenario "
			               "(ships: at the top)");
	}
	ytree_destroy(t);
	return s;
}
