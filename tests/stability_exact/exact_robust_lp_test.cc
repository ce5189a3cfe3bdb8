// The robust LP over rationals (spec/stability.md STB-011): its data are the model's doubles
// combined exactly, so identities of the physics hold in it — the moment of a force combination
// that has none is exactly zero — where the double LP's per-column roundings break them.
#include "stability_exact/exact_robust_lp.h"

#include <gtest/gtest.h>

#include <cmath>

#include "polystance/testing/scenario_builders.h"

namespace polystance {
namespace {

using Q = CGAL::Gmpq;

// Every entry of the rational LP against its exact formula, and its double twin within 4 ulps.
void ExpectExactEntries(const RobustModel& model) {
  const internal::ExactLpData data = internal::ExactRobustLpData(model, RobustLpKind::kSupport);
  const LpProblem<Q>& q = data.exact;
  const LpProblem<double>& d = data.floating;
  const RobustLpLayout layout = LayoutOf(model, RobustLpKind::kSupport);
  const Q length(model.length_scale()), force(model.force_scale());
  const Vec3& o = model.origin();
  const Eigen::Index p = static_cast<Eigen::Index>(model.num_points());
  const int k = model.friction_sides();
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(q.lower[a], (Q(model.box().min()[a]) - Q(o[a])) / length);
    EXPECT_EQ(q.upper[a], (Q(model.box().max()[a]) - Q(o[a])) / length);
  }
  for (Eigen::Index j = 0; j < static_cast<Eigen::Index>(model.num_vertices()); ++j) {
    const Vec3& w = model.required_forces()[j];
    for (int a = 0; a < 3; ++a) EXPECT_EQ(q.b[6 * j + a], Q(w[a]) / force);
    for (Eigen::Index i = 0; i < p; ++i) {
      Q rho[3];
      for (int a = 0; a < 3; ++a) rho[a] = (Q(model.points()[i].position[a]) - Q(o[a])) / length;
      for (int g = 0; g < k; ++g) {
        const Eigen::Index col = layout.lambda_begin + (j * p + i) * k + g;
        const Vec3 gen = model.Generator(i, g);
        const Q moment[3] = {rho[1] * Q(gen.z()) - rho[2] * Q(gen.y()), rho[2] * Q(gen.x()) - rho[0] * Q(gen.z()),
                             rho[0] * Q(gen.y()) - rho[1] * Q(gen.x())};
        for (int a = 0; a < 3; ++a) {
          EXPECT_EQ(q.A(6 * j + a, col), Q(gen[a]));
          EXPECT_EQ(q.A(6 * j + 3 + a, col), moment[a]);
        }
      }
    }
  }
  const double scale = d.A.cwiseAbs().maxCoeff();
  for (Eigen::Index j = 0; j < d.cols(); ++j)
    for (Eigen::Index i = 0; i < d.rows(); ++i)
      EXPECT_LE(std::abs(CGAL::to_double(q.A(i, j)) - d.A(i, j)), 4 * 0x1p-52 * scale) << i << " " << j;
}

TEST(ExactRobustLp, STB_011_RationalEntriesAreTheExactFormulas) {
  const Scenario three = testing::StaticThreePoints();
  ExpectExactEntries(RobustModel(three, three.stances[0]));
  const Scenario wall = testing::Sample("wall_push");  // force bounds, four vertices of G
  ExpectExactEntries(RobustModel(wall, wall.stances[0]));
}

// c1 of StaticThreePoints: weights λ on its three generators with tangential parts that cancel
// (λ = the null vector of the 2 × 3 tangential rows, their cross product) give a pure normal
// force, whose z-moment about c1's own vertical line is 0 — exactly in the rational LP. The double
// LP, rounding each ρ × g separately, gives it a z-moment ≠ 0, and its exact set then has no
// weight on c1 at all (the fuzzer's finding).
TEST(ExactRobustLp, STB_011_PureNormalForceHasExactlyZeroMomentInTheRationalLp) {
  const Scenario three = testing::StaticThreePoints();
  const RobustModel model(three, three.stances[0]);
  const internal::ExactLpData data = internal::ExactRobustLpData(model, RobustLpKind::kSupport);
  const RobustLpLayout layout = LayoutOf(model, RobustLpKind::kSupport);
  const Eigen::Index first = layout.lambda_begin + 1 * 3;  // vertex 0, point c1, generators 0..2
  Q row_x[3], row_y[3];
  for (int g = 0; g < 3; ++g) row_x[g] = data.exact.A(0, first + g), row_y[g] = data.exact.A(1, first + g);
  const Q lambda[3] = {row_x[1] * row_y[2] - row_x[2] * row_y[1], row_x[2] * row_y[0] - row_x[0] * row_y[2],
                       row_x[0] * row_y[1] - row_x[1] * row_y[0]};
  ASSERT_TRUE((lambda[0] > 0 && lambda[1] > 0 && lambda[2] > 0) || (lambda[0] < 0 && lambda[1] < 0 && lambda[2] < 0));
  Q exact_force[2] = {Q(0), Q(0)}, exact_moment(0), rounded_moment(0);
  for (int g = 0; g < 3; ++g) {
    exact_force[0] += lambda[g] * row_x[g];
    exact_force[1] += lambda[g] * row_y[g];
    exact_moment += lambda[g] * data.exact.A(5, first + g);
    rounded_moment += lambda[g] * Q(data.floating.A(5, first + g));
  }
  EXPECT_EQ(exact_force[0], 0);
  EXPECT_EQ(exact_force[1], 0);
  EXPECT_EQ(exact_moment, 0);
  EXPECT_NE(rounded_moment, 0);  // the double data's lever the exact LP no longer has
}

}  // namespace
}  // namespace polystance
