/* SPDX-FileCopyrightText: 2026 The aqtg developers
 * SPDX-License-Identifier: GPL-2.0-or-later */
/* The readers of a case's inputs and events, and the input shapes. */
#include "fly/inputs.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fly/fly_impl.h"
#include "util/mem.h"

#define TRY(x) do { if ((rc = (x)) < 0) return rc; } while (0)

/* Breaks this close to tau count as passed: CVODE returns a root at or
 * just after the crossing, a break exactly at it. */
#define PHASE_TOL 1e-9   /* s */

static const char *const shape_keys[] = {
	"step", "pulse", "doublet", "ramp", "set", "neutralise", "hold", NULL
};

/* ---- shapes ---- */

int aqtg_shape_nbreaks(const aqtg_shape *s)
{
	switch (s->kind) {
	case AQTG_INPUT_PULSE: return 2;
	case AQTG_INPUT_DOUBLET: return 3;
	case AQTG_INPUT_RAMP: return isfinite(s->duration) ? 2 : 1;
	default: return 1;
	}
}

double aqtg_shape_break(const aqtg_shape *s, int k)
{
	if (s->kind == AQTG_INPUT_RAMP)
		return k ? s->duration : 0;
	return k * s->width;
}

int aqtg_shape_phase(const aqtg_shape *s, double tau)
{
	int n = aqtg_shape_nbreaks(s), k = 0;

	while (k < n && aqtg_shape_break(s, k) <= tau + PHASE_TOL)
		k++;
	return k;
}

double aqtg_shape_value(const aqtg_shape *s, int phase, double tau)
{
	if (phase <= 0)
		return 0;
	switch (s->kind) {
	case AQTG_INPUT_STEP:
		return s->amount;
	case AQTG_INPUT_PULSE:
		return phase == 1 ? s->amount : 0;
	case AQTG_INPUT_DOUBLET:
		return phase == 1 ? s->amount : phase == 2 ? -s->amount : 0;
	case AQTG_INPUT_RAMP:
		return s->amount * (phase == 1 ? tau : s->duration);
	case AQTG_INPUT_SET:
		return s->amount;
	default:
		return 0;
	}
}

/* ---- inputs ---- */

static void where_of(const aqtg_ynode *n, char *buf, size_t len)
{
	char path[200];

	aqtg_y_path(n, path, sizeof path);
	snprintf(buf, len, "%s:%d:%d: %s", n->file, n->line, n->col, path);
}

static int read_start(const aqtg_ynode *n, double *at, char **on, double *delay, aqtg_err *e)
{
	const aqtg_ynode *a = aqtg_y_find(n, "at"), *o = aqtg_y_find(n, "on");
	double zero = 0;
	int rc;

	if (!!a == !!o)
		return aqtg_y_error(e, n, "expected exactly one of 'at' (a time) and 'on' (an "
				    "event), found %s", a ? "both" : "neither");
	if (a)
		TRY(aqtg_y_number(a, AQTG_Q_TIME, AQTG_Y_NONNEG, at, e));
	else
		TRY(aqtg_fly_strdup(o, on, e));
	if (a && aqtg_y_find(n, "delay"))
		return aqtg_y_error(e, aqtg_y_find(n, "delay"), "delay: goes with on: (an event)");
	return aqtg_y_get_number(n, "delay", AQTG_Q_TIME, AQTG_Y_NONNEG, &zero, delay, e);
}

