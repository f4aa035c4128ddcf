/* SPDX-FileCopyrightText: 2026 The aqtg developers
 * SPDX-License-Identifier: GPL-2.0-or-later */
#include "qtg/results.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "fly/device.h"
#include "io/h5write.h"
#include "util/mem.h"

const char *aqtg_case_status_name(aqtg_case_status s)
{
	switch (s) {
	case AQTG_CASE_OK: return "ok";
	case AQTG_CASE_TRIM_FAILED: return "trim failed";
	case AQTG_CASE_DIVERGED: return "diverged";
	case AQTG_CASE_ERROR: return "error";
	case AQTG_CASE_OUTSIDE_ENVELOPE: return "off envelope";
	}
	return "?";
}

#define TRY(x) do { if ((rc = (x)) < 0) return rc; } while (0)

/* A vector as one array with its element names and units beside it, so
 * that h5py users zip names and values and MATLAB users read both. */
static int write_named(aqtg_h5w *w, const char *name, const char *long_name,
		       const aqtg_named *v, aqtg_err *e)
{
	int rc;

	TRY(aqtg_h5w_array(w, name, v->v, v->n, "SI, see units_of", long_name, e));
	TRY(aqtg_h5w_attr_strings(w, name, "names", v->names, v->n, e));
	return aqtg_h5w_attr_strings(w, name, "units_of", v->units, v->n, e);
}

/* The evaluated quantities: a table of name, value, reference, half-width
 * of the accepted interval (or NaN for a range), margin and unit, and beside
 * it each one's verdict, accepted interval and how it was found. */
static int write_metrics(aqtg_h5w *w, const aqtg_case_result *c, aqtg_err *e)
{
	aqtg_h5_metric *rows = aqtg_calloc(c->nmetrics, sizeof *rows);
	const char **verdicts = aqtg_calloc(c->nmetrics, sizeof *verdicts);
	const char **notes = aqtg_calloc(c->nmetrics, sizeof *notes);
	const char **sources = aqtg_calloc(c->nmetrics, sizeof *sources);
	double *lo = aqtg_calloc(c->nmetrics, sizeof *lo), *hi = aqtg_calloc(c->nmetrics, sizeof *hi);
	double *lin = aqtg_calloc(c->nmetrics, sizeof *lin);
	double *dv = aqtg_calloc(c->nmetrics, sizeof *dv);
	const char **dunit = aqtg_calloc(c->nmetrics, sizeof *dunit);
	double *dscale = aqtg_calloc(c->nmetrics, sizeof *dscale);
	double *doffset = aqtg_calloc(c->nmetrics, sizeof *doffset);
	int rc = 0;

	if (!rows || !verdicts || !notes || !sources || !lo || !hi || !lin || !dv || !dunit ||
	    !dscale || !doffset) {
		rc = aqtg_error(e, AQTG_ENOMEM, "out of memory");
		goto done;
	}
	for (size_t i = 0; i < c->nmetrics; i++) {
		const aqtg_eval_result *m = &c->metrics[i];

		snprintf(rows[i].name, sizeof rows[i].name, "%s", m->name);
		snprintf(rows[i].unit, sizeof rows[i].unit, "%s", m->unit);
		rows[i].value = m->value;
		rows[i].reference = m->reference;
		rows[i].tolerance = isfinite(m->reference) ? (m->hi - m->lo) / 2 : NAN;
		rows[i].margin = m->margin;
		verdicts[i] = aqtg_verdict_name(m->verdict);
		/* a reported quantity's how ends with why it is not judged */
		notes[i] = m->why[0] && m->verdict != AQTG_REPORTED ? m->why : m->how;
		sources[i] = m->source ? m->source : "";
		lo[i] = m->lo;
		hi[i] = m->hi;
		lin[i] = m->linear;
		dv[i] = m->data_value;
		dunit[i] = m->display_unit;
		dscale[i] = m->display_scale;
		doffset[i] = m->display_offset;
	}
	if ((rc = aqtg_h5w_metrics(w, "metrics", rows, c->nmetrics, e)) == 0 &&
	    (rc = aqtg_h5w_attr_strings(w, "metrics", "verdicts", verdicts, c->nmetrics, e)) == 0 &&
	    (rc = aqtg_h5w_attr_doubles(w, "metrics", "accepted_low", lo, c->nmetrics, e)) == 0 &&
	    (rc = aqtg_h5w_attr_doubles(w, "metrics", "accepted_high", hi, c->nmetrics, e)) == 0 &&
	    (rc = aqtg_h5w_attr_doubles(w, "metrics", "linear_model", lin, c->nmetrics, e)) == 0 &&
	    /* the flight test's value beside the model's: by the same extractor
	     * on the validation data, or the data at a band's worst sample */
	    (rc = aqtg_h5w_attr_doubles(w, "metrics", "data_value", dv, c->nmetrics, e)) == 0)
		rc = aqtg_h5w_attr_strings(w, "metrics", "how", notes, c->nmetrics, e);
	if (rc == 0)
		rc = aqtg_h5w_attr_strings(w, "metrics", "sources", sources, c->nmetrics, e);
	/* What each verdict rests on besides the aircraft's data, one mark a
	 * line (judge/provenance.h). */
	for (size_t i = 0; rc == 0 && i < c->nmetrics; i++)
		notes[i] = c->metrics[i].provenance;
	if (rc == 0)
		rc = aqtg_h5w_attr_strings(w, "metrics", "provenance", notes, c->nmetrics, e);
	/* The unit each quantity is shown in (the plan's, else the pilot's):
	 * SI = shown * display_scales + display_offsets. */
	if (rc == 0 &&
	    (rc = aqtg_h5w_attr_strings(w, "metrics", "display_units", dunit, c->nmetrics, e)) == 0 &&
	    (rc = aqtg_h5w_attr_doubles(w, "metrics", "display_scales", dscale, c->nmetrics, e)) == 0)
		rc = aqtg_h5w_attr_doubles(w, "metrics", "display_offsets", doffset, c->nmetrics, e);
done:
	aqtg_free(dunit);
	aqtg_free(dscale);
	aqtg_free(doffset);
	aqtg_free(rows);
	aqtg_free(verdicts);
	aqtg_free(notes);
	aqtg_free(sources);
	aqtg_free(lo);
	aqtg_free(hi);
	aqtg_free(lin);
	aqtg_free(dv);
	return rc;
}

