#include "polystance/stability/prism_polyhedron.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>

#include "polystance/geometry/hausdorff.h"
#include "polystance/geometry/outer_polytope_3.h"
#include "polystance/stability/robust_lp.h"

namespace polystance {
namespace {

using Vec2 = Eigen::Vector2d;

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// A support point of a shadow in its cyclic counter-clockwise list; the edge to `next` is open
// until the query along its chord's normal confirms it (the support point lies on the chord).
struct Node {
  Vec2 point, direction;
  double value = 0.0;
  int next = -1;
  bool edge_final = false;
  int version = 0;  // bumped when the edge to `next` is split, to drop stale heap entries
  LpBasis basis;    // the optimal basis of this point's query: the warm start of its edges' queries
};

struct Shadow {
  VertexShadow info;
  std::unique_ptr<RobustLp> lp;
  std::vector<Node> nodes;
  double extent = 0.0;  // ℓ_j: length of the box along the axis
};

struct OpenEdge {
  double bound;  // triangle area · ℓ_j
  int shadow, node, version;
  bool operator<(const OpenEdge& o) const {  // max-heap on bound; ties in a fixed order
    if (bound != o.bound) return bound < o.bound;
    if (shadow != o.shadow) return shadow > o.shadow;
    return node > o.node;
  }
};

// Area of the triangle between the chord a→b and the corner where the supporting lines of a and b
// meet: the part of outer_j \ inner_j this edge leaves undecided. 0 when a and b coincide.
double EdgeGapArea(const Node& a, const Node& b, double point_tol) {
  const Vec2 chord = b.point - a.point;
  if (chord.norm() <= point_tol) return 0.0;
  const double det = Cross(a.direction, b.direction);
  if (!(det > 0.0)) return std::numeric_limits<double>::infinity();  // wedge ≥ π: no corner
  const Vec2 corner((a.value * b.direction.y() - b.value * a.direction.y()) / det,
                    (b.value * a.direction.x() - a.value * b.direction.x()) / det);
  return 0.5 * std::abs(Cross(chord, corner - a.point));
}

Vec3 Lift(const VertexShadow& s, const Vec2& n) { return n.x() * s.e1 + n.y() * s.e2; }

// The outward unit normal of the chord a→b of a counter-clockwise polygon.
Vec2 ChordNormal(const Node& a, const Node& b) {
  const Vec2 chord = b.point - a.point;
  return Vec2(chord.y(), -chord.x()).normalized();
}

// Twice the signed area of a shadow's inner polygon (shoelace over the cyclic list).
double DoubleArea(const Shadow& s) {
  double area = 0.0;
  for (const Node& a : s.nodes) area += Cross(a.point, s.nodes[a.next].point);
  return area;
}

// *poly = box ∩ the prisms over every shadow's inner polygon (its chords); false (and *poly
// untouched) when some inner polygon has no area. The inner polygons grow by splitting chords, so
// this is rebuilt, into the same object to reuse its storage; the outer polytope only gains cuts.
bool InnerIntersection(const std::vector<Shadow>& shadows, const ComBox& box, double point_tol,
                       geometry::OuterPolytope3<double>* poly) {
  const double diagonal = (box.max() - box.min()).norm();
  for (const Shadow& s : shadows)
    if (!s.info.unconstrained && DoubleArea(s) <= 1e-14 * diagonal * diagonal) return false;
  poly->Reset(geometry::FromEigen<double>(box.min()), geometry::FromEigen<double>(box.max()));
  for (const Shadow& s : shadows) {
    if (s.info.unconstrained) continue;
    for (const Node& a : s.nodes) {
      if (poly->empty()) return true;
      const Node& b = s.nodes[a.next];
      if ((b.point - a.point).norm() <= point_tol) continue;
      const Vec2 n = ChordNormal(a, b);
      poly->Cut(geometry::FromEigen<double>(Lift(s.info, n)), n.dot(a.point));
    }
  }
  return true;
}

}  // namespace

PrismPolyhedron ComputePrismPolyhedron(const Scenario& scenario, std::size_t stance_index,
                                       const RobustPolyhedronOptions& options) {
  return internal::ComputePrismPolyhedron(scenario, stance_index, options, true);
}

PrismPolyhedron internal::ComputePrismPolyhedron(const Scenario& scenario, std::size_t stance_index,
                                                 const RobustPolyhedronOptions& options, bool measure_hausdorff) {
  const auto start = std::chrono::steady_clock::now();
  if (stance_index >= scenario.stances.size())
    throw std::out_of_range("stance_index " + std::to_string(stance_index) + " >= " +
                            std::to_string(scenario.stances.size()));
  PrismPolyhedron out;
  RobustPolyhedron& result = out.polyhedron;
  ProjectionResult<double>& pr = result.projection;
  const Stance& stance = scenario.stances[stance_index];
  result.stance = stance.name;
  std::string why;
  if (!options.Validate(&why)) {
    pr.status = ProjectionStatus::kInvalidOptions;
    pr.message = why;
    return out;
  }
  const ProjectionOptions& po = options.projection;
  const ComBox& box = scenario.com_box;
  const double diagonal = (box.max() - box.min()).norm();
  const double final_gap = po.final_tolerance * diagonal;
  const double point_tol = 1e-12 * diagonal;
  geometry::OuterOptions geometry_options;
  geometry_options.relative_tolerance = po.geometry_tolerance;

  const RobustModel full(scenario, stance);
  double w_scale = 0.0;
  for (const Vec3& w : full.required_forces()) w_scale = std::max(w_scale, w.norm());

  std::vector<Shadow> shadows(full.num_vertices());
  geometry::OuterPolytope3<double> outer(geometry::FromEigen<double>(box.min()), geometry::FromEigen<double>(box.max()),
                                         geometry_options);
  // outer ∩ {Lift(n)ᵀc ≤ h}: every supporting line of a shadow bounds P ∩ box.
  bool extents_current = false;  // see tight_bound
  auto cut_outer = [&](const Shadow& s, const Vec2& n, double h) {
    if (!outer.empty() && outer.Cut(geometry::FromEigen<double>(Lift(s.info, n)), h).status != geometry::CutStatus::kRedundant)
      extents_current = false;
  };
  std::priority_queue<OpenEdge> open;
  bool empty = false, failed = false;
  double support_ms = 0.0;

  // One support query of shadow s along the unit 2D direction n.
  auto query = [&](Shadow& s, const Vec2& n, Node* node) -> bool {
    const auto t0 = std::chrono::steady_clock::now();
    if (!options.warm_start) s.lp->ResetSupportBasis();
    const SupportResult answer = s.lp->Support(Lift(s.info, n));
    support_ms += internal::Milliseconds(std::chrono::steady_clock::now() - t0);
    ++pr.support_queries;
    ++s.info.queries;
    result.lp_iterations += answer.iterations;
    result.warm_started_queries += answer.warm_start ? 1 : 0;
    if (answer.status == LpStatus::kInfeasible) {
      empty = true;
      return false;
    }
    if (answer.status != LpStatus::kOptimal) {
      ++pr.failed_queries;
      failed = true;
      pr.message = std::string("support LP of vertex ") + std::to_string(&s - shadows.data()) + " returned " +
                   ToString(answer.status);
      return false;
    }
    node->point = Vec2(s.info.e1.dot(answer.point), s.info.e2.dot(answer.point));
    node->basis = s.lp->last_support_summary().basis;
    node->direction = n;
    node->value = answer.value;
    return true;
  };
  auto push_edge = [&](int j, int a) {
    Shadow& s = shadows[j];
    const Node& na = s.nodes[a];
    const double area = EdgeGapArea(na, s.nodes[na.next], point_tol);
    if (area == 0.0) {
      s.nodes[a].edge_final = true;
      return;
    }
    const double b = std::isfinite(area) ? area * s.extent : std::numeric_limits<double>::max();
    s.info.area_gap += area;
    open.push({b, j, a, na.version});
  };

  // Initial queries: three directions 120° apart per vertex of G.
  for (std::size_t j = 0; j < shadows.size() && !empty && !failed; ++j) {
    Shadow& s = shadows[j];
    Stance single = stance;
    single.acceleration_polytope = AccelerationPolytope(std::vector<Vec3>{full.accelerations()[j]});
    s.lp = std::make_unique<RobustLp>(RobustModel(scenario, single), options.lp);
    const Vec3& w = full.required_forces()[j];
    if (w.norm() <= 1e-12 * std::max(1.0, w_scale)) {
      // w_j = 0: the equations do not involve c; P_j is ℝ³ or empty.
      s.info.unconstrained = true;
      Node probe;
      query(s, Vec2(1, 0), &probe);
      continue;
    }
    s.info.axis = w.normalized();
    const Vec3 helper = std::abs(s.info.axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    s.info.e1 = s.info.axis.cross(helper).normalized();
    s.info.e2 = s.info.axis.cross(s.info.e1);
    s.extent = (box.max() - box.min()).cwiseProduct(s.info.axis.cwiseAbs()).sum();
    s.nodes.resize(3);
    for (int k = 0; k < 3; ++k) s.nodes[k].next = (k + 1) % 3;
    // The LPs of all vertices have the same columns and bounds: start from the previous one's basis.
    if (options.warm_start && j > 0 && !shadows[j - 1].nodes.empty())
      s.lp->SetSupportBasis(shadows[j - 1].nodes[0].basis);
    for (int k = 0; k < 3 && !empty && !failed; ++k) {
      const double theta = M_PI / 2 + 2 * M_PI * k / 3;
      query(s, Vec2(std::cos(theta), std::sin(theta)), &s.nodes[k]);
    }
    if (empty || failed) break;
    for (int k = 0; k < 3; ++k) {
      cut_outer(s, s.nodes[k].direction, s.nodes[k].value);
      push_edge(static_cast<int>(j), k);
    }
  }

  // 3D volumes of the current inner and outer polytopes; the inner one is kept until a split.
  geometry::OuterPolytope3<double> inner_poly(geometry::FromEigen<double>(box.min()),
                                              geometry::FromEigen<double>(box.max()), geometry_options);
  bool has_inner = false, inner_current = false;
  auto volumes = [&](double* inner_volume, double* outer_volume) {
    if (!inner_current) has_inner = InnerIntersection(shadows, box, point_tol, &inner_poly);
    inner_current = true;
    *inner_volume = !has_inner || inner_poly.empty() ? 0.0 : inner_poly.Volume();
    *outer_volume = outer.empty() ? 0.0 : outer.Volume();
  };
  auto threshold = [&](double outer_volume) { return std::max(po.precision, po.relative_precision * outer_volume); };
  // Σ_j area gap_j · ℓ_j with ℓ_j the outer polytope's extent along w_j (≤ the box's):
  // outer \ inner lies in ∪_j ((outer_j \ inner_j) ⊕ ℝw_j) ∩ outer. The extents only shrink as
  // outer is cut, so extents measured on an earlier outer still give a valid bound; they are
  // re-measured (one pass over outer's vertices) only when `fresh` and outer changed since.
  std::vector<double> extents(shadows.size());
  for (std::size_t j = 0; j < shadows.size(); ++j) extents[j] = shadows[j].extent;
  auto tight_bound = [&](bool fresh) {
    if (outer.empty()) return 0.0;
    if (fresh && !extents_current) {
      for (std::size_t j = 0; j < shadows.size(); ++j) {
        const Shadow& s = shadows[j];
        if (s.info.unconstrained) continue;
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (const auto& v : outer.vertices()) {
          const double t = s.info.axis.x() * v.x + s.info.axis.y() * v.y + s.info.axis.z() * v.z;
          lo = std::min(lo, t);
          hi = std::max(hi, t);
        }
        extents[j] = hi > lo ? hi - lo : 0.0;
      }
      extents_current = true;
    }
    double total = 0.0;
    for (std::size_t j = 0; j < shadows.size(); ++j) {
      const Shadow& s = shadows[j];
      if (s.info.unconstrained || s.info.area_gap <= 0.0) continue;
      total += s.info.area_gap * extents[j];
    }
    return total;
  };

  // Refinement: split the open edge with the largest area·ℓ_j. The gap bound over-estimates the 3D
  // gap, so the real gap is also measured whenever the bound has halved since the last measurement.
  double inner_volume = 0.0, outer_volume = 0.0;
  double measured_at = std::numeric_limits<double>::infinity();
  bool precise = false, exhaustive = false;
  double gap_bound = std::numeric_limits<double>::infinity();
  // The stopping test (PRM-002), true when the loop is done. Rebuilding the inner polytope costs as
  // much as many queries, so volumes are measured only when the bound alone meets the precision,
  // near the goal (bound ≤ 16·threshold and halved since the last measurement), or at the end.
  auto converged = [&](double bound) {
    const bool by_bound = !exhaustive && po.relative_precision == 0.0 && bound <= po.precision;
    if (!by_bound && !open.empty() && !(bound <= 16.0 * threshold(outer_volume) && bound <= 0.5 * measured_at))
      return false;
    volumes(&inner_volume, &outer_volume);
    measured_at = bound;
    const double goal = threshold(outer_volume);
    if (!exhaustive && (by_bound || open.empty() || bound <= goal || outer_volume - inner_volume <= goal)) {
      precise = true;
      // A flat or tiny P can meet the precision with an empty inner polytope: refine to the end.
      if (inner_volume > 0.0 || open.empty()) return true;
      exhaustive = true;
    }
    return open.empty();
  };
  while (!empty && !failed) {
    // Stale extents far from the goal; fresh ones near it, and every 16th step.
    gap_bound = tight_bound(pr.iterations % 16 == 0);
    if (gap_bound <= 32.0 * threshold(outer_volume)) gap_bound = tight_bound(true);
    if (converged(gap_bound)) break;
    if (pr.iterations >= po.max_iterations) break;
    const OpenEdge e = open.top();
    open.pop();
    Shadow& s = shadows[e.shadow];
    if (s.nodes[e.node].version != e.version || s.nodes[e.node].edge_final) continue;
    const int a = e.node, b = s.nodes[a].next;
    s.info.area_gap -= e.bound / s.extent;
    const Vec2 n = ChordNormal(s.nodes[a], s.nodes[b]);
    // Warm start from the end point whose direction is nearer n: its basis is a few pivots away.
    if (options.warm_start)
      s.lp->SetSupportBasis(s.nodes[a].direction.dot(n) >= s.nodes[b].direction.dot(n) ? s.nodes[a].basis
                                                                                        : s.nodes[b].basis);
    Node fresh;
    ++pr.iterations;
    if (!query(s, n, &fresh)) break;
    if (fresh.value - n.dot(s.nodes[a].point) <= final_gap) {
      s.nodes[a].edge_final = true;  // the chord is an edge of the shadow
      cut_outer(s, n, fresh.value);
      ++pr.final_facets;
      continue;
    }
    fresh.next = b;
    inner_current = false;
    cut_outer(s, fresh.direction, fresh.value);
    s.nodes.push_back(std::move(fresh));
    const int c = static_cast<int>(s.nodes.size()) - 1;
    s.nodes[a].next = c;
    ++s.nodes[a].version;
    push_edge(e.shadow, a);
    push_edge(e.shadow, c);
  }
  out.volume_gap_bound = std::min(gap_bound, tight_bound(true));
  pr.support_ms = support_ms;

  if (empty) {
    pr.status = ProjectionStatus::kEmpty;
    pr.message = "a vertex of G has no robust CoM in the box";
  } else if (failed) {
    pr.status = ProjectionStatus::kNumericalFailure;
  } else {
    if (!inner_current) has_inner = InnerIntersection(shadows, box, point_tol, &inner_poly);
    pr.inner = !has_inner || inner_poly.empty() ? geometry::Polytope3d{} : inner_poly.ToPolytope();
    pr.outer = outer.empty() ? geometry::Polytope3d{} : outer.ToPolytope();
    pr.inner_volume = pr.inner.empty() ? 0.0 : geometry::PolytopeVolume(pr.inner);
    pr.outer_volume = pr.outer.empty() ? 0.0 : geometry::PolytopeVolume(pr.outer);
    pr.gap_volume = pr.outer_volume - pr.inner_volume;
    if (pr.inner.empty()) {
      // No interior was found: P ∩ box is empty or flat. The full LP decides, and its support
      // points (robust for every vertex of G) say the dimension.
      RobustLp lp(full, options.lp);
      for (int axis = 0; axis < 3 && pr.status != ProjectionStatus::kEmpty; ++axis)
        for (double sign : {1.0, -1.0}) {
          const SupportResult answer = lp.Support(sign * Vec3::Unit(axis));
          ++pr.support_queries;
          result.lp_iterations += answer.iterations;
          if (answer.status == LpStatus::kInfeasible) {
            pr.status = ProjectionStatus::kEmpty;
            pr.message = "no CoM in the box is robust for every vertex of G";
            break;
          }
          if (answer.status == LpStatus::kOptimal) pr.support_points.push_back(geometry::FromEigen<double>(answer.point));
        }
      if (pr.status != ProjectionStatus::kEmpty) {
        Eigen::Matrix3d complement;
        pr.affine_dimension = internal::AffineDimension(pr.support_points, 1e-9 * diagonal, &complement);
        pr.status = pr.support_points.empty() ? ProjectionStatus::kNumericalFailure : ProjectionStatus::kDegenerate;
        pr.message = pr.support_points.empty() ? "the full support LP failed" : "P ∩ box has no interior";
      }
    } else if (precise || open.empty()) {
      pr.status = ProjectionStatus::kOk;
      pr.message = open.empty() ? "every shadow edge is final" : "precision reached";
    } else {
      pr.status = ProjectionStatus::kIterationLimit;
      pr.message = "max_iterations reached";
    }
  }
  for (Shadow& s : shadows) {
    for (int k = 0, node = 0; k < static_cast<int>(s.nodes.size()) && node >= 0; ++k, node = s.nodes[node].next) {
      s.info.points.push_back(s.nodes[node].point);
      s.info.directions.push_back(s.nodes[node].direction);
      s.info.values.push_back(s.nodes[node].value);
    }
    out.shadows.push_back(std::move(s.info));
  }
  if (measure_hausdorff && !pr.inner.empty() && !pr.outer.empty())
    result.hausdorff = geometry::Hausdorff(pr.inner, pr.outer).distance;
  result.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  pr.total_ms = result.time_ms;
  return out;
}

}  // namespace polystance
