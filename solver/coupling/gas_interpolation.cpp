// Gas fields at cell centres and particles (gas_interpolation.hpp).
#include "solver/coupling/gas_interpolation.hpp"

namespace fbvv::coupling {

void cell_pressure_gradient(const fluid::StaggeredGrid& g, const fluid::GeometryMask& mask,
                            const Eigen::VectorXd& p, Eigen::VectorXd& dpdx,
                            Eigen::VectorXd& dpdy) {
  dpdx.setZero(g.cell_count());
  dpdy.setZero(g.cell_count());
  auto open = [&](int c) { return mask.cell_fraction[c] > 0; };
  const bool axis = g.axisymmetric() && g.spec().x_min == 0;
  // One face of cell c: its gradient added to sum and counted, or skipped (an open
  // face on the domain boundary that is not the axis).
  struct Acc {
    double sum = 0;
    int n = 0;
  };
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i) {
      const int c = g.cell(i, j);
      if (!open(c)) continue;
      Acc ax, ay;
      // x (or r) faces: west (i) and east (i + 1).
      if (i > 0) {
        const int nb = g.cell(i - 1, j);
        const bool through = open(nb) && mask.x_aperture[g.x_face(i, j)] > 0;
        ax.sum += through ? (p[c] - p[nb]) / g.dx() : 0.0;
        ++ax.n;
      } else if (axis || !(mask.x_aperture[g.x_face(0, j)] > 0)) {
        ++ax.n;  // the axis, or a boundary face the mask closes: zero gradient
      }
      if (i + 1 < g.nx()) {
        const int nb = g.cell(i + 1, j);
        const bool through = open(nb) && mask.x_aperture[g.x_face(i + 1, j)] > 0;
        ax.sum += through ? (p[nb] - p[c]) / g.dx() : 0.0;
        ++ax.n;
      } else if (!(mask.x_aperture[g.x_face(g.nx(), j)] > 0)) {
        ++ax.n;
      }
      // y faces: south (j) and north (j + 1).
      if (j > 0) {
        const int nb = g.cell(i, j - 1);
        const bool through = open(nb) && mask.y_aperture[g.y_face(i, j)] > 0;
        ay.sum += through ? (p[c] - p[nb]) / g.dy() : 0.0;
        ++ay.n;
      } else if (!(mask.y_aperture[g.y_face(i, 0)] > 0)) {
        ++ay.n;
      }
      if (j + 1 < g.ny()) {
        const int nb = g.cell(i, j + 1);
        const bool through = open(nb) && mask.y_aperture[g.y_face(i, j + 1)] > 0;
        ay.sum += through ? (p[nb] - p[c]) / g.dy() : 0.0;
        ++ay.n;
      } else if (!(mask.y_aperture[g.y_face(i, g.ny())] > 0)) {
        ++ay.n;
      }
      if (ax.n > 0) dpdx[c] = ax.sum / ax.n;
      if (ay.n > 0) dpdy[c] = ay.sum / ay.n;
    }
}

void sample_gas(const fluid::GasSolver& gas, const fluid::GeometryMask& mask, GasAtCells& out) {
  out.velocity[0] = gas.cell_velocity(0);
  out.velocity[1] = gas.cell_velocity(1);
  cell_pressure_gradient(gas.grid(), mask, gas.pressure(), out.pressure_gradient[0],
                         out.pressure_gradient[1]);
}

}  // namespace fbvv::coupling
