// The finite-difference NLP on Ipopt: hs071 solved with forward and central
// differences on one and more threads, the difference formulas' order and
// their one-sided turns at the bounds, the evaluation cache, an infeasible
// problem, failing and throwing evaluators, badly scaled variables, bad input
// and the status names.
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "study/fd_nlp.h"

namespace catapult {
namespace detail {
// study/fd_nlp.cpp's window for these tests into the difference formulas (not
// in its header): ∇f and the row-major Jacobian of g wrt y = x/s at x.
bool fdNlpScaledDerivatives(const std::vector<NlpVariable>& variables, const std::vector<NlpConstraint>& constraints,
                            const NlpEvaluator& evaluate, const NlpSettings& settings, const std::vector<double>& x,
                            std::vector<double>& grad_f, std::vector<double>& jac_g, int& evaluations);
}  // namespace detail

namespace {

// Hock & Schittkowski no. 71 (the header's test problem).
std::vector<NlpVariable> hs071Variables() {
    const double start[] = {1, 5, 5, 1};
    std::vector<NlpVariable> v(4);
    for (int i = 0; i < 4; ++i) {
        v[i].name = "x" + std::to_string(i + 1);
        v[i].lower = 1;
        v[i].upper = 5;
        v[i].start = start[i];
    }
    return v;
}

std::vector<NlpConstraint> hs071Constraints() {
    NlpConstraint product{"product", 25, kNoBound}, squares{"sum_of_squares", 40, 40};
    return {product, squares};
}

bool hs071(const std::vector<double>& x, NlpValues& out) {
    out.objective = x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
    out.constraints = {x[0] * x[1] * x[2] * x[3], x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3]};
    return true;
}

const std::vector<double> kHs071Optimum = {1, 4.7429994, 3.8211503, 1.3794082};
constexpr double kHs071Objective = 17.0140173;

void expectHs071Optimum(const NlpResult& r, double x_tolerance, double f_relative_tolerance) {
    EXPECT_TRUE(r.success) << r.status_name << ": " << r.status_message;
    ASSERT_EQ(r.x.size(), 4u);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.x[i], kHs071Optimum[i], x_tolerance) << "x" << i + 1;
    EXPECT_NEAR(r.values.objective, kHs071Objective, f_relative_tolerance * kHs071Objective);
}

TEST(FdNlp, Hs071CentralDifferencesReachTheKnownOptimum) {
    const NlpResult r = solveNlp(hs071Variables(), hs071Constraints(), hs071, NlpSettings{});
    EXPECT_EQ(r.status_name, "Solve_Succeeded");
    EXPECT_EQ(r.status, 0);
    // x* is quoted to 7–8 digits; central differences (h = 1e-3) err by
    // O(h²) ≈ 1e-6 in the derivatives, well inside both tolerances.
    expectHs071Optimum(r, 1e-4, 1e-6);
    EXPECT_GT(r.iterations, 0);
    EXPECT_GT(r.evaluations, r.iterations);
    EXPECT_GT(r.wall_time, 0.0);
}

TEST(FdNlp, Hs071ForwardDifferencesReachTheKnownOptimumLessClosely) {
    NlpSettings s;
    s.scheme = DifferenceScheme::Forward;
    const NlpResult r = solveNlp(hs071Variables(), hs071Constraints(), hs071, s);
    EXPECT_EQ(r.status_name, "Solve_Succeeded");
    // Forward differences err by O(h) = 1e-3 (relative) in the derivatives,
    // which moves the computed KKT point by up to that order.
    expectHs071Optimum(r, 1e-3, 1e-5);
}

