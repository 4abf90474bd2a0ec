// Bed pressure-drop probe: Delta P = p(y_low) - p(y_high) between two heights of the
// gas column [Pa]. At each height the pressure is interpolated linearly in y between
// the cell-centre rows and averaged over the row with the open cell volumes (cut cells
// count by their fluid fraction), like a wall tap would see a laterally uniform
// pressure. Heights lie within the column; in the half cell next to the bottom or the
// top boundary the pressure is extrapolated linearly from the two outermost rows, so a
// probe can sit on a distributor that is the inlet face itself (the solver has no
// pressure node there; second order for a smooth pressure, as the interior).
#pragma once
#include <Eigen/Core>

#include "solver/fluid/geometry_mask.hpp"

namespace fbvv::coupling {

class PressureDropProbe {
 public:
  /// Throws fbvv::InputError unless y_low < y_high, both within [y_min, y_max] of the
  /// grid.
  PressureDropProbe(const fluid::StaggeredGrid& grid, double y_low, double y_high);

  double y_low() const { return y_low_; }
  double y_high() const { return y_high_; }
  double measure(const fluid::GeometryMask& mask, const Eigen::VectorXd& pressure) const;
  /// Row-averaged pressure at height y.
  static double pressure_at(const fluid::StaggeredGrid& grid, const fluid::GeometryMask& mask,
                            const Eigen::VectorXd& pressure, double y);

 private:
  const fluid::StaggeredGrid* grid_;
  double y_low_, y_high_;
};

}  // namespace fbvv::coupling
