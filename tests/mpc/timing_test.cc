// Timing convention and candidate counts (spec/mpc.md MPC-006 … MPC-008).
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <vector>

#include "polystance/mpc/timing.h"

namespace polystance::mpc {
namespace {

Timing Make(std::vector<int> tau) {
  Timing t;
  t.size = static_cast<int>(tau.size());
  for (std::size_t j = 0; j < tau.size(); ++j) t.tau[j] = tau[j];
  return t;
}

TEST(Timing, MPC_006_StanceOfStepFollowsTheConvention) {
  const Timing t = Make({2, 5});  // K = 8: steps 0..2 in N0, 3..5 in N0+1, 6..8 in N0+2
  const std::vector<int> expected = {0, 0, 0, 1, 1, 1, 2, 2, 2};
  for (int k = 0; k <= 8; ++k) EXPECT_EQ(t.StanceOffset(k), expected[k]) << k;
  EXPECT_EQ(t.SwitchesWithin(8), 2);
  const Timing none = NoSwitchTiming(2, 8);
  for (int k = 0; k <= 8; ++k) EXPECT_EQ(none.StanceOffset(k), 0);
  EXPECT_EQ(Make({0, 8}).StanceOffset(1), 1);  // τ_1 = 0: step 1 already in N0 + 1
  EXPECT_EQ(Make({0, 8}).SwitchesWithin(8), 1);
}

TEST(Timing, MPC_006_ValidityRules) {
  std::string why;
  EXPECT_TRUE(IsValidTiming(Make({0, 1}), 4, &why));
  EXPECT_TRUE(IsValidTiming(Make({3, 4}), 4, &why));
  EXPECT_TRUE(IsValidTiming(Make({4, 4}), 4, &why));
  EXPECT_FALSE(IsValidTiming(Make({2, 2}), 4, &why));  // the middle stance would last 0 steps
  EXPECT_NE(why.find("tau[1]"), std::string::npos);
  EXPECT_FALSE(IsValidTiming(Make({3, 1}), 4, &why));
  EXPECT_FALSE(IsValidTiming(Make({-1, 2}), 4, &why));
  EXPECT_FALSE(IsValidTiming(Make({1, 5}), 4, &why));
}

TEST(Timing, MPC_007_CountMatchesPaper) {
  EXPECT_EQ(PartitionsIntoExactly(15, 1), 1u);
  EXPECT_EQ(PartitionsIntoExactly(15, 2), 7u);
  EXPECT_EQ(PartitionsIntoExactly(15, 3), 19u);
  EXPECT_EQ(PaperCandidateCount(15, 2), 129u);       // [paper] §III-B
  EXPECT_EQ(FullSpaceCount(15, 2), 14348907u);       // (N+1)^K
  EXPECT_EQ(CompositionCount(15, 2), 106u);          // 1 + 14 + 91
  EXPECT_EQ(MintimSpaceCount(15, 2), 120u);          // K(K+1)/2
  EXPECT_EQ(StaircaseCount(15, 2), 121u);            // 1 + 15 + 105
  EXPECT_EQ(StaircaseCount(15, 2), CompositionCount(15, 2) + Binomial(14, 0) + Binomial(14, 1));
  EXPECT_EQ(PartitionsIntoExactly(10, 3), 8u);
  EXPECT_EQ(PaperCandidateCount(10, 2), 1u + 2 * 5 + 6 * 8);
  EXPECT_THROW(FullSpaceCount(100, 2), std::overflow_error);
  EXPECT_THROW(PaperCandidateCount(0, 2), std::invalid_argument);
}

// Brute force over all (N+1)^K functions {1..K} → {0..N}: count the non-decreasing ones with unit
// increments (staircases) — and, among them, the compositions (first run non-empty).
TEST(Timing, MPC_007_MPC_008_CountsAgainstBruteForce) {
  for (int horizon = 1; horizon <= 8; ++horizon) {
    for (int lookahead = 0; lookahead <= 3; ++lookahead) {
      std::uint64_t staircases = 0, compositions = 0, total = 0;
      std::vector<int> f(horizon, 0);
      for (;;) {
        ++total;
        bool ok = true;
        int prev = 0;
        for (int k = 0; k < horizon; ++k) {
          if (f[k] != prev && f[k] != prev + 1) ok = false;
          prev = f[k];
        }
        if (ok) {
          ++staircases;
          if (f[0] == 0) ++compositions;
        }
        int k = 0;
        while (k < horizon && f[k] == lookahead) f[k++] = 0;
        if (k == horizon) break;
        ++f[k];
      }
      EXPECT_EQ(total, FullSpaceCount(horizon, lookahead));
      EXPECT_EQ(staircases, StaircaseCount(horizon, lookahead)) << horizon << " " << lookahead;
      EXPECT_EQ(compositions, CompositionCount(horizon, lookahead)) << horizon << " " << lookahead;
    }
  }
}

TEST(Timing, MPC_008_EnumerationVisitsEachStaircaseOnce) {
  for (int horizon = 1; horizon <= 15; ++horizon) {
    for (int lookahead = 0; lookahead <= 3; ++lookahead) {
      std::set<std::vector<int>> seen;
      std::uint64_t visits = 0;
      ForEachStaircase(horizon, lookahead, [&](const Timing& t) {
        ++visits;
        std::string why;
        EXPECT_TRUE(IsValidTiming(t, horizon, &why)) << t.ToString() << ": " << why;
        std::vector<int> stances;
        for (int k = 1; k <= horizon; ++k) stances.push_back(t.StanceOffset(k));
        seen.insert(stances);
      });
      EXPECT_EQ(visits, StaircaseCount(horizon, lookahead));
      EXPECT_EQ(seen.size(), visits) << "two timings gave the same stance function";
    }
  }
}

}  // namespace
}  // namespace polystance::mpc
