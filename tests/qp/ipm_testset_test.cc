// Every problem of the shared test sets against REFERENCE.tsv (spec/qp.md QP-008, QP-009).
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "polystance/qp/ipm_solver.h"
#include "polystance/qp/qp_residuals.h"
#include "polystance/qp/qps_reader.h"
#include "qp_test_data.h"

namespace polystance {
namespace {

struct Case {
  std::string set, name;
  double reference;
};

std::vector<Case> Cases(const std::string& set) {
  std::vector<Case> cases;
  for (const auto& [name, value] : testing::ReadReference(set)) cases.push_back({set, name, value});
  return cases;
}

// spec/qp.md QP-009 lists the problems the interior point does not solve, with the status it
// reports instead; everything else must be solved.
const std::map<std::string, QpStatus>& KnownFailures() {
  static const std::map<std::string, QpStatus> known = {};
  return known;
}

bool ObjectiveMatches(double value, double reference) {
  return std::abs(value - reference) <= 1e-6 * std::max(1.0, std::abs(reference));
}

void SolveAndCheck(const Case& c) {
  const QpProblem problem = ReadQpsFile((testing::QpDataDir() / c.set / (c.name + ".qps")).string());
  QpIpmSolver solver;
  solver.Setup(problem);
  const QpSummary& summary = solver.Solve();
  ::testing::Test::RecordProperty("summary", summary.BriefReport());
  const auto known = KnownFailures().find(c.name);
  if (known != KnownFailures().end()) {
    EXPECT_EQ(ToString(summary.status), ToString(known->second)) << summary.BriefReport();
    return;
  }
  ASSERT_EQ(ToString(summary.status), "solved") << summary.BriefReport();
  // Recompute from the data; do not trust the summary.
  const QpSolution& s = solver.solution();
  const QpResiduals r = ComputeQpResiduals(problem, UpperTriangleOfP(problem), s.x, s.y, s.w);
  EXPECT_TRUE(r.Within(solver.options().eps_abs, solver.options().eps_rel))
      << "pri " << r.primal << " dua " << r.dual << " gap " << r.gap;
  EXPECT_TRUE(ObjectiveMatches(r.objective, c.reference))
      << c.name << ": objective " << r.objective << " reference " << c.reference;
}

class MpcSet : public ::testing::TestWithParam<Case> {};
TEST_P(MpcSet, QP_008_SolvedToReferenceObjective) { SolveAndCheck(GetParam()); }
INSTANTIATE_TEST_SUITE_P(Ipm, MpcSet, ::testing::ValuesIn(Cases("mpc")),
                         [](const auto& test_info) { return test_info.param.name; });

class MarosMeszarosSet : public ::testing::TestWithParam<Case> {};
TEST_P(MarosMeszarosSet, QP_009_SolvedToReferenceObjective) { SolveAndCheck(GetParam()); }
INSTANTIATE_TEST_SUITE_P(Ipm, MarosMeszarosSet, ::testing::ValuesIn(Cases("maros_meszaros")),
                         [](const auto& test_info) { return test_info.param.name; });

}  // namespace
}  // namespace polystance
