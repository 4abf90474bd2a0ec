// Grid convergence index of a quantity computed on three grids (Roache 1994; the
// procedure of Celik, Ghia, Roache, Freitas, Coleman, Raad 2008, J. Fluids Eng. 130,
// 078001, Eqs. 1-4): representative cell sizes h_1 < h_2 < h_3 (fine to coarse),
// solutions f_1, f_2, f_3, ratios r_21 = h_2/h_1, r_32 = h_3/h_2,
// eps_32 = f_3 - f_2, eps_21 = f_2 - f_1, s = sign(eps_32/eps_21), and the apparent order
//   p = |ln|eps_32/eps_21| + q(p)| / ln r_21,  q(p) = ln((r_21^p - s) / (r_32^p - s)),
// solved by fixed-point iteration (q = 0 for a constant ratio); then
//   f_ext = (r_21^p f_1 - f_2) / (r_21^p - 1),   e_a = |(f_1 - f_2)/f_1|,
//   e_ext = |(f_ext - f_1)/f_ext|,              GCI_fine = 1.25 e_a / (r_21^p - 1).
// s < 0 is oscillatory convergence (reported; p is still computed as the procedure
// does); eps_21 = 0 or eps_32 = 0 leaves p undefined (NaN, "converged" to the digits).
#pragma once

namespace fbvv::analysis {

struct GridConvergence {
  double order = 0;               ///< apparent order p [1] (NaN if undefined)
  double extrapolated = 0;        ///< f_ext, Richardson extrapolation
  double approximate_error = 0;   ///< e_a^21 [1]
  double extrapolated_error = 0;  ///< e_ext^21 [1]
  double gci_fine = 0;            ///< GCI_fine^21 [1]
  bool oscillatory = false;       ///< s < 0
  double ratio_21 = 0, ratio_32 = 0;
  int iterations = 0;  ///< of the fixed-point iteration for p
};

/// h: representative cell sizes (e.g. (cell area)^(1/2) in 2D), fine to coarse, strictly
/// increasing; f: the solutions on them. InputError on non-finite input, ratios <= 1, or
/// an iteration for p that does not settle.
GridConvergence grid_convergence(double h1, double h2, double h3, double f1, double f2, double f3);

}  // namespace fbvv::analysis
