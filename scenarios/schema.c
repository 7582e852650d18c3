/*
 * schema.c - the binder, checker, path look-up, dump, Froude scaling and reference
 * writer behind the schema tables.
 *
 * Layer 6 (scenarios). Walks a schema and a ytree side by side. Every error names the
 * file, line and column of the offending text and the dotted path of the field. Nothing
 * is stored into the caller's struct that has not been validated field by field; the
 * loaders bind into a scratch copy and publish it only when everything passed. Given a
 * struct schema_errors, the binder goes on past an input error to the next key and
 * gathers every independent one (up to SCHEMA_MAX_ERRORS), like a compiler.
 * Must not print.
 */
#include "schema.h"

#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "suggest.h"

#define PATHLEN 256

static void *at(void *obj, size_t off)
{
	return (char *)obj + off;
}

static const void *cat(const void *obj, size_t off)
{
	return (const char *)obj + off;
}

static void join(char *out, const char *prefix, const char *key)
{
	if (prefix && prefix[0])
		snprintf(out, PATHLEN, "%s.%s", prefix, key);
	else
		snprintf(out, PATHLEN, "%s", key);
}

ab_status schema_fail(ab_error *err, const ynode *node, const char *prefix, const char *key,
                      const char *fmt, ...)
{
	char path[PATHLEN];
	join(path, prefix, key ? key : "");
	size_t n = strlen(path);
	if (n && path[n - 1] == '.')
		path[n - 1] = '\0';
	if (!err)
		return AB_EINPUT;
	ab_fail_at(err, AB_EINPUT, node ? node->file : NULL, node ? node->line : 0, node ? node->col : 0,
	           path, "%s", "");
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(err->msg, sizeof err->msg, fmt, ap);
	va_end(ap);
	return AB_EINPUT;
}

/* A quantity in SI with a familiar unit beside it for angles and speeds. */
static void fmt_qty(char *buf, size_t n, double v, units_dim d)
{
	char sym[48];
	units_dim_symbol(d, sym, sizeof sym);
	if (units_dim_eq(d, UNITS_NONE))
		snprintf(buf, n, "%.10g", v);
	else if (units_dim_eq(d, UNITS_ANGLE))
		snprintf(buf, n, "%.10g rad (%.6g deg)", v, v / AB_DEG);
	else if (units_dim_eq(d, UNITS_ANGRATE))
		snprintf(buf, n, "%.10g rad/s (%.6g deg/s)", v, v / AB_DEG);
	else if (units_dim_eq(d, UNITS_SPEED))
		snprintf(buf, n, "%.10g m/s (%.6g kn)", v, v / AB_KNOT);
	else if (units_dim_eq(d, UNITS_MASS))
		snprintf(buf, n, "%.10g kg (%.6g t)", v, v / 1000.0);
	else if (units_dim_eq(d, UNITS_FREQ))
		snprintf(buf, n, "%.10g 1/s (%.6g rpm)", v, v * 60.0);
	else if (units_dim_eq(d, UNITS_FREQRATE))
		snprintf(buf, n, "%.10g 1/s^2 (%.6g rpm/s)", v, v * 60.0);
	else
		snprintf(buf, n, "%.10g %s", v, sym);
}

bool schema_errors_add(struct schema_errors *all, const ab_error *e)
{
	if (!all)
		return false;
	if (all->n >= SCHEMA_MAX_ERRORS) {
		all->capped = 1;
		return false;
	}
	if (e)
		all->list[all->n] = *e;
	else
		ab_error_clear(&all->list[all->n]);
	all->n++;
	if (all->n < SCHEMA_MAX_ERRORS)
		return true;
	all->capped = 1;
	return false;
}

/* After a call that failed with st, whether binding goes on: only for an input error
 * while collecting and the list not full. The error in err is added unless the call
 * added its own (the count is no longer n0). */
static bool go_on(struct schema_errors *all, int n0, ab_status st, const ab_error *err)
{
	if (!all || st != AB_EINPUT)
		return false;
	if (all->n == n0)
		return schema_errors_add(all, err);
	return all->n < SCHEMA_MAX_ERRORS;
}

/* The i-th name of an enumeration, NULL past the last: its list, or its registry's. */
static const char *enum_name(const schema_field *f, size_t i)
{
	if (f->names) {
		for (size_t k = 0; k < i; k++)
			if (!f->names[k])
				return NULL;
		return f->names[i];
	}
	return f->name_at(i);
}

/* The schema obj is described by: s, or the variant of s that obj holds. */
static const schema *chosen(const schema *s, const void *obj)
{
	return s->variants ? s->variants->at(s->variants->of(obj)) : s;
}

/* ---- defaults --------------------------------------------------------------------- */

void schema_defaults(const schema *s, void *obj)
{
	if (s->variants) {
		s->variants->become(obj, s->variants->def);
		return;
	}
	if (s->base)
		schema_defaults(s->base, at(obj, s->base_offset));
	for (size_t i = 0; i < s->nfields; i++) {
		const schema_field *f = &s->fields[i];
		void *p = at(obj, f->offset);
		switch (f->type) {
		case ST_QTY:
			*(double *)p = (f->flags & (SF_NAN_DEFAULT | SF_REQUIRED)) ? (double)AB_NAN : f->def;
			break;
		case ST_INT:
		case ST_BOOL:
		case ST_ENUM: *(int *)p = (int)f->def; break;
		case ST_STR:
		case ST_PATH: ab_strlcpy(p, f->defstr ? f->defstr : "", f->size); break;
		case ST_MAP: schema_defaults(f->sub, p); break;
		case ST_ARRAY:
		case ST_DICT:
		case ST_LIST: *(size_t *)at(obj, f->count_offset) = 0; break;
		}
	}
}

