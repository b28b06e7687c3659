# tests/wheelsim_lib.sh: helpers for the tests/wheelsim_*.sh scripts (sourced).
# Binaries come from $BUILD (default build), as tests/run's caller exports.

BUILD=${BUILD:-build}
WS=$BUILD/wheelsim
me=$(basename "$0" .sh)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM

fail() { echo "$me: FAIL: $*" >&2; exit 1; }
ok() { echo "$me: ok: $*"; }

[ -x "$WS" ] || fail "$WS not built"

# The tests about the paper's numbers run the frozen copy of its model,
# tests/models/hilare_paper.toml, in the wheelsim linked with tests/models/.
WSALL=$BUILD/tests/sim/wheelsim_all
PAPER=hilare_paper

# ws STATUS ARGS...: run $WSBIN (default wheelsim) with ARGS, stdout to
# $tmp/out.csv and stderr to $tmp/err; fail unless it exits with STATUS.
# paper_model: make ws run the frozen paper model (see above).
WSBIN=$WS
WSARGS=
paper_model() { WSBIN=$WSALL; WSARGS="--model $PAPER"; }
ws() {
    want=$1
    shift
    set +e
    # shellcheck disable=SC2086
    "$WSBIN" $WSARGS "$@" >"$tmp/out.csv" 2>"$tmp/err"
    got=$?
    set -e
    [ "$got" -eq "$want" ] || { cat "$tmp/err" >&2; fail "$WSBIN $* exited $got, expected $want"; }
}

# lt A B: A < B numerically (awk reads 1e-10 and the like).
lt() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a + 0 < b + 0) }'; }

# col CSV NAME: the 1-based index of column NAME.
col() {
    c=$(head -n 1 "$1" | awk -F, -v n="$2" '{ for (i = 1; i <= NF; i++) if ($i == n) { print i; exit } }')
    [ -n "$c" ] || fail "$1: no column $2"
    echo "$c"
}

# last CSV NAME: column NAME of the last row.
last() { tail -n 1 "$1" | cut -d, -f"$(col "$1" "$2")"; }

# pose_error CSV X Y THETA: "position heading" error of the last row to the
# pose (X, Y, THETA), the heading difference wrapped.
pose_error() {
    awk -F, -v cx="$(col "$1" x)" -v cy="$(col "$1" y)" -v ct="$(col "$1" theta)" \
        -v gx="$2" -v gy="$3" -v gt="$4" '
        END {
            h = $ct - gt
            h = atan2(sin(h), cos(h))
            printf "%.3e %.3e\n", sqrt(($cx - gx)^2 + ($cy - gy)^2), (h < 0 ? -h : h)
        }' "$1"
}

# rows CSV: the number of data rows.
rows() { echo $(($(wc -l <"$1") - 1)); }

# well_formed CSV: every row has the header's field count and finite numbers.
well_formed() {
    awk -F, 'NR == 1 { n = NF; next }
        NF != n { print FILENAME ":" NR ": " NF " fields, expected " n; exit 1 }
        { for (i = 1; i <= NF; i++) if ($i !~ /^[-+]?[0-9.]+([eE][-+]?[0-9]+)?$/) {
              print FILENAME ":" NR ": field " i " is " $i; exit 1 } }' "$1" >&2 ||
        fail "$1 is not a well-formed CSV"
}

# repeat N VALUE: VALUE N times, comma-separated (a --torque or --init list).
repeat() { awk -v n="$1" -v v="$2" 'BEGIN { for (i = 1; i <= n; i++) printf "%s%s", (i > 1 ? "," : ""), v }'; }

# ninputs MODEL: how many inputs --describe lists for MODEL.
ninputs() { "$WS" --describe "$1" | sed -n 's/^inputs tau (--torque, --torque-limit, \([0-9]*\) values).*/\1/p'; }
