// Verification: the default model's FE tyres pressed statically far past
// their rated deflection, with their bead regions (bead bundle, apex) of a
// stiffer rubber and the rim's flanges as a contact surface
// (subsystems/fe/rim_contact.h). Without them the sidewall rolls over the
// bead's outer corner, held on the seat, and shears the bead element flat:
// the nose tyre's inverts near 72 % of its section height (223 kN), finer
// meshes sooner. With them the load keeps rising to 90 % of the section
// height and no element inverts.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/fe_tyres.h"
#include "model/reader.h"

namespace catapult {
namespace {

const std::string kModel = std::string(CATAPULT_SOURCE_DIR) + "/data/models/uav20t.xml";

// Loads at 30, 40, …, 90 % of the section height, pressed in turn.
std::vector<double> deepPress(const std::string& gear_name, std::size_t gear) {
    const std::string fe = "gear[" + gear_name + "]/tyre/fe@";
    const ModelSpec spec =
        loadModel(kModel, {fe + "bead_height=30 mm", fe + "flange_height=20 mm", fe + "flange_thickness=10 mm"});
    fe::FeTyre t = inflatedTyre(spec, gear);
    const fe::TyreGeometry& g = t.params().geometry;
    const double section = g.outer_radius - g.rim_radius;
    std::vector<double> loads;
    for (int percent = 30; percent <= 90; percent += 10) {
        loads.push_back(t.pressTo(t.inflatedRadius() - 0.01 * percent * section));
        std::printf("[ figures  ] %s at %d %%: %.1f kN, %.1f kN on the rim's flanges and seat, smallest det F %.3f\n",
                    gear_name.c_str(), percent, loads.back() / 1e3, t.status().rim_load / 1e3, t.status().min_det_F);
        // No element near inverting (the run stops at det F <= 0).
        EXPECT_GT(t.status().min_det_F, 0.05) << gear_name << " at " << percent << " %";
    }
    return loads;
}

void expectRisingLoad(const std::vector<double>& loads, const char* gear) {
    ASSERT_EQ(loads.size(), 7u);
    for (std::size_t k = 1; k < loads.size(); ++k)
        EXPECT_GT(loads[k], loads[k - 1] * 1.05) << gear << ": every 10 % deeper carries more";
    // And it does not soften towards the rim: the last 10 % add at least
    // 0.9 of what the 10 % from 40 to 50 % added (measured 1.87 on the nose
    // tyre, whose inner tread meets the flange tops by 90 %, and 1.05 on
    // the main tyre).
    EXPECT_GT(loads[6] - loads[5], 0.9 * (loads[2] - loads[1])) << gear;
}

TEST(TyreDeepPress, CalibrationPressesATyreWithABeadRegionTo90Percent) {
    // catapult calibrate's rows: to 68 % of the section height for the
    // default tyres (their bead elements invert near 75 %), to 90 % for a
    // tyre with a bead region, which the presses below show carries it.
    ModelSpec spec = loadModel(kModel, {});
    const std::vector<double>& plain = calibrationFractions(feTyreParams(spec, 0));
    spec.gears[0].fe_tyre.bead_height = 0.03;
    const std::vector<double>& deep = calibrationFractions(feTyreParams(spec, 0));
    EXPECT_DOUBLE_EQ(plain.back(), 0.68);
    EXPECT_DOUBLE_EQ(deep.back(), 0.90);
    EXPECT_TRUE(std::equal(plain.begin(), plain.end(), deep.begin())) << "the same rows, then deeper ones";
    EXPECT_EQ(deep.size(), plain.size() + 3);
}

TEST(TyreDeepPress, TheNoseTyreCarriesARisingLoadTo90PercentOfItsSection) {
    // Measured: 71.7, 101.9, 138.7, 179.1, 220.3, 266.7, 335.7 kN (det F 0.25
    // at 90 %, the flange tops then carrying 12.5 kN through the tread).
    expectRisingLoad(deepPress("nose", 0), "nose");
}

TEST(TyreDeepPress, TheMainTyreCarriesARisingLoadTo90PercentOfItsSection) {
    // Measured: 125.7, 179.3, 241.7, 310.1, 378.1, 440.8, 506.3 kN (det F
    // 0.08 at 90 %, in a bead element).
    expectRisingLoad(deepPress("main_left", 1), "main");
}

}  // namespace
}  // namespace catapult
