// The masses and radius a contact law sees for a pair of particles, or a particle on
// a wall: what its per-pair constants (dashpot coefficients, ...) depend on. The one
// place they are computed, for the force loop, its per-type-pair table and the
// analyses that re-evaluate a contact.
//   m* = 1 / (1/m_i + 1/m_j)  (a fixed particle has 1/m = 0; two fixed: (m_i + m_j)/2)
//   R* = R_i R_j / (R_i + R_j);  on a wall m* = m_i, R* = R_i
#pragma once

namespace fbvv::laws {

struct PairMasses {
  double reduced_mass = 0;    ///< m* [kg] (wall: m_i)
  double particle_mass = 0;   ///< (m_i + m_j) / 2 [kg] (the "particle" damping-mass reading)
  double reduced_radius = 0;  ///< R* [m] (wall: R_i)
};

/// Two particles of radii r [m], masses m [kg] and inverse masses inv_m [1/kg] (0: fixed).
inline PairMasses pair_masses(double r_i, double m_i, double inv_m_i, double r_j, double m_j,
                              double inv_m_j) {
  PairMasses pm;
  const double inv_sum = inv_m_i + inv_m_j;
  pm.reduced_mass = inv_sum > 0 ? 1.0 / inv_sum : 0.5 * (m_i + m_j);
  pm.particle_mass = 0.5 * (m_i + m_j);
  pm.reduced_radius = r_i * r_j / (r_i + r_j);
  return pm;
}

/// A particle of radius r [m] and mass m [kg] on a wall.
inline PairMasses wall_masses(double r, double m) {
  return {m, m, r};
}

}  // namespace fbvv::laws
