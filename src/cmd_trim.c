/* SPDX-FileCopyrightText: 2026 The aqtg developers
 * SPDX-License-Identifier: GPL-2.0-or-later */
/* aqtg trim AIRCRAFT CONDITION: trim the aircraft for one of its reference
 * conditions (or a sweep of them), print the trimmed point, explain a
 * failure. */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cmd.h"
#include "cmd_trim.h"
#include "cmd_util.h"
#include "fly/drift.h"
#include "io/h5write.h"
#include "io/units.h"
#include "solve/vmca.h"
#include "util/files.h"
#include "util/mem.h"
#include "util/publish.h"
#include "util/search.h"

#define KT 0.514444444444444
#define FT 0.3048
#define DEG (M_PI / 180.0)
#define LBF 4.4482216152605  /* 1 lbf = 0.45359237 kg x 9.80665 m/s^2 */

/* ---- the session ---- */

int aqtg_session_open(aqtg_session *s, aqtg_err *e)
{
	char folder[4000];
	int rc;

	if (aqtg_find_failed("aircraft", s->aircraft_path, e->msg, sizeof e->msg))
		return e->code = AQTG_EINPUT;
	aqtg_aircraft_paths(s->aircraft_path, NULL, 0, folder, sizeof folder);
	if (s->conditions_path)
		snprintf(s->conditions_file, sizeof s->conditions_file, "%s", s->conditions_path);
	else
		snprintf(s->conditions_file, sizeof s->conditions_file, "%s/conditions.yaml", folder);
	if (s->kinds_path) {
		snprintf(s->kinds_file, sizeof s->kinds_file, "%s", s->kinds_path);
	} else {
		/* The aircraft's tree's (aircraft/NAME -> testplans/), else the search
		 * path's. */
		snprintf(s->kinds_file, sizeof s->kinds_file, "%s/../../testplans/trim-kinds.yaml",
			 folder);
		aqtg_find_shipped("testplans", "trim-kinds.yaml", s->kinds_file,
				  sizeof s->kinds_file);
	}
	if ((rc = s->aircraft_root ? aqtg_aircraft_from_yaml(s->aircraft_root, &s->ac, e) :
		  aqtg_aircraft_load(s->aircraft_path, &s->ac, e)) < 0 ||
	    (rc = aqtg_model_create(s->ac, &s->m, e)) < 0 ||
	    (rc = aqtg_conditions_load(s->conditions_file, &s->conds, e)) < 0 ||
	    (rc = aqtg_trim_kinds_load(s->kinds_file, &s->kinds, e)) < 0 ||
	    (rc = aqtg_trim_create(s->m, &s->t, e)) < 0)
		return rc;
	s->x = aqtg_calloc(aqtg_model_size(s->m, AQTG_VX), sizeof *s->x);
	s->u = aqtg_calloc(aqtg_model_size(s->m, AQTG_VU), sizeof *s->u);
	if (!s->x || !s->u)
		return aqtg_error(e, AQTG_ENOMEM, "out of memory");
	return 0;
}

static int apply_set(aqtg_condition *cd, const char *arg, const char *opt, aqtg_err *e)
{
	const char *eq = strchr(arg, '=');
	char key[64], origin[160];

	snprintf(origin, sizeof origin, "%s %s", opt, arg);
	if (!eq || eq == arg || (size_t)(eq - arg) >= sizeof key)
		return aqtg_error(e, AQTG_EINPUT, "%s: expected key=value, e.g. ias=95kt", origin);
	memcpy(key, arg, (size_t)(eq - arg));
	key[eq - arg] = '\0';
	return aqtg_condition_set(cd, key, eq + 1, origin, e);
}

