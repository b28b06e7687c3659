// c_text.h: the pieces of text every generated C file is made of: names,
// string literals, the provenance lines, doc layouts and the symbols an
// expression reads.
#ifndef GEN_C_TEXT_H
#define GEN_C_TEXT_H

#include "join.h"
#include "model.h"

#include <ginac/ginac.h>
#include <set>

#include <string>
#include <unordered_map>
#include <vector>

std::string upper(std::string s);
std::string basename_of(const std::string &path);

// Text as the inside of a C string literal: quotes and backslashes escaped,
// anything outside printable ASCII as a three-digit octal escape.
std::string c_string_body(const std::string &text);

// Model-file text made safe inside a /* */ comment: no "*/" to close it, no
// "/*" to nest one (-Wcomment), no "??" to start a trigraph; a space goes
// between each such pair.
std::string c_comment_text(const std::string &text);

// The first lines of every generated file: its model file, and do not edit.
std::string provenance(const Model &m);

// The function list names array sizes as NQ, NX, ...; a header names them
// with the model prefix, HILARE_NQ, so that they match its macros.
std::string prefixed_sizes(const std::string &layout, const std::string &P);

// Text broken into lines of at most about 100 columns, later lines led by `lead`.
std::string wrapped(const std::string &text, const std::string &lead);

// The names of the symbols some expressions hold. The values of a function
// share subexpressions (GiNaC shares nodes): each node is walked once, and a
// name is inserted once per symbol node, not per occurrence. The visited
// nodes are held, so that no address is reused by a temporary op().
class SymbolNames {
public:
    explicit SymbolNames(std::set<std::string> &used) : used_(used) {}
    void operator()(const GiNaC::ex &e);

private:
    std::set<std::string> &used_;
    std::unordered_map<const GiNaC::basic *, GiNaC::ex> seen_;
};

#endif
