/* SPDX-FileCopyrightText: 2026 The aqtg developers
 * SPDX-License-Identifier: GPL-2.0-or-later */
#include "qtg/plan.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "fly/controller.h"
#include "fly/device.h"
#include "fly/envelope.h"
#include "io/units.h"
#include "judge/library.h"
#include "model/aircraft.h"
#include "model/model.h"
#include "qtg/planbind.h"
#include "solve/conditions.h"
#include "solve/trimkind.h"
#include "util/mem.h"
#include "util/search.h"
#include "util/sha256.h"

#define TRY(x) do { if ((rc = (x)) < 0) return rc; } while (0)
#define PATH_LEN 4096
#define MAX_FILES 256

typedef struct pcase {
	aqtg_plan_case pub;
	const char **set_keys, **set_values, **loops, **plot;
	aqtg_case_inputs *inputs;
	aqtg_evals *evals;
	char *sweep;              /* a copy made by a sweep: its id and set values, in one
				   * block; the rest is its case's */
	int shares;               /* a sweep's copy after the first, which owns the rest */
} pcase;

struct aqtg_plan {
	aqtg_ydoc *doc;
	char *path;
	const char *name, *title, *regulation;
	char aircraft[PATH_LEN], conditions[PATH_LEN], kinds[PATH_LEN];
	const char *aircraft_as;   /* flown with this aircraft instead of the plan's, or NULL */
	char controllers[PATH_LEN], gains[PATH_LEN], device_path[PATH_LEN];
	aqtg_device *device;       /* NULL: the plan names none */
	aqtg_library *lib;         /* the tolerance library (judge/library.h) */
	double sample_rate;
	pcase *cases;
	size_t ncases;
	char *files[MAX_FILES];
	char sha[MAX_FILES][AQTG_SHA256_HEX];  /* taken when the plan is loaded */
	size_t nfiles;
};

static void folder_of(const char *path, char *out, size_t len)
{
	const char *slash = strrchr(path, '/');

	if (!slash)
		snprintf(out, len, ".");
	else
		snprintf(out, len, "%.*s", (int)(slash - path), path);
}

static void join(const char *dir, const char *rel, char *out, size_t len)
{
	if (rel[0] == '/' || !strcmp(dir, "."))
		snprintf(out, len, "%s", rel);
	else
		snprintf(out, len, "%s/%s", dir, rel);
}

static int get_path(const aqtg_ynode *root, const char *key, const char *dir, char *out,
		    aqtg_err *e)
{
	const aqtg_ynode *n = aqtg_y_find(root, key);
	const char *s;
	int rc;

	out[0] = '\0';
	if (!n)
		return 0;
	TRY(aqtg_y_string(n, &s, e));
	join(dir, s, out, PATH_LEN);
	return 0;
}

/* A bare name not beside the plan (aircraft: pa34, controllers:
 * controllers.yaml in a plan of one's own) is the search path's
 * (util/search.h). */
static void find_shipped(const aqtg_ynode *root, const char *key, const char *sub, char *path)
{
	const aqtg_ynode *n = aqtg_y_find(root, key);

	if (n && n->type == AQTG_Y_SCALAR && path[0])
		aqtg_find_shipped(sub, n->str, path, PATH_LEN);
}

static int list_strings(const aqtg_ynode *n, const char ***out, size_t *len, aqtg_err *e)
{
	int rc;

	*out = NULL;
	*len = 0;
	if (!n)
		return 0;
	TRY(aqtg_y_expect(n, AQTG_Y_SEQ, e));
	*out = aqtg_calloc(n->n ? n->n : 1, sizeof **out);
	if (!*out)
		return aqtg_error(e, AQTG_ENOMEM, "out of memory");
	for (size_t i = 0; i < n->n; i++)
		TRY(aqtg_y_string(n->items[i], &(*out)[i], e));
	*len = n->n;
	return 0;
}

/* envelope: {ignore: [alpha, ...], reason: "..."}: the edges a case flies
 * past on purpose, and why, which the results and the report keep. */
static int read_envelope(const aqtg_ynode *n, aqtg_plan_case *p, aqtg_err *e)
{
	static const char *const keys[] = { "ignore", "reason", NULL };
	const char *names[AQTG_ENV_COUNT + 1];
	const aqtg_ynode *ig;
	int rc;

	p->ignore_reason = "";
	if (!n)
		return 0;
	for (int k = 0; k < AQTG_ENV_COUNT; k++)
		names[k] = aqtg_envelope_var(k);
	names[AQTG_ENV_COUNT] = NULL;
	TRY(aqtg_y_expect(n, AQTG_Y_MAP, e));
	TRY(aqtg_y_check_keys(n, keys, e));
	TRY(aqtg_y_require(n, "ignore", &ig, e));
	TRY(aqtg_y_expect(ig, AQTG_Y_SEQ, e));
	if (ig->n == 0)
		return aqtg_y_error(e, ig, "expected at least one of %s", aqtg_envelope_names());
	for (size_t i = 0; i < ig->n; i++) {
		int k;

		TRY(aqtg_y_enum(ig->items[i], names, &k, e));
		p->ignore[k] = 1;
	}
	if (!aqtg_y_find(n, "reason"))
		return aqtg_y_error(e, n, "required key 'reason' is missing: why the case flies past "
				    "the model's domain, which the report prints beside its verdicts");
	TRY(aqtg_y_get_string(n, "reason", NULL, &p->ignore_reason, e));
	if (!p->ignore_reason[0])
		return aqtg_y_error(e, aqtg_y_find(n, "reason"), "expected why the case flies past "
				    "the model's domain, found an empty text");
	return 0;
}

