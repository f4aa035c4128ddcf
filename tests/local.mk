# SPDX-FileCopyrightText: 2026 The aqtg developers
# SPDX-License-Identifier: GPL-2.0-or-later
# Tests; included by the top Makefile.am.
check_PROGRAMS += tests/unit/test_units tests/unit/test_yamlx
tests_unit_test_units_LDADD = $(TEST_LDADD)
tests_unit_test_yamlx_LDADD = $(TEST_LDADD)
TESTS += tests/unit/test_units tests/unit/test_yamlx

# The fuzz harness: a libFuzzer target with clang, a replay program otherwise.
check_PROGRAMS += tests/fuzz/fuzz_yaml
tests_fuzz_fuzz_yaml_LDADD = src/libaqtg.a $(AQTG_DEPS_LIBS)
if HAVE_LIBFUZZER
tests_fuzz_fuzz_yaml_CFLAGS = $(AM_CFLAGS) -DAQTG_LIBFUZZER -fsanitize=fuzzer
tests_fuzz_fuzz_yaml_LDFLAGS = -fsanitize=fuzzer
endif

# End-to-end tests of the aqtg program.
TESTS += tests/e2e/cli.sh tests/e2e/bad-input.sh tests/e2e/check-run.sh tests/e2e/fuzz-replay.sh tests/e2e/schemas.sh \
	tests/e2e/run.sh tests/e2e/merge.sh tests/e2e/merge-link.sh tests/e2e/compare.sh tests/e2e/report.sh tests/e2e/report-appendices.sh tests/e2e/tune.sh \
	tests/e2e/validation.sh tests/e2e/envelope.sh tests/e2e/disk-full.sh tests/e2e/interrupt.sh \
	tests/e2e/special-files.sh tests/e2e/output-checks.sh tests/e2e/stdout-full.sh \
	tests/e2e/messages.sh tests/e2e/alloc-faults.sh tests/e2e/report-qtg.sh
TESTS += tests/e2e/import.sh tests/e2e/import-trim.sh tests/e2e/import-seneca.sh
# The shipped PA-34 against JSBSim's own trims of the same files (issue 14).
TESTS += tests/e2e/seneca-jsbsim.sh
EXTRA_DIST += tests/e2e/seneca-jsbsim.sh
# The README's Slurm recipe on a real single-node cluster (issue 18).
TESTS += tests/e2e/slurm.sh
EXTRA_DIST += tests/e2e/slurm.sh
# The tolerance library and the plans that use it (issue 15).
TESTS += tests/e2e/library.sh
EXTRA_DIST += tests/e2e/library.sh tests/e2e/import-seneca.sh tests/aircraft_diff.py
EXTRA_DIST += tests/e2e/merge-link.sh tests/e2e/report-qtg.sh tests/e2e/import.sh tests/e2e/import-trim.sh tests/e2e/check-run.sh tests/e2e/envelope.sh tests/e2e/alloc-faults.sh tests/e2e/messages.sh tests/e2e/stdout-full.sh tests/e2e/disk-full.sh tests/e2e/interrupt.sh tests/e2e/special-files.sh tests/e2e/output-checks.sh tests/e2e/tune.sh tests/e2e/report-appendices.sh tests/e2e/validation.sh tests/e2e/trim.sh tests/e2e/run.sh tests/e2e/merge.sh tests/e2e/compare.sh tests/e2e/report.sh bench/bench_trim.c tests/e2e/cli.sh tests/e2e/bad-input.sh tests/e2e/fuzz-replay.sh tests/e2e/schemas.sh tests/schema_check.py \
	tests/bad tests/data tests/fuzz/seeds
# More cases and events than the results writer once kept (issue 17).
TESTS += tests/e2e/large-plan.sh tests/e2e/stream.sh tests/e2e/sweep.sh
EXTRA_DIST += tests/e2e/large-plan.sh tests/e2e/stream.sh tests/e2e/sweep.sh
# The report of a large run in volumes (issue 17).
TESTS += tests/e2e/volumes.sh
EXTRA_DIST += tests/e2e/volumes.sh
# The lateral-directional cases of both Level 5 plans (issue 15).
TESTS += tests/e2e/lateral.sh
EXTRA_DIST += tests/e2e/lateral.sh
# Vmca as a case of the plan (issue 16).
TESTS += tests/e2e/vmca-case.sh
EXTRA_DIST += tests/e2e/vmca-case.sh
# The stall warning and the stall, 2c(8) (issue 15).
TESTS += tests/e2e/stall.sh
EXTRA_DIST += tests/e2e/stall.sh
# The control forces' 2c(7) gradient against the static stick-free relation (issue 15).
TESTS += tests/e2e/force-gradient.sh tests/e2e/hinge-derivatives.sh
EXTRA_DIST += tests/e2e/force-gradient.sh tests/e2e/hinge-derivatives.sh
# The 180 hp model of the VRDR's 172N, flown by --aircraft (issue 20).
TESTS += tests/e2e/c172n.sh
EXTRA_DIST += tests/e2e/c172n.sh
# aqtg fit against a synthetic truth, its bounds, prior and --hold-out.
TESTS += tests/e2e/fit.sh
EXTRA_DIST += tests/e2e/fit.sh