static int read_input(const aqtg_ynode *n, aqtg_input_def *d, aqtg_err *e)
{
	static const char *const keys[] = {
		"input", "step", "pulse", "doublet", "ramp", "set", "neutralise", "hold",
		"at", "on", "delay", "width", "duration", NULL
	};
	const aqtg_ynode *v, *sv = NULL;
	double inf = INFINITY;
	int rc, flag;

	TRY(aqtg_y_expect(n, AQTG_Y_MAP, e));
	TRY(aqtg_y_check_keys(n, keys, e));
	where_of(n, d->where, sizeof d->where);
	TRY(aqtg_y_require(n, "input", &v, e));
	TRY(aqtg_fly_strdup(v, &d->target, e));
	for (int k = 0; shape_keys[k]; k++) {
		if (!(v = aqtg_y_find(n, shape_keys[k])))
			continue;
		if (sv)
			return aqtg_y_error(e, v, "one shape per input: '%s' and '%s' are both here",
					    shape_keys[d->shape], shape_keys[k]);
		sv = v;
		d->shape = k;
	}
	if (!sv)
		return aqtg_y_error(e, n, "expected a shape: one of step, pulse, doublet, ramp, "
				    "set, neutralise, hold");
	if (d->shape == AQTG_INPUT_NEUTRALISE || d->shape == AQTG_INPUT_HOLD) {
		TRY(aqtg_y_bool(sv, &flag, e));
		if (!flag)
			return aqtg_y_error(e, sv, "expected true (or leave the input out)");
	} else {
		TRY(aqtg_qtext_read(sv, d->shape == AQTG_INPUT_SET, &d->amount, e));
	}
	TRY(read_start(n, &d->at, &d->on, &d->delay, e));
	v = aqtg_y_find(n, "width");
	if ((d->shape == AQTG_INPUT_PULSE || d->shape == AQTG_INPUT_DOUBLET) != !!v)
		return aqtg_y_error(e, v ? v : n, v ? "width: is for a pulse or a doublet"
				    : "a %s needs its width: (a time, e.g. 2 s)", shape_keys[d->shape]);
	if (v)
		TRY(aqtg_y_number(v, AQTG_Q_TIME, AQTG_Y_POSITIVE, &d->width, e));
	v = aqtg_y_find(n, "duration");
	if (v && d->shape != AQTG_INPUT_RAMP)
		return aqtg_y_error(e, v, "duration: is for a ramp");
	return aqtg_y_get_number(n, "duration", AQTG_Q_TIME, AQTG_Y_POSITIVE, &inf,
				 &d->duration, e);
}

/* ---- events ---- */

static const char *skip_space(const char *s)
{
	while (isspace((unsigned char)*s))
		s++;
	return s;
}

/* A name of letters, digits, '_' and '.'; returns its end. */
static const char *scan_name(const char *s)
{
	while (isalnum((unsigned char)*s) || *s == '_' || *s == '.')
		s++;
	return s;
}

static int set_text(char **dst, const char *s, size_t len, aqtg_err *e)
{
	*dst = aqtg_strndup(s, len);
	return *dst ? 0 : aqtg_error(e, AQTG_ENOMEM, "out of memory");
}

/* "|phi| >= 25 deg", "ias <= 62 kt", "h gained 1000 ft", "stall_warning". */
static int parse_condition(const aqtg_ynode *n, aqtg_event_def *d, aqtg_err *e)
{
	const char *s, *p, *end;
	int rc;

	TRY(aqtg_y_string(n, &s, e));
	p = skip_space(s);
	if (*p == '|') {
		d->absval = 1;
		p = skip_space(p + 1);
	}
	end = scan_name(p);
	if (end == p || isdigit((unsigned char)*p))
		return aqtg_y_error(e, n, "expected a condition such as '|phi| >= 25 deg', "
				    "'h gained 1000 ft' or 'stall_warning', found '%.100s'", s);
	TRY(set_text(&d->signal, p, (size_t)(end - p), e));
	p = skip_space(end);
	if (d->absval) {
		if (*p != '|')
			return aqtg_y_error(e, n, "expected the closing '|' after '%s'", d->signal);
		p = skip_space(p + 1);
	}
	if (!*p) {
		if (d->absval)
			return aqtg_y_error(e, n, "expected a comparison after '|%s|'", d->signal);
		d->cond = AQTG_COND_ON;
		return 0;
	}
	if (!strncmp(p, ">=", 2) || !strncmp(p, "<=", 2)) {
		d->cond = *p == '>' ? AQTG_COND_ABOVE : AQTG_COND_BELOW;
		p += 2;
	} else if (*p == '>' || *p == '<') {
		d->cond = *p == '>' ? AQTG_COND_ABOVE : AQTG_COND_BELOW;
		p += 1;
	} else if (!strncmp(p, "gained", 6) || !strncmp(p, "lost", 4)) {
		d->change = *p == 'g' ? 1 : -1;
		d->cond = *p == 'g' ? AQTG_COND_ABOVE : AQTG_COND_BELOW;
		p += *p == 'g' ? 6 : 4;
		if (d->absval)
			return aqtg_y_error(e, n, "'gained' and 'lost' take a signal, not |%s|",
					    d->signal);
	} else {
		return aqtg_y_error(e, n, "expected >=, <=, >, <, gained or lost after '%s', "
				    "found '%.40s'", d->signal, p);
	}
	p = skip_space(p);
	d->value.text = aqtg_strdup(p);
	if (!d->value.text)
		return aqtg_error(e, AQTG_ENOMEM, "out of memory");
	where_of(n, d->value.where, sizeof d->value.where);
	{
		/* Checked now for some quantity, converted at binding. */
		char why[160];
		double v;
		int ok = 0;

		for (int k = 0; k < AQTG_Q_COUNT && !ok; k++)
			ok = aqtg_units_parse(p, (aqtg_quantity)k, &v, why, sizeof why) == 0;
		if (!ok || (d->change && v < 0))
			return aqtg_y_error(e, n, "expected a %snumber with its unit after the "
					    "comparison, found '%.100s'", d->change ? "positive " : "", p);
	}
	return 0;
}

