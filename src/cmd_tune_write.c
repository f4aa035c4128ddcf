/* SPDX-FileCopyrightText: 2026 The aqtg developers
 * SPDX-License-Identifier: GPL-2.0-or-later */
/* What aqtg tune writes: the gains file (YAML, with how each loop was
 * tuned and how it holds over its map) and the responses file (HDF5). */
#include "config.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cmd_tune_impl.h"
#include "io/h5write.h"
#include "io/units.h"
#include "util/files.h"
#include "util/mem.h"
#include "util/publish.h"

/* ---- the gains file ---- */

static const char *measure_unit(const tune *t, const tloop *l)
{
	int ix = aqtg_model_find(t->s.m, AQTG_VX, l->info.measure);
	int iy = aqtg_model_find(t->s.m, AQTG_VY, l->info.measure);

	return ix >= 0 ? aqtg_model_var(t->s.m, AQTG_VX, (size_t)ix)->units :
	       iy >= 0 ? aqtg_model_var(t->s.m, AQTG_VY, (size_t)iy)->units : "1";
}

/* YAML has its own spelling of infinity. */
static void yaml_num(FILE *f, const char *key, double v)
{
	if (isinf(v))
		fprintf(f, ", %s: %s.inf", key, v < 0 ? "-" : "");
	else if (isnan(v))
		fprintf(f, ", %s: .nan", key);
	else
		fprintf(f, ", %s: %.4g", key, v);
}

/* One point of the map as a flow mapping: provenance as data. */
static void yaml_ev(FILE *f, const char *label, const aqtg_tune_eval *ev)
{
	fprintf(f, "        - {point: \"%s\"", label);
	yaml_num(f, "cost_s", ev->J);
	fprintf(f, ", stable: %s", ev->stable ? "true" : "false");
	yaml_num(f, "gain_margin_db", ev->gm_db);
	yaml_num(f, "phase_margin_deg", ev->pm_deg);
	yaml_num(f, "damping", ev->zeta);
	yaml_num(f, "damping_required", ev->zeta_req);
	yaml_num(f, "overshoot_percent", ev->overshoot);
	yaml_num(f, "settling_s", ev->settling);
	fprintf(f, "}\n");
}

static int design_in_map(const tune *t)
{
	for (int k = 0; k < t->npts; k++)
		if (!strcmp(t->pts[k].label, t->design_pt.label))
			return 1;
	return 0;
}

int aqtg_tune_write_gains(const tune *t, const char *path, aqtg_err *e)
{
	aqtg_publish p;
	FILE *f;
	char date[32];
	time_t now = time(NULL);
	int rc;

	/* Published: a gains file that a full disk cut short never replaces
	 * the one the aircraft flies with. */
	if ((rc = aqtg_publish_fopen(&p, path, 1, "gains file", &f, e)) < 0)
		return rc;
	strftime(date, sizeof date, "%Y-%m-%d", gmtime(&now));
	fprintf(f, "# Autopilot gains of %s identified by aqtg tune (format: aqtg-controllers(5)).\n"
		"# Written by: %s\n", aqtg_aircraft_name(t->s.ac), t->cmdline);
	fprintf(f, "kind: gains\naircraft: %s\n", aqtg_aircraft_name(t->s.ac));
	fprintf(f, "source: \"aqtg tune %s, %s: the thesis's cost J = int |y_step - 1| dt + "
		"int |y_impulse| dt on the linearised aircraft, NLopt DIRECT-L then BOBYQA, "
		"gain margin >= 6 dB, phase margin >= 45 deg, damping of the modes the loop moves "
		">= %.2f (or %.0f %% of the aircraft's own, if less), minimising the worst point of "
		"the map\"\n", PACKAGE_VERSION, date, AQTG_TUNE_ZETA_MIN, 100 * AQTG_TUNE_ZETA_KEEP);
	fprintf(f, "notes: \"design point: %s; map:", t->design_pt.label);
	for (int k = 0; k < t->npts; k++)
		fprintf(f, " %s%s%s", t->pts[k].label, t->pts[k].trimmed ? "" : " (no trim)",
			k + 1 < t->npts ? "," : "");
	fprintf(f, "\"\nloops:\n");
	for (int i = 0; i < t->nloops; i++) {
		const tloop *l = &t->loops[i];

		if (!l->done)
			continue;
		fprintf(f, "  %s:\n", l->info.name);
		if (l->scheduled) {
			fprintf(f, "    schedule:\n");
			for (int k = 0; k < t->nspeeds; k++)
				fprintf(f, "      - {ias: %g kt, kp: %.6g, ki: %.6g, kd: %.6g}\n",
					t->speeds[k], l->sg[k][0], l->sg[k][1], l->sg[k][2]);
		} else {
			fprintf(f, "    kp: %.6g\n    ki: %.6g\n    kd: %.6g\n", l->g[0], l->g[1],
				l->g[2]);
		}
		fprintf(f, "    error_unit: %s\n", measure_unit(t, l));
		fprintf(f, "    derivative_filter: %g s\n", l->o.tf);
		fprintf(f, "    source: \"aqtg tune %s, %s, designed at %s (horizon %g s), "
			"gains for the worst map point\"\n", PACKAGE_VERSION, date,
			t->design_pt.label, l->o.horizon);
		fprintf(f, "    tuning:\n      design: \"%s\"\n      horizon: %g s\n"
			"      worst_cost: %.4g s\n      design_optimum: {kp: %.6g, ki: %.6g, kd: %.6g}\n"
			"      map:\n", t->design_pt.label, l->o.horizon, l->worst, l->g_design[0],
			l->g_design[1], l->g_design[2]);
		if (!design_in_map(t))
			yaml_ev(f, t->design_pt.label, &l->ev_design);
		for (int k = 0; k < t->npts; k++)
			if (l->ok[k])
				yaml_ev(f, t->pts[k].label, &l->ev[k]);
	}
	return aqtg_publish_fclose(&p, f, e);
}

