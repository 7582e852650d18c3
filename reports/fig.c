/*
 * fig.c - figure composition: tracks with hull outlines, time histories, interaction
 * loads, and the marks a reader looks for first on them: failures, reactions and
 * contact, limits, the least clearance and the IMO measures as dimension lines.
 *
 * Layer 6 (reports). All drawing goes through the plot_api table; data are copied by
 * the plot module, so the arrays here are scratch. Labels are only asked for: the plot
 * module places them clear of each other (plot_label.c) and tests check the result
 * (tests/unit/test_fig.c). Must not solve anything or print.
 */
#include "fig.h"

#include "../sim/ctl.h"
#include "../sim/imo.h"
#include "../sim/maneuver.h"

#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

void fig_outline_at(const struct ship_model *m, double x, double y, double psi, double *X, double *Y)
{
	double c = cos(psi), s = sin(psi);
	for (size_t i = 0; i < m->noutline; i++) {
		X[i] = x + c * m->ox[i] - s * m->oy[i];
		Y[i] = y + s * m->ox[i] + c * m->oy[i];
	}
}

static struct plot_style line_style(int color, int dash, double width)
{
	struct plot_style st = {color, dash, width, 0.0, PLOT_NOMARK};
	return st;
}

/* ---- events ---------------------------------------------------------------------- */

/* The kinds a reader must see at once; every other kind is FIG_EVENT_OTHER. */
static const struct {
	const char *kind;
	enum fig_event_class cls;
} event_classes[] = {
	{"rudder_jam", FIG_EVENT_FAILURE},
	{"engine_loss", FIG_EVENT_FAILURE},
	{"hard_over", FIG_EVENT_FAILURE},
	{"gyro_fault", FIG_EVENT_FAILURE},
	{"helm_delay", FIG_EVENT_FAILURE},
	{"rudder_loss", FIG_EVENT_FAILURE},
	{"shaft_loss", FIG_EVENT_FAILURE},
	{"one_rudder_jam", FIG_EVENT_FAILURE},
	{"propeller_loss", FIG_EVENT_FAILURE},
	{"reaction", FIG_EVENT_REACTION},
	{"contact", FIG_EVENT_CONTACT},
};

enum fig_event_class fig_event_class(const char *kind)
{
	for (size_t k = 0; kind && k < sizeof event_classes / sizeof event_classes[0]; k++)
		if (!strcmp(kind, event_classes[k].kind))
			return event_classes[k].cls;
	return FIG_EVENT_OTHER;
}

/* The mark of an event class: other grey dotted, failure reddish purple dashed,
 * reaction bluish green dash-dot, contact black solid (Okabe & Ito, plot.h): none of
 * them the blue and vermillion of the ships. */
static struct plot_style event_style(enum fig_event_class c, double width)
{
	static const int color[4] = {-2, 3, 2, -1}, dash[4] = {PLOT_DOTTED, PLOT_DASHED, PLOT_DASHDOT, PLOT_SOLID};
	return line_style(color[c], dash[c], width);
}

void fig_event_short(const struct world_event *e, char *buf, size_t n)
{
	const char *t = e->text;
	int len = (int)strcspn(t, "(");
	if (len > 40) {
		int k = 40;
		while (k > 0 && t[k] != ' ')
			k--;
		for (len = k > 0 ? k : 40; len > 0 && ((unsigned char)t[len] & 0xC0) == 0x80;)
			len--; /* never inside a UTF-8 sequence */
	}
	while (len > 0 && t[len - 1] == ' ')
		len--;
	ab_format(buf, n, "%.*s", len, t);
}

/* "the rudder jams (A), 500 s": the event's short text, the ship for failures and
 * reactions, the time; "contact, 894 s". */
static void event_label(const struct world_event *e, const char *const *ids, int nships, char *buf, size_t n)
{
	enum fig_event_class c = fig_event_class(e->kind);
	if (c == FIG_EVENT_CONTACT) {
		ab_format(buf, n, "contact, %.0f s", e->t);
		return;
	}
	char t[64];
	fig_event_short(e, t, sizeof t);
	bool who = c != FIG_EVENT_OTHER && nships > 1 && e->ship >= 0 && e->ship < nships;
	if (who)
		ab_format(buf, n, "%s (%s), %.0f s", t, ids[e->ship], e->t);
	else
		ab_format(buf, n, "%s, %.0f s", t, e->t);
}

/* ---- hulls and dimensions ---------------------------------------------------------- */

/* A hull outline at pose q (ship_state_index) with a dot at its bow (the outline's
 * foremost vertex), so that a reader sees which way it heads. bow_label: legend entry
 * of the dot (NULL: none). */
static int hull_at(const struct plot_api *api, plot *p, int panel, const struct ship_model *m, const double *q,
                   const char *label, struct plot_style st, const char *bow_label)
{
	double X[SHIP_OUTLINE_MAX], Y[SHIP_OUTLINE_MAX];
	fig_outline_at(m, q[SX_X], q[SX_Y], q[SX_PSI], X, Y);
	size_t bow = 0;
	for (size_t i = 1; i < m->noutline; i++)
		if (m->ox[i] > m->ox[bow])
			bow = i;
	struct plot_style dot = {-1, PLOT_NOLINE, st.width > 1.0 ? 1.2 : 0.8, 0.0, PLOT_CIRCLE};
	if (api->add_polygon(p, panel, X, Y, m->noutline, label, st))
		return -1;
	return m->noutline ? api->add_line(p, panel, &X[bow], &Y[bow], 1, bow_label, dot) : 0;
}

/* A dimension line from a to b with bars of half-length vector bar across its ends,
 * labelled at its middle (anchor as plot_add_text; the plot module moves a label off
 * the line, a row up or down, when there is room there). */
static int dimension(const struct plot_api *api, plot *p, int panel, const double a[2], const double b[2],
                     const double bar[2], const char *label, int anchor)
{
	const double x[8] = {a[0] + bar[0], a[0] - bar[0], AB_NAN, a[0], b[0], AB_NAN, b[0] + bar[0], b[0] - bar[0]};
	const double y[8] = {a[1] + bar[1], a[1] - bar[1], AB_NAN, a[1], b[1], AB_NAN, b[1] + bar[1], b[1] - bar[1]};
	if (api->add_line(p, panel, x, y, 8, NULL, line_style(-1, PLOT_SOLID, 0.8)))
		return -1;
	return label ? api->add_text(p, panel, 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), label, anchor) : 0;
}

/* ---- standard maneuvers ------------------------------------------------------------ */

/* The heading-change mark of ship 0 at deg degrees, or NULL. */
static const struct world_event *heading_mark(const struct world_event *ev, size_t nev, double deg)
{
	for (size_t i = 0; i < nev; i++)
		if (ev[i].ship == 0 && !strcmp(ev[i].kind, "heading_change") && fabs(ev[i].value - deg * AB_DEG) < 1e-9)
			return &ev[i];
	return NULL;
}

/* Time of the first full turn (the 360 deg mark), or infinity: outlines beyond it would
 * only be drawn over the first lap's. */
static double first_lap_end(const struct world_event *ev, size_t nev)
{
	const struct world_event *e = heading_mark(ev, nev, 360.0);
	return e ? e->t : AB_INF;
}

