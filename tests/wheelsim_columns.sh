#!/bin/sh
# The CSV's header names each column once, for every model linked into
# wheelsim (so it follows the model files): a tool that finds columns by
# name, like scripts/plot or --inputs, must not be able to pick the wrong
# one. Every state and input of --describe is a column, and every row has as
# many fields as the header.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"

for model in $("$WS" --list-models | cut -f1); do
    "$WS" --describe "$model" >"$tmp/desc"
    ntau=$(ninputs "$model")
    [ -n "$ntau" ] || fail "$model: --describe gives no input count"
    torque=$(repeat "$ntau" 0.1)
    ws 0 --model "$model" --controller none --torque "$torque" --duration 0.2 --dt-out 0.1
    dup=$(head -n 1 "$tmp/out.csv" | tr ',' '\n' | sort | uniq -d | tr '\n' ' ')
    [ -z "$dup" ] || fail "$model: the CSV header repeats $dup"
    for name in $(sed -n 's/^state x = \[q; nu\] ([^)]*): *//p; s/^inputs tau ([^)]*): *//p' "$tmp/desc"); do
        col "$tmp/out.csv" "$name" >/dev/null
    done
    awk -F, 'NR == 1 { n = NF } NF != n { exit 1 }' "$tmp/out.csv" ||
        fail "$model: a row's field count differs from the header's"
    ok "$model: $(head -n 1 "$tmp/out.csv" | tr ',' '\n' | wc -l) columns, each named once"
done
