"""wheeldyn.simulate against wheelsim itself: the same rows, value for value
(the CSV's numbers read back exactly), the same exit status and one-line
message, and a summary whose values are the ones wheelsim prints."""
import math
import os
import subprocess

import numpy as np
import pytest

import wheeldyn
from conftest import BUILD, MODELS
from wheeldyn.simulate import TRAJECTORY

WHEELSIM = os.path.join(BUILD, 'wheelsim')


def wheelsim(tmp_path, args):
    """wheelsim's exit status, its rows as a structured array (None without
    a CSV) and its stderr."""
    csv = tmp_path / 'run.csv'
    if csv.exists():
        csv.unlink()
    r = subprocess.run([WHEELSIM] + args + ['--out', str(csv)], capture_output=True, text=True)
    rows = None
    if csv.exists() and csv.stat().st_size > 0:
        lines = csv.read_text().splitlines()
        names = lines[0].split(',')
        values = [[float(v) for v in line.split(',')] for line in lines[1:]]
        rows = np.array([tuple(v) for v in values], dtype=[(n, '<f8') for n in names])
    return r.returncode, rows, r.stderr


def same_rows(a, b):
    """Equal field names and values; NaN (no plan) equals NaN."""
    assert a.dtype.names == b.dtype.names
    assert a.shape == b.shape
    for n in a.dtype.names:
        x, y = a[n], b[n]
        both_nan = np.isnan(x) & np.isnan(y)
        assert np.array_equal(np.where(both_nan, 0, x), np.where(both_nan, 0, y)), n
        assert np.array_equal(np.signbit(x[~both_nan]), np.signbit(y[~both_nan])), n


def failure_line(stderr, name):
    """The line that says why wheelsim failed: its last message that is not
    the summary's first line."""
    lines = [l for l in stderr.splitlines()
             if l.startswith('wheelsim: ') and not l.startswith('wheelsim: %s, controller ' % name)]
    return lines[-1]


def compare(tmp_path, name, args, **options):
    status, rows, stderr = wheelsim(tmp_path, ['--model', name] + args)
    try:
        ours, summary = wheeldyn.simulate(name, **options)
        assert status == 0, 'wheelsim failed where simulate did not: %s' % stderr
    except wheeldyn.Error as e:
        assert status == e.status != 0
        assert e.message == failure_line(stderr, name).replace(str(tmp_path / 'run.csv'), TRAJECTORY)
        ours, summary = e.trajectory, e.summary
    if rows is None:
        assert ours is None or ours.size == 0
    else:
        same_rows(rows, ours)
    return summary, stderr, ours


@pytest.mark.parametrize('name', MODELS)
def test_default_run(name, tmp_path):
    """The paper's manoeuvre, or the refusal, per model."""
    compare(tmp_path, name, [])


@pytest.mark.parametrize('name', MODELS)
def test_options(name, tmp_path):
    """Keywords map to the long options: sequences, a dict, a flag."""
    m = wheeldyn.model(name)
    first = m.describe()['params'][0]
    value = first['default'] * 1.1
    torque = [0.3 + 0.1 * k for k in range(m.sizes['ntau'])]
    args = ['--controller', 'none', '--torque', ','.join(repr(t) for t in torque), '--tf', '1.5',
            '--dt-out', '0.05', '--plant-param', '%s=%r' % (first['name'], value), '--exact-output']
    summary, stderr, rows = compare(tmp_path, name, args, controller='none', torque=torque, tf=1.5,
                                    dt_out=0.05, plant_param={first['name']: value},
                                    exact_output=True)
    # The summary's values are those wheelsim prints.
    assert summary['rows'] == rows.size
    assert summary['pose'] == (rows['x'][-1], rows['y'][-1], rows['theta'][-1])
    line = next(l for l in stderr.splitlines() if l.startswith('  peak torque:'))
    units = m.list('tau_unit') or ['N m'] * m.sizes['ntau']
    assert line == '  peak torque:     ' + ','.join(
        ' |%s| %.6g %s' % (t, v, u) for (t, v), u in zip(summary['peak_torque'].items(), units))
    line = next(l for l in stderr.splitlines() if l.startswith('  rhs evaluations:'))
    assert line.startswith('  rhs evaluations:  %d (%d steps' % (summary['rhs_evals'], summary['steps']))
    for k, t in enumerate(m.list('tau')):
        assert summary['peak_torque'][t] == torque[k]


