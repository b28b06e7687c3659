// glue_spec.cpp: the runtime glue's data, from the model and its mechanics.
#include "glue_spec.h"
#include "c_printer.h"
#include "singular_set.h"

#include <cctype>

using namespace GiNaC;

namespace {

const char *type_name(WheelType t)
{
    switch (t) {
    case WheelType::Fixed: return "WS_WHEEL_FIXED";
    case WheelType::Castor: return "WS_WHEEL_CASTOR";
    case WheelType::Steerable: return "WS_WHEEL_STEERABLE";
    case WheelType::Swedish: return "WS_WHEEL_SWEDISH";
    }
    throw std::logic_error("unknown wheel type");
}

const char *bound_name(Bound b)
{
    switch (b) {
    case Bound::Positive: return "WS_BOUND_POSITIVE";
    case Bound::NonNegative: return "WS_BOUND_NONNEGATIVE";
    case Bound::Finite: return "WS_BOUND_FINITE";
    }
    throw std::logic_error("unknown bound");
}

// A fixed or Swedish wheel's angle is alpha + beta; a castor's or steerable
// wheel's is alpha, to which the runtime adds its beta.
void add_geometry(GlueSpec &g, const Wheel &w)
{
    bool turns = w.type == WheelType::Castor || w.type == WheelType::Steerable;
    g.wheel_geometry.push_back(w.l * cos(w.alpha));
    g.wheel_geometry.push_back(w.l * sin(w.alpha));
    g.wheel_geometry.push_back(turns ? w.alpha : w.alpha + w.beta);
    g.wheel_geometry.push_back(w.type == WheelType::Castor ? w.offset : ex(0));
    g.wheel_geometry.push_back(w.radius);
    g.wheel_geometry.push_back(w.type == WheelType::Swedish ? w.gamma : ex(0));
}

// The castor's trailing angle for a platform moving with body twist
// (v_x, v_y, omega): the steering axis moves at u, the wheel centre sits at
// axis + d (sin(a+b), -cos(a+b)), and its no-slip row reads
// u . n + (omega + betadot) d = 0 with n = (cos(a+b), sin(a+b)). So beta
// stands still where u . n = -omega d: a + b = psi - acos(-omega d / |u|),
// psi the heading of u; the minus branch trails (at omega = 0 it is
// atan2(-u_x, u_y)). Where |u| < |omega| d no castor can trail: NaN.
ex trailing_angle(const GlueSpec &g, const Wheel &w)
{
    ex px = w.l * cos(w.alpha), py = w.l * sin(w.alpha);
    ex ux = g.twist[0] - g.twist[2] * py, uy = g.twist[1] + g.twist[2] * px;
    ex wd = g.twist[2] * w.offset;
    return atan2(uy, ux) - atan2(sqrt(ux * ux + uy * uy - wd * wd), -wd) - w.alpha;
}

bool parameters_only(const matrix &a, const Model &m)
{
    exset params;
    for (auto &p : m.params) params.insert(p.sym);
    for (size_t i = 0; i < a.nops(); ++i)
        for (const_preorder_iterator e = a.op(i).preorder_begin(); e != a.op(i).preorder_end(); ++e)
            if (is_a<symbol>(*e) && !params.count(*e)) return false;
    return true;
}

// The eta rows when every entry is a number; rows that vary with the
// parameters or the steering are read through velocity_map instead.
std::optional<std::vector<double>> constant_rows(const Mechanics &k)
{
    std::vector<double> rows;
    for (auto &v : k.velocities)
        for (int j = 0; j < 3; ++j) {
            ex e = evalf(v.body[j]);
            if (!is_a<numeric>(e)) return std::nullopt;
            rows.push_back(ex_to<numeric>(e).to_double());
        }
    return rows;
}

}  // namespace

std::string condition_text(const GiNaC::ex &condition)
{
    CPrinter pr{"WS"};
    OpCount ignored;
    std::string c = pr.print(condition, ignored), out;
    for (size_t i = 0; i < c.size();) {
        size_t name = i + 3, open = c.find('(', name);
        bool macro = c.compare(i, 3, "WS_") == 0 && (i == 0 || !std::isalnum(static_cast<unsigned char>(c[i - 1]))) &&
                     open != std::string::npos;
        for (size_t j = name; macro && j < open; ++j) macro = std::isupper(static_cast<unsigned char>(c[j]));
        if (!macro) {
            out += c[i++];
            continue;
        }
        std::string fn = c.substr(name, open - name);
        if (fn == "LIT") {  // WS_LIT(4.0): the number
            size_t close = c.find(')', open);
            std::string number = c.substr(open + 1, close - open - 1);
            if (number.size() > 2 && number.compare(number.size() - 2, 2, ".0") == 0) number.resize(number.size() - 2);
            out += number;
            i = close + 1;
            continue;
        }
        for (char &ch : fn) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        out += fn + "(";
        i = open + 1;
    }
    return out;
}

GlueSpec glue_spec(const Model &m, const Mechanics &k)
{
    GlueSpec g;
    size_t castor = 0, steerable = 0;
    for (auto &w : m.wheels) {
        add_geometry(g, w);
        g.wheel_type.push_back(type_name(w.type));
        g.wheel_steer_q1.push_back(w.type == WheelType::Castor ? k.castor_q[castor++] + 1 : 0);
        g.wheel_steerable1.push_back(w.type == WheelType::Steerable ? ++steerable : 0);
        if (w.type == WheelType::Castor) g.castor_trail.push_back(trailing_angle(g, w));
    }
    for (auto &c : m.checks) g.check_bound.push_back(bound_name(c.bound));
    g.nu_body = constant_rows(k);
    g.reduced_mass_constant = parameters_only(k.H, m);
    g.input_map_constant = parameters_only(k.E, m);
    GiNaC::exmap on_q;
    for (size_t i = 0; i < k.nq(); ++i) on_q[k.q[i]] = GiNaC::symbol("q[" + std::to_string(i) + "]");
    for (const GiNaC::ex &c : singular_conditions(k)) {
        g.singular_text.push_back(condition_text(c));
        g.singular_value.push_back(c.subs(on_q, GiNaC::subs_options::no_pattern));
    }
    return g;
}
