/*
 * prop.c - Wageningen B-series polynomials, open-water tables, the four-quadrant
 * continuation (MARIN's Fourier series of the B-series in the hydrodynamic pitch angle),
 * thrust and torque at any shaft speed and inflow, and Holtrop's wake and thrust
 * deduction.
 *
 * Layer 3 (ship parts). Pure functions; the coefficient tables are const data.
 * Must not know about time or control.
 */
#include "prop.h"

#include <math.h>
#include <string.h>

#include "pchip.h"

struct bterm {
	double c;
	signed char s, t, u, v; /* powers of J, P/D, AE/A0, Z */
};

/* Oosterveld & van Oossanen (1975), "Further computer-analysed data of the Wageningen
 * B-screw series", ISP 22(251), Table 1, Re = 2e6 (as transcribed in
 * ../shared/physics/maneuvering-modular.md §3.2). */
static const struct bterm kt_terms[] = {
	{0.00880496, 0, 0, 0, 0},   {-0.204554, 1, 0, 0, 0},    {0.166351, 0, 1, 0, 0},
	{0.158114, 0, 2, 0, 0},     {-0.147581, 2, 0, 1, 0},    {-0.481497, 1, 1, 1, 0},
	{0.415437, 0, 2, 1, 0},     {0.0144043, 0, 0, 0, 1},    {-0.0530054, 2, 0, 0, 1},
	{0.0143481, 0, 1, 0, 1},    {0.0606826, 1, 1, 0, 1},    {-0.0125894, 0, 0, 1, 1},
	{0.0109689, 1, 0, 1, 1},    {-0.133698, 0, 3, 0, 0},    {0.00638407, 0, 6, 0, 0},
	{-0.00132718, 2, 6, 0, 0},  {0.168496, 3, 0, 1, 0},     {-0.0507214, 0, 0, 2, 0},
	{0.0854559, 2, 0, 2, 0},    {-0.0504475, 3, 0, 2, 0},   {0.0104650, 1, 6, 2, 0},
	{-0.00648272, 2, 6, 2, 0},  {-0.00841728, 0, 3, 0, 1},  {0.0168424, 1, 3, 0, 1},
	{-0.00102296, 3, 3, 0, 1},  {-0.0317791, 0, 3, 1, 1},   {0.0186040, 1, 0, 2, 1},
	{-0.00410798, 0, 2, 2, 1},  {-0.000606848, 0, 0, 0, 2}, {-0.00498190, 1, 0, 0, 2},
	{0.00259830, 2, 0, 0, 2},   {-0.000560528, 3, 0, 0, 2}, {-0.00163652, 1, 2, 0, 2},
	{-0.000328787, 1, 6, 0, 2}, {0.000116502, 2, 6, 0, 2},  {0.000690904, 0, 0, 1, 2},
	{0.00421749, 0, 3, 1, 2},   {0.0000565229, 3, 6, 1, 2}, {-0.00146564, 0, 3, 2, 2},
};

static const struct bterm kq_terms[] = {
	{0.00379368, 0, 0, 0, 0},    {0.00886523, 2, 0, 0, 0},    {-0.0322410, 1, 1, 0, 0},
	{0.00344778, 0, 2, 0, 0},    {-0.0408811, 0, 1, 1, 0},    {-0.108009, 1, 1, 1, 0},
	{-0.0885381, 2, 1, 1, 0},    {0.188561, 0, 2, 1, 0},      {-0.00370871, 1, 0, 0, 1},
	{0.00513696, 0, 1, 0, 1},    {0.0209449, 1, 1, 0, 1},     {0.00474319, 2, 1, 0, 1},
	{-0.00723408, 2, 0, 1, 1},   {0.00438388, 1, 1, 1, 1},    {-0.0269403, 0, 2, 1, 1},
	{0.0558082, 3, 0, 1, 0},     {0.0161886, 0, 3, 1, 0},     {0.00318086, 1, 3, 1, 0},
	{0.0158960, 0, 0, 2, 0},     {0.0471729, 1, 0, 2, 0},     {0.0196283, 3, 0, 2, 0},
	{-0.0502782, 0, 1, 2, 0},    {-0.0300550, 3, 1, 2, 0},    {0.0417122, 2, 2, 2, 0},
	{-0.0397722, 0, 3, 2, 0},    {-0.00350024, 0, 6, 2, 0},   {-0.0106854, 3, 0, 0, 1},
	{0.00110903, 3, 3, 0, 1},    {-0.000313912, 0, 6, 0, 1},  {0.00359850, 3, 0, 1, 1},
	{-0.00142121, 0, 6, 1, 1},   {-0.00383637, 1, 0, 2, 1},   {0.0126803, 0, 2, 2, 1},
	{-0.00318278, 2, 3, 2, 1},   {0.00334268, 0, 6, 2, 1},    {-0.00183491, 1, 1, 0, 2},
	{0.000112451, 3, 2, 0, 2},   {-0.0000297228, 3, 6, 0, 2}, {0.000269551, 1, 0, 1, 2},
	{0.000832650, 2, 0, 1, 2},   {0.00155334, 0, 2, 1, 2},    {0.000302683, 0, 6, 1, 2},
	{-0.000184300, 0, 0, 2, 2},  {-0.000425399, 0, 3, 2, 2},  {0.0000869243, 3, 3, 2, 2},
	{-0.000465900, 0, 6, 2, 2},  {0.0000554194, 1, 6, 2, 2},
};

