// emit_report.h: the derivation report, generated/<name>.md (byte-stable: no
// timings) and the summary wheelgen prints.
#ifndef GEN_EMIT_REPORT_H
#define GEN_EMIT_REPORT_H

#include "emit_c.h"
#include "functions.h"
#include "mechanics.h"
#include "model.h"

#include <string>

// The committed markdown: structure, operation counts and A, S, H, h, E in LaTeX.
// `omitted` names the functions this model does not get, and why.
std::string report_markdown(const Model &m, const Mechanics &k, const EmittedC &c,
                            const std::vector<OmittedFunction> &omitted);

// The lines printed on stdout: the same figures plus the derivation time.
std::string report_summary(const Model &m, const Mechanics &k, const EmittedC &c, double seconds);

#endif
