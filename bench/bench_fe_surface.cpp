// Google Benchmark of the FE surface kernels on the real tyre's surfaces
// (generateTyreMesh(TyreGeometry{}): 768 fabric quads on the rubber's inner
// nodes; those and 48 rim quads, 816 in all, bound the gas): the membrane's
// internal forces and the cavity's pressure loads, at an inflated and
// irregularly deformed state. The counter `time/quad` is the wall time per
// quad per evaluation.
#include "subsystems/fe/gas_cavity.h"
#include "subsystems/fe/membrane.h"
#include "subsystems/fe/tyre_mesh.h"

#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace {

using catapult::fe::GasCavity;
using catapult::fe::GasCavityParams;
using catapult::fe::GasCavityState;
using catapult::fe::MembraneBlock;
using catapult::fe::MembraneMaterial;
using catapult::fe::TyreGeometry;
using catapult::fe::TyreMesh;
using Eigen::Vector3d;

struct Surface {
    TyreMesh mesh;
    std::vector<Vector3d> x;  // current positions
};

// The default nose tyre, inflated (radially 3 %, axially 1 %), flattened a
// little at the bottom like a loaded tyre, with noise of 0.2 mm so that no
// two quads see the same strain.
Surface makeSurface() {
    Surface s;
    s.mesh = catapult::fe::generateTyreMesh(TyreGeometry{});
    for (std::size_t n = 0; n < s.mesh.nodes.size(); ++n) {
        const Vector3d& X = s.mesh.nodes[n];
        Vector3d y(1.03 * X.x(), 1.03 * X.y(), 1.01 * X.z());
        if (y.y() < -0.24) y.y() = -0.24 + 0.3 * (y.y() + 0.24);
        y += 2e-4 * Vector3d(std::sin(12.9898 * n), std::sin(78.233 * n), std::sin(37.719 * n));
        s.x.push_back(y);
    }
    return s;
}

void setCounters(benchmark::State& state, std::size_t quads) {
    state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(quads));
    state.counters["time/quad"] = benchmark::Counter(
        static_cast<double>(quads), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_MembraneInternalForces(benchmark::State& state) {
    const Surface s = makeSurface();
    const MembraneBlock block(s.mesh.inner_quads, s.mesh.nodes, MembraneMaterial{});
    std::vector<Vector3d> f(s.x.size(), Vector3d::Zero());
    for (auto _ : state) {
        for (Vector3d& fi : f) fi.setZero();
        benchmark::DoNotOptimize(block.addInternalForces(s.x, f));
        benchmark::ClobberMemory();
    }
    setCounters(state, block.size());
}
BENCHMARK(BM_MembraneInternalForces)->Unit(benchmark::kMicrosecond);

void BM_MembraneStrainEnergy(benchmark::State& state) {
    const Surface s = makeSurface();
    const MembraneBlock block(s.mesh.inner_quads, s.mesh.nodes, MembraneMaterial{});
    for (auto _ : state) benchmark::DoNotOptimize(block.strainEnergy(s.x));
    setCounters(state, block.size());
}
BENCHMARK(BM_MembraneStrainEnergy)->Unit(benchmark::kMicrosecond);

void BM_GasCavityPressureForces(benchmark::State& state) {
    const Surface s = makeSurface();
    const GasCavity gas(s.mesh.inner_quads, s.mesh.rim_quads, s.mesh.nodes, GasCavityParams{});
    std::vector<Vector3d> f(s.x.size(), Vector3d::Zero());
    for (auto _ : state) {
        for (Vector3d& fi : f) fi.setZero();
        const GasCavityState st = gas.addPressureForces(s.x, f);
        benchmark::DoNotOptimize(st.pressure);
        benchmark::ClobberMemory();
    }
    setCounters(state, s.mesh.inner_quads.size() + s.mesh.rim_quads.size());
}
BENCHMARK(BM_GasCavityPressureForces)->Unit(benchmark::kMicrosecond);

void BM_GasCavityVolume(benchmark::State& state) {
    const Surface s = makeSurface();
    const GasCavity gas(s.mesh.inner_quads, s.mesh.rim_quads, s.mesh.nodes, GasCavityParams{});
    for (auto _ : state) benchmark::DoNotOptimize(gas.volume(s.x));
    setCounters(state, s.mesh.inner_quads.size() + s.mesh.rim_quads.size());
}
BENCHMARK(BM_GasCavityVolume)->Unit(benchmark::kMicrosecond);

}  // namespace
