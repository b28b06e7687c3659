#!/bin/sh
# The build follows models/: in a copy of the tree (with this build's
# objects, so that only what changed is rebuilt),
#  1. a new model file is generated (its baked variant too), compiled,
#     registered and simulated by a plain `make`;
#  2. an edit of its mass reaches the simulation with `make` alone;
#  3. removing it leaves a build that links and lists it no more, and
#     `make generate` deletes its generated files;
#  4. a file whose `name` differs from its basename is refused in one line.
set -u
BUILD=${BUILD:-build}
top=$(pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failed=0
check() { if [ "$1" -eq 0 ]; then echo "ok: $2"; else echo "FAIL: $2"; failed=$((failed + 1)); fi; }
san=
case "$BUILD" in */sanitize) san="SANITIZE=1" ;; esac

tree="$tmp/tree"
mkdir -p "$tree/$BUILD"
cp -a Makefile gen generated runtime models tests scripts "$tree/"
for d in gen runtime generated wheelgen; do
    [ -e "$BUILD/$d" ] && cp -a "$BUILD/$d" "$tree/$BUILD/"
done
cd "$tree" || exit 1
# mk TARGET...: make quietly in the copy, with this build's settings.
mk() { make -s --no-print-directory BUILD="$BUILD" $san "$@" >"$tmp/make.out" 2>&1; }
ws="$BUILD/wheelsim"

# The new model: any model file renamed, its name changed to match; the one
# whose generated .c is smallest, the quickest to derive and compile.
src=models/$(basename "$(ls -S $(ls generated/*.c | grep -v -e '_model\.c$' -e '_baked\.c$') | tail -n 1)" .c).toml
[ -f "$src" ] || { echo "FAIL: test set-up: no $src"; exit 1; }
# rename FILE NAME: FILE with its model name (the first `name`) set to NAME.
rename() { sed "0,/^name = \".*\"/s//name = \"$2\"/" "$1"; }
rename "$src" newbot >models/newbot.toml
mk "$ws"
check $? "make builds wheelsim after a model file is added"
[ -f generated/newbot.c ] && [ -f generated/newbot.h ] && [ -f generated/newbot_model.c ] && [ -f generated/newbot.md ] &&
    [ -f generated/newbot_baked.c ] && [ -f generated/newbot_baked.h ]
check $? "make generated generated/newbot.*, the baked variant included"
"$ws" --list-models | grep -q '^newbot	'
check $? "wheelsim lists the new model"
"$ws" --model newbot --controller none --torque "$("$ws" --describe newbot | awk '/^inputs tau/ { n = split($0, a, ":"); split(a[2], t, " "); for (i in t) s = s "1,"; print substr(s, 1, length(s) - 1) }')" \
    --duration 0.5 --out "$tmp/a.csv" 2>"$tmp/a.err"
check $? "wheelsim simulates the new model"

# Double the platform mass (the `mass` of [platform]): the same torques give
# a different kinetic energy.
awk '/^\[/ { in_platform = ($0 == "[platform]") }
     in_platform && /^mass = "/ { sub(/^mass = "/, "mass = \"2*("); sub(/"$/, ")\"") }
     { print }' models/newbot.toml >"$tmp/edited" && mv "$tmp/edited" models/newbot.toml
grep -q '^mass = "2\*(.*)"$' models/newbot.toml
check $? "test set-up: the platform mass is doubled"

mk "$ws"
check $? "make rebuilds after the model file is edited"
torques=$("$ws" --describe newbot | awk '/^inputs tau/ { n = split($0, a, ":"); split(a[2], t, " "); for (i in t) s = s "1,"; print substr(s, 1, length(s) - 1) }')
"$ws" --model newbot --controller none --torque "$torques" --duration 0.5 --out "$tmp/b.csv" 2>"$tmp/b.err"
e_a=$(tail -n 1 "$tmp/a.csv" | awk -F, '{ print $NF }')
e_b=$(tail -n 1 "$tmp/b.csv" | awk -F, '{ print $NF }')
awk -v a="$e_a" -v b="$e_b" 'BEGIN { exit !(a > 0 && b > 0 && (a - b > 1e-9 * a || b - a > 1e-9 * a)) }'
check $? "the edited mass reaches the simulation (kinetic energy $e_a J -> $e_b J)"

# Removal.
rm models/newbot.toml
mk "$ws"
check $? "make links wheelsim after the model file is removed"
! "$ws" --list-models | grep -q '^newbot	'
check $? "wheelsim no longer lists the removed model"
mk generate
[ ! -e generated/newbot.c ] && [ ! -e generated/newbot.h ] && [ ! -e generated/newbot_model.c ] && [ ! -e generated/newbot.md ] &&
    [ ! -e generated/newbot_baked.c ] && [ ! -e generated/newbot_baked.h ]
check $? "make generate deletes the removed model's generated files"
mk "$ws"
check $? "make still builds after make generate"

# A file whose name is not its basename.
rename "$src" pioneer >models/pioneer3dx.toml
mk "$ws"
rc=$?
[ "$rc" -ne 0 ] && grep -q "^models/pioneer3dx.toml:[0-9]*: name 'pioneer' differs from the file name 'pioneer3dx.toml'" "$tmp/make.out"
check $? "a misnamed model file is refused, naming the file and the line"
[ "$(grep -c 'pioneer3dx.toml' "$tmp/make.out")" -eq 1 ]
check $? "... in one line"
rm models/pioneer3dx.toml

cd "$top" || exit 1
[ "$failed" -eq 0 ]
