// Recursive projection against analytic support oracles (spec/projection.md PRJ-*).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "polystance/stability/recursive_projection.h"

namespace polystance {
namespace {

using geometry::Vec3d;

// S = conv(vertices): the support point is the first maximizing vertex.
struct VertexOracle {
  std::vector<Vec3d> vertices;
  int calls = 0;
  SupportAnswer<double> operator()(const Vec3d& d) {
    ++calls;
    SupportAnswer<double> a;
    a.status = SupportStatus::kOptimal;
    a.value = -INFINITY;
    for (const Vec3d& v : vertices) {
      const double s = geometry::Dot(d, v);
      if (s > a.value) a.value = s, a.point = v;
    }
    return a;
  }
};

// S = ball(center, radius): infinitely many extreme points, the projection never ends by itself.
struct BallOracle {
  Vec3d center;
  double radius = 1.0;
  SupportAnswer<double> operator()(const Vec3d& d) {
    const double n = std::sqrt(geometry::SquaredNorm(d));
    return {SupportStatus::kOptimal, center + (radius / n) * d, geometry::Dot(d, center) + radius * n};
  }
};

std::vector<Vec3d> Cube(double half, const Vec3d& center = {}) {
  std::vector<Vec3d> v;
  for (int k = 0; k < 8; ++k)
    v.push_back(center + Vec3d{(k & 1) ? half : -half, (k & 2) ? half : -half, (k & 4) ? half : -half});
  return v;
}

double MaxViolation(const geometry::Polytope3d& polytope, const Vec3d& p) {
  double worst = -INFINITY;
  for (const auto& h : polytope.halfspaces) worst = std::max(worst, geometry::Dot(h.normal, p) - h.offset);
  return worst;
}

const Vec3d kBoxMin{-10, -10, -10}, kBoxMax{10, 10, 10};

TEST(RecursiveProjection, PRJ_001_EmptySetIsAResult) {
  auto empty = [](const Vec3d&) { return SupportAnswer<double>{SupportStatus::kEmpty, {}, 0.0}; };
  const auto result = RecursiveProjection<double>(empty, kBoxMin, kBoxMax, {});
  EXPECT_EQ(result.status, ProjectionStatus::kEmpty);
  EXPECT_EQ(result.support_queries, 1);
  auto failing = [](const Vec3d&) { return SupportAnswer<double>{SupportStatus::kFailure, {}, 0.0}; };
  EXPECT_EQ(RecursiveProjection<double>(failing, kBoxMin, kBoxMax, {}).status, ProjectionStatus::kNumericalFailure);
}

TEST(RecursiveProjection, PRJ_002_PRJ_005_PolytopeIsRecoveredExactly) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int trial = 0; trial < 20; ++trial) {
    VertexOracle oracle;
    for (int i = 0; i < 30; ++i) oracle.vertices.push_back({u(rng), u(rng), u(rng)});
    ProjectionOptions options;
    options.precision = 0.0;  // run until every facet is final: I = O = S
    const auto result = RecursiveProjection<double>(oracle, kBoxMin, kBoxMax, options);
    ASSERT_EQ(result.status, ProjectionStatus::kOk) << result.message;
    EXPECT_NEAR(result.outer_volume, result.inner_volume, 1e-8);
    // Every input vertex is in I up to the tolerance, and every vertex of I is an input vertex.
    for (const Vec3d& v : oracle.vertices) EXPECT_LE(MaxViolation(result.inner, v), 1e-8);
    for (const Vec3d& w : result.inner.vertices) {
      double nearest = INFINITY;
      for (const Vec3d& v : oracle.vertices) nearest = std::min(nearest, std::sqrt(geometry::SquaredNorm(w - v)));
      EXPECT_LE(nearest, 1e-12);
    }
    EXPECT_EQ(result.support_queries, oracle.calls);
  }
}

