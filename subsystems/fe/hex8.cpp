#include "subsystems/fe/hex8.h"

#include "subsystems/fe/hex8_shape.h"
#include "subsystems/fe/simd.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace catapult::fe {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

using namespace brick;  // the trilinear brick (hex8_shape.h)

void scatterAdd(const std::array<int, 8>& c, const NodeArray& fe, std::vector<Vector3d>& f) {
    for (int a = 0; a < 8; ++a) f[c[a]] += fe[a];
}


double minCornerDetF(const NodeArray& xe, const std::array<double, 8>& inv_det0) {
    double m = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 8; ++a) m = std::min(m, cornerTriple(xe, a) * inv_det0[a]);
    return m;
}

double volumeOf(const NodeArray& xe) {
    const NaturalTables& t = naturalTables();
    double v = 0.0;
    for (int g = 0; g < 8; ++g) v += gradientOf(xe, t.grad_gp[g]).determinant();
    return v;
}

// Kinematics of an element at its 8 Gauss points (F-bar scheme).
struct GaussKinematics {
    std::array<Matrix3d, 8> F;
    std::array<Matrix3d, 8> cof;
    std::array<double, 8> J;
    double v = 0.0;  // current volume Σ w_g·J_g
};

void gaussKinematics(const NodeArray& xe, const std::array<std::array<Vector3d, 8>, 8>& grad,
                     const std::array<double, 8>& w, GaussKinematics& k) {
    k.v = 0.0;
    for (int g = 0; g < 8; ++g) {
        k.F[g] = gradientOf(xe, grad[g]);
        k.cof[g] = cofactor(k.F[g]);
        k.J[g] = k.F[g].col(0).dot(k.cof[g].col(0));
        k.v += w[g] * k.J[g];
    }
}

// F-bar nodal forces, fₐ = Σ_g M_g·∇₀Nₐ(g), for the stresses P̄_g conjugate to
// F̄_g = α_g·F_g (the header's formula; virtual work Σ_g w_g P̄_g : δF̄_g).
void fbarForces(const GaussKinematics& k, const std::array<Matrix3d, 8>& Pbar,
                const std::array<double, 8>& alpha,
                const std::array<std::array<Vector3d, 8>, 8>& grad,
                const std::array<double, 8>& w, NodeArray& fe) {
    std::array<Matrix3d, 8> M;
    double p_sum = 0.0;
    for (int g = 0; g < 8; ++g) {
        const double p = alpha[g] * (Pbar[g].cwiseProduct(k.F[g])).sum() / 3.0;
        M[g] = (w[g] * alpha[g]) * Pbar[g] - (w[g] * p / k.J[g]) * k.cof[g];
        p_sum += w[g] * p;
    }
    const double mean_pressure_per_volume = p_sum / k.v;
    for (int g = 0; g < 8; ++g) M[g] += (mean_pressure_per_volume * w[g]) * k.cof[g];
    for (int a = 0; a < 8; ++a) {
        Vector3d f = Vector3d::Zero();
        for (int g = 0; g < 8; ++g) f.noalias() += M[g] * grad[g][a];
        fe[a] = f;
    }
}

// Material constants of the hourglass energy (from the small-strain moduli).
struct HourglassModuli {
    double E;             // Young's modulus, Pa
    double G;             // shear modulus, Pa
    double nu;            // Poisson's ratio
    double plane_stress;  // E/(1 − ν²), Pa
};

HourglassModuli hourglassModuli(const MooneyRivlin& material) {
    const double E = material.youngsModulus();
    const double nu = material.params().nu;
    return HourglassModuli{E, material.shearModulus(), nu, E / (1.0 - nu * nu)};
}

// The small helpers of the one-point kernels must be inlined: called, they
// spill their arrays and the kernels lose about a third of their speed.
#if defined(__GNUC__)
#define HEX8_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define HEX8_ALWAYS_INLINE inline
#endif

// Layout of the one-point kernels. The element arithmetic is written once, on
// a lane type T: double for one element, or Pack (detail::Hex8Pack, kLanes = 8
// doubles, one AVX-512 register) for a group of 8 consecutive elements in
// lockstep, element 8b + l of group b in lane l; + − * / and comparisons act
// lane-wise and a double operand is broadcast to all lanes. The reference data
// is a structure of packs per group (Hex8Block::one_point_), the last group's
// lanes past the end of the block repeating the last element; those lanes are
// computed and left out of the energy, the smallest det F and the forces. A
// group gathers the positions (and velocities) of its elements' nodes into
// packs, xs[i][a] = component i of local node a in every lane, and adds its
// forces to the nodes lane after lane, so that elements sharing a node add in
// element order, as in the scalar instantiation (T = double, element by
// element: detail::hex8OnePointScalarForces, the tests' reference).
// Measured (bench_fe: 4000 distorted, deformed elements; ns per element for
// internal forces, damping, both in one pass; medians of 5 repetitions, runs
// alternating with the scalar kernels on per-element arrays, which gave 114,
// 136, 226 with -O2 and 145, 173, 266 with -O2 -march=native): 28.5, 30, 50
// with -O2 -march=native (-O3 the same). Alternatives, in alternating runs:
// the packs built and taken apart value by value instead of the transposing
// gather and the interleaved scatter (simd.h), 29.5, 32, 59.5; that and 4 lanes
// (AVX2 width), 33.5, 37, 66.
using Pack = detail::Hex8Pack;
constexpr int kLanes = detail::kHex8Lanes;
using OnePointPack = detail::Hex8OnePointData<Pack>;
using OnePointScalar = detail::Hex8OnePointData<double>;
static_assert(std::is_same_v<Pack, simd::Pack> && kLanes == simd::kLanes);
// The lane helpers and the gather and scatter of node vectors (simd.h).
using simd::gatherComponents;
using simd::LaneCount;
using simd::laneOf;
using simd::LaneNodes;
using simd::scatterComponents;

