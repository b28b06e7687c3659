#!/bin/sh
# scripts/plot draws every figure of a wheelsim run, names the model in every
# title, adds caption notes only where a captions file gives them, finds
# columns by name (not position), animates on request, and refuses a
# missing or malformed input with one line, leaving no partial figure.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"
paper_model

plot=$(dirname "$0")/../scripts/plot
png=$(printf '\211PNG')

# expect_figures DIR LOG FIGURES: each figure exists with its format's magic
# bytes, nothing else is in DIR, and the log names each with a title that
# names the model.
expect_figures() {
    d=$1
    log=$2
    shift 2
    for f in "$@"; do
        [ -s "$d/$f" ] || fail "no $f"
        case $f in
            *.png) [ "$(head -c 4 "$d/$f")" = "$png" ] || fail "$f is not a PNG" ;;
            *.gif) head -c 6 "$d/$f" | grep -Eq '^GIF8[79]a$' || fail "$f is not a GIF" ;;
        esac
        grep -q "^  $f: .*, model $PAPER" "$log" || fail "$f: no title naming the model in: $(cat "$log")"
    done
    [ "$(ls "$d" | wc -l)" -eq $# ] || fail "expected $# files, got: $(ls "$d")"
}

ws 0 --footprint "$tmp/fp.csv"
csv=$tmp/run.csv
mv "$tmp/out.csv" "$csv"

# The figures follow the model: one per wheel (as --describe lists them)
# and per input, the steering angles if it has any.
"$WSALL" --describe "$PAPER" >"$tmp/desc"
wheels=$(sed -n 's/^wheels ([0-9]*)://p' "$tmp/desc" | tr ',' '\n' | awk '{ print $1 }')
inputs=$(sed -n 's/^inputs tau ([^)]*)://p' "$tmp/desc")
figures="path.png x.png y.png theta.png"
for w in $wheels; do figures="$figures wheel_$w.png"; done
figures="$figures wheel_speeds.png"
! grep -q "steered by\| steerable" "$tmp/desc" || figures="$figures steering.png"
figures="$figures torques.png"
for t in $inputs; do figures="$figures torque_${t#tau_}.png"; done
figures="$figures error.png residual.png"

# shellcheck disable=SC2086
"$plot" "$csv" "$tmp/fp.csv" "$tmp/fig" >"$tmp/log" 2>&1 || { cat "$tmp/log" >&2; fail "scripts/plot failed"; }
# shellcheck disable=SC2086
expect_figures "$tmp/fig" "$tmp/log" $figures
! grep -q "Fig\." "$tmp/log" || fail "figure numbers without a captions file: $(grep "Fig\." "$tmp/log")"
ok "$(echo $figures | wc -w) PNGs, each titled with the model, no figure numbers: $figures"

# Captions: the note goes into its figure's title only. The file is made
# here; models/*.captions are checked below.
printf '# notes\npath.png  paper Fig. 2\n\nx.png paper Fig. 3 # and a comment\n' >"$tmp/caps"
"$plot" --animate --captions "$tmp/caps" "$csv" "$tmp/fp.csv" "$tmp/figc" >"$tmp/log" 2>&1 ||
    { cat "$tmp/log" >&2; fail "scripts/plot --animate --captions failed"; }
# shellcheck disable=SC2086
expect_figures "$tmp/figc" "$tmp/log" $figures motion.gif
grep -q "^  path.png: .*, model $PAPER (paper Fig. 2)\$" "$tmp/log" &&
    grep -q "^  x.png: .*, model $PAPER (paper Fig. 3)\$" "$tmp/log" &&
    [ "$(grep -c "Fig\." "$tmp/log")" -eq 2 ] || fail "caption notes: $(cat "$tmp/log")"
# The animation: at most 100 frames, the first and last output rows among them.
frames=$(sed -n 's/^  motion.gif: .*, \([0-9]*\) frames$/\1/p' "$tmp/log")
[ -n "$frames" ] && [ "$frames" -le 100 ] && [ "$frames" -ge 2 ] || fail "motion.gif: '$frames' frames"
ok "captions reach only their figures; motion.gif is a GIF of $frames frames"

# A replay has no reference (NaN columns): no posture-error figure.
ws 0 --inputs "$csv" --hold --footprint "$tmp/fpr.csv"
"$plot" "$tmp/out.csv" "$tmp/fpr.csv" "$tmp/figr" >"$tmp/log" 2>&1 || { cat "$tmp/log" >&2; fail "scripts/plot failed on a replay"; }
[ -s "$tmp/figr/path.png" ] && [ ! -e "$tmp/figr/error.png" ] || fail "replay figures: $(ls "$tmp/figr")"
ok "a replay without reference gets no posture-error figure"

# Columns by name: the same data with its columns reversed gives the same
# figures, byte for byte.
awk -F, -v OFS=, '{ for (i = NF; i > 1; i--) printf "%s,", $i; print $1 }' "$csv" >"$tmp/rev.csv"
"$plot" "$tmp/rev.csv" "$tmp/fp.csv" "$tmp/fig2" >/dev/null 2>&1 || fail "scripts/plot failed on reordered columns"
for f in $figures; do
    cmp -s "$tmp/fig/$f" "$tmp/fig2/$f" || fail "$f changed when the columns moved"
done
ok "columns are found by header name"

