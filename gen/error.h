// error.h: the one exception type of wheelgen. It carries "FILE:LINE" (or
// "FILE" where no line applies) and is caught once, in main().
#ifndef GEN_ERROR_H
#define GEN_ERROR_H

#include <stdexcept>
#include <string>

struct gen_error : std::runtime_error {
    gen_error(const std::string &where, const std::string &what)
        : std::runtime_error(where + ": " + what) {}
};

// "FILE:LINE", the location prefix of an error in a model file.
inline std::string at_line(const std::string &file, long line)
{
    return line > 0 ? file + ":" + std::to_string(line) : file;
}

#endif
