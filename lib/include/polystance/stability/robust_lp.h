#pragma once
/// \file The LP in (c, λ) of DESIGN.md §2, built once per stance (spec/stability.md STB-003…STB-009):
/// support function h(d) = max dᵀc over the robust set P ∩ box with warm starts, membership of a
/// fixed CoM with a witness or a certificate, and the generator-weight margin.

#include <optional>
#include <string>

#include "polystance/lp/simplex.h"
#include "polystance/stability/robust_model.h"

namespace polystance {

/// Which LP the builder writes (STB-003).
enum class RobustLpKind {
  kSupport,     ///< c free in the box, objective −dᵀc
  kMembership,  ///< c fixed, objective 0
  kMargin,      ///< c fixed, λ = ν + t·1 with ν ≥ 0, t ≤ 1, objective −t (STB-008)
};

/// The LP of `kind` on the normalized variables (c', λ', s'); `com` is used by the fixed-c kinds.
/// Every entry is computed in Scalar from the model's doubles (STB-011): ρ_i = (r_i − o)/L,
/// ρ_i × g_ik, w'_j = w_j/F, the bounds (box − o)/L, (com − o)/L, fmin/F, fmax/F. Over rationals the
/// LP is the model's exactly; over double or long double each entry is that value rounded along
/// the way (one rounding per operation). Definition in robust_lp_impl.h; double and long double are
/// instantiated in the stability module, rationals in stability_exact.
template <class Scalar = double>
LpProblem<Scalar> BuildRobustLp(const RobustModel& model, RobustLpKind kind, const Vec3& com = Vec3::Zero());
extern template LpProblem<double> BuildRobustLp<double>(const RobustModel&, RobustLpKind, const Vec3&);
extern template LpProblem<long double> BuildRobustLp<long double>(const RobustModel&, RobustLpKind, const Vec3&);

/// Column layout of BuildRobustLp (STB-003).
struct RobustLpLayout {
  Eigen::Index margin_column = -1;  ///< t, kMargin only
  Eigen::Index lambda_begin = 3;    ///< λ'_{j,i,k} at lambda_begin + (j·P + i)·K + k
  Eigen::Index slack_begin = 0;     ///< s'_{j,b} at slack_begin + j·B + b (b indexes bounded_points)
  Eigen::Index cols = 0, rows = 0;
};
RobustLpLayout LayoutOf(const RobustModel& model, RobustLpKind kind);

/// Answer of a support query (STB-004).
struct SupportResult {
  LpStatus status = LpStatus::kNotRun;  ///< kOptimal; kInfeasible: P ∩ box is empty
  Vec3 point = Vec3::Zero();            ///< argmax dᵀc, a robust CoM (its witness checks)
  double value = 0.0;                   ///< dᵀpoint = h(d)
  int iterations = 0;                   ///< simplex iterations of this query
  bool warm_start = false;
};

/// Answer of a membership query (STB-005…STB-008).
struct RobustnessResult {
  bool robust = false;
  LpStatus lp_status = LpStatus::kNotRun;  ///< of the membership LP: optimal ⇒ robust, infeasible ⇒ not
  std::string message = "IsRobust was not called.";
  std::optional<RobustWitness> witness;          ///< when robust
  std::optional<RobustCertificate> certificate;  ///< when not robust
  WitnessCheck witness_check;                    ///< recomputed from the data
  CertificateCheck certificate_check;            ///< recomputed from the data
  /// max t with all generator weights λ ≥ t·F (F = model.force_scale()), capped at 1; −∞ when the
  /// equations cannot hold even with signed weights. Robust ⇔ margin ≥ 0 (STB-008).
  double margin = 0.0;
  LpStatus margin_status = LpStatus::kNotRun;
  int iterations = 0;  ///< simplex iterations (membership + margin)
};

/// Keeps the support LP and its last basis: successive directions warm-start (LP-004).
class RobustLp {
 public:
  /// Throws std::invalid_argument if `options` fail Validate (`options: …`).
  explicit RobustLp(RobustModel model, const Simplex<double>::Options& options = {});

  const RobustModel& model() const { return model_; }
  /// h(d) = max dᵀc over c ∈ P ∩ box, from the previous optimal basis when there is one.
  /// Throws std::invalid_argument (`direction`) unless d is finite and non-zero.
  SupportResult Support(const Vec3& direction);
  /// Membership of c with witness or certificate, and the margin when `with_margin`.
  /// Throws std::invalid_argument (`com`) unless c is finite.
  RobustnessResult Check(const Vec3& com, bool with_margin = true);
  /// The support LP as solved (normalized variables; its objective is the last direction's).
  const LpProblem<double>& support_problem() const { return support_.problem(); }
  /// The Summary of the last LP solved by Support.
  const Simplex<double>::Summary& last_support_summary() const { return support_summary_; }
  /// Forget the support basis: the next Support is a cold start.
  void ResetSupportBasis() { support_.ResetBasis(); }
  /// The next Support starts from `basis`, an optimal basis of an earlier Support of this LP
  /// (last_support_summary().basis): a nearby direction then needs few pivots. Throws
  /// std::invalid_argument (`basis`) per Simplex::SetBasis.
  void SetSupportBasis(const LpBasis& basis) { support_.SetBasis(basis); }

 private:
  RobustModel model_;
  Simplex<double>::Options options_;
  Simplex<double> support_;
  Simplex<double>::Summary support_summary_;
  Eigen::VectorXd objective_;  // Support's objective, sized once
  Simplex<double> membership_, margin_;
  bool membership_loaded_ = false, margin_loaded_ = false;
  Simplex<double>::Summary membership_summary_, margin_summary_;
};

/// One-shot membership (STB-005): builds the model of `stance` in `scenario` and checks `com`.
RobustnessResult IsRobust(const Stance& stance, const Scenario& scenario, const Vec3& com, bool with_margin = true);

}  // namespace polystance
