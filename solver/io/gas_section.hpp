// The [gas] table of a case file (docs/case-format.md, "Gas"): the two-way coupled
// gas phase of physics.md §2-3 — grid, gas properties, drag law, coupling switches,
// inlet (uniform or Kuwagi's nozzles), an optional stepped velocity ramp and the
// pressure-drop probe. Every key is read, typed and range-checked here, with errors
// that name the key and its line.
#pragma once
#include "solver/io/case.hpp"
#include "solver/io/toml_reader.hpp"

namespace fbvv::io {

/// Reads [gas] (and [gas.inlet], [gas.ramp], [gas.probe]) for a case whose
/// simulation, domain and particles are already read. Throws fbvv::InputError.
GasSettings read_gas(TableReader t, const Case& c);

/// Coupled-time-step stability (explicit particle forces held over the DEM
/// sub-steps): the gas step must stay below a fifth of the shortest dense-bed particle
/// drag relaxation time tau = rho_p eps d^2 / (150 (1 - eps) mu) at eps = 0.4 (the
/// Ergun viscous term per particle). Returns tau [s] for the smallest particle.
double dense_bed_relaxation_time(double particle_density, double diameter, double viscosity);

}  // namespace fbvv::io