/* entry: the table entry the case flies, which must be in the library. */
static int read_entry(const aqtg_ynode *cn, aqtg_library *lib, pcase *c, aqtg_err *e)
{
	const aqtg_ynode *n = aqtg_y_find(cn, "entry");
	aqtg_lib_entry en;
	int rc;

	c->pub.entry_citation = "";
	if (!n)
		return 0;
	TRY(aqtg_library_entry(lib, n, &en, e));
	c->pub.entry_citation = en.citation;
	c->pub.no_generic_range = en.no_generic_range;
	return 0;
}

/* vmca: {from: 40 kt, to: 90 kt, bank: 5 deg}: the bracket of the Vmca
 * search and the most bank it allows (14 CFR 23.149(a): 5 deg, the
 * default).  Whether the condition is an engine-out one is checked with the
 * condition (check_references). */
static int read_vmca(const aqtg_ynode *n, aqtg_plan_case *p, aqtg_err *e)
{
	static const char *const keys[] = { "from", "to", "bank", NULL };
	static const char *const need[] = { "from", "to", "bank" };
	static const char *const example[] = { "40 kt", "90 kt", "5 deg" };
	const double five = 5 * M_PI / 180;
	const aqtg_yrange bank = { 0, M_PI / 2, 0, 1 };
	int rc;

	if (!n)
		return 0;
	TRY(aqtg_y_expect(n, AQTG_Y_MAP, e));
	TRY(aqtg_y_check_keys(n, keys, e));
	/* A bare number would be SI, m/s and rad: a speed of 40 would be 78 kt.
	 * The search's bracket is written with its units. */
	for (int k = 0; k < 3; k++) {
		const aqtg_ynode *v = aqtg_y_find(n, need[k]);
		double x;

		if (v && v->type == AQTG_Y_SCALAR && aqtg_units_number(v->str, &x) == 0)
			return aqtg_y_error(e, v, "expected a %s with its unit (e.g. %s), found the "
					    "bare number '%s'", k < 2 ? "speed" : "bank angle",
					    example[k], v->str);
	}
	TRY(aqtg_y_get_number(n, "from", AQTG_Q_SPEED, AQTG_Y_POSITIVE, NULL, &p->vmca_from, e));
	TRY(aqtg_y_get_number(n, "to", AQTG_Q_SPEED, AQTG_Y_POSITIVE, NULL, &p->vmca_to, e));
	TRY(aqtg_y_get_number(n, "bank", AQTG_Q_ANGLE, bank, &five, &p->vmca_bank, e));
	if (p->vmca_from >= p->vmca_to)
		return aqtg_y_error(e, aqtg_y_find(n, "to"), "expected a speed above from (%.4g kt), "
				    "found %.4g kt: the search bisects the IAS between from and to",
				    p->vmca_from / 0.514444, p->vmca_to / 0.514444);
	/* The search stops at 0.1 kt: a bracket narrower says nothing. */
	if (p->vmca_to - p->vmca_from < 0.1 * 0.514444)
		return aqtg_y_error(e, n, "expected from and to at least 0.1 kt apart (the "
				    "search's resolution), found %.4g kt",
				    (p->vmca_to - p->vmca_from) / 0.514444);
	p->vmca = 1;
	return 0;
}

static int read_case(const aqtg_ynode *cn, aqtg_library *lib, pcase *c, aqtg_err *e)
{
	static const char *const keys[] = { "id", "test", "title", "reference", "objective",
					     "procedure", "condition", "set", "duration", "loops",
					     "inputs", "events", "plot", "evaluate", "envelope",
					     "findings", "beyond_level5", "entry", "vmca", NULL };
	aqtg_plan_case *p = &c->pub;
	const aqtg_ynode *n;
	int rc;

	TRY(aqtg_y_check_keys(cn, keys, e));
	TRY(aqtg_y_get_string(cn, "id", NULL, &p->id, e));
	if (!p->id[0] || strchr(p->id, '/') || !strcmp(p->id, "."))
		return aqtg_y_error(e, aqtg_y_find(cn, "id"), "a case id names a group of the "
				    "results file: not empty, no '/', found '%s'", p->id);
	TRY(aqtg_y_get_string(cn, "test", p->id, &p->test, e));
	TRY(aqtg_y_get_string(cn, "title", NULL, &p->title, e));
	TRY(aqtg_y_get_string(cn, "reference", "", &p->reference, e));
	TRY(aqtg_y_get_string(cn, "objective", "", &p->objective, e));
	TRY(aqtg_y_get_string(cn, "procedure", "", &p->procedure, e));
	TRY(aqtg_y_get_string(cn, "findings", "", &p->findings, e));
	if ((n = aqtg_y_find(cn, "beyond_level5")))
		TRY(aqtg_y_bool(n, &p->beyond_level5, e));
	TRY(aqtg_y_get_string(cn, "condition", NULL, &p->condition, e));
	TRY(read_vmca(aqtg_y_find(cn, "vmca"), p, e));
	TRY(aqtg_y_get_number(cn, "duration", AQTG_Q_TIME, AQTG_Y_POSITIVE, NULL, &p->duration, e));
	if (p->duration > 3600)
		return aqtg_y_error(e, aqtg_y_find(cn, "duration"), "expected a duration of at "
				    "most an hour, found %g s", p->duration);
	if ((n = aqtg_y_find(cn, "set"))) {
		TRY(aqtg_y_expect(n, AQTG_Y_MAP, e));
		c->set_keys = aqtg_calloc(n->n ? n->n : 1, sizeof *c->set_keys);
		c->set_values = aqtg_calloc(n->n ? n->n : 1, sizeof *c->set_values);
		if (!c->set_keys || !c->set_values)
			return aqtg_error(e, AQTG_ENOMEM, "out of memory");
		for (size_t i = 0; i < n->n; i++) {
			c->set_keys[i] = n->keys[i];
			TRY(aqtg_y_string(n->items[i], &c->set_values[i], e));
		}
		p->nset = n->n;
	}
	TRY(list_strings(aqtg_y_find(cn, "loops"), &c->loops, &p->nloops, e));
	TRY(list_strings(aqtg_y_find(cn, "plot"), &c->plot, &p->nplot, e));
	TRY(aqtg_case_inputs_read(aqtg_y_find(cn, "inputs"), aqtg_y_find(cn, "events"),
				  &c->inputs, e));
	TRY(read_entry(cn, lib, c, e));
	TRY(aqtg_evals_read_lib(aqtg_y_find(cn, "evaluate"), lib, &c->evals, e));
	TRY(read_envelope(aqtg_y_find(cn, "envelope"), p, e));
	p->evals = c->evals;
	p->set_keys = c->set_keys;
	p->set_values = c->set_values;
	p->loops = c->loops;
	p->plot = c->plot;
	p->inputs = c->inputs;
	return 0;
}

