#!/bin/sh
# wheelsim's inputs and messages: an --inputs read error is an error, never
# an end of file; echoed text is escaped and bounded; the messages say what
# is wrong (an underflow, an absurd start state); a replay starts where its
# log did, and an open-loop run reports no goal it never had.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"

# refused FRAGMENT ARGS...: exit 2, one line naming FRAGMENT, nothing on stdout.
refused() {
    frag=$1
    shift
    set +e
    "$WS" "$@" >"$tmp/out" 2>"$tmp/err"
    got=$?
    set -e
    [ "$got" -eq 2 ] || { cat "$tmp/err" >&2; fail "wheelsim $*: exit $got, expected 2"; }
    [ "$(wc -l <"$tmp/err")" -eq 1 ] || fail "wheelsim $*: not one line: $(cat "$tmp/err")"
    grep -qF -- "$frag" "$tmp/err" || fail "wheelsim $*: '$(cat "$tmp/err")' does not say '$frag'"
    [ ! -s "$tmp/out" ] || fail "wheelsim $*: wrote to stdout"
}

# The input names of the default model, from --describe.
set -- $("$WS" --describe "$("$WS" --list-models | head -n 1 | cut -f 1)" |
         sed -n 's/^inputs tau ([^)]*): //p')
first=$("$WS" --list-models | head -n 1 | cut -f 1)
header="t$(printf ',%s' "$@")"
zeros=$(printf ',0%.0s' "$@")

# ---- --inputs read errors -------------------------------------------------
refused "line 1: a NUL byte" --model "$first" --inputs /dev/zero
refused "read error: Is a directory" --model "$first" --inputs "$tmp"
{ echo "$header"; echo "0$zeros"; printf '1%s\0\n' "$zeros"; } >"$tmp/nul.csv"
refused "line 3: a NUL byte at column" --model "$first" --inputs "$tmp/nul.csv"
# A 19 s history with one huge line at row 7: refused, naming that line,
# with or without a memory limit (it was read as a 5 s history under one).
awk -v h="$header" -v z="$zeros" 'BEGIN {
    print h
    for (t = 0; t <= 19; t++) {
        if (t == 6) { printf "%d%s,", t, z; for (k = 0; k < 300000; k++) printf "0"; print ""; }
        else print t z
    }
}' >"$tmp/huge.csv"
refused "line 8: longer than" --model "$first" --inputs "$tmp/huge.csv"
# Under an address-space limit too. Not under the sanitizers (WS_SANITIZED=1):
# AddressSanitizer maps its shadow memory at start, which no such limit
# admits; the plain suite runs this check.
if [ "${WS_SANITIZED:-0}" != 1 ]; then
    set +e
    (ulimit -v 200000; exec "$WS" --model "$first" --inputs "$tmp/huge.csv") >/dev/null 2>"$tmp/err"
    got=$?
    set -e
    [ "$got" -eq 2 ] && grep -q "line 8: " "$tmp/err" || fail "huge line under ulimit -v: exit $got, $(cat "$tmp/err")"
fi
ok "--inputs: /dev/zero, a folder, a NUL byte and a huge line are errors naming the line, never an end of file"

# ---- echoed text ------------------------------------------------------------
esc=$(printf 'm_c\033[31m\n=1')
refused 'm_c\x1B[31m\x0A' --param "$esc"
grep -q "$(printf '\033')" "$tmp/err" && fail "an escape character reached the terminal"
long=$(awk 'BEGIN { for (k = 0; k < 500; k++) printf "a" }')
refused "unknown model" --model "$long"
a80=$(printf '%s' "$long" | cut -c 1-80)
grep -qF "$a80..." "$tmp/err" || fail "a 500-byte argument is not cut to 80 with '...'"
[ "$(wc -c <"$tmp/err")" -lt 500 ] || fail "a 500-byte argument echoed whole"
refused '\xC3\xA9' --out "$(printf '\303\251/x.csv')"
ok "echoed text: control and non-ASCII bytes as \\xNN, cut at 80 bytes with '...'"

