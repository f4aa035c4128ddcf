/* SPDX-FileCopyrightText: 2026 The aqtg developers
 * SPDX-License-Identifier: GPL-2.0-or-later */
/* The closed loop's binding: names to model variables, values to SI; its
 * creation and destruction. */
#include "fly/closedloop_impl.h"

/* ---- small helpers ---- */

static aqtg_quantity var_quantity(const aqtg_model *m, int kind, int i)
{
	return aqtg_quantity_from_si(aqtg_model_var(m, (aqtg_vkind)kind, (size_t)i)->units);
}

/* A state or output of the model (states first). */
static int find_signal(const aqtg_model *m, const char *name, int *kind, int *idx)
{
	if ((*idx = aqtg_model_find(m, AQTG_VX, name)) >= 0) {
		*kind = AQTG_VX;
		return 0;
	}
	if ((*idx = aqtg_model_find(m, AQTG_VY, name)) >= 0) {
		*kind = AQTG_VY;
		return 0;
	}
	return -1;
}

static int find_loop(const aqtg_closedloop *cl, const char *name)
{
	for (size_t k = 0; k < cl->nloops; k++)
		if (!strcmp(cl->loops[k].def->name, name))
			return (int)k;
	return -1;
}

/* ---- binding: loops ---- */

/* Marks the loop name and the loops it commands as used.  A target (not
 * is_loop) names a loop only as <loop>.reference. */
static int mark_used(const aqtg_controllers *c, int *used, const char *name, int is_loop,
		     const char *where, aqtg_err *e)
{
	char buf[256];
	size_t len = strlen(name);
	int k;

	snprintf(buf, sizeof buf, "%s", name);
	if (len > 10 && !strcmp(name + len - 10, ".reference"))
		buf[len - 10] = '\0';
	else if (!is_loop)
		return 0;   /* a pilot input */
	k = c ? aqtg_controllers_find(c, buf) : -1;
	if (k < 0)
		return aqtg_error(e, AQTG_EINPUT, "%s%sno loop named '%s' in the controllers",
				  where ? where : "", where ? ": " : "", buf);
	while (!used[k]) {
		used[k] = 1;
		if (!c->loops[k].target_is_loop)
			break;
		k = aqtg_controllers_find(c, c->loops[k].target);
	}
	return 0;
}

static int used_loops(const aqtg_controllers *c, const char *const *engaged, size_t nengaged,
		      const aqtg_case_inputs *ci, int *used, aqtg_err *e)
{
	int rc;

	for (size_t i = 0; i < nengaged; i++)
		TRY(mark_used(c, used, engaged[i], 1, NULL, e));
	for (size_t i = 0; ci && i < ci->ninputs; i++)
		TRY(mark_used(c, used, ci->inputs[i].target, 0, ci->inputs[i].where, e));
	for (size_t i = 0; ci && i < ci->nevents; i++) {
		const aqtg_event_def *d = &ci->events[i];

		for (size_t j = 0; j < d->nactions; j++) {
			const aqtg_action_def *a = &d->actions[j];

			if (a->kind == AQTG_ACT_ENGAGE || a->kind == AQTG_ACT_RELEASE)
				TRY(mark_used(c, used, a->target, 1, d->where, e));
			else if (a->target)
				TRY(mark_used(c, used, a->target, 0, d->where, e));
		}
	}
	return 0;
}

static const aqtg_gain_def *find_gains(const aqtg_gains *g, const char *name)
{
	for (size_t i = 0; g && i < g->nloops; i++)
		if (!strcmp(g->loops[i].loop, name))
			return &g->loops[i];
	return NULL;
}

/* The channels a name addresses: a model input, a group (throttle for
 * throttle_1, throttle_2, ...) or <loop>.reference.  *out is allocated. */
static int resolve_target(const aqtg_closedloop *cl, const char *name, const char *where,
			  int **out, size_t *n, aqtg_err *e)
{
	size_t len = strlen(name), cnt = 0;
	int k;

	*out = aqtg_calloc(cl->nu + 1, sizeof **out);
	if (!*out)
		return oom(e);
	if (len > 10 && !strcmp(name + len - 10, ".reference")) {
		char buf[256];

		snprintf(buf, sizeof buf, "%.*s", (int)(len - 10), name);
		if ((k = find_loop(cl, buf)) >= 0) {
			(*out)[0] = cl->loops[k].refchan;
			*n = 1;
			return 0;
		}
	} else if ((k = aqtg_model_find(cl->m, AQTG_VU, name)) >= 0) {
		(*out)[0] = k;
		*n = 1;
		return 0;
	} else {
		for (size_t i = 0; i < cl->nu; i++) {
			const char *vn = aqtg_model_var(cl->m, AQTG_VU, i)->name, *p = vn + len;

			if (strncmp(vn, name, len) || *p != '_' || !p[1] ||
			    strspn(p + 1, "0123456789") != strlen(p + 1))
				continue;
			(*out)[cnt++] = (int)i;
		}
		if (cnt) {
			*n = cnt;
			return 0;
		}
	}
	aqtg_free(*out);
	*out = NULL;
	return aqtg_error(e, AQTG_EINPUT, "%s: '%s' is no pilot input of the model (see aqtg "
			  "eval) and no bound loop's reference", where, name);
}

