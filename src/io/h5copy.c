/* SPDX-FileCopyrightText: 2026 The aqtg developers
 * SPDX-License-Identifier: GPL-2.0-or-later */
/* Copying a group between results files, each dataset in one read and one
 * write, every object reached from its group's open handle.  Through the
 * reader and the writer by path, a merge of 2000 cases took twice as long as
 * the run that made them, most of it HDF5 looking up paths from the root
 * and flushing its cache at each close.
 *
 * Not by H5Ocopy, which in HDF5 1.10 crashes on an object whose attributes
 * are kept densely (more than 8: a case's metrics), on a group holding one,
 * and when the disk fills.  The attributes are copied as they are, but for
 * those of a dimension scale, whose references name objects of their own
 * file: they are made anew to name the copy's time and signals. */
#include "io/h5copy.h"

#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <hdf5.h>

#include "io/h5_impl.h"
#include "util/mem.h"

typedef struct copy {
	aqtg_h5r *r;
	aqtg_h5w *w;
	const char *from, *to;  /* the two files, for messages */
	aqtg_err *e;
	int rc;
} copy;

/* One group being copied: its time's reference on each side, and the
 * copied signals attached to it, for the time's REFERENCE_LIST. */
typedef struct level {
	hid_t src;
	const char *path;        /* in the source */
	int has_time;
	hobj_ref_t src_time, dst_time;
	hobj_ref_t *refs;
	size_t nrefs, cap;
} level;

/* The first failure, named with file: the source's, or the copy's for a
 * write (a full disk is the copy's). */
static int vfail(copy *c, int code, const char *file, const char *path, const char *fmt,
		 va_list ap)
{
	char detail[256], what[256];

	if (code == AQTG_EIO)
		aqtg_h5_detail(detail, sizeof detail);
	else
		detail[0] = '\0';
	vsnprintf(what, sizeof what, fmt, ap);
	if (c->rc == 0)
		c->rc = aqtg_error(c->e, code, "%s: %s: %s%s%s", file, path, what,
				   *detail ? ": " : "", detail);
	return -1;
}

static int fail(copy *c, int code, const char *path, const char *fmt, ...)
	__attribute__((format(printf, 4, 5)));

static int fail(copy *c, int code, const char *path, const char *fmt, ...)
{
	va_list ap;
	int rc;

	va_start(ap, fmt);
	rc = vfail(c, code, c->from, path, fmt, ap);
	va_end(ap);
	return rc;
}

static int wfail(copy *c, const char *path, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));

static int wfail(copy *c, const char *path, const char *fmt, ...)
{
	va_list ap;
	int rc;

	va_start(ap, fmt);
	rc = vfail(c, AQTG_EIO, c->to, path, fmt, ap);
	va_end(ap);
	return rc;
}

/* The memory type that a file type is read into and written from: a string
 * type as it is (a native string type is a fixed C string), anything else
 * the machine's; and whether values of it hold memory of their own that
 * HDF5 allocated on reading (variable-length strings and lists). */
static hid_t mem_type(hid_t ft)
{
	return H5Tget_class(ft) == H5T_STRING ? H5Tcopy(ft) : H5Tget_native_type(ft, H5T_DIR_DEFAULT);
}

static int holds_vlen(hid_t mt)
{
	return H5Tdetect_class(mt, H5T_VLEN) > 0 || H5Tis_variable_str(mt) > 0;
}

/* An attribute that holds no references, copied as it is onto the object
 * dname of dloc. */
