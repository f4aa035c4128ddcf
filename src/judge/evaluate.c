/* SPDX-FileCopyrightText: 2026 The aqtg developers
 * SPDX-License-Identifier: GPL-2.0-or-later */
#include "judge/evaluate.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "io/display.h"
#include "io/units.h"
#include "judge/evaluate_impl.h"
#include "judge/extract.h"
#include "util/mem.h"

/* ---- running ---- */

/* The quantity of a signal's rate: rad -> rad/s, m -> m/s. */
aqtg_quantity aqtg_ev_rate_of(aqtg_quantity q)
{
	switch (q) {
	case AQTG_Q_ANGLE: return AQTG_Q_ANGULAR_RATE;
	case AQTG_Q_ANGULAR_RATE: return AQTG_Q_ANGULAR_ACCEL;
	case AQTG_Q_LENGTH: return AQTG_Q_SPEED;
	case AQTG_Q_SPEED: return AQTG_Q_ACCELERATION;
	case AQTG_Q_DIMENSIONLESS: return AQTG_Q_FREQUENCY;
	default: return AQTG_Q_COUNT;
	}
}

void aqtg_ev_set_why(aqtg_eval_result *r, const char *fmt, const char *a, const char *b)
{
	r->verdict = AQTG_NOT_EVALUATED;
	snprintf(r->why, sizeof r->why, fmt, a, b);
}

/* What an extractor works on: the model's recording, or the columns of the
 * validation data, with the shift from the plan's case times to its own
 * (0 for the recording; the data's event less aligned_at for the data). */
typedef struct series {
	const double *t, *v, *w;  /* t NULL: snapshot points without time; v or w NULL: absent */
	size_t n;
	aqtg_quantity qs, qw;     /* of v and of w */
	double shift;
	const aqtg_rec *rec;      /* its events; NULL: the data, which have none */
	struct osc_memo *memo;    /* the recording's last oscillation; NULL: none kept */
} series;

/* The oscillation of a recorded signal over a window, kept for the case's
 * next quantity of the same (a period and its cycles to half amplitude):
 * the fit is most of a phugoid's judging.  Only the recording's: its
 * arrays stay put while the case is judged, where the data's columns are
 * read anew for each quantity. */
typedef struct osc_memo {
	const double *v;
	size_t n;
	double from, to;
	aqtg_osc osc;
	int valid;
} osc_memo;

static int same_time(double a, double b)
{
	return a == b || (isnan(a) && isnan(b));
}

/* A plan's time on the series' clock, NAN kept. */
static double at(const series *s, double t)
{
	return isnan(t) ? NAN : t + s->shift;
}

