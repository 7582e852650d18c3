/*
 * schema.h - tables that say what each key of an input file means, and the binder that
 * turns a ytree into plain structs with them.
 *
 * Layer 6 (scenarios). A schema is a const table of fields: key, type, offset into the
 * struct, dimension, default, range and a one-line doc. The same tables give the loader
 * (unknown keys with did-you-mean, missing keys, wrong dimensions, ranges), the path
 * addressing of studies and --set (schema_lookup), the resolved dump of `abeam check`,
 * the reference in docs/ (schema_doc) and Froude scaling (schema_froude_scale).
 * Must not print; must not know what a ship is beyond its tables.
 */
#ifndef SCHEMA_H
#define SCHEMA_H

#include <stdbool.h>
#include <stddef.h>

#include "../sim/ab.h"
#include "units.h"
#include "ytree.h"

typedef enum schema_type {
	ST_QTY,   /* double with a dimension, stored in SI */
	ST_INT,   /* int */
	ST_BOOL,  /* int, 0 or 1 */
	ST_STR,   /* char[size] */
	ST_PATH,  /* char[size]: a file name, resolved against the directory of its file */
	ST_ENUM,  /* int: index into names */
	ST_MAP,   /* a struct at offset, described by sub */
	ST_ARRAY, /* double[size] at offset, with its size_t count at count_offset */
	ST_DICT,  /* entries of sub at offset (stride apart, at most size), keyed by a name
	           * stored in the entry's first SCHEMA_KEYLEN bytes; count at count_offset */
	ST_LIST   /* a YAML list of mappings, each an entry of sub at offset (stride apart, at most
	           * size), count at count_offset; addressed as key[i].field */
} schema_type;

#define SCHEMA_KEYLEN 32

enum schema_flags {
	SF_REQUIRED = 1u << 0, /* must be present */
	SF_RANGE = 1u << 1,    /* min <= value <= max */
	SF_POSITIVE = 1u << 2, /* value > 0 */
	SF_NAN_DEFAULT = 1u << 3, /* absent means NaN: derived later */
	SF_NOSCALE = 1u << 4,  /* a property of the water, not of the ship: not Froude-scaled */
	SF_INCREASING = 1u << 5, /* ST_ARRAY: strictly increasing */
	SF_ALIAS = 1u << 6       /* another key for the field before it: not visited twice */
};

typedef struct schema schema;

typedef struct schema_field {
	const char *key;            /* key in the file */
	schema_type type;
	size_t offset;              /* of the value in the struct */
	unsigned flags;             /* enum schema_flags */
	units_dim dim;              /* ST_QTY, ST_ARRAY */
	double def;                 /* default in SI (ST_QTY, ST_INT, ST_BOOL, ST_ENUM index) */
	double min, max;            /* SF_RANGE, in SI */
	const schema *sub;          /* ST_MAP, ST_DICT */
	size_t size;                /* ST_STR/ST_PATH bytes; ST_ARRAY, ST_DICT capacity */
	size_t count_offset;        /* ST_ARRAY, ST_DICT */
	size_t stride;              /* ST_DICT: sizeof one entry */
	const char *const *names;   /* ST_ENUM: NULL-terminated */
	const char *(*name_at)(size_t i); /* ST_ENUM without names: the i-th name, NULL past the last (a registry) */
	const char *defstr;         /* ST_STR default */
	const char *doc;            /* one line for check, docs and errors */
} schema_field;

/* Cross-field rules of one mapping, run after binding. obj is the struct; node the
 * mapping it came from (NULL when absent from the file), path its dotted path. */
typedef ab_status (*schema_check_fn)(void *obj, const ynode *node, const char *path, ab_error *err);

/* A mapping whose keys depend on one of its values (a controller's `type`): each variant
 * is a schema of its own (the shared keys and its own), chosen by the text under `key`,
 * which is an ST_STR field of every variant and equals the variant schema's name. */
