#!/usr/bin/python3
"""The benchmark's peer: HILARE derived with SymPy, as a SymPy user would.

    scripts/bench/sympy_hilare.py [-o DIR] [--simplify none|trigsimp] [--check]

Builds the robot with sympy.physics.mechanics (bodies, frames, contact points),
takes the rolling and no-slip constraints from the contact-point velocities,
forms Kane's equations with nu = [v, omega] independent and the other speeds
dependent, reduces them to H nu' + h = E tau, and writes DIR/sympy_hilare.c
(sympy.cse + ccode) with the same functions as generated/hilare.c:
reduced_mass, reduced_bias, input_map and rhs, taking a flat p[] in model-file
order. Nothing here reads the project's model file or generated code, so the
benchmark's numeric comparison checks two independent derivations.

Speeds are body-frame components, so theta never enters the dynamics (as
gen/derive/mechanics.cpp does for GiNaC); without that, trigsimp
cannot bring the solved constraints back to the paper's S.

--check asserts the derivation against the closed forms (H at
beta = pi/2, E, and A S = 0 for the paper's eq. 11) and exits 1 on failure.
The timings of each stage go to stderr as one line.
"""
import argparse
import os
import random
import sys
import time

T_START = time.perf_counter()
import sympy as sp  # noqa: E402
from sympy.physics.mechanics import (KanesMethod, Point, ReferenceFrame,  # noqa: E402
                                     RigidBody, dynamicsymbols, outer)

T_IMPORT = time.perf_counter()

PARAMS = sp.symbols('m_c I_c m_w I_w I_d r L d', positive=True)  # model-file order
Q_NAMES = ['x', 'y', 'theta', 'beta_castor', 'phi_right', 'phi_left', 'phi_castor']
NU_NAMES = ['v', 'omega']
TAU_NAMES = ['tau_right', 'tau_left']


def derive():
    """Kane's equations of HILARE reduced to nu = [v, omega].

    Returns q, nu, tau (dynamic symbols / symbols), S (q' = S nu), H, h, E."""
    m_c, I_c, m_w, I_w, I_d, r, L, d = PARAMS
    q = dynamicsymbols(' '.join(Q_NAMES))
    x, y, th, be, p1, p2, p3 = q
    # u_x, v: platform velocity along body x and y; omega = theta'.
    u = dynamicsymbols('u_x v omega beta_d phi_right_d phi_left_d phi_castor_d')
    ux, v, om, bd, w1, w2, w3 = u
    tau = sp.symbols(' '.join(TAU_NAMES))

    N = ReferenceFrame('N')
    B = N.orientnew('B', 'Axis', [th, N.z])
    B.set_ang_vel(N, om * N.z)
    C = Point('C')
    C.set_vel(N, ux * B.x + v * B.y)
    kd = [x.diff() - (sp.cos(th) * ux - sp.sin(th) * v),
          y.diff() - (sp.sin(th) * ux + sp.cos(th) * v),
          th.diff() - om, be.diff() - bd, p1.diff() - w1, p2.diff() - w2, p3.diff() - w3]

    bodies = [RigidBody('platform', C, B, m_c, (I_c * outer(B.z, B.z), C))]
    loads, cons = [], []

    def wheel(name, carrier, centre, axle, phi, phid, torque):
        # A disc spinning about `axle` on `carrier`: spin inertia I_w, I_d about
        # every diameter, so the dyadic is invariant under the spin.
        W = carrier.orientnew(name, 'Axis', [phi, axle])
        W.set_ang_vel(carrier, phid * axle)
        ahead = carrier.z ^ axle
        inertia = I_w * outer(axle, axle) + I_d * (outer(carrier.z, carrier.z) + outer(ahead, ahead))
        bodies.append(RigidBody(name, centre, W, m_w, (inertia, centre)))
        contact = centre.locatenew(name + '_contact', -r * carrier.z)
        cons.append(contact.v2pt_theory(centre, N, W).dot(ahead))  # rolling
        cons.append(centre.vel(N).dot(axle))                        # no lateral slip
        if torque is not None:  # motor between carrier and wheel
            loads.extend([(W, torque * axle), (carrier, -torque * axle)])

    # Fixed wheels at l(cos alpha, sin alpha), axle along the same direction.
    for name, alpha, phi, phid, torque in (('right', 0, p1, w1, tau[0]), ('left', sp.pi, p2, w2, tau[1])):
        axle = sp.cos(alpha) * B.x + sp.sin(alpha) * B.y
        centre = C.locatenew(name + '_centre', L * axle)
        centre.v2pt_theory(C, N, B)
        wheel(name, B, centre, axle, phi, phid, torque)
    # Castor: steering axis at (0, -L); the fork F turns by beta; the wheel
    # centre trails the axis by d along -F.x; the axle is -F.y (alpha = -pi/2).
    F = B.orientnew('fork', 'Axis', [be, B.z])
    F.set_ang_vel(B, bd * B.z)
    axis = C.locatenew('castor_axis', -L * B.y)
    axis.v2pt_theory(C, N, B)
    centre = axis.locatenew('castor_centre', -d * F.x)
    centre.v2pt_theory(axis, N, F)
    wheel('castor', F, centre, -F.y, p3, w3, None)

    # The two fixed wheels' no-slip rows coincide; keep an independent set,
    # chosen by rank at a random numeric point.
    u_ind, u_dep = [v, om], [ux, bd, w1, w2, w3]
    J = sp.Matrix(cons).jacobian(u)
    rng = random.Random(1)
    at = {s: rng.uniform(0.5, 1.5) for s in list(q) + list(PARAMS)}
    keep = []
    for i in range(len(cons)):
        if J.extract(keep + [i], list(range(len(u)))).subs(at).rank() == len(keep) + 1:
            keep.append(i)
    cons = [cons[i] for i in keep]

    km = KanesMethod(N, q_ind=q, u_ind=u_ind, kd_eqs=kd, u_dependent=u_dep,
                     velocity_constraints=cons)
    km.kanes_equations(bodies, loads)

    # km.mass_matrix u' = km.forcing holds Kane's two equations on top of the
    # differentiated constraints. Eliminate the dependent accelerations.
    MM, FF, n = km.mass_matrix, km.forcing, len(u_ind)
    X = MM[n:, n:].LUsolve(sp.Matrix.hstack(MM[n:, :n], FF[n:, :]))
    H = MM[:n, :n] - MM[:n, n:] * X[:, :n]
    Cj = sp.Matrix(cons)
    dep = -Cj.jacobian(u_dep).LUsolve(Cj.jacobian(u_ind)) * sp.Matrix(u_ind)
    rest = (FF[:n, :] - MM[:n, n:] * X[:, n:]).subs(dict(zip(u_dep, dep)))
    E = rest.jacobian(tau)
    h = -rest.subs({t: 0 for t in tau})

    # q' = S nu from the kinematic equations and the constraint solution.
    qd = sp.Matrix([sp.solve(k, c.diff())[0] for k, c in zip(kd, q)]).subs(dict(zip(u_dep, dep)))
    S = qd.jacobian(u_ind)
    return q, u_ind, tau, S, H, h, E


