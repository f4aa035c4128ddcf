/* SPDX-FileCopyrightText: 2026 The aqtg developers
 * SPDX-License-Identifier: GPL-2.0-or-later */
/* The HDF5 adapter, writing side: the only file besides h5read.c that
 * includes hdf5.h.  HDF5 reports failure with a negative return and an error
 * stack; every such return becomes an aqtg_err naming the final file and the
 * object, with the innermost HDF5 message appended. */
#include "io/h5write.h"

#include <errno.h>
#include <stddef.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <hdf5.h>
#include <hdf5_hl.h>

#include "io/h5_impl.h"
#include "util/publish.h"
#include "util/mem.h"

enum { W_OPEN, W_DONE };

/* One open group; time is its dimension scale once aqtg_h5w_time ran, and
 * refs the signals attached to it, whose list (the scale's REFERENCE_LIST)
 * is written once when the group ends. */
typedef struct frame {
	hid_t group;
	hid_t time;
	hsize_t time_n;
	hobj_ref_t time_ref;
	hobj_ref_t *refs;
	size_t nrefs, caprefs;
} frame;

struct aqtg_h5w {
	hid_t file;
	frame st[AQTG_H5W_MAX_DEPTH + 1];   /* st[0] is the root group */
	int depth;                          /* index of the current group */
	aqtg_publish pub;                   /* the temporary and the final name */
	int state;
};

static hid_t cur(const aqtg_h5w *w)
{
	return w->st[w->depth].group;
}

/* "/case1/alpha" for messages; the HDF5 detail must be taken before, since
 * H5Iget_name, like every API call, clears the error stack. */
static void obj_path(const aqtg_h5w *w, const char *obj, char *buf, size_t n)
{
	char g[512];

	if (obj && obj[0] == '/') {
		snprintf(buf, n, "%s", obj);
		return;
	}
	if (H5Iget_name(cur(w), g, sizeof g) < 0)
		snprintf(g, sizeof g, "?");
	if (!obj || !*obj || strcmp(obj, ".") == 0)
		snprintf(buf, n, "%s", g);
	else
		snprintf(buf, n, "%s%s%s", g, strcmp(g, "/") ? "/" : "", obj);
}

static int h5fail(const aqtg_h5w *w, aqtg_err *e, const char *obj, const char *fmt, ...)
	__attribute__((format(printf, 4, 5)));

static int h5fail(const aqtg_h5w *w, aqtg_err *e, const char *obj, const char *fmt, ...)
{
	char detail[256], path[600], what[256];
	va_list ap;

	aqtg_h5_detail(detail, sizeof detail);
	obj_path(w, obj, path, sizeof path);
	va_start(ap, fmt);
	vsnprintf(what, sizeof what, fmt, ap);
	va_end(ap);
	return aqtg_error(e, AQTG_EIO, "%s: %s: %s%s%s", w->pub.final, path, what,
			  *detail ? ": " : "", detail);
}

/* Closes the object o written as obj, keeping rc's failure if any, else
 * the close's own: a close may be where HDF5's small cache writes metadata
 * out, so a full or failing disk can show there first, and a close left
 * unchecked would leave the file's cache broken for the next call, whose
 * message ("slist already enabled?") hides the disk's. */
static int close_obj(const aqtg_h5w *w, hid_t o, const char *obj, int rc, aqtg_err *e)
{
	if (aqtg_h5_oclose(o) < 0 && rc == 0)
		rc = h5fail(w, e, obj, "cannot finish writing it");
	return rc;
}

static int usable(const aqtg_h5w *w, aqtg_err *e)
{
	if (!w)
		return aqtg_error(e, AQTG_EINTERNAL, "no results writer");
	if (w->state != W_OPEN)
		return aqtg_error(e, AQTG_EINTERNAL, "%s: the writer is already committed or aborted",
				  w->pub.final);
	return 0;
}

/* Group and dataset names are single links: a '/' would create or reach
 * into another group behind the caller's back. */
