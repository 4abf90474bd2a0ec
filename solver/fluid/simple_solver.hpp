// The gas-phase solver: the locally averaged equations (gas_model.hpp) on the
// staggered grid, pressure–velocity coupling by SIMPLE (Patankar 1980 §6.7), implicit
// (backward Euler) time steps or a steady solve.
//
// Coupling interface (one value per cell, set before each step):
//   voidage            eps at the new time level (the old level is kept, so d(eps)/dt
//                      enters continuity and the momentum storage)
//   drag               beta [kg/(m^3 s)] and the mean particle velocity v_p: the gas
//                      feels -beta (u - v_p) per unit volume, treated implicitly in u
//                      (stable for the stiff drag of dense beds)
//   momentum source    any further force per unit volume on the gas [N/m^3]
// Out: interstitial gas velocity on the faces (and interpolated to cell centres) and
// the pressure at the cell centres.
//
// One SIMPLE iteration: assemble and solve both momentum components (in increment
// form, BiCGSTAB), solve the pressure correction (sparse LDL^T or CG), correct p, u
// and the fluxes. Converged when both momentum residuals (momentum_assembly.hpp) and
// the largest cell mass imbalance of the predicted velocities, relative to the
// throughput, are below their tolerances.
#pragma once
#include <Eigen/Core>

#include "solver/fluid/five_point_system.hpp"
#include "solver/fluid/gas_state.hpp"

namespace fbvv::fluid {

struct SimpleSettings {
  double velocity_relaxation = 0.7;  ///< alpha_u in (0, 1)
  double pressure_relaxation = 0.3;  ///< alpha_p in (0, 1]
  /// SIMPLEC's consistent velocity correction (Van Doormaal & Raithby 1984) instead of
  /// Patankar's SIMPLE; use it with pressure_relaxation = 1.
  bool consistent = false;
  int max_iterations = 500;          ///< per time step (or steady solve), >= 1
  double momentum_tolerance = 1e-8;  ///< scaled momentum residual, > 0
  double mass_tolerance = 1e-8;      ///< max cell imbalance / throughput, > 0
  PressureSolverKind pressure_solver = PressureSolverKind::direct;
  double linear_tolerance = 1e-3;  ///< relative, on each increment (iterative solvers)
  int linear_max_iterations = 2000;
};

struct SimpleReport {
  int iterations = 0;
  bool converged = false;
  double momentum_residual[2] = {0, 0};
  double mass_residual = 0;        ///< of the predicted velocities, last iteration
  double final_mass_residual = 0;  ///< of the returned (corrected) fields
};

class GasSolver {
 public:
  /// Validates everything (fbvv::InputError naming the parameter). The gas starts at
  /// rest at the mean outlet pressure (0 without an outlet); set_fields changes that.
  GasSolver(const StaggeredGrid& grid, GeometryMask mask, CutWallShear cut_wall,
            BoundaryConditions boundary, GasProperties gas, GasPhysics physics,
            SimpleSettings settings);

  const StaggeredGrid& grid() const { return state_.grid; }
  const GasState& state() const { return state_; }
  const SimpleSettings& settings() const { return settings_; }

  // --- inputs, per cell ---
  void set_voidage(const Eigen::VectorXd& eps);
  /// Both time levels (the initial condition; no d(eps)/dt in the next step).
  void set_initial_voidage(const Eigen::VectorXd& eps);
  void set_drag(const Eigen::VectorXd& beta, const Eigen::VectorXd& particle_u,
                const Eigen::VectorXd& particle_v);
  void set_cell_momentum_source(const Eigen::VectorXd& sx, const Eigen::VectorXd& sy);
  /// Source at the velocity nodes directly [N/m^3] (manufactured solutions).
  void set_face_momentum_source(const Eigen::VectorXd& su, const Eigen::VectorXd& sv);
  /// New boundary values of the same kinds (inlet ramps, outlet pressure).
  void set_boundary_values(const BoundaryConditions& bc);
  /// Initial fields (interstitial face velocities, pressure); sizes are checked.
  void set_fields(const Eigen::VectorXd& u, const Eigen::VectorXd& v, const Eigen::VectorXd& p);

  // --- solving ---
  /// One backward-Euler step of dt [s] > 0 from the current fields.
  SimpleReport advance(double dt);
  /// The steady state (no time derivatives), iterated from the current fields.
  SimpleReport solve_steady();

  // --- outputs ---
  const Eigen::VectorXd& velocity(int axis) const { return state_.velocity[axis]; }
  const Eigen::VectorXd& pressure() const { return state_.pressure; }
  /// Component `axis` of the interstitial velocity at the cell centres (mean of the
  /// two faces).
  Eigen::VectorXd cell_velocity(int axis) const;
  /// Cell mass imbalances of the current fields [kg/s].
  Eigen::VectorXd mass_imbalance() const;

 private:
  SimpleReport iterate();

  GasState state_;
  SimpleSettings settings_;
  FivePointSystem momentum_system_[2];
  FivePointSystem pressure_system_;
  MomentumLinearSolver momentum_solver_[2];
  PressureLinearSolver pressure_solver_;
  Eigen::VectorXd p_correction_;
  bool parallel_ = false;  ///< predict the two momentum components on two threads
};

void validate_simple(const SimpleSettings& s);

}  // namespace fbvv::fluid
