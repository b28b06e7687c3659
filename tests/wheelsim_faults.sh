#!/bin/sh
# Fault injection : hostile parameters and tolerances, a step
# limit, a full disk. Each must end with a clear message, the CSV rows so far
# intact, and the documented exit status (1 integration failure, 2 bad
# input), never a crash or a silent wrong result.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"
paper_model

# The step-limit check below compares rows byte for byte, which holds where
# every row is a landing: dense output fits the rows before a failure from
# the steps up to it alone, not from the steps after them as the good run
# does, so they differ in their last digits.
ws 0 --exact-output
cp "$tmp/out.csv" "$tmp/full.csv"

# expect_failure CAUSE [GOOD.csv]: exit 1 was checked by ws; the first line
# says when and why, the CSV is well formed, and, given the good run of the
# same physics, its rows are a byte-identical prefix of that run's.
expect_failure() {
    msg=$(head -n 1 "$tmp/err")
    printf '%s\n' "$msg" | grep -Eq "^wheelsim: integration failed at t = [0-9.e+-]+ s: .*($1)" ||
        fail "message '$msg' does not report '$1' with a time"
    n=$(rows "$tmp/out.csv")
    well_formed "$tmp/out.csv"
    if [ $# -gt 1 ]; then
        head -n "$((n + 1))" "$2" | cmp -s - "$tmp/out.csv" || fail "rows kept after '$1' differ from the good run's"
    fi
}

# NaN and infinite parameters are bad input, for plant and controller alike.
for bad in "--param m_c=nan" "--plant-param m_w=nan" "--param r=inf" "--param L=-inf" "--param d=1e999"; do
    # shellcheck disable=SC2086
    ws 2 $bad
    [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q "not a finite number" "$tmp/err" || fail "$bad: $(cat "$tmp/err")"
done
ok "NaN and infinite --param values: exit 2, one line"

# Beyond 1e12 no parameter is a physical quantity in SI units, and wheelgen
# refuses such a model file: wheelsim refuses the same values from --param,
# as bad input naming the parameter, before any integration.
for bad in "--param m_c=1e150" "--plant-param m_w=1e200" "--param r=1e300"; do
    # shellcheck disable=SC2086
    ws 2 $bad
    name=${bad#* }; name=${name%%=*}
    [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q "parameter $name = .* is absurd" "$tmp/err" || fail "$bad: $(cat "$tmp/err")"
done
ok "absurd --param values: exit 2, naming the parameter"

# At the largest accepted size the run is physics like any other: a
# platform of 1e12 kg (its yaw inertia I_c derived from it) follows the same
# plan under torques 1e12/94 times larger.
ws 0 --param m_c=1e12
set -- $(pose_error "$tmp/out.csv" 1.5 -0.4 0)
lt "$1" 1e-6 && lt "$2" 1e-6 || fail "m_c = 1e12: final error $1 m, $2 rad"
tau=$(awk -F, -v c="$(col "$tmp/out.csv" tau_right)" 'NR > 1 { a = $c < 0 ? -$c : $c; if (a > m) m = a } END { print m }' "$tmp/out.csv")
lt 1e11 "$tau" || fail "m_c = 1e12: peak torque only $tau N m"
rel=$(sed -n 's/.*J, \([^ ]*\) of the peak T.*/\1/p' "$tmp/err")
lt "$rel" 1e-8 || fail "m_c = 1e12: energy balance $rel"
ok "m_c = 1e12: goal reached ($1 m), peak torque $tau N m, energy balance $rel"

# Absurd tolerances: an rtol below double precision, or of 1 and more, is
# refused outright. An atol of 1e-300 on states that pass through 0 drives
# the step size down until it underflows (or the step limit stops it).
ws 2 --rtol 1e-300
grep -q -- "--rtol 1e-300" "$tmp/err" || fail "--rtol 1e-300: $(cat "$tmp/err")"
ws 2 --rtol 1e6
grep -q -- "--rtol 1e6" "$tmp/err" || fail "--rtol 1e6: $(cat "$tmp/err")"
ws 1 --rtol 1e-14 --atol 1e-300
expect_failure "step size underflowed|step limit"
lt 0 "$(rows "$tmp/out.csv")" || fail "--atol 1e-300: no rows kept"
ok "absurd tolerances: refused (exit 2) or stopped cleanly (exit 1, $(rows "$tmp/out.csv") rows kept)"

# The step limit, on the paper run: the rows are the good run's.
ws 1 --max-steps 50 --exact-output
expect_failure "step limit \(--max-steps 50\)" "$tmp/full.csv"
lt 0 "$(rows "$tmp/out.csv")" || fail "--max-steps 50: no rows kept"
ok "--max-steps 50: exit 1, $(rows "$tmp/out.csv") rows kept, identical to the good run's"

# A full disk: /dev/full accepts the open and fails the first flush.
ws 2 --out /dev/full
[ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q "^wheelsim: --out /dev/full: cannot write: " "$tmp/err" ||
    fail "/dev/full: $(cat "$tmp/err")"
ok "full disk: $(cat "$tmp/err")"

# The same for the linearization file, and for --linearize's matrices on a
# full standard output (the CSV itself goes to --out).
ws 2 --linearize-out /dev/full --out "$tmp/lin_run.csv"
[ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q "^wheelsim: --linearize-out /dev/full: cannot write: " "$tmp/err" ||
    fail "--linearize-out /dev/full: $(cat "$tmp/err")"
set +e
"$WS" --linearize 1 --out "$tmp/lin_run.csv" >/dev/full 2>"$tmp/err"
got=$?
set -e
[ "$got" -eq 2 ] && grep -q "^wheelsim: --linearize 1: cannot write to standard output" "$tmp/err" ||
    fail "--linearize to a full stdout: exit $got, $(cat "$tmp/err")"
ok "full disk under --linearize-out and --linearize: one line, exit 2"
