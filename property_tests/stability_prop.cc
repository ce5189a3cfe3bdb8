// Properties of the robust polyhedron over random contact sets (spec/projection.md PRM-004), with
// the prism method (fast enough for hundreds of cases). RC_PARAMS sets the seed and the count.

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <random>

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
  return r;
}

Scenario Build(const RandomSet& r, double mu_scale, std::size_t contacts, std::size_t g_vertices, double box_scale) {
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
    stance.contacts.push_back(p.surface ? Contact::Surface(name, p.position, FrameFromNormal(p.normal), {0.05, 0.03},
                                                           p.mu * mu_scale)
                                        : Contact::Point(name, p.position, FrameFromNormal(p.normal), p.mu * mu_scale));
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

}  // namespace
}  // namespace polystance