/* Polynomial in J with coefficients folded over P/D, AE/A0, Z: a[0..3]. */
static void fold(const struct bterm *t, size_t n, double pd, double ae, double z, double a[4])
{
	a[0] = a[1] = a[2] = a[3] = 0.0;
	for (size_t i = 0; i < n; i++)
		a[t[i].s] += t[i].c * pow(pd, t[i].t) * pow(ae, t[i].u) * pow(z, t[i].v);
}

static double poly(const double a[4], double j, double *d)
{
	if (d)
		*d = a[1] + j * (2.0 * a[2] + 3.0 * j * a[3]);
	return a[0] + j * (a[1] + j * (a[2] + j * a[3]));
}

static void raw(const struct prop_curve *c, double j, double *kt, double *kq, double *dkt, double *dkq)
{
	if (c->table) {
		*kt = pchip_eval(c->n, c->j, c->kt, c->dkt, j, dkt);
		*kq = pchip_eval(c->n, c->j, c->kq, c->dkq, j, dkq);
		return;
	}
	*kt = poly(c->at, j, dkt);
	*kq = poly(c->aq, j, dkq);
}

/* ---- four quadrants ------------------------------------------------------------------
 * MARIN's harmonic analysis of the Wageningen B-series four-quadrant measurements, as
 * printed in Roddy, Hess & Faller (2006), "Neural network predictions of the 4-quadrant
 * Wageningen propeller series", NSWCCD-50-TR-2006/004, App. B: Tables B5 (B4-55 P/D 1.0),
 * B13, B4, B14 and B15 (B4-70 at P/D 0.8, 1.0, 1.2, 1.4). Rows
 * k = 0..30 of A_T, B_T, A_Q, B_Q with CT* = (1/100) sum A_T cos k beta + B_T sin k beta
 * and CQ* = -(1/1000) sum A_Q cos k beta + B_Q sin k beta (docs/theory/propulsion.md eq. 2a).
 * Checked against Tabaczek & Bugalski (2014) Table 1, CT*, CQ* at beta = 90 deg
 * (tests/unit/test_prop.c). */
#define FQ_TERMS 31

struct fq_term {
	double at, bt, aq, bq; /* [-] */
};