/* The value of item it on the series, in SI, and its quantity. */
static int extract(const item *it, const series *sr, double *value, aqtg_quantity *q,
		   aqtg_eval_result *r, aqtg_err *e)
{
	const double *t = sr->t, *v = sr->v, *w = sr->w;
	size_t n = sr->n;
	aqtg_quantity qs = sr->qs;
	const double from = at(sr, it->from), to = at(sr, it->to);
	int rc;

	*q = aqtg_ev_item_quantity(it, qs, sr->qw);
	switch (it->ex) {
	case EX_OSCILLATION: {
		aqtg_osc_opts o;
		aqtg_osc osc;

		aqtg_osc_opts_init(&o);
		o.t0 = from;
		o.t1 = to;
		if (sr->memo && sr->memo->valid && sr->memo->v == v && sr->memo->n == n &&
		    same_time(sr->memo->from, from) && same_time(sr->memo->to, to)) {
			osc = sr->memo->osc;
			goto fitted;
		}
		/* The damped-sinusoid fit costs time in proportion to the samples;
		 * a phugoid recorded at 50 Hz has a hundred times more than the
		 * peaks and the fit need, so long records are thinned to about
		 * 2000 samples (still tens per period of any mode a test asks). */
		if (n > 4000) {
			size_t step = n / 2000, m = 0;
			double *ts = aqtg_malloc((n / step + 1) * sizeof *ts);
			double *vs = aqtg_malloc((n / step + 1) * sizeof *vs);

			if (!ts || !vs) {
				aqtg_free(ts);
				aqtg_free(vs);
				return aqtg_error(e, AQTG_ENOMEM, "out of memory");
			}
			for (size_t k = 0; k < n; k += step, m++) {
				ts[m] = t[k];
				vs[m] = v[k];
			}
			rc = aqtg_extract_osc(ts, vs, m, &o, &osc, e);
			aqtg_free(ts);
			aqtg_free(vs);
			if (rc < 0)
				return rc;
		} else {
			TRY(aqtg_extract_osc(t, v, n, &o, &osc, e));
		}
		if (sr->memo)
			*sr->memo = (osc_memo){ v, n, from, to, osc, 1 };
fitted:
		switch (it->q) {
		case 0: *value = osc.peaks.period; break;
		case 1: *value = osc.peaks.t_half; break;
		case 2: *value = osc.peaks.t_double; break;
		case 3: *value = osc.peaks.zeta; break;
		case 5:
			/* ln2 / delta, negative (minus the cycles to double) when
			 * the oscillation grows: it fails any range of cycles to
			 * half amplitude instead of going unjudged. */
			*value = isfinite(osc.peaks.cycles_half) ? osc.peaks.cycles_half :
				 -osc.peaks.cycles_double;
			break;
		default:
			*value = isfinite(osc.peaks.cycles_half) ? osc.peaks.cycles_half :
				 osc.peaks.cycles_double;
		}
		snprintf(r->how, sizeof r->how, "%s of %s by its peaks (the fit gives period %.4g s, "
			 "damping %.3g)", aqtg_ev_quantities[EX_OSCILLATION][it->q], it->of, osc.fit.period, osc.fit.zeta);
		if (!isfinite(*value)) {
			aqtg_ev_set_why(r, "the %s of %s is not defined for this oscillation", aqtg_ev_quantities[EX_OSCILLATION][it->q],
				it->of);
			return 1;
		}
		return 0;
	}
	case EX_ENGINE: {
		aqtg_engine_resp er;
		size_t i0 = 0;

		if (!w && isnan(from)) {
			aqtg_ev_set_why(r, "an engine response needs with: the throttle signal%s%s", "", "");
			return 1;
		}
		/* With the throttle, from: is where its movement is looked for
		 * (aqtg-testplan(5)): taken as the movement itself, it made every
		 * time as much too long as the lever moved after it. */
		if (w && !isnan(from))
			while (i0 < n && t[i0] < from)
				i0++;
		TRY(aqtg_extract_engine(t + i0, w ? w + i0 : NULL, v + i0, n - i0, w ? NAN : from,
					1e-6, 2.0, &er, e));
		*value = it->q == 0 ? er.tt : er.ti;
		snprintf(r->how, sizeof r->how, "time from the throttle movement at %.4g s to %s of "
			 "the change of %s", er.t_event, it->q == 0 ? "90 %" : "10 %", it->of);
		return 0;
	}
	case EX_ROLL_RATE: {
		aqtg_roll_rate rr;

		TRY(aqtg_extract_roll_rate(t, v, w, n, from, to, w ? it->min_span : 0, &rr, e));
		*value = it->q == 0 ? rr.p_mean : rr.phi_slope;
		snprintf(r->how, sizeof r->how, "%s over %s %.3g-%.3g s%s",
			 it->q == 0 ? "mean roll rate" : "slope of the bank",
			 isnan(from) && isnan(to) && v ? "the quasi-steady part" : "the window",
			 rr.t0, rr.t1, "");
		if (w)
			snprintf(r->how + strlen(r->how), sizeof r->how - strlen(r->how),
				 ", through %.3g deg of bank", rr.phi_span * 180 / M_PI);
		return 0;
	}
	case EX_FIRST_PEAK: {
		aqtg_first_peak fp;

		TRY(aqtg_extract_first_peak(t, v, n, isnan(from) ? t[0] : from,
					    isnan(to) ? t[n - 1] : to, 0, &fp, e));
		*value = it->q == 0 ? fp.value : it->q == 1 ? fp.change :
			 fp.t_peak - (isnan(from) ? t[0] : from);
		snprintf(r->how, sizeof r->how, "the initial response of %s: its first turning "
			 "point after %.4g s, at %.4g s (the largest |%s| of the window is %.4g SI)",
			 it->of, isnan(from) ? t[0] : from, fp.t_peak, it->of,
			 fabs(fp.v0) + fp.largest);
		return 0;
	}
	case EX_STALL: {
		aqtg_stall st;

		TRY(aqtg_extract_stall(t, v, w, n, isnan(from) ? t[0] : from,
				       isnan(to) ? t[n - 1] : to, &st, e));
		*value = it->q == 0 ? st.value : it->q == 1 ? st.with : st.t - (isnan(from) ? t[0] : from);
		snprintf(r->how, sizeof r->how, "the stall: the largest %s of the window, %.4g at %.4g s"
			 "%s%s, after which it falls by %.3g", it->of, st.value, st.t,
			 w ? ", read there: " : "", w ? it->with : "", st.drop);
		return 0;
	}
	case EX_BANK_CHANGE: {
		aqtg_bank_change bc;

		TRY(aqtg_extract_bank_change(t, v, n, isnan(from) ? t[0] : from, it->dt, &bc, e));
		*value = bc.change;
		snprintf(r->how, sizeof r->how, "change of %s in %.3g s after %.3g s (trend %s)",
			 it->of, it->dt, isnan(from) ? t[0] : from,
			 bc.trend > 0 ? "divergent" : bc.trend < 0 ? "convergent" : "none");
		return 0;
	}
	case EX_SNAPSHOT: {
		aqtg_snapshot s;

		/* a table of snapshot points without times: all its rows */
		TRY(aqtg_extract_snapshot(t, v, n, !t || isnan(from) ? (t ? t[0] : NAN) : from,
					  !t || isnan(to) ? (t ? t[n - 1] : NAN) : to, &s, e));
		*value = it->q == 0 ? s.mean : it->q == 1 ? s.min : it->q == 2 ? s.max :
			 it->q == 3 ? fmax(fabs(s.min), fabs(s.max)) : s.std;
		if (!t)
			snprintf(r->how, sizeof r->how, "%s of %s over the %zu snapshot point%s",
				 aqtg_ev_quantities[EX_SNAPSHOT][it->q], it->of, n, n == 1 ? "" : "s");
		else
			snprintf(r->how, sizeof r->how, "%s of %s over %.4g-%.4g s",
				 aqtg_ev_quantities[EX_SNAPSHOT][it->q], it->of,
				 isnan(from) ? t[0] : from, isnan(to) ? t[n - 1] : to);
		return 0;
	}
	case EX_RATE: {
		aqtg_rate rt;
		double t0 = isnan(from) ? t[0] : from, t1 = isnan(to) ? t[n - 1] : to;

		TRY(aqtg_extract_rate(t, v, n, t0, t1, &rt, e));
		*value = it->q == 0 ? rt.mean_rate : rt.slope;
		snprintf(r->how, sizeof r->how, "%s of %s over %.4g-%.4g s", aqtg_ev_quantities[EX_RATE][it->q], it->of,
			 t0, t1);
		return 0;
	}
	case EX_AT_EVENT:
		for (size_t k = 0; sr->rec && k < aqtg_rec_nevents(sr->rec); k++)
			if (!strcmp(aqtg_rec_event_name(sr->rec, k), it->event)) {
				double te = aqtg_rec_event_time(sr->rec, k);

				*value = aqtg_extract_interp(t, v, n, te);
				snprintf(r->how, sizeof r->how, "%s at the event %s (%.4g s)", it->of,
					 it->event, te);
				return 0;
			}
		aqtg_ev_set_why(r, "the event '%s' did not happen, so %s at it is not known", it->event,
			it->of);
		return 1;
	case EX_BAND:
		return aqtg_error(e, AQTG_EINTERNAL, "a band is judged by band()");
	case EX_GRADIENT: {
		double x[MAX_WINDOWS], y[MAX_WINDOWS];
		aqtg_gradient g;

		for (size_t k = 0; k < it->nwin; k++) {
			aqtg_snapshot sx, sy;

			TRY(aqtg_extract_snapshot(t, w, n, at(sr, it->win[k][0]), at(sr, it->win[k][1]),
						  &sx, e));
			TRY(aqtg_extract_snapshot(t, v, n, at(sr, it->win[k][0]), at(sr, it->win[k][1]),
						  &sy, e));
			x[k] = sx.mean;
			y[k] = sy.mean;
		}
		TRY(aqtg_extract_gradient(x, y, it->nwin, &g, e));
		*value = g.slope;
		snprintf(r->how, sizeof r->how, "slope of %s against %s over %zu snapshots (r = %.3g)",
			 it->of, it->with, it->nwin, g.r);
		return 0;
	}
	}
	return aqtg_error(e, AQTG_EINTERNAL, "unknown extractor");
}

