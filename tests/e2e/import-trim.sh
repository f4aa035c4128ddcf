#!/bin/sh
# SPDX-FileCopyrightText: 2026 The aqtg developers
# SPDX-License-Identifier: GPL-2.0-or-later
# The JSBSim c182 and c172x as aqtg import writes them, trimmed in level
# flight at 70, 90 and 110 KCAS, 4000 ft, ISA, at their files' default
# loading, against JSBSim's own trims (tests/data/jsbsim/trims.csv): alpha
# within 0.1 deg, elevator within 0.3 deg, throttle within 2 points, rpm
# within 1 %, thrust within 2 %.
. "$top_srcdir/tests/lib.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
data=$top_srcdir/tests/data/jsbsim
kinds=$top_srcdir/testplans/trim-kinds.yaml

if [ ! -f "$data/trims.csv" ]; then
	skip "trims of the imported c182 and c172x" "tests/data/jsbsim is absent"
	done_testing
	exit 0
fi

# num KEY: the number of "KEY": in the JSON of the trim (its first occurrence).
num() { grep -o "\"$1\": [-0-9.e+]*" "$tmp/trim.json" | head -n 1 | sed 's/.*: //'; }

# level_conditions DIR AIRCRAFT SOURCE [PROPELLER]: DIR/conditions.yaml
# with the condition level of JSBSim's trims: level, ISA, 4000 ft, flaps
# up, at the propeller lever PROPELLER when given.
level_conditions() {
	cat >"$1/conditions.yaml" <<EOF
kind: conditions
aircraft: $2
source: "$3"
conditions:
  level:
    trim: level
    altitude: 4000 ft
    ias: 90 kt
    flaps: UP
    gamma: 0 deg
EOF
	[ -z "${4:-}" ] || echo "    propeller: $4" >>"$1/conditions.yaml"
}

# versus LABEL REF A E T R F BA BE BT BR BF: the trim in $tmp/trim.json
# against the row REF of a JSBSim trims file, whose columns A, E, T, R, F
# hold alpha and elevator in deg, the throttle, the rpm and the thrust in
# lbf: the differences printed, each checked within its bound (alpha and
# elevator in deg, throttle in points, rpm and thrust relative).
versus() {
	echo "$2 $(num u) $(num w) $(num elevator) $(num throttle) $(num omega_1) $(num thrust_1)" |
		awk -F'[, ]' -v ca="$3" -v ce="$4" -v ct="$5" -v cr="$6" -v cf="$7" '{
			pi = 3.14159265358979
			alpha = atan2($(NF-4), $(NF-5)) * 180 / pi; elev = $(NF-3) * 180 / pi
			thr = $(NF-2); rpm = $(NF-1) * 30 / pi; thrust = $NF / 4.4482216152605
			printf "%.4f %.4f %.3f %.5f %.5f\n", alpha - $ca, elev - $ce, 100 * (thr - $ct),
				rpm / $cr - 1, thrust / $cf - 1 }' >"$tmp/d"
	read -r da de dt dr dT <"$tmp/d"
	echo "# $1: alpha $da deg, elevator $de deg, throttle $dt points, rpm $dr, thrust $dT (aqtg - JSBSim)"
	check "$1: alpha within $8 deg of JSBSim's ($da)" awk "BEGIN { exit !($da < $8 && $da > -$8) }"
	check "$1: elevator within $9 deg ($de)" awk "BEGIN { exit !($de < $9 && $de > -$9) }"
	check "$1: throttle within ${10} points ($dt)" awk "BEGIN { exit !($dt < ${10} && $dt > -${10}) }"
	check "$1: rpm within ${11} ($dr)" awk "BEGIN { exit !($dr < ${11} && $dr > -${11}) }"
	check "$1: thrust within ${12} ($dT)" awk "BEGIN { exit !($dT < ${12} && $dT > -${12}) }"
}

for a in c182 c172x; do
	"$AQTG" -q import jsbsim "$data/aircraft/$a/$a.xml" -o "$tmp/$a" --root "$data" 2>/dev/null
	# JSBSim's propeller lever (fcs/advance-cmd-norm) starts at 0, and its
	# trim leaves it there: the c182's governor then asks for minrpm, the
	# blades go to maxpitch and the rpm follows the power.
	level_conditions "$tmp/$a" "$a" "tests/data/jsbsim/trims.csv: JSBSim's full trim, level, ISA, 4000 ft, default loading, mixture full rich" 0
	for v in 70 90 110; do
		ref=$(grep "^$a,$v," "$data/trims.csv")
		"$AQTG" trim "$tmp/$a" level --kinds "$kinds" --set ias=${v}kt --json >"$tmp/trim.json" 2>"$tmp/trim.err" && rc=0 || rc=$?
		check "$a $v KCAS: trimmed" [ "$rc" -eq 0 ]
		[ "$rc" -eq 0 ] || { sed 's/^/# /' "$tmp/trim.err"; continue; }
		# trims.csv: aircraft,vc_kt,vtrue_kt,alt_ft,alpha_deg,theta_deg,elevator_deg,throttle,rpm,thrust_lbf,...
		versus "$a $v KCAS" "$ref" 5 7 8 9 10 0.1 0.3 2 0.01 0.02
	done
