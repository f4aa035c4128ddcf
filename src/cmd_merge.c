/* SPDX-FileCopyrightText: 2026 The aqtg developers
 * SPDX-License-Identifier: GPL-2.0-or-later */
/* aqtg merge OUT SHARD...: joins the shard files of one plan (aqtg run
 * --shard K/N) into one results file, as if the plan had been run whole.
 * Everything is copied through the reader and the writer, so the merged file
 * has the writer's layout: the same calls give the same file.  The root
 * summary is recounted from the merged cases, never copied from a shard, and
 * a set of shards that is not the whole run is refused (or, if asked, marked
 * partial): a merged file cannot claim more than it holds. */
#include <errno.h>
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cmd.h"
#include "cmd_util.h"
#include "io/h5copy.h"
#include "io/h5read.h"
#include "io/h5results.h"
#include "io/h5write.h"
#include "qtg/results.h"
#include "util/files.h"
#include "util/mem.h"

typedef struct shard {
	const char *path;
	aqtg_h5r *r;
	aqtg_h5_names cases;      /* the root attribute cases: its groups */
	aqtg_h5_names files;      /* input_files */
	aqtg_h5_names sha;        /* input_sha256, one per file */
	aqtg_h5_names given;      /* plan_cases: the cases of the whole run */
	long long k, n;           /* shard_index, shard_count */
} shard;

/* One case of the merged file: the group id of shards[shard]. */
typedef struct entry {
	size_t shard;
	const char *id;
	size_t pos;               /* its place among the run's cases */
} entry;

typedef struct merge {
	shard *shards;
	size_t nshards;
	entry *cases;
	size_t ncases;
	int allow_partial;
	int link;                 /* --link: cases linked, not copied */
	/* With --allow-partial, what is missing; NULL-terminated lists. */
	char **missing_shards;
	const char **missing_cases;
	size_t nmissing_shards, nmissing_cases;
	char order[AQTG_ERR_MSG_MAX + 256];   /* how the cases were ordered, for the summary */
} merge;

#define TRY(x) do { if ((rc = (x)) < 0) return rc; } while (0)

/* The one line of a usage error (cmd_util.h). */
#define SYNOPSIS "OUT.h5 SHARD.h5... [--link] [--allow-partial] [-f]"

static void usage(FILE *f)
{
	fprintf(f, "usage: aqtg merge OUT.h5 SHARD.h5... [--link] [--allow-partial] [--force]\n\n"
		   "Join the shard files of one test plan (aqtg run --shard K/N) into one results\n"
		   "file OUT.h5, as if the plan had been run whole: the cases in the plan's\n"
		   "order, every attribute and dataset copied, and the root summary (cases,\n"
		   "verdicts, n_pass, n_fail, n_not_evaluated) counted again from the merged\n"
		   "cases.  Refused, with nothing written: shards of different input files\n"
		   "(SHA-256), plans, case lists or aqtg versions, of different N, a shard K\n"
		   "given twice, a case in two shards, and a set with a shard missing (the\n"
		   "message names the missing shards and their cases).  The folder of OUT.h5 is\n"
		   "created if missing.\n\n"
		   "      --link           link each case to its shard (HDF5 external links)\n"
		   "                       instead of copying it: OUT.h5 is small and made at\n"
		   "                       once, but needs the shards beside it as they are\n"
		   "                       (their paths are kept relative to OUT.h5's folder;\n"
		   "                       aqtg refuses the file if a shard is gone or changed)\n"
		   "      --allow-partial  merge the shards there are: OUT.h5 then has partial = 1\n"
		   "                       and names the missing shards and cases (a warning\n"
		   "                       says so); its report says the QTG is partial\n"
		   "  -f, --force          replace OUT.h5 if it exists\n"
		   "  -q, --quiet          print errors and warnings only\n"
		   "  -v, --verbose        also each shard, its share and its cases\n"
		   "  -h, --help           show this help\n\n"
		   "Exit status: 0 merged (partial only with --allow-partial), 2 bad usage or\n"
		   "input (nothing is written), 3 internal error.\n");
}

/* ---- checks ---- */

/* Which shard of which run a file is: a partial merge, or a file of an aqtg
 * that did not record it, cannot be checked for completeness. */