int aqtg_session_trim(aqtg_session *s, const char *extra, aqtg_err *e)
{
	const char *kname;
	char label[128];
	int rc;

	aqtg_condition_destroy(s->cd);
	s->cd = NULL;
	if ((rc = aqtg_condition_get(s->conds, s->condition, &s->cd, e)) < 0)
		return rc;
	for (int i = 0; i < s->nsets; i++)
		if ((rc = apply_set(s->cd, s->sets[i], "--set", e)) < 0)
			return rc;
	if (extra && (rc = apply_set(s->cd, extra, "--sweep", e)) < 0)
		return rc;
	kname = aqtg_condition_trim_kind(s->cd);
	s->kind = aqtg_trim_kinds_find(s->kinds, kname);
	if (!s->kind) {
		char list[512];
		size_t pos = 0;

		list[0] = '\0';
		for (size_t i = 0; i < aqtg_trim_kinds_count(s->kinds) && pos < sizeof list; i++)
			pos += (size_t)snprintf(list + pos, sizeof list - pos, "%s%s", i ? ", " : "",
						aqtg_trim_kind_name(aqtg_trim_kinds_get(s->kinds, i)));
		return aqtg_error(e, AQTG_EINPUT, "%s: condition '%s' names the trim kind '%s', "
				  "which %s does not define (it has: %s)", s->conditions_file,
				  s->condition, kname, s->kinds_file, list);
	}
	if (aqtg_trim_kind_unavailable(s->kind))
		return aqtg_error(e, AQTG_TRIM_NOT_CONVERGED, "condition '%s' (trim kind '%s') "
				  "cannot be trimmed: %s", s->condition, kname,
				  aqtg_trim_kind_unavailable(s->kind));
	if ((rc = aqtg_condition_setup(s->cd, s->m, e)) < 0)
		return rc;
	aqtg_model_default(s->m, s->x, s->u);
	if ((rc = aqtg_trim_kind_apply(s->kind, s->m, s->t, s->x, s->u, aqtg_condition_param,
				       s->cd, e)) < 0)
		return rc;
	aqtg_condition_label(s->cd, label, sizeof label);
	if ((rc = aqtg_trim_set_label(s->t, label, e)) < 0)
		return rc;
	return aqtg_trim_run(s->t, e);
}

void aqtg_session_close(aqtg_session *s)
{
	aqtg_condition_destroy(s->cd);
	aqtg_trim_destroy(s->t);
	aqtg_trim_kinds_destroy(s->kinds);
	aqtg_conditions_destroy(s->conds);
	aqtg_model_destroy(s->m);
	aqtg_aircraft_destroy(s->ac);
	aqtg_free(s->x);
	aqtg_free(s->u);
	memset(s, 0, sizeof *s);
}

/* ---- output ---- */

/* The one line of a usage error (cmd_util.h). */
#define SYNOPSIS "AIRCRAFT CONDITION [-c FILE] [-k FILE] [--set KEY=VALUE ...] [--json] [--sweep KEY=A:B:STEP] [-o FILE]"

static void usage(FILE *f)
{
	fprintf(f, "usage: aqtg trim AIRCRAFT CONDITION [--conditions FILE] [--kinds FILE]\n"
		   "                 [--set KEY=VALUE ...] [--json] [--sweep KEY=FROM:TO:STEP] [-o FILE]\n"
		   "                 [--vmca FROM:TO]\n\n"
		   "Trim the aircraft for a reference flight condition: solve for the free states\n"
		   "and controls of the condition's trim kind so that the held derivatives and\n"
		   "outputs take their values, and print the trimmed point.  The condition is\n"
		   "looked up in AIRCRAFT/conditions.yaml unless --conditions says otherwise;\n"
		   "the trim kinds in testplans/trim-kinds.yaml (aqtg-conditions(5)).\n\n"
		   "  -c, --conditions FILE     the conditions file\n"
		   "  -k, --kinds FILE          the trim kinds file\n"
		   "  -s, --set KEY=VALUE       override a key of the condition: ias=95kt,\n"
		   "                            altitude=2000ft, weight=1880lb, flaps=25, gear=DOWN\n"
		   "      --json                print one JSON object (SI values keyed by name)\n"
		   "  -S, --sweep KEY=A:B:STEP  a trim map: one trim per value of KEY (plain numbers\n"
		   "                            in kt, ft or deg for speeds, altitudes and angles)\n"
		   "  -o, --output FILE         with --sweep: write the map as .csv or .h5\n"
		   "      --vmca FROM:TO        the minimum control speed of an engine-out condition\n"
		   "                            (kt IAS), by bisection: the lowest speed that trims\n"
		   "                            with the pedal short of its stop, bank <= 5 deg\n"
		   "  -q, --quiet               print errors only (the exit status says whether it\n"
		   "                            trimmed); --json and -o are still written\n"
		   "  -v, --verbose             as the default\n"
		   "  -h, --help                show this help\n\n"
		   "Exit status: 0 trimmed (every point of a sweep), 1 no trim (the reason is\n"
		   "printed, with the last iterate), 2 bad usage or input, 3 internal error.\n");
}

