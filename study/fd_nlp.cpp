#include "study/fd_nlp.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <map>
#include <mutex>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <utility>

#include <IpIpoptApplication.hpp>
#include <IpIpoptData.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <fmt/format.h>

namespace catapult {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// Beyond Ipopt's nlp_lower_bound_inf / nlp_upper_bound_inf (∓1e19 by
// default), so Ipopt reads it as "no bound".
constexpr double kIpoptInfinity = 2e19;

double ipoptBound(double b) { return std::isinf(b) ? std::copysign(kIpoptInfinity, b) : b; }

std::string variableLabel(const std::vector<NlpVariable>& variables, std::size_t i) {
    return variables[i].name.empty() ? fmt::format("variable #{}", i) : fmt::format("variable '{}'", variables[i].name);
}

std::string constraintLabel(const std::vector<NlpConstraint>& constraints, std::size_t j) {
    return constraints[j].name.empty() ? fmt::format("constraint #{}", j)
                                       : fmt::format("constraint '{}'", constraints[j].name);
}

struct Evaluation {
    bool ok = false;
    NlpValues values;
};

// One evaluator call to make: where, and why (NlpRecord::purpose).
struct Request {
    std::vector<double> x;
    const char* purpose;
};

// ∂F/∂x_i ≈ Σ_k weights[k] · F(x with x_i = points[k]).
struct Difference {
    std::vector<double> points;
    std::vector<double> weights;
};

class FdNlp final : public Ipopt::TNLP {
public:
    FdNlp(const std::vector<NlpVariable>& variables, const std::vector<NlpConstraint>& constraints,
          const NlpEvaluator& evaluate, const NlpSettings& settings,
          const std::function<void(const NlpRecord&)>& on_evaluation, NlpResult& result);

    bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                      IndexStyleEnum& index_style) override;
    bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override;
    bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U,
                            Index m, bool init_lambda, Number* lambda) override;
    bool eval_f(Index n, const Number* x, bool new_x, Number& obj_value) override;
    bool eval_grad_f(Index n, const Number* x, bool new_x, Number* grad_f) override;
    bool eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) override;
    bool eval_jac_g(Index n, const Number* x, bool new_x, Index m, Index nele_jac, Index* iRow,
                    Index* jCol, Number* values) override;
    bool intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number obj_value, Number inf_pr,
                               Number inf_du, Number mu, Number d_norm, Number regularization_size,
                               Number alpha_du, Number alpha_pr, Index ls_trials,
                               const Ipopt::IpoptData* ip_data,
                               Ipopt::IpoptCalculatedQuantities* ip_cq) override;
    void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number* z_L,
                           const Number* z_U, Index m, const Number* g, const Number* lambda,
                           Number obj_value, const Ipopt::IpoptData* ip_data,
                           Ipopt::IpoptCalculatedQuantities* ip_cq) override;

    // ∇f and the Jacobian of g wrt y, as Ipopt gets them, at physical x.
    bool derivativesAt(const std::vector<double>& x, std::vector<double>& grad_f, std::vector<double>& jac_g);

    int evaluations() const { return evaluations_; }
    // An error that is not a failed evaluation (a wrong number of constraint
    // values, an exception from on_evaluation): solveNlp rethrows it.
    std::exception_ptr error() const { return error_; }

private:
    bool physical(const Number* y, std::vector<double>& x) const;
    const Evaluation& at(const std::vector<double>& x);
    void evaluateAll(const std::vector<Request>& requests);
    Evaluation call(const std::vector<double>& x, const char* purpose);
    Difference difference(std::size_t i, double xi) const;
    bool derivatives(const Number* y, Number* grad_f, Number* jac_g);
    void keep(std::exception_ptr e);
    template <class Body>
    bool guarded(Body body);

    const std::vector<NlpVariable>& variables_;
    const std::vector<NlpConstraint>& constraints_;
    const NlpEvaluator& evaluate_;
    const NlpSettings& settings_;
    const std::function<void(const NlpRecord&)>& on_evaluation_;
    NlpResult& result_;

    // Every point evaluated so far, failures included (a failed point would
    // fail again). Only touched on Ipopt's thread.
    std::map<std::vector<double>, Evaluation> cache_;
    std::mutex mutex_;  // serialises on_evaluation and guards the two below
    int evaluations_ = 0;
    std::exception_ptr error_;
};

