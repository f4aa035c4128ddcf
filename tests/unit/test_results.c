/* SPDX-FileCopyrightText: 2026 The aqtg developers
 * SPDX-License-Identifier: GPL-2.0-or-later */
/* The results file: written, read back through the HDF5 API, and refused
 * over an earlier result without force. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "io/h5read.h"
#include "io/h5write.h"
#include "qtg/results.h"
#include "tap.h"

/* More cases than the writer once kept in its root summary (1024) and more
 * events than it kept of a case (256): all of them are written. */
static void many(const char *dir, const aqtg_run_info *info)
{
	enum { NC = 1500, NEV = 300 };
	static aqtg_case_result c[NC];
	static char ids[NC][16];
	char path[512];
	aqtg_rec *rec;
	aqtg_err e;
	aqtg_h5r *r;
	long long np = -1, nf = -1, nn = -1, partial = -1;

	snprintf(path, sizeof path, "%s/many.h5", dir);
	aqtg_rec_create(1, &rec, &e);
	aqtg_rec_set_signal(rec, 0, "phi", "rad", "roll angle", &e);
	for (int k = 0; k <= 10; k++)
		aqtg_rec_append(rec, 0.5 * k, (double[]){ 0.1 * k }, &e);
	for (int k = 0; k < NEV; k++) {
		char name[32];

		snprintf(name, sizeof name, "e%d", k);
		aqtg_rec_add_event(rec, name, 0.01 * k, &e);
	}
	for (int i = 0; i < NC; i++) {
		snprintf(ids[i], sizeof ids[i], "c%04d", i);
		/* PASS, FAIL, NOT EVALUATED, NOT EVALUATED: 375, 375, 750. */
		c[i] = (aqtg_case_result){ .id = ids[i], .status = AQTG_CASE_OK,
					   .verdict = i % 4 < 2 ? (aqtg_verdict)(i % 4) :
						      AQTG_NOT_EVALUATED };
	}
	c[NC - 1].rec = rec;
	tap_ok(aqtg_results_write(path, 0, info, c, NC, &e) == 0, "a results file of %d cases",
	       NC);
	if (aqtg_h5r_open(path, &r, &e) == 0) {
		aqtg_h5_names ids_read, verdicts, names;
		aqtg_h5_series s;

		aqtg_h5r_attr_strings(r, "/", "cases", &ids_read, &e);
		aqtg_h5r_attr_strings(r, "/", "verdicts", &verdicts, &e);
		tap_ok(ids_read.n == NC && verdicts.n == NC, "cases and verdicts list all %d cases "
		       "(%zu, %zu)", NC, ids_read.n, verdicts.n);
		tap_ok(ids_read.n == NC && !strcmp(ids_read.v[NC - 1], "c1499") &&
		       !strcmp(verdicts.v[1025], "FAIL") && !strcmp(verdicts.v[1027], "NOT EVALUATED"),
		       "the last case and the verdicts past 1024 are right");
		aqtg_h5r_attr_int(r, "/", "n_pass", &np, &e);
		aqtg_h5r_attr_int(r, "/", "n_fail", &nf, &e);
		aqtg_h5r_attr_int(r, "/", "n_not_evaluated", &nn, &e);
		aqtg_h5r_attr_int(r, "/", "partial", &partial, &e);
		tap_ok(np == 375 && nf == 375 && nn == 750, "n_pass, n_fail, n_not_evaluated count "
		       "every case: %lld %lld %lld", np, nf, nn);
		tap_ok(partial == 0, "a run's file is not partial");
		tap_ok(aqtg_h5r_series(r, "/c1499/event_time", &s, &e) == 0 && s.n == NEV &&
		       fabs(s.v[NEV - 1] - 0.01 * (NEV - 1)) < 1e-12, "all %d events of a case "
		       "(%zu)", NEV, s.n);
		aqtg_h5_series_release(&s);
		aqtg_h5r_attr_strings(r, "/c1499/event_time", "names", &names, &e);
		tap_ok(names.n == NEV && !strcmp(names.v[NEV - 1], "e299"), "with their names");
		aqtg_h5_names_release(&names);
		aqtg_h5_names_release(&ids_read);
		aqtg_h5_names_release(&verdicts);
		aqtg_h5r_close(r);
	} else
		tap_ok(0, "open: %s", e.msg);
	aqtg_rec_destroy(rec);
	unlink(path);
}

/* The summary as aqtg merge writes it: partial, and a verdict it cannot
 * count refused. */
static void summary(const char *dir)
{
	static const char *const ids[] = { "a", "b" }, *const v[] = { "PASS", "FAIL" };
	static const char *const ms[] = { "2/3" }, *const mc[] = { "c", "d" };
	static const char *const bad[] = { "PASS", "passed" };
	char path[512];
	aqtg_h5w *w;
	aqtg_h5r *r;
	aqtg_err e;
	long long partial = -1;

	snprintf(path, sizeof path, "%s/summary.h5", dir);
	aqtg_h5w_create(path, 1, &w, &e);
	tap_ok(aqtg_results_write_summary(w, &(aqtg_results_summary){ 2, ids, v, 1, ms, 2, mc },
					  &e) == 0, "a partial summary");
	aqtg_h5w_commit(w, &e);
	aqtg_h5w_destroy(w);
	if (aqtg_h5r_open(path, &r, &e) == 0) {
		aqtg_h5_names l;

		aqtg_h5r_attr_int(r, "/", "partial", &partial, &e);
		tap_ok(partial == 1, "partial = 1");
		aqtg_h5r_attr_strings(r, "/", "missing_cases", &l, &e);
		tap_ok(l.n == 2 && !strcmp(l.v[1], "d"), "the missing cases");
		aqtg_h5_names_release(&l);
		aqtg_h5r_attr_strings(r, "/", "missing_shards", &l, &e);
		tap_ok(l.n == 1 && !strcmp(l.v[0], "2/3"), "the missing shards");
		aqtg_h5_names_release(&l);
		aqtg_h5r_close(r);
	}
	aqtg_h5w_create(path, 1, &w, &e);
	tap_ok(aqtg_results_write_summary(w, &(aqtg_results_summary){ .n = 2, .ids = ids,
									.verdicts = bad }, &e) ==
	       AQTG_EINPUT && strstr(e.msg, "case 'b'") && strstr(e.msg, "'passed'"),
	       "an unknown verdict is refused, named: %s", e.msg);
	aqtg_h5w_destroy(w);
	unlink(path);
}

