#!/bin/sh
# Sampled control: the controller runs at 500 Hz with a zero-order hold, as
# firmware would. With the exact model HILARE must end within 1 cm of the
# goal.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"
paper_model

ws 0 --control-rate 500
set -- $(pose_error "$tmp/out.csv" 1.5 -0.4 0)
lt "$1" 0.01 || fail "500 Hz: final position error $1 m"
lt "$1" 1e-4 || fail "500 Hz: final position error $1 m, 10x what it was (1.1e-5 m)"
lt "$2" 1e-3 || fail "500 Hz: final heading error $2 rad, 10x what it was (8.4e-5 rad)"
ok "500 Hz zero-order hold: error $1 m, $2 rad"

# The torque really is held: with rows every 1 ms and samples every 2 ms,
# each odd row repeats the torque of the row before it, bit for bit, and
# the even rows change it.
ws 0 --control-rate 500 --dt-out 0.001
awk -F, -v a="$(col "$tmp/out.csv" tau_right)" -v b="$(col "$tmp/out.csv" tau_left)" '
    NR > 2 {
        same = ($a == pa && $b == pb)
        if ((NR - 2) % 2 == 1 && !same) { print "row " NR " changed the held torque"; exit 1 }
        if ((NR - 2) % 2 == 0 && !same) changed++
    }
    { pa = $a; pb = $b }
    END { if (changed < 1000) { print "only " changed " samples changed the torque"; exit 1 } }' \
    "$tmp/out.csv" >&2 || fail "the torque is not held between samples"
ok "torque held between the 2 ms samples"

# Too slow a rate for the gains is refused before the run, naming the
# cause: the velocity loop k_v = 50 /s needs more than 25 Hz.
ws 2 --control-rate 10
[ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q "^wheelsim: --control-rate 10: the sampled control cannot hold the gains" "$tmp/err" ||
    fail "--control-rate 10: $(cat "$tmp/err")"
ws 2 --control-rate 25
# 30 Hz holds the loop but not the 1 mm / 1 mrad goal (1.3e-4 m, 1.05e-3
# rad): the run reports the miss; 1 cm and 0.02 rad it does reach.
ws 3 --control-rate 30
grep -q "^wheelsim: missed the goal by .* (--goal-tol 0.001,0.001): " "$tmp/err" ||
    fail "--control-rate 30: no one-line reason for the miss: $(tail -1 "$tmp/err")"
ws 0 --control-rate 30 --goal-tol 0.01,0.02
set -- $(pose_error "$tmp/out.csv" 1.5 -0.4 0)
lt "$1" 0.01 || fail "30 Hz: final position error $1 m"
ws 0 --control-rate 10 --kv 15,15 --goal-tol 0.01,0.02
ok "a rate below k_v/2 is refused with its cause; 30 Hz (and 10 Hz with k_v = 15) still run within 1 cm"
