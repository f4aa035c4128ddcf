#!/bin/sh
# SPDX-FileCopyrightText: 2026 The aqtg developers
# SPDX-License-Identifier: GPL-2.0-or-later
# The figures of the speed-and-scale table (README, "Speed"), each with its
# target: the whole process of aqtg run on the default plan (CPU and peak
# memory, best of REPEATS), -j 2 against -j 1 on a plan of N cases (the
# default plan repeated over weights and CGs, bench/gen-plan), aqtg merge of
# the default plan's 4 shards, the results file of an 1100-case plan flown
# 10 s a case at 2 Hz against its samples' own size, and a sweep of the 2c(9)
# phugoid over weight and CG (testplans/sweep-phugoid.yaml).  The model's
# own figures are bench/bench_model's and bench/bench_run.sh's.
#   bench/bench_table.sh [N] [REPEATS]     (make bench: 2000 cases, 3 runs)
# BENCH_BASE=PATH (an aqtg built from another commit) prints its figures
# beside and the ratios of the two.
top=${top_srcdir:-$(cd "$(dirname "$0")/.." && pwd)}
aqtg=${AQTG:-$top/aqtg}
n=${1:-2000}
repeats=${2:-3}
py=/usr/bin/python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
plan=$top/testplans/ftd-level5.yaml

# best CMD...: "wall cpu maxrss_kib" of the best (least CPU) of $repeats runs;
# exit status 0 or 1 (a verdict) accepted.
best() {
	b=
	for i in $(seq 1 "$repeats"); do
		rc=0
		/usr/bin/time -f '%e %U %S %M' -o "$tmp/time" "$@" > "$tmp/out" 2>&1 || rc=$?
		if [ "$rc" -gt 1 ]; then echo "bench_table: $* failed ($rc):" >&2; tail -5 "$tmp/out" >&2; exit 1; fi
		l=$(tail -1 "$tmp/time" | awk '{ printf "%.3f %.3f %d", $1, $2 + $3, $4 }')
		if [ -z "$b" ] || awk -v a="$l" -v b="$b" 'BEGIN { split(a, x, " "); split(b, y, " "); exit !(x[2] < y[2]) }'; then
			b=$l
		fi
	done
	echo "$b"
}

