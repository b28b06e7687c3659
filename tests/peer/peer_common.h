/* peer_common.h: what the hand-built Simbody peers share: the command line,
 * the initial speeds from Simbody's own constraint Jacobian, and the
 * integration to a final time. Each peer (simbody_<robot>.cpp) supplies its
 * bodies, joints and constraints and its mapping to the model's state. */
#ifndef PEER_COMMON_H
#define PEER_COMMON_H

#include <Simbody.h>

#include <string>
#include <vector>

namespace peer {

/* Bad command-line input; peer::main reports it and exits 2. */
struct UsageError {
    std::string msg;
};

/* One hand-built robot. Its state x and rates follow the generated model's
 * order, q then nu (the peer's --init and output use it). */
class Robot {
public:
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter;
    SimTK::GeneralForceSubsystem forces;

    Robot() : matter(system), forces(system) {}
    virtual ~Robot() = default;

    virtual const char *prog() const = 0;
    virtual const std::vector<std::string> &param_names() const = 0;
    virtual void params_default(double p[]) const = 0;
    virtual int nq() const = 0;
    virtual int nnu() const = 0;
    virtual int ntau() const = 0;
    /* Throws UsageError for values Simbody cannot take (say which). */
    virtual void check_params(const double p[]) const = 0;
    /* Names of the inputs, in the model's order, as wheelsim's CSV heads them. */
    virtual const std::vector<std::string> &tau_names() const = 0;
    /* Bodies, joints and constraints. */
    virtual void build(const double p[]) = 0;
    /* After build: the mobilizer each input drives, as a generalized force on
     * its first mobility (the model's B: +tau on that coordinate). */
    virtual std::vector<const SimTK::MobilizedBody *> driven() const = 0;
    /* q from x[0..nq), and the speeds that x's nu fixes (the platform's and
     * the steering's); the mobilities it leaves at zero are the dependent
     * ones, which set_initial_state solves from the constraints. */
    virtual void set_known(SimTK::State &s, const double x[]) const = 0;
    /* Whether mobility u-index j is one set_known fixed. */
    virtual bool known_u(const SimTK::State &s, int j) const = 0;
    /* x[nq + nnu] and q dot[nq] from a state realized to Velocity. */
    virtual void model_state(const SimTK::State &s, double x[], double qdot[]) const = 0;
};

/* Runs the peer's command line (see the usage it prints) on robot r:
 * exit status 0, 2 for bad input, 1 when Simbody fails. */
int main(Robot &r, int argc, char **argv);

} // namespace peer

#endif
