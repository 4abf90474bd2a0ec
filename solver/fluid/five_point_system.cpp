// Fixed-pattern five-point systems and their solvers (see five_point_system.hpp).
#include "solver/fluid/five_point_system.hpp"

#include <algorithm>
#include <cmath>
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

void PressureLinearSolver::factorize(const FivePointSystem& s) {
  banded_ = BandedCholesky::bandwidth(s) <= kBandedPressureLimit;
  if (banded_) {
    if (!band_.factorize(s))
      throw NumericalError("gas pressure correction: band Cholesky factorisation failed");
  } else {
    if (!analysed_) {
      ldlt_.analyzePattern(s.matrix());
      analysed_ = true;
    }
    ldlt_.factorize(s.matrix());
    if (ldlt_.info() != Eigen::Success)
      throw NumericalError("gas pressure correction: LDL^T factorisation failed");
  }
  factored_ = true;
  refactor_ = false;
  ++factorisations_;
}

void PressureLinearSolver::apply_factor(const Eigen::VectorXd& r, Eigen::VectorXd& z) {
  if (banded_)
    band_.solve(r, z);
  else
    z = ldlt_.solve(r);
}

bool PressureLinearSolver::reuse_factor(const FivePointSystem& s, Eigen::VectorXd& x,
                                        double relative_tolerance, double absolute_tolerance,
                                        int& iterations) {
  const Eigen::SparseMatrix<double>& a = s.matrix();
  const Eigen::VectorXd& b = s.rhs();
  const double b_norm = b.norm();
  iterations = 0;
  if (!(b_norm > 0)) {
    x.setZero();
    return true;
  }
  const double limit = std::max(relative_tolerance * b_norm, absolute_tolerance);
  r_.noalias() = b - a * x;
  if (!(r_.norm() > limit)) return true;
  apply_factor(r_, z_);
  p_ = z_;
  double rz = r_.dot(z_);
  while (iterations < kMaxReuseIterations) {
    ++iterations;
    q_.noalias() = a * p_;
    const double pq = p_.dot(q_);
    if (!(pq > 0)) return false;  // the old factor no longer fits (or breakdown)
    const double alpha = rz / pq;
    x += alpha * p_;
    r_ -= alpha * q_;
    if (!(r_.norm() > limit)) return std::isfinite(r_.norm());
    apply_factor(r_, z_);
    const double rz_new = r_.dot(z_);
    p_ = z_ + (rz_new / rz) * p_;
    rz = rz_new;
  }
  return false;
}

int PressureLinearSolver::solve(const FivePointSystem& s, Eigen::VectorXd& x, double tol,
                                int max_iter, double absolute_tolerance) {
  if (kind_ == PressureSolverKind::direct) {
    if (x.size() != s.size()) x = Eigen::VectorXd::Zero(s.size());
    int iterations = 0;
    if (factored_ && !refactor_) {
      const Eigen::VectorXd start = x;
      if (reuse_factor(s, x, std::min(tol, kDirectPressureTolerance), absolute_tolerance,
                       iterations) &&
          x.allFinite()) {
        refactor_ = iterations > kRefactorIterations;
        return iterations;
      }
      x = start;
    }
    factorize(s);
    apply_factor(s.rhs(), x);
    if (!x.allFinite()) throw NumericalError("gas pressure correction: non-finite solution");
    return 0;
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