/* ---- the responses file ---- */

#define NRESP 501   /* samples of each response */

/* One point's step and impulse responses, and the step's command, into the
 * current group. */
static int write_point(aqtg_h5w *w, const tloop *l, const double g[3],
		       const aqtg_tune_plant *p, const char *label, const aqtg_tune_eval *ev,
		       aqtg_err *e)
{
	double *buf = aqtg_calloc(3 * NRESP, sizeof *buf), *ys, *yi;
	aqtg_pid pid;
	int rc;

	if (!buf)
		return aqtg_error(e, AQTG_ENOMEM, "out of memory");
	ys = buf + NRESP;
	yi = ys + NRESP;
	aqtg_tune_pid(g, &l->o, &pid);
	for (int k = 0; k < NRESP; k++)
		buf[k] = l->o.horizon * k / (NRESP - 1);
	if ((rc = aqtg_tune_responses(p, &pid, l->o.horizon, NRESP, ys, yi, e)) == 0 &&
	    (rc = aqtg_h5w_attr_string(w, NULL, "point", label, e)) == 0 &&
	    (rc = aqtg_h5w_attr_doubles(w, NULL, "gains", g, 3, e)) == 0 &&
	    (rc = aqtg_h5w_attr_double(w, NULL, "J", ev->J, e)) == 0 &&
	    (rc = aqtg_h5w_attr_int(w, NULL, "stable", ev->stable, e)) == 0 &&
	    (rc = aqtg_h5w_attr_double(w, NULL, "gain_margin_db", ev->gm_db, e)) == 0 &&
	    (rc = aqtg_h5w_attr_double(w, NULL, "phase_margin_deg", ev->pm_deg, e)) == 0 &&
	    (rc = aqtg_h5w_attr_double(w, NULL, "damping", ev->zeta, e)) == 0 &&
	    (rc = aqtg_h5w_attr_double(w, NULL, "damping_required", ev->zeta_req, e)) == 0 &&
	    (rc = aqtg_h5w_attr_double(w, NULL, "overshoot_percent", ev->overshoot, e)) == 0 &&
	    (rc = aqtg_h5w_attr_double(w, NULL, "settling_s", ev->settling, e)) == 0 &&
	    (rc = aqtg_h5w_time(w, buf, NRESP, "s", "time after the step or impulse", e)) == 0 &&
	    (rc = aqtg_h5w_signal(w, "y_step", ys, NRESP, "", "unit step response of the "
				  "linear closed loop", e)) == 0)
		rc = aqtg_h5w_signal(w, "y_impulse", yi, NRESP, "1/s", "unit impulse response "
				     "of the linear closed loop", e);
	aqtg_free(buf);
	return rc;
}

static int write_loop_responses(aqtg_h5w *w, const tune *t, const tloop *l, aqtg_err *e)
{
	aqtg_tune_plant p;
	char name[32];
	double gb[3];
	int rc;

	TRYC(aqtg_h5w_group_begin(w, l->info.name, e));
	TRYC(aqtg_h5w_attr_doubles(w, NULL, "gains", l->g, 3, e));
	TRYC(aqtg_h5w_attr_double(w, NULL, "horizon", l->o.horizon, e));
	for (int k = -1; k < t->npts; k++) {
		const point *pt = k < 0 ? &t->design_pt : &t->pts[k];

		if (k >= 0 && !l->ok[k])
			continue;
		snprintf(name, sizeof name, k < 0 ? "design" : "point_%d", k);
		TRYC(aqtg_h5w_group_begin(w, name, e));
		TRYC(aqtg_tune_loop_plant(t, l, pt, &p, e));
		rc = write_point(w, l, aqtg_tune_gains_at(t, l, pt, gb), &p, pt->label,
				 k < 0 ? &l->ev_design : &l->ev[k], e);
		aqtg_tune_plant_release(&p);
		if (rc < 0)
			return rc;
		TRYC(aqtg_h5w_group_end(w, e));
	}
	return aqtg_h5w_group_end(w, e);
}

int aqtg_tune_write_responses(const tune *t, const char *path, aqtg_err *e)
{
	aqtg_h5w *w = NULL;
	int rc;

	if ((rc = aqtg_h5w_create(path, 1, &w, e)) < 0)
		return rc;
	rc = aqtg_h5w_attr_string(w, "/", "aircraft", aqtg_aircraft_name(t->s.ac), e);
	for (int i = 0; i < t->nloops && rc == 0; i++)
		if (t->loops[i].done)
			rc = write_loop_responses(w, t, &t->loops[i], e);
	if (rc == 0)
		rc = aqtg_h5w_commit(w, e);
	aqtg_h5w_destroy(w);
	return rc;
}

