// The exact verifier of robust-polyhedron results and the certification margin of the floating
// path (spec/stability_exact.md VER-001…VER-009).
#include "polystance/stability_exact/polyhedron_verifier.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "polystance/core/scenario_io.h"
#include "polystance/stability/robust_lp.h"
#include "polystance/stability_exact/exact_polyhedron.h"
#include "polystance/testing/random_stances.h"
#include "polystance/testing/scenario_builders.h"

namespace polystance {
namespace {

using testing::FlatSquare;
using testing::Sample;

// The analytic flat square of RPH-001 (h = 0.1, μ = 1, a = 0.5) in the box [−0.5, 0.5]² × [0, 1].
Scenario Flat() { return FlatSquare(0.1, 1.0, 0.5, Vec3(-0.5, -0.5, 0.0), Vec3(0.5, 0.5, 1.0)); }

std::vector<Vec3> InnerVertices(const RobustPolyhedron& r) {
  std::vector<Vec3> out;
  for (const auto& v : r.projection.inner.vertices) out.emplace_back(v.x, v.y, v.z);
  return out;
}

int CountKind(const PolyhedronVerification& v, VerificationFailureKind kind) {
  int n = 0;
  for (const auto& f : v.failures) n += f.kind == kind ? 1 : 0;
  return n;
}

TEST(Verifier, VER_001_FloatingResultOfTheFlatSquareIsCertified) {
  const Scenario s = Flat();
  const RobustPolyhedron r = ComputeRobustPolyhedron(s, 0);
  ASSERT_EQ(r.status(), ProjectionStatus::kOk);
  const PolyhedronVerification v = VerifyRobustPolyhedron(s, 0, r);
  EXPECT_TRUE(v.certified) << v.BriefReport();
  EXPECT_TRUE(v.failures.empty());
  EXPECT_EQ(v.checked_vertices, static_cast<int>(r.projection.inner.vertices.size()));
  EXPECT_EQ(v.checked_halfspaces, static_cast<int>(r.projection.outer.halfspaces.size()));
  EXPECT_EQ(v.containment_pairs, v.checked_vertices * v.checked_halfspaces);
  EXPECT_EQ(v.exact_lps, v.checked_vertices + v.checked_halfspaces - v.box_implied_halfspaces);
  EXPECT_EQ(v.fast_certified + v.fallbacks, v.exact_lps);
  EXPECT_GT(v.box_implied_halfspaces, 0);
  EXPECT_EQ(v.message.rfind("certified:", 0), 0u) << v.message;
  PolyhedronVerification fresh;
  EXPECT_FALSE(fresh.certified);
  EXPECT_EQ(fresh.message, "VerifyPolyhedron was not called.");
}

TEST(Verifier, VER_002_RobustVerticesCarryExactWitnessForces) {
  const Scenario s = Flat();
  const RobustModel model(s, s.stances[0]);
  const RobustPolyhedron r = ComputeRobustPolyhedron(s, 0);
  const PolyhedronVerification v = VerifyPolyhedron(model, InnerVertices(r), {});
  ASSERT_TRUE(v.certified) << v.BriefReport();
  ASSERT_EQ(v.vertex_evidence.size(), r.projection.inner.vertices.size());
  for (const VertexEvidence& e : v.vertex_evidence) {
    ASSERT_EQ(e.forces.size(), model.num_vertices());
    ASSERT_EQ(e.forces[0].size(), model.num_points());
    // The exact forces, rounded, satisfy Newton–Euler at the vertex and lie in the cones.
    EXPECT_TRUE(e.check.ok(1e-12)) << e.check.newton_euler_residual << " " << e.check.cone_violation;
  }
  VerifierOptions lean;
  lean.keep_evidence = false;
  EXPECT_TRUE(VerifyPolyhedron(model, InnerVertices(r), {}, lean).vertex_evidence.empty());
}

TEST(Verifier, VER_002_VertexOutsidePOrTheBoxIsNamed) {
  const Scenario s = Flat();
  const RobustModel model(s, s.stances[0]);
  // Above the square at z = 0.9 the tipping margin is |x| ≤ h − 0.9·a/|g| < 0.06: x = 0.3 is out.
  const std::vector<Vec3> vertices = {Vec3(0, 0, 0.5), Vec3(0.3, 0, 0.9), Vec3(0, 0, 1.5)};
  ASSERT_EQ(VerifyPolyhedron(model, {vertices[0]}, {}).failures.size(), 0u);
  const PolyhedronVerification v = VerifyPolyhedron(model, vertices, {});
  EXPECT_FALSE(v.certified);
  EXPECT_EQ(CountKind(v, VerificationFailureKind::kVertexNotRobust), 1);  // above the box P goes on: robust
  EXPECT_EQ(CountKind(v, VerificationFailureKind::kVertexOutsideBox), 1);
  for (const auto& f : v.failures) {
    EXPECT_NE(f.vertex, 0);
    EXPECT_EQ(f.halfspace, -1);
    EXPECT_GT(f.excess_value, 0.0) << f.detail;
    EXPECT_NE(f.detail.find("inner vertex " + std::to_string(f.vertex)), std::string::npos) << f.detail;
  }
  EXPECT_THROW(VerifyPolyhedron(model, {Vec3(std::nan(""), 0, 0)}, {}), std::invalid_argument);
}

TEST(Verifier, VER_003_OuterHalfspacesHoldExactlyOrFailWithTheExcess) {
  const Scenario s = Flat();
  const RobustModel model(s, s.stances[0]);
  // h(e_x) is attained at z = 0: max c_x = h = 0.1 (the truncated pyramid's base, RPH-001).
  RobustLp lp(model);
  const double hx = lp.Support(Vec3(1, 0, 0)).value;
  ASSERT_NEAR(hx, 0.1, 1e-9);
  const std::vector<OuterHalfspace> halfspaces = {
      {Vec3(1, 0, 0), 0.1 + 1e-9, false},   // valid, by the exact support LP
      {Vec3(1, 0, 0), 0.1 - 1e-6, false},   // cuts P: invalid by 1e−6
      {Vec3(0, 0, 1), 1.0, true},           // the box's top face: implied by the box
      {Vec3(0, 0, -2), 0.0, true},          // −2 c_z ≤ 0: implied by c_z ≥ 0
      {Vec3(0, 0, 0), 1.0, false}};         // no normal
  const PolyhedronVerification v = VerifyPolyhedron(model, {}, halfspaces);
  EXPECT_FALSE(v.certified);
  EXPECT_EQ(v.box_implied_halfspaces, 2);
  ASSERT_EQ(CountKind(v, VerificationFailureKind::kHalfspaceInvalid), 1);
  ASSERT_EQ(CountKind(v, VerificationFailureKind::kInvalidHalfspace), 1);
  for (const auto& f : v.failures) {
    if (f.kind != VerificationFailureKind::kHalfspaceInvalid) continue;
    EXPECT_EQ(f.halfspace, 1);
    EXPECT_NEAR(f.excess_value, 1e-6, 1e-12);
  }
  ASSERT_GE(v.halfspace_evidence.size(), 2u);
  EXPECT_FALSE(v.halfspace_evidence[0].implied_by_box);
  EXPECT_NEAR(v.halfspace_evidence[0].support_value, 0.1, 1e-12);
  EXPECT_EQ(v.halfspace_evidence[0].slack.find('-'), std::string::npos) << v.halfspace_evidence[0].slack;
}

TEST(Verifier, VER_004_AnInnerVertexOutsideAnOuterHalfspaceIsNamed) {
  const Scenario s = Flat();
  const RobustModel model(s, s.stances[0]);
  const std::vector<Vec3> vertices = {Vec3(0.0, 0.0, 0.5), Vec3(0.01, 0.0, 0.5)};
  const std::vector<OuterHalfspace> halfspaces = {{Vec3(1, 0, 0), 0.2, false}, {Vec3(1, 0, 0), 0.005, false}};
  const PolyhedronVerification v = VerifyPolyhedron(model, vertices, halfspaces);
  EXPECT_EQ(v.containment_pairs, 4);
  // The second halfspace is invalid for P and violated by vertex 1, by exactly 0.01 − 0.005.
  ASSERT_EQ(CountKind(v, VerificationFailureKind::kNotContained), 1);
  for (const auto& f : v.failures)
    if (f.kind == VerificationFailureKind::kNotContained) {
      EXPECT_EQ(f.vertex, 1);
      EXPECT_EQ(f.halfspace, 1);
      EXPECT_NEAR(f.excess_value, 0.005, 1e-15);
    }
}

TEST(Verifier, VER_005_FailureKindsHaveSnakeCaseNamesAndOptionsAreValidated) {
  EXPECT_STREQ(ToString(VerificationFailureKind::kVertexOutsideBox), "vertex_outside_box");
  EXPECT_STREQ(ToString(VerificationFailureKind::kVertexNotRobust), "vertex_not_robust");
  EXPECT_STREQ(ToString(VerificationFailureKind::kHalfspaceInvalid), "halfspace_invalid");
  EXPECT_STREQ(ToString(VerificationFailureKind::kNotContained), "not_contained");
  EXPECT_STREQ(ToString(VerificationFailureKind::kNotEmpty), "not_empty");
  EXPECT_STREQ(ToString(VerificationFailureKind::kEmptySet), "empty_set");
  EXPECT_STREQ(ToString(VerificationFailureKind::kInvalidHalfspace), "invalid_halfspace");
  EXPECT_STREQ(ToString(VerificationFailureKind::kExactSolveFailed), "exact_solve_failed");
  VerifierOptions bad;
  bad.exact.max_iterations = -1;
  std::string why;
  EXPECT_FALSE(bad.Validate(&why));
  EXPECT_EQ(why.rfind("exact: max_iterations", 0), 0u) << why;
  const Scenario s = Flat();
  const PolyhedronVerification v = VerifyPolyhedron(RobustModel(s, s.stances[0]), {Vec3(0, 0, 0.5)}, {}, bad);
  EXPECT_FALSE(v.certified);
  EXPECT_EQ(v.exact_lps, 0);
  EXPECT_EQ(v.message.rfind("invalid options: exact:", 0), 0u) << v.message;
  // A cap of 0 exact iterations: a fallback cannot finish and is reported, never trusted.
  VerifierOptions capped;
  capped.exact.max_iterations = 0;
  const PolyhedronVerification c = VerifyPolyhedron(RobustModel(s, s.stances[0]), {Vec3(0.3, 0, 0.9)}, {}, capped);
  EXPECT_FALSE(c.certified);
}

TEST(Verifier, VER_006_EmptinessIsCertifiedByAnExactFarkasGap) {
  // μ = 0 cannot resist a horizontal acceleration: S is empty.
  const Scenario empty = FlatSquare(0.1, 0.0, 0.5, Vec3(-0.5, -0.5, 0.0), Vec3(0.5, 0.5, 1.0));
  const RobustPolyhedron r = ComputeRobustPolyhedron(empty, 0);
  ASSERT_EQ(r.status(), ProjectionStatus::kEmpty);
  const PolyhedronVerification v = VerifyRobustPolyhedron(empty, 0, r);
  EXPECT_TRUE(v.certified) << v.BriefReport();
  EXPECT_FALSE(v.emptiness_gap.empty());
  EXPECT_EQ(v.emptiness_gap.find('-'), std::string::npos);
  const Scenario s = Flat();
  const PolyhedronVerification wrong = VerifyEmptiness(RobustModel(s, s.stances[0]));
  EXPECT_FALSE(wrong.certified);
  EXPECT_EQ(CountKind(wrong, VerificationFailureKind::kNotEmpty), 1);
}

// A `degenerate` or `ok` claim with nothing to show on an empty S (μ = 0 against a horizontal
// acceleration) fails as kEmptySet, its excess the exact Farkas gap of the emptiness proof.
TEST(Verifier, VER_008_NonemptyClaimOnAnEmptySetFailsWithTheFarkasGap) {
  const Scenario empty = FlatSquare(0.1, 0.0, 0.5, Vec3(-0.5, -0.5, 0.0), Vec3(0.5, 0.5, 1.0));
  const RobustModel model(empty, empty.stances[0]);
  const PolyhedronVerification proof = VerifyEmptiness(model);
  ASSERT_TRUE(proof.certified) << proof.BriefReport();
  for (ProjectionStatus status : {ProjectionStatus::kDegenerate, ProjectionStatus::kOk}) {
    const PolyhedronVerification v = VerifyClaim(model, status, {}, {});
    EXPECT_FALSE(v.certified) << v.BriefReport();
    ASSERT_EQ(CountKind(v, VerificationFailureKind::kEmptySet), 1) << v.BriefReport();
    EXPECT_GT(v.failures.front().excess_value, 0.0);
    EXPECT_EQ(v.failures.front().excess, proof.emptiness_gap);
    EXPECT_FALSE(v.nonemptiness_checked);
  }
}

// A nonempty claim with no inner vertex must prove S ≠ ∅ (VER-008): the flat square's S is
// nonempty, so an `ok` or `degenerate` claim with nothing else passes with an exact point of S.
TEST(Verifier, VER_008_NonemptyClaimWithoutVerticesIsProvedByAnExactPoint) {
  const Scenario s = Flat();
  const RobustModel model(s, s.stances[0]);
  for (ProjectionStatus status : {ProjectionStatus::kDegenerate, ProjectionStatus::kOk}) {
    const PolyhedronVerification v = VerifyClaim(model, status, {}, {});
    EXPECT_TRUE(v.certified) << v.BriefReport();
    EXPECT_TRUE(v.nonemptiness_checked);
    EXPECT_EQ(v.exact_lps, 1);
    EXPECT_NE(v.message.find("S is nonempty"), std::string::npos) << v.message;
    // The point is robust: the vertex check agrees on its double (a vertex of the square's S may
    // round outside it, so the check is on the point pulled 1e−6 towards the centre of S).
    const Vec3 c = v.nonempty_point_value + 1e-6 * (Vec3(0, 0, 0.5) - v.nonempty_point_value);
    EXPECT_TRUE(VerifyPolyhedron(model, {c}, {}).certified) << c.transpose();
  }
  // Invalid options run nothing, the nonemptiness LP included.
  VerifierOptions bad;
  bad.exact.max_iterations = -1;
  const PolyhedronVerification invalid = VerifyClaim(model, ProjectionStatus::kDegenerate, {}, {}, bad);
  EXPECT_FALSE(invalid.certified);
  EXPECT_EQ(invalid.exact_lps, 0);
  EXPECT_EQ(invalid.message.rfind("invalid options: exact:", 0), 0u) << invalid.message;
  // With an inner vertex the vertex is the proof: no extra LP.
  const PolyhedronVerification with_vertex = VerifyClaim(model, ProjectionStatus::kDegenerate, {Vec3(0, 0, 0.5)}, {});
  EXPECT_TRUE(with_vertex.certified) << with_vertex.BriefReport();
  EXPECT_FALSE(with_vertex.nonemptiness_checked);
  EXPECT_EQ(with_vertex.exact_lps, 1);
}

// Regression (EXP-004's agreement report, random sets 216 and 908 at ε = 1e−2; also at the
// default options): S is a single point, and the floating LPs find it within their primal
// tolerance, so the floating result is `degenerate` (dimension 0) with no inner vertex and no outer
// halfspace. While the exact LP held the double LP's rounded moment columns, S of those data was
// exactly empty by a Farkas gap of ~1e−17 and the verifier refused the claim (kEmptySet, a known
// limitation of VER-009). With the LP's data exact (STB-011) S is the point: the claim is
// certified by one exactly robust CoM, an emptiness claim is refused, and the exact path agrees.
TEST(Verifier, VER_008_EXP_003_STB_011_DegenerateClaimOnAOnePointSetIsCertifiedRegression) {
  const std::vector<Scenario> sets = testing::RandomStanceScenarios(20261215, 909);
  for (int index : {216, 908}) {
    SCOPED_TRACE("random set " + std::to_string(index));
    const Scenario& s = sets[static_cast<std::size_t>(index)];
    const RobustPolyhedron r = ComputeRobustPolyhedron(s, 0);
    ASSERT_EQ(r.status(), ProjectionStatus::kDegenerate);
    EXPECT_TRUE(r.projection.inner.vertices.empty());
    const PolyhedronVerification v = VerifyRobustPolyhedron(s, 0, r);
    EXPECT_TRUE(v.certified) << v.BriefReport();
    EXPECT_TRUE(v.nonemptiness_checked);
    EXPECT_EQ(v.exact_lps, 1);
    const PolyhedronVerification empty = VerifyEmptiness(RobustModel(s, s.stances[0]));
    EXPECT_FALSE(empty.certified) << empty.BriefReport();
    EXPECT_EQ(CountKind(empty, VerificationFailureKind::kNotEmpty), 1) << empty.BriefReport();
    ExactPolyhedronOptions eo;
    eo.projection.precision = 1e-2;
    EXPECT_EQ(ComputeExactPolyhedron(s, 0, eo).status, ProjectionStatus::kDegenerate);
  }
}

// Regression (VER-009's sweep, random set 454, prisms; 2026-12-20): ExactLp's floating twin,
// warm-started from the previous halfspace's basis, stalled at its iteration cap on outer
// halfspace 28, and so did its cold retry with the textbook ratio test; the exact simplex then
// started from that basis and pivoted for more than 20 minutes. A cold retry with the
// solver's own options follows the textbook one now (LP-018): the verification takes seconds. The exact iteration cap
// makes the old behaviour fail here (exact_solve_failed) instead of hanging the test.
TEST(Verifier, VER_009_LPX_011_LP_018_StalledWarmFloatingTwinIsRetriedColdRegression) {
  const Scenario s = testing::RandomStanceScenarios(20261215, 455)[454];
  RobustPolyhedronOptions o;
  o.method = PolyhedronMethod::kPrisms;
  const RobustPolyhedron r = ComputeRobustPolyhedron(s, 0, o);
  ASSERT_EQ(r.status(), ProjectionStatus::kOk) << r.projection.message;
  VerifierOptions capped;
  capped.exact.max_iterations = 2000;
  const PolyhedronVerification v = VerifyRobustPolyhedron(s, 0, r, capped);
  EXPECT_TRUE(v.certified) << v.BriefReport();
  EXPECT_EQ(v.exact_lps, v.checked_vertices + v.checked_halfspaces - v.box_implied_halfspaces);
}

// Regression (VER-009's 1,000-set sweep, random set 990, projection): a warm support LP stopped
// tolerance-optimal at τ = 1e−9 with an outer offset 4.6e−10 m below the exact support, more than
// the certification margin raised it; the support LPs now run at τ = 1e−12 (VER-007).
TEST(Verifier, VER_007_VER_009_TightSupportToleranceKeepsOuterOffsetsValidRegression) {
  const Scenario s = testing::RandomStanceScenarios(20261215, 991)[990];
  EXPECT_EQ(RobustPolyhedronOptions{}.lp.optimality_tolerance, 1e-12);
  const RobustPolyhedron r = ComputeRobustPolyhedron(s, 0);
  ASSERT_EQ(r.status(), ProjectionStatus::kOk);
  const PolyhedronVerification v = VerifyRobustPolyhedron(s, 0, r);
  EXPECT_TRUE(v.certified) << v.BriefReport();
}

TEST(Verifier, VER_007_CertificationMarginShrinksInnerGrowsOuterConsistently) {
  const Scenario s = Sample("ridge");
  RobustPolyhedronOptions raw;
  raw.certification_margin = 0.0;
  RobustPolyhedronOptions margin;
  margin.certification_margin = 1e-6;  // large enough to see beside the rounding
  const RobustPolyhedron a = ComputeRobustPolyhedron(s, 0, raw);
  const RobustPolyhedron b = ComputeRobustPolyhedron(s, 0, margin);
  ASSERT_EQ(a.status(), ProjectionStatus::kOk);
  ASSERT_EQ(a.projection.inner.vertices.size(), b.projection.inner.vertices.size());
  geometry::Vec3d g{0, 0, 0};
  for (const auto& v : a.projection.inner.vertices) g = {g.x + v.x, g.y + v.y, g.z + v.z};
  const double n = static_cast<double>(a.projection.inner.vertices.size());
  g = {g.x / n, g.y / n, g.z / n};
  for (std::size_t i = 0; i < a.projection.inner.vertices.size(); ++i) {
    const auto& v = a.projection.inner.vertices[i];
    const auto& w = b.projection.inner.vertices[i];
    EXPECT_NEAR(w.x, g.x + (1 - 1e-6) * (v.x - g.x), 1e-15);
    EXPECT_NEAR(w.z, g.z + (1 - 1e-6) * (v.z - g.z), 1e-15);
    // The MPC's inner halfspaces stay consistent with the shrunk vertices.
    for (const auto& h : b.projection.inner.halfspaces) EXPECT_LE(geometry::Dot(h.normal, w) - h.offset, 1e-12);
  }
  EXPECT_NEAR(b.projection.inner_volume, a.projection.inner_volume * std::pow(1 - 1e-6, 3), 1e-12);
  EXPECT_NEAR(b.projection.outer_volume, a.projection.outer_volume * std::pow(1 + 1e-6, 3), 1e-12);
  EXPECT_NEAR(b.projection.gap_volume, b.projection.outer_volume - b.projection.inner_volume, 1e-15);
  EXPECT_GT(b.hausdorff, a.hausdorff);
  EXPECT_TRUE(VerifyRobustPolyhedron(s, 0, b).certified);
  EXPECT_EQ(RobustPolyhedronOptions{}.certification_margin, 1e-9);
  for (double bad : {-1e-9, 2e-3, std::numeric_limits<double>::quiet_NaN()}) {
    RobustPolyhedronOptions o;
    o.certification_margin = bad;
    std::string why;
    EXPECT_FALSE(o.Validate(&why)) << bad;
    EXPECT_EQ(why.rfind("certification_margin:", 0), 0u) << why;
    EXPECT_EQ(ComputeRobustPolyhedron(s, 0, o).status(), ProjectionStatus::kInvalidOptions);
  }
}

// VER-010: the polyhedron fuzzer's input regression_internal_pair_lever.bin, decoded, with c3 moved
// by 2⁻⁵² m along x. c2 (frictionless, +z, at the origin) and c3 (at (2⁻⁵², 0, 0.953125), −z
// inside its cone) form an unbounded internal pair with a lever of 2⁻⁵² m in the data: the exact S
// reaches the box edge point (−1.5, 0, 3) with forces of ≈ 5e18 N; the floating prisms see only
// bounded forces, and their outer halfspaces fail exactly. (On the fuzzer's own input, c3 at
// x = 0, the lever was the rounding of the double LP's moment columns; with the LP's data exact,
// STB-011, that scenario is certified: FUZ-002's replay.)
Scenario InternalPairWithTinyLever() {
  const ScenarioLoadResult loaded = LoadScenarioFromString(
      R"json({"acceleration_polytope":{"vertices":[[1.15625,0.59375,3.8125],[2.625,1.28125,-3.21875]]},"com_box":{"max":[1.5,1.5,3.0],"min":[-1.5,-1.5,0.0]},"friction_sides":8,"gravity":[0.0,0.0,-9.81],"mass":49.0,"mpc":{"dt":0.15,"horizon":10,"lookahead":2,"weights":{"jerk":0.0001,"state":1.0}},"name":"internal_pair_lever","stances":[{"action":"initial","contacts":[{"fmin":2.96875,"friction":1.75,"name":"c0","position":[0.46875,0.453125,0.1328125],"rotation":[[0.9001623749960802,0.0,-0.43555447264540426],[-0.421496618634482,-0.2520115194074134,-0.8711089452908085],[-0.10976474443606303,0.9677242345244675,-0.22685128783614805]],"type":"point"},{"fmax":458.0,"fmin":0.0,"friction":1.0,"name":"c1","position":[0.2109375,-0.7890625,0.4921875],"rotation":[[0.5095296393217871,2.7755575615628914e-17,0.8604531054349269],[0.7950731529315606,0.3823517927262997,-0.4708139633511864],[-0.3289957874199561,0.9240168324218909,0.19481957104187023]],"type":"point"},{"fmin":0.0,"friction":0.0,"name":"c2","position":[0.0,0.0,0.0],"rotation":[[1.0,0.0,0.0],[0.0,1.0,0.0],[0.0,0.0,1.0]],"type":"point"},{"fmin":0.0,"friction":1.875,"name":"c3","position":[0.0,0.0,0.953125],"rotation":[[0.7970404265395215,2.7755575615628914e-17,0.603925954452777],[-0.22335290716046483,-0.9290974824067082,0.29477338253052204],[0.5611060838421434,-0.36983492018131103,-0.7405282536742384]],"type":"point"}],"name":"s"}]})json");
  EXPECT_TRUE(loaded.ok()) << loaded.ProblemReport();
  Scenario s = *loaded.scenario;
  Contact& c3 = s.stances[0].contacts[3];
  c3 = Contact::Point("c3", Vec3(0x1p-52, 0.0, 0.953125), c3.frame(), c3.friction(), c3.bounds());
  return s;
}

RobustPolyhedronOptions FuzzerPrisms() {
  RobustPolyhedronOptions options;
  options.method = PolyhedronMethod::kPrisms;
  options.projection.precision = 1e-2;
  options.projection.max_iterations = 300;
  return options;
}

// The polyhedron fuzzer's regression_static_pure_normal_force.bin (testing::StaticThreePoints):
// P ∩ box is the prism over the triangle c0 c1 c2. While the exact LP used the double LP's rounded
// moment columns, c1's pure normal force had a z-moment of ≈ 1e−17 there, its weights were forced
// to 0 and every point of the triangle was exactly not robust (Farkas gaps ≈ 1e−26); with the
// LP's data exact (STB-011) the floating results of both methods are certified.
TEST(Verifier, VER_009_FUZ_002_STB_011_StaticPureNormalForceIsCertifiedRegression) {
  const Scenario s = testing::StaticThreePoints();
  const RobustModel model(s, s.stances[0]);
  for (const RobustPolyhedronOptions& options : {FuzzerPrisms(), RobustPolyhedronOptions{}}) {
    SCOPED_TRACE(ToString(options.method));
    const RobustPolyhedron r = ComputeRobustPolyhedron(s, 0, options);
    ASSERT_EQ(r.status(), ProjectionStatus::kOk) << r.projection.message;
    const PolyhedronVerification v = VerifyRobustPolyhedron(s, 0, r);
    EXPECT_TRUE(v.certified) << v.BriefReport();
  }
  // Inside the triangle, c1 carries weight: exactly robust, with exact witness forces on c1.
  const PolyhedronVerification inside = VerifyPolyhedron(model, {Vec3(0.03, 0.03, 0.5), Vec3(0.01953125, 0.0078125, 0.5)}, {});
  ASSERT_TRUE(inside.certified) << inside.BriefReport();
  ASSERT_EQ(inside.vertex_evidence.size(), 2u);
  EXPECT_GT(inside.vertex_evidence[0].witness.forces[0][1].z(), 0.0);
  EXPECT_LE(inside.vertex_evidence[0].check.newton_euler_residual, 1e-12);
  // Outside it (beyond the edge c0 c2, away from c1): exactly not robust.
  EXPECT_FALSE(VerifyPolyhedron(model, {Vec3(0.03, -0.02, 0.5)}, {}).certified);
}

TEST(Verifier, VER_010_FUZ_002_FailureThatOnlyHugeForcesReachIsDiagnosedRegression) {
  const Scenario s = InternalPairWithTinyLever();
  const RobustPolyhedron r = ComputeRobustPolyhedron(s, 0, FuzzerPrisms());
  ASSERT_EQ(r.status(), ProjectionStatus::kOk) << r.projection.message;
  const PolyhedronVerification v = VerifyRobustPolyhedron(s, 0, r);
  EXPECT_FALSE(v.certified) << v.BriefReport();
  ASSERT_FALSE(v.failures.empty());
  double largest = 0.0;
  for (const auto& f : v.failures) {
    EXPECT_EQ(f.kind, VerificationFailureKind::kHalfspaceInvalid) << f.detail;
    EXPECT_TRUE(f.beyond_force_bound) << f.detail;
    EXPECT_NE(f.detail.find("only larger forces reach beyond it"), std::string::npos) << f.detail;
    largest = std::max(largest, f.excess_value);
  }
  EXPECT_GT(largest, 1.0);  // 2.19 − 0.0236: far from a rounding
  EXPECT_EQ(v.fast_certified + v.fallbacks, v.exact_lps);
  // The corner needs the huge forces: the membership LP with bounded weights is infeasible there.
  const RobustModel model(s, s.stances[0]);
  const PolyhedronVerification corner = VerifyPolyhedron(model, {Vec3(-1.5, 0.0, 3.0)}, {});
  EXPECT_TRUE(corner.certified) << corner.BriefReport();
  ASSERT_EQ(corner.vertex_evidence.size(), 1u);
  double force = 0.0;
  for (const auto& fj : corner.vertex_evidence[0].witness.forces)
    for (const Vec3& f : fj) force = std::max(force, f.norm());
  EXPECT_GT(force, 1e6 * VerifierOptions{}.force_bound * model.force_scale());

  // Off: the same failures, undiagnosed.
  VerifierOptions off;
  off.force_bound = 0.0;
  const PolyhedronVerification plain = VerifyRobustPolyhedron(s, 0, r, off);
  ASSERT_EQ(plain.failures.size(), v.failures.size());
  for (const auto& f : plain.failures) EXPECT_FALSE(f.beyond_force_bound);
  EXPECT_LT(plain.exact_lps, v.exact_lps);  // the diagnosis is one more exact LP per failure

  // A halfspace that bounded forces break too is not excused: the first failing one, 0.01 lower.
  OuterHalfspace lowered = {};
  for (const auto& h : r.projection.outer.halfspaces) {
    const OuterHalfspace candidate{Vec3(h.normal.x, h.normal.y, h.normal.z), h.offset, false};
    if (VerifyPolyhedron(model, {}, {candidate}, off).certified) continue;
    lowered = candidate;
    break;
  }
  ASSERT_FALSE(lowered.normal.isZero());
  lowered.offset -= 0.01;
  const PolyhedronVerification wrong = VerifyPolyhedron(model, {}, {lowered});
  ASSERT_EQ(CountKind(wrong, VerificationFailureKind::kHalfspaceInvalid), 1);
  EXPECT_FALSE(wrong.failures[0].beyond_force_bound);
  EXPECT_NE(wrong.failures[0].detail.find("still above the offset"), std::string::npos) << wrong.failures[0].detail;

  // An "empty" claim on a box that only the huge forces reach: kNotEmpty, diagnosed; on the
  // fuzzer's box it is not excused (bounded forces reach it).
  Scenario corner_box = s;
  corner_box.com_box = ComBox(Vec3(-1.5, -0.1, 2.8), Vec3(-1.3, 0.1, 3.0));
  ASSERT_EQ(ComputeRobustPolyhedron(corner_box, 0, FuzzerPrisms()).status(), ProjectionStatus::kEmpty);
  const PolyhedronVerification not_empty = VerifyEmptiness(RobustModel(corner_box, corner_box.stances[0]));
  ASSERT_EQ(CountKind(not_empty, VerificationFailureKind::kNotEmpty), 1);
  EXPECT_TRUE(not_empty.failures[0].beyond_force_bound) << not_empty.failures[0].detail;
  const PolyhedronVerification reachable = VerifyEmptiness(model);
  ASSERT_EQ(CountKind(reachable, VerificationFailureKind::kNotEmpty), 1);
  EXPECT_FALSE(reachable.failures[0].beyond_force_bound);

  // Validate: force_bound finite and ≥ 0.
  for (double bad : {-1.0, std::numeric_limits<double>::infinity(), std::nan("")}) {
    VerifierOptions o;
    o.force_bound = bad;
    std::string why;
    EXPECT_FALSE(o.Validate(&why));
    EXPECT_EQ(why.rfind("force_bound:", 0), 0u) << why;
  }
}

TEST(Verifier, VER_008_AStatusThatClaimsNothingIsNotCertified) {
  const Scenario s = Flat();
  const RobustModel model(s, s.stances[0]);
  for (ProjectionStatus status :
       {ProjectionStatus::kNumericalFailure, ProjectionStatus::kInvalidOptions, ProjectionStatus::kNotRun}) {
    const PolyhedronVerification v = VerifyClaim(model, status, {}, {});
    EXPECT_FALSE(v.certified);
    EXPECT_EQ(v.message.rfind("nothing to verify", 0), 0u) << v.message;
  }
  EXPECT_TRUE(VerifyClaim(model, ProjectionStatus::kIterationLimit, {Vec3(0, 0, 0.5)}, {}).certified);
}

// The done-when check at CI size: every floating polyhedron of a sample stance set and of a few
// random contact sets, both methods, is certified (bench/verifier_bench.cc runs the full sweep).
TEST(Verifier, VER_009_FloatingPolyhedraOfSamplesAndRandomSetsAreCertified) {
  const Scenario ridge = Sample("ridge");
  for (std::size_t i = 0; i < ridge.stances.size(); ++i)
    for (PolyhedronMethod method : {PolyhedronMethod::kProjection, PolyhedronMethod::kPrisms}) {
      RobustPolyhedronOptions o;
      o.method = method;
      const RobustPolyhedron r = ComputeRobustPolyhedron(ridge, i, o);
      const PolyhedronVerification v = VerifyRobustPolyhedron(ridge, i, r);
      EXPECT_TRUE(v.certified) << ridge.stances[i].name << " " << ToString(method) << ": " << v.BriefReport();
    }
  for (const Scenario& s : testing::RandomStanceScenarios(20261215, 2)) {
    RobustPolyhedronOptions o;
    o.method = PolyhedronMethod::kPrisms;
    const RobustPolyhedron r = ComputeRobustPolyhedron(s, 0, o);
    const PolyhedronVerification v = VerifyRobustPolyhedron(s, 0, r);
    EXPECT_TRUE(v.certified) << ToString(r.status()) << ": " << v.BriefReport();
  }
}

}  // namespace
}  // namespace polystance