TEST(RecursiveProjection, PRJ_002_CubeNeedsFewQueries) {
  VertexOracle oracle{Cube(1.0, {1, 2, 3})};
  ProjectionOptions options;
  options.precision = 0.0;
  const auto result = RecursiveProjection<double>(oracle, kBoxMin, kBoxMax, options);
  ASSERT_EQ(result.status, ProjectionStatus::kOk);
  EXPECT_NEAR(result.inner_volume, 8.0, 1e-12);
  EXPECT_NEAR(result.outer_volume, 8.0, 1e-12);
  EXPECT_EQ(result.inner.vertices.size(), 8u);
  EXPECT_EQ(result.inner.faces.size(), 6u);  // coplanar triangles merged
}

TEST(RecursiveProjection, PRJ_003_LowerDimensionalSetsAreDegenerate) {
  const std::vector<std::pair<std::vector<Vec3d>, int>> cases = {
      {{{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}, 2},  // square in z = 1
      {{{0, 0, 0}, {1, 2, 3}}, 1},                       // segment
      {{{0.5, 0.5, 0.5}}, 0},                            // point
  };
  for (const auto& [vertices, dim] : cases) {
    VertexOracle oracle{vertices};
    const auto result = RecursiveProjection<double>(oracle, kBoxMin, kBoxMax, {});
    EXPECT_EQ(result.status, ProjectionStatus::kDegenerate) << dim;
    EXPECT_EQ(result.affine_dimension, dim);
    EXPECT_NEAR(result.outer_volume, 0.0, 1e-9) << dim;  // the outer cuts collapse onto the set
  }
  // A thin but full-dimensional slab is not degenerate.
  VertexOracle slab{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1e-3}}};
  EXPECT_EQ(RecursiveProjection<double>(slab, kBoxMin, kBoxMax, {}).status, ProjectionStatus::kOk);
}

TEST(RecursiveProjection, PRJ_004_PRJ_005_BallStaysBetweenInnerAndOuter) {
  for (GapMeasure measure : {GapMeasure::kSupportGap, GapMeasure::kUncertaintyVolume}) {
    for (double precision : {1e-1, 3e-2, 1e-2}) {
      if (measure == GapMeasure::kUncertaintyVolume && precision < 3e-2) continue;  // slow measure
      BallOracle ball{{0.2, -0.1, 1.0}, 0.5};
      ProjectionOptions options;
      options.precision = precision;
      options.measure = measure;
      const auto result = RecursiveProjection<double>(ball, kBoxMin, kBoxMax, options);
      ASSERT_EQ(result.status, ProjectionStatus::kOk)
          << result.message << " measure " << static_cast<int>(measure) << " precision " << precision << " gap "
          << result.gap_volume << " iterations " << result.iterations << " ms " << result.total_ms;
      EXPECT_LE(result.gap_volume, precision);
      const double ball_volume = 4.0 / 3.0 * M_PI * 0.125;
      EXPECT_LE(result.inner_volume, ball_volume + 1e-12);
      EXPECT_GE(result.outer_volume, ball_volume - 1e-12);
      for (const Vec3d& v : result.inner.vertices)  // inner vertices are points of the ball
        EXPECT_LE(std::sqrt(geometry::SquaredNorm(v - ball.center)), 0.5 + 1e-12);
      for (const auto& h : result.outer.halfspaces)  // each outer halfspace contains the ball
        EXPECT_GE(h.offset - geometry::Dot(h.normal, ball.center), 0.5 - 1e-12);
    }
  }
}

TEST(RecursiveProjection, PRJ_005_IterationLimitKeepsValidApproximations) {
  BallOracle ball{{0, 0, 0}, 1.0};
  ProjectionOptions options;
  options.precision = 1e-9;
  options.max_iterations = 10;
  const auto result = RecursiveProjection<double>(ball, kBoxMin, kBoxMax, options);
  EXPECT_EQ(result.status, ProjectionStatus::kIterationLimit);
  EXPECT_EQ(result.iterations, 10);
  EXPECT_GT(result.gap_volume, 1e-9);
  EXPECT_LE(result.inner_volume, 4.0 / 3.0 * M_PI);
  EXPECT_GE(result.outer_volume, 4.0 / 3.0 * M_PI);
}

