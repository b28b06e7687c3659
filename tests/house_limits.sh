#!/bin/sh
# Files and functions that fit a reader: no source file of gen/ or runtime/
# over 450 lines, no function body over 80. A function is what the house
# style writes as a line opening in column 0 with `{` after its signature,
# closed by the next `}` in column 0; its length counts the signature's last
# line to the closing brace.
set -u
cd "$(dirname "$0")/.." || exit 1
max_file=450
max_function=80

failed=0
files=0
functions=0
for f in $(find gen runtime \( -name '*.c' -o -name '*.h' -o -name '*.cpp' -o -name '*.cc' \) | sort); do
    files=$((files + 1))
    n=$(wc -l <"$f")
    if [ "$n" -gt "$max_file" ]; then
        echo "FAIL $f: $n lines (at most $max_file)"; failed=$((failed + 1))
    fi
    out=$(awk -v max="$max_function" -v file="$f" '
        /^\{/ { start = NR - 1; open = 1; next }
        open && /^\}/ { n++; if (NR - start + 1 > max) printf "FAIL %s:%d: a function of %d lines (at most %d)\n", file, start, NR - start + 1, max; open = 0 }
        END { printf "count %d\n", n }' "$f")
    functions=$((functions + $(printf '%s\n' "$out" | sed -n 's/^count //p')))
    long=$(printf '%s\n' "$out" | grep '^FAIL' || true)
    if [ -n "$long" ]; then
        printf '%s\n' "$long"; failed=$((failed + $(printf '%s\n' "$long" | wc -l)))
    fi
done
echo "house limits: $files files and $functions functions checked, $failed over the limits"
[ "$functions" -gt 100 ] && [ "$failed" -eq 0 ]
