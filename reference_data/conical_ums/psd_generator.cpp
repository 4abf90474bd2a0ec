// Generator of reference_data/conical_ums/psd.toml: class tables by weight fraction
// for the two particle-size distributions of the conical spouted-bed paper (S2 §3.3,
// Fig. 3), built to meet every number the text states. The figure's bars are not in
// the text; what is stated is: sizes 30-90 um, Sauter mean d32 = 58 um for both PSDs,
// class weight fractions spanning 1.0-42.0 wt % (Gaussian) and 0.5-57.0 wt %
// (narrow-cut).
//
// Construction ("floored discretised Gaussian", README.md):
//   classes d_i = 30, 40, ..., 90 um (seven 10-um classes; the text names both 30 and
//   90 um particles as present);
//   w_i = max(w_min, A exp(-(d_i - mu)^2 / (2 s^2))), A such that sum w_i = 1;
//   (mu, s) solved so that max_i w_i = w_max (the stated largest fraction) and
//   d32 = 1 / sum_i (w_i / d_i) = 58 um.
// The floor w_min is the stated smallest fraction: a pure Gaussian through the stated
// peak leaves its tail classes far below it (0.25 % instead of 1.0 % for the Gaussian
// PSD with seven classes, 0.33 % with six, 3.6 % with five), so the classes the
// Gaussian would leave below w_min are held at w_min. Every stated number is then met
// exactly; the floored classes are the one thing invented beyond a Gaussian.
//
// Root finding: three nested GSL Brent solvers (A for the normalisation, s for the
// peak at fixed mu, mu for d32), each bracketing a monotone function, to 1e-14.
//
// Build and run (from the repository root; GSL only):
//   g++ -std=c++20 -O2 reference_data/conical_ums/psd_generator.cpp -lgsl -lgslcblas
//       -o /tmp/psd_generator
//   /tmp/psd_generator > reference_data/conical_ums/psd.toml
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <stdexcept>
#include <vector>

namespace {

const std::vector<double> kClasses = {30e-6, 40e-6, 50e-6, 60e-6, 70e-6, 80e-6, 90e-6};  // m
constexpr double kSauterMean = 58e-6;                                                    // m

/// Root of f on [lo, hi] (f(lo), f(hi) of opposite signs) by GSL's Brent solver.
double brent(const std::function<double(double)>& f, double lo, double hi) {
  gsl_function F;
  F.function = [](double x, void* p) {
    return (*static_cast<std::function<double(double)>*>(p))(x);
  };
  F.params = const_cast<std::function<double(double)>*>(&f);
  if (f(lo) * f(hi) > 0) throw std::runtime_error("brent: root not bracketed");
  gsl_root_fsolver* s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  gsl_root_fsolver_set(s, &F, lo, hi);
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < 500; ++it) {
    gsl_root_fsolver_iterate(s);
    x = gsl_root_fsolver_root(s);
    const double a = gsl_root_fsolver_x_lower(s), b = gsl_root_fsolver_x_upper(s);
    if (gsl_root_test_interval(a, b, 0.0, 1e-14) == GSL_SUCCESS) break;
  }
  gsl_root_fsolver_free(s);
  return x;
}

struct Table {
  double mu = 0, s = 0, amplitude = 0;
  std::vector<double> w;
};

/// The floored Gaussian of mean mu, width s [m]: A from sum_i max(w_min, A g_i) = 1
/// (increasing in A; A = 1/sum g_i has no class floored, A -> 0 floors all).
Table floored_gaussian(double mu, double s, double w_min) {
  std::vector<double> g(kClasses.size());
  for (std::size_t i = 0; i < g.size(); ++i)
    g[i] = std::exp(-(kClasses[i] - mu) * (kClasses[i] - mu) / (2 * s * s));
  auto total = [&](double a) {
    double t = 0;
    for (double x : g) t += std::max(w_min, a * x);
    return t - 1;
  };
  const double gmax = *std::max_element(g.begin(), g.end());
  Table t{mu, s, brent(total, 0.0, 1.0 / gmax), {}};
  for (double x : g) t.w.push_back(std::max(w_min, t.amplitude * x));
  return t;
}

