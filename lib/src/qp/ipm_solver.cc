// Primal–dual Mehrotra predictor–corrector on the reduced KKT system (spec/qp.md QP-004, QP-007).
//
// Each finite side of a row or bound gets a slack s ≥ 0 and a multiplier z ≥ 0; the Newton
// system is reduced to [P + Σx, Aᵀ; A, −D] [dx; dy] = rhs with Σx = Σ z/s over the bounds of x,
// D_i = 1 / Σ z/s over the sides of row i (0 for an equality row). The pattern never depends on
// which sides exist, so Setup's symbolic analysis serves every Update.
#include "polystance/qp/ipm_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "kkt_ldl.h"
#include "polystance/qp/qp_residuals.h"
#include "residual_kernels.h"

namespace polystance {
namespace internal {

struct IpmWorkspace {
  int n = 0, m = 0;
  QpProblem original;        // unscaled data (P as given), for the reported residuals
  QpSparseMatrix p_upper;    // unscaled upper triangle
  double a_norm = 0.0;
  double bound_scale = 0.0;  // max finite |l|, |u|, |lb|, |ub|: the data scale of "nearly feasible"
  // Scaled data: x = Dx·x̃, rows scaled by Ey, cost by c.
  QpSparseMatrix ps, as;
  Eigen::VectorXd qs, ls, us, lbs, ubs, dx_scale, ey_scale;
  double cost_scale = 1.0;
  std::vector<char> eq, has_l, has_u, has_bl, has_bu;
  int num_sides = 0;
  KktLdl kkt;
  bool ready = false;

  // Iterate (scaled).
  Eigen::VectorXd x, y, zl, zu, sl, su, wl, wu, tl, tu;
  // Residuals and products.
  Eigen::VectorXd ax, px, aty, rd, req, rl, ru, rbl, rbu;
  // Direction.
  Eigen::VectorXd dx, dy, dzl, dzu, dsl, dsu, dwl, dwu, dtl, dtu, adx;
  Eigen::VectorXd ds_aff_l, ds_aff_u, dz_aff_l, dz_aff_u, dt_aff_l, dt_aff_u, dw_aff_l, dw_aff_u;
  Eigen::VectorXd rcl, rcu, rcbl, rcbu;
  // KKT diagonal, rhs, refinement.
  Eigen::VectorXd hx, hy, hx_true, hy_true, rhs, sol, res, corr, kv_x, kv_y;
  // Unscaled point and certificate buffers.
  Eigen::VectorXd ux, uy, uw, uax, upx, uaty, cert_y, cert_w, cert_d, cert_pd, cert_ad;

  void Allocate() {
    for (Eigen::VectorXd* v : {&x, &wl, &wu, &tl, &tu, &px, &aty, &rd, &rbl, &rbu, &dx, &dwl, &dwu, &dtl, &dtu,
                               &dt_aff_l, &dt_aff_u, &dw_aff_l, &dw_aff_u, &rcbl, &rcbu, &hx, &hx_true, &kv_x, &ux,
                               &uw, &upx, &uaty, &cert_w, &cert_d, &cert_pd})
      v->setZero(n);
    for (Eigen::VectorXd* v : {&y, &zl, &zu, &sl, &su, &ax, &req, &rl, &ru, &dy, &dzl, &dzu, &dsl, &dsu, &adx,
                               &ds_aff_l, &ds_aff_u, &dz_aff_l, &dz_aff_u, &rcl, &rcu, &hy, &hy_true, &kv_y, &uy,
                               &uax, &cert_y, &cert_ad})
      v->setZero(m);
    for (Eigen::VectorXd* v : {&rhs, &sol, &res, &corr}) v->setZero(n + m);
  }
};

namespace {

using Clock = std::chrono::steady_clock;
double Ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

bool SamePattern(const QpSparseMatrix& a, const QpSparseMatrix& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols() || a.nonZeros() != b.nonZeros()) return false;
  return std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.cols() + 1, b.outerIndexPtr()) &&
         std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), b.innerIndexPtr());
}

