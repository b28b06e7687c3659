// emit_report.cpp: what a reader sets beside the paper.
#include "emit_report.h"
#include "drivetrain.h"
#include "latex_printer.h"
#include "report_form.h"

#include <cstdio>
#include <sstream>

using namespace GiNaC;

namespace {

std::string rows_1based(const std::vector<size_t> &rows)
{
    std::string s = "{";
    for (size_t i = 0; i < rows.size(); ++i) s += (i ? ", " : "") + std::to_string(rows[i] + 1);
    return s + "}";
}

// "beta_castor" -> "\beta_{\mathrm{castor}}", "m_c" -> "m_{c}".
std::string tex_name(const std::string &name)
{
    static const char *const greek[] = {"alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota",
                                        "kappa", "lambda", "mu", "nu", "xi", "pi", "rho", "sigma", "tau", "upsilon",
                                        "phi", "chi", "psi", "omega"};
    size_t u = name.find('_');
    std::string base = name.substr(0, u), sub = u == std::string::npos ? "" : name.substr(u + 1);
    for (const char *g : greek)
        if (base == g) base = std::string("\\") + (base == "phi" ? "varphi" : g);
    if (sub.empty()) return base;
    return base + "_{" + (sub.size() > 1 ? "\\mathrm{" + sub + "}" : sub) + "}";
}

LatexPrinter tex_names(const Model &m, const Mechanics &k)
{
    LatexPrinter pr;
    for (auto &q : k.q) pr.names[q.get_name()] = tex_name(q.get_name());
    for (size_t i = 0; i < k.q.size(); ++i) pr.names[k.qdot[i].get_name()] = "\\dot{" + tex_name(k.q[i].get_name()) + "}";
    for (auto &a : k.angles) {
        if (a.is_radical()) {
            pr.names[a.s.get_name()] = "\\rho_{" + a.s.get_name().substr(4) + "}";
            continue;
        }
        std::string angle = tex_name(k.q_names[a.index]);
        // Braced, so that a power reads (cos beta)^2, not cos(beta^2).
        pr.names[a.s.get_name()] = "{\\sin " + angle + "}";
        pr.names[a.c.get_name()] = "{\\cos " + angle + "}";
    }
    for (auto &p : m.params) pr.names[p.name] = tex_name(p.name);
    for (size_t i = 0; i < k.nnu(); ++i)  // zeta, the steering rates, read as sigma dot
        pr.names[k.nu[i].get_name()] = i < k.velocities.size() ? tex_name(k.nu[i].get_name())
                                                               : "\\dot{" + tex_name(m.steering[i - k.velocities.size()].name) + "}";
    for (auto &t : k.tau) pr.names[t.get_name()] = tex_name(t.get_name());
    return pr;
}

std::string op_table(const EmittedC &c)
{
    std::ostringstream os;
    os << "| function | + - | * | / | calls | total |\n|---|---:|---:|---:|---:|---:|\n";
    for (auto &[name, o] : c.ops)
        os << "| " << name << " | " << o.add << " | " << o.mul << " | " << o.div << " | " << o.call << " | " << o.total() << " |\n";
    return os.str();
}

const char *class_name(size_t dm, size_t ds)
{
    if (dm == 3) return "omnidirectional";
    if (dm == 2 && ds == 0) return "differential drive (unicycle-like)";
    if (dm == 2) return "one steering wheel on an otherwise free platform (tricycle-like)";
    if (ds == 1) return "car-like";
    return "two independently steered wheels";
}

std::string velocity_meaning(const Model &m, const Mechanics &k, size_t i)
{
    if (i < k.velocities.size()) {
        const VelocityRow &v = k.velocities[i];
        return v.doc + (v.unit.empty() ? "" : " [" + v.unit + "]");
    }
    const Steering &s = m.steering[i - k.velocities.size()];
    return "rate of steering coordinate '" + s.name + "' [rad/s]";
}

// The coordinates, velocities and inputs, and what the rank analysis found.
void coordinates_section(std::ostringstream &os, const Model &m, const Mechanics &k, const LatexPrinter &tex)
{
    os << "## Coordinates, velocities and inputs\n\n";
    for (size_t i = 0; i < k.nq(); ++i) os << "- q" << i + 1 << " = " << k.q_names[i] << "\n";
    if (k.velocities_chosen)
        os << "\nThe model file gives no [[velocity]] rows: the generator chose the basis below, the first unit rows "
              "on (v_x, v_y, omega) that span the admissible twists.\n";
    os << "\n";
    for (size_t i = 0; i < k.nnu(); ++i) os << "- ν" << i + 1 << " = " << k.nu[i].get_name() << ": " << velocity_meaning(m, k, i) << "\n";
    os << "\n";
    for (size_t i = 0; i < k.ntau(); ++i) os << "- τ" << i + 1 << " = " << k.tau[i].get_name() << ": " << k.tau_meaning[i] << "\n";
    os << "\n";
    if (!k.singular_where.empty()) {
        os << "**Warning**: the velocities stop spanning the admissible motions (S is singular) where any of these vanishes:\n\n";
        for (auto &f : k.singular_where) os << "- $" << tex.print(f) << " = 0$\n";
        os << "\n";
    }
    os << "- constraint rows: " << k.nc() << " (rolling rows of every wheel, then no-slip rows)\n";
    os << "- rank of A: " << k.rank << "\n";
    os << "- dependent rows (1-based; each lies in the span of the others): " << rows_1based(k.dependent_rows) << "\n";
    os << "- rows kept to derive S: " << rows_1based(k.independent_rows) << "\n";
    os << "- generalized mobility (dimension of nu): " << k.mobility << "\n";
    os << "- proven symbolically: A S = 0, N S = I, M and H symmetric, H and h free of theta\n\n";
}

}  // namespace

