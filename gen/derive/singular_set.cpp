// singular_set.cpp: see singular_set.h.
#include "singular_set.h"
#include "error.h"
#include "row_choice.h"

#include <cmath>
#include <sstream>

using namespace GiNaC;

std::vector<ex> singular_conditions(const Mechanics &k)
{
    // A radical's square holds only symbols made before it: one pass in order.
    exmap back;
    for (const Angle &a : k.angles) {
        if (a.is_radical()) {
            back[a.s] = sqrt(a.square.subs(back, subs_options::no_pattern));
            continue;
        }
        back[a.s] = sin(k.q[a.index]);
        back[a.c] = cos(k.q[a.index]);
    }
    std::vector<ex> out;
    for (const ex &f : k.singular_where) out.push_back(f.subs(back, subs_options::no_pattern));
    return out;
}

void refuse_singular_start(const Model &m, const Mechanics &k)
{
    exmap at = nominal_point(m, k.q, k.angles);
    std::vector<ex> conditions = singular_conditions(k);
    for (size_t i = 0; i < k.singular_where.size(); ++i) {
        // Zero up to the rounding of its terms' sizes: a sum that cancels
        // exactly there (sin 0, cos(pi/2)) is on the set.
        ex f = k.singular_where[i].expand();
        double value = value_at(f, at), size = 0;
        for (const ex &t : is_a<add>(f) ? f : ex(lst{f})) size += std::fabs(value_at(t, at));
        if (std::isfinite(value) && std::fabs(value) > 1e-12 * size) continue;
        std::ostringstream text;  // a message: GiNaC's own order of terms will do
        text << conditions[i];
        throw gen_error(m.source, "the default state (every steering coordinate and castor angle 0) lies where the "
                                  "velocities stop spanning the admissible motions (S is singular): " +
                                      text.str() + " = 0");
    }
}
