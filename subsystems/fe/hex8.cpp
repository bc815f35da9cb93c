#include "subsystems/fe/hex8.h"

#include "subsystems/fe/hex8_shape.h"
#include "subsystems/fe/kernels.h"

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

constexpr int kLanes = detail::kHex8Lanes;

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

// A damping coefficient β must be ≥ 0 (NaN fails).
void checkBeta(double beta) {
    if (beta >= 0.0) return;
    std::ostringstream os;
    os << "Hex8Block: damping beta = " << beta << " s is not >= 0";
    throw std::invalid_argument(os.str());
}

// A one-point pass's job (kernels.h) for the block's data and these arrays.
detail::Hex8Job onePointJob(const std::vector<std::array<int, 8>>& conn,
                            const std::vector<detail::Hex8OnePointData<detail::Hex8Pack>>& data,
                            const MooneyRivlin& material, double beta, const Vector3d* x, const Vector3d* v,
                            Vector3d* f_int, Vector3d* f_damp) {
    const MooneyRivlinParams& mp = material.params();
    detail::Hex8Job job{};
    job.elements = static_cast<int>(conn.size());
    job.conn = conn.empty() ? nullptr : conn.front().data();
    job.data = data.data();
    job.mr = detail::MooneyRivlinConstants{mp.A, mp.B, material.coefficientC(), material.coefficientD()};
    job.nu = mp.nu;
    job.beta = beta;
    job.two_G_beta = 2.0 * material.shearModulus() * beta;
    job.lambda_beta = material.lameLambda() * beta;
    job.x = x ? x->data() : nullptr;
    job.v = v ? v->data() : nullptr;
    job.f_int = f_int ? f_int->data() : nullptr;
    job.f_damp = f_damp ? f_damp->data() : nullptr;
    job.elastic = f_int != nullptr;
    job.damping = f_damp != nullptr;
    return job;
}

// A one-point pass through `pass` (the target in use, or the scalar reference).
Hex8ForceResult runOnePoint(void (*pass)(const detail::Hex8Job&, detail::Hex8Totals&), const detail::Hex8Job& job) {
    detail::Hex8Totals totals{0.0, std::numeric_limits<double>::infinity(), -1};
    pass(job, totals);
    Hex8ForceResult r;
    r.strain_energy = totals.strain_energy;
    r.min_det_F = totals.min_det_F;
    r.min_det_F_element = totals.min_det_F_element;
    return r;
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
        detail::Hex8OnePointData<double> el;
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
            forEachNumber(one_point_[ei / kLanes], el, [l](detail::Hex8Pack& packed, double scalar) { packed[l] = scalar; });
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
        return runOnePoint(detail::activeKernels().hex8,
                           onePointJob(conn_, one_point_, material_, 0.0, x.data(), nullptr, f_int.data(), nullptr));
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
    return runOnePoint(detail::activeKernels().hex8,
                       onePointJob(conn_, one_point_, material_, beta, x.data(), v.data(), f_int.data(), f_damp.data()));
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
        runOnePoint(detail::activeKernels().hex8,
                    onePointJob(conn_, one_point_, material_, beta, x.data(), v.data(), nullptr, f_damp.data()));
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
    return runOnePoint(&hex8Reference, onePointJob(block.conn_, block.one_point_, block.material_, beta, x.data(),
                                                   v.data(), f_int.data(), f_damp.data()));
}

}  // namespace detail

}  // namespace catapult::fe
