/*
 * testutil.h - what the test programs share: paths into the source tree, temporary
 * files, running the abeam binary and reading what it printed; the ships, hulls and
 * worlds that more than one test file uses.
 *
 * Test support, not part of any layer. Include after <cmocka.h>'s prerequisites.
 * Also the near-equality asserts that print what they compared when they fail.
 */
#ifndef TESTUTIL_H
#define TESTUTIL_H

#include <stdbool.h>
#include <stddef.h>

#include "scenarios/shipfile.h"
#include "sim/ctl.h"
#include "sim/maneuver.h"
#include "sim/nt.h"
#include "sim/trace.h"
#include "sim/world.h"

/* Absolute path of a file in the source tree (ABEAM_SOURCE_DIR), in a static buffer
 * that the next call overwrites. */
const char *tu_src(const char *rel);

/* Writes text to a new file in a fresh temporary folder under the name `name` and
 * returns its path (static buffer, one per call slot i in 0..7). */
const char *tu_write(int slot, const char *name, const char *text);

/* A fresh temporary folder (static buffer). */
const char *tu_tmpdir(void);

/* Runs a shell command, captures stdout+stderr (at most cap-1 bytes) into out and
 * returns the exit status (or -1). */
int tu_run(const char *cmd, char *out, size_t cap);

