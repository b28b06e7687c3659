#!/bin/sh
# wheelgen --only FUNCS, for the models of models/ that tests/model_set.sh
# picks (`make test`: one per Campion class, the smallest, and the largest;
# `make check`, WS_FULL=1: every model):
#  1. it writes <name>.h and <name>.c only, and they compile standalone
#     (-std=c99 -Wall -Wextra -Werror -pedantic, double and float);
#  2. they hold exactly the listed functions, the ones those call (read from
#     the full file's bodies) and the params struct's companions,
#     params_default and (with derived parameters) derive_params;
#  3. each function is, text for text, the full file's, and gives bitwise the
#     results of the same function of the full files at 1000 random states and
#     inputs, parameters at their defaults: the subset prints each function
#     through the same CSE and printer, so any difference at all is a bug, not
#     rounding;
#  4. an unknown, empty or repeated name, --only twice, or a function the model
#     lacks fails in one line naming it, exit status non-zero, nothing written;
#  5. with --bake the baked files hold the same functions (rhs_param_jacobian
#     has no baked form) and equal the full baked ones bitwise.
# Subsets: the bench's rhs,reduced_mass,reduced_bias,input_map, and for the
# i-th of k models every function whose place in the list is i mod min(k, 7),
# so that over the models each function is asked for without those it is
# built on.
set -u
BUILD=${BUILD:-build}
. "$(dirname "$0")/model_set.sh"
gen="$BUILD/wheelgen"
CC=${CC:-cc}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failed=0
check() { if [ "$1" -eq 0 ]; then echo "ok: $2"; else echo "FAIL: $2"; failed=$((failed + 1)); fi; }

# The function definitions of a generated .c (without the prefix), sorted.
defined() { sed -n "s/^[a-z0-9_]* $1_\([a-z_0-9]*\)(.*[^;]\$/\1/p" "$2" | sort; }
# The declarations of a generated .h, sorted.
declared() { sed -n "s/^[a-z0-9_]* $1_\([a-z_0-9]*\)(.*);\$/\1/p" "$2" | sort; }
# The params struct's companions that the full header $2 declares, which every subset keeps.
companions() { declared "$1" "$2" | grep -x 'params_default\|derive_params'; }
# The functions called in the bodies of the functions $3 (comma-separated) of
# the full file $2, transitively, with the functions themselves.
closure() {
    python3 - "$1" "$2" "$3" <<'EOF'
import re, sys
name, path, want = sys.argv[1], sys.argv[2], set(sys.argv[3].split(','))
calls, cur = {}, None
for line in open(path):
    m = re.match(r'^[a-z0-9_]+ %s_(\w+)\(.*[^;]$' % name, line.rstrip('\n'))
    if m:
        cur = m.group(1); calls[cur] = set()
    elif cur:
        calls[cur] |= set(re.findall(r'\b%s_(\w+)\(' % name, line))
todo = list(want)
while todo:
    for c in calls.get(todo.pop(), ()):
        if c not in want:
            want.add(c); todo.append(c)
print('\n'.join(sorted(want)))
EOF
}
# Whether every function defined in $2 is, text for text, the one of the full file $3.
same_bodies() {
    python3 - "$1" "$2" "$3" <<'EOF'
import re, sys
def functions(path):
    out, cur = {}, None
    for line in open(path):
        m = re.match(r'^[a-z0-9_]+ %s_(\w+)\(.*[^;]$' % sys.argv[1], line.rstrip('\n'))
        if m:
            cur = m.group(1); out[cur] = ''
        if cur:
            out[cur] += line
        if line.startswith('}'):
            cur = None
    return out
subset, full = functions(sys.argv[2]), functions(sys.argv[3])
sys.exit(0 if subset and all(full.get(f) == body for f, body in subset.items()) else 1)
EOF
}
# A harness for the functions declared in header $2: random inputs, each
# function's outputs (zeroed first) hashed bit for bit, one line per call.
harness() {
    python3 - "$1" "$2" <<'EOF'
import re, sys
name, header = sys.argv[1], sys.argv[2]
print('#include <stdio.h>\n#include <string.h>\n#include "%s.h"' % name)
print('#define BIG 4096 /* entries of every array: above any output of the models */')
print('static unsigned long long s = 88172645463325252ULL;')
print('static double rnd(void) { s ^= s << 13; s ^= s >> 7; s ^= s << 17; return (double)(s >> 11) / 9007199254740992.0; }')
print('static void fill(%s_real *a) { int i; for (i = 0; i < BIG; ++i) a[i] = (%s_real)(6 * rnd() - 3); }' % (name, name))
print('static unsigned long long hash(const void *p, size_t n) { const unsigned char *b = p; unsigned long long h = 14695981039346656037ULL;'
      ' while (n--) { h ^= *b++; h *= 1099511628211ULL; } return h; }')
print('int main(void)\n{\n    int t;')
params = 'NAME_params_default' .replace('NAME', name) in open(header).read()
if params:
    print('    %s_params p;\n    %s_params_default(&p);' % (name, name))
print('    for (t = 0; t < 1000; ++t) {')
for line in open(header):
    m = re.match(r'^(void|%s_real) %s_(\w+)\((.*)\);$' % (name, name), line.rstrip('\n'))
    if not m or m.group(2) in ('params_default', 'derive_params'):
        continue
    args, decls, outs = [], [], []
    for i, a in enumerate(m.group(3).split(', ')):
        if a.endswith('_params *p'):
            args.append('&p'); continue
        v = 'a%d' % i
        decls.append('static %s_real %s[BIG];' % (name, v))
        (decls.append('fill(%s);' % v) if a.startswith('const ') else
         (decls.append('memset(%s, 0, sizeof %s);' % (v, v)), outs.append(v)))
        args.append(v)
    call = '%s_%s(%s)' % (name, m.group(2), ', '.join(args))
    print('        {\n            %s' % '\n            '.join(decls))
    if m.group(1) == 'void':
        print('            %s;' % call)
        print('            printf("%s %%d%s\\n", t%s);' % (m.group(2), ' %llx' * len(outs),
              ''.join(', hash(%s, sizeof %s)' % (o, o) for o in outs)))
    else:
        print('            %s_real r = %s;\n            printf("%s %%d %%llx\\n", t, hash(&r, sizeof r));' % (name, call, m.group(2)))
    print('        }')
print('    }\n    return 0;\n}')
EOF
}
# Compile and run harness $1 against the files in $2; output to $3.
run_harness() {
    $CC -std=c99 -O1 -I"$2" "$1" "$2/$4.c" -lm -o "$1.bin" 2>"$tmp/cc.err" && "$1.bin" >"$3"
}

