/* SPDX-FileCopyrightText: 2026 The aqtg developers
 * SPDX-License-Identifier: GPL-2.0-or-later */
/* aqtg run PLAN: trim, fly and record every case of a test plan, in
 * parallel if asked, into one HDF5 results file. */
#include "config.h"

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "cmd.h"
#include "cmd_util.h"
#include "cmd_trim.h"
#include "cmd_case.h"
#include "fly/fly.h"
#include "io/display.h"
#include "io/h5write.h"
#include "judge/provenance.h"
#include "qtg/plan.h"
#include "qtg/results.h"
#include "solve/linmodes.h"
#include "util/files.h"
#include "util/mem.h"
#include "util/search.h"

#define MAX_ONLY 64
#define HELD_MAX ((size_t)64 << 20)

typedef aqtg_case_job job;

typedef struct run {
	const aqtg_plan *plan;
	const aqtg_controllers *c;
	const aqtg_gains *g;
	const aqtg_assumptions *assumed;   /* what the aircraft data mark as assumed */
	job *jobs;
	size_t njobs, next, finished;
	/* The writer (the main thread, the only one to call HDF5) writes the
	 * cases in the plan's order as they are done; a worker takes case i
	 * while i < written + window, or while the cases flown and not yet
	 * written hold fewer than HELD_MAX bytes of recordings, so that memory
	 * stays bounded however many cases the plan has.  The bytes, not only
	 * the count: behind a long case the workers fly the short ones after
	 * it instead of waiting for the writer (README "Speed"). */
	size_t written, window;
	size_t held;              /* bytes of recordings flown, not yet written */
	int active;               /* workers still running */
	pthread_mutex_t lock;
	pthread_cond_t cv;        /* a case done, written, or a worker gone */
	int tty;
	int iw, cw;               /* the widths of the case and condition columns */
	int internal;             /* a worker failed outside any case */
	aqtg_err fatal;
	const char **given;       /* the cases of the run before sharding (aqtg merge checks */
	size_t ngiven;            /* a set of shards against them) */
	int shard_k, shard_n;
} run;

/* The one line of a usage error (cmd_util.h). */
#define SYNOPSIS "PLAN [-o DIR] [--aircraft DIR] [--only ID ...] [-j N] [--shard K/N] [-f] [--report]"

static void usage(FILE *f)
{
	fprintf(f, "usage: aqtg run PLAN [-o DIR] [--aircraft DIR] [--only ID ...] [-j N]\n"
		   "                [--shard K/N] [--force] [--report]\n\n"
		   "Trim, fly and record every case of the test plan PLAN (aqtg-testplan(5)) and\n"
		   "write one HDF5 results file, DIR/<plan name>.h5 (aqtg-results(5)).\n\n"
		   "  -o, --output DIR   folder of the results file (default: results)\n"
		   "      --aircraft DIR fly this aircraft instead of the plan's (its own\n"
		   "                     conditions and gains where the plan names none)\n"
		   "      --only ID      fly only this case (an id, or a test id such as 2c(9)\n"
		   "                     for all its cases); may be repeated\n"
		   "  -j, --jobs N       fly N cases at once (default 1); the results do not\n"
		   "                     depend on N\n"
		   "      --shard K/N    fly every N-th case from the K-th (1 <= K <= N), into\n"
		   "                     DIR/<plan name>.shard-K-of-N.h5, for a job array\n"
		   "  -f, --force        replace an earlier results file of the same name\n"
		   "      --report       then write the report and its PDF (aqtg report --pdf)\n"
		   "                     into DIR/<plan name>-report\n"
		   "  -q, --quiet        print the summary only\n"
		   "  -v, --verbose      also how each quantity was measured\n"
		   "  -h, --help         show this help\n\n"
		   "A case ends where it leaves the model's domain (the edges of the aircraft's\n"
		   "tables over alpha, beta and Mach, and the ground), its verdicts NOT\n"
		   "EVALUATED; a case's envelope: key lets it fly past an edge on purpose.\n\n"
		   "Exit status: 0 every case flown and none failed, 1 a case failed its\n"
		   "tolerances, did not trim, diverged or left the model's domain, 2 bad usage\n"
		   "or input (nothing is written), 3 internal error or, with --report, LaTeX\n"
		   "failed.\n");
}