double sauter_mean(const std::vector<double>& w) {
  double inv = 0;
  for (std::size_t i = 0; i < w.size(); ++i) inv += w[i] / kClasses[i];
  return 1 / inv;
}

Table solve(double w_min, double w_max) {
  // The peak falls as s grows (the bell spreads over more classes): s for max = w_max.
  auto width_for_peak = [&](double mu) {
    return brent(
        [&](double s) {
          const auto w = floored_gaussian(mu, s, w_min).w;
          return *std::max_element(w.begin(), w.end()) - w_max;
        },
        1e-6, 60e-6);
  };
  const double mu = brent(
      [&](double m) {
        return sauter_mean(floored_gaussian(m, width_for_peak(m), w_min).w) - kSauterMean;
      },
      52e-6, 66e-6);
  return floored_gaussian(mu, width_for_peak(mu), w_min);
}

void print(const char* table, const char* title, double w_min, double w_max) {
  Table t = solve(w_min, w_max);
  // The fractions as printed (12 significant digits): the checks below are of these.
  for (double& x : t.w) {
    char text[64];
    std::snprintf(text, sizeof text, "%.12g", x);
    x = std::strtod(text, nullptr);
  }
  double sum = 0;
  for (double x : t.w) sum += x;
  std::printf("\n[%s]\n", table);
  std::printf("title = \"%s\"\n", title);
  std::printf(
      "source = \"S2 section 3.3 and Fig. 3 (constructed: the bars are not in the text)\"\n");
  std::printf("unit = \"class_diameters: m; class_weight_fractions: 1 (mass fractions)\"\n");
  std::printf("class_diameters = [");
  for (std::size_t i = 0; i < kClasses.size(); ++i)
    std::printf("%s%.0fe-6", i ? ", " : "", kClasses[i] * 1e6);
  std::printf("]\nclass_weight_fractions = [");
  for (std::size_t i = 0; i < t.w.size(); ++i) std::printf("%s%.12g", i ? ", " : "", t.w[i]);
  std::printf("]\n");
  std::printf("stated_weight_fraction_range = [%.3g, %.3g]\n", w_min, w_max);
  std::printf("gaussian_mean = %.9e      # m, mu of the floored Gaussian\n", t.mu);
  std::printf("gaussian_std = %.9e       # m, s\n", t.s);
  std::printf("sauter_mean_diameter = %.12e  # m, 1 / sum(w_i/d_i) of the table as printed\n",
              sauter_mean(t.w));
  std::printf("weight_fraction_sum = %.15g\n", sum);
  int floored = 0;
  for (double x : t.w) floored += x == w_min;
  std::printf(
      "notes = \"Floored discretised Gaussian on seven 10-um classes (psd_generator.cpp): %d "
      "class(es) held at the stated smallest fraction %.3g, the others A exp(-(d-mu)^2/(2 "
      "s^2)); mu, s solved for the stated largest fraction %.3g and d32 = 58 um.\"\n",
      floored, w_min, w_max);
}

}  // namespace

int main() {
  gsl_set_error_handler_off();
  std::printf(
      "# Particle-size distributions of the conical spouted-bed paper by weight fraction.\n"
      "# Written by psd_generator.cpp (see its header and README.md); do not edit by hand.\n"
      "paper = \"Impact of the Static Bed Height on the Minimum Spouting Velocity of "
      "Polydispersed Agglomerates in a Conical Fluidized Bed (S2)\"\n"
      "page = \"not marked\"\n"
      "\n[stated]\n"
      "source = \"S2 section 3.3 (text on Fig. 3), Table 5, abstract\"\n"
      "size_range = [30e-6, 90e-6]            # m, agglomerate diameters (Table 5)\n"
      "sauter_mean_diameter = 58e-6           # m, both PSDs (section 3.3)\n"
      "gaussian_weight_fraction_range = [0.010, 0.420]    # 1.0 to 42.0 wt %%\n"
      "narrow_cut_weight_fraction_range = [0.005, 0.570]  # 0.5 to 57.0 wt %%\n");
  print("gaussian", "Gaussian-type PSD", 0.010, 0.420);
  print("narrow_cut", "narrow-cut PSD", 0.005, 0.570);
  return 0;
}
