// SIMPLE pressure correction (see pressure_correction.hpp).
#include "solver/fluid/pressure_correction.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "solver/fluid/component_layout.hpp"
#include "solver/fluid/face_fields.hpp"

namespace fbvv::fluid {

Eigen::VectorXd mass_imbalance(const GasState& s) {
  const auto& g = s.grid;
  const auto& V = s.metrics.fluid_volume;
  Eigen::VectorXd out = Eigen::VectorXd::Zero(g.cell_count());
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i) {
      const int c = g.cell(i, j);
      if (!(V[c] > 0)) continue;
      double m = s.flux[0][g.x_face(i + 1, j)] - s.flux[0][g.x_face(i, j)] +
                 s.flux[1][g.y_face(i, j + 1)] - s.flux[1][g.y_face(i, j)];
      if (s.inv_dt > 0) m += s.gas.density * V[c] * (s.voidage[c] - s.voidage_old[c]) * s.inv_dt;
      out[c] = m;
    }
  return out;
}

double reference_mass_flow(const GasState& s) {
  const auto& g = s.grid;
  double boundary = 0, largest = 0;
  for (int a = 0; a < 2; ++a) {
    const ComponentLayout L(g, a);
    for (int l = 0; l < L.n_across(); ++l) {
      boundary += std::abs(s.flux[a][L.node(0, l)]) + std::abs(s.flux[a][L.node(L.n_along(), l)]);
    }
    largest = std::max(largest, s.flux[a].cwiseAbs().maxCoeff());
  }
  return std::max(0.5 * boundary, largest);
}

double assemble_pressure_correction(const GasState& s, FivePointSystem& sys) {
  const auto& g = s.grid;
  const auto& V = s.metrics.fluid_volume;
  const double rho = s.gas.density;
  sys.clear();
  const Eigen::VectorXd imbalance = mass_imbalance(s);
  std::vector<char> active(g.cell_count(), 0);
  auto k_face = [&](int a, int f) {
    return rho * s.face_voidage[a][f] * s.metrics.open_area[a][f] * s.pressure_coefficient[a][f];
  };
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i) {
      const int c = g.cell(i, j);
      double diag = 0;
      if (V[c] > 0) {
        struct FaceRef {
          int axis, face;
          bool has_neighbour;
          Neighbour dir;
        };
        const FaceRef faces[4] = {{0, g.x_face(i, j), i > 0, Neighbour::minus0},
                                  {0, g.x_face(i + 1, j), i + 1 < g.nx(), Neighbour::plus0},
                                  {1, g.y_face(i, j), j > 0, Neighbour::minus1},
                                  {1, g.y_face(i, j + 1), j + 1 < g.ny(), Neighbour::plus1}};
        for (const auto& f : faces) {
          const double kf = k_face(f.axis, f.face);
          if (!(kf > 0)) continue;
          diag += kf;
          if (f.has_neighbour) sys.coeff(c, f.dir) = -kf;
        }
      }
      if (diag > 0) {
        active[c] = 1;
        sys.coeff(c, Neighbour::diag) = diag;
        sys.rhs()[c] = -imbalance[c];
      } else {
        sys.coeff(c, Neighbour::diag) = 1.0;  // solid or enclosed cell: p' = 0
        sys.rhs()[c] = 0;
      }
    }
  if (!s.bc.has_pressure_outlet()) {
    // Pin the first fluid cell: identity row, and no coupling to it (symmetric).
    for (int c = 0; c < g.cell_count(); ++c) {
      if (!active[c]) continue;
      for (Neighbour n :
           {Neighbour::minus0, Neighbour::plus0, Neighbour::minus1, Neighbour::plus1}) {
        if (!sys.has(c, n)) continue;
        sys.coeff(c, n) = 0;
        const int other = sys.neighbour_row(c, n);
        const Neighbour back = n == Neighbour::minus0   ? Neighbour::plus0
                               : n == Neighbour::plus0  ? Neighbour::minus0
                               : n == Neighbour::minus1 ? Neighbour::plus1
                                                        : Neighbour::minus1;
        sys.coeff(other, back) = 0;
      }
      sys.coeff(c, Neighbour::diag) = 1.0;
      sys.rhs()[c] = 0;
      break;
    }
  }
  const double ref = reference_mass_flow(s);
  const double worst = imbalance.cwiseAbs().maxCoeff();
  return ref > 0 ? worst / ref : worst;
}

void apply_pressure_correction(GasState& s, const Eigen::VectorXd& pc, double alpha_p) {
  const auto& g = s.grid;
  const auto& V = s.metrics.fluid_volume;
  for (int c = 0; c < g.cell_count(); ++c)
    if (V[c] > 0) s.pressure[c] += alpha_p * pc[c];
  for (int a = 0; a < 2; ++a) {
    const ComponentLayout L(g, a);
    for (int l = 0; l < L.n_across(); ++l)
      for (int k = 0; k <= L.n_along(); ++k) {
        const int f = L.node(k, l);
        const NodeType t = s.node_type[a][f];
        if (t == NodeType::fixed) continue;
        const double lo = t == NodeType::outlet_low ? 0.0 : pc[L.cell(k - 1, l)];
        const double hi = t == NodeType::outlet_high ? 0.0 : pc[L.cell(k, l)];
        s.velocity[a][f] += s.pressure_coefficient[a][f] * (lo - hi);
      }
  }
  update_fluxes(s);
}

}  // namespace fbvv::fluid
