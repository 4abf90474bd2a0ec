// Band Cholesky factorisation of five-point systems (see banded_cholesky.hpp).
#include "solver/fluid/banded_cholesky.hpp"

#include <algorithm>
#include <cmath>

#include "solver/fluid/five_point_system.hpp"

namespace fbvv::fluid {

int BandedCholesky::bandwidth(const FivePointSystem& s) {
  return s.m0() <= s.m1() ? s.m0() : s.m1();
}

bool BandedCholesky::factorize(const FivePointSystem& s) {
  const int m0 = s.m0(), m1 = s.m1();
  const bool natural = m0 <= m1;
  if (m0 != m0_ || m1 != m1_) {
    m0_ = m0, m1_ = m1;
    n_ = m0 * m1;
    b_ = bandwidth(s);
    row_of_.resize(n_);
    // Natural order: q = i + m0 j; transposed: q = j + m1 i.
    for (int j = 0; j < m1; ++j)
      for (int i = 0; i < m0; ++i) row_of_[natural ? i + m0 * j : j + m1 * i] = i + m0 * j;
    l_.assign(static_cast<std::size_t>(n_) * (b_ + 1), 0.0);
    inv_diag_.assign(n_, 0.0);
    work_.assign(n_, 0.0);
  }
  const int b = b_, w = b_ + 1;
  // The lower neighbours of a band row: one position back along the band (the short
  // axis) and one band width back (the long axis).
  const Neighbour near = natural ? Neighbour::minus0 : Neighbour::minus1;
  const Neighbour far = natural ? Neighbour::minus1 : Neighbour::minus0;
  for (int q = 0; q < n_; ++q) {
    double* lq = &l_[static_cast<std::size_t>(q) * w];
    std::fill(lq, lq + w, 0.0);
    const int r = row_of_[q];
    lq[b] = s.coeff(r, Neighbour::diag);
    if (s.has(r, near)) lq[b - 1] = s.coeff(r, near);
    if (s.has(r, far)) lq[0] = s.coeff(r, far);
  }
  for (int q = 0; q < n_; ++q) {
    double* lq = &l_[static_cast<std::size_t>(q) * w];
    const int c0 = std::max(0, q - b);
    for (int c = c0; c <= q; ++c) {
      const double* lc = &l_[static_cast<std::size_t>(c) * w];
      const double* x = lq + (c0 - q + b);
      const double* y = lc + (c0 - c + b);
      const int len = c - c0;
      // Four partial sums: the same order for every run (deterministic).
      double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
      int k = 0;
      for (; k + 4 <= len; k += 4) {
        s0 += x[k] * y[k];
        s1 += x[k + 1] * y[k + 1];
        s2 += x[k + 2] * y[k + 2];
        s3 += x[k + 3] * y[k + 3];
      }
      for (; k < len; ++k) s0 += x[k] * y[k];
      const double v = lq[c - q + b] - ((s0 + s1) + (s2 + s3));
      if (c < q) {
        lq[c - q + b] = v * inv_diag_[c];
      } else {
        if (!(v > 0) || !std::isfinite(v)) return false;
        lq[b] = std::sqrt(v);
        inv_diag_[q] = 1.0 / lq[b];
      }
    }
  }
  return true;
}

void BandedCholesky::solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& x) const {
  const int b = b_, w = b_ + 1;
  std::vector<double>& y = work_;
  // L y = rhs.
  for (int q = 0; q < n_; ++q) {
    const double* lq = &l_[static_cast<std::size_t>(q) * w];
    const int c0 = std::max(0, q - b);
    double v = rhs[row_of_[q]];
    for (int c = c0; c < q; ++c) v -= lq[c - q + b] * y[c];
    y[q] = v * inv_diag_[q];
  }
  // L^T x = y, column by column from the last (row q of L is column q of L^T).
  x.resize(n_);
  for (int q = n_ - 1; q >= 0; --q) {
    const double xq = y[q] * inv_diag_[q];
    x[row_of_[q]] = xq;
    const double* lq = &l_[static_cast<std::size_t>(q) * w];
    const int c0 = std::max(0, q - b);
    for (int c = c0; c < q; ++c) y[c] -= lq[c - q + b] * xq;
  }
}

}  // namespace fbvv::fluid