static int read_share(shard *s, aqtg_err *e)
{
	static const char *const share[] = { "shard_index", "shard_count", "plan_cases",
					     "plan_sha256" };
	long long partial = 0;
	int rc;

	TRY(aqtg_h5r_has_attr(s->r, "/", "partial", e));
	if (rc)
		TRY(aqtg_h5r_attr_int(s->r, "/", "partial", &partial, e));
	if (partial)
		return aqtg_error(e, AQTG_EINPUT, "%s is a partial merge (it has partial = 1): "
				  "merge the shards themselves", s->path);
	for (size_t i = 0; i < sizeof share / sizeof share[0]; i++)
		if ((rc = aqtg_h5r_has_attr(s->r, "/", share[i], e)) <= 0)
			break;
	if (rc < 0)
		return rc;
	if (rc == 0)
		return aqtg_error(e, AQTG_EINPUT, "%s does not say which shard of which run it is "
				  "(no root attribute shard_index, shard_count, plan_cases or "
				  "plan_sha256: an earlier aqtg wrote it): fly its plan again",
				  s->path);
	TRY(aqtg_h5r_attr_int(s->r, "/", "shard_index", &s->k, e));
	TRY(aqtg_h5r_attr_int(s->r, "/", "shard_count", &s->n, e));
	TRY(aqtg_h5r_attr_strings(s->r, "/", "plan_cases", &s->given, e));
	if (s->n < 1 || s->k < 1 || s->k > s->n)
		return aqtg_error(e, AQTG_EINPUT, "%s: shard_index %lld and shard_count %lld: "
				  "expected 1 <= shard_index <= shard_count", s->path, s->k, s->n);
	return 0;
}

/* A shard: a results file with its inputs and their digests. */
static int open_shard(shard *s, aqtg_err *e)
{
	int rc;

	TRY(aqtg_h5r_open_results(s->path, &s->r, e));
	TRY(aqtg_h5r_read_once(s->r, e));
	TRY(aqtg_h5r_attr_strings(s->r, "/", "cases", &s->cases, e));
	TRY(aqtg_h5r_attr_strings(s->r, "/", "input_files", &s->files, e));
	TRY(aqtg_h5r_attr_strings(s->r, "/", "input_sha256", &s->sha, e));
	if (s->sha.n != s->files.n)
		return aqtg_error(e, AQTG_EINPUT, "%s: %zu input files but %zu SHA-256 sums",
				  s->path, s->files.n, s->sha.n);
	for (size_t i = 0; i < s->cases.n; i++)
		if ((rc = aqtg_h5r_exists(s->r, s->cases.v[i], e)) <= 0)
			return rc < 0 ? rc : aqtg_error(e, AQTG_EINPUT, "%s: case '%s' is listed in "
							"the attribute cases but has no group",
							s->path, s->cases.v[i]);
	return read_share(s, e);
}

/* The shards' inputs, file by file: the plan lists them in a fixed order,
 * so the same inputs give the same list (paths may differ if the shards ran
 * from different folders; the contents may not). */
static int same_inputs(const shard *a, const shard *b, aqtg_err *e)
{
	if (a->files.n != b->files.n)
		return aqtg_error(e, AQTG_EINPUT, "%s was made from %zu input files, %s from %zu: "
				  "the shards must come from the same inputs", b->path, b->files.n,
				  a->path, a->files.n);
	for (size_t i = 0; i < a->files.n; i++)
		if (strcmp(a->sha.v[i], b->sha.v[i]))
			return aqtg_error(e, AQTG_EINPUT, "%s: the input file %s differs from the "
					  "one of %s (SHA-256 %.12s... instead of %.12s...): the "
					  "shards must come from the same inputs", b->path,
					  b->files.v[i], a->path, b->sha.v[i], a->sha.v[i]);
	return 0;
}

/* Root attributes that differ between the shards of one run: the summary
 * (recounted), the shard's place (checked as a set), and what may differ
 * without changing a number (the time, the paths as given; the inputs'
 * contents are checked by same_inputs). */
