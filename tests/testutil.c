/*
 * testutil.c - paths, temporary files and subprocesses for the tests.
 *
 * Test support; also the ships and one-ship worlds that several tests share. Temporary
 * folders are made under $TMPDIR (or /tmp) with mkdtemp and left for the system to
 * clean, so a failing test leaves its inputs to look at. The near-equality checks fail
 * through cmocka's _fail(file, line) so that the failure is reported at the caller.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

const char *tu_src(const char *rel)
{
	static char buf[4096];
	const char *root = getenv("ABEAM_SOURCE_DIR");
	snprintf(buf, sizeof buf, "%s/%s", root ? root : ".", rel);
	return buf;
}

const char *tu_tmpdir(void)
{
	static char buf[512];
	const char *t = getenv("TMPDIR");
	snprintf(buf, sizeof buf, "%s/abeam-test.XXXXXX", t ? t : "/tmp");
	if (!mkdtemp(buf))
		return NULL;
	return buf;
}

const char *tu_write(int slot, const char *name, const char *text)
{
	static char bufs[8][640];
	char *buf = bufs[slot & 7];
	const char *dir = tu_tmpdir();
	if (!dir)
		return NULL;
	snprintf(buf, sizeof bufs[0], "%s/%s", dir, name);
	FILE *f = fopen(buf, "wb");
	if (!f)
		return NULL;
	fwrite(text, 1, strlen(text), f);
	fclose(f);
	return buf;
}

int tu_run(const char *cmd, char *out, size_t cap)
{
	char full[8192];
	snprintf(full, sizeof full, "%s 2>&1", cmd);
	FILE *p = popen(full, "r");
	if (!p)
		return -1;
	size_t n = 0;
	if (out && cap) {
		n = fread(out, 1, cap - 1, p);
		out[n] = '\0';
	}
	char sink[4096];
	while (fread(sink, 1, sizeof sink, p) > 0)
		;
	int st = pclose(p);
	return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

int tu_runf(char *out, size_t cap, const char *fmt, ...)
{
	char cmd[8192];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(cmd, sizeof cmd, fmt, ap);
	va_end(ap);
	return tu_run(cmd, out, cap);
}

const char *tu_mpirun2(int secs)
{
	static char s[1200];
	const char *m = getenv("ABEAM_MPIEXEC");
	snprintf(s, sizeof s, "timeout %d %s -n 2 --oversubscribe --allow-run-as-root", secs, m && m[0] ? m : "mpirun");
	return s;
}

bool tu_same_file(const char *a, const char *b, const char *name)
{
	char pa[1200], pb[1200];
	size_t la, lb;
	snprintf(pa, sizeof pa, "%s/%s", a, name);
	snprintf(pb, sizeof pb, "%s/%s", b, name);
	char *ta = tu_read(pa, &la), *tb = tu_read(pb, &lb);
	bool same = ta && tb && la == lb && memcmp(ta, tb, la) == 0;
	if (!same)
		fprintf(stderr, "%s and %s differ (or one is missing)\n", pa, pb);
	free(ta);
	free(tb);
	return same;
}

const char *tu_info(const char *out, const char *key)
{
	static char v[256];
	const char *p = strstr(out, key);
	v[0] = '\0';
	if (!p)
		return v;
	p += strlen(key) + strspn(p + strlen(key), " ");
	snprintf(v, sizeof v, "%.*s", (int)strcspn(p, "\n"), p);
	return v;
}

const char *tu_abeam(void)
{
	const char *b = getenv("ABEAM_BIN");
	return b ? b : "abeam";
}

char *tu_read(const char *path, size_t *len)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	fseek(f, 0, SEEK_END);
	long n = ftell(f);
	fseek(f, 0, SEEK_SET);
	char *buf = malloc((size_t)n + 1);
	if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) {
		free(buf);
		buf = NULL;
	}
	fclose(f);
	if (buf) {
		buf[n] = '\0';
		if (len)
			*len = (size_t)n;
	}
	return buf;
}

struct ship_def *tu_mariner(const char *model)
{
	struct ship_def *sd = calloc(1, sizeof *sd);
	ab_error e;
	struct shipfile_set sets[] = {{"model", model}};
	if (!sd || shipfile_load(tu_src("scenarios/ships/mariner.yaml"), sets, model ? 1 : 0, false, sd, &e))
		fail_msg("%s", sd ? e.msg : "out of memory");
	return sd;
}

struct ship_def *tu_mariner_like(void)
{
	struct ship_def *sd = tu_mariner(NULL);
	const double L = 160.93, B = 23.17, T = 8.23, V = 16630.0;
	sd->p.lpp = L;
	sd->p.beam = B;
	sd->p.draft = T;
	sd->p.rho = 1025.0;
	sd->p.mass = V * 1025.0;
	sd->res.method = SHIP_RES_HOLTROP;
	sd->res.cm = 0.98;
	/* the notes' script took Cwp = (1 + 2 Cb)/3 unrounded (0.69461); with 0.695 flat its
	 * table would read 4163 m^2 and 296.0 kN at 15 kn */
	sd->res.cwp = (1.0 + 2.0 * V / (L * B * T)) / 3.0;
	sd->res.lcb = -0.005;
	sd->res.cstern = 0.0;
	sd->res.wetted = NAN;
	sd->res.k_app = 1.4;
	sd->res.viscosity = 1.19e-6;
	sd->rudder.area = 25.25;
	sd->prop.diameter = 6.7;
	return sd;
}

