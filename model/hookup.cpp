// Solving the tensioned hook-up before t = 0 (see builder.h).
#include <cmath>
#include <functional>
#include <stdexcept>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "model/builder.h"
#include "model/errors.h"

namespace catapult {

using namespace SimTK;

namespace {

constexpr double kAngleTolerance = 1e-5;   // rad, bar angle match
constexpr int kMaxIterations = 12;
constexpr int kLoadSteps = 4;    // continuation steps of the first loaded solve

// Starting guess of the static solve: the weight shared between the gears
// by the lever rule, each strut at the stroke where its air spring carries
// its share (on the top-out stop if the preload exceeds it) and each tyre at
// the deflection where it does. The launch bar's weight and the holdback are
// left for Newton's method.
struct Guess {
    Transform pose;
    std::vector<double> strokes;
};

double solveMonotonic(const std::function<double(double)>& f, double target, double lo, double hi) {
    for (int i = 0; i < 200 && hi - lo > 1e-12; ++i) {
        const double mid = 0.5 * (lo + hi);
        (f(mid) < target ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

Guess guessPose(const ModelSpec& spec) {
    const double W = spec.aircraft.mass * spec.deck.gravity;
    const GearSpec& n = spec.gears[0];
    const GearSpec& m = spec.gears[1];
    const double xn = axleExtended(n)[0], xm = axleExtended(m)[0];
    const double Fn = W * (0 - xm) / (xn - xm);
    const double Fm = (W - Fn) / (spec.gears.size() - 1);
    Guess g;
    std::vector<Vec3> axles;
    for (std::size_t i = 0; i < spec.gears.size(); ++i) {
        const GearSpec& gs = spec.gears[i];
        const double F = std::max(i == 0 ? Fn : Fm, 0.0);
        const OleoStrut strut(gs.oleo);
        const double F0 = strut.airForce(0.0);
        const double s = F <= F0 ? -(F0 - F) / gs.oleo.stop_stiffness
                                 : solveMonotonic([&](double x) { return strut.airForce(x); }, F, 0.0, gs.oleo.stroke);
        const AnalyticTyre tyre(gs.tyre);
        const double d = solveMonotonic([&](double x) { return tyre.elasticLoad(x); }, F / gs.wheels, 0.0,
                                        gs.tyre.outer_radius - gs.tyre.rim_radius);
        g.strokes.push_back(s);
        const Vec3 axle = axleExtended(gs) + s * Vec3(strutAxis(gs.rake));
        axles.push_back(Vec3(axle[0], axle[1], gs.tyre.outer_radius - d - axle[2]));  // [2]: origin height it asks for
    }
    // Pitch and height that put the nose and the first main axle where asked
    // (small pitch: z_axle = h + θ·x_axle + z_body).
    const double theta = (axles[0][2] - axles[1][2]) / (axles[0][0] - axles[1][0]);
    const double h = axles[1][2] - axles[1][0] * theta;
    g.pose = Transform(Rotation(-theta, YAxis), Vec3(0, 0, h));
    return g;
}

// Static equilibrium by Newton's method on the planar coordinates.
//
// Unknowns: fuselage pitch, x (unless held) and height; each piston's
// stroke; the shuttle, the bar and the pivot follow (setEngagedPose).
// Equations: zero accelerations at rest (u = 0) of the shuttle (unless the
// fuselage is held: then the aircraft and shuttle together are free to
// roll, no horizontal force acting), of the bar about the deck's y, of the
// pivot and of the pistons. Wheel spin and the lateral degrees of freedom
// carry no load at rest and stay put. The Jacobian is by central
// differences; steps are limited and backtracked on the residual weighted to
// a fraction of the weight (the contacts and stops are piecewise smooth).
class StaticSolve {
public:
    StaticSolve(const LaunchModel& m, bool hold_x) : m_(m), hold_x_(hold_x) {
        n_ = (hold_x ? 2 : 3) + static_cast<int>(m.pistons.size());
        const double W = m.spec.aircraft.mass * m.spec.deck.gravity;
        w_.resize(n_);
        int k = 0;
        w_[k++] = m.spec.aircraft.Iyy / W;  // bar: rad/s² → N·m per (W · 1 m)
        if (!hold_x) w_[k++] = m.spec.aircraft.mass / W;
        w_[k++] = m.spec.aircraft.Iyy / W;  // pivot
        for (const GearSpec& g : m.spec.gears) w_[k++] = g.unsprung_mass / W;
    }

    // Solve from the pose in s; s ends at rest in equilibrium.
    void solve(State& s) const {
        s.updU() = 0;
        s.updZ() = 0;
        ::Eigen::VectorXd x = unknowns(s), F = residual(s, x);
        double merit = w_.cwiseProduct(F).norm();
        ::Eigen::MatrixXd J(n_, n_);
        for (int it = 0; it < kMaxNewton && merit >= kMeritTolerance; ++it) {
            for (int j = 0; j < n_; ++j) {
                ::Eigen::VectorXd xp = x, xm = x;
                xp[j] += kStep;
                xm[j] -= kStep;
                J.col(j) = (residual(s, xp) - residual(s, xm)) / (2 * kStep);
            }
            ::Eigen::VectorXd dx = J.partialPivLu().solve(-F);
            if (!dx.allFinite()) break;
            const double big = dx.cwiseAbs().maxCoeff();
            if (big > kMaxMove) dx *= kMaxMove / big;
            double lambda = 1.0;
            ::Eigen::VectorXd xt, Ft;
            double mt = merit;
            for (int ls = 0; ls < 40; ++ls, lambda *= 0.5) {
                xt = x + lambda * dx;
                Ft = residual(s, xt);
                mt = w_.cwiseProduct(Ft).norm();
                if (mt < merit) break;
            }
            if (!(mt < merit)) break;  // no descent: stalled
            x = xt;
            F = Ft;
            merit = mt;
        }
        residual(s, x);
        if (merit >= kMeritTolerance)
            throw std::runtime_error(fmt::format(
                "hook-up: the static equilibrium did not converge (residual {:.3g} of the weight)", merit));
    }

private:
    static constexpr int kMaxNewton = 60;
    static constexpr double kStep = 1e-7;             // m or rad
    static constexpr double kMaxMove = 0.05;          // m or rad per Newton step
    static constexpr double kMeritTolerance = 1e-10;  // of the weight

    ::Eigen::VectorXd unknowns(const State& s) const {
        m_.system.realize(s, Stage::Position);
        const Transform& X = m_.fuselage.getBodyTransform(s);
        ::Eigen::VectorXd x(n_);
        int k = 0;
        x[k++] = pitchAngle(X.R());
        if (!hold_x_) x[k++] = X.p()[0];
        else x0_ = X.p()[0];
        x[k++] = X.p()[2];
        for (const auto& p : m_.pistons) x[k++] = p.getOneQ(s, 0);
        return x;
    }

    ::Eigen::VectorXd residual(State& s, const ::Eigen::VectorXd& x) const {
        int k = 0;
        const double theta = x[k++];
        const double px = hold_x_ ? x0_ : x[k++];
        const double pz = x[k++];
        m_.setEngagedPose(s, Transform(Rotation(-theta, YAxis), Vec3(px, 0, pz)));
        for (const auto& p : m_.pistons) p.setOneQ(s, 0, x[k++]);
        m_.system.realize(s, Stage::Acceleration);
        const Vector& udot = s.getUDot();
        ::Eigen::VectorXd F(n_);
        k = 0;
        F[k++] = udot[m_.launch_bar.getFirstUIndex(s) + 1];  // bar about the deck's y
        if (!hold_x_) F[k++] = udot[m_.shuttle.getFirstUIndex(s)];
        F[k++] = udot[m_.pivot.getFirstUIndex(s)];
        for (const auto& p : m_.pistons) F[k++] = udot[p.getFirstUIndex(s)];
        return F;
    }

    const LaunchModel& m_;
    bool hold_x_;
    int n_ = 0;
    ::Eigen::VectorXd w_;
    mutable double x0_ = 0;
};

}  // namespace

Hookup solveHookup(const ModelSpec& spec) {
    const auto& lb = spec.launch_bar;
    const double L = lb.length;
    const Guess guess = guessPose(spec);
    const Transform& X_GB0 = guess.pose;
    const Vec3 pivot0 = X_GB0 * (axleExtended(spec.gears[0]) + Vec3(lb.pivot_x, 0, lb.pivot_z));  // on the cylinder
    // The bar reaching below the deck from its pivot cannot be hooked up.
    auto checkTowHeight = [&](double tow, double pivot_z) {
        if (tow >= 0.0) return;
        throw InputError(spec.source, 0, fmt::format(
            "<launch_bar> attribute 'angle': {:.2f} deg cannot be assembled: the bar would reach "
            "{:.3f} m below the deck from its pivot {:.3f} m above it (allowed up to {:.2f} deg)",
            lb.angle * 180 / Pi, -tow, pivot_z, std::asin(std::min(1.0, pivot_z / L)) * 180 / Pi));
    };

    // Phase A: the aircraft on its gear, engine idle, no tension, no holdback.
    BuildOptions opt;
    opt.tow_height = pivot0[2] - L * std::sin(lb.angle);
    checkTowHeight(opt.tow_height, pivot0[2]);
    opt.load_factor = 0.0;
    auto a = std::make_unique<LaunchModel>(spec, opt);
    State s = a->system.getDefaultState();
    a->setEngagedPose(s, X_GB0);
    for (std::size_t i = 0; i < spec.gears.size(); ++i)
        a->pistons[i].setOneQ(s, 0, guess.strokes[i]);
    HoldbackGeometry detached;
    detached.attached = false;
    a->holdback->setGeometry(s, detached);
    StaticSolve(*a, true).solve(s);

    // Hook the holdback up: anchor on the deck, aft of the fitting, unloaded.
    a->system.realize(s, Stage::Position);
    const Vec3 fit = a->holdback->fittingLocation(s);
    const double Lh = spec.holdback.length;
    if (fit[2] >= Lh) throw InputError(spec.source, 0, fmt::format("<holdback> attribute 'length': {} m does not reach the deck from the fitting {:.3f} m above it",
        Lh, fit[2]));
    HoldbackGeometry hg;
    hg.anchor_G = Vec3(fit[0] - std::sqrt(Lh * Lh - fit[2] * fit[2]), 0, 0);
    hg.rest_length = Lh;

    // Phase B: full thrust and take-tension; adjust the shuttle's engagement
    // height until the tensioned bar sits at its specified angle. The first
    // solve applies the load in steps (continuation), each from the last.
    Hookup h;
    std::unique_ptr<LaunchModel> prev = std::move(a);
    double tow_prev = 0, phi_prev = 0;
    auto solveLoaded = [&](double factor, bool prestretch) {
        opt.load_factor = factor;
        auto b = std::make_unique<LaunchModel>(spec, opt);
        State sb = transferState(*b, *prev, s);
        sb.updU() = 0;
        // The aircraft hangs from the shuttle in the tree: keep its pose
        // when the tow height changes, the bar taking up the difference.
        prev->system.realize(s, Stage::Position);
        b->setEngagedPose(sb, prev->fuselage.getBodyTransform(s));
        b->holdback->setGeometry(sb, hg);
        if (prestretch) {
            // Start with the holdback taut (its unloaded length is a kink):
            // the aircraft moved forward by the elongation under the pull
            // the holdback will hold.
            const double pull = factor * (spec.catapult.profile.take_tension + spec.aircraft.engine.static_thrust);
            const double cos_h = std::sqrt(Lh * Lh - fit[2] * fit[2]) / Lh;
            const ReleaseElement& el = b->holdback->element();
            // Up to its peak the element's force rises with the elongation
            // (a calibrated backbone falls after it, before the fracture).
            const double d = solveMonotonic([&](double e) { return el.evaluate(e, 0.0, {}).force; },
                                            pull / cos_h, 0.0, el.peakElongation());
            b->system.realize(sb, Stage::Position);
            const Transform X = b->fuselage.getBodyTransform(sb);
            b->setEngagedPose(sb, Transform(X.R(), X.p() + Vec3(d / cos_h, 0, 0)));
        }
        StaticSolve(*b, false).solve(sb);
        s = sb;
        prev = std::move(b);
    };
    for (int step = 1; step < kLoadSteps; ++step) solveLoaded(double(step) / kLoadSteps, step == 1);
    for (int it = 0; it < kMaxIterations; ++it) {
        solveLoaded(1.0, kLoadSteps == 1 && it == 0);
        LaunchModel* b = prev.get();
        State& sb = s;
        b->system.realize(sb, Stage::Position);
        const double phi = b->launchBarAngle(sb);
        const double pivot_z = b->launch_bar.getBodyOriginLocation(sb)[2];
        h.iterations = it + 1;
        if (std::abs(phi - lb.angle) < kAngleTolerance) {
            h.model = std::move(prev);
            break;
        }
        // Fixed point first (the bar's pivot height as if it stayed put), then
        // secant steps: at large angles the bar's pull moves the pivot enough
        // for the fixed point to converge slowly.
        double next = pivot_z - L * std::sin(lb.angle);
        if (it > 0 && std::abs(phi - phi_prev) > 1e-12)
            next = opt.tow_height - (phi - lb.angle) * (opt.tow_height - tow_prev) / (phi - phi_prev);
        tow_prev = opt.tow_height;
        phi_prev = phi;
        opt.tow_height = next;
        checkTowHeight(opt.tow_height, pivot_z);
    }
    if (!h.model) throw std::runtime_error(fmt::format(
        "hook-up: the launch bar angle did not converge in {} iterations", kMaxIterations));
    h.state = s;
    h.tow_height = opt.tow_height;
    h.model->system.realize(h.state, Stage::Acceleration);
    // Standing on the rims is not a hook-up the tyre law can describe.
    for (std::size_t g = 0; g < spec.gears.size(); ++g) {
        const GearForce& gear = *h.model->gears[g];
        if (const auto rim = gear.tyreOnRim(gear.report(h.state)))
            throw InputError(spec.source, 0, fmt::format(
                "<gear name=\"{}\"><tyre> attribute 'stiffness': the tyre is pressed down to its rim in the "
                "tensioned hook-up (deflection {:.4f} m, limit outer_radius - rim_radius = {:.4f} m); allowed: "
                "a stiffer tyre or a lighter load", spec.gears[g].name, rim->deflection, rim->limit));
    }
    h.shuttle_start = h.model->shuttle.getOneQ(h.state, 0);
    return h;
}

}  // namespace catapult
