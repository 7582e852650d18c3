/*
 * fuzz.h - what every fuzz target provides, and the scratch folder the file loaders
 * read their inputs from.
 *
 * Tests (tests/fuzz). Each target is built twice: with libFuzzer (`.ci/fuzz`, clang)
 * and with replay.c's main, which runs it on the seed corpus and the saved crashes
 * under ctest in the normal and sanitizer builds. Targets must not print except to
 * report a broken invariant, and then abort.
 */
#ifndef FUZZ_H
#define FUZZ_H

#include <stddef.h>
#include <stdint.h>

#include "scenarios/schema.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* A private folder, made on first use and removed at exit, laid out as the sources'
 * scenarios/: `ships` links to the shipped ship files, `library/` is empty. Returns
 * the path of file name in library/ with data written to it, or NULL (out of space). */
const char *fuzz_write_input(const char *name, const uint8_t *data, size_t size);

/* Aborts with a message when an invariant does not hold. */
void fuzz_check(int ok, const char *what);

/* The invariants of a failed load that gathered its errors in all: a message and a
 * status; at most SCHEMA_MAX_ERRORS entries, each an input error with a message; the
 * first the one e holds when the load failed on its input. */
void fuzz_check_failed_load(const ab_error *e, const struct schema_errors *all);

#endif
