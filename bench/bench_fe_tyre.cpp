// Google Benchmark of one 0.1 ms coupling step of the default model's FE
// tyres (FeTyre::advance), rolling at 5 m/s pressed to a quarter of their
// section height: each tyre at one step for every element and with its bead
// regions subcycled (simulation@fe_subcycling). The set-up (inflation and
// pressing, some seconds a tyre) is done once per tyre and setting, outside
// the timing; each iteration rolls a copy of the pressed tyre on.
#include <map>
#include <memory>
#include <string>
#include <utility>

#include <benchmark/benchmark.h>

#include "model/fe_tyres.h"
#include "model/reader.h"

namespace {

using catapult::fe::FeTyre;
using catapult::fe::RigidMotion;

constexpr double kH = 1e-4;     // the coupling step, s
constexpr double kSpeed = 5.0;  // m/s

struct Rolling {
    std::unique_ptr<FeTyre> tyre;
    RigidMotion at;  // the wheel now, rolling
};

Rolling& rolling(std::size_t gear, bool subcycled) {
    static std::map<std::pair<std::size_t, bool>, Rolling> cache;
    Rolling& r = cache[{gear, subcycled}];
    if (r.tyre) return r;
    const catapult::ModelSpec spec = catapult::loadModel(std::string(CATAPULT_SOURCE_DIR) + "/data/models/uav20t.xml");
    catapult::fe::FeTyreParams p = catapult::feTyreParams(spec, gear);
    p.subcycle_bead = subcycled;
    RigidMotion at;
    at.R = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
    at.p = Eigen::Vector3d(0, 0, 2 * p.geometry.outer_radius);
    r.tyre = std::make_unique<FeTyre>(p, at);
    r.tyre->inflate();
    const double radius = r.tyre->inflatedRadius(), section = p.geometry.outer_radius - p.geometry.rim_radius;
    at.p.z() = radius + 5e-3;
    r.tyre->moveRigidly(at);
    r.tyre->pressTo(radius - 0.25 * section);
    r.tyre->updateStableStep();
    at.p.z() = radius - 0.25 * section;
    at.v = Eigen::Vector3d(kSpeed, 0, 0);
    at.w = Eigen::Vector3d(0, kSpeed / at.p.z(), 0);
    r.at = at;
    return r;
}

void BM_TyreCouplingStep(benchmark::State& state) {
    const std::size_t gear = static_cast<std::size_t>(state.range(0));
    const bool subcycled = state.range(1) != 0;
    Rolling& r = rolling(gear, subcycled);
    FeTyre t = *r.tyre;
    RigidMotion m0 = r.at;
    for (auto _ : state) {
        RigidMotion m1 = m0;
        m1.p += kH * m0.v;
        m1.R = Eigen::AngleAxisd(m0.w.y() * kH, Eigen::Vector3d::UnitY()).toRotationMatrix() * m0.R;
        benchmark::DoNotOptimize(t.advance(kH, m0, m1));
        m0 = m1;
    }
    state.counters["step_us"] = 1e6 * t.step();
    state.counters["bead_step_us"] = 1e6 * t.beadStep();
    state.SetLabel(std::string(gear == 0 ? "nose" : "main") + (subcycled ? " tyre, subcycled" : " tyre, one step"));
}
// Args: gear (0 nose, 1 main), subcycled. The rolling tyre goes on from
// where the last iteration left it: a few hundred coupling steps (tens of
// ms) in all.
BENCHMARK(BM_TyreCouplingStep)->Args({0, 0})->Args({0, 1})->Args({1, 0})->Args({1, 1})->Unit(benchmark::kMicrosecond)
    ->MinTime(0.3);

}  // namespace