/* tu_run of a printf-formatted command (at most 8 KB), its output into out. */
int tu_runf(char *out, size_t cap, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

/* The launcher of a two-rank MPI run on one machine (ABEAM_MPIEXEC, else mpirun; as root,
 * on as few as one core) under `timeout secs`, so that a hang fails the test (static
 * buffer). */
const char *tu_mpirun2(int secs);

/* Whether the files a/name and b/name hold the same bytes; says which differ (or is
 * missing) on stderr when not. */
bool tu_same_file(const char *a, const char *b, const char *name);

/* The value of a "Key:   value" line of a tool's output, e.g. pdfinfo's "Pages:", in a
 * static buffer that the next call overwrites; "" if there is none. */
const char *tu_info(const char *out, const char *key);

/* Path of the abeam binary (ABEAM_BIN). */
const char *tu_abeam(void);

/* Reads a whole file into a malloc'd NUL-terminated buffer (caller frees); NULL on error. */
char *tu_read(const char *path, size_t *len);

/* The MARINER of scenarios/ships/mariner.yaml with hull-force model `model` (NULL: the
 * file's), calloc'ed; fails the test when it does not load. */
struct ship_def *tu_mariner(const char *model);

/* The MARINER-like ship of the physics notes' §4.3 (its hull inputs over the MARINER
 * file), for the resistance and propulsion checks against the notes' tables. */
struct ship_def *tu_mariner_like(void);

/* The interaction tests' hulls (tests/unit/test_nt.c, test_nt_table.c): KING GEORGE V and
 * R.F.A. OLNA as power-law curves fitted to their midship areas and displacements (seed
 * Fig. 6), two parabolas, and the MARINER's PCHIP table (asymmetric); each s_* borrows its
 * curve from the same struct. o: nt_opts_default. */
struct tu_nt_hulls {
	struct hull_curve kgv, olna, par1, par2, mar;
	struct nt_ship s_kgv, s_olna, s_par1, s_par2, s_mar;
	struct nt_opts o;
};
void tu_nt_hulls(struct tu_nt_hulls *f);

/* nt_pair_create, nt_pair_integrals, nt_pair_loads that fail the test with the message. */
nt_pair *tu_nt_pair(const struct nt_ship *a, const struct nt_ship *b, const struct nt_opts *o);
struct nt_integrals tu_nt_ints(nt_pair *p, double xi, double eta);
struct nt_loads tu_nt_loads(nt_pair *p, double xi, double eta, double u1, double u2);

/* The six integrals (a, e, b1, c1, b2, c2) or loads (y1, n1, x1, y2, n2, x2) as an array. */
void tu_nt_ints_arr(const struct nt_integrals *in, double v[6]);
void tu_nt_loads_arr(const struct nt_loads *l, double v[6]);

/* Largest |load| of each kind over a stagger sweep -span..span (31 points): the scale that
 * tolerances are relative to ("relative to the peak"). */
struct nt_loads tu_nt_peak_loads(nt_pair *p, double span, double eta, double u1, double u2);

/* A world of one ship sd on law at u0 for t_end, sampled each second, from its steady
 * straight course: the seed's ship-A gains (kp 4, kd 20 s), the speed loop's defaults,
 * a 20/20 maneuver program, no failures. calloc'ed. */
struct world_config *tu_one_ship(const struct ship_def *sd, const struct ctl_law *law, double u0, double t_end);

/* Sets the setting `key` of ship s's law to v (SI), failing the test when the law has
 * no such setting. */
void tu_set(struct world_ship_cfg *s, const char *key, double v);

/* Gives ship s the law `law` with that law's defaults, keeping its gains and speed loop. */
void tu_law(struct world_ship_cfg *s, const struct ctl_law *law);

/* Runs cfg to its end and returns the trace, failing the test if the world cannot be
 * made or the run fails. v0, delta0 (may be NULL): ship 0's starting trim. */
trace *tu_world_run(const struct world_config *cfg, double *v0, double *delta0);

/* Runs the standard maneuver of kind (enum ctl_program_kind) with rudder and check [rad]
 * at speed [m/s] (NaN: nominal) for duration [s], sampled every dt [s], and returns its
 * measures, failing the test when it cannot run. */
struct maneuver_result tu_maneuver(const struct ship_def *sd, int kind, double rudder, double check, double speed,
                                   double duration, double dt);

/* The ship file rel (below the source tree) with the overrides sets, calloc'ed; fails the
 * test when it does not load. */
struct ship_def *tu_ship(const char *rel, const struct shipfile_set *sets, size_t nsets);

/* ---- near-equality -------------------------------------------------------------------
 * tu_assert_near(got, want, tol) passes when |got - want| <= tol; tu_assert_rel(got,
 * want, rtol) when |got / want - 1| <= rtol. On failure they print the call's text, got
 * and want (%.17g), the difference and the tolerance, and fail the test at the
 * caller's file:line. Each argument is evaluated once. The choices, and why:
 *  - `<=`: the asserts they replace used `<` or `<=`; the two differ only when the
 *    difference is exactly the tolerance, and a tolerance is a bound, so reaching it
 *    passes.
 *  - NaN never passes: not in got, want or tol, and not NaN against NaN, just as
 *    `fabs(a - b) < tol` is false on NaN. A test that expects NaN says isnan(). Equal
 *    infinities do not pass either (inf - inf is NaN): say isinf().
 *  - The relative form divides, exactly as the `fabs(a / b - 1) < rtol` it replaces,
 *    so a tolerance argued in ulps of that ratio keeps its meaning; want = 0 never
 *    passes (the ratio is inf or NaN): compare with zero by tu_assert_near.
 *  - tu_near_ok and tu_rel_ok are the predicates alone, so that tests/unit/
 *    test_testutil.c can check the failing side without failing. */
bool tu_near_ok(double got, double want, double tol);
bool tu_rel_ok(double got, double want, double rtol);

/* What the macros call: fails the running cmocka test at file:line when the predicate
 * is false. The expression texts are the macro's arguments as written. */
void tu_check_near(double got, double want, double tol, const char *expr_got, const char *expr_want,
                   const char *expr_tol, const char *file, int line);
void tu_check_rel(double got, double want, double rtol, const char *expr_got, const char *expr_want,
                  const char *expr_rtol, const char *file, int line);

#define tu_assert_near(got, want, tol) tu_check_near((got), (want), (tol), #got, #want, #tol, __FILE__, __LINE__)
#define tu_assert_rel(got, want, rtol) tu_check_rel((got), (want), (rtol), #got, #want, #rtol, __FILE__, __LINE__)

#endif
