// model_file.cpp: TOML (toml++) -> Model.
#include "model_file.h"
#include "error.h"
#include "expression.h"
#include "drivetrain_file.h"
#include "model_bounds.h"
#include "model_reader.h"
#include "name_clashes.h"
#include "names.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <sys/stat.h>

using namespace GiNaC;

namespace {

const long max_file_bytes = 1 << 20;

// Tables in file order: toml++ keeps keys sorted, the params struct must not.
std::vector<std::pair<std::string, const toml::node *>> in_file_order(const toml::table &t)
{
    std::vector<std::pair<std::string, const toml::node *>> items;
    for (auto &&[key, node] : t) items.emplace_back(std::string(key.str()), &node);
    std::stable_sort(items.begin(), items.end(), [](const auto &a, const auto &b) {
        const auto &pa = a.second->source().begin, &pb = b.second->source().begin;
        return pa.line != pb.line ? pa.line < pb.line : pa.column < pb.column;
    });
    return items;
}

void read_parameters(Reader &rd, const toml::table &t, Model &m)
{
    auto items = in_file_order(t);
    if (items.size() > max_parameters)
        throw gen_error(rd.where(*items[max_parameters].second), "[parameters]: too many (" + std::to_string(items.size()) + "), at most " +
                                                                     std::to_string(max_parameters));
    for (auto &[name, node] : items) {
        std::string where = rd.where(*node);
        check_name(name, NameKind::Parameter, m.name, where);
        Parameter p;
        p.name = name;
        p.line = line_of(*node);
        p.sym = symbol(name);
        rd.params[name] = p.sym;
        m.params.push_back(p);
    }
    for (size_t k = 0; k < items.size(); ++k) {
        const toml::node &node = *items[k].second;
        const toml::table *entry = node.as_table();
        std::string what = "parameter '" + items[k].first + "'";
        if (!entry) throw gen_error(rd.where(node), what + " must be a table {value, unit, doc}");
        rd.only_keys(*entry, {"value", "unit", "doc"}, what);
        const toml::node &value = rd.need(*entry, "value", what, m.params[k].line);
        m.params[k].definition = rd.expression(value, what + " value");
        m.params[k].text = value.is_string() ? std::string(*value.value<std::string_view>()) : "";
        m.params[k].unit = rd.text(rd.need(*entry, "unit", what, m.params[k].line), what + " unit");
        m.params[k].doc = rd.text(rd.need(*entry, "doc", what, m.params[k].line), what + " doc");
    }

    // Defaults in dependency order; a cycle is reported at the first parameter in it.
    std::map<std::string, size_t> index;
    for (size_t k = 0; k < m.params.size(); ++k) index[m.params[k].name] = k;
    std::vector<int> state(m.params.size(), 0);  // 0 new, 1 on the path, 2 done
    std::vector<std::string> path;
    std::function<void(size_t)> visit = [&](size_t k) {
        Parameter &p = m.params[k];
        if (state[k] == 2) return;
        if (state[k] == 1) {
            std::string cycle;
            auto start = std::find(path.begin(), path.end(), p.name);
            for (auto it = start; it != path.end(); ++it) cycle += *it + " -> ";
            throw gen_error(at_line(rd.file, p.line), "parameter '" + p.name + "' depends on itself (" + cycle + p.name + ")");
        }
        state[k] = 1;
        path.push_back(p.name);
        exmap values;
        for (auto &q : m.params)
            if (p.definition.has(q.sym)) {
                visit(index[q.name]);
                values[q.sym] = q.value;
                p.from.push_back(q.name);
            }
        path.pop_back();
        std::string where = at_line(rd.file, p.line);
        p.value = evaluate_number(p.definition.subs(values), where + ": parameter '" + p.name + "'");
        check_magnitude(p.value, where, "parameter '" + p.name + "'");
        if (p.derived()) m.derive_order.push_back(k);
        state[k] = 2;
    };
    for (size_t k = 0; k < m.params.size(); ++k) visit(k);
}

void read_platform(const Reader &rd, const toml::table &t, long line, Model &m)
{
    rd.only_keys(t, {"mass", "inertia", "com", "com_height", "gravity"}, "[platform]");
    m.platform_mass = checked(rd, m, t, "mass", "platform", line, Sign::Positive);
    m.platform_inertia = checked(rd, m, t, "inertia", "platform", line, Sign::NonNegative);
    m.com_x = m.com_y = 0;
    if (const toml::node *com = t.get("com")) {
        const toml::array *a = com->as_array();
        if (!a || a->size() != 2) throw gen_error(rd.where(*com), "platform com must be an array [cx, cy]");
        m.com_x = rd.expression(*a->get(0), "platform com x");
        m.com_y = rd.expression(*a->get(1), "platform com y");
        check_value(rd, m, m.com_x, *a->get(0), "platform com x", Sign::Any);
        check_value(rd, m, m.com_y, *a->get(1), "platform com y", Sign::Any);
    }
    if (t.get("com_height")) m.com_height = checked(rd, m, t, "com_height", "platform", line, Sign::NonNegative);
    if (t.get("gravity")) m.gravity = checked(rd, m, t, "gravity", "platform", line, Sign::Positive);
}

// Names the wheels' beta and the velocity rows may use besides the parameters.
symtab with_steering(const Reader &rd, const Model &m)
{
    symtab t = rd.params;
    for (auto &s : m.steering) t[s.name] = s.sym;
    return t;
}

// The expression at the defaults with every steering coordinate at 0.
exmap defaults_centred(const Model &m)
{
    exmap at = m.defaults();
    for (auto &s : m.steering) at[s.sym] = 0;
    return at;
}

ex steering_expression(const Reader &rd, const Model &m, const toml::node &n, const std::string &what)
{
    Reader r = rd;
    r.params = with_steering(rd, m);
    ex e = r.expression(n, what);
    double v = evaluate_number(e.subs(defaults_centred(m)), rd.where(n) + ": " + what);
    check_magnitude(v, rd.where(n), what);
    return e;
}

void refuse_key(const Reader &rd, const toml::table &t, const char *key, const std::string &owner, const std::string &why)
{
    if (const toml::node *n = t.get(key)) throw gen_error(rd.where(*n), owner + " " + why);
}

// An angle in rad at the defaults, within (-pi, pi]: a limit is a number of the mechanism.
double angle_of(const Reader &rd, const Model &m, const toml::node &n, const std::string &what)
{
    double v = evaluate_number(rd.expression(n, what).subs(m.defaults()), rd.where(n) + ": " + what);
    if (!(std::fabs(v) <= M_PI)) throw gen_error(rd.where(n), what + " = " + shortest_decimal(v) + " rad is beyond pi");
    return v;
}

void read_wheel(const Reader &rd, const toml::table &t, long line, Model &m)
{
    rd.only_keys(t, {"name", "type", "alpha", "l", "beta", "gamma", "offset", "radius", "mass", "spin_inertia",
                     "yaw_inertia", "driven", "steer_driven", "range", "motor", "friction", "steer_motor", "steer_friction"},
                 "[[wheel]]");
    Wheel w;
    w.line = line;
    w.name = rd.text(rd.need(t, "name", "wheel", line), "wheel name");
    check_name(w.name, NameKind::Other, m.name, at_line(rd.file, line));
    std::string owner = "wheel '" + w.name + "'";
    std::string type = rd.text(rd.need(t, "type", owner, line), owner + " type");
    if (type == "fixed")
        w.type = WheelType::Fixed;
    else if (type == "castor")
        w.type = WheelType::Castor;
    else if (type == "steerable")
        w.type = WheelType::Steerable;
    else if (type == "swedish")
        w.type = WheelType::Swedish;
    else
        throw gen_error(rd.where(*t.get("type")),
                        owner + " type must be \"fixed\", \"castor\", \"steerable\" or \"swedish\", not \"" + type + "\"");
    w.alpha = checked(rd, m, t, "alpha", owner, line, Sign::Any);
    w.l = checked(rd, m, t, "l", owner, line, Sign::NonNegative);
    if (w.type != WheelType::Castor) {
        refuse_key(rd, t, "range", owner, "is " + type + ": only a castor's beta has a 'range'");
        refuse_key(rd, t, "offset", owner, "is " + type + ": it takes 'beta', not 'offset'");
        refuse_key(rd, t, "steer_driven", owner, "is " + type + ": only a castor has a steering motor of its own");
        for (const char *key : {"steer_motor", "steer_friction"})
            refuse_key(rd, t, key, owner, "is " + type + ": only a castor has a steering joint of its own ('" + key + "')");
    }
    if (w.type != WheelType::Swedish) refuse_key(rd, t, "gamma", owner, "is " + type + ": only a Swedish wheel has a roller angle 'gamma'");
    if (w.type == WheelType::Castor) {
        refuse_key(rd, t, "beta", owner, "is a castor: its beta is a coordinate, give 'offset'");
        w.offset = checked(rd, m, t, "offset", owner, line, Sign::Positive);
        w.steer_driven = flag(rd, t, "steer_driven", owner, line, false);
        if (const toml::node *n = t.get("range")) {
            const toml::array *a = n->as_array();
            if (!a || a->size() != 2) throw gen_error(rd.where(*n), owner + " range must be an array [lo, hi] of beta");
            w.beta_lo = angle_of(rd, m, *a->get(0), owner + " range lo");
            w.beta_hi = angle_of(rd, m, *a->get(1), owner + " range hi");
            if (!(w.beta_lo < w.beta_hi)) throw gen_error(rd.where(*n), owner + " range [lo, hi] needs lo < hi");
        }
    } else if (w.type == WheelType::Steerable) {
        w.beta = steering_expression(rd, m, rd.need(t, "beta", owner, line), owner + " beta");
        bool steered = false;
        for (auto &s : m.steering) steered = steered || w.beta.has(s.sym);
        if (!steered)
            throw gen_error(rd.where(*t.get("beta")), owner + " is steerable but its beta uses no steering coordinate (a constant beta is a fixed wheel)");
    } else {
        w.beta = checked(rd, m, t, "beta", owner, line, Sign::Any);
    }
    if (w.type == WheelType::Swedish) {
        w.gamma = checked(rd, m, t, "gamma", owner, line, Sign::Any);
        // Rollers along the wheel's axle roll freely in every direction: the
        // wheel constrains nothing and its row (r cos gamma) vanishes.
        double cg = evaluate_number(cos(w.gamma).subs(m.defaults()), rd.where(*t.get("gamma")) + ": " + owner + " gamma");
        if (std::fabs(cg) < 1e-9)
            throw gen_error(rd.where(*t.get("gamma")), owner + " gamma = +-pi/2: rollers along the axle constrain nothing (mecanum: +-pi/4, omni: 0)");
    }
    w.radius = checked(rd, m, t, "radius", owner, line, Sign::Positive);
    w.mass = checked(rd, m, t, "mass", owner, line, Sign::NonNegative);
    w.spin_inertia = checked(rd, m, t, "spin_inertia", owner, line, Sign::NonNegative);
    w.yaw_inertia = checked(rd, m, t, "yaw_inertia", owner, line, Sign::NonNegative);
    w.driven = flag(rd, t, "driven", owner, line, true);
    auto key_line = [&](const char *key) { return t.get(key) ? line_of(*t.get(key)) : line; };
    w.alpha_line = key_line("alpha");
    w.l_line = key_line("l");
    w.beta_line = key_line("beta");
    w.gamma_line = key_line("gamma");
    read_drive(rd, m, t, "motor", "friction", owner, w.driven, w.spin);
    if (w.type == WheelType::Castor) read_drive(rd, m, t, "steer_motor", "steer_friction", owner, w.steer_driven, w.pivot);
    m.wheels.push_back(w);
}

void read_steering(const Reader &rd, const toml::table &t, long line, Model &m)
{
    rd.only_keys(t, {"name", "inertia", "driven", "doc", "unit", "limit", "motor", "friction"}, "[[steering]]");
    Steering s;
    s.line = line;
    s.name = rd.text(rd.need(t, "name", "steering coordinate", line), "steering name");
    check_name(s.name, NameKind::Other, m.name, at_line(rd.file, line));
    std::string owner = "steering coordinate '" + s.name + "'";
    s.sym = symbol(s.name);
    s.inertia = t.get("inertia") ? checked(rd, m, t, "inertia", owner, line, Sign::NonNegative) : ex(0);
    s.driven = flag(rd, t, "driven", owner, line, true);
    if (const toml::node *n = t.get("limit"))
        if (!((s.limit = angle_of(rd, m, *n, owner + " limit")) > 0))
            throw gen_error(rd.where(*n), owner + " limit must be positive (the largest |" + s.name + "|)");
    read_drive(rd, m, t, "motor", "friction", owner, s.driven, s.drive);
    if (const toml::node *n = t.get("doc")) s.doc = rd.text(*n, owner + " doc");
    if (const toml::node *n = t.get("unit")) s.unit = rd.text(*n, owner + " unit");
    m.steering.push_back(s);
}

void read_velocity(const Reader &rd, const toml::table &t, long line, Model &m)
{
    rd.only_keys(t, {"name", "body", "doc", "unit"}, "[[velocity]]");
    Velocity v;
    v.line = line;
    v.name = rd.text(rd.need(t, "name", "velocity", line), "velocity name");
    check_name(v.name, NameKind::Other, m.name, at_line(rd.file, line));
    std::string owner = "velocity '" + v.name + "'";
    const toml::node &body = rd.need(t, "body", owner, line);
    v.body_line = line_of(body);
    const toml::array *a = body.as_array();
    if (!a || a->size() != 3) throw gen_error(rd.where(body), owner + " body must be an array [a, b, c] on (v_x, v_y, omega)");
    for (size_t k = 0; k < 3; ++k) v.body[k] = steering_expression(rd, m, *a->get(k), owner + " body");
    if (const toml::node *n = t.get("doc")) v.doc = rd.text(*n, owner + " doc");
    if (const toml::node *n = t.get("unit")) v.unit = rd.text(*n, owner + " unit");
    if (m.velocities.empty()) m.velocity_line = line;
    m.velocities.push_back(v);
}

void read_references(const Reader &rd, const toml::node &n, Model &m)
{
    const toml::table *t = n.as_table();
    if (!t) throw gen_error(rd.where(n), "'references' must be a table {source, constraints, null_space, lagrange, state_space}");
    rd.only_keys(*t, {"source", "constraints", "null_space", "lagrange", "state_space"}, "references");
    References &r = m.references;
    r.source = rd.text(rd.need(*t, "source", "references", line_of(n)), "references source");
    auto get = [&](const char *key, std::string &out) {
        if (const toml::node *e = t->get(key)) out = rd.text(*e, std::string("references ") + key);
    };
    get("constraints", r.constraints);
    get("null_space", r.null_space);
    get("lagrange", r.lagrange);
    get("state_space", r.state_space);
}

// Each table of the array `key`, refused beyond `most` of them before any is read.
template <class F>
void each_table(const Reader &rd, const toml::table &top, const char *key, size_t most, F &&read)
{
    const toml::node *n = top.get(key);
    if (!n) return;
    const toml::array *a = n->as_array();
    if (!a || !a->is_array_of_tables())
        throw gen_error(rd.where(*n), std::string("'") + key + "' must be an array of tables ([[" + key + "]])");
    if (a->size() > most)
        throw gen_error(rd.where(*a->get(most)), std::string("[[") + key + "]]: too many (" + std::to_string(a->size()) +
                                                    "), at most " + std::to_string(most));
    for (const toml::node &e : *a) read(*e.as_table(), line_of(e));
}

}  // namespace