/* ---- binding ------------------------------------------------------------------------ */

static const schema_field *find_field_in(const schema *s, void *obj, const char *key, void **objp, bool *in_base)
{
	for (size_t i = 0; i < s->nfields; i++) {
		if (strcmp(s->fields[i].key, key) == 0) {
			*objp = obj;
			return &s->fields[i];
		}
	}
	if (s->base) {
		*in_base = true;
		return find_field_in(s->base, obj ? at(obj, s->base_offset) : NULL, key, objp, in_base);
	}
	return NULL;
}

static const schema_field *find_field(const schema *s, void *obj, const char *key, void **objp)
{
	bool in_base = false;
	return find_field_in(s, obj, key, objp, &in_base);
}

static size_t collect_keys(const schema *s, const char **keys, size_t cap)
{
	size_t n = 0;
	for (size_t i = 0; i < s->nfields && n < cap; i++)
		keys[n++] = s->fields[i].key;
	if (s->base && n < cap)
		n += collect_keys(s->base, keys + n, cap - n);
	return n;
}

static ab_status unknown_key(const schema *s, const struct ypair *pr, const char *prefix, ab_error *err)
{
	const char *keys[128];
	size_t n = collect_keys(s, keys, 128);
	const char *best = suggest_closest(pr->key, keys, n);
	char path[PATHLEN];
	join(path, prefix, pr->key);
	/* the key's file is its value's: a key added by --set comes from the command line */
	ab_fail_at(err, AB_EINPUT, pr->value->file, pr->key_line, pr->key_col, path, "%s", "");
	if (best) {
		snprintf(err->msg, sizeof err->msg, "unknown key \"%s\" (did you mean \"%s\"?)", pr->key, best);
		return AB_EINPUT;
	}
	size_t k = (size_t)snprintf(err->msg, sizeof err->msg, "unknown key \"%s\"; expected one of:", pr->key);
	for (size_t i = 0; i < n && k < sizeof err->msg; i++)
		k += (size_t)snprintf(err->msg + k, sizeof err->msg - k, "%s %s", i ? "," : "", keys[i]);
	return AB_EINPUT;
}

static ab_status need_scalar(const ynode *v, const char *path, const char *what, ab_error *err)
{
	if (v->kind == YN_SCALAR && !ytree_is_null(v))
		return AB_OK;
	const char *got = v->kind == YN_MAP ? "a mapping" : v->kind == YN_SEQ ? "a list" : "nothing";
	return ab_fail_at(err, AB_EINPUT, v->file, v->line, v->col, path, "expected %s, got %s", what, got);
}

static ab_status check_range(const schema_field *f, double x, const ynode *v, const char *path, ab_error *err)
{
	char a[96], b[96], got[96];
	fmt_qty(got, sizeof got, x, f->dim);
	if ((f->flags & SF_POSITIVE) && !(x > 0))
		return ab_fail_at(err, AB_EINPUT, v->file, v->line, v->col, path, "must be positive, got %s (%s)",
		                  got, f->doc ? f->doc : f->key);
	if ((f->flags & SF_RANGE) && !(x >= f->min && x <= f->max)) {
		fmt_qty(a, sizeof a, f->min, f->dim);
		fmt_qty(b, sizeof b, f->max, f->dim);
		return ab_fail_at(err, AB_EINPUT, v->file, v->line, v->col, path,
		                  "must be between %s and %s, got %s", a, b, got);
	}
	return AB_OK;
}

static ab_status parse_qty(const schema_field *f, const ynode *v, const char *path, double factor,
                           bool bare, double *out, ab_error *err)
{
	char what[96];
	units_dim_describe(f->dim, what, sizeof what);
	ab_status s = need_scalar(v, path, what, err);
	if (s)
		return s;
	double x;
	if (bare) {
		if (!units_parse_number(v->text, &x))
			return ab_fail_at(err, AB_EINPUT, v->file, v->line, v->col, path,
			                  "expected a plain number (the unit is given once for the list), got \"%s\"",
			                  v->text);
		x *= factor;
		if (!isfinite(x))
			return ab_fail_at(err, AB_EINPUT, v->file, v->line, v->col, path, "value overflows");
	} else {
		ab_error e;
		if (units_parse(v->text, f->dim, &x, NULL, &e) != AB_OK)
			return ab_fail_at(err, AB_EINPUT, v->file, v->line, v->col, path, "%s", e.msg);
	}
	s = check_range(f, x, v, path, err);
	if (s == AB_OK)
		*out = x;
	return s;
}

