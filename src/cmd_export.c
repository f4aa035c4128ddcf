/* SPDX-FileCopyrightText: 2026 The aqtg developers
 * SPDX-License-Identifier: GPL-2.0-or-later */
/* aqtg export RESULTS.h5 CASE [-o FILE.csv]: the time histories of one case
 * as CSV, for the tools that read CSV rather than HDF5.  The format is that
 * of the validation data (validation/c172n-vrdr/ data.csv, read by
 * judge/csv.h): comma-separated, a header row of name[unit], one row per
 * sample; the values are those of the file, in its SI units, written so that
 * they read back to the same double. */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "cmd_util.h"
#include "io/h5read.h"
#include "io/h5results.h"
#include "io/h5write.h"
#include "util/files.h"
#include "util/mem.h"
#include "util/publish.h"

#define SYNOPSIS "RESULTS.h5 CASE [-o FILE.csv] [--signals A,B,...] [-f]"

static void usage(FILE *f)
{
	fprintf(f, "usage: aqtg export " SYNOPSIS "\n\n"
		   "Writes the time histories of one case of a results file as CSV: a header\n"
		   "row of name[unit] (time[s] first, then every signal the case recorded, in\n"
		   "the file's order and SI units), one row per sample; the format of the\n"
		   "validation data (validation/*/data.csv).\n\n"
		   "  -o, --output FILE     write FILE (default, or '-': standard output)\n"
		   "      --signals A,B,... only these signals, in this order (time is always first)\n"
		   "  -f, --force           replace an existing FILE\n"
		   "  -q, --quiet           print errors only\n"
		   "  -v, --verbose         also say what was written\n"
		   "  -h, --help            this help\n\n"
		   "Exit status: 0 written, 2 bad usage, a missing case or signal, or not a\n"
		   "results file, 3 the file could not be written.\n");
}

/* The signals of a case: its 1-D series whose dimension scale is its time,
 * the time first. */
typedef struct table {
	aqtg_h5_series *cols;
	char **names;
	size_t ncols;
} table;

static void table_release(table *t)
{
	for (size_t i = 0; i < t->ncols; i++) {
		aqtg_h5_series_release(&t->cols[i]);
		aqtg_free(t->names[i]);
	}
	aqtg_free(t->cols);
	aqtg_free(t->names);
	memset(t, 0, sizeof *t);
}

static int cases_list(aqtg_h5r *h, char *out, size_t len, aqtg_err *e)
{
	aqtg_h5_names cs;
	size_t pos = 0;
	int rc;

	out[0] = '\0';
	if ((rc = aqtg_h5r_attr_strings(h, "/", "cases", &cs, e)) < 0)
		return rc;
	for (size_t i = 0; i < cs.n && pos < len; i++)
		pos += (size_t)snprintf(out + pos, len - pos, "%s%s", i ? ", " : "", cs.v[i]);
	aqtg_h5_names_release(&cs);
	return 0;
}

/* Adds the dataset name of group if it is a time history of the case (its
 * dimension scale the case's time, as long); if not, an error when must
 * (the user asked for it), else nothing (event_time, a table). */
static int add_signal(aqtg_h5r *h, const char *group, const char *name, table *t, int must,
		      aqtg_err *e)
{
	char path[1400], tpath[1200];
	aqtg_h5_series s;
	aqtg_h5_kind kind;
	int rank, rc;

	snprintf(path, sizeof path, "%s/%s", group, name);
	snprintf(tpath, sizeof tpath, "%s/time", group);
	if ((rc = aqtg_h5r_dataset_info(h, path, &kind, &rank, e)) < 0)
		return rc;
	if (rank != 1 || (kind != AQTG_H5_FLOAT && kind != AQTG_H5_INT))
		return must ? aqtg_error(e, AQTG_EINPUT, "%s is not a time history", path) : 0;
	if ((rc = aqtg_h5r_series(h, path, &s, e)) < 0)
		return rc;
	if (t->ncols && (!s.scale || strcmp(s.scale, tpath) || s.n != t->cols[0].n)) {
		aqtg_h5_series_release(&s);
		return must ? aqtg_error(e, AQTG_EINPUT, "%s is not a time history of %s", path,
					 tpath) : 0;
	}
	if (!(t->names[t->ncols] = aqtg_strdup(name))) {
		aqtg_h5_series_release(&s);
		return aqtg_error(e, AQTG_ENOMEM, "out of memory");
	}
	t->cols[t->ncols++] = s;
	return 0;
}

/* The columns named in signals ("A,B,..."), in that order; time is first
 * whether named or not. */
static int add_named(aqtg_h5r *h, const char *group, const char *id, const char *file,
		     const aqtg_h5_names *ds, const char *signals, table *t, aqtg_err *e)
{
	char name[256];
	int rc = 0;

	for (const char *p = signals; rc == 0 && *p;) {
		size_t n = strcspn(p, ",");
		int found = 0;

		snprintf(name, sizeof name, "%.*s", (int)(n < 255 ? n : 255), p);
		for (size_t i = 0; i < ds->n && !found; i++)
			found = n < 255 && !strcmp(ds->v[i], name);
		if (!found)
			rc = aqtg_error(e, AQTG_EINPUT, "--signals: case '%s' of %s has no signal '%s' "
					"(tools/aqtg-plot --list names them)", id, file, name);
		else if (strcmp(name, "time"))
			rc = add_signal(h, group, name, t, 1, e);
		p += n + (p[n] == ',');
	}
	return rc;
}

