// Google Benchmark of the rim contact (subsystems/fe/rim_contact.h) on the
// default nose tyre's mesh (generateTyreMesh(TyreGeometry{})): every inner
// and outer surface node but the beads' as a slave, against a rim with
// 20 mm flanges, with the tyre's surfaces as generated (no node in contact:
// the common case, a distance test per node) and with every node moved
// 3 mm towards the axle (the lower sidewalls and beads' neighbours in
// contact). The counter `time/node` is the wall time per slave per step.
#include "subsystems/fe/fe_tyre.h"
#include "subsystems/fe/rim_contact.h"
#include "subsystems/fe/tyre_mesh.h"

#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace {

using catapult::fe::RimContact;
using catapult::fe::RimContour;
using catapult::fe::TyreGeometry;
using catapult::fe::TyreMesh;
using Eigen::Vector3d;

void BM_RimContactStep(benchmark::State& state) {
    const TyreGeometry g{};
    const TyreMesh mesh = catapult::fe::generateTyreMesh(g);
    RimContour rim;
    rim.rim_radius = g.rim_radius;
    rim.flange_spacing = catapult::fe::rimWidth(g);
    rim.flange_height = 0.020;
    rim.flange_thickness = 0.010;
    std::vector<Vector3d> x = mesh.nodes, v(x.size(), Vector3d::Zero()), f(x.size(), Vector3d::Zero());
    if (state.range(0) == 1)
        for (Vector3d& p : x) {
            const double rho = std::hypot(p.x(), p.y());
            p.head<2>() *= (rho - 0.003) / rho;
        }
    const std::vector<double> m(x.size(), 2e-3);
    RimContact contact = catapult::fe::tyreRimContact(mesh, rim);
    const std::size_t slaves = contact.slaveNodes().size();
    int in_contact = 0;
    for (auto _ : state) {
        in_contact = contact.step(1e-7, x, v, m, {}, f).nodes_in_contact;
        benchmark::ClobberMemory();
    }
    state.counters["time/node"] = benchmark::Counter(static_cast<double>(slaves),
                                                     benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
    state.counters["slaves"] = static_cast<double>(slaves);
    state.counters["in_contact"] = in_contact;
    state.SetLabel(state.range(0) == 0 ? "as generated" : "moved 3 mm towards the axle");
}
BENCHMARK(BM_RimContactStep)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
