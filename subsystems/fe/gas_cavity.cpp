#include "subsystems/fe/gas_cavity.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/Geometry>

namespace catapult::fe {

namespace {

void requireParameter(bool ok, const char* name, double value, const char* allowed) {
    if (!ok) {
        throw std::invalid_argument(std::string("GasCavityParams: ") + name + " = " + std::to_string(value) +
                                    " is not " + allowed);
    }
}

// 6V's share of the faces (see volumeTimesSix in the header):
// (x₁ − o)·(p×q) − ½·p·(b×c) = p·(q×(x₁ − o) − ½·b×c).
double faceVolumesTimesSix(const std::vector<std::array<int, 4>>& faces, const Eigen::Vector3d* xp,
                           const Eigen::Vector3d& o) {
    double six_v = 0.0;
    for (const std::array<int, 4>& q : faces) {
        const Eigen::Vector3d& x1 = xp[q[0]];
        const Eigen::Vector3d& x2 = xp[q[1]];
        const Eigen::Vector3d& x4 = xp[q[3]];
        const Eigen::Vector3d p = xp[q[2]] - x1;
        six_v += p.dot((x4 - x2).cross(x1 - o) - 0.5 * (x2 - x1).cross(x4 - x1));
    }
    return six_v;
}

// Adds s12·12·g_a of every face into out and returns Σ (u + v) over the
// faces (with kSumArea; twice their vector area, m²). Face geometry from x₁:
// the edges b = x₂ − x₁, c = x₄ − x₁ and the diagonal p = x₃ − x₁ (so
// d = x₁ − x₂ + x₃ − x₄ = p − b − c). With u = b×p, v = p×c, w = b×c (twice
// the vector areas of the triangles 123, 134, 124) the header's
// g_a = ¼·b×c + α_a·b×d + β_a·d×c become
//   g₁ = (u + v + w)/12,  g₂ = (2u + v)/12,  g₃ = (2u + 2v − w)/12,  g₄ = (u + 2v)/12:
// three cross products instead of the three of b, c, d plus their weighted
// sums. Σ_a g_a = (u + v)/2 = ½·p×q, the face's vector area.
// Takes raw pointers: through the vectors, every store into out would make
// the compiler reload both data pointers.
template <bool kSumArea>
Eigen::Vector3d scatterFaceGradients(const std::vector<std::array<int, 4>>& faces, const Eigen::Vector3d* xp,
                                     double s12, Eigen::Vector3d* op) {
    Eigen::Vector3d area2 = Eigen::Vector3d::Zero();
    for (const std::array<int, 4>& q : faces) {
        const Eigen::Vector3d& x1 = xp[q[0]];
        const Eigen::Vector3d b = xp[q[1]] - x1, c = xp[q[3]] - x1, p = xp[q[2]] - x1;
        const Eigen::Vector3d u = b.cross(p), v = p.cross(c), w = b.cross(c);
        const Eigen::Vector3d uv = u + v;
        op[q[0]] += s12 * (uv + w);
        op[q[1]] += s12 * (uv + u);
        op[q[2]] += s12 * (2.0 * uv - w);
        op[q[3]] += s12 * (uv + v);
        if (kSumArea) area2 += uv;
    }
    return area2;
}

}  // namespace

GasCavity::GasCavity(std::vector<Quad> wall_faces, std::vector<Quad> rim_faces,
                     const std::vector<Eigen::Vector3d>& x0, const GasCavityParams& params)
    : wall_(std::move(wall_faces)), rim_(std::move(rim_faces)), num_nodes_(x0.size()), p_(params) {
    requireParameter(p_.initial_pressure > 0.0 && std::isfinite(p_.initial_pressure), "initial_pressure",
                     p_.initial_pressure, "> 0 Pa (absolute)");
    requireParameter(p_.gamma > 1.0 && std::isfinite(p_.gamma), "gamma", p_.gamma, "> 1");
    requireParameter(p_.ambient_pressure >= 0.0 && std::isfinite(p_.ambient_pressure), "ambient_pressure",
                     p_.ambient_pressure, ">= 0 Pa");

    // Directed edges of all faces: a closed, consistently oriented surface
    // uses each edge once in each direction. Collapsed edges (a repeated node)
    // bound nothing and are skipped.
    std::vector<std::pair<int, int>> edges;
    edges.reserve(4 * (wall_.size() + rim_.size()));
    auto addFaces = [&](const std::vector<Quad>& faces, const char* which) {
        for (std::size_t f = 0; f < faces.size(); ++f) {
            for (int a = 0; a < 4; ++a) {
                const int n = faces[f][a];
                if (n < 0 || static_cast<std::size_t>(n) >= x0.size()) {
                    throw std::invalid_argument(std::string("GasCavity: ") + which + " face " + std::to_string(f) +
                                                " node " + std::to_string(a) + " = " + std::to_string(n) +
                                                " is outside the node array [0, " + std::to_string(x0.size()) +
                                                ")");
                }
                const int m = faces[f][(a + 1) % 4];
                if (n != m) edges.emplace_back(n, m);
                surface_nodes_.push_back(n);
            }
        }
    };
    addFaces(wall_, "wall");
    addFaces(rim_, "rim");
    if (edges.empty()) throw std::invalid_argument("GasCavity: no faces");
    std::sort(edges.begin(), edges.end());
    for (std::size_t i = 0; i < edges.size(); ++i) {
        const std::pair<int, int>& e = edges[i];
        if (i + 1 < edges.size() && edges[i + 1] == e) {
            throw std::invalid_argument("GasCavity: edge (" + std::to_string(e.first) + ", " +
                                        std::to_string(e.second) +
                                        ") is used twice in the same direction: faces overlap or are "
                                        "inconsistently oriented");
        }
        if (!std::binary_search(edges.begin(), edges.end(), std::make_pair(e.second, e.first))) {
            throw std::invalid_argument("GasCavity: edge (" + std::to_string(e.first) + ", " +
                                        std::to_string(e.second) +
                                        ") has no opposite edge: the surface of wall and rim faces is not closed "
                                        "or not consistently oriented");
        }
    }
    std::sort(surface_nodes_.begin(), surface_nodes_.end());
    surface_nodes_.erase(std::unique(surface_nodes_.begin(), surface_nodes_.end()), surface_nodes_.end());

    V0_ = volume(x0);
    if (!(V0_ > 0.0)) {
        throw std::invalid_argument("GasCavity: initial volume " + std::to_string(V0_) +
                                    " m^3 is not > 0: face normals must point out of the gas");
    }
}

Eigen::Vector3d GasCavity::origin(const std::vector<Eigen::Vector3d>& x) const {
    Eigen::Vector3d o = Eigen::Vector3d::Zero();
    for (int n : surface_nodes_) o += x[n];
    return o / static_cast<double>(surface_nodes_.size());
}

double GasCavity::volumeTimesSix(const std::vector<Eigen::Vector3d>& x) const {
    const Eigen::Vector3d o = origin(x);
    return faceVolumesTimesSix(wall_, x.data(), o) + faceVolumesTimesSix(rim_, x.data(), o);
}

Eigen::Vector3d GasCavity::addScaledGradient(const std::vector<Eigen::Vector3d>& x, double scale,
                                             std::vector<Eigen::Vector3d>& out) const {
    const double s12 = scale / 12.0;
    scatterFaceGradients<false>(wall_, x.data(), s12, out.data());
    return 0.5 * scatterFaceGradients<true>(rim_, x.data(), s12, out.data());
}

double GasCavity::volume(const std::vector<Eigen::Vector3d>& x) const {
    if (x.size() != num_nodes_) {
        throw std::invalid_argument("GasCavity::volume: x needs " + std::to_string(num_nodes_) + " nodes");
    }
    return volumeTimesSix(x) / 6.0;
}

double GasCavity::addVolumeGradient(const std::vector<Eigen::Vector3d>& x,
                                    std::vector<Eigen::Vector3d>& dVdx) const {
    if (x.size() != num_nodes_ || dVdx.size() != num_nodes_) {
        throw std::invalid_argument("GasCavity::addVolumeGradient: x and dVdx need " + std::to_string(num_nodes_) +
                                    " nodes");
    }
    addScaledGradient(x, 1.0, dVdx);
    return volumeTimesSix(x) / 6.0;
}

GasCavityState GasCavity::addPressureForces(const std::vector<Eigen::Vector3d>& x,
                                            std::vector<Eigen::Vector3d>& f_ext) const {
    if (x.size() != num_nodes_ || f_ext.size() != num_nodes_) {
        throw std::invalid_argument("GasCavity::addPressureForces: x and f_ext need " + std::to_string(num_nodes_) +
                                    " nodes");
    }
    // The loads need P, which needs V: a first pass for V (two cross products
    // a face), a second that scatters (P − P_amb)·g_a (three). Keeping the
    // unscaled g_a between the passes would need scratch storage, which a
    // const method shared between threads cannot own.
    GasCavityState s;
    s.volume = volumeTimesSix(x) / 6.0;
    if (!(s.volume > 0.0)) {
        throw std::runtime_error("GasCavity: the enclosed volume is " + std::to_string(s.volume) +
                                 " m^3: the cavity has collapsed or turned inside out");
    }
    s.pressure = pressure(s.volume);
    const double dp = s.pressure - p_.ambient_pressure;
    s.rim_force = dp * addScaledGradient(x, dp, f_ext);
    return s;
}

double GasCavity::pressure(double V) const { return p_.initial_pressure * std::pow(V0_ / V, p_.gamma); }

double GasCavity::gasEnergy(double V) const { return pressure(V) * V / (p_.gamma - 1.0); }

double GasCavity::potentialEnergy(double V) const { return gasEnergy(V) + p_.ambient_pressure * V; }

}  // namespace catapult::fe
