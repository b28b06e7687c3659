#!/bin/sh
# Steering limits and straight ends, on tests/models/car_limited.toml (a
# bicycle whose steering reaches 0.5 rad), tests/models/tricycle_limited.toml
# (a posture-class tricycle, likewise) and the castor range of
# tests/models/payload.toml:
# - --describe shows the limits;
# - a goal whose plan needs more steering than the limit is refused before
#   anything is written, exit 2, one line naming the coordinate, the angle
#   and the time; one within it is reached;
# - a start outside a castor's range is refused naming the castor;
# - --straight-ends plans a run that starts and ends with the steering at
#   0 and reaches the goal; a class without a flat plan refuses it.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"
WSBIN=$WSALL
limit=$(sed -n 's/^limit = //p' "$(dirname "$0")/models/car_limited.toml")
[ -n "$limit" ] || fail "test set-up: car_limited.toml has no steering limit"

"$WSALL" --describe car_limited | grep -q "^steering limits and castor ranges (rad): |delta| <= $limit$" ||
    fail "--describe car_limited: no limit line"
"$WSALL" --describe payload | grep -q "^steering limits and castor ranges (rad): beta_castor in \[-2, 2\]$" ||
    fail "--describe payload: no castor range"
ok "--describe: |delta| <= $limit; beta_castor in [-2, 2]"

# peak CSV NAME: the largest |NAME| over the run.
peak() { awk -F, -v c="$(col "$1" "$2")" 'NR > 1 { a = $c < 0 ? -$c : $c; if (a > m) m = a } END { printf "%.17g\n", m }' "$1"; }

# The paper's goal needs 0.81 rad of the bicycle's steering.
echo keep >"$tmp/kept.csv"
ws 2 --model car_limited --out "$tmp/kept.csv"
[ "$(wc -l <"$tmp/err")" -eq 1 ] &&
    grep -q "^wheelsim: --from 0,0,0 --to 1.5,-0.4,0: steering coordinate delta would need -\?0\.[0-9]* rad at t = [0-9.e-]* s, beyond its limit $limit rad; change the poses or --path-gain$" "$tmp/err" ||
    fail "a goal beyond the limit: $(cat "$tmp/err")"
need=$(sed -n 's/.* would need -\{0,1\}\([0-9.]*\) rad.*/\1/p' "$tmp/err")
lt "$limit" "$need" || fail "refused for $need rad, within the limit $limit"
[ "$(cat "$tmp/kept.csv")" = keep ] || fail "a refused plan changed --out"
ok "beyond the limit: $(cat "$tmp/err")"

# A longer run turns less: within the limit, it is reached, to the 1e-6 that
# every exact-model run of the tests meets (rtol 1e-10 over 4 s).
ws 0 --model car_limited --to 3,-0.4,0
set -- $(pose_error "$tmp/out.csv" 3 -0.4 0)
lt "$1" 1e-6 && lt "$2" 1e-6 || fail "--to 3,-0.4,0: final error $1 m, $2 rad"
p=$(peak "$tmp/out.csv" delta)
lt "$p" "$limit" || fail "--to 3,-0.4,0: the run steered to $p rad"
ok "--to 3,-0.4,0 within the limit: peak |delta| $p rad, error $1 m"

# Straight ends: delta starts at 0 (the path's p'' vanishes there to the
# rounding of its coefficients, ~1e-16) and ends within the integrator's
# tolerance of 0 (rtol 1e-10 over the run), the goal reached as tightly.
ws 0 --model car_limited --to 3,-0.4,0 --straight-ends
set -- $(pose_error "$tmp/out.csv" 3 -0.4 0)
lt "$1" 1e-6 && lt "$2" 1e-6 || fail "--straight-ends: final error $1 m, $2 rad"
first=$(sed -n 2p "$tmp/out.csv" | cut -d, -f"$(col "$tmp/out.csv" delta)")
final=$(last "$tmp/out.csv" delta)
lt "$(awk -v a="$first" 'BEGIN { print a < 0 ? -a : a }')" 1e-12 || fail "--straight-ends: delta starts at $first"
lt "$(awk -v a="$final" 'BEGIN { print a < 0 ? -a : a }')" 1e-6 || fail "--straight-ends: delta ends at $final"
ok "--straight-ends: delta from $first to $final rad, peak $(peak "$tmp/out.csv" delta), error $1 m"

# A castor outside its range at the start.
nx=$("$WSALL" --describe payload | sed -n 's/^state x = \[q; nu\] (--init, \([0-9]*\) values).*/\1/p')
init=$(awk -v n="$nx" 'BEGIN { for (i = 1; i <= n; i++) printf "%s%s", (i > 1 ? "," : ""), (i == 4 ? 2.5 : 0) }')
ws 2 --model payload --init "$init"
[ "$(wc -l <"$tmp/err")" -eq 1 ] &&
    grep -q "^wheelsim: --init: castor angle beta_castor would be 2.5 rad at t = 0 s, outside its range \[-2, 2\] rad$" "$tmp/err" ||
    fail "castor outside its range: $(cat "$tmp/err")"
ok "castor outside its range: $(cat "$tmp/err")"

# --straight-ends where the class has no flat plan.
ws 2 --model mecanum4 --straight-ends
grep -q "^wheelsim: --straight-ends: model mecanum4 (class (3,0)) has no flat plan" "$tmp/err" ||
    fail "--straight-ends on mecanum4: $(cat "$tmp/err")"
ok "$(cat "$tmp/err")"

# The posture planner (tests/models/tricycle_limited.toml, class (2,1),
# |delta| <= 0.5): the paper's goal steers within the limit and is reached;
# turning by 1 rad on the way needs more and is refused.
tlimit=$(sed -n 's/^limit = //p' "$(dirname "$0")/models/tricycle_limited.toml")
ws 0 --model tricycle_limited
p=$(peak "$tmp/out.csv" delta)
lt "$p" "$tlimit" || fail "tricycle_limited, the paper's goal: steered to $p rad"
ws 2 --model tricycle_limited --to 1.5,-0.4,1.0
[ "$(wc -l <"$tmp/err")" -eq 1 ] &&
    grep -q "^wheelsim: --from 0,0,0 --to 1.5,-0.4,1: steering coordinate delta would need -\?0\.[0-9]* rad at t = [0-9.e-]* s, beyond its limit $tlimit rad; change the poses$" "$tmp/err" ||
    fail "tricycle_limited --to 1.5,-0.4,1.0: $(cat "$tmp/err")"
ok "posture plan: peak $p rad reached; $(cat "$tmp/err")"