/* The validation data of each band check, on the simulation's clock with
 * the band about them, so that the report and the user's own plots draw
 * the flown signal against what it was judged by. */
static int write_validation(aqtg_h5w *w, const aqtg_case_result *c, aqtg_err *e)
{
	static const char *const cols[] = { "time", "reference", "low", "high" };
	size_t nb = 0;
	int rc;

	for (size_t i = 0; i < c->nmetrics; i++)
		nb += c->metrics[i].nband > 0;
	if (!nb)
		return 0;
	TRY(aqtg_h5w_group_begin(w, "validation", e));
	for (size_t i = 0; i < c->nmetrics; i++) {
		const aqtg_eval_result *m = &c->metrics[i];
		char name[128];

		if (!m->nband)
			continue;
		/* A '/' would make a path of the plan's label. */
		snprintf(name, sizeof name, "%.100s", m->name);
		for (char *p = name; *p; p++)
			if (*p == '/')
				*p = '_';
		if (!name[0] || !strcmp(name, "."))
			snprintf(name, sizeof name, "band");
		/* Labels need not be unique in a plan; datasets must be. */
		for (size_t j = 0; j < i; j++)
			if (c->metrics[j].nband && !strcmp(c->metrics[j].name, m->name)) {
				size_t len = strlen(name);

				snprintf(name + len, sizeof name - len, " (%zu)", i + 1);
				break;
			}
		TRY(aqtg_h5w_matrix(w, name, m->band, m->nband, 4, NULL, cols,
				    "validation data and the band about them", e));
		TRY(aqtg_h5w_attr_string(w, name, "signal", m->of, e));
		TRY(aqtg_h5w_attr_string(w, name, "units", m->unit, e));
		TRY(aqtg_h5w_attr_string(w, name, "time_units", "s", e));
		TRY(aqtg_h5w_attr_string(w, name, "verdict", aqtg_verdict_name(m->verdict), e));
	}
	return aqtg_h5w_group_end(w, e);
}

