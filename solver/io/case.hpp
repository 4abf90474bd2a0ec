// A validated, typed simulation case: what a TOML case file (docs/case-format.md)
// becomes after loading. Every field is SI. Loading (case_file.hpp) guarantees the
// invariants stated in the comments; code that builds a Case by hand (verification
// cases, tests) calls validate_case() to get the same guarantees.
#pragma once
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "solver/core/cone_geometry.hpp"
#include "solver/core/frustum_surface.hpp"
#include "solver/core/vec.hpp"

namespace fbvv::io {

struct SimulationSettings {
  int dimension = 3;                 ///< 2 = one particle layer in the x–y plane (z frozen), or 3
  double time_step = 1e-6;           ///< dt [s], > 0
  double end_time = 0.0;             ///< [s], > 0
  double output_interval = 0;        ///< [s] between series rows / snapshots; 0 = only the end
  Vec3 gravity = Vec3(0, -9.81, 0);  ///< [m/s^2]
  std::uint64_t seed = 1;            ///< RNG seed for random insertion
  /// Stability rule: dt <= t_contact / min_steps_per_contact, t_contact the duration of
  /// the shortest binary collision the case can have (see docs/case-format.md).
  double min_steps_per_contact = 10.0;
  int threads = 0;  ///< the most OpenMP threads; 0 = OMP default
  /// Use fewer threads while other programs keep the cores busy (results unchanged).
  bool adapt_threads = true;
};

struct Domain {
  Vec3 min = Vec3::Zero();  ///< [m]
  Vec3 max = Vec3::Zero();  ///< [m], max > min in every used dimension
  std::array<bool, 3> periodic{false, false, false};
  /// Faces x_min, x_max, y_min, y_max, z_min, z_max where particles leaving the box are
  /// removed (an escape through any other non-periodic face stops the run).
  std::array<bool, 6> outlets{};
};

/// What a wall is made of: rigid (only the particle deforms), the particles' own
/// material, or its own Young's modulus and Poisson ratio (Hertz–Mindlin and JKR).
enum class WallMaterial { rigid, particles, own };

/// A wall: an infinite plane (particles live on the side `normal` points to) or, with
/// `frustum`, the inside of a cone frustum or cylinder (the [cone] vessel's walls).
struct WallSpec {
  std::string name;
  Vec3 point = Vec3::Zero();     ///< a point on the plane [m]
  Vec3 normal = Vec3::UnitY();   ///< unit normal into the domain
  Vec3 velocity = Vec3::Zero();  ///< rigid translation of the wall [m/s] (shaken walls)
  /// Set: the inside of a frustum or cylinder (point and normal then unused).
  std::optional<FrustumSurface> frustum = std::nullopt;
  WallMaterial material = WallMaterial::rigid;
  double youngs_modulus = std::numeric_limits<double>::infinity();  ///< E_w [Pa] (own)
  double poisson_ratio = 0.3;                                       ///< nu_w (own)
  double friction = -1;  ///< mu of this wall >= 0; < 0: contact.wall_friction (or friction)
  /// Cohesion on this wall's contacts; unset: the law's walls_cohesive.
  std::optional<bool> cohesive = std::nullopt;

