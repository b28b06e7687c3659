// SHA-256 of a file's bytes, as 64 lower-case hex digits: what each generated
// file records of the model file it was made from, so that the build can tell
// a changed model from a touched one (sha256sum prints the same digits).
#ifndef GEN_SHA256_H
#define GEN_SHA256_H

#include <string>

// Throws gen_error naming the path if the file cannot be read.
std::string file_sha256(const std::string &path);

#endif
