#!/bin/sh
# Integration failure: forced through the unicycle test model,
# whose reduced mass matrix is zero past x = fail_x. wheelsim must say at
# what time it failed, keep every row computed before then, exactly as an
# unfailed run writes them, and exit 1.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"

WSBIN=$BUILD/tests/sim/wheelsim_unicycle
[ -x "$WSBIN" ] || fail "$WSBIN not built"

# Rows byte for byte as the unfailed run's hold where every row is a
# landing (--exact-output): dense output fits the rows just before a
# failure from the steps up to it alone, not also from the steps after
# them as the unfailed run does, so their last digits differ. The dense
# run keeps every row before the failure all the same.
ws 0 --model unicycle --exact-output
cp "$tmp/out.csv" "$tmp/full.csv"
lt 0.5 "$(last "$tmp/full.csv" x)" || fail "the unfailed run never passes x = 0.5"

for out in stdout file dense; do
    if [ "$out" = file ]; then
        ws 1 --model unicycle --plant-param fail_x=0.5 --out "$tmp/failed.csv" --exact-output
        csv=$tmp/failed.csv
    elif [ "$out" = dense ]; then
        ws 1 --model unicycle --plant-param fail_x=0.5
        csv=$tmp/out.csv
    else
        ws 1 --model unicycle --plant-param fail_x=0.5 --exact-output
        csv=$tmp/out.csv
    fi
    msg=$(head -n 1 "$tmp/err")
    t=$(printf '%s\n' "$msg" | sed -n 's/^wheelsim: integration failed at t = \([^ ]*\) s: the reduced mass matrix.*/\1/p')
    [ -n "$t" ] || fail "($out) first line is '$msg'"
    n=$(printf '%s\n' "$msg" | sed -n 's/.*; \([0-9]*\) rows kept in .*/\1/p')
    [ "$n" = "$(rows "$csv")" ] || fail "($out) message says $n rows, the CSV has $(rows "$csv")"
    lt 0 "$t" && lt "$t" 4 || fail "($out) failure time $t outside the run"
    well_formed "$csv"
    # Every row is the unfailed run's row, byte for byte, and none is missing:
    # the last one lies within one output interval before the failure time.
    if [ "$out" != dense ]; then
        head -n "$((n + 1))" "$tmp/full.csv" | cmp -s - "$csv" || fail "($out) the kept rows differ from the unfailed run's"
    fi
    tl=$(last "$csv" t)
    awk -v a="$tl" -v b="$t" 'BEGIN { exit !(a <= b && b - a < 0.01) }' || fail "($out) last row at $tl, failure at $t"
    ok "($out) failed at t = $t s with $n rows kept$([ "$out" = dense ] || echo ", identical to the unfailed run's")"
done
