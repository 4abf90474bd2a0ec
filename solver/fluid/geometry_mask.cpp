// Exact cut-cell volume fractions and face apertures of a piecewise-linear wall
// profile (see geometry_mask.hpp).
#include "solver/fluid/geometry_mask.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/error.hpp"

namespace fbvv::fluid {
namespace {

/// Geometry of the open interval [lo(y), hi(y)] across the column at height y, and
/// the transverse measure m(a, b) of [a, b]: b - a (planar) or (b^2 - a^2)/2, the
/// integral of r dr (axisymmetric, per radian).
class OpenInterval {
 public:
  OpenInterval(const StaggeredGrid& grid, const WallProfile& p)
      : p_(p), axisymmetric_(grid.axisymmetric()) {}

  double lo(double y) const {
    return axisymmetric_ ? -std::numeric_limits<double>::infinity() : p_.x_axis - p_.half_width(y);
  }
  double hi(double y) const { return p_.x_axis + p_.half_width(y); }
  double measure(double a, double b) const { return axisymmetric_ ? 0.5 * (b * b - a * a) : b - a; }
  /// Open measure of [xa, xb] at height y.
  double open_measure(double xa, double xb, double y) const {
    const double a = std::max(xa, lo(y));
    const double b = std::min(xb, hi(y));
    return b > a ? measure(a, b) : 0.0;
  }
  /// The half-width values at which the wall crosses the vertical line x = t.
  double threshold(double t) const { return axisymmetric_ ? t : std::abs(t - p_.x_axis); }

  /// Sorted heights in [ya, yb]: the ends, the profile vertices, and where the wall
  /// crosses one of the vertical lines x = t for t in `lines`.
  std::vector<double> breakpoints(double ya, double yb, std::initializer_list<double> lines) const {
    std::vector<double> out{ya, yb};
    for (double yv : p_.y)
      if (yv > ya && yv < yb) out.push_back(yv);
    for (int k = 0; k < p_.segment_count(); ++k) {
      const double y0 = p_.y[k], y1 = p_.y[k + 1], w0 = p_.w[k], w1 = p_.w[k + 1];
      if (w1 == w0) continue;
      for (double t : lines) {
        const double s = (threshold(t) - w0) / (w1 - w0);
        if (s <= 0 || s >= 1) continue;
        const double yc = y0 + s * (y1 - y0);
        if (yc > ya && yc < yb) out.push_back(yc);
      }
    }
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  const WallProfile& p_;
  bool axisymmetric_;
};

}  // namespace

GeometryMask open_mask(const StaggeredGrid& grid) {
  GeometryMask m;
  m.cell_fraction.assign(grid.cell_count(), 1.0);
  m.x_aperture.assign(grid.x_face_count(), 1.0);
  m.y_aperture.assign(grid.y_face_count(), 1.0);
  return m;
}

GeometryMask profile_mask(const StaggeredGrid& grid, const WallProfile& profile,
                          double min_cell_fraction) {
  validate_profile(profile, grid);
  if (!(min_cell_fraction >= 0 && min_cell_fraction < 1))
    throw InputError("geometry mask: min_cell_fraction must be in [0, 1)");
  const OpenInterval open(grid, profile);
  GeometryMask m;
  m.has_cut_walls = true;
  m.cell_fraction.assign(grid.cell_count(), 0.0);
  m.x_aperture.assign(grid.x_face_count(), 0.0);
  m.y_aperture.assign(grid.y_face_count(), 0.0);
  const int nx = grid.nx(), ny = grid.ny();

  // Cells: Simpson on each piece between breakpoints (exact, degree <= 2).
  for (int j = 0; j < ny; ++j) {
    const double ya = grid.y_face_position(j), yb = grid.y_face_position(j + 1);
    for (int i = 0; i < nx; ++i) {
      const double xa = grid.x_face_position(i), xb = grid.x_face_position(i + 1);
      const auto bp = open.breakpoints(ya, yb, {xa, xb});
      double v = 0;
      for (std::size_t k = 0; k + 1 < bp.size(); ++k) {
        const double y0 = bp[k], y1 = bp[k + 1];
        if (y1 <= y0) continue;
        v += (y1 - y0) / 6.0 *
             (open.open_measure(xa, xb, y0) + 4.0 * open.open_measure(xa, xb, 0.5 * (y0 + y1)) +
              open.open_measure(xa, xb, y1));
      }
      m.cell_fraction[grid.cell(i, j)] =
          std::clamp(v / (open.measure(xa, xb) * (yb - ya)), 0.0, 1.0);
    }
  }
  // x-faces: the open part of x = xf is a union of intervals between breakpoints.
  for (int j = 0; j < ny; ++j) {
    const double ya = grid.y_face_position(j), yb = grid.y_face_position(j + 1);
    for (int i = 0; i <= nx; ++i) {
      const double xf = grid.x_face_position(i);
      const auto bp = open.breakpoints(ya, yb, {xf});
      double len = 0;
      for (std::size_t k = 0; k + 1 < bp.size(); ++k) {
        const double ym = 0.5 * (bp[k] + bp[k + 1]);
        if (xf > open.lo(ym) && xf < open.hi(ym)) len += bp[k + 1] - bp[k];
      }
      m.x_aperture[grid.x_face(i, j)] = std::clamp(len / (yb - ya), 0.0, 1.0);
    }
  }
  // y-faces: open measure at the face height.
  for (int j = 0; j <= ny; ++j) {
    const double yf = grid.y_face_position(j);
    for (int i = 0; i < nx; ++i) {
      const double xa = grid.x_face_position(i), xb = grid.x_face_position(i + 1);
      m.y_aperture[grid.y_face(i, j)] =
          std::clamp(open.open_measure(xa, xb, yf) / open.measure(xa, xb), 0.0, 1.0);
    }
  }
  // Drop slivers: a dropped cell closes all its faces.
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      double& theta = m.cell_fraction[grid.cell(i, j)];
      if (theta >= min_cell_fraction && theta > 0) continue;
      theta = 0;
      m.x_aperture[grid.x_face(i, j)] = m.x_aperture[grid.x_face(i + 1, j)] = 0;
      m.y_aperture[grid.y_face(i, j)] = m.y_aperture[grid.y_face(i, j + 1)] = 0;
    }
  return m;
}

void validate_mask(const GeometryMask& m, const StaggeredGrid& grid) {
  auto check = [](const std::vector<double>& a, std::size_t n, const char* name) {
    if (a.size() != n)
      throw InputError(std::string("geometry mask: ") + name + " has " + std::to_string(a.size()) +
                       " entries, the grid needs " + std::to_string(n));
    for (double x : a)
      if (!(x >= 0 && x <= 1))
        throw InputError(std::string("geometry mask: ") + name + " values must lie in [0, 1]");
  };
  check(m.cell_fraction, grid.cell_count(), "cell_fraction");
  check(m.x_aperture, grid.x_face_count(), "x_aperture");
  check(m.y_aperture, grid.y_face_count(), "y_aperture");
}

}  // namespace fbvv::fluid