struct schema_variants {
	const char *key;                     /* the key that chooses ("type") */
	const schema *(*at)(size_t i);       /* the i-th variant, NULL past the last */
	size_t (*of)(const void *obj);       /* the variant obj holds */
	void (*become)(void *obj, size_t i); /* obj becomes variant i, with all its defaults */
	size_t def;                          /* the variant of a mapping that is absent */
};

struct schema {
	const char *name;           /* for docs ("ship", "rudder"); a variant's: the value that chooses it */
	const schema_field *fields;
	size_t nfields;
	const schema *base;         /* fields of base are accepted too, bound at base_offset */
	size_t base_offset;
	schema_check_fn check;      /* may be NULL */
	const char *doc;            /* a paragraph for the reference */
	schema_check_fn prepare;    /* run before binding a mapping (e.g. load a referenced file) */
	int base_preloaded;         /* the base part is filled by prepare: its keys are overrides */
	const struct schema_variants *variants; /* the keys depend on the content (NULL: fixed) */
};

/* The file name in scalar node v, resolved against the directory of v's file (as
 * ST_PATH fields are) into buf of size n; false when it does not fit. */
bool schema_resolve_path(const ynode *v, char *buf, size_t n);

/* Sets every field of obj (recursively) to its default: NaN for SF_NAN_DEFAULT and for
 * required quantities, counts 0, strings from defstr or "". */
void schema_defaults(const schema *s, void *obj);

/* Binds the mapping node onto obj. partial: only the keys present are bound and
 * required keys are not asked for (overrides on top of a loaded struct). prefix is the
 * dotted path of node ("" at the top). Errors carry the node's file:line:col and path. */
AB_NODISCARD ab_status schema_bind(const schema *s, void *obj, const ynode *node, const char *prefix,
                                   bool partial, ab_error *err);

/* The most errors one load reports at once (docs/input-files.md, "Errors"). */
#define SCHEMA_MAX_ERRORS 20

/* Every independent error of one load, in the order the binder finds them (file order;
 * a mapping's missing keys after its keys). list[0] is the error the loader's ab_error
 * holds, so a caller that reads only the ab_error sees the first error, as before.
 * Initialise with {0}. */
struct schema_errors {
	int n;                            /* [-] entries of list */
	int capped;                       /* [-] 1: the list filled up; the file may hold more */
	ab_error list[SCHEMA_MAX_ERRORS]; /* each with its own file, line, column and field */
};

/* Adds a copy of e (NULL: a cleared entry) to all; false when all is NULL or full (then
 * capped is set), i.e. when a collecting caller should stop. */
bool schema_errors_add(struct schema_errors *all, const ab_error *e);

/* As schema_bind, going on past each input error (a value that fails its parse, unit or
 * range check, an unknown key, a missing required key, an entry that is not a mapping)
 * to the next key, adding each to all, until SCHEMA_MAX_ERRORS; any other failure
 * (AB_EIO, AB_ENOMEM) stops at once. On failure *err is all->list[0]. all may be NULL
 * (then: schema_bind). */
AB_NODISCARD ab_status schema_bind_all(const schema *s, void *obj, const ynode *node, const char *prefix,
                                       bool partial, struct schema_errors *all, ab_error *err);

/* Runs the check functions of every mapping below s, innermost first. root is the tree
 * the struct was bound from (for positions); it may be NULL. */
AB_NODISCARD ab_status schema_check(const schema *s, void *obj, const ynode *root, const char *prefix,
                                    ab_error *err);

/* The field and the address of its value for a dotted path ("rudder.area",
 * "ships.A.rudder.area"). Fails with AB_EUSAGE and a did-you-mean when the path names
 * no field. *count is set for arrays (else NULL). */
AB_NODISCARD ab_status schema_lookup(const schema *s, void *obj, const char *path, const schema_field **f,
                                     void **value, ab_error *err);

/* Visits every value of obj in file order: path, field and its text in SI (a number
 * with %.10g, or the enum name, or the string). Absent optional values (NaN) are
 * visited with text "(derived)". */
