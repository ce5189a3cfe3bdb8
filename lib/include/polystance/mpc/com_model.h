#pragma once
/// \file The jerk-integrated CoM model of [paper] eq. 8–15 (spec/mpc.md MPC-001, MPC-002):
/// x_{k+1} = A x_k + B u_k with x = (c, ċ, c̈) ∈ R⁹ and u the jerk ∈ R³, its condensed form
/// X = Φ x0 + Ψ U and the quadratic cost ‖X − X̄‖²_Wx + Wu‖U‖² = UᵀQ̃U + 2c̃ᵀU + γ.

#include <Eigen/Core>

#include "polystance/core/types.h"

namespace polystance::mpc {

using Mat9 = Eigen::Matrix<double, 9, 9>;
using Mat93 = Eigen::Matrix<double, 9, 3>;
using Vec9 = Eigen::Matrix<double, 9, 1>;

/// Stacks (c, ċ, c̈) into x ∈ R⁹.
Vec9 StackState(const Vec3& c, const Vec3& cd, const Vec3& cdd);

/// A = [[I, dt I, dt²/2 I], [0, I, dt I], [0, 0, I]] (MPC-001). Throws std::invalid_argument
/// ("dt: …") unless dt > 0 and finite.
Mat9 TransitionMatrix(double dt);
/// B = [dt³/6 I; dt²/2 I; dt I] (MPC-001).
Mat93 InputMatrix(double dt);

/// The condensed model over k = 1..K (MPC-002, [paper] eq. 11–12):
/// Φ = [A; A²; …; A^K] (9K×9), Ψ block (k, j) = A^{k−1−j} B for j < k (9K×3K, lower block
/// triangular), so that X = (x_1, …, x_K) = Φ x0 + Ψ U with U = (u_0, …, u_{K−1}).
struct CondensedModel {
  Eigen::MatrixXd phi;
  Eigen::MatrixXd psi;
};

/// Throws std::invalid_argument ("horizon: …") unless horizon ≥ 1, and for a bad dt.
CondensedModel BuildCondensedModel(double dt, int horizon);

/// The cost of MPC-003 as a QP in U: ‖X − X̄‖²_Wx + Wu‖U‖² = UᵀQ̃U + 2c̃ᵀU + γ with
/// Wx = state_weight·I, Q̃ = ΨᵀWxΨ + Wu I, c̃ = ΨᵀWx(Φx0 − X̄), γ = ‖Φx0 − X̄‖²_Wx ([paper]
/// eq. 13–15; the paper's ½UᵀQU + cᵀU has Q = 2Q̃, c = 2c̃).
struct CondensedCost {
  Eigen::MatrixXd q_tilde;   ///< 3K×3K, symmetric positive definite when Wu > 0
  Eigen::VectorXd c_tilde;   ///< 3K
  double gamma = 0.0;
};

/// X̄ = (target, 0, 0) at every k = 1..K.
Eigen::VectorXd StackedReference(const Vec3& target, int horizon);

CondensedCost BuildCondensedCost(const CondensedModel& model, const Vec9& x0, const Vec3& target,
                                 double state_weight, double jerk_weight);

}  // namespace polystance::mpc
