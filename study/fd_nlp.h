#pragma once
/// A nonlinear program whose objective and constraints come from a black box
/// (a simulation), solved by Ipopt with finite-difference derivatives:
///
///   min  f(x)             over x ∈ ℝⁿ
///   s.t. g_L ≤ g(x) ≤ g_U  (m constraints)
///        x_L ≤ x ≤ x_U
///
/// f and g are evaluated together, one call of the evaluator per point.
/// Ipopt works on the scaled variables y_i = x_i / s_i (s_i > 0, the
/// variable's scale, so that a unit change of y_i is a comparable change for
/// every variable); the objective and the constraints are passed as they are
/// (give them sensible magnitudes in the evaluator).
///
/// Derivatives: ∂f/∂x_i and ∂g/∂x_i by forward differences,
///   (F(x + h_i e_i) − F(x)) / h_i,                      error O(h_i),
/// or central differences,
///   (F(x + h_i e_i) − F(x − h_i e_i)) / (2 h_i),        error O(h_i²),
/// with h_i = relative_step · s_i. A step that would leave [x_L, x_U] is taken
/// the other way (a one-sided difference of the same order there: forward
/// turns backward; central uses the three-point one-sided formula
/// (−3F(x) + 4F(x ± h) − F(x ± 2h)) / (±2h); where the bounds are closer
/// together than that, h shrinks to fit), so the evaluator is never called
/// outside the bounds. The stencil's points are independent and are evaluated
/// on `jobs` threads at once. The Hessian of the Lagrangian is Ipopt's
/// limited-memory (L-BFGS) approximation.
///
/// Evaluations are cached by x (Ipopt asks for f, g, ∇f and the Jacobian at
/// the same point in separate callbacks): each distinct point is evaluated
/// once. A failed evaluation (the evaluator returns false or throws: a
/// simulation that went wrong) returns false to Ipopt; nothing is thrown
/// through Ipopt. At a trial point Ipopt then shortens its step. A failed
/// stencil point is replaced by the one-sided formula of the same order on
/// the other side of x_i (x_i, x_i ∓ h, x_i ∓ 2h for central differences);
/// only when that fails too, or the bounds leave no room for it, can the
/// derivatives not be formed, and Ipopt stops with Invalid_Number_Detected,
/// as it does for a failure at the start.
///
/// Test problem (Hock & Schittkowski no. 71, Ipopt's hs071 example):
///   min x₁x₄(x₁ + x₂ + x₃) + x₃
///   s.t. x₁x₂x₃x₄ ≥ 25,  x₁² + x₂² + x₃² + x₄² = 40,  1 ≤ x ≤ 5,
///   start (1, 5, 5, 1); optimum f* = 17.0140173 at
///   x* = (1, 4.7429994, 3.8211503, 1.3794082).
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace catapult {

/// No bound on that side (Ipopt's infinity, nlp_lower/upper_bound_inf).
constexpr double kNoBound = std::numeric_limits<double>::infinity();

struct NlpVariable {
    std::string name;
    double lower = -kNoBound;   ///< x_L (may be −kNoBound)
    double upper = kNoBound;    ///< x_U (may be +kNoBound); ≥ lower
    double start = 0;           ///< in [lower, upper]
    double scale = 1;           ///< s > 0, the variable's typical magnitude of change
};

struct NlpConstraint {
    std::string name;
    double lower = -kNoBound;   ///< g_L (−kNoBound: none)
    double upper = kNoBound;    ///< g_U (+kNoBound: none); equal to lower for an equality
};

/// f and g at one point.
///
/// An objective built from terms, f = Φ(t₁(x), …, t_K(x)) with Φ known (a
/// least-squares fit: Φ = Σ((t_k − c_k)/σ)²), may give the terms and
/// Φ's sensitivities ∂Φ/∂t_k at x: then ∇f = Σ_k ∂Φ/∂t_k · ∇t_k, the
/// differences taken of the terms (chain rule). For a fit this matters: the
/// central difference of f itself carries the error (∂t/∂x)·(∂²t/∂x²)·h² even
/// where the fit is exact (t = c), a floor under the gradient that stops the
/// solver short; the chain rule's error vanishes there with the residual.
/// Either both are empty or both have K entries, at every point.
struct NlpValues {
    double objective = 0;
    std::vector<double> constraints;  ///< m values
    std::vector<double> terms;        ///< t_k (optional)
    std::vector<double> term_weights; ///< ∂Φ/∂t_k at this point (optional)
};

/// Evaluates f and g at x (physical, unscaled; within the bounds). Returns
/// false (or throws) when the evaluation failed. Called from up to `jobs` threads at once:
/// it must be thread safe.
using NlpEvaluator = std::function<bool(const std::vector<double>& x, NlpValues& out)>;

enum class DifferenceScheme { Forward, Central };

struct NlpSettings {
    DifferenceScheme scheme = DifferenceScheme::Central;
    double relative_step = 1e-3;   ///< h_i / s_i, > 0
    int jobs = 1;                  ///< evaluations at once, ≥ 1
    double tolerance = 1e-6;       ///< Ipopt's tol
    double acceptable_tolerance = 1e-4;  ///< Ipopt's acceptable_tol
    double constraint_tolerance = 1e-6;  ///< Ipopt's constr_viol_tol
    /// Ipopt's acceptable_iter: this many iterations in a row within the
    /// acceptable tolerances end the solve (Solved_To_Acceptable_Level).
    /// A simulation's metrics carry integration noise well above `tolerance`
    /// near an optimum; a few acceptable iterations are the practical end.
    int acceptable_iterations = 15;
    /// Ipopt's acceptable_obj_change_tol: the relative change of f between
    /// iterations below which an iterate counts as acceptable (with the
    /// acceptable tolerance); 1e20 leaves it out.
    double acceptable_objective_change = 1e20;
    int max_iterations = 100;      ///< Ipopt's max_iter
    int print_level = 0;           ///< Ipopt's print_level (0: silent)
};

/// One call of the evaluator, as the solver saw it.
struct NlpRecord {
    int evaluation = 0;            ///< 1, 2, … in the order the calls finished
    std::string purpose;           ///< "point" (an iterate or trial point) or "gradient" (a stencil point)
    std::vector<double> x;
    bool ok = false;               ///< the evaluator's return value (false when it threw)
    NlpValues values;              ///< meaningful when ok
};

struct NlpResult {
    int status = 0;                ///< Ipopt::ApplicationReturnStatus as an int
    std::string status_name;       ///< its enumerator's name, e.g. "Solve_Succeeded"
    std::string status_message;    ///< one line saying what it means
    bool success = false;          ///< Solve_Succeeded or Solved_To_Acceptable_Level
    bool infeasible = false;       ///< Infeasible_Problem_Detected
    std::vector<double> x;         ///< the last iterate Ipopt reported (physical)
    NlpValues values;              ///< f and g there
    int evaluations = 0;           ///< evaluator calls in all
    int iterations = 0;            ///< Ipopt iterations
    double wall_time = 0;          ///< s
};

/// Solves the program. `on_evaluation` (optional) is called once per
/// evaluator call, serialised (never two at once), in the order of `evaluation`.
/// Throws std::invalid_argument for inconsistent input (a bound pair out of
/// order, a start outside its bounds, a scale ≤ 0, no variables, bad
/// settings), naming the variable or constraint, and for an evaluator that
/// returns the wrong number of constraint values; an exception from
/// `on_evaluation` stops the solve and is rethrown.
NlpResult solveNlp(const std::vector<NlpVariable>& variables,
                   const std::vector<NlpConstraint>& constraints,
                   const NlpEvaluator& evaluate,
                   const NlpSettings& settings,
                   const std::function<void(const NlpRecord&)>& on_evaluation = {});

/// The name of an Ipopt::ApplicationReturnStatus value and a one-line meaning
/// ("Infeasible_Problem_Detected", "the constraints cannot all be met: ...").
std::string ipoptStatusName(int status);
std::string ipoptStatusMessage(int status);

}  // namespace catapult
