// The linearized robust set lies inside the exact-cone one (spec/cone_oracle.md ECO-005): over
// random contact sets, every point of the linearized inner polyhedron (prism method) — its vertices
// pulled 1e−3 toward their centroid and random convex combinations of them — is robust for the
// exact cones, so the exact-cone oracle finds forces, which CheckWitness accepts. RC_PARAMS sets
// the seed and the count.

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <random>

#include "polystance/cone_oracle/exact_cone_oracle.h"
#include "polystance/stability/robust_polyhedron.h"
#include "polystance/testing/random_stances.h"

namespace polystance {
namespace {

Vec3 ToVec3(const geometry::Vec3T<double>& v) { return Vec3(v.x, v.y, v.z); }

RC_GTEST_PROP(ConeOracleProp, ECO_005_LinearizedInnerPolyhedronIsRobustForExactCones, ()) {
  std::mt19937 rng(*rc::gen::inRange(0, 1 << 30));
  const Scenario s = testing::RandomStanceScenario(rng);
  RobustPolyhedronOptions options;
  options.method = PolyhedronMethod::kPrisms;
  options.projection.precision = 1e-2;
  const RobustPolyhedron polyhedron = ComputeRobustPolyhedron(s, 0, options);
  RC_CLASSIFY(polyhedron.status() == ProjectionStatus::kOk);
  if (polyhedron.status() != ProjectionStatus::kOk) return;
  std::vector<Vec3> vertices;
  Vec3 centroid = Vec3::Zero();
  for (const auto& v : polyhedron.projection.inner.vertices) {
    vertices.push_back(ToVec3(v));
    centroid += vertices.back();
  }
  RC_ASSERT(!vertices.empty());
  centroid /= static_cast<double>(vertices.size());

  // At most 8 vertices, evenly spread over the list, and 4 random convex combinations. The pull is
  // 1e−3, not 1e−6: at 1e−6 the slack can be ~1e−8 F and the local solver misses about one point
  // in a thousand (spec/cone_oracle.md ECO-005).
  std::vector<Vec3> points;
  const std::size_t stride = (vertices.size() + 7) / 8;
  for (std::size_t k = 0; k < vertices.size(); k += stride) points.push_back(vertices[k] + 1e-3 * (centroid - vertices[k]));
  std::exponential_distribution<double> weight(1.0);
  for (int n = 0; n < 4; ++n) {
    Vec3 sum = Vec3::Zero();
    double total = 0.0;
    for (const Vec3& v : vertices) {
      const double w = weight(rng);
      sum += w * v;
      total += w;
    }
    points.push_back(sum / total);
  }

  ExactConeOracle oracle(RobustModel(s, s.stances[0]));
  for (const Vec3& c : points) {
    const ExactConeResult r = oracle.Find(c);
    RC_LOG() << "com " << c.transpose() << ": " << r.message << "\n";
    RC_ASSERT(r.status == ExactConeStatus::kFound);
    const WitnessCheck check = oracle.model().CheckWitness(c, r.forces);  // recomputed from the data
    RC_ASSERT(check.newton_euler_residual <= 1e-9);
    RC_ASSERT(check.cone_violation <= 1e-12);
  }
}

}  // namespace
}  // namespace polystance
