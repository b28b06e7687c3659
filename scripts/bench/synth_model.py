#!/usr/bin/python3
"""Write a synthetic wheeled robot with N wheels, for the scaling benchmark.

    scripts/bench/synth_model.py N OUT.toml

The robot is models/diffdrive.toml's: forward is body +x, two driven fixed
wheels at (0, +-L), mass centre at (a, 0); plus N - 2 passive castors (N >= 3).
Castor k sits at distance 0.20 + 0.01 k m from C in direction alpha_k, which
cycles through 0, pi/2, pi, -pi/2: angles whose sine and cosine are exact, so
the derivation's cost grows with the number of wheels and not with irrational
constants. No castor axis coincides with a fixed wheel (those are at 0.17 m).
All castors share one set of wheel parameters. The model is named synN.
"""
import os
import sys

ALPHAS = ['0', 'pi/2', 'pi', '-pi/2']

HEAD = '''# Synthetic model for the scaling benchmark: written by scripts/bench/synth_model.py.
name = "syn{n}"

[parameters]
m_c = {{ value = "30", unit = "kg", doc = "platform mass" }}
I_c = {{ value = "m_c*(0.4^2 + 0.3^2)/12", unit = "kg m^2", doc = "platform yaw inertia about its mass centre" }}
a   = {{ value = "0.05", unit = "m", doc = "mass centre ahead of the axle midpoint" }}
L   = {{ value = "0.17", unit = "m", doc = "half the track width" }}
r   = {{ value = "0.05", unit = "m", doc = "driven wheel radius" }}
m_w = {{ value = "1.2", unit = "kg", doc = "driven wheel mass" }}
I_w = {{ value = "0.5*m_w*r^2", unit = "kg m^2", doc = "driven wheel spin inertia" }}
I_d = {{ value = "0.25*m_w*r^2", unit = "kg m^2", doc = "driven wheel yaw inertia" }}
e   = {{ value = "0.03", unit = "m", doc = "castor offset" }}
r_k = {{ value = "0.025", unit = "m", doc = "castor wheel radius" }}
m_k = {{ value = "0.15", unit = "kg", doc = "castor wheel mass" }}
I_k = {{ value = "0.5*m_k*r_k^2", unit = "kg m^2", doc = "castor wheel spin inertia" }}
J_k = {{ value = "0.25*m_k*r_k^2", unit = "kg m^2", doc = "castor wheel yaw inertia" }}

[platform]
mass = "m_c"
inertia = "I_c"
com = ["a", "0"]
'''

FIXED = '''
[[wheel]]
name = "{name}"
type = "fixed"
alpha = "{alpha}"
l = "L"
beta = "{beta}"
radius = "r"
mass = "m_w"
spin_inertia = "I_w"
yaw_inertia = "I_d"
driven = true
'''

CASTOR = '''
[[wheel]]
name = "castor{k}"
type = "castor"
alpha = "{alpha}"
l = "{l}"
offset = "e"
radius = "r_k"
mass = "m_k"
spin_inertia = "I_k"
yaw_inertia = "J_k"
driven = false
'''

TAIL = '''
[[velocity]]
name = "v"
body = [1, 0, 0]
doc = "forward speed of the axle midpoint along body +x"
unit = "m/s"

[[velocity]]
name = "omega"
body = [0, 0, 1]
doc = "yaw rate, theta dot"
unit = "rad/s"
'''


def model(n):
    parts = [HEAD.format(n=n),
             FIXED.format(name='right', alpha='-pi/2', beta='pi'),
             FIXED.format(name='left', alpha='pi/2', beta='0')]
    for k in range(n - 2):
        parts.append(CASTOR.format(k=k, alpha=ALPHAS[k % len(ALPHAS)], l='%.2f' % (0.20 + 0.01 * k)))
    parts.append(TAIL)
    return ''.join(parts)


def main():
    if len(sys.argv) != 3:
        sys.exit('usage: synth_model.py N OUT.toml')
    try:
        n = int(sys.argv[1])
    except ValueError:
        n = 0
    if n < 3:
        sys.exit('synth_model.py: N: %r is not an integer >= 3' % sys.argv[1])
    out = sys.argv[2]
    with open(out + '.tmp', 'w') as f:
        f.write(model(n))
    os.replace(out + '.tmp', out)


if __name__ == '__main__':
    main()
