// Double description on known cones, a 6D contact wrench cone checked against brute force, and
// the H ↔ V round trips by duality.

#include "polystance/geometry/double_description.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <set>
#include <stdexcept>

#include "polystance/testing/geometry_cones.h"

namespace polystance::geometry {
namespace {

using Rows = std::vector<std::vector<double>>;

double DotRow(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
  return s;
}

// Scaled to unit ∞-norm: directions are compared up to a positive factor.
std::vector<double> Unit(std::vector<double> v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  for (double& x : v) x /= m;
  return v;
}

bool SameDirection(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> ua = Unit(a), ub = Unit(b);
  for (std::size_t k = 0; k < ua.size(); ++k) {
    if (std::abs(ua[k] - ub[k]) > 1e-9) return false;
  }
  return true;
}

// The distinct directions of `rows` (within 1e−9).
Rows Distinct(const Rows& rows) {
  Rows out;
  for (const auto& r : rows) {
    bool seen = false;
    for (const auto& o : out) seen |= SameDirection(r, o);
    if (!seen) out.push_back(r);
  }
  return out;
}

// `got` and `want` are the same set of directions, one to one.
::testing::AssertionResult SameDirections(const Rows& got, const Rows& want) {
  if (got.size() != want.size()) {
    return ::testing::AssertionFailure() << got.size() << " directions, expected " << want.size();
  }
  std::vector<char> used(want.size(), 0);
  for (std::size_t i = 0; i < got.size(); ++i) {
    bool found = false;
    for (std::size_t j = 0; j < want.size() && !found; ++j) {
      if (!used[j] && SameDirection(got[i], want[j])) used[j] = 1, found = true;
    }
    if (!found) return ::testing::AssertionFailure() << "direction " << i << " has no match";
  }
  return ::testing::AssertionSuccess();
}

int Rank(const Rows& rows, int dim) {
  if (rows.empty()) return 0;
  Eigen::MatrixXd m(rows.size(), dim);
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (int k = 0; k < dim; ++k) m(i, k) = rows[i][k];
  Eigen::FullPivLU<Eigen::MatrixXd> lu(m);
  lu.setThreshold(1e-9);
  return static_cast<int>(lu.rank());
}

// The certificate checks of a face form: every generator satisfies Hx ≤ 0 and Ex = 0, and every
// facet is tight on generators spanning a (dim(cone) − 1)-dimensional space.
void ExpectFaceFormOf(const Rows& generators, const ConeFaces<double>& faces) {
  ASSERT_EQ(faces.summary.status, DdStatus::kOk);
  const int dim = faces.dim;
  const int cone_dim = Rank(generators, dim);
  EXPECT_EQ(static_cast<int>(faces.equalities.size()), dim - cone_dim);
  for (const auto& g : generators) {
    for (const auto& e : faces.equalities) EXPECT_NEAR(DotRow(e, g), 0.0, 1e-9);
    for (const auto& h : faces.inequalities) EXPECT_LE(DotRow(h, g), 1e-9);
  }
  for (const auto& h : faces.inequalities) {
    Rows tight;
    for (const auto& g : generators) {
      if (std::abs(DotRow(h, g)) <= 1e-9) tight.push_back(g);
    }
    EXPECT_EQ(Rank(tight, dim), cone_dim - 1);
  }
}

TEST(DoubleDescription, GEO_018_SquarePyramidCone) {
  ConeGenerators<double> v;
  v.dim = 3;
  v.rays = {{1, 1, 1}, {1, -1, 1}, {-1, 1, 1}, {-1, -1, 1}};
  auto h = ComputeConeFaces(v);
  ExpectFaceFormOf(v.rays, h);
  EXPECT_TRUE(h.equalities.empty());
  EXPECT_TRUE(SameDirections(h.inequalities, {{1, 0, -1}, {-1, 0, -1}, {0, 1, -1}, {0, -1, -1}}));
  // Redundant generators (interior, on a facet, duplicated, scaled, zero) change nothing.
  v.rays.push_back({0, 0, 1});
  v.rays.push_back({1, 0, 1});
  v.rays.push_back({2, 2, 2});
  v.rays.push_back({0, 0, 0});
  auto h2 = ComputeConeFaces(v);
  ExpectFaceFormOf(v.rays, h2);
  EXPECT_TRUE(SameDirections(h2.inequalities, h.inequalities));
  EXPECT_EQ(h2.inequalities.size(), 4u);
}

TEST(DoubleDescription, GEO_018_LowerDimensionalConesGetEqualities) {
  ConeGenerators<double> quadrant;
  quadrant.dim = 3;
  quadrant.rays = {{1, 0, 0}, {0, 1, 0}};
  auto h = ComputeConeFaces(quadrant);
  ExpectFaceFormOf(quadrant.rays, h);
  ASSERT_EQ(h.equalities.size(), 1u);
  EXPECT_TRUE(SameDirections(h.equalities, {{0, 0, 1}}));
  EXPECT_TRUE(SameDirections(h.inequalities, {{-1, 0, 0}, {0, -1, 0}}));
  // A ray alone: a half-line, 2 equalities and 1 inequality.
  ConeGenerators<double> ray;
  ray.dim = 3;
  ray.rays = {{1, 2, 3}};
  auto hr = ComputeConeFaces(ray);
  ExpectFaceFormOf(ray.rays, hr);
  EXPECT_EQ(hr.inequalities.size(), 1u);
  // Generators with lines: the halfspace z ≥ 0.
  ConeGenerators<double> half;
  half.dim = 3;
  half.rays = {{0, 0, 1}, {1, 1, 1}};
  half.lines = {{1, 0, 0}, {0, 1, 0}};
  auto hh = ComputeConeFaces(half);
  ASSERT_EQ(hh.summary.status, DdStatus::kOk);
  EXPECT_TRUE(hh.equalities.empty());
  EXPECT_TRUE(SameDirections(hh.inequalities, {{0, 0, -1}}));
  // The zero cone: x = 0.
  ConeGenerators<double> zero;
  zero.dim = 2;
  auto hz = ComputeConeFaces(zero);
  EXPECT_EQ(hz.equalities.size(), 2u);
  EXPECT_TRUE(hz.inequalities.empty());
}

TEST(DoubleDescription, GEO_019_GeneratorsFromFaces) {
  ConeFaces<double> pyramid;
  pyramid.dim = 3;
  pyramid.inequalities = {{1, 0, -1}, {-1, 0, -1}, {0, 1, -1}, {0, -1, -1}, {0, 0, -1}};
  auto v = ComputeConeGenerators(pyramid);
  ASSERT_EQ(v.summary.status, DdStatus::kOk);
  EXPECT_TRUE(v.lines.empty());
  EXPECT_TRUE(SameDirections(v.rays, {{1, 1, 1}, {1, -1, 1}, {-1, 1, 1}, {-1, -1, 1}}));
  // A halfspace: 2 lines and 1 ray; no constraint: R³.
  ConeFaces<double> half;
  half.dim = 3;
  half.inequalities = {{0, 0, 1}};
  auto vh = ComputeConeGenerators(half);
  EXPECT_EQ(vh.lines.size(), 2u);
  ASSERT_EQ(vh.rays.size(), 1u);
  EXPECT_TRUE(SameDirection(vh.rays[0], {0, 0, -1}));
  ConeFaces<double> all;
  all.dim = 3;
  EXPECT_EQ(ComputeConeGenerators(all).lines.size(), 3u);
  // Equalities: the pyramid cut by the plane x = y is the 2D cone spanned by ±(1,1,1)… only the
  // (1,1,1) and (−1,−1,1) edges survive.
  pyramid.equalities = {{1, -1, 0}};
  auto ve = ComputeConeGenerators(pyramid);
  EXPECT_TRUE(ve.lines.empty());
  EXPECT_TRUE(SameDirections(ve.rays, {{1, 1, 1}, {-1, -1, 1}}));
}

TEST(DoubleDescription, GEO_018_GEO_020_WrenchConeMatchesBruteForce) {
  // Three contacts with 4-sided cones in R⁶: 12 generators; brute force over all 5-subsets.
  std::vector<Vec3d> pos = {{0.3, -0.2, 0}, {-0.4, -0.1, 0.05}, {0.1, 0.5, 0.3}};
  std::vector<Vec3d> nrm = {{0, 0, 1}, {0, 0, 1}, {0, -0.6, 0.8}};
  Rows gens = testing::WrenchConeGenerators(pos, nrm, 0.6, 4);
  ConeGenerators<double> v;
  v.dim = 6;
  v.rays = gens;
  auto h = ComputeConeFaces(v);
  ExpectFaceFormOf(gens, h);
  Rows brute;
  const int n = static_cast<int>(gens.size());
  for (int mask = 0; mask < (1 << n); ++mask) {
    if (__builtin_popcount(mask) != 5) continue;
    Eigen::MatrixXd m(5, 6);
    int r = 0;
    for (int i = 0; i < n; ++i)
      if (mask >> i & 1) {
        for (int k = 0; k < 6; ++k) m(r, k) = gens[i][k];
        ++r;
      }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(m);
    lu.setThreshold(1e-9);
    if (lu.rank() != 5) continue;
    Eigen::VectorXd nvec = lu.kernel().col(0);
    int pos_count = 0, neg_count = 0;
    for (const auto& g : gens) {
      double s = 0;
      for (int k = 0; k < 6; ++k) s += nvec[k] * g[k];
      if (s > 1e-9) ++pos_count;
      if (s < -1e-9) ++neg_count;
    }
    if (pos_count == 0) brute.push_back(std::vector<double>(nvec.data(), nvec.data() + 6));
    if (neg_count == 0) {
      Eigen::VectorXd neg = -nvec;
      brute.push_back(std::vector<double>(neg.data(), neg.data() + 6));
    }
  }
  EXPECT_TRUE(SameDirections(h.inequalities, Distinct(brute)));
  EXPECT_GT(h.summary.adjacent_pairs, 0);
  // H → V recovers the extreme generators: all 12 here.
  auto back = ComputeConeGenerators(h);
  ASSERT_EQ(back.summary.status, DdStatus::kOk);
  EXPECT_TRUE(back.lines.empty());
  EXPECT_TRUE(SameDirections(back.rays, gens));
}

TEST(DoubleDescription, GEO_018_FourContactWrenchCone) {
  std::vector<Vec3d> pos, nrm;
  testing::FourContacts(&pos, &nrm);
  Rows gens = testing::WrenchConeGenerators(pos, nrm, 0.5, 8);
  ConeGenerators<double> v;
  v.dim = 6;
  v.rays = gens;
  auto h = ComputeConeFaces(v);
  ExpectFaceFormOf(gens, h);
  EXPECT_GT(h.inequalities.size(), 6u);
  auto back = ComputeConeGenerators(h);
  EXPECT_TRUE(SameDirections(back.rays, gens));
}

TEST(DoubleDescription, GEO_020_NearDegenerateGeneratorsWithinTolerance) {
  ConeGenerators<double> v;
  v.dim = 3;
  v.rays = {{1, 1, 1}, {1, -1, 1}, {-1, 1, 1}, {-1, -1, 1},
            {1 + 1e-14, 1 - 1e-14, 1},   // a near-duplicate of the first
            {1, 1e-15, 1}};              // on the facet x = z up to rounding
  auto h = ComputeConeFaces(v);
  EXPECT_EQ(h.inequalities.size(), 4u);
  // With zero tolerance the perturbations are real: more facets appear, all still valid.
  DdOptions exact_signs;
  exact_signs.relative_tolerance = 0.0;
  auto h0 = ComputeConeFaces(v, exact_signs);
  EXPECT_GT(h0.inequalities.size(), 4u);
  for (const auto& g : v.rays)
    for (const auto& f : h0.inequalities) EXPECT_LE(DotRow(f, g), 1e-12);
}

// Regression (found by the GEO_018 property): a ray entry that should be 0 came out as −1e−17;
// the zero test scaled by Σ|a_k r_k| then called a·r = −1e−17 nonzero for a = e_3, and the H → V
// pass produced duplicate and spurious rays. The zero test now scales by ‖a‖₁·‖r‖∞.
TEST(DoubleDescription, GEO_020_TinyEntryCountsAsZero) {
  ConeGenerators<double> v;
  v.dim = 5;
  v.rays = {{-2, -2, -2, -2, -2}, {-2, -2, 0, -2, -1}, {-2, -1, 0, -2, -2}, {-2, -2, 0, -1, -2},
            {-2, -2, -2, -2, -1}, {-2, -2, -2, 0, -2}, {-2, -2, 0, 1, -2}};
  auto h = ComputeConeFaces(v);
  ExpectFaceFormOf(v.rays, h);
  auto back = ComputeConeGenerators(h);
  ASSERT_EQ(back.summary.status, DdStatus::kOk);
  EXPECT_TRUE(back.lines.empty());
  EXPECT_TRUE(SameDirections(Distinct(back.rays), back.rays));  // no duplicates
  for (const auto& r : back.rays) {
    bool is_generator = false;
    for (const auto& g : v.rays) is_generator |= SameDirection(r, g);
    EXPECT_TRUE(is_generator);
  }
}

TEST(DoubleDescription, GEO_022_ContractsAndOptions) {
  ConeGenerators<double> v;
  v.dim = 3;
  v.rays = {{1, 1}};
  EXPECT_THROW(ComputeConeFaces(v), std::invalid_argument);
  v.rays = {{1, 1, std::nan("")}};
  EXPECT_THROW(ComputeConeFaces(v), std::invalid_argument);
  v.dim = 0;
  v.rays.clear();
  EXPECT_THROW(ComputeConeFaces(v), std::invalid_argument);
  ConeFaces<double> f;
  f.dim = 2;
  f.equalities = {{1, 2, 3}};
  try {
    ComputeConeGenerators(f);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("faces.equalities[0]"), std::string::npos);
  }
  DdOptions bad;
  bad.max_rays = 0;
  v.dim = 3;
  EXPECT_EQ(ComputeConeFaces(v, bad).summary.status, DdStatus::kInvalidOptions);
  DdOptions small;
  small.max_rays = 3;
  std::vector<Vec3d> pos, nrm;
  testing::FourContacts(&pos, &nrm);
  v.dim = 6;
  v.rays = testing::WrenchConeGenerators(pos, nrm, 0.5, 8);
  auto capped = ComputeConeFaces(v, small);
  EXPECT_EQ(capped.summary.status, DdStatus::kTooManyRays);
  EXPECT_TRUE(capped.inequalities.empty());
}

}  // namespace
}  // namespace polystance::geometry
