// Cholesky factorisation L L^T of the symmetric positive definite matrix of a
// five-point system (five_point_system.hpp) as a band matrix: the rows are ordered
// along the lattice's longer axis, so every coupling lies within b = min(m0, m1) of
// the diagonal and the fill stays inside the band. On the narrow gas grids of the
// coupled beds (21 cells across) this costs n b^2 / 2 multiply-adds with contiguous
// loops and no symbolic analysis, far below a general sparse LDL^T; its work grows
// as b^2, so it is chosen only for narrow lattices (PressureLinearSolver).
#pragma once
#include <vector>

#include <Eigen/Core>

namespace fbvv::fluid {

class FivePointSystem;

class BandedCholesky {
 public:
  /// Half-bandwidth of the system in the band ordering.
  static int bandwidth(const FivePointSystem& s);

  /// Factorises the lower triangle of s.matrix() (taken as symmetric); false if the
  /// matrix is not positive definite (a pivot <= 0 or not finite).
  bool factorize(const FivePointSystem& s);
  /// x = A^-1 b with the last factorisation (x and b in the system's row order).
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;

 private:
  int n_ = 0, b_ = 0, m0_ = -1, m1_ = -1;
  std::vector<int> row_of_;  ///< band position -> system row
  std::vector<double> l_;    ///< row q: L(q, q-b .. q) at q (b+1) + (c - q + b)
  std::vector<double> inv_diag_;
  mutable std::vector<double> work_;
};

}  // namespace fbvv::fluid