/* In the unit the plan wrote its tolerance in, else a pilot's unit
 * (io/display.h, by the quantity's signal as well as its SI unit). */
static void show(const aqtg_eval_result *m, double v, char *buf, size_t len)
{
	aqtg_display d = aqtg_display_for(m->unit, m->of);
	const char *unit = d.unit;
	double scale = d.scale, offset = d.offset;

	if (m->display_unit[0] || m->display_scale != 1) {
		unit = m->display_unit;
		scale = m->display_scale;
		offset = m->display_offset;
	}
	if (isinf(v))
		snprintf(buf, len, "%s", v > 0 ? "no upper limit" : "no lower limit");
	else
		snprintf(buf, len, "%.4g%s%s", (v - offset) / scale, unit[0] ? " " : "", unit);
}

/* The widths of the case and condition columns: the longest of the plan's
 * names, so that a long id does not push its row out of line. */
static void widths(run *r)
{
	r->iw = 16;
	r->cw = 10;
	for (size_t i = 0; i < r->njobs; i++) {
		int a = (int)strlen(r->jobs[i].pc->id), b = (int)strlen(r->jobs[i].pc->condition);

		r->iw = a > r->iw ? a : r->iw;
		r->cw = b > r->cw ? b : r->cw;
	}
}

/* A closed loop that grows within the case's own duration is said, on
 * stderr and also with -q: the loops, or their gains, do not hold this
 * aircraft here, whatever the verdict of the recorded response. */
static void unstable_loops(const job *j)
{
	size_t k = j->cl_modes ? aqtg_modes_least_stable(j->cl_modes) : 0;
	const aqtg_mode *m = j->cl_modes ? aqtg_modes_get(j->cl_modes, k) : NULL;

	if (m && m->t_double < j->pc->duration)
		fprintf(stderr, "aqtg run: warning: %s: with its loops closed the aircraft is unstable "
			"at the start: %s, sigma %+.3g 1/s, doubles in %.3g s, within the case's %g s\n",
			j->pc->id, aqtg_mode_kind_name(m->kind), m->re, m->t_double, j->pc->duration);
}

