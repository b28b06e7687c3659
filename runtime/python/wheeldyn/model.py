"""wheeldyn.model(NAME): one generated model, its parameters and its
functions on NumPy arrays, found through the runtime's model registry."""
import ctypes

import numpy as np

from ._lib import Error, lib

_D = ctypes.POINTER(ctypes.c_double)


def names():
    """The models linked into the library, in registry order."""
    out, i = [], 0
    while lib.wdpy_model_at(i):
        out.append(lib.wdpy_model_name(lib.wdpy_model_at(i)).decode())
        i += 1
    return out


class Params(dict):
    """The parameter struct as a dict: its fields in model-file order; a
    field may be set but not added or removed."""

    def __setitem__(self, key, value):
        if key not in self:
            raise Error('wheeldyn: %r is no parameter of this model (%s)' % (key, ', '.join(self)))
        dict.__setitem__(self, key, float(value))

    def __delitem__(self, key):
        raise Error('wheeldyn: a parameter cannot be removed')

    def update(self, *args, **kw):
        for k, v in dict(*args, **kw).items():
            self[k] = v


class Function:
    """One generated function, evaluated over a leading batch axis in C.

    Each argument is one point (shape (d,)) or a batch (n, d); p is None
    (the model's params), a dict of fields to change, or a vector (nparam,)
    or batch (n, nparam). The results have the batch axis first when any
    argument has one, and matrices their (rows, columns). out= takes arrays
    to write them into (one, or a tuple of one per output), float64,
    C-contiguous and of the results' shapes, so that a loop reuses them."""

    def __init__(self, model, k):
        self.model, self.k = model, k
        self.name = lib.wdpy_function_name(k).decode()
        self.args = lib.wdpy_function_args(k).decode().split()
        self.outputs = lib.wdpy_function_outputs(k).decode().split()
        shapes = []
        for j in range(len(self.args) + 1 + len(self.outputs)):
            r, c = ctypes.c_int(), ctypes.c_int()
            lib.wdpy_shape(model._ptr, k, j, ctypes.byref(r), ctypes.byref(c))
            shapes.append((r.value, c.value))
        self.in_sizes = [r * c for r, c in shapes[:len(self.args) + 1]]
        self.out_shapes = [(r,) if c == 1 else (r, c) for r, c in shapes[len(self.args) + 1:]]
        self.__doc__ = '%s.%s(%s) -> %s' % (model.name, self.name,
                                            ', '.join(self.args + ['p=None']), ', '.join(self.outputs))

    def __repr__(self):
        return '<wheeldyn function %s>' % self.__doc__

    def _outputs(self, n, out):
        shapes = [((1 if n is None else n),) + s for s in self.out_shapes]
        if out is None:
            return [np.empty(s) for s in shapes]
        outs = list(out) if isinstance(out, tuple) else [out]
        want = [s[1:] if n is None else s for s in shapes]
        if self.out_shapes == [(1,)]:
            want = [w[:-1] for w in want]
        if len(outs) != len(shapes) or any(
                not isinstance(o, np.ndarray) or o.dtype != np.float64 or not o.flags.c_contiguous
                or not o.flags.writeable or o.shape != w for o, w in zip(outs, want)):
            raise Error('wheeldyn: %s: out must be %s: float64, C-contiguous, writeable'
                        % (self.name, ', '.join(str(w) for w in want)))
        return [o.reshape(s) for o, s in zip(outs, shapes)]

    def __call__(self, *args, p=None, out=None):
        if len(args) != len(self.args):
            raise Error('wheeldyn: %s takes %d arguments (%s) besides p, not %d'
                        % (self.name, len(self.args), ', '.join(self.args), len(args)))
        arrays = [np.ascontiguousarray(a, dtype=np.float64) for a in args]
        arrays.append(self.model.param_vector(p))
        n = None
        for name, a, size in zip(self.args + ['p'], arrays, self.in_sizes):
            if a.ndim not in (1, 2) or a.shape[-1] != size:
                raise Error('wheeldyn: %s: %s has shape %s, not (%d,) or (n, %d)'
                            % (self.name, name, a.shape, size, size))
            if a.ndim == 2:
                if n is not None and a.shape[0] != n:
                    raise Error('wheeldyn: %s: %s has %d points, the other arguments %d'
                                % (self.name, name, a.shape[0], n))
                n = a.shape[0]
        count = 1 if n is None else n
        outs = self._outputs(n, out)
        ins = (_D * len(arrays))(*[a.ctypes.data_as(_D) for a in arrays])
        strides = (ctypes.c_long * len(arrays))(*[a.shape[-1] if a.ndim == 2 else 0 for a in arrays])
        ptrs = (_D * len(outs))(*[o.ctypes.data_as(_D) for o in outs])
        lib.wdpy_call(self.model._ptr, self.k, count, ins, strides, ptrs)
        if n is None:
            outs = [o[0] for o in outs]
        if self.out_shapes == [(1,)]:
            outs = [o[..., 0] for o in outs]
        return outs[0] if len(outs) == 1 else tuple(outs)