static int parse_action(const aqtg_ynode *n, aqtg_action_def *a, aqtg_err *e)
{
	static const struct { const char *verb; int kind; } verbs[] = {
		{ "neutralise", AQTG_ACT_NEUTRALISE }, { "neutralize", AQTG_ACT_NEUTRALISE },
		{ "hold", AQTG_ACT_HOLD }, { "release", AQTG_ACT_RELEASE },
		{ "engage", AQTG_ACT_ENGAGE }, { "end", AQTG_ACT_END },
	};
	const char *s, *p, *end;
	int rc;

	TRY(aqtg_y_string(n, &s, e));
	p = skip_space(s);
	end = p;
	while (isalpha((unsigned char)*end))
		end++;
	for (size_t k = 0; k < sizeof verbs / sizeof verbs[0]; k++) {
		if (strlen(verbs[k].verb) != (size_t)(end - p) || strncmp(p, verbs[k].verb,
									     (size_t)(end - p)))
			continue;
		a->kind = verbs[k].kind;
		p = skip_space(end);
		end = scan_name(p);
		if (a->kind == AQTG_ACT_END) {
			if (*p)
				return aqtg_y_error(e, n, "'end' takes nothing after it");
			return 0;
		}
		if (end == p || *skip_space(end))
			return aqtg_y_error(e, n, "expected '%s <name>', found '%.100s'",
					    verbs[k].verb, s);
		return set_text(&a->target, p, (size_t)(end - p), e);
	}
	return aqtg_y_error(e, n, "expected an action: neutralise <control>, hold <control>, "
			    "release <loop>, engage <loop> or end, found '%.100s'", s);
}

static int read_actions(const aqtg_ynode *n, aqtg_event_def *d, aqtg_err *e)
{
	size_t cnt = n->type == AQTG_Y_SEQ ? n->n : 1;
	int rc;

	if (!cnt)
		return aqtg_y_error(e, n, "expected at least one action");
	d->actions = aqtg_calloc(cnt, sizeof *d->actions);
	if (!d->actions)
		return aqtg_error(e, AQTG_ENOMEM, "out of memory");
	for (size_t i = 0; i < cnt; i++) {
		d->nactions = i + 1;
		TRY(parse_action(n->type == AQTG_Y_SEQ ? n->items[i] : n, &d->actions[i], e));
	}
	return 0;
}

