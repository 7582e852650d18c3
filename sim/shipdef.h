/*
 * shipdef.h - everything abeam knows about one ship, as plain data in SI units.
 *
 * Layer 1 (geometry and particulars). The loaders in scenarios/ fill a ship_def from a
 * ship file; the hull, hydrodynamics and ship layers read it. Frames: x forward of
 * midship (the reference point), y to port, z up from the calm waterline. Angles in rad,
 * positive rudder angle turns the ship to starboard (docs/theory/axes.md).
 * shipdef_complete derives what a file may leave out (parametric sections, GM, rudder
 * and propeller positions, form coefficients) from what it gives.
 * Must not: model forces or time, allocate, or know where the data came from.
 */
#ifndef SHIPDEF_H
#define SHIPDEF_H

#include <stddef.h>

#include "ab.h"

/* Fixed tables (plain data, no allocation), sized far above real inputs: a lines plan has
 * 21 to 41 stations, a CFD or lines-program export 200 to 300 with 20 to 40 points each;
 * 512 stations and 8192 offset points take those with room, for about 170 kB a ship. */
#define SHIPDEF_MAX_STATIONS 512 /* sections or waterline points per hull */
#define SHIPDEF_MAX_TABLE 64     /* rows of a resistance or open-water table */
#define SHIPDEF_MAX_OFFSET_POINTS 8192 /* offset points over all stations of a hull */
#define SHIPDEF_NAME 64
#define SHIPDEF_MAX_WARNINGS 8 /* loader warnings kept per ship (defaults and plausibility) */

/* Main particulars and mass properties. */
struct ship_particulars {
	double lpp;          /* [m] length between perpendiculars */
	double beam;         /* [m] moulded beam at the waterline */
	double draft;        /* [m] mean draft */
	double mass;         /* [kg] displacement mass */
	double kg;           /* [m] height of the CG above the keel (= zg + draft) */
	double lcg;          /* [m] x of the centre of gravity, ship-fixed, + forward of midship */
	double zg;           /* [m] z of the centre of gravity, + up from the waterline */
	double kxx;          /* [m] roll radius of gyration about the CG */
	double kzz;          /* [m] yaw radius of gyration about the CG */
	double kyy;          /* [m] pitch radius of gyration about the CG; NaN (or <= 0): 0.25 lpp */
	double rho;          /* [kg/m^3] water density */
	double gm;           /* [m] transverse metacentric height; NaN: from the hull's hydrostatics */
	double speed;        /* [m/s] nominal (service or test) speed */
};

/* Sectional data along the hull, stations ordered from stern to bow. */
struct ship_sections {
	size_t n;                            /* number of stations, 0 when absent */
	double x[SHIPDEF_MAX_STATIONS];      /* [m] station, ship-fixed, + forward of midship */
	size_t narea;                        /* entries of area (must equal n) */
	double area[SHIPDEF_MAX_STATIONS];   /* [m^2] submerged sectional area */
	size_t nbeam;                        /* entries of beam (0 or n) */
	double beam[SHIPDEF_MAX_STATIONS];   /* [m] waterline beam of the section */
	size_t ndraft;                       /* entries of draft (0 or n) */
	double draft[SHIPDEF_MAX_STATIONS];  /* [m] draft of the section */
};

/* Parametric sectional-area curve, used when no table is given. The coefficient form
 * (docs/theory/hull.md §2a) generates a table of `stations` sections and a waterline from
 * the form coefficients a planner has. */
enum ship_form { SHIP_FORM_TABLE = 0, SHIP_FORM_PARABOLIC = 1, SHIP_FORM_COEFFICIENTS = 2 };
struct ship_form_def {
	int form;              /* enum ship_form */
	double midship_area;   /* [m^2] area at midship; NaN: from displacement */
	double volume;         /* [m^3] displaced volume the curve is scaled to; NaN: as the parabola gives */
	double displacement;   /* [kg] mass the curve is scaled to (volume = displacement / rho); NaN: none */
	double exponent;       /* [-] p of S = Sm (1 - |2x/L|^p); 2 is the parabola; NaN: fitted to volume */
	int stations;          /* [-] stations generated for tables and plots */
	double cb;             /* [-] coefficients: block coefficient V/(L B T); NaN: from the displacement */
	double cp;             /* [-] coefficients: prismatic coefficient V/(Sm L); NaN: Cb/Cm */
	double cm;             /* [-] coefficients: midship coefficient Sm/(B T); NaN: Cb/Cp */
	double cwp;            /* [-] coefficients: waterplane coefficient Awp/(L B); NaN: no waterline generated */
	double lcb;            /* [m] coefficients: x of the centre of buoyancy, + forward of midship; NaN: the lcg */
	double p_fwd, p_aft;   /* [-] coefficients: exponents of the fore and after bodies (output) */
	double q_wl;           /* [-] coefficients: exponent of the waterline (output; NaN: none generated) */
};

