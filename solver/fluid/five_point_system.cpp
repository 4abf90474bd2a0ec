// Fixed-pattern five-point systems and their solvers (see five_point_system.hpp).
#include "solver/fluid/five_point_system.hpp"

#include <string>

#include "common/error.hpp"

namespace fbvv::fluid {

FivePointSystem::FivePointSystem(int m0, int m1) : m0_(m0), m1_(m1), a_(m0 * m1, m0 * m1) {
  const int n = size();
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(5 * static_cast<std::size_t>(n));
  for (int j = 0; j < m1; ++j)
    for (int i = 0; i < m0; ++i) {
      const int r = i + m0 * j;
      t.emplace_back(r, r, 1.0);
      if (i > 0) t.emplace_back(r, r - 1, 1.0);
      if (i + 1 < m0) t.emplace_back(r, r + 1, 1.0);
      if (j > 0) t.emplace_back(r, r - m0, 1.0);
      if (j + 1 < m1) t.emplace_back(r, r + m0, 1.0);
    }
  a_.setFromTriplets(t.begin(), t.end());
  a_.makeCompressed();
  values_ = a_.valuePtr();
  pos_.assign(n, {-1, -1, -1, -1, -1});
  auto where = [&](int r, int c) { return static_cast<int>(&a_.coeffRef(r, c) - values_); };
  for (int j = 0; j < m1; ++j)
    for (int i = 0; i < m0; ++i) {
      const int r = i + m0 * j;
      pos_[r][0] = where(r, r);
      if (i > 0) pos_[r][1] = where(r, r - 1);
      if (i + 1 < m0) pos_[r][2] = where(r, r + 1);
      if (j > 0) pos_[r][3] = where(r, r - m0);
      if (j + 1 < m1) pos_[r][4] = where(r, r + m0);
    }
  b_ = Eigen::VectorXd::Zero(n);
  clear();
}

void FivePointSystem::clear() {
  std::fill(values_, values_ + a_.nonZeros(), 0.0);
  b_.setZero();
}

int FivePointSystem::neighbour_row(int r, Neighbour n) const {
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

int MomentumLinearSolver::solve(const FivePointSystem& s, Eigen::VectorXd& x, double tol,
                                int max_iter) {
  solver_.setTolerance(tol);
  solver_.setMaxIterations(max_iter);
  solver_.compute(s.matrix());
  Eigen::VectorXd guess = x;
  x = solver_.solveWithGuess(s.rhs(), guess);
  if (solver_.info() == Eigen::NumericalIssue || !x.allFinite())
    throw NumericalError("gas momentum: BiCGSTAB broke down");
  return static_cast<int>(solver_.iterations());
}

int PressureLinearSolver::solve(const FivePointSystem& s, Eigen::VectorXd& x, double tol,
                                int max_iter) {
  if (kind_ == PressureSolverKind::direct) {
    if (!analysed_) {
      ldlt_.analyzePattern(s.matrix());
      analysed_ = true;
    }
    ldlt_.factorize(s.matrix());
    if (ldlt_.info() != Eigen::Success)
      throw NumericalError("gas pressure correction: LDL^T factorisation failed");
    x = ldlt_.solve(s.rhs());
    if (!x.allFinite()) throw NumericalError("gas pressure correction: non-finite solution");
    return 1;
  }
  cg_.setTolerance(tol);
  cg_.setMaxIterations(max_iter);
  cg_.compute(s.matrix());
  if (cg_.info() != Eigen::Success)
    throw NumericalError("gas pressure correction: incomplete Cholesky failed");
  x = cg_.solve(s.rhs());
  if (!x.allFinite()) throw NumericalError("gas pressure correction: CG diverged");
  return static_cast<int>(cg_.iterations());
}

}  // namespace fbvv::fluid
