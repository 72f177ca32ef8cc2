// A 64-bit hash that is the same in every run and on every machine (FNV-1a), for naming
// files in the on-disk caches. std::hash promises neither.
#pragma once

#include <cstdint>
#include <iomanip>
#include <sstream>
#include <string>
#include <string_view>

namespace rc {

inline constexpr std::uint64_t kFnvOffsetBasis = 0xcbf29ce484222325ull;
inline constexpr std::uint64_t kFnvPrime = 0x100000001b3ull;

inline std::uint64_t stableHash(std::string_view bytes, std::uint64_t hash = kFnvOffsetBasis)
{
    for (const char c : bytes) {
        hash ^= static_cast<unsigned char>(c);
        hash *= kFnvPrime;
    }
    return hash;
}

// stableHash as 16 hexadecimal digits: names of the same length for cache files.
inline std::string stableHashHex(std::string_view bytes)
{
    std::ostringstream text;
    text << std::hex << std::setw(16) << std::setfill('0') << stableHash(bytes);
    return text.str();
}

} // namespace rc
