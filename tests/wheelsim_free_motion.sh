#!/bin/sh
# Free motion: no torque, from v = 0.5 m/s, omega = 0.8 rad/s with the
# castor trailing (beta = pi/2). The constraints do no work, so the kinetic
# energy is conserved. At rtol 1e-12 each of the ~1000 steps may err by
# ~1e-12 relative in the state, and T inherits it: a drift below 1e-10
# over 10 s is the bound asked for and leaves that accumulation a factor 100.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"
paper_model

# The regression figure below was measured where every row is a landing
# (--exact-output, 1007 steps): the drift is that step sequence's. The
# dense run, after the first checks, takes its own steps.
ws 0 --controller none --torque 0,0 --duration 10 --rtol 1e-12 \
   --init 0,0,0,1.5707963267948966,0,0,0,0.5,0.8 --exact-output
csv=$tmp/out.csv
well_formed "$csv"
[ "$(last "$csv" t)" = 10 ] || fail "run ends at $(last "$csv" t)"
# drift CSV: the largest |T - T(0)| / T(0) over its rows.
drift() {
    awk -F, -v c="$(col "$1" energy)" '
        NR == 2 { t0 = $c }
        NR > 2 { d = ($c - t0) / t0; if (d < 0) d = -d; if (d > m) m = d }
        END { printf "%.3e\n", m }' "$1"
}
drift=$(drift "$csv")
lt "$drift" 1e-10 || fail "kinetic energy drifts by $drift (relative)"
# Measured on the frozen paper model: 1.9e-15, far inside 1e-10 because the
# integration errors happen to conserve T well here; about 10x that is a
# regression bound.
lt "$drift" 2e-14 || fail "kinetic energy drifts by $drift, 10x what it did (1.9e-15)"
t0=$(awk -F, -v c="$(col "$csv" energy)" 'NR == 2 { print $c }' "$csv")
lt 0 "$t0" || fail "initial kinetic energy $t0 J"
ok "kinetic energy $t0 J conserved to $drift over 10 s"

# The motion is not trivial: the castor swings, the speeds change.
awk -F, -v b="$(col "$csv" beta_castor)" 'NR > 1 { if (NR == 2) b0 = $b; d = $b - b0; if (d < 0) d = -d; if (d > m) m = d }
    END { exit !(m > 0.1) }' "$csv" || fail "the castor never moved"
ok "the castor swings as the robot turns"

# Dense output: the same physics bound over the rows interpolated between
# the steps the tolerances chose.
ws 0 --controller none --torque 0,0 --duration 10 --rtol 1e-12 \
   --init 0,0,0,1.5707963267948966,0,0,0,0.5,0.8
drift=$(drift "$csv")
lt "$drift" 1e-10 || fail "dense output: kinetic energy drifts by $drift (relative)"
ok "dense output: kinetic energy conserved to $drift over 10 s"