// Lane-wise std::min(a, b): a unless b < a.
HEX8_ALWAYS_INLINE double minOf(double a, double b) { return b < a ? b : a; }
HEX8_ALWAYS_INLINE Pack minOf(const Pack& a, const Pack& b) { return b < a ? b : a; }

// Hourglass energy of one element and its gradient, from the mode amplitudes
// Q̃_α (reference, in the element's axes, Qt[i][α] its component i; α = 0, 1,
// 2 the modes ξ₀ξ₁, ξ₁ξ₂, ξ₂ξ₀, α = 3 the mode ξ₀ξ₁ξ₂), the inverse half lengths r and the element's
// coefficients (V₀/6)·E/(1 − ν²), (V₀/6)·G, (V₀/18)·E. The header states the
// strain groups; grad receives ∂U/∂Q̃_α. Quadratic in Q̃, so grad is also K̃·Q̃
// (used with rates for the damping).
template <class T>
HEX8_ALWAYS_INLINE T hourglassEnergy(const T (&Qt)[3][4], const T (&r)[3], double nu, const T& c_normal,
                                     const T& c_shear, const T& c_twist, T (&grad)[3][4]) {
    T U{};
    T shear[3];  // 2·c_shear·γ of the shear varying along ξ_t
    #pragma GCC unroll 8
    for (int t = 0; t < 3; ++t) {
        const int tp = (t + 1) % 3;
        const int tm = (t + 2) % 3;
        // Normal strains varying along ξ_t, coupled by ν in plane stress across t.
        const T e1 = Qt[tp][t] * r[tp];
        const T e2 = Qt[tm][tm] * r[tm];
        U += c_normal * (e1 * e1 + 2.0 * nu * e1 * e2 + e2 * e2);
        grad[tp][t] = 2.0 * c_normal * (e1 + nu * e2) * r[tp];
        grad[tm][tm] = 2.0 * c_normal * (e2 + nu * e1) * r[tm];
        // Shear γ between the two other axes, varying along ξ_t (torsion, warping).
        const T g = Qt[tp][tm] * r[tm] + Qt[tm][t] * r[tp];
        U += c_shear * g * g;
        shear[t] = 2.0 * c_shear * g;
        // Mode ξ₀ξ₁ξ₂: normal strain along t varying as the product of the others.
        const T e3 = Qt[t][3] * r[t];
        U += c_twist * e3 * e3;
        grad[t][3] = 2.0 * c_twist * e3 * r[t];
    }
    // Each shear strain holds two mode components: ∂γ_t/∂Q̃[tp][tm] = r[tm] and,
    // from t' = tm (whose [t'+2][t'] is [tp][tm]), ∂γ_tm/∂Q̃[tp][tm] = r[t].
    #pragma GCC unroll 8
    for (int t = 0; t < 3; ++t) {
        const int tp = (t + 1) % 3;
        const int tm = (t + 2) % 3;
        grad[tp][tm] = shear[t] * r[tm] + shear[tm] * r[t];
    }
    return U;
}

// Σₐ u[a]·v[a] over the 8 nodes.
template <class T>
HEX8_ALWAYS_INLINE T dot8(const T (&u)[8], const T (&v)[8]) {
    T s = u[0] * v[0];
    #pragma GCC unroll 8
    for (int a = 1; a < 8; ++a) s += u[a] * v[a];
    return s;
}

// F = Σₐ xₐ ⊗ Bₐ.
template <class T>
HEX8_ALWAYS_INLINE void meanGradient(const T (&xs)[3][8], const T (&B)[3][8], T (&F)[3][3]) {
    #pragma GCC unroll 8
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 8
        for (int j = 0; j < 3; ++j) F[i][j] = dot8(xs[i], B[j]);
}

// Mode vectors are stored by component, u[i][α] (α the mode).

// ⅛Σₐ h_αa·xₐ for the four hourglass signs, by sums and differences along the
// element's directions (18 additions per component instead of 28).
template <class T>
HEX8_ALWAYS_INLINE void hourglassSums(const T (&xs)[3][8], T (&hx)[3][4]) {
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i) {
        const T(&y)[8] = xs[i];
        // Differences and sums along ξ of the pairs (0,1), (3,2), (4,5), (7,6).
        const T d0 = y[1] - y[0], d1 = y[2] - y[3], d2 = y[5] - y[4], d3 = y[6] - y[7];
        const T s0 = y[1] + y[0], s1 = y[2] + y[3], s2 = y[5] + y[4], s3 = y[6] + y[7];
        const T d_eta_lo = d1 - d0, d_eta_hi = d3 - d2;
        hx[i][0] = 0.125 * (d_eta_lo + d_eta_hi);    // ξη
        hx[i][1] = 0.125 * ((s3 - s2) - (s1 - s0));  // ηζ
        hx[i][2] = 0.125 * ((d2 + d3) - (d0 + d1));  // ζξ
        hx[i][3] = 0.125 * (d_eta_hi - d_eta_lo);    // ξηζ
    }
}

// out_α = A·u_α.
template <class T>
HEX8_ALWAYS_INLINE void multiply(const T (&A)[3][3], const T (&u)[3][4], T (&out)[3][4]) {
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 4
        for (int alpha = 0; alpha < 4; ++alpha)
            out[i][alpha] = A[i][0] * u[0][alpha] + A[i][1] * u[1][alpha] + A[i][2] * u[2][alpha];
}

// out_α = Aᵀ·u_α.
template <class T>
HEX8_ALWAYS_INLINE void multiplyTransposed(const T (&A)[3][3], const T (&u)[3][4], T (&out)[3][4]) {
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 4
        for (int alpha = 0; alpha < 4; ++alpha)
            out[i][alpha] = A[0][i] * u[0][alpha] + A[1][i] * u[1][alpha] + A[2][i] * u[2][alpha];
}

// A = Rᵀ·F⁻¹.
template <class T>
HEX8_ALWAYS_INLINE void frameTimesInverse(const T (&R)[3][3], const T (&F_inv)[3][3], T (&A)[3][3]) {
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 3
        for (int j = 0; j < 3; ++j) A[i][j] = R[0][i] * F_inv[0][j] + R[1][i] * F_inv[1][j] + R[2][i] * F_inv[2][j];
}