static int check_name(const aqtg_h5w *w, const char *name, const char *what, aqtg_err *e)
{
	if (!name || !*name || strchr(name, '/') || strcmp(name, ".") == 0)
		return aqtg_error(e, AQTG_EINPUT, "%s: invalid %s name '%s'", w->pub.final, what,
				  name ? name : "(null)");
	return 0;
}

hid_t aqtg_h5w_current(const aqtg_h5w *w)
{
	return cur(w);
}

const char *aqtg_h5w_name(const aqtg_h5w *w)
{
	return w->pub.final;
}

/* ---- creation and paths ---- */

static int finish_scale(aqtg_h5w *w, frame *f, aqtg_err *e);

static int set_order(hid_t ocpl)
{
	unsigned f = H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED;

	if (H5Pset_obj_track_times(ocpl, 0) < 0 || H5Pset_attr_creation_order(ocpl, f) < 0)
		return -1;
	return 0;
}

static int set_group_order(hid_t gcpl)
{
	if (set_order(gcpl) < 0 ||
	    H5Pset_link_creation_order(gcpl, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED) < 0)
		return -1;
	return 0;
}

/* A fixed metadata cache of 64 KiB, for a file written once and never
 * read back: HDF5's own (2 MB, growing to 32 MB) grew with the file (19 MB
 * more for 92 cases than for 23).  Evicting each object when it is closed
 * bounded it too, but every such close flushed: the small cache is 10 %
 * less CPU for the 10,000 small cases of testplans/sweep-phugoid.yaml and
 * 6 MB less memory (README "Speed"), and aqtg merge's copies, most of
 * whose objects are never opened and so never closed, need it anyway. */
static int cache(hid_t fapl)
{
#if H5_VERSION_GE(1, 10, 1)
	H5AC_cache_config_t c;

	c.version = H5AC__CURR_CACHE_CONFIG_VERSION;
	if (H5Pget_mdc_config(fapl, &c) < 0)
		return -1;
	aqtg_h5_cache_size(&c, 64 * 1024);
	return H5Pset_mdc_config(fapl, &c) < 0 ? -1 : 0;
#else
	(void)fapl;
	return 0;
#endif
}

static int open_file(aqtg_h5w *w, aqtg_err *e)
{
	hid_t fcpl = H5I_INVALID_HID, fapl = H5I_INVALID_HID;
	char detail[256];
	int rc = 0;

	fcpl = H5Pcreate(H5P_FILE_CREATE);
	fapl = H5Pcreate(H5P_FILE_ACCESS);
	if (fcpl < 0 || fapl < 0 || set_group_order(fcpl) < 0 ||
	    H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG) < 0 || cache(fapl) < 0) {
		rc = aqtg_error(e, AQTG_ENOMEM, "%s: cannot set up the HDF5 file properties",
				w->pub.final);
		goto out;
	}
	w->file = H5Fcreate(w->pub.tmp, H5F_ACC_EXCL, fcpl, fapl);
	if (w->file < 0) {
		aqtg_h5_detail(detail, sizeof detail);
		/* H5Fcreate may fail after creating the file (a full disk): the
		 * name is ours, the stale one having been removed above. */
		unlink(w->pub.tmp);
		aqtg_publish_drop(&w->pub, NULL);
		rc = aqtg_error(e, AQTG_EIO, "%s: cannot create the temporary file %s%s%s",
				w->pub.final, w->pub.tmp, *detail ? ": " : "", detail);
		goto out;
	}
	aqtg_publish_created(&w->pub);
	w->st[0].group = H5Gopen2(w->file, "/", H5P_DEFAULT);
	if (w->st[0].group < 0)
		rc = h5fail(w, e, "/", "cannot open the root group");
out:
	if (fcpl >= 0)
		H5Pclose(fcpl);
	if (fapl >= 0)
		H5Pclose(fapl);
	return rc;
}