class Model:
    """A model of the registry: its sizes, names, parameters and functions.

    Every function the model has is an attribute (m.rhs, m.rhs_jacobian, ...);
    m.functions lists them."""

    def __init__(self, name):
        msg = ctypes.create_string_buffer(1024)
        self._ptr = lib.wdpy_model_named(name.encode(), msg, len(msg))
        if not self._ptr:
            raise Error(msg.value.decode(), 2)
        self.name = lib.wdpy_model_name(self._ptr).decode()
        self.source = lib.wdpy_model_source(self._ptr).decode()
        self.sizes, i = {}, 0
        while lib.wdpy_size_key(i):
            key = lib.wdpy_size_key(i)
            self.sizes[key.decode()] = lib.wdpy_size(self._ptr, key)
            i += 1
        self.nx = self.sizes['nq'] + self.sizes['nnu']
        d = np.empty(self.sizes['nparam'])
        lib.wdpy_params_default(self._ptr, d.ctypes.data_as(_D))
        self.defaults = dict(zip(self.list('param'), d.tolist()))
        self.params = Params(self.defaults)
        self.functions = []
        for k in range(lib.wdpy_function_count()):
            if lib.wdpy_has_function(self._ptr, k):
                f = Function(self, k)
                setattr(self, f.name, f)
                self.functions.append(f.name)

    def __repr__(self):
        return '<wheeldyn model %s from %s>' % (self.name, self.source)

    def list(self, which):
        """Names of one list: q, nu, tau, param, param_unit, param_doc, wheel, check, tau_unit
        (empty for a model whose inputs are all torques in N m)."""
        out, i = [], 0
        while True:
            s = lib.wdpy_name(self._ptr, which.encode(), i)
            if s is None:
                return out
            out.append(s.decode())
            i += 1

    @property
    def state_names(self):
        """x = [q; nu]."""
        return self.list('q') + self.list('nu')

    def param_vector(self, p=None):
        """The parameter vector of p: None (self.params), a dict of fields
        that change self.params, or an array (nparam,) or (n, nparam)."""
        if p is None or isinstance(p, dict):
            values = Params(self.params)
            values.update(p or {})
            return np.array(list(values.values()), dtype=np.float64)
        return np.ascontiguousarray(p, dtype=np.float64)

    def describe(self):
        """The model as wheelsim --describe gives it, as data; 'text' is its output."""
        ptr = lib.wdpy_describe(self._ptr)
        text = ctypes.string_at(ptr).decode() if ptr else ''
        lib.wdpy_text_free(ptr)
        params = [{'name': n, 'default': self.defaults[n], 'unit': u, 'doc': d}
                  for n, u, d in zip(self.list('param'), self.list('param_unit'), self.list('param_doc'))]
        return {'name': self.name, 'source': self.source,
                'class': (self.sizes['mobility_degree'], self.sizes['steer_degree']),
                'sizes': dict(self.sizes, nx=self.nx), 'q': self.list('q'), 'nu': self.list('nu'),
                'tau': self.list('tau'), 'wheels': self.list('wheel'), 'params': params,
                'functions': list(self.functions), 'text': text}


def model(name):
    """The model called name, as wheelsim --model names it."""
    return Model(name)
