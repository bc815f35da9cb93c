#include "subsystems/fe/hex8.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace catapult::fe {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

// Natural coordinates of the nodes (the numbering of the header); Gauss point g
// of the 2×2×2 rule sits at kSign[g]/√3, next to node g.
constexpr int kSign[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                             {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
// The neighbour of node a along ξ, η and ζ (the node whose natural coordinates
// differ from a's in that one direction).
constexpr int kNeighbourXi[8] = {1, 0, 3, 2, 5, 4, 7, 6};
constexpr int kNeighbourEta[8] = {3, 2, 1, 0, 7, 6, 5, 4};
constexpr int kNeighbourZeta[8] = {4, 5, 6, 7, 0, 1, 2, 3};
constexpr int kEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                               {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
// Below this det(∂X/∂ξ)/(ℓ/2)³ an element is degenerate (1 for a cube).
constexpr double kMinScaledJacobian = 1e-6;

double shape(int a, const Vector3d& xi) {
    return 0.125 * (1.0 + kSign[a][0] * xi[0]) * (1.0 + kSign[a][1] * xi[1]) *
           (1.0 + kSign[a][2] * xi[2]);
}

Vector3d naturalGradient(int a, const Vector3d& xi) {
    const double s0 = kSign[a][0], s1 = kSign[a][1], s2 = kSign[a][2];
    const double t0 = 1.0 + s0 * xi[0], t1 = 1.0 + s1 * xi[1], t2 = 1.0 + s2 * xi[2];
    return Vector3d(0.125 * s0 * t1 * t2, 0.125 * s1 * t0 * t2, 0.125 * s2 * t0 * t1);
}

// Shape-function values and natural gradients at the Gauss points and the
// centre; the same for every element.
struct NaturalTables {
    std::array<std::array<Vector3d, 8>, 8> grad_gp;  // [g][a]
    std::array<std::array<double, 8>, 8> shape_gp;   // [g][a]
    std::array<Vector3d, 8> grad_centre;             // [a]
    std::array<std::array<Vector3d, 8>, 8> grad_corner;  // [corner][a]
};

const NaturalTables& naturalTables() {
    static const NaturalTables tables = [] {
        NaturalTables t;
        const double r = 1.0 / std::sqrt(3.0);
        for (int g = 0; g < 8; ++g) {
            const Vector3d xi_gp(r * kSign[g][0], r * kSign[g][1], r * kSign[g][2]);
            const Vector3d xi_node(kSign[g][0], kSign[g][1], kSign[g][2]);
            for (int a = 0; a < 8; ++a) {
                t.grad_gp[g][a] = naturalGradient(a, xi_gp);
                t.shape_gp[g][a] = shape(a, xi_gp);
                t.grad_corner[g][a] = naturalGradient(a, xi_node);
            }
        }
        for (int a = 0; a < 8; ++a) t.grad_centre[a] = naturalGradient(a, Vector3d::Zero());
        return t;
    }();
    return tables;
}

using NodeArray = std::array<Vector3d, 8>;

void gather(const std::array<int, 8>& c, const std::vector<Vector3d>& x, NodeArray& xe) {
    for (int a = 0; a < 8; ++a) xe[a] = x[c[a]];
}

void scatterAdd(const std::array<int, 8>& c, const NodeArray& fe, std::vector<Vector3d>& f) {
    for (int a = 0; a < 8; ++a) f[c[a]] += fe[a];
}

// Σₐ xₐ ⊗ gₐ: F from nodal positions and gradients, or ∂x/∂ξ from natural ones.
Matrix3d gradientOf(const NodeArray& xe, const std::array<Vector3d, 8>& grad) {
    Matrix3d F = Matrix3d::Zero();
    for (int a = 0; a < 8; ++a) F.noalias() += xe[a] * grad[a].transpose();
    return F;
}

// cof F = det F · F⁻ᵀ, columns f₁×f₂, f₂×f₀, f₀×f₁ of the columns fᵢ of F.
Matrix3d cofactor(const Matrix3d& F) {
    Matrix3d cof;
    cof.col(0) = F.col(1).cross(F.col(2));
    cof.col(1) = F.col(2).cross(F.col(0));
    cof.col(2) = F.col(0).cross(F.col(1));
    return cof;
}

// Triple product of the three edges leaving corner a: det(∂x/∂ξ) at that
// corner up to a sign and a factor ⅛ that cancel in det F = det(∂x/∂ξ)/det(∂X/∂ξ).
double cornerTriple(const NodeArray& xe, int a) {
    const Vector3d e0 = xe[kNeighbourXi[a]] - xe[a];
    const Vector3d e1 = xe[kNeighbourEta[a]] - xe[a];
    const Vector3d e2 = xe[kNeighbourZeta[a]] - xe[a];
    return e0.dot(e1.cross(e2));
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

// Hourglass energy of one element and its gradient, from the mode amplitudes
// Q̃_α (reference, in the element's axes; α = 0, 1, 2 the modes ξ₀ξ₁, ξ₁ξ₂,
// ξ₂ξ₀, α = 3 the mode ξ₀ξ₁ξ₂) and the inverse half lengths r. The header
// states the strain groups; grad receives ∂U/∂Q̃_α. Quadratic in Q̃, so grad is
// also K̃·Q̃ (used with rates for the damping).
double hourglassEnergy(const std::array<Vector3d, 4>& Qt, const Vector3d& r,
                       const HourglassModuli& mod, double V, std::array<Vector3d, 4>& grad) {
    for (Vector3d& g : grad) g.setZero();
    const double c_normal = V / 6.0 * mod.plane_stress;
    const double c_shear = V / 6.0 * mod.G;
    const double c_twist = V / 18.0 * mod.E;
    double U = 0.0;
    for (int t = 0; t < 3; ++t) {
        const int tp = (t + 1) % 3;
        const int tm = (t + 2) % 3;
        // Normal strains varying along ξ_t, coupled by ν in plane stress across t.
        const double e1 = Qt[t][tp] * r[tp];
        const double e2 = Qt[tm][tm] * r[tm];
        U += c_normal * (e1 * e1 + 2.0 * mod.nu * e1 * e2 + e2 * e2);
        grad[t][tp] += 2.0 * c_normal * (e1 + mod.nu * e2) * r[tp];
        grad[tm][tm] += 2.0 * c_normal * (e2 + mod.nu * e1) * r[tm];
        // Shear γ between the two other axes, varying along ξ_t (torsion, warping).
        const double g = Qt[tm][tp] * r[tm] + Qt[t][tm] * r[tp];
        U += c_shear * g * g;
        grad[tm][tp] += 2.0 * c_shear * g * r[tm];
        grad[t][tm] += 2.0 * c_shear * g * r[tp];
        // Mode ξ₀ξ₁ξ₂: normal strain along t varying as the product of the others.
        const double e3 = Qt[3][t] * r[t];
        U += c_twist * e3 * e3;
        grad[3][t] += 2.0 * c_twist * e3 * r[t];
    }
    return U;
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
        gamma_.resize(n);
        frame_.resize(n);
        inv_half_length_.resize(n);
    } else {
        grad_gp_.resize(n);
        weight_gp_.resize(n);
    }
    const NaturalTables& t = naturalTables();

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
        // Flanagan–Belytschko hourglass vectors γ_αa = ⅛[h_αa − (Σ_b h_αb·X_b)·Bₐ].
        for (int alpha = 0; alpha < 4; ++alpha) {
            std::array<double, 8> h;
            for (int a = 0; a < 8; ++a) {
                const int s0 = kSign[a][0], s1 = kSign[a][1], s2 = kSign[a][2];
                h[a] = alpha == 0 ? s0 * s1 : alpha == 1 ? s1 * s2 : alpha == 2 ? s2 * s0 : s0 * s1 * s2;
            }
            Vector3d hX = Vector3d::Zero();
            for (int a = 0; a < 8; ++a) hX += h[a] * Xe[a];
            for (int a = 0; a < 8; ++a) gamma_[ei][alpha][a] = 0.125 * (h[a] - hX.dot(B[a]));
        }
        // Element axes and half lengths for the hourglass energy: the rotation
        // closest to the centre's ∂X/∂ξ with unit columns (polar decomposition),
        // and the lengths of those columns.
        const Matrix3d J0 = gradientOf(Xe, t.grad_centre);
        const Vector3d half_lengths = J0.colwise().norm().transpose();
        const Matrix3d directions = J0 * half_lengths.cwiseInverse().asDiagonal();
        const Eigen::JacobiSVD<Matrix3d> svd(directions, Eigen::ComputeFullU | Eigen::ComputeFullV);
        frame_[ei] = svd.matrixU() * svd.matrixV().transpose();
        inv_half_length_[ei] = half_lengths.cwiseInverse();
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
        const HourglassModuli moduli = hourglassModuli(material_);
        for (int e = 0; e < n; ++e) {
            gather(conn_[e], x, xe);
            const std::array<Vector3d, 8>& B = grad_mean_[e];
            const Matrix3d F = gradientOf(xe, B);
            const Matrix3d cof = cofactor(F);
            const double J = F.col(0).dot(cof.col(0));
            const double min_det = std::min(J, minCornerDetF(xe, inv_corner_det0_[e]));
            if (min_det < result.min_det_F) {
                result.min_det_F = min_det;
                result.min_det_F_element = e;
            }
            const double V = vol0_[e];
            const Matrix3d C = F.transpose() * F;
            Matrix3d S;
            double U = V * material_.energyAndStress(C, S);
            Matrix3d M = V * (F * S);

            // Hourglass: Q = F⁻¹q, Q̃ = RᵀQ, w = F⁻ᵀ·R·∂U_hg/∂Q̃ (F⁻¹ = cofᵀ/J).
            const Matrix3d F_inv = cof.transpose() / J;
            const Matrix3d& R = frame_[e];
            std::array<Vector3d, 4> Q;
            std::array<Vector3d, 4> Qt;
            for (int alpha = 0; alpha < 4; ++alpha) {
                const std::array<double, 8>& gam = gamma_[e][alpha];
                Vector3d q = Vector3d::Zero();
                for (int a = 0; a < 8; ++a) q += gam[a] * xe[a];
                Q[alpha].noalias() = F_inv * q;
                Qt[alpha].noalias() = R.transpose() * Q[alpha];
            }
            std::array<Vector3d, 4> dU;
            U += hourglassEnergy(Qt, inv_half_length_[e], moduli, V, dU);
            std::array<Vector3d, 4> w;
            for (int alpha = 0; alpha < 4; ++alpha) {
                w[alpha].noalias() = F_inv.transpose() * (R * dU[alpha]);
                M.noalias() -= w[alpha] * Q[alpha].transpose();
            }
            for (int a = 0; a < 8; ++a) {
                Vector3d f = M * B[a];
                for (int alpha = 0; alpha < 4; ++alpha) f += gamma_[e][alpha][a] * w[alpha];
                fe[a] = f;
            }
            scatterAdd(conn_[e], fe, f_int);
            result.strain_energy += U;
        }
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

void Hex8Block::accumulateDampingForces(const std::vector<Vector3d>& x,
                                        const std::vector<Vector3d>& v, double beta,
                                        std::vector<Vector3d>& f_damp) const {
    checkSize(x.size(), "x");
    checkSize(v.size(), "v");
    checkSize(f_damp.size(), "f_damp");
    if (!(beta >= 0.0)) {
        std::ostringstream os;
        os << "Hex8Block: damping beta = " << beta << " s is not >= 0";
        throw std::invalid_argument(os.str());
    }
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
        const HourglassModuli moduli = hourglassModuli(material_);
        for (int e = 0; e < n; ++e) {
            gather(conn_[e], x, xe);
            gather(conn_[e], v, ve);
            const std::array<Vector3d, 8>& B = grad_mean_[e];
            const Matrix3d F = gradientOf(xe, B);
            const Matrix3d Fdot = gradientOf(ve, B);
            const Matrix3d FtFdot = F.transpose() * Fdot;
            const Matrix3d Edot = 0.5 * (FtFdot + FtFdot.transpose());
            Matrix3d M = vol0_[e] * (F * viscousStress(Edot));
            const Matrix3d F_inv = F.inverse();
            const Matrix3d& R = frame_[e];
            std::array<Vector3d, 4> Q;
            std::array<Vector3d, 4> Qt_dot;
            for (int alpha = 0; alpha < 4; ++alpha) {
                const std::array<double, 8>& gam = gamma_[e][alpha];
                Vector3d q = Vector3d::Zero();
                Vector3d q_dot = Vector3d::Zero();
                for (int a = 0; a < 8; ++a) {
                    q += gam[a] * xe[a];
                    q_dot += gam[a] * ve[a];
                }
                Q[alpha].noalias() = F_inv * q;
                // Q̇ = F⁻¹(q̇ − Ḟ·Q): zero for rigid rotation.
                const Vector3d Q_dot = F_inv * (q_dot - Fdot * Q[alpha]);
                Qt_dot[alpha].noalias() = R.transpose() * Q_dot;
            }
            std::array<Vector3d, 4> KQ_dot;
            hourglassEnergy(Qt_dot, inv_half_length_[e], moduli, vol0_[e], KQ_dot);
            std::array<Vector3d, 4> w;
            for (int alpha = 0; alpha < 4; ++alpha) {
                w[alpha].noalias() = beta * (F_inv.transpose() * (R * KQ_dot[alpha]));
                M.noalias() -= w[alpha] * Q[alpha].transpose();
            }
            for (int a = 0; a < 8; ++a) {
                Vector3d f = M * B[a];
                for (int alpha = 0; alpha < 4; ++alpha) f += gamma_[e][alpha][a] * w[alpha];
                fe[a] = f;
            }
            scatterAdd(conn_[e], fe, f_damp);
        }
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
    // ∫∇ₓNₐ dv = Σ_g cof(∂x/∂ξ)_g·∂Nₐ/∂ξ(g) and v = Σ_g det(∂x/∂ξ)_g, both
    // exact with 2×2×2 Gauss points for the trilinear shape.
    const NaturalTables& t = naturalTables();
    std::array<Vector3d, 8> grad_integral;
    grad_integral.fill(Vector3d::Zero());
    double v = 0.0;
    for (int g = 0; g < 8; ++g) {
        const Matrix3d Jx = gradientOf(xe, t.grad_gp[g]);
        const Matrix3d cof = cofactor(Jx);
        v += Jx.col(0).dot(cof.col(0));
        for (int a = 0; a < 8; ++a) grad_integral[a].noalias() += cof * t.grad_gp[g][a];
    }
    double sum = 0.0;
    for (const Vector3d& b : grad_integral) sum += b.squaredNorm();
    return v / std::sqrt(2.0 * sum);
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

}  // namespace catapult::fe