static int copy_plain(copy *c, hid_t sa, hid_t dloc, const char *dname, const char *name,
		      const char *path)
{
	hid_t ft = H5Aget_type(sa), sp = H5Aget_space(sa), mt = H5I_INVALID_HID,
	      da = H5I_INVALID_HID;
	hssize_t n = sp >= 0 ? H5Sget_simple_extent_npoints(sp) : -1;
	void *buf = NULL;
	int vlen = 0, rc = 0;

	if (ft < 0 || n < 0)
		rc = fail(c, AQTG_EIO, path, "cannot read attribute '%s'", name);
	else if (H5Tdetect_class(ft, H5T_REFERENCE) != 0)
		rc = fail(c, AQTG_EINPUT, path, "attribute '%s' holds references, which only a "
			  "dimension scale's may", name);
	else if ((mt = mem_type(ft)) < 0)
		rc = fail(c, AQTG_EIO, path, "cannot read attribute '%s'", name);
	else if (!(buf = aqtg_calloc(n ? (size_t)n : 1, H5Tget_size(mt))))
		rc = c->rc = aqtg_error(c->e, AQTG_ENOMEM, "out of memory");
	else if (H5Aread(sa, mt, buf) < 0)
		rc = fail(c, AQTG_EIO, path, "cannot read attribute '%s'", name);
	else {
		vlen = holds_vlen(mt);
		if ((da = H5Acreate_by_name(dloc, dname, name, ft, sp, H5P_DEFAULT, H5P_DEFAULT,
					    H5P_DEFAULT)) < 0 || H5Awrite(da, mt, buf) < 0)
			rc = wfail(c, path, "cannot write attribute '%s'", name);
		/* Read, so HDF5's strings are in buf whether or not the write went. */
		if (vlen)
			H5Dvlen_reclaim(mt, sp, H5P_DEFAULT, buf);
	}
	aqtg_free(buf);
	if (da >= 0)
		H5Aclose(da);
	if (mt >= 0)
		H5Tclose(mt);
	if (sp >= 0)
		H5Sclose(sp);
	if (ft >= 0)
		H5Tclose(ft);
	return rc;
}

static int grow(copy *c, level *l)
{
	size_t cap;
	hobj_ref_t *r;

	if (l->nrefs < l->cap)
		return 0;
	cap = l->cap ? 2 * l->cap : 128;
	if (!(r = aqtg_realloc(l->refs, cap * sizeof *r)))
		return c->rc = aqtg_error(c->e, AQTG_ENOMEM, "out of memory");
	l->refs = r;
	l->cap = cap;
	return 0;
}

/* The copy of a signal names the copy's time: its source must name its own
 * group's time (every aqtg file's do), and the copy joins the time's list. */
static int reattach(copy *c, level *l, hid_t sa, const char *name, const char *path)
{
	hid_t t = H5Tvlen_create(H5T_STD_REF_OBJ), da = H5I_INVALID_HID, sp = H5Aget_space(sa);
	hvl_t got = { 0, NULL }, list = { 1, &l->dst_time };
	int rc = 0;

	if (t < 0 || sp < 0 || H5Sget_simple_extent_npoints(sp) != 1 ||
	    H5Aread(sa, t, &got) < 0)
		rc = fail(c, AQTG_EIO, path, "cannot read its dimension scale");
	else if (!l->has_time || got.len != 1 ||
		 memcmp(got.p, &l->src_time, sizeof l->src_time) != 0)
		rc = fail(c, AQTG_EINPUT, path, "attached to a dimension scale other than its "
			  "group's time");
	if (got.p)
		H5Dvlen_reclaim(t, sp, H5P_DEFAULT, &got);
	if (rc == 0)
		rc = grow(c, l);
	if (rc == 0 && ((da = H5Acreate_by_name(aqtg_h5w_current(c->w), name, "DIMENSION_LIST", t,
						sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT)) < 0 ||
			H5Awrite(da, t, &list) < 0 ||
			H5Rcreate(&l->refs[l->nrefs], aqtg_h5w_current(c->w), name, H5R_OBJECT,
				  -1) < 0))
		rc = wfail(c, path, "cannot attach the copy to its time");
	else if (rc == 0)
		l->nrefs++;
	if (da >= 0)
		H5Aclose(da);
	if (sp >= 0)
		H5Sclose(sp);
	if (t >= 0)
		H5Tclose(t);
	return rc;
}