int aqtg_h5w_create(const char *final_path, int force, aqtg_h5w **out, aqtg_err *e)
{
	aqtg_h5w *w = NULL;
	struct stat sb;
	int rc, i;

	*out = NULL;
	aqtg_h5_quiet();
	if (!final_path || !*final_path)
		return aqtg_error(e, AQTG_EINPUT, "no results file name given");
	if (lstat(final_path, &sb) == 0) {
		if (S_ISDIR(sb.st_mode))
			return aqtg_error(e, AQTG_EINPUT, "%s: is a folder, not a results file",
					  final_path);
		if (!force)
			return aqtg_error(e, AQTG_EINPUT,
					  "%s: already exists, not replaced (use --force to replace it)",
					  final_path);
	} else if (errno != ENOENT) {
		return aqtg_error(e, AQTG_EIO, "%s: %s", final_path, strerror(errno));
	}
	w = aqtg_calloc(1, sizeof *w);
	if (!w)
		return aqtg_error(e, AQTG_ENOMEM, "%s: out of memory", final_path);
	w->file = H5I_INVALID_HID;
	for (i = 0; i <= AQTG_H5W_MAX_DEPTH; i++)
		w->st[i].group = w->st[i].time = H5I_INVALID_HID;
	w->state = W_OPEN;
	if ((rc = aqtg_publish_begin(&w->pub, final_path, force, "results file", e)) < 0 ||
	    (rc = open_file(w, e)) < 0)
		goto fail;
	*out = w;
	return 0;
fail:
	aqtg_h5w_destroy(w);
	return rc;
}

const char *aqtg_h5w_temp_path(const aqtg_h5w *w)
{
	return w ? w->pub.tmp : NULL;
}

/* ---- groups ---- */

int aqtg_h5w_group_begin(aqtg_h5w *w, const char *name, aqtg_err *e)
{
	hid_t gcpl, g;
	int rc;

	if ((rc = usable(w, e)) < 0 || (rc = check_name(w, name, "group", e)) < 0)
		return rc;
	if (w->depth >= AQTG_H5W_MAX_DEPTH)
		return aqtg_error(e, AQTG_EINPUT, "%s: groups nested deeper than %d", w->pub.final,
				  AQTG_H5W_MAX_DEPTH);
	gcpl = H5Pcreate(H5P_GROUP_CREATE);
	if (gcpl < 0 || set_group_order(gcpl) < 0) {
		rc = h5fail(w, e, name, "cannot set up the group properties");
		if (gcpl >= 0)
			H5Pclose(gcpl);
		return rc;
	}
	g = H5Gcreate2(cur(w), name, H5P_DEFAULT, gcpl, H5P_DEFAULT);
	if (g < 0)
		rc = h5fail(w, e, name, "cannot create the group");
	H5Pclose(gcpl);
	if (g < 0)
		return rc;
	w->depth++;
	w->st[w->depth].group = g;
	w->st[w->depth].time = H5I_INVALID_HID;
	w->st[w->depth].time_n = 0;
	w->st[w->depth].nrefs = 0;
	return 0;
}

/* Closes the current frame; errors are the caller's to report, with the
 * first failure's HDF5 detail in detail (if not NULL), which the next call
 * would clear. */
static int close_frame(frame *f, char *detail, size_t n)
{
	int bad = 0;

	if (f->time >= 0 && aqtg_h5_oclose(f->time) < 0) {
		bad = -1;
		if (detail)
			aqtg_h5_detail(detail, n);
	}
	if (f->group >= 0 && aqtg_h5_oclose(f->group) < 0) {
		if (!bad && detail)
			aqtg_h5_detail(detail, n);
		bad = -1;
	}
	f->time = f->group = H5I_INVALID_HID;
	f->time_n = 0;
	f->nrefs = 0;
	return bad;
}

int aqtg_h5w_group_end(aqtg_h5w *w, aqtg_err *e)
{
	char path[600], detail[256];
	int rc;

	if ((rc = usable(w, e)) < 0)
		return rc;
	if (w->depth == 0)
		return aqtg_error(e, AQTG_EINTERNAL, "%s: group_end without group_begin",
				  w->pub.final);
	if ((rc = finish_scale(w, &w->st[w->depth], e)) < 0) {
		close_frame(&w->st[w->depth], NULL, 0);
		w->depth--;
		return rc;
	}
	/* The group's name is taken while it is open, for the message. */
	obj_path(w, ".", path, sizeof path);
	if (close_frame(&w->st[w->depth], detail, sizeof detail) < 0) {
		rc = aqtg_error(e, AQTG_EIO, "%s: %s: cannot finish writing the group%s%s", w->pub.final,
				path, *detail ? ": " : "", detail);
	}
	w->depth--;
	return rc;
}