done

# The shipped C172P (aqtg import's output of JSBSim's c172p with its
# supplement) against JSBSim's own trims of the c172p (trims-c172p.csv, JSBSim
# as FlightGear 2020.3.16 ships it, latitude 0): at the file's loading within
# issue 14's bounds; with the weight scaled to the gravity JSBSim's default
# model gives there (WGS84's J2 at the equator, 4000 ft, less the centrifugal
# acceleration: 9.7765 m/s^2 against aqtg's standard 9.80665), alpha and
# elevator within 0.01 deg, throttle within 0.1 point, rpm and thrust 0.1 %.
g_jsb=$(jsbsim_gravity 4000)
mkdir -p "$tmp/c172p"
cp -R "$top_srcdir/aircraft/c172p/." "$tmp/c172p/"
level_conditions "$tmp/c172p" c172p "tests/data/jsbsim/trims-c172p.csv: JSBSim's full trim, level, ISA, 4000 ft, default loading, mixture full rich"
for v in 70 90 110; do
	ref=$(grep "^c172p,$v," "$data/trims-c172p.csv")
	w=$(echo "$ref" | cut -d, -f10)
	for wt in file jsbsim; do
		[ "$wt" = file ] && set_w=$w || set_w=$(awk -v w="$w" -v g="$g_jsb" 'BEGIN { printf "%.4f", w * g / 9.80665 }')
		"$AQTG" trim "$tmp/c172p" level --kinds "$kinds" --set ias=${v}kt --set weight=${set_w}lb --json \
			>"$tmp/trim.json" 2>"$tmp/trim.err" && rc=0 || rc=$?
		check "c172p $v KCAS ($wt gravity, $set_w lb): trimmed" [ "$rc" -eq 0 ]
		[ "$rc" -eq 0 ] || { sed 's/^/# /' "$tmp/trim.err"; continue; }
		# trims-c172p.csv: aircraft,vc_kt,vtrue_kt,alt_ft,alpha_deg,elevator_deg,throttle,rpm,thrust_lbf,...
		if [ "$wt" = file ]; then
			versus "c172p $v KCAS, $wt gravity" "$ref" 5 6 7 8 9 0.1 0.3 2 0.01 0.02
		else
			versus "c172p $v KCAS, $wt gravity" "$ref" 5 6 7 8 9 0.01 0.01 0.1 0.001 0.001
		fi
	done
done

