// Google Benchmark of the FE kernels: the hex8 internal-force evaluation over
// a block of 4000 distorted, deformed elements, per integration scheme, and the
// damping evaluation; the breaking pin's elastic-plastic block over 320
// distorted elements loaded in the plastic range. The counter `time/element`
// is the wall time per element per evaluation (the figures quoted in
// subsystems/fe/hex8.h and plastic_hex8.h).
#include "subsystems/fe/hex8.h"
#include "subsystems/fe/plastic_hex8.h"

#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <vector>

namespace {

using catapult::fe::Hex8Block;
using catapult::fe::Hex8Integration;
using catapult::fe::MooneyRivlin;
using Eigen::Vector3d;

// A 20 × 20 × 10 brick mesh of 1 cm elements, nodes moved irregularly by up to
// 1 mm, and a current state with stretch, shear, bending and noise.
struct Problem {
    std::vector<Vector3d> X;
    std::vector<Vector3d> x;
    std::vector<Vector3d> v;
    std::vector<std::array<int, 8>> conn;
};

Problem makeProblem() {
    constexpr int nx = 20, ny = 20, nz = 10;
    constexpr double h = 0.01;
    Problem p;
    auto id = [](int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); };
    for (int k = 0; k <= nz; ++k)
        for (int j = 0; j <= ny; ++j)
            for (int i = 0; i <= nx; ++i) {
                const int n = id(i, j, k);
                const Vector3d noise(std::sin(12.9898 * n), std::sin(78.233 * n), std::sin(37.719 * n));
                p.X.push_back(Vector3d(i * h, j * h, k * h) + 0.1 * h * noise);
            }
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                p.conn.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                                  id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
                                  id(i, j + 1, k + 1)});
    for (std::size_t n = 0; n < p.X.size(); ++n) {
        const Vector3d& X = p.X[n];
        Vector3d y(1.1 * X.x() + 0.1 * X.y(), 0.95 * X.y(), 0.97 * X.z() + 0.5 * X.x() * X.x());
        y += 0.02 * h * Vector3d(std::cos(3.1 * n), std::cos(1.7 * n), std::cos(2.3 * n));
        p.x.push_back(y);
        p.v.push_back(Vector3d(std::sin(0.7 * n), std::cos(0.3 * n), std::sin(1.9 * n)));
    }
    return p;
}

