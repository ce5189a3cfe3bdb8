// The verification harness itself (spec/ci.md CI-001, CI-002).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
const fs::path kSource = POLYSTANCE_SOURCE_DIR;

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void Write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

// Runs the checker on `root`; returns its exit status and puts stdout+stderr in `output`.
int CheckTraceability(const fs::path& root, std::string& output) {
  const fs::path log = root / "checker.log";
  const std::string command = std::string(POLYSTANCE_PYTHON) + " " + (kSource / "ci/check_traceability").string() +
                              " --root " + root.string() + " >" + log.string() + " 2>&1";
  const int raw = std::system(command.c_str());
  output = ReadAll(log);
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

class TraceabilityChecker : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("polystance_trace_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    Write(root_ / "spec/widget.md", "# widget\n\n### WID-001 — first\ntext\n\n### WID-002 — second\ntext\n");
    Write(root_ / "tests/widget/widget_test.cc",
          "TEST(Widget, WID_001_First) { EXPECT_TRUE(true); }\n"
          "TEST(Widget, WID_002_Second) { EXPECT_TRUE(true); }\n");
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

TEST_F(TraceabilityChecker, CI_001_PassesWhenEveryIdIsCited) {
  std::string output;
  EXPECT_EQ(CheckTraceability(root_, output), 0) << output;
  EXPECT_NE(output.find("2 spec IDs"), std::string::npos) << output;
}

TEST_F(TraceabilityChecker, CI_001_FailsWhenTheOnlyTestOfAnIdIsRemoved) {
  Write(root_ / "tests/widget/widget_test.cc", "TEST(Widget, WID_001_First) { EXPECT_TRUE(true); }\n");
  std::string output;
  EXPECT_EQ(CheckTraceability(root_, output), 1) << output;
  EXPECT_NE(output.find("WID-002: defined in spec/widget.md but cited by no test"), std::string::npos) << output;
}

TEST_F(TraceabilityChecker, CI_001_FailsOnUnknownOrDuplicateIds) {
  Write(root_ / "property_tests/widget_prop.cc", "RC_GTEST_PROP(Widget, WID_001_WID_009_Both, ()) { RC_ASSERT(true); }\n");
  std::string output;
  EXPECT_EQ(CheckTraceability(root_, output), 1) << output;
  EXPECT_NE(output.find("WID-009: cited by property_tests/widget_prop.cc but defined in no spec"), std::string::npos) << output;
  fs::remove(root_ / "property_tests/widget_prop.cc");
  Write(root_ / "spec/other.md", "### WID-002 — again\n");
  EXPECT_EQ(CheckTraceability(root_, output), 1) << output;
  EXPECT_NE(output.find("WID-002: defined twice"), std::string::npos) << output;
}

TEST_F(TraceabilityChecker, CI_001_FuzzTargetsCiteThroughChecksTags) {
  Write(root_ / "spec/widget.md", "### WID-001 — first\n\n### WID-002 — second\n\n### WID-003 — fuzzed\n");
  std::string output;
  EXPECT_EQ(CheckTraceability(root_, output), 1) << output;
  Write(root_ / "fuzz/widget_fuzzer.cc", "// Checks: WID-003\nextern \"C\" int LLVMFuzzerTestOneInput();\n");
  EXPECT_EQ(CheckTraceability(root_, output), 0) << output;
}

TEST(CiScripts, CI_002_OneScriptPerConfigurationCalledByTheTestCommand) {
  for (const char* script : {"ci/setup.sh", "ci/release.sh", "ci/asan_ubsan.sh", "ci/fuzz_smoke.sh",
                             "ci/check_traceability", "ci/test.sh", "ci/main_job.sh", ".ci/run"}) {
    EXPECT_EQ(::access((kSource / script).c_str(), X_OK), 0) << script << " missing or not executable";
  }
  const std::string test = ReadAll(kSource / "ci/test.sh");
  for (const char* step : {"ci/setup.sh", "ci/check_traceability", "ci/release.sh", "ci/asan_ubsan.sh", "ci/fuzz_smoke.sh"})
    EXPECT_NE(test.find(step), std::string::npos) << "ci/test.sh does not run " << step;
  EXPECT_NE(ReadAll(kSource / ".ci/run").find("ci/test.sh"), std::string::npos);
  const std::string readme = ReadAll(kSource / "README.md");
  EXPECT_NE(readme.find("bash ci/test.sh"), std::string::npos);
  EXPECT_NE(readme.find("bash ci/main_job.sh"), std::string::npos);
  // The fuzz smoke runs each fuzzer at least 30 s by default.
  EXPECT_NE(ReadAll(kSource / "ci/fuzz_smoke.sh").find("FUZZ_SECONDS:-30"), std::string::npos);
}

}  // namespace
