// Per particle-cell slot (particle_cell_map.hpp) coefficients of the fluid force,
// all of the form  F_i = sum_k w_k (c_k + b_k) (u_c(k) - v_ref,k):
//   drag       c_k [kg/s]: the drag, whose reaction the gas feels (momentum_exchange.hpp)
//   buoyancy   b_k [kg/s]: Kuwagi's effective buoyancy (K30), a particle force that the
//              gas does not feel again (its pressure term already carries it); 0 unless
//              the K30 model is used
//   reference  v_ref,k: the velocity the slip is taken against (the particle's own, or
//              the cell's mean particle velocity in Kuwagi's dense cells)
// Filled by the force laws (kuwagi_particle_force.hpp, gidaspow_particle_force.hpp).
#pragma once
#include <cstddef>
#include <vector>

#include "solver/core/vec.hpp"
#include "solver/coupling/particle_cell_map.hpp"

namespace fbvv::coupling {

/// The coupling's per-particle loops run on threads from this many particles on (below
/// it a parallel region costs more than the work). Each particle writes only its own
/// entries and forces, so results do not depend on it or on the thread count.
inline constexpr std::ptrdiff_t kParallelParticles = 2000;

struct DragEntries {
  std::vector<double> drag;
  std::vector<double> buoyancy;
  std::vector<Vec3> reference_velocity;

  void resize(std::size_t particles) {
    const std::size_t n = particles * max_cells_per_particle;
    drag.assign(n, 0.0);
    buoyancy.assign(n, 0.0);
    reference_velocity.assign(n, Vec3::Zero());
  }
};

}  // namespace fbvv::coupling
