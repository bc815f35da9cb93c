// The choice of the FE kernels' SIMD target (subsystems/fe/simd_target.h).
// The kernels themselves are compared with their scalar reference on every
// target the processor runs in test_hex8.cpp and test_membrane.cpp.
#include "subsystems/fe/simd_target.h"

#include "subsystems/fe/kernels.h"
#include "tests/fe/fe_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace catapult::fe {
namespace {

TEST(SimdTarget, RunsTheWidestTargetTheProcessorRunsUnlessForced) {
    const std::vector<std::string> targets = simdTargets();
    ASSERT_FALSE(targets.empty());
#if defined(__x86_64__)
    EXPECT_EQ(targets.back(), "sse2");  // every x86-64 processor runs the baseline
#elif defined(__aarch64__)
    EXPECT_EQ(targets, std::vector<std::string>{"neon"});
#endif
    const char* forced = std::getenv("CATAPULT_SIMD");
    if (forced && *forced)
        EXPECT_EQ(simdTarget(), forced);
    else
        EXPECT_EQ(simdTarget(), targets.front());
}

TEST(SimdTarget, EachTargetRunsItsRegisterWidth) {
    const std::map<std::string, int> width = {{"avx512", 8}, {"avx2", 4}, {"sse2", 2}, {"neon", 2}, {"generic", 2}};
    test_support::forEachSimdTarget([&] {
        ASSERT_EQ(width.count(simdTarget()), 1u) << simdTarget();
        EXPECT_EQ(simdLanes(), width.at(simdTarget()));
        EXPECT_EQ(detail::activeKernels().name, simdTarget());
        EXPECT_EQ(detail::kLanes % simdLanes(), 0);  // a stored group is whole slices
    });
}

TEST(SimdTarget, AnUnknownTargetIsRefusedNamingTheAllowedOnes) {
    const std::string before = simdTarget();
    try {
        useSimdTarget("avx1024");
        ADD_FAILURE() << "avx1024 accepted";
    } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("\"avx1024\""), std::string::npos) << what;
        for (const std::string& t : simdTargets()) EXPECT_NE(what.find(t), std::string::npos) << what;
    }
    EXPECT_EQ(simdTarget(), before);  // unchanged by the refusal
    test_support::expectThrowsWith([] { useSimdTarget(""); }, "allowed:");
    test_support::expectThrowsWith([] { useSimdTarget("AVX2"); }, "allowed:");  // names are lower case
}

}  // namespace
}  // namespace catapult::fe
