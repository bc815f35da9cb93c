// The FE kernels of one target (kernels.h): compiled once per target of the
// build, with CATAPULT_FE_TARGET naming it (avx512, avx2, sse2, neon or
// generic) and that target's instruction-set flags; the build's baseline
// target (sse2 on x86-64, neon on ARM64, generic elsewhere) also defines
// CATAPULT_FE_BASELINE and compiles the scalar references.

#include "subsystems/fe/hex8_kernel.h"
#include "subsystems/fe/membrane_kernel.h"
#include "subsystems/fe/plastic_hex8_kernel.h"

namespace catapult::fe::CATAPULT_FE_TARGET {
namespace {

// A hex8 pass on lanes T: the target's (simd::Lane), or double for the
// scalar reference.
template <class T>
void hex8PassOn(const detail::Hex8Job& job, detail::Hex8Totals& totals) {
    if (job.elastic && job.damping)
        onePointPass<true, true, T>(job, totals);
    else if (job.elastic)
        onePointPass<true, false, T>(job, totals);
    else if (job.damping)
        onePointPass<false, true, T>(job, totals);
}

void hex8Pass(const detail::Hex8Job& job, detail::Hex8Totals& totals) { hex8PassOn<simd::Lane>(job, totals); }

double membranePass(const detail::MembraneJob& job) {
    return job.f ? quadPass<true>(job) : quadPass<false>(job);
}

// The gas cavity's faces (gas_cavity.cpp states the formulas), one face at a
// time on 3-vectors of doubles.
struct V3 {
    double x, y, z;
};
inline V3 nodeAt(const double* p, int i) { return V3{p[3 * i], p[3 * i + 1], p[3 * i + 2]}; }
inline V3 operator-(const V3& a, const V3& b) { return V3{a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator+(const V3& a, const V3& b) { return V3{a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator*(double s, const V3& a) { return V3{s * a.x, s * a.y, s * a.z}; }
inline V3 cross(const V3& a, const V3& b) {
    return V3{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline void addAt(double* p, int i, const V3& a) {
    p[3 * i] += a.x;
    p[3 * i + 1] += a.y;
    p[3 * i + 2] += a.z;
}

// 6V's share: Σ p·((x₄ − x₂)×(x₁ − o) − ½·(x₂ − x₁)×(x₄ − x₁)), p = x₃ − x₁.
double gasVolume(const detail::GasFacesJob& job) {
    const V3 o{job.origin[0], job.origin[1], job.origin[2]};
    double six_v = 0.0;
    for (int f = 0; f < job.faces; ++f) {
        const int* q = job.conn + 4 * f;
        const V3 x1 = nodeAt(job.x, q[0]), x2 = nodeAt(job.x, q[1]), x4 = nodeAt(job.x, q[3]);
        const V3 p = nodeAt(job.x, q[2]) - x1;
        six_v += dot(p, cross(x4 - x2, x1 - o) - 0.5 * cross(x2 - x1, x4 - x1));
    }
    return six_v;
}

// s12·12·g_a into out: with b = x₂ − x₁, c = x₄ − x₁, p = x₃ − x₁ and
// u = b×p, v = p×c, w = b×c, 12·g = (u + v + w, 2u + v, 2u + 2v − w, u + 2v).
void gasGradients(const detail::GasFacesJob& job, double (&area2)[3]) {
    V3 sum{0.0, 0.0, 0.0};
    for (int f = 0; f < job.faces; ++f) {
        const int* q = job.conn + 4 * f;
        const V3 x1 = nodeAt(job.x, q[0]);
        const V3 b = nodeAt(job.x, q[1]) - x1, c = nodeAt(job.x, q[3]) - x1, p = nodeAt(job.x, q[2]) - x1;
        const V3 u = cross(b, p), v = cross(p, c), w = cross(b, c);
        const V3 uv = u + v;
        addAt(job.out, q[0], job.s12 * (uv + w));
        addAt(job.out, q[1], job.s12 * (uv + u));
        addAt(job.out, q[2], job.s12 * (2.0 * uv - w));
        addAt(job.out, q[3], job.s12 * (uv + v));
        sum = sum + uv;
    }
    area2[0] += sum.x;
    area2[1] += sum.y;
    area2[2] += sum.z;
}

// The node updates (kernels.h), node by node as FeTyre::substep wrote them
// with Eigen; compiled per target they take its multiply-adds.
void drift(const detail::NodeUpdateJob& job) {
    const double h = 0.5 * job.dt;
    for (int i = 0; i < job.nodes; ++i) {
        if (job.held[i]) continue;
        for (int c = 3 * i; c < 3 * i + 3; ++c) {
            job.v_half[c] = job.v[c] + h * job.a[c];
            job.x[c] += job.dt * job.v_half[c];
        }
    }
}

void kick(const detail::NodeUpdateJob& job, double& damping_power, double& v2_max) {
    const double h = 0.5 * job.dt;
    double power = 0, vmax = 0;
    for (int i = 0; i < job.nodes; ++i) {
        if (job.held[i]) continue;
        const int c = 3 * i;
        power += job.f_damp[c] * job.v_half[c] + job.f_damp[c + 1] * job.v_half[c + 1] +
                 job.f_damp[c + 2] * job.v_half[c + 2];
        double v2 = 0;
        for (int k = c; k < c + 3; ++k) {
            job.v[k] = job.v_half[k] + h * job.a[k];
            v2 += job.v[k] * job.v[k];
        }
        if (!(v2 <= vmax)) vmax = v2;  // a NaN sticks
    }
    damping_power = power;
    v2_max = vmax;
}

void plasticHex8(const detail::PlasticHex8Job& job, detail::PlasticHex8Totals& totals) {
    if (job.beta > 0.0)
        plasticHex8Pass<true>(job, totals);
    else
        plasticHex8Pass<false>(job, totals);
}

// The lane math over an array, a slice at a time (the last one padded with 1).
template <simd::Lane (*kOp)(const simd::Lane&)>
void laneMath(const double* in, double* out, int n) {
    for (int first = 0; first < n; first += simd::kWidth) {
        simd::Lane u;
        for (int l = 0; l < simd::kWidth; ++l) u[l] = first + l < n ? in[first + l] : 1.0;
        const simd::Lane r = kOp(u);
        for (int l = 0; l < simd::kWidth && first + l < n; ++l) out[first + l] = r[l];
    }
}

#define CATAPULT_FE_STRINGIFY_(x) #x
#define CATAPULT_FE_STRINGIFY(x) CATAPULT_FE_STRINGIFY_(x)

const detail::KernelTable kTable{CATAPULT_FE_STRINGIFY(CATAPULT_FE_TARGET), simd::kWidth, &hex8Pass, &membranePass,
                                 &gasVolume, &gasGradients, &drift, &kick, &plasticHex8,
                                 &laneMath<simd::logOf>, &laneMath<simd::expOf>};

}  // namespace

const detail::KernelTable& kernelTable() { return kTable; }

}  // namespace catapult::fe::CATAPULT_FE_TARGET

#if defined(CATAPULT_FE_BASELINE)
namespace catapult::fe::detail {

void hex8Reference(const Hex8Job& job, Hex8Totals& totals) {
    CATAPULT_FE_TARGET::hex8PassOn<double>(job, totals);
}

double membraneReference(const MembraneJob& job) {
    using namespace CATAPULT_FE_TARGET;
    return job.f ? quadPassScalar<true>(job) : quadPassScalar<false>(job);
}

}  // namespace catapult::fe::detail
#endif
