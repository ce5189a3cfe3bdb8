// `polystance mpc` end to end on the real scenarios (spec/mpc.md MPC-020): the JSON of DESIGN.md §8
// re-checked from the data (K + 1 points, stance indices, timings), and usage errors exit 2.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "polystance/mpc/timing.h"

namespace polystance::mpc {
namespace {

struct CliRun {
  int exit_code = -1;
  std::string out;
};

CliRun RunCli(const std::string& args) {
  const std::string command = std::string(POLYSTANCE_CLI) + " " + args + " 2>/dev/null";
  CliRun r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe)) r.out += buffer.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string Scenario(const std::string& name) {
  return std::string(POLYSTANCE_SOURCE_DIR) + "/scenarios/" + name + ".json";
}

TEST(MpcCli, MPC_020_JsonOnRidgeAndStairs) {
  for (const std::string name : {"ridge", "stairs_handrail"}) {
    double fast_cost = 0.0;
    for (const std::string search : {"fast", "exhaustive", "mintim"}) {
      const CliRun run = RunCli("mpc " + Scenario(name) + " --horizon 8 --lookahead 2 --search " + search);
      ASSERT_EQ(run.exit_code, 0) << name << " " << search;
      const nlohmann::json j = nlohmann::json::parse(run.out);
      ASSERT_EQ(j["status"], "ok") << j.dump();
      const auto& trajectory = j["trajectory"];
      ASSERT_EQ(trajectory.size(), 9u);
      Timing t;
      t.size = static_cast<int>(j["timings"].size());
      ASSERT_EQ(t.size, 2);
      for (int i = 0; i < t.size; ++i) t.tau[i] = j["timings"][i].get<int>();
      std::string why;
      EXPECT_TRUE(IsValidTiming(t, 8, &why)) << why;
      for (int k = 0; k <= 8; ++k) {
        EXPECT_NEAR(trajectory[k]["t"].get<double>(), k * 0.15, 1e-12);
        EXPECT_EQ(trajectory[k]["stance"].get<int>(), t.StanceOffset(k));
        EXPECT_EQ(trajectory[k]["c"].size(), 3u);
      }
      EXPECT_GE(j["qp_solves"].get<int>(), 1);
      EXPECT_GE(j["time_ms"].get<double>(), 0.0);
      const double cost = j["cost"].get<double>();
      if (search == "fast") fast_cost = cost;
      if (search == "exhaustive") {
        EXPECT_NEAR(cost, fast_cost, 1e-7 * (1 + cost));
      }
      if (search == "mintim") {
        EXPECT_GE(cost, fast_cost - 1e-7 * (1 + cost));
      }
    }
  }
}

TEST(MpcCli, MPC_020_UsageErrorsExitTwo) {
  EXPECT_EQ(RunCli("mpc " + Scenario("ridge") + " --search best").exit_code, 2);
  EXPECT_EQ(RunCli("mpc " + Scenario("ridge") + " --start-stance 99").exit_code, 2);
  EXPECT_EQ(RunCli("mpc " + Scenario("ridge") + " --horizon 0").exit_code, 2);
  EXPECT_EQ(RunCli("mpc /nonexistent.json").exit_code, 2);
}

}  // namespace
}  // namespace polystance::mpc
