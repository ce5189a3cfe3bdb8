// The rational instantiation of BuildRobustLp (STB-011): the one translation unit that builds the
// robust LP over CGAL::Gmpq.
#include "stability_exact/exact_robust_lp.h"

#include "polystance/stability/robust_lp_impl.h"

namespace polystance {

template LpProblem<CGAL::Gmpq> BuildRobustLp<CGAL::Gmpq>(const RobustModel&, RobustLpKind, const Vec3&);

namespace internal {

ExactLpData ExactRobustLpData(const RobustModel& model, RobustLpKind kind, const Vec3& com) {
  return {BuildRobustLp<CGAL::Gmpq>(model, kind, com), BuildRobustLp<double>(model, kind, com),
          BuildRobustLp<long double>(model, kind, com)};
}

}  // namespace internal
}  // namespace polystance
