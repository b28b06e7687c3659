#!/bin/sh
# wheelsim --table: one run per row in one process, the same figures as one
# run each with the row's options, the same bytes however sliced, seeded
# draws, atomic trajectories, and bad tables and rows named on one line.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"
. "$(dirname "$0")/sweep_lib.sh"
M="--model $SWEEP_MODEL"

mc_table "$tmp/mc.csv" 12
# shellcheck disable=SC2086
ws 0 $M --table "$tmp/mc.csv" --no-timing --results "$tmp/serial.csv"
[ ! -s "$tmp/out.csv" ] || fail "--results FILE: something went to stdout"
[ "$(wc -l <"$tmp/serial.csv")" -eq 13 ] || fail "12 rows should give a header and 12 result rows"
st=$(col "$tmp/serial.csv" status)
[ "$(awk -F, -v c="$st" 'NR > 1 && $c == "reached"' "$tmp/serial.csv" | wc -l)" -eq 12 ] ||
    fail "every perturbed row should reach its goal: $(cut -d, -f"$st" "$tmp/serial.csv" | sort | uniq -c)"
ok "12 perturbed rows reached their goals"

# Slices in any order give the same rows, draws included.
# shellcheck disable=SC2086
ws 0 $M --table "$tmp/mc.csv" --no-timing --rows 8: --results "$tmp/b.csv"
# shellcheck disable=SC2086
ws 0 $M --table "$tmp/mc.csv" --no-timing --rows 1:7
cp "$tmp/out.csv" "$tmp/a.csv"
{ cat "$tmp/a.csv"; tail -n +2 "$tmp/b.csv"; } | cmp -s - "$tmp/serial.csv" ||
    fail "rows 1:7 and 8: differ from the whole table"
ok "slices 1:7 and 8: (run second to first) are the whole table's bytes"

# A row is the run its options make: its draw given as --param, its goal as
# --to, gives the trajectory and the figures of the row.
# The results name a drawn column by its parameter: row,run,NAME,NAME2,...
row=5
name=$(head -n 1 "$tmp/serial.csv" | cut -d, -f3)
name2=$(head -n 1 "$tmp/serial.csv" | cut -d, -f4)
drawn=$(awk -F, -v r=$((row + 1)) 'NR == r { print $3 }' "$tmp/serial.csv")
drawn2=$(awk -F, -v r=$((row + 1)) 'NR == r { print $4 }' "$tmp/serial.csv")
tox=$(awk -F, -v r=$((row + 1)) 'NR == r { print $4 }' "$tmp/mc.csv")
# shellcheck disable=SC2086
ws 0 $M --table "$tmp/mc.csv" --rows $row:$row --trajectories "$tmp/traj"
[ -f "$tmp/traj/mc00$row.csv" ] || fail "--trajectories: no $tmp/traj/mc00$row.csv"
[ -z "$(find "$tmp/traj" -name '.*')" ] || fail "--trajectories left a temporary file"
# shellcheck disable=SC2086
ws 0 $M --param "$name=$drawn" --param "$name2=$drawn2" --to "$tox,-0.4,0" --out "$tmp/single.csv"
cmp -s "$tmp/single.csv" "$tmp/traj/mc00$row.csv" || fail "row $row's trajectory is not the single run's"
rhs=$(sed -n 's/.*rhs evaluations: *\([0-9]*\).*/\1/p' "$tmp/err")
[ "$(awk -F, -v r=$((row + 1)) -v c="$(col "$tmp/serial.csv" rhs_evals)" 'NR == r { print $c }' "$tmp/serial.csv")" = "$rhs" ] ||
    fail "row $row's rhs_evals differ from the single run's $rhs"
ok "row $row = --param $name=$drawn --param $name2=$drawn2 --to $tox,-0.4,0: same CSV, same rhs evaluations"

# The draws follow the seed and the row's id, not the row's place.
# shellcheck disable=SC2086
ws 0 $M --table "$tmp/mc.csv" --no-timing --seed 7 --rows 1:2 --results "$tmp/seed7.csv"
[ "$(sed -n 2p "$tmp/seed7.csv" | cut -d, -f3)" != "$(sed -n 2p "$tmp/serial.csv" | cut -d, -f3)" ] ||
    fail "--seed 7 drew what --seed 0 drew"