static ab_status bind_array(const schema_field *f, void *obj, const ynode *v, const char *path, ab_error *err)
{
	const ynode *list = v;
	double factor = 1.0;
	bool bare = false;
	if (v->kind == YN_MAP) {
		const ynode *u = ytree_get(v, "unit"), *vals = ytree_get(v, "values");
		for (size_t i = 0; i < v->n; i++)
			if (strcmp(v->pairs[i].key, "unit") && strcmp(v->pairs[i].key, "values"))
				return ab_fail_at(err, AB_EINPUT, v->file, v->pairs[i].key_line, v->pairs[i].key_col, path,
				                  "unknown key \"%s\" in a list with a unit; expected unit and values",
				                  v->pairs[i].key);
		if (!u || !vals)
			return ab_fail_at(err, AB_EINPUT, v->file, v->line, v->col, path,
			                  "a list with a unit needs both \"unit\" and \"values\"");
		ab_status s = need_scalar(u, path, "a unit", err);
		if (s)
			return s;
		units_dim d;
		ab_error e;
		if (units_parse_unit(u->text, &factor, &d, &e) != AB_OK)
			return ab_fail_at(err, AB_EINPUT, u->file, u->line, u->col, path, "%s", e.msg);
		if (!units_dim_eq(d, f->dim)) {
			char want[96];
			units_dim_describe(f->dim, want, sizeof want);
			return ab_fail_at(err, AB_EINPUT, u->file, u->line, u->col, path, "expected %s, got unit \"%s\"",
			                  want, u->text);
		}
		list = vals;
		bare = true;
	}
	if (list->kind != YN_SEQ)
		return ab_fail_at(err, AB_EINPUT, list->file, list->line, list->col, path,
		                  "expected a list like [1, 2, 3]");
	if (list->n == 0)
		return ab_fail_at(err, AB_EINPUT, list->file, list->line, list->col, path, "the list is empty");
	if (list->n > f->size)
		return ab_fail_at(err, AB_EINPUT, list->file, list->line, list->col, path,
		                  "more than %zu entries (%zu given)", f->size, list->n);
	double *dst = at(obj, f->offset);
	for (size_t i = 0; i < list->n; i++) {
		char ipath[PATHLEN + 16];
		snprintf(ipath, sizeof ipath, "%s[%zu]", path, i);
		ab_status s = parse_qty(f, list->items[i], ipath, factor, bare, &dst[i], err);
		if (s)
			return s;
		if ((f->flags & SF_INCREASING) && i > 0 && !(dst[i] > dst[i - 1]))
			return ab_fail_at(err, AB_EINPUT, list->items[i]->file, list->items[i]->line,
			                  list->items[i]->col, ipath,
			                  "must increase along the list (%.6g after %.6g)", dst[i], dst[i - 1]);
	}
	*(size_t *)at(obj, f->count_offset) = list->n;
	return AB_OK;
}

static ab_status bind_enum(const schema_field *f, void *obj, const ynode *v, const char *path, ab_error *err)
{
	ab_status s = need_scalar(v, path, "a name", err);
	if (s)
		return s;
	const char *names[64];
	size_t n = 0;
	while (n < 64 && (names[n] = enum_name(f, n)))
		n++;
	for (size_t i = 0; i < n; i++) {
		if (strcmp(names[i], v->text) == 0) {
			*(int *)at(obj, f->offset) = (int)i;
			return AB_OK;
		}
	}
	const char *best = suggest_closest(v->text, names, n);
	char list[256];
	size_t k = 0;
	list[0] = '\0';
	for (size_t i = 0; i < n && k < sizeof list; i++)
		k += (size_t)snprintf(list + k, sizeof list - k, "%s%s", i ? ", " : "", names[i]);
	if (best)
		return ab_fail_at(err, AB_EINPUT, v->file, v->line, v->col, path,
		                  "unknown choice \"%s\" (did you mean \"%s\"?); expected one of: %s", v->text, best,
		                  list);
	return ab_fail_at(err, AB_EINPUT, v->file, v->line, v->col, path,
	                  "unknown choice \"%s\"; expected one of: %s", v->text, list);
}

bool schema_resolve_path(const ynode *v, char *buf, size_t n)
{
	const char *slash = strrchr(v->file, '/');
	int k;
	if (v->text[0] == '/' || !slash || strncmp(v->file, "--set", 5) == 0)
		k = snprintf(buf, n, "%s", v->text);
	else
		k = snprintf(buf, n, "%.*s/%s", (int)(slash - v->file), v->file, v->text);
	return k >= 0 && (size_t)k < n;
}

static ab_status bind_path(const schema_field *f, void *obj, const ynode *v, const char *path, ab_error *err)
{
	ab_status s = need_scalar(v, path, "a file name", err);
	if (s)
		return s;
	if (!schema_resolve_path(v, at(obj, f->offset), f->size))
		return ab_fail_at(err, AB_EINPUT, v->file, v->line, v->col, path, "the file name is too long");
	return AB_OK;
}

static ab_status bind_dict(const schema_field *f, void *obj, const ynode *v, const char *path, bool partial,
                           struct schema_errors *all, ab_error *err);
static ab_status bind_map(const schema *s, void *obj, const ynode *node, const char *prefix, bool partial,
                          struct schema_errors *all, ab_error *err);

/* A list of mappings: every entry from its defaults, bound whole (the list replaces
 * what was there: an override gives the whole list). */
static ab_status bind_list(const schema_field *f, void *obj, const ynode *v, const char *path,
                           struct schema_errors *all, ab_error *err)
{
	if (v->kind != YN_SEQ)
		return ab_fail_at(err, AB_EINPUT, v->file, v->line, v->col, path, "expected a list of %s entries like "
		                  "[{...}, {...}]", f->sub->name);
	if (v->n > f->size)
		return ab_fail_at(err, AB_EINPUT, v->file, v->line, v->col, path, "more than %zu entries (%zu given)",
		                  f->size, v->n);
	char *base = at(obj, f->offset);
	ab_status failed = AB_OK;
	for (size_t i = 0; i < v->n; i++) {
		char ipath[PATHLEN + 16];
		snprintf(ipath, sizeof ipath, "%s[%zu]", path, i);
		schema_defaults(f->sub, base + i * f->stride);
		int n0 = all ? all->n : 0;
		ab_status s = bind_map(f->sub, base + i * f->stride, v->items[i], ipath, false, all, err);
		if (s && !go_on(all, n0, s, err))
			return s;
		if (s)
			failed = s;
	}
	*(size_t *)at(obj, f->count_offset) = v->n;
	return failed;
}