/* Waterline outline (for clearance); half-breadths at stations, stern to bow. */
struct ship_waterline {
	size_t n;                                  /* 0: derived from the sections' beams */
	double x[SHIPDEF_MAX_STATIONS];            /* [m] ship-fixed, + forward of midship */
	size_t nhb;                                /* entries of half_breadth (must equal n) */
	double half_breadth[SHIPDEF_MAX_STATIONS]; /* [m] >= 0 */
};

/* Rudder and steering gear. */
enum ship_lift_slope { SHIP_LIFT_FUJII = 0, SHIP_LIFT_SODING = 1 };
struct ship_rudder {
	double area;          /* [m^2] movable rudder area */
	double aspect;        /* [-] geometric aspect ratio span^2/area */
	double aspect_eff;    /* [-] aspect ratio the lift slope sees; NaN: the geometric */
	double x;             /* [m] ship-fixed x of the rudder stock; NaN: -lpp/2 */
	double z;             /* [m] z of the centre of effort, + up; NaN: half a span above the keel (or -draft/2) */
	double max_angle;     /* [rad] mechanical limit of |delta| */
	double max_rate;      /* [rad/s] steering-gear rate limit of |d delta/dt| */
	double time_constant; /* [s] first-order servo lag; 0: none given, RUDDER_TAU_MIN (0.1 s) used */
	double gamma;         /* [-] flow-rectification factor (1: no straightening) */
	double stall_angle;   /* [rad] effective angle of attack where lift stops growing */
	double a_h;           /* [-] rudder-induced hull side force as a fraction of the rudder's */
	double x_h;           /* [m] x where that hull force acts; NaN: -0.45 lpp */
	double t_r;           /* [-] steering resistance deduction */
	int lift_slope;       /* enum ship_lift_slope */
	int count;            /* [-] rudders: 1, or 2 (one behind each screw of a twin-screw ship); 0: one per screw */
	double spacing;       /* [m] lateral distance between the two rudder stocks (y = +-spacing/2); NaN: the shafts' */
};

/* Propeller, engine and speed control. */
struct ship_propeller {
	double diameter;      /* [m] */
	double pitch_ratio;   /* [-] P/D of the Wageningen B-series screw */
	double area_ratio;    /* [-] expanded blade area ratio AE/A0 */
	int blades;           /* [-] number of blades Z */
	double wake;          /* [-] wake fraction w; NaN: Holtrop 1984 */
	double thrust_deduction; /* [-] t; NaN: Holtrop 1984 */
	double x;             /* [m] ship-fixed x of the propeller; NaN: rudder x + 0.7 diameter */
	double km;            /* [-] Brix slipstream factor at the rudder (0.5 at the disc, 1 far) */
	double rpm_max;       /* [1/s] largest shaft speed (rev/s) */
	double rpm_rate;      /* [1/s^2] largest |dn/dt| */
	double time_constant; /* [s] first-order lag of the shaft speed behind its order */
	double astern_power;  /* [-] power available astern as a fraction of ahead (full astern: max rpm times its cube root) */
	double astern_reversal; /* [-] shaft speed, fraction of the max rpm, below which the engine can be started astern */
	int count;            /* [-] screws: 1 on the centreline, or 2 (port and starboard, each as this block describes) */
	double spacing;       /* [m] lateral distance between the two shafts (y = +-spacing/2); twin screws only */
	size_t nj;            /* rows of an open-water table; 0: B-series polynomials */
	double j[SHIPDEF_MAX_TABLE];  /* [-] advance ratio */
	size_t nkt, nkq;              /* entries of kt and kq (must equal nj) */
	double kt[SHIPDEF_MAX_TABLE]; /* [-] thrust coefficient */
	double kq[SHIPDEF_MAX_TABLE]; /* [-] torque coefficient */
};

