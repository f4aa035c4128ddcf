#!/bin/sh
# SPDX-FileCopyrightText: 2026 The aqtg developers
# SPDX-License-Identifier: GPL-2.0-or-later
# A full disk while aqtg run or aqtg merge writes its results: a clear error,
# exit 3 (the system refused, not the input), no crash, no temporary file
# left, an earlier results file as it was.  The disk fills through an
# LD_PRELOAD shim (tests/shim/enospc.c: writes fail with ENOSPC after N
# bytes), so no privileges are needed; as root, a small tmpfs too.
. "$top_srcdir/tests/lib.sh"
tmp=$(mktemp -d)
mnt=
trap '[ -n "$mnt" ] && umount "$mnt" 2>/dev/null; rm -rf "$tmp"' EXIT
small=$top_srcdir/tests/data/plan-small.yaml
shim=${top_builddir:-$top_srcdir}/tests/shim/enospc.so
# A sanitizer build: HDF5's own leak on a failed H5Fcreate is not ours.
supp=$top_srcdir/tests/shim/lsan.supp

# full AFTER DIR ARGS...: runs aqtg with the writes into DIR failing after
# AFTER bytes.
full() {
	after=$1 match=$2
	shift 2
	out=$(AQTG_ENOSPC_AFTER=$after AQTG_ENOSPC_MATCH=$match LD_PRELOAD=$shim \
		LSAN_OPTIONS="${LSAN_OPTIONS:+$LSAN_OPTIONS:}suppressions=$supp" \
		"$AQTG" -q "$@" 2>&1) && rc=0 || rc=$?
}

# temporaries DIR: the temporary results files left in DIR, if any.
temporaries() {
	ls -A "$1" | grep '\.tmp-' || true
}

"$AQTG" -q run "$small" -o "$tmp/out" >/dev/null 2>&1
"$AQTG" -q run "$small" -o "$tmp/s" --shard 1/2 >/dev/null 2>&1
"$AQTG" -q run "$small" -o "$tmp/s" --shard 2/2 >/dev/null 2>&1
size=$(wc -c < "$tmp/out/small.h5")
before=$(cksum < "$tmp/out/small.h5")
check "a results file of the small plan ($size bytes) and two shards" eval \
	'[ "$size" -gt 100000 ] && [ -f "$tmp/s/small.shard-2-of-2.h5" ]'

# At creation, amid the cases, and at the final flush and close.
for after in 0 $((size / 10)) $((size / 2)) $((size * 9 / 10)); do
	full $after "$tmp/out/" run "$small" -o "$tmp/out" --force
	check "run, disk full after $after bytes: exit 3, not a crash ($rc)" [ "$rc" -eq 3 ]
	case "$out" in *"aqtg run: $tmp/out/small.h5: "*"No space left on device"*)
		ok "  the error names the results file and the reason" ;;
		*) not_ok "  the error: $out" ;; esac
	case "$out" in *"time = "*|*"file descriptor"*|*"HDF5-DIAG"*)
		not_ok "  HDF5's raw message is shown: $out" ;;
		*) ok "  without HDF5's raw message" ;; esac
	check "  the earlier results file is as it was" [ "$(cksum < "$tmp/out/small.h5")" = "$before" ]
	check "  no temporary file is left" [ -z "$(temporaries "$tmp/out")" ]

	mkdir -p "$tmp/m"
	full $after "$tmp/m/" merge "$tmp/m/small.h5" "$tmp/s/small.shard-1-of-2.h5" \
		"$tmp/s/small.shard-2-of-2.h5"
	check "merge, disk full after $after bytes: exit 3, not a crash ($rc)" [ "$rc" -eq 3 ]
	case "$out" in *"aqtg merge: $tmp/m/small.h5: "*"No space left on device"*)
		ok "  the error names the merged file and the reason" ;;
		*) not_ok "  the error: $out" ;; esac
	check "  nothing is left in the folder" [ -z "$(ls -A "$tmp/m")" ]
done

# The shim itself: with room enough, the same run writes its file.
full $((size * 4)) "$tmp/out/" run "$small" -o "$tmp/out" --force
check "run with room enough under the shim: exit 0" [ "$rc" -eq 0 ]

if [ "$(id -u)" = 0 ] && mkdir "$tmp/tmpfs" &&
	mount -t tmpfs -o size=$((size * 3 / 2)) tmpfs "$tmp/tmpfs" 2>/dev/null; then
	mnt=$tmp/tmpfs
	run_aqtg -q run "$small" -o "$mnt"
	check "tmpfs of 1.5 results files: the first run writes its file" [ "$rc" -eq 0 ]
	before=$(cksum < "$mnt/small.h5")
	run_aqtg -q run "$small" -o "$mnt" --force
	check "  the second fills the disk: exit 3 ($rc)" [ "$rc" -eq 3 ]
	case "$out" in *"No space left on device"*) ok "  and says so" ;;
		*) not_ok "  the error: $out" ;; esac
	check "  the first file is as it was" [ "$(cksum < "$mnt/small.h5")" = "$before" ]
	check "  no temporary file is left" [ -z "$(temporaries "$mnt")" ]
	umount "$mnt"
	mnt=

	# The text files that replace earlier ones, written through stdio,
	# which the shim cannot reach (an exported case here; a trim map,
	# aqtg tune's gains and aqtg import's files are written the same way,
	# util/publish.h): the earlier file stays as it was.
	"$AQTG" -q export "$tmp/out/small.h5" phugoid -o "$tmp/phugoid.csv"
	csize=$(wc -c < "$tmp/phugoid.csv")
	mount -t tmpfs -o size=$((csize * 3 / 2)) tmpfs "$tmp/tmpfs" && mnt=$tmp/tmpfs
	cp "$tmp/phugoid.csv" "$mnt/phugoid.csv"
	run_aqtg -q export "$tmp/out/small.h5" phugoid -o "$mnt/phugoid.csv" --force
	check "export to a tmpfs of 1.5 CSV files ($csize bytes): exit 3 ($rc)" [ "$rc" -eq 3 ]
	case "$out" in *"$mnt/phugoid.csv: "*"No space left on device"*)
		ok "  the error names the CSV file and the reason" ;;
		*) not_ok "  the error: $out" ;; esac
	check "  the earlier CSV file is as it was" cmp -s "$tmp/phugoid.csv" "$mnt/phugoid.csv"
	check "  no temporary file is left" [ -z "$(temporaries "$mnt")" ]
	umount "$mnt"
	mnt=

	# A trim map of 3 rows in a tmpfs of one page, then one of 81 rows,
	# which does not fit: written in place, the 3 rows were lost to a
	# part of the 81.
	mount -t tmpfs -o size=4096 tmpfs "$tmp/tmpfs" && mnt=$tmp/tmpfs
	"$AQTG" -q trim "$top_srcdir/aircraft/pa34" climb --sweep ias=90:110:10 -o "$mnt/map.csv" >/dev/null
	cp "$mnt/map.csv" "$tmp/map.csv"
	run_aqtg -q trim "$top_srcdir/aircraft/pa34" climb --sweep ias=70:150:1 -o "$mnt/map.csv"
	check "a trim map of 81 rows over one of 3 in a tmpfs of one page: exit 3 ($rc)" [ "$rc" -eq 3 ]
	check "  the map of 3 rows is as it was" cmp -s "$tmp/map.csv" "$mnt/map.csv"
	check "  no temporary file is left" [ -z "$(temporaries "$mnt")" ]
else
	skip "a full tmpfs" "needs root and mount"
fi
done_testing
