#!/bin/sh
# wheelsim --footprint: one block per output row, with every wheel of the
# model (as --describe lists them) and a closed, rigid outline; and the bars
# move as rolling wheels must: each wheel centre travels along its bar, by r
# times the wheel's turn. Run for every model linked into wheelsim, so it
# follows the model files. Bad --footprint files get one line, exit 2, and
# leave --out untouched.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"

# check_footprint MODEL FP CSV: the checks above, on one run.
check_footprint() {
    model=$1
    fp=$2
    csv=$3
    "$WSBIN" --describe "$model" >"$tmp/desc"
    wheels=$(sed -n 's/^wheels ([0-9]*)://p' "$tmp/desc" | tr ',' '\n' | awk '{ print $1 }')
    nw=$(sed -n 's/^wheels (\([0-9]*\)):.*/\1/p' "$tmp/desc")
    [ -n "$nw" ] && [ "$(printf '%s\n' $wheels | wc -l)" -eq "$nw" ] || fail "$model: --describe lists no wheels"
    head -n 1 "$fp" | grep -q "^# wheelsim footprint: model $model, source .*, $nw wheels\$" ||
        fail "$model: footprint header '$(head -n 1 "$fp")'"
    [ "$(sed -n 2p "$fp")" = "t,part,name,x1,y1,x2,y2" ] || fail "$model: footprint column header"

    # Blocks: one per CSV row at its time, each: a closed outline, the
    # wheels in model order, one mass centre. Rigid: every outline edge and
    # bar keeps its length over the run, to rounding of numbers of order 1 m
    # (positions to 1e-9 m cover 1e-16 relative rounding many times over).
    awk -F, -v wheels="$(echo $wheels)" -v rows="$(rows "$csv")" -v ct="$(col "$csv" t)" -v m="$model" '
        function fin() {
            if (nwh != nw) bad("block " b ": " nwh " wheels, expected " nw)
            if (ncom != 1) bad("block " b ": " ncom " mass centres")
            if (nout < 3) bad("block " b ": an outline of " nout " edges")
            if ((ex - fx0)^2 + (ey - fy0)^2 > 1e-18) bad("block " b ": the outline is not closed")
        }
        function bad(s) { print m ": " s > "/dev/stderr"; err = 1; exit 1 }
        BEGIN { nw = split(wheels, wn, " "); b = nwh = ncom = nout = 0 }
        FNR == 1 { file++ }
        file == 1 && FNR > 1 { t[FNR - 2] = $ct; next }
        file == 1 { next }
        FNR <= 2 { next }
        $0 == "" { fin(); b++; nwh = ncom = nout = 0; next }
        {
            if (nwh + ncom + nout == 0 && $1 != t[b]) bad("block " b " at t = " $1 ", row at " t[b])
            len = sqrt(($6 - $4)^2 + ($7 - $5)^2)
            if ($2 == "outline") {
                if (nout && ($4 - ex)^2 + ($5 - ey)^2 > 1e-18) bad("block " b ": outline edge " nout " does not start where the last ended")
                if (!nout) { fx0 = $4; fy0 = $5 }
                ex = $6; ey = $7; key = "o" nout; nout++
            } else if ($2 == "wheel") {
                nwh++
                if ($3 != wn[nwh]) bad("block " b ": wheel " nwh " is " $3 ", expected " wn[nwh])
                key = "w" nwh
            } else { ncom++; key = "c"; if (len != 0) bad("block " b ": the mass centre is not a point") }
            if (b == 0) L[key] = len
            else if ((len - L[key])^2 > 1e-18) bad("block " b ": " $2 " " $3 " changed length from " L[key] " to " len)
        }
        END {
            if (err) exit 1
            fin()
            if (b + 1 != rows) bad((b + 1) " blocks for " rows " rows")
        }' "$csv" "$fp" || fail "$model: malformed footprint"

    # Rolling: between two blocks a wheel centre moves along the chord of
    # its path, whose direction lies within the directions its bar took over
    # the interval. So the chord's angle to the bar is at most the bar's turn
    # dpsi over the interval. Where the turn rate changes sign inside it, the
    # bar swings farther than its end-to-end turn, by at most the interval
    # times the largest rate, which the neighbouring interval's turn gauges:
    # the bound is twice the larger of the two. The chord's length is r |dphi| up to the chord's shortening, below
    # r |dphi| dpsi^2 / 8 for an arc turning dpsi. Rounding adds a few ulp of
    # the coordinates to the chord, so 8 eps (|c| + 1) / s to its angle, and
    # 1e-9 rad to the bar's. Skipped where the centre moves less than 1e-9 m.
    # A Swedish wheel's rollers let it slide across its bar: not checked.
    swedish=$(sed -n 's/^wheels ([0-9]*)://p' "$tmp/desc" | tr ',' '\n' | awk '$2 == "swedish" { print $1 }')
    i=0
    for w in $wheels; do
        i=$((i + 1))
        if printf '%s\n' $swedish | grep -qx "$w"; then continue; fi
        awk -F, -v k="$i" -v cphi="$(col "$csv" "phi_$w")" -v m="$model" -v w="$w" '
            FNR == 1 { file++ }
            file == 1 && FNR > 1 { phi[FNR - 2] = $cphi; next }
            file == 1 || FNR <= 2 { next }
            $0 == "" { b++; n = 0; next }
            $2 == "wheel" && ++n == k {
                cx = ($4 + $6) / 2; cy = ($5 + $7) / 2; dx = $6 - $4; dy = $7 - $5
                r = sqrt(dx * dx + dy * dy) / 2
                if (b > 0) {
                    mx = cx - px; my = cy - py; s = sqrt(mx * mx + my * my)
                    # Bars are undirected: the turn is taken modulo pi.
                    turn = atan2(pdx * dy - pdy * dx, pdx * dx + pdy * dy)
                    if (turn > 1.5707963) turn -= 3.14159265; else if (turn < -1.5707963) turn += 3.14159265
                    turn = turn < 0 ? -turn : turn
                    if (s > 1e-9) {
                        sa = (mx * dy - my * dx) / (s * 2 * r); sa = sa < 0 ? -sa : sa
                        sb = (mx * pdy - my * pdx) / (s * 2 * r); sb = sb < 0 ? -sb : sb
                        a = sa > sb ? sa : sb
                        if (a > 2 * (turn > pturn ? turn : pturn) + 1e-9 + 8 * 2.2e-16 * ((cx < 0 ? -cx : cx) + (cy < 0 ? -cy : cy) + 1) / s) { printf "%s: wheel %s, block %d: the centre moves %.3g rad off its bar (turn %.3g rad)\n", m, w, b, a, turn; exit 1 }
                        if (a > worst) worst = a
                        arc = r * (phi[b] - phi[b - 1]); arc = arc < 0 ? -arc : arc
                        gap = arc - s; gap = gap < 0 ? -gap : gap
                        if (gap > arc * turn * turn / 8 + 1e-12) { printf "%s: wheel %s, block %d: moved %.9g m, r dphi = %.9g m\n", m, w, b, s, arc; exit 1 }
                    }
                    pturn = turn
                }
                px = cx; py = cy; pdx = dx; pdy = dy
            }' "$csv" "$fp" >&2 || fail "$model: wheel $w does not roll along its bar"
    done
}

