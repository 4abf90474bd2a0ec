// Pressure-gradient force on a particle (Anderson & Jackson 1967; the "-V_p grad p"
// of S2 Table 3 and of Kuwagi 2000 Eq. 30 before its approximation):
//
//   F_pg,i = -V_p,i sum_c w_ic (grad p)_c
//
// with the cell-centre gradient of gas_interpolation.hpp. Summed over the particles
// of a 3D slab this is sum_c (1 - eps_c) V_c (-grad p)_c per metre of depth; with the
// gas's own -eps_f grad p on the faces, the two telescope to the pressure difference
// across a bed that lies away from the domain boundaries: a fixed bed then carries
// sum_i F_i = Delta P A exactly (the packed-bed verification case checks it to 1e-6).
// In a bed with gas gravity the hydrostatic part of grad p is the buoyancy rho_g V_p g.
// On an axisymmetric grid (grad p)_c is (dp/dr r_hat + dp/dy e_y) at the particle, the
// radial part falling to 0 on the axis (particle_cell_map.hpp); summed over a fixed bed
// in a cone, the forces carry Delta P A_in minus the gas pressure force on the inclined
// wall (packed-cone).
#pragma once
#include "solver/core/vec.hpp"
#include "solver/coupling/gas_interpolation.hpp"

namespace fbvv::coupling {

inline Vec3 pressure_gradient_force(const ParticleCellMap& map, std::size_t i,
                                    double particle_volume, const GasAtCells& gas) {
  return -particle_volume *
         interpolate_to_particle(map, i, gas.pressure_gradient[0], gas.pressure_gradient[1]);
}

}  // namespace fbvv::coupling
