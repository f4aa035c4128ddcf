/* SPDX-FileCopyrightText: 2026 The aqtg developers
 * SPDX-License-Identifier: GPL-2.0-or-later */
/* Binding a plan to its aircraft without flying it: everything that aqtg
 * run would refuse case by case (a flap setting, a loop's measure, limits or
 * gains, an input's name, size or time) is refused here, when the plan is
 * loaded, so that a plan aqtg check accepts is one aqtg run flies. */
#include "qtg/planbind.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fly/closedloop.h"
#include "fly/fly.h"
#include "fly/inputs.h"
#include "util/mem.h"

#define TRY(x) do { if ((rc = (x)) < 0) return rc; } while (0)

struct aqtg_plan_binder {
	const aqtg_model *m;
	const aqtg_controllers *c;
	const aqtg_gains *g;
	aqtg_trim *t;
	double *x, *u, *y;        /* the model's default point, where loops are bound */
};

int aqtg_plan_binder_create(const aqtg_model *m, const aqtg_controllers *c,
			    const aqtg_gains *g, aqtg_plan_binder **out, aqtg_err *e)
{
	aqtg_plan_binder *b = aqtg_calloc(1, sizeof *b);
	int rc;

	*out = NULL;
	if (!b)
		return aqtg_error(e, AQTG_ENOMEM, "out of memory");
	b->m = m;
	b->c = c;
	b->g = g;
	b->x = aqtg_calloc(aqtg_model_size(m, AQTG_VX), sizeof *b->x);
	b->u = aqtg_calloc(aqtg_model_size(m, AQTG_VU), sizeof *b->u);
	b->y = aqtg_calloc(aqtg_model_size(m, AQTG_VY), sizeof *b->y);
	if (!b->x || !b->u || !b->y) {
		aqtg_plan_binder_destroy(b);
		return aqtg_error(e, AQTG_ENOMEM, "out of memory");
	}
	aqtg_model_default(m, b->x, b->u);
	if ((rc = aqtg_model_eval(m, b->x, b->u, NULL, b->y, e)) < 0 ||
	    (rc = aqtg_trim_create(m, &b->t, e)) < 0) {
		aqtg_plan_binder_destroy(b);
		return rc;
	}
	*out = b;
	return 0;
}

void aqtg_plan_binder_destroy(aqtg_plan_binder *b)
{
	if (!b)
		return;
	aqtg_trim_destroy(b->t);
	aqtg_free(b->x);
	aqtg_free(b->u);
	aqtg_free(b->y);
	aqtg_free(b);
}

static int bind(const aqtg_plan_binder *b, const char *const *loops, size_t nloops,
		const aqtg_case_inputs *ci, aqtg_closedloop **cl, aqtg_err *e)
{
	return aqtg_closedloop_create(b->m, b->c, b->g, &(aqtg_trim_point){ b->x, b->u, b->y },
				      loops, nloops, ci, cl, e);
}

/* The signals a flight of cl records, as fly.c names them: the model's
 * states, inputs and outputs, the loops' states (named as fly.c records
 * them), references and commands. */
typedef struct recorded {
	const aqtg_model *m;
	const aqtg_closedloop *cl;
	char name[128];
} recorded;

static const char *recorded_units(const char *name, void *user)
{
	recorded *r = user;
	const aqtg_closedloop *cl = r->cl;
	size_t nx = aqtg_model_size(r->m, AQTG_VX);
	int k;

	for (int kind = AQTG_VX; kind <= AQTG_VY; kind++)
		if ((k = aqtg_model_find(r->m, (aqtg_vkind)kind, name)) >= 0)
			return aqtg_model_var(r->m, (aqtg_vkind)kind, (size_t)k)->units;
	for (size_t i = nx; i < aqtg_closedloop_size(cl); i++) {
		aqtg_fly_signal_name(aqtg_closedloop_state_name(cl, i), r->name, sizeof r->name);
		if (!strcmp(r->name, name))
			return aqtg_closedloop_state_units(cl, i);
	}
	for (size_t l = 0; l < aqtg_closedloop_nloops(cl); l++) {
		const char *loop = aqtg_closedloop_loop_name(cl, l);
		size_t len = strlen(loop);

		if (strncmp(name, loop, len) || name[len] != '_')
			continue;
		if (!strcmp(name + len, "_reference"))
			return aqtg_closedloop_loop_ref_units(cl, l);
		if (!strcmp(name + len, "_command"))
			return aqtg_closedloop_loop_cmd_units(cl, l);
	}
	return NULL;
}

/* What the case's quantities name, bound to what its flight records. */
static int bind_evals(const aqtg_plan_binder *b, const aqtg_plan_case *pc,
		      const aqtg_closedloop *cl, aqtg_err *e)
{
	size_t nev = aqtg_case_inputs_nevents(pc->inputs);
	const char **events = aqtg_calloc(nev ? nev : 1, sizeof *events);
	recorded r = { b->m, cl, "" };
	int rc;

	if (!events)
		return aqtg_error(e, AQTG_ENOMEM, "out of memory");
	for (size_t i = 0; i < nev; i++)
		events[i] = aqtg_case_inputs_event_name(pc->inputs, i);
	rc = aqtg_evals_bind(pc->evals, recorded_units, &r, events, nev, e);
	aqtg_free(events);
	return rc;
}

int aqtg_plan_binder_check_loops(const aqtg_plan_binder *b, aqtg_err *e)
{
	return aqtg_closedloop_check_gains(b->m, b->c, b->g,
					   &(aqtg_trim_point){ b->x, b->u, b->y }, e);
}

int aqtg_plan_binder_check_case(const aqtg_plan_binder *b, const aqtg_plan_case *pc,
				const aqtg_trim_kind *kind, aqtg_condition *cd, aqtg_err *e)
{
	double *x = aqtg_calloc(aqtg_model_size(b->m, AQTG_VX), sizeof *x);
	double *u = aqtg_calloc(aqtg_model_size(b->m, AQTG_VU), sizeof *u);
	aqtg_closedloop *cl = NULL;
	int rc;

	if (!x || !u) {
		rc = aqtg_error(e, AQTG_ENOMEM, "out of memory");
		goto done;
	}
	/* The trim kind reads every parameter it needs of the condition (the
	 * flap setting among them) as the trim will. */
	aqtg_model_default(b->m, x, u);
	if (!aqtg_trim_kind_unavailable(kind) &&
	    (rc = aqtg_trim_kind_apply(kind, b->m, b->t, x, u, aqtg_condition_param, cd, e)) < 0)
		goto done;
	if ((rc = aqtg_case_inputs_check_times(pc->inputs, pc->duration, e)) < 0)
		goto done;
	if ((rc = bind(b, pc->loops, pc->nloops, pc->inputs, &cl, e)) == 0)
		rc = bind_evals(b, pc, cl, e);
done:
	aqtg_closedloop_destroy(cl);
	aqtg_free(x);
	aqtg_free(u);
	return rc;
}