static ab_status bind_field(const schema_field *f, void *obj, const ynode *v, const char *path, bool partial,
                            struct schema_errors *all, ab_error *err)
{
	void *p = at(obj, f->offset);
	ab_status s;
	double x;
	switch (f->type) {
	case ST_QTY:
		/* `none` takes back a value that may be absent (a failure's time, from --set) */
		if ((f->flags & SF_NAN_DEFAULT) && v->kind == YN_SCALAR && !strcmp(v->text, "none")) {
			*(double *)p = AB_NAN;
			return AB_OK;
		}
		s = parse_qty(f, v, path, 1.0, false, &x, err);
		if (s == AB_OK)
			*(double *)p = x;
		return s;
	case ST_INT:
		s = need_scalar(v, path, "a whole number", err);
		if (s)
			return s;
		if (!units_parse_number(v->text, &x) || x != floor(x) || fabs(x) > 1e9)
			return ab_fail_at(err, AB_EINPUT, v->file, v->line, v->col, path,
			                  "expected a whole number, got \"%s\"", v->text);
		if ((f->flags & SF_RANGE) && (x < f->min || x > f->max))
			return ab_fail_at(err, AB_EINPUT, v->file, v->line, v->col, path,
			                  "must be between %g and %g, got %g", f->min, f->max, x);
		*(int *)p = (int)x;
		return AB_OK;
	case ST_BOOL:
		s = need_scalar(v, path, "true or false", err);
		if (s)
			return s;
		if (!strcmp(v->text, "true") || !strcmp(v->text, "yes") || !strcmp(v->text, "on"))
			*(int *)p = 1;
		else if (!strcmp(v->text, "false") || !strcmp(v->text, "no") || !strcmp(v->text, "off"))
			*(int *)p = 0;
		else
			return ab_fail_at(err, AB_EINPUT, v->file, v->line, v->col, path,
			                  "expected true or false, got \"%s\"", v->text);
		return AB_OK;
	case ST_STR:
		s = need_scalar(v, path, "a text", err);
		if (s)
			return s;
		if (strlen(v->text) >= f->size)
			return ab_fail_at(err, AB_EINPUT, v->file, v->line, v->col, path,
			                  "longer than %zu characters", f->size - 1);
		ab_strlcpy(p, v->text, f->size);
		return AB_OK;
	case ST_PATH: return bind_path(f, obj, v, path, err);
	case ST_ENUM: return bind_enum(f, obj, v, path, err);
	case ST_MAP: return bind_map(f->sub, p, v, path, partial, all, err);
	case ST_ARRAY: return bind_array(f, obj, v, path, err);
	case ST_DICT: return bind_dict(f, obj, v, path, partial, all, err);
	case ST_LIST: return bind_list(f, obj, v, path, all, err);
	}
	return ab_fail(err, AB_EUSAGE, "bad schema field type");
}

static bool valid_name(const char *s)
{
	if (!s[0] || strlen(s) >= SCHEMA_KEYLEN)
		return false;
	for (const char *c = s; *c; c++)
		if (!isalnum((unsigned char)*c) && *c != '_' && *c != '-')
			return false;
	return true;
}

static ab_status bind_dict(const schema_field *f, void *obj, const ynode *v, const char *path, bool partial,
                           struct schema_errors *all, ab_error *err)
{
	if (v->kind != YN_MAP)
		return ab_fail_at(err, AB_EINPUT, v->file, v->line, v->col, path,
		                  "expected a mapping of names to entries");
	size_t *count = at(obj, f->count_offset);
	char *base = at(obj, f->offset);
	ab_status failed = AB_OK;
	for (size_t i = 0; i < v->n; i++) {
		const struct ypair *pr = &v->pairs[i];
		char epath[PATHLEN];
		join(epath, path, pr->key);
		int n0 = all ? all->n : 0;
		if (!valid_name(pr->key)) {
			failed = ab_fail_at(err, AB_EINPUT, pr->value->file, pr->key_line, pr->key_col, epath,
			                    "a name must be 1 to %d letters, digits, '_' or '-'", SCHEMA_KEYLEN - 1);
			if (!go_on(all, n0, failed, err))
				return failed;
			continue;
		}
		char *entry = NULL;
		for (size_t k = 0; k < *count; k++)
			if (strcmp(base + k * f->stride, pr->key) == 0)
				entry = base + k * f->stride;
		if (!entry) {
			if (*count >= f->size)
				return ab_fail_at(err, AB_EINPUT, pr->value->file, pr->key_line, pr->key_col, epath,
				                  "at most %zu entries are allowed here", f->size);
			entry = base + (*count) * f->stride;
			schema_defaults(f->sub, entry);
			ab_strlcpy(entry, pr->key, SCHEMA_KEYLEN);
			(*count)++;
		}
		ab_status s = bind_map(f->sub, entry, pr->value, epath, partial, all, err);
		if (s && !go_on(all, n0, s, err))
			return s;
		if (s)
			failed = s;
	}
	if (failed)
		return failed;
	if (*count == 0 && !partial)
		return ab_fail_at(err, AB_EINPUT, v->file, v->line, v->col, path, "no entries");
	return AB_OK;
}