[ "$(sed -n 2p "$tmp/serial.csv" | cut -d, -f3)" != "$(sed -n 3p "$tmp/serial.csv" | cut -d, -f3)" ] ||
    fail "rows 1 and 2 drew the same"
awk 'NR == 1 || NR == 3' "$tmp/mc.csv" >"$tmp/one.csv"
# shellcheck disable=SC2086
ws 0 $M --table "$tmp/one.csv" --no-timing --results "$tmp/one_res.csv"
[ "$(sed -n 2p "$tmp/one_res.csv" | cut -d, -f2-)" = "$(sed -n 3p "$tmp/serial.csv" | cut -d, -f2-)" ] ||
    fail "run mc002 drew otherwise as the first row of another table"
ok "draws change with --seed and the row, and follow the run id"

# Bad tables: one line naming the file, the line or the column; nothing run.
bad() {   # bad STATUS PATTERN ARGS...: exit STATUS, one stderr line matching PATTERN
    want=$1 pat=$2
    shift 2
    # shellcheck disable=SC2086
    ws "$want" $M "$@"
    [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q -- "$pat" "$tmp/err" ||
        fail "$*: expected one line matching '$pat', got: $(cat "$tmp/err")"
}
printf 'run,m_c,wheel_count\n1,90,3\n' >"$tmp/t1.csv"
bad 2 "t1.csv:1, column 'wheel_count': model .* has no parameter" --table "$tmp/t1.csv"
printf 'run,%s~normal(94)\n1,\n' "$name" >"$tmp/t2.csv"
bad 2 "t2.csv:1, column '$name~normal(94)': expected" --table "$tmp/t2.csv"
printf 'run,%s~uniform(5,1)\n1,\n' "$name" >"$tmp/t3.csv"
bad 2 "t3.csv:1, column '$name~uniform(5,1)': expected" --table "$tmp/t3.csv"
printf '\n\n' >"$tmp/t4.csv"
bad 2 "t4.csv: the table is empty" --table "$tmp/t4.csv"
printf 'run,%s\n' "$name" >"$tmp/t5.csv"
bad 2 "t5.csv: the table has a header but no rows" --table "$tmp/t5.csv"
bad 2 "--rows 12:13: .*mc.csv has 12 rows" --table "$tmp/mc.csv" --rows 12:13
bad 2 "--rows 13:: .*mc.csv has 12 rows" --table "$tmp/mc.csv" --rows 13:
bad 2 "--rows 3:2: expected" --table "$tmp/mc.csv" --rows 3:2
bad 2 "--out: not with --table" --table "$tmp/mc.csv" --out "$tmp/x.csv"
bad 2 "--rows: only used with --table" --rows 1:2
ok "unknown column, malformed distributions, empty tables, slices beyond the end: one line each"

# Bad rows: named in their result row; the other rows run; exit 2.
printf 'run,%s,to_x,kx\nok1,,1.2,\nneg,-1,,\nword,abc,,\nshort,1\ndrawn,,,-3\nok2,,1.3,\n' "$name" >"$tmp/rows.csv"
# shellcheck disable=SC2086
ws 2 $M --table "$tmp/rows.csv" --no-timing
[ ! -s "$tmp/err" ] || fail "bad rows printed on stderr: $(cat "$tmp/err")"
st=$(col "$tmp/out.csv" status)
rs=$(col "$tmp/out.csv" reason)
[ "$(cut -d, -f"$st" "$tmp/out.csv" | tr '\n' ' ')" = "status reached bad bad bad bad reached " ] ||
    fail "statuses: $(cut -d, -f"$st" "$tmp/out.csv" | tr '\n' ' ')"
check_reason() {   # check_reason ROW PATTERN
    sed -n "$(($1 + 1))p" "$tmp/out.csv" | cut -d, -f"$rs"- | grep -q -- "$2" ||
        fail "row $1's reason does not match '$2': $(sed -n "$(($1 + 1))p" "$tmp/out.csv")"
}
check_reason 2 "rows.csv:3 (row 2), column $name=-1: .*positive"
check_reason 3 "rows.csv:4 (row 3), column '$name': 'abc' is not a finite number"
check_reason 4 "rows.csv:5 (row 4): 2 cells, but the header has 4 columns"
check_reason 5 "rows.csv:6 (row 5), column 'kx': -3: gains must be non-negative"
ok "a value out of bounds, a word, a short row, a negative gain: bad rows, named; the others reached"

# A spreadsheet's byte order mark before the header is no part of its name.
printf '\357\273\277run,%s\nbom,%s\n' "$name" "$drawn" >"$tmp/bom.csv"
# shellcheck disable=SC2086
ws 0 $M --table "$tmp/bom.csv" --no-timing
grep -q "^1,bom,$drawn,reached," "$tmp/out.csv" || fail "a table after a byte order mark: $(cat "$tmp/err" "$tmp/out.csv")"
ok "a UTF-8 byte order mark before the header is skipped"

# --mu is a row's refusal: status refused, exit 3.
# shellcheck disable=SC2086
ws 3 $M --table "$tmp/one.csv" --no-timing --mu 0.001
grep -q ',refused,.*--mu 0.001: the run needs mu_req' "$tmp/out.csv" || fail "--mu 0.001: $(cat "$tmp/out.csv")"
ok "a row that needs more friction than --mu is refused, exit 3"

# --results cannot be opened: one line, exit 2, nothing written.
# shellcheck disable=SC2086
ws 2 $M --table "$tmp/one.csv" --results "$tmp/no/such/dir/r.csv"
grep -q "^wheelsim: --results $tmp/no/such/dir/r.csv: cannot open" "$tmp/err" || fail "$(cat "$tmp/err")"

# --results naming a pipe (or a device) writes into it: a rename over it
# would replace it with a regular file.
mkfifo "$tmp/pipe"
cat "$tmp/pipe" >"$tmp/piped.csv" &
reader=$!
# shellcheck disable=SC2086
ws 0 $M --table "$tmp/one.csv" --no-timing --results "$tmp/pipe"
# The reader ends at the writer's close; one left waiting on a replaced pipe
# is stopped.
if [ ! -p "$tmp/pipe" ]; then
    kill "$reader" 2>/dev/null || true
    fail "--results PIPE: the pipe was replaced by a file"
fi
wait "$reader"
cmp -s "$tmp/piped.csv" "$tmp/one_res.csv" || fail "--results PIPE: the pipe did not carry the results"
ok "--results into a pipe writes through it and leaves it a pipe"

# A row refused before its draws shows no draw, not the row before's.
printf 'run,%s~uniform(%s,%s)\nfirst,\nlong,,\n' "$name" "$drawn" "$(awk -v d="$drawn" 'BEGIN { print d * 1.01 }')" >"$tmp/draw_bad.csv"
# shellcheck disable=SC2086
ws 2 $M --table "$tmp/draw_bad.csv" --no-timing
[ -n "$(sed -n 2p "$tmp/out.csv" | cut -d, -f3)" ] || fail "row 1 shows no draw"
[ -z "$(sed -n 3p "$tmp/out.csv" | cut -d, -f3)" ] ||
    fail "the long row shows a draw it never made: $(sed -n 3p "$tmp/out.csv")"
ok "a row refused before its draws shows none"

# A miss is a row's status and the table's exit status 3: a plant half
# again as heavy, without feedback.
heavy=$(awk -v n="$name" '$1 == n { print 1.5 * $2; exit }' "$tmp/describe")
printf 'run,plant.%s,kx,ky,ktheta,kv1,kv2\nslack,%s,0,0,0,0,0\n' "$name" "$heavy" >"$tmp/miss.csv"
# shellcheck disable=SC2086
ws 3 $M --table "$tmp/miss.csv" --no-timing
grep -q ',missed,.*missed the goal by' "$tmp/out.csv" || fail "zero gains should miss: $(cat "$tmp/out.csv")"
ok "a heavier plant without feedback gains missed its goal: status missed, exit 3"