/* The gains of every loop the case flew (its recording has the loop's
 * reference), as the gains file writes them: what the report and an
 * inspector need to know of the autopilot that flew the maneuver. */
static int write_gains(aqtg_h5w *w, const aqtg_case_result *c, aqtg_err *e)
{
	size_t ng = aqtg_gains_count(c->gains);
	double ias = NAN;
	int written = 0, rc;

	for (size_t i = 0; i < c->trim_y.n; i++)
		if (!strcmp(c->trim_y.names[i], "ias"))
			ias = c->trim_y.v[i];
	for (size_t i = 0; i < ng; i++) {
		aqtg_gain_info gi;
		char ref[160];

		aqtg_gains_info_at(c->gains, i, ias, &gi);
		snprintf(ref, sizeof ref, "%s_reference", gi.loop);
		if (aqtg_rec_find(c->rec, ref) < 0)
			continue;
		if (!written++)
			TRY(aqtg_h5w_group_begin(w, "gains", e));
		TRY(aqtg_h5w_group_begin(w, gi.loop, e));
		TRY(aqtg_h5w_attr_double(w, ".", "kp", gi.kp, e));
		TRY(aqtg_h5w_attr_double(w, ".", "ki", gi.ki, e));
		TRY(aqtg_h5w_attr_double(w, ".", "kd", gi.kd, e));
		TRY(aqtg_h5w_attr_string(w, ".", "error_unit", gi.error_unit ? gi.error_unit : "SI", e));
		TRY(aqtg_h5w_attr_string(w, ".", "command_unit", gi.command_unit ? gi.command_unit : "SI",
					 e));
		TRY(aqtg_h5w_attr_double(w, ".", "derivative_filter", gi.filter_time, e));
		TRY(aqtg_h5w_attr_string(w, ".", "source", gi.source ? gi.source : "", e));
		if (gi.nsched)
			TRY(aqtg_h5w_attr_double(w, ".", "scheduled_at_ias", ias, e));
		TRY(aqtg_h5w_group_end(w, e));
	}
	return written ? aqtg_h5w_group_end(w, e) : 0;
}

/* The modes of m as the group named group; with duration (not NULL: the
 * closed loop's), also which mode is the least stable and which the least
 * damped (aqtg_modes_least_*, -1 for none) and the case's duration, so
 * that a reader judges "within the case" as aqtg run did. */
static int write_modes(aqtg_h5w *w, const char *group, const aqtg_modes *m,
		       const double *duration, aqtg_err *e)
{
	static const struct { const char *n, *u; size_t off; } f[] = {
		{ "re", "1/s", offsetof(aqtg_mode, re) }, { "im", "rad/s", offsetof(aqtg_mode, im) },
		{ "wn", "rad/s", offsetof(aqtg_mode, wn) }, { "zeta", "1", offsetof(aqtg_mode, zeta) },
		{ "period", "s", offsetof(aqtg_mode, period) },
		{ "t_half", "s", offsetof(aqtg_mode, t_half) },
		{ "t_double", "s", offsetof(aqtg_mode, t_double) },
		{ "tau", "s", offsetof(aqtg_mode, tau) },
	};
	size_t nm = aqtg_modes_count(m);
	double *col = aqtg_calloc(nm + 1, sizeof *col);
	const char **names = aqtg_calloc(nm + 1, sizeof *names);
	int rc;

	if (!col || !names) {
		rc = aqtg_error(e, AQTG_ENOMEM, "out of memory");
		goto done;
	}
	for (size_t k = 0; k < nm; k++)
		names[k] = aqtg_mode_kind_name(aqtg_modes_get(m, k)->kind);
	if ((rc = aqtg_h5w_group_begin(w, group, e)) < 0 ||
	    (rc = aqtg_h5w_attr_strings(w, NULL, "names", names, nm, e)) < 0)
		goto done;
	if (duration) {
		size_t ls = aqtg_modes_least_stable(m), ld = aqtg_modes_least_damped(m);

		if ((rc = aqtg_h5w_attr_int(w, ".", "least_stable", ls < nm ? (int)ls : -1, e)) < 0 ||
		    (rc = aqtg_h5w_attr_int(w, ".", "least_damped", ld < nm ? (int)ld : -1, e)) < 0 ||
		    (rc = aqtg_h5w_attr_double(w, ".", "duration", *duration, e)) < 0)
			goto done;
	}
	for (size_t j = 0; j < sizeof f / sizeof f[0]; j++) {
		for (size_t k = 0; k < nm; k++)
			col[k] = *(const double *)((const char *)aqtg_modes_get(m, k) + f[j].off);
		if ((rc = aqtg_h5w_array(w, f[j].n, col, nm, f[j].u, f[j].n, e)) < 0)
			goto done;
	}
	rc = aqtg_h5w_group_end(w, e);
done:
	aqtg_free(col);
	aqtg_free(names);
	return rc;
}

