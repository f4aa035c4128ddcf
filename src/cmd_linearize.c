/* SPDX-FileCopyrightText: 2026 The aqtg developers
 * SPDX-License-Identifier: GPL-2.0-or-later */
/* aqtg linearize AIRCRAFT CONDITION: the linear model about a trim point,
 * its longitudinal and lateral-directional subsystems, and the named modes. */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "cmd_trim.h"
#include "cmd_util.h"
#include "io/h5write.h"
#include "qtg/results.h"
#include "solve/linearize.h"
#include "solve/modes.h"
#include "util/files.h"
#include "util/mem.h"

/* The one line of a usage error (cmd_util.h). */
#define SYNOPSIS "AIRCRAFT CONDITION [-c FILE] [-k FILE] [--set KEY=VALUE ...] [-o FILE.h5] [--json]"

static void usage(FILE *f)
{
	fprintf(f, "usage: aqtg linearize AIRCRAFT CONDITION [--conditions FILE] [--kinds FILE]\n"
		   "                 [--set KEY=VALUE ...] [--states A,B,...] [--inputs A,B,...]\n"
		   "                 [--outputs A,B,...] [-o FILE.h5] [--json]\n\n"
		   "Trim the aircraft for CONDITION (as aqtg trim), then linearise it there by\n"
		   "central differences (steps scaled per variable): xdot = A x + B u,\n"
		   "y = C x + D u.  Prints the modes (short period, phugoid, Dutch roll, roll,\n"
		   "spiral, ...) with their frequency, damping, period and time to half or\n"
		   "double amplitude.  -o writes A, B, C, D, the longitudinal (u, w, q, theta)\n"
		   "and lateral-directional (v, p, r, phi) subsystems, the trim point and the\n"
		   "modes to an HDF5 file, each matrix with its row and column names.\n\n"
		   "  --states LIST    states to keep (default: all), comma-separated\n"
		   "  --inputs LIST    inputs to keep (default: all)\n"
		   "  --outputs LIST   outputs to keep (default: all)\n"
		   "  -o, --output F   write the linear model (.h5)\n"
		   "      --json       print one JSON object\n"
		   "  -q, --quiet      print errors only; --json and -o are still written\n"
		   "  -v, --verbose    also the modes of the engine and actuator states\n"
		   "  -h, --help       show this help\n\n"
		   "Exit status: 0 done, 1 the condition does not trim, 2 bad usage or input,\n"
		   "3 internal error.\n");
}

static int model_fn(const double *x, const double *u, double *xd, double *y, void *user)
{
	return aqtg_model_eval(user, x, u, xd, y, NULL);
}

/* The indices of the comma-separated names (all when list is NULL). */
static int select_vars(const aqtg_model *m, aqtg_vkind k, const char *list, size_t **idx,
		       size_t *n, aqtg_err *e)
{
	size_t nv = aqtg_model_size(m, k);
	char buf[2048], *save = NULL;

	*idx = aqtg_calloc(nv ? nv : 1, sizeof **idx);
	*n = 0;
	if (!*idx)
		return aqtg_error(e, AQTG_ENOMEM, "out of memory");
	if (!list) {
		for (size_t i = 0; i < nv; i++)
			(*idx)[(*n)++] = i;
		return 0;
	}
	snprintf(buf, sizeof buf, "%s", list);
	for (char *p = strtok_r(buf, ",", &save); p; p = strtok_r(NULL, ",", &save)) {
		int i = aqtg_model_find(m, k, p);

		if (i < 0)
			return aqtg_error(e, AQTG_EINPUT, "this aircraft has no %s '%s'",
					  k == AQTG_VX ? "state" : k == AQTG_VU ? "input" : "output", p);
		if (*n < nv)
			(*idx)[(*n)++] = (size_t)i;
	}
	return 0;
}

typedef struct lin {
	size_t nx, nu, ny;
	size_t *ix, *iu, *iy;
	const char **xn, **un, **yn;
	double *A, *B, *C, *D;            /* selected */
	double *Af, *Bf, *Cf, *Df;        /* full */
	aqtg_modes *modes;
} lin;

static void lin_free(lin *L)
{
	aqtg_free(L->ix);
	aqtg_free(L->iu);
	aqtg_free(L->iy);
	aqtg_free(L->xn);
	aqtg_free(L->un);
	aqtg_free(L->yn);
	aqtg_free(L->A);
	aqtg_free(L->Af);
	aqtg_modes_destroy(L->modes);
}