static int track_panel(const struct plot_api *api, plot *p, int panel, const struct ship_model *m,
                       const struct world_sample *s, size_t n, double outline_dt, double t_stop)
{
	double *x = calloc(n, sizeof *x), *y = calloc(n, sizeof *y);
	if (!x || !y) {
		free(x);
		free(y);
		return -1;
	}
	for (size_t i = 0; i < n; i++) {
		x[i] = s[i].s[0].x[SX_X];
		y[i] = s[i].s[0].x[SX_Y];
	}
	int rc = api->add_line(p, panel, x, y, n, "track of midship", line_style(0, PLOT_SOLID, 1.2));
	double next = 0.0;
	struct plot_style hull = {-1, PLOT_SOLID, 0.6, 0.15, PLOT_NOMARK};
	int first = 1;
	for (size_t i = 0; i < n && rc == 0; i++) {
		if ((s[i].t + 1e-9 < next || s[i].t > t_stop) && i + 1 < n)
			continue;
		rc = hull_at(api, p, panel, m, s[i].s[0].x, first ? "hull outline" : NULL, hull, first ? "bow" : NULL);
		first = 0;
		next = s[i].t + outline_dt;
	}
	free(x);
	free(y);
	api->set_equal(p, panel);
	api->set_labels(p, panel, "x (m)", "y (m), to port of the approach course");
	return rc;
}

/* Dots at the 90 and 180 deg heading changes, labelled beside them. */
static int mark_events(const struct plot_api *api, plot *p, int panel, const struct world_event *ev, size_t nev)
{
	static const double marks[2] = {90.0, 180.0};
	for (int k = 0; k < 2; k++) {
		const struct world_event *e = heading_mark(ev, nev, marks[k]);
		if (!e)
			continue;
		char text[48];
		ab_format(text, sizeof text, "%.0f\xc2\xb0 at %.0f s", marks[k], e->t);
		double x = e->x[SX_X], y = e->x[SX_Y];
		struct plot_style dot = {1, PLOT_NOLINE, 1.0, 0.0, PLOT_CIRCLE};
		if (api->add_line(p, panel, &x, &y, 1, NULL, dot) || api->add_text(p, panel, x, y, text, 0))
			return -1;
	}
	return 0;
}

/* The IMO measures of a turn on its track (imo.c, the definitions of MSC/Circ.1053):
 * transfer and advance as the two legs from the execute point to the 90 deg point
 * (across, then along the approach course), the tactical diameter from the approach
 * course to the 180 deg point. */
static int turning_dims(const struct plot_api *api, plot *p, int panel, const struct ship_model *m,
                        const struct world_sample *s, size_t n, const struct world_event *ev, size_t nev)
{
	struct imo_track tr = {s, n, 0};
	struct imo_turning t;
	imo_turning_measures(&tr, ev, nev, m->lpp, 0.0, &t);
	const double *q0 = s[0].s[0].x, L = m->lpp;
	const double al[2] = {cos(q0[SX_PSI]), sin(q0[SX_PSI])}, ac[2] = {-al[1], al[0]}; /* along, across (port) */
	const double bar_al[2] = {0.05 * L * al[0], 0.05 * L * al[1]}, bar_ac[2] = {0.05 * L * ac[0], 0.05 * L * ac[1]};
	const struct world_event *e90 = heading_mark(ev, nev, 90.0), *e180 = heading_mark(ev, nev, 180.0);
	char text[80];
	int rc = 0;
	if (e90 && isfinite(t.advance)) {
		double side = (e90->x[SX_X] - q0[SX_X]) * ac[0] + (e90->x[SX_Y] - q0[SX_Y]) * ac[1];
		const double p0[2] = {q0[SX_X], q0[SX_Y]}, k[2] = {p0[0] + side * ac[0], p0[1] + side * ac[1]};
		const double p90[2] = {e90->x[SX_X], e90->x[SX_Y]};
		/* the transfer's label outside the L, the tactical diameter's beyond its line */
		ab_format(text, sizeof text, "transfer %.0f m (%.1f L)", t.transfer, t.transfer / L);
		rc = dimension(api, p, panel, p0, k, bar_al, text, p90[0] > p0[0] ? 2 : 0);
		ab_format(text, sizeof text, "advance %.0f m (%.1f L)", t.advance, t.advance / L);
		rc = rc ? rc : dimension(api, p, panel, k, p90, bar_ac, text, 1);
	}
	if (!rc && e180 && isfinite(t.tactical_diameter)) {
		double along = (e180->x[SX_X] - q0[SX_X]) * al[0] + (e180->x[SX_Y] - q0[SX_Y]) * al[1];
		const double a[2] = {q0[SX_X] + along * al[0], q0[SX_Y] + along * al[1]}, b[2] = {e180->x[SX_X], e180->x[SX_Y]};
		ab_format(text, sizeof text, "tactical diameter %.0f m (%.1f L)", t.tactical_diameter, t.tactical_diameter / L);
		rc = dimension(api, p, panel, a, b, bar_al, text, a[0] > q0[SX_X] ? 0 : 2);
	}
	return rc;
}

/* Heading change to starboard [deg] of ship 0 in state q from the start psi0. */
static double heading_change(double psi0, const double *q)
{
	return (psi0 - q[SX_PSI]) / AB_DEG;
}

/* The zigzag's check angles as dotted lines, and at each yaw check a dimension from the
 * check angle to the heading reached, labelled with the overshoot (imo.c's definition:
 * the heading beyond the check angle when the yaw is checked). The check angle is the
 * heading change at the first rudder reversal. */
static int zigzag_marks(const struct plot_api *api, plot *p, int panel, const struct world_sample *s, size_t n,
                        const struct world_event *ev, size_t nev)
{
	double psi0 = s[0].s[0].x[SX_PSI], check = AB_NAN, span = s[n - 1].t - s[0].t;
	int rc = 0, k = 0, reversed = 0;
	for (size_t i = 0; i < nev && !rc; i++) {
		if (ev[i].ship != 0)
			continue;
		double h = heading_change(psi0, ev[i].x);
		if (!strcmp(ev[i].kind, "rudder_reversal") && !reversed++) {
			check = fabs(h);
			char text[48];
			ab_format(text, sizeof text, "check angle \xc2\xb1%.0f\xc2\xb0", check);
			rc = api->add_hline(p, panel, check, text, line_style(-2, PLOT_DOTTED, 0.9));
			rc = rc ? rc : api->add_hline(p, panel, -check, NULL, line_style(-2, PLOT_DOTTED, 0.9));
		} else if (!strcmp(ev[i].kind, "yaw_check") && reversed && isfinite(check)) {
			double sg = h > 0 ? 1.0 : -1.0, a[2] = {ev[i].t, sg * check}, b[2] = {ev[i].t, h};
			const double bar[2] = {0.006 * span, 0.0};
			char text[32];
			ab_format(text, sizeof text, "%.1f\xc2\xb0", fabs(h) - check);
			rc = dimension(api, p, panel, a, b, bar, NULL, 1);
			rc = rc ? rc : api->add_text(p, panel, ev[i].t, h + sg * 2.0, text, 1);
			if (!rc && !k++) /* the legend's entry for them all */
				rc = api->add_line(p, panel, a, b, 0, "overshoot beyond the check angle", line_style(-1, PLOT_SOLID, 0.8));
		}
	}
	return rc;
}

static int time_panel(const struct plot_api *api, plot *p, int panel, const struct world_sample *s, size_t n)
{
	double *t = calloc(n, sizeof *t), *h = calloc(n, sizeof *h), *d = calloc(n, sizeof *d);
	int rc = -1;
	if (t && h && d) {
		double psi0 = s[0].s[0].x[SX_PSI];
		for (size_t i = 0; i < n; i++) {
			t[i] = s[i].t;
			h[i] = heading_change(psi0, s[i].s[0].x);
			d[i] = s[i].s[0].x[SX_DELTA] / AB_DEG;
		}
		rc = api->add_line(p, panel, t, h, n, "heading change to starboard (deg)", line_style(0, PLOT_SOLID, 1.5));
		if (!rc)
			rc = api->add_line(p, panel, t, d, n, "rudder angle, + to starboard (deg)",
			                   line_style(1, PLOT_DASHED, 1.2));
		api->set_labels(p, panel, "time (s)", "angle (deg)");
	}
	free(t);
	free(h);
	free(d);
	return rc;
}