// Ruiz equilibration of [P Aᵀ; A 0], then a cost scaling (QP-007).
void Scale(IpmWorkspace& w, int iterations) {
  const int n = w.n, m = w.m;
  w.ps = w.p_upper;
  w.as = w.original.A;
  w.as.makeCompressed();
  w.dx_scale.setOnes(n);
  w.ey_scale.setOnes(m);
  Eigen::VectorXd cn(n), rn(m);
  for (int it = 0; it < iterations; ++it) {
    cn.setZero();
    rn.setZero();
    for (int j = 0; j < n; ++j)
      for (QpSparseMatrix::InnerIterator e(w.ps, j); e; ++e) {
        const double v = std::abs(e.value());
        cn[j] = std::max(cn[j], v);
        cn[e.row()] = std::max(cn[e.row()], v);
      }
    for (int j = 0; j < n; ++j)
      for (QpSparseMatrix::InnerIterator e(w.as, j); e; ++e) {
        const double v = std::abs(e.value());
        cn[j] = std::max(cn[j], v);
        rn[e.row()] = std::max(rn[e.row()], v);
      }
    auto factor = [](double v) { return v < 1e-8 ? 1.0 : 1.0 / std::sqrt(std::min(std::max(v, 1e-8), 1e8)); };
    for (int j = 0; j < n; ++j) cn[j] = factor(cn[j]);
    for (int i = 0; i < m; ++i) rn[i] = factor(rn[i]);
    for (int j = 0; j < n; ++j)
      for (QpSparseMatrix::InnerIterator e(w.ps, j); e; ++e) e.valueRef() *= cn[j] * cn[e.row()];
    for (int j = 0; j < n; ++j)
      for (QpSparseMatrix::InnerIterator e(w.as, j); e; ++e) e.valueRef() *= cn[j] * rn[e.row()];
    w.dx_scale.array() *= cn.array();
    w.ey_scale.array() *= rn.array();
  }
  w.qs = w.dx_scale.cwiseProduct(w.original.q);
  // Cost scaling: c = 1 / max(mean column norm of P̃, ‖q̃‖∞), clamped to [1e-6, 1e6].
  double pmean = 0.0;
  {
    Eigen::VectorXd col = Eigen::VectorXd::Zero(n);
    for (int j = 0; j < n; ++j)
      for (QpSparseMatrix::InnerIterator e(w.ps, j); e; ++e) {
        col[j] = std::max(col[j], std::abs(e.value()));
        col[e.row()] = std::max(col[e.row()], std::abs(e.value()));
      }
    pmean = n ? col.mean() : 0.0;
  }
  const double qn = n ? w.qs.lpNorm<Eigen::Infinity>() : 0.0;
  const double big = std::max(pmean, qn);
  w.cost_scale = big > 0 ? std::min(std::max(1.0 / big, 1e-6), 1e6) : 1.0;
  w.ps *= w.cost_scale;
  w.qs *= w.cost_scale;
}

void ScaleBounds(IpmWorkspace& w) {
  const QpProblem& p = w.original;
  w.bound_scale = 0.0;
  for (const Eigen::VectorXd* v : {&p.l, &p.u, &p.lb, &p.ub})
    for (long i = 0; i < v->size(); ++i)
      if (std::isfinite((*v)[i])) w.bound_scale = std::max(w.bound_scale, std::abs((*v)[i]));
  w.ls = w.ey_scale.cwiseProduct(p.l);
  w.us = w.ey_scale.cwiseProduct(p.u);
  w.lbs = p.lb.cwiseQuotient(w.dx_scale);
  w.ubs = p.ub.cwiseQuotient(w.dx_scale);
  w.eq.assign(w.m, 0);
  w.has_l.assign(w.m, 0);
  w.has_u.assign(w.m, 0);
  w.has_bl.assign(w.n, 0);
  w.has_bu.assign(w.n, 0);
  w.num_sides = 0;
  for (int i = 0; i < w.m; ++i) {
    if (p.l[i] == p.u[i]) {
      w.eq[i] = 1;
      continue;
    }
    w.has_l[i] = std::isfinite(p.l[i]);
    w.has_u[i] = std::isfinite(p.u[i]);
    w.num_sides += w.has_l[i] + w.has_u[i];
  }
  for (int j = 0; j < w.n; ++j) {
    w.has_bl[j] = std::isfinite(p.lb[j]);
    w.has_bu[j] = std::isfinite(p.ub[j]);
    w.num_sides += w.has_bl[j] + w.has_bu[j];
  }
}

class Iteration {
 public:
  Iteration(IpmWorkspace& w, const QpIpmSolver::Options& o, QpSummary& s) : w_(w), o_(o), s_(s) {}

  // r ← scaled residuals of the current iterate; returns μ.
  double Residuals() {
    IpmWorkspace& w = w_;
    MultiplyA(w.as, w.x.data(), w.ax.data());
    MultiplySymmetric(w.ps, w.x.data(), w.px.data());
    MultiplyAt(w.as, w.y.data(), w.aty.data());
    double comp = 0.0;
    for (int j = 0; j < w.n; ++j) {
      w.rd[j] = w.px[j] + w.qs[j] + w.aty[j] + (w.has_bu[j] ? w.wu[j] : 0.0) - (w.has_bl[j] ? w.wl[j] : 0.0);
      if (w.has_bl[j]) {
        w.rbl[j] = w.x[j] - w.tl[j] - w.lbs[j];
        comp += w.tl[j] * w.wl[j];
      }
      if (w.has_bu[j]) {
        w.rbu[j] = w.x[j] + w.tu[j] - w.ubs[j];
        comp += w.tu[j] * w.wu[j];
      }
    }
    for (int i = 0; i < w.m; ++i) {
      if (w.eq[i]) {
        w.req[i] = w.ax[i] - w.ls[i];
        continue;
      }
      if (w.has_l[i]) {
        w.rl[i] = w.ax[i] - w.sl[i] - w.ls[i];
        comp += w.sl[i] * w.zl[i];
      }
      if (w.has_u[i]) {
        w.ru[i] = w.ax[i] + w.su[i] - w.us[i];
        comp += w.su[i] * w.zu[i];
      }
    }
    return w.num_sides ? comp / w.num_sides : 0.0;
  }

