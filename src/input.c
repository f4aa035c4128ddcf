/* SPDX-FileCopyrightText: 2026 The aqtg developers
 * SPDX-License-Identifier: GPL-2.0-or-later */
#include "input.h"

#include <stddef.h>

#include "fly/controller.h"
#include "fly/device.h"
#include "ident/ident.h"
#include "judge/library.h"
#include "model/aircraft.h"
#include "qtg/plan.h"
#include "solve/conditions.h"
#include "solve/trimkind.h"

typedef struct kind {
	const char *name;
	int (*check)(const aqtg_ynode *root, aqtg_err *e);
} kind;

static const kind kinds[] = {
	{ "aircraft", aqtg_aircraft_check },
	{ "conditions", aqtg_conditions_check },
	{ "trim_kinds", aqtg_trim_kinds_check },
	{ "controllers", aqtg_controllers_check },
	{ "gains", aqtg_gains_check },
	{ "testplan", aqtg_plan_check },
	{ "device", aqtg_device_check },
	{ "tolerances", aqtg_library_check },
	{ "fit", aqtg_ident_check },
};

const char *const aqtg_input_kinds[] = { "aircraft", "conditions", "trim_kinds", "controllers",
					  "gains", "testplan", "device", "tolerances",
					  "fit", NULL };

int aqtg_input_check(const char *path, const char **kindname, aqtg_err *e)
{
	return aqtg_input_check_files(path, kindname, NULL, NULL, e);
}

int aqtg_input_check_files(const char *path, const char **kindname,
			   void (*each)(const char *file, void *user), void *user,
			   aqtg_err *e)
{
	aqtg_ydoc *doc;
	const aqtg_ynode *root, *kn;
	int rc, k;

	*kindname = NULL;
	if ((rc = aqtg_ydoc_load(&doc, path, e)) < 0)
		return rc;
	root = aqtg_ydoc_root(doc);
	if ((rc = aqtg_y_require(root, "kind", &kn, e)) < 0 ||
	    (rc = aqtg_y_enum(kn, aqtg_input_kinds, &k, e)) < 0)
		goto done;
	*kindname = kinds[k].name;
	rc = kinds[k].check(root, e);
	for (size_t i = 0; rc == 0 && each && i < aqtg_ydoc_nfiles(doc); i++)
		each(aqtg_ydoc_file(doc, i), user);
done:
	aqtg_ydoc_destroy(doc);
	return rc;
}
