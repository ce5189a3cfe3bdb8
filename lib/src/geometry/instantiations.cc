// Explicit instantiations for double, so that users of the headers do not re-instantiate them.

#include "polystance/geometry/convex_hull_3.h"
#include "polystance/geometry/outer_polytope_3.h"

namespace polystance::geometry {

template class ConvexHull3<double>;
template class OuterPolytope3<double>;

}  // namespace polystance::geometry