TEST(FdNlp, Hs071OnTwoJobsGivesTheSameOptimumAsOnOne) {
    NlpSettings s;
    const NlpResult one = solveNlp(hs071Variables(), hs071Constraints(), hs071, s);
    s.jobs = 2;
    const NlpResult two = solveNlp(hs071Variables(), hs071Constraints(), hs071, s);
    expectHs071Optimum(two, 1e-4, 1e-6);
    // The stencil and the arithmetic on its values do not depend on the
    // order the threads finish in: the runs agree to rounding, and exactly so
    // in the number of points.
    ASSERT_EQ(two.x.size(), one.x.size());
    for (std::size_t i = 0; i < one.x.size(); ++i) EXPECT_NEAR(two.x[i], one.x[i], 1e-9) << "x" << i + 1;
    EXPECT_NEAR(two.values.objective, one.values.objective, 1e-9);
    EXPECT_EQ(two.evaluations, one.evaluations);
    EXPECT_EQ(two.iterations, one.iterations);
}

TEST(FdNlp, StencilPointsAreEvaluatedOnAsManyThreadsAsJobs) {
    std::atomic<int> active{0}, most{0};
    auto slow = [&](const std::vector<double>& x, NlpValues& out) {
        const int now = ++active;
        for (int seen = most.load(); now > seen && !most.compare_exchange_weak(seen, now);) {
        }
        // Long enough for the other threads to start their points meanwhile.
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        --active;
        return hs071(x, out);
    };
    NlpSettings s;
    s.jobs = 3;
    s.max_iterations = 2;
    solveNlp(hs071Variables(), hs071Constraints(), slow, s);
    EXPECT_LE(most.load(), 3);
    EXPECT_GE(most.load(), 2) << "no two evaluations ever ran at once";
}

// f = e^{x1} + 100 e^{x2/10}, g = sin(x1) e^{x2/10}, x2 on a scale of 10:
// the difference formulas' error against the exact derivatives, wrt y = x/s.
struct DerivativeErrors {
    std::vector<double> errors;  // ∂f/∂y1, ∂f/∂y2, ∂g/∂y1, ∂g/∂y2
};

DerivativeErrors smoothDerivativeErrors(DifferenceScheme scheme, double relative_step) {
    std::vector<NlpVariable> v(2);
    v[0].name = "a";
    v[1].name = "b";
    v[1].scale = 10;
    const std::vector<NlpConstraint> c = {{"wave", -kNoBound, kNoBound}};
    auto evaluate = [](const std::vector<double>& x, NlpValues& out) {
        out.objective = std::exp(x[0]) + 100 * std::exp(x[1] / 10);
        out.constraints = {std::sin(x[0]) * std::exp(x[1] / 10)};
        return true;
    };
    NlpSettings s;
    s.scheme = scheme;
    s.relative_step = relative_step;
    const std::vector<double> x = {0.3, 2.0};
    std::vector<double> grad, jac;
    int evaluations = 0;
    EXPECT_TRUE(detail::fdNlpScaledDerivatives(v, c, evaluate, s, x, grad, jac, evaluations));
    const double e2 = std::exp(x[1] / 10);
    // ∂/∂y_i = s_i ∂/∂x_i.
    const double exact[] = {std::exp(x[0]), 10 * (100 * e2 / 10), std::cos(x[0]) * e2, 10 * (std::sin(x[0]) * e2 / 10)};
    const double fd[] = {grad[0], grad[1], jac[0], jac[1]};
    DerivativeErrors d;
    for (int k = 0; k < 4; ++k) d.errors.push_back(std::abs(fd[k] - exact[k]));
    return d;
}

TEST(FdNlp, CentralDifferenceErrorFallsFourfoldWhenTheStepHalves) {
    const DerivativeErrors coarse = smoothDerivativeErrors(DifferenceScheme::Central, 0.02);
    const DerivativeErrors fine = smoothDerivativeErrors(DifferenceScheme::Central, 0.01);
    for (int k = 0; k < 4; ++k) {
        // O(h²): the ratio is 4 up to the next term's relative size, O(h²) ≈ 4e-4.
        EXPECT_NEAR(coarse.errors[k] / fine.errors[k], 4.0, 0.05)
            << "derivative " << k << ": error " << coarse.errors[k] << " at h, " << fine.errors[k] << " at h/2";
        EXPECT_GT(fine.errors[k], 1e-9) << "derivative " << k << ": truncation, not rounding, is measured";
    }
}