# Where JSBSim's own trim fails (tests/data/jsbsim/README.md: c310 at 70, 90
# and 110 KCAS, pa28 at 70 and 110, J3Cub at 90 and 110, "udot/wdot doesn't
# appear to be trimmable"), each outcome of aqtg's trim with its numbers.
# With JSBSim's propeller lever (propeller: 0, the governor at its lowest
# rpm) aqtg fails where JSBSim fails but for the c310 at 110; with the lever
# forward (propeller: 1) the c310 trims at 90 and 110 and the pa28 at 70.
# A trim is physical when its residual is within the tolerance and every
# control inside its travel; a failed trim must say what is left, in
# numbers.  (aqtg-import(1), WHERE JSBSIM'S TRIM FAILS, says what each
# outcome means.)
# jcase AIRCRAFT KCAS PROPELLER EXPECT [WORDS]: EXPECT is trim or none;
# WORDS, for none, what the explanation must say ('-': nothing pinned, the
# explanation's last words are wrong there, see the man page).
jnum() { grep -o "\"$1\": [-0-9.e+]*" "$tmp/j.json" | head -n 1 | sed 's/.*: //'; }
jcase() {
	a=$1 v=$2 prop=$3 want=$4 words=${5:-}
	[ -d "$tmp/j-$a" ] ||
		"$AQTG" -q import jsbsim "$data/aircraft/$a/$a.xml" -o "$tmp/j-$a" --root "$data" 2>/dev/null
	level_conditions "$tmp/j-$a" "$a" "JSBSim's trim's conditions (tests/data/jsbsim/trims.csv): level, ISA, 4000 ft, default loading, mixture full rich" "$prop"
	"$AQTG" trim "$tmp/j-$a" level --kinds "$kinds" --set ias=${v}kt --json >"$tmp/j.json" 2>/dev/null && rc=0 || rc=$?
	conv=$(grep -o '"converged": [a-z]*' "$tmp/j.json" | sed 's/.*: //')
	res=$(jnum residual_max) tol=$(jnum tolerance) col=$(jnum column) whl=$(jnum wheel)
	ped=$(jnum pedal) thr=$(jnum throttle) om=$(jnum omega_1)
	alpha=$(sed -n '/"outputs"/,/}/p' "$tmp/j.json" | grep -o '"alpha": [-0-9.e+]*' | sed 's/.*: //')
	why=$(grep -o '"explanation": "[^"]*"' "$tmp/j.json" | sed 's/^"explanation": //')
	echo "$alpha $om $col $whl $ped $thr" | awk -v a="$a" -v v="$v" -v p="$prop" -v c="$conv" -v r="$res" '{
		printf "# %s %s KCAS, propeller %s: converged %s, residual %s, alpha %.2f deg, rpm %.0f, column %.3f, wheel %.3f, pedal %.3f, throttle %.3f\n",
			a, v, p, c, r, $1 * 57.29577951, $2 * 9.549296586, $3, $4, $5, $6 }'
	[ -z "$why" ] || echo "#   why: $why"
	if [ "$want" = trim ]; then
		check "$a $v KCAS, propeller $prop: trims (rc $rc)" sh -c "[ $rc -eq 0 ] && [ '$conv' = true ]"
		check "$a $v KCAS, propeller $prop: residual $res within $tol" awk "BEGIN { exit !($res <= $tol) }"
		check "$a $v KCAS, propeller $prop: column, wheel, pedal inside their travel ($col, $whl, $ped)" \
			awk "BEGIN { exit !($col >= -1 && $col <= 1 && $whl >= -1 && $whl <= 1 && $ped >= -1 && $ped <= 1) }"
		check "$a $v KCAS, propeller $prop: throttle inside its travel ($thr)" awk "BEGIN { exit !($thr >= 0 && $thr <= 1) }"
	else
		check "$a $v KCAS, propeller $prop: no trim, exit 1 ($rc)" sh -c "[ $rc -eq 1 ] && [ '$conv' = false ]"
		check "$a $v KCAS, propeller $prop: the failure says what is left, in numbers" \
			sh -c "echo '$why' | grep -q '_dot = [-0-9.e+]* [a-zA-Z/^0-9]* left'"
		[ "$words" = - ] || check "$a $v KCAS, propeller $prop: '$words'" sh -c "echo '$why' | grep -qF '$words'"
		pct=$(echo "$why" | sed -n 's/.*left the throttle at \([0-9]*\) %.*/\1/p')
		[ -z "$pct" ] || check "$a $v KCAS, propeller $prop: the throttle it names ($pct %) is the trim's ($thr)" \
			awk "BEGIN { exit !($pct == sprintf(\"%.0f\", 100 * $thr) + 0) }"
	fi
}
# The c310 at 70 KCAS needs C_L = W / (qbar S) = 19350 N / (794 Pa x 16.26 m^2)
# = 1.50; its wing gives at most 1.29 (alpha 14 deg, CLwbh's peak): a
# stall, whatever the lever.
jcase c310 70 0 none "the wing cannot give the lift needed at 70 KIAS, flaps UP (alpha 14.0 deg, C_L 1.29)"
jcase c310 70 1 none "the wing cannot give the lift needed at 70 KIAS, flaps UP (alpha 14.0 deg, C_L 1.29)"
# At 90 with the lever at 0 the search ends at an engine nearly stopped;
# with the lever forward (2700 rpm) it trims.
jcase c310 90 0 none -
jcase c310 90 1 trim
jcase c310 110 0 trim
jcase c310 110 1 trim
# The pa28 with the governor at its lowest rpm runs out of power on both
# sides of its power curve: full throttle at 75 and 100 KCAS, trims at 80
# and 90 (throttle 0.95 and 0.96); at 70 the axial force is what is left
# (u_dot -0.11 m/s^2, the largest residual, with the throttle at its stop
# to 0.2 %), not the wing at alpha 4.4 deg and C_L 0.74, far below its
# stall, which the explanation once blamed.
jcase pa28 70 0 none "the thrust falls short of the drag at 70 KIAS"
jcase pa28 80 0 trim
jcase pa28 90 0 trim
jcase pa28 110 0 none "throttle_1 at 100 % (its upper limit)"
jcase pa28 70 1 trim
jcase pa28 110 1 none "the engines cannot overcome the drag at 110 KIAS"
# The J3Cub's fixed-pitch propeller (the lever does nothing): at 85 KCAS it
# needs throttle 0.96, so 90 and 110 are past its top speed in level flight:
# the thrust is what is left (u_dot the largest residual), not the wing at
# alpha -4 to -5 deg and C_L 0.14 to 0.20, which the explanation once blamed.
jcase J3Cub 85 0 trim
jcase J3Cub 90 0 none "the thrust falls short of the drag at 90 KIAS"
jcase J3Cub 110 0 none "the thrust falls short of the drag at 110 KIAS"

done_testing