static int per_shard(const char *name)
{
	static const char *const own[] = { "created", "plan", "input_files", "input_sha256",
					   "cases", "verdicts", "n_pass", "n_fail",
					   "n_not_evaluated", "n_no_generic_range", "n_outside_envelope", "partial",
					   "missing_shards",
					   "missing_cases", "shard_index", "shard_count",
					   "plan_cases", "linked_shards", "linked_shards_created",
					   NULL };

	for (size_t i = 0; own[i]; i++)
		if (!strcmp(name, own[i]))
			return 1;
	return 0;
}

/* An attribute as text, to compare it whatever it holds: strings joined by
 * a unit separator, numbers with every digit.  *out is the caller's. */
static int attr_text(aqtg_h5r *r, const char *name, char **out, aqtg_err *e)
{
	aqtg_h5_kind kind;
	aqtg_h5_names l = { NULL, 0 };
	double *v = NULL;
	size_t count, len = 0, size;
	int rank, rc;

	*out = NULL;
	TRY(aqtg_h5r_attr_info(r, "/", name, &kind, &count, e));
	TRY(aqtg_h5r_attr_rank(r, "/", name, &rank, e));
	if (kind == AQTG_H5_STRING && rank == 0) {
		return aqtg_h5r_attr_string(r, "/", name, out, e);
	} else if (kind == AQTG_H5_STRING) {
		TRY(aqtg_h5r_attr_strings(r, "/", name, &l, e));
		size = 1;
		for (size_t i = 0; i < l.n; i++)
			size += strlen(l.v[i]) + 1;
	} else if (kind != AQTG_H5_OTHER) {
		TRY(aqtg_h5r_attr_doubles(r, "/", name, &v, &count, e));
		size = 32 * count + 1;
	} else
		return aqtg_error(e, AQTG_EINPUT, "the root attribute '%s' is neither text nor "
				  "numbers", name);
	if (!(*out = aqtg_malloc(size)))
		rc = aqtg_error(e, AQTG_ENOMEM, "out of memory");
	else {
		(*out)[0] = '\0';
		for (size_t i = 0; i < l.n; i++)
			len += (size_t)snprintf(*out + len, size - len, "%s\x1f", l.v[i]);
		for (size_t i = 0; v && i < count; i++)
			len += (size_t)snprintf(*out + len, size - len, "%.17g ", v[i]);
	}
	aqtg_h5_names_release(&l);
	aqtg_free(v);
	return rc;
}

/* Every root attribute that is the run's, not the shard's, is the same in
 * b as in a: a shard of another aqtg version, or another plan title, is
 * refused rather than merged under the first shard's name. */
static int same_root(const shard *a, const shard *b, aqtg_err *e)
{
	aqtg_h5_names la, lb;
	char *x = NULL, *y = NULL;
	int rc;

	TRY(aqtg_h5r_attrs(a->r, "/", &la, e));
	if ((rc = aqtg_h5r_attrs(b->r, "/", &lb, e)) < 0) {
		aqtg_h5_names_release(&la);
		return rc;
	}
	for (size_t pass = 0; pass < 2 && rc == 0; pass++) {
		const aqtg_h5_names *l = pass ? &lb : &la;
		const shard *other = pass ? a : b;

		for (size_t i = 0; i < l->n && rc == 0; i++) {
			if (per_shard(l->v[i]))
				continue;
			if ((rc = aqtg_h5r_has_attr(other->r, "/", l->v[i], e)) == 0)
				rc = aqtg_error(e, AQTG_EINPUT, "%s has the root attribute %s, %s has "
						"not: the shards must come from one run",
						pass ? b->path : a->path, l->v[i], other->path);
			else if (rc > 0)
				rc = 0;
		}
	}
	for (size_t i = 0; i < la.n && rc == 0; i++) {
		if (per_shard(la.v[i]))
			continue;
		if ((rc = attr_text(a->r, la.v[i], &x, e)) == 0 &&
		    (rc = attr_text(b->r, la.v[i], &y, e)) == 0 && strcmp(x, y))
			rc = aqtg_error(e, AQTG_EINPUT, "%s and %s differ in the root attribute %s "
					"('%.60s' and '%.60s'): the shards must come from one run",
					a->path, b->path, la.v[i], x, y);
		aqtg_free(x);
		aqtg_free(y);
		x = y = NULL;
	}
	aqtg_h5_names_release(&la);
	aqtg_h5_names_release(&lb);
	return rc;
}

