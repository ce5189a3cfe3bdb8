#include "polystance/qp/qps_reader.h"

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "polystance/qp/qp_problem.h"
#include "qp_test_data.h"

namespace polystance {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

const char* kSmall = R"(NAME          SMALL
* a comment line
ROWS
 N  OBJ
 E  EQ
 L  LE
 G  GE
 L  RNG
 N  FREE
COLUMNS
    MARKER                 'MARKER'                 'INTORG'
    X1  OBJ  1.0  EQ  2.0
    X1  LE  1.0
    MARKER                 'MARKER'                 'INTEND'
    X2  OBJ  -3.0  GE  4.0
    X2  FREE  9.0  RNG  1.0
    X3  EQ  1.0
    X4  LE  1.0
    X5  GE  1.0
    X6  GE  1.0
    X7  GE  1.0
RHS
    RHS  OBJ  2.5  EQ  7.0
    RHS  LE  8.0
    GE  -1.0
    RHS  RNG  5.0
RANGES
    RNG  RNG  2.0
BOUNDS
 UP BND  X1  4.0
 LO BND  X2  -1.0
 FX BND  X3  3.0
 FR BND  X4
 MI BND  X5
 BV BND  X6
 UP BND  X7  -2.0
QUADOBJ
    X1  X1  2.0
    X2  X1  0.5
    X2  X2  1.0
ENDATA
)";

TEST(QpsReader, QPS_001_QPS_002_SectionsAndConventions) {
  const QpProblem p = ParseQps(kSmall);
  EXPECT_EQ(p.name, "SMALL");
  ASSERT_EQ(p.num_variables(), 7);
  ASSERT_EQ(p.num_constraints(), 4);  // the second N row is dropped
  EXPECT_DOUBLE_EQ(p.q[0], 1.0);
  EXPECT_DOUBLE_EQ(p.q[1], -3.0);
  EXPECT_DOUBLE_EQ(p.r, -2.5);  // negated RHS of the objective row
  EXPECT_DOUBLE_EQ(p.A.coeff(0, 0), 2.0);
  EXPECT_DOUBLE_EQ(p.A.coeff(2, 1), 4.0);
  EXPECT_EQ(p.A.nonZeros(), 9);
  // EQ: [7, 7], LE: (-inf, 8], GE: [-1, inf), RNG (L with range 2): [3, 5].
  EXPECT_EQ(p.l[0], 7.0);
  EXPECT_EQ(p.u[0], 7.0);
  EXPECT_EQ(p.l[1], -kInf);
  EXPECT_EQ(p.u[1], 8.0);
  EXPECT_EQ(p.l[2], -1.0);
  EXPECT_EQ(p.u[2], kInf);
  EXPECT_EQ(p.l[3], 3.0);
  EXPECT_EQ(p.u[3], 5.0);
  EXPECT_EQ(p.lb[0], 0.0);
  EXPECT_EQ(p.ub[0], 4.0);
  EXPECT_EQ(p.lb[1], -1.0);
  EXPECT_EQ(p.ub[1], kInf);
  EXPECT_EQ(p.lb[2], 3.0);
  EXPECT_EQ(p.ub[2], 3.0);
  EXPECT_EQ(p.lb[3], -kInf);
  EXPECT_EQ(p.ub[3], kInf);
  EXPECT_EQ(p.lb[4], -kInf);
  EXPECT_EQ(p.ub[4], kInf);
  EXPECT_EQ(p.lb[5], 0.0);
  EXPECT_EQ(p.ub[5], 1.0);
  EXPECT_EQ(p.lb[6], -kInf);  // negative UP with the default lower bound
  EXPECT_EQ(p.ub[6], -2.0);
  // QUADOBJ lists one triangle; P is stored as its upper triangle.
  const QpSparseMatrix pu = UpperTriangleOfP(p);
  EXPECT_DOUBLE_EQ(pu.coeff(0, 0), 2.0);
  EXPECT_DOUBLE_EQ(pu.coeff(0, 1), 0.5);
  EXPECT_DOUBLE_EQ(pu.coeff(1, 1), 1.0);
  EXPECT_EQ(pu.nonZeros(), 3);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(7);
  x[0] = 1.0;
  x[1] = 2.0;
  // ½(2·1 + 2·0.5·2 + 1·4) + 1 − 6 − 2.5 = 4 − 7.5
  EXPECT_DOUBLE_EQ(QpObjective(p, pu, x), -3.5);
  EXPECT_NO_THROW(ValidateQpProblem(p));
}

