// Physical and stability checks of a Case (see case_validation.hpp and
// docs/case-format.md, "Validation").
#include "solver/io/case_validation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

#include "common/error.hpp"
#include "results/bounded_file_read.hpp"
#include "solver/core/constants.hpp"
#include "solver/io/case_checker.hpp"
#include "solver/io/case_file.hpp"
#include "solver/io/cone_section.hpp"
#include "solver/io/contact_time_scale.hpp"
#include "solver/io/overlap_check.hpp"
#include "solver/io/resource_estimate.hpp"
#include "solver/io/size_distribution.hpp"
#include "solver/laws/registry.hpp"

namespace fbvv::io {
namespace {

constexpr const char* kAxis[3] = {"x", "y", "z"};
using detail::finite;
using detail::num;
using detail::vec;

void check_name(const Case& c, const Checker& ck) {
  if (c.name.empty()) return;
  const bool ok_chars = std::all_of(c.name.begin(), c.name.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' || ch == '.';
  });
  ck.require(ok_chars && c.name.front() != '.', "name",
             fmt::format("\"{}\" is not allowed: the name labels result folders; use letters, "
                         "digits, '-', '_' and '.', not starting with '.'",
                         c.name));
}

void check_simulation(const Case& c, const Checker& ck) {
  const auto& s = c.simulation;
  ck.require(
      s.dimension == 2 || s.dimension == 3, "simulation.dimension",
      fmt::format("found {}; allowed: 2 (one particle layer in the x-y plane) or 3", s.dimension));
  ck.positive(s.time_step, "simulation.time_step", "the time step");
  ck.positive(s.end_time, "simulation.end_time", "the end time");
  ck.require(s.end_time >= s.time_step, "simulation.end_time",
             fmt::format("end_time = {} s is shorter than one time step ({} s)", num(s.end_time),
                         num(s.time_step)));
  ck.require(
      s.end_time / s.time_step <= kMaxTimeSteps, "simulation.end_time",
      fmt::format("end_time / time_step = {} / {} = {:.3g} time steps; allowed: at most "
                  "{:.0e} steps per run (raise time_step or shorten end_time)",
                  num(s.end_time), num(s.time_step), s.end_time / s.time_step, kMaxTimeSteps));
  ck.whole_steps(s.end_time, "simulation.end_time");
  ck.require(std::isfinite(s.output_interval) && s.output_interval >= 0,
             "simulation.output_interval",
             fmt::format("found {}; allowed: 0 (write only the final state) or a time in "
                         "[time_step, end_time]",
                         num(s.output_interval)));
  if (s.output_interval > 0) {
    ck.require(s.output_interval >= s.time_step && s.output_interval <= s.end_time,
               "simulation.output_interval",
               fmt::format("found {} s; allowed: 0 (only the final state) or a time between "
                           "time_step = {} s and end_time = {} s",
                           num(s.output_interval), num(s.time_step), num(s.end_time)));
    ck.whole_steps(s.output_interval, "simulation.output_interval");
    const double rows = std::floor(s.end_time / s.output_interval) + 1;
    const double limit = series_row_limit(c);
    ck.require(rows <= limit, "simulation.output_interval",
               fmt::format("{} s writes {:.6g} rows per series over end_time = {} s; allowed: at "
                           "most {:.6g} rows, the most a results reader accepts "
                           "(output_interval >= {:.6g} s)",
                           num(s.output_interval), rows, num(s.end_time), limit,
                           s.end_time / (limit - 1)));
  }
  ck.finite_vec(s.gravity, "simulation.gravity");
  ck.planar(s.gravity, "simulation.gravity", "gravity");
  // Velocity Verlet is unstable for omega dt >= 2, omega = pi / t_contact for an
  // undamped contact: fewer than pi/2 steps per collision diverge even for one pair,
  // and damping and several contacts per particle make omega larger still.
  ck.require(std::isfinite(s.min_steps_per_contact) && s.min_steps_per_contact >= 2,
             "simulation.min_steps_per_contact",
             fmt::format("found {}; allowed: a number >= 2 (time steps per shortest collision; "
                         "velocity Verlet diverges below pi/2 = 1.571)",
                         num(s.min_steps_per_contact)));
  ck.require(s.threads >= 0, "simulation.threads",
             fmt::format("found {}; allowed: 0 (OpenMP default) or a positive count", s.threads));
}

void check_domain(const Case& c, const Checker& ck) {
  const auto& d = c.domain;
  const int dim = c.simulation.dimension;
  ck.finite_vec(d.min, "domain.min");
  ck.finite_vec(d.max, "domain.max");
  ck.planar(d.min, "domain.min", "the domain's min corner");
  ck.planar(d.max, "domain.max", "the domain's max corner");
  for (int k = 0; k < dim; ++k)
    if (!(d.max[k] > d.min[k]))
      ck.fail("domain.max",
              fmt::format("max {} = {} m must be greater than min {} = {} m (found max {} min "
                          "in direction {})",
                          kAxis[k], num(d.max[k]), kAxis[k], num(d.min[k]),
                          d.max[k] == d.min[k] ? "=" : "<", kAxis[k]),
              {"domain.min"});
  if (dim == 2 && d.periodic[2])
    ck.fail("domain.periodic", "z cannot be periodic in a 2D case (simulation.dimension = 2)");
}

/// A wall name labels output columns (wall-force series): the characters of a case
/// name. A wall of finite stiffness needs a law built from moduli (Hertz–Mindlin, JKR).
void check_wall_name_and_material(const WallSpec& w, const std::string& p, const Checker& ck) {
  const bool ok_chars = std::all_of(w.name.begin(), w.name.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' || ch == '.';
  });
  ck.require(ok_chars, p + ".name",
             fmt::format("\"{}\" is not allowed: the name labels wall-force output columns; use "
                         "letters, digits, '-', '_' and '.'",
                         w.name));
  // Whether the law admits a wall of finite stiffness: the law's own check.
  if (w.material != WallMaterial::own) return;
  ck.require(w.youngs_modulus > 0 && !std::isnan(w.youngs_modulus), p + ".youngs_modulus",
             fmt::format("found {}; allowed: a Young's modulus > 0 [Pa] (inf: rigid)",
                         num(w.youngs_modulus)));
  ck.require(std::isfinite(w.poisson_ratio) && w.poisson_ratio >= 0 && w.poisson_ratio < 0.5,
             p + ".poisson_ratio",
             fmt::format("found {}; allowed: 0 <= nu < 0.5", num(w.poisson_ratio)));
}

