// Fluid drag on each particle by Gidaspow with shape factor phi and drag scale factor
// xi (S2 Table 2 Eq. 4–8; gidaspow_drag.hpp), per particle-cell slot k (particle i,
// cell c):
//
//   xi f_d,i = c (u_c - v_i),   c = xi V_p,i beta(eps_c, |u_c - v_i|) / (1 - eps_c)
//
// and the gas feels S_P = -(1/V_c) sum_i xi f_d,i (momentum_exchange.hpp). S2's
// particles also feel the pressure gradient (pressure_gradient_force.hpp), which the
// coupler adds. Slips use the gas velocity of the previous gas step, seen from each
// slot's cell frame (u_c = u_r d_k + u_y e_y on an axisymmetric grid; the particle's
// azimuthal velocity is part of the slip, the gas having no swirl).
#pragma once
#include <vector>

#include "solver/coupling/drag_entries.hpp"
#include "solver/coupling/gas_interpolation.hpp"
#include "solver/coupling/gidaspow_drag.hpp"
#include "solver/coupling/voidage_mapping.hpp"

namespace fbvv::coupling {

void gidaspow_particle_coefficients(const ParticleCellMap& map, const VoidageField& voidage,
                                    const std::vector<double>& fluid_volume, const GasAtCells& gas,
                                    const std::vector<Vec3>& velocity,
                                    const std::vector<double>& radius, const GidaspowParams& params,
                                    DragEntries& out, double coarse_graining = 1.0);

}  // namespace fbvv::coupling
