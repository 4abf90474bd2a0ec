// Everything the SIMPLE pieces read and write: the configuration (grid, mask,
// metrics, boundary conditions, properties), the gas fields, the per-cell inputs from
// the particle phase, and the per-iteration face quantities. Owned by GasSolver
// (simple_solver.hpp); the assembly functions take it by reference.
#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "solver/fluid/boundary_conditions.hpp"
#include "solver/fluid/cut_wall_shear.hpp"
#include "solver/fluid/flow_metrics.hpp"
#include "solver/fluid/gas_model.hpp"
#include "solver/fluid/geometry_mask.hpp"
#include "solver/fluid/staggered_grid.hpp"

namespace fbvv::fluid {

struct GasState {
  GasState(const StaggeredGrid& g, GeometryMask m, CutWallShear s, BoundaryConditions b,
           GasProperties gp, GasPhysics ph);

  // Configuration.
  StaggeredGrid grid;
  GeometryMask mask;
  FlowMetrics metrics;
  CutWallShear shear;
  BoundaryConditions bc;
  GasProperties gas;
  GasPhysics physics;
  std::vector<NodeType> node_type[2];
  std::vector<TangentialCondition> tangential[4];  ///< per side, per tangential node

  // Gas fields: interstitial velocity on the faces, pressure at the cell centres.
  Eigen::VectorXd velocity[2];
  Eigen::VectorXd velocity_old[2];  ///< previous time level
  Eigen::VectorXd pressure;

  // Particle-phase inputs per cell.
  Eigen::VectorXd voidage;               ///< eps at the new time level
  Eigen::VectorXd voidage_old;           ///< eps at the previous time level
  Eigen::VectorXd drag_coefficient;      ///< beta [kg/(m^3 s)]: source -beta (u - v_p)
  Eigen::VectorXd particle_velocity[2];  ///< v_p [m/s]
  Eigen::VectorXd cell_source[2];        ///< explicit momentum source [N/m^3]
  Eigen::VectorXd face_source[2];        ///< explicit source at the velocity nodes [N/m^3]

  // Derived, per iteration.
  Eigen::VectorXd face_voidage[2];          ///< eps at the faces (new level)
  Eigen::VectorXd face_voidage_old[2];      ///< eps at the faces (old level)
  Eigen::VectorXd flux[2];                  ///< mass flux rho eps u A through each face [kg/s]
  Eigen::VectorXd divergence;               ///< div u per cell [1/s] (geometric, without eps)
  Eigen::VectorXd pressure_coefficient[2];  ///< SIMPLE d = eps V / (delta a_P) [m^3 s/kg]
  double inv_dt = 0;                        ///< 1/dt, 0 for a steady solve
};

}  // namespace fbvv::fluid
