# SPDX-FileCopyrightText: 2026 The aqtg developers
# SPDX-License-Identifier: GPL-2.0-or-later
ACLOCAL_AMFLAGS = -I m4
AM_CPPFLAGS = -I$(top_srcdir)/src -I$(top_srcdir)/tests -I$(top_builddir)
AM_CFLAGS = -std=c11 -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE $(WARN_CFLAGS) \
	$(YAML_CFLAGS) $(HDF5_CFLAGS) $(NLOPT_CFLAGS) $(LAPACKE_CFLAGS) $(NETTLE_CFLAGS) $(XML_CFLAGS)
AQTG_DEPS_LIBS = $(YAML_LIBS) $(HDF5_LIBS) $(NLOPT_LIBS) $(LAPACKE_LIBS) $(NETTLE_LIBS) \
	$(XML_LIBS) $(SUNDIALS_LIBS) -lm

# The engine, as an internal library that the program, the tests, the
# benchmarks and the fuzz harness all link.
check_PROGRAMS =
TESTS =
noinst_LIBRARIES = src/libaqtg.a
src_libaqtg_a_SOURCES = \
	src/util/error.c src/util/error.h \
	src/util/mem.c src/util/mem.h \
	src/util/cleanup.c src/util/cleanup.h \
	src/util/files.c src/util/files.h \
	src/util/publish.c src/util/publish.h \
	src/util/sha256.c src/util/sha256.h \
	src/util/search.c src/util/search.h \
	src/io/units.c src/io/units.h src/io/display.c src/io/display.h \
	src/io/yamlx.c src/io/yamlx.h src/io/yget.c \
	src/input.c src/input.h \
	src/model/aircraft.c src/model/aircraft.h src/model/aircraft_impl.h \
	src/model/mass.c src/model/mass.h \
	src/model/aero.c src/model/aero.h \
	src/model/propulsion.c src/model/propulsion.h \
	src/model/model.c src/model/model.h \
	src/fly/record.c src/fly/record.h \
	src/qtg/results.c src/qtg/results.h \
	src/qtg/plan.c src/qtg/plan.h src/qtg/planbind.c src/qtg/planbind.h \
	src/fly/fly.c src/fly/fly.h \
	src/judge/evaluate.c src/judge/evaluate.h src/judge/evaluate_impl.h \
	src/judge/evaluate_read.c src/judge/evaluate_data.c \
	src/solve/linmodes.c src/solve/linmodes.h
include $(srcdir)/src/model/local.mk
include $(srcdir)/src/io/hdf5.mk
include $(srcdir)/src/solve/local.mk
include $(srcdir)/src/fly/local.mk
include $(srcdir)/src/judge/local.mk
include $(srcdir)/src/report/local.mk
include $(srcdir)/src/tune/local.mk
include $(srcdir)/src/import/local.mk
include $(srcdir)/src/ident/local.mk

bin_PROGRAMS = aqtg
aqtg_SOURCES = src/aqtg.c src/cmd.h src/cmd_util.c src/cmd_util.h \
	src/cmd_check.c src/cmd_eval.c src/cmd_trim.c src/cmd_trim.h src/cmd_linearize.c \
	src/cmd_run.c src/cmd_case.c src/cmd_case.h src/cmd_fit.c src/cmd_fit.h src/cmd_fit_report.c src/cmd_fit_tex.c src/cmd_merge.c src/cmd_compare.c src/cmd_report.c src/cmd_tune.c src/cmd_tune_impl.h src/cmd_tune_write.c \
	src/cmd_import.c src/cmd_export.c
aqtg_LDADD = src/libaqtg.a $(AQTG_DEPS_LIBS) -lpthread

# Shipped data, installed under $(pkgdatadir).
nobase_dist_pkgdata_DATA =
include $(srcdir)/aircraft/local.mk
include $(srcdir)/schemas/local.mk
include $(srcdir)/validation/local.mk

dist_man_MANS = man/aqtg-aircraft.5 man/aqtg-conditions.5 \
	man/aqtg-controllers.5 man/aqtg-testplan.5 man/aqtg-results.5 man/aqtg-plot.1 \
	man/aqtg-tolerances.5 \
	man/aqtg-import.1 man/aqtg-fit.5
# aqtg(1) names the installed data folder: made from man/aqtg.1.in with the
# configured $(pkgdatadir), at make time so that `make prefix=...` agrees.
nodist_man_MANS = man/aqtg.1
man/aqtg.1: $(srcdir)/man/aqtg.1.in Makefile
	$(AM_V_GEN)$(MKDIR_P) man && \
	sed -e 's|@pkgdatadir[@]|$(pkgdatadir)|g' $(srcdir)/man/aqtg.1.in > $@.tmp && \
	mv $@.tmp $@
CLEANFILES = man/aqtg.1

# The plotting tool, installed beside the program.
dist_bin_SCRIPTS = tools/aqtg-plot

# Tests: everything speaks TAP, read by Automake's TAP driver.
LOG_DRIVER = env AM_TAP_AWK='$(AWK)' $(SHELL) $(top_srcdir)/build-aux/tap-driver.sh
TEST_EXTENSIONS = .sh
SH_LOG_DRIVER = $(LOG_DRIVER)
AM_TESTS_ENVIRONMENT = \
	top_srcdir='$(abs_top_srcdir)'; top_builddir='$(abs_top_builddir)'; \
	AQTG='$(abs_top_builddir)/aqtg'; PYTHON='$(PYTHON)'; \
	export top_srcdir top_builddir AQTG PYTHON;

EXTRA_DIST = tools/quickstart tools/hinge-derivatives tests/tap.h tests/lib.sh README.md man/aqtg.1.in \
	tools/debian-check debian COPYING LICENSES .reuse/dep5
include $(srcdir)/tests/local.mk
include $(srcdir)/bench/local.mk
include $(srcdir)/src/model/tests.mk

check_LIBRARIES = tests/libtap.a
tests_libtap_a_SOURCES = tests/tap.c tests/tap.h
TEST_LDADD = tests/libtap.a src/libaqtg.a $(AQTG_DEPS_LIBS)