ab_status fig_maneuver(const struct plot_api *api, const char *path, const char *title, const struct ship_model *m,
                       const struct world_sample *s, size_t n, const struct world_event *ev, size_t nev, int zigzag,
                       double outline_dt, ab_error *err)
{
	if (n < 2)
		return ab_fail(err, AB_EUSAGE, "nothing to draw: fewer than two samples");
	plot *p = api->create(2, 560.0, 720.0);
	if (!p)
		return ab_fail(err, AB_ENOMEM, "out of memory making the figure");
	api->set_title(p, title);
	int tp = zigzag ? 0 : 1, kp = zigzag ? 1 : 0;
	api->set_weight(p, kp, zigzag ? 0.6 : 2.2);
	int rc = track_panel(api, p, kp, m, s, n, outline_dt, zigzag ? AB_INF : first_lap_end(ev, nev));
	if (!rc && !zigzag)
		rc = mark_events(api, p, kp, ev, nev);
	if (!rc && !zigzag)
		rc = turning_dims(api, p, kp, m, s, n, ev, nev);
	if (!rc)
		rc = time_panel(api, p, tp, s, n);
	if (!rc && zigzag)
		rc = zigzag_marks(api, p, tp, s, n, ev, nev);
	ab_status st = rc ? ab_fail(err, AB_ENOMEM, "out of memory making the figure") : api->write(p, path, err);
	api->destroy(p);
	return st;
}

/* ---- interaction loads ------------------------------------------------------------- */

/* Stagger spans where ship 1 is pulled toward ship 2 (Y1 has the sign of eta). */
static int attraction_spans(const struct plot_api *api, plot *p, int panel, const double *xi,
                            const struct fig_loads_row *r, size_t n, double eta)
{
	struct plot_style shade = {2, PLOT_NOLINE, 0.0, 0.12, PLOT_NOMARK};
	int first = 1;
	size_t i = 0;
	while (i < n) {
		if (r[i].y1 * eta <= 0) {
			i++;
			continue;
		}
		size_t j = i;
		while (j + 1 < n && r[j + 1].y1 * eta > 0)
			j++;
		if (api->add_xspan(p, panel, xi[i], xi[j], first ? "attraction of ship 1" : NULL, shade))
			return -1;
		first = 0;
		i = j + 1;
	}
	return 0;
}

static int loads_panel(const struct plot_api *api, plot *p, int panel, const double *xi,
                       const struct fig_loads_row *r, size_t n, int which, const char *n1, const char *n2)
{
	double *a = calloc(n, sizeof *a), *b = calloc(n, sizeof *b);
	int rc = -1;
	if (a && b) {
		static const double scale[3] = {1e-3, 1e-6, 1e-3};
		for (size_t i = 0; i < n; i++) {
			const double v1[3] = {r[i].y1, r[i].n1, r[i].x1}, v2[3] = {r[i].y2, r[i].n2, r[i].x2};
			a[i] = v1[which] * scale[which];
			b[i] = v2[which] * scale[which];
		}
		char l1[96], l2[96];
		ab_format(l1, sizeof l1, "on %s", n1);
		ab_format(l2, sizeof l2, "on %s", n2);
		rc = api->add_line(p, panel, xi, a, n, l1, line_style(0, PLOT_SOLID, 1.6));
		if (!rc)
			rc = api->add_line(p, panel, xi, b, n, l2, line_style(1, PLOT_DASHED, 1.6));
		if (!rc)
			rc = api->add_hline(p, panel, 0.0, NULL, line_style(-2, PLOT_SOLID, 0.6));
		static const char *const ylab[3] = {"sway force Y (kN), + to port", "yaw moment N (MN m), + bow to port",
		                                    "surge force X (kN), + forward"};
		api->set_labels(p, panel, which == 2 ? "stagger x1 - x2 (m), + ship 1 ahead" : NULL, ylab[which]);
	}
	free(a);
	free(b);
	return rc;
}

ab_status fig_forces(const struct plot_api *api, const char *path, const char *title, const double *xi,
                     const struct fig_loads_row *rows, size_t n, const char *name1, const char *name2, double eta,
                     ab_error *err)
{
	if (n < 2)
		return ab_fail(err, AB_EUSAGE, "nothing to draw: fewer than two staggers");
	plot *p = api->create(3, 560.0, 760.0);
	if (!p)
		return ab_fail(err, AB_ENOMEM, "out of memory making the figure");
	api->set_title(p, title);
	int rc = 0;
	for (int k = 0; k < 3 && !rc; k++) {
		rc = loads_panel(api, p, k, xi, rows, n, k, name1, name2);
		if (!rc && k == 0)
			rc = attraction_spans(api, p, 0, xi, rows, n, eta);
		if (!rc && xi[0] < 0 && xi[n - 1] > 0)
			rc = api->add_vline(p, k, 0.0, k == 0 ? "abeam" : NULL, line_style(-2, PLOT_DOTTED, 0.8));
	}
	ab_status st = rc ? ab_fail(err, AB_ENOMEM, "out of memory making the figure") : api->write(p, path, err);
	api->destroy(p);
	return st;
}

ab_status fig_curves(const struct plot_api *api, const char *path, const char *title, const char *xlabel,
                     const char *ylabel, const double *x, const double *const *y, const char *const *labels,
                     int ncurves, size_t n, ab_error *err)
{
	plot *p = api->create(1, 520.0, 360.0);
	if (!p)
		return ab_fail(err, AB_ENOMEM, "out of memory making the figure");
	api->set_title(p, title);
	api->set_labels(p, 0, xlabel, ylabel);
	int rc = 0;
	for (int k = 0; k < ncurves && !rc; k++) {
		struct plot_style st = line_style(k, k == 0 ? PLOT_SOLID : PLOT_DASHED, 1.6);
		st.marker = PLOT_CIRCLE;
		rc = api->add_line(p, 0, x, y[k], n, labels[k], st);
	}
	ab_status s = rc ? ab_fail(err, AB_ENOMEM, "out of memory making the figure") : api->write(p, path, err);
	api->destroy(p);
	return s;
}

/* ---- two-ship runs ---------------------------------------------------------------- */

static int tracks(const struct plot_api *api, plot *p, int panel, const char *const *ids, int nships,
                  const struct world_sample *s, size_t n)
{
	double *x = calloc(n, sizeof *x), *y = calloc(n, sizeof *y);
	int rc = x && y ? 0 : -1;
	for (int k = 0; k < nships && !rc; k++) {
		for (size_t i = 0; i < n; i++) {
			x[i] = s[i].s[k].x[SX_X];
			y[i] = s[i].s[k].x[SX_Y];
		}
		char label[64];
		ab_format(label, sizeof label, "track of %s", ids[k]);
		rc = api->add_line(p, panel, x, y, n, label, line_style(k, k ? PLOT_DASHED : PLOT_SOLID, 1.4));
	}
	free(x);
	free(y);
	return rc;
}

/* Whether an event is marked on the tracks: failures, reactions, contact, and what
 * changes the run (phases, course changes, a lost autopilot), not the saturation marks. */
static int marked(const struct world_event *e)
{
	static const char *const kinds[] = {"phase", "course_change", "divergence"};
	if (fig_event_class(e->kind) != FIG_EVENT_OTHER)
		return 1;
	for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++)
		if (!strcmp(e->kind, kinds[k]))
			return 1;
	return 0;
}

/* The events on the track panel: a numbered triangle at each, explained in the legend
 * ("2: station, 905 s"), so that labels never cover the tracks or each other however
 * close the events are. At most 12 are numbered; the rest keep their triangles. */
