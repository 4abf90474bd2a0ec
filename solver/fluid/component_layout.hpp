// Index maps that let one piece of code assemble either velocity component. For the
// component along axis a (0: u on x-faces, 1: v on y-faces) a node is (k, l): k in
// [0, n_a] along a (the face index), l in [0, n_b) across. Its control volume spans
// the halves of cells k-1 and k along a; its tangential faces sit on the faces of the
// other axis (b) at across-index l and l + 1.
#pragma once
#include "solver/fluid/boundary_conditions.hpp"
#include "solver/fluid/five_point_system.hpp"
#include "solver/fluid/staggered_grid.hpp"

namespace fbvv::fluid {

class ComponentLayout {
 public:
  ComponentLayout(const StaggeredGrid& grid, int axis)
      : grid_(&grid),
        a_(axis),
        n_along_(grid.cells_along(axis)),
        n_across_(grid.cells_along(1 - axis)) {}

  int axis() const { return a_; }
  int n_along() const { return n_along_; }
  int n_across() const { return n_across_; }
  double h_along() const { return grid_->spacing(a_); }
  double h_across() const { return grid_->spacing(1 - a_); }

  /// Face index of node (k, l) among the faces normal to a (= its lattice row).
  int node(int k, int l) const { return a_ == 0 ? grid_->x_face(k, l) : grid_->y_face(l, k); }
  /// Cell k along a, l across.
  int cell(int k, int l) const { return a_ == 0 ? grid_->cell(k, l) : grid_->cell(l, k); }
  /// Face of the other axis b belonging to cell column k (along a) at across-face m.
  int other_face(int k, int m) const { return a_ == 0 ? grid_->y_face(k, m) : grid_->x_face(m, k); }
  /// Lattice neighbour directions of the five-point system.
  Neighbour along_minus() const { return a_ == 0 ? Neighbour::minus0 : Neighbour::minus1; }
  Neighbour along_plus() const { return a_ == 0 ? Neighbour::plus0 : Neighbour::plus1; }
  Neighbour across_minus() const { return a_ == 0 ? Neighbour::minus1 : Neighbour::minus0; }
  Neighbour across_plus() const { return a_ == 0 ? Neighbour::plus1 : Neighbour::plus0; }
  /// Lattice dimensions of the component's system.
  int lattice_m0() const { return a_ == 0 ? grid_->nx() + 1 : grid_->nx(); }
  int lattice_m1() const { return a_ == 0 ? grid_->ny() : grid_->ny() + 1; }

  Side side_along_low() const { return a_ == 0 ? Side::west : Side::south; }
  Side side_along_high() const { return a_ == 0 ? Side::east : Side::north; }
  Side side_across_low() const { return a_ == 0 ? Side::south : Side::west; }
  Side side_across_high() const { return a_ == 0 ? Side::north : Side::east; }

 private:
  const StaggeredGrid* grid_;
  int a_;
  int n_along_;
  int n_across_;
};

}  // namespace fbvv::fluid
