#!/bin/sh
# One wheelsim serves every model in models/: --list-models names them, and
# each mobility-2 model reaches the paper scenario's goal under its own
# forward axis (diffdrive: body +x, so the same goal is an S-turn).
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"

ws 0 --list-models
cp "$tmp/out.csv" "$tmp/models"
for f in "$(dirname "$0")"/../models/*.toml; do
    m=$(basename "$f" .toml)
    grep -q "^$m	" "$tmp/models" || fail "--list-models lacks $m"
    ws 0 --model "$m"
    head -n 1 "$tmp/out.csv" | grep -q '^t,x,y,theta,' || fail "$m: header $(head -n 1 "$tmp/out.csv")"
    well_formed "$tmp/out.csv"
    # As for HILARE: exact feedforward, so only integration error remains.
    set -- $(pose_error "$tmp/out.csv" 1.5 -0.4 0)
    lt "$1" 1e-6 && lt "$2" 1e-6 || fail "$m: final error $1 m, $2 rad"
    ok "$m reaches the goal: error $1 m, $2 rad"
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
