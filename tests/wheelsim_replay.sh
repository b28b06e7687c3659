#!/bin/sh
# --inputs replays a logged input history open loop. A closed-loop run
# sampled at 100 Hz, replayed with --hold from its own CSV, applies the same
# torques bit for bit and ends where it ended; a two-row file interpolates
# linearly; every malformed file is refused on one line naming the line.
# Input names come from the model (--describe), never from this file.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"
paper_model

"$WSALL" --describe "$PAPER" >"$tmp/describe"
set -- $(sed -n 's/^inputs tau ([^)]*): //p' "$tmp/describe")
[ "$#" -eq 2 ] || fail "test set-up: expected two inputs, --describe says: $*"
t1=$1 t2=$2

ws 0 --control-rate 100
cp "$tmp/out.csv" "$tmp/log.csv"
closed=$(sed -n 's/^  rhs evaluations: *//p' "$tmp/err")
ws 0 --inputs "$tmp/log.csv" --hold
held=$(sed -n 's/^  rhs evaluations: *//p' "$tmp/err")
# Rows at the same k * 0.01 s hold the logged row's torque exactly.
c1=$(col "$tmp/out.csv" "$t1") c2=$(col "$tmp/out.csv" "$t2")
paste -d, "$tmp/log.csv" "$tmp/out.csv" | awk -F, -v n="$(head -1 "$tmp/log.csv" | tr , '\n' | wc -l)" \
    -v a="$c1" -v b="$c2" 'NR > 1 && ($a != $(n + a) || $b != $(n + b)) { bad++ } END { exit bad > 0 }' ||
    fail "--hold replay: the torques differ from the log's"
# The closed loop landed and restarted at every sample, holding it; the
# replay lands and restarts at every row, the same instants, and holds the
# row's torque, which the CSV carries bit for bit. Both integrate the same
# input over the same steps, so they count the same rhs evaluations and end
# on the same state. (A replay that looked its torque up at each stage's
# time would meet the next row's value at the last stage of every step,
# take it for a jump inside the step, and shrink the steps around it.)
[ "$held" = "$closed" ] || fail "--hold replay: $held rhs evaluations, the closed loop $closed"
set -- $(tail -1 "$tmp/log.csv" | awk -F, -v x="$(col "$tmp/log.csv" x)" -v y="$(col "$tmp/log.csv" y)" \
    -v t="$(col "$tmp/log.csv" theta)" '{ print $x, $y, $t }')
set -- $(pose_error "$tmp/out.csv" "$1" "$2" "$3")
[ "$1" = 0.000e+00 ] && [ "$2" = 0.000e+00 ] || fail "--hold replay ends $1 m, $2 rad from the closed-loop run"
ok "100 Hz closed loop replayed with --hold: same torques, same $held rhs evaluations, the same end pose"

# Linear interpolation, columns in another order, an extra column ignored;
# --duration defaults to the last time.
printf 'note,%s,t,%s\n7,4,0,2\n8,0,1,0\n' "$t2" "$t1" >"$tmp/ramp.csv"
ws 0 --inputs "$tmp/ramp.csv" --dt-out 0.25
[ "$(last "$tmp/out.csv" t)" = 1 ] || fail "--inputs: the run ends at $(last "$tmp/out.csv" t), not the last t 1"
row=$(awk -F, -v a="$(col "$tmp/out.csv" "$t1")" -v b="$(col "$tmp/out.csv" "$t2")" '$1 == 0.25 { print $a, $b }' "$tmp/out.csv")
set -- $row
# 2 - 0.25 * 2 and 4 - 0.25 * 4, exact in binary.
[ "$1" = 1.5 ] && [ "$2" = 3 ] || fail "linear replay at t = 0.25: $t1 $1, $t2 $2 (expected 1.5, 3)"
ws 0 --inputs "$tmp/ramp.csv" --dt-out 0.25 --hold
set -- $(awk -F, -v a="$(col "$tmp/out.csv" "$t1")" '$1 == 0.75 { print $a }' "$tmp/out.csv")
[ "$1" = 2 ] || fail "--hold replay at t = 0.75: $t1 $1 (expected 2, the first row's)"
ok "linear and held interpolation, any column order, --duration from the file"

# Malformed files: exit 2 and one line naming the file and the line.
bad() {
    printf '%b' "$2" >"$tmp/bad.csv"
    ws 2 --inputs "$tmp/bad.csv"
    [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q "^wheelsim: --inputs $tmp/bad.csv: $1" "$tmp/err" ||
        fail "bad file ($1): $(cat "$tmp/err")"
}
bad "line 1: no column '$t2'" "t,$t1\n0,1\n"
bad "line 1: column 't' appears twice" "t,t,$t1,$t2\n0,0,1,1\n"
bad "line 3: column '$t1': 'x' is not a finite number" "t,$t1,$t2\n0,1,1\n1,x,1\n"
bad "line 2: column 't': 'nan' is not a finite number" "t,$t1,$t2\nnan,1,1\n"
bad "line 4: t = 0.5 does not increase" "t,$t1,$t2\n0,1,1\n0.5,1,1\n0.5,1,1\n"
bad "line 2: 2 fields, the header has 3" "t,$t1,$t2\n0,1\n"
bad "line 2: more than 3 fields" "t,$t1,$t2\n0,1,1,1\n"
bad "line 2: the first time is 1" "t,$t1,$t2\n1,1,1\n"
bad "line 3: empty line" "t,$t1,$t2\n0,1,1\n\n1,1,1\n"
bad "line 1: no rows after the header" "t,$t1,$t2\n"
bad "the file is empty" ""
ws 2 --inputs "$tmp/none.csv"
grep -q "^wheelsim: --inputs $tmp/none.csv: cannot open" "$tmp/err" || fail "missing file: $(cat "$tmp/err")"
ws 2 --inputs "$tmp/ramp.csv" --controller track
grep -q "^wheelsim: --inputs .*: a replay is open loop" "$tmp/err" || fail "--inputs --controller: $(cat "$tmp/err")"
ws 2 --inputs "$tmp/ramp.csv" --torque 1,1
grep -q "^wheelsim: --torque 1,1: --inputs .* already gives the torques" "$tmp/err" || fail "--inputs --torque: $(cat "$tmp/err")"
ws 2 --hold
grep -q "^wheelsim: --hold: only used with --inputs" "$tmp/err" || fail "--hold alone: $(cat "$tmp/err")"
ok "malformed histories and conflicting options refused on one line"
