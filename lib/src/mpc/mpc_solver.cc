#include "polystance/mpc/mpc_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "polystance/mpc/com_model.h"
#include "polystance/qp/active_set_solver.h"
#include "polystance/qp/ipm_solver.h"
#include "polystance/qp/qp_problem.h"

namespace polystance::mpc {
namespace internal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Vertex supports are computed in floating point: widen relaxed bounds by this much [m, m/s²] so
// that rounding never makes a relaxation tighter than the union it stands for.
constexpr double kRelaxationMargin = 1e-9;

enum class QpOutcome { kFeasible, kInfeasible, kFailed };

}  // namespace

/// Per-stance rows, unit-normalized, and the relaxed bounds of stance ranges [s, s + d].
struct StageTables {
  int m_p = 0;  // largest m_P over the plan
  int m_g = 0;  // largest m_G + m_E over the plan (G block: inequalities, then equalities)
  std::vector<RowMatrix3> p_rows, g_rows;
  std::vector<Eigen::VectorXd> p_hi, g_lo, g_hi;
  // relaxed_*[s][d]: bounds of stance s's rows valid on every stance of s..s+d.
  std::vector<std::vector<Eigen::VectorXd>> p_hi_relaxed, g_lo_relaxed, g_hi_relaxed;
};

/// One formulation's QP, its index maps and its solver.
struct FormulationQp {
  QpProblem problem;
  QpIpmSolver solver;
  QpActiveSetSolver active_set;
  bool set_up = false;
  int stage_base = 0;  // first stage row
  // value_index[row_offset + c]: position in A.valuePtr() of the c-th coefficient of a stage row.
  std::vector<int> value_index;
  std::vector<int> row_first;  // per stage row: offset into value_index
  FormulationQp(const QpIpmSolver::Options& o, const QpActiveSetSolver::Options& a) : solver(o), active_set(a) {}
};

/// The reduced condensed QP of constraint generation (MPC-019): `capacity` rows with a full dense
/// pattern on U; rows past `count` are unbounded (skipped by the active-set solver).
struct LazyQp {
  QpProblem problem;
  QpActiveSetSolver solver;
  int capacity = 0;
  int count = 0;
  std::vector<int> row_step, row_index;  // (k, r) of each working row
  std::vector<char> in_set;              // (k − 1)·(m_P + m_G) + r
  Eigen::VectorXd states;                // Φx0 + ΨU (9K)
  explicit LazyQp(const QpActiveSetSolver::Options& o) : solver(o) {}
};

struct MpcWorkspace {
  int horizon = 0;
  double dt = 0.0;
  Mat9 a;
  Mat93 b;
  CondensedModel condensed;
  StageTables tables;
  std::unique_ptr<FormulationQp> sparse, condensed_qp;
  std::unique_ptr<LazyQp> lazy;
  int setups = 0;
  // Cycle data.
  Vec9 x0;
  Vec3 target;
  Eigen::VectorXd free_response;  // Φ x0 (9K)
  // Stance range per step k = 0..K (only 1..K used).
  std::vector<int> lo, hi;
  // Best candidate's primal point and stance per step.
  Eigen::VectorXd best_x;
  std::vector<int> best_stance;
  Eigen::VectorXd jerks;  // 3K scratch for trajectories
  Eigen::VectorXd states;  // 9K scratch: states of a relaxation's solution
};

