// Momentum equations of one velocity component (see momentum_assembly.hpp).
#include "solver/fluid/momentum_assembly.hpp"

#include <algorithm>
#include <cmath>

#include "solver/fluid/component_layout.hpp"
#include "solver/fluid/face_fields.hpp"

namespace fbvv::fluid {

MomentumAssembly assemble_momentum(GasState& s, int a, double relaxation, bool consistent,
                                   FivePointSystem& sys) {
  const int b_axis = 1 - a;
  const ComponentLayout L(s.grid, a);
  const auto& type = s.node_type[a];
  const auto& u = s.velocity[a];
  const auto& ub = s.velocity[b_axis];
  const auto& F = s.flux[a];
  const auto& G = s.flux[b_axis];
  const auto& A = s.metrics.open_area[a];
  const auto& Ab = s.metrics.open_area[b_axis];
  const auto& V = s.metrics.fluid_volume;
  const auto& eps = s.voidage;
  const double rho = s.gas.density;
  const double mu = s.physics.viscous_stress ? s.gas.viscosity : 0.0;
  const bool conv = s.physics.convection;
  const bool central = conv && s.physics.scheme == ConvectionScheme::central;
  const double g_a = s.physics.gravity ? (a == 0 ? s.physics.gravity_x : s.physics.gravity_y) : 0.0;
  const bool hoop = s.grid.axisymmetric() && a == 0 && mu > 0;
  const bool wall_shear = mu > 0 && s.physics.cut_walls_no_slip && s.mask.has_cut_walls;
  const double ha = L.h_along(), hb = L.h_across();
  const int na = L.n_along(), nb = L.n_across();

  sys.clear();
  Eigen::VectorXd& rhs = sys.rhs();
  Eigen::VectorXd& dcoef = s.pressure_coefficient[a];
  Eigen::VectorXd diag_unrelaxed(sys.size());
  Eigen::VectorXd neighbour_sum = Eigen::VectorXd::Zero(sys.size());  // SIMPLEC

  for (int l = 0; l < nb; ++l)
    for (int k = 0; k <= na; ++k) {
      const int r = L.node(k, l);
      const NodeType t = type[r];
      if (t == NodeType::fixed) {
        sys.coeff(r, Neighbour::diag) = 1.0;
        rhs[r] = u[r];
        diag_unrelaxed[r] = 1.0;
        dcoef[r] = 0;
        continue;
      }
      const bool has_w = t == NodeType::interior || t == NodeType::outlet_high;
      const bool has_p = t == NodeType::interior || t == NodeType::outlet_low;
      const int cw = has_w ? L.cell(k - 1, l) : -1;
      const int cp = has_p ? L.cell(k, l) : -1;
      const double ww = has_w ? 0.5 : 0.0, wp = has_p ? 0.5 : 0.0;
      const double vcv = (has_w ? ww * V[cw] : 0.0) + (has_p ? wp * V[cp] : 0.0);
      const double eps_f = s.face_voidage[a][r];
      const double up = u[r];
      double ap = 0, b = 0, dm = 0, anb_unknown = 0;

      // A face to a lattice neighbour (unknown, or fixed with its value in u).
      auto node_face = [&](double fo, double d, Neighbour dir) {
        const int nbr = sys.neighbour_row(r, dir);
        const double anb = d + (conv ? std::max(-fo, 0.0) : 0.0);
        ap += anb;
        if (type[nbr] == NodeType::fixed) {
          b += anb * u[nbr];
        } else {
          sys.coeff(r, dir) = -anb;
          anb_unknown += anb;
        }
        if (central) b -= fo * (0.5 * (up + u[nbr]) - (fo > 0 ? up : u[nbr]));
        if (conv) dm += fo;
      };
      // A face carrying a known (Dirichlet) value.
      auto value_face = [&](double fo, double d, double phi) {
        const double anb = d + (conv ? std::max(-fo, 0.0) : 0.0);
        ap += anb;
        b += anb * phi;
        if (central) b -= fo * (phi - (fo > 0 ? up : phi));
        if (conv) dm += fo;
      };
      // A zero-gradient face: only its mass flux enters (through dM).
      auto open_face = [&](double fo) {
        if (conv) dm += fo;
      };

      // Faces normal to a, at the centres of cells P (plus) and W (minus).
      if (has_p) {
        const int nx = L.node(k + 1, l);
        const double area = 0.5 * (A[r] + A[nx]);
        node_face(0.5 * (F[r] + F[nx]), mu > 0 ? 2.0 * mu * eps[cp] * area / ha : 0.0,
                  L.along_plus());
        if (mu > 0) b -= (2.0 / 3.0) * mu * eps[cp] * s.divergence[cp] * area;
      } else {
        open_face(F[r]);
      }
      if (has_w) {
        const int nx = L.node(k - 1, l);
        const double area = 0.5 * (A[r] + A[nx]);
        node_face(-0.5 * (F[r] + F[nx]), mu > 0 ? 2.0 * mu * eps[cw] * area / ha : 0.0,
                  L.along_minus());
        if (mu > 0) b += (2.0 / 3.0) * mu * eps[cw] * s.divergence[cw] * area;
      } else {
        open_face(-F[r]);
      }

      // Tangential faces at across-faces m = l + 1 (plus) and m = l (minus).
      for (int side = 0; side < 2; ++side) {
        const int m = side == 0 ? l + 1 : l;
        const double sign = side == 0 ? 1.0 : -1.0;
        const int fw = has_w ? L.other_face(k - 1, m) : -1;
        const int fp = has_p ? L.other_face(k, m) : -1;
        const double area = (has_w ? ww * Ab[fw] : 0.0) + (has_p ? wp * Ab[fp] : 0.0);
        const double fo = sign * ((has_w ? ww * G[fw] : 0.0) + (has_p ? wp * G[fp] : 0.0));
        const bool boundary = m == 0 || m == nb;
        bool transpose = false;
        double eps_c = 1.0;
        if (!boundary) {
          const Neighbour dir = side == 0 ? L.across_plus() : L.across_minus();
          const int nbr = sys.neighbour_row(r, dir);
          // Without viscosity the diffusion coefficient is 0 whatever eps_c is.
          if (mu > 0) eps_c = corner_voidage(s, a, k, m, has_w, has_p);
          // A neighbour closed by a cut wall: its shear comes from cut_wall_shear.
          const bool cut_closed = s.mask.has_cut_walls && type[nbr] == NodeType::fixed &&
                                  !(s.metrics.open_area[a][nbr] > 0);
          node_face(fo, cut_closed || !(mu > 0) ? 0.0 : mu * eps_c * area / hb, dir);
          transpose = true;
        } else {
          const Side bs = m == 0 ? L.side_across_low() : L.side_across_high();
          const TangentialCondition tc = s.tangential[static_cast<int>(bs)][k];
          if (tc != TangentialCondition::zero_shear && mu > 0) {
            const int row = m == 0 ? 0 : nb - 1;
            double sv = 0, se = 0;
            for (int col : {k - 1, k}) {
              if ((col == k - 1 && !has_w) || (col == k && !has_p)) continue;
              const int c = L.cell(col, row);
              sv += V[c];
              se += V[c] * eps[c];
            }
            eps_c = sv > 0 ? se / sv : 1.0;
            transpose = true;
          }
          if (tc == TangentialCondition::dirichlet)
            value_face(fo, mu > 0 ? mu * eps_c * area / (0.5 * hb) : 0.0,
                       s.bc.side(bs).tangential_velocity[k]);
          else
            open_face(fo);
        }
        // Deferred transpose stress mu du_b/dx_a on the tangential face.
        if (transpose && mu > 0 && t == NodeType::interior) {
          const double dub = (ub[L.other_face(k, m)] - ub[L.other_face(k - 1, m)]) / ha;
          b += sign * mu * eps_c * area * dub;
        }
      }

      // Pressure gradient (-eps grad p) over the control volume.
      const double delta = t == NodeType::interior ? ha : 0.5 * ha;
      const double p_lo =
          t == NodeType::outlet_low ? s.bc.side(L.side_along_low()).pressure[l] : s.pressure[cw];
      const double p_hi =
          t == NodeType::outlet_high ? s.bc.side(L.side_along_high()).pressure[l] : s.pressure[cp];
      const double pcoef = eps_f * vcv / delta;
      b -= pcoef * (p_hi - p_lo);

      // Gravity, particle drag (implicit in u) and explicit sources.
      b += eps_f * rho * g_a * vcv + vcv * s.face_source[a][r];
      for (int c : {cw, cp}) {
        if (c < 0) continue;
        const double wv = 0.5 * V[c];
        ap += wv * s.drag_coefficient[c];
        b += wv * (s.drag_coefficient[c] * s.particle_velocity[a][c] + s.cell_source[a][c]);
      }

      // Time derivative of eps rho u (backward Euler).
      if (s.inv_dt > 0) {
        const double eo = s.face_voidage_old[a][r];
        ap += rho * eo * vcv * s.inv_dt;
        b += rho * eo * vcv * s.inv_dt * s.velocity_old[a][r];
        dm += rho * vcv * (eps_f - eo) * s.inv_dt;
      }
      ap += std::max(dm, 0.0);
      b += std::max(-dm, 0.0) * up;

      // Hoop stress of the radial equation.
      if (hoop) {
        const double rn = s.grid.x_face_position(k);
        if (rn > 0) {
          double div_n = 0, wsum = 0;
          if (has_w) div_n += s.divergence[cw], wsum += 1;
          if (has_p) div_n += s.divergence[cp], wsum += 1;
          div_n /= wsum;
          ap += 2.0 * mu * eps_f * vcv / (rn * rn);
          b += (2.0 / 3.0) * mu * eps_f * vcv * div_n / rn;
        }
      }
      // Shear of sloped cut walls.
      if (wall_shear && (s.shear.own[a][r] != 0 || s.shear.cross[a][r] != 0)) {
        ap += mu * eps_f * s.shear.own[a][r];
        double ubar = 0;
        int cnt = 0;
        for (int col : {k - 1, k}) {
          if (col < 0 || col >= na) continue;
          for (int m : {l, l + 1}) ubar += ub[L.other_face(col, m)], ++cnt;
        }
        b -= mu * eps_f * s.shear.cross[a][r] * ubar / cnt;
      }

      sys.coeff(r, Neighbour::diag) = ap;
      rhs[r] = b;
      diag_unrelaxed[r] = ap;
      neighbour_sum[r] = anb_unknown;
      dcoef[r] = pcoef;
    }

  // Residual of the unrelaxed equations at the current iterate.
  MomentumAssembly out;
  const Eigen::VectorXd res = sys.residual(u);
  double num = 0, den = 0;
  for (int r = 0; r < sys.size(); ++r) {
    if (type[r] == NodeType::fixed) continue;
    num += std::abs(res[r]);
    den += std::abs(diag_unrelaxed[r] * u[r]) + std::abs(rhs[r]);
  }
  out.residual_sum = num;
  out.scale_sum = den;

  // Under-relaxation and the coefficient d = eps V / (delta a_P/alpha) (SIMPLE) or
  // eps V / (delta (a_P/alpha - sum a_nb)) (SIMPLEC, the neighbours' corrections taken
  // equal to the node's instead of zero; only solved neighbours count).
  for (int r = 0; r < sys.size(); ++r) {
    if (type[r] == NodeType::fixed) continue;
    const double ap_rel = diag_unrelaxed[r] / relaxation;
    rhs[r] += (ap_rel - diag_unrelaxed[r]) * u[r];
    sys.coeff(r, Neighbour::diag) = ap_rel;
    dcoef[r] /= consistent ? ap_rel - neighbour_sum[r] : ap_rel;
  }
  return out;
}

}  // namespace fbvv::fluid
