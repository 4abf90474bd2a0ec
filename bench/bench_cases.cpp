// Benchmark cases (see bench_cases.hpp).
#include "bench/bench_cases.hpp"

#include "bench/coupled_kuwagi.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "common/error.hpp"
#include "solver/core/constants.hpp"
#include "solver/core/random.hpp"
#include "solver/io/case_file.hpp"
#include "solver/sim/build_system.hpp"

namespace fbvv::bench {
namespace {

constexpr double kD = 200e-6;         // Kuwagi Table 1 diameter [m]
constexpr double kWidth2d = 15.3e-3;  // Kuwagi column width [m]
constexpr std::size_t kN = 7000;

io::Case kuwagi_base(int dim, bool hertz) {
  io::Case c;
  c.simulation.dimension = dim;
  // Hertz: 1e-7 s = 0.59 Rayleigh times (0.17 us). At 5e-7 s (2.9 Rayleigh times) the
  // settled Hertz bed diverges: with mu = inf the tangential springs of a shot's several
  // contacts and its rotation oscillate faster than the static-load Hertz stiffness
  // alone suggests (docs/performance.md).
  c.simulation.time_step = hertz ? 1e-7 : 1e-6;
  c.simulation.end_time = 1.0;
  c.simulation.gravity = Vec3(0, dim == 2 ? -9.81 : 0, dim == 2 ? 0 : -9.81);
  c.material = {7800, 8e10, 0.28};
  c.contact.restitution = 0.9;
  c.contact.friction = INFINITY;  // Kuwagi assumption 7
  if (hertz) {
    c.contact.model = "hertz_mindlin";
    // Settled-bed impacts are slow: the reference collision is at the speed a shot
    // reaches falling one diameter (0.063 m/s), which the bed never exceeds by much.
    c.contact.reference_impact_velocity = std::sqrt(2 * 9.81 * kD);
    c.simulation.min_steps_per_contact = 2.0;
  } else {
    c.contact.normal_stiffness = 800;
    c.contact.tangential_stiffness = 800 * 2.0 / 7.0;
  }
  return c;
}

/// 2D Kuwagi bed: 7000 shots on a jittered triangular lattice in the 15.3 mm column.
io::Case bed_2d(bool hertz, double spacing, double speed, std::uint64_t seed) {
  io::Case c = kuwagi_base(2, hertz);
  c.name = "kuwagi-2d";
  const double pitch = spacing * kD;
  // Odd rows are shifted by half a pitch: the last one must still fit.
  const int per_row = static_cast<int>(std::floor((kWidth2d - kD - 0.5 * pitch) / pitch - 0.5)) + 1;
  const double row_h = pitch * std::sqrt(3.0) / 2;
  const std::size_t rows = (kN + per_row - 1) / per_row;
  c.domain.min = Vec3(0, 0, 0);
  // Headroom: 20 diameters, and three times the height the initial speed reaches
  // (collisions hand one shot more than its own energy); the top is open, not a wall.
  const double headroom = 20 * kD + 3.0 * speed * speed / (2 * 9.81);
  c.domain.max = Vec3(kWidth2d, kD + rows * row_h + headroom, 0);
  c.walls = {{"floor", Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3::Zero()},
             {"left", Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3::Zero()},
             {"right", Vec3(kWidth2d, 0, 0), Vec3(-1, 0, 0), Vec3::Zero()}};
  Random rng(seed);
  for (std::size_t k = 0; k < kN; ++k) {
    const std::size_t row = k / per_row, col = k % per_row;
    const double x0 = 0.5 * kD + 0.5 * (pitch - kD) + (row % 2 ? 0.5 * pitch : 0.0);
    const double jitter = 0.2 * (pitch - kD) * rng.uniform(-1, 1);
    io::ParticleSpec p;
    p.position = Vec3(x0 + col * pitch + jitter, 0.5 * kD + 1e-7 + row * row_h, 0);
    p.radius = 0.5 * kD;
    const double a = rng.uniform(0, 2 * constants::pi);
    p.velocity = speed * Vec3(std::cos(a), std::sin(a), 0);
    c.particles.list.push_back(p);
  }
  return c;
}

constexpr int kSide = 18;               // 18 x 18 shots per lattice layer
constexpr double kPitch3d = 1.05 * kD;  // lattice pitch [m]; periodic cell 3.78 mm

/// 3D bed: 7000 shots on a jittered cubic lattice in a box periodic in x and y.
io::Case bed_3d(int tiles) {
  io::Case c = kuwagi_base(3, false);
  c.name = "kuwagi-3d";
  const int side = kSide;
  const double pitch = kPitch3d, cell = side * pitch;
  const std::size_t layers = (kN + side * side - 1) / (side * side);
  c.domain.min = Vec3(0, 0, 0);
  c.domain.max = Vec3(tiles * cell, tiles * cell, (layers + 4) * pitch);
  c.domain.periodic = {true, true, false};
  c.walls = {{"floor", Vec3(0, 0, 0), Vec3(0, 0, 1), Vec3::Zero()}};
  Random rng(5);
  for (int ty = 0; ty < tiles; ++ty)
    for (int tx = 0; tx < tiles; ++tx)
      for (std::size_t k = 0; k < kN; ++k) {
        const std::size_t layer = k / (side * side), in = k % (side * side);
        io::ParticleSpec p;
        p.position = Vec3((tx * side + in % side + 0.5) * pitch,
                          (ty * side + in / side + 0.5) * pitch, 0.5 * pitch + layer * pitch);
        p.position.x() += 0.02 * kD * rng.uniform(-1, 1);
        p.position.y() += 0.02 * kD * rng.uniform(-1, 1);
        p.radius = 0.5 * kD;
        c.particles.list.push_back(p);
      }
  return c;
}

/// The settled linear 2D bed; also the start of the from_settled_linear cases.
BenchCase settled_2d() {
  return {"settled-2d",
          "7000 Kuwagi shots settled in the 15.3 mm 2D column (linear spring, k = 800 N/m)",
          [] { return bed_2d(false, 1.01, 0.0, 1); }, 20000, 20000};
}

/// The conical spouted bed's DEM (bench/cone_3d.toml: the conical example without its
/// gas), poured and settled: 0.3 s at 2.5e-6 s (the example's settling before its gas)
/// lets the 8 cm pour land and come to rest.
BenchCase cone_3d() {
  return {"cone-3d",
          "1950 coarse-grained TiO2 parcels (l = 40, Gaussian-type PSD, Hertz-Mindlin + van der "
          "Waals at Bo_g = 25) settled in a 90 deg sector of the 30 deg cone "
          "(examples/conical_spouted_bed.toml without gas)",
          [] {
            return io::load_case_file(std::filesystem::path(FBVV_SOURCE_DIR) / "bench" /
                                      "cone_3d.toml");
          },
          120000, 5000};
}

}  // namespace

std::vector<BenchCase> all_bench_cases() {
  std::vector<BenchCase> out;
  out.push_back(settled_2d());
  out.push_back({"agitated-2d",
                 "the same bed loosened and given random 0.5 m/s velocities: frequent neighbour "
                 "rebuilds (fluidized-bed regime)",
                 [] { return bed_2d(false, 1.6, 0.5, 2); }, 0, 20000});
  out.push_back({"hertz-2d",
                 "the settled-2d bed switched to Hertz-Mindlin (E = 8e10 Pa, nu = 0.28) and "
                 "relaxed, dt = 1e-7 s",
                 [] { return bed_2d(true, 1.01, 0.0, 1); }, 20000, 20000, 1, true});
  for (int tiles : {1, 2, 4})
    out.push_back({"settled-3d-" + std::to_string(7 * tiles * tiles) + "k",
                   std::to_string(kN * tiles * tiles) +
                       " shots poured and settled in a box periodic in x and y, about 17 "
                       "diameters deep" +
                       (tiles > 1 ? " (" + std::to_string(tiles) + "x" + std::to_string(tiles) +
                                        " tiling of the settled 7000-shot cell)"
                                  : std::string()),
                   [tiles] { return bed_3d(tiles); }, 30000,
                   std::size_t{tiles == 4 ? 2000u : 5000u}, tiles});
  out.push_back(cone_3d());
  out.push_back(coupled_kuwagi_bench_case());
  for (auto& b : out) {
    auto make = b.make_config;
    b.make_config = [make] {
      io::Case c = make();
      io::validate_case(c);
      return c;
    };
  }
  return out;
}

namespace {

/// `cfg` with its particles replaced by the state of `from` (positions, velocities),
/// once per offset; contact histories start afresh, which a settled bed recovers
/// within a few steps.
io::Case with_state_of(io::Case cfg, const dem::DemSystem& from, const std::vector<Vec3>& offsets) {
  cfg.particles.list.clear();
  const auto& p = from.particles();
  for (const Vec3& offset : offsets)
    for (std::size_t i = 0; i < p.size(); ++i) {
      io::ParticleSpec s;
      s.position = p.position[i] + offset;
      s.velocity = p.velocity[i];
      s.angular_velocity = p.angular_velocity[i];
      s.radius = p.radius[i];
      cfg.particles.list.push_back(s);
    }
  return cfg;
}

}  // namespace

dem::DemSystem relax_from_settled_linear(const BenchCase& c, const dem::DemSystem& settled,
                                         int threads) {
  io::Case cfg = with_state_of(c.make_config(), settled, {Vec3::Zero()});
  cfg.simulation.threads = threads;
  cfg.simulation.adapt_threads = false;  // a benchmark measures the thread count it is given
  dem::DemSystem sys = sim::build_dem_system(cfg);
  advance_bench(sys, c, c.settle_steps, "while relaxing");
  return sys;
}

dem::DemSystem prepare_bench_system(const BenchCase& c, int threads) {
  if (c.coupled)
    throw InputError("bench case " + c.name + ": a coupled bed, prepared by run_coupled_bench");
  if (c.from_settled_linear) {
    // Settle with the linear spring (cheap at 1e-6 s), then switch the law and relax.
    return relax_from_settled_linear(c, prepare_bench_system(settled_2d(), threads), threads);
  }
  if (c.tiles <= 1) {
    io::Case cfg = c.make_config();
    cfg.simulation.threads = threads;
    cfg.simulation.adapt_threads = false;  // a benchmark measures the thread count it is given
    dem::DemSystem sys = sim::build_dem_system(cfg);
    advance_bench(sys, c, c.settle_steps, "while settling");
    return sys;
  }
  // Settle one 7000-shot cell, then tile its settled state.
  io::Case cell = bed_3d(1);
  cell.simulation.threads = threads;
  cell.simulation.adapt_threads = false;
  dem::DemSystem one = sim::build_dem_system(cell);
  advance_bench(one, c, c.settle_steps, "while settling");
  const double l = kSide * kPitch3d;
  std::vector<Vec3> offsets;
  for (int ty = 0; ty < c.tiles; ++ty)
    for (int tx = 0; tx < c.tiles; ++tx) offsets.emplace_back(tx * l, ty * l, 0);
  io::Case cfg = with_state_of(c.make_config(), one, offsets);
  cfg.simulation.threads = threads;
  cfg.simulation.adapt_threads = false;  // a benchmark measures the thread count it is given
  return sim::build_dem_system(cfg);
}

void advance_bench(dem::DemSystem& sys, const BenchCase& c, std::size_t steps,
                   const std::string& stage) {
  try {
    sys.advance(steps);
  } catch (const ParticleDivergence& e) {
    throw ParticleDivergence("bench case " + c.name + " " + stage + ": " + e.what());
  }
}

BedPhysics bed_physics(const dem::DemSystem& sys) {
  const auto& p = sys.particles();
  const std::size_t n = p.size();
  const int up = sys.settings().dimension == 2 ? 1 : 2;
  std::vector<double> tops;
  BedPhysics b;
  b.highest_centre = -INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    tops.push_back(p.position[i][up] + p.radius[i]);
    b.highest_centre = std::max(b.highest_centre, p.position[i][up]);
  }
  std::sort(tops.begin(), tops.end());
  const std::size_t top_n = std::max<std::size_t>(1, n / 100);
  for (std::size_t k = n - top_n; k < n; ++k) b.bed_height += tops[k] / top_n;
  const auto e = sys.energy();
  b.kinetic_energy = e.translational + e.rotational;
  return b;
}

}  // namespace fbvv::bench