def plain(exprs, q, nu):
    """Dynamic symbols -> plain symbols named as the C locals."""
    sub = {f: sp.Symbol(n) for f, n in zip(list(q) + list(nu), Q_NAMES + NU_NAMES)}
    return [sp.Matrix(e).subs(sub) for e in exprs]


def check(q, nu, S, H, h, E):
    """The closed forms at the trailing castor; returns a list of failures."""
    m_c, I_c, m_w, I_w, I_d, r, L, d = PARAMS
    th, be = sp.Symbol('theta'), sp.Symbol('beta_castor')
    S, H, E = plain([S, H, E], q, nu)
    s, c = sp.sin, sp.cos
    A = sp.Matrix([  # eq. 11
        [-s(th), c(th), L, 0, r, 0, 0],
        [s(th), -c(th), L, 0, 0, r, 0],
        [c(th + be), s(th + be), L * c(be), 0, 0, 0, r],
        [c(th), s(th), 0, 0, 0, 0, 0],
        [-c(th), -s(th), 0, 0, 0, 0, 0],
        [s(th + be), -c(th + be), d + L * s(be), d, 0, 0, 0]])
    want = {
        'A S = 0 (eq. 11)': ((A * S).applyfunc(lambda e: sp.simplify(sp.expand_trig(e))), sp.zeros(6, 2)),
        'H at beta = pi/2': (H.subs(be, sp.pi / 2).applyfunc(sp.simplify),
                             sp.diag(m_c + 3 * m_w + 3 * I_w / r**2,
                                     I_c + 2 * I_d + I_d * L**2 / d**2 + 2 * I_w * L**2 / r**2 + 2 * m_w * L**2)),
        'E': (E.applyfunc(sp.simplify), sp.Matrix([[-1 / r, 1 / r], [-L / r, -L / r]])),
        'H symmetric': ((H - H.T).applyfunc(sp.simplify), sp.zeros(2, 2)),
    }
    return [name for name, (got, exp) in want.items() if (got - exp).applyfunc(sp.simplify) != sp.zeros(*exp.shape)]