static int build(const aqtg_session *s, lin *L, const char *sx, const char *su,
		 const char *sy, aqtg_err *e)
{
	const aqtg_model *m = s->m;
	size_t NX = aqtg_model_size(m, AQTG_VX), NU = aqtg_model_size(m, AQTG_VU);
	size_t NY = aqtg_model_size(m, AQTG_VY);
	aqtg_lin *ln = NULL;
	double *xs, *us;
	int rc;

	if ((rc = select_vars(m, AQTG_VX, sx, &L->ix, &L->nx, e)) < 0 ||
	    (rc = select_vars(m, AQTG_VU, su, &L->iu, &L->nu, e)) < 0 ||
	    (rc = select_vars(m, AQTG_VY, sy, &L->iy, &L->ny, e)) < 0)
		return rc;
	if (!L->nx)
		return aqtg_error(e, AQTG_EINPUT, "--states: no state kept");
	L->xn = aqtg_calloc(L->nx, sizeof *L->xn);
	L->un = aqtg_calloc(L->nu + 1, sizeof *L->un);
	L->yn = aqtg_calloc(L->ny + 1, sizeof *L->yn);
	L->Af = aqtg_calloc(NX * NX + NX * NU + NY * NX + NY * NU + NX + NU, sizeof(double));
	L->A = aqtg_calloc(L->nx * L->nx + L->nx * L->nu + L->ny * L->nx + L->ny * L->nu + 1,
			   sizeof(double));
	if (!L->xn || !L->un || !L->yn || !L->Af || !L->A)
		return aqtg_error(e, AQTG_ENOMEM, "out of memory");
	L->Bf = L->Af + NX * NX;
	L->Cf = L->Bf + NX * NU;
	L->Df = L->Cf + NY * NX;
	xs = L->Df + NY * NU;
	us = xs + NX;
	L->B = L->A + L->nx * L->nx;
	L->C = L->B + L->nx * L->nu;
	L->D = L->C + L->ny * L->nx;
	for (size_t i = 0; i < L->nx; i++)
		L->xn[i] = aqtg_model_var(m, AQTG_VX, L->ix[i])->name;
	for (size_t i = 0; i < L->nu; i++)
		L->un[i] = aqtg_model_var(m, AQTG_VU, L->iu[i])->name;
	for (size_t i = 0; i < L->ny; i++)
		L->yn[i] = aqtg_model_var(m, AQTG_VY, L->iy[i])->name;
	for (size_t i = 0; i < NX; i++)
		xs[i] = aqtg_model_var(m, AQTG_VX, i)->scale;
	for (size_t i = 0; i < NU; i++)
		us[i] = aqtg_model_var(m, AQTG_VU, i)->scale;
	if (!(ln = aqtg_lin_create(NX, NU, NY, e)))
		return e->code;
	if ((rc = aqtg_lin_set_x_scale(ln, xs, e)) < 0 || (rc = aqtg_lin_set_u_scale(ln, us, e)) < 0 ||
	    (rc = aqtg_lin_run(ln, model_fn, (void *)m, aqtg_trim_x(s->t), aqtg_trim_u(s->t),
			       L->Af, L->Bf, L->Cf, L->Df, e)) < 0) {
		aqtg_lin_destroy(ln);
		return rc;
	}
	aqtg_lin_destroy(ln);
	if ((rc = aqtg_lin_extract(L->Af, NX, NX, L->ix, L->nx, L->ix, L->nx, L->A, e)) < 0 ||
	    (L->nu && (rc = aqtg_lin_extract(L->Bf, NX, NU, L->ix, L->nx, L->iu, L->nu, L->B, e)) < 0) ||
	    (L->ny && (rc = aqtg_lin_extract(L->Cf, NY, NX, L->iy, L->ny, L->ix, L->nx, L->C, e)) < 0) ||
	    (L->ny && L->nu &&
	     (rc = aqtg_lin_extract(L->Df, NY, NU, L->iy, L->ny, L->iu, L->nu, L->D, e)) < 0))
		return rc;
	{
		double *sc = aqtg_calloc(L->nx, sizeof *sc);

		if (!sc)
			return aqtg_error(e, AQTG_ENOMEM, "out of memory");
		for (size_t i = 0; i < L->nx; i++)
			sc[i] = xs[L->ix[i]];
		L->modes = aqtg_modes_create(L->nx, e);
		rc = L->modes ? aqtg_modes_set_states(L->modes, L->xn, sc, e) : e->code;
		aqtg_free(sc);
		if (rc < 0 || (rc = aqtg_modes_run(L->modes, L->A, e)) < 0)
			return rc;
	}
	return 0;
}

