#!/bin/sh
# --format npy: the header parses as NumPy's format 1.0 (magic, version,
# length, 64-byte alignment, a dict of descr, fortran_order and shape), its
# fields are the CSV's columns in order, each '<f8', the shape counts the
# rows, and every value equals the CSV's, bit for bit; after a failed run
# too, with the rows kept; bad uses are refused on one line.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"

# check_npy NPY CSV [partial]: the .npy against the CSV of the same run;
# with partial, the .npy may end in part of one more record, and the CSV
# may have more rows.
check_npy() {
    python3 - "$@" <<'PY' || fail "$1 does not match $2"
import ast, math, struct, sys
npy, csv = sys.argv[1], sys.argv[2]
partial = len(sys.argv) > 3
data = open(npy, 'rb').read()
assert data[:6] == b'\x93NUMPY', 'magic'
assert data[6:8] == b'\x01\x00', 'version %r' % data[6:8]
hlen = struct.unpack('<H', data[8:10])[0]
start = 10 + hlen
assert start % 64 == 0, 'data start at %d, not 64-aligned' % start
text = data[10:start].decode('latin-1')
assert text.endswith('\n'), 'header not ended by a newline'
h = ast.literal_eval(text)
assert set(h) == {'descr', 'fortran_order', 'shape'}, h.keys()
assert h['fortran_order'] is False
lines = open(csv).read().splitlines()
names = lines[0].split(',')
assert [n for n, _ in h['descr']] == names, 'fields %r, columns %r' % (h['descr'], names)
assert all(t == '<f8' for _, t in h['descr'])
rows = lines[1:]
rec = 8 * len(names)
body = data[start:]
if partial:
    assert h['shape'] == (len(body) // rec,), 'shape %r, %d bytes of records' % (h['shape'], len(body))
    assert len(rows) >= h['shape'][0]
    rows = rows[:h['shape'][0]]
    body = body[:rec * len(rows)]
assert h['shape'] == (len(rows),), 'shape %r, %d CSV rows' % (h['shape'], len(rows))
assert len(body) == rec * len(rows), 'data %d bytes for %d rows' % (len(body), len(rows))
vals = struct.unpack('<%dd' % (len(body) // 8), body)
k = 0
for r in rows:
    for cell in r.split(','):
        want = float(cell)
        got = vals[k]
        k += 1
        if math.isnan(want):
            assert math.isnan(got), 'row %s' % r
        else:
            assert struct.pack('<d', got) == struct.pack('<d', want), '%r, CSV %s' % (got, cell)
print(len(rows))
PY
}

# The paper's run, with the slip columns (hilare has contact forces).
ws 0 --out "$tmp/run.csv"
ws 0 --format npy --out "$tmp/run.npy"
n=$(check_npy "$tmp/run.npy" "$tmp/run.csv")
[ "$n" -gt 100 ] || fail "paper run: $n rows"
ok "paper run: $n records, the CSV's columns and values bit for bit"

# A failed run keeps its rows, and the shape counts them.
WSBIN=$BUILD/tests/sim/wheelsim_unicycle
[ -x "$WSBIN" ] || fail "$WSBIN not built"
ws 1 --model unicycle --plant-param fail_x=0.5 --out "$tmp/failed.csv"
ws 1 --model unicycle --plant-param fail_x=0.5 --format npy --out "$tmp/failed.npy"
kept=$(sed -n 's/.*; \([0-9]*\) rows kept in .*/\1/p' "$tmp/err")
n=$(check_npy "$tmp/failed.npy" "$tmp/failed.csv")
[ "$n" = "$kept" ] && [ "$n" -gt 0 ] || fail "failed run: $n records, the message says '$kept' kept"
ok "failed run: $n records kept, the shape says so"

# A file size limit stops the writes mid-run: one line, exit 2, and the
# shape counts the whole records that reached the file.
WSBIN=$WS
ws 0 --dt-out 0.001 --out "$tmp/fine.csv"
set +e
(trap '' XFSZ; ulimit -f 40; exec "$WS" --format npy --dt-out 0.001 --out "$tmp/cut.npy") 2>"$tmp/err"
status=$?
set -e
[ "$status" -eq 2 ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] &&
    grep -q "^wheelsim: --out $tmp/cut.npy: cannot write the row at t = " "$tmp/err" ||
    fail "size limit: exit $status, $(cat "$tmp/err")"
n=$(check_npy "$tmp/cut.npy" "$tmp/fine.csv" partial)
[ "$n" -gt 0 ] || fail "size limit: no record kept"
ok "size limit: $n whole records kept and counted"

# Bad uses: one line naming the option, exit 2, no file written.
WSBIN=$WS
ws 2 --format npy
[ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q '^wheelsim: --format npy: .*--out FILE' "$tmp/err" ||
    fail "npy to stdout: $(cat "$tmp/err")"
ws 2 --format xls --out "$tmp/x.npy"
[ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q "^wheelsim: --format xls: expected csv or npy" "$tmp/err" ||
    fail "--format xls: $(cat "$tmp/err")"
[ ! -e "$tmp/x.npy" ] || fail "--format xls wrote $tmp/x.npy"
# A full disk fails the header's flush.
ws 2 --format npy --out /dev/full
[ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q "^wheelsim: --out /dev/full: cannot write: " "$tmp/err" ||
    fail "npy to /dev/full: $(cat "$tmp/err")"
ok "bad uses refused"