TEST(FdNlp, ForwardDifferenceErrorFallsTwofoldWhenTheStepHalves) {
    const DerivativeErrors coarse = smoothDerivativeErrors(DifferenceScheme::Forward, 0.02);
    const DerivativeErrors fine = smoothDerivativeErrors(DifferenceScheme::Forward, 0.01);
    for (int k = 0; k < 4; ++k) {
        // O(h): the ratio is 2 up to the next term's relative size, O(h) ≈ 1e-2.
        EXPECT_NEAR(coarse.errors[k] / fine.errors[k], 2.0, 0.05)
            << "derivative " << k << ": error " << coarse.errors[k] << " at h, " << fine.errors[k] << " at h/2";
    }
}

// f = e^x on [lower, upper] at x: ∂f/∂x by the scheme, and every point the
// evaluator was asked for.
struct BoundedDerivative {
    double derivative = 0;
    std::vector<double> points;
};

BoundedDerivative boundedDerivative(DifferenceScheme scheme, double lower, double upper, double x, double h) {
    std::vector<NlpVariable> v(1);
    v[0].name = "x";
    v[0].lower = lower;
    v[0].upper = upper;
    v[0].start = x;
    BoundedDerivative d;
    std::mutex mutex;
    auto evaluate = [&](const std::vector<double>& p, NlpValues& out) {
        std::lock_guard<std::mutex> lock(mutex);
        d.points.push_back(p[0]);
        out.objective = std::exp(p[0]);
        return true;
    };
    NlpSettings s;
    s.scheme = scheme;
    s.relative_step = h;
    s.jobs = 2;
    std::vector<double> grad, jac;
    int evaluations = 0;
    EXPECT_TRUE(detail::fdNlpScaledDerivatives(v, {}, evaluate, s, {x}, grad, jac, evaluations));
    d.derivative = grad.at(0);
    return d;
}

TEST(FdNlp, AFitsGradientByItsTermsVanishesWhereTheFitIsExact) {
    // f = (t(x) − c)² with t = eˣ and c = e (exact fit at x = 1): ∇f = 0 there.
    // Differences of f itself leave t'·t''·h² = e²h² (the central
    // difference of a square); through the terms (chain rule) the gradient
    // is 2(t − c)·t' = 0 to round-off.
    const double c = std::exp(1.0);
    const auto make = [&](bool with_terms) {
        return [=](const std::vector<double>& x, NlpValues& out) {
            const double t = std::exp(x[0]);
            out.objective = (t - c) * (t - c);
            if (with_terms) {
                out.terms = {t};
                out.term_weights = {2 * (t - c)};
            }
            return true;
        };
    };
    const std::vector<NlpVariable> v{{"x", -5, 5, 1, 1}};
    NlpSettings s;
    s.relative_step = 1e-2;
    std::vector<double> grad, jac;
    int evaluations = 0;
    ASSERT_TRUE(detail::fdNlpScaledDerivatives(v, {}, make(false), s, {1.0}, grad, jac, evaluations));
    const double plain = grad[0];
    ASSERT_TRUE(detail::fdNlpScaledDerivatives(v, {}, make(true), s, {1.0}, grad, jac, evaluations));
    const double chained = grad[0];
    const double h = 1e-2;
    // The square's central difference is e²h²·(1 + O(h²)): 5 % is far above the 1e-4 of the next term.
    EXPECT_NEAR(plain, c * c * h * h, 0.05 * c * c * h * h) << "the square's central difference";
    // The chain rule's weight 2(t − c) vanishes at x = 1 to round-off (eˣ at 1 is c itself).
    EXPECT_NEAR(chained, 0.0, 1e-12);
    // Away from the fit both agree with 2(t − c)t' (to the O(h²) of each).
    const double x1 = 1.3, exact = 2 * (std::exp(x1) - c) * std::exp(x1);
    ASSERT_TRUE(detail::fdNlpScaledDerivatives(v, {}, make(true), s, {x1}, grad, jac, evaluations));
    // The central difference of eˣ is off by h²/6 ≈ 1.7e-5 of itself; 1e-3 leaves room.
    EXPECT_NEAR(grad[0], exact, 1e-3 * std::abs(exact));
}

