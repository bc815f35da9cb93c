#include "subsystems/fe/plastic_hex8.h"

#include "subsystems/fe/hex8_shape.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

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
using namespace brick;  // the trilinear brick (hex8_shape.h)

// ⅛·h_αa: the hourglass base vectors ξη, ηζ, ζξ, ξηζ at the nodes, over 8.
constexpr double kHourglass[4][8] = {
    {0.125, -0.125, 0.125, -0.125, 0.125, -0.125, 0.125, -0.125},
    {0.125, 0.125, -0.125, -0.125, -0.125, -0.125, 0.125, 0.125},
    {0.125, -0.125, -0.125, 0.125, -0.125, 0.125, 0.125, -0.125},
    {-0.125, 0.125, -0.125, 0.125, 0.125, -0.125, 0.125, -0.125},
};
constexpr double kMaxHourglass = 1.0;

// The element's node positions relative to its node 0. Everything computed
// from them (F, the hourglass sums, corner triples) is invariant under
// translation, and without the element's distance from the origin the
// round-off of F = Σₐ xₐ ⊗ Bₐ stays at that of the element's own size.
void gatherRelative(const std::array<int, 8>& c, const std::vector<Vector3d>& x, NodeArray& xe) {
    const Vector3d x0 = x[c[0]];
    xe[0].setZero();
    for (int a = 1; a < 8; ++a) xe[a] = x[c[a]] - x0;
}

std::string elementPrefix(int e) {
    std::ostringstream os;
    os << "PlasticHex8Block: element " << e;
    return os.str();
}

}  // namespace

PlasticHex8Block::PlasticHex8Block(std::vector<std::array<int, 8>> connectivity, const std::vector<Vector3d>& X,
                                   const ElastoPlastic& material, double hourglass)
    : conn_(std::move(connectivity)),
      material_(material),
      hourglass_(hourglass),
      node_count_(static_cast<int>(X.size())) {
    if (!(hourglass >= 0.0 && hourglass <= kMaxHourglass)) {
        std::ostringstream os;
        os << "PlasticHex8Block: hourglass coefficient = " << hourglass << " is not in [0, " << kMaxHourglass << "]";
        throw std::invalid_argument(os.str());
    }
    const std::size_t n = conn_.size();
    data_.resize(n);
    points_.assign(n, ElastoPlasticPoint{});
    eq_strain_.assign(n, 0.0);
    scale_.assign(n, 1.0);
    cauchy_.assign(n, Matrix3d::Zero());
    const NaturalTables& t = naturalTables();
    const double dilatational = material_.lameLambda() + 2.0 * material_.shearModulus();  // λ + 2G

    for (std::size_t ei = 0; ei < n; ++ei) {
        const int e = static_cast<int>(ei);
        const std::array<int, 8>& c = conn_[ei];
        for (int a = 0; a < 8; ++a) {
            if (c[a] < 0 || c[a] >= node_count_) {
                std::ostringstream os;
                os << elementPrefix(e) << ": local node " << a << " is node index " << c[a] << ", outside the "
                   << node_count_ << " reference nodes";
                throw std::invalid_argument(os.str());
            }
        }
        NodeArray Xe;
        gatherRelative(c, X, Xe);

        double longest = 0.0;
        for (const auto& edge : kEdges) longest = std::max(longest, (Xe[edge[1]] - Xe[edge[0]]).norm());
        const double half = 0.5 * longest;
        const double min_det = kMinScaledJacobian * half * half * half;
        auto check = [&](double det, const char* where, int which) {
            if (det > min_det && longest > 0.0 && std::isfinite(det)) return;
            std::ostringstream os;
            os << elementPrefix(e) << " is inverted or degenerate: det(dX/dxi) = " << det << " m^3 at " << where
               << ' ' << which << " (global node " << c[which] << "), must be > " << kMinScaledJacobian
               << "*(l/2)^3 = " << min_det << " m^3 with l = " << longest
               << " m its longest edge; node order: 0-3 at zeta = -1 counter-clockwise about +zeta, 4-7 above them";
            throw std::invalid_argument(os.str());
        };
        for (int a = 0; a < 8; ++a) check(gradientOf(Xe, t.grad_corner[a]).determinant(), "corner", a);

        ElementData& d = data_[ei];
        d.X_rel = Xe;
        std::array<Matrix3d, 8> J0;
        std::array<double, 8> w;
        double vol = 0.0;
        for (int g = 0; g < 8; ++g) {
            J0[g] = gradientOf(Xe, t.grad_gp[g]);
            w[g] = J0[g].determinant();  // Gauss weight 1 times det(∂X/∂ξ)
            check(w[g], "the Gauss point next to corner", g);
            vol += w[g];
        }
        d.vol = vol;
        d.B.fill(Vector3d::Zero());
        for (int g = 0; g < 8; ++g) {
            const Matrix3d inv_t = J0[g].inverse().transpose();
            for (int a = 0; a < 8; ++a) d.B[a] += (w[g] / vol) * (inv_t * t.grad_gp[g][a]);
        }
        double sum_b2 = 0.0;
        for (int a = 0; a < 8; ++a) {
            double s = 0.0;
            for (int g = 0; g < 8; ++g) s += t.shape_gp[g][a] * w[g];
            d.node_volume[a] = s;
            d.inv_corner_det0[a] = 1.0 / cornerTriple(Xe, a);
            sum_b2 += d.B[a].squaredNorm();
        }
        for (int alpha = 0; alpha < 4; ++alpha) {
            Vector3d hX = Vector3d::Zero();
            for (int a = 0; a < 8; ++a) hX += kHourglass[alpha][a] * Xe[a];
            d.h[alpha] = hX;
        }
        // c_e = κ(λ + 2G)V₀/ℓ_e² with ℓ_e² = 1/(2Σₐ|Bₐ|²) (header comment).
        d.c_hg = hourglass_ * dilatational * vol * 2.0 * sum_b2;
    }
    // The kernels' groups; the lanes past the last element repeat it.
    groups_.resize((n + detail::kLanes - 1) / detail::kLanes);
    for (std::size_t slot = 0; slot < groups_.size() * detail::kLanes; ++slot) {
        const std::size_t e = std::min(slot, n - 1);
        const ElementData& d = data_[e];
        detail::PlasticHex8Data<detail::Pack>& g = groups_[slot / detail::kLanes];
        const int l = static_cast<int>(slot % detail::kLanes);
        for (int a = 0; a < 8; ++a) {
            for (int i = 0; i < 3; ++i) {
                g.X_rel[i][a][l] = d.X_rel[a][i];
                g.grad[i][a][l] = d.B[a][i];
            }
            // The kernel's edges run from ξ = −1 to +1; those leaving corner a
            // are −sᵢ times them: the sign −s₀s₁s₂ (hex8.cpp).
            g.inv_det0[a][l] = -(kSign[a][0] * kSign[a][1] * kSign[a][2]) * d.inv_corner_det0[a];
        }
        for (int i = 0; i < 3; ++i)
            for (int alpha = 0; alpha < 4; ++alpha) g.h[i][alpha][l] = d.h[alpha][i];
        g.vol[l] = d.vol;
        g.c_hg[l] = d.c_hg;
    }
    fallback_.assign(n, 0);
}