# Every captions file in models/ belongs to a model and names only figures
# of that model's default run.
top=$(dirname "$0")/..
for c in "$top"/models/*.captions; do
    [ -e "$c" ] || continue
    name=$(basename "$c" .captions)
    [ -f "$top/models/$name.toml" ] || fail "$c: no models/$name.toml"
    "$WS" --model "$name" --out "$tmp/m.csv" --footprint "$tmp/m.fp" 2>"$tmp/err" || { cat "$tmp/err" >&2; fail "$name: default run failed"; }
    "$plot" --captions "$c" "$tmp/m.csv" "$tmp/m.fp" "$tmp/figm" >"$tmp/log" 2>&1 || { cat "$tmp/log" >&2; fail "$c refused"; }
    n=$(grep -cv '^[[:space:]]*\(#.*\)\?$' "$c")
    [ "$(grep -c "^  .*, model $name (.*)\$" "$tmp/log")" -eq "$n" ] || fail "$c: not $n notes in: $(cat "$tmp/log")"
    ok "$c: $n notes, each in its figure's title"
done

# refuse FRAGMENT ARGS...: scripts/plot exits non-zero with one line naming
# FRAGMENT, and writes no figure into $tmp/f.
refuse() {
    frag=$1
    shift
    rm -rf "$tmp/f"
    if "$plot" "$@" >"$tmp/pout" 2>"$tmp/perr"; then fail "scripts/plot $* succeeded"; fi
    [ "$(wc -l <"$tmp/perr")" -eq 1 ] || { cat "$tmp/perr" >&2; fail "scripts/plot $*: not one error line"; }
    grep -qF -- "$frag" "$tmp/perr" || fail "scripts/plot $*: '$(cat "$tmp/perr")' lacks '$frag'"
    [ ! -e "$tmp/f" ] || [ -z "$(ls "$tmp/f")" ] || fail "scripts/plot $*: left $(ls "$tmp/f")"
}
fp=$tmp/fp.csv
refuse "$tmp/none.csv: no such readable file" "$tmp/none.csv" "$fp" "$tmp/f"
: >"$tmp/empty.csv"
refuse "empty file" "$tmp/empty.csv" "$fp" "$tmp/f"
head -n 1 "$csv" >"$tmp/header.csv"
refuse "a header but no rows" "$tmp/header.csv" "$fp" "$tmp/f"
sed '5s/,[^,]*$//' "$csv" >"$tmp/short.csv"
fields=$(head -n 1 "$csv" | tr , '\n' | wc -l)
refuse "short.csv:5: $((fields - 1)) fields, the header has $fields" "$tmp/short.csv" "$fp" "$tmp/f"
sed '7s/^[^,]*,[^,]*,/0.06,abc,/' "$csv" >"$tmp/word.csv"
refuse "word.csv:7: field 2 (abc) is not a number" "$tmp/word.csv" "$fp" "$tmp/f"
sed '1s/,theta,/,heading,/' "$csv" >"$tmp/nocol.csv"
refuse "no column 'theta'" "$tmp/nocol.csv" "$fp" "$tmp/f"
refuse "usage" "$csv" "$tmp/f"
refuse "usage" --captions
ok "missing, empty, truncated, non-numeric and incomplete CSVs refused"

refuse "$tmp/nofp.csv: no such readable file" "$csv" "$tmp/nofp.csv" "$tmp/f"
refuse "run.csv:1: not a wheelsim footprint" "$csv" "$csv" "$tmp/f"
sed '9s/,wheel,/,tyre,/; 9s/,outline,/,tyre,/' "$fp" >"$tmp/part.csv"
refuse "part.csv:9: unknown part tyre" "$csv" "$tmp/part.csv" "$tmp/f"
sed '10s/,[^,]*$//' "$fp" >"$tmp/fshort.csv"
refuse "fshort.csv:10: 6 fields, expected 7" "$csv" "$tmp/fshort.csv" "$tmp/f"
# The footprint of another run: its blocks are not at the CSV's times.
ws 0 --dt-out 0.02 --footprint "$tmp/other.csv"
refuse "not the same run" "$csv" "$tmp/other.csv" "$tmp/f"
ok "missing, foreign, malformed and mismatched footprints refused"

printf 'path.png\n' >"$tmp/c1"
refuse "c1:1: expected a figure name and its note" --captions "$tmp/c1" "$csv" "$fp" "$tmp/f"
printf '# x\nwheel_nowhere.png paper Fig. 9\n' >"$tmp/c2"
refuse "c2:2: wheel_nowhere.png is not a figure of this run" --captions "$tmp/c2" "$csv" "$fp" "$tmp/f"
printf 'x.png a\nx.png b\n' >"$tmp/c3"
refuse "c3:2: x.png has a note already" --captions "$tmp/c3" "$csv" "$fp" "$tmp/f"
refuse "$tmp/c4: no such readable file" --captions "$tmp/c4" "$csv" "$fp" "$tmp/f"
ok "malformed captions refused, naming the line"

# Every model with steering coordinates (a steerable wheel, as --describe
# lists them) gets its steering figure, with one curve per coordinate
# between theta and the wheel angles in the CSV: a short open-loop run each.
for model in $("$WS" --list-models | cut -f1); do
    "$WS" --describe "$model" | grep -q "^wheels.* steerable" || continue
    torque=$(repeat "$(ninputs "$model")" 0.1)
    "$WS" --model "$model" --controller none --torque "$torque" --duration 0.5 --footprint "$tmp/sfp.csv" \
        --out "$tmp/s.csv" 2>"$tmp/err" || { cat "$tmp/err" >&2; fail "$model: open-loop run failed"; }
    rm -rf "$tmp/sfig"
    "$plot" "$tmp/s.csv" "$tmp/sfp.csv" "$tmp/sfig" >"$tmp/log" 2>&1 || { cat "$tmp/log" >&2; fail "$model: scripts/plot failed"; }
    [ -s "$tmp/sfig/steering.png" ] || fail "$model: no steering.png: $(ls "$tmp/sfig")"
    ok "$model: steering.png drawn"
done
