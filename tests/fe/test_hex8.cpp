// Unit tests of the 8-node hexahedron block (subsystems/fe/hex8.h): patch test
// on a distorted mesh, homogeneous deformation of one brick against the
// material's stress, objectivity, forces as the exact gradient of the energy,
// rejection of bad elements, inversion reporting, masses, the stable step
// against the mesh's highest frequency, damping, and a coarse cantilever
// against beam theory. Schemes are tested alike where the property holds for
// both (suite Hex8Scheme, one instance per scheme).
#include "subsystems/fe/hex8.h"
#include "tests/fe/fe_test_support.h"

#include <gtest/gtest.h>

#include "tests/fe/box_mesh.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace catapult::fe {
namespace {

using test_support::maxNorm;
using test_support::zeros;

using Eigen::Matrix3d;
using Eigen::Vector3d;
using test_meshes::Nodes;

using test_meshes::boxMesh;
using test_meshes::distort;
using test_meshes::mapped;
using test_meshes::Mesh;
using test_meshes::wobble;

// A general finite homogeneous deformation (stretch, shear, rotation, 5 % volume change).
Matrix3d generalF() {
    Matrix3d F;
    F << 1.20, 0.15, -0.05,
         0.10, 0.90, 0.20,
         0.05, -0.10, 1.10;
    return F;
}

std::string schemeName(const testing::TestParamInfo<Hex8Integration>& info) {
    return info.param == Hex8Integration::OnePointHourglass ? "OnePointHourglass" : "FbarGauss2";
}

class Hex8Scheme : public testing::TestWithParam<Hex8Integration> {};

TEST_P(Hex8Scheme, PatchTestDistortedMeshCarriesConstantStress) {
    // 3×3×3 elements, every node moved irregularly by up to 20 % of the
    // element size, under the linear field x = F·X + c.
    Mesh m = boxMesh(3, 3, 3, Vector3d(1.0, 0.8, 0.6));
    distort(m, 0.2 * 0.2, false);
    const MooneyRivlin rubber;
    const Hex8Block block(m.conn, m.X, rubber, GetParam());
    const Matrix3d F = generalF();
    const Nodes x = mapped(m.X, F, Vector3d(0.3, -0.2, 0.1));
    Nodes f = zeros(x.size());
    const Hex8ForceResult r = block.accumulateInternalForces(x, f);

    double boundary_force = 0.0;
    for (std::size_t i = 0; i < f.size(); ++i)
        if (m.boundary[i]) boundary_force = std::max(boundary_force, f[i].norm());
    ASSERT_GT(boundary_force, 1e3);  // the deformation loads the boundary (~1e4–1e5 N)
    int interior = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
        if (m.boundary[i]) continue;
        ++interior;
        // Eight element contributions of boundary-force size cancel: round-off.
        EXPECT_LT(f[i].norm(), 1e-9 * boundary_force) << "interior node " << i;
    }
    EXPECT_EQ(interior, 8);

    // Every element carries the material's stress; the energy is W(F)·V.
    const Matrix3d sigma = rubber.cauchyStress(F);
    double volume = 0.0;
    for (int e = 0; e < block.elementCount(); ++e) {
        volume += block.referenceVolume(e);
        EXPECT_NEAR((block.meanCauchyStress(e, x) - sigma).norm(), 0.0, 1e-9 * sigma.norm()) << "element " << e;
    }
    const double W = rubber.energyDensity(F.transpose() * F);
    EXPECT_NEAR(r.strain_energy, W * volume, 1e-10 * W * volume);  // round-off of 27 sums
    EXPECT_NEAR(r.min_det_F, F.determinant(), 1e-12);             // homogeneous: det F everywhere
}

