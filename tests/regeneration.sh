#!/bin/sh
# Generated files are byte-stable and written all-or-nothing:
#  1. generating gives files equal to the committed generated/, and its
#     record of the generator is that of the sources here;
#  2. so does generating again from another working directory under
#     LC_ALL=de_DE.UTF-8 (a decimal comma must not creep into printed numbers);
#  3. make check-generated passes on generated/ and fails on a stale copy
#     (on one model: 1 compares them all);
#  4. a write that fails after the first file leaves the folder as it was;
#  5. --bake adds <name>_baked.h/.c for every model (generated/ holds them),
#     and refuses in one line what makes no sense: --bake twice, or a model
#     named <other>_baked beside <other>, whose files the baked ones would be.
set -u
BUILD=${BUILD:-build}
top=$(pwd)
gen="$top/$BUILD/wheelgen"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failed=0
check() { if [ "$1" -eq 0 ]; then echo "ok: $2"; else echo "FAIL: $2"; failed=$((failed + 1)); fi; }

models=$(ls models/*.toml)
mkdir "$tmp/a" "$tmp/b"
"$gen" --bake -o "$tmp/a" $models >/dev/null
diff -r -x generator.sha256 generated "$tmp/a" >/dev/null
check $? "regeneration reproduces the committed generated/ byte for byte"
[ "$(cat generated/generator.sha256)" = "$(scripts/generator-hash)" ]
check $? "generated/generator.sha256 records the generator's sources as they are (scripts/generator-hash)"

# The second run differs in everything that must not matter at once: another
# working directory, relative model paths and a locale with a decimal comma.
if locale -a 2>/dev/null | grep -qi '^de_DE\.utf-\?8$'; then
    cp -r models "$tmp/elsewhere-models"
    (cd "$tmp" && LC_ALL=de_DE.UTF-8 "$gen" --bake -o "$tmp/b" elsewhere-models/*.toml >/dev/null)
    diff -r "$tmp/a" "$tmp/b" >/dev/null
    check $? "generating again, from another working directory under LC_ALL=de_DE.UTF-8, gives identical files"
else
    echo "FAIL: locale de_DE.UTF-8 is missing (scripts/deps generates it)"; failed=$((failed + 1))
fi

# make check-generated itself, on one model: the one whose generated .c is
# smallest, quickest to derive (MODELS on make's command line); the first
# check above has compared every model's files already. It runs with a build
# folder of its own, holding only a link to this build's wheelgen (-o: never
# remade here), so that it writes nothing into $BUILD while other tests read it.
one=$(basename "$(ls -S $(ls generated/*.c | grep -v -e '_model\.c$' -e '_baked\.c$') | tail -n 1)" .c)
mkdir "$tmp/build" "$tmp/one"
ln -s "$gen" "$tmp/build/wheelgen"
cp generated/"$one".* generated/"$one"_baked.* generated/"$one"_model.c generated/generator.sha256 "$tmp/one/"
check_generated() {
    make -s --no-print-directory -o "$tmp/build/wheelgen" check-generated BUILD="$tmp/build" \
        MODELS="models/$one.toml" GENERATED_DIR="$1" >/dev/null 2>&1
}
check_generated "$tmp/one"
check $? "make check-generated passes on generated/ ($one)"
# A stale copy: one generated line changed, whatever the model's values.
cp -r "$tmp/one" "$tmp/stale"
sed '$s/$/ \/* stale *\//' "generated/$one.c" >"$tmp/stale/$one.c"
! cmp -s "generated/$one.c" "$tmp/stale/$one.c"
check $? "the stale copy differs (test set-up)"
check_generated "$tmp/stale"
[ $? -ne 0 ]
check $? "make check-generated fails on a stale generated/ ($one)"

mkdir "$tmp/atomic" "$tmp/atomic-before"
echo "old header" >"$tmp/atomic/hilare.h"
echo "old source" >"$tmp/atomic/hilare.c"
cp "$tmp/atomic/"* "$tmp/atomic-before/"
"$gen" --fail-after 1 -o "$tmp/atomic" models/hilare.toml >/dev/null 2>"$tmp/err"
rc=$?
[ "$rc" -eq 1 ] && grep -q 'failure injected' "$tmp/err"
check $? "an injected write failure exits 1 with a message"
diff -r "$tmp/atomic-before" "$tmp/atomic" >/dev/null
check $? "a failed write leaves the output folder exactly as it was (no temporaries, old files intact)"
"$gen" -o "$tmp/atomic" models/hilare.toml >/dev/null && cmp -s "$tmp/atomic/hilare.c" generated/hilare.c &&
    [ "$(ls "$tmp/atomic" | wc -l)" -eq 4 ]
check $? "a successful write replaces the old files and leaves no temporaries"

# --bake: two more files per model, beside the regular ones.
n_models=$(echo "$models" | wc -w)
[ "$(ls "$tmp/a" | wc -l)" -eq $((6 * n_models)) ] && [ "$(ls "$tmp/a"/*_baked.c | wc -l)" -eq "$n_models" ]
check $? "--bake writes <name>_baked.h and .c beside the four regular files of every model"

mkdir "$tmp/bad"
"$gen" --bake --bake -o "$tmp/bad" $models >/dev/null 2>"$tmp/err"
rc=$?
[ "$rc" -eq 2 ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q -- '--bake given twice' "$tmp/err" && [ -z "$(ls "$tmp/bad")" ]
check $? "--bake twice is refused in one line (exit 2), nothing written"
# Any model, and a copy of it named <its name>_baked.
src=$(echo "$models" | head -n 1)
name=$(basename "$src" .toml)
mkdir "$tmp/clash"
cp "$src" "$tmp/clash/$name.toml"
sed "0,/^name = \".*\"/s//name = \"${name}_baked\"/" "$src" >"$tmp/clash/${name}_baked.toml"
# Its files and names would be the model's baked variant's (and wheelsim,
# which links every model, fails to link): refused with or without --bake.
for bake in "" --bake; do
    "$gen" $bake -o "$tmp/bad" "$tmp/clash/$name.toml" "$tmp/clash/${name}_baked.toml" >/dev/null 2>"$tmp/err"
    rc=$?
    [ "$rc" -eq 1 ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q "^$tmp/clash/${name}_baked.toml:[0-9]*: model name '${name}_baked' ends in _baked" "$tmp/err" &&
        [ -z "$(ls "$tmp/bad")" ]
    check $? "${bake:-without --bake}: a model '${name}_baked' beside '$name' is refused in one line (exit 1), nothing written"
done

[ "$failed" -eq 0 ]
