// The TOML case-file loader (docs/case-format.md): TOML -> Case, with every key
// checked for type and presence, unknown keys reported, then validate_case's
// physical and stability checks with file lines.
#include "solver/io/case_file.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <numeric>
#include <sstream>

#include "common/error.hpp"
#include "results/results.hpp"
#include "solver/core/constants.hpp"
#include "solver/io/case_validation.hpp"
#include "solver/io/coarse_graining_section.hpp"
#include "solver/io/cone_section.hpp"
#include "solver/io/gas_section.hpp"
#include "solver/io/size_distribution.hpp"
#include "solver/io/toml_reader.hpp"
#include "solver/laws/registry.hpp"
#include "toml_input/hardened_toml.hpp"

namespace fbvv::io {
namespace {

/// [x, y, z]; 2D cases may also write [x, y] (z = 0).
std::optional<Vec3> read_vec(TableReader& t, std::string_view key, int dimension) {
  const TomlValue* v = t.find(key);
  if (v == nullptr) return std::nullopt;
  const std::string full = t.key_path(key);
  const std::string shape = dimension == 2 ? "an array of 3 numbers [x, y, z] or, in 2D, [x, y]"
                                           : "an array of 3 numbers [x, y, z]";
  if (!v->is_array()) t.fail_at(*v, full, "expected " + shape + ", found " + describe_value(*v));
  const auto& a = v->as_array();
  if (!(a.size() == 3 || (dimension == 2 && a.size() == 2)))
    t.fail_at(*v, full, fmt::format("has {} element(s); expected {}", a.size(), shape));
  Vec3 out = Vec3::Zero();
  for (std::size_t i = 0; i < a.size(); ++i)
    out[static_cast<int>(i)] =
        t.to_number(a[i], fmt::format("{}[{}]", full, i), Infinity::forbidden);
  return out;
}

Vec3 required_vec(TableReader& t, std::string_view key, int dimension, std::string_view meaning) {
  const auto v = read_vec(t, key, dimension);
  if (!v) t.missing(key, meaning);
  return *v;
}

/// Angular velocity: [wx, wy, wz]; in 2D also a single number, the spin about z.
std::optional<Vec3> read_angular_velocity(TableReader& t, std::string_view key, int dimension) {
  const TomlValue* v = t.find(key);
  if (v == nullptr) return std::nullopt;
  if (dimension == 2 && (v->is_integer() || v->is_floating()))
    return Vec3(0, 0, t.to_number(*v, t.key_path(key), Infinity::forbidden));
  if (!v->is_array() || v->as_array().size() != 3)
    t.fail_at(*v, t.key_path(key),
              fmt::format("expected an array of 3 numbers [wx, wy, wz] [rad/s]{}, found {}",
                          dimension == 2 ? " or, in 2D, one number (the spin about z)" : "",
                          describe_value(*v)));
  return read_vec(t, key, 3);
}

/// A count or similar: an integer >= minimum.
std::optional<std::int64_t> read_integer_at_least(TableReader& t, std::string_view key,
                                                  std::int64_t minimum, std::string_view what) {
  const auto n = t.integer(key);
  if (n && *n < minimum) t.fail(key, fmt::format("found {}; allowed: {} >= {}", *n, what, minimum));
  return n;
}

int read_dimension(TableReader& sim) {
  const auto d = sim.integer("dimension");
  if (!d) return 3;
  if (*d != 2 && *d != 3)
    sim.fail("dimension",
             fmt::format("found {}; allowed: 2 (one particle layer in the x-y plane) or 3", *d));
  return static_cast<int>(*d);
}

SimulationSettings read_simulation(TableReader t) {
  SimulationSettings s;
  s.dimension = read_dimension(t);
  s.time_step = t.required_number("time_step", "the DEM time step dt [s]");
  s.end_time = t.required_number("end_time", "the simulated time [s]");
  s.output_interval = t.number("output_interval").value_or(s.output_interval);
  if (auto g = read_vec(t, "gravity", s.dimension)) s.gravity = *g;
  if (auto seed = read_integer_at_least(t, "seed", 0, "a seed"))
    s.seed = static_cast<std::uint64_t>(*seed);
  s.min_steps_per_contact = t.number("min_steps_per_contact").value_or(s.min_steps_per_contact);
  if (auto n = read_integer_at_least(t, "threads", 0, "a thread count")) {
    if (*n > 4096) t.fail("threads", fmt::format("found {}; allowed: 0 .. 4096", *n));
    s.threads = static_cast<int>(*n);
  }
  s.adapt_threads = t.boolean("adapt_threads").value_or(s.adapt_threads);

  t.finish();
  return s;
}

Domain read_domain(TableReader t, int dimension) {
  Domain d;
  d.min = required_vec(t, "min", dimension, "the domain's lower corner [m]");
  d.max = required_vec(t, "max", dimension, "the domain's upper corner [m]");
  if (auto p = t.boolean_array("periodic")) {
    if (!(p->size() == 3 || (dimension == 2 && p->size() == 2)))
      t.fail("periodic", fmt::format("has {} element(s); expected 3 booleans [x, y, z]{}",
                                     p->size(), dimension == 2 ? " or, in 2D, [x, y]" : ""));
    for (std::size_t k = 0; k < p->size(); ++k) d.periodic[k] = (*p)[k];
  }
  if (const TomlValue* v = t.find("outlets")) {
    static const std::vector<std::string> kFaces = {"x_min", "x_max", "y_min",
                                                    "y_max", "z_min", "z_max"};
    const std::string allowed =
        dimension == 2 ? "\"x_min\", \"x_max\", \"y_min\", \"y_max\""
                       : "\"x_min\", \"x_max\", \"y_min\", \"y_max\", \"z_min\", \"z_max\"";
    if (!v->is_array())
      t.fail("outlets", fmt::format("expected an array of face names ({})", allowed));
    const auto& a = v->as_array();
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string key = fmt::format("{}[{}]", t.key_path("outlets"), i);
      const auto at = a[i].is_string()
                          ? std::find(kFaces.begin(), kFaces.end(), a[i].as_string().str)
                          : kFaces.end();
      const auto face = static_cast<std::size_t>(at - kFaces.begin());
      if (at == kFaces.end() || (dimension == 2 && face >= 4))
        t.fail_at(a[i], key,
                  fmt::format("not a face of the {}D domain box; allowed: {}", dimension, allowed));
      if (d.periodic[face / 2])
        t.fail_at(a[i], key,
                  fmt::format("{} is a face of a periodic direction (domain.periodic): particles "
                              "crossing it re-enter on the other side",
                              kFaces[face]));
      d.outlets[face] = true;
    }
  }
  t.finish();
  return d;
}

/// The wall's material: rigid (default), "particles", or its own youngs_modulus
/// (and poisson_ratio). The keys of the other choices are errors.
void read_wall_material(TableReader& t, WallSpec& w) {
  const std::string m = t.choice("material", {"rigid", "particles", "own"}, "rigid");
  w.material = m == "rigid"       ? WallMaterial::rigid
               : m == "particles" ? WallMaterial::particles
                                  : WallMaterial::own;
  if (w.material != WallMaterial::own) {
    const std::string reason = fmt::format(
        "it belongs to a wall of its own material (material = \"own\"); this wall is "
        "\"{}\"",
        m);
    for (const char* k : {"youngs_modulus", "poisson_ratio"}) t.forbid(k, reason);
    return;
  }
  w.youngs_modulus =
      t.required_number("youngs_modulus", "the wall's Young's modulus [Pa]", Infinity::allowed);
  w.poisson_ratio = t.number("poisson_ratio").value_or(w.poisson_ratio);
}

std::vector<WallSpec> read_walls(TableReader& root, int dimension) {
  std::vector<WallSpec> walls;
  auto entries = root.table_array("walls");
  for (std::size_t i = 0; i < entries.size(); ++i) {
    auto& t = entries[i];
    WallSpec w;
    w.name = t.string("name").value_or(fmt::format("wall_{}", i));
    w.point = required_vec(t, "point", dimension, "a point on the plane [m]");
    w.normal = required_vec(t, "normal", dimension, "the normal pointing into the domain");
    const double len = w.normal.norm();
    if (!(len > 0))
      t.fail("normal",
             fmt::format("{} is the zero vector; give the direction pointing into the "
                         "domain (it is normalised)",
                         fmt::format("[{}, {}, {}]", w.normal[0], w.normal[1], w.normal[2])));
    w.normal /= len;
    if (auto v = read_vec(t, "velocity", dimension)) w.velocity = *v;
    read_wall_material(t, w);
    if (auto mu = t.number("friction")) {
      if (!(*mu >= 0))
        t.fail("friction", fmt::format("found {:.6g}; allowed: a friction coefficient >= 0 "
                                       "(omit it for contact.wall_friction)",
                                       *mu));
      w.friction = *mu;
    }
    if (auto coh = t.boolean("cohesive")) w.cohesive = *coh;
    t.finish();
    walls.push_back(std::move(w));
  }
  return walls;
}

ContactSettings read_contact(TableReader t) {
  ContactSettings c;
  c.model = t.choice("model", laws::contact_model_names(), "linear");
  laws::read_contact_law_keys(c.model, t, c);  // the law's own keys; the others' refused
  c.restitution = t.required_number("restitution", "the coefficient of restitution e, 0 < e <= 1");
  c.friction =
      t.required_number("friction", "the friction coefficient mu >= 0, or inf", Infinity::allowed);
  if (auto wf = t.number("wall_friction", Infinity::allowed)) {
    if (*wf < 0)
      t.fail("wall_friction",
             fmt::format("found {:.6g}; allowed: mu >= 0 or inf (leave unset for the value of "
                         "friction)",
                         *wf));
    c.wall_friction = *wf;
  }
  const std::string arm = t.choice("torque_arm", {"radius", "contact_point"}, "radius");
  c.torque_arm = arm == "radius" ? TorqueArm::radius : TorqueArm::contact_point;
  t.finish();
  return c;
}

Material read_material(TableReader t, const std::string& model) {
  Material m;
  m.density = t.required_number("density", "the particle density [kg/m^3]");
  if (auto e = t.number("youngs_modulus")) {
    m.youngs_modulus = *e;
  } else if (laws::needs_youngs_modulus(model)) {
    t.missing("youngs_modulus",
              fmt::format("Young's modulus E [Pa], needed by contact.model = \"{}\"", model));
  }
  m.poisson_ratio = t.number("poisson_ratio").value_or(m.poisson_ratio);
  t.finish();
  return m;
}

ParticleSpec read_particle(TableReader& t, int dimension) {
  ParticleSpec p;
  p.position = required_vec(t, "position", dimension, "the centre [m]");
  if (auto v = read_vec(t, "velocity", dimension)) p.velocity = *v;
  if (auto w = read_angular_velocity(t, "angular_velocity", dimension)) p.angular_velocity = *w;
  const auto radius = t.number("radius");
  const auto diameter = t.number("diameter");
  if (radius && diameter)
    t.fail("diameter", "both radius and diameter are given; give exactly one");
  if (!radius && !diameter) t.missing("radius", "the particle size: give radius or diameter [m]");
  p.radius = radius ? *radius : 0.5 * *diameter;
  if (diameter)  // checks of the radius then point at the diameter the file gave
    t.sources().record(t.key_path("radius"), t.find("diameter"), t.key_path("diameter"));
  p.fixed = t.boolean("fixed").value_or(false);
  t.finish();
  return p;
}

/// particles.random.mass -> count, with the mean mass of one (coarse-grained) particle.
void count_from_mass(Case& c) {
  if (!c.particles.random || c.particles.random->mass <= 0) return;
  RandomInsertion& r = *c.particles.random;
  const double mean_mass = c.material.density * constants::pi / 6.0 * diameter_moment(r, 3);
  const double n = std::round(r.mass / mean_mass);
  if (!(n >= 1) || n > 1e9)
    throw InputError(
        fmt::format("particles.random.mass = {:.6g} kg is {:.6g} particles of mean mass {:.6g} kg; "
                    "allowed: a mass of 1 .. 1e9 particles",
                    r.mass, r.mass / mean_mass, mean_mass));
  r.count = static_cast<std::size_t>(n);
}

const std::vector<std::string> kDistributions = {"constant", "uniform", "gaussian", "discrete",
                                                 "weight_fractions"};

RandomInsertion read_random(TableReader t, const Domain& domain, int dimension) {
  RandomInsertion r;
  const auto count = read_integer_at_least(t, "count", 1, "the number of particles");
  if (const auto mass = t.number("mass")) {
    if (count) t.fail("mass", "both count and mass are given; give exactly one");
    if (dimension != 3)
      t.fail("mass", "a bed's mass sets its particle count in 3D only; give count");
    if (!(*mass > 0))
      t.fail("mass", fmt::format("found {}; allowed: the bed mass > 0 [kg]", *mass));
    r.mass = *mass;
  } else if (!count) {
    t.missing("count", "the number of particles to insert (or mass, the bed's mass [kg])");
  } else {
    r.count = static_cast<std::size_t>(*count);
  }
  const std::string dist = t.choice("distribution", kDistributions, "constant");
  r.distribution = dist == "constant"   ? SizeDistribution::constant
                   : dist == "uniform"  ? SizeDistribution::uniform
                   : dist == "gaussian" ? SizeDistribution::gaussian
                   : dist == "discrete" ? SizeDistribution::discrete
                                        : SizeDistribution::weight_fractions;
  const std::string not_used = fmt::format("distribution = \"{}\" does not use it", dist);
  auto forbid_all = [&](std::initializer_list<const char*> keys) {
    for (const char* k : keys) t.forbid(k, not_used);
  };
  switch (r.distribution) {
    case SizeDistribution::constant:
      r.diameter = t.required_number("diameter", "the particle diameter [m]");
      forbid_all({"diameter_std", "diameter_min", "diameter_max", "class_diameters",
                  "class_fractions", "class_weight_fractions"});
      break;
    case SizeDistribution::uniform:
      r.diameter_min = t.required_number("diameter_min", "the smallest diameter [m]");
      r.diameter_max = t.required_number("diameter_max", "the largest diameter [m]");
      forbid_all({"diameter", "diameter_std", "class_diameters", "class_fractions",
                  "class_weight_fractions"});
      break;
    case SizeDistribution::gaussian: {
      r.diameter = t.required_number("diameter", "the mean diameter [m]");
      r.diameter_std = t.required_number("diameter_std", "the standard deviation [m]");
      const auto lo = t.number("diameter_min");
      const auto hi = t.number("diameter_max");
      r.diameter_min = lo ? *lo : r.diameter - 3 * r.diameter_std;
      r.diameter_max = hi ? *hi : r.diameter + 3 * r.diameter_std;
      if (!lo && r.diameter_std > 0 && !(r.diameter_min > 0))
        t.missing("diameter_min",
                  fmt::format("the default truncation diameter - 3 diameter_std = {:.6g} m is not "
                              "positive: give diameter_min > 0 [m]",
                              r.diameter_min));
      forbid_all({"class_diameters", "class_fractions", "class_weight_fractions"});
      break;
    }
    case SizeDistribution::discrete:
    case SizeDistribution::weight_fractions: {
      const bool by_weight = r.distribution == SizeDistribution::weight_fractions;
      const char* fractions_key = by_weight ? "class_weight_fractions" : "class_fractions";
      const auto d = t.number_array("class_diameters");
      if (!d) t.missing("class_diameters", "the diameter of each size class [m]");
      const auto f = t.number_array(fractions_key);
      if (!f)
        t.missing(fractions_key, by_weight ? "the mass (weight) fraction of each size class (sum 1)"
                                           : "the number fraction of each size class (sum 1)");
      r.class_diameters = *d;
      (by_weight ? r.class_weight_fractions : r.class_fractions) = *f;
      forbid_all({"diameter", "diameter_std", "diameter_min", "diameter_max",
                  by_weight ? "class_fractions" : "class_weight_fractions"});
      break;
    }
  }
  r.region_min = read_vec(t, "region_min", dimension).value_or(domain.min);
  r.region_max = read_vec(t, "region_max", dimension).value_or(domain.max);
  if (auto v = read_vec(t, "velocity", dimension)) r.velocity = *v;
  r.velocity_spread = t.number("velocity_spread").value_or(0.0);
  if (auto n = read_integer_at_least(t, "max_attempts", 1, "attempts per particle"))
    r.max_attempts = static_cast<std::size_t>(*n);
  t.finish();
  return r;
}

ParticleSettings read_particles(TableReader t, const Domain& domain, int dimension) {
  ParticleSettings p;
  for (auto& entry : t.table_array("list")) p.list.push_back(read_particle(entry, dimension));
  if (auto r = t.table("random")) p.random = read_random(*r, domain, dimension);
  if (p.list.empty() && !p.random)
    t.fail("list",
           "[particles] defines no particles: give [[particles.list]] entries and/or a "
           "[particles.random] table");
  t.finish();
  return p;
}

SinteringSettings read_sintering(TableReader t) {
  SinteringSettings s;
  s.enabled = t.boolean("enabled").value_or(true);
  s.start_time = t.number("start_time", Infinity::allowed).value_or(s.start_time);
  s.temperature = t.number("temperature").value_or(s.temperature);
  s.surface_tension = t.number("surface_tension").value_or(s.surface_tension);
  s.lattice_constant = t.number("lattice_constant").value_or(s.lattice_constant);
  s.tensile_strength = t.number("tensile_strength").value_or(s.tensile_strength);
  s.shear_strength = t.number("shear_strength").value_or(s.shear_strength);
  const std::string mech =
      t.choice("mechanism", {"surface_diffusion", "volume_diffusion"}, "surface_diffusion");
  s.mechanism = mech == "surface_diffusion" ? SinteringMechanism::surface_diffusion
                                            : SinteringMechanism::volume_diffusion;
  if (auto d = t.number("diffusivity")) {
    s.diffusivity = *d;
  } else if (s.mechanism == SinteringMechanism::volume_diffusion) {
    t.missing("diffusivity",
              "the volume diffusivity D_v [m^2/s] (iron's K7 law is a surface diffusivity)");
  }
  const std::string rough = t.choice(
      "roughness", {"smooth", "three_micro_contacts", "nine_micro_contacts", "custom"}, "smooth");
  s.roughness = rough == "smooth"                 ? SinteringRoughness::smooth
                : rough == "three_micro_contacts" ? SinteringRoughness::three_micro_contacts
                : rough == "nine_micro_contacts"  ? SinteringRoughness::nine_micro_contacts
                                                  : SinteringRoughness::custom;
  const std::string why = fmt::format("roughness = \"{}\" does not use it", rough);
  if (s.roughness == SinteringRoughness::custom) {
    const auto nc = read_integer_at_least(t, "micro_contacts", 1, "micro-contacts n_c");
    if (!nc) t.missing("micro_contacts", "the number of micro-contacts n_c >= 1");
    s.micro_contacts = static_cast<int>(std::min<std::int64_t>(*nc, 1000000));
    s.curvature_radius =
        t.required_number("curvature_radius", "the micro-contact curvature radius a [m]");
    t.forbid("grain_radius", why);
  } else if (s.roughness == SinteringRoughness::smooth) {
    s.curvature_radius = t.number("curvature_radius").value_or(s.curvature_radius);
    t.forbid("micro_contacts", why);
    t.forbid("grain_radius", why);
  } else {
    s.grain_radius = t.number("grain_radius").value_or(s.grain_radius);
    t.forbid("micro_contacts", why);
    t.forbid("curvature_radius", why + " (a = grain_radius)");
  }
  const std::string clock = t.choice("clock", {"paper", "exact"}, "paper");
  s.clock = clock == "paper" ? NeckClockMode::paper : NeckClockMode::exact;
  s.clock_catch_up = t.boolean("k15_catch_up").value_or(false);
  s.wall_youngs_modulus =
      t.number("wall_youngs_modulus", Infinity::allowed).value_or(s.wall_youngs_modulus);
  s.wall_poisson_ratio = t.number("wall_poisson_ratio").value_or(s.wall_poisson_ratio);
  t.finish();
  return s;
}

CohesionSettings read_cohesion(TableReader t) {
  CohesionSettings c;
  const std::string model = t.choice("model", {"none", "van_der_waals"}, "none");
  c.model = model == "none" ? CohesionModel::none : CohesionModel::van_der_waals;
  if (c.model == CohesionModel::none) {
    for (const char* k : {"hamaker_constant", "bond_number", "reference_diameter", "h_min", "h_max",
                          "walls_cohesive"})
      t.forbid(k, "cohesion.model = \"none\" does not use it");
    t.finish();
    return c;
  }
  const auto h = t.number("hamaker_constant");
  const auto bo = t.number("bond_number");
  if (h && bo)
    t.fail("bond_number", "both hamaker_constant and bond_number are given; give exactly one");
  if (!h && !bo)
    t.missing("hamaker_constant",
              "the Hamaker constant H [J], or bond_number with reference_diameter");
  if (h) {
    if (*h < 0) t.fail("hamaker_constant", fmt::format("found {:.6g}; allowed: H >= 0 [J]", *h));
    c.hamaker_constant = *h;
    t.forbid("reference_diameter", "it belongs to bond_number");
  } else {
    c.bond_number = *bo;
    // Absent: the Sauter mean of a weight-fraction insertion, set once [particles] is
    // read (default_bond_reference_diameter); otherwise the key is required.
    if (const auto d = t.number("reference_diameter")) {
      if (!(*d > 0))
        t.fail("reference_diameter",
               fmt::format("found {:.6g}; allowed: the diameter d_ref > 0 [m] of the granular "
                           "Bond number",
                           *d));
      c.reference_diameter = *d;
    }
  }
  c.min_separation = t.number("h_min").value_or(c.min_separation);
  c.max_separation = t.number("h_max").value_or(c.max_separation);
  c.walls_cohesive = t.boolean("walls_cohesive").value_or(false);
  t.finish();
  return c;
}

/// cohesion.reference_diameter absent with bond_number: the Sauter mean d32 of a
/// weight-fraction insertion (S2 defines Bo_g for the Sauter-mean particle), written
/// into the Case so that it shows the value used. A malformed table is left to the
/// validation, which names its key; without such an insertion the validation reports
/// reference_diameter as required.
void default_bond_reference_diameter(Case& c) {
  auto& h = c.cohesion;
  const auto& r = c.particles.random;
  if (h.model == CohesionModel::none || h.bond_number < 0 || h.reference_diameter > 0) return;
  if (!r || r->distribution != SizeDistribution::weight_fractions) return;
  const auto& d = r->class_diameters;
  const auto& w = r->class_weight_fractions;
  bool usable = !d.empty() && d.size() == w.size();
  for (std::size_t i = 0; usable && i < d.size(); ++i)
    usable = std::isfinite(d[i]) && d[i] > 0 && std::isfinite(w[i]) && w[i] >= 0;
  if (usable && std::abs(std::accumulate(w.begin(), w.end(), 0.0) - 1.0) <= 1e-9)
    h.reference_diameter = sauter_mean_diameter(*r);
}

OutputSettings read_output(TableReader t) {
  OutputSettings o;
  o.snapshots = t.boolean("snapshots").value_or(o.snapshots);
  o.energy_series = t.boolean("energy_series").value_or(o.energy_series);
  o.agglomerates = t.boolean("agglomerates").value_or(o.agglomerates);
  const std::string rebound = t.choice("agglomerate_rebound", {"paper", "exact"}, "paper");
  o.agglomerate_rebound = rebound == "paper" ? ReboundMode::paper : ReboundMode::exact;
  o.agglomerate_report_time = t.number("agglomerate_report_time").value_or(0.0);
  o.contact_statistics = t.boolean("contact_statistics").value_or(o.contact_statistics);
  // Absent: automatic (the levels of a ramp, else the end; docs/case-format.md).
  const std::string maps = t.choice("solid_fraction_maps", {"ramp_levels", "end", "none"}, "");
  o.solid_fraction_maps = maps == "ramp_levels" ? SolidFractionMaps::ramp_levels
                          : maps == "end"       ? SolidFractionMaps::end
                          : maps == "none"      ? SolidFractionMaps::none
                                                : SolidFractionMaps::automatic;
  if (!(o.agglomerate_report_time >= 0))
    t.fail("agglomerate_report_time", "allowed: a time >= 0 [s] (0 = end_time)");
  t.finish();
  return o;
}

Case load(const std::string& text, const std::string& origin) {
  const TomlValue doc = parse_toml(text, origin);
  SourceMap sources(origin);
  TableReader root(doc, "", sources);
  Case c;
  c.name = root.required_string("name", "the case name, used to label its results");
  if (c.name.empty()) root.fail("name", "is empty; give the case a name");
  c.simulation = read_simulation(root.required_table("simulation", "time step, end time, ..."));
  const int dim = c.simulation.dimension;
  c.domain = read_domain(root.required_table("domain", "the box holding the particles"), dim);
  c.walls = read_walls(root, dim);
  if (auto cone = root.table("cone")) {
    c.cone = read_cone(*cone);
    // The vessel's walls follow the case's own; an open column top is an outlet.
    for (auto& w : vessel_walls(c.cone)) c.walls.push_back(std::move(w));
    if (!c.cone.lid) c.domain.outlets[3] = true;
  }
  c.contact = read_contact(root.required_table("contact", "the contact law and its constants"));
  c.material =
      read_material(root.required_table("material", "the particle material"), c.contact.model);
  if (auto st = root.table("sintering")) c.sintering = read_sintering(*st);
  if (auto ct = root.table("cohesion")) c.cohesion = read_cohesion(*ct);
  c.particles = read_particles(
      root.required_table("particles", "[[particles.list]] entries and/or [particles.random]"),
      c.domain, dim);
  default_bond_reference_diameter(c);  // from the real sizes, before coarse graining
  if (auto cg = root.table("coarse_graining")) {
    c.coarse_graining = read_coarse_graining(*cg);
    apply_coarse_graining(c);
  }
  count_from_mass(c);  // of the parcels: after coarse graining
  if (auto out = root.table("output")) c.output = read_output(*out);
  if (auto gas = root.table("gas")) c.gas = read_gas(*gas, c);
  root.finish();
  c.source_sha256 = sha256_hex(text);
  validate_case_fields(c, &sources);
  return c;
}

}  // namespace

Case load_case_file(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  const std::string shown = path.string();
  std::error_code ec;
  Case c = load(toml_input::read_input_file(path, "case file"), shown);
  c.source_path = fs::absolute(path, ec).lexically_normal().string();
  if (ec) c.source_path = shown;
  return c;
}

Case load_case_string(const std::string& toml_text, const std::string& origin) {
  return load(toml_text, origin);
}

}  // namespace fbvv::io