TEST(FdNlp, AStepAtAnUpperBoundIsTakenBackward) {
    const double h = 1e-3, e = std::exp(1.0);
    for (DifferenceScheme scheme : {DifferenceScheme::Forward, DifferenceScheme::Central}) {
        SCOPED_TRACE(scheme == DifferenceScheme::Forward ? "forward" : "central");
        const BoundedDerivative d = boundedDerivative(scheme, 0, 1, 1, h);
        for (double p : d.points) EXPECT_LE(p, 1.0) << "evaluated beyond the upper bound";
        // One-sided and of the scheme's order: forward turned backward errs by
        // ≈ h/2·f'', the three-point formula by ≈ h²/3·f'''.
        if (scheme == DifferenceScheme::Forward) {
            EXPECT_EQ(std::set<double>(d.points.begin(), d.points.end()), (std::set<double>{1 - h, 1}));
            EXPECT_NEAR(d.derivative, e, h * e);
        } else {
            EXPECT_EQ(std::set<double>(d.points.begin(), d.points.end()), (std::set<double>{1 - 2 * h, 1 - h, 1}));
            EXPECT_NEAR(d.derivative, e, h * h * e);
        }
    }
}

TEST(FdNlp, AStepAtALowerBoundIsTakenForward) {
    const double h = 1e-3;
    const BoundedDerivative d = boundedDerivative(DifferenceScheme::Central, 0, 1, 0, h);
    EXPECT_EQ(std::set<double>(d.points.begin(), d.points.end()), (std::set<double>{0, h, 2 * h}));
    EXPECT_NEAR(d.derivative, 1.0, h * h);  // the three-point formula: ≈ h²/3·f''' off
}

TEST(FdNlp, BoundsNarrowerThanTheStepShrinkIt) {
    const double h = 1e-3, lower = 0.5, upper = 0.5 + 1.5 * h, x = 0.5 + 0.75 * h;
    for (DifferenceScheme scheme : {DifferenceScheme::Forward, DifferenceScheme::Central}) {
        SCOPED_TRACE(scheme == DifferenceScheme::Forward ? "forward" : "central");
        const BoundedDerivative d = boundedDerivative(scheme, lower, upper, x, h);
        for (double p : d.points) {
            EXPECT_GE(p, lower);
            EXPECT_LE(p, upper);
        }
        // Steps of 0.75h (and 0.375h): still within the scheme's error bound for h.
        EXPECT_NEAR(d.derivative, std::exp(x), (scheme == DifferenceScheme::Forward ? h : h * h) * std::exp(x));
    }
    const BoundedDerivative fixed = boundedDerivative(DifferenceScheme::Central, 0.5, 0.5, 0.5, h);
    // No stencil: the one evaluation is of x itself (an objective of terms
    // takes its chain rule's weights there).
    EXPECT_EQ(std::set<double>(fixed.points.begin(), fixed.points.end()), std::set<double>{0.5}) << "a fixed variable needs no stencil";
    EXPECT_EQ(fixed.derivative, 0.0);
}

