#include "subsystems/fe/membrane.h"

#include "subsystems/fe/kernels.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>
#include <Eigen/LU>

namespace catapult::fe {

namespace {

// 2×2 Gauss points on [−1, 1]², weights 1; node order (−,−), (+,−), (+,+), (−,+).
constexpr double kG = 0.57735026918962576451;  // 1/√3
constexpr double kGaussXi[4] = {-kG, kG, kG, -kG};
constexpr double kGaussEta[4] = {-kG, -kG, kG, kG};
constexpr double kNodeXi[4] = {-1.0, 1.0, 1.0, -1.0};
constexpr double kNodeEta[4] = {-1.0, -1.0, 1.0, 1.0};

Eigen::Vector4d shape(double xi, double eta) {
    Eigen::Vector4d N;
    for (int a = 0; a < 4; ++a) N(a) = 0.25 * (1.0 + kNodeXi[a] * xi) * (1.0 + kNodeEta[a] * eta);
    return N;
}

// ∂N_a/∂ξ (column 0) and ∂N_a/∂η (column 1).
Eigen::Matrix<double, 4, 2> shapeDerivatives(double xi, double eta) {
    Eigen::Matrix<double, 4, 2> d;
    for (int a = 0; a < 4; ++a) {
        d(a, 0) = 0.25 * kNodeXi[a] * (1.0 + kNodeEta[a] * eta);
        d(a, 1) = 0.25 * kNodeEta[a] * (1.0 + kNodeXi[a] * xi);
    }
    return d;
}

Eigen::Matrix<double, 3, 4> gather(const std::vector<Eigen::Vector3d>& x, const std::array<int, 4>& q) {
    Eigen::Matrix<double, 3, 4> xe;
    for (int a = 0; a < 4; ++a) xe.col(a) = x[q[a]];
    return xe;
}

void requireParameter(bool ok, const char* name, double value, const char* allowed) {
    if (!ok) {
        throw std::invalid_argument(std::string("MembraneMaterial: ") + name + " = " +
                                    std::to_string(value) + " is not " + allowed);
    }
}

constexpr int kLanes = detail::kMembraneLanes;
using KernelScalar = detail::MembraneKernelData<double>;

// Index of K_pq (p ≤ q) in MembraneKernelData::stiffness.
constexpr int stiffnessIndex(int p, int q) { return p * 6 - p * (p - 1) / 2 + (q - p); }

// Calls op(packed, scalar) for every number of the quad data.
template <class P, class S, class Op>
void forEachNumber(P& packed, S& scalar, Op op) {
    for (int i = 0; i < 21; ++i) op(packed.stiffness[i], scalar.stiffness[i]);
    for (int i = 0; i < 6; ++i) op(packed.ref_dot[i], scalar.ref_dot[i]);
}

// A pass's job (kernels.h) over the block's groups.
detail::MembraneJob membraneJob(const std::vector<MembraneBlock::Quad>& quads,
                                const std::vector<detail::MembraneKernelData<detail::MembranePack>>& data,
                                const std::vector<detail::MembraneGroupNodes>& nodes, const Eigen::Vector3d* x,
                                Eigen::Vector3d* f) {
    detail::MembraneJob job{};
    job.quads = static_cast<int>(quads.size());
    job.data = data.data();
    job.nodes = nodes.data();
    job.conn = quads.empty() ? nullptr : quads.front().data();
    job.x = x->data();
    job.f = f ? f->data() : nullptr;
    return job;
}

}  // namespace

MembraneBlock::MembraneBlock(std::vector<Quad> quads, const std::vector<Eigen::Vector3d>& X,
                             const MembraneMaterial& material)
    : quads_(std::move(quads)), num_nodes_(X.size()), mat_(material) {
    requireParameter(mat_.youngs_modulus > 0.0 && std::isfinite(mat_.youngs_modulus), "youngs_modulus",
                     mat_.youngs_modulus, "> 0 Pa");
    requireParameter(mat_.poisson_ratio > -1.0 && mat_.poisson_ratio <= 0.5, "poisson_ratio",
                     mat_.poisson_ratio, "in (-1, 0.5]");
    requireParameter(mat_.thickness > 0.0 && std::isfinite(mat_.thickness), "thickness", mat_.thickness,
                     "> 0 m");
    requireParameter(mat_.density > 0.0 && std::isfinite(mat_.density), "density", mat_.density,
                     "> 0 kg/m^3");

    const double E = mat_.youngs_modulus, nu = mat_.poisson_ratio;
    c11_ = E / (1.0 - nu * nu);
    c12_ = nu * c11_;
    c33_ = E / (2.0 * (1.0 + nu));
    wave_speed_ = std::sqrt(c11_ / mat_.density);

    const std::size_t n = quads_.size();
    kernel_.resize((n + kLanes - 1) / kLanes);
    group_nodes_.resize(kernel_.size());
    J_inv_.resize(4 * quads_.size());
    dA_.resize(4 * quads_.size());
    const double t = mat_.thickness;
    Eigen::Matrix3d C_local = Eigen::Matrix3d::Zero();  // on (E₁₁, E₂₂, 2E₁₂) → (S₁₁, S₂₂, S₁₂)
    C_local(0, 0) = C_local(1, 1) = c11_;
    C_local(0, 1) = C_local(1, 0) = c12_;
    C_local(2, 2) = c33_;
    for (std::size_t e = 0; e < quads_.size(); ++e) {
        const Quad& q = quads_[e];
        for (int a = 0; a < 4; ++a) {
            if (q[a] < 0 || static_cast<std::size_t>(q[a]) >= X.size()) {
                throw std::invalid_argument("MembraneBlock: element " + std::to_string(e) + " node " +
                                            std::to_string(a) + " = " + std::to_string(q[a]) +
                                            " is outside the node array [0, " +
                                            std::to_string(X.size()) + ")");
            }
        }
        const Eigen::Matrix<double, 3, 4> Xe = gather(X, q);
        double h2 = 0.0;  // squared longest edge, the scale of the area tests
        for (int a = 0; a < 4; ++a) h2 = std::max(h2, (Xe.col((a + 1) % 4) - Xe.col(a)).squaredNorm());
        // The diagonals' cross product is twice the quad's vector area; its
        // direction is the mean normal, against which each Gauss point's own
        // normal must not fold over (a bow-tie quad has a negative Jacobian there).
        const Eigen::Vector3d d = (Xe.col(2) - Xe.col(0)).cross(Xe.col(3) - Xe.col(1));
        const double tiny = 1e-12 * h2;
        if (!(d.norm() > tiny)) {
            throw std::invalid_argument("MembraneBlock: element " + std::to_string(e) +
                                        " has zero reference area");
        }
        const Eigen::Vector3d n_mean = d.normalized();
        // K = Σ_g L_gᵀ·D_g·L_g: v_g = L_g·q are the convected strains at Gauss
        // point g, v = (u_ξξ, u_ηη, 2u_ξη) = 32·(E_ξξ, E_ηη, 2E_ξη), from
        // x_ξ·x_ξ = (b₁·b₁ + 2η·b₁·b₃ + η²·b₃·b₃)/16 and its like:
        //   u_ξξ = δ₁₁ + 2η·δ₁₃ + η²·δ₃₃,  u_ηη = δ₂₂ + 2ξ·δ₂₃ + ξ²·δ₃₃,
        //   2u_ξη = 2δ₁₂ + 2ξ·δ₁₃ + 2η·δ₂₃ + 2ξη·δ₃₃;
        // D_g = t·dA·Tᵀ·C·T/512 (T maps the convected strain to the local one;
        // the 1/512 and the ¼ absorb the 32² of v and the ½ of ½S:E), so that
        // U = ¼·Σ_g v_gᵀ·D_g·v_g = ¼·qᵀ·K·q is the Gauss sum Σ_g t·½·S:E·dA.
        Eigen::Matrix<double, 6, 6> Kq = Eigen::Matrix<double, 6, 6>::Zero();
        for (int g = 0; g < 4; ++g) {
            const Eigen::Matrix<double, 4, 2> dNdxi = shapeDerivatives(kGaussXi[g], kGaussEta[g]);
            const Eigen::Matrix<double, 3, 2> G = Xe * dNdxi;
            const Eigen::Vector3d Gxi = G.col(0), Geta = G.col(1);
            const Eigen::Vector3d cr = Gxi.cross(Geta);
            if (!(cr.dot(n_mean) > 0.25 * tiny)) {
                throw std::invalid_argument("MembraneBlock: element " + std::to_string(e) +
                                            " is degenerate or folded at Gauss point " +
                                            std::to_string(g) + " (Jacobian ≤ 0)");
            }
            const Eigen::Vector3d e1 = Gxi.normalized();
            const Eigen::Vector3d e2 = cr.normalized().cross(e1);
            Eigen::Matrix2d J;
            J << e1.dot(Gxi), e1.dot(Geta), e2.dot(Gxi), e2.dot(Geta);
            const Eigen::Matrix2d K = J.inverse();
            J_inv_[4 * e + g] = K;
            dA_[4 * e + g] = J.determinant();  // Gauss weight 1
            // Local strain E = Kᵀ·E_ξ·K in Voigt form (E₁₁, E₂₂, 2E₁₂) = T·(E_ξξ, E_ηη, 2E_ξη).
            Eigen::Matrix3d T;
            T << K(0, 0) * K(0, 0), K(1, 0) * K(1, 0), K(0, 0) * K(1, 0),
                 K(0, 1) * K(0, 1), K(1, 1) * K(1, 1), K(0, 1) * K(1, 1),
                 2.0 * K(0, 0) * K(0, 1), 2.0 * K(1, 0) * K(1, 1), K(0, 0) * K(1, 1) + K(1, 0) * K(0, 1);
            const Eigen::Matrix3d D = (t * dA_[4 * e + g] / 512.0) * (T.transpose() * C_local * T);
            const double xi = kGaussXi[g], eta = kGaussEta[g];
            Eigen::Matrix<double, 3, 6> L;
            L << 1.0, 0.0, eta * eta, 0.0, eta, 0.0,
                 0.0, 1.0, xi * xi, 0.0, 0.0, xi,
                 0.0, 0.0, 2.0 * xi * eta, 1.0, xi, eta;
            Kq += L.transpose() * (0.5 * (D + D.transpose())) * L;
        }
        KernelScalar k;
        for (int p = 0; p < 6; ++p)
            for (int r = p; r < 6; ++r) k.stiffness[stiffnessIndex(p, r)] = 0.5 * (Kq(p, r) + Kq(r, p));
        const Eigen::Vector3d P = Xe.col(2) - Xe.col(0), R = Xe.col(1) - Xe.col(3);
        const Eigen::Vector3d B1 = P + R, B2 = P - R;
        const Eigen::Vector3d B3 = (Xe.col(0) + Xe.col(2)) - (Xe.col(1) + Xe.col(3));
        k.ref_dot[0] = B1.dot(B1);
        k.ref_dot[1] = B2.dot(B2);
        k.ref_dot[2] = B3.dot(B3);
        k.ref_dot[3] = B1.dot(B2);
        k.ref_dot[4] = B1.dot(B3);
        k.ref_dot[5] = B2.dot(B3);
        // Into lane e mod kLanes of its group; the last quad also fills the
        // lanes past the end of the block.
        const int last_lane = e + 1 == n ? kLanes : static_cast<int>(e % kLanes) + 1;
        detail::MembraneGroupNodes& g = group_nodes_[e / kLanes];
        for (int l = static_cast<int>(e % kLanes); l < last_lane; ++l) {
            forEachNumber(kernel_[e / kLanes], k, [l](detail::MembranePack& packed, double scalar) { packed[l] = scalar; });
            for (int a = 0; a < 4; ++a) {
                g.offset[a][detail::kLoadLane[l]] = static_cast<std::int64_t>(sizeof(Eigen::Vector3d)) * q[a];
                if (static_cast<std::size_t>(q[a]) + 1 == X.size()) g.guarded = true;
            }
        }
    }
}

double MembraneBlock::addInternalForces(const std::vector<Eigen::Vector3d>& x,
                                        std::vector<Eigen::Vector3d>& f_int) const {
    if (x.size() != num_nodes_ || f_int.size() != num_nodes_) {
        throw std::invalid_argument("MembraneBlock::addInternalForces: x and f_int need " +
                                    std::to_string(num_nodes_) + " nodes");
    }
    return detail::activeKernels().membrane(membraneJob(quads_, kernel_, group_nodes_, x.data(), f_int.data()));
}

double MembraneBlock::strainEnergy(const std::vector<Eigen::Vector3d>& x) const {
    if (x.size() != num_nodes_) {
        throw std::invalid_argument("MembraneBlock::strainEnergy: x needs " + std::to_string(num_nodes_) +
                                    " nodes");
    }
    return detail::activeKernels().membrane(membraneJob(quads_, kernel_, group_nodes_, x.data(), nullptr));
}

void MembraneBlock::addLumpedMasses(std::vector<double>& m) const {
    if (m.size() != num_nodes_) {
        throw std::invalid_argument("MembraneBlock::addLumpedMasses: m needs " + std::to_string(num_nodes_) +
                                    " nodes");
    }
    const double rt = mat_.density * mat_.thickness;
    for (std::size_t e = 0; e < quads_.size(); ++e) {
        for (int g = 0; g < 4; ++g) {
            const Eigen::Vector4d N = shape(kGaussXi[g], kGaussEta[g]);
            for (int a = 0; a < 4; ++a) m[quads_[e][a]] += rt * N(a) * dA_[4 * e + g];
        }
    }
}

double MembraneBlock::totalMass() const {
    double A = 0.0;
    for (double w : dA_) A += w;
    return mat_.density * mat_.thickness * A;
}

double MembraneBlock::referenceArea(std::size_t e) const {
    return dA_[4 * e] + dA_[4 * e + 1] + dA_[4 * e + 2] + dA_[4 * e + 3];
}

double MembraneBlock::characteristicLength(std::size_t e, const std::vector<Eigen::Vector3d>& x) const {
    const Quad& q = quads_[e];
    const Eigen::Vector3d d1 = x[q[2]] - x[q[0]];
    const Eigen::Vector3d d2 = x[q[3]] - x[q[1]];
    // Area of the bilinear quad projected on its mean plane: ½|d₁×d₂|.
    const double area = 0.5 * d1.cross(d2).norm();
    return area / std::max(d1.norm(), d2.norm());
}

double MembraneBlock::stableTimeStep(const std::vector<Eigen::Vector3d>& x) const {
    double L = std::numeric_limits<double>::infinity();
    for (std::size_t e = 0; e < quads_.size(); ++e) L = std::min(L, characteristicLength(e, x));
    return L / wave_speed_;
}

void MembraneBlock::strainStress(std::size_t e, int g, const std::vector<Eigen::Vector3d>& x,
                                 Eigen::Vector3d& strain, Eigen::Vector3d& stress) const {
    const Eigen::Matrix<double, 4, 2> dNds = shapeDerivatives(kGaussXi[g], kGaussEta[g]) * J_inv_[4 * e + g];
    const Eigen::Matrix<double, 3, 2> F = gather(x, quads_[e]) * dNds;
    const double E11 = 0.5 * (F.col(0).squaredNorm() - 1.0);
    const double E22 = 0.5 * (F.col(1).squaredNorm() - 1.0);
    const double E12 = 0.5 * F.col(0).dot(F.col(1));
    strain = Eigen::Vector3d(E11, E22, 2.0 * E12);
    stress = Eigen::Vector3d(c11_ * E11 + c12_ * E22, c12_ * E11 + c11_ * E22, 2.0 * c33_ * E12);
}

namespace detail {

double membraneScalarInternalForces(const MembraneBlock& block, const std::vector<Eigen::Vector3d>& x,
                                    std::vector<Eigen::Vector3d>& f_int) {
    if (x.size() != block.num_nodes_ || f_int.size() != block.num_nodes_) {
        throw std::invalid_argument("MembraneBlock::addInternalForces: x and f_int need " +
                                    std::to_string(block.num_nodes_) + " nodes");
    }
    return membraneReference(membraneJob(block.quads_, block.kernel_, block.group_nodes_, x.data(), f_int.data()));
}

double membraneScalarStrainEnergy(const MembraneBlock& block, const std::vector<Eigen::Vector3d>& x) {
    if (x.size() != block.num_nodes_) {
        throw std::invalid_argument("MembraneBlock::strainEnergy: x needs " + std::to_string(block.num_nodes_) +
                                    " nodes");
    }
    return membraneReference(membraneJob(block.quads_, block.kernel_, block.group_nodes_, x.data(), nullptr));
}

}  // namespace detail

}  // namespace catapult::fe
