/*
 * test_hf.c - the conformance test of the hull-force back-ends: every entry of the
 * registry, on a ship it can run, must give a positive-definite mass matrix, finite
 * forces, mirror symmetry (without bias), resistance in straight motion without thrust,
 * damping of sway and yaw, and a steady straight course it can be trimmed to.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "scenarios/shipfile.h"
#include "sim/hf.h"
#include "sim/ship.h"
#include "tests/testutil.h"

/* A ship for each back-end, the first shipped ship whose data the back-end's own check
 * accepts (the MARINER's derivative set, without its bias, for `derivative`; its sections
 * for `slender_body`; the KVLCC2 L7 for `mmg`): a back-end added to the registry is
 * tested here without an edit, once a shipped ship carries its data. */
static struct ship_def *ship_for(int model)
{
	static const char *const files[] = {"scenarios/ships/mariner.yaml", "scenarios/ships/kvlcc2-l7.yaml"};
	const struct hf_model *hf = hf_models[model];
	struct ship_def *sd = calloc(1, sizeof *sd);
	struct shipfile_set sets[] = {{"derivative.bias", "false"}, {"derivative.surge", "propeller"}};
	for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
		ab_error e;
		/* the MARINER without its bias; the KVLCC2 as it is (no derivative block to set) */
		if (shipfile_load(tu_src(files[i]), sets, i == 0 ? 2 : 0, false, sd, &e))
			fail_msg("%s: %s", files[i], e.msg);
		sd->model = model;
		const char *key;
		char why[256];
		if (!hf->check || !hf->check(sd, &key, why, sizeof why))
			return sd;
	}
	fail_msg("no shipped ship has the data of the `%s` back-end", hf->name);
	return NULL;
}

static void check_backend(const struct hf_model *hf, int model)
{
	struct ship_def *sd = ship_for(model);
	struct ship_model *m = calloc(1, sizeof *m);
	ab_error e;
	if (ship_model_init(m, sd, &e))
		fail_msg("%s: %s", hf->name, e.msg);
	assert_ptr_equal(m->hf, hf);
	assert_true(hf->ws_size <= HF_WS_BYTES);
	double M[3][3];
	hf->mass(m->ws, M);
	assert_true(M[0][0] > sd->p.mass);                         /* mass plus surge added mass */
	assert_true(M[1][1] > sd->p.mass);
	assert_true(M[1][1] * M[2][2] - M[1][2] * M[2][1] > 0.0);
	double U = sd->p.speed, n;
	double v0, d0;
	if (ship_trim(m, U, &v0, &d0, &n, &e))
		fail_msg("%s: %s", hf->name, e.msg);
	/* symmetric without bias: the steady straight course has no drift and no rudder */
	tu_assert_near(v0, 0.0, 1e-9 * U);
	tu_assert_near(d0, 0.0, 1e-9);
	assert_true(n > 0.0 && n <= m->n_max);
	/* mirror symmetry: (v, r, delta) -> -(v, r, delta) flips Y and N, keeps X */
	srand(7);
	for (int k = 0; k < 200; k++) {
		double v = U * (0.3 * rand() / RAND_MAX - 0.15), r = U / sd->p.lpp * (0.8 * rand() / RAND_MAX - 0.4);
		double d = 0.6 * rand() / RAND_MAX - 0.3;
		struct hf_input a = {.u = U, .v = v, .r = r, .delta = d, .n = n}, b = {.u = U, .v = -v, .r = -r, .delta = -d, .n = n};
		struct hf_output fa, fb;
		hf->forces(m->ws, &a, &fa);
		hf->forces(m->ws, &b, &fb);
		double scale = sd->p.mass * U * U / sd->p.lpp;
		assert_true(isfinite(fa.X) && isfinite(fa.Y) && isfinite(fa.N));
		if (!hf->mirror_symmetric)
			continue;
		/* round-off only: 1e-12 of the force scale m U^2 / L */
		if (fabs(fa.X - fb.X) > 1e-12 * scale || fabs(fa.Y + fb.Y) > 1e-12 * scale ||
		    fabs(fa.N + fb.N) > 1e-12 * scale * sd->p.lpp)
			fail_msg("%s: not mirror-symmetric at v %g r %g delta %g", hf->name, v, r, d);
	}
	/* straight ahead with the shaft stopped the ship is resisted */
	struct hf_input stop = {.u = U, .v = 0, .r = 0, .delta = 0, .n = 0};
	struct hf_output fs;
	hf->forces(m->ws, &stop, &fs);
	assert_true(fs.X < 0.0);
	/* sway and yaw are damped: dY/dv < 0, dN/dr < 0 (Coriolis included, as in a lumped set) */
	struct hf_linear lin;
	hf_linear_derivatives(hf, m->ws, U, n, sd->p.lpp, sd->p.rho, &lin);
	assert_true(lin.Yv < 0.0 && lin.Nr < 0.0);
	/* + rudder gives a force to port at the stern and a clockwise (starboard) moment */
	assert_true(lin.Yd > 0.0 && lin.Nd < 0.0);
	free(m);
	free(sd);
}

static void test_every_backend(void **state)
{
	(void)state;
	int k = 0;
	for (; hf_models[k]; k++) {
		check_backend(hf_models[k], k);
		for (int j = 0; j < k; j++)
			assert_string_not_equal(hf_models[j]->name, hf_models[k]->name);
	}
	assert_int_equal((size_t)k, hf_model_count());
	assert_string_equal(hf_models[SHIP_MODEL_DERIVATIVE]->name, "derivative");
	assert_string_equal(hf_models[SHIP_MODEL_SLENDER]->name, "slender_body");
	assert_string_equal(hf_models[SHIP_MODEL_MMG]->name, "mmg");
}

int main(void)
{
	const struct CMUnitTest tests[] = {cmocka_unit_test(test_every_backend)};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