void PlasticHex8Block::checkSize(std::size_t size, std::size_t expected, const char* what) const {
    if (size == expected) return;
    std::ostringstream os;
    os << "PlasticHex8Block: " << what << " has " << size << " entries, expected " << expected;
    throw std::invalid_argument(os.str());
}

void PlasticHex8Block::checkForceArguments(const std::vector<Vector3d>& x, const std::vector<Vector3d>& v,
                                           double beta, const std::vector<Vector3d>& f_int) const {
    const std::size_t nodes = static_cast<std::size_t>(node_count_);
    checkSize(x.size(), nodes, "x");
    checkSize(f_int.size(), nodes, "f_int");
    if (!(beta >= 0.0)) {
        std::ostringstream os;
        os << "PlasticHex8Block: damping beta = " << beta << " s is not >= 0";
        throw std::invalid_argument(os.str());
    }
    if (beta > 0.0) checkSize(v.size(), nodes, "v");
}

// The history and the Cauchy stresses as the kernels read and write them:
// 10 and 9 doubles per element (kernels.h).
static_assert(sizeof(ElastoPlasticPoint) == 10 * sizeof(double) && sizeof(Matrix3d) == 9 * sizeof(double),
              "the pin kernels' layout of the history and the stresses");

PlasticForceResult PlasticHex8Block::computeForces(const std::vector<Vector3d>& x, const std::vector<Vector3d>& v,
                                                   double beta, std::vector<Vector3d>& f_int) {
    checkForceArguments(x, v, beta, f_int);
    const int n = elementCount();
    PlasticForceResult r;
    fallbacks_ = 0;
    if (n == 0) return r;
    const double lambda = material_.lameLambda();
    const double G = material_.shearModulus();
    detail::PlasticHex8Job job{};
    job.elements = n;
    job.conn = conn_[0].data();
    job.data = groups_.data();
    job.material = detail::ElastoPlasticConstants{G,
                                                  lambda,
                                                  material_.params().yield,
                                                  material_.hardeningCoefficient(),
                                                  material_.hardeningExponent(),
                                                  material_.params().poisson_ratio,
                                                  ElastoPlastic::kSeriesLimit};
    job.beta = beta;
    job.two_G_beta = 2.0 * G * beta;
    job.lambda_beta = lambda * beta;
    job.scale = scale_.data();
    job.history = points_[0].Cp_inv.data();
    job.cauchy = cauchy_[0].data();
    job.eq_strain = eq_strain_.data();
    job.fallback = fallback_.data();
    job.x = x[0].data();
    job.v = beta > 0.0 ? v[0].data() : nullptr;
    job.f = f_int[0].data();
    detail::PlasticHex8Totals t{0.0, 0.0, std::numeric_limits<double>::infinity(), -1, 0.0, -1, 0};
    detail::activeKernels().plastic_hex8(job, t);
    r.elastic_energy = t.elastic_energy;
    r.hourglass_energy = t.hourglass_energy;
    r.min_det_F = t.min_det_F;
    r.min_det_F_element = t.min_det_F_element;
    r.max_equivalent_strain = t.max_equivalent_strain;
    r.max_equivalent_strain_element = t.max_equivalent_strain_element;
    fallbacks_ = t.fallbacks;
    if (t.fallbacks > 0) {
        for (int e = 0; e < n; ++e) {
            if (!fallback_[e]) continue;
            fallback_[e] = 0;
            evaluateElement(e, x, v, beta, f_int, r);
        }
    }
    return r;
}