FdNlp::FdNlp(const std::vector<NlpVariable>& variables, const std::vector<NlpConstraint>& constraints,
             const NlpEvaluator& evaluate, const NlpSettings& settings,
             const std::function<void(const NlpRecord&)>& on_evaluation, NlpResult& result)
    : variables_(variables),
      constraints_(constraints),
      evaluate_(evaluate),
      settings_(settings),
      on_evaluation_(on_evaluation),
      result_(result) {}

bool FdNlp::get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& index_style) {
    n = static_cast<Index>(variables_.size());
    m = static_cast<Index>(constraints_.size());
    nnz_jac_g = n * m;  // dense: a black box says nothing about its sparsity
    nnz_h_lag = 0;      // limited-memory Hessian
    index_style = C_STYLE;
    return true;
}

bool FdNlp::get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) {
    for (Index i = 0; i < n; ++i) {
        const NlpVariable& v = variables_[i];
        x_l[i] = ipoptBound(v.lower / v.scale);
        x_u[i] = ipoptBound(v.upper / v.scale);
    }
    for (Index j = 0; j < m; ++j) {
        g_l[j] = ipoptBound(constraints_[j].lower);
        g_u[j] = ipoptBound(constraints_[j].upper);
    }
    return true;
}

bool FdNlp::get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U,
                               Index m, bool init_lambda, Number* lambda) {
    // Only a primal start is known (no warm start is configured).
    if (init_z || init_lambda) return false;
    if (init_x)
        for (Index i = 0; i < n; ++i) x[i] = variables_[i].start / variables_[i].scale;
    return true;
}

bool FdNlp::eval_f(Index n, const Number* x, bool new_x, Number& obj_value) {
    return guarded([&] {
        std::vector<double> xp;
        if (!physical(x, xp)) return false;
        const Evaluation& e = at(xp);
        if (!e.ok) return false;
        obj_value = e.values.objective;
        return true;
    });
}

bool FdNlp::eval_grad_f(Index n, const Number* x, bool new_x, Number* grad_f) {
    return guarded([&] { return derivatives(x, grad_f, nullptr); });
}

bool FdNlp::eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) {
    return guarded([&] {
        std::vector<double> xp;
        if (!physical(x, xp)) return false;
        const Evaluation& e = at(xp);
        if (!e.ok) return false;
        std::copy(e.values.constraints.begin(), e.values.constraints.end(), g);
        return true;
    });
}

bool FdNlp::eval_jac_g(Index n, const Number* x, bool new_x, Index m, Index nele_jac, Index* iRow, Index* jCol,
                       Number* values) {
    if (!values) {
        // Row-major, the order derivatives() fills.
        for (Index k = 0; k < nele_jac; ++k) {
            iRow[k] = k / n;
            jCol[k] = k % n;
        }
        return true;
    }
    return guarded([&] { return derivatives(x, nullptr, values); });
}

bool FdNlp::intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number obj_value, Number inf_pr,
                                  Number inf_du, Number mu, Number d_norm, Number regularization_size,
                                  Number alpha_du, Number alpha_pr, Index ls_trials, const Ipopt::IpoptData* ip_data,
                                  Ipopt::IpoptCalculatedQuantities* ip_cq) {
    // Stops Ipopt once there is an error for solveNlp to throw.
    std::lock_guard<std::mutex> lock(mutex_);
    return !error_;
}

void FdNlp::finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number* z_L,
                              const Number* z_U, Index m, const Number* g, const Number* lambda, Number obj_value,
                              const Ipopt::IpoptData* ip_data, Ipopt::IpoptCalculatedQuantities* ip_cq) {
    const bool finite = physical(x, result_.x);
    // The evaluator's own values at result.x when it was evaluated there
    // (Ipopt's may be those of the point before honor_original_bounds moved
    // it onto a bound).
    const auto it = finite ? cache_.find(result_.x) : cache_.end();
    if (it != cache_.end() && it->second.ok) {
        result_.values = it->second.values;
    } else {
        result_.values.objective = obj_value;
        result_.values.constraints.assign(g, g + m);
    }
    if (ip_data) result_.iterations = ip_data->iter_count();
}

