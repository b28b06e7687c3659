#!/bin/sh
# Bad input: each case exits 2 with exactly one line on stderr,
# "wheelsim: ..." naming the offending option or value, and writes no CSV.
# The cases name the frozen paper model's parameters and sizes, so they run
# that model (a later --model in a case overrides it).
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"

n=0
# Each line: a fragment the message must contain | the arguments.
while IFS='|' read -r frag args; do
    [ -n "$frag" ] || continue
    # shellcheck disable=SC2086
    set -- $args
    set +e
    "$WSALL" --model "$PAPER" "$@" >"$tmp/out" 2>"$tmp/err"
    got=$?
    set -e
    [ "$got" -eq 2 ] || { cat "$tmp/err" >&2; fail "wheelsim $args: exit $got, expected 2"; }
    [ "$(wc -l <"$tmp/err")" -eq 1 ] || { cat "$tmp/err" >&2; fail "wheelsim $args: not one line on stderr"; }
    grep -q '^wheelsim: ' "$tmp/err" || fail "wheelsim $args: message lacks the 'wheelsim: ' prefix"
    grep -qF -- "$frag" "$tmp/err" || fail "wheelsim $args: message '$(cat "$tmp/err")' does not name '$frag'"
    [ ! -s "$tmp/out" ] || fail "wheelsim $args: wrote to stdout"
    n=$((n + 1))
done <<'CASES'
--bogus|--bogus
--bogus|--bogus=3
unexpected argument 'extra'|extra
--tf needs a value|--tf
--help takes no value|--help=1
--model nosuch|--model nosuch
no parameter 'nosuch'|--param nosuch=1
no parameter 'm'|--plant-param m=1
'abc' is not a finite number|--param m_c=abc
'nan' is not a finite number|--param m_c=nan
'inf' is not a finite number|--param m_c=inf
'-inf' is not a finite number|--plant-param m_w=-inf
'1e999' is not a finite number|--param m_c=1e999
'' is not a finite number|--plant-param m_w=
--param m_c: expected NAME=VALUE|--param m_c
--tf 0: must be positive|--tf 0
--tf -4: must be positive|--tf -4
--tf abc: not a finite number|--tf abc
--tf 4s: not a finite number|--tf 4s
--duration 0|--duration 0
--duration nan|--duration nan
--duration 1e400|--duration 1e400
--rtol -1e-10|--rtol -1e-10
--rtol 0|--rtol 0
--rtol 1e-300|--rtol 1e-300
--rtol 2|--rtol 2
--atol 0|--atol 0
--atol inf|--atol inf
--dt-out 0|--dt-out 0
--dt-out -0.01|--dt-out -0.01
--dt-out 1e-12|--dt-out 1e-12
--control-rate 0|--control-rate 0
--control-rate -500|--control-rate -500
--control-rate nan|--control-rate nan
--control-rate 1e12|--control-rate 1e12
--path-gain 0|--path-gain 0
--path-gain -1|--path-gain -1
--kx -1|--kx -1
--ktheta nan|--ktheta nan
--kv 5: 1 values, expected 2|--kv 5
--kv 5,-1|--kv 5,-1
--ksigma -1|--ksigma -1
--ksigma inf|--ksigma inf
--from 1,2: 2 values, expected 3|--from 1,2
--to 1,2,3,4: 4 values, expected 3|--to 1,2,3,4
--from 1,x,3|--from 1,x,3
--from 1,,3|--from 1,,3
--to 1,2,nan|--to 1,2,nan
--init 1,2,3: 3 values, expected 9|--init 1,2,3
--init|--init 0,0,0,1.5,0,0,0,0,0,0
--torque 1: 1 values, expected 2|--controller none --torque 1
--controller none needs --torque|--controller none
--torque 1,2: only used with --controller none|--torque 1,2
--controller bogus|--controller bogus
--stepper euler|--stepper euler
--stepper rk2imp|--stepper rk2imp
--max-steps 0|--max-steps 0
--max-steps -5|--max-steps -5
--max-steps 1.5|--max-steps 1.5
--max-steps 99999999999999999999999|--max-steps 99999999999999999999999
--out: empty file name|--out=
--out /nonexistent-dir/x.csv: cannot open|--out /nonexistent-dir/x.csv
--out /dev/full: cannot write|--out /dev/full
--to 0,-1,0 --path-gain 1: the planned path has a cusp|--to 0,-1,0
--from and --to are at the same position|--to 0,0,1
CASES

[ "$n" -ge 60 ] || fail "only $n cases ran"
ok "$n bad inputs rejected with exit 2 and one error line"