/* Every required key map lacks (each noted when collecting). */
static ab_status check_required(const schema *s, const ynode *map, const char *prefix, struct schema_errors *all,
                                ab_error *err)
{
	ab_status failed = AB_OK;
	for (size_t i = 0; i < s->nfields; i++) {
		const schema_field *f = &s->fields[i];
		if (!(f->flags & SF_REQUIRED) || ytree_get(map, f->key))
			continue;
		char path[PATHLEN], what[96] = "";
		join(path, prefix, f->key);
		if (f->type == ST_QTY || f->type == ST_ARRAY)
			units_dim_describe(f->dim, what, sizeof what);
		int n0 = all ? all->n : 0;
		failed = ab_fail_at(err, AB_EINPUT, map->file, map->line, map->col, path,
		                    "missing required key \"%s\"%s%s%s%s%s", f->key, what[0] ? " (" : "", what,
		                    f->doc ? ": " : "", f->doc ? f->doc : "", what[0] ? ")" : "");
		if (!go_on(all, n0, failed, err))
			return failed;
	}
	if (s->base && !s->base_preloaded) {
		int n0 = all ? all->n : 0;
		ab_status st = check_required(s->base, map, prefix, all, err);
		if (st && (!all || all->n == n0))
			return st; /* stopped (not collecting, or the list is full) */
		if (st)
			failed = st;
	}
	return failed;
}

/* The variant of s that node asks for (its `key`, or the one obj holds when absent); obj
 * becomes it unless it already is and the binding is partial. */
static const schema *choose(const schema *s, void *obj, const ynode *node, const char *prefix, bool partial,
                            ab_error *err)
{
	const struct schema_variants *v = s->variants;
	const ynode *k = ytree_get(node, v->key);
	size_t now = v->of(obj), want = now;
	if (k) {
		char path[PATHLEN];
		join(path, prefix, v->key);
		if (need_scalar(k, path, "a name", err))
			return NULL;
		const char *names[64];
		size_t n = 0;
		for (const schema *x; n < 64 && (x = v->at(n)); n++)
			names[n] = x->name;
		for (want = 0; want < n && strcmp(names[want], k->text) != 0; want++)
			;
		if (want == n) {
			const char *best = suggest_closest(k->text, names, n);
			char list[512];
			size_t m = 0;
			list[0] = '\0';
			for (size_t i = 0; i < n && m < sizeof list; i++)
				m += (size_t)snprintf(list + m, sizeof list - m, "%s%s", i ? ", " : "", names[i]);
			ab_fail_at(err, AB_EINPUT, k->file, k->line, k->col, path, "unknown %s \"%s\"%s%s%s; expected one of: %s",
			           v->key, k->text, best ? " (did you mean \"" : "", best ? best : "", best ? "\"?)" : "", list);
			return NULL;
		}
	}
	if (want != now || !partial)
		v->become(obj, want);
	return v->at(want);
}

/* Binds one mapping; with all, every independent error below it is added to all and
 * the status is AB_EINPUT when any was (err then holds the last). */
static ab_status bind_map(const schema *s, void *obj, const ynode *node, const char *prefix, bool partial,
                          struct schema_errors *all, ab_error *err)
{
	if (s->variants && node->kind == YN_MAP && !(s = choose(s, obj, node, prefix, partial, err)))
		return AB_EINPUT;
	if (node->kind != YN_MAP) {
		const char *got = ytree_is_null(node) ? "nothing" : node->kind == YN_SEQ ? "a list" : "a single value";
		return ab_fail_at(err, AB_EINPUT, node->file, node->line, node->col, prefix,
		                  "expected a mapping of keys (%s), got %s", s->name, got);
	}
	if (s->prepare) {
		ab_status st = s->prepare(obj, node, prefix, err);
		if (st)
			return st;
	}
	ab_status failed = AB_OK;
	for (size_t i = 0; i < node->n; i++) {
		const struct ypair *pr = &node->pairs[i];
		void *objp;
		bool in_base = false;
		const schema_field *f = find_field_in(s, obj, pr->key, &objp, &in_base);
		int n0 = all ? all->n : 0;
		ab_status st;
		if (!f) {
			st = unknown_key(s, pr, prefix, err);
		} else {
			char path[PATHLEN];
			join(path, prefix, pr->key);
			st = bind_field(f, objp, pr->value, path, partial || (in_base && s->base_preloaded), all, err);
		}
		if (st && !go_on(all, n0, st, err))
			return st;
		if (st)
			failed = st;
	}
	if (partial)
		return failed;
	ab_status st = check_required(s, node, prefix, all, err);
	return st ? st : failed;
}

ab_status schema_bind(const schema *s, void *obj, const ynode *node, const char *prefix, bool partial,
                      ab_error *err)
{
	return bind_map(s, obj, node, prefix, partial, NULL, err);
}

ab_status schema_bind_all(const schema *s, void *obj, const ynode *node, const char *prefix, bool partial,
                          struct schema_errors *all, ab_error *err)
{
	int n0 = all ? all->n : 0;
	ab_status st = bind_map(s, obj, node, prefix, partial, all, err);
	if (st && all && all->n == n0)
		(void)schema_errors_add(all, err); /* stopped before noting it (the list was full, or not an input error) */
	if (st && all && all->n > 0 && err && err->status == AB_EINPUT && st == AB_EINPUT)
		*err = all->list[0];
	return st;
}

/* ---- checks ------------------------------------------------------------------------- */

