// The exact-cone oracle (spec/cone_oracle.md ECO-*): every verdict is checked against the scenario
// data (RobustModel::CheckWitness) and, where the answer is known, against the closed form.
#include "polystance/cone_oracle/exact_cone_oracle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <tuple>

#include "cone_oracle/cone_parametrization.h"
#include "polystance/stability/robust_lp.h"
#include "polystance/testing/random_stances.h"
#include "polystance/testing/scenario_builders.h"

namespace polystance {
namespace {

using internal::EncodeForce;
using internal::LocalForce;
using internal::ProjectOntoCone;
using internal::PointData;

constexpr double kG = 9.81;

// Every force of a result, found or not, lies in its exact cone with bounds (ECO-001), checked
// here independently of CheckWitness.
void ExpectForcesInCones(const RobustModel& model, const ExactConeResult& r) {
  ASSERT_EQ(r.forces.forces.size(), model.num_vertices());
  for (const auto& forces : r.forces.forces) {
    ASSERT_EQ(forces.size(), model.num_points());
    for (std::size_t i = 0; i < forces.size(); ++i) {
      const ContactPoint& p = model.points()[i];
      const double fn = p.normal().dot(forces[i]);
      const double ft = (forces[i] - fn * p.normal()).norm();
      const double scale = 1e-14 * (1.0 + forces[i].norm());
      EXPECT_LE(ft, p.friction * fn + scale);
      EXPECT_GE(fn, p.bounds.min - scale);
      if (std::isfinite(p.bounds.max)) {
        EXPECT_LE(fn, p.bounds.max + scale);
      }
    }
  }
  EXPECT_LE(r.check.cone_violation, 1e-12);
}

void ExpectFound(const RobustModel& model, const Vec3& c, const ExactConeResult& r) {
  ASSERT_EQ(r.status, ExactConeStatus::kFound) << c.transpose() << ": " << r.message;
  const WitnessCheck again = model.CheckWitness(c, r.forces);  // recomputed here, not taken from r
  EXPECT_LE(again.newton_euler_residual, 1e-9);
  EXPECT_LE(again.cone_violation, 1e-12);
  EXPECT_EQ(again.newton_euler_residual, r.check.newton_euler_residual);
  for (const auto& v : r.vertices) EXPECT_TRUE(v.found);
  ExpectForcesInCones(model, r);
}

void ExpectNotFound(const RobustModel& model, const Vec3& c, const ExactConeResult& r) {
  ASSERT_EQ(r.status, ExactConeStatus::kNotFound) << c.transpose();
  EXPECT_GT(model.CheckWitness(c, r.forces).newton_euler_residual, 1e-9);
  EXPECT_NE(r.message.find("does not prove"), std::string::npos) << r.message;
  ExpectForcesInCones(model, r);
}

Scenario SinglePoint(double mu, const Vec3& acceleration) {
  Scenario s;
  s.name = "single";
  s.mass = 50.0;
  s.com_box = ComBox(Vec3(-2, -2, 0), Vec3(2, 2, 2));
  s.acceleration_polytope = AccelerationPolytope({acceleration});
  s.stances = {Stance{"one", {Contact::Point("p", Vec3::Zero(), Mat3::Identity(), mu)}, StanceAction::kInitial,
                      std::nullopt}};
  return s;
}

// ECO-001: parameters → forces in the cone, smooth with the analytic Jacobian, and onto the cone.
TEST(ExactConeMap, ECO_001_EveryParameterIsAForceInTheCone) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const double range : {std::numeric_limits<double>::infinity(), 80.0}) {
    PointData p;
    p.frame = FrameFromNormal(Vec3(0.3, -0.2, 1.0).normalized());
    p.mu = 0.7;
    p.fmin = 5.0;
    p.range = range;
    p.force_unit = 40.0;
    for (int trial = 0; trial < 2000; ++trial) {
      const double spread = trial < 1000 ? 3.0 : 1e3;  // far from the origin too: the map is periodic
      const double theta[3] = {spread * u(rng), spread * u(rng), spread * u(rng)};
      const Vec3 local = LocalForce(p, theta, nullptr);
      EXPECT_GE(local.z(), p.fmin);
      if (std::isfinite(range)) {
        EXPECT_LE(local.z(), p.fmin + range * (1 + 1e-15));
      }
      EXPECT_LE(local.head<2>().norm(), p.mu * local.z() * (1 + 1e-15));
    }
  }
}