  // KKT diagonal from the current iterate, then factorization (with the inertia check: a wrong
  // sign raises the static regularization and refactors).
  bool Factor(double reg) {
    IpmWorkspace& w = w_;
    for (int attempt = 0; attempt < 6; ++attempt) {
      for (int j = 0; j < w.n; ++j) {
        double sx = 0.0;
        if (w.has_bl[j]) sx += w.wl[j] / w.tl[j];
        if (w.has_bu[j]) sx += w.wu[j] / w.tu[j];
        w.hx_true[j] = sx;
        w.hx[j] = sx + reg;
      }
      for (int i = 0; i < w.m; ++i) {
        double d = 0.0;
        if (!w.eq[i]) {
          double sigma = 0.0;
          if (w.has_l[i]) sigma += w.zl[i] / w.sl[i];
          if (w.has_u[i]) sigma += w.zu[i] / w.su[i];
          d = 1.0 / std::max(sigma, 1e-20);
        }
        w.hy_true[i] = d;
        w.hy[i] = d + reg;
      }
      w.kkt.SetDiagonal(w.hx.data(), w.hy.data());
      int wrong = 0;
      s_.regularized_pivots += w.kkt.Factor(o_.dynamic_regularization, &wrong);
      ++s_.factorizations;
      if (wrong == 0) return true;
      reg *= 100.0;
    }
    return true;  // dynamic regularization forced the inertia; refinement corrects the rest
  }

  // K_true v for the refinement residual.
  void MultiplyTrue(const double* v, double* out) {
    IpmWorkspace& w = w_;
    const double* vx = v;
    const double* vy = v + w.n;
    MultiplySymmetric(w.ps, vx, w.kv_x.data());
    MultiplyAt(w.as, vy, w.aty.data());
    MultiplyA(w.as, vx, w.kv_y.data());
    for (int j = 0; j < w.n; ++j) out[j] = w.kv_x[j] + w.hx_true[j] * vx[j] + w.aty[j];
    for (int i = 0; i < w.m; ++i) out[w.n + i] = w.kv_y[i] - w.hy_true[i] * vy[i];
  }

  // sol ← K_true⁻¹ rhs via the regularized factor and iterative refinement.
  void SolveRefined() {
    IpmWorkspace& w = w_;
    const int N = w.n + w.m;
    w.sol = w.rhs;
    w.kkt.Solve(w.sol.data());
    const double bnorm = N ? w.rhs.lpNorm<Eigen::Infinity>() : 0.0;
    double previous = std::numeric_limits<double>::infinity();
    for (int k = 0; k < o_.max_refinement_steps; ++k) {
      MultiplyTrue(w.sol.data(), w.res.data());
      for (int i = 0; i < N; ++i) w.res[i] = w.rhs[i] - w.res[i];
      const double rn = N ? w.res.lpNorm<Eigen::Infinity>() : 0.0;
      if (rn <= o_.refinement_tolerance * (1.0 + bnorm) || rn >= previous) break;
      previous = rn;
      w.corr = w.res;
      w.kkt.Solve(w.corr.data());
      w.sol += w.corr;
    }
  }