int aqtg_results_write_modes(aqtg_h5w *w, const aqtg_modes *m, aqtg_err *e)
{
	return write_modes(w, "modes", m, NULL, e);
}

/* Where the case left the model's domain (SI, with the unit beside), and
 * the edges it was let fly past, with why. */
static int write_envelope(aqtg_h5w *w, const aqtg_case_result *c, aqtg_err *e)
{
	const aqtg_envelope_exit *x = c->envelope_exit;
	const char *ignored[AQTG_ENV_COUNT];
	size_t n = 0;
	int rc;

	if (x && x->left) {
		TRY(aqtg_h5w_attr_double(w, ".", "envelope_exit_time", x->t, e));
		TRY(aqtg_h5w_attr_string(w, ".", "envelope_exit_variable", aqtg_envelope_var(x->var), e));
		TRY(aqtg_h5w_attr_double(w, ".", "envelope_exit_value", x->value, e));
		TRY(aqtg_h5w_attr_double(w, ".", "envelope_exit_edge", x->edge, e));
		TRY(aqtg_h5w_attr_string(w, ".", "envelope_exit_units", aqtg_envelope_units(x->var), e));
	}
	for (int k = 0; c->envelope && k < AQTG_ENV_COUNT; k++)
		if (c->envelope->ignored[k])
			ignored[n++] = aqtg_envelope_var(k);
	if (n) {
		TRY(aqtg_h5w_attr_strings(w, ".", "envelope_ignore", ignored, n, e));
		TRY(aqtg_h5w_attr_string(w, ".", "envelope_ignore_reason",
					 c->envelope_reason ? c->envelope_reason : "", e));
	}
	return 0;
}

/* The event times with their names: as many as the case had. */
static int write_events(aqtg_h5w *w, const aqtg_rec *r, aqtg_err *e)
{
	size_t nev = aqtg_rec_nevents(r);
	const char **names = aqtg_calloc(nev ? nev : 1, sizeof *names);
	double *times = aqtg_calloc(nev ? nev : 1, sizeof *times);
	int rc;

	if (!names || !times) {
		rc = aqtg_error(e, AQTG_ENOMEM, "out of memory");
		goto done;
	}
	for (size_t k = 0; k < nev; k++) {
		names[k] = aqtg_rec_event_name(r, k);
		times[k] = aqtg_rec_event_time(r, k);
	}
	rc = aqtg_h5w_array(w, "event_time", times, nev, "s", "times of the case's events", e);
	if (rc == 0)
		rc = aqtg_h5w_attr_strings(w, "event_time", "names", names, nev, e);
done:
	aqtg_free(names);
	aqtg_free(times);
	return rc;
}

/* The group vmca (aqtg-results(5)): the speed the case's search found, in
 * SI with its units, the bracket it searched, and what gave out below. */
