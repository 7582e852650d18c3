/*
 * fuzz_util.c - the scratch folder of the file-loader targets, and invariant checks.
 *
 * Tests (tests/fuzz). The folder mirrors scenarios/ so that inputs may name the shipped
 * ships as the library does (`ship: ../ships/mariner.yaml`). Must not depend on
 * libFuzzer: replay.c links it too.
 */
#define _POSIX_C_SOURCE 200809L
#include "fuzz.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#ifndef ABEAM_SOURCE_DIR_DEFAULT
#define ABEAM_SOURCE_DIR_DEFAULT "."
#endif

static char root[512];
static char path[700];

static void cleanup(void)
{
	char p[1100];
	snprintf(p, sizeof p, "%s/library", root);
	DIR *d = opendir(p);
	struct dirent *e;
	while (d && (e = readdir(d)) != NULL) {
		if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
			continue;
		snprintf(p, sizeof p, "%s/library/%s", root, e->d_name);
		unlink(p);
	}
	if (d)
		closedir(d);
	snprintf(p, sizeof p, "%s/library", root);
	rmdir(p);
	snprintf(p, sizeof p, "%s/ships", root);
	unlink(p);
	rmdir(root);
}

static int setup(void)
{
	const char *tmp = getenv("TMPDIR");
	snprintf(root, sizeof root, "%s/abeam-fuzz-XXXXXX", tmp && tmp[0] ? tmp : "/tmp");
	if (!mkdtemp(root))
		return -1;
	const char *src = getenv("ABEAM_SOURCE_DIR");
	if (!src || !src[0])
		src = ABEAM_SOURCE_DIR_DEFAULT;
	char target[600], link[600], lib[600];
	snprintf(target, sizeof target, "%s/scenarios/ships", src);
	snprintf(link, sizeof link, "%s/ships", root);
	snprintf(lib, sizeof lib, "%s/library", root);
	if (symlink(target, link) != 0 || mkdir(lib, 0755) != 0)
		return -1;
	atexit(cleanup);
	return 0;
}

const char *fuzz_write_input(const char *name, const uint8_t *data, size_t size)
{
	static int ready = 0;
	if (!ready) {
		if (setup() != 0) {
			fprintf(stderr, "fuzz: cannot make the scratch folder under %s\n", root);
			abort();
		}
		ready = 1;
	}
	snprintf(path, sizeof path, "%s/library/%s", root, name);
	FILE *f = fopen(path, "wb");
	if (!f)
		return NULL;
	size_t n = size ? fwrite(data, 1, size, f) : 0;
	if (fclose(f) != 0 || n != size)
		return NULL;
	return path;
}

void fuzz_check(int ok, const char *what)
{
	if (ok)
		return;
	fprintf(stderr, "fuzz: invariant broken: %s\n", what);
	abort();
}

void fuzz_check_failed_load(const ab_error *e, const struct schema_errors *all)
{
	fuzz_check(e->msg[0] != '\0' && e->status < 0, "a failed load has a message and a status");
	fuzz_check(all->n >= 0 && all->n <= SCHEMA_MAX_ERRORS, "at most SCHEMA_MAX_ERRORS errors");
	for (int i = 0; i < all->n; i++)
		fuzz_check(all->list[i].msg[0] != '\0' && all->list[i].status < 0, "every error has a message");
	if (e->status == AB_EINPUT && all->n > 0)
		fuzz_check(!strcmp(e->msg, all->list[0].msg) && e->line == all->list[0].line,
		           "the error returned is the first of the list");
}
