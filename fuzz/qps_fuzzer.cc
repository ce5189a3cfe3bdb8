// Fuzz target for the QPS reader (spec/qp.md QPS-003): any input either parses into a problem
// that satisfies QP-001, or raises QpsParseError with a line number inside the input. Small
// parsed problems are also solved, and the reported status must agree with its evidence.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "polystance/qp/ipm_solver.h"
#include "polystance/qp/qp_residuals.h"
#include "polystance/qp/qps_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 1 << 16) return 0;  // cap the input
  const std::string text(reinterpret_cast<const char*>(data), size);
  int lines = 1;
  for (char c : text) lines += c == '\n';
  polystance::QpProblem problem;
  try {
    problem = polystance::ParseQps(text, "fuzz");
  } catch (const polystance::QpsParseError& e) {
    if (e.line() < 0 || e.line() > lines) std::abort();  // the line must exist
    return 0;
  }
  polystance::ValidateQpProblem(problem);  // throws (and so crashes the fuzzer) on a reader bug
  if (problem.num_variables() > 50 || problem.num_constraints() > 50) return 0;
  // Only convex problems are in the solver's domain: skip a P with a negative diagonal entry.
  const polystance::QpSparseMatrix pu = polystance::UpperTriangleOfP(problem);
  for (int j = 0; j < pu.outerSize(); ++j)
    for (polystance::QpSparseMatrix::InnerIterator it(pu, j); it; ++it)
      if (it.row() == it.col() && it.value() < 0) return 0;
  polystance::QpIpmSolver::Options options;
  options.max_iterations = 60;
  polystance::QpIpmSolver solver(options);
  solver.Setup(problem);
  const polystance::QpSummary& summary = solver.Solve();
  const polystance::QpSolution& s = solver.solution();
  if (summary.status == polystance::QpStatus::kSolved) {
    const auto r = polystance::ComputeQpResiduals(problem, pu, s.x, s.y, s.w);
    if (!r.Within(options.eps_abs, options.eps_rel)) std::abort();
  } else if (summary.status == polystance::QpStatus::kPrimalInfeasible) {
    if (!polystance::CheckPrimalInfeasibilityCertificate(problem, s.certificate_y, s.certificate_w,
                                                         options.eps_primal_infeasible))
      std::abort();
  } else if (summary.status == polystance::QpStatus::kDualInfeasible) {
    if (!polystance::CheckDualInfeasibilityCertificate(problem, pu, s.certificate_x, options.eps_dual_infeasible))
      std::abort();
  }
  return 0;
}
