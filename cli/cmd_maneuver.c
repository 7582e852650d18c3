/*
 * cmd_maneuver.c - `abeam maneuver turning|zigzag|step SHIP`: the standard maneuvers with
 * their IMO measures, and the autopilot step test with its measures and linear
 * predictions, as JSON on stdout; the time series as CSV and a plot.
 *
 * Layer 7 (command line). Runs sim/maneuver.c, writes through reports/. Must not hold
 * physics.
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../reports/fig.h"
#include "../reports/json.h"
#include "../reports/outfile.h"
#include "../reports/series.h"
#include "../scenarios/units.h"
#include "../sim/hf.h"
#include "../sim/maneuver.h"
#include "../reports/fig_step.h"
#include "cli.h"
#include "plotting.h"

static const char maneuver_help[] =
	"usage: abeam maneuver turning SHIP [--rudder ANGLE] [options]\n"
	"       abeam maneuver zigzag SHIP --rudder ANGLE --switch ANGLE [options]\n"
	"       abeam maneuver crash_stop SHIP [--rudder ANGLE] [options]\n"
	"       abeam maneuver step SHIP --kp GAIN --kd TIME --change ANGLE [--controller pd|los] [options]\n"
	"\n"
	"Runs a standard maneuver (IMO MSC.137(76)) from a steady straight approach: the ship\n"
	"starts trimmed on a straight course at the approach speed, the rudder is ordered at\n"
	"t = 0 and the engine setting is kept. Positive rudder turns to starboard. Prints the\n"
	"measures and the IMO criteria as JSON on stdout.\n"
	"\n"
	"`crash_stop` is the full astern stopping test: full astern is ordered at t = 0 (the\n"
	"engine stopped, started astern when the shaft has run down to the reversal speed,\n"
	"then driven to full astern), the rudder held (default amidships); the ship is dead in\n"
	"the water when its speed through the water reaches 0. Prints the time to stop, the\n"
	"head reach, the track reach and the lateral deviation, and the track reach against\n"
	"MSC.137(76)'s 15 L.\n"
	"\n"
	"`step` is the autopilot step test: the ship, steady on its straight course under its\n"
	"autopilot, is ordered a new heading at t = 0 (pd: the ordered heading steps; los: the\n"
	"track turns about the ship). Prints the response's measures (rise time 10-90 %,\n"
	"overshoot, period, settling time, time to the new heading, the largest rudder and its\n"
	"margin) and beside them the linear predictions from the hull's linear derivatives:\n"
	"Nomoto's K and T, the closed loop's natural frequency and damping, and the response of\n"
	"the linear sway-yaw model (docs/tuning.md).\n"
	"\n"
	"  --rudder ANGLE     rudder order, e.g. 35 deg (turning: default 35 deg; crash_stop:\n"
	"                     default 0)\n"
	"  --switch ANGLE     zigzag: heading change at which the rudder is reversed, e.g. 20 deg\n"
	"  --speed SPEED      approach speed, e.g. 15 kn or 7.7 m/s (default: the ship's nominal\n"
	"                     speed)\n"
	"  --duration TIME    length of the run, e.g. 1800 s or 30 min (default 1200 s turning,\n"
	"                     900 s zigzag, 1800 s crash_stop, Froude-scaled by sqrt(L/160.93 m)\n"
	"                     for other lengths;\n"
	"                     step: 3 times the linear model's settling time, 10 to 200 L/U)\n"
	"  --dt TIME          sampling interval of the time series (default 1 s, Froude-scaled)\n"
	"  --controller LAW   step: pd (default) or los (lookahead line of sight)\n"
	"  --kp GAIN          step: rudder per heading error, a plain number (deg per deg)\n"
	"  --kd TIME          step: rudder per yaw rate, with its unit: 20s (deg per deg/s),\n"
	"                     or 0.33min (deg per deg/min)\n"
	"  --change ANGLE     step: the new heading, + to starboard, e.g. 10deg or -5deg\n"
	"  --lookahead LENGTH step, los: lookahead distance with its unit, 500m or 3L (ship\n"
	"                     lengths); default: the law's, 500 m\n"
	"  --band ANGLE       step: settling band (default 2 % of the change, at least 0.2 deg)\n"
	"  --csv FILE         write the time series (units in the header)\n"
	"  --plot FILE        draw the track with the ship's outline (.png, .svg or .pdf);\n"
	"                     step: heading and rudder against time with the measures\n"
	"  --set PATH=VALUE   override a field of the ship file (repeatable)\n"
	"  --strict           exit with code 4 when an IMO criterion is not met\n"
	"  -h, --help         this text\n"
	"Every number needs its unit: a bare one (--rudder 35) is refused, with the fix;\n"
	"a bare 0 is taken (zero in every unit).\n"
	"\n"
	"examples:\n"
	"  abeam maneuver turning scenarios/ships/mariner.yaml --rudder \"35 deg\" --plot turn.png\n"
	"  abeam maneuver zigzag scenarios/ships/kvlcc2-l7.yaml --rudder 20deg --switch 20deg --csv zz.csv\n"
	"  abeam maneuver crash_stop scenarios/ships/mariner.yaml --set model=slender_body\n"
	"  abeam maneuver step scenarios/ships/mariner.yaml --kp 4 --kd 20s --change 10deg --plot step.png\n"
	"  abeam maneuver step scenarios/ships/mariner.yaml --controller los --kp 4 --kd 20s --change 10deg \\\n"
	"      --lookahead 3L\n";

struct mopts {
	const char *kind;
	const char *ship;
	const char *rudder, *check, *speed, *duration, *dt;
	const char *controller, *kp, *kd, *change, *lookahead, *band; /* step */
	const char *csv, *plot;
	int strict;
	struct cli_sets sets;
};