PlasticForceResult PlasticHex8Block::computeForcesScalar(const std::vector<Vector3d>& x,
                                                         const std::vector<Vector3d>& v, double beta,
                                                         std::vector<Vector3d>& f_int) {
    checkForceArguments(x, v, beta, f_int);
    PlasticForceResult r;
    for (int e = 0; e < elementCount(); ++e) evaluateElement(e, x, v, beta, f_int, r);
    return r;
}

void PlasticHex8Block::evaluateElement(int e, const std::vector<Vector3d>& x, const std::vector<Vector3d>& v,
                                       double beta, std::vector<Vector3d>& f_int, PlasticForceResult& r) {
    const double s = scale_[e];
    if (s == 0.0) return;  // eliminated: may fold freely
    const bool viscous = beta > 0.0;
    const double lambda = material_.lameLambda();
    const double G = material_.shearModulus();
    const double nu = material_.params().poisson_ratio;
    const double inv_4G = 0.25 / G;
    const double lambda_over_3K = lambda / (3.0 * lambda + 2.0 * G);
    const double lambda_beta = lambda * beta, two_G_beta = 2.0 * G * beta;
    NodeArray xe;
    NodeArray ve;
    const ElementData& d = data_[e];
    const std::array<int, 8>& c = conn_[e];
    gatherRelative(c, x, xe);
    // F = 1 + Σₐ uₐ ⊗ Bₐ with the displacements uₐ relative to node 0
    // (Σₐ Xₐ ⊗ Bₐ = 1): round-off relative to the strain, not to 1, which
    // matters for a metal's elastic strains of 1e-3.
    NodeArray u;
    for (int a = 0; a < 8; ++a) u[a] = xe[a] - d.X_rel[a];
    const Matrix3d H = gradientOf(u, d.B);
    const Matrix3d F = Matrix3d::Identity() + H;
    const double J = F.determinant();
    double min_det = J;
    for (int a = 0; a < 8; ++a) min_det = std::min(min_det, cornerTriple(xe, a) * d.inv_corner_det0[a]);
    if (min_det < r.min_det_F || r.min_det_F_element < 0) {
        r.min_det_F = min_det;
        r.min_det_F_element = e;
    }
    if (!(J > 0.0)) {
        std::ostringstream os;
        os << elementPrefix(e) << " is inverted at its centre: det F = " << J
           << " is not > 0 (eliminate it with stress scale 0 or stop the run)";
        throw std::domain_error(os.str());
    }

    Matrix3d tau = material_.kirchhoffStress(F, points_[e]);
    cauchy_[e] = tau / J;
    const double tr_tau = tau.trace();
    // Hencky W = ½λ(tr εₑ)² + G·εₑ:εₑ from τ = λ·tr(εₑ)·1 + 2G·εₑ.
    const double W = (tau.squaredNorm() - lambda_over_3K * tr_tau * tr_tau) * inv_4G;
    const double eq = ElastoPlastic::equivalentLogStrain(F, nu);
    eq_strain_[e] = eq;
    if (eq > r.max_equivalent_strain || r.max_equivalent_strain_element < 0) {
        r.max_equivalent_strain = eq;
        r.max_equivalent_strain_element = e;
    }

    const Matrix3d F_inv = F.inverse();
    if (viscous) {
        // J·σ_v, σ_v = β(λ·tr(D)·1 + 2G·D), D = sym(Ḟ·F⁻¹).
        gather(c, v, ve);
        const Matrix3d F_dot = gradientOf(ve, d.B);
        const Matrix3d L = F_dot * F_inv;
        const Matrix3d D = 0.5 * (L + L.transpose());
        tau.noalias() += (J * two_G_beta) * D;
        tau.diagonal().array() += J * lambda_beta * D.trace();
    }
    Matrix3d M = d.vol * tau * F_inv.transpose();  // V₀·P

    // Hourglass. γ_α vanishes on X, so q_α = Σₐγ_αa·uₐ = ⅛Σₐh_αa·uₐ − H·h_α
    // (γ_αa = ⅛h_αa − h_α·Bₐ), and Σ_α[γ_αa·w_α − (w_α ⊗ Q_α)·Bₐ]
    // = Σ_α[⅛h_αa·w_α − (w_α ⊗ (Q_α + h_α))·Bₐ].
    double U_hg = 0.0;
    std::array<Vector3d, 4> w;
    if (d.c_hg > 0.0) {
        for (int alpha = 0; alpha < 4; ++alpha) {
            Vector3d q = -(H * d.h[alpha]);
            for (int a = 1; a < 8; ++a) q += kHourglass[alpha][a] * u[a];
            const Vector3d Q = F_inv * q;
            U_hg += 0.5 * d.c_hg * Q.squaredNorm();
            w[alpha].noalias() = F_inv.transpose() * (d.c_hg * Q);
            M.noalias() -= w[alpha] * (Q + d.h[alpha]).transpose();
        }
    } else {
        w.fill(Vector3d::Zero());
    }
    for (int a = 0; a < 8; ++a) {
        Vector3d f = M * d.B[a];
        for (int alpha = 0; alpha < 4; ++alpha) f += kHourglass[alpha][a] * w[alpha];
        f_int[c[a]] += s * f;
    }
    r.hourglass_energy += s * U_hg;
    r.elastic_energy += s * (d.vol * W + U_hg);
}

