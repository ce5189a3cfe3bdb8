// `polystance qp FILE.qps [--eps E] [--backend ipm|active-set]`: solve a QPS file and print the
// JSON of DESIGN.md §8 (exit 2 for usage or input errors, 0 for every mathematical outcome).
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>

#include "cli_common.h"
#include "polystance/qp/active_set_solver.h"
#include "polystance/qp/ipm_solver.h"
#include "polystance/qp/qps_reader.h"

namespace polystance::cli {
namespace {

enum class QpBackendChoice { kIpm, kActiveSet };

struct QpCommandOptions {
  std::string file;
  double eps = 0.0;  // 0: each backend's default tolerance
  QpBackendChoice backend = QpBackendChoice::kIpm;
  Format format = Format::kJson;
};

nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

int RunQp(const QpCommandOptions& options) {
  QpProblem problem;
  try {
    problem = ReadQpsFile(options.file);
    ValidateQpProblem(problem);
  } catch (const std::invalid_argument& e) {
    std::cerr << e.what() << "\n";
    return kExitUsage;
  }
  QpSummary summary;
  const auto start = std::chrono::steady_clock::now();
  if (options.backend == QpBackendChoice::kIpm) {
    QpIpmSolver::Options o;
    if (options.eps > 0) o.eps_abs = o.eps_rel = options.eps;
    QpIpmSolver solver(o);
    solver.Setup(problem);
    summary = solver.Solve();
  } else {
    QpActiveSetSolver::Options o;
    if (options.eps > 0) o.eps_abs = o.eps_rel = options.eps;
    QpActiveSetSolver solver(o);
    summary = solver.Solve(problem);
  }
  const double time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (options.format == Format::kText) {
    std::cout << problem.name << ": " << summary.BriefReport() << "\n" << summary.FullReport();
    return kExitOk;
  }
  nlohmann::json out;
  out["status"] = ToString(summary.status);
  out["objective"] = Number(summary.objective);
  out["primal_residual"] = Number(summary.primal_residual);
  out["dual_residual"] = Number(summary.dual_residual);
  out["duality_gap"] = Number(summary.duality_gap);
  out["iterations"] = summary.iterations;
  out["time_ms"] = time_ms;
  PrintJson(out);
  return kExitOk;
}

const bool kRegistered = RegisterCommand({"qp", "Solve a convex QP given as a QPS file", [](CLI::App& app) {
  auto options = std::make_shared<QpCommandOptions>();
  app.add_option("FILE", options->file, "Free-format MPS/QPS file")->required();
  app.add_option("--eps", options->eps, "Absolute and relative tolerance (default: the backend's)")
      ->check(CLI::PositiveNumber);
  app.add_option("--backend", options->backend, "ipm (sparse interior point) or active-set (dense Goldfarb-Idnani)")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, QpBackendChoice>{{"ipm", QpBackendChoice::kIpm}, {"active-set", QpBackendChoice::kActiveSet}},
          CLI::ignore_case))
      ->default_str("ipm");
  AddFormatOption(app, options->format);
  return std::function<int()>([options] { return RunQp(*options); });
}});

}  // namespace
}  // namespace polystance::cli