static int set_opt(struct mopts *o, int ch, char *arg)
{
	switch (ch) {
	case 'r': o->rudder = arg; break;
	case 'w': o->check = arg; break;
	case 'u': o->speed = arg; break;
	case 'T': o->duration = arg; break;
	case 'd': o->dt = arg; break;
	case 'c': o->csv = arg; break;
	case 'p': o->plot = arg; break;
	case 'S': o->strict = 1; break;
	case 'C': o->controller = arg; break;
	case 'P': o->kp = arg; break;
	case 'D': o->kd = arg; break;
	case 'H': o->change = arg; break;
	case 'L': o->lookahead = arg; break;
	case 'B': o->band = arg; break;
	case 's': return cli_add_set(&o->sets, arg) ? 0 : CLI_USAGE;
	default: return cli_usage_error("maneuver", "unknown option");
	}
	return 0;
}

/* The options that belong to one kind of maneuver only. */
static int check_kind(const struct mopts *o)
{
	int step = !strcmp(o->kind, "step");
	if (strcmp(o->kind, "turning") && strcmp(o->kind, "zigzag") && strcmp(o->kind, "crash_stop") && !step)
		return cli_usage_error("maneuver", "unknown maneuver \"%s\" (turning, zigzag, crash_stop or step)", o->kind);
	if (!strcmp(o->kind, "crash_stop") && o->check)
		return cli_usage_error("maneuver", "--switch is the zigzag's");
	if (!strcmp(o->kind, "zigzag") && (!o->rudder || !o->check))
		return cli_usage_error("maneuver", "a zigzag needs --rudder and --switch");
	if (!step && (o->controller || o->kp || o->kd || o->change || o->lookahead || o->band))
		return cli_usage_error("maneuver", "--controller, --kp, --kd, --change, --lookahead and --band are the step "
		                                   "test's");
	if (step && (o->rudder || o->check || o->strict))
		return cli_usage_error("maneuver", "the step test takes no --rudder, --switch or --strict: the autopilot "
		                                   "orders the rudder");
	if (step && (!o->kp || !o->kd || !o->change))
		return cli_usage_error("maneuver", "a step test needs --kp, --kd and --change");
	if (step && o->controller && strcmp(o->controller, "pd") && strcmp(o->controller, "los"))
		return cli_usage_error("maneuver", "--controller: \"%s\" is not pd or los", o->controller);
	if (step && o->lookahead && !(o->controller && !strcmp(o->controller, "los")))
		return cli_usage_error("maneuver", "--lookahead is the LOS autopilot's (--controller los)");
	return 0;
}