// M −= Σ_α w_α ⊗ z_α.
template <class T>
HEX8_ALWAYS_INLINE void subtractOuterProducts(const T (&w)[3][4], const T (&z)[3][4], T (&M)[3][3]) {
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 3
        for (int j = 0; j < 3; ++j)
            M[i][j] = M[i][j] - w[i][0] * z[j][0] - w[i][1] * z[j][1] - w[i][2] * z[j][2] - w[i][3] * z[j][3];
}

// cof F (columns f₁×f₂, f₂×f₀, f₀×f₁ of the columns fᵢ of F), det F, F⁻¹ = cofᵀ/det F.
template <class T>
HEX8_ALWAYS_INLINE T inverseOf(const T (&F)[3][3], T (&F_inv)[3][3]) {
    T cof[3][3];
    #pragma GCC unroll 8
    for (int j = 0; j < 3; ++j) {
        const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
        cof[0][j] = F[1][j1] * F[2][j2] - F[2][j1] * F[1][j2];
        cof[1][j] = F[2][j1] * F[0][j2] - F[0][j1] * F[2][j2];
        cof[2][j] = F[0][j1] * F[1][j2] - F[1][j1] * F[0][j2];
    }
    const T J = F[0][0] * cof[0][0] + F[1][0] * cof[1][0] + F[2][0] * cof[2][0];
    const T inv_J = 1.0 / J;
    #pragma GCC unroll 8
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 8
        for (int j = 0; j < 3; ++j) F_inv[i][j] = cof[j][i] * inv_J;
    return J;
}

// The pair of nodes of the edge through node a along ξ, η and ζ: edges are
// numbered by the pairs (0,1), (3,2), (4,5), (7,6) along ξ, (0,3), (1,2),
// (4,7), (5,6) along η and (0,4), (1,5), (2,6), (3,7) along ζ, each edge
// vector pointing from the node at −1 to the node at +1.
constexpr int kEdgeXi[8] = {0, 0, 1, 1, 2, 2, 3, 3};
constexpr int kEdgeEta[8] = {0, 1, 1, 0, 2, 3, 3, 2};

// Smallest det F over the corners: the triple product of the three edges
// leaving each corner times its signed reference inverse (the edges leave a
// corner as ±the edge vectors, a sign folded into signed_inv_det0).
template <class T>
HEX8_ALWAYS_INLINE T minCornerDetF(const T (&xs)[3][8], const T (&signed_inv_det0)[8]) {
    T ex[4][3], ey[4][3], ez[4][3];
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i) {
        const T(&y)[8] = xs[i];
        ex[0][i] = y[1] - y[0];
        ex[1][i] = y[2] - y[3];
        ex[2][i] = y[5] - y[4];
        ex[3][i] = y[6] - y[7];
        ey[0][i] = y[3] - y[0];
        ey[1][i] = y[2] - y[1];
        ey[2][i] = y[7] - y[4];
        ey[3][i] = y[6] - y[5];
        ez[0][i] = y[4] - y[0];
        ez[1][i] = y[5] - y[1];
        ez[2][i] = y[6] - y[2];
        ez[3][i] = y[7] - y[3];
    }
    T d[8];
    #pragma GCC unroll 8
    for (int a = 0; a < 8; ++a) {
        const T(&e0)[3] = ex[kEdgeXi[a]];
        const T(&e1)[3] = ey[kEdgeEta[a]];
        const T(&e2)[3] = ez[a % 4];
        d[a] = (e0[0] * (e1[1] * e2[2] - e1[2] * e2[1]) + e0[1] * (e1[2] * e2[0] - e1[0] * e2[2]) +
                e0[2] * (e1[0] * e2[1] - e1[1] * e2[0])) *
               signed_inv_det0[a];
    }
    T m[4];
    #pragma GCC unroll 4
    for (int k = 0; k < 4; ++k) m[k] = minOf(d[k], d[k + 4]);
    return minOf(minOf(m[0], m[2]), minOf(m[1], m[3]));
}

// Mooney–Rivlin W and S = 2∂W/∂C for symmetric C: the arithmetic of
// MooneyRivlin::energyAndStress, here so that it inlines into the kernel.
struct MooneyRivlinConstants {
    double A, B, C, D;
};

template <class T>
HEX8_ALWAYS_INLINE T mooneyRivlin(const MooneyRivlinConstants& m, const T (&C)[3][3], T (&S)[3][3]) {
    T cof[3][3];
    cof[0][0] = C[1][1] * C[2][2] - C[1][2] * C[1][2];
    cof[1][1] = C[0][0] * C[2][2] - C[0][2] * C[0][2];
    cof[2][2] = C[0][0] * C[1][1] - C[0][1] * C[0][1];
    cof[0][1] = cof[1][0] = C[0][2] * C[1][2] - C[0][1] * C[2][2];
    cof[0][2] = cof[2][0] = C[0][1] * C[1][2] - C[0][2] * C[1][1];
    cof[1][2] = cof[2][1] = C[0][1] * C[0][2] - C[0][0] * C[1][2];
    const T I1 = C[0][0] + C[1][1] + C[2][2];
    const T I2 = cof[0][0] + cof[1][1] + cof[2][2];
    const T I3 = C[0][0] * cof[0][0] + C[0][1] * cof[0][1] + C[0][2] * cof[0][2];
    const T inv_I3 = 1.0 / I3;
    const T inv_I3_sq = inv_I3 * inv_I3;
    const T vol = -4.0 * m.C * inv_I3_sq * inv_I3 + 4.0 * m.D * (I3 - 1.0);
    const double two_B = 2.0 * m.B;
    const T diag = 2.0 * m.A + 2.0 * m.B * I1;
    #pragma GCC unroll 8
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 8
        for (int j = 0; j < 3; ++j) S[i][j] = vol * cof[i][j] - two_B * C[i][j];
    S[0][0] += diag;
    S[1][1] += diag;
    S[2][2] += diag;
    const T dI3 = I3 - 1.0;
    return m.A * (I1 - 3.0) + m.B * (I2 - 3.0) + m.C * (inv_I3_sq - 1.0) + m.D * dI3 * dI3;
}

