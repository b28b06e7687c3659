#!/bin/sh
# Model mismatch: the plant is 20 % heavier (m_c, and I_c, set or derived) than the controller
# believes. The tracking feedback must still bring HILARE to within 1 cm
# and 0.02 rad of the goal at tf.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"
paper_model

# The defaults from the model itself: "NAME DEFAULT" rows of --describe.
"$WSALL" --describe "$PAPER" | awk '/^parameters/ { on = 1; next } /^[^ ]/ { on = 0 } on { print $1, $2 }' >"$tmp/params"
# Only base parameters are set: a derived I_c follows m_c.
heavy=$("$WSALL" --describe "$PAPER" | awk '/^parameters/ { on = 1; next } /^[^ ]/ { on = 0 }
    on && ($1 == "m_c" || $1 == "I_c") && !/\[derived/ { printf "%s=%.17g ", $1, 1.2 * $2 }')
[ -n "$heavy" ] || fail "--describe $PAPER lacks m_c"
plant=$(for s in $heavy; do printf -- '--plant-param %s ' "$s"; done)
both=$(for s in $heavy; do printf -- '--param %s ' "$s"; done)

# Under mismatch the goal is 1 cm and 0.02 rad; at the default 1 mm and
# 1 mrad the 7 mrad heading error is a miss, reported as such (exit 3).
# shellcheck disable=SC2086
ws 3 $plant
tail -1 "$tmp/err" | grep -q "^wheelsim: missed the goal by .*: the tracking error had not decayed" ||
    fail "mismatch at the default --goal-tol: $(tail -1 "$tmp/err")"
# shellcheck disable=SC2086
ws 0 $plant --goal-tol 0.01,0.02
set -- $(pose_error "$tmp/out.csv" 1.5 -0.4 0)
lt "$1" 0.01 || fail "mismatch: final position error $1 m"
lt "$2" 0.02 || fail "mismatch: final heading error $2 rad"
lt "$1" 2e-3 || fail "mismatch: final position error $1 m, 10x what it was (0.20 mm)"
ok "+20 % mass and inertia ($heavy): error $1 m, $2 rad"

# The mismatch must really reach the plant only: the error is far above the
# exact model's (< 1e-6), and the same values through --param (plant and
# controller) bring it back below 1e-6.
lt 1e-6 "$1" || fail "--plant-param changed nothing: error $1 m"
# shellcheck disable=SC2086
ws 0 $both
set -- $(pose_error "$tmp/out.csv" 1.5 -0.4 0)
lt "$1" 1e-6 && lt "$2" 1e-6 || fail "--param on both sides: error $1 m, $2 rad"
ok "--param sets plant and controller alike: error $1 m, $2 rad"

# The heavier plant is simulated as such: its peak kinetic energy is larger.
# shellcheck disable=SC2086
ws 0 $plant --goal-tol 0.01,0.02
heavy=$(awk -F, -v c="$(col "$tmp/out.csv" energy)" 'NR > 1 && $c > m { m = $c } END { print m }' "$tmp/out.csv")
ws 0
light=$(awk -F, -v c="$(col "$tmp/out.csv" energy)" 'NR > 1 && $c > m { m = $c } END { print m }' "$tmp/out.csv")
lt "$light" "$heavy" || fail "peak kinetic energy $heavy J of the heavier plant is not above $light J"
ok "peak kinetic energy $light J -> $heavy J with the heavier plant"