typedef void (*schema_visit_fn)(void *ctx, const char *path, const schema_field *f, const char *text);
void schema_visit(const schema *s, const void *obj, const char *prefix, schema_visit_fn fn, void *ctx);

/* Multiplies every quantity of obj by lambda^(m + 3 kg + s/2): Froude scaling at equal
 * density (lengths by lambda, masses lambda^3, times and speeds lambda^(+-1/2)).
 * Fields with SF_NOSCALE (water properties) and angles are unchanged. */
void schema_froude_scale(const schema *s, void *obj, double lambda);

/* Writes a Markdown reference of s (keys, types, units, defaults, docs) through fn,
 * one line at a time. */
typedef void (*schema_line_fn)(void *ctx, const char *line);
void schema_doc(const schema *s, const char *prefix, schema_line_fn fn, void *ctx);

/* Helpers for check functions: an error at node (or at no position) for field path
 * "prefix.key". */
ab_status schema_fail(ab_error *err, const ynode *node, const char *prefix, const char *key,
                      const char *fmt, ...) AB_PRINTF(5, 6);

#define SCHEMA_COUNT(a) (sizeof(a) / sizeof((a)[0]))

/* A schema without a base: name, fields array, check function (or NULL), doc. */
#define SCHEMA_DEF(nm, flds, chk, dc) \
	{.name = nm, .fields = flds, .nfields = SCHEMA_COUNT(flds), .check = chk, .doc = dc}

/* Field initialisers for the tables (S is the struct type the mapping binds into). */
#define SF_QTY(S, k, m, fl, d, dv, txt) \
	{.key = k, .type = ST_QTY, .offset = offsetof(S, m), .flags = (fl), .dim = d, .def = (dv), .doc = txt}
#define SF_QTYR(S, k, m, fl, d, dv, lo, hi, txt)                                                         \
	{.key = k, .type = ST_QTY, .offset = offsetof(S, m), .flags = (fl) | SF_RANGE, .dim = d, .def = (dv), \
	 .min = (lo), .max = (hi), .doc = txt}
#define SF_ARR(S, k, m, cnt, cap, fl, d, txt)                                                        \
	{.key = k, .type = ST_ARRAY, .offset = offsetof(S, m), .count_offset = offsetof(S, cnt), .size = (cap), \
	 .flags = (fl), .dim = d, .doc = txt}
#define SF_INT(S, k, m, fl, dv, lo, hi, txt)                                                           \
	{.key = k, .type = ST_INT, .offset = offsetof(S, m), .flags = (fl) | SF_RANGE, .def = (dv), .min = (lo), \
	 .max = (hi), .doc = txt}
#define SF_BOOL(S, k, m, dv, txt) {.key = k, .type = ST_BOOL, .offset = offsetof(S, m), .def = (dv), .doc = txt}
#define SF_ENUM(S, k, m, nm, dv, txt) \
	{.key = k, .type = ST_ENUM, .offset = offsetof(S, m), .names = nm, .def = (dv), .doc = txt}
#define SF_STR(S, k, m, fl, ds, txt) \
	{.key = k, .type = ST_STR, .offset = offsetof(S, m), .size = sizeof(((S *)0)->m), .flags = (fl), .defstr = ds, .doc = txt}
#define SF_PATH(S, k, m, fl, txt) \
	{.key = k, .type = ST_PATH, .offset = offsetof(S, m), .size = sizeof(((S *)0)->m), .flags = (fl), .doc = txt}
#define SF_LIST(S, k, m, cnt, cap, sb, txt)                                                                        \
	{.key = k, .type = ST_LIST, .offset = offsetof(S, m), .count_offset = offsetof(S, cnt), .size = (cap),             \
	 .stride = sizeof(((S *)0)->m[0]), .sub = &(sb), .doc = txt}
#define SF_MAP(S, k, m, sb, fl, txt) \
	{.key = k, .type = ST_MAP, .offset = offsetof(S, m), .sub = &(sb), .flags = (fl), .doc = txt}

#endif