// x = s·y, clamped to the bounds: Ipopt relaxes them slightly
// (bound_relax_factor) and s·(x/s) need not round back to x, but the
// evaluator is promised points within them. False for a point that is not
// finite (Ipopt can try one after a bad step), which is then not evaluated.
bool FdNlp::physical(const Number* y, std::vector<double>& x) const {
    x.resize(variables_.size());
    bool finite = true;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const NlpVariable& v = variables_[i];
        x[i] = std::clamp(y[i] * v.scale, v.lower, v.upper);
        finite = finite && std::isfinite(x[i]);
    }
    return finite;
}

const Evaluation& FdNlp::at(const std::vector<double>& x) {
    auto it = cache_.find(x);
    if (it == cache_.end()) {
        evaluateAll({{x, "point"}});
        it = cache_.find(x);
    }
    return it->second;
}

// Evaluates the requested points that are not in the cache yet, each once,
// on up to settings.jobs threads, and caches them.
void FdNlp::evaluateAll(const std::vector<Request>& requests) {
    std::vector<const Request*> pending;
    for (const Request& r : requests) {
        if (cache_.count(r.x)) continue;
        const bool queued =
            std::any_of(pending.begin(), pending.end(), [&](const Request* p) { return p->x == r.x; });
        if (!queued) pending.push_back(&r);
    }
    std::vector<Evaluation> out(pending.size());
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t k; (k = next++) < pending.size();) {
            try {
                out[k] = call(pending[k]->x, pending[k]->purpose);
            } catch (...) {
                keep(std::current_exception());  // out of memory, say: out[k] stays a failure
            }
        }
    };
    const std::size_t threads = std::min(static_cast<std::size_t>(settings_.jobs), pending.size());
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < threads; ++t) {
        try {
            pool.emplace_back(work);
        } catch (const std::system_error&) {
            break;  // no more threads to be had: the ones there (and this one) do all the points
        }
    }
    work();
    for (std::thread& t : pool) t.join();
    for (std::size_t k = 0; k < pending.size(); ++k) cache_.emplace(pending[k]->x, std::move(out[k]));
}

// One evaluator call (on any thread). An exception from the evaluator is a
// failed evaluation; one from on_evaluation is kept for solveNlp to throw.
Evaluation FdNlp::call(const std::vector<double>& x, const char* purpose) {
    Evaluation e;
    bool returned = false;
    try {
        returned = evaluate_(x, e.values);
    } catch (...) {
        returned = false;  // a simulation that throws is one that failed
    }
    e.ok = returned;
    std::exception_ptr wrong_size;
    if (returned && e.values.constraints.size() != constraints_.size()) {
        e.ok = false;
        wrong_size = std::make_exception_ptr(std::invalid_argument(
            fmt::format("solveNlp: the evaluator returned {} constraint values, expected {}",
                        e.values.constraints.size(), constraints_.size())));
    }
    if (returned && e.values.terms.size() != e.values.term_weights.size()) {
        e.ok = false;
        wrong_size = std::make_exception_ptr(std::invalid_argument(
            fmt::format("solveNlp: the evaluator returned {} objective terms and {} weights for them",
                        e.values.terms.size(), e.values.term_weights.size())));
    }
    std::lock_guard<std::mutex> lock(mutex_);
    ++evaluations_;
    if (wrong_size && !error_) error_ = wrong_size;
    if (on_evaluation_) {
        NlpRecord record;
        record.evaluation = evaluations_;
        record.purpose = purpose;
        record.x = x;
        record.ok = returned;
        record.values = e.values;
        try {
            on_evaluation_(record);
        } catch (...) {
            if (!error_) error_ = std::current_exception();
        }
    }
    return e;
}

// The one-sided formulas at x_i and x_i + a (and at p1, p2), a of either
// sign: two-point (first order) and the quadratic through three points
// (second order; (−3F(x) + 4F(x+a) − F(x+2a)) / (2a) when p2 − x = 2(p1 − x)).
Difference twoPoint(double xi, double a) { return {{xi, xi + a}, {-1 / a, 1 / a}}; }
Difference threePoint(double xi, double p1, double p2) {
    const double a = p1 - xi, b = p2 - xi;
    return {{xi, p1, p2}, {-(a + b) / (a * b), b / (a * (b - a)), -a / (b * (b - a))}};
}

// Requests for the points of d (variable i moved from x), x itself as a point.
void addStencil(std::vector<Request>& requests, const std::vector<double>& x, std::size_t i, const Difference& d) {
    for (double p : d.points) {
        std::vector<double> xp = x;
        xp[i] = p;
        requests.push_back({std::move(xp), p == x[i] ? "point" : "gradient"});
    }
}

