// Robust-polyhedron fuzzer (spec/ci.md FUZ-002): contact sets and G decoded from bytes, the
// polyhedron by the prism method. Sizes are capped (≤ 4 contacts, ≤ 6 vertices of G) and every
// number is a small multiple of a fixed step, so all input is finite by construction. Every result
// that claims a polyhedron or emptiness is then verified in exact arithmetic (its certificates).
// Checks: FUZ-002, PRM-001, PRM-002, STB-005, VER-008
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "polystance/stability/robust_polyhedron.h"
#include "polystance/stability/robust_lp.h"
#include "polystance/stability_exact/polyhedron_verifier.h"

namespace {

using namespace polystance;

void Fail(const char* why) {
  std::fprintf(stderr, "polyhedron_fuzzer invariant broken: %s\n", why);
  std::abort();
}

class Reader {
 public:
  Reader(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  uint8_t Byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  double Signed(double step) { return static_cast<int8_t>(Byte()) * step; }
  // x, then y, then z: each read is its own statement, because the order in which a function's
  // arguments are evaluated is unspecified (GCC and clang differ), and so would be the scenario.
  Vec3 SignedVec3(double step) {
    const double x = Signed(step);
    const double y = Signed(step);
    const double z = Signed(step);
    return Vec3(x, y, z);
  }

 private:
  const uint8_t* data_;
  size_t size_, pos_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 4 || size > 512) return 0;
  Reader in(data, size);
  Scenario s;
  s.name = "fuzz";
  s.mass = 10.0 + in.Byte();
  s.friction_sides = 3 + in.Byte() % 14;
  const double half = 0.5 + 0.25 * (in.Byte() % 8);
  s.com_box = ComBox(Vec3(-half, -half, 0.0), Vec3(half, half, 2.0 * half));
  std::vector<Vec3> g;
  const int vertices = 1 + in.Byte() % 6;
  for (int k = 0; k < vertices; ++k) g.push_back(in.SignedVec3(1.0 / 32));
  s.acceleration_polytope = AccelerationPolytope(g);
  Stance stance{"s", {}, StanceAction::kInitial, std::nullopt};
  const int contacts = 1 + in.Byte() % 4;
  for (int c = 0; c < contacts; ++c) {
    const uint8_t kind = in.Byte();
    Vec3 position = in.SignedVec3(1.0 / 128);
    position.z() = std::abs(position.z());
    Vec3 normal = in.SignedVec3(1.0 / 64);
    if (normal.norm() < 0.1) normal = Vec3::UnitZ();
    const double mu = (in.Byte() % 16) / 8.0;  // 0 … 1.875, zero friction included
    NormalForceBounds bounds;
    if (kind & 2) bounds.max = 50.0 + 4.0 * in.Byte();
    if (kind & 4) bounds.min = std::min(bounds.max / 2, in.Byte() / 32.0);
    const std::string name = "c" + std::to_string(c);
    if (kind & 1) {
      const double half_x = 0.01 * (1 + in.Byte() % 16);
      const double half_y = 0.01 * (1 + in.Byte() % 16);
      const Eigen::Vector2d half_extents(half_x, half_y);
      stance.contacts.push_back(Contact::Surface(name, position, FrameFromNormal(normal), half_extents, mu, bounds));
    } else {
      stance.contacts.push_back(Contact::Point(name, position, FrameFromNormal(normal), mu, bounds));
    }
  }
  s.stances = {stance};

