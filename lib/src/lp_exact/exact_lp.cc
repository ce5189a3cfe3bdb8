// SolveExact and the certified path (spec/lp_exact.md): the double data converted exactly, the one
// simplex algorithm run over CGAL::Gmpq, and every verdict rechecked in rationals from the data.

#include "polystance/lp_exact/exact_lp.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "lp_exact/gmpq_lp_traits.h"
#include "polystance/lp/certificates.h"

namespace polystance {
namespace internal {

std::string RationalString(const Rational& x) {
  std::ostringstream out;
  out << x.numerator();
  if (mpz_cmp_ui(mpq_denref(x.mpq()), 1) != 0) out << "/" << x.denominator();
  return out.str();
}

}  // namespace internal

namespace {

using internal::Rational;
using internal::RationalString;
using internal::RationalVector;
using internal::ToRational;
using Q = Rational;
using QTraits = LpScalarTraits<Q>;
using QSimplex = Simplex<Q>;
using Clock = std::chrono::steady_clock;

bool Fail(std::string* why, const std::string& reason) {
  *why = reason;
  return false;
}

double MillisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

LpProblem<Q> ToExact(const LpProblem<double>& p) {
  LpProblem<Q> q;
  const Eigen::Index m = p.rows(), n = p.cols();
  q.A.resize(m, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < m; ++i) q.A(i, j) = ToRational(p.A(i, j));
  q.b.resize(m);
  for (Eigen::Index i = 0; i < m; ++i) q.b[i] = ToRational(p.b[i]);
  q.c.resize(n);
  q.lower.resize(n);
  q.upper.resize(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    q.c[j] = ToRational(p.c[j]);
    q.lower[j] = ToRational(p.lower[j]);
    q.upper[j] = ToRational(p.upper[j]);
  }
  return q;
}

// ToExact after LpProblem::CheckContract (LPX-007): no NaN or misplaced ∞ reaches the rationals.
LpProblem<Q> ToExactChecked(const LpProblem<double>& p) {
  p.CheckContract();
  return ToExact(p);
}

void Export(const RationalVector& v, std::vector<std::string>* text, Eigen::VectorXd* value) {
  text->resize(static_cast<std::size_t>(v.size()));
  value->resize(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    (*text)[static_cast<std::size_t>(i)] = RationalString(v[i]);
    (*value)[i] = QTraits::ToDouble(v[i]);
  }
}

// Ax = b and l ≤ x ≤ u, exactly.
bool ExactlyFeasible(const LpProblem<Q>& p, const RationalVector& x, std::string* why) {
  if (x.size() != p.cols()) return Fail(why, "x has the wrong size");
  for (Eigen::Index j = 0; j < p.cols(); ++j) {
    if (QTraits::IsFinite(p.lower[j]) && x[j] < p.lower[j])
      return Fail(why, "x_" + std::to_string(j) + " below its lower bound");
    if (QTraits::IsFinite(p.upper[j]) && p.upper[j] < x[j])
      return Fail(why, "x_" + std::to_string(j) + " above its upper bound");
  }
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    Q row(0);
    for (Eigen::Index j = 0; j < p.cols(); ++j)
      if (!CGAL::is_zero(x[j]) && !CGAL::is_zero(p.A(i, j))) row += p.A(i, j) * x[j];
    if (row != p.b[i]) return Fail(why, "row " + std::to_string(i) + " of Ax = b violated");
  }
  return true;
}

// With d = c − Aᵀy: d_j > 0 only at a finite lower bound x_j = l_j, d_j < 0 only at a finite upper
// bound x_j = u_j. With feasibility this is complementary slackness, so cᵀx = g(y): x is optimal.
bool ExactlyDualOptimal(const LpProblem<Q>& p, const RationalVector& x, const RationalVector& y, std::string* why) {
  if (y.size() != p.rows()) return Fail(why, "y has the wrong size");
  for (Eigen::Index j = 0; j < p.cols(); ++j) {
    Q d = p.c[j];
    for (Eigen::Index i = 0; i < p.rows(); ++i)
      if (!CGAL::is_zero(y[i]) && !CGAL::is_zero(p.A(i, j))) d -= p.A(i, j) * y[i];
    if (Q(0) < d && !(QTraits::IsFinite(p.lower[j]) && x[j] == p.lower[j]))
      return Fail(why, "reduced cost " + std::to_string(j) + " > 0 off its lower bound");
    if (d < Q(0) && !(QTraits::IsFinite(p.upper[j]) && x[j] == p.upper[j]))
      return Fail(why, "reduced cost " + std::to_string(j) + " < 0 off its upper bound");
  }
  return true;
}

// Ad = 0, d in the recession cone of the bounds, cᵀd < 0 (slope returned).
bool ExactRay(const LpProblem<Q>& p, const RationalVector& d, Q* slope, std::string* why) {
  if (d.size() != p.cols()) return Fail(why, "ray has the wrong size");
  *slope = Q(0);
  for (Eigen::Index j = 0; j < p.cols(); ++j) {
    if (QTraits::IsFinite(p.lower[j]) && d[j] < Q(0)) return Fail(why, "ray leaves a lower bound");
    if (QTraits::IsFinite(p.upper[j]) && Q(0) < d[j]) return Fail(why, "ray leaves an upper bound");
    if (d[j] != Q(0)) *slope += p.c[j] * d[j];
  }
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    Q row(0);
    for (Eigen::Index j = 0; j < p.cols(); ++j)
      if (!CGAL::is_zero(d[j]) && !CGAL::is_zero(p.A(i, j))) row += p.A(i, j) * d[j];
    if (row != Q(0)) return Fail(why, "row " + std::to_string(i) + " of Ad = 0 violated");
  }
  if (!(*slope < Q(0))) return Fail(why, "ray is not a descent direction");
  return true;
}