// The difference formula for ∂F/∂x_i at x_i (header: forward or central,
// turned one-sided where a step would leave the bounds). Weights are computed
// from the points actually reached in floating point, p − x_i, not from h.
Difference FdNlp::difference(std::size_t i, double xi) const {
    const NlpVariable& v = variables_[i];
    const double h = settings_.relative_step * v.scale;
    auto inside = [&](double p) { return p >= v.lower && p <= v.upper; };
    const double room_up = v.upper - xi, room_down = xi - v.lower;
    const double wider = room_up >= room_down ? room_up : -room_down;  // signed room on the wider side
    if (settings_.scheme == DifferenceScheme::Forward) {
        if (inside(xi + h)) return twoPoint(xi, (xi + h) - xi);
        if (inside(xi - h)) return twoPoint(xi, (xi - h) - xi);
        // Bounds narrower than h on both sides: the step shrinks to the
        // wider side's room (to nothing for a fixed variable).
        if (wider == 0) return {};
        return twoPoint(xi, wider);
    }
    if (inside(xi - h) && inside(xi + h)) {
        const double up = xi + h, down = xi - h;
        return {{up, down}, {1 / (up - down), -1 / (up - down)}};
    }
    if (inside(xi + 2 * h)) return threePoint(xi, xi + h, xi + 2 * h);
    if (inside(xi - 2 * h)) return threePoint(xi, xi - h, xi - 2 * h);
    // Bounds narrower than 2h on both sides: h shrinks so that x_i + 2h is
    // the bound on the wider side (nothing to do for a fixed variable; the
    // two-point formula when that room is too few ulps for a middle point).
    if (wider == 0) return {};
    const double p2 = wider > 0 ? v.upper : v.lower, p1 = xi + wider / 2;
    if (p1 == xi || p1 == p2) return twoPoint(xi, p2 - xi);
    return threePoint(xi, p1, p2);
}

// ∇f and the Jacobian of g (either may be null) at y, from one stencil.
bool FdNlp::derivatives(const Number* y, Number* grad_f, Number* jac_g) {
    std::vector<double> x;
    if (!physical(y, x)) return false;
    const std::size_t n = x.size(), m = constraints_.size();
    std::vector<Difference> diffs(n);
    std::vector<Request> requests;
    for (std::size_t i = 0; i < n; ++i) {
        diffs[i] = difference(i, x[i]);
        addStencil(requests, x, i, diffs[i]);
        for (double w : diffs[i].weights) {
            if (!std::isfinite(w)) {
                // h is below the resolution of x_i: no difference can be formed.
                keep(std::make_exception_ptr(std::invalid_argument(fmt::format(
                    "solveNlp: the step of {} ({:g}) vanishes against its value {:g}: "
                    "increase relative_step or its scale",
                    variableLabel(variables_, i), settings_.relative_step * variables_[i].scale, x[i]))));
                return false;
            }
        }
    }
    // An objective of terms takes Φ's sensitivities at x itself.
    if (grad_f) requests.push_back({x, "point"});
    evaluateAll(requests);
    // A stencil point whose evaluation failed (a simulation that would not
    // run there) is replaced by the one-sided formula of the same order on
    // the other side of x_i, when the bounds leave room for it.
    std::vector<Request> retry;
    for (std::size_t i = 0; i < n; ++i) {
        int failed_side = 0;
        std::vector<double> xp = x;
        for (double p : diffs[i].points) {
            xp[i] = p;
            if (!cache_.at(xp).ok) failed_side = p > x[i] ? 1 : p < x[i] ? -1 : 0;
        }
        if (failed_side == 0) continue;
        const NlpVariable& v = variables_[i];
        const double h = -failed_side * settings_.relative_step * v.scale;
        const double far = x[i] + (settings_.scheme == DifferenceScheme::Forward ? 1 : 2) * h;
        if (far < v.lower || far > v.upper) continue;
        diffs[i] = settings_.scheme == DifferenceScheme::Forward ? twoPoint(x[i], (x[i] + h) - x[i])
                                                                  : threePoint(x[i], x[i] + h, far);
        addStencil(retry, x, i, diffs[i]);
    }
    if (!retry.empty()) evaluateAll(retry);
    if (grad_f) std::fill(grad_f, grad_f + n, 0.0);
    if (jac_g) std::fill(jac_g, jac_g + n * m, 0.0);
    const Evaluation* at_x = nullptr;
    if (grad_f) {
        at_x = &cache_.at(x);
        if (!at_x->ok) return false;
    }
    const bool chain = at_x && !at_x->values.terms.empty();
    for (std::size_t i = 0; i < n; ++i) {
        const Difference& d = diffs[i];
        const double scale = variables_[i].scale;  // ∂/∂y_i = s_i ∂/∂x_i
        std::vector<double> xp = x;
        for (std::size_t k = 0; k < d.points.size(); ++k) {
            xp[i] = d.points[k];
            const Evaluation& e = cache_.at(xp);
            if (!e.ok) return false;
            const double w = scale * d.weights[k];
            if (chain) {
                for (std::size_t t = 0; t < at_x->values.terms.size(); ++t)
                    grad_f[i] += w * at_x->values.term_weights[t] * e.values.terms[t];
            } else if (grad_f) {
                grad_f[i] += w * e.values.objective;
            }
            if (jac_g)
                for (std::size_t j = 0; j < m; ++j) jac_g[j * n + i] += w * e.values.constraints[j];
        }
    }
    auto finite = [](const Number* a, std::size_t size) {
        return std::all_of(a, a + size, [](Number v) { return std::isfinite(v); });
    };
    return (!grad_f || finite(grad_f, n)) && (!jac_g || finite(jac_g, n * m));
}

