#!/bin/sh
# The car-like class (1,1), on every model of that class in models/: the
# run starts with the plan's steering unless --init gives one, a plan whose
# curvature needs a steering at which the velocity row is singular is
# refused on one line, and a run that ends off --goal-tol exits 3 with its
# reason. (Reaching the goals, exactly and under mismatch, is
# wheelsim_models.sh's.)
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"

n=0
for f in "$(dirname "$0")"/../models/*.toml; do
    m=$(basename "$f" .toml)
    "$WS" --describe "$m" >"$tmp/describe" || fail "--describe $m failed"
    grep -q "Campion class (1,1)" "$tmp/describe" || continue
    n=$((n + 1))
    sigma=$(sed -n 's/^  [^ ]*  *the rate of \([^ ]*\)$/\1/p' "$tmp/describe")
    [ "$(echo "$sigma" | wc -w)" -eq 1 ] || fail "$m: --describe names no single steering coordinate: $sigma"

    # The paper's goal starts on a curve: the plan's initial steering is far
    # from straight ahead, and the run starts there, with no transient: the
    # steering moves no faster than the plan's smooth start allows.
    ws 0 --model "$m" --dt-out 0.001
    set -- $(awk -F, -v c="$(col "$tmp/out.csv" "$sigma")" 'NR == 2 { s0 = $c } NR == 3 { s1 = $c } END { d = s1 - s0; print (s0 < 0 ? -s0 : s0), (d < 0 ? -d : d) }' "$tmp/out.csv")
    lt 0.05 "$1" || fail "$m: the run starts with $sigma = $1 rad, not the plan's curve"
    lt "$2" 1e-4 || fail "$m: $sigma moves by $2 rad in the first millisecond: a steering transient"
    ok "$m starts at the plan's $sigma = $1 rad (moves $2 rad in 1 ms)"

    # --init is the user's: straight ahead stays straight ahead at t = 0.
    nx=$(sed -n 's/^state x = \[q; nu\] (--init, \([0-9]*\) values).*/\1/p' "$tmp/describe")
    zeros=$(repeat "$nx" 0)
    ws 0 --model "$m" --init "$zeros" --goal-tol 0.01,0.02
    s0=$(awk -F, -v c="$(col "$tmp/out.csv" "$sigma")" 'NR == 2 { print $c }' "$tmp/out.csv")
    [ "$s0" = 0 ] || fail "$m --init zeros: the run starts at $sigma = $s0"
    ok "$m --init: starts at $sigma = 0 and still reaches the goal within 1 cm, 0.02 rad"

    # --ksigma is the steering loop's gain. From straight ahead a loop of
    # 4 /s (a 0.25 s time constant) lets the steering error, and with it
    # the path's, grow for longer than the default 12.5 /s (80 ms) does:
    # the slow loop ends farther from the goal. (At 1 /s the error grows
    # until the steering reaches a singular E and the run stops.)
    ws 0 --model "$m" --init "$zeros" --goal-tol 1,1
    fast=$(sed -n 's/^  error to goal: *position \([^ ]*\) m.*/\1/p' "$tmp/err")
    ws 0 --model "$m" --init "$zeros" --goal-tol 1,1 --ksigma 4
    slow=$(sed -n 's/^  error to goal: *position \([^ ]*\) m.*/\1/p' "$tmp/err")
    lt "$fast" "$slow" || fail "$m --ksigma 4: ends $slow m off the goal, the default $fast m"
    ok "$m --ksigma 4 ends $slow m off the goal, the default $fast m"
    # A zero-order hold at 100 Hz holds the default loops but not a 300 /s steering loop.
    ws 2 --model "$m" --ksigma 300 --control-rate 100
    [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q "so --ksigma 300 /s needs more than 150 Hz" "$tmp/err" ||
        fail "$m --ksigma 300 --control-rate 100: $(cat "$tmp/err")"

    # Centimetres away and turned by 3 rad: tens of 1/m of curvature.
    ws 2 --model "$m" --to 0.1,0.1,3.0
    [ "$(wc -l <"$tmp/err")" -eq 1 ] &&
        grep -q "^wheelsim: --from .*: the planned path cannot be steered: at s = .* needs $sigma = .* where the velocity row .* is singular" "$tmp/err" ||
        fail "$m: sharp turn not refused on one line: $(cat "$tmp/err")"
    [ ! -s "$tmp/out.csv" ] || fail "$m: a refused plan wrote rows"
    ok "$m: $(cut -c1-160 "$tmp/err")..."

    # Feedforward on a heavier plant (the [platform] mass's parameter, when
    # it is one) drifts by tenths of a millimetre: off a 10 um goal, exit 3
    # with one line saying why.
    mass=$(awk '/^\[/ { on = ($0 == "[platform]"); next } on && $1 == "mass" { v = $0; sub(/^[^=]*= *"/, "", v); sub(/".*/, "", v); print v }' "$f")
    heavy=$(awk -v n="$mass" '/^  / && $1 == n { printf "%s=%.17g", n, 1.2 * $2 }' "$tmp/describe")
    [ -n "$heavy" ] || { echo "$me: $m's platform mass is not a parameter: no mismatch run"; continue; }
    ws 3 --model "$m" --controller feedforward --plant-param "$heavy" --goal-tol 1e-5,1e-5
    tail -n 1 "$tmp/err" | grep -q "^wheelsim: missed the goal by .*: feedforward has no pose feedback" ||
        fail "$m: feedforward miss: $(tail -n 1 "$tmp/err")"
    ok "$m: $(tail -n 1 "$tmp/err" | cut -c1-120)..."
done
[ "$n" -ge 1 ] || fail "no model of class (1,1) in models/"

# A frozen bicycle whose steering has no motor (its front wheel is driven
# instead, so it has as many inputs as velocities): refused on one line
# naming the coordinate; open loop still runs.
WSBIN=$WSALL
ws 2 --model bicycle_passive_steer
[ "$(wc -l <"$tmp/err")" -eq 1 ] &&
    grep -q "^wheelsim: --controller track: model bicycle_passive_steer's steering coordinate delta is passive (driven = false in bicycle_passive_steer.toml)" "$tmp/err" ||
    fail "passive steering not refused on one line: $(cat "$tmp/err")"
[ ! -s "$tmp/out.csv" ] || fail "the refused run wrote rows"
ok "$(cut -c1-150 "$tmp/err")..."
ws 0 --model bicycle_passive_steer --controller none --torque 0.05,0.05 --tf 0.5
ok "bicycle_passive_steer runs open loop"