  // Newton direction for complementarity residuals rc (s∘z − target) in rcl/rcu/rcbl/rcbu.
  void Direction() {
    IpmWorkspace& w = w_;
    for (int j = 0; j < w.n; ++j) {
      double g = 0.0;
      if (w.has_bu[j]) g += (-w.rcbu[j] + w.wu[j] * w.rbu[j]) / w.tu[j];
      if (w.has_bl[j]) g += (w.rcbl[j] + w.wl[j] * w.rbl[j]) / w.tl[j];
      w.rhs[j] = -w.rd[j] - g;
    }
    for (int i = 0; i < w.m; ++i) {
      if (w.eq[i]) {
        w.rhs[w.n + i] = -w.req[i];
        continue;
      }
      double g = 0.0;
      if (w.has_u[i]) g += (-w.rcu[i] + w.zu[i] * w.ru[i]) / w.su[i];
      if (w.has_l[i]) g += (w.rcl[i] + w.zl[i] * w.rl[i]) / w.sl[i];
      w.rhs[w.n + i] = -g * w.hy_true[i];
    }
    SolveRefined();
    for (int j = 0; j < w.n; ++j) w.dx[j] = w.sol[j];
    for (int i = 0; i < w.m; ++i) w.dy[i] = w.sol[w.n + i];
    MultiplyA(w.as, w.dx.data(), w.adx.data());
    // Recover slacks and multipliers side by side. A side whose z/s ≥ 1 (active) takes its
    // multiplier step from the solved dy (resp. from stationarity for the bounds) and its slack
    // step from complementarity; an inactive side takes its slack step from the primal
    // linearization. Dividing by small slacks is so avoided (QP-007).
    for (int i = 0; i < w.m; ++i) {
      if (w.eq[i]) continue;
      const double rl_ratio = w.has_l[i] ? w.zl[i] / w.sl[i] : 0.0;
      const double ru_ratio = w.has_u[i] ? w.zu[i] / w.su[i] : 0.0;
      const bool dual_l = w.has_l[i] && rl_ratio >= 1.0 && rl_ratio >= ru_ratio;
      const bool dual_u = w.has_u[i] && !dual_l && ru_ratio >= 1.0;
      if (w.has_l[i] && !dual_l) {
        w.dsl[i] = w.adx[i] + w.rl[i];
        w.dzl[i] = (-w.rcl[i] - w.zl[i] * w.dsl[i]) / w.sl[i];
      }
      if (w.has_u[i] && !dual_u) {
        w.dsu[i] = -w.ru[i] - w.adx[i];
        w.dzu[i] = (-w.rcu[i] - w.zu[i] * w.dsu[i]) / w.su[i];
      }
      if (dual_l) {
        w.dzl[i] = (w.has_u[i] ? w.dzu[i] : 0.0) - w.dy[i];
        w.dsl[i] = (-w.rcl[i] - w.sl[i] * w.dzl[i]) / w.zl[i];
      } else if (dual_u) {
        w.dzu[i] = w.dy[i] + (w.has_l[i] ? w.dzl[i] : 0.0);
        w.dsu[i] = (-w.rcu[i] - w.su[i] * w.dzu[i]) / w.zu[i];
      } else {
        w.dy[i] = (w.has_u[i] ? w.dzu[i] : 0.0) - (w.has_l[i] ? w.dzl[i] : 0.0);
      }
    }
    // Total bound-multiplier step from stationarity: dw = −rd − P dx − Aᵀ dy.
    MultiplySymmetric(w.ps, w.dx.data(), w.kv_x.data());
    MultiplyAt(w.as, w.dy.data(), w.aty.data());
    for (int j = 0; j < w.n; ++j) {
      if (!w.has_bl[j] && !w.has_bu[j]) continue;
      const double dwt = -w.rd[j] - w.kv_x[j] - w.aty[j];
      const double l_ratio = w.has_bl[j] ? w.wl[j] / w.tl[j] : 0.0;
      const double u_ratio = w.has_bu[j] ? w.wu[j] / w.tu[j] : 0.0;
      const bool dual_l = w.has_bl[j] && l_ratio >= 1.0 && l_ratio >= u_ratio;
      const bool dual_u = w.has_bu[j] && !dual_l && u_ratio >= 1.0;
      if (w.has_bl[j] && !dual_l) {
        w.dtl[j] = w.dx[j] + w.rbl[j];
        w.dwl[j] = (-w.rcbl[j] - w.wl[j] * w.dtl[j]) / w.tl[j];
      }
      if (w.has_bu[j] && !dual_u) {
        w.dtu[j] = -w.rbu[j] - w.dx[j];
        w.dwu[j] = (-w.rcbu[j] - w.wu[j] * w.dtu[j]) / w.tu[j];
      }
      if (dual_l) {
        w.dwl[j] = (w.has_bu[j] ? w.dwu[j] : 0.0) - dwt;
        w.dtl[j] = (-w.rcbl[j] - w.tl[j] * w.dwl[j]) / w.wl[j];
      } else if (dual_u) {
        w.dwu[j] = dwt + (w.has_bl[j] ? w.dwl[j] : 0.0);
        w.dtu[j] = (-w.rcbu[j] - w.tu[j] * w.dwu[j]) / w.wu[j];
      }
    }
  }

  static void Limit(double v, double dv, double* alpha) {
    if (dv < 0.0) *alpha = std::min(*alpha, -v / dv);
  }

  // Largest α ≤ 1 keeping every slack and multiplier nonnegative.
  double MaxStep() {
    IpmWorkspace& w = w_;
    double a = 1.0;
    for (int i = 0; i < w.m; ++i) {
      if (w.has_l[i]) { Limit(w.sl[i], w.dsl[i], &a); Limit(w.zl[i], w.dzl[i], &a); }
      if (w.has_u[i]) { Limit(w.su[i], w.dsu[i], &a); Limit(w.zu[i], w.dzu[i], &a); }
    }
    for (int j = 0; j < w.n; ++j) {
      if (w.has_bl[j]) { Limit(w.tl[j], w.dtl[j], &a); Limit(w.wl[j], w.dwl[j], &a); }
      if (w.has_bu[j]) { Limit(w.tu[j], w.dtu[j], &a); Limit(w.wu[j], w.dwu[j], &a); }
    }
    return a;
  }

  double MuAfter(double a) {
    IpmWorkspace& w = w_;
    double comp = 0.0;
    for (int i = 0; i < w.m; ++i) {
      if (w.has_l[i]) comp += (w.sl[i] + a * w.dsl[i]) * (w.zl[i] + a * w.dzl[i]);
      if (w.has_u[i]) comp += (w.su[i] + a * w.dsu[i]) * (w.zu[i] + a * w.dzu[i]);
    }
    for (int j = 0; j < w.n; ++j) {
      if (w.has_bl[j]) comp += (w.tl[j] + a * w.dtl[j]) * (w.wl[j] + a * w.dwl[j]);
      if (w.has_bu[j]) comp += (w.tu[j] + a * w.dtu[j]) * (w.wu[j] + a * w.dwu[j]);
    }
    return w.num_sides ? comp / w.num_sides : 0.0;
  }

  void Step(double a) {
    IpmWorkspace& w = w_;
    w.x += a * w.dx;
    w.y += a * w.dy;
    for (int i = 0; i < w.m; ++i) {
      if (w.has_l[i]) { w.sl[i] += a * w.dsl[i]; w.zl[i] += a * w.dzl[i]; }
      if (w.has_u[i]) { w.su[i] += a * w.dsu[i]; w.zu[i] += a * w.dzu[i]; }
    }
    for (int j = 0; j < w.n; ++j) {
      if (w.has_bl[j]) { w.tl[j] += a * w.dtl[j]; w.wl[j] += a * w.dwl[j]; }
      if (w.has_bu[j]) { w.tu[j] += a * w.dtu[j]; w.wu[j] += a * w.dwu[j]; }
    }
  }

