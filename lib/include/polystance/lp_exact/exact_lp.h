#pragma once
/// \file Exact LP over GMP rationals and the fast certified path for floating optima
/// (spec/lp_exact.md, LPX-001…). The exact solver is the same Simplex<Scalar> algorithm
/// instantiated over CGAL::Gmpq inside the module; this header is GMP-free: exact values are
/// returned as rational strings "p/q" (lowest terms, "p" for integers) beside their doubles.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "polystance/lp/lp_problem.h"
#include "polystance/lp/simplex.h"

namespace polystance {

/// Options of the exact solve (LPX-008).
struct ExactLpOptions {
  /// Cap on iterations (pivots + bound flips) of the exact simplex.
  int max_iterations = 100000;
  /// Recheck every verdict in rationals from the data alone (ExactLpResult::verified, LPX-004).
  bool verify = true;
  /// ExactLp::Solve (LPX-014): between the double twin and the exact simplex a long double twin
  /// re-solves from the double basis (optimality tolerance 0) and the exact simplex starts from
  /// its basis (the double one when it fails). The same exact verdicts, fewer exact pivots.
  bool precision_boost = true;
  /// False, with the reason in *why, when max_iterations < 0.
  bool Validate(std::string* why) const;
};

/// The long double simplex of the precision boost (LPX-014, EXP-006): optimality tolerance 0 (the
/// rounding floor of LP-010 alone), phase-1 tolerance 1e−12, primal feasibility 0, at most 256
/// iterations (with δ = 0 a solve can alternate between the phases on rounding-level
/// infeasibilities; the cap ends it and the caller keeps the double basis).
Simplex<long double>::Options PrecisionBoostOptions();

/// Outcome of SolveExact / CertifyFloatingOptimum (LPX-002). Exact values are strings, their
/// doubles (CGAL::to_double, within one ulp) are in the *_value members.
struct ExactLpResult {
  LpStatus status = LpStatus::kNotRun;
  std::string message = "SolveExact was not called.";
  std::string objective = "0";          ///< exact cᵀx (optimal, or the last iterate)
  double objective_value = 0.0;
  std::vector<std::string> x;           ///< n: exact primal point (optimal: a vertex; unbounded: a feasible point)
  Eigen::VectorXd x_value;
  std::vector<std::string> y;           ///< m: exact duals, d = c − Aᵀy has the optimal signs
  Eigen::VectorXd y_value;
  std::vector<std::string> farkas;      ///< m, infeasible: y with yᵀb − h(Aᵀy) > 0 exactly (LPX-003)
  Eigen::VectorXd farkas_value;
  std::string farkas_gap = "0";         ///< infeasible: the exact gap yᵀb − h(Aᵀy) > 0
  std::vector<std::string> ray;         ///< n, unbounded: d with Ad = 0 in the bounds' cone, cᵀd < 0
  Eigen::VectorXd ray_value;
  std::string ray_slope = "0";          ///< unbounded: the exact cᵀd < 0
  /// The verdict's evidence was rechecked exactly from the data: optimal — Ax = b, l ≤ x ≤ u,
  /// complementary reduced-cost signs; infeasible — gap > 0; unbounded — x feasible, ray valid.
  bool verified = false;
  /// CertifyFloatingOptimum: the floating basis (or Farkas y) was exactly right as given (LPX-005).
  bool certified = false;
  /// CertifyFloatingOptimum: the exact simplex had to pivot (or solve) beyond the given evidence (LPX-006).
  bool fallback_used = false;
  LpBasis basis;        ///< final exact basis (empty for a certified floating Farkas y)
  int iterations = 0;   ///< exact simplex iterations (0 when certified)
  int boost_iterations = 0;  ///< ExactLp::Solve with precision_boost: long double iterations (LPX-014)
  int pivots = 0;
  double time_ms = 0.0;