/* OUT must not be one of the shards: it is replaced only once all are read,
 * but a mistyped command line should not cost a shard. */
static int out_is_shard(const char *out, const merge *m, aqtg_err *e)
{
	struct stat so, ss;

	if (stat(out, &so) < 0)
		return 0;
	for (size_t i = 0; i < m->nshards; i++)
		if (stat(m->shards[i].path, &ss) == 0 && ss.st_dev == so.st_dev &&
		    ss.st_ino == so.st_ino)
			return aqtg_error(e, AQTG_EINPUT, "%s is also a shard to merge", out);
	return 0;
}

static int by_id(const void *a, const void *b)
{
	const entry *x = a, *y = b;
	int c = strcmp(x->id, y->id);

	return c ? c : (x->shard > y->shard) - (x->shard < y->shard);
}

/* Every case of every shard, in shard order; a case in two shards refused
 * (found by sorting: a run may have any number of cases). */
static int collect(merge *m, aqtg_err *e)
{
	size_t n = 0;
	entry *sorted;
	int rc = 0;

	for (size_t i = 0; i < m->nshards; i++)
		n += m->shards[i].cases.n;
	m->cases = aqtg_calloc(n ? n : 1, sizeof *m->cases);
	sorted = aqtg_calloc(n ? n : 1, sizeof *sorted);
	if (!m->cases || !sorted) {
		aqtg_free(sorted);
		return aqtg_error(e, AQTG_ENOMEM, "out of memory");
	}
	for (size_t i = 0; i < m->nshards; i++)
		for (size_t k = 0; k < m->shards[i].cases.n; k++) {
			m->cases[m->ncases] = (entry){ i, m->shards[i].cases.v[k], m->ncases };
			m->ncases++;
		}
	memcpy(sorted, m->cases, n * sizeof *sorted);
	qsort(sorted, n, sizeof *sorted, by_id);
	for (size_t j = 1; j < n && rc == 0; j++)
		if (!strcmp(sorted[j - 1].id, sorted[j].id))
			rc = aqtg_error(e, AQTG_EINPUT, "case '%s' is in both %s and %s", sorted[j].id,
					m->shards[sorted[j - 1].shard].path,
					m->shards[sorted[j].shard].path);
	aqtg_free(sorted);
	return rc;
}

/* ---- the set of shards ---- */

static int same_names(const aqtg_h5_names *a, const aqtg_h5_names *b)
{
	if (a->n != b->n)
		return 0;
	for (size_t i = 0; i < a->n; i++)
		if (strcmp(a->v[i], b->v[i]))
			return 0;
	return 1;
}

/* A shard holds exactly its share of the run's cases, in their order: every
 * N-th from the K-th, as aqtg run deals them.  Each case then has its place
 * in the run. */
static int holds_its_share(const shard *s, size_t index, merge *m, aqtg_err *e)
{
	size_t k = (size_t)s->k - 1, n = (size_t)s->n, want = 0;

	for (size_t i = k; i < s->given.n; i += n)
		want++;
	if (want != s->cases.n)
		return aqtg_error(e, AQTG_EINPUT, "%s holds %zu cases, but shard %lld/%lld of its "
				  "%zu plan_cases has %zu", s->path, s->cases.n, s->k, s->n,
				  s->given.n, want);
	for (size_t j = 0; j < s->cases.n; j++)
		if (strcmp(s->cases.v[j], s->given.v[k + j * n]))
			return aqtg_error(e, AQTG_EINPUT, "%s: case %zu is '%s', but shard %lld/%lld of "
					  "its plan_cases has '%s' there", s->path, j + 1,
					  s->cases.v[j], s->k, s->n, s->given.v[k + j * n]);
	for (size_t i = 0; i < m->ncases; i++)
		if (m->cases[i].shard == index) {
			size_t j = 0;

			/* The entries of a shard are its cases in order (collect). */
			while (i + j < m->ncases && m->cases[i + j].shard == index) {
				m->cases[i + j].pos = k + j * n;
				j++;
			}
			break;
		}
	return 0;
}

