#!/bin/sh
# wheelsim --linearize T and --linearize-out FILE: the plant's A = df/dx and
# B = df/dtau about the reference at T, labelled; the same numbers along the
# whole run; and one-line refusals of a bad T. Checks hold for any model the
# planner plans for: they use only what the CSVs and the matrices say.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"
paper_model

T=2.5
ws 0 --linearize $T --out "$tmp/run.csv" --linearize-out "$tmp/lin.csv"
mv "$tmp/out.csv" "$tmp/mat.txt"
run=$tmp/run.csv lin=$tmp/lin.csv mat=$tmp/mat.txt
well_formed "$run"
well_formed "$lin"
[ "$(rows "$lin")" -eq "$(rows "$run")" ] || fail "--linearize-out has $(rows "$lin") rows, the CSV $(rows "$run")"
cut -d, -f1 "$run" | cmp -s - "$(cut -d, -f1 "$lin" >"$tmp/t"; echo "$tmp/t")" || fail "--linearize-out rows are not at the CSV's times"
ok "--linearize-out: one row per output row, at the same times"

# The state names (in model order) and input names, from the CSV header: the
# columns between t and the first d<name>, and between the last d<name> and x_ref.
states=$(head -n 1 "$run" | tr , '\n' | awk 'NR > 1 && /^d/ { exit } NR > 1 { print }')
nq=$(head -n 1 "$run" | tr , '\n' | grep -c '^d')
inputs=$(head -n 1 "$run" | tr , '\n' | awk -v nq="$nq" '/^d/ { n++; next } n == nq && $0 == "x_ref" { exit } n == nq { print }')
nx=$(echo "$states" | wc -l)
nt=$(echo "$inputs" | wc -l)
expected="t,$(echo $states $inputs | tr ' ' ,)"
for r in $states; do for c in $states; do expected="$expected,A($r;$c)"; done; done
for r in $states; do for c in $inputs; do expected="$expected,B($r;$c)"; done; done
[ "$(head -n 1 "$lin")" = "$expected" ] || fail "--linearize-out header is $(head -n 1 "$lin")"
ok "--linearize-out header: t, x*, tau*, A(r;c) and B(r;k) row-major ($nx states, $nt inputs)"

# The printed matrices: labelled rows and columns, the time asked for.
grep -q "^linearization of $PAPER at t = $T s, about the reference" "$mat" || fail "no title line: $(head -n 1 "$mat")"
block() {   # block A|B: the matrix as "row col value" lines, checking its labels
    awk -v which="$1" -v cols="$2" -v rows="$3" '
        BEGIN { nc = split(cols, cn, " "); nr = split(rows, rn, " ") }
        $1 == which && $2 == "=" { on = 1; next }
        on == 1 { for (j = 1; j <= nc; j++) if ($j != cn[j]) { print "bad column " j ": " $j > "/dev/stderr"; exit 1 }
                  if (NF != nc) { print "bad header" > "/dev/stderr"; exit 1 }
                  on = 2; i = 0; next }
        on == 2 { i++; if ($1 != rn[i] || NF != nc + 1) { print "bad row " i ": " $0 > "/dev/stderr"; exit 1 }
                  for (j = 1; j <= nc; j++) print $1, cn[j], $(j + 1)
                  if (i == nr) exit }' "$mat"
}
block A "$(echo $states)" "$(echo $states)" >"$tmp/A" || fail "the A block is mislabelled"
block B "$(echo $inputs)" "$(echo $states)" >"$tmp/B" || fail "the B block is mislabelled"
[ "$(wc -l <"$tmp/A")" -eq $((nx * nx)) ] && [ "$(wc -l <"$tmp/B")" -eq $((nx * nt)) ] ||
    fail "A has $(wc -l <"$tmp/A") entries, B $(wc -l <"$tmp/B")"
ok "printed A ($nx x $nx) and B ($nx x $nt) with row and column names"

