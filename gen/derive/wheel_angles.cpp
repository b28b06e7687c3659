// wheel_angles.cpp: see wheel_angles.h.
#include "wheel_angles.h"
#include "error.h"

using namespace GiNaC;

std::pair<ex, ex> constant_angle(const Model &m, Mechanics &k, const Wheel &w, const ex &u, const char *what, long line)
{
    return cos_sin(u, {}, k.angles, at_line(m.source, line) + ": wheel '" + w.name + "' " + what);
}

ex length(const Model &m, Mechanics &k, const Wheel &w)
{
    return algebraic(w.l, k.angles, at_line(m.source, w.l_line) + ": wheel '" + w.name + "' l");
}

PlaneAngle plane_angle(const Model &m, Mechanics &k, const Wheel &w, const ex &cb, const ex &sb)
{
    auto a = constant_angle(m, k, w, w.alpha, "alpha", w.alpha_line);
    ex ca = a.first, sa = a.second;
    return {(ca * cb - sa * sb).expand(), (sa * cb + ca * sb).expand()};
}

std::vector<WheelAngle> wheel_angles(const Model &m, Mechanics &k)
{
    std::vector<WheelAngle> out;
    size_t castor = 0;
    for (auto &w : m.wheels) {
        WheelAngle a;
        std::string where = at_line(m.source, w.beta_line) + ": wheel '" + w.name + "' beta";
        if (w.type == WheelType::Castor) {
            const Angle b = k.angles[1 + castor++];
            a.cb = b.c;
            a.sb = b.s;
        } else if (w.type == WheelType::Steerable) {
            auto cs = cos_sin(w.beta, k.steer, k.angles, where);
            a.cb = cs.first;
            a.sb = cs.second;
            for (auto &s : k.steer) a.dbeta.push_back(on_trig_symbols(w.beta.diff(s.sigma), k.steer, k.angles, where, true));
        } else {
            auto cs = constant_angle(m, k, w, w.beta, "beta", w.beta_line);
            a.cb = cs.first;
            a.sb = cs.second;
        }
        out.push_back(a);
    }
    return out;
}
