#pragma once
// Tests of whole launches: the default model's path and a summary value by
// key (a key that did not happen fails the test and reads NaN).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "study/launch.h"

namespace catapult::test_support {

inline const std::string kDefaultModel = std::string(CATAPULT_SOURCE_DIR) + "/data/models/uav20t.xml";

inline double key(const LaunchResult& r, const char* k) {
    const auto& v = r.summary.at(k);
    EXPECT_TRUE(v.has_value()) << k;
    return v.value_or(std::nan(""));
}

}  // namespace catapult::test_support