void check_walls(const Case& c, const Checker& ck) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < c.walls.size(); ++i) {
    const auto& w = c.walls[i];
    const std::string p = fmt::format("walls[{}]", i);
    if (!w.name.empty() && !names.insert(w.name).second)
      ck.fail(p + ".name", fmt::format("\"{}\" is used by an earlier wall; wall names must be "
                                       "unique (they label wall-force output)",
                                       w.name));
    ck.finite_vec(w.velocity, p + ".velocity");
    ck.require(!std::isnan(w.friction), p + ".friction", "allowed: a friction coefficient >= 0");
    if (w.frustum) {  // the [cone] vessel's walls (check_cone checks its keys)
      const FrustumSurface& f = *w.frustum;
      ck.finite_vec(f.base, p + ".frustum.base");
      ck.require(std::abs(f.axis.norm() - 1.0) <= 1e-9, p + ".frustum.axis",
                 "must be a unit vector");
      ck.positive(f.radius, p + ".frustum.radius", "the frustum's base radius [m]");
      ck.positive(f.length, p + ".frustum.length", "the frustum's axial length [m]");
      ck.require(std::isfinite(f.tan_half_angle) && f.tan_half_angle >= 0,
                 p + ".frustum.tan_half_angle", "allowed: tan(theta) >= 0 (0: a cylinder)");
      check_wall_name_and_material(w, p, ck);
      continue;
    }
    ck.finite_vec(w.point, p + ".point");
    ck.finite_vec(w.normal, p + ".normal");
    const double len = w.normal.norm();
    ck.require(len > 0, p + ".normal",
               "the normal is the zero vector; give the direction "
               "pointing into the domain");
    ck.require(std::abs(len - 1.0) <= 1e-9, p + ".normal",
               fmt::format("{} has length {}; a case built in code must give a unit normal "
                           "(the file loader normalises)",
                           vec(w.normal), num(len)));
    ck.planar(w.point, p + ".point", "the wall point");
    ck.planar(w.normal, p + ".normal", "the wall normal");
    ck.planar(w.velocity, p + ".velocity", "the wall velocity");
    check_wall_name_and_material(w, p, ck);
  }
}