// How a result came about: a plain solve, a floating optimal basis to certify, or a fallback from
// a floating verdict that was not (or could not be) certified.
enum class Mode { kSolve, kCertifyBasis, kFallback };

void Fill(const QSimplex::Summary& s, const LpProblem<Q>& qp, bool verify, ExactLpResult* r) {
  r->status = s.status;
  r->message = s.message;
  r->objective = RationalString(s.objective);
  r->objective_value = QTraits::ToDouble(s.objective);
  Export(s.x, &r->x, &r->x_value);
  Export(s.y, &r->y, &r->y_value);
  r->basis = s.basis;
  r->iterations = s.iterations;
  r->pivots = s.pivots;
  r->farkas.clear();
  r->farkas_value.resize(0);
  r->ray.clear();
  r->ray_value.resize(0);
  r->verified = false;
  std::string why;
  if (s.status == LpStatus::kInfeasible) {
    Export(s.farkas, &r->farkas, &r->farkas_value);
    Q gap(0);
    const bool finite = FarkasGap(qp, s.farkas, &gap);
    r->farkas_gap = finite ? RationalString(gap) : "inf";
    r->verified = finite && Q(0) < gap;
    why = "the exact Farkas gap is not positive";
  } else if (s.status == LpStatus::kUnbounded) {
    Export(s.ray, &r->ray, &r->ray_value);
    Q slope(0);
    const bool ray_ok = ExactRay(qp, s.ray, &slope, &why);
    r->ray_slope = RationalString(slope);
    r->verified = ray_ok && ExactlyFeasible(qp, s.x, &why);
  } else if (s.status == LpStatus::kOptimal) {
    r->verified = !verify || (ExactlyFeasible(qp, s.x, &why) && ExactlyDualOptimal(qp, s.x, s.y, &why));
  } else {
    return;
  }
  if (verify && !r->verified) {
    // Cannot happen for a correct exact simplex; reported rather than trusted.
    r->status = LpStatus::kNumericalFailure;
    r->message = "exact verification failed: " + why;
  }
}