  // Unscaled (x, y, w) of the current iterate into ux, uy, uw.
  void Unscale() {
    IpmWorkspace& w = w_;
    const double c = w.cost_scale;
    for (int j = 0; j < w.n; ++j) {
      w.ux[j] = w.dx_scale[j] * w.x[j];
      const double wj = (w.has_bu[j] ? w.wu[j] : 0.0) - (w.has_bl[j] ? w.wl[j] : 0.0);
      w.uw[j] = wj / (c * w.dx_scale[j]);
    }
    for (int i = 0; i < w.m; ++i) w.uy[i] = w.ey_scale[i] * w.y[i] / c;
  }

  // Primal Farkas candidate from scaled (vy, vw_upper − vw_lower): unscaled, wrong signs clipped.
  bool PrimalCertificate(const Eigen::VectorXd& vy, const Eigen::VectorXd* vwl, const Eigen::VectorXd* vwu) {
    IpmWorkspace& w = w_;
    const QpProblem& p = w.original;
    for (int i = 0; i < w.m; ++i) {
      double v = w.ey_scale[i] * vy[i];
      if ((v > 0 && !std::isfinite(p.u[i])) || (v < 0 && !std::isfinite(p.l[i]))) v = 0.0;
      w.cert_y[i] = v;
    }
    for (int j = 0; j < w.n; ++j) {
      double v = ((w.has_bu[j] ? (*vwu)[j] : 0.0) - (w.has_bl[j] ? (*vwl)[j] : 0.0)) / w.dx_scale[j];
      if ((v > 0 && !w.has_bu[j]) || (v < 0 && !w.has_bl[j])) v = 0.0;
      w.cert_w[j] = v;
    }
    return PrimalCertificateInto(p, w.cert_y, w.cert_w, o_.eps_primal_infeasible, w.cert_pd);
  }

  // QP-003 residuals of the unscaled point (ux, uy, uw) from the scaled products of Residuals():
  // Ax = Ẽ⁻¹Ãx̃, Px = P̃x̃/(c·D), Aᵀy = Ãᵀỹ/(c·D), q = q̃/(c·D) — the same numbers without
  // three more products per iteration. Solve re-checks the final point on the original data.
  QpResiduals UnscaledResiduals() {
    IpmWorkspace& w = w_;
    const QpProblem& p = w.original;
    const double c = w.cost_scale;
    QpResiduals r;
    double ax_norm = 0.0;
    for (int i = 0; i < w.m; ++i) {
      const double axi = w.ax[i] / w.ey_scale[i];
      ax_norm = std::max(ax_norm, std::abs(axi));
      r.primal = std::max(r.primal, std::abs(axi - std::min(std::max(axi, p.l[i]), p.u[i])));
    }
    double x_norm = 0.0, px_norm = 0.0, q_norm = 0.0, aty_norm = 0.0, w_norm = 0.0, xpx = 0.0, qx = 0.0;
    for (int j = 0; j < w.n; ++j) {
      const double xj = w.ux[j];
      x_norm = std::max(x_norm, std::abs(xj));
      r.primal = std::max(r.primal, std::abs(xj - std::min(std::max(xj, p.lb[j]), p.ub[j])));
      const double f = 1.0 / (c * w.dx_scale[j]);
      const double pxj = w.px[j] * f, atyj = w.aty[j] * f;
      px_norm = std::max(px_norm, std::abs(pxj));
      q_norm = std::max(q_norm, std::abs(p.q[j]));
      aty_norm = std::max(aty_norm, std::abs(atyj));
      w_norm = std::max(w_norm, std::abs(w.uw[j]));
      r.dual = std::max(r.dual, std::abs(pxj + p.q[j] + atyj + w.uw[j]));
      xpx += xj * pxj;
      qx += p.q[j] * xj;
    }
    r.primal_scale = std::max(ax_norm, x_norm);
    r.dual_scale = std::max({px_norm, q_norm, aty_norm, w_norm});
    const double sy = SupportFunction(p.l, p.u, w.uy);
    const double sw = SupportFunction(p.lb, p.ub, w.uw);
    r.sign_consistent = std::isfinite(sy) && std::isfinite(sw);
    r.gap = r.sign_consistent ? std::abs(xpx + qx + sy + sw) : INFINITY;
    r.gap_scale = r.sign_consistent ? std::max({std::abs(xpx), std::abs(qx), std::abs(sy), std::abs(sw)}) : 0.0;
    r.objective = 0.5 * xpx + qx + p.r;
    return r;
  }

  // Cheap necessary condition for a dual ray from the scaled product P̃ṽ (already computed):
  // ‖P d‖∞ ≤ ε|qᵀd| with d = D ṽ, checked before the full test.
  bool DualRayPossible(const Eigen::VectorXd& v, const Eigen::VectorXd& pv) {
    IpmWorkspace& w = w_;
    double qd = 0.0, pd = 0.0;
    for (int j = 0; j < w.n; ++j) {
      qd += w.original.q[j] * w.dx_scale[j] * v[j];
      pd = std::max(pd, std::abs(pv[j] / (w.cost_scale * w.dx_scale[j])));
    }
    return qd < 0.0 && pd <= o_.eps_dual_infeasible * -qd * 1.0000001;
  }