// Nodal forces fₐ = M·Bₐ + Σ_α ⅛h_αa·w_α of the one-point scheme, M already
// holding −Σ_α w_α ⊗ Z_α, the hourglass part along Bₐ (see the kernel).
// With signs sᵢ of node a, Σ_α h_αa·w_α = s₀s₁(w₀ + s₂w₃) + s₂(s₁w₁ + s₀w₂).
template <class T>
HEX8_ALWAYS_INLINE void onePointForces(const T (&M)[3][3], const T (&w)[3][4], const T (&B)[3][8],
                                       T (&fs)[3][8]) {
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i) {
        const T w0 = 0.125 * w[i][0], w1 = 0.125 * w[i][1];
        const T w2 = 0.125 * w[i][2], w3 = 0.125 * w[i][3];
        const T p_minus = w0 - w3, p_plus = w0 + w3;
        const T u = w1 + w2, v = w1 - w2;
        const T hg[8] = {p_minus + u, v - p_minus, p_minus - u, -p_minus - v,
                         p_plus - u,  -p_plus - v, p_plus + u,  v - p_plus};
        #pragma GCC unroll 8
        for (int a = 0; a < 8; ++a) fs[i][a] = hg[a] + M[i][0] * B[0][a] + M[i][1] * B[1][a] + M[i][2] * B[2][a];
    }
}

// M = V·F·S: the element's first Piola stress times its reference volume
// (the one-point rule's nodal forces are M·Bₐ plus the hourglass part).
template <class T>
HEX8_ALWAYS_INLINE void volumeTimesFS(const T& V, const T (&F)[3][3], const T (&S)[3][3], T (&M)[3][3]) {
    #pragma GCC unroll 8
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 8
        for (int j = 0; j < 3; ++j) M[i][j] = V * (F[i][0] * S[0][j] + F[i][1] * S[1][j] + F[i][2] * S[2][j]);
}

// A damping coefficient β must be ≥ 0 (NaN fails).
void checkBeta(double beta) {
    if (beta >= 0.0) return;
    std::ostringstream os;
    os << "Hex8Block: damping beta = " << beta << " s is not >= 0";
    throw std::invalid_argument(os.str());
}

// The lanes' kinematics under the one-point rule, shared by the force
// and the damping kernels: node coordinates, F at the centre and F⁻¹,
// the hourglass sums ⅛Σₐh_αa·xₐ and Z_α = F⁻¹·(those).
template <class T>
struct OnePointKinematics {
    T xs[3][8];
    T F[3][3];
    T F_inv[3][3];
    T J;
    T hx[3][4];
    T Z[3][4];
};

template <class T>
HEX8_ALWAYS_INLINE void onePointKinematics(const detail::Hex8OnePointData<T>& el, const LaneNodes<T>& c,
                                           const Vector3d* x, OnePointKinematics<T>& k) {
    gatherComponents(c, x, k.xs);
    meanGradient(k.xs, el.grad, k.F);
    k.J = inverseOf(k.F, k.F_inv);
    hourglassSums(k.xs, k.hx);
    multiply(k.F_inv, k.hx, k.Z);
}

// The lanes' internal forces (fs) and strain energies (returned, J).
template <class T>
HEX8_ALWAYS_INLINE T onePointInternal(const detail::Hex8OnePointData<T>& el, const OnePointKinematics<T>& k,
                                      const MooneyRivlinConstants& mr, double nu, T (&fs)[3][8]) {
    const T(&F)[3][3] = k.F;
    const T& V = el.vol;
    T C[3][3];
    #pragma GCC unroll 8
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 8
        for (int j = i; j < 3; ++j)
            C[i][j] = C[j][i] = F[0][i] * F[0][j] + F[1][i] * F[1][j] + F[2][i] * F[2][j];
    T S[3][3];
    T U = V * mooneyRivlin(mr, C, S);
    T M[3][3];
    volumeTimesFS(V, F, S, M);

    // Hourglass: Q = F⁻¹q, Q̃ = RᵀQ, w = F⁻ᵀ·R·∂U_hg/∂Q̃. With
    // q_α = ⅛Σₐh_αa·xₐ − F·h_α (h_α = ⅛Σ_b h_αb·X_b), Z_α = F⁻¹·⅛Σₐh_αa·xₐ
    // = Q_α + h_α, so Q̃_α = RᵀZ_α − Rᵀh_α (el.h_ref), and the force
    // Σ_α(γ_αa·w_α − (w_α⊗Q_α)·Bₐ) is Σ_α(⅛h_αa·w_α − (w_α⊗Z_α)·Bₐ).
    T Qt[3][4];
    multiplyTransposed(el.frame, k.Z, Qt);
    #pragma GCC unroll 4
    for (int alpha = 0; alpha < 4; ++alpha)
        #pragma GCC unroll 3
        for (int i = 0; i < 3; ++i) Qt[i][alpha] -= el.h_ref[i][alpha];
    T dU[3][4];
    U += hourglassEnergy(Qt, el.inv_half, nu, el.c_normal, el.c_shear, el.c_twist, dU);
    T R_dU[3][4];
    multiply(el.frame, dU, R_dU);
    T w[3][4];
    multiplyTransposed(k.F_inv, R_dU, w);
    subtractOuterProducts(w, k.Z, M);
    onePointForces(M, w, el.grad, fs);
    return U;
}