static int parse_opts(int argc, char **argv, struct mopts *o)
{
	static const struct option opts[] = {
		{"rudder", required_argument, NULL, 'r'},     {"switch", required_argument, NULL, 'w'},
		{"speed", required_argument, NULL, 'u'},      {"duration", required_argument, NULL, 'T'},
		{"dt", required_argument, NULL, 'd'},         {"csv", required_argument, NULL, 'c'},
		{"plot", required_argument, NULL, 'p'},       {"set", required_argument, NULL, 's'},
		{"strict", no_argument, NULL, 'S'},           {"controller", required_argument, NULL, 'C'},
		{"kp", required_argument, NULL, 'P'},         {"kd", required_argument, NULL, 'D'},
		{"change", required_argument, NULL, 'H'},     {"lookahead", required_argument, NULL, 'L'},
		{"band", required_argument, NULL, 'B'},       {"help", no_argument, NULL, 'h'},
		{NULL, 0, NULL, 0}};
	memset(o, 0, sizeof *o);
	int ch, rc;
	optind = 1;
	while ((ch = getopt_long(argc, argv, "h", opts, NULL)) != -1) {
		if (ch == 'h') {
			fputs(maneuver_help, stdout);
			return -1;
		}
		if ((rc = set_opt(o, ch, optarg)) != 0)
			return rc;
	}
	if (optind + 2 != argc)
		return cli_usage_error("maneuver", "expected a maneuver (turning, zigzag, crash_stop or step) and a SHIP file");
	o->kind = argv[optind];
	o->ship = argv[optind + 1];
	return check_kind(o);
}

static int build_spec(const struct mopts *o, const struct ship_def *sd, struct maneuver_spec *m)
{
	double tscale = sqrt(sd->p.lpp / 160.93);
	m->kind = !strcmp(o->kind, "zigzag") ? CTL_PROG_ZIGZAG : !strcmp(o->kind, "crash_stop") ? CTL_PROG_STOP
	                                                                                       : CTL_PROG_TURN;
	m->rudder = m->kind == CTL_PROG_STOP ? 0.0 : 35.0 * AB_DEG;
	m->check = 0.0;
	m->speed = AB_NAN;
	m->duration = (m->kind == CTL_PROG_TURN ? 1200.0 : m->kind == CTL_PROG_STOP ? 1800.0 : 900.0) * tscale;
	m->dt = 1.0 * tscale;
	m->rtol = 0.0;
	int rc = 0;
	if (o->rudder)
		rc = rc ? rc : cli_quantity("maneuver", "--rudder", o->rudder, UNITS_ANGLE, "deg", &m->rudder);
	if (o->check)
		rc = rc ? rc : cli_quantity("maneuver", "--switch", o->check, UNITS_ANGLE, "deg", &m->check);
	if (o->speed)
		rc = rc ? rc : cli_quantity("maneuver", "--speed", o->speed, UNITS_SPEED, "kn", &m->speed);
	if (o->duration)
		rc = rc ? rc : cli_quantity("maneuver", "--duration", o->duration, UNITS_TIME, "s", &m->duration);
	if (o->dt)
		rc = rc ? rc : cli_quantity("maneuver", "--dt", o->dt, UNITS_TIME, "s", &m->dt);
	if (rc)
		return rc;
	if ((m->kind != CTL_PROG_STOP && !(fabs(m->rudder) > 0)) || fabs(m->rudder) > sd->rudder.max_angle + 1e-12)
		return cli_usage_error("maneuver", "--rudder must be non-zero and within the ship's limit of %.1f deg",
		                       sd->rudder.max_angle / AB_DEG);
	if (m->kind == CTL_PROG_ZIGZAG && !(m->check > 0 && m->check < 90.0 * AB_DEG))
		return cli_usage_error("maneuver", "--switch must be between 0 and 90 deg");
	if (isfinite(m->speed) && !(m->speed > 0.0))
		return cli_usage_error("maneuver", "--speed must be positive");
	if (!(m->duration > 0 && m->duration <= 86400.0) || !(m->dt > 0 && m->dt <= m->duration))
		return cli_usage_error("maneuver", "--duration and --dt must be positive, dt no longer than the run");
	return 0;
}