/* Records a file read, with its SHA-256 now: what the run flies is what
 * was read, even if the file changes while it runs. */
static int note_file(aqtg_plan *p, const char *file, aqtg_err *e)
{
	if (p->nfiles >= MAX_FILES)
		return aqtg_error(e, AQTG_EINPUT, "a plan may read at most %d files", MAX_FILES);
	p->files[p->nfiles] = aqtg_strdup(file);
	if (!p->files[p->nfiles])
		return aqtg_error(e, AQTG_ENOMEM, "out of memory");
	p->nfiles++;
	return aqtg_sha256_file(file, p->sha[p->nfiles - 1], e);
}

static int add_files(aqtg_plan *p, const char *path, aqtg_err *e)
{
	aqtg_ydoc *doc;
	int rc = 0;

	TRY(aqtg_ydoc_load(&doc, path, e));
	for (size_t i = 0; i < aqtg_ydoc_nfiles(doc) && rc == 0; i++)
		rc = note_file(p, aqtg_ydoc_file(doc, i), e);
	aqtg_ydoc_destroy(doc);
	return rc;
}

/* The plan's own structure, and its paths resolved. */
static int read_plan(aqtg_plan *p, const aqtg_ynode *root, aqtg_err *e)
{
	static const char *const keys[] = { "kind", "name", "title", "description", "regulation",
					     "aircraft", "conditions", "trim_kinds", "controllers",
					     "gains", "sample_rate", "cases", "sweeps", "device",
					     "qualification", "tolerances", NULL };
	const double rate = 50;
	const aqtg_ynode *cases, *n;
	char dir[PATH_LEN], acdir[PATH_LEN];
	int rc;

	TRY(aqtg_y_check_keys(root, keys, e));
	TRY(aqtg_y_require(root, "kind", &n, e));
	if (n->type != AQTG_Y_SCALAR || strcmp(n->str, "testplan"))
		return aqtg_y_error(e, n, "expected kind: testplan");
	TRY(aqtg_y_get_string(root, "name", NULL, &p->name, e));
	/* The name names the results file, inside the output folder. */
	if (!p->name[0] || p->name[0] == '.' || strchr(p->name, '/') || strlen(p->name) > 200)
		return aqtg_y_error(e, aqtg_y_find(root, "name"), "a plan's name names its results "
				    "file: not empty, no '/', not starting with '.', at most 200 "
				    "characters; found '%s'", p->name);
	for (const char *c = p->name; *c; c++)
		if ((unsigned char)*c < 0x20)
			return aqtg_y_error(e, aqtg_y_find(root, "name"), "a plan's name holds no "
					    "control characters");
	TRY(aqtg_y_get_string(root, "title", p->name, &p->title, e));
	TRY(aqtg_y_get_string(root, "regulation", "", &p->regulation, e));
	TRY(aqtg_y_get_number(root, "sample_rate", AQTG_Q_FREQUENCY, AQTG_Y_POSITIVE, &rate,
			      &p->sample_rate, e));
	if (p->sample_rate > 10000)
		return aqtg_y_error(e, aqtg_y_find(root, "sample_rate"), "expected at most 10 kHz, "
				    "found %g Hz", p->sample_rate);
	folder_of(root->file, dir, sizeof dir);
	TRY(aqtg_y_require(root, "aircraft", &n, e));
	TRY(get_path(root, "aircraft", dir, p->aircraft, e));
	find_shipped(root, "aircraft", "aircraft", p->aircraft);
	if (p->aircraft_as) {
		snprintf(p->aircraft, PATH_LEN, "%.4000s", p->aircraft_as);
		aqtg_find_shipped("aircraft", p->aircraft_as, p->aircraft, PATH_LEN);
	}
	aqtg_aircraft_paths(p->aircraft, NULL, 0, acdir, sizeof acdir);
	TRY(get_path(root, "conditions", dir, p->conditions, e));
	if (!p->conditions[0])
		snprintf(p->conditions, PATH_LEN, "%.4000s/conditions.yaml", acdir);
	TRY(get_path(root, "controllers", dir, p->controllers, e));
	find_shipped(root, "controllers", "testplans", p->controllers);
	TRY(get_path(root, "gains", dir, p->gains, e));
	if (p->controllers[0] && !p->gains[0])
		snprintf(p->gains, PATH_LEN, "%.4000s/gains.yaml", acdir);
	TRY(get_path(root, "trim_kinds", dir, p->kinds, e));
	TRY(get_path(root, "device", dir, p->device_path, e));
	if (!p->kinds[0]) {
		/* Beside the plan, else the search path's. */
		snprintf(p->kinds, PATH_LEN, "%.4000s/trim-kinds.yaml", dir);
		aqtg_find_shipped("testplans", "trim-kinds.yaml", p->kinds, PATH_LEN);
	}
	/* The tolerance library: the table of the plan's level and class. */
	{
		char libdir[PATH_LEN];

		TRY(get_path(root, "tolerances", dir, libdir, e));
		if (!libdir[0])
			snprintf(libdir, sizeof libdir, "%.4000s/part60", dir);
		TRY(aqtg_library_create(libdir, aqtg_y_find(root, "qualification"), &p->lib, e));
	}
	TRY(aqtg_y_require(root, "cases", &cases, e));
	TRY(aqtg_y_expect(cases, AQTG_Y_SEQ, e));
	if (cases->n == 0)
		return aqtg_y_error(e, cases, "expected at least one case");
	p->cases = aqtg_calloc(cases->n, sizeof *p->cases);
	if (!p->cases)
		return aqtg_error(e, AQTG_ENOMEM, "out of memory");
	for (size_t i = 0; i < cases->n; i++) {
		p->ncases++;
		TRY(read_case(cases->items[i], p->lib, &p->cases[i], e));
		if (p->cases[i].pub.duration < 1 / p->sample_rate)
			return aqtg_y_error(e, aqtg_y_find(cases->items[i], "duration"), "expected at "
					    "least one sample of the plan (%g s at %g Hz), found %g s",
					    1 / p->sample_rate, p->sample_rate, p->cases[i].pub.duration);
		for (size_t j = 0; j < i; j++)
			if (!strcmp(p->cases[j].pub.id, p->cases[i].pub.id))
				return aqtg_y_error(e, aqtg_y_find(cases->items[i], "id"),
						    "case id '%s' is used twice", p->cases[i].pub.id);
		if (p->cases[i].pub.nloops && !p->controllers[0])
			return aqtg_y_error(e, aqtg_y_find(cases->items[i], "loops"), "the case "
					    "uses loops, but the plan names no controllers file");
	}
	/* The library's tables are files the plan read. */
	for (size_t i = 0; i < aqtg_library_nfiles(p->lib); i++)
		TRY(note_file(p, aqtg_library_file(p->lib, i), e));
	return 0;
}