// The lanes' damping forces (fs) at node velocities vs: the viscous
// stress S_d = β(λ·tr(Ė)·1 + 2G·Ė), Ė = sym(FᵀḞ), and the hourglass
// stiffness on the mode rates.
template <class T>
HEX8_ALWAYS_INLINE void onePointDamping(const detail::Hex8OnePointData<T>& el, const OnePointKinematics<T>& k,
                                        const T (&vs)[3][8], double two_G_beta, double lambda_beta, double beta,
                                        double nu, T (&fs)[3][8]) {
    const T(&F)[3][3] = k.F;
    T F_dot[3][3];
    meanGradient(vs, el.grad, F_dot);
    T E_dot[3][3];
    #pragma GCC unroll 8
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 8
        for (int j = i; j < 3; ++j) {
            const T FtFdot_ij = F[0][i] * F_dot[0][j] + F[1][i] * F_dot[1][j] + F[2][i] * F_dot[2][j];
            const T FtFdot_ji = F[0][j] * F_dot[0][i] + F[1][j] * F_dot[1][i] + F[2][j] * F_dot[2][i];
            E_dot[i][j] = E_dot[j][i] = 0.5 * (FtFdot_ij + FtFdot_ji);
        }
    T Sd[3][3];
    #pragma GCC unroll 8
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 8
        for (int j = 0; j < 3; ++j) Sd[i][j] = two_G_beta * E_dot[i][j];
    const T vol = lambda_beta * (E_dot[0][0] + E_dot[1][1] + E_dot[2][2]);
    Sd[0][0] += vol;
    Sd[1][1] += vol;
    Sd[2][2] += vol;
    T M[3][3];
    volumeTimesFS(el.vol, F, Sd, M);

    // As in the internal forces, Z_α = F⁻¹·⅛Σₐh_αa·xₐ = Q_α + h_α,
    // so q̇_α − Ḟ·Q_α = ⅛Σₐh_αa·vₐ − Ḟ·Z_α.
    T hv[3][4];
    hourglassSums(vs, hv);
    T FdotZ[3][4];
    multiply(F_dot, k.Z, FdotZ);
    #pragma GCC unroll 4
    for (int alpha = 0; alpha < 4; ++alpha)
        #pragma GCC unroll 3
        for (int i = 0; i < 3; ++i) hv[i][alpha] -= FdotZ[i][alpha];
    // Q̇ = F⁻¹(q̇ − Ḟ·Q): zero for rigid rotation; Q̃̇ = A·(q̇ − Ḟ·Q), A = Rᵀ·F⁻¹.
    T A[3][3];
    frameTimesInverse(el.frame, k.F_inv, A);
    T Qt_dot[3][4];
    multiply(A, hv, Qt_dot);
    // β·K̃·Q̃̇: the hourglass gradient with the coefficients times β.
    T KQ_dot[3][4];
    hourglassEnergy(Qt_dot, el.inv_half, nu, beta * el.c_normal, beta * el.c_shear, beta * el.c_twist, KQ_dot);
    T w[3][4];
    multiplyTransposed(A, KQ_dot, w);
    subtractOuterProducts(w, k.Z, M);
    onePointForces(M, w, el.grad, fs);
}

// What a one-point pass needs besides the element data: the material
// constants and the damping coefficients.
struct OnePointConstants {
    MooneyRivlinConstants mr;
    double nu;
    double beta;
    double two_G_beta;   // 2G·β
    double lambda_beta;  // λ·β
};

// One group of LaneCount<T> elements from element `first` on, the first
// `lanes` of them real: elastic forces into f_int (with the energy and the
// smallest det F into result) if kElastic, damping forces into f_damp if
// kDamping.
template <bool kElastic, bool kDamping, class T>
HEX8_ALWAYS_INLINE void onePointGroup(const detail::Hex8OnePointData<T>& el, const LaneNodes<T>& c, int lanes,
                                      int first, const OnePointConstants& m, const Vector3d* x, const Vector3d* v,
                                      Vector3d* f_int, Vector3d* f_damp, Hex8ForceResult& result) {
    OnePointKinematics<T> k;
    onePointKinematics(el, c, x, k);
    T fs[3][8];
    if constexpr (kElastic) {
        const T min_det = minOf(k.J, minCornerDetF(k.xs, el.inv_det0));
        const T U = onePointInternal(el, k, m.mr, m.nu, fs);
        for (int l = 0; l < lanes; ++l) {
            if (laneOf(min_det, l) < result.min_det_F) {
                result.min_det_F = laneOf(min_det, l);
                result.min_det_F_element = first + l;
            }
            result.strain_energy += laneOf(U, l);
        }
        scatterComponents(c, lanes, fs, f_int);
    }
    if constexpr (kDamping) {
        T vs[3][8];
        gatherComponents(c, v, vs);
        onePointDamping(el, k, vs, m.two_G_beta, m.lambda_beta, m.beta, m.nu, fs);
        scatterComponents(c, lanes, fs, f_damp);
    }
}

// A one-point pass over a block in groups of kLanes elements (the last group
// padded with the last element, computed and dropped).
template <bool kElastic, bool kDamping>
void onePointPass(const std::vector<std::array<int, 8>>& conn, const std::vector<OnePointPack>& data,
                  const OnePointConstants& m, const Vector3d* x, const Vector3d* v, Vector3d* f_int,
                  Vector3d* f_damp, Hex8ForceResult& result) {
    const int n = static_cast<int>(conn.size());
    const int groups = static_cast<int>(data.size());
    for (int b = 0; b < groups; ++b) {
        const int first = b * kLanes;
        const int lanes = std::min(kLanes, n - first);
        const int* c[kLanes];
        #pragma GCC unroll 8
        for (int l = 0; l < kLanes; ++l) c[l] = conn[std::min(first + l, n - 1)].data();
        onePointGroup<kElastic, kDamping>(data[b], c, lanes, first, m, x, v, f_int, f_damp, result);
    }
}

OnePointConstants onePointConstants(const MooneyRivlin& material, double beta) {
    const MooneyRivlinParams& mp = material.params();
    return OnePointConstants{MooneyRivlinConstants{mp.A, mp.B, material.coefficientC(), material.coefficientD()},
                             mp.nu, beta, 2.0 * material.shearModulus() * beta, material.lameLambda() * beta};
}