static double yv(const aqtg_session *s, const char *name)
{
	int i = aqtg_model_find(s->m, AQTG_VY, name);

	return i >= 0 ? aqtg_trim_y(s->t)[i] : NAN;
}

static double uv(const aqtg_session *s, const char *name)
{
	int i = aqtg_model_find(s->m, AQTG_VU, name);

	return i >= 0 ? aqtg_trim_u(s->t)[i] : NAN;
}

/* A value in an engineer's unit, for the table. */
static void human(const char *name, const char *units, double v, char *buf, size_t len)
{
	if (!strcmp(units, "rad"))
		snprintf(buf, len, "%10.4f deg", v / DEG);
	else if (!strcmp(units, "rad/s") && !strncmp(name, "omega", 5))
		snprintf(buf, len, "%10.1f rpm", v * 60 / (2 * M_PI));
	else if (!strcmp(units, "rad/s"))
		snprintf(buf, len, "%10.4f deg/s", v / DEG);
	else if (!strcmp(units, "m/s") && (!strcmp(name, "ias") || !strcmp(name, "cas") ||
					   !strcmp(name, "tas") || !strcmp(name, "eas") ||
					   !strcmp(name, "ground_speed")))
		snprintf(buf, len, "%10.2f kt", v / KT);
	else if (!strcmp(name, "rate_of_climb"))
		snprintf(buf, len, "%10.1f ft/min", v / FT * 60);
	else if (!strcmp(name, "h"))
		snprintf(buf, len, "%10.1f ft", v / FT);
	else if (!strcmp(units, "N") && strstr(name, "_force"))
		snprintf(buf, len, "%10.2f lbf", v / LBF);
	else if (!strcmp(units, "1") && (!strcmp(name, "column") || !strcmp(name, "wheel") ||
					 !strcmp(name, "pedal") || !strncmp(name, "throttle", 8)))
		snprintf(buf, len, "%10.2f %%", v * 100);
	else
		buf[0] = '\0';
}

static const char *const table_outputs[] = {
	"ias", "tas", "alpha", "beta", "gamma", "rate_of_climb", "elevator", "aileron", "rudder",
	"thrust", "ct", "nz", "stall_margin", "mach", "column_force", "wheel_force", "pedal_force",
	"trim_tab", NULL
};

static void print_var(const aqtg_model *m, aqtg_vkind k, size_t i, double v)
{
	const aqtg_var_info *vi = aqtg_model_var(m, k, i);
	char h[48];

	human(vi->name, vi->units, v, h, sizeof h);
	printf("  %-18s %15.8g %-7s %s\n", vi->name, v, vi->units, h);
}

static void print_table(const aqtg_session *s, int rc)
{
	const aqtg_model *m = s->m;
	aqtg_trim_stats st;

	aqtg_trim_get_stats(s->t, &st);
	printf("trim %s %s (%s): %s, residual %.2e (tolerance %.0e), %d unknowns, "
	       "%d equations, %ld model evaluations\n", aqtg_aircraft_name(s->ac), s->condition,
	       aqtg_trim_kind_name(s->kind), rc == 0 ? "converged" : "NOT CONVERGED",
	       aqtg_trim_residual_max(s->t), AQTG_TRIM_TOL_DEFAULT, st.n_unknowns,
	       st.n_equations, st.model_evals);
	printf("mass %.1f kg\n", aqtg_model_mass(m)->mass);
	printf("states\n");
	for (size_t i = 0; i < aqtg_model_size(m, AQTG_VX); i++)
		print_var(m, AQTG_VX, i, aqtg_trim_x(s->t)[i]);
	printf("inputs\n");
	for (size_t i = 0; i < aqtg_model_size(m, AQTG_VU); i++)
		print_var(m, AQTG_VU, i, aqtg_trim_u(s->t)[i]);
	printf("outputs\n");
	for (int j = 0; table_outputs[j]; j++) {
		int i = aqtg_model_find(m, AQTG_VY, table_outputs[j]);

		if (i >= 0)
			print_var(m, AQTG_VY, (size_t)i, aqtg_trim_y(s->t)[i]);
	}
	for (size_t i = 0; i < aqtg_model_size(m, AQTG_VY); i++)
		if (!strncmp(aqtg_model_var(m, AQTG_VY, i)->name, "thrust_", 7))
			print_var(m, AQTG_VY, i, aqtg_trim_y(s->t)[i]);
	printf("held\n");
	for (size_t k = 0; k < aqtg_trim_equation_count(s->t); k++) {
		aqtg_vkind vk;
		int idx;
		double target, res;
		char name[64];

		aqtg_trim_equation(s->t, k, &vk, &idx, &target, &res);
		snprintf(name, sizeof name, "%s%s", aqtg_model_var(m, vk, (size_t)idx)->name,
			 vk == AQTG_VX ? "_dot" : "");
		printf("  %-18s target %12.6g  residual %10.3e\n", name, target, res);
	}
}