static int read_table(aqtg_h5r *h, const char *file, const char *id, const char *signals,
		      table *t, aqtg_err *e)
{
	char group[1100], tpath[1200], list[2048];
	aqtg_h5_names ds = { 0 };
	int rc;

	snprintf(group, sizeof group, "/%.1000s", id);
	snprintf(tpath, sizeof tpath, "%s/time", group);
	if (!id[0] || strchr(id, '/') || aqtg_h5r_exists(h, group, e) != 1) {
		if ((rc = cases_list(h, list, sizeof list, e)) < 0)
			return rc;
		return aqtg_error(e, AQTG_EINPUT, "%s has no case '%s'; it has: %s", file, id, list);
	}
	if (aqtg_h5r_exists(h, tpath, e) != 1)
		return aqtg_error(e, AQTG_EINPUT, "%s: case '%s' has no time history (it was not "
				  "flown: see its status and message)", file, id);
	if ((rc = aqtg_h5r_datasets(h, group, &ds, e)) < 0)
		return rc;
	t->cols = aqtg_calloc(ds.n + 1, sizeof *t->cols);
	t->names = aqtg_calloc(ds.n + 1, sizeof *t->names);
	if (!t->cols || !t->names)
		rc = aqtg_error(e, AQTG_ENOMEM, "out of memory");
	if (rc == 0)
		rc = add_signal(h, group, "time", t, 1, e);
	if (rc == 0 && signals)
		rc = add_named(h, group, id, file, &ds, signals, t, e);
	for (size_t i = 0; rc == 0 && !signals && i < ds.n; i++)
		if (strcmp(ds.v[i], "time"))
			rc = add_signal(h, group, ds.v[i], t, 0, e);
	aqtg_h5_names_release(&ds);
	return rc;
}

/* A name or a unit that would break the format (a comma, a bracket, a
 * quote, a line break) is refused rather than written. */
static int header_check(const table *t, const char *file, aqtg_err *e)
{
	for (size_t j = 0; j < t->ncols; j++) {
		const char *u = t->cols[j].units ? t->cols[j].units : "";

		if (strpbrk(t->names[j], ",[]\"\r\n") || strpbrk(u, ",[]\"\r\n"))
			return aqtg_error(e, AQTG_EINPUT, "%s: signal '%s' (units '%s') cannot be a "
					  "CSV column name[unit]", file, t->names[j], u);
	}
	return 0;
}

static void write_csv(FILE *f, const table *t)
{
	for (size_t j = 0; j < t->ncols; j++) {
		const char *u = t->cols[j].units;

		fprintf(f, "%s%s", j ? "," : "", t->names[j]);
		if (u && u[0])
			fprintf(f, "[%s]", u);
	}
	fputc('\n', f);
	for (size_t i = 0; i < t->cols[0].n; i++) {
		for (size_t j = 0; j < t->ncols; j++) {
			double v = t->cols[j].v[i];

			if (j)
				fputc(',', f);
			/* 17 digits: every double reads back as itself. */
			if (isfinite(v))
				fprintf(f, "%.17g", v);
			else
				fputs(isnan(v) ? "nan" : v > 0 ? "inf" : "-inf", f);
		}
		fputc('\n', f);
	}
}

/* Published (util/publish.h): a failure leaves no half file, and an earlier
 * one as it was. */
static int write_file(const char *out, int force, const table *t, aqtg_err *e)
{
	aqtg_publish p;
	FILE *f;
	int rc;

	if ((rc = aqtg_publish_fopen(&p, out, force, "CSV file", &f, e)) < 0)
		return rc;
	write_csv(f, t);
	return aqtg_publish_fclose(&p, f, e);
}

int aqtg_cmd_export(int argc, char **argv)
{
	static const struct option opts[] = {
		{ "help", no_argument, NULL, 'h' },
		{ "output", required_argument, NULL, 'o' },
		{ "signals", required_argument, NULL, 'S' },
		{ "force", no_argument, NULL, 'f' },
		{ "quiet", no_argument, NULL, 'q' },
		{ "verbose", no_argument, NULL, 'v' },
		{ NULL, 0, NULL, 0 }
	};
	const char *out = NULL, *signals = NULL;
	int c, st, force = 0, rc = 0;
	aqtg_h5r *h = NULL;
	table t = { 0 };
	aqtg_err e;

	aqtg_err_clear(&e);

	while ((c = getopt_long(argc, argv, AQTG_OPTSTRING("ho:fqv"), opts, NULL)) != -1) {
		switch (c) {
		case 'o':
			out = optarg;
			break;
		case 'S':
			signals = optarg;
			break;
		case 'f':
			force = 1;
			break;
		default:
			if ((st = aqtg_cli_common("export", SYNOPSIS, usage, c, argv)) != AQTG_CLI_GO_ON)
				return st;
			break;
		}
	}
	if (argc - optind != 2)
		return aqtg_cli_usage("export", SYNOPSIS, "expected a results file and a case");
	if (out && !strcmp(out, "-"))
		out = NULL;
	if ((out && (rc = aqtg_output_check(out, force, &e)) < 0) ||
	    (rc = aqtg_h5r_open_results(argv[optind], &h, &e)) < 0 ||
	    (rc = read_table(h, argv[optind], argv[optind + 1], signals, &t, &e)) < 0 ||
	    (rc = header_check(&t, argv[optind], &e)) < 0)
		goto done;
	if (out) {
		rc = write_file(out, force, &t, &e);
		if (rc == 0 && aqtg_verbosity >= 2)
			fprintf(stderr, "aqtg export: wrote %s: case %s, %zu signals, %zu rows\n", out,
				argv[optind + 1], t.ncols - 1, t.cols[0].n);
	} else {
		write_csv(stdout, &t);
	}
done:
	if (rc < 0)
		fprintf(stderr, "aqtg export: %s\n", e.msg);
	table_release(&t);
	aqtg_h5r_close(h);
	aqtg_h5_library_close();
	return aqtg_exit_status(rc);
}