namespace polystance {
namespace {

// ExactLp's precision boost (LPX-014) changes only the basis the exact simplex starts from: the
// same verdicts and exact LPs; on the ridge sample the long double bases certify more of them
// (measured: 8 → 13 of 13).
TEST(Verifier, LPX_014_PrecisionBoostGivesTheSameVerdictsFromBetterBases) {
  const Simplex<long double>::Options boost = PrecisionBoostOptions();
  EXPECT_EQ(boost.optimality_tolerance, 0.0L);
  EXPECT_EQ(boost.phase1_tolerance, 1e-12L);
  EXPECT_EQ(boost.primal_feasibility_tolerance, 0.0L);
  EXPECT_EQ(boost.max_iterations, 256);
  EXPECT_TRUE(boost.Validate(nullptr));
  const Scenario s = testing::Sample("ridge");
  RobustPolyhedronOptions fo;
  const RobustPolyhedron r = ComputeRobustPolyhedron(s, 0, fo);
  VerifierOptions off;
  off.exact.precision_boost = false;
  const PolyhedronVerification a = VerifyRobustPolyhedron(s, 0, r, off);
  const PolyhedronVerification b = VerifyRobustPolyhedron(s, 0, r);
  ASSERT_TRUE(a.certified) << a.message;
  ASSERT_TRUE(b.certified) << b.message;
  EXPECT_EQ(b.exact_lps, a.exact_lps);
  EXPECT_EQ(b.failures.size(), a.failures.size());
  EXPECT_GE(b.fast_certified, a.fast_certified);
  EXPECT_LE(b.fallbacks, a.fallbacks);
  EXPECT_LT(a.fast_certified, a.exact_lps);  // the double bases need exact pivots here
  EXPECT_GT(b.fast_certified, a.fast_certified);
}

}  // namespace
}  // namespace polystance