static int bind_limits(const aqtg_closedloop *cl, bloop *L, aqtg_quantity q, aqtg_err *e)
{
	char what[300];
	int rc;

	snprintf(what, sizeof what, "the limits of loop '%s'", L->def->name);
	L->pid.lo = -INFINITY;
	L->pid.hi = INFINITY;
	if (!L->def->lo.text)
		return 0;
	TRY(aqtg_qtext_value(&L->def->lo, q, what, &L->pid.lo, e));
	TRY(aqtg_qtext_value(&L->def->hi, q, what, &L->pid.hi, e));
	if (!(L->pid.lo < L->pid.hi))
		return aqtg_error(e, AQTG_EINPUT, "%s: expected [lower, upper] with lower below "
				  "upper, found [%s, %s]", L->def->lo.where, L->def->lo.text,
				  L->def->hi.text);
	return 0;
}

/* A loop with a schedule flies the gains of the trim's indicated airspeed
 * throughout the case, though the maneuver leaves that speed: one set of
 * gains per test, so that what the test records is the aircraft's response
 * and not that of a gain changing under it. */
static int bind_gains(const aqtg_closedloop *cl, const aqtg_gains *g, bloop *L,
		      aqtg_quantity eq, aqtg_quantity cq, aqtg_err *e)
{
	const aqtg_gain_def *gd = find_gains(g, L->def->name);
	int ias = aqtg_model_find(cl->m, AQTG_VY, "ias");
	char what[300];
	double es, cs, f, k[3];
	int rc;

	if (!gd)
		return aqtg_error(e, AQTG_EINPUT, "no gains for loop '%s' in the gains file%s%s",
				  L->def->name, g && g->aircraft ? " of aircraft " : "",
				  g && g->aircraft ? g->aircraft : "");
	snprintf(what, sizeof what, "the error of loop '%s'", L->def->name);
	TRY(aqtg_qtext_unit(&gd->error_unit, eq, what, &es, e));
	snprintf(what, sizeof what, "the command of loop '%s'", L->def->name);
	TRY(aqtg_qtext_unit(&gd->command_unit, cq, what, &cs, e));
	f = cs / es;
	if (gd->nsched && ias < 0)
		return aqtg_error(e, AQTG_EINPUT, "loop '%s': its gains are scheduled over ias, "
				  "an output this aircraft's model does not have", L->def->name);
	aqtg_gain_def_at(gd, ias >= 0 ? cl->y0[ias] : NAN, k);
	L->pid.kp = k[0] * f;
	L->pid.ki = k[1] * f;
	L->pid.kd = k[2] * f;
	L->pid.tf = gd->filter_time > 0 ? gd->filter_time :
		    L->def->filter_time > 0 ? L->def->filter_time :
		    k[2] != 0 ? AQTG_PID_DEFAULT_FILTER : 0;
	L->pid.tt = L->def->tracking_time > 0 ? L->def->tracking_time :
		    L->pid.kp != 0 && L->pid.ki != 0 ? fabs(L->pid.kp / L->pid.ki) : 1;
	L->pid.anti_windup = L->def->anti_windup;
	L->pid.derivative_on = L->def->derivative_on;
	return 0;
}

static int bind_reference(const aqtg_closedloop *cl, bloop *L, aqtg_quantity q, aqtg_err *e)
{
	const aqtg_loop_def *d = L->def;
	char what[300];
	int rc;

	snprintf(what, sizeof what, "the reference of loop '%s' (%s)", d->name, d->measure);
	if (d->ref_kind == AQTG_REF_VALUE)
		return aqtg_qtext_value(&d->ref_value, q, what, &L->ref_value, e);
	if (d->ref_kind != AQTG_REF_SCHEDULE)
		return 0;
	L->sched_v = aqtg_calloc(d->nsched, sizeof *L->sched_v);
	if (!L->sched_v)
		return oom(e);
	for (size_t i = 0; i < d->nsched; i++) {
		TRY(aqtg_qtext_value(&d->sched_v[i], q, what, &L->sched_v[i], e));
		if (d->sched_increments)
			L->sched_v[i] += L->meas_trim;
	}
	return 0;
}