  bool DualCertificate(const Eigen::VectorXd& v) {
    IpmWorkspace& w = w_;
    for (int j = 0; j < w.n; ++j) w.cert_d[j] = w.dx_scale[j] * v[j];
    return DualCertificateInto(w.original, w.p_upper, w.a_norm, w.cert_d, o_.eps_dual_infeasible, w.cert_pd,
                               w.cert_ad);
  }

  void StartingPoint(const QpSolution* warm) {
    IpmWorkspace& w = w_;
    if (warm != nullptr) {
      for (int j = 0; j < w.n; ++j) w.x[j] = warm->x[j] / w.dx_scale[j];
      for (int i = 0; i < w.m; ++i) w.y[i] = warm->y[i] * w.cost_scale / w.ey_scale[i];
    } else {
      // x from min ½x̃ᵀ(P̃+I_b)x̃ + q̃ᵀx̃ + ½‖Ãx̃ − b‖² with b the point of [l,u] nearest 0.
      for (int j = 0; j < w.n; ++j) {
        double sx = (w.has_bl[j] || w.has_bu[j]) ? 1.0 : 0.0;
        w.hx_true[j] = sx;
        w.hx[j] = sx + o_.static_regularization;
        const double target = std::min(std::max(0.0, w.lbs[j]), w.ubs[j]);
        w.rhs[j] = -w.qs[j] + sx * target;
      }
      for (int i = 0; i < w.m; ++i) {
        w.hy_true[i] = w.eq[i] ? 0.0 : 1.0;
        w.hy[i] = w.hy_true[i] + o_.static_regularization;
        w.rhs[w.n + i] = std::isfinite(w.ls[i]) || std::isfinite(w.us[i]) ? std::min(std::max(0.0, w.ls[i]), w.us[i]) : 0.0;
      }
      w.kkt.SetDiagonal(w.hx.data(), w.hy.data());
      int wrong = 0;
      w.kkt.Factor(o_.dynamic_regularization, &wrong);
      ++s_.factorizations;
      SolveRefined();
      for (int j = 0; j < w.n; ++j) w.x[j] = w.sol[j];
      w.y.setZero();
    }
    MultiplyA(w.as, w.x.data(), w.ax.data());
    for (int i = 0; i < w.m; ++i) {
      if (w.eq[i]) continue;
      const double yi = warm ? w.y[i] : 0.0;
      if (w.has_l[i]) {
        w.sl[i] = std::max(w.ax[i] - w.ls[i], 1.0);
        w.zl[i] = std::max(-yi, 1.0);
      }
      if (w.has_u[i]) {
        w.su[i] = std::max(w.us[i] - w.ax[i], 1.0);
        w.zu[i] = std::max(yi, 1.0);
      }
      w.y[i] = (w.has_u[i] ? w.zu[i] : 0.0) - (w.has_l[i] ? w.zl[i] : 0.0);
    }
    for (int j = 0; j < w.n; ++j) {
      if (w.has_bl[j]) {
        w.tl[j] = std::max(w.x[j] - w.lbs[j], 1.0);
        w.wl[j] = 1.0;
      }
      if (w.has_bu[j]) {
        w.tu[j] = std::max(w.ubs[j] - w.x[j], 1.0);
        w.wu[j] = 1.0;
      }
    }
  }

 private:
  IpmWorkspace& w_;
  const QpIpmSolver::Options& o_;
  QpSummary& s_;
};

}  // namespace
}  // namespace internal

bool QpIpmSolver::Options::Validate(std::string* why) const {
  auto fail = [why](const char* reason) {
    if (why) *why = reason;
    return false;
  };
  if (!(eps_abs >= 0) || !(eps_rel >= 0) || !(eps_abs + eps_rel > 0)) return fail("eps_abs, eps_rel: must be >= 0, not both 0");
  if (!(eps_inaccurate > 0)) return fail("eps_inaccurate: must be > 0");
  if (!(eps_primal_infeasible > 0) || !(eps_dual_infeasible > 0)) return fail("eps_*_infeasible: must be > 0");
  if (max_iterations < 1) return fail("max_iterations: must be >= 1");
  if (ruiz_iterations < 0) return fail("ruiz_iterations: must be >= 0");
  if (!(static_regularization > 0) || !(dynamic_regularization > 0)) return fail("regularization: must be > 0");
  if (max_refinement_steps < 0) return fail("max_refinement_steps: must be >= 0");
  if (!(refinement_tolerance > 0)) return fail("refinement_tolerance: must be > 0");
  if (!(step_fraction > 0 && step_fraction < 1)) return fail("step_fraction: must be in (0, 1)");
  return true;
}

QpIpmSolver::QpIpmSolver() : QpIpmSolver(Options{}) {}
QpIpmSolver::QpIpmSolver(Options options) : options_(options) { summary_.backend = "ipm"; }
QpIpmSolver::~QpIpmSolver() = default;

