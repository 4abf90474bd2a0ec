// The [cone] table and the vessel's walls (see cone_section.hpp).
#include "solver/io/cone_section.hpp"

#include <fmt/core.h>

#include <cmath>

#include "solver/core/constants.hpp"

namespace fbvv::io {

using detail::num;

ConeVessel read_cone(TableReader t) {
  ConeVessel v;
  v.enabled = true;
  ConeGeometry& g = v.geometry;
  if (auto d = t.number("inlet_diameter")) g.inlet_radius = 0.5 * *d;
  if (auto d = t.number("top_diameter")) g.top_radius = 0.5 * *d;
  g.included_angle_deg = t.number("included_angle_deg").value_or(g.included_angle_deg);
  g.column_height = t.number("column_height").value_or(g.column_height);
  g.base_height = t.number("base_height").value_or(g.base_height);
  v.lid = t.boolean("lid").value_or(v.lid);
  v.sector_angle_deg = t.number("sector_angle_deg").value_or(v.sector_angle_deg);
  v.wall_friction = t.number("wall_friction").value_or(v.wall_friction);
  if (v.wall_friction < 0 && t.find("wall_friction") != nullptr)
    t.fail("wall_friction",
           fmt::format("found {}; allowed: a friction coefficient >= 0", num(v.wall_friction)));
  v.wall_cohesive = t.boolean("wall_cohesive").value_or(v.wall_cohesive);
  t.finish();
  return v;
}

std::vector<WallSpec> vessel_walls(const ConeVessel& v) {
  const ConeGeometry& g = v.geometry;
  const Vec3 axis = Vec3::UnitY();
  const Vec3 base(0, g.base_height, 0);
  const double hc = g.cone_height();
  auto vessel_wall = [&](std::string name) {
    WallSpec w;
    w.name = std::move(name);
    w.friction = v.wall_friction;
    w.cohesive = v.wall_cohesive;
    return w;
  };
  std::vector<WallSpec> walls;
  WallSpec distributor = vessel_wall("distributor");
  distributor.point = base;
  distributor.normal = axis;
  walls.push_back(distributor);
  WallSpec cone = vessel_wall("cone");
  cone.point = base;
  cone.normal = axis;
  cone.frustum = FrustumSurface{base, axis, g.inlet_radius, std::tan(g.half_angle()), hc};
  walls.push_back(cone);
  if (g.column_height > hc) {
    WallSpec column = vessel_wall("column");
    column.point = base + hc * axis;
    column.normal = axis;
    column.frustum =
        FrustumSurface{base + hc * axis, axis, g.top_radius, 0.0, g.column_height - hc};
    walls.push_back(column);
  }
  if (v.lid) {
    WallSpec lid = vessel_wall("lid");
    lid.point = base + g.column_height * axis;
    lid.normal = -axis;
    walls.push_back(lid);
  }
  if (v.sector_angle_deg < 360) {
    const double a = v.sector_angle_deg * constants::pi / 180.0;
    for (int k = 0; k < 2; ++k) {
      WallSpec side;
      side.name = k == 0 ? "sector_start" : "sector_end";
      side.point = base;
      // Inward normals: +z at azimuth 0, (sin a, 0, -cos a) at azimuth a.
      side.normal = k == 0 ? Vec3(0, 0, 1) : Vec3(std::sin(a), 0, -std::cos(a));
      side.friction = 0;
      side.cohesive = false;
      walls.push_back(side);
    }
  }
  return walls;
}

void check_cone(const Case& c, const Checker& ck) {
  const ConeVessel& v = c.cone;
  if (!v.enabled) return;
  const ConeGeometry& g = v.geometry;
  ck.require(c.simulation.dimension == 3, "cone",
             "needs simulation.dimension = 3 (the particles fill a three-dimensional cone)");
  ck.positive(2 * g.inlet_radius, "cone.inlet_diameter", "the distributor diameter [m]");
  ck.require(std::isfinite(g.top_radius) && g.top_radius > g.inlet_radius, "cone.top_diameter",
             fmt::format("found {} m; allowed: a diameter larger than cone.inlet_diameter = {} m "
                         "(the cone widens upwards)",
                         num(2 * g.top_radius), num(2 * g.inlet_radius)));
  ck.require(
      std::isfinite(g.included_angle_deg) && g.included_angle_deg > 0 && g.included_angle_deg < 180,
      "cone.included_angle_deg",
      fmt::format("found {}; allowed: 0 < gamma < 180 degrees (the full cone angle)",
                  num(g.included_angle_deg)));
  const double hc = g.cone_height();
  ck.require(std::isfinite(g.column_height) && g.column_height >= hc * (1 - 1e-12),
             "cone.column_height",
             fmt::format("found {} m; allowed: at least the cone's own height {} m (= (D_o - "
                         "D_i) / (2 tan(gamma/2)) for the diameters and angle given)",
                         num(g.column_height), num(hc)));
  ck.require(std::isfinite(g.base_height), "cone.base_height", "must be a finite height [m]");
  const double s = v.sector_angle_deg;
  ck.require(std::isfinite(s) && ((s > 0 && s <= 180) || s == 360), "cone.sector_angle_deg",
             fmt::format("found {}; allowed: 360 (the full cone) or a sector of 0 < angle <= 180 "
                         "degrees (a sector wider than a half cone is not convex)",
                         num(s)));
  ck.require(!std::isnan(v.wall_friction), "cone.wall_friction",
             "allowed: a friction coefficient >= 0");
  // The DEM box must hold the vessel (it bounds the neighbour grid, and a particle
  // outside it stops the run).
  const Vec3 lo(-g.top_radius, g.base_height, -g.top_radius);
  const Vec3 hi(g.top_radius, g.base_height + g.column_height, g.top_radius);
  const double tol = 1e-9 * g.column_height;
  for (int k = 0; k < 3; ++k) {
    const char* axis = k == 0 ? "x" : (k == 1 ? "y" : "z");
    ck.require(c.domain.min[k] <= lo[k] + tol && c.domain.max[k] >= hi[k] - tol, "domain.min",
               fmt::format("the domain box {} .. {} does not hold the cone vessel in {}: it needs "
                           "{} <= {} and {} >= {} (the vessel spans {} .. {} m)",
                           detail::vec(c.domain.min), detail::vec(c.domain.max), axis, axis,
                           num(lo[k]), axis, num(hi[k]), num(lo[k]), num(hi[k])));
  }
}

}  // namespace fbvv::io