static const struct fq_term b4_55_p10[FQ_TERMS] = {
	{3.4064, 0, -4.4164, 0},
	{16.145, -63.411, -24.434, 88.771},
	{0.17506, -1.1389, 3.3492, -2.6891},
	{2.9221, 5.2075, -4.9793, -5.5156},
	{-0.56875, -0.82996, -1.3605, 3.0992},
	{-5.2907, 6.4256, 4.6743, -12.714},
	{0.15641, 0.92855, 0.137913, -1.5158},
	{3.9211, -0.59179, -1.9481, 2.8294},
	{-0.50689, -0.37997, 2.6848, 1.1595},
	{-1.4437, 0.18518, -1.0396, -2.8652},
	{0.55005, 0.38178, -2.2505, -0.46642},
	{1.1986, -0.066059, 0.29114, -1.1678},
	{-0.23543, -0.027401, 1.137, -0.91904},
	{0.65241, 1.0085, -2.5187, 0.086949},
	{0.28688, -0.13712, 0.23806, 1.4642},
	{0.173, -0.69713, -0.0042229, 0.1278},
	{-0.21127, 0.27074, -0.67432, -1.3332},
	{0.67966, 0.43689, -0.7663, 0.3962},
	{0.26391, -0.32628, 0.60254, 0.75362},
	{-0.10945, -0.54754, -0.19228, -0.19235},
	{0.02224, 0.14242, -0.63017, 0.39452},
	{0.33699, -0.14012, -0.039738, 1.0624},
	{-0.13877, -0.23628, 0.66197, -0.65197},
	{-0.3114, -0.11184, -0.19484, -0.18034},
	{0.10828, 0.17998, -0.29096, 0.61558},
	{0.11705, -0.18777, 0.69327, 0.44397},
	{-0.048567, -0.10904, 0.015987, -0.27923},
	{-0.1921, 0.013036, -0.34259, 0.09716},
	{0.13741, -0.036628, 0.3656, 0.19218},
	{-0.060125, -0.0993, 0.50379, -0.41757},
	{-0.13257, -0.015754, -0.43807, -0.30054},
};
static const struct fq_term b4_70_p08[FQ_TERMS] = {
	{2.8757, 0, -2.5783, 0},
	{13.007, -77.762, -15.727, 93.08},
	{0.62869, -1.3032, -0.6896, -0.20482},
	{2.8104, 10.58, -5.4402, -13.786},
	{-1.6832, -1.0413, 2.4674, 1.5588},
	{-4.4894, 4.5769, 5.0717, -6.8953},
	{0.37703, 1.4296, -1.1964, -0.19773},
	{3.1647, -0.39612, -3.1161, 3.1295},
	{-0.13492, -0.9917, 1.5838, -0.011366},
	{-1.9905, 2.0759, 1.4925, -4.0967},
	{0.17576, 0.90153, -0.90898, -0.3281},
	{1.975, -0.029877, -1.2135, 0.79539},
	{-0.11063, -0.56354, 0.50126, -0.26624},
	{-0.069828, 0.94773, -1.4143, -1.4536},
	{0.25665, 0.23681, -0.18873, 0.68666},
	{0.80681, -0.53204, 0.15422, 0.45499},
	{-0.18781, -0.071537, 0.17294, -0.84792},
	{0.29821, 0.52768, -1.333, -0.15911},
	{0.48643, 0.0174, -0.2262, 0.59733},
	{0.33893, -0.68105, 0.14299, 0.25445},
	{-0.26851, -0.204, -0.045335, -0.21991},
	{0.096098, 0.14086, -0.40051, 0.47535},
	{0.2145, -0.057914, 0.20629, 0.15397},
	{0.06644, -0.44898, -0.069705, -0.073692},
	{-0.1321, -0.11454, -0.18254, -0.022654},
	{0.016378, -0.012005, -0.056307, 0.47256},
	{0.012367, -0.11932, 0.24282, 0.13061},
	{-0.16113, -0.24427, 0.079606, -0.061311},
	{-0.10536, 0.049882, -0.069503, 0.0097692},
	{-0.041139, 0.063587, 0.080075, 0.13102},
	{-0.0089569, -0.073611, 0.042156, -0.019047},
};
static const struct fq_term b4_70_p10[FQ_TERMS] = {
	{2.6617, 0, -2.2945, 0},
	{17.802, -74.797, -26.989, 110.38},
	{1.3828, -1.3632, -1.8758, -0.52852},
	{2.7871, 10.246, -6.3552, -16.544},
	{-1.624, -1.0865, 2.1668, 1.929},
	{-5.3084, 4.7346, 7.653, -8.448},
	{0.1918, 1.1355, -0.56516, -0.90714},
	{3.8318, -0.9318, -6.2654, 3.1042},
	{-0.22892, -0.72471, 1.9211, 0.68648},
	{-1.8656, 2.3747, 3.3456, -4.5196},
	{0.349, 0.86208, -1.2956, -1.0928},
	{2.2321, 0.0070224, -3.1294, -0.044966},
	{-0.35976, -0.36422, 1.2475, 0.72404},
	{0.13606, 0.91758, -1.4351, -1.5284},
	{0.47192, 0.089383, -0.83201, -0.23983},
	{0.87235, -0.59364, 0.034868, 1.6074},
	{-0.35748, -0.070954, 0.89981, -0.66184},
	{0.35955, 0.48825, -1.4247, -1.2084},
	{0.52896, -0.090587, -1.1064, 0.58384},
	{0.21045, -0.81163, 0.27359, 1.3397},
	{-0.27057, -0.056659, 0.6759, -0.29095},
	{0.10509, 0.12011, -0.57328, -0.089605},
	{0.27733, -0.13042, -0.22609, 0.54988},
	{-0.11596, -0.48187, 0.70691, 0.14626},
	{-0.1745, 0.045412, -0.030228, -0.4838},
	{0.040782, -0.019469, -0.46043, 0.38709},
	{0.099247, -0.21858, 0.25629, 0.72114},
	{-0.3465, -0.16314, 0.76092, -0.13767},
	{-0.12357, 0.14865, 0.0026235, -0.45823},
	{0.063929, 0.10185, -0.19316, 0.1052},
	{0.061933, -0.16735, 0.31487, 0.27547},
};
static const struct fq_term b4_70_p12[FQ_TERMS] = {
	{2.4003, 0, -3.9384, 0},
	{22.762, -71.042, -41.114, 125.78},
	{1.7143, -1.2393, 0.56015, -0.30172},
	{2.1316, 9.2564, -6.7469, -19.193},
	{-1.4846, -1.3138, 0.76472, 3.0528},
	{-5.912, 4.926, 10.259, -9.353},
	{0.025876, 0.78601, 1.6558, -1.6738},
	{4.2514, -1.0738, -9.7787, 2.4956},
	{-0.28765, -0.37068, 0.33065, 1.6433},
	{-1.8761, 2.803, 5.0625, -4.2091},
	{0.50888, 0.48259, -1.2604, -2.3535},
	{2.3192, -0.053271, -4.5527, -1.0521},
	{-0.40999, -0.39799, 0.95818, 1.7638},
	{0.63295, 0.95456, -0.65886, -1.4926},
	{0.6453, 0.00062669, -1.3658, -0.52861},
	{0.55885, -0.99188, -1.4995, 2.1916},
	{-0.30962, 0.031957, 1.2968, 0.29604},
	{0.47413, 0.42703, -0.12656, -1.4969},
	{0.40053, -0.32774, -1.4665, -0.23462},
	{0.099838, -1.0834, -1.163, 2.1835},
	{-0.18166, 0.01807, 0.67022, 0.7094},
	{0.040827, 0.038407, 0.48209, -0.40565},
	{0.038262, -0.31692, -0.42282, 0.43493},
	{-0.41911, -0.39395, 0.39209, 1.01},
	{-0.083219, 0.066227, 0.71664, -0.1704},
	{0.070326, -0.029338, -0.22312, -0.50326},
	{-0.10107, -0.22194, -0.41788, 0.62064},
	{-0.54178, 0.0080383, 0.65396, 0.73711},
	{-0.027507, 0.15926, 0.9811, -0.17595},
	{0.042468, 0.15056, 0.10324, -0.80327},
	{-0.13783, -0.045321, -0.083362, -0.036084},
};
static const struct fq_term b4_70_p14[FQ_TERMS] = {
	{1.8891, 0, -6.273, 0},
	{28.033, -65.683, -59.067, 137.18},
	{1.886, -0.23066, 3.4811, -0.060201},
	{0.59973, 7.4446, -4.3989, -20.555},
	{-1.0858, -1.2398, -0.4052, 3.3632},
	{-6.4362, 4.7921, 11.843, -8.9586},
	{-0.15631, 0.71695, 3.086, -2.6638},
	{5.0311, 0.034276, -13.137, -0.9819},
	{-0.063924, -0.29434, -1.4057, 2.2511},
	{-2.0315, 2.0101, 5.6834, -0.87269},
	{0.60866, 0.27097, 0.26129, -3.1696},
	{1.8917, 0.1648, -4.5913, -3.3156},
	{-0.41935, -0.17983, -0.58107, 2.1286},
	{0.67181, 1.0989, -0.12353, -1.0776},
	{0.6423, -0.16326, -1.6486, -1.3561},
	{0.72715, -1.3135, -4.3524, 2.0842},
	{-0.17483, -0.0030559, 0.95606, 2.0193},
	{0.17548, 0.46619, 2.0063, 0.33011},
	{0.3548, -0.39988, -0.67764, -1.0371},
	{0.0797, -0.74616, -2.086, 1.3432},
	{-0.099109, 0.018552, 0.10021, 1.2629},
	{0.22019, -0.091938, 1.4317, 0.39292},
	{-0.04753, -0.41697, -0.40246, -0.15316},
	{-0.52461, -0.30539, -0.34768, 1.2626},
	{0.053469, 0.14211, 1.1234, 1.106},
	{0.09951, 0.063486, 1.822, -0.76676},
	{-0.16191, -0.27402, -0.34224, -0.71063},
	{-0.34163, 0.0092732, -0.67856, 0.078099},
	{0.025212, 0.11064, 0.8999, 0.70479},
	{0.0046286, -0.017769, 0.8462, -0.66394},
	{-0.20432, 0.0064717, -0.084567, -0.61846},
};