/* p of S = Sm (1 - |2x/L|^p) holding volume V: p = Cp/(1 - Cp), Cp = V/(Sm L) */
static double fit_p(double vol, double sm, double len)
{
	double cp = vol / (sm * len);
	return cp / (1.0 - cp);
}

void tu_nt_hulls(struct tu_nt_hulls *f)
{
	const double rho = 1025.0; /* the displacements below are masses in sea water */
	memset(f, 0, sizeof *f);
	hull_curve_power(&f->kgv, 283.35, fit_p(36890e3 / rho, 283.35, 225.56), 0.0, 0.5 * 225.56);
	hull_curve_power(&f->olna, 192.77, fit_p(23570e3 / rho, 192.77, 172.82), 0.0, 0.5 * 172.82);
	hull_curve_power(&f->par1, 300.0, 2.0, 0.0, 100.0);
	hull_curve_power(&f->par2, 150.0, 2.0, 0.0, 75.0);
	f->s_kgv = (struct nt_ship){&f->kgv, 31.39, 8.93};
	f->s_olna = (struct nt_ship){&f->olna, 21.34, 9.14};
	f->s_par1 = (struct nt_ship){&f->par1, 25.0, 9.0};
	f->s_par2 = (struct nt_ship){&f->par2, 18.0, 7.0};
	struct ship_def *sd = tu_mariner(NULL);
	nt_ship_init(&f->s_mar, &f->mar, sd);
	assert_true(f->s_mar.curve == &f->mar && f->s_mar.beam == sd->p.beam && f->s_mar.draft == sd->p.draft);
	free(sd);
	nt_opts_default(&f->o);
}

nt_pair *tu_nt_pair(const struct nt_ship *a, const struct nt_ship *b, const struct nt_opts *o)
{
	ab_error e;
	nt_pair *p = nt_pair_create(a, b, o, &e);
	if (!p)
		fail_msg("nt_pair_create: %s", e.msg);
	return p;
}

struct nt_integrals tu_nt_ints(nt_pair *p, double xi, double eta)
{
	struct nt_integrals in;
	ab_error e;
	if (nt_pair_integrals(p, xi, eta, &in, &e))
		fail_msg("nt_pair_integrals(%g, %g): %s", xi, eta, e.msg);
	return in;
}

struct nt_loads tu_nt_loads(nt_pair *p, double xi, double eta, double u1, double u2)
{
	struct nt_loads l;
	ab_error e;
	if (nt_pair_loads(p, xi, eta, u1, u2, &l, &e))
		fail_msg("nt_pair_loads(%g, %g): %s", xi, eta, e.msg);
	return l;
}

void tu_nt_ints_arr(const struct nt_integrals *in, double v[6])
{
	v[0] = in->a;
	v[1] = in->e;
	v[2] = in->b1;
	v[3] = in->c1;
	v[4] = in->b2;
	v[5] = in->c2;
}

void tu_nt_loads_arr(const struct nt_loads *l, double v[6])
{
	v[0] = l->y1;
	v[1] = l->n1;
	v[2] = l->x1;
	v[3] = l->y2;
	v[4] = l->n2;
	v[5] = l->x2;
}

struct nt_loads tu_nt_peak_loads(nt_pair *p, double span, double eta, double u1, double u2)
{
	double pk[6] = {0.0}, v[6];
	for (int i = 0; i <= 30; i++) {
		struct nt_loads l = tu_nt_loads(p, -span + span * i / 15.0, eta, u1, u2);
		tu_nt_loads_arr(&l, v);
		for (int j = 0; j < 6; j++)
			pk[j] = fmax(pk[j], fabs(v[j]));
	}
	return (struct nt_loads){pk[0], pk[1], pk[2], pk[3], pk[4], pk[5]};
}