static int event_marks(const struct plot_api *api, plot *p, int panel, const char *const *ids, int nships,
                       const struct world_event *ev, size_t nev)
{
	int k = 0;
	for (size_t i = 0; i < nev; i++) {
		if (!marked(&ev[i]))
			continue;
		double x = ev[i].x[SX_X], y = ev[i].x[SX_Y];
		enum fig_event_class c = fig_event_class(ev[i].kind);
		struct plot_style dot = {c == FIG_EVENT_OTHER ? -2 : event_style(c, 1.0).color, PLOT_NOLINE, 1.0, 0.0,
		                         PLOT_TRIANGLE};
		char what[96], text[112], num[8];
		event_label(&ev[i], ids, nships, what, sizeof what);
		int numbered = k < 12;
		ab_format(text, sizeof text, "%d: %s", k + 1, what);
		ab_format(num, sizeof num, "%d", k + 1);
		if (api->add_line(p, panel, &x, &y, 1, numbered ? text : NULL, dot) ||
		    (numbered && api->add_text(p, panel, x, y, num, 0)))
			return -1;
		k++;
	}
	return 0;
}

static size_t index_at(const struct world_sample *s, size_t n, double t)
{
	size_t best = 0;
	for (size_t i = 0; i < n; i++)
		if (fabs(s[i].t - t) < fabs(s[best].t - t))
			best = i;
	return best;
}

/* The nearest points of the two hulls at sample q (each in its ship's axes there) in
 * earth axes. */
static void nearest_points(const struct world_sample *q, double a[2], double b[2])
{
	const double *xa = q->s[0].x, *xb = q->s[1].x;
	double ca = cos(xa[SX_PSI]), sa = sin(xa[SX_PSI]), cb = cos(xb[SX_PSI]), sb = sin(xb[SX_PSI]);
	a[0] = xa[SX_X] + ca * q->near.ax - sa * q->near.ay;
	a[1] = xa[SX_Y] + sa * q->near.ax + ca * q->near.ay;
	b[0] = xb[SX_X] + cb * q->near.bx - sb * q->near.by;
	b[1] = xb[SX_Y] + sb * q->near.bx + cb * q->near.by;
}

/* The least clearance in the close-up: a dimension line between the hulls' nearest
 * points labelled with the distance, or at contact a mark where they touch. */
static int clearance_dim(const struct plot_api *api, plot *p, int panel, const struct world_sample *q, double L)
{
	if (!isfinite(q->clearance))
		return 0;
	double a[2], b[2];
	nearest_points(q, a, b);
	char text[64];
	if (q->clearance <= 0.0) { /* a mark explained in the legend: a label would cover the hulls */
		struct plot_style dot = {-1, PLOT_NOLINE, 1.6, 0.0, PLOT_SQUARE};
		ab_format(text, sizeof text, "contact at %.0f s", q->t);
		return api->add_line(p, panel, &a[0], &a[1], 1, text, dot);
	}
	double d = hypot(b[0] - a[0], b[1] - a[1]), bar[2] = {0.0, 0.03 * L};
	if (d > 0) {
		bar[0] = -0.03 * L * (b[1] - a[1]) / d;
		bar[1] = 0.03 * L * (b[0] - a[0]) / d;
	}
	ab_format(text, sizeof text, "least clearance %.1f m", q->clearance);
	return dimension(api, p, panel, a, b, bar, text, 0);
}

/* Time between the faint outlines of the close-up: at least outline_dt, and long enough
 * for the ship that is quickest to clear its own length to move a little more than it,
 * so that its outlines do not lie on one another and the others' overlap least. */
static double ghost_step(const struct ship_model *const *models, int nships, const struct world_sample *q,
                         double outline_dt)
{
	double clear = AB_INF;
	for (int k = 0; k < nships; k++) {
		double u = hypot(q->s[k].x[SX_U], q->s[k].x[SX_V]);
		if (u > 0.1)
			clear = fmin(clear, 1.05 * models[k]->lpp / u);
	}
	double dt = outline_dt > 0 ? outline_dt : 1.0;
	return isfinite(clear) ? fmax(dt, clear) : dt;
}

/* Equal-scale close-up: the hulls at the focus time, faint outlines two steps before
 * and one after it, and the least clearance. */
static int closeup(const struct plot_api *api, plot *p, int panel, const struct ship_model *const *models,
                   const char *const *ids, int nships, const struct world_sample *s, size_t n, double focus_t,
                   double outline_dt)
{
	static const int ghosts[3] = {-2, -1, 1};
	size_t c = index_at(s, n, focus_t);
	double dt = s[1].t - s[0].t, step_t = ghost_step(models, nships, &s[c], outline_dt);
	long step = dt > 0 ? (long)fmax(1.0, round(step_t / dt)) : 1;
	char label[96];
	int rc = 0, first = 1;
	for (int k = 0; k < nships && !rc; k++) {
		for (int g = 0; g < 3 && !rc; g++) {
			long i = (long)c + ghosts[g] * step;
			if (i < 0 || (size_t)i >= n)
				continue;
			ab_format(label, sizeof label, "outlines %.0f s apart", (double)step * dt);
			struct plot_style st = {k, PLOT_SOLID, 0.5, 0.06, PLOT_NOMARK};
			rc = hull_at(api, p, panel, models[k], s[i].s[k].x, first ? label : NULL, st, NULL);
			first = 0;
		}
		ab_format(label, sizeof label, "%s (%s) at %.0f s", ids[k], models[k]->name, s[c].t);
		struct plot_style st = {k, PLOT_SOLID, 1.2, 0.45, PLOT_NOMARK};
		if (!rc)
			rc = hull_at(api, p, panel, models[k], s[c].s[k].x, label, st, k == 0 ? "bow" : NULL);
	}
	if (!rc)
		rc = clearance_dim(api, p, panel, &s[c], models[0]->lpp);
	const double *a = s[c].s[0].x, L = models[0]->lpp;
	api->set_xrange(p, panel, a[SX_X] - 1.6 * L, a[SX_X] + 1.6 * L);
	api->set_equal(p, panel);
	api->set_labels(p, panel, "x (m)", "y (m)");
	return rc;
}

/* The figure p made (rc 0) written to path, or handed over through keep (a document's
 * figure); destroyed when written or on a failure. */
static ab_status emit(const struct plot_api *api, plot *p, int rc, const char *path, plot **keep, ab_error *err)
{
	if (keep)
		*keep = NULL;
	ab_status st = rc || !p ? ab_fail(err, AB_ENOMEM, "out of memory making the figure") : AB_OK;
	if (st == AB_OK && keep) {
		*keep = p;
		return AB_OK;
	}
	if (st == AB_OK)
		st = api->write(p, path, err);
	api->destroy(p);
	return st;
}

ab_status fig_run_track(const struct plot_api *api, const char *path, plot **keep, const char *title,
                        const struct ship_model *const *models, const char *const *ids, int nships,
                        const struct world_sample *s, size_t n, const struct world_event *ev, size_t nev,
                        double focus_t, double outline_dt, ab_error *err)
{
	if (n < 2)
		return ab_fail(err, AB_EUSAGE, "nothing to draw: fewer than two samples");
	/* one ship has no moment of least clearance to close up on: the tracks alone */
	plot *p = api->create(nships > 1 ? 2 : 1, 620.0, nships > 1 ? 760.0 : 440.0);
	if (!p)
		return ab_fail(err, AB_ENOMEM, "out of memory making the figure");
	api->set_title(p, title);
	api->set_labels(p, 0, "x (m)", "y (m) (not to scale with x)");
	int rc = tracks(api, p, 0, ids, nships, s, n);
	if (!rc)
		rc = event_marks(api, p, 0, ids, nships, ev, nev);
	if (!rc && nships > 1)
		rc = closeup(api, p, 1, models, ids, nships, s, n, focus_t, outline_dt);
	return emit(api, p, rc, path, keep, err);
}

