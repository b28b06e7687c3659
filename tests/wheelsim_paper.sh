#!/bin/sh
# The paper's run (sec. 4): HILARE from (0, 0, 0) to (1.5 m, -0.4 m, 0) in
# 4 s, the CSV contract, the summary, and every stepper.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"
paper_model

ws 0
csv=$tmp/paper.csv
mv "$tmp/out.csv" "$csv"

# The column contract, for the paper model.
expected="t,x,y,theta,beta_castor,phi_right,phi_left,phi_castor,v,omega,dx,dy,dtheta,dbeta_castor,dphi_right,dphi_left,dphi_castor,tau_right,tau_left,x_ref,y_ref,theta_ref,energy,constraint_residual,mu_right,mu_left,mu_castor"
[ "$(head -n 1 "$csv")" = "$expected" ] || fail "header is $(head -n 1 "$csv")"
well_formed "$csv"
# Rows on every 0.01 s from 0 to tf = 4 s inclusive.
[ "$(rows "$csv")" -eq 401 ] || fail "$(rows "$csv") rows, expected 401"
[ "$(last "$csv" t)" = 4 ] || fail "last row at t = $(last "$csv" t)"
ok "CSV: header, 401 rows on the dt-out grid"

# With the exact model the computed torque cancels the dynamics, so the only
# error is the integration's, which the tracking feedback contracts as it
# arises (it ends near 1e-15 m). 1e-6 is the bound asked for.
set -- $(pose_error "$csv" 1.5 -0.4 0)
lt "$1" 1e-6 || fail "final position error $1 m"
lt "$2" 1e-6 || fail "final heading error $2 rad"
# Measured on the frozen paper model: 6.7e-16 m and 4.4e-16 rad, rounding
# of the last steps. About 10x that guards against a regression the
# feedback would otherwise hide far below 1e-6.
lt "$1" 1e-14 || fail "final position error $1 m, 10x what it was (6.7e-16 m)"
lt "$2" 1e-14 || fail "final heading error $2 rad, 10x what it was (4.4e-16 rad)"
ok "paper run reaches the goal: error $1 m, $2 rad"

# Under the paper's own axes (forward = body +y) the manoeuvre is Z-shaped:
# the heading swings past -pi/2 (to about -120 deg) and back (paper, sec. 4, under its eq. 5-12 axes).
awk -F, -v c="$(col "$csv" theta)" 'NR > 1 && $c < m { m = $c } END { exit !(m < -1.5707963) }' "$csv" ||
    fail "the heading never swings past -90 degrees: axes rotated?"
ok "Z-shaped manoeuvre: the heading swings past -90 degrees"

for item in "final pose" "error to goal" "peak wheel speed" "peak torque" "energy balance" \
            "rhs evaluations" "wall time"; do
    grep -q "$item" "$tmp/err" || fail "summary lacks '$item'"
done
# The energy balance residual of the summary: |T - T(0) - W| relative to the
# peak T. W is integrated with the state at rtol 1e-10; 1e-8 leaves 100x.
rel=$(sed -n 's/.*J, \([^ ]*\) of the peak T.*/\1/p' "$tmp/err")
lt "$rel" 1e-8 || fail "energy balance residual $rel of the peak kinetic energy"
ok "summary complete; energy balance residual $rel"

# stdout and --out carry the same bytes; a German locale changes nothing
# (wheelsim never calls setlocale, so printf stays in the C locale).
ws 0 --out "$tmp/file.csv"
[ -s "$tmp/file.csv" ] && [ ! -s "$tmp/out.csv" ] || fail "--out did not take the CSV"
cmp -s "$tmp/file.csv" "$csv" || fail "--out differs from stdout"
LC_ALL=de_DE.UTF-8 ws 0
cmp -s "$tmp/out.csv" "$csv" || fail "output depends on the locale"
ok "--out equals stdout, locale-independent"

# Every stepper reaches the goal at the default tolerances.
for s in rk8pd rkf45 rkck rk4 msadams; do
    ws 0 --stepper "$s"
    set -- $(pose_error "$tmp/out.csv" 1.5 -0.4 0)
    lt "$1" 1e-6 && lt "$2" 1e-6 || fail "--stepper $s: final error $1 m, $2 rad"
    ok "--stepper $s: error $1 m, $2 rad"
done

# Past tf the plan holds the goal and the robot stays there.
ws 0 --duration 6
[ "$(last "$tmp/out.csv" t)" = 6 ] || fail "--duration 6 ends at $(last "$tmp/out.csv" t)"
set -- $(pose_error "$tmp/out.csv" 1.5 -0.4 0)
lt "$1" 1e-6 && lt "$2" 1e-6 || fail "--duration 6: final error $1 m, $2 rad"
ok "--duration 6 holds the goal: error $1 m, $2 rad"

# A goal given with --to and a different plan time.
ws 0 --to 0.5,0.8,1 --tf 3
set -- $(pose_error "$tmp/out.csv" 0.5 0.8 1)
lt "$1" 1e-6 && lt "$2" 1e-6 || fail "--to 0.5,0.8,1 --tf 3: final error $1 m, $2 rad"
ok "--to 0.5,0.8,1 --tf 3: error $1 m, $2 rad"