exmap Model::defaults() const
{
    exmap values;
    for (auto &p : params) values[p.sym] = p.value;
    return values;
}

Model load_model(const std::string &path)
{
    struct stat st;
    if (stat(path.c_str(), &st) != 0) throw gen_error(path, "cannot read the model file");
    if (!S_ISREG(st.st_mode)) throw gen_error(path, "not a regular file");
    if (st.st_size > max_file_bytes) throw gen_error(path, "model file larger than 1 MiB");

    toml::table top;
    try {
        top = toml::parse_file(path);
    } catch (const toml::parse_error &err) {
        throw gen_error(at_line(path, static_cast<long>(err.source().begin.line)), std::string(err.description()));
    }

    Reader rd;
    rd.file = path;
    Model m;
    m.source = path;
    rd.only_keys(top, {"name", "references", "parameters", "platform", "steering", "wheel", "velocity"}, "the model file");

    const toml::node *name = top.get("name");
    if (!name) throw gen_error(path, "the model has no 'name'");
    m.name = rd.text(*name, "name");
    m.name_line = line_of(*name);
    check_model_name(m.name, rd.where(*name));
    for (char c : m.name)
        if (std::isupper(static_cast<unsigned char>(c)))
            throw gen_error(rd.where(*name), "model name '" + m.name + "' must be lower case (it is the C prefix)");

    if (const toml::node *n = top.get("parameters")) {
        if (!n->is_table()) throw gen_error(rd.where(*n), "'parameters' must be a table");
        read_parameters(rd, *n->as_table(), m);
    }
    const toml::node *platform = top.get("platform");
    if (!platform || !platform->is_table()) throw gen_error(platform ? rd.where(*platform) : path, "the model needs a [platform] table");
    read_platform(rd, *platform->as_table(), line_of(*platform), m);

    if (const toml::node *n = top.get("references")) read_references(rd, *n, m);
    each_table(rd, top, "steering", max_steering, [&](const toml::table &t, long line) { read_steering(rd, t, line, m); });
    each_table(rd, top, "wheel", max_wheels, [&](const toml::table &t, long line) { read_wheel(rd, t, line, m); });
    each_table(rd, top, "velocity", max_velocities, [&](const toml::table &t, long line) { read_velocity(rd, t, line, m); });
    if (m.wheels.empty()) throw gen_error(path, "the model has no [[wheel]]");
    for (auto &s : m.steering)
        if (std::none_of(m.wheels.begin(), m.wheels.end(), [&](const Wheel &w) { return w.type == WheelType::Steerable && w.beta.has(s.sym); }))
            throw gen_error(at_line(path, s.line), "steering coordinate '" + s.name + "' is used by no steerable wheel's beta");
    bool input = std::any_of(m.wheels.begin(), m.wheels.end(), [](const Wheel &w) { return w.driven || w.steer_driven; }) ||
                 std::any_of(m.steering.begin(), m.steering.end(), [](const Steering &s) { return s.driven; });
    if (!input) throw gen_error(path, "nothing is driven: the robot has no input");
    check_distinct_names(path, m);
    return m;
}