static int write_vmca(aqtg_h5w *w, const aqtg_case_result *c, aqtg_err *e)
{
	static const char *const status[] = { "found", "below", "above" };
	const aqtg_vmca_result *v = c->vmca;
	int rc;

	TRY(aqtg_h5w_group_begin(w, "vmca", e));
	TRY(aqtg_h5w_attr_double(w, ".", "value", v->status == AQTG_VMCA_FOUND ? v->vmca : NAN, e));
	TRY(aqtg_h5w_attr_string(w, ".", "units", "m/s", e));
	TRY(aqtg_h5w_attr_string(w, ".", "speed", "ias", e));
	TRY(aqtg_h5w_attr_string(w, ".", "status", status[v->status], e));
	TRY(aqtg_h5w_attr_double(w, ".", "search_from", c->vmca_from, e));
	TRY(aqtg_h5w_attr_double(w, ".", "search_to", c->vmca_to, e));
	TRY(aqtg_h5w_attr_double(w, ".", "resolution", AQTG_VMCA_RESOLUTION, e));
	TRY(aqtg_h5w_attr_double(w, ".", "max_bank", c->vmca_bank, e));
	TRY(aqtg_h5w_attr_string(w, ".", "max_bank_units", "rad", e));
	TRY(aqtg_h5w_attr_double(w, ".", "bracket_low", v->lo, e));
	TRY(aqtg_h5w_attr_double(w, ".", "bracket_high", v->hi, e));
	TRY(aqtg_h5w_attr_int(w, ".", "trims", v->steps, e));
	TRY(aqtg_h5w_attr_string(w, ".", "why_below", v->status == AQTG_VMCA_BELOW ? "" : v->why_lo,
				 e));
	return aqtg_h5w_group_end(w, e);
}

static int write_case(aqtg_h5w *w, const aqtg_case_result *c, aqtg_err *e)
{
	int rc;

	TRY(aqtg_h5w_group_begin(w, c->id, e));
	TRY(aqtg_h5w_attr_string(w, ".", "test", c->test ? c->test : c->id, e));
	TRY(aqtg_h5w_attr_string(w, ".", "title", c->title ? c->title : "", e));
	TRY(aqtg_h5w_attr_string(w, ".", "reference", c->reference ? c->reference : "", e));
	TRY(aqtg_h5w_attr_string(w, ".", "condition", c->condition ? c->condition : "", e));
	TRY(aqtg_h5w_attr_string(w, ".", "status", aqtg_case_status_name(c->status), e));
	TRY(aqtg_h5w_attr_string(w, ".", "message", c->message ? c->message : "", e));
	TRY(aqtg_h5w_attr_string(w, ".", "verdict", aqtg_verdict_name(c->verdict), e));
	TRY(aqtg_h5w_attr_string(w, ".", "verdict_reason", c->verdict_reason ? c->verdict_reason : "",
				 e));
	if (c->objective)
		TRY(aqtg_h5w_attr_string(w, ".", "objective", c->objective, e));
	if (c->procedure)
		TRY(aqtg_h5w_attr_string(w, ".", "procedure", c->procedure, e));
	if (c->findings && c->findings[0])
		TRY(aqtg_h5w_attr_string(w, ".", "findings", c->findings, e));
	TRY(write_envelope(w, c, e));
	if (c->vmca)
		TRY(write_vmca(w, c, e));
	if (c->nmetrics) {
		TRY(write_metrics(w, c, e));
		TRY(write_validation(w, c, e));
	}
	if (c->trim_x.n) {
		TRY(aqtg_h5w_group_begin(w, "trim", e));
		TRY(write_named(w, "states", "trimmed states", &c->trim_x, e));
		TRY(write_named(w, "inputs", "trimmed inputs", &c->trim_u, e));
		TRY(write_named(w, "outputs", "outputs at the trim", &c->trim_y, e));
		if (c->mass > 0) {
			TRY(aqtg_h5w_attr_double(w, ".", "mass", c->mass, e));
			TRY(aqtg_h5w_attr_doubles(w, ".", "cg", c->cg, 3, e));
		}
		TRY(aqtg_h5w_group_end(w, e));
	}
	if (c->modes)
		TRY(aqtg_results_write_modes(w, c->modes, e));
	if (c->cl_modes)
		TRY(write_modes(w, "closed_loop_modes", c->cl_modes, &c->duration, e));
	if (c->rec && c->gains)
		TRY(write_gains(w, c, e));
	if (c->rec && aqtg_rec_length(c->rec)) {
		const aqtg_rec *r = c->rec;
		size_t n = aqtg_rec_length(r), nev = aqtg_rec_nevents(r);

		TRY(aqtg_h5w_time(w, aqtg_rec_time(r), n, "s", "time", e));
		for (size_t i = 0; i < aqtg_rec_nsignals(r); i++)
			TRY(aqtg_h5w_signal(w, aqtg_rec_name(r, i), aqtg_rec_values(r, i), n,
					    aqtg_rec_units(r, i), aqtg_rec_long_name(r, i), e));
		if (nev)
			TRY(write_events(w, r, e));
	}
	return aqtg_h5w_group_end(w, e);
}

