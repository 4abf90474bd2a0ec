// Which gas cells each particle belongs to, and with what weight: the one kernel that
// both maps particle volume onto the gas cells (voidage, drag reaction) and
// interpolates gas fields back to the particles (its transpose). Using the same
// weights both ways makes the momentum exchange equal and opposite exactly
// (momentum_exchange.hpp) and conserves particle volume exactly.
//
//  cell_centre     the whole particle goes to the cell that contains its centre
//                  (Kuwagi 2000 §2.2: "n particles in the cell"); the interpolation is
//                  piecewise constant. Default: no volume leaks through the distributor
//                  or the walls, and K30's particle count n is an integer.
//  cloud_in_cell   the particle volume is split bilinearly over the (up to) four cells
//                  whose centres surround the particle centre (Hockney & Eastwood's
//                  cloud-in-cell; the volume is spread over a square of one cell
//                  width); the interpolation is bilinear, exact for fields linear in
//                  x and y between the first and the last cell centres. Outside that
//                  band (the half cell next to the domain boundary) the coordinate is
//                  clamped to the last centre, so weights stay in [0, 1] and still sum
//                  to 1. Smoother when particles are not much smaller than a cell, but
//                  the volume of a particle next to a distributor plate spreads into
//                  the plenum cell below it.
//
// Coordinates (docs/coupling.md, "Geometry"):
//  planar        the gas grid is x–y; a particle's DEM x and y are the grid's x and y
//                (gravity along -y), DEM z is the depth direction (3D slab or 2D layer).
//  axisymmetric  the gas grid is r–z with the vessel axis along DEM y through
//                x = z = 0: a particle at (x, y, z) sits at r = sqrt(x^2 + z^2) and
//                axial coordinate y. A cell-centre vector field (f_r, f_y) is, at the
//                particle, f_r r_hat + f_y e_y with r_hat = (x, 0, z) / r.
//                Axis (grids with r_min = 0): in the half cell next to the axis
//                (r < Delta r / 2) both kernels give the particle's axis-cell weight w
//                as two slots on that cell, w (1/2 + r/Delta r) with direction +r_hat
//                and w (1/2 - r/Delta r) with -r_hat (the cell's mirror image across
//                the axis, where the outward direction is -r_hat). Scalars see the
//                whole weight w on the axis cell (voidage, pressure and u_y are as
//                without the mirror), while the radial components fall linearly from
//                the axis cell's value at r = Delta r / 2 to 0 on the axis, as their
//                oddness in r requires (cloud-in-cell is then exact for f_r linear in r
//                down to the axis). At r = 0 the two slots cancel whatever r_hat is;
//                r_hat = e_x is taken there.
// Each slot k of particle i has a radial direction d_k (planar: e_x; axisymmetric:
// +-r_hat_i), so every exchange is written per slot in its cell's own r–z frame.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "solver/core/vec.hpp"
#include "solver/fluid/staggered_grid.hpp"

namespace fbvv::coupling {

enum class MappingKernel { cell_centre, cloud_in_cell };

/// Parses "cell_centre" | "cloud_in_cell" (fbvv::InputError naming `key` otherwise).
MappingKernel mapping_kernel_from_string(const std::string& s, const std::string& key);

inline constexpr int max_cells_per_particle = 4;

class ParticleCellMap {
 public:
  ParticleCellMap(const fluid::StaggeredGrid& grid, MappingKernel kernel);

  /// Recomputes the weights for the particle centres (allocates only when the particle
  /// count grows). A particle outside the grid (planar: x, y; axisymmetric: r, y)
  /// throws fbvv::InputError.
  void update(const std::vector<Vec3>& positions);

  MappingKernel kernel() const { return kernel_; }
  bool axisymmetric() const { return axisymmetric_; }
  std::size_t particle_count() const { return cell_.size() / max_cells_per_particle; }
  /// Slot s < 4 of particle i: cell index (-1: unused) and weight (0 when unused).
  int cell(std::size_t i, int s) const { return cell_[i * max_cells_per_particle + s]; }
  double weight(std::size_t i, int s) const { return weight_[i * max_cells_per_particle + s]; }
  /// Radial direction d of slot s of particle i (planar e_x; axisymmetric +-r_hat).
  Vec3 radial_direction(std::size_t i, int s) const {
    return mirrored_[i * max_cells_per_particle + s] ? Vec3(-radial_[i]) : radial_[i];
  }
  /// r_hat of particle i (planar e_x).
  const Vec3& radial_unit(std::size_t i) const { return radial_[i]; }
  /// The third direction of particle i: azimuthal r_hat x e_y = (-z, 0, x) / r
  /// (axisymmetric), the depth e_z (planar).
  Vec3 azimuthal_unit(std::size_t i) const {
    return axisymmetric_ ? Vec3(-radial_[i].z(), 0.0, radial_[i].x()) : Vec3::UnitZ();
  }
  /// A velocity or force with the component the gas grid does not resolve: planar
  /// drops z (the depth), axisymmetric keeps everything (the azimuthal part is real).
  Vec3 in_gas_frame(const Vec3& v) const { return axisymmetric_ ? v : Vec3(v.x(), v.y(), 0.0); }

  /// Transposed mapping: sum_i w_ic q_i per cell (out resized to the cell count).
  void scatter(const std::vector<double>& per_particle, std::vector<double>& per_cell) const;
  /// Interpolation of a scalar: sum_c w_ic f_c per particle.
  double gather(std::size_t i, const double* per_cell) const;
  /// Interpolation of a cell-centre vector field (grid components x or r, y):
  /// sum_k w_k (f_r,c(k) d_k + f_y,c(k) e_y).
  Vec3 gather_vector(std::size_t i, const double* f_r, const double* f_y) const;

 private:
  const fluid::StaggeredGrid* grid_;
  MappingKernel kernel_;
  bool axisymmetric_ = false;
  bool has_axis_ = false;  ///< axisymmetric with r_min = 0
  std::vector<int> cell_;
  std::vector<double> weight_;
  std::vector<unsigned char> mirrored_;  ///< per slot: direction -r_hat
  std::vector<Vec3> radial_;             ///< per particle
};

}  // namespace fbvv::coupling