static int is_shown(const aqtg_mode *md)
{
	return md->kind != AQTG_MODE_OTHER && md->kind != AQTG_MODE_POSITION &&
	       !(md->kind == AQTG_MODE_HEADING && fabs(md->re) < 1e-9);
}

static void print_modes(const lin *L)
{
	printf("%-20s %12s %12s %9s %9s %9s %9s %9s  %s\n", "mode", "re [1/s]", "im [rad/s]",
	       "wn", "zeta", "period", "t_half", "t_double", "dominant state");
	for (size_t k = 0; k < aqtg_modes_count(L->modes); k++) {
		const aqtg_mode *md = aqtg_modes_get(L->modes, k);

		if (!is_shown(md) && aqtg_verbosity < 2)
			continue;
		printf("%-20s %12.5g %12.5g %9.4g %9.4g %9.4g %9.4g %9.4g  %s\n",
		       aqtg_mode_kind_name(md->kind), md->re, md->im, md->wn, md->zeta, md->period,
		       md->t_half, md->t_double, md->dominant < L->nx ? L->xn[md->dominant] : "");
	}
}

static void json_matrix(const char *key, const double *M, size_t r, size_t c)
{
	printf("  \"%s\": [", key);
	for (size_t i = 0; i < r; i++) {
		printf("%s[", i ? ", " : "");
		for (size_t j = 0; j < c; j++) {
			if (j)
				printf(", ");
			aqtg_json_number(stdout, M[i * c + j]);
		}
		printf("]");
	}
	printf("],\n");
}

static void json_names(const char *key, const char *const *n, size_t k)
{
	printf("  \"%s\": [", key);
	for (size_t i = 0; i < k; i++) {
		if (i)
			printf(", ");
		aqtg_json_string(stdout, n[i]);
	}
	printf("],\n");
}

static void print_json(const aqtg_session *s, const lin *L)
{
	printf("{\n  \"aircraft\": ");
	aqtg_json_string(stdout, aqtg_aircraft_name(s->ac));
	printf(",\n  \"condition\": ");
	aqtg_json_string(stdout, s->condition);
	printf(",\n  \"residual_max\": ");
	aqtg_json_number(stdout, aqtg_trim_residual_max(s->t));
	printf(",\n");
	json_names("states", L->xn, L->nx);
	json_names("inputs", L->un, L->nu);
	json_names("outputs", L->yn, L->ny);
	json_matrix("A", L->A, L->nx, L->nx);
	json_matrix("B", L->B, L->nx, L->nu);
	json_matrix("C", L->C, L->ny, L->nx);
	json_matrix("D", L->D, L->ny, L->nu);
	printf("  \"modes\": [");
	for (size_t k = 0, first = 1; k < aqtg_modes_count(L->modes); k++) {
		const aqtg_mode *md = aqtg_modes_get(L->modes, k);
		const double v[] = { md->re, md->im, md->wn, md->zeta, md->period, md->t_half,
				     md->t_double, md->tau };
		static const char *const names[] = { "re", "im", "wn", "zeta", "period", "t_half",
						     "t_double", "tau" };

		printf("%s\n    {\"name\": ", first ? "" : ",");
		first = 0;
		aqtg_json_string(stdout, aqtg_mode_kind_name(md->kind));
		for (int i = 0; i < 8; i++) {
			printf(", \"%s\": ", names[i]);
			aqtg_json_number(stdout, v[i]);
		}
		printf("}");
	}
	printf("\n  ]\n}\n");
}