ExactLpResult Run(const LpProblem<double>& problem, const LpBasis* basis, const ExactLpOptions& options, Mode mode) {
  const auto start = Clock::now();
  problem.CheckContract();
  ExactLpResult r;
  std::string why;
  if (!options.Validate(&why)) {
    r.status = LpStatus::kInvalidOptions;
    r.message = why;
    return r;
  }
  const LpProblem<Q> qp = ToExact(problem);
  QSimplex::Options so;
  so.max_iterations = options.max_iterations;
  so.report_reduced_costs = false;  // Fill reads x and y; ExactlyDualOptimal recomputes d (LP-017)
  QSimplex simplex(so);
  simplex.Load(qp);
  if (basis != nullptr && !basis->empty()) simplex.SetBasis(*basis);
  QSimplex::Summary s;
  simplex.Solve(&s);
  Fill(s, qp, options.verify, &r);
  if (mode == Mode::kCertifyBasis) {
    r.certified = r.status == LpStatus::kOptimal && s.iterations == 0 && s.basis_repairs == 0;
    r.fallback_used = !r.certified;
    if (r.certified) {
      r.message = "certified: the floating basis is exactly optimal";
    } else if (r.status == LpStatus::kOptimal || r.status == LpStatus::kInfeasible ||
               r.status == LpStatus::kUnbounded) {
      r.message = "fallback: the floating basis is not exactly optimal; exact simplex from it took " +
                  std::to_string(s.iterations) + " iterations, " + r.message;
    }
  } else if (mode == Mode::kFallback) {
    r.fallback_used = true;
    r.message = "fallback: exact simplex from the floating basis, " + r.message;
  }
  r.time_ms = MillisecondsSince(start);
  return r;
}

// The verdict of a floating Farkas vector whose exact gap yᵀb − h(Aᵀy) is positive (LPX-005).
ExactLpResult CertifiedInfeasible(const RationalVector& y, const Q& gap, Clock::time_point start) {
  ExactLpResult r;
  r.status = LpStatus::kInfeasible;
  r.message = "certified: the floating Farkas y has an exact gap > 0";
  Export(y, &r.farkas, &r.farkas_value);
  r.farkas_gap = RationalString(gap);
  r.verified = r.certified = true;
  r.x_value.resize(0);
  r.y_value.resize(0);
  r.time_ms = MillisecondsSince(start);
  return r;
}

RationalVector ExactFarkasVector(const LpProblem<double>& problem, const Eigen::VectorXd& y) {
  if (y.size() != problem.rows())
    throw std::invalid_argument("y: must have A.rows() = " + std::to_string(problem.rows()) + " entries");
  RationalVector q(y.size());
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    if (!std::isfinite(y[i])) throw std::invalid_argument("y: entry " + std::to_string(i) + " is not finite");
    q[i] = Q(y[i]);
  }
  return q;
}

}  // namespace

Simplex<long double>::Options PrecisionBoostOptions() {
  Simplex<long double>::Options o;
  o.optimality_tolerance = 0.0L;
  o.phase1_tolerance = 1e-12L;
  o.primal_feasibility_tolerance = 0.0L;
  o.max_iterations = 256;
  return o;
}

bool ExactLpOptions::Validate(std::string* why) const {
  if (max_iterations < 0) {
    if (why) *why = "max_iterations: must be >= 0";
    return false;
  }
  if (why) why->clear();
  return true;
}

std::string ExactLpResult::BriefReport() const {
  std::ostringstream out;
  out << "exact lp: " << ToString(status) << " (" << message << "), objective " << objective << " ≈ "
      << objective_value << ", " << iterations << " iterations" << (verified ? ", verified" : "")
      << (certified ? ", certified" : "") << (fallback_used ? ", fallback" : "") << ", " << time_ms << " ms";
  return out.str();
}

ExactLpResult SolveExact(const LpProblem<double>& problem, const ExactLpOptions& options) {
  return Run(problem, nullptr, options, Mode::kSolve);
}

ExactLpResult SolveExact(const LpProblem<double>& problem, const LpBasis& basis, const ExactLpOptions& options) {
  return Run(problem, &basis, options, Mode::kSolve);
}

ExactLpResult CertifyFloatingOptimum(const LpProblem<double>& problem, const LpBasis& basis,
                                     const ExactLpOptions& options) {
  if (basis.empty()) throw std::invalid_argument("basis: is empty (no floating solve to certify)");
  return Run(problem, &basis, options, Mode::kCertifyBasis);
}

ExactLpResult CertifyFloatingOptimum(const LpProblem<double>& problem, const Simplex<double>::Summary& summary,
                                     const ExactLpOptions& options) {
  if (summary.status == LpStatus::kOptimal) return CertifyFloatingOptimum(problem, summary.basis, options);
  if (summary.status == LpStatus::kInfeasible) {
    const auto start = Clock::now();
    problem.CheckContract();
    const RationalVector y = ExactFarkasVector(problem, summary.farkas);
    const LpProblem<Q> qp = ToExact(problem);
    Q gap(0);
    if (FarkasGap(qp, y, &gap) && Q(0) < gap) {
      return CertifiedInfeasible(y, gap, start);
    }
  }
  return Run(problem, summary.basis.empty() ? nullptr : &summary.basis, options, Mode::kFallback);
}