/* The copy's time lists the copied signals, the compound H5DS writes. */
static int relist(copy *c, level *l)
{
	typedef struct { hobj_ref_t ref; int dim; } ds_list;
	ds_list *v;
	hsize_t n = l->nrefs;
	hid_t t = H5I_INVALID_HID, a = H5I_INVALID_HID, sp = H5I_INVALID_HID;
	char path[4096];
	int rc = 0;

	if (!l->has_time || !l->nrefs)
		return 0;
	snprintf(path, sizeof path, "%s/time", l->path);
	if (!(v = aqtg_calloc(l->nrefs, sizeof *v)))
		return c->rc = aqtg_error(c->e, AQTG_ENOMEM, "out of memory");
	for (size_t i = 0; i < l->nrefs; i++)
		v[i].ref = l->refs[i];
	if ((t = H5Tcreate(H5T_COMPOUND, sizeof *v)) < 0 ||
	    H5Tinsert(t, "dataset", offsetof(ds_list, ref), H5T_STD_REF_OBJ) < 0 ||
	    H5Tinsert(t, "dimension", offsetof(ds_list, dim), H5T_NATIVE_INT) < 0 ||
	    (sp = H5Screate_simple(1, &n, NULL)) < 0 ||
	    (a = H5Acreate_by_name(aqtg_h5w_current(c->w), "time", "REFERENCE_LIST", t, sp,
				   H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT)) < 0 ||
	    H5Awrite(a, t, v) < 0)
		rc = wfail(c, path, "cannot list the signals of the copy's time");
	if (a >= 0)
		H5Aclose(a);
	if (sp >= 0)
		H5Sclose(sp);
	if (t >= 0)
		H5Tclose(t);
	aqtg_free(v);
	return rc;
}

typedef struct attrs_ctx {
	copy *c;
	level *l;           /* for a dataset's dimension scale; NULL for a group */
	const char *dname;  /* the copy's name in the writer's current group */
	const char *path;
	int (*skip)(const char *name);  /* attributes not copied, or NULL */
} attrs_ctx;

static int copy_attr(attrs_ctx *x, hid_t o, const char *name)
{
	hid_t a;
	int rc;

	/* The time's list of signals is the copy's own, written last. */
	if ((x->l && !strcmp(name, "REFERENCE_LIST")) || (x->skip && x->skip(name)))
		return 0;
	if ((a = H5Aopen(o, name, H5P_DEFAULT)) < 0)
		return fail(x->c, AQTG_EIO, x->path, "cannot open attribute '%s'", name);
	if (x->l && !strcmp(name, "DIMENSION_LIST"))
		rc = reattach(x->c, x->l, a, x->dname, x->path);
	else
		rc = copy_plain(x->c, a, aqtg_h5w_current(x->c->w), x->dname, name, x->path);
	H5Aclose(a);
	return rc;
}

/* The attributes of src onto dname of the writer's current group, by name:
 * a dataset that H5Ocopy made and that then got attributes through an open
 * handle cannot be closed at all.  In creation order where tracked, else in
 * name order (as the reader lists them: aqtg_h5_members). */
static int copy_attrs(copy *c, level *l, hid_t src, const char *dname, const char *path,
		      int (*skip)(const char *name))
{
	attrs_ctx x = { c, l, dname, path, skip };
	aqtg_h5_names names;
	int rc = 0;

	if (aqtg_h5_members(src, 1, 0, &names) < 0)
		return fail(c, AQTG_EIO, path, "cannot list its attributes");
	for (size_t i = 0; i < names.n && rc == 0; i++)
		rc = copy_attr(&x, src, names.v[i]);
	aqtg_h5_names_release(&names);
	return rc < 0 ? -1 : 0;
}

/* A dataset whose attributes H5Ocopy cannot carry: a case's metrics, through
 * the reader and the writer, its attributes after it. */
static int copy_dense(copy *c, const char *name, const char *path, hid_t s)
{
	aqtg_h5_metric *rows;
	size_t n;
	int rc;

	hid_t t = H5Dget_type(s);
	H5T_class_t cls = t >= 0 ? H5Tget_class(t) : H5T_NO_CLASS;

	if (t >= 0)
		H5Tclose(t);
	if (cls != H5T_COMPOUND)
		return fail(c, AQTG_EINPUT, path, "a dataset of attributes too many to be kept "
			    "compactly that is not a table of metrics cannot be copied");
	if ((rc = aqtg_h5r_metrics(c->r, path, &rows, &n, c->e)) < 0)
		return c->rc = rc;
	rc = aqtg_h5w_metrics(c->w, name, rows, n, c->e);
	aqtg_free(rows);
	if (rc < 0)
		return c->rc = rc;
	return copy_attrs(c, NULL, s, name, path, NULL);
}

