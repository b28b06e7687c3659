#!/bin/sh
# A start on the singular set is refused before integrating: for every model
# in models/ for which wheelgen warns that S is singular where cos(SIGMA) = 0,
# SIGMA a steering coordinate, wheelsim --init with SIGMA at pi/2 exits 2 with
# one line naming that condition and writes no --out file; 0.1 rad away the
# same start is not refused for it.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"

n=0
for f in "$(dirname "$0")"/../models/*.toml; do
    m=$(basename "$f" .toml)
    mkdir -p "$tmp/gen"
    "$BUILD/wheelgen" --only rhs -o "$tmp/gen" "$f" >/dev/null 2>"$tmp/warn" || fail "wheelgen $m failed"
    sigma=$(sed -n 's/.*(S is singular) where cos(\([a-z_0-9]*\)) = 0$/\1/p' "$tmp/warn" | head -n 1)
    [ -n "$sigma" ] || continue
    n=$((n + 1))
    "$WS" --describe "$m" >"$tmp/describe" || fail "--describe $m failed"
    names=$(sed -n 's/^state x = \[q; nu\] (--init, [0-9]* values): //p' "$tmp/describe")
    # Constant torques: no planner or controller refuses the start first.
    ntau=$(sed -n 's/^inputs tau (--torque, --torque-limit, \([0-9]*\) values).*/\1/p' "$tmp/describe")
    torque=$(repeat "$ntau" 0)
    init() { echo "$names" | awk -v s="$sigma" -v v="$1" '{ for (i = 1; i <= NF; i++) printf "%s%s", (i > 1 ? "," : ""), ($i == s ? v : 0) }'; }
    on=$(init 1.5707963267948966)
    set +e
    "$WS" --model "$m" --controller none --torque "$torque" --init "$on" --out "$tmp/on.csv" >/dev/null 2>"$tmp/err"
    rc=$?
    set -e
    [ "$rc" -eq 2 ] || fail "$m --init with $sigma = pi/2: exit $rc, want 2 ($(cat "$tmp/err"))"
    [ "$(wc -l <"$tmp/err")" -eq 1 ] || fail "$m: $(wc -l <"$tmp/err") lines on stderr, want 1"
    grep -q "S is singular): cos($sigma) = 0" "$tmp/err" || fail "$m: the message names no condition: $(cat "$tmp/err")"
    [ ! -e "$tmp/on.csv" ] || fail "$m: a refused start wrote $tmp/on.csv"
    ok "$m: a start at $sigma = pi/2 is refused: $(cat "$tmp/err")"
    off=$(init 1.4707963267948966)
    set +e
    "$WS" --model "$m" --controller none --torque "$torque" --init "$off" --duration 0.1 --out "$tmp/off.csv" >/dev/null 2>"$tmp/err"
    set -e
    ! grep -q "S is singular" "$tmp/err" || fail "$m: a start 0.1 rad off the set is refused: $(cat "$tmp/err")"
    ok "$m: a start at $sigma = pi/2 - 0.1 is not refused for it"
done
[ "$n" -gt 0 ] || fail "no model of models/ has a singular set in a steering coordinate"