/* The unit written after the number of a tolerance ("698 ft/min"), if any,
 * so that results are shown in the units of the plan. */
void aqtg_ev_display_unit(const aqtg_ynode *n, aqtg_quantity q, aqtg_eval_result *r)
{
	const char *s;
	char why[128];
	double scale, offset;

	if (!n || r->display_unit[0])
		return;
	if (n->type == AQTG_Y_SEQ && n->n)
		n = n->items[n->n - 1];
	if (n->type == AQTG_Y_MAP) {
		const aqtg_ynode *u = aqtg_y_find(n, "unit");

		if (u && u->type == AQTG_Y_SCALAR &&
		    aqtg_units_factor(u->str, q, &scale, &offset, why, sizeof why) == 0) {
			snprintf(r->display_unit, sizeof r->display_unit, "%s", u->str);
			r->display_scale = scale;
			r->display_offset = offset;
		}
		return;
	}
	if (n->type != AQTG_Y_SCALAR)
		return;
	for (s = n->str; *s && (strchr("+-.eE0123456789", *s)); s++)
		;
	while (*s == ' ')
		s++;
	if (*s && q != AQTG_Q_COUNT && aqtg_units_factor(s, q, &scale, &offset, why, sizeof why) == 0) {
		snprintf(r->display_unit, sizeof r->display_unit, "%s", s);
		r->display_scale = scale;
		r->display_offset = offset;
	}
}