struct fq_screw {
	const char *name;
	double pd, ae;                  /* [-] P/D and AE/A0 of the series screw (all four-bladed) */
	const struct fq_term *t;
};

static const struct fq_screw fq_screws[] = {
	{"B4-55 P/D 1.0", 1.0, 0.55, b4_55_p10}, {"B4-70 P/D 0.8", 0.8, 0.70, b4_70_p08},
	{"B4-70 P/D 1.0", 1.0, 0.70, b4_70_p10}, {"B4-70 P/D 1.2", 1.2, 0.70, b4_70_p12},
	{"B4-70 P/D 1.4", 1.4, 0.70, b4_70_p14},
};

/* The tabulated screw nearest the ship's: distance in P/D and AE/A0 measured in the
 * series' own steps (0.2 and 0.15); the blade number is not compared (all are Z = 4).
 * docs/theory/propulsion.md §2. */
static const struct fq_screw *fq_nearest(double pd, double ae)
{
	const struct fq_screw *best = &fq_screws[0];
	double dbest = AB_INF;
	for (size_t i = 0; i < sizeof fq_screws / sizeof fq_screws[0]; i++) {
		double d = fabs(pd - fq_screws[i].pd) / 0.2 + fabs(ae - fq_screws[i].ae) / 0.15;
		if (d < dbest) {
			dbest = d;
			best = &fq_screws[i];
		}
	}
	return best;
}

