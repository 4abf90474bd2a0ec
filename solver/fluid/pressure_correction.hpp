// SIMPLE pressure correction (Patankar 1980 §6.7): with u_f = u*_f + d_f (p'_lo - p'_hi)
// on every solved face, continuity of cell P,
//
//   rho V_P (eps^{n+1} - eps^n)/dt + sum_f F_f = 0,   F_f = rho eps_f A_f u_f,
//
// becomes the symmetric system sum_f k_f (p'_P - p'_nb) = -imbalance*_P with
// k_f = rho eps_f A_f d_f (p' = 0 beyond a pressure outlet). Without any pressure
// outlet the pressure level is free: one cell is pinned (p' = 0) and, the boundary
// mass fluxes balancing, its equation holds as well.
#pragma once
#include <Eigen/Core>

#include "solver/fluid/five_point_system.hpp"
#include "solver/fluid/gas_state.hpp"

namespace fbvv::fluid {

/// Mass imbalance of every cell at the current fluxes [kg/s] (0 in solid cells).
Eigen::VectorXd mass_imbalance(const GasState& s);

/// Reference mass flow for normalising imbalances: the boundary throughput
/// (half the sum of |F| over boundary faces), or the largest face flux if larger.
double reference_mass_flow(const GasState& s);

/// Assembles the correction system; returns max |imbalance| / reference flow.
double assemble_pressure_correction(const GasState& s, FivePointSystem& sys);

/// p += alpha_p p' in fluid cells; u_f += d_f (p'_lo - p'_hi) on solved faces; fluxes.
void apply_pressure_correction(GasState& s, const Eigen::VectorXd& p_correction,
                               double pressure_relaxation);

}  // namespace fbvv::fluid