/* Whether s keeps its attributes densely, which H5Ocopy cannot copy. */
static int dense(copy *c, hid_t s, const char *path)
{
	hid_t p = H5Dget_create_plist(s);
	unsigned max_compact = 0, min_dense = 0;
	int n = H5Aget_num_attrs(s);
	herr_t rc = p >= 0 ? H5Pget_attr_phase_change(p, &max_compact, &min_dense) : -1;

	if (p >= 0)
		H5Pclose(p);
	if (rc < 0 || n < 0)
		return fail(c, AQTG_EIO, path, "cannot count its attributes");
	return (unsigned)n > max_compact;
}

/* The dataset s as name in the writer's current group, with the same type,
 * shape and creation properties, its data in one read and one write.  (Not
 * H5Ocopy, which crashes in HDF5 1.10 when the disk fills.) */
static int copy_data(copy *c, hid_t s, const char *name, const char *path)
{
	hid_t ft = H5Dget_type(s), sp = H5Dget_space(s), dcpl = H5Dget_create_plist(s),
	      mt = H5I_INVALID_HID, d = H5I_INVALID_HID;
	hssize_t n = sp >= 0 ? H5Sget_simple_extent_npoints(sp) : -1;
	void *buf = NULL;
	int vlen = 0, rc = 0;

	if (ft < 0 || n < 0 || dcpl < 0 || (mt = mem_type(ft)) < 0)
		rc = fail(c, AQTG_EIO, path, "cannot read it");
	else if (H5Tdetect_class(ft, H5T_REFERENCE) != 0)
		rc = fail(c, AQTG_EINPUT, path, "a dataset of references cannot be copied");
	else if (!(buf = aqtg_calloc(n ? (size_t)n : 1, H5Tget_size(mt))))
		rc = c->rc = aqtg_error(c->e, AQTG_ENOMEM, "out of memory");
	else if (n && H5Dread(s, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) < 0)
		rc = fail(c, AQTG_EIO, path, "cannot read it");
	else {
		vlen = holds_vlen(mt);
		if ((d = H5Dcreate2(aqtg_h5w_current(c->w), name, ft, sp, H5P_DEFAULT, dcpl,
				    H5P_DEFAULT)) < 0 ||
		    (n && H5Dwrite(d, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) < 0))
			rc = wfail(c, path, "cannot write it");
		if (vlen)
			H5Dvlen_reclaim(mt, sp, H5P_DEFAULT, buf);
	}
	aqtg_free(buf);
	if (d >= 0 && H5Dclose(d) < 0 && rc == 0)
		rc = wfail(c, path, "cannot write it");
	if (mt >= 0)
		H5Tclose(mt);
	if (dcpl >= 0)
		H5Pclose(dcpl);
	if (sp >= 0)
		H5Sclose(sp);
	if (ft >= 0)
		H5Tclose(ft);
	return rc;
}

static int copy_dataset(copy *c, level *l, hid_t s, const char *name, const char *path)
{
	int rc;

	if ((rc = dense(c, s, path)) != 0)
		return rc < 0 ? rc : copy_dense(c, name, path, s);
	if ((rc = copy_data(c, s, name, path)) < 0)
		return rc;
	return copy_attrs(c, l, s, name, path, NULL);
}

static int copy_level(copy *c, hid_t src, const char *path, const char *name);

/* The member name of the group g, whatever it is, copied. */
static int copy_member(copy *c, level *l, hid_t g, const char *name)
{
	char path[4096];
	hid_t o;
	int rc;

	if (l->has_time && !strcmp(name, "time"))
		return 0;  /* copied first */
	snprintf(path, sizeof path, "%s/%s", l->path, name);
	if ((o = H5Oopen(g, name, H5P_DEFAULT)) < 0)
		return fail(c, AQTG_EIO, path, "cannot open it");
	switch (H5Iget_type(o)) {
	case H5I_GROUP:
		rc = copy_level(c, o, path, name);
		break;
	case H5I_DATASET:
		rc = copy_dataset(c, l, o, name, path);
		break;
	default:
		rc = fail(c, AQTG_EINPUT, path, "neither a group nor a dataset");
	}
	H5Oclose(o);
	return rc < 0 ? -1 : 0;
}