/* A subsystem: A and B of the states and inputs named, where they exist. */
static int write_sub(aqtg_h5w *w, const aqtg_session *s, const lin *L, const char *group,
		     const char *const *xs, const char *const *us, aqtg_err *e)
{
	const aqtg_model *m = s->m;
	size_t NX = aqtg_model_size(m, AQTG_VX), NU = aqtg_model_size(m, AQTG_VU);
	size_t ix[16], iu[16], nx = 0, nu = 0;
	const char *xn[16], *un[16];
	double A[256], B[256];
	int rc;

	for (int i = 0; xs[i]; i++) {
		int k = aqtg_model_find(m, AQTG_VX, xs[i]);

		if (k >= 0) {
			ix[nx] = (size_t)k;
			xn[nx++] = xs[i];
		}
	}
	for (size_t i = 0; i < NU && nu < 16; i++) {
		const char *n = aqtg_model_var(m, AQTG_VU, i)->name;

		for (int j = 0; us[j]; j++)
			if (!strncmp(n, us[j], strlen(us[j]))) {
				iu[nu] = i;
				un[nu++] = n;
				break;
			}
	}
	if ((rc = aqtg_lin_extract(L->Af, NX, NX, ix, nx, ix, nx, A, e)) < 0 ||
	    (rc = aqtg_lin_extract(L->Bf, NX, NU, ix, nx, iu, nu, B, e)) < 0 ||
	    (rc = aqtg_h5w_group_begin(w, group, e)) < 0 ||
	    (rc = aqtg_h5w_matrix(w, "A", A, nx, nx, xn, xn, "state matrix", e)) < 0 ||
	    (rc = aqtg_h5w_matrix(w, "B", B, nx, nu, xn, un, "input matrix", e)) < 0)
		return rc;
	return aqtg_h5w_group_end(w, e);
}

static int write_h5(const char *path, const aqtg_session *s, const lin *L, aqtg_err *e)
{
	static const char *const lon_x[] = { "u", "w", "q", "theta", NULL };
	static const char *const lon_u[] = { "column", "throttle", NULL };
	static const char *const lat_x[] = { "v", "p", "r", "phi", NULL };
	static const char *const lat_u[] = { "wheel", "pedal", NULL };
	aqtg_h5w *w = NULL;
	double *col = aqtg_calloc(L->nx + L->nu + L->ny + 1, sizeof *col);
	int rc;

	if (!col) {
		rc = aqtg_error(e, AQTG_ENOMEM, "out of memory");
		goto done;
	}
	if ((rc = aqtg_h5w_create(path, 1, &w, e)) < 0 ||
	    (rc = aqtg_h5w_attr_string(w, "/", "aircraft", aqtg_aircraft_name(s->ac), e)) < 0 ||
	    (rc = aqtg_h5w_attr_string(w, "/", "condition", s->condition, e)) < 0 ||
	    (rc = aqtg_h5w_attr_double(w, "/", "residual_max", aqtg_trim_residual_max(s->t), e)) < 0 ||
	    (rc = aqtg_h5w_attr_strings(w, "/", "states", L->xn, L->nx, e)) < 0 ||
	    (rc = aqtg_h5w_attr_strings(w, "/", "inputs", L->un, L->nu, e)) < 0 ||
	    (rc = aqtg_h5w_attr_strings(w, "/", "outputs", L->yn, L->ny, e)) < 0 ||
	    (rc = aqtg_h5w_matrix(w, "A", L->A, L->nx, L->nx, L->xn, L->xn, "state matrix, d xdot / d x", e)) < 0 ||
	    (rc = aqtg_h5w_matrix(w, "B", L->B, L->nx, L->nu, L->xn, L->un, "input matrix, d xdot / d u", e)) < 0 ||
	    (rc = aqtg_h5w_matrix(w, "C", L->C, L->ny, L->nx, L->yn, L->xn, "output matrix, d y / d x", e)) < 0 ||
	    (rc = aqtg_h5w_matrix(w, "D", L->D, L->ny, L->nu, L->yn, L->un, "feedthrough matrix, d y / d u", e)) < 0)
		goto done;
	for (size_t i = 0; i < L->nx; i++)
		col[i] = aqtg_trim_x(s->t)[L->ix[i]];
	if ((rc = aqtg_h5w_array(w, "x0", col, L->nx, "SI", "trimmed states, in the order of the attribute states", e)) < 0)
		goto done;
	for (size_t i = 0; i < L->nu; i++)
		col[i] = aqtg_trim_u(s->t)[L->iu[i]];
	if ((rc = aqtg_h5w_array(w, "u0", col, L->nu, "SI", "trimmed inputs", e)) < 0)
		goto done;
	for (size_t i = 0; i < L->ny; i++)
		col[i] = aqtg_trim_y(s->t)[L->iy[i]];
	if ((rc = aqtg_h5w_array(w, "y0", col, L->ny, "SI", "outputs at the trim", e)) < 0 ||
	    (rc = write_sub(w, s, L, "longitudinal", lon_x, lon_u, e)) < 0 ||
	    (rc = write_sub(w, s, L, "lateral", lat_x, lat_u, e)) < 0 ||
	    (rc = aqtg_results_write_modes(w, L->modes, e)) < 0)
		goto done;
	rc = aqtg_h5w_commit(w, e);
done:
	aqtg_h5w_destroy(w);
	aqtg_free(col);
	return rc;
}