static void report(run *r, const job *j)
{
	size_t done = r->finished;

	if (r->tty && aqtg_verbosity > 0)
		fputs("\r\033[K", stdout);
	if (aqtg_verbosity > 0) {
		printf("[%zu/%zu] %-*s %-*s %-12s %7.1f s flown in %6.2f s  %s\n", done,
		       r->njobs, r->iw, j->pc->id, r->cw, j->pc->condition,
		       aqtg_case_status_name(j->status),
		       j->flown, j->wall, aqtg_verdict_name(j->verdict));
		if (j->status != AQTG_CASE_OK)
			printf("        %s\n", j->message);
		if (j->verdict == AQTG_NO_GENERIC_RANGE)
			printf("        NO GENERIC RANGE: %s\n", j->verdict_reason);
		if (j->found.vmca_searched)
			printf("        Vmca %s\n", j->vmca_how);
		for (size_t k = 0; k < j->nmetrics; k++) {
			const aqtg_eval_result *m = &j->metrics[k];

			if (m->verdict == AQTG_NOT_EVALUATED && isfinite(m->value)) {
				char v[48];

				/* recorded without a verdict (not_traced:): its number still */
				show(m, m->value, v, sizeof v);
				printf("        NOT EVALUATED %s = %s: %s\n", m->name, v, m->why);
			} else if (m->verdict == AQTG_NOT_EVALUATED)
				printf("        NOT EVALUATED %s: %s\n", m->name, m->why);
			else if (m->verdict == AQTG_REPORTED) {
				char v[48], ref[64] = "";

				show(m, m->value, v, sizeof v);
				if (isfinite(m->reference)) {
					char rv[40];

					show(m, m->reference, rv, sizeof rv);
					snprintf(ref, sizeof ref, " beside %s", rv);
				}
				printf("        REPORTED %s = %s%s: %s\n", m->name, v, ref, m->why);
			} else {
				char v[48], lo[48], hi[48];

				show(m, m->value, v, sizeof v);
				show(m, m->lo, lo, sizeof lo);
				show(m, m->hi, hi, sizeof hi);
				char lin[64] = "";

				if (isfinite(m->linear)) {
					char lv[48];

					show(m, m->linear, lv, sizeof lv);
					snprintf(lin, sizeof lin, "; linear model %s", lv);
				} else if (isfinite(m->data_value)) {
					char dv[48];

					show(m, m->data_value, dv, sizeof dv);
					snprintf(lin, sizeof lin, "; flight test %s", dv);
				}
				printf("        %-4s %s = %s (accepted %s to %s%s)\n",
				       aqtg_verdict_name(m->verdict), m->name, v, lo, hi, lin);
				if (aqtg_verbosity > 1 && m->how[0])
					printf("             how: %s\n", m->how);
			}
			/* A tolerance of the case's own in place of the library's:
			 * said every time, with why. */
			if (m->override_why)
				printf("             OVERRIDDEN: %s\n", m->source);
			for (const char *p = m->provenance; *p;) {
				size_t len = strcspn(p, "\n");

				printf("             %.*s\n", (int)len, p);
				p += len + (p[len] == '\n');
			}
		}
	}
	fflush(stdout);
	unstable_loops(j);
	if (r->tty && aqtg_verbosity > 0 && done < r->njobs) {
		int width = 40, fill = (int)(width * done / r->njobs);

		printf("[%.*s%*s] %zu/%zu", fill, "########################################",
		       width - fill, "", done, r->njobs);
	}
	fflush(stdout);
}

/* What a flown case's recording holds until it is written. */
static size_t recorded_bytes(const job *j)
{
	return j->rec ? (aqtg_rec_nsignals(j->rec) + 1) * aqtg_rec_length(j->rec) * sizeof(double) : 0;
}

static void *worker(void *arg)
{
	run *r = arg;
	aqtg_session s;
	aqtg_err e;

	memset(&s, 0, sizeof s);
	s.aircraft_path = aqtg_plan_aircraft(r->plan);
	s.conditions_path = aqtg_plan_conditions(r->plan);
	s.kinds_path = aqtg_plan_trim_kinds(r->plan);
	aqtg_err_clear(&e);
	if (aqtg_session_open(&s, &e) < 0) {
		pthread_mutex_lock(&r->lock);
		r->internal = 1;
		r->fatal = e;
		r->next = r->njobs;
		r->active--;
		pthread_cond_broadcast(&r->cv);
		pthread_mutex_unlock(&r->lock);
		aqtg_session_close(&s);
		return NULL;
	}
	for (;;) {
		size_t i;

		pthread_mutex_lock(&r->lock);
		while (r->next < r->njobs && r->next >= r->written + r->window &&
		       r->held >= HELD_MAX)
			pthread_cond_wait(&r->cv, &r->lock);
		i = r->next < r->njobs ? r->next++ : r->njobs;
		pthread_mutex_unlock(&r->lock);
		if (i >= r->njobs)
			break;
		{
			aqtg_case_ctx cx = { r->plan, r->c, r->g, r->assumed };

			aqtg_case_fly(&cx, &s, &r->jobs[i]);
		}
		pthread_mutex_lock(&r->lock);
		/* Out of memory is the machine's, not the case's: a results file
		 * with the case as an error would say otherwise.  The run stops. */
		if (r->jobs[i].oom && !r->internal) {
			r->internal = 1;
			aqtg_error(&r->fatal, AQTG_ENOMEM, "case %s: out of memory", r->jobs[i].pc->id);
			r->next = r->njobs;
		}
		r->finished++;
		r->held += recorded_bytes(&r->jobs[i]);
		report(r, &r->jobs[i]);
		r->jobs[i].done = 1;
		pthread_cond_broadcast(&r->cv);
		pthread_mutex_unlock(&r->lock);
	}
	aqtg_session_close(&s);
	pthread_mutex_lock(&r->lock);
	r->active--;
	pthread_cond_broadcast(&r->cv);
	pthread_mutex_unlock(&r->lock);
	return NULL;
}

