// Explicit instantiations for double, so that users of the headers do not re-instantiate them.

#include "polystance/geometry/convex_hull_3.h"
#include "polystance/geometry/double_description.h"
#include "polystance/geometry/hv_conversion.h"
#include "polystance/geometry/outer_polytope_3.h"

namespace polystance::geometry {

template class ConvexHull3<double>;
template class OuterPolytope3<double>;
template HalfspaceIntersection3<double> IntersectHalfspaces(const std::vector<Halfspace3<double>>&,
                                                            const Vec3d&, const Vec3d&,
                                                            const OuterOptions&);
template PointsHull3<double> HullOfPoints(const std::vector<Vec3d>&, const HullOptions&);
template Polytope3d ToDoublePolytope(const Polytope3<double>&);
template double PolytopeVolume(const Polytope3<double>&);
template ConeGenerators<double> ComputeConeGenerators(const ConeFaces<double>&, const DdOptions&);
template ConeFaces<double> ComputeConeFaces(const ConeGenerators<double>&, const DdOptions&);

}  // namespace polystance::geometry