void QpIpmSolver::Setup(const QpProblem& problem) {
  const auto start = internal::Clock::now();
  ValidateQpProblem(problem);
  work_ = std::make_unique<internal::IpmWorkspace>();
  internal::IpmWorkspace& w = *work_;
  w.n = problem.num_variables();
  w.m = problem.num_constraints();
  w.original = problem;
  w.original.A.makeCompressed();
  w.p_upper = UpperTriangleOfP(problem);
  w.a_norm = internal::MaxAbs(w.original.A);
  internal::Scale(w, options_.ruiz_iterations);
  internal::ScaleBounds(w);
  w.kkt.Analyze(w.ps, w.as);
  w.kkt.SetMatrices(w.ps, w.as);
  w.Allocate();
  w.ready = true;
  summary_ = QpSummary{};
  summary_.backend = "ipm";
  summary_.message = "Solve was not called.";
  summary_.kkt_size = w.kkt.size();
  summary_.kkt_nonzeros = w.kkt.matrix_nonzeros();
  summary_.factor_nonzeros = w.kkt.factor_nonzeros();
  summary_.setup_time_ms = internal::Ms(internal::Clock::now() - start);
}

void QpIpmSolver::Update(const QpProblem& problem) {
  if (!work_) throw std::invalid_argument("problem: Update called before Setup");
  const auto start = internal::Clock::now();
  ValidateQpProblem(problem);
  internal::IpmWorkspace& w = *work_;
  if (problem.num_variables() != w.n || problem.num_constraints() != w.m)
    throw std::invalid_argument("problem: sizes differ from Setup");
  QpSparseMatrix pu = UpperTriangleOfP(problem);
  QpSparseMatrix a = problem.A;
  a.makeCompressed();
  if (!internal::SamePattern(pu, w.p_upper)) throw std::invalid_argument("problem.P: pattern differs from Setup");
  if (!internal::SamePattern(a, w.original.A)) throw std::invalid_argument("problem.A: pattern differs from Setup");
  // Same pattern, so the ordering, symbolic factorization and index maps of Setup stay valid;
  // the equilibration is recomputed for the new values (it changes values only, not the pattern).
  w.original = problem;
  w.original.A = a;
  w.p_upper = pu;
  w.a_norm = internal::MaxAbs(a);
  internal::Scale(w, options_.ruiz_iterations);
  internal::ScaleBounds(w);
  w.kkt.SetMatrices(w.ps, w.as);
  summary_.setup_time_ms = internal::Ms(internal::Clock::now() - start);
}

