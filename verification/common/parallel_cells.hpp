// The one-dimensional reference of a packed row of gas cells (packed-bed's wedge,
// packed-cone): cells of open area A_i side by side, each with its own Ergun-type law
// a_i U + b_i U^2 = G (U the superficial velocity through the cell), carry the row's
// flux q = sum_i A_i U_i at one pressure gradient G [Pa/m]. Found by bisection on G
// (the flux grows monotonically with G), to round-off.
#pragma once
#include <cmath>
#include <vector>

namespace fbvv::verification {

struct ErgunCell {
  double area = 0;  ///< open area [m^2, per m or per radian]; <= 0: closed
  double a = 0;     ///< viscous coefficient [Pa s/m^2]
  double b = 0;     ///< inertial coefficient [Pa s^2/m^3]
};

inline double parallel_cells_gradient(const std::vector<ErgunCell>& cells, double q) {
  auto flux = [&](double G) {
    double s = 0;
    for (const ErgunCell& c : cells)
      if (c.area > 0) s += c.area * 2 * G / (c.a + std::sqrt(c.a * c.a + 4 * c.b * G));
    return s;
  };
  double lo = 0, hi = 1;
  while (flux(hi) < q) hi *= 2;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (flux(mid) < q ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace fbvv::verification