CLEANFILES += tests/fuzz/replay.err

# The model against hand calculations.
check_PROGRAMS += tests/unit/test_model
tests_unit_test_model_LDADD = $(TEST_LDADD) -lpthread
TESTS += tests/unit/test_model

# The stall warning's thresholds, hysteresis and refusals.
check_PROGRAMS += tests/unit/test_stall
tests_unit_test_stall_LDADD = $(TEST_LDADD)
TESTS += tests/unit/test_stall

check_PROGRAMS += tests/unit/test_sha256
tests_unit_test_sha256_LDADD = $(TEST_LDADD)
TESTS += tests/unit/test_sha256
# aqtg_path_from: the paths of aqtg merge --link.
check_PROGRAMS += tests/unit/test_files
tests_unit_test_files_LDADD = $(TEST_LDADD)
TESTS += tests/unit/test_files

check_PROGRAMS += tests/unit/test_record
tests_unit_test_record_LDADD = $(TEST_LDADD)
TESTS += tests/unit/test_record

check_PROGRAMS += tests/unit/test_results
tests_unit_test_results_LDADD = $(TEST_LDADD)
TESTS += tests/unit/test_results
check_PROGRAMS += tests/unit/test_publish
tests_unit_test_publish_LDADD = $(TEST_LDADD)
TESTS += tests/unit/test_publish

check_PROGRAMS += tests/unit/test_evaluate
tests_unit_test_evaluate_LDADD = $(TEST_LDADD)
TESTS += tests/unit/test_evaluate

# The tolerance library against the regulation's printed numbers.
check_PROGRAMS += tests/unit/test_library
tests_unit_test_library_LDADD = $(TEST_LDADD)
TESTS += tests/unit/test_library

check_PROGRAMS += tests/unit/test_display
tests_unit_test_display_LDADD = $(TEST_LDADD)
TESTS += tests/unit/test_display

# The envelope of a case: its edges from the aircraft's tables, a flight
# that leaves it, one that flies past an edge on purpose.
check_PROGRAMS += tests/unit/test_envelope
tests_unit_test_envelope_SOURCES = tests/unit/test_envelope.c tests/unit/fly_trim.h
tests_unit_test_envelope_LDADD = $(TEST_LDADD)
TESTS += tests/unit/test_envelope

# The disk-full shim, an LD_PRELOAD library for tests/e2e/disk-full.sh, built
# by its own rule (the project does not use libtool): without the user's
# CFLAGS, so that a sanitizer build does not make it need the sanitizer's
# runtime in every program it is preloaded into (the sanitizer's symbolizer).
check_SCRIPTS = tests/shim/enospc.so
tests/shim/enospc.so: $(srcdir)/tests/shim/enospc.c $(srcdir)/tests/shim/fdpath.h
	@$(MKDIR_P) tests/shim
	$(AM_V_CCLD)$(CC) -std=c11 -O1 -fPIC -shared -o $@ $(srcdir)/tests/shim/enospc.c -ldl
EXTRA_DIST += tests/shim/enospc.c tests/shim/lsan.supp
CLEANFILES += tests/shim/enospc.so
# The I/O fault shim of tests/e2e/io-faults.sh: the N-th call fails.
check_SCRIPTS += tests/shim/iofault.so
tests/shim/iofault.so: $(srcdir)/tests/shim/iofault.c $(srcdir)/tests/shim/fdpath.h
	@$(MKDIR_P) tests/shim
	$(AM_V_CCLD)$(CC) -std=c11 -O1 -fPIC -shared -o $@ $(srcdir)/tests/shim/iofault.c -ldl
EXTRA_DIST += tests/shim/iofault.c tests/shim/fdpath.h tests/e2e/io-faults.sh
CLEANFILES += tests/shim/iofault.so
TESTS += tests/e2e/io-faults.sh

check_PROGRAMS += tests/unit/test_faults
tests_unit_test_faults_LDADD = $(TEST_LDADD)
TESTS += tests/unit/test_faults

# The licence: COPYING, SPDX lines, reuse lint (REUSE 3.0).
TESTS += tests/e2e/licence.sh
EXTRA_DIST += tests/e2e/licence.sh

# Installed use: make install under a prefix, short names from any folder.
TESTS += tests/e2e/install.sh
EXTRA_DIST += tests/e2e/install.sh

# aqtg export: a case as CSV, against h5py.
TESTS += tests/e2e/export.sh
EXTRA_DIST += tests/e2e/export.sh

# Option conventions across the commands.
TESTS += tests/e2e/options.sh
EXTRA_DIST += tests/e2e/options.sh

# '-' reads standard input where a file is read.
TESTS += tests/e2e/stdin.sh
EXTRA_DIST += tests/e2e/stdin.sh
