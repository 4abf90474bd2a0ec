// Finite-volume momentum equations of one velocity component on its staggered
// control volumes (Patankar 1980 §6.3–6.4, §5.2 with the upwind scheme; physics notes
// §2). For node P with control volume V (the halves of the two cells it separates)
// and faces f (outward mass flux F_f, conductance D_f):
//
//   a_P u_P = sum_nb a_nb u_nb + b,   a_nb = D_f + max(-F_f, 0)
//   a_P = sum a_nb + rho eps^n V/dt + max(dM, 0) + sum_c w_c V_c beta_c + hoop + cut wall
//   b   = -eps_P V/delta (p_hi - p_lo) + eps_P rho g V + sources + drag (beta v_p)
//         + rho eps^n V u^n/dt + max(-dM, 0) u_P + deferred terms
//
// dM = sum F_f + rho V (eps^{n+1} - eps^n)/dt is the control volume's mass balance,
// so the equations are those of the conservative form d(eps rho u)/dt + div(eps rho u u)
// (exactly, once continuity converges). Viscous stress div(eps tau): the normal faces
// carry 2 mu du_a/dx_a implicitly, the tangential faces mu du_a/dx_b implicitly and
// the transpose mu du_b/dx_a as a deferred source; -2/3 mu div u is deferred; in r–z
// the radial equation has the hoop stress -eps tau_thth / r = -2 eps mu u_r/r^2
// (implicit) + 2/3 eps mu div u / r (deferred). Central convection is a deferred
// correction F_f (u_central - u_upwind) on the upwind operator.
#pragma once
#include <Eigen/Core>

#include "solver/fluid/five_point_system.hpp"
#include "solver/fluid/gas_state.hpp"

namespace fbvv::fluid {

/// The residual of the unrelaxed equations at the current iterate: sum |b - A u| and
/// its scale sum (|a_P u_P| + |b|) over the solved nodes. The driver divides by the
/// larger scale of the two components, so a component that is zero everywhere (a
/// one-dimensional flow) is judged against the forces of the other.
struct MomentumAssembly {
  double residual_sum = 0;
  double scale_sum = 0;
};

/// Assembles component `axis` around the current fields, under-relaxes it with
/// `relaxation` (Patankar §6.7-2) and stores the pressure-correction coefficient in
/// s.pressure_coefficient[axis]: d = eps V / (delta a_P) (SIMPLE), or with
/// `consistent` d = eps V / (delta (a_P - sum a_nb)) (SIMPLEC, Van Doormaal & Raithby
/// 1984), which tolerates pressure relaxation 1.
MomentumAssembly assemble_momentum(GasState& s, int axis, double relaxation, bool consistent,
                                   FivePointSystem& sys);

}  // namespace fbvv::fluid