int aqtg_cmd_linearize(int argc, char **argv)
{
	static const struct option opts[] = {
		{ "help", no_argument, NULL, 'h' },
		{ "conditions", required_argument, NULL, 'c' },
		{ "kinds", required_argument, NULL, 'k' },
		{ "set", required_argument, NULL, 's' },
		{ "states", required_argument, NULL, 'X' },
		{ "inputs", required_argument, NULL, 'U' },
		{ "outputs", required_argument, NULL, 'Y' },
		{ "output", required_argument, NULL, 'o' },
		{ "json", no_argument, NULL, 'j' },
		{ "quiet", no_argument, NULL, 'q' },
		{ "verbose", no_argument, NULL, 'v' },
		{ NULL, 0, NULL, 0 }
	};
	aqtg_session s;
	lin L;
	const char *sx = NULL, *su = NULL, *sy = NULL, *out = NULL;
	int json = 0, c, rc, st;
	aqtg_err e;

	memset(&s, 0, sizeof s);
	memset(&L, 0, sizeof L);
	aqtg_err_clear(&e);

	while ((c = getopt_long(argc, argv, AQTG_OPTSTRING("hc:k:s:o:qv"), opts, NULL)) != -1) {
		switch (c) {
		case 'c': s.conditions_path = optarg; break;
		case 'k': s.kinds_path = optarg; break;
		case 's':
			if (s.nsets >= AQTG_SESSION_MAX_SETS)
				return AQTG_EXIT_USAGE;
			s.sets[s.nsets++] = optarg;
			break;
		case 'X': sx = optarg; break;
		case 'U': su = optarg; break;
		case 'Y': sy = optarg; break;
		case 'o': out = optarg; break;
		case 'j': json = 1; break;
		default:
			if ((st = aqtg_cli_common("linearize", SYNOPSIS, usage, c, argv)) != AQTG_CLI_GO_ON)
				return st;
			break;
		}
	}
	if (optind != argc - 2)
		return aqtg_cli_usage("linearize", SYNOPSIS, "expected AIRCRAFT and CONDITION");
	s.aircraft_path = argv[optind];
	s.condition = argv[optind + 1];
	if ((out && (rc = aqtg_output_check(out, 1, &e)) < 0) ||
	    (rc = aqtg_session_open(&s, &e)) < 0)
		goto fail;
	rc = aqtg_session_trim(&s, NULL, &e);
	if (rc == AQTG_TRIM_NOT_CONVERGED) {
		fprintf(stderr, "aqtg linearize: %s %s: no trim to linearise about: %s\n",
			aqtg_aircraft_name(s.ac), s.condition,
			s.kind && !aqtg_trim_kind_unavailable(s.kind) ? aqtg_trim_explain(s.t) : e.msg);
		goto done;
	}
	if (rc < 0 || (rc = build(&s, &L, sx, su, sy, &e)) < 0)
		goto fail;
	if (out && (rc = write_h5(out, &s, &L, &e)) < 0)
		goto fail;
	if (json) {
		print_json(&s, &L);
	} else if (aqtg_verbosity > 0) {
		printf("linearize %s %s: trim residual %.2e; %zu states, %zu inputs, %zu outputs\n",
		       aqtg_aircraft_name(s.ac), s.condition, aqtg_trim_residual_max(s.t), L.nx,
		       L.nu, L.ny);
		print_modes(&L);
		if (out)
			printf("wrote %s\n", out);
	}
	goto done;
fail:
	fprintf(stderr, "aqtg linearize: %s\n", e.msg);
done:
	lin_free(&L);
	aqtg_session_close(&s);
	return aqtg_exit_status(rc);
}