/* ---- attributes ---- */

static hid_t str_type(void)
{
	hid_t t = H5Tcopy(H5T_C_S1);

	if (t < 0)
		return t;
	if (H5Tset_size(t, H5T_VARIABLE) < 0 || H5Tset_cset(t, H5T_CSET_UTF8) < 0 ||
	    H5Tset_strpad(t, H5T_STR_NULLTERM) < 0) {
		H5Tclose(t);
		return H5I_INVALID_HID;
	}
	return t;
}

/* A scalar dataspace for n == (size_t)-1, else 1-D of n elements. */
static hid_t make_space(size_t n)
{
	hsize_t d = n;

	if (n == (size_t)-1)
		return H5Screate(H5S_SCALAR);
	return H5Screate_simple(1, &d, NULL);
}

/* Writes one attribute on the open object o (shown as obj in messages). */
static int attr_on(const aqtg_h5w *w, hid_t o, const char *obj, const char *name,
		   hid_t ftype, hid_t mtype, size_t n, const void *buf, aqtg_err *e)
{
	hid_t s = H5I_INVALID_HID, a = H5I_INVALID_HID;
	int rc = 0;

	if (!name || !*name)
		return aqtg_error(e, AQTG_EINPUT, "%s: empty attribute name", w->pub.final);
	if (ftype < 0 || mtype < 0 || (s = make_space(n)) < 0) {
		rc = h5fail(w, e, obj, "cannot set up the attribute '%s'", name);
		goto out;
	}
	a = H5Acreate2(o, name, ftype, s, H5P_DEFAULT, H5P_DEFAULT);
	if (a < 0)
		rc = h5fail(w, e, obj, "cannot create the attribute '%s'", name);
	else if (n != 0 && H5Awrite(a, mtype, buf) < 0)
		rc = h5fail(w, e, obj, "cannot write the attribute '%s'", name);
out:
	if (a >= 0)
		H5Aclose(a);
	if (s >= 0)
		H5Sclose(s);
	return rc;
}

static int strings_on(const aqtg_h5w *w, hid_t o, const char *obj, const char *name,
		      const char *const *v, size_t n, aqtg_err *e)
{
	hid_t t;
	size_t i, count = n == (size_t)-1 ? 1 : n;
	int rc;

	for (i = 0; i < count; i++)
		if (!v[i])
			return aqtg_error(e, AQTG_EINPUT, "%s: attribute '%s': string %zu is NULL",
					  w->pub.final, name, i);
	t = str_type();
	rc = attr_on(w, o, obj, name, t, t, n, v, e);
	if (t >= 0)
		H5Tclose(t);
	return rc;
}

typedef enum { A_STRINGS, A_DOUBLES, A_INT } attr_kind;

static int put_attr(aqtg_h5w *w, const char *obj, const char *name, attr_kind k,
		    const void *buf, size_t n, aqtg_err *e)
{
	hid_t o;
	int rc;

	if ((rc = usable(w, e)) < 0)
		return rc;
	o = H5Oopen(cur(w), obj && *obj ? obj : ".", H5P_DEFAULT);
	if (o < 0)
		return h5fail(w, e, obj, "no such group or dataset for the attribute '%s'",
			      name ? name : "");
	if (k == A_STRINGS)
		rc = strings_on(w, o, obj, name, buf, n, e);
	else if (k == A_DOUBLES)
		rc = attr_on(w, o, obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, buf, e);
	else
		rc = attr_on(w, o, obj, name, H5T_STD_I64LE, H5T_NATIVE_LLONG, n, buf, e);
	return close_obj(w, o, obj && *obj ? obj : ".", rc, e);
}

