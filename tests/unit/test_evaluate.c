/* SPDX-FileCopyrightText: 2026 The aqtg developers
 * SPDX-License-Identifier: GPL-2.0-or-later */
/* Evaluating a case: extractors wired to tolerances on recordings made
 * here, with known answers. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <stdlib.h>

#include "fly/record.h"
#include "io/yamlx.h"
#include "judge/evaluate.h"
#include "judge/provenance.h"
#include "solve/modes.h"
#include "tap.h"

static aqtg_evals *read(const char *text, aqtg_ydoc **doc, aqtg_err *e)
{
	aqtg_evals *ev = NULL;

	if (aqtg_ydoc_load_string(doc, "plan.yaml", text, strlen(text), e) < 0)
		return NULL;
	if (aqtg_evals_read(aqtg_y_find(aqtg_ydoc_root(*doc), "evaluate"), &ev, e) < 0)
		return NULL;
	return ev;
}

/* The SI units of the signals of the data tests' recording. */
static const char *si_units(const char *name, void *user)
{
	(void)user;
	return !strcmp(name, "h") ? "m" : !strcmp(name, "ias") ? "m/s" : NULL;
}

/* The Dutch roll of Table B2C 2.d.7 (period 2-5 s, 1/2-2 cycles to half
 * amplitude), on a sideslip that is an exact damped sinusoid after a
 * doublet, and on one that grows: the period and the cycles to half
 * amplitude, T ln2 / (T sigma), against their closed forms, and beside
 * them the linear model's from a lateral matrix whose Dutch roll eigenvalue
 * is -sigma +- i omega by construction. */
static void check_dutch_roll(void)
{
	const double pi = acos(-1.0), T = 2.74, zeta = 0.18;
	const double wd = 2 * pi / T, sg = zeta * wd / sqrt(1 - zeta * zeta), sg_div = -0.2;
	const double cyc = log(2) / (sg * T), cyc_div = log(2) / (sg_div * T);
	/* v, p, r, phi: the Dutch roll on (v, r), roll subsidence and spiral apart */
	const double A[16] = { -sg, 0, 10 * wd, 0,  0, -3.5, 0, 0,
			       -wd / 10, 0, -sg, 0,  0, 1, 0, -0.04 };
	const char *const names[4] = { "v", "p", "r", "phi" };
	const double scales[4] = { 1, 0.1, 0.1, 0.1 };
	aqtg_modes *md = NULL;
	aqtg_rec *rec;
	aqtg_err e;
	aqtg_ydoc *doc = NULL;
	aqtg_evals *ev;
	aqtg_eval_result r[5];

	aqtg_err_clear(&e);
	md = aqtg_modes_create(4, &e);
	if (!tap_ok(md && aqtg_modes_set_states(md, names, scales, &e) == 0 &&
		    aqtg_modes_run(md, A, &e) == 0, "Dutch roll: the lateral matrix analysed"))
		tap_diag("%s", e.msg);
	aqtg_rec_create(2, &rec, &e);
	aqtg_rec_set_signal(rec, 0, "beta", "rad", "sideslip", &e);
	aqtg_rec_set_signal(rec, 1, "beta_div", "rad", "sideslip, divergent", &e);
	for (int k = 0; k <= 1250; k++) {
		double t = 0.02 * k, tau = t < 4 ? 0 : t - 4;
		double v[2] = { 0.02 * exp(-sg * tau) * cos(wd * tau),
				0.001 * exp(-sg_div * tau) * cos(wd * tau) };

		aqtg_rec_append(rec, t, v, &e);
	}
	ev = read("evaluate:\n"
		  "  - {name: period, extract: oscillation, quantity: period, of: beta, from: 4 s, range: [2 s, 5 s], mode: dutch_roll}\n"
		  "  - {name: cycles, extract: oscillation, quantity: cycles_half, of: beta, from: 4 s, range: [0.5, 2], mode: dutch_roll}\n"
		  "  - {name: cycles div, extract: oscillation, quantity: cycles_half, of: beta_div, from: 4 s, range: [0.5, 2]}\n"
		  "  - {name: half or double, extract: oscillation, quantity: cycles, of: beta_div, from: 4 s, range: [0.5, 2]}\n"
		  "  - {name: no spiral pair, extract: oscillation, quantity: period, of: beta, from: 4 s, range: [2 s, 5 s], mode: phugoid}\n",
		  &doc, &e);
	if (!tap_ok(ev && aqtg_evals_count(ev) == 5, "Dutch roll: five quantities read"))
		tap_diag("%s", e.msg);
	aqtg_evals_run(ev, rec, NULL, md, r);
	/* the peaks refined by parabolas at 50 Hz: 0.2 % in period, 1 % in the
	 * decrement (test_extract.c's short period, a mode as fast) */
	tap_ok(r[0].verdict == AQTG_PASS, "Dutch roll period 2.74 s is in 2-5 s");
	tap_near(r[0].value, T, 0, 2e-3, "  the period %.4g s to 0.2 %%", r[0].value);
	tap_near(r[0].linear, T, 0, 1e-9, "  the linear model's beside it (%.6g s)", r[0].linear);
	tap_ok(r[1].verdict == AQTG_PASS, "cycles to half amplitude %.4g in 1/2-2", r[1].value);
	tap_near(r[1].value, cyc, 0, 1e-2, "  %.4g cycles to 1 %% (ln2 / (sigma T))", cyc);
	tap_near(r[1].linear, cyc, 0, 1e-9, "  the linear model's: %.4g", r[1].linear);
	tap_ok(r[2].verdict == AQTG_FAIL && r[2].value < 0,
	       "a growing oscillation fails cycles_half (%.4g: minus the cycles to double)", r[2].value);
	tap_near(r[2].value, cyc_div, 0, 1e-2, "  %.4g to 1 %%", cyc_div);
	tap_ok(r[3].verdict == AQTG_PASS && r[3].value > 0,
	       "where cycles (half or double) would pass it: %.4g cycles to double", r[3].value);
	tap_ok(r[4].verdict == AQTG_PASS && isnan(r[4].linear) && strstr(r[4].how, "has no phugoid"),
	       "a mode the linear model lacks: said, no number");
	aqtg_evals_destroy(ev);
	aqtg_ydoc_destroy(doc);
	aqtg_rec_destroy(rec);
	aqtg_modes_destroy(md);
}