TEST(ExactConeMap, ECO_001_AnalyticJacobianMatchesCentralDifferences) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-2, 2);
  for (const double range : {std::numeric_limits<double>::infinity(), 30.0}) {
    PointData p;
    p.frame = Mat3::Identity();
    p.mu = 0.6;
    p.fmin = 1.0;
    p.range = range;
    p.force_unit = 25.0;
    for (int trial = 0; trial < 300; ++trial) {
      // Near ρ = 0 (the series branches) and everywhere else.
      const double shrink = trial % 3 == 0 ? 1e-3 : trial % 3 == 1 ? 0.04 : 1.0;
      double theta[3] = {u(rng), shrink * u(rng), shrink * u(rng)};
      Mat3 jacobian;
      LocalForce(p, theta, &jacobian);
      for (int k = 0; k < 3; ++k) {
        const double h = 1e-6;
        double plus[3] = {theta[0], theta[1], theta[2]}, minus[3] = {theta[0], theta[1], theta[2]};
        plus[k] += h;
        minus[k] -= h;
        const Vec3 numeric = (LocalForce(p, plus, nullptr) - LocalForce(p, minus, nullptr)) / (2 * h);
        EXPECT_LE((numeric - jacobian.col(k)).norm(), 1e-7 * (1.0 + numeric.norm())) << trial << " " << k;
      }
    }
  }
}

TEST(ExactConeMap, ECO_001_OntoTheClosedConeBoundaryIncluded) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  for (const double range : {std::numeric_limits<double>::infinity(), 50.0}) {
    PointData p;
    p.frame = Mat3::Identity();
    p.mu = 0.8;
    p.fmin = 2.0;
    p.range = range;
    p.force_unit = 10.0;
    for (int trial = 0; trial < 500; ++trial) {
      // A target force in the cone; the last ones on its surface and on the bounds.
      const double fraction = trial < 400 ? unit(rng) : 1.0;
      const double normal = p.fmin + (std::isfinite(range) ? range * (trial < 450 ? unit(rng) : 1.0) : 100 * unit(rng));
      const double angle = 2 * std::numbers::pi * unit(rng);
      const Vec3 target(p.mu * normal * fraction * std::cos(angle), p.mu * normal * fraction * std::sin(angle), normal);
      // The preimage of ECO-001.
      double theta[3];
      EncodeForce(p, normal - p.fmin, fraction, Eigen::Vector2d(std::cos(angle), std::sin(angle)), theta);
      EXPECT_LE((LocalForce(p, theta, nullptr) - target).norm(), 1e-12 * (1 + target.norm())) << trial;
    }
  }
}

// ECO-003: the escape's projection onto the cone with bounds is the Euclidean projection:
// (x − Πx)ᵀ(z − Πx) ≤ 0 for every z of the set.
TEST(ExactConeMap, ECO_003_ProjectionOntoTheConeWithBounds) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1), unit(0, 1);
  for (const auto& [fmin, range, mu] : {std::tuple{0.0, std::numeric_limits<double>::infinity(), 0.6},
                                        {3.0, 10.0, 0.8}, {0.0, 5.0, 0.0}, {2.0, std::numeric_limits<double>::infinity(), 1.5}}) {
    PointData p;
    p.fmin = fmin;
    p.range = range;
    p.mu = mu;
    for (int trial = 0; trial < 400; ++trial) {
      const Vec3 x(20 * u(rng), 20 * u(rng), 20 * u(rng));
      const Vec3 y = ProjectOntoCone(p, x);
      EXPECT_LE(y.head<2>().norm(), mu * y.z() + 1e-12);
      EXPECT_GE(y.z(), fmin - 1e-12);
      if (std::isfinite(range)) {
        EXPECT_LE(y.z(), fmin + range + 1e-12);
      }
      for (int k = 0; k < 20; ++k) {
        const double n = fmin + (std::isfinite(range) ? range : 30.0) * unit(rng);
        const double a = 2 * std::numbers::pi * unit(rng), r = mu * n * unit(rng);
        const Vec3 z(r * std::cos(a), r * std::sin(a), n);
        EXPECT_LE((x - y).dot(z - y), 1e-9 * (1 + x.squaredNorm())) << x.transpose() << " -> " << y.transpose();
      }
    }
  }
}