static void criterion(struct json *j, const char *key, double value, double limit, int ok, const char *unit)
{
	json_begin_object(j, key);
	json_number(j, "value", value);
	json_number(j, "limit", limit);
	json_string(j, "unit", unit);
	if (ok < 0)
		json_null(j, "pass");
	else
		json_bool(j, "pass", ok);
	json_end_object(j);
}

static int write_turning(struct json *j, const struct imo_turning *t)
{
	double L = t->lpp;
	json_number(j, "advance_m", t->advance);
	json_number(j, "transfer_m", t->transfer);
	json_number(j, "tactical_diameter_m", t->tactical_diameter);
	json_number(j, "steady_turning_diameter_m", t->steady_diameter);
	json_number(j, "fitted_turning_diameter_m", t->fitted_diameter);
	json_number(j, "steady_speed_mps", t->steady_speed);
	json_number(j, "steady_yaw_rate_degps", t->steady_yaw_rate / AB_DEG);
	json_number(j, "time_to_90_s", t->time_to_90);
	json_number(j, "time_to_180_s", t->time_to_180);
	json_number(j, "advance_L", t->advance / L);
	json_number(j, "tactical_diameter_L", t->tactical_diameter / L);
	json_begin_object(j, "criteria");
	json_string(j, "standard", "IMO MSC.137(76) 5.3.1");
	criterion(j, "advance_L", t->advance / L, 4.5, t->advance_ok, "L");
	criterion(j, "tactical_diameter_L", t->tactical_diameter / L, 5.0, t->tactical_ok, "L");
	criterion(j, "initial_turning_reach_L", t->reach_10 / L, 2.5, t->initial_turning_ok, "L");
	json_end_object(j);
	return t->advance_ok && t->tactical_ok && t->initial_turning_ok != 0;
}

static int write_stopping(struct json *j, const struct imo_stopping *s)
{
	double L = s->lpp;
	json_number(j, "time_to_stop_s", s->time_to_stop);
	json_number(j, "track_reach_m", s->track_reach);
	json_number(j, "head_reach_m", s->head_reach);
	json_number(j, "lateral_deviation_m", s->lateral_deviation);
	json_number(j, "heading_change_deg", s->heading_change / AB_DEG);
	json_number(j, "track_reach_L", s->track_reach / L);
	json_number(j, "head_reach_L", s->head_reach / L);
	json_begin_object(j, "criteria");
	json_string(j, "standard", "IMO MSC.137(76), stopping ability");
	criterion(j, "track_reach_L", s->track_reach / L, IMO_TRACK_REACH_LIMIT, s->track_ok, "L");
	json_end_object(j);
	return s->track_ok == 1;
}

static void number_list(struct json *j, const char *key, const double *v, size_t n, double scale)
{
	json_begin_array(j, key);
	for (size_t i = 0; i < n; i++)
		json_number(j, NULL, v[i] * scale);
	json_end_array(j);
}

static int write_zigzag(struct json *j, const struct imo_zigzag *z)
{
	number_list(j, "overshoot_deg", z->overshoot, z->n, 1.0 / AB_DEG);
	number_list(j, "overshoot_time_s", z->overshoot_time, z->n, 1.0);
	number_list(j, "reversal_time_s", z->reversal_time, z->n, 1.0);
	json_number(j, "L_over_V_s", z->l_over_v);
	json_begin_object(j, "criteria");
	json_string(j, "standard", "IMO MSC.137(76) 5.3.3");
	criterion(j, "first_overshoot_deg", z->n > 0 ? z->overshoot[0] / AB_DEG : AB_NAN, z->limit_first / AB_DEG,
	          z->first_ok, "deg");
	criterion(j, "second_overshoot_deg", z->n > 1 ? z->overshoot[1] / AB_DEG : AB_NAN, z->limit_second / AB_DEG,
	          z->second_ok, "deg");
	json_end_object(j);
	return z->first_ok != 0 && z->second_ok != 0;
}

