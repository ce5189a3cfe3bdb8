// `polystance polyhedron --arithmetic exact` (spec/cli.md CLI-005, spec/exact_polyhedron.md).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "polystance/testing/cli_runner.h"

namespace {

using polystance::testing::CliRun;

CliRun Polystance(const std::string& args) { return polystance::testing::RunCli(POLYSTANCE_CLI, args); }

TEST(PolyhedronExactCli, CLI_005_EXP_001_ExactArithmeticJson) {
  for (const std::string loop : {"floating", "exact"}) {
    const CliRun run = Polystance("polyhedron sample:flat_square --stance square --precision 0 --arithmetic exact --exact-loop " + loop);
    ASSERT_EQ(run.status, 0) << run.err;
    const auto out = nlohmann::json::parse(run.out);
    EXPECT_EQ(out["status"], "ok");
    EXPECT_EQ(out["arithmetic"], "exact");
    EXPECT_EQ(out["exact"]["loop"], loop);
    const auto& inner = out["exact"]["inner"];
    ASSERT_EQ(inner["vertices"].size(), 8u);
    EXPECT_EQ(inner["vertices"][0].size(), 3u);
    EXPECT_TRUE(inner["vertices"][0][0].is_string());
    EXPECT_EQ(inner["halfspaces"][0].size(), 4u);
    if (loop == "exact") {
      EXPECT_EQ(out["exact"]["gap_volume"], "0");  // a polytope, recovered exactly
      EXPECT_EQ(inner["volume"], out["exact"]["outer"]["volume"]);
    } else {  // the exact vertices, cut by rounded directions (EXP-001)
      EXPECT_NE(out["exact"]["gap_volume"], "0");
      EXPECT_LE(out["gap"]["volume"].get<double>(), 1e-15);
    }
    EXPECT_NEAR(out["inner"]["volume"].get<double>(), 0.017415, 1e-5);
    EXPECT_EQ(out["inner"]["vertices"].size(), 8u);
    EXPECT_EQ(out["exact"]["certified_queries"].get<int>() + out["exact"]["fallback_queries"].get<int>(),
              out["lp_solves"].get<int>());
    EXPECT_GE(out["exact"]["boost_iterations"].get<long>(), 0);  // EXP-006
    EXPECT_GE(out["exact"]["boost_lp_ms"].get<double>(), 0.0);
  }
  // Exact arithmetic needs the projection method; unknown loops and arithmetics are usage errors.
  EXPECT_EQ(Polystance("polyhedron sample:flat_square --arithmetic exact --method prisms").status, 2);
  EXPECT_EQ(Polystance("polyhedron sample:flat_square --arithmetic exact --exact-loop sometimes").status, 2);
  const CliRun text = Polystance("polyhedron sample:flat_square --arithmetic exact --format text");
  EXPECT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("(exact)"), std::string::npos);
}

}  // namespace