// Calls op(packed, scalar) for every number of the element data.
template <class P, class S, class Op>
void forEachNumber(P& packed, S& scalar, Op op) {
    for (int i = 0; i < 3; ++i)
        for (int a = 0; a < 8; ++a) op(packed.grad[i][a], scalar.grad[i][a]);
    for (int i = 0; i < 3; ++i)
        for (int alpha = 0; alpha < 4; ++alpha) op(packed.h_ref[i][alpha], scalar.h_ref[i][alpha]);
    for (int a = 0; a < 8; ++a) op(packed.inv_det0[a], scalar.inv_det0[a]);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) op(packed.frame[i][j], scalar.frame[i][j]);
    for (int i = 0; i < 3; ++i) op(packed.inv_half[i], scalar.inv_half[i]);
    op(packed.vol, scalar.vol);
    op(packed.c_normal, scalar.c_normal);
    op(packed.c_shear, scalar.c_shear);
    op(packed.c_twist, scalar.c_twist);
}

std::string elementPrefix(int e) {
    std::ostringstream os;
    os << "Hex8Block: element " << e;
    return os.str();
}

}  // namespace

Hex8Block::Hex8Block(std::vector<std::array<int, 8>> connectivity,
                     const std::vector<Vector3d>& X, const MooneyRivlin& material,
                     Hex8Integration integration)
    : conn_(std::move(connectivity)),
      material_(material),
      integration_(integration),
      node_count_(static_cast<int>(X.size())) {
    const std::size_t n = conn_.size();
    vol0_.resize(n);
    node_volume_.resize(n);
    inv_corner_det0_.resize(n);
    grad_mean_.resize(n);
    const bool one_point = integration_ == Hex8Integration::OnePointHourglass;
    if (one_point) {
        one_point_.resize((n + kLanes - 1) / kLanes);
    } else {
        grad_gp_.resize(n);
        weight_gp_.resize(n);
    }
    const NaturalTables& t = naturalTables();
    const HourglassModuli moduli = hourglassModuli(material_);

    for (std::size_t ei = 0; ei < n; ++ei) {
        const int e = static_cast<int>(ei);
        const std::array<int, 8>& c = conn_[ei];
        for (int a = 0; a < 8; ++a) {
            if (c[a] < 0 || c[a] >= node_count_) {
                std::ostringstream os;
                os << elementPrefix(e) << ": local node " << a << " is node index " << c[a]
                   << ", outside the " << node_count_ << " reference nodes";
                throw std::invalid_argument(os.str());
            }
        }
        NodeArray Xe;
        gather(c, X, Xe);

        double longest = 0.0;
        for (const auto& edge : kEdges)
            longest = std::max(longest, (Xe[edge[1]] - Xe[edge[0]]).norm());
        const double half = 0.5 * longest;
        const double min_det = kMinScaledJacobian * half * half * half;
        auto check = [&](double det, const char* where, int which) {
            if (det > min_det && longest > 0.0 && std::isfinite(det)) return;
            std::ostringstream os;
            os << elementPrefix(e) << " is inverted or degenerate: det(dX/dxi) = " << det
               << " m^3 at " << where << ' ' << which << " (global node " << c[which]
               << "), must be > " << kMinScaledJacobian << "*(l/2)^3 = " << min_det
               << " m^3 with l = " << longest
               << " m its longest edge; node order: 0-3 at zeta = -1 counter-clockwise about +zeta, 4-7 above them";
            throw std::invalid_argument(os.str());
        };
        for (int a = 0; a < 8; ++a) check(gradientOf(Xe, t.grad_corner[a]).determinant(), "corner", a);

        std::array<Matrix3d, 8> J0_gp;
        double vol = 0.0;
        for (int g = 0; g < 8; ++g) {
            J0_gp[g] = gradientOf(Xe, t.grad_gp[g]);
            const double det = J0_gp[g].determinant();
            check(det, "the Gauss point next to corner", g);
            vol += det;
        }
        vol0_[ei] = vol;

        std::array<Vector3d, 8> B;
        B.fill(Vector3d::Zero());
        for (int g = 0; g < 8; ++g) {
            const double w = J0_gp[g].determinant();  // Gauss weight 1 times det(∂X/∂ξ)
            const Matrix3d inv_t = J0_gp[g].inverse().transpose();
            for (int a = 0; a < 8; ++a) {
                const Vector3d grad = inv_t * t.grad_gp[g][a];
                B[a] += (w / vol) * grad;
                if (!one_point) grad_gp_[ei][g][a] = grad;
            }
            if (!one_point) weight_gp_[ei][g] = w;
        }
        for (int a = 0; a < 8; ++a) {
            double s = 0.0;
            for (int g = 0; g < 8; ++g) s += t.shape_gp[g][a] * J0_gp[g].determinant();
            node_volume_[ei][a] = s;
            inv_corner_det0_[ei][a] = 1.0 / cornerTriple(Xe, a);
        }
        grad_mean_[ei] = B;

        if (!one_point) continue;
        OnePointScalar el;
        for (int a = 0; a < 8; ++a) {
            for (int i = 0; i < 3; ++i) el.grad[i][a] = B[a][i];
            // The edges leave corner a as −sᵢ·(edge vector): sign −s₀s₁s₂.
            el.inv_det0[a] = -(kSign[a][0] * kSign[a][1] * kSign[a][2]) * inv_corner_det0_[ei][a];
        }
        // Flanagan–Belytschko hourglass vectors γ_αa = ⅛[h_αa − (Σ_b h_αb·X_b)·Bₐ],
        // kept as ⅛Σ_b h_αb·X_b: the kernels apply the constant signs h_αa.
        double h_ref[4][3];
        for (int alpha = 0; alpha < 4; ++alpha) {
            std::array<double, 8> h;
            for (int a = 0; a < 8; ++a) {
                const int s0 = kSign[a][0], s1 = kSign[a][1], s2 = kSign[a][2];
                h[a] = alpha == 0 ? s0 * s1 : alpha == 1 ? s1 * s2 : alpha == 2 ? s2 * s0 : s0 * s1 * s2;
            }
            Vector3d hX = Vector3d::Zero();
            for (int a = 0; a < 8; ++a) hX += h[a] * Xe[a];
            for (int i = 0; i < 3; ++i) h_ref[alpha][i] = 0.125 * hX[i];
        }
        // Element axes and half lengths for the hourglass energy: the rotation
        // closest to the centre's ∂X/∂ξ with unit columns (polar decomposition),
        // and the lengths of those columns.
        const Matrix3d J0 = gradientOf(Xe, t.grad_centre);
        const Vector3d half_lengths = J0.colwise().norm().transpose();
        const Matrix3d directions = J0 * half_lengths.cwiseInverse().asDiagonal();
        const Eigen::JacobiSVD<Matrix3d> svd(directions, Eigen::ComputeFullU | Eigen::ComputeFullV);
        const Matrix3d R = svd.matrixU() * svd.matrixV().transpose();
        const Vector3d r = half_lengths.cwiseInverse();
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) el.frame[i][j] = R(i, j);
            el.inv_half[i] = r[i];
        }
        for (int alpha = 0; alpha < 4; ++alpha)
            for (int i = 0; i < 3; ++i)
                el.h_ref[i][alpha] = R(0, i) * h_ref[alpha][0] + R(1, i) * h_ref[alpha][1] + R(2, i) * h_ref[alpha][2];
        el.vol = vol;
        el.c_normal = vol / 6.0 * moduli.plane_stress;
        el.c_shear = vol / 6.0 * moduli.G;
        el.c_twist = vol / 18.0 * moduli.E;
        // Into lane ei mod kLanes of its group; the last element also fills
        // the lanes past the end of the block.
        const int last_lane = ei + 1 == n ? kLanes : static_cast<int>(ei % kLanes) + 1;
        for (int l = static_cast<int>(ei % kLanes); l < last_lane; ++l)
            forEachNumber(one_point_[ei / kLanes], el, [l](Pack& packed, double scalar) { packed[l] = scalar; });
    }
}