# figures AQTG: one line of "name=value" pairs.
figures() {
	a=$1
	d=$tmp/$(basename "$a")-$$
	mkdir -p "$d"
	r=$(best "$a" -q run "$plan" -o "$d/base" -j 1 --force)
	cpu=$(echo "$r" | cut -d' ' -f2); mem=$(echo "$r" | cut -d' ' -f3)
	for k in 1 2 3 4; do
		"$a" -q run "$plan" --shard "$k/4" -o "$d/shards" -j 1 > /dev/null 2>&1
		[ $? -le 1 ] || { echo "bench_table: shard $k/4 failed" >&2; exit 1; }
	done
	m=$(best "$a" -q merge "$d/merged.h5" "$d"/shards/*.h5 --force)
	merge=$(echo "$m" | cut -d' ' -f1)
	# Each from the same state of the page cache: the 3 GB that -j 1 wrote,
	# left beside, cost the -j 2 run's writer the kernel's time to make
	# room (this machine, after -j 1's 16.5 s: -j 2 17.9 s with 9.7 s in
	# the kernel, 14.1 s with 3.7 s once the file is removed).
	sync
	j1=$(repeats=1 best "$a" -q run "$tmp/big.yaml" -o "$d/j1" -j 1 --force | cut -d' ' -f1)
	rm -rf "$d/j1"
	sync
	j2=$(repeats=1 best "$a" -q run "$tmp/big.yaml" -o "$d/j2" -j 2 --force | cut -d' ' -f1)
	rm -rf "$d/j2"
	"$a" -q run "$tmp/small.yaml" -o "$d/small" -j 2 --force > /dev/null 2>&1
	size=$(wc -c < "$d/small/$sname.h5")
	samples=$("$py" - "$d/small/$sname.h5" <<'P'
import sys, h5py
n = 0
with h5py.File(sys.argv[1], "r") as f:
    for g in f.values():
        if isinstance(g, h5py.Group) and "time" in g:
            k = len(g["time"])
            n += sum(k for d in g.values() if isinstance(d, h5py.Dataset) and d.shape == (k,)
                     and (d.name.endswith("/time") or len(d.dims[0])))
print(8 * n)
P
)
	rm -rf "$d/small"
	sweep=
	if [ -f "$top/testplans/sweep-phugoid.yaml" ] && "$a" -q check "$top/testplans/sweep-phugoid.yaml" > /dev/null 2>&1; then
		sweep=$(repeats=1 best "$a" -q run "$top/testplans/sweep-phugoid.yaml" -o "$d/sweep" -j 2 --force | cut -d' ' -f1)
		rm -rf "$d/sweep"
	fi
	echo "cpu=$cpu mem=$mem merge=$merge j1=$j1 j2=$j2 size=$size samples=$samples sweep=$sweep"
}

"$top/bench/gen-plan" "$plan" "$n" "$tmp/big.yaml" --aqtg="$aqtg" || exit 1
"$top/bench/gen-plan" "$plan" 1100 "$tmp/small.yaml" --aqtg="$aqtg" --rate=2 --duration=10 || exit 1
sname=$(sed -n 's/^name: *//p' "$tmp/small.yaml")
now=$(figures "$aqtg") || exit 1
base=
[ -n "$BENCH_BASE" ] && { base=$(figures "$BENCH_BASE") || exit 1; }
echo "nproc: $(nproc); $n cases for -j; figures: best of $repeats runs (-j and the sweep: one run)"
awk -v now="$now" -v base="$base" -v n="$n" 'function get(s, k,   a, i, kv) {
		split(s, a, " ")
		for (i in a) { split(a[i], kv, "="); if (kv[1] == k) return kv[2] }
		return ""
	}
	function row(name, v, b, target, unit, ok) {
		printf "%-44s %10s", name, v unit
		if (base != "") printf " %10s", b unit
		printf "   target %-10s %s\n", target, ok ? "met" : "MISSED"
	}
	BEGIN {
		printf "%-44s %10s", "figure", "now"
		if (base != "") printf " %10s", "base"
		printf "\n"
		c = get(now, "cpu"); row("aqtg run, default plan, CPU [s]", c, get(base, "cpu"), "<= 0.15 s", "", c <= 0.15)
		m = get(now, "mem") / 1024; bm = get(base, "mem") / 1024
		row("the same, peak memory [MiB]", sprintf("%.1f", m), sprintf("%.1f", bm), "<= 30 MiB", "", m <= 30)
		j1 = get(now, "j1"); j2 = get(now, "j2"); s = j2 > 0 ? j1 / j2 : 0
		bs = get(base, "j2") > 0 ? get(base, "j1") / get(base, "j2") : 0
		row("-j 2 against -j 1, " n " cases [x]", sprintf("%.2f", s), sprintf("%.2f", bs), ">= 1.7 x", "", s >= 1.7)
		printf "%-44s %10s", "  (-j 1, -j 2 wall [s])", j1 "," j2
		if (base != "") printf " %10s", get(base, "j1") "," get(base, "j2")
		printf "\n"
		mg = get(now, "merge"); row("aqtg merge, 4 shards of the default plan [s]", mg, get(base, "merge"), "<= 0.2 s", "", mg <= 0.2)
		x = get(now, "size") / get(now, "samples"); bx = base != "" ? get(base, "size") / get(base, "samples") : 0
		row("results, 1100 cases 10 s at 2 Hz [x samples]", sprintf("%.2f", x), sprintf("%.2f", bx), "<= 3 x", "", x <= 3)
		printf "%-44s %10s", "  (file, samples [KB a case])", sprintf("%.0f,%.0f", get(now, "size") / 1100e3, get(now, "samples") / 1100e3)
		if (base != "") printf " %10s", sprintf("%.0f,%.0f", get(base, "size") / 1100e3, get(base, "samples") / 1100e3)
		printf "\n"
		sw = get(now, "sweep")
		if (sw != "") row("sweep of 10,000 2c(9) phugoids, -j 2 [s]", sw, get(base, "sweep"), "<= 60 s", "", sw <= 60)
		else printf "%-44s %10s   target <= 60 s    MISSED\n", "sweep of 10,000 2c(9) phugoids, -j 2 [s]", "no plan"
		if (base != "") {
			printf "ratios base/now: CPU %.2f, memory %.2f, merge %.2f, file size %.2f\n",
				get(base, "cpu") / c, bm / m, get(base, "merge") / mg, get(base, "size") / get(now, "size")
		}
	}'