# The rolling check holds a wheel's chord to its bar's direction to 1e-9
# rad where the centre has moved as little as 1e-9 m: at the first rows,
# starting from rest, that asks the castor angles for far less than the
# tolerance rtol |beta| (1.6e-10 rad) that interpolated rows are held to,
# while the first steps of a run, still tiny, land on those rows with
# rounding errors only. So these runs land on every row (--exact-output).
for model in $("$WS" --list-models | cut -f1); do
    WSBIN=$WS
    if "$WS" --describe "$model" | grep -q "Campion class (2,0)"; then
        for to in 1.5,-0.4,0 1.5,-0.4,1.0; do
            # A finer output step keeps each interval's turn small.
            ws 0 --model "$model" --to "$to" --dt-out 0.002 --exact-output --footprint "$tmp/fp.csv"
            check_footprint "$model" "$tmp/fp.csv" "$tmp/out.csv"
        done
    else
        # No planner for its class: small constant torques, open loop.
        n=$(ninputs "$model")
        ws 0 --model "$model" --controller none --torque "$(repeat "$n" 0.05)" \
            --tf 0.5 --dt-out 0.002 --exact-output --footprint "$tmp/fp.csv"
        check_footprint "$model" "$tmp/fp.csv" "$tmp/out.csv"
    fi
    ok "$model: one block per row, wheels as --describe lists them, rigid, rolling along their bars"
done

# The same file, with no goal: an open-loop run of the paper's model.
paper_model
ws 0 --controller none --torque 1,2 --duration 1 --dt-out 0.002 --exact-output --footprint "$tmp/fp.csv"
check_footprint "$PAPER" "$tmp/fp.csv" "$tmp/out.csv"
ok "open loop: footprint written"

# Bad --footprint: one line naming it, exit 2, and an existing --out kept.
echo "keep me" >"$tmp/old.csv"
ws 2 --out "$tmp/old.csv" --footprint "$tmp/no/such/dir/fp.csv"
[ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q "^wheelsim: --footprint $tmp/no/such/dir/fp.csv: cannot open: " "$tmp/err" ||
    fail "unwritable --footprint: $(cat "$tmp/err")"
[ "$(cat "$tmp/old.csv")" = "keep me" ] || fail "an unwritable --footprint truncated --out"
ws 2 --footprint /dev/full
[ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q "^wheelsim: --footprint /dev/full: cannot write: " "$tmp/err" ||
    fail "--footprint /dev/full: $(cat "$tmp/err")"
ws 2 --footprint ""
grep -q "^wheelsim: --footprint: empty file name" "$tmp/err" || fail "empty --footprint: $(cat "$tmp/err")"
ok "bad --footprint: one line, exit 2, --out left as it was"
