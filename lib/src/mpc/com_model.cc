#include "polystance/mpc/com_model.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace polystance::mpc {
namespace {

void CheckDt(double dt) {
  if (!std::isfinite(dt) || !(dt > 0.0)) {
    throw std::invalid_argument("dt: must be finite and > 0, got " + std::to_string(dt));
  }
}

}  // namespace

Vec9 StackState(const Vec3& c, const Vec3& cd, const Vec3& cdd) {
  Vec9 x;
  x << c, cd, cdd;
  return x;
}

Mat9 TransitionMatrix(double dt) {
  CheckDt(dt);
  const Mat3 i3 = Mat3::Identity();
  Mat9 a = Mat9::Zero();
  a.block<3, 3>(0, 0) = i3;
  a.block<3, 3>(0, 3) = dt * i3;
  a.block<3, 3>(0, 6) = 0.5 * dt * dt * i3;
  a.block<3, 3>(3, 3) = i3;
  a.block<3, 3>(3, 6) = dt * i3;
  a.block<3, 3>(6, 6) = i3;
  return a;
}

Mat93 InputMatrix(double dt) {
  CheckDt(dt);
  const Mat3 i3 = Mat3::Identity();
  Mat93 b;
  b.block<3, 3>(0, 0) = dt * dt * dt / 6.0 * i3;
  b.block<3, 3>(3, 0) = 0.5 * dt * dt * i3;
  b.block<3, 3>(6, 0) = dt * i3;
  return b;
}

CondensedModel BuildCondensedModel(double dt, int horizon) {
  if (horizon < 1) throw std::invalid_argument("horizon: must be >= 1, got " + std::to_string(horizon));
  const Mat9 a = TransitionMatrix(dt);
  const Mat93 b = InputMatrix(dt);
  CondensedModel m;
  m.phi.resize(9 * horizon, 9);
  m.psi = Eigen::MatrixXd::Zero(9 * horizon, 3 * horizon);
  // powers[p] = A^p · B, p = 0..K−1.
  Mat9 power = Mat9::Identity();
  for (int k = 1; k <= horizon; ++k) {
    power = power * a;
    m.phi.block<9, 9>(9 * (k - 1), 0) = power;
  }
  Mat93 ab = b;
  for (int p = 0; p < horizon; ++p) {
    // Block (k, j) with k − 1 − j = p, i.e. every block row k = j + 1 + p.
    for (int j = 0; j + p < horizon; ++j) m.psi.block<9, 3>(9 * (j + p), 3 * j) = ab;
    ab = a * ab;
  }
  return m;
}

Eigen::VectorXd StackedReference(const Vec3& target, int horizon) {
  Eigen::VectorXd x_bar = Eigen::VectorXd::Zero(9 * horizon);
  for (int k = 0; k < horizon; ++k) x_bar.segment<3>(9 * k) = target;
  return x_bar;
}

CondensedCost BuildCondensedCost(const CondensedModel& model, const Vec9& x0, const Vec3& target,
                                 double state_weight, double jerk_weight) {
  const int horizon = static_cast<int>(model.phi.rows() / 9);
  const Eigen::VectorXd free_error = model.phi * x0 - StackedReference(target, horizon);
  CondensedCost cost;
  cost.q_tilde = state_weight * model.psi.transpose() * model.psi;
  cost.q_tilde.diagonal().array() += jerk_weight;
  cost.c_tilde = state_weight * model.psi.transpose() * free_error;
  cost.gamma = state_weight * free_error.squaredNorm();
  return cost;
}

}  // namespace polystance::mpc