/* "K/N (3 cases: a, b, c)" lists, cut to the message's size. */
static void list_missing(const merge *m, char *buf, size_t size)
{
	size_t len = 0, shown = 0;

	buf[0] = '\0';
	for (size_t i = 0; i < m->nmissing_shards && len < size; i++)
		len += (size_t)snprintf(buf + len, size - len, "%s%s", i ? ", " : "",
					m->missing_shards[i]);
	if (len < size)
		len += (size_t)snprintf(buf + len, size - len, " (%zu case%s%s", m->nmissing_cases,
					m->nmissing_cases == 1 ? "" : "s",
					m->nmissing_cases ? ": " : ")");
	for (size_t i = 0; i < m->nmissing_cases && len + 80 < size; i++, shown++)
		len += (size_t)snprintf(buf + len, size - len, "%s%s", i ? ", " : "",
					m->missing_cases[i]);
	if (m->nmissing_cases && len < size)
		snprintf(buf + len, size - len, shown < m->nmissing_cases ? ", and %zu more)" : ")",
			 m->nmissing_cases - shown);
}

/* Which shards of the run no file was given for, and their cases. */
static int find_missing(merge *m, const char *seen, aqtg_err *e)
{
	const shard *s = &m->shards[0];
	size_t n = (size_t)s->n;

	m->missing_shards = aqtg_calloc(n + 1, sizeof *m->missing_shards);
	m->missing_cases = aqtg_calloc(s->given.n + 1, sizeof *m->missing_cases);
	if (!m->missing_shards || !m->missing_cases)
		return aqtg_error(e, AQTG_ENOMEM, "out of memory");
	for (size_t k = 0; k < n; k++) {
		char name[48];

		if (seen[k])
			continue;
		snprintf(name, sizeof name, "%zu/%zu", k + 1, n);
		if (!(m->missing_shards[m->nmissing_shards++] = aqtg_strdup(name)))
			return aqtg_error(e, AQTG_ENOMEM, "out of memory");
	}
	for (size_t i = 0; i < s->given.n; i++)
		if (!seen[i % n])
			m->missing_cases[m->nmissing_cases++] = s->given.v[i];
	return 0;
}

/* The shards are the whole run: one N, one case list, every K once.  A
 * missing shard is refused unless --allow-partial, and then noted. */
static int check_set(merge *m, aqtg_err *e)
{
	const shard *a = &m->shards[0];
	char *seen, list[AQTG_ERR_MSG_MAX - 200];
	int rc = 0;

	for (size_t i = 1; i < m->nshards; i++) {
		const shard *b = &m->shards[i];

		if (b->n != a->n)
			return aqtg_error(e, AQTG_EINPUT, "%s is shard %lld of %lld, %s is shard %lld "
					  "of %lld: the shards must come from one split of the run",
					  a->path, a->k, a->n, b->path, b->k, b->n);
		if (!same_names(&a->given, &b->given))
			return aqtg_error(e, AQTG_EINPUT, "%s and %s were given different cases (their "
					  "plan_cases differ: another --only?): the shards must "
					  "come from one run", a->path, b->path);
	}
	if (!(seen = aqtg_calloc((size_t)a->n, 1)))
		return aqtg_error(e, AQTG_ENOMEM, "out of memory");
	for (size_t i = 0; i < m->nshards && rc == 0; i++) {
		const shard *s = &m->shards[i];

		if (seen[s->k - 1]) {
			size_t j = 0;

			while (m->shards[j].k != s->k)
				j++;
			rc = aqtg_error(e, AQTG_EINPUT, "shard %lld/%lld is given twice: %s and %s",
					s->k, s->n, m->shards[j].path, s->path);
		} else {
			seen[s->k - 1] = 1;
			rc = holds_its_share(s, i, m, e);
		}
	}
	if (rc == 0)
		rc = find_missing(m, seen, e);
	aqtg_free(seen);
	if (rc < 0 || !m->nmissing_shards)
		return rc;
	if (m->allow_partial)
		return 0;
	list_missing(m, list, sizeof list);
	return aqtg_error(e, AQTG_EINPUT, "shard%s %s %s missing: merge all %lld shards, or give "
			  "--allow-partial for a file marked partial",
			  m->nmissing_shards == 1 ? "" : "s", list,
			  m->nmissing_shards == 1 ? "is" : "are", a->n);
}

