"""wheeldyn: the generated models and the wheelsim runtime from Python.

    import wheeldyn
    m = wheeldyn.model('hilare')          # m.describe(), m.params, m.rhs(x, tau), ...
    rows, summary = wheeldyn.simulate('hilare', to=(1.5, -0.4, 0), tf=4)
    results = wheeldyn.sweep('hilare', {'m_c': [80, 94, 110]})

Needs build/libwheeldyn.so (`make python`), ctypes and NumPy.
"""
from ._lib import Error
from .model import Model, model, names
from .simulate import simulate
from .sweep import sweep

__all__ = ['Error', 'Model', 'model', 'names', 'simulate', 'sweep']