bool FdNlp::derivativesAt(const std::vector<double>& x, std::vector<double>& grad_f, std::vector<double>& jac_g) {
    std::vector<double> y(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) y[i] = x[i] / variables_[i].scale;
    grad_f.assign(x.size(), 0.0);
    jac_g.assign(x.size() * constraints_.size(), 0.0);
    return guarded([&] { return derivatives(y.data(), grad_f.data(), jac_g.data()); });
}

void FdNlp::keep(std::exception_ptr e) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!error_) error_ = e;
}

// Runs a callback's body so that no exception reaches Ipopt: one is kept
// for solveNlp to throw and the callback fails; after an error nothing more
// is evaluated.
template <class Body>
bool FdNlp::guarded(Body body) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (error_) return false;
    }
    try {
        return body();
    } catch (...) {
        keep(std::current_exception());
        return false;
    }
}

struct StatusInfo {
    int status;
    const char* name;
    const char* message;
};

// Every Ipopt::ApplicationReturnStatus of Ipopt 3.11 (IpReturnCodes_inc.h).
constexpr StatusInfo kStatuses[] = {
    {Ipopt::Solve_Succeeded, "Solve_Succeeded", "solved: the optimality conditions hold to tol"},
    {Ipopt::Solved_To_Acceptable_Level, "Solved_To_Acceptable_Level",
     "solved to the looser acceptable_tol only (tol was not reached)"},
    {Ipopt::Infeasible_Problem_Detected, "Infeasible_Problem_Detected",
     "the constraints cannot all be met: the iterates converged to a point of locally least infeasibility"},
    {Ipopt::Search_Direction_Becomes_Too_Small, "Search_Direction_Becomes_Too_Small",
     "the steps became too small to make progress (often inexact derivatives: try a larger relative_step)"},
    {Ipopt::Diverging_Iterates, "Diverging_Iterates",
     "the iterates grew without bound: the problem may be unbounded below"},
    {Ipopt::User_Requested_Stop, "User_Requested_Stop", "stopped on request (the intermediate callback)"},
    {Ipopt::Feasible_Point_Found, "Feasible_Point_Found",
     "a feasible point was found (the goal of a square problem, no objective to minimise)"},
    {Ipopt::Maximum_Iterations_Exceeded, "Maximum_Iterations_Exceeded",
     "stopped at max_iter iterations without converging"},
    {Ipopt::Restoration_Failed, "Restoration_Failed",
     "the restoration phase could not find a less infeasible point (the problem may be infeasible or badly scaled)"},
    {Ipopt::Error_In_Step_Computation, "Error_In_Step_Computation",
     "no search direction could be computed (the step equations stayed singular)"},
    {Ipopt::Maximum_CpuTime_Exceeded, "Maximum_CpuTime_Exceeded", "stopped at the max_cpu_time limit"},
    {Ipopt::Not_Enough_Degrees_Of_Freedom, "Not_Enough_Degrees_Of_Freedom",
     "more equality constraints than free variables"},
    {Ipopt::Invalid_Problem_Definition, "Invalid_Problem_Definition",
     "the problem is ill-posed (e.g. inconsistent bounds)"},
    {Ipopt::Invalid_Option, "Invalid_Option", "an option was rejected (an unknown name or a value out of range)"},
    {Ipopt::Invalid_Number_Detected, "Invalid_Number_Detected",
     "a value or derivative was not a finite number, or could not be evaluated, where Ipopt cannot back off"},
    {Ipopt::Unrecoverable_Exception, "Unrecoverable_Exception", "Ipopt stopped on an internal exception"},
    {Ipopt::NonIpopt_Exception_Thrown, "NonIpopt_Exception_Thrown",
     "an exception from outside Ipopt went through the solver"},
    {Ipopt::Insufficient_Memory, "Insufficient_Memory", "out of memory"},
    {Ipopt::Internal_Error, "Internal_Error", "an internal error of Ipopt (a bug or a broken installation)"},
};

