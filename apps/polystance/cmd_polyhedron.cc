// `polystance polyhedron SCENARIO [--stance NAME] [--precision EPS] [--max-iterations N]
// [--method projection|prisms|cwc] [--arithmetic double|exact] [--exact-loop floating|exact]
// [--measure support-gap|uncertainty-volume] [--mesh FILE.off|.ply|.obj]` (DESIGN.md §8, spec/cli.md
// CLI-005): the robust CoM polyhedron of a stance (all stances when --stance is omitted), inner and
// outer approximations; with cwc both are the polyhedron of the contact-wrench-cone method
// (spec/cwc.md); with exact arithmetic the exact polyhedron (spec/exact_polyhedron.md), or the
// exact CWC polyhedron with --method cwc (CWC-007).
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "polystance/geometry/hausdorff.h"
#include "polystance/geometry/mesh_io.h"
#include "polystance/stability/cwc.h"
#include "polystance/stability/robust_polyhedron.h"
#include "polystance/stability_exact/exact_cwc.h"
#include "polystance/stability_exact/exact_polyhedron.h"

namespace polystance::cli {
namespace {

struct PolyhedronOptions {
  std::string scenario;
  std::string stance;
  std::string method = "projection";
  std::string arithmetic = "double";
  std::string exact_loop = "floating";
  std::string measure = "support-gap";
  std::string mesh;
  double precision = ProjectionOptions{}.precision;
  int max_iterations = ProjectionOptions{}.max_iterations;
  Format format = Format::kJson;
};

nlohmann::json ResultJson(const RobustPolyhedron& r, const PolyhedronOptions& o) {
  const auto& p = r.projection;
  return {{"status", ToString(p.status)},
          {"message", p.message},
          {"stance", r.stance},
          {"method", o.method},
          {"arithmetic", o.arithmetic},
          {"iterations", p.iterations},
          {"lp_solves", p.support_queries},
          {"lp_iterations", r.lp_iterations},
          {"time_ms", r.time_ms},
          {"inner", PolytopeJson(p.inner, p.inner_volume)},
          {"outer", PolytopeJson(p.outer, p.outer_volume)},
          {"gap", {{"volume", p.gap_volume}, {"hausdorff", r.hausdorff}}},
          {"affine_dimension", p.affine_dimension}};
}

// The CWC polyhedron is exact: inner = outer, zero gap (CLI-005, spec/cwc.md). R is
// CwcPolyhedron or ExactCwcPolyhedron; `polytope` its (rounded) polytope.
template <class R>
nlohmann::json CwcJson(const R& r, const geometry::Polytope3d& polytope_d, double volume, const PolyhedronOptions& o) {
  const bool ok = r.status == CwcStatus::kOk;
  const nlohmann::json polytope = PolytopeJson(polytope_d, volume);
  return {{"status", ToString(r.status)},
          {"message", r.message},
          {"stance", r.stance},
          {"method", o.method},
          {"arithmetic", o.arithmetic},
          {"iterations", 0},
          {"lp_solves", 0},
          {"lp_iterations", 0},
          {"time_ms", r.time_ms},
          {"inner", polytope},
          {"outer", polytope},
          {"gap", {{"volume", 0.0}, {"hausdorff", 0.0}}},
          {"affine_dimension", ok ? nlohmann::json(3) : nlohmann::json(nullptr)},
          {"cwc", {{"generators", r.cwc_generators}, {"lifted_coordinates", r.lifted_coordinates},
                   {"facets", r.cwc_facets}, {"equalities", r.cwc_equalities},
                   {"candidate_halfspaces", r.candidate_halfspaces}, {"dd_max_rays", r.dd.max_intermediate_rays},
                   {"dd_time_ms", r.dd_time_ms}, {"intersection_time_ms", r.intersection_time_ms}}}};
}

nlohmann::json ExactPolytopeJson(const ExactPolytope& p) {
  return {{"vertices", p.vertices}, {"halfspaces", p.halfspaces}, {"volume", p.volume}};
}

// The exact CWC: the rounded values as for double, the exact ones under `exact` (CLI-005).
nlohmann::json ExactCwcJson(const ExactCwcPolyhedron& r, const PolyhedronOptions& o) {
  nlohmann::json out = CwcJson(r, r.polytope.rounded, r.polytope.volume_value, o);
  out["exact"] = {{"polytope", ExactPolytopeJson(r.polytope)}, {"halfspaces", r.halfspaces}};
  return out;
}

// Doubles as for double arithmetic (nearest to the exact values), the exact values under `exact`.
nlohmann::json ExactJson(const ExactPolyhedron& r, const PolyhedronOptions& o) {
  double hausdorff = 0.0;
  if (!r.inner.rounded.empty() && !r.outer.rounded.empty())
    hausdorff = geometry::Hausdorff(r.inner.rounded, r.outer.rounded).distance;
  return {{"status", ToString(r.status)},
          {"message", r.message},
          {"stance", r.stance},
          {"method", o.method},
          {"arithmetic", o.arithmetic},
          {"iterations", r.iterations},
          {"lp_solves", r.support_queries},
          {"lp_iterations", r.exact_iterations + r.float_iterations},
          {"time_ms", r.time_ms},
          {"inner", PolytopeJson(r.inner.rounded, r.inner.volume_value)},
          {"outer", PolytopeJson(r.outer.rounded, r.outer.volume_value)},
          {"gap", {{"volume", r.gap_volume_value}, {"hausdorff", hausdorff}}},
          {"affine_dimension", r.affine_dimension},
          {"exact", {{"loop", o.exact_loop},
                     {"inner", ExactPolytopeJson(r.inner)},
                     {"outer", ExactPolytopeJson(r.outer)},
                     {"gap_volume", r.gap_volume},
                     {"certified_queries", r.certified_queries},
                     {"fallback_queries", r.fallback_queries},
                     {"exact_iterations", r.exact_iterations},
                     {"boost_queries", r.boost_queries},
                     {"boost_iterations", r.boost_iterations},
                     {"float_lp_ms", r.float_lp_ms},
                     {"boost_lp_ms", r.boost_lp_ms},
                     {"exact_lp_ms", r.exact_lp_ms},
                     {"exact_geometry_ms", r.exact_geometry_ms}}}};
}

int RunPolyhedron(const PolyhedronOptions& o) {
  if (o.method != "projection" && o.method != "prisms" && o.method != "cwc") {
    std::cerr << "--method: '" << o.method << "' is not available in this build (available: projection, prisms, cwc)\n";
    return kExitUsage;
  }
  if (o.arithmetic != "double" && o.arithmetic != "exact") {
    std::cerr << "--arithmetic: '" << o.arithmetic << "' is not available (available: double, exact)\n";
    return kExitUsage;
  }
  if (o.arithmetic == "exact" && o.method == "prisms") {
    std::cerr << "--arithmetic: exact is available with --method projection or cwc, not '" << o.method << "'\n";
    return kExitUsage;
  }
  auto scenario = LoadScenarioArgument(o.scenario);
  if (!scenario) return kExitUsage;
  std::vector<std::size_t> stances;
  if (o.stance.empty()) {
    for (std::size_t i = 0; i < scenario->stances.size(); ++i) stances.push_back(i);
  } else if (auto index = StanceArgument(*scenario, o.stance)) {
    stances.push_back(*index);
  } else {
    return kExitUsage;
  }
  if (!o.mesh.empty() && !geometry::MeshFormatFromPath(o.mesh)) {
    std::cerr << "--mesh: '" << o.mesh << "' must end in .off, .ply or .obj\n";
    return kExitUsage;
  }
  if (!o.mesh.empty() && stances.size() != 1) {
    std::cerr << "--mesh: needs a single --stance\n";
    return kExitUsage;
  }
  RobustPolyhedronOptions options;
  options.method = o.method == "prisms" ? PolyhedronMethod::kPrisms : PolyhedronMethod::kProjection;
  options.projection.precision = o.precision;
  options.projection.max_iterations = o.max_iterations;
  options.projection.measure = o.measure == "uncertainty-volume" ? GapMeasure::kUncertaintyVolume : GapMeasure::kSupportGap;
  std::string why;
  if (!options.Validate(&why)) {
    std::cerr << "--" << why << "\n";
    return kExitUsage;
  }
  ExactPolyhedronOptions exact_options;
  exact_options.projection = options.projection;
  exact_options.loop = o.exact_loop == "exact" ? ExactLoop::kExact : ExactLoop::kFloatingCertified;
  nlohmann::json all = nlohmann::json::array();
  // The polyhedron --mesh writes, or a note why there is none.
  auto write_mesh = [&](const geometry::Polytope3d& polytope, const char* what, const std::string& status) {
    if (o.mesh.empty()) return true;
    if (polytope.empty()) {
      std::cerr << "--mesh: no " << what << " to write (status " << status << ")\n";
    } else if (!geometry::WriteMeshFile(o.mesh, polytope, &why)) {
      std::cerr << "--mesh: " << why << "\n";
      return false;
    }
    return true;
  };
  for (std::size_t index : stances) {
    if (o.method == "cwc" && o.arithmetic == "exact") {
      const ExactCwcPolyhedron r = ComputeExactCwcPolyhedron(*scenario, index);
      if (o.format == Format::kText) std::cout << r.BriefReport() << "\n";
      all.push_back(ExactCwcJson(r, o));
      if (!write_mesh(r.polytope.rounded, "polyhedron", ToString(r.status))) return kExitUsage;
      continue;
    }
    if (o.method == "cwc") {
      const CwcPolyhedron r = ComputeCwcPolyhedron(*scenario, index);
      if (o.format == Format::kText) std::cout << r.BriefReport() << "\n";
      all.push_back(CwcJson(r, r.polytope, r.volume, o));
      if (!write_mesh(r.polytope, "polyhedron", ToString(r.status))) return kExitUsage;
      continue;
    }
    if (o.arithmetic == "exact") {
      const ExactPolyhedron r = ComputeExactPolyhedron(*scenario, index, exact_options);
      if (o.format == Format::kText) std::cout << r.BriefReport() << "\n";
      all.push_back(ExactJson(r, o));
      if (!write_mesh(r.inner.rounded, "inner polyhedron", ToString(r.status))) return kExitUsage;
      continue;
    }
    const RobustPolyhedron r = ComputeRobustPolyhedron(*scenario, index, options);
    if (o.format == Format::kText) std::cout << r.BriefReport() << "\n";
    all.push_back(ResultJson(r, o));
    if (!write_mesh(r.projection.inner, "inner polyhedron", ToString(r.status()))) return kExitUsage;
  }
  if (o.format == Format::kJson) PrintJson(stances.size() == 1 ? all[0] : nlohmann::json{{"scenario", scenario->name}, {"polyhedra", all}});
  return kExitOk;
}

const bool kRegistered = RegisterCommand({"polyhedron", "Robust CoM polyhedron of a stance (inner and outer approximations)", [](CLI::App& app) {
  auto o = std::make_shared<PolyhedronOptions>();
  app.add_option("SCENARIO", o->scenario, "Scenario JSON file or sample:NAME")->required();
  app.add_option("--stance", o->stance, "Stance name (default: every stance)");
  app.add_option("--precision", o->precision, "Stop when vol(outer) - vol(inner) <= EPS [m^3]")->capture_default_str();
  app.add_option("--max-iterations", o->max_iterations, "Cap on support LPs after the initial six")->capture_default_str();
  app.add_option("--method", o->method, "projection (recursive projection), prisms (one prism per vertex of G by 2D projection) or cwc (contact wrench cone)")->capture_default_str();
  app.add_option("--arithmetic", o->arithmetic, "double, or exact (GMP rationals; with --method projection or cwc)")->capture_default_str();
  app.add_option("--exact-loop", o->exact_loop, "With exact arithmetic: floating (floating directions, exact answers and polytopes) or exact (the whole projection in rationals)")
      ->check(CLI::IsMember({"floating", "exact"}))->capture_default_str();
  app.add_option("--measure", o->measure, "Next facet by support-gap or uncertainty-volume")
      ->check(CLI::IsMember({"support-gap", "uncertainty-volume"}))->capture_default_str();
  app.add_option("--mesh", o->mesh, "Write the inner polyhedron as a mesh (.off, .ply, .obj)");
  AddFormatOption(app, o->format);
  return std::function<int()>([o] { return RunPolyhedron(*o); });
}});

}  // namespace
}  // namespace polystance::cli