/* ---- a run against time or stagger ----------------------------------------------- */

enum { SP_CLEAR, SP_HEAD, SP_RUDDER, SP_Y, SP_N, SP_SPEED, SP_COUNT };

/* One series figure: the run (the window of it drawn), the other run beside it, and the
 * panel of each quantity. */
struct series {
	const struct ship_model *const *models; /* nships, borrowed */
	const char *const *ids;                 /* nships, borrowed */
	int nships;                             /* [-] */
	const struct world_sample *s;           /* n samples drawn, borrowed */
	size_t n;                               /* [-] */
	const struct world_event *ev;           /* nev events, borrowed (those in the window drawn) */
	size_t nev;                             /* [-] */
	const struct fig_series_opts *o;        /* borrowed */
	const struct world_sample *os;          /* the other run's samples drawn (NULL: none), borrowed */
	size_t on;                              /* [-] */
	int panel[SP_COUNT];                    /* [-] panel of each quantity, -1: left out */
	int npanels;                            /* [-] */
	double *bx, *by;                        /* scratch, max(n, on) each */
};

struct fig_series_opts fig_series_opts_default(void)
{
	struct fig_series_opts o;
	memset(&o, 0, sizeof o);
	o.desired_clearance = o.limit = o.t_from = o.least_from = o.other_from = AB_NAN;
	return o;
}

/* Longitudinal separation [m] of ship 0's midship ahead of ship 1's, along ship 1's
 * heading: the stagger of the seed's interaction figures. */
static double stagger_of(const struct world_sample *q)
{
	const double *a = q->s[0].x, *b = q->s[1].x;
	return (a[SX_X] - b[SX_X]) * cos(b[SX_PSI]) + (a[SX_Y] - b[SX_Y]) * sin(b[SX_PSI]);
}

static double abscissa(const struct series *f, const struct world_sample *q)
{
	if (!f->o->against_x)
		return q->t;
	return f->nships > 1 ? stagger_of(q) : q->s[0].x[SX_X];
}

/* The abscissa at time t: the nearest sample's (events fall between samples). */
static double abscissa_at(const struct series *f, double t)
{
	return f->o->against_x ? abscissa(f, &f->s[index_at(f->s, f->n, t)]) : t;
}

/* Whether time t lies in the window drawn (events at its ends included). */
static bool in_window(const struct series *f, double t)
{
	return t >= f->s[0].t - 1e-9 && t <= f->s[f->n - 1].t + 1e-9;
}

static double quantity(const struct world_sample *q, int k, int which)
{
	const struct world_ship_sample *w = &q->s[k];
	switch (which) {
	case SP_CLEAR: return q->clearance;
	case SP_HEAD: return -w->x[SX_PSI] / AB_DEG;
	case SP_RUDDER: return w->x[SX_DELTA] / AB_DEG;
	case SP_Y: return w->ext.Y / 1e3;
	case SP_N: return w->ext.N / 1e6;
	default: return hypot(w->x[SX_U], w->x[SX_V]) / AB_KNOT;
	}
}

/* Whether a quantity has something to show: the clearance of two ships, interaction
 * loads that are not zero throughout (one ship, interaction off). */
static bool shows(const struct series *f, int which)
{
	if (which == SP_CLEAR && f->nships < 2)
		return false;
	if (which != SP_CLEAR && which != SP_Y && which != SP_N)
		return true;
	for (size_t i = 0; i < f->n; i++)
		for (int k = 0; k < (which == SP_CLEAR ? 1 : f->nships); k++) {
			double v = quantity(&f->s[i], k, which);
			if (which == SP_CLEAR ? isfinite(v) : v != 0.0)
				return true;
		}
	return false;
}

/* One curve of quantity `which` of ship k over samples q[0..n-1]. */
static int series_curve(const struct plot_api *api, plot *p, const struct series *f, const struct world_sample *q,
                        size_t n, int k, int which, const char *label, struct plot_style st)
{
	for (size_t i = 0; i < n; i++) {
		f->bx[i] = abscissa(f, &q[i]);
		f->by[i] = quantity(&q[i], k, which);
	}
	return api->add_line(p, f->panel[which], f->bx, f->by, n, label, st);
}

/* The other run (the one without the crew's reactions) beside this one: its clearance,
 * and the rudders asked for, dotted in the colour of the run's own line. */
static int other_curves(const struct plot_api *api, plot *p, const struct series *f, int which)
{
	const struct fig_series_opts *o = f->o;
	if (!f->os)
		return 0;
	if (which == SP_CLEAR)
		return o->other_label ? series_curve(api, p, f, f->os, f->on, 0, which, o->other_label,
		                                     line_style(0, PLOT_DOTTED, 1.8))
		                      : 0;
	for (int k = 0; which == SP_RUDDER && k < f->nships && k < 32; k++) {
		if (!(o->other_rudders >> k & 1u))
			continue;
		char label[128];
		ab_format(label, sizeof label, "%s%s", f->ids[k], o->other_suffix ? o->other_suffix : " (other run)");
		if (series_curve(api, p, f, f->os, f->on, k, which, label, line_style(k, PLOT_DOTTED, 1.8)))
			return -1;
	}
	return 0;
}

/* A heading or a speed that hardly changes (a close-up of a steady ship) is drawn on a
 * range of at least twice its smallest readable span (2 deg, 1 kn) around its middle,
 * so that a few thousandths of a degree do not fill the panel as if they were a swing;
 * the curves then keep to the middle half, clear of the legend's corners. */
static void least_span(const struct plot_api *api, plot *p, const struct series *f, int which)
{
	if (which != SP_HEAD && which != SP_SPEED)
		return;
	double lo = AB_INF, hi = -AB_INF, span = which == SP_HEAD ? 2.0 : 1.0;
	for (size_t i = 0; i < f->n; i++)
		for (int k = 0; k < f->nships; k++) {
			lo = fmin(lo, quantity(&f->s[i], k, which));
			hi = fmax(hi, quantity(&f->s[i], k, which));
		}
	if (isfinite(lo) && isfinite(hi) && hi - lo < span)
		api->set_yrange(p, f->panel[which], 0.5 * (lo + hi) - span, 0.5 * (lo + hi) + span);
}

static int series_panel(const struct plot_api *api, plot *p, const struct series *f, int which)
{
	static const char *const ylab[SP_COUNT] = {"clearance (m)", "heading (deg), + to starboard",
	                                           "rudder (deg), + to starboard", "interaction Y (kN)",
	                                           "interaction N (MN m)", "speed (kn)"};
	int panel = f->panel[which], curves = which == SP_CLEAR ? 1 : f->nships, rc = 0;
	for (int k = 0; k < curves && !rc; k++) {
		char label[96];
		if (which == SP_CLEAR)
			ab_format(label, sizeof label, "%s", f->o->clearance_label ? f->o->clearance_label : "hull to hull");
		else
			ab_format(label, sizeof label, "%s", f->ids[k]);
		rc = series_curve(api, p, f, f->s, f->n, k, which, label, line_style(k, k ? PLOT_DASHED : PLOT_SOLID, 1.3));
	}
	if (!rc)
		rc = other_curves(api, p, f, which);
	least_span(api, p, f, which);
	char xlabel[160];
	if (!f->o->against_x)
		ab_format(xlabel, sizeof xlabel, "time (s)");
	else if (f->nships > 1)
		ab_format(xlabel, sizeof xlabel, "stagger (m): %s's midship ahead of %s's, along %s's heading", f->ids[0],
		          f->ids[1], f->ids[1]);
	else
		ab_format(xlabel, sizeof xlabel, "x (m)");
	api->set_labels(p, panel, panel == f->npanels - 1 ? xlabel : NULL, ylab[which]);
	if (which == SP_CLEAR)
		api->set_weight(p, panel, f->o->clearance_weight > 0.0 ? f->o->clearance_weight : 1.3);
	return rc;
}