static void print_json(const aqtg_session *s, int rc, const aqtg_drift *d)
{
	const aqtg_model *m = s->m;
	aqtg_trim_stats st;
	double thr = uv(s, "throttle_1");

	aqtg_trim_get_stats(s->t, &st);
	printf("{\n  \"aircraft\": ");
	aqtg_json_string(stdout, aqtg_aircraft_name(s->ac));
	printf(",\n  \"condition\": ");
	aqtg_json_string(stdout, s->condition);
	printf(",\n  \"trim_kind\": ");
	aqtg_json_string(stdout, aqtg_trim_kind_name(s->kind));
	printf(",\n  \"converged\": %s,\n  \"residual_max\": ", rc == 0 ? "true" : "false");
	aqtg_json_number(stdout, aqtg_trim_residual_max(s->t));
	printf(",\n  \"tolerance\": %g,\n  \"explanation\": ", AQTG_TRIM_TOL_DEFAULT);
	aqtg_json_string(stdout, aqtg_trim_explain(s->t));
	printf(",\n  \"mass\": ");
	aqtg_json_number(stdout, aqtg_model_mass(m)->mass);
	printf(",\n  \"stats\": {\"starts\": %d, \"iterations\": %d, \"model_evals\": %ld, "
	       "\"unknowns\": %d, \"equations\": %d},\n", st.starts, st.iterations,
	       st.model_evals, st.n_unknowns, st.n_equations);
	if (d) {
		printf("  \"drift_10s\": {\"alpha\": ");
		aqtg_json_number(stdout, d->alpha);
		printf(", \"beta\": ");
		aqtg_json_number(stdout, d->beta);
		printf(", \"p\": ");
		aqtg_json_number(stdout, d->p);
		printf(", \"q\": ");
		aqtg_json_number(stdout, d->q);
		printf(", \"r\": ");
		aqtg_json_number(stdout, d->r);
		printf("},\n");
	}
	aqtg_json_vars(stdout, m, AQTG_VX, "states", aqtg_trim_x(s->t), "", 0);
	/* inputs, with the group "throttle" (all throttles equal) added */
	printf("  \"inputs\": {");
	for (size_t i = 0; i < aqtg_model_size(m, AQTG_VU); i++) {
		printf("%s\n    ", i ? "," : "");
		aqtg_json_string(stdout, aqtg_model_var(m, AQTG_VU, i)->name);
		printf(": ");
		aqtg_json_number(stdout, aqtg_trim_u(s->t)[i]);
	}
	printf(",\n    \"throttle\": ");
	aqtg_json_number(stdout, thr);
	printf(",\n    \"elevator\": ");
	aqtg_json_number(stdout, yv(s, "elevator"));
	printf(",\n    \"aileron\": ");
	aqtg_json_number(stdout, yv(s, "aileron"));
	printf(",\n    \"rudder\": ");
	aqtg_json_number(stdout, yv(s, "rudder"));
	printf("\n  },\n");
	aqtg_json_vars(stdout, m, AQTG_VX, "derivatives", aqtg_trim_xdot(s->t), "_dot", 0);
	printf("  \"outputs\": {");
	for (size_t i = 0; i < aqtg_model_size(m, AQTG_VY); i++) {
		printf("%s\n    ", i ? "," : "");
		aqtg_json_string(stdout, aqtg_model_var(m, AQTG_VY, i)->name);
		printf(": ");
		aqtg_json_number(stdout, aqtg_trim_y(s->t)[i]);
	}
	printf(",\n    \"theta\": ");
	aqtg_json_number(stdout, aqtg_trim_x(s->t)[aqtg_model_find(m, AQTG_VX, "theta")]);
	printf(",\n    \"phi\": ");
	aqtg_json_number(stdout, aqtg_trim_x(s->t)[aqtg_model_find(m, AQTG_VX, "phi")]);
	printf("\n  }\n}\n");
}

