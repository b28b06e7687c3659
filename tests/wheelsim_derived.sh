#!/bin/sh
# Derived parameters in wheelsim, on tests/models/payload.toml (a drive whose
# platform mass, mass centre and yaw inertia are derived from a body's and a
# payload's): --describe marks each parameter base or derived with its
# expression; setting a derived one is refused naming what it is derived
# from; setting a base one recomputes those derived from it, for plant and
# controller (--param) or the plant alone (--plant-param), and the bounds
# apply to the recomputed values.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"
WSBIN=$WSALL
WSARGS="--model payload"

"$WSALL" --describe payload >"$tmp/describe"
grep -q '^  m_c .*\[derived = m_b + m_p\]$' "$tmp/describe" || fail "--describe: m_c not marked derived: $(grep '^  m_c' "$tmp/describe")"
grep -q '^  m_p .*\[base\]$' "$tmp/describe" || fail "--describe: m_p not marked base"
ok "--describe: $(grep -c '\[derived = ' "$tmp/describe") derived and $(grep -c '\[base\]' "$tmp/describe") base parameters"

for opt in --param --plant-param; do
    ws 2 "$opt" m_c=3
    [ "$(wc -l <"$tmp/err")" -eq 1 ] &&
        grep -q -- "^wheelsim: $opt m_c=3: m_c is derived from m_b, m_p (m_c = m_b + m_p); set those instead$" "$tmp/err" ||
        fail "$opt m_c=3: $(cat "$tmp/err")"
    [ ! -s "$tmp/out.csv" ] || fail "$opt m_c=3 wrote rows"
done
ok "setting a derived parameter: $(cat "$tmp/err")"

# peak CSV NAME: the largest |NAME| over the run.
peak() { awk -F, -v c="$(col "$1" "$2")" 'NR > 1 { a = $c < 0 ? -$c : $c; if (a > m) m = a } END { printf "%.17g\n", m }' "$1"; }
ws 0
base_r=$(peak "$tmp/out.csv" tau_right)
base_l=$(peak "$tmp/out.csv" tau_left)
ws 0 --param m_p=2.4
# Plant and controller agree: the exact-model bound of every run of the tests
# (rtol 1e-10 over 4 s) holds.
set -- $(pose_error "$tmp/out.csv" 1.5 -0.4 0)
lt "$1" 1e-6 && lt "$2" 1e-6 || fail "--param m_p=2.4: final error $1 m, $2 rad"
heavy_r=$(peak "$tmp/out.csv" tau_right)
heavy_l=$(peak "$tmp/out.csv" tau_left)
# 0.9 kg more on 10.5 kg and a yaw inertia that grows with it: the peaks grow
# by several per cent, far beyond the run's tolerances (1e-9 relative).
lt "$(awk -v a="$base_r" 'BEGIN { print 1.02 * a }')" "$heavy_r" && lt "$(awk -v a="$base_l" 'BEGIN { print 1.02 * a }')" "$heavy_l" ||
    fail "--param m_p=2.4: peak torques $heavy_r, $heavy_l N m against $base_r, $base_l at the default"
ok "--param m_p=2.4: peak torques $base_r, $base_l -> $heavy_r, $heavy_l N m, goal reached ($1 m)"

# The plant alone heavier: feedforward (no pose feedback) now misses a tight goal.
ws 0 --controller feedforward --goal-tol 1e-5,1e-5
ws 3 --controller feedforward --goal-tol 1e-5,1e-5 --plant-param m_p=2.4
tail -n 1 "$tmp/err" | grep -q "^wheelsim: missed the goal by " || fail "--plant-param m_p=2.4: $(tail -n 1 "$tmp/err")"
ok "--plant-param m_p=2.4 reaches the plant: $(tail -n 1 "$tmp/err" | cut -c1-90)..."

# The bounds hold for the recomputed values.
ws 2 --param m_b=-5
[ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q "platform mass (m_c) must be positive, is -3.5" "$tmp/err" ||
    fail "m_b = -5: $(cat "$tmp/err")"
ok "m_b = -5: $(cat "$tmp/err")"
ws 2 --param m_b=0 --param m_p=0
[ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q "derived parameter .* is not finite" "$tmp/err" ||
    fail "m_b = m_p = 0: $(cat "$tmp/err")"
ok "m_b = m_p = 0: $(cat "$tmp/err")"
# No body, a point payload on the axle and massless wheels: the yaw rate has no inertia.
ws 2 --param m_b=0 --param x_p=0 --param I_p=0 --param m_w=0 --param m_k=0
[ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q "velocity omega has no inertia at these parameters" "$tmp/err" ||
    fail "a point payload on the axle: $(cat "$tmp/err")"
ok "a point payload on the axle: $(cat "$tmp/err")"
