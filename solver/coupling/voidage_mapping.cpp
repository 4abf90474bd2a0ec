// Voidage from particle volumes (voidage_mapping.hpp).
#include "solver/coupling/voidage_mapping.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "solver/core/constants.hpp"

namespace fbvv::coupling {

void validate(const VoidageSettings& s) {
  if (s.dimension != 2 && s.dimension != 3)
    throw InputError("coupling voidage: dimension must be 2 or 3");
  if (!(s.depth > 0) || !std::isfinite(s.depth))
    throw InputError("coupling voidage: depth must be finite and > 0 [m]");
  if (!(s.min_voidage > 0 && s.min_voidage < 1))
    throw InputError("coupling voidage: min_voidage must lie in (0, 1)");
}

double sphere_volume(double r) {
  return 4.0 / 3.0 * constants::pi * r * r * r;
}

void map_voidage(const fluid::StaggeredGrid& grid, const fluid::GeometryMask& mask,
                 const ParticleCellMap& map, const std::vector<double>& radius,
                 const VoidageSettings& settings, VoidageField& out) {
  const int nc = grid.cell_count();
  out.voidage.setOnes(nc);
  out.solid_volume.setZero(nc);
  out.count.setZero(nc);
  out.clamped_cells = 0;
  Eigen::VectorXd area_2d = Eigen::VectorXd::Zero(nc);
  const double inv_depth = 1.0 / settings.depth;
  for (std::size_t i = 0; i < map.particle_count(); ++i) {
    const double vp = sphere_volume(radius[i]);
    const double ap = constants::pi * radius[i] * radius[i];
    for (int s = 0; s < max_cells_per_particle; ++s) {
      const int c = map.cell(i, s);
      if (c < 0) continue;
      const double w = map.weight(i, s);
      out.solid_volume[c] += w * vp * inv_depth;
      out.count[c] += w * inv_depth;
      area_2d[c] += w * ap;
    }
  }
  for (int j = 0; j < grid.ny(); ++j)
    for (int i = 0; i < grid.nx(); ++i) {
      const int c = grid.cell(i, j);
      const double open = mask.cell_fraction[c] * grid.cell_volume(i, j);
      if (out.solid_volume[c] == 0) continue;
      double eps;
      if (open <= 0) {
        eps = 0;
      } else if (settings.dimension == 3 || settings.conversion == Voidage2DTo3D::layer) {
        eps = 1.0 - out.solid_volume[c] / open;
      } else {
        // 2D area fraction: on the planar grid the cell volume per metre of depth is
        // the cell area.
        const double eps_2d = std::max(0.0, 1.0 - area_2d[c] / open);
        eps = hoomans_voidage(eps_2d);
      }
      if (eps < settings.min_voidage) {
        eps = settings.min_voidage;
        ++out.clamped_cells;
      }
      out.voidage[c] = eps;
    }
}

}  // namespace fbvv::coupling
