// Shear coefficients of sloped walls on the momentum control volumes (see
// cut_wall_shear.hpp).
#include "solver/fluid/cut_wall_shear.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace fbvv::fluid {
namespace {

struct Segment {
  double x0, y0, x1, y1;
  double nx_in, ny_in;  ///< unit normal pointing into the fluid
};

/// Liang–Barsky clip of a segment to [xa,xb] x [ya,yb]; false if nothing remains.
bool clip(const Segment& s, double xa, double xb, double ya, double yb, double& t0, double& t1) {
  t0 = 0;
  t1 = 1;
  const double dx = s.x1 - s.x0, dy = s.y1 - s.y0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {s.x0 - xa, xb - s.x0, s.y0 - ya, yb - s.y0};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return false;
      continue;
    }
    const double r = q[k] / p[k];
    if (p[k] < 0)
      t0 = std::max(t0, r);
    else
      t1 = std::min(t1, r);
  }
  return t1 > t0;
}

}  // namespace

CutWallShear no_cut_wall_shear(const StaggeredGrid& grid) {
  CutWallShear c;
  for (int a = 0; a < 2; ++a) {
    c.own[a].assign(grid.face_count(a), 0.0);
    c.cross[a].assign(grid.face_count(a), 0.0);
  }
  return c;
}

CutWallShear cut_wall_shear(const StaggeredGrid& grid, const WallProfile& profile,
                            double min_distance_fraction) {
  validate_profile(profile, grid);
  if (!(min_distance_fraction > 0 && min_distance_fraction <= 1))
    throw InputError("cut wall shear: min_distance_fraction must be in (0, 1]");
  CutWallShear c = no_cut_wall_shear(grid);
  const auto& g = grid.spec();
  const double d_min = min_distance_fraction * std::min(grid.dx(), grid.dy());
  const double edge_tol = 1e-12 * (g.x_max - g.x_min);

  std::vector<Segment> walls;
  for (int k = 0; k < profile.segment_count(); ++k) {
    const double y0 = profile.y[k], y1 = profile.y[k + 1];
    const double w0 = profile.w[k], w1 = profile.w[k + 1];
    const double len = std::hypot(w1 - w0, y1 - y0);
    const double tx = (w1 - w0) / len, ty = (y1 - y0) / len;
    // Right wall x = x_axis + w: fluid on the -x side, normal (-ty, tx).
    walls.push_back({profile.x_axis + w0, y0, profile.x_axis + w1, y1, -ty, tx});
    if (!grid.axisymmetric())  // left wall x = x_axis - w: mirror image
      walls.push_back({profile.x_axis - w0, y0, profile.x_axis - w1, y1, ty, tx});
  }
  // Walls lying on the domain's own x boundaries are the boundary conditions' job.
  std::erase_if(walls, [&](const Segment& s) {
    auto on = [&](double x) {
      return std::abs(s.x0 - x) < edge_tol && std::abs(s.x1 - x) < edge_tol;
    };
    return on(g.x_min) || on(g.x_max);
  });

  for (int a = 0; a < 2; ++a) {
    const int nfx = a == 0 ? grid.nx() + 1 : grid.nx();
    const int nfy = a == 0 ? grid.ny() : grid.ny() + 1;
    for (int j = 0; j < nfy; ++j)
      for (int i = 0; i < nfx; ++i) {
        // Momentum control volume and its node.
        double xa, xb, ya, yb, xn, yn;
        if (a == 0) {
          xn = grid.x_face_position(i);
          yn = grid.y_center(j);
          xa = std::max(g.x_min, xn - 0.5 * grid.dx());
          xb = std::min(g.x_max, xn + 0.5 * grid.dx());
          ya = grid.y_face_position(j);
          yb = grid.y_face_position(j + 1);
        } else {
          xn = grid.x_center(i);
          yn = grid.y_face_position(j);
          xa = grid.x_face_position(i);
          xb = grid.x_face_position(i + 1);
          ya = std::max(g.y_min, yn - 0.5 * grid.dy());
          yb = std::min(g.y_max, yn + 0.5 * grid.dy());
        }
        double own = 0, cross = 0;
        for (const auto& s : walls) {
          double t0, t1;
          if (!clip(s, xa, xb, ya, yb, t0, t1)) continue;
          const double dx = s.x1 - s.x0, dy = s.y1 - s.y0;
          const double len = std::hypot(dx, dy);
          const double ta = (a == 0 ? dx : dy) / len, tb = (a == 0 ? dy : dx) / len;
          const double seg_len = (t1 - t0) * len;
          const double x_mid = s.x0 + 0.5 * (t0 + t1) * dx;
          const double area = grid.axisymmetric() ? seg_len * x_mid : seg_len;
          const double dist = (xn - s.x0) * s.nx_in + (yn - s.y0) * s.ny_in;
          const double d = std::max(dist, d_min);
          own += area * ta * ta / d;
          cross += area * ta * tb / d;
        }
        const int f = a == 0 ? grid.x_face(i, j) : grid.y_face(i, j);
        c.own[a][f] = own;
        c.cross[a][f] = cross;
      }
  }
  return c;
}

}  // namespace fbvv::fluid