struct world_config *tu_one_ship(const struct ship_def *sd, const struct ctl_law *law, double u0, double t_end)
{
	struct world_config *cfg = calloc(1, sizeof *cfg);
	if (!cfg)
		fail_msg("out of memory");
	cfg->nships = 1;
	cfg->t_end = t_end;
	cfg->dt_out = 1.0;
	cfg->trim = 1;
	cfg->ship[0].def = *sd;
	cfg->ship[0].u0 = u0;
	cfg->ship[0].law = law;
	struct ctl_def *d = &cfg->ship[0].ctl.def;
	ctl_def_init(d, law);
	d->kp = 4.0;
	d->kd = 20.0;
	ab_error e;
	if ((law->needs & CTL_PROGRAM) && ctl_param_set(d, law, "rudder", 20 * AB_DEG, &e))
		fail_msg("%s", e.msg);
	if (law == &ctl_zigzag_law && ctl_param_set(d, law, "check", 20 * AB_DEG, &e))
		fail_msg("%s", e.msg);
	ctl_failures_none(&cfg->ship[0].fail);
	return cfg;
}

void tu_set(struct world_ship_cfg *s, const char *key, double v)
{
	ab_error e;
	if (ctl_param_set(&s->ctl.def, s->law, key, v, &e))
		fail_msg("%s", e.msg);
}

void tu_law(struct world_ship_cfg *s, const struct ctl_law *law)
{
	struct ctl_def keep = s->ctl.def;
	ctl_def_init(&s->ctl.def, law);
	s->ctl.def.kp = keep.kp;
	s->ctl.def.kd = keep.kd;
	s->ctl.def.speed = keep.speed;
	s->ctl.def.speed_kp = keep.speed_kp;
	s->ctl.def.speed_ki = keep.speed_ki;
	s->law = law;
}

struct ship_def *tu_ship(const char *rel, const struct shipfile_set *sets, size_t nsets)
{
	struct ship_def *sd = calloc(1, sizeof *sd);
	ab_error e;
	if (!sd || shipfile_load(tu_src(rel), sets, nsets, false, sd, &e))
		fail_msg("%s: %s", rel, sd ? e.msg : "out of memory");
	return sd;
}

struct maneuver_result tu_maneuver(const struct ship_def *sd, int kind, double rudder, double check, double speed,
                                   double duration, double dt)
{
	struct maneuver_spec m = {kind, rudder, check, speed, duration, dt, 0.0};
	trace *tr = trace_create();
	struct maneuver_result r;
	ab_error e;
	if (maneuver_run(sd, &m, tr, &r, &e))
		fail_msg("%s", e.msg);
	trace_destroy(tr);
	return r;
}

trace *tu_world_run(const struct world_config *cfg, double *v0, double *delta0)
{
	ab_error e;
	world *w = world_create(cfg, &e);
	if (!w)
		fail_msg("%s", e.msg);
	if (v0) {
		double n;
		world_start_trim(w, 0, v0, delta0, &n);
	}
	trace *tr = trace_create();
	ab_status st = world_run(w, trace_recorder(tr), &e);
	if (st)
		fail_msg("%s: %s", ab_status_name(st), e.msg);
	world_destroy(w);
	return tr;
}

bool tu_near_ok(double got, double want, double tol)
{
	/* false when any of the three is NaN (every comparison with NaN is) */
	return fabs(got - want) <= tol;
}

bool tu_rel_ok(double got, double want, double rtol)
{
	return fabs(got / want - 1.0) <= rtol;
}

void tu_check_near(double got, double want, double tol, const char *expr_got, const char *expr_want,
                   const char *expr_tol, const char *file, int line)
{
	if (tu_near_ok(got, want, tol))
		return;
	print_error("%s:%d: tu_assert_near(%s, %s, %s) failed\n"
	            "    got  = %.17g\n"
	            "    want = %.17g\n"
	            "    |got - want| = %.17g, not <= tol = %.17g\n",
	            file, line, expr_got, expr_want, expr_tol, got, want, fabs(got - want), tol);
	_fail(file, line);
}

void tu_check_rel(double got, double want, double rtol, const char *expr_got, const char *expr_want,
                  const char *expr_rtol, const char *file, int line)
{
	if (tu_rel_ok(got, want, rtol))
		return;
	print_error("%s:%d: tu_assert_rel(%s, %s, %s) failed\n"
	            "    got  = %.17g\n"
	            "    want = %.17g\n"
	            "    got - want = %.17g; |got / want - 1| = %.17g, not <= rtol = %.17g\n",
	            file, line, expr_got, expr_want, expr_rtol, got, want, got - want, fabs(got / want - 1.0), rtol);
	_fail(file, line);
}