int aqtg_ev_number(const aqtg_ynode *n, aqtg_quantity q, double *out, aqtg_err *e)
{
	return aqtg_y_number(n, q == AQTG_Q_COUNT ? AQTG_Q_DIMENSIONLESS : q, AQTG_Y_ANY, out, e);
}

/* The tolerance of it for a value of quantity q, in SI (ref NAN where the
 * reference is a range, a trend or the data's value), and the unit the plan
 * wrote it in on shown.  Once the plan is bound (aqtg_evals_bind) it is the
 * bound one, read from YAML then and not again. */
int aqtg_ev_tolerance(const item *it, aqtg_quantity q, aqtg_tol *tol, double *ref,
		      aqtg_eval_result *shown, aqtg_err *e)
{
	int rc;

	memset(tol, 0, sizeof *tol);
	*ref = NAN;
	if (it->bound.done && it->bound.q == q) {
		*tol = it->bound.tol;
		*ref = it->bound.ref;
		if (!shown->display_unit[0] && it->bound.unit[0]) {
			snprintf(shown->display_unit, sizeof shown->display_unit, "%s", it->bound.unit);
			shown->display_scale = it->bound.scale;
			shown->display_offset = it->bound.offset;
		}
		return 0;
	}
	aqtg_ev_display_unit(it->reference, q, shown);
	aqtg_ev_display_unit(it->range, q, shown);
	aqtg_ev_display_unit(it->at_least, q, shown);
	aqtg_ev_display_unit(it->at_most, q, shown);
	aqtg_ev_display_unit(it->abs, q, shown);
	if (it->range && it->ex != EX_BAND) {
		double *b;
		size_t len;

		TRY(aqtg_y_number_list(it->range, q == AQTG_Q_COUNT ? AQTG_Q_DIMENSIONLESS : q,
				       AQTG_Y_ANY, 1, &b, &len, e));
		tol->kind = AQTG_TOL_RANGE;
		tol->lo = b[0];
		tol->hi = b[len - 1];
		aqtg_free(b);
		if (len != 2)
			return aqtg_y_error(e, it->range, "expected [low, high]");
		return 0;
	}
	if ((it->at_least || it->at_most) && it->ex != EX_BAND) {
		tol->kind = AQTG_TOL_RANGE;
		tol->lo = -INFINITY;
		tol->hi = INFINITY;
		if (it->at_least)
			TRY(aqtg_ev_number(it->at_least, q, &tol->lo, e));
		if (it->at_most)
			TRY(aqtg_ev_number(it->at_most, q, &tol->hi, e));
		return 0;
	}
	if (it->trend && it->ex != EX_BAND) {
		tol->kind = AQTG_TOL_TREND;
		tol->sign = it->trend;
		return 0;
	}
	if (!it->csv && it->reference)
		TRY(aqtg_ev_number(it->reference, q, ref, e));
	if (it->abs)
		TRY(aqtg_ev_number(it->abs, q, &tol->abs, e));
	if (it->pct)
		TRY(aqtg_y_number(it->pct, AQTG_Q_DIMENSIONLESS, AQTG_Y_NONNEG, &tol->pct, e));
	tol->kind = it->abs && it->pct ? AQTG_TOL_EITHER : it->abs ? AQTG_TOL_ABS : AQTG_TOL_PCT;
	return 0;
}