/* Quantities of one signal over two windows, one after the other in the
 * plan as a period and its cycles are: each its own window's (the fit of
 * the first kept for the next quantity of the same window only).  The
 * signal rings at 2.74 s until 14 s, then at 4 s. */
static void check_osc_windows(void)
{
	const double pi = acos(-1.0), T1 = 2.74, T2 = 4.0;
	aqtg_rec *rec;
	aqtg_err e;
	aqtg_ydoc *doc = NULL;
	aqtg_evals *ev;
	aqtg_eval_result r[3];

	aqtg_err_clear(&e);
	aqtg_rec_create(1, &rec, &e);
	aqtg_rec_set_signal(rec, 0, "beta", "rad", "sideslip", &e);
	for (int k = 0; k <= 1750; k++) {
		double t = 0.02 * k, tau = t < 14 ? t - 4 : t - 14, w = 2 * pi / (t < 14 ? T1 : T2);
		double v = t < 4 ? 0.02 : 0.02 * exp(-0.05 * tau) * cos(w * tau);

		aqtg_rec_append(rec, t, &v, &e);
	}
	ev = read("evaluate:\n"
		  "  - {name: first, extract: oscillation, quantity: period, of: beta, from: 4 s, to: 13.9 s, range: [2 s, 5 s]}\n"
		  "  - {name: second, extract: oscillation, quantity: period, of: beta, from: 14 s, range: [2 s, 5 s]}\n"
		  "  - {name: second again, extract: oscillation, quantity: period, of: beta, from: 14 s, range: [2 s, 5 s]}\n",
		  &doc, &e);
	if (!tap_ok(ev && aqtg_evals_count(ev) == 3, "two windows: three quantities read"))
		tap_diag("%s", e.msg);
	aqtg_evals_run(ev, rec, NULL, NULL, r);
	tap_near(r[0].value, T1, 0, 2e-3, "the first window's period %.4g s is its own, 2.74 s", r[0].value);
	tap_near(r[1].value, T2, 0, 2e-3, "the second window's %.4g s is its own, 4 s", r[1].value);
	tap_ok(r[2].value == r[1].value && !strcmp(r[2].how, r[1].how),
	       "the same window again: the same period and fit (%s)", r[2].how);
	aqtg_evals_destroy(ev);
	aqtg_ydoc_destroy(doc);
	aqtg_rec_destroy(rec);
}

/* reported: a quantity shown beside a published value, not judged: its
 * verdict REPORTED with its value and the reference in SI, left out of the
 * case's verdict (PASS with the others passing, NOT EVALUATED when nothing
 * else is judged), and refused with a tolerance beside it, with not_traced:,
 * or with an empty reason. */
static void check_reported(void)
{
	const double kt = 1852.0 / 3600;
	aqtg_rec *rec;
	aqtg_err e;
	aqtg_ydoc *doc = NULL;
	aqtg_evals *ev;
	aqtg_eval_result r[3];
	char why[512];
	static const char *const bad[][2] = {
		{ "  - {name: x, extract: snapshot, of: ias, reported: \"\"}\n", "expected why the quantity is reported" },
		{ "  - {name: x, extract: snapshot, of: ias, reported: why, range: [1 kt, 2 kt]}\n", "it takes no range:" },
		{ "  - {name: x, extract: snapshot, of: ias, reported: why, reference: 60 kt, abs: 3 kt}\n", "it takes no abs:" },
		{ "  - {name: x, extract: snapshot, of: ias, reported: why, not_traced: why}\n", "one of them" },
		{ "  - {name: x, extract: snapshot, of: ias, reported: why, tolerance: {library: B2A 2.c.8, quantity: airspeed}}\n", "it takes no tolerance:" },
	};

	aqtg_err_clear(&e);
	aqtg_rec_create(1, &rec, &e);
	aqtg_rec_set_signal(rec, 0, "ias", "m/s", "indicated airspeed", &e);
	for (int k = 0; k <= 100; k++) {
		double v = 61.5 * kt;

		aqtg_rec_append(rec, 0.1 * k, &v, &e);
	}
	ev = read("evaluate:\n"
		  "  - {name: stall speed, extract: snapshot, of: ias, reference: 62 kt, reported: \"no generic range\"}\n"
		  "  - {name: held, extract: snapshot, of: ias, range: [60 kt, 63 kt]}\n"
		  "  - {name: alone, extract: snapshot, of: ias, reported: \"nothing published\"}\n", &doc, &e);
	if (!tap_ok(ev && aqtg_evals_count(ev) == 3, "reported: three quantities read"))
		tap_diag("%s", e.msg);
	aqtg_evals_run(ev, rec, NULL, NULL, r);
	tap_ok(r[0].verdict == AQTG_REPORTED, "reported: verdict %s", aqtg_verdict_name(r[0].verdict));
	tap_near(r[0].value, 61.5 * kt, 0, 1e-12, "  its value, 61.5 kt in m/s");
	tap_near(r[0].reference, 62 * kt, 0, 1e-12, "  the published 62 kt beside it, in m/s");
	tap_ok(isnan(r[0].lo) && isnan(r[0].hi), "  no accepted range");
	tap_ok(strstr(r[0].why, "reported, not judged: no generic range") != NULL, "  why: %s", r[0].why);
	tap_ok(!strcmp(r[0].display_unit, "kt"), "  shown in the reference's kt (%s)", r[0].display_unit);
	tap_ok(r[2].verdict == AQTG_REPORTED && isnan(r[2].reference), "reported alone: no reference");
	tap_ok(aqtg_evals_verdict(r, 3, why, sizeof why) == AQTG_PASS,
	       "the case PASSes on its judged quantity, the reported ones left out");
	tap_ok(aqtg_evals_verdict(r, 1, why, sizeof why) == AQTG_NOT_EVALUATED &&
	       strstr(why, "only reported quantities"), "only reported: NOT EVALUATED, said (%s)", why);
	r[1].verdict = AQTG_FAIL;
	tap_ok(aqtg_evals_verdict(r, 3, why, sizeof why) == AQTG_FAIL, "  FAIL with the judged one failing");
	aqtg_evals_destroy(ev);
	aqtg_ydoc_destroy(doc);
	doc = NULL;
	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
		char text[512];

		snprintf(text, sizeof text, "evaluate:\n%s", bad[i][0]);
		aqtg_err_clear(&e);
		ev = read(text, &doc, &e);
		tap_ok(!ev && strstr(e.msg, bad[i][1]) && strstr(e.msg, "plan.yaml:2:"),
		       "reported refused at its line: %s", e.msg);
		aqtg_evals_destroy(ev);
		aqtg_ydoc_destroy(doc);
		doc = NULL;
	}
	aqtg_rec_destroy(rec);
}