TEST(FdNlp, ASolveOnAnUpperBoundNeverEvaluatesBeyondIt) {
    // min (x − 2)² on [0, 1]: the optimum is the bound x = 1, where the
    // forward step must be taken backward.
    std::vector<NlpVariable> v(1);
    v[0].name = "x";
    v[0].lower = 0;
    v[0].upper = 1;
    v[0].start = 0.5;
    std::atomic<int> outside{0};
    auto evaluate = [&](const std::vector<double>& x, NlpValues& out) {
        if (x[0] < 0 || x[0] > 1) ++outside;
        out.objective = (x[0] - 2) * (x[0] - 2);
        return true;
    };
    NlpSettings s;
    s.scheme = DifferenceScheme::Forward;
    std::vector<NlpRecord> records;
    const NlpResult r = solveNlp(v, {}, evaluate, s, [&](const NlpRecord& rec) { records.push_back(rec); });
    EXPECT_TRUE(r.success) << r.status_name;
    EXPECT_NEAR(r.x.at(0), 1.0, 1e-6);  // the barrier's iterates reach the bound to about tol
    EXPECT_EQ(outside.load(), 0);
    const double h = s.relative_step;
    bool backward = false;
    for (const NlpRecord& p : records) {
        if (p.purpose != "point" || p.x[0] + h <= 1) continue;
        for (const NlpRecord& g : records)
            backward = backward || (g.purpose == "gradient" && std::abs(g.x[0] - (p.x[0] - h)) < 1e-15);
    }
    EXPECT_TRUE(backward) << "no backward step from a point within h of the bound";
}

TEST(FdNlp, EachDistinctPointIsEvaluatedOnceAndNumberedInOrder) {
    for (int jobs : {1, 2}) {
        SCOPED_TRACE("jobs " + std::to_string(jobs));
        std::atomic<int> calls{0};
        auto counted = [&](const std::vector<double>& x, NlpValues& out) {
            ++calls;
            return hs071(x, out);
        };
        std::vector<NlpRecord> records;
        NlpSettings s;
        s.jobs = jobs;
        const NlpResult r = solveNlp(hs071Variables(), hs071Constraints(), counted, s,
                                     [&](const NlpRecord& rec) { records.push_back(rec); });
        expectHs071Optimum(r, 1e-4, 1e-6);
        std::set<std::vector<double>> distinct;
        for (const NlpRecord& rec : records) distinct.insert(rec.x);
        EXPECT_EQ(r.evaluations, calls.load());
        EXPECT_EQ(static_cast<std::size_t>(r.evaluations), records.size());
        EXPECT_EQ(distinct.size(), records.size()) << "a point was evaluated twice";
        for (std::size_t i = 0; i < records.size(); ++i) {
            EXPECT_EQ(records[i].evaluation, static_cast<int>(i + 1));
            EXPECT_TRUE(records[i].purpose == "point" || records[i].purpose == "gradient") << records[i].purpose;
            EXPECT_TRUE(records[i].ok);
        }
    }
}

TEST(FdNlp, Hs071WithAnUnreachableSumIsInfeasible) {
    // x1 + x2 ≥ 20 while both are at most 5.
    std::vector<NlpConstraint> c = hs071Constraints();
    c.push_back({"sum12", 20, kNoBound});
    auto evaluate = [](const std::vector<double>& x, NlpValues& out) {
        hs071(x, out);
        out.constraints.push_back(x[0] + x[1]);
        return true;
    };
    const NlpResult r = solveNlp(hs071Variables(), c, evaluate, NlpSettings{});
    EXPECT_TRUE(r.infeasible);
    EXPECT_EQ(r.status_name, "Infeasible_Problem_Detected");
    EXPECT_EQ(r.status, 2);
    EXPECT_FALSE(r.success);
}

// hs071 failing (returning false, or throwing) where x1 > 1.1: Ipopt's
// second trial step goes there (the optimum has x1 = 1, the start too).
template <class Failure>
NlpResult hs071FailingBeyond(double x1_limit, Failure fail, int& failures) {
    std::atomic<int> failed{0};
    auto evaluate = [&](const std::vector<double>& x, NlpValues& out) {
        if (x[0] > x1_limit) {
            ++failed;
            return fail();
        }
        return hs071(x, out);
    };
    const NlpResult r = solveNlp(hs071Variables(), hs071Constraints(), evaluate, NlpSettings{});
    failures = failed.load();
    return r;
}

TEST(FdNlp, Hs071FailingInPartOfTheDomainStillConverges) {
    int failures = 0;
    const NlpResult r = hs071FailingBeyond(1.1, [] { return false; }, failures);
    EXPECT_GT(failures, 0) << "the iterates never reached the failing region";
    expectHs071Optimum(r, 1e-4, 1e-6);
}