/* ---- the sweep ---- */

typedef struct sweep {
	char key[64], unit[32];
	double from, to, step;   /* in unit */
} sweep;

static int parse_sweep(const char *arg, sweep *sw, aqtg_err *e)
{
	const char *eq = strchr(arg, '=');
	char buf[256], *parts[3], *save = NULL, *p;
	int n = 0;
	aqtg_quantity q;

	if (!eq || eq == arg || (size_t)(eq - arg) >= sizeof sw->key)
		return aqtg_error(e, AQTG_EINPUT, "--sweep '%s': expected KEY=FROM:TO:STEP, e.g. "
				  "ias=55:150:5", arg);
	snprintf(sw->key, sizeof sw->key, "%.*s", (int)(eq - arg), arg);
	snprintf(buf, sizeof buf, "%s", eq + 1);
	for (p = strtok_r(buf, ":", &save); p && n < 3; p = strtok_r(NULL, ":", &save))
		parts[n++] = p;
	if (n != 3 || p)
		return aqtg_error(e, AQTG_EINPUT, "--sweep '%s': expected KEY=FROM:TO:STEP", arg);
	sw->unit[0] = '\0';
	for (int i = 0; i < 3; i++) {
		char *end;
		double v = strtod(parts[i], &end);

		while (*end == ' ')
			end++;
		if (end == parts[i] || !isfinite(v))
			return aqtg_error(e, AQTG_EINPUT, "--sweep '%s': '%s' is not a number", arg,
					  parts[i]);
		if (*end)
			snprintf(sw->unit, sizeof sw->unit, "%s", end);
		(&sw->from)[i] = v;
	}
	q = aqtg_condition_key_quantity(sw->key);
	if (!sw->unit[0])
		snprintf(sw->unit, sizeof sw->unit, "%s", q == AQTG_Q_SPEED ? "kt" :
			 q == AQTG_Q_LENGTH ? "ft" : q == AQTG_Q_ANGLE ? "deg" : "");
	if (!(sw->step != 0) || (sw->to - sw->from) / sw->step < 0 ||
	    (sw->to - sw->from) / sw->step > 10000)
		return aqtg_error(e, AQTG_EINPUT, "--sweep '%s': the step must go from FROM to TO "
				  "in at most 10000 points", arg);
	return 0;
}

typedef struct row {
	double value, residual, alpha, theta, elevator, throttle, gamma, roc, ias;
	int converged;
	char why[AQTG_ERR_MSG_MAX + 64];
} row;

static int write_csv(const char *path, const sweep *sw, const row *r, size_t n, aqtg_err *e)
{
	aqtg_publish p;
	FILE *f;
	/* A sweep of ias has its ias in the first column already. */
	int ias = strcmp(sw->key, "ias") != 0, rc;

	if ((rc = aqtg_publish_fopen(&p, path, 1, "trim map", &f, e)) < 0)
		return rc;
	fprintf(f, "%s[%s],converged,residual_max,alpha[deg],theta[deg],elevator[deg],"
		"throttle[1],gamma[deg],rate_of_climb[ft/min],%swhy\n", sw->key, sw->unit,
		ias ? "ias[kt]," : "");
	for (size_t i = 0; i < n; i++) {
		fprintf(f, "%.10g,%d,%.3e,%.6f,%.6f,%.6f,%.6f,%.6f,%.3f,", r[i].value,
			r[i].converged, r[i].residual, r[i].alpha / DEG, r[i].theta / DEG,
			r[i].elevator / DEG, r[i].throttle, r[i].gamma / DEG, r[i].roc / FT * 60);
		if (ias)
			fprintf(f, "%.4f,", r[i].ias / KT);
		fputc('"', f);
		for (const char *c = r[i].why; *c; c++)
			fputs(*c == '"' ? "\"\"" : (char[2]){ *c, 0 }, f);
		fprintf(f, "\"\n");
	}
	return aqtg_publish_fclose(&p, f, e);
}

