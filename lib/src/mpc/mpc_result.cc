#include "polystance/mpc/mpc_result.h"

#include <cmath>
#include <sstream>

namespace polystance::mpc {

std::string ToString(TimingSearch search) {
  switch (search) {
    case TimingSearch::kMintim: return "mintim";
    case TimingSearch::kExhaustive: return "exhaustive";
    case TimingSearch::kFast: return "fast";
  }
  return "unknown";
}

std::string ToString(QpFormulation formulation) {
  switch (formulation) {
    case QpFormulation::kSparse: return "sparse";
    case QpFormulation::kCondensed: return "condensed";
  }
  return "unknown";
}

std::string ToString(MpcStatus status) {
  switch (status) {
    case MpcStatus::kOk: return "ok";
    case MpcStatus::kInfeasible: return "infeasible";
    case MpcStatus::kNumericalFailure: return "numerical_failure";
    case MpcStatus::kInvalidOptions: return "invalid_options";
    case MpcStatus::kNotRun: return "not_run";
  }
  return "unknown";
}

std::string ToString(QpBackend backend) {
  switch (backend) {
    case QpBackend::kInteriorPoint: return "interior_point";
    case QpBackend::kActiveSet: return "active_set";
    case QpBackend::kActiveSetLazy: return "active_set_lazy";
  }
  return "unknown";
}

bool ParseTimingSearch(const std::string& text, TimingSearch* search) {
  for (TimingSearch s : {TimingSearch::kMintim, TimingSearch::kExhaustive, TimingSearch::kFast}) {
    if (text == ToString(s)) {
      *search = s;
      return true;
    }
  }
  return false;
}

MpcOptions MpcOptions::FromSettings(const MpcSettings& settings) {
  MpcOptions o;
  o.dt = settings.dt;
  o.horizon = settings.horizon;
  o.lookahead = settings.lookahead;
  o.state_weight = settings.state_weight;
  o.jerk_weight = settings.jerk_weight;
  return o;
}

bool MpcOptions::Validate(std::string* why) const {
  auto fail = [&](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(dt)) return fail("dt: must be finite and > 0");
  if (horizon < 1) return fail("horizon: must be >= 1");
  if (lookahead < 0 || lookahead > kMaxLookahead) {
    return fail("lookahead: must be in 0.." + std::to_string(kMaxLookahead));
  }
  if (!positive(state_weight)) return fail("state_weight: must be finite and > 0");
  if (!positive(jerk_weight)) return fail("jerk_weight: must be finite and > 0 (strict convexity)");
  if (!positive(start_tolerance)) return fail("start_tolerance: must be finite and > 0");
  if (!positive(prune_tolerance)) return fail("prune_tolerance: must be finite and > 0");
  if (!positive(qp_tolerance)) return fail("qp_tolerance: must be finite and > 0");
  if (backend == QpBackend::kActiveSetLazy && formulation != QpFormulation::kCondensed) {
    return fail("backend: active_set_lazy needs the condensed formulation");
  }
  return true;
}

std::string MpcResult::BriefReport() const {
  std::ostringstream s;
  s << ToString(status) << ": ";
  if (status == MpcStatus::kOk) s << "timings " << timings.ToString() << ", cost " << cost << ", ";
  else s << message << "; ";
  s << qp_solves << " QPs (" << qp_infeasible << " infeasible";
  if (relaxations) s << ", " << relaxations << " relaxations";
  s << ") in " << time_ms << " ms";
  return s.str();
}

}  // namespace polystance::mpc