/* The UNREP phases as shaded spans, cut to the window; named in the top panel. */
static int phase_spans(const struct plot_api *api, plot *p, const struct series *f, int panel)
{
	static const int colors[5] = {5, 4, 2, 3, 1};
	double t_prev = -1.0, v_prev = 0.0, lo = f->s[0].t, hi = f->s[f->n - 1].t;
	for (size_t i = 0; i <= f->nev; i++) {
		int last = i == f->nev;
		if (!last && strcmp(f->ev[i].kind, "phase"))
			continue;
		double t = last ? hi : f->ev[i].t;
		if (t_prev >= 0.0 && fmin(t, hi) > fmax(t_prev, lo)) {
			struct plot_style st = {colors[(int)v_prev % 5], PLOT_NOLINE, 0.0, 0.10, PLOT_NOMARK};
			const char *name = panel == 0 ? ctl_unrep_phase_name((int)v_prev) : NULL;
			if (api->add_xspan(p, panel, abscissa_at(f, fmax(t_prev, lo)), abscissa_at(f, fmin(t, hi)), name, st))
				return -1;
		}
		if (!last) {
			t_prev = t;
			v_prev = f->ev[i].value;
		}
	}
	return 0;
}

/* [-] 1 when the interaction's sway force on ship 0 of sample q points toward ship 1
 * (attraction), 0 otherwise: Y (+ to port) against the other's midship to port,
 * (-sin psi, cos psi) . (x1 - x0, y1 - y0) > 0 (docs/theory/interaction.md, the phases). */
static int attracted(const struct world_sample *q)
{
	const double *a = q->s[0].x, *b = q->s[1].x;
	double port = -sin(a[SX_PSI]) * (b[SX_X] - a[SX_X]) + cos(a[SX_PSI]) * (b[SX_Y] - a[SX_Y]);
	return q->s[0].ext.Y * port > 0.0;
}

/* The spans where ship 0 is pulled toward ship 1, shaded in the sway-force panel and
 * named there: the repulsion and attraction phases of the seed's figures. */
static int attraction_phases(const struct plot_api *api, plot *p, const struct series *f, int panel)
{
	struct plot_style st = {2, PLOT_NOLINE, 0.0, 0.12, PLOT_NOMARK};
	char name[96];
	ab_format(name, sizeof name, "%s attracted (unshaded: repelled)", f->ids[0]);
	int first = 1;
	size_t i = 0;
	while (i < f->n) {
		if (!attracted(&f->s[i])) {
			i++;
			continue;
		}
		size_t j = i;
		while (j + 1 < f->n && attracted(&f->s[j + 1]))
			j++;
		if (j > i && api->add_xspan(p, panel, abscissa(f, &f->s[i]), abscissa(f, &f->s[j]), first ? name : NULL, st))
			return -1;
		first = first && j == i;
		i = j + 1;
	}
	return 0;
}

/* Failures, reactions and contact in the window as vertical lines across every panel,
 * labelled in the top one: contact first, then the failures, then the reactions, so that
 * where lines crowd (against the stagger, alongside) the labels left out for want of room
 * are the reactions'. */
static int event_lines(const struct plot_api *api, plot *p, const struct series *f)
{
	static const enum fig_event_class order[3] = {FIG_EVENT_CONTACT, FIG_EVENT_FAILURE, FIG_EVENT_REACTION};
	for (int o = 0; o < 3; o++)
		for (size_t i = 0; i < f->nev; i++) {
			enum fig_event_class c = fig_event_class(f->ev[i].kind);
			if (c != order[o] || !in_window(f, f->ev[i].t))
				continue;
			char label[128];
			event_label(&f->ev[i], f->ids, f->nships, label, sizeof label);
			double x = abscissa_at(f, f->ev[i].t);
			for (int k = 0; k < f->npanels; k++)
				if (api->add_vline(p, k, x, k == 0 ? label : NULL, event_style(c, 1.0)))
					return -1;
		}
	return 0;
}

/* Each ship's rudder limits on the rudder panel: one grey pair when they agree. */
static int rudder_limits(const struct plot_api *api, plot *p, const struct series *f)
{
	int panel = f->panel[SP_RUDDER];
	bool same = f->nships < 2 || fabs(f->models[0]->max_angle - f->models[1]->max_angle) < 1e-9;
	for (int k = 0; k < (same ? 1 : f->nships); k++) {
		double lim = f->models[k]->max_angle / AB_DEG;
		char label[64];
		if (same)
			ab_format(label, sizeof label, "rudder limit \xc2\xb1%.0f\xc2\xb0", lim);
		else
			ab_format(label, sizeof label, "%s's rudder limit \xc2\xb1%.0f\xc2\xb0", f->ids[k], lim);
		struct plot_style st = line_style(same ? -2 : k, PLOT_DASHDOT, 0.9);
		if (api->add_hline(p, panel, lim, label, st) || api->add_hline(p, panel, -lim, NULL, st))
			return -1;
	}
	return 0;
}

/* The least clearance from o->least_from on (all the window when NaN): a mark, and its
 * value and time beside it (at contact the contact's line says it). */
static int least_mark(const struct plot_api *api, plot *p, const struct series *f, int panel)
{
	size_t m = f->n;
	for (size_t i = 0; i < f->n; i++)
		if (!(f->s[i].t < f->o->least_from) && isfinite(f->s[i].clearance) &&
		    (m == f->n || f->s[i].clearance < f->s[m].clearance))
			m = i;
	if (m == f->n)
		return 0;
	double x = abscissa(f, &f->s[m]), y = f->s[m].clearance;
	char text[64];
	ab_format(text, sizeof text, "least %.1f m at %.0f s", y, f->s[m].t);
	struct plot_style dot = {-1, PLOT_NOLINE, 1.4, 0.0, PLOT_CIRCLE};
	if (api->add_line(p, panel, &x, &y, 1, NULL, dot))
		return -1;
	return y > 0.0 ? api->add_text(p, panel, x, y, text, 0) : 0;
}

/* The clearance panel's desired clearance and safety limit, its range (the close part:
 * up to 4 times the desired, or 200 m), and the least clearance. */
static int clearance_marks(const struct plot_api *api, plot *p, const struct series *f)
{
	int panel = f->panel[SP_CLEAR];
	if (panel < 0)
		return 0;
	double desired = f->o->desired_clearance, limit = f->o->limit;
	if (isfinite(desired) && api->add_hline(p, panel, desired, "desired", line_style(-2, PLOT_DOTTED, 1.0)))
		return -1;
	char text[64];
	ab_format(text, sizeof text, "safety limit %g m", limit);
	if (isfinite(limit) && api->add_hline(p, panel, limit, text, line_style(-1, PLOT_DASHED, 0.9)))
		return -1;
	api->set_yrange(p, panel, AB_NAN, isfinite(desired) ? 4.0 * desired : 200.0);
	return least_mark(api, p, f, panel);
}

/* Lines of text alone in the legend of the clearance panel (the top one without it). */
static int notes(const struct plot_api *api, plot *p, const struct series *f)
{
	int panel = f->panel[SP_CLEAR] >= 0 ? f->panel[SP_CLEAR] : 0;
	struct plot_style none = {-1, PLOT_NOLINE, 1.0, 0.0, PLOT_NOMARK}; /* no outline, no fill: the text alone */
	for (int i = 0; i < f->o->nnotes; i++)
		if (f->o->notes[i] && api->add_polygon(p, panel, NULL, NULL, 0, f->o->notes[i], none))
			return -1;
	return 0;
}