/* value against the tolerance of it; with data, about the data's value
 * (r->data_value, already SI and of the same magnitude rule). */
static int judge(const item *it, double value, aqtg_quantity q, aqtg_eval_result *r,
		 aqtg_err *e)
{
	aqtg_tol tol;
	aqtg_tol_result tr;
	double ref;
	int rc;

	if (it->magnitude)
		value = fabs(value);
	r->value = value;
	snprintf(r->unit, sizeof r->unit, "%s", q == AQTG_Q_COUNT ? "" : aqtg_quantity_si(q));
	if (it->not_traced) {
		aqtg_ev_set_why(r, "reference not traced: %.480s%s", it->not_traced, "");
		return 0;
	}
	/* a reported quantity's "tolerance" is its reference alone (NaN
	 * without one), bound with the others' */
	TRY(aqtg_ev_tolerance(it, q, &tol, &ref, r, e));
	if (it->reported) {
		size_t len = strlen(r->how);

		r->reference = ref;
		r->lo = r->hi = r->margin = NAN;
		/* how it was found and why it is not judged, both kept */
		snprintf(r->how + len, sizeof r->how - len, "%sreported, not judged: %s",
			 len ? "; " : "", it->reported);
		aqtg_ev_set_why(r, "reported, not judged: %.480s%s", it->reported, "");
		r->verdict = AQTG_REPORTED;   /* after the why, which says NOT EVALUATED */
		return 0;
	}
	if (it->csv && tol.kind != AQTG_TOL_RANGE && tol.kind != AQTG_TOL_TREND)
		ref = r->data_value;
	TRY(aqtg_tol_eval(&tol, value, ref, &tr, e));
	r->verdict = tr.verdict;
	r->reference = tr.ref;
	r->margin = tr.margin;
	if (tol.kind == AQTG_TOL_RANGE) {
		r->lo = tol.lo;
		r->hi = tol.hi;
	} else if (tol.kind == AQTG_TOL_TREND) {
		r->lo = tol.sign > 0 ? 0 : -INFINITY;
		r->hi = tol.sign > 0 ? INFINITY : 0;
	} else {
		r->lo = ref - tr.allowed;
		r->hi = ref + tr.allowed;
	}
	return 0;
}

