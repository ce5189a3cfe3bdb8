#include "polystance/mpc/receding_horizon.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "polystance/mpc/com_model.h"

namespace polystance::mpc {
namespace {

std::vector<Vec3> DefaultCentres(const std::vector<StanceConstraints>& stances, std::vector<Vec3> centres) {
  if (!centres.empty()) {
    if (centres.size() != stances.size()) throw std::invalid_argument("centres: one per stance expected");
    for (const Vec3& c : centres) {
      if (!c.allFinite()) throw std::invalid_argument("centres: not finite");
    }
    return centres;
  }
  for (std::size_t i = 0; i < stances.size(); ++i) {
    std::vector<Vec3> v = stances[i].p_vertices;
    if (v.empty()) v = PolyhedronVertices(stances[i].h_p, stances[i].b_p);
    if (v.empty()) {
      throw std::invalid_argument("centres: stance " + std::to_string(i) + " is unbounded or empty; give its centre");
    }
    Vec3 mean = Vec3::Zero();
    for (const Vec3& p : v) mean += p;
    centres.push_back(mean / static_cast<double>(v.size()));
  }
  return centres;
}

double Violation(const StanceConstraints& s, const Vec3& c) {
  double v = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < s.h_p.rows(); ++i) v = std::max(v, (s.h_p.row(i).dot(c) - s.b_p[i]) / s.h_p.row(i).norm());
  return v;
}

}  // namespace

std::string ToString(TargetPolicy policy) {
  switch (policy) {
    case TargetPolicy::kWindowCentre: return "window_centre";
    case TargetPolicy::kFinalTarget: return "final_target";
    case TargetPolicy::kNextCentre: return "next_centre";
  }
  return "unknown";
}

std::string ToString(ClosedLoopStatus status) {
  switch (status) {
    case ClosedLoopStatus::kReachedLastStance: return "reached_last_stance";
    case ClosedLoopStatus::kMpcFailed: return "mpc_failed";
    case ClosedLoopStatus::kTimeout: return "timeout";
    case ClosedLoopStatus::kInvalidOptions: return "invalid_options";
    case ClosedLoopStatus::kNotRun: return "not_run";
  }
  return "unknown";
}

RecedingHorizon::RecedingHorizon(std::vector<StanceConstraints> stances, const MpcOptions& options,
                                 const Vec3& final_target, TargetPolicy policy, std::vector<Vec3> centres)
    : solver_(stances, options), final_target_(final_target), policy_(policy),
      centres_(DefaultCentres(solver_.stances(), std::move(centres))) {
  if (!final_target.allFinite()) throw std::invalid_argument("final_target: not finite");
}

Vec3 RecedingHorizon::TargetFor(int start_stance) const {
  const int last = static_cast<int>(centres_.size()) - 1;
  if (policy_ == TargetPolicy::kFinalTarget) return final_target_;
  if (policy_ == TargetPolicy::kNextCentre) return start_stance + 1 >= last ? final_target_ : centres_[start_stance + 1];
  const int window_end = start_stance + solver_.options().lookahead;
  return window_end >= last ? final_target_ : centres_[window_end];
}

const MpcCommand& RecedingHorizon::Step(const ComState& x0, int start_stance, int earliest_switch) {
  MpcCommand& c = command_;
  c.target = TargetFor(start_stance);
  const MpcResult& r = solver_.Solve(x0, start_stance, c.target, earliest_switch);
  const MpcOptions& o = solver_.options();
  c.status = r.status;
  c.message = r.message;
  c.timings = r.timings;
  c.time_ms = r.time_ms;
  c.switch_times.assign(o.lookahead, std::numeric_limits<double>::infinity());
  if (r.status == MpcStatus::kOk) {
    c.next.c = r.trajectory[1].c;
    c.next.cd = r.trajectory[1].cd;
    c.next.cdd = r.trajectory[1].cdd;
    c.jerk = r.trajectory[0].jerk;
    for (int j = 0; j < o.lookahead; ++j) {
      if (r.timings.tau[j] < o.horizon) c.switch_times[j] = (r.timings.tau[j] + 1) * o.dt;
    }
  } else {
    c.next = x0;
    c.jerk.setZero();
  }
  return c;
}

bool ClosedLoopOptions::Validate(std::string* why) const {
  auto fail = [&](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(control_dt)) return fail("control_dt: must be finite and > 0");
  if (!positive(mpc_period) || mpc_period < control_dt) return fail("mpc_period: must be >= control_dt");
  const double ratio = mpc_period / control_dt;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) return fail("mpc_period: must be a multiple of control_dt");
  if (!positive(max_time)) return fail("max_time: must be finite and > 0");
  if (!(min_swing_time >= 0.0) || !std::isfinite(min_swing_time)) return fail("min_swing_time: must be >= 0");
  if (!(inside_margin >= 0.0) || !std::isfinite(inside_margin)) return fail("inside_margin: must be >= 0");
  if (!positive(settle_speed)) return fail("settle_speed: must be finite and > 0");
  return true;
}

std::string ClosedLoopResult::BriefReport() const {
  std::ostringstream s;
  s << ToString(status) << ": " << (samples.empty() ? 0.0 : samples.back().t) << " s, "
    << switch_times.size() << " switches, " << mpc_cycles << " MPC cycles (" << mpc_failures << " without plan), "
    << qp_solves << " QPs, MPC mean " << mean_mpc_ms << " ms / max " << max_mpc_ms
    << " ms, max polyhedron violation " << max_violation << " m";
  if (!message.empty()) s << "; " << message;
  return s.str();
}