/* A bad-input error of a later stage, placed at the plan's node n (after
 * prefix) unless it has a place of its own; any other error (out of
 * memory, a file that cannot be read) keeps its code and words. */
static int at_node(int rc, const aqtg_ynode *n, const char *prefix, aqtg_err *e)
{
	if (rc != AQTG_EINPUT || aqtg_y_msg_has_position(e->msg))
		return rc;
	return aqtg_y_error(e, n, "%s%s", prefix, e->msg);
}

/* A Vmca search needs a condition with an engine inoperative (a trim kind
 * with engine_out: true); a quantity extract: vmca needs the search. */
static int check_vmca(const aqtg_plan_case *c, const aqtg_ynode *cn, const aqtg_trim_kind *k,
		      aqtg_err *e)
{
	const aqtg_ynode *q = aqtg_evals_find_extractor(c->evals, "vmca");

	if (c->vmca && !aqtg_trim_kind_engine_out(k))
		return aqtg_y_error(e, aqtg_y_find(cn, "vmca"), "a Vmca search needs a condition "
				    "with an engine inoperative (a trim kind with engine_out: true, "
				    "as engine_out and engine_out_zero_sideslip), found condition "
				    "'%s' of trim kind '%s'", c->condition, aqtg_trim_kind_name(k));
	if (q && !c->vmca)
		return aqtg_y_error(e, q, "extract: vmca is the speed the case's Vmca search "
				    "finds: the case needs vmca: {from: ..., to: ...}");
	return 0;
}

