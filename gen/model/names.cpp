// names.cpp: the name tables of names.h.
#include "names.h"
#include "error.h"

#include <cctype>
#include <set>

const std::vector<MathFunction> &math_functions()
{
    static const std::vector<MathFunction> table = {
        {"sin", "sin", "sinf", "\\sin"},
        {"cos", "cos", "cosf", "\\cos"},
        {"tan", "tan", "tanf", "\\tan"},
        {"atan", "atan", "atanf", "\\operatorname{atan}"},
        {"atan2", "atan2", "atan2f", "\\operatorname{atan2}"},
        {"exp", "exp", "expf", "\\exp"},
        {"log", "log", "logf", "\\log"},
        {"sqrt", "sqrt", "sqrtf", "\\sqrt"},
    };
    return table;
}

const MathFunction *find_math_function(const std::string &name)
{
    for (const MathFunction &f : math_functions())
        if (name == f.name) return &f;
    return nullptr;
}

const char *const pose_names[3] = {"x", "y", "theta"};

std::string rate_name(const std::string &coordinate) { return "d" + coordinate; }
std::string sine_name(const std::string &angle) { return "s_" + angle; }
std::string cosine_name(const std::string &angle) { return "c_" + angle; }
std::string castor_angle_name(const std::string &wheel) { return "beta_" + wheel; }
std::string wheel_angle_name(const std::string &wheel) { return "phi_" + wheel; }
std::string torque_name(const std::string &driven) { return "tau_" + driven; }
std::string castor_torque_name(const std::string &wheel) { return "tau_steer_" + wheel; }
std::string voltage_name(const std::string &driven) { return "u_" + driven; }
std::string castor_voltage_name(const std::string &wheel) { return "u_steer_" + wheel; }

namespace {

const char *temporary_prefix(Temporary kind)
{
    switch (kind) {
    case Temporary::Cse: return "tmp";
    case Temporary::Local: return "loc";
    case Temporary::Radical: return "sqrt";
    }
    return "";
}

}  // namespace

std::string temporary_name(Temporary kind, size_t index) { return temporary_prefix(kind) + std::to_string(index); }

const std::vector<std::string> &size_names()
{
    static const std::vector<std::string> names = {"NQ",     "NNU",    "NTAU",       "NC",      "NX",     "NPARAM",
                                                   "NWHEEL", "NCASTOR", "NSTEER", "NSTEERABLE", "DELTA_M", "DELTA_S"};
    return names;
}

const char *const runtime_prefix = "ws_";
const char *const baked_suffix = "_baked";

