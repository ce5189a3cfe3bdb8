#pragma once
/// \file Dense bounded-variable revised primal simplex (spec/lp.md, LP-001…LP-012).
///
/// Solves  min cᵀx  s.t.  A x = b,  l ≤ x ≤ u  on the extended system [A I](x; a) = b whose m
/// artificial columns a are fixed at 0. A composite phase 1 minimises the sum of the bound
/// violations of the basic variables from whatever basis the solve starts with (the artificial
/// basis when cold, the previous optimal basis when warm), so the same loop serves a cold start,
/// a warm start after an objective change (already feasible: phase 1 takes 0 pivots) and a warm
/// start after a bound change. The basis is kept as a dense LU with partial pivoting plus
/// product-form eta updates. Every array the pivot loop touches is allocated by Load().

#include <string>
#include <type_traits>
#include <vector>

#include "polystance/lp/lp_problem.h"

namespace polystance {

namespace internal {
/// A number type may bring its own basis factorization, LpScalarTraits<Scalar>::BasisFactor
/// (LPX-013: fraction-free for exact rationals), with Index Factorize(const Matrix& basis)
/// (−1, or the position of a dependent column; row_order()[pivots()…] then lists the unpivoted rows),
/// Solve(Vector&) (v ← B₀⁻¹v) and SolveTransposed(Vector&) (v ← B₀⁻ᵀv). The simplex keeps its
/// eta file on top. Without one, the dense LU below is used.
struct NoBasisFactor {};
template <class T, class = void>
struct BasisFactorOf {
  using type = NoBasisFactor;
};
template <class T>
struct BasisFactorOf<T, std::void_t<typename LpScalarTraits<T>::BasisFactor>> {
  using type = typename LpScalarTraits<T>::BasisFactor;
};
}  // namespace internal

template <class Scalar>
class Simplex {
 public:
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Traits = LpScalarTraits<Scalar>;

  /// Dantzig: largest |d_j|; Devex: largest d_j²/w_j with Forrest–Goldfarb reference weights
  /// (approximate steepest edge, reset at each Solve); Bland: smallest eligible index.
  enum class Pricing { kDantzig, kDevex, kBland };

  /// Tolerances and rules (LP-010). Defaults come from LpScalarTraits<Scalar>.
  struct Options {
    /// δ: basic x_j is feasible iff l_j − δ(1 + |l_j|) ≤ x_j ≤ u_j + δ(1 + |u_j|); also Harris' relaxation.
    Scalar primal_feasibility_tolerance = Traits::PrimalFeasibilityTolerance();
    /// τ: nonbasic j may enter iff d_j = c_j − yᵀA_j < −τ·max(1, ‖c‖∞) at lower (> at upper, |d_j| > … if free)
    /// and, in floating point, |d_j| is above its rounding floor (LP-010), so τ = 0 means optimal to rounding.
    Scalar optimality_tolerance = Traits::OptimalityTolerance();
    /// τ₁: the same rule in phase 1 (costs ±1 on the infeasible basic variables, no ‖c‖ scaling). Phase 1
    /// fixes no objective value — a feasible end is a primal fact and an infeasible one must pass its
    /// Farkas check (LP-008) — so a tight τ for phase 2's value need not tighten it (RPH-010).
    Scalar phase1_tolerance = Traits::OptimalityTolerance();
    /// The ratio test ignores α_i = (B⁻¹A_q)_i with |α_i| ≤ this · max(1, ‖α‖∞).
    Scalar pivot_tolerance = Traits::PivotTolerance();
    /// LU calls a basis column dependent when its best pivot is ≤ this · max(1, ‖B_k‖∞) (then repaired, LP-011).
    Scalar singular_tolerance = Traits::SingularTolerance();
    /// Refactorize when ‖B x_B − (b − N x_N)‖∞ > this · (1 + ‖b‖∞ + ‖N x_N‖∞ + ‖B‖∞‖x_B‖∞).
    Scalar residual_tolerance = Traits::ResidualTolerance();
    /// Refactorize when the pivot from FTRAN and from BTRAN disagree: |α_r − (e_rᵀB⁻¹)A_q| > this · (1 + |α_r|).
    Scalar pivot_agreement_tolerance = Traits::PivotAgreementTolerance();
    /// A pivot is degenerate when its step θ ≤ this · (1 + |x_q|).
    Scalar degenerate_step_tolerance = Traits::DegenerateStepTolerance();
    /// Eta updates before a scheduled refactorization (B = LU after this many basis changes).
    int refactor_interval = Traits::RefactorInterval();
    /// ‖B x_B − (b − N x_N)‖∞ is recomputed every this many iterations (and after optimality).
    int residual_check_interval = 16;
    /// Bland's rule (smallest index enters and leaves) after this many consecutive degenerate
    /// pivots, until the next non-degenerate one (LP-005).
    int degenerate_pivots_before_bland = 20;
    /// false disables the switch to Bland's rule (for tests that show cycling).
    bool anti_cycling = true;
    /// Harris' two-pass ratio test (largest |α_i| among ratios within the δ-relaxed minimum); else textbook.
    bool harris_ratio_test = true;
    Pricing pricing = Pricing::kDantzig;
    /// Cap on iterations = pivots + bound flips.
    int max_iterations = 100000;
    /// false leaves Summary::reduced_costs empty, for callers that read only x, y and the basis:
    /// forming d over all n columns is ≈ 4 % of an exact polyhedron (LP-017).
    bool report_reduced_costs = true;

