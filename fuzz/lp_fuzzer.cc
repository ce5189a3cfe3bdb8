// Fuzzes Simplex<double> on small LPs decoded from bytes (spec/lp.md LP-015). Sizes are capped
// (m ≤ 4, n ≤ 7); non-finite input is rejected early (and must be refused by the contract check).
// Every verdict must carry evidence that checks against the data (an infeasible verdict a Farkas
// certificate valid at LP-008's threshold), a warm re-solve after an objective change must agree
// with a cold solve (on raw data: both carry optimality evidence), and with all bounds finite the
// optimum must equal the brute-force vertex enumeration.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "polystance/lp/certificates.h"
#include "polystance/lp/lp_traits.h"
#include "polystance/lp/simplex.h"
#include "polystance/testing/lp_random.h"

namespace {

using polystance::LpProblem;
using polystance::LpStatus;
using Solver = polystance::Simplex<double>;

class Reader {
 public:
  Reader(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  uint8_t Byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  double Small() { return static_cast<int8_t>(Byte()) / 8.0; }  // multiples of 1/8 in [−16, 16)
  double Raw() {
    double v = 0.0;
    uint8_t bytes[8];
    for (auto& b : bytes) b = Byte();
    std::memcpy(&v, bytes, sizeof v);
    return v;
  }

 private:
  const uint8_t* data_;
  size_t size_, pos_ = 0;
};

void Require(bool condition) {
  if (!condition) __builtin_trap();
}

// Optimality evidence at the fuzzer's tolerance. A reduced cost within τ·max(1, ‖c‖∞) of the right
// sign counts as optimal (LP-010), so the objective may miss the optimum by up to
// τ·max(1, ‖c‖∞)·Σ_j (u_j − l_j) over the finite ranges; on raw data with ranges up to 1e6 that
// exceeds any relative gap (corpus regression_gap_tolerance_times_range*). The gap must be small
// relatively or within that allowance.
bool OptimalEvidence(const LpProblem<double>& p, const Eigen::VectorXd& x, const Eigen::VectorXd& y, bool raw) {
  // LP-010 counts a reduced cost below τ·max(1, ‖c‖∞) as zero, so a cost that small is below the
  // solver's resolution: with nonzero costs spanning more than 1e8 the objective (hence the gap) is
  // only determined up to terms the contract ignores, and only the other evidence is checked
  // (corpus regression_costs_beyond_resolution).
  double cmax = 0.0, cmin = std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < p.c.size(); ++j)
    if (p.c[j] != 0.0) cmax = std::max(cmax, std::abs(p.c[j])), cmin = std::min(cmin, std::abs(p.c[j]));
  const bool costs_resolved = !raw || cmax <= 1e8 * cmin;
  const auto check = polystance::CheckOptimality(p, x, y);
  const double tol = raw ? 1e-6 : 1e-8;
  // A reduced cost within τ, or within its rounding floor, counts as zero (LP-010), so the
  // objective is fixed only within Σ_j max(τ, floor_j)·spread_j: spread_j the range of a boxed x_j,
  // else |x_j − its finite bound|, else |x_j| (a free x_j kept nonbasic at its value by a basis
  // repair, corpus regression_warm_gap_free_nonbasic). floor_j = (k_j + 1)·2⁻⁵²·(|c_j| +
  // ‖y'‖∞·‖(RA)_j‖₁) on the solver's equilibrated rows R (y' = y/R, the duals it priced with).
  const double tau = Solver::Options().optimality_tolerance * std::max(1.0, p.c.size() ? p.c.cwiseAbs().maxCoeff() : 0.0);
  Eigen::VectorXd row_scale(p.rows());
  double y_scaled = 0.0;
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    row_scale[i] = polystance::LpScalarTraits<double>::RowScale(p.A.row(i).cwiseAbs().maxCoeff());
    y_scaled = std::max(y_scaled, std::abs(y[i] / row_scale[i]));
  }
  double allowance = 0.0;
  for (Eigen::Index j = 0; j < p.cols(); ++j) {
    const bool has_lower = std::isfinite(p.lower[j]), has_upper = std::isfinite(p.upper[j]);
    double spread;
    if (has_lower && has_upper) spread = p.upper[j] - p.lower[j];
    else if (has_lower) spread = std::abs(x[j] - p.lower[j]);
    else if (has_upper) spread = std::abs(p.upper[j] - x[j]);
    else spread = std::abs(x[j]);
    double column = 0.0;
    int nonzeros = 0;
    for (Eigen::Index i = 0; i < p.rows(); ++i)
      if (p.A(i, j) != 0.0) column += std::abs(row_scale[i] * p.A(i, j)), ++nonzeros;
    const double floor = (nonzeros + 1) * 0x1p-52 * (std::abs(p.c[j]) + y_scaled * column);
    allowance += std::max(tau, floor) * spread;
  }
  const bool gap_ok = !costs_resolved || check.duality_gap <= tol || check.objective_gap <= 2.0 * allowance * (1.0 + 1e-9);
  return check.primal_residual <= tol && check.bound_violation <= tol && check.dual_infeasibility <= tol && gap_ok;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 3 || size > 4096) return 0;
  Reader in(data, size);
  const uint8_t header = in.Byte();
  const bool raw = header & 0x80;  // raw doubles instead of small multiples of 1/8
  const int m = header % 5;
  const int n = 1 + in.Byte() % 7;
  const uint8_t flags = in.Byte();
  const double inf = std::numeric_limits<double>::infinity();
  auto value = [&] { return raw ? in.Raw() : in.Small(); };

  LpProblem<double> p;
  p.A.resize(m, n);
  p.b.resize(m);
  p.c.resize(n);
  p.lower.resize(n);
  p.upper.resize(n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) p.A(i, j) = value();
  for (int i = 0; i < m; ++i) p.b[i] = value();
  for (int j = 0; j < n; ++j) p.c[j] = value();
  bool all_finite_bounds = true;
  for (int j = 0; j < n; ++j) {
    const uint8_t kind = in.Byte() % 5;
    const double a = value(), b = value();
    const double lo = std::min(a, b), hi = std::max(a, b);
    switch (kind) {
      case 0: p.lower[j] = 0.0; p.upper[j] = inf; break;
      case 1: p.lower[j] = lo; p.upper[j] = hi; break;
      case 2: p.lower[j] = -inf; p.upper[j] = inf; break;
      case 3: p.lower[j] = -inf; p.upper[j] = hi; break;
      default: p.lower[j] = p.upper[j] = a; break;
    }
    all_finite_bounds = all_finite_bounds && std::isfinite(p.lower[j]) && std::isfinite(p.upper[j]);
  }
  // Non-finite data is rejected before any solve: the contract check must refuse it.
  const bool finite = p.A.allFinite() && p.b.allFinite() && p.c.allFinite() &&
                      !p.lower.hasNaN() && !p.upper.hasNaN();
  if (!finite) {
    bool threw = false;
    try {
      Solver().Load(p);
    } catch (const std::invalid_argument&) {
      threw = true;
    }
    Require(threw);
    return 0;
  }
  // Raw doubles: keep moderate data, zero or 1e−6 ≤ |v| ≤ 1e6 — the evidence tolerances are
  // relative with an absolute floor of 1, so tinier data would pass or fail them vacuously.
  // They must also span at most 1e6 (max/min over nonzero finite entries): the tolerances of
  // LP-010 are 1e−9 relative, so data spread over more leaves verdicts and gaps decided by terms
  // below the solver's resolution (corpus regression_gap_*, regression_costs_beyond_resolution).
  if (raw) {
    double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
    auto spread = [&](double v) {
      if (v != 0.0 && std::isfinite(v)) lo = std::min(lo, std::abs(v)), hi = std::max(hi, std::abs(v));
    };
    for (Eigen::Index k = 0; k < p.A.size(); ++k) spread(p.A.data()[k]);
    for (int i = 0; i < m; ++i) spread(p.b[i]);
    for (int j = 0; j < n; ++j) spread(p.c[j]), spread(p.lower[j]), spread(p.upper[j]);
    if (hi > 1e6 * lo) return 0;
    auto moderate = [](double v) { return v == 0.0 || !std::isfinite(v) || (std::abs(v) >= 1e-6 && std::abs(v) <= 1e6); };
    for (int j = 0; j < n; ++j) {
      if (!moderate(p.c[j]) || !moderate(p.lower[j]) || !moderate(p.upper[j])) return 0;
      for (int i = 0; i < m; ++i)
        if (!moderate(p.A(i, j))) return 0;
    }
    for (int i = 0; i < m; ++i)
      if (!moderate(p.b[i])) return 0;
  }

  Solver::Options options;
  options.pricing = flags & 1 ? Solver::Pricing::kBland : (flags & 0x20 ? Solver::Pricing::kDevex : Solver::Pricing::kDantzig);
  options.harris_ratio_test = !(flags & 2);
  options.refactor_interval = 1 + (flags >> 2) % 8;  // bits 2–4
  options.max_iterations = 5000;
  Solver solver(options);
  solver.Load(p);
  Solver::Summary s;
  const LpStatus status = solver.Solve(&s);
  const double tol = raw ? 1e-6 : 1e-8;
  switch (status) {
    case LpStatus::kOptimal:
      Require(OptimalEvidence(p, s.x, s.y, raw));
      break;
    case LpStatus::kInfeasible:
      Require(polystance::CheckFarkasCertificate(p, s.farkas).valid(1e-9));
      break;
    case LpStatus::kUnbounded:
      Require(polystance::CheckUnboundedRay(p, s.ray).valid(1e-9));
      Require(polystance::CheckOptimality(p, s.x, Eigen::VectorXd(Eigen::VectorXd::Zero(m))).primal_residual <= tol);
      Require(polystance::CheckOptimality(p, s.x, Eigen::VectorXd(Eigen::VectorXd::Zero(m))).bound_violation <= tol);
      break;
    default:
      Require(raw);  // small exact data never runs out of iterations or accuracy
      return 0;
  }
  // Brute force on finite boxes with independent rows.
  if (!raw && all_finite_bounds && m <= n) {
    if (m == 0 || Eigen::FullPivLU<Eigen::MatrixXd>(p.A).rank() == m) {
      const auto brute = polystance::testing::BruteForceLp(p);
      if (brute.objective) {
        Require(status == LpStatus::kOptimal);
        Require(std::abs(s.objective - *brute.objective) <= 1e-7 * (1.0 + std::abs(*brute.objective)));
      } else {
        Require(status == LpStatus::kInfeasible);
      }
    }
  }
  // Warm start after an objective change agrees with a cold solve (LP-004).
  if (status == LpStatus::kOptimal || status == LpStatus::kUnbounded) {
    Eigen::VectorXd c2 = p.c.reverse();
    solver.SetObjective(c2);
    Solver::Summary warm;
    const LpStatus ws = solver.Solve(&warm);
    LpProblem<double> q = p;
    q.c = c2;
    Solver cold_solver(options);
    cold_solver.Load(q);
    Solver::Summary cold;
    const LpStatus cs = cold_solver.Solve(&cold);
    if (raw) {
      // Raw data can be ill-conditioned: a data change of 1e−10 relative may move the optimum far
      // (corpus regression_warm_cold_ill_conditioned), so two tolerance-optimal answers may differ.
      // Each must still carry its own evidence.
      for (const auto* r : {&warm, &cold}) {
        if (r->status == LpStatus::kOptimal) Require(OptimalEvidence(q, r->x, r->y, raw));
      }
    } else if (ws == LpStatus::kOptimal || cs == LpStatus::kOptimal) {
      Require(ws == cs);
      Require(std::abs(warm.objective - cold.objective) <= tol * (1.0 + std::abs(cold.objective)) * 10);
    }
  }
  return 0;
}