TEST_P(Hex8Scheme, HomogeneousDeformationOfOneBrickGivesMaterialTraction) {
    // Brick Lx × Ly × Lz: ∫∇₀Nₐ dV₀ = (sξ·Ly·Lz, sη·Lx·Lz, sζ·Lx·Ly)/4 with
    // (sξ, sη, sζ) node a's natural coordinates, so fₐ = P·that.
    const Vector3d size(0.3, 0.2, 0.1);
    const Mesh m = boxMesh(1, 1, 1, size, Vector3d(0.5, -0.2, 1.0));
    const MooneyRivlin rubber;
    const Hex8Block block(m.conn, m.X, rubber, GetParam());
    const Matrix3d F = generalF();
    const Nodes x = mapped(m.X, F, Vector3d(-0.1, 0.4, 0.2));
    Nodes f = zeros(x.size());
    const Hex8ForceResult r = block.accumulateInternalForces(x, f);

    const Matrix3d P = rubber.firstPiolaKirchhoff(F);
    const int sign[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                            {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    const double scale = P.norm() * size.y() * size.z();
    for (int a = 0; a < 8; ++a) {
        const Vector3d area(sign[a][0] * size.y() * size.z() / 4.0, sign[a][1] * size.x() * size.z() / 4.0,
                            sign[a][2] * size.x() * size.y() / 4.0);
        const Vector3d expected = P * area;
        EXPECT_NEAR((f[m.conn[0][a]] - expected).norm(), 0.0, 1e-12 * scale) << "node " << a;  // round-off
    }
    const double V = size.prod();
    EXPECT_NEAR(block.referenceVolume(0), V, 1e-15);
    EXPECT_NEAR(r.strain_energy, rubber.energyDensity(F.transpose() * F) * V, 1e-12 * r.strain_energy);
    EXPECT_EQ(r.min_det_F_element, 0);
}

// A 2×2×1 block, distorted, under a non-homogeneous finite deformation that
// loads the hourglass modes too (bending plus irregular node motion).
struct DeformedBlock {
    Mesh mesh;
    Nodes x;
};

DeformedBlock deformedBlock() {
    DeformedBlock d;
    d.mesh = boxMesh(2, 2, 1, Vector3d(0.2, 0.16, 0.1));
    distort(d.mesh, 0.012, false);
    for (std::size_t i = 0; i < d.mesh.X.size(); ++i) {
        const Vector3d& X = d.mesh.X[i];
        Vector3d p = generalF() * X;
        p.z() += 2.0 * X.x() * X.x();  // bending
        p += 0.008 * wobble(static_cast<int>(i) + 100);
        d.x.push_back(p);
    }
    return d;
}

TEST_P(Hex8Scheme, RigidRotationLeavesEnergyUnchangedAndRotatesForces) {
    const DeformedBlock d = deformedBlock();
    const Hex8Block block(d.mesh.conn, d.mesh.X, MooneyRivlin{}, GetParam());
    Nodes f1 = zeros(d.x.size());
    const Hex8ForceResult r1 = block.accumulateInternalForces(d.x, f1);

    const Matrix3d R = Eigen::AngleAxisd(2.1, Vector3d(1, 2, -1).normalized()).toRotationMatrix();
    const Nodes x2 = mapped(d.x, R, Vector3d(3.0, -1.0, 0.5));
    Nodes f2 = zeros(d.x.size());
    const Hex8ForceResult r2 = block.accumulateInternalForces(x2, f2);

    ASSERT_GT(r1.strain_energy, 1.0);  // a real load: ~1e2 J
    // Round-off only: the energy is a sum of ~1e2 terms of similar size.
    EXPECT_NEAR(r2.strain_energy, r1.strain_energy, 1e-12 * r1.strain_energy);
    EXPECT_NEAR(r2.min_det_F, r1.min_det_F, 1e-12);
    const double scale = maxNorm(f1);
    for (std::size_t i = 0; i < f1.size(); ++i)
        EXPECT_NEAR((f2[i] - R * f1[i]).norm(), 0.0, 1e-10 * scale) << "node " << i;
}

TEST_P(Hex8Scheme, InternalForcesAreEnergyGradient) {
    const DeformedBlock d = deformedBlock();
    const Hex8Block block(d.mesh.conn, d.mesh.X, MooneyRivlin{}, GetParam());
    Nodes f = zeros(d.x.size());
    block.accumulateInternalForces(d.x, f);
    const double scale = maxNorm(f);
    ASSERT_GT(scale, 1e2);

    // Central difference of U, h = 1e-7 m (1e-6 of an element): truncation
    // h²·f'' ~ 1e-14·K ~ 1e-6 N, round-off ε·U/h ~ 1e-7 N, against |f| ~ 1e4 N.
    const double h = 1e-7;
    Nodes scratch = zeros(d.x.size());
    for (std::size_t i = 0; i < d.x.size(); ++i) {
        for (int k = 0; k < 3; ++k) {
            Nodes xp = d.x;
            Nodes xm = d.x;
            xp[i][k] += h;
            xm[i][k] -= h;
            const double Up = block.accumulateInternalForces(xp, scratch).strain_energy;
            const double Um = block.accumulateInternalForces(xm, scratch).strain_energy;
            EXPECT_NEAR(f[i][k], (Up - Um) / (2.0 * h), 1e-8 * scale) << "node " << i << " direction " << k;
        }
    }
}

TEST_P(Hex8Scheme, ElementInvertedByMotionIsReported) {
    // A row of three cubes; the top corner (i = 3, j = 1, k = 1) of element 2
    // is pushed 1.5 edges down, through the bottom face.
    const Mesh m = boxMesh(3, 1, 1, Vector3d(0.3, 0.1, 0.1));
    const Hex8Block block(m.conn, m.X, MooneyRivlin{}, GetParam());
    Nodes f = zeros(m.X.size());
    const Hex8ForceResult at_rest = block.accumulateInternalForces(m.X, f);
    EXPECT_NEAR(at_rest.min_det_F, 1.0, 1e-12);  // det F = 1 to round-off
    EXPECT_NEAR(at_rest.strain_energy, 0.0, 1e-9);

    Nodes x = m.X;
    x[m.id(3, 1, 1)].z() -= 0.15;
    const Hex8ForceResult r = block.accumulateInternalForces(x, f);
    EXPECT_LT(r.min_det_F, 0.0);
    EXPECT_EQ(r.min_det_F_element, 2);
    // The element's mean F is still positive: a check at the centre alone
    // (the one-point scheme's sample) would miss this inversion.
    EXPECT_GT(block.meanDeformationGradient(2, x).determinant(), 0.0);
}

TEST_P(Hex8Scheme, DampingIsBetaTimesStiffnessTimesVelocityAtRest) {
    // At the reference state the material tangent is the small-strain one, so
    // the viscous force must equal β·K·v with K from the elastic forces.
    Mesh m = boxMesh(2, 2, 1, Vector3d(0.2, 0.16, 0.1));
    distort(m, 0.012, false);
    const Hex8Block block(m.conn, m.X, MooneyRivlin{}, GetParam());
    Nodes v;
    for (std::size_t i = 0; i < m.X.size(); ++i) v.push_back(wobble(static_cast<int>(i) + 7));
    const double beta = 2e-4;
    Nodes fd = zeros(v.size());
    block.accumulateDampingForces(m.X, v, beta, fd);

    // K·v by a central difference of f_int along v, step 1e-8 s (nodes move
    // ~1e-8 m, 1e-7 of an element): truncation ~(1e-7)² relative, round-off
    // ~ε/1e-7 ~ 1e-9 relative (f_int starts from zero at rest).
    const double eps = 1e-8;
    Nodes xp = m.X;
    Nodes xm = m.X;
    for (std::size_t i = 0; i < v.size(); ++i) {
        xp[i] += eps * v[i];
        xm[i] -= eps * v[i];
    }
    Nodes fp = zeros(v.size());
    Nodes fm = zeros(v.size());
    block.accumulateInternalForces(xp, fp);
    block.accumulateInternalForces(xm, fm);
    const double scale = maxNorm(fd);
    ASSERT_GT(scale, 1.0);
    for (std::size_t i = 0; i < v.size(); ++i) {
        const Vector3d Kv = (fp[i] - fm[i]) / (2.0 * eps);
        EXPECT_NEAR((fd[i] - beta * Kv).norm(), 0.0, 1e-6 * scale) << "node " << i;
    }
}

TEST_P(Hex8Scheme, OnePassForcesEqualTheElasticAndDampingPassesApart) {
    const DeformedBlock d = deformedBlock();
    const Hex8Block block(d.mesh.conn, d.mesh.X, MooneyRivlin{}, GetParam());
    Nodes v;
    for (std::size_t i = 0; i < d.x.size(); ++i) v.push_back(wobble(static_cast<int>(i) + 3));
    const double beta = 2e-4;
    Nodes fi = zeros(v.size()), fd = zeros(v.size()), gi = zeros(v.size()), gd = zeros(v.size());
    const Hex8ForceResult a = block.accumulateInternalForces(d.x, fi);
    block.accumulateDampingForces(d.x, v, beta, fd);
    const Hex8ForceResult b = block.accumulateForces(d.x, v, beta, gi, gd);
    // The same operations on the same numbers (both go through the same
    // vectorised kernels, groups of detail::kHex8Lanes elements): equal to the
    // last bit.
    for (std::size_t i = 0; i < v.size(); ++i) {
        EXPECT_EQ(fi[i], gi[i]) << "node " << i;
        EXPECT_EQ(fd[i], gd[i]) << "node " << i;
    }
    EXPECT_EQ(a.strain_energy, b.strain_energy);
    EXPECT_EQ(a.min_det_F, b.min_det_F);
    EXPECT_EQ(a.min_det_F_element, b.min_det_F_element);
    ASSERT_GT(maxNorm(gd), 0.0);
}

TEST_P(Hex8Scheme, DampingVanishesForRigidMotionAndDissipatesOtherwise) {
    const DeformedBlock d = deformedBlock();
    const Hex8Block block(d.mesh.conn, d.mesh.X, MooneyRivlin{}, GetParam());
    const double beta = 2e-4;
    // Rigid motion of the deformed body: spin ω about a point plus a drift.
    const Vector3d omega(30.0, -80.0, 250.0);  // rad/s (a tyre spins at ~250 rad/s)
    Nodes v_rigid;
    for (const Vector3d& p : d.x) v_rigid.push_back(omega.cross(p - Vector3d(0.1, 0.1, 0.0)) + Vector3d(70, 0, 1));
    Nodes f_rigid = zeros(d.x.size());
    block.accumulateDampingForces(d.x, v_rigid, beta, f_rigid);
    // A deformation rate of the same speed for scale.
    Nodes v_strain;
    for (std::size_t i = 0; i < d.x.size(); ++i) v_strain.push_back(25.0 * wobble(static_cast<int>(i) + 31));
    Nodes f_strain = zeros(d.x.size());
    block.accumulateDampingForces(d.x, v_strain, beta, f_strain);
    const double scale = maxNorm(f_strain);
    ASSERT_GT(scale, 1.0);
    // Ė = 0 and Q̇ = 0 in exact arithmetic; round-off of |v|/size ~ 1e3 /s rates.
    EXPECT_LT(maxNorm(f_rigid), 1e-9 * scale);
    double power = 0.0;
    for (std::size_t i = 0; i < d.x.size(); ++i) power += v_strain[i].dot(f_strain[i]);
    EXPECT_GT(power, 0.0);
}

// Forces of the one-point kernel on deformedBlock() as computed by the
// straightforward Eigen implementation it replaced (before the kernel was
// rewritten on plain arrays for speed), printed with 17 digits: internal
// forces, and damping forces for v = 25·wobble(i + 31) m/s, β = 2e-4 s.
struct SavedNodeForces {
    double f_int[3];
    double f_damp[3];
};
constexpr double kSavedEnergy = 17290.590154386096;
constexpr double kSavedMinDetF = 0.83735375375057997;
constexpr int kSavedMinDetFElement = 2;
constexpr SavedNodeForces kSavedForces[] = {
    {{-44299.199156496034, -111314.64885925183, -70024.479747907419}, {1014.3598662976671, 2610.2299927165072, 1457.8311498840735}},
    {{60673.608452913395, -304106.38966587768, -141509.9934244607}, {-3.4320784972908882, -20.578222695442548, 249.38161918030781}},
    {{128682.67427807738, -184023.83420370083, -31116.47977165971}, {-208.81325363257858, 1277.5439078759025, 8.9415843421289747}},
    {{-102702.15422803746, -17850.201742240155, -175984.49515337724}, {2067.7889735476765, -262.8245278237946, 3040.6004869193639}},
    {{95382.098847483023, -60780.334671749704, -346171.82994492835}, {11421.56446458509, 16359.176873427794, 16731.796782466565}},
    {{256588.99083247842, -53508.745394058002, -154796.85253059817}, {-9996.9639958777625, 10442.122339286794, 6167.5733551774038}},
    {{-69982.450146713978, 111491.06919787312, -112563.37092591891}, {912.2950925942306, -645.53305595282677, 1513.6409211810235}},
    {{53043.929812728078, 228789.73641773232, -199431.28580621991}, {3812.5193780929249, -9713.7859120870562, 17013.669703146501}},
    {{156174.61820767602, 117165.43389562955, -114487.35704591892}, {-18059.89303399342, -10120.991999682412, 6994.4113581660949}},
    {{-73378.362467116502, -85148.125005371316, 64498.591269262652}, {582.20603039463617, 1798.6890557954525, -660.50800317748917}},
    {{-87197.63908179765, -226706.20445839106, 230040.82918762119}, {-1315.387227584135, -222.27830477272335, -1058.2255150978961}},
    {{30867.709848563325, -157170.8266367148, 147625.77183885491}, {-55.160865868195678, 1188.7766871764159, -718.74800779888585}},
    {{-173398.67742077413, 47005.073210840448, 121369.91942153926}, {3398.7494793423716, -1640.0627198138293, -2231.2288533928918}},
    {{-177507.59384050209, 84283.32427674075, 342052.60874810151}, {15549.199818392759, 11563.866670666912, -8947.258421959159}},
    {{64244.946931237515, 8949.8132906834944, 207278.63613441319}, {-5701.4729377948661, 7024.9096375404461, -16639.293180179444}},
    {{-107125.32617121167, 151932.18330492434, 50794.96868565405}, {2273.1444161890872, -1357.9121535543891, -1436.6525236089904}},
    {{-69587.615582587488, 298312.07019309036, 115715.47430949137}, {8555.8707220013875, -15012.331811535038, -6745.2478842250457}},
    {{59520.440884079952, 152680.60684984102, 66709.34475605133}, {-14246.574848189592, -13269.016456568717, -14740.684571023654}},
};

TEST(Hex8Block, OnePointKernelReproducesSavedForcesOfReferenceImplementation) {
    const DeformedBlock d = deformedBlock();
    const Hex8Block block(d.mesh.conn, d.mesh.X, MooneyRivlin{}, Hex8Integration::OnePointHourglass);
    ASSERT_EQ(d.x.size(), std::size(kSavedForces));
    Nodes f = zeros(d.x.size());
    const Hex8ForceResult r = block.accumulateInternalForces(d.x, f);
    Nodes v;
    for (std::size_t i = 0; i < d.x.size(); ++i) v.push_back(25.0 * wobble(static_cast<int>(i) + 31));
    Nodes fd = zeros(d.x.size());
    block.accumulateDampingForces(d.x, v, 2e-4, fd);

    // Round-off only: the kernel sums in a different order.
    EXPECT_NEAR(r.strain_energy, kSavedEnergy, 1e-12 * kSavedEnergy);
    EXPECT_NEAR(r.min_det_F, kSavedMinDetF, 1e-14);
    EXPECT_EQ(r.min_det_F_element, kSavedMinDetFElement);
    double scale = 0.0;
    double scale_damp = 0.0;
    for (const SavedNodeForces& s : kSavedForces) {
        scale = std::max(scale, Vector3d(s.f_int[0], s.f_int[1], s.f_int[2]).norm());
        scale_damp = std::max(scale_damp, Vector3d(s.f_damp[0], s.f_damp[1], s.f_damp[2]).norm());
    }
    for (std::size_t i = 0; i < d.x.size(); ++i) {
        const SavedNodeForces& s = kSavedForces[i];
        EXPECT_NEAR((f[i] - Vector3d(s.f_int[0], s.f_int[1], s.f_int[2])).norm(), 0.0, 1e-12 * scale)
            << "node " << i;
        EXPECT_NEAR((fd[i] - Vector3d(s.f_damp[0], s.f_damp[1], s.f_damp[2])).norm(), 0.0, 1e-12 * scale_damp)
            << "node " << i;
    }
}

// --- Vectorised one-point kernel against its scalar path ---------------------

// A 5×3×2 block (30 elements: not a multiple of the lane width, so the last
// group is padded), nodes moved randomly by up to 20 % of an element, under a
// finite non-homogeneous deformation with random node motion, and random
// node velocities.
struct RandomBlock {
    Mesh mesh;
    Nodes x;
    Nodes v;
};

RandomBlock randomBlock() {
    RandomBlock d;
    d.mesh = boxMesh(5, 3, 2, Vector3d(0.5, 0.3, 0.2));
    std::mt19937 rng(20240611);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    auto random = [&] { return Vector3d(unit(rng), unit(rng), unit(rng)); };
    for (Vector3d& X : d.mesh.X) X += 0.02 * random();
    for (const Vector3d& X : d.mesh.X) {
        Vector3d p = generalF() * X;
        p.z() += 0.8 * X.x() * X.x();  // bending
        p += 0.004 * random();
        d.x.push_back(p);
        d.v.push_back(20.0 * random());
    }
    return d;
}

void expectForcesNear(const Nodes& f, const Nodes& reference, double relative, const char* what) {
    const double scale = maxNorm(reference);
    ASSERT_GT(scale, 1.0) << what;
    for (std::size_t i = 0; i < f.size(); ++i)
        EXPECT_LE((f[i] - reference[i]).norm(), relative * scale) << what << ", node " << i;
}

// The batched kernels (kHex8Lanes elements per vector) against the scalar
// instantiation of the same templates, element by element. The arithmetic is
// the same; only the compiler's choice of fused multiply-adds may differ
// between the two, so they agree to round-off, not necessarily to the bit.
void expectBatchesMatchScalarPath(const Hex8Block& block, const Nodes& x, const Nodes& v, double beta) {
    const std::size_t nodes = x.size();
    Nodes si = zeros(nodes), sd = zeros(nodes);
    const Hex8ForceResult s = detail::hex8OnePointScalarForces(block, x, v, beta, si, sd);
    Nodes fi = zeros(nodes), fd = zeros(nodes);
    const Hex8ForceResult fused = block.accumulateForces(x, v, beta, fi, fd);
    Nodes gi = zeros(nodes), gd = zeros(nodes);
    const Hex8ForceResult apart = block.accumulateInternalForces(x, gi);
    block.accumulateDampingForces(x, v, beta, gd);

    constexpr double kRel = 1e-12;
    expectForcesNear(fi, si, kRel, "fused internal");
    expectForcesNear(fd, sd, kRel, "fused damping");
    expectForcesNear(gi, si, kRel, "internal");
    expectForcesNear(gd, sd, kRel, "damping");
    for (const Hex8ForceResult* r : {&fused, &apart}) {
        EXPECT_NEAR(r->strain_energy, s.strain_energy, kRel * s.strain_energy);
        EXPECT_NEAR(r->min_det_F, s.min_det_F, kRel);
        EXPECT_EQ(r->min_det_F_element, s.min_det_F_element);
    }
}

TEST(Hex8Block, VectorisedOnePointKernelMatchesScalarPath) {
    const RandomBlock d = randomBlock();
    const Hex8Block block(d.mesh.conn, d.mesh.X, MooneyRivlin{}, Hex8Integration::OnePointHourglass);
    const int n = block.elementCount();
    ASSERT_GT(n, 2 * detail::kHex8Lanes);
    ASSERT_NE(n % detail::kHex8Lanes, 0);  // a padded last group
    Nodes f = zeros(d.x.size());
    ASSERT_GT(block.accumulateInternalForces(d.x, f).strain_energy, 1.0);  // a real load, ~1e3 J
    test_support::forEachSimdTarget([&] { expectBatchesMatchScalarPath(block, d.x, d.v, 2e-4); });
}

TEST(Hex8Block, VectorisedOnePointKernelFindsSmallestDetFInBatchAndInRemainder) {
    // The corner node of the mesh that only element e has is moved half way
    // to the element's centroid: det F at that corner drops to about a
    // quarter of the deformation's (1 − 1.5·0.5 for a cube), ≈ 0.3 against
    // ≈ 1.2 everywhere else.
    const RandomBlock base = randomBlock();
    const Mesh& m = base.mesh;
    struct Case {
        int element;
        int node;
    };
    const Case cases[] = {{m.nx * (m.ny - 1), m.id(0, m.ny, 0)},              // element 10
                          {m.nx * m.ny * m.nz - 1, m.id(m.nx, m.ny, m.nz)}};  // element 29
    const int n = static_cast<int>(m.conn.size());
    constexpr int kL = detail::kHex8Lanes;
    ASSERT_LE((cases[0].element / kL + 1) * kL, n) << "element 10 must lie in a full group";
    ASSERT_GE(cases[1].element, n / kL * kL) << "element 29 must lie in the padded last group";
    const Hex8Block block(m.conn, m.X, MooneyRivlin{}, Hex8Integration::OnePointHourglass);
    test_support::forEachSimdTarget([&] {
        for (const Case& c : cases) {
            Nodes x = base.x;
            Vector3d centroid = Vector3d::Zero();
            for (int node : m.conn[c.element]) centroid += base.x[node] / 8.0;
            x[c.node] += 0.5 * (centroid - x[c.node]);
            Nodes f = zeros(x.size());
            const Hex8ForceResult r = block.accumulateInternalForces(x, f);
            EXPECT_EQ(r.min_det_F_element, c.element);
            EXPECT_GT(r.min_det_F, 0.1);
            EXPECT_LT(r.min_det_F, 0.5);
            expectBatchesMatchScalarPath(block, x, base.v, 2e-4);
        }
    });
}

TEST_P(Hex8Scheme, StableStepIsBelowCriticalStepOfLumpedMesh) {
    // Δt = L_min/c must not exceed the central-difference limit 2/ω_max of the
    // linearised mesh with lumped masses, ω_max² = max eig(M^-½·K·M^-½).
    struct Case {
        const char* name;
        Mesh mesh;
    };
    std::vector<Case> cases;
    cases.push_back({"one cube", boxMesh(1, 1, 1, Vector3d(0.01, 0.01, 0.01))});
    cases.push_back({"row of 8 cubes", boxMesh(8, 1, 1, Vector3d(0.08, 0.01, 0.01))});
    Mesh distorted = boxMesh(3, 3, 2, Vector3d(0.03, 0.03, 0.01));
    distort(distorted, 0.0015, false);
    cases.push_back({"distorted flat block", distorted});
    for (const Case& c : cases) {
        const Hex8Block block(c.mesh.conn, c.mesh.X, MooneyRivlin{}, GetParam());
        const int n = static_cast<int>(c.mesh.X.size());
        std::vector<double> mass(n, 0.0);
        block.accumulateLumpedMasses(mass);
        Eigen::MatrixXd K(3 * n, 3 * n);
        const double h = 1e-10;  // 1e-8 of an element; linear to ~1e-8 relative
        Nodes fp = zeros(n);
        Nodes fm = zeros(n);
        for (int j = 0; j < 3 * n; ++j) {
            Nodes xp = c.mesh.X;
            Nodes xm = c.mesh.X;
            xp[j / 3][j % 3] += h;
            xm[j / 3][j % 3] -= h;
            std::fill(fp.begin(), fp.end(), Vector3d::Zero());
            std::fill(fm.begin(), fm.end(), Vector3d::Zero());
            block.accumulateInternalForces(xp, fp);
            block.accumulateInternalForces(xm, fm);
            for (int i = 0; i < 3 * n; ++i)
                K(i, j) = (fp[i / 3][i % 3] - fm[i / 3][i % 3]) / (2.0 * h * std::sqrt(mass[i / 3] * mass[j / 3]));
        }
        const Eigen::MatrixXd Ks = 0.5 * (K + K.transpose());
        const double omega_max = std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Ks).eigenvalues().maxCoeff());
        const double critical = 2.0 / omega_max;
        const double dt = block.stableTimeStep(c.mesh.X);
        // Measured 1.01 (one cube, where the bound is nearly tight), 1.15
        // (row), 1.5 (distorted block); the bound must hold with no margin taken.
        EXPECT_GE(critical, dt) << c.name;
        EXPECT_LT(critical, 1.7 * dt) << c.name << ": the bound should not be wildly conservative";
    }
}