void prop_fq_series(const struct prop_curve *c, double beta, double *ct, double *cq)
{
	/* Roddy, Hess & Faller 2006, App. B: docs/theory/propulsion.md eq. 2a; cos k beta and
	 * sin k beta by the angle-addition recurrence */
	const struct fq_term *t = c->fq;
	double c1 = cos(beta), s1 = sin(beta), ck = 1.0, sk = 0.0, st = 0.0, sq = 0.0;
	for (int k = 0; k < FQ_TERMS; k++) {
		st += t[k].at * ck + t[k].bt * sk;
		sq += t[k].aq * ck + t[k].bq * sk;
		double cn = ck * c1 - sk * s1;
		sk = sk * c1 + ck * s1;
		ck = cn;
	}
	*ct = st / 100.0;
	*cq = -sq / 1000.0;
}

/* The ship's own curve as CT*, CQ* at J: K = C* (pi/8) (J^2 + (0.7 pi)^2) (eq. 2b) */
static double star(double k, double j)
{
	const double a = 0.7 * AB_PI;
	return k / (AB_PI / 8.0 * (j * j + a * a));
}

/* 1 at x = 0 falling to 0 at x = 1 with zero slope at both ends (Hermite smoothstep) */
static double fade(double x)
{
	return x <= 0.0 ? 1.0 : (x >= 1.0 ? 0.0 : 1.0 - x * x * (3.0 - 2.0 * x));
}

static void fq_init(struct prop_curve *c)
{
	const struct fq_screw *q = fq_nearest(c->pd, c->ae);
	c->fq = q->t;
	c->fq_name = q->name;
	c->beta0 = atan(c->j0 / (0.7 * AB_PI));
	double kt, kq, dkt, dkq, ct, cq;
	raw(c, 0.0, &kt, &kq, &dkt, &dkq);
	prop_fq_series(c, 0.0, &ct, &cq);
	c->dct0 = star(kt, 0.0) - ct;
	c->dcq0 = star(kq, 0.0) - cq;
	prop_fq_series(c, c->beta0, &ct, &cq);
	c->dctj = 0.0 - ct; /* KT(j0) = 0 by the definition of j0 */
	c->dcqj = star(c->kq0, c->j0) - cq;
}

