// name_clashes.cpp: see name_clashes.h.
#include "name_clashes.h"
#include "error.h"
#include "names.h"

#include <map>

void check_distinct_names(const std::string &file, const Model &m)
{
    std::map<std::string, std::string> seen;  // name -> what declared it, with its line
    auto claim = [&](const std::string &name, const std::string &what, long line, NameKind kind = NameKind::Other) {
        std::string here = line > 0 ? what + " at line " + std::to_string(line) : what;
        auto it = seen.find(name);
        if (it != seen.end())
            throw gen_error(at_line(file, line), "duplicate name '" + name + "': " + what + " clashes with " + it->second);
        check_name(name, kind, m.name, at_line(file, line));
        seen[name] = here;
    };
    for (const char *c : pose_names) {
        claim(c, "the pose coordinate", 0);
        claim(rate_name(c), "the pose rate", 0);
    }
    claim(sine_name(pose_names[2]), "the sine of theta", 0);
    claim(cosine_name(pose_names[2]), "the cosine of theta", 0);
    for (auto &w : m.wheels) {
        std::string what = "wheel '" + w.name + "'";
        if (w.type == WheelType::Castor) {
            std::string beta = castor_angle_name(w.name);
            for (const std::string &n : {beta, rate_name(beta), sine_name(beta), cosine_name(beta)}) claim(n, what, w.line);
        }
        std::string phi = wheel_angle_name(w.name);
        for (const std::string &n : {phi, rate_name(phi)}) claim(n, what, w.line);
        if (w.driven) claim(w.spin.motor.present ? voltage_name(w.name) : torque_name(w.name), what, w.line);
        if (w.steer_driven) claim(w.pivot.motor.present ? castor_voltage_name(w.name) : castor_torque_name(w.name), what, w.line);
    }
    for (auto &s : m.steering) {
        std::string what = "steering coordinate '" + s.name + "'";
        for (const std::string &n : {s.name, rate_name(s.name), sine_name(s.name), cosine_name(s.name)}) claim(n, what, s.line);
        if (s.driven) claim(s.drive.motor.present ? voltage_name(s.name) : torque_name(s.name), what, s.line);
    }
    for (auto &v : m.velocities) {
        claim(v.name, "velocity '" + v.name + "'", v.line);
        claim(rate_name(v.name), "the rate of velocity '" + v.name + "'", v.line);
    }
    for (auto &p : m.params) claim(p.name, "parameter '" + p.name + "'", p.line, NameKind::Parameter);
}