int aqtg_h5w_attr_string(aqtg_h5w *w, const char *obj, const char *name,
			 const char *value, aqtg_err *e)
{
	return put_attr(w, obj, name, A_STRINGS, &value, (size_t)-1, e);
}

int aqtg_h5w_attr_strings(aqtg_h5w *w, const char *obj, const char *name,
			  const char *const *values, size_t n, aqtg_err *e)
{
	return put_attr(w, obj, name, A_STRINGS, values, n, e);
}

int aqtg_h5w_attr_double(aqtg_h5w *w, const char *obj, const char *name,
			 double value, aqtg_err *e)
{
	return put_attr(w, obj, name, A_DOUBLES, &value, (size_t)-1, e);
}

int aqtg_h5w_attr_doubles(aqtg_h5w *w, const char *obj, const char *name,
			  const double *values, size_t n, aqtg_err *e)
{
	return put_attr(w, obj, name, A_DOUBLES, values, n, e);
}

int aqtg_h5w_attr_int(aqtg_h5w *w, const char *obj, const char *name,
		      long long value, aqtg_err *e)
{
	return put_attr(w, obj, name, A_INT, &value, (size_t)-1, e);
}

/* ---- datasets ---- */

/* Every dataset is contiguous and unfiltered, as measured (bench/,
 * README "Speed"): deflate at level 4 over 4096-sample chunks took 40 % of
 * a run's CPU for files 1.6 times smaller, and a chunk index cost a short
 * series 2 KB, more than its samples. */
static hid_t new_dcpl(void)
{
	hid_t p = H5Pcreate(H5P_DATASET_CREATE);

	if (p < 0)
		return p;
	if (set_order(p) < 0) {
		H5Pclose(p);
		return H5I_INVALID_HID;
	}
	return p;
}

/* Creates and fills the dataset name in the current group; on success *out
 * is the open dataset, the caller's to close. */
static int new_dataset(aqtg_h5w *w, const char *name, int rank, const hsize_t *dims,
		       hid_t ftype, hid_t mtype, const void *buf, hid_t *out, aqtg_err *e)
{
	hid_t s = H5I_INVALID_HID, p = H5I_INVALID_HID, d = H5I_INVALID_HID;
	hsize_t total = 1;
	int rc, i;

	*out = H5I_INVALID_HID;
	if ((rc = usable(w, e)) < 0 || (rc = check_name(w, name, "dataset", e)) < 0)
		return rc;
	for (i = 0; i < rank; i++)
		total *= dims[i];
	if (total && !buf)
		return aqtg_error(e, AQTG_EINPUT, "%s: dataset '%s': no data", w->pub.final, name);
	if ((s = H5Screate_simple(rank, dims, NULL)) < 0 || (p = new_dcpl()) < 0) {
		rc = h5fail(w, e, name, "cannot set up the dataset");
		goto out;
	}
	d = H5Dcreate2(cur(w), name, ftype, s, H5P_DEFAULT, p, H5P_DEFAULT);
	if (d < 0)
		rc = h5fail(w, e, name, "cannot create the dataset");
	else if (total && H5Dwrite(d, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) < 0)
		rc = h5fail(w, e, name, "cannot write the dataset");
out:
	if (p >= 0)
		H5Pclose(p);
	if (s >= 0)
		H5Sclose(s);
	if (rc < 0 && d >= 0)
		H5Dclose(d);
	else
		*out = d;
	return rc;
}

/* A 1-D double dataset with its units and long_name; *out as new_dataset. */
static int series(aqtg_h5w *w, const char *name, const double *v, size_t n,
		  const char *units, const char *long_name, hid_t *out, aqtg_err *e)
{
	hsize_t d = n;
	int rc;

	if (!units || !long_name)
		return aqtg_error(e, AQTG_EINPUT, "%s: dataset '%s': units and long_name are required",
				  w->pub.final, name ? name : "");
	rc = new_dataset(w, name, 1, &d, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v, out, e);
	if (rc < 0)
		return rc;
	if ((rc = strings_on(w, *out, name, "units", &units, (size_t)-1, e)) < 0 ||
	    (rc = strings_on(w, *out, name, "long_name", &long_name, (size_t)-1, e)) < 0) {
		H5Dclose(*out);
		*out = H5I_INVALID_HID;
	}
	return rc;
}

