// The 2D staggered (MAC) grid of the gas phase (Patankar 1980, ch. 6; Kuwagi 2000
// §2.2.1; S2 Table 2): pressure, voidage and every scalar at cell centres, the
// x (or r) velocity on the x-faces, the y (or z) velocity on the y-faces.
//
// Two coordinate systems share the code:
//  - planar x–y: volumes and areas per metre of depth (V = dx dy, A_x = dy, A_y = dx);
//  - axisymmetric r–z (x is r >= 0, y is z): volumes and areas per radian
//    (V = r_c dr dz, A_r = r_f dz, A_z = r_c dr), so every integral over the
//    revolved body is 2 pi times the value here.
// Indexing (row-major, x fastest): cell (i, j), i < nx, j < ny; x-face (i, j),
// i <= nx, j < ny (face i is the west face of cell i); y-face (i, j), i < nx, j <= ny.
#pragma once
#include <cstddef>

namespace fbvv::fluid {

enum class CoordinateSystem { planar, axisymmetric };

struct GridSpec {
  int nx = 0;        ///< cells along x (or r), >= 1
  int ny = 0;        ///< cells along y (or z), >= 1
  double x_min = 0;  ///< [m]; >= 0 for axisymmetric (r)
  double x_max = 0;  ///< [m] > x_min
  double y_min = 0;  ///< [m]
  double y_max = 0;  ///< [m] > y_min
  CoordinateSystem coordinates = CoordinateSystem::planar;
};

class StaggeredGrid {
 public:
  /// Validates the spec (throws fbvv::InputError naming the bad field).
  explicit StaggeredGrid(const GridSpec& spec);

  const GridSpec& spec() const { return spec_; }
  bool axisymmetric() const { return spec_.coordinates == CoordinateSystem::axisymmetric; }
  int nx() const { return spec_.nx; }
  int ny() const { return spec_.ny; }
  /// Cells along axis 0 (x) or 1 (y).
  int cells_along(int axis) const { return axis == 0 ? spec_.nx : spec_.ny; }
  double dx() const { return dx_; }
  double dy() const { return dy_; }
  double spacing(int axis) const { return axis == 0 ? dx_ : dy_; }

  int cell_count() const { return spec_.nx * spec_.ny; }
  int x_face_count() const { return (spec_.nx + 1) * spec_.ny; }
  int y_face_count() const { return spec_.nx * (spec_.ny + 1); }
  /// Faces normal to `axis`.
  int face_count(int axis) const { return axis == 0 ? x_face_count() : y_face_count(); }

  int cell(int i, int j) const { return i + spec_.nx * j; }
  int x_face(int i, int j) const { return i + (spec_.nx + 1) * j; }
  int y_face(int i, int j) const { return i + spec_.nx * j; }

  double x_center(int i) const { return spec_.x_min + (i + 0.5) * dx_; }
  double y_center(int j) const { return spec_.y_min + (j + 0.5) * dy_; }
  double x_face_position(int i) const { return spec_.x_min + i * dx_; }
  double y_face_position(int j) const { return spec_.y_min + j * dy_; }

  /// Nominal (unmasked) cell volume [m^3 per m depth, or per radian].
  double cell_volume(int i, int j) const;
  /// Nominal area of x-face (i, j) [m^2 per m depth, or per radian].
  double x_face_area(int i, int j) const;
  /// Nominal area of y-face (i, j).
  double y_face_area(int i, int j) const;

 private:
  GridSpec spec_;
  double dx_ = 0;
  double dy_ = 0;
};

}  // namespace fbvv::fluid
