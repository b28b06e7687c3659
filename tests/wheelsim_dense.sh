#!/bin/sh
# Dense output: rows interpolated between the steps the tolerances chose
# agree with --exact-output's rows, which end a step at every output time,
# for every model the planner accepts (the paper scenario), every model in
# free motion, HILARE over 6 s of free motion and under sampled (zero-order
# hold) torques; and at a fine --dt-out the dense run takes far fewer steps.
#
# The bound. Each run holds every step's local error to atol + rtol |y|
# (GSL's y control, per component), so each run's global error at a row is
# at most its number of steps times that where the flow does not amplify
# errors over the run (closed loop it contracts them; these open-loop runs
# last a few seconds at speeds below 2 m/s), and the interpolant adds at
# most one tolerance more (its estimate caps the steps; see runtime/sim/dense_output.c).
# So two runs of n1 and n2 steps differ by at most (n1 + n2 + 1) times
# atol + rtol * scale in each column, scale its largest magnitude over the
# run (a column that passes through zero keeps its absolute scale). The
# derived columns (qdot, tau, energy, mu) are smooth functions of the
# state and t, as accurate as it is up to their own scale. Row times must
# agree bit for bit: both runs write them as k * dt_out.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"

RTOL=1e-10
ATOL=1e-12

# steps ERR: the accepted steps the summary in ERR reports.
steps() { sed -n 's/^  rhs evaluations: *[0-9]* (\([0-9]*\) steps.*/\1/p' "$1"; }

# agree NAME ARGS...: run ARGS dense and with --exact-output; fail unless
# they agree within the bound above.
agree() {
    name=$1
    shift
    ws 0 --rtol $RTOL --atol $ATOL --exact-output "$@"
    mv "$tmp/out.csv" "$tmp/exact.csv"
    ne=$(steps "$tmp/err")
    ws 0 --rtol $RTOL --atol $ATOL "$@"
    nd=$(steps "$tmp/err")
    [ -n "$ne" ] && [ -n "$nd" ] || fail "$name: no step count in the summary"
    [ "$(rows "$tmp/out.csv")" -eq "$(rows "$tmp/exact.csv")" ] ||
        fail "$name: $(rows "$tmp/out.csv") dense rows, $(rows "$tmp/exact.csv") exact"
    worst=$(awk -F, -v n=$((ne + nd + 1)) -v rtol=$RTOL -v atol=$ATOL '
        function abs(v) { return v < 0 ? -v : v }
        NR == FNR { if (FNR == 1) { for (i = 1; i <= NF; i++) name[i] = $i; nf = NF; next }
                    for (i = 1; i <= NF; i++) { e[FNR, i] = $i; if (tolower($i) !~ /nan/ && abs($i) > s[i]) s[i] = abs($i) }
                    next }
        FNR == 1 { next }
        {   if ($1 != e[FNR, 1]) { printf "row %d: t %s, exact %s\n", FNR, $1, e[FNR, 1]; exit 1 }
            for (i = 2; i <= nf; i++) {
                if (tolower($i) ~ /nan/ || tolower(e[FNR, i]) ~ /nan/) {
                    if ((tolower($i) ~ /nan/) != (tolower(e[FNR, i]) ~ /nan/)) { printf "t %s: %s %s against %s\n", $1, name[i], $i, e[FNR, i]; exit 1 }
                    continue
                }
                r = abs($i - e[FNR, i]) / (n * (atol + rtol * s[i]))
                if (r > w) { w = r; wc = name[i]; wt = $1 }
            }
        }
        END { printf "%.3g %s %s\n", w, wc == "" ? "none" : wc, wt == "" ? "-" : wt }' "$tmp/exact.csv" "$tmp/out.csv") ||
        fail "$name: $worst"
    # shellcheck disable=SC2086
    set -- $worst
    lt "$1" 1 || fail "$name: $2 at t = $3 differs by $1 of the bound ($ne + $nd steps)"
    ok "$name: within $1 of the bound (worst $2 at t = $3), $nd steps against $ne"
}

for f in "$(dirname "$0")"/../models/*.toml; do
    m=$(basename "$f" .toml)
    # The models the planner accepts (wheelsim_models.sh checks the refusals).
    set +e
    "$WS" --model "$m" --exact-output --dt-out 4 >/dev/null 2>&1
    got=$?
    set -e
    if [ "$got" -eq 0 ]; then
        agree "$m paper scenario" --model "$m"
    else
        [ "$got" -eq 2 ] || fail "$m: the paper scenario exited $got"
    fi
    agree "$m free motion" --model "$m" --controller none --torque "$(repeat "$(ninputs "$m")" 0.05)" --tf 0.5
done
agree "hilare 6 s free motion" --controller none --torque 0.5,0.3 --tf 6
# A zero-order hold restarts the stepper at every sample: at 1 Hz the
# stretches between samples are long enough to interpolate in; at 50 Hz
# they are shorter than the interpolant's stencil, and the rows land.
agree "hilare free motion, 1 Hz hold" --controller none --torque 0.5,0.3 --tf 6 --control-rate 1
agree "hilare at 50 Hz control" --control-rate 50 --dt-out 0.005

# Fine output: the exact run ends a step at each of its 6000 rows; the dense
# run's steps are the tolerances' (42 for 6 s free motion at --dt-out 6),
# plus what the interpolant's error cap asks for.
ws 0 --controller none --torque 0.5,0.3 --tf 6 --dt-out 0.001 --exact-output
ne=$(steps "$tmp/err")
ws 0 --controller none --torque 0.5,0.3 --tf 6 --dt-out 0.001
nd=$(steps "$tmp/err")
[ $((nd * 10)) -le "$ne" ] || fail "--dt-out 0.001: dense $nd steps, exact $ne: not 10 times fewer"
ok "--dt-out 0.001: dense $nd steps, exact $ne"
