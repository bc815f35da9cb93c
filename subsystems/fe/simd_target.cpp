#include "subsystems/fe/simd_target.h"

#include "subsystems/fe/kernels.h"

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace catapult::fe {
namespace {

// A target of the build and whether this processor runs it.
struct Target {
    const detail::KernelTable& (*table)();
    bool (*runs)();
};

[[maybe_unused]] bool always() { return true; }

#if defined(__x86_64__) || defined(__i386__)
// The ISA levels the targets are compiled for (-march=x86-64-v4, -v3): every
// extension the compiler may use there, not only the vector ones.
bool runsV4() {
    __builtin_cpu_init();
#if defined(__clang__)
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
           __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw") &&
           __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
           __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2");
#else
    return __builtin_cpu_supports("x86-64-v4");
#endif
}
bool runsV3() {
    __builtin_cpu_init();
#if defined(__clang__)
    // (Clang 14 knows no "f16c" here; every processor with AVX2 and FMA has
    // it, and the kernels convert no half-precision numbers.)
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi") &&
           __builtin_cpu_supports("bmi2");
#else
    return __builtin_cpu_supports("x86-64-v3");
#endif
}
#endif

// The build's targets, widest first.
const std::vector<Target>& builtTargets() {
    static const std::vector<Target> targets = {
#if defined(CATAPULT_FE_HAS_AVX512)
        {&avx512::kernelTable, &runsV4},
#endif
#if defined(CATAPULT_FE_HAS_AVX2)
        {&avx2::kernelTable, &runsV3},
#endif
#if defined(CATAPULT_FE_HAS_SSE2)
        {&sse2::kernelTable, &always},
#endif
#if defined(CATAPULT_FE_HAS_NEON)
        {&neon::kernelTable, &always},
#endif
#if defined(CATAPULT_FE_HAS_GENERIC)
        {&generic::kernelTable, &always},
#endif
    };
    return targets;
}

std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
}

// The table of target `name`, or std::invalid_argument naming what is allowed.
const detail::KernelTable& tableOf(const std::string& name, const char* origin) {
    std::vector<std::string> built;
    for (const Target& t : builtTargets()) {
        if (t.table().name == name) {
            if (t.runs()) return t.table();
            throw std::invalid_argument(std::string(origin) + " = \"" + name +
                                        "\": this processor cannot run that SIMD target; it runs " +
                                        joined(simdTargets()));
        }
        built.push_back(t.table().name);
    }
    throw std::invalid_argument(std::string(origin) + " = \"" + name + "\" is not a SIMD target of this build; " +
                                "allowed: " + joined(simdTargets()) + " (built: " + joined(built) + ")");
}

const detail::KernelTable& initialTable() {
    const char* forced = std::getenv("CATAPULT_SIMD");
    if (forced && *forced) return tableOf(forced, "CATAPULT_SIMD");
    for (const Target& t : builtTargets())
        if (t.runs()) return t.table();
    throw std::logic_error("FE kernels: the build has no SIMD target this processor runs");
}

std::atomic<const detail::KernelTable*> active{nullptr};
std::mutex choosing;

const detail::KernelTable& activeTable() {
    if (const detail::KernelTable* t = active.load(std::memory_order_acquire)) return *t;
    std::lock_guard<std::mutex> lock(choosing);
    if (!active.load(std::memory_order_relaxed)) active.store(&initialTable(), std::memory_order_release);
    return *active.load(std::memory_order_relaxed);
}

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

namespace detail {
const KernelTable& activeKernels() { return activeTable(); }
}  // namespace detail

std::string simdTarget() { return activeTable().name; }

int simdLanes() { return activeTable().lanes; }

std::vector<std::string> simdTargets() {
    std::vector<std::string> names;
    for (const Target& t : builtTargets())
        if (t.runs()) names.push_back(t.table().name);
    return names;
}

void useSimdTarget(const std::string& name) {
    const detail::KernelTable& t = tableOf(name, "SIMD target");
    std::lock_guard<std::mutex> lock(choosing);
    active.store(&t, std::memory_order_release);
}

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