void aqtg_eval_results_release(aqtg_eval_result *r, size_t n)
{
	for (size_t i = 0; r && i < n; i++) {
		aqtg_free(r[i].band);
		r[i].band = NULL;
		r[i].nband = 0;
	}
}

/* The quantity of item it from the linear model's mode, beside the time
 * history's (QTG.md: report both). */
static void linear_value(const item *it, const aqtg_modes *modes, aqtg_eval_result *r)
{
	const aqtg_mode *md = modes ? aqtg_modes_find(modes, (aqtg_mode_kind)it->mode) : NULL;
	double v = NAN;
	size_t len = strlen(r->how);

	if (!it->mode)
		return;
	if (!md) {
		snprintf(r->how + len, sizeof r->how - len, "; the linear model has no %s",
			 aqtg_mode_kind_name((aqtg_mode_kind)it->mode));
		return;
	}
	if (it->ex == EX_OSCILLATION)
		v = it->q == 0 ? md->period : it->q == 1 ? md->t_half : it->q == 2 ? md->t_double :
		    it->q == 3 ? md->zeta : it->q == 5 ? (isfinite(md->cycles_half) ? md->cycles_half : -md->cycles_double) :
		    isfinite(md->cycles_half) ? md->cycles_half : md->cycles_double;
	r->linear = v;
	snprintf(r->how + len, sizeof r->how - len, "; the linear model at the trim: %s period "
		 "%.4g s, damping %.3g, %s %.4g s", aqtg_mode_kind_name(md->kind), md->period,
		 md->zeta, isfinite(md->t_half) ? "time to half" : "time to double",
		 isfinite(md->t_half) ? md->t_half : md->t_double);
}

/* Where the plan wrote no unit, the pilot's (io/display.h): an engine speed
 * in rpm, a rate of h in ft/min, by the signal as well as the SI unit. */
static void pilot_unit(aqtg_eval_result *r)
{
	aqtg_display d = aqtg_display_for(r->unit, r->of);

	snprintf(r->display_unit, sizeof r->display_unit, "%s", d.unit);
	r->display_scale = d.scale;
	r->display_offset = d.offset;
}

/* The recording as the extractors see it. */
static int rec_series(const item *it, const aqtg_rec *rec, series *sr, aqtg_eval_result *r)
{
	int si = aqtg_rec_find(rec, it->of), wi = it->with[0] ? aqtg_rec_find(rec, it->with) : -1;

	memset(sr, 0, sizeof *sr);
	sr->t = aqtg_rec_time(rec);
	sr->n = aqtg_rec_length(rec);
	sr->rec = rec;
	if (si < 0) {
		aqtg_ev_set_why(r, "no signal '%s' in the recording%s", it->of, "");
		return 1;
	}
	if (it->with[0] && wi < 0) {
		aqtg_ev_set_why(r, "no signal '%s' in the recording%s", it->with, "");
		return 1;
	}
	sr->v = aqtg_rec_values(rec, (size_t)si);
	sr->qs = aqtg_quantity_from_si(aqtg_rec_units(rec, (size_t)si));
	if (wi >= 0) {
		sr->w = aqtg_rec_values(rec, (size_t)wi);
		sr->qw = aqtg_quantity_from_si(aqtg_rec_units(rec, (size_t)wi));
	}
	return 0;
}