/* What the cases name must exist in the files the plan names. */
static int check_references(aqtg_plan *p, const aqtg_ynode *root, aqtg_err *e)
{
	aqtg_conditions *conds = NULL;
	aqtg_controllers *ctl = NULL;
	aqtg_gains *gains = NULL;
	aqtg_trim_kinds *kinds = NULL;
	aqtg_aircraft *ac = NULL;
	aqtg_model *model = NULL;
	aqtg_plan_binder *binder = NULL;
	const aqtg_ynode *cases = aqtg_y_find(root, "cases");
	char acfile[PATH_LEN];
	int rc;

	aqtg_aircraft_paths(p->aircraft, acfile, sizeof acfile, NULL, 0);
	TRY(add_files(p, acfile, e));
	TRY(add_files(p, p->conditions, e));
	TRY(add_files(p, p->kinds, e));
	if (p->device_path[0]) {
		TRY(add_files(p, p->device_path, e));
		TRY(aqtg_device_load(p->device_path, &p->device, e));
	}
	/* What a case's trim needs is checked now, at the case, rather than when
	 * the run reaches it. */
	if ((rc = aqtg_conditions_load(p->conditions, &conds, e)) < 0 ||
	    (rc = aqtg_trim_kinds_load(p->kinds, &kinds, e)) < 0 ||
	    (rc = aqtg_aircraft_load(p->aircraft, &ac, e)) < 0 ||
	    (rc = aqtg_model_create(ac, &model, e)) < 0)
		goto done;
	if (p->controllers[0]) {
		if ((rc = add_files(p, p->controllers, e)) < 0 ||
		    (rc = add_files(p, p->gains, e)) < 0 ||
		    (rc = aqtg_controllers_load(p->controllers, &ctl, e)) < 0 ||
		    (rc = aqtg_gains_load(p->gains, &gains, e)) < 0)
			goto done;
	}
	if ((rc = aqtg_conditions_check_bound(conds, model, e)) < 0 ||
	    (rc = aqtg_plan_binder_create(model, ctl, gains, &binder, e)) < 0 ||
	    (rc = aqtg_plan_binder_check_loops(binder, e)) < 0)
		goto done;
	for (size_t i = 0; i < p->ncases; i++) {
		const aqtg_plan_case *c = &p->cases[i].pub;
		const aqtg_ynode *cn = cases->items[i];
		aqtg_condition *cd = NULL;

		if ((rc = aqtg_condition_get(conds, c->condition, &cd, e)) < 0) {
			/* The name is the plan's mistake: said where the plan gives it. */
			if (rc == AQTG_EINPUT)
				rc = aqtg_y_error(e, aqtg_y_find(cn, "condition"), "%s", e->msg);
			goto done;
		}
		for (size_t k = 0; k < c->nset; k++) {
			const aqtg_ynode *sn = aqtg_y_find(aqtg_y_find(cn, "set"), c->set_keys[k]);
			char origin[256], path[200];

			aqtg_y_path(sn, path, sizeof path);
			snprintf(origin, sizeof origin, "%s:%d:%d: %s", sn->file, sn->line, sn->col, path);
			if ((rc = aqtg_condition_set(cd, c->set_keys[k], c->set_values[k], origin,
						     e)) < 0)
				break;
		}
		if (rc == 0) {
			const char *kind = aqtg_condition_trim_kind(cd);

			if (!aqtg_trim_kinds_find(kinds, kind))
				rc = aqtg_y_error(e, aqtg_y_find(cn, "condition"), "condition '%s' names "
						  "the trim kind '%s', which %s does not define",
						  c->condition, kind, p->kinds);
			else if ((rc = aqtg_condition_setup(cd, model, e)) < 0)
				rc = at_node(rc, cn, "", e);
			else
				rc = check_vmca(c, cn, aqtg_trim_kinds_find(kinds, kind), e);
		}
		for (size_t k = 0; rc == 0 && k < c->nloops; k++)
			if (aqtg_controllers_find(ctl, c->loops[k]) < 0)
				rc = aqtg_y_error(e, aqtg_y_find(cn, "loops")->items[k], "no loop "
						  "'%s' in %s", c->loops[k], p->controllers);
		if (rc == 0 && (rc = aqtg_plan_binder_check_case(binder, c, aqtg_trim_kinds_find(
				kinds, aqtg_condition_trim_kind(cd)), cd, e)) < 0) {
			char prefix[300];

			snprintf(prefix, sizeof prefix, "case %s: ", c->id);
			rc = at_node(rc, cn, prefix, e);
		}
		aqtg_condition_destroy(cd);
		if (rc < 0)
			goto done;
	}
done:
	aqtg_plan_binder_destroy(binder);
	aqtg_conditions_destroy(conds);
	aqtg_controllers_destroy(ctl);
	aqtg_gains_destroy(gains);
	aqtg_trim_kinds_destroy(kinds);
	aqtg_model_destroy(model);
	aqtg_aircraft_destroy(ac);
	return rc;
}

/* ---- sweeps: a case flown over a grid or random draws of its condition's
 * keys (aqtg-testplan(5) SWEEPS) ---- */

#define SWEEP_MAX_KEYS 8
#define SWEEP_MAX_CASES 1000000

typedef struct sweep_key {
	const aqtg_ynode *node;
	const char *key;
	double from, to;          /* in the unit of from's text */
	char unit[32];            /* that unit's text, "" for none */
	long count;               /* grid points; 0 for a random draw */
} sweep_key;

/* "1700 kg" as 1700 and "kg"; to must be written in from's unit. */
static int sweep_number(const aqtg_ynode *n, double *v, char *unit, size_t len, aqtg_err *e)
{
	const char *s;
	char *end;
	int rc;

	TRY(aqtg_y_string(n, &s, e));
	*v = strtod(s, &end);
	if (end == s || !isfinite(*v))
		return aqtg_y_error(e, n, "expected a number with its unit, found '%s'", s);
	while (*end == ' ')
		end++;
	if (strlen(end) >= len || strchr(end, '/'))
		return aqtg_y_error(e, n, "expected a unit of at most %zu characters without '/' "
				    "(it names the generated cases), found '%s'", len - 1, end);
	snprintf(unit, len, "%s", end);
	return 0;
}