namespace {

QpIpmSolver::Options IpmOptions(const MpcOptions& o) {
  QpIpmSolver::Options q;
  q.eps_abs = o.qp_tolerance;
  q.eps_rel = o.qp_tolerance;
  return q;
}

QpActiveSetSolver::Options ActiveSetOptions(const MpcOptions& o) {
  QpActiveSetSolver::Options q;
  q.eps_abs = o.qp_tolerance;
  return q;
}

// Max of h·v over the vertex list, or +inf when the list is empty (unknown support).
double Support(const Eigen::Matrix<double, 1, 3>& h, const std::vector<Vec3>& vertices) {
  if (vertices.empty()) return kInf;
  double best = -kInf;
  for (const Vec3& v : vertices) best = std::max(best, h.dot(v));
  return best;
}

StageTables BuildTables(const std::vector<StanceConstraints>& stances, int lookahead) {
  StageTables t;
  const int s_count = static_cast<int>(stances.size());
  std::vector<std::vector<Vec3>> p_vertices(s_count), g_vertices(s_count);
  for (int s = 0; s < s_count; ++s) {
    const StanceConstraints& st = stances[s];
    RowMatrix3 p = st.h_p;
    Eigen::VectorXd pb = st.b_p;
    for (int i = 0; i < p.rows(); ++i) {
      const double n = p.row(i).norm();
      p.row(i) /= n;
      pb[i] /= n;
    }
    const int mg = static_cast<int>(st.h_g.rows()), me = static_cast<int>(st.a_eq_g.rows());
    RowMatrix3 g(mg + me, 3);
    Eigen::VectorXd glo(mg + me), ghi(mg + me);
    for (int i = 0; i < mg; ++i) {
      const double n = st.h_g.row(i).norm();
      g.row(i) = st.h_g.row(i) / n;
      glo[i] = -kInf;
      ghi[i] = st.b_g[i] / n;
    }
    for (int i = 0; i < me; ++i) {
      const double n = st.a_eq_g.row(i).norm();
      g.row(mg + i) = st.a_eq_g.row(i) / n;
      glo[mg + i] = ghi[mg + i] = st.b_eq_g[i] / n;
    }
    t.m_p = std::max(t.m_p, static_cast<int>(p.rows()));
    t.m_g = std::max(t.m_g, mg + me);
    t.p_rows.push_back(p);
    t.p_hi.push_back(pb);
    t.g_rows.push_back(g);
    t.g_lo.push_back(glo);
    t.g_hi.push_back(ghi);
    p_vertices[s] = st.p_vertices.empty() ? PolyhedronVertices(st.h_p, st.b_p) : st.p_vertices;
    g_vertices[s] = st.g_vertices;
  }
  auto same_g = [&](int s, int u) {
    return t.g_rows[s].rows() == t.g_rows[u].rows() && t.g_rows[s] == t.g_rows[u] && t.g_lo[s] == t.g_lo[u] &&
           t.g_hi[s] == t.g_hi[u];
  };
  t.p_hi_relaxed.resize(s_count);
  t.g_lo_relaxed.resize(s_count);
  t.g_hi_relaxed.resize(s_count);
  for (int s = 0; s < s_count; ++s) {
    for (int d = 0; d <= lookahead && s + d < s_count; ++d) {
      Eigen::VectorXd phi = t.p_hi[s], glo = t.g_lo[s], ghi = t.g_hi[s];
      for (int u = s + 1; u <= s + d; ++u) {
        for (int i = 0; i < phi.size(); ++i) {
          phi[i] = std::max(phi[i], Support(t.p_rows[s].row(i), p_vertices[u]) + kRelaxationMargin);
        }
        if (same_g(s, u)) continue;
        for (int i = 0; i < glo.size(); ++i) {
          ghi[i] = std::max(ghi[i], Support(t.g_rows[s].row(i), g_vertices[u]) + kRelaxationMargin);
          if (std::isfinite(glo[i])) {
            glo[i] = std::min(glo[i], -Support(-t.g_rows[s].row(i), g_vertices[u]) - kRelaxationMargin);
          }
        }
      }
      t.p_hi_relaxed[s].push_back(phi);
      t.g_lo_relaxed[s].push_back(glo);
      t.g_hi_relaxed[s].push_back(ghi);
    }
  }
  return t;
}

// Builds the stage-row index map of a compressed matrix: for each stage row, the value positions
// of its coefficients in the listed columns.
void MapStageRows(FormulationQp* f, const std::vector<std::vector<int>>& columns_of_row) {
  const QpSparseMatrix& a = f->problem.A;
  // position[(row, col)] by scanning columns once.
  f->row_first.assign(columns_of_row.size() + 1, 0);
  for (std::size_t r = 0; r < columns_of_row.size(); ++r) {
    f->row_first[r + 1] = f->row_first[r] + static_cast<int>(columns_of_row[r].size());
  }
  f->value_index.assign(f->row_first.back(), -1);
  const int m_stage = static_cast<int>(columns_of_row.size());
  for (int col = 0; col < a.outerSize(); ++col) {
    for (int p = a.outerIndexPtr()[col]; p < a.outerIndexPtr()[col + 1]; ++p) {
      const int row = a.innerIndexPtr()[p] - f->stage_base;
      if (row < 0 || row >= m_stage) continue;
      const std::vector<int>& cols = columns_of_row[row];
      for (std::size_t c = 0; c < cols.size(); ++c) {
        if (cols[c] == col) f->value_index[f->row_first[row] + c] = p;
      }
    }
  }
}

}  // namespace

// Both formulations end alike: A from its triplets, zero q and row bounds (values are written per
// candidate), free variables, and the map from stage rows to their columns.
void FinishPattern(int m, int n, const std::vector<Eigen::Triplet<double, int>>& trip,
                   const std::vector<std::vector<int>>& columns_of_row, FormulationQp* f) {
  QpProblem& p = f->problem;
  p.A.resize(m, n);
  p.A.setFromTriplets(trip.begin(), trip.end());
  p.A.makeCompressed();
  p.q = Eigen::VectorXd::Zero(n);
  p.l = Eigen::VectorXd::Zero(m);
  p.u = Eigen::VectorXd::Zero(m);
  p.lb = Eigen::VectorXd::Constant(n, -kInf);
  p.ub = Eigen::VectorXd::Constant(n, kInf);
  MapStageRows(f, columns_of_row);
}

/// Builds the sparse formulation (MPC-009): z = (u_0, x_1, u_1, x_2, …, u_{K−1}, x_K), u_k at
/// 12k, x_{k+1} at 12k + 3; rows: 9K dynamics equalities, then per step k = 1..K m_P rows on c_k
/// and m_G rows on c̈_k.
std::unique_ptr<FormulationQp> BuildSparse(const MpcWorkspace& w, const MpcOptions& o) {
  auto f = std::make_unique<FormulationQp>(IpmOptions(o), ActiveSetOptions(o));
  const int K = w.horizon, n = 12 * K, mp = w.tables.m_p, mg = w.tables.m_g;
  const int m = 9 * K + K * (mp + mg);
  QpProblem& p = f->problem;
  p.name = "mpc_sparse";
  std::vector<Eigen::Triplet<double, int>> trip;
  for (int k = 0; k < K; ++k) {
    const int u = 12 * k, x_next = 12 * k + 3;
    for (int i = 0; i < 3; ++i) trip.emplace_back(u + i, u + i, 2.0 * o.jerk_weight);
    for (int i = 0; i < 9; ++i) trip.emplace_back(x_next + i, x_next + i, 2.0 * o.state_weight);
  }
  p.P.resize(n, n);
  p.P.setFromTriplets(trip.begin(), trip.end());
  trip.clear();
  for (int k = 0; k < K; ++k) {
    const int u = 12 * k, x_next = 12 * k + 3, x_prev = 12 * (k - 1) + 3;
    for (int r = 0; r < 9; ++r) {
      const int row = 9 * k + r;
      trip.emplace_back(row, x_next + r, 1.0);
      if (k > 0) {
        for (int c = 0; c < 9; ++c) {
          if (w.a(r, c) != 0.0) trip.emplace_back(row, x_prev + c, -w.a(r, c));
        }
      }
      for (int c = 0; c < 3; ++c) {
        if (w.b(r, c) != 0.0) trip.emplace_back(row, u + c, -w.b(r, c));
      }
    }
  }
  f->stage_base = 9 * K;
  std::vector<std::vector<int>> columns_of_row;
  for (int k = 1; k <= K; ++k) {
    const int xk = 12 * (k - 1) + 3;
    for (int r = 0; r < mp + mg; ++r) {
      const int row = 9 * K + (k - 1) * (mp + mg) + r;
      const int first = r < mp ? xk : xk + 6;  // c_k or c̈_k
      std::vector<int> cols = {first, first + 1, first + 2};
      // Placeholder 1.0: explicit entries fix the pattern; values are written per candidate.
      for (int c : cols) trip.emplace_back(row, c, 1.0);
      columns_of_row.push_back(cols);
    }
  }
  FinishPattern(m, n, trip, columns_of_row, f.get());
  return f;
}

