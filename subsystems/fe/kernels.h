#pragma once
// Internal to the FE library: the interface of its kernels compiled once per
// instruction set and chosen at run time (simd_target.h): the vectorised hex8
// one-point forces (hex8.cpp) and membrane (membrane.cpp), and the gas
// cavity's face loops (gas_cavity.cpp) and the tyres' node updates
// (fe_tyre.cpp), which take the target's multiply-adds.
//
// The element arithmetic is written once, on a lane type T (hex8_kernel.h,
// membrane_kernel.h): double for one element, or a vector of W doubles (a
// GCC/Clang vector extension, simd.h) for W elements in lockstep. W is the
// target's register width: 8 on AVX-512, 4 on AVX2, 2 on SSE2 and NEON.
// kernels_target.cpp is compiled for each target of the build with that
// target's flags and CATAPULT_FE_TARGET set to its name, which is also the
// namespace of everything it defines or includes of ours, so that no
// function compiled with one target's instructions is shared with another
// (the linker would keep one copy for all). It includes no library code with
// out-of-line functions (no Eigen, no standard containers): the jobs below
// carry plain pointers.
//
// The blocks store their reference data in groups of kLanes = 8 elements
// (lanes.h, a structure of 8-double packs per group, element 8b + l in lane
// l), whatever the target: a target of width W < 8 runs each group as 8/W
// slices of W lanes. So a block built once runs on every target, and the
// tests run each target on the same blocks.

#include "subsystems/fe/lanes.h"

#include <cstdint>