picked=$(model_set generated $(for f in models/*.toml; do basename "$f" .toml; done)) || exit 1
models=$(for m in $picked; do echo "models/$m.toml"; done)
k=$(echo $models | wc -w)
period=$((k < 7 ? k : 7))
mkdir "$tmp/full"
"$gen" -o "$tmp/full" $models >/dev/null
check $? "the full files of the $k models checked: $(echo $picked)"

# The list of names, from the error of an unknown one (which also must fail cleanly).
mkdir "$tmp/bad"
echo sentinel >"$tmp/bad/keep"
"$gen" --only rhs,no_such_function -o "$tmp/bad" models/hilare.toml >/dev/null 2>"$tmp/err"
rc=$?
[ "$rc" -ne 0 ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q -- "--only: unknown function 'no_such_function'" "$tmp/err" &&
    grep -q 'rhs_jacobian' "$tmp/err" && [ "$(ls "$tmp/bad")" = keep ]
check $? "an unknown name: one line naming --only and the name, listing the valid ones, exit $rc, nothing written"
names=$(sed -n 's/.*(the functions: \(.*\))$/\1/p' "$tmp/err" | tr -d ' ' | tr ',' ' ')
[ "$(echo $names | wc -w)" -ge 10 ]
check $? "the error lists the function names ($(echo $names | wc -w))"

i=0
for model in $models; do
    name=$(basename "$model" .toml)
    upper=$(echo "$name" | tr a-z A-Z)
    have=$(declared "$name" "$tmp/full/$name.h")
    pick=$(j=0; for n in $names; do
        [ $((j % period)) -eq $((i % period)) ] && echo "$have" | grep -qx "$n" && echo "$n"; j=$((j + 1)); done | paste -sd, -)
    for subset in rhs,reduced_mass,reduced_bias,input_map $pick; do
        d="$tmp/only-$name-$(echo "$subset" | tr , -)"
        mkdir "$d"
        "$gen" --only "$subset" -o "$d" "$model" >/dev/null 2>"$tmp/err"
        check $? "$name --only $subset runs"
        [ "$(ls "$d" | paste -sd' ')" = "$name.c $name.h" ]
        check $? "$name --only $subset writes $name.h and $name.c only"
        ok=0
        for real in "" "-D${upper}_REAL_FLOAT"; do
            $CC -std=c99 -Wall -Wextra -Werror -pedantic $real -I"$d" -c "$d/$name.c" -o "$d/x.o" || ok=1
        done
        check $ok "$name --only $subset compiles standalone, double and float"
        expected=$( (closure "$name" "$tmp/full/$name.c" "$subset"; companions "$name" "$tmp/full/$name.h") | sort)
        ncomp=$(companions "$name" "$tmp/full/$name.h" | wc -l)
        [ "$(defined "$name" "$d/$name.c")" = "$expected" ] && [ "$(declared "$name" "$d/$name.h")" = "$expected" ]
        check $? "$name --only $subset holds exactly $(echo $expected | tr ' ' ,)"
        same_bodies "$name" "$d/$name.c" "$tmp/full/$name.c"
        check $? "$name --only $subset: each function's text is the full file's"
        harness "$name" "$d/$name.h" >"$d/h.c"
        run_harness "$d/h.c" "$d" "$d/only.out" "$name" && run_harness "$d/h.c" "$tmp/full" "$d/full.out" "$name" &&
            [ "$(wc -l <"$d/only.out")" -eq $((1000 * ($(echo "$expected" | wc -l) - ncomp))) ] && cmp -s "$d/only.out" "$d/full.out"
        check $? "$name --only $subset: bitwise the full file's results at 1000 random states"
    done
    # A function the model lacks.
    for n in $names; do
        echo "$have" | grep -qx "$n" && continue
        mkdir "$tmp/lack-$name-$n"
        "$gen" --only "rhs,$n" -o "$tmp/lack-$name-$n" "$model" >/dev/null 2>"$tmp/err"
        rc=$?
        [ "$rc" -ne 0 ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q -- "--only: model '$name' has no $n: " "$tmp/err" &&
            [ -z "$(ls "$tmp/lack-$name-$n")" ]
        check $? "$name lacks $n: --only rhs,$n fails in one line ($(cat "$tmp/err")), nothing written"
    done
    i=$((i + 1))
done

for args in "rhs,,input_map" "rhs,rhs" "rhs --only input_map" "" ","; do
    "$gen" -o "$tmp/bad" --only $args models/hilare.toml >/dev/null 2>"$tmp/err"
    rc=$?
    [ "$rc" -ne 0 ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q -- '--only' "$tmp/err" && [ "$(ls "$tmp/bad")" = keep ]
    check $? "--only $args: one line ($(cat "$tmp/err")), exit $rc, nothing written"
done

# --bake: the same functions baked, bitwise those of the full baked file.
model=$(echo $models | cut -d' ' -f1)
name=$(basename "$model" .toml)
mkdir "$tmp/bake-full" "$tmp/bake-only" "$tmp/bake-bad"
"$gen" --bake -o "$tmp/bake-full" "$model" >/dev/null &&
    "$gen" --bake --only rhs,rhs_jacobian,rhs_param_jacobian -o "$tmp/bake-only" "$model" >/dev/null
check $? "$name --bake --only rhs,rhs_jacobian,rhs_param_jacobian runs"
[ "$(defined "${name}_baked" "$tmp/bake-only/${name}_baked.c" | paste -sd,)" = "rhs,rhs_jacobian" ] &&
    $CC -std=c99 -Wall -Wextra -Werror -pedantic -c "$tmp/bake-only/${name}_baked.c" -o "$tmp/x.o"
check $? "the baked subset holds rhs and rhs_jacobian (no baked rhs_param_jacobian) and compiles standalone"
harness "${name}_baked" "$tmp/bake-only/${name}_baked.h" >"$tmp/hb.c"
run_harness "$tmp/hb.c" "$tmp/bake-only" "$tmp/hb.only" "${name}_baked" &&
    run_harness "$tmp/hb.c" "$tmp/bake-full" "$tmp/hb.full" "${name}_baked" && [ -s "$tmp/hb.only" ] && cmp -s "$tmp/hb.only" "$tmp/hb.full"
check $? "the baked subset gives bitwise the full baked file's results"
"$gen" --bake --only rhs_param_jacobian -o "$tmp/bake-bad" "$model" >/dev/null 2>"$tmp/err"
rc=$?
[ "$rc" -ne 0 ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q 'no function to bake' "$tmp/err" && [ -z "$(ls "$tmp/bake-bad")" ]
check $? "--bake --only rhs_param_jacobian: one line ($(cat "$tmp/err")), nothing written"

[ "$failed" -eq 0 ] && echo "wheelgen_only: all passed" || echo "wheelgen_only: $failed failed"
[ "$failed" -eq 0 ]