struct ExactLp::Impl {
  ExactLpOptions options;
  Simplex<double>::Options floating_options;
  std::string invalid_why;  // non-empty: the exact options failed Validate
  Simplex<double> floating;
  Simplex<double>::Summary floating_summary;
  // options.precision_boost (LPX-014): the long double twin between the double and the exact one.
  Simplex<long double> boost;
  Simplex<long double>::Summary boost_summary;
  QSimplex exact;
  QSimplex::Summary exact_summary;
};

ExactLp::ExactLp(const LpProblem<double>& problem, const ExactLpOptions& options,
                 const Simplex<double>::Options& floating_options)
    : ExactLp(internal::ExactLpData{ToExactChecked(problem), problem, CastLpProblem<long double>(problem)}, options,
              floating_options) {}

ExactLp::ExactLp(const internal::ExactLpData& data, const ExactLpOptions& options,
                 const Simplex<double>::Options& floating_options)
    : impl_(std::make_unique<Impl>()) {
  const LpProblem<double>& problem = data.floating;
  problem.CheckContract();
  auto same_shape = [&](const auto& q) {
    return q.A.rows() == problem.rows() && q.A.cols() == problem.cols() && q.b.size() == problem.rows() &&
           q.c.size() == problem.cols() && q.lower.size() == problem.cols() && q.upper.size() == problem.cols();
  };
  if (!same_shape(data.exact)) throw std::invalid_argument("data: the exact LP's sizes differ from the floating twin's");
  if (!same_shape(data.extended))
    throw std::invalid_argument("data: the long double twin's sizes differ from the floating twin's");
  std::string why;
  if (!floating_options.Validate(&why)) throw std::invalid_argument("floating_options: " + why);
  impl_->options = options;
  impl_->floating_options = floating_options;
  if (!options.Validate(&why)) impl_->invalid_why = why;
  impl_->floating.set_options(floating_options);
  impl_->floating.Load(problem);
  if (options.precision_boost) {
    impl_->boost.set_options(PrecisionBoostOptions());
    impl_->boost.Load(data.extended);
  }
  QSimplex::Options so;
  so.max_iterations = std::max(options.max_iterations, 0);
  so.report_reduced_costs = false;  // Fill reads x and y; ExactlyDualOptimal recomputes d (LP-017)
  impl_->exact.set_options(so);
  impl_->exact.Load(data.exact);
}

ExactLp::~ExactLp() = default;
ExactLp::ExactLp(ExactLp&&) noexcept = default;
ExactLp& ExactLp::operator=(ExactLp&&) noexcept = default;

Eigen::Index ExactLp::rows() const { return impl_->exact.problem().rows(); }
Eigen::Index ExactLp::cols() const { return impl_->exact.problem().cols(); }

const Simplex<double>::Summary& ExactLp::floating_summary() const { return impl_->floating_summary; }

void ExactLp::SetScaledBounds(Eigen::Index j, double lower, double upper, double origin, double scale) {
  if (j < 0 || j >= cols()) throw std::invalid_argument("j: must be in [0, " + std::to_string(cols()) + ")");
  if (!std::isfinite(origin)) throw std::invalid_argument("origin: must be finite");
  if (!std::isfinite(scale) || !(scale > 0.0)) throw std::invalid_argument("scale: must be finite and > 0");
  if (std::isnan(lower) || lower == std::numeric_limits<double>::infinity())
    throw std::invalid_argument("lower: must be finite or -inf");
  if (std::isnan(upper) || upper == -std::numeric_limits<double>::infinity())
    throw std::invalid_argument("upper: must be finite or +inf");
  if (lower > upper) throw std::invalid_argument("lower: exceeds upper");
  // (x − o)/s rounds monotonically in x, so the double twin keeps lower ≤ upper (= when fixed).
  auto exact = [&](double x) {
    return std::isinf(x) ? ToRational(x) : (Q(x) - Q(origin)) / Q(scale);
  };
  // (x − origin)/scale in the twin's own type T (double, long double).
  auto scaled = [&]<class T>(T x) { return std::isinf(x) ? x : (x - T(origin)) / T(scale); };
  impl_->exact.SetVariableBounds(j, exact(lower), exact(upper));
  impl_->floating.SetVariableBounds(j, scaled(lower), scaled(upper));
  if (impl_->options.precision_boost)
    impl_->boost.SetVariableBounds(j, scaled(static_cast<long double>(lower)), scaled(static_cast<long double>(upper)));
}