namespace {

// Each reserved name with what it is, for the refusal.
struct Reserved {
    const char *what;
    std::vector<const char *> names;
};

const std::vector<Reserved> &reserved_names()
{
    static const std::vector<Reserved> table = {
        {"a C keyword",
         {"auto", "break", "case", "char", "const", "continue", "default", "do", "double", "else", "enum", "extern",
          "float", "for", "goto", "if", "inline", "int", "long", "register", "restrict", "return", "short", "signed",
          "sizeof", "static", "struct", "switch", "typedef", "union", "unsigned", "void", "volatile", "while", "typeof",
          "asm"}},
        // The headers are C++ headers too.
        {"a C++ keyword",
         {"alignas", "alignof", "and", "and_eq", "bitand", "bitor", "bool", "catch", "char8_t", "char16_t",
          "char32_t", "class", "compl", "concept", "consteval", "constexpr", "constinit", "const_cast", "co_await",
          "co_return", "co_yield", "decltype", "delete", "dynamic_cast", "explicit", "export", "false", "friend",
          "mutable", "namespace", "new", "noexcept", "not", "not_eq", "nullptr", "operator", "or", "or_eq",
          "private", "protected", "public", "reinterpret_cast", "requires", "static_assert", "static_cast",
          "template", "this", "thread_local", "throw", "true", "try", "typeid", "typename", "using", "virtual",
          "wchar_t", "xor", "xor_eq"}},
        {"a name of <math.h>",
         {"M_E", "M_LOG2E", "M_LOG10E", "M_LN2", "M_LN10", "M_PI", "M_PI_2", "M_PI_4", "M_1_PI", "M_2_PI",
          "M_2_SQRTPI", "M_SQRT2", "M_SQRT1_2", "NAN", "INFINITY", "HUGE_VAL", "HUGE_VALF", "HUGE_VALL", "FP_NAN",
          "FP_INFINITE", "FP_ZERO", "FP_SUBNORMAL", "FP_NORMAL", "FP_FAST_FMA", "FP_FAST_FMAF", "FP_FAST_FMAL",
          "FP_ILOGB0", "FP_ILOGBNAN", "MATH_ERRNO", "MATH_ERREXCEPT", "math_errhandling", "float_t", "double_t",
          "fpclassify", "isfinite", "isinf", "isnan", "isnormal", "signbit", "isgreater", "isgreaterequal",
          "isless", "islessequal", "islessgreater", "isunordered", "signgam"}},
        {"a name of <errno.h>", {"errno", "EDOM", "ERANGE", "EILSEQ"}},
        {"a name of <stddef.h> or <stdbool.h>", {"NULL", "size_t", "ptrdiff_t", "offsetof", "bool", "true", "false"}},
        // GiNaC's parser reads these as constants.
        {"a constant of the expression grammar", {"pi", "I", "Euler", "Catalan"}},
        {"an argument name of the generated functions",
         {arg::q, arg::qdot, arg::nu, arg::state, arg::tau, arg::nudot, arg::dphi_measured, arg::params, arg::A,
          arg::S, arg::N, arg::M, arg::V, arg::H, arg::h, arg::E, arg::state_dot, arg::twist, arg::beta,
          arg::lambda, arg::F, arg::Jx, arg::Jtau, arg::Jp, arg::dphi, arg::dbeta}},
    };
    return table;
}

std::string reserved_because(const std::string &name, NameKind kind)
{
    for (const Reserved &r : reserved_names())
        for (const char *n : r.names)
            if (name == n) return r.what;
    if (kind == NameKind::Parameter)
        for (const char *n : {arg::glue_params, arg::glue_out})
            if (name == n) return "an argument name of the runtime glue";
    for (const MathFunction &f : math_functions())
        if (name == f.name || name == f.c_double || name == f.c_float) return "a math function";
    for (const std::string &s : size_names())
        if (name == s) return "a size macro of the generated header";
    return "";
}

bool starts_with(const std::string &s, const std::string &prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

std::string upper(std::string s)
{
    for (char &c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

bool is_c_identifier(const std::string &s)
{
    if (s.empty() || s.size() > 48) return false;
    if (!std::isalpha(static_cast<unsigned char>(s[0]))) return false;  // a leading _ is the implementation's
    for (char c : s)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
    return true;
}

}  // namespace

void check_name(const std::string &name, NameKind kind, const std::string &model, const std::string &where)
{
    if (!is_c_identifier(name)) throw gen_error(where, "'" + name + "' is not a valid name (letters, digits, _; a letter first)");
    std::string why = reserved_because(name, kind);
    if (!why.empty()) throw gen_error(where, "'" + name + "' is a reserved name (" + why + ")");
    for (Temporary kind : {Temporary::Cse, Temporary::Local, Temporary::Radical}) {
        std::string prefix = temporary_prefix(kind);
        if (starts_with(name, prefix) && name.size() > prefix.size() &&
            name.find_first_not_of("0123456789", prefix.size()) == std::string::npos)
            throw gen_error(where, "'" + name + "' is reserved for generated temporaries");
    }
    std::string runtime = runtime_prefix;
    if (starts_with(name, runtime) || starts_with(name, upper(runtime)))
        throw gen_error(where, "'" + name + "' is reserved: the runtime's names begin with " + runtime + " or " + upper(runtime));
    if (!model.empty() && (starts_with(name, model + "_") || starts_with(name, upper(model) + "_")))
        throw gen_error(where, "'" + name + "' is reserved: the generated names begin with " + model + "_ or " + upper(model) + "_");
}

void check_model_name(const std::string &name, const std::string &where)
{
    check_name(name, NameKind::Other, "", where);
    std::string baked = baked_suffix;
    if (name.size() >= baked.size() && name.compare(name.size() - baked.size(), baked.size(), baked) == 0)
        throw gen_error(where, "model name '" + name + "' ends in " + baked + ": it would be the baked variant of model '" +
                                   name.substr(0, name.size() - baked.size()) + "' (its files and its names)");
    if (name + "_" == runtime_prefix)
        throw gen_error(where, "model name '" + name + "' is reserved: its prefix " + name + "_ is the runtime's");
}
