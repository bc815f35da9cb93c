#pragma once
// Test helpers shared by the mesh tests: measures of a trilinear hexahedron
// computed by hand from its corners (independent of the FE engine's own).
#include <array>
#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

namespace catapult::fe::test_meshes {

// Local corner signs (ξ, η, ζ) of the FE engine's hexahedron numbering.
constexpr int kSign[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                             {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};

inline int cornerWithSigns(int sx, int sy, int sz) {
    for (int a = 0; a < 8; ++a)
        if (kSign[a][0] == sx && kSign[a][1] == sy && kSign[a][2] == sz) return a;
    return -1;
}

// At a corner of a trilinear hexahedron ∂X/∂ξ is half the ξ-edge through that
// corner, so det J = det[e_ξ, e_η, e_ζ]/8 with the edges taken from − to +.
// Also the scaled Jacobian det[e_ξ, e_η, e_ζ]/(|e_ξ||e_η||e_ζ|).
struct Corner {
    double det, scaled;
};
inline std::vector<Corner> cornerJacobians(const std::vector<Eigen::Vector3d>& x, const std::array<int, 8>& h) {
    std::vector<Corner> out;
    for (int a = 0; a < 8; ++a) {
        const int sx = kSign[a][0], sy = kSign[a][1], sz = kSign[a][2];
        Eigen::Matrix3d E;
        E.col(0) = x[h[cornerWithSigns(1, sy, sz)]] - x[h[cornerWithSigns(-1, sy, sz)]];
        E.col(1) = x[h[cornerWithSigns(sx, 1, sz)]] - x[h[cornerWithSigns(sx, -1, sz)]];
        E.col(2) = x[h[cornerWithSigns(sx, sy, 1)]] - x[h[cornerWithSigns(sx, sy, -1)]];
        const double d = E.determinant();
        out.push_back({d / 8.0, d / (E.col(0).norm() * E.col(1).norm() * E.col(2).norm())});
    }
    return out;
}

// Volume of a trilinear hexahedron: det J is of degree ≤ 2 in each local
// coordinate, so 2×2×2 Gauss points integrate it exactly.
inline double hexVolume(const std::vector<Eigen::Vector3d>& x, const std::array<int, 8>& h) {
    const double g = 1.0 / std::sqrt(3.0);
    double v = 0;
    for (double xi : {-g, g})
        for (double eta : {-g, g})
            for (double zeta : {-g, g}) {
                Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
                for (int a = 0; a < 8; ++a) {
                    const double fx = 1 + kSign[a][0] * xi, fy = 1 + kSign[a][1] * eta,
                                 fz = 1 + kSign[a][2] * zeta;
                    J.col(0) += x[h[a]] * (kSign[a][0] * fy * fz / 8);
                    J.col(1) += x[h[a]] * (kSign[a][1] * fx * fz / 8);
                    J.col(2) += x[h[a]] * (kSign[a][2] * fx * fy / 8);
                }
                v += J.determinant();
            }
    return v;
}

}  // namespace catapult::fe::test_meshes
