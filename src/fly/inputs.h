/* SPDX-FileCopyrightText: 2026 The aqtg developers
 * SPDX-License-Identifier: GPL-2.0-or-later */
/* Pilot-input time histories and events of one test case, as data
 * (aqtg-testplan(5), section INPUTS AND EVENTS): the readers of a case's
 * `inputs:` and `events:` lists, and the shapes as pure functions of time.
 *
 * An input acts on a target: a pilot input of the model ("column",
 * "flap_lever"), a group of them ("throttle" for throttle_1, throttle_2,
 * ...), or a loop's reference ("ias_column.reference").  It starts at a
 * time (at:) or when an event fires (on:, plus delay:).  Shapes:
 *   step A      + A from the start on
 *   pulse A     + A for width, then back
 *   doublet A   + A for width, - A for width, then back
 *   ramp R      + R (t - start) for duration (to the end by default), then held
 *   set X       the value X from the start on (a detent name for flap_lever,
 *               UP or DOWN for gear_lever)
 *   neutralise  back to the trim value
 *   hold        held at the value it has at the start
 * Increments add to what the earlier inputs on the target made of it.
 *
 * An event is a time (at:) or a condition on any model output or state,
 * found by root finding: "|phi| >= 25 deg", "ias <= 62 kt", "h gained
 * 1000 ft", "h lost 500 ft", or a bare name ("stall_warning") for a 0/1
 * output turning on.  It fires once, when armed (after: a time or another
 * event), and does its actions: "neutralise wheel", "hold column",
 * "release <loop>", "engage <loop>", "end".
 *
 * Names are checked, and values converted to SI, when a closed loop binds
 * the case to a model (closedloop.h). */
#ifndef AQTG_INPUTS_H
#define AQTG_INPUTS_H

#include <stddef.h>

#include "io/yamlx.h"
#include "util/error.h"

typedef struct aqtg_case_inputs aqtg_case_inputs;

/* Reads a case's inputs (a sequence, or NULL for none) and events (a
 * sequence, or NULL).  *out owns the result (free with
 * aqtg_case_inputs_destroy).  Returns 0, AQTG_EINPUT with file:line:col on e,
 * or AQTG_ENOMEM; *out is NULL on failure.  The nodes may be freed after. */
int aqtg_case_inputs_read(const aqtg_ynode *inputs, const aqtg_ynode *events,
			  aqtg_case_inputs **out, aqtg_err *e);
/* An empty case: no inputs, no events. */
int aqtg_case_inputs_create_empty(aqtg_case_inputs **out, aqtg_err *e);
void aqtg_case_inputs_destroy(aqtg_case_inputs *ci);   /* accepts NULL */

size_t aqtg_case_inputs_ninputs(const aqtg_case_inputs *ci);
/* Every input and timed event of ci (NULL: none) inside a case of duration
 * s: one scheduled after the end would be dropped without a word.  0 or
 * AQTG_EINPUT naming the input's file position. */
int aqtg_case_inputs_check_times(const aqtg_case_inputs *ci, double duration, aqtg_err *e);
size_t aqtg_case_inputs_nevents(const aqtg_case_inputs *ci);
const char *aqtg_case_inputs_event_name(const aqtg_case_inputs *ci, size_t i);

/* ---- shapes, as pure functions ---- */

/* The shape kinds (the key that names the shape in an input). */
enum {
	AQTG_INPUT_STEP, AQTG_INPUT_PULSE, AQTG_INPUT_DOUBLET, AQTG_INPUT_RAMP,
	AQTG_INPUT_SET, AQTG_INPUT_NEUTRALISE, AQTG_INPUT_HOLD
};

/* A shape of one input, in SI: amount is the amplitude (step, pulse,
 * doublet), the rate per second (ramp) or the value (set). */
typedef struct aqtg_shape {
	int kind;          /* AQTG_INPUT_* */
	double amount;
	double width;      /* s: pulse, each half of a doublet */
	double duration;   /* s: ramp, INFINITY to the end */
} aqtg_shape;

/* The number of discontinuities (in value or slope) of the shape, the
 * start included: 1 (step, set, neutralise, hold), 2 (pulse, finite ramp),
 * 3 (doublet). */
int aqtg_shape_nbreaks(const aqtg_shape *s);
/* The time of the k-th discontinuity after the start (s); 0 for k = 0. */
double aqtg_shape_break(const aqtg_shape *s, int k);
/* The increment of the shape at tau seconds after its start, in its
 * phase: the number of its discontinuities passed (0: not started).  The
 * phase, not tau, chooses the piece, so that a solver evaluating a trial
 * step just past a discontinuity sees the piece it is integrating.  For
 * set, neutralise and hold the value is not an increment: see closedloop.c. */
double aqtg_shape_value(const aqtg_shape *s, int phase, double tau);
/* The phase at tau >= 0 seconds after the start (tau < 0: 0). */
int aqtg_shape_phase(const aqtg_shape *s, double tau);

#endif