/* The time first: the signals' copies are attached to it. */
static int copy_time(copy *c, level *l)
{
	char path[4096];
	htri_t t = H5Lexists(l->src, "time", H5P_DEFAULT);
	hid_t s;
	int rc;

	snprintf(path, sizeof path, "%s/time", l->path);
	if (t < 0)
		return fail(c, AQTG_EIO, l->path, "cannot look for its time");
	if (t == 0)
		return 0;
	if ((s = H5Dopen2(l->src, "time", H5P_DEFAULT)) < 0)
		return fail(c, AQTG_EIO, path, "cannot open it");
	rc = copy_data(c, s, "time", path);
	H5Dclose(s);
	if (rc < 0)
		return rc;
	if (H5Rcreate(&l->src_time, l->src, "time", H5R_OBJECT, -1) < 0 ||
	    H5Rcreate(&l->dst_time, aqtg_h5w_current(c->w), "time", H5R_OBJECT, -1) < 0)
		return fail(c, AQTG_EIO, path, "cannot refer to it or its copy");
	l->has_time = 1;
	if ((s = H5Dopen2(l->src, "time", H5P_DEFAULT)) < 0)
		return fail(c, AQTG_EIO, path, "cannot open it");
	rc = copy_attrs(c, l, s, "time", path, NULL);
	H5Dclose(s);
	return rc;
}

/* The group src as name in the writer's current group: attributes, time,
 * then the rest in name order, the order in which the reader lists them. */
static int copy_level(copy *c, hid_t src, const char *path, const char *name)
{
	level l = { src, path, 0, 0, 0, NULL, 0, 0 };
	aqtg_h5_names names;
	int rc;

	if ((rc = aqtg_h5w_group_begin(c->w, name, c->e)) < 0)
		return c->rc = rc;
	if ((rc = copy_attrs(c, NULL, src, ".", path, NULL)) == 0 &&
	    (rc = copy_time(c, &l)) == 0) {
		/* In creation order, as the writer made them. */
		if (aqtg_h5_members(src, 0, 0, &names) < 0)
			rc = fail(c, AQTG_EIO, path, "cannot list its members");
		else {
			for (size_t i = 0; i < names.n && rc == 0; i++)
				rc = copy_member(c, &l, src, names.v[i]);
			aqtg_h5_names_release(&names);
			if (rc == 0)
				rc = relist(c, &l);
		}
	}
	aqtg_free(l.refs);
	if (rc < 0)
		return rc;
	if ((rc = aqtg_h5w_group_end(c->w, c->e)) < 0)
		return c->rc = rc;
	return 0;
}

int aqtg_h5_copy_group(aqtg_h5r *r, const char *src, aqtg_h5w *w, const char *name,
		       aqtg_err *e)
{
	copy c = { r, w, aqtg_h5r_name(r), aqtg_h5w_name(w), e, 0 };
	hid_t s;
	int rc;

	aqtg_h5_quiet();
	if ((s = H5Gopen2(aqtg_h5r_hid(r), src, H5P_DEFAULT)) < 0) {
		fail(&c, AQTG_EIO, src, "cannot open it");
		return c.rc;
	}
	rc = copy_level(&c, s, src, name);
	H5Gclose(s);
	return rc < 0 ? (c.rc ? c.rc : rc) : 0;
}

int aqtg_h5_copy_attrs(aqtg_h5r *r, const char *src, aqtg_h5w *w,
		       int (*skip)(const char *name), aqtg_err *e)
{
	copy c = { r, w, aqtg_h5r_name(r), aqtg_h5w_name(w), e, 0 };
	hid_t o;
	int rc;

	aqtg_h5_quiet();
	if ((o = H5Oopen(aqtg_h5r_hid(r), src, H5P_DEFAULT)) < 0) {
		fail(&c, AQTG_EIO, src, "cannot open it");
		return c.rc;
	}
	rc = copy_attrs(&c, NULL, o, ".", src, skip);
	H5Oclose(o);
	return rc < 0 ? (c.rc ? c.rc : rc) : 0;
}

int aqtg_h5_link_group(aqtg_h5w *w, const char *name, const char *file, const char *obj,
		       aqtg_err *e)
{
	copy c = { NULL, w, file, aqtg_h5w_name(w), e, 0 };

	aqtg_h5_quiet();
	if (H5Lcreate_external(file, obj, aqtg_h5w_current(w), name, H5P_DEFAULT,
			       H5P_DEFAULT) < 0) {
		wfail(&c, name, "cannot create the link to %s in %s", obj, file);
		return c.rc;
	}
	return 0;
}
