#include "polystance/mpc/trajectory_checker.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace polystance::mpc {
namespace {

std::string Fmt(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

}  // namespace

std::string TrajectoryCheck::Report() const {
  if (ok) return "ok";
  std::string s;
  for (const std::string& f : failures) s += f + "\n";
  return s;
}

double TrajectoryCost(const std::vector<TrajectoryPoint>& trajectory, const Vec3& target,
                      double state_weight, double jerk_weight) {
  double cost = 0.0;
  for (std::size_t k = 0; k < trajectory.size(); ++k) {
    const TrajectoryPoint& p = trajectory[k];
    if (k > 0) cost += state_weight * ((p.c - target).squaredNorm() + p.cd.squaredNorm() + p.cdd.squaredNorm());
    if (k + 1 < trajectory.size()) cost += jerk_weight * p.jerk.squaredNorm();
  }
  return cost;
}

TrajectoryCheck CheckTrajectory(const std::vector<StanceConstraints>& stances, const MpcOptions& options,
                                const ComState& x0, int start_stance, const Vec3& target,
                                const MpcResult& result, const CheckTolerances& tol) {
  TrajectoryCheck out;
  auto fail = [&](const std::string& f) { out.failures.push_back(f); };
  const int horizon = options.horizon;
  const double dt = options.dt;
  if (result.status != MpcStatus::kOk) fail("status is " + ToString(result.status) + ", not ok");
  if (static_cast<int>(result.trajectory.size()) != horizon + 1) {
    fail("trajectory has " + std::to_string(result.trajectory.size()) + " points, expected K + 1 = " +
         std::to_string(horizon + 1));
    return out;
  }
  std::string why;
  if (!IsValidTiming(result.timings, horizon, &why)) fail("timings " + result.timings.ToString() + ": " + why);
  if (result.timings.size != options.lookahead) fail("timings: size differs from the lookahead");

  // Re-integration from x0 by the closed-form polynomial of a constant jerk over dt.
  Vec3 c = x0.c, cd = x0.cd, cdd = x0.cdd;
  for (int k = 0; k <= horizon; ++k) {
    const TrajectoryPoint& p = result.trajectory[k];
    if (std::abs(p.t - k * dt) > 1e-12 * (1.0 + k * dt)) fail("k = " + std::to_string(k) + ": t = " + Fmt(p.t));
    const double err = std::max({(p.c - c).cwiseAbs().maxCoeff() / (1.0 + c.cwiseAbs().maxCoeff()),
                                 (p.cd - cd).cwiseAbs().maxCoeff() / (1.0 + cd.cwiseAbs().maxCoeff()),
                                 (p.cdd - cdd).cwiseAbs().maxCoeff() / (1.0 + cdd.cwiseAbs().maxCoeff())});
    out.max_state_error = std::max(out.max_state_error, err);
    if (!(err <= tol.state)) fail("k = " + std::to_string(k) + ": state differs from the jerk integration by " + Fmt(err));
    const int expected_stance = start_stance + result.timings.StanceOffset(k);
    if (p.stance != expected_stance) {
      fail("k = " + std::to_string(k) + ": stance " + std::to_string(p.stance) + ", timings give " +
           std::to_string(expected_stance));
    }
    if (p.stance < 0 || p.stance >= static_cast<int>(stances.size())) {
      fail("k = " + std::to_string(k) + ": stance " + std::to_string(p.stance) + " does not exist");
    } else {
      const StanceConstraints& s = stances[p.stance];
      auto check = [&](const RowMatrix3& h, const Eigen::VectorXd& b, const Vec3& x, const char* what, bool equality) {
        for (int i = 0; i < h.rows(); ++i) {
          const double scale = h.row(i).norm();
          double v = (h.row(i).dot(x) - b[i]) / scale;
          if (equality) v = std::abs(v);
          out.max_violation = std::max(out.max_violation, v);
          if (!(v <= tol.constraint)) {
            fail("k = " + std::to_string(k) + ": " + what + " row " + std::to_string(i) + " violated by " + Fmt(v));
          }
        }
      };
      // The constraints are checked on the re-integrated state, so they bind the jerks themselves.
      check(s.h_p, s.b_p, c, "h_p", false);
      check(s.h_g, s.b_g, cdd, "h_g", false);
      check(s.a_eq_g, s.b_eq_g, cdd, "a_eq_g", true);
    }
    if (k < horizon) {
      const Vec3& j = p.jerk;
      const Vec3 c_next = c + dt * cd + dt * dt / 2.0 * cdd + dt * dt * dt / 6.0 * j;
      const Vec3 cd_next = cd + dt * cdd + dt * dt / 2.0 * j;
      const Vec3 cdd_next = cdd + dt * j;
      c = c_next;
      cd = cd_next;
      cdd = cdd_next;
    } else if (p.jerk.cwiseAbs().maxCoeff() != 0.0) {
      fail("k = K: jerk must be zero (no input after the horizon)");
    }
  }
  out.recomputed_cost = TrajectoryCost(result.trajectory, target, options.state_weight, options.jerk_weight);
  if (!(std::abs(out.recomputed_cost - result.cost) <= tol.cost_relative * (1.0 + out.recomputed_cost))) {
    fail("cost " + Fmt(result.cost) + " differs from the recomputed " + Fmt(out.recomputed_cost));
  }
  out.ok = out.failures.empty();
  return out;
}

}  // namespace polystance::mpc
