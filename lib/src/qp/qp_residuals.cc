#include "polystance/qp/qp_residuals.h"

#include <algorithm>
#include <cmath>

#include "residual_kernels.h"

namespace polystance {
namespace internal {
namespace {

double Clamp(double v, double lo, double hi) { return std::min(std::max(v, lo), hi); }

// σ of one component; sets *ok = false when it pushes on an infinite bound.
double SupportTerm(double lo, double hi, double y, bool* ok) {
  if (y > 0) {
    if (!std::isfinite(hi)) { *ok = false; return 0.0; }
    return hi * y;
  }
  if (y < 0) {
    if (!std::isfinite(lo)) { *ok = false; return 0.0; }
    return lo * y;
  }
  return 0.0;
}

double Support(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, const Eigen::VectorXd& y, bool* ok) {
  double s = 0.0;
  for (long i = 0; i < y.size(); ++i) s += SupportTerm(lower[i], upper[i], y[i], ok);
  return s;
}

double InfNorm(const Eigen::VectorXd& v) { return v.size() ? v.lpNorm<Eigen::Infinity>() : 0.0; }

}  // namespace

void MultiplyA(const QpSparseMatrix& a, const double* x, double* y) {
  std::fill(y, y + a.rows(), 0.0);
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const double* v = a.valuePtr();
  for (int j = 0; j < a.cols(); ++j) {
    const double xj = x[j];
    for (int k = outer[j]; k < outer[j + 1]; ++k) y[inner[k]] += v[k] * xj;
  }
}

void MultiplyAt(const QpSparseMatrix& a, const double* x, double* y) {
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const double* v = a.valuePtr();
  for (int j = 0; j < a.cols(); ++j) {
    double s = 0.0;
    for (int k = outer[j]; k < outer[j + 1]; ++k) s += v[k] * x[inner[k]];
    y[j] = s;
  }
}

void MultiplySymmetric(const QpSparseMatrix& pu, const double* x, double* y) {
  std::fill(y, y + pu.cols(), 0.0);
  const int* outer = pu.outerIndexPtr();
  const int* inner = pu.innerIndexPtr();
  const double* v = pu.valuePtr();
  for (int j = 0; j < pu.cols(); ++j)
    for (int k = outer[j]; k < outer[j + 1]; ++k) {
      const int i = inner[k];
      y[i] += v[k] * x[j];
      if (i != j) y[j] += v[k] * x[i];
    }
}

double MaxAbs(const QpSparseMatrix& a) {
  double r = 0.0;
  for (long k = 0; k < a.nonZeros(); ++k) r = std::max(r, std::abs(a.valuePtr()[k]));
  return r;
}

QpResiduals ResidualsInto(const QpProblem& p, const QpSparseMatrix& pu, const Eigen::VectorXd& x,
                          const Eigen::VectorXd& y, const Eigen::VectorXd& w, Eigen::VectorXd& ax,
                          Eigen::VectorXd& px, Eigen::VectorXd& aty) {
  QpResiduals r;
  MultiplyA(p.A, x.data(), ax.data());
  MultiplySymmetric(pu, x.data(), px.data());
  MultiplyAt(p.A, y.data(), aty.data());
  for (long i = 0; i < ax.size(); ++i) r.primal = std::max(r.primal, std::abs(ax[i] - Clamp(ax[i], p.l[i], p.u[i])));
  for (long j = 0; j < x.size(); ++j) r.primal = std::max(r.primal, std::abs(x[j] - Clamp(x[j], p.lb[j], p.ub[j])));
  r.primal_scale = std::max(InfNorm(ax), InfNorm(x));
  double dual = 0.0;
  for (long j = 0; j < x.size(); ++j) dual = std::max(dual, std::abs(px[j] + p.q[j] + aty[j] + w[j]));
  r.dual = dual;
  r.dual_scale = std::max({InfNorm(px), InfNorm(p.q), InfNorm(aty), InfNorm(w)});
  bool ok = true;
  const double sy = Support(p.l, p.u, y, &ok);
  const double sw = Support(p.lb, p.ub, w, &ok);
  r.sign_consistent = ok;
  const double xpx = x.dot(px), qx = p.q.dot(x);
  r.gap = std::abs(xpx + qx + sy + sw);
  r.gap_scale = std::max({std::abs(xpx), std::abs(qx), std::abs(sy), std::abs(sw)});
  r.objective = 0.5 * xpx + qx + p.r;
  return r;
}

bool PrimalCertificateInto(const QpProblem& p, const Eigen::VectorXd& y, const Eigen::VectorXd& w, double tolerance,
                           Eigen::VectorXd& aty) {
  if (y.size() != p.A.rows() || w.size() != p.q.size()) return false;
  if (!y.allFinite() || !w.allFinite()) return false;
  bool ok = true;
  const double sigma = Support(p.l, p.u, y, &ok) + Support(p.lb, p.ub, w, &ok);
  const double scale = std::max(InfNorm(y), InfNorm(w));
  // Normalized to ‖(y, w)‖∞ = 1: σ < −tolerance, so that round-off in σ is no certificate.
  if (!ok || !(scale > 0.0) || !(sigma < -tolerance * scale)) return false;
  MultiplyAt(p.A, y.data(), aty.data());
  double residual = 0.0;
  for (long j = 0; j < w.size(); ++j) residual = std::max(residual, std::abs(aty[j] + w[j]));
  return residual <= tolerance * (-sigma);
}

bool DualCertificateInto(const QpProblem& p, const QpSparseMatrix& pu, double a_norm, const Eigen::VectorXd& d,
                         double tolerance, Eigen::VectorXd& pd, Eigen::VectorXd& ad) {
  if (d.size() != p.q.size() || !d.allFinite()) return false;
  const double dn = InfNorm(d);
  if (!(dn > 0.0)) return false;
  const double qd = p.q.dot(d) / dn;
  if (!(qd < -tolerance * std::max(1.0, InfNorm(p.q)))) return false;
  MultiplySymmetric(pu, d.data(), pd.data());
  if (InfNorm(pd) / dn > tolerance * std::abs(qd)) return false;
  MultiplyA(p.A, d.data(), ad.data());
  const double cone_tol = tolerance * std::max(1.0, a_norm);
  for (long i = 0; i < ad.size(); ++i) {
    if (std::isfinite(p.u[i]) && ad[i] / dn > cone_tol) return false;
    if (std::isfinite(p.l[i]) && ad[i] / dn < -cone_tol) return false;
  }
  for (long j = 0; j < d.size(); ++j) {
    if (std::isfinite(p.ub[j]) && d[j] / dn > tolerance) return false;
    if (std::isfinite(p.lb[j]) && d[j] / dn < -tolerance) return false;
  }
  return true;
}

}  // namespace internal

double SupportFunction(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, const Eigen::VectorXd& y) {
  bool ok = true;
  const double s = internal::Support(lower, upper, y, &ok);
  return ok ? s : INFINITY;
}

bool QpResiduals::Within(double eps_abs, double eps_rel) const {
  return sign_consistent && primal <= eps_abs + eps_rel * primal_scale && dual <= eps_abs + eps_rel * dual_scale &&
         gap <= eps_abs + eps_rel * gap_scale;
}

QpResiduals ComputeQpResiduals(const QpProblem& p, const QpSparseMatrix& pu, const Eigen::VectorXd& x,
                               const Eigen::VectorXd& y, const Eigen::VectorXd& w) {
  Eigen::VectorXd ax(p.A.rows()), px(x.size()), aty(x.size());
  return internal::ResidualsInto(p, pu, x, y, w, ax, px, aty);
}

bool CheckPrimalInfeasibilityCertificate(const QpProblem& p, const Eigen::VectorXd& y, const Eigen::VectorXd& w,
                                         double tolerance) {
  Eigen::VectorXd aty(p.q.size());
  return internal::PrimalCertificateInto(p, y, w, tolerance, aty);
}

bool CheckDualInfeasibilityCertificate(const QpProblem& p, const QpSparseMatrix& pu, const Eigen::VectorXd& d,
                                       double tolerance) {
  Eigen::VectorXd pd(p.q.size()), ad(p.A.rows());
  return internal::DualCertificateInto(p, pu, internal::MaxAbs(p.A), d, tolerance, pd, ad);
}

}  // namespace polystance
