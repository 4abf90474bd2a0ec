// SUNDIALS CVODE as an independent high-accuracy reference integrator for the
// verification cases: y' = f(t, y) with tight tolerances, output at requested
// times, and root finding on an event function g(t, y) = 0.
#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace fbvv::verification {

using OdeRhs = std::function<void(double t, const double* y, double* dydt)>;
using OdeEvent = std::function<double(double t, const double* y)>;

struct CvodeOptions {
  double rtol = 1e-12;
  double atol = 1e-20;  ///< absolute tolerance, same for every component
  /// Per-component absolute tolerances (overrides atol when not empty). Needed when
  /// components have different scales or pass through zero (a velocity at a turning
  /// point cannot be held to an absolute error below its round-off).
  std::vector<double> atol_per_component;
  long max_steps = 2000000;  ///< internal steps per output call
  bool stiff = false;        ///< BDF + dense Newton (true) or Adams + fixed point (false)
  double max_step = 0;       ///< 0: no limit [s]
};

class CvodeIntegrator {
 public:
  CvodeIntegrator(OdeRhs rhs, std::vector<double> y0, double t0, const CvodeOptions& options = {},
                  OdeEvent event = nullptr);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  /// Integrates to t (exactly, not overshooting) and returns y(t). If an event
  /// function was given and it crosses zero first, stops there instead; check
  /// event_reached().
  const std::vector<double>& advance_to(double t);
  bool event_reached() const { return event_reached_; }
  double time() const { return t_; }
  const std::vector<double>& state() const { return y_; }
  long steps_taken() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<double> y_;
  double t_;
  bool event_reached_ = false;
};

}  // namespace fbvv::verification