/* The first of the n samples at or after t (NaN: 0), keeping at least two. */
static size_t first_from(const struct world_sample *s, size_t n, double t)
{
	size_t i = 0;
	while (i + 2 < n && s[i].t < t)
		i++;
	return i;
}

static int series_draw(const struct plot_api *api, plot *p, const struct series *f)
{
	int rc = 0;
	for (int q = 0; q < SP_COUNT && !rc; q++)
		if (f->panel[q] >= 0)
			rc = series_panel(api, p, f, q) ||
			             (q == SP_Y && f->nships == 2 ? attraction_phases(api, p, f, f->panel[q])
			                                          : phase_spans(api, p, f, f->panel[q]))
			         ? -1
			         : 0;
	if (!rc)
		rc = event_lines(api, p, f);
	if (!rc && f->panel[SP_RUDDER] >= 0)
		rc = rudder_limits(api, p, f);
	if (!rc)
		rc = clearance_marks(api, p, f);
	return rc ? rc : notes(api, p, f);
}

ab_status fig_run_series(const struct plot_api *api, const char *path, plot **keep, const char *title,
                         const struct ship_model *const *models, const char *const *ids, int nships,
                         const struct world_sample *s, size_t n, const struct world_event *ev, size_t nev,
                         const struct fig_series_opts *o, ab_error *err)
{
	if (n < 2)
		return ab_fail(err, AB_EUSAGE, "nothing to draw: fewer than two samples");
	struct fig_series_opts plain = fig_series_opts_default();
	size_t i0 = first_from(s, n, o ? o->t_from : AB_NAN);
	struct series f = {models, ids, nships, s + i0, n - i0, ev, nev, o ? o : &plain, NULL, 0, {0}, 0, NULL, NULL};
	if (o && o->other && o->nother >= 2) {
		size_t j0 = first_from(o->other, o->nother, fmax(o->other_from, f.s[0].t));
		f.os = o->other + j0;
		f.on = o->nother - j0;
	}
	for (int q = 0; q < SP_COUNT; q++)
		f.panel[q] = shows(&f, q) ? f.npanels++ : -1;
	/* a clearance panel taller than usual makes the page taller, not the others smaller */
	double extra = f.panel[SP_CLEAR] >= 0 ? fmax(0.0, f.o->clearance_weight - 1.3) : 0.0;
	plot *p = api->create(f.npanels, 620.0, 120.0 + 165.0 * (f.npanels + extra));
	size_t m = f.n > f.on ? f.n : f.on;
	double *bx = f.bx = calloc(m, sizeof *bx), *by = f.by = calloc(m, sizeof *by);
	int rc = p && bx && by ? 0 : -1;
	if (p)
		api->set_title(p, title);
	if (!rc)
		rc = series_draw(api, p, &f);
	free(bx);
	free(by);
	return emit(api, p, rc, path, keep, err);
}

/* ---- validation figures ---------------------------------------------------------------- */

static struct plot_style val_style(const struct fig_val_curve *c)
{
	struct plot_style st = line_style(c->color, PLOT_SOLID, 1.6);
	if (c->kind == FIG_VAL_REF)
		st = (struct plot_style){c->color, PLOT_NOLINE, 1.2, 0.0, c->marker ? c->marker : PLOT_CIRCLE};
	else if (c->kind == FIG_VAL_CONTEXT)
		st = line_style(c->color, PLOT_DASHED, 1.2);
	else if (c->kind == FIG_VAL_NOTE) /* an empty polygon, no outline, no fill: text alone in the legend */
		st = (struct plot_style){-1, PLOT_NOLINE, 1.0, 0.0, PLOT_NOMARK};
	return st;
}

/* Room above the curves of a panel for its legend: a fixed y range with 7.5 % of the data's
 * span per legend row on top, so that the legend never covers a peak. */
static void val_headroom(const struct plot_api *api, plot *p, int panel, const struct fig_val_curve *c, size_t n)
{
	double lo = 0.0, hi = 0.0; /* the zero line is drawn in every panel */
	int rows = 0;
	for (size_t i = 0; i < n; i++) {
		if (c[i].panel != panel)
			continue;
		rows += c[i].label && c[i].label[0];
		for (size_t k = 0; c[i].kind != FIG_VAL_NOTE && k < c[i].n; k++)
			if (isfinite(c[i].y[k])) {
				lo = fmin(lo, c[i].y[k]);
				hi = fmax(hi, c[i].y[k]);
			}
	}
	double span = hi - lo;
	if (rows > 0 && span > 0.0)
		api->set_yrange(p, panel, lo - 0.05 * span, hi + (0.05 + 0.075 * rows) * span);
}

ab_status fig_validation(const struct plot_api *api, const char *path, const char *title, const char *xlabel,
                         const char *const *ylabels, int npanels, const struct fig_val_curve *c, size_t n,
                         ab_error *err)
{
	if (npanels < 1 || npanels > 3)
		return ab_fail(err, AB_EUSAGE, "a validation figure has 1 to 3 panels, not %d", npanels);
	for (size_t i = 0; i < n; i++)
		if (c[i].panel < 0 || c[i].panel >= npanels)
			return ab_fail(err, AB_EUSAGE, "curve %zu of a validation figure is in panel %d of %d", i, c[i].panel,
			               npanels);
	plot *p = api->create(npanels, 560.0, 110.0 + 270.0 * npanels);
	if (!p)
		return ab_fail(err, AB_ENOMEM, "out of memory making the figure");
	api->set_title(p, title);
	int rc = 0;
	for (int k = 0; k < npanels && !rc; k++) {
		api->set_labels(p, k, k == npanels - 1 ? xlabel : NULL, ylabels[k]);
		rc = api->add_hline(p, k, 0.0, NULL, line_style(-2, PLOT_SOLID, 0.6));
		val_headroom(api, p, k, c, n);
	}
	for (size_t i = 0; i < n && !rc; i++) {
		const struct fig_val_curve *v = &c[i];
		if (v->kind == FIG_VAL_NOTE)
			rc = api->add_polygon(p, v->panel, NULL, NULL, 0, v->label, val_style(v));
		else
			rc = api->add_line(p, v->panel, v->x, v->y, v->n, v->label, val_style(v));
	}
	ab_status st = rc ? ab_fail(err, AB_ENOMEM, "out of memory making the figure") : api->write(p, path, err);
	api->destroy(p);
	return st;
}

/* ---- the autopilot step test ------------------------------------------------------- */

/* Heading change and rudder of the run, and the linear predictions, in degrees. */
static int step_curves(const struct plot_api *api, plot *p, const struct world_sample *s, size_t n,
                       const double *lin_first, const double *lin_full)
{
	double *t = calloc(n, sizeof *t), *h = calloc(n, sizeof *h), *d = calloc(n, sizeof *d);
	int rc = -1;
	if (t && h && d) {
		double psi0 = s[0].s[0].x[SX_PSI];
		for (size_t i = 0; i < n; i++) {
			t[i] = s[i].t;
			h[i] = heading_change(psi0, s[i].s[0].x);
			d[i] = s[i].s[0].x[SX_DELTA] / AB_DEG;
		}
		rc = api->add_line(p, 0, t, h, n, "simulation", line_style(0, PLOT_SOLID, 1.6));
		for (int k = 0; k < 2 && !rc; k++) {
			const double *lin = k ? lin_full : lin_first;
			if (!lin)
				continue;
			for (size_t i = 0; i < n; i++)
				h[i] = lin[i] / AB_DEG;
			rc = api->add_line(p, 0, t, h, n, k ? "linear sway-yaw model (Nomoto 2nd order, gear lag)"
			                                    : "linear first-order Nomoto (K, T)",
			                   line_style(k ? 2 : 4, k ? PLOT_DOTTED : PLOT_DASHED, 1.3));
		}
		rc = rc ? rc : api->add_line(p, 1, t, d, n, "rudder angle", line_style(1, PLOT_SOLID, 1.3));
		for (size_t i = 0; i < n; i++)
			d[i] = s[i].s[0].o.delta / AB_DEG;
		rc = rc ? rc : api->add_line(p, 1, t, d, n, "rudder ordered by the autopilot", line_style(-1, PLOT_DASHED, 0.8));
	}
	free(t);
	free(h);
	free(d);
	return rc;
}