static int selected(const aqtg_plan_case *pc, char **only, int nonly)
{
	if (!nonly)
		return 1;
	for (int k = 0; k < nonly; k++)
		if (!strcmp(only[k], pc->id) || !strcmp(only[k], pc->test))
			return 1;
	return 0;
}

static int parse_shard(const char *s, int *k, int *n)
{
	char *end;
	long a = strtol(s, &end, 10), b;

	if (*end != '/')
		return -1;
	b = strtol(end + 1, &end, 10);
	if (*end || a < 1 || b < 1 || a > b || b > 100000)
		return -1;
	*k = (int)a;
	*n = (int)b;
	return 0;
}

/* Names and units of the model's variables, for the trim vectors. */
typedef struct names {
	const char **v[3], **u[3];
	size_t n[3];
} names;

static int model_names(const aqtg_plan *plan, names *nm, aqtg_aircraft **ac, aqtg_model **m,
		       aqtg_err *e)
{
	int rc;

	if ((rc = aqtg_aircraft_load(aqtg_plan_aircraft(plan), ac, e)) < 0 ||
	    (rc = aqtg_model_create(*ac, m, e)) < 0)
		return rc;
	for (int k = 0; k < 3; k++) {
		nm->n[k] = aqtg_model_size(*m, (aqtg_vkind)k);
		nm->v[k] = aqtg_calloc(nm->n[k], sizeof *nm->v[k]);
		nm->u[k] = aqtg_calloc(nm->n[k], sizeof *nm->u[k]);
		if (!nm->v[k] || !nm->u[k])
			return aqtg_error(e, AQTG_ENOMEM, "out of memory");
		for (size_t i = 0; i < nm->n[k]; i++) {
			nm->v[k][i] = aqtg_model_var(*m, (aqtg_vkind)k, i)->name;
			nm->u[k][i] = aqtg_model_var(*m, (aqtg_vkind)k, i)->units;
		}
	}
	return 0;
}

/* The results file as it is written: the writer and what every case's
 * entry shares (the model's names of its variables). */
typedef struct output {
	aqtg_results_writer *rw;
	aqtg_aircraft *ac;
	aqtg_model *m;
	names nm;
	const char **files, **shas;
} output;

static void output_free(output *o)
{
	aqtg_results_destroy(o->rw);
	for (int k = 0; k < 3; k++) {
		aqtg_free(o->nm.v[k]);
		aqtg_free(o->nm.u[k]);
	}
	aqtg_model_destroy(o->m);
	aqtg_aircraft_destroy(o->ac);
	aqtg_free(o->files);
	aqtg_free(o->shas);
	memset(o, 0, sizeof *o);
}

/* Starts the results file (its temporary) before the first case flies. */
static int output_open(const run *r, const char *path, int force, output *o, aqtg_err *e)
{
	const aqtg_plan *plan = r->plan;
	size_t nf = aqtg_plan_nfiles(plan);
	char created[32];
	time_t now = time(NULL);
	int rc;

	memset(o, 0, sizeof *o);
	o->files = aqtg_calloc(nf ? nf : 1, sizeof *o->files);
	o->shas = aqtg_calloc(nf ? nf : 1, sizeof *o->shas);
	if (!o->files || !o->shas)
		return aqtg_error(e, AQTG_ENOMEM, "out of memory");
	for (size_t i = 0; i < nf; i++) {
		o->files[i] = aqtg_plan_file(plan, i);
		o->shas[i] = aqtg_plan_sha256(plan, i);
	}
	if ((rc = model_names(plan, &o->nm, &o->ac, &o->m, e)) < 0)
		return rc;
	strftime(created, sizeof created, "%Y-%m-%dT%H:%M:%SZ", gmtime(&now));
	{
		aqtg_run_info info = { PACKAGE_VERSION, created, aqtg_plan_path(plan),
				       aqtg_plan_name(plan), aqtg_aircraft_name(o->ac), nf, o->files,
				       o->shas, aqtg_plan_sample_rate(plan), aqtg_plan_title(plan),
				       aqtg_plan_regulation(plan), nf ? o->shas[0] : NULL, r->ngiven,
				       r->given, r->shard_k, r->shard_n, aqtg_plan_device(plan) };

		return aqtg_results_open(path, force, &info, &o->rw, e);
	}
}

