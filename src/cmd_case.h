/* SPDX-FileCopyrightText: 2026 The aqtg developers
 * SPDX-License-Identifier: GPL-2.0-or-later */
/* One case of a plan as aqtg run flies it: trim at its condition, fly it
 * with its loops, inputs and events inside the model's domain, judge it.
 * aqtg run and aqtg fit share it, so that a fit's cost is made of the very
 * verdicts a run prints. */
#ifndef AQTG_CMD_CASE_H
#define AQTG_CMD_CASE_H

#include "cmd_trim.h"
#include "fly/fly.h"
#include "judge/provenance.h"
#include "qtg/plan.h"
#include "qtg/results.h"

typedef struct aqtg_case_job {
	const aqtg_plan_case *pc;
	int oom;                  /* a step ran out of memory: the run's failure, not the case's */
	aqtg_case_status status;
	char message[AQTG_ERR_MSG_MAX];
	int trimmed;
	double *x0, *u0, *y0;
	aqtg_rec *rec;
	double flown, wall;       /* s simulated, s of wall time */
	aqtg_eval_result *metrics;
	size_t nmetrics;
	aqtg_modes *modes;        /* of the linear model at the trim, for the results */
	aqtg_modes *cl_modes;     /* of the closed loop at the start, when the case flies loops */
	double mass, cg[3];       /* kg; m, the aircraft file's frame; mass NAN: none */
	/* The case's Vmca search (its vmca:), before the trim it flies from;
	 * found.vmca_searched 0: none. */
	aqtg_vmca_result vmca;
	aqtg_case_found found;
	char vmca_how[700];
	aqtg_verdict verdict;
	char verdict_reason[1024];
	aqtg_envelope env;        /* the model's domain, watched in flight */
	aqtg_envelope_exit exit;  /* where the case left it, if it did */
	int done;                 /* flown: the writer's to write, then to free */
} aqtg_case_job;

/* What every case of a run shares. */
typedef struct aqtg_case_ctx {
	const aqtg_plan *plan;
	const aqtg_controllers *c;
	const aqtg_gains *g;
	const aqtg_assumptions *assumed;   /* what the aircraft data mark as assumed */
} aqtg_case_ctx;

/* Trims, flies and judges j->pc in the open session s (its aircraft, model,
 * conditions and trim kinds); j is filled in, j->oom set when a step ran out
 * of memory. */
void aqtg_case_fly(const aqtg_case_ctx *cx, aqtg_session *s, aqtg_case_job *j);
/* Frees all of j but its summary (status, verdict, message, times). */
void aqtg_case_release(aqtg_case_job *j);

#endif
