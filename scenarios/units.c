/*
 * units.c - the unit table and the parser of "number [unit expression]".
 *
 * Layer 6 (scenarios). A small table-driven parser rather than UDUNITS-2: UDUNITS reads
 * "nmi" as a nano-mile and knows neither "kn" nor "deg", which are the units ship data
 * is written in (README, "Why our own unit parser"). Grammar of a unit expression:
 *   expr   := factor { ('*' | '.' | ' ' | '/') factor }      ('/' inverts the next factor)
 *   factor := symbol [ '^' [ '-' ] digit ] | '1'              ('1' only as "1/...")
 * Must not print or allocate.
 */
#include "units.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "suggest.h"

struct unit {
	const char *sym;   /* symbol as written */
	double factor;     /* [SI per unit] */
	units_dim dim;     /* dimension */
};

/* Exact factors: international foot (1959), nautical mile 1852 m, knot 1852/3600 m/s.
 * Every unit is a pure factor, none has an offset (no temperature): zero is zero in every
 * unit, which is why units_parse takes a bare 0 for any dimension. */
static const struct unit unit_table[] = {
	{"m", 1.0, UNITS_D_LENGTH},         {"km", 1000.0, UNITS_D_LENGTH},
	{"cm", 0.01, UNITS_D_LENGTH},       {"mm", 0.001, UNITS_D_LENGTH},
	{"ft", 0.3048, UNITS_D_LENGTH},     {"yd", 0.9144, UNITS_D_LENGTH},
	{"in", 0.0254, UNITS_D_LENGTH},     {"nmi", 1852.0, UNITS_D_LENGTH},
	{"kg", 1.0, UNITS_D_MASS},          {"t", 1000.0, UNITS_D_MASS},
	{"LT", 1016.0469088, UNITS_D_MASS}, /* the long ton, 2240 lb of 0.45359237 kg (exact) */
	{"g", 0.001, UNITS_D_MASS},         {"s", 1.0, UNITS_D_TIME},
	{"ms", 0.001, UNITS_D_TIME},        {"min", 60.0, UNITS_D_TIME},
	{"h", 3600.0, UNITS_D_TIME},        {"rad", 1.0, UNITS_D_ANGLE},
	{"deg", AB_DEG, UNITS_D_ANGLE},     {"\xc2\xb0", AB_DEG, UNITS_D_ANGLE},
	{"kn", AB_KNOT, UNITS_D_SPEED},     {"kt", AB_KNOT, UNITS_D_SPEED},
	{"knot", AB_KNOT, UNITS_D_SPEED},   {"knots", AB_KNOT, UNITS_D_SPEED},
	{"N", 1.0, UNITS_D_FORCE},          {"kN", 1e3, UNITS_D_FORCE},
	{"MN", 1e6, UNITS_D_FORCE},         {"W", 1.0, UNITS_D_POWER},
	{"kW", 1e3, UNITS_D_POWER},         {"MW", 1e6, UNITS_D_POWER},
	{"Pa", 1.0, {-1, 1, -2, 0}},      {"kPa", 1e3, {-1, 1, -2, 0}},
	{"J", 1.0, UNITS_D_MOMENT},         {"kJ", 1e3, UNITS_D_MOMENT},
	{"Hz", 1.0, UNITS_D_FREQ},          {"rps", 1.0, UNITS_D_FREQ},
	{"rpm", 1.0 / 60.0, UNITS_D_FREQ},  {"%", 0.01, UNITS_D_NONE},
};

/* Symbols refused on purpose, with the reason shown to the user. */
static const struct {
	const char *sym;
	const char *why;
} unit_refused[] = {
	{"nm", "\"nm\" is the nanometre; write nmi for the nautical mile"},
	{"NM", "\"NM\" is ambiguous; write nmi for the nautical mile"},
	{"hp", "\"hp\" is ambiguous (metric or mechanical horsepower); write kW"},
	{"kts", "write kn (or kt) for knots"},
	{"sec", "write s for seconds"},
	{"degs", "write deg for degrees"},
	{"degree", "write deg for degrees"},
	{"degrees", "write deg for degrees"},
};

#define NUNITS (sizeof unit_table / sizeof unit_table[0])

bool units_dim_eq(units_dim a, units_dim b)
{
	return a.m == b.m && a.kg == b.kg && a.s == b.s && a.rad == b.rad;
}

