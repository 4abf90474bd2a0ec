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
// Coordinates: the gas grid is planar x–y; a particle's DEM x and y are the grid's x
// and y (gravity along -y), DEM z is the depth direction (3D slab or 2D layer).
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
  /// Throws fbvv::InputError for an axisymmetric grid (the DEM coupling is planar).
  ParticleCellMap(const fluid::StaggeredGrid& grid, MappingKernel kernel);

  /// Recomputes the weights for the particle centres (allocates only when the particle
  /// count grows). A particle outside the grid throws fbvv::InputError.
  void update(const std::vector<Vec3>& positions);

  MappingKernel kernel() const { return kernel_; }
  std::size_t particle_count() const { return cell_.size() / max_cells_per_particle; }
  /// Slot s < 4 of particle i: cell index (-1: unused) and weight (0 when unused).
  int cell(std::size_t i, int s) const { return cell_[i * max_cells_per_particle + s]; }
  double weight(std::size_t i, int s) const { return weight_[i * max_cells_per_particle + s]; }

  /// Transposed mapping: sum_i w_ic q_i per cell (out resized to the cell count).
  void scatter(const std::vector<double>& per_particle, std::vector<double>& per_cell) const;
  /// Interpolation: sum_c w_ic f_c per particle.
  double gather(std::size_t i, const double* per_cell) const;

 private:
  const fluid::StaggeredGrid* grid_;
  MappingKernel kernel_;
  std::vector<int> cell_;
  std::vector<double> weight_;
};

}  // namespace fbvv::coupling
