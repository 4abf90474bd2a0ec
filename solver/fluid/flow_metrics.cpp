// Fluid volumes, open areas and node roles (see flow_metrics.hpp).
#include "solver/fluid/flow_metrics.hpp"

#include "solver/fluid/component_layout.hpp"

namespace fbvv::fluid {

FlowMetrics flow_metrics(const StaggeredGrid& grid, const GeometryMask& mask) {
  validate_mask(mask, grid);
  FlowMetrics m;
  m.fluid_volume.resize(grid.cell_count());
  for (int j = 0; j < grid.ny(); ++j)
    for (int i = 0; i < grid.nx(); ++i)
      m.fluid_volume[grid.cell(i, j)] =
          mask.cell_fraction[grid.cell(i, j)] * grid.cell_volume(i, j);
  m.open_area[0].resize(grid.x_face_count());
  for (int j = 0; j < grid.ny(); ++j)
    for (int i = 0; i <= grid.nx(); ++i)
      m.open_area[0][grid.x_face(i, j)] =
          mask.x_aperture[grid.x_face(i, j)] * grid.x_face_area(i, j);
  m.open_area[1].resize(grid.y_face_count());
  for (int j = 0; j <= grid.ny(); ++j)
    for (int i = 0; i < grid.nx(); ++i)
      m.open_area[1][grid.y_face(i, j)] =
          mask.y_aperture[grid.y_face(i, j)] * grid.y_face_area(i, j);
  return m;
}

std::vector<NodeType> classify_nodes(const StaggeredGrid& grid, const FlowMetrics& metrics,
                                     const BoundaryConditions& bc, int axis) {
  const ComponentLayout L(grid, axis);
  std::vector<NodeType> type(grid.face_count(axis), NodeType::fixed);
  for (int l = 0; l < L.n_across(); ++l)
    for (int k = 0; k <= L.n_along(); ++k) {
      const int f = L.node(k, l);
      if (!(metrics.open_area[axis][f] > 0)) continue;  // closed: a wall
      if (k == 0 || k == L.n_along()) {
        const Side s = k == 0 ? L.side_along_low() : L.side_along_high();
        if (bc.side(s).kind[l] == BoundaryKind::pressure_outlet)
          type[f] = k == 0 ? NodeType::outlet_low : NodeType::outlet_high;
        continue;
      }
      if (metrics.fluid_volume[L.cell(k - 1, l)] > 0 || metrics.fluid_volume[L.cell(k, l)] > 0)
        type[f] = NodeType::interior;
    }
  return type;
}

TangentialCondition tangential_condition(const BoundaryConditions& bc, const FlowMetrics& metrics,
                                         const StaggeredGrid& grid, Side s, int k) {
  const auto& c = bc.side(s);
  const int n = static_cast<int>(c.kind.size());
  const int axis = normal_axis(s);
  const int k_face = outward_sign(s) > 0 ? grid.cells_along(axis) : 0;
  bool dirichlet = false, outlet = false;
  for (int f : {k - 1, k}) {
    if (f < 0 || f >= n) continue;
    const int face = axis == 0 ? grid.x_face(k_face, f) : grid.y_face(f, k_face);
    const bool open = metrics.open_area[axis][face] > 0;
    const BoundaryKind kind = open ? c.kind[f] : BoundaryKind::no_slip_wall;
    if (kind == BoundaryKind::no_slip_wall || kind == BoundaryKind::velocity_inlet)
      dirichlet = true;
    if (kind == BoundaryKind::pressure_outlet) outlet = true;
  }
  if (dirichlet) return TangentialCondition::dirichlet;
  return outlet ? TangentialCondition::zero_gradient : TangentialCondition::zero_shear;
}

}  // namespace fbvv::fluid
