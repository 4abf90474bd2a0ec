// Unit tests: agglomerate analysis of a DEM instant (solver/sim/agglomerate_snapshot.hpp;
// Kuwagi 2000 §2.3.4, K21-K28, Tables 2-3) and its output in `fbvv run`
// (solver/sim/run_case.cpp: the "agglomerates" series, final metrics, Fig. 8
// distributions, the VTK label).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "solver/core/constants.hpp"
#include "solver/io/case_file.hpp"
#include "solver/sim/agglomerate_snapshot.hpp"
#include "solver/sim/build_system.hpp"
#include "solver/sim/run_case.hpp"

namespace fbvv::sim {
namespace {

constexpr double kRadius = 100e-6;  // Kuwagi's particle radius [m]
constexpr double kDensity = 7800;   // steel [kg/m^3]
constexpr double kStiffness = 800;  // Kuwagi's softened k [N/m]
constexpr double kPush = 2e-6;      // load pressing the static contacts [N]
constexpr double kStart = 0.05;     // sintering start [s]

contact::LinearSpringDashpotParams spring() {
  contact::LinearSpringDashpotParams p;
  p.normal_stiffness = kStiffness;
  p.tangential_stiffness = 2.0 / 7.0 * kStiffness;
  p.restitution = 0.5;
  p.tangential_restitution = 0.5;
  p.friction = 0.3;
  return p;
}

dem::ContactLaws sintering_laws() {
  contact::SolidBridgeParams b;  // Kuwagi Table 1: 1273 K, smooth, sigma = 4 MPa
  b.sintering_start_time = kStart;
  return dem::SinteringLaws{contact::SinteringLinear(b, spring(), contact::BridgePartner::particle),
                            contact::SinteringLinear(b, spring(), contact::BridgePartner::wall)};
}

/// Independent K5 + K7 (gamma-Fe) neck radius after neck time t [s] at 1273 K, smooth
/// surface (a = 100 um): x = (56 gamma_s delta^4 D_s a^3 t / (k_B T))^{1/7}.
double kuczynski_reference(double t) {
  const double temp = 1273.0;
  const double d_s = 5.2e-2 * std::exp(-2.21e5 / (constants::gas_constant * temp));
  const double c =
      56.0 * 1.72 * std::pow(2.89e-10, 4) * d_s * std::pow(100e-6, 3) / (1.38e-23 * temp);
  return std::pow(c * t, 1.0 / 7.0);
}

double particle_mass() {
  return kDensity * 4.0 / 3.0 * constants::pi * std::pow(kRadius, 3);
}

/// Nine particles, no gravity, a floor at y = 0:
///   0-1-2  a chain pressed end to end by kPush (static, touching from t = 0);
///   3-4    a pressed pair;   5 alone;   6 pressed on the floor;
///   7-8    approaching at 10 mm/s, touching 3 us before the snapshot at t = 0.06 s.
struct Scene {
  dem::DemSystem sys;
  dem::ContactLaws laws;
};

Scene build_scene() {
  dem::ParticleStore p;
  const double delta = kPush / kStiffness;  // equilibrium overlap [m]
  const double pitch = 2 * kRadius - delta;
  const double y = 5e-3, z = 5e-3;
  for (int k = 0; k < 3; ++k)
    p.add(Vec3(1e-3 + k * pitch, y, z), Vec3::Zero(), Vec3::Zero(), kRadius, kDensity, false);
  p.add(Vec3(3e-3, y, z), Vec3::Zero(), Vec3::Zero(), kRadius, kDensity, false);
  p.add(Vec3(3e-3 + pitch, y, z), Vec3::Zero(), Vec3::Zero(), kRadius, kDensity, false);
  p.add(Vec3(5e-3, y, z), Vec3::Zero(), Vec3::Zero(), kRadius, kDensity, false);
  p.add(Vec3(7e-3, kRadius - delta, z), Vec3::Zero(), Vec3::Zero(), kRadius, kDensity, false);
  const double v = 5e-3;               // each, toward the other [m/s]
  const double t_touch = 0.06 - 3e-6;  // [s]
  const double gap = 2 * v * t_touch;  // free flight until then (no force acts)
  const double half = kRadius + 0.5 * gap;
  p.add(Vec3(8e-3 - half, y, z), Vec3(v, 0, 0), Vec3::Zero(), kRadius, kDensity, false);
  p.add(Vec3(8e-3 + half, y, z), Vec3(-v, 0, 0), Vec3::Zero(), kRadius, kDensity, false);
  p.external_force[0] = Vec3(kPush, 0, 0);
  p.external_force[2] = Vec3(-kPush, 0, 0);
  p.external_force[3] = Vec3(kPush, 0, 0);
  p.external_force[4] = Vec3(-kPush, 0, 0);
  p.external_force[6] = Vec3(0, -kPush, 0);
  dem::DemSettings s;
  s.dimension = 3;
  s.time_step = 1e-6;
  s.box.min = Vec3::Zero();
  s.box.max = Vec3(1e-2, 1e-2, 1e-2);
  std::vector<dem::Wall> walls{{"floor", Vec3::Zero(), Vec3::UnitY(), Vec3::Zero()}};
  dem::ContactLaws laws = sintering_laws();
  return {dem::DemSystem(p, walls, laws, s), laws};
}

const SnapshotContact* find_pair(const AgglomerateSnapshot& a, std::size_t i, std::size_t j) {
  for (const auto& c : a.contacts)
    if (c.i == i && c.j == j) return &c;
  return nullptr;
}

TEST(AgglomerateSnapshot, BeforeTheSinteringStartThereAreOnlyPhysicalContacts) {
  Scene sc = build_scene();
  sc.sys.advance(40000);  // t = 0.04 s < start
  const AgglomerateSnapshot a = analyse_agglomerate_snapshot(sc.sys, sc.laws);
  EXPECT_EQ(a.analysis.contact_points.total, 3u);  // 0-1, 1-2, 3-4 (7-8 still apart)
  EXPECT_EQ(a.analysis.contact_points.sintered, 0u);
  EXPECT_EQ(a.analysis.contact_points.physical_only, 3u);
  EXPECT_EQ(a.analysis.true_agglomerates.agglomerate_count, 0u);
  EXPECT_EQ(a.analysis.superficial_agglomerates.agglomerate_count, 2u);
  EXPECT_EQ(a.wall_contact_total, 1u);
  EXPECT_EQ(a.wall_contact_sintered, 0u);
  EXPECT_EQ(a.wall_attached_particles, 0u);
}

TEST(AgglomerateSnapshot, KnownAgglomeratesCountsLoadsAndNeckAreas) {
  Scene sc = build_scene();
  sc.sys.advance(60000);  // t = 0.06 s: static necks 10 ms old, 7-8 in a fresh collision
  for (auto method : {analysis::ReboundMethod::paper, analysis::ReboundMethod::exact}) {
    SCOPED_TRACE(method == analysis::ReboundMethod::paper ? "paper" : "exact");
    AgglomerateSnapshotOptions opt;
    opt.method = method;
    const AgglomerateSnapshot a = analyse_agglomerate_snapshot(sc.sys, sc.laws, opt);
    const auto& an = a.analysis;

    // Table 2: four pairs touch; the three static necks survive, the colliding pair's
    // neck (formed 3 us ago) does not.
    EXPECT_EQ(an.contact_points.total, 4u);
    EXPECT_EQ(an.contact_points.sintered, 3u);
    EXPECT_EQ(an.contact_points.physical_only, 1u);
    EXPECT_EQ(a.necks, 4u);
    EXPECT_EQ(a.necks_broken, 1u);
    // True agglomerates {0,1,2}, {3,4}; superficial also {7,8}.
    EXPECT_EQ(an.true_agglomerates.agglomerate_count, 2u);
    EXPECT_EQ(an.superficial_agglomerates.agglomerate_count, 3u);
    EXPECT_EQ(an.true_agglomerates.largest_size, 3u);
    // Table 3: only {0,1,2} is in the 3-100 window: 2 bonds x 2 ends / 3 particles.
    EXPECT_DOUBLE_EQ(an.mean_bonds_per_particle, 4.0 / 3.0);
    // The wall neck of particle 6 survives: a single particle attached to the wall.
    EXPECT_EQ(a.wall_contact_total, 1u);
    EXPECT_EQ(a.wall_contact_sintered, 1u);
    EXPECT_EQ(a.wall_attached_particles, 1u);
    EXPECT_DOUBLE_EQ(a.wall_attached_fraction, 1.0 / 9.0);
    EXPECT_EQ(a.overdamped_contacts, 0u);

    // Loads: each static contact carries kPush (equilibrium of the chain; the middle
    // particle's other contact is the load of 0-1 and 1-2). The residual is the
    // e = 0.5 oscillation left from rounding, far below 1e-9 relative.
    for (auto [i, j] : {std::pair<std::size_t, std::size_t>{0, 1}, {1, 2}, {3, 4}}) {
      const SnapshotContact* c = find_pair(a, i, j);
      ASSERT_NE(c, nullptr);
      EXPECT_NEAR(c->compressive_force / kPush, 1.0, 1e-9);
      EXPECT_NEAR(c->overlap / (kPush / kStiffness), 1.0, 1e-6);
      // Neck: touching since t = 0 at zero approach speed, so t_neck = t - t_start
      // (clock rate 1); the radius follows the independent K5 reference (1e-9, as in
      // test_sintering_contacts) and sum A = pi x^2 (n_c = 1).
      const double x_ref = kuczynski_reference(0.06 - kStart);
      EXPECT_NEAR(c->neck_radius / x_ref, 1.0, 1e-9);
      EXPECT_NEAR(c->neck_area / (constants::pi * x_ref * x_ref), 1.0, 1e-8);
      EXPECT_NEAR(c->strength / (4e6 * constants::pi * x_ref * x_ref), 1.0, 1e-8);
      // A loaded contact at rest: F_rep = k x_max = sum F_0 (the static load).
      EXPECT_NEAR(c->repulsion_force / kPush, 1.0, 1e-6);
      EXPECT_TRUE(c->neck_survives);
    }
    const double x_ref = kuczynski_reference(0.06 - kStart);
    EXPECT_NEAR(a.mean_neck_area / (constants::pi * x_ref * x_ref), 1.0, 1e-8);
    ASSERT_EQ(a.wall_contacts.size(), 1u);
    EXPECT_NEAR(a.wall_contacts[0].compressive_force / kPush, 1.0, 1e-9);

    // The colliding pair: no other force, so sum F_0 = 0; F_rep lies between the
    // present spring force k x_0 (still approaching) and the undamped energy bound
    // k sqrt(x_0^2 + m* v_0^2 / k).
    const SnapshotContact* c = find_pair(a, 7, 8);
    ASSERT_NE(c, nullptr);
    EXPECT_TRUE(c->has_neck);
    EXPECT_GT(c->approach_velocity, 0.0);
    EXPECT_NEAR(c->compressive_force, 0.0, 1e-15);
    const double m_star = 0.5 * particle_mass();
    const double upper =
        kStiffness * std::sqrt(c->overlap * c->overlap +
                               m_star * std::pow(c->approach_velocity, 2) / kStiffness);
    EXPECT_GT(c->repulsion_force, kStiffness * c->overlap);
    EXPECT_LT(c->repulsion_force, upper);
    // The neck is at most 3 us old (its clock runs at rate <= 1): F_c <= sigma pi x(3us)^2,
    // far below F_rep.
    const double x3 = kuczynski_reference(3e-6);
    EXPECT_LE(c->strength, 4e6 * constants::pi * x3 * x3 * (1 + 1e-9));
    EXPECT_GT(c->repulsion_force, 4e6 * constants::pi * x3 * x3);
    EXPECT_FALSE(c->neck_survives);

    // Snapshot labels: agglomerates numbered by smallest member, -1 elsewhere.
    const std::vector<int> labels = true_agglomerate_labels(a);
    EXPECT_EQ(labels, (std::vector<int>{0, 0, 0, 1, 1, -1, -1, -1, -1}));
  }
}

TEST(AgglomerateSnapshot, LinearLawGivesPhysicalContactsOnly) {
  dem::ParticleStore p;
  const double delta = 1e-8;
  p.add(Vec3(5e-3, 5e-3, 5e-3), Vec3::Zero(), Vec3::Zero(), kRadius, kDensity, false);
  p.add(Vec3(5e-3 + 2 * kRadius - delta, 5e-3, 5e-3), Vec3::Zero(), Vec3::Zero(), kRadius, kDensity,
        false);
  dem::DemSettings s;
  s.time_step = 1e-6;
  s.box.max = Vec3(1e-2, 1e-2, 1e-2);
  const dem::ContactLaws laws = dem::LawPair<contact::LinearSpringDashpot>{
      contact::LinearSpringDashpot(spring()), contact::LinearSpringDashpot(spring())};
  const dem::DemSystem sys(p, {}, laws, s);
  const AgglomerateSnapshot a = analyse_agglomerate_snapshot(sys, laws);
  EXPECT_EQ(a.analysis.contact_points.total, 1u);
  EXPECT_EQ(a.analysis.contact_points.sintered, 0u);
  EXPECT_EQ(a.analysis.superficial_agglomerates.agglomerate_count, 1u);
  EXPECT_EQ(a.analysis.true_agglomerates.agglomerate_count, 0u);
  EXPECT_EQ(a.necks, 0u);
}

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

TEST(AgglomerateSnapshot, RunCaseWritesConsistentAgglomerateSeries) {
  namespace fs = std::filesystem;
  const fs::path example = fs::path(FBVV_SOURCE_DIR) / "examples/kuwagi_sintering_2d.toml";
  std::ifstream in(example);
  std::stringstream text;
  text << in.rdbuf();
  // Shortened: 14 ms of sintering after the 0.05 s start, rows every 4 ms, VTK on.
  std::string toml = replace_once(text.str(), "end_time = 0.1 ", "end_time = 0.064 ");
  toml = replace_once(toml, "output_interval = 0.01 ", "output_interval = 0.004 ");
  toml = replace_once(toml, "snapshots = false", "snapshots = true");
  const io::Case c = io::load_case_string(toml, example.string());
  const fs::path out = fs::path(::testing::TempDir()) / "fbvv_agglomerate_run";
  fs::remove_all(out);
  RunOptions opt;
  opt.progress = false;
  const results::CaseResult r = run_case(c, out, opt);

  const results::Series* s = nullptr;
  for (const auto& x : r.series)
    if (x.name == "agglomerates") s = &x;
  ASSERT_NE(s, nullptr);
  ASSERT_EQ(s->rows.size(), 17u);  // t = 0, 0.004, ..., 0.064
  EXPECT_TRUE(fs::exists(out / "series" / "agglomerates.csv"));
  for (const auto& row : s->rows) {
    const double t = row[0];
    // Table 2 bookkeeping: every contact point is sintered or physical only.
    EXPECT_EQ(row[2] + row[3], row[1]) << "t = " << t;
    EXPECT_LE(row[4], row[5]) << "true agglomerates are unions of superficial links";
    EXPECT_GE(row[8], 0.0);
    EXPECT_LE(row[8], 1.0);
    EXPECT_LE(row[10], row[9]) << "broken necks are a subset of the necks";
    if (t < kStart) {  // no neck before the sintering start
      EXPECT_EQ(row[2], 0.0) << "t = " << t;
      EXPECT_EQ(row[9], 0.0) << "t = " << t;
      EXPECT_EQ(row[4], 0.0) << "t = " << t;
    }
  }
  // By 0.064 s the bed is coming to rest (the shots land by ~0.03 s but bounce, e = 0.9:
  // measured 17 contacts at 0.052 s, 309 at 0.064 s) and a neck forms at every contact
  // after 0.05 s. Necks ~10 ms old (x ~ 1 um, F_c = sigma pi x^2 ~ 1.5e-5 N) outlast
  // loads of a few shots' weight (3.2e-7 N each) and slow impacts, so most survive
  // (measured 301 of 309) and the floor holds some of them (wall-attached > 0).
  const auto& last = s->rows.back();
  EXPECT_NEAR(last[0], 0.064, 1e-9);
  EXPECT_GT(last[2], 0.5 * last[1]);
  EXPECT_GE(last[4], 1.0);
  EXPECT_GT(last[8], 0.0);
  EXPECT_GT(last[7], 0.0);

  auto metric = [&](const std::string& name) {
    for (const auto& m : r.metrics)
      if (m.name == name) return m.value;
    ADD_FAILURE() << "no metric " << name;
    return std::nan("");
  };
  EXPECT_EQ(metric("contact_points_total"), last[1]);
  EXPECT_EQ(metric("contact_points_sintered"), last[2]);
  EXPECT_EQ(metric("contact_points_physical_only"), last[3]);
  EXPECT_EQ(metric("true_agglomerates"), last[4]);
  EXPECT_EQ(metric("superficial_agglomerates"), last[5]);
  EXPECT_EQ(metric("mean_bonds_per_particle"), last[6]);
  EXPECT_EQ(metric("wall_attached_fraction"), last[8]);

  // Fig. 8 distributions: the smallest size holds every agglomerate (fractions 1), the
  // counts add up to the number of agglomerates, fractions do not increase with size.
  for (const char* name : {"true_agglomerate_sizes", "superficial_agglomerate_sizes"}) {
    SCOPED_TRACE(name);
    const results::Series* d = nullptr;
    for (const auto& x : r.series)
      if (x.name == name) d = &x;
    ASSERT_NE(d, nullptr);
    ASSERT_FALSE(d->rows.empty());
    EXPECT_DOUBLE_EQ(d->rows.front()[3], 1.0);
    EXPECT_NEAR(d->rows.front()[4], 1.0, 1e-12);
    double count = 0;
    for (std::size_t k = 0; k < d->rows.size(); ++k) {
      count += d->rows[k][1];
      if (k > 0) {
        EXPECT_LE(d->rows[k][3], d->rows[k - 1][3]);
      }
    }
    const double expected = std::string(name) == "true_agglomerate_sizes" ? last[4] : last[5];
    EXPECT_EQ(count, expected);
  }

  // The last VTK snapshot carries the true-agglomerate label.
  std::ifstream vtk(out / "snapshots" / "particles_000016.vtk");
  ASSERT_TRUE(vtk.good());
  std::stringstream v;
  v << vtk.rdbuf();
  EXPECT_NE(v.str().find("true_agglomerate"), std::string::npos);
  fs::remove_all(out);
}

}  // namespace
}  // namespace fbvv::sim