void ExactLp::SetObjective(const Eigen::VectorXd& c) {
  if (c.size() != cols()) throw std::invalid_argument("c: must have " + std::to_string(cols()) + " entries");
  RationalVector q(c.size());
  for (Eigen::Index j = 0; j < c.size(); ++j) {
    if (!std::isfinite(c[j])) throw std::invalid_argument("c: entry " + std::to_string(j) + " is not finite");
    q[j] = Q(c[j]);
  }
  impl_->floating.SetObjective(c);
  if (impl_->options.precision_boost) impl_->boost.SetObjective(c.cast<long double>());
  impl_->exact.SetObjective(q);
}

ExactLpResult ExactLp::Solve() {
  const auto start = Clock::now();
  Impl& d = *impl_;
  ExactLpResult r;
  if (!d.invalid_why.empty()) {
    r.status = LpStatus::kInvalidOptions;
    r.message = d.invalid_why;
    return r;
  }
  Simplex<double>::Summary& fs = d.floating_summary;
  // A stalled or failed warm solve is retried cold (LP-018).
  const LpStatus fstatus = SolveWithRestarts(d.floating, &fs);
  const LpProblem<Q>& qp = d.exact.problem();
  if (fstatus == LpStatus::kInfeasible) {
    RationalVector y(fs.farkas.size());
    bool finite = fs.farkas.size() == qp.rows();
    for (Eigen::Index i = 0; finite && i < y.size(); ++i) {
      finite = std::isfinite(fs.farkas[i]);
      if (finite) y[i] = Q(fs.farkas[i]);
    }
    Q gap(0);
    if (finite && FarkasGap(qp, y, &gap) && Q(0) < gap) {
      return CertifiedInfeasible(y, gap, start);
    }
  }
  // The status of the basis the exact simplex starts from (the long double's with the boost).
  LpStatus given = fstatus;
  if (fs.basis.empty()) {
    d.exact.ResetBasis();
  } else {
    const LpBasis* basis = &fs.basis;
    if (d.options.precision_boost && (fstatus == LpStatus::kOptimal || fstatus == LpStatus::kInfeasible)) {
      d.boost.SetBasis(fs.basis);
      const LpStatus bstatus = d.boost.Solve(&d.boost_summary);
      r.boost_iterations = d.boost_summary.iterations;
      if ((bstatus == LpStatus::kOptimal || bstatus == LpStatus::kInfeasible) && !d.boost_summary.basis.empty()) {
        basis = &d.boost_summary.basis;
        given = bstatus;
      }
    }
    d.exact.SetBasis(*basis);
  }
  QSimplex::Summary& es = d.exact_summary;
  d.exact.Solve(&es);
  Fill(es, qp, d.options.verify, &r);
  r.certified = given == LpStatus::kOptimal && r.status == LpStatus::kOptimal && es.iterations == 0 &&
                es.basis_repairs == 0;
  r.fallback_used = !r.certified;
  if (r.certified) {
    r.message = "certified: the floating basis is exactly optimal";
  } else {
    r.message = "fallback: the floating " + std::string(ToString(fstatus)) +
                " basis is not exactly right; exact simplex from it took " + std::to_string(es.iterations) +
                " iterations, " + r.message;
  }
  if (fstatus != LpStatus::kOptimal) d.floating.ResetBasis();
  r.time_ms = MillisecondsSince(start);
  return r;
}

bool CheckFarkasExact(const LpProblem<double>& problem, const Eigen::VectorXd& y, std::string* gap) {
  problem.CheckContract();
  const RationalVector q = ExactFarkasVector(problem, y);
  Q value(0);
  const bool finite = FarkasGap(ToExact(problem), q, &value);
  if (gap) *gap = finite ? RationalString(value) : "inf";
  return finite && Q(0) < value;
}

}  // namespace polystance