TEST(FdNlp, Hs071ThrowingInPartOfTheDomainIsFailingThere) {
    int failures = 0, throws = 0;
    const NlpResult failing = hs071FailingBeyond(1.1, [] { return false; }, failures);
    const NlpResult throwing = hs071FailingBeyond(
        1.1, []() -> bool { throw std::runtime_error("the simulation diverged"); }, throws);
    EXPECT_GT(throws, 0);
    EXPECT_EQ(throws, failures);
    expectHs071Optimum(throwing, 1e-4, 1e-6);
    EXPECT_EQ(throwing.evaluations, failing.evaluations);
    ASSERT_EQ(throwing.x.size(), failing.x.size());
    for (std::size_t i = 0; i < failing.x.size(); ++i) EXPECT_EQ(throwing.x[i], failing.x[i]) << "x" << i + 1;
}

TEST(FdNlp, AnEvaluatorThatAlwaysThrowsFailsTheSolveWithoutACrash) {
    auto evaluate = [](const std::vector<double>&, NlpValues&) -> bool { throw std::runtime_error("no model"); };
    std::vector<NlpRecord> records;
    const NlpResult r = solveNlp(hs071Variables(), hs071Constraints(), evaluate, NlpSettings{},
                                 [&](const NlpRecord& rec) { records.push_back(rec); });
    EXPECT_FALSE(r.success);
    EXPECT_EQ(r.status_name, "Invalid_Number_Detected") << r.status_message;
    ASSERT_FALSE(records.empty());
    for (const NlpRecord& rec : records) EXPECT_FALSE(rec.ok);
}

TEST(FdNlp, Hs071FailingAtAStencilPointTakesTheOtherSide) {
    // x1 > 1.05 is within a step of accepted iterates: the stencil points
    // there fail, and the derivative is taken on the other side of x1.
    int failures = 0;
    const NlpResult r = hs071FailingBeyond(1.05, [] { return false; }, failures);
    EXPECT_GT(failures, 0);
    EXPECT_TRUE(r.success) << r.status_name << ": " << r.status_message;
    expectHs071Optimum(r, 1e-4, 1e-6);
}

TEST(FdNlp, Hs071FailingOnTheOnlySideOfABoundStops) {
    // At the optimum's x1 = 1, its lower bound, the stencil can only go up,
    // to 1 + h and 1 + 2h; failing beyond 1 + 1.5h, no derivative can be
    // formed and Ipopt gives up on the invalid number (fd_nlp.h).
    int failures = 0;
    const NlpResult r = hs071FailingBeyond(1.0015, [] { return false; }, failures);
    EXPECT_GT(failures, 0);
    EXPECT_FALSE(r.success);
    EXPECT_EQ(r.status_name, "Invalid_Number_Detected") << r.status_message;
}

TEST(FdNlp, Hs071WithVariablesOfVeryDifferentScalesReachesTheSameOptimum) {
    // u1 = 1e-4·x1 and u4 = 1e2·x4, each with its scale: Ipopt sees the same
    // well-scaled problem.
    const double k1 = 1e-4, k4 = 1e2;
    std::vector<NlpVariable> v = hs071Variables();
    for (auto [i, k] : {std::pair<int, double>{0, k1}, {3, k4}}) {
        v[i].lower *= k;
        v[i].upper *= k;
        v[i].start *= k;
        v[i].scale = k;
    }
    auto evaluate = [&](const std::vector<double>& u, NlpValues& out) {
        return hs071({u[0] / k1, u[1], u[2], u[3] / k4}, out);
    };
    const NlpResult r = solveNlp(v, hs071Constraints(), evaluate, NlpSettings{});
    ASSERT_EQ(r.x.size(), 4u);
    NlpResult unscaled = r;
    unscaled.x = {r.x[0] / k1, r.x[1], r.x[2], r.x[3] / k4};
    expectHs071Optimum(unscaled, 1e-4, 1e-6);
}

