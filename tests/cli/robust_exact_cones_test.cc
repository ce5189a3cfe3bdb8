// `polystance robust … --exact-cones` run as a user runs it (spec/cli.md CLI-010, spec/cone_oracle.md
// ECO-002): the exact-cone forces of the JSON are re-checked here against the scenario data.
#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "polystance/core/samples.h"
#include "polystance/core/scenario_io.h"
#include "polystance/testing/cli_runner.h"

namespace polystance {
namespace {

using testing::CliRun;

CliRun Polystance(const std::string& args) { return testing::RunCli(POLYSTANCE_CLI, args); }

Vec3 ToVec3(const nlohmann::json& j) { return Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>()); }

TEST(RobustExactConesCli, CLI_010_RobustPointHasExactConeForcesThatBalance) {
  const CliRun run = Polystance("robust sample:flat_square --stance square --com 0.02,-0.01,0.6 --exact-cones");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto doc = nlohmann::json::parse(run.out);
  EXPECT_TRUE(doc["robust"].get<bool>());
  ASSERT_TRUE(doc.contains("exact_cones"));
  const auto& exact = doc["exact_cones"];
  EXPECT_EQ(exact["status"], "found");
  EXPECT_LE(exact["newton_euler_residual"].get<double>(), 1e-9);
  EXPECT_LE(exact["cone_violation"].get<double>(), 1e-12);
  EXPECT_GE(exact["iterations"].get<int>(), 0);
  EXPECT_GE(exact["time_ms"].get<double>(), 0.0);
  EXPECT_FALSE(exact["message"].get<std::string>().empty());
  // Newton–Euler and the cones from the JSON alone: flat_square has normals +z, μ = 10, m = 58 kg.
  const Scenario s = *LoadScenarioFromString(SampleScenarioText("flat_square")).scenario;
  const Vec3 c(0.02, -0.01, 0.6);
  ASSERT_EQ(exact["forces"].size(), s.acceleration_polytope.vertices().size());
  for (const auto& vertex : exact["forces"]) {
    const Vec3 w = s.mass * (ToVec3(vertex["acceleration"]) - s.gravity);
    Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
    ASSERT_EQ(vertex["forces"].size(), 4u);
    for (const auto& point : vertex["forces"]) {
      const Vec3 f = ToVec3(point["force"]);
      force += f;
      moment += ToVec3(point["position"]).cross(f);
      EXPECT_GE(f.z(), 0.0);
      EXPECT_LE(f.head<2>().norm(), 10.0 * f.z() * (1 + 1e-12));
      EXPECT_TRUE(point.contains("contact"));
    }
    EXPECT_LE((force - w).norm(), 1e-7 * w.norm());
    EXPECT_LE((moment - c.cross(w)).norm(), 1e-7 * w.norm());
  }
}

TEST(RobustExactConesCli, CLI_010_OutsideIsNotFoundWithExitZero) {
  const CliRun run = Polystance("robust sample:flat_square --stance square --com 0.5,0,0.6 --exact-cones --no-margin");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto doc = nlohmann::json::parse(run.out);
  EXPECT_FALSE(doc["robust"].get<bool>());
  EXPECT_EQ(doc["exact_cones"]["status"], "not_found");
  EXPECT_GT(doc["exact_cones"]["newton_euler_residual"].get<double>(), 1e-9);
  EXPECT_NE(doc["exact_cones"]["message"].get<std::string>().find("does not prove"), std::string::npos);
}

TEST(RobustExactConesCli, CLI_010_OnlyWithTheFlagTextAndUsageErrors) {
  const CliRun plain = Polystance("robust sample:flat_square --stance square --com 0,0,0.6");
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_FALSE(nlohmann::json::parse(plain.out).contains("exact_cones"));
  const CliRun text = Polystance("robust sample:flat_square --stance square --com 0,0,0.6 --exact-cones --format text");
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("exact cones: found"), std::string::npos) << text.out;
  const CliRun bad = Polystance("robust sample:flat_square --stance square --com 0,nan,0.6 --exact-cones");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.err.rfind("--com:", 0), 0u) << bad.err;
}

}  // namespace
}  // namespace polystance