INSTANTIATE_TEST_SUITE_P(Hex8, Hex8Scheme,
                         testing::Values(Hex8Integration::OnePointHourglass, Hex8Integration::FbarGauss2),
                         schemeName);

// --- Building a block -------------------------------------------------------

std::string constructionError(const std::vector<std::array<int, 8>>& conn, const Nodes& X) {
    try {
        Hex8Block block(conn, X, MooneyRivlin{});
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

TEST(Hex8Block, RejectsInvertedReferenceElement) {
    Mesh m = boxMesh(2, 1, 1, Vector3d(0.2, 0.1, 0.1));
    // Element 1 numbered clockwise about +ζ (mirror image): det(∂X/∂ξ) < 0.
    std::array<int, 8>& c = m.conn[1];
    std::swap(c[1], c[3]);
    std::swap(c[5], c[7]);
    const std::string msg = constructionError(m.conn, m.X);
    EXPECT_NE(msg.find("element 1 "), std::string::npos) << msg;
    EXPECT_NE(msg.find("inverted"), std::string::npos) << msg;
    EXPECT_NE(msg.find("counter-clockwise"), std::string::npos) << msg;  // says what is allowed
}

TEST(Hex8Block, RejectsDegenerateElementButAcceptsThinOne) {
    // Top face 1e-9 of the edge above the bottom: det/(ℓ/2)³ ≈ 2e-9 < 1e-6.
    Mesh flat = boxMesh(1, 1, 1, Vector3d(0.1, 0.1, 1e-10));
    std::string msg = constructionError(flat.conn, flat.X);
    EXPECT_NE(msg.find("element 0 "), std::string::npos) << msg;
    EXPECT_NE(msg.find("degenerate"), std::string::npos) << msg;
    // A collapsed edge (nodes 2 and 6 at the same point) is degenerate at the corner.
    Mesh wedge = boxMesh(1, 1, 1, Vector3d(0.1, 0.1, 0.1));
    wedge.X[wedge.conn[0][6]] = wedge.X[wedge.conn[0][2]];
    msg = constructionError(wedge.conn, wedge.X);
    EXPECT_NE(msg.find("corner"), std::string::npos) << msg;
    // A 1 mm layer of a 10 cm brick is thin, not degenerate.
    const Mesh thin = boxMesh(1, 1, 1, Vector3d(0.1, 0.1, 1e-3));
    EXPECT_EQ(constructionError(thin.conn, thin.X), "");
}

TEST(Hex8Block, RejectsNodeIndexOutsideNodeArrayAndMismatchedArrays) {
    Mesh m = boxMesh(2, 1, 1, Vector3d(0.2, 0.1, 0.1));
    m.conn[1][4] = static_cast<int>(m.X.size());
    const std::string msg = constructionError(m.conn, m.X);
    EXPECT_NE(msg.find("element 1:"), std::string::npos) << msg;

    const Mesh good = boxMesh(2, 1, 1, Vector3d(0.2, 0.1, 0.1));
    const Hex8Block block(good.conn, good.X, MooneyRivlin{});
    Nodes f = zeros(good.X.size() - 1);
    EXPECT_THROW(block.accumulateInternalForces(good.X, f), std::invalid_argument);
}

TEST(Hex8Block, LumpedMassesAreRowSumsAndConserveMass) {
    const double rho = 1150.0;
    // Regular 2×2×2 cubes of 0.05 m: equal shares ρV/8, the centre node gets 8.
    const Mesh m = boxMesh(2, 2, 2, Vector3d(0.1, 0.1, 0.1));
    const Hex8Block block(m.conn, m.X, MooneyRivlin{});
    std::vector<double> mass(m.X.size(), 0.0);
    block.accumulateLumpedMasses(rho, mass);
    const double share = rho * 0.05 * 0.05 * 0.05 / 8.0;
    EXPECT_NEAR(mass[m.id(0, 0, 0)], share, 1e-15);
    EXPECT_NEAR(mass[m.id(1, 0, 0)], 2.0 * share, 1e-15);
    EXPECT_NEAR(mass[m.id(1, 1, 1)], 8.0 * share, 1e-14);

    // Distorted interior: unequal shares, all positive, total ρ·(box volume)
    // because the elements still tile the box exactly.
    Mesh d = boxMesh(3, 3, 3, Vector3d(0.3, 0.2, 0.1));
    distort(d, 0.01, true);
    const Hex8Block distorted(d.conn, d.X, MooneyRivlin{});
    std::vector<double> dm(d.X.size(), 0.0);
    distorted.accumulateLumpedMasses(dm);  // the material's 1150 kg/m³
    double total = 0.0;
    for (double mi : dm) {
        EXPECT_GT(mi, 0.0);
        total += mi;
    }
    EXPECT_NEAR(total, rho * 0.3 * 0.2 * 0.1, 1e-12 * total);  // round-off
    EXPECT_THROW(distorted.accumulateLumpedMasses(0.0, dm), std::invalid_argument);
}

TEST(Hex8Block, CharacteristicLengthOfBricksFollowsInverseSquareSum) {
    // Brick with edges hᵢ: L = (Σ hᵢ⁻²)^(−1/2), in the current configuration.
    const Mesh cube = boxMesh(1, 1, 1, Vector3d(0.02, 0.02, 0.02));
    const Hex8Block c(cube.conn, cube.X, MooneyRivlin{});
    EXPECT_NEAR(c.characteristicLength(0, cube.X), 0.02 / std::sqrt(3.0), 1e-15);

    const Mesh two = boxMesh(2, 1, 1, Vector3d(0.08, 0.03, 0.01));  // bricks 0.04 × 0.03 × 0.01
    const Hex8Block b(two.conn, two.X, MooneyRivlin{});
    const double L = 1.0 / std::sqrt(1.0 / (0.04 * 0.04) + 1.0 / (0.03 * 0.03) + 1.0 / (0.01 * 0.01));
    EXPECT_NEAR(b.characteristicLength(1, two.X), L, 1e-15);
    // Squash the tip face (x = 0.08) to half the height: element 1 tapers and
    // its length drops below element 0's, whose nodes (x ≤ 0.04) stay put.
    Nodes x = two.X;
    for (Vector3d& p : x)
        if (p.x() > 0.05) p.z() *= 0.5;
    const Hex8Length shortest = b.minCharacteristicLength(x);
    EXPECT_EQ(shortest.element, 1);
    EXPECT_LT(shortest.length, 0.9 * L);  // its mean height is 0.75 of the original
    EXPECT_NEAR(b.characteristicLength(0, x), L, 1e-15);
    // The stable step of Eq. 5, and its reduction by damping (ξ = βc/L).
    const double cw = MooneyRivlin{}.dilatationalWaveSpeed();
    EXPECT_NEAR(b.stableTimeStep(two.X), L / cw, 1e-12 * L / cw);
    const double beta = 1e-6;
    const double xi = beta * cw / L;
    EXPECT_NEAR(b.stableTimeStep(two.X, beta), L / cw * (std::sqrt(1.0 + xi * xi) - xi), 1e-12 * L / cw);
    EXPECT_NEAR(b.currentVolume(0, two.X), 0.04 * 0.03 * 0.01, 1e-18);
}

// --- Bending: coarse cantilever against beam theory ---------------------------

// Linear tip deflection of a cantilever 1 m × 0.1 m × 0.1 m (ν = 0.49) under a
// tip shear P along −z, from the tangent stiffness at the reference state
// (central differences of f_int) and a dense solve. Returned as the ratio to
// Timoshenko's δ = PL³/(3EI) + PL/(κGA), κ = 10(1 + ν)/(12 + 11ν) (Cowper).
double cantileverDeflectionRatio(int nx, int ny, int nz, Hex8Integration scheme) {
    const double L = 1.0, b = 0.1, h = 0.1, P = 1.0;
    const Mesh m = boxMesh(nx, ny, nz, Vector3d(L, b, h));
    const MooneyRivlin rubber;
    const Hex8Block block(m.conn, m.X, rubber, scheme);
    const int n = 3 * static_cast<int>(m.X.size());

    Eigen::MatrixXd K(n, n);
    const double d = 1e-8;
    Nodes fp = zeros(m.X.size());
    Nodes fm = zeros(m.X.size());
    for (int j = 0; j < n; ++j) {
        Nodes xp = m.X;
        Nodes xm = m.X;
        xp[j / 3][j % 3] += d;
        xm[j / 3][j % 3] -= d;
        std::fill(fp.begin(), fp.end(), Vector3d::Zero());
        std::fill(fm.begin(), fm.end(), Vector3d::Zero());
        block.accumulateInternalForces(xp, fp);
        block.accumulateInternalForces(xm, fm);
        for (int i = 0; i < n; ++i) K(i, j) = (fp[i / 3][i % 3] - fm[i / 3][i % 3]) / (2.0 * d);
    }
    // Tip shear as a uniform traction: bilinear face shares (¼ of each face's load per node).
    Eigen::VectorXd F = Eigen::VectorXd::Zero(n);
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int node : {m.id(nx, j, k), m.id(nx, j + 1, k), m.id(nx, j + 1, k + 1), m.id(nx, j, k + 1)})
                F[3 * node + 2] -= P / (ny * nz) / 4.0;
    // Clamp: the root section stays plane (u_x = 0) and is held at its centre
    // lines (u_y = 0 on y = b/2, u_z = 0 on z = h/2) but may contract
    // laterally, as beam theory assumes; a full clamp adds a 3D root restraint
    // worth 3 % at ν = 0.49 that beam theory does not have.
    std::vector<int> free;
    for (int i = 0; i < n; ++i) {
        const Vector3d& X = m.X[i / 3];
        const bool root = X.x() == 0.0;
        const bool fixed = root && (i % 3 == 0 || (i % 3 == 1 && std::abs(X.y() - b / 2) < 1e-12) ||
                                    (i % 3 == 2 && std::abs(X.z() - h / 2) < 1e-12));
        if (!fixed) free.push_back(i);
    }
    const int nf = static_cast<int>(free.size());
    Eigen::MatrixXd Kf(nf, nf);
    Eigen::VectorXd Ff(nf);
    for (int i = 0; i < nf; ++i) {
        Ff[i] = F[free[i]];
        for (int j = 0; j < nf; ++j) Kf(i, j) = K(free[i], free[j]);
    }
    const Eigen::VectorXd u = Kf.partialPivLu().solve(Ff);
    const double deflection = Ff.dot(u) / P;  // load-weighted tip deflection (work conjugate)

    const double nu = rubber.params().nu;
    const double E = rubber.youngsModulus(), G = rubber.shearModulus();
    const double I = b * h * h * h / 12.0, A = b * h;
    const double kappa = 10.0 * (1.0 + nu) / (12.0 + 11.0 * nu);
    const double beam = P * L * L * L / (3.0 * E * I) + P * L / (kappa * G * A);
    return deflection / beam;
}

TEST(Hex8Bending, CoarseCantileverTipDeflectionMatchesBeamTheory) {
    // The chosen scheme, 10×2×2 elements (0.1 × 0.05 × 0.05 m, aspect 2),
    // ν = 0.49: measured 0.994 of Timoshenko (0.998 at 20×2×2, 0.979 at 5×2×2
    // with aspect 4, 0.9994 at 40×4×4). The same meshes with FbarGauss2 give
    // 0.78 (10×2×2), 0.97 (20×2×2, cubes), 0.44 (5×2×2): the fully integrated
    // deviatoric part shear-locks in bending unless the elements are cubes.
    const double ratio = cantileverDeflectionRatio(10, 2, 2, Hex8Integration::OnePointHourglass);
    // 1 %: two elements through the depth and the root's 3D stress field
    // (the converged 3D solution is 0.9994 of beam theory).
    EXPECT_NEAR(ratio, 1.0, 0.01);
}

TEST(Hex8Bending, FbarCantileverOfCubesIsWithinFourPercent) {
    // The alternative scheme is sound where it does not lock: cubes, 20×2×2
    // (measured 0.973); 4 % covers the shear locking left in cubes.
    const double ratio = cantileverDeflectionRatio(20, 2, 2, Hex8Integration::FbarGauss2);
    EXPECT_NEAR(ratio, 1.0, 0.04);
}

}  // namespace
}  // namespace catapult::fe