static int write_csv(struct cli *c, const char *path, const trace *tr)
{
	ab_error err;
	outfile *f = outfile_open(path, &err);
	if (!f)
		return cli_report(c, &err);
	const char *ids[1] = {"ship"};
	series_write_csv(outfile_stream(f), trace_samples(tr), trace_nsamples(tr), 1, ids, 0);
	if (outfile_commit(f, &err))
		return cli_report(c, &err);
	return CLI_OK;
}

static int report(struct cli *c, const struct mopts *o, const struct ship_def *sd, const struct maneuver_spec *m,
                  const struct maneuver_result *r, const trace *tr)
{
	struct json j;
	json_init(&j, stdout, true);
	json_begin_object(&j, NULL);
	json_string(&j, "maneuver", o->kind);
	json_string(&j, "ship", sd->name);
	json_string(&j, "model", hf_models[sd->model]->name);
	json_number(&j, "lpp_m", sd->p.lpp);
	json_number(&j, "rudder_deg", m->rudder / AB_DEG);
	if (m->kind == CTL_PROG_ZIGZAG)
		json_number(&j, "switch_deg", m->check / AB_DEG);
	json_number(&j, "speed_mps", r->speed);
	json_number(&j, "speed_kn", r->speed / AB_KNOT);
	json_begin_object(&j, "approach");
	json_number(&j, "rudder_deg", r->trim_delta / AB_DEG);
	json_number(&j, "sway_mps", r->trim_v);
	json_number(&j, "rpm", r->trim_rpm * 60.0);
	json_end_object(&j);
	int ok = m->kind == CTL_PROG_ZIGZAG ? write_zigzag(&j, &r->zigzag)
	         : m->kind == CTL_PROG_STOP ? write_stopping(&j, &r->stopping)
	                                    : write_turning(&j, &r->turning);
	json_number(&j, "duration_s", m->duration);
	json_int(&j, "rhs_evaluations", r->rhs_evals);
	json_end_object(&j);
	fflush(stdout);
	int rc = CLI_OK;
	if (o->csv && (rc = write_csv(c, o->csv, tr)) != CLI_OK)
		return rc;
	if (o->plot && (rc = plotting_maneuver(c, o->plot, sd, tr, m->kind == CTL_PROG_ZIGZAG)) != CLI_OK)
		return rc;
	return (o->strict && !ok) ? CLI_CRITERION : CLI_OK;
}

/* ---- the step test ------------------------------------------------------------------ */

/* A quantity that must carry its unit: a bare number other than 0 is refused, because the
 * unit it would be read in is not the one every bridge uses (a derivative gain is quoted
 * per deg/s by some autopilots and per deg/min by others; a lookahead in metres or in ship
 * lengths). */
static int with_unit(const char *opt, const char *text, units_dim dim, const char *example, double *out)
{
	double v;
	if (units_parse_number(text, &v) && v != 0.0)
		return cli_usage_error("maneuver", "%s %s: give the unit, e.g. %s", opt, text, example);
	return cli_quantity("maneuver", opt, text, dim, "s", out);
}

