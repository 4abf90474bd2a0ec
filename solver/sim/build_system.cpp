// Case -> DEM system (see build_system.hpp).
#include "solver/sim/build_system.hpp"

#include <utility>

#include "solver/io/case_file.hpp"
#include "solver/sim/random_insertion.hpp"

namespace fbvv::sim {

dem::DemSystem build_dem_system(const io::Case& c) {
  dem::DemSettings s;
  s.dimension = c.simulation.dimension;
  s.time_step = c.simulation.time_step;
  s.gravity = c.simulation.gravity;
  s.box.min = c.domain.min;
  s.box.max = c.domain.max;
  s.box.periodic = c.domain.periodic;
  s.outlets.outlet = c.domain.outlets;
  s.torque_arm_to_contact_point = c.contact.torque_arm == io::TorqueArm::contact_point;
  s.damping_uses_particle_mass = c.contact.damping_mass == io::DampingMass::particle;
  s.threads = c.simulation.threads;
  s.adaptive_threads = c.simulation.adapt_threads;

  dem::ParticleStore store;
  for (const auto& ps : c.particles.list)
    store.add(ps.position, ps.velocity, ps.angular_velocity, ps.radius, c.material.density,
              ps.fixed);
  if (c.particles.random)
    insert_random_particles(*c.particles.random, c.simulation.dimension, c.material.density,
                            c.simulation.seed, s.box, store, c.walls);

  std::vector<dem::Wall> walls;
  for (const auto& w : c.walls)
    walls.push_back({w.name, w.point, w.normal.normalized(), w.velocity, w.frustum});
  return dem::DemSystem(std::move(store), std::move(walls), laws::make_contact_laws(c), s);
}

}  // namespace fbvv::sim