/// Builds the condensed formulation (MPC-010): variables U (3K); P = 2Q̃ dense; stage rows of
/// step k on u_0..u_{k−1} (3k coefficients): h S Ψ_k U ≤ b − h S Φ_k x0.
std::unique_ptr<FormulationQp> BuildCondensed(const MpcWorkspace& w, const MpcOptions& o) {
  auto f = std::make_unique<FormulationQp>(IpmOptions(o), ActiveSetOptions(o));
  const int K = w.horizon, n = 3 * K, mp = w.tables.m_p, mg = w.tables.m_g;
  const int m = K * (mp + mg);
  QpProblem& p = f->problem;
  p.name = "mpc_condensed";
  Eigen::MatrixXd q_tilde = o.state_weight * w.condensed.psi.transpose() * w.condensed.psi;
  q_tilde.diagonal().array() += o.jerk_weight;
  std::vector<Eigen::Triplet<double, int>> trip;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i <= j; ++i) trip.emplace_back(i, j, 2.0 * q_tilde(i, j));
  }
  p.P.resize(n, n);
  p.P.setFromTriplets(trip.begin(), trip.end());
  trip.clear();
  f->stage_base = 0;
  std::vector<std::vector<int>> columns_of_row;
  for (int k = 1; k <= K; ++k) {
    for (int r = 0; r < mp + mg; ++r) {
      const int row = (k - 1) * (mp + mg) + r;
      std::vector<int> cols;
      for (int c = 0; c < 3 * k; ++c) {
        cols.push_back(c);
        trip.emplace_back(row, c, 1.0);
      }
      columns_of_row.push_back(cols);
    }
  }
  FinishPattern(m, n, trip, columns_of_row, f.get());
  return f;
}

std::unique_ptr<LazyQp> BuildLazy(const MpcWorkspace& w, const MpcOptions& o, const QpProblem& condensed) {
  auto z = std::make_unique<LazyQp>(ActiveSetOptions(o));
  const int K = w.horizon, n = 3 * K, total = K * (w.tables.m_p + w.tables.m_g);
  z->capacity = std::min(total, 8 * K);
  QpProblem& p = z->problem;
  p.name = "mpc_condensed_lazy";
  p.P = condensed.P;
  p.q = condensed.q;
  p.r = condensed.r;
  std::vector<Eigen::Triplet<double, int>> trip;
  for (int i = 0; i < z->capacity; ++i) {
    for (int c = 0; c < n; ++c) trip.emplace_back(i, c, 0.0);
  }
  p.A.resize(z->capacity, n);
  p.A.setFromTriplets(trip.begin(), trip.end());
  p.A.makeCompressed();
  p.l = Eigen::VectorXd::Constant(z->capacity, -kInf);
  p.u = Eigen::VectorXd::Constant(z->capacity, kInf);
  p.lb = Eigen::VectorXd::Constant(n, -kInf);
  p.ub = Eigen::VectorXd::Constant(n, kInf);
  z->row_step.assign(z->capacity, 0);
  z->row_index.assign(z->capacity, 0);
  z->in_set.assign(total, 0);
  z->states.setZero(9 * K);
  return z;
}