static units_dim dim_add(units_dim a, units_dim b, int sign)
{
	units_dim r = {(signed char)(a.m + sign * b.m), (signed char)(a.kg + sign * b.kg),
	               (signed char)(a.s + sign * b.s), (signed char)(a.rad + sign * b.rad)};
	return r;
}

static units_dim dim_scale(units_dim a, int p)
{
	units_dim r = {(signed char)(a.m * p), (signed char)(a.kg * p), (signed char)(a.s * p),
	               (signed char)(a.rad * p)};
	return r;
}

static const struct {
	units_dim d;
	const char *name;
	const char *examples;
} dim_names[] = {
	{UNITS_D_NONE, "a number", "a plain number, or %"},
	{UNITS_D_LENGTH, "a length", "m, km, ft, yd or nmi"},
	{UNITS_D_AREA, "an area", "m^2 or ft^2"},
	{UNITS_D_VOLUME, "a volume", "m^3"},
	{UNITS_D_MASS, "a mass", "kg or t"},
	{UNITS_D_TIME, "a time", "s, min or h"},
	{UNITS_D_SPEED, "a speed", "m/s, kn or km/h"},
	{UNITS_D_ACCEL, "an acceleration", "m/s^2"},
	{UNITS_D_ANGLE, "an angle", "deg or rad"},
	{UNITS_D_ANGRATE, "an angular rate", "deg/s or rad/s"},
	{UNITS_D_FREQ, "a rate of revolution or frequency", "rpm, rps, Hz or 1/s"},
	{UNITS_D_FREQRATE, "a rate of change of revolutions", "rpm/s or 1/s^2"},
	{UNITS_D_DENSITY, "a density", "kg/m^3 or t/m^3"},
	{UNITS_D_FORCE, "a force", "N, kN or MN"},
	{UNITS_D_MOMENT, "a moment", "N*m or kN*m"},
	{UNITS_D_POWER, "a power", "W, kW or MW"},
	{UNITS_D_INERTIA, "a mass moment of inertia", "kg*m^2 or t*m^2"},
	{UNITS_D_KINVISC, "a kinematic viscosity", "m^2/s"},
};

char *units_dim_symbol(units_dim d, char *buf, size_t n)
{
	static const char *const base[4] = {"m", "kg", "s", "rad"};
	int ex[4] = {d.m, d.kg, d.s, d.rad};
	size_t k = 0;
	buf[0] = '\0';
	for (int pass = 0; pass < 2; pass++) {
		bool first = true;
		for (int i = 0; i < 4 && k + 12 < n; i++) {
			int e = pass == 0 ? ex[i] : -ex[i];
			if (e <= 0)
				continue;
			if (pass == 1 && first)
				buf[k++] = '/';
			else if (!first || (pass == 0 && k > 0))
				buf[k++] = '*';
			first = false;
			size_t len = strlen(base[i]);
			memcpy(buf + k, base[i], len);
			k += len;
			if (e > 1) {
				buf[k++] = '^';
				buf[k++] = (char)('0' + (e % 10));
			}
			buf[k] = '\0';
		}
		if (pass == 0 && k == 0 && k + 2 < n) {
			buf[k++] = '1';
			buf[k] = '\0';
		}
	}
	return buf;
}

char *units_dim_describe(units_dim d, char *buf, size_t n)
{
	char sym[48];
	units_dim_symbol(d, sym, sizeof sym);
	for (size_t i = 0; i < sizeof dim_names / sizeof dim_names[0]; i++) {
		if (units_dim_eq(dim_names[i].d, d)) {
			if (units_dim_eq(d, UNITS_NONE))
				ab_strlcpy(buf, "a plain number", n);
			else {
				size_t a = strlen(dim_names[i].name);
				ab_strlcpy(buf, dim_names[i].name, n);
				if (a + 4 < n) {
					ab_strlcpy(buf + a, " (", n - a);
					ab_strlcpy(buf + a + 2, sym, n - a - 2);
					size_t b = strlen(buf);
					ab_strlcpy(buf + b, ")", n - b);
				}
			}
			return buf;
		}
	}
	ab_strlcpy(buf, "a quantity in ", n);
	size_t a = strlen(buf);
	ab_strlcpy(buf + a, sym, n - a);
	return buf;
}