def test_bad_option(tmp_path):
    name = MODELS[0]
    compare(tmp_path, name, ['--tf', '-1'], tf=-1)
    with pytest.raises(wheeldyn.Error):
        wheeldyn.simulate(name, out='x.csv')


def test_model_params_reach_the_run(tmp_path):
    """A field set in model.params is the run's --param."""
    m = wheeldyn.model(MODELS[0])
    first = next(iter(m.params))
    m.params[first] = m.params[first] * 0.9
    args = ['--controller', 'none', '--torque', ','.join(['0.5'] * m.sizes['ntau']), '--tf', '1',
            '--param', '%s=%r' % (first, m.params[first])]
    status, rows, _ = wheelsim(tmp_path, ['--model', m.name] + args)
    ours, _ = wheeldyn.simulate(m, controller='none', torque=[0.5] * m.sizes['ntau'], tf=1)
    assert status == 0
    same_rows(rows, ours)


def test_sweep(tmp_path):
    """Each row is the run simulate gives for it; a refused row is recorded
    with wheelsim's message, and the others still run."""
    name = MODELS[0]
    m = wheeldyn.model(name)
    first = next(iter(m.params))
    d = m.defaults[first]
    values = [d * 0.9, -d if d else -1.0, d * 1.2]
    common = dict(controller='none', torque=[0.4] * m.sizes['ntau'], tf=1)
    res = wheeldyn.sweep(name, {first: values, 'run': [10, 11, 12]}, **common)
    assert list(res['run']) == [10, 11, 12]
    for i, v in enumerate(values):
        try:
            _, s = wheeldyn.simulate(name, param={first: v}, **common)
            assert res['status'][i] == 0 and res['message'][i] == ''
            assert res['rhs_evals'][i] == s['rhs_evals']
            assert res['error_position'][i] == s['error_position']
        except wheeldyn.Error as e:
            assert res['status'][i] == e.status and res['message'][i] == e.message
            assert math.isnan(res['rhs_evals'][i])
    assert list(res['status'] == 0) != [False] * 3


def test_linearization_values(tmp_path):
    """--linearize's x*, tau*, A and B come back as the values wheelsim prints
    (to its 10 digits), and the printed text is wheelsim's own."""
    m = next(wheeldyn.model(n) for n in MODELS if 'rhs_jacobian' in wheeldyn.model(n).functions)
    torque = [0.5] * m.sizes['ntau']
    args = ['--model', m.name, '--controller', 'none', '--torque', ','.join(['0.5'] * len(torque)),
            '--tf', '1', '--linearize', '0.5', '--out', str(tmp_path / 'run.csv')]
    text = subprocess.run([WHEELSIM] + args, capture_output=True, text=True)
    try:
        _, s = wheeldyn.simulate(m, controller='none', torque=torque, tf=1, linearize=0.5)
    except wheeldyn.Error as e:
        pytest.fail('simulate failed where wheelsim exits %d: %s' % (text.returncode, e))
    assert text.returncode == 0
    assert s['stdout'] == text.stdout
    lin = s['linearization']
    assert lin['t'] == 0.5 and lin['A'].shape == (m.nx, m.nx) and lin['B'].shape == (m.nx, len(torque))
    lines = text.stdout.splitlines()
    a_rows = lines[lines.index(next(l for l in lines if l.startswith('A = '))) + 2:][:m.nx]
    for r, line in enumerate(a_rows):
        assert line.split()[1:] == ['%.10e' % v for v in lin['A'][r]]