/* Attaches the signal d to its group's time as H5DSattach_scale would: its
 * DIMENSION_LIST, a variable-length list of object references per
 * dimension.  The scale's side, the REFERENCE_LIST of every signal, is
 * written once by finish_scale: H5DSattach_scale rewrote it at every
 * signal, a time quadratic in their number (20 % of a run's writing). */
static int attach(aqtg_h5w *w, frame *f, hid_t d, const char *name, aqtg_err *e)
{
	hsize_t one = 1;
	hvl_t list = { 1, &f->time_ref };
	hid_t t = H5I_INVALID_HID, s = H5I_INVALID_HID, a = H5I_INVALID_HID;
	int rc = 0;

	if (f->nrefs == f->caprefs) {
		size_t cap = f->caprefs ? 2 * f->caprefs : 128;
		hobj_ref_t *r = aqtg_realloc(f->refs, cap * sizeof *r);

		if (!r)
			return aqtg_error(e, AQTG_ENOMEM, "%s: out of memory", w->pub.final);
		f->refs = r;
		f->caprefs = cap;
	}
	if ((t = H5Tvlen_create(H5T_STD_REF_OBJ)) < 0 || (s = H5Screate_simple(1, &one, NULL)) < 0 ||
	    (a = H5Acreate2(d, "DIMENSION_LIST", t, s, H5P_DEFAULT, H5P_DEFAULT)) < 0 ||
	    H5Awrite(a, t, &list) < 0 ||
	    H5Rcreate(&f->refs[f->nrefs], cur(w), name, H5R_OBJECT, -1) < 0)
		rc = h5fail(w, e, name, "cannot attach the time scale");
	else
		f->nrefs++;
	if (a >= 0)
		H5Aclose(a);
	if (s >= 0)
		H5Sclose(s);
	if (t >= 0)
		H5Tclose(t);
	return rc;
}

/* The time's REFERENCE_LIST: each attached signal and its dimension (0),
 * the compound H5DS writes. */
static int finish_scale(aqtg_h5w *w, frame *f, aqtg_err *e)
{
	typedef struct { hobj_ref_t ref; int dim; } ds_list;
	ds_list *l;
	hsize_t n = f->nrefs;
	hid_t t = H5I_INVALID_HID, s = H5I_INVALID_HID, a = H5I_INVALID_HID;
	int rc = 0;

	if (f->time < 0 || !f->nrefs)
		return 0;
	if (!(l = aqtg_calloc(f->nrefs, sizeof *l)))
		return aqtg_error(e, AQTG_ENOMEM, "%s: out of memory", w->pub.final);
	for (size_t i = 0; i < f->nrefs; i++)
		l[i].ref = f->refs[i];
	if ((t = H5Tcreate(H5T_COMPOUND, sizeof *l)) < 0 ||
	    H5Tinsert(t, "dataset", offsetof(ds_list, ref), H5T_STD_REF_OBJ) < 0 ||
	    H5Tinsert(t, "dimension", offsetof(ds_list, dim), H5T_NATIVE_INT) < 0 ||
	    (s = H5Screate_simple(1, &n, NULL)) < 0 ||
	    (a = H5Acreate2(f->time, "REFERENCE_LIST", t, s, H5P_DEFAULT, H5P_DEFAULT)) < 0 ||
	    H5Awrite(a, t, l) < 0)
		rc = h5fail(w, e, "time", "cannot list the signals of the time scale");
	if (a >= 0)
		H5Aclose(a);
	if (s >= 0)
		H5Sclose(s);
	if (t >= 0)
		H5Tclose(t);
	aqtg_free(l);
	f->nrefs = 0;
	return rc;
}