/* One column of the data in SI as quantity q, into a new array. */
static int data_column(const item *it, const char *name, aqtg_quantity q, double **out,
		       aqtg_err *e)
{
	size_t nr = aqtg_csv_rows(it->csv);
	int rc;

	if (!(*out = aqtg_malloc((nr ? nr : 1) * sizeof **out)))
		return aqtg_error(e, AQTG_ENOMEM, "out of memory");
	if ((rc = aqtg_csv_get(it->csv, name, q, *out, e)) < 0)
		return aqtg_error_wrap(e, "the data");
	return 0;
}

/* The same extractor on the validation data's columns, into r->data_value
 * (its how appended to r->how); the quantities of the signals are the
 * recording's (sr_model). */
static int data_value(const item *it, const series *sm, aqtg_quantity q, aqtg_eval_result *r,
		      aqtg_err *e)
{
	series sd = { 0 };
	double *cols[3] = { NULL, NULL, NULL }, v = NAN;
	aqtg_eval_result dr;
	aqtg_quantity dq = q;
	int rc = 0;

	memset(&dr, 0, sizeof dr);
	sd.n = aqtg_csv_rows(it->csv);
	sd.qs = sm->qs;
	sd.qw = sm->qw;
	sd.shift = it->data_event - it->aligned_at;
	if (it->data_time && (rc = data_column(it, it->data_time, AQTG_Q_TIME, &cols[0], e)) < 0)
		goto done;
	if (it->data_column && (rc = data_column(it, it->data_column, sm->qs, &cols[1], e)) < 0)
		goto done;
	if (it->data_with && (rc = data_column(it, it->data_with, sm->qw, &cols[2], e)) < 0)
		goto done;
	sd.t = cols[0];
	sd.v = cols[1];
	sd.w = cols[2];
	if ((rc = extract(it, &sd, &v, &dq, &dr, e)) != 0) {
		if (rc > 0)
			snprintf(r->why, sizeof r->why, "the data: %.480s", dr.why);
		else
			aqtg_error_wrap(e, "the data");
		goto done;
	}
	r->data_value = it->magnitude ? fabs(v) : v;
	snprintf(r->how + strlen(r->how), sizeof r->how - strlen(r->how), "; the data's %s, "
		 "by the same code: %.200s", it->data_column ? it->data_column : it->data_with,
		 dr.how);
done:
	for (int k = 0; k < 3; k++)
		aqtg_free(cols[k]);
	return rc;
}

/* A quantity other than a band: extracted from the recording and, with
 * data:, from the data by the same code, over the same window, which ends
 * where the data say their free response does. */
static int evaluate(const item *it0, const aqtg_rec *rec, osc_memo *memo, aqtg_eval_result *r,
		    aqtg_err *e)
{
	item it = *it0;
	double fe = it.csv ? aqtg_ev_free_end(&it) : NAN, value = NAN;
	aqtg_quantity q = AQTG_Q_DIMENSIONLESS;
	series sm;
	int rc;

	if (isfinite(fe))
		it.to = isnan(it.to) ? fe : fmin(it.to, fe);
	if ((rc = rec_series(&it, rec, &sm, r)) != 0)
		return rc;
	sm.memo = memo;
	if ((rc = extract(&it, &sm, &value, &q, r, e)) != 0)
		return rc;
	if (it.csv) {
		if ((rc = data_value(&it, &sm, q, r, e)) != 0) {
			if (rc > 0)
				r->verdict = AQTG_NOT_EVALUATED;
			return rc;
		}
		if (isfinite(fe))
			snprintf(r->how + strlen(r->how), sizeof r->how - strlen(r->how),
				 "; to %.4g s, where the data's free response ends (%s)", fe,
				 it.free_source);
	}
	return judge(&it, value, q, r, e);
}