/* ---- writing ---- */

static int by_pos(const void *a, const void *b)
{
	const entry *x = a, *y = b;

	return (x->pos > y->pos) - (x->pos < y->pos);
}

/* Root attributes the merge writes itself, from the merged cases. */
static int recounted(const char *name)
{
	static const char *const own[] = { "cases", "verdicts", "n_pass", "n_fail",
					   "n_not_evaluated", "n_no_generic_range", "n_outside_envelope", "partial",
					   "missing_shards",
					   "missing_cases", "shard_index", "shard_count",
					   "linked_shards", "linked_shards_created", NULL };

	for (size_t i = 0; own[i]; i++)
		if (!strcmp(name, own[i]))
			return 1;
	return 0;
}

/* The summary of the merged cases: each one's verdict as its own group
 * says it, whatever the shard's summary said. */
static int write_summary(const merge *m, aqtg_h5w *w, aqtg_err *e)
{
	const char **ids = aqtg_calloc(m->ncases + 1, sizeof *ids);
	char **verdicts = aqtg_calloc(m->ncases + 1, sizeof *verdicts);
	char **statuses = aqtg_calloc(m->ncases + 1, sizeof *statuses);
	int rc = 0;

	if (!ids || !verdicts || !statuses)
		rc = aqtg_error(e, AQTG_ENOMEM, "out of memory");
	for (size_t i = 0; i < m->ncases && rc == 0; i++) {
		const shard *s = &m->shards[m->cases[i].shard];
		char group[4096];

		ids[i] = m->cases[i].id;
		snprintf(group, sizeof group, "/%s", ids[i]);
		if ((rc = aqtg_h5r_attr_string(s->r, group, "verdict", &verdicts[i], e)) < 0 ||
		    (rc = aqtg_h5r_attr_string(s->r, group, "status", &statuses[i], e)) < 0)
			aqtg_error_wrap(e, "%s: case '%s'", s->path, ids[i]);
	}
	if (rc == 0 && !m->nmissing_shards) {
		/* All the run's cases: the file of a run of the whole plan. */
		if ((rc = aqtg_h5w_attr_int(w, "/", "shard_index", 1, e)) == 0)
			rc = aqtg_h5w_attr_int(w, "/", "shard_count", 1, e);
	}
	if (rc == 0) {
		aqtg_results_summary sum = {
			.n = m->ncases, .ids = ids, .verdicts = (const char *const *)verdicts,
			.nmissing_shards = m->nmissing_shards,
			.missing_shards = (const char *const *)m->missing_shards,
			.nmissing_cases = m->nmissing_cases, .missing_cases = m->missing_cases,
			.statuses = (const char *const *)statuses
		};

		rc = aqtg_results_write_summary(w, &sum, e);
	}
	for (size_t i = 0; verdicts && i < m->ncases; i++)
		aqtg_free(verdicts[i]);
	for (size_t i = 0; statuses && i < m->ncases; i++)
		aqtg_free(statuses[i]);
	aqtg_free(verdicts);
	aqtg_free(statuses);
	aqtg_free(ids);
	return rc;
}

/* The root attributes of the first shard but the summary, then the summary
 * of the merged cases. */
static int write_root(const merge *m, aqtg_h5w *w, aqtg_err *e)
{
	int rc;

	TRY(aqtg_h5_copy_attrs(m->shards[0].r, "/", w, recounted, e));
	return write_summary(m, w, e);
}

/* mkdir -p of the folder of path: a merge into results/ should not fail
 * for want of the folder. */
static int make_parent(const char *path, aqtg_err *e)
{
	char buf[4096];
	const char *slash = strrchr(path, '/');
	size_t n = slash ? (size_t)(slash - path) : 0;

	if (n == 0)
		return 0;
	if (n >= sizeof buf)
		return aqtg_error(e, AQTG_EINPUT, "%s: the path is too long", path);
	memcpy(buf, path, n);
	buf[n] = '\0';
	for (size_t i = 1; i <= n; i++)
		if (buf[i] == '/' || buf[i] == '\0') {
			char c = buf[i];

			buf[i] = '\0';
			/* A file in the way is aqtg_output_check's to name. */
			if (mkdir(buf, 0777) < 0 && errno != EEXIST && errno != ENOTDIR)
				return aqtg_error(e, AQTG_EIO, "cannot create the folder %s for %s: %s",
						  buf, path, strerror(errno));
			buf[i] = c;
		}
	return 0;
}