namespace {

// Cycle data (x0, target) into a formulation.
void WriteCycle(MpcWorkspace& w, FormulationQp& f, bool condensed, const MpcOptions& o) {
  const int K = w.horizon;
  QpProblem& p = f.problem;
  if (!condensed) {
    const Vec9 ax0 = w.a * w.x0;
    for (int r = 0; r < 9; ++r) p.l[r] = p.u[r] = ax0[r];
    for (int k = 0; k < K; ++k) {
      const int x_next = 12 * k + 3;
      for (int i = 0; i < 3; ++i) p.q[x_next + i] = -2.0 * o.state_weight * w.target[i];
    }
    p.r = K * o.state_weight * w.target.squaredNorm();
  } else {
    // c̃ = Wx Ψᵀ(Φx0 − X̄), γ = Wx ‖Φx0 − X̄‖².
    Eigen::VectorXd err = w.free_response;
    for (int k = 0; k < K; ++k) err.segment<3>(9 * k) -= w.target;
    p.q.noalias() = (2.0 * o.state_weight) * (w.condensed.psi.transpose() * err);
    p.r = o.state_weight * err.squaredNorm();
  }
}

// Row r (0..m_P+m_G−1) of step k for the stance range w.lo[k]..w.hi[k]: unit normal and bounds;
// rows beyond the stance's count are unbounded padding (MPC-009).
inline void StageRow(const MpcWorkspace& w, int k, int r, Eigen::Matrix<double, 1, 3>* h, double* lo, double* hi) {
  const StageTables& t = w.tables;
  const int s = w.lo[k], d = w.hi[k] - w.lo[k], mp = t.m_p;
  const bool is_p = r < mp;
  const int local = is_p ? r : r - mp;
  const RowMatrix3& rows = is_p ? t.p_rows[s] : t.g_rows[s];
  if (rows.rows() == 0) {
    *h << 1.0, 0.0, 0.0;
    *lo = -kInf;
    *hi = kInf;
    return;
  }
  const bool pad = local >= rows.rows();
  *h = rows.row(pad ? 0 : local);
  *lo = pad || is_p ? -kInf : t.g_lo_relaxed[s][d][local];
  *hi = pad ? kInf : (is_p ? t.p_hi_relaxed[s][d][local] : t.g_hi_relaxed[s][d][local]);
}

// Stage rows of every step from the stance ranges w.lo[k]..w.hi[k] (equal for a candidate).
void WriteStages(MpcWorkspace& w, FormulationQp& f, bool condensed) {
  const int K = w.horizon, mp = w.tables.m_p, mg = w.tables.m_g;
  QpProblem& p = f.problem;
  double* values = p.A.valuePtr();
  const StageTables& t = w.tables;
  for (int k = 1; k <= K; ++k) {
    const int s = w.lo[k], d = w.hi[k] - w.lo[k];
    const RowMatrix3& prow = t.p_rows[s];
    const RowMatrix3& grow = t.g_rows[s];
    const Eigen::VectorXd& phi = t.p_hi_relaxed[s][d];
    const Eigen::VectorXd& glo = t.g_lo_relaxed[s][d];
    const Eigen::VectorXd& ghi = t.g_hi_relaxed[s][d];
    for (int r = 0; r < mp + mg; ++r) {
      const int stage_row = (k - 1) * (mp + mg) + r;
      const int row = f.stage_base + stage_row;
      const bool is_p = r < mp;
      const int local = is_p ? r : r - mp;
      const int count = is_p ? static_cast<int>(prow.rows()) : static_cast<int>(grow.rows());
      // Rows beyond the stance's count repeat its first row, unbounded (padding, MPC-009).
      const bool pad = local >= count;
      const RowMatrix3& rows = is_p ? prow : grow;
      Eigen::Matrix<double, 1, 3> h;
      double lo, hi;
      if (rows.rows() == 0) {
        h << 1.0, 0.0, 0.0;
        lo = -kInf;
        hi = kInf;
      } else {
        h = rows.row(pad ? 0 : local);
        lo = pad ? -kInf : (is_p ? -kInf : glo[local]);
        hi = pad ? kInf : (is_p ? phi[local] : ghi[local]);
      }
      const int* idx = f.value_index.data() + f.row_first[stage_row];
      if (!condensed) {
        for (int c = 0; c < 3; ++c) values[idx[c]] = h[c];
        p.l[row] = lo;
        p.u[row] = hi;
      } else {
        // h S Ψ_k: S picks c (rows 0..2) or c̈ (rows 6..8) of block row k.
        const int sel = 9 * (k - 1) + (is_p ? 0 : 6);
        for (int c = 0; c < 3 * k; ++c) {
          values[idx[c]] = h[0] * w.condensed.psi(sel, c) + h[1] * w.condensed.psi(sel + 1, c) +
                           h[2] * w.condensed.psi(sel + 2, c);
        }
        const double offset = h[0] * w.free_response[sel] + h[1] * w.free_response[sel + 1] +
                              h[2] * w.free_response[sel + 2];
        p.l[row] = lo - offset;
        p.u[row] = hi - offset;
      }
    }
  }
}

}  // namespace
}  // namespace internal

using internal::MpcWorkspace;
using internal::QpOutcome;

namespace {

struct Clock {
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  double Ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }
};

}  // namespace

MpcSolver::MpcSolver(std::vector<StanceConstraints> stances, const MpcOptions& options)
    : stances_(std::move(stances)), options_(options), work_(std::make_unique<MpcWorkspace>()) {
  if (stances_.empty()) throw std::invalid_argument("stances: empty");
  for (std::size_t i = 0; i < stances_.size(); ++i) {
    ValidateStanceConstraints(stances_[i], "stances[" + std::to_string(i) + "]");
  }
  std::string why;
  if (!options_.Validate(&why)) return;  // Solve() reports kInvalidOptions
  MpcWorkspace& w = *work_;
  w.horizon = options_.horizon;
  w.dt = options_.dt;
  w.a = TransitionMatrix(options_.dt);
  w.b = InputMatrix(options_.dt);
  w.condensed = BuildCondensedModel(options_.dt, options_.horizon);
  w.tables = internal::BuildTables(stances_, options_.lookahead);
  w.lo.assign(w.horizon + 1, 0);
  w.hi.assign(w.horizon + 1, 0);
  w.best_stance.assign(w.horizon + 1, 0);
  w.free_response.setZero(9 * w.horizon);
  w.jerks.setZero(3 * w.horizon);
  w.states.setZero(9 * w.horizon);
  result_.trajectory.reserve(w.horizon + 1);
}

MpcSolver::~MpcSolver() = default;

int MpcSolver::EffectiveLookahead(int start_stance) const {
  return std::max(0, std::min(options_.lookahead, static_cast<int>(stances_.size()) - 1 - start_stance));
}

int MpcSolver::symbolic_setups() const { return work_->setups; }

namespace {

// The search state of one Solve call (no allocation: refers to preallocated workspace).
class Search {
 public:
  Search(MpcWorkspace& w, const MpcOptions& o, MpcResult& r, int n0, int n_eff, QpFormulation formulation,
         QpBackend backend, int earliest)
      : w_(w), o_(o), r_(r), n0_(n0), n_eff_(n_eff), condensed_(formulation == QpFormulation::kCondensed),
        active_set_(backend != QpBackend::kInteriorPoint), lazy_(backend == QpBackend::kActiveSetLazy),
        earliest_(earliest) {
    f_ = condensed_ ? w.condensed_qp.get() : w.sparse.get();
  }

