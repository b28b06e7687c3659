// drivetrain_file.cpp: see drivetrain_file.h.
#include "drivetrain_file.h"

using namespace GiNaC;

namespace {

const toml::table &as_table(const Reader &rd, const toml::node &n, const std::string &what, const char *keys)
{
    const toml::table *t = n.as_table();
    if (!t) throw gen_error(rd.where(n), what + " must be a table {" + keys + "}");
    return *t;
}

// An optional key of a drive table, checked; `absent` when not given.
ex optional(const Reader &rd, Model &m, const toml::table &t, const char *key, const std::string &owner, Sign sign,
            const ex &absent)
{
    return t.get(key) ? checked(rd, m, t, key, owner, line_of(t), sign) : absent;
}

void read_motor(const Reader &rd, Model &m, const toml::node &n, const std::string &what, bool driven, Motor &mo)
{
    const toml::table &t = as_table(rd, n, what, "ratio, k_t, k_e, resistance, rotor_inertia");
    rd.only_keys(t, {"ratio", "k_t", "k_e", "resistance", "rotor_inertia"}, what);
    if (!driven) throw gen_error(rd.where(n), what + ": the joint is not driven, and a motor drives it (set its driven flag)");
    mo.present = true;
    mo.line = line_of(n);
    mo.ratio = checked(rd, m, t, "ratio", what, mo.line, Sign::Positive);
    mo.k_t = checked(rd, m, t, "k_t", what, mo.line, Sign::Positive);
    mo.k_e = checked(rd, m, t, "k_e", what, mo.line, Sign::Positive);
    mo.resistance = checked(rd, m, t, "resistance", what, mo.line, Sign::Positive);
    mo.rotor_inertia = optional(rd, m, t, "rotor_inertia", what, Sign::NonNegative, 0);
}

void read_friction(const Reader &rd, Model &m, const toml::node &n, const std::string &what, Friction &f)
{
    const toml::table &t = as_table(rd, n, what, "viscous, coulomb, speed_scale");
    rd.only_keys(t, {"viscous", "coulomb", "speed_scale"}, what);
    f.present = true;
    f.viscous = optional(rd, m, t, "viscous", what, Sign::NonNegative, 0);
    f.coulomb = optional(rd, m, t, "coulomb", what, Sign::NonNegative, 0);
    // 0.01 rad/s when not given: Coulomb friction reaches 99.995 % of c at 1 rad/s.
    f.speed_scale = optional(rd, m, t, "speed_scale", what, Sign::Positive, numeric(1, 100));
}

}  // namespace

void read_drive(const Reader &rd, Model &m, const toml::table &t, const char *motor_key, const char *friction_key,
                const std::string &owner, bool driven, Drive &d)
{
    if (const toml::node *n = t.get(motor_key)) read_motor(rd, m, *n, owner + " " + motor_key, driven, d.motor);
    if (const toml::node *n = t.get(friction_key)) read_friction(rd, m, *n, owner + " " + friction_key, d.friction);
}