/* A loop's measure and reference. */
static int bind_loop(aqtg_closedloop *cl, bloop *L, aqtg_err *e)
{
	const aqtg_loop_def *d = L->def;

	if (find_signal(cl->m, d->measure, &L->meas_kind, &L->meas) < 0)
		return aqtg_error(e, AQTG_EINPUT, "loop '%s': the model has no state or output "
				  "named '%s' to measure", d->name, d->measure);
	L->meas_trim = L->meas_kind == AQTG_VX ? cl->x0[L->meas] : cl->y0[L->meas];
	L->ref_units = aqtg_model_var(cl->m, (aqtg_vkind)L->meas_kind, (size_t)L->meas)->units;
	return bind_reference(cl, L, var_quantity(cl->m, L->meas_kind, L->meas), e);
}

/* Creates the bound loops in the controllers' order, their channels and
 * their state names.  Inner loops are bound first (their measure gives the
 * outer loop's command quantity). */
static int bind_loops(aqtg_closedloop *cl, const aqtg_controllers *c, const aqtg_gains *g,
		      const int *used, aqtg_err *e)
{
	size_t k = 0;
	int rc;

	for (size_t i = 0; c && i < c->nloops; i++)
		k += used[i] != 0;
	cl->nloops = k;
	cl->loops = aqtg_calloc(k ? k : 1, sizeof *cl->loops);
	cl->order = aqtg_calloc(k ? k : 1, sizeof *cl->order);
	if (!cl->loops || !cl->order)
		return oom(e);
	k = 0;
	for (size_t i = 0; c && i < c->nloops; i++)
		if (used[i])
			cl->loops[k++].def = &c->loops[i];
	for (k = 0; k < cl->nloops; k++) {
		bloop *L = &cl->loops[k];

		L->target_loop = L->def->target_is_loop ? find_loop(cl, L->def->target) : -1;
		L->refchan = (int)(cl->nu + k);
	}
	/* Levels, then the evaluation order (highest level first). */
	for (k = 0; k < cl->nloops; k++) {
		int j = cl->loops[k].target_loop;

		while (j >= 0) {
			cl->loops[k].level++;
			j = cl->loops[j].target_loop;
		}
	}
	{
		size_t pos = 0;

		for (int lev = (int)cl->nloops; lev >= 0; lev--)
			for (k = 0; k < cl->nloops; k++)
				if (cl->loops[k].level == lev)
					cl->order[pos++] = (int)k;
	}
	/* Measures first (all of them), then targets, limits and gains. */
	for (k = 0; k < cl->nloops; k++)
		TRY(bind_loop(cl, &cl->loops[k], e));
	for (k = 0; k < cl->nloops; k++) {
		bloop *L = &cl->loops[k];
		aqtg_quantity eq = var_quantity(cl->m, L->meas_kind, L->meas), cq;

		if (L->target_loop >= 0) {
			const bloop *T = &cl->loops[L->target_loop];

			L->targets = aqtg_calloc(1, sizeof *L->targets);
			if (!L->targets)
				return oom(e);
			L->targets[0] = T->refchan;
			L->ntargets = 1;
			L->cmd_units = T->ref_units;
			cq = var_quantity(cl->m, T->meas_kind, T->meas);
		} else {
			char where[300];

			snprintf(where, sizeof where, "loop '%s'", L->def->name);
			TRY(resolve_target(cl, L->def->target, where, &L->targets, &L->ntargets, e));
			L->cmd_units = aqtg_model_var(cl->m, AQTG_VU, (size_t)L->targets[0])->units;
			cq = aqtg_quantity_from_si(L->cmd_units);
		}
		TRY(bind_limits(cl, L, cq, e));
		TRY(bind_gains(cl, g, L, eq, cq, e));
		if (L->def->wrap && eq != AQTG_Q_ANGLE)
			return aqtg_error(e, AQTG_EINPUT, "loop '%s': wrap: is for an angle, and "
					  "'%s' is in %s", L->def->name, L->def->measure, L->ref_units);
	}
	return 0;
}

/* ---- binding: channels, inputs, events ---- */

static int bind_channels(aqtg_closedloop *cl, aqtg_err *e)
{
	cl->nchan = cl->nu + cl->nloops;
	cl->chans = aqtg_calloc(cl->nchan, sizeof *cl->chans);
	if (!cl->chans)
		return oom(e);
	for (size_t i = 0; i < cl->nu; i++) {
		const aqtg_var_info *vi = aqtg_model_var(cl->m, AQTG_VU, i);

		cl->chans[i] = (chan){ (int)i, -1, cl->u0[i], aqtg_quantity_from_si(vi->units),
				       vi->name, vi->units };
	}
	for (size_t k = 0; k < cl->nloops; k++) {
		bloop *L = &cl->loops[k];

		cl->chans[cl->nu + k] = (chan){ -1, (int)k, L->meas_trim,
						var_quantity(cl->m, L->meas_kind, L->meas),
						L->def->name, L->ref_units };
	}
	return 0;
}