TEST(RecursiveProjection, PRJ_006_FacesOnTheBoxAreTagged) {
  // S = P ∩ box with P = {x + y + z ≤ 1}: three inner faces lie on box planes x, y, z = −1.
  geometry::OuterPolytope3<double> s({-1, -1, -1}, {1, 1, 1});
  s.Cut({1, 1, 1}, 1.0);
  VertexOracle oracle{s.vertices()};
  ProjectionOptions options;
  options.precision = 0.0;
  const auto result = RecursiveProjection<double>(oracle, {-1, -1, -1}, {1, 1, 1}, options);
  ASSERT_EQ(result.status, ProjectionStatus::kOk);
  int box_faces = 0, other = 0;
  for (const auto& h : result.inner.halfspaces) (h.origin == geometry::HalfspaceOrigin::kBox ? box_faces : other)++;
  EXPECT_EQ(box_faces, 6);  // −x, +x, −y, +y, −z, +z all touch S (e.g. (1, −1, −1) ∈ S)
  EXPECT_EQ(other, 1);      // the cut x + y + z = 1
  EXPECT_NEAR(result.inner_volume, s.Volume(), 1e-12);
}

TEST(RecursiveProjection, PRJ_007_DeterministicAndScaleInvariant) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Vec3d> vertices;
  for (int i = 0; i < 40; ++i) vertices.push_back({u(rng), u(rng), u(rng)});
  VertexOracle a{vertices}, b{vertices};
  ProjectionOptions options;
  options.relative_precision = 1e-3;
  options.precision = 0.0;
  const auto ra = RecursiveProjection<double>(a, kBoxMin, kBoxMax, options);
  const auto rb = RecursiveProjection<double>(b, kBoxMin, kBoxMax, options);
  ASSERT_EQ(ra.inner.vertices.size(), rb.inner.vertices.size());
  for (std::size_t i = 0; i < ra.inner.vertices.size(); ++i) EXPECT_EQ(ra.inner.vertices[i], rb.inner.vertices[i]);
  EXPECT_EQ(ra.iterations, rb.iterations);
  for (double scale : {1e-6, 1e6}) {
    std::vector<Vec3d> scaled;
    for (const Vec3d& v : vertices) scaled.push_back(scale * v);
    VertexOracle s{scaled};
    const auto rs = RecursiveProjection<double>(s, scale * kBoxMin, scale * kBoxMax, options);
    ASSERT_EQ(rs.status, ProjectionStatus::kOk) << scale;
    EXPECT_EQ(rs.iterations, ra.iterations) << scale;
    EXPECT_NEAR(rs.inner_volume / (scale * scale * scale), ra.inner_volume, 1e-9 * ra.inner_volume) << scale;
  }
}

TEST(RecursiveProjection, PRJ_008_FailedQueriesAreReportedNotFatal) {
  BallOracle ball{{0, 0, 0}, 1.0};
  int calls = 0;
  auto flaky = [&](const Vec3d& d) {
    if (++calls % 5 == 0 && calls > 6) return SupportAnswer<double>{SupportStatus::kFailure, {}, 0.0};
    return ball(d);
  };
  ProjectionOptions options;
  options.precision = 1e-1;
  const auto result = RecursiveProjection<double>(flaky, kBoxMin, kBoxMax, options);
  EXPECT_GT(result.failed_queries, 0);
  EXPECT_TRUE(result.status == ProjectionStatus::kOk || result.status == ProjectionStatus::kNumericalFailure);
  EXPECT_LE(result.inner_volume, 4.0 / 3.0 * M_PI);
  EXPECT_GE(result.outer_volume, 4.0 / 3.0 * M_PI);
  ProjectionOptions bad;
  bad.precision = -1.0;
  EXPECT_EQ(RecursiveProjection<double>(ball, kBoxMin, kBoxMax, bad).status, ProjectionStatus::kInvalidOptions);
}

}  // namespace
}  // namespace polystance
