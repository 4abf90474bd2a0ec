// Case -> DEM system (see build_system.hpp).
#include "solver/sim/build_system.hpp"

#include <cmath>

#include "solver/io/case_file.hpp"
#include "solver/sim/random_insertion.hpp"

namespace fbvv::sim {

dem::ContactLaws make_contact_laws(const io::Case& c) {
  const auto& cs = c.contact;
  const double wall_mu = cs.wall_friction >= 0 ? cs.wall_friction : cs.friction;
  const double e_t = cs.tangential_restitution > 0 ? cs.tangential_restitution : cs.restitution;
  if (cs.model == io::ContactModel::linear_spring_dashpot) {
    contact::LinearSpringDashpotParams p;
    p.normal_stiffness = cs.normal_stiffness;
    p.tangential_stiffness = cs.tangential_stiffness;
    p.restitution = cs.restitution;
    p.tangential_restitution = e_t;
    p.friction = cs.friction;
    p.damping_uses_particle_mass = cs.damping_mass == io::DampingMass::particle;
    contact::LinearSpringDashpotParams pw = p;
    pw.friction = wall_mu;
    return dem::LawPair<contact::LinearSpringDashpot>{contact::LinearSpringDashpot(p),
                                                      contact::LinearSpringDashpot(pw)};
  }
  const auto& m = c.material;
  contact::HertzMindlinParams p;
  p.effective_youngs_modulus = contact::effective_youngs_modulus(
      m.youngs_modulus, m.poisson_ratio, m.youngs_modulus, m.poisson_ratio);
  p.effective_shear_modulus = contact::effective_shear_modulus(m.youngs_modulus, m.poisson_ratio,
                                                               m.youngs_modulus, m.poisson_ratio);
  p.restitution = cs.restitution;
  p.friction = cs.friction;
  contact::HertzMindlinParams pw = p;  // rigid wall: only the particle deforms
  pw.effective_youngs_modulus =
      contact::effective_youngs_modulus(m.youngs_modulus, m.poisson_ratio, INFINITY, 0);
  pw.effective_shear_modulus =
      contact::effective_shear_modulus(m.youngs_modulus, m.poisson_ratio, INFINITY, 0);
  pw.friction = wall_mu;
  return dem::LawPair<contact::HertzMindlin>{contact::HertzMindlin(p), contact::HertzMindlin(pw)};
}

dem::DemSystem build_dem_system(const io::Case& c) {
  dem::DemSettings s;
  s.dimension = c.simulation.dimension;
  s.time_step = c.simulation.time_step;
  s.gravity = c.simulation.gravity;
  s.box.min = c.domain.min;
  s.box.max = c.domain.max;
  s.box.periodic = c.domain.periodic;
  s.torque_arm_to_contact_point = c.contact.torque_arm == io::TorqueArm::contact_point;
  s.damping_uses_particle_mass = c.contact.damping_mass == io::DampingMass::particle;
  s.threads = c.simulation.threads;

  dem::ParticleStore store;
  for (const auto& ps : c.particles.list)
    store.add(ps.position, ps.velocity, ps.angular_velocity, ps.radius, c.material.density,
              ps.fixed);
  if (c.particles.random)
    insert_random_particles(*c.particles.random, c.simulation.dimension, c.material.density,
                            c.simulation.seed, s.box, store);

  std::vector<dem::Wall> walls;
  for (const auto& w : c.walls) walls.push_back({w.name, w.point, w.normal.normalized(), w.velocity});
  return dem::DemSystem(std::move(store), std::move(walls), make_contact_laws(c), s);
}

}  // namespace fbvv::sim