  std::string BriefReport() const;
};

/// Solves the LP exactly: the double data is converted exactly (every double is a dyadic
/// rational) and the exact simplex runs cold (LPX-001). Throws std::invalid_argument naming the
/// member (`A:`, `b:`, `c:`, `lower:`, `upper:`) per LpProblem::CheckContract (LPX-007).
ExactLpResult SolveExact(const LpProblem<double>& problem, const ExactLpOptions& options = {});

/// As SolveExact, warm-started from `basis` (LPX-006). Throws std::invalid_argument (`basis:`)
/// for a basis that does not fit the problem.
ExactLpResult SolveExact(const LpProblem<double>& problem, const LpBasis& basis,
                         const ExactLpOptions& options = {});

/// The fast certified path (LPX-005): recomputes x_B = B⁻¹(b − N x_N) and y = B⁻ᵀc_B for the
/// floating basis in rationals; exact primal and dual feasibility ⇒ `certified`, the exact vertex
/// and objective. Otherwise the exact simplex continues from that basis: `fallback_used` (LPX-006).
ExactLpResult CertifyFloatingOptimum(const LpProblem<double>& problem, const LpBasis& basis,
                                     const ExactLpOptions& options = {});

/// Certifies a floating Summary (LPX-005): optimal — its basis as above; infeasible — its Farkas y
/// converted exactly, certified iff the exact gap yᵀb − h(Aᵀy) > 0; any other status, or a
/// certificate that fails exactly, falls back to the exact simplex from the summary's basis.
ExactLpResult CertifyFloatingOptimum(const LpProblem<double>& problem, const Simplex<double>::Summary& summary,
                                     const ExactLpOptions& options = {});

/// Exact check of a floating Farkas vector (LPX-003): true iff yᵀb − h(Aᵀy) > 0 in rationals, the
/// gap then in *gap (if given). Throws std::invalid_argument (`y:`) on a size mismatch or a
/// non-finite entry, and per LpProblem::CheckContract.
bool CheckFarkasExact(const LpProblem<double>& problem, const Eigen::VectorXd& y, std::string* gap = nullptr);


namespace internal {
struct ExactLpData;  // exact data beside its floating twins: lp_exact/gmpq_lp_traits.h (LPX-015)
}  // namespace internal

/// One LP held in rationals and in double side by side, re-solved for many objectives and column
/// bounds (LPX-010). A column's bounds may be exact rationals that no double represents: given as
/// (value − origin)/scale of doubles — e.g. a normalized CoM coordinate c' = (v − o)/L, which
/// rounds when computed in double. The double twin holds their rounded values.
class ExactLp {
 public:
  /// Converts `problem` exactly once. Throws std::invalid_argument per LpProblem::CheckContract
  /// (LPX-007) and (`floating_options: …`) if they fail Validate; invalid exact options make every
  /// Solve return kInvalidOptions (LPX-008).
  explicit ExactLp(const LpProblem<double>& problem, const ExactLpOptions& options = {},
                   const Simplex<double>::Options& floating_options = {});
  /// An LP whose exact data no double represents (LPX-015): the rationals of `data.exact` are the
  /// LP, `data.floating` and `data.extended` its rounded twins for the double solve and the
  /// precision boost. Throws std::invalid_argument (`data: …`) when the three differ in size, and
  /// as above for the floating twin and the options.
  explicit ExactLp(const internal::ExactLpData& data, const ExactLpOptions& options = {},
                   const Simplex<double>::Options& floating_options = {});
  ~ExactLp();
  ExactLp(ExactLp&&) noexcept;
  ExactLp& operator=(ExactLp&&) noexcept;

  Eigen::Index rows() const;
  Eigen::Index cols() const;
  /// Column j's bounds become exactly (lower − origin)/scale and (upper − origin)/scale; ±∞ stay
  /// infinite, lower = upper fixes the column. Throws std::invalid_argument naming `j`, `lower`,
  /// `upper`, `origin` or `scale` (finite, scale > 0, lower ≤ upper, not +∞/−∞ on the wrong side).
  void SetScaledBounds(Eigen::Index j, double lower, double upper, double origin, double scale);
  /// Replaces the objective (exactly, and in the double twin). Throws std::invalid_argument (`c:`).
  void SetObjective(const Eigen::VectorXd& c);
  /// The fast certified path on the current data (LPX-011): a floating solve of the rounded problem,
  /// warm-started from the previous floating basis, then its basis recomputed exactly
  /// (CertifyFloatingOptimum semantics: `certified` or `fallback_used`); an infeasible floating
  /// verdict is certified by its Farkas y (exact gap > 0). With a zero objective this is an exact
  /// feasibility check whose fallback is the exact phase 1 (LPX-012).
  ExactLpResult Solve();
  /// The floating solve of the last Solve (its basis, iterations, time).
  const Simplex<double>::Summary& floating_summary() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace polystance
