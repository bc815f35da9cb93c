#pragma once
// Small helpers shared by the FE test files: node arrays, norms, the
// message an invalid input must name, and measured figures for the test XML.
#include <algorithm>
#include <array>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "subsystems/fe/simd_target.h"

namespace catapult::fe::test_support {

using Nodes = std::vector<Eigen::Vector3d>;
using Quads = std::vector<std::array<int, 4>>;

constexpr double kPi = 3.14159265358979323846;

inline Nodes zeros(std::size_t n) { return Nodes(n, Eigen::Vector3d::Zero()); }

// The largest nodal vector's length.
inline double maxNorm(const Nodes& f) {
    double m = 0.0;
    for (const Eigen::Vector3d& v : f) m = std::max(m, v.norm());
    return m;
}

// f must throw std::invalid_argument whose message contains needle.
inline void expectThrowsWith(const std::function<void()>& f, const std::string& needle) {
    try {
        f();
        ADD_FAILURE() << "no exception; expected one naming '" << needle << "'";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
}

// A measured number for RecordProperty (the test XML), 4 significant digits.
inline std::string measured(double value) {
    std::ostringstream os;
    os.precision(4);
    os << value;
    return os.str();
}

// Runs body() once on every SIMD target this processor runs (simd_target.h),
// each failure naming its target, and restores the target in use after.
inline void forEachSimdTarget(const std::function<void()>& body) {
    const std::string before = simdTarget();
    for (const std::string& target : simdTargets()) {
        useSimdTarget(target);
        SCOPED_TRACE("SIMD target " + target);
        body();
    }
    useSimdTarget(before);
}

}  // namespace catapult::fe::test_support