void check_material(const Case& c, const Checker& ck) {
  const auto& m = c.material;
  ck.positive(m.density, "material.density", "the particle density [kg/m^3]");
  ck.require(std::isfinite(m.youngs_modulus) && m.youngs_modulus >= 0, "material.youngs_modulus",
             fmt::format("found {}; allowed: a Young's modulus > 0 [Pa]", num(m.youngs_modulus)));
  ck.require(std::isfinite(m.poisson_ratio) && m.poisson_ratio >= 0 && m.poisson_ratio < 0.5,
             "material.poisson_ratio",
             fmt::format("found {}; allowed: 0 <= nu < 0.5", num(m.poisson_ratio)));
}

void check_contact(const Case& c, const Checker& ck) {
  const auto& k = c.contact;
  const auto models = laws::contact_model_names();
  ck.require(
      std::find(models.begin(), models.end(), k.model) != models.end(), "contact.model",
      fmt::format("\"{}\" is not a contact law; allowed: {}", k.model, fmt::join(models, ", ")));
  // The law's own keys and what it needs ([sintering] and [cohesion] say when no law
  // runs their combination).
  if (laws::selects_some_law(c)) laws::check_contact_law(c, ck);
  ck.require(std::isfinite(k.restitution) && k.restitution > 0 && k.restitution <= 1,
             "contact.restitution",
             fmt::format("found {}; allowed: 0 < e <= 1", num(k.restitution)));
  ck.require(
      !std::isnan(k.friction) && k.friction >= 0, "contact.friction",
      fmt::format("found {}; allowed: mu >= 0, or inf (contacts never slide)", num(k.friction)));
  ck.require(!std::isnan(k.wall_friction), "contact.wall_friction",
             "found nan; allowed: mu >= 0, or inf (or unset: same as friction)");
}

void check_sintering(const Case& c, const Checker& ck) {
  const auto& s = c.sintering;
  if (!s.enabled) return;
  ck.require(c.contact.model == laws::SinteringLaw::kModel, "sintering.enabled",
             "sintering needs contact.model = \"linear\" (the bonded contact is Kuwagi's "
             "linear spring-dashpot, K34-K37)");
  ck.require(c.material.youngs_modulus > 0, "material.youngs_modulus",
             "[sintering] needs a Young's modulus > 0 [Pa] for the Hertz collision time of the "
             "neck clock (Kuwagi K11-K13)");
  ck.require(!std::isnan(s.start_time) && s.start_time >= 0, "sintering.start_time",
             fmt::format("found {}; allowed: a time >= 0 [s] (inf: never)", num(s.start_time)));
  ck.positive(s.temperature, "sintering.temperature", "the temperature T [K]");
  ck.positive(s.surface_tension, "sintering.surface_tension", "gamma_s [N/m]");
  ck.positive(s.lattice_constant, "sintering.lattice_constant", "delta [m]");
  ck.positive(s.tensile_strength, "sintering.tensile_strength", "sigma_neck [Pa]");
  ck.positive(s.shear_strength, "sintering.shear_strength", "tau_neck [Pa]");
  if (s.mechanism == SinteringMechanism::volume_diffusion || s.diffusivity != 0)
    ck.positive(s.diffusivity, "sintering.diffusivity", "the diffusivity D [m^2/s]");
  ck.require(s.micro_contacts >= 1, "sintering.micro_contacts",
             fmt::format("found {}; allowed: an integer >= 1", s.micro_contacts));
  ck.positive(s.curvature_radius, "sintering.curvature_radius", "the curvature radius a [m]");
  ck.positive(s.grain_radius, "sintering.grain_radius", "the grain radius r_g [m]");
  ck.require(
      s.wall_youngs_modulus > 0, "sintering.wall_youngs_modulus",
      fmt::format("found {}; allowed: > 0 [Pa] (inf: rigid wall)", num(s.wall_youngs_modulus)));
  ck.require(s.wall_poisson_ratio >= 0 && s.wall_poisson_ratio < 0.5,
             "sintering.wall_poisson_ratio",
             fmt::format("found {}; allowed: 0 <= nu < 0.5", num(s.wall_poisson_ratio)));
}