/* --lookahead: a length ("500 m") or ship lengths ("3 L", "3L"). */
static int lookahead_value(const char *text, double lpp, double *out)
{
	size_t n = strlen(text);
	while (n > 0 && text[n - 1] == ' ')
		n--;
	if (n > 1 && text[n - 1] == 'L') {
		char num[64];
		size_t k = n - 1 < sizeof num ? n - 1 : sizeof num - 1;
		memcpy(num, text, k);
		while (k > 0 && num[k - 1] == ' ')
			k--;
		num[k] = '\0';
		double v;
		if (!units_parse_number(num, &v))
			return cli_usage_error("maneuver", "--lookahead: \"%s\" is not a number of ship lengths", text);
		*out = v * lpp;
		return 0;
	}
	return with_unit("--lookahead", text, UNITS_LENGTH, "500 m, or 3 L for three ship lengths", out);
}

/* --kp: a plain number, or a ratio of angles ("2 deg/deg"). */
static int gain_value(const char *text, double *out)
{
	ab_error e;
	if (units_parse(text, UNITS_NONE, out, NULL, &e) != AB_OK)
		return cli_usage_error("maneuver", "--kp: %s (kp is rudder degrees per degree of heading error)", e.msg);
	return 0;
}

static int build_step(const struct mopts *o, const struct ship_def *sd, struct maneuver_step_spec *m)
{
	double tscale = sqrt(sd->p.lpp / 160.93);
	memset(m, 0, sizeof *m);
	m->law = o->controller && !strcmp(o->controller, "los") ? &ctl_los_law : &ctl_pd_law;
	m->g.lookahead = m->band = m->speed = m->duration = AB_NAN;
	m->dt = 1.0 * tscale;
	int rc = gain_value(o->kp, &m->g.kp);
	rc = rc ? rc : with_unit("--kd", o->kd, UNITS_TIME, "20 s (rudder degrees per degree per second)", &m->g.kd);
	rc = rc ? rc : cli_quantity("maneuver", "--change", o->change, UNITS_ANGLE, "deg", &m->g.change);
	if (!rc && o->lookahead)
		rc = lookahead_value(o->lookahead, sd->p.lpp, &m->g.lookahead);
	if (!rc && o->band)
		rc = cli_quantity("maneuver", "--band", o->band, UNITS_ANGLE, "deg", &m->band);
	if (!rc && o->speed)
		rc = cli_quantity("maneuver", "--speed", o->speed, UNITS_SPEED, "kn", &m->speed);
	if (!rc && o->duration)
		rc = cli_quantity("maneuver", "--duration", o->duration, UNITS_TIME, "s", &m->duration);
	if (!rc && o->dt)
		rc = cli_quantity("maneuver", "--dt", o->dt, UNITS_TIME, "s", &m->dt);
	if (rc)
		return rc;
	if (!(m->g.kp > 0.0))
		return cli_usage_error("maneuver", "--kp must be positive (got %g): a negative gain steers away from the "
		                                   "new heading, zero not toward it", m->g.kp);
	if (!(m->g.kd >= 0.0))
		return cli_usage_error("maneuver", "--kd must not be negative (got %g s)", m->g.kd);
	if (!(fabs(m->g.change) > 0.0 && fabs(m->g.change) <= 90.0 * AB_DEG))
		return cli_usage_error("maneuver", "--change must be non-zero and at most 90 deg either way (got %g deg)",
		                       m->g.change / AB_DEG);
	if (o->lookahead && !(m->g.lookahead > 0.0))
		return cli_usage_error("maneuver", "--lookahead must be positive");
	if (o->band && !(m->band > 0.0))
		return cli_usage_error("maneuver", "--band must be positive");
	if (isfinite(m->speed) && !(m->speed > 0.0))
		return cli_usage_error("maneuver", "--speed must be positive");
	if ((o->duration && !(m->duration > 0 && m->duration <= 86400.0)) || !(m->dt > 0) ||
	    (isfinite(m->duration) && m->dt > m->duration))
		return cli_usage_error("maneuver", "--duration and --dt must be positive, dt no longer than the run");
	return 0;
}

/* A step response's measures, with the same keys for the simulation and the linear
 * models. */
