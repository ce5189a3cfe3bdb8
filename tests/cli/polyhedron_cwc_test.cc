// `polystance polyhedron --method cwc [--arithmetic exact]` (spec/cli.md CLI-005, spec/cwc.md).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "polystance/testing/cli_runner.h"

namespace {

using polystance::testing::CliRun;

CliRun Polystance(const std::string& args) { return polystance::testing::RunCli(POLYSTANCE_CLI, args); }

TEST(PolyhedronCwcCli, CLI_005_CWC_007_ExactCwcJson) {
  const CliRun run = Polystance("polyhedron sample:flat_square --stance square --method cwc --arithmetic exact");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto out = nlohmann::json::parse(run.out);
  EXPECT_EQ(out["status"], "ok");
  EXPECT_EQ(out["method"], "cwc");
  EXPECT_EQ(out["arithmetic"], "exact");
  EXPECT_EQ(out["inner"], out["outer"]);
  EXPECT_EQ(out["inner"]["vertices"].size(), 8u);
  EXPECT_NEAR(out["inner"]["volume"].get<double>(), 0.017415, 1e-5);
  const auto& exact = out["exact"]["polytope"];
  ASSERT_EQ(exact["vertices"].size(), 8u);
  EXPECT_TRUE(exact["vertices"][0][0].is_string());
  EXPECT_EQ(exact["halfspaces"][0].size(), 4u);
  EXPECT_TRUE(exact["volume"].is_string());
  EXPECT_EQ(out["exact"]["halfspaces"].size(), 4u);  // the four slanted sides (CWC-001)
  EXPECT_EQ(out["cwc"]["lifted_coordinates"], 0);
  const CliRun text = Polystance("polyhedron sample:flat_square --method cwc --arithmetic exact --format text");
  EXPECT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("(exact)"), std::string::npos) << text.out;
}

TEST(PolyhedronCwcCli, CLI_005_CWC_006_ForceBoundedStance) {
  // A foot and the handrail (bilateral, fmax: 2 bounded points); wall_push takes ~30 s (cwc_bench).
  const CliRun run = Polystance("polyhedron sample:stairs_handrail --stance lift_lfoot --method cwc");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto out = nlohmann::json::parse(run.out);
  EXPECT_EQ(out["status"], "ok") << out["message"];
  EXPECT_EQ(out["cwc"]["lifted_coordinates"], 2);
  EXPECT_GT(out["cwc"]["dd_max_rays"].get<int>(), 0);
  EXPECT_GT(out["inner"]["volume"].get<double>(), 0.0);
}

}  // namespace
