#pragma once
// Test helpers shared by the element-block tests: a structured box of
// hexahedra (hex8.h numbering), deterministic distortion, affine maps.
#include <array>
#include <cmath>
#include <vector>

#include <Eigen/Core>

namespace catapult::fe::test_meshes {

using Nodes = std::vector<Eigen::Vector3d>;

// A structured box mesh, node (i, j, k) at index i + (nx+1)(j + (ny+1)k).
struct Mesh {
    int nx = 0, ny = 0, nz = 0;
    Nodes X;
    std::vector<std::array<int, 8>> conn;
    std::vector<bool> boundary;
    int id(int i, int j, int k) const { return i + (nx + 1) * (j + (ny + 1) * k); }
};

inline Mesh boxMesh(int nx, int ny, int nz, const Eigen::Vector3d& size,
                    const Eigen::Vector3d& origin = Eigen::Vector3d::Zero()) {
    Mesh m;
    m.nx = nx;
    m.ny = ny;
    m.nz = nz;
    for (int k = 0; k <= nz; ++k)
        for (int j = 0; j <= ny; ++j)
            for (int i = 0; i <= nx; ++i) {
                m.X.push_back(origin + Eigen::Vector3d(size.x() * i / nx, size.y() * j / ny, size.z() * k / nz));
                m.boundary.push_back(i == 0 || i == nx || j == 0 || j == ny || k == 0 || k == nz);
            }
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                m.conn.push_back({m.id(i, j, k), m.id(i + 1, j, k), m.id(i + 1, j + 1, k), m.id(i, j + 1, k),
                                  m.id(i, j, k + 1), m.id(i + 1, j, k + 1), m.id(i + 1, j + 1, k + 1),
                                  m.id(i, j + 1, k + 1)});
    return m;
}

// Deterministic irregular offsets in [−1, 1]³, different for every node.
inline Eigen::Vector3d wobble(int i) {
    return Eigen::Vector3d(std::sin(12.9898 * i + 1.0), std::sin(78.233 * i + 2.0), std::sin(37.719 * i + 3.0));
}

// Moves nodes by up to `amplitude` in each direction (all, or interior only).
inline void distort(Mesh& m, double amplitude, bool interior_only) {
    for (std::size_t i = 0; i < m.X.size(); ++i)
        if (!interior_only || !m.boundary[i]) m.X[i] += amplitude * wobble(static_cast<int>(i));
}

// x = F·X + c for every node.
inline Nodes mapped(const Nodes& X, const Eigen::Matrix3d& F, const Eigen::Vector3d& c = Eigen::Vector3d::Zero()) {
    Nodes x;
    for (const Eigen::Vector3d& p : X) x.push_back(F * p + c);
    return x;
}

}  // namespace catapult::fe::test_meshes