static int write_h5(const char *path, const aqtg_session *s, const sweep *sw, const row *r,
		    size_t n, aqtg_err *e)
{
	aqtg_h5w *w = NULL;
	double *col = aqtg_calloc(n ? n : 1, sizeof *col);
	const char **why = aqtg_calloc(n ? n : 1, sizeof *why);
	int rc;
	static const struct { const char *name, *units, *lname; size_t off; } cols[] = {
		{ "residual_max", "1", "largest scaled residual", offsetof(row, residual) },
		{ "alpha", "rad", "angle of attack", offsetof(row, alpha) },
		{ "theta", "rad", "pitch angle", offsetof(row, theta) },
		{ "elevator", "rad", "elevator deflection", offsetof(row, elevator) },
		{ "throttle", "1", "throttle (engine 1)", offsetof(row, throttle) },
		{ "gamma", "rad", "flight path angle", offsetof(row, gamma) },
		{ "rate_of_climb", "m/s", "rate of climb", offsetof(row, roc) },
		{ "ias", "m/s", "indicated airspeed", offsetof(row, ias) },
	};

	if (!col || !why) {
		rc = aqtg_error(e, AQTG_ENOMEM, "out of memory");
		goto done;
	}
	if ((rc = aqtg_h5w_create(path, 1, &w, e)) < 0 ||
	    (rc = aqtg_h5w_attr_string(w, "/", "aircraft", aqtg_aircraft_name(s->ac), e)) < 0 ||
	    (rc = aqtg_h5w_attr_string(w, "/", "condition", s->condition, e)) < 0 ||
	    (rc = aqtg_h5w_group_begin(w, "sweep", e)) < 0 ||
	    (rc = aqtg_h5w_attr_string(w, NULL, "key", sw->key, e)) < 0)
		goto done;
	for (size_t i = 0; i < n; i++)
		col[i] = r[i].value;
	if ((rc = aqtg_h5w_array(w, "value", col, n, sw->unit, "the swept key", e)) < 0)
		goto done;
	for (size_t i = 0; i < n; i++)
		col[i] = r[i].converged;
	if ((rc = aqtg_h5w_array(w, "converged", col, n, "1", "1 converged, 0 not", e)) < 0)
		goto done;
	for (size_t c = 0; c < sizeof cols / sizeof cols[0]; c++) {
		for (size_t i = 0; i < n; i++)
			col[i] = *(const double *)((const char *)&r[i] + cols[c].off);
		if ((rc = aqtg_h5w_array(w, cols[c].name, col, n, cols[c].units, cols[c].lname,
					 e)) < 0)
			goto done;
	}
	for (size_t i = 0; i < n; i++)
		why[i] = r[i].why;
	if ((rc = aqtg_h5w_attr_strings(w, "converged", "why", why, n, e)) < 0 ||
	    (rc = aqtg_h5w_group_end(w, e)) < 0)
		goto done;
	rc = aqtg_h5w_commit(w, e);
done:
	aqtg_h5w_destroy(w);
	aqtg_free(col);
	aqtg_free(why);
	return rc;
}

static int run_sweep(aqtg_session *s, const char *arg, const char *out, aqtg_err *e)
{
	sweep sw;
	row *rows = NULL;
	size_t n, nok = 0;
	int rc;

	if ((rc = parse_sweep(arg, &sw, e)) < 0)
		return rc;
	n = (size_t)floor((sw.to - sw.from) / sw.step + 1e-9) + 1;
	rows = aqtg_calloc(n, sizeof *rows);
	if (!rows)
		return aqtg_error(e, AQTG_ENOMEM, "out of memory");
	if (aqtg_verbosity > 0)
		printf("%10s[%s] %-4s %9s %8s %8s %9s %8s %8s %9s  %s\n", sw.key, sw.unit, "trim",
		       "residual", "alpha", "theta", "elevator", "throttle", "gamma", "roc", "why not");
	for (size_t i = 0; i < n; i++) {
		char extra[128];
		row *r = &rows[i];
		aqtg_err pe;

		aqtg_err_clear(&pe);
		r->value = sw.from + (double)i * sw.step;
		snprintf(extra, sizeof extra, "%s=%.10g%s", sw.key, r->value, sw.unit);
		rc = aqtg_session_trim(s, extra, &pe);
		if (rc < 0 && rc != AQTG_ERANGE) {
			*e = pe;
			aqtg_free(rows);
			return rc;
		}
		r->converged = rc == 0;
		nok += r->converged;
		r->residual = aqtg_trim_residual_max(s->t);
		r->alpha = yv(s, "alpha");
		r->theta = aqtg_trim_x(s->t)[aqtg_model_find(s->m, AQTG_VX, "theta")];
		r->elevator = yv(s, "elevator");
		r->throttle = uv(s, "throttle_1");
		r->gamma = yv(s, "gamma");
		r->roc = yv(s, "rate_of_climb");
		r->ias = yv(s, "ias");
		snprintf(r->why, sizeof r->why, "%s", rc < 0 ? pe.msg : aqtg_trim_explain(s->t));
		if (aqtg_verbosity > 0)
			printf("%13.6g %-4s %9.2e %8.3f %8.3f %9.3f %8.4f %8.3f %9.1f  %s\n",
			       r->value, r->converged ? "ok" : "FAIL", r->residual, r->alpha / DEG,
			       r->theta / DEG, r->elevator / DEG, r->throttle, r->gamma / DEG,
			       r->roc / FT * 60, r->why);
	}
	rc = 0;
	if (out) {
		size_t len = strlen(out);

		if (len > 4 && !strcmp(out + len - 4, ".csv"))
			rc = write_csv(out, &sw, rows, n, e);
		else if (len > 3 && !strcmp(out + len - 3, ".h5"))
			rc = write_h5(out, s, &sw, rows, n, e);
		else
			rc = aqtg_error(e, AQTG_EINPUT, "-o %s: expected a .csv or .h5 file", out);
	}
	aqtg_free(rows);
	if (rc < 0)
		return rc;
	return nok == n ? 0 : AQTG_TRIM_NOT_CONVERGED;
}

