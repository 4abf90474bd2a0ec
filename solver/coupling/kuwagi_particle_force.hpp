// Fluid force on each particle by Kuwagi et al. 2000, Appendix A.1 (Eq. 29–33),
// per particle-cell slot k (particle i, cell c, weight w):
//
//  dense cell (eps_c < 0.8): the Ergun force per unit volume f_c = beta_E (u_c - vbar_c)
//   (vbar_c the cell's mean particle velocity, count-weighted with w) is shared equally
//   among the cell's n_c = sum_i w_ic / depth particles (per metre of grid depth):
//     drag      c = beta_E V_c / n_c,  v_ref = vbar_c   (the gas feels -f_c)
//   and the effective buoyancy of Eq. 30, the pressure gradient estimated as -f_c/eps_c:
//     buoyancy  b = V_p beta_E / eps_c                  (only with k30_effective)
//   so F_p = f V_c/n + V_p f/eps = f V_c/(eps n) whenever n V_p = (1 - eps) V_c.
//  dilute cell (eps_c >= 0.8): Wen–Yu on the particle's own slip (Eq. 31–33):
//     drag      c = c_WY(eps_c, d_i, |u_c - v_i|),  v_ref = v_i,  no buoyancy term.
// V_c is the open (fluid) cell volume per metre of depth (per radian on an axisymmetric
// grid, `depth` then the sector angle). The slips use the gas velocity of the previous
// gas step (the coefficients are then used implicitly). Velocities are seen from each
// slot's cell frame (particle_cell_map.hpp): u_c = u_r d_k + u_y e_y, and vbar_c is the
// cell's mean in its own (radial along d_k, axial, azimuthal) components; planar slips
// drop the depth component, axisymmetric ones keep the azimuthal one (no gas swirl).
#pragma once
#include <vector>

#include "solver/coupling/drag_entries.hpp"
#include "solver/coupling/gas_interpolation.hpp"
#include "solver/coupling/kuwagi_drag.hpp"
#include "solver/coupling/voidage_mapping.hpp"

namespace fbvv::coupling {

/// Fills `out` for every particle. `fluid_volume` per cell [m^3 per m depth];
/// `k30_buoyancy` adds the Eq. 30 effective buoyancy.
void kuwagi_particle_coefficients(const ParticleCellMap& map, const VoidageField& voidage,
                                  const std::vector<double>& fluid_volume, const GasAtCells& gas,
                                  const std::vector<Vec3>& velocity,
                                  const std::vector<double>& radius, double depth,
                                  const KuwagiDragParams& params, bool k30_buoyancy,
                                  DragEntries& out, double coarse_graining = 1.0);

}  // namespace fbvv::coupling