// ECO-002 + ECO-004: interior points of the analytic set are found, with a checked witness.
TEST(ExactConeOracle, ECO_002_ECO_004_FlatSquareInteriorPointsAreFound) {
  const Scenario s = testing::Sample("flat_square");
  ExactConeOracle oracle(RobustModel(s, s.stances[0]));
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1), z(0.2, 1.2);
  for (int trial = 0; trial < 60; ++trial) {
    const double cz = z(rng);
    const double half = (0.1 - 0.5 * cz / kG) * (1 - 1e-4);
    const Vec3 c(half * u(rng), half * u(rng), cz);
    const ExactConeResult r = oracle.Find(c);
    ExpectFound(oracle.model(), c, r);
    EXPECT_GE(r.time_ms, 0.0);
    EXPECT_EQ(r.vertices.size(), 4u);
  }
  // The corners of the cross-section, shrunk by 1e−4.
  for (const double cz : {0.2, 0.7, 1.2}) {
    const double half = (0.1 - 0.5 * cz / kG) * (1 - 1e-4);
    for (const auto& [sx, sy] : {std::pair{1, 1}, {1, -1}, {-1, 1}, {-1, -1}}) {
      const Vec3 c(sx * half, sy * half, cz);
      ExpectFound(oracle.model(), c, oracle.Find(c));
    }
  }
}

TEST(ExactConeOracle, ECO_004_BeyondTheFaceOrFarOutsideIsNotFound) {
  const Scenario s = testing::Sample("flat_square");
  const RobustModel model(s, s.stances[0]);
  for (const double cz : {0.2, 0.6, 1.1}) {
    const double half = 0.1 - 0.5 * cz / kG;
    for (const Vec3& c : {Vec3(half + 1e-4, 0, cz), Vec3(0, -half - 1e-4, cz), Vec3(-half - 1e-4, 0.5 * half, cz)})
      ExpectNotFound(model, c, FindExactConeForces(model, c));
  }
  // Far outside every support: some vertex of G cannot be balanced, the message says which.
  const Vec3 far(2.0, 0.0, 0.5);
  const ExactConeResult r = FindExactConeForces(model, far);
  ExpectNotFound(model, far, r);
  EXPECT_NE(r.message.find("vertex 0"), std::string::npos) << r.message;
  for (const auto& v : r.vertices) {
    EXPECT_FALSE(v.found);
    EXPECT_EQ(v.starts_tried, ExactConeOptions::kMaxStarts);
    EXPECT_GT(v.newton_euler_residual, 1e-3);
    // The phase-I rescue ran and stopped on its bound σ − ν/τ > 0 before its budget (ECO-007).
    EXPECT_FALSE(v.feasible_start);
    EXPECT_GT(v.feasibility_steps, 0);
    EXPECT_LT(v.feasibility_steps, ExactConeOptions{}.feasibility_iterations);
  }
}

// ECO-002: not_found is no proof: a robust point with a 1-iteration, 1-start budget is not found.
TEST(ExactConeOracle, ECO_002_NotFoundIsNotAProofOfNonRobustness) {
  const Scenario s = testing::Sample("flat_square");
  const RobustModel model(s, s.stances[0]);
  const Vec3 c(0.03, -0.02, 0.6);
  ExactConeOptions starved;
  starved.max_iterations = 1;
  starved.starts = 1;
  starved.escapes = 0;
  starved.centering_iterations = 0;
  starved.feasibility_iterations = 0;
  const ExactConeResult poor = FindExactConeForces(model, c, starved);
  EXPECT_EQ(poor.status, ExactConeStatus::kNotFound);
  EXPECT_LE(poor.iterations, 4);  // one per vertex
  ExpectForcesInCones(model, poor);
  ExpectFound(model, c, FindExactConeForces(model, c));
  EXPECT_TRUE(IsRobust(s.stances[0], s, c, false).robust);
}

