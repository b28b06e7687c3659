#!/bin/sh
# wheelsim's outputs can be trusted: a run too long for the disk is refused
# before it starts; two outputs that are one file, and outputs that cannot
# take rows (a FIFO, a folder), are refused without touching anything; a
# failed write or a SIGINT/SIGTERM leaves whole rows only (an npy whose
# shape counts its records), or no file; every write to standard output is
# checked.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"

WSABS=$(cd "$(dirname "$WS")" && pwd)/$(basename "$WS")

# one_line FRAGMENT: the last run wrote exactly one line, naming FRAGMENT.
one_line() {
    [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q '^wheelsim: ' "$tmp/err" && grep -qF -- "$1" "$tmp/err" ||
        fail "expected one line naming '$1', got: $(cat "$tmp/err")"
}

# whole_rows CSV: every line has the header's field count and the file ends
# in a newline.
whole_rows() {
    [ -s "$1" ] || fail "$1: empty or missing"
    [ "$(tail -c 1 "$1" | od -An -c | tr -d ' ')" = '\n' ] || fail "$1 ends in a partial row"
    awk -F, 'NR == 1 { n = NF } NF != n { bad++ } END { exit bad > 0 }' "$1" || fail "$1 holds a partial row"
}

# npy_consistent NPY: prints the record count, after checking that the
# shape in the header counts exactly the records the file holds.
npy_consistent() {
    python3 - "$1" <<'PY' || fail "$1: shape and records disagree"
import ast, struct, sys
data = open(sys.argv[1], 'rb').read()
hlen = struct.unpack('<H', data[8:10])[0]
h = ast.literal_eval(data[10:10 + hlen].decode('latin-1'))
rec = 8 * len(h['descr'])
body = len(data) - 10 - hlen
assert body % rec == 0 and h['shape'] == (body // rec,), (h['shape'], body, rec)
print(body // rec)
PY
}

# ---- 1. the output limit --------------------------------------------------
# The default tf is 4 s; at --dt-out 0.5 that is 4 / 0.5 + 1 = 9 rows, both
# exact in binary, so the limit's edge is tested exactly.
for args in "--duration 1e7" "--dt-out 4e-9"; do
    # shellcheck disable=SC2086
    ws 2 $args --out "$tmp/big.csv"
    one_line "more than --max-rows"
    grep -q -- "--duration .* --dt-out .*output rows" "$tmp/err" || fail "$args: $(cat "$tmp/err")"
    [ ! -e "$tmp/big.csv" ] || fail "$args: a refused run made its --out"
done
ws 2 --dt-out 0.5 --max-rows 8
one_line "9 output rows, more than --max-rows 8"
ws 0 --dt-out 0.5 --max-rows 9
[ "$(rows "$tmp/out.csv")" -eq 9 ] || fail "--max-rows 9: $(rows "$tmp/out.csv") rows, expected 9"
ok "output limit: --duration 1e7 and --dt-out 4e-9 refused before any row; --max-rows is exact at its edge"

# ---- 2. two outputs that are one file --------------------------------------
mkdir "$tmp/sub"
ln -s "$tmp/F" "$tmp/L"
# Each pair of a kind: the file existing (compared by device and inode) and
# not yet made (compared by resolved path).
for exists in yes no; do
    while IFS='|' read -r a b; do
        rm -f "$tmp/F"
        [ "$exists" = no ] || echo "keep me" >"$tmp/F"
        set +e
        # shellcheck disable=SC2086
        (cd "$tmp" && exec "$WSABS" $a $b) >"$tmp/out.csv" 2>"$tmp/err"
        got=$?
        set -e
        [ "$got" -eq 2 ] || fail "$a $b: exit $got, expected 2: $(cat "$tmp/err")"
        one_line "the same file as"
        if [ "$exists" = yes ]; then
            [ "$(cat "$tmp/F")" = "keep me" ] || fail "$a $b: the file was touched"
        else
            [ ! -e "$tmp/F" ] || fail "$a $b: the refused run made the file"
        fi
    done <<'PAIRS'
--out F|--footprint F
--out ./F|--linearize-out F
--footprint F|--linearize-out sub/../F
--out F|--format npy --footprint ./F
--out L|--footprint F
PAIRS
done
# The log being replayed is not an output either.
ws 0 --dt-out 0.05 --out "$tmp/log.csv"
cp "$tmp/log.csv" "$tmp/log.keep"
ws 2 --inputs "$tmp/log.csv" --out "$tmp/log.csv"
one_line "the same file as --inputs"
cmp -s "$tmp/log.csv" "$tmp/log.keep" || fail "--inputs F --out F: the log was overwritten"
# Character devices are not files of rows: /dev/null may take several.
ws 0 --out /dev/null --footprint /dev/null --linearize-out /dev/null
ok "one file named twice (F and ./F, sub/../F, a symbolic link, existing or not, or the --inputs log): refused, untouched"

# ---- 4. outputs that cannot take rows -------------------------------------
mkfifo "$tmp/fifo"
for opt in --out --footprint --linearize-out; do
    rm -f "$tmp/x.csv"
    other="--out $tmp/x.csv"
    [ "$opt" != --out ] || other=
    set +e
    # shellcheck disable=SC2086
    timeout 20 "$WS" $other $opt "$tmp/fifo" >/dev/null 2>"$tmp/err"
    got=$?
    set -e
    [ "$got" -eq 2 ] || fail "$opt FIFO: exit $got (124: it hung), expected 2"
    one_line "$opt $tmp/fifo: a FIFO"
    [ ! -e "$tmp/x.csv" ] || fail "$opt FIFO: --out was made"
done
ws 2 --out "$tmp/sub"
one_line "a folder"
[ "$("$WS" --out - 2>/dev/null | wc -l)" -gt 1 ] || fail "--out - to a pipe: no rows"
ok "a FIFO as --out, --footprint or --linearize-out, or a folder: refused at once; --out - to a pipe works"

# ---- 3. failed writes and signals -----------------------------------------
# A file size limit fails a write mid-run, as a full disk does (EFBIG
# instead of ENOSPC, through the same path); SIGXFSZ ignored, as a full
# disk sends none. 60 blocks of 512 bytes end every output within the run.
for opt in --out --footprint --linearize-out; do
    rm -f "$tmp/cut"
    set +e
    if [ "$opt" = --out ]; then
        (trap '' XFSZ; ulimit -f 60; exec "$WS" --dt-out 0.001 --out "$tmp/cut") 2>"$tmp/err"
    else
        (trap '' XFSZ; ulimit -f 60; exec "$WS" --dt-out 0.001 --out /dev/null $opt "$tmp/cut") 2>"$tmp/err"
    fi
    got=$?
    set -e
    [ "$got" -eq 2 ] || fail "$opt at the size limit: exit $got, expected 2"
    one_line "$opt $tmp/cut: cannot write the row at t = "
    grep -q "cut after its last whole row" "$tmp/err" || fail "$opt: $(cat "$tmp/err")"
    if [ "$opt" = --footprint ]; then
        [ "$(tail -c 1 "$tmp/cut" | od -An -c | tr -d ' ')" = '\n' ] || fail "$opt: ends in a partial line"
    else
        whole_rows "$tmp/cut"
    fi
done
# With no room even for the header, nothing is left.
for fmt in csv npy; do
    rm -f "$tmp/none.$fmt"
    # Under the limit even the message could not go to a file: a pipe.
    { (trap '' XFSZ; ulimit -f 0; exec "$WS" --format $fmt --out "$tmp/none.$fmt") 2>&1 && echo "exit 0" || echo "exit $?"; } |
        cat >"$tmp/both"
    grep -qx "exit 2" "$tmp/both" || fail "$fmt, no room: $(cat "$tmp/both"), expected exit 2"
    grep -vx "exit 2" "$tmp/both" >"$tmp/err" || true
    one_line "the file is removed"
    [ ! -e "$tmp/none.$fmt" ] || fail "$fmt, no room: a $(wc -c <"$tmp/none.$fmt")-byte file is left"
done
# A run refused at a header leaves none of the files it made.
rm -f "$tmp/new.csv" "$tmp/new.fp"
ws 2 --out "$tmp/new.csv" --footprint "$tmp/new.fp" --linearize-out /dev/full
one_line "--linearize-out /dev/full: cannot write: "
[ ! -e "$tmp/new.csv" ] && [ ! -e "$tmp/new.fp" ] || fail "a run refused at a header left the files it made"
ok "a failed write: exit 2, one line, whole rows only (--out, --footprint, --linearize-out), or no file at all"

# SIGINT and SIGTERM stop the run at its next row: whole rows, and an npy
# shape that counts its records. env resets SIGINT, which a shell's
# background job would otherwise ignore. The run is long enough (10^6 rows)
# to be mid-way when the signal comes.
for sig in INT TERM; do
    for fmt in csv npy; do
        f="$tmp/sig.$fmt"
        rm -f "$f"
        env --default-signal=INT "$WS" --duration 1000 --dt-out 0.001 --format $fmt --out "$f" 2>"$tmp/err" &
        pid=$!
        i=0
        while ! { [ -f "$f" ] && [ "$(wc -c <"$f")" -gt 200000 ]; } && [ $i -lt 200 ]; do
            sleep 0.05
            i=$((i + 1))
        done
        kill -"$sig" "$pid"
        set +e
        wait "$pid"
        got=$?
        set -e
        want=130
        [ "$sig" = INT ] || want=143   # 128 + 2, 128 + 15
        [ "$got" -eq "$want" ] || fail "SIG$sig, $fmt: exit $got, expected $want"
        one_line "stopped by SIG$sig at t = "
        if [ "$fmt" = csv ]; then
            whole_rows "$f"
            n=$(($(wc -l <"$f") - 1))
        else
            n=$(npy_consistent "$f")
        fi
        grep -q "; $n rows kept" "$tmp/err" || fail "SIG$sig, $fmt: $n rows in the file, but: $(cat "$tmp/err")"
        [ "$n" -gt 0 ] && [ "$n" -lt 1000001 ] || fail "SIG$sig, $fmt: $n rows: not stopped mid-run"
    done
done
ok "SIGINT, SIGTERM mid-run: exit 128 + signal, whole CSV rows, an npy shape that counts its records"

# ---- 5. standard output is checked ----------------------------------------
first=$("$WS" --list-models | head -n 1 | cut -f 1)
for args in "--help" "--list-models" "--describe $first" "--dt-out 0.5"; do
    set +e
    # shellcheck disable=SC2086
    "$WS" $args >/dev/full 2>"$tmp/err"
    got=$?
    set -e
    [ "$got" -eq 2 ] || fail "$args > /dev/full: exit $got, expected 2"
    one_line "No space left on device"
done
ok "--help, --list-models, --describe and the CSV to a full standard output: exit 2, one line"
