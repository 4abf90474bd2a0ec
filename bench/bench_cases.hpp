// Named throughput benchmark cases (issue "performance"): the Kuwagi 2000 steel-shot
// bed (Table 1: d = 200 um, rho = 7800 kg/m^3, k = 800 N/m, e = 0.9, dt = 1e-6 s) in
// the configurations the DEM core is measured on. Each case builds a ready, settled
// system; the timed part is `steps` steps of it.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "solver/dem/dem_system.hpp"
#include "solver/io/case.hpp"

namespace fbvv::bench {

struct BenchCase {
  std::string name;  ///< e.g. "settled-2d", "settled-3d-28k"
  std::string description;
  /// Builds the physical case (also what the peer-code decks reproduce); validated.
  std::function<io::Case()> make_config;
  std::size_t settle_steps = 0;  ///< untimed steps that settle the bed before timing
  std::size_t steps = 20000;     ///< timed steps
  int tiles = 1;                 ///< 3D: the settled 7000-shot cell tiled tiles x tiles
  /// Start from the settled-2d bed (linear spring) and relax settle_steps with this law.
  bool from_settled_linear = false;
  /// A coupled gas-DEM bed (bench/coupled_kuwagi.hpp): steps and settle_steps count gas
  /// steps; run by run_coupled_bench, not prepare_bench_system.
  bool coupled = false;
};

/// All benchmark cases, in report order.
std::vector<BenchCase> all_bench_cases();

/// The case's particle bed: built from config (lattice start), then settled; a
/// NumericalError names the case if the bed diverges.
dem::DemSystem prepare_bench_system(const BenchCase& c, int threads);

/// A `from_settled_linear` case started from `settled` (the prepared settled-2d bed, so
/// a caller holding one need not settle it again): the law switched, then relaxed.
dem::DemSystem relax_from_settled_linear(const BenchCase& c, const dem::DemSystem& settled,
                                         int threads);

/// Physics of a bench bed, to compare with a peer code and with expectations.
struct BedPhysics {
  double kinetic_energy = 0;  ///< translational + rotational [J]
  double bed_height = 0;      ///< mean top (centre + radius) of the highest 1 % [m]
  double highest_centre = 0;  ///< [m]
};
BedPhysics bed_physics(const dem::DemSystem& sys);

/// sys.advance(steps); a diverging bed (ParticleDivergence) is reported naming the case
/// and `stage` ("while settling", ...).
void advance_bench(dem::DemSystem& sys, const BenchCase& c, std::size_t steps,
                   const std::string& stage);

}  // namespace fbvv::bench
