#!/bin/sh
# The CSV's constraint_residual column, |A(q) q dot| at the plant's
# parameters, on the paper's run. wheelsim integrates q dot = S(q) nu with
# A S = 0 at every q, so the residual is rounding whatever the integration
# error: each of the nc rows sums nq products, each within a few eps of
# A_ij q dot_j, and q dot = S nu carries a few eps of its own. The paper's
# A has entries of at most 1 (sines, cosines and the lengths L, d, r, all
# below 1 m), so a row is within 2 nq eps |q dot|_1 and the norm within
# sqrt(nc) of that. The bound is taken per row from the CSV's own q dot.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"
paper_model

# check NAME: every row of $tmp/out.csv within the bound; prints the worst
# residual and its bound.
check() {
    awk -F, -v name="$1" '
        NR == 1 {
            for (i = 1; i <= NF; i++) {
                if ($i == "constraint_residual") c = i
                if ($i ~ /^d/) qd[++nq] = i   # the q dot columns
            }
            if (!c || !nq) { print name ": no constraint_residual or q dot columns" > "/dev/stderr"; exit 1 }
            next
        }
        {
            l1 = 0
            for (j = 1; j <= nq; j++) l1 += $(qd[j]) < 0 ? -$(qd[j]) : $(qd[j])
            bound = 2 * nq * 2.220446e-16 * sqrt(nc) * l1
            if ($c > bound) { printf "%s: row %d, t = %s: residual %g above %g\n", name, NR, $1, $c, bound > "/dev/stderr"; bad = 1; exit 1 }
            if ($c > worst) { worst = $c; wb = bound }
        }
        END { if (!bad) printf "%.2e m/s (bound there %.2e m/s)\n", worst, wb }' nc="$2" "$tmp/out.csv"
}

nc=$("$WSALL" --describe "$PAPER" | sed -n 's/.*, \([0-9]*\) constraint rows$/\1/p')
[ -n "$nc" ] || fail "--describe gives no constraint row count"

ws 0
w=$(check "paper run" "$nc") || fail "paper run: residual above the rounding bound"
ok "paper run: max |A q dot| $w"

# Integration error does not enter: a run at tolerances 1e6 times looser,
# with another stepper, stays at the same bound.
ws 0 --stepper rkf45 --rtol 1e-4 --atol 1e-6
w=$(check "loose tolerances" "$nc") || fail "rkf45 at rtol 1e-4: residual above the rounding bound"
ok "rkf45, rtol 1e-4: max |A q dot| $w"

# A plant that differs from the controller's model is still a model whose
# own A and S agree.
ws 0 --plant-param m_c=112.8 --goal-tol 0.01,0.02
w=$(check "mismatch" "$nc") || fail "--plant-param m_c=112.8: residual above the rounding bound"
ok "plant mismatch: max |A q dot| $w"