int aqtg_results_write_summary(aqtg_h5w *w, const aqtg_results_summary *s, aqtg_err *e)
{
	long long count[AQTG_NVERDICTS] = { 0 }, outside = 0;
	const char *off = aqtg_case_status_name(AQTG_CASE_OUTSIDE_ENVELOPE);
	int rc;

	for (size_t i = 0; i < s->n; i++) {
		int k = 0;

		outside += s->statuses && !strcmp(s->statuses[i], off);
		while (k < AQTG_NVERDICTS && strcmp(s->verdicts[i], aqtg_verdict_name((aqtg_verdict)k)))
			k++;
		if (k == AQTG_NVERDICTS)
			return aqtg_error(e, AQTG_EINPUT, "case '%s': the verdict '%s' is none of PASS, "
					  "FAIL, NOT EVALUATED, NO GENERIC RANGE", s->ids[i],
					  s->verdicts[i]);
		count[k]++;
	}
	TRY(aqtg_h5w_attr_strings(w, "/", "cases", s->ids, s->n, e));
	TRY(aqtg_h5w_attr_strings(w, "/", "verdicts", s->verdicts, s->n, e));
	TRY(aqtg_h5w_attr_int(w, "/", "n_pass", count[AQTG_PASS], e));
	TRY(aqtg_h5w_attr_int(w, "/", "n_fail", count[AQTG_FAIL], e));
	TRY(aqtg_h5w_attr_int(w, "/", "n_not_evaluated", count[AQTG_NOT_EVALUATED], e));
	TRY(aqtg_h5w_attr_int(w, "/", "n_no_generic_range", count[AQTG_NO_GENERIC_RANGE], e));
	TRY(aqtg_h5w_attr_int(w, "/", "n_outside_envelope", outside, e));
	TRY(aqtg_h5w_attr_int(w, "/", "partial", s->nmissing_shards > 0, e));
	if (s->nmissing_shards) {
		TRY(aqtg_h5w_attr_strings(w, "/", "missing_shards", s->missing_shards,
					  s->nmissing_shards, e));
		TRY(aqtg_h5w_attr_strings(w, "/", "missing_cases", s->missing_cases,
					  s->nmissing_cases, e));
	}
	return 0;
}

/* The root attributes of the run, before any case. */
static int write_info(aqtg_h5w *w, const aqtg_run_info *info, aqtg_err *e)
{
	int rc;

	TRY(aqtg_h5w_attr_string(w, "/", "aqtg_version", info->version, e));
	if (info->created)
		TRY(aqtg_h5w_attr_string(w, "/", "created", info->created, e));
	TRY(aqtg_h5w_attr_string(w, "/", "plan", info->plan ? info->plan : "", e));
	TRY(aqtg_h5w_attr_string(w, "/", "plan_name", info->plan_name ? info->plan_name : "", e));
	TRY(aqtg_h5w_attr_string(w, "/", "aircraft", info->aircraft ? info->aircraft : "", e));
	if (info->plan_title)
		TRY(aqtg_h5w_attr_string(w, "/", "plan_title", info->plan_title, e));
	if (info->regulation)
		TRY(aqtg_h5w_attr_string(w, "/", "regulation", info->regulation, e));
	TRY(aqtg_h5w_attr_strings(w, "/", "input_files", info->files, info->nfiles, e));
	TRY(aqtg_h5w_attr_strings(w, "/", "input_sha256", info->sha256, info->nfiles, e));
	TRY(aqtg_h5w_attr_double(w, "/", "sample_rate", info->sample_rate, e));
	if (info->plan_sha256)
		TRY(aqtg_h5w_attr_string(w, "/", "plan_sha256", info->plan_sha256, e));
	if (info->plan_cases)
		TRY(aqtg_h5w_attr_strings(w, "/", "plan_cases", info->plan_cases, info->nplan_cases,
					  e));
	if (info->shard_count > 0) {
		TRY(aqtg_h5w_attr_int(w, "/", "shard_index", info->shard_index, e));
		TRY(aqtg_h5w_attr_int(w, "/", "shard_count", info->shard_count, e));
	}
	if (info->device)
		TRY(aqtg_device_write(w, info->device, e));
	return 0;
}