static int new_item(aqtg_closedloop *cl, int ch, int kind, aqtg_err *e)
{
	if (cl->nitems == cl->capitems) {
		size_t cap = cl->capitems ? 2 * cl->capitems : 16;
		item *p = aqtg_realloc(cl->items, cap * sizeof *p);

		if (!p)
			return oom(e);
		cl->items = p;
		cl->capitems = cap;
	}
	cl->items[cl->nitems] = (item){ ch, { kind, 0, 0, INFINITY }, -1, 0, 0, -1, 0, 0, 0, 0, 0 };
	return (int)cl->nitems++;
}

/* A set value: a number of the channel's quantity, a flap detent, UP/DOWN. */
static int set_value(const aqtg_closedloop *cl, const chan *c, const aqtg_qtext *q,
		     double *out, aqtg_err *e)
{
	const aqtg_aircraft *ac = aqtg_model_aircraft(cl->m);
	char what[300];

	if (c->input >= 0 && !strcmp(c->name, "flap_lever") &&
	    aqtg_aircraft_detent(ac, q->text, out) == 0)
		return 0;
	if (c->input >= 0 && !strcmp(c->name, "gear_lever")) {
		if (!strcmp(q->text, "UP") || !strcmp(q->text, "up")) {
			*out = 0;
			return 0;
		}
		if (!strcmp(q->text, "DOWN") || !strcmp(q->text, "down") || !strcmp(q->text, "DN")) {
			*out = 1;
			return 0;
		}
	}
	snprintf(what, sizeof what, "%s (%s)", c->name, c->units);
	return aqtg_qtext_value(q, c->q, what, out, e);
}

/* An input on a pilot control stays inside the control's travel: a set
 * value inside it, a step, pulse, doublet or finite ramp no larger than the
 * whole travel.  Past it the model clamps, and the record would show a
 * control where none can be. */
static int within_travel(const aqtg_closedloop *cl, const chan *c, const aqtg_input_def *d,
			 const aqtg_shape *s, aqtg_err *e)
{
	const aqtg_var_info *v = aqtg_model_var(cl->m, AQTG_VU, (size_t)c->input);
	double span = v->hi - v->lo, size = fabs(s->amount), tol = 1e-9 * (span > 0 ? span : 1);
	const char *how = "a step of", *unit = strcmp(v->units, "1") ? v->units : "";

	if (!isfinite(span))
		return 0;
	if (s->kind == AQTG_INPUT_SET) {
		if (s->amount >= v->lo - tol && s->amount <= v->hi + tol)
			return 0;
		return aqtg_error(e, AQTG_EINPUT, "%s: set %s is outside the travel of %s, %g to "
				  "%g%s%s", d->where, d->amount.text, c->name, v->lo, v->hi,
				  unit[0] ? " " : "", unit);
	}
	if (s->kind == AQTG_INPUT_RAMP) {
		if (!isfinite(s->duration) || size * s->duration <= span + tol)
			return 0;
		return aqtg_error(e, AQTG_EINPUT, "%s: a ramp of %s per s for %g s moves %s by %g, "
				  "more than its whole travel, %g to %g%s%s", d->where,
				  d->amount.text, s->duration, c->name, size * s->duration, v->lo,
				  v->hi, unit[0] ? " " : "", unit);
	} else if (s->kind == AQTG_INPUT_NEUTRALISE || s->kind == AQTG_INPUT_HOLD)
		return 0;
	else if (s->kind == AQTG_INPUT_PULSE)
		how = "a pulse of";
	else if (s->kind == AQTG_INPUT_DOUBLET)
		how = "a doublet of";
	if (size <= span + tol)
		return 0;
	return aqtg_error(e, AQTG_EINPUT, "%s: %s %s is larger than the whole travel of %s, "
			  "%g to %g%s%s", d->where, how, d->amount.text, c->name, v->lo, v->hi,
			  unit[0] ? " " : "", unit);
}

