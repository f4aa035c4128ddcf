/* SPDX-FileCopyrightText: 2026 The aqtg developers
 * SPDX-License-Identifier: GPL-2.0-or-later */
/* The closed loop of one test case: the model, the autopilot loops with
 * their gains, the trim point, and the case's inputs and events, as one ODE
 * for simulate.h.
 *
 * The augmented state is the model's states followed, for every loop the
 * case can use, by its integral term and its derivative filter state
 * ("<loop>.integral", "<loop>.filter").  The right-hand side and the event
 * functions are pure functions of (t, state, mode): the mode (which loops
 * are engaged, which inputs have started and in which piece of their shape
 * they are, which events are armed or have fired) changes only in the jump
 * hook, at a break or an event, where the integration restarts.  The
 * object keeps scratch arrays, so one object serves one integration at a
 * time; create one per case (per thread).
 *
 * The pilot inputs are the trim values, changed by the case's inputs in the
 * order they start; a loop that is engaged replaces the value of what it
 * commands with its command (the trim value of that control plus the PID
 * output when around_trim, limited).  A released loop leaves its control
 * held at its last command.  Engaging a loop is bumpless: its integral term
 * starts at what keeps the command where the control is; engaging it takes
 * the control from any other loop on it.
 *
 * Call sequence (as `aqtg run` does it):
 *   aqtg_closedloop_create(model, controllers, gains, &trim, loops, n, case_inputs, &cl, e)
 *   n = aqtg_closedloop_size(cl); aqtg_closedloop_initial(cl, y0, e)
 *   aqtg_sim_create(n, aqtg_closedloop_rhs, cl, &sim, e)
 *   aqtg_sim_set_events(sim, aqtg_closedloop_nevents(cl), aqtg_closedloop_events,
 *                       aqtg_closedloop_directions(cl), e)
 *   aqtg_sim_reset(sim, 0, y0, e)
 *   breaks = aqtg_closedloop_breaks(cl, &nb)
 *   aqtg_sim_run(sim, t1, dt, breaks, nb, &hooks, user, y, e), whose jump hook
 *     calls aqtg_closedloop_jump(t, y, flags, events, e, cl) and whose output
 *     hook records aqtg_closedloop_eval(cl, t, y, ...) and
 *     aqtg_closedloop_fired(cl, ...) (AQTG_SIM_STOP from the jump: an end action)
 *   aqtg_closedloop_destroy(cl)
 * Time is case time: 0 at the trim point. */
#ifndef AQTG_CLOSEDLOOP_H
#define AQTG_CLOSEDLOOP_H

#include <stddef.h>

#include "fly/controller.h"
#include "fly/inputs.h"
#include "model/model.h"
#include "solve/modes.h"
#include "util/error.h"

typedef struct aqtg_closedloop aqtg_closedloop;

/* A trim point: the model's states, inputs and outputs (arrays of the
 * model's sizes), y = g(x, u). */
typedef struct aqtg_trim_point {
	const double *x;
	const double *u;
	const double *y;
} aqtg_trim_point;

/* Binds a case to model m: the loops named
 * in engaged[0..nengaged-1] are engaged from t = 0; those the events
 * engage, release or whose reference an input moves are bound too, with
 * the loops they command.  c and g may be NULL when the case uses no loop,
 * ci when it has no inputs.  m, c, g and ci are kept, not copied: they
 * must outlive the object; trim and engaged are copied.  Returns 0, AQTG_EINPUT (an unknown name, a
 * value of the wrong quantity, missing gains: with the file position of
 * the value), or AQTG_ENOMEM; *out is NULL on failure. */
int aqtg_closedloop_create(const aqtg_model *m, const aqtg_controllers *c, const aqtg_gains *g,
			   const aqtg_trim_point *trim, const char *const *engaged,
			   size_t nengaged, const aqtg_case_inputs *ci, aqtg_closedloop **out,
			   aqtg_err *e);
void aqtg_closedloop_destroy(aqtg_closedloop *cl);   /* accepts NULL */

/* Every gains entry of g is for a loop of c, and every loop of c that has
 * gains binds to m alone at trim (its measure, limits, units); a loop
 * without gains is refused only where a case flies it.  0 or AQTG_EINPUT
 * naming the file position. */
int aqtg_closedloop_check_gains(const aqtg_model *m, const aqtg_controllers *c,
				const aqtg_gains *g, const aqtg_trim_point *trim, aqtg_err *e);

/* The augmented state: its size, and each element's name and SI unit. */
size_t aqtg_closedloop_size(const aqtg_closedloop *cl);
const char *aqtg_closedloop_state_name(const aqtg_closedloop *cl, size_t i);
const char *aqtg_closedloop_state_units(const aqtg_closedloop *cl, size_t i);