static int sweep_read_key(const aqtg_ynode *kn, const char *key, int random, sweep_key *k,
			  aqtg_err *e)
{
	static const char *const keys[] = { "from", "to", "count", NULL };
	const aqtg_ynode *n;
	char unit[32];
	int rc;

	k->node = kn;
	k->key = key;
	/* A number of a known quantity: what a grid or a draw can vary. */
	if (aqtg_condition_key_quantity(key) == AQTG_Q_COUNT)
		return aqtg_y_error(e, kn, "a sweep varies a condition's numbers of known quantity "
				    "(weight, cg, altitude, ias, delta_isa, ...), found '%s'", key);
	TRY(aqtg_y_check_keys(kn, keys, e));
	TRY(aqtg_y_require(kn, "from", &n, e));
	TRY(sweep_number(n, &k->from, k->unit, sizeof k->unit, e));
	TRY(aqtg_y_require(kn, "to", &n, e));
	TRY(sweep_number(n, &k->to, unit, sizeof unit, e));
	if (strcmp(unit, k->unit))
		return aqtg_y_error(e, n, "expected to in the unit of from ('%s'), found '%s'",
				    k->unit, unit);
	n = aqtg_y_find(kn, "count");
	if (random && n)
		return aqtg_y_error(e, n, "a random sweep draws random: count values of every "
				    "key: a key has no count of its own");
	if (!random) {
		if (!n)
			return aqtg_y_error(e, kn, "required key 'count' is missing: the points of "
					    "the grid from 'from' to 'to'");
		TRY(aqtg_y_int(n, 1, SWEEP_MAX_CASES, &k->count, e));
	}
	return 0;
}

/* The extremes of every key, set on the case's condition as its own set:
 * keys are checked as `set:` is, at the sweep. */
static int sweep_check(const aqtg_plan *p, const aqtg_plan_case *c, const sweep_key *k,
		       size_t nk, aqtg_err *e)
{
	aqtg_conditions *conds = NULL;
	aqtg_aircraft *ac = NULL;
	aqtg_model *model = NULL;
	int rc;

	if ((rc = aqtg_conditions_load(p->conditions, &conds, e)) < 0 ||
	    (rc = aqtg_aircraft_load(p->aircraft, &ac, e)) < 0 ||
	    (rc = aqtg_model_create(ac, &model, e)) < 0)
		goto done;
	for (int end = 0; end < 2 && rc == 0; end++) {
		aqtg_condition *cd = NULL;

		if ((rc = aqtg_condition_get(conds, c->condition, &cd, e)) < 0)
			break;
		for (size_t j = 0; rc == 0 && j < c->nset; j++)
			rc = aqtg_condition_set(cd, c->set_keys[j], c->set_values[j], c->id, e);
		for (size_t j = 0; rc == 0 && j < nk; j++) {
			char v[64], origin[300], path[200];

			snprintf(v, sizeof v, "%.9g%s%s", end ? k[j].to : k[j].from,
				 k[j].unit[0] ? " " : "", k[j].unit);
			aqtg_y_path(k[j].node, path, sizeof path);
			snprintf(origin, sizeof origin, "%s:%d:%d: %s", k[j].node->file,
				 k[j].node->line, k[j].node->col, path);
			rc = aqtg_condition_set(cd, k[j].key, v, origin, e);
		}
		if (rc == 0 && (rc = aqtg_condition_setup(cd, model, e)) < 0)
			rc = aqtg_y_error(e, k[0].node, "at the sweep's %s: %s", end ? "to" : "from",
					  e->msg);
		aqtg_condition_destroy(cd);
	}
done:
	aqtg_model_destroy(model);
	aqtg_aircraft_destroy(ac);
	aqtg_conditions_destroy(conds);
	return rc;
}

/* splitmix64: the same draws from a seed on every machine. */
static double sweep_draw(unsigned long long *s)
{
	unsigned long long z = (*s += 0x9E3779B97F4A7C15ULL);

	z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
	z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
	z ^= z >> 31;
	return (double)(z >> 11) * (1.0 / 9007199254740992.0);
}

/* Copy m of case c, its keys at v (texts with their units); its id names
 * them: "2c(9)@17 weight=1700 kg cg=2.2 m".  The id, the set values and the
 * arrays are the copy's; the rest is c's. */
static int sweep_copy(const pcase *c, const sweep_key *k, size_t nk, char v[][64], size_t m,
		      pcase *out, aqtg_err *e)
{
	const aqtg_plan_case *b = &c->pub;
	size_t n = b->nset, len, at;
	char id[1024];

	at = (size_t)snprintf(id, sizeof id, "%s@%zu", b->id, m + 1);
	for (size_t j = 0; j < nk && at < sizeof id; j++)
		at += (size_t)snprintf(id + at, sizeof id - at, " %s=%s", k[j].key, v[j]);
	if (at >= sizeof id)
		return aqtg_y_error(e, k[0].node, "the generated case names are too long");
	len = at + 1;
	for (size_t j = 0; j < nk; j++)
		len += strlen(v[j]) + 1;
	*out = *c;
	out->set_keys = aqtg_calloc(b->nset + nk, sizeof *out->set_keys);
	out->set_values = aqtg_calloc(b->nset + nk, sizeof *out->set_values);
	out->sweep = aqtg_malloc(len);
	if (!out->set_keys || !out->set_values || !out->sweep) {
		aqtg_free(out->set_keys);
		aqtg_free(out->set_values);
		aqtg_free(out->sweep);
		return aqtg_error(e, AQTG_ENOMEM, "out of memory for the sweep's cases");
	}
	memcpy(out->sweep, id, at + 1);
	at++;
	for (size_t i = 0; i < b->nset; i++) {
		out->set_keys[i] = b->set_keys[i];
		out->set_values[i] = b->set_values[i];
	}
	for (size_t j = 0; j < nk; j++) {
		size_t i = 0, l = strlen(v[j]) + 1;

		while (i < n && strcmp(out->set_keys[i], k[j].key))
			i++;
		if (i == n)
			n++;
		memcpy(out->sweep + at, v[j], l);
		out->set_keys[i] = k[j].key;
		out->set_values[i] = out->sweep + at;
		at += l;
	}
	out->pub.id = out->sweep;
	out->pub.nset = n;
	out->pub.set_keys = out->set_keys;
	out->pub.set_values = out->set_values;
	return 0;
}

