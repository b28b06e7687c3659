"""Shared setup of the Python interface's tests: the package from
runtime/python/, the binaries of $BUILD, and the models to check
($WHEELDYN_MODELS, which tests/python_api.sh sets from tests/model_set.sh;
every model of the library without it)."""
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.path.join(ROOT, os.environ.get('BUILD', 'build'))
sys.path.insert(0, os.path.join(ROOT, 'runtime', 'python'))
sys.dont_write_bytecode = True

import wheeldyn  # noqa: E402

MODELS = os.environ.get('WHEELDYN_MODELS', '').split() or wheeldyn.names()
