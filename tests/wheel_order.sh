#!/bin/sh
# The order of the [[wheel]] blocks does not change the dynamics
# (build/tests/test_same_dynamics: each model reversed and rotated by one, rhs
# at random states and its operation count), on the models of models/ that
# tests/model_set.sh picks (`make check`: every model) and on the test car
# written front wheels first.
set -u
BUILD=${BUILD:-build}
. "$(dirname "$0")/model_set.sh"
names=$(model_set generated) || exit 1
files=tests/forms/f1tenth_front_first.toml
for n in $names; do files="$files models/$n.toml"; done
"$BUILD/tests/test_same_dynamics" --orders $files