/* Each shard's path from OUT's folder (what its cases' links hold), and
 * the root attributes by which a reader knows the shards are still the
 * ones merged: their paths, and each one's creation time (with the
 * plan's SHA-256, shard index and count that the reader checks too). */
static int write_links(const merge *m, const char *out, aqtg_h5w *w, char **rel,
		       aqtg_err *e)
{
	char **created = aqtg_calloc(m->nshards + 1, sizeof *created);
	int rc = 0;

	if (!created)
		rc = aqtg_error(e, AQTG_ENOMEM, "out of memory");
	for (size_t i = 0; i < m->nshards && rc == 0; i++) {
		char buf[4096];

		if ((rc = aqtg_path_from(out, m->shards[i].path, buf, sizeof buf, e)) == 0 &&
		    !(rel[i] = aqtg_strdup(buf)))
			rc = aqtg_error(e, AQTG_ENOMEM, "out of memory");
		if (rc == 0)
			rc = aqtg_h5r_attr_string(m->shards[i].r, "/", "created", &created[i], e);
	}
	if (rc == 0)
		rc = aqtg_h5w_attr_strings(w, "/", "linked_shards", (const char *const *)rel,
					   m->nshards, e);
	if (rc == 0)
		rc = aqtg_h5w_attr_strings(w, "/", "linked_shards_created",
					   (const char *const *)created, m->nshards, e);
	for (size_t i = 0; created && i < m->nshards; i++)
		aqtg_free(created[i]);
	aqtg_free(created);
	return rc;
}

static int write_merged(const merge *m, const char *out, int force, aqtg_err *e)
{
	char **rel = NULL;
	aqtg_h5w *w;
	int rc;

	TRY(aqtg_h5w_create(out, force, &w, e));
	rc = write_root(m, w, e);
	if (rc == 0 && m->link) {
		if (!(rel = aqtg_calloc(m->nshards + 1, sizeof *rel)))
			rc = aqtg_error(e, AQTG_ENOMEM, "out of memory");
		else
			rc = write_links(m, out, w, rel, e);
	}
	for (size_t i = 0; i < m->ncases && rc == 0; i++) {
		char src[4096];

		snprintf(src, sizeof src, "/%s", m->cases[i].id);
		if (m->link)
			rc = aqtg_h5_link_group(w, m->cases[i].id, rel[m->cases[i].shard], src, e);
		else
			rc = aqtg_h5_copy_group(m->shards[m->cases[i].shard].r, src, w,
						m->cases[i].id, e);
	}
	for (size_t i = 0; rel && i < m->nshards; i++)
		aqtg_free(rel[i]);
	aqtg_free(rel);
	if (rc == 0)
		rc = aqtg_h5w_commit(w, e);
	aqtg_h5w_destroy(w);
	return rc;
}

static int check_shards(merge *m, const char *out, aqtg_err *e)
{
	int rc;

	for (size_t i = 0; i < m->nshards; i++)
		TRY(open_shard(&m->shards[i], e));
	for (size_t i = 1; i < m->nshards; i++) {
		TRY(same_inputs(&m->shards[0], &m->shards[i], e));
		TRY(same_root(&m->shards[0], &m->shards[i], e));
	}
	TRY(out_is_shard(out, m, e));
	TRY(collect(m, e));
	return check_set(m, e);
}

static int do_merge(merge *m, const char *out, int force, aqtg_err *e)
{
	char *plan = NULL;
	int rc;

	/* Refuse a taken name before reading anything (the writer checks again). */
	if (!force && access(out, F_OK) == 0)
		return aqtg_error(e, AQTG_EINPUT, "%s exists: give --force to replace it", out);
	TRY(check_shards(m, out, e));
	/* The folder is made once the set is known to merge; then OUT is
	 * checked as any output is, before the writing. */
	TRY(make_parent(out, e));
	TRY(aqtg_output_check(out, force, e));
	qsort(m->cases, m->ncases, sizeof *m->cases, by_pos);
	TRY(aqtg_h5r_attr_string(m->shards[0].r, "/", "plan", &plan, e));
	snprintf(m->order, sizeof m->order, "in the order of the plan %s", plan);
	aqtg_free(plan);
	return write_merged(m, out, force, e);
}

