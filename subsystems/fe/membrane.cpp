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

    dNds_.resize(4 * quads_.size());
    dA_.resize(4 * quads_.size());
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
            dNds_[4 * e + g] = dNdxi * J.inverse();
            dA_[4 * e + g] = J.determinant();  // Gauss weight 1
        }
    }
}

double MembraneBlock::addInternalForces(const std::vector<Eigen::Vector3d>& x,
                                        std::vector<Eigen::Vector3d>& f_int) const {
    if (x.size() != num_nodes_ || f_int.size() != num_nodes_) {
        throw std::invalid_argument("MembraneBlock::addInternalForces: x and f_int need " +
                                    std::to_string(num_nodes_) + " nodes");
    }
    const double t = mat_.thickness;
    double U = 0.0;
    for (std::size_t e = 0; e < quads_.size(); ++e) {
        const Quad& q = quads_[e];
        const Eigen::Matrix<double, 3, 4> xe = gather(x, q);
        Eigen::Matrix<double, 3, 4> fe = Eigen::Matrix<double, 3, 4>::Zero();
        for (int g = 0; g < 4; ++g) {
            const Eigen::Matrix<double, 4, 2>& dN = dNds_[4 * e + g];
            const Eigen::Matrix<double, 3, 2> F = xe * dN;
            const double E11 = 0.5 * (F.col(0).squaredNorm() - 1.0);
            const double E22 = 0.5 * (F.col(1).squaredNorm() - 1.0);
            const double E12 = 0.5 * F.col(0).dot(F.col(1));
            Eigen::Matrix2d S;
            S(0, 0) = c11_ * E11 + c12_ * E22;
            S(1, 1) = c12_ * E11 + c11_ * E22;
            S(0, 1) = S(1, 0) = 2.0 * c33_ * E12;
            const double w = t * dA_[4 * e + g];
            U += 0.5 * w * (S(0, 0) * E11 + S(1, 1) * E22 + 2.0 * S(0, 1) * E12);
            // ∂U/∂x_a = t·dA·P·∂N_a/∂s with P = F·S the first Piola–Kirchhoff stress.
            const Eigen::Matrix<double, 3, 2> P = F * S;
            fe.noalias() += w * P * dN.transpose();
        }
        for (int a = 0; a < 4; ++a) f_int[q[a]] += fe.col(a);
    }
    return U;
}

double MembraneBlock::strainEnergy(const std::vector<Eigen::Vector3d>& x) const {
    if (x.size() != num_nodes_) {
        throw std::invalid_argument("MembraneBlock::strainEnergy: x needs " + std::to_string(num_nodes_) +
                                    " nodes");
    }
    const double t = mat_.thickness;
    double U = 0.0;
    for (std::size_t e = 0; e < quads_.size(); ++e) {
        const Eigen::Matrix<double, 3, 4> xe = gather(x, quads_[e]);
        for (int g = 0; g < 4; ++g) {
            const Eigen::Matrix<double, 3, 2> F = xe * dNds_[4 * e + g];
            const double E11 = 0.5 * (F.col(0).squaredNorm() - 1.0);
            const double E22 = 0.5 * (F.col(1).squaredNorm() - 1.0);
            const double E12 = 0.5 * F.col(0).dot(F.col(1));
            const double SE = c11_ * (E11 * E11 + E22 * E22) + 2.0 * c12_ * E11 * E22 +
                              4.0 * c33_ * E12 * E12;
            U += 0.5 * t * dA_[4 * e + g] * SE;
        }
    }
    return U;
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
    const Eigen::Matrix<double, 3, 2> F = gather(x, quads_[e]) * dNds_[4 * e + g];
    const double E11 = 0.5 * (F.col(0).squaredNorm() - 1.0);
    const double E22 = 0.5 * (F.col(1).squaredNorm() - 1.0);
    const double E12 = 0.5 * F.col(0).dot(F.col(1));
    strain = Eigen::Vector3d(E11, E22, 2.0 * E12);
    stress = Eigen::Vector3d(c11_ * E11 + c12_ * E22, c12_ * E11 + c11_ * E22, 2.0 * c33_ * E12);
}

}  // namespace catapult::fe
