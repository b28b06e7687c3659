// functions.h: the C functions a model gets, as data. One registry names
// each function, what it is built on, how it is derived and its doc; the C
// emitter, the report, the baked variant and --only all read it. A derived
// function (FunctionSpec) holds its inputs (which array element is which
// symbol), its outputs and their values.
#ifndef GEN_FUNCTIONS_H
#define GEN_FUNCTIONS_H

#include "cse.h"
#include "mechanics.h"
#include "model.h"

#include <ginac/ginac.h>
#include <optional>
#include <set>
#include <string>
#include <vector>

struct InputArray {
    std::string name;                    // C argument name: q, qdot, nu, state, tau
    std::vector<GiNaC::symbol> symbols;  // element i is symbols[i]
    std::string layout;                  // for the doc comment
};

struct FunctionSpec {
    std::string name;   // without the model prefix: "mass_matrix"
    std::string doc;    // what it computes and where it is in the paper
    std::vector<InputArray> inputs;  // before the params argument
    std::string output;              // output array name; empty: returns a scalar
    size_t rows = 0, cols = 0;       // output shape, row-major
    std::string layout;              // output layout, for the doc comment
    std::vector<Assignment> values;  // "M[3]" = expr, or "return" = expr
    struct Output {
        std::string name, layout;
        size_t rows = 0, cols = 0;  // its shape, row-major
    };
    std::vector<Output> extra_outputs;  // further output arrays, after `output`
    // Named intermediate values (straight_line.h), computed before the
    // outputs in this order; targets are their names.
    std::vector<Assignment> locals;
    // An earlier function of the same file whose output this one builds on:
    // it is called first, with this function's inputs of the same names, into
    // a local array of its output's name; values read its elements as the
    // symbols `elements`, named "<output>[i]".
    struct Call {
        std::string function;                 // without the model prefix
        std::string size;                     // the array's size, e.g. "NC"
        std::vector<GiNaC::symbol> elements;  // element i of the array
    };
    std::vector<Call> calls;
};

// The argument arrays every function draws from, and the symbols each kind
// of output is nested on (rates or velocities first, then sines and cosines).
struct ApiInputs {
    InputArray q, qdot, nu, state, tau, nudot;
    std::vector<GiNaC::symbol> trig, rates, nus;
};
ApiInputs api_inputs(const Mechanics &k);

// A function whose output is matrix m, row-major, each entry nested on `nest`;
// an empty `nest` leaves entries as they are (Horner's form would expand them).
// Its name and doc are the registry's (model_functions fills them).
FunctionSpec matrix_function(std::vector<InputArray> inputs, const std::string &output, const std::string &layout,
                             const GiNaC::matrix &m, const std::vector<GiNaC::symbol> &nest);

// The function of fs called name (the firmware API builds on rhs).
const FunctionSpec &find_function(const std::vector<FunctionSpec> &fs, const std::string &name);

// ", "-separated names of the symbols, for layouts.
std::string symbol_list(const std::vector<GiNaC::symbol> &s);

// A function a model does not get, and why (the report says it).
struct OmittedFunction {
    std::string name, reason;
};

// What one function's derivation has to hand: the model, its mechanics, the
// argument arrays, the functions derived before it (in the registry's order)
// and the reduced equations as printed, shaped once on first use.
class Derivation {
public:
    Derivation(const Model &m, const Mechanics &k);
    const Model &m;
    const Mechanics &k;
    const ApiInputs in;
    std::vector<FunctionSpec> fs;
    const GiNaC::matrix &H();  // k.H nested on the sines and cosines
    const GiNaC::matrix &h();  // k.h nested on nu, then the sines and cosines

private:
    GiNaC::matrix H_, h_;
    bool have_H_ = false, have_h_ = false;
};

// What a maker returns: the function, or the reason the model lacks it. Its
// `slot` fills the "{}" of the registry's doc (a citation, or what the
// derivation chose).
struct Made {
    std::optional<FunctionSpec> f;
    std::string slot, reason;
};
inline Made made(FunctionSpec f, std::string slot = "") { return {std::move(f), std::move(slot), ""}; }
inline Made lacked(std::string reason) { return {std::nullopt, "", std::move(reason)}; }

// One function of the generated API: everything the generator knows of it.
struct FunctionEntry {
    const char *name;                     // without the model prefix: "mass_matrix"
    std::vector<const char *> built_on;   // earlier functions whose printed values or outputs it reads
    Made (*make)(Derivation &d);          // its derivation
    const char *doc;                      // the header's doc; "{}" takes the maker's slot
    const char *no_bake = nullptr;        // why it has no baked form, if it has none
    bool jacobian = false;                // its outputs are derivatives: the header gives their nonzeros
};

// Every function a model may get, in the header's order (a function comes
// after those it is built on); a model may omit some (OmittedFunction says why).
const std::vector<FunctionEntry> &function_registry();
const FunctionEntry &function_entry(const std::string &name);
std::vector<std::string> function_names();

// Which functions to derive: every one, or a set of names.
struct FunctionSelection {
    bool all = true;
    std::set<std::string> names;
    bool has(const std::string &name) const { return all || names.count(name) > 0; }
};

// The selection that building `wanted` takes: its names and, transitively,
// the functions whose printed values or outputs each is built on.
FunctionSelection needed_for(const std::set<std::string> &wanted);

// The functions of model m, their outputs shaped for printing (Horner nesting
// on the state symbols, see horner.h); k itself stays unshaped. With `only`,
// just those are derived, and the result holds them and the functions they
// call; omitted then names only the selected functions the model lacks. A
// function whose base the model lacks is left out without a reason of its own.
std::vector<FunctionSpec> model_functions(const Model &m, const Mechanics &k,
                                          std::vector<OmittedFunction> *omitted = nullptr,
                                          const std::set<std::string> *only = nullptr);

#endif
