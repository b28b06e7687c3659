// wheel_angles.h: each wheel's angles on the angle symbols of the mechanics:
// cos and sin of its constant angles (alpha, a fixed beta, gamma), of
// alpha + beta, and of its steering angle beta.
#ifndef GEN_WHEEL_ANGLES_H
#define GEN_WHEEL_ANGLES_H

#include "mechanics.h"
#include "model.h"

#include <ginac/ginac.h>
#include <utility>
#include <vector>

// cos and sin of alpha + beta, expanded so that beta's symbols stay polynomial.
struct PlaneAngle {
    GiNaC::ex c, s;
};

// cos and sin of a constant wheel angle (alpha may be atan2 of a position);
// `what` names it in errors, which point at `line`.
std::pair<GiNaC::ex, GiNaC::ex> constant_angle(const Model &m, Mechanics &k, const Wheel &w, const GiNaC::ex &u,
                                               const char *what, long line);

// l, square roots on radical symbols (l = sqrt(a^2 + b^2) for a wheel at (a, b)).
GiNaC::ex length(const Model &m, Mechanics &k, const Wheel &w);

// alpha + beta from cos and sin of beta.
PlaneAngle plane_angle(const Model &m, Mechanics &k, const Wheel &w, const GiNaC::ex &cb, const GiNaC::ex &sb);

// cos beta, sin beta of each wheel on the angle symbols, and for a steerable
// wheel d beta / d sigma_i (its yaw rate is theta dot + sum of those times sigma_i dot).
struct WheelAngle {
    GiNaC::ex cb, sb;
    GiNaC::exvector dbeta;
};

// Per wheel in the model's order; castors' beta are k's angle symbols.
std::vector<WheelAngle> wheel_angles(const Model &m, Mechanics &k);

#endif
