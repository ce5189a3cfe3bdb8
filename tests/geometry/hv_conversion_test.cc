// H ↔ V conversions, redundancy removal, Hausdorff distance and mesh files.

#include "polystance/geometry/hv_conversion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "polystance/geometry/hausdorff.h"
#include "polystance/geometry/mesh_io.h"
#include "polystance/testing/geometry_random.h"

namespace polystance::geometry {
namespace {

Halfspace3<double> H(double nx, double ny, double nz, double b) {
  Halfspace3<double> h;
  h.normal = {nx, ny, nz};
  h.offset = b;
  return h;
}

std::vector<Halfspace3<double>> Octahedron() {
  std::vector<Halfspace3<double>> hs;
  for (int k = 0; k < 8; ++k) {
    hs.push_back(H((k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1, 1.0));
  }
  return hs;
}

// Each point of `a` is within tol of some point of `b` and the sizes match.
void ExpectSameVertexSet(const std::vector<Vec3d>& a, const std::vector<Vec3d>& b, double tol) {
  ASSERT_EQ(a.size(), b.size());
  for (const auto& p : a) {
    double best = 1e300;
    for (const auto& q : b) best = std::min(best, std::sqrt(SquaredNorm(p - q)));
    EXPECT_LT(best, tol);
  }
}

TEST(HvConversion, GEO_013_CubeFromHalfspacesInALargerBox) {
  std::vector<Halfspace3<double>> hs = {H(1, 0, 0, 1), H(-1, 0, 0, 0), H(0, 1, 0, 1),
                                        H(0, -1, 0, 0), H(0, 0, 1, 1), H(0, 0, -1, 0)};
  auto r = IntersectHalfspaces(hs, Vec3d{-5, -5, -5}, Vec3d{5, 5, 5});
  ASSERT_EQ(r.status, ConversionStatus::kOk);
  EXPECT_FALSE(r.touches_box);
  EXPECT_EQ(r.irredundant, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  ExpectSameVertexSet(r.polytope.vertices, testing::CubeVertices(), 1e-12);
  EXPECT_NEAR(PolytopeVolume(r.polytope), 1.0, 1e-12);
  // A halfspace system that does not bound: the box shows.
  auto open = IntersectHalfspaces({H(1, 0, 0, 1)}, Vec3d{-5, -5, -5}, Vec3d{5, 5, 5});
  ASSERT_EQ(open.status, ConversionStatus::kOk);
  EXPECT_TRUE(open.touches_box);
  EXPECT_NEAR(PolytopeVolume(open.polytope), 6.0 * 100.0, 1e-9);
  // Empty and flat systems.
  EXPECT_EQ(IntersectHalfspaces({H(1, 0, 0, 0), H(-1, 0, 0, -1)}, Vec3d{-5, -5, -5}, Vec3d{5, 5, 5})
                .status,
            ConversionStatus::kEmpty);
  EXPECT_EQ(IntersectHalfspaces({H(1, 0, 0, 0), H(-1, 0, 0, 0)}, Vec3d{-5, -5, -5}, Vec3d{5, 5, 5})
                .status,
            ConversionStatus::kEmpty);
}

TEST(HvConversion, GEO_014_RedundancyRemoval) {
  std::vector<Halfspace3<double>> hs = Octahedron();
  hs.push_back(H(1, 1, 1, 2));     // strictly redundant
  hs.push_back(H(1, 0, 0, 1));     // touches the vertex (1, 0, 0) only
  hs.push_back(H(1, 1, 0, 1));     // touches the edge from (1,0,0) to (0,1,0) only
  hs.push_back(H(2, 2, 2, 2));     // a scaled duplicate of facet 7
  hs.insert(hs.begin() + 3, H(-1, -1, 1, 1));  // an exact duplicate of facet 4, listed first
  std::vector<int> keep = IrredundantHalfspaces(hs, Vec3d{-2, -2, -2}, Vec3d{2, 2, 2});
  // The copy listed first (index 3) is kept, the original (index 5) is not.
  EXPECT_EQ(keep, (std::vector<int>{0, 1, 2, 3, 4, 6, 7, 8}));
  OuterOptions bad;
  bad.relative_tolerance = 1.0;
  EXPECT_EQ(IntersectHalfspaces(hs, Vec3d{-2, -2, -2}, Vec3d{2, 2, 2}, bad).status,
            ConversionStatus::kInvalidOptions);
  EXPECT_THROW(IntersectHalfspaces({H(0, 0, 0, 1)}, Vec3d{-2, -2, -2}, Vec3d{2, 2, 2}),
               std::invalid_argument);
}

TEST(HvConversion, GEO_015_OctahedronFacetsFromPoints) {
  std::vector<Vec3d> pts = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1},
                            {0.1, 0.2, 0.1}, {0.5, 0.5, 0}};  // interior, and on an edge
  auto r = HullOfPoints(pts);
  ASSERT_EQ(r.status, ConversionStatus::kOk);
  EXPECT_EQ(r.polytope.vertices.size(), 6u);
  ASSERT_EQ(r.polytope.halfspaces.size(), 8u);
  for (const auto& h : r.polytope.halfspaces) {
    EXPECT_EQ(h.origin, HalfspaceOrigin::kHull);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(std::abs(h.normal[k]), 1.0 / std::sqrt(3.0), 1e-15);
    EXPECT_NEAR(h.offset, 1.0 / std::sqrt(3.0), 1e-15);
  }
  EXPECT_NEAR(PolytopeVolume(r.polytope), 4.0 / 3.0, 1e-14);
  EXPECT_EQ(HullOfPoints(std::vector<Vec3d>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}).status,
            ConversionStatus::kDegenerate);
}

TEST(HvConversion, GEO_013_GEO_015_RoundTrips) {
  for (std::uint64_t seed : {4u, 5u, 6u}) {
    std::vector<Vec3d> pts = testing::RandomPointsInCube(80, seed);
    auto v_to_h = HullOfPoints(pts);
    ASSERT_EQ(v_to_h.status, ConversionStatus::kOk);
    // V → H → V: the same vertices; every input halfspace is a facet.
    auto h_to_v = IntersectHalfspaces(v_to_h.polytope.halfspaces, Vec3d{-3, -3, -3}, Vec3d{3, 3, 3});
    ASSERT_EQ(h_to_v.status, ConversionStatus::kOk);
    EXPECT_FALSE(h_to_v.touches_box);
    EXPECT_EQ(h_to_v.irredundant.size(), v_to_h.polytope.halfspaces.size());
    ExpectSameVertexSet(h_to_v.polytope.vertices, v_to_h.polytope.vertices, 1e-9);
    EXPECT_NEAR(PolytopeVolume(h_to_v.polytope), PolytopeVolume(v_to_h.polytope), 1e-12);
    // H → V → H: the same facets.
    auto again = HullOfPoints(h_to_v.polytope.vertices);
    ASSERT_EQ(again.status, ConversionStatus::kOk);
    ASSERT_EQ(again.polytope.halfspaces.size(), v_to_h.polytope.halfspaces.size());
    for (const auto& h : again.polytope.halfspaces) {
      bool matched = false;
      for (const auto& g : v_to_h.polytope.halfspaces) {
        matched |= std::sqrt(SquaredNorm(h.normal - g.normal)) < 1e-9 &&
                   std::abs(h.offset - g.offset) < 1e-9;
      }
      EXPECT_TRUE(matched);
    }
  }
}

Polytope3d Cube(double lo, double hi, Vec3d shift = {}) {
  std::vector<Vec3d> pts;
  for (const auto& p : testing::CubeVertices(lo, hi)) pts.push_back(p + shift);
  return HullOfPoints(pts).polytope;
}

TEST(Hausdorff, GEO_016_KnownPairs) {
  const Polytope3d unit = Cube(0, 1);
  EXPECT_EQ(Hausdorff(unit, unit).distance, 0.0);
  auto nested = Hausdorff(unit, Cube(0, 2));
  EXPECT_NEAR(nested.distance, std::sqrt(3.0), 1e-12);
  EXPECT_EQ(nested.a_to_b, 0.0);
  EXPECT_FALSE(nested.witness_in_a);
  EXPECT_EQ(nested.witness, (Vec3d{2, 2, 2}));
  EXPECT_NEAR(Hausdorff(unit, Cube(0, 1, {0.5, 0, 0})).distance, 0.5, 1e-12);
  const Polytope3d tetra =
      HullOfPoints(std::vector<Vec3d>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}).polytope;
  auto t = Hausdorff(tetra, unit);
  EXPECT_NEAR(t.distance, 2.0 / std::sqrt(3.0), 1e-12);  // (1,1,1) to the face x+y+z = 1
  EXPECT_NEAR(t.b_to_a, t.distance, 0.0);
  // Nearest point on an edge, on a vertex, on a face interior.
  Vec3d c;
  EXPECT_NEAR(DistanceToPolytope({2, 2, 0.5}, unit, &c), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(std::sqrt(SquaredNorm(c - Vec3d{1, 1, 0.5})), 0.0, 1e-12);
  EXPECT_NEAR(DistanceToPolytope({-1, -1, -1}, unit, &c), std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(DistanceToPolytope({0.5, 0.25, 3}, unit, &c), 2.0, 1e-12);
  EXPECT_EQ(DistanceToPolytope({0.5, 0.5, 0.5}, unit), 0.0);
  EXPECT_THROW(Hausdorff(Polytope3d(), unit), std::invalid_argument);
}

TEST(Hausdorff, GEO_016_AgreesWithSampledBoundary) {
  // A sampled lower bound: the max over points of A (vertices and random convex combinations) of
  // d(·, B) never exceeds the vertex formula, and the vertex formula is attained.
  const Polytope3d a = HullOfPoints(testing::RandomPointsOnSphere(40, 8)).polytope;
  std::vector<Vec3d> shifted;
  for (const auto& p : testing::RandomPointsOnSphere(40, 9)) shifted.push_back(0.8 * p + Vec3d{0.3, 0, 0});
  const Polytope3d b = HullOfPoints(shifted).polytope;
  auto h = Hausdorff(a, b);
  std::mt19937_64 rng(1);
  double sampled = 0.0;
  for (int trial = 0; trial < 2000; ++trial) {
    const auto& face = a.faces[rng() % a.faces.size()];
    double w0 = testing::UniformReal(rng, 0, 1), w1 = testing::UniformReal(rng, 0, 1 - w0);
    Vec3d x = w0 * a.vertices[face[0]] + w1 * a.vertices[face[1]] + (1 - w0 - w1) * a.vertices[face[2]];
    sampled = std::max(sampled, DistanceToPolytope(x, b));
  }
  EXPECT_LE(sampled, h.a_to_b + 1e-12);
  EXPECT_GT(h.distance, 0.0);
  EXPECT_NEAR(std::max(DistanceToPolytope(h.witness, h.witness_in_a ? b : a), 0.0), h.distance, 1e-15);
}

TEST(MeshIo, GEO_017_FilesParseBack) {
  const Polytope3d poly = HullOfPoints(testing::RandomPointsOnSphere(30, 3)).polytope;
  for (std::string ext : {"off", "ply", "obj"}) {
    const std::string path = std::string(POLYSTANCE_BINARY_DIR) + "/geometry_mesh_test." + ext;
    std::string error;
    ASSERT_TRUE(WriteMeshFile(path, poly, &error)) << error;
    Mesh mesh;
    ASSERT_TRUE(ReadMeshFile(path, &mesh, &error)) << ext << ": " << error;
    ASSERT_EQ(mesh.vertices.size(), poly.vertices.size());
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
      EXPECT_EQ(mesh.vertices[v], poly.vertices[v]) << ext;  // 17 digits round-trip exactly
    }
    EXPECT_EQ(mesh.faces, poly.faces) << ext;
  }
  EXPECT_EQ(MeshFormatFromPath("a/b.OFF"), MeshFormat::kOff);
  EXPECT_EQ(MeshFormatFromPath("x.stl"), std::nullopt);
  std::string error;
  EXPECT_THROW(WriteMeshFile("x.stl", poly, &error), std::invalid_argument);
  EXPECT_FALSE(WriteMeshFile("/nonexistent-dir/x.off", poly, &error));
  // Malformed files are rejected with the line.
  Mesh mesh;
  std::istringstream bad_index("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  EXPECT_FALSE(ReadMesh(bad_index, MeshFormat::kOff, &mesh, &error));
  EXPECT_NE(error.find("line 6"), std::string::npos) << error;
  std::istringstream binary("ply\nformat binary_little_endian 1.0\nelement vertex 0\nend_header\n");
  EXPECT_FALSE(ReadMesh(binary, MeshFormat::kPly, &mesh, &error));
  std::istringstream obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2/2 3/3\n");
  ASSERT_TRUE(ReadMesh(obj, MeshFormat::kObj, &mesh, &error)) << error;
  EXPECT_EQ(mesh.faces, (std::vector<std::vector<int>>{{0, 1, 2}}));
}

}  // namespace
}  // namespace polystance::geometry