// ECO-003: deterministic, the starts are tried in order and counted, the budget is respected.
TEST(ExactConeOracle, ECO_003_DeterministicStartsAndBudget) {
  for (const char* name : {"flat_square", "ridge", "wall_push", "stairs_handrail"}) {
    const Scenario s = testing::Sample(name);
    for (std::size_t k = 0; k < s.stances.size(); ++k) {
      const RobustModel model(s, s.stances[k]);
      // A CoM from the LP's polyhedron (its centre of support points), its verdict compared below.
      RobustLp lp{RobustModel(model)};
      const SupportResult up = lp.Support(Vec3(0, 0, 1)), down = lp.Support(Vec3(0, 0, -1));
      if (up.status != LpStatus::kOptimal || down.status != LpStatus::kOptimal) continue;
      const Vec3 c = 0.5 * (up.point + down.point);
      ExactConeOracle oracle{RobustModel(model)};
      const ExactConeResult first = oracle.Find(c);
      const ExactConeResult second = oracle.Find(c);
      const ExactConeResult fresh = FindExactConeForces(model, c);
      for (std::size_t j = 0; j < model.num_vertices(); ++j)
        for (std::size_t i = 0; i < model.num_points(); ++i) {
          EXPECT_EQ(first.forces.forces[j][i], second.forces.forces[j][i]);
          EXPECT_EQ(first.forces.forces[j][i], fresh.forces.forces[j][i]);
        }
      EXPECT_EQ(first.iterations, fresh.iterations);
      int iterations = 0;
      for (const auto& v : first.vertices) {
        EXPECT_GE(v.starts_tried, 1);
        EXPECT_LE(v.starts_tried, ExactConeOptions::kMaxStarts);
        // The phase-I rescue (ECO-007), when it ran, adds one more Levenberg–Marquardt run.
        EXPECT_LE(v.iterations, (v.starts_tried * (1 + oracle.options().escapes) + (v.feasible_start ? 1 : 0)) *
                                    oracle.options().max_iterations);
        EXPECT_LE(v.feasibility_steps, oracle.options().feasibility_iterations);
        iterations += v.iterations;
      }
      EXPECT_EQ(iterations, first.iterations);
      // The midpoint of two robust points is robust for the linearized cones, hence for the exact ones.
      ExpectFound(model, c, first);
      // A single start still answers, deterministically.
      ExactConeOptions one;
      one.starts = 1;
      const ExactConeResult single = FindExactConeForces(model, c, one);
      for (const auto& v : single.vertices) EXPECT_EQ(v.starts_tried, 1);
    }
  }
}

// ECO-005: the exact cone admits a force the linearized one does not (between two generators).
TEST(ExactConeOracle, ECO_005_ExactConesAdmitWhatTheLinearizedDoNot) {
  const double mu = 0.5, ratio = 0.48, angle = std::numbers::pi / 8;  // μ cos(π/8) = 0.462 < 0.48 < μ
  const Vec3 a(ratio * kG * std::cos(angle), ratio * kG * std::sin(angle), 0.0);
  const Scenario s = SinglePoint(mu, a);
  const RobustModel model(s, s.stances[0]);
  const Vec3 c = 0.8 * (a - s.gravity).normalized();  // on the line of action through the contact
  const RobustnessResult lp = IsRobust(s.stances[0], s, c, false);
  ASSERT_FALSE(lp.robust);
  EXPECT_TRUE(lp.certificate_check.valid(1e-12));
  const ExactConeResult exact = FindExactConeForces(model, c);
  ExpectFound(model, c, exact);
  const Vec3& f = exact.forces.forces[0][0];
  EXPECT_LE((f - model.required_forces()[0]).norm(), 1e-8 * f.norm());  // the only balancing force
  // Off the line of action the moment cannot balance.
  const Vec3 off = c + Vec3(1e-3, 0, 0);
  ExpectNotFound(model, off, FindExactConeForces(model, off));
  // Beyond the exact cone (ratio 0.52 > μ): no force at all.
  const Vec3 steep(0.52 * kG, 0, 0);
  const Scenario t = SinglePoint(mu, steep);
  const RobustModel steep_model(t, t.stances[0]);
  const Vec3 on_line = 0.8 * (steep - t.gravity).normalized();
  ExpectNotFound(steep_model, on_line, FindExactConeForces(steep_model, on_line));
}