void check_cohesion(const Case& c, const Checker& ck) {
  const auto& h = c.cohesion;
  if (h.model == CohesionModel::none) return;
  if (!laws::selects_some_law(c))
    ck.fail("cohesion.model",
            fmt::format("van der Waals cohesion is not available with contact.model = \"{}\"; "
                        "allowed: contact.model = \"{}\"",
                        c.contact.model, fmt::join(laws::models_running(c), "\", \"")));
  if (h.bond_number >= 0 || h.hamaker_constant < 0) {
    ck.require(std::isfinite(h.bond_number) && h.bond_number >= 0, "cohesion.bond_number",
               fmt::format("found {}; allowed: Bo_g >= 0", num(h.bond_number)));
    // 0 = absent: the Sauter mean of a weight-fraction insertion (checked with it).
    const bool from_psd = h.reference_diameter == 0 && c.particles.random &&
                          c.particles.random->distribution == SizeDistribution::weight_fractions;
    ck.require(h.reference_diameter != 0 || from_psd, "cohesion.reference_diameter",
               "required value is missing: the diameter d_ref [m] of the granular Bond number "
               "(required with bond_number unless particles.random is a distribution = "
               "\"weight_fractions\", whose Sauter mean is then the default)");
    if (!from_psd)
      ck.positive(h.reference_diameter, "cohesion.reference_diameter",
                  "the Bond-number reference diameter [m]");
    ck.require(c.simulation.gravity.norm() > 0, "cohesion.bond_number",
               "the granular Bond number needs gravity != 0 (give hamaker_constant instead)");
  } else {
    ck.require(std::isfinite(h.hamaker_constant), "cohesion.hamaker_constant",
               fmt::format("found {}; allowed: H >= 0 [J]", num(h.hamaker_constant)));
  }
  ck.positive(h.min_separation, "cohesion.h_min", "the minimum separation h_min [m]");
  ck.require(std::isfinite(h.max_separation) && h.max_separation > h.min_separation,
             "cohesion.h_max",
             fmt::format("found {}; allowed: finite and > cohesion.h_min ({}) [m]",
                         num(h.max_separation), num(h.min_separation)));
}

/// Inside the domain in the used directions (touching the boundary is allowed).
void check_explicit_particles(const Case& c, const Checker& ck) {
  const int dim = c.simulation.dimension;
  const auto& d = c.domain;
  for (std::size_t i = 0; i < c.particles.list.size(); ++i) {
    const auto& p = c.particles.list[i];
    const std::string key = fmt::format("particles.list[{}]", i);
    ck.finite_vec(p.position, key + ".position");
    ck.finite_vec(p.velocity, key + ".velocity");
    ck.finite_vec(p.angular_velocity, key + ".angular_velocity");
    ck.particle_size(p.radius, key + ".radius", "the particle radius [m]");
    ck.planar(p.position, key + ".position", "the position");
    ck.planar(p.velocity, key + ".velocity", "the velocity");
    if (dim == 2 && (p.angular_velocity[0] != 0 || p.angular_velocity[1] != 0))
      ck.fail(key + ".angular_velocity",
              fmt::format("{} in a 2D case: particles spin about z only, the x and y "
                          "components must be 0",
                          vec(p.angular_velocity)));
    const double tol = 1e-9 * p.radius;
    for (int k = 0; k < dim; ++k) {
      const double reach = d.periodic[k] ? 0.0 : p.radius;
      if (p.position[k] - reach >= d.min[k] - tol && p.position[k] + reach <= d.max[k] + tol)
        continue;
      const std::string allowed =
          d.periodic[k] ? fmt::format("{} <= {} <= {} (periodic direction: the centre inside)",
                                      num(d.min[k]), kAxis[k], num(d.max[k]))
                        : fmt::format("{} <= {} - r and {} + r <= {} (the whole sphere inside)",
                                      num(d.min[k]), kAxis[k], kAxis[k], num(d.max[k]));
      ck.fail(key + ".position",
              fmt::format("the particle (centre {}, radius {} m) is outside the domain in {}: "
                          "allowed {}",
                          vec(p.position), num(p.radius), kAxis[k], allowed));
    }
    for (std::size_t w = 0; w < c.walls.size(); ++w) {
      const auto& wall = c.walls[w];
      const double dist = wall.distance(p.position);
      if (dist < p.radius - tol)
        ck.fail(key + ".position",
                fmt::format("the particle (centre {}, radius {} m) is {} wall {} \"{}\": its "
                            "distance from the wall is {} m; allowed: >= the radius",
                            vec(p.position), num(p.radius), dist < 0 ? "behind" : "overlapping", w,
                            wall.name, num(dist)),
                {fmt::format("walls[{}]", w)});
    }
  }

  OverlapQuery q;
  for (const auto& p : c.particles.list) {
    q.position.push_back(p.position);
    q.radius.push_back(p.radius);
  }
  q.box_min = d.min;
  q.box_max = d.max;
  q.periodic = d.periodic;
  if (const auto pair = find_overlapping_pair(q)) {
    const auto [i, j] = *pair;
    const auto& a = c.particles.list[i];
    const auto& b = c.particles.list[j];
    Vec3 sep = b.position - a.position;
    for (int k = 0; k < 3; ++k)
      if (d.periodic[k]) {
        const double len = d.max[k] - d.min[k];
        sep[k] -= len * std::nearbyint(sep[k] / len);
      }
    ck.fail(fmt::format("particles.list[{}]", i),
            fmt::format("overlaps particles.list[{}]: centre distance {} m < sum of radii {} m "
                        "(overlap {} m); explicit particles may touch but not overlap",
                        j, num(sep.norm()), num(a.radius + b.radius),
                        num(a.radius + b.radius - sep.norm())),
            {fmt::format("particles.list[{}]", j)});
  }
}