/* extract: engine with the throttle: from: is where the throttle's movement
 * is looked for, and the times run from that movement (aqtg-testplan(5)).
 * A fixed bug: from: was taken as the movement itself, so a plan looking
 * from 1 s for a movement at 2 s judged every time 1 s too long.  The power
 * falls as a first-order lag of 1 s from the movement, so that its 90 %
 * and 10 % times are tau ln 10 and tau ln(10/9). */
static void check_engine_from(void)
{
	const double tau = 1.0, p0 = 150e3, dt = 0.02;
	/* the movement as the extractor finds it: 1e-6 of the lever's travel
	 * past the last sample at 1 */
	const double te = 1.98 + 1e-6 * dt;
	aqtg_rec *rec;
	aqtg_err e;
	aqtg_ydoc *doc = NULL;
	aqtg_evals *ev;
	aqtg_eval_result r[4];

	aqtg_err_clear(&e);
	aqtg_rec_create(2, &rec, &e);
	aqtg_rec_set_signal(rec, 0, "throttle_1", "1", "throttle", &e);
	aqtg_rec_set_signal(rec, 1, "shaft_power_1", "W", "shaft power", &e);
	for (int k = 0; k <= 1500; k++) {
		double t = dt * k;
		double v[2] = { t < 2 - dt / 2 ? 1 : 0, t <= te ? p0 : p0 * exp(-(t - te) / tau) };

		aqtg_rec_append(rec, t, v, &e);
	}
	ev = read("evaluate:\n"
		  "  - {name: Tt, extract: engine, quantity: tt, of: shaft_power_1, with: throttle_1, from: 1 s, range: [2 s, 4 s]}\n"
		  "  - {name: Ti, extract: engine, quantity: ti, of: shaft_power_1, with: throttle_1, from: 1 s, at_least: 0 s}\n"
		  "  - {name: Tt at 0, extract: engine, quantity: tt, of: shaft_power_1, with: throttle_1, range: [2 s, 4 s]}\n"
		  "  - {name: Tt no lever, extract: engine, quantity: tt, of: shaft_power_1, from: 1.98 s, range: [2 s, 4 s]}\n",
		  &doc, &e);
	if (!tap_ok(ev && aqtg_evals_count(ev) == 4, "engine from: four quantities read"))
		tap_diag("%s", e.msg);
	aqtg_evals_run(ev, rec, NULL, NULL, r);
	tap_near(r[0].value, tau * log(10), 0, 2e-3,
		 "engine, from 1 s: Tt %.4g s from the movement at 1.98 s, not from 1 s (tau ln 10)", r[0].value);
	tap_ok(strstr(r[0].how, "movement at 1.98 s") != NULL, "  the how names the movement's time (%s)", r[0].how);
	tap_near(r[1].value, tau * log(10.0 / 9.0), 0, 2e-3, "engine, from 1 s: Ti %.4g s (tau ln 10/9)", r[1].value);
	tap_near(r[2].value, r[0].value, 0, 1e-12, "  the same without from:");
	tap_near(r[3].value, tau * log(10), 0, 2e-3, "  without the lever, from: is the movement (%.4g s)", r[3].value);
	aqtg_evals_destroy(ev);
	aqtg_ydoc_destroy(doc);
	aqtg_rec_destroy(rec);
}

/* extract: vmca: the speed a case's search found, judged without the
 * recording (a case whose flight did not fly still has it), or recorded
 * without a verdict (not_traced:); and the entries refused. */
static void check_vmca(void)
{
	const double kt = 1852.0 / 3600;
	aqtg_case_found found = { 1, 58.46 * kt, "58.5 KIAS, by bisection ..." }, none = { 0 };
	aqtg_case_found nan_found = { 1, NAN, "above 40.0 KIAS: at 40.0 KIAS already ..." };
	aqtg_err e;
	aqtg_ydoc *doc = NULL;
	aqtg_evals *ev;
	aqtg_eval_result r[3];

	aqtg_err_clear(&e);
	ev = read("evaluate:\n"
		  "  - {name: Vmca, extract: vmca, of: ias, reference: 66 kt, abs: 3 kt}\n"
		  "  - {name: Vmca untraced, extract: vmca, of: ias, not_traced: \"no POH here\"}\n"
		  "  - {name: Vmca bracket, extract: vmca, of: ias, range: [40 kt, 90 kt]}\n", &doc, &e);
	if (!tap_ok(ev && aqtg_evals_count(ev) == 3, "vmca: three quantities read"))
		tap_diag("%s", e.msg);
	tap_ok(aqtg_evals_find_extractor(ev, "vmca") != NULL &&
	       aqtg_evals_find_extractor(ev, "stall") == NULL, "  found by its extractor");
	aqtg_evals_run_found(ev, NULL, "the trim failed", NULL, &found, r);
	tap_ok(r[0].verdict == AQTG_FAIL, "58.46 kt against 66 +- 3 kt: FAIL, not flown or not");
	tap_near(r[0].value, 58.46 * kt, 1e-12, 0, "  the value is the search's, in m/s");
	tap_near(r[0].lo, 63 * kt, 1e-9, 0, "  accepted from 63 kt");
	tap_near(r[0].hi, 69 * kt, 1e-9, 0, "  to 69 kt");
	tap_str(r[0].unit, "m/s", "  its unit SI");
	tap_ok(strstr(r[0].how, "58.5 KIAS, by bisection") != NULL, "  how: the search's words");
	tap_ok(r[1].verdict == AQTG_NOT_EVALUATED && r[1].value == 58.46 * kt &&
	       !strcmp(r[1].why, "reference not traced: no POH here"),
	       "not_traced: the value kept, NOT EVALUATED with its reason");
	tap_ok(r[2].verdict == AQTG_PASS, "inside a range: PASS");
	found.vmca = 64 * kt;
	aqtg_evals_run_found(ev, NULL, NULL, NULL, &found, r);
	tap_ok(r[0].verdict == AQTG_PASS && fabs(r[0].margin - 1 * kt) < 1e-9,
	       "64 kt against 66 +- 3 kt: PASS by 1 kt");
	aqtg_evals_run_found(ev, NULL, NULL, NULL, &nan_found, r);
	tap_ok(r[0].verdict == AQTG_NOT_EVALUATED && strstr(r[0].why, "no Vmca in the search's "
	       "bracket: above 40.0 KIAS"), "no Vmca in the bracket: NOT EVALUATED, with why");
	aqtg_evals_run_found(ev, NULL, NULL, NULL, &none, r);
	tap_ok(r[0].verdict == AQTG_NOT_EVALUATED && strstr(r[0].why, "no Vmca search"),
	       "no search: NOT EVALUATED");
	aqtg_evals_destroy(ev);
	aqtg_ydoc_destroy(doc);
	doc = NULL;
	ev = read("evaluate:\n  - {name: v, extract: vmca, of: tas, range: [40 kt, 90 kt]}\n", &doc, &e);
	tap_ok(!ev && e.code == AQTG_EINPUT && strstr(e.msg, "evaluate[0].of: "
	       "expected of: ias"), "of: other than ias refused at its key");
	aqtg_ydoc_destroy(doc);
	doc = NULL;
	ev = read("evaluate:\n  - {name: v, extract: vmca, of: ias, not_traced: \"x\", at_most: 90 kt}\n",
		  &doc, &e);
	tap_ok(!ev && e.code == AQTG_EINPUT && strstr(e.msg, "not_traced: records the quantity "
	       "without a verdict"), "not_traced beside a tolerance of its own refused");
	aqtg_ydoc_destroy(doc);
	doc = NULL;
	ev = read("evaluate:\n  - {name: v, extract: snapshot, of: ias, not_traced: \"\"}\n", &doc, &e);
	tap_ok(!ev && e.code == AQTG_EINPUT && strstr(e.msg, "found an empty text"),
	       "an empty not_traced refused");
	aqtg_ydoc_destroy(doc);
}