  RobustPolyhedronOptions options;
  options.method = PolyhedronMethod::kPrisms;
  options.projection.precision = 1e-2;
  options.projection.max_iterations = 300;
  // Through ComputeRobustPolyhedron, so that the result carries the certification margin (VER-007).
  const RobustPolyhedron result = ComputeRobustPolyhedron(s, 0, options);
  const auto& p = result.projection;
  const double length = (s.com_box.max() - s.com_box.min()).norm();
  switch (p.status) {
    case ProjectionStatus::kOk:
      if (p.gap_volume > options.projection.precision * (1 + 1e-9)) Fail("ok with a gap above the precision");
      [[fallthrough]];
    case ProjectionStatus::kIterationLimit: {
      if (p.inner.empty() || p.outer.empty()) Fail("ok without inner or outer polytope");
      if (p.inner_volume > p.outer_volume + 1e-9 * std::pow(length, 3)) Fail("vol(inner) > vol(outer)");
      for (const auto& v : p.inner.vertices)
        for (const auto& h : p.outer.halfspaces)
          if (geometry::Dot(h.normal, v) - h.offset > 1e-7 * length) Fail("an inner vertex outside the outer polytope");
      // Inner vertices, pulled slightly towards the centroid, are robust with checked witnesses.
      Vec3 centroid = Vec3::Zero();
      for (const auto& v : p.inner.vertices) centroid += geometry::ToEigen(v);
      centroid /= static_cast<double>(p.inner.vertices.size());
      RobustLp lp(RobustModel(s, s.stances[0]));
      const std::size_t step = std::max<std::size_t>(1, p.inner.vertices.size() / 4);
      for (std::size_t k = 0; k < p.inner.vertices.size(); k += step) {
        const Vec3 v = geometry::ToEigen(p.inner.vertices[k]);
        const Vec3 c = v + 1e-6 * length * (centroid - v).normalized();
        const auto check = lp.Check(c, false);
        if (check.lp_status != LpStatus::kOptimal && check.lp_status != LpStatus::kInfeasible) continue;
        if (!check.robust) Fail("an inner vertex is not robust");
        if (!check.witness_check.ok(1e-8)) Fail("an inner vertex's witness does not check");
      }
      break;
    }
    case ProjectionStatus::kEmpty:
    case ProjectionStatus::kDegenerate:
    case ProjectionStatus::kNumericalFailure:
      break;
    default:
      Fail("unexpected status");
  }
  // The claim holds exactly (VER-008): emptiness by an exact Farkas certificate; otherwise two
  // inner vertices exactly robust, two outer halfspaces exactly valid and those pairs nested
  // exactly (a sample, evenly spaced: an exact LP with fallback pivots costs up to ~1 s under the
  // sanitizers, and the floating checks above cover every vertex and pair). A numerical failure
  // claims nothing.
  if (p.status != ProjectionStatus::kNumericalFailure) {
    std::vector<Vec3> sample_vertices;
    std::vector<OuterHalfspace> sample_halfspaces;
    const std::size_t nv = p.inner.vertices.size(), nh = p.outer.halfspaces.size();
    for (std::size_t k = 0; k < nv; k += std::max<std::size_t>(1, (nv + 1) / 2))
      sample_vertices.push_back(geometry::ToEigen(p.inner.vertices[k]));
    for (std::size_t k = 0; k < nh; k += std::max<std::size_t>(1, (nh + 1) / 2)) {
      const auto& h = p.outer.halfspaces[k];
      sample_halfspaces.push_back({geometry::ToEigen(h.normal), h.offset, h.origin == geometry::HalfspaceOrigin::kBox});
    }
    const PolyhedronVerification v = VerifyClaim(RobustModel(s, s.stances[0]), p.status, sample_vertices, sample_halfspaces);
    // VER-009's known limitation: a set empty by a Farkas gap below the LP's primal tolerance
    // (1e−9; the sweep's cases are 7e−18 and 9e−17) is a point to every floating LP, so the
    // floating claim is `degenerate` and the verifier refuses it (`empty_set`). Not a finding; a
    // larger gap would be.
    const bool below_tolerance_emptiness =
        p.status == ProjectionStatus::kDegenerate && !v.failures.empty() &&
        std::all_of(v.failures.begin(), v.failures.end(), [](const VerificationFailure& f) {
          return f.kind == VerificationFailureKind::kEmptySet && f.excess_value <= 1e-9;
        });
    // VER-010's known limitation: an unbounded internal force pair whose moment only the rounding
    // of the LP's moment columns makes nonzero. The claim holds exactly once every generator
    // weight is ≤ 1e3·F (the verifier checked that); only larger forces break it.
    const bool beyond_force_bound =
        !v.failures.empty() && std::all_of(v.failures.begin(), v.failures.end(),
                                           [](const VerificationFailure& f) { return f.beyond_force_bound; });
    if (!v.certified && !below_tolerance_emptiness && !beyond_force_bound) {
      std::fprintf(stderr, "%s\n", v.BriefReport().c_str());
      Fail("the floating result is not certified by the exact verifier");
    }
  }
  return 0;
}
