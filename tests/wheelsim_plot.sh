#!/bin/sh
# scripts/plot draws every figure from a wheelsim CSV, finds columns by name
# (not position), and refuses a missing or malformed CSV with one line.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"
# The figures named below are the paper model's (two wheels, a castor).
paper_model

plot=$(dirname "$0")/../scripts/plot
ws 0
csv=$tmp/run.csv
mv "$tmp/out.csv" "$csv"

figures="path x y theta wheel_right wheel_left beta torques torque_right torque_left error"
"$plot" "$csv" "$tmp/fig" >"$tmp/log" 2>&1 || { cat "$tmp/log" >&2; fail "scripts/plot failed"; }
png=$(printf '\211PNG')
for f in $figures; do
    [ -s "$tmp/fig/$f.png" ] || fail "no $f.png"
    [ "$(head -c 4 "$tmp/fig/$f.png")" = "$png" ] || fail "$f.png is not a PNG"
done
[ "$(ls "$tmp/fig" | wc -l)" -eq 11 ] || fail "expected 11 files, got: $(ls "$tmp/fig")"
ok "11 PNGs: $figures"

# A replay has no reference (NaN columns): no posture-error figure.
ws 0 --inputs "$csv" --hold
"$plot" "$tmp/out.csv" "$tmp/figr" >"$tmp/log" 2>&1 || { cat "$tmp/log" >&2; fail "scripts/plot failed on a replay"; }
[ -s "$tmp/figr/path.png" ] && [ ! -e "$tmp/figr/error.png" ] || fail "replay figures: $(ls "$tmp/figr")"
ok "a replay without reference gets no posture-error figure"

# Columns by name: the same data with its columns reversed gives the same
# figures, byte for byte.
awk -F, -v OFS=, '{ for (i = NF; i > 1; i--) printf "%s,", $i; print $1 }' "$csv" >"$tmp/rev.csv"
"$plot" "$tmp/rev.csv" "$tmp/fig2" >/dev/null 2>&1 || fail "scripts/plot failed on reordered columns"
for f in $figures; do
    cmp -s "$tmp/fig/$f.png" "$tmp/fig2/$f.png" || fail "$f.png changed when the columns moved"
done
ok "columns are found by header name"

# refuse FRAGMENT ARGS...: scripts/plot exits non-zero with one line naming FRAGMENT.
refuse() {
    frag=$1
    shift
    if "$plot" "$@" >"$tmp/pout" 2>"$tmp/perr"; then fail "scripts/plot $* succeeded"; fi
    [ "$(wc -l <"$tmp/perr")" -eq 1 ] || { cat "$tmp/perr" >&2; fail "scripts/plot $*: not one error line"; }
    grep -qF -- "$frag" "$tmp/perr" || fail "scripts/plot $*: '$(cat "$tmp/perr")' lacks '$frag'"
}
refuse "$tmp/none.csv: no such readable file" "$tmp/none.csv" "$tmp/f"
: >"$tmp/empty.csv"
refuse "empty file" "$tmp/empty.csv" "$tmp/f"
head -n 1 "$csv" >"$tmp/header.csv"
refuse "a header but no rows" "$tmp/header.csv" "$tmp/f"
sed '5s/,[^,]*$//' "$csv" >"$tmp/short.csv"
fields=$(head -n 1 "$csv" | tr , '\n' | wc -l)
refuse "short.csv:5: $((fields - 1)) fields, the header has $fields" "$tmp/short.csv" "$tmp/f"
sed '7s/^[^,]*,[^,]*,/0.06,abc,/' "$csv" >"$tmp/word.csv"
refuse "word.csv:7: field 2 (abc) is not a number" "$tmp/word.csv" "$tmp/f"
sed '1s/,theta,/,heading,/' "$csv" >"$tmp/nocol.csv"
refuse "no column 'theta'" "$tmp/nocol.csv" "$tmp/f"
refuse "usage" "$csv"
ok "missing, empty, truncated, non-numeric and incomplete CSVs refused"
