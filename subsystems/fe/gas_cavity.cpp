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

// g_a = ∫ N_a·n dA of one bilinear face (see the header), written into g.
void faceLoadVectors(const Eigen::Vector3d& x1, const Eigen::Vector3d& x2, const Eigen::Vector3d& x3,
                     const Eigen::Vector3d& x4, Eigen::Vector3d g[4]) {
    const Eigen::Vector3d b = x2 - x1;
    const Eigen::Vector3d c = x4 - x1;
    const Eigen::Vector3d d = x1 - x2 + x3 - x4;
    const Eigen::Vector3d bc = 0.25 * b.cross(c);
    const Eigen::Vector3d bd = b.cross(d) / 12.0;
    const Eigen::Vector3d dc = d.cross(c) / 12.0;
    g[0] = bc + bd + dc;
    g[1] = bc + 2.0 * bd + dc;
    g[2] = bc + 2.0 * bd + 2.0 * dc;
    g[3] = bc + bd + 2.0 * dc;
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

double GasCavity::accumulate(const std::vector<Quad>& faces, const std::vector<Eigen::Vector3d>& x,
                             const Eigen::Vector3d& o, double scale, std::vector<Eigen::Vector3d>* out,
                             Eigen::Vector3d& sum_g) const {
    double flux = 0.0;
    sum_g.setZero();
    Eigen::Vector3d g[4];
    for (const Quad& q : faces) {
        const Eigen::Vector3d x1 = x[q[0]] - o, x2 = x[q[1]] - o, x3 = x[q[2]] - o, x4 = x[q[3]] - o;
        faceLoadVectors(x1, x2, x3, x4, g);
        flux += x1.dot(g[0]) + x2.dot(g[1]) + x3.dot(g[2]) + x4.dot(g[3]);
        sum_g += g[0] + g[1] + g[2] + g[3];
        if (out) {
            for (int a = 0; a < 4; ++a) (*out)[q[a]] += scale * g[a];
        }
    }
    return flux;
}

double GasCavity::volume(const std::vector<Eigen::Vector3d>& x) const {
    if (x.size() != num_nodes_) {
        throw std::invalid_argument("GasCavity::volume: x needs " + std::to_string(num_nodes_) + " nodes");
    }
    const Eigen::Vector3d o = origin(x);
    Eigen::Vector3d sum_g;
    double flux = accumulate(wall_, x, o, 0.0, nullptr, sum_g);
    flux += accumulate(rim_, x, o, 0.0, nullptr, sum_g);
    return flux / 3.0;
}

double GasCavity::addVolumeGradient(const std::vector<Eigen::Vector3d>& x,
                                    std::vector<Eigen::Vector3d>& dVdx) const {
    if (x.size() != num_nodes_ || dVdx.size() != num_nodes_) {
        throw std::invalid_argument("GasCavity::addVolumeGradient: x and dVdx need " + std::to_string(num_nodes_) +
                                    " nodes");
    }
    const Eigen::Vector3d o = origin(x);
    Eigen::Vector3d sum_g;
    double flux = accumulate(wall_, x, o, 1.0, &dVdx, sum_g);
    flux += accumulate(rim_, x, o, 1.0, &dVdx, sum_g);
    return flux / 3.0;
}

GasCavityState GasCavity::addPressureForces(const std::vector<Eigen::Vector3d>& x,
                                            std::vector<Eigen::Vector3d>& f_ext) const {
    if (x.size() != num_nodes_ || f_ext.size() != num_nodes_) {
        throw std::invalid_argument("GasCavity::addPressureForces: x and f_ext need " + std::to_string(num_nodes_) +
                                    " nodes");
    }
    // The loads need P, which needs V: a first pass for V, a second that
    // scatters (P − P_amb)·g_a. Both passes are cheap beside the elements.
    GasCavityState s;
    s.volume = volume(x);
    if (!(s.volume > 0.0)) {
        throw std::runtime_error("GasCavity: the enclosed volume is " + std::to_string(s.volume) +
                                 " m^3: the cavity has collapsed or turned inside out");
    }
    s.pressure = pressure(s.volume);
    const double dp = s.pressure - p_.ambient_pressure;
    const Eigen::Vector3d o = origin(x);
    Eigen::Vector3d sum_g;
    accumulate(wall_, x, o, dp, &f_ext, sum_g);
    accumulate(rim_, x, o, dp, &f_ext, sum_g);
    s.rim_force = dp * sum_g;
    return s;
}

double GasCavity::pressure(double V) const { return p_.initial_pressure * std::pow(V0_ / V, p_.gamma); }

double GasCavity::gasEnergy(double V) const { return pressure(V) * V / (p_.gamma - 1.0); }

double GasCavity::potentialEnergy(double V) const { return gasEnergy(V) + p_.ambient_pressure * V; }

}  // namespace catapult::fe