/* extract: vmca: the speed the case's search found (an IAS, of: ias),
 * NOT EVALUATED with the search's words when it found none. */
static int vmca_value(const item *it, const aqtg_case_found *f, aqtg_eval_result *r,
		      aqtg_err *e)
{
	if (!f || !f->vmca_searched) {
		aqtg_ev_set_why(r, "the case made no Vmca search%s%s", "", "");
		return 1;
	}
	snprintf(r->how, sizeof r->how, "the lowest IAS that trims with the pedal short of its "
		 "stop and the bank within its limit: %.540s", f->vmca_how ? f->vmca_how : "");
	if (isnan(f->vmca)) {
		aqtg_ev_set_why(r, "no Vmca in the search's bracket: %.480s", f->vmca_how ?
				f->vmca_how : "", "");
		return 1;
	}
	return judge(it, f->vmca, AQTG_Q_SPEED, r, e);   /* of: ias, read_item's rule */
}

void aqtg_evals_run(const aqtg_evals *ev, const aqtg_rec *rec, const char *not_flown_reason,
		    const aqtg_modes *modes, aqtg_eval_result *out)
{
	aqtg_evals_run_found(ev, rec, not_flown_reason, modes, NULL, out);
}

void aqtg_evals_run_found(const aqtg_evals *ev, const aqtg_rec *rec,
			  const char *not_flown_reason, const aqtg_modes *modes,
			  const aqtg_case_found *found, aqtg_eval_result *out)
{
	osc_memo memo = { 0 };

	for (size_t i = 0; ev && i < ev->n; i++) {
		const item *it = &ev->items[i];
		aqtg_eval_result *r = &out[i];
		aqtg_err e;
		int rc;

		memset(r, 0, sizeof *r);
		r->name = it->name;
		r->source = it->source;
		r->override_why = it->override_why;
		r->of = it->of;
		r->display_scale = 1;
		r->linear = NAN;
		r->value = r->reference = r->margin = r->data_value = NAN;
		r->lo = -INFINITY;
		r->hi = INFINITY;
		aqtg_err_clear(&e);
		if (it->ex == EX_VMCA) {
			/* The search's speed, whether or not the flight after it flew. */
			rc = vmca_value(it, found, r, &e);
		} else if (!rec || !aqtg_rec_length(rec)) {
			aqtg_ev_set_why(r, "%s%s", not_flown_reason ? not_flown_reason : "the case was not flown",
				"");
			continue;
		} else if (it->ex == EX_BAND) {
			rc = aqtg_ev_band(it, rec, r, &e);
		} else {
			rc = evaluate(it, rec, &memo, r, &e);
		}
		if (rc == 0)
			linear_value(it, modes, r);
		if (rc == 0 && !r->display_unit[0])
			pilot_unit(r);
		if (rc > 0)
			continue;
		if (rc < 0) {
			r->verdict = AQTG_NOT_EVALUATED;
			snprintf(r->why, sizeof r->why, "%.500s", e.msg);
		}
	}
}

aqtg_verdict aqtg_evals_verdict(const aqtg_eval_result *r, size_t n, char *why, size_t len)
{
	size_t pass = 0, fail = 0, reported = 0;

	snprintf(why, len, "%s", n ? "" : "no tolerance or generic range for this test in the "
		 "plan: it needs validation data");
	for (size_t i = 0; i < n; i++) {
		if (r[i].verdict == AQTG_FAIL)
			fail++;
		else if (r[i].verdict == AQTG_PASS)
			pass++;
		else if (r[i].verdict == AQTG_REPORTED)
			reported++;
		else if (!why[0])
			snprintf(why, len, "%s: %s", r[i].name, r[i].why);
	}
	if (fail)
		return AQTG_FAIL;
	if (n > reported && pass == n - reported)
		return AQTG_PASS;
	if (n && reported == n)
		snprintf(why, len, "only reported quantities, none judged");
	return AQTG_NOT_EVALUATED;
}
