/* SPDX-FileCopyrightText: 2026 The aqtg developers
 * SPDX-License-Identifier: GPL-2.0-or-later */
/* A test plan (aqtg-testplan(5)): the files it flies with, and its cases,
 * each a Part 60 test at one flight condition with its loops, inputs and
 * events.  Paths in the plan are relative to the plan's file. */
#ifndef AQTG_PLAN_H
#define AQTG_PLAN_H

#include <stddef.h>

#include "fly/envelope.h"
#include "fly/inputs.h"
#include "judge/evaluate.h"
#include "io/yamlx.h"
#include "util/error.h"

typedef struct aqtg_plan aqtg_plan;

typedef struct aqtg_plan_case {
	const char *id;           /* unique in the plan: the group of the results file */
	const char *test;         /* the Part 60 test, e.g. 2c(9) */
	const char *title;
	const char *reference;    /* regulation reference */
	const char *objective, *procedure;   /* texts, "" when absent */
	/* The plan's explanation of the verdict (findings:, a text with its
	 * numbers: why a case against flight data fails), "" when absent. */
	const char *findings;
	/* beyond_level5: true, a test of Table A2A/B2A that the Level 5 table
	 * (B2C) does not ask for (the engine-out tests): counted apart. */
	int beyond_level5;
	/* entry: the table entry the case flies (judge/library.h): its
	 * citation ("14 CFR Part 60 App. B, Table B2C, entry 2.c.10"), "" when
	 * the case names none; and, when the table gives that entry no generic
	 * range, the regulation's reason (NULL otherwise): a case with nothing
	 * else to judge it by is then NO GENERIC RANGE, counted apart. */
	const char *entry_citation;
	const char *no_generic_range;
	const char *condition;    /* a condition of the conditions file */
	/* vmca: {from, to, bank}: before it flies, the case finds the minimum
	 * control speed of its (engine-out) condition by bisection on the IAS
	 * between from and to (m/s) with at most bank (rad) toward the live
	 * engine, then trims and flies at the speed found.  vmca 0: no search. */
	int vmca;
	double vmca_from, vmca_to, vmca_bank;
	size_t nset;              /* condition overrides, key = value (text with units) */
	const char *const *set_keys;
	const char *const *set_values;
	double duration;          /* s, the longest the case flies */
	size_t nloops;            /* loops engaged from the start */
	const char *const *loops;
	const aqtg_case_inputs *inputs;
	size_t nplot;             /* signals the report plots for this case */
	const char *const *plot;
	const aqtg_evals *evals;  /* what the case is judged by */
	int ignore[AQTG_ENV_COUNT];  /* envelope: 1 to fly past that variable's
				   * edges on purpose (fly/envelope.h) */
	const char *ignore_reason;   /* why, "" when nothing is ignored */
} aqtg_plan_case;

/* Loads and checks a plan: its own keys, the files it names (which must
 * load), every case's condition and loops (which must exist).  *out owns
 * the plan. */
int aqtg_plan_load(const char *path, aqtg_plan **out, aqtg_err *e);
/* The same, flown with the aircraft at aircraft (a folder, its aircraft.yaml
 * or a shipped name; NULL: the plan's own): the conditions and gains the
 * plan does not name are then that aircraft's (aqtg run --aircraft). */
int aqtg_plan_load_as(const char *path, const char *aircraft, aqtg_plan **out, aqtg_err *e);
/* The `aqtg check` entry for kind: testplan: the plan's own structure. */
int aqtg_plan_check(const aqtg_ynode *root, aqtg_err *e);
void aqtg_plan_destroy(aqtg_plan *p);   /* accepts NULL */

const char *aqtg_plan_path(const aqtg_plan *p);        /* as given */
const char *aqtg_plan_name(const aqtg_plan *p);
const char *aqtg_plan_title(const aqtg_plan *p);
const char *aqtg_plan_regulation(const aqtg_plan *p);
/* Resolved paths of the files the plan flies with (the conditions, trim
 * kinds and gains default to the aircraft's own and the shipped ones). */
const char *aqtg_plan_aircraft(const aqtg_plan *p);
const char *aqtg_plan_conditions(const aqtg_plan *p);
const char *aqtg_plan_trim_kinds(const aqtg_plan *p);
const char *aqtg_plan_controllers(const aqtg_plan *p);   /* NULL: no loops */
const char *aqtg_plan_gains(const aqtg_plan *p);         /* NULL: no loops */
double aqtg_plan_sample_rate(const aqtg_plan *p);        /* Hz */
/* The device file's contents (device:), NULL when the plan names none. */
struct aqtg_device;
const struct aqtg_device *aqtg_plan_device(const aqtg_plan *p);
size_t aqtg_plan_ncases(const aqtg_plan *p);
const aqtg_plan_case *aqtg_plan_case_at(const aqtg_plan *p, size_t i);
/* Every file the plan read, itself first, for the results' SHA-256 list. */
size_t aqtg_plan_nfiles(const aqtg_plan *p);
const char *aqtg_plan_file(const aqtg_plan *p, size_t i);
/* Its SHA-256, taken when the plan was loaded. */
const char *aqtg_plan_sha256(const aqtg_plan *p, size_t i);

#endif
