#pragma once
// Allocation-free kernels behind qp_residuals.h, for use inside solver loops.
#include <Eigen/Core>

#include "polystance/qp/qp_problem.h"
#include "polystance/qp/qp_residuals.h"

namespace polystance::internal {

/// y ← A x (A CSC, y preallocated).
void MultiplyA(const QpSparseMatrix& a, const double* x, double* y);
/// y ← Aᵀ x.
void MultiplyAt(const QpSparseMatrix& a, const double* x, double* y);
/// y ← P x from an upper triangle.
void MultiplySymmetric(const QpSparseMatrix& p_upper, const double* x, double* y);

/// QpResiduals using the caller's buffers ax (m), px (n), aty (n).
QpResiduals ResidualsInto(const QpProblem& problem, const QpSparseMatrix& p_upper, const Eigen::VectorXd& x,
                          const Eigen::VectorXd& y, const Eigen::VectorXd& w, Eigen::VectorXd& ax,
                          Eigen::VectorXd& px, Eigen::VectorXd& aty);

/// CheckPrimalInfeasibilityCertificate with a buffer aty (n).
bool PrimalCertificateInto(const QpProblem& problem, const Eigen::VectorXd& y, const Eigen::VectorXd& w,
                           double tolerance, Eigen::VectorXd& aty);

/// CheckDualInfeasibilityCertificate with buffers pd (n), ad (m); d is not modified.
bool DualCertificateInto(const QpProblem& problem, const QpSparseMatrix& p_upper, double a_norm,
                         const Eigen::VectorXd& d, double tolerance, Eigen::VectorXd& pd, Eigen::VectorXd& ad);

/// max |A_ij|.
double MaxAbs(const QpSparseMatrix& a);

}  // namespace polystance::internal
