// Unit: the largest moving mean over a window of recorded rows (the gears'
// 10 ms peak loads, study/recorder.h) against what it must be by hand.
#include <cmath>

#include <gtest/gtest.h>

#include "study/recorder.h"

namespace catapult {
namespace {

// Rows every 1 ms from t = 0 through t_end of value(t).
template <class F>
double peakOf(double window, double t_end, F value) {
    WindowPeak p(window);
    for (int k = 0; k * 1e-3 <= t_end + 1e-12; ++k) p.add(k * 1e-3, value(k * 1e-3));
    return p.peak;
}

TEST(WindowPeak, AConstantIsItsOwnMean) {
    EXPECT_DOUBLE_EQ(peakOf(0.010, 0.1, [](double) { return 3.5e5; }), 3.5e5);
}

TEST(WindowPeak, ASingleRowSpikeCountsOnceInTheTenRowsOfTheWindow) {
    // 10 rows in (t - 10 ms, t]: a spike of 1e5 over a base of 2e5 adds 1e4.
    const double p = peakOf(0.010, 0.1, [](double t) { return std::abs(t - 0.05) < 1e-9 ? 3e5 : 2e5; });
    EXPECT_NEAR(p, 2e5 + 1e5 / 10, 1e-6);
}

TEST(WindowPeak, APlateauLongerThanTheWindowKeepsItsHeight) {
    const double p = peakOf(0.010, 0.2, [](double t) { return t > 0.05 && t < 0.08 ? 5e5 : 1e5; });
    EXPECT_NEAR(p, 5e5, 1e-6);
}

TEST(WindowPeak, ARampPeaksAtTheMeanOfItsLastTenRows) {
    // v = t (s) on rows 0 ... 100 ms: the last window holds 91 ... 100 ms.
    const double p = peakOf(0.010, 0.1, [](double t) { return t; });
    EXPECT_NEAR(p, 0.0955, 1e-12);
}

TEST(WindowPeak, NothingBeforeTheFirstWindowIsFull) {
    // A spike at 5 ms is averaged over the ten rows of the first full window
    // (1 ... 10 ms), not over the six rows seen by then (which would give 1e6/6).
    const double p = peakOf(0.010, 0.05, [](double t) { return std::abs(t - 0.005) < 1e-9 ? 1e6 : 0.0; });
    EXPECT_NEAR(p, 1e6 / 10, 1e-6);
}

}  // namespace
}  // namespace catapult