// ECO-007 regression (cone_oracle_prop at a random seed, 2026-12-21): random set 593242133 of
// RandomStanceScenario, a CoM 1 mm inside a vertex of the prism polyhedron, 0.8 m beside the
// contacts and at their feet. Balancing a = (0.36, 0, 0) needs internal forces ≈ 7× the weight
// between opposed contacts, inside a feasible set thin in most directions. Every start's centring
// stalled at the cones' boundary (steps halved to 1e−6) and Levenberg–Marquardt then stopped at a
// residual 1.4e−4, even with 10× the budgets. The phase-I barrier keeps A f = b and finds forces
// strictly inside (σ ≈ −9e−4 F) in ≈ 50 Newton steps.
TEST(ExactConeOracle, ECO_005_ECO_007_PhaseOneFindsForcesWhereEveryStartStalledRegression) {
  std::mt19937 rng(593242133);
  const Scenario s = testing::RandomStanceScenario(rng);
  const RobustModel model(s, s.stances[0]);
  const Vec3 c(-0.30979710259609861, -1.0436049041966977, 0.00051450172589074562);
  ASSERT_TRUE(IsRobust(s.stances[0], s, c, false).robust);  // linearized ⊆ exact: forces exist
  const ExactConeResult r = FindExactConeForces(model, c);
  ExpectFound(model, c, r);
  EXPECT_TRUE(r.vertices[0].feasible_start);
  EXPECT_GT(r.vertices[0].feasibility_steps, 0);
  EXPECT_LE(r.vertices[0].feasibility_steps, ExactConeOptions{}.feasibility_iterations);
  // Without the rescue the starts alone miss vertex 0.
  ExactConeOptions starts_only;
  starts_only.feasibility_iterations = 0;
  const ExactConeResult missed = FindExactConeForces(model, c, starts_only);
  ExpectNotFound(model, c, missed);
  EXPECT_NE(missed.message.find("vertex 0"), std::string::npos) << missed.message;
  EXPECT_EQ(missed.vertices[0].feasibility_steps, 0);
}

// ECO-006: invalid input names its field; invalid options are a status; the constructor throws.
TEST(ExactConeOracle, ECO_006_BadInputNamesTheField) {
  const Scenario s = testing::Sample("flat_square");
  const RobustModel model(s, s.stances[0]);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (const Vec3& bad : {Vec3(nan, 0, 0.5), Vec3(0, inf, 0.5), Vec3(0, 0, -inf)}) {
    try {
      FindExactConeForces(model, bad);
      ADD_FAILURE() << "no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind("com:", 0), 0u) << e.what();
    }
    ExactConeOracle oracle{RobustModel(model)};
    EXPECT_THROW(oracle.Find(bad), std::invalid_argument);
  }
  struct Case {
    ExactConeOptions options;
    const char* field;
  };
  std::vector<Case> cases;
  auto add = [&cases](const char* field, auto edit) {
    ExactConeOptions o;
    edit(o);
    cases.push_back({o, field});
  };
  add("options.max_iterations", [](ExactConeOptions& o) { o.max_iterations = 0; });
  add("options.starts", [](ExactConeOptions& o) { o.starts = 0; });
  add("options.starts", [](ExactConeOptions& o) { o.starts = ExactConeOptions::kMaxStarts + 1; });
  add("options.escapes", [](ExactConeOptions& o) { o.escapes = -1; });
  add("options.centering_iterations", [](ExactConeOptions& o) { o.centering_iterations = -1; });
  add("options.escape_iterations", [](ExactConeOptions& o) { o.escape_iterations = 0; });
  add("options.feasibility_iterations", [](ExactConeOptions& o) { o.feasibility_iterations = -1; });
  add("options.residual_tolerance", [](ExactConeOptions& o) { o.residual_tolerance = 0.0; });
  add("options.residual_tolerance", [nan](ExactConeOptions& o) { o.residual_tolerance = nan; });
  add("options.cone_tolerance", [](ExactConeOptions& o) { o.cone_tolerance = -1e-12; });
  add("options.cone_tolerance", [inf](ExactConeOptions& o) { o.cone_tolerance = inf; });
  for (const Case& bad : cases) {
    std::string why;
    EXPECT_FALSE(bad.options.Validate(&why));
    EXPECT_EQ(why.rfind(bad.field, 0), 0u) << why;
    const ExactConeResult r = FindExactConeForces(model, Vec3(0, 0, 0.5), bad.options);
    EXPECT_EQ(r.status, ExactConeStatus::kInvalidOptions);
    EXPECT_STREQ(ToString(r.status), "invalid_options");
    EXPECT_EQ(r.message, why);
    EXPECT_EQ(r.iterations, 0);
    EXPECT_TRUE(r.forces.forces.empty());
    try {
      ExactConeOracle oracle(RobustModel(model), bad.options);
      ADD_FAILURE() << "no exception for " << bad.field;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), why);
    }
  }
  EXPECT_TRUE(ExactConeOptions{}.Validate(nullptr));
  EXPECT_STREQ(ToString(ExactConeResult{}.status), "not_run");
}

