// The CWC method against the closed form, the recursive projection and the membership LP
// (spec/cwc.md CWC-*).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "polystance/core/samples.h"
#include "polystance/core/scenario_io.h"
#include "polystance/geometry/hausdorff.h"
#include "polystance/stability/cwc.h"
#include "polystance/stability/prism_polyhedron.h"
#include "polystance/stability/robust_lp.h"
#include "polystance/stability/robust_model.h"
#include "polystance/stability/robust_polyhedron.h"
#include "polystance/testing/random_stances.h"
#include "polystance/testing/scenario_builders.h"

namespace polystance {
namespace {

using testing::BoundedSquare;
using testing::FlatSquare;
using testing::Sample;

// Every stance of the sample with the force-bounded contacts (the hands) removed; stances left
// without contacts are dropped.
Scenario WithoutBoundedContacts(Scenario s) {
  std::vector<Stance> kept;
  for (Stance stance : s.stances) {
    std::vector<Contact> contacts;
    for (const Contact& c : stance.contacts) {
      bool bounded = false;
      for (const ContactPoint& p : c.UnilateralPoints())
        bounded = bounded || p.bounds.min > 0.0 || std::isfinite(p.bounds.max);
      if (!bounded) contacts.push_back(c);
    }
    stance.contacts = contacts;
    if (!contacts.empty()) kept.push_back(stance);
  }
  s.stances = kept;
  return s;
}

// Random contact sets without force bounds: 2–5 points in [−0.5, 0.5]² × [0, 0.3], normals tilted
// ≤ 40° from +z, μ ∈ [0.3, 1]; G a random tetrahedron of accelerations ≤ 2 m/s².
Scenario RandomContacts(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
  Scenario s;
  s.name = "random";
  s.mass = 40.0;
  s.com_box = ComBox(Vec3(-2, -2, 0), Vec3(2, 2, 2));
  std::vector<Vec3> accelerations;
  for (int j = 0; j < 4; ++j) accelerations.push_back(Vec3(2 * u(rng), 2 * u(rng), 2 * u(rng)));
  s.acceleration_polytope = AccelerationPolytope(accelerations);
  Stance stance{"random", {}, StanceAction::kInitial, std::nullopt};
  const int n = 2 + static_cast<int>(unit(rng) * 3.999);
  for (int i = 0; i < n; ++i) {
    const double tilt = 0.7 * unit(rng), azimuth = 3.14159 * u(rng);
    const Vec3 normal(std::sin(tilt) * std::cos(azimuth), std::sin(tilt) * std::sin(azimuth), std::cos(tilt));
    stance.contacts.push_back(Contact::Point("p" + std::to_string(i), Vec3(0.5 * u(rng), 0.5 * u(rng), 0.3 * unit(rng)),
                                             FrameFromNormal(normal), 0.3 + 0.7 * unit(rng)));
  }
  s.stances = {stance};
  return s;
}

RobustPolyhedronOptions Exact() {
  RobustPolyhedronOptions o;
  o.projection.precision = 0.0;  // until every facet is final
  return o;
}

double BoxDiagonal(const Scenario& s) { return (s.com_box.max() - s.com_box.min()).norm(); }

// CWC-003: d_H(P_cwc, inner) ≤ d_H(inner, outer) + η, η = 1e−6 · box diagonal.
// Returns true when both are full-dimensional and were compared by distance.
bool ExpectAgreement(const Scenario& s, std::size_t i, const std::string& what) {
  const CwcPolyhedron cwc = ComputeCwcPolyhedron(s, i);
  const RobustPolyhedron proj = ComputeRobustPolyhedron(s, i, Exact());
  if (proj.status() == ProjectionStatus::kEmpty) {
    EXPECT_EQ(cwc.status, CwcStatus::kEmpty) << what << ": " << cwc.message;
    return false;
  }
  if (proj.status() == ProjectionStatus::kDegenerate) {  // e.g. two point contacts: P is flat
    EXPECT_EQ(cwc.status, CwcStatus::kDegenerate) << what << ": " << cwc.message;
    return false;
  }
  EXPECT_EQ(proj.status(), ProjectionStatus::kOk) << what << ": " << proj.projection.message;
  EXPECT_EQ(cwc.status, CwcStatus::kOk) << what << ": " << cwc.message;
  if (proj.status() != ProjectionStatus::kOk || cwc.status != CwcStatus::kOk) return false;
  const double bound = proj.hausdorff + 1e-6 * BoxDiagonal(s);
  const auto d = geometry::Hausdorff(cwc.polytope, proj.projection.inner);
  EXPECT_LE(d.distance, bound) << what << " (projection gap " << proj.hausdorff << ")";
  EXPECT_NEAR(cwc.volume, proj.projection.inner_volume,
              std::max(1e-9, proj.projection.gap_volume + 1e-6 * std::abs(cwc.volume)))
      << what;
  return true;
}

TEST(Cwc, CWC_001_FlatSquareMatchesTheClosedForm) {
  const double h = 0.1, a = 0.5, k = a / 9.81, z0 = 0.2, z1 = 1.2;
  const Scenario s = FlatSquare(h, 10.0, a, Vec3(-1, -1, z0), Vec3(1, 1, z1));
  const CwcPolyhedron r = ComputeCwcPolyhedron(s, 0);
  ASSERT_EQ(r.status, CwcStatus::kOk) << r.message;
  EXPECT_EQ(r.cwc_generators, 4 * s.friction_sides);
  EXPECT_GT(r.cwc_facets, 0);
  EXPECT_EQ(r.cwc_equalities, 0);
  ASSERT_EQ(r.polytope.vertices.size(), 8u);
  for (double z : {z0, z1})
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0}) {
        const Vec3 e(sx * (h - k * z), sy * (h - k * z), z);
        double nearest = INFINITY;
        for (const auto& v : r.polytope.vertices) nearest = std::min(nearest, (geometry::ToEigen(v) - e).norm());
        EXPECT_LE(nearest, 1e-9) << e.transpose();
      }
  EXPECT_NEAR(r.volume, 4.0 / (3.0 * k) * (std::pow(h - k * z0, 3) - std::pow(h - k * z1, 3)), 1e-10);
  // The four slanted sides |c_x|, |c_y| ≤ h − k c_z are the irredundant halfspaces (the box gives z).
  ASSERT_EQ(r.halfspaces.size(), 4u);
  for (const auto& hs : r.halfspaces) {
    EXPECT_NEAR(std::abs(hs.normal.z), k / std::sqrt(1 + k * k), 1e-9);
    EXPECT_NEAR(hs.offset, h / std::sqrt(1 + k * k), 1e-9);
  }
  EXPECT_TRUE(r.touches_box);
  EXPECT_GE(r.dd_time_ms, 0.0);
  // The row formula h_τᵀ(c × w) = (w × h_τ)ᵀc: the projection's LP-derived polyhedron is the same.
  EXPECT_TRUE(ExpectAgreement(s, 0, "flat square"));
}