# The printed numbers are the --linearize-out row at T, to their 11 printed
# digits (half a unit in the 10th decimal of the mantissa: 5e-11 relative).
row=$(awk -F, -v t=$T 'NR > 1 && $1 == t { print NR; exit }' "$lin")
[ -n "$row" ] || fail "no --linearize-out row at t = $T"
for M in A B; do
    awk -v M=$M -v row="$row" -v lin="$lin" '
        BEGIN { FS = ","; while ((getline line < lin) > 0) { n++; if (n == 1) h = line; if (n == row) r = line }
                nf = split(h, hn, ","); split(r, rv, ","); for (j = 1; j <= nf; j++) v[hn[j]] = rv[j]; FS = " " }
        { key = M "(" $1 ";" $2 ")"; if (!(key in v)) { print "no column " key; exit 1 }
          d = $3 - v[key]; if (d < 0) d = -d; a = v[key] < 0 ? -v[key] : v[key]
          if (d > 5e-11 * a + 1e-300) { print key ": printed " $3 ", CSV " v[key]; exit 1 } }' "$tmp/$M" >&2 ||
        fail "printed $M differs from --linearize-out at t = $T"
done
ok "printed A and B equal the --linearize-out row at t = $T"

# What any wheeled robot's rhs must show: it never depends on the world
# position (columns x and y of A vanish), and the torques reach only the
# velocities (the q rows of B vanish: qdot = S(q) nu).
awk '$2 == "x" || $2 == "y" { if ($3 != 0) { print "A(" $1 ";" $2 ") = " $3; exit 1 } }' "$tmp/A" >&2 ||
    fail "A depends on the world position"
echo "$states" | head -n "$nq" >"$tmp/qnames"
awk 'NR == FNR { q[$1] = 1; next } ($1 in q) && $3 != 0 { print "B(" $1 ";" $2 ") = " $3; exit 1 }' \
    "$tmp/qnames" "$tmp/B" >&2 || fail "a torque reaches a coordinate directly"
ok "A has no x or y column, B no q rows: translation invariance, qdot = S(q) nu"

# x* is the reference: its posture is the plan's (the CSV's x_ref, y_ref,
# theta_ref at the same time, the same evaluation), and the exact-model run,
# which tracks the plan, stays on it: every state within d of x*, d far below
# the 1e-6 the paper run is held to at its goal. tau* is the feedforward
# torque; the run applies it plus feedback terms proportional to d, so the
# two agree to far better than the 1e-6 of the peak torque required here,
# where a torque for another time or state is off by order one.
# With the velocities qdot = S(q) nu linear in nu, A's block d(qdot)/d(nu)
# is S(q*), and S(q*) nu* is the run's qdot to within d times the size of S
# and of its q-derivatives (both bounded by the largest |A| entry) and nu*.
awk -v row="$row" -v run="$run" -v nx="$nx" -v nt="$nt" -v nq="$nq" -v A="$tmp/A" '
    BEGIN {
        FS = ","
        while ((getline line < run) > 0) {
            n++; if (n == 1) h = line; if (n == row) r = line
            if (n > 1) { split(line, f, ","); for (k = 1; k <= nt; k++) { a = f[1 + nx + nq + k]; if (a < 0) a = -a; if (a > peak) peak = a } }
        }
        nf = split(h, hn, ","); split(r, rv, ","); for (j = 1; j <= nf; j++) v[hn[j]] = rv[j]
        FS = " "
        while ((getline line < A) > 0) { split(line, ent, " "); a_[ent[1], ent[2]] = ent[3]; ae = ent[3] < 0 ? -ent[3] : ent[3]; if (ae > amax) amax = ae }
        FS = ","
    }
    NR == 1 { for (j = 1; j <= NF; j++) name[j] = $j; next }
    NR == row {
        if ($2 != v["x_ref"] || $3 != v["y_ref"] || $4 != v["theta_ref"]) { print "x* posture " $2 "," $3 "," $4 " is not the plan"; exit 1 }
        d = 0; numax = 0
        for (j = 2; j <= nx + 1; j++) { e = $j - rv[j]; if (e < 0) e = -e; if (e > d) d = e }
        for (j = nq + 2; j <= nx + 1; j++) { u = $j < 0 ? -$j : $j; if (u > numax) numax = u }
        if (!(d < 1e-9)) { print "the run is " d " off x*"; exit 1 }
        for (k = 1; k <= nt; k++) {
            e = $(nx + 1 + k) - v[name[nx + 1 + k]]; if (e < 0) e = -e
            if (!(e <= 1e-6 * peak)) { print "tau* " name[nx + 1 + k] " = " $(nx + 1 + k) ", the run applies " v[name[nx + 1 + k]]; exit 1 }
        }
        for (i = 2; i <= nq + 1; i++) {
            s = 0; sz = 0
            for (j = nq + 2; j <= nx + 1; j++) { s += a_[name[i], name[j]] * $j; sz += (a_[name[i], name[j]] < 0 ? -1 : 1) * a_[name[i], name[j]] * ($j < 0 ? -$j : $j) }
            want = v["d" name[i]]; e = s - want; if (e < 0) e = -e
            bound = 2 * amax * (1 + numax) * d * (nx - nq) + 1e-9 * sz + 1e-300
            if (!(e <= bound)) { print "S(q*) nu* = " s " for d" name[i] ", the run has " want " (bound " bound ")"; exit 1 }
        }
        printf "%.2g\n", d
    }' "$lin" >"$tmp/d" || { cat "$tmp/d" >&2; fail "x* or tau* is not the reference"; }