int aqtg_h5w_time(aqtg_h5w *w, const double *t, size_t n, const char *units,
		  const char *long_name, aqtg_err *e)
{
	frame *f;
	hid_t d;
	int rc;

	if ((rc = usable(w, e)) < 0)
		return rc;
	f = &w->st[w->depth];
	if (f->time >= 0)
		return aqtg_error(e, AQTG_EINPUT, "%s: group already has its time", w->pub.final);
	if ((rc = series(w, "time", t, n, units, long_name, &d, e)) < 0)
		return rc;
	if (H5DSset_scale(d, "time") < 0 ||
	    H5Rcreate(&f->time_ref, cur(w), "time", H5R_OBJECT, -1) < 0) {
		rc = h5fail(w, e, "time", "cannot make the time a dimension scale");
		H5Dclose(d);
		return rc;
	}
	f->time = d;
	f->time_n = n;
	return 0;
}

int aqtg_h5w_signal(aqtg_h5w *w, const char *name, const double *v, size_t n,
		    const char *units, const char *long_name, aqtg_err *e)
{
	frame *f;
	hid_t d;
	int rc;

	if ((rc = usable(w, e)) < 0)
		return rc;
	f = &w->st[w->depth];
	if (f->time < 0)
		return aqtg_error(e, AQTG_EINPUT, "%s: signal '%s' written before the group's time",
				  w->pub.final, name ? name : "");
	if ((hsize_t)n != f->time_n)
		return aqtg_error(e, AQTG_EINPUT, "%s: signal '%s' has %zu samples, the time %llu",
				  w->pub.final, name ? name : "", n,
				  (unsigned long long)f->time_n);
	if ((rc = series(w, name, v, n, units, long_name, &d, e)) < 0)
		return rc;
	rc = attach(w, f, d, name, e);
	return close_obj(w, d, name, rc, e);
}

int aqtg_h5w_array(aqtg_h5w *w, const char *name, const double *v, size_t n,
		   const char *units, const char *long_name, aqtg_err *e)
{
	hid_t d;
	int rc = series(w, name, v, n, units, long_name, &d, e);

	return rc < 0 ? rc : close_obj(w, d, name, 0, e);
}

int aqtg_h5w_matrix(aqtg_h5w *w, const char *name, const double *m, size_t rows,
		    size_t cols, const char *const *row_names,
		    const char *const *col_names, const char *long_name, aqtg_err *e)
{
	hsize_t dims[2] = { rows, cols };
	hid_t d;
	int rc;

	rc = new_dataset(w, name, 2, dims, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, m, &d, e);
	if (rc < 0)
		return rc;
	if (row_names)
		rc = strings_on(w, d, name, "row_names", row_names, rows, e);
	if (rc == 0 && col_names)
		rc = strings_on(w, d, name, "col_names", col_names, cols, e);
	if (rc == 0 && long_name)
		rc = strings_on(w, d, name, "long_name", &long_name, (size_t)-1, e);
	return close_obj(w, d, name, rc, e);
}

/* Copies the rows with every byte after each string's NUL zeroed, so the
 * file does not depend on what the caller's buffers held there. */
static int clean_metrics(const aqtg_h5w *w, const char *name, const aqtg_h5_metric *rows,
			 size_t n, aqtg_h5_metric **out, aqtg_err *e)
{
	aqtg_h5_metric *c;
	size_t i, ln, lu;

	*out = NULL;
	for (i = 0; i < n; i++) {
		if (!memchr(rows[i].name, '\0', sizeof rows[i].name) ||
		    !memchr(rows[i].unit, '\0', sizeof rows[i].unit))
			return aqtg_error(e, AQTG_EINPUT, "%s: metrics '%s': row %zu: name or unit "
					  "not NUL-terminated", w->pub.final, name, i);
	}
	c = aqtg_calloc(n ? n : 1, sizeof *c);
	if (!c)
		return aqtg_error(e, AQTG_ENOMEM, "%s: out of memory", w->pub.final);
	for (i = 0; i < n; i++) {
		ln = strlen(rows[i].name);
		lu = strlen(rows[i].unit);
		memcpy(c[i].name, rows[i].name, ln);
		memcpy(c[i].unit, rows[i].unit, lu);
		c[i].value = rows[i].value;
		c[i].reference = rows[i].reference;
		c[i].tolerance = rows[i].tolerance;
		c[i].margin = rows[i].margin;
	}
	*out = c;
	return 0;
}

