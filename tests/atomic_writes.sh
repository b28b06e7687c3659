#!/bin/sh
# wheelgen replaces a model's files as one set. Killed (SIGKILL, through
# strace's fault injection) at each call that creates, writes, syncs, renames
# or removes a file, it leaves every target either old or new; once the next
# run into the folder has recovered, the set is wholly old or wholly new and
# nothing staged is left. Two runs into one folder at once end with one whole
# set. An existing file's mode is kept; a folder in a target's place is
# refused with nothing written. Under the sanitizers (WS_SANITIZED=1) the kill
# loop is skipped: a SIGKILL leaves them nothing to report, and their
# runtime's own calls multiply the kill points. The models are the two with the smallest
# glue, for speed: the first is killed, the second is the next run.
set -u
cd "$(dirname "$0")/.." || exit 1
BUILD=${BUILD:-build}
gen=$BUILD/wheelgen
command -v strace >/dev/null || { echo "FAIL strace is not installed (scripts/deps test installs it)"; exit 1; }

tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
failed=0
ok() { echo "ok   $*"; }
bad() { echo "FAIL $*"; failed=$((failed + 1)); }

m=$(basename "$(ls -S generated/*_model.c | tail -n 1)" _model.c)
other=models/$(basename "$(ls -S generated/*_model.c | tail -n 2 | head -n 1)" _model.c).toml
files="$m.h $m.c $m.md ${m}_model.c ${m}_baked.h ${m}_baked.c"

# The new set, and an old one that differs from it in every file.
mkdir "$tmp/new" "$tmp/old"
"$gen" --bake -o "$tmp/new" "models/$m.toml" >/dev/null || { echo "FAIL set-up: wheelgen on $m"; exit 1; }
for f in $files; do { cat "$tmp/new/$f"; echo "/* old */"; } >"$tmp/old/$f"; done

# Which set each target holds: "old", "new", or "mixed".
set_of() { # dir
    so_old=0 so_new=0
    for f in $files; do
        if cmp -s "$1/$f" "$tmp/old/$f"; then so_old=$((so_old + 1))
        elif cmp -s "$1/$f" "$tmp/new/$f"; then so_new=$((so_new + 1)); fi
    done
    n=$(echo $files | wc -w)
    if [ "$so_old" -eq "$n" ]; then echo old; elif [ "$so_new" -eq "$n" ]; then echo new
    elif [ $((so_old + so_new)) -eq "$n" ]; then echo mixed; else echo broken; fi
}
leftovers() { ls -A "$1" | grep -v '^[a-z0-9_]*\.\(h\|c\|md\)$' | tr '\n' ' '; }

kills=0
calls="openat write fsync rename unlink mkdir flock"
if [ "${WS_SANITIZED:-0}" = 1 ]; then
    echo "skip the kill loop under the sanitizers (SIGKILL leaves them nothing to report; the plain suite runs it)"
    calls=""
fi
for call in $calls; do
    when=1
    while [ "$when" -le 400 ]; do
        d="$tmp/k"; rm -rf "$d"; cp -r "$tmp/old" "$d"
        strace -f -o /dev/null -e "trace=$call" -e "inject=$call:signal=KILL:when=$when" \
            "$gen" --bake -o "$d" "models/$m.toml" >/dev/null 2>&1
        rc=$?
        now=$(set_of "$d")
        if [ "$now" = broken ]; then bad "killed at $call #$when: a target is neither old nor new"; fi
        if [ "$now" = mixed ] && [ ! -f "$d/.wheelgen-journal" ]; then
            bad "killed at $call #$when: a mixed set with no journal to complete it"
        fi
        "$gen" -o "$d" "$other" >/dev/null 2>&1 || bad "after a kill at $call #$when: the next run failed"
        after=$(set_of "$d")
        case "$after" in old | new) ;; *) bad "killed at $call #$when, recovered: the set is $after" ;; esac
        left=$(leftovers "$d")
        [ -z "$left" ] || bad "killed at $call #$when, recovered: left behind: $left"
        [ "$rc" -eq 0 ] && break   # past the last such call: the run completed
        kills=$((kills + 1))
        when=$((when + 1))
    done
done
if [ -n "$calls" ]; then
    if [ "$failed" -eq 0 ]; then ok "$kills kills at every file call: each target old or new, the set whole after the next run"; fi
    [ "$kills" -ge 20 ] || bad "only $kills kill points were reached: the injection did not work"
fi

# Two runs at once: the files of each are one set (compare with two real sets).
mkdir "$tmp/two" "$tmp/baked-only"
cp "$tmp/old/"* "$tmp/two/"
for i in 1 2 3 4 5; do
    "$gen" --bake -o "$tmp/two" "models/$m.toml" >/dev/null 2>&1 &
    "$gen" --bake -o "$tmp/two" "models/$m.toml" >/dev/null 2>&1 &
    wait
done
[ "$(set_of "$tmp/two")" = new ] && [ -z "$(leftovers "$tmp/two")" ] &&
    ok "five pairs of concurrent runs into one folder leave the whole new set, nothing staged" ||
    bad "concurrent runs: the set is $(set_of "$tmp/two"), left: $(leftovers "$tmp/two")"

# Modes are kept; a folder in a target's place is refused, nothing written.
mkdir "$tmp/mode"
cp "$tmp/old/"* "$tmp/mode/"
chmod 0600 "$tmp/mode/$m.h"
chmod 0444 "$tmp/mode/$m.c"
"$gen" --bake -o "$tmp/mode" "models/$m.toml" >/dev/null 2>&1
if [ "$(stat -c %a "$tmp/mode/$m.h")" = 600 ] && [ "$(stat -c %a "$tmp/mode/$m.c")" = 444 ] &&
    [ "$(set_of "$tmp/mode")" = new ]; then
    ok "the new files keep the old files' modes (0600, 0444)"
else
    bad "modes after a run: $(stat -c %a "$tmp/mode/$m.h") and $(stat -c %a "$tmp/mode/$m.c")"
fi
mkdir "$tmp/dir"
cp "$tmp/old/"* "$tmp/dir/"
rm "$tmp/dir/$m.c" && mkdir "$tmp/dir/$m.c"
"$gen" --bake -o "$tmp/dir" "models/$m.toml" >/dev/null 2>"$tmp/err"
rc=$?
if [ "$rc" -eq 1 ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q "$m.c: exists and is not a regular file" "$tmp/err" &&
    [ -d "$tmp/dir/$m.c" ] && cmp -s "$tmp/dir/$m.h" "$tmp/old/$m.h" && [ -z "$(leftovers "$tmp/dir")" ]; then
    ok "a folder in a target's place is refused in one line (exit 1), nothing written"
else
    bad "a folder in a target's place: exit $rc, $(cat "$tmp/err")"
fi

echo "atomic writes: $failed failed"
[ "$failed" -eq 0 ]