ok "x* is the plan's posture, the run is $(cat "$tmp/d") off it, tau* is its torque, S(q*) nu* its qdot"

# Without a plan (a replayed input history) the linearization is about the
# run itself: x* and tau* are the run's state and torque at T, exactly.
torque=$(echo "$inputs" | awk '{ printf "%s%g", (NR > 1 ? "," : ""), NR * 0.5 }')
{ echo "t,$(echo $inputs | tr ' ' ,)"; echo "0,$torque"; echo "2,$torque"; } >"$tmp/inputs.csv"
ws 0 --inputs "$tmp/inputs.csv" --linearize 1 --out "$tmp/open.csv"
grep -q "^linearization of $PAPER at t = 1 s, about the run's own state" "$tmp/out.csv" || fail "open loop: $(head -n 1 "$tmp/out.csv")"
x1=$(awk -F, -v nx="$nx" '$1 == 1 { for (j = 2; j <= nx + 1; j++) printf " %.10e", $j; exit }' "$tmp/open.csv")
xs=$(sed -n 's/^x\* =//p' "$tmp/out.csv" | tr -d , | awk '{ for (j = 2; j <= NF; j += 2) printf " %s", $j }')
[ "$x1" = "$xs" ] || fail "open loop: x* =$xs, the run at t = 1 has$x1"
ts=$(sed -n 's/^tau\* =//p' "$tmp/out.csv" | tr -d , | awk '{ for (j = 2; j <= NF; j += 2) printf "%s%g", (j > 2 ? "," : ""), $j }')
[ "$ts" = "$torque" ] || fail "open loop: tau* = $ts, the run applies $torque"
ok "replay (no plan): x* and tau* are the run's own state and torque"