/* Calm-water resistance. */
enum ship_resist { SHIP_RES_HOLTROP = 0, SHIP_RES_TABLE = 1, SHIP_RES_COEFFICIENT = 2 };
struct ship_resistance {
	int method;           /* enum ship_resist */
	double ct;            /* [-] total resistance coefficient on wetted surface (coefficient method) */
	double cm;            /* [-] midship section coefficient; NaN: from the sections */
	double cwp;           /* [-] waterplane coefficient; NaN: from the waterline */
	double lcb;           /* [-] LCB in fraction of lpp, + forward of midship; NaN: from sections */
	double cstern;        /* [-] Holtrop stern shape parameter (-25 pram .. 10 U-shape) */
	double wetted;        /* [m^2] wetted surface; NaN: Holtrop's estimate */
	double k_app;         /* [-] appendage form factor 1 + k2 for the rudder */
	double viscosity;     /* [m^2/s] kinematic viscosity of water */
	size_t n;             /* rows of the table method */
	double table_speed[SHIPDEF_MAX_TABLE]; /* [m/s] */
	size_t nforce;                         /* entries of table_force (must equal n) */
	double table_force[SHIPDEF_MAX_TABLE]; /* [N] */
};

/* Roll. */
enum ship_roll { SHIP_ROLL_FROZEN = 0, SHIP_ROLL_FREE = 1 };
struct ship_roll_def {
	int mode;             /* enum ship_roll: frozen keeps phi = 0 (3-DOF in the plane) */
	double damping;       /* [-] fraction of critical roll damping */
	double added_inertia; /* [-] roll added inertia as a fraction of the rigid-body Ixx */
};

/* Abkowitz-type derivative set (MARINER form, Chislett & Strom-Tejsen 1965, as in MSS
 * mariner.m), prime system on lpp and the instantaneous speed U. Rigid-body Coriolis
 * terms are lumped into Yr, Nr, Xrv as in the published set (docs/theory/maneuvering.md). */
enum ship_surge { SHIP_SURGE_POLYNOMIAL = 0, SHIP_SURGE_PROPELLER = 1 };
struct ship_derivatives {
	double u0;            /* [m/s] speed the set is written about */
	double m, iz, xg;     /* [-] m', Iz', xG' of the test condition */
	double Xudot, Xu, Xuu, Xuuu, Xvv, Xrr, Xdd, Xudd, Xrv, Xvd, Xuvd;            /* [-] */
	double Yvdot, Yrdot, Yv, Yr, Yvvv, Yvvr, Yvu, Yru, Yd, Yddd, Yud, Yuud,
	       Yvdd, Yvvd, Y0, Y0u, Y0uu;                                           /* [-] */
	double Nvdot, Nrdot, Nv, Nr, Nvvv, Nvvr, Nvu, Nru, Nd, Nddd, Nud, Nuud,
	       Nvdd, Nvvd, N0, N0u, N0uu;                                           /* [-] */
	double scale;         /* [-] the factor the file's numbers are written in (1e-5) */
	int bias;             /* [-] 1: keep Y0, N0 (zero-rudder asymmetry); 0: drop them */
	int surge;            /* enum ship_surge: the set's X(u) polynomial or propeller - resistance */
};

/* Slender-body hull forces (Soding 1982 type; docs/theory/maneuvering.md §3). */
enum ship_stern { SHIP_STERN_CLASSIC = 0, SHIP_STERN_FROZEN = 1, SHIP_STERN_FACTOR = 2 };
struct ship_slender {
	int stern;            /* enum ship_stern */
	double stern_factor;  /* [-] c_T for SHIP_STERN_FACTOR */
	double cd;            /* [-] sectional cross-flow drag coefficient; NaN: Hoerner's curve */
	double ctn;           /* [-] C_TN of the surge coupling term (seed: 1.0) */
	double xudot;         /* [-] surge added mass as a fraction of the mass */
};

/* MMG standard model (Yasukawa & Yoshimura 2015): hull, propeller and rudder
 * coefficients, nondimensional on 1/2 rho lpp d U^2 (forces) and lpp (lengths). */