static void step_measures(struct json *j, const char *key, const struct maneuver_step *m)
{
	json_begin_object(j, key);
	json_number(j, "rise_time_s", m->rise_time);
	json_number(j, "t10_s", m->t10);
	json_number(j, "t90_s", m->t90);
	json_number(j, "time_to_new_heading_s", m->reach_time);
	json_number(j, "overshoot_deg", m->overshoot / AB_DEG);
	json_number(j, "overshoot_pct", m->overshoot_pct);
	json_number(j, "peak_time_s", m->peak_time);
	json_number(j, "period_s", m->period);
	json_number(j, "settling_time_s", m->settling_time);
	json_number(j, "final_error_deg", m->final_error / AB_DEG);
	json_number(j, "max_rudder_deg", m->max_rudder / AB_DEG);
	json_number(j, "max_rudder_time_s", m->max_rudder_time);
	json_number(j, "rudder_margin_deg", m->rudder_margin / AB_DEG);
	json_number(j, "max_rudder_rate_degps", m->max_rudder_rate / AB_DEG);
	json_end_object(j);
}

static void step_linear(struct json *j, const struct maneuver_step_result *r)
{
	const struct maneuver_nomoto *k = &r->nomoto;
	const struct maneuver_closed_loop *c = &r->closed;
	json_begin_object(j, "linear");
	json_begin_object(j, "derivatives_prime");
	json_number(j, "Yv", r->linear.n[0][0]);
	json_number(j, "Yr", r->linear.n[0][1]);
	json_number(j, "Nv", r->linear.n[1][0]);
	json_number(j, "Nr", r->linear.n[1][1]);
	json_number(j, "Yd", r->linear.b[0]);
	json_number(j, "Nd", r->linear.b[1]);
	json_number(j, "m_minus_Yvdot", r->linear.m[0][0]);
	json_number(j, "mxG_minus_Yrdot", r->linear.m[0][1]);
	json_number(j, "mxG_minus_Nvdot", r->linear.m[1][0]);
	json_number(j, "Iz_minus_Nrdot", r->linear.m[1][1]);
	json_end_object(j);
	json_begin_object(j, "nomoto");
	json_number(j, "K_per_s", k->K);
	json_number(j, "T_s", k->T);
	json_number(j, "K_prime", k->K_prime);
	json_number(j, "T_prime", k->T_prime);
	json_number(j, "T1_s", k->T1);
	json_number(j, "T2_s", k->T2);
	json_number(j, "T3_s", k->T3);
	json_end_object(j);
	json_begin_object(j, "first_order");
	json_number(j, "natural_frequency_radps", c->wn);
	json_number(j, "damping", c->zeta);
	json_bool(j, "stable", c->stable);
	json_number(j, "overshoot_pct", 100.0 * c->overshoot);
	json_number(j, "overshoot_deg", c->overshoot * fabs(r->g.change) / AB_DEG);
	json_number(j, "peak_time_s", c->peak_time);
	json_number(j, "period_s", c->period);
	json_number(j, "settling_time_s", c->settling_time);
	step_measures(j, "response", &r->first);
	json_end_object(j);
	step_measures(j, "sway_yaw", &r->full);
	json_end_object(j);
}

static int step_plot(struct cli *c, const char *path, const struct ship_def *sd, const trace *tr,
                     const struct maneuver_step_result *r);