    /// False, with the reason in *why, when a tolerance is negative, NaN or ≥ 1, or a count is out of range.
    bool Validate(std::string* why) const;
  };

  /// Outcome of Solve (LP-002): status, message, evidence, counters.
  struct Summary {
    LpStatus status = LpStatus::kNotRun;
    std::string message = "Simplex::Solve was not called.";
    Scalar objective = Scalar(0);  ///< cᵀx
    Vector x;               ///< primal point (optimal; the last iterate otherwise), n
    Vector y;               ///< row duals, m: optimal ⇒ d = c − Aᵀy satisfies the sign conditions
    Vector reduced_costs;   ///< d = c − Aᵀy, n (empty without Options::report_reduced_costs)
    Vector farkas;          ///< infeasible: y with yᵀb > h(Aᵀy), ‖y‖∞ = 1 (LP-008)
    Vector ray;             ///< unbounded: d with Ad = 0, in the bounds' recession cone, cᵀd < 0, ‖d‖∞ = 1 (LP-009)
    LpBasis basis;          ///< final basis (optimal: an optimal basis to warm start from)
    int iterations = 0;          ///< pivots + bound flips, both phases
    int pivots = 0;              ///< basis changes
    int bound_flips = 0;         ///< the entering variable moved to its other bound, basis unchanged
    int phase1_iterations = 0;   ///< iterations spent while some basic variable was infeasible
    int degenerate_pivots = 0;
    int bland_pivots = 0;        ///< iterations chosen by Bland's rule
    int refactorizations = 0;
    int basis_repairs = 0;       ///< dependent basis columns replaced by artificials (LP-011)
    bool warm_start = false;     ///< the solve began from an existing basis
    double max_residual = 0.0;   ///< largest relative ‖B x_B − (b − N x_N)‖∞ seen at a check
    double time_ms = 0.0;

    std::string BriefReport() const;
    std::string FullReport() const;
  };

  Simplex() = default;
  explicit Simplex(const Options& options) : options_(options) {}

  const Options& options() const { return options_; }
  /// Takes effect at the next Solve (which reallocates the eta file if refactor_interval grew).
  void set_options(const Options& options) { options_ = options; }

  /// Copies the problem, allocates the workspace and forgets any basis (next solve is cold).
  /// Throws std::invalid_argument per LpProblem::CheckContract.
  void Load(const LpProblem<Scalar>& problem);
  const LpProblem<Scalar>& problem() const { return problem_; }

  /// Replaces c and keeps the basis: the next Solve is warm and skips phase 1 (LP-004).
  /// Throws std::invalid_argument (`c`) on a size mismatch or non-finite entry.
  void SetObjective(const Vector& c);
  /// Replaces the bounds of variable j and keeps the basis (a nonbasic j moves to its nearest
  /// finite bound); the next Solve starts with phase 1 if the basis became infeasible.
  void SetVariableBounds(Eigen::Index j, const Scalar& lower, const Scalar& upper);
  /// Starts the next Solve from `basis` (LP-006). Throws std::invalid_argument (`basis`) when sizes
  /// are wrong, the basic count is not m, or a nonbasic status names an infinite bound.
  void SetBasis(const LpBasis& basis);
  /// The next Solve starts cold from the artificial basis.
  void ResetBasis() { has_basis_ = false; }
  bool has_basis() const { return has_basis_; }

  /// Solves from the current basis (warm) or the artificial basis (cold) and fills *summary.
  /// With invalid options returns kInvalidOptions without running. Never throws for a
  /// mathematical outcome. Reusing the same *summary makes a solve allocation-free (LP-012).
  LpStatus Solve(Summary* summary);

 private:
  using Index = Eigen::Index;
  bool IsFixed(Index j) const { return !(lower_[j] < upper_[j]); }
  bool HasLower(Index j) const { return Traits::IsFinite(lower_[j]); }
  bool HasUpper(Index j) const { return Traits::IsFinite(upper_[j]); }
  Scalar RelaxedLower(Index j, const Scalar& delta) const;
  Scalar RelaxedUpper(Index j, const Scalar& delta) const;
  Scalar ColumnDot(Index j, const Vector& v) const;
  // d_j = c_j − A_jᵀy_ (0 − … in phase 1); kOwnFactor: from the factor's integer image of y_.
  Scalar PhaseReducedCost(Index j, bool phase1);
  void PriceAll(bool phase1);  // dense_pricing_: d_ ← c − Aᵀy_ (0 − Aᵀy_ in phase 1), every column
  void CrashBasis();
  void PlaceNonbasic(Index j);
  bool Factorize();
  void Displace(Index j);  // j leaves the basis in a repair: to its nearer finite bound, else free
  void Ftran(Vector& v);  // v ← B⁻¹v
  void ApplyEtas(Vector& v) const;  // Ftran's eta part: v ← E_k ⋯ E_1 v
  void Btran(Vector& v);  // v ← B⁻ᵀv
  void ComputeBasicValues();
  Scalar BasicResidual();
  Scalar DualResidual() const;
  Scalar PhaseCosts(bool* phase1);
  Index EstimatedEntering(bool phase1, const Scalar& tau, Scalar* dq);
  void ExportBasis(LpBasis* basis) const;

