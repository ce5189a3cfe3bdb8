#pragma once
/// \file The per-stance constraints the MPC consumes (spec/mpc.md MPC-004, MPC-005), independent
/// of how they were computed: the certified inner CoM polyhedron H_P c ≤ b_P and the
/// H-representation of the acceleration polytope G, H_G c̈ ≤ b_G and A_eq c̈ = b_eq (equalities
/// when G is lower-dimensional).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "polystance/core/acceleration_polytope.h"
#include "polystance/geometry/polytope_3.h"
#include "polystance/core/types.h"

namespace polystance::mpc {

/// Rows of 3 columns: one halfspace or equality per row.
using RowMatrix3 = Eigen::Matrix<double, Eigen::Dynamic, 3>;

struct StanceConstraints {
  RowMatrix3 h_p;          ///< H_P (m_P×3): CoM polyhedron, inner certified approximation
  Eigen::VectorXd b_p;     ///< b_P (m_P) [m]
  RowMatrix3 h_g;          ///< H_G (m_G×3): facets of G within its affine hull
  Eigen::VectorXd b_g;     ///< b_G (m_G) [m/s²]
  RowMatrix3 a_eq_g;       ///< E_G (m_E×3): affine hull of G, m_E = 3 − dim G
  Eigen::VectorXd b_eq_g;  ///< e_G (m_E) [m/s²]
  /// Optional vertices of P and G. They only tighten the branch-and-bound relaxation of the fast
  /// search (MPC-013); when empty they are computed from the H-representation.
  std::vector<Vec3> p_vertices;
  std::vector<Vec3> g_vertices;
};

/// Throws std::invalid_argument naming `name`.field unless: sizes agree, every value is finite,
/// every row of h_p, h_g, a_eq_g has norm > 0, and m_P ≥ 1 (MPC-004).
void ValidateStanceConstraints(const StanceConstraints& s, const std::string& name);

/// H-representation of a convex polytope given by points, possibly lower-dimensional (MPC-005).
struct HRep3 {
  RowMatrix3 h;            ///< unit rows, h x ≤ b
  Eigen::VectorXd b;
  RowMatrix3 a_eq;         ///< orthonormal rows spanning the normal space of the affine hull
  Eigen::VectorXd b_eq;
  int dimension = 0;       ///< affine dimension 0..3
};

/// Affine hull by SVD of (v_i − v̄): singular values ≤ tol·max(1, max‖v_i‖) count as zero; the
/// null directions give the equalities; the hull in the subspace gives the inequalities (d = 1:
/// an interval; d = 2: a polygon by monotone chain; d = 3: geometry::ConvexHull3 merged facets).
/// Throws std::invalid_argument ("vertices: …") for an empty or non-finite set.
HRep3 ConvexHullHRep(const std::vector<Vec3>& vertices, double tol = 1e-9);

/// Stance constraints from a CoM polyhedron H-representation and G's vertices.
StanceConstraints MakeStanceConstraints(const RowMatrix3& h_p, const Eigen::VectorXd& b_p,
                                        const AccelerationPolytope& g, double tol = 1e-9);

/// Stance constraints from a CoM polyhedron given as a polytope (e.g. the robust inner polyhedron
/// of the stability module): its halfspaces become H_P c ≤ b_P and its vertices p_vertices.
/// Throws std::invalid_argument ("polytope: …") when it has no halfspace.
StanceConstraints StanceConstraintsFromPolytope(const geometry::Polytope3d& polytope, const AccelerationPolytope& g,
                                                double tol = 1e-9);

/// The box lo ≤ x ≤ hi as 6 unit halfspaces (−x, +x, −y, +y, −z, +z).
void BoxHRep(const Vec3& lo, const Vec3& hi, RowMatrix3* h, Eigen::VectorXd* b);

/// Vertices of the polyhedron {x : h x ≤ b} (geometry::IntersectHalfspaces within the cube
/// |x|∞ ≤ box); empty when it is empty, flat, or reaches the cube (unbounded or too large).
std::vector<Vec3> PolyhedronVertices(const RowMatrix3& h, const Eigen::VectorXd& b, double box = 1e3);

/// max_i (h_i x − b_i), −inf for no rows.
double MaxViolation(const RowMatrix3& h, const Eigen::VectorXd& b, const Vec3& x);

}  // namespace polystance::mpc
