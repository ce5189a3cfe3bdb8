// The exact-cone oracle (spec/cone_oracle.md ECO-001…ECO-006): per vertex of G, Levenberg–Marquardt
// (Ceres, dense QR) over cone-valued parameters with the Newton–Euler equations as residuals.
#include "polystance/cone_oracle/exact_cone_oracle.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <ceres/ceres.h>

#include "cone_oracle/cone_parametrization.h"

namespace polystance {
namespace {

using internal::EncodeForce;
using internal::LocalForce;
using internal::PointData;

// A starting point: as Encode, the extra normal force clamped to 10…90 % of a finite fmax − fmin.
void SetStart(const PointData& p, double extra, double ratio, const Eigen::Vector2d& direction, double* theta) {
  EncodeForce(p, std::isfinite(p.range) ? std::clamp(extra, 0.1 * p.range, 0.9 * p.range) : extra, ratio, direction,
              theta);
}

// The 6 Newton–Euler residuals of one vertex, normalized as the LP (STB-003):
//   (Σ_i f_i − w)/F  and  (Σ_i (r_i − o)/L × f_i − (c − o)/L × w)/F,
// with w and c set per query. Evaluate allocates nothing.
class NewtonEulerCost final : public ceres::CostFunction {
 public:
  NewtonEulerCost(const std::vector<PointData>* points, double force_scale)
      : points_(points), inverse_force_(1.0 / force_scale) {
    set_num_residuals(6);
    mutable_parameter_block_sizes()->push_back(static_cast<int>(3 * points->size()));
  }
  const Vec3& force_target() const { return force_; }
  const Vec3& moment_target() const { return moment_; }
  void SetTarget(const Vec3& required_force, const Vec3& com_arm) {
    force_ = required_force;
    moment_ = com_arm.cross(required_force);
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double* theta = parameters[0];
    const std::size_t count = points_->size();
    const Eigen::Index columns = static_cast<Eigen::Index>(3 * count);
    Vec3 force_sum = -force_, moment_sum = -moment_;
    Mat3 local_jacobian;
    for (std::size_t i = 0; i < count; ++i) {
      const PointData& p = (*points_)[i];
      const bool want = jacobians != nullptr && jacobians[0] != nullptr;
      const Vec3 f = p.frame * LocalForce(p, theta + 3 * i, want ? &local_jacobian : nullptr);
      force_sum += f;
      moment_sum += p.arm.cross(f);
      if (want) {
        Eigen::Map<Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor>> jac(jacobians[0], 6, columns);
        for (int k = 0; k < 3; ++k) {
          const Vec3 df = p.frame * local_jacobian.col(k);
          jac.block<3, 1>(0, static_cast<Eigen::Index>(3 * i) + k) = inverse_force_ * df;
          jac.block<3, 1>(3, static_cast<Eigen::Index>(3 * i) + k) = inverse_force_ * p.arm.cross(df);
        }
      }
    }
    for (int k = 0; k < 3; ++k) {
      residuals[k] = inverse_force_ * force_sum[k];
      residuals[3 + k] = inverse_force_ * moment_sum[k];
    }
    return std::isfinite(residuals[0] + residuals[1] + residuals[2] + residuals[3] + residuals[4] + residuals[5]);
  }

 private:
  const std::vector<PointData>* points_;
  double inverse_force_;
  Vec3 force_ = Vec3::Zero(), moment_ = Vec3::Zero();
};

}  // namespace

const char* ToString(ExactConeStatus status) {
  switch (status) {
    case ExactConeStatus::kFound: return "found";
    case ExactConeStatus::kNotFound: return "not_found";
    case ExactConeStatus::kInvalidOptions: return "invalid_options";
    case ExactConeStatus::kNotRun: return "not_run";
  }
  return "unknown";
}

bool ExactConeOptions::Validate(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why != nullptr) *why = text;
    return false;
  };
  if (max_iterations < 1) return fail("options.max_iterations: must be >= 1");
  if (starts < 1 || starts > kMaxStarts) return fail("options.starts: must be in 1..4");
  if (centering_iterations < 0) return fail("options.centering_iterations: must be >= 0");
  if (escapes < 0) return fail("options.escapes: must be >= 0");
  if (escape_iterations < 1) return fail("options.escape_iterations: must be >= 1");
  if (feasibility_iterations < 0) return fail("options.feasibility_iterations: must be >= 0");
  if (!(residual_tolerance > 0.0) || !std::isfinite(residual_tolerance))
    return fail("options.residual_tolerance: must be a finite number > 0");
  if (!(cone_tolerance > 0.0) || !std::isfinite(cone_tolerance))
    return fail("options.cone_tolerance: must be a finite number > 0");
  return true;
}

