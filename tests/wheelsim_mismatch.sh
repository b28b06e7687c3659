#!/bin/sh
# Model mismatch: the plant is 20 % heavier (m_c, I_c) than the controller
# believes. The tracking feedback must still bring HILARE to within 1 cm
# and 0.02 rad of the goal at tf (issue 3's bounds).
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"

ws 0 --plant-param m_c=112.8 --plant-param I_c=3.525
set -- $(pose_error "$tmp/out.csv" 1.5 -0.4 0)
lt "$1" 0.01 || fail "mismatch: final position error $1 m"
lt "$2" 0.02 || fail "mismatch: final heading error $2 rad"
ok "+20 % mass and inertia: error $1 m, $2 rad"

# The mismatch must really reach the plant only: the error is far above the
# exact model's (< 1e-6), and the same values through --param (plant and
# controller) bring it back below 1e-6.
lt 1e-6 "$1" || fail "--plant-param changed nothing: error $1 m"
ws 0 --param m_c=112.8 --param I_c=3.525
set -- $(pose_error "$tmp/out.csv" 1.5 -0.4 0)
lt "$1" 1e-6 && lt "$2" 1e-6 || fail "--param on both sides: error $1 m, $2 rad"
ok "--param sets plant and controller alike: error $1 m, $2 rad"

# The heavier plant is simulated as such: its peak kinetic energy is larger.
ws 0 --plant-param m_c=112.8 --plant-param I_c=3.525
heavy=$(awk -F, -v c="$(col "$tmp/out.csv" energy)" 'NR > 1 && $c > m { m = $c } END { print m }' "$tmp/out.csv")
ws 0
light=$(awk -F, -v c="$(col "$tmp/out.csv" energy)" 'NR > 1 && $c > m { m = $c } END { print m }' "$tmp/out.csv")
lt "$light" "$heavy" || fail "peak kinetic energy $heavy J of the heavier plant is not above $light J"
ok "peak kinetic energy $light J -> $heavy J with the heavier plant"