char *units_dim_examples(units_dim d, char *buf, size_t n)
{
	for (size_t i = 0; i < sizeof dim_names / sizeof dim_names[0]; i++)
		if (units_dim_eq(dim_names[i].d, d))
			return ab_strlcpy(buf, dim_names[i].examples, n);
	return units_dim_symbol(d, buf, n);
}

/* Decimal number: [+-] digits [. digits] [(e|E) [+-] digits], or [+-] . digits [...]. */
static size_t scan_number(const char *s)
{
	size_t i = 0, digits = 0;
	if (s[i] == '+' || s[i] == '-')
		i++;
	while (isdigit((unsigned char)s[i])) {
		i++;
		digits++;
	}
	if (s[i] == '.') {
		i++;
		while (isdigit((unsigned char)s[i])) {
			i++;
			digits++;
		}
	}
	if (digits == 0)
		return 0;
	if (s[i] == 'e' || s[i] == 'E') {
		size_t j = i + 1;
		if (s[j] == '+' || s[j] == '-')
			j++;
		if (isdigit((unsigned char)s[j])) {
			while (isdigit((unsigned char)s[j]))
				j++;
			i = j;
		}
	}
	return i;
}

static bool parse_decimal(const char *s, size_t len, double *v, bool *range_error)
{
	char buf[128];
	*range_error = false;
	if (len == 0 || len >= sizeof buf)
		return false;
	memcpy(buf, s, len);
	buf[len] = '\0';
	errno = 0;
	char *end = NULL;
	double x = strtod(buf, &end);
	if (end != buf + len)
		return false;
	if (errno == ERANGE || !isfinite(x)) {
		/* Underflow to zero of a non-zero literal is refused too: it is not what was
		 * written. */
		*range_error = true;
		return false;
	}
	*v = x;
	return true;
}

bool units_parse_number(const char *text, double *v)
{
	while (isspace((unsigned char)*text))
		text++;
	size_t len = scan_number(text);
	if (len == 0)
		return false;
	size_t end = len;
	while (isspace((unsigned char)text[end]))
		end++;
	if (text[end] != '\0')
		return false;
	bool rng;
	return parse_decimal(text, len, v, &rng);
}

static const struct unit *find_unit(const char *sym, size_t len)
{
	for (size_t i = 0; i < NUNITS; i++)
		if (strlen(unit_table[i].sym) == len && memcmp(unit_table[i].sym, sym, len) == 0)
			return &unit_table[i];
	return NULL;
}

static ab_status unknown_unit(const char *sym, size_t len, ab_error *err)
{
	char word[64];
	if (len >= sizeof word)
		len = sizeof word - 1;
	memcpy(word, sym, len);
	word[len] = '\0';
	for (size_t i = 0; i < sizeof unit_refused / sizeof unit_refused[0]; i++)
		if (strcmp(unit_refused[i].sym, word) == 0)
			return ab_fail(err, AB_EINPUT, "unit \"%s\" is not accepted: %s", word,
			               unit_refused[i].why);
	const char *cands[NUNITS];
	for (size_t i = 0; i < NUNITS; i++)
		cands[i] = unit_table[i].sym;
	const char *s = len >= 2 ? suggest_closest(word, cands, NUNITS) : NULL;
	if (s)
		return ab_fail(err, AB_EINPUT, "unknown unit \"%s\" (did you mean \"%s\"?)", word, s);
	return ab_fail(err, AB_EINPUT, "unknown unit \"%s\"", word);
}

static bool is_sym_char(unsigned char c)
{
	return isalpha(c) || c == '%';
}

/* Unit text u that cannot be read at u[i]; a power written without ^ ("m2", "m**2")
 * gets the spelling that reads. */
static ab_status unreadable(const char *u, size_t i, ab_error *err)
{
	size_t head = i;
	while (head > 0 && u[head - 1] == '*')
		head--;
	if (isdigit((unsigned char)u[i]) && head > 0 && is_sym_char((unsigned char)u[head - 1]))
		return ab_fail(err, AB_EINPUT, "cannot read the unit \"%s\" at \"%s\": a power is written with ^ "
		               "(did you mean \"%.*s^%s\"?)", u, u + i, (int)head, u, u + i);
	return ab_fail(err, AB_EINPUT, "cannot read the unit \"%s\" at \"%s\"", u, u + i);
}