std::string ExactConeResult::BriefReport() const {
  std::ostringstream out;
  out << "exact cones: " << ToString(status) << ", Newton-Euler residual " << check.newton_euler_residual
      << ", cone violation " << check.cone_violation << ", " << iterations << " iterations, " << time_ms << " ms";
  return out.str();
}

// The model, the point data, one Ceres problem over the 3P parameters and the buffers (ECO-006).
struct ExactConeOracle::Workspace : public ceres::IterationCallback {
  RobustModel model;
  ExactConeOptions options;
  std::vector<PointData> points;
  double max_required = 0.0;  // max_j ‖w_j‖, CheckWitness's cone scale
  std::vector<double> parameters;
  std::vector<Vec3> trial;  // forces of the current parameters
  std::vector<Vec3> current, previous, extrapolated;  // Escape's iterates, contact frames
  double lipschitz = 1.0;  // λ_max(A Aᵀ) of the normalized Newton–Euler map
  std::vector<Eigen::Matrix<double, 6, 3>> local_maps;  // A_i = (R_i; [arm_i]× R_i)/F, μ = 0: tangential columns 0
  std::vector<Vec3> step;                               // Center's Newton step per point
  // PhaseOne's data (ECO-007): M = (A_1 … A_P)·F, the normalized Newton–Euler map of the local
  // forces; its complete orthogonal decomposition and a basis of its null space, both fixed per
  // stance; the iterate, its step and the reduced Newton system, sized once.
  Eigen::MatrixXd phase_map, null_basis, phase_hessian, reduced_hessian, reduced_coupling;
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> phase_decomposition;
  Eigen::VectorXd phase_z, phase_trial, phase_gradient, reduced_gradient, reduced_step, phase_dz;
  Eigen::LDLT<Eigen::MatrixXd> reduced_ldlt;
  NewtonEulerCost cost;
  ceres::Problem problem;
  ceres::Solver::Options solver;
  // The vertex being solved, for the callback.
  Vec3 com = Vec3::Zero(), required = Vec3::Zero();

  static ceres::Problem::Options ProblemOptions() {
    ceres::Problem::Options o;
    o.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    return o;
  }

  Workspace(RobustModel model_in, const ExactConeOptions& options_in)
      : model(std::move(model_in)),
        options(options_in),
        points(MakePoints(model)),
        parameters(3 * points.size(), 0.0),
        trial(points.size(), Vec3::Zero()),
        current(points.size(), Vec3::Zero()),
        previous(points.size(), Vec3::Zero()),
        extrapolated(points.size(), Vec3::Zero()),
        step(points.size(), Vec3::Zero()),
        cost(&points, model.force_scale()),
        problem(ProblemOptions()) {
    for (const Vec3& w : model.required_forces()) max_required = std::max(max_required, w.norm());
    // A f = Σ_i B_i f_i / F with B_i = (I; [arm_i]×): A Aᵀ = Σ_i B_i B_iᵀ / F².
    Eigen::Matrix<double, 6, 6> gram = Eigen::Matrix<double, 6, 6>::Zero();
    for (const PointData& p : points) {
      Eigen::Matrix<double, 6, 3> b;
      b.topRows<3>().setIdentity();
      b.bottomRows<3>() << 0, -p.arm.z(), p.arm.y(), p.arm.z(), 0, -p.arm.x(), -p.arm.y(), p.arm.x(), 0;
      gram += b * b.transpose();
    }
    gram /= model.force_scale() * model.force_scale();
    for (const PointData& p : points) {
      Eigen::Matrix<double, 6, 3> a;
      a.topRows<3>() = p.frame;
      for (int k = 0; k < 3; ++k) a.block<3, 1>(3, k) = p.arm.cross(Vec3(p.frame.col(k)));
      a /= model.force_scale();
      if (!(p.mu > 0.0)) a.leftCols<2>().setZero();
      local_maps.push_back(a);
    }
    if (!points.empty()) lipschitz = Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>>(gram).eigenvalues().maxCoeff();
    const Eigen::Index forces = static_cast<Eigen::Index>(3 * points.size());
    phase_map.setZero(6, forces);
    for (std::size_t i = 0; i < points.size(); ++i)
      phase_map.block<6, 3>(0, static_cast<Eigen::Index>(3 * i)) = local_maps[i] * model.force_scale();
    if (forces > 0) {
      phase_decomposition.compute(phase_map);
      // Null space of M: the last columns of Q in the QR of Mᵀ with column pivoting, past its rank.
      const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(phase_map.transpose());
      const Eigen::Index rank = qr.rank();
      const Eigen::MatrixXd q = qr.householderQ();
      null_basis = q.rightCols(forces - rank);
    }
    const Eigen::Index reduced = null_basis.cols() + 1;
    phase_hessian.setZero(forces + 1, forces + 1);
    reduced_hessian.setZero(reduced, reduced);
    reduced_coupling.setZero(forces, reduced);
    phase_z.setZero(forces + 1);
    phase_trial.setZero(forces + 1);
    phase_gradient.setZero(forces + 1);
    phase_dz.setZero(forces + 1);
    reduced_gradient.setZero(reduced);
    reduced_step.setZero(reduced);
    // reduced_ldlt sizes itself on its first compute and keeps its buffers (LDLT(size) followed by
    // an assignment would copy its uninitialized `info`: UBSan).
    if (!points.empty()) problem.AddResidualBlock(&cost, nullptr, parameters.data());
    solver.linear_solver_type = ceres::DENSE_QR;
    solver.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    solver.num_threads = 1;
    solver.max_num_iterations = options.max_iterations;
    // Stop on stagnation only; success is decided by the callback on the STB-005 residual.
    solver.function_tolerance = 1e-12;
    solver.gradient_tolerance = 1e-16;
    solver.parameter_tolerance = 1e-14;
    solver.logging_type = ceres::SILENT;
    solver.minimizer_progress_to_stdout = false;
    solver.update_state_every_iteration = true;
    solver.callbacks = {this};
  }

