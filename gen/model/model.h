// model.h: a robot model as data, the output of the model-file stage and the
// input of the mechanics stage. Geometry and inertia are GiNaC expressions in
// the parameter symbols, so the generated code keeps them symbolic.
#ifndef GEN_MODEL_H
#define GEN_MODEL_H

#include <ginac/ginac.h>
#include <string>
#include <vector>

struct Parameter {
    std::string name, unit, doc;
    GiNaC::symbol sym;      // the parameter in every derived expression
    GiNaC::ex definition;   // default, an expression of other parameters
    std::string text;       // the definition as written in the model file
    double value = 0;       // the default evaluated in dependency order
    long line = 0;
    // The parameters its definition reads, in file order: a derived parameter
    // (non-empty) is recomputed from them whenever one of them changes.
    std::vector<std::string> from;
    bool derived() const { return !from.empty(); }
};

// A DC gearmotor on a joint: the rotor turns at n qdot_j; its voltage u_j is
// the joint's input, with the current algebraic, i = (u - k_e n qdot_j) / R,
// and the torque on the joint n k_t i.
struct Motor {
    bool present = false;
    GiNaC::ex ratio, k_t, k_e, resistance, rotor_inertia;
    long line = 0;
};

// Friction on a joint: viscous b qdot plus Coulomb c qdot / sqrt(qdot^2 + s^2),
// smooth through zero rate at the speed scale s.
struct Friction {
    bool present = false;
    GiNaC::ex viscous = 0, coulomb = 0, speed_scale = 0;
};

// What drives and brakes one joint besides an ideal torque.
struct Drive {
    Motor motor;
    Friction friction;
    bool any() const { return motor.present || friction.present; }
};

// Campion's wheel types: fixed, centred orientable (steerable), off-centred
// orientable (castor) and Swedish (mecanum or omni, massless free rollers).
enum class WheelType { Fixed, Castor, Steerable, Swedish };

// One wheel in Campion's description: its axis (fixed or steerable wheel
// centre, castor steering axis, Swedish wheel centre) sits at
// l (cos alpha, sin alpha) in the body frame.
struct Wheel {
    std::string name;
    WheelType type = WheelType::Fixed;
    GiNaC::ex alpha, l;
    GiNaC::ex beta;     // fixed, Swedish: constant; steerable: of the steering coordinates
    GiNaC::ex gamma;    // Swedish: roller angle
    GiNaC::ex offset;   // castors: d, steering axis to wheel centre
    GiNaC::ex radius, mass, spin_inertia, yaw_inertia;
    bool driven = false;
    bool steer_driven = false;  // castors: a motor turns beta
    Drive spin, pivot;          // on phi; on a castor's beta
    // Castors: the range [lo, hi] of beta, rad, that the fork reaches; lo > hi: none.
    double beta_lo = 1, beta_hi = 0;
    long line = 0;
    long alpha_line = 0, l_line = 0, beta_line = 0, gamma_line = 0;  // of those keys, for errors in their expressions
};

// One steering coordinate sigma: the angle of a steering mechanism relative to
// the platform, on which steerable wheels' beta depend.
struct Steering {
    std::string name, unit, doc;
    GiNaC::symbol sym;   // the coordinate in q and in the wheels' beta
    GiNaC::ex inertia;   // about the vertical axis, turning at theta dot + sigma dot
    bool driven = false;
    Drive drive;
    double limit = 0;    // the largest |sigma| the mechanism reaches, rad; 0: none
    long line = 0;
};

// One independent velocity: nu_k = body . (v_x, v_y, omega), the entries
// expressions of the parameters and the steering coordinates.
struct Velocity {
    std::string name, unit, doc;
    GiNaC::ex body[3];
    long line = 0, body_line = 0;  // the [[velocity]] header's, and its body key's
};

// Where the model's equations are printed, for the generated docs: the source
// and, per equation, its number there. Empty: generic text.
struct References {
    std::string source;
    std::string constraints, null_space, lagrange, state_space;
};

// A bound on a model quantity that wheelgen checks at the defaults; the
// glue hands it to the runtime, which checks it again at a run's parameters.
enum class Bound { Positive, NonNegative, Finite };
struct ValueCheck {
    std::string what;     // "wheel 'right' radius"
    std::string text;     // the expression as written, for messages
    GiNaC::ex value;      // in the parameter symbols
    Bound bound;
};

struct Model {
    std::string name;     // C prefix of everything generated
    long name_line = 0;   // line of `name` in the model file
    std::string source;   // the model file, as given on the command line
    std::string source_sha256;  // of its bytes: every generated file records it
    std::vector<Parameter> params;  // in file order: the params struct's fields
    std::vector<size_t> derive_order;  // the derived parameters, each after those it reads
    GiNaC::ex platform_mass, platform_inertia, com_x, com_y;
    // Height of the whole robot's mass centre above the ground (0: no load
    // transfer) and the gravitational acceleration; they enter only the
    // normal loads of a planar model.
    GiNaC::ex com_height = 0, gravity = GiNaC::numeric(980665, 100000);
    std::vector<Wheel> wheels;
    std::vector<Steering> steering;
    std::vector<Velocity> velocities;  // empty: the generator chooses a basis
    References references;
    long velocity_line = 0;            // first [[velocity]], for errors about them
    std::vector<ValueCheck> checks;  // in file order

    // Parameter symbol -> default value, for numeric checks of model quantities.
    GiNaC::exmap defaults() const;
};

#endif
