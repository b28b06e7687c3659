"""wheeldyn.simulate and wheeldyn.sweep: wheelsim's runs in-process."""
import ctypes
import math
import os
import shutil
import tempfile

import numpy as np

from ._lib import Error, Output, Summary, run_lib
from .model import Model

# What the messages call --out.
TRAJECTORY = 'the trajectory'
# The options simulate writes itself: the trajectory comes back as an array.
_OWN = ('out', 'format')


def _text(value):
    """An option's value as wheelsim reads it: numbers as the shortest text
    that reads back as the same double, sequences comma-separated."""
    if isinstance(value, (list, tuple, np.ndarray)):
        return ','.join(_text(v) for v in value)
    if isinstance(value, (float, np.floating)):
        return repr(float(value))
    return str(value)


def _argv(m, options):
    """wheelsim's command line for model m and the keyword options: to=(1.5, -0.4, 0)
    is --to 1.5,-0.4,0, goal_tol is --goal-tol, a dict (param, plant_param) one
    --param NAME=VALUE per entry, True a flag, False and None nothing."""
    argv = ['wheelsim', '--model', m.name]
    for name, value in m.params.items():
        if value != m.defaults[name] or math.copysign(1, value) != math.copysign(1, m.defaults[name]):
            argv += ['--param', '%s=%s' % (name, _text(value))]
    for key, value in options.items():
        if key in _OWN:
            raise Error('wheeldyn: simulate returns the trajectory as an array, so %s= is not '
                        'one of its options' % key)
        opt = '--' + key.replace('_', '-')
        if value is None or value is False:
            continue
        if value is True:
            argv.append(opt)
        elif isinstance(value, dict):
            for k, v in value.items():
                argv += [opt, '%s=%s' % (k, _text(v))]
        else:
            argv += [opt, _text(value)]
    return argv


def _summary(m, s, arrays, printed):
    """The summary's figures as a dict, from the values of the run."""
    nt, nx, tau = m.sizes['ntau'], m.nx, m.list('tau')
    q = m.list('q')
    speed = ['d' + q[run_lib.wdpy_driven_q(m._ptr, j)] for j in range(nt)]
    out = {'status': s.status, 'model': m.name, 'rows': s.rows, 't': s.t, 'pose': tuple(s.pose),
           'error_position': s.error_position, 'error_heading': s.error_heading,
           'peak_wheel_speed': dict(zip(speed, arrays[:nt].tolist())),
           'peak_torque': dict(zip(tau, arrays[nt:2 * nt].tolist())),
           'saturated': dict(zip(tau, arrays[2 * nt:3 * nt].tolist())),
           'energy0': s.energy0, 'energy': s.energy, 'work': s.work, 'peak_energy': s.peak_energy,
           'energy_residual': abs(s.energy - s.energy0 - s.work),
           'rhs_evals': s.rhs_evals, 'steps': s.steps, 'jacobian_evals': s.jacobian_evals,
           'wall': s.wall, 'text': printed[0], 'stdout': printed[1]}
    if s.slip and s.mu_wheel >= 0:
        out.update(mu_req=s.mu_req, mu_wheel=m.list('wheel')[s.mu_wheel], mu_t=s.mu_t)
    if s.probed:
        lin = arrays[3 * nt:]
        out['linearization'] = {'t': s.lin_t, 'x': lin[:nx].copy(), 'tau': lin[nx:nx + nt].copy(),
                                'A': lin[nx + nt:nx + nt + nx * nx].reshape(nx, nx).copy(),
                                'B': lin[nx + nt + nx * nx:].reshape(nx, nt).copy()}
    return out


def _run(m, argv):
    nt, nx = m.sizes['ntau'], m.nx
    arrays = np.zeros(3 * nt + nx + nt + nx * nx + nx * nt)
    s, printed = Summary(), Output()
    args = (ctypes.c_char_p * len(argv))(*[a.encode() for a in argv])
    run_lib.wdpy_simulate(len(argv), args, ctypes.byref(s), arrays.ctypes.data_as(
        ctypes.POINTER(ctypes.c_double)), arrays.size, ctypes.byref(printed))
    text = tuple(ctypes.string_at(p).decode() if p else '' for p in (printed.err, printed.out))
    message = printed.message.decode()
    run_lib.wdpy_free(ctypes.byref(printed))
    return s, arrays, text, message


def simulate(model, **options):
    """One wheelsim run of model (a name or a wheeldyn.model) with wheelsim's
    options as keywords; returns (trajectory, summary): the rows as a NumPy
    structured array whose fields are the CSV's columns, and the summary's
    figures as a dict. A run wheelsim ends with a non-zero status raises
    wheeldyn.Error with its message and status, the rows kept and the summary."""
    m = model if isinstance(model, Model) else Model(model)
    folder = tempfile.mkdtemp(prefix='wheeldyn-')
    try:
        path = os.path.join(folder, 'run.npy')
        s, arrays, text, message = _run(m, _argv(m, options) + ['--format', 'npy', '--out', path])
        rows = np.load(path) if os.path.exists(path) and os.path.getsize(path) > 0 else None
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    # The file is gone once the rows are read: the messages name what holds them.
    text = tuple(t.replace(path, TRAJECTORY) for t in text)
    message = message.replace(path, TRAJECTORY)
    summary = _summary(m, s, arrays, text)
    if s.status != 0:
        raise Error(message or 'wheelsim: exit status %d' % s.status, s.status, rows, summary)
    return rows, summary