/* What the root summary needs of each case written: its id (copied: the
 * case's memory goes as soon as it is written), verdict and status names
 * (static). */
struct aqtg_results_writer {
	aqtg_h5w *w;
	size_t n, cap;
	char **ids;
	const char **verdicts, **statuses;
	int failed;
};

int aqtg_results_open(const char *path, int force, const aqtg_run_info *info,
		      aqtg_results_writer **out, aqtg_err *e)
{
	aqtg_results_writer *rw = aqtg_calloc(1, sizeof *rw);
	int rc;

	*out = NULL;
	if (!rw)
		return aqtg_error(e, AQTG_ENOMEM, "out of memory");
	if ((rc = aqtg_h5w_create(path, force, &rw->w, e)) < 0 ||
	    (rc = write_info(rw->w, info, e)) < 0) {
		aqtg_results_destroy(rw);
		return rc;
	}
	*out = rw;
	return 0;
}

int aqtg_results_add(aqtg_results_writer *rw, const aqtg_case_result *c, aqtg_err *e)
{
	int rc;

	if (rw->failed)
		return aqtg_error(e, AQTG_EINTERNAL, "the results writer failed before");
	if (rw->n == rw->cap) {
		size_t cap = rw->cap ? 2 * rw->cap : 64;
		char **ids = aqtg_realloc(rw->ids, cap * sizeof *ids);
		const char **v, **st;

		if (ids)
			rw->ids = ids;
		v = ids ? aqtg_realloc(rw->verdicts, cap * sizeof *v) : NULL;
		if (v)
			rw->verdicts = v;
		st = v ? aqtg_realloc(rw->statuses, cap * sizeof *st) : NULL;
		if (!st)
			return aqtg_error(e, AQTG_ENOMEM, "out of memory");
		rw->statuses = st;
		rw->cap = cap;
	}
	if (!(rw->ids[rw->n] = aqtg_strdup(c->id)))
		return aqtg_error(e, AQTG_ENOMEM, "out of memory");
	rw->verdicts[rw->n] = aqtg_verdict_name(c->verdict);
	rw->statuses[rw->n] = aqtg_case_status_name(c->status);
	rw->n++;
	/* A case half written cannot be taken back: the file is given up. */
	if ((rc = write_case(rw->w, c, e)) < 0)
		rw->failed = 1;
	return rc;
}

int aqtg_results_close(aqtg_results_writer *rw, aqtg_err *e)
{
	int rc;

	if (rw->failed)
		return aqtg_error(e, AQTG_EINTERNAL, "the results writer failed before");
	rw->failed = 1;   /* whatever follows, the writer is done */
	rc = aqtg_results_write_summary(rw->w, &(aqtg_results_summary){ .n = rw->n,
			.ids = (const char *const *)rw->ids, .verdicts = rw->verdicts,
			.statuses = rw->statuses }, e);
	if (rc == 0)
		rc = aqtg_h5w_commit(rw->w, e);
	return rc;
}

void aqtg_results_destroy(aqtg_results_writer *rw)
{
	if (!rw)
		return;
	aqtg_h5w_destroy(rw->w);
	for (size_t i = 0; i < rw->n; i++)
		aqtg_free(rw->ids[i]);
	aqtg_free(rw->ids);
	aqtg_free(rw->verdicts);
	aqtg_free(rw->statuses);
	aqtg_free(rw);
}

int aqtg_results_write(const char *path, int force, const aqtg_run_info *info,
		       const aqtg_case_result *cases, size_t n, aqtg_err *e)
{
	aqtg_results_writer *rw;
	int rc = aqtg_results_open(path, force, info, &rw, e);

	for (size_t i = 0; rc == 0 && i < n; i++)
		rc = aqtg_results_add(rw, &cases[i], e);
	if (rc == 0)
		rc = aqtg_results_close(rw, e);
	aqtg_results_destroy(rw);
	return rc;
}