void PlasticHex8Block::setStressScale(int e, double s) {
    if (e < 0 || e >= elementCount()) {
        std::ostringstream os;
        os << "PlasticHex8Block: element " << e << " is not in [0, " << elementCount() << ")";
        throw std::invalid_argument(os.str());
    }
    if (!(s >= 0.0 && s <= 1.0)) {
        std::ostringstream os;
        os << elementPrefix(e) << ": stress scale " << s << " is not in [0, 1]";
        throw std::invalid_argument(os.str());
    }
    scale_[e] = s;
}

void PlasticHex8Block::accumulateLumpedMasses(const std::vector<double>& density_per_element,
                                              std::vector<double>& m) const {
    checkSize(density_per_element.size(), conn_.size(), "density_per_element");
    checkSize(m.size(), static_cast<std::size_t>(node_count_), "m");
    for (std::size_t e = 0; e < conn_.size(); ++e) {
        const double rho = density_per_element[e];
        if (!(rho > 0.0 && std::isfinite(rho))) {
            std::ostringstream os;
            os << elementPrefix(static_cast<int>(e)) << ": density = " << rho << " kg/m^3 is not > 0";
            throw std::invalid_argument(os.str());
        }
    }
    for (std::size_t e = 0; e < conn_.size(); ++e)
        for (int a = 0; a < 8; ++a) m[conn_[e][a]] += density_per_element[e] * data_[e].node_volume[a];
}

double PlasticHex8Block::characteristicLength(int e, const std::vector<Vector3d>& x) const {
    checkSize(x.size(), static_cast<std::size_t>(node_count_), "x");
    NodeArray xe;
    gatherRelative(conn_[e], x, xe);
    return brick::characteristicLength(xe);
}

Matrix3d PlasticHex8Block::meanDeformationGradient(int e, const std::vector<Vector3d>& x) const {
    checkSize(x.size(), static_cast<std::size_t>(node_count_), "x");
    NodeArray u;
    gatherRelative(conn_[e], x, u);
    for (int a = 0; a < 8; ++a) u[a] -= data_[e].X_rel[a];
    return Matrix3d::Identity() + gradientOf(u, data_[e].B);  // as computeForces
}

}  // namespace catapult::fe