void Hex8Block::checkSize(std::size_t size, const char* what) const {
    if (size == static_cast<std::size_t>(node_count_)) return;
    std::ostringstream os;
    os << "Hex8Block: " << what << " has " << size << " entries, the block's node array has "
       << node_count_;
    throw std::invalid_argument(os.str());
}

Hex8ForceResult Hex8Block::accumulateInternalForces(const std::vector<Vector3d>& x,
                                                    std::vector<Vector3d>& f_int) const {
    checkSize(x.size(), "x");
    checkSize(f_int.size(), "f_int");
    Hex8ForceResult result;
    const int n = elementCount();
    NodeArray xe;
    NodeArray fe;

    if (integration_ == Hex8Integration::OnePointHourglass) {
        onePointPass<true, false>(conn_, one_point_, onePointConstants(material_, 0.0), x.data(), nullptr,
                                  f_int.data(), nullptr, result);
        return result;
    }

    GaussKinematics k;
    std::array<Matrix3d, 8> Pbar;
    std::array<double, 8> alpha;
    for (int e = 0; e < n; ++e) {
        gather(conn_[e], x, xe);
        const std::array<double, 8>& w = weight_gp_[e];
        gaussKinematics(xe, grad_gp_[e], w, k);
        double min_det = minCornerDetF(xe, inv_corner_det0_[e]);
        for (int g = 0; g < 8; ++g) min_det = std::min(min_det, k.J[g]);
        if (min_det < result.min_det_F) {
            result.min_det_F = min_det;
            result.min_det_F_element = e;
        }
        const double theta = k.v / vol0_[e];
        double U = 0.0;
        for (int g = 0; g < 8; ++g) {
            alpha[g] = std::cbrt(theta / k.J[g]);
            const Matrix3d Fbar = alpha[g] * k.F[g];
            const Matrix3d Cbar = Fbar.transpose() * Fbar;
            Matrix3d S;
            U += w[g] * material_.energyAndStress(Cbar, S);
            Pbar[g].noalias() = Fbar * S;
        }
        fbarForces(k, Pbar, alpha, grad_gp_[e], w, fe);
        scatterAdd(conn_[e], fe, f_int);
        result.strain_energy += U;
    }
    return result;
}

Hex8ForceResult Hex8Block::accumulateForces(const std::vector<Vector3d>& x, const std::vector<Vector3d>& v,
                                            double beta, std::vector<Vector3d>& f_int,
                                            std::vector<Vector3d>& f_damp) const {
    checkBeta(beta);
    if (integration_ != Hex8Integration::OnePointHourglass || beta == 0.0) {
        const Hex8ForceResult r = accumulateInternalForces(x, f_int);
        accumulateDampingForces(x, v, beta, f_damp);
        return r;
    }
    checkSize(x.size(), "x");
    checkSize(v.size(), "v");
    checkSize(f_int.size(), "f_int");
    checkSize(f_damp.size(), "f_damp");
    Hex8ForceResult result;
    onePointPass<true, true>(conn_, one_point_, onePointConstants(material_, beta), x.data(), v.data(), f_int.data(),
                             f_damp.data(), result);
    return result;
}

