// Size-distribution moments and bounds, Sauter mean (see size_distribution.hpp).
#include "solver/io/size_distribution.hpp"

#include <algorithm>
#include <cmath>

#include "solver/contact/van_der_waals.hpp"
#include "solver/core/constants.hpp"

namespace fbvv::io {
namespace {

double normal_cdf(double z) {
  return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

/// E[d^k] of the truncated Gaussian by composite Simpson quadrature on
/// [diameter_min, diameter_max]. 2000 panels over at most a few standard deviations
/// resolve the integrand (a smooth bell times a cubic) to ~1e-12 relative.
double gaussian_moment(const RandomInsertion& r, int k) {
  const double a = r.diameter_min, b = r.diameter_max;
  const int n = 2000;
  const double h = (b - a) / n;
  auto f = [&](double d, bool weight_only) {
    const double z = (d - r.diameter) / r.diameter_std;
    const double w = std::exp(-0.5 * z * z);
    return weight_only ? w : w * std::pow(d, k);
  };
  double num = 0, den = 0;
  for (int i = 0; i <= n; ++i) {
    const double c = (i == 0 || i == n) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    const double d = a + i * h;
    num += c * f(d, false);
    den += c * f(d, true);
  }
  return num / den;
}

/// Classes that can be drawn: discrete with a non-zero number fraction,
/// weight_fractions with a non-zero mass fraction.
bool class_present(const RandomInsertion& r, std::size_t i) {
  const auto& f = r.distribution == SizeDistribution::weight_fractions ? r.class_weight_fractions
                                                                       : r.class_fractions;
  return i >= f.size() || f[i] > 0;
}

}  // namespace

std::vector<double> class_number_fractions(const RandomInsertion& r) {
  if (r.distribution == SizeDistribution::discrete) return r.class_fractions;
  if (r.distribution != SizeDistribution::weight_fractions) return {};
  const std::size_t n = std::min(r.class_diameters.size(), r.class_weight_fractions.size());
  std::vector<double> out(n);
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = r.class_weight_fractions[i] / std::pow(r.class_diameters[i], 3);
    sum += out[i];
  }
  for (double& x : out) x /= sum;
  return out;
}

double sauter_mean_diameter(const RandomInsertion& r) {
  if (r.distribution == SizeDistribution::weight_fractions)  // 1 / sum(w_i/d_i)
    return contact::sauter_mean_diameter(r.class_diameters, r.class_weight_fractions);
  return diameter_moment(r, 3) / diameter_moment(r, 2);
}

double smallest_diameter(const RandomInsertion& r) {
  switch (r.distribution) {
    case SizeDistribution::constant:
      return r.diameter;
    case SizeDistribution::uniform:
    case SizeDistribution::gaussian:
      return r.diameter_min;
    case SizeDistribution::discrete:
    case SizeDistribution::weight_fractions: {
      double d = INFINITY;
      for (std::size_t i = 0; i < r.class_diameters.size(); ++i)
        if (class_present(r, i)) d = std::min(d, r.class_diameters[i]);
      return d;
    }
  }
  return r.diameter;
}

double largest_diameter(const RandomInsertion& r) {
  switch (r.distribution) {
    case SizeDistribution::constant:
      return r.diameter;
    case SizeDistribution::uniform:
    case SizeDistribution::gaussian:
      return r.diameter_max;
    case SizeDistribution::discrete:
    case SizeDistribution::weight_fractions: {
      double d = 0;
      for (std::size_t i = 0; i < r.class_diameters.size(); ++i)
        if (class_present(r, i)) d = std::max(d, r.class_diameters[i]);
      return d;
    }
  }
  return r.diameter;
}

double gaussian_window_probability(const RandomInsertion& r) {
  const double s = r.diameter_std;
  return normal_cdf((r.diameter_max - r.diameter) / s) -
         normal_cdf((r.diameter_min - r.diameter) / s);
}

double diameter_moment(const RandomInsertion& r, int k) {
  switch (r.distribution) {
    case SizeDistribution::constant:
      return std::pow(r.diameter, k);
    case SizeDistribution::uniform: {
      const double a = r.diameter_min, b = r.diameter_max;
      if (b == a) return std::pow(a, k);
      return (std::pow(b, k + 1) - std::pow(a, k + 1)) / ((k + 1) * (b - a));
    }
    case SizeDistribution::gaussian:
      return gaussian_moment(r, k);
    case SizeDistribution::discrete:
    case SizeDistribution::weight_fractions: {
      const std::vector<double> n = class_number_fractions(r);
      double num = 0, den = 0;
      for (std::size_t i = 0; i < r.class_diameters.size() && i < n.size(); ++i) {
        num += n[i] * std::pow(r.class_diameters[i], k);
        den += n[i];
      }
      return num / den;
    }
  }
  return 0;
}

double mean_particle_measure(const RandomInsertion& r, int dimension) {
  return dimension == 2 ? constants::pi / 4.0 * diameter_moment(r, 2)
                        : constants::pi / 6.0 * diameter_moment(r, 3);
}

}  // namespace fbvv::io