# Every model wheelsim plans for (any class: the flat planner's and the
# posture planner's) is linearized about its reference: x*'s posture is the
# plan's at T (the CSV's x_ref, y_ref, theta_ref), every other state the
# exact-model run's, which tracks the plan, to 1e-6 of that state's peak
# (the runs are held to 1e-6 at their goals; the paper's stays within 1e-12,
# ackermann's steering rate, whose reference rate comes from differences,
# within 5.6e-8), and tau* the run's torque to 1e-6 of its peak (the
# feedback terms vanish with the tracking error). A reference at another
# time or state is off by order one. A model the planner refuses is skipped.
for model in $("$WS" --list-models | cut -f1); do
    "$WS" --model "$model" --linearize 2 --out "$tmp/m.csv" >"$tmp/m.txt" 2>"$tmp/m.err" || continue
    grep -q "^linearization of $model at t = 2 s, about the reference" "$tmp/m.txt" ||
        fail "$model: not about the reference: $(head -n 1 "$tmp/m.txt")"
    awk -v txt="$tmp/m.txt" -v model="$model" '
        function abs(a) { return a < 0 ? -a : a }
        BEGIN {
            while ((getline line < txt) > 0) {
                if (line ~ /^x\* = / || line ~ /^tau\* = /) {
                    which = substr(line, 1, index(line, " ") - 1); sub(/^[^=]*= /, "", line)
                    n = split(line, kv, ", ")
                    for (k = 1; k <= n; k++) { split(kv[k], e, " "); star[e[1]] = e[2]; kind[e[1]] = which }
                }
            }
            FS = ","
        }
        NR == 1 { for (j = 1; j <= NF; j++) col[$j] = j; next }
        { for (name in kind) { a = abs($col[name]); if (kind[name] == "tau*" && a > peak) peak = a
                                 if (a > big[name]) big[name] = a } }
        $1 == 2 { for (j = 1; j <= NF; j++) at[j] = $j }
        END {
            if (!(1 in at)) { print model ": no row at t = 2"; exit 1 }
            split("x_ref y_ref theta_ref", refc, " "); split("x y theta", pose, " ")
            for (k = 1; k <= 3; k++)   # printed to 11 digits: 5e-11 relative
                if (abs(star[pose[k]] - at[col[refc[k]]]) > 5e-11 * abs(at[col[refc[k]]]) + 1e-15) {
                    print model ": x* " pose[k] " = " star[pose[k]] ", the plan has " at[col[refc[k]]]; exit 1 }
            for (name in kind) {
                if (!(name in col)) { print model ": no column " name; exit 1 }
                d = abs(star[name] - at[col[name]])
                if (kind[name] == "x*" && d > 1e-6 * (big[name] > 1 ? big[name] : 1)) {
                    print model ": the run is " d " off x* in " name; exit 1 }
                if (kind[name] == "tau*" && d > 1e-6 * peak) { print model ": tau* " name " = " star[name] ", the run applies " at[col[name]]; exit 1 }
            }
        }' "$tmp/m.csv" >&2 || fail "$model: x* or tau* is not the reference"
    ok "$model: linearized about its reference (class $("$WS" --describe "$model" | sed -n 's/.*Campion class \(([0-9],[0-9])\).*/\1/p'))"
done

# Bad T: one line naming the option, exit 2, nothing written.
for bad in -0.5 4.01 abc nan inf 1e400 ''; do
    rm -f "$tmp/never.csv"
    ws 2 --linearize "$bad" --out "$tmp/never.csv"
    [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q "^wheelsim: --linearize" "$tmp/err" || fail "--linearize '$bad': $(cat "$tmp/err")"
    [ ! -e "$tmp/never.csv" ] || fail "--linearize '$bad' created the --out file"
done
ws 2 --linearize 1
grep -q "^wheelsim: --linearize 1: .*give --out FILE" "$tmp/err" || fail "--linearize without --out: $(cat "$tmp/err")"
ws 2 --linearize-out "$tmp/a.csv" --out "$tmp/a.csv"
ok "--linearize outside [0, tf], not a number, or without --out: refused on one line, exit 2"

# An unwritable --linearize-out is refused before --out is opened: the CSV
# already there is kept as it was.
echo "keep" >"$tmp/kept.csv"
ws 2 --linearize-out "$tmp/no/such/dir/lin.csv" --out "$tmp/kept.csv"
grep -q "^wheelsim: --linearize-out $tmp/no/such/dir/lin.csv: cannot open" "$tmp/err" || fail "unwritable --linearize-out: $(cat "$tmp/err")"
[ "$(cat "$tmp/kept.csv")" = "keep" ] || fail "an unwritable --linearize-out truncated --out"
ok "an unwritable --linearize-out is refused on one line before --out is touched"
