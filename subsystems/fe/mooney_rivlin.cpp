#include "subsystems/fe/mooney_rivlin.h"

#include <Eigen/LU>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace catapult::fe {
namespace {

std::string describe(const char* what, double value, const char* unit, const char* allowed) {
    std::ostringstream os;
    os << "MooneyRivlin: " << what << " = " << value << unit << " is not " << allowed;
    return os.str();
}

// Cofactor matrix of a symmetric 3×3 matrix (cof C = det C · C⁻¹, itself
// symmetric); avoids the division of an inverse, and its trace is II.
Eigen::Matrix3d symmetricCofactor(const Eigen::Matrix3d& C) {
    Eigen::Matrix3d cof;
    cof(0, 0) = C(1, 1) * C(2, 2) - C(1, 2) * C(1, 2);
    cof(1, 1) = C(0, 0) * C(2, 2) - C(0, 2) * C(0, 2);
    cof(2, 2) = C(0, 0) * C(1, 1) - C(0, 1) * C(0, 1);
    cof(0, 1) = C(0, 2) * C(1, 2) - C(0, 1) * C(2, 2);
    cof(0, 2) = C(0, 1) * C(1, 2) - C(0, 2) * C(1, 1);
    cof(1, 2) = C(0, 1) * C(0, 2) - C(0, 0) * C(1, 2);
    cof(1, 0) = cof(0, 1);
    cof(2, 0) = cof(0, 2);
    cof(2, 1) = cof(1, 2);
    return cof;
}

}  // namespace

MooneyRivlin::MooneyRivlin(const MooneyRivlinParams& p) : p_(p) {
    // Written as !(x > 0) so that NaN is rejected too.
    if (!(p.A + p.B > 0.0) || !std::isfinite(p.A + p.B))
        throw std::invalid_argument(describe("A + B", p.A + p.B, " Pa",
                                             "> 0 (the shear modulus 2(A + B) must be positive)"));
    if (!(p.nu >= 0.0 && p.nu < 0.5))
        throw std::invalid_argument(describe("nu", p.nu, "",
                                             "in [0, 0.5) (0.5 would make D and the bulk modulus infinite)"));
    if (!(p.density > 0.0) || !std::isfinite(p.density))
        throw std::invalid_argument(describe("density", p.density, " kg/m^3", "> 0"));

    c_ = 0.5 * p.A + p.B;
    d_ = (p.A * (5.0 * p.nu - 2.0) + p.B * (11.0 * p.nu - 5.0)) / (2.0 * (1.0 - 2.0 * p.nu));
    g_ = 2.0 * (p.A + p.B);
    k_ = 2.0 * g_ * (1.0 + p.nu) / (3.0 * (1.0 - 2.0 * p.nu));
    wave_speed_ = std::sqrt((k_ + 4.0 * g_ / 3.0) / p.density);
}

double MooneyRivlin::energyAndStress(const Eigen::Matrix3d& C, Eigen::Matrix3d& S) const {
    const Eigen::Matrix3d cof = symmetricCofactor(C);
    const double I1 = C.trace();
    const double I2 = cof.trace();
    const double I3 = C(0, 0) * cof(0, 0) + C(0, 1) * cof(0, 1) + C(0, 2) * cof(0, 2);
    const double inv_I3 = 1.0 / I3;
    const double inv_I3_sq = inv_I3 * inv_I3;

    // ∂W/∂III = −2C·III⁻³ + 2D(III − 1); S gets 2·∂W/∂III·∂III/∂C = 2·∂W/∂III·cof C.
    const double vol = -4.0 * c_ * inv_I3_sq * inv_I3 + 4.0 * d_ * (I3 - 1.0);
    S.noalias() = vol * cof - (2.0 * p_.B) * C;
    const double diag = 2.0 * p_.A + 2.0 * p_.B * I1;
    S(0, 0) += diag;
    S(1, 1) += diag;
    S(2, 2) += diag;

    const double dI3 = I3 - 1.0;
    return p_.A * (I1 - 3.0) + p_.B * (I2 - 3.0) + c_ * (inv_I3_sq - 1.0) + d_ * dI3 * dI3;
}

double MooneyRivlin::energyDensity(const Eigen::Matrix3d& C) const {
    Eigen::Matrix3d S;
    return energyAndStress(C, S);
}

Eigen::Matrix3d MooneyRivlin::secondPiolaKirchhoff(const Eigen::Matrix3d& C) const {
    Eigen::Matrix3d S;
    energyAndStress(C, S);
    return S;
}

Eigen::Matrix3d MooneyRivlin::firstPiolaKirchhoff(const Eigen::Matrix3d& F) const {
    const Eigen::Matrix3d C = F.transpose() * F;
    Eigen::Matrix3d S;
    energyAndStress(C, S);
    return F * S;
}

Eigen::Matrix3d MooneyRivlin::cauchyStress(const Eigen::Matrix3d& F) const {
    const double J = F.determinant();
    if (!(J > 0.0)) {
        std::ostringstream os;
        os << "MooneyRivlin::cauchyStress: det F = " << J << " is not > 0 (inverted material)";
        throw std::invalid_argument(os.str());
    }
    const Eigen::Matrix3d C = F.transpose() * F;
    Eigen::Matrix3d S;
    energyAndStress(C, S);
    return (F * S * F.transpose()) / J;
}

}  // namespace catapult::fe
