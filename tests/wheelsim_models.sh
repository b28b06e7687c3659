#!/bin/sh
# One wheelsim serves every model in models/: --list-models names them with
# their Campion class. Each class (2,0) model reaches the paper scenario's
# goal under its own forward axis (diffdrive: body +x, so the same goal is an
# S-turn); a model of any other class is refused planning with exit 2 and one
# line naming its class. Every model runs open loop under constant torques,
# and the work of those torques balances its kinetic energy.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"

ws 0 --list-models
cp "$tmp/out.csv" "$tmp/models"
for f in "$(dirname "$0")"/../models/*.toml; do
    m=$(basename "$f" .toml)
    grep -q "^$m	" "$tmp/models" || fail "--list-models lacks $m"
    line=$(grep "^$m	" "$tmp/models")
    class=$(echo "$line" | sed -n 's/.*class (\([0-9]\),\([0-9]\)).*/\1,\2/p')
    ntau=$(echo "$line" | sed -n 's/.*ntau \([0-9]*\).*/\1/p')
    [ -n "$class" ] && [ -n "$ntau" ] || fail "$m: --list-models line lacks the class or ntau: $line"
    if [ "$class" = "2,0" ]; then
        ws 0 --model "$m"
        head -n 1 "$tmp/out.csv" | grep -q '^t,x,y,theta,' || fail "$m: header $(head -n 1 "$tmp/out.csv")"
        well_formed "$tmp/out.csv"
        # As for HILARE: exact feedforward, so only integration error remains.
        set -- $(pose_error "$tmp/out.csv" 1.5 -0.4 0)
        lt "$1" 1e-6 && lt "$2" 1e-6 || fail "$m: final error $1 m, $2 rad"
        ok "$m reaches the goal: error $1 m, $2 rad"
    else
        ws 2 --model "$m"
        [ "$(wc -l <"$tmp/err")" -eq 1 ] || fail "$m: refusal is not one line: $(cat "$tmp/err")"
        grep -q "class ($class)" "$tmp/err" || fail "$m: refusal does not name class ($class): $(cat "$tmp/err")"
        ok "$m, class ($class): planning refused in one line"
    fi
    # Open loop: small torques for a short time keep every model away from
    # its singular configurations (a steering angle of pi/2 for a car).
    torque=$(yes 0.05 | head -n "$ntau" | paste -sd, -)
    ws 0 --model "$m" --controller none --torque "$torque" --tf 0.5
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
         --duration --path-gain --stepper --rtol --atol --dt-out --control-rate --max-steps --out; do
    grep -q -- "$o " "$tmp/out.csv" || fail "--help does not document $o"
done
ok "--help documents every option"