TEST(Cwc, CWC_002_VerticesAreRobustByTheMembershipLp) {
  std::mt19937 rng(5);
  std::vector<Scenario> cases = {FlatSquare(0.2, 0.6, 1.0, Vec3(-1, -1, 0.1), Vec3(1, 1, 1.5)),
                                 WithoutBoundedContacts(Sample("ridge"))};
  for (int t = 0; t < 10; ++t) cases.push_back(RandomContacts(rng));
  int checked = 0;
  for (const Scenario& s : cases) {
    for (std::size_t i = 0; i < s.stances.size(); ++i) {
      const CwcPolyhedron r = ComputeCwcPolyhedron(s, i);
      if (r.status != CwcStatus::kOk) continue;
      RobustLp lp(RobustModel(s, s.stances[i]));
      for (const auto& v : r.polytope.vertices) {
        const RobustnessResult m = lp.Check(geometry::ToEigen(v), false);
        EXPECT_TRUE(m.robust) << s.name << " " << i << " " << geometry::ToEigen(v).transpose() << " " << m.message;
        ++checked;
      }
      // A point beyond each facet by 1e−4 · L is not robust.
      for (const auto& hs : r.halfspaces) {
        Vec3 centroid = Vec3::Zero();
        for (const auto& v : r.polytope.vertices) centroid += geometry::ToEigen(v);
        centroid /= static_cast<double>(r.polytope.vertices.size());
        const Vec3 n = geometry::ToEigen(hs.normal);
        const Vec3 beyond = centroid + (hs.offset - n.dot(centroid) + 1e-4 * BoxDiagonal(s)) * n;
        if ((beyond.array() < s.com_box.min().array()).any() || (beyond.array() > s.com_box.max().array()).any())
          continue;
        EXPECT_FALSE(lp.Check(beyond, false).robust) << s.name << " " << i << " " << beyond.transpose();
      }
    }
  }
  EXPECT_GT(checked, 50);
}

