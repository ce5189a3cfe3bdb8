// Exact verification of a robust-polyhedron result (spec/stability_exact.md VER-001…VER-007): one
// ExactLp over the stance's support LP answers every vertex (c' fixed exactly at (v − o)/L, zero
// objective: exact feasibility) and every halfspace (c' in the exact box, objective −n: exact
// support value); the containment pairs are decided by a filtered exact sign test.
#include "polystance/stability_exact/polyhedron_verifier.h"

#include <CGAL/Gmpq.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "polystance/stability/robust_lp.h"
#include "stability_exact/exact_robust_lp.h"

namespace polystance {
namespace {

using Q = CGAL::Gmpq;
using Clock = std::chrono::steady_clock;

std::string Text(const Q& q) {
  std::ostringstream out;
  out << q.numerator();
  if (q.denominator() != 1) out << "/" << q.denominator();
  return out.str();
}

std::string Number(double x) {
  std::ostringstream out;
  out.precision(17);
  out << x;
  return out.str();
}

std::string Vector3Text(const Vec3& v) {
  std::ostringstream out;
  out.precision(17);
  out << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return out.str();
}

// Exact nᵀv − b for doubles n, v, b.
Q ExactExcess(const Vec3& n, const Vec3& v, double b) {
  return Q(n.x()) * Q(v.x()) + Q(n.y()) * Q(v.y()) + Q(n.z()) * Q(v.z()) - Q(b);
}

// Sign of nᵀv − b: the double value decides when it is beyond its rounding error bound
// γ_4 Σ|terms| (γ_4 = 4u/(1 − 4u) < 1e−15 for four roundings); otherwise the exact value.
int ExcessSign(const Vec3& n, const Vec3& v, double b) {
  const double value = n.dot(v) - b;
  const double bound = 1e-15 * (n.cwiseAbs().dot(v.cwiseAbs()) + std::abs(b));
  if (value > bound) return 1;
  if (value < -bound) return -1;
  const Q exact = ExactExcess(n, v, b);
  return exact.sign() == CGAL::POSITIVE ? 1 : (exact.sign() == CGAL::NEGATIVE ? -1 : 0);
}

void Count(const ExactLpResult& r, PolyhedronVerification* out) {
  ++out->exact_lps;
  out->fast_certified += r.certified ? 1 : 0;
  out->fallbacks += r.fallback_used ? 1 : 0;
}

// One failure with its exact excess (VER-005).
VerificationFailure& AddFailure(PolyhedronVerification* out, VerificationFailureKind kind, int vertex, int halfspace, const Q& excess,
                std::string detail) {
  VerificationFailure f;
  f.kind = kind;
  f.vertex = vertex;
  f.halfspace = halfspace;
  f.excess = Text(excess);
  f.excess_value = CGAL::to_double(excess);
  f.detail = std::move(detail);
  out->failures.push_back(std::move(f));
  return out->failures.back();
}

// The exact box bounds of c': (box − o)/L, exactly.
void SetExactBox(const RobustModel& model, ExactLp* lp) {
  for (int k = 0; k < 3; ++k)
    lp->SetScaledBounds(k, model.box().min()[k], model.box().max()[k], model.origin()[k], model.length_scale());
}

// h(n) = nᵀo + L·max nᵀc' from an optimal support LP with objective −n on c' (VER-003).
Q SupportValue(const RobustModel& model, const Vec3& n, const ExactLpResult& r) {
  const Vec3& o = model.origin();
  return Q(n.x()) * Q(o.x()) + Q(n.y()) * Q(o.y()) + Q(n.z()) * Q(o.z()) - Q(model.length_scale()) * Q(r.objective);
}

// VER-010: the support LP with the exact box and every generator weight λ' ≤ force_bound, i.e.
// every weight ≤ force_bound·F newtons. Built only when a check fails.
ExactLp BoundedForceLp(const RobustModel& model, const VerifierOptions& options) {
  internal::ExactLpData data = internal::ExactRobustLpData(model, RobustLpKind::kSupport);
  const RobustLpLayout layout = LayoutOf(model, RobustLpKind::kSupport);
  const Eigen::Index begin = layout.lambda_begin, count = layout.slack_begin - layout.lambda_begin;
  data.exact.upper.segment(begin, count).setConstant(Q(options.force_bound));
  data.floating.upper.segment(begin, count).setConstant(options.force_bound);
  data.extended.upper.segment(begin, count).setConstant(options.force_bound);
  return ExactLp(data, options.exact, options.lp);
}

std::string ForceBoundText(const RobustModel& model, const VerifierOptions& options) {
  return "every generator weight ≤ " + Number(options.force_bound) + "·F (F = " + Number(model.force_scale()) + " N)";
}

// f_ji = F Σ_k λ'_jik g_ik exactly, from the exact LP point.
VertexEvidence Evidence(const RobustModel& model, int vertex, const ExactLpResult& r) {
  const RobustLpLayout layout = LayoutOf(model, RobustLpKind::kSupport);
  const std::size_t v = model.num_vertices(), p = model.num_points();
  const int k = model.friction_sides();
  const Q force(model.force_scale());
  VertexEvidence e;
  e.vertex = vertex;
  e.forces.assign(v, std::vector<std::array<std::string, 3>>(p));
  e.witness.forces.assign(v, std::vector<Vec3>(p, Vec3::Zero()));
  for (std::size_t j = 0; j < v; ++j) {
    for (std::size_t i = 0; i < p; ++i) {
      Q f[3] = {Q(0), Q(0), Q(0)};
      for (int g = 0; g < k; ++g) {
        const std::size_t col = static_cast<std::size_t>(layout.lambda_begin) + (j * p + i) * k + g;
        if (r.x[col] == "0") continue;
        const Q weight(r.x[col]);
        const Vec3 gen = model.Generator(i, g);
        for (int a = 0; a < 3; ++a) f[a] += weight * Q(gen[a]);
      }
      for (int a = 0; a < 3; ++a) {
        f[a] *= force;
        e.forces[j][i][a] = Text(f[a]);
        e.witness.forces[j][i][a] = CGAL::to_double(f[a]);
      }
    }
  }
  return e;
}

void Finish(Clock::time_point start, PolyhedronVerification* out) {
  out->certified = out->failures.empty();
  std::ostringstream m;
  if (out->certified) {
    m << "certified: " << out->checked_vertices << " inner vertices robust, " << out->checked_halfspaces
      << " outer halfspaces valid, " << out->containment_pairs << " containment pairs hold exactly";
  } else {
    m << out->failures.size() << " failure(s); first: " << ToString(out->failures.front().kind) << " — "
      << out->failures.front().detail;
  }
  out->message = m.str();
  out->time_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

bool InvalidOptions(const VerifierOptions& options, PolyhedronVerification* out) {
  std::string why;
  if (options.Validate(&why)) return false;
  out->certified = false;
  out->message = "invalid options: " + why;
  return true;
}

}  // namespace

const char* ToString(VerificationFailureKind kind) {
  switch (kind) {
    case VerificationFailureKind::kVertexOutsideBox: return "vertex_outside_box";
    case VerificationFailureKind::kVertexNotRobust: return "vertex_not_robust";
    case VerificationFailureKind::kHalfspaceInvalid: return "halfspace_invalid";
    case VerificationFailureKind::kNotContained: return "not_contained";
    case VerificationFailureKind::kNotEmpty: return "not_empty";
    case VerificationFailureKind::kEmptySet: return "empty_set";
    case VerificationFailureKind::kInvalidHalfspace: return "invalid_halfspace";
    case VerificationFailureKind::kExactSolveFailed: return "exact_solve_failed";
  }
  return "unknown";
}

bool VerifierOptions::Validate(std::string* why) const {
  std::string reason;
  if (!exact.Validate(&reason)) {
    if (why) *why = "exact: " + reason;
    return false;
  }
  if (!lp.Validate(&reason)) {
    if (why) *why = "lp: " + reason;
    return false;
  }
  if (!(std::isfinite(force_bound) && force_bound >= 0.0)) {
    if (why) *why = "force_bound: must be finite and >= 0, got " + Number(force_bound);
    return false;
  }
  if (why) why->clear();
  return true;
}

std::string PolyhedronVerification::BriefReport() const {
  std::ostringstream out;
  out << (certified ? "certified" : "not certified") << " (" << message << "); " << exact_lps << " exact LPs, "
      << fast_certified << " fast-certified, " << fallbacks << " fallbacks, " << box_implied_halfspaces
      << " halfspaces implied by the box, " << time_ms << " ms";
  return out.str();
}

PolyhedronVerification VerifyPolyhedron(const RobustModel& model, const std::vector<Vec3>& inner_vertices,
                                        const std::vector<OuterHalfspace>& outer_halfspaces,
                                        const VerifierOptions& options) {
  const auto start = Clock::now();
  for (std::size_t i = 0; i < inner_vertices.size(); ++i)
    if (!inner_vertices[i].allFinite())
      throw std::invalid_argument("inner_vertices: vertex " + std::to_string(i) + " is not finite");
  PolyhedronVerification out;
  if (InvalidOptions(options, &out)) return out;
  auto fail = [&](VerificationFailureKind kind, int vertex, int halfspace, const Q& excess,
                  std::string detail) -> VerificationFailure& {
    return AddFailure(&out, kind, vertex, halfspace, excess, std::move(detail));
  };
  ExactLp lp(internal::ExactRobustLpData(model, RobustLpKind::kSupport), options.exact, options.lp);
  std::optional<ExactLp> bounded;  // VER-010, built at the first invalid halfspace
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(lp.cols());
  const Vec3& origin = model.origin();
  const double length = model.length_scale();
  const ComBox& box = model.box();

  // VER-002: v in the box, and the LP feasible at c' = (v − o)/L exactly (objective 0).
  lp.SetObjective(zero);
  for (std::size_t iv = 0; iv < inner_vertices.size(); ++iv) {
    const int index = static_cast<int>(iv);
    const Vec3& v = inner_vertices[iv];
    ++out.checked_vertices;
    for (int k = 0; k < 3; ++k) {
      if (v[k] < box.min()[k] || v[k] > box.max()[k]) {
        const Q excess = v[k] < box.min()[k] ? Q(box.min()[k]) - Q(v[k]) : Q(v[k]) - Q(box.max()[k]);
        fail(VerificationFailureKind::kVertexOutsideBox, index, -1, excess,
             "inner vertex " + std::to_string(iv) + " " + Vector3Text(v) + " is outside the CoM box in " +
                 "xyz"[k] + " by " + Text(excess));
      }
    }
    for (int k = 0; k < 3; ++k) lp.SetScaledBounds(k, v[k], v[k], origin[k], length);
    const ExactLpResult r = lp.Solve();
    Count(r, &out);
    if (r.status == LpStatus::kOptimal) {
      if (options.keep_evidence) {
        VertexEvidence e = Evidence(model, index, r);
        e.check = model.CheckWitness(v, e.witness);
        out.vertex_evidence.push_back(std::move(e));
      }
    } else if (r.status == LpStatus::kInfeasible) {
      fail(VerificationFailureKind::kVertexNotRobust, index, -1, Q(r.farkas_gap),
           "inner vertex " + std::to_string(iv) + " " + Vector3Text(v) +
               " is not robust: the exact LP at c' = (v − o)/L is infeasible, Farkas gap " + r.farkas_gap);
    } else {
      fail(VerificationFailureKind::kExactSolveFailed, index, -1, Q(0),
           "inner vertex " + std::to_string(iv) + ": " + r.message);
    }
  }

  // VER-003: h(n) = max nᵀc over S ≤ b, with h = nᵀo + L·max nᵀc' exactly.
  SetExactBox(model, &lp);
  for (std::size_t ih = 0; ih < outer_halfspaces.size(); ++ih) {
    const int index = static_cast<int>(ih);
    const OuterHalfspace& h = outer_halfspaces[ih];
    ++out.checked_halfspaces;
    const std::string name = "outer halfspace " + std::to_string(ih) + " " + Vector3Text(h.normal) + "ᵀc ≤ " + Number(h.offset);
    if (!h.normal.allFinite() || !std::isfinite(h.offset) || h.normal.isZero(0.0)) {
      fail(VerificationFailureKind::kInvalidHalfspace, -1, index, Q(0), name + ": zero or non-finite data");
      continue;
    }
    HalfspaceEvidence e;
    e.halfspace = index;
    // Implied by a box plane: n = n_k e_k and n_k·(max_k or min_k) ≤ b exactly.
    int axis = -1, nonzero = 0;
    for (int k = 0; k < 3; ++k)
      if (h.normal[k] != 0.0) axis = k, ++nonzero;
    if (nonzero == 1) {
      const double bound = h.normal[axis] > 0.0 ? box.max()[axis] : box.min()[axis];
      const Q support = Q(h.normal[axis]) * Q(bound);
      if (!(Q(h.offset) < support)) {
        ++out.box_implied_halfspaces;
        e.implied_by_box = true;
        e.support = Text(support);
        e.support_value = CGAL::to_double(support);
        e.slack = Text(Q(h.offset) - support);
        if (options.keep_evidence) out.halfspace_evidence.push_back(std::move(e));
        continue;
      }
    }
    Eigen::VectorXd objective = zero;
    objective.head<3>() = -h.normal;
    lp.SetObjective(objective);
    const ExactLpResult r = lp.Solve();
    Count(r, &out);
    if (r.status == LpStatus::kInfeasible) {
      e.empty = true;  // every halfspace is valid for the empty set
    } else if (r.status == LpStatus::kOptimal) {
      const Q support = SupportValue(model, h.normal, r);
      const Q slack = Q(h.offset) - support;
      e.support = Text(support);
      e.support_value = CGAL::to_double(support);
      e.slack = Text(slack);
      if (slack.sign() == CGAL::NEGATIVE) {
        std::string detail = name + " is invalid: the exact max over P ∩ box is " + Text(support) + " ≈ " +
                             Number(e.support_value) + ", above the offset by " + Text(-slack);
        // VER-010: does the halfspace hold for bounded forces?
        bool beyond = false;
        if (options.force_bound > 0.0) {
          if (!bounded) bounded.emplace(BoundedForceLp(model, options));
          bounded->SetObjective(objective);
          const ExactLpResult rb = bounded->Solve();
          Count(rb, &out);
          if (rb.status == LpStatus::kInfeasible) {
            beyond = true;
            detail += "; with " + ForceBoundText(model, options) + " S is empty: only larger forces reach beyond it";
          } else if (rb.status == LpStatus::kOptimal) {
            const Q bounded_support = SupportValue(model, h.normal, rb);
            beyond = !(Q(h.offset) < bounded_support);
            detail += "; with " + ForceBoundText(model, options) + " the exact max is ≈ " +
                      Number(CGAL::to_double(bounded_support)) +
                      (beyond ? ", within the offset: only larger forces reach beyond it" : ", still above the offset");
          }
        }
        fail(VerificationFailureKind::kHalfspaceInvalid, -1, index, -slack, std::move(detail)).beyond_force_bound = beyond;
      }
    } else {
      fail(VerificationFailureKind::kExactSolveFailed, -1, index, Q(0), name + ": " + r.message);
      continue;
    }
    if (options.keep_evidence) out.halfspace_evidence.push_back(std::move(e));
  }

  // VER-004: inner ⊆ outer ⇔ every inner vertex satisfies every outer halfspace.
  for (std::size_t ih = 0; ih < outer_halfspaces.size(); ++ih) {
    const OuterHalfspace& h = outer_halfspaces[ih];
    if (!h.normal.allFinite() || !std::isfinite(h.offset)) continue;
    for (std::size_t iv = 0; iv < inner_vertices.size(); ++iv) {
      ++out.containment_pairs;
      if (ExcessSign(h.normal, inner_vertices[iv], h.offset) <= 0) continue;
      const Q excess = ExactExcess(h.normal, inner_vertices[iv], h.offset);
      fail(VerificationFailureKind::kNotContained, static_cast<int>(iv), static_cast<int>(ih), excess,
           "inner vertex " + std::to_string(iv) + " " + Vector3Text(inner_vertices[iv]) +
               " violates outer halfspace " + std::to_string(ih) + " by nᵀv − b = " + Text(excess));
    }
  }
  Finish(start, &out);
  return out;
}

namespace {

// Whether S = P ∩ box is empty, exactly: the support LP with the exact box and a zero objective
// (VER-006, VER-008). Infeasible ⇒ *gap is the exact Farkas gap; feasible ⇒ point is a c ∈ S.
// Returns false, with a kExactSolveFailed failure in *out, when the exact simplex gives no verdict.
bool DecideEmptiness(const RobustModel& model, const VerifierOptions& options, PolyhedronVerification* out,
                     bool* empty, std::string* gap, std::array<Q, 3>* point) {
  ExactLp lp(internal::ExactRobustLpData(model, RobustLpKind::kSupport), options.exact, options.lp);
  SetExactBox(model, &lp);
  lp.SetObjective(Eigen::VectorXd::Zero(lp.cols()));
  const ExactLpResult r = lp.Solve();
  Count(r, out);
  if (r.status == LpStatus::kInfeasible || r.status == LpStatus::kOptimal) {
    *empty = r.status == LpStatus::kInfeasible;
    if (*empty) {
      *gap = r.farkas_gap;
    } else {
      for (int k = 0; k < 3; ++k) (*point)[k] = Q(model.origin()[k]) + Q(model.length_scale()) * Q(r.x[k]);
    }
    return true;
  }
  AddFailure(out, VerificationFailureKind::kExactSolveFailed, -1, -1, Q(0), "emptiness: " + r.message);
  return false;
}

std::string PointText(const std::array<Q, 3>& c) {
  std::ostringstream out;
  out.precision(17);
  out << "(" << CGAL::to_double(c[0]) << ", " << CGAL::to_double(c[1]) << ", " << CGAL::to_double(c[2]) << ")";
  return out.str();
}

}  // namespace

PolyhedronVerification VerifyEmptiness(const RobustModel& model, const VerifierOptions& options) {
  const auto start = Clock::now();
  PolyhedronVerification out;
  if (InvalidOptions(options, &out)) return out;
  bool empty = false;
  std::array<Q, 3> point;
  if (DecideEmptiness(model, options, &out, &empty, &out.emptiness_gap, &point) && !empty) {
    std::string detail = "claimed empty, but the exact support LP is feasible, e.g. at c ≈ " + PointText(point);
    // VER-010: is S empty for bounded forces?
    bool beyond = false;
    if (options.force_bound > 0.0) {
      ExactLp bounded = BoundedForceLp(model, options);
      bounded.SetObjective(Eigen::VectorXd::Zero(bounded.cols()));
      const ExactLpResult rb = bounded.Solve();
      Count(rb, &out);
      beyond = rb.status == LpStatus::kInfeasible;
      if (beyond) detail += "; with " + ForceBoundText(model, options) + " it is infeasible: only larger forces make S nonempty";
    }
    AddFailure(&out, VerificationFailureKind::kNotEmpty, -1, -1, Q(0), std::move(detail)).beyond_force_bound = beyond;
  }
  Finish(start, &out);
  return out;
}

PolyhedronVerification VerifyClaim(const RobustModel& model, ProjectionStatus status,
                                   const std::vector<Vec3>& inner_vertices,
                                   const std::vector<OuterHalfspace>& outer_halfspaces,
                                   const VerifierOptions& options) {
  switch (status) {
    case ProjectionStatus::kEmpty:
      return VerifyEmptiness(model, options);
    case ProjectionStatus::kOk:
    case ProjectionStatus::kIterationLimit:
    case ProjectionStatus::kDegenerate: {
      // Each of these claims S ≠ ∅. A robust inner vertex proves it; without one (a degenerate
      // result has no inner polytope) the claim needs its own proof, or it would pass vacuously.
      const auto start = Clock::now();
      PolyhedronVerification out = VerifyPolyhedron(model, inner_vertices, outer_halfspaces, options);
      if (!inner_vertices.empty() || !options.Validate(nullptr)) return out;  // invalid: nothing ran
      bool empty = false;
      std::string gap;
      std::array<Q, 3> point;
      if (DecideEmptiness(model, options, &out, &empty, &gap, &point)) {
        out.nonemptiness_checked = !empty;
        if (empty) {
          AddFailure(&out, VerificationFailureKind::kEmptySet, -1, -1, Q(gap),
                     std::string("claimed ") + ToString(status) +
                         " (a nonempty set), but the exact support LP is infeasible: S is empty, Farkas gap " + gap);
        } else {
          for (int k = 0; k < 3; ++k) {
            out.nonempty_point[k] = Text(point[k]);
            out.nonempty_point_value[k] = CGAL::to_double(point[k]);
          }
        }
      }
      Finish(start, &out);
      if (out.certified) out.message += "; S is nonempty, e.g. c = " + PointText(point) + " exactly robust";
      return out;
    }
    default: {
      PolyhedronVerification out;
      out.message = std::string("nothing to verify: status ") + ToString(status) + " claims no polyhedron";
      return out;
    }
  }
}

PolyhedronVerification VerifyRobustPolyhedron(const Scenario& scenario, std::size_t stance_index,
                                              const RobustPolyhedron& result, const VerifierOptions& options) {
  const RobustModel model(scenario, scenario.stances.at(stance_index));
  std::vector<Vec3> vertices;
  for (const auto& v : result.projection.inner.vertices) vertices.emplace_back(v.x, v.y, v.z);
  std::vector<OuterHalfspace> halfspaces;
  for (const auto& h : result.projection.outer.halfspaces)
    halfspaces.push_back({Vec3(h.normal.x, h.normal.y, h.normal.z), h.offset,
                          h.origin == geometry::HalfspaceOrigin::kBox});
  return VerifyClaim(model, result.status(), vertices, halfspaces, options);
}

}  // namespace polystance
