// Bed-scale correlations the verification cases compare with (physics notes §3.3):
//
//  Ergun (1952) pressure gradient of a fixed bed at superficial velocity U:
//    -dp/dx = 150 (1-eps)^2 mu U / (eps^3 (phi d)^2) + 1.75 (1-eps) rho U^2 / (eps^3 phi d)
//  Archimedes number Ar = rho_g (rho_p - rho_g) g d^3 / mu^2
//  Wen & Yu (1966) minimum fluidization: Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7,
//    u_mf = Re_mf mu / (rho_g d)
//  Ergun u_mf: the root of Ergun(U) = (1 - eps_mf)(rho_p - rho_g) g (bed weight per
//    unit volume, buoyancy removed), a quadratic in U solved in closed form.
#pragma once

namespace fbvv::coupling {

struct BedGas {
  double viscosity = 0;  ///< mu [Pa s]
  double density = 0;    ///< rho_g [kg/m^3]
};

/// -dp/dx [Pa/m] of a fixed bed; phi the shape factor (1: spheres).
double ergun_pressure_gradient(double eps, double d, double superficial_velocity, const BedGas& gas,
                               double phi = 1.0);

double archimedes_number(double d, double particle_density, const BedGas& gas, double g);

/// Wen & Yu Re_mf from Ar >= 0.
double wen_yu_minimum_fluidization_reynolds(double archimedes);

/// Wen & Yu u_mf [m/s].
double wen_yu_minimum_fluidization_velocity(double d, double particle_density, const BedGas& gas,
                                            double g);

/// Ergun u_mf [m/s] at the bed voidage eps_mf.
double ergun_minimum_fluidization_velocity(double eps_mf, double d, double particle_density,
                                           const BedGas& gas, double g, double phi = 1.0);

}  // namespace fbvv::coupling