TEST(Cwc, CWC_003_AgreesWithProjection) {
  ExpectAgreement(FlatSquare(0.15, 0.5, 1.5, Vec3(-1, -1, 0.0), Vec3(1, 1, 1.0)), 0, "flat square μ 0.5");
  ExpectAgreement(Sample("flat_square"), 0, "sample flat_square");
  for (const std::string name : {"ridge", "stairs_handrail"}) {
    const Scenario s = WithoutBoundedContacts(Sample(name));
    ASSERT_FALSE(s.stances.empty());
    for (std::size_t i = 0; i < s.stances.size(); ++i) ExpectAgreement(s, i, name + " " + s.stances[i].name);
  }
  std::mt19937 rng(17);
  int compared = 0;
  for (int t = 0; t < 20; ++t) compared += ExpectAgreement(RandomContacts(rng), 0, "random " + std::to_string(t));
  EXPECT_GE(compared, 8);
}

TEST(Cwc, CWC_004_EmptyAndDegenerate) {
  // The apex of the flat-square pyramid is at z = h/k; a box above it holds no robust CoM.
  const double h = 0.1, a = 0.5, k = a / 9.81;
  const Scenario above = FlatSquare(h, 10.0, a, Vec3(-1, -1, h / k + 0.1), Vec3(1, 1, h / k + 1));
  EXPECT_EQ(ComputeCwcPolyhedron(above, 0).status, CwcStatus::kEmpty);
  EXPECT_EQ(ComputeRobustPolyhedron(above, 0, Exact()).status(), ProjectionStatus::kEmpty);
  // A single frictionless point with G = {0}: P is the vertical line above it (no interior).
  Scenario line = FlatSquare(h, 0.0, a, Vec3(-1, -1, 0.1), Vec3(1, 1, 1));
  line.acceleration_polytope = AccelerationPolytope({Vec3::Zero()});
  line.stances[0].contacts.erase(line.stances[0].contacts.begin() + 1, line.stances[0].contacts.end());
  const CwcPolyhedron r = ComputeCwcPolyhedron(line, 0);
  EXPECT_EQ(r.status, CwcStatus::kDegenerate) << r.message;
  EXPECT_GT(r.cwc_equalities, 0);  // W is a ray: not full-dimensional
  // G = {0} with the full square: the vertical prism over the support square, cut by the box.
  Scenario prism = FlatSquare(h, 0.0, a, Vec3(-1, -1, 0.1), Vec3(1, 1, 1));
  prism.acceleration_polytope = AccelerationPolytope({Vec3::Zero()});
  const CwcPolyhedron p = ComputeCwcPolyhedron(prism, 0);
  ASSERT_EQ(p.status, CwcStatus::kOk) << p.message;
  EXPECT_NEAR(p.volume, 4 * h * h * 0.9, 1e-10);
  // Invalid options are reported, not computed.
  CwcOptions bad;
  bad.geometry_tolerance = -1.0;
  EXPECT_EQ(ComputeCwcPolyhedron(prism, 0, bad).status, CwcStatus::kInvalidOptions);
}

// CWC-006: the square with G = {0} and fmin = f0, fmax = W/2 − f0 on every corner is the vertical
// prism over the diamond |c_x| + |c_y| ≤ ρ = h (1 − 4 f0 / W).
TEST(Cwc, CWC_006_ForceBoundedSquareIsTheDiamondPrism) {
  const double h = 0.2, z0 = 0.1, z1 = 1.3;
  for (double f0 : {0.0, 40.0}) {
    const Scenario s = BoundedSquare(h, f0, Vec3(-1, -1, z0), Vec3(1, 1, z1));
    const double rho = h * (1 - 4 * f0 / (s.mass * 9.81));
    const CwcPolyhedron r = ComputeCwcPolyhedron(s, 0);
    ASSERT_EQ(r.status, CwcStatus::kOk) << r.message;
    EXPECT_EQ(r.lifted_coordinates, 4);
    // fmin = 0: one vertex 0 and k vertices fmax·g per corner; fmin > 0: 2k per corner.
    EXPECT_EQ(r.cwc_generators, 4 * (f0 > 0 ? 2 * s.friction_sides : 1 + s.friction_sides));
    ASSERT_EQ(r.polytope.vertices.size(), 8u) << r.BriefReport();
    for (double z : {z0, z1})
      for (const Vec3& e : {Vec3(rho, 0, z), Vec3(-rho, 0, z), Vec3(0, rho, z), Vec3(0, -rho, z)}) {
        double nearest = INFINITY;
        for (const auto& v : r.polytope.vertices) nearest = std::min(nearest, (geometry::ToEigen(v) - e).norm());
        EXPECT_LE(nearest, 1e-9) << f0 << ": " << e.transpose();
      }
    EXPECT_NEAR(r.volume, 2 * rho * rho * (z1 - z0), 1e-10);
    ASSERT_EQ(r.halfspaces.size(), 4u);
    for (const auto& hs : r.halfspaces) {
      EXPECT_NEAR(std::abs(hs.normal.x), std::sqrt(0.5), 1e-9);
      EXPECT_NEAR(hs.offset, rho * std::sqrt(0.5), 1e-9);
    }
    EXPECT_TRUE(r.touches_box);
  }
  // Without the bounds the same stance gives the whole support square (W a cone: no lifting).
  Scenario free = BoundedSquare(h, 0.0, Vec3(-1, -1, z0), Vec3(1, 1, z1));
  for (auto& c : free.stances[0].contacts) c = Contact::Point(c.name(), c.position(), Mat3::Identity(), 0.7);
  const CwcPolyhedron square = ComputeCwcPolyhedron(free, 0);
  ASSERT_EQ(square.status, CwcStatus::kOk) << square.message;
  EXPECT_EQ(square.lifted_coordinates, 0);
  EXPECT_NEAR(square.volume, 4 * h * h * (z1 - z0), 1e-10);
  // A required force beyond Σ fmax: no robust CoM (the force part of W excludes it).
  Scenario heavy = BoundedSquare(h, 0.0, Vec3(-1, -1, z0), Vec3(1, 1, z1));
  heavy.mass *= 2.5;
  EXPECT_EQ(ComputeCwcPolyhedron(heavy, 0).status, CwcStatus::kEmpty);
}

