#!/bin/sh
# One wheelsim serves every model in models/: --list-models names them, and
# each model the planner supports reaches the paper scenario's goal under
# its own forward axis (diffdrive: body +x, so the same goal is an S-turn).
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"

ws 0 --list-models
cp "$tmp/out.csv" "$tmp/models"
for f in "$(dirname "$0")"/../models/*.toml; do
    m=$(basename "$f" .toml)
    grep -q "^$m	" "$tmp/models" || fail "--list-models lacks $m"
    # A model the planner cannot plan is still a valid model: it must be
    # refused in one line saying so, and simulate open loop.
    if "$WS" --model "$m" --out /dev/null 2>"$tmp/err"; then
        ws 0 --model "$m"
        head -n 1 "$tmp/out.csv" | grep -q '^t,x,y,theta,' || fail "$m: header $(head -n 1 "$tmp/out.csv")"
        well_formed "$tmp/out.csv"
        # As for HILARE: exact feedforward, so only integration error remains.
        set -- $(pose_error "$tmp/out.csv" 1.5 -0.4 0)
        lt "$1" 1e-6 && lt "$2" 1e-6 || fail "$m: final error $1 m, $2 rad"
        ok "$m reaches the goal: error $1 m, $2 rad"
    else
        grep -q "^wheelsim: --model $m: the planner cannot plan for this model: " "$tmp/err" &&
            [ "$(wc -l <"$tmp/err")" -eq 1 ] || fail "$m: $(cat "$tmp/err")"
        n=$("$WS" --describe "$m" | sed -n 's/^inputs tau (--torque, --torque-limit, \([0-9]*\) values).*/\1/p')
        ws 0 --model "$m" --controller none --torque "$(awk -v n="$n" 'BEGIN { for (i = 1; i <= n; i++) printf "%s0.1", (i > 1 ? "," : "") }')" --duration 1
        well_formed "$tmp/out.csv"
        ok "$m: the planner refuses it in one line; it simulates open loop"
    fi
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
