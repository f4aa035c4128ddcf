/* SPDX-FileCopyrightText: 2026 The aqtg developers
 * SPDX-License-Identifier: GPL-2.0-or-later */
/* The results file of a run (aqtg-results(5)): one HDF5 file, a group per
 * test case with its trim point, its time histories and its events, written
 * atomically through io/h5write. */
#ifndef AQTG_RESULTS_H
#define AQTG_RESULTS_H

#include <stddef.h>

#include "fly/controller.h"
#include "fly/envelope.h"
#include "fly/record.h"
#include "io/h5write.h"
#include "judge/evaluate.h"
#include "solve/modes.h"
#include "solve/vmca.h"
#include "util/error.h"

/* How a case ended. */
typedef enum aqtg_case_status {
	AQTG_CASE_OK,            /* trimmed and flown to its end */
	AQTG_CASE_TRIM_FAILED,   /* no trim: not flown */
	AQTG_CASE_DIVERGED,      /* the simulation failed or left the model's range */
	AQTG_CASE_ERROR,         /* anything else; message says what */
	AQTG_CASE_OUTSIDE_ENVELOPE   /* "off envelope": flown until it left the model's
				      * domain (fly/envelope.h) */
} aqtg_case_status;

const char *aqtg_case_status_name(aqtg_case_status s);  /* "ok", "trim failed", ... */

/* A named vector with units: the trim states, inputs or outputs. */
typedef struct aqtg_named {
	size_t n;
	const char *const *names;
	const char *const *units;
	const double *v;
} aqtg_named;

typedef struct aqtg_case_result {
	const char *id;           /* group name: the test id, unique in the plan */
	const char *test;         /* Part 60 test id, e.g. 2c(9) */
	const char *title;
	const char *reference;    /* regulation reference */
	const char *condition;
	aqtg_case_status status;
	const char *message;      /* "" when ok */
	aqtg_named trim_x, trim_u, trim_y;   /* n = 0 when there is no trim */
	double mass;              /* kg, the loading the case trimmed at; 0 or NAN: unknown */
	double cg[3];             /* m, in the aircraft file's frame from its datum */
	const aqtg_rec *rec;      /* NULL when not flown */
	aqtg_verdict verdict;
	const char *verdict_reason;          /* why NOT EVALUATED, or "" */
	size_t nmetrics;
	const aqtg_eval_result *metrics;
	const aqtg_modes *modes;  /* of the linear model at the trim; NULL for none */
	const aqtg_modes *cl_modes;  /* of the aircraft with the loops engaged at the start,
	                              * linearised there; NULL for none */
	double duration;          /* s, the case's duration in the plan */
	const aqtg_gains *gains;  /* of the loops; those the case flew are kept; NULL: none */
	const char *objective;    /* texts of the plan for the report; NULL to leave out */
	const char *procedure;
	const char *findings;     /* the plan's explanation of the verdict; NULL or "": none */
	const aqtg_envelope *envelope;       /* watched in flight, its ignored edges; NULL: none */
	const char *envelope_reason;         /* why those are ignored; NULL or "" when none are */
	const aqtg_envelope_exit *envelope_exit;  /* NULL, or left 0: it stayed inside */
	/* The case's Vmca search (the group vmca), NULL: it made none; its
	 * bracket (m/s) and the most bank it allowed (rad). */
	const aqtg_vmca_result *vmca;
	double vmca_from, vmca_to, vmca_bank;
} aqtg_case_result;

typedef struct aqtg_run_info {
	const char *version;      /* aqtg's */
	const char *created;      /* UTC, ISO 8601; NULL to leave it out */
	const char *plan;         /* the plan's path, as given */
	const char *plan_name;
	const char *aircraft;
	size_t nfiles;            /* every input file read */
	const char *const *files;
	const char *const *sha256;
	double sample_rate;       /* Hz */
	const char *plan_title;   /* texts of the plan for the report; NULL to leave out */
	const char *regulation;
	const char *plan_sha256;  /* the plan's SHA-256; NULL to leave out */
	/* The cases the run was given (the plan's, or those of --only, in the
	 * plan's order) and which share of them this file holds: every
	 * shard_count-th from the shard_index-th (1 of 1: all of them).  aqtg
	 * merge checks a set of shards against these. */
	size_t nplan_cases;
	const char *const *plan_cases;
	int shard_index, shard_count;   /* 0 and 0: left out */
	const struct aqtg_device *device;   /* the plan's device (fly/device.h); NULL: none */
} aqtg_run_info;

/* The root summary of a results file, recounted from the cases it holds:
 * cases, verdicts, n_pass, n_fail, n_not_evaluated, n_outside_envelope and
 * partial (0 or 1),
 * with the shards and cases missing from a partial file.  aqtg run and aqtg
 * merge both write it through here, so that a merged file says what a whole
 * run says. */
typedef struct aqtg_results_summary {
	size_t n;
	const char *const *ids;        /* the cases, in the plan's order */
	const char *const *verdicts;   /* each case's verdict, as aqtg_verdict_name */
	size_t nmissing_shards;        /* 0: complete */
	const char *const *missing_shards;   /* "K/N" */
	size_t nmissing_cases;
	const char *const *missing_cases;
	const char *const *statuses;   /* each case's status, as aqtg_case_status_name, for
					* n_outside_envelope; NULL: none outside */
} aqtg_results_summary;

/* Writes the summary s as root attributes of w; AQTG_EINPUT for a verdict
 * that is none of PASS, FAIL, NOT EVALUATED. */
int aqtg_results_write_summary(aqtg_h5w *w, const aqtg_results_summary *s, aqtg_err *e);

/* A results file written case by case, so that a run keeps in memory only
 * the cases not yet written: open writes the run's root attributes, add
 * one case (in the plan's order: the file's order), close the root summary
 * of the cases added, then commits the file (aqtg_h5w_commit).  After an
 * error of add or close the file is given up: only destroy remains, which
 * also removes the temporary of a writer never closed.  Not thread-safe,
 * as HDF5 is not: one thread writes. */
typedef struct aqtg_results_writer aqtg_results_writer;

int aqtg_results_open(const char *path, int force, const aqtg_run_info *info,
		      aqtg_results_writer **out, aqtg_err *e);
int aqtg_results_add(aqtg_results_writer *rw, const aqtg_case_result *c, aqtg_err *e);
int aqtg_results_close(aqtg_results_writer *rw, aqtg_err *e);
void aqtg_results_destroy(aqtg_results_writer *rw);   /* accepts NULL */

/* Writes the n cases to path (refused if it exists and !force), atomically. */
int aqtg_results_write(const char *path, int force, const aqtg_run_info *info,
		       const aqtg_case_result *cases, size_t n, aqtg_err *e);

/* Writes the group "modes" of m in the current group of w (aqtg-results(5),
 * aqtg linearize): the attribute names (one kind per mode) and one array per
 * number of aqtg_mode (re, im, wn, zeta, period, t_half, t_double, tau). */
int aqtg_results_write_modes(aqtg_h5w *w, const aqtg_modes *m, aqtg_err *e);

#endif
