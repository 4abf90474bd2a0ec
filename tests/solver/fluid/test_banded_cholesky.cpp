// Band Cholesky of five-point systems: the same solution as a general sparse LDL^T on
// lattices ordered either way (m0 <= m1 and m0 > m1), and a refusal of a matrix that is
// not positive definite.
#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>

#include "solver/core/random.hpp"
#include "solver/fluid/banded_cholesky.hpp"
#include "solver/fluid/five_point_system.hpp"

using namespace fbvv::fluid;

namespace {
/// A symmetric, diagonally dominant five-point matrix with random couplings (a pressure
/// correction's shape: -k on the neighbours, sum k plus a margin on the diagonal).
void assemble_random_spd(FivePointSystem& s, std::uint64_t seed, double margin) {
  fbvv::Random rng(seed);
  const int m0 = s.m0(), m1 = s.m1();
  s.clear();
  for (int j = 0; j < m1; ++j)
    for (int i = 0; i < m0; ++i) {
      const int r = i + m0 * j;
      s.rhs()[r] = rng.uniform(-1, 1);
      s.coeff(r, Neighbour::diag) += margin;
      if (i + 1 < m0) {
        const double k = rng.uniform(0.1, 2.0);
        s.coeff(r, Neighbour::plus0) = s.coeff(r + 1, Neighbour::minus0) = -k;
        s.coeff(r, Neighbour::diag) += k;
        s.coeff(r + 1, Neighbour::diag) += k;
      }
      if (j + 1 < m1) {
        const double k = rng.uniform(0.1, 2.0);
        s.coeff(r, Neighbour::plus1) = s.coeff(r + m0, Neighbour::minus1) = -k;
        s.coeff(r, Neighbour::diag) += k;
        s.coeff(r + m0, Neighbour::diag) += k;
      }
    }
}
}  // namespace

TEST(BandedCholesky, MatchesSparseLdltBothOrderings) {
  for (auto [m0, m1] : {std::pair{7, 23}, std::pair{23, 7}, std::pair{1, 5}, std::pair{6, 6}}) {
    FivePointSystem s(m0, m1);
    assemble_random_spd(s, 11 + m0, 1e-3);
    EXPECT_EQ(BandedCholesky::bandwidth(s), std::min(m0, m1));
    BandedCholesky band;
    ASSERT_TRUE(band.factorize(s));
    Eigen::VectorXd x;
    band.solve(s.rhs(), x);
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(s.matrix());
    const Eigen::VectorXd y = ldlt.solve(s.rhs());
    ASSERT_EQ(x.size(), y.size());
    EXPECT_LT((x - y).cwiseAbs().maxCoeff(), 1e-10 * y.cwiseAbs().maxCoeff()) << m0 << "x" << m1;
    EXPECT_LT(s.residual(x).cwiseAbs().maxCoeff(), 1e-11 * s.rhs().cwiseAbs().maxCoeff());
  }
}

TEST(BandedCholesky, RefactorisesNewCoefficients) {
  FivePointSystem s(9, 30);
  BandedCholesky band;
  for (std::uint64_t seed : {1, 2}) {
    assemble_random_spd(s, seed, 0.5);
    ASSERT_TRUE(band.factorize(s));
    Eigen::VectorXd x;
    band.solve(s.rhs(), x);
    EXPECT_LT(s.residual(x).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(BandedCholesky, RefusesAnIndefiniteMatrix) {
  FivePointSystem s(5, 8);
  assemble_random_spd(s, 3, 0.0);
  s.coeff(17, Neighbour::diag) = -1.0;
  BandedCholesky band;
  EXPECT_FALSE(band.factorize(s));
}

TEST(PressureLinearSolver, DirectSolverUsesTheBandOnNarrowLattices) {
  // Both a narrow lattice (band) and a wide one (sparse LDL^T) solve to round-off.
  for (auto [m0, m1] : {std::pair{21, 82}, std::pair{kBandedPressureLimit + 1, 70}}) {
    FivePointSystem s(m0, m1);
    assemble_random_spd(s, 5, 1e-6);
    PressureLinearSolver direct(PressureSolverKind::direct);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(s.size());
    direct.solve(s, x, 1e-12, 100);
    EXPECT_LT(s.residual(x).cwiseAbs().maxCoeff(), 1e-9) << m0 << "x" << m1;
  }
}

TEST(PressureLinearSolver, ReusesItsFactorOnANearbyMatrix) {
  // The coefficients change by ~0.1 %, as late in SIMPLE iterations: the held factor
  // preconditions a few conjugate-gradient iterations instead of a new factorisation,
  // and the solution still meets the tolerance.
  FivePointSystem s(21, 82);
  PressureLinearSolver direct(PressureSolverKind::direct);
  assemble_random_spd(s, 9, 1e-3);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(s.size());
  EXPECT_EQ(direct.solve(s, x, 1e-6, 100), 0);  // the first solve factorises
  EXPECT_EQ(direct.factorisations(), 1);
  fbvv::Random rng(4);
  for (int r = 0; r < s.size(); ++r) {
    s.coeff(r, Neighbour::diag) *= 1 + 1e-3 * rng.uniform();
    s.rhs()[r] = rng.uniform(-1, 1);
  }
  x.setZero();
  const int iterations = direct.solve(s, x, 1e-6, 100);
  EXPECT_GT(iterations, 0);
  EXPECT_LE(iterations, kMaxReuseIterations);
  EXPECT_EQ(direct.factorisations(), 1);
  EXPECT_LE(s.residual(x).norm(), 1e-6 * s.rhs().norm());
}

TEST(PressureLinearSolver, RefactorisesAMatrixFarFromItsFactor) {
  // A new matrix the old factor does not fit: still solved to the tolerance, by a fresh
  // factorisation, which later nearby solves then reuse.
  FivePointSystem s(21, 82);
  PressureLinearSolver direct(PressureSolverKind::direct);
  assemble_random_spd(s, 1, 1e-3);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(s.size());
  direct.solve(s, x, 1e-6, 100);
  assemble_random_spd(s, 2, 10.0);  // other couplings, a far larger diagonal
  for (int k = 0; k < 3; ++k) {
    x.setZero();
    direct.solve(s, x, 1e-6, 100);
    EXPECT_LE(s.residual(x).norm(), 1e-6 * s.rhs().norm());
  }
  EXPECT_LE(direct.factorisations(), 2);
  EXPECT_GE(direct.factorisations(), 1);
}

TEST(PressureLinearSolver, AbsoluteToleranceStopsEarly) {
  FivePointSystem s(21, 82);
  PressureLinearSolver direct(PressureSolverKind::direct);
  assemble_random_spd(s, 3, 1e-3);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(s.size());
  direct.solve(s, x, 1e-6, 100);
  // A right-hand side already below the absolute tolerance needs no iteration.
  s.rhs() *= 1e-12;
  x.setZero();
  EXPECT_EQ(direct.solve(s, x, 1e-6, 100, 2 * s.rhs().norm()), 0);
  EXPECT_EQ(x.norm(), 0.0);
  EXPECT_EQ(direct.factorisations(), 1);
}