  // Constraint generation on the condensed QP (MPC-019). The working set of the previous QP seeds
  // this one (a warm start from the neighbouring candidate); the result is the optimum of the full
  // QP because the reduced optimum satisfies every row, and infeasibility of the reduced QP
  // implies that of the full one.
  QpOutcome SolveLazy(double* cost, bool* fallback) {
    internal::LazyQp& z = *w_.lazy;
    const int K = w_.horizon, block = w_.tables.m_p + w_.tables.m_g, mp = w_.tables.m_p;
    if (z.count > z.capacity / 2) {
      for (int i = 0; i < z.count; ++i) z.in_set[(z.row_step[i] - 1) * block + z.row_index[i]] = 0;
      z.count = 0;
    }
    QpProblem& p = z.problem;
    double* values = p.A.valuePtr();
    const int n = 3 * K;
    const double tol = 1e-9;
    for (int round = 0; round < 4 * K + 8; ++round) {
      ++r_.lazy_rounds;
      // Column-major full pattern: value (i, c) at c·capacity + i.
      for (int i = 0; i < z.capacity; ++i) {
        if (i >= z.count) {
          p.l[i] = -std::numeric_limits<double>::infinity();
          p.u[i] = std::numeric_limits<double>::infinity();
          continue;
        }
        const int k = z.row_step[i], r = z.row_index[i];
        Eigen::Matrix<double, 1, 3> h;
        double lo, hi;
        internal::StageRow(w_, k, r, &h, &lo, &hi);
        const int sel = 9 * (k - 1) + (r < mp ? 0 : 6);
        for (int c = 0; c < n; ++c) {
          values[c * z.capacity + i] = c < 3 * k ? h[0] * w_.condensed.psi(sel, c) + h[1] * w_.condensed.psi(sel + 1, c) +
                                                       h[2] * w_.condensed.psi(sel + 2, c)
                                                 : 0.0;
        }
        const double offset = h.dot(w_.free_response.segment<3>(sel));
        p.l[i] = lo - offset;
        p.u[i] = hi - offset;
      }
      const QpSummary& s = z.solver.Solve(p);
      if (s.status == QpStatus::kPrimalInfeasible) return QpOutcome::kInfeasible;
      if (s.status != QpStatus::kSolved && s.status != QpStatus::kSolvedInaccurate) break;
      z.states.noalias() = w_.condensed.psi * z.solver.solution().x;
      z.states += w_.free_response;
      int added = 0;
      for (int k = 1; k <= K; ++k) {
        for (int part = 0; part < 2; ++part) {
          const int r_begin = part == 0 ? 0 : mp, r_end = part == 0 ? mp : block;
          const Vec3 v = z.states.segment<3>(9 * (k - 1) + (part == 0 ? 0 : 6));
          int worst = -1;
          double worst_violation = tol;
          for (int r = r_begin; r < r_end; ++r) {
            Eigen::Matrix<double, 1, 3> h;
            double lo, hi;
            internal::StageRow(w_, k, r, &h, &lo, &hi);
            const double hv = h.dot(v);
            const double violation = std::max(hv - hi, lo - hv) / (1.0 + std::min(std::abs(hi), std::abs(lo)));
            if (violation > worst_violation) {
              worst_violation = violation;
              worst = r;
            }
          }
          if (worst < 0 || z.in_set[(k - 1) * block + worst]) continue;
          if (z.count == z.capacity) {
            *fallback = true;
            return QpOutcome::kFailed;
          }
          z.in_set[(k - 1) * block + worst] = 1;
          z.row_step[z.count] = k;
          z.row_index[z.count] = worst;
          ++z.count;
          ++added;
        }
      }
      if (added == 0) {
        *cost = s.objective;
        last_x_ = &z.solver.solution().x;
        return QpOutcome::kFeasible;
      }
    }
    *fallback = true;
    return QpOutcome::kFailed;
  }

  // Solves the QP for the current w_.lo / w_.hi.
  QpOutcome SolveCurrent(double* cost) {
    if (lazy_) {
      bool fallback = false;
      const QpOutcome out = SolveLazy(cost, &fallback);
      if (!fallback) {
        ++r_.qp_solves;
        if (out == QpOutcome::kInfeasible) ++r_.qp_infeasible;
        return out;
      }
      // Working set full or reduced QP failed: solve the full condensed QP (still exact).
    }
    internal::WriteStages(w_, *f_, condensed_);
    const QpSummary* summary = nullptr;
    if (active_set_) {
      summary = &f_->active_set.Solve(f_->problem);
      last_x_ = &f_->active_set.solution().x;
    } else {
      f_->solver.Update(f_->problem);
      summary = &f_->solver.Solve();
      last_x_ = &f_->solver.solution().x;
    }
    const QpSummary& s = *summary;
    ++r_.qp_solves;
    if (s.status == QpStatus::kSolved || s.status == QpStatus::kSolvedInaccurate) {
      *cost = s.objective;
      return QpOutcome::kFeasible;
    }
    if (s.status == QpStatus::kPrimalInfeasible) {
      ++r_.qp_infeasible;
      return QpOutcome::kInfeasible;
    }
    ++r_.qp_failed;
    return QpOutcome::kFailed;
  }

  // Exact candidate: evaluates, keeps it when best so far.
  QpOutcome Candidate(const Timing& t) {
    for (int k = 0; k <= w_.horizon; ++k) w_.lo[k] = w_.hi[k] = n0_ + t.StanceOffset(k);
    double cost = 0.0;
    const QpOutcome out = SolveCurrent(&cost);
    if (out == QpOutcome::kFeasible && (!found_ || cost < best_cost_)) {
      found_ = true;
      best_cost_ = cost;
      best_ = t;
      // Same size every time: no reallocation.
      w_.best_x = *last_x_;
      for (int k = 0; k <= w_.horizon; ++k) w_.best_stance[k] = w_.lo[k];
    }
    return out;
  }