const StatusInfo* statusInfo(int status) {
    for (const StatusInfo& s : kStatuses)
        if (s.status == status) return &s;
    return nullptr;
}

void validate(const std::vector<NlpVariable>& variables, const std::vector<NlpConstraint>& constraints,
              const NlpEvaluator& evaluate, const NlpSettings& settings) {
    auto fail = [](const std::string& what) { throw std::invalid_argument("solveNlp: " + what); };
    if (variables.empty()) fail("no variables");
    if (!evaluate) fail("no evaluator");
    for (std::size_t i = 0; i < variables.size(); ++i) {
        const NlpVariable& v = variables[i];
        const std::string label = variableLabel(variables, i);
        if (std::isnan(v.lower) || std::isnan(v.upper)) fail(label + " has a NaN bound");
        if (v.lower > v.upper) fail(fmt::format("{}: lower bound {:g} > upper bound {:g}", label, v.lower, v.upper));
        if (!std::isfinite(v.start)) fail(fmt::format("{}: start {:g} is not finite", label, v.start));
        if (v.start < v.lower || v.start > v.upper)
            fail(fmt::format("{}: start {:g} outside its bounds [{:g}, {:g}]", label, v.start, v.lower, v.upper));
        if (!(v.scale > 0) || !std::isfinite(v.scale))
            fail(fmt::format("{}: scale {:g} is not a finite number > 0", label, v.scale));
    }
    for (std::size_t j = 0; j < constraints.size(); ++j) {
        const NlpConstraint& c = constraints[j];
        const std::string label = constraintLabel(constraints, j);
        if (std::isnan(c.lower) || std::isnan(c.upper)) fail(label + " has a NaN bound");
        if (c.lower > c.upper) fail(fmt::format("{}: lower bound {:g} > upper bound {:g}", label, c.lower, c.upper));
        if (c.lower == kNoBound || c.upper == -kNoBound)
            fail(fmt::format("{}: no value meets the bounds [{:g}, {:g}]", label, c.lower, c.upper));
    }
    if (!(settings.relative_step > 0) || !std::isfinite(settings.relative_step))
        fail(fmt::format("relative_step {:g} is not a finite number > 0", settings.relative_step));
    if (settings.jobs < 1) fail(fmt::format("jobs {} < 1", settings.jobs));
    if (!(settings.tolerance > 0)) fail(fmt::format("tolerance {:g} is not > 0", settings.tolerance));
    if (!(settings.acceptable_tolerance > 0))
        fail(fmt::format("acceptable_tolerance {:g} is not > 0", settings.acceptable_tolerance));
    if (!(settings.constraint_tolerance > 0))
        fail(fmt::format("constraint_tolerance {:g} is not > 0", settings.constraint_tolerance));
    if (settings.max_iterations < 0) fail(fmt::format("max_iterations {} < 0", settings.max_iterations));
    if (settings.acceptable_iterations < 0)
        fail(fmt::format("acceptable_iterations {} < 0", settings.acceptable_iterations));
    if (!(settings.acceptable_objective_change >= 0))
        fail(fmt::format("acceptable_objective_change {:g} is not ≥ 0", settings.acceptable_objective_change));
    if (settings.print_level < 0 || settings.print_level > 12)
        fail(fmt::format("print_level {} outside 0…12", settings.print_level));
}

}  // namespace

