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
};

enum class WheelType { Fixed, Castor };

// One wheel in Campion's description: its axis (fixed wheel centre or castor
// steering axis) sits at l (cos alpha, sin alpha) in the body frame.
struct Wheel {
    std::string name;
    WheelType type = WheelType::Fixed;
    GiNaC::ex alpha, l;
    GiNaC::ex beta;     // fixed wheels: constant plane angle
    GiNaC::ex offset;   // castors: d, steering axis to wheel centre
    GiNaC::ex radius, mass, spin_inertia, yaw_inertia;
    bool driven = false;
    long line = 0;
};

// One independent velocity: nu_k = body . (v_x, v_y, omega).
struct Velocity {
    std::string name, unit, doc;
    GiNaC::ex body[3];               // exact constants
    double body_value[3] = {0, 0, 0};
    long line = 0;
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
    std::vector<Parameter> params;  // in file order: the params struct's fields
    GiNaC::ex platform_mass, platform_inertia, com_x, com_y;
    // Height of the whole robot's mass centre above the ground (0: no load
    // transfer) and the gravitational acceleration; they enter only the
    // normal loads of a planar model.
    GiNaC::ex com_height = 0, gravity = GiNaC::numeric(980665, 100000);
    std::vector<Wheel> wheels;
    std::vector<Velocity> velocities;
    std::vector<ValueCheck> checks;  // in file order

    // Parameter symbol -> default value, for numeric checks of model quantities.
    GiNaC::exmap defaults() const;
};

#endif