/* ---- Vmca ---- */

typedef struct vmca_search {
	aqtg_session *s;
	double bank;              /* rad, the most allowed */
	FILE *trace;              /* each speed tried, or NULL */
} vmca_search;

static int vmca_pred(double v, int *ok, char *why, size_t len, void *user, aqtg_err *e)
{
	vmca_search *vs = user;
	char extra[64];
	int rc;

	snprintf(extra, sizeof extra, "ias=%.10gkt", v / KT);
	rc = aqtg_session_trim(vs->s, extra, e);
	if (rc < 0 && rc != AQTG_TRIM_NOT_CONVERGED)
		return rc;
	*ok = aqtg_vmca_controllable(vs->s->m, vs->s->t, rc == 0, vs->bank, why, len);
	if (vs->trace)
		fprintf(vs->trace, "%8.2f kt  %-14s %s\n", v / KT, *ok ? "controllable" : "not",
			*ok ? "" : why);
	return 0;
}

int aqtg_session_vmca(aqtg_session *s, double lo, double hi, double bank, FILE *trace,
		      aqtg_vmca_result *r, aqtg_err *e)
{
	vmca_search vs = { s, bank, trace };

	return aqtg_vmca_bisect(vmca_pred, &vs, lo, hi, AQTG_VMCA_RESOLUTION, r, e);
}

static int run_vmca(aqtg_session *s, const char *arg, aqtg_err *e)
{
	double lo, hi;
	char *end;
	aqtg_vmca_result r;
	int rc;

	lo = strtod(arg, &end);
	if (end == arg || *end != ':' || (hi = strtod(end + 1, &end), *end) || !(lo > 0 && hi > lo))
		return aqtg_error(e, AQTG_EINPUT, "--vmca '%s': expected FROM:TO in kt IAS, "
				  "0 < FROM < TO, e.g. 40:90", arg);
	if ((rc = aqtg_session_vmca(s, lo * KT, hi * KT, 5 * DEG, stdout, &r, e)) < 0)
		return rc;
	switch (r.status) {
	case AQTG_VMCA_FOUND:
		printf("Vmca %.1f KIAS (%s): below it, at %.1f KIAS, %s\n", r.vmca / KT,
		       s->condition, r.lo / KT, r.why_lo);
		return 0;
	case AQTG_VMCA_BELOW:
		printf("Vmca below %.1f KIAS: every speed of %.1f to %.1f KIAS is controllable\n",
		       lo, lo, hi);
		return AQTG_TRIM_NOT_CONVERGED;
	default:
		printf("Vmca above %.1f KIAS: at %.1f KIAS already %s\n", hi, hi, r.why_lo);
		return AQTG_TRIM_NOT_CONVERGED;
	}
}

