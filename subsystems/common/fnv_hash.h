#pragma once
/// FNV-1a, 64 bits: a fingerprint of a text (not a cryptographic hash), for
/// telling whether what a file was made from has changed.
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace catapult {

inline std::uint64_t fnv1a64(std::string_view text) {
    std::uint64_t h = 14695981039346656037ull;  // offset basis
    for (const unsigned char c : text) {
        h ^= c;
        h *= 1099511628211ull;  // FNV prime
    }
    return h;
}

/// fnv1a64 as 16 lower-case hex digits.
inline std::string fnv1a64Hex(std::string_view text) {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a64(text)));
    return buf;
}

}  // namespace catapult
