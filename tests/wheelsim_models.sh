#!/bin/sh
# One wheelsim serves every model in models/: --list-models names them, and
# each model the runtime plans for reaches the paper scenario's goal and one
# that turns by 1 rad, exactly and with a 20 % heavier plant: classes (2,0)
# and (1,1) (its steering from the path's curvature) under their own forward
# axis (diffdrive: body +x, so the same goal is an S-turn), and the classes
# with delta_m + delta_s = 3 ((3,0), (2,1), (1,2)), which turn while they
# translate. A posture-class model whose inputs do not reach every velocity
# (fewer inputs than velocities, or a rank-deficient E, which test_posture
# checks against the SVD) is refused on one line naming the velocity; a model
# of a class no planner serves is refused on one line naming its class. Every
# model runs open loop under small constant torques, and the work of those
# torques balances its kinetic energy.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"

ws 0 --list-models
cp "$tmp/out.csv" "$tmp/models"
# Mass and inertia 20 % heavier in the plant than in the controller, from
# the model's own defaults: the parameters that the model file's [platform]
# mass and inertia name (when each is a bare parameter name).
heavy() {
    names=$(awk '/^\[/ { on = ($0 == "[platform]"); next }
        on && ($1 == "mass" || $1 == "inertia") { v = $0; sub(/^[^=]*= *"/, "", v); sub(/".*/, "", v); print v }' "$2")
    "$WS" --describe "$1" | awk -v names=" $(echo $names) " '/^parameters/ { on = 1; next } /^[^ ]/ { on = 0 }
        on && index(names, " " $1 " ") && !/\[derived/ { printf "--plant-param %s=%.17g ", $1, 1.2 * $2 }'
}
for f in "$(dirname "$0")"/../models/*.toml; do
    m=$(basename "$f" .toml)
    grep -q "^$m	" "$tmp/models" || fail "--list-models lacks $m"
    "$WS" --describe "$m" >"$tmp/describe" || fail "--describe $m failed"
    n=$(sed -n 's/^inputs tau (--torque, --torque-limit, \([0-9]*\) values).*/\1/p' "$tmp/describe")
    nnu=$(sed -n 's/^model .*: Campion class (\([0-9]\),\([0-9]\)), \([0-9]*\) velocities in nu,.*/\3/p' "$tmp/describe")
    class=$(sed -n 's/^model .*: Campion class (\([0-9]\),\([0-9]\)),.*/\1 \2/p' "$tmp/describe")
    [ -n "$n" ] && [ -n "$nnu" ] && [ -n "$class" ] || fail "$m: --describe lacks the inputs, velocities or class"
    # shellcheck disable=SC2086
    set -- $class
    planned=0   # 1: a planner serves it; 2: refused for its inputs
    if [ "$1$2" = 20 ] || [ "$1$2" = 11 ]; then
        planned=1
    elif [ $(($1 + $2)) -eq 3 ]; then
        set +e
        "$WS" --model "$m" >/dev/null 2>"$tmp/err"
        got=$?
        set -e
        if [ "$got" -eq 2 ] && grep -q "^wheelsim: --model $m: Campion class ([0-9],[0-9]): the controller needs every velocity driven, but no input reaches the \(velocity\|steering coordinate\) [a-z_0-9]* " "$tmp/err"; then
            [ "$(wc -l <"$tmp/err")" -eq 1 ] || fail "$m: under-actuation refusal is not one line: $(cat "$tmp/err")"
            ok "$m: $n inputs on $nnu velocities do not reach every velocity, refused on one line"
            planned=2
        else
            [ "$n" -ge "$nnu" ] || fail "$m: $n inputs on $nnu velocities, but not refused: $(cat "$tmp/err")"
            planned=1
        fi
    fi
    if [ "$planned" -eq 2 ]; then
        :   # refused for its inputs, above
    elif [ "$planned" -eq 0 ]; then
        # No planner for this class yet: one line, exit 2, naming the class.
        ws 2 --model "$m"
        [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q "^wheelsim: --model $m: Campion class ([0-9],[0-9]): the planner cannot plan" "$tmp/err" ||
            fail "$m: refusal is not one line naming the class: $(cat "$tmp/err")"
        ok "$m: its class has no planner yet, refused on one line"
    else
        for goal in 1.5,-0.4,0 1.5,-0.4,1.0; do
            ws 0 --model "$m" --to "$goal"
            head -n 1 "$tmp/out.csv" | grep -q '^t,x,y,theta,' || fail "$m: header $(head -n 1 "$tmp/out.csv")"
            well_formed "$tmp/out.csv"
            # As for HILARE: the exact model, so only integration error remains.
            # shellcheck disable=SC2046
            set -- $(pose_error "$tmp/out.csv" $(echo "$goal" | tr , ' '))
            lt "$1" 1e-6 && lt "$2" 1e-6 || fail "$m --to $goal: final error $1 m, $2 rad"
            ok "$m reaches $goal: error $1 m, $2 rad"
            plant=$(heavy "$m" "$f")
            if [ "$(echo $plant | wc -w)" -ne 4 ]; then
                echo "wheelsim_models: $m's platform mass and inertia are not two parameters: no mismatch run"
                continue
            fi
            # shellcheck disable=SC2086
            ws 0 --model "$m" --to "$goal" $plant --goal-tol 0.01,0.02
            # shellcheck disable=SC2046
            set -- $(pose_error "$tmp/out.csv" $(echo "$goal" | tr , ' '))
            lt "$1" 0.01 && lt "$2" 0.02 || fail "$m --to $goal, +20 % mass and inertia: final error $1 m, $2 rad"
            ok "$m reaches $goal with +20 % mass and inertia: error $1 m, $2 rad"
        done
    fi
    # Open loop: small torques for a short time keep every model away from
    # its singular configurations (a steering angle of pi/2 for a car).
    ws 0 --model "$m" --controller none --torque "$(repeat "$n" 0.05)" --tf 0.5
    # Without a plan the *_ref columns are NaN by design; all others must be finite.
    awk -F, -v OFS=, 'NR == 1 { for (i = 1; i <= NF; i++) keep[i] = $i !~ /_ref$/ }
        { s = ""; for (i = 1; i <= NF; i++) if (keep[i]) s = s (s == "" ? "" : ",") $i; print s }' \
        "$tmp/out.csv" >"$tmp/open.csv"
    well_formed "$tmp/open.csv"
    [ "$(rows "$tmp/out.csv")" -gt 10 ] || fail "$m: open loop wrote $(rows "$tmp/out.csv") rows"
    # |T - T(0) - W| relative to the peak T: integration error only (rtol 1e-10).
    rel=$(sed -n 's/.*energy balance:.* J, \([^ ]*\) of the peak T.*/\1/p' "$tmp/err")
    [ -n "$rel" ] || fail "$m: no energy balance in the summary"
    lt "$rel" 1e-8 || fail "$m: open-loop energy balance off by $rel of the peak T"
    ok "$m open loop: energy balance $rel of the peak T"
done
[ "$(wc -l <"$tmp/models")" -eq "$(ls "$(dirname "$0")"/../models/*.toml | wc -l)" ] ||
    fail "--list-models lists models that are not in models/"

# --help documents every option and exits 0.
ws 0 --help
for o in --model --controller --torque --param --plant-param --from --to --init --tf \
         --duration --path-gain --stepper --rtol --atol --dt-out --exact-output --control-rate --max-steps --out \
         --goal-tol; do
    grep -q -- "$o " "$tmp/out.csv" || fail "--help does not document $o"
done
ok "--help documents every option"
