/* SPDX-FileCopyrightText: 2026 The aqtg developers
 * SPDX-License-Identifier: GPL-2.0-or-later */
/* The results-file writer: one HDF5 file per run, written under a temporary
 * name in the final file's folder and renamed only when complete, so that an
 * interrupted run never leaves a half file under the final name and never
 * replaces an earlier result unless asked to.
 *
 * Layout written for every object, so that the same calls give the same file:
 * no modification times in object headers, link and attribute creation order
 * tracked and indexed (h5py, HDFView and the reader list cases and attributes
 * in the order they were written), the earliest file format HDF5 allows (for
 * older MATLAB and HDFView).
 *
 * Strings (attributes, row and column names) are variable-length, UTF-8,
 * NUL-terminated: h5py 3 reads them as str (fixed-length ones come back as
 * numpy.bytes_), MATLAB h5readatt and HDFView read both kinds.  The string
 * members of a metrics table are fixed-length (see h5types.h).
 *
 * Every function returns 0 or a negative AQTG_E* code with the message on e
 * naming the final file and the HDF5 object: AQTG_EINPUT for a caller's
 * mistake or a refused overwrite, AQTG_EIO for what HDF5 or the file system
 * refused, AQTG_ENOMEM.  After an error the object being written may be
 * incomplete in the temporary file: a caller that cannot do without it aborts
 * (aqtg_h5w_destroy does so). */
#ifndef AQTG_H5WRITE_H
#define AQTG_H5WRITE_H

#include <stddef.h>

#include "io/h5types.h"
#include "util/error.h"

typedef struct aqtg_h5w aqtg_h5w;

/* Nesting limit of aqtg_h5w_group_begin, the root group not counted. */
#define AQTG_H5W_MAX_DEPTH 15

/* Starts a results file that will be called final_path.  Refuses with
 * AQTG_EINPUT if final_path exists and force is 0 (and always if it is a
 * folder).  The data go to ".<name>.tmp-<host>-<pid>-<n>" in the same folder
 * until aqtg_h5w_commit; SIGINT, SIGTERM and SIGHUP remove that file
 * (util/cleanup.h), and the temporaries of this host's dead processes found
 * in the folder (a SIGKILL's) are removed here.  On success *out is the
 * caller's, to aqtg_h5w_destroy; on failure *out is NULL.  final_path is
 * copied. */
int aqtg_h5w_create(const char *final_path, int force, aqtg_h5w **out, aqtg_err *e);

/* The temporary file's path (the writer's), for messages and tests. */
const char *aqtg_h5w_temp_path(const aqtg_h5w *w);

/* Creates the group name inside the current group and makes it current;
 * group_end returns to its parent.  name must be new. */
int aqtg_h5w_group_begin(aqtg_h5w *w, const char *name, aqtg_err *e);
int aqtg_h5w_group_end(aqtg_h5w *w, aqtg_err *e);

/* Attributes on the object obj: NULL, "" or "." is the current group, "/" the
 * file (its root group), anything else a path relative to the current group
 * (or absolute) naming a group or a dataset already written.  The attribute
 * name must be new on that object.  Values are copied. */
int aqtg_h5w_attr_string(aqtg_h5w *w, const char *obj, const char *name,
			 const char *value, aqtg_err *e);
/* n strings, a 1-D attribute (n may be 0). */
int aqtg_h5w_attr_strings(aqtg_h5w *w, const char *obj, const char *name,
			  const char *const *values, size_t n, aqtg_err *e);
int aqtg_h5w_attr_double(aqtg_h5w *w, const char *obj, const char *name,
			 double value, aqtg_err *e);
/* n doubles, a 1-D attribute (n may be 0). */
int aqtg_h5w_attr_doubles(aqtg_h5w *w, const char *obj, const char *name,
			  const double *values, size_t n, aqtg_err *e);
/* Stored as a 64-bit signed integer. */
int aqtg_h5w_attr_int(aqtg_h5w *w, const char *obj, const char *name,
		      long long value, aqtg_err *e);

/* Writes the current group's dataset "time" (n samples, usually in "s") and
 * makes it the dimension scale that aqtg_h5w_signal attaches to.  Once per
 * group, before its signals. */
int aqtg_h5w_time(aqtg_h5w *w, const double *t, size_t n, const char *units,
		  const char *long_name, aqtg_err *e);

/* Writes the 1-D dataset name in the current group, n samples, one per time
 * sample (n must equal the time's length), attached to "time" as dimension 0,
 * with string attributes units ("" for dimensionless) and long_name.  Stored
 * contiguous and unfiltered, as every dataset (the measurements are in
 * h5write.c).  The time's list of its signals (REFERENCE_LIST) is written
 * when the group ends. */
int aqtg_h5w_signal(aqtg_h5w *w, const char *name, const double *v, size_t n,
		    const char *units, const char *long_name, aqtg_err *e);

/* As aqtg_h5w_signal but not a time series (a trim vector, breakpoints): not
 * attached to the time, any n, stored contiguous. */
int aqtg_h5w_array(aqtg_h5w *w, const char *name, const double *v, size_t n,
		   const char *units, const char *long_name, aqtg_err *e);

/* Writes the rows x cols matrix m (row-major, m[i * cols + j]) as a 2-D
 * dataset with string-array attributes row_names (rows of them) and col_names
 * (cols), either may be NULL for none, and long_name (may be NULL).  MATLAB
 * h5read returns the transpose (it is column-major). */
int aqtg_h5w_matrix(aqtg_h5w *w, const char *name, const double *m, size_t rows,
		    size_t cols, const char *const *row_names,
		    const char *const *col_names, const char *long_name, aqtg_err *e);

/* Writes n metric rows as a 1-D compound dataset name in the current group. */
int aqtg_h5w_metrics(aqtg_h5w *w, const char *name, const aqtg_h5_metric *rows,
		     size_t n, aqtg_err *e);

/* Closes every group, flushes and closes the file, fsyncs it, renames it to
 * the final name and fsyncs the folder.  Without force the rename cannot
 * replace a file that appeared since aqtg_h5w_create: that is refused with
 * AQTG_EINPUT and the temporary file is kept, its name in the message.  The
 * writer is then finished, whatever the result: only destroy remains. */
int aqtg_h5w_commit(aqtg_h5w *w, aqtg_err *e);

/* Closes the file and deletes the temporary file; the final name is left as
 * it was.  AQTG_EIO if the temporary file could not be deleted. */
int aqtg_h5w_abort(aqtg_h5w *w, aqtg_err *e);

/* Frees w, aborting first if it was neither committed nor aborted.  NULL is
 * accepted. */
void aqtg_h5w_destroy(aqtg_h5w *w);

/* Releases everything the HDF5 library holds, for leak checkers at the end of
 * a program; HDF5 reinitialises itself if used again. */
void aqtg_h5_library_close(void);

#endif
