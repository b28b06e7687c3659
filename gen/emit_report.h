// emit_report.h: the derivation report, generated/<name>.md (byte-stable: no
// timings) and the summary wheelgen prints.
#ifndef GEN_EMIT_REPORT_H
#define GEN_EMIT_REPORT_H

#include "emit_c.h"
#include "mechanics.h"
#include "model.h"

#include <string>

// The committed markdown: structure, operation counts and A, S, H, h, E in LaTeX.
std::string report_markdown(const Model &m, const Mechanics &k, const EmittedC &c);

// The lines printed on stdout: the same figures plus the derivation time.
std::string report_summary(const Model &m, const Mechanics &k, const EmittedC &c, double seconds);

#endif