int aqtg_h5w_metrics(aqtg_h5w *w, const char *name, const aqtg_h5_metric *rows,
		     size_t n, aqtg_err *e)
{
	aqtg_h5_metric *clean = NULL;
	hid_t mt = H5I_INVALID_HID, ft = H5I_INVALID_HID, d = H5I_INVALID_HID;
	hsize_t dims = n;
	int rc;

	if ((rc = usable(w, e)) < 0)
		return rc;
	if (n && !rows)
		return aqtg_error(e, AQTG_EINPUT, "%s: metrics '%s': no rows", w->pub.final,
				  name ? name : "");
	if ((rc = clean_metrics(w, name ? name : "", rows, n, &clean, e)) < 0)
		return rc;
	mt = aqtg_h5_metric_type(0);
	ft = aqtg_h5_metric_type(1);
	if (mt < 0 || ft < 0)
		rc = h5fail(w, e, name, "cannot set up the metrics type");
	else
		rc = new_dataset(w, name, 1, &dims, ft, mt, clean, &d, e);
	if (rc == 0)
		rc = close_obj(w, d, name, 0, e);
	if (mt >= 0)
		H5Tclose(mt);
	if (ft >= 0)
		H5Tclose(ft);
	aqtg_free(clean);
	return rc;
}

/* ---- commit and abort ---- */

/* Closes every object once; detail (if not NULL) as close_frame. */
static int close_all(aqtg_h5w *w, char *detail, size_t n)
{
	int bad = 0;

	for (; w->depth >= 0; w->depth--)
		if (close_frame(&w->st[w->depth], bad ? NULL : detail, n) < 0)
			bad = -1;
	w->depth = 0;
	if (w->file >= 0 && aqtg_h5_fclose(w->file) < 0) {
		if (!bad && detail)
			aqtg_h5_detail(detail, n);
		bad = -1;
	}
	w->file = H5I_INVALID_HID;
	return bad;
}

int aqtg_h5w_commit(aqtg_h5w *w, aqtg_err *e)
{
	char detail[256];
	int rc;

	if ((rc = usable(w, e)) < 0)
		return rc;
	for (int k = w->depth; k > 0; k--)
		if ((rc = finish_scale(w, &w->st[k], e)) < 0) {
			aqtg_h5w_abort(w, NULL);
			return rc;
		}
	w->state = W_DONE;
	/* Each object closed once, whatever failed: the detail is the first
	 * failure's, which a later call would clear. */
	detail[0] = '\0';
	rc = H5Fflush(w->file, H5F_SCOPE_GLOBAL) < 0 ? -1 : 0;
	if (rc < 0)
		aqtg_h5_detail(detail, sizeof detail);
	if (close_all(w, rc < 0 ? NULL : detail, sizeof detail) < 0)
		rc = -1;
	if (rc < 0) {
		rc = aqtg_error(e, AQTG_EIO, "%s: cannot write the results file%s%s; nothing was "
				"written under that name", w->pub.final, *detail ? ": " : "", detail);
		goto drop;
	}
	return aqtg_publish_commit(&w->pub, e);
drop:
	aqtg_publish_drop(&w->pub, NULL);
	return rc;
}

int aqtg_h5w_abort(aqtg_h5w *w, aqtg_err *e)
{
	if (!w || w->state != W_OPEN)
		return 0;
	w->state = W_DONE;
	close_all(w, NULL, 0);
	return aqtg_publish_drop(&w->pub, e);
}

void aqtg_h5w_destroy(aqtg_h5w *w)
{
	if (!w)
		return;
	aqtg_h5w_abort(w, NULL);
	for (int k = 0; k <= AQTG_H5W_MAX_DEPTH; k++)
		aqtg_free(w->st[k].refs);
	aqtg_publish_release(&w->pub);
	aqtg_free(w);
}

void aqtg_h5_library_close(void)
{
	/* After a failed file or object close, HDF5 1.10 would crash here on
	 * what it freed but still lists; the process ends anyway. */
	if (aqtg_h5_library_closable())
		H5close();
}