static int report_step(struct cli *c, const struct mopts *o, const struct ship_def *sd,
                       const struct maneuver_step_result *r, const trace *tr)
{
	struct json j;
	json_init(&j, stdout, true);
	json_begin_object(&j, NULL);
	json_string(&j, "maneuver", "step");
	json_string(&j, "ship", sd->name);
	json_string(&j, "model", hf_models[sd->model]->name);
	json_number(&j, "lpp_m", sd->p.lpp);
	json_string(&j, "controller", r->los ? "los" : "pd");
	json_number(&j, "kp", r->g.kp);
	json_number(&j, "kd_s", r->g.kd);
	json_number(&j, "change_deg", r->g.change / AB_DEG);
	if (r->los)
		json_number(&j, "lookahead_m", r->g.lookahead);
	json_number(&j, "speed_mps", r->speed);
	json_number(&j, "speed_kn", r->speed / AB_KNOT);
	json_begin_object(&j, "approach");
	json_number(&j, "rudder_deg", r->trim_delta / AB_DEG);
	json_number(&j, "sway_mps", r->trim_v);
	json_number(&j, "rpm", r->trim_rpm * 60.0);
	json_number(&j, "standing_error_deg", r->standing_error / AB_DEG);
	json_end_object(&j);
	json_number(&j, "settling_band_deg", r->sim.band / AB_DEG);
	json_number(&j, "rudder_limit_deg", r->rudder_limit / AB_DEG);
	json_number(&j, "rudder_rate_limit_degps", r->rate_limit / AB_DEG);
	step_measures(&j, "simulated", &r->sim);
	json_number(&j, "max_rudder_order_deg", r->max_order / AB_DEG);
	if (r->los)
		json_number(&j, "max_cross_track_m", r->max_cross_track);
	step_linear(&j, r);
	json_number(&j, "duration_s", r->duration);
	json_int(&j, "rhs_evaluations", r->rhs_evals);
	json_end_object(&j);
	fflush(stdout);
	int rc = CLI_OK;
	if (o->csv && (rc = write_csv(c, o->csv, tr)) != CLI_OK)
		return rc;
	return o->plot ? step_plot(c, o->plot, sd, tr, r) : CLI_OK;
}

static int run_step(struct cli *c, const struct mopts *o, const struct ship_def *sd, trace *tr)
{
	struct maneuver_step_spec m;
	int rc = build_step(o, sd, &m);
	if (rc)
		return rc;
	struct maneuver_step_result *r = calloc(1, sizeof *r);
	if (!r)
		return cli_nomem(c);
	ab_error err;
	ab_error_clear(&err);
	ab_status s = maneuver_step_run(sd, &m, tr, r, &err);
	rc = s ? cli_report(c, &err) : report_step(c, o, sd, r, tr);
	free(r);
	return rc;
}

/* The heading and rudder against time with the measures; the linear models' headings
 * at the same times beside the simulation's (reports/fig_step.c). */
static int step_plot(struct cli *c, const char *path, const struct ship_def *sd, const trace *tr,
                     const struct maneuver_step_result *r)
{
	ab_error err;
	ab_error_clear(&err);
	const struct plot_api *api = cli_plot_module(&err);
	if (!api || fig_step_test(api, path, sd->name, tr, r, &err))
		return err.status == AB_ENOMEM ? cli_nomem(c) : cli_report(c, &err);
	return CLI_OK;
}

int cmd_maneuver(struct cli *c, int argc, char **argv)
{
	struct mopts o;
	int rc = parse_opts(argc, argv, &o);
	if (rc)
		return rc < 0 ? CLI_OK : rc;
	struct ship_def *sd = calloc(1, sizeof *sd);
	trace *tr = trace_create();
	if (!sd || !tr) {
		free(sd);
		trace_destroy(tr);
		return cli_nomem(c);
	}
	ab_error err;
	ab_error_clear(&err);
	struct schema_errors all = {0}; /* every error of the file; empty when it loaded */
	ab_status s = shipfile_load_all(o.ship, o.sets.set, o.sets.n, false, sd, &all, &err);
	for (int i = 0; s == AB_OK && i < sd->source.nwarnings; i++)
		cli_warn(c, &sd->source.warnings[i]);
	if (s == AB_OK && !strcmp(o.kind, "step")) {
		rc = run_step(c, &o, sd, tr);
		free(sd);
		trace_destroy(tr);
		return rc;
	}
	struct maneuver_spec m;
	if (s == AB_OK && (rc = build_spec(&o, sd, &m)) != 0) {
		free(sd);
		trace_destroy(tr);
		return rc;
	}
	struct maneuver_result r;
	if (s == AB_OK)
		s = maneuver_run(sd, &m, tr, &r, &err);
	rc = s ? cli_report_all(c, &err, &all) : report(c, &o, sd, &m, &r, tr);
	free(sd);
	trace_destroy(tr);
	return rc;
}