int main(void)
{
	const double pi = acos(-1.0), T = 40, zeta = 0.1;
	const double wn = 2 * pi / T / sqrt(1 - zeta * zeta);
	aqtg_rec *rec;
	aqtg_err e;
	aqtg_ydoc *doc = NULL;
	aqtg_evals *ev;
	aqtg_eval_result r[8];
	char why[512];

	/* A damped oscillation of theta (period 40 s, zeta 0.1) and a roll at a
	 * steady -10 deg/s after 1 s. */
	aqtg_rec_create(3, &rec, &e);
	aqtg_rec_set_signal(rec, 0, "theta", "rad", "pitch", &e);
	aqtg_rec_set_signal(rec, 1, "p", "rad/s", "roll rate", &e);
	aqtg_rec_set_signal(rec, 2, "phi", "rad", "bank", &e);
	for (int k = 0; k <= 9000; k++) {
		double t = 0.02 * k, p = t < 1 ? 0 : -10 * pi / 180;
		double v[3] = { 0.05 * exp(-zeta * wn * t) * cos(2 * pi * t / T), p,
				t < 1 ? 0 : p * (t - 1) };

		aqtg_rec_append(rec, t, v, &e);
	}
	aqtg_rec_add_event(rec, "bank_30", 4.0, &e);
	ev = read("evaluate:\n"
		  "  - {name: period, extract: oscillation, quantity: period, of: theta, range: [30 s, 60 s], source: \"QTG.md 2.c.(9)\"}\n"
		  "  - {name: period, extract: oscillation, quantity: period, of: theta, range: [41 s, 60 s], source: {by: hand}}\n"
		  "  - {name: damping, extract: oscillation, quantity: zeta, of: theta, reference: 0.1, abs: 0.02}\n"
		  "  - {name: roll rate, extract: roll_rate, quantity: p_mean, of: p, from: 2 s, to: 8 s, magnitude: true, range: [4 deg/s, 25 deg/s]}\n"
		  "  - {name: bank at event, extract: at_event, event: bank_30, of: phi, reference: -30 deg, abs: 0.5 deg}\n"
		  "  - {name: bank at no event, extract: at_event, event: nothing, of: phi, at_most: 1 deg}\n"
		  "  - {name: roll rate sign, extract: snapshot, of: p, from: 2 s, to: 8 s, trend: negative}\n"
		  "  - {name: missing signal, extract: snapshot, of: q, at_most: 1 deg/s}\n", &doc, &e);
	if (!tap_ok(ev && aqtg_evals_count(ev) == 8, "eight quantities read"))
		tap_diag("%s", e.msg);
	aqtg_evals_run(ev, rec, NULL, NULL, r);
	tap_ok(r[0].verdict == AQTG_PASS, "period 40 s is in 30-60 s");
	tap_str(r[0].source, "QTG.md 2.c.(9)", "  the tolerance's source carried to the result");
	tap_str(r[1].source, "", "  a source that is not a text: none carried");
	tap_str(r[2].source, "", "  no source: an empty one");
	tap_near(r[0].value, T, 0.05, 0, "  the period extracted (%.4g s)", r[0].value);
	tap_ok(r[1].verdict == AQTG_FAIL && r[1].margin < 0, "period 40 s is not in 41-60 s");
	tap_ok(r[2].verdict == AQTG_PASS, "damping 0.1 within 0.02 (%.4g)", r[2].value);
	tap_ok(r[3].verdict == AQTG_PASS, "roll rate magnitude in 4-25 deg/s");
	tap_near(r[3].value, 10 * pi / 180, 1e-9, 0, "  10 deg/s");
	tap_ok(r[4].verdict == AQTG_PASS, "bank at the event (-30 deg at 4 s)");
	tap_ok(r[5].verdict == AQTG_NOT_EVALUATED && strstr(r[5].why, "did not happen"),
	       "an event that did not happen: not evaluated, with the reason");
	tap_ok(r[6].verdict == AQTG_PASS, "a negative trend");
	tap_ok(r[7].verdict == AQTG_NOT_EVALUATED && strstr(r[7].why, "no signal 'q'"),
	       "a missing signal: not evaluated, named");
	tap_ok(aqtg_evals_verdict(r, 8, why, sizeof why) == AQTG_FAIL, "one FAIL fails the case");
	tap_ok(aqtg_evals_verdict(r, 1, why, sizeof why) == AQTG_PASS, "all PASS passes");
	tap_ok(aqtg_evals_verdict(r + 5, 1, why, sizeof why) == AQTG_NOT_EVALUATED &&
	       strstr(why, "did not happen"), "not evaluated says why");
	tap_ok(aqtg_evals_verdict(r, 0, why, sizeof why) == AQTG_NOT_EVALUATED &&
	       strstr(why, "validation data"), "no quantity: not evaluated, needs validation data");
	aqtg_evals_run(ev, NULL, "the trim failed", NULL, r);
	tap_ok(r[0].verdict == AQTG_NOT_EVALUATED && strstr(r[0].why, "the trim failed"),
	       "a case not flown: not evaluated, with the case's reason");
	aqtg_evals_destroy(ev);
	aqtg_ydoc_destroy(doc);
	doc = NULL;

	/* A band against data on their own clock (event at 100 s, aligned at
	 * 2 s of the flight): the series written for the report is the data
	 * moved to the flight's clock, each row with the band about it.  The
	 * data follow phi = -10 deg/s (t - 1) but for one sample 2 deg off. */
	{
		char path[] = "/tmp/aqtg-band-XXXXXX";
		int fd = mkstemp(path);
		FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
		char text[512];

		if (f) {
			fprintf(f, "time[s],bank[deg]\n");
			for (int k = 0; k <= 40; k++)
				fprintf(f, "%g,%g\n", 100 + 0.25 * k, -10 * (1 + 0.25 * k) - (k == 20 ? 2 : 0));
			fclose(f);
		}
		snprintf(text, sizeof text, "evaluate:\n"
			 "  - {name: bank history, extract: band, of: phi, aligned_at: 2 s, to: 9 s,\n"
			 "     data: {file: %s, column: bank, event: 100 s}, abs: 1 deg, pct: 2}\n", path);
		ev = read(text, &doc, &e);
		if (!tap_ok(ev != NULL, "a band read"))
			tap_diag("%s", e.msg);
		aqtg_evals_run(ev, rec, NULL, NULL, r);
		tap_ok(r[0].verdict == AQTG_FAIL, "the sample 2 deg off fails a band of 1 deg or 2 %%");
		/* Data 0..10 s after the event, cut at 9 s: 37 rows, the first at 2 s. */
		tap_ok(r[0].nband == 37 && r[0].of && !strcmp(r[0].of, "phi"), "37 rows of the data "
		       "inside the window (%zu)", r[0].nband);
		if (r[0].nband == 37) {
			const double *b = r[0].band, d = pi / 180;

			tap_near(b[0], 2.0, 1e-12, 0, "  the first on the flight's clock at 2 s");
			tap_near(b[1], -10 * d, 1e-12, 0, "  reference -10 deg (SI)");
			tap_near(b[4 * 20], 7.0, 1e-12, 0, "  the odd sample at 7 s");
			tap_near(b[4 * 20 + 1], -62 * d, 1e-12, 0, "  reference -62 deg");
			tap_near(b[4 * 20 + 3] - b[4 * 20 + 1], 1.24 * d, 1e-12, 0,
				 "  band 2 %% of 62 deg (more than 1 deg)");
			tap_near(b[4 * 36], 11.0, 1e-12, 0, "  the last at 11 s (9 s after the event)");
			tap_near(b[4 * 36 + 2], -102 * d, 1e-12, 0, "  low -100 deg less 2 %%");
		}
		aqtg_eval_results_release(r, 1);
		tap_ok(r[0].band == NULL && r[0].nband == 0, "released");
		remove(path);
		aqtg_evals_destroy(ev);
		aqtg_ydoc_destroy(doc);
		doc = NULL;
	}

	/* The free response (QTG.md: where the data show the pilot taking over,
	 * only the free response counts): data that follow phi exactly to 5 s
	 * after the event and then 20 deg away (the pilot's recovery), and a
	 * conditions file beside them saying data.free_response_until_s: 105.
	 * Without it the worst sample lies after 5 s and the band fails; with
	 * it the window ends at 5 s and passes.  Then the same data 3 deg off
	 * throughout: absolute values fail, changes from the event pass. */
	{
		char dir[] = "/tmp/aqtg-free-XXXXXX", csv[256], cond[256], text[1400];
		FILE *f;

		if (!mkdtemp(dir))
			dir[0] = 0;
		snprintf(csv, sizeof csv, "%s/data.csv", dir);
		snprintf(cond, sizeof cond, "%s/conditions.yaml", dir);
		if ((f = fopen(csv, "w"))) {
			fprintf(f, "time[s],bank[deg]\n");
			for (int k = 0; k <= 32; k++) {
				double tau = 0.25 * k;

				fprintf(f, "%g,%.12g\n", 100 + tau, -10 * (1 + tau) + (tau > 5 ? 20 : 0) + 3);
			}
			fclose(f);
		}
		snprintf(text, sizeof text, "evaluate:\n"
			 "  - {name: bank, extract: band, of: phi, aligned_at: 2 s,\n"
			 "     data: {file: %s, column: bank, event: 100 s}, abs: 1 deg}\n"
			 "  - {name: bank change, extract: band, of: phi, aligned_at: 2 s, compare: change,\n"
			 "     data: {file: %s, column: bank, event: 100 s}, abs: 1 deg}\n", csv, csv);
		ev = read(text, &doc, &e);
		if (!tap_ok(ev != NULL, "free response: read without a conditions file"))
			tap_diag("%s", e.msg);
		aqtg_evals_run(ev, rec, NULL, NULL, r);
		tap_ok(r[1].verdict == AQTG_FAIL, "free response: without the data's word the pilot's "
		       "part fails the band (%s)", r[1].how);
		tap_near(fabs(r[1].value - r[1].reference), 20 * pi / 180, 1e-9, 0,
			 "  its worst sample the pilot's 20 deg, after 5 s");
		aqtg_eval_results_release(r, 2);
		aqtg_evals_destroy(ev);
		aqtg_ydoc_destroy(doc);
		doc = NULL;
		if ((f = fopen(cond, "w"))) {
			fprintf(f, "data:\n  file: data.csv\n  free_response_until_s: 105\n");
			fclose(f);
		}
		ev = read(text, &doc, &e);
		if (!tap_ok(ev != NULL, "free response: read with the conditions file"))
			tap_diag("%s", e.msg);
		aqtg_evals_run(ev, rec, NULL, NULL, r);
		tap_ok(r[0].verdict == AQTG_FAIL, "free response: 3 deg off in absolute values fails");
		tap_ok(r[1].verdict == AQTG_PASS, "free response: the changes pass to 5 s after the "
		       "event (%s)", r[1].how);
		tap_ok(strstr(r[1].how, "free response ends") && strstr(r[1].how, "conditions.yaml:3"),
		       "  the window's end and where the data say it");
		tap_near(r[1].band[4 * (r[1].nband - 1)], 7.0, 1e-12, 0,
			 "  the band drawn to 5 s after the event (7 s of the flight)");
		tap_near(r[1].band[1], -10 * pi / 180, 1e-12, 0,
			 "  about the flown value at the event (the changes drawn on the flight's axis)");
		aqtg_eval_results_release(r, 2);
		aqtg_evals_destroy(ev);
		aqtg_ydoc_destroy(doc);
		doc = NULL;
		remove(csv);
		remove(cond);
		remove(dir);
	}

	/* 2d(6) rudder response's initial yaw rate, and min_span's place. */
	ev = read("evaluate:\n"
		  "  - {name: peak, extract: first_peak, of: theta, from: 0 s, to: 100 s, magnitude: true, at_most: 1 deg}\n"
		  "  - {name: peak time, extract: first_peak, quantity: time, of: theta, from: 0 s, at_least: 0 s}\n"
		  "  - {name: roll, extract: roll_rate, of: p, with: phi, min_span: 60 deg, magnitude: true, range: [1 deg/s, 20 deg/s]}\n",
		  &doc, &e);
	if (!tap_ok(ev != NULL, "first_peak and min_span read"))
		tap_diag("%s", e.msg);
	aqtg_evals_run(ev, rec, NULL, NULL, r);
	/* theta = 0.05 e^(-zeta wn t) cos(2 pi t / T) from its peak at t = 0: the
	 * first turning point of theta - theta(0) is its trough, where
	 * tan(w t) = -sigma / w, sigma / w = zeta / sqrt(1 - zeta^2). */
	tap_near(r[1].value, (pi - atan(zeta / sqrt(1 - zeta * zeta))) * T / (2 * pi), 0.01, 0,
		 "first peak of the damped cosine: its trough, (pi - atan(sigma/w)) / w (%.4g s)",
		 r[1].value);
	tap_ok(r[2].verdict == AQTG_PASS && strstr(r[2].how, "through 1.79e+03 deg"),
	       "roll rate through the whole roll (%s)", r[2].how);
	aqtg_evals_destroy(ev);
	aqtg_ydoc_destroy(doc);
	doc = NULL;
	/* A stall that the record does not reach (the damped cosine is largest
	 * at its start): NOT EVALUATED, saying why. */
	ev = read("evaluate:\n  - {name: s, extract: stall, of: theta, with: phi, at_most: 1 deg}\n", &doc, &e);
	if (tap_ok(ev != NULL, "a stall item read")) {
		aqtg_evals_run(ev, rec, NULL, NULL, r);
		tap_ok(r[0].verdict == AQTG_NOT_EVALUATED && strstr(r[0].why, "no rise to a stall"),
		       "  not reached: NOT EVALUATED (%s)", r[0].why);
		aqtg_eval_results_release(r, 1);
	}
	aqtg_evals_destroy(ev);
	aqtg_ydoc_destroy(doc);
	doc = NULL;
	ev = read("evaluate:\n  - {name: x, extract: roll_rate, of: p, min_span: 30 deg, range: [1 deg/s, 2 deg/s]}\n",
		  &doc, &e);
	tap_ok(!ev && strstr(e.msg, "needs extract: roll_rate and with:"), "min_span without the bank "
	       "refused: %s", e.msg);
	aqtg_ydoc_destroy(doc);
	doc = NULL;
	/* The stall's at_max is the with: signal's value at the largest lift. */
	ev = read("evaluate:\n  - {name: x, extract: stall, quantity: at_max, of: CL, reference: 15 deg, abs: 1 deg}\n",
		  &doc, &e);
	tap_ok(!ev && strstr(e.msg, "at_max") && strstr(e.msg, "it needs with:"),
	       "a stall's at_max without with: refused: %s", e.msg);
	aqtg_ydoc_destroy(doc);
	doc = NULL;
	ev = read("evaluate:\n  - {name: x, extract: stall, quantity: break, of: CL, with: alpha, reference: 15 deg, abs: 1 deg}\n",
		  &doc, &e);
	tap_ok(!ev && strstr(e.msg, "max") && strstr(e.msg, "at_max"),
	       "a stall quantity that is none refused, naming those there are: %s", e.msg);
	aqtg_ydoc_destroy(doc);
	doc = NULL;

	/* Provenance: an engine power lag marked ASSUMPTION in its notes (a
	 * power-law engine as the PA-34 had before it was imported with its
	 * piston engine), so an engine response rests on it; a quantity of the
	 * signal a loop holds measures the loop; rests_on: ties any quantity
	 * to a marked key.  Then the shipped PA-34's hinge moments, NOT TRACED
	 * in their notes: a cockpit force rests on them, nothing else does. */
	{
		const char *top = getenv("top_srcdir");
		char ac[4096], fx[] = "/tmp/aqtg-prov-XXXXXX";
		aqtg_assumptions *as = NULL;
		const char *loops[] = { "ias_column", "phi_wheel" }, *held[] = { "ias", "phi" };
		int found = 0, fd = mkstemp(fx);
		FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;

		if (f) {
			fputs("propulsion:\n  engine_models:\n    io360:\n      max_power: 200 hp\n"
			      "      time_constant: 1 s\n"
			      "      notes: \"ASSUMPTION (time_constant, not in the source): one second\"\n", f);
			fclose(f);
		}
		if (!tap_ok(aqtg_assumptions_load(fx, &as, &e) == 0, "assumptions of a power-law engine read"))
			tap_diag("%s", e.msg);
		for (size_t k = 0; k < aqtg_assumptions_count(as); k++)
			found |= !strcmp(aqtg_assumption_path(as, k),
					 "propulsion.engine_models.io360.time_constant");
		tap_ok(found, "  the engine's time constant among them");
		ev = read("evaluate:\n"
			  "  - {name: Tt, extract: engine, of: theta, with: p, at_least: 0 s}\n"
			  "  - {name: held, extract: snapshot, quantity: std, of: phi, at_most: 1 deg}\n"
			  "  - {name: free, extract: snapshot, of: theta, at_most: 1 deg}\n"
			  "  - {name: tied, extract: snapshot, of: theta, at_most: 1 deg, rests_on: [propulsion.engine_models]}\n"
			  "  - {name: force, extract: snapshot, of: column_force, at_most: 10 lbf}\n",
			  &doc, &e);
		if (!tap_ok(ev != NULL, "provenance: quantities read"))
			tap_diag("%s", e.msg);
		aqtg_evals_provenance(ev, as, loops, held, 2, r);
		tap_ok(strstr(r[0].provenance, "rests on an assumed value: engine power lag 1 s "
			      "(propulsion.engine_models.io360.time_constant, ") != NULL,
		       "the engine response rests on the assumed power lag (%s)", r[0].provenance);
		tap_ok(strstr(r[0].provenance, "aqtg-prov-") && strstr(r[0].provenance, ":5)"),
		       "  with the file and line");
		tap_str(r[1].provenance, "measures the autopilot: phi_wheel holds phi",
			"a quantity of a held signal measures the loop");
		tap_str(r[2].provenance, "", "a free signal's quantity: no mark");
		tap_ok(strstr(r[3].provenance, "engine power lag 1 s") != NULL,
		       "rests_on: ties a quantity to the marked key");
		tap_str(r[4].provenance, "", "a force without hinge moments marked: no mark");
		aqtg_assumptions_destroy(as);
		as = NULL;
		remove(fx);

		snprintf(ac, sizeof ac, "%s/aircraft/pa34", top ? top : ".");
		if (!tap_ok(aqtg_assumptions_load(ac, &as, &e) == 0, "assumptions of the PA-34 read"))
			tap_diag("%s", e.msg);
		aqtg_evals_provenance(ev, as, loops, held, 2, r);
		tap_ok(strstr(r[4].provenance, "rests on untraced data: hinge_moments (") &&
		       strstr(r[4].provenance, "aircraft.yaml:"),
		       "the PA-34's column force rests on its untraced hinge moments (%s)", r[4].provenance);
		tap_str(r[0].provenance, "", "  its engine response on nothing assumed (the JSBSim engine's data)");
		tap_str(r[2].provenance, "", "  a free signal's quantity: no mark");
		aqtg_evals_destroy(ev);
		aqtg_ydoc_destroy(doc);
		doc = NULL;
		aqtg_assumptions_destroy(as);
	}

	/* Every extractor on the validation data as well: the VRDR's own
	 * evaluated numbers come out of its tables by the code that judges the
	 * model (validation/c172n-vrdr: the climb's 698 ft/min and 80.1 kt,
	 * 3.1; the trims' 0 deg and 2000 rpm, 3.17.1; the left roll's "about
	 * 12 deg/s", 3.21.1), each within the resolution the report prints it
	 * to.  The model here climbs at 500 ft/min at 80 kt, trimmed at 2 deg
	 * and 2100 rpm, and rolls at 10 deg/s from 1 s. */
	{
		const char *top = getenv("top_srcdir");
		char text[8000], dir[1024];
		aqtg_rec *m;
		const double ft = 0.3048, kt = 1852.0 / 3600, d = pi / 180, rpm = 2 * pi / 60;

		snprintf(dir, sizeof dir, "%s/validation/c172n-vrdr", top ? top : ".");
		aqtg_rec_create(6, &m, &e);
		aqtg_rec_set_signal(m, 0, "h", "m", "altitude", &e);
		aqtg_rec_set_signal(m, 1, "ias", "m/s", "IAS", &e);
		aqtg_rec_set_signal(m, 2, "theta", "rad", "pitch", &e);
		aqtg_rec_set_signal(m, 3, "omega_1", "rad/s", "engine speed", &e);
		aqtg_rec_set_signal(m, 4, "p", "rad/s", "roll rate", &e);
		aqtg_rec_set_signal(m, 5, "phi", "rad", "bank", &e);
		for (int k = 0; k <= 1000; k++) {
			double t = 0.01 * k;
			double v[6] = { 2000 * ft + 500 * ft / 60 * t, 80 * kt, 2 * d, 2100 * rpm,
					t < 1 ? 0 : -10 * d, t < 1 ? 0 : -10 * d * (t - 1) };

			aqtg_rec_append(m, t, v, &e);
		}
		snprintf(text, sizeof text, "evaluate:\n"
			 "  - {name: climb, extract: rate, of: h, data: {file: %s/3.1_1a1_normal_climb/data.csv, column: pressure_altitude}, abs: 100 ft/min, pct: 5}\n"
			 "  - {name: ias, extract: snapshot, of: ias, data: {file: %s/3.1_1a1_normal_climb/data.csv, column: ias}, abs: 3 kt}\n"
			 "  - {name: pitch, extract: snapshot, of: theta, data: {file: %s/3.17.1_2b6_longitudinal_trim_cruise/data.csv, column: pitch_angle}, abs: 1 deg}\n"
			 "  - {name: rpm, extract: snapshot, of: omega_1, data: {file: %s/3.17.1_2b6_longitudinal_trim_cruise/data.csv, column: engine_speed}, pct: 5}\n"
			 "  - {name: roll, extract: roll_rate, quantity: phi_slope, of: p, with: phi, from: 1 s, to: 6 s, aligned_at: 1 s, magnitude: true,\n"
			 "     data: {file: %s/3.21.1_2c2_roll_response_cruise_left/data.csv, with: left_turn_roll_angle}, abs: 2 deg/s, pct: 10}\n",
			 dir, dir, dir, dir, dir);
		ev = read(text, &doc, &e);
		if (!tap_ok(ev && aqtg_evals_count(ev) == 5, "quantities against the data read"))
			tap_diag("%s", e.msg);
		aqtg_evals_run(ev, m, NULL, NULL, r);
		/* 60 (4000 - 2000) / (180 - 8): the report's own computation */
		tap_near(r[0].data_value / ft * 60, 60.0 * 2000 / 172, 1e-9, 0,
			 "climb: the data's rate of climb, 2000 ft in 172 s (%.4f ft/min)",
			 r[0].data_value / ft * 60);
		tap_ok(fabs(r[0].data_value / ft * 60 - 698) <= 0.5, "  the report's 698 ft/min, "
		       "to the whole ft/min it prints");
		tap_near(r[0].value / ft * 60, 500, 1e-6, 0, "  the model's by the same code (500 ft/min)");
		tap_ok(r[0].verdict == AQTG_FAIL && fabs(r[0].reference - r[0].data_value) < 1e-12 &&
		       fabs((r[0].hi - r[0].lo) / 2 / ft * 60 - 100) < 1e-6,
		       "  judged about the data's value, 100 ft/min (more than 5 %%): FAIL");
		tap_ok(strstr(r[0].how, "the data's pressure_altitude, by the same code: mean_rate of h "
			      "over 8-180 s") != NULL, "  the how says so (%s)", r[0].how);
		tap_ok(fabs(r[1].data_value / kt - 80.1) <= 0.05, "ias: the data's mean of its 21 rows, "
		       "the report's 80.1 kt (%.4f kt)", r[1].data_value / kt);
		tap_ok(r[1].verdict == AQTG_PASS, "  the model's 80 kt within 3 kt of it");
		tap_near(r[2].data_value, 0, 1e-12, 0, "trim pitch: the table's 0 deg (no time column: "
			 "its one snapshot point)");
		tap_ok(r[2].verdict == AQTG_FAIL, "  the model's 2 deg outside 1 deg of it");
		tap_near(r[3].data_value / rpm, 2000, 1e-9, 0, "trim rpm: the table's 2000 rpm");
		tap_ok(r[3].verdict == AQTG_PASS, "  the model's 2100 rpm within 5 %% of it");
		/* Least squares through (0, 0), (2, -30), (5, -60): slope -150 / (38/3) */
		tap_near(r[4].data_value / d, 150 / (38.0 / 3), 1e-9, 0, "roll: the slope of the data's "
			 "bank through 0, -30, -60 deg at 0, 2, 5 s (%.4f deg/s)", r[4].data_value / d);
		tap_ok(fabs(r[4].data_value / d - 12) <= 0.5, "  the report's \"about 12 deg/s\", to the "
		       "whole deg/s it gives");
		tap_near(r[4].value / d, 10, 1e-9, 0, "  the model's over 1-6 s, the data's 0-5 s "
			 "moved by aligned_at");
		tap_ok(strstr(r[4].how, "over the window 0-5 s") != NULL, "  the data's window in their "
		       "own time (%s)", r[4].how);
		tap_ok(r[4].verdict == AQTG_PASS, "  10 deg/s within 2 deg/s of 11.84");
		aqtg_evals_destroy(ev);
		aqtg_ydoc_destroy(doc);
		doc = NULL;

		/* What a quantity against data cannot be. */
		{
			static const char *const bad[][2] = {
				{ "extract: rate, of: h, data: {file: F/3.1_1a1_normal_climb/data.csv, column: pressure_altitude}, reference: 698 ft/min, abs: 1 ft/min", "the data's value" },
				{ "extract: rate, of: h, data: {file: F/3.1_1a1_normal_climb/data.csv, column: pressure_altitude}", "needs abs: and/or pct:" },
				{ "extract: at_event, event: x, of: h, data: {file: F/3.1_1a1_normal_climb/data.csv, column: pressure_altitude}, abs: 1 ft", "the data have no events" },
				{ "extract: rate, of: h, data: {file: F/3.1_1a1_normal_climb/data.csv, column: altitude}, abs: 1 ft/min", "has no column 'altitude'" },
				{ "extract: rate, of: h, data: {file: F/3.1_1a1_normal_climb/data.csv, column: ias, with: ias}, abs: 1 ft/min", "which it does not name" },
				{ "extract: rate, of: theta, data: {file: F/3.17.1_2b6_longitudinal_trim_cruise/data.csv, column: pitch_angle}, abs: 1 deg/s", "only a snapshot is of a table without times" },
				{ "extract: roll_rate, of: p, with: phi, data: {file: F/3.21.1_2c2_roll_response_cruise_left/data.csv, with: left_turn_roll_angle}, abs: 1 deg/s", "quantity: phi_slope" },
				{ "extract: snapshot, of: h, aligned_at: 1 s, at_most: 1 ft", "it needs data:" },
			};
			for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
				char entry[1200], *f;

				snprintf(entry, sizeof entry, "%s", bad[k][0]);
				if ((f = strstr(entry, "F/"))) {
					char rest[1200];

					snprintf(rest, sizeof rest, "%s", f + 1);
					snprintf(f, sizeof entry - (size_t)(f - entry), "%s%s", dir, rest);
				}
				snprintf(text, sizeof text, "evaluate:\n  - {name: x, %s}\n", entry);
				ev = read(text, &doc, &e);
				tap_ok(!ev && strstr(e.msg, bad[k][1]) && strstr(e.msg, "plan.yaml:2:"),
				       "refused: %s", ev ? "(read)" : e.msg);
				aqtg_evals_destroy(ev);
				aqtg_ydoc_destroy(doc);
				doc = NULL;
			}
		}
		/* A column that is not of the signal's quantity: refused when the
		 * plan is bound, with its place, not after the flight. */
		snprintf(text, sizeof text, "evaluate:\n"
			 "  - {name: climb, extract: rate, of: h, data: {file: %s/3.1_1a1_normal_climb/data.csv, column: ias}, abs: 100 ft/min}\n",
			 dir);
		ev = read(text, &doc, &e);
		tap_ok(ev && aqtg_evals_bind(ev, si_units, NULL, NULL, 0, &e) < 0 &&
		       strstr(e.msg, "plan.yaml:2:") && strstr(e.msg, "data.column") &&
		       strstr(e.msg, "ias"), "a speed column for an altitude refused when bound: %s",
		       e.msg);
		aqtg_evals_destroy(ev);
		aqtg_ydoc_destroy(doc);
		doc = NULL;
		aqtg_rec_destroy(m);
	}

	ev = read("evaluate:\n  - {name: x, extract: snapshot, of: p, range: [1 deg/s, 2 deg/s], trend: positive}\n",
		  &doc, &e);
	tap_ok(!ev && strstr(e.msg, "expected one tolerance"), "two tolerances refused: %s", e.msg);
	aqtg_ydoc_destroy(doc);
	doc = NULL;
	ev = read("evaluate:\n  - {name: x, extract: spectrum, of: p, trend: positive}\n", &doc, &e);
	tap_ok(!ev && strstr(e.msg, "unknown value 'spectrum'"), "an unknown extractor refused");
	aqtg_ydoc_destroy(doc);
	aqtg_rec_destroy(rec);
	check_dutch_roll();
	check_osc_windows();
	check_engine_from();
	check_reported();
	check_vmca();
	return tap_done();
}