struct ship_mmg {
	double R0, Xvv, Xvr, Xrr, Xvvvv;                 /* [-] hull surge */
	double Yv, Yr, Yvvv, Yvvr, Yvrr, Yrrr;           /* [-] hull sway */
	double Nv, Nr, Nvvv, Nvvr, Nvrr, Nrrr;           /* [-] hull yaw */
	double mx, my, jz;                               /* [-] added masses m'x, m'y, J'z */
	double tP, wP0, k0, k1, k2, xP, C1, C2pos, C2neg; /* [-] propeller */
	double tR, aH, xH, xR, gamma_neg, gamma_pos, lR, epsilon, kappa, f_alpha; /* [-] rudder */
	double rudder_span;                              /* [m] H_R */
};

enum ship_model_kind { SHIP_MODEL_DERIVATIVE = 0, SHIP_MODEL_SLENDER = 1, SHIP_MODEL_MMG = 2 };

/* The hull form: a sectional-area table or a parametric curve, and the waterline. */
/* Section offsets (the hull's shape for seakeeping): per station, points from the keel
 * to the waterline on the port side, stern to bow. The sectional areas and waterline
 * follow from them when no table is given. */
struct ship_offsets {
	size_t n;                                 /* [-] stations; 0: none given */
	double x[SHIPDEF_MAX_STATIONS];           /* [m] station, ship-fixed, + forward of midship */
	size_t first[SHIPDEF_MAX_STATIONS];       /* [-] index of the station's first point in y, z */
	size_t count[SHIPDEF_MAX_STATIONS];       /* [-] points of the station, keel to waterline */
	size_t npoints;                           /* [-] points used in y and z */
	double y[SHIPDEF_MAX_OFFSET_POINTS];      /* [m] half-breadth, >= 0 */
	double z[SHIPDEF_MAX_OFFSET_POINTS];      /* [m] height above the keel (baseline), the last = draft */
};

struct ship_hull {
	struct ship_offsets off;
	struct ship_form_def form;
	struct ship_sections sec;
	struct ship_waterline wl;
};

/* Where the data came from (for reports and `abeam check`). */
struct ship_source {
	char from[256];       /* base ship file of a derived ship, "" when not derived */
	double froude_scale;  /* [-] geometric scale applied to the base (1 when not derived) */
	int hull_only;        /* [-] 1: a hull-form-only file (enough for `abeam forces`) */
	int nwarnings;        /* [-] entries of warnings */
	ab_error warnings[SHIPDEF_MAX_WARNINGS]; /* the defaults the loader applied and its plausibility
	                                          * warnings, each at its key (status AB_OK) */
};

struct ship_def {
	char name[SHIPDEF_NAME];
	struct ship_source source;
	struct ship_particulars p;
	struct ship_hull hull;
	struct ship_rudder rudder;
	struct ship_propeller prop;
	struct ship_resistance res;
	struct ship_roll_def roll;
	int model;            /* enum ship_model_kind: which hull-force back-end */
	struct ship_derivatives deriv;
	struct ship_slender slender;
	struct ship_mmg mmg;
};

/* Fills the derived fields of sd (those left NaN by the loader) and checks that the
 * parts agree with each other: the sections' volume against the displacement, the
 * parametric form's inputs, positive GM. On failure returns AB_EINPUT with err->field
 * naming the field path (the loader adds the position in the file). */
AB_NODISCARD ab_status shipdef_complete(struct ship_def *sd, ab_error *err);

/* Figures derived from a completed ship, for `abeam check` and the report's data sheet. */
struct shipdef_summary {
	double volume;          /* [m^3] displacement / rho (NaN for a hull-only file) */
	double section_volume;  /* [m^3] integral of the sectional areas */
	double lcb;             /* [m] centroid of the sectional areas, + forward of midship */
	double max_area;        /* [m^2] largest sectional area */
	double cb, cp, cm, cwp; /* [-] block, prismatic, midship, waterplane coefficients */
	double waterplane;      /* [m^2] waterplane area */
	double kb, bm;          /* [m] centre of buoyancy above the keel (Morrish), metacentric radius */
	double m_prime;         /* [-] m / (1/2 rho L^3) */
	double iz_prime;        /* [-] m kzz^2 / (1/2 rho L^5) */
	double xg_prime;        /* [-] lcg / L */
	double froude;          /* [-] nominal speed / sqrt(g L) */
	double rudder_span;     /* [m] sqrt(area aspect) */
};
void shipdef_summarize(const struct ship_def *sd, struct shipdef_summary *out);

#endif