  Options options_;
  LpProblem<Scalar> problem_;
  bool has_problem_ = false;
  bool has_basis_ = false;
  bool factor_valid_ = false;
  Index m_ = 0, n_ = 0, total_ = 0;  // total_ = n + m (structural then artificial)

  Matrix a_;                     // R A: rows equilibrated by powers of two
  // Floating-point types with at least a third of A nonzero price all columns at once, row by
  // row (PriceAll), from R A stored row-major; the others price column by column (ColumnDot).
  bool dense_pricing_ = false;
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> a_rows_;
  std::vector<Index> nonzero_rows_;  // PriceAll's rows with y_i ≠ 0, m
  Vector b_, row_scale_;         // R b and diag(R)
  // The nonzeros of R A by column (pricing and column loads cost O(nnz), not O(mn)).
  std::vector<Index> col_start_, row_index_;
  std::vector<Scalar> value_;
  Vector lower_, upper_, cost_;  // extended bounds and costs, total_
  Vector x_;                     // values of all variables, total_
  std::vector<VariableStatus> status_;
  std::vector<Index> basic_;     // basic_[k]: variable at basis position k
  std::vector<Index> position_;  // position_[j]: basis position of j, or −1

  using BasisFactor = typename internal::BasisFactorOf<Scalar>::type;
  static constexpr bool kOwnFactor = !std::is_same_v<BasisFactor, internal::NoBasisFactor>;
  BasisFactor basis_factor_;    // kOwnFactor: B_0 factorized by the number type (lu_ holds B_0)
  Matrix lu_;                   // P B_0 = L U, unit L below the diagonal, U on and above
  std::vector<Index> perm_;     // row k of P B_0 is row perm_[k] of B_0
  Matrix eta_alpha_;            // m × refactor_interval: α columns of the eta file
  std::vector<Index> eta_row_;  // pivot position of each eta
  int eta_count_ = 0;
  bool factor_holds_y_ = false;  // kOwnFactor: the factor's last SolveTransposed is y_

  Vector y_, d_, alpha_, rho_, rhs_, work_, basic_cost_, col_scale_;
  Vector devex_weight_;  // total_: Devex reference weights w_j ≥ 1
  // Exact types only: double images of value_, cost_ and y_ for the estimated pricing pass.
  std::vector<double> approx_value_, approx_cost_, approx_y_;
  // Floating types only, total_: the rounding floor of d_j is rounding_y_[j]·‖y‖∞ + rounding_cost_[j]·|c_j|.
  std::vector<double> rounding_y_, rounding_cost_;
  Scalar b_norm_ = Scalar(0), c_norm_ = Scalar(0);
  int refactorizations_ = 0, repairs_ = 0;
  double max_residual_ = 0.0;
};

/// Solve with cold restarts (LP-018): when the solve ends at the iteration cap or in a numerical
/// failure, re-solve cold with the textbook ratio test (if Harris' was on), and if that fails too,
/// cold with the solver's own options. Both stalls were seen: Harris' test stalling a degenerate
/// phase 1 where the textbook one ends (RPH-005), and a warm basis stalling both tests where a cold
/// Harris solve ends (VER-009's random set 454). The options are restored; `iterations` in the
/// summary counts every solve.
template <class Scalar>
LpStatus SolveWithRestarts(Simplex<Scalar>& lp, typename Simplex<Scalar>::Summary* summary) {
  auto failed = [](LpStatus st) { return st == LpStatus::kIterationLimit || st == LpStatus::kNumericalFailure; };
  LpStatus status = lp.Solve(summary);
  if (!failed(status)) return status;
  int spent = summary->iterations;
  const typename Simplex<Scalar>::Options options = lp.options();
  if (options.harris_ratio_test) {
    typename Simplex<Scalar>::Options textbook = options;
    textbook.harris_ratio_test = false;
    lp.set_options(textbook);
    lp.ResetBasis();
    status = lp.Solve(summary);
    lp.set_options(options);
    spent += summary->iterations;
    if (!failed(status)) {
      summary->iterations = spent;
      return status;
    }
  }
  lp.ResetBasis();
  status = lp.Solve(summary);
  summary->iterations += spent;
  return status;
}

extern template class Simplex<double>;
extern template class Simplex<long double>;  // lib/src/lp/simplex_long_double.cc (LP-016)

}  // namespace polystance