std::string report_markdown(const Model &m, const Mechanics &k, const EmittedC &c,
                            const std::vector<OmittedFunction> &omitted)
{
    std::ostringstream os;
    LatexPrinter tex = tex_names(m, k);
    const ReportForm form(k, tex);
    auto shaped = [&](const matrix &x, const std::vector<symbol> &rates = {}) { return tex.print(form.shape(x, rates)); };
    os << "<!-- Model file: " << m.source.substr(m.source.find_last_of('/') + 1) << ", sha256 " << m.source_sha256 << " -->\n"
       << "<!-- Generated by wheelgen; do not edit. Change the model file and run `make generate`. -->\n\n";
    os << "# Derivation report: " << m.name << "\n\n";
    os << "Coordinates q = [";
    for (size_t i = 0; i < k.nq(); ++i) os << (i ? ", " : "") << k.q_names[i];
    os << "], velocities nu = [";
    for (size_t i = 0; i < k.nnu(); ++i) os << (i ? ", " : "") << k.nu[i].get_name();
    os << "], inputs tau = [";
    for (size_t i = 0; i < k.ntau(); ++i) os << (i ? ", " : "") << k.tau[i].get_name();
    os << "].\n\n";
    os << "**Campion type (δm, δs) = (" << k.delta_m << ", " << k.delta_s << ")**: " << class_name(k.delta_m, k.delta_s)
       << ". δm = 3 − rank C1*(σ), C1* the no-slip rows of the fixed and steerable wheels; δs = the rank over σ of "
          "the turning of the admissible body twists.\n\n";
    if (!m.references.source.empty()) os << "Equation numbers refer to: *" << m.references.source << "*.\n\n";
    os << "## Parameters\n\n| name | default | unit | meaning |\n|---|---|---|---|\n";
    for (auto &p : m.params) {
        char v[64];
        std::snprintf(v, sizeof v, "%.6g", p.value);
        os << "| " << p.name << " | " << v << (p.text.empty() || p.text == v ? "" : " (" + p.text + ")") << " | " << p.unit
           << " | " << p.doc << " |\n";
    }
    os << "\nDocs marked ASSUMED are values the source does not give.\n\n";
    coordinates_section(os, m, k, tex);
    os << "## Operations per generated function\n\n" << op_table(c) << "\n";
    os << "Counted as printed: each binary + - * / is one operation, a negation one addition, and each "
          "call (sin, cos, sqrt, ...) one call, a call of another generated function too (contact_forces "
          "calls constraint_forces: its own count is the projection only); sin and cos of each angle are computed "
          "once per function.\n\n";
    if (!omitted.empty()) {
        os << "Functions this model does not get:\n\n";
        for (auto &o : omitted) os << "- " << m.name << "_" << o.name << ": " << o.reason << "\n";
        os << "\n";
    }
    auto eq = [&](const std::string &n) { return m.references.source.empty() || n.empty() ? std::string() : " (" + n + ")"; };
    os << "Below, sines and cosines of angle sums are contracted where that shortens an entry, and long entries are "
          "collected by the rates and factored; wheelgen proves each shaped entry equal to the derived one.\n\n";
    os << "## Constraint matrix A" << eq(m.references.constraints) << "\n\n$$A = " << shaped(k.A) << "$$\n\n";
    os << "## Null space S" << eq(m.references.null_space) << "\n\n$$S = " << shaped(k.S) << "$$\n\n";
    os << "## Inertia matrix M" << eq(m.references.lagrange) << "\n\nM(q) = d²T/dq̇² of M q̈ + V = B τ − Aᵀλ.\n\n$$M = "
       << shaped(k.M) << "$$\n\n";
    os << "## Velocity terms V\n\nV(q, q̇) = d/dt(M) q̇ − ∂T/∂q, the Coriolis and centrifugal terms.\n\n$$V = "
       << shaped(k.V, k.qdot) << "$$\n\n";
    const bool drives = has_drivetrain(m);
    if (drives)
        os << "## Joint forces D\n\nD(q̇) on the left of M q̈ + V + D = B τ − Aᵀλ: per joint, viscous friction b q̇, "
              "Coulomb friction c q̇ / √(q̇² + s²) and a motor's back-EMF n² k_t k_e q̇ / R. A motor's rotor adds "
              "½ J_m (n q̇)² to T, so n² J_m to M.\n\n$$D = "
           << shaped(k.D, k.qdot) << "$$\n\n";
    os << "## Input matrix B\n\nColumn j is 1 at the coordinate input j acts on"
       << (drives ? "; a motor's voltage input, with current i = (u − k_e n q̇)/R and torque n k_t i, has n k_t / R there" : "")
       << ".\n\n$$B = " << tex.print(k.B) << "$$\n\n";
    os << "## Reduced inertia H = S^T M S\n\n$$H = " << shaped(k.H) << "$$\n\n";
    os << "## Reduced bias h = S^T (M Sdot nu + V" << (drives ? " + D" : "") << ")\n\n$$h = " << shaped(k.h, k.nu)
       << "$$\n\n";
    os << "## Input map E = S^T B\n\n$$E = " << shaped(k.E) << "$$\n\n";
    os << "## State-space form" << eq(m.references.state_space) << "\n\n"
       << "$$\\dot q = S(q)\\,\\nu, \\qquad H(q)\\,\\dot\\nu + h(q, \\nu) = S^T B\\,\\tau$$\n\n"
       << "B selects the coordinate each input acts on, so E = SᵀB holds the columns of S at those coordinates.";
    if (!m.references.state_space.empty())
        os << " The paper's " << m.references.state_space << " writes the input term as τ itself; it is SᵀB τ, and with "
              "these S it differs from τ.";
    os << "\n";
    return os.str();
}

std::string report_summary(const Model &m, const Mechanics &k, const EmittedC &c, double seconds)
{
    std::ostringstream os;
    os << m.name << " (" << m.source << "): nq " << k.nq() << ", constraints " << k.nc() << ", rank " << k.rank
       << ", dependent rows " << rows_1based(k.dependent_rows) << ", mobility " << k.mobility << "\n";
    for (auto &[name, o] : c.ops) {
        char line[160];
        std::snprintf(line, sizeof line, "  %-18s %5zu ops (%zu +-, %zu *, %zu /, %zu calls)\n", name.c_str(), o.total(),
                      o.add, o.mul, o.div, o.call);
        os << line;
    }
    char t[80];
    std::snprintf(t, sizeof t, "  derived and printed in %.1f ms\n", seconds * 1e3);
    os << t;
    return os.str();
}