int main(void)
{
	char dir[] = "/tmp/aqtg-results-XXXXXX", path[512];
	static const char *const xn[] = { "u", "theta" }, *const xu[] = { "m/s", "rad" };
	static const char *const files[] = { "plan.yaml", "aircraft.yaml" };
	static const char *const shas[] = { "00", "11" };
	const double x0[] = { 70, 0.05 };
	aqtg_rec *rec;
	aqtg_err e;
	aqtg_case_result c[2];
	aqtg_run_info info = { "0.1.0", NULL, "plan.yaml", "test plan", "pa34", 2, files, shas, 50,
			       "Plan title", "14 CFR Part 60, Level 5", NULL, 0, NULL, 0, 0 };
	aqtg_h5r *r;

	if (!mkdtemp(dir))
		return 1;
	snprintf(path, sizeof path, "%s/run.h5", dir);
	aqtg_rec_create(2, &rec, &e);
	aqtg_rec_set_signal(rec, 0, "phi", "rad", "roll angle", &e);
	aqtg_rec_set_signal(rec, 1, "ias", "m/s", "indicated airspeed", &e);
	for (int k = 0; k <= 500; k++)
		aqtg_rec_append(rec, 0.02 * k, (double[]){ sin(0.02 * k), 50 + k }, &e);
	aqtg_rec_add_event(rec, "wheel neutralised", 3.5, &e);
	memset(c, 0, sizeof c);
	c[0] = (aqtg_case_result){ .id = "2d(3)", .test = "2d(3)", .title = "Roll response",
				   .condition = "approach", .status = AQTG_CASE_OK,
				   .trim_x = { 2, xn, xu, x0 }, .trim_u = { 0, NULL, NULL, NULL },
				   .trim_y = { 0, NULL, NULL, NULL }, .rec = rec,
				   .objective = "the bank", .procedure = "" };
	c[1] = (aqtg_case_result){ .id = "2c(8)-landing", .title = "Stall warning",
				   .condition = "landing", .status = AQTG_CASE_TRIM_FAILED,
				   .message = "throttle at 100 %" };
	tap_ok(aqtg_results_write(path, 0, &info, c, 2, &e) == 0, "a results file of two cases");
	if (aqtg_h5r_open(path, &r, &e) == 0) {
		aqtg_h5_names g;
		aqtg_h5_series s;
		char *status = NULL;

		aqtg_h5r_groups(r, "/", &g, &e);
		tap_ok(g.n == 2 && !strcmp(g.v[0], "2d(3)") && !strcmp(g.v[1], "2c(8)-landing"),
		       "cases in plan order");
		aqtg_h5_names_release(&g);
		aqtg_h5r_attr_string(r, "/2c(8)-landing", "status", &status, &e);
		tap_str(status, "trim failed", "the status of a case that did not trim");
		free(status);
		aqtg_h5r_attr_string(r, "/", "regulation", &status, &e);
		tap_str(status, "14 CFR Part 60, Level 5", "the plan's regulation, for the report");
		free(status);
		aqtg_h5r_attr_string(r, "/2d(3)", "objective", &status, &e);
		tap_str(status, "the bank", "a case's objective, for the report");
		free(status);
		tap_ok(aqtg_h5r_attr_string(r, "/2c(8)-landing", "objective", &status, &e) < 0,
		       "no objective attribute when the case has none");
		tap_ok(aqtg_h5r_series(r, "/2d(3)/ias", &s, &e) == 0 && s.n == 501 && s.v[500] == 550,
		       "a signal reads back");
		tap_str(s.units, "m/s", "with its units");
		aqtg_h5_series_release(&s);
		tap_ok(aqtg_h5r_series(r, "/2d(3)/trim/states", &s, &e) == 0 && s.n == 2 &&
		       s.v[0] == 70, "the trim states read back");
		aqtg_h5_series_release(&s);
		tap_ok(aqtg_h5r_exists(r, "/2d(3)/event_time", &e) == 1, "events written");
		aqtg_h5r_close(r);
	} else
		tap_ok(0, "open: %s", e.msg);
	tap_ok(aqtg_results_write(path, 0, &info, c, 1, &e) == AQTG_EINPUT,
	       "an earlier result is not replaced without force");
	tap_ok(aqtg_results_write(path, 1, &info, c, 1, &e) == 0, "with force it is");
	aqtg_rec_destroy(rec);
	unlink(path);
	many(dir, &info);
	summary(dir);
	rmdir(dir);
	aqtg_h5_library_close();
	return tap_done();
}
