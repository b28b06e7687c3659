#!/bin/sh
# wheelsim's model-dependent input checks and reports: --describe, --param
# validated against the bounds wheelgen checked (each refusal exit 2, one
# line, naming the parameter), -h, --out -, peaks over every accepted step,
# --torque-limit with its saturation time. Parameter names and values come from the model under test (the
# frozen paper model), never from this file.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"
paper_model

# --describe lists every parameter with default, unit and doc, the state,
# the inputs and the class.
"$WSALL" --describe "$PAPER" >"$tmp/describe" || fail "--describe $PAPER failed"
awk '/^parameters/ { on = 1; next } /^[^ ]/ { on = 0 } on { print $1, $2 }' "$tmp/describe" >"$tmp/params"
[ "$(wc -l <"$tmp/params")" -ge 1 ] || fail "--describe lists no parameters"
grep -q "^state x = \[q; nu\] (--init, [0-9]* values): x y theta" "$tmp/describe" || fail "--describe: no state line"
grep -q "^inputs tau" "$tmp/describe" && grep -q "Campion class (2,0)" "$tmp/describe" || fail "--describe: inputs or class missing"
ok "--describe: $(wc -l <"$tmp/params") parameters, state, inputs and class"

# refused STATUS TEXT ARGS...: exit STATUS, one line, containing TEXT.
refused() {
    text=$1
    shift
    ws 2 "$@"
    [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q -- "$text" "$tmp/err" || fail "$*: $(cat "$tmp/err")"
}
mass=$(awk '$1 ~ /^m_/ { print $1; exit }' "$tmp/params")
refused "--param $mass=-5: .* must be positive\|--param $mass=-5: .* must not be negative" --param "$mass=-5"
refused "--plant-param $mass=-5:" --plant-param "$mass=-5"
refused "--param r=0: wheel .* radius (r) must be positive, is 0" --param r=0
refused "has no parameter 'nosuch' (it has: $(awk '{ printf "%s%s", sep, $1; sep = " " }' "$tmp/params"))" --param nosuch=1
refused "the sampled control cannot hold the gains" --control-rate 10
refused "--torque-limit -1: limits must be positive" --torque-limit -1
ok "bad --param, --control-rate and --torque-limit values refused, each naming its cause"

# -h is --help; --out - is stdout.
ws 0 -h
grep -q -- "--describe NAME" "$tmp/out.csv" || fail "-h does not print the usage"
ws 0 --out -
cp "$tmp/out.csv" "$tmp/stdout.csv"
ws 0
cmp -s "$tmp/stdout.csv" "$tmp/out.csv" && [ ! -e ./- ] || fail "--out - is not stdout"
ok "-h prints the usage; --out - writes to stdout"

# Peaks are over every accepted step: a coarse --dt-out reports the peak
# torque of the fine run, where its own rows miss it by far. Steps end on
# the output times, so the two runs sample the torque at different
# instants, a step (~10 ms, a 1e-3 change of the torque near its peak)
# apart at most: 1e-3 relative.
peak() { sed -n "s/.*|$1| \([0-9.e+-]*\) N m.*/\1/p" "$tmp/err"; }
tau=$(awk '/^inputs tau/ { print $NF }' "$tmp/describe")
ws 0
fine=$(peak "$tau")
ws 0 --dt-out 0.5
coarse=$(peak "$tau")
rows_peak=$(awk -F, -v c="$(col "$tmp/out.csv" "$tau")" 'NR > 1 { a = $c < 0 ? -$c : $c; if (a > m) m = a } END { print m }' "$tmp/out.csv")
awk -v a="$fine" -v b="$coarse" 'BEGIN { d = a - b; exit !((d < 0 ? -d : d) < 1e-3 * a) }' ||
    fail "peak |$tau| $coarse N m at --dt-out 0.5, $fine N m at 0.01"
lt "$rows_peak" "$(awk -v a="$fine" 'BEGIN { print 0.95 * a }')" || fail "test set-up: the coarse rows already hold the peak"
ok "peak |$tau| $coarse N m at --dt-out 0.5 (rows alone: $rows_peak), $fine N m at 0.01"

# --torque-limit saturates the inputs: the peak is the limit, and the
# summary says for how long, between 0 and the run. At 70 % of the peak
# torque the robot cannot follow the plan: the run misses its goal and says
# that saturation is why (exit 3).
limit=$(awk -v a="$fine" 'BEGIN { printf "%.6g", 0.7 * a }')
ws 3 --torque-limit "$limit"
tail -1 "$tmp/err" | grep -q "^wheelsim: missed the goal by .*: input [^ ]* was saturated at --torque-limit" ||
    fail "--torque-limit $limit: the miss does not name the saturation: $(tail -1 "$tmp/err")"
awk -v a="$(peak "$tau")" -v l="$limit" 'BEGIN { exit !(a <= l * (1 + 1e-15)) }' || fail "peak above the limit $limit"
sat=$(sed -n "s/.*saturated:.* $tau \([0-9.e+-]*\) s.*/\1/p" "$tmp/err")
[ -n "$sat" ] && lt 0 "$sat" && lt "$sat" 4 || fail "--torque-limit $limit: saturated time '$sat'"
ws 0
! grep -q "saturated:" "$tmp/err" || fail "a run without a limit reports saturation"
ok "--torque-limit $limit N m: $tau saturated for $sat s"