TEST(QpsReader, QPS_002_QMatrixListsBothTriangles) {
  const std::string text =
      "NAME Q\nROWS\n N obj\n E c\nCOLUMNS\n x c 1\n y c 1\nRHS\n rhs c 1\nBOUNDS\n FR b x\n FR b y\n"
      "QMATRIX\n x x 2\n x y -1\n y x -1\n y y 2\nENDATA\n";
  const QpProblem p = ParseQps(text);
  const QpSparseMatrix pu = UpperTriangleOfP(p);
  EXPECT_DOUBLE_EQ(pu.coeff(0, 1), -1.0);
  EXPECT_EQ(pu.nonZeros(), 3);
  const std::string asymmetric =
      "NAME Q\nROWS\n N obj\nCOLUMNS\n x obj 1\n y obj 1\nQMATRIX\n x y -1\n y x 1\nENDATA\n";
  try {
    ParseQps(asymmetric);
    FAIL() << "asymmetric QMATRIX accepted";
  } catch (const QpsParseError& e) {
    EXPECT_EQ(e.line(), 9);  // the transpose that disagrees
  }
}

int LineOfError(const std::string& text) {
  try {
    ParseQps(text, "t.qps");
  } catch (const QpsParseError& e) {
    EXPECT_NE(std::string(e.what()).find("t.qps:" + std::to_string(e.line()) + ":"), std::string::npos) << e.what();
    return e.line();
  }
  return -1;
}

TEST(QpsReader, QPS_003_MalformedLineReportsLineNumber) {
  const std::string head = "NAME T\nROWS\n N obj\n L c1\nCOLUMNS\n";  // lines 1–5
  EXPECT_EQ(LineOfError(head + " x c1 abc\nENDATA\n"), 6);                       // bad number
  EXPECT_EQ(LineOfError(head + " x c9 1\nENDATA\n"), 6);                         // unknown row
  EXPECT_EQ(LineOfError(head + " x c1 1\nBOUNDS\n XX b x 1\nENDATA\n"), 8);      // bad bound type
  EXPECT_EQ(LineOfError(head + " x c1 1\nBOUNDS\n UP b y 1\nENDATA\n"), 8);      // unknown column
  EXPECT_EQ(LineOfError(head + " x c1 1\nRHS\n rhs c1\nENDATA\n"), 8);           // missing value... 2 tokens
  EXPECT_EQ(LineOfError(head + " x c1 1\nFOO\nENDATA\n"), 7);                    // unknown section
  EXPECT_EQ(LineOfError(head + " x c1 1\n x c1 2\nENDATA\n"), 7);                // duplicate entry
  EXPECT_EQ(LineOfError(head + " x c1 1\nQUADOBJ\n x x 1\n x x 1\nENDATA\n"), 9);  // duplicate Q
  EXPECT_EQ(LineOfError(head + " x c1 1\n"), 6);                                 // missing ENDATA
  EXPECT_EQ(LineOfError("NAME T\nROWS\n Z obj\nENDATA\n"), 3);                   // bad row type
  EXPECT_EQ(LineOfError("NAME T\nCOLUMNS\n x obj 1\nENDATA\n"), 2);              // out of order
  EXPECT_EQ(LineOfError(head + " x c1 1\nENDATA\n x c1 1\n"), 8);                // after ENDATA
}

TEST(QpsReader, QPS_003_UnreadableFileIsLineZero) {
  try {
    ReadQpsFile("/nonexistent/file.qps");
    FAIL();
  } catch (const QpsParseError& e) {
    EXPECT_EQ(e.line(), 0);
  }
}

TEST(QpsReader, QPS_004_EverySharedFileParses) {
  int files = 0;
  for (const std::string set : {"maros_meszaros", "mpc"}) {
    const auto reference = testing::ReadReference(set);
    EXPECT_FALSE(reference.empty()) << set;
    for (const auto& [name, objective] : reference) {
      const auto path = testing::QpDataDir() / set / (name + ".qps");
      SCOPED_TRACE(path.string());
      QpProblem p;
      ASSERT_NO_THROW(p = ReadQpsFile(path.string()));
      EXPECT_EQ(p.name, name);
      EXPECT_NO_THROW(ValidateQpProblem(p));
      EXPECT_GT(p.num_variables(), 0);
      EXPECT_TRUE(CrossedBounds(p).empty());
      ++files;
    }
  }
  EXPECT_EQ(files, 79);
}

}  // namespace
}  // namespace polystance

namespace polystance {
namespace {

TEST(QpsReader, QPS_003_RegressionInfiniteObjectiveConstant) {
  // Found by the qps fuzzer: an overflowing RHS on the objective row became r = inf.
  const std::string text = "NAME BAD\nROWS\n N c\nCOLUMNS\n x c 1\nRHS\n rhs c -1e3099\nENDATA\n";
  try {
    ParseQps(text, "t.qps");
    FAIL() << "an infinite objective constant was accepted";
  } catch (const QpsParseError& e) {
    EXPECT_EQ(e.line(), 7);
    EXPECT_NE(std::string(e.what()).find("infinite objective constant"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace polystance
