// Two-way CFD-DEM coupling: advances a gas solver (solver/fluid) and a DEM system
// (solver/dem) together, one gas step of dt_gas = N dt_DEM per N DEM sub-steps.
//
// One coupled step (from t to t + dt_gas):
//  1. map the particles onto the gas cells (particle_cell_map.hpp) and compute the
//     voidage (voidage_mapping.hpp); GasSolver::set_voidage (d eps/dt enters
//     continuity);
//  2. drag coefficients per particle-cell slot from the current gas velocity
//     (kuwagi_particle_force.hpp or gidaspow_particle_force.hpp); the cell
//     coefficients beta_c and mean particle velocities go to GasSolver::set_drag, so
//     the gas treats the drag implicitly;
//  3. one backward-Euler gas step;
//  4. the fluid force on every particle from the new gas velocity and pressure, with
//     the same coefficients: drag (equal and opposite to what the gas felt,
//     momentum_exchange.hpp) + pressure force (K30 effective buoyancy, or the
//     resolved -V_p grad p of pressure_gradient_force.hpp, or none), written to
//     ParticleStore::external_force and held for
//  5. N DEM sub-steps.
// steady_fixed_bed() iterates steps 1-4 around GasSolver::solve_steady for beds of
// fixed particles (the slip-dependent beta is a fixed point).
#pragma once
#include <string>
#include <vector>

#include "solver/coupling/drag_entries.hpp"
#include "solver/coupling/gas_interpolation.hpp"
#include "solver/coupling/gidaspow_drag.hpp"
#include "solver/coupling/kuwagi_drag.hpp"
#include "solver/coupling/momentum_exchange.hpp"
#include "solver/coupling/particle_cell_map.hpp"
#include "solver/coupling/voidage_mapping.hpp"
#include "solver/dem/dem_system.hpp"
#include "solver/fluid/simple_solver.hpp"

namespace fbvv::coupling {

enum class DragLaw { kuwagi, gidaspow };
enum class ParticlePressureForce { none, k30_effective_buoyancy, resolved_gradient };

DragLaw drag_law_from_string(const std::string& s, const std::string& key);
ParticlePressureForce particle_pressure_force_from_string(const std::string& s,
                                                          const std::string& key);

struct CouplerSettings {
  int dem_substeps = 100;  ///< N >= 1 DEM steps per gas step (dt_gas = N dt_DEM)
  DragLaw law = DragLaw::kuwagi;
  KuwagiDragParams kuwagi;
  GidaspowParams gidaspow;
  ParticlePressureForce pressure_force = ParticlePressureForce::k30_effective_buoyancy;
  MappingKernel kernel = MappingKernel::cell_centre;
  VoidageSettings voidage;
  /// l of coarse-grained parcels (docs/decisions.md): the drag laws take the real
  /// diameter 2R/l; 1 = real particles.
  double coarse_graining = 1.0;
};

/// Throws fbvv::InputError naming the bad setting (also the law's parameters; the
/// K30 buoyancy is defined for the Kuwagi law only).
void validate(const CouplerSettings& s);

/// Wall time spent in the parts of the coupled steps so far [s] (steady clock): the
/// particle-to-cell mapping, voidage and drag coefficients (steps 1-2), the gas
/// solve (3), the particle forces (4) and the DEM sub-steps (5).
struct CouplerTimes {
  double mapping = 0;
  double gas = 0;
  double particle_forces = 0;
  double dem = 0;
  long steps = 0;
  double coupling() const { return mapping + particle_forces; }
  double total() const { return mapping + gas + particle_forces + dem; }
};

/// Sums of the last force evaluation, for balances and diagnostics, in grid components
/// summed per slot in each slot's cell frame (momentum_exchange.hpp): x = x (planar) or
/// r (axisymmetric: sum_k F_k . d_k), y = y, z = z (planar, 0 for the drag) or the
/// azimuthal part sum_k F_k . phi_hat (axisymmetric; it has no gas counterpart).
struct ExchangeBalance {
  Vec3 particle_drag = Vec3::Zero();            ///< sum_i F_drag,i, grid components [N]
  Vec3 particle_pressure = Vec3::Zero();        ///< sum_i of the pressure / buoyancy forces [N]
  Vec3 gas_drag_source = Vec3::Zero();          ///< sum_c V_c S_c x depth [N] (x or r, y)
  Vec3 particle_drag_cartesian = Vec3::Zero();  ///< sum_i F_drag,i, DEM x, y, z [N]
  Vec3 total_particle_force() const { return particle_drag + particle_pressure; }
};

class CfdDemCoupler {
 public:
  /// Keeps references to `gas` and `dem`, which must outlive the coupler. Validates the
  /// settings; maps the initial voidage (both time levels) and sets zero forces.
  CfdDemCoupler(fluid::GasSolver& gas, const fluid::GeometryMask& mask, dem::DemSystem& dem,
                CouplerSettings settings);

  /// One gas step and N DEM sub-steps.
  fluid::SimpleReport step();
  /// Steady gas through fixed particles: up to max_outer passes of (coefficients from
  /// the current gas, steady solve) until beta changes by less than tolerance
  /// (relative, max norm); then the particle forces. Returns the last solve's report.
  fluid::SimpleReport steady_fixed_bed(int max_outer = 50, double tolerance = 1e-12);

  double gas_time_step() const { return dt_gas_; }
  double time() const { return dem_->time(); }
  const VoidageField& voidage() const { return voidage_; }
  const GasDragInput& gas_drag() const { return drag_; }
  const GasAtCells& gas_at_cells() const { return cells_; }
  const ExchangeBalance& balance() const { return balance_; }
  const CouplerTimes& times() const { return times_; }
  const ParticleCellMap& map() const { return map_; }
  const fluid::GeometryMask& mask() const { return *mask_; }
  /// Fluid force on particle i of the last evaluation [N].
  const Vec3& fluid_force(std::size_t i) const { return dem_->particles().external_force[i]; }

 private:
  void map_particles();
  void compute_coefficients();
  void apply_particle_forces();

  fluid::GasSolver* gas_;
  const fluid::GeometryMask* mask_;
  dem::DemSystem* dem_;
  CouplerSettings settings_;
  double dt_gas_;
  ParticleCellMap map_;
  VoidageField voidage_;
  DragEntries entries_;
  GasDragInput drag_;
  GasAtCells cells_;
  ExchangeBalance balance_;
  CouplerTimes times_;
  std::vector<double> fluid_volume_;
  /// Per particle, the last apply_particle_forces(): drag in the grid frame and in
  /// Cartesian components, pressure force in the grid frame [N] (summed into balance_).
  std::vector<Vec3> drag_grid_, drag_cartesian_, pressure_grid_;
};

}  // namespace fbvv::coupling