typedef struct sweep {
	const aqtg_ynode *node;
	size_t ci;                /* the case swept */
	sweep_key k[SWEEP_MAX_KEYS];
	size_t nk, n;             /* keys, copies */
	int random;
	unsigned long long seed;
} sweep;

static int sweep_read(const aqtg_plan *p, const aqtg_ynode *sn, sweep *w, aqtg_err *e)
{
	static const char *const keys[] = { "case", "vary", "random", NULL };
	static const char *const rkeys[] = { "count", "seed", NULL };
	const aqtg_ynode *n, *vary, *rn;
	const char *id;
	int rc;

	memset(w, 0, sizeof *w);
	w->node = sn;
	TRY(aqtg_y_expect(sn, AQTG_Y_MAP, e));
	TRY(aqtg_y_check_keys(sn, keys, e));
	TRY(aqtg_y_require(sn, "case", &n, e));
	TRY(aqtg_y_string(n, &id, e));
	while (w->ci < p->ncases && strcmp(p->cases[w->ci].pub.id, id))
		w->ci++;
	if (w->ci == p->ncases)
		return aqtg_y_error(e, n, "no case '%s' in the plan to sweep", id);
	if ((rn = aqtg_y_find(sn, "random"))) {
		long count, seed = 1;

		w->random = 1;
		TRY(aqtg_y_expect(rn, AQTG_Y_MAP, e));
		TRY(aqtg_y_check_keys(rn, rkeys, e));
		TRY(aqtg_y_require(rn, "count", &n, e));
		TRY(aqtg_y_int(n, 1, SWEEP_MAX_CASES, &count, e));
		if ((n = aqtg_y_find(rn, "seed")))
			TRY(aqtg_y_int(n, 0, 2147483647L, &seed, e));
		w->n = (size_t)count;
		w->seed = (unsigned long long)seed;
	}
	TRY(aqtg_y_require(sn, "vary", &vary, e));
	TRY(aqtg_y_expect(vary, AQTG_Y_MAP, e));
	if (vary->n == 0 || vary->n > SWEEP_MAX_KEYS)
		return aqtg_y_error(e, vary, "expected 1 to %d keys of the case's condition to "
				    "vary, found %zu", SWEEP_MAX_KEYS, vary->n);
	w->nk = vary->n;
	if (!w->random)
		w->n = 1;
	for (size_t j = 0; j < vary->n; j++) {
		TRY(aqtg_y_expect(vary->items[j], AQTG_Y_MAP, e));
		TRY(sweep_read_key(vary->items[j], vary->keys[j], w->random, &w->k[j], e));
		if (!w->random && (w->n *= (size_t)w->k[j].count) > SWEEP_MAX_CASES)
			return aqtg_y_error(e, vary, "a grid of more than %d cases", SWEEP_MAX_CASES);
	}
	return sweep_check(p, &p->cases[w->ci].pub, w->k, w->nk, e);
}

/* The texts of copy m's keys. */
static void sweep_values(sweep *w, size_t m, char v[][64])
{
	double t[SWEEP_MAX_KEYS];

	for (size_t j = w->nk; j-- > 0;) {
		if (w->random)
			continue;
		t[j] = w->k[j].count > 1 ? (double)(m % (size_t)w->k[j].count) /
			(double)(w->k[j].count - 1) : 0;
		m /= (size_t)w->k[j].count;
	}
	for (size_t j = 0; j < w->nk; j++) {
		const sweep_key *k = &w->k[j];

		if (w->random)
			t[j] = sweep_draw(&w->seed);
		snprintf(v[j], 64, "%.6g%s%s", k->from + (k->to - k->from) * t[j],
			 k->unit[0] ? " " : "", k->unit);
	}
}

/* Replaces each swept case by its copies, in place: the plan's order. */
static int expand_sweeps(aqtg_plan *p, const aqtg_ynode *sweeps, aqtg_err *e)
{
	sweep *w;
	size_t ns, total = 0, at = 0;
	pcase *cases;
	int rc = 0;

	if (!sweeps)
		return 0;
	TRY(aqtg_y_expect(sweeps, AQTG_Y_SEQ, e));
	ns = sweeps->n;
	if (!(w = aqtg_calloc(ns ? ns : 1, sizeof *w)))
		return aqtg_error(e, AQTG_ENOMEM, "out of memory");
	for (size_t i = 0; rc == 0 && i < ns; i++) {
		rc = sweep_read(p, sweeps->items[i], &w[i], e);
		for (size_t j = 0; rc == 0 && j < i; j++)
			if (w[j].ci == w[i].ci)
				rc = aqtg_y_error(e, aqtg_y_find(sweeps->items[i], "case"), "case '%s' "
						  "is swept twice", p->cases[w[i].ci].pub.id);
		total += w[i].n;
	}
	if (rc == 0 && (total += p->ncases - ns) > SWEEP_MAX_CASES)
		rc = aqtg_y_error(e, sweeps, "the sweeps make %zu cases, more than %d", total,
				  SWEEP_MAX_CASES);
	if (rc < 0 || !ns || !(cases = aqtg_calloc(total, sizeof *cases))) {
		aqtg_free(w);
		return rc < 0 || !ns ? rc : aqtg_error(e, AQTG_ENOMEM, "out of memory");
	}
	for (size_t i = 0; i < p->ncases; i++) {
		size_t s = 0;

		while (s < ns && w[s].ci != i)
			s++;
		if (s == ns) {
			cases[at++] = p->cases[i];
			continue;
		}
		for (size_t m = 0; rc == 0 && m < w[s].n; m++) {
			char v[SWEEP_MAX_KEYS][64];

			sweep_values(&w[s], m, v);
			if ((rc = sweep_copy(&p->cases[i], w[s].k, w[s].nk, v, m, &cases[at], e)) < 0)
				break;
			/* The first copy owns what the copies share. */
			cases[at++].shares = m > 0;
		}
		if (rc < 0)
			break;
	}
	if (rc < 0) {
		for (size_t k = 0; k < at; k++)
			if (cases[k].sweep) {
				aqtg_free(cases[k].set_keys);
				aqtg_free(cases[k].set_values);
				aqtg_free(cases[k].sweep);
			}
		aqtg_free(cases);
		aqtg_free(w);
		return rc;
	}
	/* The swept cases' own arrays of set keys go (their texts are the
	 * plan's document's, which the copies point to). */
	for (size_t s = 0; s < ns; s++) {
		aqtg_free(p->cases[w[s].ci].set_keys);
		aqtg_free(p->cases[w[s].ci].set_values);
	}
	aqtg_free(w);
	aqtg_free(p->cases);
	p->cases = cases;
	p->ncases = total;
	return 0;
}

