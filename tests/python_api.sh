#!/bin/sh
# The Python interface: pytest on tests/python/ with Debian's Python, over
# the models of tests/model_set.sh (all of them with WS_FULL=1).
set -eu
cd "$(dirname "$0")/.."
. tests/model_set.sh
WHEELDYN_MODELS=$(model_set generated | paste -sd' ' -)
export WHEELDYN_MODELS PYTHONDONTWRITEBYTECODE=1 MPLBACKEND=Agg
exec /usr/bin/python3 -m pytest -q -p no:cacheprovider tests/python
