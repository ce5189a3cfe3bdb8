// The robust-equilibrium LP: support function, membership with evidence, margin
// (spec/stability.md STB-003…STB-009).
#include "polystance/stability/robust_lp.h"
#include "polystance/stability/robust_lp_impl.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace polystance {
namespace {

void CheckVector(const Vec3& v, const char* name) {
  if (!v.allFinite()) throw std::invalid_argument(std::string(name) + ": must be a finite 3-vector");
}

}  // namespace

RobustLpLayout LayoutOf(const RobustModel& model, RobustLpKind kind) {
  RobustLpLayout layout;
  const Eigen::Index v = static_cast<Eigen::Index>(model.num_vertices());
  const Eigen::Index p = static_cast<Eigen::Index>(model.num_points());
  const Eigen::Index k = model.friction_sides();
  const Eigen::Index nb = static_cast<Eigen::Index>(model.bounded_points().size());
  layout.margin_column = kind == RobustLpKind::kMargin ? 3 : -1;
  layout.lambda_begin = kind == RobustLpKind::kMargin ? 4 : 3;
  layout.slack_begin = layout.lambda_begin + v * p * k;
  layout.cols = layout.slack_begin + v * nb;
  layout.rows = 6 * v + v * nb;
  return layout;
}

template LpProblem<double> BuildRobustLp<double>(const RobustModel&, RobustLpKind, const Vec3&);
template LpProblem<long double> BuildRobustLp<long double>(const RobustModel&, RobustLpKind, const Vec3&);

RobustLp::RobustLp(RobustModel model, const Simplex<double>::Options& options)
    : model_(std::move(model)), options_(options), support_(options), membership_(options), margin_(options) {
  std::string why;
  if (!options.Validate(&why)) throw std::invalid_argument("options: " + why);
  support_.Load(BuildRobustLp(model_, RobustLpKind::kSupport));
}

SupportResult RobustLp::Support(const Vec3& direction) {
  CheckVector(direction, "direction");
  if (!(direction.cwiseAbs().maxCoeff() > 0.0)) throw std::invalid_argument("direction: must be non-zero");
  if (objective_.size() != support_.problem().cols()) objective_ = Eigen::VectorXd::Zero(support_.problem().cols());
  objective_.head<3>() = -direction / direction.cwiseAbs().maxCoeff();
  support_.SetObjective(objective_);
  SupportResult out;
  out.status = SolveWithRestarts(support_, &support_summary_);
  out.iterations = support_summary_.iterations;
  out.warm_start = support_summary_.warm_start;
  if (out.status == LpStatus::kOptimal) {
    out.point = model_.origin() + model_.length_scale() * Vec3(support_summary_.x.head<3>());
    out.value = direction.dot(out.point);
  }
  // A failed solve leaves a basis that may be poor; the next query starts cold.
  if (out.status != LpStatus::kOptimal) support_.ResetBasis();
  return out;
}

RobustnessResult RobustLp::Check(const Vec3& com, bool with_margin) {
  CheckVector(com, "com");
  RobustnessResult out;
  const Vec3 scaled = (com - model_.origin()) / model_.length_scale();
  if (!membership_loaded_) {
    membership_.Load(BuildRobustLp(model_, RobustLpKind::kMembership, com));
    membership_loaded_ = true;
  } else {
    for (int a = 0; a < 3; ++a) membership_.SetVariableBounds(a, scaled[a], scaled[a]);
  }
  out.lp_status = SolveWithRestarts(membership_, &membership_summary_);
  out.iterations = membership_summary_.iterations;
  const RobustLpLayout layout = LayoutOf(model_, RobustLpKind::kMembership);
  const std::size_t v = model_.num_vertices(), p = model_.num_points();
  const int k = model_.friction_sides();
  const double force = model_.force_scale(), length = model_.length_scale();
  if (out.lp_status == LpStatus::kOptimal) {
    RobustWitness witness;
    witness.forces.assign(v, std::vector<Vec3>(p, Vec3::Zero()));
    for (std::size_t j = 0; j < v; ++j)
      for (std::size_t i = 0; i < p; ++i)
        for (int g = 0; g < k; ++g) {
          const double lambda = membership_summary_.x[layout.lambda_begin + (j * p + i) * k + g];
          witness.forces[j][i] += force * std::max(lambda, 0.0) * model_.Generator(i, g);
        }
    out.witness_check = model_.CheckWitness(com, witness);
    out.witness = std::move(witness);
    out.robust = true;
    out.message = "robust: witness forces for every vertex of G";
  } else if (out.lp_status == LpStatus::kInfeasible) {
    // Physical multipliers from the LP's Farkas vector (STB-006): u = y_f/F + o × y_τ/(LF), v = y_τ/(LF).
    RobustCertificate certificate;
    double largest = 0.0;
    for (std::size_t j = 0; j < v; ++j) {
      const Vec3 yf = membership_summary_.farkas.segment<3>(6 * j);
      const Vec3 yt = membership_summary_.farkas.segment<3>(6 * j + 3);
      Eigen::Matrix<double, 6, 1> mult;
      mult.head<3>() = yf / force + model_.origin().cross(yt) / (length * force);
      mult.tail<3>() = yt / (length * force);
      largest = std::max(largest, mult.cwiseAbs().maxCoeff());
      certificate.multipliers.push_back(mult);
    }
    if (largest > 0.0)
      for (auto& mult : certificate.multipliers) mult /= largest;
    out.certificate_check = model_.CheckCertificate(com, certificate);
    out.certificate = std::move(certificate);
    out.robust = false;
    out.message = "not robust: infeasibility certificate";
  } else {
    out.robust = false;
    out.message = std::string("membership LP ended with status ") + ToString(out.lp_status);
    membership_.ResetBasis();
  }
  if (with_margin) {
    if (!margin_loaded_) {
      margin_.Load(BuildRobustLp(model_, RobustLpKind::kMargin, com));
      margin_loaded_ = true;
    } else {
      for (int a = 0; a < 3; ++a) margin_.SetVariableBounds(a, scaled[a], scaled[a]);
    }
    out.margin_status = SolveWithRestarts(margin_, &margin_summary_);
    out.iterations += margin_summary_.iterations;
    const Eigen::Index t = LayoutOf(model_, RobustLpKind::kMargin).margin_column;
    if (out.margin_status == LpStatus::kOptimal) {
      out.margin = margin_summary_.x[t];
    } else if (out.margin_status == LpStatus::kInfeasible) {
      out.margin = -std::numeric_limits<double>::infinity();
    } else {
      out.margin = std::numeric_limits<double>::quiet_NaN();
      margin_.ResetBasis();
    }
  }
  return out;
}

RobustnessResult IsRobust(const Stance& stance, const Scenario& scenario, const Vec3& com, bool with_margin) {
  RobustLp lp(RobustModel(scenario, stance));
  return lp.Check(com, with_margin);
}

}  // namespace polystance