/* Puts the mode back to the case's start (inputs and events at t = 0
 * applied) and writes the initial augmented state into y (size values):
 * the trim states, zero integral terms, filters at their signals.
 * Returns 0, or an error of the model at the trim point. */
int aqtg_closedloop_initial(aqtg_closedloop *cl, double *y, aqtg_err *e);

/* aqtg_rhs_fn: user is the closed loop.  Returns 0, 1 when the model is
 * outside its range at a trial state (CVODE retries with a smaller step),
 * -1 on a fatal error (aqtg_closedloop_error says which). */
int aqtg_closedloop_rhs(double t, const double *y, double *ydot, void *user);

/* The modes of the closed loop linearised at the augmented state y0 at
 * t = 0, in the case's starting mode (after aqtg_closedloop_initial): the
 * aircraft and the loops engaged from the start, together, by central
 * differences of aqtg_closedloop_rhs.  The states of the loops that nothing
 * reads or nothing drives (a loop not engaged, the integral of a loop
 * without ki, the filter of one without kd or a derivative filter) are left
 * out.  *out is the caller's (aqtg_modes_destroy).  0; the model's error at a
 * perturbed state, or AQTG_ERANGE for a non-finite derivative; AQTG_EINPUT
 * for a non-finite y0; AQTG_ESOLVER when the eigenvalues fail; AQTG_ENOMEM. */
int aqtg_closedloop_modes(aqtg_closedloop *cl, const double *y0, aqtg_modes **out,
			  aqtg_err *e);

/* The closed loop's memory of the model (aqtg_model_ws), for the flight's
 * other evaluations at the same points: the envelope's. */
aqtg_model_ws *aqtg_closedloop_ws(aqtg_closedloop *cl);

/* The event functions: one per event of the case (constant while it is
 * not armed, has fired, or is a time, which is a break), then one timer
 * per input that starts on an event (the end of its pulse, its doublet's
 * reversal, ...).  aqtg_event_fn; user is the closed loop. */
int aqtg_closedloop_nevents(const aqtg_closedloop *cl);
const int *aqtg_closedloop_directions(const aqtg_closedloop *cl);   /* nevents values */
int aqtg_closedloop_events(double t, const double *y, double *g, void *user);
/* The case event of event function i, or NULL for a timer. */
const char *aqtg_closedloop_event_name(const aqtg_closedloop *cl, int i);

/* The break times (s, strictly increasing, > 0): every discontinuity known
 * before the run: timed inputs and their pieces, timed events, arming
 * times, reference schedule breakpoints. */
const double *aqtg_closedloop_breaks(const aqtg_closedloop *cl, size_t *n);

/* The jump hook of aqtg_sim_hooks (user is the closed loop): at a break
 * or an event, advances the inputs, fires the events (their actions, the
 * inputs that start on them, the events they arm) and writes the changed
 * state into y (bumpless engagement).  Returns AQTG_SIM_RESTART,
 * AQTG_SIM_STOP (an end action), or a negative code with e set. */
int aqtg_closedloop_jump(double t, double *y, unsigned flags, const int *events, aqtg_err *e,
			 void *user);

/* Everything at (t, y) in the current mode, for recording; any output may
 * be NULL.  ydot: size values; u: the model's inputs; ymodel: its outputs;
 * ref, cmd: one value per loop (aqtg_closedloop_nloops): the reference, and
 * the command (NAN while the loop is not engaged).  Returns 0 or an error
 * of the model (AQTG_ERANGE). */
int aqtg_closedloop_eval(aqtg_closedloop *cl, double t, const double *y, double *ydot,
			 double *u, double *ymodel, double *ref, double *cmd, aqtg_err *e);

/* The bound loops: name, the units of the reference (the measured
 * variable's), of the command (the commanded variable's), and whether the
 * loop is engaged now. */
size_t aqtg_closedloop_nloops(const aqtg_closedloop *cl);
const char *aqtg_closedloop_loop_name(const aqtg_closedloop *cl, size_t k);
const char *aqtg_closedloop_loop_ref_units(const aqtg_closedloop *cl, size_t k);
const char *aqtg_closedloop_loop_cmd_units(const aqtg_closedloop *cl, size_t k);
int aqtg_closedloop_loop_engaged(const aqtg_closedloop *cl, size_t k);
/* The loop's PID parameters in SI, as bound (for reports and tests). */
const aqtg_pid *aqtg_closedloop_loop_pid(const aqtg_closedloop *cl, size_t k);

/* The events that have fired since aqtg_closedloop_initial, in order:
 * their name and time (s). */
size_t aqtg_closedloop_nfired(const aqtg_closedloop *cl);
const char *aqtg_closedloop_fired(const aqtg_closedloop *cl, size_t k, double *t);

/* Why the last callback failed (the model's reason, and where). */
const aqtg_err *aqtg_closedloop_error(const aqtg_closedloop *cl);

#endif