  void Mintim(Timing& t, int j, int start) {
    if (j == 0) start = std::max(start, earliest_);
    if (j == n_eff_ - 1) {
      for (int tau = w_.horizon; tau >= start; --tau) {
        t.tau[j] = tau;
        if (Candidate(t) != QpOutcome::kFeasible) break;  // [paper] Algorithm 1: break
      }
      return;
    }
    for (int tau = start; tau < w_.horizon; ++tau) {
      t.tau[j] = tau;
      Mintim(t, j + 1, tau + 1);
    }
  }

  void Exhaustive(Timing& t) {
    ForEachStaircase(w_.horizon, n_eff_, [&](const Timing& s) {
      if (n_eff_ > 0 && s.tau[0] < earliest_) return;
      for (int j = 0; j < n_eff_; ++j) t.tau[j] = s.tau[j];
      Candidate(t);
    });
  }

  struct Node {
    std::array<int, kMaxLookahead> lo{}, hi{};
    double bound = -std::numeric_limits<double>::infinity();
  };

  // Tightens the intervals by the validity rules of MPC-006; false when the family is empty.
  bool Normalize(Node& nd) const {
    const int K = w_.horizon;
    for (int j = 1; j < n_eff_; ++j) nd.lo[j] = std::max(nd.lo[j], std::min(nd.lo[j - 1] + 1, K));
    for (int j = n_eff_ - 1; j > 0; --j) nd.hi[j - 1] = std::min(nd.hi[j - 1], nd.hi[j] == K ? K : nd.hi[j] - 1);
    for (int j = 0; j < n_eff_; ++j) {
      if (nd.lo[j] > nd.hi[j]) return false;
    }
    return true;
  }

  // True when (c, c̈) satisfies the exact constraints of stance s (unit rows, tolerance 1e−9).
  bool InStance(int s, const Vec3& c, const Vec3& cdd) const {
    const internal::StageTables& t = w_.tables;
    for (int i = 0; i < t.p_rows[s].rows(); ++i) {
      if (t.p_rows[s].row(i).dot(c) > t.p_hi[s][i] + 1e-9) return false;
    }
    for (int i = 0; i < t.g_rows[s].rows(); ++i) {
      const double v = t.g_rows[s].row(i).dot(cdd);
      if (v > t.g_hi[s][i] + 1e-9 || v < t.g_lo[s][i] - 1e-9) return false;
    }
    return true;
  }

  // Incumbent from the root relaxation (MPC-013): walk k = 1..K and switch to the next stance as
  // soon as the relaxed c_k, c̈_k satisfy it; then solve that timing exactly.
  void IncumbentFromRelaxation(Timing& t) {
    const int K = w_.horizon;
    if (condensed_) {
      w_.states.noalias() = w_.condensed.psi * (*last_x_);
      w_.states += w_.free_response;
    } else {
      for (int k = 1; k <= K; ++k) w_.states.segment<9>(9 * (k - 1)) = last_x_->segment<9>(12 * (k - 1) + 3);
    }
    int switches = 0;
    for (int j = 0; j < n_eff_; ++j) t.tau[j] = K;
    for (int k = 1; k <= K && switches < n_eff_; ++k) {
      const Vec3 c = w_.states.segment<3>(9 * (k - 1)), cdd = w_.states.segment<3>(9 * (k - 1) + 6);
      if (k - 1 >= earliest_ || switches > 0) {
        if (InStance(n0_ + switches + 1, c, cdd)) t.tau[switches++] = k - 1;
      }
    }
    Candidate(t);
  }

  // Branch and bound over products of τ intervals (MPC-013).
  void Fast(Timing& t, std::vector<Node>& stack) {
    const int K = w_.horizon;
    int top = 0;
    Node root;
    for (int j = 0; j < n_eff_; ++j) {
      root.lo[j] = 0;
      root.hi[j] = K;
    }
    if (n_eff_ > 0) root.lo[0] = std::min(earliest_, K);
    stack[top++] = root;
    while (top > 0) {
      Node nd = stack[--top];
      if (found_ && nd.bound >= best_cost_ - o_.prune_tolerance * (1.0 + std::abs(best_cost_))) continue;
      if (!Normalize(nd)) continue;
      bool singleton = true;
      for (int j = 0; j < n_eff_; ++j) singleton = singleton && nd.lo[j] == nd.hi[j];
      if (singleton) {
        for (int j = 0; j < n_eff_; ++j) t.tau[j] = nd.lo[j];
        Candidate(t);
        continue;
      }
      // Step k may use any stance between N0 + #{j : hi_j < k} and N0 + #{j : lo_j < k}.
      for (int k = 0; k <= K; ++k) {
        int a = 0, b = 0;
        for (int j = 0; j < n_eff_; ++j) {
          a += nd.hi[j] < k ? 1 : 0;
          b += nd.lo[j] < k ? 1 : 0;
        }
        w_.lo[k] = n0_ + a;
        w_.hi[k] = n0_ + b;
      }
      double bound = 0.0;
      ++r_.relaxations;
      const QpOutcome out = SolveCurrent(&bound);
      if (out == QpOutcome::kInfeasible) continue;  // the whole family is infeasible
      if (out == QpOutcome::kFeasible) {
        nd.bound = std::max(nd.bound, bound);
        if (!found_ && !tried_incumbent_ && o_.fast_incumbent) {
          tried_incumbent_ = true;
          IncumbentFromRelaxation(t);
        }
        if (found_ && nd.bound >= best_cost_ - o_.prune_tolerance * (1.0 + std::abs(best_cost_))) continue;
      }
      // Split the widest interval; explore the earlier half first (pushed last).
      int jw = 0;
      for (int j = 1; j < n_eff_; ++j) {
        if (nd.hi[j] - nd.lo[j] > nd.hi[jw] - nd.lo[jw]) jw = j;
      }
      const int mid = (nd.lo[jw] + nd.hi[jw]) / 2;
      Node left = nd, right = nd;
      left.hi[jw] = mid;
      right.lo[jw] = mid + 1;
      if (top + 2 > static_cast<int>(stack.size())) throw std::logic_error("branch-and-bound stack overflow");
      stack[top++] = right;
      stack[top++] = left;
    }
  }

