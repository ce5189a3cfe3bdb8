// The exact instantiation of the one simplex algorithm: Simplex<CGAL::Gmpq> (LPX-001).

#include "lp_exact/gmpq_lp_traits.h"
#include "polystance/lp/simplex_impl.h"

namespace polystance {

template class Simplex<CGAL::Gmpq>;

}  // namespace polystance
