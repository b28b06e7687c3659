#!/bin/sh
# GSL's implicit steppers (msbdf, rk4imp, bsimp) on the paper's run, with
# the Jacobian from the generated rhs_jacobian: each reaches the goal and
# agrees with rk8pd along the whole run; a model without rhs_jacobian is
# refused on one line.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"
paper_model

rtol=1e-10 atol=1e-12
steps() { sed -n 's/^  rhs evaluations:  [0-9]* (\([0-9]*\) steps.*/\1/p' "$tmp/err"; }
ws 0 --rtol $rtol --atol $atol
mv "$tmp/out.csv" "$tmp/rk8pd.csv"
n_ref=$(steps)

for s in msbdf rk4imp bsimp; do
    ws 0 --stepper $s --rtol $rtol --atol $atol
    grep -q "^  rhs evaluations:  .* Jacobians)$" "$tmp/err" || fail "--stepper $s: no Jacobian was evaluated"
    n=$(steps)
    set -- $(pose_error "$tmp/out.csv" 1.5 -0.4 0)
    lt "$1" 1e-6 && lt "$2" 1e-6 || fail "--stepper $s: final error $1 m, $2 rad"
    # Each step keeps its local error estimate within atol + rtol |y|. The
    # tracking loop contracts errors and the wheel angles only integrate the
    # contracted velocity errors, so no error grows once made: the global
    # error of a run is at most the sum of its local errors, and two runs
    # differ by at most (n + n_ref) (atol + rtol max|y_j|) in column j.
    # The issue asks, besides, for agreement to 1e-8 of each column's size.
    # Compared over every state column at every row.
    w=$(head -n 1 "$tmp/out.csv" | tr , '\n' | wc -l)
    paste -d, "$tmp/rk8pd.csv" "$tmp/out.csv" | awk -F, -v n="$((n + n_ref))" -v rtol=$rtol -v atol=$atol \
        -v nq="$(col "$tmp/out.csv" dx)" -v w="$w" -v s=$s '
        NR == 1 { for (j = 2; j < nq; j++) name[j] = $j; next }
        { for (j = 2; j < nq; j++) {
              d = $j - $(j + w); if (d < 0) d = -d
              a = $j < 0 ? -$j : $j
              if (d > dmax[j]) dmax[j] = d
              if (a > ymax[j]) ymax[j] = a } }
        END {
            bad = 0; worst = 0
            for (j = 2; j < nq; j++) {
                bound = n * (atol + rtol * ymax[j])
                rel = dmax[j] / (ymax[j] > 0 ? ymax[j] : 1)
                if (rel > worst) { worst = rel; wj = name[j]; wd = dmax[j]; wb = bound }
                if (dmax[j] > bound || rel > 1e-8) {
                    printf "%s: column %s differs from rk8pd by %.3g (bound %.3g, %.3g of its size)\n",
                           s, name[j], dmax[j], bound, rel; bad = 1 }
            }
            printf "%s: worst column %s, %.2g of its size (%.2g against the bound %.2g)\n", s, wj, worst, wd, wb
            exit bad
        }' >"$tmp/cmp" || { cat "$tmp/cmp" >&2; fail "--stepper $s disagrees with rk8pd"; }
    ok "--stepper $s: $n steps, goal error $1 m, $2 rad; $(cat "$tmp/cmp")"
done

# A model without rhs_jacobian (the hand-written unicycle) cannot give an
# implicit stepper its Jacobian: refused before anything is written.
WSBIN=$BUILD/tests/sim/wheelsim_unicycle WSARGS=
for s in msbdf rk4imp bsimp; do
    ws 2 --model unicycle --stepper $s --out "$tmp/never.csv"
    [ "$(wc -l <"$tmp/err")" -eq 1 ] || fail "--stepper $s on unicycle: $(cat "$tmp/err")"
    grep -q "^wheelsim: --stepper $s: model unicycle has no rhs_jacobian" "$tmp/err" || fail "refusal: $(cat "$tmp/err")"
    [ ! -e "$tmp/never.csv" ] || fail "--stepper $s on unicycle created its --out file"
done
ok "a model without rhs_jacobian: every implicit stepper refused on one line, exit 2, nothing written"