void check_distribution(const RandomInsertion& r, const Checker& ck) {
  const std::string p = "particles.random.";
  switch (r.distribution) {
    case SizeDistribution::constant:
      ck.particle_size(r.diameter, p + "diameter", "the particle diameter [m]");
      break;
    case SizeDistribution::uniform:
      ck.particle_size(r.diameter_min, p + "diameter_min", "the smallest diameter [m]");
      ck.require(std::isfinite(r.diameter_max) && r.diameter_max > r.diameter_min,
                 p + "diameter_max",
                 fmt::format("found {} m; allowed: diameter_max > diameter_min = {} m (for equal "
                             "sizes use distribution = \"constant\")",
                             num(r.diameter_max), num(r.diameter_min)));
      break;
    case SizeDistribution::gaussian:
      ck.particle_size(r.diameter, p + "diameter", "the mean diameter [m]");
      ck.positive(r.diameter_std, p + "diameter_std", "the standard deviation of the diameter [m]");
      ck.positive(r.diameter_min, p + "diameter_min",
                  "the truncation diameter_min (the smallest diameter sets the stability "
                  "rule, so the Gaussian must be truncated)");
      ck.require(std::isfinite(r.diameter_max) && r.diameter_max > r.diameter_min,
                 p + "diameter_max",
                 fmt::format("found {} m; allowed: diameter_max > diameter_min = {} m",
                             num(r.diameter_max), num(r.diameter_min)));
      {
        const double prob = gaussian_window_probability(r);
        ck.require(prob >= 0.01, p + "diameter_min",
                   fmt::format("the window [diameter_min, diameter_max] = [{}, {}] m holds only "
                               "{:.3g} of the Gaussian (mean {} m, std {} m); allowed: >= 0.01",
                               num(r.diameter_min), num(r.diameter_max), prob, num(r.diameter),
                               num(r.diameter_std)));
      }
      break;
    case SizeDistribution::discrete: {
      ck.require(!r.class_diameters.empty(), p + "class_diameters",
                 "needs at least one class diameter");
      ck.require(r.class_fractions.size() == r.class_diameters.size(), p + "class_fractions",
                 fmt::format("has {} entries but class_diameters has {}; give one number "
                             "fraction per class",
                             r.class_fractions.size(), r.class_diameters.size()));
      double sum = 0;
      for (std::size_t i = 0; i < r.class_diameters.size(); ++i) {
        ck.particle_size(r.class_diameters[i], fmt::format("{}class_diameters[{}]", p, i),
                         "a class diameter [m]");
        ck.require(std::isfinite(r.class_fractions[i]) && r.class_fractions[i] >= 0,
                   fmt::format("{}class_fractions[{}]", p, i),
                   fmt::format("found {}; allowed: a number fraction in [0, 1]",
                               num(r.class_fractions[i])));
        sum += r.class_fractions[i];
      }
      ck.require(std::abs(sum - 1.0) <= 1e-6, p + "class_fractions",
                 fmt::format("the number fractions sum to {:.9g}; allowed: 1 (within 1e-6)", sum));
      break;
    }
    case SizeDistribution::weight_fractions: {
      const std::string wf = p + "class_weight_fractions";
      ck.require(!r.class_diameters.empty(), p + "class_diameters",
                 "needs at least one class diameter");
      ck.require(r.class_weight_fractions.size() == r.class_diameters.size(), wf,
                 fmt::format("has {} entries but class_diameters has {}; give one mass fraction "
                             "per class",
                             r.class_weight_fractions.size(), r.class_diameters.size()));
      double sum = 0;
      for (std::size_t i = 0; i < r.class_diameters.size(); ++i) {
        ck.particle_size(r.class_diameters[i], fmt::format("{}class_diameters[{}]", p, i),
                         "a class diameter [m]");
        ck.require(std::isfinite(r.class_weight_fractions[i]) && r.class_weight_fractions[i] >= 0,
                   fmt::format("{}[{}]", wf, i),
                   fmt::format("found {}; allowed: a mass fraction in [0, 1]",
                               num(r.class_weight_fractions[i])));
        sum += r.class_weight_fractions[i];
      }
      std::vector<std::size_t> order(r.class_diameters.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return r.class_diameters[a] < r.class_diameters[b];
      });
      for (std::size_t k = 1; k < order.size(); ++k)
        if (r.class_diameters[order[k]] == r.class_diameters[order[k - 1]])
          ck.fail(fmt::format("{}class_diameters[{}]", p, std::max(order[k], order[k - 1])),
                  fmt::format("repeats class_diameters[{}] = {} m; allowed: distinct class "
                              "diameters (merge the two classes' mass fractions)",
                              std::min(order[k], order[k - 1]), num(r.class_diameters[order[k]])));
      ck.require(std::abs(sum - 1.0) <= 1e-9, wf,
                 fmt::format("the mass fractions sum to {:.12g}; allowed: 1 (within 1e-9)", sum));
      break;
    }
  }
}