int aqtg_cmd_trim(int argc, char **argv)
{
	static const struct option opts[] = {
		{ "help", no_argument, NULL, 'h' },
		{ "conditions", required_argument, NULL, 'c' },
		{ "kinds", required_argument, NULL, 'k' },
		{ "set", required_argument, NULL, 's' },
		{ "json", no_argument, NULL, 'j' },
		{ "sweep", required_argument, NULL, 'S' },
		{ "output", required_argument, NULL, 'o' },
		{ "vmca", required_argument, NULL, 'V' },
		{ "quiet", no_argument, NULL, 'q' },
		{ "verbose", no_argument, NULL, 'v' },
		{ NULL, 0, NULL, 0 }
	};
	aqtg_session s;
	const char *sweep_arg = NULL, *out = NULL, *vmca_arg = NULL;
	int json = 0, c, st, rc;
	aqtg_err e;

	memset(&s, 0, sizeof s);
	aqtg_err_clear(&e);
	while ((c = getopt_long(argc, argv, AQTG_OPTSTRING("hc:k:s:S:o:qv"), opts, NULL)) != -1) {
		switch (c) {
		case 'c':
			s.conditions_path = optarg;
			break;
		case 'k':
			s.kinds_path = optarg;
			break;
		case 's':
			if (s.nsets >= AQTG_SESSION_MAX_SETS) {
				fprintf(stderr, "aqtg trim: more than %d --set\n", AQTG_SESSION_MAX_SETS);
				return AQTG_EXIT_USAGE;
			}
			s.sets[s.nsets++] = optarg;
			break;
		case 'j':
			json = 1;
			break;
		case 'S':
			sweep_arg = optarg;
			break;
		case 'o':
			out = optarg;
			break;
		case 'V':
			vmca_arg = optarg;
			break;
		default:
			if ((st = aqtg_cli_common("trim", SYNOPSIS, usage, c, argv)) != AQTG_CLI_GO_ON)
				return st;
			break;
		}
	}
	if (optind != argc - 2)
		return aqtg_cli_usage("trim", SYNOPSIS, "expected AIRCRAFT and CONDITION");
	if (out && !sweep_arg) {
		fprintf(stderr, "aqtg trim: -o writes a sweep: give --sweep\n");
		return AQTG_EXIT_USAGE;
	}
	s.aircraft_path = argv[optind];
	s.condition = argv[optind + 1];
	if ((out && (rc = aqtg_output_check(out, 1, &e)) < 0) ||
	    (rc = aqtg_session_open(&s, &e)) < 0)
		goto fail;
	if (vmca_arg && !sweep_arg) {
		rc = run_vmca(&s, vmca_arg, &e);
		if (rc < 0)
			goto fail;
		aqtg_session_close(&s);
		return aqtg_exit_status(rc);
	}
	if (sweep_arg) {
		rc = run_sweep(&s, sweep_arg, out, &e);
		if (rc < 0)
			goto fail;
		aqtg_session_close(&s);
		return aqtg_exit_status(rc);
	}
	rc = aqtg_session_trim(&s, NULL, &e);
	if (rc == AQTG_TRIM_NOT_CONVERGED && !s.kind)
		goto fail;
	if (rc == AQTG_TRIM_NOT_CONVERGED && aqtg_trim_kind_unavailable(s.kind))
		goto fail;
	if (rc < 0)
		goto fail;
	{
		aqtg_drift d;
		int have_drift = rc == 0 && aqtg_fly_drift(s.m, aqtg_trim_x(s.t), aqtg_trim_u(s.t),
							    10.0, &d, NULL) == 0;

		if (json)
			print_json(&s, rc, have_drift ? &d : NULL);
		else if (aqtg_verbosity > 0) {
			print_table(&s, rc);
			if (have_drift)
				printf("open loop, 10 s: drift alpha %.2e deg, beta %.2e deg, p %.2e, "
				       "q %.2e, r %.2e deg/s\n", d.alpha / DEG, d.beta / DEG,
				       d.p / DEG, d.q / DEG, d.r / DEG);
		}
	}
	if (rc != 0)
		fprintf(stderr, "aqtg trim: %s %s: no trim: %s\n", aqtg_aircraft_name(s.ac),
			s.condition, aqtg_trim_explain(s.t));
	aqtg_session_close(&s);
	return aqtg_exit_status(rc);
fail:
	fprintf(stderr, "aqtg trim: %s\n", e.msg);
	aqtg_session_close(&s);
	return aqtg_exit_status(rc);
}
