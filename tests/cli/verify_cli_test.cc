// `polystance verify RESULT.json SCENARIO` run as a user runs it (spec/cli.md CLI-020): a result
// of `polystance polyhedron` certifies; a tampered one names what fails; malformed input exits 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "polystance/testing/cli_runner.h"

namespace {

using polystance::testing::CliRun;

CliRun Polystance(const std::string& args) { return polystance::testing::RunCli(POLYSTANCE_CLI, args); }

std::string Write(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("polystance_verify_" + std::to_string(::getpid()) + name);
  std::ofstream(path) << text;
  return path.string();
}

nlohmann::json Polyhedron(const std::string& args) {
  const CliRun run = Polystance("polyhedron " + args);
  EXPECT_EQ(run.status, 0) << run.err;
  return nlohmann::json::parse(run.out);
}

TEST(VerifyCli, CLI_020_FloatingResultIsCertifiedSingleAndAllStances) {
  const std::string single = Write("single.json", Polyhedron("sample:flat_square").dump());
  const CliRun run = Polystance("verify " + single + " sample:flat_square");
  ASSERT_EQ(run.status, 0) << run.out << run.err;
  const auto report = nlohmann::json::parse(run.out);
  EXPECT_EQ(report["certified"], true);
  EXPECT_TRUE(report["failures"].empty());
  EXPECT_GT(report["checked"]["inner_vertices"].get<int>(), 0);
  EXPECT_GT(report["checked"]["outer_halfspaces"].get<int>(), 0);
  EXPECT_EQ(report["checked"]["containment_pairs"].get<int>(),
            report["checked"]["inner_vertices"].get<int>() * report["checked"]["outer_halfspaces"].get<int>());
  EXPECT_EQ(report["fast_certified"].get<int>() + report["fallbacks"].get<int>(), report["exact_lps"].get<int>());
  EXPECT_GE(report["time_ms"].get<double>(), 0.0);
  const std::string all = Write("all.json", Polyhedron("sample:ridge --method prisms").dump());
  const CliRun ridge = Polystance("verify " + all + " sample:ridge --format text");
  EXPECT_EQ(ridge.status, 0) << ridge.out << ridge.err;
  EXPECT_NE(ridge.out.find("certified"), std::string::npos);
  const CliRun witnesses = Polystance("verify " + single + " sample:flat_square --witnesses");
  ASSERT_EQ(witnesses.status, 0);
  const auto with = nlohmann::json::parse(witnesses.out);
  EXPECT_FALSE(with["polyhedra"][0]["witnesses"].empty());
}

// `run` writes inner and outer polyhedra, so its polyhedra.json is a verifiable result file.
TEST(VerifyCli, CLI_003_CLI_020_RunPolyhedraFileIsCertified) {
  const auto dir = std::filesystem::temp_directory_path() / ("polystance_verify_run_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const CliRun run = Polystance("run sample:flat_square --output " + dir.string());
  ASSERT_EQ(run.status, 0) << run.err;
  const CliRun verify = Polystance("verify " + (dir / "polyhedra.json").string() + " sample:flat_square");
  EXPECT_EQ(verify.status, 0) << verify.out << verify.err;
  const auto report = nlohmann::json::parse(verify.out);
  EXPECT_EQ(report["certified"], true);
  EXPECT_GT(report["checked"]["outer_halfspaces"].get<int>(), 0);
  std::filesystem::remove_all(dir);
}

TEST(VerifyCli, CLI_020_VER_010_TamperedVertexIsNotCertifiedAndNamed) {
  nlohmann::json result = Polyhedron("sample:flat_square");
  // Push vertex 2 far out along its direction from the centroid: outside P and the outer polytope.
  auto& vertices = result["inner"]["vertices"];
  double g[3] = {0, 0, 0};
  for (const auto& v : vertices)
    for (int k = 0; k < 3; ++k) g[k] += v[k].get<double>() / static_cast<double>(vertices.size());
  for (int k = 0; k < 3; ++k) vertices[2][k] = g[k] + 1.5 * (vertices[2][k].get<double>() - g[k]);
  const std::string path = Write("tampered.json", result.dump());
  const CliRun run = Polystance("verify " + path + " sample:flat_square");
  EXPECT_EQ(run.status, 1) << run.out << run.err;
  const auto report = nlohmann::json::parse(run.out);
  EXPECT_EQ(report["certified"], false);
  ASSERT_FALSE(report["failures"].empty());
  bool named = false;
  for (const auto& f : report["failures"]) {
    EXPECT_EQ(f["vertex"], 2) << f.dump();
    named = named || (f["kind"] == "vertex_not_robust" && f["detail"].get<std::string>().find("inner vertex 2") != std::string::npos);
  }
  EXPECT_TRUE(named) << report.dump(2);
  // An outer offset lowered into P fails as an invalid halfspace.
  nlohmann::json cut = Polyhedron("sample:flat_square");
  int index = -1;
  for (std::size_t k = 0; k < cut["outer"]["halfspaces"].size() && index < 0; ++k) {
    bool box = false;
    for (const auto& b : cut["outer"]["box_halfspaces"]) box = box || b.get<std::size_t>() == k;
    if (!box) index = static_cast<int>(k);
  }
  ASSERT_GE(index, 0);
  cut["outer"]["halfspaces"][index][3] = cut["outer"]["halfspaces"][index][3].get<double>() - 1e-3;
  const CliRun lowered = Polystance("verify " + Write("lowered.json", cut.dump()) + " sample:flat_square");
  EXPECT_EQ(lowered.status, 1);
  EXPECT_NE(lowered.out.find("halfspace_invalid"), std::string::npos) << lowered.out;
  // Bounded forces break it too (VER-010): not a failure that only huge forces explain.
  const auto lowered_report = nlohmann::json::parse(lowered.out);
  ASSERT_FALSE(lowered_report["failures"].empty());
  for (const auto& f : lowered_report["failures"]) EXPECT_EQ(f["beyond_force_bound"], false) << f.dump();
}

// A `degenerate` claim has no inner vertex to prove S ≠ ∅: the verifier proves it by an exact
// point (`nonempty_point`), and an empty S would fail as `empty_set` (VER-008).
TEST(VerifyCli, CLI_020_DegenerateClaimGetsAnExactNonemptyPoint) {
  nlohmann::json result = Polyhedron("sample:flat_square");
  result["status"] = "degenerate";
  result["inner"]["vertices"] = nlohmann::json::array();
  result["outer"]["halfspaces"] = nlohmann::json::array();
  result["outer"]["box_halfspaces"] = nlohmann::json::array();
  const CliRun run = Polystance("verify " + Write("degenerate.json", result.dump()) + " sample:flat_square");
  EXPECT_EQ(run.status, 0) << run.out << run.err;
  const auto report = nlohmann::json::parse(run.out);
  EXPECT_EQ(report["certified"], true) << report.dump(2);
  ASSERT_EQ(report["polyhedra"].size(), 1u);
  ASSERT_TRUE(report["polyhedra"][0].contains("nonempty_point")) << report.dump(2);
  EXPECT_EQ(report["polyhedra"][0]["nonempty_point"].size(), 3u);
}

// A status that claims no polyhedron is not certified, reported as a failure with the same fields.
TEST(VerifyCli, CLI_020_StatusThatClaimsNothingIsReportedLikeAFailure) {
  nlohmann::json result = Polyhedron("sample:flat_square");
  result["status"] = "numerical_failure";
  const CliRun run = Polystance("verify " + Write("nothing.json", result.dump()) + " sample:flat_square");
  EXPECT_EQ(run.status, 1) << run.out << run.err;
  const auto report = nlohmann::json::parse(run.out);
  ASSERT_EQ(report["failures"].size(), 1u) << report.dump(2);
  const auto& f = report["failures"][0];
  EXPECT_EQ(f["kind"], "nothing_to_verify");
  EXPECT_EQ(f["excess"], "0");
  EXPECT_TRUE(f["vertex"].is_null());
  EXPECT_TRUE(f["halfspace"].is_null());
  EXPECT_EQ(f["beyond_force_bound"], false);
  EXPECT_NE(f["detail"].get<std::string>().find("nothing to verify"), std::string::npos);
}

TEST(VerifyCli, CLI_020_MalformedInputExitsTwoNamingTheField) {
  const nlohmann::json good = Polyhedron("sample:flat_square");
  struct Case {
    std::string name;
    std::string text;
    std::string field;
  };
  nlohmann::json no_vertices = good;
  no_vertices["inner"].erase("vertices");
  nlohmann::json short_vertex = good;
  short_vertex["inner"]["vertices"][1] = {0.0, 1.0};
  nlohmann::json bad_stance = good;
  bad_stance["stance"] = "nowhere";
  nlohmann::json bad_status = good;
  bad_status["status"] = "splendid";
  nlohmann::json bad_box = good;
  bad_box["outer"]["box_halfspaces"][0] = 999;
  nlohmann::json text_number = good;
  text_number["outer"]["halfspaces"][0][3] = "1.0";
  const Case cases[] = {
      {"notjson.json", "{ this is not json", "not valid JSON"},
      {"array.json", "[1, 2]", "(document): must be a JSON object"},
      {"novertices.json", no_vertices.dump(), "(document).inner.vertices: is missing"},
      {"short.json", short_vertex.dump(), "(document).inner.vertices[1]: must be an array of 3 numbers"},
      {"stance.json", bad_stance.dump(), "(document).stance: no stance called 'nowhere'"},
      {"status.json", bad_status.dump(), "(document).status: 'splendid' is not a polyhedron status"},
      {"box.json", bad_box.dump(), "(document).outer.box_halfspaces[0]: must be an index"},
      {"text.json", text_number.dump(), "(document).outer.halfspaces[0][3]: must be a number"},
      {"wrongscenario.json", nlohmann::json{{"scenario", "other"}, {"polyhedra", {good}}}.dump(),
       "scenario: the file is for scenario 'other'"},
  };
  for (const Case& c : cases) {
    const CliRun run = Polystance("verify " + Write(c.name, c.text) + " sample:flat_square");
    EXPECT_EQ(run.status, 2) << c.name << run.out;
    EXPECT_NE(run.err.find(c.field), std::string::npos) << c.name << ": " << run.err;
  }
  EXPECT_EQ(Polystance("verify /no/such/file.json sample:flat_square").status, 2);
  EXPECT_EQ(Polystance("verify " + Write("ok.json", good.dump()) + " sample:no_such_sample").status, 2);
  EXPECT_EQ(Polystance("verify").status, 2);
}

}  // namespace