  bool found() const { return found_; }
  double best_cost() const { return best_cost_; }
  const Timing& best() const { return best_; }
  internal::FormulationQp* formulation() const { return f_; }

 private:
  MpcWorkspace& w_;
  const MpcOptions& o_;
  MpcResult& r_;
  int n0_, n_eff_;
  bool condensed_;
  bool active_set_;
  bool lazy_;
  int earliest_ = 0;  // τ_1 ≥ earliest_
  bool tried_incumbent_ = false;
  const Eigen::VectorXd* last_x_ = nullptr;
  internal::FormulationQp* f_ = nullptr;
  bool found_ = false;
  double best_cost_ = 0.0;
  Timing best_;
};

// Branch-and-bound stack: depth ≤ Σ_j ⌈log₂(K + 1)⌉ + 1, two children per level.
std::vector<Search::Node>& NodeStack(int horizon) {
  thread_local std::vector<Search::Node> stack;
  const std::size_t need = 2 * static_cast<std::size_t>(kMaxLookahead) *
                               (static_cast<std::size_t>(std::ceil(std::log2(horizon + 2.0))) + 1) + 4;
  if (stack.size() < need) stack.resize(need);
  return stack;
}

}  // namespace

namespace {

void CheckInputs(const ComState& x0, int start_stance, const Vec3& target, int num_stances) {
  if (start_stance < 0 || start_stance >= num_stances) {
    throw std::invalid_argument("start_stance: " + std::to_string(start_stance) + " outside 0.." +
                                std::to_string(num_stances - 1));
  }
  if (!x0.c.allFinite() || !x0.cd.allFinite() || !x0.cdd.allFinite()) throw std::invalid_argument("x0: not finite");
  if (!target.allFinite()) throw std::invalid_argument("target: not finite");
}

// MPC-014: c_0 ∈ P_{N0} and c̈_0 ∈ G_{N0}; empty string when it holds, else the reason.
std::string StartViolation(const StanceConstraints& s, const ComState& x0, int n0, double tol) {
  std::ostringstream why;
  for (int i = 0; i < s.h_p.rows(); ++i) {
    const double v = (s.h_p.row(i).dot(x0.c) - s.b_p[i]) / s.h_p.row(i).norm();
    if (v > tol) {
      why << "infeasible start: c_0 is outside the polyhedron of stance " << n0 << " (h_p row " << i
          << " violated by " << v << " m)";
      return why.str();
    }
  }
  for (int i = 0; i < s.h_g.rows(); ++i) {
    const double v = (s.h_g.row(i).dot(x0.cdd) - s.b_g[i]) / s.h_g.row(i).norm();
    if (v > tol) {
      why << "infeasible start: c̈_0 is outside G of stance " << n0 << " (h_g row " << i << " violated by " << v
          << " m/s²)";
      return why.str();
    }
  }
  for (int i = 0; i < s.a_eq_g.rows(); ++i) {
    const double v = std::abs(s.a_eq_g.row(i).dot(x0.cdd) - s.b_eq_g[i]) / s.a_eq_g.row(i).norm();
    if (v > tol) {
      why << "infeasible start: c̈_0 is off the affine hull of G of stance " << n0 << " (a_eq_g row " << i
          << " violated by " << v << " m/s²)";
      return why.str();
    }
  }
  return "";
}

void FillTrajectory(const MpcWorkspace& w, QpFormulation formulation, MpcResult& r) {
  const int K = w.horizon;
  r.trajectory.resize(K + 1);
  Vec9 x = w.x0;
  for (int k = 0; k <= K; ++k) {
    TrajectoryPoint& p = r.trajectory[k];
    p.t = k * w.dt;
    if (formulation == QpFormulation::kSparse && k > 0) x = w.best_x.segment<9>(12 * (k - 1) + 3);
    p.c = x.segment<3>(0);
    p.cd = x.segment<3>(3);
    p.cdd = x.segment<3>(6);
    p.stance = w.best_stance[k];
    if (k < K) {
      p.jerk = formulation == QpFormulation::kSparse ? Vec3(w.best_x.segment<3>(12 * k)) : Vec3(w.best_x.segment<3>(3 * k));
      if (formulation == QpFormulation::kCondensed) x = w.a * x + w.b * p.jerk;
    } else {
      p.jerk.setZero();
    }
  }
}

}  // namespace

const MpcResult& MpcSolver::Solve(const ComState& x0, int start_stance, const Vec3& target) {
  return SolveInternal(x0, start_stance, target, nullptr, options_.formulation, options_.backend);
}

const MpcResult& MpcSolver::Solve(const ComState& x0, int start_stance, const Vec3& target, int earliest_switch) {
  if (earliest_switch < 0 || earliest_switch > options_.horizon) {
    throw std::invalid_argument("earliest_switch: " + std::to_string(earliest_switch) + " outside 0..K");
  }
  return SolveInternal(x0, start_stance, target, nullptr, options_.formulation, options_.backend, earliest_switch);
}

