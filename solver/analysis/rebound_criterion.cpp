// Neck-survival criterion (Kuwagi 2000 Eq. 21-28): see rebound_criterion.hpp.
#include "solver/analysis/rebound_criterion.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <cmath>
#include <limits>
#include <string>

#include "common/error.hpp"
#include "solver/core/constants.hpp"

namespace fbvv::analysis {
namespace {

constexpr double pi = constants::pi;
constexpr double inf = std::numeric_limits<double>::infinity();

void require(bool ok, const char* name, double value, const char* allowed) {
  if (ok) return;
  throw InputError(std::string("rebound.") + name + " = " + std::to_string(value) + ": must be " +
                   allowed);
}

bool is_even(double k) {
  return std::fmod(std::fabs(k), 2.0) == 0.0;
}

/// Root of x(t) in [lo, hi] where x changes sign (x monotone there), GSL Brent.
double overlap_root(const DampedOverlap& x, double lo, double hi) {
  const double f_lo = x.overlap(lo), f_hi = x.overlap(hi);
  if (f_lo == 0.0) return lo;
  if (f_hi == 0.0) return hi;
  if ((f_lo < 0) == (f_hi < 0))
    throw NumericalError("rebound: zero of the overlap not bracketed in [" + std::to_string(lo) +
                         ", " + std::to_string(hi) + "]");
  gsl_set_error_handler_off();
  gsl_function fn;
  fn.function = [](double t, void* p) { return static_cast<const DampedOverlap*>(p)->overlap(t); };
  fn.params = const_cast<DampedOverlap*>(&x);
  gsl_root_fsolver* s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (gsl_root_fsolver_set(s, &fn, lo, hi) != GSL_SUCCESS) {
    gsl_root_fsolver_free(s);
    throw NumericalError("rebound: GSL Brent set-up failed");
  }
  // Phase resolution 1e-14 rad of the oscillation: well below the 1e-10 checks.
  const double eps_abs = 1e-14 / x.omega();
  int status = GSL_CONTINUE;
  double root = 0.5 * (lo + hi);
  for (int it = 0; it < 500 && status == GSL_CONTINUE; ++it) {
    if (gsl_root_fsolver_iterate(s) != GSL_SUCCESS) break;
    root = gsl_root_fsolver_root(s);
    status = gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s),
                                    eps_abs, 4 * std::numeric_limits<double>::epsilon());
  }
  gsl_root_fsolver_free(s);
  if (status != GSL_SUCCESS) throw NumericalError("rebound: GSL Brent did not converge");
  return root;
}

ReboundAnalysis static_contact(const ReboundInput& in, const DampedOverlap& x) {
  ReboundAnalysis r;
  r.t1 = -inf;
  r.t2 = inf;
  r.t_m = 0.0;
  r.max_overlap = x.offset();
  r.repulsion_force = in.stiffness * r.max_overlap;
  return r;
}

}  // namespace

void validate(const ReboundInput& in) {
  require(std::isfinite(in.mass) && in.mass > 0, "mass", in.mass, "finite and > 0");
  require(std::isfinite(in.stiffness) && in.stiffness > 0, "stiffness", in.stiffness,
          "finite and > 0");
  require(std::isfinite(in.damping) && in.damping >= 0 &&
              in.damping * in.damping < 4 * in.mass * in.stiffness,
          "damping", in.damping, ">= 0 and < 2 sqrt(m k) (underdamped, K22)");
  require(std::isfinite(in.overlap), "overlap", in.overlap, "finite");
  require(std::isfinite(in.approach_velocity), "approach_velocity", in.approach_velocity, "finite");
  require(std::isfinite(in.compressive_force), "compressive_force", in.compressive_force, "finite");
}

DampedOverlap::DampedOverlap(const ReboundInput& in) {
  validate(in);
  const double m = in.mass, k = in.stiffness, eta = in.damping;
  const double root = std::sqrt(4 * m * k - eta * eta);
  offset_ = in.compressive_force / k;
  c1_ = in.overlap - offset_;
  c2_ = (2 * m * in.approach_velocity + eta * c1_) / root;
  amplitude_ = std::hypot(c1_, c2_);
  phase_ = std::atan2(c1_, c2_);
  omega_ = root / (2 * m);
  decay_ = eta / (2 * m);
}

double DampedOverlap::overlap(double t) const {
  return std::exp(-decay_ * t) * amplitude_ * std::sin(omega_ * t + phase_) + offset_;
}

double DampedOverlap::velocity(double t) const {
  const double th = omega_ * t + phase_;
  return std::exp(-decay_ * t) * amplitude_ * (omega_ * std::cos(th) - decay_ * std::sin(th));
}

