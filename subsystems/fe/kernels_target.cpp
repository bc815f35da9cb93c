// The FE kernels of one target (kernels.h): compiled once per target of the
// build, with CATAPULT_FE_TARGET naming it (avx512, avx2, sse2, neon or
// generic) and that target's instruction-set flags; the build's baseline
// target (sse2 on x86-64, neon on ARM64, generic elsewhere) also defines
// CATAPULT_FE_BASELINE and compiles the scalar references.

#include "subsystems/fe/hex8_kernel.h"
#include "subsystems/fe/membrane_kernel.h"

namespace catapult::fe::CATAPULT_FE_TARGET {
namespace {

void hex8Pass(const detail::Hex8Job& job, detail::Hex8Totals& totals) {
    using simd::Lane;
    if (job.elastic && job.damping)
        onePointPass<true, true, Lane>(job, totals);
    else if (job.elastic)
        onePointPass<true, false, Lane>(job, totals);
    else if (job.damping)
        onePointPass<false, true, Lane>(job, totals);
}

double membranePass(const detail::MembraneJob& job) {
    return job.f ? quadPass<true>(job) : quadPass<false>(job);
}

#define CATAPULT_FE_STRINGIFY_(x) #x
#define CATAPULT_FE_STRINGIFY(x) CATAPULT_FE_STRINGIFY_(x)

const detail::KernelTable kTable{CATAPULT_FE_STRINGIFY(CATAPULT_FE_TARGET), simd::kWidth, &hex8Pass, &membranePass};

}  // namespace

const detail::KernelTable& kernelTable() { return kTable; }

}  // namespace catapult::fe::CATAPULT_FE_TARGET

#if defined(CATAPULT_FE_BASELINE)
namespace catapult::fe::detail {

void hex8Reference(const Hex8Job& job, Hex8Totals& totals) {
    using namespace CATAPULT_FE_TARGET;
    if (job.elastic && job.damping)
        onePointPass<true, true, double>(job, totals);
    else if (job.elastic)
        onePointPass<true, false, double>(job, totals);
    else if (job.damping)
        onePointPass<false, true, double>(job, totals);
}

double membraneReference(const MembraneJob& job) {
    using namespace CATAPULT_FE_TARGET;
    return job.f ? quadPassScalar<true>(job) : quadPassScalar<false>(job);
}

}  // namespace catapult::fe::detail
#endif
