/*
 * term.c - messages, progress and exit codes of the command line.
 *
 * Layer 7 (command line). Progress goes to stderr and only to a terminal, so piped
 * output stays clean; errors always go to stderr. Must not hold physics.
 */
#include "cli.h"

#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

int cli_exit_code(ab_status s)
{
	switch (s) {
	case AB_OK:
	case AB_CONTACT: return CLI_OK;
	case AB_EUSAGE: return CLI_USAGE;
	case AB_EINPUT: return CLI_INPUT;
	case AB_ENUM: return CLI_NUMERIC;
	case AB_ECRIT: return CLI_CRITERION;
	case AB_EIO: return CLI_IO;
	case AB_ENOMEM: return CLI_NOMEM;
	}
	return CLI_NUMERIC;
}

int cli_report(const struct cli *c, const ab_error *e)
{
	char buf[2048];
	ab_error_format(e, buf, sizeof buf);
	if (c && c->progress)
		fputs("\r\033[K", stderr);
	fprintf(stderr, "abeam: %s\n", buf);
	return cli_exit_code(e->status);
}

int cli_report_all(const struct cli *c, const ab_error *e, const struct schema_errors *all)
{
	if (!all || all->n < 2)
		return cli_report(c, e);
	for (int i = 0; i < all->n; i++)
		(void)cli_report(c, &all->list[i]);
	if (all->capped)
		fprintf(stderr, "abeam: %d errors (the most reported at once; fix these and check again)\n", all->n);
	else
		fprintf(stderr, "abeam: %d errors\n", all->n);
	return cli_exit_code(e->status);
}

int cli_nomem(const struct cli *c)
{
	if (c && c->progress)
		fputs("\r\033[K", stderr);
	fputs("abeam: out of memory\n", stderr);
	return CLI_NOMEM;
}

/* Longest option value cli_quantities reads, and the most parts it splits it into. */
enum { QTY_TEXT = 256, QTY_PARTS = 4 };

/* The parts of text between the separators sep, trimmed of blanks, into the first max
 * rows of part; how many parts there are (more than max when text has more). */
static size_t split_parts(const char *text, char sep, char (*part)[QTY_TEXT], size_t max)
{
	size_t k = 0;
	for (const char *p = text;; k++) {
		const char *end = sep ? strchr(p, sep) : NULL;
		size_t len = end ? (size_t)(end - p) : strlen(p);
		if (k < max) {
			const char *q = p;
			while (len > 0 && isspace((unsigned char)*q)) {
				q++;
				len--;
			}
			while (len > 0 && isspace((unsigned char)q[len - 1]))
				len--;
			memcpy(part[k], q, len);
			part[k][len] = '\0';
		}
		if (!end)
			return k + 1;
		p = end + 1;
	}
}

/* The n parts joined by sep into fix, each bare non-zero number among them followed by
 * " unit" ("0", "400", "5m" -> "0:400 m:5m": a bare 0 is zero in every unit, and taken);
 * the first such part, or NULL when there is none. */
static const char *suggest_units(char (*part)[QTY_TEXT], size_t n, char sep, const char *unit, char *fix,
                                 size_t size)
{
	const char join[2] = {sep, '\0'};
	const char *bare = NULL;
	fix[0] = '\0';
	for (size_t i = 0; i < n; i++) {
		double v;
		bool b = units_parse_number(part[i], &v) && v != 0.0;
		size_t k = strlen(fix);
		ab_format(fix + k, size - k, "%s%s%s%s", i ? join : "", part[i], b ? " " : "", b ? unit : "");
		if (b && !bare)
			bare = part[i];
	}
	return bare;
}