  static std::vector<PointData> MakePoints(const RobustModel& model) {
    std::vector<PointData> out;
    for (const ContactPoint& p : model.points()) {
      PointData d;
      d.frame = p.frame;
      d.arm = (p.position - model.origin()) / model.length_scale();
      d.mu = p.friction;
      d.fmin = p.bounds.min;
      d.range = p.bounds.max - p.bounds.min;
      d.force_unit = model.force_scale();
      out.push_back(d);
    }
    return out;
  }

  // Parameters of point i for the local force f inside its cone (ECO-001's inverse; the ratio is
  // clamped to 1 against rounding).
  void EncodeLocalForce(std::size_t i, const Vec3& f) {
    const PointData& p = points[i];
    const Eigen::Vector2d t = f.head<2>();
    const double ratio = p.mu > 0.0 ? std::min(t.norm() / (p.mu * f.z()), 1.0) : 0.0;
    EncodeForce(p, f.z() - p.fmin, ratio, t.norm() > 0.0 ? Eigen::Vector2d(t / t.norm()) : Eigen::Vector2d::UnitX(),
                parameters.data() + 3 * i);
  }

  void DecodeForces(std::vector<Vec3>* forces) const {
    for (std::size_t i = 0; i < points.size(); ++i)
      (*forces)[i] = points[i].frame * LocalForce(points[i], parameters.data() + 3 * i, nullptr);
  }

  // STB-005's residual and cone violation of one vertex (CheckWitness restricted to vertex j).
  ExactConeVertexSolve CheckVertex(const std::vector<Vec3>& forces) const {
    Vec3 force_sum = Vec3::Zero(), moment_sum = Vec3::Zero();
    double sf = required.cwiseAbs().maxCoeff(), st = com.norm() * required.norm();
    ExactConeVertexSolve out;
    for (std::size_t i = 0; i < forces.size(); ++i) {
      const Vec3& f = forces[i];
      const ContactPoint& p = model.points()[i];
      force_sum += f;
      moment_sum += p.position.cross(f);
      sf += f.cwiseAbs().maxCoeff();
      st += p.position.norm() * f.norm();
      const Vec3 n = p.normal();
      const double fn = n.dot(f);
      const double ft = (f - fn * n).norm();
      const double violation = std::max(
          {ft - p.friction * fn, p.bounds.min - fn, std::isfinite(p.bounds.max) ? fn - p.bounds.max : 0.0, 0.0});
      out.cone_violation = std::max(out.cone_violation, violation / (1.0 + max_required));
    }
    const double rf = (force_sum - required).cwiseAbs().maxCoeff() / std::max(sf, 1e-300);
    const double rt = (moment_sum - com.cross(required)).cwiseAbs().maxCoeff() / std::max(st, 1e-300);
    out.newton_euler_residual = std::max(rf, rt);
    out.found = out.newton_euler_residual <= options.residual_tolerance && out.cone_violation <= options.cone_tolerance;
    return out;
  }