static int read_event(const aqtg_ynode *n, aqtg_event_def *d, aqtg_err *e)
{
	static const char *const keys[] = { "name", "when", "at", "after", "delay", "do", NULL };
	const aqtg_ynode *v, *w, *a;
	int rc;

	TRY(aqtg_y_expect(n, AQTG_Y_MAP, e));
	TRY(aqtg_y_check_keys(n, keys, e));
	where_of(n, d->where, sizeof d->where);
	TRY(aqtg_y_require(n, "name", &v, e));
	/* Names are words, so that after: and on: can tell them from times. */
	if (v->type != AQTG_Y_SCALAR || !(isalpha((unsigned char)v->str[0]) || v->str[0] == '_') ||
	    *scan_name(v->str))
		return aqtg_y_error(e, v, "an event's name is a word of letters, digits and '_' "
				    "starting with a letter (bank_25), found '%s'",
				    v->type == AQTG_Y_SCALAR ? v->str : "not text");
	TRY(aqtg_fly_strdup(v, &d->name, e));
	w = aqtg_y_find(n, "when");
	a = aqtg_y_find(n, "at");
	if ((v = aqtg_y_find(n, "delay"))) {
		/* A time after the event that arms it. */
		if (w || a || !aqtg_y_find(n, "after"))
			return aqtg_y_error(e, v, "delay: goes with after: <event>, without when: "
					    "or at:");
		d->cond = AQTG_COND_DELAY;
		TRY(aqtg_y_number(v, AQTG_Q_TIME, AQTG_Y_NONNEG, &d->delay, e));
	} else if (!!w == !!a) {
		return aqtg_y_error(e, n, "expected exactly one of 'when' (a condition), 'at' "
				    "(a time) and 'delay' (after an event), found %s",
				    w ? "both" : "neither");
	}
	if (d->cond == AQTG_COND_DELAY) {
		;
	} else if (a) {
		d->cond = AQTG_COND_TIME;
		TRY(aqtg_y_number(a, AQTG_Q_TIME, AQTG_Y_NONNEG, &d->at, e));
	} else {
		TRY(parse_condition(w, d, e));
	}
	if ((v = aqtg_y_find(n, "after"))) {
		if (a || (d->cond == AQTG_COND_DELAY && (isdigit((unsigned char)v->str[0]) ||
							  v->type != AQTG_Y_SCALAR)))
			return aqtg_y_error(e, v, "after: goes with when: (a condition)");
		/* A name (not a number or a time) is another event. */
		if (v->type == AQTG_Y_SCALAR && (isalpha((unsigned char)v->str[0]) ||
						 v->str[0] == '_') && !*scan_name(v->str))
			TRY(aqtg_fly_strdup(v, &d->after_event, e));
		else
			TRY(aqtg_y_number(v, AQTG_Q_TIME, AQTG_Y_NONNEG, &d->after, e));
	}
	if ((v = aqtg_y_find(n, "do")))
		TRY(read_actions(v, d, e));
	return 0;
}

/* ---- the whole ---- */

static int check_names(aqtg_case_inputs *ci, const aqtg_ynode *inputs,
		       const aqtg_ynode *events, aqtg_err *e)
{
	for (size_t i = 0; i < ci->nevents; i++) {
		const aqtg_event_def *d = &ci->events[i];
		int found = !d->after_event;

		for (size_t j = 0; j < ci->nevents; j++) {
			if (j < i && !strcmp(ci->events[j].name, d->name))
				return aqtg_y_error(e, events->items[i], "a second event named '%s'",
						    d->name);
			if (d->after_event && !strcmp(ci->events[j].name, d->after_event))
				found = j != i;
		}
		if (!found)
			return aqtg_y_error(e, aqtg_y_find(events->items[i], "after"),
					    "no other event named '%s'", d->after_event);
	}
	for (size_t i = 0; i < ci->ninputs; i++) {
		const char *on = ci->inputs[i].on;
		int found = !on;

		for (size_t j = 0; on && j < ci->nevents; j++)
			found |= !strcmp(ci->events[j].name, on);
		if (!found)
			return aqtg_y_error(e, aqtg_y_find(inputs->items[i], "on"),
					    "no event named '%s' in the case's events", on);
	}
	return 0;
}

