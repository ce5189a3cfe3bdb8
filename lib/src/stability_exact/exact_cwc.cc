// The CWC polyhedron in rationals (spec/cwc.md CWC-007): internal::SolveCwc over CGAL::Gmpq on
// the robust LP's data. The only translation unit that instantiates the CWC core over rationals.

#include "polystance/stability_exact/exact_cwc.h"

#include <chrono>
#include <sstream>
#include <stdexcept>

#include "lp_exact/gmpq_lp_traits.h"
#include "polystance/geometry/gmpq_traits.h"
#include "polystance/stability/cwc_core.h"
#include "stability_exact/exact_robust_lp.h"

namespace polystance {
namespace {

using Q = CGAL::Gmpq;
using internal::RationalString;

std::array<std::string, 4> HalfspaceStrings(const geometry::Halfspace3<Q>& h) {
  return {RationalString(h.normal.x), RationalString(h.normal.y), RationalString(h.normal.z), RationalString(h.offset)};
}

Q Parse(const std::string& text) {
  if (text.empty() || text.find_first_not_of("-0123456789/") != std::string::npos)
    throw std::invalid_argument("'" + text + "' is not a rational p/q");
  Q q;
  if (mpq_set_str(q.mpq(), text.c_str(), 10) != 0 || mpz_sgn(mpq_denref(q.mpq())) == 0)
    throw std::invalid_argument("'" + text + "' is not a rational p/q");
  mpq_canonicalize(q.mpq());
  return q;
}

}  // namespace

bool ExactlyWithin(const ExactPolytope& inner, const ExactPolytope& outer, std::string* why) {
  std::vector<std::array<Q, 4>> halfspaces;
  for (const auto& h : outer.halfspaces) halfspaces.push_back({Parse(h[0]), Parse(h[1]), Parse(h[2]), Parse(h[3])});
  for (std::size_t v = 0; v < inner.vertices.size(); ++v) {
    const auto& s = inner.vertices[v];
    const Q x = Parse(s[0]), y = Parse(s[1]), z = Parse(s[2]);
    for (std::size_t k = 0; k < halfspaces.size(); ++k) {
      const auto& h = halfspaces[k];
      if (h[3] < h[0] * x + h[1] * y + h[2] * z) {
        if (why) *why = "vertex " + std::to_string(v) + " (" + s[0] + ", " + s[1] + ", " + s[2] + ") violates halfspace " +
                        std::to_string(k);
        return false;
      }
    }
  }
  return true;
}

std::string ExactCwcPolyhedron::BriefReport() const {
  std::ostringstream out;
  out << "cwc " << stance << " (exact): " << ToString(status) << ", " << polytope.vertices.size() << " vertices, "
      << halfspaces.size() << " halfspaces, volume " << polytope.volume_value << ", W: " << cwc_generators
      << " generators (" << lifted_coordinates << " lifted), " << cwc_facets << " facets, " << cwc_equalities
      << " equalities; " << time_ms << " ms (dd " << dd_time_ms << ", intersection " << intersection_time_ms << ")";
  return out.str();
}

ExactCwcPolyhedron ComputeExactCwcPolyhedron(const Scenario& scenario, std::size_t stance_index,
                                             const CwcOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  ExactCwcPolyhedron out;
  const Stance& stance = scenario.stances.at(stance_index);
  out.stance = stance.name;
  auto finish = [&](CwcStatus status, std::string message) {
    out.status = status;
    out.message = std::move(message);
    out.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return out;
  };
  std::string why;
  if (!options.Validate(&why)) return finish(CwcStatus::kInvalidOptions, "options: " + why);
  const RobustModel model(scenario, stance);
  const internal::CwcCoreResult<Q> r = internal::SolveCwc(internal::CwcDataFromRobustLp<Q>(model), options);
  internal::CopyCwcCounters(r, &out);
  if (r.status == CwcStatus::kOk) {
    out.polytope.rounded = geometry::ToDoublePolytope(r.polytope);
    for (const auto& v : r.polytope.vertices)
      out.polytope.vertices.push_back({RationalString(v.x), RationalString(v.y), RationalString(v.z)});
    for (const auto& h : r.polytope.halfspaces) out.polytope.halfspaces.push_back(HalfspaceStrings(h));
    const Q volume = geometry::PolytopeVolume(r.polytope);
    out.polytope.volume = RationalString(volume);
    out.polytope.volume_value = CGAL::to_double(volume);
    geometry::Polytope3<Q> only;  // the irredundant halfspaces alone, rounded like the polytope's
    only.halfspaces = r.halfspaces;
    out.rounded_halfspaces = geometry::ToDoublePolytope(only).halfspaces;
    for (const auto& h : r.halfspaces) out.halfspaces.push_back(HalfspaceStrings(h));
    out.touches_box = r.touches_box;
  }
  return finish(r.status, r.message);
}

}  // namespace polystance