void check_random_insertion(const Case& c, const Checker& ck) {
  if (!c.particles.random) return;
  const auto& r = *c.particles.random;
  const int dim = c.simulation.dimension;
  const auto& d = c.domain;
  const std::string p = "particles.random.";
  ck.require(r.count >= 1, p + "count",
             "found 0; allowed: >= 1 (remove [particles.random] to insert none)");
  ck.require(r.max_attempts >= 1, p + "max_attempts", "found 0; allowed: >= 1");
  check_distribution(r, ck);
  ck.finite_vec(r.velocity, p + "velocity");
  ck.planar(r.velocity, p + "velocity", "the insertion velocity");
  ck.require(std::isfinite(r.velocity_spread) && r.velocity_spread >= 0, p + "velocity_spread",
             fmt::format("found {}; allowed: >= 0 [m/s]", num(r.velocity_spread)));
  ck.finite_vec(r.region_min, p + "region_min");
  ck.finite_vec(r.region_max, p + "region_max");
  ck.planar(r.region_min, p + "region_min", "the insertion region's min corner");
  ck.planar(r.region_max, p + "region_max", "the insertion region's max corner");

  const double d_max = largest_diameter(r);
  for (int k = 0; k < dim; ++k) {
    if (!(r.region_max[k] > r.region_min[k]))
      ck.fail(p + "region_max",
              fmt::format("region_max {} = {} m must be greater than region_min {} = {} m",
                          kAxis[k], num(r.region_max[k]), kAxis[k], num(r.region_min[k])),
              {p + "region_min"});
    const double tol = 1e-9 * (d.max[k] - d.min[k]);
    if (r.region_min[k] < d.min[k] - tol || r.region_max[k] > d.max[k] + tol)
      ck.fail(r.region_min[k] < d.min[k] - tol ? p + "region_min" : p + "region_max",
              fmt::format("the insertion region {} .. {} leaves the domain {} .. {} in {}; "
                          "allowed: domain.min <= region_min < region_max <= domain.max",
                          vec(r.region_min), vec(r.region_max), vec(d.min), vec(d.max), kAxis[k]));
    if (!d.periodic[k] && r.region_max[k] - r.region_min[k] < d_max * (1 - 1e-9))
      ck.fail(p + "region_max",
              fmt::format("the insertion region is {} m wide in {}, less than the largest "
                          "diameter {} m: no particle fits (particles lie wholly inside the "
                          "region)",
                          num(r.region_max[k] - r.region_min[k]), kAxis[k], num(d_max)));
  }

  // Every corner of the region on the inner side of every wall: spheres placed inside
  // the box then never cross a wall.
  const double diag = (r.region_max - r.region_min).head(dim).norm();
  // (A curved wall cannot hold a box: the insertion keeps only spheres inside it.)
  for (std::size_t w = 0; w < c.walls.size(); ++w) {
    const auto& wall = c.walls[w];
    if (wall.frustum) continue;
    for (int corner = 0; corner < (1 << dim); ++corner) {
      Vec3 x = r.region_min;
      for (int k = 0; k < dim; ++k)
        if (corner & (1 << k)) x[k] = r.region_max[k];
      const double dist = (x - wall.point).dot(wall.normal);
      if (dist < -1e-9 * diag)
        ck.fail(p + "region_min",
                fmt::format("the insertion region {} .. {} reaches behind wall {} \"{}\" (its "
                            "corner {} is {} m on the wrong side); allowed: the whole region on "
                            "the side the normal points to",
                            vec(r.region_min), vec(r.region_max), w, wall.name, vec(x), num(-dist)),
                {fmt::format("walls[{}]", w)});
    }
  }

  // Packing-fraction bound: the requested solid fraction of the region against the
  // saturation limit of random sequential insertion (explicit particles whose
  // centres lie in the region count too).
  double region = 1;
  for (int k = 0; k < dim; ++k) region *= r.region_max[k] - r.region_min[k];
  double explicit_measure = 0;
  for (const auto& q : c.particles.list) {
    bool inside = true;
    for (int k = 0; k < dim; ++k)
      inside = inside && q.position[k] >= r.region_min[k] && q.position[k] <= r.region_max[k];
    if (inside)
      explicit_measure += dim == 2 ? constants::pi * q.radius * q.radius
                                   : 4.0 / 3.0 * constants::pi * std::pow(q.radius, 3);
  }
  const double mean = mean_particle_measure(r, dim);
  const double fraction = (static_cast<double>(r.count) * mean + explicit_measure) / region;
  const double limit = dim == 2 ? kRandomInsertionLimit2D : kRandomInsertionLimit3D;
  if (fraction > limit) {
    const double fit = std::max(0.0, std::floor((limit * region - explicit_measure) / mean));
    ck.fail(p + "count",
            fmt::format("{} particles (mean {} {} m^{}) fill {:.4g} of the insertion region "
                        "({} m^{}), above {} = the saturation {} fraction of random sequential "
                        "insertion in {}D; at most about {} particles can be placed: enlarge "
                        "region_min/region_max or lower count",
                        r.count, dim == 2 ? "area" : "volume", num(mean), dim, fraction,
                        num(region), dim, limit, dim == 2 ? "area" : "volume", dim, fit));
  }
}

