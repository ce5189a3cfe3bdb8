// The simplex instantiated for long double (spec/lp.md LP-016): the precision boost between the
// double and the exact simplex (spec/exact_polyhedron.md EXP-006).
#include "polystance/lp/simplex_impl.h"

namespace polystance {

template class Simplex<long double>;

}  // namespace polystance
