#!/bin/sh
# Constant torques (1, 2) N m from rest: the kinetic energy gained equals
# the work of the inputs. With tau constant that work is, in closed form,
# tau_right (phi_right - phi_right(0)) + tau_left (phi_left - phi_left(0)),
# read straight from the CSV, independent of the work integral wheelsim
# carries. Both sides come from states integrated at rtol 1e-10; over the
# few hundred steps the state errs by well under 1e-9 relative, so the
# 1e-8 relative bound holds with margin.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"
paper_model

ws 0 --controller none --torque 1,2
csv=$tmp/out.csv
well_formed "$csv"
res=$(awk -F, -v e="$(col "$csv" energy)" -v a="$(col "$csv" phi_right)" -v b="$(col "$csv" phi_left)" '
    NR == 2 { e0 = $e; a0 = $a; b0 = $b }
    NR > 2 {
        gain = $e - e0
        work = 1 * ($a - a0) + 2 * ($b - b0)
        if (gain > peak) peak = gain
        d = gain - work; if (d < 0) d = -d
        if (d > m) m = d
    }
    END { printf "%.3e %.6g\n", m / peak, peak }' "$csv")
set -- $res
lt "$1" 1e-8 || fail "T(t) - T(0) differs from the work by $1 (relative to $2 J)"
lt 1 "$2" || fail "the torques did hardly any work ($2 J)"
ok "T(t) - T(0) = work to $1 relative (up to $2 J)"

# The summary's own balance (its work integral W) agrees.
rel=$(sed -n 's/.*J, \([^ ]*\) of the peak T.*/\1/p' "$tmp/err")
lt "$rel" 1e-8 || fail "summary energy balance $rel"
ok "summary energy balance residual $rel"