/* Reads an optional exponent after a symbol: "^2", "^-1", "2" is not accepted (m2 is
 * ambiguous with a typo), UTF-8 superscripts 2 and 3 are. Advances *i. */
static bool read_exponent(const char *u, size_t *i, int *p)
{
	*p = 1;
	if (u[*i] == '^') {
		size_t j = *i + 1;
		int sign = 1;
		if (u[j] == '-') {
			sign = -1;
			j++;
		}
		if (!isdigit((unsigned char)u[j]) || isdigit((unsigned char)u[j + 1]))
			return false;
		*p = sign * (u[j] - '0');
		*i = j + 1;
		return *p != 0;
	}
	if ((unsigned char)u[*i] == 0xc2 && ((unsigned char)u[*i + 1] == 0xb2 ||
	                                      (unsigned char)u[*i + 1] == 0xb3)) {
		*p = (unsigned char)u[*i + 1] == 0xb2 ? 2 : 3;
		*i += 2;
	}
	return true;
}

ab_status units_parse_unit(const char *u, double *factor, units_dim *dim, ab_error *err)
{
	double f = 1.0;
	units_dim d = UNITS_NONE;
	size_t i = 0;
	int sign = 1;
	bool need_factor = true, any = false;
	while (u[i] != '\0') {
		unsigned char c = (unsigned char)u[i];
		if (need_factor) {
			if (c == ' ') {
				i++;
				continue;
			}
			if (c == '1' && !any && !isdigit((unsigned char)u[i + 1])) {
				i++;
				need_factor = false;
				any = true;
				continue;
			}
			size_t start = i;
			if (c == 0xc2 && (unsigned char)u[i + 1] == 0xb0)
				i += 2; /* the degree sign */
			else
				while (is_sym_char((unsigned char)u[i]))
					i++;
			if (i == start)
				return unreadable(u, i, err);
			size_t len = i - start;
			const struct unit *un = find_unit(u + start, len);
			if (!un)
				return unknown_unit(u + start, len, err);
			int p;
			if (!read_exponent(u, &i, &p))
				return ab_fail(err, AB_EINPUT, "bad exponent in the unit \"%s\" (write m^2, s^-1)", u);
			f *= pow(un->factor, sign * p);
			d = dim_add(d, dim_scale(un->dim, p), sign);
			need_factor = false;
			any = true;
			sign = 1;
		} else {
			if (c == '*' || c == '.' || c == ' ') {
				i++;
				while (u[i] == ' ')
					i++;
				if (u[i] == '/' || u[i] == '*')
					continue;
				if (u[i] == '\0')
					break;
				need_factor = true;
			} else if (c == '/') {
				sign = -1;
				i++;
				need_factor = true;
			} else if (c == 0xc2 && (unsigned char)u[i + 1] == 0xb7) { /* middle dot */
				i += 2;
				need_factor = true;
			} else {
				return unreadable(u, i, err);
			}
		}
	}
	if (!any || need_factor)
		return ab_fail(err, AB_EINPUT, "incomplete unit \"%s\"", u);
	*factor = f;
	*dim = d;
	return AB_OK;
}

static ab_status wrong(const char *text, units_dim expect, ab_error *err, const char *why)
{
	char want[96];
	units_dim_describe(expect, want, sizeof want);
	if (why)
		return ab_fail(err, AB_EINPUT, "expected %s, got \"%s\": %s", want, text, why);
	return ab_fail(err, AB_EINPUT, "expected %s, got \"%s\"", want, text);
}

/* A bare non-zero number num (len characters) where dimension d is expected, refused with
 * the fix: the unit units_format shows d in and the SI one when they differ ("15 kn" or
 * "15 m/s"), else the first of units_dim_examples ("120 rpm", "45 m", "3 kN*m" rather
 * than the bare SI symbol kg*m^2/s^2). */
static ab_status bare_refused(const char *num, size_t len, units_dim d, ab_error *err)
{
	double f;
	char shown[48], si[48];
	units_shown(d, &f, shown, sizeof shown);
	units_dim_symbol(d, si, sizeof si);
	int k = (int)len;
	if (strcmp(shown, si) != 0)
		return ab_fail(err, AB_EINPUT, "%.*s has no unit; write \"%.*s %s\" or \"%.*s %s\"", k, num, k, num,
		               shown, k, num, si);
	char ex[64];
	units_dim_examples(d, ex, sizeof ex);
	ex[strcspn(ex, ", ")] = '\0'; /* "N, kN or MN" -> "N" */
	return ab_fail(err, AB_EINPUT, "%.*s has no unit; write \"%.*s %s\"", k, num, k, num, ex);
}