static int output_case(const run *r, output *o, const job *j, aqtg_err *e)
{
	const names *nm = &o->nm;
	aqtg_case_result cr = { .id = j->pc->id, .test = j->pc->test,
				.title = j->pc->title, .reference = j->pc->reference,
				.condition = j->pc->condition, .status = j->status,
				.message = j->message, .rec = j->rec,
				.verdict = j->verdict, .verdict_reason = j->verdict_reason,
				.nmetrics = j->nmetrics, .metrics = j->metrics,
				.modes = j->modes, .cl_modes = j->cl_modes,
				.duration = j->pc->duration, .gains = r->g,
				.mass = j->mass,
				.cg = { j->cg[0], j->cg[1], j->cg[2] },
				.objective = j->pc->objective,
				.procedure = j->pc->procedure,
				.findings = j->pc->findings,
				.envelope = &j->env, .envelope_reason = j->pc->ignore_reason,
				.envelope_exit = &j->exit,
				.vmca = j->found.vmca_searched ? &j->vmca : NULL,
				.vmca_from = j->pc->vmca_from, .vmca_to = j->pc->vmca_to,
				.vmca_bank = j->pc->vmca_bank };

	if (j->trimmed) {
		cr.trim_x = (aqtg_named){ nm->n[0], nm->v[0], nm->u[0], j->x0 };
		cr.trim_u = (aqtg_named){ nm->n[1], nm->v[1], nm->u[1], j->u0 };
		cr.trim_y = (aqtg_named){ nm->n[2], nm->v[2], nm->u[2], j->y0 };
	}
	return aqtg_results_add(o->rw, &cr, e);
}

/* The writer's loop: each case in the plan's order once it is done, then
 * released.  After a write error the workers are stopped and the rest only
 * waited for.  Returns the first error, or 0. */
static int write_cases(run *r, output *o, aqtg_err *e)
{
	int rc = 0;

	for (size_t i = 0; i < r->njobs; i++) {
		job *j = &r->jobs[i];
		size_t bytes;
		int done;

		pthread_mutex_lock(&r->lock);
		while (!j->done && r->active > 0)
			pthread_cond_wait(&r->cv, &r->lock);
		done = j->done;
		pthread_mutex_unlock(&r->lock);
		if (!done)
			break;   /* the workers are gone without it: r->internal says why */
		if (rc == 0 && (rc = output_case(r, o, j, e)) < 0) {
			pthread_mutex_lock(&r->lock);
			r->next = r->njobs;
			pthread_mutex_unlock(&r->lock);
		}
		bytes = recorded_bytes(j);
		aqtg_case_release(j);
		pthread_mutex_lock(&r->lock);
		r->held -= bytes;
		r->written++;
		pthread_cond_broadcast(&r->cv);
		pthread_mutex_unlock(&r->lock);
	}
	return rc;
}

