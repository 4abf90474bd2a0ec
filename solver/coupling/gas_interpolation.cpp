// Gas fields at cell centres and particles (gas_interpolation.hpp).
#include "solver/coupling/gas_interpolation.hpp"

namespace fbvv::coupling {

void cell_pressure_gradient(const fluid::StaggeredGrid& g, const fluid::GeometryMask& mask,
                            const Eigen::VectorXd& p, Eigen::VectorXd& dpdx,
                            Eigen::VectorXd& dpdy) {
  dpdx.setZero(g.cell_count());
  dpdy.setZero(g.cell_count());
  auto open = [&](int c) { return mask.cell_fraction[c] > 0; };
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i) {
      const int c = g.cell(i, j);
      if (!open(c)) continue;
      double sum = 0;
      int n = 0;
      if (i > 0 && open(g.cell(i - 1, j)) && mask.x_aperture[g.x_face(i, j)] > 0) {
        sum += (p[c] - p[g.cell(i - 1, j)]) / g.dx();
        ++n;
      }
      if (i + 1 < g.nx() && open(g.cell(i + 1, j)) && mask.x_aperture[g.x_face(i + 1, j)] > 0) {
        sum += (p[g.cell(i + 1, j)] - p[c]) / g.dx();
        ++n;
      }
      if (n > 0) dpdx[c] = sum / n;
      sum = 0;
      n = 0;
      if (j > 0 && open(g.cell(i, j - 1)) && mask.y_aperture[g.y_face(i, j)] > 0) {
        sum += (p[c] - p[g.cell(i, j - 1)]) / g.dy();
        ++n;
      }
      if (j + 1 < g.ny() && open(g.cell(i, j + 1)) && mask.y_aperture[g.y_face(i, j + 1)] > 0) {
        sum += (p[g.cell(i, j + 1)] - p[c]) / g.dy();
        ++n;
      }
      if (n > 0) dpdy[c] = sum / n;
    }
}

void sample_gas(const fluid::GasSolver& gas, const fluid::GeometryMask& mask, GasAtCells& out) {
  out.velocity[0] = gas.cell_velocity(0);
  out.velocity[1] = gas.cell_velocity(1);
  cell_pressure_gradient(gas.grid(), mask, gas.pressure(), out.pressure_gradient[0],
                         out.pressure_gradient[1]);
}

}  // namespace fbvv::coupling