void prop_fq(const struct prop_curve *c, double beta, double *ct, double *cq)
{
	if (beta >= 0.0 && beta <= c->beta0) {
		double j = 0.7 * AB_PI * tan(beta), kt, kq, dkt, dkq;
		raw(c, j, &kt, &kq, &dkt, &dkq);
		*ct = star(kt, j);
		*cq = star(kq, j);
		return;
	}
	/* the series, shifted onto the own curve at the nearer edge and faded over
	 * PROP_BLEND_WIDTH (docs/theory/propulsion.md eq. 2c) */
	prop_fq_series(c, beta, ct, cq);
	if (beta > c->beta0) {
		double f = fade((beta - c->beta0) / PROP_BLEND_WIDTH);
		*ct += f * c->dctj;
		*cq += f * c->dcqj;
	} else {
		double f = fade(-beta / PROP_BLEND_WIDTH);
		*ct += f * c->dct0;
		*cq += f * c->dcq0;
	}
}

void prop_curve_init(struct prop_curve *c, const struct ship_propeller *p)
{
	memset(c, 0, sizeof *c);
	c->pd = p->pitch_ratio;
	c->ae = p->area_ratio;
	c->z = p->blades;
	fold(kt_terms, sizeof kt_terms / sizeof kt_terms[0], c->pd, c->ae, c->z, c->at);
	fold(kq_terms, sizeof kq_terms / sizeof kq_terms[0], c->pd, c->ae, c->z, c->aq);
	if (p->nj >= 3) {
		c->table = 1;
		c->n = p->nj;
		memcpy(c->j, p->j, p->nj * sizeof p->j[0]);
		memcpy(c->kt, p->kt, p->nj * sizeof p->kt[0]);
		memcpy(c->kq, p->kq, p->nj * sizeof p->kq[0]);
		pchip_slopes(c->n, c->j, c->kt, c->dkt);
		pchip_slopes(c->n, c->j, c->kq, c->dkq);
	}
	/* zero-thrust advance ratio by bisection on [0, 2]: KT(0) > 0 for a working screw */
	double lo = 0.0, hi = 2.0, kt, kq, dkt, dkq;
	raw(c, hi, &kt, &kq, &dkt, &dkq);
	if (kt > 0.0) {
		c->j0 = hi;
	} else {
		for (int it = 0; it < 60; it++) {
			double mid = 0.5 * (lo + hi);
			raw(c, mid, &kt, &kq, &dkt, &dkq);
			if (kt > 0.0)
				lo = mid;
			else
				hi = mid;
		}
		c->j0 = 0.5 * (lo + hi);
	}
	raw(c, c->j0, &kt, &kq, &dkt, &dkq);
	c->kt_slope0 = dkt;
	c->kq0 = kq;
	c->kq_slope0 = dkq;
	fq_init(c);
}

void prop_kt_kq(const struct prop_curve *c, double j, double *kt, double *kq)
{
	if (j < 0.0)
		j = 0.0;
	if (j <= c->j0) {
		double dkt, dkq;
		raw(c, j, kt, kq, &dkt, &dkq);
		return;
	}
	*kt = c->kt_slope0 * (j - c->j0);
	*kq = c->kq0 + c->kq_slope0 * (j - c->j0);
}

double prop_thrust(const struct prop_curve *c, double rho, double d, double n, double va, double *q)
{
	double nd = n * d;
	if (n > 0.0 && va >= 0.0 && va <= c->j0 * nd) {
		/* the first quadrant up to zero thrust: the open-water curve (eq. 1) */
		double kt, kq;
		prop_kt_kq(c, va / nd, &kt, &kq);
		if (q)
			*q = rho * n * n * pow(d, 5) * kq;
		return rho * n * n * pow(d, 4) * kt;
	}
	double w = 0.7 * AB_PI * nd, v2 = va * va + w * w;
	if (!(v2 > 0.0)) {
		/* n = 0 with no inflow: no thrust and no torque, not 0/0 */
		if (q)
			*q = 0.0;
		return 0.0;
	}
	/* T = CT* (pi/8) rho D^2 (va^2 + (0.7 pi n D)^2): docs/theory/propulsion.md eq. 2 */
	double ct, cq;
	prop_fq(c, atan2(va, w), &ct, &cq);
	if (q)
		*q = cq * AB_PI / 8.0 * rho * d * d * d * v2;
	return ct * AB_PI / 8.0 * rho * d * d * v2;
}