const MpcResult& MpcSolver::SolveTiming(const ComState& x0, int start_stance, const Vec3& target,
                                        const Timing& timing, QpFormulation formulation) {
  std::string why;
  if (timing.size != options_.lookahead || !IsValidTiming(timing, options_.horizon, &why)) {
    throw std::invalid_argument("timing: " + (why.empty() ? std::string("size differs from the lookahead") : why));
  }
  return SolveInternal(x0, start_stance, target, &timing, formulation, options_.backend);
}

const MpcResult& MpcSolver::SolveTiming(const ComState& x0, int start_stance, const Vec3& target,
                                        const Timing& timing, QpFormulation formulation, QpBackend backend) {
  std::string why;
  if (timing.size != options_.lookahead || !IsValidTiming(timing, options_.horizon, &why)) {
    throw std::invalid_argument("timing: " + (why.empty() ? std::string("size differs from the lookahead") : why));
  }
  return SolveInternal(x0, start_stance, target, &timing, formulation, backend);
}

const MpcResult& MpcSolver::SolveInternal(const ComState& x0, int start_stance, const Vec3& target,
                                          const Timing* fixed, QpFormulation formulation, QpBackend backend,
                                          int earliest_switch) {
  const Clock clock;
  MpcResult& r = result_;
  r.trajectory.clear();
  r.search = options_.search;
  r.formulation = formulation;
  r.backend = backend;
  r.start_stance = start_stance;
  r.timings = NoSwitchTiming(options_.lookahead, options_.horizon);
  r.cost = 0.0;
  r.qp_solves = r.qp_infeasible = r.qp_failed = r.relaxations = r.candidates = r.lazy_rounds = 0;
  std::string why;
  if (!options_.Validate(&why)) {
    r.status = MpcStatus::kInvalidOptions;
    r.message = "invalid options: " + why;
    r.time_ms = clock.Ms();
    return r;
  }
  CheckInputs(x0, start_stance, target, static_cast<int>(stances_.size()));
  if (backend == QpBackend::kActiveSetLazy && formulation != QpFormulation::kCondensed) {
    throw std::invalid_argument("backend: active_set_lazy needs the condensed formulation");
  }
  const int n_eff = EffectiveLookahead(start_stance);
  if (fixed != nullptr) {
    for (int j = n_eff; j < fixed->size; ++j) {
      if (fixed->tau[j] != options_.horizon) {
        throw std::invalid_argument("timing: switch " + std::to_string(j + 1) + " leads past the last stance");
      }
    }
  }
  const std::string start = StartViolation(stances_[start_stance], x0, start_stance, options_.start_tolerance);
  if (!start.empty()) {
    r.status = MpcStatus::kInfeasible;
    r.message = start;
    r.time_ms = clock.Ms();
    return r;
  }
  MpcWorkspace& w = *work_;
  const bool condensed = formulation == QpFormulation::kCondensed;
  std::unique_ptr<internal::FormulationQp>& f = condensed ? w.condensed_qp : w.sparse;
  if (!f) {
    // One pattern per formulation for the solver's lifetime: the only symbolic analysis.
    f = condensed ? internal::BuildCondensed(w, options_) : internal::BuildSparse(w, options_);
    for (int k = 0; k <= w.horizon; ++k) w.lo[k] = w.hi[k] = 0;
    internal::WriteStages(w, *f, condensed);
    f->solver.Setup(f->problem);
    ++w.setups;
  }
  if (backend == QpBackend::kActiveSetLazy && !w.lazy) w.lazy = internal::BuildLazy(w, options_, f->problem);
  w.x0 = StackState(x0.c, x0.cd, x0.cdd);
  w.target = target;
  w.free_response.noalias() = w.condensed.phi * w.x0;
  internal::WriteCycle(w, *f, condensed, options_);
  if (backend == QpBackend::kActiveSetLazy) {
    w.lazy->problem.q = f->problem.q;  // same size: copied in place
    w.lazy->problem.r = f->problem.r;
  }

  Search search(w, options_, r, start_stance, n_eff, formulation, backend, earliest_switch);
  Timing t = NoSwitchTiming(options_.lookahead, options_.horizon);
  if (fixed != nullptr) {
    r.candidates = 1;
    search.Candidate(*fixed);
  } else if (n_eff == 0) {
    r.candidates = 1;
    search.Candidate(t);
  } else {
    switch (options_.search) {
      case TimingSearch::kMintim:
        r.candidates = static_cast<int>(MintimSpaceCount(w.horizon, n_eff));
        search.Mintim(t, 0, 0);
        break;
      case TimingSearch::kExhaustive:
        r.candidates = static_cast<int>(StaircaseCount(w.horizon, n_eff));
        search.Exhaustive(t);
        break;
      case TimingSearch::kFast:
        r.candidates = static_cast<int>(StaircaseCount(w.horizon, n_eff));
        search.Fast(t, NodeStack(w.horizon));
        break;
    }
  }
  if (search.found()) {
    r.status = MpcStatus::kOk;
    r.message = "";
    r.timings = search.best();
    r.cost = search.best_cost();
    FillTrajectory(w, formulation, r);
  } else if (r.qp_infeasible > 0 || r.qp_failed == 0) {
    r.status = MpcStatus::kInfeasible;
    r.message = "no timing candidate is feasible (" + std::to_string(r.qp_infeasible) + " of " +
                std::to_string(r.qp_solves) + " QPs proved infeasible, " + std::to_string(r.qp_failed) + " failed)";
  } else {
    r.status = MpcStatus::kNumericalFailure;
    r.message = "every candidate QP failed numerically (" + std::to_string(r.qp_failed) + " QPs)";
  }
  r.time_ms = clock.Ms();
  return r;
}

}  // namespace polystance::mpc