void expectInvalid(const std::function<void()>& solve, const std::string& named) {
    try {
        solve();
        ADD_FAILURE() << "no std::invalid_argument naming " << named;
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(named), std::string::npos)
            << "message: " << e.what() << "; expected to name " << named;
    }
}

TEST(FdNlp, InconsistentInputIsRejectedNamingTheVariable) {
    const std::vector<NlpConstraint> c = hs071Constraints();
    auto solveWith = [&](std::vector<NlpVariable> v, NlpSettings s = {}) {
        return [v, s, c] { solveNlp(v, c, hs071, s); };
    };
    std::vector<NlpVariable> v = hs071Variables();
    v[2].lower = 6;
    expectInvalid(solveWith(v), "'x3'");
    v = hs071Variables();
    v[1].start = 5.5;
    expectInvalid(solveWith(v), "'x2'");
    v = hs071Variables();
    v[3].scale = 0;
    expectInvalid(solveWith(v), "'x4'");
    v = hs071Variables();
    v[0].start = std::nan("");
    expectInvalid(solveWith(v), "'x1'");
    NlpSettings s;
    s.jobs = 0;
    expectInvalid(solveWith(hs071Variables(), s), "jobs");
    s = {};
    s.relative_step = 0;
    expectInvalid(solveWith(hs071Variables(), s), "relative_step");
    expectInvalid([&] { solveNlp({}, c, hs071, {}); }, "no variables");
    std::vector<NlpConstraint> bad = c;
    bad[1].lower = 41;
    expectInvalid([&] { solveNlp(hs071Variables(), bad, hs071, {}); }, "'sum_of_squares'");
}

TEST(FdNlp, AWrongNumberOfConstraintValuesIsAnError) {
    auto short_of_one = [](const std::vector<double>& x, NlpValues& out) {
        hs071(x, out);
        out.constraints.pop_back();
        return true;
    };
    EXPECT_THROW(solveNlp(hs071Variables(), hs071Constraints(), short_of_one, NlpSettings{}), std::invalid_argument);
}

TEST(FdNlp, AnExceptionFromTheCallbackStopsTheSolveAndIsRethrown) {
    int seen = 0;
    auto stop = [&](const NlpRecord&) {
        if (++seen == 3) throw std::runtime_error("enough");
    };
    EXPECT_THROW(solveNlp(hs071Variables(), hs071Constraints(), hs071, NlpSettings{}, stop), std::runtime_error);
    // The stencil batch under way finishes; Ipopt asks for nothing after it.
    EXPECT_LE(seen, 9);
}

TEST(FdNlp, IpoptStatusNamesCoverTheInstalledEnumerators) {
    EXPECT_EQ(ipoptStatusName(0), "Solve_Succeeded");
    EXPECT_EQ(ipoptStatusName(2), "Infeasible_Problem_Detected");
    EXPECT_EQ(ipoptStatusName(-1), "Maximum_Iterations_Exceeded");
    EXPECT_EQ(ipoptStatusName(-13), "Invalid_Number_Detected");
    EXPECT_EQ(ipoptStatusName(-199), "Internal_Error");
    EXPECT_EQ(ipoptStatusName(7), "Unknown_Status_7");
    EXPECT_EQ(ipoptStatusName(-5), "Unknown_Status_-5");
    // Every ApplicationReturnStatus of Ipopt 3.11 (IpReturnCodes_inc.h).
    std::set<std::string> names;
    for (int status : {0, 1, 2, 3, 4, 5, 6, -1, -2, -3, -4, -10, -11, -12, -13, -100, -101, -102, -199}) {
        const std::string name = ipoptStatusName(status);
        EXPECT_EQ(name.rfind("Unknown_Status_", 0), std::string::npos) << status;
        EXPECT_FALSE(ipoptStatusMessage(status).empty()) << status;
        names.insert(name);
    }
    EXPECT_EQ(names.size(), 19u);
}

}  // namespace
}  // namespace catapult
