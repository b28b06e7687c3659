// join.h: strings joined with a separator, the one helper every room of
// wheelgen writes lists with.
#ifndef GEN_JOIN_H
#define GEN_JOIN_H

#include <string>
#include <vector>

inline std::string join(const std::vector<std::string> &items, const std::string &sep)
{
    std::string out;
    for (size_t i = 0; i < items.size(); ++i) out += (i ? sep : "") + items[i];
    return out;
}

#endif