static int read_all(aqtg_case_inputs *ci, const aqtg_ynode *inputs, const aqtg_ynode *events,
		    aqtg_err *e)
{
	int rc;

	if (inputs && !aqtg_y_is_null(inputs)) {
		TRY(aqtg_y_expect(inputs, AQTG_Y_SEQ, e));
		ci->inputs = aqtg_calloc(inputs->n ? inputs->n : 1, sizeof *ci->inputs);
		if (!ci->inputs)
			return aqtg_error(e, AQTG_ENOMEM, "out of memory");
		for (size_t i = 0; i < inputs->n; i++) {
			ci->ninputs = i + 1;
			TRY(read_input(inputs->items[i], &ci->inputs[i], e));
		}
	}
	if (events && !aqtg_y_is_null(events)) {
		TRY(aqtg_y_expect(events, AQTG_Y_SEQ, e));
		ci->events = aqtg_calloc(events->n ? events->n : 1, sizeof *ci->events);
		if (!ci->events)
			return aqtg_error(e, AQTG_ENOMEM, "out of memory");
		for (size_t i = 0; i < events->n; i++) {
			ci->nevents = i + 1;
			TRY(read_event(events->items[i], &ci->events[i], e));
		}
	}
	return check_names(ci, inputs, events, e);
}

int aqtg_case_inputs_create_empty(aqtg_case_inputs **out, aqtg_err *e)
{
	*out = aqtg_calloc(1, sizeof **out);
	return *out ? 0 : aqtg_error(e, AQTG_ENOMEM, "out of memory");
}

int aqtg_case_inputs_read(const aqtg_ynode *inputs, const aqtg_ynode *events,
			  aqtg_case_inputs **out, aqtg_err *e)
{
	aqtg_case_inputs *ci;
	int rc;

	TRY(aqtg_case_inputs_create_empty(&ci, e));
	if ((rc = read_all(ci, inputs, events, e)) < 0) {
		aqtg_case_inputs_destroy(ci);
		*out = NULL;
		return rc;
	}
	*out = ci;
	return 0;
}

void aqtg_case_inputs_destroy(aqtg_case_inputs *ci)
{
	if (!ci)
		return;
	for (size_t i = 0; i < ci->ninputs; i++) {
		aqtg_free(ci->inputs[i].target);
		aqtg_free(ci->inputs[i].on);
		aqtg_qtext_release(&ci->inputs[i].amount);
	}
	aqtg_free(ci->inputs);
	for (size_t i = 0; i < ci->nevents; i++) {
		aqtg_event_def *d = &ci->events[i];

		aqtg_free(d->name);
		aqtg_free(d->signal);
		aqtg_free(d->after_event);
		aqtg_qtext_release(&d->value);
		for (size_t j = 0; j < d->nactions; j++)
			aqtg_free(d->actions[j].target);
		aqtg_free(d->actions);
	}
	aqtg_free(ci->events);
	aqtg_free(ci);
}

size_t aqtg_case_inputs_ninputs(const aqtg_case_inputs *ci)
{
	return ci->ninputs;
}

size_t aqtg_case_inputs_nevents(const aqtg_case_inputs *ci)
{
	return ci->nevents;
}

const char *aqtg_case_inputs_event_name(const aqtg_case_inputs *ci, size_t i)
{
	return ci->events[i].name;
}

int aqtg_case_inputs_check_times(const aqtg_case_inputs *ci, double duration, aqtg_err *e)
{
	for (size_t i = 0; ci && i < ci->ninputs; i++) {
		const aqtg_input_def *d = &ci->inputs[i];

		if (!d->on && d->at >= duration)
			return aqtg_error(e, AQTG_EINPUT, "%s: at %g s, which is not before the "
					  "case's end at %g s (its duration)", d->where, d->at,
					  duration);
	}
	for (size_t i = 0; ci && i < ci->nevents; i++) {
		const aqtg_event_def *d = &ci->events[i];

		if (d->cond == AQTG_COND_TIME && d->at > duration)
			return aqtg_error(e, AQTG_EINPUT, "%s: at %g s, after the case's end at %g s "
					  "(its duration)", d->where, d->at, duration);
	}
	return 0;
}