static void release(merge *m)
{
	for (size_t i = 0; m->shards && i < m->nshards; i++) {
		aqtg_h5r_close(m->shards[i].r);
		aqtg_h5_names_release(&m->shards[i].cases);
		aqtg_h5_names_release(&m->shards[i].files);
		aqtg_h5_names_release(&m->shards[i].sha);
		aqtg_h5_names_release(&m->shards[i].given);
	}
	for (size_t i = 0; i < m->nmissing_shards; i++)
		aqtg_free(m->missing_shards[i]);
	aqtg_free(m->missing_shards);
	aqtg_free(m->missing_cases);
	aqtg_free(m->shards);
	aqtg_free(m->cases);
}

int aqtg_cmd_merge(int argc, char **argv)
{
	enum { OPT_PARTIAL = 256, OPT_LINK };
	static const struct option opts[] = {
		{ "help", no_argument, NULL, 'h' },
		{ "force", no_argument, NULL, 'f' },
		{ "quiet", no_argument, NULL, 'q' },
		{ "verbose", no_argument, NULL, 'v' },
		{ "allow-partial", no_argument, NULL, OPT_PARTIAL },
		{ "link", no_argument, NULL, OPT_LINK },
		{ NULL, 0, NULL, 0 }
	};
	merge m;
	aqtg_err e;
	int c, st, force = 0, rc, status;

	memset(&m, 0, sizeof m);
	aqtg_err_clear(&e);

	while ((c = getopt_long(argc, argv, AQTG_OPTSTRING("hfqv"), opts, NULL)) != -1) {
		switch (c) {
		case 'f':
			force = 1;
			break;
		case OPT_PARTIAL:
			m.allow_partial = 1;
			break;
		case OPT_LINK:
			m.link = 1;
			break;
		default:
			if ((st = aqtg_cli_common("merge", SYNOPSIS, usage, c, argv)) != AQTG_CLI_GO_ON)
				return st;
			break;
		}
	}
	if (argc - optind < 2)
		return aqtg_cli_usage("merge", SYNOPSIS, "expected OUT.h5 and at least one SHARD.h5");
	m.nshards = (size_t)(argc - optind - 1);
	m.shards = aqtg_calloc(m.nshards, sizeof *m.shards);
	if (!m.shards)
		rc = aqtg_error(&e, AQTG_ENOMEM, "out of memory");
	else {
		for (size_t i = 0; i < m.nshards; i++)
			m.shards[i].path = argv[optind + 1 + (int)i];
		rc = do_merge(&m, argv[optind], force, &e);
	}
	status = aqtg_exit_status(rc);
	if (rc < 0)
		fprintf(stderr, "aqtg merge: %s\n", e.msg);
	else if (aqtg_verbosity > 0)
		printf("aqtg merge: %zu case%s from %zu shard%s %s %s, %s\n", m.ncases,
		       m.ncases == 1 ? "" : "s", m.nshards, m.nshards == 1 ? "" : "s",
		       m.link ? "linked from" : "into", argv[optind], m.order);
	for (size_t i = 0; rc == 0 && aqtg_verbosity > 1 && i < m.nshards; i++)
		printf("  shard %lld/%lld %s: %zu case%s\n", m.shards[i].k, m.shards[i].n,
		       m.shards[i].path, m.shards[i].cases.n, m.shards[i].cases.n == 1 ? "" : "s");
	if (rc == 0 && m.nmissing_shards) {
		char list[AQTG_ERR_MSG_MAX];

		/* Also with -q: a partial QTG must not pass unseen. */
		list_missing(&m, list, sizeof list);
		fprintf(stderr, "aqtg merge: warning: %s is partial (partial = 1): shard%s %s %s "
			"missing\n", argv[optind], m.nmissing_shards == 1 ? "" : "s", list,
			m.nmissing_shards == 1 ? "is" : "are");
	}
	release(&m);
	aqtg_h5_library_close();
	return status;
}
