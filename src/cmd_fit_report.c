/* SPDX-FileCopyrightText: 2026 The aqtg developers
 * SPDX-License-Identifier: GPL-2.0-or-later */
/* aqtg fit's report: the checks before and after, the parameters and their
 * statistics, the fitted aircraft's README. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cmd_fit.h"
#include "util/publish.h"

counts fit_count(const fitctx *f, const evalr *v, int held)
{
	counts c = { 0, 0, 0 };

	for (size_t q = 0; q < f->nck; q++) {
		if (f->ck[q].held != held)
			continue;
		c.pass += v->v[q] == AQTG_PASS;
		c.fail += v->v[q] == AQTG_FAIL;
		c.ne += v->v[q] == AQTG_NOT_EVALUATED;
	}
	return c;
}

static double case_cost(const fitctx *f, const evalr *v, size_t ci)
{
	double s = 0;

	for (size_t q = 0; q < f->nck; q++)
		if (f->ck[q].ci == ci)
			s += v->r[q] * v->r[q];
	return s;
}

void fit_print_checks(FILE *out, const fitctx *f, const evalr *a, const evalr *b, int held)
{
	size_t last = (size_t)-1;

	for (size_t q = 0; q < f->nck; q++) {
		const check *c = &f->ck[q];

		if (c->held != held)
			continue;
		if (c->ci != last) {
			double ca = case_cost(f, a, c->ci);

			if (b)
				fprintf(out, "  %s: cost %.4g -> %.4g%s\n", c->case_id, ca,
					case_cost(f, b, c->ci),
					case_cost(f, b, c->ci) > 1.1 * ca ? "  (rose more than 10 %)" : "");
			else
				fprintf(out, "  %s: cost %.4g\n", c->case_id, ca);
			last = c->ci;
		}
		if (b)
			fprintf(out, "    %-13s -> %-13s  |error|/tolerance %7.3f -> %7.3f  %s\n",
				aqtg_verdict_name(a->v[q]), aqtg_verdict_name(b->v[q]), fabs(a->r[q]),
				fabs(b->r[q]), c->name);
		else
			fprintf(out, "    %-13s |error|/tolerance %7.3f  %s\n", aqtg_verdict_name(a->v[q]),
				fabs(a->r[q]), c->name);
	}
}

void fit_print_params(FILE *out, const fitctx *f, const double *x0, const double *x,
		      const aqtg_ident_stats *st, size_t nfitted)
{
	size_t np = f->id->np, nundet = 0;

	fprintf(out, "\nparameters (%zu), %zu fitted checks: %.2g checks per parameter\n", np,
		nfitted, (double)nfitted / (double)np);
	fprintf(out, "  %-16s %-7s %12s %12s %12s  %-23s %10s %8s %5s\n", "name", "mode", "before",
		"fitted", "prior", "bounds", "sd", "rel sd", "seen");
	for (size_t i = 0; i < np; i++) {
		const aqtg_ident_param *p = &f->id->p[i];
		static const char *const modes[] = { "value", "scale", "offset" };
		char bounds[64], fitted[32];
		double ref = aqtg_ident_scale_of(p, x[i]);

		snprintf(bounds, sizeof bounds, "[%.6g, %.6g]", p->lower, p->upper);
		if (st->undetermined[i])
			snprintf(fitted, sizeof fitted, "UNDETERMINED");
		else
			snprintf(fitted, sizeof fitted, "%.6g", x[i]);
		nundet += st->undetermined[i] != 0;
		fprintf(out, "  %-16s %-7s %12.6g %12s %12.6g  %-23s %10.3g %7.1f%% %5zu\n", p->name,
			modes[p->mode], x0[i], fitted, p->prior, bounds, st->sd[i],
			100 * st->sd[i] / ref, st->nseen[i]);
	}
	fprintf(out, "  (sd: the standard deviation from the inverse of the data's Gauss-Newton "
		"Hessian, a check's tolerance as one sigma; rel sd: relative to the value, for an "
		"offset to the numbers it moves; seen: the checks whose error moves with "
		"it; UNDETERMINED: relative sd over %.0f %% or a correlation over %.2f, kept at its "
		"value before the fit)\n", 100 * MAX_REL_SD, MAX_CORR);
	fprintf(out, "\nsensitivities (|d residual / d parameter|, per unit of the parameter)\n");
	for (size_t i = 0; i < np; i++)
		fprintf(out, "  %-16s %12.4g\n", f->id->p[i].name, st->sens[i]);
	fprintf(out, "\ncorrelations\n  %-16s", "");
	for (size_t j = 0; j < np; j++)
		fprintf(out, " %6.6s", f->id->p[j].name);
	fprintf(out, "\n");
	for (size_t i = 0; i < np; i++) {
		fprintf(out, "  %-16s", f->id->p[i].name);
		for (size_t j = 0; j < np; j++) {
			double c = st->corr[i * np + j];

			if (isnan(c))
				fprintf(out, " %6s", "-");
			else
				fprintf(out, " %+6.2f", c);
		}
		fprintf(out, "\n");
	}
	if (nundet)
		fprintf(out, "%zu of %zu parameters UNDETERMINED: the data cannot tell their value\n",
			nundet, np);
}

/* The fitted aircraft's README: what was fitted, from what, and what the
 * fit does not prove. */