ReboundAnalysis rebound_paper(const ReboundInput& in) {
  const DampedOverlap x(in);
  if (x.amplitude() == 0.0) return static_contact(in, x);
  const double beta = x.phase(), w = x.omega();
  const double s = x.offset() / x.amplitude();
  ReboundAnalysis r;
  double n = 0;  // the analysed maximum is at omega t + beta = pi/2 + 2 pi n
  if (in.overlap > 0.0) {
    if (s >= 1.0) {  // never reaches zero: the maximum between the minima around t = 0
      n = std::floor((beta + 0.5 * pi) / (2 * pi));
      r.t1 = -inf;
      r.t2 = inf;
    } else {
      const double th_a = -std::asin(s), th_b = pi + std::asin(s);
      n = std::floor((beta - th_a) / (2 * pi));
      r.t1 = (th_a + 2 * pi * n - beta) / w;
      r.t2 = (th_b + 2 * pi * n - beta) / w;
    }
  } else {  // stretched bond: the next compression phase
    n = std::ceil((beta - 0.5 * pi) / (2 * pi));
    if (s > -1.0 && s < 1.0) {
      const double th_a = -std::asin(s), th_b = pi + std::asin(s);
      r.t1 = (th_a + 2 * pi * n - beta) / w;
      r.t2 = (th_b + 2 * pi * n - beta) / w;
    } else {
      r.t1 = r.t2 = inf;
    }
  }
  r.t_m = (0.5 * pi + 2 * pi * n - beta) / w;  // = (t*_1 + t*_2)/2 (K27)
  r.max_overlap = x.overlap(r.t_m);            // K28, decay kept
  r.repulsion_force = in.stiffness * r.max_overlap;
  return r;
}

ReboundAnalysis rebound_exact(const ReboundInput& in) {
  const DampedOverlap x(in);
  if (x.amplitude() == 0.0) return static_contact(in, x);
  const double beta = x.phase(), w = x.omega(), lam = x.decay();
  const double th_max = std::atan2(w, lam);  // x' = 0 with x at a maximum
  // Extremum k at omega t + beta = th_max + k pi: a maximum for even k, a minimum for odd k.
  auto t_ext = [&](double k) { return (th_max + k * pi - beta) / w; };
  ReboundAnalysis r;
  if (in.overlap > 0.0) {
    const double k0 = std::floor((beta - th_max) / pi);  // t_ext(k0) <= 0 < t_ext(k0 + 1)
    const double k_max = is_even(k0) ? k0 : k0 + 1;      // maximum of the unimodal stretch
    const double k_min_before = is_even(k0) ? k0 - 1 : k0;
    // t*_1: the latest minimum before 0 that lies below zero, then the up-crossing after it.
    double km = k_min_before;
    const double sin_max = std::sin(th_max);
    if (x.offset() > 0.0) {
      if (lam > 0.0) {
        const double t_bound = -std::log(x.offset() / (x.amplitude() * sin_max)) / lam;
        if (t_bound < t_ext(km)) {
          double kb = std::floor((w * t_bound + beta - th_max) / pi);
          if (is_even(kb)) kb -= 1;
          km = std::min(km, kb);
        }
      } else if (x.offset() >= x.amplitude()) {
        km = NAN;  // undamped and the minima never reach zero
      }
    }
    r.t1 = -inf;
    if (!std::isnan(km)) {
      for (int guard = 0; guard < 4 && x.overlap(t_ext(km)) >= 0.0; ++guard) km -= 2;
      if (x.overlap(t_ext(km)) < 0.0)
        r.t1 = overlap_root(x, t_ext(km), std::min(t_ext(km + 1), 0.0));
    }
    // t*_2: the first minimum after 0; minima rise with time, so if it is >= 0 none crosses.
    const double k_min_after = is_even(k0) ? k0 + 1 : k0 + 2;
    r.t2 = inf;
    if (x.overlap(t_ext(k_min_after)) < 0.0)
      r.t2 = overlap_root(x, std::max(t_ext(k_min_after - 1), 0.0), t_ext(k_min_after));
    r.t_m = t_ext(k_max);
  } else {  // stretched bond: the next maximum and the crossings around it
    double k_max = std::ceil((beta - th_max) / pi);
    if (!is_even(k_max)) k_max += 1;
    r.t_m = t_ext(k_max);
    r.t1 = r.t2 = inf;
    if (x.overlap(r.t_m) > 0.0) {
      r.t1 = overlap_root(x, std::max(t_ext(k_max - 1), 0.0), r.t_m);
      if (x.overlap(t_ext(k_max + 1)) < 0.0) r.t2 = overlap_root(x, r.t_m, t_ext(k_max + 1));
    }
  }
  r.max_overlap = x.overlap(r.t_m);
  r.repulsion_force = in.stiffness * r.max_overlap;
  return r;
}

ReboundAnalysis analyse_rebound(const ReboundInput& in, ReboundMethod method) {
  return method == ReboundMethod::paper ? rebound_paper(in) : rebound_exact(in);
}

}  // namespace fbvv::analysis