# ---- item-8 messages ----------------------------------------------------------
refused "--rtol 1e-400: underflows" --rtol 1e-400
refused "--atol 1e-400: underflows" --atol 1e-400
set -- $("$WS" --describe "$first" | sed -n 's/^state x = \[q; nu\] (--init, [0-9]* values): //p')
nx=$#
name3=$(eval echo "\${3}")
init=$(awk -v n="$nx" 'BEGIN { for (i = 1; i <= n; i++) printf "%s%s", (i > 1 ? "," : ""), (i == 3 ? "1e300" : "0") }')
refused "--init: state $name3 = 1e+300 is absurd" --model "$first" --init "$init"
ok "--rtol/--atol underflow named as such; an absurd --init component named before integrating"

# ---- a replay starts where its log started ------------------------------------
# On every steered model a planner serves: the closed loop sampled at 100 Hz,
# replayed with --hold from its own CSV, starts from the CSV's first row (the
# plan's steering angle, not 0) and ends on the same pose bit for bit: the
# same torques over the same steps (tests/wheelsim_replay.sh).
n=0
for m in $("$WS" --list-models | awk -F'\t' '$3 !~ / 0 steering/ { print $1 }'); do
    "$WS" --model "$m" --control-rate 100 --out "$tmp/log.csv" 2>/dev/null || continue
    ws 0 --model "$m" --inputs "$tmp/log.csv" --hold
    grep -q "^  start: *the first row of --inputs" "$tmp/err" || fail "$m: summary: $(cat "$tmp/err")"
    grep -q "error to goal" "$tmp/err" && fail "$m: an open-loop replay reports an error to a goal"
    set -- $(tail -1 "$tmp/log.csv" | awk -F, -v x="$(col "$tmp/log.csv" x)" -v y="$(col "$tmp/log.csv" y)" \
        -v t="$(col "$tmp/log.csv" theta)" '{ print $x, $y, $t }')
    set -- $(pose_error "$tmp/out.csv" "$1" "$2" "$3")
    [ "$1" = 0.000e+00 ] && [ "$2" = 0.000e+00 ] || fail "$m: the replay ends $1 m, $2 rad from the logged run"
    # An explicit --init still wins, and the summary says so.
    # The CSV's columns 2 to nx + 1 are the state (csv.h).
    nxm=$("$WS" --describe "$m" | sed -n 's/^state x = \[q; nu\] (--init, \([0-9]*\) values).*/\1/p')
    init=$(sed -n 2p "$tmp/log.csv" | cut -d, -f 2-$((nxm + 1)))
    ws 0 --model "$m" --inputs "$tmp/log.csv" --hold --init "$init"
    grep -q "^  start: *--init" "$tmp/err" || fail "$m: --init: summary: $(cat "$tmp/err")"
    # The continuous closed loop's CSV, replayed with linear interpolation,
    # applies torques that differ from the closed loop's between its 10 ms
    # rows (by about h^2/8 |tau''|), not by integration error; it still ends
    # within wheelsim's own goal tolerance (1 mm) of the logged end (5e-5 m
    # on the shipped steered models; 0.4 to 0.8 m when it started at rest).
    "$WS" --model "$m" --out "$tmp/log.csv" 2>/dev/null
    ws 0 --model "$m" --inputs "$tmp/log.csv"
    set -- $(tail -1 "$tmp/log.csv" | awk -F, -v x="$(col "$tmp/log.csv" x)" -v y="$(col "$tmp/log.csv" y)" \
        -v t="$(col "$tmp/log.csv" theta)" '{ print $x, $y, $t }')
    set -- $(pose_error "$tmp/out.csv" "$1" "$2" "$3")
    lt "$1" 1e-3 || fail "$m: the linear replay ends $1 m from the logged run"
    n=$((n + 1))
done
[ "$n" -gt 0 ] || fail "no steered model with a planner to test"
ws 0 --model "$first"
grep -q "error to goal" "$tmp/err" || fail "a planned run no longer reports its error to goal"
ok "$n steered models: a replay starts from its log's first row and ends on its pose; --init wins; no goal error open loop"