/// A periodic direction shorter than two particle diameters lets a particle touch
/// two images of the same neighbour (or its own image): the minimum-image
/// convention the contact search relies on needs L >= 2 d_max.
void check_periodic_extent(const Case& c, const Checker& ck) {
  double d_max = 0;
  for (const auto& p : c.particles.list) d_max = std::max(d_max, 2 * p.radius);
  if (c.particles.random) d_max = std::max(d_max, largest_diameter(*c.particles.random));
  for (int k = 0; k < c.simulation.dimension; ++k) {
    const double len = c.domain.max[k] - c.domain.min[k];
    if (c.domain.periodic[k] && len < 2 * d_max)
      ck.fail("domain.periodic",
              fmt::format("the domain is {} m long in the periodic direction {}, less than twice "
                          "the largest particle diameter ({} m); allowed: at least {} m (the "
                          "minimum-image convention)",
                          num(len), kAxis[k], num(d_max), num(2 * d_max)));
  }
}

void check_stability(const Case& c, const Checker& ck) {
  const auto t = shortest_contact(c);
  if (!t) return;
  const double dt = c.simulation.time_step;
  if (!(std::isfinite(t->duration) && t->duration > 0 && t->max_time_step > 0))
    ck.fail("simulation.time_step",
            fmt::format("the shortest collision of this case ({}) evaluates to t_contact = {} s "
                        "[{}]: the material and contact parameters are outside the range the "
                        "stability rule can represent",
                        t->collision, num(t->duration), t->formula));
  if (dt > t->max_time_step)
    ck.fail("simulation.time_step",
            fmt::format("dt = {} s is unstable: the shortest collision of this case ({}) lasts "
                        "t_contact = {} s [{}]. Rule: dt <= t_contact / "
                        "simulation.min_steps_per_contact = {} s / {} = {} s. Largest allowed "
                        "dt: {} s",
                        num(dt), t->collision, num(t->duration), t->formula, num(t->duration),
                        num(c.simulation.min_steps_per_contact), num(t->max_time_step),
                        num(t->max_time_step)),
            {},
            {"lower time_step, or (if fewer steps per collision are acceptable) lower "
             "simulation.min_steps_per_contact"});
}

}  // namespace

