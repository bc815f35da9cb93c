// Verification: the default model's FE tyres, inflated and pressed onto the
// deck, against an empirical aircraft-tyre relation at rated deflection.
//
// Raymer, Aircraft Design: A Conceptual Approach (AIAA), section on tyre
// sizing: a tyre carries its load on the footprint at the inflation pressure,
// W = P·A_p, with the footprint area A_p ≈ 2.3·√(w·d)·(d/2 − R_r), w the
// section width, d the outer diameter and d/2 − R_r the deflection δ (R_r
// the loaded radius). The relation is dimensionless and fitted on bias-ply
// aircraft tyres near their rated deflection, about a third of the section
// height (Tire and Rim Association practice: 32 % is used here). The
// fabric's stiffness in the default model was chosen with it (the FE load at
// rated deflection grows with the fabric's E·t; see the model file's notes),
// so this test is the check that the model stays on it.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "model/fe_tyres.h"
#include "model/reader.h"

namespace catapult {
namespace {

const std::string kModel = std::string(CATAPULT_SOURCE_DIR) + "/data/models/uav20t.xml";

void expectOnRaymersRelation(std::size_t gear) {
    const ModelSpec spec = loadModel(kModel, {});
    fe::FeTyre t = inflatedTyre(spec, gear);
    const fe::TyreGeometry& g = t.params().geometry;
    const double R = t.inflatedRadius();
    const double delta = 0.32 * (g.outer_radius - g.rim_radius);
    const double load = t.pressTo(R - delta);
    const double raymer = 2.3 * t.params().inflation_pressure * std::sqrt(g.section_width * 2.0 * R) * delta;
    std::printf("[ figures  ] gear %s: at %.1f mm (32 %% of the section height) FE %.1f kN, Raymer %.1f kN, "
                "ratio %.3f; inflation growth %.1f %%\n",
                spec.gears[gear].name.c_str(), 1e3 * delta, load / 1e3, raymer / 1e3, load / raymer,
                100.0 * (R / g.outer_radius - 1.0));
    EXPECT_NEAR(load, raymer, 0.15 * raymer) << "15 %: the issue's bound at rated load";
}

TEST(TyreRelation, TheNoseTyreCarriesRaymersLoadAtRatedDeflection) { expectOnRaymersRelation(0); }

TEST(TyreRelation, TheMainTyreCarriesRaymersLoadAtRatedDeflection) { expectOnRaymersRelation(1); }

}  // namespace
}  // namespace catapult
