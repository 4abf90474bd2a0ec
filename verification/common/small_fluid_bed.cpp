// Small fluidized bed set-up (small_fluid_bed.hpp).
#include "verification/common/small_fluid_bed.hpp"

#include <cmath>

#include "common/error.hpp"
#include "solver/core/random.hpp"

namespace fbvv::verification {

void SmallFluidBed::set_inlet(double u) {
  fluid::BoundaryConditions bc = gas->bc;
  bc.uniform_inlet(fluid::Side::south, u);
  gas->solver.set_boundary_values(bc);
}

double SmallFluidBed::pressure_drop() const {
  return probe->measure(gas->mask, gas->solver.pressure());
}

double SmallFluidBed::wall_force_y(int w) const {
  double s = 0;
  const std::size_t n = dem->particles().size();
  for (std::size_t i = 0; i < n; ++i) s += dem->wall_force(w, i).force.y();
  return s;
}

double SmallFluidBed::all_walls_force_y() const {
  double s = 0;
  for (std::size_t w = 0; w < dem->walls().walls.size(); ++w)
    s += wall_force_y(static_cast<int>(w));
  return s;
}

SmallFluidBed make_small_fluid_bed(const SmallFluidBedSpec& spec) {
  using B = SmallFluidBed;
  if (spec.particles < 1) throw InputError("small fluid bed: particles must be >= 1");
  if (spec.nx < 2 || spec.ny < 3) throw InputError("small fluid bed: need nx >= 2, ny >= 3");
  SmallFluidBed bed;
  bed.spec = spec;
  bed.width = spec.nx * B::cell;
  const double height = spec.ny * B::cell;
  GasColumn col{
      {spec.nx, spec.ny, 0.0, bed.width, 0.0, height}, 0.0, B::rho_g, B::mu, false, nullptr, false};
  bed.gas.reset(new GasSetup(make_gas_column(col, 200, 1e-8, true)));  // in place (refs)
  // Loose jittered lattice above the plate (spacing 1.2 d), poured and settled.
  dem::ParticleStore store;
  Random rng(2024);
  const double a = 1.2 * B::d, y0 = 0.6 * B::d;
  const int per_x = static_cast<int>(std::floor((bed.width - 0.2 * B::d) / a));
  const int per_z = static_cast<int>(std::floor((B::depth - 0.2 * B::d) / a));
  for (int k = 0; k < spec.particles; ++k) {
    const int ix = k % per_x, iz = (k / per_x) % per_z, iy = k / (per_x * per_z);
    const Vec3 x(0.6 * B::d + ix * a + rng.uniform(-0.05, 0.05) * B::d, y0 + iy * a,
                 0.6 * B::d + iz * a + rng.uniform(-0.05, 0.05) * B::d);
    store.add(x, Vec3::Zero(), Vec3::Zero(), B::d / 2, B::rho_p, false);
    bed.weight += store.mass.back() * B::g;
  }
  if (y0 + (spec.particles / (per_x * per_z)) * a + B::d > height)
    throw InputError("small fluid bed: the particles do not fit below the lid (raise ny)");
  std::vector<dem::Wall> walls = {{"plate", Vec3(0, 0, 0), Vec3::UnitY(), Vec3::Zero()},
                                  {"lid", Vec3(0, height - 1e-6, 0), -Vec3::UnitY(), Vec3::Zero()}};
  if (!spec.periodic_x) {
    walls.push_back({"left", Vec3(0, 0, 0), Vec3::UnitX(), Vec3::Zero()});
    walls.push_back({"right", Vec3(bed.width, 0, 0), -Vec3::UnitX(), Vec3::Zero()});
  }
  bed.plate_wall = 0;
  dem::PeriodicBox box;
  box.min = Vec3(0, 0, 0);
  box.max = Vec3(bed.width, height, B::depth);
  box.periodic = {spec.periodic_x, false, true};
  bed.dem =
      std::make_unique<dem::DemSystem>(make_dem(std::move(store), walls, 2000, spec.restitution,
                                                spec.friction, 2.5e-6, Vec3(0, -B::g, 0), box));
  coupling::CouplerSettings cs;
  cs.dem_substeps = 40;
  cs.law = coupling::DragLaw::kuwagi;
  cs.kuwagi = {B::mu, B::rho_g, 0.8};
  cs.pressure_force = spec.pressure_force;
  cs.kernel = spec.kernel;
  cs.voidage.dimension = 3;
  cs.voidage.depth = B::depth;
  bed.coupler =
      std::make_unique<coupling::CfdDemCoupler>(bed.gas->solver, bed.gas->mask, *bed.dem, cs);
  const auto& grid = bed.gas->solver.grid();
  bed.probe = std::make_unique<coupling::PressureDropProbe>(grid, grid.y_face_position(0),
                                                            grid.y_face_position(spec.ny));
  const int settle = static_cast<int>(std::lround(spec.settle_time / bed.coupler->gas_time_step()));
  for (int k = 0; k < settle; ++k) bed.coupler->step();
  return bed;
}

}  // namespace fbvv::verification
