/* SPDX-FileCopyrightText: 2026 The aqtg developers
 * SPDX-License-Identifier: GPL-2.0-or-later */
/* Binding a plan's cases to the aircraft, controllers and gains they fly
 * with, without trimming or flying: the refusals aqtg run would make case by
 * case, made when the plan is loaded (by aqtg check and aqtg run alike). */
#ifndef AQTG_PLANBIND_H
#define AQTG_PLANBIND_H

#include "fly/controller.h"
#include "model/model.h"
#include "qtg/plan.h"
#include "solve/conditions.h"
#include "solve/trim.h"
#include "solve/trimkind.h"
#include "util/error.h"

typedef struct aqtg_plan_binder aqtg_plan_binder;

/* A binder for model m and the loops of c with gains g (both NULL for a plan
 * without loops).  m, c and g are kept, not copied. */
int aqtg_plan_binder_create(const aqtg_model *m, const aqtg_controllers *c,
			    const aqtg_gains *g, aqtg_plan_binder **out, aqtg_err *e);
void aqtg_plan_binder_destroy(aqtg_plan_binder *b);   /* accepts NULL */

/* The gains name loops of the controllers; each loop with gains binds to the
 * model.  0 or AQTG_EINPUT naming the file position. */
int aqtg_plan_binder_check_loops(const aqtg_plan_binder *b, aqtg_err *e);

/* Case pc at its condition cd (its overrides applied) of trim kind kind:
 * the kind's parameters as the trim reads them, the inputs' and events'
 * times inside the case, its loops, inputs and events bound to the model,
 * every input inside its control's travel, and its quantities bound to the
 * signals and events of that flight (judge/evaluate.h).  0 or AQTG_EINPUT. */
int aqtg_plan_binder_check_case(const aqtg_plan_binder *b, const aqtg_plan_case *pc,
				const aqtg_trim_kind *kind, aqtg_condition *cd, aqtg_err *e);

#endif
