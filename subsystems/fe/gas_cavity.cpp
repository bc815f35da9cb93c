#include "subsystems/fe/gas_cavity.h"

#include "subsystems/fe/kernels.h"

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

// A pass over these faces (kernels.h; the target's kernels compute them).
detail::GasFacesJob facesJob(const std::vector<std::array<int, 4>>& faces, const std::vector<Eigen::Vector3d>& x) {
    detail::GasFacesJob job{};
    job.faces = static_cast<int>(faces.size());
    job.conn = faces.empty() ? nullptr : faces.front().data();
    job.x = x.empty() ? nullptr : x.front().data();
    return job;
}

// 6V's share of the faces (see volumeTimesSix in the header):
// (x₁ − o)·(p×q) − ½·p·(b×c) = p·(q×(x₁ − o) − ½·b×c).
double faceVolumesTimesSix(const std::vector<std::array<int, 4>>& faces, const std::vector<Eigen::Vector3d>& x,
                           const Eigen::Vector3d& o) {
    detail::GasFacesJob job = facesJob(faces, x);
    for (int i = 0; i < 3; ++i) job.origin[i] = o[i];
    return detail::activeKernels().gas_volume(job);
}

// Adds s12·12·g_a of every face into out and returns Σ (u + v) over the
// faces (twice their vector area, m²). Face geometry from x₁: the edges
// b = x₂ − x₁, c = x₄ − x₁ and the diagonal p = x₃ − x₁ (so
// d = x₁ − x₂ + x₃ − x₄ = p − b − c). With u = b×p, v = p×c, w = b×c (twice
// the vector areas of the triangles 123, 134, 124) the header's
// g_a = ¼·b×c + α_a·b×d + β_a·d×c become
//   g₁ = (u + v + w)/12,  g₂ = (2u + v)/12,  g₃ = (2u + 2v − w)/12,  g₄ = (u + 2v)/12:
// three cross products instead of the three of b, c, d plus their weighted
// sums. Σ_a g_a = (u + v)/2 = ½·p×q, the face's vector area.
Eigen::Vector3d scatterFaceGradients(const std::vector<std::array<int, 4>>& faces,
                                     const std::vector<Eigen::Vector3d>& x, double s12,
                                     std::vector<Eigen::Vector3d>& out) {
    detail::GasFacesJob job = facesJob(faces, x);
    job.s12 = s12;
    job.out = out.empty() ? nullptr : out.front().data();
    double area2[3] = {0.0, 0.0, 0.0};
    detail::activeKernels().gas_gradients(job, area2);
    return Eigen::Vector3d(area2[0], area2[1], area2[2]);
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
    return faceVolumesTimesSix(wall_, x, o) + faceVolumesTimesSix(rim_, x, o);
}

Eigen::Vector3d GasCavity::addScaledGradient(const std::vector<Eigen::Vector3d>& x, double scale,
                                             std::vector<Eigen::Vector3d>& out) const {
    const double s12 = scale / 12.0;
    scatterFaceGradients(wall_, x, s12, out);
    return 0.5 * scatterFaceGradients(rim_, x, s12, out);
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
