// Kinematics of one contact (particle–particle or particle–wall), as the contact
// laws see it. Convention: n points from particle i to its partner j (for a wall,
// from the particle into the wall); overlap > 0 when touching; relative velocities
// are those of i's contact point relative to j's:
//   v_ij = v_i - v_j + (R_i w_i + R_j w_j) x n       (wall: v_j = wall velocity, R_j = 0)
// The law returns the force on i; j receives the opposite force.
#pragma once
#include <algorithm>
#include <cmath>
#include "solver/core/vec.hpp"

namespace fbvv::contact {

struct ContactGeometry {
  Vec3 normal;                  ///< unit vector from i to j
  double overlap = 0;           ///< delta_n [m], > 0 in contact
  Vec3 relative_velocity;       ///< v_ij at t_{n+1} (predicted) [m/s]: used by dashpots
  Vec3 relative_velocity_half;  ///< v_ij at t_{n+1/2} [m/s]: integrates the tangential spring
  double reduced_mass = 0;      ///< m* [kg] (wall: m_i)
  double particle_mass = 0;     ///< m_i [kg] (for the "particle" damping-mass reading)
  double reduced_radius = 0;    ///< R* [m] (wall: R_i)
  bool first_step = false;      ///< the contact began during this step
};

/// Force on particle i from one contact, split for diagnostics.
struct ContactForce {
  Vec3 force = Vec3::Zero();             ///< total force on i [N]
  double normal_force = 0;               ///< signed normal magnitude, > 0 repulsive [N]
  Vec3 tangential_force = Vec3::Zero();  ///< on i, in the tangent plane [N]
  bool sliding = false;                  ///< Coulomb cap active
};

/// Rotates the stored tangential spring into the current tangent plane, keeping its
/// length (the contact frame turns as the particles roll over each other).
inline void rotate_into_tangent_plane(Vec3& spring, const Vec3& n) {
  const double len2 = spring.squaredNorm();
  if (len2 == 0.0) return;
  spring -= spring.dot(n) * n;
  const double new_len2 = spring.squaredNorm();
  if (new_len2 > 0.0) spring *= std::sqrt(len2 / new_len2);
}

/// Advances a tangential spring by one step: rotated into the current tangent plane,
/// then incremented by the mid-step tangential velocity times the time in contact.
/// On the step a contact begins only the time since onset counts, tau =
/// overlap / approach speed (the overlap grew linearly from zero), capped at dt;
/// counting the whole step would make the tangential impulse first-order in dt.
inline void advance_tangential_spring(Vec3& spring, const ContactGeometry& g, double dt) {
  const Vec3& n = g.normal;
  const double vn_half = g.relative_velocity_half.dot(n);
  const Vec3 vt_half = g.relative_velocity_half - vn_half * n;
  double tau = dt;
  if (g.first_step) {
    spring.setZero();
    if (vn_half > 0) tau = std::min(dt, g.overlap / vn_half);
  } else {
    rotate_into_tangent_plane(spring, n);
  }
  spring += vt_half * tau;
}

}  // namespace fbvv::contact
