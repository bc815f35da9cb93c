#include "subsystems/fe/membrane.h"

#include <algorithm>
#include <cmath>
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

    kernel_.resize(quads_.size());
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
        ElementKernel& k = kernel_[e];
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
            k.k11(g) = D(0, 0);
            k.k22(g) = D(1, 1);
            k.k33(g) = D(2, 2);
            k.k12(g) = 0.5 * (D(0, 1) + D(1, 0));
            k.k13(g) = 0.5 * (D(0, 2) + D(2, 0));
            k.k23(g) = 0.5 * (D(1, 2) + D(2, 1));
        }
        const Eigen::Vector3d P = Xe.col(2) - Xe.col(0), R = Xe.col(1) - Xe.col(3);
        const Eigen::Vector3d B1 = P + R, B2 = P - R;
        const Eigen::Vector3d B3 = (Xe.col(0) + Xe.col(2)) - (Xe.col(1) + Xe.col(3));
        k.ref_dot[0] = B1.dot(B1);
        k.ref_dot[1] = B2.dot(B2);
        k.ref_dot[2] = B3.dot(B3);
        k.ref_dot[3] = B1.dot(B2);
        k.ref_dot[4] = B1.dot(B3);
        k.ref_dot[5] = B2.dot(B3);
    }
}

// Energy (and, with kForces, forces) of all elements. Per element: the three
// b_i, their six dot products minus the reference ones (δ_ij), then for the
// four Gauss points at once (array lanes) the convected strain
// v = (u_ξξ, u_ηη, 2u_ξη) = 32·(E_ξξ, E_ηη, 2E_ξη),
//   u_ξξ = δ₁₁ + 2η·δ₁₃ + η²·δ₃₃,  u_ηη = δ₂₂ + 2ξ·δ₂₃ + ξ²·δ₃₃,
//   u_ξη = δ₁₂ + ξ·δ₁₃ + η·δ₂₃ + ξη·δ₃₃,
// the stress s = k·v (= t·dA·S in convected components, over 16), the energy
// ¼·s·v, and ∂U/∂b_i = Σ_j M_ij·b_j with M the Gauss sum of
//   M₁₁ = s₁, M₂₂ = s₂, M₁₂ = s₃, M₁₃ = η·s₁ + ξ·s₃, M₂₃ = ξ·s₂ + η·s₃,
//   M₃₃ = η²·s₁ + ξ²·s₂ + 2ξη·s₃;
// finally f_a = ξ_a·∂U/∂b₁ + η_a·∂U/∂b₂ + ξ_a·η_a·∂U/∂b₃.
template <bool kForces>
double MembraneBlock::evaluate(const Eigen::Vector3d* x, Eigen::Vector3d* f) const {
    const Eigen::Array4d xi(kGaussXi[0], kGaussXi[1], kGaussXi[2], kGaussXi[3]);
    const Eigen::Array4d eta(kGaussEta[0], kGaussEta[1], kGaussEta[2], kGaussEta[3]);
    const Eigen::Array4d two_xi = 2.0 * xi, two_eta = 2.0 * eta;
    const Eigen::Array4d xi2 = xi * xi, eta2 = eta * eta, two_xi_eta = 2.0 * xi * eta;
    Eigen::Array4d U4 = Eigen::Array4d::Zero();
    const std::size_t n = quads_.size();
    for (std::size_t e = 0; e < n; ++e) {
        const Quad& q = quads_[e];
        const ElementKernel& k = kernel_[e];
        const Eigen::Vector3d& x1 = x[q[0]];
        const Eigen::Vector3d& x2 = x[q[1]];
        const Eigen::Vector3d& x3 = x[q[2]];
        const Eigen::Vector3d& x4 = x[q[3]];
        const Eigen::Vector3d p = x3 - x1, r = x2 - x4;
        const Eigen::Vector3d b1 = p + r, b2 = p - r;
        const Eigen::Vector3d b3 = (x1 + x3) - (x2 + x4);
        const double d11 = b1.dot(b1) - k.ref_dot[0];
        const double d22 = b2.dot(b2) - k.ref_dot[1];
        const double d33 = b3.dot(b3) - k.ref_dot[2];
        const double d12 = b1.dot(b2) - k.ref_dot[3];
        const double d13 = b1.dot(b3) - k.ref_dot[4];
        const double d23 = b2.dot(b3) - k.ref_dot[5];
        const Eigen::Array4d v1 = d11 + two_eta * d13 + eta2 * d33;
        const Eigen::Array4d v2 = d22 + two_xi * d23 + xi2 * d33;
        const Eigen::Array4d v3 = 2.0 * d12 + two_xi * d13 + two_eta * d23 + two_xi_eta * d33;
        const Eigen::Array4d s1 = k.k11 * v1 + k.k12 * v2 + k.k13 * v3;
        const Eigen::Array4d s2 = k.k12 * v1 + k.k22 * v2 + k.k23 * v3;
        const Eigen::Array4d s3 = k.k13 * v1 + k.k23 * v2 + k.k33 * v3;
        U4 += s1 * v1 + s2 * v2 + s3 * v3;
        if (kForces) {
            const double m11 = s1.sum(), m22 = s2.sum(), m12 = s3.sum();
            const double m13 = (eta * s1 + xi * s3).sum();
            const double m23 = (xi * s2 + eta * s3).sum();
            const double m33 = (eta2 * s1 + xi2 * s2 + two_xi_eta * s3).sum();
            const Eigen::Vector3d A = m11 * b1 + m12 * b2 + m13 * b3;
            const Eigen::Vector3d B = m12 * b1 + m22 * b2 + m23 * b3;
            const Eigen::Vector3d C = m13 * b1 + m23 * b2 + m33 * b3;
            const Eigen::Vector3d ApB = A + B, AmB = A - B;
            f[q[0]] += C - ApB;
            f[q[1]] += AmB - C;
            f[q[2]] += ApB + C;
            f[q[3]] -= AmB + C;
        }
    }
    return 0.25 * U4.sum();
}

double MembraneBlock::addInternalForces(const std::vector<Eigen::Vector3d>& x,
                                        std::vector<Eigen::Vector3d>& f_int) const {
    if (x.size() != num_nodes_ || f_int.size() != num_nodes_) {
        throw std::invalid_argument("MembraneBlock::addInternalForces: x and f_int need " +
                                    std::to_string(num_nodes_) + " nodes");
    }
    return evaluate<true>(x.data(), f_int.data());
}

double MembraneBlock::strainEnergy(const std::vector<Eigen::Vector3d>& x) const {
    if (x.size() != num_nodes_) {
        throw std::invalid_argument("MembraneBlock::strainEnergy: x needs " + std::to_string(num_nodes_) +
                                    " nodes");
    }
    return evaluate<false>(x.data(), nullptr);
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

}  // namespace catapult::fe
