#!/bin/sh
# The posture classes ((3,0), (2,1), (1,2): delta_m + delta_s = 3) in
# wheelsim, on every model of models/ the runtime plans for (those not
# refused for their inputs; see wheelsim_models.sh):
# - feedforward reaches the goal on the exact model, and under a 20 %
#   heavier plant misses it with exit 3 and the reason on one line;
# - goals in eight directions and a turn in place are either reached or
#   refused, exit 2, on one line naming a steering singularity (only a
#   steered robot has one), and a refused run leaves --out as it was (the
#   plan is refused before anything is written);
# - without --init the run's steering starts where the plan's does.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"

heavy() {
    "$WS" --describe "$1" | awk '/^parameters/ { on = 1; next } /^[^ ]/ { on = 0 }
        on && ($1 == "m_c" || $1 == "I_c") && !/\[derived/ { printf "--plant-param %s=%.17g ", $1, 1.2 * $2 }'
}
served=0
for f in "$(dirname "$0")"/../models/*.toml; do
    m=$(basename "$f" .toml)
    "$WS" --describe "$m" >"$tmp/describe"
    class=$(sed -n 's/^model .*: Campion class (\([0-9]\),\([0-9]\)),.*/\1 \2/p' "$tmp/describe")
    # shellcheck disable=SC2086
    set -- $class
    [ $(($1 + $2)) -eq 3 ] || continue
    set +e
    "$WS" --model "$m" >/dev/null 2>"$tmp/err"
    got=$?
    set -e
    if [ "$got" -eq 2 ] && grep -q "no input reaches" "$tmp/err"; then
        continue
    fi
    served=$((served + 1))

    ws 0 --model "$m" --controller feedforward --to 1.5,-0.4,1.0
    # shellcheck disable=SC2046
    set -- $(pose_error "$tmp/out.csv" 1.5 -0.4 1.0)
    lt "$1" 1e-6 && lt "$2" 1e-6 || fail "$m feedforward, exact model: final error $1 m, $2 rad"
    ok "$m feedforward on the exact model: error $1 m, $2 rad"
    # A steered model's steering loop is --ksigma's: a 100 Hz hold refuses 300 /s.
    if grep -q "the rate of" "$tmp/describe"; then
        ws 2 --model "$m" --ksigma 300 --control-rate 100
        [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q "so --ksigma 300 /s needs more than 150 Hz" "$tmp/err" ||
            fail "$m --ksigma 300 --control-rate 100: $(cat "$tmp/err")"
    fi
    plant=$(heavy "$m")
    if [ "$(echo $plant | wc -w)" -eq 4 ]; then
        # Without posture feedback the heavier plant ends where its velocity
        # loop lets it: within --goal-tol (exit 0) or off it, exit 3 with
        # the feedforward's reason on one line, never a silent miss.
        set +e
        # shellcheck disable=SC2086
        "$WS" --model "$m" --controller feedforward --to 1.5,-0.4,1.0 $plant >"$tmp/out.csv" 2>"$tmp/err"
        got=$?
        set -e
        # shellcheck disable=SC2046
        set -- $(pose_error "$tmp/out.csv" 1.5 -0.4 1.0)
        if [ "$got" -eq 0 ]; then
            lt "$1" 1e-3 && lt "$2" 1e-3 || fail "$m feedforward under mismatch: exit 0 at $1 m, $2 rad"
        else
            [ "$got" -eq 3 ] && tail -n 1 "$tmp/err" |
                grep -q "^wheelsim: missed the goal by .*: feedforward has no pose feedback" ||
                fail "$m feedforward under mismatch: exit $got, $(tail -n 1 "$tmp/err")"
        fi
        ok "$m feedforward under +20 % mass and inertia: exit $got at $1 m, $2 rad"
    fi

    # Eight directions, 1 m away, turning by 0.5 rad, and a turn in place
    # (--path-gain only sizes the (2,0) planner's path).
    reached=0
    refused=0
    for k in 0 1 2 3 4 5 6 7 in-place; do
        if [ "$k" = in-place ]; then
            goal=0,0,1.2
        else
            goal=$(awk -v k="$k" 'BEGIN { a = k * atan2(1, 1); printf "%.6f,%.6f,0.5", cos(a), sin(a) }')
        fi
        echo "keep" >"$tmp/kept.csv"
        set +e
        "$WS" --model "$m" --to "$goal" --out "$tmp/kept.csv" 2>"$tmp/err"
        got=$?
        set -e
        if [ "$got" -eq 0 ]; then
            # shellcheck disable=SC2046
            set -- $(pose_error "$tmp/kept.csv" $(echo "$goal" | tr , ' '))
            lt "$1" 1e-6 && lt "$2" 1e-6 || fail "$m --to $goal: final error $1 m, $2 rad"
            reached=$((reached + 1))
        elif [ "$got" -eq 2 ]; then
            [ "$(wc -l <"$tmp/err")" -eq 1 ] &&
                grep -q "^wheelsim: --from 0,0,0 --to [-0-9.e,]*: the plan passes through a steering singularity at t = [0-9.e+-]* s: " "$tmp/err" ||
                fail "$m --to $goal: refusal is not the one-line singularity reason: $(cat "$tmp/err")"
            [ "$(cat "$tmp/kept.csv")" = "keep" ] || fail "$m --to $goal: the refused run touched --out"
            refused=$((refused + 1))
        else
            fail "$m --to $goal exited $got: $(cat "$tmp/err")"
        fi
    done
    # A robot without steering has no steering singularity.
    nsteer=$(grep -c "^  d[a-z_0-9]* *the rate of " "$tmp/describe" || true)
    [ "$nsteer" -gt 0 ] || [ "$refused" -eq 0 ] || fail "$m has no steering, but $refused plans were refused"
    ok "$m: of 8 directions and a turn in place $reached reached, $refused refused for a steering singularity on one line"

    # The steering of the run's first row is the plan's (no --init).
    if [ "$nsteer" -gt 0 ]; then
        ws 0 --model "$m" --to 1.5,-0.4,1.0 --controller feedforward
        for s in $(sed -n 's/^  d[a-z_0-9]* *the rate of \([a-z_0-9]*\)$/\1/p' "$tmp/describe"); do
            first=$(sed -n 2p "$tmp/out.csv" | cut -d, -f"$(col "$tmp/out.csv" "$s")")
            second=$(sed -n 3p "$tmp/out.csv" | cut -d, -f"$(col "$tmp/out.csv" "$s")")
            # At rest the steering rate is 0 and starts as t^3: one output row
            # (10 ms) later it has moved by far less than 1e-3 rad.
            d=$(awk -v a="$first" -v b="$second" 'BEGIN { d = a - b; print (d < 0 ? -d : d) }')
            lt "$d" 1e-3 || fail "$m: $s jumps by $d rad after the start: it did not start on the plan"
        done
        ok "$m: the run's steering starts on the plan's"
    fi
done
[ "$served" -gt 0 ] || fail "no model of models/ is served by the posture planner"
