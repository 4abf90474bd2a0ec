// Two-way CFD-DEM coupler (cfd_dem_coupler.hpp).
#include "solver/coupling/cfd_dem_coupler.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "common/error.hpp"
#include "solver/core/constants.hpp"
#include "solver/coupling/gidaspow_particle_force.hpp"
#include "solver/coupling/kuwagi_particle_force.hpp"
#include "solver/coupling/pressure_gradient_force.hpp"

namespace fbvv::coupling {

DragLaw drag_law_from_string(const std::string& s, const std::string& key) {
  if (s == "kuwagi") return DragLaw::kuwagi;
  if (s == "gidaspow") return DragLaw::gidaspow;
  throw InputError(key + ": unknown drag law '" + s + "' (allowed: kuwagi, gidaspow)");
}

ParticlePressureForce particle_pressure_force_from_string(const std::string& s,
                                                          const std::string& key) {
  if (s == "none") return ParticlePressureForce::none;
  if (s == "k30_effective_buoyancy") return ParticlePressureForce::k30_effective_buoyancy;
  if (s == "resolved_gradient") return ParticlePressureForce::resolved_gradient;
  throw InputError(key + ": unknown particle pressure force '" + s +
                   "' (allowed: none, k30_effective_buoyancy, resolved_gradient)");
}

void validate(const CouplerSettings& s) {
  if (s.dem_substeps < 1) throw InputError("coupling: dem_substeps must be >= 1");
  if (!(std::isfinite(s.coarse_graining) && s.coarse_graining >= 1))
    throw InputError("coupling: coarse_graining must be a factor >= 1");
  validate(s.voidage);
  if (s.law == DragLaw::kuwagi) {
    validate(s.kuwagi);
  } else {
    validate(s.gidaspow);
    if (s.pressure_force == ParticlePressureForce::k30_effective_buoyancy)
      throw InputError(
          "coupling: pressure_force k30_effective_buoyancy belongs to the Kuwagi law (use "
          "resolved_gradient or none with gidaspow)");
  }
}

CfdDemCoupler::CfdDemCoupler(fluid::GasSolver& gas, const fluid::GeometryMask& mask,
                             dem::DemSystem& dem, CouplerSettings settings)
    : gas_(&gas),
      mask_(&mask),
      dem_(&dem),
      settings_(std::move(settings)),
      dt_gas_(settings_.dem_substeps * dem.settings().time_step),
      map_(gas.grid(), settings_.kernel) {
  validate(settings_);
  if (dem.settings().dimension != settings_.voidage.dimension)
    throw InputError("coupling: voidage dimension (" + std::to_string(settings_.voidage.dimension) +
                     ") differs from the DEM dimension (" +
                     std::to_string(dem.settings().dimension) + ")");
  if (gas.grid().axisymmetric()) {
    if (settings_.voidage.dimension != 3)
      throw InputError("coupling: an axisymmetric gas grid needs a 3D DEM (dimension 3)");
    if (!(settings_.voidage.depth <= 2 * constants::pi * (1 + 1e-12)))
      throw InputError(
          "coupling: on an axisymmetric grid the voidage depth is the sector angle of the "
          "particle domain, in (0, 2 pi] rad");
  }
  fluid_volume_ = gas.state().metrics.fluid_volume;
  map_particles();
  gas_->set_initial_voidage(voidage_.voidage);
  sample_gas(*gas_, *mask_, cells_);
  auto& p = dem_->particles();
  std::fill(p.external_force.begin(), p.external_force.end(), Vec3::Zero());
  dem_->invalidate();
}

void CfdDemCoupler::map_particles() {
  map_.update(dem_->particles().position);
  map_voidage(gas_->grid(), *mask_, map_, dem_->particles().radius, settings_.voidage, voidage_);
}

void CfdDemCoupler::compute_coefficients() {
  const auto& p = dem_->particles();
  const bool k30 = settings_.pressure_force == ParticlePressureForce::k30_effective_buoyancy;
  if (settings_.law == DragLaw::kuwagi)
    kuwagi_particle_coefficients(map_, voidage_, fluid_volume_, cells_, p.velocity, p.radius,
                                 settings_.voidage.depth, settings_.kuwagi, k30, entries_,
                                 settings_.coarse_graining);
  else
    gidaspow_particle_coefficients(map_, voidage_, fluid_volume_, cells_, p.velocity, p.radius,
                                   settings_.gidaspow, entries_, settings_.coarse_graining);
  assemble_gas_drag(map_, entries_, fluid_volume_, settings_.voidage.depth, drag_);
  gas_->set_drag(drag_.beta, drag_.particle_velocity[0], drag_.particle_velocity[1]);
}

void CfdDemCoupler::apply_particle_forces() {
  sample_gas(*gas_, *mask_, cells_);
  auto& p = dem_->particles();
  balance_ = ExchangeBalance{};
  const bool resolved = settings_.pressure_force == ParticlePressureForce::resolved_gradient;
  const std::size_t n = p.size();
  drag_grid_.resize(n);
  drag_cartesian_.resize(n);
  pressure_grid_.resize(n);
  // Per particle on threads (each writes its own force), then the balance sums in
  // particle order: the same numbers for any thread count.
  const auto np = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (np > kParallelParticles)
  for (std::ptrdiff_t ii = 0; ii < np; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    const SlotSums drag =
        particle_slot_force(map_, i, entries_.drag, entries_.reference_velocity, cells_);
    SlotSums pressure =
        particle_slot_force(map_, i, entries_.buoyancy, entries_.reference_velocity, cells_);
    if (resolved) {
      const double vp = sphere_volume(p.radius[i]);
      const Vec3 f = pressure_gradient_force(map_, i, vp, cells_);
      pressure.force += f;
      if (!map_.axisymmetric()) {
        pressure.grid += f;  // planar: the grid components are the Cartesian ones
      } else {
        for (int s = 0; s < max_cells_per_particle; ++s) {  // per slot, in its cell's frame
          const int c = map_.cell(i, s);
          if (c < 0) continue;
          pressure.grid -= vp * map_.weight(i, s) *
                           Vec3(cells_.pressure_gradient[0][c], cells_.pressure_gradient[1][c], 0);
        }
      }
    }
    if (settings_.voidage.dimension == 2) {
      pressure.force.z() = 0;
      pressure.grid.z() = 0;
    }
    p.external_force[i] = drag.force + pressure.force;
    drag_grid_[i] = drag.grid;
    drag_cartesian_[i] = drag.force;
    pressure_grid_[i] = pressure.grid;
  }
  for (std::size_t i = 0; i < n; ++i) {
    balance_.particle_drag += drag_grid_[i];
    balance_.particle_pressure += pressure_grid_[i];
    balance_.particle_drag_cartesian += drag_cartesian_[i];
  }
  balance_.gas_drag_source =
      total_gas_drag_source(drag_, fluid_volume_, cells_) * settings_.voidage.depth;
}

fluid::SimpleReport CfdDemCoupler::step() {
  using clock = std::chrono::steady_clock;
  const auto seconds = [](clock::time_point a, clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };
  const auto t0 = clock::now();
  map_particles();
  gas_->set_voidage(voidage_.voidage);
  compute_coefficients();
  const auto t1 = clock::now();
  const fluid::SimpleReport rep = gas_->advance(dt_gas_);
  const auto t2 = clock::now();
  apply_particle_forces();
  const auto t3 = clock::now();
  dem_->advance(static_cast<std::size_t>(settings_.dem_substeps));
  const auto t4 = clock::now();
  times_.mapping += seconds(t0, t1);
  times_.gas += seconds(t1, t2);
  times_.particle_forces += seconds(t2, t3);
  times_.dem += seconds(t3, t4);
  ++times_.steps;
  return rep;
}

fluid::SimpleReport CfdDemCoupler::steady_fixed_bed(int max_outer, double tolerance) {
  map_particles();
  gas_->set_initial_voidage(voidage_.voidage);
  fluid::SimpleReport rep;
  Eigen::VectorXd beta_old;
  for (int k = 0; k < max_outer; ++k) {
    compute_coefficients();
    rep = gas_->solve_steady();
    sample_gas(*gas_, *mask_, cells_);
    if (k > 0) {
      const double scale = std::max(drag_.beta.cwiseAbs().maxCoeff(), 1e-300);
      if ((drag_.beta - beta_old).cwiseAbs().maxCoeff() <= tolerance * scale) break;
    }
    beta_old = drag_.beta;
  }
  apply_particle_forces();
  return rep;
}

}  // namespace fbvv::coupling
