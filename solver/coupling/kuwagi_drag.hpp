// Fluid–particle force of Kuwagi et al. 2000, Appendix A.1 (Eq. 29–33):
//
//  dense cell (eps < 0.8): the Ergun force per unit volume f = beta_E (u - v_mean)
//  (ergun.hpp) is shared among the n particles of the cell with the effective
//  buoyancy of the pressure gradient, estimated as -f/eps (Eq. 30):
//      F_p = f V_cell / n - V_p dp/dx  ~  f V_cell / (eps n)
//  (an identity when n V_p = (1 - eps) V_cell, i.e. when eps comes from the same
//  particles); the gas feels -f.
//  dilute cell (eps >= 0.8): Wen–Yu on each particle l (wen_yu.hpp), F_l = c_l (u - v_l),
//  no separate buoyancy; the gas feels -sum F_l / V_cell.
//
// Everything is returned as the coefficient of the slip velocity, so a caller can
// use it implicitly (the gas solver's drag input beta, simple_solver.hpp).
#pragma once
#include "solver/coupling/ergun.hpp"
#include "solver/coupling/wen_yu.hpp"

namespace fbvv::coupling {

struct KuwagiDragParams {
  double viscosity = 0;         ///< mu [Pa s] > 0
  double density = 0;           ///< rho_g [kg/m^3] > 0
  double switch_voidage = 0.8;  ///< Ergun below, Wen–Yu at and above; in (0, 1]
};

/// Throws fbvv::InputError naming the bad parameter.
void validate(const KuwagiDragParams& p);

inline bool kuwagi_is_dense(double eps, const KuwagiDragParams& p) {
  return eps < p.switch_voidage;
}

/// Dense cell: coefficient of F_p = c (u - v_mean) on each of the n particles of a
/// cell of volume V_cell (Eq. 29–30): c = beta_E V_cell / (eps n).
inline double kuwagi_dense_particle_coefficient(double eps, double d, double slip_mean,
                                                int n_particles, double cell_volume,
                                                const KuwagiDragParams& p) {
  return ergun_beta(eps, d, slip_mean, p.viscosity, p.density) * cell_volume / (eps * n_particles);
}

/// Dilute cell: coefficient of F_l = c (u - v_l) (Eq. 31–33).
inline double kuwagi_dilute_particle_coefficient(double eps, double d, double slip,
                                                 const KuwagiDragParams& p) {
  return wen_yu_particle_coefficient(eps, d, slip, p.viscosity, p.density);
}

/// Dense cell: beta of the force per unit volume on the gas, -beta (u - v_mean).
inline double kuwagi_dense_gas_beta(double eps, double d, double slip_mean,
                                    const KuwagiDragParams& p) {
  return ergun_beta(eps, d, slip_mean, p.viscosity, p.density);
}

}  // namespace fbvv::coupling