const QpSummary& QpIpmSolver::Solve(const QpSolution* warm_start) {
  const double setup_ms = summary_.setup_time_ms;
  summary_ = QpSummary{};
  summary_.backend = "ipm";
  summary_.setup_time_ms = setup_ms;
  std::string why;
  if (!options_.Validate(&why)) {
    summary_.status = QpStatus::kInvalidOptions;
    summary_.message = why;
    return summary_;
  }
  if (!work_) throw std::invalid_argument("problem: Solve called before Setup");
  internal::IpmWorkspace& w = *work_;
  summary_.kkt_size = w.kkt.size();
  summary_.kkt_nonzeros = w.kkt.matrix_nonzeros();
  summary_.factor_nonzeros = w.kkt.factor_nonzeros();
  const std::string crossed = CrossedBounds(w.original);
  if (!crossed.empty()) {
    summary_.status = QpStatus::kInvalidProblem;
    summary_.message = "crossed bounds: " + crossed;
    return summary_;
  }
  if (warm_start != nullptr &&
      (warm_start->x.size() != w.n || warm_start->y.size() != w.m || !warm_start->x.allFinite() ||
       !warm_start->y.allFinite()))
    throw std::invalid_argument("warm_start: x must have n and y m finite entries");
  const auto start = internal::Clock::now();
  internal::Iteration it(w, options_, summary_);
  const QpIpmSolver::Options& o = options_;
  it.StartingPoint(warm_start);

  QpStatus status = QpStatus::kMaxIterations;
  std::string message = "iteration limit reached";
  QpResiduals best;
  bool have_best = false;
  int iteration = 0;
  for (;; ++iteration) {
    const double mu = it.Residuals();
    it.Unscale();
    const QpResiduals r = it.UnscaledResiduals();
    if (o.verbose)
      std::fprintf(stderr, "ipm %3d  obj %+.10e  pri %.2e  dua %.2e  gap %.2e  mu %.2e\n", iteration, r.objective,
                   r.primal, r.dual, r.gap, mu);
    if (r.Within(o.eps_abs, o.eps_rel)) {
      status = QpStatus::kSolved;
      message.clear();
      break;
    }
    if (iteration > 0 && it.PrimalCertificate(w.y, &w.wl, &w.wu)) {
      status = QpStatus::kPrimalInfeasible;
      message = "Farkas certificate from the multipliers";
      break;
    }
    // Unboundedness presumes a feasible point: rays are only tested from a nearly primal-feasible
    // iterate, so a problem that is primal and dual infeasible reports primal_infeasible.
    const bool nearly_feasible = r.primal <= o.eps_inaccurate * (1.0 + w.bound_scale);
    if (iteration > 0 && nearly_feasible && it.DualRayPossible(w.x, w.px) && it.DualCertificate(w.x)) {
      status = QpStatus::kDualInfeasible;
      message = "unbounded ray from the iterate";
      break;
    }
    if (iteration >= o.max_iterations) break;
    // Predictor.
    it.Factor(o.static_regularization);
    for (int i = 0; i < w.m; ++i) {
      w.rcl[i] = w.has_l[i] ? w.sl[i] * w.zl[i] : 0.0;
      w.rcu[i] = w.has_u[i] ? w.su[i] * w.zu[i] : 0.0;
    }
    for (int j = 0; j < w.n; ++j) {
      w.rcbl[j] = w.has_bl[j] ? w.tl[j] * w.wl[j] : 0.0;
      w.rcbu[j] = w.has_bu[j] ? w.tu[j] * w.wu[j] : 0.0;
    }
    it.Direction();
    if (!w.dx.allFinite() || !w.dy.allFinite()) {
      status = QpStatus::kNumericalFailure;
      message = "non-finite Newton direction";
      break;
    }
    const double a_aff = it.MaxStep();
    const double mu_aff = it.MuAfter(a_aff);
    const double sigma = mu > 0 ? std::pow(std::min(1.0, std::max(0.0, mu_aff / mu)), 3) : 0.0;
    w.ds_aff_l = w.dsl; w.ds_aff_u = w.dsu; w.dz_aff_l = w.dzl; w.dz_aff_u = w.dzu;
    w.dt_aff_l = w.dtl; w.dt_aff_u = w.dtu; w.dw_aff_l = w.dwl; w.dw_aff_u = w.dwu;
    // Corrector: s∘z + Δs_aff∘Δz_aff − σμ.
    for (int i = 0; i < w.m; ++i) {
      if (w.has_l[i]) w.rcl[i] = w.sl[i] * w.zl[i] + w.ds_aff_l[i] * w.dz_aff_l[i] - sigma * mu;
      if (w.has_u[i]) w.rcu[i] = w.su[i] * w.zu[i] + w.ds_aff_u[i] * w.dz_aff_u[i] - sigma * mu;
    }
    for (int j = 0; j < w.n; ++j) {
      if (w.has_bl[j]) w.rcbl[j] = w.tl[j] * w.wl[j] + w.dt_aff_l[j] * w.dw_aff_l[j] - sigma * mu;
      if (w.has_bu[j]) w.rcbu[j] = w.tu[j] * w.wu[j] + w.dt_aff_u[j] * w.dw_aff_u[j] - sigma * mu;
    }
    it.Direction();
    if (!w.dx.allFinite() || !w.dy.allFinite()) {
      status = QpStatus::kNumericalFailure;
      message = "non-finite Newton direction";
      break;
    }
    // Infeasibility from the direction: a growing dual ray or an unbounded primal ray.
    if (it.PrimalCertificate(w.dy, &w.dwl, &w.dwu)) {
      status = QpStatus::kPrimalInfeasible;
      message = "Farkas certificate from the Newton direction";
      break;
    }
    if (nearly_feasible && it.DualRayPossible(w.dx, w.kv_x) && it.DualCertificate(w.dx)) {
      status = QpStatus::kDualInfeasible;
      message = "unbounded ray from the Newton direction";
      break;
    }
    const double alpha = std::min(1.0, o.step_fraction * it.MaxStep());
    if (!(alpha > 1e-14)) {
      status = QpStatus::kNumericalFailure;
      message = "step length vanished";
      break;
    }
    it.Step(alpha);
  }
  summary_.iterations = iteration;
  summary_.solve_time_ms = internal::Ms(internal::Clock::now() - start);
  (void)best;
  (void)have_best;

  // Report from the unscaled data; certificates are re-checked with the public functions.
  it.Unscale();
  solution_.x = w.ux;
  solution_.y = w.uy;
  solution_.w = w.uw;
  solution_.certificate_y.resize(0);
  solution_.certificate_w.resize(0);
  solution_.certificate_x.resize(0);
  const QpResiduals r = ComputeQpResiduals(w.original, w.p_upper, solution_.x, solution_.y, solution_.w);
  summary_.objective = r.objective;
  summary_.primal_residual = r.primal;
  summary_.dual_residual = r.dual;
  summary_.duality_gap = r.gap;
  if (status == QpStatus::kPrimalInfeasible) {
    solution_.certificate_y = w.cert_y;
    solution_.certificate_w = w.cert_w;
    if (!CheckPrimalInfeasibilityCertificate(w.original, w.cert_y, w.cert_w, o.eps_primal_infeasible)) {
      status = QpStatus::kNumericalFailure;
      message = "primal infeasibility certificate failed its re-check";
    }
  } else if (status == QpStatus::kDualInfeasible) {
    solution_.certificate_x = w.cert_d;
    if (!CheckDualInfeasibilityCertificate(w.original, w.p_upper, w.cert_d, o.eps_dual_infeasible)) {
      status = QpStatus::kNumericalFailure;
      message = "dual infeasibility certificate failed its re-check";
    }
  } else if (status == QpStatus::kSolved) {
    if (!r.Within(o.eps_abs, o.eps_rel)) {
      status = QpStatus::kSolvedInaccurate;
      message = "tolerance lost in the final recomputation";
    }
  }
  if (status == QpStatus::kMaxIterations || status == QpStatus::kNumericalFailure) {
    if (r.Within(o.eps_inaccurate, o.eps_inaccurate)) {
      message = ToString(status) + "; point within the relaxed tolerance";
      status = QpStatus::kSolvedInaccurate;
    }
  }
  summary_.status = status;
  summary_.message = message;
  return summary_;
}

}  // namespace polystance