void validate_case_fields(const Case& c, const SourceMap* sources) {
  const Checker ck(c, sources);
  check_name(c, ck);
  check_simulation(c, ck);
  check_domain(c, ck);
  check_cone(c, ck);  // first: the vessel's walls are built from its keys
  check_walls(c, ck);
  check_material(c, ck);
  check_contact(c, ck);
  check_sintering(c, ck);
  check_cohesion(c, ck);
  if (c.output.contact_statistics && c.gas.enabled)
    ck.fail("output.contact_statistics",
            "is not available with [gas]: the coupling advances several DEM steps at a time, "
            "and a contact is observed at every step");
  // Maps of the coupling's voidage on the r-z grid: a [cone] with gas (and a ramp for levels).
  const auto maps = c.output.solid_fraction_maps;
  if ((maps == SolidFractionMaps::end || maps == SolidFractionMaps::ramp_levels) &&
      !(c.cone.enabled && c.gas.enabled))
    ck.fail("output.solid_fraction_maps",
            "\"ramp_levels\" and \"end\" need a [cone] with [gas] (the maps are of the r-z gas "
            "grid's voidage); allowed here: \"none\"");
  if (maps == SolidFractionMaps::ramp_levels && !c.gas.ramp.enabled)
    ck.fail("output.solid_fraction_maps",
            "\"ramp_levels\" needs a [gas.ramp]; allowed without one: \"end\", \"none\"");
  if (c.particles.random && c.particles.random->count == 0)
    ck.fail("particles.random.count",
            "found 0; allowed: >= 1 (remove [particles.random] to insert none)");
  const std::size_t total =
      c.particles.list.size() + (c.particles.random ? c.particles.random->count : 0);
  if (total == 0)
    ck.fail("particles",
            "the case has no particles: give [[particles.list]] entries and/or "
            "[particles.random] with count >= 1");
  check_explicit_particles(c, ck);
  check_random_insertion(c, ck);
  check_periodic_extent(c, ck);
  check_stability(c, ck);
  if (c.gas.enabled) ck.whole_steps(c.gas.start_time, "gas.start_time");
  if (c.gas.enabled) {  // Delta P(t) is sampled every probe interval
    const double rows = std::floor(c.simulation.end_time / c.gas.probe_interval) + 1;
    const double limit = static_cast<double>(results::max_series_rows);
    ck.require(rows <= limit, "gas.probe.interval",
               fmt::format("{} s samples Delta P {:.6g} times over end_time = {} s; allowed: at "
                           "most {:.6g} rows per series (interval >= {:.6g} s)",
                           num(c.gas.probe_interval), rows, num(c.simulation.end_time), limit,
                           c.simulation.end_time / (limit - 1)));
  }
  // Last: the estimate assumes the fields above are valid (snapshots and free disk
  // space are checked when the run starts, knowing its output folder).
  check_resources(c, estimate_resources(c, false), std::numeric_limits<double>::infinity());
}

void validate_case(const Case& c) {
  validate_case_fields(c, nullptr);
}

}  // namespace fbvv::io