/* The ordered change with its settling band, and the settling time. */
static int step_band(const struct plot_api *api, plot *p, const struct maneuver_step *m)
{
	double c = m->change / AB_DEG, b = m->band / AB_DEG;
	char text[96];
	ab_format(text, sizeof text, "ordered %+.4g\xc2\xb0", c);
	int rc = api->add_hline(p, 0, c, text, line_style(-1, PLOT_DASHED, 0.9));
	ab_format(text, sizeof text, "settling band \xc2\xb1%.2g\xc2\xb0", b);
	rc = rc ? rc : api->add_hline(p, 0, c + b, text, line_style(-2, PLOT_DOTTED, 0.8));
	rc = rc ? rc : api->add_hline(p, 0, c - b, NULL, line_style(-2, PLOT_DOTTED, 0.8));
	if (rc || !isfinite(m->settling_time))
		return rc;
	ab_format(text, sizeof text, "settled at %.0f s", m->settling_time);
	return api->add_vline(p, 0, m->settling_time, text, line_style(2, PLOT_DASHDOT, 1.0));
}

/* The rise from 10 % to 90 % of the change as a dimension at the 90 % level from the
 * 10 % time, with dots at both crossings; the overshoot as a dimension from the ordered
 * heading up to the peak. */
static int step_marks(const struct plot_api *api, plot *p, const struct maneuver_step *m, double span)
{
	double c = m->change / AB_DEG, sg = c > 0 ? 1.0 : -1.0;
	char text[96];
	int rc = 0;
	if (isfinite(m->rise_time)) {
		const double x[2] = {m->t10, m->t90}, y[2] = {0.1 * c, 0.9 * c};
		const double a[2] = {m->t10, 0.9 * c}, b[2] = {m->t90, 0.9 * c}, bar[2] = {0.0, 0.03 * fabs(c)};
		const double gx[2] = {m->t10, m->t10}, gy[2] = {0.1 * c, 0.9 * c};
		struct plot_style dot = {-1, PLOT_NOLINE, 1.2, 0.0, PLOT_CIRCLE};
		ab_format(text, sizeof text, "rise 10\xe2\x80\x93" "90 %%: %.0f s", m->rise_time);
		rc = api->add_line(p, 0, x, y, 2, NULL, dot);
		rc = rc ? rc : api->add_line(p, 0, gx, gy, 2, NULL, line_style(-2, PLOT_DOTTED, 0.8));
		rc = rc ? rc : dimension(api, p, 0, a, b, bar, NULL, 1);
		rc = rc ? rc : api->add_text(p, 0, m->t90, 0.9 * c, text, 0);
	}
	if (!rc && m->overshoot > 0.0) {
		double pk = m->peak / AB_DEG;
		const double a[2] = {m->peak_time, c}, b[2] = {m->peak_time, pk}, bar[2] = {0.006 * span, 0.0};
		ab_format(text, sizeof text, "overshoot %.1f\xc2\xb0 (%.0f %%) at %.0f s", m->overshoot / AB_DEG,
		          m->overshoot_pct, m->peak_time);
		rc = dimension(api, p, 0, a, b, bar, NULL, 1);
		rc = rc ? rc : api->add_text(p, 0, m->peak_time, pk + sg * 0.06 * fabs(c), text, 0);
	}
	return rc;
}

/* The rudder panel: the limits and the largest angle used, with its margin. */
static int step_rudder(const struct plot_api *api, plot *p, const struct world_sample *s, size_t n,
                       const struct maneuver_step_result *r)
{
	const struct maneuver_step *m = &r->sim;
	double lim = r->rudder_limit / AB_DEG;
	char text[96];
	ab_format(text, sizeof text, "rudder limit \xc2\xb1%.0f\xc2\xb0", lim);
	struct plot_style st = line_style(-2, PLOT_DASHDOT, 0.9);
	int rc = api->add_hline(p, 1, lim, text, st);
	rc = rc ? rc : api->add_hline(p, 1, -lim, NULL, st);
	if (rc || !isfinite(m->max_rudder))
		return rc;
	size_t k = 0;
	for (size_t i = 1; i < n; i++)
		if (fabs(s[i].s[0].x[SX_DELTA]) > fabs(s[k].s[0].x[SX_DELTA]))
			k = i;
	double x = s[k].t - s[0].t, y = s[k].s[0].x[SX_DELTA] / AB_DEG;
	struct plot_style dot = {-1, PLOT_NOLINE, 1.4, 0.0, PLOT_CIRCLE};
	ab_format(text, sizeof text, "largest %.1f\xc2\xb0, margin %.1f\xc2\xb0", m->max_rudder / AB_DEG,
	          m->rudder_margin / AB_DEG);
	rc = api->add_line(p, 1, &x, &y, 1, NULL, dot);
	return rc ? rc : api->add_text(p, 1, x, y, text, 0);
}

/* LOS: the cross-track error from the new track, less the steady offset the law keeps. */
static int step_track(const struct plot_api *api, plot *p, const struct world_sample *s, size_t n,
                      const struct maneuver_step_result *r)
{
	double *t = calloc(n, sizeof *t), *y = calloc(n, sizeof *y);
	int rc = -1;
	if (t && y) {
		for (size_t i = 0; i < n; i++) {
			const double *x = s[i].s[0].x;
			t[i] = s[i].t - s[0].t;
			y[i] = ctl_cross_track(r->track_x, r->track_y, r->track_dir, x[SX_X], x[SX_Y]) - r->track_offset;
		}
		char text[96];
		ab_format(text, sizeof text, "cross-track error, largest %.0f m", r->max_cross_track);
		rc = api->add_line(p, 2, t, y, n, text, line_style(5, PLOT_SOLID, 1.3));
		rc = rc ? rc : api->add_hline(p, 2, 0.0, NULL, line_style(-2, PLOT_DOTTED, 0.8));
		api->set_labels(p, 2, "time since the order (s)", "off the new track, + to port (m)");
	}
	free(t);
	free(y);
	return rc;
}

ab_status fig_step(const struct plot_api *api, const char *path, const char *title, const struct world_sample *s,
                   size_t n, const struct maneuver_step_result *r, const double *lin_first, const double *lin_full,
                   ab_error *err)
{
	if (n < 2)
		return ab_fail(err, AB_EUSAGE, "nothing to draw: fewer than two samples");
	plot *p = api->create(r->los ? 3 : 2, 600.0, r->los ? 820.0 : 640.0);
	if (!p)
		return ab_fail(err, AB_ENOMEM, "out of memory making the figure");
	api->set_title(p, title);
	api->set_weight(p, 0, 1.8);
	int rc = step_curves(api, p, s, n, lin_first, lin_full);
	rc = rc ? rc : step_band(api, p, &r->sim);
	rc = rc ? rc : step_marks(api, p, &r->sim, s[n - 1].t - s[0].t);
	rc = rc ? rc : step_rudder(api, p, s, n, r);
	if (!rc && r->los)
		rc = step_track(api, p, s, n, r);
	api->set_labels(p, 0, NULL, "heading change to starboard (deg)");
	api->set_labels(p, 1, r->los ? NULL : "time since the order (s)", "rudder, + to starboard (deg)");
	ab_status st = rc ? ab_fail(err, AB_ENOMEM, "out of memory making the figure") : api->write(p, path, err);
	api->destroy(p);
	return st;
}
