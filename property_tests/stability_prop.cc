// Properties of the robust polyhedron over random contact sets (spec/projection.md PRM-004 with the
// prism method; RPH-007…RPH-009 with the recursive projection). RC_PARAMS sets the seed and the
// count.

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "polystance/geometry/hausdorff.h"
#include "polystance/stability/robust_lp.h"
#include "polystance/stability/robust_polyhedron.h"

namespace polystance {
namespace {

struct RandomSet {
  struct Point {
    Vec3 position, normal;
    double mu;
    bool surface;
  };
  std::vector<Point> points;
  std::vector<Vec3> g;
  double half_box = 1.0;
  double mass = 40.0;
  std::vector<double> fmax;  ///< per contact, in units of m|g| (used when Build's fmax_scale > 0)
};

RandomSet Draw(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1), unit(0, 1);
  RandomSet r;
  r.mass = 20 + 60 * unit(rng);
  const int contacts = 2 + static_cast<int>(3 * unit(rng));
  for (int c = 0; c < contacts; ++c)
    r.points.push_back({Vec3(0.5 * u(rng), 0.5 * u(rng), 0.2 * unit(rng)), Vec3(0.6 * u(rng), 0.6 * u(rng), 1.0),
                        0.3 + 0.7 * unit(rng), unit(rng) < 0.5});
  const double a = 0.5 * unit(rng);
  r.g = {Vec3(a, 0, 0), Vec3(-a, 0, 0), Vec3(0, a, 0), Vec3(0, -a, 0), Vec3(0, 0, a * unit(rng))};
  r.half_box = 0.8 + unit(rng);
  for (int c = 0; c < contacts; ++c) r.fmax.push_back(0.4 + unit(rng));
  return r;
}

// fmax_scale > 0 bounds each contact's normal force by fmax_scale · fmax_c · m|g|.
Scenario Build(const RandomSet& r, double mu_scale, std::size_t contacts, std::size_t g_vertices, double box_scale,
               double fmax_scale = 0.0) {
  Scenario s;
  s.name = "random";
  s.mass = r.mass;
  s.friction_sides = 8;
  const double h = r.half_box * box_scale;
  s.com_box = ComBox(Vec3(-h, -h, 0.0), Vec3(h, h, 2.0 * h));
  s.acceleration_polytope = AccelerationPolytope(std::vector<Vec3>(r.g.begin(), r.g.begin() + g_vertices));
  Stance stance{"s", {}, StanceAction::kInitial, std::nullopt};
  for (std::size_t c = 0; c < contacts; ++c) {
    const auto& p = r.points[c];
    const std::string name = "c" + std::to_string(c);
    NormalForceBounds bounds;
    if (fmax_scale > 0) bounds.max = fmax_scale * r.fmax[c] * r.mass * 9.81;
    stance.contacts.push_back(p.surface ? Contact::Surface(name, p.position, FrameFromNormal(p.normal), {0.05, 0.03},
                                                           p.mu * mu_scale, bounds)
                                        : Contact::Point(name, p.position, FrameFromNormal(p.normal), p.mu * mu_scale,
                                                         bounds));
  }
  s.stances = {stance};
  return s;
}

RobustPolyhedron Prisms(const Scenario& s) {
  RobustPolyhedronOptions o;
  o.method = PolyhedronMethod::kPrisms;
  o.projection.precision = 1e-2;
  return ComputeRobustPolyhedron(s, 0, o);
}

// P grows with μ, with the contacts, with the box and as G shrinks: the smaller set's inner
// polyhedron lies in the larger set's outer one.
RC_GTEST_PROP(StabilityProp, PRM_004_MoreFrictionContactsOrBoxOrLessGNeverShrinkP, ()) {
  std::mt19937 rng(*rc::gen::inRange(0, 1 << 30));
  const RandomSet r = Draw(rng);
  const int variant = *rc::gen::inRange(0, 4);
  const std::size_t n = r.points.size(), v = r.g.size();
  const Scenario small = Build(r, 1.0, variant == 1 ? n - 1 : n, v, 1.0);
  const Scenario large = variant == 0   ? Build(r, 1.5, n, v, 1.0)
                         : variant == 1 ? Build(r, 1.0, n, v, 1.0)
                         : variant == 2 ? Build(r, 1.0, n, v - 1, 1.0)
                                        : Build(r, 1.0, n, v, 1.5);
  const RobustPolyhedron a = Prisms(small);
  RC_CLASSIFY(a.status() == ProjectionStatus::kOk);
  if (a.status() != ProjectionStatus::kOk) return;
  const RobustPolyhedron b = Prisms(large);
  RC_ASSERT(b.status() == ProjectionStatus::kOk);
  const double tol = 1e-7 * (large.com_box.max() - large.com_box.min()).norm();
  for (const auto& vertex : a.projection.inner.vertices)
    for (const auto& h : b.projection.outer.halfspaces) RC_ASSERT(geometry::Dot(h.normal, vertex) - h.offset <= tol);
  RC_ASSERT(a.projection.inner_volume <= b.projection.outer_volume * (1 + 1e-9));
}

RobustPolyhedron Project(const Scenario& s) {
  RobustPolyhedronOptions o;
  o.method = PolyhedronMethod::kProjection;
  o.projection.precision = 1e-2;
  return ComputeRobustPolyhedron(s, 0, o);
}

double Diagonal(const Scenario& s) { return (s.com_box.max() - s.com_box.min()).norm(); }

Vec3 Centroid(const geometry::Polytope3d& p) {
  Vec3 sum = Vec3::Zero();
  for (const auto& v : p.vertices) sum += geometry::ToEigen(v);
  return sum / static_cast<double>(p.vertices.size());
}

// Every vertex of `inner` satisfies every halfspace of `outer` within tol.
bool InnerInOuter(const geometry::Polytope3d& inner, const geometry::Polytope3d& outer, double tol) {
  for (const auto& v : inner.vertices)
    for (const auto& h : outer.halfspaces)
      if (geometry::Dot(h.normal, v) - h.offset > tol) return false;
  return true;
}

// The verdict of a membership query carries evidence that checks from the data (STB-005, STB-006).
void AssertEvidence(const RobustnessResult& check) {
  RC_ASSERT(check.lp_status == (check.robust ? LpStatus::kOptimal : LpStatus::kInfeasible));
  if (check.robust) {
    RC_ASSERT(check.witness.has_value());
    RC_ASSERT(check.witness_check.ok(1e-9));
  } else {
    RC_ASSERT(check.certificate.has_value());
    RC_ASSERT(check.certificate_check.valid(1e-12));
  }
}

// Membership ⇔ LP feasibility: random CoMs of the box get a verdict with checked evidence; points
// of the inner polyhedron pulled 1e−6·L towards its centroid are robust, points 1e−6·L beyond an
// outer cut (inside the box) are not.
RC_GTEST_PROP(StabilityProp, RPH_007_MembershipAgreesWithItsEvidenceAndThePolyhedron, ()) {
  std::mt19937 rng(*rc::gen::inRange(0, 1 << 30));
  const RandomSet r = Draw(rng);
  const Scenario s = Build(r, 1.0, r.points.size(), r.g.size(), 1.0, *rc::gen::element(0.0, 1.0));
  const Stance& stance = s.stances[0];
  const double length = Diagonal(s), margin = 1e-6 * length;
  std::uniform_real_distribution<double> u(0, 1);
  const Vec3 lo = s.com_box.min(), hi = s.com_box.max();
  for (int k = 0; k < 6; ++k) AssertEvidence(IsRobust(stance, s, lo + (hi - lo).cwiseProduct(Vec3(u(rng), u(rng), u(rng))), false));
  const RobustPolyhedron p = Project(s);
  RC_CLASSIFY(p.status() == ProjectionStatus::kOk);
  if (p.status() != ProjectionStatus::kOk) return;
  RobustLp lp(RobustModel(s, stance));  // the same membership LP, warm-started between points
  const auto& inner = p.projection.inner;
  const Vec3 centroid = Centroid(inner);
  const std::size_t step = std::max<std::size_t>(1, inner.vertices.size() / 6);
  for (std::size_t k = 0; k < inner.vertices.size(); k += step) {
    const Vec3 v = geometry::ToEigen(inner.vertices[k]);
    const auto check = lp.Check(v + margin * (centroid - v).normalized(), false);
    AssertEvidence(check);
    RC_ASSERT(check.robust);
  }
  const auto& outer = p.projection.outer;
  const std::size_t face_step = std::max<std::size_t>(1, outer.faces.size() / 8);
  for (std::size_t f = 0; f < outer.faces.size(); f += face_step) {
    if (outer.halfspaces[f].origin != geometry::HalfspaceOrigin::kCut) continue;
    Vec3 c = Vec3::Zero();
    for (int v : outer.faces[f]) c += geometry::ToEigen(outer.vertices[v]);
    c = c / static_cast<double>(outer.faces[f].size()) + margin * geometry::ToEigen(outer.halfspaces[f].normal);
    if (!s.com_box.Contains(c)) continue;  // beyond the box P may go on: only P ∩ box is bounded by O
    const auto check = lp.Check(c, false);
    AssertEvidence(check);
    RC_ASSERT(!check.robust);
  }
}

// Rotating contacts and G about the vertical axis by θ and translating contacts and box by t maps
// P onto P (the box is symmetric about the axis and wide enough that P ∩ box only meets its top
// and bottom, which the rotation keeps): each inner polyhedron lies in the other's mapped outer
// one, and the inner polyhedra are within the larger Hausdorff bound d_H(I, O) of each other.
RC_GTEST_PROP(StabilityProp, RPH_008_RigidMotionsAboutTheVerticalMapThePolyhedron, ()) {
  std::mt19937 rng(*rc::gen::inRange(0, 1 << 30));
  const RandomSet r = Draw(rng);
  std::uniform_real_distribution<double> u(-1, 1);
  const double theta = M_PI * u(rng);
  const Vec3 t(2 * u(rng), 2 * u(rng), u(rng));
  const Mat3 rot = Eigen::AngleAxisd(theta, Vec3::UnitZ()).toRotationMatrix();
  Scenario a = Build(r, 1.0, r.points.size(), r.g.size(), 1.0);
  const double h = 4 * r.half_box;
  a.com_box = ComBox(Vec3(-h, -h, 0.0), Vec3(h, h, 2.0 * r.half_box));
  Scenario b = a;
  for (Contact& c : b.stances[0].contacts) {
    c = c.type() == ContactType::kSurface
            ? Contact::Surface(c.name(), rot * c.position() + t, rot * c.frame(), c.half_extents(), c.friction(), c.bounds())
            : Contact::Point(c.name(), rot * c.position() + t, rot * c.frame(), c.friction(), c.bounds());
  }
  std::vector<Vec3> g;
  for (const Vec3& v : a.acceleration_polytope.vertices()) g.push_back(rot * v);
  b.acceleration_polytope = AccelerationPolytope(g);
  b.com_box = ComBox(a.com_box.min() + t, a.com_box.max() + t);
  const RobustPolyhedron pa = Project(a), pb = Project(b);
  RC_ASSERT(pa.status() == pb.status());
  RC_CLASSIFY(pa.status() == ProjectionStatus::kOk);
  if (pa.status() != ProjectionStatus::kOk) return;
  // P ∩ slab lies strictly inside the cylinder of radius h about the box axis (then inside both
  // boxes): it does if O ⊇ P ∩ box does, since P ∩ slab is convex and would otherwise reach a wall.
  for (const auto& q : pa.projection.outer.vertices) RC_ASSERT(std::hypot(q.x, q.y) < h);
  for (const auto& q : pb.projection.outer.vertices) RC_ASSERT(std::hypot(q.x - t.x(), q.y - t.y()) < h);
  auto moved = [&](geometry::Polytope3d q) {
    for (auto& v : q.vertices) v = geometry::FromEigen<double>(rot * geometry::ToEigen(v) + t);
    for (auto& hs : q.halfspaces) {
      const Vec3 n = rot * geometry::ToEigen(hs.normal);
      hs.offset += n.dot(t);
      hs.normal = geometry::FromEigen<double>(n);
    }
    return q;
  };
  const geometry::Polytope3d inner_a = moved(pa.projection.inner), outer_a = moved(pa.projection.outer);
  const double tol = 1e-7 * Diagonal(a);
  RC_ASSERT(InnerInOuter(inner_a, pb.projection.outer, tol));
  RC_ASSERT(InnerInOuter(pb.projection.inner, outer_a, tol));
  RC_ASSERT(geometry::Hausdorff(inner_a, pb.projection.inner).distance <= std::max(pa.hausdorff, pb.hausdorff) + tol);
}

// Monotonicity with the recursive projection: raising every fmax (×2), removing a vertex of G or
// enlarging the box (×1.5) never shrinks P.
RC_GTEST_PROP(StabilityProp, RPH_009_HigherForceBoundsLessGOrALargerBoxNeverShrinkP, ()) {
  std::mt19937 rng(*rc::gen::inRange(0, 1 << 30));
  const RandomSet r = Draw(rng);
  const int variant = *rc::gen::inRange(0, 3);
  const std::size_t n = r.points.size(), v = r.g.size();
  const Scenario small = Build(r, 1.0, n, v, 1.0, 1.0);
  const Scenario large = variant == 0   ? Build(r, 1.0, n, v, 1.0, 2.0)
                         : variant == 1 ? Build(r, 1.0, n, v - 1, 1.0, 1.0)
                                        : Build(r, 1.0, n, v, 1.5, 1.0);
  const RobustPolyhedron a = Project(small);
  RC_CLASSIFY(a.status() == ProjectionStatus::kOk);
  if (a.status() != ProjectionStatus::kOk) return;
  const RobustPolyhedron b = Project(large);
  RC_ASSERT(b.status() == ProjectionStatus::kOk);
  RC_ASSERT(InnerInOuter(a.projection.inner, b.projection.outer, 1e-7 * Diagonal(large)));
  RC_ASSERT(a.projection.inner_volume <= b.projection.outer_volume * (1 + 1e-9));
}

}  // namespace
}  // namespace polystance