TEST(ExactConeOracle, ECO_006_ZeroFriction) {
  // Only normal forces: a vertical G is balanced over the support, a horizontal acceleration never.
  Scenario s = testing::FlatSquare(0.1, 0.0, 0.5, Vec3(-1, -1, 0.2), Vec3(1, 1, 1.2));
  s.acceleration_polytope = AccelerationPolytope({Vec3::Zero(), Vec3(0, 0, 2.0), Vec3(0, 0, -3.0)});
  const RobustModel vertical(s, s.stances[0]);
  const Vec3 c(0.05, -0.07, 0.8);
  const ExactConeResult r = FindExactConeForces(vertical, c);
  ExpectFound(vertical, c, r);
  for (const auto& forces : r.forces.forces)
    for (const Vec3& f : forces) EXPECT_EQ(f.head<2>().norm(), 0.0);
  ExpectNotFound(vertical, Vec3(0.12, 0, 0.8), FindExactConeForces(vertical, Vec3(0.12, 0, 0.8)));
  const Scenario h = testing::FlatSquare(0.1, 0.0, 0.5, Vec3(-1, -1, 0.2), Vec3(1, 1, 1.2));
  const RobustModel horizontal(h, h.stances[0]);
  ExpectNotFound(horizontal, Vec3(0, 0, 0.5), FindExactConeForces(horizontal, Vec3(0, 0, 0.5)));
}

TEST(ExactConeOracle, ECO_006_ForceBounds) {
  // G = {0}, CoM over the centre: the equal share m|g|/4 = 142.25 N per point is the only answer.
  const double share = 58.0 * kG / 4;
  auto with_bounds = [](NormalForceBounds bounds) {
    Scenario s = testing::FlatSquare(0.1, 0.6, 0.0, Vec3(-1, -1, 0.2), Vec3(1, 1, 1.2));
    s.acceleration_polytope = AccelerationPolytope({Vec3::Zero()});
    for (Contact& c : s.stances[0].contacts)
      c = Contact::Point(c.name(), c.position(), c.frame(), c.friction(), bounds);
    return s;
  };
  const Vec3 centre(0, 0, 0.5);
  for (const double fmax : {1.01 * share, 2 * share}) {
    const Scenario s = with_bounds({0.0, fmax});
    const RobustModel model(s, s.stances[0]);
    ExpectFound(model, centre, FindExactConeForces(model, centre));
  }
  {
    const Scenario s = with_bounds({0.0, 0.99 * share});  // Σ fmax < m|g|
    const RobustModel model(s, s.stances[0]);
    ExpectNotFound(model, centre, FindExactConeForces(model, centre));
  }
  {
    const Scenario s = with_bounds({0.7 * share, std::numeric_limits<double>::infinity()});
    const RobustModel model(s, s.stances[0]);
    const Vec3 c(0.02, 0.01, 0.5);  // off-centre: the bound fmin is active on the far points
    const ExactConeResult r = FindExactConeForces(model, c);
    ExpectFound(model, c, r);
    ExpectNotFound(model, Vec3(0.09, 0.0, 0.5), FindExactConeForces(model, Vec3(0.09, 0.0, 0.5)));
  }
  {
    const Scenario s = with_bounds({1.01 * share, std::numeric_limits<double>::infinity()});  // Σ fmin > m|g|
    const RobustModel model(s, s.stances[0]);
    ExpectNotFound(model, centre, FindExactConeForces(model, centre));
  }
}

TEST(ExactConeOracle, ECO_006_SingleContactAndNoContacts) {
  // One point, G = {0}: found exactly above the point, not found beside it.
  const Scenario s = SinglePoint(0.5, Vec3::Zero());
  const RobustModel model(s, s.stances[0]);
  ExpectFound(model, Vec3(0, 0, 1), FindExactConeForces(model, Vec3(0, 0, 1)));
  ExpectNotFound(model, Vec3(0.01, 0, 1), FindExactConeForces(model, Vec3(0.01, 0, 1)));
  // No contact points: found iff every w_j = 0 (zero gravity and G = {0}).
  Scenario none = s;
  none.stances[0].contacts.clear();
  const RobustModel empty(none, none.stances[0]);
  const ExactConeResult falls = FindExactConeForces(empty, Vec3(0, 0, 1));
  EXPECT_EQ(falls.status, ExactConeStatus::kNotFound);
  EXPECT_EQ(falls.iterations, 0);
  none.gravity = Vec3::Zero();
  const RobustModel floating(none, none.stances[0]);
  EXPECT_EQ(FindExactConeForces(floating, Vec3(0, 0, 1)).status, ExactConeStatus::kFound);
}

}  // namespace
}  // namespace polystance
