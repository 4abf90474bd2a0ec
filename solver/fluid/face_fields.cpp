// Face voidage, boundary values, mass fluxes and divergence (see face_fields.hpp).
#include "solver/fluid/face_fields.hpp"

#include <algorithm>

#include "solver/fluid/component_layout.hpp"

namespace fbvv::fluid {

namespace {
/// eps at a boundary face from the first (c1) and second (c2) cells inside along the
/// normal: linear extrapolation (second order), kept within [min/2, 1] of the two
/// cells so that noisy particle voidage can never give eps <= 0 or > 1; the cell
/// value itself when there is only one cell or the second is solid.
double boundary_voidage(const GasState& s, const Eigen::VectorXd& eps, const ComponentLayout& L,
                        int k1, int k2, int l) {
  const double e1 = eps[L.cell(k1, l)];
  if (k2 < 0 || k2 >= L.n_along()) return e1;
  const int c2 = L.cell(k2, l);
  if (!(s.metrics.fluid_volume[c2] > 0) || !(s.metrics.fluid_volume[L.cell(k1, l)] > 0)) return e1;
  const double e2 = eps[c2];
  return std::clamp(1.5 * e1 - 0.5 * e2, 0.5 * std::min(e1, e2), 1.0);
}

void face_voidage_of(const GasState& s, const Eigen::VectorXd& eps, Eigen::VectorXd out[2]) {
  const auto& V = s.metrics.fluid_volume;
  for (int a = 0; a < 2; ++a) {
    const ComponentLayout L(s.grid, a);
    for (int l = 0; l < L.n_across(); ++l)
      for (int k = 0; k <= L.n_along(); ++k) {
        double e;
        if (k == 0 || k == L.n_along()) {
          e = boundary_voidage(s, eps, L, k == 0 ? 0 : k - 1, k == 0 ? 1 : k - 2, l);
        } else {
          const int w = L.cell(k - 1, l), p = L.cell(k, l);
          const double vs = V[w] + V[p];
          e = vs > 0 ? (V[w] * eps[w] + V[p] * eps[p]) / vs : 0.5 * (eps[w] + eps[p]);
        }
        out[a][L.node(k, l)] = e;
      }
  }
}
}  // namespace

void update_face_voidage(GasState& s) {
  face_voidage_of(s, s.voidage, s.face_voidage);
  face_voidage_of(s, s.voidage_old, s.face_voidage_old);
}

void apply_fixed_values(GasState& s) {
  for (int a = 0; a < 2; ++a) {
    const ComponentLayout L(s.grid, a);
    auto& u = s.velocity[a];
    for (int l = 0; l < L.n_across(); ++l)
      for (int k = 0; k <= L.n_along(); ++k) {
        const int f = L.node(k, l);
        if (s.node_type[a][f] != NodeType::fixed) continue;
        u[f] = 0;
        if ((k == 0 || k == L.n_along()) && s.metrics.open_area[a][f] > 0) {
          const auto& c = s.bc.side(k == 0 ? L.side_along_low() : L.side_along_high());
          if (c.kind[l] == BoundaryKind::velocity_inlet)
            u[f] = c.normal_velocity[l] / s.face_voidage[a][f];  // superficial -> interstitial
        }
      }
  }
}

void update_fluxes(GasState& s) {
  const double rho = s.gas.density;
  for (int a = 0; a < 2; ++a)
    s.flux[a] = rho * s.face_voidage[a]
                          .cwiseProduct(Eigen::Map<const Eigen::VectorXd>(
                              s.metrics.open_area[a].data(), s.grid.face_count(a)))
                          .cwiseProduct(s.velocity[a]);
}

void update_divergence(GasState& s) {
  const auto& g = s.grid;
  const auto& V = s.metrics.fluid_volume;
  const auto& Ax = s.metrics.open_area[0];
  const auto& Ay = s.metrics.open_area[1];
  const auto& u = s.velocity[0];
  const auto& v = s.velocity[1];
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i) {
      const int c = g.cell(i, j);
      if (!(V[c] > 0)) {
        s.divergence[c] = 0;
        continue;
      }
      const int e = g.x_face(i + 1, j), w = g.x_face(i, j);
      const int n = g.y_face(i, j + 1), so = g.y_face(i, j);
      s.divergence[c] = (Ax[e] * u[e] - Ax[w] * u[w] + Ay[n] * v[n] - Ay[so] * v[so]) / V[c];
    }
}

double corner_voidage(const GasState& s, int axis, int k, int m, bool use_low, bool use_high) {
  const ComponentLayout L(s.grid, axis);
  const auto& V = s.metrics.fluid_volume;
  double sv = 0, se = 0, plain = 0;
  int count = 0;
  for (int col : {k - 1, k}) {
    if ((col == k - 1 && !use_low) || (col == k && !use_high)) continue;
    if (col < 0 || col >= L.n_along()) continue;
    for (int row : {m - 1, m}) {
      if (row < 0 || row >= L.n_across()) continue;
      const int c = L.cell(col, row);
      sv += V[c];
      se += V[c] * s.voidage[c];
      plain += s.voidage[c];
      ++count;
    }
  }
  if (sv > 0) return se / sv;
  return count > 0 ? plain / count : 1.0;
}

}  // namespace fbvv::fluid
