#!/bin/sh
# The slip check: the summary reports the friction the run requires,
# mu_req = max over steps and wheels of |F|/N, naming the wheel and the time;
# --mu refuses (exit 3, one line) a run that needs more, keeping its rows,
# and lets one through that needs less. Figures come from the run itself.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"

ws 0
line=$(grep '^  friction needed:  mu_req ' "$tmp/err") || fail "no mu_req in the summary: $(cat "$tmp/err")"
set -- $(echo "$line" | sed -n 's/^  friction needed:  mu_req \([^ ]*\) = |F|\/N at wheel \([^,]*\), t = \([^ ]*\) s$/\1 \2 \3/p')
[ $# -eq 3 ] || fail "malformed summary line: $line"
mu=$1 wheel=$2 at=$3
rows_full=$(rows "$tmp/out.csv")
lt 0 "$mu" || fail "mu_req $mu is not positive"
ok "the run needs mu_req $mu at wheel $wheel, t = $at s"

# The CSV carries |F|/N of every wheel per row, as mu_<wheel>: one column
# per wheel, none negative, none above mu_req (which is the maximum over every
# step, rows included), and at the time the summary names, when a row lies
# there, the named wheel's column is mu_req (to the summary's 4 digits).
csv=$tmp/out.csv
ncol=$(head -n 1 "$csv" | tr , '\n' | grep -c '^mu_')
lt 0 "$ncol" || fail "no mu_<wheel> columns: $(head -n 1 "$csv")"
col "$csv" "mu_$wheel" >/dev/null
awk -F, -v mu="$mu" -v at="$at" -v c="$(col "$csv" "mu_$wheel")" '
    NR == 1 { for (j = 1; j <= NF; j++) if ($j ~ /^mu_/) m[j] = 1; next }
    { for (j in m) {
          if ($j < 0) { print "row " NR ": " j " is negative"; exit 1 }
          if ($j > mu * (1 + 5e-4)) { print "row " NR ": column " j " = " $j " above mu_req " mu; exit 1 } }
      if ($1 + 0 == at + 0) { seen = 1; d = $c - mu; if (d < 0) d = -d; if (d > 5e-4 * mu) { print "at t = " at ": " $c ", not mu_req " mu; exit 1 } } }
    END { if (!seen) print "(no row at t = " at ")" }' "$csv" >"$tmp/mucheck" || { cat "$tmp/mucheck" >&2; fail "mu_<wheel> columns"; }
ok "CSV: $ncol mu_<wheel> columns, within mu_req, equal to it at wheel $wheel, t = $at s $(cat "$tmp/mucheck")"

if [ "$mu" = inf ]; then
    ok "wheel $wheel lifts (N <= 0): every finite --mu refuses the run"
    ws 3 --mu 1e6
else
    ws 0 --mu "$(awk -v m="$mu" 'BEGIN { printf "%.6g", 2 * m }')"
    ok "--mu 2 mu_req: the run goes through"
    ws 3 --mu "$(awk -v m="$mu" 'BEGIN { printf "%.6g", m / 2 }')"
fi
last=$(tail -n 1 "$tmp/err")
echo "$last" | grep -q "^wheelsim: --mu .*: the run needs mu_req .* at wheel $wheel, t = " || fail "refusal: $last"
[ "$(rows "$tmp/out.csv")" -eq "$rows_full" ] || fail "the refused run kept $(rows "$tmp/out.csv") of $rows_full rows"
ok "--mu below mu_req: exit 3, one line naming the wheel and time, all $rows_full rows kept"

ws 2 --mu 0
ws 2 --mu -1
ws 2 --mu abc
ok "--mu 0, -1 and abc are refused as bad input"