ClosedLoopResult RunClosedLoop(RecedingHorizon& mpc, const std::vector<StanceAction>& actions, const ComState& x0,
                               const ClosedLoopOptions& options) {
  ClosedLoopResult out;
  std::string why;
  if (!options.Validate(&why)) {
    out.status = ClosedLoopStatus::kInvalidOptions;
    out.message = why;
    return out;
  }
  const std::vector<StanceConstraints>& stances = mpc.solver().stances();
  const int num_stances = static_cast<int>(stances.size());
  if (static_cast<int>(actions.size()) != num_stances) {
    throw std::invalid_argument("actions: one per stance expected");
  }
  const MpcOptions& mo = mpc.solver().options();
  const int K = mo.horizon;
  const double dt = mo.dt, h = options.control_dt;
  const Mat9 a = TransitionMatrix(h);
  const Mat93 b = InputMatrix(h);
  const long steps_per_mpc = std::lround(options.mpc_period / h);
  const long max_steps = static_cast<long>(std::ceil(options.max_time / h));

  Vec9 x = StackState(x0.c, x0.cd, x0.cdd);
  int stance = 0;
  double t = 0.0;
  // The plan being followed: jerks u_0..u_{K−1} from plan_t0.
  std::vector<Vec3> plan_jerks(K, Vec3::Zero());
  bool has_plan = false;
  double plan_t0 = 0.0;
  // End-effector motion toward the next stance (kAdd): starts on entering the stance, lasts the
  // time the first plan in this stance gives it (at least min_swing_time).
  double swing_start = 0.0;
  double swing_end = std::numeric_limits<double>::infinity();
  bool swing_timed = false;
  long next_mpc_step = 0;
  double mpc_ms_total = 0.0;
  out.samples.reserve(static_cast<std::size_t>(std::min(max_steps, 200000L)) + 1);

  for (long step = 0; step <= max_steps; ++step) {
    const bool next_is_add = stance + 1 < num_stances && actions[stance + 1] == StanceAction::kAdd;
    if (step >= next_mpc_step) {
      ComState now;
      now.c = x.segment<3>(0);
      now.cd = x.segment<3>(3);
      now.cdd = x.segment<3>(6);
      int earliest = 0;
      if (next_is_add && swing_timed && t < swing_end) {
        earliest = std::clamp(static_cast<int>(std::ceil((swing_end - t) / dt - 1e-9)) - 1, 0, K);
      }
      const MpcCommand& cmd = mpc.Step(now, stance, earliest);
      ++out.mpc_cycles;
      out.qp_solves += mpc.solver().result().qp_solves;
      mpc_ms_total += cmd.time_ms;
      out.max_mpc_ms = std::max(out.max_mpc_ms, cmd.time_ms);
      if (cmd.status == MpcStatus::kOk) {
        const MpcResult& r = mpc.solver().result();
        for (int k = 0; k < K; ++k) plan_jerks[k] = r.trajectory[k].jerk;
        has_plan = true;
        plan_t0 = t;
        if (next_is_add && !swing_timed) {
          swing_end = swing_start + std::max(options.min_swing_time, cmd.switch_times.empty() ? 0.0 : std::min(cmd.switch_times[0], K * dt));
          swing_timed = true;
        }
      } else {
        ++out.mpc_failures;
        if (!has_plan) {
          out.status = ClosedLoopStatus::kMpcFailed;
          out.message = "t = " + std::to_string(t) + " s, stance " + std::to_string(stance) + ": " + cmd.message;
          break;
        }
      }
      next_mpc_step = step + steps_per_mpc;
    }
    const int k = static_cast<int>(std::floor((t - plan_t0) / dt + 1e-9));
    const Vec3 jerk = (k >= 0 && k < K) ? plan_jerks[k] : Vec3::Zero();
    ClosedLoopSample sample;
    sample.t = t;
    sample.x.c = x.segment<3>(0);
    sample.x.cd = x.segment<3>(3);
    sample.x.cdd = x.segment<3>(6);
    sample.jerk = jerk;
    sample.stance = stance;
    out.samples.push_back(sample);
    out.max_violation = std::max(out.max_violation, Violation(stances[stance], sample.x.c));
    if (stance == num_stances - 1 && sample.x.cd.norm() < options.settle_speed) {
      out.status = ClosedLoopStatus::kReachedLastStance;
      break;
    }
    if (step == max_steps) {
      out.status = ClosedLoopStatus::kTimeout;
      out.message = "stance " + std::to_string(stance) + " of " + std::to_string(num_stances - 1) + " at t = " +
                    std::to_string(t) + " s";
      break;
    }
    // Jerk integrated at the control rate.
    x = a * x + b * jerk;
    t = (step + 1) * h;
    // FSM ([paper] §IV): remove when inside the next polyhedron; add when inside and the
    // end-effector motion, timed from the MPC, is done.
    if (stance + 1 < num_stances) {
      const bool inside_next = Violation(stances[stance + 1], x.segment<3>(0)) <= options.inside_margin;
      const bool swing_done = !next_is_add || (swing_timed && t >= swing_end);
      if (inside_next && swing_done) {
        ++stance;
        out.switch_times.push_back(t);
        swing_start = t;
        swing_timed = false;
        swing_end = std::numeric_limits<double>::infinity();
        next_mpc_step = step + 1;  // re-plan at once from the new stance
      }
    }
  }
  out.mean_mpc_ms = out.mpc_cycles ? mpc_ms_total / out.mpc_cycles : 0.0;
  return out;
}

}  // namespace polystance::mpc