ab_status schema_check(const schema *s, void *obj, const ynode *node, const char *prefix, ab_error *err)
{
	s = chosen(s, obj);
	if (s->base) {
		ab_status st = schema_check(s->base, at(obj, s->base_offset), node, prefix, err);
		if (st)
			return st;
	}
	for (size_t i = 0; i < s->nfields; i++) {
		const schema_field *f = &s->fields[i];
		char path[PATHLEN];
		join(path, prefix, f->key);
		const ynode *child = node ? ytree_get(node, f->key) : NULL;
		ab_status st = AB_OK;
		if (f->type == ST_MAP) {
			st = schema_check(f->sub, at(obj, f->offset), child, path, err);
		} else if (f->type == ST_DICT) {
			size_t n = *(size_t *)at(obj, f->count_offset);
			for (size_t k = 0; k < n && st == AB_OK; k++) {
				char *entry = (char *)at(obj, f->offset) + k * f->stride;
				char epath[PATHLEN];
				join(epath, path, entry);
				st = schema_check(f->sub, entry, child ? ytree_get(child, entry) : NULL, epath, err);
			}
		} else if (f->type == ST_LIST) {
			size_t n = *(size_t *)at(obj, f->count_offset);
			for (size_t k = 0; k < n && st == AB_OK; k++) {
				char epath[PATHLEN + 16];
				snprintf(epath, sizeof epath, "%s[%zu]", path, k);
				const ynode *item = child && child->kind == YN_SEQ && k < child->n ? child->items[k] : NULL;
				st = schema_check(f->sub, (char *)at(obj, f->offset) + k * f->stride, item, epath, err);
			}
		}
		if (st)
			return st;
	}
	return s->check ? s->check(obj, node, prefix, err) : AB_OK;
}

/* ---- look-up ------------------------------------------------------------------------ */

ab_status schema_lookup(const schema *s, void *obj, const char *path, const schema_field **fout, void **vout,
                        ab_error *err)
{
	const char *p = path;
	const schema *cur = chosen(s, obj);
	void *o = obj;
	while (*p) {
		char key[128];
		size_t k = 0;
		while (*p && *p != '.' && *p != '[' && k + 1 < sizeof key)
			key[k++] = *p++;
		key[k] = '\0';
		long idx = -1;
		if (*p == '[') {
			char *end;
			idx = strtol(p + 1, &end, 10);
			if (end == p + 1 || *end != ']' || idx < 0)
				return ab_fail(err, AB_EUSAGE, "bad index in path \"%s\"", path);
			p = end + 1;
		}
		if (*p == '.')
			p++;
		void *objp;
		const schema_field *f = find_field(cur, o, key, &objp);
		if (!f) {
			const char *keys[128];
			size_t n = collect_keys(cur, keys, 128);
			const char *best = suggest_closest(key, keys, n);
			if (best)
				return ab_fail(err, AB_EUSAGE, "no field \"%s\" in path \"%s\" (did you mean \"%s\"?)", key,
				               path, best);
			return ab_fail(err, AB_EUSAGE, "no field \"%s\" in path \"%s\"", key, path);
		}
		if (f->type == ST_MAP && *p) {
			o = at(objp, f->offset);
			cur = chosen(f->sub, o);
			continue;
		}
		if (f->type == ST_LIST && *p) {
			size_t n = *(size_t *)at(objp, f->count_offset);
			if (idx < 0)
				return ab_fail(err, AB_EUSAGE, "path \"%s\": \"%s\" is a list; name an entry as %s[0]", path, key,
				               key);
			if ((size_t)idx >= n)
				return ab_fail(err, AB_EUSAGE, "path \"%s\": index %ld out of range (%zu entries)", path, idx, n);
			o = (char *)at(objp, f->offset) + (size_t)idx * f->stride;
			cur = f->sub;
			continue;
		}
		if (f->type == ST_DICT && *p) {
			char name[SCHEMA_KEYLEN];
			size_t j = 0;
			while (*p && *p != '.' && j + 1 < sizeof name)
				name[j++] = *p++;
			name[j] = '\0';
			if (*p == '.')
				p++;
			size_t n = *(size_t *)at(objp, f->count_offset);
			char *base = at(objp, f->offset), *entry = NULL;
			const char *names[16];
			for (size_t e = 0; e < n; e++) {
				if (e < 16)
					names[e] = base + e * f->stride;
				if (strcmp(base + e * f->stride, name) == 0)
					entry = base + e * f->stride;
			}
			if (!entry) {
				const char *best = suggest_closest(name, names, n < 16 ? n : 16);
				return ab_fail(err, AB_EUSAGE, "no entry \"%s\" under \"%s\" in path \"%s\"%s%s%s", name, key,
				               path, best ? " (did you mean \"" : "", best ? best : "", best ? "\"?)" : "");
			}
			cur = chosen(f->sub, entry);
			o = entry;
			if (!*p)
				return ab_fail(err, AB_EUSAGE, "path \"%s\" names a whole entry, not a value", path);
			continue;
		}
		if (*p)
			return ab_fail(err, AB_EUSAGE, "path \"%s\": \"%s\" is a value, it has no fields", path, key);
		if (f->type == ST_ARRAY && idx >= 0) {
			size_t n = *(size_t *)at(objp, f->count_offset);
			if ((size_t)idx >= n)
				return ab_fail(err, AB_EUSAGE, "path \"%s\": index %ld out of range (%zu entries)", path, idx,
				               n);
			*fout = f;
			*vout = (double *)at(objp, f->offset) + idx;
			return AB_OK;
		}
		if (f->type == ST_MAP || f->type == ST_DICT || f->type == ST_LIST)
			return ab_fail(err, AB_EUSAGE, "path \"%s\" names a group of fields, not a value", path);
		*fout = f;
		*vout = at(objp, f->offset);
		return AB_OK;
	}
	return ab_fail(err, AB_EUSAGE, "empty path");
}