static int bind_input(aqtg_closedloop *cl, const aqtg_case_inputs *ci, size_t i, aqtg_err *e)
{
	const aqtg_input_def *d = &ci->inputs[i];
	int *chs = NULL, rc = 0;
	size_t n = 0;

	TRY(resolve_target(cl, d->target, d->where, &chs, &n, e));
	for (size_t j = 0; j < n && rc >= 0; j++) {
		const chan *c = &cl->chans[chs[j]];
		int k = new_item(cl, chs[j], d->shape, e);
		item *it;
		char what[300];

		if ((rc = k) < 0)
			break;
		it = &cl->items[k];
		it->shape.width = d->width;
		it->shape.duration = d->duration;
		it->at = d->at;
		it->delay = d->delay;
		for (size_t ev = 0; d->on && ev < ci->nevents; ev++)
			if (!strcmp(ci->events[ev].name, d->on))
				it->event = (int)ev;
		snprintf(what, sizeof what, "%s (%s)", c->name, c->units);
		if (d->shape == AQTG_INPUT_SET)
			rc = set_value(cl, c, &d->amount, &it->shape.amount, e);
		else if (d->shape == AQTG_INPUT_RAMP) {
			aqtg_quantity rq = aqtg_rate_quantity(c->q);

			snprintf(what, sizeof what, "the rate of %s (%s per s)", c->name, c->units);
			rc = aqtg_qtext_value(&d->amount, rq, what, &it->shape.amount, e);
		} else if (d->shape != AQTG_INPUT_NEUTRALISE && d->shape != AQTG_INPUT_HOLD)
			rc = aqtg_qtext_value(&d->amount, c->q, what, &it->shape.amount, e);
		if (rc >= 0 && c->input >= 0)
			rc = within_travel(cl, c, d, &it->shape, e);
	}
	aqtg_free(chs);
	return rc < 0 ? rc : 0;
}

static int bind_action(aqtg_closedloop *cl, const aqtg_event_def *d, const aqtg_action_def *a,
		       baction *b, int ev, aqtg_err *e)
{
	int *chs = NULL, rc = 0;
	size_t n = 0;

	b->kind = a->kind;
	b->loop = -1;
	if (a->kind == AQTG_ACT_END)
		return 0;
	if (a->kind == AQTG_ACT_ENGAGE || a->kind == AQTG_ACT_RELEASE) {
		if ((b->loop = find_loop(cl, a->target)) < 0)
			return aqtg_error(e, AQTG_EINPUT, "%s: no loop named '%s'", d->where, a->target);
		if (a->kind == AQTG_ACT_ENGAGE)
			return 0;
		n = cl->loops[b->loop].ntargets;
		chs = aqtg_calloc(n, sizeof *chs);
		if (!chs)
			return oom(e);
		memcpy(chs, cl->loops[b->loop].targets, n * sizeof *chs);
	} else {
		TRY(resolve_target(cl, a->target, d->where, &chs, &n, e));
	}
	b->items = aqtg_calloc(n ? n : 1, sizeof *b->items);
	if (!b->items)
		rc = oom(e);
	for (size_t j = 0; j < n && rc >= 0; j++) {
		int k = new_item(cl, chs[j], a->kind == AQTG_ACT_NEUTRALISE ? AQTG_INPUT_NEUTRALISE
				 : AQTG_INPUT_HOLD, e);

		if ((rc = k) >= 0) {
			cl->items[k].event = -2 - ev;   /* started by the action, not by on: */
			b->items[b->nitems++] = k;
		}
	}
	aqtg_free(chs);
	return rc < 0 ? rc : 0;
}

static int bind_event(aqtg_closedloop *cl, const aqtg_case_inputs *ci, size_t i, aqtg_err *e)
{
	const aqtg_event_def *d = &ci->events[i];
	bevent *b = &cl->events[i];
	int rc;

	b->def = d;
	b->after_event = -1;
	b->sig = -1;
	if (d->after_event)
		for (size_t j = 0; j < ci->nevents; j++)
			if (!strcmp(ci->events[j].name, d->after_event))
				b->after_event = (int)j;
	if (d->cond != AQTG_COND_TIME && d->cond != AQTG_COND_DELAY) {
		if (find_signal(cl->m, d->signal, &b->sig_kind, &b->sig) < 0)
			return aqtg_error(e, AQTG_EINPUT, "%s: when: the model has no state or output "
					  "named '%s'", d->where, d->signal);
		if (d->cond != AQTG_COND_ON) {
			char what[300];

			snprintf(what, sizeof what, "'%s' (%s)", d->signal,
				 aqtg_model_var(cl->m, (aqtg_vkind)b->sig_kind, (size_t)b->sig)->units);
			TRY(aqtg_qtext_value(&d->value, var_quantity(cl->m, b->sig_kind, b->sig),
					     what, &b->value, e));
			if (d->change < 0)
				b->value = -b->value;
		}
	}
	b->acts = aqtg_calloc(d->nactions ? d->nactions : 1, sizeof *b->acts);
	if (!b->acts)
		return oom(e);
	for (size_t j = 0; j < d->nactions; j++) {
		b->nacts = j + 1;
		TRY(bind_action(cl, d, &d->actions[j], &b->acts[j], (int)i, e));
	}
	return 0;
}

