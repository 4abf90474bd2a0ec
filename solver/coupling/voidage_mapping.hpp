// Gas-phase voidage from the particles (physics notes §2; S2 Table 2 Eq. 3):
//
//   eps_c = 1 - sum_i w_ic V_p,i / (depth theta_c V_c)
//
// V_c the nominal cell volume of the planar gas grid (per metre of depth), theta_c its
// open fraction (cut cells), w_ic the particle-cell weights (particle_cell_map.hpp)
// and `depth` the thickness of the particle slab the 2D gas grid stands for:
//  - 3D DEM: the slab's extent in z (periodic or walled); the formula is exact.
//  - 2D DEM (one particle layer, Kuwagi 2000): the area fraction
//    eps_2D = 1 - sum_i w_ic pi R_i^2 / (theta_c A_c) is converted with
//    voidage_2d_to_3d.hpp (hoomans by default; layer of thickness `depth`).
// Each particle counts as 1/depth of itself per metre of the gas grid's depth, so the
// drag reaction of the cell is sum_i w_ic F_i / depth (momentum_exchange.hpp).
// Axisymmetric r–z grid (the vessel axis along DEM y): V_c is the volume per radian
// (r_c dr dz) and `depth` is the sector angle Theta [rad] of the 3D particle domain
// (2 pi for the full cone, io::ConeVessel::sector_angle_deg):
//   eps_c = 1 - sum_i w_ic V_p,i / (Theta theta_c V_c),
// the particle at r = sqrt(x^2 + z^2) (particle_cell_map.hpp); exact likewise.
// The voidage is kept >= min_voidage (overpacked or nearly closed cut cells); the
// number of clamped cells is reported, and volume is conserved exactly when none is.
#pragma once
#include <vector>

#include <Eigen/Core>

#include "solver/coupling/particle_cell_map.hpp"
#include "solver/coupling/voidage_2d_to_3d.hpp"
#include "solver/fluid/geometry_mask.hpp"

namespace fbvv::coupling {

struct VoidageSettings {
  int dimension = 3;  ///< of the DEM: 2 (one layer) or 3 (slab)
  /// Planar: slab or layer thickness [m] > 0; axisymmetric: sector angle [rad] in (0, 2 pi].
  double depth = 0;
  Voidage2DTo3D conversion = Voidage2DTo3D::hoomans;  ///< 2D only
  double min_voidage = 0.1;                           ///< in (0, 1)
};

/// Throws fbvv::InputError naming the bad setting.
void validate(const VoidageSettings& s);

struct VoidageField {
  Eigen::VectorXd voidage;       ///< eps per cell
  Eigen::VectorXd solid_volume;  ///< sum w V_p / depth per cell [m^3 per m depth, or radian]
  Eigen::VectorXd count;         ///< sum w / depth per cell [1 per m depth, or radian]
  int clamped_cells = 0;         ///< cells raised to min_voidage
};

/// Voidage of every cell from the particle radii and the current map.
void map_voidage(const fluid::StaggeredGrid& grid, const fluid::GeometryMask& mask,
                 const ParticleCellMap& map, const std::vector<double>& radius,
                 const VoidageSettings& settings, VoidageField& out);

/// Particle volume [m^3] of a sphere of radius r.
double sphere_volume(double r);

}  // namespace fbvv::coupling
