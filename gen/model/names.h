// names.h: the names wheelgen writes and the names a model may not take, each
// defined once: the model file's math functions with their C and LaTeX forms,
// the prefixes that name the symbols of coordinates, wheels and inputs, the
// argument names of the generated functions and of the runtime glue, the
// size macros, and every identifier the generated files already use.
#ifndef GEN_NAMES_H
#define GEN_NAMES_H

#include <string>
#include <vector>

// A function of the model-file grammar, and how the outputs write it.
struct MathFunction {
    const char *name;      // in the model file and in GiNaC
    const char *c_double;  // the <math.h> function of the double build
    const char *c_float;   // and of the float build
    const char *latex;     // the report's operator
};

// In the order the generated header defines their macros.
const std::vector<MathFunction> &math_functions();

// The function of that model-file name, or nullptr.
const MathFunction *find_math_function(const std::string &name);

// The symbols the mechanics names after a model's coordinates and wheels.
extern const char *const pose_names[3];  // x, y, theta
std::string rate_name(const std::string &coordinate);     // its time derivative: "dtheta"
std::string sine_name(const std::string &angle);          // "s_theta"
std::string cosine_name(const std::string &angle);        // "c_theta"
std::string castor_angle_name(const std::string &wheel);  // a castor's steering angle, in q
std::string wheel_angle_name(const std::string &wheel);   // a wheel's rolling angle, in q
std::string torque_name(const std::string &driven);       // a wheel's or steering coordinate's input
std::string castor_torque_name(const std::string &wheel); // a castor's steering motor
std::string voltage_name(const std::string &driven);       // the input of a joint with a motor
std::string castor_voltage_name(const std::string &wheel); // of a castor's steering joint with one

// Generated temporaries: a CSE temporary, a straight-line local, a radical
// of the angle symbols; each numbered from 0.
enum class Temporary { Cse, Local, Radical };
std::string temporary_name(Temporary kind, size_t index);

// The argument names of the generated functions (inputs, the parameters,
// outputs) and of the runtime glue's functions, where their signatures are
// written; a model name equal to one would shadow it.
namespace arg {
inline constexpr const char q[] = "q", qdot[] = "qdot", nu[] = "nu", state[] = "state", tau[] = "tau",
                            nudot[] = "nudot", dphi_measured[] = "dphi_measured";
inline constexpr const char params[] = "p";
inline constexpr const char A[] = "A", S[] = "S", N[] = "N", M[] = "M", V[] = "V", H[] = "H", h[] = "h", E[] = "E",
                            state_dot[] = "state_dot", twist[] = "twist", beta[] = "beta", dbeta[] = "dbeta",
                            lambda[] = "lambda", F[] = "F", Jx[] = "Jx", Jtau[] = "Jtau", Jp[] = "Jp",
                            dphi[] = "dphi", Q[] = "Q";
// The glue's: the runtime's flat parameter vector and a glue function's output.
inline constexpr const char glue_params[] = "v", glue_out[] = "out";
}  // namespace arg

// The size macros of the generated header, without the model prefix; the
// function list's layouts name them bare.
const std::vector<std::string> &size_names();

// The runtime's prefix: every name of wheel_model.h and of libwheelsim.
extern const char *const runtime_prefix;

// What the baked variant adds to the model's name: the files <name>_baked.h
// and .c, the prefix <name>_baked_ of their functions.
extern const char *const baked_suffix;

// Throws gen_error at `where` unless `name` can be a C identifier that the
// generated code of the model `model` (its C prefix; "" for the model's own
// name) does not already use: not a C or C++ keyword, a name of a header the
// generated files include, an expression constant, a math function, an
// argument or size name, a temporary, or under the runtime's or the model's
// prefix. A parameter's name must not be an argument name of the glue
// either, whose functions load the parameters.
enum class NameKind { Parameter, Other };
void check_name(const std::string &name, NameKind kind, const std::string &model, const std::string &where);

// check_name for a model's own name, which is also the prefix of everything
// generated and the basename of its files: besides, it must not end in the
// baked suffix (p3dx_baked would be p3dx's baked variant, in files and
// symbols) nor make the runtime's prefix (ws gives ws_model, the runtime's type).
void check_model_name(const std::string &name, const std::string &where);

#endif