static void summary(const run *r, const char *path, int written)
{
	size_t ok = 0, count[AQTG_NVERDICTS] = { 0 }, outside = 0, beyond[AQTG_NVERDICTS] = { 0 };
	size_t nb = 0;

	printf("\n%-*s %-*s %-12s %9s %9s  %s\n", r->iw, "case", r->cw, "condition", "result",
	       "flown [s]", "wall [s]", "verdict");
	for (size_t i = 0; i < r->njobs; i++) {
		const job *j = &r->jobs[i];

		printf("%-*s %-*s %-12s %9.1f %9.2f  %s\n", r->iw, j->pc->id, r->cw, j->pc->condition,
		       aqtg_case_status_name(j->status), j->flown, j->wall,
		       aqtg_verdict_name(j->verdict));
		ok += j->status == AQTG_CASE_OK;
		outside += j->status == AQTG_CASE_OUTSIDE_ENVELOPE;
		count[j->verdict]++;
		if (j->pc->beyond_level5) {
			beyond[j->verdict]++;
			nb++;
		}
	}
	/* Apart from those NOT EVALUATED for want of a reference: these flew
	 * where the model has no data. */
	printf("%zu PASS, %zu FAIL, %zu NOT EVALUATED", count[AQTG_PASS], count[AQTG_FAIL],
	       count[AQTG_NOT_EVALUATED]);
	if (outside)
		printf(" (%zu of them outside the model's domain)", outside);
	/* Apart again: flown, but the regulation's table gives the test no
	 * generic range to judge it by. */
	if (count[AQTG_NO_GENERIC_RANGE])
		printf(", %zu NO GENERIC RANGE", count[AQTG_NO_GENERIC_RANGE]);
	printf("\n");
	/* Counted apart: tests the Level 5 table does not ask for (plan key
	 * beyond_level5). */
	if (nb)
		printf("of them beyond Level 5 (Table A2A/B2A): %zu PASS, %zu FAIL, %zu NOT "
		       "EVALUATED\n", beyond[AQTG_PASS], beyond[AQTG_FAIL],
		       beyond[AQTG_NOT_EVALUATED]);
	printf("%zu of %zu cases flown", ok, r->njobs);
	if (written)
		printf("; results in %s", path);
	printf("\n");
}

