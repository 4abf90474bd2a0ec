// SIMPLE driver of the gas phase (see simple_solver.hpp).
#include "solver/fluid/simple_solver.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>

#include "common/error.hpp"
#include "solver/fluid/component_layout.hpp"
#include "solver/fluid/face_fields.hpp"
#include "solver/fluid/momentum_assembly.hpp"
#include "solver/fluid/pressure_correction.hpp"

namespace fbvv::fluid {
namespace {

/// Residual of the pressure correction accepted by the direct solver, as a fraction of
/// mass_tolerance x the reference mass flow.
constexpr double kPressureImbalanceFraction = 1e-3;

void check_cells(const Eigen::VectorXd& x, const StaggeredGrid& g, const char* name) {
  if (x.size() != g.cell_count())
    throw InputError(std::string("gas solver: ") + name + " needs one value per cell (" +
                     std::to_string(g.cell_count()) + "), got " + std::to_string(x.size()));
  if (!x.allFinite()) throw InputError(std::string("gas solver: ") + name + " must be finite");
}

void check_faces(const Eigen::VectorXd& x, int n, const char* name) {
  if (x.size() != n)
    throw InputError(std::string("gas solver: ") + name + " needs " + std::to_string(n) +
                     " values, got " + std::to_string(x.size()));
  if (!x.allFinite()) throw InputError(std::string("gas solver: ") + name + " must be finite");
}

}  // namespace

void validate_simple(const SimpleSettings& s) {
  if (!(s.velocity_relaxation > 0 && s.velocity_relaxation < 1))
    throw InputError("SIMPLE: velocity_relaxation must be in (0, 1)");
  if (!(s.pressure_relaxation > 0 && s.pressure_relaxation <= 1))
    throw InputError("SIMPLE: pressure_relaxation must be in (0, 1]");
  if (s.max_iterations < 1) throw InputError("SIMPLE: max_iterations must be >= 1");
  if (!(s.momentum_tolerance > 0)) throw InputError("SIMPLE: momentum_tolerance must be > 0");
  if (!(s.mass_tolerance > 0)) throw InputError("SIMPLE: mass_tolerance must be > 0");
  if (!(s.linear_tolerance > 0 && s.linear_tolerance < 1))
    throw InputError("SIMPLE: linear_tolerance must be in (0, 1)");
  if (s.linear_max_iterations < 1) throw InputError("SIMPLE: linear_max_iterations must be >= 1");
}

namespace {
GasState make_state(const StaggeredGrid& grid, GeometryMask mask, CutWallShear cut_wall,
                    BoundaryConditions boundary, const GasProperties& gas,
                    const GasPhysics& physics, const SimpleSettings& settings) {
  validate_gas(gas);
  validate_physics(physics, grid.axisymmetric());
  boundary.validate(grid);
  validate_simple(settings);
  if (mask.cell_fraction.empty()) mask = open_mask(grid);
  if (cut_wall.own[0].empty()) cut_wall = no_cut_wall_shear(grid);
  for (int a = 0; a < 2; ++a)
    if (cut_wall.own[a].size() != static_cast<std::size_t>(grid.face_count(a)) ||
        cut_wall.cross[a].size() != static_cast<std::size_t>(grid.face_count(a)))
      throw InputError("gas solver: cut_wall coefficients do not fit the grid");
  return GasState(grid, std::move(mask), std::move(cut_wall), std::move(boundary), gas, physics);
}
}  // namespace

GasSolver::GasSolver(const StaggeredGrid& grid, GeometryMask mask, CutWallShear cut_wall,
                     BoundaryConditions boundary, GasProperties gas, GasPhysics physics,
                     SimpleSettings settings)
    : state_(make_state(grid, std::move(mask), std::move(cut_wall), std::move(boundary), gas,
                        physics, settings)),
      settings_(settings),
      momentum_system_{FivePointSystem(grid.nx() + 1, grid.ny()),
                       FivePointSystem(grid.nx(), grid.ny() + 1)},
      pressure_system_(grid.nx(), grid.ny()),
      pressure_solver_(settings.pressure_solver),
      p_correction_(Eigen::VectorXd::Zero(grid.cell_count())) {
  // Start from the outlet pressure: a pressure far from it makes the first momentum
  // predictor of a steady solve (no inertia yet to resist it) arbitrarily large.
  double p_sum = 0;
  int p_count = 0;
  for (int k = 0; k < 4; ++k) {
    const auto& c = state_.bc.side(static_cast<Side>(k));
    for (std::size_t f = 0; f < c.kind.size(); ++f)
      if (c.kind[f] == BoundaryKind::pressure_outlet) p_sum += c.pressure[f], ++p_count;
  }
  state_.pressure.setConstant(p_count > 0 ? p_sum / p_count : 0.0);
  update_face_voidage(state_);
  apply_fixed_values(state_);
  update_fluxes(state_);
}

void GasSolver::set_voidage(const Eigen::VectorXd& eps) {
  check_cells(eps, grid(), "voidage");
  for (int c = 0; c < eps.size(); ++c)
    if (!(eps[c] > 0 && eps[c] <= 1))
      throw InputError("gas solver: voidage must lie in (0, 1] (cell " + std::to_string(c) + ": " +
                       std::to_string(eps[c]) + ")");
  state_.voidage = eps;
  update_face_voidage(state_);
  apply_fixed_values(state_);
  update_fluxes(state_);
}

void GasSolver::set_initial_voidage(const Eigen::VectorXd& eps) {
  set_voidage(eps);
  state_.voidage_old = eps;
  update_face_voidage(state_);
}

void GasSolver::set_drag(const Eigen::VectorXd& beta, const Eigen::VectorXd& pu,
                         const Eigen::VectorXd& pv) {
  check_cells(beta, grid(), "drag coefficient beta");
  check_cells(pu, grid(), "particle velocity x");
  check_cells(pv, grid(), "particle velocity y");
  if (beta.minCoeff() < 0) throw InputError("gas solver: drag coefficient beta must be >= 0");
  state_.drag_coefficient = beta;
  state_.particle_velocity[0] = pu;
  state_.particle_velocity[1] = pv;
}

void GasSolver::set_cell_momentum_source(const Eigen::VectorXd& sx, const Eigen::VectorXd& sy) {
  check_cells(sx, grid(), "momentum source x");
  check_cells(sy, grid(), "momentum source y");
  state_.cell_source[0] = sx;
  state_.cell_source[1] = sy;
}

void GasSolver::set_face_momentum_source(const Eigen::VectorXd& su, const Eigen::VectorXd& sv) {
  check_faces(su, grid().x_face_count(), "face momentum source x");
  check_faces(sv, grid().y_face_count(), "face momentum source y");
  state_.face_source[0] = su;
  state_.face_source[1] = sv;
}

void GasSolver::set_boundary_values(const BoundaryConditions& bc) {
  bc.validate(grid());
  for (int k = 0; k < 4; ++k)
    if (bc.side(static_cast<Side>(k)).kind != state_.bc.side(static_cast<Side>(k)).kind)
      throw InputError("gas solver: set_boundary_values cannot change the kind of a face (side " +
                       to_string(static_cast<Side>(k)) + ")");
  state_.bc = bc;
  apply_fixed_values(state_);
  update_fluxes(state_);
}

void GasSolver::set_fields(const Eigen::VectorXd& u, const Eigen::VectorXd& v,
                           const Eigen::VectorXd& p) {
  check_faces(u, grid().x_face_count(), "initial u");
  check_faces(v, grid().y_face_count(), "initial v");
  check_cells(p, grid(), "initial pressure");
  state_.velocity[0] = u;
  state_.velocity[1] = v;
  state_.pressure = p;
  apply_fixed_values(state_);
  update_fluxes(state_);
}

SimpleReport GasSolver::advance(double dt) {
  if (!(dt > 0) || !std::isfinite(dt)) throw InputError("gas solver: time step dt must be > 0");
  state_.inv_dt = 1.0 / dt;
  for (int a = 0; a < 2; ++a) state_.velocity_old[a] = state_.velocity[a];
  update_face_voidage(state_);
  const SimpleReport rep = iterate();
  state_.voidage_old = state_.voidage;
  update_face_voidage(state_);
  return rep;
}

SimpleReport GasSolver::solve_steady() {
  state_.inv_dt = 0;
  return iterate();
}

SimpleReport GasSolver::iterate() {
  parallel_ = omp_get_max_threads() > 1 && !omp_in_parallel();
  SimpleReport rep;
  apply_fixed_values(state_);
  update_fluxes(state_);
  for (int it = 1; it <= settings_.max_iterations; ++it) {
    rep.iterations = it;
    update_divergence(state_);
    MomentumAssembly m[2];
    std::exception_ptr failure[2];
    auto predict = [&](int a) {
      try {
        auto& sys = momentum_system_[a];
        m[a] =
            assemble_momentum(state_, a, settings_.velocity_relaxation, settings_.consistent, sys);
        // Increment form: A du = b - A u, so the outer convergence is not limited by
        // the inner tolerance.
        Eigen::VectorXd rhs = sys.residual(state_.velocity[a]);
        sys.rhs().swap(rhs);
        Eigen::VectorXd du = Eigen::VectorXd::Zero(sys.size());
        if (sys.rhs().squaredNorm() > 0)
          momentum_solver_[a].solve(sys, du, settings_.linear_tolerance,
                                    settings_.linear_max_iterations);
        state_.velocity[a] += du;
      } catch (...) {
        failure[a] = std::current_exception();
      }
    };
    // Without viscous stresses the v equations read nothing the u update changes (the
    // fluxes are updated after both), so the components are predicted at once on two
    // threads, with the same result as one after the other.
    const bool independent = !(state_.physics.viscous_stress && state_.gas.viscosity > 0);
#pragma omp parallel for num_threads(2) schedule(static, 1) if (independent && parallel_)
    for (int a = 0; a < 2; ++a) predict(a);
    for (const auto& f : failure)
      if (f) std::rethrow_exception(f);
    const double scale = std::max(m[0].scale_sum, m[1].scale_sum);
    for (int a = 0; a < 2; ++a)
      rep.momentum_residual[a] = scale > 0 ? m[a].residual_sum / scale : 0.0;
    update_fluxes(state_);
    rep.mass_residual = assemble_pressure_correction(state_, pressure_system_);
    p_correction_.setZero();
    // The remaining imbalance of the corrected fluxes (the correction's residual) need
    // only lie well below the mass tolerance: a thousandth of it, as a 2-norm.
    const double imbalance_limit =
        kPressureImbalanceFraction * settings_.mass_tolerance * reference_mass_flow(state_);
    pressure_solver_.solve(pressure_system_, p_correction_, settings_.linear_tolerance * 1e-3,
                           settings_.linear_max_iterations, imbalance_limit);
    apply_pressure_correction(state_, p_correction_, settings_.pressure_relaxation);
    if (!state_.velocity[0].allFinite() || !state_.velocity[1].allFinite() ||
        !state_.pressure.allFinite())
      throw NumericalError("gas solver: SIMPLE diverged (non-finite fields) at iteration " +
                           std::to_string(it));
    if (rep.momentum_residual[0] <= settings_.momentum_tolerance &&
        rep.momentum_residual[1] <= settings_.momentum_tolerance &&
        rep.mass_residual <= settings_.mass_tolerance) {
      rep.converged = true;
      break;
    }
  }
  const double ref = reference_mass_flow(state_);
  const double worst = fluid::mass_imbalance(state_).cwiseAbs().maxCoeff();
  rep.final_mass_residual = ref > 0 ? worst / ref : worst;
  return rep;
}

Eigen::VectorXd GasSolver::cell_velocity(int axis) const {
  const ComponentLayout L(grid(), axis);
  Eigen::VectorXd out(grid().cell_count());
  for (int l = 0; l < L.n_across(); ++l)
    for (int k = 0; k < L.n_along(); ++k)
      out[L.cell(k, l)] =
          0.5 * (state_.velocity[axis][L.node(k, l)] + state_.velocity[axis][L.node(k + 1, l)]);
  return out;
}

Eigen::VectorXd GasSolver::mass_imbalance() const {
  return fluid::mass_imbalance(state_);
}

}  // namespace fbvv::fluid