  // Called by Ceres after every iteration with the parameters updated: stop once the vertex checks.
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    DecodeForces(&trial);
    return CheckVertex(trial).found ? ceres::SOLVER_TERMINATE_SUCCESSFULLY : ceres::SOLVER_CONTINUE;
  }

  // Starting point `k` (ECO-003) for the required force w = `required`; N₀ = ‖w‖/P (F/P when w = 0).
  void Start(int k) {
    const double count = static_cast<double>(points.size());
    const double share = (required.norm() > 0.0 ? required.norm() : model.force_scale()) / count;
    constexpr double kGoldenAngle = 2.399963229728653;  // π(3 − √5): spreads directions evenly
    for (std::size_t i = 0; i < points.size(); ++i) {
      const PointData& p = points[i];
      double* theta = parameters.data() + 3 * i;
      switch (k) {
        case 0: SetStart(p, share, 0.0, Eigen::Vector2d::UnitX(), theta); break;
        case 1: SetStart(p, 4.0 * share, 0.0, Eigen::Vector2d::UnitX(), theta); break;
        case 2: {
          // The equal share w/P of the resultant in the point's frame: its normal part (at least
          // 10 % of N₀) and its tangential direction, at most half the friction limit.
          const Vec3 local = p.frame.transpose() * required / count;
          const Eigen::Vector2d tangential = local.head<2>();
          const double normal = std::max(local.z(), 0.1 * share);
          const double norm = tangential.norm();
          const double ratio = p.mu > 0.0 && norm > 0.0 ? std::min(0.5, norm / (p.mu * (p.fmin + normal))) : 0.0;
          SetStart(p, normal, ratio, norm > 0.0 ? Eigen::Vector2d(tangential / norm) : Eigen::Vector2d::UnitX(), theta);
          break;
        }
        default: {
          const double angle = kGoldenAngle * static_cast<double>(i);
          SetStart(p, 0.25 * share, 0.5, Eigen::Vector2d(std::cos(angle), std::sin(angle)), theta);
          break;
        }
      }
    }
  }

  // The barrier φ_i of point i at local force x (ECO-003): −log(μ²N² − ‖t‖²) − log(N − fmin)
  // [− log(fmax − N)] + γ‖x‖²/2, γ = 1e−3/F² (keeps the centre finite when internal forces are
  // unbounded); μ = 0 keeps only the normal terms. False outside the open cone.
  bool Barrier(const PointData& p, const Vec3& x, Vec3* gradient, Mat3* hessian) const {
    const double n = x.z();
    const double gamma = 1e-3 / (model.force_scale() * model.force_scale());
    if (!(n > p.fmin) || !(n > 0.0)) return false;
    if (std::isfinite(p.range) && !(n < p.fmin + p.range)) return false;
    gradient->setZero();
    hessian->setZero();
    const double below = n - p.fmin;
    gradient->z() -= 1.0 / below;
    (*hessian)(2, 2) += 1.0 / (below * below);
    if (std::isfinite(p.range)) {
      const double above = p.fmin + p.range - n;
      gradient->z() += 1.0 / above;
      (*hessian)(2, 2) += 1.0 / (above * above);
    }
    if (p.mu > 0.0) {
      const double q = p.mu * p.mu * n * n - x.head<2>().squaredNorm();
      if (!(q > 0.0)) return false;
      const Vec3 dq(-2.0 * x.x(), -2.0 * x.y(), 2.0 * p.mu * p.mu * n);
      *gradient -= dq / q;
      *hessian += dq * dq.transpose() / (q * q);
      (*hessian)(0, 0) += 2.0 / q;
      (*hessian)(1, 1) += 2.0 / q;
      (*hessian)(2, 2) -= 2.0 * p.mu * p.mu / q;
      *gradient += gamma * x;
      *hessian += gamma * Mat3::Identity();
    } else {
      // t = 0 fixed: unit curvature and no gradient there, and A_i ignores it.
      gradient->z() += gamma * n;
      (*hessian)(2, 2) += gamma;
      (*hessian)(0, 0) = 1.0;
      (*hessian)(1, 1) = 1.0;
    }
    return true;
  }

  // A x − b for the iterate `x` (per point, contact frames); false when x leaves the open cones.
  bool CenteringPrimal(const std::vector<Vec3>& x, Eigen::Matrix<double, 6, 1>* primal) const {
    Eigen::Matrix<double, 6, 1> r;
    r << -cost.force_target(), -cost.moment_target();
    r /= model.force_scale();
    Vec3 g;
    Mat3 h;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (!Barrier(points[i], x[i], &g, &h)) return false;
      r += local_maps[i] * x[i];
    }
    *primal = r;
    return true;
  }

  // Strictly feasible forces by the infeasible-start Newton method on the barrier with A x = b
  // (Boyd & Vandenberghe §10.3): from the current parameters' forces, which lie inside the cones
  // (every start does), each step solves the 6×6 Schur system (Σ A_i H_i⁻¹ A_iᵀ) w =
  // r_p − Σ A_i H_i⁻¹ g_i and takes Δx_i = −H_i⁻¹ (g_i + A_iᵀ w): A Δx = −r_p, so a step of size s
  // scales the residual A x − b by (1 − s) exactly; s is halved from 1 until the iterate stays inside
  // the open cones. It stops when the residual is at rounding level or after `centering_iterations`
  // steps; the forces
  // are then re-encoded for the Levenberg–Marquardt run.
  void Center() {
    for (std::size_t i = 0; i < points.size(); ++i) current[i] = LocalForce(points[i], parameters.data() + 3 * i, nullptr);
    Eigen::Matrix<double, 6, 1> primal;
    if (!CenteringPrimal(current, &primal)) return;
    const double target = 1e-15 * (1.0 + (cost.force_target().norm() + cost.moment_target().norm()) / model.force_scale());
    Vec3 g;
    Mat3 h;
    for (int iteration = 0; iteration < options.centering_iterations && primal.lpNorm<Eigen::Infinity>() > target;
         ++iteration) {
      Eigen::Matrix<double, 6, 6> schur = Eigen::Matrix<double, 6, 6>::Zero();
      Eigen::Matrix<double, 6, 1> rhs = primal;
      for (std::size_t i = 0; i < points.size(); ++i) {
        Barrier(points[i], current[i], &g, &h);
        const Mat3 h_inverse = h.inverse();
        schur += local_maps[i] * h_inverse * local_maps[i].transpose();
        rhs -= local_maps[i] * (h_inverse * g);
      }
      schur.diagonal().array() += 1e-14 * std::max(1.0, schur.diagonal().maxCoeff());
      const Eigen::Matrix<double, 6, 1> w = schur.ldlt().solve(rhs);
      for (std::size_t i = 0; i < points.size(); ++i) {
        Barrier(points[i], current[i], &g, &h);
        step[i] = -h.inverse() * (g + local_maps[i].transpose() * w);
        if (!(points[i].mu > 0.0)) step[i].head<2>().setZero();
      }
      double size = 1.0;
      Eigen::Matrix<double, 6, 1> trial_primal;
      for (; size > 1e-12; size *= 0.5) {
        for (std::size_t i = 0; i < points.size(); ++i) previous[i] = current[i] + size * step[i];
        if (CenteringPrimal(previous, &trial_primal)) break;
      }
      if (!(size > 1e-12)) break;
      std::swap(current, previous);
      primal = trial_primal;
    }
    for (std::size_t i = 0; i < points.size(); ++i) EncodeLocalForce(i, current[i]);
  }

  // After a run that stalled (ECO-003). The parametrization is singular where a force is 0 (the
  // tangential derivatives are ∝ N), where N sits on a bound (dN/ds = 0) and on the cone surface
  // (ρ = π/2, where the map folds), and Levenberg–Marquardt can stall there although the problem
  // in the forces, min ½‖A f − b‖² over the product of the cones, is convex. So the escape runs
  // `escape_iterations` accelerated projected-gradient steps (FISTA, step 1/λ_max(AAᵀ)) on the
  // forces themselves, from the current ones, and re-encodes the result a little inside the cone
  // (N at least 1e−6 of the way from a bound, tangential fraction ≤ 0.999) for the next run.
  void Escape(double share) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      current[i] = LocalForce(points[i], parameters.data() + 3 * i, nullptr);
      previous[i] = current[i];
    }
    double momentum = 1.0;
    for (int iteration = 0; iteration < options.escape_iterations; ++iteration) {
      const double next_momentum = 0.5 * (1.0 + std::sqrt(1.0 + 4.0 * momentum * momentum));
      const double beta = (momentum - 1.0) / next_momentum;
      momentum = next_momentum;
      Vec3 force_residual = -cost.force_target(), moment_residual = -cost.moment_target();
      for (std::size_t i = 0; i < points.size(); ++i) {
        extrapolated[i] = current[i] + beta * (current[i] - previous[i]);
        const Vec3 f = points[i].frame * extrapolated[i];
        force_residual += f;
        moment_residual += points[i].arm.cross(f);
      }
      force_residual /= model.force_scale();
      moment_residual /= model.force_scale();
      for (std::size_t i = 0; i < points.size(); ++i) {
        const Vec3 gradient =
            points[i].frame.transpose() * (force_residual + moment_residual.cross(points[i].arm)) / model.force_scale();
        previous[i] = current[i];
        current[i] = internal::ProjectOntoCone(points[i], extrapolated[i] - gradient / lipschitz);
      }
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
      const PointData& p = points[i];
      const Vec3& f = current[i];
      const double floor = 1e-6 * (std::isfinite(p.range) ? std::min(share, p.range) : share);
      double extra = std::max(f.z() - p.fmin, floor);
      if (std::isfinite(p.range)) extra = std::min(extra, p.range - floor);
      const Eigen::Vector2d t = f.head<2>();
      const double ratio = p.mu > 0.0 && f.z() > 0.0 ? std::min(t.norm() / (p.mu * f.z()), 0.999) : 0.0;
      EncodeForce(p, extra, ratio, t.norm() > 0.0 ? Eigen::Vector2d(t / t.norm()) : Eigen::Vector2d::UnitX(),
                  parameters.data() + 3 * i);
    }
  }

  // The phase-I barrier of ECO-007 at z = (z_1 … z_P, σ): z_i the local force of point i over F,
  // σ a common shift of every constraint,
  //   N − fmin/F + σ > 0,  fmax/F − N + σ > 0,  u = μN + σ > 0 and u² − ‖t‖² > 0,
  // value τσ − Σ log(each); with `gradient`/`hessian` (dense, (3P + 1)²) their derivatives. False
  // outside the domain. A point without friction keeps t = 0: unit curvature, no gradient there.
  bool PhaseBarrier(const Eigen::VectorXd& z, double tau, double* value, Eigen::VectorXd* gradient,
                    Eigen::MatrixXd* hessian) const {
    const Eigen::Index sv = z.size() - 1;
    const double shift = z[sv], unit = model.force_scale();
    double phi = tau * shift;
    if (gradient != nullptr) gradient->setZero(), (*gradient)[sv] = tau;
    if (hessian != nullptr) hessian->setZero();
    for (std::size_t i = 0; i < points.size(); ++i) {
      const PointData& p = points[i];
      const Eigen::Index o = static_cast<Eigen::Index>(3 * i);
      const double n = z[o + 2];
      auto linear = [&](double slack, double dn) {  // −log(slack): ∂slack/∂N = dn, ∂slack/∂σ = 1
        phi -= std::log(slack);
        if (gradient != nullptr) (*gradient)[o + 2] -= dn / slack, (*gradient)[sv] -= 1.0 / slack;
        if (hessian != nullptr) {
          const double w = 1.0 / (slack * slack);
          (*hessian)(o + 2, o + 2) += w * dn * dn;
          (*hessian)(o + 2, sv) += w * dn;
          (*hessian)(sv, o + 2) += w * dn;
          (*hessian)(sv, sv) += w;
        }
      };
      const double below = n - p.fmin / unit + shift;
      if (!(below > 0.0)) return false;
      linear(below, 1.0);
      if (std::isfinite(p.range)) {
        const double above = (p.fmin + p.range) / unit - n + shift;
        if (!(above > 0.0)) return false;
        linear(above, -1.0);
      }
      if (p.mu > 0.0) {
        const double u = p.mu * n + shift;
        const double q = u * u - z[o] * z[o] - z[o + 1] * z[o + 1];
        if (!(u > 0.0) || !(q > 0.0)) return false;
        phi -= std::log(q);
        const Eigen::Index at[4] = {o, o + 1, o + 2, sv};
        const double dq[4] = {-2.0 * z[o], -2.0 * z[o + 1], 2.0 * p.mu * u, 2.0 * u};  // ∇q
        if (gradient != nullptr)
          for (int a = 0; a < 4; ++a) (*gradient)[at[a]] -= dq[a] / q;
        if (hessian != nullptr) {
          // ∇²(−log q) = ∇q∇qᵀ/q² − ∇²q/q, ∇²q = diag(−2, −2) on t and 2(μ, 1)(μ, 1)ᵀ on (N, σ).
          for (int a = 0; a < 4; ++a)
            for (int b = 0; b < 4; ++b) (*hessian)(at[a], at[b]) += dq[a] * dq[b] / (q * q);
          (*hessian)(o, o) += 2.0 / q;
          (*hessian)(o + 1, o + 1) += 2.0 / q;
          const double weight[2] = {p.mu, 1.0};
          for (int a = 0; a < 2; ++a)
            for (int b = 0; b < 2; ++b) (*hessian)(at[2 + a], at[2 + b]) -= 2.0 * weight[a] * weight[b] / q;
        }
      } else if (hessian != nullptr) {
        (*hessian)(o, o) = 1.0;
        (*hessian)(o + 1, o + 1) = 1.0;
      }
    }
    *value = phi;
    return true;
  }

  // ECO-007: a phase-I barrier method (Boyd & Vandenberghe §11.4) for forces strictly inside the
  // cones with A f = b. From the current parameters' forces, projected onto M z = b (least norm),
  // and σ₀ = 1 + their largest violation, it minimizes τσ + barrier over z = z₀ + Z y (Z a basis of
  // M's null space, so the equations hold at every iterate), by damped Newton steps with
  // backtracking (Armijo ¼, staying in the domain), τ ← 8τ after each centering. True, with the
  // forces re-encoded (ECO-001), as soon as σ < 0: strictly feasible forces. False when the
  // equations have no solution (the projection leaves a residual), when a centred iterate has
  // σ − ν/τ > 0 (ν = Σ barrier parameters: then no σ ≤ 0 is feasible, up to rounding), or when
  // the `budget` of Newton steps runs out. *steps counts the steps taken.
  bool PhaseOne(int budget, int* steps) {
    *steps = 0;
    const Eigen::Index forces = phase_map.cols(), sv = forces;
    if (forces == 0) return false;
    const double unit = model.force_scale();
    for (std::size_t i = 0; i < points.size(); ++i)
      phase_z.segment<3>(static_cast<Eigen::Index>(3 * i)) = LocalForce(points[i], parameters.data() + 3 * i, nullptr) / unit;
    Eigen::Matrix<double, 6, 1> target;
    target << cost.force_target(), cost.moment_target();
    target /= unit;
    Eigen::Matrix<double, 6, 1> residual = target - phase_map * phase_z.head(forces);
    phase_z.head(forces).noalias() += phase_decomposition.solve(residual);
    residual = target - phase_map * phase_z.head(forces);
    if (!(residual.lpNorm<Eigen::Infinity>() <= 1e-12 * (1.0 + target.lpNorm<Eigen::Infinity>()))) return false;
    double shift = 0.0, nu = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const PointData& p = points[i];
      const Eigen::Index o = static_cast<Eigen::Index>(3 * i);
      shift = std::max(shift, p.fmin / unit - phase_z[o + 2]);
      nu += 1.0;
      if (std::isfinite(p.range)) shift = std::max(shift, phase_z[o + 2] - (p.fmin + p.range) / unit), nu += 1.0;
      if (p.mu > 0.0) shift = std::max(shift, std::hypot(phase_z[o], phase_z[o + 1]) - p.mu * phase_z[o + 2]), nu += 2.0;
    }
    phase_z[sv] = shift + 1.0;
    const Eigen::Index free = null_basis.cols();
    for (double tau = 1.0; *steps < budget; tau *= 8.0) {
      for (; *steps < budget; ++*steps) {
        double value = 0.0;
        if (!PhaseBarrier(phase_z, tau, &value, &phase_gradient, &phase_hessian)) return false;
        // Reduced Newton system over (y, σ): W = (Z 0; 0 1), (Wᵀ H W) Δ = −Wᵀ g.
        reduced_coupling.leftCols(free).noalias() = phase_hessian.topLeftCorner(forces, forces) * null_basis;
        reduced_coupling.col(free) = phase_hessian.col(sv).head(forces);
        reduced_hessian.topLeftCorner(free, free).noalias() = null_basis.transpose() * reduced_coupling.leftCols(free);
        reduced_hessian.col(free).head(free).noalias() = null_basis.transpose() * reduced_coupling.col(free);
        reduced_hessian.row(free).head(free) = reduced_hessian.col(free).head(free).transpose();
        reduced_hessian(free, free) = phase_hessian(sv, sv);
        reduced_gradient.head(free).noalias() = -(null_basis.transpose() * phase_gradient.head(forces));
        reduced_gradient[free] = -phase_gradient[sv];
        reduced_ldlt.compute(reduced_hessian);
        reduced_step = reduced_ldlt.solve(reduced_gradient);
        phase_dz.head(forces).noalias() = null_basis * reduced_step.head(free);
        phase_dz[sv] = reduced_step[free];
        const double decrement = reduced_gradient.dot(reduced_step);  // λ² = −gᵀΔ
        if (!(decrement > 1e-10)) break;                               // centred for this τ
        double size = 1.0, trial_value = 0.0;
        for (; size > 1e-14; size *= 0.5) {
          phase_trial = phase_z + size * phase_dz;
          if (PhaseBarrier(phase_trial, tau, &trial_value, nullptr, nullptr) && trial_value <= value - 0.25 * size * decrement)
            break;
        }
        if (!(size > 1e-14)) return false;
        phase_z.swap(phase_trial);
        if (phase_z[sv] < 0.0) {
          ++*steps;
          for (std::size_t i = 0; i < points.size(); ++i)
            EncodeLocalForce(i, phase_z.segment<3>(static_cast<Eigen::Index>(3 * i)) * unit);
          return true;
        }
      }
      if (phase_z[sv] - nu / tau > 0.0 || nu / tau < 1e-14) return false;
    }
    return false;
  }

  ExactConeResult Find(const Vec3& c) {
    if (!c.allFinite()) throw std::invalid_argument("com: must be a finite 3-vector");
    const auto begin = std::chrono::steady_clock::now();
    ExactConeResult result;
    const std::size_t vertices = model.num_vertices();
    result.forces.forces.assign(vertices, std::vector<Vec3>(points.size(), Vec3::Zero()));
    result.vertices.resize(vertices);
    com = c;
    for (std::size_t j = 0; j < vertices; ++j) {
      required = model.required_forces()[j];
      ExactConeVertexSolve& solve = result.vertices[j];
      std::vector<Vec3>& kept = result.forces.forces[j];
      if (points.empty()) {  // nothing to solve: balanced iff w_j = 0
        solve = CheckVertex(kept);
        continue;
      }
      cost.SetTarget(required, (c - model.origin()) / model.length_scale());
      const double share = (required.norm() > 0.0 ? required.norm() : model.force_scale()) / points.size();
      double best = std::numeric_limits<double>::infinity();
      int iterations = 0;
      // One Levenberg–Marquardt run from the current parameters; its forces are kept when they
      // pass or beat the best residual so far. True when they pass.
      auto polish = [&](int starts_tried) {
        ceres::Solver::Summary summary;
        ceres::Solve(solver, &problem, &summary);
        iterations += std::max(0, static_cast<int>(summary.iterations.size()) - 1);
        DecodeForces(&trial);
        ExactConeVertexSolve attempt = CheckVertex(trial);
        attempt.starts_tried = starts_tried;
        if (attempt.found || attempt.newton_euler_residual < best) {
          best = attempt.newton_euler_residual;
          std::copy(trial.begin(), trial.end(), kept.begin());
          solve = attempt;
        }
        return attempt.found;
      };
      for (int k = 0; k < options.starts && !solve.found; ++k) {
        Start(k);
        Center();
        for (int round = 0; round <= options.escapes; ++round) {
          if (polish(k + 1) || round == options.escapes) break;
          Escape(share);
        }
      }
      solve.starts_tried = solve.found ? solve.starts_tried : options.starts;
      if (!solve.found && options.feasibility_iterations > 0) {
        // Every start failed: the phase-I rescue from start 0 (ECO-007), then Levenberg–Marquardt.
        Start(0);
        int steps = 0;
        const bool feasible = PhaseOne(options.feasibility_iterations, &steps);
        if (feasible) polish(options.starts);
        solve.feasibility_steps = steps;
        solve.feasible_start = feasible;
      }
      solve.iterations = iterations;
      result.iterations += iterations;
    }
    result.check = model.CheckWitness(c, result.forces);
    const bool found = result.check.newton_euler_residual <= options.residual_tolerance &&
                       result.check.cone_violation <= options.cone_tolerance;
    result.status = found ? ExactConeStatus::kFound : ExactConeStatus::kNotFound;
    if (found) {
      result.message = "Forces in the exact cones balance every vertex of G.";
    } else {
      std::size_t failed = 0;
      while (failed + 1 < vertices && result.vertices[failed].found) ++failed;
      std::ostringstream why;
      why << "No forces found for vertex " << failed << " of G from " << options.starts
          << " starts (best relative Newton-Euler residual " << result.vertices[failed].newton_euler_residual
          << "); this does not prove that the CoM is not robust.";
      result.message = why.str();
    }
    result.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
    return result;
  }
};

ExactConeOracle::ExactConeOracle(RobustModel model, const ExactConeOptions& options) {
  std::string why;
  if (!options.Validate(&why)) throw std::invalid_argument(why);
  workspace_ = std::make_unique<Workspace>(std::move(model), options);
}
ExactConeOracle::~ExactConeOracle() = default;
ExactConeOracle::ExactConeOracle(ExactConeOracle&&) noexcept = default;
ExactConeOracle& ExactConeOracle::operator=(ExactConeOracle&&) noexcept = default;

const RobustModel& ExactConeOracle::model() const { return workspace_->model; }
const ExactConeOptions& ExactConeOracle::options() const { return workspace_->options; }
ExactConeResult ExactConeOracle::Find(const Vec3& com) { return workspace_->Find(com); }

ExactConeResult FindExactConeForces(const RobustModel& model, const Vec3& com, const ExactConeOptions& options) {
  if (!com.allFinite()) throw std::invalid_argument("com: must be a finite 3-vector");
  std::string why;
  if (!options.Validate(&why)) {
    ExactConeResult result;
    result.status = ExactConeStatus::kInvalidOptions;
    result.message = why;
    return result;
  }
  return ExactConeOracle(model, options).Find(com);
}

}  // namespace polystance