/* Event functions: the case's events, then a timer per input on an event. */
static int bind_functions(aqtg_closedloop *cl, aqtg_err *e)
{
	int nf = (int)cl->nevents;

	for (size_t i = 0; i < cl->nitems; i++)
		if (cl->items[i].event >= 0)
			cl->items[i].timer = nf++;
	cl->nfun = nf;
	cl->dir = aqtg_calloc((size_t)nf + 1, sizeof *cl->dir);
	cl->fun_item = aqtg_calloc((size_t)nf + 1, sizeof *cl->fun_item);
	if (!cl->dir || !cl->fun_item)
		return oom(e);
	for (size_t i = 0; i < cl->nevents; i++) {
		int c = cl->events[i].def->cond;

		cl->fun_item[i] = -1;
		cl->dir[i] = c == AQTG_COND_BELOW ? -1 : 1;
	}
	for (size_t i = 0; i < cl->nitems; i++)
		if (cl->items[i].timer >= 0) {
			cl->fun_item[cl->items[i].timer] = (int)i;
			cl->dir[cl->items[i].timer] = 1;
		}
	return 0;
}

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return x < y ? -1 : x > y;
}

static int bind_breaks(aqtg_closedloop *cl, aqtg_err *e)
{
	size_t cap = 1, n = 0;

	for (size_t i = 0; i < cl->nitems; i++)
		cap += 3;
	for (size_t k = 0; k < cl->nloops; k++)
		cap += cl->loops[k].def->nsched;
	cap += 2 * cl->nevents;
	cl->breaks = aqtg_calloc(cap, sizeof *cl->breaks);
	if (!cl->breaks)
		return oom(e);
	for (size_t i = 0; i < cl->nitems; i++) {
		const item *it = &cl->items[i];

		if (it->event != -1)
			continue;
		for (int k = 0; k < aqtg_shape_nbreaks(&it->shape); k++)
			cl->breaks[n++] = it->at + aqtg_shape_break(&it->shape, k);
	}
	for (size_t k = 0; k < cl->nloops; k++)
		for (size_t j = 0; cl->loops[k].def->ref_kind == AQTG_REF_SCHEDULE &&
		     j < cl->loops[k].def->nsched; j++)
			cl->breaks[n++] = cl->loops[k].def->sched_t[j];
	for (size_t i = 0; i < cl->nevents; i++) {
		if (cl->events[i].def->cond == AQTG_COND_TIME)
			cl->breaks[n++] = cl->events[i].def->at;
		if (cl->events[i].def->after > 0)
			cl->breaks[n++] = cl->events[i].def->after;
	}
	qsort(cl->breaks, n, sizeof *cl->breaks, cmp_double);
	cl->nbreaks = 0;
	for (size_t i = 0; i < n; i++)
		if (cl->breaks[i] > TIME_TOL && isfinite(cl->breaks[i]) &&
		    (!cl->nbreaks || cl->breaks[i] > cl->breaks[cl->nbreaks - 1] + TIME_TOL))
			cl->breaks[cl->nbreaks++] = cl->breaks[i];
	return 0;
}

static int bind_states(aqtg_closedloop *cl, aqtg_err *e)
{
	cl->n = cl->nx + 2 * cl->nloops;
	cl->state_names = aqtg_calloc(cl->n, sizeof *cl->state_names);
	cl->state_units = aqtg_calloc(cl->n, sizeof *cl->state_units);
	if (!cl->state_names || !cl->state_units)
		return oom(e);
	for (size_t i = 0; i < cl->nx; i++) {
		cl->state_names[i] = aqtg_model_var(cl->m, AQTG_VX, i)->name;
		cl->state_units[i] = aqtg_model_var(cl->m, AQTG_VX, i)->units;
	}
	for (size_t k = 0; k < cl->nloops; k++) {
		bloop *L = &cl->loops[k];
		size_t len = strlen(L->def->name) + 10;

		L->ystate = cl->nx + 2 * k;
		L->name_i = aqtg_malloc(len);
		L->name_f = aqtg_malloc(len);
		if (!L->name_i || !L->name_f)
			return oom(e);
		snprintf(L->name_i, len, "%s.integral", L->def->name);
		snprintf(L->name_f, len, "%s.filter", L->def->name);
		cl->state_names[L->ystate] = L->name_i;
		cl->state_names[L->ystate + 1] = L->name_f;
		cl->state_units[L->ystate] = L->cmd_units;
		cl->state_units[L->ystate + 1] = L->ref_units;
	}
	return 0;
}