TEST(Cwc, CWC_006_RayCapGivesNumericalFailure) {
  CwcOptions small;
  small.dd.max_rays = 20;
  const CwcPolyhedron r = ComputeCwcPolyhedron(Sample("wall_push"), 0, small);
  EXPECT_EQ(r.status, CwcStatus::kNumericalFailure);
  EXPECT_NE(r.message.find("max_rays"), std::string::npos) << r.message;
  EXPECT_TRUE(r.polytope.empty());
}

// CWC-008: force-bounded stances against the projection run to completion (CWC-003's bound) and
// the prisms; every vertex robust by the membership LP.
TEST(Cwc, CWC_008_ForceBoundsAgreeWithProjectionAndPrisms) {
  // wall_push with 8-sided cones (m = 4 in R^10 still): its 16 sides take ~30 s in release, measured
  // by bench/cwc_bench instead.
  Scenario wall = Sample("wall_push");
  wall.friction_sides = 8;
  ASSERT_TRUE(ExpectAgreement(wall, 0, "wall_push"));
  const CwcPolyhedron c = ComputeCwcPolyhedron(wall, 0);
  const PrismPolyhedron prisms = ComputePrismPolyhedron(wall, 0, Exact());
  ASSERT_EQ(prisms.polyhedron.status(), ProjectionStatus::kOk);
  EXPECT_LE(geometry::Hausdorff(c.polytope, prisms.polyhedron.projection.inner).distance,
            prisms.polyhedron.hausdorff + 1e-6 * BoxDiagonal(wall));
  RobustLp lp(RobustModel(wall, wall.stances[0]));
  for (const auto& v : c.polytope.vertices) EXPECT_TRUE(lp.Check(geometry::ToEigen(v), false).robust);
  // The samples' hand contacts (fmax; a bilateral handrail in stairs_handrail), stances with at most
  // 4 bounded points (6 take 8–20 s each in release: bench/cwc_bench).
  for (const std::string name : {"ridge", "stairs_handrail"}) {
    const Scenario s = Sample(name);
    for (std::size_t i = 0; i < s.stances.size(); ++i) {
      if (RobustModel(s, s.stances[i]).bounded_points().size() > 4) continue;
      ExpectAgreement(s, i, name + " " + s.stances[i].name);
    }
  }
  // Random stances with bounds (points and surfaces, fmax and fmin), ≤ 3 contacts and 6 cone sides,
  // at most 5 bounded points (a bounded surface has 4), to stay quick.
  std::mt19937 rng(23);
  int compared = 0, bounded = 0;
  for (int t = 0; t < 30; ++t) {
    const Scenario s = testing::TrimmedStance(testing::RandomStanceScenario(rng), 3, 6, 6, false);
    const RobustModel model(s, s.stances[0]);
    if (model.bounded_points().empty() || model.bounded_points().size() > 5) continue;
    ++bounded;
    compared += ExpectAgreement(s, 0, "random bounded " + std::to_string(t));
  }
  EXPECT_GE(bounded, 10);
  EXPECT_GE(compared, 5);
}

}  // namespace
}  // namespace polystance
