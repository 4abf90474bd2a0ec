// Construction of the gas-phase state (see gas_state.hpp).
#include "solver/fluid/gas_state.hpp"

namespace fbvv::fluid {

GasState::GasState(const StaggeredGrid& g, GeometryMask m, CutWallShear s, BoundaryConditions b,
                   GasProperties gp, GasPhysics ph)
    : grid(g),
      mask(std::move(m)),
      metrics(flow_metrics(grid, mask)),
      shear(std::move(s)),
      bc(std::move(b)),
      gas(gp),
      physics(ph) {
  const int nc = grid.cell_count();
  for (int a = 0; a < 2; ++a) {
    const int nf = grid.face_count(a);
    node_type[a] = classify_nodes(grid, metrics, bc, a);
    velocity[a] = velocity_old[a] = Eigen::VectorXd::Zero(nf);
    face_voidage[a] = face_voidage_old[a] = Eigen::VectorXd::Ones(nf);
    flux[a] = pressure_coefficient[a] = face_source[a] = Eigen::VectorXd::Zero(nf);
    particle_velocity[a] = cell_source[a] = Eigen::VectorXd::Zero(nc);
  }
  for (int k = 0; k < 4; ++k) {
    const Side side = static_cast<Side>(k);
    const int n = bc.face_count(side);
    tangential[k].resize(n + 1);
    for (int t = 0; t <= n; ++t)
      tangential[k][t] = tangential_condition(bc, metrics, grid, side, t);
  }
  pressure = Eigen::VectorXd::Zero(nc);
  voidage = voidage_old = Eigen::VectorXd::Ones(nc);
  drag_coefficient = divergence = Eigen::VectorXd::Zero(nc);
}

}  // namespace fbvv::fluid
