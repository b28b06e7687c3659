#!/bin/sh
# The build follows models/: in a copy of the tree (with this build's
# objects, so that only what changed is rebuilt),
#  0. by content, not by file times: with every model file and wheelgen newer
#     than generated/ (a fresh clone, freshly built), `make` would run no
#     wheelgen; a touched model file changes nothing, an edited one
#     regenerates that model alone, an edited generator source every model;
#  1. a new model file is generated (its baked variant too), compiled,
#     registered and simulated by a plain `make`, writing no other file of
#     generated/;
#  2. an edit of its mass reaches the simulation with `make` alone, again
#     rewriting its own generated files only;
#  3. removing it leaves a build that links and lists it no more, and the
#     same `make` deletes its generated files, so that generated/ holds the
#     files of the models present and nothing else (what
#     tests/regeneration.sh compares); `make generate` keeps it so;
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
# regenerated: the models `make` would regenerate now, sorted, on one line.
regenerated() {
    make -n --no-print-directory BUILD="$BUILD" $san "$ws" 2>&1 |
        sed -n 's|.*wheelgen --bake -o generated models/\(.*\)\.toml.*|\1|p' | sort | tr '\n' ' '
}
# expected_files: what generated/ must hold, one name a line, sorted.
expected_files() {
    { for m in models/*.toml; do
          n=$(basename "$m" .toml)
          printf '%s\n' "$n.h" "$n.c" "${n}_model.c" "$n.md" "${n}_baked.h" "${n}_baked.c"
      done; echo generator.sha256; } | LC_ALL=C sort
}
n_models=$(ls models/*.toml | wc -l)
all_models=$(ls models/*.toml | sed 's|models/\(.*\)\.toml|\1|' | sort | tr '\n' ' ')

# 0. A fresh clone: checkout times in any order, then wheelgen built last.
touch models/*.toml
touch "$BUILD/wheelgen"
[ -z "$(regenerated)" ]
check $? "with wheelgen and every model file newer than generated/, make runs no wheelgen (got: $(regenerated)) (is generated/ up to date? make check-generated)"
some=$(ls models/*.toml | head -n 1)
some_name=$(basename "$some" .toml)
cp -p "$some" "$tmp/some.toml"
echo "# an edit that changes no value" >>"$some"
[ "$(regenerated)" = "$some_name " ]
check $? "an edit of $some regenerates $some_name alone (got: $(regenerated))"
cp -p "$tmp/some.toml" "$some"
touch "$some"
[ -z "$(regenerated)" ]
check $? "the model file restored and touched: make runs no wheelgen (got: $(regenerated))"
gen_src=gen/main.cpp
cp -p "$gen_src" "$tmp/gen_src"
echo "// an edit of the generator" >>"$gen_src"
[ "$(regenerated)" = "$all_models" ]
check $? "an edit of $gen_src regenerates every model ($n_models; got: $(regenerated))"
cp -p "$tmp/gen_src" "$gen_src"

# The new model: any model file renamed, its name changed to match; the one
# whose generated .c is smallest, the quickest to derive and compile.
src=models/$(basename "$(ls -S $(ls generated/*.c | grep -v -e '_model\.c$' -e '_baked\.c$') | tail -n 1)" .c).toml
[ -f "$src" ] || { echo "FAIL: test set-up: no $src"; exit 1; }
# rename FILE NAME: FILE with its model name (the first `name`) set to NAME.
rename() { sed "0,/^name = \".*\"/s//name = \"$2\"/" "$1"; }
rename "$src" newbot >models/newbot.toml
touch "$tmp/before-add"
sleep 1
mk "$ws"
check $? "make builds wheelsim after a model file is added"
others=$(find generated -type f -newer "$tmp/before-add" ! -name 'newbot*' -print)
[ -z "$others" ]
check $? "adding a model writes no other file of generated/ (written: $others)"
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

touch "$tmp/before-edit"
sleep 1
mk "$ws"
check $? "make rebuilds after the model file is edited"
written=$(find generated -type f -newer "$tmp/before-edit" -print | LC_ALL=C sort | tr '\n' ' ')
[ "$written" = "generated/newbot.c generated/newbot.h generated/newbot.md generated/newbot_baked.c generated/newbot_baked.h generated/newbot_model.c " ]
check $? "the edit rewrites the edited model's six generated files and no other (written: $written)"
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
[ "$(ls generated | LC_ALL=C sort)" = "$(expected_files)" ]
check $? "make deletes the removed model's generated files: generated/ holds the present models' files and the record"
echo "a file of no model" >generated/stray.c
mk generate
[ "$(ls generated | LC_ALL=C sort)" = "$(expected_files)" ]
check $? "make generate deletes a file of no model and keeps the rest"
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