static int alloc_arrays(aqtg_closedloop *cl, const aqtg_trim_point *tp, aqtg_err *e)
{
	size_t nl = cl->nloops ? cl->nloops : 1;

	cl->x0 = aqtg_malloc(cl->nx * sizeof *cl->x0);
	cl->u0 = aqtg_malloc(cl->nu * sizeof *cl->u0);
	cl->y0 = aqtg_malloc(cl->ny * sizeof *cl->y0);
	cl->u = aqtg_malloc(cl->nu * sizeof *cl->u);
	cl->ym = aqtg_malloc(cl->ny * sizeof *cl->ym);
	if (!cl->x0 || !cl->u0 || !cl->y0 || !cl->u || !cl->ym)
		return oom(e);
	memcpy(cl->x0, tp->x, cl->nx * sizeof *cl->x0);
	memcpy(cl->u0, tp->u, cl->nu * sizeof *cl->u0);
	memcpy(cl->y0, tp->y, cl->ny * sizeof *cl->y0);
	(void)nl;
	return 0;
}

static int alloc_mode(aqtg_closedloop *cl, aqtg_err *e)
{
	size_t nl = cl->nloops ? cl->nloops : 1, nc = cl->nchan, ne = cl->nevents + 1;

	cl->engaged = aqtg_calloc(nl, sizeof *cl->engaged);
	cl->initial = aqtg_calloc(nl, sizeof *cl->initial);
	cl->active = aqtg_calloc(cl->nitems + 1, sizeof *cl->active);
	cl->fired_t = aqtg_calloc(ne, sizeof *cl->fired_t);
	cl->fired_name = aqtg_calloc(ne, sizeof *cl->fired_name);
	cl->v = aqtg_calloc(nc, sizeof *cl->v);
	cl->vsnap = aqtg_calloc(nc, sizeof *cl->vsnap);
	cl->ysnap = aqtg_calloc(cl->ny, sizeof *cl->ysnap);
	cl->cmd = aqtg_calloc(nl, sizeof *cl->cmd);
	cl->di = aqtg_calloc(nl, sizeof *cl->di);
	cl->df = aqtg_calloc(nl, sizeof *cl->df);
	cl->memo_y = aqtg_calloc(cl->n, sizeof *cl->memo_y);
	cl->memo_yd = aqtg_calloc(cl->n, sizeof *cl->memo_yd);
	cl->ys = aqtg_calloc(cl->ny, sizeof *cl->ys);
	if (!cl->memo_y || !cl->memo_yd || !cl->ys)
		return oom(e);
	if (!(cl->ws = aqtg_model_ws_create(cl->m, e)))
		return e->code;
	if (!cl->engaged || !cl->initial || !cl->active || !cl->fired_t || !cl->fired_name ||
	    !cl->v || !cl->vsnap || !cl->ysnap || !cl->cmd || !cl->di || !cl->df)
		return oom(e);
	return 0;
}

static int bind(aqtg_closedloop *cl, const aqtg_controllers *c, const aqtg_gains *g,
		const aqtg_trim_point *tp, const char *const *engaged, size_t nengaged,
		const aqtg_case_inputs *ci, aqtg_err *e)
{
	int *used = aqtg_calloc(c && c->nloops ? c->nloops : 1, sizeof *used), rc;

	if (!used)
		return oom(e);
	rc = used_loops(c, engaged, nengaged, ci, used, e);
	if (rc >= 0)
		rc = alloc_arrays(cl, tp, e);
	if (rc >= 0)
		rc = bind_loops(cl, c, g, used, e);
	aqtg_free(used);
	TRY(rc);
	TRY(bind_channels(cl, e));
	for (size_t i = 0; ci && i < ci->ninputs; i++)
		TRY(bind_input(cl, ci, i, e));
	cl->nevents = ci ? ci->nevents : 0;
	cl->events = aqtg_calloc(cl->nevents + 1, sizeof *cl->events);
	if (!cl->events)
		return oom(e);
	for (size_t i = 0; i < cl->nevents; i++)
		TRY(bind_event(cl, ci, i, e));
	TRY(bind_functions(cl, e));
	TRY(bind_breaks(cl, e));
	TRY(bind_states(cl, e));
	TRY(alloc_mode(cl, e));
	for (size_t i = 0; i < nengaged; i++)
		cl->initial[find_loop(cl, engaged[i])] = 1;
	/* Two loops on one control from the start: which one flies is unclear. */
	for (size_t a = 0; a < cl->nloops; a++)
		for (size_t b = a + 1; b < cl->nloops; b++)
			if (cl->initial[a] && cl->initial[b] &&
			    cl->loops[a].targets[0] == cl->loops[b].targets[0])
				return aqtg_error(e, AQTG_EINPUT, "loops '%s' and '%s' both command "
						  "'%s': engage one of them", cl->loops[a].def->name,
						  cl->loops[b].def->name,
						  cl->chans[cl->loops[a].targets[0]].name);
	return 0;
}