/* ---- visiting, scaling, documenting ------------------------------------------------ */

static void visit_field(const schema_field *f, const void *obj, const char *path, schema_visit_fn fn,
                        void *ctx)
{
	char text[4096];
	const void *p = cat(obj, f->offset);
	switch (f->type) {
	case ST_QTY: {
		double v = *(const double *)p;
		if (isnan(v))
			snprintf(text, sizeof text, "(not set)");
		else
			fmt_qty(text, sizeof text, v, f->dim);
		break;
	}
	case ST_INT: snprintf(text, sizeof text, "%d", *(const int *)p); break;
	case ST_BOOL: snprintf(text, sizeof text, "%s", *(const int *)p ? "true" : "false"); break;
	case ST_STR:
	case ST_PATH: snprintf(text, sizeof text, "%s", (const char *)p); break;
	case ST_ENUM: {
		const char *name = enum_name(f, (size_t)*(const int *)p);
		snprintf(text, sizeof text, "%s", name ? name : "?");
		break;
	}
	case ST_ARRAY: {
		size_t n = *(const size_t *)cat(obj, f->count_offset);
		if (n == 0) {
			snprintf(text, sizeof text, "(none)");
			break;
		}
		size_t k = (size_t)snprintf(text, sizeof text, "[");
		for (size_t i = 0; i < n && k + 32 < sizeof text; i++)
			k += (size_t)snprintf(text + k, sizeof text - k, "%s%.8g", i ? ", " : "", ((const double *)p)[i]);
		char sym[48];
		units_dim_symbol(f->dim, sym, sizeof sym);
		snprintf(text + k, sizeof text - k, "] %s", units_dim_eq(f->dim, UNITS_NONE) ? "" : sym);
		break;
	}
	case ST_MAP:
	case ST_DICT:
	case ST_LIST: return;
	}
	fn(ctx, path, f, text);
}

void schema_visit(const schema *s, const void *obj, const char *prefix, schema_visit_fn fn, void *ctx)
{
	s = chosen(s, obj);
	for (size_t i = 0; i < s->nfields; i++) {
		const schema_field *f = &s->fields[i];
		char path[PATHLEN];
		join(path, prefix, f->key);
		if (f->type == ST_MAP) {
			schema_visit(f->sub, cat(obj, f->offset), path, fn, ctx);
		} else if (f->type == ST_DICT) {
			size_t n = *(const size_t *)cat(obj, f->count_offset);
			for (size_t k = 0; k < n; k++) {
				const char *entry = (const char *)cat(obj, f->offset) + k * f->stride;
				char epath[PATHLEN];
				join(epath, path, entry);
				schema_visit(f->sub, entry, epath, fn, ctx);
			}
		} else if (f->type == ST_LIST) {
			size_t n = *(const size_t *)cat(obj, f->count_offset);
			for (size_t k = 0; k < n; k++) {
				char epath[PATHLEN + 16];
				snprintf(epath, sizeof epath, "%s[%zu]", path, k);
				schema_visit(f->sub, (const char *)cat(obj, f->offset) + k * f->stride, epath, fn, ctx);
			}
		} else if (!(f->flags & SF_ALIAS)) {
			visit_field(f, obj, path, fn, ctx);
		}
	}
	if (s->base)
		schema_visit(s->base, cat(obj, s->base_offset), prefix, fn, ctx);
}

void schema_froude_scale(const schema *s, void *obj, double lambda)
{
	s = chosen(s, obj);
	if (s->base)
		schema_froude_scale(s->base, at(obj, s->base_offset), lambda);
	for (size_t i = 0; i < s->nfields; i++) {
		const schema_field *f = &s->fields[i];
		if (f->type == ST_MAP) {
			schema_froude_scale(f->sub, at(obj, f->offset), lambda);
			continue;
		}
		if (f->type == ST_DICT || f->type == ST_LIST) {
			size_t n = *(size_t *)at(obj, f->count_offset);
			for (size_t k = 0; k < n; k++)
				schema_froude_scale(f->sub, (char *)at(obj, f->offset) + k * f->stride, lambda);
			continue;
		}
		if ((f->type != ST_QTY && f->type != ST_ARRAY) || (f->flags & (SF_NOSCALE | SF_ALIAS)))
			continue;
		double e = f->dim.m + 3.0 * f->dim.kg + 0.5 * f->dim.s;
		if (e == 0.0)
			continue;
		double k = pow(lambda, e);
		double *v = at(obj, f->offset);
		size_t n = f->type == ST_QTY ? 1 : *(size_t *)at(obj, f->count_offset);
		for (size_t j = 0; j < n; j++)
			v[j] *= k;
	}
}

static const char *type_name(const schema_field *f, char *buf, size_t n)
{
	char sym[48];
	switch (f->type) {
	case ST_QTY:
		units_dim_describe(f->dim, buf, n);
		return buf;
	case ST_ARRAY:
		units_dim_symbol(f->dim, sym, sizeof sym);
		snprintf(buf, n, "list (%s), at most %zu", sym, f->size);
		return buf;
	case ST_INT: return "whole number";
	case ST_BOOL: return "true/false";
	case ST_STR: return "text";
	case ST_PATH: return "file name (relative to this file)";
	case ST_MAP: return "mapping";
	case ST_DICT: return "mapping of named entries";
	case ST_LIST:
		snprintf(buf, n, "list of mappings, at most %zu", f->size);
		return buf;
	case ST_ENUM: {
		size_t k = 0;
		const char *name;
		for (size_t i = 0; (name = enum_name(f, i)) && k < n; i++)
			k += (size_t)snprintf(buf + k, n - k, "%s%s", i ? " \\| " : "one of: ", name);
		return buf;
	}
	}
	return "?";
}