int fit_write_readme(const opts *o, const fitctx *f, const char *acdir, const char *name,
		     const char *date, const double *x0, const double *xfin,
		     const aqtg_ident_stats *st, const evalr *before, const evalr *after,
		     aqtg_err *e)
{
	char path[4200];
	aqtg_publish pub;
	FILE *fp;
	int rc;
	counts cb = fit_count(f, before, 0), ca = fit_count(f, after, 0);
	counts hb = fit_count(f, before, 1), ha = fit_count(f, after, 1);
	size_t nf = cb.pass + cb.fail + cb.ne, nh = hb.pass + hb.fail + hb.ne, nu = 0;

	snprintf(path, sizeof path, "%s/README.md", o->outdir);
	if ((rc = aqtg_publish_fopen(&pub, path, 1, "README", &fp, e)) < 0)
		return rc;
	fprintf(fp, "# %s: %s fitted to the flight tests of %s\n\n", name, acdir,
		aqtg_plan_name(f->plan));
	fprintf(fp, "Written by aqtg fit %s on %s (aqtg-fit(5)):\n\n    aqtg fit%s", PACKAGE_VERSION,
		date, o->cmdline);
	fprintf(fp, "\n\nThe aircraft of `%s` with the numbers below changed where they stand "
		"(each with a `FITTED:` note saying the plan, the cases, the date, the old value "
		"and the costs); every other number is the original's. The fit explains the "
		"cases it was fitted to with the smallest change its priors allow; it does not "
		"show that these are the aircraft's values (`fit-report.txt` and its document "
		"`fit-report.tex` have the whole "
		"report: deviations, correlations, every check before and after).\n\n", acdir);
	fprintf(fp, "| parameter | path | mode | before | fitted |\n|---|---|---|---|---|\n");
	for (size_t i = 0; i < f->id->np; i++) {
		static const char *const modes[] = { "value", "scale", "offset" };
		const aqtg_ident_param *p = &f->id->p[i];

		if (st->undetermined[i]) {
			nu++;
			fprintf(fp, "| %s | `%s` | %s | %.6g | UNDETERMINED (kept) |\n", p->name, p->path,
				modes[p->mode], x0[i]);
		} else {
			fprintf(fp, "| %s | `%s` | %s | %.6g | %.6g (sd %.2g) |\n", p->name, p->path,
				modes[p->mode], x0[i], xfin[i], st->sd[i]);
		}
	}
	fprintf(fp, "\n%zu of %zu parameters UNDETERMINED: the data could not tell their value "
		"(relative standard deviation over 50 %% or a correlation over 0.95), so they keep "
		"it.\n\n", nu, f->id->np);
	fprintf(fp, "Checks passing: the %zu fitted %zu before, %zu after", nf, cb.pass, ca.pass);
	if (nh)
		fprintf(fp, "; the %zu held out (not in the cost) %zu before, %zu after", nh, hb.pass,
			ha.pass);
	fprintf(fp, "; costs %.4g -> %.4g (held out %.4g -> %.4g).\n", before->data + before->prior,
		after->data + after->prior, before->held, after->held);
	return aqtg_publish_fclose(&pub, fp, e);
}