int aqtg_plan_load(const char *path, aqtg_plan **out, aqtg_err *e)
{
	return aqtg_plan_load_as(path, NULL, out, e);
}

int aqtg_plan_load_as(const char *path, const char *aircraft, aqtg_plan **out, aqtg_err *e)
{
	aqtg_plan *p = aqtg_calloc(1, sizeof *p);
	int rc;

	*out = NULL;
	if (!p || !(p->path = aqtg_strdup(path))) {
		aqtg_free(p);
		return aqtg_error(e, AQTG_ENOMEM, "out of memory");
	}
	p->aircraft_as = aircraft;
	rc = aqtg_ydoc_load(&p->doc, path, e);
	if (rc == 0)
		rc = note_file(p, path, e);
	for (size_t i = 1; rc == 0 && i < aqtg_ydoc_nfiles(p->doc); i++)
		rc = note_file(p, aqtg_ydoc_file(p->doc, i), e);
	if (rc == 0)
		rc = read_plan(p, aqtg_ydoc_root(p->doc), e);
	if (rc == 0)
		rc = check_references(p, aqtg_ydoc_root(p->doc), e);
	if (rc == 0)
		rc = expand_sweeps(p, aqtg_y_find(aqtg_ydoc_root(p->doc), "sweeps"), e);
	if (rc < 0) {
		aqtg_plan_destroy(p);
		return rc;
	}
	*out = p;
	return 0;
}

int aqtg_plan_check(const aqtg_ynode *root, aqtg_err *e)
{
	aqtg_plan *p;
	int rc = aqtg_plan_load(root->file, &p, e);

	aqtg_plan_destroy(p);
	return rc;
}

void aqtg_plan_destroy(aqtg_plan *p)
{
	if (!p)
		return;
	for (size_t i = 0; i < p->ncases; i++) {
		aqtg_free(p->cases[i].set_keys);
		aqtg_free(p->cases[i].set_values);
		aqtg_free(p->cases[i].sweep);
		if (p->cases[i].shares)
			continue;
		aqtg_free(p->cases[i].loops);
		aqtg_free(p->cases[i].plot);
		aqtg_case_inputs_destroy(p->cases[i].inputs);
		aqtg_evals_destroy(p->cases[i].evals);
	}
	aqtg_free(p->cases);
	aqtg_device_destroy(p->device);
	aqtg_library_destroy(p->lib);
	for (size_t i = 0; i < p->nfiles; i++)
		aqtg_free(p->files[i]);
	aqtg_ydoc_destroy(p->doc);
	aqtg_free(p->path);
	aqtg_free(p);
}

const char *aqtg_plan_path(const aqtg_plan *p) { return p->path; }
const char *aqtg_plan_name(const aqtg_plan *p) { return p->name; }
const char *aqtg_plan_title(const aqtg_plan *p) { return p->title; }
const char *aqtg_plan_regulation(const aqtg_plan *p) { return p->regulation; }
const char *aqtg_plan_aircraft(const aqtg_plan *p) { return p->aircraft; }
const char *aqtg_plan_conditions(const aqtg_plan *p) { return p->conditions; }
const char *aqtg_plan_trim_kinds(const aqtg_plan *p) { return p->kinds; }
const char *aqtg_plan_controllers(const aqtg_plan *p) { return p->controllers[0] ? p->controllers : NULL; }
const char *aqtg_plan_gains(const aqtg_plan *p) { return p->controllers[0] ? p->gains : NULL; }
double aqtg_plan_sample_rate(const aqtg_plan *p) { return p->sample_rate; }
const aqtg_device *aqtg_plan_device(const aqtg_plan *p) { return p->device; }
size_t aqtg_plan_ncases(const aqtg_plan *p) { return p->ncases; }
const aqtg_plan_case *aqtg_plan_case_at(const aqtg_plan *p, size_t i) { return &p->cases[i].pub; }
size_t aqtg_plan_nfiles(const aqtg_plan *p) { return p->nfiles; }
const char *aqtg_plan_file(const aqtg_plan *p, size_t i) { return p->files[i]; }
const char *aqtg_plan_sha256(const aqtg_plan *p, size_t i) { return p->sha[i]; }