int aqtg_cmd_run(int argc, char **argv)
{
	static const struct option opts[] = {
		{ "help", no_argument, NULL, 'h' },
		{ "output", required_argument, NULL, 'o' },
		{ "aircraft", required_argument, NULL, 'A' },
		{ "only", required_argument, NULL, 'O' },
		{ "jobs", required_argument, NULL, 'j' },
		{ "shard", required_argument, NULL, 'S' },
		{ "force", no_argument, NULL, 'f' },
		{ "report", no_argument, NULL, 'R' },
		{ "quiet", no_argument, NULL, 'q' },
		{ "verbose", no_argument, NULL, 'v' },
		{ NULL, 0, NULL, 0 }
	};
	const char *dir = "results";
	char *only[MAX_ONLY], path[4096], planbuf[4096], acbuf[4096];
	const char *planpath, *aircraft = NULL;
	int nonly = 0, jobs = 1, shard_k = 1, shard_n = 1, force = 0, report = 0, c, st, rc, status;
	aqtg_plan *plan = NULL;
	aqtg_controllers *ctl = NULL;
	aqtg_assumptions *assumed = NULL;
	aqtg_gains *gains = NULL;
	pthread_t threads[64];
	output o;
	run r;
	aqtg_err e;
	size_t n = 0;

	memset(&r, 0, sizeof r);
	memset(&o, 0, sizeof o);
	aqtg_err_clear(&e);
	while ((c = getopt_long(argc, argv, AQTG_OPTSTRING("ho:j:fqv"), opts, NULL)) != -1) {
		switch (c) {
		case 'o':
			dir = optarg;
			break;
		case 'A':
			aircraft = optarg;
			break;
		case 'O':
			if (nonly == MAX_ONLY) {
				fprintf(stderr, "aqtg run: at most %d --only\n", MAX_ONLY);
				return AQTG_EXIT_USAGE;
			}
			only[nonly++] = optarg;
			break;
		case 'j':
			jobs = atoi(optarg);
			if (jobs < 1 || jobs > 64) {
				fprintf(stderr, "aqtg run: -j '%s': expected 1 to 64 jobs\n", optarg);
				return AQTG_EXIT_USAGE;
			}
			break;
		case 'S':
			if (parse_shard(optarg, &shard_k, &shard_n) < 0) {
				fprintf(stderr, "aqtg run: --shard '%s': expected K/N with 1 <= K <= N\n",
					optarg);
				return AQTG_EXIT_USAGE;
			}
			break;
		case 'f':
			force = 1;
			break;
		case 'R':
			report = 1;
			break;
		default:
			if ((st = aqtg_cli_common("run", SYNOPSIS, usage, c, argv)) != AQTG_CLI_GO_ON)
				return st;
			break;
		}
	}
	if (optind != argc - 1)
		return aqtg_cli_usage("run", SYNOPSIS, "expected one PLAN");
	/* A short name (ftd-level5) is the search path's (util/search.h). */
	planpath = aqtg_find_plan(argv[optind], planbuf, sizeof planbuf);
	if (aqtg_find_failed("testplans", argv[optind], e.msg, sizeof e.msg)) {
		rc = e.code = AQTG_EINPUT;
		goto fail;
	}
	if (aircraft && aqtg_find_failed("aircraft", aircraft, e.msg, sizeof e.msg)) {
		rc = e.code = AQTG_EINPUT;
		goto fail;
	}
	if (aircraft)
		aircraft = aqtg_find_aircraft(aircraft, acbuf, sizeof acbuf);
	if ((rc = aqtg_plan_load_as(planpath, aircraft, &plan, &e)) < 0)
		goto fail;
	if (aqtg_plan_controllers(plan) &&
	    ((rc = aqtg_controllers_load(aqtg_plan_controllers(plan), &ctl, &e)) < 0 ||
	     (rc = aqtg_gains_load(aqtg_plan_gains(plan), &gains, &e)) < 0))
		goto fail;
	for (int k = 0; k < nonly; k++) {
		int found = 0;

		for (size_t i = 0; i < aqtg_plan_ncases(plan) && !found; i++)
			found = selected(aqtg_plan_case_at(plan, i), &only[k], 1);
		if (!found) {
			rc = aqtg_error(&e, AQTG_EINPUT, "--only %s: %s has no such case or test",
					only[k], planpath);
			goto fail;
		}
	}
	r.jobs = aqtg_calloc(aqtg_plan_ncases(plan), sizeof *r.jobs);
	r.given = aqtg_calloc(aqtg_plan_ncases(plan) + 1, sizeof *r.given);
	if (!r.jobs || !r.given) {
		rc = aqtg_error(&e, AQTG_ENOMEM, "out of memory");
		goto fail;
	}
	for (size_t i = 0, sel = 0; i < aqtg_plan_ncases(plan); i++) {
		const aqtg_plan_case *pc = aqtg_plan_case_at(plan, i);

		if (!selected(pc, only, nonly))
			continue;
		r.given[r.ngiven++] = pc->id;
		if ((int)(sel++ % (size_t)shard_n) == shard_k - 1) {
			job *j = &r.jobs[n++];

			/* Until a worker has flown it, a case is not flown. */
			j->pc = pc;
			j->status = AQTG_CASE_ERROR;
			j->verdict = AQTG_NOT_EVALUATED;
			snprintf(j->message, sizeof j->message, "not flown");
		}
	}
	if (shard_n > 1)
		snprintf(path, sizeof path, "%s/%s.shard-%d-of-%d.h5", dir, aqtg_plan_name(plan),
			 shard_k, shard_n);
	else
		snprintf(path, sizeof path, "%s/%s.h5", dir, aqtg_plan_name(plan));
	/* Refuse before flying, rather than after: a run should not be lost to
	 * a name that was taken from the start. */
	if (!force && access(path, F_OK) == 0) {
		rc = aqtg_error(&e, AQTG_EINPUT, "%s exists: give --force to replace it, or "
				"-o another folder", path);
		goto fail;
	}
	if (mkdir(dir, 0777) < 0 && errno != EEXIST) {
		rc = aqtg_error(&e, errno == ENOSPC || errno == EIO ? AQTG_EIO : AQTG_EINPUT,
				"cannot create the folder %s: %s", dir, strerror(errno));
		goto fail;
	}
	/* -o naming a file, a folder under the final name, a folder we cannot
	 * write in: said now, not once the plan has flown. */
	if ((rc = aqtg_output_check(path, force, &e)) < 0 ||
	    (rc = aqtg_assumptions_load(aqtg_plan_aircraft(plan), &assumed, &e)) < 0)
		goto fail;
	r.plan = plan;
	r.c = ctl;
	r.g = gains;
	r.assumed = assumed;
	r.njobs = n;
	r.shard_k = shard_k;
	r.shard_n = shard_n;
	r.tty = isatty(STDOUT_FILENO);
	widths(&r);
	if ((rc = output_open(&r, path, force, &o, &e)) < 0)
		goto fail;
	pthread_mutex_init(&r.lock, NULL);
	pthread_cond_init(&r.cv, NULL);
	if (aqtg_verbosity > 0)
		printf("aqtg run %s: %zu case%s of %s, %d job%s\n", aqtg_plan_name(plan), n,
		       n == 1 ? "" : "s", aqtg_plan_aircraft(plan), jobs, jobs == 1 ? "" : "s");
	if (jobs > (int)n)
		jobs = n ? (int)n : 1;
	r.window = 2 * (size_t)jobs + 2;
	for (int k = 0; k < jobs; k++) {
		pthread_mutex_lock(&r.lock);
		r.active++;
		pthread_mutex_unlock(&r.lock);
		if (pthread_create(&threads[k], NULL, worker, &r) != 0) {
			pthread_mutex_lock(&r.lock);
			r.active--;
			pthread_mutex_unlock(&r.lock);
			jobs = k;
			break;
		}
	}
	rc = jobs || !n ? write_cases(&r, &o, &e) : 0;
	for (int k = 0; k < jobs; k++)
		pthread_join(threads[k], NULL);
	pthread_cond_destroy(&r.cv);
	pthread_mutex_destroy(&r.lock);
	if (jobs == 0 && n > 0) {
		rc = aqtg_error(&e, AQTG_EINTERNAL, "cannot start a thread to fly the cases");
		goto fail;
	}
	if (r.internal) {
		e = r.fatal;
		rc = e.code < 0 ? e.code : AQTG_EINTERNAL;
		goto fail;
	}
	if (rc == 0)
		rc = aqtg_results_close(o.rw, &e);
	summary(&r, path, rc == 0);
	if (rc < 0)
		goto fail;
	status = AQTG_EXIT_OK;
	for (size_t i = 0; i < n; i++)
		if (r.jobs[i].status != AQTG_CASE_OK || r.jobs[i].verdict == AQTG_FAIL)
			status = AQTG_EXIT_FAILED;
	if (report) {
		char rdir[4200];
		int rs;

		snprintf(rdir, sizeof rdir, "%.*s-report", (int)(strlen(path) - 3), path);
		/* A report that fails outranks the verdicts: it is an error. */
		if ((rs = aqtg_report_files(path, NULL, rdir, 1)) != AQTG_EXIT_OK)
			status = rs;
	}
	goto done;
fail:
	fprintf(stderr, "aqtg run: %s\n", e.msg);
	status = aqtg_exit_status(rc);
done:
	/* The temporary of a file not committed goes with it. */
	output_free(&o);
	for (size_t i = 0; r.jobs && i < n; i++)
		aqtg_case_release(&r.jobs[i]);
	aqtg_free(r.jobs);
	aqtg_free(r.given);
	aqtg_gains_destroy(gains);
	aqtg_controllers_destroy(ctl);
	aqtg_assumptions_destroy(assumed);
	aqtg_plan_destroy(plan);
	aqtg_h5_library_close();
	return status;
}
