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

#include "solver/fluid/banded_cholesky.hpp"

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
  int neighbour_row(int r, Neighbour n) const {
    switch (n) {
      case Neighbour::diag:
        return r;
      case Neighbour::minus0:
        return r - 1;
      case Neighbour::plus0:
        return r + 1;
      case Neighbour::minus1:
        return r - m0_;
      case Neighbour::plus1:
        return r + m0_;
    }
    return r;
  }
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

/// The symmetric pressure-correction system: direct, or conjugate gradients with an
/// incomplete Cholesky preconditioner (to the caller's tolerance).
///
/// direct: solved to a relative residual of kDirectPressureTolerance, or to the
/// caller's absolute residual (a small fraction of the SIMPLE mass tolerance), by
/// conjugate gradients preconditioned with an exact factorisation of an earlier
/// matrix of the same pattern: a band Cholesky on narrow lattices
/// (banded_cholesky.hpp), else a sparse LDL^T (pattern analysed once). Between SIMPLE
/// iterations and gas steps the matrix changes little, so the old factor is a nearly
/// exact inverse and a few cheap solves replace a new factorisation; the matrix is
/// factorised afresh when the iterations needed pass kRefactorIterations, and a solve
/// that does not converge within kMaxReuseIterations falls back to a fresh factor.
enum class PressureSolverKind { direct, conjugate_gradient };

/// Widest lattice (cells across its shorter axis) the direct pressure solver factorises
/// as a band; wider ones go to the sparse LDL^T, whose cost grows more slowly.
inline constexpr int kBandedPressureLimit = 64;
/// Relative residual |b - A x| / |b| of the direct pressure solve.
inline constexpr double kDirectPressureTolerance = 1e-6;
inline constexpr int kRefactorIterations = 6;
inline constexpr int kMaxReuseIterations = 25;

class PressureLinearSolver {
 public:
  explicit PressureLinearSolver(PressureSolverKind kind = PressureSolverKind::direct)
      : kind_(kind) {}
  /// Returns the iterations used (0: a fresh factorisation solved the system directly).
  /// The direct kind also stops once |b - A x| <= absolute_tolerance (0: never).
  int solve(const FivePointSystem& s, Eigen::VectorXd& x, double rel_tolerance, int max_iter,
            double absolute_tolerance = 0);
  /// Fresh factorisations so far (direct kind).
  long factorisations() const { return factorisations_; }

 private:
  void factorize(const FivePointSystem& s);
  void apply_factor(const Eigen::VectorXd& r, Eigen::VectorXd& z);
  /// Conjugate gradients preconditioned by the held factor; false if not converged.
  bool reuse_factor(const FivePointSystem& s, Eigen::VectorXd& x, double relative_tolerance,
                    double absolute_tolerance, int& iterations);

  PressureSolverKind kind_;
  bool analysed_ = false;
  bool banded_ = false;
  bool factored_ = false;
  bool refactor_ = true;
  long factorisations_ = 0;
  Eigen::VectorXd r_, z_, p_, q_;
  BandedCholesky band_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                           Eigen::IncompleteCholesky<double>>
      cg_;
};

}  // namespace fbvv::fluid
