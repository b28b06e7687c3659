"""The shared library, build/libwheeldyn.so, through ctypes.

It is found through $WHEELDYN_LIB, else in the build folder of the checkout
this package sits in ($BUILD, default build). Batch calls go through a
CDLL handle, which releases the GIL; runs through a PyDLL handle, which
holds it, because a run redirects the C library's stderr and stdout for its
length and two runs at once would mix their messages.
"""
import ctypes
import os

_ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))


class Error(Exception):
    """A refusal or failure, with the one line wheelsim prints for it."""

    def __init__(self, message, status=2, trajectory=None, summary=None):
        super().__init__(message)
        self.message = message
        self.status = status          # wheelsim's exit status
        self.trajectory = trajectory  # the rows kept, where a run got that far
        self.summary = summary


def _path():
    env = os.environ.get('WHEELDYN_LIB')
    if env:
        return env
    return os.path.join(_ROOT, os.environ.get('BUILD', 'build'), 'libwheeldyn.so')


class Summary(ctypes.Structure):
    """simulate.h's wdpy_summary."""
    _fields_ = [('status', ctypes.c_int), ('model', ctypes.c_int),
                ('rows', ctypes.c_ulong), ('rhs_evals', ctypes.c_ulong),
                ('steps', ctypes.c_ulong), ('jacobian_evals', ctypes.c_ulong),
                ('t', ctypes.c_double), ('pose', ctypes.c_double * 3),
                ('error_position', ctypes.c_double), ('error_heading', ctypes.c_double),
                ('energy0', ctypes.c_double), ('energy', ctypes.c_double),
                ('work', ctypes.c_double), ('peak_energy', ctypes.c_double),
                ('slip', ctypes.c_int), ('mu_wheel', ctypes.c_int),
                ('mu_req', ctypes.c_double), ('mu_t', ctypes.c_double),
                ('wall', ctypes.c_double), ('probed', ctypes.c_int), ('lin_t', ctypes.c_double)]


class Output(ctypes.Structure):
    """simulate.h's wdpy_output."""
    _fields_ = [('err', ctypes.c_void_p), ('out', ctypes.c_void_p), ('message', ctypes.c_char * 1024)]


def _declare(lib):
    P, I, S = ctypes.c_void_p, ctypes.c_int, ctypes.c_char_p
    D = ctypes.POINTER(ctypes.c_double)
    for name, res, args in [
            ('wdpy_model_at', P, [I]), ('wdpy_size', I, [P, S]), ('wdpy_size_key', S, [I]),
            ('wdpy_name', S, [P, S, I]), ('wdpy_model_name', S, [P]), ('wdpy_driven_q', I, [P, I]),
            ('wdpy_model_source', S, [P]), ('wdpy_params_default', None, [P, D]),
            ('wdpy_describe', P, [P]), ('wdpy_text_free', None, [P]), ('wdpy_layout', I, [I]),
            ('wdpy_model_named', P, [S, S, ctypes.c_size_t]),
            ('wdpy_function_count', I, []), ('wdpy_function_name', S, [I]),
            ('wdpy_function_args', S, [I]), ('wdpy_function_outputs', S, [I]),
            ('wdpy_has_function', I, [P, I]),
            ('wdpy_shape', I, [P, I, I, ctypes.POINTER(I), ctypes.POINTER(I)]),
            ('wdpy_call', I, [P, I, ctypes.c_long, ctypes.POINTER(D),
                              ctypes.POINTER(ctypes.c_long), ctypes.POINTER(D)]),
            ('wdpy_simulate', I, [I, ctypes.POINTER(S), ctypes.POINTER(Summary), D,
                                  ctypes.c_size_t, ctypes.POINTER(Output)]),
            ('wdpy_free', None, [ctypes.POINTER(Output)])]:
        f = getattr(lib, name)
        f.restype, f.argtypes = res, args


def _load():
    path = _path()
    if not os.path.exists(path):
        raise ImportError('wheeldyn: %s not found: run `make python` first' % path)
    lib, run_lib = ctypes.CDLL(path), ctypes.PyDLL(path)
    _declare(lib)
    _declare(run_lib)
    if (lib.wdpy_layout(0), lib.wdpy_layout(1)) != (ctypes.sizeof(Summary), ctypes.sizeof(Output)):
        raise ImportError('wheeldyn: %s does not match this package (rebuild it)' % path)
    return lib, run_lib


lib, run_lib = _load()