  /// Signed distance of x from the wall at t = 0 [m] (> 0 on the particles' side).
  double distance(const Vec3& x) const {
    return frustum ? frustum->nearest(x).distance : (x - point).dot(normal);
  }
};

struct Material {
  double density = 0;          ///< rho_p [kg/m^3] > 0
  double youngs_modulus = 0;   ///< E [Pa] > 0 (needed by Hertz–Mindlin)
  double poisson_ratio = 0.3;  ///< nu in [0, 0.5)
};

/// Which JKR energy the case gives: the surface energy Gamma of each surface (work of
/// adhesion w = 2 Gamma; the printed S2/EDEM force law) or w itself (the printed
/// pull-off force 1.5 pi Gamma R*); see contact::JkrEnergyConvention.
enum class JkrEnergyInput { surface_energy, work_of_adhesion };

/// K21/K37 write `m` without saying which mass: the damping (and the Hooke contact
/// duration) uses either the pair's reduced mass m* (default) or the particle mass.
enum class DampingMass { reduced, particle };

/// Lever arm of the tangential force: the particle radius R_i (Kuwagi K4, the
/// classic benchmarks) or the distance to the contact point R_i - delta/2 (exact
/// angular-momentum conservation).
enum class TorqueArm { radius, contact_point };

struct ContactSettings {
  /// contact.model: a registered contact law (solver/laws/registry.hpp: "linear",
  /// "hertz_mindlin", "jkr"); with [sintering] or [cohesion] "linear" runs the
  /// sintering unit.
  std::string model = "linear";
  // Linear spring–dashpot (Tsuji; Kuwagi K34–K37)
  double normal_stiffness = 0;      ///< k_n [N/m] > 0
  double tangential_stiffness = 0;  ///< k_t [N/m] >= 0 (default 2/7 k_n)
  // Both models
  double restitution = 1.0;            ///< e in (0, 1]
  double tangential_restitution = -1;  ///< e_t for the tangential dashpot; <0 = same as e
  double friction = std::numeric_limits<double>::infinity();  ///< mu >= 0, inf = never slides
  double wall_friction = -1;                                  ///< < 0: same as friction
  DampingMass damping_mass = DampingMass::reduced;
  TorqueArm torque_arm = TorqueArm::radius;
  /// Hertz stability check: approach speed of the reference collision [m/s].
  double reference_impact_velocity = 1.0;
  // JKR (model = jkr; Hertz–Mindlin damping and friction)
  double jkr_energy = 0;  ///< [J/m^2] > 0: Gamma or w, as jkr_energy_input says
  JkrEnergyInput jkr_energy_input = JkrEnergyInput::surface_energy;
  bool walls_cohesive = false;  ///< JKR adhesion on particle–wall contacts too (default: Hertz)
};

/// Solid-bridge sintering (Kuwagi 2000 §2.3.3, Eq. 5-20; defaults: Table 1, Case 1).
/// Needs contact.model = "linear" and material.youngs_modulus (Hertz time, K11-K13).
enum class SinteringRoughness { smooth, three_micro_contacts, nine_micro_contacts, custom };
enum class SinteringMechanism { surface_diffusion, volume_diffusion };
enum class NeckClockMode { paper, exact };

struct SinteringSettings {
  bool enabled = false;
  double start_time = 0.5;             ///< necks form after this time [s], >= 0
  double temperature = 1273.0;         ///< T [K] > 0
  double surface_tension = 1.72;       ///< gamma_s [N/m] > 0
  double lattice_constant = 2.89e-10;  ///< delta [m] > 0
  double tensile_strength = 4.0e6;     ///< sigma_neck [Pa] > 0 (K19)
  double shear_strength = 1.6e7;       ///< tau_neck [Pa] > 0 (K20)
  SinteringMechanism mechanism = SinteringMechanism::surface_diffusion;
  double diffusivity = 0;  ///< D [m^2/s]; 0 = iron's K7 Arrhenius law (surface diffusion)
  SinteringRoughness roughness = SinteringRoughness::smooth;
  int micro_contacts = 1;            ///< n_c >= 1 (custom roughness)
  double curvature_radius = 100e-6;  ///< a [m] > 0 (smooth / custom)
  double grain_radius = 10e-6;       ///< r_g [m] > 0 (three/nine micro-contacts)
  NeckClockMode clock = NeckClockMode::paper;
  bool clock_catch_up = false;                                           ///< K15
  double wall_youngs_modulus = std::numeric_limits<double>::infinity();  ///< [Pa] (inf: rigid)
  double wall_poisson_ratio = 0.28;
};

enum class CohesionModel { none, van_der_waals };

/// Van der Waals cohesion (S2 Table 3 Eq. 5-6, Table 5), with contact.model = "linear"
/// (the sintering unit) or "hertz_mindlin" (the Hertz-Mindlin + vdW unit).
struct CohesionSettings {
  CohesionModel model = CohesionModel::none;
  double hamaker_constant = -1;  ///< H [J] >= 0; < 0: derived from bond_number
  double bond_number = -1;       ///< Bo_g >= 0 (instead of hamaker_constant)
  /// d_ref [m] > 0 of the Bond number; a case file without the key gets the Sauter mean
  /// of a weight-fraction insertion (0 until then: absent).
  double reference_diameter = 0;
  double min_separation = 0.5e-9;  ///< h_min [m] > 0
  double max_separation = 15e-6;   ///< h_max [m] > h_min, finite
  bool walls_cohesive = false;     ///< particle–wall vdW on
};

struct ParticleSpec {
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
  double radius = 0;   ///< [m] > 0
  bool fixed = false;  ///< held in place (packed beds)
};

/// discrete: class fractions by number; weight_fractions: by mass (the sieve analysis of
/// S2 Fig. 3), drawn with number fractions n_i ~ w_i / d_i^3.
enum class SizeDistribution { constant, uniform, gaussian, discrete, weight_fractions };

/// Random insertion: `count` non-overlapping spheres placed in a region with a
/// seeded RNG (deterministic for a given seed).
struct RandomInsertion {
  std::size_t count = 0;
  /// particles.random.mass [kg] (instead of count): the bed's mass; the count is
  /// round(mass / (rho_p pi/6 E[d^3])) over the distribution of the (coarse-grained)
  /// sizes, so a bed keeps its mass whatever the coarse-graining factor. 0 = count given.
  double mass = 0;
  SizeDistribution distribution = SizeDistribution::constant;
  double diameter = 0;      ///< constant: d [m]; gaussian: mean
  double diameter_std = 0;  ///< gaussian standard deviation [m]
  double diameter_min = 0;  ///< uniform / gaussian truncation [m]
  double diameter_max = 0;
  std::vector<double> class_diameters;         ///< discrete, weight_fractions: class diameters [m]
  std::vector<double> class_fractions;         ///< discrete: number fractions, sum 1
  std::vector<double> class_weight_fractions;  ///< weight_fractions: mass fractions, sum 1
  Vec3 region_min = Vec3::Zero();
  Vec3 region_max = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();     ///< mean initial velocity [m/s]
  double velocity_spread = 0;       ///< uniform random component amplitude [m/s]
  std::size_t max_attempts = 1000;  ///< per particle before the insertion fails
};

struct ParticleSettings {
  std::vector<ParticleSpec> list;         ///< explicit particles
  std::optional<RandomInsertion> random;  ///< added after the explicit list
};

/// F_rep of the agglomerate analysis' rebound criterion (Kuwagi 2000 K25-K28 or exact K22).
enum class ReboundMode { paper, exact };
/// When a [cone] run with gas writes r-z solid-fraction maps (sim/solid_fraction_map.hpp):
/// automatic = ramp_levels with a [gas.ramp], else end.
enum class SolidFractionMaps { automatic, ramp_levels, end, none };

struct OutputSettings {
  bool snapshots = false;     ///< write particle snapshots (VTK) at output_interval
  bool energy_series = true;  ///< kinetic energy, momentum vs time
  /// Agglomerate analysis at every output interval (always on with sintering or
  /// cohesion; this forces it on for the other laws).
  bool agglomerates = false;
  ReboundMode agglomerate_rebound = ReboundMode::paper;
  /// Time of the final agglomerate report (size distributions, bed snapshot) [s]:
  /// the first output at or after it; 0 = end_time.
  double agglomerate_report_time = 0;
  /// Per-contact statistics (peak overlap and force, duration, impact and rebound
  /// velocities) of every completed contact: series `contacts` and first_contact_*
  /// metrics. Costs a pass over the contacts per step, so off by default.
  bool contact_statistics = false;
  /// r-z solid-fraction maps of a [cone] run with gas: at the end of each ramp level,
  /// at the end of the run, or none (docs/case-format.md, "[output]").
  SolidFractionMaps solid_fraction_maps = SolidFractionMaps::automatic;
};

/// Two-way coupled gas phase ([gas]; docs/case-format.md, "Gas"): a planar staggered
/// grid over the domain's x-y extent, the uniform or nozzle inlet on the bottom face,
/// a pressure outlet on the top face, walls at the sides. Strings are checked against
/// the allowed values when read; sim/gas_coupling maps them to the solver's enums.
struct GasInletSettings {
  double superficial_velocity = 0;  ///< U over the whole bottom face [m/s] >= 0
  std::vector<int> nozzle_cells;    ///< bottom-face cells of the nozzles; empty = uniform
};

struct GasRampSettings {
  bool enabled = false;
  std::vector<double> levels;  ///< superficial velocities, increasing [m/s]
  double settling_time = 0;    ///< per level, before averaging [s] >= 0
  double window = 0;           ///< averaging window per level [s] > 0
};

struct GasSettings {
  bool enabled = false;
  int cells_x = 0, cells_y = 0;          ///< grid over [domain.min, domain.max] in x and y
  double density = 0;                    ///< rho_g [kg/m^3] > 0
  double viscosity = 0;                  ///< mu [Pa s] > 0
  bool viscous_stress = false;           ///< div(eps tau) (Kuwagi: off)
  bool gravity = false;                  ///< eps rho_g g (Kuwagi: off)
  std::string convection = "upwind";     ///< upwind | central (deferred correction)
  std::string side_walls = "free_slip";  ///< free_slip | no_slip
  std::string drag = "kuwagi";           ///< kuwagi | gidaspow
  double switch_voidage = 0.8;           ///< dense/dilute switch, (0, 1]
  double shape_factor = 1.0;             ///< Gidaspow phi in (0, 1]
  double drag_scale = 1.0;               ///< Gidaspow xi > 0
  /// gas.drag_scale = "from_bond_number": xi = coupling::drag_scale_factor(
  /// cohesion.bond_number) (S2 Fig. 2), evaluated when the coupling is built.
  bool drag_scale_from_bond_number = false;
  /// gas.drag_scale_multiplier c > 0: the drag uses c xi (a calibration of the paper's xi,
  /// e.g. for a packing denser than the paper's; docs/decisions.md, "The cone's initial
  /// bed"). 1 = the paper's xi.
  double drag_scale_multiplier = 1.0;
  std::string pressure_force = "k30_effective_buoyancy";  ///< | resolved_gradient | none
  std::string mapping = "cell_centre";                    ///< | cloud_in_cell
  std::string voidage_conversion = "hoomans";             ///< 2D: hoomans | layer
  double depth = 0;       ///< particle layer / slab thickness [m]; 0 = mean diameter (2D)
  int dem_substeps = 10;  ///< DEM steps per gas step, >= 1
  /// The gas is switched on at this time [s] (0 <= start < end_time, whole DEM steps):
  /// before it the particles settle alone (no drag), as a bed poured into still air
  /// that has deaerated; the ramp and the Delta P series start with the gas.
  double start_time = 0;
  int max_iterations = 50;  ///< SIMPLEC iterations per gas step, >= 1
  double tolerance = 1e-6;  ///< momentum and mass residuals, > 0
  GasInletSettings inlet;
  GasRampSettings ramp;  ///< stepped ramp up and down instead of the constant inlet
  double probe_low = 0;  ///< pressure-drop probe heights [m] within the domain
  double probe_high = 0;
  double probe_interval = 1e-3;  ///< [s] between rows of the Delta P(t) series, > 0
};

/// Which coarse-grained cohesion ([coarse_graining] cohesion): the parcels' attraction is
/// l^2 times the real particles' (keeps the bulk tensile strength; the parcel Bond number
/// is Bo_g / l) or l^3 times (keeps the parcel Bond number at Bo_g; the tensile strength
/// grows as l). docs/decisions.md, "Coarse graining".
enum class CoarseCohesion { tensile_strength, bond_number };

/// Coarse graining ([coarse_graining]; docs/decisions.md, "Coarse graining"): each DEM
/// parcel stands for l^3 real particles in a sphere l times their diameter. The loader
/// scales the insertion's diameters by l (the case file gives the real ones) and the
/// linear law's stiffnesses by l; the drag uses the real diameter d = D/l, and the
/// cohesion is scaled as `cohesion` says.
struct CoarseGraining {
  double factor = 1.0;  ///< l >= 1
  CoarseCohesion cohesion = CoarseCohesion::tensile_strength;
  /// The cohesive force of a parcel pair over the real pair's at the same gap (l^2 or l^3).
  double cohesion_factor() const {
    return cohesion == CoarseCohesion::tensile_strength ? factor * factor
                                                        : factor * factor * factor;
  }
};

/// The conical vessel ([cone]; docs/case-format.md, "Cone"): its walls (distributor
/// plane, frustum, cylinder, optional lid) are added to the DEM, and a coupled gas phase
/// runs on an axisymmetric r-z grid masked to it.
struct ConeVessel {
  bool enabled = false;
  ConeGeometry geometry;
  /// true: a lid closes the column top; false: particles that reach it leave (exit).
  bool lid = false;
  /// The particle domain: the full cone (360) or a sector of this angle [deg] between
  /// two frictionless planes through the axis.
  double sector_angle_deg = 360;
  double wall_friction = -1;   ///< particle-vessel friction; < 0: contact.wall_friction
  bool wall_cohesive = false;  ///< van der Waals on particle-vessel contacts (S2: off)
};

struct Case {
  std::string name;
  std::string source_path;    ///< file it came from ("" if built in code)
  std::string source_sha256;  ///< hash of the file bytes
  SimulationSettings simulation;
  Domain domain;
  std::vector<WallSpec> walls;
  Material material;
  ContactSettings contact;
  SinteringSettings sintering;
  CohesionSettings cohesion;
  ParticleSettings particles;
  OutputSettings output;
  GasSettings gas;
  ConeVessel cone;
  CoarseGraining coarse_graining;
};

}  // namespace fbvv::io