void setCounters(benchmark::State& state, int elements) {
    state.SetItemsProcessed(state.iterations() * elements);
    state.counters["time/element"] = benchmark::Counter(
        static_cast<double>(elements), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_Hex8InternalForces(benchmark::State& state) {
    const Problem p = makeProblem();
    const auto scheme = static_cast<Hex8Integration>(state.range(0));
    const Hex8Block block(p.conn, p.X, MooneyRivlin{}, scheme);
    std::vector<Vector3d> f(p.X.size(), Vector3d::Zero());
    for (auto _ : state) {
        for (Vector3d& fi : f) fi.setZero();
        benchmark::DoNotOptimize(block.accumulateInternalForces(p.x, f));
        benchmark::ClobberMemory();
    }
    setCounters(state, block.elementCount());
    state.SetLabel(scheme == Hex8Integration::OnePointHourglass ? "one-point + hourglass" : "2x2x2 F-bar");
}
BENCHMARK(BM_Hex8InternalForces)
    ->Arg(static_cast<int>(Hex8Integration::OnePointHourglass))
    ->Arg(static_cast<int>(Hex8Integration::FbarGauss2))
    ->Unit(benchmark::kMicrosecond);

void BM_Hex8DampingForces(benchmark::State& state) {
    const Problem p = makeProblem();
    const auto scheme = static_cast<Hex8Integration>(state.range(0));
    const Hex8Block block(p.conn, p.X, MooneyRivlin{}, scheme);
    std::vector<Vector3d> f(p.X.size(), Vector3d::Zero());
    for (auto _ : state) {
        for (Vector3d& fi : f) fi.setZero();
        block.accumulateDampingForces(p.x, p.v, 1e-5, f);
        benchmark::ClobberMemory();
    }
    setCounters(state, block.elementCount());
    state.SetLabel(scheme == Hex8Integration::OnePointHourglass ? "one-point + hourglass" : "2x2x2 F-bar");
}
BENCHMARK(BM_Hex8DampingForces)
    ->Arg(static_cast<int>(Hex8Integration::OnePointHourglass))
    ->Arg(static_cast<int>(Hex8Integration::FbarGauss2))
    ->Unit(benchmark::kMicrosecond);

// Elastic and damping forces in one pass (what a tyre with rubber hysteresis
// evaluates every step).
void BM_Hex8ElasticAndDampingForces(benchmark::State& state) {
    const Problem p = makeProblem();
    const Hex8Block block(p.conn, p.X, MooneyRivlin{}, Hex8Integration::OnePointHourglass);
    std::vector<Vector3d> f(p.X.size(), Vector3d::Zero()), fd(p.X.size(), Vector3d::Zero());
    for (auto _ : state) {
        for (Vector3d& fi : f) fi.setZero();
        for (Vector3d& fi : fd) fi.setZero();
        benchmark::DoNotOptimize(block.accumulateForces(p.x, p.v, 1e-5, f, fd));
        benchmark::ClobberMemory();
    }
    setCounters(state, block.elementCount());
    state.SetLabel("one-point + hourglass, fused");
}
BENCHMARK(BM_Hex8ElasticAndDampingForces)->Unit(benchmark::kMicrosecond);

// The pin's block: 8 × 8 × 5 elements of 2 mm, nodes moved irregularly by up
// to 0.2 mm, and a sequence of kPinStates states stretched along x from 1 %
// to 4 % with lateral contraction, shear and node noise (hourglass modes).
// Each evaluation takes the next state, so every element loads plastically
// and runs the return mapping; after the last state the history is reset
// from a copy of the virgin block (inside the timing, < 1 ns per element).
// Argument: 0 plastic loading; 1 the same with the viscous stress (β > 0);
// 2 elastic (the first state scaled to 0.05 % strain, repeated: no return
// mapping, the floor of the element's cost).
constexpr int kPinStates = 64;

struct PinProblem {
    std::vector<Vector3d> X;
    std::vector<std::array<int, 8>> conn;
    std::vector<std::vector<Vector3d>> x;  // the states
    std::vector<Vector3d> v;
};

PinProblem makePinProblem(bool elastic) {
    constexpr int nx = 8, ny = 8, nz = 5;
    constexpr double h = 0.002;
    PinProblem p;
    auto id = [](int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); };
    for (int k = 0; k <= nz; ++k)
        for (int j = 0; j <= ny; ++j)
            for (int i = 0; i <= nx; ++i) {
                const int n = id(i, j, k);
                const Vector3d noise(std::sin(12.9898 * n), std::sin(78.233 * n), std::sin(37.719 * n));
                p.X.push_back(Vector3d(i * h, j * h, k * h) + 0.1 * h * noise);
            }
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                p.conn.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                                  id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
                                  id(i, j + 1, k + 1)});
    const int states = elastic ? 1 : kPinStates;
    for (int s = 0; s < states; ++s) {
        const double e = elastic ? 5e-4 : 0.01 + 0.03 * s / (kPinStates - 1);
        const double noise = elastic ? 0.0 : 0.005 * h;
        std::vector<Vector3d> x;
        for (std::size_t n = 0; n < p.X.size(); ++n) {
            const Vector3d& X = p.X[n];
            Vector3d y((1 + e) * X.x() + 0.2 * e * X.y(), (1 - 0.5 * e) * X.y(), (1 - 0.5 * e) * X.z());
            y += noise * Vector3d(std::cos(3.1 * n), std::cos(1.7 * n), std::cos(2.3 * n));
            x.push_back(y);
        }
        p.x.push_back(x);
    }
    for (std::size_t n = 0; n < p.X.size(); ++n)
        p.v.push_back(Vector3d(std::sin(0.7 * n), std::cos(0.3 * n), std::sin(1.9 * n)));
    return p;
}

void BM_PlasticHex8Forces(benchmark::State& state) {
    const int mode = static_cast<int>(state.range(0));
    const PinProblem p = makePinProblem(mode == 2);
    const catapult::fe::ElastoPlastic steel(catapult::fe::ElastoPlasticParams{});
    const catapult::fe::PlasticHex8Block virgin(p.conn, p.X, steel);
    catapult::fe::PlasticHex8Block block = virgin;
    const double beta = mode == 1 ? 1e-7 : 0.0;
    std::vector<Vector3d> f(p.X.size(), Vector3d::Zero());
    std::size_t next = 0;
    for (auto _ : state) {
        if (next == p.x.size()) {
            if (next > 1) block = virgin;  // the elastic case's history does not change
            next = 0;
        }
        for (Vector3d& fi : f) fi.setZero();
        benchmark::DoNotOptimize(block.computeForces(p.x[next++], p.v, beta, f));
        benchmark::ClobberMemory();
    }
    setCounters(state, block.elementCount());
    state.SetLabel(mode == 0 ? "plastic loading" : mode == 1 ? "plastic loading + viscous" : "elastic");
}
BENCHMARK(BM_PlasticHex8Forces)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

}  // namespace