void Hex8Block::accumulateDampingForces(const std::vector<Vector3d>& x,
                                        const std::vector<Vector3d>& v, double beta,
                                        std::vector<Vector3d>& f_damp) const {
    checkSize(x.size(), "x");
    checkSize(v.size(), "v");
    checkSize(f_damp.size(), "f_damp");
    checkBeta(beta);
    if (beta == 0.0) return;
    const double lambda = material_.lameLambda();
    const double G = material_.shearModulus();
    // S_d = β(λ·tr(Ė)·1 + 2G·Ė).
    auto viscousStress = [&](const Matrix3d& Edot) {
        Matrix3d S = (2.0 * G * beta) * Edot;
        const double vol = lambda * beta * Edot.trace();
        S(0, 0) += vol;
        S(1, 1) += vol;
        S(2, 2) += vol;
        return S;
    };
    const int n = elementCount();
    NodeArray xe;
    NodeArray ve;
    NodeArray fe;

    if (integration_ == Hex8Integration::OnePointHourglass) {
        Hex8ForceResult unused;
        onePointPass<false, true>(conn_, one_point_, onePointConstants(material_, beta), x.data(), v.data(),
                                  nullptr, f_damp.data(), unused);
        return;
    }

    GaussKinematics k;
    std::array<Matrix3d, 8> Fdot;
    std::array<Matrix3d, 8> Pbar;
    std::array<double, 8> alpha;
    for (int e = 0; e < n; ++e) {
        gather(conn_[e], x, xe);
        gather(conn_[e], v, ve);
        const std::array<double, 8>& w = weight_gp_[e];
        gaussKinematics(xe, grad_gp_[e], w, k);
        double vdot = 0.0;
        for (int g = 0; g < 8; ++g) {
            Fdot[g] = gradientOf(ve, grad_gp_[e][g]);
            vdot += w[g] * (k.cof[g].cwiseProduct(Fdot[g])).sum();
        }
        const double theta = k.v / vol0_[e];
        const double theta_rate = vdot / k.v;  // Θ̇/Θ
        for (int g = 0; g < 8; ++g) {
            alpha[g] = std::cbrt(theta / k.J[g]);
            const double J_rate = (k.cof[g].cwiseProduct(Fdot[g])).sum() / k.J[g];  // J̇/J
            // F̄̇ = α[Ḟ + ⅓(Θ̇/Θ − J̇/J)·F]
            const Matrix3d Fbar = alpha[g] * k.F[g];
            const Matrix3d Fbar_dot = alpha[g] * (Fdot[g] + ((theta_rate - J_rate) / 3.0) * k.F[g]);
            const Matrix3d FtFdot = Fbar.transpose() * Fbar_dot;
            const Matrix3d Edot = 0.5 * (FtFdot + FtFdot.transpose());
            Pbar[g].noalias() = Fbar * viscousStress(Edot);
        }
        fbarForces(k, Pbar, alpha, grad_gp_[e], w, fe);
        scatterAdd(conn_[e], fe, f_damp);
    }
}

void Hex8Block::accumulateLumpedMasses(double density, std::vector<double>& m) const {
    if (!(density > 0.0)) {
        std::ostringstream os;
        os << "Hex8Block: density = " << density << " kg/m^3 is not > 0";
        throw std::invalid_argument(os.str());
    }
    checkSize(m.size(), "m");
    for (std::size_t e = 0; e < conn_.size(); ++e)
        for (int a = 0; a < 8; ++a) m[conn_[e][a]] += density * node_volume_[e][a];
}

double Hex8Block::currentVolume(int e, const std::vector<Vector3d>& x) const {
    checkSize(x.size(), "x");
    NodeArray xe;
    gather(conn_[e], x, xe);
    return volumeOf(xe);
}

double Hex8Block::characteristicLength(int e, const std::vector<Vector3d>& x) const {
    checkSize(x.size(), "x");
    NodeArray xe;
    gather(conn_[e], x, xe);
    return brick::characteristicLength(xe);
}

Hex8Length Hex8Block::minCharacteristicLength(const std::vector<Vector3d>& x) const {
    Hex8Length shortest;
    for (int e = 0; e < elementCount(); ++e) {
        const double L = characteristicLength(e, x);
        if (L < shortest.length) {
            shortest.length = L;
            shortest.element = e;
        }
    }
    return shortest;
}

double Hex8Block::stableTimeStep(const std::vector<Vector3d>& x, double beta) const {
    if (!(beta >= 0.0)) {
        std::ostringstream os;
        os << "Hex8Block: damping beta = " << beta << " s is not >= 0";
        throw std::invalid_argument(os.str());
    }
    const double L = minCharacteristicLength(x).length;
    const double c = material_.dilatationalWaveSpeed();
    const double xi = beta * c / L;
    return (L / c) * (std::sqrt(1.0 + xi * xi) - xi);
}

Matrix3d Hex8Block::meanDeformationGradient(int e, const std::vector<Vector3d>& x) const {
    checkSize(x.size(), "x");
    NodeArray xe;
    gather(conn_[e], x, xe);
    return gradientOf(xe, grad_mean_[e]);
}

Matrix3d Hex8Block::meanCauchyStress(int e, const std::vector<Vector3d>& x) const {
    Matrix3d F = meanDeformationGradient(e, x);
    const double J = F.determinant();
    if (!(J > 0.0)) {
        std::ostringstream os;
        os << elementPrefix(e) << " is inverted: mean det F = " << J << " is not > 0";
        throw std::invalid_argument(os.str());
    }
    if (integration_ == Hex8Integration::FbarGauss2) {
        const double theta = currentVolume(e, x) / vol0_[e];
        F *= std::cbrt(theta / J);
    }
    return material_.cauchyStress(F);
}

namespace detail {

Hex8ForceResult hex8OnePointScalarForces(const Hex8Block& block, const std::vector<Vector3d>& x,
                                         const std::vector<Vector3d>& v, double beta, std::vector<Vector3d>& f_int,
                                         std::vector<Vector3d>& f_damp) {
    if (block.integration() != Hex8Integration::OnePointHourglass)
        throw std::invalid_argument("hex8OnePointScalarForces: the block is not OnePointHourglass");
    checkBeta(beta);
    block.checkSize(x.size(), "x");
    block.checkSize(v.size(), "v");
    block.checkSize(f_int.size(), "f_int");
    block.checkSize(f_damp.size(), "f_damp");
    const OnePointConstants m = onePointConstants(block.material_, beta);
    Hex8ForceResult result;
    for (int e = 0; e < block.elementCount(); ++e) {
        OnePointScalar el;
        const int l = e % kLanes;
        forEachNumber(block.one_point_[e / kLanes], el, [l](const Pack& packed, double& scalar) { scalar = packed[l]; });
        const int* c[1] = {block.conn_[e].data()};
        onePointGroup<true, true>(el, c, 1, e, m, x.data(), v.data(), f_int.data(), f_damp.data(), result);
    }
    return result;
}

}  // namespace detail

}  // namespace catapult::fe
