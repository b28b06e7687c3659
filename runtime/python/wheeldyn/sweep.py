"""wheeldyn.sweep: one simulation per row of a table, in-process."""
import numpy as np

from ._lib import Error
from .model import Model
from .simulate import simulate

_GOAL = ('to_x', 'to_y', 'to_theta')


def _columns(table):
    """The table as {column: 1-D array}: a dict of sequences or a pandas DataFrame."""
    if hasattr(table, 'to_dict') and hasattr(table, 'columns'):
        table = {str(c): table[c].to_numpy() for c in table.columns}
    cols = {k: np.asarray(v) for k, v in table.items()}
    if not cols:
        raise Error('wheeldyn: sweep: the table has no columns')
    lengths = {len(v) for v in cols.values()}
    if len(lengths) != 1 or 0 in lengths:
        raise Error('wheeldyn: sweep: the columns must have one length, at least 1 (they have %s)'
                    % sorted(lengths))
    return cols, lengths.pop()


def _row_options(m, cols, i, options):
    """simulate's keywords for row i: a parameter's column sets it for plant and
    controller (--param), plant.NAME for the plant alone (--plant-param),
    to_x, to_y, to_theta the goal (--to, all three), run is the row's id, and
    any other column is the simulate keyword of its name."""
    opts = dict(options)
    param, plant = dict(opts.pop('param', {}) or {}), dict(opts.pop('plant_param', {}) or {})
    goal = [c for c in _GOAL if c in cols]
    if goal and len(goal) != 3:
        raise Error('wheeldyn: sweep: columns %s need all of %s' % (', '.join(goal), ', '.join(_GOAL)))
    for c, v in cols.items():
        if c == 'run' or c in _GOAL:
            continue
        value = v[i].item() if hasattr(v[i], 'item') else v[i]
        if c in m.params:
            param[c] = value
        elif c.startswith('plant.') and c[6:] in m.params:
            plant[c[6:]] = value
        else:
            opts[c] = value
    if goal:
        opts['to'] = tuple(float(cols[c][i]) for c in _GOAL)
    if param:
        opts['param'] = param
    if plant:
        opts['plant_param'] = plant
    return opts


def _result_row(m, summary):
    speed, tau = summary['peak_wheel_speed'], summary['peak_torque']
    return ([summary['error_position'], summary['error_heading']] + list(tau.values()) +
            list(speed.values()) + [summary.get('mu_req', np.nan), summary['energy_residual'],
                                    summary['rhs_evals'], summary['steps'], summary['wall']])


def sweep(model, table, **options):
    """Runs one simulation per row of table (a dict of equal-length columns, or
    a pandas DataFrame) with the other options applied to every row; returns
    a structured array with one record per row: run (the id column, else the
    row's index), the row's inputs, status (wheelsim's exit status), message
    (its one line, "" on success), the final errors to the goal, the peak
    torques and wheel speeds, mu_req, the energy residual, the rhs
    evaluations, the steps and the wall time. A refused or failed row is
    recorded as such and the others still run."""
    m = model if isinstance(model, Model) else Model(model)
    cols, n = _columns(table)
    names = None
    records = []
    for i in range(n):
        status, message = 0, ''
        try:
            _, summary = simulate(m, **_row_options(m, cols, i, options))
        except Error as e:
            status, message, summary = e.status, e.message, e.summary
        if names is None and summary is not None:
            names = (['error_position', 'error_heading'] + ['peak_' + t for t in summary['peak_torque']]
                     + ['peak_' + s for s in summary['peak_wheel_speed']]
                     + ['mu_req', 'energy_residual', 'rhs_evals', 'steps', 'wall'])
        ran = summary is not None and summary['rows'] > 0
        records.append((status, message, _result_row(m, summary) if ran else None))
    if names is None:
        raise Error(records[0][1] or 'wheeldyn: sweep: no row ran')
    run = cols['run'] if 'run' in cols else np.arange(n)
    inputs = [c for c in cols if c != 'run']
    width = max(1, max(len(r[1]) for r in records))
    dtype = ([('run', run.dtype)] + [(c, cols[c].dtype) for c in inputs] +
             [('status', 'i4'), ('message', 'U%d' % width)] + [(c, 'f8') for c in names])
    out = np.zeros(n, dtype=dtype)
    out['run'] = run
    for c in inputs:
        out[c] = cols[c]
    for i, (status, message, values) in enumerate(records):
        out['status'][i], out['message'][i] = status, message
        for c, v in zip(names, values or [np.nan] * len(names)):
            out[c][i] = v
    return out