namespace catapult::fe::detail {

// Everything the hex8 one-point kernels need that depends on the reference
// configuration alone. T is double for one element, or Pack for a group of
// kLanes consecutive elements (structure of arrays: each member holds that
// quantity of the group's element l in lane l).
template <class T>
struct alignas(sizeof(T)) Hex8OnePointData {
    T grad[3][8];   // Bₐ by component: grad[i][a] = Bₐᵢ
    T h_ref[3][4];  // [i][α]: Rᵀ·h_α, h_α = ⅛Σ_b h_αb·X_b (γ_αa = ⅛h_αa − h_α·Bₐ)
    T inv_det0[8];  // −s₀s₁s₂/det[edges at corner] in the reference (sᵢ the corner's signs)
    T frame[3][3];  // element axes R (columns), R(i, j) = frame[i][j]
    T inv_half[3];  // 1/aᵢ
    T vol;          // V₀
    T c_normal;     // (V₀/6)·E/(1 − ν²)
    T c_shear;      // (V₀/6)·G
    T c_twist;      // (V₀/18)·E
};

// What the membrane kernels need of one quad's reference configuration. With
// b₁ = Σ ξ_a·x_a, b₂ = Σ η_a·x_a, b₃ = Σ ξ_a·η_a·x_a (four times the bilinear
// map's coefficients) the tangents at (ξ, η) are x_ξ = (b₁ + η·b₃)/4,
// x_η = (b₂ + ξ·b₃)/4, so the strain at every Gauss point is linear in the six
// δ_ij = b_i·b_j − B_i·B_j (B_i the reference b_i), and the element's 2×2
// Gauss energy is a quadratic form in them, U = ¼·qᵀ·K·q with
// q = (δ₁₁, δ₂₂, δ₃₃, 2δ₁₂, 2δ₁₃, 2δ₂₃) and K a symmetric 6×6 matrix that
// holds the material, the thickness, the local frames and the Gauss areas
// (membrane.cpp derives it). T as for Hex8OnePointData.
template <class T>
struct alignas(sizeof(T)) MembraneKernelData {
    T stiffness[21];  // K, upper triangle row by row: K₀₀ … K₀₅, K₁₁ … K₁₅, …, K₅₅
    T ref_dot[6];     // B_i·B_j: 11, 22, 33, 12, 13, 23
};

// What the pin's elastic–plastic hex8 kernel (plastic_hex8.h states the
// element) needs of one element's reference configuration; T as for
// Hex8OnePointData.
template <class T>
struct alignas(sizeof(T)) PlasticHex8Data {
    T X_rel[3][8];  // Xₐ − X₀ by component
    T grad[3][8];   // Bₐ by component
    T h[3][4];      // [i][α]: h_α = ⅛Σ_b h_αb·X_b
    T inv_det0[8];  // −s₀s₁s₂/(triple product of the edges at corner a) in the reference
    T vol;          // V₀
    T c_hg;         // hourglass stiffness c_e, N/m
};

static_assert(alignof(Hex8OnePointData<Pack>) == sizeof(Pack) && alignof(MembraneKernelData<Pack>) == sizeof(Pack) &&
                  alignof(PlasticHex8Data<Pack>) == sizeof(Pack),
              "one layout of the stored groups for every target (lanes.h)");

// The order in which the membrane's gather loads the lanes of a group (its
// shuffles on AVX-512 then leave them in order); its own inverse.
constexpr int kLoadLane[kLanes] = {0, 1, 4, 5, 2, 3, 6, 7};

// Where the nodes of a group of kLanes quads are, for the membrane's gather
// and scatter (simd.h): offset[a][k] = byte offset in the node array,
// 24·(node index), of local node a of the group's quad in lane kLoadLane[k].
struct MembraneGroupNodes {
    std::int64_t offset[4][kLanes];
    bool guarded;  // a quad uses the node array's last node (the gather must not read past it)
};

// Mooney–Rivlin W = A(I₁ − 3) + B(I₂ − 3) + C(1/I₃² − 1) + D(I₃ − 1)²
// (mooney_rivlin.h), the constants the kernels need.
struct MooneyRivlinConstants {
    double A, B, C, D;
};

// One pass of the hex8 one-point kernels over a block: elastic forces into
// f_int (with the energy and the smallest det F) if `elastic`, damping forces
// into f_damp if `damping`. Node arrays as 3 doubles per node.
struct Hex8Job {
    int elements;                           // n
    const int* conn;                        // 8 node indices per element, 8n
    const Hex8OnePointData<Pack>* data;     // ⌈n/kLanes⌉ groups
    MooneyRivlinConstants mr;
    double nu;
    double beta;         // s
    double two_G_beta;   // 2G·β
    double lambda_beta;  // λ·β
    const double* x;     // m
    const double* v;     // m/s (damping only)
    double* f_int;       // N (elastic only)
    double* f_damp;      // N (damping only)
    bool elastic;
    bool damping;
};

// What a hex8 pass returns besides the forces.
struct Hex8Totals {
    double strain_energy;  // J
    double min_det_F;      // +∞ for an empty block
    int min_det_F_element; // −1 for an empty block
};

// The elastic–plastic material of the pin (elastoplastic.h) as its kernel
// needs it: Lamé's constants, Ludwik's σ_f = σ_y + K·ε̄pⁿ, ν of Eq. 26, and
// the Frobenius bound on bₑ − 1 below which ln and exp are their series.
struct ElastoPlasticConstants {
    double G, lambda, yield, K, n, nu, series_limit;
};

// One pass of the pin's elements (PlasticHex8Block::computeForces): element
// e's history is history[10e … 10e + 9], Cp⁻¹ by columns then ε̄p, its Cauchy
// stress cauchy[9e …] by columns. The kernel evaluates the live elements
// (scale > 0) whose trial elastic stretch is within the series bound and
// whose det F at the centre is > 0; it marks the others live but not
// evaluated in fallback (1, else 0) and leaves them, their forces, history
// and totals, to the scalar path.
struct PlasticHex8Job {
    int elements;                         // n
    const int* conn;                      // 8 node indices per element, 8n
    const PlasticHex8Data<Pack>* data;    // ⌈n/kLanes⌉ groups
    ElastoPlasticConstants material;
    double beta;         // s (viscous stress if > 0)
    double two_G_beta;   // 2G·β
    double lambda_beta;  // λ·β
    const double* scale;  // sₑ per element
    double* history;      // 10 per element
    double* cauchy;       // Pa, 9 per element
    double* eq_strain;    // Eq. 26, per element
    char* fallback;       // per element (out)
    const double* x;      // m
    const double* v;      // m/s (viscous only)
    double* f;            // N
};

// What a pin pass returns besides the forces, over the elements it evaluated.
struct PlasticHex8Totals {
    double elastic_energy;         // J
    double hourglass_energy;       // J
    double min_det_F;              // +∞ if none
    int min_det_F_element;         // −1 if none
    double max_equivalent_strain;  // 0 if none
    int max_equivalent_strain_element;  // −1 if none
    int fallbacks;                 // elements marked
};

// One pass of the membrane kernel: the energy, and with f the forces added.
struct MembraneJob {
    int quads;                                // n
    const MembraneKernelData<Pack>* data;     // ⌈n/kLanes⌉ groups
    const MembraneGroupNodes* nodes;          // one per group
    const int* conn;                          // 4 node indices per quad (the scalar reference only)
    const double* x;                          // m
    double* f;                                // N, or null for the energy only
};

// One pass of the gas cavity over a set of its quadrilateral faces
// (gas_cavity.h states the geometry): 6V's share of the faces about the
// point o, or the scaled volume gradients scale/12·12·g_a added into out with
// the sum of twice the faces' vector areas.
struct GasFacesJob {
    int faces;           // n
    const int* conn;     // 4 node indices per face, 4n
    const double* x;     // m, 3 per node
    double origin[3];    // o, m (volume)
    double s12;          // scale/12 (gradients)
    double* out;         // 3 per node (gradients)
};

// The central-difference node updates of an FE tyre (FeTyre::substep) over
// its nodes, the held (rim) ones left alone: drift, v½ = v + ½Δt·a and
// x += Δt·v½; kick, v = v½ + ½Δt·a, with Σ f_damp·v½ (the damping's power)
// and the largest |v|² (NaN once any is NaN). 3 doubles per node.
struct NodeUpdateJob {
    int nodes;
    const char* held;       // per node: nonzero for a held node
    double dt;              // s
    double* x;              // m
    double* v;              // m/s
    double* v_half;         // m/s
    const double* a;        // m/s²
    const double* f_damp;   // N (kick)
};

// The kernels of one target. The gas cavity's face loops are one face at a
// time (each face gathers four nodes of its own); compiled per target they
// take the target's multiply-adds: bench_fe's pressure forces and volume of
// the default tyre 9.1 and 2.95 µs on avx512, 11.5 and 4.2 on sse2, against
// 14.2 and 5.4 compiled in gas_cavity.cpp for the baseline (7.5 and 3.15
// with -march=native for every file).
struct KernelTable {
    const char* name;  // the target: "avx512", "avx2", "sse2", "neon", "generic"
    int lanes;         // W
    void (*hex8)(const Hex8Job&, Hex8Totals&);
    double (*membrane)(const MembraneJob&);
    double (*gas_volume)(const GasFacesJob&);                        // 6V's share
    void (*gas_gradients)(const GasFacesJob&, double (&area2)[3]);   // area2 += Σ(u + v)
    void (*drift)(const NodeUpdateJob&);
    void (*kick)(const NodeUpdateJob&, double& damping_power, double& v2_max);
    void (*plastic_hex8)(const PlasticHex8Job&, PlasticHex8Totals&);
    // The pin kernel's lane-wise ln and exp (simd_math.h) over n values, for
    // their tests: out[i] = ln in[i] (in[i] > 0, normal), or e^in[i] (|in[i]| ≤ 700).
    void (*lane_log)(const double* in, double* out, int n);
    void (*lane_exp)(const double* in, double* out, int n);
};

// The scalar instantiation of the same arithmetic, element by element, as the
// baseline target compiles it: the tests' reference for every target.
void hex8Reference(const Hex8Job& job, Hex8Totals& totals);
double membraneReference(const MembraneJob& job);

// The kernels of the target in use (simd_target.cpp).
const KernelTable& activeKernels();

}  // namespace catapult::fe::detail

// The tables of the targets this build compiles (kernels_target.cpp, one per
// target; CMake defines CATAPULT_FE_HAS_<TARGET> for each, simd_target.cpp).
namespace catapult::fe::avx512 { const detail::KernelTable& kernelTable(); }
namespace catapult::fe::avx2 { const detail::KernelTable& kernelTable(); }
namespace catapult::fe::sse2 { const detail::KernelTable& kernelTable(); }
namespace catapult::fe::neon { const detail::KernelTable& kernelTable(); }
namespace catapult::fe::generic { const detail::KernelTable& kernelTable(); }