def c_function(name, args, outputs, out_name, inputs):
    """One C function: locals for the inputs it uses, sympy.cse, then ccode."""
    flat = [e for m in outputs for e in m]
    temps, reduced = sp.cse(flat)
    used = {str(s) for e in flat for s in e.free_symbols}
    lines = ['void %s(%s)' % (name, ', '.join(args)), '{']
    for array, names in inputs:
        if not used.intersection(names):
            lines.append('    (void)%s;' % array)
        for i, n in enumerate(names):
            if n in used:
                lines.append('    const double %s = %s[%d];' % (n, array, i))
    for t, e in temps:
        lines.append('    const double %s = %s;' % (t, sp.ccode(e, standard='C99')))
    for i, e in enumerate(reduced):
        lines.append('    %s[%d] = %s;' % (out_name, i, sp.ccode(e, standard='C99')))
    lines.append('}')
    return '\n'.join(lines)


def emit(q, nu, tau, S, H, h, E):
    S, H, h, E = plain([S, H, h, E], q, nu)
    rhs = (S * sp.Matrix([sp.Symbol(n) for n in NU_NAMES])).col_join(
        H.LUsolve(E * sp.Matrix(tau) - h))
    pnames = [str(s) for s in PARAMS]
    qarg, parg = 'const double q[]', 'const double p[]'
    P, Qi = ('p', pnames), ('q', Q_NAMES)
    funcs = [
        c_function('sympy_hilare_reduced_mass', [qarg, parg, 'double H[]'], [H], 'H', [Qi, P]),
        c_function('sympy_hilare_reduced_bias', [qarg, 'const double nu[]', parg, 'double h[]'], [h], 'h',
                   [Qi, ('nu', NU_NAMES), P]),
        c_function('sympy_hilare_input_map', [qarg, parg, 'double E[]'], [E], 'E', [Qi, P]),
        c_function('sympy_hilare_rhs', ['const double x[]', 'const double tau[]', parg, 'double xdot[]'],
                   [rhs], 'xdot', [('x', Q_NAMES + NU_NAMES), ('tau', TAU_NAMES), P]),
    ]
    head = ['/* Generated by scripts/bench/sympy_hilare.py (SymPy %s): the benchmark peer. */' % sp.__version__,
            '/* p[] = [%s]; arrays row-major, as in generated/hilare.h. */' % ', '.join(pnames),
            '#include <math.h>',
            '']
    protos = ['void sympy_hilare_reduced_mass(const double q[], const double p[], double H[]);',
              'void sympy_hilare_reduced_bias(const double q[], const double nu[], const double p[], double h[]);',
              'void sympy_hilare_input_map(const double q[], const double p[], double E[]);',
              'void sympy_hilare_rhs(const double x[], const double tau[], const double p[], double xdot[]);',
              '']
    return '\n'.join(head + protos) + '\n' + '\n\n'.join(funcs) + '\n'


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('-o', dest='outdir', default='.', help='output directory (default .)')
    ap.add_argument('--simplify', choices=['none', 'trigsimp'], default='none',
                    help='simplify H, h and E entry by entry before CSE (default none)')
    ap.add_argument('--check', action='store_true', help='assert the closed forms at the trailing castor')
    a = ap.parse_args()
    if not os.path.isdir(a.outdir):
        sys.exit('sympy_hilare.py: -o %s: not a directory' % a.outdir)

    t0 = time.perf_counter()
    q, nu, tau, S, H, h, E = derive()
    t1 = time.perf_counter()
    if a.simplify == 'trigsimp':
        H, h, E = (m.applyfunc(sp.trigsimp) for m in (H, h, E))
    t2 = time.perf_counter()
    src = emit(q, nu, tau, S, H, h, E)
    path = os.path.join(a.outdir, 'sympy_hilare.c')
    with open(path + '.tmp', 'w') as f:
        f.write(src)
    os.replace(path + '.tmp', path)
    t3 = time.perf_counter()
    print('sympy_hilare: import %.3f s, derive %.3f s, simplify(%s) %.3f s, cse+ccode %.3f s, total %.3f s'
          % (T_IMPORT - T_START, t1 - t0, a.simplify, t2 - t1, t3 - t2, t3 - T_START), file=sys.stderr)
    if a.check:
        bad = check(q, nu, S, H, h, E)
        for b in bad:
            print('sympy_hilare.py: check failed: %s' % b, file=sys.stderr)
        if bad:
            sys.exit(1)
        print('sympy_hilare: closed-form checks passed', file=sys.stderr)


if __name__ == '__main__':
    main()
