"""Every descriptor function through wheeldyn, over a batch, bit for bit
against the static build's functions called point by point
(python_reference), with the parameters per point and broadcast."""
import os
import subprocess
import zlib

import numpy as np
import pytest

import wheeldyn
from conftest import BUILD, MODELS

N = 6   # points per batch


@pytest.mark.parametrize('name', MODELS)
def test_functions_bitwise(name, tmp_path):
    m = wheeldyn.model(name)
    rng = np.random.default_rng(zlib.crc32(name.encode()))
    base = m.param_vector()
    ours = {}
    for f in m.functions:
        fn = getattr(m, f)
        args = [rng.uniform(-1.5, 1.5, (N, size)) for size in fn.in_sizes[:-1]]
        # Parameters near the defaults, one vector per point; then the
        # model's own, broadcast (stride 0).
        p = base * (1 + 0.1 * rng.uniform(-1, 1, (N, base.size)))
        out_batched = fn(*args, p=p)
        # (A function of p alone has nothing to broadcast it over.)
        out_broadcast = fn(*args) if args else fn(p=np.tile(base, (N, 1)))
        points = [np.concatenate([a[i] for a in args] + [p[i]]) for i in range(N)]
        points += [np.concatenate([a[i] for a in args] + [base]) for i in range(N)]
        np.concatenate(points).tofile(str(tmp_path / (f + '.in')))
        results = []
        for out in (out_batched, out_broadcast):
            outs = out if isinstance(out, tuple) else (out,)
            assert all(o.shape[0] == N for o in outs), f
            results += [np.concatenate([np.ravel(o[i]) for o in outs]) for i in range(N)]
        ours[f] = np.concatenate(results)
        # One point alone gives the batch's first row.
        single = fn(*[a[0] for a in args], p=p[0])
        first = out_batched
        for s, b in zip(single if isinstance(single, tuple) else (single,),
                        first if isinstance(first, tuple) else (first,)):
            assert np.asarray(s).tobytes() == b[0].tobytes(), f
    subprocess.run([os.path.join(BUILD, 'tests', 'python', 'python_reference'), name,
                    str(tmp_path)] + m.functions, check=True)
    for f, mine in ours.items():
        ref = np.fromfile(str(tmp_path / (f + '.out')))
        assert ref.size == mine.size, '%s.%s: %d values, the C program %d' % (name, f, mine.size, ref.size)
        assert ref.tobytes() == mine.tobytes(), '%s.%s differs from the C results' % (name, f)


def test_params_dict():
    m = wheeldyn.model(MODELS[0])
    names = m.describe()['params']
    assert list(m.params) == [p['name'] for p in names]
    assert m.params == m.defaults
    first = names[0]['name']
    x = np.linspace(0.1, 0.9, m.nx)
    tau = np.linspace(0.2, 0.5, m.sizes['ntau'])
    changed = m.param_vector()
    changed[0] *= 1.25
    expected = m.rhs(x, tau, p=changed)
    assert m.rhs(x, tau, p={first: changed[0]}).tobytes() == expected.tobytes()
    assert m.rhs(x, tau).tobytes() != expected.tobytes()
    m.params[first] = changed[0]
    assert m.rhs(x, tau).tobytes() == expected.tobytes()
    assert m.defaults[first] != m.params[first]
    with pytest.raises(wheeldyn.Error):
        m.params['no_such_parameter'] = 1.0
    with pytest.raises(wheeldyn.Error):
        m.rhs(x[:-1], tau)


def test_describe_is_wheelsims():
    for name in MODELS:
        text = subprocess.run([os.path.join(BUILD, 'wheelsim'), '--describe', name], check=True,
                              capture_output=True, text=True).stdout
        d = wheeldyn.model(name).describe()
        assert d['text'] == text
        assert d['name'] == name and d['sizes']['nx'] == len(d['q']) + len(d['nu'])


def test_unknown_model():
    r = subprocess.run([os.path.join(BUILD, 'wheelsim'), '--model', 'no_such_model'],
                       capture_output=True, text=True)
    with pytest.raises(wheeldyn.Error) as e:
        wheeldyn.model('no_such_model')
    assert r.returncode == e.value.status == 2
    assert e.value.message == r.stderr.strip()


def test_out_arrays():
    """out= writes the results into the caller's arrays, the same bits, and
    refuses an array of another shape."""
    m = wheeldyn.model(MODELS[0])
    rng = np.random.default_rng(1)
    x = rng.uniform(-1, 1, (4, m.nx))
    tau = rng.uniform(-1, 1, m.sizes['ntau'])
    Jx, Jtau = m.rhs_jacobian(x, tau)
    bufs = (np.full(Jx.shape, np.nan), np.full(Jtau.shape, np.nan))
    m.rhs_jacobian(x, tau, out=bufs)
    assert bufs[0].tobytes() == Jx.tobytes() and bufs[1].tobytes() == Jtau.tobytes()
    y = np.full(m.nx, np.nan)
    m.rhs(x[0], tau, out=y)
    assert y.tobytes() == m.rhs(x[0], tau).tobytes()
    T = np.full(4, np.nan)
    m.kinetic_energy(x, out=T)
    assert T.tobytes() == m.kinetic_energy(x).tobytes()
    with pytest.raises(wheeldyn.Error):
        m.rhs(x, tau, out=np.empty((3, m.nx)))
    with pytest.raises(wheeldyn.Error):
        m.rhs(x, tau, out=np.empty((4, m.nx), dtype=np.float32))