int aqtg_closedloop_create(const aqtg_model *m, const aqtg_controllers *c, const aqtg_gains *g,
			   const aqtg_trim_point *trim, const char *const *engaged,
			   size_t nengaged, const aqtg_case_inputs *ci, aqtg_closedloop **out,
			   aqtg_err *e)
{
	aqtg_closedloop *cl = aqtg_calloc(1, sizeof *cl);
	int rc;

	*out = NULL;
	if (!cl)
		return oom(e);
	cl->m = m;
	cl->nx = aqtg_model_size(m, AQTG_VX);
	cl->nu = aqtg_model_size(m, AQTG_VU);
	cl->ny = aqtg_model_size(m, AQTG_VY);
	aqtg_err_clear(&cl->err);
	if ((rc = bind(cl, c, g, trim, engaged, nengaged, ci, e)) < 0) {
		aqtg_closedloop_destroy(cl);
		return rc;
	}
	*out = cl;
	return 0;
}

void aqtg_closedloop_destroy(aqtg_closedloop *cl)
{
	if (!cl)
		return;
	for (size_t k = 0; cl->loops && k < cl->nloops; k++) {
		aqtg_free(cl->loops[k].targets);
		aqtg_free(cl->loops[k].sched_v);
		aqtg_free(cl->loops[k].name_i);
		aqtg_free(cl->loops[k].name_f);
	}
	for (size_t i = 0; cl->events && i < cl->nevents; i++) {
		for (size_t j = 0; j < cl->events[i].nacts; j++)
			aqtg_free(cl->events[i].acts[j].items);
		aqtg_free(cl->events[i].acts);
	}
	aqtg_free(cl->loops);
	aqtg_free(cl->order);
	aqtg_free(cl->events);
	aqtg_free(cl->items);
	aqtg_free(cl->chans);
	aqtg_free(cl->dir);
	aqtg_free(cl->fun_item);
	aqtg_free(cl->breaks);
	aqtg_free(cl->engaged);
	aqtg_free(cl->initial);
	aqtg_free(cl->active);
	aqtg_free(cl->fired_t);
	aqtg_free(cl->fired_name);
	aqtg_free(cl->v);
	aqtg_free(cl->vsnap);
	aqtg_free(cl->ysnap);
	aqtg_free(cl->memo_y);
	aqtg_free(cl->memo_yd);
	aqtg_free(cl->ys);
	aqtg_model_ws_destroy(cl->ws);
	aqtg_free(cl->u);
	aqtg_free(cl->ym);
	aqtg_free(cl->cmd);
	aqtg_free(cl->di);
	aqtg_free(cl->df);
	aqtg_free(cl->x0);
	aqtg_free(cl->u0);
	aqtg_free(cl->y0);
	aqtg_free(cl->state_names);
	aqtg_free(cl->state_units);
	aqtg_free(cl);
}

int aqtg_closedloop_check_gains(const aqtg_model *m, const aqtg_controllers *c,
				const aqtg_gains *g, const aqtg_trim_point *trim, aqtg_err *e)
{
	int rc;

	for (size_t i = 0; g && i < g->nloops; i++) {
		const aqtg_gain_def *gd = &g->loops[i];

		if (aqtg_controllers_find(c, gd->loop) < 0) {
			char list[512];
			size_t pos = 0;

			list[0] = '\0';
			for (size_t k = 0; c && k < c->nloops && pos < sizeof list; k++)
				pos += (size_t)snprintf(list + pos, sizeof list - pos, "%s%s",
							k ? ", " : "", c->loops[k].name);
			return aqtg_error(e, AQTG_EINPUT, "%s: gains for a loop '%s' that the "
					  "controllers do not define (they define: %s)", gd->where,
					  gd->loop, list);
		}
	}
	for (size_t i = 0; c && i < c->nloops; i++) {
		const aqtg_loop_def *l = &c->loops[i];
		const char *name = l->name;
		int has = 0;

		for (size_t k = 0; g && k < g->nloops && !has; k++)
			has = !strcmp(g->loops[k].loop, name);
		if (has) {
			aqtg_closedloop *cl = NULL;

			rc = aqtg_closedloop_create(m, c, g, trim, &name, 1, NULL, &cl, e);
			aqtg_closedloop_destroy(cl);
			if (rc < 0)
				return aqtg_y_msg_has_position(e->msg) ? rc :
				       aqtg_error_wrap(e, "%s", l->where);
		}
	}
	return 0;
}