ab_status units_parse(const char *text, units_dim expect, double *si, units_dim *found, ab_error *err)
{
	bool any = units_dim_eq(expect, UNITS_ANY);
	const char *p = text;
	while (isspace((unsigned char)*p))
		p++;
	size_t len = scan_number(p);
	if (len == 0) {
		if (strstr(text, "nan") || strstr(text, "inf") || strstr(text, "NaN") || strstr(text, "Inf"))
			return any ? ab_fail(err, AB_EINPUT, "expected a finite number, got \"%s\"", text)
			           : wrong(text, expect, err, "not a finite number");
		return any ? ab_fail(err, AB_EINPUT, "expected a number, got \"%s\"", text)
		           : wrong(text, expect, err, NULL);
	}
	double v;
	bool rng;
	if (!parse_decimal(p, len, &v, &rng))
		return any ? ab_fail(err, AB_EINPUT, "number \"%s\" is out of range", text)
		           : wrong(text, expect, err, "the number is out of the representable range");
	const char *u = p + len;
	while (isspace((unsigned char)*u))
		u++;
	char ubuf[96];
	size_t ulen = strlen(u);
	while (ulen > 0 && isspace((unsigned char)u[ulen - 1]))
		ulen--;
	if (ulen >= sizeof ubuf)
		return wrong(text, expect, err, "the unit is too long");
	memcpy(ubuf, u, ulen);
	ubuf[ulen] = '\0';
	double f = 1.0;
	units_dim d = UNITS_NONE;
	if (ulen > 0) {
		ab_error uerr;
		if (units_parse_unit(ubuf, &f, &d, &uerr) != AB_OK) {
			if (any)
				return ab_fail(err, AB_EINPUT, "%s", uerr.msg);
			return wrong(text, expect, err, uerr.msg);
		}
	} else if (!any && !units_dim_eq(expect, UNITS_NONE)) {
		/* a bare number for a quantity with a dimension: which unit was meant is not ours
		 * to guess (docs/input-files.md), unless it is 0, the same in every unit */
		if (v != 0.0)
			return bare_refused(p, len, expect, err);
		d = expect;
	}
	if (!any && !units_dim_eq(d, expect)) {
		char ex[64], got[96];
		units_dim_examples(expect, ex, sizeof ex);
		units_dim_describe(d, got, sizeof got);
		char why[200];
		ab_strlcpy(why, "that is ", sizeof why);
		size_t k = strlen(why);
		ab_strlcpy(why + k, got, sizeof why - k);
		k = strlen(why);
		ab_strlcpy(why + k, "; write ", sizeof why - k);
		k = strlen(why);
		ab_strlcpy(why + k, ex, sizeof why - k);
		return wrong(text, expect, err, why);
	}
	double x = v * f;
	if (!isfinite(x))
		return wrong(text, expect, err, "the value overflows in SI units");
	*si = x;
	if (found)
		*found = d;
	return AB_OK;
}

const char *units_shown(units_dim d, double *factor, char *sym, size_t n)
{
	static const struct {
		units_dim d;
		const char *sym;
		double factor;
	} shown[] = {{UNITS_D_SPEED, "kn", AB_KNOT}, {UNITS_D_ANGLE, "deg", AB_DEG}, {UNITS_D_ANGRATE, "deg/s", AB_DEG}};
	for (size_t i = 0; i < sizeof shown / sizeof shown[0]; i++)
		if (units_dim_eq(d, shown[i].d)) {
			*factor = shown[i].factor;
			ab_strlcpy(sym, shown[i].sym, n);
			return sym;
		}
	*factor = 1.0;
	if (units_dim_eq(d, UNITS_NONE))
		ab_strlcpy(sym, "", n);
	else
		units_dim_symbol(d, sym, n);
	return sym;
}

char *units_format(double v, units_dim d, char *buf, size_t n)
{
	double f;
	char sym[48];
	units_shown(d, &f, sym, sizeof sym);
	if (sym[0])
		ab_format(buf, n, "%.12g %s", v / f, sym);
	else
		ab_format(buf, n, "%.12g", v);
	return buf;
}