int cli_quantities(const char *cmd, const char *opt, const char *text, char sep, size_t n, units_dim dim,
                   const char *suggested_unit, double *out)
{
	char part[QTY_PARTS][QTY_TEXT], fix[QTY_PARTS * (QTY_TEXT + 16)];
	if (n < 1 || n > QTY_PARTS)
		return cli_usage_error(cmd, "%s: %zu values asked for, at most %d read", opt, n, QTY_PARTS);
	if (strlen(text) >= QTY_TEXT)
		return cli_usage_error(cmd, "%s: the value is too long (at most %d characters)", opt, QTY_TEXT - 1);
	if (split_parts(text, sep, part, n) != n)
		return cli_usage_error(cmd, "%s needs %zu values separated by '%c', got \"%s\"", opt, n, sep, text);
	/* a dimensionless value is bare (units_parse takes it) */
	int dimless = !dim.m && !dim.kg && !dim.s && !dim.rad;
	const char *bare = dimless ? NULL : suggest_units(part, n, sep, suggested_unit, fix, sizeof fix);
	if (bare)
		return cli_usage_error(cmd, "%s %s: %s has no unit; write %s \"%s\"", opt, text, bare, opt, fix);
	for (size_t i = 0; i < n; i++) {
		ab_error e;
		if (units_parse(part[i], dim, &out[i], NULL, &e) != AB_OK)
			return cli_usage_error(cmd, "%s: %s", opt, e.msg);
	}
	return 0;
}

int cli_quantity(const char *cmd, const char *opt, const char *text, units_dim dim, const char *suggested_unit,
                 double *out)
{
	/* '\0' as the separator: the whole text is one part */
	return cli_quantities(cmd, opt, text, '\0', 1, dim, suggested_unit, out);
}

void cli_warn(const struct cli *c, const ab_error *w)
{
	if (c && c->verbosity <= 0)
		return;
	char buf[2048];
	ab_error_format(w, buf, sizeof buf);
	if (c && c->progress)
		fputs("\r\033[K", stderr);
	fprintf(stderr, "abeam: warning: %s\n", buf);
}

int cli_usage_error(const char *cmd, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	fprintf(stderr, "abeam %s: ", cmd);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fprintf(stderr, "\n(see: abeam %s --help)\n", cmd);
	return CLI_USAGE;
}

bool cli_add_set(struct cli_sets *sets, char *arg)
{
	char *eq = strchr(arg, '=');
	if (!eq || eq == arg) {
		fprintf(stderr, "abeam: --set needs PATH=VALUE, got \"%s\"\n", arg);
		return false;
	}
	if (sets->n >= CLI_MAX_SETS) {
		fprintf(stderr, "abeam: more than %d --set options\n", CLI_MAX_SETS);
		return false;
	}
	*eq = '\0';
	sets->set[sets->n].path = arg;
	sets->set[sets->n].value = eq + 1;
	sets->n++;
	return true;
}

void cli_progress(const struct cli *c, const char *what, double fraction)
{
	if (!c->progress)
		return;
	int width = 30, full = (int)(fraction * width + 0.5);
	if (full < 0)
		full = 0;
	if (full > width)
		full = width;
	fprintf(stderr, "\r\033[K%s [", what);
	for (int i = 0; i < width; i++)
		fputc(i < full ? '#' : '.', stderr);
	fprintf(stderr, "] %3.0f%%", 100.0 * fraction);
	fflush(stderr);
}

void cli_progress_done(const struct cli *c)
{
	if (c->progress)
		fputs("\r\033[K", stderr);
}

void cli_quiet_rank(struct cli *c)
{
	c->verbosity = 0;
	c->progress = false;
	if (!freopen("/dev/null", "w", stdout) || !freopen("/dev/null", "w", stderr))
		return; /* then it prints, which is untidy, not wrong */
}

void cli_default_dir(const char *prefix, const char *file, char *buf, size_t n)
{
	const char *base = strrchr(file, '/');
	base = base ? base + 1 : file;
	const char *dot = strrchr(base, '.');
	ab_format(buf, n, "%s%.*s", prefix, dot ? (int)(dot - base) : (int)strlen(base), base);
}