double prop_windmill_beta(const struct prop_curve *c)
{
	/* bisection on CQ*(beta) between zero thrust (CQ* > 0: the screw still takes torque)
	 * and the locked screw at 90 deg; docs/theory/propulsion.md eq. 10 */
	double lo = c->beta0, hi = 0.5 * AB_PI, ct, cq;
	prop_fq(c, hi, &ct, &cq);
	if (!(cq < 0.0))
		return hi;
	prop_fq(c, lo, &ct, &cq);
	if (!(cq > 0.0))
		return lo;
	for (int it = 0; it < 60; it++) {
		double mid = 0.5 * (lo + hi);
		prop_fq(c, mid, &ct, &cq);
		if (cq > 0.0)
			lo = mid;
		else
			hi = mid;
	}
	return 0.5 * (lo + hi);
}

double prop_windmill_rpm(double beta_w, double d, double va)
{
	/* beta = atan2(va, 0.7 pi n D) held at beta_w: n = va / (0.7 pi D tan beta_w); eq. 10 */
	if (!(va > 0.0) || !(beta_w < 0.5 * AB_PI))
		return 0.0;
	return va / (0.7 * AB_PI * d * tan(beta_w));
}

/* Holtrop 1984, twin screws: w and t from CB, CV and D/sqrt(BT); docs/theory/propulsion.md eq. 5b, 6b */
static double holtrop_twin(const struct ship_def *sd, double cv, int wake)
{
	const struct ship_particulars *p = &sd->p;
	double cb = (p->mass / p->rho) / (p->lpp * p->beam * p->draft);
	double dbt = sd->prop.diameter / sqrt(p->beam * p->draft);
	return wake ? 0.3095 * cb + 10.0 * cv * cb - 0.23 * dbt : 0.325 * cb - 0.1885 * dbt;
}

double prop_holtrop_wake(const struct ship_def *sd, double cv, double wetted)
{
	if (sd->prop.count == 2)
		return holtrop_twin(sd, cv, 1);
	/* Holtrop 1984, single screw; docs/theory/propulsion.md eq. 5 */
	const struct ship_particulars *p = &sd->p;
	const struct ship_resistance *r = &sd->res;
	double L = p->lpp, B = p->beam, T = p->draft, D = sd->prop.diameter;
	double cb = (p->mass / p->rho) / (L * B * T), cp = cb / r->cm, lcb = 100.0 * r->lcb;
	double cp1 = 1.45 * cp - 0.315 - 0.0225 * lcb;
	double c20 = 1.0 + 0.015 * r->cstern;
	double bt = B / T;
	double c8 = bt < 5.0 ? B * wetted / (L * D * T) : wetted * (7.0 * bt - 25.0) / (L * D * (bt - 3.0));
	double c9 = c8 < 28.0 ? c8 : 32.0 - 16.0 / (c8 - 24.0);
	double td = T / D;
	double c11 = td < 2.0 ? td : 0.0833333 * td * td * td + 1.33333;
	double c19 = cp < 0.7 ? 0.12997 / (0.95 - cb) - 0.11056 / (0.95 - cp)
	                      : 0.18567 / (1.3571 - r->cm) - 0.71276 + 0.38648 * cp;
	return c9 * c20 * cv * (L / T) * (0.050776 + 0.93405 * c11 * cv / (1.0 - cp1)) +
	       0.27915 * c20 * sqrt(B / (L * (1.0 - cp1))) + c19 * c20;
}

double prop_holtrop_thrust_deduction(const struct ship_def *sd)
{
	if (sd->prop.count == 2)
		return holtrop_twin(sd, 0.0, 0);
	/* Holtrop 1984, single screw; docs/theory/propulsion.md eq. 6 (sqrt(BT)/D, D the
	 * propeller diameter) */
	const struct ship_particulars *p = &sd->p;
	const struct ship_resistance *r = &sd->res;
	double L = p->lpp, B = p->beam, T = p->draft, D = sd->prop.diameter;
	double cb = (p->mass / p->rho) / (L * B * T), cp = cb / r->cm, lcb = 100.0 * r->lcb;
	return 0.25014 * pow(B / L, 0.28956) * pow(sqrt(B * T) / D, 0.2624) /
	           pow(1.0 - cp + 0.0225 * lcb, 0.01762) +
	       0.0015 * r->cstern;
}
