// `polystance robust` run as a user runs it (spec/stability.md STB-010). The JSON evidence is
// re-checked here against the scenario data with RobustModel's checkers.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "polystance/core/samples.h"
#include "polystance/core/scenario_io.h"
#include "polystance/stability/robust_model.h"
#include "polystance/testing/cli_runner.h"

namespace polystance {
namespace {

using testing::CliRun;
using testing::ReadAll;

CliRun Polystance(const std::string& args) { return testing::RunCli(POLYSTANCE_CLI, args); }

Vec3 ToVec3(const nlohmann::json& j) { return Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>()); }

TEST(RobustCli, STB_010_RobustPointGivesACheckedWitness) {
  const CliRun run = Polystance("robust sample:wall_push --stance push --com 0,0,1");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto doc = nlohmann::json::parse(run.out);
  EXPECT_TRUE(doc["robust"].get<bool>());
  EXPECT_GE(doc["margin"].get<double>(), 0.0);
  ASSERT_TRUE(doc.contains("witness"));
  EXPECT_FALSE(doc.contains("certificate"));
  EXPECT_LE(doc["witness"]["newton_euler_residual"].get<double>(), 1e-9);
  // Rebuild the witness from the JSON and check it against the scenario, independently.
  const Scenario s = *LoadScenarioFromString(SampleScenarioText("wall_push")).scenario;
  const RobustModel model(s, s.stances[0]);
  RobustWitness witness;
  for (const auto& vertex : doc["witness"]["vertices"]) {
    std::vector<Vec3> forces;
    for (const auto& f : vertex["forces"]) forces.push_back(ToVec3(f["force"]));
    witness.forces.push_back(forces);
  }
  EXPECT_TRUE(model.CheckWitness(Vec3(0, 0, 1), witness).ok(1e-9));
  EXPECT_EQ(doc["witness"]["vertices"][0]["forces"][2]["contact"], "wall_high");
}

TEST(RobustCli, STB_010_NonRobustPointGivesACheckedCertificate) {
  const CliRun run = Polystance("robust sample:flat_square --stance square --com 0.09,0,0.75");
  ASSERT_EQ(run.status, 0) << run.err;  // a mathematical outcome, not an error
  const auto doc = nlohmann::json::parse(run.out);
  EXPECT_FALSE(doc["robust"].get<bool>());
  EXPECT_LT(doc["margin"].get<double>(), 0.0);
  ASSERT_TRUE(doc.contains("certificate"));
  const Scenario s = *LoadScenarioFromString(SampleScenarioText("flat_square")).scenario;
  const RobustModel model(s, s.stances[0]);
  RobustCertificate certificate;
  for (const auto& m : doc["certificate"]["multipliers"]) {
    Eigen::Matrix<double, 6, 1> v;
    v << ToVec3(m["force"]), ToVec3(m["moment"]);
    certificate.multipliers.push_back(v);
  }
  EXPECT_TRUE(model.CheckCertificate(Vec3(0.09, 0, 0.75), certificate).valid(1e-12));
}

TEST(RobustCli, STB_010_UsageErrorsNameTheOption) {
  CliRun run = Polystance("robust sample:flat_square --stance nope --com 0,0,1");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("--stance"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("square"), std::string::npos) << run.err;  // lists the known stances
  for (const char* bad : {"0,0", "0,0,1,2", "a,b,c", "0,nan,1", "1e999,0,0", ""}) {
    run = Polystance(std::string("robust sample:flat_square --stance square --com '") + bad + "'");
    EXPECT_EQ(run.status, 2) << bad;
    EXPECT_NE(run.err.find("--com"), std::string::npos) << bad << ": " << run.err;
  }
  EXPECT_EQ(Polystance("robust sample:flat_square --com 0,0,1").status, 2);  // --stance missing
  const CliRun text = Polystance("robust sample:flat_square --stance square --com 0,0,0.5 --format text");
  EXPECT_EQ(text.status, 0);
  EXPECT_EQ(text.out.rfind("robust:", 0), 0u) << text.out;
}

}  // namespace
}  // namespace polystance
