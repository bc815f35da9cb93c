#include "subsystems/fe/simd_target.h"

#include <fstream>
#include <thread>

namespace catapult::fe {

const char* simdTarget() {
#if defined(__AVX512F__)
    return "AVX-512";
#elif defined(__AVX2__)
    return "AVX2";
#elif defined(__AVX__)
    return "AVX";
#elif defined(__SSE2__)
    return "SSE2";
#elif defined(__ARM_NEON)
    return "NEON";
#else
    return "scalar";
#endif
}

namespace {

// The value of the first "key : value" line of /proc/cpuinfo with that key.
std::string cpuinfo(const std::string& key) {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line)) {
        if (line.compare(0, key.size(), key) != 0) continue;
        const std::size_t colon = line.find(':', key.size());
        if (colon == std::string::npos || line.find_first_not_of(" \t", key.size()) != colon) continue;
        const std::size_t start = line.find_first_not_of(" \t", colon + 1);
        return start == std::string::npos ? std::string() : line.substr(start);
    }
    return {};
}

}  // namespace

std::string cpuModel() {
    // Read once per process: sweeps and the optimiser run many launches.
    static const std::string model = [] {
        std::string name = cpuinfo("model name");
        if (name.empty()) {
            const std::string implementer = cpuinfo("CPU implementer"), part = cpuinfo("CPU part");
            if (!implementer.empty()) name = "CPU implementer " + implementer + ", part " + part;
        }
        if (name.empty()) name = "unknown";
        const unsigned n = std::thread::hardware_concurrency();
        return n > 0 ? name + " (" + std::to_string(n) + " logical processors)" : name;
    }();
    return model;
}

}  // namespace catapult::fe