namespace detail {

// The tests' window into the difference formulas (tests/test_fd_nlp.cpp
// declares it; not part of the API): ∇f and the row-major Jacobian of g wrt
// the scaled variables y = x/s at x, as Ipopt would get them, and the
// evaluator calls that took.
bool fdNlpScaledDerivatives(const std::vector<NlpVariable>& variables, const std::vector<NlpConstraint>& constraints,
                            const NlpEvaluator& evaluate, const NlpSettings& settings, const std::vector<double>& x,
                            std::vector<double>& grad_f, std::vector<double>& jac_g, int& evaluations) {
    validate(variables, constraints, evaluate, settings);
    if (x.size() != variables.size()) throw std::invalid_argument("fdNlpScaledDerivatives: x has the wrong size");
    NlpResult result;
    const std::function<void(const NlpRecord&)> none;
    FdNlp fd(variables, constraints, evaluate, settings, none, result);
    const bool ok = fd.derivativesAt(x, grad_f, jac_g);
    evaluations = fd.evaluations();
    if (fd.error()) std::rethrow_exception(fd.error());
    return ok;
}

}  // namespace detail

std::string ipoptStatusName(int status) {
    const StatusInfo* s = statusInfo(status);
    return s ? s->name : "Unknown_Status_" + std::to_string(status);
}

std::string ipoptStatusMessage(int status) {
    const StatusInfo* s = statusInfo(status);
    return s ? s->message : "a status this program does not know (a different Ipopt version?)";
}

NlpResult solveNlp(const std::vector<NlpVariable>& variables, const std::vector<NlpConstraint>& constraints,
                   const NlpEvaluator& evaluate, const NlpSettings& settings,
                   const std::function<void(const NlpRecord&)>& on_evaluation) {
    validate(variables, constraints, evaluate, settings);
    const auto started = std::chrono::steady_clock::now();

    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    const Ipopt::SmartPtr<Ipopt::OptionsList> options = app->Options();
    auto check = [](bool ok, const char* option) {
        if (!ok) throw std::invalid_argument(std::string("solveNlp: Ipopt rejected the value of ") + option);
    };
    check(options->SetStringValue("hessian_approximation", "limited-memory"), "hessian_approximation");
    check(options->SetStringValue("sb", "yes"), "sb");
    check(options->SetNumericValue("tol", settings.tolerance), "tol (tolerance)");
    check(options->SetNumericValue("acceptable_tol", settings.acceptable_tolerance),
          "acceptable_tol (acceptable_tolerance)");
    check(options->SetNumericValue("constr_viol_tol", settings.constraint_tolerance),
          "constr_viol_tol (constraint_tolerance)");
    check(options->SetIntegerValue("max_iter", settings.max_iterations), "max_iter (max_iterations)");
    check(options->SetIntegerValue("acceptable_iter", settings.acceptable_iterations), "acceptable_iter (acceptable_iterations)");
    check(options->SetNumericValue("acceptable_obj_change_tol", settings.acceptable_objective_change),
          "acceptable_obj_change_tol (acceptable_objective_change)");
    check(options->SetIntegerValue("print_level", settings.print_level), "print_level");
    // Initialize("") rather than Initialize(): no options file (ipopt.opt in
    // the working directory) silently changes the solve.
    const Ipopt::ApplicationReturnStatus init = app->Initialize("");
    if (init != Ipopt::Solve_Succeeded)
        throw std::runtime_error(fmt::format("solveNlp: Ipopt failed to initialise: {} ({})", ipoptStatusName(init),
                                             ipoptStatusMessage(init)));

    NlpResult result;
    FdNlp* fd = new FdNlp(variables, constraints, evaluate, settings, on_evaluation, result);
    const Ipopt::SmartPtr<Ipopt::TNLP> nlp = fd;
    const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
    if (fd->error()) std::rethrow_exception(fd->error());

    result.status = status;
    result.status_name = ipoptStatusName(status);
    result.status_message = ipoptStatusMessage(status);
    result.success = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
    result.infeasible = status == Ipopt::Infeasible_Problem_Detected;
    result.evaluations = fd->evaluations();
    const Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
    if (Ipopt::IsValid(stats)) result.iterations = stats->IterationCount();
    result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return result;
}

}  // namespace catapult
