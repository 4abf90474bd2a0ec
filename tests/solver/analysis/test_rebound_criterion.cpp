// Unit tests: Kuwagi's rebound criterion (K21-K28), paper approximation and exact option.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/error.hpp"
#include "solver/analysis/rebound_criterion.hpp"

namespace fbvv::analysis {
namespace {

constexpr double kPi = 3.14159265358979323846;
const double kMStar = 7800 * kPi * std::pow(200e-6, 3) / 12;  // Kuwagi pair, m* = m/2
const double kK = 800;

double eta_for(double e) {
  const double l = std::log(e);
  return 2 * (-l / std::sqrt(l * l + kPi * kPi)) * std::sqrt(kK * kMStar);
}

ReboundInput input(double e, double x0, double v0, double f0) {
  return {kMStar, kK, e < 1 ? eta_for(e) : 0.0, x0, v0, f0};
}

TEST(DampedOverlap, InitialConditionsAndOde) {
  for (double v0 : {0.1, -0.1, 0.0}) {
    for (double f0 : {0.0, 2e-4, -1e-4}) {
      const auto in = input(0.7, 3e-7, v0, f0);
      DampedOverlap x(in);
      EXPECT_NEAR(x.overlap(0), 3e-7, 1e-20);
      EXPECT_NEAR(x.velocity(0), v0, 1e-15);
      // K21 residual by central differences (h = 1e-3 of the period; O(h^2) ~ 1e-6 rel).
      const double t = 2.3e-6, h = 2 * kPi / x.omega() * 1e-3;
      const double acc = (x.velocity(t + h) - x.velocity(t - h)) / (2 * h);
      const double vel = (x.overlap(t + h) - x.overlap(t - h)) / (2 * h);
      EXPECT_NEAR(vel, x.velocity(t), 1e-5 * (std::abs(v0) + x.omega() * x.amplitude()));
      const double res = kMStar * acc + in.damping * x.velocity(t) + kK * x.overlap(t) - f0;
      EXPECT_NEAR(res, 0.0, 1e-5 * kK * (x.amplitude() + std::abs(x.offset())));
    }
  }
}

TEST(DampedOverlap, PhaseQuadrantForReceding) {
  // C2 < 0 (receding fast): K24's atan(C1/C2) would flip the sign of A sin(beta).
  const auto in = input(0.9, 2e-7, -0.2, 0.0);
  DampedOverlap x(in);
  EXPECT_LT(x.c2(), 0.0);
  EXPECT_NEAR(x.amplitude() * std::sin(x.phase()), x.c1(), 1e-20);
  EXPECT_NEAR(x.amplitude() * std::cos(x.phase()), x.c2(), 1e-20);
}

TEST(Rebound, UndampedApproximationIsExact) {
  for (double x0 : {1e-8, 3e-7}) {
    for (double v0 : {-0.1, 0.0, 0.05}) {
      for (double f0 : {0.0, 1e-4, -1e-4}) {
        const auto in = input(1.0, x0, v0, f0);
        const auto p = rebound_paper(in), e = rebound_exact(in);
        const double period = 2 * kPi * std::sqrt(kMStar / kK);
        auto same_time = [&](double a, double b) {
          if (std::isinf(a) || std::isinf(b))
            EXPECT_EQ(a, b);
          else
            EXPECT_NEAR(a, b, 1e-10 * period);
        };
        same_time(p.t1, e.t1);
        same_time(p.t2, e.t2);
        same_time(p.t_m, e.t_m);
        EXPECT_NEAR(p.repulsion_force, e.repulsion_force, 1e-10 * std::abs(e.repulsion_force));
      }
    }
  }
}

TEST(Rebound, FreeUndampedCollisionClosedForm) {
  // Overlap x0 at approach speed v: x = A sin(w t + b), A = hypot(x0, v/w),
  // b = atan2(x0 w, v): t1 = -b/w, t2 = (pi - b)/w, t_m = (pi/2 - b)/w, F_rep = k A.
  const double v = 0.1, w = std::sqrt(kK / kMStar), x0 = 2e-8;
  const double amp = std::hypot(x0, v / w), b = std::atan2(x0 * w, v);
  const auto in = input(1.0, x0, v, 0.0);
  for (const auto& r : {rebound_paper(in), rebound_exact(in)}) {
    EXPECT_NEAR(r.repulsion_force, kK * amp, 1e-12 * kK * amp);
    EXPECT_NEAR(r.t1, -b / w, 1e-12 / w);
    EXPECT_NEAR(r.t2, (kPi - b) / w, 1e-12 / w);
    EXPECT_NEAR(r.t_m, (0.5 * kPi - b) / w, 1e-12 / w);
  }
}

TEST(Rebound, ExactZerosBracketAPositivePhase) {
  const auto in = input(0.5, 2e-7, -0.03, 5e-5);
  const auto r = rebound_exact(in);
  DampedOverlap x(in);
  ASSERT_TRUE(std::isfinite(r.t1));
  ASSERT_TRUE(std::isfinite(r.t2));
  EXPECT_LE(r.t1, 0.0);
  EXPECT_GE(r.t2, 0.0);
  const double scale = x.amplitude() + std::abs(x.offset());
  EXPECT_NEAR(x.overlap(r.t1), 0.0, 1e-12 * scale);
  EXPECT_NEAR(x.overlap(r.t2), 0.0, 1e-12 * scale);
  for (int q = 1; q < 100; ++q) EXPECT_GT(x.overlap(r.t1 + (r.t2 - r.t1) * q / 100), 0.0);
  EXPECT_NEAR(x.velocity(r.t_m), 0.0, 1e-12 * x.omega() * scale);  // exact maximum
  EXPECT_GT(x.overlap(r.t_m), x.overlap(r.t_m - 1e-8));
  EXPECT_GT(x.overlap(r.t_m), x.overlap(r.t_m + 1e-8));
}

TEST(Rebound, PaperUnderestimatesByTheDampingFactor) {
  // With the same maximum, (F_paper - sumF0)/(F_exact - sumF0) =
  // exp(-gamma asin(gamma)/sqrt(1-gamma^2))/sqrt(1-gamma^2), gamma the damping ratio.
  for (double e : {0.3, 0.7, 0.9}) {
    const auto in = input(e, 2e-7, 0.05, 3e-5);
    const auto p = rebound_paper(in), x = rebound_exact(in);
    const double g = in.damping / (2 * std::sqrt(kK * kMStar));
    const double rho = std::exp(-g * std::asin(g) / std::sqrt(1 - g * g)) / std::sqrt(1 - g * g);
    EXPECT_LT(p.repulsion_force, x.repulsion_force);
    EXPECT_NEAR(
        (p.repulsion_force - in.compressive_force) / (x.repulsion_force - in.compressive_force),
        rho, 1e-10);
    // t*_1 < 0 < t*_2 and t_m their midpoint (K27).
    EXPECT_LT(p.t1, 0.0);
    EXPECT_GT(p.t2, 0.0);
    EXPECT_NEAR(p.t_m, 0.5 * (p.t1 + p.t2), 1e-20);
  }
}

TEST(Rebound, AtAMinimumTheNextMaximumIsAnalysed) {
  // x0 below the load's equilibrium, at rest: a minimum at t = 0 in both methods.
  const auto in = input(1.0, 1e-8, 0.0, 1e-4);
  const auto p = rebound_paper(in), e = rebound_exact(in);
  const double w = std::sqrt(kK / kMStar);
  EXPECT_NEAR(p.t_m, kPi / w, 1e-12 / w);
  EXPECT_NEAR(e.t_m, kPi / w, 1e-12 / w);
}

TEST(Rebound, StaticLoadedContact) {
  // x0 = F/k, v0 = 0: no oscillation; F_rep is the static load.
  const auto in = input(0.9, 1e-7, 0.0, kK * 1e-7);
  for (const auto& r : {rebound_paper(in), rebound_exact(in)}) {
    EXPECT_NEAR(r.repulsion_force, kK * 1e-7, 1e-18);
    EXPECT_TRUE(std::isinf(r.t1));
    EXPECT_TRUE(std::isinf(r.t2));
  }
}

TEST(Rebound, HeavilyLoadedContactNeverSeparates) {
  const auto in = input(0.9, 2e-7, 0.01, kK * 2e-7);
  const auto p = rebound_paper(in), e = rebound_exact(in);
  EXPECT_TRUE(std::isinf(p.t2));
  EXPECT_TRUE(std::isinf(e.t2));
  EXPECT_GT(e.repulsion_force, in.compressive_force);
}

TEST(Rebound, StretchedBondAnalysesTheNextCompression) {
  const auto in = input(0.9, -1e-7, 0.05, 0.0);  // bond stretched, approaching
  const auto p = rebound_paper(in), e = rebound_exact(in);
  EXPECT_GT(p.t1, 0.0);
  EXPECT_GT(e.t1, 0.0);
  EXPECT_GT(p.t_m, p.t1);
  EXPECT_GT(e.repulsion_force, 0.0);
}

TEST(Rebound, Criterion) {
  const auto r = rebound_paper(input(0.9, 2e-7, 0.05, 0.0));
  EXPECT_TRUE(neck_survives_rebound(r, 1.01 * r.repulsion_force));
  EXPECT_FALSE(neck_survives_rebound(r, r.repulsion_force));
  EXPECT_FALSE(neck_survives_rebound(r, 0.5 * r.repulsion_force));
  EXPECT_EQ(analyse_rebound(input(0.9, 2e-7, 0.05, 0.0), ReboundMethod::paper).repulsion_force,
            r.repulsion_force);
}

TEST(Rebound, PairCompressiveForce) {
  // Equal masses: m*(F_i/m - F_j/m) = (F_i - F_j)/2.
  EXPECT_NEAR(pair_compressive_force(2.0, 2.0, 3.0, -1.0), 2.0, 1e-15);
  // Wall partner: the load on the particle.
  EXPECT_NEAR(pair_compressive_force(2.0, INFINITY, 3.0, 0.0), 3.0, 0.0);
  // Gravity alone on a vertical pair compresses nothing (both accelerate alike).
  EXPECT_NEAR(pair_compressive_force(1.0, 3.0, -9.81 * 1.0, -9.81 * 3.0), 0.0, 1e-15);
}

TEST(Rebound, RejectsBadInput) {
  auto expect_named = [](ReboundInput in, const std::string& name) {
    try {
      rebound_paper(in);
      FAIL() << "accepted bad " << name;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("rebound." + name), std::string::npos) << e.what();
    }
  };
  expect_named({0.0, kK, 0.0, 1e-7, 0.0, 0.0}, "mass");
  expect_named({kMStar, -1, 0.0, 1e-7, 0.0, 0.0}, "stiffness");
  expect_named({kMStar, kK, 2.1 * std::sqrt(kK * kMStar), 1e-7, 0.0, 0.0}, "damping");
  expect_named({kMStar, kK, 0.0, NAN, 0.0, 0.0}, "overlap");
  expect_named({kMStar, kK, 0.0, 1e-7, INFINITY, 0.0}, "approach_velocity");
  expect_named({kMStar, kK, 0.0, 1e-7, 0.0, NAN}, "compressive_force");
}

}  // namespace
}  // namespace fbvv::analysis
