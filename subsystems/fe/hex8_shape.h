#pragma once
/// The trilinear brick both element blocks share (hex8.h's node numbering):
/// natural coordinates of the nodes, shape functions and their natural
/// gradients, the tables of them at the 2×2×2 Gauss points, the centre and
/// the corners, and the per-element node gathers. Internal to the FE engine.
#include <array>
#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace catapult::fe::brick {

using NodeArray = std::array<Eigen::Vector3d, 8>;

// Natural coordinates of the nodes (the numbering of hex8.h); Gauss point g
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

inline double shape(int a, const Eigen::Vector3d& xi) {
    return 0.125 * (1.0 + kSign[a][0] * xi[0]) * (1.0 + kSign[a][1] * xi[1]) * (1.0 + kSign[a][2] * xi[2]);
}

inline Eigen::Vector3d naturalGradient(int a, const Eigen::Vector3d& xi) {
    const double s0 = kSign[a][0], s1 = kSign[a][1], s2 = kSign[a][2];
    const double t0 = 1.0 + s0 * xi[0], t1 = 1.0 + s1 * xi[1], t2 = 1.0 + s2 * xi[2];
    return Eigen::Vector3d(0.125 * s0 * t1 * t2, 0.125 * s1 * t0 * t2, 0.125 * s2 * t0 * t1);
}

// Shape-function values and natural gradients at the Gauss points, the
// centre and the corners; the same for every element.
struct NaturalTables {
    std::array<std::array<Eigen::Vector3d, 8>, 8> grad_gp;      // [g][a]
    std::array<std::array<double, 8>, 8> shape_gp;              // [g][a]
    std::array<Eigen::Vector3d, 8> grad_centre;                 // [a]
    std::array<std::array<Eigen::Vector3d, 8>, 8> grad_corner;  // [corner][a]
};

inline const NaturalTables& naturalTables() {
    static const NaturalTables tables = [] {
        NaturalTables t;
        const double r = 1.0 / std::sqrt(3.0);
        for (int g = 0; g < 8; ++g) {
            const Eigen::Vector3d xi_gp(r * kSign[g][0], r * kSign[g][1], r * kSign[g][2]);
            const Eigen::Vector3d xi_node(kSign[g][0], kSign[g][1], kSign[g][2]);
            for (int a = 0; a < 8; ++a) {
                t.grad_gp[g][a] = naturalGradient(a, xi_gp);
                t.shape_gp[g][a] = shape(a, xi_gp);
                t.grad_corner[g][a] = naturalGradient(a, xi_node);
            }
        }
        for (int a = 0; a < 8; ++a) t.grad_centre[a] = naturalGradient(a, Eigen::Vector3d::Zero());
        return t;
    }();
    return tables;
}

inline void gather(const std::array<int, 8>& c, const std::vector<Eigen::Vector3d>& x, NodeArray& xe) {
    for (int a = 0; a < 8; ++a) xe[a] = x[c[a]];
}

// Σₐ xₐ ⊗ gₐ: F from nodal positions and gradients, or ∂x/∂ξ from natural ones.
inline Eigen::Matrix3d gradientOf(const NodeArray& xe, const std::array<Eigen::Vector3d, 8>& grad) {
    Eigen::Matrix3d F = Eigen::Matrix3d::Zero();
    for (int a = 0; a < 8; ++a) F.noalias() += xe[a] * grad[a].transpose();
    return F;
}

// Triple product of the three edges leaving corner a: det(∂x/∂ξ) at that
// corner up to a sign and a factor ⅛ that cancel in det F = det(∂x/∂ξ)/det(∂X/∂ξ).
inline double cornerTriple(const NodeArray& xe, int a) {
    const Eigen::Vector3d e0 = xe[kNeighbourXi[a]] - xe[a];
    const Eigen::Vector3d e1 = xe[kNeighbourEta[a]] - xe[a];
    const Eigen::Vector3d e2 = xe[kNeighbourZeta[a]] - xe[a];
    return e0.dot(e1.cross(e2));
}

// cof F = det F · F⁻ᵀ, columns f₁×f₂, f₂×f₀, f₀×f₁ of the columns fᵢ of F.
inline Eigen::Matrix3d cofactor(const Eigen::Matrix3d& F) {
    Eigen::Matrix3d cof;
    cof.col(0) = F.col(1).cross(F.col(2));
    cof.col(1) = F.col(2).cross(F.col(0));
    cof.col(2) = F.col(0).cross(F.col(1));
    return cof;
}

// The element's characteristic length for Eq. 5 in the configuration xe,
// L = v/√(2·Σₐ|∫∇ₓNₐ dv|²) (hex8.h, Hex8Block::characteristicLength):
// ∫∇ₓNₐ dv = Σ_g cof(∂x/∂ξ)_g·∂Nₐ/∂ξ(g) and v = Σ_g det(∂x/∂ξ)_g, both exact
// with 2×2×2 Gauss points for the trilinear shape.
inline double characteristicLength(const NodeArray& xe) {
    const NaturalTables& t = naturalTables();
    std::array<Eigen::Vector3d, 8> grad_integral;
    grad_integral.fill(Eigen::Vector3d::Zero());
    double v = 0.0;
    for (int g = 0; g < 8; ++g) {
        const Eigen::Matrix3d Jx = gradientOf(xe, t.grad_gp[g]);
        const Eigen::Matrix3d cof = cofactor(Jx);
        v += Jx.col(0).dot(cof.col(0));
        for (int a = 0; a < 8; ++a) grad_integral[a].noalias() += cof * t.grad_gp[g][a];
    }
    double sum = 0.0;
    for (const Eigen::Vector3d& b : grad_integral) sum += b.squaredNorm();
    return v / std::sqrt(2.0 * sum);
}

}  // namespace catapult::fe::brick
