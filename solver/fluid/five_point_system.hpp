// A sparse linear system on a rectangular m0 x m1 lattice with a fixed five-point
// pattern (row r = i + m0 j couples to i +- 1 and j +- 1): the momentum equations of
// one velocity component and the pressure correction. The pattern is built once;
// assembly writes the coefficients in place (no allocation, no triplet sort per
// iteration), and the solvers keep their symbolic analysis between iterations.
#pragma once
#include <array>
#include <vector>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

namespace fbvv::fluid {

enum class Neighbour { diag = 0, minus0 = 1, plus0 = 2, minus1 = 3, plus1 = 4 };

class FivePointSystem {
 public:
  FivePointSystem(int m0, int m1);

  int size() const { return m0_ * m1_; }
  int m0() const { return m0_; }
  int m1() const { return m1_; }

  /// Zeroes every coefficient and the right-hand side.
  void clear();
  /// Coefficient A(r, neighbour of r); the neighbour must exist in the lattice.
  double& coeff(int r, Neighbour n) { return values_[pos_[r][static_cast<int>(n)]]; }
  double coeff(int r, Neighbour n) const { return values_[pos_[r][static_cast<int>(n)]]; }
  bool has(int r, Neighbour n) const { return pos_[r][static_cast<int>(n)] >= 0; }
  /// Row of the neighbour (r +- 1 or r +- m0).
  int neighbour_row(int r, Neighbour n) const;
  Eigen::VectorXd& rhs() { return b_; }
  const Eigen::VectorXd& rhs() const { return b_; }
  const Eigen::SparseMatrix<double>& matrix() const { return a_; }

  /// b - A x.
  Eigen::VectorXd residual(const Eigen::VectorXd& x) const { return b_ - a_ * x; }

 private:
  int m0_, m1_;
  Eigen::SparseMatrix<double> a_;
  double* values_ = nullptr;
  std::vector<std::array<int, 5>> pos_;
  Eigen::VectorXd b_;
};

/// BiCGSTAB with a diagonal preconditioner (the momentum equations are diagonally
/// dominant); returns the iterations used. Throws fbvv::NumericalError on breakdown.
class MomentumLinearSolver {
 public:
  int solve(const FivePointSystem& s, Eigen::VectorXd& x, double rel_tolerance, int max_iter);

 private:
  Eigen::BiCGSTAB<Eigen::SparseMatrix<double>, Eigen::DiagonalPreconditioner<double>> solver_;
};

/// The symmetric pressure-correction system: sparse LDL^T (pattern analysed once) or
/// conjugate gradients with an incomplete Cholesky preconditioner.
enum class PressureSolverKind { direct, conjugate_gradient };

class PressureLinearSolver {
 public:
  explicit PressureLinearSolver(PressureSolverKind kind = PressureSolverKind::direct)
      : kind_(kind) {}
  int solve(const FivePointSystem& s, Eigen::VectorXd& x, double rel_tolerance, int max_iter);

 private:
  PressureSolverKind kind_;
  bool analysed_ = false;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                           Eigen::IncompleteCholesky<double>>
      cg_;
};

}  // namespace fbvv::fluid