static void doc_default(const schema_field *f, char *buf, size_t n)
{
	if (f->flags & SF_REQUIRED)
		snprintf(buf, n, "**required**");
	else if (f->flags & SF_NAN_DEFAULT) /* derived, or required with another key: the doc says which */
		snprintf(buf, n, "not set");
	else if (f->type == ST_QTY)
		fmt_qty(buf, n, f->def, f->dim);
	else if (f->type == ST_INT)
		snprintf(buf, n, "%d", (int)f->def);
	else if (f->type == ST_BOOL)
		snprintf(buf, n, "%s", f->def != 0 ? "true" : "false");
	else if (f->type == ST_ENUM)
		snprintf(buf, n, "%s", enum_name(f, (size_t)f->def));
	else if ((f->type == ST_STR || f->type == ST_PATH) && f->defstr && f->defstr[0])
		snprintf(buf, n, "%s", f->defstr);
	else
		snprintf(buf, n, "—");
}

static void doc_rows(const schema *s, const char *prefix, schema_line_fn fn, void *ctx, const schema_field **subs,
                     size_t *nsub)
{
	for (size_t i = 0; i < s->nfields; i++) {
		const schema_field *f = &s->fields[i];
		char path[PATHLEN], ty[256], def[128], line[1024];
		join(path, prefix, f->key);
		if ((f->type == ST_MAP || f->type == ST_DICT || f->type == ST_LIST) && *nsub < 32)
			subs[(*nsub)++] = f;
		doc_default(f, def, sizeof def);
		char range[128] = "";
		if (f->flags & SF_RANGE) {
			char a[64], b[64];
			if (f->type == ST_INT) {
				snprintf(a, sizeof a, "%g", f->min);
				snprintf(b, sizeof b, "%g", f->max);
			} else {
				fmt_qty(a, sizeof a, f->min, f->dim);
				fmt_qty(b, sizeof b, f->max, f->dim);
			}
			snprintf(range, sizeof range, "; from %s to %s", a, b);
		} else if (f->flags & SF_POSITIVE) {
			snprintf(range, sizeof range, "; positive");
		}
		snprintf(line, sizeof line, "| `%s` | %s | %s | %s%s |", path, type_name(f, ty, sizeof ty), def,
		         f->doc ? f->doc : "", range);
		fn(ctx, line);
	}
	if (s->base)
		doc_rows(s->base, prefix, fn, ctx, subs, nsub);
}

static void doc_one(const schema *s, const char *prefix, const char *heading, schema_line_fn fn, void *ctx);

void schema_doc(const schema *s, const char *prefix, schema_line_fn fn, void *ctx)
{
	if (!s->variants) {
		doc_one(s, prefix, NULL, fn, ctx);
		return;
	}
	/* one table per variant, the shared keys repeated in each (each table is whole) */
	if (s->doc) {
		fn(ctx, s->doc);
		fn(ctx, "");
	}
	const schema *x;
	for (size_t i = 0; (x = s->variants->at(i)); i++) {
		char heading[PATHLEN + 64];
		snprintf(heading, sizeof heading, "#### `%s` with `%s: %s`", prefix, s->variants->key, x->name);
		doc_one(x, prefix, heading, fn, ctx);
	}
}

static void doc_one(const schema *s, const char *prefix, const char *heading, schema_line_fn fn, void *ctx)
{
	char line[PATHLEN + 128];
	if (heading)
		snprintf(line, sizeof line, "%s", heading);
	else
		snprintf(line, sizeof line, "#### `%s` (%s)", prefix && prefix[0] ? prefix : "top level", s->name);
	fn(ctx, line);
	fn(ctx, "");
	if (s->doc) {
		fn(ctx, s->doc);
		fn(ctx, "");
	}
	fn(ctx, "| key | type | default | meaning |");
	fn(ctx, "|---|---|---|---|");
	const schema_field *subs[32];
	size_t nsub = 0;
	doc_rows(s, "", fn, ctx, subs, &nsub);
	fn(ctx, "");
	for (size_t i = 0; i < nsub; i++) {
		char key[PATHLEN], path[PATHLEN];
		ab_strlcpy(key, subs[i]->key, sizeof key);
		if (subs[i]->type == ST_DICT)
			snprintf(key, sizeof key, "%s.<name>", subs[i]->key);
		if (subs[i]->type == ST_LIST)
			snprintf(key, sizeof key, "%s[i]", subs[i]->key);
		join(path, prefix, key);
		if (subs[i]->sub->base && subs[i]->sub->base_preloaded) {
			/* entries that extend another schema: their own keys, then a pointer */
			schema_doc(&(const schema){.name = subs[i]->sub->name, .fields = subs[i]->sub->fields,
			                           .nfields = subs[i]->sub->nfields, .doc = subs[i]->sub->doc},
			           path, fn, ctx);
			fn(ctx, "Every key of a ship file may also be written here; it overrides the ship file.");
			fn(ctx, "");
		} else {
			schema_doc(subs[i]->sub, path, fn, ctx);
		}
	}
}
